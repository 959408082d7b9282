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

from rootstab_lib.models.three_mass.oval import NormalisedOptimum, optimal_normalised
from rootstab_lib.models.three_mass.plant import ThreeMassPlant, recover_controller

__all__ = [
    "MaxStabilityResult",
    "max_stability_degree",
    "controller_scales",
    "direct_minimisation",
    "abscissa_curve",
]



@dataclass(frozen=True)
class MaxStabilityResult:
    """The maximum stability degree of a three-mass plant with a 3/3 controller.

    Attributes
    ----------
    abscissa : float
        The optimal spectral abscissa :math:`x\\sqrt a` (s units; the degree of stability is
        its negative).
    t, case : float, int
        :math:`t = b/a^2`; the case of Theorem 2 (1: all roots on one vertical, 2: the ninth
        root strictly to the left).
    poles : ndarray (9,)
        The closed-loop poles :math:`\\sqrt a\\,(x\\pm iy)` (4 times each) and :math:`\\sqrt a z`.
    controller_num, controller_den : ndarray
        :math:`(b_3, b_2, b_1, b_0)` and :math:`(1, c_2, c_1, c_0)`, highest power first.
    closed_loop : ndarray (10,)
        :math:`f(s) = F(s/\\sqrt a)\\,a^{9/2}` = ``[1, K8, ..., K0]``.
    normalised : NormalisedOptimum
        The optimum in S = s/√a (X, q, x, y, z, F).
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
        return math.sqrt(self.plant.a)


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
    """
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

    Examples
    --------
    >>> pl = ThreeMassPlant([1, 1, 1], [1, 1, 1])
    >>> res = direct_minimisation(pl, n_starts=2, seed=0)
    >>> bool(res.abscissa > max_stability_degree([1, 1, 1], [1, 1, 1]).abscissa - 1e-3)
    True
    """
    from rootstab_lib.abscissa import minimize_abscissa

    if not isinstance(plant, ThreeMassPlant):
        raise TypeError(f"plant: must be a ThreeMassPlant, got {type(plant).__name__}")
    return minimize_abscissa(plant.family(), n_starts=n_starts, seed=seed,
                             scale=controller_scales(plant), spread=spread, refine=refine,
                             **kw)


# ------------------------------------------------------------------ the optimum over t


@functools.lru_cache(maxsize=8)
def abscissa_curve(n: int = 121) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(t, x_opt(t), case(t)) on a grid of n points of (0, 1/3): the optimal normalised
    abscissa :math:`x = -\\sqrt X` (multiply by :math:`\\sqrt a` for s units)."""
    if not isinstance(n, int) or n < 3:
        raise ValueError("n: must be an integer >= 3")
    ts = np.linspace(1e-4, 1 / 3 - 1e-4, n)
    xs = np.empty(n)
    cs = np.empty(n, dtype=int)
    for i, tv in enumerate(ts):
        o = optimal_normalised(float(tv))
        xs[i], cs[i] = o.x, o.case
    return ts, xs, cs
