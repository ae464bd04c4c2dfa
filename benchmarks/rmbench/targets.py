"""The summary of a run (each library's fastest path against rigidmotion's) and the targets.

Every target is a ratio of times measured in the same run (rigidmotion against a peer, or
against the floor), or an error, or the import cost; ``met`` says whether it holds.
"""

from __future__ import annotations

import math

from rmbench.accuracy import max_error
from rmbench.cases import TASKS


def fastest(rows, library, n):
    best = None
    for r in rows:
        if r["library"] == library and str(n) in r["times"]:
            if best is None or r["times"][str(n)] < best["times"][str(n)]:
                best = r
    return best


# Targets of the compiled path at N = 1e6: ahead of every peer on every task, and within these
# multiples of the memory-bandwidth floor.
COMPILED_FLOOR_TARGETS = {"q2m": 2.0, "m2q": 2.0, "mul": 2.0, "rotate": 2.0,
                          "rv2m": 7.0, "m2rv": 7.0}


def summarise(timings, accuracy, sizes, rm_backend="numpy"):
    out = {}
    for task, res in timings.items():
        rows = res["variants"]
        libs = list(dict.fromkeys(r["library"] for r in rows))
        per_n = {}
        for n in sizes:
            key = str(n)
            t_rm = fastest(rows, "rigidmotion", n)["times"][key]
            entry = {"rigidmotion_s": t_rm, "floor_s": res["floor"]["times"][key],
                     "rigidmotion_over_floor": t_rm / res["floor"]["times"][key],
                     "peers": {}}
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
    targets = []
    big = str(max(sizes))
    for task in TASKS:
        e = out[task][big]
        n = max(sizes)
        if rm_backend == "numba":
            if "fastest_peer" in e:
                s = e["fastest_peer"]["speedup"]
                # the product: "at least level" with numpy-quaternion, within 5 %
                need = 1 / 1.05 if task == "mul" else 1.0
                name = ("compiled: level with the fastest peer" if task == "mul"
                        else "compiled: ahead of every peer")
                targets.append({"task": task, "n": n, "target": name, "value": s,
                                "met": s >= need})
            limit = COMPILED_FLOOR_TARGETS[task]
            r = e["rigidmotion_over_floor"]
            targets.append({"task": task, "n": n,
                            "target": f"compiled: within {limit:g}x of the floor",
                            "value": r, "met": r <= limit})
        else:
            if "scipy" in e["peers"]:
                s = e["peers"]["scipy"]["speedup_vs_default"]
                targets.append({"task": task, "n": n, "target": "faster than scipy default",
                                "value": s, "met": s > 1.0})
            if task == "q2m" and "fastest_peer" in e:
                s = e["fastest_peer"]["speedup"]
                targets.append({"task": task, "n": n, "target": "within 1.2x of fastest peer",
                                "value": s, "met": s >= 1 / 1.2})
            if task in ("m2q", "rv2m", "m2rv", "rotate") and "fastest_peer" in e:
                s = e["fastest_peer"]["speedup"]
                targets.append({"task": task, "n": n, "target": "no slower than fastest peer",
                                "value": s, "met": s >= 1.0})
        one = out[task].get("1")
        if one is not None and "scipy" in one["peers"]:
            s = one["peers"]["scipy"]["speedup_vs_default"]
            targets.append({"task": task, "n": 1, "target": "N=1 no slower than scipy",
                            "value": s, "met": s >= 1.0})
    worst = max((max(max_error(a["random"]), max_error(a["hard"]))
                 for a in accuracy if a["library"] == "rigidmotion"), default=math.nan)
    targets.append({"task": "all", "n": None, "target": "accuracy within 3e-15",
                    "value": worst, "met": worst <= 3e-15})
    return out, targets


# ``import rigidmotion`` may cost this much more than ``import numpy`` (subprocess medians).
IMPORT_BUDGET_S = 0.040


def import_target(imports):
    """The import target: within IMPORT_BUDGET_S of numpy, and no forbidden module."""
    extra = imports["rigidmotion_minus_numpy_s"]
    return {"task": "import", "n": None,
            "target": f"within {IMPORT_BUDGET_S * 1e3:.0f} ms of numpy, no forbidden module",
            "value": extra,
            "met": extra <= IMPORT_BUDGET_S and not imports["forbidden_imported"]}
