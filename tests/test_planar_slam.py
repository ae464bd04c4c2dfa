"""Tests of rigidmotion.planar_slam: planar odometry motion and range-bearing observation.

References are independent of the generated code: the motion is the product of 3x3 homogeneous
matrices of planar rigid motions assembled with numpy (the heading read back with ``arctan2``),
the bearing is the absolute direction ``arctan2(d2, d1)`` minus the heading, wrapped with a
modulo, and the Jacobians are central finite differences of those references (and, once, the
closed forms worked out by hand in the comments below).
"""

from __future__ import annotations

import doctest
import re
import subprocess
import sys

import hypothesis.extra.numpy as hnp
import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from rigidmotion import planar_slam as ps
from rigidmotion.planar_slam import (
    planar_motion,
    planar_motion_jacobians,
    range_bearing,
    range_bearing_jacobians,
)

SETTINGS = settings(max_examples=60)
COORD = st.floats(-50.0, 50.0, allow_nan=False, allow_infinity=False, allow_subnormal=False)
ANGLE = st.floats(-20.0, 20.0, allow_nan=False, allow_infinity=False, allow_subnormal=False)


# -- independent references -------------------------------------------------------------------


def wrap_ref(a):
    """Angle in (-pi, pi] by a modulo: a - 2 pi ceil((a - pi) / (2 pi))."""
    a = np.asarray(a, dtype=float)
    return a - 2 * np.pi * np.ceil((a - np.pi) / (2 * np.pi))


def angle_diff(a, b):
    """Smallest signed difference of two angles (robust at the +-pi seam)."""
    return np.angle(np.exp(1j * (np.asarray(a) - np.asarray(b))))


def se2_matrix(q):
    """Homogeneous 3x3 matrix [[R(theta), p], [0, 1]] of planar poses q (..., 3)."""
    q = np.asarray(q, dtype=float)
    c, s = np.cos(q[..., 2]), np.sin(q[..., 2])
    T = np.zeros(q.shape[:-1] + (3, 3))
    T[..., 0, 0], T[..., 0, 1], T[..., 0, 2] = c, -s, q[..., 0]
    T[..., 1, 0], T[..., 1, 1], T[..., 1, 2] = s, c, q[..., 1]
    T[..., 2, 2] = 1.0
    return T


def motion_ref(x, u):
    """Pose of T(x) T(u): the step u taken in the frame of the robot at x."""
    T = se2_matrix(x) @ se2_matrix(u)
    return np.stack([T[..., 0, 2], T[..., 1, 2], np.arctan2(T[..., 1, 0], T[..., 0, 0])], axis=-1)


def range_bearing_ref(x, y):
    """Range and (absolute direction - heading), wrapped by a modulo."""
    x, y = np.asarray(x, dtype=float), np.asarray(y, dtype=float)
    d = y - x[..., :2]
    r = np.hypot(d[..., 0], d[..., 1])
    phi = wrap_ref(np.arctan2(d[..., 1], d[..., 0]) - x[..., 2])
    return np.stack(np.broadcast_arrays(r, phi), axis=-1)


def fd_jacobian(fun, a, b, wrt, angle_index, eps=1e-6):
    """Central finite differences of fun(a, b) with respect to a (wrt=0) or b (wrt=1).

    The angle component of each difference is wrapped, so that a jump across +-pi does not
    count as a change of 2 pi.
    """
    args = [np.asarray(a, dtype=float), np.asarray(b, dtype=float)]
    n = args[wrt].shape[-1]
    columns = []
    for i in range(n):
        step = np.zeros(n)
        step[i] = eps
        plus, minus = list(args), list(args)
        plus[wrt] = args[wrt] + step
        minus[wrt] = args[wrt] - step
        diff = fun(*plus) - fun(*minus)
        diff[..., angle_index] = angle_diff(fun(*plus)[..., angle_index],
                                            fun(*minus)[..., angle_index])
        columns.append(diff / (2 * eps))
    return np.stack(columns, axis=-1)


def _random_inputs(rng, n):
    """Poses, odometry and landmarks with no zero component and no landmark near the robot."""
    x = rng.uniform(-3.0, 3.0, size=(n, 3)) * [1.0, 1.0, 1.0]
    u = rng.uniform(0.2, 1.0, size=(n, 3)) * rng.choice([-1.0, 1.0], size=(n, 3))
    y = x[:, :2] + rng.uniform(0.5, 3.0, size=(n, 2)) * rng.choice([-1.0, 1.0], size=(n, 2))
    return x, u, y


def mutation_battery():
    """Fast checks of every output of every kernel of ``_generated/planar_slam.py``.

    Raises AssertionError on any mismatch. Every component of the next pose, of F and G, of
    [r, phi] and of H_x and H_y is compared with an independent reference (SE(2) matrix
    products, the absolute bearing minus the heading, finite differences of those), on random
    inputs in all quadrants whose angles stay away from 0 and pi, so that negating any
    assignment of a kernel changes a checked value.
    """
    rng = np.random.default_rng(20260104)
    x, u, y = _random_inputs(rng, 24)
    nxt = ps.planar_motion(x, u)
    ref = motion_ref(x, u)
    np.testing.assert_allclose(nxt[:, :2], ref[:, :2], atol=1e-12)
    np.testing.assert_allclose(angle_diff(nxt[:, 2], ref[:, 2]), 0.0, atol=1e-12)
    F, G = ps.planar_motion_jacobians(x, u)
    np.testing.assert_allclose(F, fd_jacobian(motion_ref, x, u, 0, 2), atol=1e-7)
    np.testing.assert_allclose(G, fd_jacobian(motion_ref, x, u, 1, 2), atol=1e-7)
    z = ps.range_bearing(x, y)
    zr = range_bearing_ref(x, y)
    np.testing.assert_allclose(z[:, 0], zr[:, 0], rtol=1e-12)
    np.testing.assert_allclose(angle_diff(z[:, 1], zr[:, 1]), 0.0, atol=1e-12)
    H_x, H_y = ps.range_bearing_jacobians(x, y)
    np.testing.assert_allclose(H_x, fd_jacobian(range_bearing_ref, x, y, 0, 1), atol=1e-7)
    np.testing.assert_allclose(H_y, fd_jacobian(range_bearing_ref, x, y, 1, 1), atol=1e-7)


def test_mutation_battery_passes():
    mutation_battery()


# -- planar_motion ----------------------------------------------------------------------------


@SETTINGS
@given(x=hnp.arrays(np.float64, (3,), elements=COORD), u=hnp.arrays(np.float64, (3,),
                                                                        elements=ANGLE))
def test_motion_is_the_composition_of_planar_rigid_motions(x, u):
    got = planar_motion(x, u)
    ref = motion_ref(x, u)
    np.testing.assert_allclose(got[:2], ref[:2], atol=1e-9)
    np.testing.assert_allclose(angle_diff(got[2], ref[2]), 0.0, atol=1e-9)
    assert -np.pi < got[2] <= np.pi


def test_motion_against_a_direct_formula():
    # A step resolved along the robot's axes b1 = (cos t, sin t), b2 = (-sin t, cos t).
    rng = np.random.default_rng(5)
    x = rng.uniform(-5, 5, size=(50, 3))
    u = rng.uniform(-1, 1, size=(50, 3))
    c, s = np.cos(x[:, 2]), np.sin(x[:, 2])
    b1, b2 = np.stack([c, s], axis=-1), np.stack([-s, c], axis=-1)
    position = x[:, :2] + u[:, :1] * b1 + u[:, 1:2] * b2
    got = planar_motion(x, u)
    np.testing.assert_allclose(got[:, :2], position, atol=1e-12)
    np.testing.assert_allclose(got[:, 2], wrap_ref(x[:, 2] + u[:, 2]), atol=1e-12)


def test_motion_known_values():
    # facing +x2, one step forward lands at (0, 1); a quarter turn more faces -x1
    got = planar_motion([0.0, 0.0, np.pi / 2], [1.0, 0.0, np.pi / 2])
    np.testing.assert_allclose(got, [0.0, 1.0, np.pi], atol=1e-15)
    # a step to the left (dx2 > 0) of a robot facing +x1 moves along +x2
    np.testing.assert_allclose(planar_motion([1.0, 2.0, 0.0], [0.0, 0.5, 0.0]), [1.0, 2.5, 0.0])


def test_body_frame_model_agrees_with_the_additive_model_only_at_heading_zero():
    # the notes' eq. (1.5): x_k = x_{k-1} + u_k with u in the world frame
    rng = np.random.default_rng(8)
    x = rng.uniform(-3, 3, size=(20, 3))
    u = rng.uniform(-0.5, 0.5, size=(20, 3))
    x0 = x * [1.0, 1.0, 0.0]
    np.testing.assert_allclose(planar_motion(x0, u), x0 + u, atol=1e-12)
    assert not np.allclose(planar_motion(x, u)[:, :2], (x + u)[:, :2])
    # the additive model with the body step rotated into the world frame is the same motion
    c, s = np.cos(x[:, 2]), np.sin(x[:, 2])
    u_world = np.stack([c * u[:, 0] - s * u[:, 1], s * u[:, 0] + c * u[:, 1], u[:, 2]], axis=-1)
    np.testing.assert_allclose(planar_motion(x, u)[:, :2], (x + u_world)[:, :2], atol=1e-12)


@pytest.mark.parametrize(("theta", "dtheta", "want"), [
    (3.0, 0.5, 3.5 - 2 * np.pi),
    (-3.0, -0.5, 2 * np.pi - 3.5),
    (100.0, 7.0, wrap_ref(107.0)),
    (np.pi, 0.0, np.pi),
    (-np.pi, 0.0, np.pi),          # the closed end: -pi is reported as +pi
    (np.pi / 2, np.pi / 2, np.pi),
    (0.0, -np.pi, np.pi),
    (0.0, 2 * np.pi, 0.0),
])
def test_heading_is_wrapped_to_the_half_open_interval(theta, dtheta, want):
    got = planar_motion([0.0, 0.0, theta], [0.0, 0.0, dtheta])[2]
    assert -np.pi < got <= np.pi
    np.testing.assert_allclose(got, want, atol=1e-12)


def test_motion_jacobians_against_finite_differences():
    rng = np.random.default_rng(12)
    x = rng.uniform(-4, 4, size=(40, 3))
    u = rng.uniform(-2, 2, size=(40, 3))
    F, G = planar_motion_jacobians(x, u)
    np.testing.assert_allclose(F, fd_jacobian(motion_ref, x, u, 0, 2), atol=1e-7)
    np.testing.assert_allclose(G, fd_jacobian(motion_ref, x, u, 1, 2), atol=1e-7)


def test_motion_jacobians_known_structure():
    rng = np.random.default_rng(13)
    x = rng.uniform(-4, 4, size=(10, 3))
    u = rng.uniform(-2, 2, size=(10, 3))
    F, G = planar_motion_jacobians(x, u)
    c, s = np.cos(x[:, 2]), np.sin(x[:, 2])
    # d/dtheta of R(theta) [dx1, dx2] = [-s dx1 - c dx2, c dx1 - s dx2]
    np.testing.assert_allclose(F[:, 0, 2], -s * u[:, 0] - c * u[:, 1], atol=1e-12)
    np.testing.assert_allclose(F[:, 1, 2], c * u[:, 0] - s * u[:, 1], atol=1e-12)
    eye_part = F.copy()
    eye_part[:, :2, 2] = 0.0
    np.testing.assert_array_equal(eye_part, np.broadcast_to(np.eye(3), F.shape))
    np.testing.assert_allclose(G[:, :2, :2], np.stack([np.stack([c, -s], -1),
                                                      np.stack([s, c], -1)], -2), atol=1e-12)
    np.testing.assert_array_equal(G[:, 2], np.broadcast_to([0.0, 0.0, 1.0], (10, 3)))
    np.testing.assert_array_equal(G[:, :2, 2], 0.0)


# -- range_bearing ----------------------------------------------------------------------------


@SETTINGS
@given(x=hnp.arrays(np.float64, (3,), elements=COORD),
       d=hnp.arrays(np.float64, (2,), elements=st.floats(-30, 30, allow_subnormal=False)))
def test_observation_reconstructs_the_landmark(x, d):
    if np.hypot(*d) < 1e-3:
        return
    y = x[:2] + d
    r, phi = range_bearing(x, y)
    assert -np.pi < phi <= np.pi
    np.testing.assert_allclose(r, np.hypot(*d), rtol=1e-12)
    # the landmark is at range r in the direction heading + bearing
    back = x[:2] + r * np.array([np.cos(x[2] + phi), np.sin(x[2] + phi)])
    np.testing.assert_allclose(back, y, atol=1e-9 * max(1.0, np.max(np.abs(y))))


def test_observation_against_a_direct_formula():
    rng = np.random.default_rng(21)
    x, _, y = _random_inputs(rng, 100)
    x[:, 2] = rng.uniform(-10, 10, size=100)
    got = range_bearing(x, y)
    ref = range_bearing_ref(x, y)
    np.testing.assert_allclose(got[:, 0], ref[:, 0], rtol=1e-12)
    np.testing.assert_allclose(angle_diff(got[:, 1], ref[:, 1]), 0.0, atol=1e-12)


# (offset y - x, heading, bearing): the four quadrants, the axes, and the seam behind the robot.
QUADRANTS = [
    ([3.0, 4.0], 0.0, np.arctan2(4.0, 3.0)),               # ahead-left
    ([-3.0, 4.0], 0.0, np.pi - np.arctan2(4.0, 3.0)),      # behind-left: arctan(d2/d1) < 0 here
    ([-3.0, -4.0], 0.0, -np.pi + np.arctan2(4.0, 3.0)),    # behind-right
    ([3.0, -4.0], 0.0, -np.arctan2(4.0, 3.0)),             # ahead-right
    ([0.0, 2.0], 0.0, np.pi / 2),                          # straight left: d1 == 0
    ([0.0, -2.0], 0.0, -np.pi / 2),                        # straight right
    ([-2.0, 0.0], 0.0, np.pi),                             # straight behind
    ([2.0, 0.0], np.pi / 2, -np.pi / 2),                   # robot faces +x2, landmark on +x1
    ([0.0, 2.0], np.pi / 2, 0.0),                          # straight ahead of that robot
    ([-2.0, 0.0], np.pi / 2, np.pi / 2),                   # to its left
    ([np.cos(-2.97), np.sin(-2.97)], 2.97, 2 * np.pi - 5.94),  # -2.97 - 2.97 wraps to 0.34
]


@pytest.mark.parametrize(("offset", "heading", "bearing"), QUADRANTS)
def test_bearing_in_every_quadrant(offset, heading, bearing):
    x = np.array([1.5, -2.5, heading])
    y = x[:2] + offset
    r, phi = range_bearing(x, y)
    np.testing.assert_allclose(r, np.hypot(*offset), rtol=1e-12)
    np.testing.assert_allclose(phi, bearing, atol=1e-12)
    assert -np.pi < phi <= np.pi


def test_the_printed_arctan_of_a_ratio_loses_the_quadrant():
    # eq. (1.7) as printed: arctan(d2 / d1) is off by pi wherever d1 < 0
    d = np.array([[-3.0, 4.0], [-3.0, -4.0]])
    printed = np.arctan(d[:, 1] / d[:, 0])
    got = range_bearing(np.zeros((2, 3)), d)[:, 1]
    np.testing.assert_allclose(np.abs(angle_diff(got, printed)), np.pi, atol=1e-12)


def test_bearing_behind_the_robot_with_signed_zeros_is_plus_pi():
    # the offset along the robot's left axis is -0.0, for which atan2 gives -pi
    got = range_bearing([0.0, 0.0, -0.0], [-1.0, -0.0])
    assert got[1] == np.pi
    assert np.arctan2(-0.0, -1.0) == -np.pi


def test_heading_wrapped_at_minus_pi_is_plus_pi():
    assert planar_motion([0.0, 0.0, -np.pi], [0.0, 0.0, 0.0])[2] == np.pi


def test_observation_jacobians_against_finite_differences():
    rng = np.random.default_rng(31)
    x, _, y = _random_inputs(rng, 40)
    H_x, H_y = range_bearing_jacobians(x, y)
    np.testing.assert_allclose(H_x, fd_jacobian(range_bearing_ref, x, y, 0, 1), atol=1e-7)
    np.testing.assert_allclose(H_y, fd_jacobian(range_bearing_ref, x, y, 1, 1), atol=1e-7)


def test_observation_jacobians_closed_form():
    # r = |d|: dr/dy = d / r; phi = atan2(d2, d1) - theta: dphi/dy = (-d2, d1) / r^2
    rng = np.random.default_rng(32)
    x, _, y = _random_inputs(rng, 10)
    d = y - x[:, :2]
    r = np.hypot(d[:, 0], d[:, 1])
    H_x, H_y = range_bearing_jacobians(x, y)
    want_y = np.stack([d / r[:, None], np.stack([-d[:, 1], d[:, 0]], -1) / r[:, None] ** 2], -2)
    np.testing.assert_allclose(H_y, want_y, atol=1e-12)
    np.testing.assert_allclose(H_x[..., :2], -want_y, atol=1e-12)
    np.testing.assert_array_equal(H_x[..., 2], np.broadcast_to([0.0, -1.0], (10, 2)))


def test_observation_jacobians_of_a_nearby_landmark_far_from_the_origin():
    # the offsets are formed before squaring, so large coordinates do not cancel badly
    x = np.array([1e6, -1e6, 0.3])
    y = x[:2] + [3.0, 4.0]
    H_x, H_y = range_bearing_jacobians(x, y)
    np.testing.assert_allclose(H_y, [[0.6, 0.8], [-0.16, 0.12]], rtol=1e-9)


# -- broadcasting and shapes ------------------------------------------------------------------


def test_broadcasting():
    rng = np.random.default_rng(41)
    x = rng.uniform(-1, 1, size=(5, 1, 3))
    u = rng.uniform(-1, 1, size=(4, 3))
    y = rng.uniform(2, 3, size=(4, 2))
    assert planar_motion(x, u).shape == (5, 4, 3)
    F, G = planar_motion_jacobians(x, u)
    assert F.shape == G.shape == (5, 4, 3, 3)
    assert range_bearing(x, y).shape == (5, 4, 2)
    H_x, H_y = range_bearing_jacobians(x, y)
    assert H_x.shape == (5, 4, 2, 3) and H_y.shape == (5, 4, 2, 2)
    # each item equals the unbatched call
    np.testing.assert_allclose(planar_motion(x, u)[2, 3], planar_motion(x[2, 0], u[3]))
    np.testing.assert_allclose(range_bearing(x, y)[1, 2], range_bearing(x[1, 0], y[2]))
    np.testing.assert_allclose(F[4, 1], planar_motion_jacobians(x[4, 0], u[1])[0])
    np.testing.assert_allclose(H_y[0, 3], range_bearing_jacobians(x[0, 0], y[3])[1])
    # constant entries are filled over the whole broadcast batch
    np.testing.assert_array_equal(F[..., 2, 2], 1.0)
    np.testing.assert_array_equal(H_x[..., 1, 2], -1.0)


def test_single_items_and_empty_batches():
    assert planar_motion([0, 0, 0], [1, 0, 0]).shape == (3,)
    assert planar_motion(np.zeros((0, 3)), [1.0, 0.0, 0.0]).shape == (0, 3)
    assert range_bearing(np.zeros((0, 3)), [1.0, 0.0]).shape == (0, 2)
    assert range_bearing_jacobians(np.zeros((0, 3)), [1.0, 0.0])[0].shape == (0, 2, 3)
    assert planar_motion(np.array([0, 0, 0], dtype=np.int32), [1, 0, 0]).dtype == np.float64


# -- bad input --------------------------------------------------------------------------------


@pytest.mark.parametrize("func", [planar_motion, planar_motion_jacobians])
def test_motion_bad_shapes(func):
    name = func.__name__
    with pytest.raises(ValueError, match=re.escape(
            f"{name}: argument 'x' must have shape (..., 3), got shape (2,)")):
        func([0.0, 0.0], [0.0, 0.0, 0.0])
    with pytest.raises(ValueError, match=re.escape(
            f"{name}: argument 'u' must have shape (..., 3), got shape (4, 2)")):
        func([0.0, 0.0, 0.0], np.zeros((4, 2)))
    with pytest.raises(ValueError, match=f"{name}: incompatible batch shapes: 'x' has batch "
                                         r"shape \(2,\), 'u' has batch shape \(3,\)"):
        func(np.zeros((2, 3)), np.zeros((3, 3)))
    with pytest.raises(ValueError, match=f"{name}: argument 'u' contains NaN"):
        func([0.0, 0.0, 0.0], [np.nan, 0.0, 0.0])
    with pytest.raises(TypeError, match=f"{name}: argument 'x' must hold real numbers"):
        func([0j, 0.0, 0.0], [0.0, 0.0, 0.0])


@pytest.mark.parametrize("func", [range_bearing, range_bearing_jacobians])
def test_observation_bad_shapes(func):
    name = func.__name__
    with pytest.raises(ValueError, match=re.escape(
            f"{name}: argument 'y' must have shape (..., 2), got shape (3,)")):
        func([0.0, 0.0, 0.0], [1.0, 2.0, 3.0])
    with pytest.raises(ValueError, match=re.escape(
            f"{name}: argument 'x' must have shape (..., 3), got shape (2,)")):
        func([0.0, 0.0], [1.0, 2.0])
    with pytest.raises(ValueError, match=f"{name}: incompatible batch shapes"):
        func(np.zeros((2, 3)), np.ones((3, 2)))
    with pytest.raises(ValueError, match=f"{name}: argument 'y' contains NaN or infinite"):
        func([0.0, 0.0, 0.0], [np.inf, 1.0])


@pytest.mark.parametrize("func", [range_bearing, range_bearing_jacobians])
def test_landmark_at_the_robot_is_rejected(func):
    name = func.__name__
    with pytest.raises(ValueError, match=f"{name}: argument 'y' has 1 item"
                                         r"\(s\) with the landmark at the robot's position"):
        func([1.0, 2.0, 0.7], [1.0, 2.0])
    x = np.zeros((4, 3))
    y = np.array([[1.0, 0.0], [0.0, 0.0], [0.0, 0.0], [0.0, 1.0]])
    with pytest.raises(ValueError, match=r"argument 'y' has 2 item\(s\)"):
        func(x, y)
    # also when the zero range appears only after broadcasting
    with pytest.raises(ValueError, match=r"argument 'y' has 1 item\(s\)"):
        func(np.array([[0.0, 0.0, 0.0], [5.0, 5.0, 1.0]]), [5.0, 5.0])
    # an offset whose square underflows is resolved (only an exactly zero one is refused)
    assert np.isfinite(func([0.0, 0.0, 0.0], [1e-200, 0.0])[0]).all()


def test_no_silent_nan_near_the_robot():
    z = range_bearing([0.0, 0.0, 0.0], [1e-150, 1e-150])
    H_x, H_y = range_bearing_jacobians([0.0, 0.0, 0.0], [1e-150, 1e-150])
    assert np.isfinite(z).all() and np.isfinite(H_x).all() and np.isfinite(H_y).all()


# -- the module -------------------------------------------------------------------------------


def test_docstring_examples_run():
    result = doctest.testmod(ps, optionflags=doctest.NORMALIZE_WHITESPACE)
    assert result.attempted > 0 and result.failed == 0


def test_docstrings_name_the_model_and_equations():
    assert "(1.5)" in ps.__doc__ and "body-frame" in ps.__doc__ and "atan2" in ps.__doc__
    for func in (planar_motion, planar_motion_jacobians, range_bearing, range_bearing_jacobians):
        doc = func.__doc__
        assert re.search(r"\(1\.\d\)", doc), func.__name__
        assert "shape (..., " in doc, func.__name__


def test_import_needs_numpy_only():
    code = (
        "import sys, rigidmotion.planar_slam\n"
        "print(','.join(m for m in ('sympy', 'scipy', 'matplotlib') if m in sys.modules))\n"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == ""


# -- finite inputs of any magnitude ----------------------------------------------------------

def _mp_range_bearing(x, y):
    """Range and bearing with mpmath at 200 bits, from the exact offset."""
    import mpmath

    d = [mpmath.mpf(float(y[0])) - mpmath.mpf(float(x[0])),
         mpmath.mpf(float(y[1])) - mpmath.mpf(float(x[1]))]
    r = mpmath.sqrt(d[0] ** 2 + d[1] ** 2)
    c, s = mpmath.cos(mpmath.mpf(float(x[2]))), mpmath.sin(mpmath.mpf(float(x[2])))
    return r, mpmath.atan2(-d[0] * s + d[1] * c, d[0] * c + d[1] * s), d


@pytest.mark.parametrize("x, y", [
    ([0.0, 0.0, 0.0], [1e200, 0.0]),           # the range's square overflows
    ([0.0, 0.0, 0.0], [1e-170, 0.0]),          # the range's square underflows
    ([0.0, 0.0, 0.3], [5e-324, -5e-324]),
    ([-8e307, 1.0, 1e300], [8e307, 8e307]),    # the range 2.3e308 overflows
    ([1.0, 1.0, -2.0], [1.0 + 2**-52, 1.0]),
    ([-1e308, -1e308, 0.0], [1e308, 0.0]),     # y - x overflows in the first component
])
def test_range_bearing_at_any_magnitude(backend, x, y):
    import mpmath

    with mpmath.workprec(200):
        r, phi, d = _mp_range_bearing(x, y)
        if r > np.finfo(float).max:
            with pytest.raises(ValueError, match=r"^range_bearing: argument 'y' has 1 item\(s\) "
                                                 "farther"):
                range_bearing(x, y)
        else:
            z = range_bearing(x, y)
            assert abs(mpmath.mpf(z[0]) - r) <= (4 * mpmath.mpf(2) ** -52 * r
                                                 + mpmath.mpf(2) ** -1074)
            assert abs(mpmath.mpf(z[1]) - phi) <= 8 * mpmath.mpf(2) ** -52 * mpmath.pi
        if max(abs(d[0]), abs(d[1])) / r**2 > np.finfo(float).max:
            with pytest.raises(ValueError, match=r"^range_bearing_jacobians: argument 'y'"):
                range_bearing_jacobians(x, y)
            return
        H_x, H_y = range_bearing_jacobians(x, y)
        expected = [[-d[0] / r, -d[1] / r, 0], [d[1] / r**2, -d[0] / r**2, -1]]
        for i in range(2):
            scale = 1 if i == 0 else 1 / r
            for j in range(3):
                assert abs(mpmath.mpf(H_x[i, j]) - expected[i][j]) <= (
                    8 * mpmath.mpf(2) ** -52 * scale + 8 * mpmath.mpf(2) ** -1074)
        np.testing.assert_array_equal(H_y, -H_x[:, :2])


def test_range_bearing_jacobian_overflow_is_an_error(backend):
    # 1 / r overflows below r = 5.6e-309: the entries d / r^2 are not representable
    with pytest.raises(ValueError, match=r"^range_bearing_jacobians: argument 'y' has 1 item\(s\) "
                                         "so close to the robot's position"):
        range_bearing_jacobians([0.0, 0.0, 0.0], [1e-320, 0.0])
    # but the range and bearing are
    np.testing.assert_array_equal(range_bearing([0.0, 0.0, 0.0], [1e-320, 0.0]), [1e-320, 0.0])
    # and just above the threshold the Jacobian is finite
    H_x, _ = range_bearing_jacobians([0.0, 0.0, 0.0], [1e-307, 0.0])
    assert H_x[1, 1] == pytest.approx(-1e307, rel=1e-15)


@pytest.mark.parametrize("x, u", [
    ([1e308, 0.0, 0.0], [1e308, 0.0, 0.0]),                # 2e308: overflows
    ([-1e308, 0.0, np.pi / 4], [1.5e308, -1.5e308, 0.0]),  # a partial sum overflows, 1.1e308
    ([0.0, 0.0, 1e308], [0.0, 0.0, 1e308]),                # theta + dtheta overflows
    ([0.0, 0.0, 1e20], [0.0, 0.0, 1.0]),                   # 1e20 + 1 == 1e20 in floats
    ([5e-324, 0.0, 3.0], [5e-324, 5e-324, -1e300]),
    ([1e-300, 2e-300, -7.0], [3e-300, -1e-300, 12.0]),
])
def test_planar_motion_at_any_magnitude(backend, x, u):
    import mpmath

    with mpmath.workprec(200):
        th, dth = mpmath.mpf(x[2]), mpmath.mpf(u[2])
        c, s = mpmath.cos(th), mpmath.sin(th)
        pos = [mpmath.mpf(x[0]) + mpmath.mpf(u[0]) * c - mpmath.mpf(u[1]) * s,
               mpmath.mpf(x[1]) + mpmath.mpf(u[0]) * s + mpmath.mpf(u[1]) * c]
        sin_sum = mpmath.sin(th) * mpmath.cos(dth) + mpmath.cos(th) * mpmath.sin(dth)
        cos_sum = mpmath.cos(th) * mpmath.cos(dth) - mpmath.sin(th) * mpmath.sin(dth)
        heading = mpmath.atan2(sin_sum, cos_sum)
        if max(map(abs, pos)) > np.finfo(float).max:
            with pytest.raises(ValueError, match=r"^planar_motion: the new position overflows"):
                planar_motion(x, u)
            return
        got = planar_motion(x, u)
        scale = max(abs(mpmath.mpf(v)) for v in (x[0], x[1], u[0], u[1]))
        for k in range(2):
            assert abs(mpmath.mpf(got[k]) - pos[k]) <= (8 * mpmath.mpf(2) ** -52 * scale
                                                        + 8 * mpmath.mpf(2) ** -1074)
        diff = mpmath.mpf(got[2]) - heading
        diff = abs(mpmath.atan2(mpmath.sin(diff), mpmath.cos(diff)))
        assert diff <= 8 * mpmath.mpf(2) ** -52 * mpmath.pi


def test_planar_motion_jacobian_overflow_is_an_error(backend):
    with pytest.raises(ValueError, match=r"^planar_motion_jacobians: the Jacobian F overflows"):
        planar_motion_jacobians([0.0, 0.0, np.pi / 4], [1.5e308, 1.5e308, 0.0])
    with pytest.raises(ValueError, match=r"^planar_motion_jacobians: the Jacobian F overflows"):
        planar_motion_jacobians([0.0, 0.0, np.pi / 4], [1.5e308, -1.5e308, 0.0])
    F, G = planar_motion_jacobians([0.0, 0.0, np.pi / 4], [1.2e308, -1.2e308, 0.0])
    assert np.isfinite(F).all()
    assert F[0, 2] == pytest.approx(0.0, abs=1e294)
    assert F[1, 2] == pytest.approx(1.2e308 * 2**0.5, rel=1e-15)   # 1.697e308
    np.testing.assert_allclose(G[:2, :2], [[2**-0.5, -(2**-0.5)], [2**-0.5, 2**-0.5]],
                               rtol=1e-15)
