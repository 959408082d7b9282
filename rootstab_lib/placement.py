r"""Controllability and single-input pole placement (repeated poles allowed).

For the linear system :math:`\dot x = A x + B u` with one input (``B`` an ``n × 1`` column)
this module gives

* :func:`controllability_matrix` — :math:`\mathcal U = (B, AB, \dots, A^{n-1}B)` (the matrix of
  eq. (3.1) of Golubev 2003, whose determinant the paper computes);
* :func:`is_controllable` — the Kalman rank test (exact for sympy input, an SVD rank with a
  stated tolerance for floats);
* :func:`place` — the feedback :math:`u = -Kx` that gives :math:`A - BK` a prescribed
  characteristic polynomial, by **Ackermann's formula**

  .. math::  K = e_n^{\mathsf T}\,\mathcal U^{-1}\, p(A), \qquad
             p(\lambda) = \prod_{i=1}^n (\lambda - \lambda_i),

  which, unlike eigenvector-based methods (``scipy.signal.place_poles``, ``control.place``),
  accepts repeated and clustered poles; a :class:`PlacementConditioningWarning` is issued when
  :math:`\mathcal U` is ill conditioned (then the gains carry few correct digits);
* :func:`closed_loop_eigenvalues` and :func:`closed_loop_check` — the check that the poles are
  where they were put (eigenvalues matched one-to-one, and — robust for repeated poles — the
  coefficients of the closed-loop characteristic polynomial).

Why Ackermann's formula is correct: in the controllable case, with :math:`t^{\mathsf T} =
e_n^{\mathsf T}\mathcal U^{-1}` one has :math:`t^{\mathsf T} A^k B = 0` for :math:`k<n-1` and
:math:`=1` for :math:`k=n-1`; the rows :math:`t^{\mathsf T}A^k` are a basis in which
:math:`A - BK` is the companion matrix of :math:`p` exactly when :math:`K = t^{\mathsf T}p(A)`
(Cayley–Hamilton).  Nothing in the argument requires the :math:`\lambda_i` to be distinct.

Examples
--------
>>> import numpy as np
>>> A = np.array([[0.0, 1.0], [2.0, 0.0]]); B = np.array([[0.0], [1.0]])
>>> is_controllable(A, B)
True
>>> K = place(A, B, [-1.0, -1.0])          # a double pole: control.place refuses this
>>> K
array([[3., 2.]])
>>> closed_loop_eigenvalues(A, B, K)
array([-1.+0.j, -1.+0.j])

Exact input stays exact:

>>> import sympy
>>> place(sympy.Matrix([[0, 1], [2, 0]]), sympy.Matrix([0, 1]), [-1, -1])
Matrix([[3, 2]])
"""

from __future__ import annotations

import numbers
import warnings
from dataclasses import dataclass
from typing import Any

import numpy as np
import sympy
from scipy.optimize import linear_sum_assignment

from rootstab_lib.poly import poly_from_roots
from rootstab_lib.validation import complex_array, real_array

__all__ = [
    "PlacementConditioningWarning",
    "controllability_matrix",
    "is_controllable",
    "place",
    "closed_loop_eigenvalues",
    "closed_loop_check",
    "ClosedLoopCheck",
]

#: Condition number of the controllability matrix above which :func:`place` warns.
COND_WARN = 1e10


@dataclass(frozen=True)
class ClosedLoopCheck:
    r"""How exactly a closed loop :math:`A - BK` has its poles (:func:`closed_loop_check`).

    Parameters
    ----------
    poly_rel_err : float
        Max relative difference between the coefficients of :math:`\det(\lambda I - A + BK)`
        and of :math:`\prod(\lambda - \lambda_i)` — well conditioned even for repeated poles.
    eig_max_err : float
        Max distance of the eigenvalues from the poles after an optimal one-to-one matching;
        for a pole of multiplicity :math:`k` only accurate to about :math:`\varepsilon^{1/k}`.

    Examples
    --------
    >>> ClosedLoopCheck(poly_rel_err=0.0, eig_max_err=1e-16).poly_rel_err
    0.0
    """

    poly_rel_err: float
    eig_max_err: float


class PlacementConditioningWarning(UserWarning):
    r"""The controllability matrix is ill conditioned: the computed gains are inaccurate.

    Issued by :func:`place` when the condition number of :math:`\mathcal U` exceeds
    :data:`COND_WARN`.

    Examples
    --------
    >>> import warnings
    >>> A = [[1.0, 0.0], [0.0, 1.0 + 1e-12]]
    >>> with warnings.catch_warnings(record=True) as w:
    ...     warnings.simplefilter("always")
    ...     _ = place(A, [1.0, 1.0], [-1.0, -2.0])
    >>> [x.category.__name__ for x in w]
    ['PlacementConditioningWarning']
    """


def _as_matrices(A: Any, B: Any, *, allow_complex: bool = False) -> tuple[Any, Any, bool]:
    """Validate ``A`` (n×n) and ``B`` (n×1); return them (numpy float or sympy) and exactness."""
    exact = isinstance(A, sympy.MatrixBase) or isinstance(B, sympy.MatrixBase)
    if exact:
        try:
            A = sympy.Matrix(A)
            B = sympy.Matrix(B)
        except (TypeError, ValueError) as exc:
            raise TypeError(f"A, B: cannot convert to sympy matrices ({exc})") from None
        if A.shape[0] != A.shape[1] or A.shape[0] == 0:
            raise ValueError(f"A: must be a non-empty square matrix, got shape {A.shape}")
        if B.shape == (1, A.shape[0]) and A.shape[0] > 1:
            B = B.T
        if B.shape != (A.shape[0], 1):
            raise ValueError(f"B: must be an n×1 column with n={A.shape[0]}, got shape {B.shape}")
        for name, X in (("A", A), ("B", B)):
            if X.has(sympy.nan, sympy.oo, -sympy.oo, sympy.zoo):
                raise ValueError(f"{name}: entries must be finite")
        return A, B, True
    for name, X in (("A", A), ("B", B)):
        if isinstance(X, (str, bytes)) or X is None:
            raise TypeError(f"{name}: expected an array of numbers, got {type(X).__name__}")
    conv = complex_array if allow_complex else real_array
    A = conv(A, "A", finite=False)
    B = conv(B, "B", finite=False)
    if allow_complex and not (np.any(A.imag) or np.any(B.imag)):
        A, B = A.real.copy(), B.real.copy()
    if A.ndim != 2 or A.shape[0] != A.shape[1] or A.shape[0] == 0:
        raise ValueError(f"A: must be a non-empty square matrix, got shape {A.shape}")
    n = A.shape[0]
    if B.ndim == 1:
        B = B.reshape(-1, 1)
    if B.shape != (n, 1):
        raise ValueError(f"B: must be an n×1 column with n={n} (single input), got shape {B.shape}")
    for name, X in (("A", A), ("B", B)):
        if not np.all(np.isfinite(X)):
            raise ValueError(f"{name}: entries must be finite (no NaN/inf)")
    return A, B, False


def controllability_matrix(A: Any, B: Any) -> Any:
    r"""The controllability matrix :math:`\mathcal U = (B, AB, A^2B, \dots, A^{n-1}B)`.

    Parameters
    ----------
    A : array_like or sympy.Matrix, shape (n, n)
    B : array_like or sympy.Matrix, shape (n, 1) or (n,)

    Returns
    -------
    numpy.ndarray or sympy.Matrix, shape (n, n)

    Examples
    --------
    >>> controllability_matrix([[0, 1], [0, 0]], [0, 1])
    array([[0., 1.],
           [1., 0.]])
    """
    A, B, exact = _as_matrices(A, B)
    n = A.shape[0]
    cols = [B]
    for _ in range(n - 1):
        cols.append(A * cols[-1] if exact else A @ cols[-1])
    if exact:
        return sympy.Matrix.hstack(*cols)
    return np.hstack(cols)


def is_controllable(A: Any, B: Any, *, rtol: float | None = None) -> bool:
    r"""Kalman's test: (A, B) is controllable iff :math:`\operatorname{rank}\mathcal U = n`.

    Exact (sympy) input: the exact rank.  Float input: the smallest singular value of
    :math:`\mathcal U` (columns scaled to unit norm, so that badly scaled but controllable
    systems are not declared uncontrollable, and the verdict is the same for ``(cA, dB)``,
    any ``c, d != 0``) must exceed ``rtol`` times the largest; complex ``A``, ``B`` are
    kept complex; the default
    ``rtol = n · eps`` is the usual numerical-rank rule (``numpy.linalg.matrix_rank``).
    :math:`\mathcal U` is the matrix of eq. (3.1) of Golubev 2003.

    Parameters
    ----------
    A : array_like or sympy.Matrix
        The ``n x n`` system matrix (real or complex, finite).
    B : array_like or sympy.Matrix
        The input column, ``n`` entries or ``n x 1``.
    rtol : float, optional
        Relative singular-value threshold in (0, 1) for float input (default ``n · eps``).

    Returns
    -------
    bool
        True iff the (numerical) rank of :math:`\mathcal U` is n.

    Raises
    ------
    ValueError
        Wrong shapes, empty or non-finite entries, ``rtol`` outside (0, 1).
    TypeError
        Non-numeric input.

    Examples
    --------
    >>> is_controllable([[1, 0], [0, 1]], [1, 1])      # two equal modes, one input
    False
    >>> is_controllable([[0, 1], [-2, -3]], [0, 1])
    True
    """
    A, B, exact = _as_matrices(A, B, allow_complex=True)
    n = A.shape[0]
    if exact:
        U = controllability_matrix(A, B)
        return U.rank(simplify=True) == n
    if rtol is not None and (isinstance(rtol, bool) or not isinstance(rtol, numbers.Real)
                             or not 0 < rtol < 1):
        raise ValueError(f"rtol: must be a real number in (0, 1), got {rtol!r}")
    U = np.empty((n, n), dtype=A.dtype)  # complex entries are kept (no silent .real)
    col = B[:, 0]
    for k in range(n):
        U[:, k] = col
        col = A @ col
    norms = np.linalg.norm(U, axis=0)
    if np.any(norms == 0):
        return False
    s = np.linalg.svd(U / norms, compute_uv=False)
    tol = (n * np.finfo(float).eps) if rtol is None else rtol
    return bool(s[-1] > tol * s[0])


def _poly_matrix(coeffs: Any, A: Any, exact: bool) -> Any:
    """Horner evaluation of the matrix polynomial p(A) (coefficients highest power first)."""
    n = A.shape[0]
    eye = sympy.eye(n) if exact else np.eye(n)
    P = eye * coeffs[0]
    for cf in coeffs[1:]:
        P = (A * P if exact else A @ P) + eye * cf
    return P


def place(A: Any, B: Any, poles: Any, *, cond_warn: float = COND_WARN) -> Any:
    r"""Single-input pole placement by Ackermann's formula (repeated poles allowed).

    Finds the row :math:`K` such that :math:`\det(\lambda I - A + BK) = \prod(\lambda-\lambda_i)`,
    i.e. the feedback :math:`u = -Kx` puts the closed-loop poles at ``poles``.  (The paper's
    law (3.2) of Golubev 2003, :math:`\bar u = \kappa^{\mathsf T} x`, is :math:`\kappa = -K`.)

    Parameters
    ----------
    A : array_like or sympy.Matrix, shape (n, n)
    B : array_like or sympy.Matrix, shape (n, 1)
    poles : sequence of n numbers
        Real, or complex in conjugate pairs; repetitions allowed.  For sympy ``A, B`` and exact
        poles the result is exact.
    cond_warn : float
        Warn (:class:`PlacementConditioningWarning`) when the 2-norm condition number of the
        controllability matrix exceeds this.  The relative error of ``K`` is of the order of
        ``cond · eps``.

    Returns
    -------
    numpy.ndarray of shape (1, n), or sympy.Matrix (1 × n)

    Raises
    ------
    ValueError
        If the pair is not controllable, if ``len(poles) != n``, or poles are not finite or not
        closed under conjugation.

    Examples
    --------
    >>> place([[0.0, 1.0], [0.0, 0.0]], [0.0, 1.0], [-2.0, -3.0])   # double integrator
    array([[6., 5.]])
    """
    A, B, exact = _as_matrices(A, B)
    n = A.shape[0]
    if isinstance(poles, (str, bytes)) or poles is None:
        raise TypeError(f"poles: expected a sequence of numbers, got {type(poles).__name__}")
    try:
        poles_list = list(poles)
    except TypeError:
        raise TypeError(
            f"poles: expected a sequence of numbers, got {type(poles).__name__}") from None
    if len(poles_list) != n:
        raise ValueError(f"poles: need {n} poles for an {n}-state system, got {len(poles_list)}")
    if not isinstance(cond_warn, numbers.Real) or not cond_warn > 1:
        raise ValueError(f"cond_warn: must be a real number > 1, got {cond_warn!r}")
    U = controllability_matrix(A, B)
    if exact:
        coeffs = poly_from_roots(poles_list)
        if U.det() == 0:
            raise ValueError("A, B: the pair is not controllable (det of the controllability "
                             "matrix is 0)")
        P = _poly_matrix([sympy.sympify(c) for c in coeffs], A, True)
        en = sympy.zeros(1, n)
        en[n - 1] = 1
        t = U.T.solve(en.T).T  # t = e_n^T U^{-1}
        return sympy.simplify(t * P)
    if not is_controllable(A, B):
        raise ValueError("A, B: the pair is not controllable (rank of the controllability "
                         "matrix < n)")
    arr = complex_array(poles_list, "poles", ndim=1, finite=False)
    if not np.all(np.isfinite(arr)):
        raise ValueError("poles: must be finite")
    coeffs = np.real_if_close(np.asarray(poly_from_roots(arr), dtype=complex), tol=1e6)
    if np.iscomplexobj(coeffs):
        raise ValueError("poles: complex poles must come in conjugate pairs")
    coeffs = np.asarray(coeffs, dtype=float)
    cond = np.linalg.cond(U)
    if cond > cond_warn:
        warnings.warn(
            f"controllability matrix has condition number {cond:.3g} > {cond_warn:.3g}: the gains "
            f"may carry only ~{max(0, int(16 - np.log10(cond)))} correct digits",
            PlacementConditioningWarning, stacklevel=2)
    P = _poly_matrix(coeffs, A, False)
    en = np.zeros(n)
    en[-1] = 1.0
    t = np.linalg.solve(U.T, en)  # t^T U = e_n^T
    return (t @ P).reshape(1, n)


def closed_loop_eigenvalues(A: Any, B: Any, K: Any) -> np.ndarray:
    r"""Eigenvalues of :math:`A - BK`, sorted by real part then imaginary part.

    Parameters
    ----------
    A : array_like or sympy.Matrix
        The ``n x n`` system matrix (finite).
    B : array_like or sympy.Matrix
        The input column, ``n`` entries or ``n x 1``.
    K : array_like of float
        The gain row, ``n`` entries or ``1 x n`` (finite).

    Returns
    -------
    numpy.ndarray of complex
        The n eigenvalues (``numpy.linalg.eigvals``), sorted.

    Raises
    ------
    ValueError
        Wrong shapes, empty or non-finite entries.
    TypeError
        Non-numeric input.

    Examples
    --------
    >>> closed_loop_eigenvalues([[0.0, 1.0], [0.0, 0.0]], [0.0, 1.0], [[6.0, 5.0]])
    array([-3.+0.j, -2.+0.j])
    """
    A, B, _ = _as_matrices(np.array(A, dtype=float) if isinstance(A, sympy.MatrixBase) else A,
                           np.array(B, dtype=float) if isinstance(B, sympy.MatrixBase) else B)
    K = real_array(K, "K").reshape(1, -1)
    if K.shape[1] != A.shape[0]:
        raise ValueError(f"K: must have {A.shape[0]} entries, got {K.shape[1]}")
    if not np.all(np.isfinite(K)):
        raise ValueError("K: entries must be finite")
    ev = np.linalg.eigvals(A - B @ K).astype(complex)
    return ev[np.lexsort((ev.imag, ev.real))]


def closed_loop_check(A: Any, B: Any, K: Any, poles: Any) -> ClosedLoopCheck:
    r"""How exactly ``A - BK`` has the poles ``poles``.

    Parameters
    ----------
    A : array_like or sympy.Matrix
        The ``n x n`` system matrix (finite).
    B : array_like or sympy.Matrix
        The input column, ``n`` entries or ``n x 1``.
    K : array_like of float
        The gain row, ``n`` entries or ``1 x n`` (finite).
    poles : sequence of complex
        The n prescribed poles (complex ones in conjugate pairs).

    Returns
    -------
    ClosedLoopCheck
        ``poly_rel_err``: max relative difference between the coefficients of
        :math:`\det(\lambda I - A + BK)` (from ``numpy.poly`` of the matrix) and of
        :math:`\prod(\lambda - \lambda_i)` — well conditioned even for repeated poles;
        ``eig_max_err``: max distance of the eigenvalues from the poles after an optimal
        one-to-one matching (``scipy.optimize.linear_sum_assignment``) — for a pole of
        multiplicity :math:`k` it is only accurate to about :math:`\varepsilon^{1/k}`.

    Raises
    ------
    ValueError
        Wrong shapes, non-finite entries, ``poles`` of the wrong length.
    TypeError
        Non-numeric input.

    Examples
    --------
    >>> r = closed_loop_check([[0.0, 1.0], [0.0, 0.0]], [0.0, 1.0], [[6.0, 5.0]], [-2, -3])
    >>> r.eig_max_err < 1e-12 and r.poly_rel_err < 1e-12
    True
    """
    ev = closed_loop_eigenvalues(A, B, K)
    target = np.array([complex(p) for p in poles])
    if target.size != ev.size:
        raise ValueError(f"poles: need {ev.size} poles, got {target.size}")
    cost = np.abs(ev[:, None] - target[None, :])
    r, c = linear_sum_assignment(cost)
    A_, B_, _ = _as_matrices(np.array(A, dtype=float) if isinstance(A, sympy.MatrixBase) else A,
                             np.array(B, dtype=float) if isinstance(B, sympy.MatrixBase) else B)
    Kf = np.array(K, dtype=float).reshape(1, -1)
    got = np.poly(A_ - B_ @ Kf)
    want = np.real(np.poly(target))
    scale = np.maximum(np.abs(want), 1e-300)
    return ClosedLoopCheck(poly_rel_err=float(np.max(np.abs(got - want) / scale)),
                           eig_max_err=float(cost[r, c].max()))
