"""Helpers shared by the chapter modules (private)."""

from __future__ import annotations

import math
import numbers
from collections.abc import Sequence
from typing import Any


def finite_real(name: str, v: Any) -> float:
    """``v`` as a finite float; ``TypeError``/``ValueError`` naming ``name`` otherwise."""
    if isinstance(v, bool) or not isinstance(v, numbers.Real):
        raise TypeError(f"{name}: must be a real number, got {type(v).__name__}")
    f = float(v)
    if not math.isfinite(f):
        raise ValueError(f"{name}: must be finite, got {v!r}")
    return f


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
