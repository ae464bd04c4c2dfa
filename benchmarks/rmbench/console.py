"""The report printed at the end of a run (the book's tables are in ``benchmarks/report.py``)."""

from __future__ import annotations

from rmbench.accuracy import max_error
from rmbench.fmt import fmt_bytes, fmt_n, fmt_time
from rmbench.targets import missed


def print_report(timings, summary, accuracy, imports, info):
    print()
    print("Median time of one warm call; 'x' = time of the peer / time of rigidmotion "
          "(> 1: rigidmotion is faster); '/floor' = time / time of the floor; "
          "'~' = extrapolated from a smaller N (a Python loop per item).")
    for task, res in timings.items():
        print()
        print(f"== {task}: {res['title']}  ({res['bytes_per_item']} bytes per item) ==")
        for n in sorted(int(k) for k in res["floor"]["times"]):
            key = str(n)
            e = summary[task][key]
            print(f"  N = {n:<8d} rigidmotion {fmt_time(e['rigidmotion_s']):>9s} "
                  f"({e['rigidmotion_over_floor']:6.1f} /floor)   "
                  f"floor {fmt_time(e['floor_s']):>9s}")
            for r in res["variants"]:
                if r["library"] == "rigidmotion":
                    continue
                t = r["times"][key]
                mark = "~" if key in r["extrapolated"] else " "
                print(f"      {mark}{r['library'] + ' ' + r['variant']:<42s} {fmt_time(t):>9s} "
                      f"x{t / e['rigidmotion_s']:8.2f}  ({t / e['floor_s']:7.1f} /floor)")
    print()
    print("== accuracy: max error against the longdouble reference (random | hard cases) ==")
    for a in accuracy:
        cells = []
        for part in ("random", "hard"):
            r = a[part]
            if "exception" in r:
                cells.append(f"raises {r['exception'][:40]}")
            else:
                flag = " NaN" if r["nan"] else ""
                flag += " warn" if r["warnings"] else ""
                cells.append(f"{max_error(r):9.2e}{flag}")
        extra = ""
        if a["task"] == "m2rv" and "minimal" in a["hard"]:
            if a["hard"]["minimal"] and a["random"].get("minimal"):
                extra = "  minimal"
            else:
                eq = max(max_error({"max_error": a[k].get("max_error_equivalent")})
                         for k in ("random", "hard"))
                extra = f"  NOT minimal (error against the equivalent form: {eq:.2e})"
        print(f"  {a['task']:<7s} {a['library'] + ' ' + a['variant']:<44s} "
              f"{cells[0]:>16s} | {cells[1]:<16s}{extra}")
    print()
    print(f"== import: 'import rigidmotion' - 'import numpy' = "
          f"{imports['rigidmotion_minus_numpy_s'] * 1e3:.1f} ms (subprocess medians); "
          "after numpy, in process: " + ", ".join(
              f"{k} {v * 1e3:.1f} ms" for k, v in imports["after_numpy_in_process_s"].items()))
    print(f"   rigidmotion imports {len(imports['rigidmotion_modules'])} modules of its own "
          f"and {imports['rigidmotion_other_top_level_modules'] or 'nothing else'}; forbidden "
          f"({', '.join(imports['forbidden_checked'])}) imported: "
          f"{imports['forbidden_imported'] or 'none'}")
    missing = [k for k, e in info.items() if not e["installed"]]
    if missing:
        print(f"   not installed, skipped: {', '.join(missing)}")


def verdict(t) -> str:
    """A target's state as printed: met, MISSED, not measured; '(info)' for information."""
    if t["info"]:
        return "(info)" if t["met"] is None else f"(info: {'met' if t['met'] else 'not met'})"
    return "not measured" if t["met"] is None else "met" if t["met"] else "MISSED"


def fmt_value(value) -> str:
    return "-" if value is None else f"{value:.3g}"


def target_line(t) -> str:
    where = f"N={fmt_n(t['n'])}" if t["n"] is not None else ""
    task = {"absolute_orientation": "abs_orient"}.get(t["task"], t["task"])
    return (f"{task:<10s} {where:<8s} {t['target']:<50s} {fmt_value(t['value']):>9s}  "
            f"{verdict(t)}")


def print_targets(targets, title="targets"):
    """Every target, one a line, then the missed ones again (or that none was missed)."""
    print(f"== {title} (value: a speed-up, > 1 faster; a ratio to the floor or to the "
          "output; seconds; a count) ==")
    for t in targets:
        print("  " + target_line(t))
    gone = missed(targets)
    print(f"  {len(gone)} of {sum(not t['info'] for t in targets)} targets missed or not "
          "measured" + (":" if gone else "."))
    for t in gone:
        print("  MISSED: " + target_line(t))


def print_memory(memory):
    print()
    print(f"== memory: peak traced bytes of one call over its output's bytes "
          f"(N = {fmt_n(memory['n'])}) ==")
    for r in memory["rows"]:
        print(f"  {r['call']:<58s} peak {fmt_bytes(r['peak_bytes']):>9s}  output "
              f"{fmt_bytes(r['output_bytes']):>9s}  {r['peak_over_output']:5.2f}x  "
              f"(allowance {fmt_bytes(r['allowance_bytes'])})")


def print_first_call(first_call):
    print()
    print("== first call: import rigidmotion + one call of each of the six functions, fresh "
          "process ==")
    print(f"   COMPILE_MIN = {first_call['compile_min']}, PARALLEL = {first_call['parallel']}; "
          f"import numba alone (after numpy): {fmt_time(first_call['import_numba_s'] or 0)}")
    for r in first_call["rows"]:
        print(f"  {r['mode']:<8s} {r['batch']:<9s} N={r['n']:<6d} cold "
              f"{fmt_time(r['cold']['total_s']):>9s}  warm {fmt_time(r['warm']['total_s']):>9s}"
              f"  (import {fmt_time(r['warm']['import_s'])}); numba imported: "
              f"{r['cold']['numba_imported'] or r['warm_numba_imported']}")
