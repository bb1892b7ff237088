#!/usr/bin/env bash
# The figure of docs/reference/benchmarks.md (the browser page): a whole run with `--serve` and no page open
# against the same run without it, alternated in both orders (the machine's speed drifts), and the medians.
# Usage: bench/serve_bench.sh AUTOTELIC_BIN CONFIG [REPEATS] [TRIALS]
set -eu
bin=$1 config=$2 repeats=${3:-9} trials=${4:-2000}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
. "$(dirname "$0")/timing.sh"
for r in $(seq "$repeats"); do
  order="plain serve"
  [ $((r % 2)) -eq 0 ] && order="serve plain"  # each goes first half the time
  for mode in $order; do
    extra=()
    [ "$mode" = serve ] && extra=(--serve 0)
    t=$(now)
    "$bin" run "$config" --trials "$trials" --out "$work/$mode-$r" "${extra[@]}" >/dev/null 2>&1
    s=$(since "$t")
    echo "$mode $s" >>"$work/times"
    echo "repeat $r $mode: $s s (load $(cut -d' ' -f1 /proc/loadavg))"
  done
  cmp -s "$work/plain-$r/trials.csv" "$work/serve-$r/trials.csv" || { echo "trials.csv differs" >&2; exit 1; }
  rm -rf "$work/plain-$r" "$work/serve-$r"
done
for mode in plain serve; do
  grep "^$mode " "$work/times" | cut -d' ' -f2 | sort -g |
    awk -v m="$mode" '{ v[NR] = $1 }
      END { med = NR % 2 ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2
            printf "%s: median %.3f s of %d runs\n", m, med, NR }'
done
