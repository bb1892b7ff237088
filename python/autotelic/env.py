"""ArenaEnv: the paper's arena as a Gymnasium-style environment, stepped by the same C++ open step.

The action is the developing robot's motor level (0 fast left .. 4 stop .. 8 fast right); the observation is
its 40 x 10 camera image, or with more senses than the camera (the config's ``senses``) a dict of each sense's
bank. An episode is one trial (both legs of the moving decoy): it is truncated at the
trial's end and never terminated. Where ``gymnasium`` is installed ArenaEnv is a ``gymnasium.Env`` with
gymnasium's spaces; elsewhere the same class works with the minimal spaces of ``autotelic.spaces``.
"""

from __future__ import annotations

import collections
from typing import Mapping, Optional, Union

import numpy as np

from . import _core, render as _render
from . import spaces as _spaces

try:
    import gymnasium as _gym

    _Base = _gym.Env
    _Box, _Discrete, _Dict = _gym.spaces.Box, _gym.spaces.Discrete, _gym.spaces.Dict
    _MultiDiscrete = _gym.spaces.MultiDiscrete
except ImportError:
    _gym = None
    _Base = object
    _Box, _Discrete, _Dict = _spaces.Box, _spaces.Discrete, _spaces.Dict
    _MultiDiscrete = _spaces.MultiDiscrete

_SEED_BOUND = 2**63  # seeds drawn for an unseeded reset lie in [0, 2**63)

Reward = Union[str, Mapping[str, float]]


def _reward_parts(reward) -> list:
    """``reward`` (a name, or a mapping of names to weights) as [(name, weight), ...]; the names are checked by
    the C++ core (ValueError there)."""
    if isinstance(reward, str):
        return [(reward, 1.0)]
    if isinstance(reward, Mapping):
        parts = []
        for name, weight in reward.items():
            if not isinstance(name, str):
                raise TypeError(f"reward: expected names (str) as the keys, got {name!r}")
            if isinstance(weight, (bool, np.bool_)) or not isinstance(weight, (int, float, np.integer, np.floating)):
                raise TypeError(f"reward: the weight of {name!r} must be a number, got {weight!r}")
            parts.append((name, float(weight)))
        if not parts:
            raise ValueError("reward: an empty dict; give a name and a weight, or \"none\"")
        return parts
    raise TypeError(f"reward: expected a name or a dict of names to weights, got {type(reward).__name__}")


def _resolved_reward(reward, config):
    """``reward``, or for None the reward of an env of ``config`` given none (experiment::default_reward):
    "score" where a body carries the legs, else the config's learning.signal (a mix: a dict of its parts)."""
    if reward is not None:
        return reward
    parts = _core.default_reward(config._core)
    if len(parts) == 1 and parts[0][1] == 1.0:
        return parts[0][0]
    return dict(parts)


REWARD_SCALES = ("none", "interest-std", "return-std")


def _reward_scale(reward_scale) -> str:
    """``reward_scale`` checked: one of REWARD_SCALES (learn/reward.hpp), else ValueError naming them."""
    if not isinstance(reward_scale, str) or reward_scale not in REWARD_SCALES:
        raise ValueError(f"reward_scale: expected one of {', '.join(map(repr, REWARD_SCALES))}, "
                         f"got {reward_scale!r}")
    return reward_scale


def _reward_range(reward, reward_scale: str = "none") -> tuple:
    if reward_scale != "none":
        return (-float("inf"), float("inf"))
    if reward == "score":
        return (0.0, 1.0)
    if reward == "none":
        return (0.0, 0.0)
    return (-float("inf"), float("inf"))


def _observation_space(config, batch: Optional[int] = None):
    """The observation space of ``config``'s senses: the camera alone is a Box (height, width) in [0, 1];
    more senses a Dict of one float32 Box (height, width) per sense, in the senses' order, within its sense's
    bounds (error in [-1, 1], the others in [0, 1]). With ``batch`` every shape gains a leading ``batch``."""
    lead = () if batch is None else (batch,)
    banks = config._core.banks
    if [b["name"] for b in banks] == ["camera"] and banks[0]["predicted"]:
        return _Box(0.0, 1.0, lead + tuple(config._core.camera_shape), np.float32)
    # An OrderedDict: gymnasium's Dict sorts the names of a plain dict; the senses' order is S's.
    return _Dict(collections.OrderedDict(
        (b["name"], _Box(b["low"], b["high"], lead + tuple(b["shape"]), np.float32))
        for b in banks))


def _action_space(core):
    """Discrete(9), the paper's motor level; a mobile robot's (``robot.mobile = true``) MultiDiscrete([9, 9]),
    its turn and drive levels."""
    if core.mobile:
        return _MultiDiscrete(np.array([9, 9], dtype=np.int64))
    return _Discrete(9)


def _seed_of(seed, name="seed") -> int:
    """A run seed from ``seed`` (an int >= 0, Python's or numpy's)."""
    if isinstance(seed, (bool, np.bool_)) or not isinstance(seed, (int, np.integer)):
        raise TypeError(f"{name}: expected an integer, got {type(seed).__name__} {seed!r}")
    if seed < 0 or seed >= 2**64:
        raise ValueError(f"{name}: expected 0 <= seed < 2**64, got {seed}")
    return int(seed)


class ArenaEnv(_Base):
    """The paper's arena (its bodies from ``config``, the paper's world by default).

    ``reward``: "score" (per step 1 - min(1, |bearing| / 60 degrees) while the moving decoy is in view, else
    0; the default where a body carries the legs, below), "none", any signal of :func:`autotelic.signals`
    ("visual-centroid", the paper's external r -1/0/+1; "prediction-error", "rnd", "learning-progress",
    "error-centroid", ...), or a dict of those names to weights, summed. A signal reads the predictions of a curiosity module the env owns: the paper's forward
    model (the prediction half of its network, Min, S, C -> H -> P, trained by step 6 on every step from the
    agent's own actions). A map-route signal rewards its r (+1, 0, -1), a scalar-route one its interest.
    ``reset(seed=s)`` makes the module new from seed s's initial weights, with its signals' state and the
    reward's scaling, so the same seed and actions give the same observations, rewards and infos;
    ``reset()`` without a seed keeps it learning. :meth:`reset_curiosity` makes it new.

    ``reward=None`` (the default) is "score" where a body carries the legs (the paper's moving decoy), and
    in a world without one (a mobile robot's, configs/homeostasis.toml) the config's ``learning.signal``,
    what a :class:`Run`'s learner of that config is rewarded by (a "mix": its ``signal.mix`` parts as a
    dict); ``reward_kind`` says which. A reward given is used as given: the
    config's signal is then not read. A reward the world cannot give raises ValueError naming it: "score"
    and "external-score" read the score of the body that carries the legs, so a world without one refuses
    them, and the message names the config's signal.

    ``reward_scale``: "none" (the default: the weighted sum of the raw parts), "interest-std" (each
    scalar-route signal part's interest over its own running standard deviation before it is weighed, as
    ``learning.signal = "mix"`` and the actor-critic's ``ac.reward_norm = "std"`` take it; "score" and
    map-route parts as they are) or "return-std" (the raw sum over the running standard deviation of its
    discounted return, discount ``ac.gamma``, as Gymnasium's NormalizeReward). Both spreads run at rate
    ``ac.reward_rate``. ``render_mode``: "rgb_array" (the arena from above beside the
    camera image, uint8 H x W x 3), "ansi" (text) or None.

    ``continuing``: False (the default): every reset starts a new world, the robot at its first place with
    full energy and the food where the config puts it. True: the episodes are the trials of one world that
    goes on, as a C++ run's do: ``reset()`` without a seed after an episode's end starts the world's next
    trial where the last one left the robot, its drives and the food (eaten food back at random places),
    and ``info["trial"]`` counts the world's trials; ``reset(seed=s)``, or one before any episode ended,
    starts a new world.

    The observation is the (10, 40) float32 camera image in [0, 1], a ``Box``. When the config's ``senses``
    are more than the camera (``set={"senses": ["camera", "sonar"]}``, configs/sonar.toml) it is a dict of
    each sense's bank of S_t, name -> (height, width) float32 (the sonar ring (1, 16), the compass (1, 12),
    the error strip (1, cells of P)), and ``observation_space`` a ``Dict`` of one ``Box`` per sense
    (error in [-1, 1], the others in [0, 1]). The ``error`` sense shows the curiosity module's last error
    of the predicted banks (zeros without a signal in the reward, and at a leg's start). A signal's module
    then reads every bank and predicts the predicted ones; "rnd" and "learning-progress", which read the
    camera image alone, raise ValueError naming ``senses``.

    ``info`` holds bearing (degrees) and visible of the moving decoy (the leg body; both absent in a world
    without one, such as configs/homeostasis.toml, where a bearing of 0 would read as centred), leg, trial,
    step, interest (the signals' weighted interest of the step), tss (the module's summed squared prediction
    error of the step), per body (``info["bodies"]``) its bearing, visible and present, and at the step that
    ends the episode ``info["measures"]``: r (the return), l (its steps), then the episode's row of
    trials.csv as a C++ run of the world writes it, every column but trial: steps, score, bearing_score,
    visible, tss, reward_pos, reward_neg, reward_zero, tau_mean (no r or temperature of the paper's here:
    0), in_view_NAME, centred_NAME and attention_NAME per body, interest_mean, tss_BANK per predicted bank
    and, with the drives' measures, energy_mean, energy_min, starving, bumps, meals, distance_m and
    restless_mean (``autotelic.RunRecorder`` writes that row). tss, interest_mean and tss_BANK are the
    module's means over the episode's compared steps (tss NaN, as trials.csv's empty field, without a
    signal in the reward).

    A mobile robot (``robot.mobile = true``, configs/homeostasis.toml; docs/how-to/drives.md) has the action
    space ``MultiDiscrete([9, 9])``: a turn level and a drive level. With the drives' measures (a mobile
    robot, or ``drives.enabled``) ``info`` also holds the drives after the step (energy, pain, restless,
    wellbeing), what the step did (bumped, meals, moved_m) and the robot's centre (x_m, y_m). The "drives"
    reward reads the well-being the step led to.
    """

    metadata = {"render_modes": ["rgb_array", "ansi"], "render_fps": 10}

    def __init__(self, config=None, *, render_mode: Optional[str] = None, reward: Optional[Reward] = None,
                 reward_scale: str = "none", continuing: bool = False):
        from . import _as_config  # noqa: PLC0415 - the package imports this module

        if not isinstance(continuing, (bool, np.bool_)):
            raise ValueError(f"continuing: expected True or False, got {continuing!r}")
        self.continuing = bool(continuing)
        if render_mode is not None and render_mode not in self.metadata["render_modes"]:
            raise ValueError(f"render_mode: expected one of {self.metadata['render_modes']} or None, got {render_mode!r}")
        self.config = _as_config(config)
        self.render_mode = render_mode
        self._reward_given = reward
        self.reward_kind = _resolved_reward(reward, self.config)
        self.reward_scale = _reward_scale(reward_scale)
        self._core = _core.EnvCore(self.config._core, _reward_parts(self.reward_kind), self.reward_scale,
                                   self.continuing)
        self.observation_space = _observation_space(self.config)
        self.action_space = _action_space(self._core)
        self.reward_range = _reward_range(self.reward_kind, self.reward_scale)
        self.np_random = np.random.default_rng()
        self._np_random_seed = None
        self._closed = False

    def reset(self, *, seed: Optional[int] = None, options: Optional[dict] = None):
        """A new run of the world: with ``seed`` its run.seed (and the env's generator reseeded), else a seed
        drawn from the env's generator (a ``continuing`` env whose episode ended: the world's next trial). With
        ``seed`` the curiosity module and the reward's scaling are made new from it too (the same seed and
        actions give the same episode); without, they keep learning.
        ``options`` may hold {"config": Config} (a new env of that config). Returns (obs, info)."""
        if seed is not None:
            run_seed = _seed_of(seed)
            self.np_random = np.random.default_rng(run_seed)
            self._np_random_seed = run_seed
        else:
            run_seed = int(self.np_random.integers(0, _SEED_BOUND))
        if options and "config" in options:
            from . import _as_config  # noqa: PLC0415

            self.config = _as_config(options["config"])
            self.reward_kind = _resolved_reward(self._reward_given, self.config)
            self._core = _core.EnvCore(self.config._core, _reward_parts(self.reward_kind), self.reward_scale,
                                       self.continuing)
            self.reward_range = _reward_range(self.reward_kind, self.reward_scale)
            self.observation_space = _observation_space(self.config)
            self.action_space = _action_space(self._core)
        obs = self._core.reset(run_seed, seed is not None)
        return obs, self._core.info()

    def step(self, action):
        """Perform motor level ``action`` (an integer 0..8) for one time step: (obs, reward, terminated,
        truncated, info), truncated at the end of the trial. A float or bool raises TypeError, a level out of
        range ValueError, a step after the episode ended (before ``reset``) RuntimeError. A mobile robot's
        action is two integer levels (turn, drive), each 0..8 (a length-2 sequence or array; drive 0 backward
        at robot.max_speed_mps, 4 still, 8 forward); a wrong length, type or level raises ValueError."""
        return self._core.step(action)

    def reset_curiosity(self) -> None:
        """Forget what the curiosity module learnt: it is made again (the weights a learner of the last
        reset's seed starts from). Nothing happens without a signal in the reward."""
        self._core.reset_curiosity()

    @property
    def prediction(self):
        """P_t: the curiosity module's prediction (10, 40) of the observation the last step returned (what
        the step's reward compared it with), a copy; with more senses than the camera a dict of the
        predicted banks (name -> (height, width)); None without a signal in the reward."""
        return self._core.prediction()

    def render(self):
        """The current frame as the render mode says (None without one)."""
        if self.render_mode is None:
            return None
        obs = self._core.camera()  # the camera image whatever the senses
        scene = self._core.scene()
        if self.render_mode == "rgb_array":
            return _render.rgb_array(scene, obs)
        return _render.ansi(scene, obs, self._core.info())

    def close(self) -> None:
        """Nothing to release; calling it again is fine."""
        self._closed = True

    def __repr__(self) -> str:
        return f"<ArenaEnv reward={self.reward_kind!r} render_mode={self.render_mode!r}>"
