"""Figures of the chapter "From Eigen to NumPy".

Drawing helpers only (matplotlib); the book's notebook solves the linear systems, measures the
errors and calls these.
"""

from __future__ import annotations

import matplotlib.pyplot as plt
import numpy as np
from matplotlib.ticker import NullFormatter

__all__ = ["plot_solver_errors"]

_COLOURS = ["tab:blue", "tab:orange", "tab:green", "tab:red", "tab:purple"]


def plot_solver_errors(forward, backward, methods, sizes, libraries, figsize=(11.0, 4.6),
                       ylims=((1e-4, 3.0), (0.1, 4.0))):
    """Forward and backward errors of several linear solvers, on a logarithmic scale.

    Parameters
    ----------
    forward, backward : dict of (str, str, int) to float
        ``(method, library, size) -> error``, already scaled (for example the forward error
        divided by ``cond(A) * eps`` and the backward error divided by ``eps``), so that one
        panel can hold every size.
    methods : sequence of str
        The methods, one position on the horizontal axis each, in this order.
    sizes : sequence of int
        The sizes ``N``, one colour each.
    libraries : (str, str)
        The two libraries: the first is drawn with filled markers, the second with hollow ones.
    figsize : (float, float)
        Figure size in inches.
    ylims : ((float, float), (float, float))
        Limits of the vertical axes of the two panels.

    Returns
    -------
    matplotlib.figure.Figure
    """
    fig, axes = plt.subplots(1, 2, figsize=figsize, sharex=True)
    panels = [(axes[0], forward, r"forward error / ($\kappa(A)\,\varepsilon$)"),
              (axes[1], backward, r"backward error / $\varepsilon$")]
    x = np.arange(len(methods))
    width = 0.8 / (len(sizes) * len(libraries))
    for (ax, data, ylabel), ylim in zip(panels, ylims, strict=True):
        for s, (size, colour) in enumerate(zip(sizes, _COLOURS, strict=False)):
            for lib_index, library in enumerate(libraries):
                offset = (s * len(libraries) + lib_index + 0.5) * width - 0.4
                values = [data[method, library, size] for method in methods]
                filled = lib_index == 0
                ax.scatter(x + offset, values, s=55, marker="o" if filled else "s",
                           facecolors=colour if filled else "none", edgecolors=colour,
                           linewidths=1.6, label=f"N = {size}, {library}")
        ax.set_yscale("log")
        ax.set_ylim(*ylim)
        ax.yaxis.set_minor_formatter(NullFormatter())
        ax.set_ylabel(ylabel, fontsize=12)
        ax.axhline(1.0, color="0.4", linestyle="--", linewidth=1.0)
        ax.set_xticks(x)
        ax.set_xticklabels(methods, rotation=30, ha="right", fontsize=11)
        ax.tick_params(axis="y", labelsize=11)
        ax.grid(True, which="major", axis="y", alpha=0.3)
    axes[0].set_title("Forward error, relative to the bound", fontsize=12)
    axes[1].set_title("Backward error (normwise)", fontsize=12)
    handles, labels = axes[1].get_legend_handles_labels()
    fig.legend(handles, labels, loc="lower center", ncol=len(sizes), fontsize=11,
               frameon=False, bbox_to_anchor=(0.5, -0.02))
    fig.tight_layout(rect=(0.0, 0.12, 1.0, 1.0))
    return fig
