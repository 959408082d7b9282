"""The three-mass plant and the controller formulas (5) (Koryukin & Voevoda 2014, eqs. (1)–(5)).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from rootstab_lib.validation import in_supported_range, instance, real_array, real_scalar

__all__ = [
    "shape_parameter_t",
    "ThreeMassPlant",
    "recover_controller",
    "links_residual",
]



def _positive_entries(value: Any, name: str, ndim: int | None = None) -> np.ndarray:
    """``value`` as a float array of finite, positive entries in the supported range (the
    wording of :mod:`rootstab_lib.validation`); a scalar or a string is a ``TypeError``."""
    if isinstance(value, (str, bytes)) or np.ndim(value) == 0:
        raise TypeError(f"{name}: must be a sequence of 3 positive numbers (got "
                        f"{type(value).__name__})")
    a = real_array(value, name, ndim=ndim)
    if a.shape[-1] != 3:
        raise ValueError(f"{name}: must have exactly 3 entries (mass 1 nearest the base) "
                         f"(got shape {a.shape})")
    if np.any(a <= 0):
        raise ValueError(f"{name}: entries must be positive (physical) (got {a.tolist()})")
    return in_supported_range(a, name)


def _check_triple(value: Any, name: str) -> tuple[float, float, float]:
    a = _positive_entries(value, name, ndim=1)
    return float(a[0]), float(a[1]), float(a[2])


@dataclass(frozen=True)
class ThreeMassPlant:
    """A three-mass plant, force on mass 1, output mass 3 (eqs. (1)–(3) of the paper).

    Parameters
    ----------
    masses, stiffnesses : sequence of 3 positive floats
        :math:`m_1, m_2, m_3` and :math:`k_1, k_2, k_3`, mass 1 nearest the base.

    Examples
    --------
    >>> pl = ThreeMassPlant([1, 1, 1], [1, 1, 1])
    >>> pl.p, pl.a, pl.b, pl.t
    ((1.0, 1.0, 1.0, 1.0, 1.0), 5.0, 6.0, 0.24)
    >>> pl.denominator.tolist(), pl.gain
    ([1.0, 0.0, 5.0, 0.0, 6.0, 0.0, 1.0], 1.0)
    """

    masses: tuple[float, float, float]
    stiffnesses: tuple[float, float, float]

    def __init__(self, masses: Sequence[float], stiffnesses: Sequence[float]) -> None:
        object.__setattr__(self, "masses", _check_triple(masses, "masses"))
        object.__setattr__(self, "stiffnesses", _check_triple(stiffnesses, "stiffnesses"))

    @property
    def n(self) -> tuple[float, float, float]:
        """Inverse masses :math:`n_i = 1/m_i`."""
        m1, m2, m3 = self.masses
        return 1 / m1, 1 / m2, 1 / m3

    @property
    def p(self) -> tuple[float, float, float, float, float]:
        """:math:`(p_0, \\dots, p_4) = (n_2k_2, n_1k_1, n_3k_3, n_2k_3, n_1k_2)`."""
        n1, n2, n3 = self.n
        k1, k2, k3 = self.stiffnesses
        return n2 * k2, n1 * k1, n3 * k3, n2 * k3, n1 * k2

    @property
    def a(self) -> float:
        """:math:`a = p_0 + p_1 + p_2 + p_3 + p_4`, the :math:`s^4` coefficient of D_ob."""
        return float(sum(self.p))

    @property
    def b(self) -> float:
        """:math:`b = p_0p_1 + p_0p_2 + p_2p_4 + p_3p_1 + p_3p_4 + p_2p_1` (:math:`s^2` of D_ob)."""
        p0, p1, p2, p3, p4 = self.p
        return p0 * p1 + p0 * p2 + p2 * p4 + p3 * p1 + p3 * p4 + p2 * p1

    @property
    def t(self) -> float:
        """The one shape parameter :math:`t = b/a^2 \\in (0, 1/3)`."""
        return self.b / self.a**2

    @property
    def gain(self) -> float:
        """:math:`N_{ob} = p_2p_0n_1`."""
        p0, _, p2, _, _ = self.p
        return p2 * p0 * self.n[0]

    @property
    def denominator(self) -> np.ndarray:
        """:math:`D_{ob} = s^6 + as^4 + bs^2 + p_0p_1p_2` (highest power first)."""
        p0, p1, p2, _, _ = self.p
        return np.array([1.0, 0.0, self.a, 0.0, self.b, 0.0, p0 * p1 * p2])

    @property
    def numerator(self) -> np.ndarray:
        """:math:`N_{ob}`, the numerator of :math:`x_3/u_1`, as a 1-entry array (:attr:`gain`)."""
        return np.array([self.gain])

    @classmethod
    def from_p(cls, p: Sequence[float], n1: float) -> ThreeMassPlant:
        """The plant with given :math:`p_0, \\dots, p_4` and :math:`n_1`, by eq. (3).

        Parameters
        ----------
        p : sequence of 5 floats
            :math:`p_0, \\dots, p_4` (eq. (3)), finite and > 0.
        n1 : float
            :math:`n_1 = 1/m_1`, finite and > 0.

        Returns
        -------
        ThreeMassPlant
            The plant with these :math:`p_i` and :math:`n_1`.

        Raises
        ------
        ValueError
            If a number is not finite and positive.

        Examples
        --------
        >>> ThreeMassPlant.from_p((1, 1, 1, 1, 1), 1.0).masses
        (1.0, 1.0, 1.0)
        """
        pa = real_array(p, "p", ndim=1)
        if pa.shape != (5,):
            raise ValueError(f"p: need 5 numbers p0..p4 (got {pa.size})")
        p0, p1, p2, p3, p4 = pa.tolist()
        n1 = real_scalar(n1, "n1")
        if not all(v > 0 for v in (p0, p1, p2, p3, p4, n1)):
            raise ValueError("p, n1: must be finite positive numbers")
        k1, k2, k3 = p1 / n1, p4 / n1, p3 * p4 / (p0 * n1)
        n2, n3 = p0 * n1 / p4, p2 * p0 * n1 / (p3 * p4)
        return cls([1 / n1, 1 / n2, 1 / n3], [k1, k2, k3])

    def closed_loop(self, controller_num: Sequence[float],
                    controller_den: Sequence[float]) -> np.ndarray:
        """:math:`f = D_{ob}D_c + N_{ob}N_c` for :math:`N_c = [b_3, b_2, b_1, b_0]`,
        :math:`D_c = [1, c_2, c_1, c_0]` (the polynomial printed before (5)).

        Parameters
        ----------
        controller_num : sequence of 4 floats
            :math:`N_c = [b_3, b_2, b_1, b_0]`.
        controller_den : sequence of 4 floats
            :math:`D_c = [1, c_2, c_1, c_0]`, monic.

        Returns
        -------
        numpy.ndarray
            The 10 coefficients of f, highest power first.

        Raises
        ------
        ValueError
            If a controller is not 4 finite coefficients or the denominator is not monic.

        Examples
        --------
        >>> ThreeMassPlant([1, 1, 1], [1, 1, 1]).closed_loop([0, 0, 0, 0], [1, 0, 0, 0]).tolist()
        [1.0, 0.0, 5.0, 0.0, 6.0, 0.0, 1.0, 0.0, 0.0, 0.0]
        """
        num = real_array(controller_num, "controller_num")
        den = real_array(controller_den, "controller_den")
        if num.shape != (4,) or den.shape != (4,):
            raise ValueError("controller_num, controller_den: need 4 coefficients each "
                             "(b3, b2, b1, b0) and (1, c2, c1, c0)")
        if den[0] != 1.0:
            raise ValueError("controller_den: must be monic (c3 = 1)")
        return np.polyadd(np.polymul(self.denominator, den), self.gain * num)

    def family(self) -> Any:
        """The closed-loop polynomials as an affine family of the controller parameters
        :math:`\\theta = (b_3, b_2, b_1, b_0, c_2, c_1, c_0)`
        (:class:`rootstab_lib.abscissa.AffinePolynomialFamily`).

        Returns
        -------
        rootstab_lib.abscissa.AffinePolynomialFamily
            f as ``offset + basis @ theta`` with the parameter names ``b3, ..., c0``.

        Examples
        --------
        >>> ThreeMassPlant([1, 1, 1], [1, 1, 1]).family().names
        ('b3', 'b2', 'b1', 'b0', 'c2', 'c1', 'c0')
        """
        from rootstab_lib.abscissa import AffinePolynomialFamily

        offset = self.closed_loop([0, 0, 0, 0], [1, 0, 0, 0])
        cols = []
        for k in range(4):
            e = np.zeros(4)
            e[k] = 1.0
            cols.append(self.closed_loop(e, [1, 0, 0, 0]) - offset)
        for k in range(1, 4):
            e = np.zeros(4)
            e[0] = 1.0
            e[k] = 1.0
            cols.append(self.closed_loop([0, 0, 0, 0], e) - offset)
        return AffinePolynomialFamily(offset, np.column_stack(cols),
                                      names=("b3", "b2", "b1", "b0", "c2", "c1", "c0"))


def recover_controller(plant: ThreeMassPlant, f: Sequence[float]
                       ) -> tuple[np.ndarray, np.ndarray]:
    """The controller whose closed loop with ``plant`` is ``f``: formulas (5) of the paper.

    ``f = [1, K8, ..., K0]``.  Returns ``(num, den)`` = ``([b3, b2, b1, b0], [1, c2, c1, c0])``.
    Correct because the 9 coefficient equations are linear and triangular in
    :math:`c_2, c_1, c_0, b_3, \\dots, b_0`; the two remaining equations are the links
    (:func:`links_residual`), which ``f`` must satisfy for the controller to reproduce it.

    Parameters
    ----------
    plant : ThreeMassPlant
        The plant.
    f : sequence of 10 floats
        ``[1, K8, ..., K0]``, monic.

    Returns
    -------
    tuple of numpy.ndarray
        ``(num, den)`` = ``([b3, b2, b1, b0], [1, c2, c1, c0])``.

    Raises
    ------
    ValueError
        If ``f`` is not 10 finite coefficients with leading 1.

    Examples
    --------
    >>> from rootstab_lib.models.three_mass import max_stability_degree
    >>> r = max_stability_degree([1, 1, 1], [1, 1, 1])
    >>> num, den = recover_controller(r.plant, r.closed_loop)
    >>> bool(np.allclose(num, r.controller_num))
    True
    """
    instance(plant, ThreeMassPlant, "plant")
    f = real_array(f, "f")
    if f.shape != (10,):
        raise ValueError("f: need 10 finite coefficients [1, K8, ..., K0]")
    if f[0] != 1.0:
        raise ValueError("f: must be monic")
    K = f[::-1]  # K[m] is the coefficient of s^m
    a, b = plant.a, plant.b
    p0, p1, p2, _, _ = plant.p
    P, N = p0 * p1 * p2, plant.gain
    c2 = K[8]
    c1 = -a + K[7]
    c0 = -a * K[8] + K[6]
    b3 = (-P + a * b - b * K[7] + K[3]) / N
    b2 = (-K[8] * P + a * b * K[8] - b * K[6] + K[2]) / N
    b1 = (a * P - K[7] * P + K[1]) / N
    b0 = (a * K[8] * P - K[6] * P + K[0]) / N
    return np.array([b3, b2, b1, b0]), np.array([1.0, c2, c1, c0])


def links_residual(plant: ThreeMassPlant, f: Sequence[float]) -> tuple[float, float]:
    """The two links of the paper, :math:`a^2-b-aK_7+K_5` and :math:`(a^2-b)K_8-aK_6+K_4`.

    Parameters
    ----------
    plant : ThreeMassPlant
        The plant.
    f : sequence of 10 floats
        ``[1, K8, ..., K0]``.

    Returns
    -------
    tuple of float
        Both residuals (zero for a polynomial reachable by a 3/3 controller).

    Raises
    ------
    ValueError
        If ``f`` has fewer than 10 coefficients.

    Examples
    --------
    >>> from rootstab_lib.models.three_mass import max_stability_degree
    >>> r = max_stability_degree([1, 1, 1], [1, 1, 1])
    >>> [bool(abs(v) < 1e-12) for v in links_residual(r.plant, r.closed_loop)]
    [True, True]
    """
    instance(plant, ThreeMassPlant, "plant")
    f = real_array(f, "f", ndim=1)
    if f.size < 10:
        raise ValueError(f"f: need 10 coefficients [1, K8, ..., K0] (got {f.size})")
    K = f[::-1]
    a, b = plant.a, plant.b
    return (a * a - b - a * K[7] + K[5], (a * a - b) * K[8] - a * K[6] + K[4])




def shape_parameter_t(masses: Any, stiffnesses: Any) -> np.ndarray:
    r"""The shape parameter :math:`t = b/a^2` of many plants at once (vectorised).

    The same arithmetic as :attr:`ThreeMassPlant.t` (eq. (3): :math:`p_0 = n_2k_2`,
    :math:`p_1 = n_1k_1`, :math:`p_2 = n_3k_3`, :math:`p_3 = n_2k_3`, :math:`p_4 = n_1k_2`,
    :math:`a = \sum p_i`, :math:`b = p_0p_1 + p_0p_2 + p_2p_4` :math:`{} + p_3p_1 + p_3p_4 +
    p_2p_1`), elementwise, so each
    entry equals ``ThreeMassPlant(masses[i], stiffnesses[i]).t`` to the last bit.

    Parameters
    ----------
    masses, stiffnesses : array_like, shape (..., 3)
        :math:`m_1, m_2, m_3` and :math:`k_1, k_2, k_3` of each plant (mass 1 nearest the
        base), finite and > 0.

    Returns
    -------
    ndarray, shape (...)
        t of each plant; in (0, 1/3) up to rounding (:func:`t_range_identity`).

    Raises
    ------
    TypeError
        If an argument is not numeric.
    ValueError
        If the shapes differ, the last axis is not 3, or an entry is not finite and > 0.

    Examples
    --------
    >>> shape_parameter_t([[1, 1, 1], [2, 3, 5]], [[1, 1, 1], [7, 11, 13]]).round(6).tolist()
    [0.24, 0.220655]
    """
    m, k = (_positive_entries(v, name) for name, v in
            (("masses", masses), ("stiffnesses", stiffnesses)))
    if m.shape != k.shape:
        raise ValueError(f"stiffnesses: shape {k.shape} differs from masses' {m.shape}")
    n1, n2, n3 = 1 / m[..., 0], 1 / m[..., 1], 1 / m[..., 2]
    k1, k2, k3 = k[..., 0], k[..., 1], k[..., 2]
    p0, p1, p2, p3, p4 = n2 * k2, n1 * k1, n3 * k3, n2 * k3, n1 * k2
    a = p0 + p1 + p2 + p3 + p4
    b = p0 * p1 + p0 * p2 + p2 * p4 + p3 * p1 + p3 * p4 + p2 * p1
    return b / a**2
