"""Tests of rigidmotion.quaternion_rotation against independent references.

References: the Rodrigues formula written with numpy's cross product, scipy's ``Rotation``
(scalar-LAST quaternions ``[x, y, z, w]``, active rotations), and the direct formula
``[cos(angle/2), sin(angle/2) axis]`` of theorem 2.7.
"""

from __future__ import annotations

import doctest

import numpy as np
import pytest
import reference  # tests/reference.py: the longdouble references
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.spatial.transform import Rotation

from rigidmotion import quaternion_rotation as qr

EPS = np.finfo(float).eps
RNG_SEED = 20261213


# -- independent references ------------------------------------------------------------------

def _rodrigues(axis, angle, v):
    """b = cos(t) v + (1 - cos(t)) (e.v) e + sin(t) e x v, with e = axis / |axis|."""
    e = np.asarray(axis, float) / np.linalg.norm(axis, axis=-1, keepdims=True)
    c = np.cos(angle)[..., None]
    s = np.sin(angle)[..., None]
    return c * v + (1 - c) * np.sum(e * v, axis=-1, keepdims=True) * e + s * np.cross(e, v)


def _scipy_apply(q, v):
    """Rotate v by q with scipy (which stores quaternions scalar last)."""
    q = np.asarray(q, float)
    v = np.asarray(v, float)
    shape = np.broadcast_shapes(q.shape[:-1], v.shape[:-1])
    qf = np.array(np.broadcast_to(q, shape + (4,)).reshape(-1, 4))   # scipy wants writable
    vf = np.array(np.broadcast_to(v, shape + (3,)).reshape(-1, 3))
    return Rotation.from_quat(qf[:, [1, 2, 3, 0]]).apply(vf).reshape(shape + (3,))


def _direct_quat(axis, angle):
    """[cos(angle/2), sin(angle/2) e], theorem 2.7, with e = axis / |axis|."""
    e = np.asarray(axis, float) / np.linalg.norm(axis, axis=-1, keepdims=True)
    angle = np.asarray(angle, float)
    shape = np.broadcast_shapes(e.shape[:-1], angle.shape)
    e = np.broadcast_to(e, shape + (3,))
    angle = np.broadcast_to(angle, shape)
    return np.concatenate([np.cos(angle / 2)[..., None], np.sin(angle / 2)[..., None] * e], axis=-1)


def _scipy_rotvec(q):
    q = np.asarray(q, float).reshape(-1, 4)
    return Rotation.from_quat(q[:, [1, 2, 3, 0]]).as_rotvec()


# -- the battery for the mutation test (tests/test_mutation.py) ----------------------------

def mutation_battery():
    """Fast checks of every public function against independent references.

    Raises AssertionError on any mismatch. Covers every output component of every kernel,
    quaternions with w < 0 and w > 0 (the sign flip of axis_angle_from_quat), the identity
    branch, and angles beyond pi (w < 0 from quat_from_axis_angle).
    """
    rng = np.random.default_rng(RNG_SEED)
    # quat_from_axis_angle: direct formula (all four components) and scipy up to the sign.
    axes = rng.normal(size=(24, 3)) * rng.uniform(0.1, 10.0, size=(24, 1))
    angles = rng.uniform(-2 * np.pi, 2 * np.pi, size=24)
    q = qr.quat_from_axis_angle(axes, angles)
    np.testing.assert_allclose(q, _direct_quat(axes, angles), rtol=0, atol=1e-14)
    e = axes / np.linalg.norm(axes, axis=1, keepdims=True)
    ref = Rotation.from_rotvec(e * angles[:, None]).as_quat()[:, [3, 0, 1, 2]]
    sign = np.where(np.sum(ref * q, axis=1) < 0, -1.0, 1.0)[:, None]
    np.testing.assert_allclose(q, sign * ref, rtol=0, atol=1e-14)
    # quat_rotate: scipy and the Rodrigues formula, non-unit q with both signs of w.
    quats = rng.normal(size=(24, 4)) * rng.uniform(0.1, 10.0, size=(24, 1))
    v = rng.normal(size=(24, 3))
    np.testing.assert_allclose(qr.quat_rotate(quats, v), _scipy_apply(quats, v), rtol=0,
                               atol=1e-13)
    np.testing.assert_allclose(qr.quat_rotate(q, v), _rodrigues(axes, angles, v), rtol=0,
                               atol=1e-13)
    # the careful path (an extreme q.q fails the guard of the one-pass kernel): rescaled,
    # normalised, rotated by the unit-quaternion kernel
    extreme = np.concatenate([quats[:12] * 1e-150, quats[12:] * 1e150])
    np.testing.assert_allclose(qr.quat_rotate(extreme, v), _scipy_apply(quats, v), rtol=0,
                               atol=1e-13)
    # axis_angle_from_quat: scipy's rotation vector (angle in [0, pi]) for both signs of w.
    assert (quats[:, 0] < 0).any() and (quats[:, 0] > 0).any()
    axis, angle = qr.axis_angle_from_quat(quats)
    rotvec = _scipy_rotvec(quats)
    np.testing.assert_allclose(axis * angle[:, None], rotvec, rtol=0, atol=1e-13)
    np.testing.assert_allclose(angle, np.linalg.norm(rotvec, axis=1), rtol=0, atol=1e-13)
    np.testing.assert_allclose(np.linalg.norm(axis, axis=1), 1.0, rtol=0, atol=1e-14)
    axis, angle = qr.axis_angle_from_quat([[2.0, 0.0, 0.0, 0.0], [-1.0, 0.0, 0.0, 0.0]])
    np.testing.assert_array_equal(axis, [[1.0, 0.0, 0.0], [1.0, 0.0, 0.0]])
    np.testing.assert_array_equal(angle, [0.0, 0.0])


def test_mutation_battery_passes():
    mutation_battery()


# -- quat_rotate ---------------------------------------------------------------------------

def test_quat_rotate_matches_rodrigues_and_scipy():
    rng = np.random.default_rng(1)
    axes = rng.normal(size=(500, 3))
    angles = rng.uniform(-np.pi, np.pi, size=500)
    v = rng.normal(size=(500, 3))
    q = _direct_quat(axes, angles)
    got = qr.quat_rotate(q, v)
    scale = np.linalg.norm(v, axis=1, keepdims=True)
    assert np.max(np.abs(got - _rodrigues(axes, angles, v)) / scale) < 8 * EPS
    assert np.max(np.abs(got - _scipy_apply(q, v)) / scale) < 8 * EPS


def test_quat_rotate_preserves_length_and_turns_about_the_axis():
    rng = np.random.default_rng(2)
    axes = rng.normal(size=(100, 3))
    v = rng.normal(size=(100, 3))
    q = qr.quat_from_axis_angle(axes, rng.uniform(-7, 7, size=100))
    b = qr.quat_rotate(q, v)
    np.testing.assert_allclose(np.linalg.norm(b, axis=1), np.linalg.norm(v, axis=1), rtol=1e-14)
    np.testing.assert_allclose(qr.quat_rotate(q, axes), axes, atol=1e-14)  # the axis stays


def test_quarter_turns_about_the_coordinate_axes():
    x, y, z = np.eye(3)
    quarter = np.pi / 2
    np.testing.assert_allclose(qr.quat_rotate(qr.quat_from_axis_angle(z, quarter), x), y,
                               atol=1e-15)
    np.testing.assert_allclose(qr.quat_rotate(qr.quat_from_axis_angle(x, quarter), y), z,
                               atol=1e-15)
    np.testing.assert_allclose(qr.quat_rotate(qr.quat_from_axis_angle(y, quarter), z), x,
                               atol=1e-15)


def test_q_and_minus_q_rotate_alike():
    rng = np.random.default_rng(3)
    q = rng.normal(size=(50, 4))
    v = rng.normal(size=(50, 3))
    np.testing.assert_allclose(qr.quat_rotate(-q, v), qr.quat_rotate(q, v), rtol=0, atol=1e-14)


@pytest.mark.parametrize("factor", [1e-300, 1e-150, 0.37, 1.0, 5.0, 1e150, 1e300])
def test_quat_rotate_normalises_q(factor):
    rng = np.random.default_rng(4)
    q = rng.normal(size=(20, 4))
    q_unit = q / np.linalg.norm(q, axis=1, keepdims=True)
    v = rng.normal(size=(20, 3))
    np.testing.assert_allclose(qr.quat_rotate(factor * q, v), _scipy_apply(q_unit, v),
                               rtol=0, atol=1e-14)


@pytest.mark.parametrize("scale", [1e-150, 1e150, 1e-300])
def test_quat_rotate_extreme_magnitudes_take_the_careful_path(scale):
    rng = np.random.default_rng(4)
    q, v = rng.normal(size=(40, 4)), rng.normal(size=(40, 3))
    expected = qr.quat_rotate(q, v)
    np.testing.assert_allclose(qr.quat_rotate(q * scale, v), expected, rtol=0, atol=1e-14)
    mixed = q.copy()
    mixed[7] *= scale   # one extreme item sends the whole batch to the careful path
    np.testing.assert_allclose(qr.quat_rotate(mixed, v), expected, rtol=0, atol=1e-14)


def test_quat_rotate_zero_among_many_raises_the_zero_norm_error():
    q = np.ones((5000, 4))
    q[4321] = 0.0
    with pytest.raises(ValueError, match=r"argument 'q' has 1 item\(s\) with zero norm"):
        qr.quat_rotate(q, np.ones((5000, 3)))


def test_quat_rotate_out_aliasing_v_with_a_refused_batch():
    rng = np.random.default_rng(6)
    q, v = rng.normal(size=(300, 4)), rng.normal(size=(300, 3))
    q[250] *= 1e-160     # refused by the guard: the careful path must still see the original v
    expected = qr.quat_rotate(q, v)
    got = qr.quat_rotate(q, v, out=v)
    assert got is v
    np.testing.assert_allclose(v, expected, rtol=0, atol=1e-15)


def test_quat_rotate_hard_cases_against_long_double():
    axes = np.array([[1, 0, 0], [0, 1, 0], [0, 0, 1], [1, 1, 0], [1, 1, 1], [-1, 1, 1]], float)
    axes /= np.linalg.norm(axes, axis=1, keepdims=True)
    halves = np.array([0.0, 1e-12, 1e-8, np.pi - 1e-8, np.pi]) / 2
    q = np.concatenate([np.broadcast_to(np.cos(halves)[None, :, None], (6, 5, 1)),
                        np.sin(halves)[None, :, None] * axes[:, None, :]], axis=-1).reshape(-1, 4)
    q = np.concatenate([q, -q])
    v = np.resize(np.array([[1.0, 0, 0], [0, 1.0, 0], [0, 0, 1.0], [0.6, 0, -0.8]]), (len(q), 3))
    ref = reference.rotate(q, v)
    assert np.max(np.abs(qr.quat_rotate(q, v) - ref)) < 3e-15


def test_quat_rotate_broadcasts():
    rng = np.random.default_rng(5)
    q = rng.normal(size=(5, 1, 4))
    v = rng.normal(size=(3, 3))
    got = qr.quat_rotate(q, v)
    assert got.shape == (5, 3, 3)
    np.testing.assert_allclose(got, _scipy_apply(q, v), atol=1e-14)
    assert qr.quat_rotate(q[0, 0], v).shape == (3, 3)
    assert qr.quat_rotate(q, v[0]).shape == (5, 1, 3)
    assert qr.quat_rotate(q[0, 0], v[0]).shape == (3,)
    assert qr.quat_rotate(np.zeros((0, 4)) + 1.0, np.zeros((0, 3))).shape == (0, 3)


def test_quat_rotate_accepts_lists_and_ints():
    np.testing.assert_allclose(qr.quat_rotate([1, 0, 0, 1], [1, 0, 0]), [0.0, 1.0, 0.0],
                               atol=1e-15)


@pytest.mark.parametrize(("q", "v", "error", "match"), [
    ([0.0, 0.0, 0.0, 0.0], [1.0, 2.0, 3.0], ValueError,
     r"quat_rotate: argument 'q' has 1 item\(s\) with zero norm"),
    ([[1.0, 0.0, 0.0, 0.0], [0.0, 0.0, 0.0, 0.0]], [1.0, 2.0, 3.0], ValueError,
     r"argument 'q' has 1 item\(s\) with zero norm"),
    ([1.0, 0.0, 0.0], [1.0, 2.0, 3.0], ValueError,
     r"quat_rotate: argument 'q' must have shape \(\.\.\., 4\), got shape \(3,\)"),
    ([1.0, 0.0, 0.0, 0.0], [1.0, 2.0], ValueError,
     r"quat_rotate: argument 'v' must have shape \(\.\.\., 3\), got shape \(2,\)"),
    (np.ones((2, 4)), np.ones((3, 3)), ValueError,
     r"quat_rotate: incompatible batch shapes: 'q' has batch shape \(2,\), "
     r"'v' has batch shape \(3,\)"),
    ([np.nan, 0.0, 0.0, 1.0], [1.0, 2.0, 3.0], ValueError, r"'q' contains NaN or infinite"),
    ([1.0, 0.0, 0.0, 0.0], [np.inf, 2.0, 3.0], ValueError, r"'v' contains NaN or infinite"),
    ([1j, 0.0, 0.0, 0.0], [1.0, 2.0, 3.0], TypeError, r"'q' must hold real numbers"),
])
def test_quat_rotate_bad_input(q, v, error, match):
    with pytest.raises(error, match=match):
        qr.quat_rotate(q, v)


# -- quat_from_axis_angle ----------------------------------------------------------------

def test_quat_from_axis_angle_matches_direct_formula_and_scipy():
    rng = np.random.default_rng(6)
    axes = rng.normal(size=(200, 3))
    angles = rng.uniform(-np.pi, np.pi, size=200)
    q = qr.quat_from_axis_angle(axes, angles)
    np.testing.assert_allclose(q, _direct_quat(axes, angles), rtol=0, atol=2 * EPS)
    e = axes / np.linalg.norm(axes, axis=1, keepdims=True)
    ref = Rotation.from_rotvec(e * angles[:, None]).as_quat()[:, [3, 0, 1, 2]]  # w > 0 here
    np.testing.assert_allclose(q, ref, rtol=0, atol=4 * EPS)
    np.testing.assert_allclose(np.linalg.norm(q, axis=1), 1.0, rtol=0, atol=4 * EPS)


def test_quat_from_axis_angle_keeps_the_form_of_theorem_2_7_beyond_pi():
    q = qr.quat_from_axis_angle([0.0, 0.0, 1.0], 3 * np.pi / 2)
    np.testing.assert_allclose(q, [np.cos(3 * np.pi / 4), 0, 0, np.sin(3 * np.pi / 4)],
                               atol=1e-16)
    assert q[0] < 0


@pytest.mark.parametrize("scale", [1e-300, 1e-10, 3.0, 1e10, 1e300])
def test_quat_from_axis_angle_normalises_the_axis(scale):
    axis = np.array([1.0, -2.0, 2.0])
    np.testing.assert_allclose(qr.quat_from_axis_angle(scale * axis, 0.7),
                               _direct_quat(axis, 0.7), rtol=0, atol=2 * EPS)


def test_zero_axis_with_zero_angle_is_the_identity():
    q = qr.quat_from_axis_angle([[0.0, 0.0, 0.0], [1.0, 0.0, 0.0]], [0.0, 0.5])
    np.testing.assert_array_equal(q[0], [1.0, 0.0, 0.0, 0.0])
    np.testing.assert_allclose(q[1], _direct_quat([1.0, 0.0, 0.0], 0.5))


def test_quat_from_axis_angle_broadcasts():
    rng = np.random.default_rng(7)
    axes = rng.normal(size=(4, 1, 3))
    angles = rng.uniform(-3, 3, size=5)
    q = qr.quat_from_axis_angle(axes, angles)
    assert q.shape == (4, 5, 4)
    np.testing.assert_allclose(q, _direct_quat(np.broadcast_to(axes, (4, 5, 3)), angles),
                               atol=2 * EPS)
    assert qr.quat_from_axis_angle([0.0, 0.0, 1.0], 0.3).shape == (4,)
    assert qr.quat_from_axis_angle([0.0, 0.0, 1.0], angles).shape == (5, 4)


@pytest.mark.parametrize(("axis", "angle", "match"), [
    ([0.0, 0.0, 0.0], 0.3,
     r"quat_from_axis_angle: argument 'axis' has 1 item\(s\) with zero norm and a non-zero angle"),
    ([[0.0, 0.0, 0.0], [0.0, 0.0, 0.0]], [0.0, 1.0],
     r"argument 'axis' has 1 item\(s\) with zero norm and a non-zero angle"),
    ([1.0, 0.0], 0.3, r"argument 'axis' must have shape \(\.\.\., 3\), got shape \(2,\)"),
    (np.ones((2, 3)), np.ones(3), r"incompatible batch shapes: 'axis' has batch shape \(2,\), "
                                  r"'angle' has batch shape \(3,\)"),
    ([1.0, 0.0, 0.0], np.nan, r"argument 'angle' contains NaN or infinite"),
    ([np.inf, 0.0, 0.0], 0.1, r"argument 'axis' contains NaN or infinite"),
])
def test_quat_from_axis_angle_bad_input(axis, angle, match):
    with pytest.raises(ValueError, match=match):
        qr.quat_from_axis_angle(axis, angle)


# -- axis_angle_from_quat ----------------------------------------------------------------

AXES = [np.array(a, float) / np.linalg.norm(a) for a in
        ([1, 0, 0], [0, 1, 0], [0, 0, 1], [1, 1, 0], [0, -1, 1], [1, 1, 1], [-1, 1, -1])]
ANGLES = [0.0, 1e-12, 1e-8, 0.5, np.pi / 2, np.pi - 1e-8, np.pi]


@pytest.mark.parametrize("angle", ANGLES)
@pytest.mark.parametrize("axis", AXES, ids=lambda a: np.array2string(a, precision=2))
def test_round_trip_special_angles(axis, angle):
    q = _direct_quat(axis, angle)                      # independent of quat_from_axis_angle
    got_axis, got_angle = qr.axis_angle_from_quat(q)
    assert 0.0 <= got_angle <= np.pi
    assert abs(got_angle - angle) <= 4 * EPS * max(angle, 1e-300) + 1e-300
    if angle == 0.0:
        np.testing.assert_array_equal(got_axis, [1.0, 0.0, 0.0])  # the documented choice
        return
    rotvec = got_axis * got_angle
    if angle == np.pi:   # e and -e are the same rotation by pi
        ok = (np.allclose(rotvec, axis * angle, rtol=0, atol=4e-15)
              or np.allclose(rotvec, -axis * angle, rtol=0, atol=4e-15))
        assert ok, rotvec
    else:
        np.testing.assert_allclose(rotvec, axis * angle, rtol=4 * EPS, atol=1e-300)
        np.testing.assert_allclose(got_axis, axis, rtol=0, atol=4 * EPS)


def test_round_trip_random_batches():
    rng = np.random.default_rng(8)
    axes = rng.normal(size=(3, 400, 3))
    axes /= np.linalg.norm(axes, axis=-1, keepdims=True)
    angles = rng.uniform(0.0, np.pi, size=(3, 400))
    got_axis, got_angle = qr.axis_angle_from_quat(qr.quat_from_axis_angle(axes, angles))
    assert got_axis.shape == (3, 400, 3) and got_angle.shape == (3, 400)
    np.testing.assert_allclose(got_angle, angles, rtol=0, atol=8 * EPS)
    np.testing.assert_allclose(got_axis * got_angle[..., None], axes * angles[..., None],
                               rtol=0, atol=1e-14)


def test_angles_beyond_pi_come_back_as_the_same_rotation():
    rng = np.random.default_rng(9)
    axes = rng.normal(size=(100, 3))
    axes /= np.linalg.norm(axes, axis=1, keepdims=True)
    angles = rng.uniform(np.pi, 2 * np.pi, size=100)
    axis, angle = qr.axis_angle_from_quat(_direct_quat(axes, angles))   # w < 0: flipped
    np.testing.assert_allclose(angle, 2 * np.pi - angles, atol=1e-14)
    np.testing.assert_allclose(axis, -axes, atol=1e-14)


def test_axis_angle_matches_scipy_rotvec():
    rng = np.random.default_rng(10)
    q = rng.normal(size=(500, 4))
    axis, angle = qr.axis_angle_from_quat(q)
    assert np.all((angle >= 0) & (angle <= np.pi))
    np.testing.assert_allclose(axis * angle[:, None], _scipy_rotvec(q), rtol=0, atol=1e-14)


@pytest.mark.parametrize("e", AXES, ids=lambda a: np.array2string(a, precision=2))
def test_w_zero_quaternions_are_half_turns(e):
    for sign in (1.0, -1.0):
        axis, angle = qr.axis_angle_from_quat(np.concatenate([[0.0], sign * e]))
        assert angle == np.pi
        np.testing.assert_allclose(axis, sign * e, atol=EPS)
    v = np.array([0.3, -1.2, 2.0])
    np.testing.assert_allclose(_rodrigues(e, np.pi, v), _rodrigues(-e, np.pi, v), atol=1e-15)


def test_q_and_minus_q_give_the_same_axis_and_angle():
    rng = np.random.default_rng(11)
    q = rng.normal(size=(100, 4))
    a1, t1 = qr.axis_angle_from_quat(q)
    a2, t2 = qr.axis_angle_from_quat(-q)
    np.testing.assert_array_equal(a1, a2)
    np.testing.assert_array_equal(t1, t2)


@pytest.mark.parametrize("factor", [1e-300, 1e-100, 0.5, 7.0, 1e100, 1e300])
def test_axis_angle_normalises_q(factor):
    rng = np.random.default_rng(12)
    q = rng.normal(size=(20, 4))
    a1, t1 = qr.axis_angle_from_quat(q)
    a2, t2 = qr.axis_angle_from_quat(factor * q)
    np.testing.assert_allclose(a2, a1, rtol=0, atol=4 * EPS)
    np.testing.assert_allclose(t2, t1, rtol=0, atol=8 * EPS)


def test_tiny_vector_parts_keep_their_direction():
    axis, angle = qr.axis_angle_from_quat([1.0, 1e-200, 0.0, 0.0])
    np.testing.assert_array_equal(axis, [1.0, 0.0, 0.0])
    assert angle == pytest.approx(2e-200, rel=4 * EPS)
    axis, angle = qr.axis_angle_from_quat([1.0, 0.0, 3e-310, -3e-310])   # subnormal parts
    np.testing.assert_allclose(axis, [0.0, np.sqrt(0.5), -np.sqrt(0.5)], rtol=4 * EPS)
    assert angle == pytest.approx(2 * np.sqrt(2) * 3e-310, rel=1e-6)


def test_identity_returns_the_x_axis():
    axis, angle = qr.axis_angle_from_quat([[1.0, 0.0, 0.0, 0.0], [-5.0, 0.0, 0.0, 0.0]])
    np.testing.assert_array_equal(axis, [[1.0, 0.0, 0.0], [1.0, 0.0, 0.0]])
    np.testing.assert_array_equal(angle, [0.0, 0.0])


def test_axis_angle_shapes():
    axis, angle = qr.axis_angle_from_quat(np.ones((2, 3, 4)))
    assert axis.shape == (2, 3, 3) and angle.shape == (2, 3)
    axis, angle = qr.axis_angle_from_quat([1.0, 1.0, 0.0, 0.0])
    assert axis.shape == (3,) and angle.shape == ()
    np.testing.assert_allclose(angle, np.pi / 2)


@pytest.mark.parametrize(("q", "error", "match"), [
    ([0.0, 0.0, 0.0, 0.0], ValueError,
     r"axis_angle_from_quat: argument 'q' has 1 item\(s\) with zero norm"),
    ([1.0, 0.0, 0.0], ValueError,
     r"axis_angle_from_quat: argument 'q' must have shape \(\.\.\., 4\), got shape \(3,\)"),
    ([1.0, np.nan, 0.0, 0.0], ValueError, r"'q' contains NaN or infinite"),
    (["a", "b", "c", "d"], TypeError, r"'q' must hold real numbers"),
])
def test_axis_angle_bad_input(q, error, match):
    with pytest.raises(error, match=match):
        qr.axis_angle_from_quat(q)


# -- properties and documentation ------------------------------------------------------------

unit_floats = st.floats(-1.0, 1.0, allow_nan=False)


@settings(max_examples=60)
@given(axis=st.tuples(unit_floats, unit_floats, unit_floats).filter(
           lambda a: np.linalg.norm(a) > 1e-3),
       angle=st.floats(-10.0, 10.0, allow_nan=False),
       v=st.tuples(unit_floats, unit_floats, unit_floats))
def test_property_rotation_equals_rodrigues(axis, angle, v):
    axis, v = np.array(axis), np.array(v)
    b = qr.quat_rotate(qr.quat_from_axis_angle(axis, angle), v)
    np.testing.assert_allclose(b, _rodrigues(axis, np.float64(angle), v), rtol=0, atol=1e-14)
    got_axis, got_angle = qr.axis_angle_from_quat(qr.quat_from_axis_angle(axis, angle))
    np.testing.assert_allclose(qr.quat_rotate(qr.quat_from_axis_angle(got_axis, got_angle), v),
                               b, rtol=0, atol=1e-14)


def test_docstring_examples():
    result = doctest.testmod(qr, verbose=False)
    assert result.attempted >= 6
    assert result.failed == 0


# -- finite inputs of any magnitude, and out= overlapping an input ---------------------------

def _exact_rotation(q, v):
    """q v q^-1 in exact rational arithmetic: ((w^2 - |qv|^2) v + 2 (qv.v) qv + 2 w qv x v)/q.q."""
    from fractions import Fraction

    w, x, y, z = map(Fraction, map(float, q))
    v = list(map(Fraction, map(float, v)))
    qv = [x, y, z]
    n2 = w * w + x * x + y * y + z * z
    dot = sum(a * b for a, b in zip(qv, v, strict=True))
    s = w * w - x * x - y * y - z * z
    cross = [y * v[2] - z * v[1], z * v[0] - x * v[2], x * v[1] - y * v[0]]
    return [(s * v[i] + 2 * dot * qv[i] + 2 * w * cross[i]) / n2 for i in range(3)]


@pytest.mark.parametrize("n", [5, 300, 20000])
@pytest.mark.parametrize("refused", [False, True])
def test_quat_rotate_out_overlapping_an_input_at_an_offset(backend, n, refused):
    rng = np.random.default_rng(n)
    buf = rng.normal(size=(n + 1, 3))
    q = rng.normal(size=(n, 4))
    if refused:
        q[n // 2] *= 1e-160         # refused by the guard: the careful path reads v again
    expected = qr.quat_rotate(q, buf[:-1].copy())
    got = qr.quat_rotate(q, buf[:-1], out=buf[1:])
    np.testing.assert_array_equal(got, expected)
    expected = qr.quat_rotate(q, buf[1:].copy())
    got = qr.quat_rotate(q, buf[1:], out=buf[:-1])
    np.testing.assert_array_equal(got, expected)


@pytest.mark.parametrize("q, v", [
    ([1.0, 0.0, 0.0, 2**0.5 - 1], [1.5e308, 1.5e308, 0.0]),  # |v| = 2.1e308 turned onto y
    ([0.0, 1.0, 1.0, 1.0], [1.7e308, 1.7e308, -1.7e308]),
])
def test_quat_rotate_raises_where_a_component_overflows(backend, q, v):
    assert max(abs(c) for c in _exact_rotation(q, v)) > np.finfo(float).max
    with pytest.raises(ValueError, match=r"^quat_rotate: the rotated vector overflows in "
                                         r"1 item\(s\)"):
        qr.quat_rotate(q, v)
    Q, V = np.tile([1.0, 0.0, 0.0, 0.0], (9000, 1)), np.ones((9000, 3))
    Q[8700], V[8700] = q, v
    with pytest.raises(ValueError, match=r"^quat_rotate: .* overflows in 1 item\(s\)"):
        qr.quat_rotate(Q, V)


@pytest.mark.parametrize("q, v", [
    ([1.0, 0.0, 0.0, 1.0], [1e308, 0.0, 0.0]),
    ([1.0, 0.0, 0.0, 0.0], [1.7e308, 1.7e308, 1.7e308]),
    ([0.3, -0.2, 0.9, 0.1], [1.6e308, -1.0e308, 0.5e308]),
    ([1e-140, 1e-140, 0.0, 0.0], [0.0, 1e-300, 0.0]),    # q.q and v.v tiny: products underflow
    ([1e140, 1e140, 0.0, 0.0], [0.0, 1e-300, 0.0]),      # 2 (q_v x v) / q.q underflows
    ([1.0, 1.0, 0.0, 0.0], [0.0, 5e-324, 0.0]),          # a subnormal vector
    ([1.0, 2.0, 3.0, 4.0], [5e-324, -1e-320, 3e-310]),
    ([1e150, 1e150, 0.0, 0.0], [0.0, 1e150, 0.0]),
    ([5e-324, 5e-324, 0.0, 0.0], [0.0, 1e300, 1.0]),
])
def test_quat_rotate_is_correct_at_any_magnitude(backend, q, v):
    import mpmath

    exact = _exact_rotation(q, v)
    got = qr.quat_rotate(q, v)
    assert np.isfinite(got).all()
    with mpmath.workprec(200):
        size = mpmath.sqrt(sum(mpmath.mpf(float(c)) ** 2 for c in v))
        tol = 16 * mpmath.mpf(2) ** -52 * size + 16 * mpmath.mpf(2) ** -1074
        for g, e in zip(got, exact, strict=True):
            err = abs(mpmath.mpf(e.numerator) / e.denominator - mpmath.mpf(float(g)))
            assert err <= tol, (g, float(e))


@pytest.mark.parametrize("q, axis, angle", [
    # the vector part is below 1e-308 |q|: normalising q first would round it to zero
    ([90.509668, 0.0, 2.2232954e-322, 0.0], [0.0, 1.0, 0.0], 5e-324),
    ([2.0**1023, 0.25, 0.0, 0.0], [1.0, 0.0, 0.0], 2.0**-1024),      # 2 * 0.25 / 2^1023
    ([1e308, 0.0, 0.0, -5e-324], [0.0, 0.0, -1.0], 0.0),              # 1e-631 rounds to 0
    ([5e-324, 1e308, 0.0, 0.0], [1.0, 0.0, 0.0], np.pi),
    ([-1e-320, 0.0, 0.0, 0.0], [1.0, 0.0, 0.0], 0.0),
])
def test_axis_angle_from_quat_at_the_extremes(backend, q, axis, angle):
    got_axis, got_angle = qr.axis_angle_from_quat(q)
    np.testing.assert_array_equal(got_axis, axis)
    assert got_angle == pytest.approx(angle, rel=1e-15, abs=0)
