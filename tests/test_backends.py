"""The numpy and the numba paths compute the same thing, and ``out=`` works.

Every kernel exists twice, both printed from one sympy derivation: the numpy module
``rigidmotion._generated.<module>`` and the loop module ``rigidmotion._generated._loops.<module>``
(run uncompiled by the numpy path for a handful of items, compiled by numba otherwise). Here
every public function runs on random batches and on edge cases under both paths, at batch sizes
that take each route of :func:`rigidmotion._backend.run` (loop, direct numpy call, chunked),
and the results must agree to rounding.
"""

from __future__ import annotations

import importlib
import pathlib
import subprocess
import sys
import warnings

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

import rigidmotion as rm
from rigidmotion import _backend
from rigidmotion.euler import EULER_SEQUENCES

ROOT = pathlib.Path(__file__).resolve().parents[1]
GENERATED = ROOT / "src/rigidmotion/_generated"
HAVE_NUMBA = importlib.util.find_spec("numba") is not None
needs_numba = pytest.mark.skipif(not HAVE_NUMBA, reason="numba is not installed")

#: Loop route (<= SMALL), one chunk (a small and a large one), several chunks.
SIZES = (1, 5, 200, 3000, 2 * _backend.CHUNK + 17)
TOL = dict(rtol=4e-15, atol=4e-15)


@pytest.fixture
def use():
    """Switch the backend inside a test; restore the environment's choice afterwards."""
    yield _backend.set_backend
    _backend.set_backend(None)


def _rotations(rng, n):
    return Rotation.random(n, random_state=int(rng.integers(2**31))).as_matrix()


def _edge_rotations():
    """Identity, half turns about each axis and a diagonal, quarter turns, near-pi turns."""
    axes = np.array([[1, 0, 0], [0, 1, 0], [0, 0, 1], [1, 1, 1], [1, -2, 0.5]], float)
    axes /= np.linalg.norm(axes, axis=-1, keepdims=True)
    angles = [0.0, 1e-9, np.pi / 2, np.pi - 1e-7, np.pi]
    rv = np.array([a * t for a in axes for t in angles])
    return Rotation.from_rotvec(rv).as_matrix()


def _quaternions(rng, n):
    q = rng.normal(size=(n, 4))
    q[: n // 7] *= 1e-3
    return q


def _inputs(name, rng, n):
    """Positional arguments and keywords of a public function for a batch of n items."""
    R = _rotations(rng, n)
    q = _quaternions(rng, n)
    v = rng.normal(size=(n, 3))
    angle = rng.uniform(-4.0, 4.0, size=n)
    table = {
        # b: a turned and disturbed; unrelated or nearly collinear clouds would turn the
        # rounding differences of N (1 ulp) into differences of R above TOL
        "absolute_orientation": ((pts := rng.normal(size=(n, 8, 3)),
                                  pts @ np.swapaxes(R, -1, -2) + 0.01 * rng.normal(size=(n, 8, 3)),
                                  rng.uniform(0.5, 2.0, size=(n, 8))), {"with_scale": True}),
        "axis_angle_from_dcm": ((R,), {}),
        "axis_angle_from_quat": ((q,), {}),
        "dcm_constraints": ((rng.normal(size=(n, 3, 3)),), {}),
        "dcm_from_axis_angle": ((v, angle), {}),
        "dcm_from_euler": ((rng.uniform(-3, 3, size=(n, 3)), "zyx"), {}),
        "dcm_from_quat": ((q,), {}),
        "dcm_x": ((angle,), {}),
        "dcm_y": ((angle,), {}),
        "dcm_z": ((angle,), {}),
        "euler_from_dcm": ((R, "zxz"), {"warn": False}),
        "is_rotation_matrix": ((np.concatenate([R, R * 1.01])[:n],), {}),
        "planar_motion": ((v, rng.normal(size=(n, 3))), {}),
        "planar_motion_jacobians": ((v, rng.normal(size=(n, 3))), {}),
        "quat_conj": ((q,), {}),
        "quat_exp": ((v * 2.0,), {}),
        "quat_from_axis_angle": ((v, angle), {}),
        "quat_from_dcm": ((R,), {}),
        "quat_from_rotation_matrix": ((R,), {}),
        "rotvec_from_rotation_matrix": ((R,), {}),
        "quat_integrate": ((q, v, angle), {}),
        "quat_inv": ((q,), {}),
        "quat_left": ((q,), {}),
        "quat_log": ((q,), {}),
        "quat_mul": ((q, rng.normal(size=(n, 4))), {}),
        "quat_norm": ((q,), {}),
        "quat_right": ((q,), {}),
        "quat_rotate": ((q, v), {}),
        "quat_slerp": ((q, rng.normal(size=(n, 4)), angle), {}),
        "range_bearing": ((v, rng.normal(size=(n, 2)) + 3.0), {}),
        "range_bearing_jacobians": ((v, rng.normal(size=(n, 2)) + 3.0), {}),
        "rotation_matrix_from_axis_angle": ((v, angle), {}),
        "rotation_matrix_from_quat": ((q,), {}),
        "rotation_matrix_from_rotvec": ((v * 2.0,), {}),
        "se3_adjoint": ((rm.transform(R, v),), {}),
        "se3_exp": ((rng.normal(size=(n, 6)) * 1.5,), {}),
        "se3_hat": ((rng.normal(size=(n, 6)),), {}),
        "se3_left_jacobian": ((rng.normal(size=(n, 6)) * 1.5,), {}),
        "se3_log": ((rm.transform(R, v),), {}),
        "se3_right_jacobian": ((rng.normal(size=(n, 6)) * 1.5,), {}),
        "se3_vee": ((rm.se3_hat(rng.normal(size=(n, 6))),), {}),
        "skew": ((v,), {}),
        "so3_left_jacobian": ((v * 2.0,), {}),
        "so3_left_jacobian_inv": ((v * 2.0,), {}),
        "so3_right_jacobian": ((v * 2.0,), {}),
        "so3_right_jacobian_inv": ((v * 2.0,), {}),
        "transform": ((R, v), {}),
        "transform_inv": ((rm.transform(R, v),), {}),
        "transform_point": ((rm.transform(R, v), rng.normal(size=(n, 3))), {}),
        "vee": ((rng.normal(size=(n, 3, 3)),), {}),
    }
    return table[name]


def _edge_inputs(name):
    """Inputs at the singular or special points of each function, where there are any."""
    R = _edge_rotations()
    n = R.shape[0]
    q = Rotation.from_matrix(R).as_quat()[:, [3, 0, 1, 2]]
    q = np.concatenate([q, [[0.0, 1.0, 0.0, 0.0], [-1.0, 0.0, 0.0, 0.0], [1e-200, 0, 0, 1e-200],
                            [1e200, 1e200, 0, 0]]])
    axes = np.concatenate([np.eye(3), np.zeros((1, 3)), [[1e-200, 0, 0], [1e200, 1e200, 0]]])
    angles = np.array([np.pi, -np.pi, 0.0, 0.0, 1.0, 2.0])
    so3_phi = np.concatenate([axes * angles[:, None], [[1e-8, 0, 0], [0, 1e-12, 0],
                                                       [0, 0, np.pi - 1e-8], [3e200, -4e200, 0]]])
    se3_xi = np.concatenate([np.concatenate([np.ones((n, 3)), Rotation.from_matrix(R).as_rotvec()],
                                            axis=1),
                             [[1e300, -1e300, 0, 0.1, 0, 0.2], [1, 2, 3, 3e200, -4e200, 0],
                              [1e-300, 0, 0, 1e-8, 0, 0]]])
    table = {
        "se3_exp": (se3_xi,),
        "se3_left_jacobian": (se3_xi,),
        "se3_right_jacobian": (se3_xi,),
        "se3_log": (rm.transform(R, np.ones((n, 3))),),
        "axis_angle_from_dcm": (R,),
        "axis_angle_from_quat": (q,),
        "dcm_from_axis_angle": (axes, angles),
        "quat_from_axis_angle": (axes, angles),
        "rotation_matrix_from_axis_angle": (axes, angles),
        "rotation_matrix_from_rotvec": (np.concatenate([axes * angles[:, None],
                                                        [[3e200, -4e200, 0.0]]]),),
        "quat_from_dcm": (R,),
        "quat_from_rotation_matrix": (R,),
        "rotvec_from_rotation_matrix": (R,),
        "dcm_from_quat": (q,),
        "rotation_matrix_from_quat": (q,),
        "quat_rotate": (q, np.ones((q.shape[0], 3))),
        "euler_from_dcm": (R[:n], "zyx"),
        "so3_left_jacobian": (so3_phi,),
        "so3_left_jacobian_inv": (so3_phi,),
        "so3_right_jacobian": (so3_phi,),
        "so3_right_jacobian_inv": (so3_phi,),
        "quat_exp": (so3_phi,),
        "quat_log": (q,),
        "quat_slerp": (q, np.concatenate([q[1:], q[:1]]) * (1 + 1e-9), np.linspace(-1, 2, len(q))),
        "quat_integrate": (q, np.ones((len(q), 3)), np.linspace(0, 1e-3, len(q))),
    }
    return table.get(name)


def _call(func, args, kwargs):
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # neither path may warn on these inputs
        out = func(*args, **kwargs)
    return tuple(np.array(o) for o in out) if isinstance(out, tuple) else (np.array(out),)


def _assert_same(a, b):
    for x, y in zip(a, b, strict=True):
        assert x.shape == y.shape and x.dtype == y.dtype
        if x.dtype == bool:
            np.testing.assert_array_equal(x, y)
        else:
            np.testing.assert_allclose(x, y, **TOL)


@needs_numba
@pytest.mark.parametrize("name", rm.__all__)
def test_numpy_and_numba_agree_on_random_batches(name, use):
    func = getattr(rm, name)
    for n in SIZES:
        args, kwargs = _inputs(name, np.random.default_rng(n), n)
        use("numpy")
        expected = _call(func, args, kwargs)
        use("numba")
        got = _call(func, args, kwargs)
        _assert_same(got, expected)


@needs_numba
@pytest.mark.parametrize("name", rm.__all__)
def test_numpy_and_numba_agree_on_a_single_item_and_a_2d_batch(name, use):
    func = getattr(rm, name)
    args, kwargs = _inputs(name, np.random.default_rng(3), 12)
    for shaped in (tuple(a[0] if isinstance(a, np.ndarray) else a for a in args),
                   tuple(a.reshape((3, 4) + a.shape[1:]) if isinstance(a, np.ndarray) else a
                         for a in args)):
        use("numpy")
        expected = _call(func, shaped, kwargs)
        use("numba")
        _assert_same(_call(func, shaped, kwargs), expected)


@needs_numba
@pytest.mark.parametrize("name", sorted(n for n in rm.__all__ if _edge_inputs(n) is not None))
def test_numpy_and_numba_agree_on_edge_cases(name, use):
    func = getattr(rm, name)
    args = _edge_inputs(name)
    results = []
    for backend in ("numpy", "numba"):
        use(backend)
        results.append(_call(func, args, {"warn": False} if name == "euler_from_dcm" else {}))
        # one item at a time (the loop route of the numpy path) gives the same as the batch
        single = [_call(func, tuple(a[i] if isinstance(a, np.ndarray) else a for a in args),
                        {"warn": False} if name == "euler_from_dcm" else {})
                  for i in range(args[0].shape[0])]
        for k, whole in enumerate(results[-1]):
            np.testing.assert_allclose(np.stack([s[k] for s in single]), whole, **TOL)
    _assert_same(results[1], results[0])


def _kernels():
    for path in sorted(GENERATED.glob("[!_]*.py")):
        module = importlib.import_module(f"rigidmotion._generated.{path.stem}")
        for name in module.__all__:
            yield f"{path.stem}.{name}", getattr(module, name)


def _kernel_arguments(kernel, rng, n):
    """Arrays of n items for every argument of a kernel's signature, values in [0.2, 0.9]:
    inside every guard."""
    sig = kernel.signature
    return [rng.uniform(0.2, 0.9, size=(n, *shape))
            for shape in (*sig["inputs"].values(), *sig["outputs"].values())]


@pytest.mark.parametrize("kernel", [k for _, k in _kernels()], ids=[n for n, _ in _kernels()])
def test_every_loop_kernel_computes_what_its_numpy_kernel_computes(kernel):
    """Kernel level, uncompiled: the two printed forms of one derivation agree item by item."""
    dims, n_in, guarded = _backend._spec(kernel)
    loop = _backend._loop_variant(kernel)
    assert loop is not None, "no loop variant"
    args = _kernel_arguments(kernel, np.random.default_rng(11), 7)
    outs_np = [np.empty_like(a) for a in args[n_in:]]
    with np.errstate(all="ignore"):
        returned = kernel(*args[:n_in], *outs_np)
    if guarded:  # these inputs lie well inside every guard: the kernel must accept them all
        assert returned == 0
    for i in range(7):
        item_outs = [np.empty_like(a[i:i + 1]) for a in args[n_in:]]
        try:
            returned = loop(*(a[i:i + 1] for a in args[:n_in]), *item_outs)
        except ValueError:  # math.sqrt of a negative number: numpy gives NaN there
            assert any(np.isnan(o[i]).any() for o in outs_np)
            continue
        if guarded:
            assert returned == 0
        for a, b in zip(item_outs, outs_np, strict=True):
            np.testing.assert_allclose(a[0], b[i], **TOL)


def test_the_loop_files_are_generated_next_to_the_numpy_files():
    numpy_files = sorted(p.name for p in GENERATED.glob("[!_]*.py"))
    loop_files = sorted(p.name for p in (GENERATED / "_loops").glob("[!_]*.py"))
    assert loop_files == numpy_files
    for name in loop_files:
        head = (GENERATED / "_loops" / name).read_text(encoding="utf-8").splitlines()[0]
        assert head == (GENERATED / name).read_text(encoding="utf-8").splitlines()[0]


# -- out= ---------------------------------------------------------------------------------------

OUT_FUNCS = {
    "rotation_matrix_from_quat": (lambda rng, n: (_quaternions(rng, n),), (3, 3)),
    "dcm_from_quat": (lambda rng, n: (_quaternions(rng, n),), (3, 3)),
    "quat_from_dcm": (lambda rng, n: (_rotations(rng, n),), (4,)),
    "quat_mul": (lambda rng, n: (_quaternions(rng, n), _quaternions(rng, n)), (4,)),
    "quat_rotate": (lambda rng, n: (_quaternions(rng, n), rng.normal(size=(n, 3))), (3,)),
    "rotation_matrix_from_axis_angle": (lambda rng, n: (rng.normal(size=(n, 3)),
                                                        rng.normal(size=n)), (3, 3)),
    "dcm_from_axis_angle": (lambda rng, n: (rng.normal(size=(n, 3)), rng.normal(size=n)),
                            (3, 3)),
    "rotation_matrix_from_rotvec": (lambda rng, n: (rng.normal(size=(n, 3)),), (3, 3)),
    "quat_from_rotation_matrix": (lambda rng, n: (_rotations(rng, n),), (4,)),
    "rotvec_from_rotation_matrix": (lambda rng, n: (_rotations(rng, n),), (3,)),
    "se3_adjoint": (lambda rng, n: (rm.transform(_rotations(rng, n), rng.normal(size=(n, 3))),),
                    (6, 6)),
    "se3_exp": (lambda rng, n: (rng.normal(size=(n, 6)),), (4, 4)),
    "se3_hat": (lambda rng, n: (rng.normal(size=(n, 6)),), (4, 4)),
    "se3_left_jacobian": (lambda rng, n: (rng.normal(size=(n, 6)),), (6, 6)),
    "se3_log": (lambda rng, n: (rm.transform(_rotations(rng, n), rng.normal(size=(n, 3))),),
                (6,)),
    "se3_right_jacobian": (lambda rng, n: (rng.normal(size=(n, 6)),), (6, 6)),
    "se3_vee": (lambda rng, n: (rm.se3_hat(rng.normal(size=(n, 6))),), (6,)),
    "so3_left_jacobian": (lambda rng, n: (rng.normal(size=(n, 3)),), (3, 3)),
    "so3_left_jacobian_inv": (lambda rng, n: (rng.normal(size=(n, 3)),), (3, 3)),
    "so3_right_jacobian": (lambda rng, n: (rng.normal(size=(n, 3)),), (3, 3)),
    "so3_right_jacobian_inv": (lambda rng, n: (rng.normal(size=(n, 3)),), (3, 3)),
    "quat_exp": (lambda rng, n: (rng.normal(size=(n, 3)),), (4,)),
    "quat_log": (lambda rng, n: (_quaternions(rng, n),), (3,)),
    "quat_slerp": (lambda rng, n: (_quaternions(rng, n), _quaternions(rng, n),
                                   rng.uniform(size=n)), (4,)),
    "quat_integrate": (lambda rng, n: (_quaternions(rng, n), rng.normal(size=(n, 3)),
                                       rng.uniform(size=n)), (4,)),
}


@pytest.mark.parametrize("backend", ["numpy", pytest.param("numba", marks=needs_numba)])
@pytest.mark.parametrize("name", sorted(OUT_FUNCS))
def test_out_is_written_and_returned(name, backend, use):
    use(backend)
    make, item = OUT_FUNCS[name]
    func = getattr(rm, name)
    for n in (1, 40, _backend.CHUNK + 5):
        args = make(np.random.default_rng(n), n)
        expected = func(*args)
        out = np.full((n,) + item, np.nan)
        assert func(*args, out=out) is out
        np.testing.assert_array_equal(out, expected)
        # a strided out (a view into a bigger array) is written too
        big = np.full((n,) + item + (2,), np.nan)
        view = big[..., 0]
        func(*args, out=view)
        np.testing.assert_array_equal(view, expected)
        assert np.isnan(big[..., 1]).all()


@pytest.mark.parametrize("backend", ["numpy", pytest.param("numba", marks=needs_numba)])
def test_out_may_be_an_input(backend, use):
    use(backend)
    rng = np.random.default_rng(5)
    for n in (1, 7, 100, 3 * _backend.CHUNK):
        p, q = rng.normal(size=(2, n, 4))
        expected = rm.quat_mul(p, q)
        rm.quat_mul(p, q, out=p)
        np.testing.assert_allclose(p, expected, **TOL)
        v = rng.normal(size=(n, 3))
        expected = rm.quat_rotate(q, v)
        rm.quat_rotate(q, v, out=v)
        np.testing.assert_allclose(v, expected, **TOL)


@pytest.mark.parametrize("backend", ["numpy", pytest.param("numba", marks=needs_numba)])
def test_axis_angle_from_dcm_out_is_a_pair(backend, use):
    use(backend)
    R = _rotations(np.random.default_rng(2), 50)
    axis, angle = np.empty((50, 3)), np.empty(50)
    got = rm.axis_angle_from_dcm(R, out=(axis, angle))
    assert got[0] is axis and got[1] is angle
    expected = rm.axis_angle_from_dcm(R)
    np.testing.assert_array_equal(axis, expected[0])
    np.testing.assert_array_equal(angle, expected[1])
    with pytest.raises(ValueError, match="argument 'out' must be a tuple"):
        rm.axis_angle_from_dcm(R, out=axis)
    with pytest.raises(ValueError, match=r"argument 'out\[1\]' must have shape \(50,\)"):
        rm.axis_angle_from_dcm(R, out=(axis, np.empty(49)))


@pytest.mark.parametrize("name", sorted(OUT_FUNCS))
def test_bad_out_raises_naming_out(name):
    make, item = OUT_FUNCS[name]
    func = getattr(rm, name)
    args = make(np.random.default_rng(0), 4)
    with pytest.raises(ValueError, match=rf"{name}: argument 'out' must have shape"):
        func(*args, out=np.empty((5,) + item))
    with pytest.raises(ValueError, match=rf"{name}: argument 'out' must have dtype float64"):
        func(*args, out=np.empty((4,) + item, dtype=np.float32))
    with pytest.raises(ValueError, match=rf"{name}: argument 'out' must be a numpy array"):
        func(*args, out=[[0.0] * 4] * 4)
    readonly = np.empty((4,) + item)
    readonly.flags.writeable = False
    with pytest.raises(ValueError, match=rf"{name}: argument 'out' is read-only"):
        func(*args, out=readonly)


# -- the dispatcher -------------------------------------------------------------------------------

def _python(code, **env):
    import os

    full = dict(os.environ, **env)
    return subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                          check=True, env=full).stdout.strip()


@pytest.mark.slow
def test_the_environment_variable_selects_the_backend():
    code = ("import sys, rigidmotion as rm; from rigidmotion import _backend; "
            "rm.quat_mul([1.0, 0, 0, 0], [1.0, 0, 0, 0]); "
            "print(_backend.backend(), 'numba' in sys.modules)")
    assert _python(code, RIGIDMOTION_BACKEND="numpy") == "numpy False"
    if HAVE_NUMBA:
        assert _python(code, RIGIDMOTION_BACKEND="numba") == "numba True"
        # the default mode: the compiled path, but a small batch does not import numba
        assert _python(code, RIGIDMOTION_BACKEND="") == "numba False"


def test_a_bad_backend_name_is_refused(use):
    with pytest.raises(ValueError, match="backend must be 'numpy' or 'numba'"):
        use("cupy")
    code = "import rigidmotion as rm; rm.quat_mul([1.0, 0, 0, 0], [1.0, 0, 0, 0])"
    with pytest.raises(subprocess.CalledProcessError) as err:
        subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True,
                       env={**__import__("os").environ, "RIGIDMOTION_BACKEND": "fortran"})
    assert "RIGIDMOTION_BACKEND must be 'numpy' or 'numba'" in err.value.stderr


@pytest.mark.slow
def test_numba_is_imported_only_at_the_first_kernel_call():
    """Even with the compiled path forced, ``import rigidmotion`` does not import numba (in
    the default mode a small call does not either: see tests/test_first_call.py). Without
    numba, where it cannot be forced, the default mode runs without it."""
    code = ("import sys, rigidmotion as rm; a = 'numba' in sys.modules; "
            "rm.skew([1.0, 2.0, 3.0]); print(a, 'numba' in sys.modules)")
    forced = {"RIGIDMOTION_BACKEND": "numba"} if HAVE_NUMBA else {}
    assert _python(code, **forced) == f"False {HAVE_NUMBA}"


@needs_numba
@pytest.mark.parametrize("seq", EULER_SEQUENCES)
def test_numpy_and_numba_agree_for_every_euler_sequence(seq, use):
    rng = np.random.default_rng(9)
    for n in (1, 5, 300, _backend.CHUNK + 3):
        angles = rng.uniform(-3.0, 3.0, size=(n, 3))
        results = []
        for backend in ("numpy", "numba"):
            use(backend)
            C = rm.dcm_from_euler(angles, seq)
            results.append((C,) + _call(rm.euler_from_dcm, (C, seq), {"warn": False}))
        _assert_same(results[1], results[0])


def test_the_drift_check_covers_the_loop_files(tmp_path, monkeypatch):
    sp = pytest.importorskip("sympy")
    from rigidmotion import codegen

    def module():
        a = sp.Matrix(sp.symbols("a0:3", real=True))
        t = sp.Symbol("t", real=True)
        m = codegen.GeneratedModule("demo", notebook="book/demo.ipynb", title="Demo kernels.")
        m.add("scaled", inputs={"a": a, "t": t}, outputs={"b": sp.cos(t) * a},
              equations="(0.1)", doc="Test kernel.")
        return m

    monkeypatch.setenv("RIGIDMOTION_GENERATED_DIR", str(tmp_path))
    monkeypatch.setenv("RIGIDMOTION_EXPORT", "1")
    assert module().export() == "src/rigidmotion/_generated/demo.py: 1 kernels, as derived here"
    loop_file = tmp_path / "_loops" / "demo.py"
    assert "for _i in prange(out_b.shape[0]):" in loop_file.read_text()
    monkeypatch.delenv("RIGIDMOTION_EXPORT")
    assert module().export() == "src/rigidmotion/_generated/demo.py: 1 kernels, as derived here"
    loop_file.write_text(loop_file.read_text().replace("math.cos(t)", "-math.cos(t)"))
    with pytest.raises(codegen.GeneratedCodeDrift, match=r"_generated/_loops/demo\.py differs"):
        module().export()
    loop_file.unlink()
    with pytest.raises(codegen.GeneratedCodeDrift, match=r"_loops/demo\.py differs(.|\n)*@@ -0,0 "):
        module().export()


def _guarded_kernels():
    return [(n, k) for n, k in _kernels() if _backend._spec(k)[2]]


@needs_numba
@pytest.mark.parametrize("kernel", [k for _, k in _guarded_kernels()],
                         ids=[n for n, _ in _guarded_kernels()])
def test_the_parallel_loop_computes_and_counts_what_the_serial_loop_does(kernel):
    """The parallel compilation of a guarded loop: the same outputs, the same refused count
    (a sum reduced over the threads), on a batch with refused items spread through it."""
    dims, n_in, _ = _backend._spec(kernel)
    rng = np.random.default_rng(12)
    n = _backend.PARALLEL + 5
    args = _kernel_arguments(kernel, rng, n)
    bad = rng.choice(n, size=37, replace=False)
    args[0][bad] = np.nan                               # refused by every guard
    serial = [np.zeros_like(a) for a in args[n_in:]]
    parallel = [np.zeros_like(a) for a in args[n_in:]]
    assert _backend._compiled_variant(kernel)(*args[:n_in], *serial) == 37
    assert _backend._parallel_variant(kernel)(*args[:n_in], *parallel) == 37
    for a, b in zip(parallel, serial, strict=True):
        np.testing.assert_array_equal(a, b)


@needs_numba
def test_a_large_batch_runs_serially_while_another_thread_runs_a_parallel_loop(use):
    use("numba")
    q = _quaternions(np.random.default_rng(5), _backend.PARALLEL * 2)
    expected = rm.rotation_matrix_from_quat(q)
    assert _backend._parallel_lock.acquire(blocking=False)
    try:                                                # as if another thread held it
        got = rm.rotation_matrix_from_quat(q)
    finally:
        _backend._parallel_lock.release()
    np.testing.assert_array_equal(got, expected)


def _calls_on_valid_input(rng):
    """(name, call) of every public function on valid input, tiny and huge components too."""
    q = _quaternions(rng, 40)
    q[:5] *= 1e-300                    # still inside the range every function accepts
    q[5:10] *= 1e300
    v = rng.normal(size=(40, 3))
    v[:5] *= 1e-310                    # subnormal components
    C = _rotations(rng, 40)
    angles = rng.uniform(-3, 3, size=(40, 3))
    T = np.tile(np.eye(4), (40, 1, 1))
    T[:, :3, :3], T[:, :3, 3] = C, v
    return [
        ("quat_mul", lambda: rm.quat_mul(q, q[::-1])),
        ("quat_rotate", lambda: rm.quat_rotate(q, v)),
        ("quat_norm", lambda: rm.quat_norm(q)),
        ("quat_inv", lambda: rm.quat_inv(q)),
        ("rotation_matrix_from_quat", lambda: rm.rotation_matrix_from_quat(q)),
        ("dcm_from_quat", lambda: rm.dcm_from_quat(q)),
        ("quat_from_dcm", lambda: rm.quat_from_dcm(C)),
        ("rotvec_from_rotation_matrix", lambda: rm.rotvec_from_rotation_matrix(C)),
        ("rotation_matrix_from_rotvec", lambda: rm.rotation_matrix_from_rotvec(v)),
        ("axis_angle_from_quat", lambda: rm.axis_angle_from_quat(q)),
        ("quat_from_axis_angle", lambda: rm.quat_from_axis_angle(v + 1e-300, angles[:, 0])),
        ("rotation_matrix_from_axis_angle",
         lambda: rm.rotation_matrix_from_axis_angle(v, angles[:, 0] * 0)),
        ("axis_angle_from_dcm", lambda: rm.axis_angle_from_dcm(C)),
        ("dcm_from_euler", lambda: rm.dcm_from_euler(angles, "zyx")),
        ("skew", lambda: rm.skew(v)),
        ("transform_point", lambda: rm.transform_point(T, v)),
    ]


@pytest.mark.parametrize("backend", ["numpy", pytest.param("numba", marks=needs_numba)])
def test_the_callers_errstate_does_not_reach_the_package(backend, use):
    """Valid input gives the same result under ``np.errstate(all="raise")`` as without: the
    caller's floating-point error state is not the package's (the compiled loops never
    see it, and the numpy path must not either)."""
    use(backend)
    for name, call in _calls_on_valid_input(np.random.default_rng(30)):
        expected = call()
        with np.errstate(all="raise"):
            got = call()
        expected = expected if isinstance(expected, tuple) else (expected,)
        got = got if isinstance(got, tuple) else (got,)
        for a, b in zip(expected, got, strict=True):
            np.testing.assert_array_equal(a, b, err_msg=name)


@pytest.mark.parametrize("backend", ["numpy", pytest.param("numba", marks=needs_numba)])
@pytest.mark.parametrize("n", SIZES)
def test_views_from_broadcast_arrays_give_no_warning(backend, n, use):
    """``np.broadcast_arrays`` returns views that warn when written to; the package only
    reads its inputs (the suite turns every warning into an error)."""
    use(backend)
    rng = np.random.default_rng(31)
    q, v = np.broadcast_arrays(_quaternions(rng, n)[:, None, :], rng.normal(size=(1, 2, 4)))
    C = np.broadcast_arrays(_rotations(rng, n)[:, None], np.zeros((1, 2, 3, 3)))[0]
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        np.testing.assert_array_equal(rm.quat_mul(q, v), rm.quat_mul(np.array(q), np.array(v)))
        np.testing.assert_array_equal(rm.rotation_matrix_from_quat(q),
                                      rm.rotation_matrix_from_quat(np.array(q)))
        np.testing.assert_array_equal(rm.quat_from_dcm(C), rm.quat_from_dcm(np.array(C)))
        np.testing.assert_array_equal(rm.quat_rotate(q, v[..., 1:]),
                                      rm.quat_rotate(np.array(q), np.array(v[..., 1:])))


def _parallel_taken(monkeypatch, load) -> bool:
    """Whether a large call takes the parallel loop with the 1-minute load average at
    ``load`` (this process's own average busy threads taken as none)."""
    monkeypatch.setattr(_backend.os, "getloadavg", lambda: (load, load, load))
    monkeypatch.setattr(_backend, "_own", [float("inf"), 0.0, 0.0])   # no update of its own
    monkeypatch.setattr(_backend, "_threads", lambda: 2)
    taken = []
    real = _backend._parallel_variant

    def spy(kernel):
        taken.append(kernel)
        return real(kernel)

    monkeypatch.setattr(_backend, "_parallel_variant", spy)
    q = _quaternions(np.random.default_rng(40), _backend.PARALLEL)
    np.testing.assert_array_equal(rm.rotation_matrix_from_quat(q),
                                  rm.rotation_matrix_from_quat(q[:, None])[:, 0])
    return bool(taken)


@needs_numba
def test_the_parallel_loop_runs_only_with_a_core_free_for_each_thread(monkeypatch, use):
    use("numba")
    cores = len(_backend.os.sched_getaffinity(0))
    assert _parallel_taken(monkeypatch, 0.0) == (cores >= 2)
    assert not _parallel_taken(monkeypatch, float(cores))   # every core busy elsewhere


def test_the_load_of_this_process_is_not_counted_as_other_work(monkeypatch):
    """A process that keeps its own threads busy (load 2 on 2 cores, 2 busy threads of its
    own) still finds its cores free; the same load from other processes does not."""
    monkeypatch.setattr(_backend.os, "getloadavg", lambda: (2.0, 2.0, 2.0))
    monkeypatch.setattr(_backend.os, "sched_getaffinity", lambda pid: {0, 1}, raising=False)
    monkeypatch.setattr(_backend, "_own", [float("inf"), 0.0, 2.0])
    assert _backend._cores_free(2)
    monkeypatch.setattr(_backend, "_own", [float("inf"), 0.0, 0.0])
    assert not _backend._cores_free(2)
