"""Figure helpers for the book's chapters, so that the notebooks' cells stay short.

Each function draws one figure of the notes from numbers (nothing is a picture) and returns
the :class:`matplotlib.figure.Figure`; the notebook ends its cell with ``plt.show()``. The code
uses no interactive feature, so it works under any backend, ``Agg`` included.

This module imports matplotlib and is therefore *not* imported by ``import rigidmotion``.
"""

from __future__ import annotations

import matplotlib.pyplot as plt
import numpy as np

from rigidmotion.axis_angle import rotation_matrix_from_axis_angle

__all__ = [
    "axis_angle_frames_figure",
    "like_axes_angles_figure",
    "rodrigues_figure",
    "rotation_plane_figure",
]

FIGSIZE = (6.0, 5.0)
FONTSIZE = 12
COLORS = {"e": "tab:green", "a": "tab:blue", "b": "tab:red", "aux": "0.35",
          "frame_a": "tab:blue", "frame_b": "tab:red"}


def _unit(v):
    v = np.asarray(v, dtype=float)
    return v / np.linalg.norm(v)


def _in_plane_pair(e, a):
    """The orthonormal pair u = a_perp / |a_perp|, v = e x u of the plane normal to e."""
    a_perp = a - np.dot(e, a) * e
    u = _unit(a_perp)
    return u, np.cross(e, u)


def _arrow(ax, start, vec, color, lw=2.0, ratio=0.08, ls="-"):
    start = np.asarray(start, dtype=float)
    vec = np.asarray(vec, dtype=float)
    ax.quiver(*start, *vec, color=color, linewidth=lw, arrow_length_ratio=ratio,
              linestyle=ls)


def _label(ax, point, text, color, offset=(0.0, 0.0, 0.0)):
    p = np.asarray(point, dtype=float) + np.asarray(offset, dtype=float)
    ax.text(*p, text, color=color, fontsize=FONTSIZE + 1)


def _arc(center, r0, r1, radius, n=60):
    """Points of the arc from direction r0 to direction r1 about ``center``.

    r0 and r1 are directions from the centre; the arc is the great-circle (slerp) path between
    them at the given radius.
    """
    r0, r1 = _unit(r0), _unit(r1)
    omega = np.arccos(np.clip(np.dot(r0, r1), -1.0, 1.0))
    t = np.linspace(0.0, 1.0, n)[:, None]
    if omega < 1e-9:
        pts = np.repeat(r0[None, :], n, axis=0)
    else:
        pts = (np.sin((1 - t) * omega) * r0 + np.sin(t * omega) * r1) / np.sin(omega)
    return np.asarray(center, dtype=float) + radius * pts


def _circle_about(e, center, first, radius, angle, n=90):
    """Points of the circle (or arc of ``angle``) about axis e through centre + radius * first."""
    e = _unit(e)
    first = _unit(first)
    second = np.cross(e, first)
    t = np.linspace(0.0, angle, n)[:, None]
    return np.asarray(center) + radius * (np.cos(t) * first + np.sin(t) * second)


def _setup_3d(title, points, elev=20.0, azim=35.0, margin=0.12, zoom=1.3):
    """A 3D axes without the box, just large enough for ``points``, with equal scales.

    The figures draw their own frames and vectors, so the box, its ticks and its x, y, z would
    only compete with them.
    """
    fig = plt.figure(figsize=FIGSIZE)
    ax = fig.add_subplot(projection="3d")
    points = np.asarray(points, dtype=float).reshape(-1, 3)
    lo, hi = points.min(axis=0) - margin, points.max(axis=0) + margin
    ax.set_xlim(lo[0], hi[0])
    ax.set_ylim(lo[1], hi[1])
    ax.set_zlim(lo[2], hi[2])
    ax.set_box_aspect(tuple(hi - lo), zoom=zoom)
    ax.view_init(elev=elev, azim=azim)
    ax.set_axis_off()
    ax.set_title(title, fontsize=FONTSIZE + 1)
    return fig, ax


def rodrigues_figure(e, a, phi, title="Rotation of a about e (notes fig. 2.6)"):
    """The axis e, a vector a, its parts along and across e, and the rotated vector b.

    Parameters
    ----------
    e : array-like, shape (3,)
        Rotation axis (normalised here).
    a : array-like, shape (3,)
        Vector to rotate; it must not be parallel to e.
    phi : float
        Rotation angle in radians.
    """
    e = _unit(e)
    a = np.asarray(a, dtype=float)
    b = rotation_matrix_from_axis_angle(e, phi) @ a
    a_par = np.dot(e, a) * e
    a_perp, b_perp = a - a_par, b - a_par
    r = np.linalg.norm(a_perp)
    circle = _circle_about(e, a_par, a_perp, r, 2 * np.pi)
    top = (np.dot(e, a) + 0.45) * e
    fig, ax = _setup_3d(title, np.vstack([circle, np.zeros(3), top, -0.25 * e]), elev=25.0,
                        azim=-30.0, zoom=1.6)
    o = np.zeros(3)
    # The axis as a line through the origin, and the unit vector e on it.
    ax.plot(*np.stack([-0.25 * e, top]).T, color=COLORS["e"], lw=1.0, ls="--")
    _arrow(ax, a_par, top - a_par, COLORS["e"], lw=2.0, ratio=0.25)
    _label(ax, top, r"$\mathbf{e}$", COLORS["e"], offset=(0.03, 0.03, 0.0))
    _arrow(ax, o, a, COLORS["a"])
    _label(ax, a, r"$\mathbf{a}$", COLORS["a"], offset=(0.0, 0.0, -0.16))
    _arrow(ax, o, b, COLORS["b"])
    _label(ax, b, r"$\mathbf{b}$", COLORS["b"], offset=(0.0, 0.0, -0.16))
    # The parallel part, common to a and b, and the two perpendicular parts from its tip.
    ax.plot(*np.stack([o, a_par]).T, color=COLORS["aux"], lw=4.0, alpha=0.6)
    _label(ax, 0.45 * a_par, r"$\mathbf{a}_\parallel = \mathbf{b}_\parallel$", COLORS["aux"],
           offset=-0.35 * (a_perp + b_perp) / np.linalg.norm(a_perp + b_perp))
    _arrow(ax, a_par, a_perp, COLORS["a"], lw=1.5, ratio=0.1, ls="--")
    _label(ax, a_par + 0.6 * a_perp, r"$\mathbf{a}_\perp$", COLORS["a"],
           offset=(0.0, 0.0, 0.05))
    _arrow(ax, a_par, b_perp, COLORS["b"], lw=1.5, ratio=0.1, ls="--")
    _label(ax, a_par + 0.6 * b_perp, r"$\mathbf{b}_\perp$", COLORS["b"],
           offset=(0.0, 0.0, 0.05))
    # The circle on which the tip of a travels, and the swept angle Phi.
    ax.plot(*circle.T, color=COLORS["aux"], lw=0.8)
    arc = _circle_about(e, a_par, a_perp, 0.3 * r, phi)
    ax.plot(*arc.T, color="k", lw=1.5)
    mid = _circle_about(e, a_par, a_perp, 0.42 * r, phi)[len(arc) // 2]
    _label(ax, mid, r"$\Phi$", "k")
    return fig


def rotation_plane_figure(e, a, phi, title=r"The plane $\Pi$ normal to e (notes fig. 2.7)"):
    """The plane normal to e, seen along e: a_perp, b_perp, the pair u, v and the angle Phi.

    Parameters
    ----------
    e, a : array-like, shape (3,)
        Axis and vector, as for :func:`rodrigues_figure`.
    phi : float
        Rotation angle in radians.
    """
    e = _unit(e)
    a = np.asarray(a, dtype=float)
    b = rotation_matrix_from_axis_angle(e, phi) @ a
    u, v = _in_plane_pair(e, a)
    a_par = np.dot(e, a) * e
    # In-plane coordinates (along u, along v) of the perpendicular parts.
    ap = np.array([np.dot(a - a_par, u), np.dot(a - a_par, v)])
    bp = np.array([np.dot(b - a_par, u), np.dot(b - a_par, v)])
    r = np.linalg.norm(ap)
    fig, ax = plt.subplots(figsize=FIGSIZE)
    t = np.linspace(0.0, 2 * np.pi, 200)
    ax.plot(r * np.cos(t), r * np.sin(t), color=COLORS["aux"], lw=0.8)
    kw = {"angles": "xy", "scale_units": "xy", "scale": 1.0, "width": 0.008}
    ax.quiver(0, 0, *ap, color=COLORS["a"], **kw)
    ax.quiver(0, 0, *bp, color=COLORS["b"], **kw)
    ax.quiver([0, 0], [0, 0], [1, 0], [0, 1], color=COLORS["aux"], width=0.005, angles="xy",
              scale_units="xy", scale=1.0)
    ax.annotate(r"$\mathbf{a}_\perp$", ap, xytext=(8, -14), textcoords="offset points",
                color=COLORS["a"], fontsize=FONTSIZE + 2)
    ax.annotate(r"$\mathbf{b}_\perp$", bp, xytext=(6, 6), textcoords="offset points",
                color=COLORS["b"], fontsize=FONTSIZE + 2)
    ax.annotate(r"$\mathbf{u}$", (1, 0), xytext=(-6, 8), textcoords="offset points",
                color=COLORS["aux"], fontsize=FONTSIZE + 2)
    ax.annotate(r"$\mathbf{v} = \mathbf{e}\times\mathbf{u}$", (0, 1), xytext=(-6, 2),
                textcoords="offset points", color=COLORS["aux"], fontsize=FONTSIZE + 1,
                ha="right")
    s = np.linspace(0.0, phi, 60)
    ax.plot(0.35 * r * np.cos(s), 0.35 * r * np.sin(s), color="k", lw=1.5)
    ax.annotate(r"$\Phi$", (0.42 * r * np.cos(phi / 2), 0.42 * r * np.sin(phi / 2)),
                fontsize=FONTSIZE + 2)
    # e points out of the page, towards the reader.
    ax.plot([0], [0], marker="o", ms=12, mfc="none", mec=COLORS["e"], mew=1.5)
    ax.plot([0], [0], marker=".", ms=6, color=COLORS["e"])
    ax.annotate(r"$\mathbf{e}$ (out of the page)", (0, 0), xytext=(-28, -24),
                textcoords="offset points", color=COLORS["e"], fontsize=FONTSIZE)
    lim = 1.25 * max(r, 1.0)
    ax.set_xlim(-lim, lim)
    ax.set_ylim(-lim, lim)
    ax.set_aspect("equal")
    ax.set_xlabel(r"along $\mathbf{u}$", fontsize=FONTSIZE)
    ax.set_ylabel(r"along $\mathbf{v}$", fontsize=FONTSIZE)
    ax.tick_params(labelsize=FONTSIZE - 1)
    ax.set_title(title, fontsize=FONTSIZE + 1)
    return fig


def _frames(ax, R):
    """The basis of S_a (the identity) and of S_b (the columns of R), with labels."""
    o = np.zeros(3)
    names = ("x", "y", "z")
    for k in range(3):
        ea = np.eye(3)[k]
        eb = R[:, k]
        _arrow(ax, o, ea, COLORS["frame_a"], lw=2.0)
        _label(ax, 1.1 * ea, f"${names[k]}_a$", COLORS["frame_a"])
        _arrow(ax, o, eb, COLORS["frame_b"], lw=2.0)
        _label(ax, 1.1 * eb, f"${names[k]}_b$", COLORS["frame_b"])


def _frames_points(R, e):
    return np.vstack([np.zeros(3), 1.15 * np.eye(3), 1.15 * R.T, 1.25 * e, -0.4 * e])


def axis_angle_frames_figure(e, phi, title="Frames related by axis and angle (notes fig. 2.8)"):
    """Frames S_a and S_b with a common origin; S_b is S_a turned by phi about e.

    Parameters
    ----------
    e : array-like, shape (3,)
        Euler axis, components in S_a (normalised here).
    phi : float
        Euler angle in radians.
    """
    e = _unit(e)
    R = rotation_matrix_from_axis_angle(e, phi)
    fig, ax = _setup_3d(title, _frames_points(R, e))
    _frames(ax, R)
    ax.plot(*np.stack([-0.4 * e, 1.25 * e]).T, color=COLORS["e"], lw=1.0, ls="--")
    _arrow(ax, np.zeros(3), 1.25 * e, COLORS["e"], lw=2.5, ratio=0.1)
    _label(ax, 1.25 * e, r"$\mathbf{e}$", COLORS["e"], offset=(0.0, 0.0, 0.06))
    # Each basis vector of S_a travels on a cone about e to its partner in S_b: the dotted
    # arcs are the paths of the tips.
    for k in range(3):
        ea = np.eye(3)[k]
        center = np.dot(e, ea) * e
        radial = ea - center
        arc = _circle_about(e, center, radial, np.linalg.norm(radial), phi)
        ax.plot(*arc.T, color="k", lw=1.0, ls=":")
    # A turning arrow about e for the angle.
    side = _unit(np.cross(e, [0.0, 0.0, 1.0]) + np.cross(e, [1.0, 0.0, 0.0]))
    ring = _circle_about(e, 0.6 * e, side, 0.13, 1.7 * np.pi)
    ax.plot(*ring.T, color=COLORS["e"], lw=1.5)
    _arrow(ax, ring[-2], 3.0 * (ring[-1] - ring[-2]), COLORS["e"], lw=1.5, ratio=1.0)
    _label(ax, 0.6 * e + 0.2 * np.cross(e, side), r"$\Phi$", COLORS["e"], offset=(0.0, 0.0, 0.1))
    ax.text2D(0.02, 0.04, r"blue: $S_a$,   red: $S_b$", transform=ax.transAxes,
              fontsize=FONTSIZE)
    return fig


def like_axes_angles_figure(e, phi,
                            title=r"Angles $\varphi_x, \varphi_y, \varphi_z$ (notes fig. 2.9)"):
    """Frames S_a and S_b and the angles between their like axes.

    Parameters
    ----------
    e : array-like, shape (3,)
        Euler axis, components in S_a (normalised here).
    phi : float
        Euler angle in radians.
    """
    e = _unit(e)
    R = rotation_matrix_from_axis_angle(e, phi)
    fig, ax = _setup_3d(title, _frames_points(R, e))
    _frames(ax, R)
    ax.plot(*np.stack([-0.4 * e, 1.25 * e]).T, color=COLORS["e"], lw=1.0, ls="--")
    _label(ax, 1.3 * e, r"$\mathbf{e}$", COLORS["e"])
    names = ("x", "y", "z")
    for k in range(3):
        arc = _arc(np.zeros(3), np.eye(3)[k], R[:, k], 0.6)
        ax.plot(*arc.T, color="k", lw=1.5)
        _label(ax, arc[len(arc) // 2] * 1.15, rf"$\varphi_{names[k]}$", "k")
    ax.text2D(0.02, 0.04, r"blue: $S_a$,   red: $S_b$", transform=ax.transAxes,
              fontsize=FONTSIZE)
    return fig
