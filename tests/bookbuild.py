"""Helpers to build the book (or a one-chapter book) the way the tests and `make nbcheck` do.

Not a test module (no ``test_`` prefix): imported by ``tests/test_book.py`` and run as a script
by ``make nbcheck NB=notebooks/0N_….ipynb``.
"""

from __future__ import annotations

import os
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

import yaml

ROOT = Path(__file__).resolve().parents[1]
BOOK = ROOT / "book"
BIN = Path(sys.executable).parent


def build(out: Path, *, execute: str = "force", toc: Path | None = None,
          timeout: float = 1500, book: Path = BOOK,
          skip_execution: list[str] | None = None) -> subprocess.CompletedProcess[str]:
    """Build the book into ``out`` with warnings as errors, executing notebooks ``execute``.

    The book's own ``_config.yml`` is used with two overrides: the execution mode, and the
    execution cache (kept inside ``out``, so a test never reuses ``make book``'s cache).
    """
    config = yaml.safe_load((BOOK / "_config.yml").read_text())
    config["execute"]["execute_notebooks"] = execute
    config["execute"]["cache"] = str(out / "jupyter_cache")
    if skip_execution:  # rendered from their stored outputs instead
        config["execute"]["exclude_patterns"] = list(skip_execution)
    # paths in _config.yml are relative to the book folder; this copy lives elsewhere
    sphinx = config["sphinx"]
    sphinx["local_extensions"] = {k: str(BOOK / v) for k, v in sphinx["local_extensions"].items()}
    out.mkdir(parents=True, exist_ok=True)
    cfg = out / "_config.yml"
    cfg.write_text(yaml.safe_dump(config, sort_keys=False))
    cmd = [str(BIN / "jupyter-book"), "build", str(book), "--config", str(cfg),
           "--path-output", str(out), "-W", "-n", "--keep-going"]
    if toc is not None:
        cmd += ["--toc", str(toc)]
    env = dict(os.environ, PYDEVD_DISABLE_FILE_VALIDATION="1")
    return subprocess.run(cmd, capture_output=True, text=True, timeout=timeout, env=env,
                          cwd=ROOT)


def nbcheck(notebook: str) -> int:
    """Build the book with warnings as errors, executing only ``notebook`` afresh."""
    nb = Path(notebook)
    if not nb.is_absolute():
        nb = (Path.cwd() / nb).resolve()
    if nb.parent != (ROOT / "notebooks").resolve():
        print(f"NB must be a notebook in notebooks/, got {notebook!r}", file=sys.stderr)
        return 2
    out = Path(tempfile.gettempdir()) / f"rootstab-nbcheck-{nb.stem}"
    shutil.rmtree(out, ignore_errors=True)
    out.mkdir(parents=True)
    # the whole book (so cross-references resolve), executing only this notebook
    others = [f"notebooks/{p.name}" for p in (ROOT / "notebooks").glob("*.ipynb") if p != nb]
    res = build(out, execute="force", skip_execution=others)
    print(res.stdout[-6000:])
    print(res.stderr[-6000:], file=sys.stderr)
    print(f"\nnbcheck: exit {res.returncode}; HTML in {out / '_build' / 'html'}")
    return res.returncode


if __name__ == "__main__":
    if len(sys.argv) != 2 or not sys.argv[1]:
        print("usage: make nbcheck NB=notebooks/0N_name.ipynb", file=sys.stderr)
        sys.exit(2)
    sys.exit(nbcheck(sys.argv[1]))
