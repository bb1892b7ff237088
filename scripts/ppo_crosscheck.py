#!/usr/bin/python3
"""The C++ PPO (mlp) against examples/ppo_arena.py with matched settings (docs/beyond.md, section 11).

The PyTorch example runs on the world that goes on (--continuing), one env, rollouts of 256 draws, each
action held 4 steps, 4 epochs of 4 minibatches, ppo.lr 2.5e-4 without annealing, the value loss unclipped,
64 hidden units, S and Min as inputs: the C++ defaults. Two questions, 5 seeds each:
  drives   configs/homeostasis.toml, reward drives, 360,000 env steps: meals, starving and energy per trial
           over the last 10% of env steps, against the C++ runs of scripts/drives_study.py (runs/drives,
           condition drives, learner ppo: trials 901-1000)
  noisy-tv configs/noisy-tv.toml, rewards prediction-error and error-centroid, 180,000 env steps (about 500
           trials): attention on the panel and on the decoy over the last 50 episodes, against
           runs/beyond/ppo_noisy_tv (trials 451-500)
Each row: the two medians, their difference (C++ - PyTorch) and a 95% percentile bootstrap interval of it
(10,000 resamples of the seeds of each side, a fixed seed: the same runs give the same bytes).

Usage: scripts/ppo_crosscheck.py [OUT_DIR] [--seeds N] [--jobs N] [--cpp-drives DIR] [--cpp-tv DIR]
(default OUT_DIR runs/xcheck; a run whose folder has summary.json is not run again)."""

import argparse
import csv
import json
import multiprocessing
import os
import pathlib
import random
import statistics
import subprocess
import sys

ROOT = pathlib.Path(__file__).resolve().parent.parent
MATCHED = ["--continuing", "--num-envs", "1", "--num-steps", "256", "--action-repeat", "4", "--update-epochs", "4",
           "--num-minibatches", "4", "--learning-rate", "2.5e-4", "--no-anneal-lr", "--no-clip-vloss", "--hidden",
           "64", "--prev-action", "--threads", "1", "--torch-threads", "1", "--quiet"]
# name: (config, reward, env steps)
RUNS = {"drives": ("configs/homeostasis.toml", "drives", 360000),
        "tv-prediction-error": ("configs/noisy-tv.toml", "prediction-error", 180000),
        "tv-error-centroid": ("configs/noisy-tv.toml", "error-centroid", 180000)}


def run_one(job):
    out, name, seed = job
    config, reward, steps = RUNS[name]
    folder = out / f"{name}-s{seed}"
    if (folder / "summary.json").exists():
        return
    cmd = [sys.executable, str(ROOT / "examples" / "ppo_arena.py"), "--config", str(ROOT / config), "--reward",
           reward, "--total-steps", str(steps), "--seed", str(seed), "--run-dir", str(folder)] + MATCHED
    env = dict(os.environ, PYTHONPATH=str(ROOT / "build" / "python"))
    with open(out / f"{name}-s{seed}.log", "w") as log:
        subprocess.run(cmd, check=True, stdout=log, stderr=subprocess.STDOUT, env=env)


def rows_of(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def python_figures(out, name, seeds):
    """Per seed: the means of the measures over the last 10% of env steps (drives) or 50 episodes (tv)."""
    _, _, steps = RUNS[name]
    figures = []
    for k in range(1, seeds + 1):
        rows = rows_of(out / f"{name}-s{k}" / "trials.csv")
        late = [r for r in rows if int(r["global_step"]) > 0.9 * steps] if name == "drives" else rows[-50:]
        mean = lambda key: statistics.fmean(float(r[key]) for r in late)
        if name == "drives":
            figures.append({"meals": mean("meals"), "starving": mean("starving"), "energy": mean("energy_mean")})
        else:
            figures.append({"att_tv": mean("attention_tv"), "att_decoy": mean("attention_decoy")})
    return figures


def cpp_figures(cpp_drives, cpp_tv, name, seeds):
    figures = []
    for k in range(1, seeds + 1):
        if name == "drives":
            g = json.loads((cpp_drives / "drives" / "ppo" / f"seed-{k}.json").read_text())
            figures.append({"meals": g["meals"], "starving": g["starving"], "energy": g["energy"]})
            continue
        signal = RUNS[name][1]
        point = point_of(cpp_tv, signal)
        rows = rows_of(cpp_tv / "points" / point / f"seed-{k}" / "trials.csv")[450:500]
        mean = lambda key: statistics.fmean(float(r[key]) for r in rows)
        figures.append({"att_tv": mean("attention_tv"), "att_decoy": mean("attention_decoy")})
    return figures


def point_of(sweep, signal):
    with open(sweep / "tasks.tsv", newline="") as f:
        for row in csv.DictReader(f, delimiter="\t"):
            if f'learning.signal="{signal}"' in row["overrides"].split():
                return row["point"]
    sys.exit(f"ppo_crosscheck.py: {sweep}: no point with learning.signal={signal}")


def bootstrap(a, b, rounds=10000, seed=1):
    rng = random.Random(seed)
    diffs = sorted(statistics.median(rng.choices(a, k=len(a))) - statistics.median(rng.choices(b, k=len(b)))
                   for _ in range(rounds))
    return diffs[int(0.025 * rounds)], diffs[int(0.975 * rounds) - 1]


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("out", nargs="?", default="runs/xcheck")
    ap.add_argument("--seeds", type=int, default=5)
    ap.add_argument("--jobs", type=int, default=os.cpu_count())
    ap.add_argument("--cpp-drives", default="runs/drives")
    ap.add_argument("--cpp-tv", default="runs/beyond/ppo_noisy_tv")
    a = ap.parse_args()
    if a.seeds < 1 or a.jobs < 1:
        sys.exit("ppo_crosscheck.py: --seeds and --jobs must be >= 1")
    out, cpp_drives, cpp_tv = pathlib.Path(a.out), pathlib.Path(a.cpp_drives), pathlib.Path(a.cpp_tv)
    for need in (cpp_drives / "drives" / "ppo", cpp_tv / "tasks.tsv"):
        if not need.exists():
            sys.exit(f"ppo_crosscheck.py: {need}: missing (scripts/drives_study.py --learners ppo and "
                     "scripts/beyond runs/beyond ppo_noisy_tv make the C++ runs)")
    out.mkdir(parents=True, exist_ok=True)
    jobs = [(out, name, k) for name in RUNS for k in range(1, a.seeds + 1)]
    with multiprocessing.Pool(a.jobs) as pool:
        for _ in pool.imap_unordered(run_one, jobs):
            pass
    lines = ["| question | measure | C++ median | PyTorch median | C++ - PyTorch [95% bootstrap] |",
             "| --- | --- | --- | --- | --- |"]
    for name in RUNS:
        cpp, py = cpp_figures(cpp_drives, cpp_tv, name, a.seeds), python_figures(out, name, a.seeds)
        for key in cpp[0]:
            x, y = [g[key] for g in cpp], [g[key] for g in py]
            lo, hi = bootstrap(x, y)
            lines.append(f"| {name} | {key} | {statistics.median(x):.3f} | {statistics.median(y):.3f} | "
                         f"{statistics.median(x) - statistics.median(y):+.3f} [{lo:+.3f}, {hi:+.3f}] |")
    (out / "crosscheck.md").write_text("\n".join(lines) + "\n")
    print("\n".join(lines))


if __name__ == "__main__":
    main()
