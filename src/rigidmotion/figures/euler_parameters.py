"""Figures of the chapter "Euler parameters and the direction cosine matrix".

The four formulas that recover a quaternion from a direction cosine matrix, notes
(2.92)-(2.95), each divide by one component; these helpers show the four pivots along a
rotation and the accuracy of each formula as its pivot goes to zero.
"""

from __future__ import annotations

import matplotlib.pyplot as plt
import numpy as np

__all__ = ["branch_errors", "plot_branch_accuracy", "plot_pivots"]

_COLORS = ("tab:blue", "tab:orange", "tab:green", "tab:red")
_FONT = 12


def plot_pivots(angle, pivots, ax=None):
    """The four pivots ``4 q_i^2`` along a family of rotations, with the largest one marked.

    Parameters
    ----------
    angle : array, shape (n,)
        Rotation angle in radians (the abscissa).
    pivots : array, shape (n, 4)
        ``1 + C11 + C22 + C33``, ``1 + C11 - C22 - C33``, ... for each angle.
    ax : matplotlib Axes, optional
    """
    if ax is None:
        _, ax = plt.subplots(figsize=(8.0, 4.2))
    angle = np.asarray(angle)
    pivots = np.asarray(pivots)
    best = np.argmax(pivots, axis=-1)
    for i in range(4):
        ax.plot(np.degrees(angle), pivots[:, i], color=_COLORS[i], lw=2,
                label=f"$4q_{i}^2$ (notes (2.9{i + 2}))")
        ax.fill_between(np.degrees(angle), 0, 4.05, where=best == i, color=_COLORS[i],
                        alpha=0.12, step="mid", lw=0)
    ax.axhline(1.0, color="black", lw=1, ls="--", label="1, a lower bound of the largest pivot")
    ax.set_xlim(np.degrees(angle[0]), np.degrees(angle[-1]))
    ax.set_ylim(0, 5.6)
    ax.set_yticks([0, 1, 2, 3, 4])
    ax.set_xlabel("rotation angle $\\Phi$ (degrees)", fontsize=_FONT)
    ax.set_ylabel("pivot $4 q_i^2$", fontsize=_FONT)
    ax.set_title("The four pivots; shading marks the largest", fontsize=_FONT)
    ax.tick_params(labelsize=11)
    ax.legend(fontsize=10, loc="upper center", ncol=2)
    return ax


def _random_quaternions(rng, pivot, size, n):
    """``n`` random unit quaternions with component ``pivot`` equal to ``size`` (> 0)."""
    rest = rng.standard_normal((n, 3))
    rest *= np.sqrt(1.0 - size**2) / np.linalg.norm(rest, axis=-1, keepdims=True)
    q = np.insert(rest, pivot, size, axis=-1)
    return q


def branch_errors(branches, quat_from_dcm, dcm_from_quat, sizes, samples=200, seed=0):
    """Worst error of each formula, and of the largest-pivot choice, as a pivot goes to zero.

    For each formula ``i`` and each ``s`` in ``sizes``, draw ``samples`` random unit
    quaternions ``q`` with ``q_i = s``, build ``C = dcm_from_quat(q)`` and recover ``q`` from
    ``C`` with formula ``i`` and with ``quat_from_dcm``. The error is the largest absolute
    difference from ``q`` or ``-q``, whichever is closer.

    Parameters
    ----------
    branches : sequence of 4 callables
        ``branches[i](C)`` evaluates formula ``i`` on a batch ``C`` of shape (n, 3, 3) and
        returns shape (n, 4). A NaN (the square root of a pivot rounded below zero) counts as
        a failure and is returned as NaN.
    quat_from_dcm, dcm_from_quat : callables
        The batched largest-pivot method and the forward map.
    sizes : array, shape (m,)
        Values of the pivot component ``q_i``, in (0, 1].

    Returns
    -------
    errors, chosen : arrays, shape (4, m)
        Worst error of formula ``i`` and of ``quat_from_dcm`` on the same matrices.
    """
    sizes = np.asarray(sizes, dtype=float)
    rng = np.random.default_rng(seed)
    errors = np.empty((4, len(sizes)))
    chosen = np.empty((4, len(sizes)))
    for i in range(4):
        for k, s in enumerate(sizes):
            q = _random_quaternions(rng, i, s, samples)
            C = dcm_from_quat(q)
            with np.errstate(invalid="ignore", divide="ignore"):
                got = branches[i](C)
            err = np.minimum(np.abs(got - q).max(-1), np.abs(got + q).max(-1))
            errors[i, k] = np.nan if np.isnan(got).any() else err.max()
            got = quat_from_dcm(C)
            chosen[i, k] = np.minimum(np.abs(got - q).max(-1), np.abs(got + q).max(-1)).max()
    return errors, chosen


def plot_branch_accuracy(sizes, errors, chosen, samples=200, ax=None, floor=1e-17):
    """Log-log plot of :func:`branch_errors`: each formula against its pivot component.

    ``samples`` is the number of rotations per point (for the label). Errors below ``floor``
    (exact results) are drawn at ``floor``.
    """
    if ax is None:
        _, ax = plt.subplots(figsize=(8.0, 5.0))
    sizes = np.asarray(sizes)
    eps = np.finfo(float).eps
    for i in range(4):
        ax.loglog(sizes, np.maximum(errors[i], floor), color=_COLORS[i], lw=2, marker="o",
                  ms=3, label=f"notes (2.9{i + 2}), pivot $q_{i}$")
    ax.loglog(sizes, np.maximum(np.nanmax(chosen, axis=0), floor), color="black", lw=2.5,
              label="largest pivot, notes (2.96), all four families")
    ax.loglog(sizes, eps / sizes**2, color="gray", ls="--", lw=1.5,
              label="$\\varepsilon / q_i^2$")
    ax.set_xlabel("size of the pivot component $|q_i|$", fontsize=_FONT)
    ax.set_ylabel(f"worst error in $q$ ({samples} rotations)", fontsize=_FONT)
    ax.set_title("Accuracy of each formula as its pivot goes to zero", fontsize=_FONT)
    ax.set_ylim(floor / 2, 1.0)
    ax.tick_params(labelsize=11)
    ax.grid(True, which="major", alpha=0.3)
    ax.legend(fontsize=10, loc="upper right")
    return ax
