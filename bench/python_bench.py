#!/usr/bin/env python3
"""The Python bindings' speed figures ; a benchmark, not a test: it prints, never fails.

1. ArenaEnv.step in a plain Python loop, steps/s (target >= 100k).
2. Run.run_trials(N) beside the command line's N-trial run of the same config and seed (target within 5%).
3. A Python signal: steps/s of a run whose signal is a trivial Python callable (r = 0: no learning), beside
   the C++ signal with learning off (the same steps skipped), and the extra cost per step beside the cost of
   calling the same callable from Python.
4. VectorArenaEnv(64).step, env steps/s on 1 thread, on 2 and with threads=0 (the pool that picks by the
   batch's cost), medians of interleaved runs: reward="score" (threads=0 never below 0.95x of one thread)
   and reward="prediction-error" (2 threads >= 1.7x one; 650k on 2 cores). Random actions drawn beforehand;
   the autoresets are part of the loop.
5. examples/ppo_arena.py on reward="score" over 65,536 env steps: env steps/s and the env step's share of the
   time, with the fast preset (64 envs, --num-steps 16, --num-minibatches 2, --threads 0; target >= 20k)
   and with the example's defaults (16 envs, --num-steps 128), runs alternated, the best of 3 of each.

Usage: PYTHONPATH=build/python /usr/bin/python3 bench/python_bench.py [--trials 2000] [--build build]
       [--only-vector | --only-ppo]
"""

import argparse
import os
import pathlib
import re
import subprocess
import sys
import tempfile
import time

ROOT = pathlib.Path(__file__).resolve().parents[1]


def best_of(repeats, fn):
    """The shortest of `repeats` timings of fn(), in seconds."""
    times = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t0)
    return min(times)


def env_steps_per_s(autotelic, steps):
    env = autotelic.ArenaEnv()
    env.reset(seed=1)
    actions = [k % 9 for k in range(steps)]

    def loop():
        step = env.step
        for a in actions:
            if step(a)[3]:
                env.reset()

    return steps / best_of(3, loop)


def vector_rates(autotelic, num_envs, reward, threads_list, batches, rounds=7):
    """Env steps/s of VectorArenaEnv(num_envs, reward=reward, threads=t).step for each t of threads_list: the
    median of `rounds` timings of `batches` steps, the envs timed in turn within each round (interleaved, so
    that the machine's other load falls on all alike). Random actions drawn beforehand; autoresets included."""
    import numpy as np

    envs = [autotelic.VectorArenaEnv(num_envs, reward=reward, threads=t) for t in threads_list]
    actions = np.random.default_rng(0).integers(0, 9, (batches, num_envs))
    times = [[] for _ in envs]
    for env in envs:
        env.reset(seed=1)
        for a in actions[:64]:  # warm up: caches, and the adaptive pool's first probe
            env.step(a)
    for _ in range(rounds):
        for k, env in enumerate(envs):
            step = env.step
            t0 = time.perf_counter()
            for a in actions:
                step(a)
            times[k].append(time.perf_counter() - t0)
    in_use = [env.threads_in_use for env in envs]
    for env in envs:
        env.close()
    return [num_envs * batches / float(np.median(t)) for t in times], in_use


def run_trials_vs_cli(autotelic, build, trials):
    config = ROOT / "configs" / "paper-internal.toml"
    cfg = autotelic.load_config(config, seed=1, trials=trials)
    py_s = best_of(2, lambda: autotelic.Run(cfg).run_trials(trials))
    with tempfile.TemporaryDirectory() as tmp:
        def cli():
            out = pathlib.Path(tmp) / f"run-{time.monotonic_ns()}"
            subprocess.run([build / "bin" / "autotelic", "run", config, "--seed", "1", "--trials", str(trials),
                            "--out", out], check=True, capture_output=True)
        cli_s = best_of(2, cli)
    return py_s, cli_s


def signal_cost(autotelic, trials):
    """Steps/s with the C++ error centroid and learning off, and with a Python signal that always returns
    r = 0 (so neither learns: the same steps 4 to 6 skipped), and the cost of one bare Python call."""
    config = ROOT / "configs" / "paper-internal.toml"
    cfg = autotelic.load_config(config, seed=1, trials=trials)
    off = cfg.replace({"learning.enabled": False})

    def signal(image, prediction, error_map):
        return 0, 0.0

    def timed(make):
        best, steps = float("inf"), 0
        for _ in range(5):
            run = make()
            t0 = time.perf_counter()
            run.run_trials(trials)
            best = min(best, time.perf_counter() - t0)
            steps = run.steps_done
        return steps, best

    steps_c, t_c = timed(lambda: autotelic.Run(off))
    steps_py, t_py = timed(lambda: autotelic.Run(cfg, signal=signal))
    import numpy as np

    a = np.zeros((10, 40), np.float32)
    n = 200_000
    t_call = best_of(3, lambda: [signal(a, a, a) for _ in range(n)]) / n
    return steps_c / t_c, steps_py / t_py, t_call


PPO_PRESETS = {"fast preset": ["--num-envs", "64", "--num-steps", "16", "--num-minibatches", "2", "--threads", "0"],
               "defaults": []}


def ppo_rate(build, flags, steps):
    """One run of examples/ppo_arena.py (reward "score", seed 1): (env steps/s, the env step's share of the
    wall time, the rest of its time line, env steps per CPU second of the process), read from what it
    prints. Per CPU second is the steadier figure on shared cores: another process's load slows the wall
    clock, not the process's own CPU time."""
    cmd = [sys.executable, str(ROOT / "examples" / "ppo_arena.py"), "--reward", "score", "--seed", "1",
           "--total-steps", str(steps), "--quiet"] + flags
    env = dict(os.environ, PYTHONPATH=str(build / "python"), MPLBACKEND="Agg")
    out = subprocess.run(cmd, check=True, capture_output=True, text=True, env=env).stdout
    rate, cpu_rate = map(float, re.search(r"\((\d+) steps/s, (\d+) per CPU second\)", out).groups())
    times = re.search(r"^time: (.*)$", out, re.M).group(1)
    return rate, float(re.search(r"env step ([\d.]+)%", times).group(1)) / 100, times, cpu_rate


def ppo_figures(build, steps=65_536, repeats=3):
    best = {}
    for _ in range(repeats):
        for name, flags in PPO_PRESETS.items():  # alternated, so that the machine's other load falls on both
            run = ppo_rate(build, flags, steps)
            if name not in best or run[0] > best[name][0]:
                best[name] = run
    (fast, fast_env, fast_times, fast_cpu), (slow, slow_env, _, slow_cpu) = best["fast preset"], best["defaults"]
    print(f"5. examples/ppo_arena.py, reward \"score\", {steps:,} env steps, best of {repeats}: fast preset "
          f"(64 envs, --num-steps 16, --num-minibatches 2, --threads 0) {fast:,.0f} env steps/s, the env step "
          f"{fast_env:.1%} of the time (target >= 20,000), {fast_cpu:,.0f} per CPU second; defaults (16 envs, "
          f"--num-steps 128) {slow:,.0f}, the env step {slow_env:.1%}, {slow_cpu:,.0f} per CPU second")
    print(f"   fast preset's time: {fast_times}")


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--trials", type=int, default=2000, help="trials of figure 2")
    parser.add_argument("--signal-trials", type=int, default=100, help="trials of figure 3")
    parser.add_argument("--env-steps", type=int, default=300_000)
    parser.add_argument("--batches", type=int, default=3000, help="batch steps of figure 4 (score)")
    parser.add_argument("--only-vector", action="store_true", help="figure 4 only")
    parser.add_argument("--only-ppo", action="store_true", help="figure 5 only")
    parser.add_argument("--build", default=os.environ.get("AUTOTELIC_BUILD", str(ROOT / "build")))
    args = parser.parse_args()
    build = pathlib.Path(args.build)
    sys.path.insert(0, str(build / "python"))
    import autotelic

    print(f"autotelic {autotelic.version}, Python {sys.version.split()[0]}, {os.cpu_count()} cores")
    if args.only_vector:
        vector_figures(autotelic, args.batches)
        return
    if args.only_ppo:
        ppo_figures(build)
        return
    rate = env_steps_per_s(autotelic, args.env_steps)
    print(f"1. ArenaEnv.step, plain Python loop: {rate:,.0f} steps/s (target >= 100,000)")
    py_s, cli_s = run_trials_vs_cli(autotelic, build, args.trials)
    print(f"2. Run.run_trials({args.trials}): {py_s:.2f} s; autotelic run --trials {args.trials}: {cli_s:.2f} s;"
          f" Python / CLI = {py_s / cli_s:.3f} (target <= 1.05)")
    c_rate, py_rate, t_call = signal_cost(autotelic, args.signal_trials)
    extra = 1 / py_rate - 1 / c_rate
    print(f"3. Python signal: {py_rate:,.0f} steps/s beside {c_rate:,.0f} with the C++ signal: "
          f"{extra * 1e6:.2f} us more per step; a bare Python call of the same callable: {t_call * 1e6:.2f} us")
    vector_figures(autotelic, args.batches)
    ppo_figures(build)


def vector_figures(autotelic, batches):
    (one, two, auto), used = vector_rates(autotelic, 64, "score", [1, 2, 0], batches)
    print(f"4. VectorArenaEnv(64, reward=\"score\").step, medians of interleaved runs: {one:,.0f} env steps/s on"
          f" 1 thread, {two:,.0f} on 2 ({two / one:.2f}x), {auto:,.0f} with threads=0 ({auto / one:.2f}x of one,"
          f" using {used[2]}; target >= 0.95x)")
    (pe_one, pe_two, pe_auto), used = vector_rates(autotelic, 64, "prediction-error", [1, 2, 0],
                                                   max(1, batches // 10))
    print(f"   reward=\"prediction-error\": {pe_one:,.0f} env steps/s on 1 thread, {pe_two:,.0f} on 2 "
          f"({pe_two / pe_one:.2f}x; target >= 1.7x), {pe_auto:,.0f} with threads=0 (using {used[2]};"
          f" target 650,000 on 2 cores)")


if __name__ == "__main__":
    main()
