"""Figure helpers for the chapter "Rotation and pose from matched points".

Each function draws one figure from numbers and returns the
:class:`matplotlib.figure.Figure`; the notebook ends its cell with ``plt.show()``. This module
imports matplotlib and is therefore *not* imported by ``import rigidmotion``.
"""

from __future__ import annotations

import matplotlib.pyplot as plt
import numpy as np

__all__ = ["noise_figure", "registration_figure"]

FIGSIZE = (6.0, 4.5)
COLORS = {"a": "tab:blue", "b": "tab:red", "fit": "tab:green", "aux": "0.35"}


def noise_figure(noise, errors, slope, intercept):
    """Rotation error against the noise level, on log-log axes, with the fitted line.

    Parameters
    ----------
    noise : array, shape (k,)
        Standard deviations of the noise added to the points.
    errors : array, shape (k, m)
        Rotation errors (angles in radians) of ``m`` problems at each noise level.
    slope, intercept : float
        The fitted line ``log10(error) = slope * log10(noise) + intercept``.
    """
    fig, ax = plt.subplots(figsize=FIGSIZE)
    quartiles = np.quantile(errors, [0.25, 0.5, 0.75], axis=1)
    ax.fill_between(noise, quartiles[0], quartiles[2], color=COLORS["a"], alpha=0.25,
                    label="middle half of the problems")
    ax.loglog(noise, quartiles[1], "o", color=COLORS["a"], label="median rotation error")
    ax.loglog(noise, 10.0**intercept * noise**slope, "--", color=COLORS["aux"],
              label=f"fitted line, slope {slope:.2f}")
    ax.set_xlabel("standard deviation of the noise on the points")
    ax.set_ylabel("angle of $R_{true}^T R$ (rad)")
    ax.legend(loc="upper left")
    ax.grid(True, which="major", alpha=0.3)
    fig.tight_layout()
    return fig


def registration_figure(a, b, R, t, s=1.0):
    """A point cloud ``a``, its matched points ``b``, and ``s R a + t`` (before and after).

    Parameters
    ----------
    a, b : array, shape (n, 3)
        The matched points.
    R : array, shape (3, 3)
        The estimated active rotation; ``t`` (3,) the translation, ``s`` the scale.
    """
    a, b = np.asarray(a, dtype=float), np.asarray(b, dtype=float)
    moved = s * a @ np.asarray(R).T + t
    fig = plt.figure(figsize=(10.0, 4.5))
    for k, (title, first, label) in enumerate(
            [("before: a and b", a, "points a"), ("after: s R a + t and b", moved,
                                                  "s R a + t")]):
        ax = fig.add_subplot(1, 2, k + 1, projection="3d")
        ax.scatter(*b.T, s=18, facecolors="none", edgecolors=COLORS["b"], label="points b")
        ax.scatter(*first.T, s=6, color=COLORS["a"] if k == 0 else COLORS["fit"], label=label)
        for p, r in zip(first[::8], b[::8], strict=True):
            ax.plot(*np.stack([p, r]).T, color=COLORS["aux"], lw=0.6)
        ax.set_title(title)
        ax.set_xlabel("x")
        ax.set_ylabel("y")
        ax.set_zlabel("z")
        ax.legend(loc="upper left")
    fig.tight_layout()
    return fig
