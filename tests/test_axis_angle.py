"""Euler axis/angle: rotation matrix, direction cosine matrix and the inverse problem.

The references are independent of the package: the Rodrigues vector formula written with
``np.cross``, ``scipy.linalg.expm`` of the cross-product matrix, and scipy's ``Rotation``
(active, scalar-last quaternions; only its rotation vectors and matrices are used here).
"""

from __future__ import annotations

import numpy as np
import pytest
import scipy.linalg
from hypothesis import given, settings
from hypothesis import strategies as st
from hypothesis.extra.numpy import arrays
from reference import matrix_from_rotvec as _long_double_rotvec_matrix  # tests/reference.py
from scipy.spatial.transform import Rotation

import rigidmotion.axis_angle as aa
from rigidmotion import (
    _backend,
    axis_angle_from_dcm,
    dcm_from_axis_angle,
    rotation_matrix_from_axis_angle,
)
from rigidmotion.axis_angle import rotation_matrix_from_rotvec

RNG_SEED = 20240611
AXES = {
    "x": [1.0, 0.0, 0.0],
    "y": [0.0, 1.0, 0.0],
    "z": [0.0, 0.0, 1.0],
    "-y": [0.0, -1.0, 0.0],
    "xy": [1.0, 1.0, 0.0],
    "yz": [0.0, -1.0, 1.0],
    "xyz": [1.0, 1.0, 1.0],
    "-x+y-z": [-1.0, 1.0, -1.0],
    "123": [1.0, 2.0, 3.0],
}
SPECIAL_ANGLES = [0.0, 1e-12, 1e-8, np.pi / 2, np.pi - 1e-8, np.pi]


def _exact_relative_det(M):
    """det(M) / max|M_ij|**3 in exact rational arithmetic (0 for the zero matrix)."""
    from fractions import Fraction

    F = [[Fraction(float(x)) for x in row] for row in np.asarray(M, dtype=float)]
    det = (F[0][0] * (F[1][1] * F[2][2] - F[1][2] * F[2][1])
           - F[0][1] * (F[1][0] * F[2][2] - F[1][2] * F[2][0])
           + F[0][2] * (F[1][0] * F[2][1] - F[1][1] * F[2][0]))
    largest = max(abs(x) for row in F for x in row)
    return 0.0 if largest == 0 else float(det / largest**3)


def _hat(w):
    w = np.asarray(w, dtype=float)
    return np.array([[0.0, -w[2], w[1]], [w[2], 0.0, -w[0]], [-w[1], w[0], 0.0]])


def _random_axes_angles(n, rng):
    axes = rng.normal(size=(n, 3))
    axes /= np.linalg.norm(axes, axis=-1, keepdims=True)
    return axes, rng.uniform(-2 * np.pi, 2 * np.pi, size=n)


def _rotvec_error(axis_back, angle_back, axis, angle):
    """Distance of rotation vectors; at angle pi, e and -e are the same rotation."""
    got = np.asarray(axis_back) * np.asarray(angle_back)[..., None]
    want = np.asarray(axis) * np.asarray(angle)[..., None]
    err = np.linalg.norm(got - want, axis=-1)
    flipped = np.linalg.norm(got + want, axis=-1)
    return np.where(np.asarray(angle) == np.pi, np.minimum(err, flipped), err)


# -- mutation battery -----------------------------------------------------------------------------


def mutation_battery():
    """Fast checks of every public function against scipy; raises AssertionError on a mismatch.

    Used by tests/test_mutation.py, which flips the sign of each assignment of the generated
    kernels in turn. It covers both branches of the inverse (angles below and above pi/2),
    half turns about the coordinate axes (where a single column of B carries the axis) and the
    identity.
    """
    rng = np.random.default_rng(RNG_SEED + 99)
    axes, angles = _random_axes_angles(30, rng)
    R_ref = Rotation.from_rotvec(axes * angles[:, None]).as_matrix()  # active, like R_ba
    np.testing.assert_allclose(rotation_matrix_from_axis_angle(axes, angles), R_ref, atol=1e-13)
    np.testing.assert_allclose(dcm_from_axis_angle(axes, angles), np.swapaxes(R_ref, -1, -2),
                               atol=1e-13)
    diagonals = np.array([[1.0, 1.0, 1.0], [1.0, -1.0, 1.0], [-1.0, 1.0, 1.0]]) / np.sqrt(3)
    test_axes = np.concatenate([axes[:10], np.eye(3), -np.eye(3), diagonals])
    test_angles = np.array([1e-9, 0.3, 1.2, 2.0, 3.0, np.pi - 1e-6, np.pi])
    rotvec = test_axes[:, None, :] * test_angles[None, :, None]
    C_ref = np.swapaxes(Rotation.from_rotvec(rotvec.reshape(-1, 3)).as_matrix(), -1, -2)
    axis, angle = axis_angle_from_dcm(C_ref.reshape(rotvec.shape + (3,)))
    np.testing.assert_allclose(np.linalg.norm(axis, axis=-1), 1.0, atol=1e-14)
    err = _rotvec_error(axis, angle, np.broadcast_to(test_axes[:, None, :], rotvec.shape),
                        np.broadcast_to(test_angles, rotvec.shape[:-1]))
    assert err.max() < 1e-12, f"rotation vectors differ by up to {err.max():.3g}"
    axis, angle = axis_angle_from_dcm(np.eye(3))
    np.testing.assert_array_equal(axis, [1.0, 0.0, 0.0])
    assert angle == 0.0
    # rotation vectors: the one-pass kernel, and the careful path (|r|^2 beyond the guard)
    rotvec = axes * angles[:, None]
    np.testing.assert_allclose(rotation_matrix_from_rotvec(rotvec), R_ref, atol=1e-13)
    far = rotation_matrix_from_rotvec(axes * 1e150)   # some huge angle about each axis
    np.testing.assert_allclose(far @ np.swapaxes(far, -1, -2),
                               np.broadcast_to(np.eye(3), far.shape), atol=1e-14)
    np.testing.assert_allclose(np.einsum("nij,nj->ni", far, axes), axes, atol=1e-14)
    np.testing.assert_allclose(np.linalg.det(far), 1.0, atol=1e-14)


def test_mutation_battery_passes():
    mutation_battery()


# -- the forward maps ---------------------------------------------------------------------------


def test_rotation_matrix_is_orthonormal_with_det_one():
    axes, angles = _random_axes_angles(500, np.random.default_rng(RNG_SEED))
    R = rotation_matrix_from_axis_angle(axes, angles)
    assert R.shape == (500, 3, 3)
    np.testing.assert_allclose(R @ np.swapaxes(R, -1, -2), np.broadcast_to(np.eye(3), R.shape),
                               atol=1e-15)
    np.testing.assert_allclose(np.linalg.det(R), 1.0, atol=1e-14)


def test_rotation_matrix_turns_vectors_like_the_rodrigues_formula():
    rng = np.random.default_rng(RNG_SEED + 1)
    axes, angles = _random_axes_angles(200, rng)
    a = rng.normal(size=(200, 3))
    c, s = np.cos(angles)[:, None], np.sin(angles)[:, None]
    b = c * a + (1 - c) * np.sum(axes * a, axis=-1, keepdims=True) * axes + s * np.cross(axes, a)
    R = rotation_matrix_from_axis_angle(axes, angles)
    np.testing.assert_allclose(np.einsum("nij,nj->ni", R, a), b, atol=1e-14)


# -- rotation vectors ---------------------------------------------------------------------------


@pytest.mark.parametrize("name", list(AXES))
def test_rotvec_hard_cases_against_long_double(name):
    axis = np.array(AXES[name]) / np.linalg.norm(AXES[name])
    r = axis * np.array(SPECIAL_ANGLES)[:, None]
    err = np.abs(rotation_matrix_from_rotvec(r) - _long_double_rotvec_matrix(r)).max()
    assert err < 3e-15
    for item in r:   # one at a time: the loop route of the numpy path
        err = np.abs(rotation_matrix_from_rotvec(item) - _long_double_rotvec_matrix(item)).max()
        assert err < 3e-15


def test_rotvec_random_against_long_double_and_scipy():
    rng = np.random.default_rng(RNG_SEED + 40)
    r = rng.normal(size=(20000, 3))
    r *= rng.uniform(0, np.pi, size=(20000, 1)) / np.linalg.norm(r, axis=-1, keepdims=True)
    R = rotation_matrix_from_rotvec(r)
    assert np.abs(R - _long_double_rotvec_matrix(r)).max() < 3e-15
    np.testing.assert_allclose(R, Rotation.from_rotvec(r).as_matrix(), atol=4e-15)
    big = r * 5.0   # angles beyond pi are fine too
    np.testing.assert_allclose(rotation_matrix_from_rotvec(big),
                               Rotation.from_rotvec(big).as_matrix(), atol=1e-13)


def test_rotvec_zero_is_the_identity_and_tiny_is_first_order():
    np.testing.assert_array_equal(rotation_matrix_from_rotvec([0.0, 0.0, 0.0]), np.eye(3))
    r = np.array([1e-170, -2e-170, 3e-170])   # |r|^2 underflows
    np.testing.assert_allclose(rotation_matrix_from_rotvec(r), np.eye(3) + _hat(r), rtol=0,
                               atol=1e-300)


def test_rotvec_beyond_the_guard_takes_the_careful_path():
    rng = np.random.default_rng(RNG_SEED + 41)
    r = rng.normal(size=(50, 3))
    r[17] = [3e200, -4e200, 0.0]           # |r|^2 would overflow: the whole batch is redone
    R = rotation_matrix_from_rotvec(r)
    np.testing.assert_allclose(np.delete(R, 17, 0),
                               Rotation.from_rotvec(np.delete(r, 17, 0)).as_matrix(), atol=4e-15)
    np.testing.assert_allclose(R[17] @ R[17].T, np.eye(3), atol=1e-15)
    np.testing.assert_allclose(R[17] @ [0.6, -0.8, 0.0], [0.6, -0.8, 0.0], atol=1e-15)


def test_rotvec_matches_axis_angle_and_broadcasts():
    rng = np.random.default_rng(RNG_SEED + 42)
    r = rng.normal(size=(4, 5, 3))
    R = rotation_matrix_from_rotvec(r)
    assert R.shape == (4, 5, 3, 3)
    np.testing.assert_allclose(R, rotation_matrix_from_axis_angle(r, np.linalg.norm(r, axis=-1)),
                               atol=4e-15)
    out = np.full((4, 5, 3, 3), np.nan)
    assert rotation_matrix_from_rotvec(r, out=out) is out
    np.testing.assert_array_equal(out, R)
    assert rotation_matrix_from_rotvec([[1, 2, 3]]).shape == (1, 3, 3)


@pytest.mark.parametrize(("r", "match"), [
    (np.ones(4), r"argument 'r' must have shape \(\.\.\., 3\)"),
    ([0.0, np.nan, 1.0], "NaN or infinite"),
    ([0.0, np.inf, 1.0], "NaN or infinite"),
])
def test_rotvec_bad_input(r, match):
    with pytest.raises(ValueError, match=match):
        rotation_matrix_from_rotvec(r)


def test_rotvec_bad_out():
    with pytest.raises(ValueError,
                       match="rotation_matrix_from_rotvec: argument 'out' must have shape"):
        rotation_matrix_from_rotvec(np.ones((2, 3)), out=np.empty((3, 3, 3)))


def test_rotation_matrix_is_the_matrix_exponential():
    axes, angles = _random_axes_angles(50, np.random.default_rng(RNG_SEED + 2))
    for axis, angle in zip(axes, angles, strict=True):
        np.testing.assert_allclose(rotation_matrix_from_axis_angle(axis, angle),
                                   scipy.linalg.expm(angle * _hat(axis)), atol=2e-15)


def test_rotation_matrix_matches_scipy_active_rotation():
    axes, angles = _random_axes_angles(500, np.random.default_rng(RNG_SEED + 3))
    want = Rotation.from_rotvec(axes * angles[:, None]).as_matrix()
    np.testing.assert_allclose(rotation_matrix_from_axis_angle(axes, angles), want, atol=1e-15)


@pytest.mark.parametrize("name", AXES)
def test_rotation_about_a_coordinate_or_diagonal_axis(name):
    axis = np.array(AXES[name]) / np.linalg.norm(AXES[name])
    for angle in SPECIAL_ANGLES + [-1.0, 2.5, 7.0]:
        want = Rotation.from_rotvec(axis * angle).as_matrix()
        np.testing.assert_allclose(rotation_matrix_from_axis_angle(axis, angle), want,
                                   atol=1e-15)


def test_rotation_leaves_the_axis_fixed_and_quarter_turn_about_z():
    R = rotation_matrix_from_axis_angle([0.0, 0.0, 1.0], np.pi / 2)
    np.testing.assert_allclose(R @ [1.0, 0.0, 0.0], [0.0, 1.0, 0.0], atol=1e-16)
    axis = np.array([1.0, -2.0, 2.0]) / 3.0
    np.testing.assert_allclose(rotation_matrix_from_axis_angle(axis, 1.3) @ axis, axis,
                               atol=1e-15)


def test_dcm_is_the_transpose_of_the_rotation_matrix():
    axes, angles = _random_axes_angles(300, np.random.default_rng(RNG_SEED + 4))
    R = rotation_matrix_from_axis_angle(axes, angles)
    C = dcm_from_axis_angle(axes, angles)
    np.testing.assert_array_equal(C, np.swapaxes(R, -1, -2))


def test_dcm_maps_components_into_the_turned_frame():
    # S_b is S_a turned by 90 degrees about z: the x axis of S_a is -y in S_b.
    C = dcm_from_axis_angle([0.0, 0.0, 1.0], np.pi / 2)
    np.testing.assert_allclose(C @ [1.0, 0.0, 0.0], [0.0, -1.0, 0.0], atol=1e-16)
    # Rows of C_ba are the basis vectors of S_b in S_a components (notes eq. 2.13).
    R = rotation_matrix_from_axis_angle([1.0, 2.0, 2.0], 0.7)
    np.testing.assert_allclose(dcm_from_axis_angle([1.0, 2.0, 2.0], 0.7), R.T, atol=0)


def test_axis_is_normalised():
    axis = np.array([0.3, -1.2, 0.4])
    unit = axis / np.linalg.norm(axis)
    for scale in [1e-200, 1e-3, 1.0, 7.0, 1e200]:
        np.testing.assert_allclose(rotation_matrix_from_axis_angle(scale * axis, 0.8),
                                   rotation_matrix_from_axis_angle(unit, 0.8), atol=1e-15)
        np.testing.assert_allclose(dcm_from_axis_angle(scale * axis, 0.8),
                                   dcm_from_axis_angle(unit, 0.8), atol=1e-15)


def test_the_kernel_gets_a_unit_axis(monkeypatch):
    seen = {}

    class Spy:
        @staticmethod
        def rotation_matrix_from_axis_angle(e, phi, out):
            seen["e"], seen["phi"] = np.array(e), np.array(phi)
            out[...] = 0.0
            return out

    # A stand-in is called like the kernel it replaces: it carries that kernel's signature.
    Spy.rotation_matrix_from_axis_angle.signature = (
        aa._gen.rotation_matrix_from_axis_angle.signature)
    monkeypatch.setattr(aa, "_gen", Spy)
    aa.rotation_matrix_from_axis_angle([[3.0, 0.0, 4.0], [0.0, 0.0, 0.0]], [0.5, 0.0])
    np.testing.assert_allclose(seen["e"], [[0.6, 0.0, 0.8], [1.0, 0.0, 0.0]])
    np.testing.assert_array_equal(seen["phi"], [0.5, 0.0])


def test_zero_axis_with_zero_angle_is_the_identity():
    np.testing.assert_array_equal(rotation_matrix_from_axis_angle([0.0, 0.0, 0.0], 0.0), np.eye(3))
    np.testing.assert_array_equal(dcm_from_axis_angle(np.zeros((2, 3)), 0.0),
                                  np.broadcast_to(np.eye(3), (2, 3, 3)))


@pytest.mark.parametrize("func", [rotation_matrix_from_axis_angle, dcm_from_axis_angle])
def test_zero_axis_with_nonzero_angle_raises(func):
    with pytest.raises(ValueError, match=r"argument 'axis' has 1 item\(s\) with zero norm"):
        func([[1.0, 0.0, 0.0], [0.0, 0.0, 0.0]], 0.1)
    with pytest.raises(ValueError, match="'axis'"):
        func([0.0, 0.0, 0.0], [0.0, 1e-300])


@pytest.mark.parametrize("func", [rotation_matrix_from_axis_angle, dcm_from_axis_angle])
def test_batch_shapes_broadcast(func):
    rng = np.random.default_rng(RNG_SEED + 5)
    axes = rng.normal(size=(5, 1, 3))
    angles = rng.normal(size=(4,))
    out = func(axes, angles)
    assert out.shape == (5, 4, 3, 3)
    np.testing.assert_array_equal(out[3, 2], func(axes[3, 0], angles[2]))
    assert func([0.0, 0.0, 1.0], 0.3).shape == (3, 3)
    assert func([0.0, 0.0, 1.0], np.zeros((2, 3))).shape == (2, 3, 3, 3)


@pytest.mark.parametrize("func", [rotation_matrix_from_axis_angle, dcm_from_axis_angle])
def test_bad_input_of_the_forward_maps(func):
    name = func.__name__
    with pytest.raises(ValueError, match=rf"{name}: incompatible batch shapes: 'axis' has batch "
                                         r"shape \(2,\), 'angle' has batch shape \(3,\)"):
        func(np.ones((2, 3)), np.ones(3))
    with pytest.raises(ValueError, match=r"argument 'axis' must have shape \(\.\.\., 3\), got "
                                         r"shape \(4,\)"):
        func([1.0, 0.0, 0.0, 0.0], 0.1)
    with pytest.raises(ValueError, match="argument 'axis' contains NaN"):
        func([np.nan, 0.0, 1.0], 0.1)
    with pytest.raises(ValueError, match="argument 'angle' contains NaN or infinite"):
        func([0.0, 0.0, 1.0], np.inf)
    with pytest.raises(TypeError, match="argument 'angle' must hold real numbers"):
        func([0.0, 0.0, 1.0], 1j)


# -- the inverse problem ------------------------------------------------------------------------


def test_round_trip_random_batch():
    axes, angles = _random_axes_angles(2000, np.random.default_rng(RNG_SEED + 6))
    axis_back, angle_back = axis_angle_from_dcm(dcm_from_axis_angle(axes, angles))
    # The answer is the equivalent pair with the angle in [0, pi]: (e, phi) and (-e, -phi) and
    # (e, phi + 2 pi) are the same rotation.
    wrapped = np.mod(angles + np.pi, 2 * np.pi) - np.pi
    want_axis = np.where((wrapped < 0)[:, None], -axes, axes)
    assert np.all((angle_back >= 0) & (angle_back <= np.pi))
    np.testing.assert_allclose(np.linalg.norm(axis_back, axis=-1), 1.0, atol=1e-15)
    assert _rotvec_error(axis_back, angle_back, want_axis, np.abs(wrapped)).max() < 1e-14


@pytest.mark.parametrize("angle", SPECIAL_ANGLES)
@pytest.mark.parametrize("name", AXES)
def test_round_trip_at_and_near_zero_and_pi(name, angle):
    axis = np.array(AXES[name]) / np.linalg.norm(AXES[name])
    axis_back, angle_back = axis_angle_from_dcm(dcm_from_axis_angle(axis, angle))
    assert np.isfinite(axis_back).all() and np.isfinite(angle_back)
    assert _rotvec_error(axis_back, angle_back, axis, angle) < 2e-15
    np.testing.assert_allclose(np.linalg.norm(axis_back), 1.0, atol=1e-15)
    if angle not in (0.0, np.pi):
        np.testing.assert_allclose(axis_back, axis, atol=1e-15 / angle + 1e-15)


def test_round_trip_batch_of_special_angles_gives_no_floating_point_errors():
    axes = np.array([np.array(v) / np.linalg.norm(v) for v in AXES.values()])
    angles = np.array(SPECIAL_ANGLES)
    C = dcm_from_axis_angle(axes[:, None, :], angles[None, :])
    with np.errstate(divide="raise", invalid="raise", over="raise"):
        axis_back, angle_back = axis_angle_from_dcm(C)
    assert axis_back.shape == (len(AXES), len(SPECIAL_ANGLES), 3)
    err = _rotvec_error(axis_back, angle_back, np.broadcast_to(axes[:, None, :], C.shape[:-1]),
                        np.broadcast_to(angles, C.shape[:-2]))
    assert err.max() < 2e-15


def test_identity_gives_angle_zero_and_the_documented_axis():
    axis, angle = axis_angle_from_dcm(np.eye(3))
    np.testing.assert_array_equal(axis, [1.0, 0.0, 0.0])
    assert angle.shape == () and angle == 0.0
    axis, angle = axis_angle_from_dcm(dcm_from_axis_angle([0.0, 1.0, 0.0], 0.0))
    np.testing.assert_array_equal(axis, [1.0, 0.0, 0.0])
    assert angle == 0.0


def test_half_turn_about_each_coordinate_axis():
    for k in range(3):
        C = 2 * np.outer(np.eye(3)[k], np.eye(3)[k]) - np.eye(3)  # notes eq. (2.38)
        axis, angle = axis_angle_from_dcm(C)
        assert angle == np.pi
        np.testing.assert_array_equal(np.abs(axis), np.eye(3)[k])


def test_inverse_agrees_with_scipy_rotation_vectors():
    # For an active R, axis_angle_from_dcm(R.T) is the axis and angle of R.
    rots = Rotation.random(500, rng=np.random.default_rng(RNG_SEED + 7))
    R = rots.as_matrix()
    axis, angle = axis_angle_from_dcm(np.swapaxes(R, -1, -2))
    np.testing.assert_allclose(axis * angle[:, None], rots.as_rotvec(), atol=1e-14)


def test_forward_of_inverse_is_the_identity_map():
    C = Rotation.random(500, rng=np.random.default_rng(RNG_SEED + 8)).as_matrix()
    np.testing.assert_allclose(dcm_from_axis_angle(*axis_angle_from_dcm(C)), C, atol=1e-15)


@settings(max_examples=200)
@given(arrays(np.float64, (3, 3), elements=st.floats(-10, 10, allow_nan=False)))
def test_any_finite_matrix_gives_a_finite_unit_axis_and_angle_in_range(M):
    # Not a rotation in general. With a positive determinant the result is that of an
    # approximating rotation; otherwise the matrix is refused. Where the exact determinant
    # (relative to the largest entry cubed) is within rounding of 0, either may happen. The
    # result must never be NaN or warn; with assume_valid=True it is finite for every M.
    det = _exact_relative_det(M)
    results = []
    with np.errstate(divide="raise", invalid="raise", over="raise"):
        try:
            results.append(axis_angle_from_dcm(M))
            assert det > -1e-12
        except ValueError as error:
            assert det < 1e-12
            assert str(error).startswith("axis_angle_from_dcm: argument 'C' has 1 item(s) "
                                         "with determinant <= 0")
        results.append(axis_angle_from_dcm(M, assume_valid=True))
    for axis, angle in results:
        assert np.all(np.isfinite(axis)) and np.isfinite(angle)
        np.testing.assert_allclose(np.linalg.norm(axis), 1.0, atol=1e-12)
        assert 0.0 <= angle <= np.pi


@settings(max_examples=200)
@given(st.floats(0.0, np.pi), arrays(np.float64, 3, elements=st.floats(-1, 1)))
def test_round_trip_property(angle, axis):
    if np.linalg.norm(axis) < 1e-3:
        axis = np.array([0.0, 0.0, 1.0])
    unit = axis / np.linalg.norm(axis)
    axis_back, angle_back = axis_angle_from_dcm(dcm_from_axis_angle(axis, angle))
    assert _rotvec_error(axis_back, angle_back, unit, angle) < 2e-15 or (
        np.pi - angle < 1e-15 and np.linalg.norm(axis_back * angle_back + unit * angle) < 2e-15)


@pytest.mark.parametrize("angle", [1e-160, 1e-200, 1e-300])
def test_tiny_angles_keep_a_unit_axis(angle):
    axis = np.array([2.0, -1.0, 2.0]) / 3.0
    axis_back, angle_back = axis_angle_from_dcm(dcm_from_axis_angle(axis, angle))
    np.testing.assert_allclose(np.linalg.norm(axis_back), 1.0, atol=1e-15)
    np.testing.assert_allclose(axis_back * angle_back, axis * angle, atol=1e-15 * angle)


def test_inverse_batch_shapes():
    C = dcm_from_axis_angle(np.ones((4, 1, 3)), np.linspace(0, 1, 5))
    axis, angle = axis_angle_from_dcm(C)
    assert axis.shape == (4, 5, 3) and angle.shape == (4, 5)


def test_bad_input_of_the_inverse():
    with pytest.raises(ValueError, match=r"axis_angle_from_dcm: argument 'C' must have shape "
                                         r"\(\.\.\., 3, 3\), got shape \(3, 4\)"):
        axis_angle_from_dcm(np.zeros((3, 4)))
    with pytest.raises(ValueError, match=r"got shape \(3,\)"):
        axis_angle_from_dcm(np.zeros(3))
    with pytest.raises(ValueError, match="argument 'C' contains NaN or infinite values"):
        axis_angle_from_dcm(np.full((3, 3), np.nan))


# -- extreme magnitudes, on both backends ---------------------------------------------------


def _reduced(angle_times_two_halves):
    """An angle given exactly as a sum of floats, reduced mod 2 pi in 400-digit arithmetic."""
    import mpmath

    with mpmath.workdps(700):
        total = mpmath.fsum(mpmath.mpf(float(a)) for a in angle_times_two_halves)
        return float(mpmath.fmod(total, 2 * mpmath.pi))


def _unit(axis):
    """The unit vector of a float vector, in 60-digit arithmetic (no overflow, no underflow)."""
    import mpmath

    with mpmath.workdps(60):
        v = [mpmath.mpf(float(a)) for a in axis]
        n = mpmath.sqrt(mpmath.fsum(x * x for x in v))
        return np.array([float(x / n) for x in v])


def test_rotvec_beyond_the_largest_float_is_a_valid_rotation(backend):
    # |r| = 1.7e308 sqrt(3) > 1.8e308: the angle is 2 h with h = |r / 2|, reduced mod 2 pi
    r = np.array([1.7e308, 1.7e308, 1.7e308])
    got = rotation_matrix_from_rotvec(r)
    h = np.float64(np.hypot(np.hypot(r[0] / 2, r[1] / 2), r[2] / 2))
    angle = _reduced([h, h])
    expected = Rotation.from_rotvec(np.full(3, 3**-0.5) * angle).as_matrix()
    np.testing.assert_allclose(got, expected, atol=1e-12)
    np.testing.assert_allclose(got @ got.T, np.eye(3), atol=1e-14)
    mixed = rotation_matrix_from_rotvec([[-1.7e308, 1.7e308, 5e-324], [1e300, 0.0, -1e300]])
    assert np.all(np.isfinite(mixed))


@settings(max_examples=60)
@given(st.lists(st.tuples(st.sampled_from([-1.0, 1.0]), st.floats(1.0, 2.0),
                          st.integers(-1074, 1023)), min_size=3, max_size=3),
       st.floats(-1.7e308, 1.7e308, allow_nan=False))
def test_axis_and_angle_of_any_magnitude(components, angle):
    # axis components from 5e-324 to 1.7e308, any angle: the rotation about the unit axis by
    # the angle reduced mod 2 pi exactly
    axis = np.array([sign * np.ldexp(m, k) if k > -1074 else sign * 5e-324
                     for sign, m, k in components])
    axis[~np.isfinite(axis)] = np.copysign(1.7e308, axis[~np.isfinite(axis)])
    expected = Rotation.from_rotvec(_unit(axis) * _reduced([angle])).as_matrix()
    for name in _backend.available():
        with _backend.using(name):
            np.testing.assert_allclose(rotation_matrix_from_axis_angle(axis, angle), expected,
                                       atol=1e-12)
            np.testing.assert_allclose(dcm_from_axis_angle(axis, angle), expected.T, atol=1e-12)


@pytest.mark.parametrize("s", [1.7e308, 1e308, 2.0, 0.5, 1e-300, 2.0**-1000])
def test_a_positive_multiple_of_a_rotation_gives_its_axis_and_angle(s, backend):
    R = Rotation.random(50, random_state=61)
    C = np.swapaxes(R.as_matrix(), -1, -2)
    axis, angle = axis_angle_from_dcm(s * C)
    np.testing.assert_allclose(axis * angle[:, None], R.as_rotvec(), atol=1e-13)
    np.testing.assert_allclose(np.linalg.norm(axis, axis=-1), 1.0, atol=1e-15)


@pytest.mark.parametrize("M", [np.diag([1.0, 1.0, -1.0]), np.zeros((3, 3)), -np.eye(3),
                               np.diag([1.0, 0.0, 1.0])], ids=["reflection", "zero", "-I", "sing"])
def test_axis_angle_refuses_a_determinant_that_is_not_positive(M, backend):
    with pytest.raises(ValueError, match=r"^axis_angle_from_dcm: argument 'C' has 1 item\(s\) "
                                         r"with determinant <= 0"):
        axis_angle_from_dcm(M)
    axis, angle = axis_angle_from_dcm(M, assume_valid=True)     # no check: finite
    assert np.all(np.isfinite(axis)) and np.isfinite(angle)
    with pytest.raises(TypeError, match=r"^axis_angle_from_dcm: argument 'assume_valid' must"):
        axis_angle_from_dcm(np.eye(3), assume_valid="no")


@settings(max_examples=40)
@given(st.integers(-1074, 1023), st.integers(0, 2**31 - 1))
def test_power_of_two_multiples_give_the_axis_and_angle(k, seed):
    R = Rotation.random(3, random_state=seed)
    C = np.swapaxes(R.as_matrix(), -1, -2) * 2.0**k
    e = 2.0 ** (-1075 - k) if k > -1075 else np.inf    # rounding of the entries, relative
    for name in _backend.available():
        with _backend.using(name):
            try:
                axis, angle = axis_angle_from_dcm(C)
            except ValueError as error:
                assert e > 1e-3 and str(error).startswith("axis_angle_from_dcm: argument 'C'")
                continue
            assert np.all(np.isfinite(axis)) and np.all(np.isfinite(angle))
            if e <= 1e-6:   # near pi the axis is ill-conditioned: compare rotations
                back = Rotation.from_rotvec(axis * angle[:, None])
                assert np.all((back * R.inv()).magnitude() <= 1e-12 + 40 * e)


def test_huge_entries_with_assume_valid_stay_finite(backend):
    C = np.swapaxes(Rotation.random(5, random_state=62).as_matrix(), -1, -2)
    for M in (1.7e308 * C, np.array([[1.0, 1.7e308, 0.0], [-1.7e308, 1.0, 0.0],
                                     [0.0, 0.0, 1.0]])[None]):
        axis, angle = axis_angle_from_dcm(M, assume_valid=True)
        assert np.all(np.isfinite(axis)) and np.all(np.isfinite(angle))
