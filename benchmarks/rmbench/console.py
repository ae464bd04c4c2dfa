"""The report printed at the end of a run (the book's tables are in ``benchmarks/report.py``)."""

from __future__ import annotations

from rmbench.accuracy import max_error
from rmbench.fmt import fmt_time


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


def print_targets(targets):
    for t in targets:
        where = f"N={t['n']}" if t["n"] is not None else ""
        print(f"target {t['task']:<7s}{where:<10s} {t['target']:<30s} "
              f"{t['value']:9.3g}  {'met' if t['met'] else 'NOT met'}")
