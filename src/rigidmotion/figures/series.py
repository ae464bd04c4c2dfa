"""The figure of where a kernel switches from a closed form to its series.

For each :class:`rigidmotion.codegen.series.SmallArgument`, the two error models against the
argument on logarithmic axes: the truncation error of the series (rising) and the rounding
model of the closed form (falling), and the switch where they cross. Every curve comes from
the models, evaluated with mpmath, so the figure is the same on every machine.

This module imports matplotlib and sympy; only the notebooks use it.
"""

from __future__ import annotations

import matplotlib.pyplot as plt
import numpy as np

__all__ = ["plot_switches"]

FIGSIZE = (7.0, 4.5)


def plot_switches(ax=None, switches=None, *, low: float = 1e-6, high: float = 3.0,
                  points: int = 61):
    """Draw the error models of ``switches`` (a dict label -> SmallArgument) on ``ax``.

    Returns the figure. Solid lines: the rounding model of the closed form; dashed: the
    truncation error of the series; a dot at each switch. The y axis is the relative error,
    clipped below at 1e-20 (a series exact to 50 digits there).
    """
    if ax is None:
        _, ax = plt.subplots(figsize=FIGSIZE)
    xs = np.geomspace(low, high, points)
    colors = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    for k, (label, sw) in enumerate((switches or {}).items()):
        color = colors[k % len(colors)]
        truncation, rounding = sw.curves(xs)
        ax.loglog(xs, rounding, color=color, label=f"{label}: closed form (rounding model)")
        ax.loglog(xs, np.maximum(truncation, 1e-20), color=color, ls="--",
                  label=f"{label}: series of {sw.terms} terms (truncation)")
        ax.plot([sw.switch], [sw.error], "o", color=color)
        ax.annotate(f"switch {sw.switch:g}", (sw.switch, sw.error), xytext=(6, 6),
                    textcoords="offset points", color=color, fontsize=9)
    ax.axhline(2.0**-53, color="0.5", lw=0.8, ls=":")
    ax.set_ylim(1e-20, 1.0)
    ax.set_xlabel(r"argument $\theta$")
    ax.set_ylabel("relative error")
    ax.legend(fontsize=8, loc="upper center")
    return ax.figure
