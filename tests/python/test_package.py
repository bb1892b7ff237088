"""The package as a new user meets it: its version, its public names, its docstrings, signals(), the types of
seed, trials and n, overrides named in errors as they were written, and _core.pyi against the module."""

import __future__
import ast
import inspect
import pathlib
import re
import subprocess

import numpy as np
import pytest

import autotelic
from autotelic import _core

STUB = pathlib.Path(__file__).resolve().parents[2] / "python" / "autotelic" / "_core.pyi"
TYPING_HELPERS = {"Any", "Callable", "Iterable", "Mapping", "Optional", "Sequence", "Union", "TYPE_CHECKING",
                  "annotations"}


def _is_dunder(name):
    return name.startswith("__") and name.endswith("__")


def test_version_is_the_command_lines_version(cli):
    out = subprocess.run([cli, "--version"], check=True, capture_output=True, text=True).stdout
    assert autotelic.__version__ == autotelic.version == out.strip()


def test_star_import_gives_exactly_all():
    names = {}
    exec("from autotelic import *", names)  # noqa: S102 - the import is the behaviour under test
    assert set(names) - {"__builtins__"} == set(autotelic.__all__)


def test_all_lists_every_public_class_and_function_of_the_package():
    public = {n for n, v in vars(autotelic).items()
              if not n.startswith("_") and (inspect.isclass(v) or inspect.isfunction(v))
              and v.__module__.startswith("autotelic")}
    assert public - set(autotelic.__all__) == set()


def test_all_holds_the_new_names():
    assert {"VectorArenaEnv", "signals"} <= set(autotelic.__all__)


def test_dir_is_all_and_dunders():
    assert sorted(n for n in dir(autotelic) if not _is_dunder(n)) == sorted(autotelic.__all__)


def test_dir_shows_no_module_and_no_typing_helper():
    shown = [n for n in dir(autotelic)
             if n in TYPING_HELPERS or inspect.ismodule(getattr(autotelic, n))
             or isinstance(getattr(autotelic, n), __future__._Feature)]
    assert shown == []


def _public_members(cls):
    """(qualified name, object) of each public method and property defined by a class of the package."""
    for klass in cls.__mro__:
        if not klass.__module__.startswith("autotelic"):
            continue
        for name, member in vars(klass).items():
            if name.startswith("_"):
                continue
            if isinstance(member, (staticmethod, classmethod)):
                member = member.__func__
            if isinstance(member, property) or inspect.isfunction(member):
                yield f"{klass.__name__}.{name}", member


def test_every_public_function_class_method_and_property_has_a_docstring():
    undocumented = []
    for name in autotelic.__all__:
        obj = getattr(autotelic, name)
        if not (inspect.isclass(obj) or inspect.isfunction(obj)):
            continue
        if not inspect.getdoc(obj):
            undocumented.append(name)
        if inspect.isclass(obj):
            undocumented += [qual for qual, member in _public_members(obj) if not inspect.getdoc(member)]
    assert undocumented == []


def test_signals_are_the_registered_signals_in_order():
    assert [s["name"] for s in autotelic.signals()] == _core.signal_names().split(", ")


def test_each_signal_has_a_route_and_a_summary():
    for s in autotelic.signals():
        assert set(s) == {"name", "route", "summary"}, s
        assert s["route"] in ("map", "scalar", "mix"), s
        assert isinstance(s["summary"], str) and s["summary"], s


def test_signal_routes_are_the_registrys():
    routes = {s["name"]: s["route"] for s in autotelic.signals()}
    assert routes["error-centroid"] == routes["visual-centroid"] == routes["progress-centroid"] == "map"
    assert routes["prediction-error"] == routes["rnd"] == routes["external-score"] == routes["drives"] == "scalar"
    assert routes["mix"] == "mix"


def test_every_listed_signal_is_a_value_of_learning_signal():
    for s in autotelic.signals():
        parts = {"signal.mix.drives": 1.0} if s["name"] == "mix" else {}  # a mix needs its parts
        assert autotelic.load_config(set={"learning.signal": s["name"], **parts})["learning.signal"] == s["name"]


@pytest.fixture(scope="module")
def tiny():
    return autotelic.load_config(set={"run.controller": "handcoded"}, trials=1)


WRONG_TYPES = {
    "load_config(seed='3')": (lambda cfg, tmp: autotelic.load_config(seed="3"), "seed"),
    "load_config(seed=3.0)": (lambda cfg, tmp: autotelic.load_config(seed=3.0), "seed"),
    "load_config(seed=True)": (lambda cfg, tmp: autotelic.load_config(seed=True), "seed"),
    "load_config(trials=2.5)": (lambda cfg, tmp: autotelic.load_config(trials=2.5), "trials"),
    "load_config(trials='5')": (lambda cfg, tmp: autotelic.load_config(trials="5"), "trials"),
    "Config.replace(seed='3')": (lambda cfg, tmp: cfg.replace(seed="3"), "seed"),
    "Config.replace(trials=1.0)": (lambda cfg, tmp: cfg.replace(trials=1.0), "trials"),
    "Run.run_trials('5')": (lambda cfg, tmp: autotelic.Run(cfg).run_trials("5"), "run_trials: n"),
    "Run.run_trials(1.0)": (lambda cfg, tmp: autotelic.Run(cfg).run_trials(1.0), "run_trials: n"),
    "Run.run_trials(np.bool_)": (lambda cfg, tmp: autotelic.Run(cfg).run_trials(np.bool_(True)),
                                 "run_trials: n"),
    "run(seeds=[1.5])": (lambda cfg, tmp: autotelic.run(cfg, tmp / "r", seeds=[1.5]), "seeds"),
    "run(jobs='2')": (lambda cfg, tmp: autotelic.run(cfg, tmp / "r", seeds=[1], jobs="2"), "jobs"),
}


@pytest.mark.parametrize("call", WRONG_TYPES)
def test_a_count_or_seed_of_another_type_raises_type_error_naming_it(call, tiny, tmp_path):
    f, name = WRONG_TYPES[call]
    with pytest.raises(TypeError, match=f"^{name}: expected an integer"):
        f(tiny, tmp_path)


def test_numpy_integers_are_seeds_and_counts(tiny):
    cfg = autotelic.load_config(seed=np.int64(3), trials=np.int32(2))
    assert (cfg["run.seed"], cfg["run.trials"]) == (3, 2)
    assert list(autotelic.Run(tiny).run_trials(np.int64(1))["trial"]) == [1]


def test_a_negative_seed_raises_value_error_naming_seed():
    with pytest.raises(ValueError, match=r"^seed=-1: run\.seed: -1 is out of range"):
        autotelic.load_config(seed=-1)


def test_a_negative_seed_of_a_session_raises_value_error(tiny, tmp_path):
    with pytest.raises(ValueError, match="^seeds: .*-1"):
        autotelic.run(tiny, tmp_path / "r", seeds=[2, -1])


def test_numpy_scalars_are_set_values():
    cfg = autotelic.load_config(set={"run.trials": np.int64(4), "world.dt_s": np.float64(0.125),
                                     "learning.eta_predict": np.float32(0.2)})
    assert cfg["run.trials"] == 4
    assert cfg["world.dt_s"] == 0.125
    assert cfg["learning.eta_predict"] == pytest.approx(0.2)


def test_an_unknown_key_of_a_set_dict_is_named_as_written():
    with pytest.raises(ValueError) as e:
        autotelic.load_config(set={"foo.bar": 1})
    assert str(e.value).startswith("set={\"foo.bar\": 1}: unknown key 'foo.bar' ("), str(e.value)


def test_a_bad_value_of_a_set_dict_is_named_with_the_values_repr():
    with pytest.raises(ValueError, match=r'^set=\{"learning\.eta_predict": -1\.0\}: learning\.eta_predict: -1 is'):
        autotelic.load_config(set={"learning.eta_predict": -1.0})


def test_each_line_of_a_message_names_its_own_override():
    with pytest.raises(ValueError) as e:
        autotelic.load_config(set={"foo.bar": 1, "foo.baz": "x"})
    assert str(e.value).splitlines() == [
        "set={\"foo.bar\": 1}: unknown key 'foo.bar' (`autotelic keys` lists them all)",
        "set={\"foo.baz\": \"x\"}: unknown key 'foo.baz' (`autotelic keys` lists them all)",
    ]


def test_replace_names_a_set_dict_as_written(tiny):
    with pytest.raises(ValueError, match=r"^set=\{\"foo\.bar\": 'x\"y'\}: unknown key 'foo\.bar'"):
        tiny.replace(set={"foo.bar": 'x"y'})


def test_a_set_list_is_named_as_written():
    with pytest.raises(ValueError, match=r"^set=\[\"foo\.bar=1\"\]: unknown key 'foo\.bar'"):
        autotelic.load_config(set=["foo.bar=1"])


def test_trials_out_of_range_are_named_as_written():
    with pytest.raises(ValueError, match=r"^trials=0: run\.trials: 0 is out of range"):
        autotelic.load_config(trials=0)


def test_a_files_error_keeps_its_file_and_line_beside_a_set_dicts(tmp_path):
    path = tmp_path / "bad.toml"
    path.write_text("[run]\nno_such = 1\n")
    with pytest.raises(ValueError) as e:
        autotelic.load_config(path, set={"foo.bar": 1})
    assert str(e.value).splitlines() == [
        f"{path}:2: unknown key 'run.no_such' (`autotelic keys` lists them all)",
        "set={\"foo.bar\": 1}: unknown key 'foo.bar' (`autotelic keys` lists them all)",
    ]


def _stub_kind(node):
    """What a stub's class member or module-level definition declares: class, function, property,
    staticmethod, classmethod or attribute."""
    if isinstance(node, ast.ClassDef):
        return "class"
    if isinstance(node, ast.AnnAssign | ast.Assign):
        return "attribute"
    decorators = {d.id for d in node.decorator_list if isinstance(d, ast.Name)}
    for kind in ("property", "staticmethod", "classmethod"):
        if kind in decorators:
            return kind
    return "function"


POSITIONAL = "<positional only>"


def _stub_arguments(node):
    """(name, has a default) of each argument of a stub's function; a positional-only one (but self) is
    named POSITIONAL."""
    a = node.args
    positional = a.posonlyargs + a.args
    names = [p.arg if p not in a.posonlyargs or p.arg == "self" else POSITIONAL for p in positional]
    defaults = [False] * (len(positional) - len(a.defaults)) + [True] * len(a.defaults)
    return list(zip(names, defaults)) + [(k.arg, d is not None) for k, d in zip(a.kwonlyargs, a.kw_defaults)]


def _definitions(body):
    """name -> node of each definition in a stub's module or class body (private helpers left out)."""
    out = {}
    for node in body:
        if isinstance(node, ast.ClassDef | ast.FunctionDef):
            out[node.name] = node
        elif isinstance(node, ast.AnnAssign) and isinstance(node.target, ast.Name):
            out[node.target.id] = node
        elif isinstance(node, ast.Assign):
            out.update({t.id: node for t in node.targets if isinstance(t, ast.Name)})
    return {n: v for n, v in out.items() if not n.startswith("_") or _is_dunder(n)}


def _stub():
    """The stub's scopes: "module" and each class, each as name -> node."""
    tree = ast.parse(STUB.read_text(), str(STUB))
    module = _definitions(tree.body)
    scopes = {"module": {n: v for n, v in module.items() if not _is_dunder(n)}}
    scopes.update({n: _definitions(v.body) for n, v in module.items() if isinstance(v, ast.ClassDef)})
    return scopes


def _core_kind(member):
    if inspect.isclass(member):
        return "class"
    for kind in (property, staticmethod, classmethod):
        if isinstance(member, kind):
            return kind.__name__
    return "function" if callable(member) else "attribute"


def _core_scope(scope):
    """name -> member of _core's public names (scope "module") or of a class's own methods and properties,
    with the dunders pybind11 defines (__init__, pickling), whose docstring opens with their signature."""
    if scope == "module":
        return {n: getattr(_core, n) for n in dir(_core) if not n.startswith("_")}
    cls = getattr(_core, scope, None)
    if not inspect.isclass(cls):
        return {}
    return {n: v for n, v in vars(cls).items()
            if not n.startswith("_") or (_is_dunder(n) and (getattr(v, "__doc__", None) or "").startswith(n + "("))}


def _core_arguments(function):
    """(name, has a default) of each argument in the signature pybind11 writes atop a function's docstring; one
    without a py::arg (pybind11 calls it argN), which only a position can pass, is named POSITIONAL."""
    line = function.__doc__.splitlines()[0]
    inner = line[line.index("(") + 1:line.rindex(")", 0, line.index(" -> ") if " -> " in line else None)]
    parts, depth, start = [], 0, 0
    for i, ch in enumerate(inner):
        if ch in "[({":
            depth += 1
        elif ch in "])}":
            depth -= 1
        elif ch == "," and depth == 0:
            parts.append(inner[start:i])
            start = i + 1
    parts.append(inner[start:])
    names = [p.split(":")[0].split("=")[0].strip() for p in parts if p.strip()]
    return [(POSITIONAL if re.fullmatch(r"arg\d+", n) else n, "=" in p) for n, p in zip(names, parts)]


STUB_SCOPES = sorted(set(_stub()) | {n for n in dir(_core) if inspect.isclass(getattr(_core, n))},
                     key=lambda s: (s != "module", s))


@pytest.mark.parametrize("scope", STUB_SCOPES)
def test_the_stub_declares_every_public_name_of_core_and_no_other(scope):
    in_core, in_stub = set(_core_scope(scope)), set(_stub().get(scope, {}))
    assert (sorted(in_core - in_stub), sorted(in_stub - in_core)) == ([], []), (
        f"_core.pyi, {scope}: missing from the stub: {sorted(in_core - in_stub)}; in the stub but not in "
        f"_core: {sorted(in_stub - in_core)}")


@pytest.mark.parametrize("scope", STUB_SCOPES)
def test_the_stub_declares_each_name_as_what_it_is_with_its_arguments(scope):
    stub, core = _stub().get(scope, {}), _core_scope(scope)
    wrong = []
    for name in sorted(set(stub) & set(core)):
        declared, member = _stub_kind(stub[name]), core[name]
        actual = _core_kind(member)
        if scope != "module" and declared == "attribute":
            declared = "property"  # `x: int` in a class body declares what pybind11 makes a property
        if declared != actual:
            wrong.append(f"{name}: the stub says {declared}, _core has a {actual}")
        elif actual in ("function", "staticmethod", "classmethod"):
            function = getattr(_core, name) if scope == "module" else getattr(getattr(_core, scope), name)
            if _stub_arguments(stub[name]) != _core_arguments(function):
                wrong.append(f"{name}: the stub's arguments {_stub_arguments(stub[name])}, _core's "
                             f"{_core_arguments(function)}")
    assert wrong == [], f"_core.pyi, {scope}:\n" + "\n".join(wrong)


def test_the_built_package_holds_the_stub_and_its_pep_561_marker():
    built = pathlib.Path(autotelic.__file__).parent
    assert [(built / f).is_file() for f in ("_core.pyi", "py.typed")] == [True, True]
