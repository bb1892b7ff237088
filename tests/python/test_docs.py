"""The documentation site cannot drift from the code: it builds strictly, every page is in its navigation,
the generated reference pages are what the code prints now, the command-line and Python references name
everything there is, and the tutorial's runnable blocks run."""

import pathlib
import re
import shutil
import subprocess
import sys

import pytest

import autotelic

ROOT = pathlib.Path(__file__).resolve().parents[2]
DOCS = ROOT / "docs"
MKDOCS = shutil.which("mkdocs") or "/usr/bin/mkdocs"
RUNNABLE = "<!-- runnable -->"

sys.path.insert(0, str(ROOT / "scripts"))
import python_reference  # noqa: E402  (scripts/python_reference.py)


def nav_pages(nav):
    """Every page path named by mkdocs.yml's nav (a list of one-key dicts, nested)."""
    pages = []
    for item in nav:
        for value in item.values():
            if isinstance(value, list):
                pages += nav_pages(value)
            else:
                pages.append(value)
    return pages


def mkdocs_config():
    yaml = pytest.importorskip("yaml")
    return yaml.safe_load((ROOT / "mkdocs.yml").read_text())


def help_text(cli, *command):
    return subprocess.run([str(cli), *command, "--help"], capture_output=True, text=True, check=True).stdout


def subcommands(text):
    """The names listed under a help text's Subcommands: heading."""
    names, inside = [], False
    for line in text.splitlines():
        if line.startswith("Subcommands:"):
            inside = True
        elif inside and line.startswith("  ") and line.strip():
            names.append(line.split()[0])
        elif inside and not line.strip():
            inside = False
    return names


def runnable_blocks(markdown):
    """The fenced shell blocks that directly follow a <!-- runnable --> line."""
    return re.findall(re.escape(RUNNABLE) + r"\n```sh\n(.*?)\n```", markdown, flags=re.S)


@pytest.fixture(scope="module")
def site(tmp_path_factory):
    """The site, built once with `mkdocs build --strict` (a warning fails the build)."""
    out = tmp_path_factory.mktemp("site")
    result = subprocess.run([MKDOCS, "build", "--strict", "--quiet", "--site-dir", str(out)], cwd=ROOT,
                            capture_output=True, text=True)
    assert result.returncode == 0, result.stdout + result.stderr
    return out


def test_site_builds_with_no_warning(site):
    assert (site / "index.html").exists()
    assert (site / "tutorial.html").exists()


def test_every_link_to_a_section_finds_it(site):
    """mkdocs checks that linked pages exist, not the #sections in them."""
    ids = {}
    for page in site.rglob("*.html"):
        ids[page.resolve()] = set(re.findall(r'\bid="([^"]+)"', page.read_text(errors="replace")))
    broken = []
    for page in site.rglob("*.html"):
        if "search" in page.parts:
            continue
        for target, fragment in re.findall(r'href="([^"#:]*\.html|)#([^"]+)"', page.read_text(errors="replace")):
            linked = (page.parent / target).resolve() if target else page.resolve()
            if linked in ids and fragment not in ids[linked]:
                broken.append(f"{page.relative_to(site)} -> {target}#{fragment}")
    assert broken == []


def test_every_page_is_in_the_navigation():
    listed = set(nav_pages(mkdocs_config()["nav"]))
    pages = {str(p.relative_to(DOCS)) for p in DOCS.rglob("*.md")}
    assert pages - listed == set(), "pages left out of mkdocs.yml's nav"
    assert listed - pages == set(), "nav entries without a page"


def test_keys_page_is_what_autotelic_keys_markdown_prints(cli):
    printed = subprocess.run([str(cli), "keys", "--markdown"], capture_output=True, text=True, check=True).stdout
    page = (DOCS / "reference" / "keys.md").read_text()
    assert page == printed, "docs/reference/keys.md is stale: run scripts/docs"


def test_keys_page_names_every_key():
    page = (DOCS / "reference" / "keys.md").read_text()
    missing = [k["name"] for k in autotelic.keys() if f"`{k['name']}`" not in page]
    assert missing == []


def test_python_page_is_what_the_docstrings_give():
    page = (DOCS / "reference" / "python.md").read_text()
    assert page == python_reference.reference(), "docs/reference/python.md is stale: run scripts/docs"


def test_python_page_names_every_public_name():
    page = (DOCS / "reference" / "python.md").read_text()
    names = [n for n in dir(autotelic) if not n.startswith("_")]
    assert sorted(names) == sorted(autotelic.__all__)
    missing = [n for n in names if f"`{n}" not in page]
    for name in names:
        obj = getattr(autotelic, name)
        if isinstance(obj, type):
            missing += [f"{name}.{m}" for m in vars(obj) if not m.startswith("_") and f"`{name}.{m}`" not in page]
    assert missing == []


def test_cli_reference_names_every_command_and_flag(cli):
    page = (DOCS / "reference" / "cli.md").read_text()
    commands = [()]
    for name in subcommands(help_text(cli)):
        commands.append((name,))
        commands += [(name, sub) for sub in subcommands(help_text(cli, name))]
    assert len(commands) > 5
    missing = []
    for command in commands:
        if command and f"## {' '.join(command)}" not in page:
            missing.append(" ".join(command))
        for flag in set(re.findall(r"(?<![\w-])--[a-z][a-z-]*", help_text(cli, *command))) - {"--help"}:
            if f"`{flag}" not in page and f"[{flag}" not in page:
                missing.append(f"{' '.join(command)} {flag}")
    assert missing == []


def test_tutorial_has_runnable_blocks():
    assert len(runnable_blocks((DOCS / "tutorial.md").read_text())) >= 4


def test_tutorial_runnable_blocks_run(tmp_path, cli):
    """Each block in order, in a fresh folder that sees the build, the configs, the sweeps and the scripts."""
    build = cli.parent.parent
    (tmp_path / "build").symlink_to(build)
    for name in ("configs", "sweeps", "scripts"):
        (tmp_path / name).symlink_to(ROOT / name)
    for block in runnable_blocks((DOCS / "tutorial.md").read_text()):
        result = subprocess.run(["bash", "-euo", "pipefail", "-c", block], cwd=tmp_path, capture_output=True,
                                text=True, timeout=600)
        assert result.returncode == 0, f"{block}\n{result.stdout}\n{result.stderr}"
    assert (tmp_path / "runs" / "tutorial" / "figure3.html").exists()
    assert (tmp_path / "runs" / "tutorial" / "signals" / "points.csv").exists()


def test_readme_is_short_and_its_links_resolve():
    readme = (ROOT / "README.md").read_text()
    assert len(readme.splitlines()) <= 120
    assert readme.startswith("# autotelic\n\n```sh\nscripts/reproduce")
    for target in re.findall(r"\]\(([^)#]+)", readme):
        if "://" not in target:
            assert (ROOT / target).exists(), target


# What the repository must not cite: design notes and guides that are not in it, and tracker issue numbers
# (the patterns are assembled so that this file does not match itself).
OUTSIDE = re.compile(r"\b(?:" + "|".join(["SP" + "EC", "BEY" + "OND", "ST" + "YLE"]) + r")\.md\b")
ISSUE_NUMBER = re.compile(r"\b[Ii]" + r"ssues? #?[0-9]+\b")


def tracked_text_files():
    """Every file git tracks in the repository, as text (binary files, such as images, are left out)."""
    if not (ROOT / ".git").exists():
        pytest.skip("not a git checkout")
    names = subprocess.run(["git", "ls-files", "-z"], cwd=ROOT, check=True, capture_output=True).stdout
    for name in names.decode().split("\0"):
        path = ROOT / name
        if not name or not path.is_file():
            continue
        data = path.read_bytes()
        if b"\0" in data:
            continue
        yield name, data.decode(errors="replace")


def test_the_repository_stands_alone():
    """No tracked file (code, comments, docs, configs, sweeps, scripts, tests) points at the design notes or
    guides that are not in the repository, or at a tracker's issue by number."""
    citing = [f"{name}:{n}: {line.strip()}" for name, text in tracked_text_files()
              for n, line in enumerate(text.splitlines(), 1)
              if OUTSIDE.search(line) or ISSUE_NUMBER.search(line)]
    assert citing == []


def test_the_stand_alone_check_catches_a_citation():
    assert OUTSIDE.search("see " + "SP" + "EC.md, section 3") and OUTSIDE.search("(ST" + "YLE.md: Randomness)")
    assert ISSUE_NUMBER.search("the builds of " + "iss" + "ue 19") and ISSUE_NUMBER.search("I" + "ssue 17: the gate")
    assert not OUTSIDE.search("docs/beyond.md") and not ISSUE_NUMBER.search("a known issue of Gymnasium")


def test_readme_and_home_page_give_the_same_results_table():
    def table(text):
        section = text.split("## What the paper's experiments give", 1)[1].split("\n## ", 1)[0]
        return [line for line in section.splitlines() if line.startswith("|")]

    readme = table((ROOT / "README.md").read_text())
    assert len(readme) >= 5
    assert readme == table((DOCS / "index.md").read_text())
