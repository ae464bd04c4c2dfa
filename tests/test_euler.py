"""Tests of rigidmotion.euler against independent references.

References: the rotation of a vector about a unit axis written out from first principles
(``_active``, the Rodrigues formula), and scipy's ``Rotation``.

How our sequences relate to scipy's (stated here, and checked piece by piece below):

1. scipy's matrices are *active*: ``Rotation.from_euler("X", a).as_matrix()`` is the matrix
   ``R_x(a)`` that turns a vector right-handedly by ``a`` about x
   (``test_scipy_single_axis_is_active``).
2. The passive matrix of the same turn of a frame is its transpose, ``C_x(a) = R_x(a)^T``
   (notes eq. 2.34): the rows of ``C_ba`` are the turned axes in frame-a coordinates, that is
   the columns of ``R_x(a)`` (``test_elementary_rows_are_the_turned_axes``).
3. For an uppercase (intrinsic) sequence ``"IJK"`` scipy composes the elementary rotations
   on the right, ``R = R_I(a1) R_J(a2) R_K(a3)``: each later turn is about an axis of the
   already turned frame (``test_scipy_intrinsic_composes_on_the_right``).
4. Hence ``R^T = R_K(a3)^T R_J(a2)^T R_I(a1)^T = C_K(a3) C_J(a2) C_I(a1)``, which is
   ``dcm_from_euler([a1, a2, a3], "ijk")`` by definition (moving axes, first turn rightmost).
   So ``dcm_from_euler(angles, seq) == Rotation.from_euler(seq.upper(), angles).as_matrix().T``
   and ``euler_from_dcm(C, seq)`` agrees with ``Rotation.from_matrix(C.T).as_euler(seq.upper())``
   modulo 2 pi, including the choice at gimbal lock (scipy also sets the third angle to 0).
"""

from __future__ import annotations

import warnings

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from rigidmotion.euler import (
    GIMBAL_LOCK_TOL,
    GimbalLockWarning,
    dcm_from_euler,
    dcm_x,
    dcm_y,
    dcm_z,
    euler_from_dcm,
)

PROPER = ["zxz", "xyx", "yzy", "zyz", "xzx", "yxy"]
TAIT_BRYAN = ["xyz", "yzx", "zxy", "xzy", "zyx", "yxz"]
SEQUENCES = PROPER + TAIT_BRYAN
AXIS = {"x": 0, "y": 1, "z": 2}
ELEMENTARY = {"x": dcm_x, "y": dcm_y, "z": dcm_z}


def _singular(seq):
    return [0.0, np.pi] if seq[0] == seq[2] else [np.pi / 2, -np.pi / 2]


def _wrap(a):
    """Angle difference folded into (-pi, pi]."""
    return np.angle(np.exp(1j * np.asarray(a)))


def _active(axis_index, angle):
    """R: right-handed turn of a vector by ``angle`` about a coordinate axis (Rodrigues)."""
    angle = np.asarray(angle, dtype=float)
    n = np.eye(3)[axis_index]
    n_cross = np.array([[0.0, -n[2], n[1]], [n[2], 0.0, -n[0]], [-n[1], n[0], 0.0]])
    c, s = np.cos(angle)[..., None, None], np.sin(angle)[..., None, None]
    return c * np.eye(3) + (1 - c) * np.outer(n, n) + s * n_cross


def _passive_sequence(angles, seq):
    """C_ba = C_k(a3) C_j(a2) C_i(a1) with C = R^T, from the direct formula."""
    angles = np.asarray(angles, dtype=float)
    C = np.eye(3)
    for name, a in zip(seq, np.moveaxis(angles, -1, 0), strict=True):
        C = np.swapaxes(_active(AXIS[name], a), -1, -2) @ C
    return C


def _lock_combination(a1, a3, seq, middle):
    """The first angle at gimbal lock with the third set to 0: a1 + s a3.

    At the singular middle angle the third rotation axis n3 (axis k of frame 2, in frame-a
    coordinates: row k of C_2a) lies along the first, n1 = e_i, and turns about one line add:
    s = n1 . n3 = +-1.
    """
    i, j, k = (AXIS[c] for c in seq)
    C_2a = np.swapaxes(_active(j, middle), -1, -2) @ np.swapaxes(_active(i, a1), -1, -2)
    s = np.round(C_2a[..., k, i])
    assert np.all(np.abs(s) == 1.0)
    return _wrap(a1 + s * a3)


def _random_angles(seq, n, rng):
    lo, hi = (0.0, np.pi) if seq[0] == seq[2] else (-np.pi / 2, np.pi / 2)
    return np.stack([rng.uniform(-np.pi, np.pi, n), rng.uniform(lo, hi, n),
                     rng.uniform(-np.pi, np.pi, n)], axis=-1)


def _assert_in_ranges(angles, seq):
    assert np.all(angles[..., 0] > -np.pi) and np.all(angles[..., 0] <= np.pi)
    assert np.all(angles[..., 2] > -np.pi) and np.all(angles[..., 2] <= np.pi)
    if seq[0] == seq[2]:
        assert np.all(angles[..., 1] >= 0.0) and np.all(angles[..., 1] <= np.pi)
    else:
        assert np.all(np.abs(angles[..., 1]) <= np.pi / 2)


# -- the relation to scipy, piece by piece -----------------------------------------------------

def test_scipy_single_axis_is_active():
    a = np.random.default_rng(1).uniform(-4, 4, 7)
    for name, n in AXIS.items():
        np.testing.assert_allclose(Rotation.from_euler(name.upper(), a[:, None]).as_matrix(),
                                   _active(n, a), atol=1e-15)


def test_elementary_rows_are_the_turned_axes():
    # (C_ba)_mn = e_b,m . e_a,n: row m is the turned axis m, i.e. R e_m, written in frame a.
    a = np.random.default_rng(2).uniform(-4, 4, (5, 4))
    for name, n in AXIS.items():
        R = _active(n, a)
        turned_axes = np.stack([R[..., :, m] for m in range(3)], axis=-2)
        np.testing.assert_allclose(ELEMENTARY[name](a), turned_axes, atol=1e-15)
        assert ELEMENTARY[name](a).shape == (5, 4, 3, 3)


def test_scipy_intrinsic_composes_on_the_right():
    a = np.random.default_rng(3).uniform(-4, 4, (6, 3))
    for seq in SEQUENCES:
        i, j, k = (AXIS[c] for c in seq)
        expected = _active(i, a[:, 0]) @ _active(j, a[:, 1]) @ _active(k, a[:, 2])
        np.testing.assert_allclose(Rotation.from_euler(seq.upper(), a).as_matrix(), expected,
                                   atol=1e-14)


def test_elementary_known_values():
    c, s = np.cos(0.3), np.sin(0.3)
    np.testing.assert_allclose(dcm_x(0.3), [[1, 0, 0], [0, c, s], [0, -s, c]], atol=1e-16)
    # (2.21) corrected: the (3, 3) entry of C_y is cos, not sin as printed in the notes
    np.testing.assert_allclose(dcm_y(0.3), [[c, 0, -s], [0, 1, 0], [s, 0, c]], atol=1e-16)
    np.testing.assert_allclose(dcm_z(0.3), [[c, s, 0], [-s, c, 0], [0, 0, 1]], atol=1e-16)
    assert dcm_x(0.0).shape == (3, 3)
    np.testing.assert_array_equal(dcm_z(0.0), np.eye(3))


# -- dcm_from_euler ---------------------------------------------------------------------------

@pytest.mark.parametrize("seq", SEQUENCES)
def test_dcm_from_euler_is_the_product_of_elementary_matrices(seq):
    a = np.random.default_rng(4).uniform(-4, 4, (3, 5, 3))
    got = dcm_from_euler(a, seq)
    assert got.shape == (3, 5, 3, 3)
    np.testing.assert_allclose(got, _passive_sequence(a, seq), atol=1e-14)
    f1, f2, f3 = (ELEMENTARY[c] for c in seq)
    np.testing.assert_allclose(got, f3(a[..., 2]) @ f2(a[..., 1]) @ f1(a[..., 0]), atol=1e-14)


@pytest.mark.parametrize("seq", SEQUENCES)
def test_dcm_from_euler_agrees_with_scipy(seq):
    a = np.random.default_rng(5).uniform(-4, 4, (50, 3))
    expected = np.swapaxes(Rotation.from_euler(seq.upper(), a).as_matrix(), -1, -2)
    np.testing.assert_allclose(dcm_from_euler(a, seq), expected, rtol=0, atol=2e-15)


def test_notes_sequences():
    psi, theta, phi = 0.4, 1.1, -2.0
    # (2.22): C_z(phi) C_x(theta) C_z(psi)
    np.testing.assert_allclose(dcm_from_euler([psi, theta, phi], "zxz"),
                               dcm_z(phi) @ dcm_x(theta) @ dcm_z(psi), atol=1e-15)
    # (2.24) with its (3, 1) entry corrected: C_y(theta) C_x(phi) C_z(psi)
    C = dcm_from_euler([psi, phi, theta], "zxy")
    expected_31 = np.sin(theta) * np.cos(psi) + np.sin(phi) * np.cos(theta) * np.sin(psi)
    np.testing.assert_allclose(C[2, 0], expected_31, atol=1e-15)
    np.testing.assert_allclose(C[1, 2], np.sin(phi), atol=1e-15)   # (2.25) corrected: asin C23


# -- euler_from_dcm ---------------------------------------------------------------------------

@pytest.mark.parametrize("seq", SEQUENCES)
def test_round_trip(seq):
    rng = np.random.default_rng(6)
    a = _random_angles(seq, 400, rng).reshape(20, 20, 3)
    C = dcm_from_euler(a, seq)
    back = euler_from_dcm(C, seq)
    assert back.shape == (20, 20, 3)
    _assert_in_ranges(back, seq)
    np.testing.assert_allclose(dcm_from_euler(back, seq), C, atol=1e-14)
    np.testing.assert_allclose(_wrap(back - a), 0.0, atol=1e-13)


@pytest.mark.parametrize("seq", SEQUENCES)
def test_euler_from_dcm_agrees_with_scipy(seq):
    R = Rotation.random(300, random_state=8)
    ours = euler_from_dcm(np.swapaxes(R.as_matrix(), -1, -2), seq)
    theirs = R.as_euler(seq.upper())
    np.testing.assert_allclose(_wrap(ours - theirs), 0.0, atol=1e-14)
    np.testing.assert_allclose(ours[..., 1], theirs[..., 1], atol=1e-14)
    _assert_in_ranges(ours, seq)


@pytest.mark.parametrize("seq", SEQUENCES)
def test_every_quadrant(seq):
    # outer angles in all four quadrants, and the middle angle over its whole range
    outer = np.deg2rad([-170.0, -100.0, -30.0, 20.0, 95.0, 160.0])
    middle = np.deg2rad([5.0, 60.0, 120.0, 175.0] if seq[0] == seq[2] else
                        [-85.0, -40.0, 10.0, 80.0])
    a = np.stack(np.meshgrid(outer, middle, outer, indexing="ij"), axis=-1).reshape(-1, 3)
    back = euler_from_dcm(_passive_sequence(a, seq), seq)
    np.testing.assert_allclose(back, a, atol=1e-12)


@pytest.mark.parametrize("seq", SEQUENCES)
def test_identity(seq):
    if seq[0] == seq[2]:   # the identity has middle angle 0: gimbal lock for proper sequences
        with pytest.warns(GimbalLockWarning, match="gimbal lock in 1 item"):
            back = euler_from_dcm(np.eye(3), seq)
    else:
        back = euler_from_dcm(np.eye(3), seq)
    np.testing.assert_allclose(back, [0.0, 0.0, 0.0], atol=1e-15)


@pytest.mark.parametrize("seq", SEQUENCES)
@pytest.mark.parametrize("axis", "xyz")
def test_half_turn_about_each_axis(seq, axis):
    C = ELEMENTARY[axis](np.pi)
    back = euler_from_dcm(C, seq, warn=False)
    _assert_in_ranges(back, seq)
    np.testing.assert_allclose(dcm_from_euler(back, seq), C, atol=1e-15)
    theirs = Rotation.from_matrix(C.T).as_euler(seq.upper(), suppress_warnings=True)
    np.testing.assert_allclose(_wrap(back - theirs), 0.0, atol=1e-14)


def test_minus_pi_is_folded_onto_pi():
    # An exact half turn about x read as xyz: arctan2(-0.0, -1.0) = -pi inside the kernel.
    C = np.diag([1.0, -1.0, -1.0])
    back = euler_from_dcm(C, "xyz")
    assert back[0] == np.pi and back[1] == 0.0 and back[2] == 0.0


@pytest.mark.parametrize("seq", SEQUENCES)
def test_gimbal_lock(seq):
    rng = np.random.default_rng(9)
    for middle in _singular(seq):
        a1, a3 = rng.uniform(-np.pi, np.pi, (2, 5))
        a = np.stack([a1, np.full(5, middle), a3], axis=-1)
        C = _passive_sequence(a, seq)
        with pytest.warns(GimbalLockWarning, match=f"gimbal lock in 5 item.*'{seq}'"):
            back = euler_from_dcm(C, seq)
        np.testing.assert_array_equal(back[:, 2], 0.0)
        np.testing.assert_allclose(_wrap(back[:, 1] - middle), 0.0, atol=1e-15)
        np.testing.assert_allclose(_wrap(back[:, 0] - _lock_combination(a1, a3, seq, middle)),
                                   0.0, atol=1e-14)
        # the returned angles rebuild the same matrix
        np.testing.assert_allclose(dcm_from_euler(back, seq), C, atol=1e-14)
        # scipy's choice is the same (third angle 0, free rotation in the first)
        theirs = Rotation.from_matrix(np.swapaxes(C, -1, -2)).as_euler(
            seq.upper(), suppress_warnings=True)
        np.testing.assert_allclose(_wrap(back - theirs), 0.0, atol=1e-14)
        _assert_in_ranges(back, seq)


def test_gimbal_lock_warning_can_be_silenced():
    C = dcm_from_euler([0.3, np.pi / 2, 0.5], "zxy")
    assert issubclass(GimbalLockWarning, UserWarning)
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        euler_from_dcm(C, "zxy", warn=False)
    assert caught == []
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", GimbalLockWarning)   # beats pytest's "error" filter
        back = euler_from_dcm(C, "zxy")
    np.testing.assert_allclose(back, [0.8, np.pi / 2, 0.0], atol=1e-15)


def test_gimbal_lock_tolerance_and_mixed_batch():
    seq = "zyx"
    a = np.array([[0.3, np.pi / 2 - 0.5 * GIMBAL_LOCK_TOL, 0.5],    # within the tolerance
                  [0.3, np.pi / 2 - 20 * GIMBAL_LOCK_TOL, 0.5],     # outside it: regular
                  [0.3, 0.2, 0.5]])
    C = dcm_from_euler(a, seq)
    with pytest.warns(GimbalLockWarning, match="gimbal lock in 1 item") as record:
        back = euler_from_dcm(C, seq)
    assert len(record) == 1
    assert back[0, 2] == 0.0
    np.testing.assert_allclose(back[0, 1], a[0, 1], atol=1e-14)
    # near (not at) the singularity the rebuilt matrix is off by about the distance to it
    np.testing.assert_allclose(dcm_from_euler(back[0], seq), C[0], atol=2 * GIMBAL_LOCK_TOL)
    np.testing.assert_allclose(back[1:], a[1:], atol=1e-8)


# -- bad input --------------------------------------------------------------------------------

@pytest.mark.parametrize("seq", ["ZXY", "zxx", "xxy", "abc", "zx", "zxyz", "", 3, None])
def test_bad_sequence(seq):
    with pytest.raises(ValueError, match=r"argument 'seq' must be one of 'zxz', 'xyx'.*'yxz'"):
        dcm_from_euler([0.1, 0.2, 0.3], seq)
    with pytest.raises(ValueError, match=r"argument 'seq' must be one of 'zxz'"):
        euler_from_dcm(np.eye(3), seq)


def test_uppercase_hint():
    with pytest.raises(ValueError, match=r"scipy's intrinsic 'ZXY' is 'zxy'"):
        dcm_from_euler([0.1, 0.2, 0.3], "ZXY")


def test_bad_shapes():
    with pytest.raises(ValueError, match=r"dcm_from_euler: argument 'angles' must have shape "
                                         r"\(\.\.\., 3\), got shape \(2,\)"):
        dcm_from_euler([0.1, 0.2], "zxy")
    with pytest.raises(ValueError, match=r"euler_from_dcm: argument 'C' must have shape "
                                         r"\(\.\.\., 3, 3\), got shape \(3,\)"):
        euler_from_dcm([1.0, 0.0, 0.0], "zxy")
    with pytest.raises(ValueError, match=r"euler_from_dcm: argument 'C' must have shape "
                                         r"\(\.\.\., 3, 3\), got shape \(4, 3, 2\)"):
        euler_from_dcm(np.zeros((4, 3, 2)), "zxy")


def test_nan_and_inf():
    with pytest.raises(ValueError, match="dcm_x: argument 'angle' contains NaN"):
        dcm_x([0.1, np.nan])
    with pytest.raises(ValueError, match="dcm_from_euler: argument 'angles' contains NaN"):
        dcm_from_euler([0.1, np.inf, 0.3], "xyz")
    C = np.eye(3)
    C[1, 1] = np.nan
    with pytest.raises(ValueError, match="euler_from_dcm: argument 'C' contains NaN"):
        euler_from_dcm(C, "xyz")


def test_not_a_rotation_matrix():
    C = dcm_from_euler(np.random.default_rng(10).uniform(-3, 3, (4, 3)), "xyz")
    C[2] *= 1.01                       # not orthonormal
    C[3] = -C[3]                       # orthogonal, det -1
    with pytest.raises(ValueError, match=r"euler_from_dcm: argument 'C' must be a rotation matrix "
                                         r"\(orthonormal within atol=1e-06, determinant > 0\); "
                                         r"2 item\(s\) are not"):
        euler_from_dcm(C, "xyz")


def test_non_real_input_and_bad_warn():
    with pytest.raises(TypeError, match="must hold real numbers"):
        dcm_y("0.3")
    with pytest.raises(TypeError, match="argument 'warn' must be a bool"):
        euler_from_dcm(np.eye(3), "xyz", warn="no")


# -- mutation battery -------------------------------------------------------------------------

def mutation_battery():
    """Fast checks of every public function of rigidmotion.euler against scipy and direct
    formulas; raises AssertionError on any mismatch. Covers every output of every kernel:
    the three elementary matrices, the twelve products, and for each sequence both branches
    of the extraction (regular and gimbal lock), on random batches."""
    rng = np.random.default_rng(20261214)
    a = rng.uniform(-3.0, 3.0, 8)
    for name, n in AXIS.items():
        np.testing.assert_allclose(ELEMENTARY[name](a), np.swapaxes(_active(n, a), -1, -2),
                                   atol=1e-12)
    R = Rotation.random(8, random_state=11)
    for seq in SEQUENCES:
        angles = _random_angles(seq, 8, rng)
        expected = np.swapaxes(Rotation.from_euler(seq.upper(), angles).as_matrix(), -1, -2)
        np.testing.assert_allclose(dcm_from_euler(angles, seq), expected, atol=1e-12)
        # regular branch
        ours = euler_from_dcm(np.swapaxes(R.as_matrix(), -1, -2), seq, warn=False)
        np.testing.assert_allclose(_wrap(ours - R.as_euler(seq.upper())), 0.0, atol=1e-9)
        # gimbal-lock branch, both singular values
        for middle in _singular(seq):
            a1, a3 = rng.uniform(-np.pi, np.pi, (2, 4))
            locked = np.stack([a1, np.full(4, middle), a3], axis=-1)
            C = np.swapaxes(Rotation.from_euler(seq.upper(), locked).as_matrix(), -1, -2)
            got = euler_from_dcm(C, seq, warn=False)
            np.testing.assert_allclose(_wrap(got[:, 0] - _lock_combination(a1, a3, seq, middle)),
                                       0.0, atol=1e-9)
            np.testing.assert_allclose(_wrap(got[:, 1] - middle), 0.0, atol=1e-9)
            np.testing.assert_array_equal(got[:, 2], 0.0)
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        euler_from_dcm(np.eye(3), "zxz")
    assert [w.category for w in caught] == [GimbalLockWarning]


def test_mutation_battery_passes():
    mutation_battery()


# -- extreme angles and scaled matrices, on both backends -----------------------------------

def _reduced(angles):
    """Float angles reduced mod 2 pi in 700-digit arithmetic (exact for any float64)."""
    import mpmath

    with mpmath.workdps(700):
        return np.array([float(mpmath.fmod(mpmath.mpf(float(a)), 2 * mpmath.pi))
                         for a in angles])


@pytest.mark.parametrize("seq", SEQUENCES)
def test_extreme_angles_are_reduced_exactly(seq, backend):
    angles = np.array([[1.7e308, -1e300, 5e-324], [-1.7976931348623157e308, 2.0**1000, 1e17],
                       [1e-310, 3e16, -7e22]])
    got = dcm_from_euler(angles, seq)
    expected = np.stack([Rotation.from_euler(seq.upper(), _reduced(a)).as_matrix().T
                         for a in angles])
    np.testing.assert_allclose(got, expected, atol=1e-13)


@pytest.mark.parametrize("s", [1e308, 1.7e308, 2.0, 1.0 + 2e-6, 1e-300, 5e-324])
def test_a_scaled_matrix_is_refused_without_overflow(s, backend):
    M = s * dcm_from_euler([0.3, -0.4, 2.0], "zyx")
    with np.errstate(all="raise"), pytest.raises(
            ValueError, match=r"^euler_from_dcm: argument 'C' must be a rotation matrix"):
        euler_from_dcm(M, "zyx")


def test_the_tolerance_is_the_packages_one(backend):
    from rigidmotion import is_rotation_matrix
    C = dcm_from_euler([[0.3, -0.4, 2.0]] * 2, "zyx")
    C[0] *= 1.0 + 0.49e-6           # residuals ~0.98e-6: passes is_rotation_matrix
    C[1] *= 1.0 + 0.51e-6           # ~1.02e-6: does not
    assert is_rotation_matrix(C).tolist() == [True, False]
    np.testing.assert_allclose(euler_from_dcm(C[0], "zyx"), [0.3, -0.4, 2.0], atol=1e-12)
    with pytest.raises(ValueError, match=r"1 item\(s\) are not"):
        euler_from_dcm(C, "zyx")
