"""Tables and figures of the benchmark's results files, and the targets of all three runs.

Used by the book's performance appendix (book/performance.ipynb), which only reads the files:
nothing here times anything, so the appendix's outputs depend on the stored files alone.
The notebook puts ``benchmarks/`` on ``sys.path`` and imports this module as ``report``.

The targets are evaluated here from each file's own measurements (:func:`evaluate`, with the
definitions of ``rmbench/targets.py``), so a file recorded before a target existed is judged
by what it holds, and a part it lacks is named as missing. The one target that needs two
files, "all cores never slower than one thread" across the one-thread and the all-core runs,
is :func:`threads_lines`. The C++ benchmark against Eigen (``results-cpp.json``, written by
``benchmarks/cpp/bench.cpp``) is judged by ``rmbench/cpp.py`` (:func:`cpp_lines`). Run as a
script (the last step of ``make bench``), it prints the targets of every results file and
every missed one::

    python benchmarks/report.py
"""

from __future__ import annotations

import json
import math
import pathlib

from rmbench import cpp as cppbench  # the C++ benchmark against Eigen (results-cpp.json)
from rmbench import targets as tg
from rmbench.cases import MOTION_TASKS, ROTATION_TASKS, TASKS
from rmbench.fmt import fmt_bytes, fmt_n, fmt_time  # the one formatting, shared with run.py

LIBRARY_ORDER = ("rigidmotion", "scipy", "numpy-quaternion", "quaternionic", "pytransform3d",
                 "transforms3d", "sophuspy", "spatialmath")
COLORS = {"rigidmotion": "tab:red", "scipy": "tab:blue", "numpy-quaternion": "tab:green",
          "quaternionic": "tab:purple", "pytransform3d": "tab:orange",
          "transforms3d": "tab:brown", "sophuspy": "tab:olive", "spatialmath": "tab:cyan",
          "floor": "black"}
SHORT = {"default": "default"}
#: Task names as the target listings write them (ten characters at most).
TASK_SHORT = {"absolute_orientation": "abs_orient"}


def find_results(start: pathlib.Path | None = None) -> pathlib.Path:
    """benchmarks/results.json of the repository that contains ``start`` (default: cwd)."""
    start = (start or pathlib.Path.cwd()).resolve()
    for folder in (start, *start.parents):
        path = folder / "benchmarks" / "results.json"
        if path.exists():
            return path
    raise FileNotFoundError("benchmarks/results.json not found above " + start.name)


def load(path: pathlib.Path | None = None) -> dict:
    return json.loads((path or find_results()).read_text(encoding="utf-8"))


#: The results file of each path, in benchmarks/ (``make bench`` writes all three).
RESULTS_FILES = {"numpy": "results.json", "one thread": "results-numba-1thread.json",
                 "all cores": "results-numba.json"}


def load_all(folder: pathlib.Path) -> dict:
    """Each path's results (``None`` where its file is missing), from ``folder``."""
    out = {}
    for path, name in RESULTS_FILES.items():
        file = folder / name
        out[path] = load(file) if file.exists() else None
    return out


#: How the listings name the C++ benchmark and its file.
CPP_NAME = "C++ against Eigen"


def load_cpp(folder: pathlib.Path) -> dict | None:
    """The C++ benchmark's results (``results-cpp.json``) in ``folder``; ``None`` if missing."""
    return cppbench.load(folder)


def cpp_lines(results: dict) -> list[str]:
    """The C++ run, its table (ns per item, Eigen / rigidmotion, hard-case errors) and its
    targets, one per line (met / MISSED)."""
    return [*cppbench.run_lines(results), *cppbench.table_lines(results),
            *target_rows(cppbench.targets(results))]


def cpp_missed_lines(results: dict | None) -> list[str]:
    """Every target of the C++ file missed or not measured; none: an empty list."""
    if results is None:
        return [f"not measured: {CPP_NAME} ({cppbench.FILE} missing)"]
    return [line for line in missed_lines(cppbench.targets(results), CPP_NAME)
            if not line.endswith("every target met")]


def per_item_ns(results: dict | None, task: str, n: int = 10**6) -> float | None:
    """rigidmotion's time per item (ns) of a Python results file at N; ``None`` if absent."""
    entry = (results or {}).get("summary", {}).get(task, {}).get(str(n))
    return None if entry is None else entry["rigidmotion_s"] / n * 1e9


def cpp_beside_python_lines(cpp: dict, runs: dict) -> list[str]:
    """Per task, ns per item at N = 1e6: the C++ kernels and Eigen (preallocated outputs),
    beside rigidmotion's Python paths (one call on the batch, its output allocated)."""
    n = cpp["settings"]["n"]
    heads = ["C++", "Eigen", *(p if p != "one thread" else "1 thread" for p in runs)]
    out = [f"{'ns per item, N = ' + fmt_n(n):<26s}" + "".join(f"{h:>11s}" for h in heads)]
    for task, entry in cpp["tasks"].items():
        cells = [entry["rigidmotion"]["ns_per_item"], entry["eigen"]["ns_per_item"],
                 *(per_item_ns(run, task, n) for run in runs.values())]
        out.append(f"{TASKS[task][0]:<26s}" + "".join(
            f"{'-' if c is None else format(c, '.1f'):>11s}" for c in cells))
    return out


def path_of(results: dict) -> str:
    """The path a file measured; a file from before ``path`` was recorded: its backend, and
    on numba whether it timed a separate one-thread call (it then ran on several threads)."""
    if "path" in results:
        return results["path"]
    if results["rigidmotion_backend"] != "numba":
        return "numpy"
    rows = results["tasks"]["q2m"]["variants"]
    return ("all cores" if any(r["library"] == "rigidmotion" and r["variant"] == "one thread"
                               for r in rows) else "one thread")


def evaluate(results: dict) -> list[dict]:
    """The targets of a file's path, from its own measurements; the parts it lacks (the
    memory or first-call part of a file recorded before them) as targets not measured."""
    path = path_of(results)
    summary = tg.summarise(results["tasks"], sizes(results))
    out = tg.speed_targets(summary, sizes(results), path)
    out.append(tg.accuracy_target(results["accuracy"], path))
    out.extend(tg.motion_accuracy_targets(results["accuracy"], path))
    out.append(tg.import_target(results["imports"], path))
    if results.get("first_call"):
        out.extend(tg.first_call_targets(results["first_call"], path))
    elif path == "numpy":
        out.append(tg._row(path, "first call", None, "first-call part (not in this file)",
                           None, None))
    if results.get("memory"):
        out.extend(tg.memory_targets(results["memory"], path))
    else:
        out.append(tg._row(path, "memory", None, "memory part (not in this file)", None,
                           None))
    if 10**6 not in sizes(results):
        out.append(tg._row(path, "all", None, f"the N = 1e6 targets ({results['mode']} run)",
                           None, None))
    return out


def verdict(t: dict) -> str:
    if t["info"]:
        return "info" if t["met"] is None else "(met)" if t["met"] else "(not met)"
    return "not measured" if t["met"] is None else "met" if t["met"] else "MISSED"


def _value(t: dict) -> str:
    v = t["value"]
    if v is None:
        return "-"
    if isinstance(v, int) or t["task"] in ("import", "first call") or "accuracy" in t["target"]:
        return f"{v:.3g}" if not isinstance(v, int) else str(v)
    return f"{v:.2f}"


def target_rows(targets: list[dict]) -> list[str]:
    """One line per target: what, N, the value and met / MISSED (information in brackets)."""
    out = []
    for t in targets:
        where = f"N={fmt_n(t['n'])}" if t["n"] is not None else ""
        task = TASK_SHORT.get(t["task"], t["task"])
        out.append(f"{task:<10s} {where:<7s} {t['target']:<44s} {_value(t):>8s} "
                   f"{verdict(t)}")
    return out


def missed_lines(targets: list[dict], name: str) -> list[str]:
    """'missed: ...' for every target not met, 'not measured: ...' for every one the file
    could not judge; one line saying so when there is none."""
    out = []
    for t in tg.missed(targets):
        where = f" at N = {fmt_n(t['n'])}" if t["n"] is not None else ""
        word = "not measured" if t["met"] is None else "missed"
        value = "" if t["value"] is None else f" (value {_value(t)})"
        if t["target"].endswith(tg.NOT_IN_FILE):  # the task is not in the file
            what = t["target"].removesuffix(tg.NOT_IN_FILE).rstrip(", ")
            what = f": {what}" if what else ""
            out.append(f"{word}: {name}, {t['task']}{what} (not in this file)")
            continue
        out.append(f"{word}: {name}, {t['task']}{where}: {t['target']}{value}")
    return out or [f"{name}: every target met"]


def threads_lines(one: dict | None, allc: dict | None) -> list[str]:
    """All cores never slower than one thread: per task, the one-thread file's time over the
    all-core file's at each N (above 1: all cores faster); missed ones named (below the
    parallel threshold the ratio is information: both runs run the same serial loop)."""
    if one is None or allc is None:
        return ["not measured: all cores against one thread across the two runs needs both "
                "results-numba-1thread.json and results-numba.json"]
    rows = tg.threads_targets(one, allc)
    out = []
    for task in results_tasks(one):
        cells = [t for t in rows if t["task"] == task]
        out.append(f"{TASK_SHORT.get(task, task):<7s} " + "  ".join(
            f"N={fmt_n(t['n'])} {t['value']:.2f}{' MISSED' if t['met'] is False else ''}"
            for t in cells))
    out.extend(line for line in missed_lines(rows, "all cores against one thread")
               if not line.endswith("every target met"))
    return out


def results_tasks(results: dict) -> list[str]:
    return list(results["tasks"])


def task_sizes(results: dict, name: str) -> list[int]:
    """The N at which a file timed a task (absolute orientation: up to 1e5)."""
    floor = results["tasks"][name]["floor"]["times"]
    return [n for n in sizes(results) if str(n) in floor]


def tasks_in(results: dict, group: tuple[str, ...] = TASKS) -> list[str]:
    """The tasks of ``group`` that a file measured, in the group's order."""
    return [t for t in group if t in results["tasks"]]


def missing_task_lines(results: dict, group: tuple[str, ...] = MOTION_TASKS) -> list[str]:
    """One line per task of ``group`` that a file lacks: not measured in this file (a file
    recorded before the task existed, a run of other tasks, or a rigidmotion without it)."""
    name = RESULTS_FILES[path_of(results)]
    notes = results["libraries"].get("rigidmotion", {}).get("tasks_not_measured", {})
    out = []
    for task in group:
        if task not in results["tasks"]:
            why = notes.get(task, "")
            why = f" ({why.removeprefix('not measured: ')})" if why else ""
            out.append(f"{task}: {tg.NOT_IN_FILE} ({name}){why}")
    return out


def run_lines(results: dict) -> list[str]:
    """When, on what, with how many threads and at what load a file was measured."""
    load = results.get("load_average") or {
        "start": results["machine"]["load_average_at_start"],
        "end": results["machine"]["load_average_at_end"]}
    threads = results.get("numba_threads", "not recorded")
    return [f"{RESULTS_FILES[path_of(results)]}: {tg.PATHS[path_of(results)]}, "
            f"{results['mode']} run of {results['date_utc']}, {results['duration_s']:.0f} s; "
            f"numba threads {threads}; load average (1 min) {load['start'][0]:.2f} at the "
            f"start, {load['end'][0]:.2f} at the end"]


def first_call_lines(results: dict) -> list[str]:
    """The first-call part: each setting's cold and warm times, and whether numba came in."""
    data = results.get("first_call")
    if not data:
        return [f"(no first-call part in {RESULTS_FILES[path_of(results)]}: it was recorded "
                "before the part existed)"]
    out = [f"COMPILE_MIN = {data['compile_min']}, PARALLEL = {data['parallel']}; warm: "
           f"median of {data['warm_repeats']} processes",
           f"{'mode':<9s}{'batch':<10s}{'N':>6s}{'cold':>10s}{'warm':>10s}  numba imported"]
    for r in data["rows"]:
        imported = r["cold"]["numba_imported"] or r["warm_numba_imported"]
        out.append(f"{r['mode']:<9s}{r['batch']:<10s}{r['n']:>6d}"
                   f"{fmt_time(r['cold']['total_s']):>10s}{fmt_time(r['warm']['total_s']):>10s}"
                   f"  {'yes' if imported else 'no'}")
    if data.get("import_numba_s") is not None:
        out.append(f"for comparison, import numba alone after numpy: "
                   f"{fmt_time(data['import_numba_s'])} (median of {data['warm_repeats']})")
    return out


def memory_lines(results: dict) -> list[str]:
    """The memory part: each call's peak traced bytes, its output's, and the ratio."""
    data = results.get("memory")
    if not data:
        return [f"(no memory part in {RESULTS_FILES[path_of(results)]}: it was recorded "
                "before the part existed)"]
    out = [f"{'call':<44s}{'peak':>9s}{'output':>9s}{'ratio':>7s}{'allowed':>9s}"]
    for r in data["rows"]:
        call = r["call"].replace("rotation_matrix", "rm").replace("from_", "f_")
        out.append(f"{call:<44s}{fmt_bytes(r['peak_bytes']):>9s}"
                   f"{fmt_bytes(r['output_bytes']):>9s}{r['peak_over_output']:>7.2f}"
                   f"{fmt_bytes(r['allowance_bytes']):>9s}")
    return out


def sizes(results: dict) -> list[int]:
    return list(results["settings"]["sizes"])


def label(row: dict) -> str:
    name = SHORT.get(row["variant"], row["variant"])
    return row["library"] + ("" if name == "default" else f" ({name})")


def fastest(task: dict, library: str, n: int) -> dict | None:
    """A library's fastest path at N; rigidmotion's is its default call (the one-thread call
    of an all-core run is a comparison of its own, not a faster path)."""
    rows = [r for r in task["variants"] if r["library"] == library
            and (r["default"] or library != "rigidmotion")]
    return min(rows, key=lambda r: r["times"][str(n)]) if rows else None


def machine_lines(results: dict) -> list[str]:
    m = results["machine"]
    blas = m["numpy_blas"].get("blas", {})
    env = ", ".join(f"{k}={v}" for k, v in m["environment"].items()) or "none set"
    return [
        f"run: {results['date_utc']} ({results['mode']} mode, {results['settings']['repeats']} "
        f"samples per measurement, seed {results['seed']}, {results['duration_s']:.0f} s)",
        f"cpu: {m['cpu_model']}, {m['logical_cpus']} logical cpus, {m['memory_gib']} GiB memory",
        f"load average (1 min) at the start of the run: {m['load_average_at_start'][0]:.2f}, "
        f"at its end: {m['load_average_at_end'][0]:.2f}",
        f"os: {m['os']}; python {m['python']}; numpy {m['numpy']} "
        f"(BLAS {blas.get('name', '?')} {blas.get('version', '')}; SIMD "
        f"{', '.join(m['numpy_simd'].get('found', []))})",
        f"environment variables about threads and BLAS: {env}",
    ]


def library_lines(results: dict) -> list[str]:
    out = []
    for key in LIBRARY_ORDER:
        entry = results["libraries"].get(key)
        if entry is None:
            continue
        version = entry["version"] if entry["installed"] else "not installed"
        if entry["installed"] and "interpreter" in entry:
            version += f" ({entry['interpreter']})"
        out.append(f"{entry['label']:<26s} {version}")
    if "assume_valid_keyword" in results["libraries"].get("scipy", {}):
        out.append("scipy Rotation.from_matrix has the keyword assume_valid: "
                   f"{results['libraries']['scipy']['assume_valid_keyword']}")
    return out


def time_table(results: dict, name: str) -> str:
    """Median time of one call per library path and N; in brackets the time over
    rigidmotion's ('~': extrapolated from a smaller N)."""
    task = results["tasks"][name]
    ns = task_sizes(results, name)
    rm = {n: fastest(task, "rigidmotion", n)["times"][str(n)] for n in ns}
    head = f"{task['title']} ({task['bytes_per_item']} bytes per item)"
    lines = [head, f"{'N':<44s}" + "".join(f"{fmt_n(n):>17s}" for n in ns)]
    rows = sorted(task["variants"], key=lambda r: (LIBRARY_ORDER.index(r["library"]),
                                                   not r["default"]))
    for r in rows:
        cells = []
        for n in ns:
            t = r["times"][str(n)]
            mark = "~" if str(n) in r["extrapolated"] else ""
            cells.append(f"{mark}{fmt_time(t)} [{t / rm[n]:.2f}]")
        lines.append(f"{label(r):<44s}" + "".join(f"{c:>17s}" for c in cells))
    floor = task["floor"]["times"]
    lines.append(f"{'floor (a * b)':<44s}" + "".join(
        f"{fmt_time(floor[str(n)]) + ' [' + format(floor[str(n)] / rm[n], '.3f') + ']':>17s}"
        for n in ns))
    return "\n".join(lines)


def target_lines(results: dict) -> list[str]:
    """The targets stored in a file by its run, grouped by task and target."""
    out = []
    by = {}
    for t in results["targets"]:
        by.setdefault((t["task"], t["target"]), []).append(t)
    for (task, target), rows in by.items():
        title = (results["tasks"][task]["title"] if task in results["tasks"]
                 else "import rigidmotion" if task == "import" else "all tasks")
        if rows[0]["n"] is None:
            r = rows[0]
            out.append(f"{title:<26s} {target:<34s} {r['value']:.2e}: "
                       f"{'met' if r['met'] else 'NOT met'}")
            continue
        cells = "  ".join(f"N={fmt_n(r['n'])} {r['value']:.2f} {'met' if r['met'] else 'NOT'}"
                          for r in rows)
        out.append(f"{title:<26s} {target:<34s} {cells}")
    return out


def _err(result: dict, key: str = "max_error") -> str:
    if "exception" in result:
        return "raises"
    e = result.get(key)
    return "non-finite" if e is None else f"{e:.1e}"


def accuracy_table(results: dict, name: str) -> str:
    rows = [a for a in results["accuracy"] if a["task"] == name]
    title = results["tasks"][name]["title"]
    n_random = rows[0]["random"].get("n", "?")
    n_hard = rows[0]["hard"].get("n", "?")
    lines = [f"{title}: max error on {n_random} random inputs | on {n_hard} hard cases",
             f"{'':<44s}{'random':>10s}{'hard':>12s}  worst hard case / remarks"]
    rows.sort(key=lambda a: (LIBRARY_ORDER.index(a["library"]), not a["default"]))
    for a in rows:
        remarks = []
        for part in ("random", "hard"):
            r = a[part]
            if "exception" in r:
                remarks.append(f"{part}: {r['exception'][:60]}")
                continue
            if r["nonfinite_items"]:
                remarks.append(f"{part}: {r['nonfinite_items']} non-finite items")
            if r["warnings"]:
                remarks.append(f"{part}: warns '{r['warnings'][0][:50]}'")
        if name in ("m2rv", "se3_log"):
            if not (a["random"].get("minimal", True) and a["hard"].get("minimal", True)):
                eq = max((a[p].get("max_error_equivalent") or math.inf)
                         for p in ("random", "hard"))
                over = max(a[p].get("max_angle_minus_pi", 0.0) for p in ("random", "hard"))
                remarks.append(f"NOT minimal (angles up to pi + {over:.2f}); error against "
                               f"the equivalent vector {eq:.1e}")
        worst = a["hard"].get("worst_case", "")
        text = "; ".join(remarks) if remarks else worst
        lines.append(f"{label(a):<44s}{_err(a['random']):>10s}{_err(a['hard']):>12s}  {text}")
    return "\n".join(lines)


def verdict_lines(results: dict) -> list[str]:
    """For each task and N: rigidmotion against scipy's default path and the fastest peer."""
    out = []
    for name, task in results["tasks"].items():
        parts = []
        for n in task_sizes(results, name):
            e = results["summary"][name][str(n)]
            s = e["peers"].get("scipy", {}).get("speedup_vs_default")
            best = e.get("fastest_peer")
            said = []
            if s is not None:
                said.append(f"{s:.2f}x scipy default")
            if best:
                said.append(f"{best['speedup']:.2f}x fastest peer ({best['library']})")
            parts.append(f"N={fmt_n(n)}: " + (", ".join(said) or "no peer"))
        out.append(f"{task['title']}:")
        out.extend("    " + p for p in parts)
    return out


def plot_times(results: dict, ratio_to_floor: bool = False,
               group: tuple[str, ...] = ROTATION_TASKS):
    """Time (or time / floor) against N, log-log, one panel per task, one line per library.

    Solid: the fastest public path of each library; dashed: its default path where that is
    slower; open markers: extrapolated from a smaller N. ``group``: the tasks drawn, three
    panels a row (default: the six rotation tasks; ``MOTION_TASKS`` for the three of rigid
    motions); ``None`` if the file has none of them.
    """
    import matplotlib.pyplot as plt

    names = tasks_in(results, group)
    if not names:
        return None
    rows_of_panels = -(-len(names) // 3)
    fig, axes = plt.subplots(rows_of_panels, 3, figsize=(13.5, 4.0 * rows_of_panels + 0.8),
                             sharex=True, squeeze=False)
    for ax in axes.flat[len(names):]:
        ax.set_visible(False)
    for ax, name in zip(axes.flat, names, strict=False):
        task = results["tasks"][name]
        ns = task_sizes(results, name)
        floor = [task["floor"]["times"][str(n)] for n in ns]
        for lib in LIBRARY_ORDER:
            rows = [r for r in task["variants"] if r["library"] == lib]
            if not rows:
                continue
            paths = [("fastest", [fastest(task, lib, n) for n in ns])]
            default = next(r for r in rows if r["default"])
            if any(fastest(task, lib, n) is not default for n in ns):
                paths.append(("default", [default] * len(ns)))
            for kind, chosen in paths:
                t = [r["times"][str(n)] for r, n in zip(chosen, ns, strict=True)]
                y = [a / f for a, f in zip(t, floor, strict=True)] if ratio_to_floor else t
                extra = [str(n) in r["extrapolated"] for r, n in zip(chosen, ns, strict=True)]
                style = "-" if kind == "fastest" else "--"
                width = 2.4 if lib == "rigidmotion" else 1.4
                ax.plot(ns, y, style, color=COLORS[lib], lw=width if kind == "fastest" else 1.0,
                        label=lib if kind == "fastest" else None)
                ax.scatter([n for n, x in zip(ns, extra, strict=True) if not x],
                           [v for v, x in zip(y, extra, strict=True) if not x],
                           color=COLORS[lib], s=18 if kind == "fastest" else 8, zorder=3)
                ax.scatter([n for n, x in zip(ns, extra, strict=True) if x],
                           [v for v, x in zip(y, extra, strict=True) if x],
                           facecolors="none", edgecolors=COLORS[lib], s=30, zorder=3)
        if ratio_to_floor:
            ax.axhline(1.0, color="black", ls=":", lw=1.6, label="floor (a * b)")
        else:
            ax.plot(ns, floor, ":", color="black", lw=1.6, label="floor (a * b)")
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_title(task["title"], fontsize=12)
        ax.grid(True, which="major", alpha=0.3)
        ax.tick_params(labelsize=11)
    for ax in axes.flat[:len(names)]:
        ax.set_xlabel("N (items per call)", fontsize=11)
        ax.xaxis.set_tick_params(labelbottom=True)
    for ax in axes[:, 0]:
        ax.set_ylabel("time / floor time" if ratio_to_floor else "time of one call (s)",
                      fontsize=11)
    from matplotlib.lines import Line2D

    handles, labels = [], []
    for ax in axes.flat[:len(names)]:  # every library of any panel, once
        for h, lab in zip(*ax.get_legend_handles_labels(), strict=True):
            if lab not in labels:
                handles.append(h)
                labels.append(lab)
    handles += [Line2D([], [], color="gray", ls="--", lw=1.0),
                Line2D([], [], color="gray", ls="", marker="o", mfc="none")]
    labels += ["default path, where slower", "extrapolated (Python loop)"]
    fig.legend(handles, labels, loc="lower center", ncol=5, fontsize=11, frameon=False)
    fig.tight_layout(rect=(0, 0.09 * 2 / rows_of_panels if rows_of_panels > 1 else 0.2, 1, 1))
    return fig


def floor_lines(results: dict) -> list[str]:
    """At each N from 1e5 up: rigidmotion's time and the fastest peer's, over the floor."""
    out = []
    for name, task in results["tasks"].items():
        cells = []
        for n in task_sizes(results, name):
            if n < 10**5:
                continue
            e = results["summary"][name][str(n)]
            best = e.get("fastest_peer")
            cell = f"N={fmt_n(n)}: rigidmotion {e['rigidmotion_over_floor']:.0f}"
            if best:
                cell += f", {best['library']} {best['seconds'] / e['floor_s']:.0f}"
            cells.append(cell)
        out.append(f"{task['title']:<26s} " + ";  ".join(cells))
    return out


def overhead_lines(results: dict) -> list[str]:
    """Per-call cost at N = 1: the public call, the bare kernel, and the difference."""
    data = results.get("overhead_n1")
    if not data:
        return ["(no overhead measurement in this results file)"]
    out = [f"backend {data['backend']}: one item per call"]
    out.append(f"{'task':<26s} {'public call':>12s} {'kernel':>10s} {'validation':>11s}"
               f" {'scipy':>10s}")
    for name, task in results["tasks"].items():
        row = data.get(name)
        if row is None:
            continue
        scipy = results["summary"][name]["1"]["peers"].get("scipy", {}).get("default_s")
        out.append(f"{task['title']:<26s} {fmt_time(row['call_s']):>12s} "
                   f"{fmt_time(row['kernel_s']):>10s} "
                   f"{fmt_time(row['validation_and_allocation_s']):>11s} "
                   f"{fmt_time(scipy) if scipy else '-':>10s}")
    return out


def compile_lines(results: dict) -> list[str]:
    """First-call times of the compiled path (empty numba cache, then cached)."""
    data = results.get("compile")
    if not data:
        return ["(no compile-time measurement in this results file)"]
    return [f"first calls of the six tasks' functions, fresh process, empty numba cache: "
            f"{data['empty_cache_first_calls_s']:.1f} s",
            f"the same with numba's on-disk cache (a second process): "
            f"{data['cached_first_calls_s']:.2f} s",
            *([f"then the first calls on 8192 items (the parallel loops): "
               f"{data['empty_cache_first_large_calls_s']:.1f} s with the empty cache, "
               f"{data['cached_first_large_calls_s']:.2f} s cached"]
              if "cached_first_large_calls_s" in data else []),
            f"importing numpy and rigidmotion in that process: "
            f"{fmt_time(data['import_rigidmotion_s'])}"]


def main() -> int:
    """Print the targets of every results file in benchmarks/ (the C++ one too) and every
    missed one."""
    folder = pathlib.Path(__file__).resolve().parent
    everything = load_all(folder)
    gone = []
    for path, results in everything.items():
        print(f"== {tg.PATHS[path]} ({RESULTS_FILES[path]}) ==")
        if results is None:
            print("   not recorded (the file is missing)")
            gone.append(f"not measured: {tg.PATHS[path]} ({RESULTS_FILES[path]} missing)")
            continue
        print("\n".join(run_lines(results)))
        targets = evaluate(results)
        print("\n".join("   " + line for line in target_rows(targets)))
        gone.extend(line for line in missed_lines(targets, tg.PATHS[path])
                    if not line.endswith("every target met"))
    print("== all cores against one thread, across the two compiled runs ==")
    lines = threads_lines(everything["one thread"], everything["all cores"])
    print("\n".join("   " + line for line in lines))
    gone.extend(line for line in lines if line.startswith(("missed", "not measured")))
    print(f"== {CPP_NAME} ({cppbench.FILE}) ==")
    cpp = load_cpp(folder)
    if cpp is None:
        print("   not recorded (the file is missing)")
    else:
        print("\n".join("   " + line for line in cpp_lines(cpp)))
    gone.extend(cpp_missed_lines(cpp))
    print(f"== {len(gone)} targets missed or not measured ==")
    print("\n".join(gone))
    return 0


if __name__ == "__main__":
    import sys

    sys.exit(main())
