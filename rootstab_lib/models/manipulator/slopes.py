"""The boundary slopes :math:`l_1,\\dots,l_8` (§§2–5) and thresholds :math:`L_0,\\dots,L_3`
(§7) of Borovoy 1990.
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass
from fractions import Fraction
from typing import Any, NamedTuple

import numpy as np

from rootstab_lib.models.manipulator.params import ManipulatorParams, Plant, _plant
from rootstab_lib.validation import real_array

__all__ = [
    "NamedQuantity",
    "Slopes",
    "Thresholds",
    "named_quantities",
    "slopes",
    "thresholds",
]


@dataclass(frozen=True)
class Slopes:
    r"""The slopes :math:`l_1, \dots, l_8` of :func:`slopes` (1/s; arrays shaped like ``gamma3``).

    Parameters
    ----------
    l1, l2, l3, l4, l5, l6, l7, l8 : float or ndarray
        The slopes of the lines :math:`\gamma_2 = l_i\gamma_1` (see :func:`slopes` for the
        equation each one comes from).

    Examples
    --------
    >>> s = slopes(Plant(2, 1, 1, 1, 1), 1.0)
    >>> float(s.l8), sorted(s.as_dict())[:2]
    (4.0, ['l1', 'l2'])
    """

    l1: Any
    l2: Any
    l3: Any
    l4: Any
    l5: Any
    l6: Any
    l7: Any
    l8: Any

    def as_dict(self) -> dict[str, Any]:
        """The slopes as a ``{"l1": ..., ..., "l8": ...}`` dict (a new dict; for tables).

        Returns
        -------
        dict
            ``{"l1": l1, ..., "l8": l8}``.

        Examples
        --------
        >>> list(slopes(Plant(2, 1, 1, 1, 1), 1.0).as_dict())
        ['l1', 'l2', 'l3', 'l4', 'l5', 'l6', 'l7', 'l8']
        """
        return asdict(self)


@dataclass(frozen=True)
class Thresholds:
    r"""The thresholds of :func:`thresholds` (§7 of Borovoy 1990).

    Parameters
    ----------
    L0, L1, L2, L3 : Fraction or float
        Thresholds of :math:`\gamma_3`; ``L3`` is ``inf`` when :math:`T \le 0`.
    T : Fraction or float
        :math:`T = 1/\tau + (2 - J_1/J_2)\sigma/J_2`, 1/s.

    Examples
    --------
    >>> th = thresholds(Plant(2, 1, 1, 1, 1))
    >>> str(th.L1), list(th.as_dict())
    ('1/6', ['L0', 'L1', 'L2', 'L3', 'T'])
    """

    L0: Any
    L1: Any
    L2: Any
    L3: Any
    T: Any

    def as_dict(self) -> dict[str, Any]:
        """The thresholds as a ``{"L0": ..., "L1": ..., "L2": ..., "L3": ..., "T": ...}`` dict.

        Returns
        -------
        dict
            ``{"L0": L0, "L1": L1, "L2": L2, "L3": L3, "T": T}`` (a new dict).

        Examples
        --------
        >>> list(thresholds(Plant(2, 1, 1, 1, 1)).as_dict())
        ['L0', 'L1', 'L2', 'L3', 'T']
        """
        return asdict(self)



# --------------------------------------------------------------------------------------------
# slopes l1..l8 and thresholds L0..L3
# --------------------------------------------------------------------------------------------
def slopes(params: ManipulatorParams | Plant, gamma3: Any) -> Slopes:
    r"""The slopes :math:`l_1, \dots, l_8` of the boundary lines :math:`\gamma_2 = l_i\gamma_1`.

    With :math:`E = J_1 - J_2 + J_1\gamma_3`, :math:`d = J_1 - J_2` (Borovoy 1990):

    * :math:`l_1 = \sigma/J_2 + 1/\tau` — (2.1) has an imaginary pair (initial points);
    * :math:`l_2 = (1+\gamma_3)(\sigma/J_1 + 1/\tau)` — :math:`\Psi_3` has an imaginary pair;
    * :math:`l_3 = (1+\gamma_3)d/(E\tau)` — :math:`B = 0`, eq. (3.3);
    * :math:`l_{4,5} = (1+\gamma_3)d[E/\tau + 2\sigma\gamma_3 \mp 2\sqrt{D_1}]/E^2`,
      :math:`D_1 = \sigma\gamma_3(\sigma\gamma_3 + E/\tau)` — :math:`D = 0`, eq. (3.4);
    * :math:`l_6 = (1+\gamma_3)d(2\sigma/J_2 + 1/\tau)/E` — :math:`2Aa_2 = B`, eq. (5.1);
    * :math:`l_7 = (1+\gamma_3)d(2\sigma/J_1 + 1/\tau)/E` — :math:`2Ab_2 = B`, eq. (5.2);
    * :math:`l_8 = (1+\gamma_3)(\sigma/J_2 + 1/\tau)` — :math:`K_+ = K_-`, eq. (5.5) (printed
      there under the name :math:`l_3`), equivalently :math:`b_3 = a_1b_2`, eq. (6.8).

    Vectorised over ``gamma3``; units 1/s.  ``gamma3`` must be > 0.

    Parameters
    ----------
    params : ManipulatorParams or Plant
        The plant (only the reduced constants of eq. (1.4) matter).
    gamma3 : float or array_like
        :math:`\gamma_3 > 0`.

    Returns
    -------
    Slopes
        ``l1`` … ``l8`` (float arrays shaped like ``gamma3``), 1/s.

    Raises
    ------
    TypeError
        If ``params`` is not a plant.
    ValueError
        If ``gamma3`` is not finite and > 0.

    Examples
    --------
    >>> s = slopes(Plant(2, 1, 1, 1, 1), 1.0)
    >>> [round(float(v), 4) for v in s.as_dict().values()]
    [2.0, 3.0, 0.6667, 0.2222, 2.0, 2.0, 1.3333, 4.0]
    """
    pl = _plant(params)
    g3 = real_array(gamma3, "gamma3")
    if np.any(g3 <= 0):
        raise ValueError("gamma3: must be > 0 (condition (1.3))")
    J1, J2, s, t = float(pl.J1), float(pl.J2), float(pl.sigma), float(pl.tau)
    d = J1 - J2
    E = d + J1 * g3
    D1 = s * g3 * (s * g3 + E / t)
    q = np.sqrt(D1)
    return Slopes(
        l1=np.broadcast_to(s / J2 + 1 / t, g3.shape) * 1.0,
        l2=(1 + g3) * (s / J1 + 1 / t),
        l3=(1 + g3) * d / (E * t),
        l4=(1 + g3) * d * (E / t + 2 * s * g3 - 2 * q) / E**2,
        l5=(1 + g3) * d * (E / t + 2 * s * g3 + 2 * q) / E**2,
        l6=(1 + g3) * d * (2 * s / J2 + 1 / t) / E,
        l7=(1 + g3) * d * (2 * s / J1 + 1 / t) / E,
        l8=(1 + g3) * (s / J2 + 1 / t),
    )


def thresholds(params: ManipulatorParams | Plant) -> Thresholds:
    r"""The thresholds :math:`L_0, \dots, L_3` of :math:`\gamma_3` and the number :math:`T` (§7).

    * :math:`L_0 = -(1 - J_2/J_1)` and :math:`L_1 = (1 - J_2/J_1)/(1 + J_1/(\sigma\tau))`:
      :math:`l_2 = l_5 = l_7` (eq. (7.2));
    * :math:`L_2 = (J_1/J_2 - 1)/(1 + J_1/(\sigma\tau))`: :math:`l_1 = l_2` (**corrected**; the
      paper prints :math:`(1 - J_2/J_1)/(1 + J_2/(\sigma\tau))`);
    * :math:`L_3 = (1 - J_2/J_1)J_1\sigma/(J_2^2T)`, :math:`T = 1/\tau + (2 - J_1/J_2)\sigma/J_2`:
      :math:`l_1 = l_5 = l_6` (eq. (7.4)); only for :math:`T > 0` (else ``L3`` is ``inf``).

    Exact (Fractions) for an exact plant.

    Parameters
    ----------
    params : ManipulatorParams or Plant
        The plant (only the reduced constants of eq. (1.4) matter).

    Returns
    -------
    Thresholds
        ``L0, L1, L2, L3, T`` (Fractions for an exact plant).

    Raises
    ------
    TypeError
        If ``params`` is not a plant.

    Examples
    --------
    >>> {k: str(v) for k, v in thresholds(Plant(2, 1, 1, 1, 1)).as_dict().items()}
    {'L0': '-1/2', 'L1': '1/6', 'L2': '1/3', 'L3': '1', 'T': '1'}
    """
    pl = _plant(params)
    F = Fraction if pl.exact else float
    J1, J2, s, t = F(pl.J1), F(pl.J2), F(pl.sigma), F(pl.tau)
    L0 = -(1 - J2 / J1)
    L1 = (1 - J2 / J1) / (1 + J1 / (s * t))
    L2 = (J1 / J2 - 1) / (1 + J1 / (s * t))
    T = 1 / t + (2 - J1 / J2) * s / J2
    L3 = (1 - J2 / J1) * J1 * s / (J2**2 * T) if T > 0 else math.inf
    return Thresholds(L0, L1, L2, L3, T)




class NamedQuantity(NamedTuple):
    r"""One named quantity of Borovoy 1990 (:func:`named_quantities`).

    Parameters
    ----------
    name : str
        ``"l1"`` … ``"l8"``, ``"D1"``, ``"L0"`` … ``"L3"``, ``"T"``.
    expr : sympy.Expr
        In the plant constants :math:`J_1, J_2, \sigma, \tau` and :math:`\gamma_3`.
    dimensionless : sympy.Expr
        The same quantity made dimensionless (``scale`` times ``expr``) in
        :math:`j = J_2/J_1`, :math:`s = \sigma\tau/J_1` and :math:`\gamma_3`.
    scale : sympy.Expr
        The factor: τ for a slope (1/s) and for T, :math:`\tau^2/J_1^2` for :math:`D_1`, 1 for
        the thresholds (already dimensionless).
    where : str
        The paper's equation that defines it.
    meaning : str
        What happens on it.

    Examples
    --------
    >>> q = named_quantities()["l1"]
    >>> q.where, str(q.dimensionless)
    ('§2', '1 + s/j')
    """

    name: str
    expr: Any
    dimensionless: Any
    scale: Any
    where: str
    meaning: str


def named_quantities() -> dict[str, NamedQuantity]:
    r"""The slopes :math:`l_1 \dots l_8`, :math:`D_1`, the thresholds :math:`L_0 \dots L_3` and
    T of Borovoy 1990 (§§2–7) as sympy formulas, each also in dimensionless form.

    The formulas are those of :func:`slopes` and :func:`thresholds` (with :math:`L_2` and the
    name :math:`l_8` corrected, see the errata), written once more symbolically;
    ``tests/test_models_manipulator.py`` evaluates them against :func:`slopes` /
    :func:`thresholds` on several plants.  Dimensionless form: time in units of τ, inertia in
    units of :math:`J_1` — :math:`J_2 = jJ_1`, :math:`\sigma = sJ_1/\tau` (the two numbers of
    :meth:`Plant.dimensionless`); :math:`\tau l_i`, :math:`\tau T`, :math:`\tau^2D_1/J_1^2`
    and :math:`L_i` then depend on :math:`j, s, \gamma_3` only.  The central line
    :math:`l_5` is the upper root of :math:`D = B^2 - 4AC = 0` on the rays
    :math:`\gamma_2 = l\gamma_1`: between :math:`l_4` and :math:`l_5` (3.2) has no real root,
    so no pair crosses the axis; above :math:`l_5` the two crossings :math:`K_\mp` exist.

    Returns
    -------
    dict of str to NamedQuantity
        In the order l1 … l8, D1, L0 … L3, T.

    Examples
    --------
    >>> q = named_quantities()
    >>> list(q)[:3], str(q["L1"].dimensionless)
    (['l1', 'l2', 'l3'], '(1 - j)/(1 + 1/s)')
    """
    import sympy as sp

    J1, J2, s_, t, g3 = sp.symbols("J_1 J_2 sigma tau gamma_3", positive=True)
    j, s = sp.symbols("j s", positive=True)
    d = J1 - J2
    E = d + J1 * g3
    D1 = s_ * g3 * (s_ * g3 + E / t)
    q = sp.sqrt(D1)
    T = 1 / t + (2 - J1 / J2) * s_ / J2
    rows = [
        ("l1", s_ / J2 + 1 / t, "§2", "(2.1) has an imaginary pair: the initial points cross"),
        ("l2", (1 + g3) * (s_ / J1 + 1 / t), "§2", "Ψ3 has an imaginary pair: the limit points"),
        ("l3", (1 + g3) * d / (E * t), "(3.3)", "B = 0"),
        ("l4", (1 + g3) * d * (E / t + 2 * s_ * g3 - 2 * q) / E**2, "(3.4)", "D = 0, lower root"),
        ("l5", (1 + g3) * d * (E / t + 2 * s_ * g3 + 2 * q) / E**2, "(3.4)",
         "D = 0, upper root: the central line, above it K₋ and K₊ exist"),
        ("l6", (1 + g3) * d * (2 * s_ / J2 + 1 / t) / E, "(5.1)", "2Aa2 = B"),
        ("l7", (1 + g3) * d * (2 * s_ / J1 + 1 / t) / E, "(5.2)", "2Ab2 = B"),
        ("l8", (1 + g3) * (s_ / J2 + 1 / t), "(5.5)", "K₊ = K₋ (printed as l3)"),
        ("D1", D1, "(3.4)", "the discriminant in l4, l5"),
        ("L0", -(1 - J2 / J1), "(7.2)", "second root of J1²D1 = d²σ² (negative)"),
        ("L1", (1 - J2 / J1) / (1 + J1 / (s_ * t)), "(7.2)", "l2 = l5 = l7"),
        ("L2", (J1 / J2 - 1) / (1 + J1 / (s_ * t)), "§7", "l1 = l2 (corrected)"),
        ("L3", (1 - J2 / J1) * J1 * s_ / (J2**2 * T), "(7.4)", "l1 = l5 = l6 (T > 0)"),
        ("T", T, "(7.4)", "sign decides whether L3 exists"),
    ]
    scale = {"D1": t**2 / J1**2, "T": t}
    # each quantity is homogeneous (a slope has the dimension of σ/J and of 1/τ), so
    # scale·q(J1, J2, σ, τ) = q(1, j, s, 1): the dimensionless form is a plain substitution
    unit = {J1: 1, J2: j, s_: s, t: 1}
    out = {}
    for name, e, where, meaning in rows:
        k = scale.get(name, t if name.startswith("l") else sp.Integer(1))
        out[name] = NamedQuantity(name, e, e.subs(unit), k, where, meaning)
    return out
