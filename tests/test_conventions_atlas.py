"""The conventions stated in book/conventions_atlas.ipynb, asserted on the libraries themselves.

Each test states one convention of one library and checks it by calling that library (scipy,
Eigen through eigenpy, Sophus through sophuspy, transforms3d, pytransform3d, numpy-quaternion,
GTSAM, spatialmath-python, jaxlie) or this package; Sophus and jaxlie in interpreters of their
own, ``.venv-sophus`` and ``.venv-jaxlie`` (see their sections). If a library changed a
convention, or the chapter stated one wrongly, a test here fails. The references are exact
matrices of quarter turns, scipy's ``Rotation`` (active matrices, scalar-last quaternions),
``scipy.linalg.expm`` and the scalar-vector form of the quaternion products, written out here;
for the Lie groups, the definitions of the book's conventions in numpy (the hat of a twist
``[rho, phi]``, exp and log by ``scipy.linalg.expm`` and ``logm``, the left and right Jacobians
by central differences, the adjoint by conjugation).
"""

from __future__ import annotations

import inspect
import json
import os
import subprocess
from pathlib import Path

import eigenpy
import gtsam
import numpy as np
import pytest
import quaternion  # numpy-quaternion
import spatialmath as sm
import spatialmath.base as smb
import transforms3d as t3d
from pytransform3d import rotations as pr
from pytransform3d import transformations as ptr
from scipy.linalg import expm, logm
from scipy.spatial.transform import Rotation

import rigidmotion as rm
from rigidmotion import euler as rme

X, Y, Z = np.eye(3)
S = np.sqrt(0.5)
Q90Z = np.array([S, 0.0, 0.0, S])                  # a quarter turn about z, [w, x, y, z]
UNITS = {"1": [1.0, 0, 0, 0], "i": [0, 1.0, 0, 0], "j": [0, 0, 1.0, 0], "k": [0, 0, 0, 1.0]}
HALF_TURN_X = np.diag([1.0, -1.0, -1.0])
RNG = np.random.default_rng(20261213)


def _unit_quats(n):
    q = RNG.standard_normal((n, 4))
    return q / np.linalg.norm(q, axis=-1, keepdims=True)


def _xyzw(q):
    return np.roll(q, -1, axis=-1)


def _wxyz(q):
    return np.roll(q, 1, axis=-1)


def _hamilton(p, q):
    """[s, v][t, u] = [st - v.u, s u + t v + v x u], scalar first."""
    s, v, t, u = p[..., :1], p[..., 1:], q[..., :1], q[..., 1:]
    return np.concatenate([s * t - np.sum(v * u, axis=-1, keepdims=True),
                           s * u + t * v + np.cross(v, u)], axis=-1)


def _flipped(p, q):
    """The JPL (flipped) product: the sign of the cross product is reversed, i j = -k."""
    s, v, t, u = p[..., :1], p[..., 1:], q[..., :1], q[..., 1:]
    return np.concatenate([s * t - np.sum(v * u, axis=-1, keepdims=True),
                           s * u + t * v - np.cross(v, u)], axis=-1)


def _jpl_dcm(qbar):
    """JPL attitude matrix of a scalar-last quaternion: (2 q4^2 - 1) E - 2 q4 [q x] + 2 q q^T."""
    v, q4 = qbar[:3], qbar[3]
    cross = np.array([[0, -v[2], v[1]], [v[2], 0, -v[0]], [-v[1], v[0], 0]])
    return (2 * q4**2 - 1) * np.eye(3) - 2 * q4 * cross + 2 * np.outer(v, v)


def _elementary(axis, angle):
    """Active rotation about a coordinate axis, from cos and sin (no library)."""
    c, s = np.cos(angle), np.sin(angle)
    m = np.eye(3)
    a, b = [(1, 2), (2, 0), (0, 1)][axis]
    m[a, a], m[a, b], m[b, a], m[b, b] = c, -s, s, c
    return m


# -- this package ------------------------------------------------------------------------------

def test_package_is_scalar_first_hamilton_with_both_matrices():
    q = rm.quat_from_axis_angle(Z, np.pi / 2)
    np.testing.assert_allclose(q, Q90Z, atol=1e-15)
    np.testing.assert_allclose(rm.rotation_matrix_from_quat(q) @ X, Y, atol=1e-15)   # active
    np.testing.assert_allclose(rm.dcm_from_quat(q) @ X, -Y, atol=1e-15)              # passive
    np.testing.assert_allclose(rm.quat_rotate(q, X), Y, atol=1e-15)
    np.testing.assert_array_equal(rm.quat_mul(UNITS["i"], UNITS["j"]), UNITS["k"])


def test_dcm_from_quat_is_scipy_matrix_transposed():
    q = _unit_quats(200)
    scipy_R = Rotation.from_quat(_xyzw(q)).as_matrix()
    np.testing.assert_allclose(rm.dcm_from_quat(q), np.swapaxes(scipy_R, -1, -2), atol=1e-14)
    np.testing.assert_allclose(rm.rotation_matrix_from_quat(q), scipy_R, atol=1e-14)


def test_quat_mul_is_scipy_composition_with_the_same_sign():
    p, q = _unit_quats(50), _unit_quats(50)
    composed = (Rotation.from_quat(_xyzw(p)) * Rotation.from_quat(_xyzw(q))).as_quat()
    np.testing.assert_allclose(_wxyz(composed), rm.quat_mul(p, q), atol=1e-14)


def test_composition_orders_for_frames_and_for_vectors():
    q_ba = rm.quat_from_axis_angle(Z, np.pi / 2)      # S_b: S_a turned about z_a
    q_cb = rm.quat_from_axis_angle(X, np.pi / 2)      # S_c: S_b turned about x_b
    # rows: the axes of S_c in S_a, from the geometry (x_c = y_a, y_c = z_a, z_c = x_a)
    C_ca = np.array([[0.0, 1, 0], [0, 0, 1], [1, 0, 0]])
    C_ba, C_cb = rm.dcm_from_quat(q_ba), rm.dcm_from_quat(q_cb)
    np.testing.assert_allclose(C_cb @ C_ba, C_ca, atol=1e-15)
    np.testing.assert_allclose(rm.dcm_from_quat(rm.quat_mul(q_ba, q_cb)), C_ca, atol=1e-15)
    assert not np.allclose(rm.dcm_from_quat(rm.quat_mul(q_cb, q_ba)), C_ca)
    # vectors in one frame: x -> y (about z), then y -> z (about the fixed x)
    R_ba, R_cb = rm.rotation_matrix_from_quat(q_ba), rm.rotation_matrix_from_quat(q_cb)
    np.testing.assert_allclose(R_cb @ R_ba @ X, Z, atol=1e-15)
    np.testing.assert_allclose(rm.quat_rotate(rm.quat_mul(q_cb, q_ba), X), Z, atol=1e-15)
    np.testing.assert_allclose(rm.quat_rotate(rm.quat_mul(q_ba, q_cb), X), Y, atol=1e-15)


def test_dcm_from_euler_is_scipy_intrinsic_transposed_for_every_sequence():
    angles = RNG.uniform(-np.pi, np.pi, (20, 3))
    for seq in rme.EULER_SEQUENCES:
        scipy_R = Rotation.from_euler(seq.upper(), angles).as_matrix()
        np.testing.assert_allclose(rme.dcm_from_euler(angles, seq),
                                   np.swapaxes(scipy_R, -1, -2), atol=1e-13, err_msg=seq)


# -- the JPL (flipped) product -----------------------------------------------------------------

def test_flipped_product_is_hamilton_with_swapped_factors():
    p, q = RNG.standard_normal((2, 30, 4))
    np.testing.assert_allclose(_flipped(p, q), rm.quat_mul(q, p), atol=1e-13)
    conj = np.array([1.0, -1, -1, -1])
    np.testing.assert_allclose(_flipped(p, q), rm.quat_mul(p * conj, q * conj) * conj,
                               atol=1e-13)


def test_flipped_units_and_hamilton_rule():
    i, j, k = (np.array(UNITS[u]) for u in "ijk")
    np.testing.assert_array_equal(_flipped(i, j), -k)
    np.testing.assert_array_equal(_flipped(_flipped(i, j), k), UNITS["1"])       # ijk = +1
    np.testing.assert_array_equal(rm.quat_mul(rm.quat_mul(i, j), k), -np.array(UNITS["1"]))


def test_jpl_matrix_is_the_package_dcm_and_composes_like_matrices():
    p, q = _unit_quats(2)
    np.testing.assert_allclose(_jpl_dcm(_xyzw(p)), rm.dcm_from_quat(p), atol=1e-14)
    pq = _flipped(p, q)
    np.testing.assert_allclose(_jpl_dcm(_xyzw(pq)), _jpl_dcm(_xyzw(p)) @ _jpl_dcm(_xyzw(q)),
                               atol=1e-14)


# -- scipy -------------------------------------------------------------------------------------

def test_scipy_quaternions_are_scalar_last_unless_asked():
    r = Rotation.from_rotvec(np.pi / 2 * Z)
    np.testing.assert_allclose(r.as_quat(), _xyzw(Q90Z), atol=1e-15)
    np.testing.assert_allclose(r.as_quat(scalar_first=True), Q90Z, atol=1e-15)
    np.testing.assert_allclose(Rotation.from_quat(UNITS["1"]).as_matrix(), HALF_TURN_X,
                               atol=1e-15)
    np.testing.assert_allclose(Rotation.from_quat(UNITS["1"], scalar_first=True).as_matrix(),
                               np.eye(3), atol=1e-15)


def test_scipy_matrices_are_active():
    r = Rotation.from_quat(_xyzw(Q90Z))
    np.testing.assert_allclose(r.as_matrix() @ X, Y, atol=1e-15)
    np.testing.assert_allclose(r.apply(X), Y, atol=1e-15)


def test_scipy_product_is_hamilton_and_applies_the_right_factor_first():
    i, j = (Rotation.from_quat(_xyzw(np.array(UNITS[u]))) for u in "ij")
    np.testing.assert_allclose((i * j).as_quat(), _xyzw(np.array(UNITS["k"])), atol=1e-15)
    a, b = Rotation.from_rotvec(RNG.standard_normal((2, 3)))
    v = RNG.standard_normal(3)
    np.testing.assert_allclose((a * b).apply(v), a.apply(b.apply(v)), atol=1e-14)


def test_scipy_uppercase_is_intrinsic_lowercase_extrinsic():
    a = np.radians([-30.0, 20.0, 10.0])
    product = _elementary(2, a[0]) @ _elementary(0, a[1]) @ _elementary(1, a[2])
    np.testing.assert_allclose(Rotation.from_euler("ZXY", a).as_matrix(), product, atol=1e-15)
    np.testing.assert_allclose(Rotation.from_euler("yxz", a[::-1]).as_matrix(), product,
                               atol=1e-15)
    reverse = _elementary(1, a[2]) @ _elementary(0, a[1]) @ _elementary(2, a[0])
    np.testing.assert_allclose(Rotation.from_euler("zxy", a).as_matrix(), reverse, atol=1e-15)


def test_scipy_as_quat_keeps_the_sign_unless_canonical():
    q = _xyzw(rm.quat_from_axis_angle([1.0, 2.0, 2.0], 0.7))
    minus = Rotation.from_quat(-q)
    np.testing.assert_allclose(minus.as_quat(), -q, atol=1e-15)
    np.testing.assert_allclose(minus.as_quat(canonical=True), q, atol=1e-15)


# -- Eigen (eigenpy) ---------------------------------------------------------------------------

def test_eigen_constructor_is_scalar_first_and_storage_scalar_last():
    w, x, y, z = 0.5, 0.1, 0.7, -0.5
    e = eigenpy.Quaternion(w, x, y, z)
    np.testing.assert_array_equal(e.coeffs(), [x, y, z, w])
    assert (e.w, e.x, e.y, e.z) == (w, x, y, z)
    assert e[0] == x and e[3] == w
    # the 4-vector constructor reads the storage order
    np.testing.assert_array_equal(eigenpy.Quaternion(np.array([x, y, z, w])).coeffs(),
                                  [x, y, z, w])
    np.testing.assert_allclose(eigenpy.Quaternion(np.array(UNITS["1"])).toRotationMatrix(),
                               HALF_TURN_X, atol=1e-15)


def test_eigen_matrices_and_rotations_are_active():
    e = eigenpy.Quaternion(*Q90Z)
    np.testing.assert_allclose(e.toRotationMatrix() @ X, Y, atol=1e-15)
    np.testing.assert_allclose(e * X, Y, atol=1e-15)
    np.testing.assert_allclose(eigenpy.AngleAxis(np.pi / 2, Z).toRotationMatrix() @ X, Y,
                               atol=1e-15)
    q = rm.quat_from_axis_angle([1.0, 2.0, 2.0], 0.7)
    np.testing.assert_allclose(eigenpy.Quaternion(*q).toRotationMatrix(),
                               rm.rotation_matrix_from_quat(q), atol=1e-15)


def test_eigen_product_is_hamilton():
    i, j = (eigenpy.Quaternion(*UNITS[u]) for u in "ij")
    np.testing.assert_array_equal((i * j).coeffs(), _xyzw(np.array(UNITS["k"])))
    p, q = _unit_quats(2)
    ep, eq = eigenpy.Quaternion(*p), eigenpy.Quaternion(*q)
    np.testing.assert_allclose((ep * eq).coeffs(), _xyzw(rm.quat_mul(p, q)), atol=1e-15)
    np.testing.assert_allclose((ep * eq).toRotationMatrix(),
                               ep.toRotationMatrix() @ eq.toRotationMatrix(), atol=1e-14)


def test_eigen_euler_angles_are_intrinsic_with_the_first_angle_in_0_pi():
    a = np.radians([-30.0, 20.0, 10.0])
    R = Rotation.from_euler("ZXY", a).as_matrix()
    np.testing.assert_allclose(eigenpy.fromEulerAngles(a, 2, 0, 1), R, atol=1e-15)
    np.testing.assert_allclose(np.degrees(eigenpy.toEulerAngles(R, 2, 0, 1)),
                               [150.0, 160.0, -170.0], atol=1e-10)
    for Rm in Rotation.random(300, rng=RNG).as_matrix():
        for axes in [(2, 0, 1), (2, 0, 2)]:
            angles = eigenpy.toEulerAngles(Rm, *axes)
            assert 0.0 <= angles[0] <= np.pi
            np.testing.assert_allclose(eigenpy.fromEulerAngles(angles, *axes), Rm, atol=1e-12)


# -- transforms3d ------------------------------------------------------------------------------

def test_transforms3d_is_scalar_first_active_hamilton():
    np.testing.assert_allclose(t3d.quaternions.quat2mat(UNITS["1"]), np.eye(3), atol=1e-15)
    np.testing.assert_allclose(t3d.quaternions.axangle2quat(Z, np.pi / 2), Q90Z, atol=1e-15)
    np.testing.assert_allclose(t3d.quaternions.quat2mat(Q90Z) @ X, Y, atol=1e-15)
    np.testing.assert_allclose(t3d.quaternions.rotate_vector(X, Q90Z), Y, atol=1e-15)
    np.testing.assert_array_equal(t3d.quaternions.qmult(UNITS["i"], UNITS["j"]), UNITS["k"])


def test_transforms3d_euler_axes_strings():
    a = np.radians([-30.0, 20.0, 10.0])
    assert inspect.signature(t3d.euler.euler2mat).parameters["axes"].default == "sxyz"
    np.testing.assert_allclose(t3d.euler.euler2mat(*a), Rotation.from_euler("xyz", a).as_matrix(),
                               atol=1e-15)
    np.testing.assert_allclose(t3d.euler.euler2mat(*a, axes="rzxy"),
                               Rotation.from_euler("ZXY", a).as_matrix(), atol=1e-15)
    np.testing.assert_allclose(t3d.euler.euler2mat(*a, axes="szxy"),
                               Rotation.from_euler("zxy", a).as_matrix(), atol=1e-15)
    np.testing.assert_allclose(t3d.euler.mat2euler(Rotation.from_euler("ZXY", a).as_matrix(),
                                                   "rzxy"), a, atol=1e-14)


# -- pytransform3d -----------------------------------------------------------------------------

def test_pytransform3d_is_scalar_first_active_hamilton():
    np.testing.assert_allclose(pr.matrix_from_quaternion(UNITS["1"]), np.eye(3), atol=1e-15)
    np.testing.assert_allclose(pr.quaternion_from_axis_angle([*Z, np.pi / 2]), Q90Z, atol=1e-15)
    np.testing.assert_allclose(pr.matrix_from_quaternion(Q90Z) @ X, Y, atol=1e-15)
    np.testing.assert_allclose(pr.q_prod_vector(Q90Z, X), Y, atol=1e-15)
    np.testing.assert_allclose(pr.concatenate_quaternions(UNITS["i"], UNITS["j"]), UNITS["k"],
                               atol=1e-15)


def test_pytransform3d_euler_flag_and_passive_matrices():
    a = np.radians([-30.0, 20.0, 10.0])
    np.testing.assert_allclose(pr.matrix_from_euler(a, 2, 0, 1, extrinsic=False),
                               Rotation.from_euler("ZXY", a).as_matrix(), atol=1e-15)
    np.testing.assert_allclose(pr.matrix_from_euler(a, 2, 0, 1, extrinsic=True),
                               Rotation.from_euler("zxy", a).as_matrix(), atol=1e-15)
    np.testing.assert_allclose(pr.passive_matrix_from_angle(2, 0.3), rme.dcm_z(0.3), atol=1e-15)
    np.testing.assert_allclose(pr.active_matrix_from_angle(2, 0.3), rme.dcm_z(0.3).T,
                               atol=1e-15)
    q = rm.quat_from_axis_angle([1.0, 2.0, 2.0], 0.7)
    np.testing.assert_allclose(pr.quaternion_xyzw_from_wxyz(q), _xyzw(q), atol=1e-15)


# -- numpy-quaternion --------------------------------------------------------------------------

def test_numpy_quaternion_is_scalar_first_active_hamilton():
    n = np.quaternion(*Q90Z)
    np.testing.assert_array_equal(quaternion.as_float_array(n), Q90Z)
    assert n.w == Q90Z[0] and n.z == Q90Z[3]
    np.testing.assert_allclose(quaternion.as_rotation_matrix(n) @ X, Y, atol=1e-15)
    np.testing.assert_allclose(quaternion.rotate_vectors(n, X), Y, atol=1e-15)
    ij = np.quaternion(*UNITS["i"]) * np.quaternion(*UNITS["j"])
    np.testing.assert_array_equal(quaternion.as_float_array(ij), UNITS["k"])
    np.testing.assert_allclose(
        quaternion.as_float_array(quaternion.from_rotation_vector(np.pi / 2 * Z)), Q90Z,
        atol=1e-15)


# -- Sophus (sophuspy) -------------------------------------------------------------------------
# sophuspy 1.2.0 was built against numpy 1 and crashes under numpy 2, so it lives in a side
# interpreter (.venv-sophus, created by `make venv` from requirements-sophus.txt): each test runs
# a small program there that prints its results as JSON, and compares them here.

SOPHUS_PYTHON = Path(os.environ.get("RIGIDMOTION_SOPHUS_PYTHON")
                     or Path(__file__).resolve().parent.parent / ".venv-sophus" / "bin" / "python")
SOPHUS_PRELUDE = """
import json, sys
import numpy as np
import sophuspy
inp = {k: np.array(v, dtype=float) for k, v in json.load(sys.stdin).items()}
def emit(**results):
    print(json.dumps(results, default=lambda a: np.asarray(a, dtype=float).tolist()))
"""


def _sophus(program, **inputs):
    """Run ``program`` (ending in ``emit(...)``) in the Sophus interpreter; return its results."""
    if not SOPHUS_PYTHON.is_file():
        pytest.fail(f"no Sophus interpreter at {SOPHUS_PYTHON}: run `make venv` to create "
                    ".venv-sophus (numpy 1 + sophuspy), or set RIGIDMOTION_SOPHUS_PYTHON to "
                    "such an interpreter", pytrace=False)
    child = subprocess.run(
        [str(SOPHUS_PYTHON), "-c", SOPHUS_PRELUDE + program], capture_output=True, text=True,
        timeout=120,
        input=json.dumps({k: np.asarray(v, dtype=float).tolist() for k, v in inputs.items()}))
    assert child.returncode == 0, (f"the Sophus program failed (exit status "
                                   f"{child.returncode}):\n{child.stderr}")
    out = json.loads(child.stdout.strip().splitlines()[-1])
    return {k: v if isinstance(v, str) else np.array(v, dtype=float) for k, v in out.items()}


def _rotvecs(n):
    """Rotation vectors with angles in (0.1, 3.0), below pi, so that log returns them."""
    axes = RNG.standard_normal((n, 3))
    angles = RNG.uniform(0.1, 3.0, n)
    return angles[:, None] * axes / np.linalg.norm(axes, axis=-1, keepdims=True)


def _hat3(w):
    return np.array([[0.0, -w[2], w[1]], [w[2], 0.0, -w[0]], [-w[1], w[0], 0.0]])


def test_sophus_side_interpreter_has_sophuspy_with_numpy_1():
    out = _sophus("""
from importlib.metadata import version
emit(sophuspy=version("sophuspy"), numpy=version("numpy"))
""")
    assert out["sophuspy"] == "1.2.0"
    assert out["numpy"].split(".")[0] == "1"


def test_sophus_so3_exp_is_active():
    out = _sophus("""
R = sophuspy.SO3.exp(np.array([0.0, 0.0, np.pi / 2]))
emit(matrix=R.matrix(), image=R * np.array([1.0, 0.0, 0.0]))
""")
    np.testing.assert_allclose(out["matrix"], [[0.0, -1, 0], [1, 0, 0], [0, 0, 1]], atol=1e-15)
    np.testing.assert_allclose(out["image"], Y, atol=1e-15)


def test_sophus_so3_exp_is_the_rotation_of_the_rotation_vector_and_log_its_inverse():
    w, v = _rotvecs(20), RNG.standard_normal((20, 3))
    out = _sophus("""
R = [sophuspy.SO3.exp(a) for a in inp["w"]]
emit(matrices=[a.matrix() for a in R], logs=[a.log() for a in R],
     images=[a * b for a, b in zip(R, inp["v"])], hats=[sophuspy.SO3.hat(a) for a in inp["w"]],
     wrapped=sophuspy.SO3.exp(np.array([0.0, 0.0, 1.5 * np.pi])).log())
""", w=w, v=v)
    reference = Rotation.from_rotvec(w).as_matrix()
    np.testing.assert_allclose(out["matrices"], reference, atol=1e-14)
    np.testing.assert_allclose(out["matrices"], [expm(_hat3(a)) for a in w], atol=1e-13)
    np.testing.assert_allclose(out["images"], Rotation.from_rotvec(w).apply(v), atol=1e-14)
    np.testing.assert_allclose(out["logs"], w, atol=1e-12)
    np.testing.assert_allclose(out["hats"], [_hat3(a) for a in w], atol=0)
    np.testing.assert_allclose(out["wrapped"], [0.0, 0.0, -np.pi / 2], atol=1e-14)


def test_sophus_so3_product_applies_the_right_factor_first():
    w, v = _rotvecs(2), RNG.standard_normal(3)
    out = _sophus("""
A, B = sophuspy.SO3.exp(inp["w"][0]), sophuspy.SO3.exp(inp["w"][1])
emit(product=(A * B).matrix(), image=(A * B) * inp["v"], inverse=A.inverse().matrix())
""", w=w, v=v)
    a, b = Rotation.from_rotvec(w[0]), Rotation.from_rotvec(w[1])
    np.testing.assert_allclose(out["product"], a.as_matrix() @ b.as_matrix(), atol=1e-14)
    assert not np.allclose(out["product"], b.as_matrix() @ a.as_matrix())
    np.testing.assert_allclose(out["image"], a.apply(b.apply(v)), atol=1e-14)
    np.testing.assert_allclose(out["inverse"], a.as_matrix().T, atol=1e-15)
    # the quarter turns of the chapter: about z, then about the fixed x, take x to z
    out = _sophus("""
s_ba, s_cb = sophuspy.SO3.exp(inp["w_ba"]), sophuspy.SO3.exp(inp["w_cb"])
emit(image=(s_cb * s_ba) * np.array([1.0, 0.0, 0.0]))
""", w_ba=np.pi / 2 * Z, w_cb=np.pi / 2 * X)
    np.testing.assert_allclose(out["image"], Z, atol=1e-15)


def test_sophus_so3_exposes_no_quaternion():
    out = _sophus("""
emit(names=" ".join(n for n in dir(sophuspy.SO3) if not n.startswith("_")))
""")
    assert out["names"].split() == ["copy", "exp", "hat", "inverse", "log", "matrix"]


def test_sophus_se3_is_the_homogeneous_matrix_and_composes_like_it():
    w, t = _rotvecs(2), RNG.standard_normal((2, 3))
    p = RNG.standard_normal(3)
    R = Rotation.from_rotvec(w).as_matrix()
    out = _sophus("""
T1, T2 = sophuspy.SE3(inp["R"][0], inp["t"][0]), sophuspy.SE3(inp["R"][1], inp["t"][1])
emit(T1=T1.matrix(), product=(T1 * T2).matrix(), image=T1 * inp["p"],
     chained=(T1 * T2) * inp["p"], inverse=T1.inverse().matrix())
""", R=R, t=t, p=p)
    T = np.tile(np.eye(4), (2, 1, 1))
    T[:, :3, :3], T[:, :3, 3] = R, t
    np.testing.assert_allclose(out["T1"], T[0], atol=1e-15)
    np.testing.assert_allclose(out["T1"], rm.transform(R[0], t[0]), atol=1e-15)
    np.testing.assert_allclose(out["image"], R[0] @ p + t[0], atol=1e-14)
    np.testing.assert_allclose(out["product"], T[0] @ T[1], atol=1e-14)
    assert not np.allclose(out["product"], T[1] @ T[0])
    np.testing.assert_allclose(out["chained"], R[0] @ (R[1] @ p + t[1]) + t[0], atol=1e-14)
    np.testing.assert_allclose(out["inverse"], np.linalg.inv(T[0]), atol=1e-14)
    np.testing.assert_allclose(out["inverse"], rm.transform_inv(T[0]), atol=1e-14)


def test_sophus_se3_twist_is_translation_first():
    xi = np.r_[RNG.standard_normal(3), _rotvecs(1)[0]]             # [rho, phi]
    out = _sophus("""
emit(translation=sophuspy.SE3.exp(np.array([1.0, 2.0, 3.0, 0.0, 0.0, 0.0])).matrix(),
     rotation=sophuspy.SE3.exp(np.array([0.0, 0.0, 0.0, 0.0, 0.0, np.pi / 2])).matrix(),
     hat=sophuspy.SE3.hat(inp["xi"]), exp=sophuspy.SE3.exp(inp["xi"]).matrix(),
     log=sophuspy.SE3.exp(inp["xi"]).log())
""", xi=xi)
    pure_translation = np.eye(4)
    pure_translation[:3, 3] = [1.0, 2.0, 3.0]
    np.testing.assert_allclose(out["translation"], pure_translation, atol=1e-15)
    pure_rotation = np.eye(4)
    pure_rotation[:3, :3] = [[0.0, -1, 0], [1, 0, 0], [0, 0, 1]]
    np.testing.assert_allclose(out["rotation"], pure_rotation, atol=1e-15)
    hat = np.zeros((4, 4))
    hat[:3, :3], hat[:3, 3] = _hat3(xi[3:]), xi[:3]
    np.testing.assert_allclose(out["hat"], hat, atol=0)
    np.testing.assert_allclose(out["exp"], expm(hat), atol=1e-13)
    assert not np.allclose(out["exp"][:3, 3], xi[:3])          # the translation is J rho
    np.testing.assert_allclose(out["log"], xi, atol=1e-12)
    # pytransform3d's exponential coordinates put the rotation first: [phi, rho]
    np.testing.assert_allclose(
        out["exp"], ptr.transform_from_exponential_coordinates(np.r_[xi[3:], xi[:3]]), atol=1e-13)
    assert not np.allclose(out["exp"], ptr.transform_from_exponential_coordinates(xi))



# -- Lie groups: tangent order, Jacobian side, adjoint -----------------------------------------
# The book's conventions, from their definitions: twist xi = [rho, phi] (translation first),
# exp((x + d)^) ~ exp((J_l d)^) exp(x^) and exp((x + d)^) ~ exp(x^) exp((J_r d)^),
# T exp(xi^) T^-1 = exp((Ad_T xi)^). A rotation-first library reads P xi; its Jacobians and its
# adjoint are P J P and P Ad P (P swaps the two blocks of three).

P_SWAP = np.block([[np.zeros((3, 3)), np.eye(3)], [np.eye(3), np.zeros((3, 3))]])
TOL_FD = 1e-6           # central differences with h = 1e-6 are good to about 1e-9 here


def _hat6(xi):
    X = np.zeros((4, 4))
    X[:3, :3], X[:3, 3] = _hat3(xi[3:]), xi[:3]
    return X


def _vee3(W):
    return np.array([W[2, 1], W[0, 2], W[1, 0]])


def _vee6(X):
    return np.r_[X[:3, 3], _vee3(X[:3, :3])]


_GROUPS = {
    3: (lambda w: expm(_hat3(w)), lambda R: _vee3(np.real(logm(R)))),
    6: (lambda xi: expm(_hat6(xi)), lambda T: _vee6(np.real(logm(T)))),
}


def _exp6(xi):
    return _GROUPS[6][0](xi)


def _jacobians(x, h=1e-6):
    """Numerical (J_l, J_r) of the book at x: 3 numbers (SO(3)) or 6, [rho, phi] (SE(3))."""
    exp, log = _GROUPS[len(x)]
    E_inv = np.linalg.inv(exp(x))
    J_l, J_r = np.zeros((2, len(x), len(x)))
    for i, d in enumerate(h * np.eye(len(x))):
        plus, minus = exp(x + d), exp(x - d)
        J_l[:, i] = (log(plus @ E_inv) - log(minus @ E_inv)) / (2 * h)
        J_r[:, i] = (log(E_inv @ plus) - log(E_inv @ minus)) / (2 * h)
    return J_l, J_r


def _adjoint(T):
    """Ad_T of the book, [rho, phi]: column i is (T e_i^ T^-1)^vee."""
    T_inv = np.linalg.inv(T)
    return np.column_stack([_vee6(T @ _hat6(e) @ T_inv) for e in np.eye(6)])


def _twists(n):
    """Six numbers whose two blocks of three are both rotation vectors of angle in (0.3, 2.5)."""
    b = RNG.standard_normal((n, 2, 3))
    b *= RNG.uniform(0.3, 2.5, (n, 2, 1)) / np.linalg.norm(b, axis=-1, keepdims=True)
    return b.reshape(n, 6)


UNIT_X_TRANSLATION = np.eye(4)
UNIT_X_TRANSLATION[0, 3] = 1.0


def test_reference_jacobians_and_adjoint_satisfy_their_identities():
    for xi in _twists(3):
        T = _exp6(xi)
        Ad = _adjoint(T)
        R, t = T[:3, :3], T[:3, 3]
        np.testing.assert_allclose(Ad, np.block([[R, _hat3(t) @ R], [np.zeros((3, 3)), R]]),
                                   atol=1e-13)
        for x, ad in [(xi, Ad), (xi[3:], R)]:
            J_l, J_r = _jacobians(x)
            np.testing.assert_allclose(J_l, ad @ J_r, atol=TOL_FD)
            np.testing.assert_allclose(J_r, _jacobians(-x)[0], atol=TOL_FD)
            assert not np.allclose(J_l, J_r, atol=1e-3)


# pytransform3d: exponential coordinates [omega theta, v theta], rotation first; left Jacobians

def test_pytransform3d_exponential_coordinates_are_rotation_first():
    np.testing.assert_allclose(
        ptr.transform_from_exponential_coordinates([0, 0, 0, 1.0, 0, 0]), UNIT_X_TRANSLATION,
        atol=1e-15)
    quarter = ptr.transform_from_exponential_coordinates([0, 0, np.pi / 2, 0, 0, 0])
    np.testing.assert_allclose(quarter[:3, :3] @ X, Y, atol=1e-15)
    for v in _twists(5):
        T = ptr.transform_from_exponential_coordinates(v)
        np.testing.assert_allclose(T, _exp6(P_SWAP @ v), atol=1e-12)
        assert not np.allclose(T, _exp6(v), atol=1e-6)
        np.testing.assert_allclose(ptr.exponential_coordinates_from_transform(T), v, atol=1e-10)


def test_pytransform3d_jacobians_are_left():
    for v in _twists(3):
        J_l, J_r = _jacobians(P_SWAP @ v)
        np.testing.assert_allclose(ptr.left_jacobian_SE3(v), P_SWAP @ J_l @ P_SWAP, atol=TOL_FD)
        assert not np.allclose(ptr.left_jacobian_SE3(v), P_SWAP @ J_r @ P_SWAP, atol=1e-3)
        np.testing.assert_allclose(ptr.left_jacobian_SE3_inv(v),
                                   P_SWAP @ np.linalg.inv(J_l) @ P_SWAP, atol=TOL_FD)
        j_l, j_r = _jacobians(v[:3])
        np.testing.assert_allclose(pr.left_jacobian_SO3(v[:3]), j_l, atol=TOL_FD)
        assert not np.allclose(pr.left_jacobian_SO3(v[:3]), j_r, atol=1e-3)
        np.testing.assert_allclose(pr.left_jacobian_SO3_inv(v[:3]), np.linalg.inv(j_l),
                                   atol=TOL_FD)


def test_pytransform3d_adjoint_is_rotation_first():
    for v in _twists(3):
        T = _exp6(P_SWAP @ v)
        A = ptr.adjoint_from_transform(T)
        np.testing.assert_allclose(A, P_SWAP @ _adjoint(T) @ P_SWAP, atol=1e-13)
        np.testing.assert_array_equal(A[:3, 3:], np.zeros((3, 3)))          # [[R, 0], [t^R, R]]
        np.testing.assert_allclose(A[3:, :3], _hat3(T[:3, 3]) @ T[:3, :3], atol=1e-13)


# GTSAM: Pose3 tangent [omega, v], rotation first; ExpmapDerivative right, LogmapDerivative its
# inverse; retract and localCoordinates apply the update on the right

def test_gtsam_pose3_expmap_is_rotation_first():
    np.testing.assert_allclose(gtsam.Pose3.Expmap(np.array([0, 0, 0, 1.0, 0, 0])).matrix(),
                               UNIT_X_TRANSLATION, atol=1e-15)
    quarter = gtsam.Pose3.Expmap(np.array([0, 0, np.pi / 2, 0, 0, 0])).matrix()
    np.testing.assert_allclose(quarter[:3, :3] @ X, Y, atol=1e-15)
    np.testing.assert_allclose(quarter[:3, 3], 0.0, atol=1e-15)
    for v in _twists(5):
        T = gtsam.Pose3.Expmap(v)
        np.testing.assert_allclose(T.matrix(), _exp6(P_SWAP @ v), atol=1e-12)
        np.testing.assert_allclose(gtsam.Pose3.Logmap(T), v, atol=1e-10)
        np.testing.assert_allclose(gtsam.Rot3.Expmap(v[:3]).matrix(), expm(_hat3(v[:3])),
                                   atol=1e-13)


def test_gtsam_derivatives_are_right_jacobians():
    for v in _twists(3):
        J_l, J_r = _jacobians(P_SWAP @ v)
        D = gtsam.Pose3.ExpmapDerivative(v)
        np.testing.assert_allclose(D, P_SWAP @ J_r @ P_SWAP, atol=TOL_FD)
        assert not np.allclose(D, P_SWAP @ J_l @ P_SWAP, atol=1e-3)
        np.testing.assert_allclose(gtsam.Pose3.LogmapDerivative(gtsam.Pose3.Expmap(v)),
                                   P_SWAP @ np.linalg.inv(J_r) @ P_SWAP, atol=TOL_FD)
        j_l, j_r = _jacobians(v[:3])
        np.testing.assert_allclose(gtsam.Rot3.ExpmapDerivative(v[:3]), j_r, atol=TOL_FD)
        assert not np.allclose(gtsam.Rot3.ExpmapDerivative(v[:3]), j_l, atol=1e-3)
        np.testing.assert_allclose(gtsam.Rot3.LogmapDerivative(v[:3]), np.linalg.inv(j_r),
                                   atol=TOL_FD)


def test_gtsam_adjoint_is_rotation_first_and_retract_is_on_the_right():
    for v in _twists(3):
        T = gtsam.Pose3.Expmap(v)
        M = T.matrix()
        A = T.AdjointMap()
        np.testing.assert_allclose(A, P_SWAP @ _adjoint(M) @ P_SWAP, atol=1e-13)
        np.testing.assert_allclose(A[:3, 3:], 0.0, atol=1e-15)
        d = 1e-2 * RNG.standard_normal(6)
        np.testing.assert_allclose(T.retract(d).matrix(), M @ gtsam.Pose3.Expmap(d).matrix(),
                                   atol=1e-14)
        assert not np.allclose(T.retract(d).matrix(), gtsam.Pose3.Expmap(d).matrix() @ M)
        np.testing.assert_allclose(T.localCoordinates(T.retract(d)), d, atol=1e-12)


# spatialmath-python: twist [v, omega], translation first; exp2jac is the left Jacobian

def test_spatialmath_twist_is_translation_first():
    np.testing.assert_allclose(sm.SE3.Exp([1.0, 0, 0, 0, 0, 0]).A, UNIT_X_TRANSLATION,
                               atol=1e-15)
    tw = sm.Twist3([1.0, 2, 3, 4, 5, 6])
    np.testing.assert_array_equal(tw.v, [1.0, 2, 3])
    np.testing.assert_array_equal(tw.w, [4.0, 5, 6])
    for v in _twists(5):
        T = sm.SE3.Exp(v)
        np.testing.assert_allclose(T.A, _exp6(v), atol=1e-12)
        assert not np.allclose(T.A, _exp6(P_SWAP @ v), atol=1e-6)
        np.testing.assert_allclose(T.log(twist=True), v, atol=1e-10)
        np.testing.assert_allclose(T.log(), _hat6(v), atol=1e-10)


def test_spatialmath_exp2jac_is_left_and_ad_translation_first():
    for v in _twists(3):
        j_l, j_r = _jacobians(v[3:])
        np.testing.assert_allclose(smb.exp2jac(v[3:]), j_l, atol=TOL_FD)
        assert not np.allclose(smb.exp2jac(v[3:]), j_r, atol=1e-3)
        T = sm.SE3.Exp(v)
        np.testing.assert_allclose(T.Ad(), _adjoint(T.A), atol=1e-13)
        np.testing.assert_allclose(T.Ad()[3:, :3], 0.0, atol=1e-15)
        np.testing.assert_allclose(T.jacob(), np.kron(np.eye(2), T.R), atol=1e-15)


# Sophus: translation first (above); the binding has no adjoint and no Jacobian

def test_sophus_se3_exp_log_match_the_reference_and_expose_no_jacobian():
    v = _twists(4)
    out = _sophus("""
emit(exp=[sophuspy.SE3.exp(a).matrix() for a in inp["v"]],
     log=[sophuspy.SE3.exp(a).log() for a in inp["v"]],
     names=" ".join(n for n in dir(sophuspy.SE3) if not n.startswith("_")))
""", v=v)
    np.testing.assert_allclose(out["exp"], [_exp6(a) for a in v], atol=1e-12)
    np.testing.assert_allclose(out["log"], v, atol=1e-10)
    names = out["names"].split()
    assert "exp" in names and "log" in names
    assert not [n for n in names if "adj" in n.lower() or "jac" in n.lower()]


# jaxlie (in .venv-jaxlie): tangent [translation, rotation]; jlog = J_r^-1; adjoint
# translation first

JAXLIE_PYTHON = Path(os.environ.get("RIGIDMOTION_JAXLIE_PYTHON")
                     or Path(__file__).resolve().parent.parent / ".venv-jaxlie" / "bin" / "python")
JAXLIE_PRELUDE = SOPHUS_PRELUDE.replace(
    "import sophuspy", 'import jax\njax.config.update("jax_enable_x64", True)\nimport jaxlie')


def _jaxlie(program, **inputs):
    if not JAXLIE_PYTHON.is_file():
        pytest.fail(f"no jaxlie interpreter at {JAXLIE_PYTHON}: run `make venv` to create "
                    ".venv-jaxlie (requirements-jaxlie.txt), or set RIGIDMOTION_JAXLIE_PYTHON "
                    "to such an interpreter", pytrace=False)
    child = subprocess.run(
        [str(JAXLIE_PYTHON), "-c", JAXLIE_PRELUDE + program], capture_output=True, text=True,
        timeout=300,
        input=json.dumps({k: np.asarray(v, dtype=float).tolist() for k, v in inputs.items()}))
    assert child.returncode == 0, (f"the jaxlie program failed (exit status "
                                   f"{child.returncode}):\n{child.stderr}")
    out = json.loads(child.stdout.strip().splitlines()[-1])
    return {k: v if isinstance(v, str) else np.array(v, dtype=float) for k, v in out.items()}


def test_jaxlie_tangent_is_translation_first_jlog_inverse_right_adjoint_translation_first():
    v = _twists(3)
    out = _jaxlie("""
from importlib.metadata import version
T = [jaxlie.SE3.exp(a) for a in inp["v"]]
emit(version=version("jaxlie"), dtype=str(T[0].parameters().dtype),
     unit=jaxlie.SE3.exp(np.array([1.0, 0, 0, 0, 0, 0])).as_matrix(),
     exp=[t.as_matrix() for t in T], log=[t.log() for t in T],
     jlog=[t.jlog() for t in T], adjoint=[t.adjoint() for t in T],
     so3_jlog=[jaxlie.SO3.exp(a[3:]).jlog() for a in inp["v"]])
""", v=v)
    assert out["version"] == "1.5.0" and out["dtype"] == "float64"
    np.testing.assert_allclose(out["unit"], UNIT_X_TRANSLATION, atol=1e-15)
    np.testing.assert_allclose(out["exp"], [_exp6(a) for a in v], atol=1e-12)
    np.testing.assert_allclose(out["log"], v, atol=1e-10)
    for a, jlog, so3_jlog, ad in zip(v, out["jlog"], out["so3_jlog"], out["adjoint"],
                                     strict=True):
        J_l, J_r = _jacobians(a)
        np.testing.assert_allclose(jlog, np.linalg.inv(J_r), atol=TOL_FD)
        assert not np.allclose(jlog, np.linalg.inv(J_l), atol=1e-3)
        assert not np.allclose(jlog, J_r, atol=1e-3)
        np.testing.assert_allclose(so3_jlog, np.linalg.inv(_jacobians(a[3:])[1]), atol=TOL_FD)
        np.testing.assert_allclose(ad, _adjoint(_exp6(a)), atol=1e-13)
        np.testing.assert_allclose(ad[3:, :3], 0.0, atol=1e-15)


# this package: the sides of its Jacobians, by their definitions

def test_package_so3_jacobians_have_the_sides_of_their_names():
    w = _twists(4)[:, 3:]
    for x, J_l, J_r, J_l_inv, J_r_inv in zip(
            w, rm.so3_left_jacobian(w), rm.so3_right_jacobian(w), rm.so3_left_jacobian_inv(w),
            rm.so3_right_jacobian_inv(w), strict=True):
        ref_l, ref_r = _jacobians(x)
        np.testing.assert_allclose(J_l, ref_l, atol=TOL_FD)
        np.testing.assert_allclose(J_r, ref_r, atol=TOL_FD)
        assert not np.allclose(J_l, ref_r, atol=1e-3)
        np.testing.assert_allclose(J_l_inv, np.linalg.inv(ref_l), atol=TOL_FD)
        np.testing.assert_allclose(J_r_inv, np.linalg.inv(ref_r), atol=TOL_FD)
        # the same sides as pytransform3d's left and GTSAM's right Jacobian
        np.testing.assert_allclose(J_l, pr.left_jacobian_SO3(x), atol=1e-12)
        np.testing.assert_allclose(J_r, gtsam.Rot3.ExpmapDerivative(x), atol=1e-12)


def test_package_se3_twist_is_translation_first_with_the_sides_of_its_names():
    np.testing.assert_allclose(rm.se3_exp([1.0, 0, 0, 0, 0, 0]), UNIT_X_TRANSLATION,
                               atol=1e-15)
    v = _twists(4)
    T = rm.se3_exp(v)
    np.testing.assert_allclose(T, [_exp6(a) for a in v], atol=1e-12)
    np.testing.assert_allclose(rm.se3_log(T), v, atol=1e-10)
    for a, Tk, J_l, J_r, Ad in zip(v, T, rm.se3_left_jacobian(v), rm.se3_right_jacobian(v),
                                   rm.se3_adjoint(T), strict=True):
        ref_l, ref_r = _jacobians(a)
        np.testing.assert_allclose(J_l, ref_l, atol=TOL_FD)
        np.testing.assert_allclose(J_r, ref_r, atol=TOL_FD)
        assert not np.allclose(J_l, ref_r, atol=1e-3)
        np.testing.assert_allclose(Ad, _adjoint(Tk), atol=1e-13)
        np.testing.assert_allclose(Ad[3:, :3], 0.0, atol=1e-15)          # [[R, t^R], [0, R]]
        # rotation-first libraries: the same maps with the blocks swapped
        np.testing.assert_allclose(P_SWAP @ J_l @ P_SWAP, ptr.left_jacobian_SE3(P_SWAP @ a),
                                   atol=1e-10)
        np.testing.assert_allclose(P_SWAP @ J_r @ P_SWAP,
                                   gtsam.Pose3.ExpmapDerivative(P_SWAP @ a), atol=1e-10)
        np.testing.assert_allclose(P_SWAP @ Ad @ P_SWAP, gtsam.Pose3(Tk).AdjointMap(),
                                   atol=1e-13)


def test_package_quat_exp_is_the_quaternion_of_the_rotation_vector():
    w = _twists(5)[:, 3:]
    R = rm.rotation_matrix_from_quat(rm.quat_exp(w))
    np.testing.assert_allclose(R, [expm(_hat3(a)) for a in w], atol=1e-14)
    np.testing.assert_allclose(R, rm.rotation_matrix_from_rotvec(w), atol=1e-14)
    assert not np.allclose(R, [expm(_hat3(2 * a)) for a in w])   # not exp of [0, v]
    np.testing.assert_allclose(rm.quat_exp([0.0, 0, np.pi / 2]), Q90Z, atol=1e-15)
    np.testing.assert_allclose(rm.quat_log(rm.quat_exp(w)), w, atol=1e-13)
