"""The exporter: printed kernels compute what the expressions say, the drift check bites, and
the generated files are formatted, within 100 columns, and carry their contract as data."""

from __future__ import annotations

import importlib
import importlib.util
import inspect
import pathlib
import shutil
import subprocess
import sys
import types

import nbformat
import numpy as np
import pytest
import sympy as sp
from nbclient import NotebookClient
from nbclient.exceptions import CellExecutionError

from rigidmotion import codegen

ROOT = pathlib.Path(__file__).resolve().parents[1]


def _module(tmp_path):
    a = sp.Matrix(sp.symbols("a0:3", real=True))
    t = sp.Symbol("t", real=True)
    m = codegen.GeneratedModule("demo", notebook="book/demo.ipynb", title="Demo kernels.")
    m.add("scaled_outer", inputs={"a": a, "t": t},
          outputs={"M": sp.cos(t) * a * a.T, "n": sp.sqrt(a.dot(a)) + sp.sin(t)},
          equations="(0.1)", doc="Test kernel.")
    return m


def _load(path, monkeypatch):
    """The module of a generated file outside the package (its loop twin imported first)."""
    path = pathlib.Path(path)
    loops = path.parent / "_loops" / path.name if path.parent.name != "_loops" else path
    spec = importlib.util.spec_from_file_location("demo_generated_loops", loops)
    twin = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(twin)
    if loops == path:
        return twin
    # ``from rigidmotion._generated._loops import <name> as _loops`` finds the twin here
    monkeypatch.setitem(sys.modules, f"rigidmotion._generated._loops.{path.stem}", twin)
    spec = importlib.util.spec_from_file_location("demo_generated", path)
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def test_export_writes_then_matches(tmp_path, monkeypatch):
    monkeypatch.setenv("RIGIDMOTION_GENERATED_DIR", str(tmp_path))
    monkeypatch.setenv("RIGIDMOTION_EXPORT", "1")
    assert not (tmp_path / "demo.py").exists()
    written = _module(tmp_path).export()
    assert (tmp_path / "demo.py").exists() and (tmp_path / "_loops" / "demo.py").exists()
    monkeypatch.delenv("RIGIDMOTION_EXPORT")
    checked = _module(tmp_path).export()
    # the same line in both modes: a notebook's stored output does not depend on the mode
    assert written == checked == "src/rigidmotion/_generated/demo.py: 1 kernels, as derived here"


def _live_modules(monkeypatch):
    """Stand-ins for imported ``rigidmotion._generated.demo`` and its loop twin, each with a
    stale kernel and one that the derivation no longer has."""
    live = {}
    for name in ("rigidmotion._generated._loops.demo", "rigidmotion._generated.demo"):
        module = types.ModuleType(name)
        exec("__all__ = ['scaled_outer', 'gone']\n"
             "def scaled_outer(*args):\n    return 'stale'\n"
             "def gone():\n    pass\n", module.__dict__)
        monkeypatch.setitem(sys.modules, name, module)
        live[name] = module
    return live["rigidmotion._generated.demo"], live["rigidmotion._generated._loops.demo"]


@pytest.mark.parametrize("mode", ["write", "check"])
def test_export_installs_the_derived_kernels_into_the_live_modules(tmp_path, monkeypatch, mode):
    monkeypatch.setenv("RIGIDMOTION_GENERATED_DIR", str(tmp_path))
    monkeypatch.setenv("RIGIDMOTION_EXPORT", "1")
    if mode == "check":
        _module(tmp_path).export()                    # the committed files, then a check
        monkeypatch.delenv("RIGIDMOTION_EXPORT")
    mod, loops = _live_modules(monkeypatch)
    stale = mod.scaled_outer
    _module(tmp_path).export()
    assert sys.modules["rigidmotion._generated.demo"] is mod      # the same module object
    assert mod.scaled_outer is not stale and not hasattr(mod, "gone")
    assert not hasattr(loops, "gone")
    assert mod.scaled_outer.loop is loops.scaled_outer            # the twin as data
    rng = np.random.default_rng(2)
    a, t = rng.normal(size=(4, 3)), rng.normal(size=4)
    for kernel, n in ((mod.scaled_outer, 4), (loops.scaled_outer, 4)):
        M, norm = kernel(a, t, np.empty((n, 3, 3)), np.empty(n))
        np.testing.assert_allclose(norm, np.linalg.norm(a, axis=-1) + np.sin(t), rtol=1e-14)
    # the code runs from the file whose text it is (tracebacks, inspect, numba's cache)
    assert inspect.getsourcefile(mod.scaled_outer) == str(tmp_path / "demo.py")


def test_a_drifted_export_installs_nothing(tmp_path, monkeypatch):
    monkeypatch.setenv("RIGIDMOTION_GENERATED_DIR", str(tmp_path))
    monkeypatch.delenv("RIGIDMOTION_EXPORT", raising=False)
    mod, _ = _live_modules(monkeypatch)
    with pytest.raises(codegen.GeneratedCodeDrift):
        _module(tmp_path).export()
    assert mod.scaled_outer() == "stale"


def test_generated_kernel_computes_the_expression_batched(tmp_path, monkeypatch):
    monkeypatch.setenv("RIGIDMOTION_GENERATED_DIR", str(tmp_path))
    monkeypatch.setenv("RIGIDMOTION_EXPORT", "1")
    _module(tmp_path).export()
    mod = _load(tmp_path / "demo.py", monkeypatch)
    rng = np.random.default_rng(1)
    a, t = rng.normal(size=(2, 5, 3)), rng.normal(size=(5,))
    M, n = mod.scaled_outer(a, t, np.empty((2, 5, 3, 3)), np.empty((2, 5)))
    expected = np.cos(t)[..., None, None] * a[..., :, None] * a[..., None, :]
    np.testing.assert_allclose(M, expected, rtol=1e-14)
    np.testing.assert_allclose(n, np.linalg.norm(a, axis=-1) + np.sin(t), rtol=1e-14)
    assert "import sympy" not in (tmp_path / "demo.py").read_text()


def test_drift_is_reported_with_a_diff_and_the_command(tmp_path, monkeypatch):
    monkeypatch.setenv("RIGIDMOTION_GENERATED_DIR", str(tmp_path))
    monkeypatch.setenv("RIGIDMOTION_EXPORT", "1")
    _module(tmp_path).export()
    monkeypatch.delenv("RIGIDMOTION_EXPORT")
    path = tmp_path / "demo.py"
    path.write_text(path.read_text().replace("= numpy.cos", "= -numpy.cos", 1))
    with pytest.raises(codegen.GeneratedCodeDrift) as err:
        _module(tmp_path).export()
    message = str(err.value)
    assert "make export" in message
    assert "--- src/rigidmotion/_generated/demo.py (committed)" in message
    assert "-numpy.cos" in message


def test_missing_generated_file_is_drift(tmp_path, monkeypatch):
    monkeypatch.setenv("RIGIDMOTION_GENERATED_DIR", str(tmp_path))
    monkeypatch.delenv("RIGIDMOTION_EXPORT", raising=False)
    with pytest.raises(codegen.GeneratedCodeDrift, match="make export"):
        _module(tmp_path).export()


def test_outputs_may_only_use_input_symbols():
    x, y = sp.symbols("x y", real=True)
    m = codegen.GeneratedModule("demo", notebook="book/demo.ipynb", title="Demo.")
    with pytest.raises(ValueError, match="not inputs: y"):
        m.add("f", inputs={"x": x}, outputs={"r": x + y}, equations="(0)", doc="Bad.")


@pytest.mark.slow
def test_a_flipped_sign_in_a_committed_file_fails_its_notebook(tmp_path, monkeypatch):
    """End to end: nbval runs the notebook; a hand-edited generated file must fail it."""
    shutil.copytree(ROOT / "src/rigidmotion/_generated", tmp_path / "gen")
    target = tmp_path / "gen" / "vectors.py"
    text = target.read_text()
    negated = "numpy.negative(u_2, out=out_S[..., 0, 1])"   # S[0, 1] = -u_2
    assert negated in text
    target.write_text(text.replace(negated, "out_S[..., 0, 1] = u_2", 1))
    monkeypatch.setenv("RIGIDMOTION_GENERATED_DIR", str(tmp_path / "gen"))
    monkeypatch.delenv("RIGIDMOTION_EXPORT", raising=False)
    nb = nbformat.read(ROOT / "book/vectors.ipynb", as_version=4)
    client = NotebookClient(nb, timeout=300, kernel_name="python3",
                            resources={"metadata": {"path": str(ROOT / "book")}})
    with pytest.raises(CellExecutionError) as err:
        client.execute()
    message = str(err.value)
    assert "GeneratedCodeDrift" in message
    assert "make export" in message
    assert "-    out_S[..., 0, 1] = u_2" in message


def _guarded_module():
    q = sp.Matrix(sp.symbols("q0:4", real=True))
    h = sp.Symbol("h", real=True)
    n2 = q.dot(q)
    m = codegen.GeneratedModule("guarded", notebook="book/demo.ipynb", title="Guarded demo.")
    m.add("unit", inputs={"q": q, "h": h}, outputs={"u": q / sp.sqrt(n2), "s": sp.sinc(h)},
          equations="(0.2)", doc="Test kernel.", guard=sp.And(n2 >= 1e-280, n2 <= 1e290))
    return m


@pytest.mark.parametrize("variant", ["numpy", "loop"])
def test_a_guarded_kernel_counts_what_it_refuses_without_a_warning(tmp_path, monkeypatch,
                                                                    variant):
    monkeypatch.setenv("RIGIDMOTION_GENERATED_DIR", str(tmp_path))
    monkeypatch.setenv("RIGIDMOTION_EXPORT", "1")
    _guarded_module().export()
    path = tmp_path / ("guarded.py" if variant == "numpy" else "_loops/guarded.py")
    kernel = _load(path, monkeypatch).unit
    rng = np.random.default_rng(3)
    q, h = rng.normal(size=(6, 4)), np.array([0.0, 1e-300, 0.5, -2.0, 3.0, 1e-9])
    u, s = np.empty((6, 4)), np.empty(6)
    assert kernel(q, h, u, s) == 0                   # all accepted: every output is written
    np.testing.assert_allclose(u, q / np.linalg.norm(q, axis=-1)[:, None], rtol=1e-15)
    expected = np.array([1.0, 1.0] + [np.sin(x) / x for x in h[2:]])
    np.testing.assert_allclose(s, expected, rtol=1e-15)  # sinc is finite at 0
    bad = q.copy()
    bad[1] = 0.0                                      # zero norm: below the guard
    bad[3] = [1e200, 0.0, 0.0, 0.0]                   # squared norm overflows: above it
    bad[4, 2] = np.nan                                # not finite
    # filterwarnings=error: a division by zero or an invalid operation would raise here
    if variant == "numpy":
        assert kernel(bad, h, np.empty((6, 4)), np.empty(6)) == 3
    else:  # the backend runs the uncompiled loop with numpy's errors raised, then numpy
        with np.errstate(all="raise"), pytest.raises(FloatingPointError):
            kernel(bad, h, np.empty((6, 4)), np.empty(6))
        bad[3] = q[3]
        assert kernel(bad, h, np.empty((6, 4)), np.empty(6)) == 2
    # q is checked by the guard's bound on q.q (a NaN or an infinity makes it false), h by
    # its own finiteness check
    assert "Guard: h is finite, and" in kernel.__doc__
    for where, value in (((0, 1), np.inf), ((2, 0), -np.inf), ((5, 3), np.nan)):
        worse = q.copy()
        worse[where] = value
        assert kernel(worse, h, np.empty((6, 4)), np.empty(6)) == 1
    odd_h = h.copy()
    odd_h[2] = np.nan
    assert kernel(q, odd_h, np.empty((6, 4)), np.empty(6)) == 1


def _steps_module():
    # A column chosen once by a Piecewise, then normalised: the chosen value is a step.
    a, b = sp.Matrix(sp.symbols("a0:3", real=True)), sp.Matrix(sp.symbols("b0:3", real=True))
    pick = a.dot(a) >= b.dot(b)
    n = sp.Matrix(sp.symbols("n0:3", real=True))
    n2 = sp.Symbol("n2_sum", real=True)
    steps = {n[j]: sp.Piecewise((a[j], pick), (b[j], True)) for j in range(3)}
    steps[n2] = n.dot(n)
    m = codegen.GeneratedModule("steps", notebook="book/demo.ipynb", title="Steps demo.")
    m.add("longer_unit", inputs={"a": a, "b": b}, outputs={"u": n / sp.sqrt(n2)},
          equations="(0.3)", doc="Test kernel.", guard=sp.And(n2 >= 1e-280, n2 <= 1e290),
          steps=steps)
    return m


@pytest.mark.parametrize("variant", ["numpy", "loop"])
def test_steps_are_computed_once_and_used_by_outputs_and_guard(tmp_path, monkeypatch, variant):
    monkeypatch.setenv("RIGIDMOTION_GENERATED_DIR", str(tmp_path))
    monkeypatch.setenv("RIGIDMOTION_EXPORT", "1")
    _steps_module().export()
    path = tmp_path / ("steps.py" if variant == "numpy" else "_loops/steps.py")
    source = path.read_text()
    assert source.count("n2_sum = ") == 1              # one assignment of the step
    assert "numpy.where" not in source.split("n2_sum = ")[1].split("\n")[0]
    kernel = _load(path, monkeypatch).longer_unit
    rng = np.random.default_rng(4)
    a, b = rng.normal(size=(7, 3)), rng.normal(size=(7, 3))
    u = np.empty((7, 3))
    assert kernel(a, b, u) == 0
    longer = np.where((np.sum(a * a, -1) >= np.sum(b * b, -1))[:, None], a, b)
    np.testing.assert_allclose(u, longer / np.linalg.norm(longer, axis=-1)[:, None], rtol=1e-15)
    a[2], b[2] = 0.0, 0.0                              # both zero: the guard refuses it
    assert kernel(a, b, np.empty((7, 3))) == 1


def test_steps_must_be_new_symbols_used_in_order():
    x, y = sp.symbols("x y", real=True)
    m = codegen.GeneratedModule("bad", notebook="book/demo.ipynb", title="Bad.")
    s, t = sp.symbols("s t", real=True)
    with pytest.raises(ValueError, match="earlier steps: t"):
        m.add("k", inputs={"x": x}, outputs={"o": s}, equations="(0)", doc="K.",
              steps={s: t + x, t: x})
    with pytest.raises(ValueError, match="must be a new symbol"):
        m.add("k", inputs={"x": x}, outputs={"o": x}, equations="(0)", doc="K.",
              steps={sp.Symbol("x7"): x})
    with pytest.raises(ValueError, match="must be a new symbol"):
        m.add("k", inputs={"x": x}, outputs={"o": x}, equations="(0)", doc="K.", steps={x: 2 * x})


GENERATED = ROOT / "src/rigidmotion/_generated"
FILES = sorted(GENERATED.glob("[!_]*.py")) + sorted((GENERATED / "_loops").glob("[!_]*.py"))


def test_every_generated_line_fits_in_100_columns():
    assert len(FILES) >= 18, "the generated modules and their loop variants"
    long = [f"{path.relative_to(ROOT)}:{n}: {len(line)} columns"
            for path in FILES for n, line in enumerate(path.read_text().splitlines(), 1)
            if len(line) > 100]
    assert not long, "\n".join(long)


@pytest.mark.parametrize("command", [["check"], ["format", "--check"]], ids=["check", "format"])
def test_ruff_passes_on_the_generated_files_without_exceptions(command, tmp_path, monkeypatch):
    """The committed files and a fresh export, under the repository's ruff configuration
    (which has no per-file exception for them)."""
    config = (ROOT / "pyproject.toml").read_text()
    ruff_config = config[config.index("[tool.ruff"):]
    assert "_generated" not in ruff_config, "a ruff exception for the generated files"
    monkeypatch.setenv("RIGIDMOTION_GENERATED_DIR", str(tmp_path))
    monkeypatch.setenv("RIGIDMOTION_EXPORT", "1")
    for module in (_module(tmp_path), _guarded_module(), _steps_module()):
        module.export()
    fresh = sorted(tmp_path.rglob("[!_]*.py"))
    done = subprocess.run([sys.executable, "-m", "ruff", *command, "--config",
                           str(ROOT / "pyproject.toml"), *map(str, FILES + fresh)],
                          cwd=ROOT, capture_output=True, text=True)
    assert done.returncode == 0, done.stdout + done.stderr


def test_every_kernel_has_sections_signature_and_loop_twin():
    """Each numpy kernel's signature names its parameters in order, its ``loop`` is the
    function of the same name in the loop module, and a guarded kernel returns a count."""
    kernels = 0
    for path in sorted(GENERATED.glob("[!_]*.py")):
        mod = importlib.import_module(f"rigidmotion._generated.{path.stem}")
        loops = importlib.import_module(f"rigidmotion._generated._loops.{path.stem}")
        assert mod.__all__ == loops.__all__, path.name
        for name in mod.__all__:
            kernel, kernels = getattr(mod, name), kernels + 1
            sig = kernel.signature
            assert set(sig) == {"inputs", "outputs", "guarded"}, name
            outs = ["out_" + o for o in sig["outputs"]]
            assert list(inspect.signature(kernel).parameters) == [*sig["inputs"], *outs], name
            assert kernel.loop is getattr(loops, name), name
            loop_params = [a + "_all" if s == () else a for a, s in sig["inputs"].items()]
            assert list(inspect.signature(kernel.loop).parameters) == loop_params + outs, name
            source = inspect.getsource(kernel)
            sections = ["# inputs", "# outputs"] + (["# guard"] if sig["guarded"] else [])
            assert all(s in source for s in sections), name
            # called on a batch of two items of its shapes: a count, or its out arrays
            args = [np.full((2, *s), 0.5) for s in sig["inputs"].values()]
            out = [np.empty((2, *s)) for s in sig["outputs"].values()]
            with np.errstate(all="ignore"):
                result = kernel(*args, *out)
            if sig["guarded"]:
                assert isinstance(result, (int, np.integer)) and 0 <= result <= 2, name
            else:
                result = result if isinstance(result, tuple) else (result,)
                assert len(result) == len(out) and all(
                    r is o for r, o in zip(result, out, strict=True)), name
    assert kernels >= 60


def test_a_public_function_runs_the_code_installed_into_its_generated_module(tmp_path):
    """What a notebook relies on when it exports before it tests the package: after the
    installation, ``rigidmotion.skew`` computes what the installed source says."""
    import rigidmotion as rm
    from rigidmotion import _backend
    from rigidmotion.codegen.module import install

    u = np.array([[1.0, 2.0, 3.0]] * 3)
    before = rm.skew(u)
    # S[0, 1] = -u_2, as each variant writes it, and with the sign flipped
    flips = {"rigidmotion._generated._loops.vectors": ("= -u_2", "= u_2"),
             "rigidmotion._generated.vectors": ("numpy.negative(u_2, out=out_S[..., 0, 1])",
                                                "out_S[..., 0, 1] = u_2")}
    files = [("rigidmotion._generated._loops.vectors", GENERATED / "_loops" / "vectors.py"),
             ("rigidmotion._generated.vectors", GENERATED / "vectors.py")]
    assert all(flips[name][0] in path.read_text() for name, path in files)
    flipped = [(name, path.read_text().replace(*flips[name], 1)) for name, path in files]
    try:
        # under another file name: a mutant must not enter numba's cache of the real file
        for name, source in flipped:
            assert install(name, source, tmp_path / "mutant.py")
        with _backend.using("numpy"):
            after = rm.skew(u)
    finally:
        for name, path in files:
            install(name, path.read_text(), path)
    np.testing.assert_array_equal(after[:, 0, 1], -before[:, 0, 1])
    np.testing.assert_array_equal(rm.skew(u), before)
