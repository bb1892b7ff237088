# The documentation site: `scripts/docs` builds it into site/ (Debian's mkdocs, its built-in theme).
site_name: autotelic
site_description: Self-motivated, task-independent reinforcement learning for robots (Meeden, Marshall & Blank 2004), in C++
docs_dir: docs
site_dir: site
theme:
  name: mkdocs
  navigation_depth: 3
strict: true
use_directory_urls: false
markdown_extensions:
  - toc:
      permalink: true
  - tables
  - fenced_code
  - admonition
nav:
  - Home: index.md
  - Tutorial: tutorial.md
  - How-to:
      - Worlds and bodies: how-to/worlds.md
      - Signals: how-to/signals.md
      - Learners: how-to/learners.md
      - Senses: how-to/senses.md
      - Drives: how-to/drives.md
      - See a run (report, live view, browser page): how-to/see.md
      - Resume a run: how-to/resume.md
      - Read a run folder: how-to/run-folder.md
      - Sweeps and Slurm: sweeps.md
      - Python and RL agents: python.md
  - Reference:
      - Command line: reference/cli.md
      - Config keys: reference/keys.md
      - Files and formats: reference/files.md
      - Python API: reference/python.md
      - Exit codes: reference/exit-codes.md
      - Benchmarks: reference/benchmarks.md
  - Explanation:
      - The model: model.md
      - Architecture: architecture.md
      - Reproduction: reproduction.md
      - Beyond the paper: beyond.md
      - "Study: richer worlds": worlds.md
      - "Study: senses": senses.md
      - "Study: drives": drives.md
