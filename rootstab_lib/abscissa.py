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
* :func:`minimize_abscissa_by_roots` — the **root-parameterised search** over monic polynomials
  with one or two affine constraints: the free variables are roots, so every candidate's
  abscissa is exact (no clustered root has to be computed); the sharp check of chapter 4;
* :func:`minimize_abscissa` — the **direct numerical minimiser** over coefficients, the naive
  baseline, a *cross-check* and not the method: many random starts of BFGS with a
  weak-Wolfe line search (Lewis & Overton 2013), optionally polished by the derivative-free
  Nelder–Mead simplex.  :math:`\alpha(\theta)` is continuous but not Lipschitz where roots
  coincide, and its minimisers are typically exactly such points, so a local method stalls
  (in chapter 4, some 1e-3 to 1e-2 short of the optimum); a minimiser therefore only gives an
  *upper bound* of the true minimum.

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
    "RootSearchResult",
    "minimize_abscissa_by_roots",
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


# ------------------------------------------------------------- the root-parameterised search


@dataclass(frozen=True)
class RootSearchResult:
    r"""Result of :func:`minimize_abscissa_by_roots`.

    Parameters
    ----------
    abscissa : float
        The exact spectral abscissa of the best candidate (the largest real part of its
        chosen roots and of the roots of its remaining factor, by a closed formula).
    roots : numpy.ndarray
        The n roots of the best candidate (complex; the chosen ones first).
    coeffs : numpy.ndarray
        Its coefficients, highest power first (monic; the constraints hold to rounding).
    structure : int
        The number of complex pairs among its chosen roots.
    by_structure : dict
        The best abscissa found for each structure (number of pairs → abscissa).
    runs : numpy.ndarray
        The exact abscissa reached by each start (``inf`` for a failed run).
    run_structures : numpy.ndarray
        The structure (number of pairs) of each start.

    Examples
    --------
    >>> res = minimize_abscissa_by_roots(3, [[1.0, 0.0, 0.0]], [3.0], n_starts=2)
    >>> res.roots.shape, res.coeffs.shape, sorted(res.by_structure)
    ((3,), (4,), [0, 1])
    """

    abscissa: float
    roots: np.ndarray = field(repr=False)
    coeffs: np.ndarray = field(repr=False)
    structure: int = 0
    by_structure: dict[int, float] = field(repr=False, default_factory=dict)
    runs: np.ndarray = field(repr=False, default_factory=lambda: np.zeros(0))
    run_structures: np.ndarray = field(repr=False, default_factory=lambda: np.zeros(0, int))


def _roots_poly(theta: np.ndarray, k: int, j: int, grad: bool = True
                ) -> tuple[np.ndarray, np.ndarray | None]:
    """P(s) = prod (s^2 - 2 a_i s + a_i^2 + b_i^2) prod (s - r_l) and dP/dtheta (rows)."""
    facs: list[np.ndarray] = []
    dfacs: list[list[tuple[int, np.ndarray]]] = []
    for i in range(k):
        a, b = theta[2 * i], theta[2 * i + 1]
        facs.append(np.array([1.0, -2 * a, a * a + b * b]))
        dfacs.append([(2 * i, np.array([0.0, -2.0, 2 * a])),
                      (2 * i + 1, np.array([0.0, 0.0, 2 * b]))])
    for ell in range(j):
        facs.append(np.array([1.0, -theta[2 * k + ell]]))
        dfacs.append([(2 * k + ell, np.array([0.0, -1.0]))])
    P = np.array([1.0])
    for f in facs:
        P = np.convolve(P, f)
    if not grad:
        return P, None
    dP = np.zeros((theta.size, P.size))
    for i in range(len(facs)):
        R = np.array([1.0])
        for i2, f in enumerate(facs):
            if i2 != i:
                R = np.convolve(R, f)
        for idx, df in dfacs[i]:
            v = np.convolve(R, df)
            dP[idx, P.size - v.size:] = v
    return P, dP


def _remaining_factor(P: np.ndarray, dP: np.ndarray | None, A: np.ndarray, r: np.ndarray
                      ) -> tuple[np.ndarray, np.ndarray | None]:
    """The monic Q of degree m with A·coeffs(PQ)[1:] = r (and dQ/dtheta): an m×m linear system.

    coeffs(PQ) = sum_i Q_i shift_i(P) is linear in Q's coefficients; the system matrix
    L = A·[shift_1(P) … shift_m(P)] (rows without the leading coefficient).
    """
    m, n = A.shape
    npp = P.size
    # A @ shift_i(P)[1:] for i = 0..m: shift_i puts P at positions i .. i + npp - 1
    cols = [A[:, i - 1:i - 1 + npp] @ P if i else A[:, :npp - 1] @ P[1:] for i in range(m + 1)]
    L = np.column_stack(cols[1:])
    q = np.linalg.solve(L, r - cols[0])
    if dP is None:
        return q, None
    Qv = np.concatenate([[1.0], q])
    # d/dθ of A·coeffs(P Q)[1:] at fixed Q: sum_i Q_i A shift_i(dP)[1:]
    G = dP[:, 1:] @ A[:, :npp - 1].T
    for i in range(1, m + 1):
        G = G + Qv[i] * (dP @ A[:, i - 1:i - 1 + npp].T)
    dq = -np.linalg.solve(L, G.T)
    return q, dq


def _batch_abscissa(TH: np.ndarray, k: int, j: int, A: np.ndarray, r: np.ndarray
                    ) -> np.ndarray:
    """Exact abscissa of the candidates of many root sets (rows of TH) at once (inf where the
    linear system for the remaining factor is singular)."""
    N = TH.shape[0]
    P = np.ones((N, 1))
    for i in range(k):
        a, b = TH[:, 2 * i], TH[:, 2 * i + 1]
        f = np.stack([np.ones(N), -2 * a, a * a + b * b], axis=1)
        P = np.stack([sum(P[:, c - d] * f[:, d] for d in range(3) if 0 <= c - d < P.shape[1])
                      for c in range(P.shape[1] + 2)], axis=1)
    for ell in range(j):
        rr = TH[:, 2 * k + ell]
        P = np.concatenate([P, np.zeros((N, 1))], axis=1) - np.concatenate(
            [np.zeros((N, 1)), P * rr[:, None]], axis=1)
    m = A.shape[0]
    npp = P.shape[1]
    cols = [P[:, 1:] @ A[:, :npp - 1].T] + [P @ A[:, i - 1:i - 1 + npp].T
                                              for i in range(1, m + 1)]
    rhs = r[None, :] - cols[0]
    out = TH[:, 0:2 * k:2].max(axis=1, initial=-np.inf)
    if j:
        out = np.maximum(out, TH[:, 2 * k:].max(axis=1))
    with np.errstate(all="ignore"):
        if m == 1:
            q0 = rhs[:, 0] / cols[1][:, 0]
            ok = np.isfinite(q0)
            out = np.maximum(out, -q0)
        else:
            L11, L21, L12, L22 = cols[1][:, 0], cols[1][:, 1], cols[2][:, 0], cols[2][:, 1]
            det = L11 * L22 - L12 * L21
            q1 = (rhs[:, 0] * L22 - L12 * rhs[:, 1]) / det
            q0 = (L11 * rhs[:, 1] - L21 * rhs[:, 0]) / det
            disc = q1 * q1 / 4 - q0
            re = -q1 / 2 + np.sqrt(np.maximum(disc, 0.0))
            ok = np.isfinite(re) & (np.abs(det) > 1e-300)
            out = np.maximum(out, re)
    return np.where(ok, out, np.inf)


def _factor_roots(q: np.ndarray) -> np.ndarray:
    """Roots of the monic s^m + q[0] s^{m-1} + … (m <= 2) by the closed formula."""
    if q.size == 0:
        return np.zeros(0, complex)
    if q.size == 1:
        return np.array([complex(-q[0])])
    h = -q[0] / 2
    disc = h * h - q[1]
    if disc >= 0:
        w = math.sqrt(disc)
        # the larger-magnitude root first (no cancellation), the other by Vieta
        r1 = h + math.copysign(w, h) if h != 0 else w
        r2 = q[1] / r1 if r1 != 0 else -r1
        return np.array([complex(r1), complex(r2)])
    w = math.sqrt(-disc)
    return np.array([complex(h, w), complex(h, -w)])


def _chosen_roots(theta: np.ndarray, k: int, j: int) -> np.ndarray:
    pairs = [complex(theta[2 * i], abs(theta[2 * i + 1])) for i in range(k)]
    return np.array([*pairs, *(w.conjugate() for w in pairs),
                     *(complex(v) for v in theta[2 * k:2 * k + j])], dtype=complex)


def minimize_abscissa_by_roots(
    degree: int,
    A: Any,
    rhs: Any,
    *,
    n_starts: int = 6,
    seed: int = 0,
    scale: float = 1.0,
    structures: Sequence[int] | None = None,
    maxiter: int = 200,
    draws: int = 512,
) -> RootSearchResult:
    r"""Minimise the spectral abscissa over monic polynomials with m ≤ 2 affine constraints,
    **parameterised by their roots**.

    The family is that of :meth:`AffinePolynomialFamily.from_constraints`: monic
    :math:`F(s) = s^n + c_{n-1}s^{n-1} + \dots + c_0` with :math:`A c = r` (the links (6) of
    Koryukin & Voevoda 2014: n = 9, m = 2).  The search chooses :math:`n - m` roots freely —
    k complex pairs :math:`a_i \pm ib_i` and :math:`n - m - 2k` real roots :math:`r_\ell`
    (the *structure* k) — so that :math:`F = P\,Q` with :math:`P = \prod(s^2 - 2a_is + a_i^2 +
    b_i^2)\prod(s - r_\ell)` known, and the m constraints, linear in the coefficients of the
    monic factor Q of degree m, fix Q uniquely (an m×m linear system).  For each structure
    and start it solves, by SLSQP with exact gradients, the smooth epigraph problem

    .. math::

        \min\ \sigma\quad\text{s.t.}\quad \sigma - a_i \ge 0,\ \ \sigma - r_\ell \ge 0,\ \
        Q(s + \sigma)\ \text{Hurwitz:}\ 2\sigma + q_1 \ge 0,\ \sigma^2 + q_1\sigma + q_0 \ge 0

    (for m = 1: :math:`\sigma + q_0 \ge 0`; a monic quadratic or linear factor has its roots in
    :math:`\operatorname{Re} s \le \sigma` iff the coefficients of :math:`Q(s + \sigma)` are
    non-negative).

    Why it is correct and sharp: every candidate is a member of the family (the constraints
    hold by construction) whose roots are *known* — the chosen ones and the roots of Q by the
    quadratic formula — so its abscissa is exact (to the rounding of the m solved
    coefficients, not the :math:`\varepsilon^{1/m}` of a computed m-fold root); the best value
    is an upper bound of the family's minimum that no rounding can push below it.
    Conversely every member F of the family is a candidate: pick any :math:`n - m` of its
    roots closed under conjugation (leaving out a pair, two real roots, or one real root when
    m = 1), and Q is the rest — so the starts cover every **root structure** k = 0 … ⌊(n−m)/2⌋,
    and in each, spread-out starts and *clustered* ones (all chosen roots near one point, where
    multiple-root optima lie).  The search is local per start, so the result is the best of
    the starts, an upper bound: a check, not a proof.

    Parameters
    ----------
    degree : int
        n, the degree (n ≥ m + 1).
    A : array_like of float
        Constraint matrix, shape ``(m, n)`` with m = 1 or 2, columns for
        :math:`(c_{n-1}, \dots, c_0)`.
    rhs : array_like of float
        r, m entries.
    n_starts : int, default 6
        Starts per structure (half spread out, half clustered), ≥ 1.
    seed : int, default 0
        Seed of the random starts (deterministic).
    scale : float, default 1.0
        The size of the roots the starts are drawn at (> 0).
    structures : sequence of int, optional
        The numbers k of complex pairs to search (default: all).
    maxiter : int, default 200
        SLSQP iterations per start.
    draws : int, default 512
        Random root sets drawn per start (16 times more if none is stable); the one with
        the smallest exact abscissa starts SLSQP.

    Returns
    -------
    RootSearchResult
        The best candidate (exact abscissa, roots, coefficients, structure), the best value
        per structure and every run's value.

    Raises
    ------
    TypeError
        Non-numeric ``A``, ``rhs``, ``scale`` or a non-integer count.
    ValueError
        ``degree`` not an integer ≥ m + 1; ``A`` not of shape (m, n) with m in {1, 2} or with
        non-finite entries; ``rhs`` of the wrong length; ``scale`` not positive;
        ``structures`` out of range; counts out of range.

    Examples
    --------
    Monic cubics with :math:`c_2 = 3` (roots summing to −3) have abscissa ≥ −1, reached by a
    triple root at −1 or by −1 and −1 ± iy:

    >>> res = minimize_abscissa_by_roots(3, [[1.0, 0.0, 0.0]], [3.0], n_starts=2, seed=0)
    >>> round(res.abscissa, 9)
    -1.0
    >>> bool(abs(res.coeffs[1] - 3.0) < 1e-12)
    True
    """
    from scipy.optimize import minimize

    n = integer(degree, "degree", minimum=2, maximum=64)
    Am = real_array(A, "A", ndim=2)
    if Am.shape[0] not in (1, 2) or Am.shape[1] != n:
        raise ValueError(f"A: must have shape (m, {n}) with m = 1 or 2 constraints "
                         f"(got {Am.shape})")
    m = Am.shape[0]
    r = real_array(rhs, "rhs", ndim=1)
    if r.shape != (m,):
        raise ValueError(f"rhs: must have {m} entries (one per row of A), got {r.size}")
    n_starts = integer(n_starts, "n_starts", minimum=1, maximum=10_000)
    seed = integer(seed, "seed", minimum=0)
    maxiter = integer(maxiter, "maxiter", minimum=1, maximum=100_000)
    draws = integer(draws, "draws", minimum=1, maximum=100_000)
    scale = positive(scale, "scale")
    n_free = n - m
    kmax = n_free // 2
    if structures is None:
        ks = list(range(kmax + 1))
    else:
        if isinstance(structures, (str, bytes)) or not hasattr(structures, "__iter__"):
            raise TypeError("structures: must be a sequence of integers")
        ks = [integer(k, "structures", minimum=0, maximum=kmax) for k in structures]
        if not ks:
            raise ValueError("structures: must not be empty")
    rng = np.random.default_rng(seed)
    bound = 50.0 * scale

    best: tuple[float, np.ndarray, np.ndarray, int] = (math.inf, np.zeros(0), np.zeros(0), 0)
    by_structure: dict[int, float] = {}
    runs: list[float] = []
    run_k: list[int] = []
    for k in ks:
        j = n_free - 2 * k
        p = 2 * k + j
        def draw(clustered: bool, count: int, k: int = k, j: int = j, p: int = p
                 ) -> np.ndarray:
            # real parts log-uniform over three decades below the scale (an optimum close to
            # the imaginary axis needs starts there), imaginary parts around the scale
            if not clustered:
                re = -scale * 10.0 ** rng.uniform(-3.0, 0.3, size=(count, k + j))
                im = scale * np.abs(rng.normal(1.0, 0.7, size=(count, k)))
            else:                     # all chosen roots near one point
                c_re = -scale * 10.0 ** rng.uniform(-3.0, 0.3, size=(count, 1))
                c_im = scale * np.abs(rng.normal(1.0, 0.7, size=(count, 1)))
                re = c_re * (1 + 0.1 * rng.normal(size=(count, k + j)))
                im = c_im * (1 + 0.1 * rng.normal(size=(count, k)))
            th = np.empty((count, p))
            th[:, 0:2 * k:2], th[:, 1:2 * k:2], th[:, 2 * k:] = re[:, :k], im, re[:, k:]
            return th

        cache: dict[bytes, tuple[np.ndarray, np.ndarray]] = {}

        def qparts(x: np.ndarray, k: int = k, j: int = j, p: int = p,
                   cache: dict[bytes, tuple[np.ndarray, np.ndarray]] = cache
                   ) -> tuple[np.ndarray, np.ndarray]:
            key = x.tobytes()
            if key not in cache:
                cache.clear()
                P, dP = _roots_poly(x[:p], k, j)
                q, dq = _remaining_factor(P, dP, Am, r)
                cache[key] = (q, dq)
            return cache[key]

        def cons(x: np.ndarray, k: int = k, j: int = j, p: int = p) -> np.ndarray:
            q, _ = qparts(x)
            s = x[p]
            c = [s - x[2 * i] for i in range(k)] + [s - x[2 * k + ell] for ell in range(j)]
            c += [2 * s + q[0], s * s + q[0] * s + q[1]] if m == 2 else [s + q[0]]
            return np.array(c)

        def cjac(x: np.ndarray, k: int = k, j: int = j, p: int = p) -> np.ndarray:
            q, dq = qparts(x)
            s = x[p]
            rows = []
            for idx in [2 * i for i in range(k)] + [2 * k + ell for ell in range(j)]:
                e = np.zeros(p + 1)
                e[idx], e[p] = -1.0, 1.0
                rows.append(e)
            if m == 2:
                rows.append(np.concatenate([dq[0], [2.0]]))
                rows.append(np.concatenate([dq[0] * s + dq[1], [2 * s + q[0]]]))
            else:
                rows.append(np.concatenate([dq[0], [1.0]]))
            return np.array(rows)

        def value(th: np.ndarray, k: int = k, j: int = j
                  ) -> tuple[float, np.ndarray, np.ndarray]:
            P, _ = _roots_poly(th, k, j, grad=False)
            q, _ = _remaining_factor(P, None, Am, r)
            roots = np.concatenate([_chosen_roots(th, k, j), _factor_roots(q)])
            return float(roots.real.max()), roots, np.convolve(P, np.concatenate([[1.0], q]))

        e_p = np.zeros(p + 1)
        e_p[p] = 1.0
        bounds = [(-bound, bound)] * p + [(None, None)]
        kbest = math.inf
        for s_i in range(n_starts):
            # each start is the best of `draws` random root sets (exact abscissa): SLSQP then
            # begins in the stable region where there is one and is not drawn to the
            # imaginary axis, where the links can degenerate (a spurious stationary point)
            TH = draw(s_i % 2 == 1, draws)
            vals = _batch_abscissa(TH, k, j, Am, r)
            if not np.any(vals < 0):          # none stable: draw more (near t -> 1/3)
                TH = np.concatenate([TH, draw(s_i % 2 == 1, 15 * draws)])
                vals = np.concatenate([vals, _batch_abscissa(TH[draws:], k, j, Am, r)])
            th0 = TH[int(np.argmin(vals))]
            try:
                v0, _, _ = value(th0)
                res = minimize(lambda x, p=p: x[p], np.concatenate([th0, [v0]]),
                               jac=lambda x, e_p=e_p: e_p, method="SLSQP", bounds=bounds,
                               constraints=[{"type": "ineq", "fun": cons, "jac": cjac}],
                               options={"maxiter": maxiter, "ftol": 1e-16})
                v, roots, F = value(res.x[:p])
            except (np.linalg.LinAlgError, ValueError, FloatingPointError):
                v, roots, F = math.inf, np.zeros(0), np.zeros(0)
            if not math.isfinite(v):
                v = math.inf
            runs.append(v)
            run_k.append(k)
            kbest = min(kbest, v)
            if v < best[0]:
                best = (v, roots, F, k)
        by_structure[k] = kbest
    if not math.isfinite(best[0]):
        raise ArithmeticError("A, rhs: no start gave a member of the family (singular "
                              "constraints for every choice of roots)")
    return RootSearchResult(best[0], best[1], best[2], best[3], by_structure, np.array(runs),
                            np.array(run_k))
