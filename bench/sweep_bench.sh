#!/usr/bin/env bash
# The figures of docs/sweeps.md: `sweep run --jobs 2` against `--jobs 1` on 20 tasks, and the overhead per
# task beyond the run itself (a sweep of N tasks against `autotelic run --seeds` of the same N runs in one
# process, which has no plan, claims or task folders to look after).
# Usage: bench/sweep_bench.sh AUTOTELIC_BIN BASE_CONFIG [REPEATS] [TRIALS]
set -eu
bin=$1 base=$2 repeats=${3:-5} trials=${4:-60}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
. "$(dirname "$0")/timing.sh"
cat > "$work/speed.toml" <<SWEEP
base = "$base"
seeds = "1-10"
trials = $trials
[grid]
"learning.signal" = ["error-centroid", "visual-centroid"]
SWEEP
cat > "$work/overhead.toml" <<SWEEP
base = "$base"
seeds = "1-200"
trials = 1
SWEEP
for r in $(seq "$repeats"); do
  for jobs in 1 2; do
    "$bin" sweep plan "$work/speed.toml" --out "$work/s$r-$jobs" >/dev/null
    t=$(now)
    "$bin" sweep run "$work/s$r-$jobs" --jobs "$jobs" >/dev/null 2>&1
    echo "speed repeat $r jobs $jobs: $(since "$t") s (load $(cut -d' ' -f1 /proc/loadavg))"
  done
  "$bin" sweep plan "$work/overhead.toml" --out "$work/o$r" >/dev/null
  t=$(now)
  "$bin" sweep run "$work/o$r" --jobs 1 >/dev/null 2>&1
  sweep_s=$(since "$t")
  t=$(now)
  "$bin" run "$base" --seeds 1-200 --trials 1 --jobs 1 --out "$work/r$r" >/dev/null 2>&1
  run_s=$(since "$t")
  echo "overhead repeat $r: sweep of 200 one-trial tasks $sweep_s s, run --seeds of the same $run_s s:" \
       "$(awk -v a="$sweep_s" -v b="$run_s" 'BEGIN { printf "%.2f", (a - b) * 1000 / 200 }') ms per task"
  rm -rf "$work"/s$r-* "$work/o$r" "$work/r$r"
done
