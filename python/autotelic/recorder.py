"""RunRecorder: any agent's run on a VectorArenaEnv as an autotelic run folder.

One folder per agent run (one agent seed, all its envs: they are not independent replicates), which
``autotelic report`` and ``autotelic sweep aggregate`` read beside the C++ runs: config.toml (the env's
world, run.seed the agent's seed), VERSION, agent.json (the agent, its reward, its columns), trials.csv and,
once closed, summary.json. trials.csv has the columns a C++ run of that world has (the paper's, in_view_,
centred_ and attention_ per body, interest_mean, tss_BANK per predicted bank, the drives' measures with
drives), then ``env``, ``global_step`` and the agent's own columns: one row per finished episode, in the order
the episodes end, each its ``info["measures"]`` as the env gave it. The rows go through the C++ writer of
trials.csv (io/agent_run.hpp).
"""

from __future__ import annotations

import math
import numbers
import os
from typing import Any, Callable, Iterable, Mapping, Optional, Sequence, Union

import numpy as np

from . import _core

try:
    import gymnasium as _gym

    _Base = _gym.vector.VectorWrapper
except ImportError:
    _gym = None
    _Base = object

Value = Union[float, Sequence[float], Callable[[int, dict], float]]


def _reward_text(reward) -> str:
    """The env's reward as agent.json keeps it: a name, or "name=w,name=w" (ppo_arena.py's --reward)."""
    if isinstance(reward, str):
        return reward
    parts = []
    for name, weight in reward.items():
        w = repr(float(weight))
        parts.append(f"{name}={w[:-2] if w.endswith('.0') else w}")
    return ",".join(parts)


class RunRecorder(_Base):
    """Wraps ``env`` (an :class:`autotelic.VectorArenaEnv`, or a vector wrapper of one) and writes each
    episode that ends into the run folder ``run_dir``.

    ``seed``: the agent run's seed, config.toml's run.seed and summary.json's seed (None: the env config's
    run.seed). ``agent``: the agent's name, as agent.json, summary.json's controller and the report name it
    ("ppo_arena.py"). ``agent_settings``: the agent's own settings (its hyperparameters), name -> value,
    kept as text in agent.json; runs of one experiment share them, so the report groups runs by them as by
    the config, and names those that differ. ``agent_columns``: the names of the agent's own columns of trials.csv, after env and
    global_step: letters, digits and _, none a column of the world's, of env or global_step, nor starting
    with in_view_, centred_, attention_, tss_ or interest_ (trials.csv's reader would take it for one).

    Give their values with :meth:`log`; each row takes the values logged last (an empty field for a column
    never logged). ``global_step`` counts the env steps of all envs together (``num_envs`` per
    :meth:`step`, autoreset steps included, as CleanRL counts them); each row has its value after the step at
    which its episode ended.

    ``run_dir`` must not exist (its parent folders are made, as ``autotelic run`` makes them), or be empty:
    the folder is made whole or not at all. An unfinished folder of an agent run (one whose recorder was
    killed, or closed before any episode ended) with the same config (run.trials aside), agent, reward,
    settings and columns is appended to: its rows are kept (a row cut by a kill in
    the middle of its write is dropped), trial numbers and ``global_step`` go on from its last row. A
    finished folder (it has summary.json) is refused, as is anything else; a bad ``run_dir`` or column
    raises ValueError naming it, and nothing is written.

    Each row is appended to trials.csv by one write as its episode ends (the per-step path writes nothing):
    a killed recorder leaves whole rows, and its folder goes on when a recorder opens it again.
    :meth:`close` finishes the folder: config.toml's run.trials becomes the number of rows, then
    summary.json is written (its controller the agent, its signal the reward). A folder without rows is left
    unfinished.
    """

    def __init__(self, env, run_dir, *, seed: Optional[int] = None, agent: str = "python",
                 agent_columns: Iterable[str] = (), agent_settings: Optional[Mapping[str, Any]] = None):
        from . import VectorArenaEnv  # noqa: PLC0415 - the package imports this module

        base = getattr(env, "unwrapped", env)
        if not isinstance(base, VectorArenaEnv):
            raise TypeError(f"env: expected an autotelic.VectorArenaEnv (or a vector wrapper of one), got "
                            f"{type(env).__name__}")
        if not isinstance(run_dir, (str, os.PathLike)) or not os.fspath(run_dir):
            raise ValueError(f"run_dir: expected a folder's path, got {run_dir!r}")
        if isinstance(agent_columns, (str, bytes)):
            raise ValueError(f"agent_columns: expected a list of names, got the string {agent_columns!r}")
        columns = list(agent_columns)
        for c in columns:
            if not isinstance(c, str):
                raise ValueError(f"agent_columns: expected names (str), got {c!r}")
        if not isinstance(agent, str) or not agent:
            raise ValueError(f"agent: expected a name, got {agent!r}")
        if agent_settings is not None and not isinstance(agent_settings, Mapping):
            raise ValueError(f"agent_settings: expected a mapping of names to values, got {agent_settings!r}")
        settings = [(str(k), str(v)) for k, v in (agent_settings or {}).items()]
        if _gym is not None:
            super().__init__(env)
        else:
            self.env = env
        self.metadata = getattr(env, "metadata", {})  # autoreset_mode: the env's (next step)
        self.run_dir = os.fspath(run_dir)
        self.agent = agent
        self.agent_columns = columns
        config = base.config if seed is None else base.config.replace(seed=seed)
        self.seed = config["run.seed"]
        self._writer = _core.AgentRunWriter()
        self._writer.open(self.run_dir, config._core, agent, _reward_text(base.reward_kind), base.reward_scale,
                          base.num_envs, columns, settings)
        self.world_columns = [c for c in self._writer.world_columns if c != "trial"]
        self.global_step = int(self._writer.last_global_step)
        self._values: dict = {}
        self._recorder_closed = False

    def __getattr__(self, name):
        """The wrapped env's attributes (body_names, config, prediction, ...), as a plain attribute here: the
        env's own, else its VectorArenaEnv's (Gymnasium's wrappers do not pass them on)."""
        if name == "env" or name.startswith("__"):
            raise AttributeError(name)
        try:
            return getattr(self.env, name)
        except AttributeError:
            return getattr(getattr(self.env, "unwrapped", self.env), name)

    def reset(self, **kwargs):
        """The env's reset (nothing is written)."""
        return self.env.reset(**kwargs)

    @property
    def rows(self) -> int:
        """The rows of trials.csv so far (those of an appended folder included)."""
        return self._writer.rows

    def log(self, **values: Value) -> None:
        """The values of agent columns for the rows written from now on: each a number (every env's), a
        sequence of ``num_envs`` numbers (env i's the i-th) or a callable ``(env, measures) -> number``
        called as each episode ends with its env index and its ``info["measures"]`` (e.g.
        ``episode_return=lambda i, m: m["r"]``). A value is kept until logged again; None clears it (an
        empty field). A name not in ``agent_columns`` raises ValueError."""
        for name, value in values.items():
            if name not in self.agent_columns:
                raise ValueError(f"log: {name!r} is not an agent column (agent_columns: {self.agent_columns})")
            if value is not None and not callable(value) and not isinstance(value, numbers.Real):
                value = np.asarray(value, dtype=np.float64)
                if value.shape != (self.num_envs,):
                    raise ValueError(f"log: {name}: expected a number, {self.num_envs} numbers or a callable, "
                                     f"got shape {value.shape}")
            self._values[name] = value

    def _value(self, name: str, env: int, measures: dict) -> float:
        v = self._values.get(name)
        if v is None:
            return math.nan
        if callable(v):
            v = v(env, measures)
        elif isinstance(v, np.ndarray):
            v = v[env]
        return float(v)

    def step(self, actions):
        """The env's step; then each episode that ended at it becomes a row of trials.csv."""
        obs, rewards, terminations, truncations, infos = self.env.step(actions)
        self.global_step += self.num_envs
        if "measures" in infos:
            measures = infos["measures"]
            for i in np.flatnonzero(infos["_measures"]):
                row = {k: v[i] for k, v in measures.items() if not k.startswith("_")}
                values = [self._value(name, int(i), row) for name in self.agent_columns]
                self._writer.append(row, int(i), self.global_step, values)
        return obs, rewards, terminations, truncations, infos

    def close(self, **kwargs) -> None:
        """Finishes the folder (when it has rows) and closes the env; calling it again is fine."""
        if not self._recorder_closed:
            self._recorder_closed = True
            if self._writer.rows > 0:
                self._writer.close()
        self.env.close(**kwargs)
        self.closed = True

    def __del__(self):
        """Nothing: a recorder dropped without :meth:`close` leaves its folder unfinished, to be appended to
        (gymnasium's VectorEnv would close it, and so finish the folder, when it is garbage collected)."""

    def __enter__(self):
        return self

    def __exit__(self, kind, value, traceback):
        if kind is not None:  # an exception: the folder stays unfinished, to be appended to
            self._recorder_closed = True
        self.close()
        return False

    def __repr__(self) -> str:
        return f"<RunRecorder {self.run_dir!r} agent={self.agent!r} rows={self.rows} env={self.env!r}>"
