"""The C++ benchmark's results file (``benchmarks/results-cpp.json``) and its targets.

``benchmarks/cpp/bench.cpp`` times rigidmotion's generated C++ kernels and Eigen's geometry
module on the six rotation tasks (1e6 items, -O2, best of the repeats) and measures both on
the hard cases of the Python benchmark (``benchmarks/cpp/hard_cases.tsv``). It writes the
measurements only; the targets are judged here, in the form of ``rmbench.targets``, so that
``report.py`` and the book's performance appendix judge the stored file the same way:

* speed, per task: at least as fast as Eigen at -O2, the time ratio Eigen / rigidmotion
  at least ``1 / TIE`` (a ratio within 5 % is a tie, as in the other "never slower" targets);
* accuracy, per task: on the hard cases rigidmotion's largest error at most Eigen's plus one
  unit in the last place of 1 (``ULP``; a result of unit scale cannot be closer than that);
* information: rigidmotion's largest error on the hard cases against the Python package's
  accuracy target (3e-15).
"""

from __future__ import annotations

import json
import pathlib

from rmbench.cases import ROTATION_TASKS, TASKS
from rmbench.fmt import fmt_n
from rmbench.targets import NOT_IN_FILE, TIE, _row

#: The file bench.cpp writes, in benchmarks/.
FILE = "results-cpp.json"
#: The path the targets name.
PATH = "C++"
#: One unit in the last place of 1.0 in double (2**-52): errors that differ by less are the
#: same accuracy.
ULP = 2.0**-52
#: The Python package's accuracy target, given for information.
PACKAGE_ACCURACY = 3e-15

SPEED = "at least as fast as Eigen at -O2"
ACCURACY = "accuracy on hard cases: Eigen's or better"
WITHIN = f"accuracy on hard cases: within {PACKAGE_ACCURACY:g}"


def load(folder: pathlib.Path) -> dict | None:
    """The stored results of the C++ benchmark in ``folder``; ``None`` where the file is missing."""
    file = folder / FILE
    return json.loads(file.read_text(encoding="utf-8")) if file.exists() else None


def ratio(entry: dict) -> float:
    """Eigen's time over rigidmotion's (above 1: rigidmotion is faster)."""
    return entry["eigen"]["ns_per_item"] / entry["rigidmotion"]["ns_per_item"]


def _error(hard: dict) -> float | None:
    """The largest error; ``None`` where an item was refused or not finite."""
    if hard["refused"] or hard["nonfinite_items"]:
        return None
    return hard["max_error"]


def accuracy_met(ours: float | None, eigen: float | None) -> bool:
    """rigidmotion's error no larger than Eigen's (to ``ULP``); a refused or non-finite item
    of rigidmotion misses, one of Eigen's cannot be matched."""
    if ours is None:
        return False
    return eigen is None or ours <= eigen + ULP


def targets(results: dict) -> list[dict]:
    """The targets of the C++ benchmark, from the file's own measurements."""
    out = []
    for task in ROTATION_TASKS:
        entry = results["tasks"].get(task)
        if entry is None:
            out.append(_row(PATH, task, None, NOT_IN_FILE, None, None))
            continue
        n = results["settings"]["n"]
        r = ratio(entry)
        out.append(_row(PATH, task, n, SPEED, r, r >= 1 / TIE))
        ours, eigen = _error(entry["hard"]["rigidmotion"]), _error(entry["hard"]["eigen"])
        out.append(_row(PATH, task, None, ACCURACY, ours, accuracy_met(ours, eigen)))
        out.append(_row(PATH, task, None, WITHIN, ours,
                        None if ours is None else ours <= PACKAGE_ACCURACY, info=True))
    return out


def run_lines(results: dict) -> list[str]:
    """What was measured, with what, on what and when."""
    s, c, e, m = results["settings"], results["compiler"], results["eigen"], results["machine"]
    return [f"{FILE}: run of {results['date_utc']}, {results['duration_s']:.0f} s; "
            f"N = {fmt_n(s['n'])} items per task, {s['repeats']} samples of each, "
            f"the best one timed",
            f"compiler: {c['version']}, flags {c['flags']}",
            f"Eigen {e['version']} ({e['simd']}); cpu: {m['cpu_model']}, "
            f"{m['logical_cpus']} logical cpus; load average (1 min) "
            f"{m['load_average_at_start'][0]:.2f} at the start, "
            f"{m['load_average_at_end'][0]:.2f} at the end"]


def call_lines(results: dict) -> list[str]:
    """The call of each library per task: rigidmotion's, and Eigen's below it."""
    width = max(map(len, results["tasks"])) + 2
    out = [f"{'task':<{width}s}rigidmotion's call, and Eigen's below it"]
    for task, entry in results["tasks"].items():
        out.append(f"{task:<{width}s}{entry['rigidmotion']['call']}")
        out.append(f"{'':<{width}s}{entry['eigen']['call']}")
    return out


def _err(hard: dict) -> str:
    e = _error(hard)
    if e is not None:
        return f"{e:.1e}"
    return "refused" if hard["refused"] else "non-finite"


def table_lines(results: dict) -> list[str]:
    """Per task: ns per item of rigidmotion, Eigen and the floor, the ratio Eigen /
    rigidmotion, and the largest error of each on the hard cases."""
    out = [f"{'':<26s}{'ns per item':^28s}{'':>10s}{'hard cases':^20s}".rstrip(),
           f"{'task':<26s}{'rigidmotion':>12s}{'Eigen':>8s}{'floor':>8s}{'Eigen/rm':>10s}"
           f"{'rm':>10s}{'Eigen':>10s}"]
    for task, entry in results["tasks"].items():
        hard = entry["hard"]
        out.append(f"{TASKS[task][0]:<26s}{entry['rigidmotion']['ns_per_item']:>12.2f}"
                   f"{entry['eigen']['ns_per_item']:>8.2f}{entry['floor']['ns_per_item']:>8.2f}"
                   f"{ratio(entry):>10.2f}{_err(hard['rigidmotion']):>10s}"
                   f"{_err(hard['eigen']):>10s}")
    return out


def worst_case_lines(results: dict) -> list[str]:
    """Per task, the hard case of each library's largest error."""
    out = []
    for task, entry in results["tasks"].items():
        hard = entry["hard"]
        out.append(f"{task}: rigidmotion {_err(hard['rigidmotion'])} at "
                   f"{hard['rigidmotion']['worst_case']}; Eigen {_err(hard['eigen'])} at "
                   f"{hard['eigen']['worst_case']}")
    return out


def summary_lines(results: dict) -> list[str]:
    """Two sentences from the targets: where rigidmotion is at least as fast as Eigen, and
    where it is as accurate on the hard cases, naming every task that misses."""
    rows = targets(results)
    out = []
    for what, text in ((SPEED, "at least as fast as Eigen (a ratio within 5 % a tie)"),
                       (ACCURACY, "as accurate as Eigen or better on the hard cases")):
        judged = [t for t in rows if t["target"] == what]
        met = [t for t in judged if t["met"]]
        line = f"rigidmotion is {text} on {len(met)} of {len(judged)} tasks"
        gone = [t for t in judged if not t["met"]]
        if gone:
            if what == SPEED:
                cells = [f"{t['task']} (Eigen / rigidmotion {t['value']:.2f})" for t in gone]
            else:
                cells = [f"{t['task']} ({_err(results['tasks'][t['task']]['hard']['rigidmotion'])}"
                         f" against {_err(results['tasks'][t['task']]['hard']['eigen'])})"
                         for t in gone]
            line += "; it misses " + ", ".join(cells)
        if what == ACCURACY:
            close = [t["task"] for t in judged if t["met"] and t["value"] is not None
                     and (_error(results["tasks"][t["task"]]["hard"]["eigen"]) or 0) < t["value"]]
            if close:
                line += (" (to one unit in the last place of 1: larger than Eigen's by less "
                         "than that on " + ", ".join(close) + ")")
        out.append(line + ".")
    return out
