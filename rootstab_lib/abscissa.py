r"""Spectral abscissa of polynomials and of affinely constrained polynomial families.

The **spectral abscissa** of a polynomial is the largest real part of its roots,
:math:`\alpha(p) = \max\{\operatorname{Re}\lambda : p(\lambda) = 0\}`; :math:`-\alpha` is
the *degree of stability* (степень устойчивости) of Koryukin & Voevoda 2014.  Minimising
:math:`\alpha` over a family of polynomials is the problem of chapter 4.

This module is generic:

* :func:`abscissa` — one polynomial, in double precision (through
  :func:`rootstab_lib.poly.spectral_abscissa`) or to any precision with mpmath (needed
  at multiple roots: a root of multiplicity m of a double-precision polynomial is only
  determined to about :math:`\varepsilon^{1/m}`);
* many polynomials at once: :func:`rootstab_lib.poly.spectral_abscissa_batch`; the shift
  :math:`p(s + h)` (:math:`\alpha(p) < h` iff it is Hurwitz):
  :func:`rootstab_lib.poly.taylor_shift`;
* :class:`AffinePolynomialFamily` — polynomials whose coefficients are affine in parameters
  :math:`\theta` (a closed loop with the controller parameters as :math:`\theta`), or monic
  polynomials with affine constraints :math:`A c = r` on the coefficients (the links (6) of
  Koryukin & Voevoda 2014), parametrised by the null space of A;
* :func:`minimize_abscissa` — the **direct numerical minimiser**, a *cross-check* and not the
  method: many random starts of BFGS with a weak-Wolfe line search (Lewis & Overton 2013),
  optionally polished by the derivative-free Nelder–Mead simplex.  :math:`\alpha(\theta)`
  is continuous but not Lipschitz where roots coincide, and its minimisers are typically
  exactly such points, so a local method can stall; a minimiser therefore only gives an
  *upper bound* of the true minimum.  Its use in the book is to show that nothing it finds
  beats the algebraic optimum.

Examples
--------
>>> abscissa([1, 3, 2])          # (s+1)(s+2)
-1.0
>>> x = abscissa([1, 4, 6, 4, 1], dps=40)   # (s+1)^4: 40/4 = 10 correct digits
>>> abs(float(x) + 1) < 1e-9
True
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from rootstab_lib import poly as _poly
from rootstab_lib.validation import instance, integer, positive, real_array

__all__ = [
    "abscissa",
    "AffinePolynomialFamily",
    "MinimizationResult",
    "abscissa_and_gradient",
    "minimize_abscissa",
]


def _float_coeffs(coeffs: Any, name: str) -> np.ndarray:
    arr = real_array(coeffs, name, ndim=1)
    if arr[0] == 0:
        raise ValueError(f"{name}: leading coefficient must be nonzero")
    if arr.size < 2:
        raise ValueError(f"{name}: a constant has no roots (degree must be >= 1)")
    return arr


def abscissa(coeffs: Sequence[Any], *, dps: int | None = None) -> Any:
    r"""Spectral abscissa :math:`\max \operatorname{Re}\lambda` of ``coeffs`` (highest first).

    Parameters
    ----------
    coeffs : sequence of numbers
        Polynomial coefficients, highest power first (degree ≥ 1, nonzero leading one).
    dps : int, optional
        If given, the roots are computed by ``mpmath.polyroots`` with ``dps`` decimal digits
        (and extra working precision) and an ``mpmath.mpf`` is returned.  The coefficients are
        taken as exact (their float values, or exact if given as strings / mpf / Fraction).
        Use it at multiple roots: with ``dps`` digits a root of multiplicity m is
        resolved to about ``dps/m`` digits.  mpmath's Durand–Kerner iteration is tried first;
        if it does not converge (it stalls at multiple roots) the eigenvalues of the
        companion matrix are computed in the same precision.

    Returns
    -------
    float or mpmath.mpf

    Raises
    ------
    TypeError
        If ``coeffs`` is not a sequence of numbers.
    ValueError
        If ``coeffs`` is empty or ``dps`` is not an integer >= 15.

    Notes
    -----
    The double-precision route is :func:`rootstab_lib.poly.spectral_abscissa`
    (eigenvalues of the companion matrix: backward stable, so the computed roots are exact
    for a polynomial within a few ulps of the given one; at an m-fold root this moves the
    root by :math:`O(\varepsilon^{1/m})`).

    Examples
    --------
    >>> round(abscissa([1, 2, 5]), 12)   # -1 ± 2j
    -1.0
    """
    if dps is None:
        arr = _float_coeffs(coeffs, "coeffs")
        return float(_poly.spectral_abscissa(arr.tolist()))
    import mpmath as mp

    if not isinstance(dps, int) or isinstance(dps, bool) or dps < 15:
        raise ValueError("dps: must be an integer >= 15")
    if isinstance(coeffs, (str, bytes)) or coeffs is None:
        raise TypeError("coeffs: must be a sequence of numbers")
    vals = list(coeffs)
    if not vals:
        raise ValueError("coeffs: must not be empty")
    with mp.workdps(dps + 20):
        vals = [mp.mpf(v) if isinstance(v, str) else v for v in vals]
        roots = _poly.mp_roots(vals, dps=dps + 20)
        res = max(mp.re(r) for r in roots)
    with mp.workdps(dps):
        return +res


@dataclass(frozen=True)
class AffinePolynomialFamily:
    r"""Polynomials :math:`c(\theta) = c_0 + B\theta` (coefficient vectors, highest first).

    Parameters
    ----------
    offset : array (n+1,)
        :math:`c_0`; its first entry is the (fixed, nonzero) leading coefficient.
    basis : array (n+1, k)
        :math:`B`; its first row must be zero (the leading coefficient does not vary).
    names : sequence of str, optional
        Names of the k parameters.

    Raises
    ------
    ValueError
        If ``basis`` has the wrong shape, non-finite entries or a nonzero first row, or
        ``names`` has the wrong length.

    Examples
    --------
    >>> fam = AffinePolynomialFamily([1, 0, 0], [[0], [1], [0]] , names=("c1",))
    >>> fam.coeffs([2.0]).tolist(), fam.abscissa([2.0])
    ([1.0, 2.0, 0.0], 0.0)
    """

    offset: np.ndarray
    basis: np.ndarray
    names: tuple[str, ...] = ()

    def __init__(self, offset: Any, basis: Any, names: Sequence[str] = ()) -> None:
        off = _float_coeffs(offset, "offset")
        B = real_array(basis, "basis", finite=False)
        if B.ndim != 2 or B.shape[0] != off.size:
            raise ValueError(f"basis: must have shape ({off.size}, k), got {B.shape}")
        if not np.all(np.isfinite(B)):
            raise ValueError("basis: entries must be finite")
        if np.any(B[0] != 0):
            raise ValueError("basis: first row must be zero (fixed leading coefficient)")
        names = tuple(names) if names else tuple(f"theta{i}" for i in range(B.shape[1]))
        if len(names) != B.shape[1]:
            raise ValueError(f"names: need {B.shape[1]} names, got {len(names)}")
        object.__setattr__(self, "offset", off)
        object.__setattr__(self, "basis", B)
        object.__setattr__(self, "names", names)

    @property
    def n_params(self) -> int:
        """Number k of parameters θ (columns of the basis).

        Examples
        --------
        >>> AffinePolynomialFamily.from_constraints(3, [[1.0, 0.0, 0.0]], [3.0]).n_params
        2
        """
        return self.basis.shape[1]

    @property
    def degree(self) -> int:
        """Degree n of the polynomials (the leading coefficient is fixed and nonzero).

        Examples
        --------
        >>> AffinePolynomialFamily([1, 0, 1], [[0], [1], [0]]).degree
        2
        """
        return self.offset.size - 1

    def _theta(self, theta: Any) -> np.ndarray:
        th = real_array(theta, "theta", finite=False)
        if th.shape[-1:] != (self.n_params,):
            raise ValueError(f"theta: last dimension must be {self.n_params}, got {th.shape}")
        if not np.all(np.isfinite(th)):
            raise ValueError("theta: must be finite")
        return th

    def coeffs(self, theta: Any) -> np.ndarray:
        r"""The coefficient vector :math:`c(\theta) = c_0 + B\theta`, highest power first.

        Parameters
        ----------
        theta : array_like of float
            Parameters, shape ``(k,)`` or a stack ``(..., k)`` (finite).

        Returns
        -------
        numpy.ndarray
            Shape ``theta.shape[:-1] + (n + 1,)``.

        Raises
        ------
        ValueError
            Wrong last dimension, NaN/inf.
        TypeError
            Non-numeric ``theta``.

        Examples
        --------
        >>> fam = AffinePolynomialFamily([1, 0, 1], [[0], [1], [0]])    # s^2 + θ s + 1
        >>> fam.coeffs([[1.0], [2.0]]).tolist()
        [[1.0, 1.0, 1.0], [1.0, 2.0, 1.0]]
        """
        th = self._theta(theta)
        return self.offset + th @ self.basis.T

    def abscissa(self, theta: Any) -> Any:
        r"""Spectral abscissa :math:`\alpha(c(\theta))`, vectorised over a stack of θ.

        Computed by :func:`rootstab_lib.poly.spectral_abscissa_batch` (batched companion
        eigenvalues); minus the degree of stability of Koryukin & Voevoda 2014.

        Parameters
        ----------
        theta : array_like of float
            Parameters, shape ``(k,)`` or a stack ``(..., k)`` (finite).

        Returns
        -------
        float or numpy.ndarray
            A float for one θ, an array of shape ``theta.shape[:-1]`` for a stack.

        Raises
        ------
        ValueError
            Wrong last dimension, NaN/inf.
        TypeError
            Non-numeric ``theta``.

        Examples
        --------
        >>> fam = AffinePolynomialFamily([1, 0, 1], [[0], [1], [0]])    # s^2 + θ s + 1
        >>> fam.abscissa([1.0]), fam.abscissa([[0.0], [4.0]]).round(6).tolist()
        (-0.5, [0.0, -0.267949])
        """
        c = self.coeffs(theta)
        if c.ndim == 1:
            return float(_poly.spectral_abscissa_batch(c[None, :])[0])
        return _poly.spectral_abscissa_batch(c.reshape(-1, c.shape[-1])).reshape(c.shape[:-1])

    @classmethod
    def from_constraints(cls, degree: int, A: Any, rhs: Any) -> AffinePolynomialFamily:
        r"""Monic polynomials :math:`s^n + c_{n-1}s^{n-1} + \dots + c_0` with :math:`A c = r`.

        ``A`` has one row per constraint and n columns for :math:`(c_{n-1}, \dots, c_0)`
        (coefficient order, highest first, without the leading 1).  The family is
        parametrised by :math:`c = c^* + N\theta` with a least-squares particular solution
        :math:`c^*` and an orthonormal null-space basis N of A (SVD), so
        :math:`\theta \in \mathbb R^{n-\operatorname{rank}A}` covers the constraint set
        exactly once.  These are the linear links between the coefficients of eq. (6) of
        Koryukin & Voevoda 2014.

        Parameters
        ----------
        degree : int
            n >= 1.
        A : array_like of float
            Constraint matrix, shape ``(constraints, n)``.
        rhs : array_like of float
            Right-hand side r, one entry per constraint.

        Returns
        -------
        AffinePolynomialFamily
            With ``k = n - rank A`` parameters and leading coefficient 1.

        Raises
        ------
        ValueError
            ``degree`` not an integer >= 1, shapes that do not match, NaN/inf, inconsistent
            constraints.

        Examples
        --------
        >>> fam = AffinePolynomialFamily.from_constraints(2, [[1.0, 0.0]], [3.0])  # c1 = 3
        >>> fam.n_params, fam.coeffs([0.5])[:2].round(12).tolist()
        (1, [1.0, 3.0])
        """
        if isinstance(degree, bool) or not isinstance(degree, int | np.integer) or degree < 1:
            raise ValueError("degree: must be an integer >= 1")
        Am = np.atleast_2d(np.asarray(A, dtype=float))
        r = np.atleast_1d(np.asarray(rhs, dtype=float))
        if Am.shape[1] != degree:
            raise ValueError(f"A: must have {degree} columns, got {Am.shape[1]}")
        if r.shape != (Am.shape[0],):
            raise ValueError(f"rhs: must have {Am.shape[0]} entries, got {r.shape}")
        if not (np.all(np.isfinite(Am)) and np.all(np.isfinite(r))):
            raise ValueError("A, rhs: must be finite")
        c_star, *_ = np.linalg.lstsq(Am, r, rcond=None)
        if not np.allclose(Am @ c_star, r, rtol=1e-10, atol=1e-12):
            raise ValueError("A, rhs: the constraints are inconsistent")
        _, sv, Vt = np.linalg.svd(Am)
        rank = int(np.sum(sv > 1e-12 * max(1.0, sv.max(initial=0.0))))
        N = Vt[rank:].T
        offset = np.concatenate([[1.0], c_star])
        basis = np.vstack([np.zeros((1, N.shape[1])), N])
        return cls(offset, basis)


@dataclass(frozen=True)
class MinimizationResult:
    """Result of :func:`minimize_abscissa`.

    Parameters
    ----------
    theta : numpy.ndarray
        The best point found.
    abscissa : float
        Its (double-precision) spectral abscissa — an upper bound of the minimum.
    runs : numpy.ndarray
        The final abscissa of each start (in start order, refinements appended).
    evaluations : int
        Total number of objective evaluations.
    coeffs : numpy.ndarray
        The polynomial :math:`c(\theta)` at the best point.

    Examples
    --------
    >>> fam = AffinePolynomialFamily([1, 0, 1], [[0], [1], [0]])   # s^2 + θ s + 1
    >>> res = minimize_abscissa(fam, n_starts=2, seed=0)
    >>> res.runs.shape, res.coeffs.shape, res.evaluations > 0
    ((2,), (3,), True)
    """

    theta: np.ndarray
    abscissa: float
    runs: np.ndarray = field(repr=False)
    evaluations: int = 0
    coeffs: np.ndarray = field(repr=False, default_factory=lambda: np.zeros(0))


def abscissa_and_gradient(family: AffinePolynomialFamily, theta: Any
                          ) -> tuple[float, np.ndarray]:
    r""":math:`\alpha(c(\theta))` and its gradient where the rightmost root is simple.

    For a simple root λ of :math:`p = \sum_k c_k s^{n-k}`, implicit differentiation of
    :math:`p(\lambda) = 0` gives :math:`\partial\lambda/\partial c_k = -\lambda^{n-k}/p'(\lambda)`;
    a conjugate pair gives the same real part, so :math:`\nabla_\theta\alpha =
    \operatorname{Re}(\partial\lambda/\partial c)\,B`.  At a multiple rightmost root
    (:math:`p'(\lambda) = 0`) α is not differentiable; the gradient returned is then NaN.

    Parameters
    ----------
    family : AffinePolynomialFamily
        The family :math:`c(\theta)`.
    theta : array_like of float
        One parameter vector, shape ``(k,)`` (finite).

    Returns
    -------
    alpha : float
        The spectral abscissa (double precision, from ``numpy.roots``).
    grad : numpy.ndarray
        Shape ``(k,)``; NaN where the rightmost root is multiple.

    Raises
    ------
    TypeError
        ``family`` not an :class:`AffinePolynomialFamily`; non-numeric ``theta``.
    ValueError
        Wrong shape or NaN/inf ``theta``.

    Examples
    --------
    >>> fam = AffinePolynomialFamily([1, 0, 1], [[0], [1], [0]])   # s^2 + θ s + 1
    >>> f, g = abscissa_and_gradient(fam, [1.0])                    # α = -θ/2 for θ < 2
    >>> round(f, 12), round(float(g[0]), 12)
    (-0.5, -0.5)
    """
    if not isinstance(family, AffinePolynomialFamily):
        raise TypeError(f"family: must be an AffinePolynomialFamily, got {type(family).__name__}")
    th = family._theta(theta)
    c = family.offset + family.basis @ th
    roots = np.roots(c)
    lam = roots[np.argmax(roots.real)]
    n = family.degree
    dp = np.polyval(np.polyder(c), lam)
    with np.errstate(all="ignore"):
        g = -(lam ** np.arange(n, -1, -1)) / dp
        grad = g.real @ family.basis
    if not np.all(np.isfinite(grad)):
        grad = np.full(family.n_params, np.nan)
    return float(lam.real), grad


def _bfgs_weak_wolfe(fg: Callable[[np.ndarray], tuple[float, np.ndarray]], x: np.ndarray,
                     maxiter: int) -> tuple[np.ndarray, float, int]:
    """BFGS with the weak-Wolfe bisection line search of Lewis & Overton (2013).

    On non-smooth functions (like the spectral abscissa) BFGS with this line search is known
    to converge to non-smooth local minimisers in practice (Lewis & Overton 2013; the HIFOO
    controller-design code of Burke, Henrion, Lewis & Overton 2006 rests on it), whereas a
    strong-Wolfe line search fails near the kinks.  Stops when the line search fails (at a
    kink it cannot resolve), on a tiny step, or after ``maxiter`` iterations.
    """
    k = x.size
    f, g = fg(x)
    nev = 1
    if not (math.isfinite(f) and np.all(np.isfinite(g))):
        return x, f, nev
    H = np.eye(k)
    for _ in range(maxiter):
        d = -H @ g
        gd = float(g @ d)
        if gd >= 0:
            H = np.eye(k)
            d = -g
            gd = float(g @ d)
        if gd == 0:
            break
        lo, hi, step = 0.0, math.inf, 1.0
        ok = False
        for _ in range(60):
            f1, g1 = fg(x + step * d)
            nev += 1
            if not math.isfinite(f1) or f1 > f + 1e-4 * step * gd:
                hi = step
            elif not np.all(np.isfinite(g1)) or float(g1 @ d) < 0.9 * gd:
                lo = step
            else:
                ok = True
                break
            step = (lo + hi) / 2 if hi < math.inf else 2 * lo
        if not ok:
            break
        s_ = step * d
        y = g1 - g
        sy = float(s_ @ y)
        if sy > 0:
            rho = 1.0 / sy
            V = np.eye(k) - rho * np.outer(s_, y)
            H = V @ H @ V.T + rho * np.outer(s_, s_)
        x, f, g = x + s_, f1, g1
        if np.linalg.norm(s_) < 1e-13 * (1 + np.linalg.norm(x)):
            break
    return x, f, nev


def minimize_abscissa(
    family: AffinePolynomialFamily,
    *,
    n_starts: int = 8,
    seed: int = 0,
    center: Sequence[float] | None = None,
    scale: Sequence[float] | float = 1.0,
    spread: float = 1.0,
    method: str = "bfgs",
    maxiter: int = 1000,
    polish: bool = False,
    starts: Any = None,
    refine: int = 0,
    refine_spread: float = 0.05,
) -> MinimizationResult:
    r"""Direct minimisation of :math:`\alpha(c(\theta))` from many starts — a numerical **check**.

    Works in scaled coordinates :math:`\theta = \theta_c + \mathrm{diag}(s)\,u`; the starts
    are :math:`u \sim \mathcal N(0, \text{spread}^2 I)` (seeded, reproducible), or the given
    ``starts`` (θ values).  ``method="bfgs"``: BFGS with a weak-Wolfe line search on
    :func:`abscissa_and_gradient` (Lewis & Overton 2013 — the workhorse of non-smooth
    spectral-abscissa minimisation), then, if ``polish``, a derivative-free Nelder–Mead run
    from its result; ``method="nelder-mead"``: Nelder–Mead only (derivative-free, adaptive
    coefficients, restarted twice from its result).

    Why only a check: the objective is non-smooth (not even Lipschitz where roots coincide —
    exactly where its minimisers lie) and non-convex; a local method may stop at a
    non-optimal point, so the result is an *upper bound* of :math:`\min\alpha`.  The
    algebraic solution of chapter 4 is the method; this function tests that the minimiser
    finds nothing better.

    Parameters
    ----------
    family : AffinePolynomialFamily
    n_starts, seed : int
        Number of random starts and the random seed (ignored if ``starts`` is given).
    center, scale : array-like, optional
        :math:`\theta_c` (default 0) and the scale vector s (or a scalar).
    spread : float
        Standard deviation of the random starts in u units.
    method : {"bfgs", "nelder-mead"}
    maxiter : int
        Iterations per BFGS run (Nelder–Mead: 3·maxiter evaluations per run).
    polish : bool
        Follow each BFGS run by Nelder–Mead (slower; off by default).
    starts : array (m, k), optional
        Explicit starting points θ.
    refine, refine_spread : int, float
        After all starts, ``refine`` more runs from the best point perturbed by
        :math:`\mathcal N(0, \text{refine\_spread}^2)` in u units, each from the best point so
        far (BFGS stalls at kinks; a perturbed restart moves it off them).  Their results
        are appended to ``runs``.

    Returns
    -------
    MinimizationResult
        The best point, its abscissa, each run's result and the number of evaluations.

    Raises
    ------
    TypeError
        ``family`` not an :class:`AffinePolynomialFamily`.
    ValueError
        Unknown ``method``, negative or non-integer counts, non-finite or non-positive
        ``center``/``scale``/``spread``, ``starts`` of the wrong shape.

    Examples
    --------
    >>> fam = AffinePolynomialFamily([1, 0, 1], [[0], [1], [0]])   # s^2 + θ s + 1
    >>> res = minimize_abscissa(fam, n_starts=3, seed=1)
    >>> round(res.abscissa, 3), round(float(res.theta[0]), 2)      # double root at -1
    (-1.0, 2.0)
    """
    from scipy.optimize import minimize

    instance(family, AffinePolynomialFamily, "family")
    if method not in ("bfgs", "nelder-mead"):
        raise ValueError(f"method: must be 'bfgs' or 'nelder-mead', got {method!r}")
    k = family.n_params
    # every argument is checked before the first optimisation; the counts are bounded so
    # that the search terminates in reasonable time
    n_starts = integer(n_starts, "n_starts", minimum=0, maximum=100_000)
    maxiter = integer(maxiter, "maxiter", minimum=0, maximum=1_000_000)
    seed = integer(seed, "seed", minimum=0)
    refine = integer(refine, "refine", minimum=0, maximum=100_000)
    refine_spread = positive(refine_spread, "refine_spread")
    th_c = np.zeros(k) if center is None else real_array(center, "center")
    sc = np.broadcast_to(real_array(scale, "scale"), (k,)).copy()
    if th_c.shape != (k,):
        raise ValueError(f"center: must be {k} finite numbers")
    if np.any(sc <= 0):
        raise ValueError("scale: must be positive and finite")
    spread = positive(spread, "spread")
    if starts is None:
        if n_starts < 1:
            raise ValueError("n_starts: must be >= 1")
        rng = np.random.default_rng(seed)
        U0 = rng.normal(0.0, spread, size=(n_starts, k))
    else:
        S0 = np.atleast_2d(real_array(starts, "starts"))
        if S0.ndim != 2 or S0.shape[1] != k:
            raise ValueError(f"starts: must be finite with {k} columns")
        U0 = (S0 - th_c) / sc
    nev = 0

    def f(u: np.ndarray) -> float:
        nonlocal nev
        nev += 1
        c = family.offset + family.basis @ (th_c + sc * u)
        if not np.all(np.isfinite(c)):
            return math.inf
        return float(_poly.spectral_abscissa_batch(c[None, :])[0])

    def fg(u: np.ndarray) -> tuple[float, np.ndarray]:
        th = th_c + sc * u
        if not np.all(np.isfinite(th)):
            return math.inf, np.full(k, np.nan)
        val, grad = abscissa_and_gradient(family, th)
        return val, grad * sc

    nm_opts = {"maxfev": 3 * maxiter, "xatol": 1e-10, "fatol": 1e-12, "adaptive": k >= 5}
    best_u, best_f = U0[0], math.inf
    runs = []
    rng_r = np.random.default_rng(seed + 1)
    n0 = len(U0)
    queue = list(U0)
    i = 0
    while i < n0 + refine:
        if i < n0:
            u0 = queue[i]
        else:
            u0 = best_u + rng_r.normal(0.0, refine_spread, size=k)
        i += 1
        if method == "bfgs":
            u, fu, n_used = _bfgs_weak_wolfe(fg, u0.copy(), maxiter)
            nev += n_used
            if polish and math.isfinite(fu):
                r = minimize(f, u, method="Nelder-Mead", options=nm_opts)
                if r.fun <= fu:
                    u, fu = r.x, float(r.fun)
        else:
            u, fu = u0, f(u0)
            for _ in range(3):
                r = minimize(f, u, method="Nelder-Mead", options=nm_opts)
                if r.fun <= fu:
                    u, fu = r.x, float(r.fun)
        runs.append(fu)
        if fu < best_f:
            best_u, best_f = u, fu
    theta = th_c + sc * best_u
    return MinimizationResult(theta, best_f, np.array(runs), nev, family.coeffs(theta))
