"""The library installs and imports alone (issue 10, item 6).

``pip install .`` needs only numpy, scipy, sympy and mpmath; matplotlib, plotly, ipywidgets and
anywidget are the ``book`` extra, python-control the ``control`` extra.  Two checks:

* importing the core (the generic methods, ``models``, ``papers``) imports no plotting or
  widget library, nor ``rootstab_lib.viz``/``rootstab_lib.chapters`` — checked in a fresh
  interpreter, so nothing imported by another test hides an import; and the chapter modules
  and ``rootstab_lib.viz.frame`` (pure figure data) import no plotting library either;
* the wheel that ``pip install .`` would install declares exactly those requirements (built
  offline from a copy of the sources, with the environment's setuptools; nothing installed).
"""

from __future__ import annotations

import email.parser
import importlib.util
import json
import os
import pkgutil
import re
import shutil
import subprocess
import sys
import zipfile
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
#: Top-level packages the core must not import: the ``book`` extra and what comes with it.
BOOK_ONLY = ("matplotlib", "plotly", "ipywidgets", "anywidget", "IPython", "contourpy")
CORE_DEPS = {"numpy", "scipy", "sympy", "mpmath"}
EXTRAS = {"book": {"matplotlib", "plotly", "ipywidgets", "anywidget"},
          "control": {"control"}}


def _submodules(package: str) -> list[str]:
    spec = importlib.util.find_spec(package)
    assert spec is not None and spec.submodule_search_locations, package
    return [f"{package}.{m.name}" for m in pkgutil.iter_modules(spec.submodule_search_locations)
            if not m.name.startswith("_")]


def _poly_module() -> str:
    """The polynomial kernel: ``rootstab_lib.poly`` (new layout) or ``rootstab_lib.polynomials``."""
    for name in ("rootstab_lib.poly", "rootstab_lib.polynomials"):
        if importlib.util.find_spec(name) is not None:
            return name
    raise AssertionError("neither rootstab_lib.poly nor rootstab_lib.polynomials exists")


CORE = ["rootstab_lib", _poly_module(), "rootstab_lib.rootlocus", "rootstab_lib.regions",
        "rootstab_lib.abscissa", "rootstab_lib.placement", "rootstab_lib.models",
        *_submodules("rootstab_lib.models"), "rootstab_lib.papers",
        *_submodules("rootstab_lib.papers")]
FRAME_DATA = ["rootstab_lib.viz.frame", *_submodules("rootstab_lib.chapters")]


def _first_importers(modules: list[str], prefixes: tuple[str, ...]) -> dict[str, list[str]]:
    """Import ``modules`` in turn in one fresh interpreter; for each, the modules starting with
    one of ``prefixes`` that its import added to ``sys.modules``.  A forbidden import is thus
    charged to the first module that makes it, and any such import fails the caller."""
    code = ("import importlib, json, sys\n"
            "prefixes, out = tuple(json.loads(sys.argv[1])), {}\n"
            "for m in json.loads(sys.argv[2]):\n"
            "    before = set(sys.modules)\n"
            "    importlib.import_module(m)\n"
            "    out[m] = sorted(k for k in set(sys.modules) - before\n"
            "                    if k.split('.')[0] in prefixes or k.startswith(prefixes))\n"
            "print(json.dumps(out))\n")
    env = {**os.environ, "PYTHONPATH": str(ROOT)}
    res = subprocess.run([sys.executable, "-c", code, json.dumps(prefixes), json.dumps(modules)],
                         env=env, check=True, capture_output=True, text=True, cwd=ROOT)
    return json.loads(res.stdout)


def test_core_modules_import_no_plotting_widgets_viz_or_chapters() -> None:
    found = _first_importers(CORE, (*BOOK_ONLY, "rootstab_lib.viz", "rootstab_lib.chapters"))
    assert list(found) == CORE
    assert {m: v for m, v in found.items() if v} == {}


def test_frame_data_modules_import_no_plotting_library() -> None:
    """The chapters' frames and viz.frame are pure data (the front ends import plotly)."""
    found = _first_importers(FRAME_DATA, BOOK_ONLY)
    assert list(found) == FRAME_DATA
    assert {m: v for m, v in found.items() if v} == {}
    assert _first_importers(["rootstab_lib.viz.frontends"], ("plotly",))[
        "rootstab_lib.viz.frontends"]  # the check itself sees a plotly import


def _requirement_name(req: str) -> str:
    return re.split(r"[\s<>=!~;\[(]", req.strip(), maxsplit=1)[0].lower()


@pytest.mark.slow
def test_wheel_requires_only_the_core_and_declares_the_extras(tmp_path: Path) -> None:
    """Build the wheel of a copy of the sources offline (``pip wheel --no-deps
    --no-build-isolation --no-index``) and read its METADATA's Requires-Dist."""
    src = tmp_path / "src"
    src.mkdir()
    for name in ("pyproject.toml", "README.md"):
        shutil.copy(ROOT / name, src / name)
    shutil.copytree(ROOT / "rootstab_lib", src / "rootstab_lib",
                    ignore=shutil.ignore_patterns("__pycache__", "*.pyc"))
    dist = tmp_path / "dist"
    subprocess.run([sys.executable, "-m", "pip", "wheel", "--no-deps", "--no-build-isolation",
                    "--no-index", "--quiet", "-w", str(dist), str(src)],
                   check=True, capture_output=True, text=True, cwd=tmp_path)
    (wheel,) = dist.glob("rootstab_lib-*.whl")
    with zipfile.ZipFile(wheel) as zf:
        names = zf.namelist()
        (meta_name,) = [n for n in names if n.endswith(".dist-info/METADATA")]
        meta = email.parser.Parser().parsestr(zf.read(meta_name).decode())
    core, extras = set(), {}
    for req in meta.get_all("Requires-Dist") or []:
        m = re.search(r"""extra\s*==\s*['"]([^'"]+)['"]""", req)
        if m:
            extras.setdefault(m.group(1), set()).add(_requirement_name(req))
        else:
            core.add(_requirement_name(req))
    assert core == CORE_DEPS
    assert extras == EXTRAS
    assert set(meta.get_all("Provides-Extra") or []) == set(EXTRAS)
    for pkg in ("rootstab_lib/viz/__init__.py", "rootstab_lib/chapters/__init__.py",
                "rootstab_lib/models/__init__.py", "rootstab_lib/papers/__init__.py"):
        assert pkg in names
