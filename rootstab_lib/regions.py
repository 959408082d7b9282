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
    r"""The straight line :math:`a x + b y + c = 0` of the parameter plane.

    Parameters
    ----------
    a, b, c : float
        The coefficients of the line (not both ``a`` and ``b`` zero).

    Examples
    --------
    >>> dd = DDecomposition([1, 1, 0], [0, 0, 1], [0, 1, 0])     # s^2 + (1 + y) s + x
    >>> dd.real_root_boundary()                                  # F(0) = x = 0
    Line(a=1.0, b=0.0, c=0.0)
    """

    a: float
    b: float
    c: float

    def y(self, x: Any) -> Any:
        """The ordinate of the line at abscissa ``x``: :math:`y = -(a x + c)/b`.

        Parameters
        ----------
        x : float or array_like of float
            Abscissae (finite).

        Returns
        -------
        numpy.ndarray
            ``y`` values, the shape of ``x`` (a 0-d array for a scalar).

        Raises
        ------
        ValueError
            A vertical line (``b = 0``); NaN/inf ``x``.
        TypeError
            Non-numeric ``x``.

        Examples
        --------
        >>> Line(1.0, 2.0, 3.0).y([1.0, -3.0]).tolist()
        [-2.0, 0.0]
        """
        xv = real_array(x, "x", nonempty=False)
        if self.b == 0:
            raise ValueError("x: the line is vertical (b = 0)")
        return -(self.a * xv + self.c) / self.b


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
        """Formal degree n (length of the coefficient vectors minus one).

        Examples
        --------
        >>> DDecomposition([1, 0, 0, 1], [0, 1, 0, 0], [0, 0, 1, 0]).degree
        3
        """
        return self.p0.size - 1

    # ------------------------------------------------------------------ evaluation
    def coefficients(self, x: Any, y: Any) -> np.ndarray:
        """Coefficient rows of :math:`F = P_0 + xP_x + yP_y` (eq. (1)) at the points (x, y).

        Parameters
        ----------
        x, y : float or array_like of float
            Parameter values (finite), broadcast against each other.

        Returns
        -------
        numpy.ndarray
            Shape ``broadcast(x, y).shape + (n + 1,)``, highest power first.

        Raises
        ------
        ValueError
            NaN/inf entries, shapes that do not broadcast.
        TypeError
            Non-numeric input.

        Examples
        --------
        >>> DDecomposition([1, 0, 0, 1], [0, 1, 0, 0], [0, 0, 1, 0]).coefficients(2.0, 3.0)
        array([1., 2., 3., 1.])
        """
        x = real_array(x, "x", nonempty=False)
        y = real_array(y, "y", nonempty=False)
        return self._coefficients(x, y)

    def _coefficients(self, x: Any, y: Any) -> np.ndarray:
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
        r"""The determinant :math:`\Delta(\omega) = R_xI_y - R_yI_x` of the system (2).

        Parameters
        ----------
        omega : float or array_like of float
            Frequencies (finite; any sign, Δ is odd in ω).

        Returns
        -------
        numpy.ndarray
            Δ at each ω, the shape of ``omega``.

        Raises
        ------
        ValueError
            NaN/inf entries.
        TypeError
            Non-numeric input.

        Examples
        --------
        >>> DDecomposition([1, 0, 0, 1], [0, 1, 0, 0], [0, 0, 1, 0]).determinant([1.0, 2.0])
        array([-1., -8.])
        """
        w = real_array(omega, "omega", nonempty=False)
        _, _, Rx, Ix, Ry, Iy = self._system(w)
        return Rx * Iy - Ry * Ix

    def complex_boundary(self, omega: Any) -> tuple[np.ndarray, np.ndarray]:
        r"""Points :math:`(x(\omega), y(\omega))` of the complex boundary (Cramer on (2)).

        Parameters
        ----------
        omega : float or array_like of float
            Frequencies ω > 0 (finite, 1-D or scalar).

        Returns
        -------
        x, y : numpy.ndarray
            The boundary points; NaN where :math:`|\Delta(\omega)|` is below ``1e-12`` of its
            scale (a singular frequency).

        Raises
        ------
        ValueError
            Empty, non-finite or non-positive ``omega``, or not 1-D.
        TypeError
            Non-numeric input.

        Examples
        --------
        >>> x, y = DDecomposition([1, 0, 0, 1], [0, 1, 0, 0], [0, 0, 1, 0]).complex_boundary(2.0)
        >>> x.tolist(), y.tolist()                        # x = 1/ω², y = ω² (Vyshnegradsky)
        ([0.25], [4.0])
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

        Returns
        -------
        list of float
            The singular frequencies, ascending (``[]`` if Δ has no positive root).

        Examples
        --------
        >>> dd = DDecomposition([1, 1, 1, 1], [0, 0, 1, 0], [0, 0, 0, 1])  # x s + y
        >>> dd.singular_frequencies()
        []
        >>> DDecomposition([1, 0, 2, 0, 1], [0, 0, 1, 0, 0], [0, 0, 0, 0, 1]).singular_frequencies()
        []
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
        r"""At each singular frequency where (2) is consistent, the boundary line it contains.

        Where :math:`\Delta(\omega) = 0` the two equations (2) have rank one; if they are
        consistent, every point of the line ``R_x x + R_y y + R_0 = 0`` puts the roots
        :math:`\pm j\omega` on the axis, so the whole line belongs to the boundary.

        Returns
        -------
        list of (float, Line)
            ``(omega, line)`` pairs, by ω.

        Examples
        --------
        >>> DDecomposition([1, 0, 0, 1], [0, 1, 0, 0], [0, 0, 1, 0]).singular_lines()
        []
        """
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
        """The real-root boundary: the line F(0; x, y) = 0 (a root through s = 0).

        Returns
        -------
        Line or None
            ``None`` if F(0) does not depend on (x, y) (F(0) is then the constant last
            coefficient of ``p0``: never zero, or zero everywhere).

        Examples
        --------
        >>> DDecomposition([1, 1, 0], [0, 0, 1], [0, 1, 0]).real_root_boundary()
        Line(a=1.0, b=0.0, c=0.0)
        """
        a, b, c = self.px[-1], self.py[-1], self.p0[-1]
        if a == 0 and b == 0:
            return None
        return Line(float(a), float(b), float(c))

    def infinity_boundary(self) -> Line | None:
        """The infinity boundary: the line where the leading coefficient vanishes.

        Returns
        -------
        Line or None
            ``None`` if the leading coefficient is a nonzero constant.

        Raises
        ------
        ValueError
            The leading coefficient is identically zero.

        Examples
        --------
        >>> DDecomposition([0, 1, 1], [1, 0, 0], [0, 0, 1]).infinity_boundary()   # x s^2 + ...
        Line(a=1.0, b=0.0, c=0.0)
        """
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

        Parameters
        ----------
        omega : float or array_like of float
            Frequencies ω > 0 of boundary points (finite, 1-D or scalar).

        Returns
        -------
        numpy.ndarray
            Shape ``(len(omega), 2)``; NaN rows at singular frequencies.

        Raises
        ------
        ValueError
            Empty, non-finite or non-positive ``omega``.
        TypeError
            Non-numeric input.

        Examples
        --------
        >>> g = DDecomposition([1, 0, 0, 1], [0, 1, 0, 0], [0, 0, 1, 0]).crossing_gradient(1.0)
        >>> bool(g[0, 0] < 0 and g[0, 1] < 0)     # decreasing x, y leaves the stable side xy > 1
        True
        """
        w = _omega(omega)
        x, y = self.complex_boundary(w)
        s = 1j * w
        c = self._coefficients(x, y)
        dF = np.array([np.polyval(np.polyder(ci), si) for ci, si in zip(c, s, strict=True)])
        gx = -(np.polyval(self.px, s) / dF).real
        gy = -(np.polyval(self.py, s) / dF).real
        return np.stack([gx, gy], axis=-1)

    def rhp_count(self, x: Any, y: Any) -> np.ndarray:
        """Number of roots with Re s > 0 at the points (x, y), vectorised (batched eigenvalues).

        The float rule of :mod:`rootstab_lib.poly.counts` (certified, exact escalation);
        points where the degree drops (leading coefficient exactly 0) get -1.

        Parameters
        ----------
        x, y : float or array_like of float
            Parameter values (finite), broadcast against each other.

        Returns
        -------
        numpy.ndarray of int
            The counts, shape ``broadcast(x, y).shape``.

        Raises
        ------
        ValueError
            NaN/inf entries.
        TypeError
            Non-numeric input.

        Examples
        --------
        >>> dd = DDecomposition([1, 0, 0, 1], [0, 1, 0, 0], [0, 0, 1, 0])
        >>> dd.rhp_count([2.0, 0.5], [2.0, 0.5]).tolist()
        [0, 2]
        """
        C = self.coefficients(x, y)
        shape = C.shape[:-1]
        return count_rhp_roots_batch(C.reshape(-1, C.shape[-1])).reshape(shape)

    def regions(self, xs: Any, ys: Any) -> DRegions:
        r"""The regions of the D-decomposition on the grid ``xs × ys``.

        The grid points are labelled by the connected components (4-connectivity) of constant
        RHP count; since the count is constant on each region of the D-decomposition and
        changes across its boundaries, the components approximate the regions (cells cut by a
        boundary may be misassigned).

        Parameters
        ----------
        xs, ys : array_like of float
            Non-empty 1-D grids of the two parameters (finite).

        Returns
        -------
        DRegions
            ``count`` (RHP count, shape ``(len(ys), len(xs))``), ``label``, ``region_count``
            (label → RHP count) and ``stable`` (``count == 0`` mask).

        Raises
        ------
        ValueError
            Empty, non-1-D or non-finite grids.
        TypeError
            Non-numeric input.

        Examples
        --------
        >>> dd = DDecomposition([1, 0, 0, 1], [0, 1, 0, 0], [0, 0, 1, 0])
        >>> reg = dd.regions([0.25, 2.0], [0.25, 2.0])
        >>> reg.stable.tolist(), sorted(set(reg.region_count.values()))
        ([[False, False], [False, True]], [0, 2])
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
    r"""Brute force: whether :math:`\Phi + K\Psi` is Hurwitz at each K of a grid (vectorised).

    ``phi`` and ``psi`` may be single coefficient vectors or stacks (rows = points); every
    polynomial is decided by the one float rule of :func:`rootstab_lib.poly.is_hurwitz_batch`
    (scale invariant; undecided rows escalate to exact arithmetic).  A cross-check of
    :func:`stable_parameter_set`.

    Parameters
    ----------
    phi : array_like of float
        Coefficients of Φ (highest first), or a 2-D stack of them.
    psi : array_like of float
        Coefficients of Ψ (degree <= that of Φ; left-padded), or a 2-D stack.
    K : array_like of float
        The grid of K values (finite).

    Returns
    -------
    numpy.ndarray of bool
        Shape ``(points, len(K))``; False where the degree drops (zero leading coefficient).

    Raises
    ------
    ValueError
        Empty or non-finite input, ``psi`` of higher degree than ``phi``, arrays of more
        than two dimensions.
    TypeError
        Non-numeric input.

    Examples
    --------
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
    decided by a Routh test) and clips the intervals to (lower, upper).  The ends are the
    critical values of eqs. (7) and (9) of Bendrikov & Fonseca Araujo 1971.

    Parameters
    ----------
    phi, psi : coefficient sequences
        Φ and Ψ, highest power first (exact input gives exact interval ends).
    lower, upper : float
        The K-range considered (``lower < upper``; ±inf allowed, NaN not).

    Returns
    -------
    list of (number, number)
        The open intervals, ascending; ends are ints, sympy algebraic numbers or floats,
        ``math.inf`` for an unbounded end.

    Raises
    ------
    ValueError
        NaN bounds, ``lower >= upper``; invalid coefficients (as :class:`RootLocus`).
    TypeError
        Non-numeric input.

    Examples
    --------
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
