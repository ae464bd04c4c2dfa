"""Test-session setup shared by every test module."""

from __future__ import annotations

import os

import pytest
from hypothesis import HealthCheck, settings

from rigidmotion import _backend

# One hypothesis profile for the whole suite. No per-example deadline and no health check on
# speed: a result must not depend on how busy the machine is. Derandomized, so that every
# machine runs the same examples; a failure prints the example and the blob to reproduce it
# (``@reproduce_failure``). ``HYPOTHESIS_PROFILE=explore`` searches afresh on each run.
_COMMON = {"deadline": None, "print_blob": True, "database": None,
           "suppress_health_check": [HealthCheck.too_slow]}
settings.register_profile("rigidmotion", derandomize=True, **_COMMON)
settings.register_profile("explore", derandomize=False, **_COMMON)
settings.load_profile(os.environ.get("HYPOTHESIS_PROFILE", "rigidmotion"))


@pytest.fixture(params=["numpy", "numba"])
def backend(request):
    """Run a test on each path of the package, the numpy kernels and the compiled loops (the
    second skipped where numba is not installed); the backend chosen before is restored."""
    if request.param not in _backend.available():
        pytest.skip("numba is not installed")
    with _backend.using(request.param):
        yield request.param


@pytest.fixture(scope="session", autouse=True)
def _compiled_kernels_ready():
    """Load (or compile) every numba kernel before the first test, if numba is the backend.

    No test depends on it (there are no deadlines); it keeps the cost of compiling out of
    whichever test happens to make the first call of a kernel.
    """
    _backend.warm_up()
