"""The one-parameter family F(p) = Φ(p) + ρΨ(p) (eq. (1) of Bendrikov & Fonseca Araujo 1971):
:class:`RootLocus`, with its exact (sympy) and float (numpy) paths."""


from __future__ import annotations

import math
from fractions import Fraction
from typing import Any

import mpmath
import numpy as np
import sympy as sp
from scipy.optimize import linear_sum_assignment

from rootstab_lib.poly import (
    count_rhp_roots,
    is_hurwitz,
    is_hurwitz_batch,
)
from rootstab_lib.rootlocus import _crossings
from rootstab_lib.rootlocus._common import (
    _DPS,
    _P,
    _X,
    _batch_roots,
    _coeff_list,
    _even_odd,
    _mpf_to_fraction,
    _scalar,
    _simplest_between,
    _sort_nan_last,
    _t_ascending,
    _to_fraction,
)
from rootstab_lib.rootlocus._tf import _is_transfer_function, _tf_coeffs
from rootstab_lib.rootlocus.results import (
    Asymptotes,
    CriticalPoint,
    InfinityCrossing,
    StabilityInterval,
)
from rootstab_lib.validation import real_array


# --------------------------------------------------------------------------------------------
# the family
# --------------------------------------------------------------------------------------------
class RootLocus:
    r"""The one-parameter family :math:`F(p) = \Phi(p) + \rho\Psi(p)` (the paper's eq. (1)).

    Parameters
    ----------
    phi : sequence of real numbers, numpy array, sympy Poly, or a python-control TransferFunction
        Coefficients :math:`a_0, \dots, a_n` of :math:`\Phi`, highest power first.  ints,
        ``Fraction`` and sympy Rationals keep the family exact; any float makes it a float
        family.  A SISO ``TransferFunction`` G (with ``psi`` omitted) gives the family
        ``den + ρ num`` (see :meth:`from_transfer_function`).
    psi : sequence of real numbers, numpy array or sympy Poly
        Coefficients :math:`b_0, \dots, b_m` of :math:`\Psi`, :math:`m \le n`.
    exact : bool, optional
        Force exact arithmetic (floats are then taken as the exact binary rationals they are)
        or float arithmetic.  Default: exact iff every coefficient is exact.

    Raises
    ------
    TypeError
        Non-numeric, complex or boolean coefficients, or a wrong container type.
    ValueError
        Empty input, NaN/inf, zero leading coefficient, Ψ ≡ 0, deg Ψ > deg Φ, deg Φ < 1.

    Examples
    --------
    The paper's [12; 0] example, eq. (15):

    >>> import math
    >>> phi = [1]
    >>> for k in range(12):
    ...     phi = [c + k * d for c, d in zip(phi + [0], [0] + phi)]   # multiply by (p + k)
    >>> rl = RootLocus(phi, [1])
    >>> rl.degrees
    (12, 0)
    >>> rl.critical_frequency_polynomial(monic=True)[:3]          # eq. (16), first terms
    [1, -495, 39963]
    >>> [round(pt.omega, 3) for pt in rl.critical_points()]
    [0.0, 0.538, 1.97, 4.293, 8.554, 19.981]
    >>> iv = rl.stability_intervals()
    >>> len(iv), iv[0].lower, round(iv[0].upper_float / 1e6, 3)
    (1, 0, 26.406)
    """

    def __init__(self, phi: Any, psi: Any = None, *, exact: bool | None = None) -> None:
        if _is_transfer_function(phi):
            if psi is not None:
                raise TypeError("psi: must be omitted when phi is a TransferFunction")
            den, num = _tf_coeffs(phi)
            phi, psi = den, num
        elif psi is None:
            raise TypeError("psi: missing (give Psi's coefficients, or a TransferFunction as phi)")
        if _is_transfer_function(psi):
            raise TypeError("psi: a TransferFunction is accepted only as the single argument")
        if exact is not None and not isinstance(exact, bool):
            raise TypeError(f"exact: must be a bool or None, got {type(exact).__name__}")
        a, ea = _coeff_list(phi, "phi")
        b, eb = _coeff_list(psi, "psi")
        if len(a) < 2:
            raise ValueError("phi: degree of Phi must be >= 1 (a constant has no roots)")
        if len(b) > len(a):
            raise ValueError(
                f"psi: deg Psi = {len(b) - 1} exceeds deg Phi = {len(a) - 1} "
                "(class [n; m] needs m <= n)"
            )
        self._exact = (ea and eb) if exact is None else exact
        if self._exact:
            self._a = [v if not isinstance(v, float) else sp.Rational(Fraction(v)) for v in a]
            self._b = [v if not isinstance(v, float) else sp.Rational(Fraction(v)) for v in b]
        else:
            self._a = [float(v) for v in a]
            self._b = [float(v) for v in b]
        self._af = np.array([float(v) for v in a])
        self._bf = np.array([float(v) for v in b])
        self._cache: dict[str, Any] = {}

    # ---------------------------------------------------------------- constructors / basics
    @classmethod
    def from_transfer_function(cls, G: Any, *, exact: bool | None = None) -> RootLocus:
        r"""The closed-loop family :math:`\mathrm{den}(p) + \rho\,\mathrm{num}(p)` of a SISO G.

        With ρ > 0 this is the characteristic polynomial of negative feedback ``1 + ρG = 0``
        (python-control's convention in ``root_locus_map``/``stability_margins``).

        Parameters
        ----------
        G : control.TransferFunction
            Continuous-time, SISO, proper (deg num <= deg den).
        exact : bool, optional
            python-control stores floats; ``exact=True`` converts them to the exact binary
            rationals they are (integer-valued coefficients become integers).

        Returns
        -------
        RootLocus
            The family with Φ = den and Ψ = num.

        Raises
        ------
        TypeError
            If ``G`` is not a python-control ``TransferFunction``.
        ValueError
            If ``G`` is not SISO, not continuous-time or not proper.

        Examples
        --------
        >>> import control
        >>> rl = RootLocus.from_transfer_function(control.tf([1, 5], [1, 3, 2, 0]), exact=True)
        >>> rl.stability_intervals()
        [StabilityInterval(lower=0, upper=3)]
        """
        if not _is_transfer_function(G):
            raise TypeError(
                f"G: expected a python-control TransferFunction, got {type(G).__name__}"
            )
        den, num = _tf_coeffs(G)
        return cls(den, num, exact=exact)

    @classmethod
    def from_tf(cls, num: Any, den: Any = None, *, exact: bool | None = None) -> RootLocus:
        r"""The gain family of the loop :math:`1 + K\,\mathrm{num}(p)/\mathrm{den}(p) = 0`.

        ``num, den`` are given as ``control.tf(num, den)`` takes them (highest power first),
        so nobody has to remember that the family :math:`F = \Phi + \rho\Psi` of eq. (1) of
        Bendrikov 1971 has :math:`\Phi` = den and :math:`\Psi` = num, ρ = K > 0 being
        negative feedback.  A SISO transfer-function object (anything with ``.num`` and
        ``.den``: python-control's or scipy.signal's ``TransferFunction``) may be passed alone
        as ``num``.  Why this is the family: :math:`1 + K n/d = 0 \iff d + K n = 0` wherever
        :math:`d \ne 0`, and the closed-loop poles are the roots of :math:`d + K n`.

        Parameters
        ----------
        num : sequence of real numbers, or a SISO transfer-function object
            Numerator coefficients (highest power first); or the transfer function itself,
            with ``den`` omitted.  Exact numbers (ints, ``Fraction``) keep the family exact.
        den : sequence of real numbers
            Denominator coefficients (highest power first), degree >= deg num (proper loop).
        exact : bool, optional
            As in :class:`RootLocus` (a transfer-function object stores floats;
            ``exact=True`` takes them as the exact binary rationals they are).

        Returns
        -------
        RootLocus
            The family with :math:`\Phi` = den, :math:`\Psi` = num.

        Raises
        ------
        TypeError
            ``den`` missing for coefficient lists, ``den`` given with a transfer-function
            object, non-numeric coefficients.
        ValueError
            Empty, NaN/inf or nested (MIMO) coefficients, a zero leading coefficient, an
            identically zero numerator, an improper loop (deg num > deg den), a MIMO or
            discrete-time transfer-function object.

        Examples
        --------
        Example д) of the paper as a loop: :math:`K(p + 5)/(p^3 + 3p^2 + 2p)`, stable for
        0 < K < 3 (the gain margin 3, at ω = √5):

        >>> rl = RootLocus.from_tf([1, 5], [1, 3, 2, 0])
        >>> rl.phi, rl.psi
        ((1, 3, 2, 0), (1, 5))
        >>> rl.stability_intervals()
        [StabilityInterval(lower=0, upper=3)]
        >>> import control
        >>> RootLocus.from_tf(control.tf([1, 5], [1, 3, 2, 0])).critical_points()[1].omega ** 2
        5.0...
        """
        if den is None:
            if hasattr(num, "num") and hasattr(num, "den"):
                d, n = _tf_coeffs(num, "num")
                return cls(d, n, exact=exact)
            raise TypeError("den: missing (give num and den, or a transfer function as num)")
        for name, v in (("num", num), ("den", den)):
            if hasattr(v, "num") and hasattr(v, "den"):
                raise TypeError(f"{name}: a transfer function is accepted only alone, as num")
            if isinstance(v, list | tuple | np.ndarray) and any(
                    isinstance(e, list | tuple | np.ndarray) for e in v):
                raise ValueError(f"{name}: must be one coefficient list (SISO); "
                                 "nested lists describe a MIMO system")
        a, _ = _coeff_list(den, "den")
        b, _ = _coeff_list(num, "num")
        if len(b) > len(a):
            raise ValueError(f"num: improper loop, deg num = {len(b) - 1} > deg den = "
                             f"{len(a) - 1}")
        if len(a) < 2:
            raise ValueError("den: degree must be >= 1 (a constant den has no poles)")
        return cls(den, num, exact=exact)

    @property
    def degrees(self) -> tuple[int, int]:
        """The class ``(n, m)``: degrees of Φ and Ψ.

        Examples
        --------
        >>> RootLocus([1, 3, 2, 0], [1, 5]).degrees
        (3, 1)
        """
        return len(self._a) - 1, len(self._b) - 1

    @property
    def exact(self) -> bool:
        """Whether the family is handled in exact (rational) arithmetic.

        Examples
        --------
        >>> RootLocus([1, 3, 2, 0], [1, 5]).exact, RootLocus([1.0, 3, 2, 0], [1, 5]).exact
        (True, False)
        """
        return self._exact

    @property
    def phi(self) -> tuple[Any, ...]:
        """Coefficients of Φ (sympy Rationals if exact, floats otherwise).

        Examples
        --------
        >>> RootLocus([1, 3, 2, 0], [1, 5]).phi
        (1, 3, 2, 0)
        """
        return tuple(self._a)

    @property
    def psi(self) -> tuple[Any, ...]:
        """Coefficients of Ψ (sympy Rationals if exact, floats otherwise).

        Examples
        --------
        >>> RootLocus([1, 3, 2, 0], [1, 5]).psi
        (1, 5)
        """
        return tuple(self._b)

    def __repr__(self) -> str:
        n, m = self.degrees
        return f"RootLocus(class [{n}; {m}], exact={self._exact})"

    def coefficients(self, rho: Any) -> list[Any]:
        r"""Coefficients of :math:`F = \Phi + \rho\Psi` (highest first) at one value of ρ.

        Exact (sympy Rationals) for an exact family and exact ρ, floats otherwise: the
        coefficients of eq. (1) of Bendrikov & Fonseca Araujo 1971, Ψ left-padded to degree n.

        Parameters
        ----------
        rho : int, Fraction, sympy Rational or float
            The parameter value (finite).

        Returns
        -------
        list
            ``[a0 + ρ b_{m-n}, ..., an + ρ bm]`` (``b_k = 0`` for k < 0), highest power first.

        Raises
        ------
        ValueError
            NaN/inf ``rho``.
        TypeError
            Non-numeric ``rho`` (None, str, bool, complex).

        Examples
        --------
        >>> RootLocus([1, 3, 2, 0], [1, 5]).coefficients(3)
        [1, 3, 5, 15]
        """
        r, r_exact = _scalar(rho, "rho")
        n, m = self.degrees
        if self._exact and r_exact:
            bb = [sp.Integer(0)] * (n - m) + list(self._b)
            return [ai + r * bi for ai, bi in zip(self._a, bb, strict=True)]
        bb = np.concatenate([np.zeros(n - m), self._bf])
        return list(self._af + float(r) * bb)

    # ---------------------------------------------------------------- asymptotes, eq. (3), (4)
    def asymptotes(self) -> Asymptotes:
        r"""Centre and angles of the asymptotes (the paper's eqs. (3) and (4)).

        Centre :math:`a^* = (-a_1/a_0 + b_1/b_0)/(n-m) = (\sum p_\nu - \sum z_\mu)/(n-m)`
        (eq. (3), :math:`b_1 = 0` for m = 0), the point from which the :math:`n-m` far branches
        radiate.  Why: for large :math:`|p|`, :math:`\Phi/\Psi = (a_0/b_0) p^{n-m}(1 + (a_1/a_0 -
        b_1/b_0)/p + \dots) = -\rho`, i.e. :math:`(p - a^*)^{n-m} \approx -\rho b_0/a_0`.
        The angles follow from the sign of :math:`-\rho b_0/a_0` (see :class:`Asymptotes`).

        Returns
        -------
        Asymptotes
            Centre (``None`` for m = n) and the angles for ρ > 0 and ρ < 0.

        Examples
        --------
        >>> asy = RootLocus([1, 6, 11, 6], [1, 0]).asymptotes()    # the paper's case а)
        >>> asy.centre, asy.degrees(1), asy.degrees(-1)
        (-3.0, (90.0, 270.0), (0.0, 180.0))
        """
        n, m = self.degrees
        N = n - m
        if N == 0:
            return Asymptotes(None, None, (), ())
        a, b = self._a, self._b
        b1 = b[1] if m >= 1 else 0
        centre = (-a[1] / a[0] + b1 / b[0]) / N
        odd = tuple(((2 * k + 1) * math.pi / N) % (2 * math.pi) for k in range(N))
        even = tuple((2 * k * math.pi / N) % (2 * math.pi) for k in range(N))
        s = (float(b[0]) / float(a[0])) > 0
        pos, neg = (odd, even) if s else (even, odd)
        return Asymptotes(float(centre), centre if self._exact else None, pos, neg)

    # ---------------------------------------------------------------- T(x), eqs. (5), (8)
    def critical_frequency_polynomial(self, monic: bool = False) -> list[Any]:
        r"""Coefficients of :math:`T(x) = U_a V_b - U_b V_a`, :math:`x=\omega^2`, highest first.

        The sign is that of the paper's eq. (5) (constant term :math:`a_nb_{m-1} -
        a_{n-1}b_m`); ``monic=True`` divides by the leading coefficient, the normalisation of
        the paper's eq. (16).  Exact (sympy Rationals) for an exact family.  Positive roots
        :math:`x_k` give the critical frequencies :math:`\omega_k = \sqrt{x_k}` (ω > 0); ω = 0
        is handled by eq. (7), since the imaginary part vanishes there identically.

        Parameters
        ----------
        monic : bool
            Divide by the leading coefficient (eq. (16)).

        Returns
        -------
        list
            ``[c_f, ..., c_0]`` of eq. (5), highest power first; ``[]`` if :math:`T \equiv 0`
            (Φ/Ψ is an even function of p).

        Raises
        ------
        TypeError
            If ``monic`` is not a bool.

        Examples
        --------
        >>> RootLocus([1, 3, 2, 0], [1, 5]).critical_frequency_polynomial()   # д): x = 5
        [2, -10]
        """
        if not isinstance(monic, bool | np.bool_):
            raise TypeError(f"monic: must be a bool, got {type(monic).__name__}")
        t = _t_ascending(self._a, self._b)
        if not self._exact:
            t = [float(v) for v in t]
        t = t[::-1]
        if monic and t:
            t = [v / t[0] for v in t]
        return t

    # ---------------------------------------------------------------- critical points
    def infinity_crossing(self) -> InfinityCrossing | None:
        r"""For class [n; n]: the ρ at which a root passes through infinity, :math:`-a_0/b_0`.

        There the degree of F drops, a real root leaves through infinity and re-enters from the
        other side of the plane, changing the right-half-plane count.

        Returns
        -------
        InfinityCrossing or None
            The crossing; ``None`` for m < n (the degree never drops).

        Examples
        --------
        >>> RootLocus([1, 2], [1, -1]).infinity_crossing()
        InfinityCrossing(rho=-1.0, rho_exact=-1)
        """
        n, m = self.degrees
        if m < n:
            return None
        r = -self._a[0] / self._b[0]
        return InfinityCrossing(float(r), r if self._exact else None)

    def critical_points(self, exact: bool | None = None) -> list[CriticalPoint]:
        r"""Every real :math:`(\omega \ge 0, \rho)` with a root of F at :math:`j\omega`, by ω.

        * ω = 0 (aperiodic boundary): :math:`F(0) = a_n + \rho b_m = 0`, so
          :math:`\rho = -a_n/b_m` (the paper's eq. (7)); none if :math:`b_m = 0`.
        * ω > 0: :math:`x = \omega^2` is a positive root of :math:`T(x)` (eq. (8)) and
          :math:`\rho = -U_a(x)/U_b(x) = -V_a(x)/V_b(x)` (eqs. (6), (9)).  Conversely at a
          positive root of T with :math:`\Psi(j\omega) \ne 0` this ρ makes both the real and
          the imaginary part of :math:`F(j\omega)` vanish (:math:`V_a + \rho V_b =
          -T/U_b = 0`), so the list is complete and has no spurious points.  Roots of T with
          :math:`\Psi(j\omega) = 0` correspond to no finite ρ (a branch ends at a zero of Ψ on
          the axis) and are skipped; if also :math:`\Phi(j\omega) = 0` the root is common to
          every member of the family (:attr:`fixed_axis_frequencies`).

        Exact path: T is factored over ℚ; the positive real roots of each factor q are
        isolated exactly (``CRootOf``); :math:`\rho_k` is given as a root of its minimal
        polynomial, the square-free part of :math:`\mathrm{Res}_x(q(x), A(x) + yB(x))`
        (:math:`(A, B) = (U_a, U_b)` or :math:`(V_a, V_b)`), whose roots are exactly the
        values :math:`-A/B` at the roots of q.  Float path: ``numpy.roots`` of T, one Newton
        step, and :math:`\rho = -\mathrm{Re}(\Phi\bar\Psi)/|\Psi|^2` at :math:`j\omega`
        (the least-squares solution of the two real equations); frequencies where both
        :math:`|\Phi(j\omega)|` and :math:`|\Psi(j\omega)|` are below 1e-6 of their scale
        are taken as a root common to the whole family and skipped.  Accuracy of the float
        values: exact path correctly rounded; float path about 1e-15 relative for simple roots
        of T (measured on [12; 0] against 50-digit mpmath), ~1e-8 at a double root (a
        tangency), as for any float root finder.

        Parameters
        ----------
        exact : bool, optional
            Default: the family's own mode.  ``False`` on an exact family gives the fast float
            path (values only).

        Returns
        -------
        list of CriticalPoint
            Sorted by ω (the aperiodic point ω = 0 first when present).

        Raises
        ------
        ValueError
            If :math:`T \equiv 0` (Φ/Ψ even in p): then the crossings form a continuum.

        Examples
        --------
        >>> RootLocus([1, 6, 11, 6], [1, 0]).critical_points()
        [CriticalPoint(omega=1, rho=-10)]
        >>> RootLocus([1.0, 6, 11, 6], [1, 0]).critical_points()
        [CriticalPoint(omega=1.0, rho=-10.0)]
        """
        use_exact = self._use_exact(exact)
        key = f"cp{use_exact}"
        if key not in self._cache:
            self._cache[key] = (_crossings.critical_exact(self) if use_exact
                               else _crossings.critical_float(self))
        return list(self._cache[key])

    def _use_exact(self, exact: Any) -> bool:
        if exact is None:
            return self._exact
        if not isinstance(exact, bool | np.bool_):
            raise TypeError(f"exact: must be a bool or None, got {type(exact).__name__}")
        if exact and not self._exact:
            raise ValueError("exact: this is a float family; build it with exact=True")
        return bool(exact)

    @property
    def fixed_axis_frequencies(self) -> list[float]:
        r"""Frequencies ω ≥ 0 with :math:`\Phi(j\omega) = \Psi(j\omega) = 0` (every ρ).

        A root common to Φ and Ψ on the imaginary axis belongs to every member of the family,
        which is then never Hurwitz.  Computed exactly: :math:`G = \gcd(\Phi, \Psi)`; p = 0
        is such a root iff :math:`G(0) = 0`, and :math:`\pm j\omega`, ω > 0, iff
        :math:`x = \omega^2 > 0` is a root of :math:`\gcd(U_G, V_G)` (both parts of
        :math:`G(j\omega)` vanish).  Exact families only (empty for float families).

        Examples
        --------
        >>> RootLocus([1, 1, 1, 1], [1, 0, 1]).fixed_axis_frequencies   # (p^2+1)(p+1), p^2+1
        [1.0]
        """
        if not self._exact:
            return []
        if "fixed" not in self._cache:
            G = sp.gcd(sp.Poly(self._a, _P, domain=sp.QQ), sp.Poly(self._b, _P, domain=sp.QQ))
            g = G.all_coeffs()
            out: list[float] = []
            if len(g) > 1:
                if g[-1] == 0:
                    out.append(0.0)
                Ug, Vg = _even_odd(g)
                H = sp.gcd(sp.Poly(Ug[::-1], _X, domain=sp.QQ), sp.Poly(Vg[::-1], _X, domain=sp.QQ))
                if H.degree() >= 1:
                    out.extend(
                        float(mpmath.sqrt(mpmath.mpf(str(sp.N(r, 30)))))
                        for r in H.real_roots()
                        if r.is_positive
                    )
            self._cache["fixed"] = sorted(set(out))
        return list(self._cache["fixed"])

    # ---------------------------------------------------------------- stability
    def _split_points(self, use_exact: bool) -> list[Any]:
        """Distinct critical ρ (axis crossings and the degree drop), ascending."""
        try:
            pts = self.critical_points(exact=use_exact)
        except ValueError:
            if not use_exact:
                raise
            pts = []  # T == 0: only omega = 0 and the degree drop can split (see docstring)
            if self._b[-1] != 0:
                r0 = -self._a[-1] / self._b[-1]
                pts = [CriticalPoint(0.0, float(r0), sp.Integer(0), r0)]
        inf = self.infinity_crossing()
        if use_exact:
            vals = [pt.rho_exact for pt in pts] + ([inf.rho_exact] if inf else [])
            with mpmath.workdps(_DPS):
                numeric = self._cache.get("numeric", {})
                keyed = sorted(
                    (
                        (numeric[v] if v in numeric else mpmath.mpf(str(sp.N(v, _DPS))), v)
                        for v in vals
                    ),
                    key=lambda kv: kv[0],
                )
                # equal algebraic numbers (e.g. two crossings at one rho) agree to ~_DPS digits;
                # distinct ones of these small heights are separated by far more than 1e-40
                merged: list[tuple[Any, Any]] = []
                for k, v in keyed:
                    if merged and abs(k - merged[-1][0]) <= mpmath.mpf(10) ** -40 * max(
                        abs(k), abs(merged[-1][0]), 1
                    ):
                        continue
                    merged.append((k, v))
            return merged
        vals = sorted({pt.rho for pt in pts} | ({inf.rho} if inf else set()))
        merged: list[float] = []
        for v in vals:
            if merged and abs(v - merged[-1]) <= 1e-12 * max(abs(v), abs(merged[-1])):
                continue
            merged.append(v)
        return merged

    def stability_intervals(self, exact: bool | None = None) -> list[StabilityInterval]:
        r"""The open intervals of ρ (on the whole real line) on which F is Hurwitz.

        Method (why it is exact): the roots of F depend continuously on ρ while the degree is
        constant, so the number of right-half-plane roots can change only where a root crosses
        the imaginary axis (a critical point, eqs. (6)-(9)) or passes through infinity (class
        [n; n], :math:`\rho = -a_0/b_0`).  These split values cut the real line into open
        pieces on each of which the count is constant; F is not Hurwitz at the split values
        themselves.  Each piece is decided by the Routh criterion at one rational ρ inside it,
        which is exact in rational arithmetic (a zero pivot proves non-Hurwitz).  Adjacent
        stable pieces are never merged, since the split point between them has a root on the
        axis (a tangency) or a degree drop.  The same argument covers degenerate families
        (common factors of Φ and Ψ; T ≡ 0): they only make more pieces unstable.

        Parameters
        ----------
        exact : bool, optional
            Default: the family's mode.  ``False`` gives the fast float path (float
            endpoints; pieces decided by :func:`rootstab_lib.poly.is_hurwitz_batch`, the
            float rule of :mod:`rootstab_lib.poly.counts`).

        Returns
        -------
        list of StabilityInterval
            Sorted; endpoints exact (``Rational``, ``CRootOf`` or ``±oo``) on the exact path.

        Examples
        --------
        >>> RootLocus([1, 3, 2, 0], [1, 3]).stability_intervals()   # case г): stable for ρ > 0
        [StabilityInterval(lower=0, upper=oo)]
        >>> RootLocus([1, -1], [1, 1]).stability_intervals()       # [1; 1]: p - 1 + ρ(p + 1)
        [StabilityInterval(lower=-oo, upper=-1), StabilityInterval(lower=1, upper=oo)]

        (for ρ < −1 the root :math:`(1-\rho)/(1+\rho)` has come back from infinity into the
        left half-plane.)
        """
        use_exact = self._use_exact(exact)
        key = f"si{use_exact}"
        if key not in self._cache:
            self._cache[key] = self._intervals_exact() if use_exact else self._intervals_float()
        return list(self._cache[key])

    def _intervals_exact(self) -> list[StabilityInterval]:
        keyed = self._split_points(True)
        bounds: list[Any] = [-sp.oo] + [v for _, v in keyed] + [sp.oo]
        nums = [None] + [k for k, _ in keyed] + [None]
        samples: list[Fraction] = []
        for i in range(len(bounds) - 1):
            lo, hi = nums[i], nums[i + 1]
            if lo is None and hi is None:
                samples.append(Fraction(0))
            elif lo is None:
                samples.append(Fraction(int(mpmath.floor(hi))) - 1)
            elif hi is None:
                samples.append(Fraction(int(mpmath.ceil(lo))) + 1)
            else:
                flo, fhi = _mpf_to_fraction(lo), _mpf_to_fraction(hi)
                w = fhi - flo
                samples.append(_simplest_between(flo + w / 4, fhi - w / 4))
        af = [_to_fraction(v) for v in self._a]
        n, m = self.degrees
        bf = [Fraction(0)] * (n - m) + [_to_fraction(v) for v in self._b]
        out = []
        for i, s in enumerate(samples):
            c = [x + s * y for x, y in zip(af, bf, strict=True)]
            if is_hurwitz(c):
                out.append(StabilityInterval(bounds[i], bounds[i + 1]))
        return out

    def _intervals_float(self) -> list[StabilityInterval]:
        sp_vals = self._split_points(False)
        bounds = [-math.inf] + list(sp_vals) + [math.inf]
        samples = []
        for lo, hi in zip(bounds[:-1], bounds[1:], strict=True):
            if math.isinf(lo) and math.isinf(hi):
                samples.append(0.0)
            elif math.isinf(lo):
                samples.append(hi - max(1.0, abs(hi)))
            elif math.isinf(hi):
                samples.append(lo + max(1.0, abs(lo)))
            else:
                samples.append(0.5 * (lo + hi))
        ok = self._hurwitz_float(np.array(samples))
        return [
            StabilityInterval(bounds[i], bounds[i + 1]) for i in range(len(samples)) if ok[i]
        ]

    def _coeff_matrix(self, rho: np.ndarray) -> np.ndarray:
        n, m = self.degrees
        bb = np.concatenate([np.zeros(n - m), self._bf])
        return self._af[None, :] + rho[:, None] * bb[None, :]

    def _hurwitz_float(self, rho: np.ndarray) -> np.ndarray:
        """Hurwitz test at many ρ: the batch kernel of :mod:`rootstab_lib.poly.counts`."""
        return is_hurwitz_batch(self._coeff_matrix(rho), name="rho")

    # ---------------------------------------------------------------- pointwise queries
    def rhp_count(self, rho: Any) -> int:
        r"""Number of roots of :math:`F(p;\rho)` with :math:`\mathrm{Re}\,p > 0`.

        Exact (Routh–Hurwitz, via :func:`rootstab_lib.poly.count_rhp_roots`) for an
        exact family and exact ρ; float arithmetic otherwise.  At ρ = −a0/b0 (class [n; n])
        the degree drops and the count refers to the lower-degree polynomial.

        Parameters
        ----------
        rho : int, Fraction, sympy Rational or float
            The parameter value (finite).

        Returns
        -------
        int
            Number of roots with Re p > 0, with multiplicity.

        Raises
        ------
        ValueError
            NaN/inf ``rho``.
        TypeError
            Non-numeric ``rho``.

        Examples
        --------
        >>> rl = RootLocus([1, 3, 2, 0], [1, 5])     # example д): stable for 0 < ρ < 3
        >>> rl.rhp_count(1), rl.rhp_count(4)
        (0, 2)
        """
        c = self.coefficients(rho)
        while len(c) > 1 and c[0] == 0:
            c = c[1:]
        if len(c) == 1:
            return 0
        return int(count_rhp_roots(c))

    def is_stable(self, rho: Any) -> bool:
        r"""Whether :math:`F(p;\rho)` is Hurwitz (all roots in Re p < 0) as a degree-n polynomial.

        Exact for an exact family and exact ρ (Routh in rational arithmetic); otherwise the
        float rule of :mod:`rootstab_lib.poly.counts` (exact on the binary values of the
        coefficients, certified float fast path).  False at
        ρ = −a0/b0 of class [n; n] (the system changes order there).

        Parameters
        ----------
        rho : int, Fraction, sympy Rational or float
            The parameter value (finite).

        Returns
        -------
        bool
            True iff all n roots have Re p < 0.

        Raises
        ------
        ValueError
            NaN/inf ``rho``.
        TypeError
            Non-numeric ``rho``.

        Examples
        --------
        >>> rl = RootLocus([1, 3, 2, 0], [1, 5])
        >>> rl.is_stable(1), rl.is_stable(3), rl.is_stable(4)
        (True, False, False)
        """
        c = self.coefficients(rho)
        if c[0] == 0:
            return False
        return bool(is_hurwitz(c if not isinstance(c[0], float) else np.array(c, dtype=float)))

    # ---------------------------------------------------------------- branches
    def branches(self, rho_values: Any) -> np.ndarray:
        r"""Roots of F along a path of ρ values, continued smoothly, shape ``(len(rho), n)``.

        All companion matrices are built at once and their eigenvalues computed in one batched
        ``numpy.linalg.eigvals`` call; the columns are then matched between consecutive steps
        by the assignment that minimises the total displacement
        (``scipy.optimize.linear_sum_assignment``), so column *k* follows one branch as long
        as the step is small compared with the distance between roots.  Where the degree
        drops (ρ = −a0/b0, class [n; n]) the missing root is ``nan``+``nan j``.

        Parameters
        ----------
        rho_values : array_like of float
            A path of ρ values (monotone for a meaningful continuation), finite.

        Returns
        -------
        numpy.ndarray
            Complex array of shape ``(len(rho_values), n)``; row i holds the roots at
            ``rho_values[i]``.

        Raises
        ------
        ValueError
            Empty or non-finite ``rho_values``, or not 1-D.

        Examples
        --------
        >>> import numpy as np
        >>> br = RootLocus([1, 3, 2, 0], [1, 5]).branches([0.0, 3.0])
        >>> br.shape
        (2, 3)
        >>> bool(np.isclose(np.abs(br[1].real).min(), 0, atol=1e-9))
        True
        """
        rho = real_array(rho_values, "rho_values", nonempty=False)
        if rho.ndim == 0:
            rho = rho[None]
        if rho.ndim != 1:
            raise ValueError(f"rho_values: must be one-dimensional, got shape {rho.shape}")
        if rho.size == 0:
            raise ValueError("rho_values: empty")
        n, m = self.degrees
        # size of the terms of the leading coefficient a0 + ρ b0 (ρ b0 only for class [n; n])
        lead_scale = abs(self._af[0]) + (np.abs(rho) * abs(self._bf[0]) if m == n else 0.0)
        roots = _batch_roots(self._coeff_matrix(rho), n, lead_scale * np.ones_like(rho))
        out = np.empty_like(roots)
        out[0] = _sort_nan_last(roots[0])
        prev = out[0]
        for k in range(1, len(rho)):
            cur = roots[k]
            pv = np.where(np.isnan(prev), 1e300, prev)
            cv = np.where(np.isnan(cur), 1e300, cur)
            cost = np.abs(pv[:, None] - cv[None, :])
            cost = np.where(np.isfinite(cost), cost, 1e300)
            _, col = linear_sum_assignment(cost)
            out[k] = cur[col]
            prev = np.where(np.isnan(out[k]), prev, out[k])
        return out
