"""Shared test settings.

Hypothesis: the "ci" profile (loaded by default) keeps property tests modest so that each test
file runs in well under a minute on 2 cores; ``deadline=None`` because exact sympy arithmetic
has a variable cost.  Select another profile with ``HYPOTHESIS_PROFILE=dev pytest ...``.
"""

import os

from hypothesis import HealthCheck, settings

settings.register_profile(
    "ci",
    max_examples=40,
    deadline=None,
    suppress_health_check=[HealthCheck.too_slow],
    print_blob=True,
)
settings.register_profile("dev", max_examples=300, deadline=None)
settings.load_profile(os.environ.get("HYPOTHESIS_PROFILE", "ci"))
