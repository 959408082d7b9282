"""Transfer-function input of :class:`~rootstab_lib.rootlocus.RootLocus` (python-control or
scipy.signal objects, duck-typed: the library does not import either)."""

from __future__ import annotations

from typing import Any

import numpy as np


def _is_transfer_function(obj: Any) -> bool:
    return type(obj).__name__ == "TransferFunction" and hasattr(obj, "num") and hasattr(obj, "den")


def _tf_coeffs(G: Any, name: str = "G") -> tuple[np.ndarray, np.ndarray]:
    """(den, num) coefficient lists of a continuous-time SISO transfer function (python-control:
    ``num[0][0]``; scipy.signal: a 1-D ``num``); ``name`` is the argument named in errors."""
    if getattr(G, "ninputs", 1) != 1 or getattr(G, "noutputs", 1) != 1:
        raise ValueError(f"{name}: only SISO transfer functions define a family den + rho*num")
    dt = getattr(G, "dt", 0)
    if dt not in (0, None) and dt is not False:
        raise ValueError(f"{name}: must be continuous-time (dt = 0); Hurwitz stability is for "
                         "s-domain")

    def siso(c: Any, part: str) -> np.ndarray:
        while isinstance(c, list | tuple):  # python-control: outputs x inputs lists
            if len(c) != 1:
                raise ValueError(f"{name}: only SISO transfer functions define a family "
                                 "den + rho*num")
            c = c[0]
        try:
            arr = np.atleast_1d(np.asarray(c, dtype=float))
        except (TypeError, ValueError):
            raise TypeError(f"{name} ({part}): coefficients must be real numbers") from None
        if arr.ndim == 2 and arr.shape[0] == 1:  # scipy.signal: one output row
            arr = arr[0]
        if arr.ndim != 1:
            raise ValueError(f"{name}: only SISO transfer functions define a family "
                             "den + rho*num")
        return arr

    num, den = siso(G.num, "numerator"), siso(G.den, "denominator")
    for part, arr in (("numerator", num), ("denominator", den)):
        if not np.all(np.isfinite(arr)):
            raise ValueError(f"{name} ({part}): coefficients must be finite")
    num = num[np.argmax(num != 0):] if np.any(num) else num[:0]
    den = den[np.argmax(den != 0):] if np.any(den) else den[:0]
    if num.size == 0:
        raise ValueError(f"{name} (numerator): G is identically zero")
    if den.size == 0:
        raise ValueError(f"{name} (denominator): identically zero")
    if num.size > den.size:
        raise ValueError(f"{name}: improper transfer function (deg num > deg den)")
    return den.astype(float), num.astype(float)
