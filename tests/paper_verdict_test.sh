#!/usr/bin/env bash
# scripts/paper_verdict on hand-made trials.csv files: the peak of the 5-trial moving average (the trials so
# far before trial 5) and its trial, the first trial whose MA5 reaches 0.80, "never", and a missing file.
set -euo pipefail
verdict=$1
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "paper_verdict_test: $*" >&2; exit 1; }

# MA5: 0.5, 0.625, 0.75, 0.8125, 0.8, 0.9, 0.8, 0.6 (score is the third column, found by its name).
mkdir "$tmp/a"
printf 'trial,steps,score,visible\n' > "$tmp/a/trials.csv"
i=0
for s in 0.5 0.75 1 1 0.75 1 0.25 0; do i=$((i + 1)); echo "$i,360,$s,0.4" >> "$tmp/a/trials.csv"; done
out=$("$verdict" "$tmp/a")
grep -q "peak MA5 score: *0.900 at trial 6 " <<<"$out" || fail "wrong peak: $out"
grep -q "first MA5 >= 0.80: *trial 4 " <<<"$out" || fail "wrong first trial: $out"
grep -q "trials run: *8 " <<<"$out" || fail "wrong trial count: $out"

mkdir "$tmp/b"
printf 'trial,score\n1,0.5\n2,0.5\n' > "$tmp/b/trials.csv"
grep -q "never, in 2 trials" <<<"$("$verdict" "$tmp/b")" || fail "a run below 0.80 did not say never"

if "$verdict" "$tmp/nowhere" 2>/dev/null; then fail "a folder without trials.csv was not refused"; fi
echo "paper_verdict_test: 3 passed, 0 failed"
