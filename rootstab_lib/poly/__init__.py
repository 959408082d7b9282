"""Polynomials: coefficients, Routh, root counts, roots — one kernel per decision.

=============================  ===========================================================
``poly.coeffs``                :class:`Coeffs`, :func:`as_coeffs` (validation, exactness),
                               ``pad``/``polyadd``/``polysub``/``polymul``/``polyval``,
                               :func:`taylor_shift`, :func:`root_scale`
``poly.routh``                 :func:`routh_table`, :func:`hurwitz_matrix`,
                               :func:`hurwitz_determinants`, exact gcd/Sturm counts
``poly.counts``                :func:`root_counts`, :func:`count_rhp_roots`,
                               :func:`count_imaginary_axis_roots`, :func:`is_hurwitz` and
                               their batch versions; **the float rule** (its docstring)
``poly.roots``                 :func:`batch_companion_roots`, :func:`mp_roots`,
                               :func:`spectral_abscissa` (+ batch), :func:`poly_from_roots`
=============================  ===========================================================

Coefficients are given highest power first: ``[a0, ..., an]`` is ``a0 p^n + ... + an``.

Examples
--------
>>> is_hurwitz([1, 2, 3]), is_hurwitz([1, 1, 2, 24])
(True, False)
>>> count_rhp_roots([1, 1, 2, 24])
2
"""

from rootstab_lib.poly.coeffs import (
    Coeffs,
    P,
    as_coeffs,
    pad,
    polyadd,
    polymul,
    polysub,
    polyval,
    root_scale,
    taylor_shift,
    to_sympy_poly,
)
from rootstab_lib.poly.counts import (
    RootCounts,
    RootCountsBatch,
    count_imaginary_axis_roots,
    count_rhp_roots,
    count_rhp_roots_batch,
    is_hurwitz,
    is_hurwitz_batch,
    root_counts,
    root_counts_batch,
)
from rootstab_lib.poly.roots import (
    batch_companion_roots,
    mp_roots,
    poly_from_roots,
    spectral_abscissa,
    spectral_abscissa_batch,
)
from rootstab_lib.poly.routh import (
    EPS,
    RouthTable,
    hurwitz_determinants,
    hurwitz_matrix,
    routh_table,
)

__all__ = [
    "P", "EPS", "Coeffs", "RootCounts", "RootCountsBatch", "RouthTable",
    "as_coeffs", "pad", "polyadd", "polysub", "polymul", "polyval", "to_sympy_poly",
    "root_scale", "taylor_shift",
    "routh_table", "hurwitz_matrix", "hurwitz_determinants",
    "root_counts", "count_rhp_roots", "count_imaginary_axis_roots", "is_hurwitz",
    "root_counts_batch", "count_rhp_roots_batch", "is_hurwitz_batch",
    "batch_companion_roots", "mp_roots", "spectral_abscissa", "spectral_abscissa_batch",
    "poly_from_roots",
]
