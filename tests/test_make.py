"""The README's commands: `make test` fails fast, naming what is missing and how to install it."""

from __future__ import annotations

import subprocess
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def _make(*args: str, timeout: float = 60) -> tuple[subprocess.CompletedProcess[str], float]:
    t = time.monotonic()
    res = subprocess.run(["make", "-s", *args], cwd=ROOT, capture_output=True, text=True,
                         timeout=timeout)
    return res, time.monotonic() - t


def test_make_test_without_chromium_stops_before_installing_anything(tmp_path: Path) -> None:
    venv = tmp_path / "venv"
    res, _ = _make("test", "CHROMIUM=/nonexistent/chromium", f"VENV={venv}")
    assert res.returncode != 0
    assert "chromium is missing" in res.stderr and "apt-get install chromium" in res.stderr
    assert not venv.exists(), "make test created a virtual environment before checking chromium"


def test_make_without_node_or_python_names_the_install_command(tmp_path: Path) -> None:
    res, _ = _make("check-book-tools", "PYTHON=/nonexistent/python3")
    assert res.returncode != 0 and "apt-get install python3 python3-venv" in res.stderr
    # a PATH with a Python but no node: the check names node and its package
    bindir = tmp_path / "bin"
    bindir.mkdir()
    for tool in ("make", "sh", "bash", "env"):
        src = subprocess.run(["bash", "-c", f"command -v {tool}"], capture_output=True,
                             text=True).stdout.strip()
        if src:
            (bindir / tool).symlink_to(src)
    res = subprocess.run([str(bindir / "make"), "-s", "check-book-tools",
                          f"PYTHON={sys.executable}"], cwd=ROOT,
                         capture_output=True, text=True, timeout=60,
                         env={"PATH": str(bindir), "HOME": str(tmp_path)})
    assert res.returncode != 0 and "node" in res.stderr and "apt-get install nodejs" in res.stderr


def test_prerequisite_check_passes_here() -> None:
    res, _ = _make("check-test-tools")
    assert res.returncode == 0, res.stderr
