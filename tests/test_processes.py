"""The package in worker processes and threads: every start method, after a large call.

A process that has run a parallel loop of the compiled path and then forks must not hang or
be terminated in the child (GNU OpenMP is not safe across fork; see
``rigidmotion._backend._parallel_allowed``). Each case runs in a subprocess of its own, so
that a hang is a failed test (the timeout is far above the seconds a case takes) and not a
hung suite.
"""

from __future__ import annotations

import importlib.util
import os
import subprocess
import sys
import textwrap
import threading

import numpy as np
import pytest

import rigidmotion as rm
from rigidmotion import _backend

pytestmark = pytest.mark.slow   # left out of `make quick`

HAVE_NUMBA = importlib.util.find_spec("numba") is not None
BACKENDS = ["numpy", pytest.param("numba", marks=pytest.mark.skipif(
    not HAVE_NUMBA, reason="numba is not installed"))]
#: Far above what a case needs on a loaded machine; only a hang reaches it.
HANG = 600

_SCRIPT = textwrap.dedent("""
    import multiprocessing as mp
    import sys

    import numpy as np

    import rigidmotion as rm

    def work(q):
        return rm.rotation_matrix_from_quat(q), rm.quat_mul(q, q), rm.quat_rotate(q, q[:, 1:])

    if __name__ == "__main__":
        q = np.random.default_rng(1).normal(size=(3 * {n}, 4))
        expected = work(q)                      # a large call first, in the parent
        with mp.get_context(sys.argv[1]).Pool(2) as pool:
            got = pool.map(work, [q, q[::-1]])
        for a, b in zip(got[0], expected):
            np.testing.assert_array_equal(a, b)
        print("children agree")
""")


@pytest.mark.parametrize("backend", BACKENDS)
@pytest.mark.parametrize("method", ["fork", "spawn", "forkserver"])
def test_a_pool_after_a_large_call_returns_the_right_results(method, backend, tmp_path):
    script = tmp_path / "pool.py"
    script.write_text(_SCRIPT.format(n=_backend.PARALLEL), encoding="utf-8")
    env = dict(os.environ, RIGIDMOTION_BACKEND=backend)
    done = subprocess.run([sys.executable, str(script), method], capture_output=True,
                          text=True, timeout=HANG, env=env, cwd=tmp_path)
    assert done.returncode == 0, done.stderr[-3000:]
    assert "GNU OpenMP" not in done.stderr
    assert done.stdout.strip() == "children agree"


def test_a_forked_child_of_a_parallel_parent_takes_the_serial_loops(monkeypatch):
    monkeypatch.setattr(_backend, "_parallel_pid", [os.getpid() + 1])   # as in such a child
    assert not _backend._parallel_allowed()
    monkeypatch.setattr(_backend, "_parallel_pid", [os.getpid()])
    assert _backend._parallel_allowed()
    monkeypatch.setattr(_backend, "_parallel_pid", [None])
    assert _backend._parallel_allowed()


@pytest.mark.parametrize("backend", BACKENDS)
def test_concurrent_threads_get_the_results_of_one_thread(backend):
    _backend.set_backend(backend)
    try:
        rng = np.random.default_rng(2)
        batches = [rng.normal(size=(2 * _backend.PARALLEL + 7 * k, 4)) for k in range(4)]
        expected = [(rm.rotation_matrix_from_quat(q), rm.quat_mul(q, q[::-1])) for q in batches]
        got, errors = [None] * len(batches), []

        def work(k):
            try:
                for _ in range(3):
                    q = batches[k]
                    got[k] = (rm.rotation_matrix_from_quat(q), rm.quat_mul(q, q[::-1]))
            except Exception as exc:   # reported below, in the main thread
                errors.append(exc)

        threads = [threading.Thread(target=work, args=(k,)) for k in range(len(batches))]
        for t in threads:
            t.start()
        for t in threads:
            t.join(HANG)
        assert not any(t.is_alive() for t in threads), "a thread hung"
        assert not errors, errors
        for (a, b), (c, d) in zip(got, expected, strict=True):
            np.testing.assert_array_equal(a, c)
            np.testing.assert_array_equal(b, d)
    finally:
        _backend.set_backend(None)
