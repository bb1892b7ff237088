#!/usr/bin/env python3
"""Writes docs/reference/python.md, the Python API reference, from the docstrings of the built module.

Every public name (``autotelic.__all__``) gets a section; a class lists the members it defines itself
(not those it inherits from ``dict``), each with its signature and its docstring. Run with PYTHONPATH at
the build's python/ folder (scripts/docs does). Usage: python_reference.py [OUT]   (default: stdout)
The page is the package as it reads without Gymnasium, wherever it is made: where gymnasium was imported,
it is made in a fresh interpreter in which gymnasium does not import.
"""

from __future__ import annotations

import inspect
import os
import pathlib
import subprocess
import sys

import autotelic

HEADER = """# Python API

Generated from the docstrings of the `autotelic` module by `scripts/docs` (`scripts/python_reference.py`);
a test fails when a public name is missing here. How to use it: [Python and RL agents](../python.md).

```python
import autotelic   # with PYTHONPATH=build/python, or through .venv/bin/python (scripts/python)
```

As the package reads without Gymnasium. Where gymnasium is installed, `ArenaEnv` is also a `gymnasium.Env`,
`VectorArenaEnv` a `gymnasium.vector.VectorEnv`, their spaces are gymnasium's, and
`VectorArenaEnv.metadata["autoreset_mode"]` is `gymnasium.vector.AutoresetMode.NEXT_STEP` (Gymnasium 1.1
and later).
"""


class _Plain:
    """An annotation written as it reads in the source (``from __future__ import annotations`` keeps them as
    strings, which inspect would print quoted)."""

    def __init__(self, text: str):
        self.text = text.strip("'\"")

    def __repr__(self) -> str:
        return self.text


def _plain(annotation):
    return _Plain(annotation) if isinstance(annotation, str) else annotation


def signature(obj, name: str) -> str:
    """``name(args)`` as inspect (or pybind11's first docstring line) gives it; empty if neither can."""
    try:
        sig = inspect.signature(obj)
        params = [p.replace(annotation=_plain(p.annotation)) for p in sig.parameters.values()
                  if not p.name.startswith("_")]
        return name + str(sig.replace(parameters=params, return_annotation=_plain(sig.return_annotation)))
    except (TypeError, ValueError):
        doc = (getattr(obj, "__doc__", None) or "").strip().splitlines()
        first = doc[0] if doc else ""
        if first.startswith(name + "("):
            return first
        return ""


def docstring(obj) -> str:
    """The docstring without a pybind11 signature line that repeats the signature."""
    doc = inspect.getdoc(obj) or ""
    lines = doc.splitlines()
    if lines and "(" in lines[0] and "->" in lines[0] and lines[0].split("(")[0].isidentifier():
        lines = lines[1:]
    return "\n".join(lines).strip()


def rst_to_markdown(text: str) -> str:
    """Docstrings use reST's double backquotes and :func:/:meth: roles; Markdown wants single backquotes."""
    for role in (":func:", ":meth:", ":class:", ":attr:"):
        text = text.replace(role, "")
    return text.replace("``", "`")


def member_kind(cls, name: str) -> str:
    raw = inspect.getattr_static(cls, name)
    if isinstance(raw, property) or type(raw).__name__ == "property":
        return "property"
    if isinstance(raw, (classmethod, staticmethod)) or type(raw).__name__ in ("classmethod", "staticmethod"):
        return "classmethod"
    if callable(raw):
        return "method"
    return "attribute"


def section(name: str, obj) -> list[str]:
    out: list[str] = []
    if inspect.isclass(obj):
        out += [f"## class `{name}`", ""]
        sig = signature(obj, name)
        if sig:
            out += ["```python", sig, "```", ""]
        out += [rst_to_markdown(docstring(obj)), ""]
        for member in sorted(m for m in vars(obj) if not m.startswith("_")):
            kind = member_kind(obj, member)
            value = getattr(obj, member)
            head = f"{name}.{member}"
            out += [f"### `{head}` ({kind})", ""]
            if kind in ("method", "classmethod"):
                sig = signature(value, member)
                if sig:
                    out += ["```python", f"{name}.{sig}", "```", ""]
            if kind == "attribute":
                out += [f"`{value!r}`", ""]
            else:
                out += [rst_to_markdown(docstring(value)), ""]
    elif callable(obj):
        out += [f"## `{name}()`", ""]
        sig = signature(obj, name)
        if sig:
            out += ["```python", f"autotelic.{sig}", "```", ""]
        out += [rst_to_markdown(docstring(obj)), ""]
    else:
        out += [f"## `{name}`", "", f"A `{type(obj).__name__}`: the build's version (`autotelic --version`).", ""]
    return out


def reference() -> str:
    """The page's text, as the package reads without Gymnasium."""
    if sys.modules.get("gymnasium") is not None:
        # Gymnasium changes the envs' bases and one metadata value: make the page where it does not import.
        code = ("import sys; sys.modules['gymnasium'] = None; import python_reference; "
                "sys.stdout.write(python_reference.reference())")
        path = [str(pathlib.Path(__file__).resolve().parent)] + [p for p in sys.path if p]
        env = dict(os.environ, PYTHONPATH=os.pathsep.join(path))
        return subprocess.run([sys.executable, "-c", code], env=env, capture_output=True, text=True,
                              check=True).stdout
    lines = [HEADER]
    for name in autotelic.__all__:
        lines += section(name, getattr(autotelic, name))
    text = "\n".join(lines)
    while "\n\n\n" in text:
        text = text.replace("\n\n\n", "\n\n")
    return text.rstrip() + "\n"


def main() -> int:
    text = reference()
    if len(sys.argv) > 1:
        with open(sys.argv[1], "w", encoding="utf-8") as f:
            f.write(text)
    else:
        sys.stdout.write(text)
    return 0


if __name__ == "__main__":
    sys.exit(main())
