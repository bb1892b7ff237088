#!/usr/bin/env bash
# Kills PPO runs (SIGKILL) in the middle of an update, at the test-only fault point
# AUTOTELIC_TEST_KILL_IN_UPDATE=N (the N-th update of the process), resumes them, and compares each final
# folder byte for byte with an uninterrupted run of the same seed: a kill mid-update loses only what the
# last checkpoint had not kept, and the resumed run redoes it with the same bits.
# Usage: tests/kill_in_update_test.sh AUTOTELIC_BIN CONFIG TRIALS UPDATE [UPDATE ...]
set -u
bin=$1 config=$2 trials=$3
shift 3
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
args=(--trials "$trials" --seed 3 --set run.checkpoint_every=2)
"$bin" run "$config" "${args[@]}" --out "$work/ref" >/dev/null 2>&1 || { echo "reference run failed"; exit 1; }
failed=0
for n in "$@"; do
  out=$work/run-$n
  AUTOTELIC_TEST_KILL_IN_UPDATE=$n "$bin" run "$config" "${args[@]}" --out "$out" >/dev/null 2>&1
  rc=$?
  if [ "$rc" -ne 137 ]; then
    echo "update $n: the run was not killed by its fault point (rc $rc)"
    failed=1
    continue
  fi
  [ -f "$out/summary.json" ] && { echo "update $n: a killed run left a finished folder"; failed=1; }
  "$bin" run --resume "$out" >/dev/null 2>&1 || { echo "update $n: resume failed"; failed=1; continue; }
  if ! diff -r "$work/ref" "$out" >/dev/null; then
    echo "update $n: the resumed folder differs from the uninterrupted run"
    diff -r "$work/ref" "$out" | head -5
    failed=1
  fi
done
[ "$failed" -eq 0 ] && echo "kill-in-update: $# kills mid-update, every resumed folder identical"
exit "$failed"
