"""Mutation check: a sign flipped in any generated file is caught by an independent test.

For every assignment in every generated kernel we make a mutant in which the right-hand side is
negated, load it in place of the committed module, and run a battery of checks against
references that do not use the generated code (numpy's cross product, scipy's Rotation, direct
formulas). A mutant that does not change what its kernel returns (for example negating ``w``
before it is squared) is not a fault and is left out; every other mutant must make a check fail.

The public functions call their module's ``_gen`` kernels through :mod:`rigidmotion._backend`;
the tests here force its numpy path, so the (mutated) numpy module is what runs. (The loop and
numba variants are checked against the numpy one in ``test_backends.py``.)
"""

from __future__ import annotations

import ast
import importlib
import pathlib
import types

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

import rigidmotion as rm
from rigidmotion import _backend

pytestmark = pytest.mark.slow   # left out of `make quick`

ROOT = pathlib.Path(__file__).resolve().parents[1]
GENERATED = ROOT / "src/rigidmotion/_generated"
RNG = np.random.default_rng(20261213)


@pytest.fixture(autouse=True)
def _numpy_backend():
    _backend.set_backend("numpy")
    yield
    _backend.set_backend(None)


def _rotations(n):
    return Rotation.random(n, random_state=12345)


def _battery_vectors():
    u, v = RNG.normal(size=(2, 20, 3))
    np.testing.assert_allclose(rm.skew(u) @ v[..., None], np.cross(u, v)[..., None], atol=1e-12)
    S = RNG.normal(size=(20, 3, 3))
    skew_part = np.stack([S[:, 2, 1] - S[:, 1, 2], S[:, 0, 2] - S[:, 2, 0],
                          S[:, 1, 0] - S[:, 0, 1]], axis=-1) / 2
    np.testing.assert_allclose(rm.vee(S), skew_part, atol=1e-12)


def _battery_dcm():
    C = _rotations(20).as_matrix()
    C = np.concatenate([C, C * 1.1, C + RNG.normal(scale=0.1, size=C.shape)])
    gram = C @ np.swapaxes(C, -1, -2)
    expected = np.stack([gram[:, 0, 0] - 1, gram[:, 1, 1] - 1, gram[:, 2, 2] - 1,
                         gram[:, 0, 1], gram[:, 0, 2], gram[:, 1, 2]], axis=-1)
    np.testing.assert_allclose(rm.dcm_constraints(C), expected, atol=1e-12)
    R = _rotations(20).as_matrix()
    assert rm.is_rotation_matrix(R).all()
    assert not rm.is_rotation_matrix(-R).any()  # det -1, all six constraints hold


def _battery_axis_angle():
    rotvec = _rotations(20).as_rotvec()
    angle = np.linalg.norm(rotvec, axis=-1)
    axis = rotvec / angle[:, None]
    R_ref = Rotation.from_rotvec(rotvec).as_matrix()  # scipy's matrices are active
    np.testing.assert_allclose(rm.rotation_matrix_from_axis_angle(axis, angle), R_ref, atol=1e-12)
    np.testing.assert_allclose(rm.dcm_from_axis_angle(axis, angle),
                               np.swapaxes(R_ref, -1, -2), atol=1e-12)
    got_axis, got_angle = rm.axis_angle_from_dcm(np.swapaxes(R_ref, -1, -2))
    np.testing.assert_allclose(got_axis * got_angle[:, None], rotvec, atol=1e-10)
    near_pi = np.pi - 1e-3
    got_axis, got_angle = rm.axis_angle_from_dcm(
        np.swapaxes(Rotation.from_rotvec(axis * near_pi).as_matrix(), -1, -2))
    np.testing.assert_allclose(got_axis * got_angle[:, None], axis * near_pi, atol=1e-10)


def _battery_axis_angle_all():
    _battery_axis_angle()
    # Half turns about the coordinate axes: only there does the branch for angles near pi
    # depend on every diagonal entry of the symmetric part.
    importlib.import_module("test_axis_angle").mutation_battery()


def _grassmann(p, q):
    s, v, t, u = p[..., :1], p[..., 1:], q[..., :1], q[..., 1:]
    scalar = s * t - np.sum(v * u, axis=-1, keepdims=True)
    return np.concatenate([scalar, s * u + t * v + np.cross(v, u)], axis=-1)


def _battery_quaternion():
    p, q = RNG.normal(size=(2, 20, 4))
    np.testing.assert_allclose(rm.quat_mul(p, q), _grassmann(p, q), atol=1e-12)
    # finite inputs whose sum overflows: the guarded kernel refuses them, the plain one runs
    big, small = p / np.abs(p).max() * 1e308, q * 1e-10
    big[:, :2] = 1.7e308
    np.testing.assert_allclose(rm.quat_mul(big, small), _grassmann(big, small), rtol=1e-12)
    conj = q * np.array([1.0, -1.0, -1.0, -1.0])
    np.testing.assert_allclose(rm.quat_conj(q), conj, atol=1e-12)
    np.testing.assert_allclose(rm.quat_norm(q), np.linalg.norm(q, axis=-1), atol=1e-12)
    np.testing.assert_allclose(rm.quat_inv(q), conj / np.sum(q * q, axis=-1)[:, None], atol=1e-12)
    np.testing.assert_allclose(rm.quat_left(p) @ q[..., None], _grassmann(p, q)[..., None],
                               atol=1e-12)
    np.testing.assert_allclose(rm.quat_right(q) @ p[..., None], _grassmann(p, q)[..., None],
                               atol=1e-12)


def _battery_from(test_module):
    """The ``mutation_battery`` that a chapter's own test file defines."""
    return lambda: importlib.import_module(test_module).mutation_battery()


BATTERIES = {
    "vectors": ("rigidmotion.vectors", _battery_vectors),
    "dcm": ("rigidmotion.dcm", _battery_dcm),
    "axis_angle": ("rigidmotion.axis_angle", _battery_axis_angle_all),
    "quaternion": ("rigidmotion.quaternion", _battery_quaternion),
    "euler": ("rigidmotion.euler", _battery_from("test_euler")),
    "quaternion_lie": ("rigidmotion.quaternion_lie", _battery_from("test_quaternion_lie")),
    "quaternion_rotation": ("rigidmotion.quaternion_rotation",
                            _battery_from("test_quaternion_rotation")),
    "euler_parameters": ("rigidmotion.euler_parameters", _battery_from("test_euler_parameters")),
    "transforms": ("rigidmotion.transforms", _battery_from("test_transforms")),
    "planar_slam": ("rigidmotion.planar_slam", _battery_from("test_planar_slam")),
    "se3": ("rigidmotion.se3", _battery_from("test_se3")),
    "so3": ("rigidmotion.so3", _battery_from("test_so3")),
    "registration": ("rigidmotion.registration", _battery_from("test_registration")),
}

def _assigned_name(target) -> str | None:
    """The variable an assignment writes: ``x`` of ``x = ...`` or of ``x[..., 0] = ...``."""
    if isinstance(target, ast.Subscript):
        target = target.value
    return target.id if isinstance(target, ast.Name) else None


def _is_constant(value) -> bool:
    if isinstance(value, ast.UnaryOp):
        value = value.operand
    return isinstance(value, ast.Constant)


def _ufunc_store(node):
    """``(the call without out=, the out target)`` of a statement ``numpy.f(..., out=x)``.

    The numpy emitter writes an output component that is a sum, a difference, a product or
    a negation by its last ufunc straight into the output; such a statement is an
    assignment too, and is mutated like one.
    """
    if not (isinstance(node, ast.Expr) and isinstance(node.value, ast.Call)):
        return None
    call = node.value
    outs = [k for k in call.keywords if k.arg == "out"]
    if len(outs) != 1:
        return None
    bare = ast.Call(func=call.func, args=call.args,
                    keywords=[k for k in call.keywords if k.arg != "out"])
    return bare, outs[0].value


def _mutants(source):
    """(line number, mutated source, its boolean form) for every non-constant assignment in
    the kernels (an ``out=`` store of a ufunc included; it has no boolean form), found by
    parsing (an assignment may span several formatted lines).

    The value is negated; where it is a boolean (a branch condition), numpy refuses ``-`` and
    the boolean form, which negates the condition instead, is the mutant. ``_valid`` and
    ``_failed`` (the bookkeeping of a guarded kernel, a boolean mask and a count) are not
    values a sign flip could change.
    """
    starts = [0]
    for line in source.splitlines(keepends=True):
        starts.append(starts[-1] + len(line))
    for func in ast.parse(source).body:
        if not isinstance(func, ast.FunctionDef):
            continue
        for node in ast.walk(func):
            store = _ufunc_store(node)
            if store is not None:   # numpy.add(a, b, out=target): the value a + b negated
                call, target = store
                begin = starts[node.lineno - 1] + node.col_offset
                end = starts[node.end_lineno - 1] + node.end_col_offset
                negated = f"numpy.negative({ast.unparse(call)}, out={ast.unparse(target)})"
                yield (node.lineno, f"{source[:begin]}{negated}{source[end:]}", None)
                continue
            if not (isinstance(node, ast.Assign) and len(node.targets) == 1):
                continue
            name = _assigned_name(node.targets[0])
            if name is None or name.startswith("_") or _is_constant(node.value):
                continue
            value = node.value
            begin = starts[value.lineno - 1] + value.col_offset
            end = starts[value.end_lineno - 1] + value.end_col_offset
            text = source[begin:end]
            yield (node.lineno, f"{source[:begin]}-({text}){source[end:]}",
                   f"{source[:begin]}numpy.logical_not({text}){source[end:]}")


def _load(source, name):
    module = types.ModuleType(name)
    exec(compile(source, name, "exec"), module.__dict__)
    for kernel in module.__all__:   # a mutant of the numpy code has no compiled twin
        getattr(module, kernel).loop = None
    return module


def _kernel_outputs(module, reference):
    """Outputs of every kernel of ``module`` on fixed random inputs of the documented shapes."""
    results = {}
    for name in reference.__all__:
        kernel = getattr(module, name)
        sig = getattr(reference, name).signature
        rng = np.random.default_rng(7)
        args = [rng.uniform(0.2, 1.0, size=(6, *dims)) for dims in sig["inputs"].values()]
        outs = [np.empty((6, *dims)) for dims in sig["outputs"].values()]
        args += outs
        with np.errstate(all="ignore"):
            out = kernel(*args)
        # The out arrays as written, and what the kernel returned (the outputs themselves, or
        # for a guarded kernel the number of items it refused).
        returned = out if isinstance(out, tuple) else (out,)
        results[name] = ([np.array(o, copy=True) for o in outs]
                         + [np.array(o, copy=True, dtype=float) for o in returned])
    return results


def _guards_accept_ordinary_inputs(module, reference):
    """Every guarded kernel takes its fast path on ordinary inputs (it refuses none of them).

    A public function whose guarded kernel refuses a batch falls back to a slower path that is
    valid everywhere, so a mutant that only breaks the guard's own arithmetic would give right
    answers slowly; this check is what catches it.
    """
    for name, returned in _kernel_outputs(module, reference).items():
        if getattr(reference, name).signature["guarded"]:
            assert returned[-1] == 0, f"{name} refused ordinary inputs"


def _same(a, b):
    return all(np.allclose(x, y, equal_nan=True)
               for k in a for x, y in zip(a[k], b[k], strict=True))


@pytest.mark.parametrize("stem", sorted(BATTERIES))
def test_batteries_pass_on_the_committed_code(stem):
    BATTERIES[stem][1]()


@pytest.mark.parametrize("stem", sorted(BATTERIES))
def test_every_flipped_sign_is_caught(stem, monkeypatch):
    public_name, battery = BATTERIES[stem]
    public = importlib.import_module(public_name)
    reference = public._gen
    source = (GENERATED / f"{stem}.py").read_text(encoding="utf-8")
    baseline = _kernel_outputs(reference, reference)
    survivors, tried = [], 0
    for line, mutated, inverted in _mutants(source):
        mutant = _load(mutated, f"mutant_{stem}_{line}")
        try:
            outputs = _kernel_outputs(mutant, reference)
        except TypeError:  # "-" of a boolean array: negate the condition instead
            if inverted is None:
                raise
            mutant = _load(inverted, f"mutant_{stem}_{line}")
            outputs = _kernel_outputs(mutant, reference)
        if _same(outputs, baseline):
            continue  # an equivalent mutant: the kernel still returns the same values
        tried += 1
        monkeypatch.setattr(public, "_gen", mutant)
        try:
            with np.errstate(all="ignore"):
                battery()
            _guards_accept_ordinary_inputs(mutant, reference)
        except (AssertionError, ValueError):
            pass
        else:
            survivors.append(line)
        finally:
            monkeypatch.setattr(public, "_gen", reference)
    assert tried > 0, f"no mutants of {stem}.py were tried"
    assert not survivors, (
        f"{len(survivors)} of {tried} sign flips in src/rigidmotion/_generated/{stem}.py "
        f"went unnoticed, at lines {survivors}")


def test_every_generated_module_has_a_battery():
    stems = sorted(p.stem for p in GENERATED.glob("[!_]*.py"))
    assert stems == sorted(BATTERIES), "a generated module has no mutation battery"
