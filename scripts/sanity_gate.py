#!/usr/bin/python3
"""The learners' sanity gate (docs/beyond.md) over sweep folders.

Usage: scripts/sanity_gate.py SWEEP_DIR [SWEEP_DIR ...] [--signal NAME] [--from A --to B]

For every point of every sweep (its overrides from tasks.tsv) and every finished seed: the mean score and the
mean visible over trials A..B (default 201..300). The gate, for external-score: mean score >= 0.80 in at least
8 of 10 seeds and a median visible >= 0.50. Prints one Markdown row per point, best first (seeds passing,
then the median score), and the best passing point by the same order: the defaults' rule.
"""

import argparse
import csv
import os
import statistics
import sys

SCORE_BAR = 0.80
SEEDS_BAR = 8
VISIBLE_BAR = 0.50


def window_means(path, lo, hi):
    """Mean score and visible over trials lo..hi (1-based, inclusive) of one trials.csv."""
    with open(path, newline="") as f:
        rows = [r for r in csv.DictReader(f) if lo <= int(r["trial"]) <= hi]
    if len(rows) != hi - lo + 1:
        raise ValueError(f"{path}: {len(rows)} trials in {lo}-{hi}, expected {hi - lo + 1}")
    return (sum(float(r["score"]) for r in rows) / len(rows), sum(float(r["visible"]) for r in rows) / len(rows))


def points(sweep_dir):
    """{point: (overrides text, [seed, ...])} from tasks.tsv."""
    out = {}
    with open(os.path.join(sweep_dir, "tasks.tsv"), newline="") as f:
        for row in csv.DictReader(f, delimiter="\t"):
            label, seeds = out.setdefault(row["point"], (row["overrides"], []))
            seeds.append(int(row["seed"]))
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("sweeps", nargs="+")
    ap.add_argument("--signal", default=None, help="only the points of this learning.signal")
    ap.add_argument("--from", dest="lo", type=int, default=201)
    ap.add_argument("--to", dest="hi", type=int, default=300)
    a = ap.parse_args()
    rows = []
    for d in a.sweeps:
        if not os.path.isfile(os.path.join(d, "tasks.tsv")):
            print(f"sanity_gate: {d}: not a sweep folder (no tasks.tsv)", file=sys.stderr)
            return 2
        for point, (label, seeds) in points(d).items():
            if a.signal and f'learning.signal="{a.signal}"' not in label:
                continue
            scores, visible = [], []
            for s in seeds:
                path = os.path.join(d, "points", point, f"seed-{s}", "trials.csv")
                if not os.path.isfile(os.path.join(d, "points", point, f"seed-{s}", "summary.json")):
                    continue
                sc, vi = window_means(path, a.lo, a.hi)
                scores.append(sc)
                visible.append(vi)
            if not scores:
                continue
            passing = sum(s >= SCORE_BAR for s in scores)
            med_vis = statistics.median(visible)
            ok = passing >= SEEDS_BAR and med_vis >= VISIBLE_BAR and len(scores) >= 10
            rows.append((passing, statistics.median(scores), med_vis, len(scores), ok, label, os.path.basename(d)))
    rows.sort(key=lambda r: (-r[0], -r[1]))
    print(f"| point | seeds | seeds with score >= {SCORE_BAR:.2f} | median score | median visible | gate |")
    print("| --- | --- | --- | --- | --- | --- |")
    for passing, med, vis, n, ok, label, sweep in rows:
        print(f"| {sweep}: {label} | {n} | {passing} | {med:.3f} | {vis:.3f} | {'pass' if ok else 'fail'} |")
    passed = [r for r in rows if r[4]]
    if passed:
        best = max(passed, key=lambda r: (r[0], r[1], r[2]))
        print(f"\nbest passing point: {best[6]}: {best[5]} (median score {best[1]:.3f}, visible {best[2]:.3f})")
    else:
        print("\nno point passes the gate")
    return 0


if __name__ == "__main__":
    sys.exit(main())
