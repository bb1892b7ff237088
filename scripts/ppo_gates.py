#!/usr/bin/python3
"""PPO's two sanity gates (docs/beyond.md) over sweep folders, one Markdown row per point.

Usage: scripts/ppo_gates.py track SWEEP_DIR [...]   the tracking gate: external-score, trials 201-300,
                                                    >= 8 of 10 seeds score >= 0.80, median visible >= 0.50
       scripts/ppo_gates.py feed SWEEP_DIR [...]    the feeding gate: drives on configs/homeostasis.toml,
                                                    trials 901-1000, >= 8 of 10 seeds eat >= 1.0 meals a
                                                    trial, the median seed starves on <= 25% of steps

Each row: the sweep and the point's overrides (tasks.tsv), the seeds, the seeds past the bar, the medians, and
pass or fail. A point of more than 10 seeds passes with the same share past the bar (16 of 20). Rows are
sorted by policy, then seeds past the bar, then the median figure; the best passing point per policy follows
(the defaults' rule: most seeds past the bar, then the highest median).
"""

import csv
import os
import statistics
import sys
import tomllib

from sanity_gate import points  # the sweep's points and seeds from tasks.tsv, as the actor-critic's gate reads them

GATES = {
    "track": {"lo": 201, "hi": 300, "figure": "score", "bar": 0.80, "second": "visible", "second_bar": 0.50,
              "second_ok": lambda v, bar: v >= bar},
    "feed": {"lo": 901, "hi": 1000, "figure": "meals", "bar": 1.0, "second": "starving", "second_bar": 0.25,
             "second_ok": lambda v, bar: v <= bar},
}
SEEDS_BAR = 8  # of every 10 seeds


def window_means(path, lo, hi, columns):
    """Means of `columns` over trials lo..hi (1-based, inclusive) of one trials.csv."""
    with open(path, newline="") as f:
        rows = [r for r in csv.DictReader(f) if lo <= int(r["trial"]) <= hi]
    if len(rows) != hi - lo + 1:
        raise ValueError(f"{path}: {len(rows)} trials in {lo}-{hi}, expected {hi - lo + 1}")
    return [sum(float(r[c]) for r in rows) / len(rows) for c in columns]


def main(argv):
    if len(argv) < 2 or argv[0] not in GATES:
        print(__doc__, file=sys.stderr)
        return 2
    g = GATES[argv[0]]
    rows = []
    for d in argv[1:]:
        if not os.path.isfile(os.path.join(d, "tasks.tsv")):
            print(f"ppo_gates: {d}: not a sweep folder (no tasks.tsv)", file=sys.stderr)
            return 2
        with open(os.path.join(d, "sweep.toml"), "rb") as f:
            fixed = tomllib.load(f).get("set", {})  # a policy the sweep sets for all its points
        for point, (label, seeds) in points(d).items():
            firsts, seconds = [], []
            for s in seeds:
                run = os.path.join(d, "points", point, f"seed-{s}")
                if not os.path.isfile(os.path.join(run, "summary.json")):
                    continue
                a, b = window_means(os.path.join(run, "trials.csv"), g["lo"], g["hi"], [g["figure"], g["second"]])
                firsts.append(a)
                seconds.append(b)
            if not firsts:
                continue
            passing = sum(x >= g["bar"] for x in firsts)
            second = statistics.median(seconds)
            ok = passing * 10 >= SEEDS_BAR * len(firsts) and g["second_ok"](second, g["second_bar"]) and len(firsts) >= 10
            policy = "mlp" if 'ppo.policy="mlp"' in label or fixed.get("ppo.policy") == "mlp" else "srn"
            rows.append((policy, passing, statistics.median(firsts), second, len(firsts), ok, label,
                         os.path.basename(d)))
    rows.sort(key=lambda r: (r[0], -r[1], -r[2]))
    fig, sec = g["figure"], g["second"]
    print(f"| point | seeds | seeds with {fig} >= {g['bar']:.2f} | median {fig} | median {sec} | gate |")
    print("| --- | --- | --- | --- | --- | --- |")
    for policy, passing, med, second, n, ok, label, sweep in rows:
        print(f"| {sweep}: {label} | {n} | {passing} | {med:.3f} | {second:.3f} | {'pass' if ok else 'fail'} |")
    for policy in ("srn", "mlp"):
        passed = [r for r in rows if r[0] == policy and r[5]]
        if passed:
            best = max(passed, key=lambda r: (r[1], r[2]))
            print(f"\n{policy}: best passing point: {best[7]}: {best[6]} (median {fig} {best[2]:.3f}, {sec} {best[3]:.3f})")
        else:
            print(f"\n{policy}: no point passes the gate")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
