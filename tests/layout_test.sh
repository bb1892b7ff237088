#!/usr/bin/env bash
# The layout check (scripts/check_layout): the repository passes it, and it fails on a tree where a lower
# folder includes a higher one, or where sim and learn include each other.
set -euo pipefail
check=$1
repo=$2
"$check" "$repo"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
mkdir -p "$tmp/src/autotelic/sim" "$tmp/src/autotelic/learn" "$tmp/src/autotelic/io"
echo '#include "autotelic/core/rng.hpp"' > "$tmp/src/autotelic/sim/fine.cpp"
"$check" "$tmp" >/dev/null
echo '#include "autotelic/io/session.hpp"' > "$tmp/src/autotelic/sim/up.cpp"
if "$check" "$tmp" >/dev/null 2>&1; then echo "layout_test: an upward include was not caught" >&2; exit 1; fi
rm "$tmp/src/autotelic/sim/up.cpp"
echo '#include "autotelic/learn/srn.hpp"' > "$tmp/src/autotelic/sim/sideways.cpp"
if "$check" "$tmp" >/dev/null 2>&1; then echo "layout_test: sim including learn was not caught" >&2; exit 1; fi
echo "layout_test: 3 passed, 0 failed"
