"""autotelic from Python: the arena and the developing robot of Meeden, Marshall & Blank (2004).

Thin bindings over the same C++ as the command line (the C extension ``autotelic._core``): configs are read
and checked by the C++ config code, runs are driven by the open step ``experiment::step``, and run folders
are written and read by ``io/``.

    import autotelic
    cfg = autotelic.load_config("configs/paper-internal.toml", seed=3, trials=20)
    run = autotelic.Run(cfg)
    cols = run.run_trials(20)          # trials.csv columns as numpy arrays
    print(cols["score"][-5:])
"""

from __future__ import annotations

import collections.abc as _abc
import numbers as _numbers
import tomllib as _tomllib
import typing as _typing

from . import _core
from .env import ArenaEnv
from .vector_env import VectorArenaEnv
from .recorder import RunRecorder

if _typing.TYPE_CHECKING:
    from typing import Any, Callable, Iterable, Mapping, Optional, Sequence, Union

__all__ = ["Config", "Run", "Trials", "ArenaEnv", "VectorArenaEnv", "RunRecorder", "load_config", "keys", "signals", "run",
           "read_run", "version"]

version = _core.version
__version__ = _core.version


def __dir__() -> list:
    """The public names (``__all__``) and the module's dunders, without the imported modules and the typing
    helpers (PEP 562)."""
    return sorted(__all__ + [n for n in globals() if n.startswith("__") and n.endswith("__")])


def _literal(value: Any) -> str:
    """``value`` as the user would have written it in Python: its repr, a string in double quotes."""
    text = repr(value)
    if isinstance(value, str) and text.startswith("'") and '"' not in value:
        text = '"' + text[1:-1] + '"'
    return text


def _integer(name: str, value: Any) -> int:
    """``value`` as an int: an int or a numpy integer (not a bool); else TypeError naming ``name``."""
    if isinstance(value, bool) or not isinstance(value, _numbers.Integral):
        raise TypeError(f"{name}: expected an integer, got {type(value).__name__} {value!r}")
    return int(value)


def _toml_value(key: str, value: Any) -> str:
    """A Python value as a TOML literal for a ``key=value`` override (strings are quoted, lists are arrays)."""
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, _numbers.Integral):  # numpy integers too
        return repr(int(value))
    if isinstance(value, _numbers.Real):  # a numpy float's str is its shortest digits; its repr is not TOML
        return str(value) if type(value).__module__ == "numpy" else repr(float(value))
    if isinstance(value, str):  # as config.toml writes a string (C++'s one writer of TOML values)
        return _core.toml_string(value)
    if isinstance(value, (list, tuple)):  # an array, such as senses = ["camera", "sonar"]
        return "[" + ", ".join(_toml_value(key, v) for v in value) + "]"
    raise ValueError(f"{key}: cannot set it to {value!r}: expected a bool, number, string or a list of them")


def _overrides(set: Union[None, Mapping[str, Any], Iterable[str]], seed: Any, trials: Any) -> list:
    """The ``key=value`` overrides of ``set`` (a mapping, or strings already ``key=value``), then seed and
    trials, each as a pair (override, how the caller wrote it) so that error messages can name the latter."""
    out = []
    if isinstance(set, str):
        out.append((set, f"set={_literal(set)}"))
    elif isinstance(set, _abc.Mapping):
        out += [(f"{k}={_toml_value(k, v)}", f"set={{{_literal(k)}: {_literal(v)}}}") for k, v in set.items()]
    elif set is not None:
        out += [(o, f"set=[{_literal(o)}]") for o in set]
    if seed is not None:
        out.append((f"run.seed={_integer('seed', seed)}", f"seed={seed!r}"))
    if trials is not None:
        out.append((f"run.trials={_integer('trials', trials)}", f"trials={trials!r}"))
    return out


def _as_written(message: str, overrides: list) -> str:
    """The config code's ``message`` with each line's ``--set KEY=VALUE: `` origin (the command line's form)
    as the caller wrote it in Python, e.g. ``set={"foo.bar": 1}: ``."""
    prefixes = sorted(((f"--set {o}: ", f"{w}: ") for o, w in overrides), key=lambda p: -len(p[0]))
    out, i = [], 0
    while i < len(message):
        for prefix, written in prefixes:
            if message.startswith(prefix, i):
                out.append(written)
                i += len(prefix)
                break
        end = message.find("\n", i)
        end = len(message) if end < 0 else end + 1
        out.append(message[i:end])
        i = end
    return "".join(out)


def _configured(load: Callable[[list], _core.Config], overrides: list) -> Config:
    """``load(override strings)`` as a Config; its ValueError names each override as the caller wrote it."""
    try:
        core = load([o for o, _ in overrides])
    except ValueError as e:
        raise ValueError(_as_written(str(e), overrides)) from None
    return Config(core)


class Config:
    """A resolved, validated config: ``cfg["learning.eta_predict"]``, ``cfg.keys()``, ``cfg.to_toml()``.

    Made by :func:`load_config`; ``cfg.replace(...)`` returns a copy with more overrides.
    """

    def __init__(self, core: "_core.Config"):
        self._core = core
        self._toml = core.to_toml()
        # Each key's value as config.toml writes it, read by the TOML reader (every key is one line of TOML).
        self._values = {k: _tomllib.loads("v = " + v)["v"] for k, v in core.key_values()}

    def __getitem__(self, key: str) -> Any:
        for name in (key, "body." + key):  # the paper's decoy.KEY is body.decoy.KEY
            if name in self._values:
                return self._values[name]
        raise KeyError(f"{key}: no such key (autotelic.keys() lists them)")

    def __contains__(self, key: object) -> bool:
        return key in self._values or f"body.{key}" in self._values

    def keys(self) -> list:
        """Every key of the config, as in ``autotelic keys``."""
        return list(self._values)

    def items(self) -> list:
        """(key, value) pairs of every key."""
        return list(self._values.items())

    def to_toml(self) -> str:
        """The resolved config as TOML (what a run folder's config.toml holds)."""
        return self._toml

    def replace(self, set=None, *, seed=None, trials=None) -> "Config":
        """A copy with further overrides (``set`` as in :func:`load_config`)."""
        return _configured(lambda o: _core.load_config_text(self._toml, "<config>", o),
                           _overrides(set, seed, trials))

    def __repr__(self) -> str:
        return f"<autotelic.Config seed={self['run.seed']} trials={self['run.trials']} controller={self['run.controller']!r}>"


def load_config(path: Optional[str] = None, *, set=None, seed: Optional[int] = None,
                trials: Optional[int] = None) -> Config:
    """Read a TOML config (or the defaults when ``path`` is None) with overrides, as ``autotelic run`` does.

    ``set`` is a mapping {"table.key": value} (a value a bool, number, string or list of them, e.g.
    ``{"senses": ["camera", "sonar"]}``) or a list of "table.key=value" strings; ``seed`` and ``trials``
    are run.seed and run.trials, integers (Python's or numpy's; anything else raises TypeError). A bad file,
    key or value raises ValueError with the command line's message, an override named as it was written here
    (``set={"foo.bar": 1}: unknown key 'foo.bar' ...``).
    """
    return _configured(lambda o: _core.load_config(None if path is None else str(path), o),
                       _overrides(set, seed, trials))


def _as_config(config) -> Config:
    if config is None:
        return load_config()
    if isinstance(config, Config):
        return config
    if isinstance(config, (str, bytes)) or hasattr(config, "__fspath__"):
        return load_config(config)
    raise TypeError(f"expected an autotelic.Config, a config path or None, got {type(config).__name__}")


def keys() -> list:
    """Every config key: dicts of name, type, default (as TOML), range ((lo, hi, lo_open, hi_open) or None), doc."""
    return _core.list_keys()


def signals() -> list:
    """Every registered signal (the values of ``learning.signal``) in the order ``autotelic keys`` lists them:
    dicts of name, route ("map": the paper's centroid rule over a per-pixel map; "scalar": one interest per
    step against a running baseline; "mix": the weighted signals of [signal.mix]) and summary (one line)."""
    return _core.signal_info()


class Trials(dict):
    """The trials.csv columns as numpy arrays, in the file's order: the paper's (trial, steps, score,
    bearing_score, visible, tss, reward_pos, reward_neg, reward_zero, tau_mean), then in_view_NAME,
    centred_NAME and attention_NAME for each body of the world, then interest_mean (the signal's mean
    interest per trial), then for an actor-critic run value_mean and td_error_mean, when the senses are
    more than the camera tss_BANK for each predicted bank (the trial's mean squared error of its cells), for
    a robot with drives energy_mean, energy_min, starving, bumps, meals, distance_m and restless_mean, for
    a mixed signal interest_NAME for each of its parts, and for a learner with PPO's columns ppo_value_mean,
    ppo_approx_kl, ppo_clip_fraction and ppo_entropy (NaN in a trial in which no update ended), in the order
    of experiment/trial_columns.hpp."""

    def to_pandas(self):
        """The same as a pandas DataFrame (needs pandas)."""
        import pandas  # noqa: PLC0415 - optional dependency

        return pandas.DataFrame(dict(self))


class Run:
    """One developing robot (learner or hand-coded, as the config says) in its world, in memory.

    ``signal`` is an optional Python callable ``(image, prediction, error_map) -> (r, tau)`` replacing the
    config's learning.signal (steps 2 and 3): r in {-1, 0, +1}, tau in [0, 100]; it may return
    ``(r, tau, interest)``, the interest going to the trials' interest_mean. It is called at every step
    that has a previous prediction (not a leg's first step) with read-only (10, 40) float32 views of S_t,
    P_(t-1) and E_t = S_t - P_(t-1); if it has a ``reset()`` method, that is called at every leg start. An
    exception it raises propagates; the run is then unusable. Under ``learning.learner = "actor-critic"`` a
    Python signal is on the map route: its r is the reward. A Python signal needs the camera alone
    (``senses = ["camera"]``, the default); with more senses it raises ValueError.

    With more senses than the camera (the config's ``senses``, e.g. configs/sonar.toml), :attr:`banks` shows
    S_t bank by bank and :attr:`prediction_banks` P_t; :attr:`image` stays the camera's image.
    """

    def __init__(self, config=None, *, signal: Optional[Callable] = None, _core_run=None):
        self._run = _core_run if _core_run is not None else _core.Run(_as_config(config)._core, signal)

    def step(self) -> dict:
        """One time step; returns trial, step (in the trial), leg, r and tau (None when the step had no
        feedback), motor_level, bearing (degrees, of the moving decoy), visible, interest (the (col, row)
        centroid of the step's map, or None), and for ``learning.learner = "actor-critic"`` value (V of the
        step's motor pass) and td_error (None at a leg's first step); both are None for crbp.

        With the drives' measures (``robot.mobile = true`` or ``drives.enabled``; docs/how-to/drives.md) also the
        drives after the step: energy, pain, restless, wellbeing (W_t, each in [0, 1] but W), what the step did:
        bumped, meals, moved_m (m), drive_level (the drive group's level 0..8, 4 still), and the robot's centre
        x_m, y_m (m)."""
        return self._run.step()

    def run_trials(self, n: int) -> Trials:
        """Run ``n`` trials (finishing the current one first); their trials.csv columns.

        The GIL is released meanwhile; with a Python signal it is held between the signal's calls (a release
        and an acquire per step would cost more than the call) and the interpreter hands it to other threads
        every switch interval while the signal runs."""
        return Trials(self._run.run_trials(_integer("run_trials: n", n)))

    def trials(self) -> Trials:
        """The trials.csv columns of every trial so far."""
        return Trials(self._run.trials())

    def trials_csv(self) -> str:
        """trials.csv's text for the trials so far, the bytes ``autotelic run`` writes."""
        return self._run.trials_csv()

    def save(self, path) -> None:
        """Write a checkpoint into the folder ``path`` (config.toml and checkpoint.bin).

        Checkpoints are taken at a trial boundary only (the checkpoint format, io/checkpoint.hpp): in the
        middle of a trial, and for a run with a Python signal, this raises ValueError saying why.
        """
        self._run.save(str(path))

    @classmethod
    def load(cls, path) -> "Run":
        """The run saved in ``path`` by :meth:`save`; it goes on to the same bytes as if never stopped.

        A key of ``path``/config.toml whose value differs from the saved run's raises ValueError naming it
        and both values; a key config.toml does not name is at its default."""
        return cls(_core_run=_core.Run.load(str(path)))

    def checkpoint_bytes(self) -> bytes:
        """The checkpoint's bytes now (at a trial boundary), for comparing runs."""
        return self._run.checkpoint_bytes()

    @property
    def config(self) -> Config:
        """The run's config."""
        return Config(self._run.config)

    @property
    def image(self):
        """S_t: the live (10, 40) float32 camera image, read-only, no copy."""
        return self._run.image

    @property
    def prediction(self):
        """P_t: the live (10, 40) prediction of the next image, made by the last step's step 8 (the next step
        compares S_(t+1) with it); None without a learner, or when the senses do not predict the camera.
        With several predicted banks it is the camera's part of P (``prediction_banks["camera"]``)."""
        return self._run.prediction

    @property
    def error_map(self):
        """E_t: the live (10, 40) map of the last step's step 2, S_t - P_(t-1) for the error signals (None
        without a learner, or when the senses do not predict the camera; with several predicted banks the
        camera's part of the map)."""
        return self._run.error_map

    @property
    def banks(self) -> dict:
        """S_t bank by bank: each sense's name (in the order of the config's ``senses``) -> a live read-only
        float32 view (height, width) of its cells, no copy: "camera" (10, 40) (the same cells as
        :attr:`image`), "sonar" (1, 16) in [0, 1], "heading" (1, 12), "error" E_(t-1) (1, cells of P, or the
        one predicted bank's shape). The camera alone: {"camera": image}."""
        return self._run.banks

    @property
    def prediction_banks(self) -> Optional[dict]:
        """P_t bank by bank: each predicted sense's name -> a live read-only float32 view (height, width) of
        the network's prediction, made by the last step's step 8, as :attr:`prediction` (the next step
        compares S_(t+1)'s banks with it; zeros before the first step). None without a learner."""
        return self._run.prediction_banks

    @property
    def weights(self) -> Optional[dict]:
        """Tensor name -> live read-only view of the network's weights (None without a network)."""
        return self._run.weights

    @property
    def in_trial(self) -> bool:
        """True between a trial's first and last step (save() refuses then)."""
        return self._run.in_trial

    @property
    def steps_done(self) -> int:
        """Steps run so far."""
        return self._run.steps_done

    @property
    def trials_done(self) -> int:
        """Trials finished so far."""
        return self._run.trials_done

    @property
    def heading(self) -> float:
        """The developing robot's heading, degrees counter-clockwise from east."""
        return self._run.heading

    @property
    def position(self) -> tuple:
        """The developing robot's centre (x, y) in m from the arena's centre (always (0, 0) for the paper's
        fixed robot; a mobile robot's moves)."""
        return self._run.position


def run(config, out, *, seeds: Optional[Union[Sequence[int], range, str]] = None, jobs: int = 1,
        force: bool = False) -> str:
    """Do what ``autotelic run`` does: the config's run into the folder ``out`` (or, with ``seeds``, each
    seed into out/seed-K, ``jobs`` at a time). ``seeds`` is a sequence of seeds (integers, 0 or more) or
    "A-B". Returns ``out``."""
    cfg = _as_config(config)
    if isinstance(seeds, str):
        a, _, b = seeds.partition("-")
        try:
            seeds = range(int(a), int(b or a) + 1)
        except ValueError:
            raise ValueError(f"seeds: expected A-B with A <= B (or one seed A), got {seeds!r}") from None
    seed_list = [_integer("seeds", s) for s in seeds] if seeds is not None else []
    if seeds is not None and not seed_list:
        raise ValueError("seeds: no seed given")
    if any(s < 0 for s in seed_list):
        raise ValueError(f"seeds: expected seeds of 0 or more, got {min(seed_list)}")
    _core.run_session(cfg._core, str(out), seed_list, _integer("jobs", jobs), bool(force))
    return str(out)


def read_run(dir) -> Trials:
    """A finished run folder's trials.csv columns as numpy arrays (``.to_pandas()`` gives a DataFrame)."""
    trials, _config = _core.read_run(str(dir))
    return Trials(trials)


try:  # where gymnasium is installed, ArenaEnv is registered
    import gymnasium as _gym

    _gym.register(id="autotelic/Arena-v0", entry_point="autotelic.env:ArenaEnv")
except ImportError:
    pass
except Exception:  # already registered (a reload)
    pass
