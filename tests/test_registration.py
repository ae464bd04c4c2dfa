"""Absolute orientation (book chapter "Rotation and pose from matched points").

The references do not use the package's code: the known transform of synthetic data, scipy's
``Rotation.align_vectors``, the SVD form of Kabsch and Umeyama written here in numpy, and
the quadratic form of Horn's matrix checked against scipy's rotation matrices.
"""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import assume, given
from hypothesis import strategies as st
from scipy.spatial.transform import Rotation

from rigidmotion import absolute_orientation
from rigidmotion import registration as _public
from rigidmotion.registration import GAP_RTOL, Registration

RNG_SEED = 20261217
_TETRA = np.array([[0.0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]])


def _problems(rng, count, n, noise=0.0, scale=False):
    R = Rotation.random(count, random_state=int(rng.integers(2**31))).as_matrix()
    t = rng.normal(scale=5.0, size=(count, 3))
    s = rng.uniform(0.3, 3.0, size=count) if scale else np.ones(count)
    a = rng.normal(size=(count, n, 3))
    b = s[:, None, None] * a @ np.swapaxes(R, -1, -2) + t[:, None, :]
    b = b + rng.normal(scale=noise, size=b.shape) if noise else b
    return a, b, R, t, s


def _svd_solution(a, b, w, with_scale):
    """Umeyama's solution for one problem, written from the paper in numpy."""
    w = w / w.sum()
    mu_a, mu_b = w @ a, w @ b
    a_c, b_c = a - mu_a, b - mu_b
    cov = (w[:, None] * b_c).T @ a_c                 # Sigma_ba = sum w b' a'^T
    U, d, Vt = np.linalg.svd(cov)
    S = np.diag([1.0, 1.0, np.sign(np.linalg.det(U) * np.linalg.det(Vt))])
    R = U @ S @ Vt
    s = np.trace(np.diag(d) @ S) / np.sum(w[:, None] * a_c**2) if with_scale else 1.0
    return R, mu_b - s * R @ mu_a, s


def _horn_table(M):
    """Horn's matrix N written from his paper (S_xy = M[..., 0, 1], ...), in numpy."""
    S = {p + r: M[..., i, j] for i, p in enumerate("xyz") for j, r in enumerate("xyz")}
    rows = [[S["xx"] + S["yy"] + S["zz"], S["yz"] - S["zy"], S["zx"] - S["xz"], S["xy"] - S["yx"]],
            [S["yz"] - S["zy"], S["xx"] - S["yy"] - S["zz"], S["xy"] + S["yx"], S["zx"] + S["xz"]],
            [S["zx"] - S["xz"], S["xy"] + S["yx"], -S["xx"] + S["yy"] - S["zz"], S["yz"] + S["zy"]],
            [S["xy"] - S["yx"], S["zx"] + S["xz"], S["yz"] + S["zy"], -S["xx"] - S["yy"] + S["zz"]]]
    return np.stack([np.stack(r, axis=-1) for r in rows], axis=-2)


def mutation_battery():
    """Fast checks of the kernel and the public function against references that do not use
    the generated code; raises AssertionError on a mismatch (used by tests/test_mutation.py).

    Every entry of Horn's matrix is reached: q^T N(M) q = tr(R(q) M) for unit quaternions q
    and random M, with R(q) from scipy; and absolute_orientation recovers known transforms.
    """
    rng = np.random.default_rng(RNG_SEED + 99)
    M = rng.normal(size=(40, 3, 3))
    N = np.empty((40, 4, 4))
    _public._gen.horn_matrix(M, N)      # looked up at call time: the module under test
    quats = rng.normal(size=(40, 6, 4))
    quats /= np.linalg.norm(quats, axis=-1, keepdims=True)
    R_q = Rotation.from_quat(np.roll(quats, -1, axis=-1).reshape(-1, 4)).as_matrix()
    R_q = R_q.reshape(40, 6, 3, 3)
    quadratic = np.einsum("pki,pij,pkj->pk", quats, N, quats)
    trace = np.einsum("pkij,pji->pk", R_q, M)
    np.testing.assert_allclose(quadratic, trace, atol=1e-12)
    np.testing.assert_allclose(N, np.swapaxes(N, -1, -2), atol=0)
    np.testing.assert_allclose(N, _horn_table(M), atol=1e-15)
    # the characteristic polynomial and the adjugate, against numpy's det and inverse of N
    # built here from Horn's table (entries indexed by the component order x, y, z)
    N_ref = _horn_table(M)
    c2, c1, c0 = np.empty(40), np.empty(40), np.empty(40)
    _public._gen.horn_quartic(M, c2, c1, c0)
    np.testing.assert_allclose(c2, -2.0 * np.sum(M * M, axis=(1, 2)), rtol=1e-12)
    np.testing.assert_allclose(c1, -8.0 * np.linalg.det(M), rtol=1e-10, atol=1e-12)
    np.testing.assert_allclose(c0, np.linalg.det(N_ref), rtol=1e-10, atol=1e-12)
    lam = rng.normal(size=40)
    shifted = N_ref - lam[:, None, None] * np.eye(4)
    adj = np.empty((40, 4, 4))
    _public._gen.horn_adjugate(M, lam, adj)
    np.testing.assert_allclose(adj, np.linalg.det(shifted)[:, None, None]
                               * np.linalg.inv(shifted), rtol=1e-9, atol=1e-9)
    a, b, R, t, s = _problems(rng, 30, 7, scale=True)
    fit = absolute_orientation(a, b, with_scale=True)
    np.testing.assert_allclose(fit.R, R, atol=1e-12)
    np.testing.assert_allclose(fit.t, t, atol=1e-11)
    np.testing.assert_allclose(fit.s, s, rtol=1e-12)


def test_mutation_battery_passes():
    mutation_battery()


# -- exact recovery ----------------------------------------------------------------------------


@pytest.mark.parametrize("with_scale", [False, True])
def test_noise_free_data_give_the_known_transform(with_scale):
    rng = np.random.default_rng(RNG_SEED)
    a, b, R, t, s = _problems(rng, 500, 9, scale=with_scale)
    fit = absolute_orientation(a, b, with_scale=with_scale)
    assert isinstance(fit, Registration)
    assert fit.R.shape == (500, 3, 3) and fit.t.shape == (500, 3) and fit.s.shape == (500,)
    assert fit.residual.shape == (500,)
    np.testing.assert_allclose(fit.R, R, atol=2e-14)
    np.testing.assert_allclose(fit.t, t, atol=2e-13)
    np.testing.assert_allclose(fit.s, s, rtol=2e-14)
    assert fit.residual.max() < 1e-22
    np.testing.assert_allclose(np.linalg.det(fit.R), 1.0, atol=1e-14)


def test_the_first_three_fields_unpack_like_r_t_s():
    rng = np.random.default_rng(RNG_SEED + 1)
    a, b, R, t, _ = _problems(rng, 1, 5)
    R_fit, t_fit, s_fit = absolute_orientation(a[0], b[0])[:3]
    np.testing.assert_allclose(R_fit, R[0], atol=1e-14)
    np.testing.assert_allclose(t_fit, t[0], atol=1e-13)
    assert s_fit == 1.0 and np.ndim(s_fit) == 0


def test_three_points_suffice_and_a_plane_is_not_degenerate():
    rng = np.random.default_rng(RNG_SEED + 2)
    a, b, R, t, _ = _problems(rng, 50, 3)
    np.testing.assert_allclose(absolute_orientation(a, b).R, R, atol=1e-12)
    a[..., 2] = 0.0                                   # coplanar clouds
    b = a @ np.swapaxes(R, -1, -2) + t[:, None, :]
    np.testing.assert_allclose(absolute_orientation(a, b).R, R, atol=1e-12)


# -- against scipy and the SVD form ----------------------------------------------------------


def test_agrees_with_scipy_align_vectors_one_problem_at_a_time():
    rng = np.random.default_rng(RNG_SEED + 3)
    a, b, _, _, _ = _problems(rng, 40, 10, noise=0.2)
    w = rng.uniform(0.0, 3.0, size=(40, 10))
    fit = absolute_orientation(a, b, w)
    for k in range(40):
        wk = w[k] / w[k].sum()
        a_c, b_c = a[k] - wk @ a[k], b[k] - wk @ b[k]
        # scipy finds the rotation that maps its second argument onto its first
        R_scipy = Rotation.align_vectors(b_c, a_c, weights=w[k])[0].as_matrix()
        np.testing.assert_allclose(fit.R[k], R_scipy, atol=1e-10)


@pytest.mark.parametrize("with_scale", [False, True])
def test_agrees_with_umeyamas_svd_solution(with_scale):
    rng = np.random.default_rng(RNG_SEED + 4)
    a, b, _, _, _ = _problems(rng, 60, 8, noise=0.5, scale=True)
    w = rng.uniform(0.1, 2.0, size=(60, 8))
    fit = absolute_orientation(a, b, w, with_scale=with_scale)
    for k in range(60):
        R, t, s = _svd_solution(a[k], b[k], w[k], with_scale)
        np.testing.assert_allclose(fit.R[k], R, atol=1e-10)
        np.testing.assert_allclose(fit.t[k], t, atol=1e-9)
        np.testing.assert_allclose(fit.s[k], s, rtol=1e-10)
        moved = s * a[k] @ R.T + t
        np.testing.assert_allclose(fit.residual[k], np.sum(w[k] * np.sum((b[k] - moved) ** 2, -1)),
                                   rtol=1e-9)


def test_a_mirror_image_gives_the_best_rotation_not_the_reflection():
    rng = np.random.default_rng(RNG_SEED + 5)
    a = rng.normal(size=(25, 3))
    mirror = Rotation.from_rotvec([0.2, 0.9, -0.4]).as_matrix() @ np.diag([1.0, -1.0, 1.0])
    b = a @ mirror.T
    U, _, Vt = np.linalg.svd((b - b.mean(0)).T @ (a - a.mean(0)))
    assert np.linalg.det(U @ Vt) < 0                 # the plain SVD solution is the mirror
    fit = absolute_orientation(a, b)
    assert np.linalg.det(fit.R) == pytest.approx(1.0, abs=1e-14)
    R, _, _ = _svd_solution(a, b, np.ones(25), False)
    np.testing.assert_allclose(fit.R, R, atol=1e-12)
    assert fit.residual > 0.1 * np.sum((b - b.mean(0)) ** 2)   # a rotation cannot fit a mirror


def test_rotation_error_falls_with_the_noise():
    rng = np.random.default_rng(RNG_SEED + 6)
    a, b, R, _, _ = _problems(rng, 300, 10)
    medians = []
    for sigma in (1e-6, 1e-4, 1e-2):
        fit = absolute_orientation(a, b + rng.normal(scale=sigma, size=b.shape))
        err = Rotation.from_matrix(np.swapaxes(R, -1, -2) @ fit.R).magnitude()
        medians.append(np.median(err))
    ratios = np.array(medians[1:]) / np.array(medians[:-1])
    assert np.all((ratios > 50) & (ratios < 200)), ratios


def test_horn_matrix_eigenvalues_are_the_signed_sums_of_singular_values():
    rng = np.random.default_rng(RNG_SEED + 7)
    M = rng.normal(size=(200, 3, 3))
    N = np.empty((200, 4, 4))
    _public._gen.horn_matrix(M, N)
    lam = np.linalg.eigvalsh(N)
    d = np.linalg.svd(M, compute_uv=False)
    sign = np.sign(np.linalg.det(M))
    np.testing.assert_allclose(lam[:, 3], d[:, 0] + d[:, 1] + sign * d[:, 2], atol=1e-12)
    np.testing.assert_allclose(lam.sum(axis=-1), 0.0, atol=1e-12)


# -- batching and weights --------------------------------------------------------------------


def test_batches_broadcast_like_one_problem_at_a_time():
    rng = np.random.default_rng(RNG_SEED + 8)
    a = rng.normal(size=(2, 1, 6, 3))
    b = rng.normal(size=(1, 3, 6, 3))
    w = rng.uniform(0.5, 1.5, size=(6,))               # one set of weights for all problems
    fit = absolute_orientation(a, b, w, with_scale=True)
    assert fit.R.shape == (2, 3, 3, 3) and fit.t.shape == (2, 3, 3) and fit.s.shape == (2, 3)
    for i in range(2):
        for j in range(3):
            one = absolute_orientation(a[i, 0], b[0, j], w, with_scale=True)
            for got, expected in zip((fit.R[i, j], fit.t[i, j], fit.s[i, j],
                                      fit.residual[i, j]), one, strict=True):
                np.testing.assert_allclose(got, expected, rtol=1e-12, atol=1e-13)


def test_weights_per_problem_and_zero_weights_drop_points():
    rng = np.random.default_rng(RNG_SEED + 9)
    a, b, R, t, _ = _problems(rng, 20, 8)
    b_bad = b.copy()
    b_bad[:, 5:] += 100.0                              # outliers, weighted out
    w = np.ones((20, 8))
    w[:, 5:] = 0.0
    fit = absolute_orientation(a, b_bad, w)
    np.testing.assert_allclose(fit.R, R, atol=1e-12)
    np.testing.assert_allclose(fit.t, t, atol=1e-11)
    assert fit.residual.max() < 1e-20
    # scaling the weights changes nothing but the residual
    fit_noisy = absolute_orientation(a, b_bad, w + 0.1)
    scaled = absolute_orientation(a, b_bad, 8.0 * (w + 0.1))
    np.testing.assert_allclose(scaled.R, fit_noisy.R, atol=1e-13)
    np.testing.assert_allclose(scaled.residual, 8.0 * fit_noisy.residual, rtol=1e-12)


def test_an_empty_batch_gives_empty_results():
    fit = absolute_orientation(np.zeros((0, 2, 5, 3)), np.zeros((5, 3)), with_scale=True)
    assert [x.shape for x in fit] == [(0, 2, 3, 3), (0, 2, 3), (0, 2), (0, 2)]


def test_integer_weights_and_lists_are_accepted():
    a = [[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]
    fit = absolute_orientation(a, a, [1, 2, 3, 4])
    np.testing.assert_allclose(fit.R, np.eye(3), atol=1e-15)


@given(st.integers(-1000, 1000), st.integers(-1000, 1000))
def test_any_magnitude_of_points_and_weights(k_points, k_weights):
    # the residual, a rounding error times w |b|^2, must stay in range: w |b|^2 < 2^900
    assume(2 * k_points + k_weights < 900)
    rng = np.random.default_rng(abs(k_points) + 7)
    a, b, R, t, _ = _problems(rng, 1, 6)
    scale, w = 2.0**k_points, np.full(6, 2.0**k_weights)
    fit = absolute_orientation(a[0] * scale, b[0] * scale, w)
    np.testing.assert_allclose(fit.R, R[0], atol=1e-12)
    np.testing.assert_allclose(fit.t, t[0] * scale, rtol=0, atol=1e-11 * scale)


def test_far_apart_magnitudes_of_a_and_b_with_scale():
    rng = np.random.default_rng(RNG_SEED + 10)
    a, _, R, _, _ = _problems(rng, 1, 6)
    fit = absolute_orientation(a[0] * 1e-300, (a[0] @ R[0].T) * 1e-10, with_scale=True)
    np.testing.assert_allclose(fit.R, R[0], atol=1e-12)
    np.testing.assert_allclose(fit.s, 1e290, rtol=1e-12)


def test_a_scale_beyond_the_float_range_raises():
    a = _TETRA * 1e-200
    b = _TETRA * 1e150                                # s = 1e350
    with pytest.raises(ValueError, match=r"^absolute_orientation: the scale s of 1 problem"):
        absolute_orientation(a, b, with_scale=True)
    fit = absolute_orientation(a, b)                  # without the scale: R is defined
    np.testing.assert_allclose(fit.R, np.eye(3), atol=1e-15)


# -- degenerate and bad inputs ---------------------------------------------------------------

_UNDETERMINED = r"^absolute_orientation: the rotation of (\d+) problem\(s\) is not determined"


@pytest.mark.parametrize("a, b, w", [
    (_TETRA[:2], _TETRA[:2], None),                                   # two points
    (_TETRA[:1], _TETRA[:1], None),                                   # one point
    (np.outer(np.arange(6.0), [1, -2, 0.5]), _TETRA[[0, 1, 2, 3, 1, 2]], None),  # a collinear
    (_TETRA[[0, 1, 2, 3, 1, 2]], np.outer(np.arange(6.0), [1, -2, 0.5]), None),  # b collinear
    (np.ones((5, 3)), _TETRA[[0, 1, 2, 3, 0]], None),                 # coincident a
    (_TETRA, np.full((4, 3), 2.0), None),                            # all b equal
    (_TETRA, _TETRA, [1.0, 1.0, 0.0, 0.0]),                           # two with weight
])
def test_undetermined_rotations_raise(a, b, w):
    with pytest.raises(ValueError, match=_UNDETERMINED):
        absolute_orientation(a, b, w)


def test_the_error_counts_the_undetermined_problems():
    rng = np.random.default_rng(RNG_SEED + 11)
    a, b, _, _, _ = _problems(rng, 10, 5)
    a[[2, 5, 7]] = np.outer(np.arange(5.0), [0.3, 0.1, 2.0])       # three collinear problems
    with pytest.raises(ValueError, match=_UNDETERMINED) as info:
        absolute_orientation(a, b)
    assert "of 3 problem(s)" in str(info.value)


def test_nearly_collinear_points_are_refused_only_below_the_threshold():
    line = np.outer(np.linspace(-1, 1, 7), [1.0, 0.0, 0.0])
    bump = np.zeros((7, 3))
    bump[3, 1] = 1.0
    R = Rotation.from_rotvec([0.1, 0.2, 0.3]).as_matrix()
    # the gap is about 2 d2 / (d1 + d2) for b = R a, with d2 ~ height^2 * 6/7
    fine = line + 1e-3 * bump
    np.testing.assert_allclose(absolute_orientation(fine, fine @ R.T).R, R, atol=1e-9)
    thin = line + 1e-6 * bump                         # relative gap ~ 1e-12 < 2^-26
    assert 1e-12 * 3 < GAP_RTOL
    with pytest.raises(ValueError, match=_UNDETERMINED):
        absolute_orientation(thin, thin @ R.T)


@pytest.mark.parametrize("w, message", [
    ([1.0, -1.0, 1.0, 1.0], r"'weights' has negative values in 1 problem"),
    (np.zeros(4), r"'weights' sums to zero in 1 problem"),
    ([[1.0, 1.0, 1.0, 1.0], [0.0, 0.0, 0.0, 0.0]], r"'weights' sums to zero in 1 problem"),
    ([1.0, np.nan, 1.0, 1.0], r"'weights' contains NaN or infinite"),
    ([1.0, 1.0, 1.0], r"'weights' must have shape \(\.\.\., 4\)"),
])
def test_bad_weights_raise_naming_weights(w, message):
    with pytest.raises(ValueError, match=r"^absolute_orientation: .*" + message):
        absolute_orientation(_TETRA, _TETRA, w)


@pytest.mark.parametrize("a, b, message", [
    (_TETRA, _TETRA[:3], r"same number of points, got 4 and 3"),
    (np.zeros((0, 3)), np.zeros((0, 3)), r"'a' holds no points"),
    (np.zeros(3), np.zeros(3), r"'a' must have shape \(\.\.\., n, 3\)"),
    (np.zeros((4, 2)), _TETRA, r"'a' must have shape \(\.\.\., 3\)"),
    (_TETRA, np.full((4, 3), np.inf), r"'b' contains NaN or infinite"),
    (np.zeros((2, 4, 3)) + _TETRA, np.zeros((3, 4, 3)) + _TETRA, r"incompatible batch shapes"),
])
def test_bad_points_raise_naming_the_argument(a, b, message):
    with pytest.raises(ValueError, match=r"^absolute_orientation: .*" + message):
        absolute_orientation(a, b)


# -- the two routes to the eigenvector --------------------------------------------------------


def test_the_adjugate_route_gives_the_eigensolvers_eigenvector():
    rng = np.random.default_rng(RNG_SEED + 12)
    M = rng.normal(size=(3000, 3, 3))
    M[::3] += 5.0 * np.eye(3)                          # well-separated top eigenvalues, too
    N = _horn_table(M)
    values, vectors = np.linalg.eigh(N)
    q = _public._top_eigenvector(M, np.full(3000, 1e3))
    q /= np.linalg.norm(q, axis=-1, keepdims=True)
    sign = np.sign(np.sum(q * vectors[:, :, 3], axis=-1))
    np.testing.assert_allclose(q * sign[:, None], vectors[:, :, 3], atol=1e-10)


@pytest.mark.parametrize("with_scale", [False, True])
def test_both_routes_agree_on_a_batch(with_scale, monkeypatch):
    rng = np.random.default_rng(RNG_SEED + 13)
    a, b, _, _, _ = _problems(rng, 400, 6, noise=0.3, scale=True)
    fast = absolute_orientation(a, b, with_scale=with_scale)
    monkeypatch.setattr(_public, "CERTIFIED_GAP", 1e300)   # nothing certified: all by eigh
    slow = absolute_orientation(a, b, with_scale=with_scale)
    for x, y in zip(fast, slow, strict=True):
        np.testing.assert_allclose(x, y, rtol=1e-10, atol=1e-11)


def test_identity_half_turns_and_near_half_turns_are_recovered():
    axes = np.array([[1, 0, 0], [0, 1, 0], [0, 0, 1], [1, 1, 1], [1, -2, 0.5]], float)
    axes /= np.linalg.norm(axes, axis=1, keepdims=True)
    angles = [0.0, 1e-12, 1e-8, np.pi / 2, np.pi - 1e-8, np.pi]
    R = Rotation.from_rotvec(np.array([u * t for u in axes for t in angles])).as_matrix()
    rng = np.random.default_rng(RNG_SEED + 14)
    a = rng.normal(size=(R.shape[0], 8, 3))
    fit = absolute_orientation(a, a @ np.swapaxes(R, -1, -2) + 1.0)
    np.testing.assert_allclose(fit.R, R, atol=1e-14)
