"""The hard cases of the six rotation tasks, as a data file for the C++ benchmark.

``bench.cpp`` measures the errors of rigidmotion's C++ kernels and of Eigen on the hard cases
of the Python benchmark: the inputs of ``rmbench.cases.make_hard_case`` (angles 0, 1e-12,
1e-8, pi - 1e-8 and pi about the fourteen axes, quaternions with w = 0, and -q of each) and
their references, evaluated in ``numpy.longdouble`` by ``tests/reference.py``. This script
writes them to ``hard_cases.tsv`` beside it, so that both benchmarks judge the same cases
against the same references and C++ needs no reference of its own.

Each item lists every output that counts as exact, as ``rmbench.accuracy.errors`` accepts
them: for matrix -> quaternion ``q`` and ``-q``; for matrix -> rotation vector the minimal
``r`` and, where its angle is within ``PI_WINDOW`` of pi, ``r - 2 pi r / |r|`` as well. The
error of an output is its largest absolute entry error against the nearest of them.

    python benchmarks/cpp/hard_cases.py          # rewrite hard_cases.tsv
    python benchmarks/cpp/hard_cases.py --check  # exit 1 if the file differs from the cases

The file's format: a line ``task <name> <items> <input values> <output values>`` opens each
task; then one line per item, tab-separated: the input values (float64, shortest round-trip
decimals), one field per accepted output (longdouble, shortest round-trip decimals), and
the case's label. Lines starting with ``#`` are comments.
"""

from __future__ import annotations

import argparse
import pathlib
import sys

import numpy as np

HERE = pathlib.Path(__file__).resolve().parent
sys.path.insert(0, str(HERE.parent))  # benchmarks/: the rmbench package

from rmbench.accuracy import PI_WINDOW  # noqa: E402
from rmbench.cases import LD, ROTATION_TASKS, make_hard_case  # noqa: E402

FILE = HERE / "hard_cases.tsv"


def _double(x) -> str:
    return repr(float(x))


def _long_double(x) -> str:
    return np.format_float_scientific(LD(x), unique=True, trim="-")


def accepted(task, reference):
    """Per item, every output that counts as exact (the reference first)."""
    reference = reference.reshape(len(reference), -1)
    if task == "m2q":
        return [[r, -r] for r in reference]
    if task == "m2rv":
        out = []
        for r in reference:
            t = np.sqrt(np.sum(r * r))
            near = t > LD(np.pi) - LD(PI_WINDOW)
            out.append([r, r - (2 * LD(np.pi)) * r / t] if near else [r])
        return out
    return [[r] for r in reference]


def text() -> str:
    """The contents of ``hard_cases.tsv``."""
    lines = ["# The hard cases of the benchmark's six rotation tasks for benchmarks/cpp/bench.cpp:",
             "# inputs (float64), the outputs accepted as exact (longdouble references of",
             "# tests/reference.py) and labels, from benchmarks/rmbench/cases.py.",
             "# Written by benchmarks/cpp/hard_cases.py; do not edit."]
    for task in ROTATION_TASKS:
        case = make_hard_case(task)
        inputs = np.concatenate([np.asarray(a, dtype=np.float64).reshape(len(a), -1)
                                 for a in case.inputs], axis=-1)
        outputs = accepted(task, case.reference)
        width = outputs[0][0].size
        lines.append(f"task {task} {len(inputs)} {inputs.shape[1]} {width}")
        for x, refs, label in zip(inputs, outputs, case.labels, strict=True):
            fields = [" ".join(map(_double, x))]
            fields += [" ".join(map(_long_double, r)) for r in refs]
            lines.append("\t".join([*fields, label]))
    return "\n".join(lines) + "\n"


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--check", action="store_true",
                        help="exit 1 if hard_cases.tsv differs from what the cases give")
    args = parser.parse_args()
    new = text()
    if args.check:
        if not FILE.exists() or FILE.read_text(encoding="utf-8") != new:
            print(f"{FILE.name} differs from the hard cases of rmbench: run "
                  "python benchmarks/cpp/hard_cases.py")
            return 1
        return 0
    FILE.write_text(new, encoding="utf-8")
    return 0


if __name__ == "__main__":
    sys.exit(main())
