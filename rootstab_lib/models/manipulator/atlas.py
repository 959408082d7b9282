"""The complete classification of the (γ3, γ2/γ1) plane: rays and atlas (Borovoy 1990, §§7–8).
"""

from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np

from rootstab_lib.models.manipulator.crossings import LABELS, classify
from rootstab_lib.models.manipulator.params import ManipulatorParams, Plant, _plant
from rootstab_lib.models.manipulator.slopes import slopes
from rootstab_lib.validation import in_supported_range, integer, positive, real_scalar

__all__ = [
    "RayKind",
    "AtlasSegment",
    "AtlasRow",
    "ray_kinds",
    "atlas_table",
]


class RayKind(NamedTuple):
    """One range of ray slopes with one kind of stable set (an item of :func:`ray_kinds`).

    Parameters
    ----------
    r_lo, r_hi : float
        The range ``r_lo < r < r_hi`` of the slope :math:`r = \\gamma_2/\\gamma_1`, 1/s.
    kind : str
        One of :data:`LABELS`.

    Examples
    --------
    >>> ray_kinds(Plant(2, 1, 1, 1, 1), 0.1)[0].kind
    'all'
    """

    r_lo: float
    r_hi: float
    kind: str


class AtlasSegment(NamedTuple):
    """One segment of the ray slope in a row of the atlas (:func:`atlas_table`).

    Parameters
    ----------
    lower, upper : str
        Names of the bounding slopes: ``"0"``, ``"l5"``, ``"l1"``, ``"l2"``, ``"l8"``, ``"inf"``.
    kind : str
        The kind of stable set of K on the segment (one of :data:`LABELS`).

    Examples
    --------
    >>> atlas_table(Plant(2, 1, 1, 1, 1))[0].segments[0]
    AtlasSegment(lower='0', upper='l5', kind='all')
    """

    lower: str
    upper: str
    kind: str


class AtlasRow(NamedTuple):
    """One range of γ3 of the stability atlas with its five segments (:func:`atlas_table`).

    Parameters
    ----------
    gamma3 : tuple of float
        ``(lo, hi)``, the range of :math:`\\gamma_3` (the scan's ends stand for 0 and ∞).
    segments : tuple of AtlasSegment
        The five segments of :math:`r = \\gamma_2/\\gamma_1`, in increasing order.

    Examples
    --------
    >>> len(atlas_table(Plant(2, 1, 1, 1, 1))[0].segments)
    5
    """

    gamma3: tuple[float, float]
    segments: tuple[AtlasSegment, ...]



def ray_kinds(params: ManipulatorParams | Plant, gamma3: float) -> list[RayKind]:
    r"""The complete classification along the rays :math:`\gamma_2 = r\gamma_1` (γ1 > 0).

    Parameters
    ----------
    params : ManipulatorParams or Plant
        The plant (only the reduced constants of eq. (1.4) matter).
    gamma3 : float
        :math:`\gamma_3 = \kappa_3 > 0` (eq. (1.5), condition (1.3)).

    Returns
    -------
    list of RayKind
        ``[(r_lo, r_hi, kind), ...]`` covering (0, ∞), r in the units of the slopes (1/s);
        neighbouring ranges have different kinds.

    Raises
    ------
    TypeError
        If ``params`` is not a plant.
    ValueError
        If ``gamma3`` is not finite and > 0.

    Notes
    -----
    Why it is correct: the kind of stable set can change only on the lines :math:`l_5`
    (crossings appear, D = 0 with B > 0, eq. (3.4)), :math:`l_1` (the initial pair crosses the
    axis, :math:`z_\pm = a_2`, :math:`K_\pm = 0`), :math:`l_2` (:math:`z_\pm = b_2`,
    :math:`K_\pm = \infty`) and :math:`l_8` (:math:`K_+ = K_-`, eq. (5.5)): :math:`K(z)` of
    (3.1) vanishes only at z = 0, a2 and blows up only at z = b2, and :math:`z_\pm \ne 0`
    for γ1γ2γ3 ≠ 0.  So the kind is evaluated once between consecutive breakpoints
    :math:`0 < l_5 \le \min(l_1, l_2) \le \max(l_1, l_2) < l_8` (orderings (7.1), (7.3),
    §8) and equal neighbours are merged.

    Examples
    --------
    >>> [(k, round(lo, 3)) for lo, hi, k in ray_kinds(Plant(2, 1, 1, 1, 1), 0.1)]
    [('all', 0.0), ('two', 1.62), ('low', 1.65), ('band', 2.0), ('none', 2.2)]
    """
    pl = _plant(params)
    real_scalar(gamma3, "gamma3")
    sl = slopes(pl, gamma3)
    br = sorted({float(sl.l5), float(sl.l1), float(sl.l2), float(sl.l8)})
    edges = [0.0, *br, math.inf]
    mids = [0.5 * br[0]] + [0.5 * (a + b) for a, b in zip(br, br[1:], strict=False)] + \
        [2 * br[-1]]
    code = classify(pl, np.ones(len(mids)), np.array(mids), gamma3).code
    out: list[RayKind] = []
    for i, cd in enumerate(code):
        lab = LABELS[int(cd)]
        if out and out[-1].kind == lab:
            out[-1] = RayKind(out[-1].r_lo, edges[i + 1], lab)
        else:
            out.append(RayKind(edges[i], edges[i + 1], lab))
    return out


def _segment_kinds(pl: Plant, g3: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Kinds on the five r-segments cut by l5 <= min(l1,l2) <= max(l1,l2) < l8 (vectorised)."""
    sl = slopes(pl, g3)
    lo12 = np.minimum(sl.l1, sl.l2)
    hi12 = np.maximum(sl.l1, sl.l2)
    br = np.stack([sl.l5, lo12, hi12, sl.l8], axis=-1)
    mids = np.stack([0.5 * br[..., 0], 0.5 * (br[..., 0] + br[..., 1]),
                     0.5 * (br[..., 1] + br[..., 2]), 0.5 * (br[..., 2] + br[..., 3]),
                     2 * br[..., 3]], axis=-1)
    G3 = np.broadcast_to(np.asarray(g3, dtype=float)[..., None], mids.shape)
    code = classify(pl, np.ones_like(mids), mids, G3).code
    return code, sl.l1 < sl.l2


def atlas_table(params: ManipulatorParams | Plant, gamma3_min: float = 1e-4,
                gamma3_max: float = 1e4, n: int = 4000) -> list[AtlasRow]:
    r"""The complete classification of the (γ3, γ2/γ1) plane (γ1 > 0): the stability atlas.

    Parameters
    ----------
    params : ManipulatorParams or Plant
        The plant.
    gamma3_min, gamma3_max : float
        The scanned range of :math:`\gamma_3`, ``0 < gamma3_min < gamma3_max`` (it stands for
        (0, ∞): outside :math:`(L_1/10, 10L_3)` nothing changes).
    n : int
        Number of points of the log grid (>= 2).

    Returns
    -------
    list of AtlasRow
        For every range of γ3 on which the kinds do not change, the kind of stable set of K on
        each of the five segments of the ray slope r = γ2/γ1,
        :math:`(0, l_5)`, :math:`(l_5, \min(l_1,l_2))`, :math:`(\min, \max(l_1, l_2))`,
        :math:`(\max, l_8)`, :math:`(l_8, \infty)`.

    Raises
    ------
    TypeError
        If ``params`` is not a plant or ``n`` is not an int.
    ValueError
        If the range is not ``0 < gamma3_min < gamma3_max`` (finite) or ``n < 2``.

    Notes
    -----
    Why it is correct: these five segments are bounded by the only lines where the kind can
    change (see :func:`ray_kinds`), and within a segment the kind is constant, so one
    classification (:func:`classify`) per segment decides it.  The γ3-ranges are found by
    scanning a log grid of ``n`` values and bisecting every change of the kinds (or of the order
    of :math:`l_1, l_2`) to 1e-12 relative; they come out as the thresholds
    :math:`L_1, L_2, L_3` of §7 (eqs. (7.2), (7.4); checked in the tests).

    Examples
    --------
    >>> rows = atlas_table(Plant(2, 1, 1, 1, 1))
    >>> [round(r.gamma3[1], 6) for r in rows[:-1]]           # L1, L2, L3 = 1/6, 1/3, 1
    [0.166667, 0.333333, 1.0]
    >>> [seg.kind for seg in rows[0].segments]
    ['all', 'two', 'low', 'band', 'none']
    """
    pl = _plant(params)
    gamma3_min = in_supported_range(positive(gamma3_min, "gamma3_min"), "gamma3_min")
    gamma3_max = in_supported_range(positive(gamma3_max, "gamma3_max"), "gamma3_max")
    if not gamma3_min < gamma3_max:
        raise ValueError(f"gamma3_max: must exceed gamma3_min (got {gamma3_max!r} <= "
                         f"{gamma3_min!r})")
    n = integer(n, "n", minimum=2, maximum=1_000_000)
    g = np.geomspace(gamma3_min, gamma3_max, n)
    code, l1_lt_l2 = _segment_kinds(pl, g)
    key = np.concatenate([code, l1_lt_l2[:, None]], axis=1)
    change = np.nonzero(np.any(key[1:] != key[:-1], axis=1))[0]
    cuts = []
    for i in change:
        a, b = g[i], g[i + 1]
        ka = key[i]
        for _ in range(60):
            mid = math.sqrt(a * b)
            c, lt = _segment_kinds(pl, np.array([mid]))
            km = np.concatenate([c[0], lt])
            if np.array_equal(km, ka):
                a = mid
            else:
                b = mid
            if b / a - 1 < 1e-12:
                break
        cuts.append(math.sqrt(a * b))
    edges = [gamma3_min, *cuts, gamma3_max]
    rows = []
    for j in range(len(edges) - 1):
        gm = math.sqrt(edges[j] * edges[j + 1])
        c, lt = _segment_kinds(pl, np.array([gm]))
        names = ["0", "l5", "l1" if lt[0] else "l2", "l2" if lt[0] else "l1", "l8", "inf"]
        segs = tuple(AtlasSegment(names[i], names[i + 1], LABELS[int(c[0, i])])
                     for i in range(5))
        rows.append(AtlasRow((edges[j], edges[j + 1]), segs))
    return rows


