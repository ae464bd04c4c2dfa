"""Figures of the chapter "Rotation by quaternions" (notes §2.5.3, figures 2.10 and 2.11).

Each function draws one figure with matplotlib and returns it; the notebook calls them and
ends the cell with ``plt.show()``. The geometry is computed with the package's own quaternion
functions, so the figures show what the code does, not a separate drawing of it.
"""

from __future__ import annotations

import matplotlib.pyplot as plt
import numpy as np

from rigidmotion.quaternion_rotation import quat_from_axis_angle, quat_rotate

__all__ = ["figure_angle_recovery", "figure_decomposition", "figure_half_angle"]

_FONT = 12
_COLOURS = {"axis": "0.25", "a": "tab:blue", "b": "tab:red", "par": "tab:green",
            "perp": "tab:purple", "half": "tab:orange", "aux": "0.55"}


def _grassmann(p, q):
    """Hamilton product of scalar-first quaternions (numpy, for the drawing only)."""
    s, v, t, u = p[0], p[1:], q[0], q[1:]
    return np.concatenate([[s * t - v @ u], s * u + t * v + np.cross(v, u)])


def _arrow3d(ax, start, vec, colour, label=None, style="-", width=2.0):
    ax.quiver(*start, *vec, color=colour, linestyle=style, linewidth=width,
              arrow_length_ratio=0.08, label=label)


def figure_decomposition(axis=(0.1, -0.15, 1.0), a=(1.0, -0.3, 0.9), angle=0.6 * np.pi,
                         figsize=(7.0, 5.5)):
    """Figure 2.10: a vector split along and across the rotation axis, and its rotation.

    Draws the unit axis :math:`e`, the vector :math:`a`, its parallel part
    :math:`a_\\parallel = (e\\cdot a)e`, its perpendicular part :math:`a_\\perp` (from the tip of
    :math:`a_\\parallel`), the circle that :math:`a_\\perp` sweeps, the rotated perpendicular
    part :math:`b_\\perp` and the rotated vector :math:`b = q a q^*`.
    """
    e = np.asarray(axis, dtype=float)
    e = e / np.linalg.norm(e)
    a = np.asarray(a, dtype=float)
    q = quat_from_axis_angle(e, angle)
    b = quat_rotate(q, a)
    a_par = (e @ a) * e
    a_perp = a - a_par
    b_perp = b - a_par
    r = np.linalg.norm(a_perp)
    u1 = a_perp / r
    u2 = np.cross(e, u1)

    fig = plt.figure(figsize=figsize)
    ax = fig.add_subplot(projection="3d")
    origin = np.zeros(3)
    top = 1.45 * (e @ a) * e
    ax.plot(*np.stack([-0.25 * e, top]).T, color=_COLOURS["axis"], linewidth=1.2)
    _arrow3d(ax, origin, 0.55 * e, _COLOURS["axis"], width=2.5)
    _arrow3d(ax, origin, a, _COLOURS["a"], label=r"$\mathbf{a}$")
    _arrow3d(ax, origin, b, _COLOURS["b"], label=r"$\mathbf{b} = q\,a\,q^*$")
    _arrow3d(ax, origin, a_par, _COLOURS["par"], style="--",
             label=r"$\mathbf{a}_\parallel = \mathbf{b}_\parallel"
                   r" = (\mathbf{e}\cdot\mathbf{a})\mathbf{e}$")
    _arrow3d(ax, a_par, a_perp, _COLOURS["perp"], label=r"$\mathbf{a}_\perp$")
    _arrow3d(ax, a_par, b_perp, _COLOURS["perp"], style=":", label=r"$\mathbf{b}_\perp$")
    t = np.linspace(0.0, 2.0 * np.pi, 200)
    circle = a_par + r * (np.cos(t)[:, None] * u1 + np.sin(t)[:, None] * u2)
    ax.plot(*circle.T, color=_COLOURS["aux"], linewidth=0.8)
    t = np.linspace(0.0, angle, 60)
    arc = a_par + 0.35 * r * (np.cos(t)[:, None] * u1 + np.sin(t)[:, None] * u2)
    ax.plot(*arc.T, color="k", linewidth=1.2)
    mid = a_par + 0.45 * r * (np.cos(angle / 2) * u1 + np.sin(angle / 2) * u2)
    ax.text(*mid, r"$\Phi$", fontsize=_FONT + 1)
    ax.text(*(0.45 * e), r"$\mathbf{e}$  ", fontsize=_FONT + 1, ha="right")
    ax.text(*(1.03 * a), r"$\mathbf{a}$", fontsize=_FONT + 1, color=_COLOURS["a"])
    ax.text(*(1.05 * b), r"$\mathbf{b}$", fontsize=_FONT + 1, color=_COLOURS["b"])
    ax.text(*(a_par + 0.5 * a_perp), r" $\mathbf{a}_\perp$", fontsize=_FONT,
            color=_COLOURS["perp"])
    ax.text(*(a_par + 0.6 * b_perp), r"$\mathbf{b}_\perp$  ", fontsize=_FONT, ha="right",
            color=_COLOURS["perp"])
    ax.text(*(0.75 * a_par), r"  $\mathbf{a}_\parallel$", fontsize=_FONT, color=_COLOURS["par"])
    ax.text(*origin, r"$O$  ", fontsize=_FONT, ha="right")
    pts = np.concatenate([circle, [origin, top, a, b]])
    lo, hi = pts.min(axis=0), pts.max(axis=0)
    ax.set_xlim(lo[0], hi[0])
    ax.set_ylim(lo[1], hi[1])
    ax.set_zlim(lo[2], hi[2])
    ax.set_box_aspect(hi - lo, zoom=1.3)  # equal scale on the three axes
    ax.view_init(elev=28, azim=-52)
    ax.set_axis_off()
    ax.legend(loc="lower right", fontsize=_FONT - 1, frameon=False)
    ax.set_title(r"Figure 2.10: $\mathbf{a} = \mathbf{a}_\parallel + \mathbf{a}_\perp$"
                 r" turned by $\Phi$ about $\mathbf{e}$", fontsize=_FONT + 1)
    fig.tight_layout()
    return fig


def figure_half_angle(angle=1.2, figsize=(7.0, 5.2)):
    """Figure 2.11: the plane normal to the axis, seen from the tip of :math:`e`.

    Shows :math:`a_\\perp`, :math:`e \\times a_\\perp`, the rotated
    :math:`b_\\perp = \\cos\\Phi\\, a_\\perp + \\sin\\Phi\\, e\\times a_\\perp` with its two
    components, and the half-way vector :math:`q a_\\perp` for the half-angle quaternion
    :math:`q = [\\cos\\frac\\Phi2, \\sin\\frac\\Phi2 e]`: each factor of
    :math:`q a_\\perp q^* = q^2 a_\\perp` turns :math:`a_\\perp` by :math:`\\Phi/2`.
    The angle should lie in :math:`(0, \\pi/2)` for the labels to fall into place.
    """
    e = np.array([0.0, 0.0, 1.0])
    a_perp = np.array([1.0, 0.0, 0.0])
    q = quat_from_axis_angle(e, angle)
    half = _grassmann(q, np.concatenate([[0.0], a_perp]))        # q a_perp: pure, at Phi/2
    b_perp = quat_rotate(q, a_perp)                               # q a_perp q^*: at Phi
    w = np.cross(e, a_perp)
    if abs(half[0]) > 1e-12:
        raise AssertionError("q a_perp should be a pure quaternion")

    def plane(v):
        return np.array([v @ a_perp, v @ w])

    fig, ax = plt.subplots(figsize=figsize)
    t = np.linspace(-0.3, np.pi / 2 + 0.5, 300)
    ax.plot(np.cos(t), np.sin(t), color=_COLOURS["aux"], linewidth=0.8)
    arrow = {"head_width": 0.035, "length_includes_head": True, "linewidth": 2.0}
    for vec, colour, text, offset, ha in [
        (a_perp, _COLOURS["a"], r"$\mathbf{a}_\perp$", (0.0, -0.1), "center"),
        (w, _COLOURS["aux"], r"$\mathbf{e}\times\mathbf{a}_\perp$", (-0.03, 0.04), "right"),
        (half[1:], _COLOURS["half"], r"$q\,a_\perp$ (turned by $\Phi/2$)", (0.04, 0.0), "left"),
        (b_perp, _COLOURS["b"], r"$\mathbf{b}_\perp = q\,a_\perp q^* = q^2 a_\perp$",
         (0.04, 0.04), "left"),
    ]:
        x, y = plane(vec)
        ax.arrow(0.0, 0.0, x, y, color=colour, **arrow)
        ax.text(x + offset[0], y + offset[1], text, fontsize=_FONT, color=colour, ha=ha)
    bx, by = plane(b_perp)
    ax.plot([bx, bx], [0.0, by], ":", color=_COLOURS["b"], linewidth=1.2)
    ax.plot([0.0, bx], [by, by], ":", color=_COLOURS["b"], linewidth=1.2)
    ax.text(bx, -0.1, r"$\cos\Phi\,\mathbf{a}_\perp$", fontsize=_FONT - 1, ha="center",
            color=_COLOURS["b"])
    ax.text(-0.03, by - 0.02, r"$\sin\Phi\,(\mathbf{e}\times\mathbf{a}_\perp)$",
            fontsize=_FONT - 1, ha="right", va="top", color=_COLOURS["b"])
    for lo, hi, radius in [(0.0, angle / 2, 0.3), (angle / 2, angle, 0.42)]:
        s = np.linspace(lo, hi, 50)
        ax.plot(radius * np.cos(s), radius * np.sin(s), color="k", linewidth=1.2)
        m = (lo + hi) / 2
        ax.text((radius + 0.1) * np.cos(m), (radius + 0.1) * np.sin(m), r"$\Phi/2$",
                fontsize=_FONT, ha="center", va="center")
    ax.plot(0.0, 0.0, "o", color="k", markersize=4)
    ax.text(-0.04, -0.1, r"$\mathbf{e}$ (towards you)", fontsize=_FONT - 1, ha="right")
    ax.set_aspect("equal")
    ax.set_xlim(-0.95, 1.75)
    ax.set_ylim(-0.25, 1.15)
    ax.set_axis_off()
    ax.set_title(r"Figure 2.11: the plane normal to $\mathbf{e}$", fontsize=_FONT + 1)
    fig.tight_layout()
    return fig


def figure_angle_recovery(angles, errors, figsize=(7.0, 4.5)):
    """Relative error of the recovered angle against the true angle, on log axes.

    ``errors`` maps a legend label to an array of relative errors (same length as
    ``angles``); zero errors are drawn at the bottom of the plot so they stay visible.
    """
    fig, ax = plt.subplots(figsize=figsize)
    floor = 1e-18
    for (label, err), marker in zip(errors.items(), ["o", "s", "^", "v"], strict=False):
        ax.loglog(angles, np.maximum(np.asarray(err, dtype=float), floor), marker=marker,
                  label=label, linewidth=1.5)
    ax.axhline(np.finfo(float).eps, color=_COLOURS["aux"], linestyle="--", linewidth=1.0)
    ax.text(angles[0], 1.6 * np.finfo(float).eps, "machine epsilon", fontsize=_FONT - 1,
            color=_COLOURS["aux"])
    ax.text(angles[-1], floor / 6, "bottom row: error exactly 0", fontsize=_FONT - 1,
            ha="right", va="center", color=_COLOURS["aux"])
    ax.set_xlabel(r"true angle $\Phi$ (rad)", fontsize=_FONT)
    ax.set_ylabel(r"relative error of the recovered $\Phi$", fontsize=_FONT)
    ax.set_ylim(floor / 40, 10.0)
    ax.tick_params(labelsize=_FONT - 1)
    ax.legend(fontsize=_FONT - 1)
    ax.grid(True, which="major", alpha=0.3)
    fig.tight_layout()
    return fig
