#!/usr/bin/env python
"""Benchmark of rigidmotion against its peers: speed, accuracy and import cost.

Nine tasks, each on N random inputs (fixed seed), every library through its own public API:

=========  ======================================================================
task       input -> output
=========  ======================================================================
q2m        unit quaternions [w, x, y, z] (N, 4) -> active rotation matrices (N, 3, 3)
m2q        active rotation matrices (N, 3, 3) -> unit quaternions [w, x, y, z] (N, 4)
mul        two batches of quaternions (N, 4), (N, 4) -> Hamilton products (N, 4)
rv2m       rotation vectors r = axis * angle (N, 3) -> active rotation matrices (N, 3, 3)
m2rv       active rotation matrices (N, 3, 3) -> rotation vectors (N, 3), |r| <= pi
rotate     quaternions (N, 4) and vectors (N, 3), paired -> rotated vectors (N, 3)
se3_exp    twists xi = [rho, phi] (N, 6), translation first -> rigid motions T (N, 4, 4)
se3_log    rigid motions T (N, 4, 4) -> twists [rho, phi] (N, 6), |phi| <= pi
absolute_  N problems of 10 matched points a, b (N, 10, 3) -> [R | t] (N, 3, 4), the
orienta-   least-squares rigid motion of a onto b (N up to 1e5: 1e6 problems would be
tion       480 MB of input)
=========  ======================================================================

Every library gets the same arrays and must return plain float arrays in the layout above
(scalar first, active matrices). Converting to and from a library's own types (scipy's
``Rotation``, numpy-quaternion's dtype, quaternionic's array) is part of the timed call.
rigidmotion is called through its functions of active matrices and rotation vectors, which
take and return these layouts as they are. Each mapping is checked numerically against an
independent extended-precision reference and against rigidmotion before anything is timed.

The floor is numpy's ``a * b`` with ``a`` and ``b`` preallocated and the result freshly
allocated, the three arrays together as large as the task's input plus output: the time to
stream that many bytes through memory once, with one allocation, as numpy does it.

A run measures one path of rigidmotion, chosen by the environment as a user chooses it:
the numpy path (``RIGIDMOTION_BACKEND=numpy``), the compiled path on one thread
(``RIGIDMOTION_BACKEND=numba NUMBA_NUM_THREADS=1``) or on all cores
(``RIGIDMOTION_BACKEND=numba``), with the peers measured in the same run each time; ``make
bench`` runs all three. Every run also measures the peak memory of one call per task
(``rmbench/memory.py``); the first-call costs (``rmbench/firstcall.py``: fresh processes of
the default mode against the numpy path) are measured in the numpy-path run, or wherever
``--first-call`` asks for them.

Usage::

    python benchmarks/run.py            # full run (~6-8 min on 2 cores), writes results.json
    python benchmarks/run.py --quick    # N up to 1e5, few repeats
    python benchmarks/run.py --smoke    # tiny N, one repeat: checks that everything runs
    python benchmarks/run.py --quick --tasks se3_exp se3_log   # some tasks only

This file is the command line: the settings of each mode, the order of the parts, and the
results file. The parts are the modules of ``benchmarks/rmbench`` (listed in its
``__init__``); the extended-precision references are ``tests/reference.py``.
"""

from __future__ import annotations

import argparse
import datetime
import json
import os
import pathlib
import sys
import tempfile
import time

import numpy as np

HERE = pathlib.Path(__file__).resolve().parent
if str(HERE) not in sys.path:  # there already when run as a script, not when loaded by its path
    sys.path.insert(0, str(HERE))

from rmbench import console  # noqa: E402
from rmbench import targets as tg  # noqa: E402
from rmbench.accuracy import run_accuracy  # noqa: E402
from rmbench.cases import TASKS  # noqa: E402
from rmbench.firstcall import run_first_calls  # noqa: E402
from rmbench.harness import run_timings  # noqa: E402
from rmbench.machine import machine_info, package_source  # noqa: E402
from rmbench.memory import run_memory  # noqa: E402
from rmbench.overhead import run_overhead  # noqa: E402
from rmbench.peers import load_libraries, numba_threads  # noqa: E402
from rmbench.startup import run_compile, run_imports  # noqa: E402
from rmbench.verify import VERIFY_TOL, verify  # noqa: E402

SEED = 20260101

MODES = {
    # sizes, repeats (samples per cell), minimum duration of one sample (s), the largest N at
    # which a per-item Python loop is measured (larger N is extrapolated linearly), the number
    # of random inputs of the accuracy check, the number of import timings, the N of the
    # memory part, the warm-cache processes per setting of the first-call part.
    "full": dict(sizes=(1, 10**3, 10**5, 10**6), repeats=7, min_sample=0.05, loop_limit=10**3,
                 n_accuracy=10**5, import_repeats=15, memory_n=10**6, first_call_repeats=3),
    "quick": dict(sizes=(1, 10**3, 10**5), repeats=3, min_sample=0.01, loop_limit=10**3,
                  n_accuracy=10**4, import_repeats=5, memory_n=10**5, first_call_repeats=2),
    "smoke": dict(sizes=(1, 16), repeats=1, min_sample=0.0, loop_limit=1,
                  n_accuracy=200, import_repeats=1, memory_n=10**4, first_call_repeats=1),
}


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    group = parser.add_mutually_exclusive_group()
    group.add_argument("--quick", action="store_true", help="N up to 1e5, few repeats")
    group.add_argument("--smoke", action="store_true",
                       help="tiny N, one repeat: only checks that everything runs")
    parser.add_argument("--output", type=pathlib.Path, default=HERE / "results.json",
                        help="where to write the results (default: benchmarks/results.json)")
    parser.add_argument("--tasks", nargs="+", choices=list(TASKS), metavar="TASK",
                        help="run these tasks only (default: all nine): "
                             + ", ".join(TASKS))
    parser.add_argument("--first-call", action=argparse.BooleanOptionalAction, default=None,
                        help="measure the first-call costs (default: on the numpy path only)")
    args = parser.parse_args(argv)
    mode = "smoke" if args.smoke else "quick" if args.quick else "full"
    cfg = MODES[mode]
    start = time.perf_counter()

    def log(msg):
        print(f"[{time.perf_counter() - start:7.1f} s] {msg}", flush=True)

    log(f"mode {mode}: sizes {cfg['sizes']}, {cfg['repeats']} repeats; "
        f"load average {os.getloadavg()[0]:.2f}")
    load_start = [round(x, 2) for x in os.getloadavg()]
    variants, info = load_libraries()
    assert info["rigidmotion"]["installed"], "rigidmotion is not importable"
    for key, entry in info.items():
        log(f"{key}: {entry['version'] if entry['installed'] else entry['note']}")
    selected = list(args.tasks or TASKS)
    for task, note in info["rigidmotion"].get("tasks_not_measured", {}).items():
        if task in selected:
            log(f"{task}: {note}")
    variants = {t: rows for t, rows in variants.items() if t in selected}
    log(f"tasks: {', '.join(variants)}")

    source = package_source()
    from rigidmotion import _backend
    rm_backend = _backend.backend()
    threads = numba_threads() if rm_backend == "numba" else None
    path = tg.path_of(rm_backend, threads)
    log(f"rigidmotion backend: {rm_backend} (RIGIDMOTION_BACKEND=numpy|numba selects it), "
        f"numba threads: {threads}: the {tg.PATHS[path]}")
    rng = np.random.default_rng(SEED)
    checks = verify(variants, rng, 16 if mode == "smoke" else 1000)
    log(f"correctness: {len(checks)} mappings verified against the longdouble reference and "
        f"rigidmotion (tolerance {VERIFY_TOL:g})")

    timings = run_timings(variants, cfg, rng, log)
    accuracy = run_accuracy(variants, cfg, rng, log)
    with tempfile.TemporaryDirectory() as cache_dir:
        imports = run_imports(info, cfg["import_repeats"], log, cache_dir)
    compile_times = None
    if rm_backend == "numba":
        with tempfile.TemporaryDirectory() as cache_dir:
            compile_times = run_compile(log, cache_dir)
    overhead = run_overhead(rm_backend, log, tasks=list(variants))
    memory = run_memory(cfg["memory_n"], log, {t: v for t, (_, v) in TASKS.items()},
                        tasks=list(variants))
    first_call = None
    if args.first_call or (args.first_call is None and path == "numpy"):
        first_call = run_first_calls(log, cfg["first_call_repeats"])
    summary = tg.summarise(timings, cfg["sizes"])
    targets = tg.speed_targets(summary, cfg["sizes"], path)
    targets.append(tg.accuracy_target(accuracy, path))
    targets.extend(tg.motion_accuracy_targets(accuracy, path))
    targets.append(tg.import_target(imports, path))
    if first_call is not None:
        targets.extend(tg.first_call_targets(first_call, path))
    targets.extend(tg.memory_targets(memory, path))

    results = {
        "schema": 2,
        "mode": mode,
        "date_utc": datetime.datetime.now(datetime.UTC).strftime("%Y-%m-%dT%H:%M:%SZ"),
        "seed": SEED,
        "settings": {k: (list(v) if isinstance(v, tuple) else v) for k, v in cfg.items()},
        "machine": dict(machine_info(), load_average_at_start=load_start),
        "libraries": info,
        "rigidmotion_backend": rm_backend,
        "numba_threads": threads,
        "parallel_threshold": _backend.PARALLEL,
        "path": path,
        "tasks_selected": selected,
        "load_average": {"start": load_start, "end": None},
        "package_source": dict(source, changed_during_run=package_source() != source),
        "tasks": timings,
        "summary": summary,
        "targets": targets,
        "accuracy": accuracy,
        "imports": imports,
        "compile": compile_times,
        "overhead_n1": overhead,
        "memory": memory,
        "first_call": first_call,
        "verification": {"tolerance": VERIFY_TOL, "count": len(checks), "checks": checks},
        "duration_s": None,
    }
    console.print_report(timings, summary, accuracy, imports, info)
    console.print_memory(memory)
    if first_call is not None:
        console.print_first_call(first_call)
    results["load_average"]["end"] = [round(x, 2) for x in os.getloadavg()]
    results["duration_s"] = round(time.perf_counter() - start, 1)
    args.output.parent.mkdir(parents=True, exist_ok=True)
    args.output.write_text(json.dumps(results, indent=1, allow_nan=True) + "\n",
                           encoding="utf-8")
    print()
    console.print_targets(targets, f"targets of the {tg.PATHS[path]}")
    log(f"wrote {args.output}")
    if imports["forbidden_imported"]:
        print(f"ERROR: import rigidmotion imported {imports['forbidden_imported']}")
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
