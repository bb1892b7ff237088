#!/usr/bin/env python3
"""Where the robot looked: per body, the mean of attention_NAME (and in_view_NAME) of each seed over trial
windows, then the median and interquartile range across seeds (docs/how-to/run-folder.md).

Usage: scripts/attention.py RUN_DIR [FROM-TO ...]   (RUN_DIR: a run folder or a folder of seed-K/ folders;
default windows: the first, middle and last tenth of the run). Standard library only."""

import csv
import pathlib
import statistics
import sys


def runs(root: pathlib.Path):
    if (root / "trials.csv").exists():
        return [root]
    return sorted((d for d in root.iterdir() if (d / "trials.csv").exists()),
                  key=lambda d: int(d.name.split("-")[-1]) if d.name.split("-")[-1].isdigit() else 0)


def quartiles(v):
    if len(v) == 1:
        return v[0], v[0], v[0]
    q = statistics.quantiles(v, n=4, method="inclusive")
    return q[0], statistics.median(v), q[2]


def main() -> int:
    if len(sys.argv) < 2:
        print(__doc__, file=sys.stderr)
        return 2
    root = pathlib.Path(sys.argv[1])
    folders = runs(root)
    if not folders:
        print(f"attention.py: {root}: no trials.csv", file=sys.stderr)
        return 2
    tables = []
    for f in folders:
        with open(f / "trials.csv", newline="") as fh:
            tables.append(list(csv.DictReader(fh)))
    n = len(tables[0])
    bodies = [c[len("attention_"):] for c in tables[0][0] if c.startswith("attention_")]
    windows = []
    for w in sys.argv[2:]:
        a, b = (int(x) for x in w.split("-"))
        windows.append((a, b))
    if not windows:
        tenth = max(1, n // 10)
        windows = [(1, tenth), (n // 2 - tenth // 2 + 1, n // 2 + tenth - tenth // 2), (n - tenth + 1, n)]
    print(f"{root}: {len(tables)} seeds, {n} trials; per body, the mean over the window of each seed, then "
          "median [IQR] across seeds")
    print()
    print("| trials | " + " | ".join(f"attention {b}" for b in bodies) + " | " +
          " | ".join(f"in view {b}" for b in bodies) + " | score |")
    print("|---|" + "---|" * (2 * len(bodies) + 1))
    for a, b in windows:
        cells = []
        for kind in ("attention_", "in_view_"):
            for body in bodies:
                per_seed = [statistics.mean(float(r[kind + body]) for r in t[a - 1:b]) for t in tables]
                q1, med, q3 = quartiles(per_seed)
                cells.append(f"{med:.3f} [{q1:.3f}, {q3:.3f}]")
        per_seed = [statistics.mean(float(r["score"]) for r in t[a - 1:b]) for t in tables]
        q1, med, q3 = quartiles(per_seed)
        cells.append(f"{med:.3f} [{q1:.3f}, {q3:.3f}]")
        print(f"| {a}-{b} | " + " | ".join(cells) + " |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
