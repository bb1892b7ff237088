#!/usr/bin/env python3
"""The experiments of docs/drives.md (docs/how-to/drives.md): does curiosity help a robot that must feed
itself, or distract it? configs/homeostasis.toml (a mobile robot, the paper's wall, the wall-following decoy
without legs, three food sources, drives on) under the `drives` signal alone, `error-centroid` alone, `mix`es
of both at three ratios, and motor learning off; crbp and the actor-critic; then the same with the decoy
removed. With --extra also `prediction-error` alone, its mixes with drives at 1:1 and 3:1, and the hand-coded
forager (the ceiling); with --signals also the other four internal signals (error-magnitude-centroid,
progress-centroid, learning-progress, rnd) alone and mixed with drives at 1:1 and 3:1; --learners adds ppo.

Each run is `autotelic run` (C++ speed); its trials.csv gives, per seed: over the last 100 trials the means of
energy_mean, starving, meals, bumps, distance_m, attention on the decoy and on food (the three foods'
attention_ summed), and over the run the trial by which the first 5 meals were eaten. Each run's numbers go
to OUT/NAME/LEARNER/seed-K.json (a second call resumes); the tables (median and quartiles over seeds, and a
two-sided permutation test of the medians of each condition against `drives` alone and against motor
learning off) go to OUT/tables.md.

Usage: scripts/drives_study.py [OUT_DIR] [--seeds N] [--trials N] [--jobs N] [--bin AUTOTELIC] [--only NAME,..]
       [--learners crbp,actor-critic,ppo] [--extra] [--signals]
(default OUT_DIR runs/drives, the binary build/bin/autotelic; scripts/build first)."""

import argparse
import csv
import json
import multiprocessing
import os
import pathlib
import random
import shutil
import statistics
import subprocess
import sys
import tempfile

ROOT = pathlib.Path(__file__).resolve().parent.parent
CONFIG = "configs/homeostasis.toml"

MIX = {"learning.signal": "mix"}
NO_DECOY = {"body.decoy.enabled": "false"}
# name: (overrides, the experiment it answers). Ratios are drives : error-centroid.
BASE = {
    "drives": {"learning.signal": "drives"},
    "error-centroid": {"learning.signal": "error-centroid"},
    "mix-1:1": dict(MIX, **{"signal.mix.drives": 1.0, "signal.mix.error-centroid": 1.0}),
    "mix-3:1": dict(MIX, **{"signal.mix.drives": 3.0, "signal.mix.error-centroid": 1.0}),
    "mix-1:3": dict(MIX, **{"signal.mix.drives": 1.0, "signal.mix.error-centroid": 3.0}),
    "off": {"learning.signal": "drives"},  # plus each learner's motor-off rates
}
EXTRA = {
    "prediction-error": {"learning.signal": "prediction-error"},
    "mix-pe-1:1": dict(MIX, **{"signal.mix.drives": 1.0, "signal.mix.prediction-error": 1.0,
                               "signal.mix.error-centroid": 0.0}),
    "mix-pe-3:1": dict(MIX, **{"signal.mix.drives": 3.0, "signal.mix.prediction-error": 1.0,
                               "signal.mix.error-centroid": 0.0}),
    "forager": {"run.controller": "forager"},  # the ceiling: no learner
}
# The other internal signals, each alone and mixed with drives (error-centroid's weight 0 in the mix).
SIGNALS = {}
for sig in ("error-magnitude-centroid", "progress-centroid", "learning-progress", "rnd"):
    SIGNALS[sig] = {"learning.signal": sig}
    for w in (1, 3):
        SIGNALS[f"mix-{sig}-{w}:1"] = dict(MIX, **{"signal.mix.drives": float(w), f"signal.mix.{sig}": 1.0,
                                                   "signal.mix.error-centroid": 0.0})
CONDITIONS = {}
for name, sets in {**BASE, **EXTRA, **SIGNALS}.items():
    CONDITIONS[name] = (sets, 1)
    CONDITIONS["nodecoy-" + name] = (dict(sets, **NO_DECOY), 3)
MOTOR_OFF = {"crbp": {"learning.eta_reward": 0.0, "learning.eta_punish": 0.0}, "actor-critic": {"ac.eta_actor": 0.0},
             "ppo": {"ppo.lr": 0.0}}
LEARNERS = {"crbp": {}, "actor-critic": {"learning.learner": "actor-critic"}, "ppo": {"learning.learner": "ppo"}}
LAST = 100  # trials the late measures average over
FIRST_MEALS = 5
MEASURES = ["energy", "starving", "meals", "bumps", "distance", "att_decoy", "att_food", "first5"]


def overrides(name, learner):
    sets, _ = CONDITIONS[name]
    out = dict(sets)
    out.update(LEARNERS[learner])
    if name.endswith("off"):
        out.update(MOTOR_OFF[learner])
    return out


def value(v):
    if isinstance(v, bool):
        return "true" if v else "false"
    return str(v)


def measure(rows, trials):
    late = rows[-LAST:]
    mean = lambda key: statistics.fmean(float(r[key]) for r in late)
    food = [k for k in rows[0] if k.startswith("attention_food")]
    meals, first5 = 0, trials + 1  # never: one past the run
    for r in rows:
        meals += int(r["meals"])
        if meals >= FIRST_MEALS:
            first5 = int(r["trial"])
            break
    return {
        "energy": mean("energy_mean"),
        "starving": mean("starving"),
        "meals": mean("meals"),
        "bumps": mean("bumps"),
        "distance": mean("distance_m"),
        "att_decoy": mean("attention_decoy") if "attention_decoy" in rows[0] else float("nan"),
        "att_food": statistics.fmean(sum(float(r[k]) for k in food) for r in late),
        "first5": first5,
    }


def run_one(job):
    binary, out, name, learner, seed, trials = job
    path = out / name / learner / f"seed-{seed}.json"
    if path.exists():
        return
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = pathlib.Path(tempfile.mkdtemp(prefix="drives-"))
    try:
        cmd = [binary, "run", str(ROOT / CONFIG), "--out", str(tmp / "run"), "--seed", str(seed),
               "--trials", str(trials), "--set", "record.trials="]
        for k, v in overrides(name, learner).items():
            cmd += ["--set", f"{k}={value(v)}"]
        subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
        with open(tmp / "run" / "trials.csv") as f:
            rows = list(csv.DictReader(f))
        result = measure(rows, trials)
        result["command"] = " ".join(cmd[:2] + [CONFIG] + cmd[3:4] + ["DIR"] + cmd[5:])
        tmp_json = path.with_suffix(".tmp")
        tmp_json.write_text(json.dumps(result, indent=1))
        os.replace(tmp_json, path)
    finally:
        shutil.rmtree(tmp, ignore_errors=True)


def permutation_p(a, b, rounds=20000, seed=1):
    """Two-sided permutation test of the difference of medians."""
    rng = random.Random(seed)
    observed = abs(statistics.median(a) - statistics.median(b))
    pool = list(a) + list(b)
    hits = 0
    for _ in range(rounds):
        rng.shuffle(pool)
        if abs(statistics.median(pool[:len(a)]) - statistics.median(pool[len(a):])) >= observed - 1e-12:
            hits += 1
    return (hits + 1) / (rounds + 1)


def summary(xs):
    q = statistics.quantiles(xs, n=4, method="inclusive") if len(xs) > 1 else [xs[0]] * 3
    return f"{statistics.median(xs):.3g} [{q[0]:.3g}, {q[2]:.3g}]"


def tables(out, seeds, learners):
    lines = ["# Drives study (scripts/drives_study.py)", "",
             f"Medians [quartiles] over {seeds} seeds; late = the last {LAST} trials; first5 = the trial by which "
             f"the first {FIRST_MEALS} meals were eaten. p: permutation test of the medians against `drives` "
             "alone (p_drives) and against motor learning off (p_off), same learner and world.", ""]
    for learner in learners:
        for world, prefix in (("with the decoy", ""), ("without the decoy", "nodecoy-")):
            lines += [f"## {learner}, {world}", "",
                      "| condition | " + " | ".join(MEASURES) + " |", "|---" * (len(MEASURES) + 1) + "|"]
            data = {}
            for name in {**BASE, **EXTRA, **SIGNALS}:
                got = [json.loads((out / (prefix + name) / learner / f"seed-{k}.json").read_text())
                       for k in range(1, seeds + 1)
                       if (out / (prefix + name) / learner / f"seed-{k}.json").exists()]
                if got:
                    data[name] = got
            for name, got in data.items():
                cells = [summary([g[m] for g in got]) for m in MEASURES]
                lines.append(f"| {name} ({len(got)}) | " + " | ".join(cells) + " |")
            lines.append("")
            for control in ("drives", "off"):
                if control not in data:
                    continue
                lines.append(f"p against {control}:")
                for name, got in data.items():
                    if name == control:
                        continue
                    ps = [permutation_p([g[m] for g in got], [g[m] for g in data[control]]) for m in MEASURES
                          if all(g[m] == g[m] for g in got)]
                    names = [m for m in MEASURES if all(g[m] == g[m] for g in got)]
                    lines.append(f"- {name}: " + ", ".join(f"{m} {p:.3f}" for m, p in zip(names, ps)))
                lines.append("")
    (out / "tables.md").write_text("\n".join(lines) + "\n")


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("out", nargs="?", default="runs/drives")
    ap.add_argument("--seeds", type=int, default=10)
    ap.add_argument("--trials", type=int, default=1000)
    ap.add_argument("--jobs", type=int, default=os.cpu_count())
    ap.add_argument("--bin", default=str(ROOT / "build" / "bin" / "autotelic"))
    ap.add_argument("--only", default="")
    ap.add_argument("--learners", default="crbp,actor-critic")
    ap.add_argument("--extra", action="store_true", help="also prediction-error, its mixes and the forager")
    ap.add_argument("--signals", action="store_true", help="also the other four internal signals and mixes")
    a = ap.parse_args()
    learners = [l for l in a.learners.split(",") if l]
    if not learners or set(learners) - set(LEARNERS):
        sys.exit(f"drives_study.py: --learners: names among {', '.join(LEARNERS)} (got {a.learners!r})")
    if a.seeds < 1 or a.trials < LAST or a.jobs < 1:
        sys.exit(f"drives_study.py: --seeds and --jobs must be >= 1 and --trials >= {LAST}")
    extra = set(EXTRA) | {"nodecoy-" + n for n in EXTRA}
    signals = set(SIGNALS) | {"nodecoy-" + n for n in SIGNALS}
    if a.only:
        names = [n for n in CONDITIONS if n in a.only.split(",")]
    else:
        names = [n for n in CONDITIONS if (a.extra or n not in extra) and (a.signals or n not in signals)]
    unknown = set(a.only.split(",")) - set(CONDITIONS) if a.only else set()
    if unknown:
        sys.exit(f"drives_study.py: unknown condition(s) {', '.join(sorted(unknown))}")
    out = pathlib.Path(a.out)
    jobs = [(a.bin, out, n, l, k, a.trials) for n in names for l in learners for k in range(1, a.seeds + 1)]
    with multiprocessing.Pool(a.jobs) as pool:
        for _ in pool.imap_unordered(run_one, jobs):
            pass
    tables(out, a.seeds, learners)
    print((out / "tables.md").read_text())


if __name__ == "__main__":
    main()
