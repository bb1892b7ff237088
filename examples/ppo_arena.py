"""PPO in the paper's arena: CleanRL's single-file ppo.py (discrete actions) in PyTorch on autotelic.VectorArenaEnv.

Every env of autotelic runs. The policy sees the observation flattened: the 40 x 10 camera image (400 values),
or with more senses (a Dict observation: camera, sonar, heading, error) each bank flattened and concatenated
in the order of S's banks (the config's senses); with --prev-action also the previous step's action levels / 8
(the paper's Min; the stop level 4 before an episode's first action). The action is a motor level 0..8
(Discrete(9)), or for a mobile robot (robot.mobile, configs/homeostasis.toml) a turn and a drive level
(MultiDiscrete([9, 9])): one categorical head per group, the log-probability and the entropy summed over the
heads. An episode is one trial. The reward is the env's: "score" (the task with a known answer: the hand-coded
tracker scores about 0.94), "visual-centroid", "drives", "none", an intrinsic signal ("prediction-error",
"rnd", "error-centroid", ...) or a weighted mix of them. Writes one CSV row per finished episode (with drives
also its meals, starving, energy and the other drive measures of trials.csv, from the episode's
infos["measures"]) and, with --plot, its score, visible and attention per body against env steps.

The defaults are CleanRL's but for 16 envs, a learning rate of 2.5e-3 (not 2.5e-4), rewards divided by the
running std of the discounted return, and truncated episodes bootstrapped from V(final obs); chosen on
"score", where they reach a running mean score of 0.8 in 17k-35k env steps and 0.94 by 300k (3 seeds).
The fast preset, --num-envs 64 --num-steps 16 --num-minibatches 2 --threads 0 (rollouts of 1024, minibatches
of 512 as the defaults'), runs 1.1x-1.5x as many env steps a second as the defaults on 2 cores (about 30k
against 26k with OpenBLAS), the env's step 1-3% of the time, and reaches 0.8 at 23k-46k env steps
(docs/python.md, "Results"). At the end it prints where the time went: the env's step, the rollout's forward
passes, the rest of the rollout, and GAE with the update.

Matched to the C++ learner (learning.learner = "ppo", ppo.policy = "mlp"): each ppo.* key has its flag,
ppo.rollout_steps --num-steps with --num-envs 1 (its one stream of experience), ppo.epochs --update-epochs,
ppo.minibatches --num-minibatches, ppo.lr --learning-rate, ppo.clip --clip-coef, ppo.gamma --gamma,
ppo.lambda --gae-lambda, ppo.vf_coef --vf-coef, ppo.ent_coef --ent-coef, ppo.max_grad_norm --max-grad-norm,
ppo.hidden --hidden, ppo.action_repeat --action-repeat; and --no-anneal-lr, --norm-adv, --norm-reward (the
return's running std), --prev-action (its inputs are S and Min), --continuing (its world goes on from trial
to trial, as the run's does). --set passes config keys as `autotelic run --set` does.

The layers multiply with torch's matrix product where an optimised BLAS is loaded (Debian's OpenBLAS, which
scripts/deps installs), else as 1 x 1 convolutions, which Debian's torch runs in oneDNN, faster than the
reference BLAS (--linear).

With --run-dir DIR the run is also an autotelic run folder (autotelic.RunRecorder): config.toml,
agent.json (this script, its reward and its settings), trials.csv (one row per finished episode: the world's
columns of a C++ run, env, global_step, then this agent's episode_return, learning_rate, pg_loss, v_loss,
entropy, approx_kl and clip_fraction, the last update's before the episode ended; empty before the first)
and summary.json, which `autotelic report` and `autotelic sweep aggregate` read beside C++ runs. A sweep
runs it as `ppo_arena.py --config POINT.toml --seed K --run-dir OUT [--NAME VALUE ...]`: --config a whole
resolved config, --seed the agent's seed (run.seed of the folder), every other flag as below.

Usage: python3 examples/ppo_arena.py [--reward score | NAME | NAME=W,NAME=W] [--config TOML] [--set KEY=VALUE]
       [--total-steps N] [--num-envs N] [--num-steps N] [--prev-action] [--seed N] [--out CSV] [--plot PNG]
       [--run-dir DIR]
"""

import argparse
import csv
import time

import numpy as np
import torch
import torch.nn as nn
import torch.nn.functional as F
import torch.optim as optim
from torch.distributions.categorical import Categorical

import autotelic


def parse_reward(text: str):
    """--reward: a name ("score", "rnd", ...) or a weighted mix "name=w,name=w" as {name: weight}."""
    if "=" not in text:
        return text.strip()
    mix = {}
    for part in text.split(","):
        name, sep, weight = part.partition("=")
        try:
            mix[name.strip()] = float(weight)
        except ValueError:
            sep = ""
        if not sep or not name.strip():
            raise argparse.ArgumentTypeError(f"--reward: expected name=weight, got {part!r} in {text!r}")
    return mix


def parse_args(argv=None) -> argparse.Namespace:
    """The flags; CleanRL's names and defaults where they apply."""
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0],
                                formatter_class=argparse.ArgumentDefaultsHelpFormatter)
    flag = argparse.BooleanOptionalAction
    p.add_argument("--reward", type=parse_reward, default="score", help="a name, or name=weight,name=weight")
    p.add_argument("--config", default=None, help="a TOML config (default: the paper's world)")
    p.add_argument("--set", action="append", default=[], metavar="KEY=VALUE",
                   help="a config key over the config's, as autotelic run --set (repeatable)")
    p.add_argument("--total-steps", type=int, default=500_000, help="env steps (all envs together)")
    p.add_argument("--num-envs", type=int, default=16, help="envs stepped together (one agent run)")
    p.add_argument("--num-steps", type=int, default=128,
                   help="rollout length per env and update (ppo.rollout_steps)")
    p.add_argument("--seed", type=int, default=1,
                   help="the agent's seed: torch, numpy, env i's first reset seed + i, the run folder's run.seed")
    p.add_argument("--threads", type=int, default=1, help="threads stepping the envs (0: one per core)")
    p.add_argument("--torch-threads", type=int, default=1, help="torch.set_num_threads")
    p.add_argument("--linear", choices=("auto", "matmul", "conv"), default="auto",
                   help="how the layers multiply: torch's matrix product, a 1 x 1 convolution (faster where "
                        "the BLAS is the reference one), or auto: matmul where an optimised BLAS is loaded")
    p.add_argument("--out", default=None, help="CSV, one row per finished episode")
    p.add_argument("--plot", default=None, help="PNG of score, visible and attention per body")
    p.add_argument("--run-dir", default=None, metavar="DIR",
                   help="also write the run as an autotelic run folder here (autotelic.RunRecorder); it must "
                        "not exist, be empty, or be this run's unfinished folder, which is appended to")
    p.add_argument("--learning-rate", type=float, default=2.5e-3, help="CleanRL: 2.5e-4 (slower here)")
    p.add_argument("--anneal-lr", action=flag, default=True, help="the learning rate falls linearly to 0")
    p.add_argument("--gamma", type=float, default=0.99, help="discount (ppo.gamma)")
    p.add_argument("--gae-lambda", type=float, default=0.95, help="GAE's lambda (ppo.lambda)")
    p.add_argument("--num-minibatches", type=int, default=4, help="minibatches per epoch (ppo.minibatches)")
    p.add_argument("--update-epochs", type=int, default=4, help="epochs per update (ppo.epochs)")
    p.add_argument("--norm-adv", action=flag, default=True, help="normalise advantages per minibatch")
    p.add_argument("--clip-coef", type=float, default=0.2, help="the ratio's clip (ppo.clip)")
    p.add_argument("--clip-vloss", action=flag, default=True, help="clip the value loss as the ratio")
    p.add_argument("--ent-coef", type=float, default=0.01, help="entropy bonus (ppo.ent_coef)")
    p.add_argument("--vf-coef", type=float, default=0.5, help="value loss weight (ppo.vf_coef)")
    p.add_argument("--max-grad-norm", type=float, default=0.5, help="gradient norm clip (ppo.max_grad_norm)")
    p.add_argument("--target-kl", type=float, default=None,
                   help="stop an update's epochs past this KL (None: never)")
    p.add_argument("--action-repeat", type=int, default=1,
                   help="env steps each drawn action is held, its steps' rewards summed; an episode's end "
                        "cuts it (ppo.action_repeat)")
    p.add_argument("--hidden", type=int, default=64,
                   help="units in each of the two hidden layers (ppo.hidden)")
    p.add_argument("--continuing", action=flag, default=False,
                   help="the envs' worlds go on from trial to trial, as a C++ run's (VectorArenaEnv continuing)")
    p.add_argument("--prev-action", action=flag, default=False,
                   help="append the previous step's action levels / 8 (the paper's Min) to the observation")
    p.add_argument("--norm-reward", action=flag, default=True,
                   help="divide rewards by a running std of the discounted return (CleanRL's continuous PPO)")
    p.add_argument("--bootstrap-truncated", action=flag, default=True,
                   help="bootstrap from V(final obs) where an episode is truncated (CleanRL: no)")
    p.add_argument("--target-score", type=float, default=0.8, help="the running mean score reported as reached")
    p.add_argument("--window", type=int, default=32, help="episodes in the running mean and median")
    p.add_argument("--quiet", action="store_true", help="no progress line per update")
    args = p.parse_args(argv)
    for name in ("total_steps", "num_envs", "num_steps", "num_minibatches", "update_epochs", "window",
                 "action_repeat"):
        if getattr(args, name) < 1:
            p.error(f"--{name.replace('_', '-')}: expected 1 or more, got {getattr(args, name)}")
    return args


class ConvLinear(nn.Linear):
    """nn.Linear (the same parameters and maths) computed as a 1 x 1 convolution, for a torch whose matrix
    products go to the reference BLAS (Debian's, without OpenBLAS): its convolutions are oneDNN's, ~4x
    faster."""

    def forward(self, x):
        return F.conv2d(x[:, :, None, None], self.weight[:, :, None, None], self.bias).flatten(1)


def optimised_blas() -> bool:
    """Whether torch's matrix products go to an optimised BLAS: on Linux, whether this process has OpenBLAS,
    BLIS or MKL loaded (Debian's torch takes whichever libblas.so.3 the system selects); elsewhere True."""
    try:
        with open("/proc/self/maps") as f:
            maps = f.read()
    except OSError:
        return True
    return any(name in maps for name in ("openblas", "blis", "libmkl"))


def linear_choice(choice: str) -> str:
    """--linear as used: "matmul" or "conv"; "auto" is matmul with an optimised BLAS."""
    if choice == "auto":
        return "matmul" if optimised_blas() else "conv"
    return choice


def layer_init(layer: nn.Linear, std: float = np.sqrt(2), bias_const: float = 0.0) -> nn.Linear:
    """CleanRL's init: orthogonal weights of gain ``std``, constant bias."""
    nn.init.orthogonal_(layer.weight, std)
    nn.init.constant_(layer.bias, bias_const)
    return layer


class Agent(nn.Module):
    """Separate actor and critic MLPs (inputs-hidden-hidden, tanh) on the flattened observation; the actor
    has one categorical head per action group (``nvec``: [9], or [9, 9]: a mobile robot's turn and drive)."""

    def __init__(self, inputs: int, nvec, hidden: int, linear=nn.Linear):
        super().__init__()
        self.nvec = [int(k) for k in nvec]
        actions = sum(self.nvec)

        def mlp(outputs, std):
            return nn.Sequential(layer_init(linear(inputs, hidden)), nn.Tanh(),
                                 layer_init(linear(hidden, hidden)), nn.Tanh(),
                                 layer_init(linear(hidden, outputs), std=std))

        self.critic = mlp(1, 1.0)
        self.actor = mlp(actions, 0.01)

    def get_value(self, x):
        return self.critic(x)

    def heads(self, x):
        """One Categorical per action group (argument checks off: the logits are the network's own)."""
        return [Categorical(logits=logits, validate_args=False)
                for logits in torch.split(self.actor(x), self.nvec, dim=1)]

    def get_action_and_value(self, x, action=None):
        """Actions (batch, groups), their log-probabilities and entropies (each summed over the heads), V."""
        heads = self.heads(x)
        if action is None:
            action = torch.stack([h.sample() for h in heads], dim=1)
        logprob = sum(h.log_prob(action[:, k]) for k, h in enumerate(heads))
        entropy = sum(h.entropy() for h in heads)
        return action, logprob, entropy, self.critic(x)

    def act(self, x):
        """The rollout's sample: actions (batch, groups), their log-probabilities and V, as
        get_action_and_value gives them but without the entropy, which the rollout does not use."""
        heads = self.heads(x)
        action = torch.stack([h.sample() for h in heads], dim=1)
        return action, sum(h.log_prob(action[:, k]) for k, h in enumerate(heads)), self.critic(x)


class RewardScale:
    """Gymnasium's NormalizeReward for a batch of envs: rewards divided by the running standard deviation of
    each env's discounted return (so a signal's scale, whatever it is, does not set the step size)."""

    def __init__(self, num_envs: int, gamma: float, epsilon: float = 1e-8):
        self.gamma, self.epsilon = gamma, epsilon
        self.discounted = np.zeros(num_envs)
        self.count, self.mean, self.var = epsilon, 0.0, 1.0

    def __call__(self, reward: np.ndarray, ended: np.ndarray) -> np.ndarray:
        self.discounted = self.discounted * self.gamma + reward
        batch_mean, batch_var, n = self.discounted.mean(), self.discounted.var(), len(reward)
        delta, total = batch_mean - self.mean, self.count + n
        self.var = (self.var * self.count + batch_var * n + delta**2 * self.count * n / total) / total
        self.mean += delta * n / total
        self.count = total
        self.discounted[ended] = 0.0
        return reward / np.sqrt(self.var + self.epsilon)


# The agent's own columns of the run folder's trials.csv (--run-dir), after env and global_step.
AGENT_COLUMNS = ["episode_return", "learning_rate", "pg_loss", "v_loss", "entropy", "approx_kl", "clip_fraction"]
# The flags that do not change what the agent learns: left out of agent.json's settings.
NOT_SETTINGS = {"config", "set", "seed", "reward", "out", "plot", "run_dir", "quiet", "threads", "torch_threads",
                "target_score", "window"}


def settings(args: argparse.Namespace) -> dict:
    """The agent's settings for agent.json: every flag that changes what it learns, as given."""
    return {k: v for k, v in vars(args).items() if k not in NOT_SETTINGS}


DRIVE_COLUMNS = ["energy_mean", "energy_min", "starving", "bumps", "meals", "distance_m", "restless_mean"]


def episode_rows(infos, global_step: int, wall_s: float, bodies, drives: bool = False) -> list:
    """The CSV rows of the episodes that ended at this step: infos["measures"] under its mask (or
    infos["episode"], Gymnasium's RecordEpisodeStatistics name), and with ``drives`` its drive measures (the
    episode's trials.csv columns, which the measures hold)."""
    key = next((k for k in ("measures", "episode") if k in infos), None)
    if key is None:
        return []
    ep = infos[key]
    rows = []
    for i in np.flatnonzero(infos["_" + key]):
        row = {"global_step": global_step, "wall_s": round(wall_s, 3), "env": int(i),
               "episode_return": float(ep["r"][i]), "length": int(ep["l"][i]),
               "score": float(ep["score"][i]), "visible": float(ep["visible"][i])}
        for name in bodies:
            row[f"attention_{name}"] = float(ep[f"attention_{name}"][i])
        if drives:
            row.update({k: (int(ep[k][i]) if k in ("bumps", "meals") else float(ep[k][i])) for k in DRIVE_COLUMNS})
        rows.append(row)
    return rows


def flatten(obs, keys, num_envs: int) -> torch.Tensor:
    """(num_envs, inputs) float32: the camera image (``keys`` None), or the banks of a Dict observation
    flattened and concatenated in the order ``keys``."""
    if keys is None:
        return torch.from_numpy(np.asarray(obs, dtype=np.float32).reshape(num_envs, -1))
    return torch.from_numpy(np.concatenate([np.asarray(obs[k], dtype=np.float32).reshape(num_envs, -1)
                                            for k in keys], axis=1))


def running(values, window: int, how=np.median) -> np.ndarray:
    """``how`` over the last ``window`` values at each point (fewer at the start)."""
    v = np.asarray(values, dtype=float)
    return np.array([how(v[max(0, k + 1 - window):k + 1]) for k in range(len(v))])


def plot(rows, bodies, window: int, target: float, path: str, title: str) -> None:
    """Score, visible and attention per body (running medians over episodes) against env steps."""
    import matplotlib  # noqa: PLC0415 - only with --plot

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt  # noqa: PLC0415

    fig, ax = plt.subplots(figsize=(8, 4.5))
    steps = np.array([r["global_step"] for r in rows])
    last = np.append(steps[1:] != steps[:-1], True)  # one point per step at which episodes ended
    drives = [k for k in ("energy_mean", "starving") if k in rows[0]]
    for key in ["score", "visible"] + [f"attention_{b}" for b in bodies] + drives:
        ax.plot(steps[last], running([r[key] for r in rows], window)[last], label=key, lw=1.5)
    ax.axhline(target, color="gray", ls="--", lw=1, label=f"score {target}")
    ax.set(xlabel="env steps", ylabel=f"running median ({window} episodes)", ylim=(0, 1.02), title=title)
    ax.legend(loc="lower right", fontsize=8)
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def main(argv=None) -> list:
    """Trains PPO; returns the finished episodes' rows (dicts with the CSV's columns)."""
    args = parse_args(argv)
    np.random.seed(args.seed)
    torch.manual_seed(args.seed)
    torch.set_num_threads(args.torch_threads)
    torch.use_deterministic_algorithms(True)
    args.linear = linear_choice(args.linear)  # agent.json records the one used

    config = autotelic.load_config(args.config, set=args.set) if args.set else args.config
    envs = autotelic.VectorArenaEnv(args.num_envs, config, reward=args.reward, threads=args.threads,
                                    continuing=args.continuing)
    bodies = list(envs.body_names)
    recorder = None
    if args.run_dir:  # the run as an autotelic run folder: one row per finished episode, as they end
        recorder = envs = autotelic.RunRecorder(envs, args.run_dir, seed=args.seed, agent="ppo_arena.py",
                                                agent_columns=AGENT_COLUMNS, agent_settings=settings(args))
        recorder.log(episode_return=lambda i, m: m["r"])
    n, steps = args.num_envs, args.num_steps
    batch_size = n * steps
    num_updates = max(1, args.total_steps // (batch_size * args.action_repeat))
    # Discrete(9): one group of 9 levels; a mobile robot's MultiDiscrete([9, 9]): turn and drive.
    space = envs.single_action_space
    nvec = [int(k) for k in np.atleast_1d(space.nvec)] if hasattr(space, "nvec") else [int(space.n)]
    groups = len(nvec)
    stop = torch.tensor([(k - 1) / 2 for k in nvec])  # each group's stop level (4 of 0..8)

    first_obs, first_infos = envs.reset(seed=args.seed)
    keys = list(first_obs.keys()) if isinstance(first_obs, dict) else None  # S's banks, in S's order
    drives = "energy" in first_infos  # the infos hold the drives, and the episode measures theirs
    prev = stop.repeat(n, 1)  # the previous step's action levels (Min * 8)

    def observe(o):
        x = flatten(o, keys, n)
        return torch.cat([x, prev / (torch.tensor(nvec) - 1)], dim=1) if args.prev_action else x

    next_obs = observe(first_obs)
    obs_size = next_obs.shape[1]

    scale = RewardScale(n, args.gamma) if args.norm_reward else None
    agent = Agent(obs_size, nvec, args.hidden, nn.Linear if args.linear == "matmul" else ConvLinear)
    # foreach: one op per step for all the tensors, not one per tensor; the same parameters, bit for bit
    optimizer = optim.Adam(agent.parameters(), lr=args.learning_rate, eps=1e-5, foreach=True)

    obs = torch.zeros((steps, n, obs_size))
    actions = torch.zeros((steps, n, groups), dtype=torch.long)
    logprobs = torch.zeros((steps, n))
    rewards = torch.zeros((steps, n))
    terminated = torch.zeros((steps, n))
    ended = torch.zeros((steps, n))  # the episode ended at this step (terminated or truncated)
    acted = torch.zeros((steps, n), dtype=torch.bool)  # False: an autoreset step, its action ignored
    values = torch.zeros((steps, n))

    columns = ["global_step", "wall_s", "env", "episode_return", "length", "score", "visible"]
    columns += [f"attention_{b}" for b in bodies] + (DRIVE_COLUMNS if drives else [])
    rows, reached = [], None
    global_step, start, cpu_start = 0, time.time(), time.process_time()
    next_reset = torch.zeros(n, dtype=torch.bool)  # Gymnasium 1.0: the next step call resets these envs
    # Seconds spent in the env's step, in the rollout's forward passes, in the whole rollout and in the update.
    timer = dict.fromkeys(("env", "forward", "rollout", "update"), 0.0)

    for update in range(1, num_updates + 1):
        if args.anneal_lr:
            optimizer.param_groups[0]["lr"] = (1.0 - (update - 1.0) / num_updates) * args.learning_rate

        for step in range(steps):
            obs[step] = next_obs
            acted[step] = ~next_reset
            t0 = time.perf_counter()
            with torch.inference_mode():
                action, logprob, value = agent.act(next_obs)
            values[step] = value.flatten()
            actions[step] = action
            logprobs[step] = logprob
            timer["forward"] += time.perf_counter() - t0
            # The action is held for --action-repeat env steps, their (scaled) rewards summed; an episode's
            # end in any env cuts the hold for all (with one env, as the C++ learner's leg start), and an
            # autoreset step (its action ignored, left out of the update) is held alone.
            summed = np.zeros(n)
            for _ in range(1 if next_reset.any() else args.action_repeat):
                global_step += n
                t1 = time.perf_counter()
                o, reward, term, trunc, infos = envs.step(action.numpy() if groups > 1 else action[:, 0].numpy())
                timer["env"] += time.perf_counter() - t1
                done = term | trunc
                reward = np.asarray(reward, dtype=np.float64)
                summed += scale(reward, done) if scale else reward
                if done.any():  # the episodes' rows only at the steps where some end
                    for row in episode_rows(infos, global_step, time.time() - start, bodies, drives):
                        rows.append(row)
                        recent = [r["score"] for r in rows[-args.window:]]
                        if (reached is None and len(recent) == args.window
                                and np.mean(recent) >= args.target_score):
                            reached = (row["global_step"], row["wall_s"])
                    break
            rewards[step] = torch.from_numpy(summed.astype(np.float32))
            terminated[step] = torch.from_numpy(term.astype(np.float32))
            ended[step] = torch.from_numpy(done.astype(np.float32))
            if args.prev_action:  # an autoreset step ignored its action: the new episode starts from stop
                prev = torch.where(acted[step][:, None], action.float(), stop)
            next_obs = observe(o)
            next_reset = torch.from_numpy(done)
            timer["rollout"] += time.perf_counter() - t0

        # GAE. With next-step autoreset the obs after an ended step is its episode's final obs, so
        # values[t + 1] (or next_value) is V(final obs): a truncated episode bootstraps from it, a terminated
        # one does not, and the lambda chain stops at every episode's end. Autoreset steps are left out below.
        t0 = time.perf_counter()
        with torch.no_grad():
            next_value = agent.get_value(next_obs).reshape(1, -1)
            cut = terminated if args.bootstrap_truncated else ended
            advantages = torch.zeros_like(rewards)
            lastgaelam = 0
            for t in reversed(range(steps)):
                nextvalues = next_value if t == steps - 1 else values[t + 1]
                delta = rewards[t] + args.gamma * nextvalues * (1.0 - cut[t]) - values[t]
                advantages[t] = lastgaelam = delta + args.gamma * args.gae_lambda * (1.0 - ended[t]) * lastgaelam
            returns = advantages + values

        b_obs = obs.reshape(-1, obs_size)
        b_logprobs, b_actions = logprobs.reshape(-1), actions.reshape(-1, groups)
        b_advantages, b_returns, b_values = advantages.reshape(-1), returns.reshape(-1), values.reshape(-1)
        b_inds = np.flatnonzero(acted.reshape(-1).numpy())
        clipfracs = []
        for epoch in range(args.update_epochs):
            np.random.shuffle(b_inds)
            for mb in np.array_split(b_inds, args.num_minibatches):
                mb = torch.from_numpy(mb)  # each buffer's rows gathered once, by index_select (faster than [mb])
                mb_logprobs, mb_adv, mb_returns, mb_values = (
                    t.index_select(0, mb) for t in (b_logprobs, b_advantages, b_returns, b_values))
                _, newlogprob, entropy, newvalue = agent.get_action_and_value(b_obs.index_select(0, mb),
                                                                              b_actions.index_select(0, mb))
                logratio = newlogprob - mb_logprobs
                ratio = logratio.exp()
                with torch.no_grad():
                    approx_kl = ((ratio - 1) - logratio).mean()
                    clipfracs.append(((ratio - 1.0).abs() > args.clip_coef).float().mean().item())

                if args.norm_adv and len(mb) > 1:
                    mb_adv = (mb_adv - mb_adv.mean()) / (mb_adv.std() + 1e-8)
                pg_loss = torch.max(-mb_adv * ratio,
                                    -mb_adv * torch.clamp(ratio, 1 - args.clip_coef, 1 + args.clip_coef)).mean()

                newvalue = newvalue.view(-1)
                if args.clip_vloss:
                    v_clipped = mb_values + torch.clamp(newvalue - mb_values, -args.clip_coef, args.clip_coef)
                    v_loss = 0.5 * torch.max((newvalue - mb_returns) ** 2, (v_clipped - mb_returns) ** 2).mean()
                else:
                    v_loss = 0.5 * ((newvalue - mb_returns) ** 2).mean()

                entropy_loss = entropy.mean()
                loss = pg_loss - args.ent_coef * entropy_loss + args.vf_coef * v_loss
                optimizer.zero_grad()
                loss.backward()
                nn.utils.clip_grad_norm_(agent.parameters(), args.max_grad_norm)
                optimizer.step()
            if args.target_kl is not None and approx_kl > args.target_kl:
                break
        timer["update"] += time.perf_counter() - t0

        if recorder is not None:  # the rows of the episodes that end from now on carry this update's
            recorder.log(learning_rate=optimizer.param_groups[0]["lr"], pg_loss=pg_loss.item(),
                         v_loss=v_loss.item(), entropy=entropy_loss.item(), approx_kl=approx_kl.item(),
                         clip_fraction=float(np.mean(clipfracs)))

        if not args.quiet:
            recent = rows[-args.window:]
            mean = (lambda key: np.mean([r[key] for r in recent]) if recent else float("nan"))
            sps = global_step / (time.time() - start)
            fed = (f"meals {mean('meals'):.2f} starving {mean('starving'):.3f} "
                   f"energy {mean('energy_mean'):.3f} " if drives else "")
            print(f"update {update}/{num_updates} step {global_step} sps {sps:.0f} episodes {len(rows)} "
                  f"score {mean('score'):.3f} visible {mean('visible'):.3f} return {mean('episode_return'):.2f} "
                  f"{fed}"
                  f"pg {pg_loss.item():.3f} v {v_loss.item():.4f} ent {entropy_loss.item():.3f} "
                  f"kl {approx_kl.item():.4f} clip {np.mean(clipfracs):.3f}", flush=True)

    threads_in_use = getattr(envs, "threads_in_use", "?")
    envs.close()
    wall, cpu = time.time() - start, time.process_time() - cpu_start  # cpu: the seconds of all its threads
    if args.out:
        with open(args.out, "w", newline="") as f:
            writer = csv.DictWriter(f, fieldnames=columns)
            writer.writeheader()
            writer.writerows(rows)
    if args.plot and rows:
        plot(rows, bodies, args.window, args.target_score, args.plot, f"PPO, reward {args.reward}")
    print(f"{global_step} env steps in {wall:.1f} s ({global_step / wall:.0f} steps/s, "
          f"{global_step / cpu:.0f} per CPU second), {len(rows)} episodes")
    share = {k: v / wall for k, v in timer.items()}
    print(f"time: env step {share['env']:.1%}, rollout forward {share['forward']:.1%}, rest of the rollout "
          f"{share['rollout'] - share['env'] - share['forward']:.1%}, GAE and update {share['update']:.1%}, "
          f"env threads in use {threads_in_use}")
    if reached:
        print(f"running mean score of {args.window} episodes first reached {args.target_score} "
              f"at step {reached[0]} ({reached[1]:.1f} s)")
    else:
        print(f"running mean score of {args.window} episodes first reached {args.target_score}: never")
    return rows


if __name__ == "__main__":
    main()
