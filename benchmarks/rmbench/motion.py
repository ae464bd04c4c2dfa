"""The three tasks of rigid motions: their inputs (random and hard) and references.

=======================  ====================================================================
task                     input -> output
=======================  ====================================================================
se3_exp                  twists xi = [rho, phi] (N, 6), translation first -> T (N, 4, 4)
se3_log                  rigid motions T (N, 4, 4) -> twists [rho, phi] (N, 6), |phi| <= pi
absolute_orientation     N problems of 10 matched points a, b (N, 10, 3) each ->
                         [R | t] (N, 3, 4), minimising sum_i |b_i - (R a_i + t)|^2
=======================  ====================================================================

The references are computed in two ways that share no code with rigidmotion nor with each
other's formulas. The random inputs (1e5 items) use ``numpy.longdouble`` (x86-64: a 64-bit
significand): the closed forms of the exponential of se(3) with Taylor series below 0.5 rad,
the inverse of the left Jacobian V by its adjugate, and the rotation of a registration as the
orthogonal polar factor of the cross-covariance matrix H = sum_i b'_i a'_i^T by Newton's
iteration X <- (X + X^-T) / 2 (with Higham's scaling). The hard cases use mpmath at
``MP_DIGITS`` digits: the same closed forms without any series (at 50 digits the
cancellation of 1 - cos at 1e-12 rad leaves 26 digits), ``mpmath.lu_solve`` for V and the
SVD (``mpmath.svd_r``) for the polar factor. ``tests/test_benchmark.py`` checks the two
against each other.

Matrix inputs (``se3_log``) are the reference exponentials rounded to float64; the reference
log of such an input is ``[V(phi)^-1 t, phi]`` with the input's own (rounded) translation t, so
that the translation part is exact for the input given. At an angle within ``PI_WINDOW`` of pi
the twist of the other direction of the axis, ``phi' = phi - 2 pi phi / |phi|`` with
``rho' = V(phi')^-1 t``, is the same motion and is accepted too.

N = 1e6 registration problems of 10 points would be 480 MB of input (a and b, float64) on a
machine whose other tasks stream 176 MB at most: the task is timed up to ``MAX_N`` problems.
"""

from __future__ import annotations

import math

import numpy as np

LD = np.longdouble
PI_LD = 4 * np.arctan(LD(1))  # pi in longdouble (LD(np.pi) would be float64's pi)

#: The tasks of this module: (title, float64 values read + written per item).
MOTION_TASKS = {
    "se3_exp": ("twist → rigid motion", 6 + 16),
    "se3_log": ("rigid motion → twist", 16 + 6),
    "absolute_orientation": ("absolute orientation (10 points)", 2 * 10 * 3 + 12),
}

#: The largest N timed for a task (others: the run's sizes).
MAX_N = {"absolute_orientation": 10**5}

#: Points per registration problem; noise added to b = R a + t in the random problems.
POINTS = 10
NOISE = 0.01

#: Digits of the mpmath references of the hard cases.
MP_DIGITS = 50

#: Within this of pi both twists of a rotation by pi (either direction of the axis) count.
PI_WINDOW = 1e-15

HARD_ANGLES = [("0", 0.0), ("1e-12", 1e-12), ("1e-8", 1e-8), ("pi-1e-8", math.pi - 1e-8),
               ("pi", math.pi)]
HARD_AXES = [(1, 0, 0), (0, 1, 0), (0, 0, 1), (-1, 0, 0), (0, -1, 0), (0, 0, -1),
             (1, 1, 0), (1, 0, 1), (0, 1, 1), (1, -1, 0), (1, 1, 1), (-1, 1, 1), (1, -1, 1),
             (1, 1, -1)]
#: Random axes added to the fixed ones (fixed seed), and the seed of the hard translations.
HARD_RANDOM_AXES = 6
HARD_SEED = 15


# -- longdouble references (random inputs) ---------------------------------------------------


def _coefficients(theta):
    """A = sin t / t, B = (1 - cos t) / t^2, C = (t - sin t) / t^3 in longdouble."""
    theta = np.asarray(theta, dtype=LD)
    t2 = theta * theta
    small = theta < LD(0.5)
    safe = np.where(small, LD(1), theta)
    s, c = np.sin(safe), np.cos(safe)
    closed = (s / safe, (1 - c) / (safe * safe), (safe - s) / (safe * safe * safe))
    series = [_taylor(t2, start) for start in (1, 2, 3)]
    return tuple(np.where(small, ser, clo) for ser, clo in zip(series, closed, strict=True))


def _taylor(t2, start, terms=16):
    """sum_{k < terms} (-1)^k t2^k / (2k + start)!, evaluated from the last term (longdouble)."""
    out = np.zeros_like(t2)
    for k in reversed(range(terms)):
        out = LD(1) / LD(math.factorial(2 * k + start)) - t2 * out
    return out


def _hat(v):
    """Cross-product matrices of vectors (..., 3), any dtype."""
    z = np.zeros_like(v[..., 0])
    x, y, w = v[..., 0], v[..., 1], v[..., 2]
    return np.stack([np.stack([z, -w, y], -1), np.stack([w, z, -x], -1),
                     np.stack([-y, x, z], -1)], -2)


def _inv3(M):
    """Inverses of 3x3 matrices by the adjugate (longdouble, vectorised)."""
    a = M
    cof = np.empty_like(a)
    for i in range(3):
        for j in range(3):
            r = [k for k in range(3) if k != i]
            c = [k for k in range(3) if k != j]
            minor = (a[..., r[0], c[0]] * a[..., r[1], c[1]]
                     - a[..., r[0], c[1]] * a[..., r[1], c[0]])
            cof[..., i, j] = (-1) ** (i + j) * minor
    det = np.sum(a[..., 0, :] * cof[..., 0, :], axis=-1)
    return np.swapaxes(cof, -1, -2) / det[..., None, None]


def _rotation_and_v(phi):
    """R = exp(phi^) and the left Jacobian V of rotation vectors phi (..., 3), longdouble."""
    phi = np.asarray(phi, dtype=LD)
    theta = np.sqrt(np.sum(phi * phi, axis=-1))
    A, B, C = (x[..., None, None] for x in _coefficients(theta))
    K = _hat(phi)
    K2 = K @ K
    eye = np.eye(3, dtype=LD)
    return eye + A * K + B * K2, eye + B * K + C * K2


def se3_exp_ld(xi):
    """exp of twists [rho, phi] (..., 6) as 4x4 matrices, longdouble."""
    xi = np.asarray(xi, dtype=LD)
    R, V = _rotation_and_v(xi[..., 3:])
    T = np.zeros(xi.shape[:-1] + (4, 4), dtype=LD)
    T[..., :3, :3] = R
    T[..., :3, 3] = np.einsum("...ij,...j->...i", V, xi[..., :3])
    T[..., 3, 3] = 1
    return T


def se3_log_reference_ld(phi, t):
    """[V(phi)^-1 t, phi] and the twist of the other direction of the axis (longdouble):
    ``(ref, alt)``; ``alt`` equals ``ref`` where the angle is not within PI_WINDOW of pi."""
    phi = np.asarray(phi, dtype=LD)
    t = np.asarray(t, dtype=LD)
    theta = np.sqrt(np.sum(phi * phi, axis=-1))
    _, V = _rotation_and_v(phi)
    ref = np.concatenate([np.einsum("...ij,...j->...i", _inv3(V), t), phi], axis=-1)
    near = theta > PI_LD - LD(PI_WINDOW)
    phi2 = phi - 2 * PI_LD * phi / np.where(theta == 0, 1, theta)[..., None]
    _, V2 = _rotation_and_v(phi2)
    alt = np.concatenate([np.einsum("...ij,...j->...i", _inv3(V2), t), phi2], axis=-1)
    return ref, np.where(near[..., None], alt, ref)


def polar_rotation_ld(H, iterations=40):
    """The orthogonal polar factor of 3x3 matrices H (det H > 0), by Newton's iteration
    X <- (g X + X^-T / g) / 2 with Higham's scaling g = (|X^-1|_F / |X|_F)^(1/2) while the
    iterate moves, in longdouble."""
    X = np.asarray(H, dtype=LD).copy()
    for k in range(iterations):
        Xi = _inv3(X)
        g = np.sqrt(np.sqrt(np.sum(Xi * Xi, axis=(-1, -2)) / np.sum(X * X, axis=(-1, -2))))
        if k >= 8:
            g = np.ones_like(g)
        X = (g[..., None, None] * X + np.swapaxes(Xi, -1, -2) / g[..., None, None]) / 2
    return X


def registration_ld(a, b):
    """[R | t] of the least-squares registration of a onto b (..., n, 3), longdouble."""
    a, b = np.asarray(a, dtype=LD), np.asarray(b, dtype=LD)
    ca, cb = a.mean(axis=-2), b.mean(axis=-2)
    H = np.einsum("...ni,...nj->...ij", b - cb[..., None, :], a - ca[..., None, :])
    R = polar_rotation_ld(H)
    t = cb - np.einsum("...ij,...j->...i", R, ca)
    return np.concatenate([R, t[..., None]], axis=-1)


# -- mpmath references (hard cases) ----------------------------------------------------------


def _mp():
    import mpmath

    ctx = mpmath.MPContext()
    ctx.dps = MP_DIGITS
    return ctx


def _mp_rotation_and_v(mp, phi):
    phi = [mp.mpf(x) for x in phi]
    theta = mp.sqrt(sum(x * x for x in phi))
    K = mp.matrix([[0, -phi[2], phi[1]], [phi[2], 0, -phi[0]], [-phi[1], phi[0], 0]])
    K2 = K * K
    eye = mp.eye(3)
    if theta == 0:
        return eye, eye, theta
    A = mp.sin(theta) / theta
    B = (1 - mp.cos(theta)) / theta**2
    C = (theta - mp.sin(theta)) / theta**3
    return eye + A * K + B * K2, eye + B * K + C * K2, theta


def se3_exp_mp(xi):
    """exp of twists (n, 6) at MP_DIGITS digits, rounded to longdouble."""
    mp = _mp()
    out = np.zeros((len(xi), 4, 4), dtype=LD)
    for k, x in enumerate(np.asarray(xi, dtype=np.float64)):
        R, V, _ = _mp_rotation_and_v(mp, x[3:])
        t = V * mp.matrix([mp.mpf(float(v)) for v in x[:3]])
        for i in range(3):
            for j in range(3):
                out[k, i, j] = LD(mp.nstr(R[i, j], 30))
            out[k, i, 3] = LD(mp.nstr(t[i], 30))
        out[k, 3, 3] = 1
    return out


def se3_log_reference_mp(phi, t):
    """As :func:`se3_log_reference_ld`, at MP_DIGITS digits (float64 phi and t, (n, 3))."""
    mp = _mp()
    pi = mp.pi
    ref = np.zeros((len(phi), 6), dtype=LD)
    alt = np.zeros_like(ref)
    for k, (p, tt) in enumerate(zip(np.asarray(phi, np.float64), np.asarray(t, np.float64),
                                    strict=True)):
        pm = [mp.mpf(float(x)) for x in p]
        tm = mp.matrix([mp.mpf(float(x)) for x in tt])
        _, V, theta = _mp_rotation_and_v(mp, pm)
        rho = mp.lu_solve(V, tm)
        ref[k] = [LD(mp.nstr(x, 30)) for x in list(rho) + pm]
        if theta > pi - mp.mpf(PI_WINDOW):
            p2 = [x - 2 * pi * x / theta for x in pm]
            _, V2, _ = _mp_rotation_and_v(mp, p2)
            rho2 = mp.lu_solve(V2, tm)
            alt[k] = [LD(mp.nstr(x, 30)) for x in list(rho2) + p2]
        else:
            alt[k] = ref[k]
    return ref, alt


def registration_mp(a, b):
    """[R | t] of the registration of a onto b (n, m, 3) at MP_DIGITS digits (SVD)."""
    mp = _mp()
    out = np.zeros((len(a), 3, 4), dtype=LD)
    for k, (pa, pb) in enumerate(zip(np.asarray(a, np.float64), np.asarray(b, np.float64),
                                     strict=True)):
        A = [[mp.mpf(float(x)) for x in row] for row in pa]
        B = [[mp.mpf(float(x)) for x in row] for row in pb]
        m = len(A)
        ca = [sum(r[i] for r in A) / m for i in range(3)]
        cb = [sum(r[i] for r in B) / m for i in range(3)]
        H = mp.matrix(3, 3)
        for ra, rb in zip(A, B, strict=True):
            for i in range(3):
                for j in range(3):
                    H[i, j] += (rb[i] - cb[i]) * (ra[j] - ca[j])
        U, S, Vt = mp.svd_r(H)
        d = mp.det(U * Vt)
        D = mp.diag([1, 1, 1 if d > 0 else -1])
        R = U * D * Vt
        t = mp.matrix(cb) - R * mp.matrix(ca)
        for i in range(3):
            for j in range(3):
                out[k, i, j] = LD(mp.nstr(R[i, j], 30))
            out[k, i, 3] = LD(mp.nstr(t[i], 30))
    return out


# -- inputs ----------------------------------------------------------------------------------


def _unit_rows(v):
    v = np.asarray(v, dtype=np.float64)
    return v / np.linalg.norm(v, axis=-1, keepdims=True)


def random_twists(rng, n, rotvecs):
    """Twists [rho, phi]: rho standard normal, phi the given rotation vectors (|phi| <= pi)."""
    return np.concatenate([rng.normal(size=(n, 3)), rotvecs], axis=-1)


def _matrices_of_rotvecs64(r):
    """Rotation matrices of rotation vectors in float64 (Rodrigues), for timing inputs."""
    theta = np.linalg.norm(r, axis=-1)[..., None, None]
    K = _hat(r)
    with np.errstate(invalid="ignore", divide="ignore"):
        A = np.where(theta > 0, np.sin(theta) / theta, 1.0)
        B = np.where(theta > 0, (1 - np.cos(theta)) / theta**2, 0.5)
    return np.eye(3) + A * K + B * (K @ K)


def hard_rotvecs():
    """Rotation vectors of every hard angle about the fixed and the random axes, labelled."""
    rng = np.random.default_rng(HARD_SEED)
    axes = [tuple(a) for a in HARD_AXES]
    names = ["axis (" + ",".join(str(c) for c in a) + ")" for a in axes]
    rand = rng.normal(size=(HARD_RANDOM_AXES, 3))
    units = np.concatenate([_unit_rows(np.array(axes, dtype=float)), _unit_rows(rand)])
    names += [f"random axis {i}" for i in range(HARD_RANDOM_AXES)]
    rs, labels = [], []
    for e, name in zip(units, names, strict=True):
        for aname, t in HARD_ANGLES:
            rs.append(e * t)
            labels.append(f"{name}, angle {aname}")
    return np.array(rs), labels


def hard_translations(n):
    """Unit translations (fixed seed), so that absolute errors are relative ones."""
    return _unit_rows(np.random.default_rng(HARD_SEED + 1).normal(size=(n, 3)))


def registration_problems(rng, rotations, noise=NOISE):
    """Points a (standard normal, POINTS per problem) and b = R a + t (+ noise)."""
    n = len(rotations)
    a = rng.normal(size=(n, POINTS, 3))
    t = rng.normal(size=(n, 3))
    b = np.einsum("nij,nkj->nki", rotations, a) + t[:, None, :]
    if noise:
        b = b + noise * rng.normal(size=b.shape)
    return a, b
