#!/usr/bin/env python3
"""Two experiments' seeds compared on one column over one window of trials: per seed the mean of COLUMN over
trials FROM-TO, the medians of both, their difference, and a two-sided permutation test of the difference of
means (100,000 relabellings from a fixed seed, so the same folders give the same p).

Usage: scripts/window_test.py DIR_A DIR_B COLUMN FROM-TO   (DIR: a folder of seed-K/ run folders)
Example: scripts/window_test.py runs/beyond/novelty_shift_30/points/p000 runs/beyond/novelty_shift_30/points/p001 \\
         attention_newcomer 300-399
Standard library only."""

import csv
import pathlib
import random
import statistics
import sys


def per_seed(root: pathlib.Path, column: str, first: int, last: int):
    values = []
    for run in sorted(d for d in root.iterdir() if (d / "trials.csv").exists()):
        with open(run / "trials.csv", newline="") as fh:
            rows = [r for r in csv.DictReader(fh) if first <= int(r["trial"]) <= last]
        if not rows or column not in rows[0]:
            raise SystemExit(f"window_test.py: {run}: no column {column} in trials {first}-{last}")
        values.append(statistics.fmean(float(r[column]) for r in rows))
    if not values:
        raise SystemExit(f"window_test.py: {root}: no seed-K/trials.csv")
    return values


def format_p(count: int, draws: int) -> str:
    p = (count + 1) / (draws + 1)
    if count == 0:
        return f"{p:.1e} (no relabelling reached the observed difference)"
    return f"{p:.4f}" if p >= 0.001 else f"{p:.1e}"


def permutation_p(a, b) -> str:
    """The two-sided permutation test's p of the difference of the means of a and b, formatted."""
    observed = abs(statistics.fmean(a) - statistics.fmean(b))
    pooled, n = a + b, len(a)
    rng = random.Random(2004)
    count, draws = 0, 100_000
    for _ in range(draws):
        rng.shuffle(pooled)
        if abs(statistics.fmean(pooled[:n]) - statistics.fmean(pooled[n:])) >= observed - 1e-12:
            count += 1
    return format_p(count, draws)


def main() -> int:
    if len(sys.argv) != 5 or "-" not in sys.argv[4]:
        print(__doc__, file=sys.stderr)
        return 2
    first, last = (int(x) for x in sys.argv[4].split("-"))
    a = per_seed(pathlib.Path(sys.argv[1]), sys.argv[3], first, last)
    b = per_seed(pathlib.Path(sys.argv[2]), sys.argv[3], first, last)
    print(f"{sys.argv[3]}, trials {first}-{last}: A median {statistics.median(a):.3f} ({len(a)} seeds), "
          f"B median {statistics.median(b):.3f} ({len(b)} seeds), difference of medians "
          f"{statistics.median(a) - statistics.median(b):+.3f}, of means {statistics.fmean(a) - statistics.fmean(b):+.3f}, "
          f"permutation p = {permutation_p(a, b)}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
