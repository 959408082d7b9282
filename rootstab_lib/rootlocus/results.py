"""Typed results of :class:`rootstab_lib.rootlocus.RootLocus`: critical points, the crossing
through infinity, asymptotes and stability intervals."""


from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any


# --------------------------------------------------------------------------------------------
# result records
# --------------------------------------------------------------------------------------------
@dataclass(frozen=True)
class CriticalPoint:
    r"""A point where a root of :math:`F` lies on the imaginary axis: :math:`F(\pm j\omega)=0`.

    Parameters
    ----------
    omega : float
        Critical frequency :math:`\omega_k \ge 0` (the roots are :math:`\pm j\omega_k`).
    rho : float
        Critical parameter :math:`\rho_k` (eqs. (6), (7), (9)).
    omega_exact, rho_exact : sympy.Expr or None
        Exact algebraic values (``Rational``, ``sqrt``, ``CRootOf``) when the family is exact.

    Examples
    --------
    >>> from rootstab_lib.rootlocus import RootLocus
    >>> RootLocus([1, 3, 2, 0], [1, 5]).critical_points()[1]       # example д), eq. (9)
    CriticalPoint(omega=sqrt(5), rho=3)
    >>> CriticalPoint(omega=2.0, rho=1.5).x
    4.0
    """

    omega: float
    rho: float
    omega_exact: Any = field(default=None, compare=False)
    rho_exact: Any = field(default=None, compare=False)

    @property
    def x(self) -> float:
        r""":math:`x = \omega^2`, the root of :math:`T(x)` (0 for the aperiodic crossing).

        Examples
        --------
        >>> CriticalPoint(omega=3.0, rho=1.0).x
        9.0
        """
        return self.omega**2

    def __repr__(self) -> str:
        if self.omega_exact is not None:
            return f"CriticalPoint(omega={self.omega_exact}, rho={self.rho_exact})"
        return f"CriticalPoint(omega={self.omega!r}, rho={self.rho!r})"


@dataclass(frozen=True)
class InfinityCrossing:
    r"""Class [n; n]: at :math:`\rho = -a_0/b_0` the degree drops and a root goes to infinity.

    The real root that passes through infinity changes the number of right-half-plane roots by
    one (see :meth:`RootLocus.infinity_crossing`).

    Parameters
    ----------
    rho : float
        :math:`-a_0/b_0`.
    rho_exact : sympy.Rational or None
        The exact value for an exact family.

    Examples
    --------
    >>> from rootstab_lib.rootlocus import RootLocus
    >>> RootLocus([1, 2], [1, 3]).infinity_crossing()
    InfinityCrossing(rho=-1.0, rho_exact=-1)
    """

    rho: float
    rho_exact: Any = field(default=None, compare=False)


@dataclass(frozen=True)
class Asymptotes:
    r"""Asymptotes of the root locus (the paper's eqs. (3), (4)).

    Parameters
    ----------
    centre : float or None
        :math:`a^* = (-a_1/a_0 + b_1/b_0)/(n-m)` (eq. (3)); None for m = n (no asymptotes).
    centre_exact : sympy.Rational or None
        The exact centre for an exact family.
    angles_positive, angles_negative : tuple of float
        Angles (radians, in :math:`[0, 2\pi)`) of the :math:`n-m` asymptotes for ρ > 0 and for
        ρ < 0.  For large :math:`|p|`, :math:`F = 0` reads :math:`p^{n-m} \approx
        -\rho b_0/a_0`, so the angles are :math:`(2k+1)\pi/(n-m)` when
        :math:`\rho b_0/a_0 > 0` and :math:`2k\pi/(n-m)` when :math:`\rho b_0/a_0 < 0`; the
        paper's eq. (4), :math:`N\pi/(n-m)`, lists both signs together.

    Examples
    --------
    >>> from rootstab_lib.rootlocus import RootLocus
    >>> a = RootLocus([1, 6, 11, 6], [1, 0]).asymptotes()       # class [3; 1]
    >>> a.centre, a.degrees(1), a.degrees(-1)
    (-3.0, (90.0, 270.0), (0.0, 180.0))
    """

    centre: float | None
    centre_exact: Any
    angles_positive: tuple[float, ...]
    angles_negative: tuple[float, ...]

    def degrees(self, sign: int = 1) -> tuple[float, ...]:
        """The asymptote angles in degrees.

        Parameters
        ----------
        sign : {1, -1}
            1 for ρ > 0 (``angles_positive``), -1 for ρ < 0 (``angles_negative``).

        Returns
        -------
        tuple of float
            The angles in degrees, in [0, 360).

        Raises
        ------
        ValueError
            ``sign`` not 1 or -1.

        Examples
        --------
        >>> Asymptotes(None, None, (math.pi,), (0.0,)).degrees(1)
        (180.0,)
        """
        if sign not in (1, -1):
            raise ValueError(f"sign: must be 1 or -1, got {sign!r}")
        ang = self.angles_positive if sign == 1 else self.angles_negative
        return tuple(math.degrees(a) for a in ang)


def _fmt_exact(v: Any) -> str:
    return str(v)


@dataclass(frozen=True)
class StabilityInterval:
    r"""An open interval ``(lower, upper)`` of ρ on which F is Hurwitz.

    ``lower``/``upper`` are exact (``sympy`` Rational, algebraic ``CRootOf``, ``±oo``) for an
    exact family, floats otherwise; ``lower_float``/``upper_float`` are float views.
    ``rho in interval`` tests ``lower < rho < upper``.

    Parameters
    ----------
    lower, upper : sympy.Expr or float
        The open ends (the critical values :math:`\rho_k` of eq. (9), or ±∞).

    Examples
    --------
    >>> from rootstab_lib.rootlocus import RootLocus
    >>> iv = RootLocus([1, 3, 2, 0], [1, 5]).stability_intervals()[0]   # example д)
    >>> iv, iv.upper_float, 1 in iv, 4 in iv
    (StabilityInterval(lower=0, upper=3), 3.0, True, False)
    """

    lower: Any
    upper: Any

    @property
    def lower_float(self) -> float:
        """``lower`` as a float (``-inf`` for -∞).

        Examples
        --------
        >>> import sympy
        >>> StabilityInterval(-sympy.oo, sympy.Integer(3)).lower_float
        -inf
        """
        return float(self.lower)

    @property
    def upper_float(self) -> float:
        """``upper`` as a float (``inf`` for +∞).

        Examples
        --------
        >>> import sympy
        >>> StabilityInterval(sympy.Integer(0), sympy.sqrt(2)).upper_float
        1.4142135623730951
        """
        return float(self.upper)

    def __contains__(self, rho: object) -> bool:
        return bool(self.lower < rho < self.upper)  # type: ignore[operator]

    def __repr__(self) -> str:
        return f"StabilityInterval(lower={_fmt_exact(self.lower)}, upper={_fmt_exact(self.upper)})"


