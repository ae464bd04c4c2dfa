"""Figures of the chapter "Unit quaternions: exponential, logarithm, interpolation and
integration".

The figure of the first-order integration step: its angle error against the exact step of
``quat_integrate``, computed with the package, beside the leading term derived in the chapter.
"""

from __future__ import annotations

import matplotlib.pyplot as plt
import numpy as np

from rigidmotion.quaternion import quat_conj, quat_mul
from rigidmotion.quaternion_lie import quat_integrate, quat_log

__all__ = ["first_order_error", "first_order_error_figure"]


def first_order_error(q, omega, dt):
    """The angle between ``quat_integrate(q, omega, dt)`` and the normalised first-order step
    ``q [1, omega dt / 2]``, for unit ``q`` (n, 4), ``omega`` (n, 3), ``dt`` (n,)."""
    step = np.concatenate([np.ones(dt.shape + (1,)), 0.5 * omega * dt[:, None]], axis=-1)
    step /= np.linalg.norm(step, axis=-1, keepdims=True)
    approx = quat_mul(q, step)
    exact = quat_integrate(q, omega, dt)
    return np.linalg.norm(quat_log(quat_mul(quat_conj(exact), approx)), axis=-1)


def first_order_error_figure(thetas, errors, leading, figsize=(7.0, 4.5)):
    """Log-log plot of the measured step errors and the derived leading term against theta."""
    fig, ax = plt.subplots(figsize=figsize)
    ax.loglog(thetas, errors, "o", ms=4, label="first-order step, measured (package)")
    ax.loglog(thetas, leading, "-", label=r"$\theta^3/12$ (derived leading term)")
    ax.set_xlabel(r"$\theta = \|\omega\|\,\delta t$ (rad)")
    ax.set_ylabel("angle error of one step (rad)")
    ax.legend()
    ax.grid(True, which="major", alpha=0.3)
    return fig
