"""Figures of the chapter "Poses as a Lie group: SE(3)".

Drawing helpers only (matplotlib); the book's notebook computes the poses and calls these.
"""

from __future__ import annotations

import matplotlib.pyplot as plt
import numpy as np

__all__ = ["plot_screw_motion"]

_AXIS_COLOURS = ("tab:red", "tab:green", "tab:blue")


def plot_screw_motion(poses, *, axis_point=None, axis_direction=None, length=0.35,
                      figsize=(7.0, 6.0), limits=None):
    """The frames of a one-parameter family of poses (n, 4, 4) and the path of their origin.

    Each pose is drawn as its three unit axes (x red, y green, z blue) scaled by ``length``
    at its translation; the origins are joined by a grey curve. ``axis_point`` and
    ``axis_direction`` (3-vectors), if given, draw the screw axis as a dashed line.

    Returns
    -------
    matplotlib.figure.Figure
    """
    poses = np.asarray(poses, dtype=float)
    fig = plt.figure(figsize=figsize)
    ax = fig.add_subplot(1, 1, 1, projection="3d")
    origins = poses[:, :3, 3]
    ax.plot(*origins.T, color="0.5", linewidth=1.5)
    for k, T in enumerate(poses):
        width = 2.2 if k in (0, len(poses) - 1) else 1.0
        for j, colour in enumerate(_AXIS_COLOURS):
            tip = T[:3, 3] + length * T[:3, j]
            ax.plot(*np.stack([T[:3, 3], tip]).T, color=colour, linewidth=width)
    if axis_point is not None and axis_direction is not None:
        p = np.asarray(axis_point, dtype=float)
        d = np.asarray(axis_direction, dtype=float)
        d = d / np.linalg.norm(d)
        extent = np.ptp(origins, axis=0).max() + 1.0
        line = np.stack([p - extent * d, p + extent * d])
        ax.plot(*line.T, color="black", linestyle="--", linewidth=1.0)
    if limits is not None:
        ax.set_xlim(*limits)
        ax.set_ylim(*limits)
        ax.set_zlim(*limits)
    ax.set_box_aspect((1, 1, 1))
    for setter, label in zip((ax.set_xlabel, ax.set_ylabel, ax.set_zlabel), "xyz",
                             strict=True):
        setter(label)
    ax.view_init(elev=20, azim=-60)
    fig.tight_layout()
    return fig
