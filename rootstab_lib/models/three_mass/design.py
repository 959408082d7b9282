"""The maximum stability degree of a three-mass plant (Koryukin & Voevoda 2014, Theorem 2 and
formulas (5)), its numerical check and its dependence on t.
"""

from __future__ import annotations

import functools
import math
from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from rootstab_lib.models.three_mass.oval import NormalisedOptimum, check_t, optimal_normalised
from rootstab_lib.models.three_mass.plant import ThreeMassPlant, recover_controller
from rootstab_lib.validation import complex_array, instance, integer, real_array

__all__ = [
    "OptimumCurve",
    "optimum_curve",
    "cluster_spread",
    "cluster_radius",
    "MaxStabilityResult",
    "max_stability_degree",
    "controller_scales",
    "direct_minimisation",
    "abscissa_curve",
    "links_constraints",
    "root_search",
    "RoundedController",
    "rounded_controller",
    "closed_loop_poles",
]



@dataclass(frozen=True)
class MaxStabilityResult:
    """The maximum stability degree of a three-mass plant with a 3/3 controller.

    Parameters
    ----------
    plant : ThreeMassPlant
        The plant.
    t, case : float, int
        :math:`t = b/a^2`; the case of Theorem 2 (1: all roots on one vertical, 2: the ninth
        root strictly to the left).
    abscissa : float
        The optimal spectral abscissa :math:`x\\sqrt a` (s units; the degree of stability is
        its negative).
    poles : ndarray (9,)
        The closed-loop poles :math:`\\sqrt a\\,(x\\pm iy)` (4 times each) and :math:`\\sqrt a z`.
    controller_num, controller_den : ndarray
        :math:`(b_3, b_2, b_1, b_0)` and :math:`(1, c_2, c_1, c_0)`, highest power first.
    closed_loop : ndarray (10,)
        :math:`f(s) = F(s/\\sqrt a)\\,a^{9/2}` = ``[1, K8, ..., K0]``.
    normalised : NormalisedOptimum
        The optimum in S = s/√a (X, q, x, y, z, F).

    Examples
    --------
    >>> r = max_stability_degree([1, 1, 1], [1, 1, 1])
    >>> r.case, round(r.t, 4)
    (2, 0.24)
    """

    plant: ThreeMassPlant
    t: float
    case: int
    abscissa: float
    poles: np.ndarray = field(repr=False)
    controller_num: np.ndarray = field(repr=False)
    controller_den: np.ndarray = field(repr=False)
    closed_loop: np.ndarray = field(repr=False)
    normalised: NormalisedOptimum = field(repr=False)

    @property
    def sqrt_a(self) -> float:
        """:math:`\\sqrt a`, the scale of the normalisation S = s/√a."""
        return math.sqrt(self.plant.a)

    @property
    def controller_zeros(self) -> np.ndarray:
        """The zeros of the controller, :math:`N_c(s) = 0` (complex, by ``numpy.roots``).

        The optimal controllers are often **non-minimum-phase** (a zero in Re s > 0; for the
        paper's plant a complex pair with real part +0.033) — neither the paper nor its
        example says so.  The zeros of a cubic with simple roots are well conditioned, so
        double precision suffices here (unlike the closed-loop quadruple pair).
        """
        return np.roots(self.controller_num)

    @property
    def controller_poles(self) -> np.ndarray:
        """The poles of the controller, :math:`D_c(s) = 0` (complex)."""
        return np.roots(self.controller_den)


def max_stability_degree(masses: Sequence[float], stiffnesses: Sequence[float]
                         ) -> MaxStabilityResult:
    """The paper's procedure, automated for any masses and stiffnesses (both cases).

    1. plant parameters p, a, b, t (items 2–3 of the paper's example);
    2. the normalised optimum (:func:`optimal_normalised`: items 4.1–4.14, or (15) in case 1);
    3. :math:`K_m = C_m a^{(9-m)/2}` (item 4.19) and the controller by (5) (item 4.20).

    Parameters
    ----------
    masses, stiffnesses : sequence of 3 positive numbers
        :math:`m_1, m_2, m_3`, :math:`k_1, k_2, k_3` (mass 1 nearest the base).

    Returns
    -------
    MaxStabilityResult
        Abscissa, poles, controller and closed loop.

    Raises
    ------
    TypeError, ValueError
        For masses or stiffnesses that are not 3 finite positive numbers.

    Notes
    -----
    ``abscissa`` is the **ideal** optimum, :math:`\\sqrt a\\,x` from the normalised point of the
    oval (to ~1e-15 relative for t ≤ 0.3; the double-precision route of
    :func:`optimal_normalised` loses digits as t → 1/3, ~1e-11 in S units just below
    t = 1/3 − 1e-3, where a 60-digit route takes over).  The returned **float controller**
    does not achieve it exactly: rounding its coefficients to double precision (a relative
    ε ≈ 1e-16) splits the quadruple pair, and eight clustered roots move like
    :math:`\\varepsilon^{1/4}` (a 4-fold root), so the closed loop of the plant and the
    returned controller has a slightly **worse** exact abscissa — typically by a few
    hundredths of a percent, up to ~2 % near t = 1/3 (the worst case; at t = 0.331,
    −0.02968 instead of −0.03025).  :func:`rounded_controller` computes what a controller
    rounded to any number of digits achieves (closed-loop roots at 40 digits).

    Examples
    --------
    >>> r = max_stability_degree([1, 2, 1], [3, 1, 1])
    >>> r.case in (1, 2), r.poles.shape
    (True, (9,))
    >>> bool(np.allclose(r.plant.closed_loop(r.controller_num, r.controller_den),
    ...                  r.closed_loop, rtol=1e-12, atol=1e-12))
    True
    """
    plant = ThreeMassPlant(masses, stiffnesses)
    opt = optimal_normalised(plant.t)
    a = plant.a
    ra = math.sqrt(a)
    scale = ra ** np.arange(10)  # C_m * a^{(9-m)/2}, coefficient list highest power first
    f = opt.F * scale
    f[0] = 1.0
    num, den = recover_controller(plant, f)
    pair = ra * complex(opt.x, opt.y)
    poles = np.array([pair, pair.conjugate()] * 4 + [complex(ra * opt.z)])
    return MaxStabilityResult(plant, plant.t, opt.case, ra * opt.x, poles, num, den, f, opt)


def controller_scales(plant: ThreeMassPlant) -> np.ndarray:
    r"""Natural sizes of :math:`(b_3, b_2, b_1, b_0, c_2, c_1, c_0)` for this plant.

    Roots scale like :math:`\sqrt a`, so :math:`K_m \sim a^{(9-m)/2}`; by (5)
    :math:`c_2 \sim a^{1/2}, c_1 \sim a, c_0 \sim a^{3/2}` and
    :math:`b_j \sim a^{(9-j)/2}/N_{ob}` … scaled down by :math:`a^{3/2}` (the :math:`s^3`
    of :math:`D_c`), i.e. :math:`b_3 \sim a^{3}/N_{ob}, \dots, b_0 \sim a^{9/2}/N_{ob}`.
    Used only to put the random starts of the direct minimiser on the right scale.

    Parameters
    ----------
    plant : ThreeMassPlant
        The plant.

    Returns
    -------
    ndarray, shape (7,)
        Positive sizes of the 7 parameters.

    Raises
    ------
    AttributeError
        Never for a ThreeMassPlant.

    Examples
    --------
    >>> controller_scales(ThreeMassPlant([1, 1, 1], [1, 1, 1])).round(1).tolist()[-3:]
    [2.2, 5.0, 11.2]
    """
    instance(plant, ThreeMassPlant, "plant")
    a, N = plant.a, plant.gain
    return np.array([a**3 / N, a**3.5 / N, a**4 / N, a**4.5 / N, a**0.5, a, a**1.5])


def direct_minimisation(plant: ThreeMassPlant, *, n_starts: int = 8, seed: int = 0,
                        spread: float = 0.3, refine: int = 4, **kw: Any) -> Any:
    """Minimise the closed-loop spectral abscissa directly over the 7 controller parameters.

    A numerical **check** of :func:`max_stability_degree`, not the method
    (:func:`rootstab_lib.abscissa.minimize_abscissa`: many seeded random starts around the
    zero controller on the scale of :func:`controller_scales`, non-smooth BFGS, then
    ``refine`` restarts from perturbations of the best point).  The result's ``abscissa`` is
    an upper bound of the true minimum.

    Parameters
    ----------
    plant : ThreeMassPlant
        The plant.
    n_starts, seed, spread, refine : int, int, float, int
        Passed to :func:`rootstab_lib.abscissa.minimize_abscissa`.
    **kw
        Further options of the minimiser (e.g. ``maxiter``).

    Returns
    -------
    MinimizeResult
        The minimiser's result (``abscissa``, ``coeffs``, ``runs``).

    Raises
    ------
    TypeError
        If ``plant`` is not a ThreeMassPlant.

    Examples
    --------
    >>> pl = ThreeMassPlant([1, 1, 1], [1, 1, 1])
    >>> res = direct_minimisation(pl, n_starts=2, seed=0)
    >>> bool(res.abscissa > max_stability_degree([1, 1, 1], [1, 1, 1]).abscissa - 1e-3)
    True
    """
    from rootstab_lib.abscissa import minimize_abscissa

    instance(plant, ThreeMassPlant, "plant")
    return minimize_abscissa(plant.family(), n_starts=n_starts, seed=seed,
                             scale=controller_scales(plant), spread=spread, refine=refine,
                             **kw)


# ------------------------------------------------------------------ the optimum over t


@dataclass(frozen=True)
class OptimumCurve:
    """The normalised optimum as a function of t (:func:`optimum_curve`).

    Parameters
    ----------
    t : ndarray
        The values of t.
    x : ndarray
        The optimal normalised abscissa :math:`x = -\\sqrt X` (multiply by :math:`\\sqrt a`
        for s units).
    case : ndarray of int
        The case of Theorem 2 (1 or 2).

    Examples
    --------
    >>> optimum_curve([0.1]).case.tolist()
    [1]
    """

    t: np.ndarray
    x: np.ndarray
    case: np.ndarray


def optimum_curve(t: Any) -> OptimumCurve:
    """:func:`optimal_normalised` for each t of a 1-D array (Theorem 2 along t).

    Parameters
    ----------
    t : array_like
        1-D values of t in [0, 1/3).

    Returns
    -------
    OptimumCurve
        x and case for each t.

    Raises
    ------
    TypeError
        If ``t`` is not numeric.
    ValueError
        If ``t`` is not 1-D or an entry is outside [0, 1/3).

    Examples
    --------
    >>> c = optimum_curve([0.1, 0.24])
    >>> c.case.tolist(), round(float(c.x[1]), 5)
    ([1, 2], -0.15216)
    """
    ts = real_array(t, "t", ndim=1)
    xs = np.empty(ts.shape)
    cs = np.empty(ts.shape, dtype=int)
    for i, tv in enumerate(ts):
        o = optimal_normalised(float(tv))
        xs[i], cs[i] = o.x, o.case
    return OptimumCurve(ts, xs, cs)


def cluster_spread(coeffs: Sequence[Any], root: Any, eps: Any, direction: Any,
                   cluster: int = 8, dps: int = 50) -> np.ndarray:
    r"""How far a cluster of roots moves when the coefficients are perturbed (mpmath).

    For each ε of ``eps`` the coefficients except the leading one are multiplied by
    :math:`1 + \varepsilon d_k` (``d = direction``), the roots are computed by
    ``mpmath.polyroots`` at ``dps`` digits, and the largest distance of the ``cluster``
    roots nearest to ``root`` or its conjugate is returned.  For a root of multiplicity m
    the movement grows like :math:`\varepsilon^{1/m}` (Puiseux expansion), which is why the
    quadruple pair of Theorem 1 is sensitive to rounding of the controller.

    Parameters
    ----------
    coeffs : sequence of mpmath numbers or floats
        The polynomial, highest power first (degree n).
    root : complex or mpmath.mpc
        The centre of the cluster (its conjugate is included).
    eps : array_like
        Relative perturbations (1-D).
    direction : array_like
        n numbers :math:`d_k` (the perturbation pattern of coefficients 1..n).
    cluster : int
        Number of roots in the cluster (8 for a quadruple complex pair).
    dps : int
        Working precision, digits (>= 15).

    Returns
    -------
    ndarray
        The movement for each ε (float).

    Raises
    ------
    ValueError
        If the lengths do not match, ``cluster`` is not in 1..n or ``dps < 15``.

    Examples
    --------
    >>> import mpmath as mp
    >>> f = [mp.mpf(1), mp.mpf(-4), mp.mpf(6), mp.mpf(-4), mp.mpf(1)]   # (s - 1)^4
    >>> sp_ = cluster_spread(f, 1.0, [1e-8], [1.0, 0.0, 0.0, 0.0], cluster=4)
    >>> bool(1e-3 < sp_[0] < 1e-1)          # (1e-8)^(1/4) = 1e-2
    True
    """
    import mpmath as mp

    n = real_array(coeffs, "coeffs", ndim=1).size - 1  # mpf entries are checked as floats
    if n < 1 or coeffs[0] == 0:
        raise ValueError("coeffs: need degree >= 1 and a nonzero leading coefficient")
    complex_array([root], "root")
    ea = real_array(eps, "eps", ndim=1)
    d = real_array(direction, "direction", ndim=1)
    if d.shape != (n,):
        raise ValueError(f"direction: must have {n} entries (one per non-leading coefficient)")
    cluster = integer(cluster, "cluster", minimum=1)
    if cluster > n:
        raise ValueError(f"cluster: must be an integer in 1..{n} (got {cluster!r})")
    dps = integer(dps, "dps", minimum=15, maximum=10_000)
    out = []
    with mp.workdps(dps):
        c0 = mp.mpc(root)
        for e in ea:
            fp = [coeffs[0]] + [c * (1 + mp.mpf(e) * float(di)) for c, di in zip(coeffs[1:], d,
                                                                                   strict=True)]
            rr = mp.polyroots(fp, maxsteps=200, extraprec=200)
            near = sorted(rr, key=lambda w: min(abs(w - c0), abs(w - mp.conj(c0))))[:cluster]
            out.append(float(max(min(abs(w - c0), abs(w - mp.conj(c0))) for w in near)))
    return np.array(out)


def cluster_radius(roots: Any, root: Any, cluster: int = 8) -> float:
    r"""How far the ``cluster`` roots nearest to ``root`` (or its conjugate) lie from it.

    The distance of each root to the nearer of ``root`` and its conjugate; the ``cluster``
    smallest are the cluster, and their largest is returned.  For the eight roots of a
    quadruple pair (Theorem 1 of Koryukin & Voevoda 2014) computed in double precision it is
    about :math:`\varepsilon^{1/4}` times the scale — the size of the numerical split.

    Parameters
    ----------
    roots : array_like of complex
        Computed roots (1-D, finite).
    root : complex
        The centre of the cluster (its conjugate counts too).
    cluster : int, default 8
        Number of roots in the cluster, 1 … len(roots).

    Returns
    -------
    float
        The radius of the cluster.

    Raises
    ------
    TypeError
        If ``roots`` or ``root`` is not numeric.
    ValueError
        If ``roots`` is empty or not finite, or ``cluster`` is out of range.

    Examples
    --------
    >>> cluster_radius([1 + 1e-3, 1 - 1e-3, 5.0], 1.0, cluster=2)
    0.001
    """
    rr = complex_array(roots, "roots", ndim=1)
    (c0,) = complex_array([root], "root")
    cluster = integer(cluster, "cluster", minimum=1, maximum=rr.size)
    dist = np.minimum(np.abs(rr - c0), np.abs(rr - np.conj(c0)))
    return float(np.sort(dist)[cluster - 1])


@functools.lru_cache(maxsize=8)
def abscissa_curve(n: int = 121) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(t, x_opt(t), case(t)) on a grid of n points of (0, 1/3): the optimal normalised
    abscissa :math:`x = -\\sqrt X` (multiply by :math:`\\sqrt a` for s units).

    Parameters
    ----------
    n : int
        Number of grid points (>= 3).

    Returns
    -------
    tuple of ndarray
        ``(t, x, case)`` (see :func:`optimum_curve`).

    Raises
    ------
    ValueError
        If ``n`` is not an integer >= 3.

    Examples
    --------
    >>> ts, xs, cs = abscissa_curve(3)
    >>> cs.tolist()
    [1, 1, 2]
    """
    n = integer(n, "n", minimum=3, maximum=100_000)
    c = optimum_curve(np.linspace(1e-4, 1 / 3 - 1e-4, n))
    return c.t, c.x, c.case


# ------------------------------------------------------- the root-parameterised optimality check


def links_constraints(t: Any) -> tuple[np.ndarray, np.ndarray]:
    r"""The links (6) as affine constraints :math:`A c = r` on :math:`c = (C_8, \dots, C_0)`.

    :math:`T - C_7 + C_5 = 0` and :math:`TC_8 - C_6 + C_4 = 0` with :math:`T = 1 - t`
    (eq. (6) of Koryukin & Voevoda 2014), in the form of
    :meth:`rootstab_lib.abscissa.AffinePolynomialFamily.from_constraints` and
    :func:`rootstab_lib.abscissa.minimize_abscissa_by_roots` (columns in coefficient order,
    highest power first, without the leading 1).

    Parameters
    ----------
    t : float
        :math:`t = b/a^2 \in [0, 1/3)`.

    Returns
    -------
    A : ndarray, shape (2, 9)
        The two rows.
    rhs : ndarray, shape (2,)
        :math:`(-T, 0)`.

    Raises
    ------
    TypeError, ValueError
        As :func:`~rootstab_lib.models.three_mass.check_t`.

    Examples
    --------
    >>> A, rhs = links_constraints(0.24)
    >>> F = optimal_normalised(0.24).F                    # satisfies (6)
    >>> bool(np.allclose(A @ F[1:], rhs, atol=1e-12))
    True
    """

    T = 1.0 - check_t(t)
    A = np.zeros((2, 9))
    A[0, 8 - 7], A[0, 8 - 5] = -1.0, 1.0                     # -C7 + C5 = -T
    A[1, 8 - 8], A[1, 8 - 6], A[1, 8 - 4] = T, -1.0, 1.0     # T C8 - C6 + C4 = 0
    return A, np.array([-T, 0.0])


def root_search(t: Any, *, n_starts: int = 4, seed: int = 0,
                structures: Sequence[int] | None = None, draws: int = 512,
                maxiter: int = 200) -> Any:
    r"""The sharp, independent optimality check: the most stable polynomial with the links (6),
    searched over its **roots** (:func:`rootstab_lib.abscissa.minimize_abscissa_by_roots`).

    Seven roots of :math:`F(S)` are chosen freely (k complex pairs and 7 − 2k real roots, every
    structure k = 0 … 3, spread-out and clustered starts); the two links (6) then fix the
    remaining quadratic factor uniquely, so every candidate is a closed loop of some 3/3
    controller and its abscissa is **exact** — no clustered root is ever computed.  The
    search knows nothing of Theorems 1–2, the oval (11) or the quadruple pair; that it ends at
    :func:`~rootstab_lib.models.three_mass.optimal_normalised`'s :math:`x` (and never below)
    is the check.  Normalised units :math:`S = s/\sqrt a`: multiply by :math:`\sqrt a`.

    Parameters
    ----------
    t : float
        :math:`t = b/a^2 \in [0, 1/3)`.
    n_starts : int, default 4
        Starts per structure.
    seed : int, default 0
        Seed of the starts (deterministic).
    structures : sequence of int, optional
        The numbers of complex pairs among the seven chosen roots (default all: 0, 1, 2, 3).
    draws : int, default 512
        Random root sets per start (the best one starts the local search).
    maxiter : int, default 200
        SLSQP iterations per start.

    Returns
    -------
    rootstab_lib.abscissa.RootSearchResult
        The best candidate in S units (``abscissa``, ``roots``, ``coeffs`` = F(S)), the best
        abscissa per structure and every run.

    Raises
    ------
    TypeError, ValueError
        As :func:`~rootstab_lib.models.three_mass.check_t` for ``t``; as
        :func:`~rootstab_lib.abscissa.minimize_abscissa_by_roots` for the counts.

    Examples
    --------
    >>> res = root_search(0.24, n_starts=2, structures=(3,))
    >>> bool(abs(res.abscissa - optimal_normalised(0.24).x) < 1e-10), res.structure
    (True, 3)
    """
    from rootstab_lib.abscissa import minimize_abscissa_by_roots

    A, rhs = links_constraints(t)
    return minimize_abscissa_by_roots(9, A, rhs, n_starts=n_starts, seed=seed, scale=0.5,
                                      structures=structures, draws=draws, maxiter=maxiter)


# ------------------------------------------------------------- fragility: rounded controllers


@dataclass(frozen=True)
class RoundedController:
    """The optimal controller rounded to some digits and what it achieves
    (:func:`rounded_controller`).

    Parameters
    ----------
    digits : int or None
        Significant digits kept (None: the double-precision controller itself).
    controller_num, controller_den : ndarray
        The rounded :math:`(b_3, b_2, b_1, b_0)` and :math:`(1, c_2, c_1, c_0)`.
    closed_loop : ndarray (10,)
        :math:`D_{ob}D_c + N_{ob}N_c` with the rounded controller.
    poles : ndarray (9,)
        Its roots, computed with 40-digit arithmetic (complex, sorted by real part).
    abscissa : float
        Their largest real part: the abscissa the rounded controller achieves.
    ideal : float
        The ideal optimal abscissa (:attr:`MaxStabilityResult.abscissa`).

    Examples
    --------
    >>> rc = rounded_controller(max_stability_degree([1, 1, 1], [1, 1, 1]), 4)
    >>> rc.abscissa > rc.ideal                   # 4 digits lose stability
    True
    """

    digits: int | None
    controller_num: np.ndarray = field(repr=False)
    controller_den: np.ndarray = field(repr=False)
    closed_loop: np.ndarray = field(repr=False)
    poles: np.ndarray = field(repr=False)
    abscissa: float
    ideal: float

    @property
    def loss(self) -> float:
        """Relative loss of the degree of stability, :math:`(\\alpha - \\alpha^*)/|\\alpha^*|`
        (> 0: worse than the ideal)."""
        return (self.abscissa - self.ideal) / abs(self.ideal)


def _round_sig(v: np.ndarray, digits: int) -> np.ndarray:
    return np.array([float(f"{x:.{digits - 1}e}") for x in v])


def rounded_controller(result: MaxStabilityResult, digits: int | None = None
                       ) -> RoundedController:
    r"""What the optimal controller achieves when its coefficients are rounded.

    Each coefficient :math:`b_3, \dots, b_0, c_2, c_1, c_0` of the controller of
    :func:`max_stability_degree` (formulas (5) of Koryukin & Voevoda 2014) is rounded to
    ``digits`` significant digits (``None``: kept as the double-precision floats), the closed
    loop :math:`D_{ob}D_c + N_{ob}N_c` is formed and its roots are computed with 40-digit
    arithmetic (:func:`rootstab_lib.poly.mp_roots`), so the abscissa is that of the rounded
    controller, not of a rounded root computation.  A quadruple pair splits like
    :math:`\varepsilon^{1/4}` under a relative rounding ε of the coefficients: each digit kept
    gains only a quarter of a digit in the poles.

    Parameters
    ----------
    result : MaxStabilityResult
        The optimum of :func:`max_stability_degree`.
    digits : int or None, default None
        Significant digits kept, 1 … 17 (``None``: the float controller as returned).

    Returns
    -------
    RoundedController
        The rounded controller, its closed loop, poles and achieved abscissa.

    Raises
    ------
    TypeError
        If ``result`` is not a :class:`MaxStabilityResult`.
    ValueError
        If ``digits`` is not an integer in 1 … 17.

    Examples
    --------
    >>> r = max_stability_degree([1, 1, 1], [1, 1, 1])
    >>> rounded_controller(r, 4).controller_num.tolist()
    [8.067, -0.1002, 12.58, 0.6672]
    >>> 0 < rounded_controller(r).loss < 0.01       # even double precision loses a little
    True
    """
    instance(result, MaxStabilityResult, "result")
    num, den = result.controller_num, result.controller_den
    if digits is not None:
        digits = integer(digits, "digits", minimum=1, maximum=17)
        num = _round_sig(num, digits)
        den = np.concatenate([[1.0], _round_sig(den[1:], digits)])
    f = result.plant.closed_loop(num, den)
    roots = closed_loop_poles(result.plant, num, den)
    return RoundedController(digits, num, den, f, roots, float(roots.real.max()),
                             result.abscissa)


def closed_loop_poles(plant: ThreeMassPlant, controller_num: Sequence[float],
                      controller_den: Sequence[float]) -> np.ndarray:
    r"""The poles of the loop of ``plant`` and a 3/3 controller, computed at 40 digits.

    The roots of :math:`f = D_{ob}D_c + N_{ob}N_c` (the paper's characteristic polynomial,
    eq. (4) and the polynomial printed before (5)) by mpmath's Durand–Kerner iteration at 40
    digits, started from the double-precision roots (:func:`rootstab_lib.poly.mp_roots` if it
    does not converge), with the float coefficients taken exactly, so that a cluster of
    nearly multiple roots (the split quadruple pair) is resolved: its roots are those of
    *this* polynomial, not
    :math:`\varepsilon^{1/4}`-noise of a double-precision root finder.

    Parameters
    ----------
    plant : ThreeMassPlant
        The plant.
    controller_num : sequence of 4 floats
        :math:`N_c = [b_3, b_2, b_1, b_0]`.
    controller_den : sequence of 4 floats
        :math:`D_c = [1, c_2, c_1, c_0]`, monic.

    Returns
    -------
    ndarray (9,)
        Complex poles sorted by real part (stable sort).

    Raises
    ------
    TypeError
        If ``plant`` is not a ThreeMassPlant.
    ValueError
        If a controller is not 4 finite coefficients (denominator monic).

    Examples
    --------
    >>> pl = ThreeMassPlant([1, 1, 1], [1, 1, 1])
    >>> p = closed_loop_poles(pl, [8.067, -0.1002, 12.58, 0.667], [1, 3.271, 6.453, 5.031])
    >>> round(float(p.real.max()), 4)                 # the printed controller (4.21)
    -0.2665
    """
    import mpmath as mp

    from rootstab_lib.poly import mp_roots

    instance(plant, ThreeMassPlant, "plant")
    f = plant.closed_loop(controller_num, controller_den)
    try:   # Durand–Kerner at 40 digits, started from the double-precision roots (5x faster)
        with mp.workdps(40):
            init = [mp.mpc(complex(w)) for w in np.roots(f)]
            rr = mp.polyroots(f.tolist(), maxsteps=200, extraprec=80, roots_init=init)
    except mp.libmp.NoConvergence:  # pragma: no cover - not seen; the default route
        rr = mp_roots(f.tolist(), dps=40)
    roots = np.array([complex(w) for w in rr])
    return roots[np.argsort(roots.real, kind="stable")]
