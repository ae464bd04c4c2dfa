"""The runner that every public function calls (rigidmotion._runner): problems found by a
careful path are counted over the whole batch, outputs given as strided views are written, and
an output that overlaps an input gives the result without the overlap."""

import numpy as np
import pytest

from rigidmotion import _runner, quat_rotate, rotation_matrix_from_quat


def test_problems_are_counted_over_every_chunk():
    # a zero quaternion in the first and in the last chunk of a batch of three chunks
    n = 2 * _runner.CHUNK + 5
    q = np.tile([1e-300, 0.0, 0.0, 0.0], (n, 1))   # outside the guard: the careful path runs
    q[0] = q[-1] = 0.0
    with pytest.raises(ValueError, match=r"^quat_rotate: argument 'q' has 2 item\(s\) with "
                                         r"zero norm"):
        quat_rotate(q, np.ones((n, 3)))


def test_a_careful_path_writes_a_strided_out():
    q = np.tile([3e-200, 0.0, 0.0, 4e-200], (5, 1))   # careful path (q.q below 1e-280)
    out = np.zeros((5, 6, 6))[:, ::2, ::2]
    rotation_matrix_from_quat(q, out=out)
    c, s = 0.6**2 - 0.8**2, 2 * 0.6 * 0.8           # rotation by 2 atan2(0.8, 0.6) about z
    expected = np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])
    np.testing.assert_allclose(out, np.broadcast_to(expected, (5, 3, 3)), atol=1e-15)


def test_chunked_refuses_nothing_when_no_problem_is_counted():
    seen = []

    def careful(a, out):
        seen.append(a.shape[0])
        out[...] = 2.0 * a
        return {"argument 'a' has {count} item(s) that are odd": 0}

    a = np.arange(_runner.CHUNK + 3, dtype=float)
    out = np.empty_like(a)
    assert _runner.chunked("f", {"a": (a, 0)}, (out, 0), careful) is out
    assert seen == [_runner.CHUNK, 3]
    np.testing.assert_array_equal(out, 2.0 * a)


def test_chunked_names_the_function_and_the_total_count():
    def careful(a, out):
        return {"argument 'a' has {count} item(s) that are odd": int(np.count_nonzero(a % 2))}

    a = np.arange(_runner.CHUNK + 4, dtype=float)
    with pytest.raises(ValueError, match=rf"^f: argument 'a' has {(_runner.CHUNK + 4) // 2} "):
        _runner.chunked("f", {"a": (a, 0)}, (np.empty_like(a), 0), careful)
