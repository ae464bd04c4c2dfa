"""The benchmark script runs, and its correctness checks run and can fail.

No timing is asserted: times depend on the machine. What is checked is that
``benchmarks/run.py --smoke`` completes, that it verified the mapping of every task for
every installed library before timing, that its accuracy and import checks produced their
results, that a wrong mapping would be caught, and that the stored results file (read by the
book's performance appendix) is a complete full run. The C++ benchmark against Eigen
(``benchmarks/cpp``): its hard cases are the Python benchmark's, it builds and runs, its
targets can fail, and its stored file is complete.
"""

from __future__ import annotations

import json
import pathlib
import shutil
import subprocess
import sys

import numpy as np
import pytest

pytestmark = pytest.mark.slow   # left out of `make quick`

ROOT = pathlib.Path(__file__).resolve().parents[1]
SCRIPT = ROOT / "benchmarks" / "run.py"
TASKS = {"q2m", "m2q", "mul", "rv2m", "m2rv", "rotate"}  # the six rotation tasks
MOTION = {"se3_exp", "se3_log", "absolute_orientation"}  # the three of rigid motions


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


def _cases_module():
    _benchmark_modules()
    from rmbench import cases

    return cases


def _report_module():
    _benchmark_modules()
    import report

    return report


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
    measured = set(results["tasks"])
    assert TASKS <= measured <= TASKS | MOTION
    # every task a library offers, among the tasks measured (rigidmotion: all of them)
    assert seen == {(t, lib) for lib in installed for t in results["libraries"][lib]["tasks"]
                    if t in measured}
    assert {t for t, lib in seen if lib == "rigidmotion"} == measured
    tol = results["verification"]["tolerance"]
    assert all(c["max_diff_reference"] < tol and c["max_diff_rigidmotion"] < tol for c in checks)
    # every timed path was verified
    timed = {(t, r["library"], r["variant"]) for t, task in results["tasks"].items()
             for r in task["variants"]}
    assert timed == {(c["task"], c["library"], c["variant"]) for c in checks}


def test_accuracy_and_import_checks_ran(smoke):
    _, results = smoke
    ours = [a for a in results["accuracy"] if a["library"] == "rigidmotion"]
    assert {a["task"] for a in ours} == set(results["tasks"])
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

    def missed(targets):  # the rotation tasks (the summary has no task of rigid motions,
        # which the targets list as not measured: test_a_file_without_the_motion_tasks...)
        gone = tg.missed(targets)
        assert {t["task"] for t in gone if t["target"] == tg.NOT_IN_FILE} == MOTION
        return [t for t in gone if t["task"] not in MOTION]

    good = tg.speed_targets(_summary(1.5, 3.0, 1.5), sizes, "numpy")
    assert not missed(good)
    slow = tg.speed_targets(_summary(0.9, 3.0, 1.5), sizes, "numpy")
    gone = {(t["task"], t["n"], t["target"]) for t in missed(slow)}
    assert ("q2m", 10**3, "faster than scipy's default API") in gone
    assert ("all", 10**6, "no slower than the fastest peer on 4 of 6") in gone
    product = tg.speed_targets(_summary(1.5, 3.0, 0.4), sizes, "numpy")
    assert [t["target"] for t in missed(product)] == [
        "within 2x of numpy-quaternion", "no slower than the fastest peer on 4 of 6"]
    # the compiled path: the rotation-vector tasks within 5x of the floor, the others' 2x is
    # information only
    compiled = tg.speed_targets(_summary(1.5, 6.0, 1.5), sizes, "one thread")
    assert {(t["task"], t["target"]) for t in missed(compiled)} == {
        ("rv2m", "within 5x of the floor"), ("m2rv", "within 5x of the floor")}
    ahead = tg.speed_targets(_summary(0.99, 3.0, 1.5), sizes, "all cores")
    assert {t["n"] for t in missed(ahead) if t["target"] == "ahead of every peer"} == {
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
    assert len(verify.verify(ours, np.random.default_rng(0), 8)) == len(table)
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
    # the tasks of rigid motions are in the files recorded since they exist
    assert TASKS <= set(results["tasks"]) <= TASKS | MOTION
    cases = _cases_module()
    for name, task in results["tasks"].items():
        expected = {str(n) for n in cases.task_sizes(name, results["settings"]["sizes"])}
        assert set(task["floor"]["times"]) == expected, name
        for row in task["variants"]:
            assert set(row["times"]) == expected, row["call"]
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


# -- the tasks of rigid motions: SE(3) exp and log, absolute orientation ----------------------


def _motion_module():
    _benchmark_modules()
    from rmbench import motion

    return motion


def test_the_two_references_of_rigid_motions_agree():
    """longdouble (random inputs) against mpmath (hard cases), on inputs of both kinds,
    and each against a closed form evaluated independently (the motion of a pure
    translation, a rotation by pi)."""
    m = _motion_module()
    rng = np.random.default_rng(3)
    phi = rng.normal(size=(12, 3))
    angles = np.array([0.0, 1e-12, 1e-8, 1e-3, 0.3, 0.49, 0.51, 1.0, 2.0, 3.0,
                       np.pi - 1e-8, np.pi])
    phi = phi / np.linalg.norm(phi, axis=-1, keepdims=True) * angles[:, None]
    xi = np.concatenate([rng.normal(size=(12, 3)), phi], axis=-1)
    T_ld, T_mp = m.se3_exp_ld(xi), m.se3_exp_mp(xi)
    assert np.max(np.abs(T_ld - T_mp)) < 1e-18
    # a pure translation moves by rho; a rotation by pi about z is diag(-1, -1, 1), and
    # there V = I + (2 / pi^2) K + (1 / pi^2) K^2 with K^2 = pi^2 (z z^T - I), so
    # rho = (1, 0, 0) moves by (2 / pi) z x rho = (0, 2 / pi, 0)
    assert np.all(T_mp[0, :3, 3] == xi[0, :3].astype(m.LD))
    pi_z = np.array([[1.0, 0.0, 0.0, 0.0, 0.0, np.pi]])
    T = m.se3_exp_mp(pi_z)[0]
    assert np.max(np.abs(T[:3, :3] - np.diag([-1, -1, 1]))) < 1e-15
    assert abs(T[0, 3]) < 1e-15 and abs(T[1, 3] - 2 / np.pi) < 1e-15 and T[2, 3] == 0
    # the log of the rounded matrices: both references, and the exp of the log is the input
    T64 = T_ld.astype(np.float64)
    ref_ld, alt_ld = m.se3_log_reference_ld(phi, T64[:, :3, 3])
    ref_mp, alt_mp = m.se3_log_reference_mp(phi, T64[:, :3, 3])
    assert np.max(np.abs(ref_ld - ref_mp)) < 1e-17
    assert np.max(np.abs(alt_ld - alt_mp)) < 1e-17
    assert np.max(np.abs(m.se3_exp_mp(ref_mp.astype(np.float64))[:, :3, 3]
                         - T64[:, :3, 3])) < 1e-15
    # only the rotation by pi has a second twist, of the opposite axis and the same motion
    differs = np.any(alt_mp != ref_mp, axis=-1)
    assert differs.tolist() == [False] * 11 + [True]
    assert np.max(np.abs(m.se3_exp_mp(alt_mp[-1:].astype(np.float64))
                         - m.se3_exp_mp(ref_mp[-1:].astype(np.float64)))) < 1e-15
    # registration: polar factor (longdouble Newton) against the SVD (mpmath)
    R = T64[:, :3, :3]
    a, b = m.registration_problems(rng, R)
    X_ld, X_mp = m.registration_ld(a, b), m.registration_mp(a, b)
    assert np.max(np.abs(X_ld - X_mp)) < 1e-17
    # without noise the registration returns the rotation and translation of the data
    a, b = m.registration_problems(rng, R, noise=0.0)
    exact = m.registration_mp(a, b)
    assert np.max(np.abs(exact[:, :, :3] - R)) < 1e-14


def _reference_outputs(task, case_inputs):
    """Independent float64 implementations used as a stand-in for rigidmotion (the tests
    of the adapters must not depend on the package under test)."""
    m = _motion_module()
    if task == "se3_exp":
        return m.se3_exp_ld(case_inputs[0]).astype(np.float64)
    if task == "absolute_orientation":
        return m.registration_ld(*case_inputs).astype(np.float64)
    raise KeyError(task)


def _peer_tables():
    peers, _ = _benchmark_modules()
    tables = {}
    for key in ("pytransform3d", "scipy", "sophuspy", "spatialmath"):
        try:
            table = peers.BUILDERS[key]()
        except ImportError:
            continue
        tables[key] = table[0] if isinstance(table, tuple) else table
    return tables


@pytest.mark.parametrize("task", sorted(MOTION))
def test_every_motion_adapter_agrees_with_the_reference(task):
    """Each peer's (and rigidmotion's) adapter on random inputs, against the reference; the
    peers' se3 adapters on the hard cases too (away from 1e-8 rad and pi, where a library's
    own accuracy, not the mapping, decides)."""
    peers, verify = _benchmark_modules()
    cases = _cases_module()
    from rmbench.accuracy import errors

    case = cases.make_case(task, np.random.default_rng(4), 64, conditioned=True)
    rows = [(key, row) for key, table in _peer_tables().items() for row in table.get(task, [])]
    rm_rows = peers.BUILDERS["rigidmotion"]().get(task, [])
    rows += [("rigidmotion", row) for row in rm_rows]
    expected_peers = {"se3_exp": {"pytransform3d"}, "se3_log": {"pytransform3d"},
                      "absolute_orientation": {"scipy"}}[task]
    assert expected_peers <= {key for key, _ in rows}
    for key, row in rows:
        out = np.asarray(row[2](*case.inputs), dtype=np.float64)
        assert out.shape == case.reference.shape, (key, row[0])
        err = errors(task, out, case.reference, alternative=case.alternative)
        assert float(np.max(err)) < 1e-12, (key, row[0], float(np.max(err)))


def test_a_wrong_twist_order_or_direction_is_caught():
    """verify() stops a run whose peer returns [phi, rho] for [rho, phi], or the registration
    of b onto a for that of a onto b."""
    peers, verify = _benchmark_modules()
    good = {t: peers.Variant("rigidmotion", "default", "reference",
                             lambda *x, t=t: _reference_outputs(t, x))
            for t in ("se3_exp", "absolute_orientation")}
    variants = {t: [v] for t, v in good.items()}
    assert len(verify.verify(variants, np.random.default_rng(0), 8)) == 2

    def swapped(xi):
        return _reference_outputs("se3_exp", (np.concatenate([xi[:, 3:], xi[:, :3]], -1),))

    def backwards(a, b):
        return _reference_outputs("absolute_orientation", (b, a))

    for task, fn in (("se3_exp", swapped), ("absolute_orientation", backwards)):
        bad = {task: [good[task], peers.Variant("peer", "default", "wrong", fn)]}
        with pytest.raises(AssertionError, match="disagrees"):
            verify.verify(bad, np.random.default_rng(0), 8)


def test_sophus_is_timed_in_its_own_interpreter():
    peers, _ = _benchmark_modules()
    if not peers.sophus_python().is_file():
        pytest.skip("no sophuspy interpreter (.venv-sophus)")
    table, extra = peers.BUILDERS["sophuspy"]()
    assert extra["version"] and "numpy 1." in extra["interpreter"]
    name, call, fn, loop, timer = table["se3_exp"][0]
    xi = np.random.default_rng(5).normal(size=(3, 6))
    median, number, samples = timer((xi,), 3, 0.0)
    assert median > 0 and number >= 1 and len(samples) == 3
    assert loop == "loop" and np.asarray(fn(xi)).shape == (3, 4, 4)


def _motion_summary(ours_vs_peers):
    """A made-up summary of the tasks of rigid motions: rigidmotion ``ours_vs_peers``
    times faster than every peer's default and fastest path at every N."""
    out = {}
    for task in MOTION:
        out[task] = {}
        for n in (1, 10**3, 10**5, 10**6):
            if task == "absolute_orientation" and n > 10**5:
                continue
            peer = {"speedup_vs_default": ours_vs_peers, "speedup_vs_fastest": ours_vs_peers}
            out[task][str(n)] = {"rigidmotion_s": 1.0, "rigidmotion_over_floor": 3.0,
                                 "peers": {"scipy" if task == "absolute_orientation"
                                           else "pytransform3d": peer},
                                 "fastest_peer": {"speedup": ours_vs_peers}}
    return out


def test_the_motion_targets_can_fail():
    tg = _targets_module()
    sizes = (1, 10**3, 10**5, 10**6)
    for path in ("numpy", "one thread"):
        fine = [t for task in MOTION
                for t in tg.motion_speed_targets(_motion_summary(1.5), sizes, path, task)]
        assert fine and not tg.missed(fine)
        slow = [t for task in MOTION
                for t in tg.motion_speed_targets(_motion_summary(0.9), sizes, path, task)]
        gone = {(t["task"], t["n"]) for t in tg.missed(slow)}
        if path == "numpy":
            assert ("se3_exp", 10**6) in gone and ("absolute_orientation", 10**5) in gone
            assert ("se3_log", 10**3) in gone
        else:  # judged at the largest N: 1e6, absolute orientation 1e5
            assert {n for task, n in gone if task != "absolute_orientation"} == {10**6}
            assert ("absolute_orientation", 10**5) in gone
        assert ("absolute_orientation", 1) in gone  # one problem against scipy
    row = {"n": 100, "max_error": 1e-15}
    accuracy = [{"task": t, "library": "rigidmotion", "random": row,
                 "hard": dict(row, max_error=5e-15 if t == "se3_log" else 1e-15)}
                for t in MOTION]
    gone = tg.missed(tg.motion_accuracy_targets(accuracy, "numpy"))
    assert [(t["task"], t["target"]) for t in gone] == [
        ("se3_log", "hard cases: accuracy within 4e-15")]


def test_a_file_without_the_motion_tasks_says_not_measured(smoke):
    """The report and the appendix read files recorded before the tasks existed: every
    target of the missing tasks is 'not measured in this file', never an error."""
    report = _report_module()
    tg = _targets_module()
    _, results = smoke
    old = json.loads(json.dumps(results))
    for task in MOTION:
        old["tasks"].pop(task, None)
    old["accuracy"] = [a for a in old["accuracy"] if a["task"] not in MOTION]
    old["targets"] = [t for t in old["targets"] if t["task"] not in MOTION]
    targets = report.evaluate(old)
    for task in MOTION:
        rows = [t for t in targets if t["task"] == task]
        assert rows and all(t["met"] is None and t["value"] is None for t in rows), rows
        assert any(t["target"] == tg.NOT_IN_FILE for t in rows)
    lines = report.missed_lines(targets, "numpy path")
    for task in MOTION:
        assert f"not measured: numpy path, {task} (not in this file)" in lines
    assert len(report.missing_task_lines(old)) == len(MOTION)
    assert report.missing_task_lines(results) == []
    assert report.plot_times(old, group=tuple(sorted(MOTION))) is None
    for name in old["tasks"]:  # the tables of the tasks it has still work
        assert report.time_table(old, name) and report.accuracy_table(old, name)
    # the file with them: their targets are judged
    judged = [t for t in report.evaluate(results) if t["task"] in MOTION]
    assert any(t["met"] is not None for t in judged)


def test_the_tasks_option_runs_a_subset(tmp_path):
    out = tmp_path / "subset.json"
    proc = subprocess.run([sys.executable, str(SCRIPT), "--smoke", "--no-first-call",
                           "--tasks", "absolute_orientation", "--output", str(out)],
                          capture_output=True, text=True, timeout=900, cwd=ROOT)
    assert proc.returncode == 0, proc.stdout[-3000:] + proc.stderr
    results = json.loads(out.read_text(encoding="utf-8"))
    assert list(results["tasks"]) == ["absolute_orientation"]
    assert results["tasks_selected"] == ["absolute_orientation"]
    assert {c["task"] for c in results["verification"]["checks"]} == {"absolute_orientation"}
    assert {(r["library"], r["variant"]) for r in results["tasks"]["absolute_orientation"]
            ["variants"]} >= {("rigidmotion", "default"), ("scipy", "default")}
    assert results["memory"]["rows"] == [] and set(results["overhead_n1"]) == {"backend"}
    tg = _targets_module()
    skipped = {t["task"] for t in results["targets"] if t["target"] == tg.NOT_IN_FILE}
    assert skipped == TASKS | {"se3_exp", "se3_log"}


# -- the C++ benchmark (benchmarks/cpp): rigidmotion's C++ kernels against Eigen ---------------

CPP_BENCH = ROOT / "benchmarks" / "cpp"


def _cpp_module():
    _benchmark_modules()
    from rmbench import cpp

    return cpp


def _hard_case_counts() -> dict:
    """Items per task in benchmarks/cpp/hard_cases.tsv (its 'task <name> <items> ...' lines)."""
    lines = (CPP_BENCH / "hard_cases.tsv").read_text(encoding="utf-8").splitlines()
    return {f[1]: int(f[2]) for f in (line.split() for line in lines if line.startswith("task "))}


def test_the_cpp_hard_cases_are_those_of_the_python_benchmark():
    """hard_cases.tsv is what hard_cases.py writes from rmbench.cases now (a drift check)."""
    proc = subprocess.run([sys.executable, str(CPP_BENCH / "hard_cases.py"), "--check"],
                          capture_output=True, text=True, timeout=300, cwd=ROOT)
    assert proc.returncode == 0, proc.stdout + proc.stderr
    cases = _cases_module()
    counts = _hard_case_counts()
    assert list(counts) == list(cases.ROTATION_TASKS)
    for task, n in counts.items():
        assert n == len(cases.make_hard_case(task).labels), task


def _cpp_results(ratio=1.0, ours=1e-16, eigen=1e-16, refused=0, eigen_nonfinite=0):
    def hard(error, refused=0, nonfinite=0):
        return {"n": 3, "max_error": error, "worst_case": "a case", "refused": refused,
                "nonfinite_items": nonfinite}

    entry = {"rigidmotion": {"ns_per_item": 10.0, "call": "ours"},
             "eigen": {"ns_per_item": 10.0 * ratio, "call": "Eigen's"},
             "floor": {"ns_per_item": 5.0},
             "hard": {"rigidmotion": hard(ours, refused=refused),
                      "eigen": hard(eigen, nonfinite=eigen_nonfinite)}}
    return {"settings": {"n": 10**6}, "tasks": {t: entry for t in _cases_module().ROTATION_TASKS}}


def test_the_cpp_targets_can_fail():
    cpp = _cpp_module()
    tg = _targets_module()

    def gone(results):
        return {(t["task"], t["target"]) for t in tg.missed(cpp.targets(results))}

    assert gone(_cpp_results()) == set()
    assert gone(_cpp_results(ratio=0.97)) == set()  # within 5 %: a tie
    assert gone(_cpp_results(ratio=0.9)) == {(t, cpp.SPEED) for t in TASKS}
    assert gone(_cpp_results(ours=2.2e-16, eigen=1.1e-16)) == set()  # within one ulp of 1
    assert gone(_cpp_results(ours=4.4e-16, eigen=1.1e-16)) == {(t, cpp.ACCURACY) for t in TASKS}
    assert gone(_cpp_results(refused=1)) == {(t, cpp.ACCURACY) for t in TASKS}
    assert gone(_cpp_results(ours=1e-15, eigen=None, eigen_nonfinite=1)) == set()
    info = [t for t in cpp.targets(_cpp_results(ours=4e-15)) if t["target"] == cpp.WITHIN]
    assert len(info) == len(TASKS) and all(t["info"] and t["met"] is False for t in info)
    lines = cpp.summary_lines(_cpp_results(ratio=0.9))
    assert lines[0].startswith("rigidmotion is at least as fast as Eigen")
    assert "misses q2m" in lines[0]
    missing = _cpp_results()
    del missing["tasks"]["rv2m"]
    assert ("rv2m", tg.NOT_IN_FILE) in gone(missing)


def test_stored_cpp_results_are_a_complete_run():
    cpp = _cpp_module()
    results = cpp.load(ROOT / "benchmarks")
    if results is None:
        pytest.skip(f"{cpp.FILE} not recorded yet (make bench-cpp writes it)")
    settings = results["settings"]
    assert settings["n"] == 10**6
    assert list(results["tasks"]) == list(_cases_module().ROTATION_TASKS)
    flags = results["compiler"]["flags"].split()
    assert "-O2" in flags and not any(f.startswith(("-march", "-O3")) for f in flags)
    for key in ("cpu_model", "logical_cpus", "load_average_at_start"):
        assert key in results["machine"]
    counts = _hard_case_counts()
    for task, entry in results["tasks"].items():
        for lib in ("rigidmotion", "eigen", "floor"):
            samples = entry[lib]["samples_ns_per_item"]
            assert len(samples) == settings["repeats"], (task, lib)
            assert entry[lib]["ns_per_item"] == min(samples) > 0, (task, lib)
        for lib in ("rigidmotion", "eigen"):
            assert entry["hard"][lib]["n"] == counts[task], (task, lib)
        assert entry["rigidmotion"]["refused"] == 0, task
        assert entry["max_difference"] <= settings["agreement_tolerance"], task
        assert entry["eigen_over_rigidmotion"] == pytest.approx(cpp.ratio(entry), rel=1e-4)
    judged = {(t["task"], t["target"]) for t in cpp.targets(results) if not t["info"]}
    assert judged == {(t, what) for t in TASKS for what in (cpp.SPEED, cpp.ACCURACY)}
    assert all(len(line) <= 89 for line in cpp.table_lines(results))


def test_the_cpp_benchmark_builds_and_runs(tmp_path):
    """bench.cpp compiles with -Wall -Wextra -Werror -O2 and writes a complete file on a
    small N; rigidmotion's kernels are refused on no hard case and within 3e-15 on each."""
    missing = [tool for tool in ("cmake", "c++") if shutil.which(tool) is None]
    assert not missing, f"{', '.join(missing)} not found: `make cpp-deps` installs them"
    build = tmp_path / "build"
    for command in (["cmake", "-S", str(CPP_BENCH), "-B", str(build)],
                    ["cmake", "--build", str(build)]):
        proc = subprocess.run(command, capture_output=True, text=True, timeout=600, cwd=tmp_path)
        assert proc.returncode == 0, proc.stdout[-3000:] + proc.stderr[-3000:]
    out = tmp_path / "results-cpp.json"
    proc = subprocess.run([str(build / "bench"), "--cases", str(CPP_BENCH / "hard_cases.tsv"),
                           "--output", str(out), "--n", "2000", "--repeats", "3"],
                          capture_output=True, text=True, timeout=300, cwd=tmp_path)
    assert proc.returncode == 0, proc.stdout + proc.stderr
    results = json.loads(out.read_text(encoding="utf-8"))
    assert results["settings"] == {"n": 2000, "repeats": 3, "seed": 20260101,
                                   "time": "best of the repeats", "agreement_tolerance": 1e-12}
    assert "-Werror" in results["compiler"]["flags"].split()
    counts = _hard_case_counts()
    for task, entry in results["tasks"].items():
        ours = entry["hard"]["rigidmotion"]
        assert ours["n"] == counts[task] and ours["refused"] == ours["nonfinite_items"] == 0
        assert ours["max_error"] <= 3e-15, (task, ours)
        assert entry["hard"]["eigen"]["n"] == counts[task]
    cpp = _cpp_module()
    assert len(cpp.targets(results)) == 3 * len(TASKS)


def test_the_report_prints_the_cpp_targets():
    proc = subprocess.run([sys.executable, str(ROOT / "benchmarks" / "report.py")],
                          capture_output=True, text=True, timeout=300, cwd=ROOT)
    assert proc.returncode == 0, proc.stdout[-3000:] + proc.stderr
    cpp = _cpp_module()
    if cpp.load(ROOT / "benchmarks") is None:
        assert f"not measured: C++ against Eigen ({cpp.FILE} missing)" in proc.stdout
    else:
        assert f"== C++ against Eigen ({cpp.FILE}) ==" in proc.stdout
        assert proc.stdout.count(cpp.SPEED) >= len(TASKS)
