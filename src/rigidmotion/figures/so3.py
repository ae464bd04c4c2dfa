"""Figure helpers for the chapter "Rotations as a Lie group: SO(3)" (book/lie_so3.ipynb).

This module imports matplotlib and is therefore *not* imported by ``import rigidmotion``.
"""

from __future__ import annotations

import matplotlib.pyplot as plt
import numpy as np

__all__ = ["bch_error_figure"]

FIGSIZE = (6.0, 4.0)


def bch_error_figure(sizes, errors):
    """The error of the first-order BCH formula against the size of the perturbation.

    ``sizes`` are the norms of the perturbations, ``errors`` a dict label -> the largest
    error at each size. A dotted line of slope 2 through the last point of the first curve
    shows the expected second order. Returns the figure.
    """
    fig, ax = plt.subplots(figsize=FIGSIZE)
    sizes = np.asarray(sizes, dtype=float)
    for label, err in errors.items():
        ax.loglog(sizes, err, "o-", label=f"{label} perturbation")
    first = np.asarray(next(iter(errors.values())), dtype=float)
    ax.loglog(sizes, first[-1] * (sizes / sizes[-1]) ** 2, ":", color="0.4",
              label="slope 2")
    ax.set_xlabel(r"$\|\delta\|$")
    ax.set_ylabel("largest error of the first-order formula")
    ax.legend(fontsize=9)
    fig.tight_layout()
    return fig
