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


def _targets_module():
    _benchmark_modules()
    from rmbench import targets

    return targets


@pytest.fixture(scope="module")
def smoke(tmp_path_factory):
    out = tmp_path_factory.mktemp("bench") / "results.json"
    proc = subprocess.run([sys.executable, str(SCRIPT), "--smoke", "--first-call",
                           "--output", str(out)],
                          capture_output=True, text=True, timeout=900, cwd=ROOT)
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


def test_smoke_run_writes_every_section(smoke):
    _, results = smoke
    assert results["schema"] == 2
    assert results["path"] in ("numpy", "one thread", "all cores")
    assert (results["numba_threads"] is None) == (results["rigidmotion_backend"] == "numpy")
    assert len(results["load_average"]["start"]) == len(results["load_average"]["end"]) == 3
    memory = results["memory"]["rows"]
    assert {r["case"] for r in memory} == TASKS | {"mul broadcast", "rotate broadcast"}
    assert all(r["peak_bytes"] >= r["output_bytes"] > 0 for r in memory)
    first = results["first_call"]
    assert {(r["mode"], r["batch"]) for r in first["rows"]} >= {("numpy", "small"),
                                                                ("numpy", "compiled")}
    assert all(not r["cold"]["numba_imported"] for r in first["rows"] if r["mode"] == "numpy")
    for t in results["targets"]:
        assert set(t) == {"path", "task", "n", "target", "value", "met", "info"}, t
        assert t["path"] == results["path"]
    assert {"first call", "memory", "import", "all"} <= {t["task"] for t in results["targets"]}


def _summary(speedup, floor_ratio, nq_speedup):
    """A made-up summary: rigidmotion ``speedup`` times faster than scipy's default and every
    peer at every N, ``floor_ratio`` times the floor, ``nq_speedup`` against numpy-quaternion."""
    out = {}
    for task in TASKS:
        out[task] = {}
        for n in (1, 10**3, 10**5, 10**6):
            peers = {"scipy": {"speedup_vs_default": speedup, "speedup_vs_fastest": speedup},
                     "numpy-quaternion": {"speedup_vs_default": nq_speedup,
                                          "speedup_vs_fastest": nq_speedup}}
            out[task][str(n)] = {"rigidmotion_s": 1.0, "rigidmotion_over_floor": floor_ratio,
                                 "peers": peers,
                                 "fastest_peer": {"speedup": min(speedup, nq_speedup)}}
    return out


def test_the_targets_flag_a_missed_target():
    tg = _targets_module()
    sizes = (1, 10**3, 10**5, 10**6)
    good = tg.speed_targets(_summary(1.5, 3.0, 1.5), sizes, "numpy")
    assert not tg.missed(good)
    slow = tg.speed_targets(_summary(0.9, 3.0, 1.5), sizes, "numpy")
    gone = {(t["task"], t["n"], t["target"]) for t in tg.missed(slow)}
    assert ("q2m", 10**3, "faster than scipy's default API") in gone
    assert ("all", 10**6, "no slower than the fastest peer on 4 of 6") in gone
    product = tg.speed_targets(_summary(1.5, 3.0, 0.4), sizes, "numpy")
    assert [t["target"] for t in tg.missed(product)] == [
        "within 2x of numpy-quaternion", "no slower than the fastest peer on 4 of 6"]
    # the compiled path: the rotation-vector tasks within 5x of the floor, the others' 2x is
    # information only
    compiled = tg.speed_targets(_summary(1.5, 6.0, 1.5), sizes, "one thread")
    assert {(t["task"], t["target"]) for t in tg.missed(compiled)} == {
        ("rv2m", "within 5x of the floor"), ("m2rv", "within 5x of the floor")}
    ahead = tg.speed_targets(_summary(0.99, 3.0, 1.5), sizes, "all cores")
    assert {t["n"] for t in tg.missed(ahead) if t["target"] == "ahead of every peer"} == {
        10**5, 10**6}


def test_the_first_call_and_memory_targets_can_fail():
    tg = _targets_module()

    def row(mode, batch, total, imported=False):
        cold = {"total_s": total, "numba_imported": imported}
        return {"mode": mode, "batch": batch, "n": 1, "cold": cold,
                "warm": {"total_s": total}, "warm_numba_imported": imported}

    first = {"rows": [row("default", "small", 0.9, imported=True),
                      row("default", "compiled", 0.3), row("numpy", "small", 0.1),
                      row("numpy", "compiled", 0.1)]}
    gone = [t["target"] for t in tg.missed(tg.first_call_targets(first, "numpy"))]
    assert gone == ["a small batch never imports numba",
                    "warm cache: within 0.5 s of the numpy path"]
    memory = {"rows": [{"case": "rotate broadcast", "task": "rotate", "items": 10,
                        "peak_bytes": 2000, "output_bytes": 1000, "allowance_bytes": 1500,
                        "peak_over_output": 2.0}]}
    assert len(tg.missed(tg.memory_targets(memory, "numpy"))) == 1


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


@pytest.mark.parametrize(("name", "backend", "path"),
                         [("results.json", "numpy", "numpy"),
                          ("results-numba-1thread.json", "numba", "one thread"),
                          ("results-numba.json", "numba", "all cores")])
def test_stored_results_are_a_complete_full_run(name, backend, path):
    file = ROOT / "benchmarks" / name
    if not file.exists():
        pytest.skip(f"{name} not recorded yet (make bench writes it)")
    results = json.loads(file.read_text(encoding="utf-8"))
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
    assert {t["task"] for t in results["targets"]} >= TASKS | {"all", "import"}
    if results.get("schema", 1) >= 2:  # recorded with the path, memory and first-call parts
        assert results["path"] == path
        assert results["memory"]["n"] == 10**6
        assert (results["first_call"] is not None) == (path == "numpy")
