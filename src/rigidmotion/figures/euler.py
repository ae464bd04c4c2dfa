"""Figures of the chapter "Euler angles" (book/euler_angles.ipynb).

Frames are drawn in the coordinates of the reference frame a. The rows of a passive matrix
:math:`C_{ba}` are the basis vectors of frame b written in frame a, so a frame is drawn from
the rows of its direction cosine matrix.
"""

from __future__ import annotations

import matplotlib.pyplot as plt
import numpy as np

from rigidmotion.euler import dcm_x, dcm_y, dcm_z

__all__ = [
    "draw_angle_arc",
    "draw_frame",
    "elementary_rotations_figure",
    "gimbal_lock_figure",
    "sequence_figure",
]

AXIS_INDEX = {"x": 0, "y": 1, "z": 2}
AXIS_COLORS = ("tab:red", "tab:green", "tab:blue")
OLD_COLOR = "0.55"
ELEMENTARY = {"x": dcm_x, "y": dcm_y, "z": dcm_z}
FONTSIZE = 12


#: The label size in use; a stacked (narrow) figure draws with larger labels.
_FONT = {"size": FONTSIZE}


def _setup_axes(ax, title=None):
    lim = 1.05
    ax.set_xlim(-lim, lim)
    ax.set_ylim(-lim, lim)
    ax.set_zlim(-lim, lim)
    ax.set_box_aspect((1, 1, 1), zoom=1.35)
    ax.view_init(elev=22, azim=35)
    ax.set_axis_off()
    if title:
        ax.set_title(title, fontsize=_FONT["size"] + 1, pad=0)


def draw_frame(ax, C, labels, colors=AXIS_COLORS, linestyle="-", linewidth=2.2, alpha=1.0,
               label_offset=1.12):
    """Draw the frame whose direction cosine matrix relative to frame a is ``C``.

    Parameters
    ----------
    ax : mpl_toolkits.mplot3d.Axes3D
    C : array-like, shape (3, 3)
        Rows are the frame's unit axes in frame-a coordinates.
    labels : sequence of 3 str
        Axis labels (mathtext), e.g. ``["$x_a$", "$y_a$", "$z_a$"]``.
    """
    C = np.asarray(C, dtype=float)
    if isinstance(colors, str):
        colors = (colors,) * 3
    for axis, label, color in zip(C, labels, colors, strict=True):
        ax.plot(*np.stack([np.zeros(3), axis], axis=1), color=color, linestyle=linestyle,
                linewidth=linewidth, alpha=alpha)
        ax.quiver(*(0.88 * axis), *(0.12 * axis), color=color, alpha=alpha,
                  arrow_length_ratio=1.0, linewidth=linewidth)
        if label:
            ax.text(*(label_offset * axis), label, color=color, fontsize=_FONT["size"],
                    ha="center", va="center")


def draw_angle_arc(ax, axis, start, angle, label=None, radius=0.55, color="k"):
    """Draw the arc swept by ``start`` when it turns by ``angle`` about the unit ``axis``.

    The point of the arc at parameter t is ``cos(t) u + sin(t) (n x u)``, the right-handed
    rotation of the unit vector ``u`` (perpendicular to ``n``) by t about ``n``.
    """
    n = np.asarray(axis, dtype=float)
    u = np.asarray(start, dtype=float)
    t = np.linspace(0.0, angle, 40)[:, None]
    arc = radius * (np.cos(t) * u + np.sin(t) * np.cross(n, u))
    ax.plot(arc[:, 0], arc[:, 1], arc[:, 2], color=color, linewidth=1.6)
    tip, before = arc[-1], arc[-4]
    ax.quiver(*before, *(tip - before), color=color, arrow_length_ratio=1.0, linewidth=1.6)
    if label:
        mid = 1.3 * arc[len(arc) // 2]
        ax.text(*mid, label, color=color, fontsize=_FONT["size"] + 1, ha="center", va="center")


def _step(ax, C_old, C_new, axis_name, angle, old_labels, new_labels, angle_label):
    """One elementary rotation: old frame dashed grey, new frame coloured, rotation axis bold."""
    n = AXIS_INDEX[axis_name]
    old_labels, new_labels = list(old_labels), list(new_labels)
    # The rotation axis is shared by both frames: label it once, "$x_a = x_b$".
    new_labels[n] = old_labels[n][:-1] + " = " + new_labels[n][1:]
    old_labels[n] = None
    draw_frame(ax, C_old, old_labels, colors=OLD_COLOR, linestyle="--", linewidth=1.6)
    draw_frame(ax, C_new, new_labels)
    p, q = (n + 1) % 3, (n + 2) % 3
    axis = C_old[n]
    # arcs from each old perpendicular axis to its turned image; label one of them
    draw_angle_arc(ax, axis, C_old[p], angle, angle_label, radius=0.6)
    draw_angle_arc(ax, axis, C_old[q], angle, None, radius=0.45)


def _three_panels(layout, row_size):
    """A figure with three 3D panels side by side (``"row"``) or stacked (``"column"``).

    The stacked layout is narrow, so that on a narrow screen (a phone) the labels are scaled
    down 2.5 times less than in a row of three panels.
    """
    if layout == "row":
        fig = plt.figure(figsize=row_size)
        return fig, [fig.add_subplot(1, 3, k + 1, projection="3d") for k in range(3)]
    if layout == "column":
        width = row_size[0] / 2.5
        fig = plt.figure(figsize=(width, 3 * width * 0.82))
        return fig, [fig.add_subplot(3, 1, k + 1, projection="3d") for k in range(3)]
    raise ValueError(f"layout must be 'row' or 'column', got {layout!r}")


def _tight(fig, layout, top):
    if layout == "row":
        fig.subplots_adjust(left=0.0, right=1.0, bottom=0.0, top=top, wspace=0.0)
    else:
        fig.subplots_adjust(left=0.0, right=1.0, bottom=0.0, top=1 - (1 - top) / 3,
                            hspace=0.0)


def elementary_rotations_figure(angle=None, layout="row"):
    """Figures 2.1–2.3 of the notes: frame b is frame a turned about x, y and z.

    ``angle`` in radians, default 35 degrees; ``layout`` ``"row"`` (panels side by side) or
    ``"column"`` (stacked, readable on a narrow screen). Returns the matplotlib figure
    (three 3D panels).
    """
    angle = np.deg2rad(35.0) if angle is None else angle
    _FONT["size"] = FONTSIZE + 3 if layout == "column" else FONTSIZE
    fig, axes = _three_panels(layout, (13.5, 4.8))
    names = {"x": r"\varphi", "y": r"\theta", "z": r"\psi"}
    for col, axis_name in enumerate("xyz"):
        ax = axes[col]
        C = ELEMENTARY[axis_name](angle)
        _step(ax, np.eye(3), C, axis_name, angle, ["$x_a$", "$y_a$", "$z_a$"],
              ["$x_b$", "$y_b$", "$z_b$"], f"${names[axis_name]}$")
        _setup_axes(ax, f"Fig. 2.{col + 1}: $C_{axis_name}({names[axis_name]})$, "
                        f"about ${axis_name}_a = {axis_name}_b$")
    _tight(fig, layout, 0.92)
    _FONT["size"] = FONTSIZE
    return fig


def sequence_figure(seq, angles, angle_names, title, layout="row"):
    """The three steps of a rotation sequence, one panel per step (figures 2.4, 2.5).

    Parameters
    ----------
    seq : str
        Sequence name as in :func:`rigidmotion.euler.dcm_from_euler`, e.g. ``"zxz"``.
    angles : sequence of 3 float
        Angles in radians, in the order applied.
    angle_names : sequence of 3 str
        TeX names of the angles, e.g. ``[r"\\psi", r"\\theta", r"\\varphi"]``.
    title : str
        Figure title.
    layout : {"row", "column"}
        Panels side by side, or stacked (readable on a narrow screen).
    """
    _FONT["size"] = FONTSIZE + 3 if layout == "column" else FONTSIZE
    fig, axes = _three_panels(layout, (13.5, 5.0))
    frames = ["a", "1", "2", "b"]
    C_old = np.eye(3)
    for step in range(3):
        axis_name = seq[step]
        C_new = ELEMENTARY[axis_name](angles[step]) @ C_old   # C_{k+1,a} = C_k(a) C_{k,a}
        old, new = frames[step], frames[step + 1]
        ax = axes[step]
        _step(ax, C_old, C_new, axis_name, angles[step],
              [f"${c}_{old}$" for c in "xyz"], [f"${c}_{new}$" for c in "xyz"],
              f"${angle_names[step]}$")
        _setup_axes(ax, f"step {step + 1}: ${angle_names[step]}$ about ${axis_name}_{old}$, "
                        f"frame {old} → {new}")
        C_old = C_new
    fig.suptitle(title, fontsize=_FONT["size"] + 2, y=0.99)
    _tight(fig, layout, 0.88)
    _FONT["size"] = FONTSIZE
    return fig


def rotation_axes(angles, seq):
    """The three rotation axes of a sequence, in frame-a coordinates (rows).

    The first is axis i of frame a, the second axis j of frame 1, the third axis k of frame 2.
    """
    i, j, k = (AXIS_INDEX[c] for c in seq)
    C1 = ELEMENTARY[seq[0]](angles[0])
    C2 = ELEMENTARY[seq[1]](angles[1]) @ C1
    return np.stack([np.eye(3)[i], C1[j], C2[k]])


def _ring(ax, normal, radius, color, linestyle="-"):
    """Circle of ``radius`` about the origin in the plane perpendicular to ``normal``."""
    normal = np.asarray(normal, dtype=float)
    helper = np.eye(3)[np.argmin(np.abs(normal))]
    u = np.cross(normal, helper)
    u /= np.linalg.norm(u)
    v = np.cross(normal, u)
    t = np.linspace(0.0, 2 * np.pi, 121)[:, None]
    ring = radius * (np.cos(t) * u + np.sin(t) * v)
    ax.plot(ring[:, 0], ring[:, 1], ring[:, 2], color=color, linewidth=2.4, linestyle=linestyle)


def gimbal_lock_figure(seq, first, third, middle_regular, middle_singular, names):
    """Rotation axes and gimbal rings of a sequence away from and at its singular middle angle.

    Two panels. Each shows the three rotation axes in frame-a coordinates: n1 (axis of frame
    a about which the first angle turns), n2 (axis of frame 1, second angle) and n3 (axis of
    frame 2, third angle), and for each a ring perpendicular to it, as the gimbals of a
    three-gimbal mount. At the singular middle angle n3 lies along n1 and rings 1 and 3 lie in
    one plane: the first and the third rotation turn about the same line.

    Parameters
    ----------
    seq : str
        Sequence name, e.g. ``"zxy"``.
    first, third : float
        First and third angles in radians.
    middle_regular, middle_singular : float
        Middle angle of the left and of the right panel.
    names : sequence of 3 str
        Mathtext names of the three angles, e.g. ``[r"$\\psi$", r"$\\varphi$", r"$\\theta$"]``.
    """
    fig = plt.figure(figsize=(12.0, 5.6))
    colors = ("k", "tab:orange", "tab:purple")
    styles = ("-", "-", "--")
    radii = (1.0, 0.78, 0.56)
    frames = ("a", "1", "2")
    for col, middle in enumerate([middle_regular, middle_singular]):
        angles = [first, middle, third]
        ax = fig.add_subplot(1, 2, col + 1, projection="3d")
        n = rotation_axes(angles, seq)
        handles = []
        for r in range(3):
            line, = ax.plot(*np.stack([np.zeros(3), 1.05 * n[r]], axis=1), color=colors[r],
                            linestyle=styles[r], linewidth=4.0 if r == 0 else 2.6,
                            label=f"$n_{r + 1} = {seq[r]}_{frames[r]}$, axis of {names[r]}")
            handles.append(line)
            _ring(ax, n[r], radii[r], colors[r], styles[r])
        ax.scatter([0], [0], [0], color="k", s=12)
        cosine = float(n[0] @ n[2])
        state = "regular" if col == 0 else "gimbal lock"
        _setup_axes(ax, f"{state}: middle angle {np.rad2deg(middle):.0f}°, "
                        f"$n_1 \\cdot n_3 = {cosine:+.2f}$")
        ax.legend(handles=handles, loc="lower center", fontsize=_FONT["size"] - 1, frameon=False,
                  bbox_to_anchor=(0.5, -0.04))
    fig.subplots_adjust(left=0.0, right=1.0, bottom=0.02, top=0.92, wspace=0.02)
    return fig
