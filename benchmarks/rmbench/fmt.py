"""How durations, sizes in bytes and batch sizes are written, in the console report and in
the book's tables."""

from __future__ import annotations

import math


def fmt_time(t: float) -> str:
    """A duration with three significant digits and a unit: ``'12.3 us'``, ``'1.5 s'``."""
    for unit, scale in (("s", 1.0), ("ms", 1e-3), ("us", 1e-6), ("ns", 1e-9)):
        if t >= scale:
            return f"{t / scale:.3g} {unit}"
    return f"{t / 1e-9:.3g} ns"


def fmt_n(n: int) -> str:
    """A batch size: ``1``, ``1e3``, ``1e6``; other sizes as they are."""
    return "1" if n == 1 else f"1e{round(math.log10(n))}" if 10 ** round(math.log10(n)) == n \
        else str(n)


def fmt_bytes(b: float) -> str:
    """A size in bytes with three significant digits: ``'22.9 MB'``, ``'640 kB'``."""
    for unit, scale in (("GB", 1e9), ("MB", 1e6), ("kB", 1e3)):
        if b >= scale:
            return f"{b / scale:.3g} {unit}"
    return f"{b:.0f} B"
