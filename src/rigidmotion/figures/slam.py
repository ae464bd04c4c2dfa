"""Figures of the chapter "The SLAM problem" (notes chapter 1, figures 1.1 and 1.2).

Drawing helpers only (matplotlib); the book's notebook simulates the robot and calls these.
Every figure is drawn from numbers and returned; the notebook ends its cell with ``plt.show()``.
Labels are in English only: the Chinese terms are given in the text, since the book's build
has no CJK font.
"""

from __future__ import annotations

import matplotlib.pyplot as plt
import numpy as np
from matplotlib.patches import FancyArrowPatch, FancyBboxPatch

__all__ = [
    "bearing_quadrant_figure",
    "pipeline_figure",
    "slam_graph_figure",
    "trajectory_figure",
]

FONTSIZE = 12
COLORS = {"true": "tab:blue", "dead": "tab:red", "landmark": "black", "ray": "tab:green",
          "box": "#e8eef7", "edge": "#34495e", "loop": "tab:orange"}


def _box(ax, xy, text, width, height, color=None):
    """A rounded box centred at ``xy``; returns its (left, right, bottom, top) edges."""
    x, y = xy
    ax.add_patch(FancyBboxPatch((x - width / 2, y - height / 2), width, height,
                                boxstyle="round,pad=0.02,rounding_size=0.08",
                                facecolor=color or COLORS["box"], edgecolor=COLORS["edge"],
                                linewidth=1.5))
    ax.text(x, y, text, ha="center", va="center", fontsize=FONTSIZE)
    return x - width / 2, x + width / 2, y - height / 2, y + height / 2


def _arrow(ax, start, end, color=None, text=None, text_offset=(0.0, 0.12), **kw):
    ax.add_patch(FancyArrowPatch(start, end, arrowstyle="-|>", mutation_scale=18,
                                 linewidth=1.6, color=color or COLORS["edge"], **kw))
    if text:
        mid = (np.asarray(start) + np.asarray(end)) / 2 + np.asarray(text_offset)
        ax.text(*mid, text, ha="center", va="bottom", fontsize=FONTSIZE - 1,
                color=color or COLORS["edge"], style="italic")


def _polyline_arrow(ax, points, color):
    """Straight segments through ``points`` with an arrow head on the last one."""
    points = np.asarray(points, dtype=float)
    ax.plot(points[:-1, 0], points[:-1, 1], color=color, linewidth=1.6,
            solid_capstyle="butt")
    _arrow(ax, points[-2], points[-1], color=color)


def pipeline_figure(figsize=(12.0, 3.7)):
    """Block diagram of the classic visual SLAM pipeline (notes figure 1.1).

    Sensor data feed the front end (visual odometry) and loop closure detection; both feed the
    back end, whose optimised trajectory is used for mapping.
    """
    fig, ax = plt.subplots(figsize=figsize)
    w, h, top, bottom, pitch = 2.1, 0.95, 2.2, 0.45, 3.3
    xs = [1.05 + pitch * n for n in range(4)]
    names = ["sensor", "vo", "back", "map"]
    texts = ["Sensor data\n(camera, IMU, ...)", "Visual odometry\n(front end)",
             "Back-end\noptimisation", "Mapping"]
    boxes = {name: _box(ax, (x, top), text, w, h) for name, x, text in zip(names, xs, texts,
                                                                           strict=True)}
    loop_x = (xs[1] + xs[2]) / 2
    boxes["loop"] = _box(ax, (loop_x, bottom), "Loop closure\ndetection", w, h,
                         color="#fdebd0")
    gap = 0.06
    for a, b, label in [("sensor", "vo", "images"), ("vo", "back", "poses"),
                        ("back", "map", "trajectory")]:
        _arrow(ax, (boxes[a][1] + gap, top), (boxes[b][0] - gap, top), text=label,
               text_offset=(0.0, 0.08))
    _polyline_arrow(ax, [(xs[0], boxes["sensor"][2] - gap), (xs[0], bottom),
                         (boxes["loop"][0] - gap, bottom)], COLORS["loop"])
    _polyline_arrow(ax, [(boxes["loop"][1] + gap, bottom), (xs[2], bottom),
                         (xs[2], boxes["back"][2] - gap)], COLORS["loop"])
    ax.text(xs[2] + 0.12, (bottom + boxes["back"][2]) / 2, "loop\nconstraints", ha="left",
            va="center", fontsize=FONTSIZE - 1, color=COLORS["loop"], style="italic")
    ax.text(xs[0] + 0.12, (bottom + boxes["sensor"][2]) / 2, "images", ha="left",
            va="center", fontsize=FONTSIZE - 1, color=COLORS["loop"], style="italic")
    ax.set_xlim(-0.15, xs[-1] + w / 2 + 0.15)
    ax.set_ylim(-0.2, 2.9)
    ax.set_aspect("equal")
    ax.axis("off")
    ax.set_title("The classic visual SLAM pipeline", fontsize=FONTSIZE + 2)
    fig.tight_layout()
    return fig


def bearing_quadrant_figure(offsets, printed, correct, figsize=(6.6, 7.0)):
    """Landmarks around a robot at the origin, with the direction each bearing formula gives.

    Parameters
    ----------
    offsets : array, shape (n, 2)
        Landmark positions relative to the robot (heading 0).
    printed, correct : array, shape (n,)
        Bearings from the printed formula (arctan of a ratio) and from atan2.

    Each landmark (star) gets a solid green arrow along the atan2 bearing and a dashed red one
    along the printed bearing, both as long as the range; a red circle marks where the printed
    bearing would put the landmark when it is wrong.
    """
    offsets = np.asarray(offsets, dtype=float)
    fig, ax = plt.subplots(figsize=figsize)
    ax.axhline(0, color="0.85", linewidth=0.8, zorder=0)
    ax.axvline(0, color="0.85", linewidth=0.8, zorder=0)
    for n, (d, a, b) in enumerate(zip(offsets, printed, correct, strict=True)):
        r = np.linalg.norm(d)
        good = np.array([np.cos(b), np.sin(b)]) * r
        ax.annotate("", good * 0.93, (0, 0), arrowprops={
            "arrowstyle": "-|>", "color": COLORS["ray"], "linewidth": 3.0, "alpha": 0.7})
        ax.plot(*d, marker="*", markersize=15, color=COLORS["landmark"], zorder=4)
        ax.annotate(f"{n}", d, d * 1.1 + [-0.06, -0.06], fontsize=FONTSIZE)
        bad = np.array([np.cos(a), np.sin(a)]) * r
        ax.plot([0, bad[0]], [0, bad[1]], color=COLORS["dead"], linewidth=1.6,
                linestyle="--", zorder=3)
        if not np.allclose(bad, d):
            ax.plot(*bad, marker="o", markersize=10, markerfacecolor="none",
                    markeredgecolor=COLORS["dead"], markeredgewidth=2.0, zorder=4)
    ax.plot(0, 0, marker="o", markersize=10, color=COLORS["true"], zorder=5)
    ax.plot([], [], color=COLORS["ray"], linewidth=3.0, alpha=0.7, label="atan2")
    ax.plot([], [], color=COLORS["dead"], linewidth=1.6, linestyle="--", marker="o",
            markerfacecolor="none", label="arctan of the ratio (1.7)")
    ax.plot([], [], color=COLORS["landmark"], marker="*", markersize=12, linestyle="none",
            label="landmark")
    lim = 1.3 * np.max(np.abs(offsets))
    ax.set_xlim(-lim, lim)
    ax.set_ylim(-lim, lim)
    ax.set_aspect("equal")
    ax.set_xlabel("$y_1 - x_1$", fontsize=FONTSIZE)
    ax.set_ylabel("$y_2 - x_2$", fontsize=FONTSIZE)
    ax.legend(fontsize=FONTSIZE - 1, loc="upper center", bbox_to_anchor=(0.5, -0.11), ncol=3,
              frameon=False)
    ax.set_title("Bearing of each landmark from a robot at the origin", fontsize=FONTSIZE + 1)
    ax.tick_params(labelsize=FONTSIZE - 1)
    fig.tight_layout()
    return fig


def _heading_marks(ax, path, color, every):
    for x in path[::every]:
        ax.arrow(x[0], x[1], 0.7 * np.cos(x[2]), 0.7 * np.sin(x[2]), width=0.05,
                 head_width=0.3, length_includes_head=True, color=color, zorder=3)


def trajectory_figure(true_path, dead_reckoned, landmarks, observations, ray_every=6,
                      figsize=(12.0, 6.2)):
    """True and dead-reckoned paths among landmarks, with the range-bearing observations.

    Parameters
    ----------
    true_path, dead_reckoned : array, shape (K + 1, 3)
        Poses [x1, x2, theta] for k = 0..K.
    landmarks : array, shape (N, 2)
        True landmark positions.
    observations : list of (k, j, r, phi)
        Measured range and bearing (relative to the heading) of landmark j at step k.
    ray_every : int
        Draw the observation rays of every ``ray_every``-th step only, to keep it readable.

    Left: the rays drawn from the true poses land near the landmarks (only sensor noise).
    Right: the same measurements drawn from the dead-reckoned poses, the map that odometry
    alone would build; its points drift away as the pose error accumulates.
    """
    fig, axes = plt.subplots(1, 2, figsize=figsize, sharex=True, sharey=True)
    titles = ["Observations from the true poses", "The same observations, dead-reckoned"]
    for ax, poses, title in zip(axes, (true_path, dead_reckoned), titles, strict=True):
        points = []
        for k, _j, r, phi in observations:
            x = poses[k]
            p = x[:2] + r * np.array([np.cos(x[2] + phi), np.sin(x[2] + phi)])
            points.append(p)
            if k % ray_every == 0:
                ax.plot([x[0], p[0]], [x[1], p[1]], color=COLORS["ray"], linewidth=0.8,
                        alpha=0.7)
        points = np.array(points)
        ax.scatter(points[:, 0], points[:, 1], s=9, color=COLORS["ray"], alpha=0.6,
                   label="observed landmark")
        ax.plot(true_path[:, 0], true_path[:, 1], color=COLORS["true"], linewidth=2.0,
                label="true path")
        if poses is dead_reckoned:
            ax.plot(dead_reckoned[:, 0], dead_reckoned[:, 1], color=COLORS["dead"],
                    linewidth=2.0, linestyle="--", label="dead-reckoned path")
        _heading_marks(ax, poses, COLORS["dead"] if poses is dead_reckoned else COLORS["true"],
                       ray_every)
        ax.scatter(landmarks[:, 0], landmarks[:, 1], marker="*", s=160, color=COLORS["landmark"],
                   label="true landmark", zorder=4)
        ax.plot(*true_path[0, :2], marker="s", markersize=9, color="black", zorder=5,
                linestyle="none", label="start $x_0$")
        ax.set_title(title, fontsize=FONTSIZE + 1)
        ax.set_xlabel("$x_1$", fontsize=FONTSIZE)
        ax.set_aspect("equal")
        ax.tick_params(labelsize=FONTSIZE - 1)
    axes[0].set_ylabel("$x_2$", fontsize=FONTSIZE)
    handles, labels = axes[1].get_legend_handles_labels()
    fig.legend(handles, labels, loc="lower center", ncol=5, fontsize=FONTSIZE - 1,
               frameon=False)
    fig.tight_layout(rect=(0.0, 0.07, 1.0, 1.0))
    return fig


def slam_graph_figure(n_steps, observed, figsize=(11.0, 5.0)):
    """The SLAM problem as a graph (in the spirit of notes figure 1.2).

    Poses :math:`x_0 \\dots x_K` form a chain whose links are the motion equations with the
    inputs :math:`u_k`; each observation :math:`z_{k,j}` (a small square) links pose
    :math:`x_k` to landmark :math:`y_j`. The poses :math:`x_1 \\dots x_K` and the landmarks are
    the unknowns, :math:`u` and :math:`z` the data, and :math:`x_0` is given.

    Parameters
    ----------
    n_steps : int
        Number of steps K; poses :math:`x_0 \\dots x_K` are drawn.
    observed : iterable of (k, j)
        The set :math:`O` of (step, landmark) pairs, with 1 <= k <= K.
    """
    observed = sorted({(int(k), int(j)) for k, j in observed})
    px = np.arange(n_steps + 1) * 2.0
    js = sorted({j for _, j in observed})
    # the landmarks spread evenly above the observed poses, in increasing order
    first = min(k for k, _ in observed)
    lx = dict(zip(js, np.linspace(px[first], px[-1], len(js)) if len(js) > 1
                  else [px[-1] / 2], strict=True))
    ly = 2.6
    fig, ax = plt.subplots(figsize=figsize)
    placed = []
    for k, j in observed:
        ax.plot([px[k], lx[j]], [0, ly], color=COLORS["ray"], linewidth=1.5, zorder=1)
        # the square (and its label) goes at the first point along the link that is clear of
        # the squares already drawn, where links cross
        for t in (0.5, 0.38, 0.62, 0.28, 0.72):
            sq = np.array([(1 - t) * px[k] + t * lx[j], t * ly])
            if all(np.hypot(*(sq - other)) > 0.9 for other in placed):
                break
        placed.append(sq)
        ax.plot(*sq, marker="s", markersize=8, color=COLORS["ray"], zorder=2)
        ax.text(sq[0] + 0.12, sq[1], f"$z_{{{k},{j}}}$", fontsize=FONTSIZE - 1,
                color=COLORS["ray"], ha="left", va="center", zorder=2)
    for k in range(1, n_steps + 1):
        ax.annotate("", (px[k] - 0.34, 0), (px[k - 1] + 0.34, 0),
                    arrowprops={"arrowstyle": "-|>", "color": COLORS["true"], "linewidth": 1.8})
        ax.text((px[k] + px[k - 1]) / 2, -0.2, f"$u_{{{k}}}$", ha="center", va="top",
                fontsize=FONTSIZE, color=COLORS["true"])
    for k in range(n_steps + 1):
        face = "#d6e4f0" if k == 0 else "white"
        ax.add_patch(plt.Circle((px[k], 0), 0.34, facecolor=face, edgecolor=COLORS["true"],
                                linewidth=2.0, zorder=3))
        ax.text(px[k], 0, f"$x_{{{k}}}$", ha="center", va="center", fontsize=FONTSIZE + 1,
                zorder=4)
    ax.text(px[0], -0.5, "given", ha="center", va="top", fontsize=FONTSIZE - 1,
            color=COLORS["true"], style="italic")
    for j in js:
        ax.add_patch(plt.Circle((lx[j], ly), 0.34, facecolor="#f2f2f2", edgecolor="black",
                                linewidth=2.0, zorder=3))
        ax.text(lx[j], ly, f"$y_{{{j}}}$", ha="center", va="center", fontsize=FONTSIZE + 1,
                zorder=4)
    ax.plot([], [], color=COLORS["true"], linewidth=1.8,
            label="motion: $x_k = f(x_{k-1}, u_k, w_k)$")
    ax.plot([], [], color=COLORS["ray"], marker="s", linewidth=1.5,
            label="observation: $z_{k,j} = h(y_j, x_k, v_{k,j})$, $(k, j) \\in O$")
    ax.legend(fontsize=FONTSIZE - 1, loc="upper center", bbox_to_anchor=(0.5, 0.0), ncol=2,
              frameon=False)
    ax.set_xlim(min(px[0], min(lx.values())) - 0.6, max(px[-1], max(lx.values())) + 0.9)
    ax.set_ylim(-0.9, ly + 0.7)
    ax.set_aspect("equal")
    ax.axis("off")
    ax.set_title("Unknown poses $x_k$ and landmarks $y_j$, linked by the data $u_k$, $z_{k,j}$",
                 fontsize=FONTSIZE + 1)
    fig.tight_layout()
    return fig
