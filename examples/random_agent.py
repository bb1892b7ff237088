"""A random agent in the paper's arena: one episode (a trial, both legs of the decoy) of uniform motor levels.

Usage: python3 examples/random_agent.py [--seed N] [--episodes N]
"""

import argparse

import autotelic


def main(argv=None) -> float:
    """Runs the episodes and returns the mean reward per step (the "score" reward)."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--episodes", type=int, default=2)
    args = parser.parse_args(argv)

    env = autotelic.ArenaEnv(render_mode="ansi")
    env.action_space.seed(args.seed)
    total, steps = 0.0, 0
    obs, info = env.reset(seed=args.seed)
    for episode in range(args.episodes):
        truncated = False
        while not truncated:
            obs, reward, terminated, truncated, info = env.step(env.action_space.sample())
            total += reward
            steps += 1
        print(env.render(), end="")
        print(f"episode {episode + 1}: {info['step']} steps, mean reward so far {total / steps:.3f}")
        obs, info = env.reset()
    env.close()
    return total / steps


if __name__ == "__main__":
    main()
