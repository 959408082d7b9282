"""The closed loop in time: step responses of the three-mass chain with a 3/3 controller
(Koryukin & Voevoda 2014, eqs. (1)–(4); the paper gives no time responses).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from rootstab_lib.models.three_mass.plant import ThreeMassPlant
from rootstab_lib.validation import instance, real_array

__all__ = ["StepResponse", "step_response"]


@dataclass(frozen=True)
class StepResponse:
    """A reference step through the loop :math:`u_1 = C(s)\\,(r - x_3)` (:func:`step_response`).

    Parameters
    ----------
    t : ndarray
        Times.
    y : ndarray
        The output :math:`x_3(t)` (displacement of mass 3).
    u : ndarray
        The control force :math:`u_1(t)` on mass 1.
    final_value : float
        :math:`x_3(\\infty) = N_{ob}b_0/f(0)` (the loop has no integrator), meaningful if the
        closed loop is stable.

    Examples
    --------
    >>> from rootstab_lib.models.three_mass import max_stability_degree
    >>> r = max_stability_degree([1, 1, 1], [1, 1, 1])
    >>> sr = step_response(r.plant, r.controller_num, r.controller_den, [0.0, 1.0])
    >>> sr.y.shape, float(sr.y[0])
    ((2,), 0.0)
    """

    t: np.ndarray = field(repr=False)
    y: np.ndarray = field(repr=False)
    u: np.ndarray = field(repr=False)
    final_value: float


def step_response(plant: ThreeMassPlant, controller_num: Sequence[float],
                  controller_den: Sequence[float], t: Any) -> StepResponse:
    r"""The response of :math:`x_3` and :math:`u_1` to a unit reference step.

    With :math:`C = N_c/D_c` in the loop :math:`u_1 = C\,(r - x_3)` (negative feedback, as in
    the paper's :math:`f = D_{ob}D_c + N_{ob}N_c`), :math:`x_3/r = N_{ob}N_c/f` and
    :math:`u_1/r = D_{ob}N_c/f`; both are simulated from rest with one state-space realisation
    (companion form of f).  On an evenly spaced grid the step is exactly discretised (zero-order
    hold: :math:`x_{k+1} = \Phi x_k + \Gamma`, one matrix exponential); otherwise
    ``scipy.signal.lsim`` is used (linear interpolation of the input, also exact for a
    step).

    Parameters
    ----------
    plant : ThreeMassPlant
        The plant.
    controller_num : sequence of 4 floats
        :math:`N_c = [b_3, b_2, b_1, b_0]` (eq. (4)).
    controller_den : sequence of 4 floats
        :math:`D_c = [1, c_2, c_1, c_0]`, monic.
    t : array_like
        Increasing times from 0 (1-D, at least 2 points, finite).

    Returns
    -------
    StepResponse
        ``t``, ``y`` (:math:`x_3`), ``u`` (:math:`u_1`) and the final value.

    Raises
    ------
    TypeError
        If ``plant`` is not a ThreeMassPlant or an argument is not numeric.
    ValueError
        If a controller is not 4 finite coefficients (denominator monic), or ``t`` is not
        1-D, finite, starting at 0 and strictly increasing.

    Examples
    --------
    >>> from rootstab_lib.models.three_mass import max_stability_degree
    >>> r = max_stability_degree([1, 1, 1], [1, 1, 1])
    >>> sr = step_response(r.plant, r.controller_num, r.controller_den, np.linspace(0, 120, 601))
    >>> bool(abs(sr.y[-1] - sr.final_value) < 1e-6)
    True
    """
    from scipy import signal

    instance(plant, ThreeMassPlant, "plant")
    f = plant.closed_loop(controller_num, controller_den)      # validates both controllers
    num = np.asarray(controller_num, dtype=float)
    tt = real_array(t, "t", ndim=1)
    if tt.size < 2 or tt[0] != 0 or np.any(np.diff(tt) <= 0):
        raise ValueError("t: must start at 0 and increase strictly (at least 2 points)")
    # one realisation (companion form of f) with two outputs, x3 and u1
    A, B, Cy, Dy = signal.tf2ss(plant.gain * num, f)
    _, _, Cu, Du = signal.tf2ss(np.polymul(plant.denominator, num), f)
    C, D = np.vstack([Cy, Cu]), np.vstack([Dy, Du])
    h = np.diff(tt)
    if np.allclose(h, h[0], rtol=1e-12, atol=0.0):
        # a step is constant between samples: x_{k+1} = Φ x_k + Γ exactly (zero-order hold),
        # Φ and Γ from one matrix exponential
        from scipy.linalg import expm

        n = A.shape[0]
        M = expm(np.block([[A, B], [np.zeros((1, n + 1))]]) * h[0])
        Phi, Gam = M[:n, :n], M[:n, n]
        X = np.zeros((tt.size, n))
        for k in range(1, tt.size):
            X[k] = Phi @ X[k - 1] + Gam
        Y = X @ C.T + D.T
    else:
        _, Y, _ = signal.lsim((A, B, C, D), np.ones_like(tt), tt)
    fv = plant.gain * num[3] / f[-1] if f[-1] != 0 else float("nan")
    return StepResponse(tt, np.asarray(Y[:, 0], dtype=float), np.asarray(Y[:, 1], dtype=float),
                        float(fv))
