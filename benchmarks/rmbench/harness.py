"""The timing harness: the median of warm samples, and the memory-bandwidth floor.

Each sample loops the call often enough to last at least ``min_sample`` seconds, with the
garbage collector off (as ``timeit`` does). Times are only ever compared with times of the
same run: the peers' and the floor's, measured in between.
"""

from __future__ import annotations

import gc
import math
import statistics
import time

import numpy as np

from rmbench.cases import TASKS, task_sizes, timing_inputs


def _sample(fn, args, number):
    t0 = time.perf_counter()
    for _ in range(number):
        fn(*args)
    return time.perf_counter() - t0


def measure(fn, args, repeats, min_sample):
    """Median time of one warm call: warm up, choose a loop count, take ``repeats`` samples."""
    gc.collect()
    enabled = gc.isenabled()
    gc.disable()
    try:
        fn(*args)  # warm-up: JIT compilation, caches, first-touch of memory
        first = _sample(fn, args, 1)
        number = 1
        if first < min_sample:
            number = max(1, math.ceil(min_sample / max(first, 1e-7)))
            samples = [_sample(fn, args, number) / number for _ in range(repeats)]
        else:
            samples = [first] + [_sample(fn, args, 1) for _ in range(repeats - 1)]
    finally:
        if enabled:
            gc.enable()
    return statistics.median(samples), number, samples


def floor_call(values_per_item, n):
    """numpy a * b, the three arrays together holding values_per_item * n float64 values."""
    m = max(1, math.ceil(values_per_item * n / 3))
    a, b = np.full(m, 1.000001), np.full(m, 0.999999)
    return np.multiply, (a, b)


def run_timings(variants, cfg, rng, log):
    """Every variant of every task in ``variants`` at the task's sizes (``task_sizes``)."""
    results = {}
    for task in variants:
        title, values = TASKS[task]
        log(f"timing {task} ({title})")
        rows = [{"library": v.library, "variant": v.name, "call": v.call, "default": v.default,
                 "loop": v.loop, "times": {}, "min_times": {}, "extrapolated": {},
                 "loops": {}}
                for v in variants[task]]
        floor = {"times": {}, "min_times": {}, "call": "np.multiply(a, b)",
                 "values_per_item": values}
        for n in task_sizes(task, cfg["sizes"]):
            args = timing_inputs(task, rng, n)
            for v, row in zip(variants[task], rows, strict=True):
                if v.loop and n > cfg["loop_limit"]:
                    n0 = max(k for k in cfg["sizes"] if k <= cfg["loop_limit"])
                    row["times"][str(n)] = row["times"][str(n0)] * n / n0
                    row["extrapolated"][str(n)] = n0
                    continue
                timer = v.timer or (lambda a, r, m, fn=v.fn: measure(fn, a, r, m))
                t, number, samples = timer(args, cfg["repeats"], cfg["min_sample"])
                row["times"][str(n)] = t
                row["min_times"][str(n)] = min(samples)
                row["loops"][str(n)] = number
            fn, fargs = floor_call(values, n)
            t, _, samples = measure(fn, fargs, cfg["repeats"], cfg["min_sample"])
            floor["times"][str(n)] = t
            floor["min_times"][str(n)] = min(samples)
            del args, fargs
            log(f"  N={n:>8}: " + "  ".join(
                f"{r['library']}/{r['variant']}={r['times'][str(n)] * 1e3:.3g}ms"
                for r in rows if r["default"]) + f"  floor={floor['times'][str(n)] * 1e3:.3g}ms")
        results[task] = {"title": title, "bytes_per_item": 8 * values, "variants": rows,
                         "floor": floor}
    return results
