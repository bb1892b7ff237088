#!/usr/bin/env python3
"""Summarises run folders (trials.csv) across seeds, side by side with the paper's figures.

Usage: scripts/analyze.py RUN_DIR_OR_SEEDS_DIR... [--markdown] [--label NAME]
A folder holding seed-K/ folders counts as all of them. Standard library only.

MA5 is the mean score of 5 trials, trials t-4..t, defined from trial 5 on. The peak MA5, its trial and the
first trial whose MA5 reaches 0.80 are `autotelic report --ma5`'s (the program at $AUTOTELIC, else
build/bin/autotelic), so that the rule lives in the program alone; the MA5s at trial 10 and at the peak are
of full windows too.
"""
import csv
import math
import os
import statistics
import subprocess
import sys

AUTOTELIC = os.environ.get("AUTOTELIC") or os.path.join(os.path.dirname(os.path.abspath(__file__)), "..",
                                                        "build", "bin", "autotelic")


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
    """The mean of xs[i-n+1..i] for each i, nan before a full window (as the program's MA5)."""
    return [statistics.fmean(xs[i - n + 1: i + 1]) if i >= n - 1 else math.nan for i in range(len(xs))]


def fail(message):
    """Bad input (a folder the program refuses, or no program): the message on stderr, exit code 2."""
    print(message, file=sys.stderr)
    sys.exit(2)


def program_ma5(d):
    """`autotelic report --ma5` of one run folder: (peak MA5 or nan, its trial or 0, first trial >= 0.80 or
    0)."""
    try:
        out = subprocess.run([AUTOTELIC, "report", "--ma5", d], capture_output=True, text=True)
    except OSError as e:
        fail(f"analyze: cannot run {AUTOTELIC} ({e.strerror}); build it with scripts/build or set AUTOTELIC")
    if out.returncode != 0:
        fail(out.stderr.strip() or f"analyze: {AUTOTELIC} report --ma5 {d} failed")
    row = next(csv.DictReader(out.stdout.splitlines()))
    peak = float(row["peak_ma5"]) if row["peak_ma5"] else math.nan
    return peak, int(row["peak_trial"]), int(row["first_ma5_080"])


def around(xs, trial, half=5):
    """Mean of trials trial-half..trial+half (1-based), or nan past the end."""
    lo, hi = max(1, trial - half), min(len(xs), trial + half)
    return statistics.fmean(xs[lo - 1: hi]) if lo <= hi and trial <= len(xs) else math.nan


def summarise(d):
    t = read_trials(d)
    score, visible, tss = t["score"], t["visible"], t["tss"]
    ma = moving_average(score)
    ma_vis = moving_average(visible)
    peak_ma, peak_trial, first_08 = program_ma5(d)
    peak_i = peak_trial - 1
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
        "first_ma_08": first_08 if first_08 > 0 else None,
        "peak_ma": peak_ma,
        "peak_trial": peak_trial if peak_trial > 0 else None,
        "s150": around(score, 150),
        "s500": around(score, 500),
        "s2000": around(score, 2000),
        "v150": around(visible, 150),
        "v2000": around(visible, 2000),
        "vis_mean": statistics.fmean(visible),
        "ma_vis_at_peak": ma_vis[peak_i] if peak_trial > 0 else math.nan,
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
