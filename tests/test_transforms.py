"""Tests of rigidmotion.transforms: Euclidean transforms in homogeneous coordinates.

References are independent of the package: the 4x4 matrix is assembled block by block with
numpy, inverses come from ``np.linalg.inv``, rotations from ``scipy.spatial.transform.Rotation``
(whose ``as_matrix`` is an active rotation, ``R @ p``), and points are moved with ``R @ p + t``.
"""

from __future__ import annotations

import pathlib
import re
import types

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.spatial.transform import Rotation

from rigidmotion import transforms as tf_module
from rigidmotion.transforms import ROTATION_ATOL, transform, transform_inv, transform_point

GENERATED = pathlib.Path(__file__).resolve().parents[1] / "src/rigidmotion/_generated/transforms.py"


def _rotations(n, seed):
    return Rotation.random(n, random_state=seed).as_matrix()


def _reference_T(R, t):
    """[[R, t], [0^T, 1]] assembled directly, with the broadcast batch shape."""
    R, t = np.asarray(R, dtype=float), np.asarray(t, dtype=float)
    T = np.zeros(np.broadcast_shapes(R.shape[:-2], t.shape[:-1]) + (4, 4))
    T[..., :3, :3] = R
    T[..., :3, 3] = t
    T[..., 3, 3] = 1.0
    return T


def _apply(R, t, p):
    return np.einsum("...ij,...j->...i", R, p) + t


def mutation_battery():
    """Fast checks of every public function against independent references.

    Raises AssertionError on any mismatch. A sign flip in any assignment of any kernel of
    ``_generated/transforms.py`` changes at least one checked component: every entry of ``T``,
    of ``T^-1`` and of the transformed points is compared, on a batch of random rotations and
    translations with no zero component.
    """
    rng = np.random.default_rng(20261206)
    R = _rotations(20, seed=11)
    t = rng.uniform(0.5, 2.0, size=(20, 3)) * rng.choice([-1.0, 1.0], size=(20, 3))
    p = rng.normal(size=(20, 3))
    T_ref = _reference_T(R, t)
    np.testing.assert_array_equal(tf_module.transform(R, t), T_ref)
    T_inv = tf_module.transform_inv(T_ref)
    np.testing.assert_allclose(T_inv, np.linalg.inv(T_ref), atol=1e-12)
    np.testing.assert_allclose(T_inv @ T_ref, np.broadcast_to(np.eye(4), T_ref.shape), atol=1e-12)
    np.testing.assert_allclose(tf_module.transform_point(T_ref, p), _apply(R, t, p), atol=1e-12)


def test_mutation_battery_passes():
    mutation_battery()


def _mutants(source):
    lines = source.splitlines(keepends=True)
    inside = False
    for i, line in enumerate(lines):
        inside = inside or line.startswith("def ")
        m = re.match(r"^(    \w+(?:\[[^\]]*\])?) = (.+)$", line.rstrip("\n"))
        if inside and m and not re.fullmatch(r"[-+]?[\d.]+", m.group(2)):
            yield i + 1, "".join(lines[:i] + [f"{m.group(1)} = -({m.group(2)})\n"] + lines[i + 1:])


def test_battery_catches_every_sign_flip(monkeypatch):
    survivors, tried = [], 0
    for line, source in _mutants(GENERATED.read_text(encoding="utf-8")):
        mutant = types.ModuleType(f"mutant_{line}")
        exec(compile(source, mutant.__name__, "exec"), mutant.__dict__)
        for kernel in mutant.__all__:   # a mutant of the numpy code has no compiled twin
            getattr(mutant, kernel).loop = None
        monkeypatch.setattr(tf_module, "_gen", mutant)
        tried += 1
        try:
            mutation_battery()
        except (AssertionError, ValueError):
            pass
        else:
            survivors.append(line)
    assert tried > 30
    assert not survivors, f"sign flips at lines {survivors} of {GENERATED.name} went unnoticed"


# -- transform ------------------------------------------------------------------------------


def test_transform_single_item_and_values():
    R = _rotations(1, seed=3)[0]
    t = np.array([0.5, -1.0, 2.0])
    T = transform(R, t)
    assert T.shape == (4, 4) and T.dtype == np.float64
    np.testing.assert_array_equal(T, _reference_T(R, t))


def test_transform_moves_points_like_scipy():
    rot = Rotation.random(30, random_state=5)
    t = np.random.default_rng(1).normal(size=(30, 3))
    p = np.random.default_rng(2).normal(size=(30, 3))
    T = transform(rot.as_matrix(), t)
    homogeneous = np.einsum("nij,nj->ni", T, np.concatenate([p, np.ones((30, 1))], axis=1))
    np.testing.assert_allclose(homogeneous[:, :3], rot.apply(p) + t, atol=1e-12)
    np.testing.assert_array_equal(homogeneous[:, 3], 1.0)


def test_transform_accepts_lists_and_integers():
    T = transform(np.eye(3, dtype=int).tolist(), [1, 2, 3])
    assert T.dtype == np.float64
    np.testing.assert_array_equal(T[:3, 3], [1.0, 2.0, 3.0])


def test_transform_broadcasts_batch_shapes():
    R = _rotations(5, seed=7).reshape(5, 1, 3, 3)
    t = np.random.default_rng(3).normal(size=(4, 3))
    T = transform(R, t)
    assert T.shape == (5, 4, 4, 4)
    np.testing.assert_array_equal(T, _reference_T(R, t))
    assert transform(R[0, 0], t).shape == (4, 4, 4)      # one rotation, many translations


def test_transform_tolerance():
    R = _rotations(1, seed=9)[0]
    transform(R + 1e-9, np.zeros(3))                      # rounding noise passes
    with pytest.raises(ValueError, match=r"argument 'R' must be a rotation matrix"):
        transform(R + 1e-4, np.zeros(3))
    transform(R + 1e-4, np.zeros(3), atol=1e-2)           # a looser tolerance on request
    assert ROTATION_ATOL == 1e-6


@pytest.mark.parametrize("bad", ["scaled", "reflection", "shear", "random"])
def test_transform_rejects_a_non_rotation(bad):
    R = _rotations(1, seed=13)[0]
    M = {"scaled": 1.1 * R, "reflection": -R, "shear": R @ [[1, 0.2, 0], [0, 1, 0], [0, 0, 1]],
         "random": np.random.default_rng(4).normal(size=(3, 3))}[bad]
    with pytest.raises(ValueError, match=r"transform: argument 'R' must be a rotation matrix "
                                         r"\(orthonormal within atol=1e-06, determinant > 0\)"):
        transform(M, np.zeros(3))


def test_transform_counts_the_bad_items_of_a_batch():
    R = _rotations(6, seed=15)
    R[2] *= 2.0
    R[4] = -R[4]
    with pytest.raises(ValueError, match=r"2 item\(s\) are not"):
        transform(R, np.zeros(3))


def test_transform_check_false_copies_any_block():
    M = 2.0 * np.eye(3)
    T = transform(M, [1.0, 2.0, 3.0], check=False)
    np.testing.assert_array_equal(T, _reference_T(M, [1.0, 2.0, 3.0]))


# -- transform_inv --------------------------------------------------------------------------


def test_inverse_is_a_two_sided_inverse_and_matches_numpy():
    T = _reference_T(_rotations(25, seed=17), np.random.default_rng(5).normal(size=(25, 3)))
    T_inv = transform_inv(T)
    eye = np.broadcast_to(np.eye(4), T.shape)
    np.testing.assert_allclose(T_inv @ T, eye, atol=1e-12)
    np.testing.assert_allclose(T @ T_inv, eye, atol=1e-12)
    np.testing.assert_allclose(T_inv, np.linalg.inv(T), atol=1e-12)
    np.testing.assert_array_equal(T_inv[..., 3, :], np.broadcast_to([0.0, 0.0, 0.0, 1.0], (25, 4)))


def test_inverse_of_inverse_and_batch_shape():
    T = _reference_T(_rotations(6, seed=19).reshape(2, 3, 3, 3),
                     np.random.default_rng(6).normal(size=(2, 3, 3)))
    T_inv = transform_inv(T)
    assert T_inv.shape == (2, 3, 4, 4)
    np.testing.assert_allclose(transform_inv(T_inv), T, atol=1e-12)


def test_t21_is_minus_R12_transpose_t12():
    R_12 = _rotations(10, seed=21)
    t_12 = np.random.default_rng(7).normal(size=(10, 3))
    T_21 = transform_inv(transform(R_12, t_12))
    np.testing.assert_allclose(T_21[:, :3, :3], np.swapaxes(R_12, -1, -2), atol=1e-12)
    t_21 = T_21[:, :3, 3]
    np.testing.assert_allclose(t_21, -np.einsum("nji,nj->ni", R_12, t_12), atol=1e-12)
    assert np.all(np.linalg.norm(t_21 + t_12, axis=-1) > 1e-3)   # t_21 != -t_12 in general


def test_t21_quarter_turn_example():
    # Frame 2 is frame 1 turned 90 degrees about z, its origin one unit along x_1. Seen from
    # frame 2, origin 1 lies one unit along -x_1, which is frame 2's +y axis.
    R_12 = np.array([[0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]])
    T_21 = transform_inv(transform(R_12, [1.0, 0.0, 0.0]))
    np.testing.assert_allclose(T_21[:3, 3], [0.0, 1.0, 0.0], atol=1e-15)


def test_t21_is_minus_t12_along_the_axis():
    axis = np.array([1.0, 2.0, 2.0]) / 3.0
    R_12 = Rotation.from_rotvec(0.7 * axis).as_matrix()
    T_21 = transform_inv(transform(R_12, 2.0 * axis))
    np.testing.assert_allclose(T_21[:3, 3], -2.0 * axis, atol=1e-12)


def test_inverse_rejects_a_bad_last_row():
    T = _reference_T(_rotations(1, seed=23)[0], [1.0, 2.0, 3.0])
    for k, value in [(0, 0.1), (3, 2.0)]:
        bad = T.copy()
        bad[3, k] = value
        with pytest.raises(ValueError, match=r"transform_inv: argument 'T' must have the last "
                                             r"row \[0, 0, 0, 1\]"):
            transform_inv(bad)


def test_inverse_rejects_a_non_rotation_block():
    T = _reference_T(1.5 * _rotations(1, seed=25)[0], [1.0, 2.0, 3.0])
    with pytest.raises(ValueError, match=r"transform_inv: argument 'T' must have as upper-left "
                                         r"3x3 block a rotation matrix"):
        transform_inv(T)
    T_inv = transform_inv(T, check=False)          # the formula (2.104), whatever the block
    np.testing.assert_allclose(T_inv[:3, :3], T[:3, :3].T)


# -- transform_point ------------------------------------------------------------------------


def test_transform_point_matches_R_p_plus_t():
    R = _rotations(15, seed=27)
    t, p = np.random.default_rng(8).normal(size=(2, 15, 3))
    np.testing.assert_allclose(transform_point(_reference_T(R, t), p), _apply(R, t, p), atol=1e-12)


def test_transform_point_cloud_and_broadcasting():
    R = _rotations(5, seed=29)
    t = np.random.default_rng(9).normal(size=(5, 3))
    T = _reference_T(R, t)
    cloud = np.random.default_rng(10).normal(size=(100, 3))
    out = transform_point(T[0], cloud)                           # one transform, many points
    np.testing.assert_allclose(out, cloud @ R[0].T + t[0], atol=1e-12)
    out = transform_point(T, cloud[:7, None, :])                # (5,) with (7, 1) -> (7, 5)
    assert out.shape == (7, 5, 3)
    np.testing.assert_allclose(out, _apply(R[None], t[None], cloud[:7, None, :]), atol=1e-12)


def test_composition_applies_right_to_left():
    rng = np.random.default_rng(11)
    T_1 = transform(_rotations(10, seed=31), rng.normal(size=(10, 3)))
    T_2 = transform(_rotations(10, seed=33), rng.normal(size=(10, 3)))
    p = rng.normal(size=(10, 3))
    then = transform_point(T_2, transform_point(T_1, p))        # T_1 first, then T_2
    np.testing.assert_allclose(transform_point(T_2 @ T_1, p), then, atol=1e-12)
    assert not np.allclose(transform_point(T_1 @ T_2, p), then)   # (2.103) needs T_2 T_1


def test_transform_point_of_a_direction_is_not_translated():
    # a free vector, the difference of two points, is only rotated
    R = _rotations(1, seed=35)[0]
    T = transform(R, [3.0, -1.0, 2.0])
    p, q = np.array([1.0, 2.0, 3.0]), np.array([-1.0, 0.5, 2.0])
    np.testing.assert_allclose(transform_point(T, p) - transform_point(T, q), R @ (p - q),
                               atol=1e-12)


def test_transform_point_accepts_an_affine_block():
    A = np.array([[1.0, 2.0, 0.0], [0.0, 1.0, 0.5], [0.3, 0.0, 2.0]])
    np.testing.assert_allclose(transform_point(_reference_T(A, [1.0, 0.0, 0.0]), [1.0, 1.0, 1.0]),
                               A @ [1.0, 1.0, 1.0] + [1.0, 0.0, 0.0])


def test_transform_point_rejects_a_projective_T():
    T = np.eye(4)
    T[3, 2] = 0.5
    with pytest.raises(ValueError, match=r"transform_point: argument 'T' must have the last row"):
        transform_point(T, [1.0, 2.0, 3.0])


# -- bad shapes and values ------------------------------------------------------------------


@pytest.mark.parametrize(("call", "message"), [
    (lambda: transform(np.eye(3)[:, :2], np.zeros(3)),
     r"transform: argument 'R' must have shape \(\.\.\., 3, 3\), got shape \(3, 2\)"),
    (lambda: transform(np.eye(3), np.zeros(4)),
     r"transform: argument 't' must have shape \(\.\.\., 3\), got shape \(4,\)"),
    (lambda: transform(np.stack([np.eye(3)] * 2), np.zeros((3, 3))),
     r"transform: incompatible batch shapes: 'R' has batch shape \(2,\), 't' has batch shape"),
    (lambda: transform_inv(np.eye(4)[:3]),
     r"transform_inv: argument 'T' must have shape \(\.\.\., 4, 4\), got shape \(3, 4\)"),
    (lambda: transform_point(np.eye(4), np.zeros(2)),
     r"transform_point: argument 'p' must have shape \(\.\.\., 3\), got shape \(2,\)"),
    (lambda: transform_point(np.eye(3), np.zeros(3)),
     r"transform_point: argument 'T' must have shape \(\.\.\., 4, 4\), got shape \(3, 3\)"),
    (lambda: transform_point(np.stack([np.eye(4)] * 2), np.zeros((3, 3))),
     r"transform_point: incompatible batch shapes"),
])
def test_bad_shapes(call, message):
    with pytest.raises(ValueError, match=message):
        call()


def _with_nan(shape, index, value=np.nan):
    a = np.eye(shape[0])[:, : shape[1]] if len(shape) == 2 else np.zeros(shape)
    a = np.array(a, dtype=float)
    a[index] = value
    return a


@pytest.mark.parametrize(("call", "name"), [
    (lambda: transform(_with_nan((3, 3), (0, 0)), np.zeros(3)), "R"),
    (lambda: transform(np.eye(3), _with_nan((3,), 1, np.inf)), "t"),
    (lambda: transform(_with_nan((3, 3), (1, 2)), np.zeros(3), check=False), "R"),
    (lambda: transform_inv(_with_nan((4, 4), (0, 3))), "T"),
    (lambda: transform_point(np.eye(4), _with_nan((3,), 2)), "p"),
    (lambda: transform_point(_with_nan((4, 4), (2, 1)), np.zeros(3)), "T"),
])
def test_nan_and_inf_are_rejected(call, name):
    with pytest.raises(ValueError, match=rf"argument '{name}' contains NaN or infinite values"):
        call()


def test_complex_input_is_a_type_error():
    with pytest.raises(TypeError, match=r"argument 'R' must hold real numbers"):
        transform(np.eye(3) * 1j, np.zeros(3))


# -- properties -----------------------------------------------------------------------------

_finite = st.floats(-10.0, 10.0, allow_nan=False, allow_infinity=False)


@settings(max_examples=60)
@given(q=st.lists(_finite, min_size=4, max_size=4).filter(lambda q: np.linalg.norm(q) > 1e-3),
       t=st.lists(_finite, min_size=3, max_size=3), p=st.lists(_finite, min_size=3, max_size=3))
def test_inverse_undoes_the_transform(q, t, p):
    R = Rotation.from_quat(q).as_matrix()                       # scalar-last, active
    T = transform(R, t)
    back = transform_point(transform_inv(T), transform_point(T, p))
    np.testing.assert_allclose(back, p, atol=1e-9)
    np.testing.assert_allclose(transform_inv(T) @ T, np.eye(4), atol=1e-12)


# -- atol and check validated; overflow is an error; both backends --------------------------

_CALLS = {
    "transform": lambda **kw: transform(np.eye(3), np.zeros(3), **kw),
    "transform_inv": lambda **kw: transform_inv(np.eye(4), **kw),
    "transform_point": lambda **kw: transform_point(np.eye(4), np.zeros(3), **kw),
}


@pytest.mark.parametrize("func", sorted(_CALLS))
@pytest.mark.parametrize("atol", [np.nan, np.inf, -np.inf, -1e-3, 1.0, 5.0])
def test_bad_atol_value_is_named(func, atol):
    with pytest.raises(ValueError, match=rf"^{func}: argument 'atol' must be finite and >= 0"):
        _CALLS[func](atol=atol)


@pytest.mark.parametrize("func", sorted(_CALLS))
@pytest.mark.parametrize("atol", [None, "1e-3", [1e-3], np.array([1e-3]), True, 1e-3j])
def test_bad_atol_type_is_named(func, atol):
    with pytest.raises(TypeError, match=rf"^{func}: argument 'atol' must be a real number"):
        _CALLS[func](atol=atol)


@pytest.mark.parametrize("func", ["transform", "transform_inv"])
@pytest.mark.parametrize("check", [None, 0, 1, "yes", np.array([True])])
def test_check_must_be_a_bool(func, check):
    with pytest.raises(TypeError, match=rf"^{func}: argument 'check' must be a bool"):
        _CALLS[func](check=check)


@pytest.mark.parametrize("func", sorted(_CALLS))
def test_numpy_scalar_atol_and_bool_check_are_accepted(func):
    _CALLS[func](atol=np.float32(1e-3))
    if func != "transform_point":
        _CALLS[func](check=np.bool_(True), atol=np.int64(0))


def test_nan_or_inf_atol_no_longer_switches_the_checks_off():
    T = np.eye(4)
    T[3, 2] = 0.5                           # projective: must never be applied
    for atol in (np.nan, np.inf):
        with pytest.raises(ValueError, match=r"transform_point: argument 'atol'"):
            transform_point(T, [1.0, 2.0, 3.0], atol=atol)
        with pytest.raises(ValueError, match=r"transform: argument 'atol'"):
            transform(2.0 * np.eye(3), np.zeros(3), atol=atol)


def test_extreme_translations_are_exact_and_overflow_is_an_error(backend):
    R = _rotations(1, seed=51)[0]
    big = np.array([1.7e308, -1.7e308, 1e308])
    T = transform(R, big)
    np.testing.assert_array_equal(T[:3, 3], big)
    # R 0 + t = t exactly; tiny and subnormal values stay what they are
    np.testing.assert_array_equal(transform_point(T, np.zeros(3)), big)
    tiny = np.array([5e-324, -1e-310, 1e-300])
    np.testing.assert_array_equal(transform_point(np.eye(4), tiny), tiny)
    # R p + t beyond the largest float
    with pytest.raises(ValueError, match=r"^transform_point: R p \+ t overflows float64 "
                                         r"\(magnitude above ~1.8e308\) in 1 item\(s\)"):
        transform_point(transform(np.eye(3), [1.7e308, 0.0, 0.0]), [[1.7e308, 0, 0], [1, 2, 3]])
    # -R^T t of a 45 degree turn about z: components |t| sqrt(2) > 1.8e308
    c = np.sqrt(0.5)
    R45 = np.array([[c, -c, 0.0], [c, c, 0.0], [0.0, 0.0, 1.0]])
    with pytest.raises(ValueError, match=r"^transform_inv: the translation -R\^T t overflows"):
        transform_inv(transform(R45, [1.7e308, -1.7e308, 0.0]))
    # a huge but representable inverse translation is right
    T_inv = transform_inv(transform(R, [1e307, 0.0, 0.0]))
    np.testing.assert_allclose(T_inv[:3, 3], -R.T @ [1e307, 0.0, 0.0], rtol=1e-15)


def test_a_scaled_block_is_refused_without_overflow(backend):
    with pytest.raises(ValueError, match=r"^transform: argument 'R' must be a rotation matrix"):
        transform(1e308 * np.eye(3), np.zeros(3))
    T = np.eye(4)
    T[:3, :3] *= 1e-300
    with pytest.raises(ValueError, match=r"^transform_inv: argument 'T' must have as upper-left"):
        transform_inv(T)
