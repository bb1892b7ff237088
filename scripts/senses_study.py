#!/usr/bin/env python3
"""The experiments of docs/senses.md (docs/how-to/senses.md): the camera against camera + sonar fused by
bearing, a gray-0 walker the camera cannot see, the noisy TV with sonar, the compass and the robot's own
error as inputs, and the sonar's weight; both learners, 10 seeds each.

Every run trains TRIALS trials (default 1000) at C++ speed, then steps 20 more trials one by one to time how
long the robot takes to have the decoy in view again after losing it (a loss that the leg's end cuts short is
left out). Per seed: the means over the last 100 trained trials of score, visible, tss (and tss_BANK) and
attention_NAME, and the median re-acquisition time. Each run's numbers go to OUT/NAME/LEARNER/seed-K.json, so
a second call resumes; then the tables (median and quartiles over seeds, and a permutation test of every
condition against its control) go to OUT/tables.md.

Usage: scripts/senses_study.py [OUT_DIR] [--seeds N] [--trials N] [--jobs N] [--only NAME,...]
(default OUT_DIR runs/senses). Needs the Python module: scripts/build, then PYTHONPATH=build/python."""

import argparse
import json
import multiprocessing
import os
import pathlib
import random
import statistics
import sys

ROOT = pathlib.Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "build" / "python"))

import autotelic  # noqa: E402

SONAR = {"senses": ["camera", "sonar"], "signal.fusion": "bearing"}
CAMERA = {"senses": ["camera"], "signal.fusion": "camera"}

# name: (config, overrides, control's name or None, the experiment it answers)
# name: (config, overrides, the controls it is tested against, the experiment it answers). The controls of
# the sonar: the camera alone (the study's comparison) and the camera alone fused by bearing (the same 1-D
# rule without the sonar), so that what the sonar does is told apart from what the fusion rule does.
CONDITIONS = {
    "camera": ("configs/paper-internal.toml", CAMERA, (), 1),
    "camera-bearing": ("configs/paper-internal.toml", dict(CAMERA, **{"signal.fusion": "bearing"}), ("camera",), 1),
    "sonar": ("configs/sonar.toml", SONAR, ("camera", "camera-bearing"), 1),
    "sonar-camera-fusion": ("configs/sonar.toml", dict(SONAR, **{"signal.fusion": "camera"}), ("camera",), 1),
    "ghost-camera": ("configs/ghost.toml", CAMERA, (), 2),
    "ghost-camera-bearing": ("configs/ghost.toml", dict(CAMERA, **{"signal.fusion": "bearing"}), ("ghost-camera",),
                             2),
    "ghost-sonar": ("configs/ghost.toml", SONAR, ("ghost-camera", "ghost-camera-bearing"), 2),
    "ghost-sonar-r2.5": ("configs/ghost.toml", dict(SONAR, **{"sonar.max_range_m": 2.5}),
                         ("ghost-camera-bearing", "ghost-sonar"), 2),
    "tv-camera": ("configs/noisy-tv.toml", CAMERA, (), 3),
    "tv-sonar": ("configs/noisy-tv.toml", SONAR, ("tv-camera",), 3),
    "heading": ("configs/paper-internal.toml", {"senses": ["camera", "heading"]}, ("camera",), 4),
    "error": ("configs/paper-internal.toml", {"senses": ["camera", "error"]}, ("camera",), 4),
    "sonar-w0.25": ("configs/sonar.toml", dict(SONAR, **{"sense.sonar.weight": 0.25}), ("sonar",), 5),
    "sonar-w4": ("configs/sonar.toml", dict(SONAR, **{"sense.sonar.weight": 4.0}), ("sonar",), 5),
    "sonar-r2.5": ("configs/sonar.toml", dict(SONAR, **{"sonar.max_range_m": 2.5}), ("camera-bearing", "sonar"), 5),
}
LEARNERS = {"crbp": {}, "actor-critic": {"learning.learner": "actor-critic"}}
LAST = 100          # trained trials the measures average over
TIMED_TRIALS = 20   # trials stepped one by one for the re-acquisition time


def reacquire_times(steps):
    """Steps from each loss of the decoy (in view, then not) to its being in view again, within a leg."""
    times, lost_at, prev, leg = [], None, None, None
    for k, s in enumerate(steps):
        if (s["trial"], s["leg"]) != leg:  # a new leg: the decoy is put back, a loss in flight is cut short
            leg, lost_at, prev = (s["trial"], s["leg"]), None, None
        if prev is True and not s["visible"]:
            lost_at = k
        elif lost_at is not None and s["visible"]:
            times.append(k - lost_at)
            lost_at = None
        prev = s["visible"]
    return times


def one_run(job):
    name, learner, seed, trials, out = job
    path = pathlib.Path(out) / name / learner / f"seed-{seed}.json"
    if path.exists():
        return
    config_path, overrides, _, _ = CONDITIONS[name]
    settings = dict(overrides, **LEARNERS[learner])
    config = autotelic.load_config(str(ROOT / config_path), set=settings, seed=seed, trials=trials + TIMED_TRIALS)
    run = autotelic.Run(config)
    t = run.run_trials(trials)
    last = slice(max(0, trials - LAST), trials)
    result = {"name": name, "learner": learner, "seed": seed, "trials": trials}
    for column, values in t.items():
        if column in ("score", "visible", "tss") or column.startswith(("attention_", "tss_")):
            result[column] = statistics.fmean(float(v) for v in values[last])
    steps = []
    while run.trials_done < trials + TIMED_TRIALS:
        s = run.step()
        steps.append({"trial": s["trial"], "leg": s["leg"], "visible": bool(s["visible"])})
    times = reacquire_times(steps)
    result["reacquire_steps"] = statistics.median(times) if times else None
    result["losses"] = len(times)
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_suffix(".tmp")
    tmp.write_text(json.dumps(result))
    os.replace(tmp, path)


def quartiles(v):
    if len(v) == 1:
        return v[0], v[0], v[0]
    q = statistics.quantiles(v, n=4, method="inclusive")
    return q[0], statistics.median(v), q[2]


def permutation_p(a, b, rounds=20000, seed=1):
    """Two-sided permutation test of the difference of means of a and b (per-seed values)."""
    rng = random.Random(seed)
    observed = abs(statistics.fmean(a) - statistics.fmean(b))
    pooled, n, hits = list(a) + list(b), len(a), 0
    for _ in range(rounds):
        rng.shuffle(pooled)
        if abs(statistics.fmean(pooled[:n]) - statistics.fmean(pooled[n:])) >= observed - 1e-12:
            hits += 1
    return (hits + 1) / (rounds + 1)


def load(out, name, learner):
    d = pathlib.Path(out) / name / learner
    return [json.loads(p.read_text()) for p in sorted(d.glob("seed-*.json"))] if d.exists() else []


def tables(out, names):
    lines = []
    for experiment in sorted({CONDITIONS[n][3] for n in names}):
        rows = [n for n in names if CONDITIONS[n][3] == experiment]
        columns = sorted({k for n in rows for learner in LEARNERS for r in load(out, n, learner) for k in r
                          if k in ("score", "visible", "reacquire_steps") or k.startswith(("attention_", "tss"))})
        lines.append(f"\n### Experiment {experiment}\n")
        lines.append("| condition | learner | seeds | " + " | ".join(columns) + " |")
        lines.append("|---|---|---|" + "---|" * len(columns))
        for n in rows:
            for learner in LEARNERS:
                runs = load(out, n, learner)
                if not runs:
                    continue
                controls = [(name, load(out, name, learner)) for name in CONDITIONS[n][2]]
                cells = []
                for c in columns:
                    v = [r[c] for r in runs if r.get(c) is not None]
                    if not v:
                        cells.append("")
                        continue
                    lo, med, hi = quartiles(v)
                    cell = f"{med:.3f} [{lo:.3f}, {hi:.3f}]"
                    for name, base in controls:
                        b = [r[c] for r in base if r.get(c) is not None]
                        if b and len(b) == len(v):
                            cell += f" p({name})={permutation_p(v, b):.3f}"
                    cells.append(cell)
                lines.append(f"| {n} | {learner} | {len(runs)} | " + " | ".join(cells) + " |")
    lines.append("\nMedian [quartiles] over seeds of per-seed means over the last 100 trained trials "
                 "(reacquire_steps: the per-seed median, over 20 further trials); p: a two-sided permutation test "
                 "of the per-seed values against each of the condition's controls, named.")
    return "\n".join(lines) + "\n"


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("out", nargs="?", default="runs/senses")
    ap.add_argument("--seeds", type=int, default=10)
    ap.add_argument("--trials", type=int, default=1000)
    ap.add_argument("--jobs", type=int, default=os.cpu_count() or 1)
    ap.add_argument("--only", default="", help="comma separated condition names (default: all)")
    args = ap.parse_args()
    names = [n for n in CONDITIONS if not args.only or n in args.only.split(",")]
    for n in names:
        if n not in CONDITIONS:
            print(f"senses_study.py: unknown condition {n!r}", file=sys.stderr)
            return 2
    jobs = [(n, learner, seed, args.trials, args.out) for n in names for learner in LEARNERS
            for seed in range(1, args.seeds + 1)]
    with multiprocessing.Pool(args.jobs) as pool:
        for _ in pool.imap_unordered(one_run, jobs):
            pass
    text = tables(args.out, names)
    (pathlib.Path(args.out) / "tables.md").write_text(text)
    print(text)
    return 0


if __name__ == "__main__":
    sys.exit(main())
