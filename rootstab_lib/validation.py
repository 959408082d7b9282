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
"""

from __future__ import annotations

import math
import numbers
from typing import Any

import numpy as np

__all__ = [
    "real_scalar",
    "positive",
    "nonnegative",
    "integer",
    "real_array",
    "complex_array",
]


def _is_bool(x: Any) -> bool:
    return isinstance(x, (bool, np.bool_))


def real_scalar(x: Any, name: str, *, finite: bool = True) -> float:
    """A real number as ``float``.

    Parameters
    ----------
    x : object
        The value to check.
    name : str
        Argument name used in the error message.
    finite : bool
        Reject NaN and infinities (default).

    Returns
    -------
    float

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
    if finite and not math.isfinite(v):
        raise ValueError(f"{name}: must be finite (got {v})")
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
    v = real_scalar(x, name, finite=False)
    if not (math.isfinite(v) and v > 0):
        raise ValueError(f"{name}: must be finite and > 0 (got {v})")
    return v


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
    v = real_scalar(x, name, finite=False)
    if not (math.isfinite(v) and v >= 0):
        raise ValueError(f"{name}: must be finite and >= 0 (got {v})")
    return v


def integer(x: Any, name: str, *, minimum: int | None = None) -> int:
    """An integer (python or numpy, not bool), optionally ``>= minimum``.

    Parameters
    ----------
    x : object
        The value to check.
    name : str
        Argument name used in the error message.
    minimum : int, optional
        Smallest allowed value.

    Returns
    -------
    int

    Raises
    ------
    TypeError
        not an integer.
    ValueError
        below ``minimum``.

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
    return v


def _has_bool(x: Any) -> bool:
    return any(_has_bool(v) if isinstance(v, (list, tuple)) else _is_bool(v) for v in x)


def _array(x: Any, name: str, kinds: str) -> np.ndarray:
    if x is None or isinstance(x, (str, bytes)) or _is_bool(x):
        raise TypeError(f"{name}: must be an array of numbers (got {type(x).__name__})")
    try:
        a = np.asarray(x)
    except (TypeError, ValueError) as exc:  # ragged nested lists
        raise ValueError(f"{name}: must be a regular array of numbers ({exc})") from None
    if a.dtype.kind in "iu" and isinstance(x, (list, tuple)) and _has_bool(x):
        raise TypeError(f"{name}: bool is not a number")
    if a.dtype.kind == "O":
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
