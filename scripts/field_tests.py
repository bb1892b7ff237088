#!/usr/bin/python3
"""The noisy TV's 30-seed tests of docs/beyond.md (the field's curiosity signals): for each signal of the 30-seed
sweeps, its attention on the panel in trials 451-500 against its motor-off control's, the medians and a
two-sided permutation test of the difference of means (scripts/window_test.py's, 100,000 relabellings from a
fixed seed).

Usage: scripts/field_tests.py STUDY_DIR > tests.md
  STUDY_DIR holds the sweep folders field_noisy_tv_30, control_motor_off_field_noisy_tv_30 (CRBP, one control
  per signal), ac_field_noisy_tv_30 and control_motor_off_ac_noisy_tv_30 (the actor-critic's one control).
"""

import csv
import os
import pathlib
import re
import statistics
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from window_test import permutation_p, per_seed  # noqa: E402

COLUMN, FIRST, LAST = "attention_tv", 451, 500
# (learner, the signals' sweep, the control's sweep; None: one control point for every signal)
PAIRS = [
    ("crbp", "field_noisy_tv_30", "control_motor_off_field_noisy_tv_30"),
    ("actor-critic", "ac_field_noisy_tv_30", None),
]
AC_CONTROL = "control_motor_off_ac_noisy_tv_30"


def points_by_signal(sweep_dir):
    """{signal: point folder} of a sweep, from its tasks.tsv."""
    out = {}
    with open(os.path.join(sweep_dir, "tasks.tsv"), newline="") as f:
        for r in csv.DictReader(f, delimiter="\t"):
            m = re.search(r'learning\.signal="([^"]*)"', r["overrides"])
            out.setdefault(m.group(1) if m else "", pathlib.Path(sweep_dir, "points", r["point"]))
    return out


def main():
    if len(sys.argv) != 2:
        print(__doc__, file=sys.stderr)
        return 2
    study = sys.argv[1]
    print(f"| learner | signal | seeds | att. tv, {FIRST}-{LAST} | control | difference of medians | p |")
    print("| --- | --- | --- | --- | --- | --- | --- |")
    for learner, sweep, control in PAIRS:
        signals = points_by_signal(os.path.join(study, sweep))
        controls = points_by_signal(os.path.join(study, control or AC_CONTROL))
        for signal, point in signals.items():
            a = per_seed(point, COLUMN, FIRST, LAST)
            b = per_seed(controls[signal] if control else next(iter(controls.values())), COLUMN, FIRST, LAST)
            ma, mb = statistics.median(a), statistics.median(b)
            print(f"| {learner} | {signal} | {len(a)} | {ma:.3f} | {mb:.3f} | {ma - mb:+.3f} | {permutation_p(a, b)} |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
