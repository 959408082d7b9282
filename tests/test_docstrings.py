"""numpydoc lint of the public API of :mod:`rootstab_lib` (issue 10, item 3).

Every public callable of a linted module — functions, classes and the public methods of those
classes — is run through :func:`numpydoc.validate.validate`, and none may have an error of
:data:`CHECKS`, nor raise an exception its Raises section does not document.  The public
names of a module are its ``__all__`` if it has one, else the names without a leading
underscore; a name imported from elsewhere (a re-export, e.g. every name of
``rootstab_lib.viz``, or ``Printed`` in ``rootstab_lib.checks``) is validated once, in the
module that defines it.  One test per object, parametrised by its dotted name, so a failure
names the object.

:data:`LINTED_PACKAGES` lists the linted modules (each with its submodules);
:data:`NOT_YET_LINTED` the modules whose docstrings are still being rewritten.  Linting one more
package is one line: move its name from ``NOT_YET_LINTED`` to ``LINTED_PACKAGES``.
:func:`test_every_module_is_linted_or_listed` makes sure no module is silently skipped.

The examples the docstrings must contain are run as doctests (``--doctest-modules`` in
``pyproject.toml``), not here.
"""

from __future__ import annotations

import ast
import functools
import importlib
import inspect
import pkgutil
import textwrap
from types import ModuleType

import numpydoc.validate as numpydoc_validate  # pinned in requirements.txt: fail, not skip
import pytest
from numpydoc.docscrape import get_doc_object

import rootstab_lib

#: The numpydoc checks enforced (codes of :data:`numpydoc.validate.ERROR_MSGS`):
#: a docstring exists (GL08) with a one-line summary (SS01) that starts with a capital (SS02)
#: and ends with a period (SS03); every parameter is documented (PR01), with a type (PR04),
#: no unknown one is (PR02) and the order matches the signature (PR03); a function that
#: returns something has a Returns section (RT01); sections are known (GL06) and in order
#: (GL07); and every callable has an Examples section (EX01).  On top of these, our own check
#: :data:`RAISES_CHECK`.
CHECKS: frozenset[str] = frozenset(
    {"GL06", "GL07", "GL08", "SS01", "SS02", "SS03", "PR01", "PR02", "PR03", "PR04", "RT01",
     "EX01"}
)

#: numpydoc has no check that raised exceptions are documented; ours: a function (or a class's
#: ``__init__``/``__post_init__``) with a ``raise <exception>`` statement in its own body
#: must have a Raises section (exceptions raised by the helpers it calls are not detected).
RAISES_CHECK = "Raises"

#: Checks for a property (documented like an attribute: a summary, no sections needed).
PROPERTY_CHECKS: frozenset[str] = frozenset({"GL08", "SS01", "SS02", "SS03"})

#: Modules whose public API is linted; each entry also covers its submodules.
LINTED_PACKAGES: tuple[str, ...] = (
    "rootstab_lib.papers",
    "rootstab_lib.checks",
    "rootstab_lib.viz",
    "rootstab_lib.chapters",
    "rootstab_lib.models.bendrikov1971",
    "rootstab_lib.models.balancing_robot",
    "rootstab_lib.poly",
    "rootstab_lib.validation",
    "rootstab_lib.rootlocus",
    "rootstab_lib.regions",
    "rootstab_lib.abscissa",
    "rootstab_lib.placement",
    "rootstab_lib.models.manipulator",
    "rootstab_lib.models.three_mass",
)

#: Package ``__init__`` modules linted on their own (their submodules are listed separately).
LINTED_INITS: tuple[str, ...] = ("rootstab_lib", "rootstab_lib.models")

#: Modules (each with its submodules) not linted yet: their docstrings are being rewritten.
#: An entry may name a module that does not exist (yet, or any more).
NOT_YET_LINTED: tuple[str, ...] = ()


def _under(name: str, packages: tuple[str, ...]) -> bool:
    return any(name == p or name.startswith(p + ".") for p in packages)


@functools.cache
def _all_modules() -> tuple[str, ...]:
    """Every module of rootstab_lib (public or private), found on disk without importing."""
    names = [rootstab_lib.__name__]
    for info in pkgutil.walk_packages(rootstab_lib.__path__, rootstab_lib.__name__ + "."):
        names.append(info.name)
    return tuple(sorted(names))


def _is_public_module(name: str) -> bool:
    return not any(part.startswith("_") for part in name.split("."))


def _linted_modules() -> list[str]:
    return [m for m in _all_modules() if _is_public_module(m)
            and (m in LINTED_INITS or _under(m, LINTED_PACKAGES))]


def _public_names(module: ModuleType) -> list[str]:
    names = getattr(module, "__all__", None)
    if names is None:
        names = [n for n in vars(module) if not n.startswith("_")]
    return list(names)


def _defined_in(obj: object, module: ModuleType) -> bool:
    return getattr(obj, "__module__", None) == module.__name__


def _objects() -> list[tuple[str, object, frozenset[str]]]:
    """(dotted name, object, checks) of every public callable of the linted modules."""
    out: list[tuple[str, object, frozenset[str]]] = []
    for mod_name in _linted_modules():
        module = importlib.import_module(mod_name)
        for name in _public_names(module):
            obj = getattr(module, name)
            if not callable(obj) or not _defined_in(obj, module):
                continue  # data, or a re-export (validated where it is defined)
            dotted = f"{mod_name}.{name}"
            out.append((dotted, obj, CHECKS))
            if inspect.isclass(obj):
                for attr, value in vars(obj).items():
                    if attr.startswith("_"):
                        continue
                    if isinstance(value, property):
                        out.append((f"{dotted}.{attr}", value.fget, PROPERTY_CHECKS))
                    elif isinstance(value, (staticmethod, classmethod)):
                        out.append((f"{dotted}.{attr}", value.__func__, CHECKS))
                    elif inspect.isfunction(value):
                        out.append((f"{dotted}.{attr}", value, CHECKS))
    return out


def _raises_directly(func: object) -> bool:
    """Whether ``func``'s own body (not a nested function) has a ``raise <exception>``."""
    try:
        source = textwrap.dedent(inspect.getsource(inspect.unwrap(func)))
    except (OSError, TypeError):
        return False
    todo = list(ast.parse(source).body[0].body)
    while todo:
        node = todo.pop()
        if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef, ast.Lambda, ast.ClassDef)):
            continue
        if isinstance(node, ast.Raise) and node.exc is not None:
            return True
        todo.extend(ast.iter_child_nodes(node))
    return False


def _must_document_raises(obj: object) -> bool:
    if inspect.isclass(obj):
        return any(_raises_directly(f) for k, f in vars(obj).items()
                   if k in ("__init__", "__post_init__") and inspect.isfunction(f))
    return _raises_directly(obj)


_OBJECTS = _objects()


def test_every_module_is_linted_or_listed() -> None:
    """Each module is linted or explicitly not yet; the two lists do not overlap."""
    unlisted = [m for m in _all_modules()
                if m not in LINTED_INITS and not _under(m, LINTED_PACKAGES)
                and not _under(m, NOT_YET_LINTED)]
    assert unlisted == [], f"add these modules to LINTED_PACKAGES or NOT_YET_LINTED: {unlisted}"
    both = [m for m in _all_modules() if (m in LINTED_INITS or _under(m, LINTED_PACKAGES))
            and _under(m, NOT_YET_LINTED)]
    assert both == [], f"modules both linted and listed as not yet linted: {both}"


def test_the_raises_check_detects_raise() -> None:
    """The Raises check sees a direct ``raise`` and ignores nested functions and re-raises."""
    def direct(x: int) -> int:
        if x < 0:
            raise ValueError("x: must be >= 0")
        return x

    def nested() -> None:
        def inner() -> None:
            raise ValueError("inner")

        try:
            inner()
        except ValueError:
            raise

    assert _raises_directly(direct)
    assert not _raises_directly(nested)


def test_the_checks_catch_a_bad_docstring() -> None:
    """The validation reports what :data:`CHECKS` names (guards a silent numpydoc change)."""
    def bad(a: int, b: int) -> int:
        """no capital, no period, b and the return value undocumented, no example

        Parameters
        ----------
        a : int
            A number.
        c : int
            Not a parameter.
        """
        return a + b

    codes = {code for code, _ in numpydoc_validate.validate(get_doc_object(bad))["errors"]}
    assert {"SS02", "SS03", "PR01", "PR02", "RT01", "EX01"} <= codes & CHECKS


def test_the_lint_finds_objects() -> None:
    """The walk finds the callables of each linted package (a broken walk would pass trivially)."""
    names = [name for name, _, _ in _OBJECTS]
    for pkg in LINTED_PACKAGES:
        assert any(n.startswith(pkg + ".") for n in names), pkg
    # a re-export is validated once, where it is defined
    assert len(names) == len(set(names))
    assert "rootstab_lib.viz.frame.Frame" in names and "rootstab_lib.viz.Frame" not in names
    assert "rootstab_lib.papers.Printed" in names and "rootstab_lib.checks.Printed" not in names


@pytest.mark.parametrize(("name", "obj", "checks"), _OBJECTS, ids=[o[0] for o in _OBJECTS])
def test_numpydoc(name: str, obj: object, checks: frozenset[str]) -> None:
    result = numpydoc_validate.validate(get_doc_object(obj))
    errors = [f"{code}: {msg}" for code, msg in result["errors"] if code in checks]
    if (checks is CHECKS and _must_document_raises(obj)
            and not get_doc_object(obj)[RAISES_CHECK]):
        errors.append("Raises: the body raises an exception but there is no Raises section")
    assert errors == [], f"{name}:\n  " + "\n  ".join(errors)
