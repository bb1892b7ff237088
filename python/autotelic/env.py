"""ArenaEnv: the paper's arena as a Gymnasium-style environment, stepped by the same C++ open step.

The action is the developing robot's motor level (0 fast left .. 4 stop .. 8 fast right); the observation is
its 40 x 10 camera image. An episode is one trial (both legs of the moving decoy): it is truncated at the
trial's end and never terminated. Where ``gymnasium`` is installed ArenaEnv is a ``gymnasium.Env`` with
gymnasium's spaces; elsewhere the same class works with the minimal spaces of ``autotelic.spaces``.
"""

from __future__ import annotations

from typing import Any, Optional

import numpy as np

from . import _core, render as _render
from . import spaces as _spaces

try:
    import gymnasium as _gym

    _Base = _gym.Env
    _Box, _Discrete = _gym.spaces.Box, _gym.spaces.Discrete
except ImportError:
    _gym = None
    _Base = object
    _Box, _Discrete = _spaces.Box, _spaces.Discrete

_SEED_BOUND = 2**63  # seeds drawn for an unseeded reset lie in [0, 2**63)


class ArenaEnv(_Base):
    """The paper's arena (its bodies from ``config``, the paper's world by default).

    ``reward``: "score" (per step 1 - min(1, |bearing| / 60 degrees) while the moving decoy is in view, else
    0), "visual-centroid" (the paper's external r, -1/0/+1) or "none". ``render_mode``: "rgb_array" (the arena
    from above beside the camera image, uint8 H x W x 3), "ansi" (text) or None. ``info`` holds bearing
    (degrees), visible, leg, trial, step and per body its bearing and visible.
    """

    metadata = {"render_modes": ["rgb_array", "ansi"], "render_fps": 10}

    def __init__(self, config=None, *, render_mode: Optional[str] = None, reward: str = "score"):
        from . import _as_config  # noqa: PLC0415 - the package imports this module

        if render_mode is not None and render_mode not in self.metadata["render_modes"]:
            raise ValueError(f"render_mode: expected one of {self.metadata['render_modes']} or None, got {render_mode!r}")
        self.config = _as_config(config)
        self.render_mode = render_mode
        self.reward_kind = reward
        self._core = _core.EnvCore(self.config._core, reward)
        height, width = self.config._core.camera_shape
        self.observation_space = _Box(0.0, 1.0, (height, width), np.float32)
        self.action_space = _Discrete(9)
        self.reward_range = (-1.0, 1.0) if reward == "visual-centroid" else (0.0, 1.0)
        self.np_random = np.random.default_rng()
        self._np_random_seed = None
        self._closed = False

    def reset(self, *, seed: Optional[int] = None, options: Optional[dict] = None):
        """A new run of the world: with ``seed`` its run.seed (and the env's generator reseeded), else a seed
        drawn from the env's generator. ``options`` may hold {"config": Config}. Returns (obs, info)."""
        if seed is not None:
            self.np_random = np.random.default_rng(seed)
            self._np_random_seed = seed
            run_seed = int(seed)
        else:
            run_seed = int(self.np_random.integers(0, _SEED_BOUND))
        if options and "config" in options:
            from . import _as_config  # noqa: PLC0415

            self.config = _as_config(options["config"])
            self._core = _core.EnvCore(self.config._core, self.reward_kind)
        if run_seed < 0:
            raise ValueError(f"seed: expected 0 or more, got {seed}")
        obs = self._core.reset(run_seed)
        return obs, self._core.info()

    def step(self, action):
        """Perform motor level ``action`` for one time step: (obs, reward, terminated, truncated, info),
        truncated at the end of the trial."""
        return self._core.step(int(action))

    def render(self):
        """The current frame as the render mode says (None without one)."""
        if self.render_mode is None:
            return None
        obs = self._core.observation()
        scene = self._core.scene()
        if self.render_mode == "rgb_array":
            return _render.rgb_array(scene, obs)
        return _render.ansi(scene, obs, self._core.info())

    def close(self) -> None:
        """Nothing to release; calling it again is fine."""
        self._closed = True

    def __repr__(self) -> str:
        return f"<ArenaEnv reward={self.reward_kind!r} render_mode={self.render_mode!r}>"
