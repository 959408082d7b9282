r"""Parameters of the robot-equilibrist on a cylinder: §7 and the abbreviations of §1–§4.

:class:`RobotParams` holds the fifteen parameters of Golubev 2003 with their units (defaults
= the numerical example of §7) and computes, as properties, the abbreviations the paper
introduces: :math:`z'_c, \kappa` of (1.3), :math:`b, c, d, e, a_{\alpha\alpha}, \dots,
\Delta, \Delta_0` of (2.2), :math:`\bar z'_c` of criterion (4.6) and :math:`j = J_m/J_u` of
:math:`f(\gamma)` (§1).

Every field is validated on construction by :func:`rootstab_lib.validation.physical_fields`
(finite, in its physical range, in the supported range), so every function of the package can
rely on a valid record; the functions check ``params`` with
:func:`rootstab_lib.validation.instance`.

Examples
--------
>>> p = RobotParams()
>>> round(p.zc, 6), round(p.zc_bar, 6)        # criterion (4.6): z'_c > bar z'_c
(0.82, 0.272222)
"""

from __future__ import annotations

from dataclasses import dataclass, replace
from typing import Any

import numpy as np

from rootstab_lib.validation import physical_fields, real_array

__all__ = ["RobotParams"]


def _gains(gains: Any) -> np.ndarray:
    """The validator of ``gains``: 5 finite numbers k1…k5 (wording of
    :mod:`rootstab_lib.validation`)."""
    k = real_array(gains, "gains").ravel()
    if k.shape != (5,):
        raise ValueError(f"gains: need 5 finite numbers k1..k5 (got {k.size})")
    return k


@dataclass(frozen=True)
class RobotParams:
    r"""Parameters of the robot; defaults are those of §7 of Golubev 2003 (SI units).

    Frozen and validated on construction; the abbreviations of (1.3), (2.2) and (4.6) are
    properties (``zc``, ``kappa``, ``b``, ``c``, ``d``, ``e``, ``a_aa``, ``a_ab``, ``a_bb``,
    ``a_pp``, ``a_ap``, ``Delta``, ``Delta0``, ``zc_bar``, ``j``).

    Parameters
    ----------
    l : float
        Height (m) of the flywheel centre B above the board.
    m0 : float
        Cylinder mass (kg).
    c1 : float
        Motor torque constant (N·m/V) of (4.1); §7 prints −0.8.  Nonzero.
    J_m : float
        Flywheel central moment (kg·m²).
    R : float
        Cylinder radius (m).
    M : float
        Board + rod mass (kg).
    c2 : float
        Back-EMF (damping) coefficient (N·m·s) of (4.1); ``>= 0``.
    J : float
        Board + rod central moment (kg·m²).
    a : float
        Height (m) of their centre of mass C.
    m : float
        Flywheel mass (kg).
    J_u : float
        Rotor moment (kg·m²).
    J_0 : float
        Cylinder central moment (kg·m²).
    gamma : float
        Gear ratio flywheel → rotor (1); not :math:`\gamma^* = -J_m/J_u`.
    u0 : float
        Voltage limit (V) of (4.5).
    g : float
        Gravity (m/s²); §7 does not say which value, 9.8 reproduces its printed digits.

    Raises
    ------
    TypeError
        A field that is not a real number (``bool`` and ``str`` included), naming it.
    ValueError
        A non-finite or non-physical value (non-positive lengths, masses, moments, ``u0``,
        ``g``; negative ``c2``; ``c1 = 0``), a value out of the supported range
        (:data:`rootstab_lib.validation.SUPPORTED_RANGE`), or ``gamma = -J_m/J_u`` (then
        :math:`a_{\alpha\varphi} = 0`: the flywheel has no influence on the tilt — the paper's
        :math:`\gamma^*`, §1).

    Examples
    --------
    >>> RobotParams().a_pp, RobotParams().a_ap
    (0.04, 0.029)
    >>> RobotParams(R=-1)
    Traceback (most recent call last):
    ...
    ValueError: R: must be finite and > 0 (got -1.0)
    """

    l: float = 1.0
    m0: float = 3.0
    c1: float = -0.8
    J_m: float = 0.03
    R: float = 0.05
    M: float = 2.0
    c2: float = 0.76
    J: float = 0.297
    a: float = 0.55
    m: float = 3.0
    J_u: float = 1e-4
    J_0: float = 3.75e-3
    gamma: float = -10.0
    u0: float = 12.0
    g: float = 9.8

    def __post_init__(self) -> None:
        physical_fields(self, positive=("l", "m0", "J_m", "R", "M", "J", "a", "m", "J_u", "J_0",
                                        "u0", "g"),
                        nonnegative=("c2",), nonzero=("c1",))
        # The kinetic matrix is positive definite (Delta > 0, Delta0 > 0); when the parameters'
        # scales are so far apart that float arithmetic cancels a determinant to (almost) 0,
        # the model is out of the supported range (every formula of (2.2)-(4.4) divides by it).
        for name, det, scale in (("Delta", self.Delta, self.a_aa * self.a_bb),
                                 ("Delta0", self.Delta0, self.a_pp * self.Delta)):
            if not det > 1e-8 * scale:
                raise ValueError(f"params: the kinetic determinant {name} = {det:g} cancels in "
                                 "float arithmetic; the parameter values are out of the "
                                 "supported range (scales too far apart)")
        if abs(self.a_ap) <= 1e-12 * (self.J_m + abs(self.gamma) * self.J_u):
            raise ValueError(f"gamma: gamma = -J_m/J_u = {self.gamma} makes a_alpha_phi = 0 "
                             "(the flywheel loses its influence on alpha, beta)")

    def replace(self, **kw: Any) -> RobotParams:
        """A copy with some fields changed (validated as on construction).

        Parameters
        ----------
        **kw : float
            New values of fields, by name.

        Returns
        -------
        RobotParams

        Raises
        ------
        TypeError, ValueError
            As :class:`RobotParams` (an unknown field name is a ``TypeError``).

        Examples
        --------
        >>> RobotParams().replace(c2=0.0).c2
        0.0
        """
        return replace(self, **kw)

    # --- the abbreviations of (1.3), (2.2)
    @property
    def zc(self) -> float:
        """Height z'_c = (aM + lm)/(M + m), height of the centre of mass above the board, (1.3)."""
        return (self.a * self.M + self.l * self.m) / (self.M + self.m)

    @property
    def b(self) -> float:
        """Abbreviation b = R(M+m)(R + z'_c) of (2.2)."""
        return self.R * (self.M + self.m) * (self.R + self.zc)

    @property
    def c(self) -> float:
        """Abbreviation c = (M+m)R² of (2.2)."""
        return (self.M + self.m) * self.R ** 2

    @property
    def e(self) -> float:
        """Abbreviation e = J_0 + m_0R² of (2.2)."""
        return self.J_0 + self.m0 * self.R ** 2

    @property
    def d(self) -> float:
        """Abbreviation d = Ma² + ml² + J + J_m + J_u + e of (2.2)."""
        return (self.M * self.a ** 2 + self.m * self.l ** 2 + self.J + self.J_m + self.J_u
                + self.e)

    @property
    def kappa(self) -> float:
        """Abbreviation κ = R(M+m)(2R + z'_c) of (1.3) (printed ``k`` by the OCR); κ = b + c."""
        return self.R * (self.M + self.m) * (2 * self.R + self.zc)

    @property
    def a_aa(self) -> float:
        """Kinetic coefficient a_αα = 4b + d of (2.2)."""
        return 4 * self.b + self.d

    @property
    def a_ab(self) -> float:
        """Kinetic coefficient a_αβ = 2(b + c) + e of (2.2)."""
        return 2 * (self.b + self.c) + self.e

    @property
    def a_bb(self) -> float:
        """Kinetic coefficient a_ββ = 4c + e of (2.2)."""
        return 4 * self.c + self.e

    @property
    def a_pp(self) -> float:
        """Kinetic coefficient a_φφ = J_m + γ²J_u of (2.2)."""
        return self.J_m + self.gamma ** 2 * self.J_u

    @property
    def a_ap(self) -> float:
        """Kinetic coefficient a_αφ = J_m + γJ_u of (2.2)."""
        return self.J_m + self.gamma * self.J_u

    @property
    def Delta(self) -> float:
        """Δ = a_αα a_ββ − a_αβ² of (2.2)."""
        return self.a_aa * self.a_bb - self.a_ab ** 2

    @property
    def Delta0(self) -> float:
        """Δ0 = a_φφ Δ − a_αφ² a_ββ of (2.2) (the determinant of the kinetic matrix)."""
        return self.a_pp * self.Delta - self.a_ap ** 2 * self.a_bb

    @property
    def zc_bar(self) -> float:
        """Critical height bar z'_c = R[1 + 4R²(M+m)/(J_0 + m_0R²)] of criterion (4.6)."""
        return self.R * (1 + 4 * self.R ** 2 * (self.M + self.m) / self.e)

    @property
    def j(self) -> float:
        """Inertia ratio j = J_m / J_u of f(γ)."""
        return self.J_m / self.J_u
