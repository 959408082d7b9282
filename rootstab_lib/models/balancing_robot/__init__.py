r"""The robot-equilibrist on a cylinder (Golubev 2003): mechanics, linear design, saturation.

A board DE rolls without slipping on a homogeneous cylinder (radius :math:`R`, mass
:math:`m_0`, central moment :math:`J_0`) that rolls without slipping on the floor; a rod
:math:`O'B` normal to the board carries at :math:`B` (height :math:`l`) a flywheel (mass
:math:`m`, moment :math:`J_m`) driven through a gear of ratio :math:`\gamma` by a motor whose
rotor has moment :math:`J_u`.  Board, rod and fixed parts: mass :math:`M`, centre of mass
:math:`C` at height :math:`a`, central moment :math:`J`.  Coordinates: the tilt :math:`\alpha`
of the board, the rolling angle :math:`\beta` of the board on the cylinder, the flywheel angle
:math:`\varphi` (the cylinder turns by :math:`\psi = \alpha-\beta`).

One module per section of the paper (equation numbers of Golubev 2003):

* :mod:`~rootstab_lib.models.balancing_robot.params` — :class:`RobotParams`, the
  parameters with units, defaults = §7, ``g`` a field; the abbreviations (1.3), (2.2), (4.6);
* :mod:`~rootstab_lib.models.balancing_robot.mechanics` — §1: :func:`derivation` (the sympy
  derivation from the rolling constraints: geometry (1.1), kinetic energy (1.2)–(1.3), force
  function (1.4), Lagrange equations (1.5); compared with the printed formulas by
  :mod:`rootstab_lib.checks.golubev2003`), the numerical equations of motion *generated* from
  it (:func:`mass_matrix`, :func:`accelerations`, :func:`energy`; lambdified on first use and
  cached, so importing is fast), and :func:`f_gamma`, :func:`f_gamma_extrema`;
* :mod:`~rootstab_lib.models.balancing_robot.motions` — §1, 1°–4°: the special motions and
  the manoeuvre (1.6)–(1.10);
* :mod:`~rootstab_lib.models.balancing_robot.linear` — §2–§3: :func:`coefficients` ((2.2)–(2.3),
  (3.1), (3.6), (3.8), (4.2)), :func:`mu_roots`, :func:`linear_model`, :func:`kappa_gains`
  ((3.7), (3.10));
* :mod:`~rootstab_lib.models.balancing_robot.motor` — §4: :func:`voltage_gains` ((4.4)),
  :func:`chi` ((4.8)), :func:`gains_k4_zero`, :func:`parameter_error_abscissa` (one
  plant parameter off, the gains kept);
* :mod:`~rootstab_lib.models.balancing_robot.region` — §5: the paper's (5.14)
  (:func:`region_coefficients_paper`), its correction (:func:`region_coefficients`), the exact
  null-controllable strip of the 5-state model with the motor's back-EMF
  (:func:`stabilisable_strip`), checked by linear programming (:func:`min_control_amplitude`),
  and the relay law after (5.13) (:func:`relay_trajectory`);
* :mod:`~rootstab_lib.models.balancing_robot.camera` — §6: :func:`camera_ratio` ((6.3)),
  :func:`flywheel_offset_speed` (the corrected (6.5));
* :mod:`~rootstab_lib.models.balancing_robot.simulation` — :func:`simulate`, the nonlinear
  robot (1.5) with the motor law (4.1) and the saturated voltage (4.5)
  (``scipy.integrate.solve_ivp``); :func:`max_recoverable_tilt` and the scans of §7.

Every public name is re-exported here: ``from rootstab_lib.models import balancing_robot as
br; br.simulate(...)``.  Results are typed (:class:`Coefficients`, :class:`FGammaExtrema`,
:class:`K4ZeroDesign`, :class:`RegionCoefficients`, :class:`RelayTrajectory`,
:class:`Strip`, :class:`SimResult`).  The chapter's widget frames and the robot drawing are in
:mod:`rootstab_lib.chapters.ch3_balancing_robot`.

The OCR of the paper prints :math:`\kappa` as ``k`` (in (1.3), (1.6), (1.8), (4.4)), drops the
dot of :math:`\dot\varphi` (in (3.1)–(3.3), (4.1)) and prints :math:`\bar u` as ``y`` (in
(4.2)); the package uses the reconstructed forms (see the chapter and
:mod:`rootstab_lib.papers.golubev2003`).

Examples
--------
>>> import numpy as np
>>> p = RobotParams()
>>> round(p.zc, 6), round(p.zc_bar, 6)        # criterion (4.6): z'_c > bar z'_c
(0.82, 0.272222)
>>> mu1, mu2 = mu_roots(p)
>>> round(mu1, 2), round(mu2, 2)              # §7 prints -7.3 and 11.5
(-7.29, 11.52)
>>> k = voltage_gains(p, [-1.0, -1.01, -1.02, -1.03, -1.04])
>>> np.round(k, 3)                             # §7 prints -64, 4.49, -14.4, 0.53, -0.95
array([-64.018,   4.496, -14.368,   0.531,  -0.951])
"""

from __future__ import annotations

from rootstab_lib.models.balancing_robot.camera import camera_ratio, flywheel_offset_speed
from rootstab_lib.models.balancing_robot.linear import (
    Coefficients,
    char_poly_coeffs,
    coefficients,
    kappa_gains,
    linear_model,
    mu_roots,
)
from rootstab_lib.models.balancing_robot.mechanics import (
    Derivation,
    FGammaExtrema,
    accelerations,
    derivation,
    energy,
    f_gamma,
    f_gamma_extrema,
    mass_matrix,
    reduce_trig,
)
from rootstab_lib.models.balancing_robot.motions import (
    beta_ddot_constant_tilt,
    beta_prescribed_alpha,
    hold_tilt_torque,
    maneuver_increment,
    phi_ddot_consistency,
)
from rootstab_lib.models.balancing_robot.motor import (
    K4ZeroDesign,
    chi,
    gains_k4_zero,
    parameter_error_abscissa,
    voltage_gains,
)
from rootstab_lib.models.balancing_robot.params import RobotParams
from rootstab_lib.models.balancing_robot.region import (
    RegionCoefficients,
    RelayTrajectory,
    Strip,
    min_control_amplitude,
    region_coefficients,
    region_coefficients_paper,
    relay_trajectory,
    stabilisable_strip,
)
from rootstab_lib.models.balancing_robot.simulation import (
    EnergyBalance,
    SimResult,
    design_poles,
    energy_balance,
    k_section_rounds,
    max_recoverable_tilt,
    max_recoverable_tilts,
    recoverable_tilt_scan,
    recovers,
    recovers_batch,
    simulate,
)

__all__ = [
    "Coefficients",
    "Derivation",
    "EnergyBalance",
    "FGammaExtrema",
    "K4ZeroDesign",
    "RegionCoefficients",
    "RelayTrajectory",
    "RobotParams",
    "SimResult",
    "Strip",
    "accelerations",
    "beta_ddot_constant_tilt",
    "beta_prescribed_alpha",
    "camera_ratio",
    "char_poly_coeffs",
    "chi",
    "coefficients",
    "derivation",
    "design_poles",
    "energy",
    "energy_balance",
    "f_gamma",
    "f_gamma_extrema",
    "flywheel_offset_speed",
    "gains_k4_zero",
    "hold_tilt_torque",
    "k_section_rounds",
    "kappa_gains",
    "linear_model",
    "maneuver_increment",
    "mass_matrix",
    "max_recoverable_tilt",
    "max_recoverable_tilts",
    "parameter_error_abscissa",
    "min_control_amplitude",
    "mu_roots",
    "phi_ddot_consistency",
    "recoverable_tilt_scan",
    "recovers",
    "recovers_batch",
    "reduce_trig",
    "region_coefficients",
    "region_coefficients_paper",
    "relay_trajectory",
    "simulate",
    "stabilisable_strip",
    "voltage_gains",
]
