r"""D-decomposition: stability regions in a plane of two parameters.

A characteristic polynomial whose coefficients are **affine** in two real parameters
:math:`(x, y)`,

.. math::  F(s; x, y) = P_0(s) + x\,P_x(s) + y\,P_y(s),                                    (1)

has a number of right-half-plane (RHP) roots that is constant on each connected region of the
plane cut out by the **D-decomposition boundaries** (Neimark, 1948): the points where a root
lies on the imaginary axis or at infinity, i.e.

* the **complex boundary** — a pair :math:`\pm j\omega`, :math:`\omega > 0`:
  :math:`\mathrm{Re}\,F(j\omega) = \mathrm{Im}\,F(j\omega) = 0`, a linear system in
  :math:`(x, y)` for each ω,

  .. math::  \begin{pmatrix} R_x & R_y \\ I_x & I_y \end{pmatrix}
             \begin{pmatrix} x \\ y \end{pmatrix} = -\begin{pmatrix} R_0 \\ I_0\end{pmatrix},
             \qquad P_\bullet(j\omega) = R_\bullet(\omega) + j I_\bullet(\omega),      (2)

  whose solution traces a curve :math:`(x(\omega), y(\omega))`; where the determinant
  :math:`\Delta(\omega) = R_xI_y - R_yI_x` vanishes (a *singular frequency*) the curve
  degenerates and, if (2) is consistent, a whole straight line belongs to the boundary;
* the **real-root boundary** — a root through 0: the straight line :math:`F(0; x, y) = 0`;
* the **infinity boundary** — a root through infinity: the line where the leading coefficient
  vanishes.

Why this is correct: the roots depend continuously on :math:`(x, y)` while the degree is
constant, so the RHP count can change only where a root crosses the imaginary axis (at 0 or
at :math:`\pm j\omega`) or the degree drops; those are exactly the three boundaries.  Which
side of the complex boundary has two more RHP roots follows from the implicit-function
theorem: at a simple root :math:`s = j\omega`, :math:`\nabla_{(x,y)}\,\mathrm{Re}\,s =
-\mathrm{Re}\,[P_x(s), P_y(s)]/F'(s)` (:meth:`DDecomposition.crossing_gradient`) — the classical
hatching rule, computed rather than looked up.  The counts in the regions are then found by a
vectorised root count at sample points (:meth:`DDecomposition.rhp_count`).

For a one-parameter family :math:`\Phi + K\Psi` the set of K in (0, ∞) on which a fixed point
of the plane is stable is :func:`stable_parameter_set` (the root-trajectory method of
:mod:`rootstab_lib.rootlocus`, restricted to K > 0); :func:`hurwitz_scan` is the brute-force
route (a vectorised Routh test on a grid of K), used to cross-check it.

Examples
--------
Vyshnegradsky's diagram: :math:`s^3 + x s^2 + y s + 1` is stable iff :math:`x, y > 0`,
:math:`xy > 1`.

>>> dd = DDecomposition([1, 0, 0, 1], [0, 1, 0, 0], [0, 0, 1, 0])
>>> x, y = dd.complex_boundary([0.5, 1.0, 2.0])
>>> [float(v) for v in x * y]                                  # the hyperbola xy = 1
[1.0, 1.0, 1.0]
>>> dd.real_root_boundary()                                     # F(0) = 1: never zero
>>> int(dd.rhp_count(2.0, 2.0)), int(dd.rhp_count(0.5, 0.5))
(0, 2)
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from rootstab_lib.poly import count_rhp_roots_batch, is_hurwitz_batch
from rootstab_lib.validation import real_array, real_scalar

__all__ = [
    "DDecomposition",
    "Line",
    "DRegions",
    "stable_parameter_set",
    "hurwitz_scan",
]


def _vec(c: Any, name: str) -> np.ndarray:
    return real_array(c, name, ndim=1)


@dataclass(frozen=True)
class Line:
    r"""The straight line :math:`a x + b y + c = 0` of the parameter plane."""

    a: float
    b: float
    c: float

    def y(self, x: Any) -> Any:
        """y on the line at x (``ValueError`` for a vertical line)."""
        if self.b == 0:
            raise ValueError("x: the line is vertical (b = 0)")
        return -(self.a * np.asarray(x, dtype=float) + self.c) / self.b


class DDecomposition:
    r"""D-decomposition of :math:`F(s; x, y) = P_0(s) + xP_x(s) + yP_y(s)` (eq. (1)).

    Parameters
    ----------
    p0, px, py : sequence of float
        Coefficients (highest power first) of :math:`P_0, P_x, P_y`; shorter ones are padded
        with leading zeros.  ``px`` and ``py`` must not be proportional (else the plane is
        really one-dimensional) and not zero.
    names : (str, str)
        Names of the parameters (for messages and plots).

    Raises
    ------
    TypeError
        Non-numeric input.
    ValueError
        Empty input, NaN/inf, a zero polynomial, px ∥ py, or a family whose degree is 0.

    Examples
    --------
    >>> dd = DDecomposition([1, 0, 0, 1], [0, 1, 0, 0], [0, 0, 1, 0], names=("a1", "a2"))
    >>> dd.degree
    3
    >>> dd.singular_frequencies()
    []
    """

    def __init__(self, p0: Sequence[float], px: Sequence[float], py: Sequence[float],
                 *, names: tuple[str, str] = ("x", "y")) -> None:
        a0, ax, ay = _vec(p0, "p0"), _vec(px, "px"), _vec(py, "py")
        n = max(a0.size, ax.size, ay.size)
        pad = [np.concatenate([np.zeros(n - v.size), v]) for v in (a0, ax, ay)]
        self.p0, self.px, self.py = pad
        if not np.any(self.px):
            raise ValueError("px: must not be the zero polynomial")
        if not np.any(self.py):
            raise ValueError("py: must not be the zero polynomial")
        M = np.vstack([self.px, self.py])
        if np.linalg.matrix_rank(M, tol=1e-12 * np.max(np.abs(M))) < 2:
            raise ValueError("py: proportional to px (the family depends on one parameter)")
        if n < 2:
            raise ValueError("p0: the family has degree 0 (no roots)")
        if not isinstance(names, tuple) or len(names) != 2:
            raise TypeError("names: must be a pair of strings")
        self.names = names

    @property
    def degree(self) -> int:
        """Formal degree n (length of the coefficient vectors minus one)."""
        return self.p0.size - 1

    # ------------------------------------------------------------------ evaluation
    def coefficients(self, x: Any, y: Any) -> np.ndarray:
        """Coefficient rows of F at the points (x, y) (broadcast), shape ``(..., n + 1)``."""
        x = np.asarray(x, dtype=float)[..., None]
        y = np.asarray(y, dtype=float)[..., None]
        return self.p0 + x * self.px + y * self.py

    @staticmethod
    def _at_jw(c: np.ndarray, w: np.ndarray) -> np.ndarray:
        return np.polyval(c, 1j * w)

    def _system(self, w: np.ndarray) -> tuple[np.ndarray, ...]:
        P0, Px, Py = (self._at_jw(c, w) for c in (self.p0, self.px, self.py))
        return P0.real, P0.imag, Px.real, Px.imag, Py.real, Py.imag

    def determinant(self, omega: Any) -> np.ndarray:
        r""":math:`\Delta(\omega) = R_xI_y - R_yI_x` of the system (2)."""
        w = np.asarray(omega, dtype=float)
        _, _, Rx, Ix, Ry, Iy = self._system(w)
        return Rx * Iy - Ry * Ix

    def complex_boundary(self, omega: Any) -> tuple[np.ndarray, np.ndarray]:
        r"""Points :math:`(x(\omega), y(\omega))` of the complex boundary (Cramer on (2)).

        NaN where :math:`|\Delta(\omega)|` is below ``1e-12`` of its scale (singular frequency).
        """
        w = _omega(omega)
        R0, I0, Rx, Ix, Ry, Iy = self._system(w)
        det = Rx * Iy - Ry * Ix
        scale = np.abs(Rx * Iy) + np.abs(Ry * Ix) + 1e-300
        ok = np.abs(det) > 1e-12 * scale
        with np.errstate(divide="ignore", invalid="ignore"):
            x = np.where(ok, (-R0 * Iy + Ry * I0) / det, np.nan)
            y = np.where(ok, (-Rx * I0 + R0 * Ix) / det, np.nan)
        return x, y

    def singular_frequencies(self) -> list[float]:
        r"""The ω > 0 at which :math:`\Delta(\omega) = 0` (the boundary (2) degenerates).

        :math:`\Delta(\omega) = \mathrm{Im}[\overline{P_x(j\omega)}P_y(j\omega)]` is an odd
        polynomial in ω; its positive real roots are returned, sorted.
        """
        # Delta(w) = Im(conj(Px(jw)) Py(jw)); build it as a polynomial in w.
        def poly_jw(c: np.ndarray) -> np.ndarray:       # coefficients in w of c(jw)
            n = c.size - 1
            return np.array([c[i] * (1j) ** (n - i) for i in range(n + 1)])

        px, py = poly_jw(self.px), poly_jw(self.py)
        prod = np.polymul(np.conj(px), py).imag            # w real: conj of coefficients
        prod = np.trim_zeros(np.where(np.abs(prod) > 1e-14 * np.max(np.abs(prod) + 1e-300),
                                      prod, 0.0), "f")
        if prod.size <= 1:
            return []
        r = np.roots(prod)
        pos = sorted({float(v.real) for v in r if abs(v.imag) < 1e-9 * max(1, abs(v))
                      and v.real > 1e-12})
        return pos

    def singular_lines(self) -> list[tuple[float, Line]]:
        r"""At each singular frequency where (2) is consistent, the boundary line it contains."""
        out = []
        for w in self.singular_frequencies():
            R0, I0, Rx, Ix, Ry, Iy = (float(v) for v in self._system(np.array(w)))
            # rank-1 system: use the row with the larger norm
            if abs(Rx) + abs(Ry) >= abs(Ix) + abs(Iy):
                a, b, c, other = Rx, Ry, R0, (Ix, Iy, I0)
            else:
                a, b, c, other = Ix, Iy, I0, (Rx, Ry, R0)
            scale = max(abs(a), abs(b), 1e-300)
            # consistent iff the other row is proportional including the constant
            ox, oy, oc = other
            k = (ox * a + oy * b) / (a * a + b * b) if (a or b) else 0.0
            if abs(oc - k * c) <= 1e-9 * max(abs(oc), abs(c), scale):
                out.append((w, Line(a, b, c)))
        return out

    def real_root_boundary(self) -> Line | None:
        """The line F(0; x, y) = 0 (a real root through zero); None if F(0) never vanishes."""
        a, b, c = self.px[-1], self.py[-1], self.p0[-1]
        if a == 0 and b == 0:
            return None
        return Line(float(a), float(b), float(c))

    def infinity_boundary(self) -> Line | None:
        """The line where the leading coefficient vanishes; None if it is a nonzero constant."""
        a, b, c = self.px[0], self.py[0], self.p0[0]
        if a == 0 and b == 0:
            if c == 0:
                raise ValueError("p0: the leading coefficient is identically zero")
            return None
        return Line(float(a), float(b), float(c))

    def crossing_gradient(self, omega: Any) -> np.ndarray:
        r"""Gradient :math:`\nabla_{(x,y)}\mathrm{Re}\,s` of the root :math:`s = j\omega` on the
        complex boundary, shape ``(len(omega), 2)``.

        Moving from the boundary point along this vector sends the pair :math:`\pm j\omega`
        into the right half-plane (two more RHP roots on that side).  From
        :math:`F(s; x, y) = 0`: :math:`\partial s/\partial x = -P_x(s)/F'(s)`.
        """
        w = _omega(omega)
        x, y = self.complex_boundary(w)
        s = 1j * w
        c = self.coefficients(x, y)
        dF = np.array([np.polyval(np.polyder(ci), si) for ci, si in zip(c, s, strict=True)])
        gx = -(np.polyval(self.px, s) / dF).real
        gy = -(np.polyval(self.py, s) / dF).real
        return np.stack([gx, gy], axis=-1)

    def rhp_count(self, x: Any, y: Any) -> np.ndarray:
        """Number of roots with Re s > 0 at the points (x, y), vectorised (batched eigenvalues).

        The float rule of :mod:`rootstab_lib.poly.counts` (certified, exact escalation);
        points where the degree drops (leading coefficient exactly 0) get -1.
        """
        C = self.coefficients(x, y)
        shape = C.shape[:-1]
        return count_rhp_roots_batch(C.reshape(-1, C.shape[-1])).reshape(shape)

    def regions(self, xs: Any, ys: Any) -> DRegions:
        r"""The regions of the D-decomposition on the grid ``xs × ys``.

        Returns a dict with ``count`` (RHP count on the grid, shape ``(len(ys), len(xs))``),
        ``label`` (connected components of constant count, 1-based, 4-connectivity),
        ``region_count`` (label → RHP count) and ``stable`` (count == 0 mask).
        """
        from scipy import ndimage

        xs = np.asarray(xs, dtype=float)
        ys = np.asarray(ys, dtype=float)
        if xs.ndim != 1 or ys.ndim != 1 or xs.size == 0 or ys.size == 0:
            raise ValueError("xs, ys: must be non-empty 1-D arrays")
        X, Y = np.meshgrid(xs, ys)
        cnt = self.rhp_count(X, Y)
        label = np.zeros(cnt.shape, dtype=int)
        region_count: dict[int, int] = {}
        nxt = 1
        for v in np.unique(cnt):
            lab, k = ndimage.label(cnt == v)
            for i in range(1, k + 1):
                label[lab == i] = nxt
                region_count[nxt] = int(v)
                nxt += 1
        return DRegions(count=cnt, label=label, region_count=region_count, stable=cnt == 0)


@dataclass(frozen=True, eq=False)
class DRegions:
    """The regions of a D-decomposition on a grid (:meth:`DDecomposition.regions`).

    Parameters
    ----------
    count : numpy.ndarray
        Number of right-half-plane roots at each grid point, shape ``(len(ys), len(xs))``
        (-1 where the degree drops).
    label : numpy.ndarray
        Connected components of constant ``count`` (1-based, 4-connectivity), same shape.
    region_count : dict of int to int
        Label -> RHP count of that region.
    stable : numpy.ndarray
        Boolean mask ``count == 0``.

    Examples
    --------
    >>> import numpy as np
    >>> r = DRegions(count=np.array([[0, 2]]), label=np.array([[1, 2]]),
    ...              region_count={1: 0, 2: 2}, stable=np.array([[True, False]]))
    >>> r.stable.tolist(), r.region_count[2]
    ([[True, False]], 2)
    """

    count: np.ndarray
    label: np.ndarray
    region_count: dict[int, int]
    stable: np.ndarray


def _omega(omega: Any) -> np.ndarray:
    w = np.atleast_1d(real_array(omega, "omega", nonempty=False))
    if w.ndim != 1 or w.size == 0:
        raise ValueError("omega: must be a non-empty 1-D array")
    if np.any(w <= 0):
        raise ValueError("omega: frequencies must be finite and > 0")
    return w


def hurwitz_scan(phi: Any, psi: Any, K: Any) -> np.ndarray:
    r"""Brute force: is :math:`\Phi + K\Psi` Hurwitz at each K of a grid (vectorised)?

    ``phi`` and ``psi`` may be single coefficient vectors or stacks (rows = points); the result
    has shape ``(points, len(K))``.

    >>> hurwitz_scan([1, 3, 2, 0], [1, 5], [1.0, 2.9, 3.1]).tolist()
    [[True, True, False]]
    """
    phi = np.atleast_2d(real_array(phi, "phi"))
    psi = np.atleast_2d(real_array(psi, "psi"))
    K = real_array(K, "K").ravel()
    if phi.ndim != 2 or psi.ndim != 2:
        raise ValueError("phi: must be a coefficient vector or a 2-D stack of them")
    if phi.shape[1] < psi.shape[1]:
        raise ValueError("psi: degree exceeds that of phi")
    psi = np.concatenate([np.zeros((psi.shape[0], phi.shape[1] - psi.shape[1])), psi], axis=1)
    C = phi[:, None, :] + K[None, :, None] * psi[:, None, :]
    P = C.shape[0] if C.shape[0] > 1 else max(phi.shape[0], psi.shape[0])
    C = np.broadcast_to(C, (P, K.size, phi.shape[1]))
    return is_hurwitz_batch(C.reshape(-1, C.shape[-1]), name="K").reshape(P, K.size)


def stable_parameter_set(phi: Any, psi: Any, *, lower: float = 0,
                         upper: float = math.inf) -> list[tuple[Any, Any]]:
    r"""The open intervals of K in (lower, upper) on which :math:`\Phi + K\Psi` is Hurwitz.

    Uses :meth:`rootstab_lib.rootlocus.RootLocus.stability_intervals` (exact for exact input:
    critical points where a root crosses the imaginary axis split the K-axis; each piece is
    decided by a Routh test) and clips the intervals to (lower, upper).

    >>> stable_parameter_set([1, 3, 2, 0], [1, 5])
    [(0, 3)]
    >>> stable_parameter_set([1, 3, 2, 0], [1, 5], lower=1, upper=2)
    [(1, 2)]
    """
    from rootstab_lib.rootlocus import RootLocus

    for name, v in (("lower", lower), ("upper", upper)):
        if math.isnan(real_scalar(v, name, finite=False)):
            raise ValueError(f"{name}: must not be NaN")
    if not lower < upper:
        raise ValueError(f"lower: must be < upper, got {lower!r} >= {upper!r}")
    out = []
    for iv in RootLocus(phi, psi).stability_intervals():
        lo = iv.lower if iv.lower > lower else lower
        hi = iv.upper if iv.upper < upper else upper
        if lo < hi:
            out.append((_plain(lo), _plain(hi)))
    return out


def _plain(v: Any) -> Any:
    """sympy ±oo → math.inf; other values unchanged."""
    try:
        import sympy as sp

        if v == sp.oo:
            return math.inf
        if v == -sp.oo:
            return -math.inf
        if isinstance(v, sp.Integer):
            return int(v)
    except ImportError:  # pragma: no cover
        pass
    return v
