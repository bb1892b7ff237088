#!/usr/bin/env python3
"""The PPO results of docs/python.md: examples/ppo_arena.py with its defaults, 3 seeds each.

1. reward "score" in the paper's world: when the running mean score of 32 episodes first reaches 0.8 (env
   steps, wall time), and score and visible over the last tenth of the episodes.
2. rewards "prediction-error", "rnd", "learning-progress" and "none" in noisy-tv: attention on the panel and
   on the decoy over the first and the last tenth of the episodes.
3. reward "error-centroid" in the paper's world: score and visible, first and last tenth.

Each run writes OUT/NAME-sSEED.csv (one row per episode) and .png; a run whose CSV exists is not run again,
so a stopped study goes on where it was. The tables go to stdout and OUT/tables.md.

Usage: PYTHONPATH=build/python /usr/bin/python3 scripts/ppo_study.py [--out runs/ppo] [--seeds 1,2,3]
"""

import argparse
import csv
import pathlib
import subprocess
import sys

import numpy as np

ROOT = pathlib.Path(__file__).resolve().parents[1]
WINDOW, TARGET = 32, 0.8
TV_REWARDS = ["prediction-error", "rnd", "learning-progress", "none"]


def studies(steps_paper: int, steps_tv: int) -> list:
    """(name, flags) of every run kind."""
    tv = str(ROOT / "configs" / "noisy-tv.toml")
    out = [("score", ["--reward", "score", "--total-steps", str(steps_paper)])]
    out += [(f"tv-{r}", ["--reward", r, "--config", tv, "--total-steps", str(steps_tv)]) for r in TV_REWARDS]
    out.append(("error-centroid", ["--reward", "error-centroid", "--total-steps", str(steps_paper)]))
    return out


def read(path: pathlib.Path) -> dict:
    with path.open() as f:
        rows = list(csv.DictReader(f))
    return {k: np.array([float(r[k]) for r in rows]) for k in rows[0]}


def tenths(values: np.ndarray) -> tuple:
    """The means over the first and the last tenth of the episodes."""
    k = max(1, len(values) // 10)
    return float(values[:k].mean()), float(values[-k:].mean())


def reached(run: dict):
    """(env steps, wall s) where the running mean score of WINDOW episodes first reaches TARGET, or None."""
    s = run["score"]
    for k in range(WINDOW - 1, len(s)):
        if s[k + 1 - WINDOW:k + 1].mean() >= TARGET:
            return int(run["global_step"][k]), float(run["wall_s"][k])
    return None


def med(values) -> str:
    v = np.asarray(values, dtype=float)
    return f"{np.median(v):.3f} [{v.min():.3f}-{v.max():.3f}]"


def tables(out: pathlib.Path, seeds: list) -> str:
    lines = []
    runs = {name: [read(out / f"{name}-s{s}.csv") for s in seeds] for name in
            ["score", "error-centroid"] + [f"tv-{r}" for r in TV_REWARDS]}
    lines += [f"### 1. reward \"score\", the paper's world ({len(seeds)} seeds)", "",
              "| seed | env steps to 0.8 | wall s to 0.8 | episodes | score, last tenth | visible, last tenth |",
              "| --- | --- | --- | --- | --- | --- |"]
    for s, run in zip(seeds, runs["score"]):
        r = reached(run)
        lines.append(f"| {s} | {r[0] if r else 'never'} | {f'{r[1]:.1f}' if r else '-'} | {len(run['score'])} | "
                     f"{tenths(run['score'])[1]:.3f} | {tenths(run['visible'])[1]:.3f} |")
    lines += ["", f"### 2. noisy-tv: attention by reward ({len(seeds)} seeds; median [min-max] of the per-seed means)",
              "", "| reward | att. tv, first tenth | att. tv, last tenth | att. decoy, first tenth | "
              "att. decoy, last tenth | score, last tenth |", "| --- | --- | --- | --- | --- | --- |"]
    for r in TV_REWARDS:
        rs = runs[f"tv-{r}"]
        tv = [tenths(x["attention_tv"]) for x in rs]
        decoy = [tenths(x["attention_decoy"]) for x in rs]
        lines.append(f"| {r} | {med([a for a, _ in tv])} | {med([b for _, b in tv])} | {med([a for a, _ in decoy])} | "
                     f"{med([b for _, b in decoy])} | {med([tenths(x['score'])[1] for x in rs])} |")
    lines += ["", f"### 3. reward \"error-centroid\", the paper's world ({len(seeds)} seeds)", "",
              "| seed | score, first tenth | score, last tenth | visible, first tenth | visible, last tenth | "
              "env steps to 0.8 |", "| --- | --- | --- | --- | --- | --- |"]
    for s, run in zip(seeds, runs["error-centroid"]):
        (s0, s1), (v0, v1), r = tenths(run["score"]), tenths(run["visible"]), reached(run)
        lines.append(f"| {s} | {s0:.3f} | {s1:.3f} | {v0:.3f} | {v1:.3f} | {r[0] if r else 'never'} |")
    return "\n".join(lines) + "\n"


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--out", default=str(ROOT / "runs" / "ppo"))
    p.add_argument("--seeds", default="1,2,3")
    p.add_argument("--steps-paper", type=int, default=300_000, help="env steps of the paper-world runs")
    p.add_argument("--steps-tv", type=int, default=500_000, help="env steps of the noisy-tv runs")
    p.add_argument("--tables-only", action="store_true")
    args = p.parse_args(argv)
    out = pathlib.Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    seeds = [int(s) for s in args.seeds.split(",")]
    if not args.tables_only:
        for name, flags in studies(args.steps_paper, args.steps_tv):
            for s in seeds:
                csv_path = out / f"{name}-s{s}.csv"
                if csv_path.exists():
                    continue
                tmp = csv_path.with_suffix(".csv.tmp")
                cmd = [sys.executable, str(ROOT / "examples" / "ppo_arena.py"), "--quiet", "--seed", str(s),
                       "--out", str(tmp), "--plot", str(out / f"{name}-s{s}.png"), *flags]
                print(" ".join(cmd[1:]), flush=True)
                done = subprocess.run(cmd, capture_output=True, text=True)
                if done.returncode != 0:
                    sys.stderr.write(done.stdout + done.stderr)
                    return done.returncode
                print(done.stdout.strip().splitlines()[-2:], flush=True)
                tmp.rename(csv_path)  # a run is done when its CSV has its name
    text = tables(out, seeds)
    (out / "tables.md").write_text(text)
    print(text)
    return 0


if __name__ == "__main__":
    sys.exit(main())
