#!/usr/bin/python3
"""The tables of docs/beyond.md's learner sections: every point of the given sweep folders as one
row, with its learner, signal and control, per world.

Usage: scripts/learner_tables.py STUDY_DIR > tables.md
  STUDY_DIR holds sweep folders (scripts/beyond's output: STUDY_DIR/NAME/tasks.tsv, points/POINT/seed-K/).

Per seed, the mean of a column over a window of trials; per row, the median across seeds and [q1, q3]
(linear quantiles). The worlds are told apart by their base config (paper-internal, novelty-shift, noisy-tv).
"""

import csv
import os
import re
import sys

import tomllib

import numpy as np

# world: (trials, [(header, column, first, last)])
WINDOWS = {
    "paper-internal": [
        ("score", "score", 1, 1000), ("visible", "visible", 1, 1000),
        ("visible, 901-1000", "visible", 901, 1000),
        ("att. decoy, 1-100", "attention_decoy", 1, 100), ("att. decoy, 901-1000", "attention_decoy", 901, 1000),
    ],
    "novelty-shift": [
        ("score", "score", 1, 1000), ("visible", "visible", 1, 1000),
        ("att. decoy, 200-299", "attention_decoy", 200, 299), ("att. decoy, 300-399", "attention_decoy", 300, 399),
        ("att. newcomer, 300-399", "attention_newcomer", 300, 399),
        ("att. decoy, 901-1000", "attention_decoy", 901, 1000),
        ("att. newcomer, 901-1000", "attention_newcomer", 901, 1000),
    ],
    "noisy-tv": [
        ("score", "score", 1, 500), ("visible", "visible", 1, 500),
        ("att. decoy, 1-50", "attention_decoy", 1, 50), ("att. tv, 1-50", "attention_tv", 1, 50),
        ("att. decoy, 451-500", "attention_decoy", 451, 500), ("att. tv, 451-500", "attention_tv", 451, 500),
    ],
}


def world_of(sweep_dir):
    with open(os.path.join(sweep_dir, "sweep.toml")) as f:
        text = f.read()
    with open(os.path.join(sweep_dir, "base.toml")) as f:
        base = f.read()
    if 'name = "tv"' in base:
        return "noisy-tv"
    if 'name = "newcomer"' in base:
        return "novelty-shift"
    return "paper-internal" if "trials = 1000" in text else None


def overrides(text):
    """{key: value} of a tasks.tsv overrides field (key=value, space separated, strings quoted)."""
    return dict(re.findall(r'(\S+?)=("[^"]*"|\S+)', text))


def setting(key, over, sweep_set, base):
    """A key's value for a point: its own override, the sweep's [set], else the base config's."""
    if key in over:
        return over[key].strip('"')
    if key in sweep_set:
        return str(sweep_set[key])
    table, leaf = key.split(".", 1)
    return str(base.get(table, {}).get(leaf, ""))


def label(sweep, base, sweep_set, over):
    learner = setting("learning.learner", over, sweep_set, base)
    if setting("run.controller", over, sweep_set, base) == "handcoded":
        return "-", "hand-coded tracker", ""
    signal = over.get("learning.signal", "").strip('"')
    off = learner in ("crbp", "actor-critic", "ppo") and "motor_off" in sweep
    control = "motor learning off" if off else "motor learning on"
    if learner == "actor-critic" and off:
        signal = "(any: the actor does not learn)"
    if learner == "ppo" and off:
        signal = "(any: the policy does not learn)"
    appear = over.get("body.newcomer.appear_trial")
    if appear is not None:
        control += ", newcomer from trial " + appear
    return learner, signal, control


def per_seed(point_dir, column, first, last):
    values = []
    for seed in sorted(os.listdir(point_dir)) if os.path.isdir(point_dir) else []:
        path = os.path.join(point_dir, seed, "trials.csv")
        if not os.path.isfile(os.path.join(point_dir, seed, "summary.json")):
            continue
        with open(path, newline="") as f:
            rows = [r for r in csv.DictReader(f) if first <= int(r["trial"]) <= last]
        values.append(np.mean([float(r[column]) for r in rows]))
    return values


def cell(values):
    q1, med, q3 = np.percentile(values, [25, 50, 75])
    return f"{med:.2f} [{q1:.2f}, {q3:.2f}]"


def main():
    if len(sys.argv) != 2:
        print(__doc__, file=sys.stderr)
        return 2
    study = sys.argv[1]
    rows = {w: [] for w in WINDOWS}
    for sweep in sorted(os.listdir(study)):
        d = os.path.join(study, sweep)
        if not os.path.isfile(os.path.join(d, "tasks.tsv")) or sweep.startswith(("gate_", "ppo_gate_")):  # the gates: their own scripts
            continue
        world = world_of(d)
        if world is None:
            continue
        with open(os.path.join(d, "base.toml"), "rb") as f:
            base = tomllib.load(f)
        with open(os.path.join(d, "sweep.toml"), "rb") as f:
            sweep_set = tomllib.load(f).get("set", {})
        points = {}
        with open(os.path.join(d, "tasks.tsv"), newline="") as f:
            for r in csv.DictReader(f, delimiter="\t"):
                points.setdefault(r["point"], r["overrides"])
        for point, over in points.items():
            learner, signal, control = label(sweep, base, sweep_set, overrides(over))
            pdir = os.path.join(d, "points", point)
            seeds = per_seed(pdir, "score", 1, 1)
            if not seeds:
                continue
            cells = [cell(per_seed(pdir, col, a, b)) for _, col, a, b in WINDOWS[world]]
            rows[world].append((learner, signal, control, len(seeds), cells, sweep))
    for world, windows in WINDOWS.items():
        if not rows[world]:
            continue
        print(f"### {world}\n")
        print("| learner | signal | control | seeds | " + " | ".join(h for h, *_ in windows) + " |")
        print("| --- | --- | --- | --- | " + " | ".join("---" for _ in windows) + " |")
        order = {"crbp": 0, "actor-critic": 1, "ppo": 2, "-": 3}
        for learner, signal, control, n, cells, sweep in sorted(
                rows[world], key=lambda r: (order[r[0]], "off" in r[2], r[2], r[1])):
            print(f"| {learner} | {signal} | {control} | {n} | " + " | ".join(cells) + " |")
        print()
    return 0


if __name__ == "__main__":
    sys.exit(main())
