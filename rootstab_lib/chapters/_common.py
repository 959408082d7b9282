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
