"""The paper's Figure 3: a developing robot's score over its first trials (experiment 2, the error centroid),
with a 5-trial moving average, drawn with matplotlib's Agg backend into a PNG.

Usage: python3 examples/plot_figure3.py [--seed N] [--trials N] [--out figure3.png]
"""

import argparse
import pathlib

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402 - after choosing the backend
import numpy as np  # noqa: E402

import autotelic  # noqa: E402


def main(argv=None) -> pathlib.Path:
    """Runs the trials, writes the figure and returns its path."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--trials", type=int, default=150)
    parser.add_argument("--out", default="figure3.png")
    args = parser.parse_args(argv)
    config = pathlib.Path(__file__).resolve().parents[1] / "configs" / "paper-internal.toml"
    run = autotelic.Run(autotelic.load_config(config, seed=args.seed))
    trials = run.run_trials(args.trials)
    score = trials["score"]
    window = min(5, len(score))
    smooth = np.convolve(score, np.ones(window) / window, mode="valid")

    fig, ax = plt.subplots(figsize=(6, 3.5))
    ax.plot(trials["trial"], score, color="0.7", lw=0.8, label="score")
    ax.plot(trials["trial"][window - 1:], smooth, color="C0", lw=1.6, label=f"{window}-trial mean")
    ax.set(xlabel="trial", ylabel="score", ylim=(0, 1), xlim=(0, args.trials),
           title=f"Figure 3: internal reinforcement (seed {args.seed})")
    ax.legend(loc="lower right")
    fig.tight_layout()
    out = pathlib.Path(args.out)
    fig.savefig(out, dpi=100)
    plt.close(fig)
    print(f"wrote {out}")
    return out


if __name__ == "__main__":
    main()
