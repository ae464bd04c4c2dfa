"""The first call in a fresh process: a small batch never imports numba (default mode).

In the default mode (numba installed, ``RIGIDMOTION_BACKEND`` unset), a batch below
``_backend.COMPILE_MIN`` items runs on the numpy path unless its kernel's compiled loop is
loaded already, so that a script that converts a few poses does not pay for importing numba;
a batch of ``COMPILE_MIN`` items takes the compiled path. Each case runs in a subprocess of
its own (a fresh ``sys.modules``). No timing is asserted: only which modules are imported, and
that the two paths agree.
"""

from __future__ import annotations

import io
import os
import subprocess
import sys
import textwrap

import numpy as np
import pytest

import rigidmotion as rm
from rigidmotion import _backend

HAVE_NUMBA = "numba" in _backend.available()
needs_numba = pytest.mark.skipif(not HAVE_NUMBA, reason="numba is not installed")

#: The six bulk conversions, as a function of unit quaternions ``q``, vectors ``v``, rotation
#: vectors ``r`` and rotation matrices ``R`` of one batch.
_SIX = textwrap.dedent("""
    import numpy as np
    import rigidmotion as rm

    def inputs(n, seed=0):
        rng = np.random.default_rng(seed)
        q = rng.normal(size=(n, 4))
        q /= np.linalg.norm(q, axis=1, keepdims=True)
        v, r = rng.normal(size=(n, 3)), rng.normal(size=(n, 3))
        return q, v, r

    def six(q, v, r, R):
        return [rm.rotation_matrix_from_quat(q), rm.quat_from_rotation_matrix(R),
                rm.quat_mul(q, q[::-1]), rm.rotation_matrix_from_rotvec(r),
                rm.rotvec_from_rotation_matrix(R), rm.quat_rotate(q, v)]
""")


def _run(code: str, **env) -> str:
    """Run ``code`` after :data:`_SIX` in a fresh interpreter, in the default mode unless
    ``env`` says otherwise; its standard output."""
    full = {k: v for k, v in os.environ.items() if k != "RIGIDMOTION_BACKEND"}
    full.update(env)
    done = subprocess.run([sys.executable, "-c", _SIX + textwrap.dedent(code)],
                          capture_output=True, text=True, env=full, timeout=600)
    assert done.returncode == 0, done.stderr[-3000:]
    return done.stdout.strip()


@pytest.mark.slow
def test_small_calls_of_the_six_conversions_do_not_import_numba():
    out = _run("""
        import sys
        for n in (1, 100):
            q, v, r = inputs(n)
            six(q, v, r, rm.rotation_matrix_from_quat(q))
            six(q[0], v[0], r[0], rm.rotation_matrix_from_quat(q[0]))   # no batch axis
        print("numba" in sys.modules)
    """)
    assert out == "False"


@needs_numba
@pytest.mark.slow
def test_a_call_of_compile_min_items_imports_numba_then_small_calls_run_compiled():
    out = _run("""
        import sys
        from rigidmotion import _backend
        from rigidmotion._generated import euler_parameters as gen, quaternion as qgen
        q, v, r = inputs(_backend.COMPILE_MIN)
        small = "numba" in sys.modules
        rm.rotation_matrix_from_quat(q[:-1])              # one item fewer: numpy path
        before = "numba" in sys.modules
        rm.rotation_matrix_from_quat(q)
        print(small, before, "numba" in sys.modules,
              _backend._compiled.get(gen.rotation_matrix_from_quat) is not None,
              _backend._compiled.get(qgen.quat_mul) is not None)
    """)
    assert out == "False False True True False"


@needs_numba
@pytest.mark.slow
def test_warm_up_loads_every_kernel_in_the_default_mode():
    out = _run("""
        from rigidmotion import _backend
        from rigidmotion._generated import quaternion as gen
        count = _backend.warm_up()
        print(count > 0, _backend._compiled.get(gen.quat_mul) is not None)
    """)
    assert out == "True True"


@needs_numba
@pytest.mark.slow
def test_small_calls_agree_with_the_compiled_path_to_a_few_ulps():
    """The same small batches in a process that never imports numba and with the compiled
    path forced. Unit quaternions and vectors, rotation vectors of norm up to pi: each output
    is compared to two ulps of its scale (1, or pi for a rotation vector), since the sine and
    cosine of numba (LLVM's libm) and of numpy may each differ by an ulp."""
    code = """
        import sys
        results = []
        for n in (1, 100):
            q, v, r = inputs(n, seed=n)
            v /= np.linalg.norm(v, axis=1, keepdims=True)
            r *= np.pi * np.random.default_rng(n).uniform(size=(n, 1)) / np.linalg.norm(
                r, axis=1, keepdims=True)
            results += six(q, v, r, rm.rotation_matrix_from_quat(q))
        np.savez(sys.stdout.buffer, *results)
    """
    full = {k: v for k, v in os.environ.items() if k != "RIGIDMOTION_BACKEND"}
    got = {}
    for mode in ("", "numba"):
        env = dict(full, RIGIDMOTION_BACKEND=mode) if mode else full
        done = subprocess.run([sys.executable, "-c", _SIX + textwrap.dedent(code)],
                              capture_output=True, env=env, timeout=600, check=True)
        with np.load(io.BytesIO(done.stdout)) as stored:
            got[mode] = [stored[f"arr_{k}"] for k in range(len(stored.files))]
    scales = [1.0, 1.0, 1.0, 1.0, np.pi, 1.0] * 2      # the order of six(), for n = 1 and 100
    for a, b, scale in zip(got[""], got["numba"], scales, strict=True):
        np.testing.assert_allclose(a, b, rtol=0, atol=2 * np.spacing(scale))


@pytest.mark.parametrize("n", [1, 5, 100, 300])
def test_the_numpy_path_of_a_small_batch_agrees_with_the_compiled_path(n):
    """In this process: what the default mode runs for a small batch before numba is loaded
    (the numpy path, its uncompiled loop for a few items) against the compiled path forced,
    to a few ulps."""
    if not HAVE_NUMBA:
        pytest.skip("numba is not installed")
    rng = np.random.default_rng(n)
    q = rng.normal(size=(n, 4))
    q /= np.linalg.norm(q, axis=1, keepdims=True)
    v = rng.normal(size=(n, 3))
    v /= np.linalg.norm(v, axis=1, keepdims=True)

    def three():
        return [rm.rotation_matrix_from_quat(q), rm.quat_mul(q, q[::-1]), rm.quat_rotate(q, v)]

    with _backend.using("numpy"):
        numpy_path = three()
    with _backend.using("numba"):
        forced = three()
    for a, b in zip(numpy_path, forced, strict=True):
        np.testing.assert_allclose(a, b, rtol=0, atol=4e-16)
