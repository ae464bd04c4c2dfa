"""What the first calls cost: ``import rigidmotion`` and one call of each of the six functions.

Each measurement is a fresh interpreter (warm bytecode caches, as a user has them) that
imports numpy, then times ``import rigidmotion`` and the first call of each of the six tasks'
functions on a batch of ``n`` items. The settings compared:

* the default mode (``RIGIDMOTION_BACKEND`` unset: numba when it is installed) against the
  numpy path (``RIGIDMOTION_BACKEND=numpy``);
* a small batch (one item) and, where ``_backend.COMPILE_MIN`` exists, the largest batch
  below it, which should never import numba; and a batch large enough to take the compiled
  path (at least ``COMPILE_MIN`` and ``_backend.PARALLEL`` items, so that the parallel loops
  are compiled or loaded too when numba has several threads);
* numba's cache cold (an empty ``NUMBA_CACHE_DIR``: everything the calls use is compiled) and
  warm (the cache that a first process wrote; the median of a few processes).

``NUMBA_NUM_THREADS`` is inherited from the run (the compiled-size batch of a one-thread run
loads no parallel loop).
"""

from __future__ import annotations

import json
import os
import statistics
import subprocess
import sys
import tempfile

_SCRIPT = """
import json, sys, time
import numpy as np
n = {n}
rng = np.random.default_rng(1)
q = rng.normal(size=(n, 4)); q /= np.linalg.norm(q, axis=-1, keepdims=True)
v = rng.normal(size=(n, 3))
t0 = time.perf_counter()
import rigidmotion as rm
t1 = time.perf_counter()
R = rm.rotation_matrix_from_quat(q)
rm.quat_from_rotation_matrix(R)
rm.quat_mul(q, q)
rm.rotation_matrix_from_rotvec(v)
rm.rotvec_from_rotation_matrix(R)
rm.quat_rotate(q, v)
t2 = time.perf_counter()
from rigidmotion import _backend
threads = None
if "numba" in sys.modules:
    import numba
    threads = numba.get_num_threads()
print(json.dumps({{"import_s": t1 - t0, "calls_s": t2 - t1, "total_s": t2 - t0,
                   "numba_imported": "numba" in sys.modules,
                   "backend": _backend.backend(), "threads": threads,
                   "compile_min": getattr(_backend, "COMPILE_MIN", None)}}))
"""


_IMPORT_NUMBA = """
import json, time
import numpy
t0 = time.perf_counter()
import numba
print(json.dumps({"import_s": time.perf_counter() - t0}))
"""


def _backend_constants():
    from rigidmotion import _backend

    return (getattr(_backend, "COMPILE_MIN", None), getattr(_backend, "PARALLEL", None),
            _backend.available())


def _run(n, env, script=None):
    out = subprocess.run([sys.executable, "-c", script or _SCRIPT.format(n=n)],
                         capture_output=True, text=True, check=True, env=env, timeout=600)
    return json.loads(out.stdout)


def run_first_calls(log, warm_repeats=3):
    """The first-call costs (seconds) of every setting; see the module's docstring."""
    compile_min, parallel, available = _backend_constants()
    large = max(8192, compile_min or 0, parallel or 0)
    sizes = {"small": 1, "compiled": large}
    if compile_min and compile_min > 2:  # the largest batch that should stay on numpy
        sizes = {"small": 1, "below": compile_min - 1, "compiled": large}
    log(f"first calls in fresh processes: batches of {', '.join(map(str, sizes.values()))} "
        "items, default mode and numpy path, numba cache cold and warm")
    base = {k: v for k, v in os.environ.items()
            if k not in ("PYTHONDONTWRITEBYTECODE", "RIGIDMOTION_BACKEND", "NUMBA_CACHE_DIR")}
    rows = []
    with tempfile.TemporaryDirectory() as pycache:
        base["PYTHONPYCACHEPREFIX"] = pycache
        _run(1, dict(base, RIGIDMOTION_BACKEND="numpy"))  # fills the bytecode cache, untimed
        for mode in ("default", "numpy"):
            if mode == "default" and "numba" not in available:
                continue
            env = dict(base) if mode == "default" else dict(base, RIGIDMOTION_BACKEND="numpy")
            for size, n in sizes.items():
                # one cache per setting: the cold process compiles what this batch needs
                with tempfile.TemporaryDirectory() as numba_cache:
                    env["NUMBA_CACHE_DIR"] = numba_cache
                    cold = _run(n, env)
                    warm = [_run(n, env) for _ in range(warm_repeats)]
                row = {"mode": mode, "batch": size, "n": n,
                       "cold": cold,
                       "warm": {k: statistics.median(w[k] for w in warm)
                                for k in ("import_s", "calls_s", "total_s")},
                       "warm_numba_imported": any(w["numba_imported"] for w in warm),
                       "backend": warm[0]["backend"], "threads": warm[0]["threads"]}
                rows.append(row)
                log(f"  {mode:<8s} {size:<8s} N={n:<6d} cold {cold['total_s']:.2f} s, "
                    f"warm {row['warm']['total_s']:.3f} s, numba imported: "
                    f"{row['warm_numba_imported']}")
        import_numba = None
        if "numba" in available:  # what importing numba alone costs, for comparison
            import_numba = statistics.median(_run(0, base, _IMPORT_NUMBA)["import_s"]
                                             for _ in range(warm_repeats))
    return {
        "what": "import rigidmotion plus the first call of each of the six tasks' functions, "
                "in a fresh process after import numpy; 'cold': empty NUMBA_CACHE_DIR, "
                f"'warm': median of {warm_repeats} processes with the cache the cold one wrote",
        "compile_min": compile_min,
        "parallel": parallel,
        "numba_installed": "numba" in available,
        "numba_num_threads_env": os.environ.get("NUMBA_NUM_THREADS"),
        "warm_repeats": warm_repeats,
        "import_numba_s": import_numba,
        "rows": rows,
    }


def find(first_call, mode, batch):
    """The row of ``mode`` ("default" or "numpy") and ``batch`` ("small", "below" (the
    threshold ``COMPILE_MIN``) or "compiled"), or None."""
    return next((r for r in first_call["rows"] if r["mode"] == mode and r["batch"] == batch),
                None)
