#!/usr/bin/env bash
# Kills runs with SIGKILL at random instants (some during checkpoint writes), resumes them each time, and
# compares every final folder byte for byte with an uninterrupted run of the same seed.
# Usage: tests/kill_resume_test.sh AUTOTELIC_BIN CONFIG [RUNS] [KILLS_PER_RUN] [TRIALS]
set -u
bin=$1 config=$2 runs=${3:-4} kills_per_run=${4:-6} trials=${5:-1000}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
RANDOM=12345  # the kill instants are random but the same on every machine run

# Runs long enough to be killed several times; checkpointing often makes many kills land during a write.
common=(--trials "$trials" --frames 3)
kills=0 identical=0 runs_done=0
# At least `runs` runs, and more (up to 12) until 20 kills have landed: a kill that comes after a run has
# finished does not count.
for r in $(seq 1 12); do
  [ "$r" -gt "$runs" ] && [ "$kills" -ge 20 ] && break
  every=$(( r % 2 == 1 ? 1 : 7 ))
  args=("${common[@]}" --seed "$r" --set run.checkpoint_every=$every)
  "$bin" run "$config" "${args[@]}" --out "$work/ref-$r" >/dev/null 2>&1 || { echo "reference run $r failed"; exit 1; }
  out=$work/run-$r
  "$bin" run "$config" "${args[@]}" --out "$out" >/dev/null 2>&1 &
  pid=$!
  for k in $(seq 1 "$kills_per_run"); do
    sleep "0.$(( RANDOM % 25 + 3 ))"
    kill -9 "$pid" 2>/dev/null || break  # it had finished
    kills=$((kills + 1))
    wait "$pid" 2>/dev/null
    # A run folder appears whole, with its config.toml (io/session.cpp); a kill before that leaves no folder,
    # and the run is started again, as its user would.
    if [ -f "$out/config.toml" ]; then
      "$bin" run --resume "$out" >/dev/null 2>&1 &
    else
      "$bin" run "$config" "${args[@]}" --out "$out" >/dev/null 2>&1 &
    fi
    pid=$!
  done
  wait "$pid"
  rc=$?
  # A kill may have come after the last checkpoint but before the end: resume until it says finished.
  for _ in 1 2 3; do
    [ -f "$out/summary.json" ] && [ ! -f "$out/checkpoint.bin" ] && break
    if [ -f "$out/config.toml" ]; then
      "$bin" run --resume "$out" >/dev/null 2>&1
    else
      "$bin" run "$config" "${args[@]}" --out "$out" >/dev/null 2>&1
    fi
    rc=$?
  done
  runs_done=$r
  if [ "$rc" -eq 0 ] && diff -r "$work/ref-$r" "$out" >/dev/null; then
    identical=$((identical + 1))
  else
    echo "run $r (checkpoint every $every): final folder differs from the uninterrupted run (rc $rc)"
    diff -r "$work/ref-$r" "$out" | head -5
  fi
done
runs=$runs_done
echo "kill-resume: $kills kills over $runs runs; $identical of $runs final folders identical to uninterrupted runs"

# A folder as another build left it: VERSION of another version, config.toml without a key at its default (a
# build before the key). It resumes, warns naming both versions, notes it in resumed.log, and its other files
# are the uninterrupted run's (one build made them all).
old_ok=0
old=$work/old
for _ in 1 2 3 4 5; do  # again if the run ended between its first checkpoint and the kill
  rm -rf "$old"
  "$bin" run "$config" "${common[@]}" --seed 1 --set run.checkpoint_every=1 --out "$old" >/dev/null 2>&1 &
  pid=$!
  for _ in $(seq 1 1000); do
    [ -f "$old/checkpoint.bin" ] && break
    sleep 0.01
  done
  kill -9 "$pid" 2>/dev/null
  wait "$pid" 2>/dev/null
  [ -f "$old/checkpoint.bin" ] && [ ! -f "$old/summary.json" ] && break
done
if [ ! -f "$old/checkpoint.bin" ] || [ -f "$old/summary.json" ]; then
  echo "old folder: the run was not stopped at a checkpoint"
else
  echo "0.0.1+000000000000" >"$old/VERSION"
  sed -i '/^w_restless = 1\.0 /d' "$old/config.toml"
  out=$("$bin" run --resume "$old" 2>&1)
  rc=$?
  if grep -q '^w_restless' "$old/config.toml"; then
    echo "old folder: config.toml still names drives.w_restless"
  elif [ "$rc" -ne 0 ]; then
    echo "old folder: resume failed (rc $rc): $out"
  elif ! grep -q "warning: $old: started by autotelic 0.0.1+000000000000, resumed by autotelic " <<<"$out"; then
    echo "old folder: no warning naming both versions: $out"
  elif ! grep -q "the folder was started by autotelic 0.0.1+000000000000" "$old/resumed.log" 2>/dev/null; then
    echo "old folder: resumed.log does not note the resume"
  elif ! diff -r -x VERSION -x config.toml -x resumed.log "$work/ref-1" "$old" >/dev/null; then
    echo "old folder: final folder differs from the uninterrupted run"
    diff -r -x VERSION -x config.toml -x resumed.log "$work/ref-1" "$old" | head -5
  else
    old_ok=1
    echo "kill-resume: a folder of another version lacking a key resumed, warned and noted it"
  fi
fi
[ "$old_ok" -eq 1 ] || exit 1
[ "$kills" -ge 20 ] || { echo "kill-resume: fewer than 20 kills landed"; exit 1; }
[ "$identical" -eq "$runs" ]
