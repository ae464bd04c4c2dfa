"""Peak memory of a call: at most 1.2 times its output, plus one chunk (both paths).

A broadcast argument is never materialised at the size of the batch: the numpy path reads
each chunk of the inputs through views, the compiled path runs over the batch in blocks and
copies an argument only for its block, and the careful path gets its chunks the same way
(``rigidmotion._backend.blocks``). A kernel's extra outputs (the determinant of the matrix
conversions) are allocated per block too (``rigidmotion._runner.EXTRA_BLOCK``). numpy's
allocations are visible to ``tracemalloc``, the compiled loops allocate nothing, so the
traced peak of a call is what it holds at once. Each case also checks the result against the
same call on inputs broadcast explicitly (``np.broadcast_to(...).copy()``) or against a
plain numpy reference.
"""

from __future__ import annotations

import ast
import inspect
import math
import tracemalloc

import numpy as np
import pytest

import rigidmotion as rm
from rigidmotion import _backend, _runner
from rigidmotion._generated import euler_parameters as _ep
from rigidmotion._generated import quaternion as _quat
from rigidmotion._generated import quaternion_rotation as _rot

pytestmark = pytest.mark.filterwarnings("error")

F8 = 8   # bytes of a float64


def _components(kernel) -> int:
    """The number of float64 components of one item of all of a kernel's inputs."""
    return sum(math.prod(s) for s in kernel.signature["inputs"].values())


def _locals(kernel) -> int:
    """Names the numpy kernel assigns: each holds at most one array of one chunk."""
    tree = ast.parse(inspect.getsource(kernel))
    return len({t.id for node in ast.walk(tree) if isinstance(node, ast.Assign)
                for t in node.targets if isinstance(t, ast.Name)})


def _chunk_bytes(kernel, backend: str, careful: bool = False) -> int:
    """What a call may hold besides its output, at most (derived, not measured).

    numpy path, per chunk of ``CHUNK`` items: a copy of the inputs' chunk (``c`` = the
    inputs' components per item; the kernel reads views, so this is a margin), every local
    of the kernel (at most one chunk-long array each; the views of input components are
    counted too, so this is an upper bound) and at most 3 unnamed temporaries in flight
    within one expression: ``CHUNK * (c + locals + 3)`` floats. Compiled path: the block
    copies of the inputs, ``CHUNK * c`` floats (the loop itself allocates nothing). The
    careful path (a refused batch) runs per chunk of ``CHUNK`` items: its inputs (a copy of
    one chunk at most, ``c``), the normalisation of ``numerics.unit_rows`` on an extreme
    chunk (``n2``, the mask, the indices, the exponents and ``sqrt``: 5 arrays of one float
    per item; ``x[items]`` twice, ``scaled``, ``x.copy()`` and the quotient: 5 of ``c``
    floats), then the kernel on the unit rows as on the numpy path: ``CHUNK * (6 c + 5)``
    floats more than the numpy path. The one pass before it (refused) frees what it held
    before the careful path starts.
    """
    c = _components(kernel)
    numpy_path = _backend.CHUNK * (c + _locals(kernel) + 3)
    compiled = _backend.CHUNK * c
    floats = numpy_path if backend == "numpy" else compiled
    if careful:
        floats = max(floats, numpy_path) + _backend.CHUNK * (6 * c + 5)
    return F8 * floats


def _peak(call):
    """The result of ``call()`` and the peak of traced memory during it (a first call before,
    untraced, loads what the call needs once: modules, compiled loops)."""
    call()
    tracemalloc.start()
    try:
        tracemalloc.reset_peak()
        result = call()
        peak = tracemalloc.get_traced_memory()[1]
    finally:
        tracemalloc.stop()
    return result, peak


def _unit(rng, shape):
    q = rng.normal(size=shape)
    return q / np.linalg.norm(q, axis=-1, keepdims=True)


def _check(result, peak, kernel, backend, careful=False):
    bound = 1.2 * result.nbytes + _chunk_bytes(kernel, backend, careful)
    assert peak <= bound, f"peak {peak / 1e6:.2f} MB > {bound / 1e6:.2f} MB"


def test_quat_mul_of_broadcast_arguments(backend):
    rng = np.random.default_rng(1)
    p, q = _unit(rng, (300, 1, 4)), _unit(rng, (1, 300, 4))
    result, peak = _peak(lambda: rm.quat_mul(p, q))
    _check(result, peak, _quat.quat_mul_checked, backend)
    full = [np.broadcast_to(a, (300, 300, 4)).copy() for a in (p, q)]
    np.testing.assert_array_equal(result, rm.quat_mul(*full))
    w = p[..., 0] * q[..., 0] - np.sum(p[..., 1:] * q[..., 1:], axis=-1)
    np.testing.assert_allclose(result[..., 0], w, rtol=0, atol=1e-15)


@pytest.mark.parametrize("shapes", [((1, 4), (200_000, 3)), ((200_000, 4), (3,))],
                         ids=["one_q_many_v", "many_q_one_v"])
def test_quat_rotate_with_one_broadcast_argument(backend, shapes):
    rng = np.random.default_rng(2)
    q, v = _unit(rng, shapes[0]), rng.normal(size=shapes[1])
    result, peak = _peak(lambda: rm.quat_rotate(q, v))
    _check(result, peak, _rot.quat_rotate, backend)
    n = max(q.shape[0] if q.ndim > 1 else 1, v.shape[0] if v.ndim > 1 else 1)
    qf, vf = np.broadcast_to(q, (n, 4)).copy(), np.broadcast_to(v, (n, 3)).copy()
    np.testing.assert_array_equal(result, rm.quat_rotate(qf, vf))
    R = rm.rotation_matrix_from_quat(qf)
    np.testing.assert_allclose(result, np.einsum("nij,nj->ni", R, vf), rtol=0, atol=1e-14)


def test_rotation_matrix_from_quat_of_a_large_batch(backend):
    q = _unit(np.random.default_rng(3), (200_000, 4))
    result, peak = _peak(lambda: rm.rotation_matrix_from_quat(q))
    _check(result, peak, _ep.rotation_matrix_from_quat, backend)
    np.testing.assert_allclose(np.einsum("nij,nkj->nik", result, result),
                               np.broadcast_to(np.eye(3), result.shape), rtol=0, atol=4e-15)
    np.testing.assert_allclose(result[:, 2, 2], 1 - 2 * (q[:, 1] ** 2 + q[:, 2] ** 2),
                               rtol=0, atol=4e-15)


def test_a_refused_batch_on_the_careful_path(backend):
    """One huge quaternion: the guarded kernel refuses the batch, the careful path runs."""
    q = _unit(np.random.default_rng(4), (200_000, 4))
    q_big = q.copy()
    q_big[12345] *= 1e200
    result, peak = _peak(lambda: rm.rotation_matrix_from_quat(q_big))
    _check(result, peak, _ep.rotation_matrix_from_quat, backend, careful=True)
    np.testing.assert_allclose(result, rm.rotation_matrix_from_quat(q), rtol=0, atol=2e-15)


def test_a_broadcast_argument_on_the_careful_path(backend):
    """The careful path of a broadcast batch of tiny quaternions (below the guard) gets its
    chunks without the batch being materialised, and gives what the plain batch gives."""
    rng = np.random.default_rng(5)
    p, q = _unit(rng, (300, 1, 4)) * 1e-160, _unit(rng, (1, 300, 4))
    result, peak = _peak(lambda: rm.quat_rotate(p, q[..., 1:]))
    _check(result, peak, _rot.quat_rotate, backend, careful=True)
    full = [np.broadcast_to(a, (300, 300, k)).copy() for a, k in ((p, 4), (q[..., 1:], 3))]
    np.testing.assert_array_equal(result, rm.quat_rotate(*full))


def test_a_strided_out_gets_no_buffer_of_its_size(backend):
    q = _unit(np.random.default_rng(6), (100_000, 4))
    out = np.zeros((100_000, 3, 6))[:, :, ::2]
    result, peak = _peak(lambda: rm.rotation_matrix_from_quat(q, out=out))
    assert result is out
    # the output exists before the call: what the call holds is within one chunk or block
    bound = _chunk_bytes(_ep.rotation_matrix_from_quat, backend) + F8 * _backend.CHUNK * 9
    assert peak <= bound, f"peak {peak / 1e6:.2f} MB > {bound / 1e6:.2f} MB"
    np.testing.assert_array_equal(out, rm.rotation_matrix_from_quat(q))


def test_out_overlapping_a_broadcast_input(backend):
    """``out`` given as an input that another, broadcast input is combined with: the result
    of the call without the overlap."""
    rng = np.random.default_rng(7)
    q, p = _unit(rng, (1, 4)), _unit(rng, (50_000, 4))
    expected = rm.quat_mul(q, p)
    got = rm.quat_mul(q, p, out=p)
    assert got is p
    np.testing.assert_array_equal(got, expected)


@pytest.mark.parametrize("func", ["quat_from_rotation_matrix", "rotvec_from_rotation_matrix"])
def test_a_matrix_conversion_holds_one_block_of_determinants(backend, func):
    """The one pass of a matrix conversion also computes each matrix's determinant (for the
    window of rotations it accepts): an array of one float per item, allocated for a block of
    ``EXTRA_BLOCK`` items at a time, not for the batch."""
    q = _unit(np.random.default_rng(8), (1_000_000, 4))
    R = rm.rotation_matrix_from_quat(q)
    kernel = getattr(_ep, func + "_and_det")
    result, peak = _peak(lambda: getattr(rm, func)(R))
    bound = (1.2 * result.nbytes + _chunk_bytes(kernel, backend)
             + F8 * _runner.EXTRA_BLOCK)
    assert peak <= bound, f"peak {peak / 1e6:.2f} MB > {bound / 1e6:.2f} MB"
    assert len(q) > 2 * _runner.EXTRA_BLOCK   # several blocks
    back = (rm.rotation_matrix_from_quat if func.startswith("quat")
            else rm.rotation_matrix_from_rotvec)
    np.testing.assert_allclose(back(result), R, rtol=0, atol=4e-15)
