"""The extended-precision references of tests/reference.py, checked against each other.

Each reference is one formula; here the formulas meet: the matrix of a quaternion and the
Rodrigues matrix of the same rotation, a matrix and the rotation vector read back from it,
rotating a vector and multiplying by the matrix, the matrix of a product and the product of
the matrices. They agree to a few longdouble roundings (well below float64's), so that a
wrong sign or a swapped index in any one of them fails here. scipy is the outside check, to
float64 accuracy.
"""

from __future__ import annotations

import ast
import pathlib

import numpy as np
import pytest
import reference as ref
from scipy.spatial.transform import Rotation

LD_EPS = float(np.finfo(np.longdouble).eps)
TIGHT = 64 * LD_EPS          # a few longdouble roundings (longdouble is float64 elsewhere)


@pytest.fixture(scope="module")
def rotations():
    """Unit quaternions with w >= 0 and the rotation vectors of the same rotations."""
    rng = np.random.default_rng(20261217)
    q = rng.normal(size=(2000, 4)).astype(ref.LD)
    q = ref.unit(q)
    q = np.where(q[:, :1] < 0, -q, q)
    s = np.sqrt(np.sum(q[:, 1:] ** 2, axis=-1))
    r = q[:, 1:] * (2 * np.arctan2(s, q[:, 0]) / s)[:, None]
    return q, r


def test_the_references_import_numpy_only():
    tree = ast.parse(pathlib.Path(ref.__file__).read_text(encoding="utf-8"))
    imported = {alias.name.split(".")[0] for node in ast.walk(tree)
                if isinstance(node, ast.Import) for alias in node.names}
    imported |= {node.module.split(".")[0] for node in ast.walk(tree)
                 if isinstance(node, ast.ImportFrom) and node.module}
    assert imported == {"__future__", "numpy"}


def test_references_are_in_longdouble(rotations):
    q, r = rotations
    for out in (ref.matrix_from_quat(q), ref.matrix_from_rotvec(r), ref.quat_product(q, q),
                ref.rotate(q, r), ref.rotvec_from_matrix(ref.matrix_from_quat(q))):
        assert out.dtype == np.longdouble


def test_quaternion_and_rotation_vector_give_one_matrix(rotations):
    q, r = rotations
    M = ref.matrix_from_quat(q)
    assert np.max(np.abs(M - ref.matrix_from_rotvec(r))) < TIGHT
    assert np.max(np.abs(np.swapaxes(M, -1, -2) @ M - np.eye(3))) < TIGHT
    assert np.all(np.abs(np.linalg.det(M.astype(float)) - 1) < 1e-14)


def test_rotation_vector_read_back_from_its_matrix(rotations):
    _, r = rotations
    assert np.max(np.abs(ref.rotvec_from_matrix(ref.matrix_from_rotvec(r)) - r)) < 1e3 * LD_EPS


def test_rotvec_from_matrix_is_minimal_at_special_angles():
    axis = np.array([1.0, -2.0, 0.5]) / np.linalg.norm([1.0, -2.0, 0.5])
    angles = np.array([0.0, 1e-12, 1e-8, 1.0, np.pi - 1e-8])
    r = axis * angles[:, None]
    np.testing.assert_allclose(ref.rotvec_from_matrix(ref.matrix_from_rotvec(r)).astype(float),
                               r, rtol=0, atol=1e-15)
    half = ref.rotvec_from_matrix(np.diag([1.0, -1.0, -1.0]))   # a half turn about x
    np.testing.assert_allclose(np.abs(half.astype(float)), [np.pi, 0, 0], rtol=0, atol=1e-15)


def test_rotate_is_the_matrix_times_the_vector_for_any_scale(rotations):
    q, r = rotations
    scale = np.linspace(1e-3, 1e3, len(q))[:, None]
    got = ref.rotate(q * scale, r)
    expected = np.einsum("nij,nj->ni", ref.matrix_from_quat(q), r)
    assert np.max(np.abs(got - expected)) < TIGHT * 4


def test_matrix_of_a_product_is_the_product_of_the_matrices(rotations):
    q, _ = rotations
    p = np.roll(q, 1, axis=0)
    lhs = ref.matrix_from_quat(ref.quat_product(p, q))
    rhs = ref.matrix_from_quat(p) @ ref.matrix_from_quat(q)
    assert np.max(np.abs(lhs - rhs)) < TIGHT
    # not commutative: the order matters
    assert np.max(np.abs(ref.quat_product(q, p) - ref.quat_product(p, q))) > 0.1


def test_skew_is_the_cross_product(rotations):
    _, r = rotations
    v = np.roll(r, 3, axis=0)
    np.testing.assert_allclose(np.einsum("nij,nj->ni", ref.skew(r), v), np.cross(r, v),
                               rtol=0, atol=TIGHT)


def test_against_scipy(rotations):
    q, r = rotations
    q64, r64 = q.astype(float), r.astype(float)
    rot = Rotation.from_quat(q64[:, [1, 2, 3, 0]])
    np.testing.assert_allclose(ref.matrix_from_quat(q64).astype(float), rot.as_matrix(),
                               rtol=0, atol=1e-15)
    np.testing.assert_allclose(ref.matrix_from_rotvec(r64).astype(float),
                               Rotation.from_rotvec(r64).as_matrix(), rtol=0, atol=2e-15)
    np.testing.assert_allclose(ref.rotvec_from_matrix(rot.as_matrix()).astype(float),
                               rot.as_rotvec(), rtol=0, atol=2e-15)
    v = np.roll(r64, 7, axis=0)
    np.testing.assert_allclose(ref.rotate(q64, v).astype(float), rot.apply(v), rtol=0,
                               atol=1e-14)
    p64 = np.roll(q64, 1, axis=0)
    prod = (Rotation.from_quat(p64[:, [1, 2, 3, 0]]) * rot).as_quat()[:, [3, 0, 1, 2]]
    got = ref.quat_product(p64, q64).astype(float)
    sign = np.where(np.sum(got * prod, axis=-1) < 0, -1.0, 1.0)[:, None]  # scipy may flip q
    np.testing.assert_allclose(got, sign * prod, rtol=0, atol=1e-15)
