"""The paper's experiment 1 with its signal written in Python: external reinforcement from the visual
centroid of the camera image, tau fixed at 0, no learning while the decoy is out of view (docs/model.md).

Usage: python3 examples/python_signal.py [--seed N] [--trials N]
"""

import argparse
import pathlib

import numpy as np

import autotelic

CENTRE = (19.5, 4.5)  # the map centre (col, row)


class VisualCentroid:
    """r = +1 when the image's centroid moved closer to the centre, -1 farther, 0 equal or out of view."""

    def __init__(self):
        self.reset()

    def reset(self):
        """A leg starts: no previous centroid."""
        self.previous = None

    def __call__(self, image, prediction, error_map):
        rows, cols = np.nonzero(image > 0.0)
        now = (cols.mean(), rows.mean()) if cols.size else None
        r = 0
        if self.previous is not None and now is not None:
            before, after = (sum((a - c) ** 2 for a, c in zip(p, CENTRE)) for p in (self.previous, now))
            r = 1 if after < before else -1 if after > before else 0
        self.previous = now
        return r, 0.0


def main(argv=None):
    """Runs experiment 1 with the Python signal; returns the trials' scores."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--trials", type=int, default=10)
    args = parser.parse_args(argv)
    config = pathlib.Path(__file__).resolve().parents[1] / "configs" / "paper-external.toml"
    run = autotelic.Run(autotelic.load_config(config, seed=args.seed), signal=VisualCentroid())
    scores = run.run_trials(args.trials)["score"]
    print("score per trial:", " ".join(f"{s:.2f}" for s in scores))
    return scores


if __name__ == "__main__":
    main()
