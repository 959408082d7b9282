"""Helpers shared by the chapter modules (private)."""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import Any


def fmt(v: float) -> str:
    """A number for a widget message: 4 significant digits, true minus sign, ±∞."""
    if v == math.inf:
        return "∞"
    if v == -math.inf:
        return "−∞"
    return f"{v:.4g}".replace("-", "−")


def intervals_text(intervals: Sequence[Any], var: str = "ρ") -> str:
    """``"stable for a < ρ < b or …"`` from intervals with ``lower_float``/``upper_float``."""
    if not intervals:
        return f"stable for no {var}"
    parts = [f"{fmt(iv.lower_float)} < {var} < {fmt(iv.upper_float)}" for iv in intervals]
    return "stable for " + " or ".join(parts)


def axes_or_none(ax: Any) -> Any:
    """``ax`` if it is ``None`` or a matplotlib ``Axes``; ``TypeError`` naming ``ax`` otherwise.

    The one check of the chapters' drawing functions' ``ax`` argument (each then makes its own
    figure when ``ax`` is ``None``).
    """
    from matplotlib.axes import Axes

    if ax is not None and not isinstance(ax, Axes):
        raise TypeError(f"ax: expected a matplotlib Axes, got {type(ax).__name__}")
    return ax
