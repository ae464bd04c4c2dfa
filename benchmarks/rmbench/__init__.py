"""The benchmark of rigidmotion against its peers, one concern per module.

``benchmarks/run.py`` is the command line; it calls these in order:

=============  ==============================================================================
module         what it holds
=============  ==============================================================================
peers          each library's adapters (the public calls, as a user writes them) and loading
cases          the nine tasks, their random and hard inputs, and the references of each case
motion         the three tasks of rigid motions: inputs, hard cases, references (mpmath)
verify         every adapter checked against the reference and rigidmotion before any timing
harness        the timing loop (median of warm samples) and the memory-bandwidth floor
accuracy       the errors of every adapter on random and hard cases
startup        import cost, and the first (compiling) calls of the compiled path
overhead       the per-call cost of validation at N = 1
machine        the machine and the rigidmotion source measured
targets        the summary of the timings against the peers, and the targets
console        the report printed at the end of a run
fmt            the formatting of durations and sizes, shared with ``benchmarks/report.py``
cpp            the C++ benchmark's file and targets (``benchmarks/cpp``; not called by run.py)
=============  ==============================================================================

The extended-precision references are not here: they live in ``tests/reference.py``, shared
with the unit tests (its docstring says why there), and ``cases`` imports them.
"""

from __future__ import annotations

import pathlib

# The repository: rmbench is benchmarks/rmbench.
ROOT = pathlib.Path(__file__).resolve().parents[2]
