"""Environment that perturbs floating-point round-off, to prove that stored outputs are portable.

Not a test module (no ``test_`` prefix): imported by ``tests/test_notebooks.py``; also runnable
(``python tests/perturbed_numerics.py`` prints the settings as shell assignments).

Two settings change which kernels compute the same float operations, so that round-off differs
from the run that stored the notebooks, as it does on another CPU:

* ``OPENBLAS_CORETYPE``: the oldest OpenBLAS kernel family that runs on this architecture
  (``Prescott`` on x86-64, ``ARMV8`` on aarch64), instead of the one OpenBLAS picks for this CPU
  (numpy's and scipy's wheels both bundle a DYNAMIC_ARCH OpenBLAS that honours it);
* ``NPY_DISABLE_CPU_FEATURES``: every SIMD feature numpy *found* on this machine beyond its
  compiled baseline (read at run time from ``numpy._core._multiarray_umath``, so it works on any
  CPU; baseline features cannot be disabled and numpy refuses to start if one is named).
"""

from __future__ import annotations

import os
import platform
import subprocess
import sys

LOWEST_OPENBLAS_CORE = {"x86_64": "Prescott", "amd64": "Prescott", "aarch64": "ARMV8",
                        "arm64": "ARMV8"}


def found_simd_features(python: str = sys.executable) -> list[str]:
    """The dispatchable SIMD features numpy found on this CPU (baseline excluded).

    Asked in a fresh interpreter *without* any ``NPY_DISABLE_CPU_FEATURES`` so that the answer
    does not depend on the calling process's own settings.
    """
    code = ("from numpy._core import _multiarray_umath as m\n"
            "print(' '.join(f for f in m.__cpu_dispatch__ if m.__cpu_features__.get(f)))")
    env = {k: v for k, v in os.environ.items() if k != "NPY_DISABLE_CPU_FEATURES"}
    out = subprocess.run([python, "-c", code], capture_output=True, text=True, check=True,
                         env=env)
    return out.stdout.split()


def perturbed_env(base: dict[str, str] | None = None,
                  python: str = sys.executable) -> dict[str, str]:
    """``base`` (default: ``os.environ``) plus the two round-off-perturbing settings."""
    env = dict(os.environ if base is None else base)
    core = LOWEST_OPENBLAS_CORE.get(platform.machine().lower())
    if core:
        env["OPENBLAS_CORETYPE"] = core
    features = found_simd_features(python)
    if features:
        env["NPY_DISABLE_CPU_FEATURES"] = " ".join(features)
    return env


if __name__ == "__main__":
    env = perturbed_env({})
    for k in ("OPENBLAS_CORETYPE", "NPY_DISABLE_CPU_FEATURES"):
        if k in env:
            print(f"{k}='{env[k]}'")
