"""Input validation with one wording for every generic module.

Every message reads ``"<arg>: <problem>"`` (``"rel_tol: must be finite and > 0 (got 0.0)"``),
so a caller sees at once which argument is wrong.  ``TypeError`` for a wrong type (None, str,
bool, objects that are not numbers, complex where real is needed), ``ValueError`` for a wrong
value (NaN/inf, empty, wrong shape, out of the physical or supported range).

Examples
--------
>>> real_scalar(2, "k")
2.0
>>> positive(0.0, "rel_tol")
Traceback (most recent call last):
...
ValueError: rel_tol: must be finite and > 0 (got 0.0)
>>> real_array([[1, 2]], "C", ndim=2).shape
(1, 2)

Parameter records (the models' frozen dataclasses) are checked field by field with
:func:`physical_fields` (every field a finite real number in its physical range and in the
supported range :data:`SUPPORTED_RANGE`), and tolerances of iterations with
:func:`tolerance` (``0 < tol < upper``, so that the iteration terminates).
"""

from __future__ import annotations

import dataclasses
import math
import numbers
from collections.abc import Iterable
from typing import Any

import numpy as np

__all__ = [
    "SUPPORTED_RANGE",
    "real_scalar",
    "positive",
    "nonnegative",
    "integer",
    "tolerance",
    "instance",
    "in_supported_range",
    "physical_fields",
    "real_array",
    "complex_array",
]

#: Magnitudes ``lo <= |x| <= hi`` (or ``x == 0``) that a physical parameter may take.  The
#: models form products and powers of a dozen parameters (kinetic determinants, polynomial
#: coefficients, gains); with every factor inside this range they stay inside the float range
#: (about 1e-308 .. 1e308), so a parameter outside it gets a ``ValueError`` saying so instead of
#: an ``OverflowError``/``ZeroDivisionError`` or a silent ``inf`` later.
SUPPORTED_RANGE = (1e-20, 1e20)


def _is_bool(x: Any) -> bool:
    return isinstance(x, (bool, np.bool_))


def real_scalar(x: Any, name: str, *, finite: bool = True, exact: bool = False) -> Any:
    """A real number as ``float`` (or unchanged, if ``exact`` and it is rational).

    Parameters
    ----------
    x : object
        The value to check.
    name : str
        Argument name used in the error message.
    finite : bool
        Reject NaN and infinities (default).
    exact : bool
        Return an exact rational input (``int``, ``fractions.Fraction``) unchanged instead of
        converting it to ``float`` (models that compute exactly on exact input).

    Returns
    -------
    float
        or the rational ``x`` itself when ``exact``.

    Raises
    ------
    TypeError
        ``x`` is not a real number (None, str, bool, complex, arbitrary objects).
    ValueError
        ``x`` is NaN or infinite (when ``finite``).

    Examples
    --------
    >>> real_scalar(np.float32(0.5), "x")
    0.5
    """
    if _is_bool(x) or isinstance(x, (str, bytes)) or x is None:
        raise TypeError(f"{name}: must be a real number (got {type(x).__name__})")
    if isinstance(x, np.ndarray) and x.ndim == 0:
        x = x.item()
    if isinstance(x, numbers.Complex) and not isinstance(x, numbers.Real):
        raise TypeError(f"{name}: must be a real number (got complex {x!r})")
    try:
        v = float(x)
    except (TypeError, ValueError):
        raise TypeError(f"{name}: must be a real number (got {type(x).__name__})") from None
    except OverflowError:  # a huge int or Fraction
        raise ValueError(f"{name}: {x} is out of the float range") from None
    if finite and not math.isfinite(v):
        raise ValueError(f"{name}: must be finite (got {v})")
    if exact and isinstance(x, numbers.Rational) and not isinstance(x, np.generic):
        return x
    return v


def positive(x: Any, name: str) -> float:
    """A finite real number ``> 0`` (tolerances, masses, lengths).

    Parameters
    ----------
    x : object
        The value to check.
    name : str
        Argument name used in the error message.

    Returns
    -------
    float

    Raises
    ------
    TypeError
        not a real number.
    ValueError
        NaN, infinite or ``<= 0``.

    Examples
    --------
    >>> positive(1e-9, "rel_tol")
    1e-09
    """
    return _bounded(x, name, strict=True)


def nonnegative(x: Any, name: str) -> float:
    """A finite real number ``>= 0``.

    Parameters
    ----------
    x : object
        The value to check.
    name : str
        Argument name used in the error message.

    Returns
    -------
    float

    Raises
    ------
    TypeError
        not a real number.
    ValueError
        NaN, infinite or negative.

    Examples
    --------
    >>> nonnegative(0, "tol")
    0.0
    """
    return _bounded(x, name, strict=False)


def _bounded(x: Any, name: str, *, strict: bool, exact: bool = False) -> Any:
    """``x`` finite and ``> 0`` (``strict``) or ``>= 0``; the one kernel of the sign checks."""
    v = real_scalar(x, name, finite=False)
    if not (math.isfinite(v) and (v > 0 if strict else v >= 0)):
        raise ValueError(f"{name}: must be finite and {'>' if strict else '>='} 0 (got {v})")
    return x if exact and isinstance(x, numbers.Rational) and not isinstance(x, np.generic) else v


def integer(x: Any, name: str, *, minimum: int | None = None,
            maximum: int | None = None) -> int:
    """An integer (python or numpy, not bool), optionally ``>= minimum`` and ``<= maximum``.

    ``maximum`` bounds iteration counts, grid sizes and working precisions, so that a huge
    value is rejected up front instead of running (practically) forever.

    Parameters
    ----------
    x : object
        The value to check.
    name : str
        Argument name used in the error message.
    minimum : int, optional
        Smallest allowed value.
    maximum : int, optional
        Largest supported value (a larger one is "out of the supported range").

    Returns
    -------
    int

    Raises
    ------
    TypeError
        not an integer.
    ValueError
        below ``minimum`` or above ``maximum``.

    Examples
    --------
    >>> integer(3, "n", minimum=1)
    3
    """
    if _is_bool(x) or not isinstance(x, numbers.Integral):
        raise TypeError(f"{name}: must be an integer (got {type(x).__name__})")
    v = int(x)
    if minimum is not None and v < minimum:
        raise ValueError(f"{name}: must be >= {minimum} (got {v})")
    if maximum is not None and v > maximum:
        raise ValueError(f"{name}: {v} is out of the supported range (<= {maximum})")
    return v


def tolerance(x: Any, name: str, *, upper: float = 1.0) -> float:
    """A tolerance of an iteration: a finite real number with ``0 < x < upper``.

    A tolerance ``<= 0`` or NaN never terminates a bisection or a refinement loop, and one
    ``>= upper`` (relative tolerances: ``1``) asks nothing, so both are rejected up front.

    Parameters
    ----------
    x : object
        The value to check.
    name : str
        Argument name used in the error message.
    upper : float
        Exclusive upper bound (default 1, for relative tolerances).

    Returns
    -------
    float

    Raises
    ------
    TypeError
        not a real number.
    ValueError
        NaN, infinite, ``<= 0`` or ``>= upper``.

    Examples
    --------
    >>> tolerance(1e-6, "rel_tol")
    1e-06
    >>> tolerance(0, "rel_tol")
    Traceback (most recent call last):
    ...
    ValueError: rel_tol: must be in (0, 1) (got 0.0)
    """
    v = real_scalar(x, name, finite=False)
    if not (0 < v < upper):
        raise ValueError(f"{name}: must be in (0, {upper:g}) (got {v})")
    return v


def callback(x: Any, name: str) -> Any:
    """``x`` itself if it is ``None`` or callable (a progress callback), else ``TypeError``.

    Parameters
    ----------
    x : object
        The value to check: ``None`` or a callable such as the bar of
        :func:`rootstab_lib.viz.progress`.
    name : str
        Argument name used in the error message.

    Returns
    -------
    callable or None
        ``x``.

    Raises
    ------
    TypeError
        ``x`` is neither ``None`` nor callable.

    Examples
    --------
    >>> callback(None, "progress") is None
    True
    >>> callback(3, "progress")
    Traceback (most recent call last):
    ...
    TypeError: progress: must be a callable progress(done, total) or None (got int)
    """
    if x is not None and not callable(x):
        raise TypeError(f"{name}: must be a callable progress(done, total) or None "
                        f"(got {type(x).__name__})")
    return x


def instance(x: Any, cls: type | tuple[type, ...], name: str) -> Any:
    """``x`` itself if it is an instance of ``cls``, else ``TypeError`` naming ``name``.

    Parameters
    ----------
    x : object
        The value to check.
    cls : type or tuple of types
        The accepted type(s).
    name : str
        Argument name used in the error message.

    Returns
    -------
    object
        ``x``.

    Raises
    ------
    TypeError
        ``x`` is not an instance of ``cls``.

    Examples
    --------
    >>> instance(1.5, float, "x")
    1.5
    >>> instance("a", (int, float), "x")
    Traceback (most recent call last):
    ...
    TypeError: x: must be a int or float (got str)
    """
    if not isinstance(x, cls):
        classes = cls if isinstance(cls, tuple) else (cls,)
        what = " or ".join(c.__name__ for c in classes)
        raise TypeError(f"{name}: must be a {what} (got {type(x).__name__})")
    return x


def in_supported_range(x: Any, name: str) -> Any:
    """``x`` if it is ``0`` or its magnitude lies in :data:`SUPPORTED_RANGE`.

    Parameters
    ----------
    x : real number or array_like
        A finite value (checked before) or an array of them.
    name : str
        Argument name used in the error message.

    Returns
    -------
    object
        ``x``.

    Raises
    ------
    ValueError
        ``x`` (an entry of it) is nonzero and outside the supported range.

    Examples
    --------
    >>> in_supported_range(1e-300, "m")
    Traceback (most recent call last):
    ...
    ValueError: m: 1e-300 is out of the supported range 1e-20 <= |m| <= 1e+20
    """
    lo, hi = SUPPORTED_RANGE
    a = np.abs(np.asarray(x, dtype=float))
    out = (a != 0) & ~((a >= lo) & (a <= hi))
    if np.any(out):
        v = np.asarray(x, dtype=float)[out].flat[0] if a.ndim else float(x)
        raise ValueError(f"{name}: {v:g} is out of the supported range "
                         f"{lo:g} <= |{name}| <= {hi:g}")
    return x


def physical_fields(obj: Any, *, positive: Iterable[str] = (), nonnegative: Iterable[str] = (),
                    nonzero: Iterable[str] = (), exact: bool = False) -> None:
    """Validate every field of a parameter dataclass (the models' parameter records).

    Every field must be a finite real number (``TypeError``/``ValueError`` naming the field),
    the fields listed in ``positive`` ``> 0``, in ``nonnegative`` ``>= 0``, in ``nonzero``
    ``!= 0``, and every field in :func:`in_supported_range`.  Fields are replaced by their
    ``float`` values (frozen dataclasses included), unless ``exact`` keeps rational values.
    Called from ``__post_init__``, so a record is valid once it exists.

    Parameters
    ----------
    obj : dataclass instance
        The record to check (modified in place: fields become floats).
    positive, nonnegative, nonzero : iterable of str
        Field names with a sign condition.
    exact : bool
        Keep ``int``/``Fraction`` field values (exact arithmetic downstream).

    Returns
    -------
    None

    Raises
    ------
    TypeError
        ``obj`` is not a dataclass; a field is not a real number (``bool``/``str`` included).
    ValueError
        a field is NaN/inf, violates its sign condition or is out of the supported range.

    Examples
    --------
    >>> @dataclasses.dataclass(frozen=True)
    ... class Rod:
    ...     m: float
    ...     def __post_init__(self):
    ...         physical_fields(self, positive=("m",))
    >>> Rod(2).m
    2.0
    >>> Rod(-1)
    Traceback (most recent call last):
    ...
    ValueError: m: must be finite and > 0 (got -1.0)
    """
    if not dataclasses.is_dataclass(obj) or isinstance(obj, type):
        raise TypeError(f"obj: must be a dataclass instance (got {type(obj).__name__})")
    pos, nonneg, nz = set(positive), set(nonnegative), set(nonzero)
    for f in dataclasses.fields(obj):
        x = getattr(obj, f.name)
        if f.name in pos or f.name in nonneg:
            v = _bounded(x, f.name, strict=f.name in pos, exact=exact)
        else:
            v = real_scalar(x, f.name, exact=exact)
        if f.name in nz and v == 0:
            raise ValueError(f"{f.name}: must be nonzero")
        in_supported_range(v, f.name)
        object.__setattr__(obj, f.name, v)


def _has_bool(x: Any) -> bool:
    return any(_has_bool(v) if isinstance(v, (list, tuple)) else _is_bool(v) for v in x)


def _array(x: Any, name: str, kinds: str) -> np.ndarray:
    if x is None or isinstance(x, (str, bytes)) or _is_bool(x):
        raise TypeError(f"{name}: must be an array of numbers (got {type(x).__name__})")
    try:
        a = np.asarray(x)
    except (TypeError, ValueError) as exc:  # ragged nested lists
        raise ValueError(f"{name}: must be a regular array of numbers ({exc})") from None
    if a.dtype.kind in "iufc" and isinstance(x, (list, tuple)) and _has_bool(x):
        raise TypeError(f"{name}: entries must be real numbers (got bool)")
    if a.dtype.kind == "O":
        if any(v is None or _is_bool(v) or isinstance(v, (str, bytes)) for v in a.flat):
            raise TypeError(f"{name}: must be an array of numbers (got None/bool/str entries)")
        try:
            a = a.astype(complex if "c" in kinds else float)
        except (TypeError, ValueError):
            raise TypeError(f"{name}: must be an array of numbers (got objects)") from None
    if a.dtype.kind == "b" or a.dtype.kind not in "iuf" + kinds:
        what = "complex" if a.dtype.kind == "c" else str(a.dtype)
        raise TypeError(f"{name}: must be an array of real numbers (got {what})")
    return a


def real_array(x: Any, name: str, *, ndim: int | None = None, nonempty: bool = True,
               finite: bool = True) -> np.ndarray:
    """A float array, checked for type, number of dimensions, emptiness and NaN/inf.

    Parameters
    ----------
    x : array_like
        The value to check.
    name : str
        Argument name used in the error message.
    ndim : int, optional
        Required number of dimensions.
    nonempty : bool
        Reject an empty array (default).
    finite : bool
        Reject NaN/inf entries (default).

    Returns
    -------
    numpy.ndarray of float64

    Raises
    ------
    TypeError
        None, str, bool or non-numeric / complex entries.
    ValueError
        wrong number of dimensions, empty, NaN/inf.

    Examples
    --------
    >>> real_array([1, 2.5], "c", ndim=1).tolist()
    [1.0, 2.5]
    """
    a = _array(x, name, "").astype(float)
    return _check_shape(a, name, ndim, nonempty, finite)


def complex_array(x: Any, name: str, *, ndim: int | None = None, nonempty: bool = True,
                  finite: bool = True) -> np.ndarray:
    """Like :func:`real_array` but complex entries are kept (``complex128`` result).

    Parameters
    ----------
    x : array_like
        The value to check.
    name : str
        Argument name used in the error message.
    ndim : int, optional
        Required number of dimensions.
    nonempty : bool
        Reject an empty array (default).
    finite : bool
        Reject NaN/inf entries (default).

    Returns
    -------
    numpy.ndarray of complex128

    Raises
    ------
    TypeError
        None, str, bool or non-numeric entries.
    ValueError
        wrong number of dimensions, empty, NaN/inf.

    Examples
    --------
    >>> complex_array([1j, 2], "B", ndim=1).tolist()
    [1j, (2+0j)]
    """
    a = _array(x, name, "c").astype(complex)
    return _check_shape(a, name, ndim, nonempty, finite)


def _check_shape(a: np.ndarray, name: str, ndim: int | None, nonempty: bool,
                 finite: bool) -> np.ndarray:
    if ndim is not None and a.ndim != ndim:
        dims = {1: "one", 2: "two", 3: "three"}.get(ndim, str(ndim))
        raise ValueError(f"{name}: must be {dims}-dimensional (got shape {a.shape})")
    if nonempty and a.size == 0:
        raise ValueError(f"{name}: must not be empty")
    if finite and not np.all(np.isfinite(a)):
        raise ValueError(f"{name}: entries must be finite (no NaN/inf)")
    return a
