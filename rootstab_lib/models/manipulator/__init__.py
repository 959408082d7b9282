r"""Manipulator with force feedback (Borovoy 1990): model, slopes, stable sets of K.

The mechanism (fig. 1 of Borovoy 1990): a rod of mass :math:`M` moves along :math:`x`, driven by
a DC motor (rotor inertia :math:`J`) through an ideal gear (:math:`x = \rho\varphi`); the end
effector of mass :math:`m` hangs on an elastic force sensor of stiffness :math:`\nu` (deformation
:math:`\varepsilon`).  Equations of motion, eq. (1.1) of Borovoy 1990,

.. math::

   M\ddot x = -\theta\dot x + \nu\varepsilon + F,\quad
   J\ddot\varphi = -c_2\dot\varphi + c_1u - \rho F,\quad
   m(\ddot x + \ddot\varepsilon) = -\nu\varepsilon,\quad x = \rho\varphi,

and the control law with amplifier lag :math:`\tau`, eq. (1.2),

.. math::

   \tau\dot u = -u - kv,\qquad
   v = \kappa_1[(x - x_*) - \kappa_3(\varepsilon - \varepsilon_*)] + \kappa_2(\dot x - \dot x_*).

With :math:`J_1 = J + \rho^2(M+m)`, :math:`J_2 = J + \rho^2M`, :math:`\sigma = c_2 + \rho^2\theta`
(eq. (1.4)), :math:`\beta = \rho c_1`, :math:`\gamma_1 = \sigma/\beta + k\kappa_2`,
:math:`\gamma_2 = k\kappa_1(1+\kappa_3)`, :math:`\gamma_3 = \kappa_3` (eq. (1.5)) and
:math:`K = \nu J_1/(mJ_2)`, the characteristic equation of the motion in deviations is, eqs.
(1.7)–(1.8),

.. math::

   \Phi_5(\lambda) + K\Psi_3(\lambda) = 0,\quad
   \Phi_5 = \lambda^5 + a_1\lambda^4 + a_2\lambda^3 + a_3\lambda^2,\quad
   \Psi_3 = \lambda^3 + b_1\lambda^2 + b_2\lambda + b_3,

   a_1 = \frac{\sigma}{J_2} + \frac1\tau,\ a_2 = \frac{\beta\gamma_1}{J_2\tau},\
   a_3 = \frac{\beta\gamma_2}{J_2\tau},\
   b_1 = \frac{\sigma}{J_1} + \frac1\tau,\ b_2 = \frac{\beta\gamma_1}{J_1\tau},\
   b_3 = \frac{\beta\gamma_2}{J_1\tau(1+\gamma_3)}.

The stable set in :math:`K > 0` follows from the crossing equation (3.2), corrected (see
``rootstab_lib.papers.borovoy1990``): :math:`Az^2 - Bz + C = 0`, :math:`z = \omega^2`,
:math:`A = a_1 - b_1`, :math:`B = a_3 + a_1b_2 - a_2b_1 - b_3`, :math:`C = a_3b_2 - a_2b_3`; the
pair at :math:`z_-` crosses to the right, the pair at :math:`z_+` to the left (eq. (4.2)), at
:math:`K(z) = z(a_2 - z)/(b_2 - z)` (second equation of (3.1)).

The package follows the paper's sections:

* :mod:`~rootstab_lib.models.manipulator.params` — §1: parameters (1.1), reduced constants
  (1.4), gains ↔ γ (1.5), K ↔ ν (1.8);
* :mod:`~rootstab_lib.models.manipulator.equation` — §1: Φ5, Ψ3 (1.7)–(1.8) and their sympy
  derivation;
* :mod:`~rootstab_lib.models.manipulator.slopes` — §§2–7: slopes l1…l8, thresholds L0…L3;
* :mod:`~rootstab_lib.models.manipulator.crossings` — §§3–6, 9: crossings (3.1)–(4.2),
  classification, exact stable sets;
* :mod:`~rootstab_lib.models.manipulator.atlas` — §§7–8: rays and the atlas;
* :mod:`~rootstab_lib.models.manipulator.scans` — grid checks of the classification;
* :mod:`~rootstab_lib.models.manipulator.motion` — state space and free motion.

Examples
--------
>>> p = ManipulatorParams(M=2.0, m=0.5, J=1e-5, rho=5e-4, theta=10.0, c1=0.025, c2=1.25e-3,
...                       tau=2e-3, k=10.0)
>>> round(p.J1 / p.J2, 6)
1.011905
>>> plant = Plant.dimensionless(Fraction(1, 2), 1)   # J2/J1 = 1/2, sigma tau/J1 = 1
>>> stable_K_intervals(plant, 1, 1, Fraction(1, 10))   # exact input: exact answer
[StabilityInterval(lower=0, upper=oo)]
>>> stable_K_intervals(plant, 1, Fraction(11, 5), Fraction(1, 10))   # gamma2 = l2 gamma1
[StabilityInterval(lower=0, upper=16/15)]
>>> [(round(iv.lower_float, 4), round(iv.upper_float, 4))
...  for iv in stable_K_intervals(plant, 1.0, 2.05, 0.1)]
[(0.0, 1.6093), (3.2271, inf)]
"""

from __future__ import annotations

from fractions import Fraction  # noqa: F401  (the examples above use it)

from rootstab_lib.models.manipulator.atlas import (
    AtlasRow,
    AtlasSegment,
    RayKind,
    atlas_table,
    ray_kinds,
)
from rootstab_lib.models.manipulator.crossings import (
    LABEL_TEXT,
    LABELS,
    Classification,
    Crossings,
    classify,
    classify_by_rootlocus,
    crossings,
    stable_K_intervals,
)
from rootstab_lib.models.manipulator.equation import (
    ABCoefficients,
    CharacteristicDerivation,
    MechanicsDerivation,
    ab_coefficients,
    characteristic_coefficients,
    characteristic_coefficients_batch,
    check_gammas,
    derive_characteristic_equation,
    derive_equations_of_motion,
    phi_psi,
)
from rootstab_lib.models.manipulator.motion import (
    state_matrix,
    time_response,
)
from rootstab_lib.models.manipulator.params import (
    K_from_nu,
    ManipulatorParams,
    Plant,
    gains_to_gammas,
    gammas_to_gains,
    nu_from_K,
)
from rootstab_lib.models.manipulator.scans import (
    ClassificationCheck,
    check_classification_eig,
    check_classification_exact,
    rhp_count_changes,
)
from rootstab_lib.models.manipulator.slopes import (
    NamedQuantity,
    Slopes,
    Thresholds,
    named_quantities,
    slopes,
    thresholds,
)

__all__ = [
    "RayKind",
    "AtlasSegment",
    "AtlasRow",
    "ray_kinds",
    "atlas_table",
    "Crossings",
    "Classification",
    "LABELS",
    "LABEL_TEXT",
    "crossings",
    "classify",
    "classify_by_rootlocus",
    "stable_K_intervals",
    "ABCoefficients",
    "ab_coefficients",
    "check_gammas",
    "characteristic_coefficients_batch",
    "phi_psi",
    "characteristic_coefficients",
    "CharacteristicDerivation",
    "derive_characteristic_equation",
    "derive_equations_of_motion",
    "MechanicsDerivation",
    "state_matrix",
    "time_response",
    "ManipulatorParams",
    "Plant",
    "gains_to_gammas",
    "gammas_to_gains",
    "K_from_nu",
    "nu_from_K",
    "ClassificationCheck",
    "check_classification_exact",
    "check_classification_eig",
    "rhp_count_changes",
    "Slopes",
    "Thresholds",
    "named_quantities",
    "NamedQuantity",
    "slopes",
    "thresholds",
]
