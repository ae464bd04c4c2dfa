"""Tests of rigidmotion.euler_parameters against independent references.

References: scipy's Rotation (scalar-last quaternions, active matrices), a Hamilton product
written here from the Grassmann form, and exact matrices of half turns. ``mutation_battery``
is the fast check that tests/test_mutation.py runs against every sign flip of the generated
kernels.
"""

from __future__ import annotations

import doctest

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from hypothesis.extra.numpy import arrays
from reference import rotvec_from_matrix as _rotvec_longdouble  # tests/reference.py
from scipy.spatial.transform import Rotation

import rigidmotion.euler_parameters as ep
from rigidmotion import _backend
from rigidmotion.euler_parameters import (
    dcm_from_quat,
    quat_from_dcm,
    quat_from_rotation_matrix,
    rotation_matrix_from_quat,
    rotvec_from_rotation_matrix,
)

EPS = np.finfo(float).eps


# -- independent references ------------------------------------------------------------------

def _qmul(p, q):
    """Hamilton product, scalar first, from [s, v][t, u] = [st - v.u, s u + t v + v x u]."""
    s, v, t, u = p[..., :1], p[..., 1:], q[..., :1], q[..., 1:]
    return np.concatenate([s * t - np.sum(v * u, axis=-1, keepdims=True),
                           s * u + t * v + np.cross(v, u)], axis=-1)


def _conj(q):
    return q * np.array([1.0, -1.0, -1.0, -1.0])


def _pure(v):
    return np.concatenate([np.zeros(v.shape[:-1] + (1,)), v], axis=-1)


def _scipy_R(q):
    """Active rotation matrix of scalar-first unit quaternions, by scipy (scalar last)."""
    q = np.asarray(q, dtype=float)
    flat = q.reshape(-1, 4)
    return Rotation.from_quat(flat[:, [1, 2, 3, 0]]).as_matrix().reshape(q.shape[:-1] + (3, 3))


def _scipy_quat(R):
    """Scalar-first quaternion of active matrices, by scipy, with w >= 0."""
    R = np.asarray(R, dtype=float)
    q = Rotation.from_matrix(R.reshape(-1, 3, 3)).as_quat()[:, [3, 0, 1, 2]]
    q *= np.where(q[:, :1] < 0, -1.0, 1.0)
    return q.reshape(R.shape[:-2] + (4,))


def _T(M):
    return np.swapaxes(M, -1, -2)


def _unit(q):
    q = np.asarray(q, dtype=float)
    return q / np.linalg.norm(q, axis=-1, keepdims=True)


def _assert_same_rotation(got, expected, atol=1e-12):
    """Equal quaternions, or equal up to sign where w = 0 (both signs are then valid)."""
    got, expected = np.asarray(got), np.asarray(expected)
    err = np.minimum(np.abs(got - expected).max(-1), np.abs(got + expected).max(-1))
    assert np.all(err <= atol), f"max error {err.max()}"
    assert np.all(got[..., 0] >= 0)
    strict = expected[..., 0] > 1e-6
    np.testing.assert_allclose(got[strict], expected[strict], atol=atol, rtol=0)


def _random_unit(rng, n):
    return _unit(rng.standard_normal((n, 4)))


def _with_largest(rng, n, i):
    """n random unit quaternions, w > 0, whose largest component is component i."""
    q = rng.standard_normal((n, 4))
    big = np.argmax(np.abs(q), axis=-1)
    rows = np.arange(n)
    q[rows, big], q[rows, i] = q[rows, i].copy(), q[rows, big].copy()
    q *= np.where(q[:, :1] < 0, -1.0, 1.0)
    return _unit(q)


# Half turns (w = 0) about the axes and the diagonals, and other exact sparse rotations.
SPARSE = _unit(np.array([
    [1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1],
    [1, 1, 0, 0], [1, 0, 1, 0], [1, 0, 0, 1], [0, 1, 1, 0], [0, 1, 0, 1], [0, 0, 1, 1],
    [1, -1, 0, 0], [1, 0, -1, 0], [1, 0, 0, -1], [0, 1, -1, 0], [0, 1, 0, -1], [0, 0, 1, -1],
    [0, 1, 1, 1], [0, 1, -1, 1], [0, -1, 1, 1], [0, 1, 1, -1], [1, 1, 1, 1], [1, -1, 1, 1],
], dtype=float))


# -- the battery run against every sign flip of the generated kernels --------------------------

def mutation_battery():
    """Fast checks of every public function against independent references.

    Raises AssertionError on any mismatch. Covers every component of every kernel: random
    rotations for the two matrices, and for the matrix-to-quaternion direction rotations that
    select each of the four formulas (with w > 0, so a sign flip is visible) plus sparse
    rotations and half turns whose unused pivots are exactly zero (so a wrong choice of
    formula gives NaN).
    """
    rng = np.random.default_rng(20261213)
    q = np.concatenate([_with_largest(rng, 6, i) for i in range(4)] + [SPARSE])
    R_ref = _scipy_R(q)
    np.testing.assert_allclose(rotation_matrix_from_quat(q), R_ref, atol=1e-12, rtol=0)
    np.testing.assert_allclose(rotation_matrix_from_quat(-2.5 * q), R_ref, atol=1e-12, rtol=0)
    np.testing.assert_allclose(dcm_from_quat(q), _T(R_ref), atol=1e-12, rtol=0)
    np.testing.assert_allclose(dcm_from_quat(0.3 * q), _T(R_ref), atol=1e-12, rtol=0)
    got = quat_from_dcm(_T(R_ref))
    assert np.all(np.isfinite(got)) and np.all(got[:, 0] >= 0)
    _assert_same_rotation(got, q * np.where(q[:, :1] < 0, -1.0, 1.0))
    _assert_same_rotation(quat_from_rotation_matrix(R_ref), q * np.where(q[:, :1] < 0, -1.0, 1.0))
    # the branch path (used for refused matrices) on its own
    _assert_same_rotation(ep._quat_by_branches(_T(R_ref), np.empty(q.shape)),
                          q * np.where(q[:, :1] < 0, -1.0, 1.0))
    # rotation vectors: angles away from pi (so the sign is determined), and the identity
    rotvec = Rotation.from_matrix(R_ref[:24]).as_rotvec()
    np.testing.assert_allclose(rotvec_from_rotation_matrix(R_ref[:24]), rotvec, atol=1e-12, rtol=0)
    np.testing.assert_array_equal(rotvec_from_rotation_matrix(np.eye(3)), np.zeros(3))
    # assume_valid=True: the kernels without the determinant
    unsigned = q * np.where(q[:, :1] < 0, -1.0, 1.0)
    _assert_same_rotation(quat_from_dcm(_T(R_ref), assume_valid=True), unsigned)
    _assert_same_rotation(quat_from_rotation_matrix(R_ref, assume_valid=True), unsigned)
    np.testing.assert_allclose(rotvec_from_rotation_matrix(R_ref[:24], assume_valid=True),
                               rotvec, atol=1e-12, rtol=0)
    # the one-pass kernels take every one of these rotations (a refusal would send them to the
    # slower branch path, whose right answers would hide a broken guard), and those with the
    # determinant give it (a wrong one would send them to the careful path)
    n = R_ref.shape[0]
    for name, arg, width in (("quat_from_dcm", _T(R_ref), 4),
                             ("quat_from_rotation_matrix", R_ref, 4),
                             ("rotvec_from_rotation_matrix", R_ref, 3),
                             ("quat_from_dcm_and_det", _T(R_ref), 4),
                             ("quat_from_rotation_matrix_and_det", R_ref, 4),
                             ("rotvec_from_rotation_matrix_and_det", R_ref, 3),
                             ("rotation_matrix_from_quat", q, (3, 3)),
                             ("dcm_from_quat", q, (3, 3))):
        shape = (n,) + (width if isinstance(width, tuple) else (width,))
        outs = [np.empty(shape)] + ([np.empty(n)] if name.endswith("_and_det") else [])
        refused = _backend.run_guarded(getattr(ep._gen, name), np.ascontiguousarray(arg), *outs)
        assert refused == 0, f"{name} refused {refused} rotation(s)"
        if name.endswith("_and_det"):
            np.testing.assert_allclose(outs[1], np.linalg.det(arg), atol=1e-13, rtol=0)


def test_mutation_battery_passes():
    mutation_battery()


# -- matrices from quaternions -----------------------------------------------------------------

def test_rotation_matrix_matches_scipy():
    q = _random_unit(np.random.default_rng(1), 200)
    np.testing.assert_allclose(rotation_matrix_from_quat(q), _scipy_R(q), atol=1e-14, rtol=0)


def test_dcm_is_the_transpose_of_scipys_active_matrix():
    q = _random_unit(np.random.default_rng(2), 200)
    np.testing.assert_allclose(dcm_from_quat(q), _T(_scipy_R(q)), atol=1e-14, rtol=0)


def test_rotation_matrix_is_the_sandwich_q_a_qconj():
    rng = np.random.default_rng(3)
    q, a = _random_unit(rng, 50), rng.standard_normal((50, 3))
    b = _qmul(_qmul(q, _pure(a)), _conj(q))
    np.testing.assert_allclose(b[:, 0], 0.0, atol=1e-14)
    np.testing.assert_allclose((rotation_matrix_from_quat(q) @ a[..., None])[..., 0], b[:, 1:],
                               atol=1e-14)


def test_dcm_is_the_sandwich_qconj_u_q():
    # (2.88): [0, u_b] = q* [0, u_a] q
    rng = np.random.default_rng(4)
    q, u_a = _random_unit(rng, 50), rng.standard_normal((50, 3))
    u_b = _qmul(_qmul(_conj(q), _pure(u_a)), q)[:, 1:]
    np.testing.assert_allclose((dcm_from_quat(q) @ u_a[..., None])[..., 0], u_b, atol=1e-14)


def test_axis_angle_form():
    # q = [cos(Phi/2), e sin(Phi/2)] turns by Phi about e (Rodrigues, notes eq. 2.32)
    rng = np.random.default_rng(5)
    e = _unit(rng.standard_normal((40, 3)))
    phi = rng.uniform(-2 * np.pi, 2 * np.pi, 40)
    q = np.concatenate([np.cos(phi / 2)[:, None], np.sin(phi / 2)[:, None] * e], axis=-1)
    ex = np.zeros((40, 3, 3))
    ex[:, 0, 1], ex[:, 0, 2], ex[:, 1, 2] = -e[:, 2], e[:, 1], -e[:, 0]
    ex -= _T(ex)
    c, s = np.cos(phi)[:, None, None], np.sin(phi)[:, None, None]
    R = c * np.eye(3) + (1 - c) * e[:, :, None] * e[:, None, :] + s * ex
    np.testing.assert_allclose(rotation_matrix_from_quat(q), R, atol=1e-14)


def test_matrices_are_rotations():
    q = _random_unit(np.random.default_rng(6), 100)
    C = dcm_from_quat(q)
    np.testing.assert_allclose(C @ _T(C), np.broadcast_to(np.eye(3), C.shape), atol=1e-14)
    np.testing.assert_allclose(np.linalg.det(C), 1.0, atol=1e-14)


def test_q_and_minus_q_give_the_same_matrix():
    q = _random_unit(np.random.default_rng(7), 20)
    np.testing.assert_array_equal(dcm_from_quat(-q), dcm_from_quat(q))


def test_exact_matrices():
    np.testing.assert_array_equal(rotation_matrix_from_quat([1.0, 0, 0, 0]), np.eye(3))
    np.testing.assert_array_equal(dcm_from_quat([0, 1.0, 0, 0]), np.diag([1.0, -1, -1]))
    np.testing.assert_array_equal(dcm_from_quat([0, 0, 1.0, 0]), np.diag([-1.0, 1, -1]))
    np.testing.assert_array_equal(dcm_from_quat([0, 0, 0, 1.0]), np.diag([-1.0, -1, 1]))
    # a third of a turn about [1, 1, 1]: x -> y -> z
    np.testing.assert_array_equal(rotation_matrix_from_quat([1.0, 1, 1, 1]),
                                  [[0, 0, 1.0], [1, 0, 0], [0, 1, 0]])


@pytest.mark.parametrize("scale", [1e-200, 1e-8, 0.5, 3.0, 1e150, -1.0, -1e200])
def test_non_unit_quaternions_are_normalised(scale):
    q = _random_unit(np.random.default_rng(8), 30)
    np.testing.assert_allclose(dcm_from_quat(scale * q), dcm_from_quat(q), atol=1e-14, rtol=0)
    np.testing.assert_allclose(rotation_matrix_from_quat(scale * q), _scipy_R(q), atol=1e-14,
                               rtol=0)


def test_batch_shapes():
    q = _random_unit(np.random.default_rng(9), 24).reshape(2, 3, 4, 4)
    for f in (rotation_matrix_from_quat, dcm_from_quat):
        out = f(q)
        assert out.shape == (2, 3, 4, 3, 3)
        np.testing.assert_array_equal(out[1, 2, 3], f(q[1, 2, 3]))
        assert f([1.0, 0, 0, 0]).shape == (3, 3)
        assert f(np.empty((0, 4))).shape == (0, 3, 3)
        assert f([[1, 0, 0, 0]]).dtype == np.float64          # integers are accepted
    C = dcm_from_quat(q)
    assert quat_from_dcm(C).shape == (2, 3, 4, 4)
    np.testing.assert_array_equal(quat_from_dcm(C)[0, 1, 2], quat_from_dcm(C[0, 1, 2]))
    assert quat_from_dcm(np.eye(3)).shape == (4,)
    assert quat_from_dcm(np.empty((0, 3, 3))).shape == (0, 4)
    assert quat_from_dcm(np.empty((2, 0, 3, 3))).shape == (2, 0, 4)


# -- quaternions from matrices -------------------------------------------------------------------

def test_round_trip_random_batch():
    q = _random_unit(np.random.default_rng(10), 2000)
    q *= np.where(q[:, :1] < 0, -1.0, 1.0)
    got = quat_from_dcm(dcm_from_quat(q))
    np.testing.assert_allclose(got, q, atol=4 * EPS, rtol=0)


def test_matches_scipy_from_matrix():
    R = Rotation.random(500, random_state=11).as_matrix()
    got = quat_from_dcm(_T(R))                 # quat_from_dcm takes the passive C = R^T
    _assert_same_rotation(got, _scipy_quat(R))


def test_identity():
    np.testing.assert_array_equal(quat_from_dcm(np.eye(3)), [1.0, 0, 0, 0])


@pytest.mark.parametrize("axis, expected", [
    (0, [0.0, 1, 0, 0]), (1, [0.0, 0, 1, 0]), (2, [0.0, 0, 0, 1])])
def test_half_turns_about_the_axes(axis, expected):
    C = -np.eye(3)
    C[axis, axis] = 1.0
    np.testing.assert_array_equal(quat_from_dcm(C), expected)


def test_half_turns_about_diagonal_axes():
    e = _unit(np.array([[1, 1, 0], [1, 0, 1], [0, 1, 1], [1, 1, 1], [1, -1, 0], [-1, 2, 3],
                        [1, 1e-9, 0], [3, -2, 1]], dtype=float))
    C = 2 * e[:, :, None] * e[:, None, :] - np.eye(3)      # half turn: C = R = 2 e e^T - E
    got = quat_from_dcm(C)
    np.testing.assert_allclose(np.abs(got[:, 0]), 0.0, atol=1e-15)
    _assert_same_rotation(got, np.concatenate([np.zeros((8, 1)), e], axis=-1), atol=4 * EPS)


class _Spy:
    """Stands in for the generated module and records which kernels run on how many items."""

    def __init__(self, module):
        self.module, self.calls = module, {}

    def __getattr__(self, name):
        kernel = getattr(self.module, name)

        def wrapped(*args):
            self.calls[name] = self.calls.get(name, 0) + args[0].shape[0]
            return kernel(*args)
        wrapped.signature = kernel.signature    # what rigidmotion._backend reads
        return wrapped


@pytest.mark.parametrize("branch", range(4))
def test_each_formula_is_selected_by_its_largest_pivot(branch, monkeypatch):
    q = _with_largest(np.random.default_rng(12 + branch), 50, branch)
    C = dcm_from_quat(q)
    spy = _Spy(ep._gen)
    monkeypatch.setattr(ep, "_gen", spy)
    got = ep._quat_by_branches(C, np.empty((50, 4)))       # the path for refused matrices
    assert spy.calls == {"quat_from_dcm_pivots": 50, f"quat_from_dcm_branch{branch}": 50}
    np.testing.assert_allclose(got, q, atol=4 * EPS, rtol=0)


def test_a_mixed_batch_evaluates_each_formula_on_its_items_only(monkeypatch):
    rng = np.random.default_rng(16)
    q = np.concatenate([_with_largest(rng, n, i) for i, n in enumerate([3, 5, 7, 11])])
    q = q[rng.permutation(len(q))]
    C = dcm_from_quat(q).reshape(2, 13, 3, 3)
    spy = _Spy(ep._gen)
    monkeypatch.setattr(ep, "_gen", spy)
    got = ep._quat_by_branches(C, np.empty((2, 13, 4))).reshape(-1, 4)
    assert spy.calls == {"quat_from_dcm_pivots": 26, "quat_from_dcm_branch0": 3,
                         "quat_from_dcm_branch1": 5, "quat_from_dcm_branch2": 7,
                         "quat_from_dcm_branch3": 11}
    np.testing.assert_allclose(got, q, atol=4 * EPS, rtol=0)


@pytest.mark.parametrize("pivot", range(4))
@pytest.mark.parametrize("size", [0.0, 1e-300, 1e-12, 1e-8, 1e-4])
def test_near_singular_pivots_stay_accurate(pivot, size):
    # q_pivot -> 0 makes formula (2.9{pivot + 2}) singular; the largest pivot is another one.
    rng = np.random.default_rng(17)
    rest = _unit(rng.standard_normal((100, 3))) * np.sqrt(1 - size**2)
    q = np.insert(rest, pivot, size, axis=-1)
    q *= np.where(q[:, :1] < 0, -1.0, 1.0)
    # no warning from an unused formula (underflow of tiny squares is harmless)
    with np.errstate(divide="raise", invalid="raise", over="raise"):
        got = quat_from_dcm(dcm_from_quat(q))
    _assert_same_rotation(got, q, atol=4 * EPS)


def test_output_is_unit_with_nonnegative_w():
    q = _random_unit(np.random.default_rng(18), 500)
    got = quat_from_dcm(dcm_from_quat(q))
    np.testing.assert_allclose(np.linalg.norm(got, axis=-1), 1.0, atol=2 * EPS)
    assert np.all(got[:, 0] >= 0)


def test_non_orthonormal_input_gives_a_unit_quaternion_without_warnings():
    rng = np.random.default_rng(19)
    C = rng.uniform(-3, 3, (200, 3, 3))
    C = np.concatenate([C[np.linalg.det(C) > 0], 1e-300 * np.eye(3)[None]])
    with np.errstate(divide="raise", invalid="raise", over="raise"):
        got = quat_from_dcm(C)
        got_any = quat_from_dcm(np.concatenate([C, -C, np.zeros((1, 3, 3))]), assume_valid=True)
    for g in (got, got_any):
        np.testing.assert_allclose(np.linalg.norm(g, axis=-1), 1.0, atol=2 * EPS)
        assert np.all(g[:, 0] >= 0)
    # a slightly perturbed rotation gives nearly its quaternion
    q = _random_unit(rng, 50)
    q *= np.where(q[:, :1] < 0, -1.0, 1.0)
    noisy = dcm_from_quat(q) + 1e-9 * rng.standard_normal((50, 3, 3))
    _assert_same_rotation(quat_from_dcm(noisy), q, atol=1e-8)


@settings(max_examples=200)
@given(arrays(np.float64, 4, elements=st.floats(-1e3, 1e3, allow_nan=False)))
def test_round_trip_property(q):
    norm = np.linalg.norm(q)
    if norm < 1e-100:
        return
    C = dcm_from_quat(q)
    np.testing.assert_allclose(dcm_from_quat(quat_from_dcm(C)), C, atol=1e-14, rtol=0)
    expected = q / norm * (-1.0 if q[0] < 0 else 1.0)
    _assert_same_rotation(quat_from_dcm(C), expected, atol=1e-14)


def test_fused_kernel_takes_ordinary_matrices_and_huge_ones_fall_back(monkeypatch):
    R = Rotation.random(300, random_state=30).as_matrix()
    spy = _Spy(ep._gen)
    monkeypatch.setattr(ep, "_gen", spy)
    quat_from_dcm(_T(R))
    assert set(spy.calls) == {"quat_from_dcm_and_det"}
    spy.calls.clear()
    quat_from_dcm(_T(R), assume_valid=True)
    assert set(spy.calls) == {"quat_from_dcm"}
    spy.calls.clear()
    huge = np.concatenate([R, 1e200 * R[:1]])
    got = quat_from_dcm(_T(huge))
    # refused by the window: the careful path rescales, and the kernel without the determinant
    # converts the whole batch again
    assert spy.calls == {"quat_from_dcm_and_det": 301, "quat_from_dcm": 301}
    _assert_same_rotation(got, _scipy_quat(np.concatenate([R, R[:1]])), atol=1e-15)
    np.testing.assert_allclose(rotvec_from_rotation_matrix(huge)[-1],
                               Rotation.from_matrix(R[0]).as_rotvec(), atol=1e-15)


# -- active matrices: quaternion and rotation vector ---------------------------------------------

def test_quat_from_rotation_matrix_is_quat_from_dcm_of_the_transpose():
    R = Rotation.random(2000, random_state=31).as_matrix()
    np.testing.assert_array_equal(quat_from_rotation_matrix(R), quat_from_dcm(_T(R)))
    _assert_same_rotation(quat_from_rotation_matrix(R), _scipy_quat(R))


def _rotvec_reference(rotvec):
    """Exact-input reference: the matrix in long double, rounded; rotvec as given."""
    return Rotation.from_rotvec(rotvec).as_matrix(), rotvec


@pytest.mark.parametrize("angle", [0.0, 1e-12, 1e-8, 0.5, 2.0, np.pi - 1e-8, np.pi - 1e-12])
def test_rotvec_hard_angles(angle):
    axes = _unit(np.array([[1, 0, 0], [0, 1, 0], [0, 0, 1], [1, 1, 0], [1, 1, 1], [-1, 2, 3.0]]))
    rotvec = axes * angle
    R = Rotation.from_rotvec(rotvec).as_matrix()
    got = rotvec_from_rotation_matrix(R)
    # scipy's matrix is rounded: compare with the rotation vector of the rounded matrix, by
    # an independent route in long double (quaternion from the largest diagonal, then atan2)
    np.testing.assert_allclose(got, _rotvec_longdouble(R), atol=3e-15, rtol=0)
    np.testing.assert_allclose(got, rotvec, atol=1e-8 if angle > 3 else 3e-15, rtol=0)


def test_rotvec_random_batch_against_long_double():
    R = Rotation.random(20000, random_state=32).as_matrix()
    got = rotvec_from_rotation_matrix(R)
    np.testing.assert_allclose(got, _rotvec_longdouble(R), atol=3e-15, rtol=0)
    assert np.all(np.linalg.norm(got, axis=-1) <= np.pi + 4 * EPS)


def test_rotvec_half_turns_and_shapes():
    e = _unit(np.array([[1, 0, 0], [0, 1, 0], [0, 0, 1], [1, 1, 1], [1, -2, 0.5]]))
    R = 2 * e[:, :, None] * e[:, None, :] - np.eye(3)
    got = rotvec_from_rotation_matrix(R)
    err = np.minimum(np.abs(got - np.pi * e).max(-1), np.abs(got + np.pi * e).max(-1))
    assert err.max() <= 3e-15
    assert rotvec_from_rotation_matrix(np.eye(3)).shape == (3,)
    assert rotvec_from_rotation_matrix(np.empty((2, 0, 3, 3))).shape == (2, 0, 3)
    assert quat_from_rotation_matrix(np.empty((0, 3, 3))).shape == (0, 4)
    with pytest.raises(ValueError, match=r"rotvec_from_rotation_matrix: argument 'R' must have "
                                         r"shape \(\.\.\., 3, 3\), got shape \(3,\)"):
        rotvec_from_rotation_matrix([1.0, 0, 0])
    with pytest.raises(ValueError, match=r"quat_from_rotation_matrix: argument 'R' contains NaN"):
        quat_from_rotation_matrix(np.full((3, 3), np.nan))


# -- composition (notes eq. 2.97-2.99) ----------------------------------------------------------

def test_conjugate_of_a_product():
    # lemma 2.1: q1* q2* = (q2 q1)*
    rng = np.random.default_rng(20)
    q1, q2 = rng.standard_normal((2, 30, 4))
    np.testing.assert_allclose(_qmul(_conj(q1), _conj(q2)), _conj(_qmul(q2, q1)), atol=1e-13)


def test_composition_order():
    rng = np.random.default_rng(21)
    q_ba, q_cb = _random_unit(rng, 50), _random_unit(rng, 50)
    C_ba, C_cb = dcm_from_quat(q_ba), dcm_from_quat(q_cb)
    R_ba, R_cb = rotation_matrix_from_quat(q_ba), rotation_matrix_from_quat(q_cb)
    # vectors rotated in one frame: R_ca = R_cb R_ba with q_ca = q_cb q_ba (2.98)
    np.testing.assert_allclose(rotation_matrix_from_quat(_qmul(q_cb, q_ba)), R_cb @ R_ba,
                               atol=1e-14)
    # frames: C_ca = C_cb C_ba belongs to q_ca = q_ba q_cb, the reverse order
    np.testing.assert_allclose(dcm_from_quat(_qmul(q_ba, q_cb)), C_cb @ C_ba, atol=1e-14)
    assert not np.allclose(dcm_from_quat(_qmul(q_cb, q_ba)), C_cb @ C_ba, atol=1e-3)
    q_ca = quat_from_dcm(C_cb @ C_ba)
    expected = _qmul(q_ba, q_cb)
    _assert_same_rotation(q_ca, expected * np.where(expected[:, :1] < 0, -1.0, 1.0), atol=1e-14)


def test_composition_of_two_quarter_turns():
    # S_b: S_a turned 90 deg about z_a; S_c: S_b turned 90 deg about x_b. Then i_c = j_a,
    # j_c = k_a, k_c = i_a, so the rows of C_ca are e_2, e_3, e_1.
    h = np.sqrt(0.5)
    q_ba, q_cb = np.array([h, 0, 0, h]), np.array([h, h, 0, 0])
    C_ca = dcm_from_quat(q_cb) @ dcm_from_quat(q_ba)
    np.testing.assert_allclose(C_ca, [[0, 1, 0], [0, 0, 1], [1, 0, 0]], atol=1e-15)
    np.testing.assert_allclose(quat_from_dcm(C_ca), [0.5, 0.5, 0.5, 0.5], atol=1e-15)
    np.testing.assert_allclose(_qmul(q_ba, q_cb), [0.5, 0.5, 0.5, 0.5], atol=1e-15)


def test_three_rotations():
    # (2.99): d = q_da a q_da* with q_da = q_dc q_cb q_ba, for vectors
    rng = np.random.default_rng(22)
    q_ba, q_cb, q_dc = (_random_unit(rng, 20) for _ in range(3))
    a = rng.standard_normal((20, 3))
    d = a
    for q in (q_ba, q_cb, q_dc):
        d = (rotation_matrix_from_quat(q) @ d[..., None])[..., 0]
    q_da = _qmul(q_dc, _qmul(q_cb, q_ba))
    np.testing.assert_allclose(_qmul(_qmul(q_da, _pure(a)), _conj(q_da))[:, 1:], d, atol=1e-13)


# -- bad input -----------------------------------------------------------------------------------

@pytest.mark.parametrize("f", [rotation_matrix_from_quat, dcm_from_quat])
def test_bad_quaternions(f):
    name = f.__name__
    with pytest.raises(ValueError, match=rf"{name}: argument 'q' must have shape \(\.\.\., 4\), "
                                         r"got shape \(3,\)"):
        f([1.0, 0, 0])
    with pytest.raises(ValueError, match=r"shape \(\.\.\., 4\), got shape \(2, 3\)"):
        f(np.ones((2, 3)))
    with pytest.raises(ValueError, match=rf"{name}: argument 'q' has 1 item\(s\) with zero norm"):
        f([0.0, 0, 0, 0])
    with pytest.raises(ValueError, match=r"argument 'q' has 2 item\(s\) with zero norm"):
        f([[1.0, 0, 0, 0], [0, 0, 0, 0], [0.5, 0.5, 0.5, 0.5], [-0.0, 0, 0, 0]])
    with pytest.raises(ValueError, match=r"argument 'q' contains NaN or infinite values"):
        f([np.nan, 0, 0, 1])
    with pytest.raises(ValueError, match=r"argument 'q' contains NaN or infinite values"):
        f([np.inf, 0, 0, 1])
    with pytest.raises(TypeError, match=r"argument 'q' must hold real numbers"):
        f(np.array([1, 0, 0, 0], dtype=complex))


def test_bad_matrices():
    with pytest.raises(ValueError, match=r"quat_from_dcm: argument 'C' must have shape "
                                         r"\(\.\.\., 3, 3\), got shape \(3, 4\)"):
        quat_from_dcm(np.ones((3, 4)))
    with pytest.raises(ValueError, match=r"got shape \(9,\)"):
        quat_from_dcm(np.ones(9))
    with pytest.raises(ValueError, match=r"argument 'C' contains NaN or infinite values"):
        quat_from_dcm(np.full((2, 3, 3), np.nan))
    with pytest.raises(TypeError, match=r"argument 'C' must hold real numbers"):
        quat_from_dcm([["a", "b", "c"]] * 3)


def test_docstring_examples():
    result = doctest.testmod(ep, extraglobs={"np": np}, optionflags=doctest.NORMALIZE_WHITESPACE)
    assert result.attempted >= 4 and result.failed == 0


# -- matrices that are not rotations: refused (det <= 0) or rescaled; both backends ----------

_MATRIX_TO_X = {
    "quat_from_dcm": (quat_from_dcm, "C", False),
    "quat_from_rotation_matrix": (quat_from_rotation_matrix, "R", True),
    "rotvec_from_rotation_matrix": (rotvec_from_rotation_matrix, "R", True),
}


def _expected(func, C_passive):
    """scipy's quaternion (w >= 0) or rotation vector of the rotation C (passive)."""
    R = _T(np.asarray(C_passive))
    return _scipy_quat(R) if func != "rotvec_from_rotation_matrix" else \
        Rotation.from_matrix(R.reshape(-1, 3, 3)).as_rotvec().reshape(R.shape[:-2] + (3,))


def _call(func, C_passive, **kw):
    f, _, active = _MATRIX_TO_X[func]
    return f(_T(C_passive) if active else C_passive, **kw)


def _close(func, got, expected, atol):
    if func == "rotvec_from_rotation_matrix":
        np.testing.assert_allclose(got, expected, atol=atol, rtol=0)
    else:
        _assert_same_rotation(got, expected, atol=atol)


@pytest.mark.parametrize("func", sorted(_MATRIX_TO_X))
@pytest.mark.parametrize("M", [np.diag([1.0, 1.0, -1.0]), -np.eye(3), np.zeros((3, 3)),
                               np.ones((3, 3)), np.diag([1.0, 1.0, 0.0]),
                               -Rotation.random(random_state=3).as_matrix(),
                               np.diag([1.0, 1e-200, -1e-200])],
                         ids=["diag(1,1,-1)", "-I", "zero", "ones", "singular", "-R", "tiny-det"])
def test_a_determinant_that_is_not_positive_is_refused(func, M, backend):
    name = _MATRIX_TO_X[func][1]
    with pytest.raises(ValueError, match=rf"^{func}: argument '{name}' has 1 item\(s\) with "
                                         r"determinant <= 0"):
        _MATRIX_TO_X[func][0](M)
    # scipy refuses them too
    with pytest.raises(ValueError):
        Rotation.from_matrix(M)


@pytest.mark.parametrize("func", sorted(_MATRIX_TO_X))
def test_assume_valid_skips_the_determinant(func, backend):
    f = _MATRIX_TO_X[func][0]
    got = f(np.diag([1.0, 1.0, -1.0]), assume_valid=True)       # Shepperd's column: finite
    assert np.all(np.isfinite(got))
    R = Rotation.random(50, random_state=4).as_matrix()
    np.testing.assert_array_equal(f(R, assume_valid=True), f(R))
    for bad in ("yes", 1, None):
        with pytest.raises(TypeError, match=rf"^{func}: argument 'assume_valid' must be a bool"):
            f(R, assume_valid=bad)


@pytest.mark.parametrize("func", sorted(_MATRIX_TO_X))
def test_the_refused_items_of_a_batch_of_several_chunks_are_all_counted(func, backend):
    R = Rotation.random(2 * _backend.CHUNK + 5, random_state=5).as_matrix()
    R[[3, _backend.CHUNK + 1, 2 * _backend.CHUNK + 4]] *= -1.0
    with pytest.raises(ValueError, match=r"has 3 item\(s\) with determinant <= 0"):
        _MATRIX_TO_X[func][0](R)


@pytest.mark.parametrize("func", sorted(_MATRIX_TO_X))
def test_huge_and_tiny_multiples_of_the_identity(func, backend):
    zero = [0.0, 0.0, 0.0] if func.startswith("rotvec") else [1.0, 0.0, 0.0, 0.0]
    for s in (1e308, 1.7976931348623157e308, 2.0, 0.5, 1e-300, 5e-324, 2.0**-1060):
        np.testing.assert_array_equal(_MATRIX_TO_X[func][0](s * np.eye(3)), zero)


@pytest.mark.parametrize("func", sorted(_MATRIX_TO_X))
@settings(max_examples=40)
@given(k=st.integers(-1074, 1023), seed=st.integers(0, 2**31 - 1))
def test_power_of_two_multiples_of_a_rotation_give_its_rotation(func, k, seed):
    # C 2^k rounds its entries to multiples of 2^-1074: an absolute error e <= 2^(-1075-k)
    # relative to the scale. The result is that of C to about 10 e, or, once the rounding has
    # destroyed the matrix (e near 1), a refusal or some finite result.
    C = Rotation.random(4, random_state=seed).as_matrix().transpose(0, 2, 1)
    expected = _expected(func, C)
    e = 2.0 ** (-1075 - k) if k > -1075 else np.inf
    for name in _backend.available():
        with _backend.using(name):
            try:
                got = _call(func, C * 2.0**k)
            except ValueError as error:
                assert e > 1e-3, f"refused at k = {k}"
                assert str(error).startswith(f"{func}: argument")
                continue
            assert np.all(np.isfinite(got))
            if e <= 1e-3:
                _close(func, got, expected, atol=1e-13 + 40 * e)


@pytest.mark.parametrize("func", sorted(_MATRIX_TO_X))
@settings(max_examples=40)
@given(log_s=st.floats(-300.0, 300.0), seed=st.integers(0, 2**31 - 1))
def test_any_positive_multiple_of_a_rotation_gives_its_rotation(func, log_s, seed):
    # exact to rounding, except within |s - 1| where s^3 lies in the window |det - 1| <= 2^-20
    C = Rotation.random(4, random_state=seed).as_matrix().transpose(0, 2, 1)
    s = 10.0**log_s
    atol = 4e-15 + (abs(s - 1.0) if abs(s - 1.0) <= 2.0**-20 else 0.0)
    for name in _backend.available():
        with _backend.using(name):
            _close(func, _call(func, s * C), _expected(func, C), atol=atol)


@pytest.mark.parametrize("func", sorted(_MATRIX_TO_X))
@settings(max_examples=40)
@given(log_eps=st.floats(-14.0, -3.0), seed=st.integers(0, 2**31 - 1))
def test_a_nearly_orthogonal_matrix_gives_nearly_its_rotation(func, log_eps, seed):
    # the documented bound: within about 10 max|E| of the rotation's quaternion
    rng = np.random.default_rng(seed)
    C = Rotation.random(20, random_state=seed).as_matrix().transpose(0, 2, 1)
    eps = 10.0**log_eps
    E = rng.uniform(-eps, eps, C.shape)
    expected = _expected(func, C)
    q_exp = _expected("quat_from_dcm", C)
    for name in _backend.available():
        with _backend.using(name):
            got = _call(func, C + E)
            if func == "rotvec_from_rotation_matrix":   # compare the rotations
                angle = np.linalg.norm(got, axis=-1)
                assert np.all(angle <= np.pi + 1e-15)
                got_q = Rotation.from_rotvec(got).as_quat()[:, [3, 0, 1, 2]]
                got_q *= np.where(got_q[:, :1] < 0, -1.0, 1.0)
                _assert_same_rotation(got_q, q_exp, atol=10 * eps + 1e-14)
            else:
                _close(func, got, expected, atol=10 * eps + 1e-15)


def test_the_window_of_the_package_is_the_notebooks():
    from rigidmotion.dcm import DET_WINDOW
    assert DET_WINDOW == 2.0**-20
    source = (__import__("pathlib").Path(ep._gen.__file__)).read_text()
    assert "out_d[...] = det_C" in source
