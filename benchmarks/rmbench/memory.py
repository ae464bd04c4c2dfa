"""Peak memory of one call against the size of its output, measured with ``tracemalloc``.

numpy reports its array allocations to ``tracemalloc``, so the peak traced while a call runs
is what the call allocated beyond its inputs: the output, and any temporary or materialised
broadcast argument. Each measurement runs in its own interpreter (the run's environment, so
the run's backend and thread count), which makes its inputs, calls the function once untraced
(compilation, caches), drops that result, and then traces one call. The allowance of the
target is 1.2 times the output plus one chunk: ``_backend.CHUNK`` items of the call's inputs
and output.

Allocations made inside numba's compiled code (none in these kernels) would not be traced.
"""

from __future__ import annotations

import json
import math
import subprocess
import sys

from rmbench.targets import MEMORY_FACTOR


def cases(n):
    """label: (function, input shapes, the task whose chunk the allowance counts)."""
    m = max(2, round((n / 10**6) ** 0.5 * 300))  # 300 at N = 1e6
    return {
        "q2m": ("rotation_matrix_from_quat", [(n, 4)], "q2m"),
        "m2q": ("quat_from_rotation_matrix", [(n, 3, 3)], "m2q"),
        "mul": ("quat_mul", [(n, 4), (n, 4)], "mul"),
        "rv2m": ("rotation_matrix_from_rotvec", [(n, 3)], "rv2m"),
        "m2rv": ("rotvec_from_rotation_matrix", [(n, 3, 3)], "m2rv"),
        "rotate": ("quat_rotate", [(n, 4), (n, 3)], "rotate"),
        "mul broadcast": ("quat_mul", [(m, 1, 4), (1, m, 4)], "mul"),
        "rotate broadcast": ("quat_rotate", [(1, 4), (n, 3)], "rotate"),
    }


_SCRIPT = """
import gc, json, tracemalloc
import numpy as np
import rigidmotion as rm
from rigidmotion import _backend
name, shapes = {name!r}, {shapes!r}
rng = np.random.default_rng(2)

def make(shape):
    if shape[-1] == 4:
        a = rng.normal(size=shape)
        return a / np.linalg.norm(a, axis=-1, keepdims=True)
    if shape[-2:] == (3, 3):
        q = make(shape[:-2] + (4,))
        return rm.rotation_matrix_from_quat(q)
    return rng.normal(size=shape)

args = [make(s) for s in shapes]
fn = getattr(rm, name)
fn(*args)  # untraced: compilation, caches
gc.collect()
tracemalloc.start()
out = fn(*args)
current, peak = tracemalloc.get_traced_memory()
tracemalloc.stop()
print(json.dumps({{"peak_bytes": peak, "output_bytes": out.nbytes,
                   "output_shape": list(out.shape), "input_bytes": sum(a.nbytes for a in args),
                   "backend": _backend.backend(), "chunk": getattr(_backend, "CHUNK", None)}}))
"""


def run_memory(n, log, values_per_item, tasks=None):
    """Peak traced memory of each case (a fresh process each) against its output's bytes.

    ``values_per_item``: float64 values read and written per item of each task (the chunk of
    the allowance is ``CHUNK`` items of those). ``tasks``: the cases of these tasks only
    (default: all); the tasks of rigid motions have no case here.
    """
    log(f"peak memory of one call (tracemalloc, one process per call), N = {n}")
    rows = []
    for label, (name, shapes, task) in cases(n).items():
        if tasks is not None and task not in tasks:
            continue
        out = subprocess.run([sys.executable, "-c", _SCRIPT.format(name=name, shapes=shapes)],
                             capture_output=True, text=True, check=True, timeout=600)
        data = json.loads(out.stdout)
        chunk_bytes = (data["chunk"] or 0) * 8 * values_per_item[task]
        allowance = MEMORY_FACTOR * data["output_bytes"] + chunk_bytes
        item_dims = 2 if task in ("q2m", "rv2m") else 1
        call = f"{name}({', '.join(str(tuple(s)) for s in shapes)})"
        row = dict(data, case=label, task=task, call=call,
                   items=math.prod(data["output_shape"][:-item_dims]),
                   chunk_bytes=chunk_bytes, allowance_bytes=allowance,
                   peak_over_output=data["peak_bytes"] / data["output_bytes"])
        rows.append(row)
        log(f"  {row['call']:<50s} peak {data['peak_bytes'] / 2**20:8.2f} MiB, output "
            f"{data['output_bytes'] / 2**20:8.2f} MiB ({row['peak_over_output']:.2f}x)")
    return {"n": n, "what": "peak tracemalloc bytes of one warm call, in a fresh process; "
                            "allowance = 1.2 x output + CHUNK items of input and output",
            "rows": rows}
