#!/usr/bin/python3
"""Energy and meals per trial of PPO under the drives (docs/drives.md): one line per condition, the median over
seeds of each trial's energy_mean and meals, in windows of 20 trials, with the interquartile band. It also
prints, for every condition folder in DIR, the trial by which each seed first eats a meal a trial over 20
trials in a row ("fed by"; one past the run: never), its median and range, and the permutation test of its
median against drives alone (scripts/drives_study.py's).

Each condition is a `autotelic run --seeds 1-10` folder of configs/homeostasis.toml with learning.learner =
"ppo" (the first five: drives alone, the 1:1 mix with error-centroid, rnd alone, motor learning off, the
forager), made by:

    C=configs/homeostasis.toml; R="build/bin/autotelic run $C --set learning.learner=ppo --set record.trials="
    $R --set learning.signal=drives --seeds 1-10 --out runs/drives-fig/drives
    $R --set learning.signal=mix --seeds 1-10 --out runs/drives-fig/mix-1:1
    $R --set learning.signal=rnd --seeds 1-10 --out runs/drives-fig/rnd
    $R --set learning.signal=drives --set ppo.lr=0 --seeds 1-10 --out runs/drives-fig/off
    $R --set run.controller=forager --seeds 1-10 --out runs/drives-fig/forager
    M="--set learning.signal=mix --set signal.mix.rnd=1 --set signal.mix.error-centroid=0"
    $R $M --set signal.mix.drives=1 --seeds 1-10 --out runs/drives-fig/mix-rnd-1:1   # "fed by" only
    $R $M --set signal.mix.drives=3 --seeds 1-10 --out runs/drives-fig/mix-rnd-3:1

Usage: scripts/drives_figure.py [DIR] [--out PNG]   (default DIR runs/drives-fig, PNG docs/img/drives-ppo.png)"""

import argparse
import csv
import pathlib
import statistics
import sys

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
from drives_study import permutation_p  # noqa: E402  (the medians' test of the drives tables)

WINDOW = 20
CONDITIONS = [("drives", "drives alone"), ("mix-1:1", "drives + error-centroid 1:1"), ("rnd", "rnd alone"),
              ("off", "motor learning off"), ("forager", "the forager (ceiling)")]


def series(folder, column):
    """Per seed, the means of `column` over consecutive windows of WINDOW trials."""
    out = []
    for seed in sorted(folder.glob("seed-*/summary.json"), key=lambda p: int(p.parent.name.split("-")[1])):
        with open(seed.parent / "trials.csv", newline="") as f:
            values = [float(r[column]) for r in csv.DictReader(f)]
        out.append([statistics.fmean(values[k:k + WINDOW]) for k in range(0, len(values) - WINDOW + 1, WINDOW)])
    return out


def fed_by(folder):
    """Per seed, the last trial of the first WINDOW trials in a row that average a meal a trial or more."""
    out = []
    for seed in sorted(folder.glob("seed-*/summary.json"), key=lambda p: int(p.parent.name.split("-")[1])):
        with open(seed.parent / "trials.csv", newline="") as f:
            meals = [float(r["meals"]) for r in csv.DictReader(f)]
        out.append(next((k + WINDOW for k in range(len(meals) - WINDOW + 1)
                         if statistics.fmean(meals[k:k + WINDOW]) >= 1.0), len(meals) + 1))
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("dir", nargs="?", default="runs/drives-fig")
    ap.add_argument("--out", default="docs/img/drives-ppo.png")
    a = ap.parse_args()
    root = pathlib.Path(a.dir)
    missing = [name for name, _ in CONDITIONS if not (root / name / "seed-1" / "trials.csv").exists()]
    if missing:
        sys.exit(f"drives_figure.py: {root}: no runs for {', '.join(missing)} (the commands are in --help)")
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(1, 2, figsize=(11, 4), constrained_layout=True)
    for ax, column, label in ((axes[0], "energy_mean", "energy (mean over the trial)"),
                              (axes[1], "meals", "meals a trial")):
        for name, title in CONDITIONS:
            per_seed = series(root / name, column)
            x = [(k + 0.5) * WINDOW for k in range(len(per_seed[0]))]
            cols = list(zip(*per_seed))
            med = [statistics.median(c) for c in cols]
            q = [statistics.quantiles(c, n=4, method="inclusive") for c in cols]
            line, = ax.plot(x, med, label=f"{title} ({len(per_seed)} seeds)")
            ax.fill_between(x, [v[0] for v in q], [v[2] for v in q], color=line.get_color(), alpha=0.15)
        ax.set_xlabel("trial")
        ax.set_ylabel(label)
        ax.grid(alpha=0.3)
    axes[1].axhline(1.2, color="gray", lw=0.8, ls="--")
    axes[1].text(10, 1.25, "1.2: balances the energy decay", color="gray", fontsize=8)
    axes[0].legend(fontsize=8, loc="upper right")
    fig.suptitle("PPO on configs/homeostasis.toml (with the decoy): median over seeds, windows of "
                 f"{WINDOW} trials, interquartile bands")
    fig.savefig(a.out, dpi=110)
    print(f"drives_figure.py: wrote {a.out}")
    base = fed_by(root / "drives")
    print("| condition | seeds | fed by (median) | range | p against drives |\n| --- | --- | --- | --- | --- |")
    for folder in sorted(p.parent.parent for p in root.glob("*/seed-1/summary.json")):
        got = fed_by(folder)
        p = "" if folder.name == "drives" else f"{permutation_p(got, base):.3f}"
        print(f"| {folder.name} | {len(got)} | {statistics.median(got):g} | {min(got)}-{max(got)} | {p} |")


if __name__ == "__main__":
    main()
