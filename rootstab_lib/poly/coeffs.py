r"""Polynomial coefficients: validation, exactness, arithmetic, the Taylor shift.

**Coefficients are given highest power first**, as the papers write them: ``[a0, a1, ..., an]``
is ``a0 p^n + a1 p^(n-1) + ... + an``.  :func:`as_coeffs` turns every accepted input into a
frozen :class:`Coeffs` of one of three *kinds*: ``"rational"`` (ints, Fractions, sympy
Rationals: every decision exact), ``"float"`` (at least one float: a read-only ``float64``
array; decisions follow the float rule of :mod:`rootstab_lib.poly.counts`) and ``"symbolic"``
(free symbols or exact irrational numbers: Routh tables and Hurwitz determinants work
symbolically, numerical decisions raise ``TypeError``).  Nothing is stripped silently: a zero
leading coefficient is an error, not a lower degree.

Examples
--------
>>> from fractions import Fraction
>>> c = as_coeffs([1, Fraction(1, 2), 3])
>>> c.kind, c.degree, c.values
('rational', 2, (1, 1/2, 3))
>>> as_coeffs([1.0, 2, 3]).values
array([1., 2., 3.])
"""

from __future__ import annotations

import math
import numbers
from collections.abc import Iterable, Sequence
from dataclasses import dataclass
from fractions import Fraction
from typing import Any, Literal

import numpy as np
import sympy

__all__ = [
    "Coeffs",
    "P",
    "as_coeffs",
    "pad",
    "polyadd",
    "polymul",
    "polysub",
    "polyval",
    "to_sympy_poly",
    "root_scale",
    "taylor_shift",
]

#: The default polynomial variable (the papers write polynomials in ``p``).
P = sympy.Symbol("p")

Kind = Literal["rational", "float", "symbolic"]


@dataclass(frozen=True, eq=False)
class Coeffs:
    """Validated polynomial coefficients, highest power first.

    Built by :func:`as_coeffs` (which validates); constructing it directly skips validation.

    Parameters
    ----------
    values : tuple of sympy.Expr or numpy.ndarray
        Tuple of sympy ``Rational`` (kind ``"rational"``), tuple of sympy expressions
        (kind ``"symbolic"``) or a read-only ``float64`` array (kind ``"float"``).
    kind : {"rational", "float", "symbolic"}
        Exactness class of the coefficients.
    name : str
        The argument name used in error messages.

    Examples
    --------
    >>> c = as_coeffs([2, 0, 1])
    >>> c, c.exact, c.degree
    (Coeffs([2, 0, 1], kind='rational'), True, 2)
    """

    values: Any
    kind: Kind
    name: str = "coeffs"

    @property
    def exact(self) -> bool:
        """True for rational and symbolic coefficients (no rounding anywhere).

        Examples
        --------
        >>> as_coeffs([1, 2]).exact, as_coeffs([1.0, 2]).exact
        (True, False)
        """
        return self.kind != "float"

    @property
    def degree(self) -> int:
        """Degree n (the leading coefficient is nonzero by construction).

        Examples
        --------
        >>> as_coeffs([3, 0, 0, 1]).degree
        3
        """
        return len(self.values) - 1

    def __len__(self) -> int:
        return len(self.values)

    def __iter__(self):
        return iter(self.values)

    def __repr__(self) -> str:
        vals = [float(v) for v in self.values] if self.kind == "float" else list(self.values)
        return f"Coeffs({vals}, kind={self.kind!r})"

    def to_float(self) -> np.ndarray:
        """Coefficients as a ``float64`` array.

        Returns
        -------
        numpy.ndarray
            A new (writable) ``float64`` array; exact values are rounded to nearest.

        Raises
        ------
        TypeError
            Free symbols among the coefficients.

        Examples
        --------
        >>> as_coeffs([1, 2]).to_float()
        array([1., 2.])
        """
        if self.kind == "float":
            return np.array(self.values, dtype=float)
        _require_numeric(self, "to_float")
        return np.array([float(v) for v in self.values], dtype=float)

    def to_fractions(self) -> list[Fraction]:
        """Exact rational values (floats converted exactly: a float is a dyadic rational).

        Returns
        -------
        list of fractions.Fraction
            One per coefficient, highest power first.

        Raises
        ------
        TypeError
            Symbolic or irrational coefficients.

        Examples
        --------
        >>> as_coeffs([1, 0.5]).to_fractions()
        [Fraction(1, 1), Fraction(1, 2)]
        """
        if self.kind == "float":
            return [Fraction(float(v)) for v in self.values]
        if self.kind == "rational":
            return [Fraction(int(v.p), int(v.q)) for v in self.values]
        raise TypeError(f"{self.name}: symbolic/irrational coefficients have no exact fraction")

    def to_sympy(self, var: sympy.Symbol | None = None) -> sympy.Expr:
        """The polynomial as a sympy expression.

        Parameters
        ----------
        var : sympy.Symbol, optional
            The polynomial variable (default :data:`P`, the symbol ``p``).

        Returns
        -------
        sympy.Expr
            ``a0 var**n + ... + an`` (float coefficients become sympy Floats).

        Examples
        --------
        >>> as_coeffs([1, 0, 3]).to_sympy()
        p**2 + 3
        """
        var = P if var is None else var
        n = self.degree
        vals = self.values
        if self.kind == "float":
            vals = [sympy.Float(float(v)) for v in vals]
        return sympy.Add(*[c * var ** (n - i) for i, c in enumerate(vals)])


def _is_bool(x: Any) -> bool:
    return isinstance(x, (bool, np.bool_)) or (isinstance(x, sympy.Basic) and x.is_Boolean)


_BAD_SYMPY = (sympy.nan, sympy.oo, -sympy.oo, sympy.zoo)


def _convert_scalar(x: Any, name: str, i: int) -> tuple[Any, Kind]:
    """One coefficient -> (value, kind); value is sympy for exact kinds, float for floats."""
    where = f"{name}[{i}]"
    if _is_bool(x):
        raise TypeError(f"{where}: bool is not a coefficient (got {x!r})")
    if isinstance(x, (str, bytes)):
        raise TypeError(f"{where}: strings are not coefficients (got {x!r})")
    if isinstance(x, (int, np.integer)):
        return sympy.Integer(int(x)), "rational"
    if isinstance(x, Fraction):
        return sympy.Rational(x.numerator, x.denominator), "rational"
    if isinstance(x, (float, np.floating)):
        xf = float(x)
        if not math.isfinite(xf):
            raise ValueError(f"{where}: coefficients must be finite (got {xf})")
        return xf, "float"
    if isinstance(x, (complex, np.complexfloating)):
        raise TypeError(f"{where}: coefficients must be real (got complex {x!r})")
    if isinstance(x, sympy.Basic):
        if not isinstance(x, sympy.Expr):
            raise TypeError(f"{where}: not a sympy expression (got {type(x).__name__})")
        if x.has(*_BAD_SYMPY):
            raise ValueError(f"{where}: coefficients must be finite (got {x})")
        if x.is_Rational:
            return sympy.Rational(x), "rational"
        if x.is_Float:
            return float(x), "float"
        if x.has(sympy.I) or x.is_real is False:
            raise TypeError(f"{where}: coefficients must be real (got {x})")
        if x.is_number:
            # exact irrational constant (sqrt(2), pi): exact but not rational
            return x, "symbolic"
        return x, "symbolic"
    if isinstance(x, numbers.Rational):  # other rational types
        return sympy.Rational(int(x.numerator), int(x.denominator)), "rational"
    if isinstance(x, numbers.Real):
        return _convert_scalar(float(x), name, i)
    raise TypeError(f"{where}: unsupported coefficient type {type(x).__name__}")


def _from_sympy_expr(expr: sympy.Expr, var: sympy.Symbol | None, name: str) -> list:
    free = expr.free_symbols
    if var is None:
        if len(free) != 1:
            raise ValueError(
                f"{name}: a sympy expression must be in exactly one symbol, or pass var= "
                f"(free symbols: {sorted(map(str, free))})"
            )
        var = next(iter(free))
    try:
        poly = sympy.Poly(expr, var)
    except sympy.PolynomialError as err:
        raise ValueError(f"{name}: not a polynomial in {var}: {err}") from None
    return poly.all_coeffs()


def _parse(
    coeffs: Any, name: str, var: sympy.Symbol | None, strict_leading: bool
) -> Coeffs:
    if not isinstance(name, str):
        raise TypeError("name: must be a string")
    if isinstance(coeffs, Coeffs):
        if coeffs.name == name:
            return coeffs
        return Coeffs(coeffs.values, coeffs.kind, name)
    if coeffs is None:
        raise TypeError(f"{name}: expected a sequence of coefficients, got None")
    if isinstance(coeffs, sympy.Poly):
        if var is not None:
            items = sympy.Poly(coeffs.as_expr(), var).all_coeffs()
        elif len(coeffs.gens) != 1:
            raise ValueError(f"{name}: multivariate Poly; pass var= (gens {coeffs.gens})")
        else:
            items = coeffs.all_coeffs()
    elif isinstance(coeffs, sympy.Expr):
        items = _from_sympy_expr(coeffs, var, name)
    elif isinstance(coeffs, (str, bytes)):
        raise TypeError(f"{name}: expected a sequence of coefficients, got a string")
    elif isinstance(coeffs, np.ndarray):
        if coeffs.ndim != 1:
            raise ValueError(f"{name}: must be a 1-D array (got shape {coeffs.shape})")
        k = coeffs.dtype.kind
        if k == "b":
            raise TypeError(f"{name}: boolean arrays are not coefficients")
        if k == "c":
            raise TypeError(f"{name}: coefficients must be real (got a complex array)")
        if k not in "iufO":
            raise TypeError(f"{name}: unsupported array dtype {coeffs.dtype}")
        items = list(coeffs)
    elif isinstance(coeffs, (Sequence, Iterable)) and not isinstance(coeffs, (dict, set)):
        items = list(coeffs)
    else:
        raise TypeError(
            f"{name}: expected a list/tuple/1-D array of coefficients, a sympy Poly or "
            f"expression, got {type(coeffs).__name__}"
        )
    if len(items) == 0:
        raise ValueError(f"{name}: empty coefficient list")
    conv = [_convert_scalar(x, name, i) for i, x in enumerate(items)]
    kinds = {k for _, k in conv}
    if "symbolic" in kinds:
        vals = tuple(sympy.Float(v) if k == "float" else v for v, k in conv)
        kind: Kind = "symbolic"
        lead_zero = sympy.simplify(vals[0]) == 0
    elif "float" in kinds:
        arr = np.array([float(v) for v, _ in conv], dtype=float)
        arr.setflags(write=False)
        vals = arr
        kind = "float"
        lead_zero = arr[0] == 0.0
    else:
        vals = tuple(v for v, _ in conv)
        kind = "rational"
        lead_zero = vals[0] == 0
    if strict_leading and lead_zero:
        raise ValueError(f"{name}: leading coefficient must be nonzero")
    return Coeffs(vals, kind, name)


def as_coeffs(
    coeffs: Any, *, name: str = "coeffs", var: sympy.Symbol | None = None
) -> Coeffs:
    """Validate polynomial coefficients (highest power first) and fix their exactness.

    Parameters
    ----------
    coeffs : list, tuple, 1-D numpy array, sympy.Poly, sympy expression or Coeffs
        ``[a0, ..., an]`` for ``a0 p^n + ... + an``.  A sympy expression must contain exactly
        one symbol, unless ``var`` names the polynomial variable (other symbols then become
        symbolic coefficients); a multivariate ``Poly`` also needs ``var``.
    name : str
        Argument name used in error messages.
    var : sympy.Symbol, optional
        Polynomial variable of a sympy input.

    Returns
    -------
    Coeffs
        ``kind == "rational"`` (ints, Fractions, sympy Rationals: exact),
        ``"float"`` (any float present) or ``"symbolic"`` (free symbols / irrational constants).

    Raises
    ------
    ValueError
        empty input, NaN/inf, 2-D arrays, zero leading coefficient, sympy input that is not a
        polynomial in one variable.
    TypeError
        bool, complex, strings, None and other types.

    Examples
    --------
    >>> as_coeffs((1, 3, 2)).values
    (1, 3, 2)
    >>> p, k = sympy.symbols("p k")
    >>> as_coeffs(k * p**2 + p + 1, var=p).kind
    'symbolic'
    >>> as_coeffs(sympy.Poly(p**2 + sympy.Rational(1, 3), p)).values
    (1, 0, 1/3)
    >>> as_coeffs([0, 1, 2], name="phi")
    Traceback (most recent call last):
    ...
    ValueError: phi: leading coefficient must be nonzero
    """
    return _parse(coeffs, name, var, strict_leading=True)


def _loose(coeffs: Any, name: str) -> Coeffs:
    """Like :func:`as_coeffs` but leading zeros are allowed (helpers: polyadd, pad, ...)."""
    return _parse(coeffs, name, None, strict_leading=False)


def _require_numeric(c: Coeffs, func: str) -> None:
    if c.kind == "symbolic":
        syms = set().union(*[sympy.sympify(v).free_symbols for v in c.values])
        what = f"free symbols {sorted(map(str, syms))}" if syms else "irrational constants"
        raise TypeError(
            f"{c.name}: {func} needs numeric (rational or float) coefficients; got {what}"
        )



def _is_zero(x: Any) -> bool:
    if x == 0:
        return True
    if isinstance(x, (sympy.Rational, int, float)):
        return False
    return sympy.cancel(sympy.together(x)) == 0


def _out(vals: list[Any], kind: Kind) -> list[Any] | np.ndarray:
    if kind == "float":
        return np.array([float(v) for v in vals], dtype=float)
    return list(vals)


def _common_kind(*cs: Coeffs) -> Kind:
    kinds = {c.kind for c in cs}
    if "symbolic" in kinds:
        return "symbolic"
    if "float" in kinds:
        return "float"
    return "rational"


def _as_kind(c: Coeffs, kind: Kind) -> list[Any]:
    if kind == "float":
        return [float(v) for v in c.values]
    if c.kind == "float":
        return [sympy.Float(float(v)) for v in c.values]
    return list(c.values)


def pad(*coeffs: Any, length: int | None = None) -> list[list[Any] | np.ndarray]:
    """Left-pad coefficient lists with zeros to a common length (highest power first).

    Each argument keeps its own kind (rational lists stay exact).  Leading zeros in the
    input are allowed here.

    Parameters
    ----------
    *coeffs : coefficient sequences
        One or more coefficient lists (validated as in :func:`as_coeffs`, leading zeros allowed).
    length : int, optional
        Common length; default the longest input.

    Returns
    -------
    list of (list or numpy.ndarray)
        The padded lists, in the order given.

    Raises
    ------
    ValueError
        No input, or ``length`` shorter than the longest input; NaN/inf or empty inputs.
    TypeError
        Non-numeric coefficients.

    Examples
    --------
    >>> pad([1, 2, 3], [5])
    [[1, 2, 3], [0, 0, 5]]
    """
    if not coeffs:
        raise ValueError("coeffs: pad needs at least one coefficient list")
    cs = [_loose(c, f"coeffs[{i}]") for i, c in enumerate(coeffs)]
    longest = max(len(c) for c in cs)
    if length is None:
        length = longest
    if isinstance(length, bool) or not isinstance(length, numbers.Integral) or length < longest:
        raise ValueError(f"length: must be an integer >= {longest} (got {length!r})")
    out = []
    for c in cs:
        zero = 0.0 if c.kind == "float" else sympy.Integer(0)
        out.append(_out([zero] * (length - len(c)) + list(c.values), c.kind))
    return out


def _trim(vals: list[Any]) -> list[Any]:
    k = 0
    while k < len(vals) - 1 and _is_zero(sympy.sympify(vals[k])):
        k += 1
    return vals[k:]


def polyadd(a: Any, b: Any, *, trim: bool = True) -> list[Any] | np.ndarray:
    """Sum of two polynomials (highest power first), exact if both are exact.

    Parameters
    ----------
    a, b : coefficient sequences
        Leading zeros allowed.
    trim : bool
        Remove leading zeros of the result (the zero polynomial is ``[0]``).

    Returns
    -------
    list or numpy.ndarray
        Exact sympy numbers for exact input, a float array otherwise.

    Raises
    ------
    ValueError, TypeError
        As :func:`as_coeffs` (NaN/inf, empty input, wrong types).

    Examples
    --------
    >>> polyadd([1, 2, 3], [1, 1])
    [1, 3, 4]
    >>> polyadd([1, 2], [-1, 0])
    [2]
    """
    ca, cb = _loose(a, "a"), _loose(b, "b")
    kind = _common_kind(ca, cb)
    x, y = _as_kind(ca, kind), _as_kind(cb, kind)
    m = max(len(x), len(y))
    x = [0] * (m - len(x)) + x
    y = [0] * (m - len(y)) + y
    s = [u + v for u, v in zip(x, y, strict=True)]
    if kind == "symbolic":
        s = [sympy.expand(v) for v in s]
    if kind != "float":
        s = [sympy.sympify(v) for v in s]
    return _out(_trim(s) if trim else s, kind)


def polymul(a: Any, b: Any) -> list[Any] | np.ndarray:
    """Product of two polynomials (highest power first), exact if both are exact.

    The coefficients of a product are the discrete convolution of the factors' coefficients
    (``numpy.convolve`` for floats, the double sum in rational arithmetic otherwise).

    Parameters
    ----------
    a, b : coefficient sequences
        Leading zeros allowed.

    Returns
    -------
    list or numpy.ndarray
        Exact sympy numbers for exact input, a float array otherwise.

    Raises
    ------
    ValueError, TypeError
        As :func:`as_coeffs` (NaN/inf, empty input, wrong types).

    Examples
    --------
    >>> polymul([1, 1], [1, -1])
    [1, 0, -1]
    """
    ca, cb = _loose(a, "a"), _loose(b, "b")
    kind = _common_kind(ca, cb)
    x, y = _as_kind(ca, kind), _as_kind(cb, kind)
    if kind == "float":
        return np.convolve(np.array(x), np.array(y))
    out = [sympy.Integer(0)] * (len(x) + len(y) - 1)
    for i, u in enumerate(x):
        for j, v in enumerate(y):
            out[i + j] += u * v
    if kind == "symbolic":
        out = [sympy.expand(v) for v in out]
    return out


def polyval(coeffs: Any, x: Any) -> Any:
    """Evaluate a polynomial at ``x`` by Horner's rule.

    Exact (sympy result) if the coefficients are exact and ``x`` is exact (int, Fraction,
    sympy number or expression); otherwise float/complex, vectorised over numpy arrays ``x``.

    Parameters
    ----------
    coeffs : coefficient sequence
        Highest power first (leading zeros allowed).
    x : number, sympy expression or numpy array
        Evaluation point(s).

    Returns
    -------
    sympy.Expr, float, complex or numpy.ndarray
        The value(s) ``coeffs(x)``.

    Raises
    ------
    TypeError
        Non-numeric ``x`` (None, str, bool), symbolic coefficients with a float ``x``.
    ValueError
        NaN/inf in ``coeffs`` or ``x``.

    Examples
    --------
    >>> from fractions import Fraction
    >>> polyval([1, 0, -2], Fraction(3, 2))
    1/4
    >>> polyval([1, 0, 1], 1j)
    0j
    >>> polyval([1.0, 2.0], np.array([0.0, 1.0]))
    array([2., 3.])
    """
    c = _loose(coeffs, "coeffs")
    if _is_bool(x) or isinstance(x, (str, bytes)) or x is None:
        raise TypeError(f"x: not a number ({x!r})")
    exact_x = isinstance(x, (int, np.integer, Fraction)) or (
        isinstance(x, sympy.Expr) and not x.has(sympy.Float)
    )
    if c.exact and exact_x:
        xs = sympy.Rational(x.numerator, x.denominator) if isinstance(x, Fraction) else x
        xs = sympy.sympify(xs)
        acc = sympy.Integer(0)
        for a in c.values:
            acc = acc * xs + a
        return sympy.expand(acc) if c.kind == "symbolic" else acc
    _require_numeric(c, "polyval with a float argument")
    if isinstance(x, sympy.Expr):
        if not x.is_number:
            raise TypeError(f"x: float coefficients need a numeric x (got {x})")
        x = complex(x) if x.has(sympy.I) else float(x)
    xa = np.asarray(x)
    if xa.dtype.kind not in "iufc":
        raise TypeError(f"x: not numeric (dtype {xa.dtype})")
    if not np.all(np.isfinite(xa)):
        raise ValueError("x: must be finite")
    acc = np.zeros_like(xa, dtype=complex if xa.dtype.kind == "c" else float)
    for a in c.to_float():
        acc = acc * xa + a
    return acc.item() if acc.ndim == 0 else acc


def to_sympy_poly(coeffs: Any, var: sympy.Symbol | None = None) -> sympy.Poly:
    """The coefficients as a sympy ``Poly`` in ``var`` (default ``p``).

    Rational input gives domain ``QQ``; float input uses sympy Floats (domain ``RR``).

    Parameters
    ----------
    coeffs : coefficient sequence
        Validated by :func:`as_coeffs` (nonzero leading coefficient).
    var : sympy.Symbol, optional
        The polynomial variable (default :data:`P`).

    Returns
    -------
    sympy.Poly
        The polynomial in ``var``.

    Raises
    ------
    TypeError
        ``var`` not a Symbol; bad coefficient types.
    ValueError
        As :func:`as_coeffs`.

    Examples
    --------
    >>> to_sympy_poly([1, 0, 2])
    Poly(p**2 + 2, p, domain='QQ')
    """
    c = as_coeffs(coeffs)
    if var is None:
        var = P
    if not isinstance(var, sympy.Symbol):
        raise TypeError(f"var: must be a sympy Symbol (got {type(var).__name__})")
    if c.kind == "rational":
        return sympy.Poly(list(c.values), var, domain="QQ")
    if c.kind == "float":
        return sympy.Poly([sympy.Float(float(v)) for v in c.values], var)
    return sympy.Poly(list(c.values), var)



def polysub(a: Any, b: Any, *, trim: bool = True) -> list[Any] | np.ndarray:
    """Difference ``a - b`` of two polynomials (highest power first), exact if both are exact.

    Parameters
    ----------
    a, b : coefficient sequences
        Leading zeros allowed.
    trim : bool
        Remove leading zeros of the result (the zero polynomial is ``[0]``).

    Returns
    -------
    list or numpy.ndarray
        Exact sympy numbers for exact input, a float array otherwise.

    Raises
    ------
    ValueError, TypeError
        as :func:`as_coeffs` (NaN/inf, empty input, wrong types).

    Examples
    --------
    >>> polysub([1, 2, 3], [1, 1])
    [1, 1, 2]
    """
    cb = _loose(b, "b")
    neg = [-v for v in cb.values] if cb.kind != "float" else -np.asarray(cb.values)
    return polyadd(a, neg, trim=trim)


def root_scale(coeffs: Any) -> float:
    r"""Fujiwara's bound ``R = 2 max_i |a_i / a_0|^{1/i}`` on the moduli of the roots.

    Every root ``z`` of ``a0 p^n + ... + an`` satisfies ``|z| <= R`` (Fujiwara, Tôhoku Math. J.
    10, 1916; his bound halves ``a_n`` in the last term, so this ``R`` is slightly larger, still
    a bound).  Computed with logarithms, so coefficients near the ends of the float range do
    not overflow; the result may be ``inf`` only if the bound itself exceeds the float range.

    Parameters
    ----------
    coeffs : coefficient sequence
        Numeric coefficients, highest power first.

    Returns
    -------
    float
        ``0.0`` for a constant.

    Raises
    ------
    ValueError, TypeError
        as :func:`as_coeffs`; ``TypeError`` for symbolic coefficients.

    Examples
    --------
    >>> root_scale([1, -3, 2])    # roots 1, 2
    6.0
    >>> root_scale([1e-300, 1e300]) == math.inf
    True
    """
    c = as_coeffs(coeffs)
    _require_numeric(c, "root_scale")
    a = [Fraction(x) for x in c.to_fractions()] if c.kind != "symbolic" else []
    if len(a) == 1:
        return 0.0
    best = 0.0
    for i in range(1, len(a)):
        if a[i] == 0:
            continue
        r = abs(a[i] / a[0])
        lg = _log2abs(r)
        v = float(r) ** (1.0 / i) if -1000 < lg < 1000 else 2.0 ** min(lg / i, 1023.0)
        best = max(best, v)
    return 2.0 * best if best < 2.0 ** 1020 else math.inf


def _log2abs(x: Fraction) -> float:
    """log2 |x| of a nonzero Fraction without overflow."""
    num, den = abs(x.numerator), x.denominator
    return (num.bit_length() - den.bit_length()) + math.log2(
        (num / 2 ** num.bit_length()) / (den / 2 ** den.bit_length()))


def taylor_shift(coeffs: Any, h: Any) -> list[Any] | np.ndarray:
    r"""Coefficients (highest first) of :math:`f(p + h)`, by repeated synthetic division.

    The roots of :math:`f(p + h)` are those of ``f`` minus ``h``; so the spectral abscissa
    :math:`\alpha(f) < h` exactly when ``taylor_shift(f, h)`` is Hurwitz.  Horner's scheme
    applied ``n`` times (``O(n^2)``) gives the Taylor coefficients of ``f`` at ``h``.  Exact
    (sympy Rationals) if the coefficients and ``h`` are exact, a float array otherwise.

    Parameters
    ----------
    coeffs : coefficient sequence
        Numeric coefficients, highest power first, nonzero leading one.
    h : int, Fraction, sympy Rational or float
        The shift (finite).

    Returns
    -------
    list of sympy.Rational or numpy.ndarray
        The coefficients of :math:`f(p + h)`, highest power first.

    Raises
    ------
    ValueError
        NaN/inf in ``coeffs`` or ``h``, empty input, zero leading coefficient.
    TypeError
        symbolic coefficients, a non-numeric ``h``.

    Examples
    --------
    >>> taylor_shift([1, 0, 0], 2)        # (p + 2)^2
    [1, 4, 4]
    >>> taylor_shift([1, 3, 2], -1.0).tolist()
    [1.0, 1.0, 0.0]
    """
    c = as_coeffs(coeffs)
    _require_numeric(c, "taylor_shift")
    if isinstance(h, (bool, np.bool_)) or isinstance(h, (str, bytes)) or h is None:
        raise TypeError(f"h: must be a real number (got {type(h).__name__})")
    exact_h = isinstance(h, (int, np.integer, Fraction)) or (
        isinstance(h, sympy.Rational))
    if c.kind == "rational" and exact_h:
        hf = Fraction(int(h.p), int(h.q)) if isinstance(h, sympy.Rational) else Fraction(h)
        out = _taylor_shift_fractions(c.to_fractions(), hf)
        return [sympy.Rational(x.numerator, x.denominator) for x in out]
    if not isinstance(h, numbers.Real):
        raise TypeError(f"h: must be a real number (got {type(h).__name__})")
    hv = float(h)
    if not math.isfinite(hv):
        raise ValueError(f"h: must be finite (got {hv})")
    a = c.to_float().copy()
    n = a.size - 1
    for i in range(n):
        for j in range(1, n - i + 1):
            a[j] += hv * a[j - 1]
    return a


def _taylor_shift_fractions(a: list[Fraction], h: Fraction) -> list[Fraction]:
    """Exact Taylor shift on Fractions (the kernel of :func:`taylor_shift`)."""
    b = list(a)
    n = len(b) - 1
    for i in range(n):
        for j in range(1, n - i + 1):
            b[j] += h * b[j - 1]
    return b
