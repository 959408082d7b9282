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
from rootstab_lib.validation import integer, real_array, real_scalar

__all__ = [
    "DDecomposition",
    "Line",
    "DRegions",
    "BoundaryCurve",
    "DFaces",
    "KPlaneCurve",
    "k_plane_curve",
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

    # ------------------------------------------------------------------ faces
    def frequency_range(self, xlim: Any, ylim: Any) -> tuple[float, float]:
        r"""Frequencies that hold every point of the complex boundary inside a window.

        A root :math:`j\omega` of :math:`F` obeys Cauchy's bounds
        :math:`|a_n|/(|a_n| + \max_{i<n}|a_i|) \le \omega < 1 + \max_{i>0}|a_i|/|a_0|`; the
        coefficients are affine in (x, y), so over the rectangle their moduli are largest at
        a corner and, where they keep one sign, smallest at a corner.  Where :math:`a_0`
        (or :math:`a_n`) changes sign inside the window (an infinity or real-root line crosses
        it) the bound does not exist and the range is widened by ``1e6`` on that side.

        Parameters
        ----------
        xlim, ylim : (float, float)
            The window, ``lo < hi``, finite.

        Returns
        -------
        (float, float)
            ``(omega_lo, omega_hi)`` with ``0 < omega_lo < omega_hi``.

        Raises
        ------
        ValueError
            Non-finite or empty window.
        TypeError
            Non-numeric input.

        Examples
        --------
        >>> dd = DDecomposition([1, 0, 0, 1], [0, 1, 0, 0], [0, 0, 1, 0])
        >>> lo, hi = dd.frequency_range((0.1, 3.0), (0.1, 3.0))
        >>> bool(lo <= 1 / 3 ** 0.5 and 3 ** 0.5 <= hi)        # x = 1/ω², y = ω² in the window
        True
        """
        (x0, x1), (y0, y1) = _window(xlim, "xlim"), _window(ylim, "ylim")
        C = self._coefficients(np.array([x0, x0, x1, x1]), np.array([y0, y1, y0, y1]))
        big = np.max(np.abs(C), axis=0)
        lead, last = C[:, 0], C[:, -1]
        tiny = np.finfo(float).tiny
        if np.all(lead > 0) or np.all(lead < 0):
            hi = 1.0 + float(np.max(big[1:])) / float(np.min(np.abs(lead)))
        else:
            hi = 1e6 * (1.0 + float(np.max(big[1:])) / max(float(big[0]), tiny))
        if np.all(last > 0) or np.all(last < 0):
            lo = float(np.min(np.abs(last))) / (float(np.min(np.abs(last)))
                                                + float(np.max(big[:-1])))
        else:
            lo = 1e-6 * hi / (1.0 + hi * hi) if hi > 0 else 1e-6
        lo = max(lo, 1e-12 * hi)
        return lo, hi

    def _gradient_at(self, x: np.ndarray, y: np.ndarray, s: np.ndarray) -> np.ndarray:
        """∇(x,y) Re s of the root s of F(·; x, y) (implicit function theorem)."""
        c = self._coefficients(x, y)
        n = c.shape[-1] - 1
        powers = np.arange(n - 1, -1, -1)
        dcoef = c[..., :-1] * (powers + 1)
        dF = np.sum(dcoef * s[..., None] ** powers, axis=-1)
        with np.errstate(divide="ignore", invalid="ignore"):
            gx = -(np.polyval(self.px, s) / dF).real
            gy = -(np.polyval(self.py, s) / dF).real
        return np.stack([gx, gy], axis=-1)

    def boundaries(self, xlim: Any, ylim: Any, *, resolution: int = 200,
                   omega: Any = None) -> list[BoundaryCurve]:
        r"""The D-decomposition boundaries inside a window, as curves with their hatching.

        The complex boundary (2) is sampled on each interval between singular frequencies
        (where it may run off to infinity), over :meth:`frequency_range` unless ``omega``
        gives the range, and refined by bisection in ω until consecutive points inside the
        window are less than half a pixel (of a ``resolution``-pixel grid) apart. Straight
        boundaries (real-root line, infinity line, consistent singular lines) are clipped to
        the window. Factors common to the whole family (a power of s: roots fixed at 0;
        leading zeros) are divided out first. Each point carries the **hatch vector**: the
        direction in which a root enters the right half-plane when the point moves off the
        boundary — on the complex boundary and the singular lines
        :math:`\nabla\,\mathrm{Re}\,s` of the root on the axis (implicit-function theorem,
        :meth:`crossing_gradient`), on the real-root line the same for :math:`s = 0`, on the
        infinity line the side where the large root :math:`\approx -a_1/a_0` has a positive
        real part (:math:`a_0a_1 < 0`). A complex crossing moves two roots, the others one.

        Parameters
        ----------
        xlim, ylim : (float, float)
            The window, ``lo < hi``, finite.
        resolution : int
            Pixels per side of the grid that sets the refinement (8 ≤ resolution ≤ 4000).
        omega : (float, float), optional
            The frequency range ``0 < lo < hi`` of the complex boundary (default: automatic).

        Returns
        -------
        list of BoundaryCurve
            The complex boundary first (one curve per interval between singular frequencies),
            then the lines; points outside the window are NaN-separated out.

        Raises
        ------
        ValueError
            Non-finite or empty window, resolution out of range, bad ``omega``; a family
            whose determinant Δ(ω) of (2) vanishes identically (no boundary curve).
        TypeError
            Non-numeric input.

        Examples
        --------
        >>> dd = DDecomposition([1, 0, 0, 1], [0, 1, 0, 0], [0, 0, 1, 0])
        >>> (cb,) = dd.boundaries((0.1, 3.0), (0.1, 3.0), resolution=50)
        >>> cb.kind, cb.roots_crossing
        ('complex', 2)
        >>> i = np.nanargmin(np.abs(cb.x - 1.0))                  # the point (1, 1), ω = 1
        >>> bool(cb.hatch[i, 0] < 0 and cb.hatch[i, 1] < 0)        # hatched towards xy < 1
        True
        """
        xw, yw = _window(xlim, "xlim"), _window(ylim, "ylim")
        red = self._reduced()
        if red is not self:
            return red.boundaries(xw, yw, resolution=resolution, omega=omega)
        if not np.any(self.determinant(np.linspace(0.3, 3.0, 7))):
            raise ValueError("px, py: Delta(omega) vanishes identically (P_x(jω), P_y(jω) "
                             "have proportional real and imaginary parts): the complex "
                             "boundary is not a curve")
        res = integer(resolution, "resolution", minimum=8, maximum=4000)
        if omega is None:
            wlo, whi = self.frequency_range(xw, yw)
        else:
            wlo, whi = _window(omega, "omega")
            if wlo <= 0:
                raise ValueError("omega: frequencies must be > 0")
        px_x, px_y = (xw[1] - xw[0]) / res, (yw[1] - yw[0]) / res
        sing = self._singular_merged()
        cuts = [w for w, _ in sing if wlo < w < whi]
        edges = [wlo, *cuts, whi]
        out: list[BoundaryCurve] = []
        for a, b in zip(edges[:-1], edges[1:], strict=True):
            a1 = a * (1 + 1e-9) if a in cuts else a
            b1 = b * (1 - 1e-9) if b in cuts else b
            w = self._refine(np.geomspace(a1, b1, 1500), xw, yw, px_x, px_y)
            x, y = self.complex_boundary(w)
            inside = _inside(x, y, xw, yw, px_x, px_y)
            if not np.any(inside):
                continue
            with np.errstate(divide="ignore", invalid="ignore"):
                g = self.crossing_gradient(w)
            nan = ~inside
            x, y, g = x.copy(), y.copy(), g.copy()
            x[nan] = y[nan] = np.nan
            g[nan] = np.nan
            out.append(BoundaryCurve("complex", x, y, w, g, 2))
        lines = []
        rr = self.real_root_boundary()
        if rr is not None:
            lines.append(("real", rr, 0.0))
        for ws, ln in sing:
            if ln is not None:
                lines.append(("singular", ln, ws))
        inf = self.infinity_boundary()
        if inf is not None:
            lines.append(("infinity", inf, math.inf))
        for kind, ln, w0 in lines:
            pts = _clip_line(ln, xw, yw, min(px_x, px_y) / 2)
            if pts is None:
                continue
            x, y = pts
            if kind == "infinity":
                a1 = self._coefficients(x, y)[..., 1]
                g = -np.sign(a1)[:, None] * np.array([self.px[0], self.py[0]])[None, :]
                g = np.where(a1[:, None] == 0, np.nan, g)
            else:
                g = self._gradient_at(x, y, np.full(x.shape, 1j * w0))
            out.append(BoundaryCurve(kind, x, y, np.full(x.shape, w0), g,
                                     2 if kind == "singular" else 1))
        return out

    def _singular_merged(self) -> list[tuple[float, Line | None]]:
        """Singular frequencies with multiple roots of Δ merged (numerically they split into
        close pairs), each with its boundary line if (2) is consistent there (else None)."""
        ws = self.singular_frequencies()
        groups: list[list[float]] = []
        for w in ws:
            if groups and w - groups[-1][-1] <= 1e-6 * w:
                groups[-1].append(w)
            else:
                groups.append([w])
        out: list[tuple[float, Line | None]] = []
        for g in groups:
            w = float(np.mean(g))
            R0, I0, Rx, Ix, Ry, Iy = (float(v) for v in self._system(np.array(w)))
            if abs(Rx) + abs(Ry) >= abs(Ix) + abs(Iy):
                a, b, c, (ox, oy, oc) = Rx, Ry, R0, (Ix, Iy, I0)
            else:
                a, b, c, (ox, oy, oc) = Ix, Iy, I0, (Rx, Ry, R0)
            scale = max(abs(a), abs(b), abs(c), abs(ox), abs(oy), abs(oc), 1e-300)
            k = (ox * a + oy * b) / (a * a + b * b) if (a or b) else 0.0
            ok = (a or b) and abs(oc - k * c) <= 1e-6 * scale
            out.append((w, Line(a, b, c) if ok else None))
        return out

    def _reduced(self) -> DDecomposition:
        """The family without the factors common to P0, Px, Py: a power of s (a root fixed
        at 0, never in the RHP) and leading zeros (a lower formal degree); ``self`` if none."""
        M = np.vstack([self.p0, self.px, self.py])
        nz = np.flatnonzero(np.any(M != 0, axis=0))
        lead, trail = int(nz[0]), M.shape[1] - 1 - int(nz[-1])
        if lead == 0 and trail == 0:
            return self
        M = M[:, lead:M.shape[1] - trail]
        return DDecomposition(M[0], M[1], M[2], names=self.names)

    def _refine(self, w: np.ndarray, xw: tuple[float, float], yw: tuple[float, float],
                px_x: float, px_y: float) -> np.ndarray:
        """Bisect in ω until consecutive boundary points near the window are < ½ pixel apart."""
        for _ in range(40):
            x, y = self.complex_boundary(w)
            dx, dy = np.diff(x) / px_x, np.diff(y) / px_y
            long_ = np.hypot(dx, dy) > 0.5
            lo_x, hi_x = np.fmin(x[:-1], x[1:]), np.fmax(x[:-1], x[1:])
            lo_y, hi_y = np.fmin(y[:-1], y[1:]), np.fmax(y[:-1], y[1:])
            near = ((hi_x >= xw[0] - px_x) & (lo_x <= xw[1] + px_x)
                    & (hi_y >= yw[0] - px_y) & (lo_y <= yw[1] + px_y))
            bad = long_ & near & np.isfinite(dx) & np.isfinite(dy)
            if not np.any(bad) or w.size > 400_000:
                break
            mid = np.sqrt(w[:-1][bad] * w[1:][bad])
            w = np.sort(np.concatenate([w, mid]))
        return w

    def faces(self, xs: Any, ys: Any, *, omega: Any = None) -> DFaces:
        r"""The faces of the D-decomposition on the grid ``xs × ys``, one root count each.

        The boundaries (:meth:`boundaries`) are drawn into the grid as walls (every cell that
        holds a boundary point; consecutive points are less than half a cell apart, so a wall
        is an 8-connected chain and separates the 4-connected cells on its two sides).  The
        faces are the 4-connected components of the remaining cells; the RHP count is
        constant on a face (no boundary crosses it), so it is computed **once per face**, at
        the cell farthest from the walls (:meth:`rhp_count`).  Wall cells take the count of
        the nearest face.

        Parameters
        ----------
        xs, ys : array_like of float
            Increasing, equally spaced 1-D grids of the two parameters (at least 4 points).
        omega : (float, float), optional
            The frequency range of the complex boundary (default: automatic).

        Returns
        -------
        DFaces
            ``label`` (face of each cell, 0 on walls), ``count`` (RHP count per cell, from
            its face), ``face_count`` (face → count), ``face_point`` (face → the point where
            it was counted), ``wall``, ``boundaries``.

        Raises
        ------
        ValueError
            Non-1-D, too short, non-increasing or non-finite grids, bad ``omega``, Δ(ω) ≡ 0
            (as :meth:`boundaries`).
        TypeError
            Non-numeric input.

        Examples
        --------
        >>> dd = DDecomposition([1, 0, 0, 1], [0, 1, 0, 0], [0, 0, 1, 0])
        >>> f = dd.faces(np.linspace(0.1, 3, 60), np.linspace(0.1, 3, 60))
        >>> sorted(f.face_count.values())                   # xy < 1 (two RHP roots), xy > 1
        [0, 2]
        >>> int(f.count[-1, -1]), int(f.count[0, 0])
        (0, 2)
        """
        from scipy import ndimage

        xs, ys = _grid(xs, "xs"), _grid(ys, "ys")
        dx, dy = xs[1] - xs[0], ys[1] - ys[0]
        xw = (xs[0] - dx / 2, xs[-1] + dx / 2)
        yw = (ys[0] - dy / 2, ys[-1] + dy / 2)
        res = int(min(4000, 2 * max(xs.size, ys.size)))
        bnd = self.boundaries(xw, yw, resolution=res, omega=omega)
        wall = np.zeros((ys.size, xs.size), dtype=bool)
        for c in bnd:
            ok = np.isfinite(c.x) & np.isfinite(c.y)
            i = np.floor((c.y[ok] - yw[0]) / dy).astype(int)
            j = np.floor((c.x[ok] - xw[0]) / dx).astype(int)
            keep = (i >= 0) & (i < ys.size) & (j >= 0) & (j < xs.size)
            wall[i[keep], j[keep]] = True
        label, nf = ndimage.label(~wall)
        face_count: dict[int, int] = {}
        face_point: dict[int, tuple[float, float]] = {}
        count = np.full(wall.shape, -2, dtype=int)
        if nf:
            # distance to the nearest wall or window edge (the edge padded as a wall)
            dist = ndimage.distance_transform_edt(np.pad(~wall, 1))[1:-1, 1:-1]
            pos = ndimage.maximum_position(dist, label, np.arange(1, nf + 1))
            ii = np.array([p[0] for p in pos])
            jj = np.array([p[1] for p in pos])
            cnt = self.rhp_count(xs[jj], ys[ii])
            lut = np.concatenate([[-2], cnt])
            count = lut[label]
            for k in range(nf):
                face_count[k + 1] = int(cnt[k])
                face_point[k + 1] = (float(xs[jj[k]]), float(ys[ii[k]]))
            if wall.any():
                _, (ni, nj) = ndimage.distance_transform_edt(wall, return_indices=True)
                count = count[ni, nj]
        return DFaces(xs=xs, ys=ys, label=label, count=count, wall=wall,
                      face_count=face_count, face_point=face_point, boundaries=bnd)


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


@dataclass(frozen=True, eq=False)
class BoundaryCurve:
    r"""One boundary of a D-decomposition inside a window (:meth:`DDecomposition.boundaries`).

    Parameters
    ----------
    kind : str
        ``"complex"`` (a pair :math:`\pm j\omega` on the axis, eq. (2)), ``"real"`` (a root
        through 0), ``"singular"`` (a whole line at a singular frequency), ``"infinity"``
        (a root through infinity).
    x, y : numpy.ndarray
        The points (NaN outside the window).
    omega : numpy.ndarray
        The frequency of the axis root at each point (0 on the real-root line, inf on the
        infinity line).
    hatch : numpy.ndarray
        Shape ``(len(x), 2)``: a vector pointing to the side of the boundary on which
        ``roots_crossing`` roots have entered the right half-plane (NaN where undefined).
    roots_crossing : int
        2 for a complex pair, 1 for a real root.

    Examples
    --------
    >>> dd = DDecomposition([1, 1, 0], [0, 0, 1], [0, 1, 0])         # s² + (1 + y)s + x
    >>> [c.kind for c in dd.boundaries((-1, 1), (-2, 1), resolution=20)]
    ['complex', 'real']
    """

    kind: str
    x: np.ndarray
    y: np.ndarray
    omega: np.ndarray
    hatch: np.ndarray
    roots_crossing: int


@dataclass(frozen=True, eq=False)
class DFaces:
    """The faces of a D-decomposition on a grid (:meth:`DDecomposition.faces`).

    Parameters
    ----------
    xs, ys : numpy.ndarray
        The grid.
    label : numpy.ndarray
        Face of each cell (1-based), 0 on wall cells; shape ``(len(ys), len(xs))``.
    count : numpy.ndarray
        Right-half-plane root count of each cell, taken from its face (wall cells: from
        the nearest face; -1 where the degree drops).
    wall : numpy.ndarray
        Cells that hold a boundary point.
    face_count : dict of int to int
        Face → its RHP count (computed once, at ``face_point``).
    face_point : dict of int to (float, float)
        Face → the grid point (farthest from the walls) where its count was computed.
    boundaries : list of BoundaryCurve
        The boundaries that cut the faces.

    Examples
    --------
    >>> dd = DDecomposition([1, 0, 0, 1], [0, 1, 0, 0], [0, 0, 1, 0])
    >>> f = dd.faces(np.linspace(0.1, 3, 40), np.linspace(0.1, 3, 40))
    >>> len(f.face_count), bool(f.stable[-1, -1])
    (2, True)
    """

    xs: np.ndarray
    ys: np.ndarray
    label: np.ndarray
    count: np.ndarray
    wall: np.ndarray
    face_count: dict[int, int]
    face_point: dict[int, tuple[float, float]]
    boundaries: list[BoundaryCurve]

    @property
    def stable(self) -> np.ndarray:
        """Boolean mask of the cells whose face has no RHP root (``count == 0``).

        Examples
        --------
        >>> dd = DDecomposition([1, 0, 0, 1], [0, 1, 0, 0], [0, 0, 1, 0])
        >>> dd.faces(np.linspace(0.1, 3, 40), np.linspace(0.1, 3, 40)).stable.shape
        (40, 40)
        """
        return self.count == 0


@dataclass(frozen=True, eq=False)
class KPlaneCurve:
    r"""The D-curve of a one-parameter family in the complex K-plane (:func:`k_plane_curve`).

    Parameters
    ----------
    omega : numpy.ndarray
        Frequencies ω ≥ 0 of the samples.
    K : numpy.ndarray
        :math:`K(j\omega) = -\Phi(j\omega)/\Psi(j\omega)` (complex; the curve for ω < 0 is
        its mirror image in the real axis).
    crossings : list of (float, float)
        ``(omega, K)`` where the curve meets the real axis: at these real K a root of
        :math:`\Phi + K\Psi` lies at :math:`j\omega` (ω = 0: a real root through 0); roots
        common to Φ and Ψ (on the axis for every K) are left out, as in
        :meth:`rootstab_lib.rootlocus.RootLocus.critical_points`.

    Examples
    --------
    >>> c = k_plane_curve([1, 3, 2, 0], [1, 5], omega=[0.5, 1.0])
    >>> [(round(w, 6), round(k, 6)) for w, k in c.crossings]       # s³ + 3s² + 2s + K(s + 5)
    [(0.0, 0.0), (2.236068, 3.0)]
    """

    omega: np.ndarray
    K: np.ndarray
    crossings: list[tuple[float, float]]


def k_plane_curve(phi: Any, psi: Any, *, omega: Any = None) -> KPlaneCurve:
    r"""One-parameter D-decomposition: the curve :math:`K(j\omega) = -\Phi(j\omega)/\Psi(j\omega)`.

    For :math:`F = \Phi + K\Psi` with real K, a root is on the imaginary axis at
    :math:`j\omega` exactly when :math:`K = -\Phi(j\omega)/\Psi(j\omega)` is real, i.e. where
    the D-curve of the complex K-plane meets the real axis (Neimark 1948).  Those points are
    the positive roots of the polynomial :math:`\mathrm{Im}[\Phi(j\omega)
    \overline{\Psi(j\omega)}]` in ω (and ω = 0 if :math:`\Psi(0) \ne 0`); their K are the
    critical values of eqs. (7) and (9) of Bendrikov & Fonseca Araujo 1971 (:math:`\rho_k`).
    Hatching (Neimark's rule): for ω increasing the side on the left of the curve is the
    side of one more root in the left half-plane, when the leading coefficient of F is
    positive.

    Parameters
    ----------
    phi, psi : array_like of float
        Coefficients of Φ and Ψ (highest power first), Ψ of degree ≤ that of Φ.
    omega : array_like of float, optional
        Frequencies ≥ 0 to sample (default: automatic, geometric from below the smallest to
        above the largest root modulus and crossing frequency, plus the crossings).

    Returns
    -------
    KPlaneCurve
        The samples and the real-axis crossings (sorted by ω).

    Raises
    ------
    ValueError
        Empty or non-finite input, Ψ of higher degree than Φ or zero, negative ω; Φ/Ψ even
        (K(jω) real for every ω).
    TypeError
        Non-numeric input.

    Examples
    --------
    >>> c = k_plane_curve([1, 3, 2, 0], [1, 5])
    >>> [round(k, 6) for w, k in c.crossings if w > 0]        # the stability limit K = 3
    [3.0]
    >>> bool(np.all(np.isfinite(c.K)))
    True
    """
    ph = np.trim_zeros(_vec(phi, "phi"), "f")
    ps = np.trim_zeros(_vec(psi, "psi"), "f")
    if ph.size == 0:
        raise ValueError("phi: must not be the zero polynomial")
    if ps.size == 0:
        raise ValueError("psi: must not be the zero polynomial")
    if ps.size > ph.size:
        raise ValueError("psi: degree exceeds that of phi")

    def jw(c: np.ndarray) -> np.ndarray:             # coefficients in ω of c(jω)
        n = c.size - 1
        return np.array([c[i] * (1j) ** (n - i) for i in range(n + 1)])

    prod = np.polymul(jw(ph), np.conj(jw(ps))).imag
    scale = float(np.max(np.abs(prod))) if prod.size else 0.0
    prod = np.trim_zeros(np.where(np.abs(prod) > 1e-13 * scale, prod, 0.0), "f")
    if prod.size == 0:
        raise ValueError("phi, psi: K(jω) is real for every ω (Φ/Ψ is an even function of "
                         "p); the crossings of the imaginary axis form a continuum")
    cross_w: list[float] = []
    if prod.size > 1:
        r = np.roots(prod)
        cross_w = sorted({float(v.real) for v in r
                          if abs(v.imag) <= 1e-7 * max(1.0, abs(v)) and v.real > 1e-12})
    crossings = []
    for w in [0.0, *cross_w]:
        den = np.polyval(ps, 1j * w)
        num = np.polyval(ph, 1j * w)
        if (abs(den) <= 1e-6 * float(np.polyval(np.abs(ps), w))
                and abs(num) <= 1e-6 * float(np.polyval(np.abs(ph), w))):
            continue                      # a root of Φ and Ψ: common to the whole family
        if abs(den) <= 1e-6 * float(np.polyval(np.abs(ps), w)):
            continue                      # Ψ(jω) = 0 alone: K = ∞, no finite crossing
        crossings.append((w, float((-num / den).real) + 0.0))
    if omega is None:
        mods = np.abs(np.concatenate([np.roots(ph) if ph.size > 1 else [],
                                      np.roots(ps) if ps.size > 1 else [],
                                      cross_w]))
        mods = mods[mods > 0]
        lo = 0.1 * float(mods.min()) if mods.size else 0.1
        hi = 10.0 * float(mods.max()) if mods.size else 10.0
        w = np.unique(np.concatenate([[0.0], np.geomspace(lo, hi, 800), cross_w]))
    else:
        w = np.atleast_1d(real_array(omega, "omega"))
        if w.ndim != 1 or np.any(w < 0):
            raise ValueError("omega: must be a 1-D array of frequencies >= 0")
    with np.errstate(divide="ignore", invalid="ignore"):
        K = -np.polyval(ph, 1j * w) / np.polyval(ps, 1j * w)
    return KPlaneCurve(omega=w, K=K, crossings=crossings)


def _window(lim: Any, name: str) -> tuple[float, float]:
    v = real_array(lim, name, ndim=1)
    if v.size != 2 or not v[0] < v[1]:
        raise ValueError(f"{name}: must be a pair (lo, hi) with lo < hi")
    return float(v[0]), float(v[1])


def _grid(g: Any, name: str) -> np.ndarray:
    v = real_array(g, name, ndim=1)
    if v.size < 4:
        raise ValueError(f"{name}: needs at least 4 points")
    d = np.diff(v)
    if not np.all(d > 0) or not np.allclose(d, d[0], rtol=1e-6, atol=0):
        raise ValueError(f"{name}: must be increasing and equally spaced")
    return v


def _inside(x: np.ndarray, y: np.ndarray, xw: tuple[float, float], yw: tuple[float, float],
            mx: float, my: float) -> np.ndarray:
    with np.errstate(invalid="ignore"):
        return ((x >= xw[0] - mx) & (x <= xw[1] + mx) & (y >= yw[0] - my) & (y <= yw[1] + my))


def _clip_line(ln: Line, xw: tuple[float, float], yw: tuple[float, float],
               step: float) -> tuple[np.ndarray, np.ndarray] | None:
    """Points of the line a x + b y + c = 0 inside the window, ``step`` apart (scaled)."""
    sx, sy = xw[1] - xw[0], yw[1] - yw[0]
    # work in window-normalised coordinates u = (x - x0)/sx, v = (y - y0)/sy
    a, b = ln.a * sx, ln.b * sy
    c = ln.c + ln.a * xw[0] + ln.b * yw[0]
    nrm = math.hypot(a, b)
    a, b, c = a / nrm, b / nrm, c / nrm
    p0 = np.array([-a * c, -b * c])               # the foot of the perpendicular from 0
    d = np.array([-b, a])
    tmin, tmax = -math.inf, math.inf              # slab clipping to [-m, 1 + m]^2
    m = 0.01
    for k in (0, 1):
        if abs(d[k]) > 1e-12:
            t0, t1 = sorted(((-m - p0[k]) / d[k], (1 + m - p0[k]) / d[k]))
            tmin, tmax = max(tmin, t0), min(tmax, t1)
        elif not -m <= p0[k] <= 1 + m:
            return None
    if not tmin < tmax:
        return None
    n = int(min(200_000, max(2, math.ceil((tmax - tmin) / (step / max(sx, sy)) * 2))))
    t = np.linspace(tmin, tmax, n)
    u, v = p0[0] + t * d[0], p0[1] + t * d[1]
    ok = (u >= -0.01) & (u <= 1.01) & (v >= -0.01) & (v <= 1.01)
    if not np.any(ok):
        return None
    return xw[0] + u[ok] * sx, yw[0] + v[ok] * sy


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
