"""Test-session setup shared by every test module."""

from __future__ import annotations

import pytest

from rigidmotion import _backend


@pytest.fixture(scope="session", autouse=True)
def _compiled_kernels_ready():
    """Load (or compile) every numba kernel before the first test, if numba is the backend.

    Otherwise the first call of each kernel, inside whichever test happens to make it, pays
    for importing numba and compiling, and hypothesis's per-example deadline fails that test.
    """
    _backend.warm_up()
