"""What a program pays before its first conversion: importing, and compiling on first call.

Import costs in fresh interpreters with warm bytecode caches (as a user has them); on the
compiled path, the first calls of the six tasks' functions in fresh processes, with an empty
numba cache and then with the cache the first process wrote.
"""

from __future__ import annotations

import json
import os
import statistics
import subprocess
import sys
import time

# Modules that ``import rigidmotion`` must not import (the run fails if it does).
FORBIDDEN_IMPORTS = ("sympy", "scipy", "numba", "matplotlib")

_INCREMENT = """
import json, sys, time
import numpy
before = set(sys.modules)
t0 = time.perf_counter()
import {module}
t1 = time.perf_counter()
print(json.dumps({{"seconds": t1 - t0, "modules": sorted(set(sys.modules) - before)}}))
"""


def _python(code, env):
    t0 = time.perf_counter()
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                         check=True, env=env)
    return time.perf_counter() - t0, out.stdout


def run_imports(info, repeats, log, cache_dir):
    """Import costs in fresh interpreters, with warm bytecode caches (as a user has them).

    PYTHONDONTWRITEBYTECODE may be set on this machine; the subprocesses get a private
    PYTHONPYCACHEPREFIX instead, filled by one untimed import of each module first.
    """
    log("import times")
    env = {k: v for k, v in os.environ.items() if k != "PYTHONDONTWRITEBYTECODE"}
    env["PYTHONPYCACHEPREFIX"] = str(cache_dir)
    # a library in its own interpreter (sophuspy) is not imported here
    here = {k: e for k, e in info.items() if e["installed"] and "interpreter" not in e}
    for entry in here.values():
        _python(f"import numpy, {entry['module']}", env)
    wall_numpy, wall_rm, increments = [], [], {}
    for _ in range(repeats):  # interleaved, so that drift affects both alike
        wall_numpy.append(_python("import numpy", env)[0])
        wall_rm.append(_python("import rigidmotion", env)[0])
    modules = None
    for key, entry in here.items():
        samples = []
        # the peers' import costs are context, measured fewer times
        for _ in range(repeats if key == "rigidmotion" else max(1, repeats // 3)):
            data = json.loads(_python(_INCREMENT.format(module=entry["module"]), env)[1])
            samples.append(data["seconds"])
            if key == "rigidmotion":
                modules = data["modules"]
        increments[key] = statistics.median(samples)
    top = sorted({m.split(".")[0] for m in modules})
    forbidden = [m for m in FORBIDDEN_IMPORTS if m in top]
    return {
        "repeats": repeats,
        "bytecode": "cached (a private PYTHONPYCACHEPREFIX, warmed by one untimed import)",
        "python_import_numpy_s": statistics.median(wall_numpy),
        "python_import_rigidmotion_s": statistics.median(wall_rm),
        "rigidmotion_minus_numpy_s": statistics.median(wall_rm) - statistics.median(wall_numpy),
        "after_numpy_in_process_s": increments,
        "rigidmotion_modules": [m for m in modules if m.split(".")[0] == "rigidmotion"],
        "rigidmotion_other_top_level_modules": [m for m in top if m != "rigidmotion"],
        "forbidden_checked": list(FORBIDDEN_IMPORTS),
        "forbidden_imported": forbidden,
    }


_FIRST_CALLS = """
import time
t0 = time.perf_counter()
import numpy as np
import rigidmotion as rm
t1 = time.perf_counter()
q = np.array([[0.5, 0.5, 0.5, 0.5]]); v = np.array([[1.0, 2.0, 3.0]])
R = rm.rotation_matrix_from_quat(q)
rm.quat_from_rotation_matrix(R); rm.quat_mul(q, q)
rm.rotation_matrix_from_rotvec(v); rm.rotvec_from_rotation_matrix(R); rm.quat_rotate(q, v)
t2 = time.perf_counter()
# a large batch: the parallel loops (compiled separately) when numba has several threads
q = np.tile(q, (8192, 1)); v = np.tile(v, (8192, 1)); R = rm.rotation_matrix_from_quat(q)
rm.quat_from_rotation_matrix(R); rm.quat_mul(q, q)
rm.rotation_matrix_from_rotvec(v); rm.rotvec_from_rotation_matrix(R); rm.quat_rotate(q, v)
t3 = time.perf_counter()
import json
print(json.dumps({"import_s": t1 - t0, "first_calls_s": t2 - t1, "first_large_calls_s": t3 - t2}))
"""


def run_compile(log, cache_dir):
    """First calls of the six tasks' functions in fresh processes, on the compiled path.

    Once with an empty numba cache (compiling every kernel the six calls use), then twice more
    with the cache that the first process wrote (loading the compiled kernels from disk).
    """
    log("compiled path: first-call times")
    env = dict(os.environ, NUMBA_CACHE_DIR=str(cache_dir), RIGIDMOTION_BACKEND="numba")
    runs = [json.loads(_python(_FIRST_CALLS, env)[1]) for _ in range(3)]
    return {
        "what": "the first call of each of the six tasks' functions on one item, in a fresh "
                "process; 'empty cache' compiles, 'cached' loads numba's on-disk cache; then "
                "the first calls on 8192 items (the parallel loops)",
        "empty_cache_first_calls_s": runs[0]["first_calls_s"],
        "cached_first_calls_s": min(r["first_calls_s"] for r in runs[1:]),
        "empty_cache_first_large_calls_s": runs[0]["first_large_calls_s"],
        "cached_first_large_calls_s": min(r["first_large_calls_s"] for r in runs[1:]),
        "import_rigidmotion_s": min(r["import_s"] for r in runs),
    }
