"""Figures of the chapter "Euclidean, similarity, affine and projective transforms".

Drawing helpers only (matplotlib); the book's notebook builds the transforms and calls these.
"""

from __future__ import annotations

import itertools

import matplotlib.pyplot as plt
import numpy as np
from mpl_toolkits.mplot3d.art3d import Poly3DCollection

__all__ = ["apply_homogeneous", "plot_cube_images", "unit_cube"]

# The six faces of the unit cube as lists of corner indices (corner k has coordinates the bits
# of k: x = k & 1, y = k >> 1 & 1, z = k >> 2 & 1), each listed around its boundary.
_FACES = [(0, 1, 3, 2), (4, 5, 7, 6), (0, 1, 5, 4), (2, 3, 7, 6), (0, 2, 6, 4), (1, 3, 7, 5)]


def unit_cube():
    """Corners (8, 3) and edges (12 index pairs) of the unit cube [0, 1]^3."""
    corners = np.array([[k & 1, k >> 1 & 1, k >> 2 & 1] for k in range(8)], dtype=float)
    edges = [(i, j) for i, j in itertools.combinations(range(8), 2)
             if np.sum(np.abs(corners[i] - corners[j])) == 1]
    return corners, edges


def apply_homogeneous(T, points):
    """Apply a 4x4 homogeneous matrix to points (n, 3), dividing by the last coordinate."""
    T = np.asarray(T, dtype=float)
    h = np.asarray(points, dtype=float) @ T[:3, :3].T + T[:3, 3]
    w = np.asarray(points, dtype=float) @ T[3, :3] + T[3, 3]
    return h / w[:, None]


def plot_cube_images(transforms, limits=(-0.5, 2.5), figsize=(10.0, 9.5)):
    """The unit cube (grey, dashed) and its image (coloured) under each transform.

    Parameters
    ----------
    transforms : dict of str to array, shape (4, 4)
        Title of each panel -> homogeneous matrix; up to four panels, on a 2x2 grid.
    limits : (float, float)
        Common axis limits, so that the panels can be compared.
    figsize : (float, float)
        Figure size in inches.

    Returns
    -------
    matplotlib.figure.Figure
    """
    corners, edges = unit_cube()
    fig = plt.figure(figsize=figsize)
    colours = ["tab:blue", "tab:green", "tab:orange", "tab:red"]
    for n, ((title, T), colour) in enumerate(zip(transforms.items(), colours, strict=False)):
        ax = fig.add_subplot(2, 2, n + 1, projection="3d")
        image = apply_homogeneous(T, corners)
        for i, j in edges:
            ax.plot(*corners[[i, j]].T, color="0.55", linestyle="--", linewidth=1.0)
            ax.plot(*image[[i, j]].T, color=colour, linewidth=2.0)
        faces = [image[list(face)] for face in _FACES]
        ax.add_collection3d(Poly3DCollection(faces, facecolor=colour, alpha=0.15,
                                             edgecolor="none"))
        ax.scatter(*image[0], color="black", s=20)  # the image of the corner at the origin
        ax.set_title(title, fontsize=13)
        for setter, label in zip((ax.set_xlabel, ax.set_ylabel, ax.set_zlabel), "xyz",
                                 strict=True):
            setter(label, fontsize=11)
        ax.set_xlim(*limits)
        ax.set_ylim(*limits)
        ax.set_zlim(*limits)
        ax.set_box_aspect((1, 1, 1))
        ax.view_init(elev=22, azim=-58)
        ax.tick_params(labelsize=9)
    fig.tight_layout()
    return fig
