"""The Jacobians of SO(3) (book/lie_so3.ipynb) against references that do not use the kernels.

References: central differences of the group operations (the package's exponential and
logarithm, whose own tests are elsewhere), a 50-digit mpmath evaluation of the series
``J_l = sum (phi^)^n / (n + 1)!`` and of its inverse matrix (none of the closed forms),
pytransform3d's ``left_jacobian_SO3`` and ``left_jacobian_SO3_inv``, and the axis form written
out here in numpy.
"""

from __future__ import annotations

import functools

import mpmath
import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st
from hypothesis.extra.numpy import arrays

from rigidmotion import (
    rotation_matrix_from_rotvec,
    rotvec_from_rotation_matrix,
    so3_left_jacobian,
    so3_left_jacobian_inv,
    so3_right_jacobian,
    so3_right_jacobian_inv,
)

RNG_SEED = 20261217
FUNCS = {"so3_left_jacobian": so3_left_jacobian, "so3_right_jacobian": so3_right_jacobian,
         "so3_left_jacobian_inv": so3_left_jacobian_inv,
         "so3_right_jacobian_inv": so3_right_jacobian_inv}
HARD_ANGLES = (0.0, 1e-12, 1e-8, 1e-4, 0.1, 1.0, np.pi - 1e-8, np.pi)


def _hat(w):
    w = np.asarray(w, dtype=float)
    out = np.zeros(w.shape[:-1] + (3, 3))
    out[..., 0, 1], out[..., 0, 2], out[..., 1, 2] = -w[..., 2], w[..., 1], -w[..., 0]
    return out - np.swapaxes(out, -1, -2)


def _unit_axes(n, rng):
    axes = rng.normal(size=(n, 3))
    return axes / np.linalg.norm(axes, axis=-1, keepdims=True)


@functools.cache
def _mp_left(p, inverse):
    """J_l(p) (or its inverse) to 50 digits, from the series sum (p^)^n / (n+1)!."""
    with mpmath.workdps(50):
        p = [mpmath.mpf(v) for v in p]
        P = mpmath.matrix([[0, -p[2], p[1]], [p[2], 0, -p[0]], [-p[1], p[0], 0]])
        term, total = mpmath.eye(3), mpmath.eye(3)
        for n in range(1, 90):
            term = term * P / (n + 1)
            total += term
        return np.array((total**-1 if inverse else total).tolist(), dtype=float)


def _reference(name, phi):
    """The 50-digit reference of the public function ``name`` at each row of ``phi``."""
    inverse = name.endswith("_inv")
    right = "right" in name
    refs = [_mp_left(tuple(float(v) for v in p), inverse) for p in phi]
    refs = np.array(refs)
    return np.swapaxes(refs, -1, -2) if right else refs


def _axis_form(phi, inverse):
    """The left Jacobian (or inverse) in the axis form, numpy, theta > 0 (written here)."""
    theta = np.linalg.norm(phi)
    U = _hat(phi / theta)
    if inverse:
        return np.eye(3) - theta / 2 * U + (1 - theta / 2 / np.tan(theta / 2)) * U @ U
    return np.eye(3) + (1 - np.cos(theta)) / theta * U + (1 - np.sin(theta) / theta) * U @ U


def _hard_rotvecs():
    axes = np.concatenate([np.eye(3), [[1, 1, 1], [-1, 2, 0.5], [0.3, -0.1, 2.0]]])
    axes = axes / np.linalg.norm(axes, axis=-1, keepdims=True)
    return np.array([a * t for a in axes for t in HARD_ANGLES])


# -- accuracy ------------------------------------------------------------------------------------

@pytest.mark.parametrize("name", sorted(FUNCS))
def test_within_4e_15_of_a_50_digit_reference_at_the_hard_angles(name):
    phi = _hard_rotvecs()
    err = np.abs(FUNCS[name](phi) - _reference(name, phi)).max()
    assert err < 4e-15, f"{name}: largest entry error {err:.3g}"


@pytest.mark.parametrize("name", sorted(FUNCS))
def test_within_4e_15_of_the_reference_on_both_sides_of_every_switch(name):
    # the switches lie somewhere in 0.01 .. 1; a dense grid crosses each of them
    rng = np.random.default_rng(RNG_SEED)
    angles = np.geomspace(1e-3, 1.0, 61)
    phi = _unit_axes(61, rng) * angles[:, None]
    err = np.abs(FUNCS[name](phi) - _reference(name, phi)).max()
    assert err < 4e-15, f"{name}: largest entry error {err:.3g}"


@pytest.mark.parametrize("name", sorted(FUNCS))
def test_random_angles_up_to_pi_against_the_reference(name):
    rng = np.random.default_rng(RNG_SEED + 1)
    phi = _unit_axes(50, rng) * rng.uniform(0, np.pi, size=(50, 1))
    err = np.abs(FUNCS[name](phi) - _reference(name, phi)).max()
    assert err < 4e-15, f"{name}: largest entry error {err:.3g}"


def test_pytransform3d_agrees_and_uses_the_same_left_convention():
    import pytransform3d.rotations as pr

    rng = np.random.default_rng(RNG_SEED + 2)
    phi = np.concatenate([_unit_axes(30, rng) * rng.uniform(0.01, 3.0, size=(30, 1)),
                          _hard_rotvecs()[1:]])
    for p in phi:
        np.testing.assert_allclose(so3_left_jacobian(p), pr.left_jacobian_SO3(p), atol=1e-12)
        np.testing.assert_allclose(so3_right_jacobian(p), pr.left_jacobian_SO3(-p), atol=1e-12)
        if np.linalg.norm(p) > 1e-6:   # pytransform3d's inverse cancels below that
            np.testing.assert_allclose(so3_left_jacobian_inv(p), pr.left_jacobian_SO3_inv(p),
                                       atol=1e-10)
            np.testing.assert_allclose(so3_right_jacobian_inv(p),
                                       pr.left_jacobian_SO3_inv(-p), atol=1e-10)


def test_the_axis_form_written_in_numpy():
    rng = np.random.default_rng(RNG_SEED + 3)
    for p in _unit_axes(20, rng) * rng.uniform(0.7, 6.0, size=(20, 1)):
        np.testing.assert_allclose(so3_left_jacobian(p), _axis_form(p, False), atol=1e-13)
        np.testing.assert_allclose(so3_left_jacobian_inv(p), _axis_form(p, True), atol=1e-12)


# -- the defining properties, by finite differences of the group operations ---------------------

def _jacobian_by_differences(p, side, eps=1e-6):
    exp, log = rotation_matrix_from_rotvec, rotvec_from_rotation_matrix
    R = exp(p)
    cols = []
    for d in np.eye(3) * eps:
        if side == "left":   # exp((p + d)^) = exp((J_l d)^) exp(p^)
            cols.append((log(exp(p + d) @ R.T) - log(exp(p - d) @ R.T)) / (2 * eps))
        else:                # exp((p + d)^) = exp(p^) exp((J_r d)^)
            cols.append((log(R.T @ exp(p + d)) - log(R.T @ exp(p - d))) / (2 * eps))
    return np.stack(cols, axis=-1)


def _bch_by_differences(p, side, eps=1e-6):
    """d/d delta of log(exp(delta^) exp(p^)) (left) or log(exp(p^) exp(delta^)) at 0."""
    exp, log = rotation_matrix_from_rotvec, rotvec_from_rotation_matrix
    R = exp(p)
    cols = []
    for d in np.eye(3) * eps:
        if side == "left":
            cols.append((log(exp(d) @ R) - log(exp(-d) @ R)) / (2 * eps))
        else:
            cols.append((log(R @ exp(d)) - log(R @ exp(-d))) / (2 * eps))
    return np.stack(cols, axis=-1)


def _difference_points():
    rng = np.random.default_rng(RNG_SEED + 4)
    axes = _unit_axes(12, rng)
    random = axes[:6] * rng.uniform(0.05, 3.0, size=(6, 1))
    near = np.array([a * t for a in axes[6:] for t in (0.0, 1e-12, 1e-8, 0.3, 2.0)])
    return np.concatenate([random, near])


@pytest.mark.parametrize("side", ["left", "right"])
def test_jacobians_are_the_derivatives_of_the_group_operations(side):
    func = so3_left_jacobian if side == "left" else so3_right_jacobian
    for p in _difference_points():
        np.testing.assert_allclose(func(p), _jacobian_by_differences(p, side), atol=1e-8,
                                   err_msg=f"{side} at {p}")


@pytest.mark.parametrize("side", ["left", "right"])
def test_jacobians_near_pi_by_differences(side):
    # at pi the logarithm of the perturbed product may flip its sign: the difference is taken
    # between two products whose angles are both below pi (a step towards zero)
    func = so3_left_jacobian if side == "left" else so3_right_jacobian
    rng = np.random.default_rng(RNG_SEED + 5)
    for axis in _unit_axes(4, rng):
        for t in (np.pi - 1e-8, np.pi):
            p = axis * t
            np.testing.assert_allclose(func(p), _jacobian_by_differences(p, side), atol=1e-7)


@pytest.mark.parametrize("side", ["left", "right"])
def test_inverse_jacobians_are_the_first_order_bch(side):
    func = so3_left_jacobian_inv if side == "left" else so3_right_jacobian_inv
    for p in _difference_points():
        np.testing.assert_allclose(func(p), _bch_by_differences(p, side), atol=1e-8,
                                   err_msg=f"{side} at {p}")


@given(arrays(np.float64, (3,), elements=st.floats(-2.0, 2.0)))
def test_the_inverses_are_inverses(p):
    eye = np.eye(3)
    np.testing.assert_allclose(so3_left_jacobian_inv(p) @ so3_left_jacobian(p), eye,
                               atol=1e-13)
    np.testing.assert_allclose(so3_right_jacobian(p) @ so3_right_jacobian_inv(p), eye,
                               atol=1e-13)
    np.testing.assert_array_equal(so3_right_jacobian(p), so3_left_jacobian(-p))


def test_near_a_pole_the_inverse_is_finite_and_still_an_inverse():
    # J_l is singular at 2 pi; just below it the inverse is large but right
    axis = np.array([0.6, 0.0, 0.8])
    for t in (2 * np.pi - 1e-3, 2 * np.pi - 1e-6, 2 * np.pi, 4 * np.pi + 1e-4):
        J_inv = so3_left_jacobian_inv(axis * t)
        assert np.isfinite(J_inv).all()
        assert np.abs(J_inv).max() > 10.0
    p = axis * (2 * np.pi - 1e-3)
    np.testing.assert_allclose(so3_left_jacobian_inv(p) @ so3_left_jacobian(p), np.eye(3),
                               atol=1e-9)


# -- batching, out=, the careful path, bad input ----------------------------------------------

@pytest.mark.parametrize("name", sorted(FUNCS))
def test_batches_of_any_shape_give_the_items_results(name):
    func = FUNCS[name]
    rng = np.random.default_rng(RNG_SEED + 6)
    phi = rng.normal(size=(4, 2, 3))
    got = func(phi)
    assert got.shape == (4, 2, 3, 3)
    for idx in np.ndindex(4, 2):
        np.testing.assert_array_equal(got[idx], func(phi[idx]))
    assert func(np.zeros((0, 3))).shape == (0, 3, 3)
    assert func([0.1, 0.2, 0.3]).shape == (3, 3)


@pytest.mark.parametrize("name", sorted(FUNCS))
def test_out_is_written_returned_and_may_alias_the_input(name):
    func = FUNCS[name]
    rng = np.random.default_rng(RNG_SEED + 7)
    phi = rng.normal(size=(7, 3))
    expected = func(phi)
    out = np.empty((7, 3, 3))
    assert func(phi, out=out) is out
    np.testing.assert_array_equal(out, expected)
    buf = np.empty((7, 3, 3))
    view = buf[:, 0, :]          # the input lives in the output's memory
    view[...] = phi
    assert func(view, out=buf) is buf
    np.testing.assert_array_equal(buf, expected)
    with pytest.raises(ValueError, match=f"{name}: argument 'out' must have shape"):
        func(phi, out=np.empty((7, 3)))


@pytest.mark.parametrize("name", sorted(FUNCS))
def test_bad_input_raises_naming_the_function_and_the_argument(name):
    func = FUNCS[name]
    with pytest.raises(ValueError, match=f"{name}: .*'phi'"):
        func([1.0, 2.0])
    with pytest.raises(ValueError, match=f"{name}: argument 'phi' contains NaN or infinite"):
        func([[0.1, 0.2, 0.3], [np.nan, 0.0, 0.0]])
    with pytest.raises(ValueError, match=f"{name}: argument 'phi' contains NaN or infinite"):
        func([np.inf, 0.0, 0.0])


def test_beyond_the_guard_the_axis_form_is_used():
    u = np.array([0.6, -0.8, 0.0])
    phi = np.array([u * 1e200, u * 1e-3])   # one item past the guard refuses the batch
    J = so3_left_jacobian(phi)
    np.testing.assert_allclose(J[0], np.outer(u, u), atol=1e-15)
    np.testing.assert_array_equal(J[1], so3_left_jacobian(phi[1]))
    np.testing.assert_allclose(so3_right_jacobian(phi)[0], np.outer(u, u), atol=1e-15)
    J_inv = so3_left_jacobian_inv(phi)
    np.testing.assert_allclose((J_inv[0] - J_inv[0].T) / 2, -_hat(phi[0]) / 2, rtol=1e-15)
    np.testing.assert_allclose(J_inv[0] @ u, u, atol=1e-15 * 1e200)
    np.testing.assert_array_equal(J_inv[1], so3_left_jacobian_inv(phi[1]))
    # a norm that overflows: J_l stays bounded, the inverse overflows and says so
    top = np.array([1.7e308, 1.7e308, 0.0])
    w = np.array([1.0, 1.0, 0.0]) / np.sqrt(2)
    np.testing.assert_allclose(so3_left_jacobian(top), np.outer(w, w), atol=1e-15)
    with pytest.raises(ValueError, match="so3_left_jacobian_inv: argument 'phi' has 1 item"):
        so3_left_jacobian_inv(top)


# -- the mutation battery ------------------------------------------------------------------------

def _battery_points():
    rng = np.random.default_rng(RNG_SEED + 8)
    angles = np.array([0.0, 1e-4, 0.01, 0.05, 0.07, 0.08, 0.1, 0.3, 0.45, 0.49, 0.52, 0.56,
                       0.6, 0.8, 1.5, 3.0])
    return _unit_axes(len(angles), rng) * angles[:, None]


@functools.lru_cache(maxsize=1)
def _battery_references():
    phi = _battery_points()
    return {name: _reference(name, phi) for name in FUNCS}


def mutation_battery():
    """Every public function against the 50-digit series reference, on both sides of every
    switch point (angles from 0 to 3); raises AssertionError on a mismatch.

    Used by tests/test_mutation.py, which flips the sign of each assignment of the generated
    kernels in turn; the references are computed once.
    """
    phi = _battery_points()
    for name, ref in _battery_references().items():
        got = FUNCS[name](phi)
        err = np.abs(got - ref).max()
        assert err < 1e-14, f"{name}: largest entry error {err:.3g}"


def test_mutation_battery_passes():
    mutation_battery()
