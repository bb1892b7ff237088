"""A random agent in the paper's arena: one episode (a trial, both legs of the decoy) of uniform motor levels.

With --config any world (a mobile robot draws a turn and a drive level), --reward any of the envs' rewards,
--continuing a world that goes on from episode to episode (as a C++ run's trials), and --hold K each drawn
action held for K steps (an episode's end draws anew, as ppo.action_repeat). In a world with drives each
episode's line also gives its meals, bumps and the share of its steps spent starving. The figure of
docs/beyond.md, a random robot on the feeding world, held 1, 4 or 8 steps:

    python3 examples/random_agent.py --config configs/homeostasis.toml --reward drives --continuing \\
        --episodes 100 --hold 4 --seed 1 --quiet

Usage: python3 examples/random_agent.py [--seed N] [--episodes N] [--config TOML] [--reward NAME]
       [--continuing] [--hold K] [--quiet]
"""

import argparse

import autotelic


def main(argv=None) -> float:
    """Runs the episodes and returns the mean reward per step (the "score" reward by default)."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--episodes", type=int, default=2)
    parser.add_argument("--config", default=None, help="a TOML config (default: the paper's world)")
    parser.add_argument("--reward", default="score", help="the envs' reward: score, drives, a signal's name")
    parser.add_argument("--continuing", action="store_true", help="the world goes on from episode to episode")
    parser.add_argument("--hold", type=int, default=1, help="steps each drawn action is held")
    parser.add_argument("--quiet", action="store_true", help="no picture and no line per episode")
    args = parser.parse_args(argv)
    if args.episodes < 1 or args.hold < 1:
        parser.error(f"--episodes and --hold: expected 1 or more, got {args.episodes} and {args.hold}")

    env = autotelic.ArenaEnv(args.config, reward=args.reward, render_mode="ansi", continuing=args.continuing)
    env.action_space.seed(args.seed)
    total, steps = 0.0, 0
    meals = bumps = starving = 0
    obs, info = env.reset(seed=args.seed)
    drives = "energy" in info
    for episode in range(args.episodes):
        truncated, held, action = False, 0, None
        while not truncated:
            if held == 0:
                action, held = env.action_space.sample(), args.hold
            obs, reward, terminated, truncated, info = env.step(action)
            held -= 1
            total += reward
            steps += 1
            if drives:
                meals += info["meals"]
                bumps += info["bumped"]
                starving += info["energy"] <= 0.0
        if not args.quiet:
            print(env.render(), end="")
            print(f"episode {episode + 1}: {info['step']} steps, mean reward so far {total / steps:.3f}")
        obs, info = env.reset()
    if drives:
        print(f"{args.episodes} episodes held {args.hold}: {meals / args.episodes:.3f} meals, "
              f"{bumps / args.episodes:.1f} bumps an episode, starving on {starving / steps:.3f} of steps")
    env.close()
    return total / steps


if __name__ == "__main__":
    main()
