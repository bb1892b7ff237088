#!/usr/bin/env bash
# The same seeds give the same bytes however many run at once: `run --seeds A-B` with --jobs 1 and --jobs 2,
# compared folder by folder.
# Usage: tests/seeds_jobs_test.sh AUTOTELIC_BIN CONFIG TRIALS
set -u
bin=$1 config=$2 trials=$3
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
for jobs in 1 2; do
  "$bin" run "$config" --trials "$trials" --seeds 1-2 --jobs "$jobs" --out "$work/jobs-$jobs" >/dev/null 2>&1 ||
    { echo "run --jobs $jobs failed"; exit 1; }
done
[ -f "$work/jobs-1/seed-2/summary.json" ] || { echo "no seed-2 folder"; ls -R "$work" | head; exit 1; }
if ! diff -r "$work/jobs-1" "$work/jobs-2" >/dev/null; then
  echo "--jobs 1 and --jobs 2 differ"
  diff -r "$work/jobs-1" "$work/jobs-2" | head -5
  exit 1
fi
echo "seeds-jobs: --jobs 1 and --jobs 2 give the same bytes"
