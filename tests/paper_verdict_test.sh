#!/usr/bin/env bash
# scripts/paper_verdict on short runs whose scores are then set by hand: the peak of the 5-trial moving
# average (MA5, defined from trial 5 on) and its trial, the first trial whose MA5 reaches 0.80, a high first
# trial that no full window keeps, "never", and a missing folder. The numbers come from
# `autotelic report --ma5`, the program's one MA5.
set -euo pipefail
verdict=$1
export AUTOTELIC=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "paper_verdict_test: $*" >&2; exit 1; }
here=$(cd "$(dirname "$0")/.." && pwd)

# A run folder of len(SCORES) trials whose trials.csv score column (found by its name) holds SCORES.
run_with_scores() {
  local dir=$1
  shift
  "$AUTOTELIC" run "$here/configs/paper-internal.toml" --trials $# --set 'record.trials=""' --out "$dir" \
    >/dev/null 2>&1 || fail "autotelic run failed for $dir"
  awk -F, -v OFS=, -v scores="$*" '
    BEGIN { split(scores, s, " ") }
    NR == 1 { for (i = 1; i <= NF; ++i) if ($i == "score") c = i; print; next }
    { $c = s[NR - 1]; print }' "$dir/trials.csv" > "$dir/trials.new"
  mv "$dir/trials.new" "$dir/trials.csv"
}

# MA5 from trial 5: 0.8, 0.9, 0.8, 0.6.
run_with_scores "$tmp/a" 0.5 0.75 1 1 0.75 1 0.25 0
out=$("$verdict" "$tmp/a")
grep -q "peak MA5 score: *0.900 at trial 6 " <<<"$out" || fail "wrong peak: $out"
grep -q "first MA5 >= 0.80: *trial 5 " <<<"$out" || fail "wrong first trial: $out"
grep -q "trials run: *8 " <<<"$out" || fail "wrong trial count: $out"

# A first trial of 0.9 is no MA5 of 0.9: the first full window is (0.9 + 4 x 0.5) / 5 = 0.58.
run_with_scores "$tmp/b" 0.9 0.5 0.5 0.5 0.5 0.5
out=$("$verdict" "$tmp/b")
grep -q "peak MA5 score: *0.580 at trial 5 " <<<"$out" || fail "a high first trial made the peak: $out"
grep -q "never, in 6 trials" <<<"$out" || fail "a run below 0.80 did not say never: $out"

run_with_scores "$tmp/c" 1 1
grep -q "none, in 2 trials" <<<"$("$verdict" "$tmp/c")" || fail "a run of 2 trials gave a peak MA5"

if "$verdict" "$tmp/nowhere" 2>/dev/null; then fail "a folder without trials.csv was not refused"; fi
echo "paper_verdict_test: 4 passed, 0 failed"
