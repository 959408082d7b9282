"""Sphinx extension of the rootstab book: the API reference, generated from the docstrings.

Two directives, used by the pages under ``book/api/``:

``.. rootstab-apipackage:: rootstab_lib.poly``
    The module or package and, for a package, every public submodule (recursively, a section
    each), documented by ``automodule`` with an explicit member list.  Nothing is listed by hand:
    a new module or a new name of an ``__all__`` appears at the next build.
``.. rootstab-apisummary:: rootstab_lib.poly``
    One ``autosummary`` table (name, first line of its docstring) of every public name of the
    module and its submodules: the API at a glance on ``api/reference`` (not ``api/index``:
    the browser tests of tests/test_book.py skip every page named index.html).

**Where a name is documented.** Every public object is documented once, at its *home*: the
shallowest public module that exports it (its ``__all__``, or, for a module without
``__all__``, the names it defines itself).  ``RootLocus`` is defined in
``rootstab_lib.rootlocus.family`` and re-exported by ``rootstab_lib.rootlocus``: it is
documented as ``rootstab_lib.rootlocus.RootLocus``, the name users import.  A cross-reference
in a docstring that names the same object by another path (``rootstab_lib.viz.frame.Frame``
for ``rootstab_lib.viz.Frame``, or a bare ``printed_ci`` inside its module) is resolved to the
home by a ``missing-reference`` handler that imports the target and compares objects; a
reference to an object outside ``rootstab_lib`` (``numpy.ndarray`` in a signature: no
intersphinx, the book builds offline) is rendered as plain text; anything else stays a
warning (an error under ``-W``).

Importing the library only imports modules: no module of ``rootstab_lib`` computes anything at
import time (``rootstab_lib.viz`` loads its plotting back ends on first use, which autodoc
triggers; that is imports, not computation).
"""

from __future__ import annotations

import functools
import importlib
import inspect
import pkgutil
import sys
from pathlib import Path
from types import ModuleType
from typing import Any

from docutils import nodes
from docutils.statemachine import StringList
from sphinx import addnodes
from sphinx.application import Sphinx
from sphinx.util.docutils import SphinxDirective
from sphinx.util.nodes import nested_parse_with_titles

#: The repository root (``book/_ext/`` → two levels up): the library documented is the one of
#: this checkout, whatever ``rootstab_lib`` the environment would import first.
ROOT = Path(__file__).resolve().parents[2]
PACKAGE = "rootstab_lib"
#: Section underlines by depth inside a page (the page title uses ``=``).
UNDERLINES = "-~^\""


def _is_private(modname: str) -> bool:
    return any(part.startswith("_") for part in modname.split("."))


def submodules(modname: str) -> list[str]:
    """The public direct submodules of package ``modname``, sorted (``[]`` for a module)."""
    mod = importlib.import_module(modname)
    if not hasattr(mod, "__path__"):
        return []
    return sorted(f"{modname}.{info.name}" for info in pkgutil.iter_modules(mod.__path__)
                  if not info.name.startswith("_"))


@functools.cache
def all_modules() -> tuple[str, ...]:
    """Every public module of the library, parents before children."""
    out: list[str] = []

    def walk(name: str) -> None:
        out.append(name)
        for sub in submodules(name):
            walk(sub)

    walk(PACKAGE)
    return tuple(out)


def exported(mod: ModuleType) -> list[str]:
    """The public names of a module: its ``__all__``, else the functions and classes it defines."""
    names = getattr(mod, "__all__", None)
    if names is not None:
        return list(names)
    return sorted(n for n, v in vars(mod).items()
                  if not n.startswith("_") and (inspect.isfunction(v) or inspect.isclass(v))
                  and getattr(v, "__module__", None) == mod.__name__)


def _key(name: str, obj: Any) -> tuple[str, int]:
    # functions and classes are identified by identity; data by name and identity
    if inspect.isfunction(obj) or inspect.isclass(obj):
        return ("", id(obj))
    return (name, id(obj))


@functools.cache
def homes() -> dict[tuple[str, int], str]:
    """Object key → the full documented name (``module.name``) of its home."""
    out: dict[tuple[str, int], str] = {}
    for modname in all_modules():  # parents first: the shallowest export wins
        mod = importlib.import_module(modname)
        for name in exported(mod):
            obj = getattr(mod, name)
            if inspect.ismodule(obj):
                continue
            out.setdefault(_key(name, obj), f"{modname}.{name}")
    return out


def home_members(modname: str) -> list[str]:
    """The names documented in ``modname`` (those whose home it is), in ``__all__`` order."""
    mod = importlib.import_module(modname)
    h = homes()
    return [n for n in exported(mod)
            if not inspect.ismodule(getattr(mod, n))
            and h.get(_key(n, getattr(mod, n))) == f"{modname}.{n}"]


def _collides(modname: str) -> bool:
    """True if the parent package exports an object named like this submodule (the function
    ``crossings`` of ``rootstab_lib.models.manipulator`` and its module ``crossings``)."""
    parent, _, name = modname.rpartition(".")
    if not parent:
        return False
    obj = getattr(importlib.import_module(parent), name, None)
    return obj is not None and not inspect.ismodule(obj)


def _auto_kind(obj: Any) -> str:
    if inspect.isclass(obj):
        return "exception" if issubclass(obj, BaseException) else "class"
    if inspect.isfunction(obj) or inspect.isbuiltin(obj):
        return "function"
    return "data"


def automodule_rst(modname: str, depth: int = 0, title: bool = False) -> list[str]:
    """RST documenting ``modname`` and (recursively) its public submodules."""
    lines: list[str] = []
    if title:  # the last name only: the page (or the parent section) names the package
        text = f"``{modname.rsplit('.', 1)[-1]}``"
        lines += [text, UNDERLINES[min(depth, len(UNDERLINES) - 1)] * len(text), ""]
    members = home_members(modname)
    if _collides(modname):
        # the module's docstring, unindexed (its name is the parent's object), then its members
        lines += [f".. automodule:: {modname}", "   :no-index:", "   :no-members:", "",
                  f".. currentmodule:: {modname}", ""]
        mod = importlib.import_module(modname)
        for name in members:
            kind = _auto_kind(getattr(mod, name))
            lines += [f".. auto{kind}:: {name}"] + (["   :members:"] if kind == "class" else [])
            lines.append("")
    else:
        lines.append(f".. automodule:: {modname}")
        lines.append(f"   :members: {', '.join(members)}" if members else "   :no-members:")
        lines.append("")
    for sub in submodules(modname):
        lines += automodule_rst(sub, depth + (1 if title else 0), title=True)
    return lines


class APIPackage(SphinxDirective):
    """``.. rootstab-apipackage:: module``: the module and its submodules, a section each."""

    required_arguments = 1

    def run(self) -> list[nodes.Node]:
        modname = self.arguments[0]
        rst = automodule_rst(modname)
        for m in (modname, *[m for m in all_modules() if m.startswith(modname + ".")]):
            path = getattr(importlib.import_module(m), "__file__", None)
            if path:
                self.env.note_dependency(path)
        node = nodes.section()  # a throwaway container: its children are returned
        nested_parse_with_titles(self.state, StringList(rst, source=f"<api {modname}>"), node)
        return node.children


class APISummary(SphinxDirective):
    """``.. rootstab-apisummary:: module``: one autosummary table of its public names."""

    required_arguments = 1

    def run(self) -> list[nodes.Node]:
        modname = self.arguments[0]
        rst: list[str] = []
        for m in all_modules():
            if not (m == modname or m.startswith(modname + ".")):
                continue
            mod = importlib.import_module(m)
            names = home_members(m)
            # functions and classes get a summary line; data (a sympy Symbol, a dict of
            # records) would get its type's docstring: listed by name only
            code = [n for n in names if callable(getattr(mod, n))]
            data = [n for n in names if n not in code]
            rst += [f".. currentmodule:: {m}", ""]
            if code:
                rst += [".. autosummary::", "   :nosignatures:", ""] + [
                    f"   {n}" for n in code] + [""]
            if data:
                rst += ["Data: " + ", ".join(f":py:obj:`{n}`" for n in data) + ".", ""]
        rst += [".. currentmodule:: None", ""]
        node = nodes.container()
        self.state.nested_parse(StringList(rst, source=f"<api summary {modname}>"), 0, node)
        # the summaries (second column) are plain text: a reference inside one was written for
        # the docstring's own module, not for this page (the full entry keeps its links)
        for row in node.findall(nodes.row):
            entries = [c for c in row.children if isinstance(c, nodes.entry)]
            for entry in entries[1:]:
                for ref in list(entry.findall(addnodes.pending_xref)):
                    ref.replace_self(ref.children)
        return node.children


def _resolve(dotted: str) -> tuple[bool, Any]:
    """Import ``a.b.c.Name.attr`` → (found, object)."""
    parts = dotted.split(".")
    for i in range(len(parts), 0, -1):
        modname = ".".join(parts[:i])
        try:
            obj: Any = importlib.import_module(modname)
        except Exception:  # noqa: BLE001 - not a module: try a shorter prefix
            continue
        try:
            for attr in parts[i:]:
                obj = getattr(obj, attr)
        except AttributeError:
            return False, None
        return True, obj
    return False, None


@functools.cache
def _documented_names(py_objects: frozenset[str]) -> dict[tuple[str, int], str]:
    out: dict[tuple[str, int], str] = {}
    for full in sorted(py_objects, key=len):
        found, obj = _resolve(full)
        if found:
            out.setdefault(_key(full.rsplit(".", 1)[-1], obj), full)
    return out


def _missing_reference(app: Sphinx, env: Any, node: nodes.Element,
                       contnode: nodes.Element) -> nodes.Element | None:
    if node.get("refdomain") != "py":
        return None
    target = node["reftarget"].lstrip(".~")
    modname = node.get("py:module") or ""
    clsname = node.get("py:class") or ""
    candidates = [target]
    if modname:
        if clsname:
            candidates.insert(0, f"{modname}.{clsname}.{target}")
        candidates.insert(1 if clsname else 0, f"{modname}.{target}")
    domain = env.get_domain("py")
    documented = _documented_names(frozenset(domain.objects))
    for cand in candidates:
        found, obj = _resolve(cand)
        if not found:
            # a dataclass field (``Erratum.key``): documented in its class's Attributes
            # section, not as an object of its own: link the class
            parent, _, attr = cand.rpartition(".")
            pfound, cls = _resolve(parent) if parent else (False, None)
            if pfound and inspect.isclass(cls) and attr in getattr(cls, "__annotations__", {}):
                full = documented.get(_key(parent.rsplit(".", 1)[-1], cls))
                if full is not None:
                    return domain.resolve_xref(env, node["refdoc"], app.builder, "class",
                                               full, node, contnode)
            continue
        full = documented.get(_key(cand.rsplit(".", 1)[-1], obj))
        if full is not None:
            return domain.resolve_xref(env, node["refdoc"], app.builder, node["reftype"],
                                       full, node, contnode)
        owner = getattr(obj, "__module__", None) or getattr(type(obj), "__module__", "")
        if not str(owner).startswith(PACKAGE) and not inspect.ismodule(obj) or (
                inspect.ismodule(obj) and not obj.__name__.startswith(PACKAGE)):
            return contnode  # outside the library: plain text (no intersphinx offline)
    if target in vars(__import__("builtins")):
        return contnode
    # a short name (``printed_ci``, ``RootLocus.branches``) used outside its module: the one
    # documented object whose full name ends with it
    ends = sorted({full for full in documented.values() if full.endswith("." + target)})
    if len(ends) == 1:
        return domain.resolve_xref(env, node["refdoc"], app.builder, node["reftype"], ends[0],
                                   node, contnode)
    return None


def _static(app: Sphinx, config: Any) -> None:
    config.html_static_path.append(str(Path(__file__).parent / "static"))


def setup(app: Sphinx) -> dict[str, Any]:
    if str(ROOT) not in sys.path:
        sys.path.insert(0, str(ROOT))
    app.connect("config-inited", _static)
    app.add_css_file("rootstab_api.css")
    app.setup_extension("sphinx.ext.autodoc")
    app.setup_extension("sphinx.ext.autosummary")
    app.add_directive("rootstab-apipackage", APIPackage)
    app.add_directive("rootstab-apisummary", APISummary)
    app.connect("missing-reference", _missing_reference)
    return {"parallel_read_safe": True, "parallel_write_safe": True, "version": "0.1"}
