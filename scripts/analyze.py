#!/usr/bin/env python3
"""Summarises run folders (trials.csv) across seeds, side by side with the paper's figures.

Usage: scripts/analyze.py RUN_DIR_OR_SEEDS_DIR... [--markdown] [--label NAME]
A folder holding seed-K/ folders counts as all of them. Standard library only.
"""
import csv
import math
import os
import statistics
import sys


def run_dirs(paths):
    out = []
    for p in paths:
        if os.path.isfile(os.path.join(p, "trials.csv")):
            out.append(p)
        else:
            kids = sorted((d for d in os.listdir(p) if d.startswith("seed-")), key=lambda d: int(d[5:]))
            out.extend(os.path.join(p, d) for d in kids if os.path.isfile(os.path.join(p, d, "trials.csv")))
    return out


def read_trials(d):
    with open(os.path.join(d, "trials.csv"), newline="") as f:
        rows = list(csv.DictReader(f))
    num = lambda r, k: float(r[k]) if r[k] != "" else math.nan
    return {k: [num(r, k) for r in rows] for k in rows[0].keys()}


def moving_average(xs, n=5):
    return [statistics.fmean(xs[max(0, i - n + 1): i + 1]) for i in range(len(xs))]


def around(xs, trial, half=5):
    """Mean of trials trial-half..trial+half (1-based), or nan past the end."""
    lo, hi = max(1, trial - half), min(len(xs), trial + half)
    return statistics.fmean(xs[lo - 1: hi]) if lo <= hi and trial <= len(xs) else math.nan


def first_pass(xs, level):
    for i, x in enumerate(xs):
        if x >= level:
            return i + 1
    return None


def summarise(d):
    t = read_trials(d)
    score, visible, tss = t["score"], t["visible"], t["tss"]
    ma = moving_average(score)
    ma_vis = moving_average(visible)
    peak_i = max(range(len(ma)), key=lambda i: ma[i])
    tss_valid = [x for x in tss if not math.isnan(x)]
    n = len(score)
    early = statistics.fmean(tss_valid[: max(1, n // 10)]) if tss_valid else math.nan
    late = statistics.fmean(tss_valid[-max(1, n // 10):]) if tss_valid else math.nan
    return {
        "dir": d,
        "trials": n,
        "score_1": score[0],
        "score_by10": statistics.fmean(score[:10]),
        "score_at10": ma[min(9, n - 1)],
        "vis_at10": ma_vis[min(9, n - 1)],
        "first_ma_08": first_pass(ma, 0.8),
        "peak_ma": ma[peak_i],
        "peak_trial": peak_i + 1,
        "s150": around(score, 150),
        "s500": around(score, 500),
        "s2000": around(score, 2000),
        "v150": around(visible, 150),
        "v2000": around(visible, 2000),
        "vis_mean": statistics.fmean(visible),
        "ma_vis_at_peak": ma_vis[peak_i],
        "tss_early": early,
        "tss_late": late,
        "score_mean": statistics.fmean(score),
    }


def fmt(x, digits=3):
    if x is None:
        return "never"
    if isinstance(x, float) and math.isnan(x):
        return "-"
    return f"{x:.{digits}f}" if isinstance(x, float) else str(x)


def median(xs):
    xs = [x for x in xs if x is not None and not (isinstance(x, float) and math.isnan(x))]
    return statistics.median(xs) if xs else math.nan


def main(argv):
    md = "--markdown" in argv
    args = [a for a in argv if not a.startswith("--")]
    dirs = run_dirs(args)
    if not dirs:
        print("analyze: no run folders with trials.csv in " + " ".join(args), file=sys.stderr)
        return 2
    rows = [summarise(d) for d in dirs]
    cols = ["score_1", "score_at10", "vis_at10", "first_ma_08", "peak_ma", "peak_trial", "s150", "s500",
            "s2000", "v150", "v2000", "vis_mean", "tss_early", "tss_late"]
    sep = " | " if md else "  "
    head = ["run"] + cols
    if md:
        print("| " + " | ".join(head) + " |")
        print("|" + "---|" * len(head))
    else:
        print(sep.join(head))
    for r in rows:
        cells = [os.path.basename(r["dir"].rstrip("/"))] + [fmt(r[c]) for c in cols]
        print(("| " + " | ".join(cells) + " |") if md else sep.join(cells))
    med = ["median"] + [fmt(median([r[c] for r in rows])) for c in cols]
    print(("| " + " | ".join(med) + " |") if md else sep.join(med))
    reached = sum(1 for r in rows if r["first_ma_08"] is not None)
    print(f"\nseeds whose 5-trial moving average of score reaches 0.80: {reached} of {len(rows)}")
    within10 = sum(1 for r in rows if r["first_ma_08"] is not None and r["first_ma_08"] <= 10)
    print(f"... within 10 trials: {within10} of {len(rows)}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
