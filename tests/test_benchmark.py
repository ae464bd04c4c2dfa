"""The benchmark script runs, and its correctness checks run and can fail.

No timing is asserted: times depend on the machine. What is checked is that
``benchmarks/run.py --smoke`` completes, that it verified the mapping of every task for
every installed library before timing, that its accuracy and import checks produced their
results, that a wrong mapping would be caught, and that the stored results file (read by the
book's performance appendix) is a complete full run.
"""

from __future__ import annotations

import json
import pathlib
import subprocess
import sys

import numpy as np
import pytest

pytestmark = pytest.mark.slow   # left out of `make quick`

ROOT = pathlib.Path(__file__).resolve().parents[1]
SCRIPT = ROOT / "benchmarks" / "run.py"
TASKS = {"q2m", "m2q", "mul", "rv2m", "m2rv", "rotate"}


def _benchmark_modules():
    """The adapters and the verification of the benchmark (benchmarks/rmbench)."""
    if str(ROOT / "benchmarks") not in sys.path:
        sys.path.insert(0, str(ROOT / "benchmarks"))
    from rmbench import peers, verify

    return peers, verify


@pytest.fixture(scope="module")
def smoke(tmp_path_factory):
    out = tmp_path_factory.mktemp("bench") / "results.json"
    proc = subprocess.run([sys.executable, str(SCRIPT), "--smoke", "--output", str(out)],
                          capture_output=True, text=True, timeout=600, cwd=ROOT)
    assert proc.returncode == 0, f"run.py --smoke failed:\n{proc.stdout[-3000:]}\n{proc.stderr}"
    return proc.stdout, json.loads(out.read_text(encoding="utf-8"))


def test_smoke_run_completes_and_reports(smoke):
    stdout, results = smoke
    assert results["mode"] == "smoke"
    assert "mappings verified" in stdout
    assert "wrote" in stdout


def test_every_mapping_was_verified_before_timing(smoke):
    _, results = smoke
    installed = {k for k, e in results["libraries"].items() if e["installed"]}
    assert {"rigidmotion", "scipy"} <= installed
    checks = results["verification"]["checks"]
    assert results["verification"]["count"] == len(checks) > 0
    seen = {(c["task"], c["library"]) for c in checks}
    assert seen == {(t, lib) for t in TASKS for lib in installed}
    tol = results["verification"]["tolerance"]
    assert all(c["max_diff_reference"] < tol and c["max_diff_rigidmotion"] < tol for c in checks)
    # every timed path was verified
    timed = {(t, r["library"], r["variant"]) for t, task in results["tasks"].items()
             for r in task["variants"]}
    assert timed == {(c["task"], c["library"], c["variant"]) for c in checks}


def test_accuracy_and_import_checks_ran(smoke):
    _, results = smoke
    ours = [a for a in results["accuracy"] if a["library"] == "rigidmotion"]
    assert {a["task"] for a in ours} == TASKS
    for a in ours:
        for part in ("random", "hard"):
            assert "exception" not in a[part], a
            assert a[part]["n"] > 0 and a[part]["max_error"] is not None
    rotvec = next(a for a in ours if a["task"] == "m2rv")
    assert "minimal" in rotvec["hard"]
    overhead = results["overhead_n1"]
    assert set(overhead) == TASKS | {"backend"}
    assert all(overhead[t]["call_s"] > 0 and overhead[t]["kernel_s"] > 0 for t in TASKS)
    if overhead["backend"] == "numba":
        assert results["compile"]["empty_cache_first_calls_s"] > 0
    imports = results["imports"]
    assert set(imports["forbidden_checked"]) >= {"sympy", "scipy", "numba", "matplotlib"}
    assert imports["forbidden_imported"] == []
    assert imports["rigidmotion_modules"]


def test_a_wrong_mapping_is_caught():
    peers, verify = _benchmark_modules()
    table = peers.BUILDERS["rigidmotion"]()
    ours = {task: [peers.Variant("rigidmotion", *rows[0][:3])] for task, rows in table.items()}
    assert len(verify.verify(ours, np.random.default_rng(0), 8)) == len(TASKS)
    # a peer whose matrices are passive (transposed) where active ones are expected
    transposed = peers.Variant("peer", "default", "R.T",
                               lambda q: np.swapaxes(ours["q2m"][0].fn(q), -1, -2))
    ours["q2m"].append(transposed)
    with pytest.raises(AssertionError, match="disagrees"):
        verify.verify(ours, np.random.default_rng(0), 8)


@pytest.mark.parametrize(("name", "backend"), [("results.json", "numpy"),
                                               ("results-numba.json", "numba")])
def test_stored_results_are_a_complete_full_run(name, backend):
    results = json.loads((ROOT / "benchmarks" / name).read_text(encoding="utf-8"))
    assert results["mode"] == "full"
    assert results["rigidmotion_backend"] == backend
    sizes = [str(n) for n in results["settings"]["sizes"]]
    assert sizes == ["1", "1000", "100000", "1000000"]
    assert set(results["tasks"]) == TASKS
    for task in results["tasks"].values():
        assert set(task["floor"]["times"]) == set(sizes)
        for row in task["variants"]:
            assert set(row["times"]) == set(sizes), row["call"]
    for key in ("cpu_model", "logical_cpus", "memory_gib", "numpy", "environment"):
        assert key in results["machine"]
    assert results["verification"]["count"] > 0
    assert set(results["overhead_n1"]) == TASKS | {"backend"}
    assert (results["compile"] is not None) == (backend == "numba")
    assert {t["task"] for t in results["targets"]} == TASKS | {"all", "import"}
