r"""Root trajectories of the family :math:`F(p) = \Phi(p) + \rho\Psi(p)` (Bendrikov 1971).

This module implements the analytic root-locus method of Bendrikov & Fonseca Araujo (1971):
the stability region of a one-parameter family

.. math::  F(p) = \Phi_n(p) + \rho\,\Psi_m(p) = 0, \qquad                                  (1)

   \Phi_n(p) = a_0 p^n + a_1 p^{n-1} + \dots + a_n, \quad
   \Psi_m(p) = b_0 p^m + b_1 p^{m-1} + \dots + b_m \quad (n \ge m)                          (2)

is found *without drawing the locus*: only the points where a root crosses the imaginary axis
(the critical frequencies :math:`\omega_k` and critical parameters :math:`\rho_k`), and the value
of ρ at which a root passes through infinity, can change the number of right-half-plane roots.

Notation (the paper's): class :math:`[n; m]`, coefficients **highest power first**, ρ > 0 is
negative feedback (:math:`1 + \rho G = 0` with :math:`G = \Psi/\Phi`).

Even and odd parts
------------------
Write :math:`x = \omega^2`.  On the imaginary axis

.. math::  \Phi(j\omega) = U_a(x) + j\omega V_a(x), \qquad
           U_a(x) = \sum_i (-1)^i a_{n-2i} x^i, \quad V_a(x) = \sum_i (-1)^i a_{n-2i-1} x^i,

and likewise :math:`\Psi(j\omega) = U_b(x) + j\omega V_b(x)`; these are the numerators and
denominators of the paper's eq. (9).  :math:`F(j\omega) = 0` with real ρ and ω > 0 means
:math:`U_a + \rho U_b = 0` *and* :math:`V_a + \rho V_b = 0`; eliminating ρ gives the equation of
critical frequencies (the paper's (5), (8))

.. math::  T(x) = U_a(x) V_b(x) - U_b(x) V_a(x) = \sum_{i=0}^{f} c_i x^i = 0,

with exactly the sign of the paper's (5) (its constant term is :math:`a_n b_{m-1} - a_{n-1} b_m`).
Equivalently :math:`\Phi(p)\Psi(-p) - \Phi(-p)\Psi(p) = -2p\,T(-p^2)`.  Expanding,

.. math::  c_i = (-1)^i \sum_{j=0}^{2i+1} (-1)^j a_{n-j}\, b_{m-2i-1+j}

(coefficients with an index outside :math:`0..n` resp. :math:`0..m` are zero).  What the
paper prints instead, and where it is wrong, is data (:mod:`rootstab_lib.papers.bendrikov1971`)
checked by :mod:`rootstab_lib.checks.bendrikov1971`; only the roots of T matter, so a multiple
of T (the paper tabulates :math:`-T` for some classes) is the same equation.
``critical_frequency_polynomial(monic=True)`` divides by the leading coefficient, which is
the normalisation of the paper's eq. (16).

Degree (the paper's eq. (11)): :math:`f = \lfloor (n+m-1)/2 \rfloor` generically; for even
:math:`n+m` the leading coefficient is :math:`\pm(a_0b_1 - a_1b_0)` and may vanish
(:func:`critical_frequency_degree`).

Critical points, stability intervals
------------------------------------
ω = 0 is a crossing iff :math:`F(0) = a_n + \rho b_m = 0` (eq. (7)); ω > 0 crossings are the
positive roots of T with ρ from eq. (6)/(9) (:meth:`RootLocus.critical_points`).  For class
[n; n] a root also passes through infinity at :math:`\rho = -a_0/b_0`
(:meth:`RootLocus.infinity_crossing`).  Between consecutive such values of ρ the number of
right-half-plane roots is constant, so one exact Routh test at a rational ρ inside each piece
decides it (:meth:`RootLocus.stability_intervals`).

Layout
------
:mod:`~rootstab_lib.rootlocus.formulas` (closed formulas of a class [n; m]),
:mod:`~rootstab_lib.rootlocus.results` (typed results),
:mod:`~rootstab_lib.rootlocus.family` (:class:`RootLocus`).

Exact and float paths
---------------------
Exact input (ints, ``Fraction``, sympy Rationals) is handled in rational arithmetic with sympy
(factorisation of T, exact real-root isolation, ``CRootOf``, resultants for the minimal
polynomial of each :math:`\rho_k`); results carry exact algebraic values and float views.
Float input — or ``exact=False`` on the methods — uses a numpy path (companion eigenvalues,
one Newton step, vectorised evaluation, a float Routh test with an eigenvalue fallback), about
two orders of magnitude faster (see ``benchmarks/bench_rootlocus.py``).

Examples
--------
The paper's example а), class [3; 1]: :math:`p^3 + 6p^2 + 11p + 6 + \rho p`.

>>> rl = RootLocus([1, 6, 11, 6], [1, 0])
>>> rl.degrees
(3, 1)
>>> [(pt.omega_exact, pt.rho_exact) for pt in rl.critical_points()]
[(1, -10)]
>>> rl.stability_intervals()
[StabilityInterval(lower=-10, upper=oo)]

Example д): :math:`p^3 + 3p^2 + 2p + \rho(p + 5)` loses stability at ω = √5, ρ = 3.

>>> rl = RootLocus([1, 3, 2, 0], [1, 5])
>>> [(pt.omega_exact, pt.rho_exact) for pt in rl.critical_points()]
[(0, 0), (sqrt(5), 3)]
>>> rl.stability_intervals()
[StabilityInterval(lower=0, upper=3)]
>>> rl.asymptotes().centre
1.0
"""


from __future__ import annotations

from rootstab_lib.rootlocus.family import RootLocus
from rootstab_lib.rootlocus.formulas import (
    critical_frequency_coefficients,
    critical_frequency_degree,
    critical_parameter_ratios,
)
from rootstab_lib.rootlocus.results import (
    Asymptotes,
    CriticalPoint,
    InfinityCrossing,
    StabilityInterval,
)

__all__ = [
    "RootLocus",
    "CriticalPoint",
    "InfinityCrossing",
    "Asymptotes",
    "StabilityInterval",
    "critical_frequency_coefficients",
    "critical_frequency_degree",
    "critical_parameter_ratios",
]

