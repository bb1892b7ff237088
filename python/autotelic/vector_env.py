"""VectorArenaEnv: many arenas stepped at once in C++, following Gymnasium 1.x's ``VectorEnv`` conventions.

Every env is an :class:`autotelic.ArenaEnv` (the same world, reward and curiosity module per env); a batch
step runs in C++ with the GIL released, spread over ``threads``. Env i of an env seeded s gives exactly what
an ``ArenaEnv`` seeded s + i gives for the same actions, autoresets included, whatever ``threads`` is.
With more senses than the camera the observations are a dict of each sense's (num_envs, height, width) bank.
"""

from __future__ import annotations

from typing import Optional, Sequence, Union

import numpy as np

from . import _core, render as _render
from . import spaces as _spaces
from .env import (Reward, _SEED_BOUND, _observation_space, _resolved_reward, _reward_parts, _reward_range,
                  _reward_scale, _seed_of)

try:
    import gymnasium as _gym

    _Base = _gym.vector.VectorEnv
    _MultiDiscrete = _gym.spaces.MultiDiscrete
    _AUTORESET = {"autoreset_mode": _gym.vector.AutoresetMode.NEXT_STEP} if hasattr(_gym.vector, "AutoresetMode") \
        else {"autoreset_mode": "next_step"}
except ImportError:
    _gym = None
    _Base = object
    _MultiDiscrete = _spaces.MultiDiscrete
    _AUTORESET = {"autoreset_mode": "next_step"}


class VectorArenaEnv(_Base):
    """``num_envs`` arenas of ``config`` (the paper's world by default), with ArenaEnv's ``reward`` (None:
    "score" where a body carries the legs, else the config's ``learning.signal``; ``reward_kind`` says which)
    and ``reward_scale`` (each env scales its own rewards).

    Gymnasium 1.0's conventions: ``reset(seed=, options=)`` returns ``(obs, infos)``; ``step(actions)``
    returns ``(obs, rewards, terminations, truncations, infos)``, arrays of length ``num_envs``. An env
    whose episode (one trial) ended is reset by the next ``step`` (its action ignored, reward 0, both flags
    False): ``metadata["autoreset_mode"]`` is next step. ``infos`` is a dict of arrays with Gymnasium's
    ``_name`` masks: bearing and visible (not in a world without a leg body), leg, step, interest, tss,
    ``bodies`` (per body bearing, visible and present) and, for the envs whose episode ended at this step,
    ``measures`` (masked by ``_measures``; 0 for the others): r, l and the episode's trials.csv row, ArenaEnv's
    ``info["measures"]`` batched. With the drives' measures (a mobile robot, or
    ``drives.enabled``) also energy, pain, restless, wellbeing, bumped, meals, moved_m, x_m and y_m.
    A mobile robot's actions are (num_envs, 2): a turn and a drive level per env (``single_action_space``
    ``MultiDiscrete([9, 9])``).

    Observations are ArenaEnv's batched: (num_envs, 10, 40) float32 for the camera alone; with more senses
    than the camera (the config's ``senses``) a dict of each sense's (num_envs, height, width) bank, and
    ``single_observation_space`` and ``observation_space`` are ``Dict`` spaces of one ``Box`` per sense.

    ``continuing``: as ArenaEnv's; True: each env's episodes are the trials of its one world that goes on
    (an autoreset and an unseeded reset after an episode's end start its next trial), as a C++ run's.

    ``threads``: how many threads step the batch (never more than ``num_envs``); 0: the cores this process may
    use, in a pool that times the batch on one thread and on all and uses the faster (a cheap batch, such as
    ``reward="score"``'s, is faster on one: waking the others costs more than they save), probing again every
    4096 steps.
    Each env has its own curiosity module. An env reset with a seed (``reset(seed=...)``) makes its module and
    its reward's scaling new from that seed, as ArenaEnv does; an env reset without one (a None in the seed
    list, ``reset()``) and every autoreset keep it learning. :meth:`reset_curiosity` makes them new.
    """

    metadata = {"render_modes": ["rgb_array"], "render_fps": 10, **_AUTORESET}

    def __init__(self, num_envs: int, config=None, *, reward: Optional[Reward] = None, threads: int = 0,
                 render_mode: Optional[str] = None, reward_scale: str = "none", continuing: bool = False):
        from . import _as_config  # noqa: PLC0415 - the package imports this module
        import os  # noqa: PLC0415

        if isinstance(num_envs, (bool, np.bool_)) or not isinstance(num_envs, (int, np.integer)):
            raise TypeError(f"num_envs: expected an integer, got {type(num_envs).__name__} {num_envs!r}")
        if num_envs < 1:
            raise ValueError(f"num_envs: expected 1 or more, got {num_envs}")
        if isinstance(threads, (bool, np.bool_)) or not isinstance(threads, (int, np.integer)):
            raise TypeError(f"threads: expected an integer, got {type(threads).__name__} {threads!r}")
        if threads < 0:
            raise ValueError(f"threads: expected 0 (the machine's cores) or more, got {threads}")
        if render_mode is not None and render_mode not in self.metadata["render_modes"]:
            raise ValueError(f"render_mode: expected one of {self.metadata['render_modes']} or None, got {render_mode!r}")
        if not isinstance(continuing, (bool, np.bool_)):
            raise ValueError(f"continuing: expected True or False, got {continuing!r}")
        self.continuing = bool(continuing)
        self.config = _as_config(config)
        self.num_envs = int(num_envs)
        self.render_mode = render_mode
        self.reward_kind = _resolved_reward(reward, self.config)
        self.reward_scale = _reward_scale(reward_scale)
        self._core = _core.VectorEnvCore(self.config._core, _reward_parts(self.reward_kind), self.num_envs,
                                         int(threads), self.reward_scale, self.continuing)
        self.single_observation_space = _observation_space(self.config)
        self.observation_space = _observation_space(self.config, self.num_envs)
        if self._core.mobile:  # a turn and a drive level per env
            self.single_action_space = _MultiDiscrete(np.array([9, 9], dtype=np.int64))
            self.action_space = _MultiDiscrete(np.full((self.num_envs, 2), 9, dtype=np.int64))
        else:
            self.single_action_space = _spaces_discrete(9)
            self.action_space = _MultiDiscrete(np.full(self.num_envs, 9, dtype=np.int64))
        self.reward_range = _reward_range(self.reward_kind, self.reward_scale)
        self.body_names = list(self._core.body_names)
        self._rngs = [np.random.default_rng() for _ in range(self.num_envs)]
        self._reset_seeds = np.zeros(self.num_envs, dtype=np.uint64)
        self._started = False
        self.closed = False

    @property
    def threads(self) -> int:
        """The threads that step the batch."""
        return self._core.threads

    @property
    def threads_in_use(self) -> int:
        """The threads the next step uses: ``threads``, or 1 where ``threads=0``'s pool found one faster."""
        return self._core.threads_in_use

    def reset(self, *, seed: Union[None, int, Sequence[Optional[int]]] = None, options: Optional[dict] = None):
        """New episodes of every env: ``seed`` an int (env i gets seed + i), a list of seeds (None: drawn)
        or None (each env draws its seed from its generator, as ArenaEnv does). An env given a seed makes its
        curiosity module and reward scaling new from it; an env that draws one keeps them learning. Returns
        ``(obs, infos)``. ``options`` is accepted for Gymnasium's signature; none is read."""
        self._check_open()
        if seed is None:
            seeds = [None] * self.num_envs
        elif isinstance(seed, (list, tuple, np.ndarray)):
            seeds = list(seed)
            if len(seeds) != self.num_envs:
                raise ValueError(f"seed: expected {self.num_envs} seeds, got {len(seeds)}")
        else:
            base = _seed_of(seed)
            seeds = [base + i for i in range(self.num_envs)]
        run_seeds = np.empty(self.num_envs, dtype=np.uint64)
        restart = np.zeros(self.num_envs, dtype=np.uint8)
        for i, s in enumerate(seeds):
            if s is None:
                run_seeds[i] = int(self._rngs[i].integers(0, _SEED_BOUND))
            else:
                s = _seed_of(s, f"seed[{i}]")
                self._rngs[i] = np.random.default_rng(s)
                run_seeds[i] = s
                restart[i] = 1
        obs, infos = self._core.reset(run_seeds, restart)
        self._started = True
        return obs, infos

    def step(self, actions):
        """One step of every env: ``actions`` an integer array (num_envs,) of motor levels 0..8, or for a mobile
        robot (num_envs, 2) of (turn, drive) levels 0..8 (a wrong shape, dtype or level raises ValueError).
        Returns ``(obs, rewards, terminations, truncations, infos)``."""
        if not self._started:
            self._check_open()
            raise RuntimeError("step: call reset() first")
        if self._core.any_autoreset():
            for i in np.flatnonzero(self._core.autoreset()):
                self._reset_seeds[i] = int(self._rngs[i].integers(0, _SEED_BOUND))
        return self._core.step(actions, self._reset_seeds)

    def reset_curiosity(self, index: Optional[int] = None) -> None:
        """Forget what env ``index``'s curiosity module learnt (every env's when None)."""
        self._core.reset_curiosity(index)

    def prediction(self, index: int):
        """Env ``index``'s module's prediction (10, 40) of the observation its last step returned (with more
        senses than the camera a dict of the predicted banks), or None."""
        return self._core.prediction(int(index))

    def render(self):
        """Env 0 from above beside its camera image (uint8 H x W x 3) with render_mode "rgb_array", else None."""
        if self.render_mode is None:
            return None
        return _render.rgb_array(self._core.scene(0), self._core.camera(0))

    def close(self, **kwargs) -> None:
        """Stops the threads; calling it again is fine."""
        if not self.closed:
            self._core = _ClosedCore()
            self.closed = True

    def _check_open(self):
        if self.closed:
            raise RuntimeError("this VectorArenaEnv is closed")

    def __repr__(self) -> str:
        return (f"<VectorArenaEnv num_envs={self.num_envs} reward={self.reward_kind!r} "
                f"threads={self._core.threads if not self.closed else 0}>")


class _ClosedCore:
    threads = 0

    def __getattr__(self, name):
        raise RuntimeError("this VectorArenaEnv is closed")


def _spaces_discrete(n):
    return _gym.spaces.Discrete(n) if _gym is not None else _spaces.Discrete(n)

