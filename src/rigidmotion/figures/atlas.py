"""Figures of the chapter "Conventions atlas".

Two drawings: the same quarter turn about z read actively (the vector turns, the frame stays)
and passively (the frame turns, the vector stays and gets new components); and where the
non-zero entries of each library's 6x6 adjoint sit, which shows its twist order.
"""

from __future__ import annotations

import matplotlib.pyplot as plt
import numpy as np

__all__ = ["plot_active_passive", "plot_adjoint_blocks"]

_FONT = 12


def _arrow(ax, tip, color, label, offset=(0.0, 0.0), lw=2.5, ls="-"):
    ax.annotate("", xy=tip[:2], xytext=(0.0, 0.0),
                arrowprops={"arrowstyle": "-|>", "color": color, "lw": lw, "ls": ls,
                            "mutation_scale": 18})
    ax.text(tip[0] + offset[0], tip[1] + offset[1], label, color=color, fontsize=_FONT,
            ha="center", va="center")


def _arc(ax, angle, radius, color):
    t = np.linspace(0.0, angle, 40)
    ax.plot(radius * np.cos(t), radius * np.sin(t), color=color, lw=1.5)
    ax.annotate("", xy=(radius * np.cos(t[-1]), radius * np.sin(t[-1])),
                xytext=(radius * np.cos(t[-3]), radius * np.sin(t[-3])),
                arrowprops={"arrowstyle": "-|>", "color": color, "lw": 1.5})


def _triple(v):
    return "[" + ", ".join(f"{round(float(x), 3) + 0.0:g}" for x in v) + "]"


def plot_active_passive(angle, rotated, components_b, axs=None):
    """Active and passive readings of one rotation about z, side by side (the xy plane).

    Parameters
    ----------
    angle : float
        Rotation angle about z in radians (drawn as an arc).
    rotated : array, shape (3,)
        ``R @ x_hat``: the vector x_hat turned by the active matrix (left panel).
    components_b : array, shape (3,)
        ``C @ x_hat``: the components, in the turned frame b, of the vector that stays at
        x_hat of frame a (right panel).
    axs : pair of matplotlib Axes, optional
    """
    if axs is None:
        _, axs = plt.subplots(1, 2, figsize=(9.5, 4.0))
    rotated = np.asarray(rotated, dtype=float)
    comp = np.asarray(components_b, dtype=float)
    c, s = np.cos(angle), np.sin(angle)
    x_b, y_b = np.array([c, s]), np.array([-s, c])

    ax = axs[0]
    _arrow(ax, (1.0, 0.0), "0.45", "$x$", offset=(0.12, -0.08), lw=1.2)
    _arrow(ax, (0.0, 1.0), "0.45", "$y$", offset=(-0.1, 0.1), lw=1.2)
    _arrow(ax, (0.8, 0.0), "tab:blue", "$a$", offset=(0.0, -0.14))
    _arrow(ax, 0.8 * rotated[:2], "tab:red", "$b = R\\,a$", offset=(0.3, 0.05))
    _arc(ax, angle, 0.35, "tab:red")
    ax.set_title("active: the vector turns\n"
                 f"$R\\,\\hat x$ = {_triple(rotated)}",
                 fontsize=_FONT)

    ax = axs[1]
    _arrow(ax, (1.0, 0.0), "0.45", "$x_a$", offset=(0.14, -0.08), lw=1.2)
    _arrow(ax, (0.0, 1.0), "0.45", "$y_a$", offset=(-0.14, 0.08), lw=1.2)
    _arrow(ax, x_b, "tab:red", "$x_b$", offset=(0.14, 0.06), lw=1.8)
    _arrow(ax, y_b, "tab:red", "$y_b$", offset=(-0.1, 0.12), lw=1.8)
    _arrow(ax, (0.8, 0.0), "tab:blue", "$u$", offset=(0.0, -0.14))
    _arc(ax, angle, 0.35, "tab:red")
    ax.set_title("passive: the frame turns\n"
                 f"$u_b = C\\,u_a$ = {_triple(comp)}",
                 fontsize=_FONT)

    for ax in axs:
        ax.set_xlim(-1.3, 1.4)
        ax.set_ylim(-0.3, 1.3)
        ax.set_aspect("equal")
        ax.axis("off")
    return axs


def plot_adjoint_blocks(adjoints, orders, axs=None):
    """The zero pattern of 6x6 adjoint matrices, one panel each, with their blocks of three.

    Parameters
    ----------
    adjoints : dict of str to array, shape (6, 6)
        Panel title (a library) to the adjoint matrix it returned for one pose.
    orders : dict of str to str
        Panel title to the names of its two blocks of three, in order, e.g. ``"ρφ"``, used as
        the tick labels of the rows and columns.
    axs : sequence of matplotlib Axes, optional
        One per entry of ``adjoints``.

    A cell is dark where the entry is non-zero (magnitude above 1e-12), light where it is zero;
    each block of three is named: ``R`` on the diagonal, ``t^x R`` off it where it is non-zero.
    """
    if axs is None:
        _, axs = plt.subplots(1, len(adjoints), figsize=(2.3 * len(adjoints), 2.9))
    for ax, (title, A) in zip(axs, adjoints.items(), strict=True):
        nonzero = np.abs(np.asarray(A, dtype=float)) > 1e-12
        ax.imshow(nonzero, cmap="Greys", vmin=0.0, vmax=1.6)
        for i in range(2):
            for j in range(2):
                filled = nonzero[3 * i:3 * i + 3, 3 * j:3 * j + 3].any()
                name = ("$R$" if i == j else "$t^\\times R$") if filled else "$0$"
                ax.text(3 * j + 1, 3 * i + 1, name, ha="center", va="center", fontsize=_FONT,
                        color="white" if filled else "0.3")
        ax.axhline(2.5, color="tab:red", lw=1.5)
        ax.axvline(2.5, color="tab:red", lw=1.5)
        labels = list(orders[title])
        ax.set_xticks([1.0, 4.0], labels, fontsize=_FONT)
        ax.set_yticks([1.0, 4.0], labels, fontsize=_FONT)
        ax.tick_params(length=0)
        ax.set_title(title, fontsize=_FONT - 1)
        for side in ax.spines.values():
            side.set_visible(False)
    return axs
