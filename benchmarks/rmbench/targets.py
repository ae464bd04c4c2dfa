"""The summary of a run (each library's fastest path against rigidmotion's) and the targets.

Every target is a ratio of times measured in the same run (rigidmotion against a peer, or
against the floor), or an error, an import or first-call cost, or a peak of memory over an
output's size. A target is a dict::

    {"path": ..., "task": ..., "n": ..., "target": text, "value": number, "met": bool or None,
     "info": bool}

``met`` is ``None`` where the run could not measure it (a peer not installed, a part not run);
``info`` marks a row given for information, which no target depends on. The targets depend
on the path the run measured (:func:`path_of`): the numpy path, the compiled path on one
thread, or the compiled path on all cores.
"""

from __future__ import annotations

from rmbench.accuracy import max_error
from rmbench.cases import MOTION_TASKS, ROTATION_TASKS, TASKS

#: The three paths a run can measure, as :func:`path_of` names them.
PATHS = {"numpy": "numpy path", "one thread": "compiled, one thread",
         "all cores": "compiled, all cores"}

#: "Never slower" comparisons of two rigidmotion paths: a ratio within this is a tie.
TIE = 1.05

#: At N = 1e6 the compiled path's rotation-vector tasks must be within this multiple of the
#: floor (on one thread, and on all cores); the others' multiples are information.
COMPILED_FLOOR_TARGETS = {"rv2m": 5.0, "m2rv": 5.0}
COMPILED_FLOOR_INFO = {"q2m": 2.0, "m2q": 2.0, "mul": 2.0, "rotate": 2.0}

#: The tasks of rigid motions: at the largest N measured, their multiple of the floor is
#: information (against this multiple); their accuracy target is on the hard cases.
MOTION_FLOOR_INFO = {"se3_exp": 5.0, "se3_log": 5.0, "absolute_orientation": 5.0}
MOTION_ACCURACY = 4e-15

#: The text of a target row for a task a results file lacks (recorded before the task existed,
#: or a run of other tasks only).
NOT_IN_FILE = "not measured in this file"

#: The first call, warm cache: at most this much above the numpy path (seconds).
FIRST_CALL_BUDGET_S = 0.5
#: Peak memory of a call: at most this multiple of its output, plus one chunk.
MEMORY_FACTOR = 1.2
#: ``import rigidmotion`` may cost this much more than ``import numpy`` (subprocess medians).
IMPORT_BUDGET_S = 0.040


def path_of(backend, threads):
    """The path a run measures: its backend and numba's thread count."""
    if backend != "numba":
        return "numpy"
    return "one thread" if threads == 1 else "all cores"


def fastest(rows, library, n):
    best = None
    for r in rows:
        if r["library"] == library and str(n) in r["times"]:
            if best is None or r["times"][str(n)] < best["times"][str(n)]:
                best = r
    return best


def _row(path, task, n, target, value, met, info=False):
    return {"path": path, "task": task, "n": n, "target": target, "value": value,
            "met": None if met is None else bool(met), "info": info}


def summarise(timings, sizes):
    """Per task and N: rigidmotion's default call against the floor and every peer."""
    out = {}
    for task, res in timings.items():
        rows = res["variants"]
        libs = list(dict.fromkeys(r["library"] for r in rows))
        ours = next(r for r in rows if r["library"] == "rigidmotion" and r["default"])
        one = next((r for r in rows if r["library"] == "rigidmotion"
                    and r["variant"] == "one thread"), None)
        per_n = {}
        for n in sizes:
            key = str(n)
            if key not in ours["times"]:  # above the task's largest N (rmbench.motion.MAX_N)
                continue
            t_rm = ours["times"][key]
            entry = {"rigidmotion_s": t_rm, "floor_s": res["floor"]["times"][key],
                     "rigidmotion_over_floor": t_rm / res["floor"]["times"][key],
                     "peers": {}}
            if one is not None:
                entry["rigidmotion_one_thread_s"] = one["times"][key]
            best_peer = None
            for lib in libs:
                if lib == "rigidmotion":
                    continue
                f = fastest(rows, lib, n)
                d = next(r for r in rows if r["library"] == lib and r["default"])
                entry["peers"][lib] = {
                    "fastest_variant": f["variant"], "fastest_s": f["times"][key],
                    "default_s": d["times"][key],
                    "speedup_vs_fastest": f["times"][key] / t_rm,
                    "speedup_vs_default": d["times"][key] / t_rm,
                    "extrapolated": key in f["extrapolated"]}
                if best_peer is None or f["times"][key] < best_peer[1]:
                    best_peer = (lib, f["times"][key], f["variant"])
            if best_peer:
                entry["fastest_peer"] = {"library": best_peer[0], "variant": best_peer[2],
                                         "seconds": best_peer[1],
                                         "speedup": best_peer[1] / t_rm}
            per_n[key] = entry
        out[task] = per_n
    return out


def speed_targets(summary, sizes, path):
    """The speed targets of ``path`` from a run's summary (every ratio from the same run)."""
    targets = []
    have = [n for n in (10**3, 10**5, 10**6) if n in sizes]
    big = 10**6 if 10**6 in sizes else None
    for task in ROTATION_TASKS:
        if task not in summary:
            targets.append(_row(path, task, None, NOT_IN_FILE, None, None))
            continue
        per_n = summary[task]
        if path == "numpy":
            for n in have:
                s = per_n[str(n)]["peers"].get("scipy", {}).get("speedup_vs_default")
                targets.append(_row(path, task, n, "faster than scipy's default API",
                                    s, None if s is None else s > 1.0))
            if big:
                best = per_n[str(big)].get("fastest_peer")
                s = best["speedup"] if best else None
                targets.append(_row(path, task, big, "no slower than the fastest peer", s,
                                    None if s is None else s >= 1.0, info=True))
                if task == "mul":
                    nq = per_n[str(big)]["peers"].get("numpy-quaternion")
                    s = nq["speedup_vs_fastest"] if nq else None
                    targets.append(_row(path, task, big, "within 2x of numpy-quaternion", s,
                                        None if s is None else s >= 0.5))
        else:
            for n in (k for k in have if k >= 10**5):
                best = per_n[str(n)].get("fastest_peer")
                s = best["speedup"] if best else None
                targets.append(_row(path, task, n, "ahead of every peer", s,
                                    None if s is None else s > 1.0))
            if big:
                r = per_n[str(big)]["rigidmotion_over_floor"]
                if task in COMPILED_FLOOR_TARGETS:
                    limit = COMPILED_FLOOR_TARGETS[task]
                    targets.append(_row(path, task, big, f"within {limit:g}x of the floor",
                                        r, r <= limit))
                else:
                    limit = COMPILED_FLOOR_INFO[task]
                    targets.append(_row(path, task, big, f"within {limit:g}x of the floor",
                                        r, r <= limit, info=True))
            if path == "all cores":
                for n in sizes:
                    one = per_n[str(n)].get("rigidmotion_one_thread_s")
                    if one is not None:
                        s = one / per_n[str(n)]["rigidmotion_s"]
                        # information: the one-thread call pays numba.set_num_threads
                        # twice, which flatters the threads at small N; the target is
                        # threads_targets, from the one-thread run's file
                        targets.append(_row(path, task, n,
                                            "never slower than one thread (same run)",
                                            s, s >= 1 / TIE, info=True))
        one = per_n.get("1")
        if one is not None and "scipy" in one["peers"]:
            s = one["peers"]["scipy"]["speedup_vs_default"]
            targets.append(_row(path, task, 1, "one rotation: no slower than scipy", s, s >= 1.0))
    if path == "numpy" and big:
        rows = [t for t in targets if t["info"] and t["n"] == big
                and t["target"] == "no slower than the fastest peer"]
        count = sum(bool(t["met"]) for t in rows)
        targets.append(_row(path, "all", big, "no slower than the fastest peer on 4 of 6",
                            count, count >= 4 if len(rows) == len(ROTATION_TASKS) else None))
    for task in MOTION_TASKS:
        targets.extend(motion_speed_targets(summary, sizes, path, task))
    return targets


def motion_speed_targets(summary, sizes, path, task):
    """The speed targets of a task of rigid motions (issue 15). Numpy path: faster than every
    peer's default path at N = 1e3 and up; compiled paths: ahead of every peer (its fastest
    path) at the task's largest N from 1e5 up (1e6; absolute orientation: 1e5, its largest),
    the multiple of the floor there as information; every path: one problem no slower than
    scipy where scipy has the task."""
    if task not in summary:
        return [_row(path, task, None, NOT_IN_FILE, None, None)]
    per_n = summary[task]
    measured = [n for n in sizes if str(n) in per_n]
    out = []
    if not any(per_n[str(n)]["peers"] for n in measured):
        out.append(_row(path, task, None, "no peer measured", None, None))
    if path == "numpy":
        for n in (k for k in measured if k >= 10**3):
            peers = per_n[str(n)]["peers"]
            s = min((p["speedup_vs_default"] for p in peers.values()), default=None)
            out.append(_row(path, task, n, "faster than every peer's default path", s,
                            None if s is None else s > 1.0))
    else:
        top = max((k for k in measured if k >= 10**5), default=None)
        if top is not None:
            best = per_n[str(top)].get("fastest_peer")
            s = best["speedup"] if best else None
            out.append(_row(path, task, top, "ahead of every peer", s,
                            None if s is None else s > 1.0))
    top = max(measured, default=None)
    if top is not None and top >= 10**5:
        r = per_n[str(top)]["rigidmotion_over_floor"]
        limit = MOTION_FLOOR_INFO[task]
        out.append(_row(path, task, top, f"within {limit:g}x of the floor", r, r <= limit,
                        info=True))
    one = per_n.get("1")
    if one is not None and "scipy" in one["peers"]:
        s = one["peers"]["scipy"]["speedup_vs_default"]
        out.append(_row(path, task, 1, "one problem: no slower than scipy", s, s >= 1.0))
    return out


def accuracy_target(accuracy, path):
    """The six rotation tasks: rigidmotion's errors within 3e-15 (random and hard cases)."""
    worst = max((max(max_error(a["random"]), max_error(a["hard"]))
                 for a in accuracy if a["library"] == "rigidmotion"
                 and a["task"] in ROTATION_TASKS), default=None)
    return _row(path, "all", None, "accuracy within 3e-15", worst,
                None if worst is None else worst <= 3e-15)


def motion_accuracy_targets(accuracy, path):
    """The tasks of rigid motions: rigidmotion's error on the hard cases (angles 0, 1e-12,
    1e-8, pi - 1e-8, pi) within MOTION_ACCURACY, per task; on the random inputs, information."""
    out = []
    limit = f"{MOTION_ACCURACY:g}"
    for task in MOTION_TASKS:
        rows = [a for a in accuracy if a["library"] == "rigidmotion" and a["task"] == task]
        if not rows:
            out.append(_row(path, task, None, f"accuracy, {NOT_IN_FILE}", None, None))
            continue
        hard, rand = max_error(rows[0]["hard"]), max_error(rows[0]["random"])
        out.append(_row(path, task, None, f"hard cases: accuracy within {limit}", hard,
                        hard <= MOTION_ACCURACY))
        out.append(_row(path, task, None, f"random inputs: accuracy within {limit}", rand,
                        rand <= MOTION_ACCURACY, info=True))
    return out


def import_target(imports, path):
    """The import target: within IMPORT_BUDGET_S of numpy, and no forbidden module."""
    extra = imports["rigidmotion_minus_numpy_s"]
    return _row(path, "import", None,
                f"within {IMPORT_BUDGET_S * 1e3:.0f} ms of numpy, no forbidden module", extra,
                extra <= IMPORT_BUDGET_S and not imports["forbidden_imported"])


def first_call_targets(first_call, path):
    """Warm cache: the default mode within FIRST_CALL_BUDGET_S of the numpy path, for every
    batch measured; a small batch (one item, and the largest below ``COMPILE_MIN``) never
    imports numba; the cold cache's extra cost as information."""
    from rmbench.firstcall import find

    if find(first_call, "default", "small") is None:  # numba not installed
        return [_row(path, "first call", None, "default mode (numba not installed)",
                     None, None)]
    out = []
    for batch in ("small", "below"):
        row = find(first_call, "default", batch)
        if row is not None:
            imported = int(row["cold"]["numba_imported"]) + int(row["warm_numba_imported"])
            out.append(_row(path, "first call", row["n"],
                            "a small batch never imports numba", imported, imported == 0))
    for batch in ("small", "below", "compiled"):
        ours, base = find(first_call, "default", batch), find(first_call, "numpy", batch)
        if ours is None or base is None:
            continue
        extra = ours["warm"]["total_s"] - base["warm"]["total_s"]
        out.append(_row(path, "first call", ours["n"],
                        f"warm cache: within {FIRST_CALL_BUDGET_S:g} s of the numpy path",
                        extra, extra <= FIRST_CALL_BUDGET_S))
        extra = ours["cold"]["total_s"] - base["cold"]["total_s"]
        out.append(_row(path, "first call", ours["n"], "cold cache: above the numpy path",
                        extra, None, info=True))
    return out


def memory_targets(memory, path):
    """Each call's peak traced memory within MEMORY_FACTOR x its output plus one chunk."""
    return [_row(path, "memory", r["items"],
                 f"{r['case']}: peak <= {MEMORY_FACTOR:g}x output + one chunk",
                 r["peak_over_output"], r["peak_bytes"] <= r["allowance_bytes"])
            for r in memory["rows"]]


def threads_targets(one, allc):
    """All cores never slower than one thread, from two results files (the one-thread run and
    the all-core run): per task and N, the one-thread file's time over the all-core file's.

    Below the package's parallel threshold (``parallel_threshold`` of the all-core file) both
    runs execute the same serial loop: their ratio is the variation from one run to the
    next, not a cost of threads, and is given for information."""
    out = []
    sizes = [n for n in one["settings"]["sizes"] if n in allc["settings"]["sizes"]]
    threshold = allc.get("parallel_threshold", 0)
    for task in (t for t in TASKS if t in one["summary"] and t in allc["summary"]):
        for n in sizes:
            if str(n) not in one["summary"][task] or str(n) not in allc["summary"][task]:
                continue
            t1 = one["summary"][task][str(n)]["rigidmotion_s"]
            ta = allc["summary"][task][str(n)]["rigidmotion_s"]
            if n < threshold:
                out.append(_row("all cores", task, n,
                                "same serial loop in both runs (run-to-run variation)",
                                t1 / ta, None, info=True))
                continue
            out.append(_row("all cores", task, n, "never slower than one thread (two runs)",
                            t1 / ta, t1 / ta >= 1 / TIE))
    return out


def missed(targets):
    """The targets not met, or not measured (information rows left out)."""
    return [t for t in targets if not t["info"] and not t["met"]]
