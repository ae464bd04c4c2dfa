"""Every finite input gives a finite result, or a ValueError that names the function.

The rule of the package: a public function given finite numbers of any magnitude, from the
smallest subnormal number (5e-324) to the largest float (1.8e308), returns finite values, or
raises a ValueError whose message starts with ``<function name>:``, never a NaN, an infinity,
an error from inside, or (where a reference is checked) a wrong answer.

Each input is a random unit direction (or a random rotation) times ``2**k`` with an integer
``k`` in [-1074, 1023], the same ``k`` for every component or one per component (mixed
magnitudes). Every name of ``rigidmotion.__all__`` has a case here
(:func:`test_every_public_function_is_covered`), and every case runs under both backends.

For the functions of the quaternion, quaternion rotation, planar SLAM and vector modules the
result is also compared with an independent reference: the formula evaluated in exact rational
arithmetic (:class:`fractions.Fraction`) or, where it needs sines and square roots, in mpmath
with 200 bits. A true result beyond the float64 range must raise; a representable one must be
returned to a few ulps of its scale (given per component below) plus a few units of 5e-324.
"""

from __future__ import annotations

import contextlib
import importlib.util
import warnings
from fractions import Fraction

import mpmath
import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st
from scipy.spatial.transform import Rotation

import rigidmotion as rm
from rigidmotion import _backend
from rigidmotion.euler import EULER_SEQUENCES

BACKENDS = ["numpy"] + (["numba"] if importlib.util.find_spec("numba") else [])

MAX = mpmath.mpf(np.finfo(np.float64).max)
TINY = mpmath.mpf(2) ** -1074          # the smallest subnormal number
EPS = mpmath.mpf(2) ** -52
PI = None                              # set in _mp(), at the working precision


@pytest.fixture(scope="module", params=BACKENDS)
def backend(request):
    """Run the tests of this module under one backend, then go back to the default choice.

    Module-scoped (hypothesis does not reset function-scoped fixtures between examples); the
    tests are grouped by backend.
    """
    _backend.set_backend(request.param)
    yield request.param
    _backend.set_backend(None)


@contextlib.contextmanager
def _mp():
    global PI
    with mpmath.workprec(200):
        PI = mpmath.pi
        yield


# -- inputs -----------------------------------------------------------------------------------

K = st.integers(-1074, 1023)
UNIT_FLOAT = st.floats(-1.0, 1.0, allow_nan=False, allow_infinity=False)


def _direction(n):
    """A random unit direction in n dimensions (components exactly 0 included)."""
    def unit(c):
        c = np.array(c, dtype=float)
        norm = np.linalg.norm(c)
        return c / norm if norm > 0 else np.eye(n)[0]
    return st.lists(UNIT_FLOAT, min_size=n, max_size=n).map(unit)


def vec(n):
    """A unit direction times 2**k, one k for all components or one per component."""
    same = st.tuples(_direction(n), K).map(lambda t: np.ldexp(t[0], t[1]))
    mixed = st.tuples(_direction(n), st.lists(K, min_size=n, max_size=n)).map(
        lambda t: np.ldexp(t[0], np.array(t[1])))
    return st.one_of(same, mixed)


SCALAR = st.one_of(st.tuples(UNIT_FLOAT, K).map(lambda t: float(np.ldexp(t[0], t[1]))),
                   st.floats(allow_nan=False, allow_infinity=False))


def _rotation_matrix(q):
    return Rotation.from_quat(np.roll(q, -1)).as_matrix()


ROTATION = _direction(4).map(_rotation_matrix)
MATRIX = st.one_of(
    ROTATION,                                                               # a rotation
    st.tuples(ROTATION, K).map(lambda t: np.ldexp(t[0], t[1])),             # scaled
    st.tuples(ROTATION, st.lists(K, min_size=9, max_size=9)).map(           # mixed entries
        lambda t: np.ldexp(t[0], np.array(t[1]).reshape(3, 3))),
    vec(9).map(lambda a: a.reshape(3, 3)),                                  # any matrix
)


def _homogeneous(C, t):
    T = np.eye(4)
    T[:3, :3] = C
    T[:3, 3] = t
    return T


TRANSFORM = st.tuples(MATRIX, vec(3)).map(lambda a: _homogeneous(*a))
POSE = st.tuples(vec(2), SCALAR).map(lambda t: np.array([*t[0], t[1]]))
SEQ = st.sampled_from(sorted(EULER_SEQUENCES))

#: Each public function's arguments (a strategy of (args, kwargs)).
CASES = {
    "absolute_orientation": st.tuples(st.tuples(vec(3), vec(3), vec(3), vec(3)),
                                      st.tuples(vec(3), vec(3), vec(3), vec(3)),
                                      st.booleans()).map(
        lambda t: ((np.stack(t[0]), np.stack(t[1])), {"with_scale": t[2]})),
    "axis_angle_from_dcm": st.tuples(MATRIX).map(lambda a: (a, {})),
    "axis_angle_from_quat": st.tuples(vec(4)).map(lambda a: (a, {})),
    "dcm_constraints": st.tuples(MATRIX).map(lambda a: (a, {})),
    "dcm_from_axis_angle": st.tuples(vec(3), SCALAR).map(lambda a: (a, {})),
    "dcm_from_euler": st.tuples(vec(3), SEQ).map(lambda a: (a, {})),
    "dcm_from_quat": st.tuples(vec(4)).map(lambda a: (a, {})),
    "dcm_x": st.tuples(SCALAR).map(lambda a: (a, {})),
    "dcm_y": st.tuples(SCALAR).map(lambda a: (a, {})),
    "dcm_z": st.tuples(SCALAR).map(lambda a: (a, {})),
    "euler_from_dcm": st.tuples(MATRIX, SEQ).map(lambda a: (a, {"warn": False})),
    "is_rotation_matrix": st.tuples(MATRIX).map(lambda a: (a, {})),
    "planar_motion": st.tuples(POSE, POSE).map(lambda a: (a, {})),
    "planar_motion_jacobians": st.tuples(POSE, POSE).map(lambda a: (a, {})),
    "quat_conj": st.tuples(vec(4)).map(lambda a: (a, {})),
    "quat_exp": st.tuples(vec(3)).map(lambda a: (a, {})),
    "quat_from_axis_angle": st.tuples(vec(3), SCALAR).map(lambda a: (a, {})),
    "quat_from_dcm": st.tuples(MATRIX).map(lambda a: (a, {})),
    "quat_from_rotation_matrix": st.tuples(MATRIX).map(lambda a: (a, {})),
    "quat_integrate": st.tuples(vec(4), vec(3), SCALAR).map(lambda a: (a, {})),
    "quat_inv": st.tuples(vec(4)).map(lambda a: (a, {})),
    "quat_left": st.tuples(vec(4)).map(lambda a: (a, {})),
    "quat_log": st.tuples(vec(4)).map(lambda a: (a, {})),
    "quat_mul": st.tuples(vec(4), vec(4)).map(lambda a: (a, {})),
    "quat_norm": st.tuples(vec(4)).map(lambda a: (a, {})),
    "quat_right": st.tuples(vec(4)).map(lambda a: (a, {})),
    "quat_rotate": st.tuples(vec(4), vec(3)).map(lambda a: (a, {})),
    "quat_slerp": st.tuples(vec(4), vec(4), SCALAR).map(lambda a: (a, {})),
    "range_bearing": st.tuples(POSE, vec(2)).map(lambda a: (a, {})),
    "range_bearing_jacobians": st.tuples(POSE, vec(2)).map(lambda a: (a, {})),
    "rotation_matrix_from_axis_angle": st.tuples(vec(3), SCALAR).map(lambda a: (a, {})),
    "rotation_matrix_from_quat": st.tuples(vec(4)).map(lambda a: (a, {})),
    "rotation_matrix_from_rotvec": st.tuples(vec(3)).map(lambda a: (a, {})),
    "rotvec_from_rotation_matrix": st.tuples(MATRIX).map(lambda a: (a, {})),
    "se3_adjoint": st.tuples(TRANSFORM).map(lambda a: (a, {})),
    "se3_exp": st.tuples(vec(6)).map(lambda a: (a, {})),
    "se3_hat": st.tuples(vec(6)).map(lambda a: (a, {})),
    "se3_left_jacobian": st.tuples(vec(6)).map(lambda a: (a, {})),
    "se3_log": st.tuples(TRANSFORM).map(lambda a: (a, {})),
    "se3_right_jacobian": st.tuples(vec(6)).map(lambda a: (a, {})),
    "se3_vee": st.tuples(st.one_of(vec(16).map(lambda a: a.reshape(4, 4)),
                                   vec(6).map(lambda v: np.block([[-np.cross(np.eye(3), v[3:]).T,
                                                                   v[:3, None]],
                                                                  [np.zeros((1, 4))]])))).map(
        lambda a: (a, {})),
    "skew": st.tuples(vec(3)).map(lambda a: (a, {})),
    "so3_left_jacobian": st.tuples(vec(3)).map(lambda a: (a, {})),
    "so3_left_jacobian_inv": st.tuples(vec(3)).map(lambda a: (a, {})),
    "so3_right_jacobian": st.tuples(vec(3)).map(lambda a: (a, {})),
    "so3_right_jacobian_inv": st.tuples(vec(3)).map(lambda a: (a, {})),
    "transform": st.tuples(MATRIX, vec(3)).map(lambda a: (a, {})),
    "transform_inv": st.tuples(TRANSFORM).map(lambda a: (a, {})),
    "transform_point": st.tuples(TRANSFORM, vec(3)).map(lambda a: (a, {})),
    "vee": st.tuples(MATRIX).map(lambda a: (a, {})),
}


def test_every_public_function_is_covered():
    assert set(CASES) == set(rm.__all__), (
        f"not covered: {sorted(set(rm.__all__) - set(CASES))}; "
        f"not public: {sorted(set(CASES) - set(rm.__all__))}")


# -- references (exact rationals, or mpmath) --------------------------------------------------

def _f(x) -> Fraction:
    return Fraction(float(x))


def _m(x) -> mpmath.mpf:
    """A Fraction, an mpf or a float as an mpf at the working precision."""
    if isinstance(x, mpmath.mpf):
        return x
    if isinstance(x, Fraction):
        return mpmath.mpf(x.numerator) / x.denominator
    return mpmath.mpf(float(x))


def _norm(values) -> mpmath.mpf:
    return mpmath.sqrt(sum((_m(v) ** 2 for v in values), mpmath.mpf(0)))


def _wrap(angle: mpmath.mpf) -> mpmath.mpf:
    """An angle in (-pi, pi] (sin and cos reduce the argument at the precision it needs)."""
    a = mpmath.atan2(mpmath.sin(angle), mpmath.cos(angle))
    return a if a > -PI else a + 2 * PI


def _wrap_sum(a: float, b: float) -> mpmath.mpf:
    """wrap(a + b) for two floats of any size, without rounding their sum."""
    a, b = mpmath.mpf(float(a)), mpmath.mpf(float(b))
    s = mpmath.sin(a) * mpmath.cos(b) + mpmath.cos(a) * mpmath.sin(b)
    c = mpmath.cos(a) * mpmath.cos(b) - mpmath.sin(a) * mpmath.sin(b)
    return _wrap(mpmath.atan2(s, c))


class Either(tuple):
    """Reference results that are all correct (the axis at an angle of pi has either sign)."""


RAISES = object()   # the reference's verdict: the function must raise a ValueError


def _quat_product(p, q):
    a, b, c, d = p
    e, f, g, h = q
    return [a * e - b * f - c * g - d * h, a * f + b * e + c * h - d * g,
            a * g - b * h + c * e + d * f, a * h + b * g - c * f + d * e]


def _rotated(q, v):
    """Exact q v q^-1 for a non-zero q: ((w^2 - qv.qv) v + 2 (qv.v) qv + 2 w qv x v) / q.q."""
    w, qv = q[0], q[1:]
    n2 = sum(c * c for c in q)
    dot = sum(a * b for a, b in zip(qv, v, strict=True))
    s = w * w - sum(c * c for c in qv)
    cross = [qv[1] * v[2] - qv[2] * v[1], qv[2] * v[0] - qv[0] * v[2],
             qv[0] * v[1] - qv[1] * v[0]]
    return [(s * v[i] + 2 * dot * qv[i] + 2 * w * cross[i]) / n2 for i in range(3)]


def _ref_quat_mul(p, q):
    p, q = [_f(c) for c in p], [_f(c) for c in q]
    scale = _norm(p) * _norm(q)
    return [(c, scale) for c in _quat_product(p, q)]


def _ref_quat_norm(q):
    return [(_norm([_f(c) for c in q]), _norm([_f(c) for c in q]))]


def _ref_quat_inv(q):
    q = [_f(c) for c in q]
    n2 = sum(c * c for c in q)
    if n2 == 0:
        return RAISES
    inv = [q[0] / n2] + [-c / n2 for c in q[1:]]
    return [(c, _norm(inv)) for c in inv]


def _ref_quat_conj(q):
    return [(c, mpmath.mpf(0)) for c in [_f(q[0])] + [-_f(c) for c in q[1:]]]


def _ref_quat_left(q):
    w, x, y, z = (_f(c) for c in q)
    rows = [[w, -x, -y, -z], [x, w, -z, y], [y, z, w, -x], [z, -y, x, w]]
    return [(c, mpmath.mpf(0)) for row in rows for c in row]


def _ref_quat_right(q):
    w, x, y, z = (_f(c) for c in q)
    rows = [[w, -x, -y, -z], [x, w, z, -y], [y, -z, w, x], [z, y, -x, w]]
    return [(c, mpmath.mpf(0)) for row in rows for c in row]


def _ref_quat_rotate(q, v):
    q, v = [_f(c) for c in q], [_f(c) for c in v]
    if not any(q):
        return RAISES
    return [(c, _norm(v)) for c in _rotated(q, v)]


def _ref_quat_from_axis_angle(axis, angle):
    axis = [_f(c) for c in axis]
    if not any(axis):
        if angle != 0.0:
            return RAISES
        return [(mpmath.mpf(c), mpmath.mpf(1)) for c in (1, 0, 0, 0)]
    norm = _norm(axis)
    half = mpmath.mpf(float(angle)) / 2
    s = mpmath.sin(half)
    one = mpmath.mpf(1)
    return [(mpmath.cos(half), one)] + [(s * _m(c) / norm, one) for c in axis]


def _ref_axis_angle_from_quat(q):
    q = [_f(c) for c in q]
    if not any(q):
        return RAISES
    if q[0] < 0:
        q = [-c for c in q]
    vnorm = _norm(q[1:])
    one = mpmath.mpf(1)
    axis = [one, 0, 0] if vnorm == 0 else [_m(c) / vnorm for c in q[1:]]
    angle = 2 * mpmath.atan2(vnorm, _m(q[0]))
    expected = [(c, one) for c in axis] + [(angle, PI)]
    if PI - angle <= ULPS * EPS * PI:   # e and -e are the same rotation at pi
        return Either([expected, [(-c, one) for c in axis] + [(angle, PI)]])
    return expected


def _ref_skew(u):
    a, b, c = (_f(x) for x in u)
    zero = Fraction(0)
    rows = [[zero, -c, b], [c, zero, -a], [-b, a, zero]]
    return [(x, mpmath.mpf(0)) for row in rows for x in row]


def _ref_vee(S):
    S = [[_f(x) for x in row] for row in S]
    u = [(S[2][1] - S[1][2]) / 2, (S[0][2] - S[2][0]) / 2, (S[1][0] - S[0][1]) / 2]
    # halving a subnormal entry may round: one unit of 5e-324 on top of the usual floor
    return [(c, _norm(u)) for c in u]


def _ref_planar_motion(x, u):
    theta = mpmath.mpf(float(x[2]))
    c, s = mpmath.cos(theta), mpmath.sin(theta)
    x1, x2, u1, u2 = (_m(_f(v)) for v in (x[0], x[1], u[0], u[1]))
    scale = max(abs(x1), abs(x2), abs(u1), abs(u2))
    heading = _wrap_sum(x[2], u[2])
    return [(x1 + u1 * c - u2 * s, scale), (x2 + u1 * s + u2 * c, scale), ("angle", heading)]


def _ref_planar_motion_jacobians(x, u):
    theta = mpmath.mpf(float(x[2]))
    c, s = mpmath.cos(theta), mpmath.sin(theta)
    u1, u2 = _m(u[0]), _m(u[1])
    scale, one = max(abs(u1), abs(u2)), mpmath.mpf(1)
    F = [1, 0, -u1 * s - u2 * c, 0, 1, u1 * c - u2 * s, 0, 0, 1]
    G = [c, -s, 0, s, c, 0, 0, 0, 1]
    return ([(mpmath.mpf(v), scale if k in (2, 5) else one) for k, v in enumerate(F)]
            + [(mpmath.mpf(v), one) for v in G])


def _offset(x, y):
    d = [_f(y[0]) - _f(x[0]), _f(y[1]) - _f(x[1])]
    return d, _norm(d)


def _ref_range_bearing(x, y):
    d, r = _offset(x, y)
    if r == 0:
        return RAISES
    theta = mpmath.mpf(float(x[2]))
    c, s = mpmath.cos(theta), mpmath.sin(theta)
    bearing = mpmath.atan2(-_m(d[0]) * s + _m(d[1]) * c, _m(d[0]) * c + _m(d[1]) * s)
    return [(r, r), ("angle", bearing)]


def _ref_range_bearing_jacobians(x, y):
    d, r = _offset(x, y)
    if r == 0:
        return RAISES
    d1, d2 = _m(d[0]), _m(d[1])
    one, inv = mpmath.mpf(1), 1 / r
    H_x = [(-d1 / r, one), (-d2 / r, one), (mpmath.mpf(0), one),
           (d2 / r**2, inv), (-d1 / r**2, inv), (-one, one)]
    H_y = [(d1 / r, one), (d2 / r, one), (-d2 / r**2, inv), (d1 / r**2, inv)]
    return H_x + H_y


REFERENCES = {
    "axis_angle_from_quat": _ref_axis_angle_from_quat,
    "planar_motion": _ref_planar_motion,
    "planar_motion_jacobians": _ref_planar_motion_jacobians,
    "quat_conj": _ref_quat_conj,
    "quat_from_axis_angle": _ref_quat_from_axis_angle,
    "quat_inv": _ref_quat_inv,
    "quat_left": _ref_quat_left,
    "quat_mul": _ref_quat_mul,
    "quat_norm": _ref_quat_norm,
    "quat_right": _ref_quat_right,
    "quat_rotate": _ref_quat_rotate,
    "range_bearing": _ref_range_bearing,
    "range_bearing_jacobians": _ref_range_bearing_jacobians,
    "skew": _ref_skew,
    "vee": _ref_vee,
}

#: Tolerance: ULPS units of 2^-52 of each component's scale, plus FLOOR units of 5e-324.
ULPS, FLOOR = 16, 16


def _outputs(result) -> list[np.ndarray]:
    parts = result if isinstance(result, tuple) else (result,)
    return [np.asarray(p) for p in parts]


def _call(name, args, kwargs):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # warnings are not the subject here
        return getattr(rm, name)(*args, **kwargs)


def _check_against(name, args, kwargs, expected):
    """The function's result against the reference (a list of (value, scale), or RAISES)."""
    if isinstance(expected, Either):
        failures = []
        for alternative in expected:
            try:
                return _check_against(name, args, kwargs, alternative)
            except AssertionError as e:
                failures.append(str(e))
        raise AssertionError(" / ".join(failures))
    values = [v for v, _ in expected] if expected is not RAISES else []
    numeric = [v for v in values if not isinstance(v, str)]
    over = [abs(_m(v)) > MAX * (1 + mpmath.mpf(2) ** -40) for v in numeric]
    near = [abs(_m(v)) >= MAX * (1 - mpmath.mpf(2) ** -40) for v in numeric]
    try:
        result = _call(name, args, kwargs)
    except ValueError as e:
        assert str(e).startswith(f"{name}:"), f"{name}{args}: {e}"
        assert expected is RAISES or any(near), (
            f"{name}{args} raised {e!s} although its true result is representable")
        return
    assert expected is not RAISES, f"{name}{args} returned {result} instead of raising"
    assert not any(over), f"{name}{args} returned {result} but the true result overflows"
    flat = np.concatenate([o.ravel() for o in _outputs(result)]).astype(float)
    assert np.isfinite(flat).all(), f"{name}{args} returned {result}"
    assert flat.size == len(expected)
    for k, (got, (value, scale)) in enumerate(zip(flat, expected, strict=True)):
        if value == "angle":           # (value, scale) is ("angle", true angle)
            err = abs(_wrap(mpmath.mpf(float(got)) - scale))
            tol = ULPS * EPS * PI
        else:
            err = abs(mpmath.mpf(float(got)) - _m(value))
            tol = ULPS * EPS * scale + FLOOR * TINY
        assert err <= tol, (f"{name}{args}: output {k} is {got!r}, the true value "
                            f"{mpmath.nstr(_m(value) if value != 'angle' else scale, 20)}, "
                            f"error {mpmath.nstr(err, 5)} > {mpmath.nstr(tol, 5)}")


def _finite_or_named_error(name, args, kwargs):
    try:
        result = _call(name, args, kwargs)
    except ValueError as e:
        assert str(e).startswith(f"{name}:"), f"{name}{args}: {e}"
        return
    for out in _outputs(result):
        if out.dtype.kind == "f":
            assert np.isfinite(out).all(), f"{name}{args} returned {result}"


@pytest.mark.parametrize("name", sorted(CASES))
@given(data=st.data())
def test_finite_result_or_named_error(backend, name, data):
    args, kwargs = data.draw(CASES[name], label="args, kwargs")
    _finite_or_named_error(name, args, kwargs)


@pytest.mark.parametrize("name", sorted(REFERENCES))
@given(data=st.data())
def test_correct_against_the_reference(backend, name, data):
    args, kwargs = data.draw(CASES[name], label="args, kwargs")
    with _mp():
        expected = REFERENCES[name](*args)
        _check_against(name, args, kwargs, expected)


# -- the cases of the brief, as fixed examples ------------------------------------------------

TOP = 2.0 ** 1023
SUB = 5e-324


@pytest.mark.parametrize("name, args", [
    # where the true result overflows: an error naming the function
    ("quat_mul", ([1e308] * 4, [1e308] * 4)),
    ("quat_mul", ([1e200, 1e200, 0, 0], [1e200, 0, 0, 0])),
    ("quat_norm", ([1e308] * 4,)),
    ("quat_inv", ([SUB, 0, 0, 0],)),
    ("quat_rotate", ([1.0, 0.0, 0.0, 2**0.5 - 1], [1.5e308, 1.5e308, 0.0])),
    ("range_bearing", ([-1e308, 0.0, 0.0], [1e308, 0.0])),
    ("range_bearing", ([0.0, 0.0, 0.0], [1.5e308, 1.5e308])),
    ("range_bearing_jacobians", ([0.0, 0.0, 0.0], [1e-320, 0.0])),
    ("planar_motion", ([1e308, 0.0, 0.0], [1e308, 0.0, 0.0])),
    ("planar_motion_jacobians", ([0.0, 0.0, np.pi / 4], [1.5e308, 1.5e308, 0.0])),
    # where it is representable although a square or a partial sum is not
    ("quat_mul", ([1e200, 1e200, 0, 0], [1e-200, 0, 0, 0])),
    ("quat_mul", ([TOP, TOP, 0, 0], [0.5, -0.5, 0, 0])),
    ("quat_norm", ([1e-320, 0, 0, 0],)),
    ("quat_norm", ([8e307, 8e307, 0, 0],)),
    ("quat_norm", ([3e-320, 4e-320, 0, 0],)),
    ("quat_inv", ([1e308, 1e308, 0, 0],)),
    ("quat_inv", ([1e-300, 0, 0, 1e-300],)),
    ("quat_rotate", ([1.0, 0.0, 0.0, 1.0], [1e308, 0.0, 0.0])),
    ("quat_rotate", ([1.0, 0.0, 0.0, 1.0], [1e308, 1e308, 0.0])),
    ("quat_rotate", ([1.0, 0.0, 0.0, 0.0], [1.7e308, 1.7e308, 1.7e308])),
    ("quat_rotate", ([1e-140, 1e-140, 0.0, 0.0], [0.0, 1e-300, 0.0])),
    ("quat_rotate", ([1e140, 1e140, 0.0, 0.0], [0.0, 1e-300, 0.0])),
    ("quat_rotate", ([1.0, 1.0, 0.0, 0.0], [0.0, SUB, 0.0])),
    ("quat_rotate", ([1e150, 1e150, 0.0, 0.0], [0.0, 1e150, 0.0])),
    ("range_bearing", ([0.0, 0.0, 0.0], [1e200, 0.0])),
    ("range_bearing", ([0.0, 0.0, 0.0], [1e-170, 0.0])),
    ("range_bearing", ([0.0, 0.0, 1e300], [SUB, SUB])),
    ("range_bearing", ([-8e307, 0.0, 0.5], [8e307, 8e307])),
    ("range_bearing_jacobians", ([0.0, 0.0, 0.0], [1e200, 0.0])),
    ("range_bearing_jacobians", ([0.0, 0.0, 0.0], [1e-170, 1e-170])),
    ("range_bearing_jacobians", ([-1e308, 0.0, 0.0], [1e308, 0.0])),
    ("planar_motion", ([-1e308, 0.0, np.pi / 4], [1.5e308, -1.5e308, 0.0])),
    ("planar_motion", ([0.0, 0.0, 1e308], [0.0, 0.0, 1e308])),
    ("planar_motion", ([0.0, 0.0, 1e20], [0.0, 0.0, 1.0])),
    ("planar_motion", ([SUB, 0.0, 3.0], [SUB, SUB, -1e300])),
    ("planar_motion_jacobians", ([0.0, 0.0, np.pi / 4], [1.5e308, -1.5e308, 0.0])),
    ("planar_motion_jacobians", ([0.0, 0.0, 1e300], [1e300, 1e-300, 0.0])),
    ("quat_from_axis_angle", ([SUB, 0.0, 0.0], 1e308)),
    ("quat_from_axis_angle", ([1e308, 1e308, 1e308], SUB)),
    ("axis_angle_from_quat", ([1e-320, SUB, 0.0, 0.0],)),
    ("axis_angle_from_quat", ([90.509668, 0.0, 2.2232954e-322, 0.0],)),  # q_v below 1e-308 |q|
    ("axis_angle_from_quat", ([2.0**1023, 0.25, 0.0, 0.0],)),
    ("axis_angle_from_quat", ([1e308, 1e308, 1e308, 1e308],)),
    ("vee", (np.array([[0.0, -SUB, 0.0], [SUB, 0.0, 0.0], [0.0, 0.0, 0.0]]),)),
    ("vee", (np.array([[0.0, -1e308, 0.0], [1e308, 0.0, 0.0], [0.0, 0.0, 0.0]]),)),
])
def test_brief_examples(backend, name, args):
    with _mp():
        _check_against(name, args, {}, REFERENCES[name](*args))


def test_the_reference_checks_can_fail():
    """The checker rejects a silent infinity, a wrong value and an unneeded error."""
    with _mp():
        with pytest.raises(AssertionError, match="overflows"):
            _check_against("quat_norm", ([1.0, 0.0, 0.0, 0.0],), {},
                           [(MAX * 2, MAX * 2)])
        with pytest.raises(AssertionError, match="error"):
            _check_against("quat_norm", ([3.0, 4.0, 0.0, 0.0],), {},
                           [(Fraction(5) + Fraction(1, 2**40), mpmath.mpf(5))])
        with pytest.raises(AssertionError, match="representable"):
            _check_against("quat_norm", ([1e308] * 4,), {}, [(Fraction(1), mpmath.mpf(1))])
        with pytest.raises(AssertionError, match="instead of raising"):
            _check_against("quat_norm", ([1.0, 0.0, 0.0, 0.0],), {}, RAISES)


def test_magnitudes_span_the_whole_range():
    """The input strategy reaches both ends: subnormal components and components near 2^1023."""
    seen = {"sub": False, "top": False}

    @given(vec(4))
    def collect(v):
        a = np.abs(v[v != 0])
        seen["sub"] |= bool((a < 2.2250738585072014e-308).any())
        seen["top"] |= bool((a > 2.0 ** 1000).any())

    collect()
    assert seen == {"sub": True, "top": True}


def _outcome(name, args, kwargs):
    """What a call gives: its outputs, or the message of the ValueError it raises."""
    try:
        return _outputs(_call(name, args, kwargs))
    except ValueError as e:
        return str(e)


@pytest.mark.parametrize("name", sorted(CASES))
@given(data=st.data())
def test_the_callers_errstate_changes_nothing(backend, name, data):
    """The same outcome under ``np.errstate(all="raise")`` as under numpy's default: the
    caller's floating-point error state does not reach the package, on either path."""
    args, kwargs = data.draw(CASES[name], label="args, kwargs")
    expected = _outcome(name, args, kwargs)
    with np.errstate(all="raise"):
        got = _outcome(name, args, kwargs)
    if isinstance(expected, str):
        assert got == expected
    else:
        assert not isinstance(got, str), f"{name}{args} raised {got} under errstate(raise)"
        for a, b in zip(expected, got, strict=True):
            np.testing.assert_array_equal(a, b, err_msg=name)
