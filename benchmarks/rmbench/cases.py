"""The nine tasks, their inputs (random and hard), and the reference output of each case.

The six rotation tasks' references are evaluated in extended precision by
``tests/reference.py`` (shared with the unit tests); the three tasks of rigid motions
(``se3_exp``, ``se3_log``, ``absolute_orientation``) have theirs in ``rmbench.motion``. Matrix
inputs are the reference matrices rounded to float64, so that a library's error is measured
against the exact answer for the input it was given.
"""

from __future__ import annotations

import math
import sys

import numpy as np

from rmbench import ROOT, motion

# tests/reference.py, imported under the name the tests use
if str(ROOT / "tests") not in sys.path:
    sys.path.insert(0, str(ROOT / "tests"))
import reference as ref  # noqa: E402

LD = ref.LD

TASKS = {
    # name: (title, float64 values read + written per item)
    "q2m": ("quaternion → matrix", 4 + 9),
    "m2q": ("matrix → quaternion", 9 + 4),
    "mul": ("quaternion product", 4 + 4 + 4),
    "rv2m": ("rotation vector → matrix", 3 + 9),
    "m2rv": ("matrix → rotation vector", 9 + 3),
    "rotate": ("rotate vectors", 4 + 3 + 3),
    **motion.MOTION_TASKS,
}

#: The six rotation tasks (the targets of the notes' conversions), and the three of rigid
#: motions (issue 15: SE(3) exp and log, absolute orientation), which have targets of their own.
ROTATION_TASKS = ("q2m", "m2q", "mul", "rv2m", "m2rv", "rotate")
MOTION_TASKS = tuple(motion.MOTION_TASKS)


def task_sizes(task, sizes):
    """The N at which ``task`` is timed: the run's sizes up to the task's ``MAX_N``."""
    limit = motion.MAX_N.get(task)
    return tuple(n for n in sizes if limit is None or n <= limit)


def random_quaternions(rng, n):
    """Uniformly distributed random rotations as unit quaternions (both signs of w)."""
    q = rng.normal(size=(n, 4))
    return q / np.linalg.norm(q, axis=-1, keepdims=True)


def rotvec_from_quat(q):
    """Minimal rotation vectors (angle in [0, pi]) of unit quaternions, float64."""
    q = np.where(q[..., :1] < 0, -q, q)
    s = np.linalg.norm(q[..., 1:], axis=-1)
    angle = 2 * np.arctan2(s, q[..., 0])
    return q[..., 1:] * np.divide(angle, s, out=np.full_like(s, 2.0), where=s > 0)[..., None]


class Case:
    """Inputs of one task, their exact reference output, and labels for the hard cases."""

    def __init__(self, task, inputs, reference, labels=None, alternative=None):
        self.task, self.inputs, self.reference = task, inputs, reference
        self.labels = labels
        # se3_log: the twist of the other direction of the axis (the same motion) where the
        # angle is within rounding of pi, else the reference itself
        self.alternative = alternative


def make_case(task, rng, n, conditioned=False):
    """n random inputs of ``task`` and the reference output. ``conditioned``: for the checks
    of the mappings (``verify``), logs of rigid motions only of angles up to 0.9 pi, where
    the log is well conditioned for every method (near pi a method that takes the angle
    from the trace, as spatialmath's does, loses digits: its accuracy, not its mapping)."""
    q = random_quaternions(rng, n)
    if task == "q2m":
        return Case(task, (q,), ref.matrix_from_quat(q))
    if task == "m2q":
        return Case(task, (ref.matrix_from_quat(q).astype(np.float64),), ref.unit(q))
    if task == "mul":
        p = random_quaternions(rng, n)
        return Case(task, (p, q), ref.quat_product(p, q))
    if task == "rv2m":
        r = rotvec_from_quat(q)
        return Case(task, (r,), ref.matrix_from_rotvec(r))
    if task == "m2rv":
        r = rotvec_from_quat(q)
        return Case(task, (ref.matrix_from_rotvec(r).astype(np.float64),), r.astype(LD))
    if task == "rotate":
        v = rng.normal(size=(n, 3))
        v /= np.linalg.norm(v, axis=-1, keepdims=True)  # unit: absolute = relative error
        return Case(task, (q, v), ref.rotate(q, v))
    if task in ("se3_exp", "se3_log"):
        r = rotvec_from_quat(q) * (0.9 if conditioned and task == "se3_log" else 1.0)
        xi = motion.random_twists(rng, n, r)
        T = motion.se3_exp_ld(xi)
        if task == "se3_exp":
            return Case(task, (xi,), T)
        T64 = T.astype(np.float64)
        reference, alt = motion.se3_log_reference_ld(xi[:, 3:], T64[:, :3, 3])
        return Case(task, (T64,), reference, alternative=alt)
    if task == "absolute_orientation":
        a, b = motion.registration_problems(rng, ref.matrix_from_quat(q).astype(np.float64))
        return Case(task, (a, b), motion.registration_ld(a, b))
    raise KeyError(task)


HARD_AXES = [(1, 0, 0), (0, 1, 0), (0, 0, 1), (-1, 0, 0), (0, -1, 0), (0, 0, -1),
             (1, 1, 0), (1, 0, 1), (0, 1, 1), (1, -1, 0), (1, 1, 1), (-1, 1, 1), (1, -1, 1),
             (1, 1, -1)]
HARD_ANGLES = [("0", 0.0), ("1e-12", 1e-12), ("1e-8", 1e-8), ("pi-1e-8", math.pi - 1e-8),
               ("pi", math.pi)]


def _axis_name(a):
    return "(" + ",".join(str(c) for c in a) + ")"


def hard_quaternions():
    """[cos(t/2), sin(t/2) e] for every hard axis and angle, [0, e] (w = 0), and their negatives."""
    axes = ref.unit(np.array(HARD_AXES, dtype=LD))
    qs, labels = [], []
    for a, e in zip(HARD_AXES, axes, strict=True):
        for name, t in HARD_ANGLES:
            h = LD(t) / 2
            qs.append(np.concatenate([[np.cos(h)], np.sin(h) * e]))
            labels.append(f"axis {_axis_name(a)}, angle {name}")
        qs.append(np.concatenate([[LD(0)], e]))
        labels.append(f"axis {_axis_name(a)}, w = 0")
    qs = np.array(qs).astype(np.float64)
    return (np.concatenate([qs, -qs]),
            labels + [f"-q of {label}" for label in labels])


def hard_rotvecs():
    axes = ref.unit(np.array(HARD_AXES, dtype=LD)).astype(np.float64)
    rs, labels = [], []
    for a, e in zip(HARD_AXES, axes, strict=True):
        for name, t in HARD_ANGLES:
            rs.append(e * t)
            labels.append(f"axis {_axis_name(a)}, angle {name}")
    return np.array(rs), labels


def make_hard_case(task):
    q, qlabels = hard_quaternions()
    if task == "q2m":
        return Case(task, (q,), ref.matrix_from_quat(q), qlabels)
    if task == "m2q":
        return Case(task, (ref.matrix_from_quat(q).astype(np.float64),), ref.unit(q), qlabels)
    if task == "mul":
        # every hard quaternion times itself and times its neighbour in the list
        n = len(q)
        p = np.concatenate([q, q])
        other = np.concatenate([q, np.roll(q, 1, axis=0)])
        labels = [f"({qlabels[i]}) * itself" for i in range(n)]
        labels += [f"({qlabels[i]}) * ({qlabels[i - 1]})" for i in range(n)]
        return Case(task, (p, other), ref.quat_product(p, other), labels)
    if task == "rv2m":
        r, labels = hard_rotvecs()
        return Case(task, (r,), ref.matrix_from_rotvec(r), labels)
    if task == "m2rv":
        r, labels = hard_rotvecs()
        return Case(task, (ref.matrix_from_rotvec(r).astype(np.float64),), r.astype(LD), labels)
    if task == "rotate":
        vs = [(1, 0, 0), (0, 1, 0), (0, 0, 1), (1, 2, 3), (-3, 1, 2)]
        picks = [vs[i % len(vs)] for i in range(len(q))]
        v = ref.unit(np.array(picks, dtype=LD)).astype(np.float64)
        labels = [f"{label}, v along {_axis_name(x)}"
                  for label, x in zip(qlabels, picks, strict=True)]
        return Case(task, (q, v), ref.rotate(q, v), labels)
    if task in motion.MOTION_TASKS:
        return _make_hard_motion_case(task)
    raise KeyError(task)


def _make_hard_motion_case(task):
    """Every hard angle about the fixed and random axes, unit translations (mpmath)."""
    r, labels = motion.hard_rotvecs()
    xi = np.concatenate([motion.hard_translations(len(r)), r], axis=-1)
    if task == "absolute_orientation":
        xi[:, :3] = 0
    T = motion.se3_exp_mp(xi)
    if task == "se3_exp":
        return Case(task, (xi,), T, labels)
    T64 = T.astype(np.float64)
    if task == "se3_log":
        reference, alt = motion.se3_log_reference_mp(r, T64[:, :3, 3])
        return Case(task, (T64,), reference, labels, alternative=alt)
    a, b = motion.registration_problems(np.random.default_rng(motion.HARD_SEED + 2),
                                        T64[:, :3, :3], noise=0.0)
    return Case(task, (a, b), motion.registration_mp(a, b),
                [f"{label}, exact points" for label in labels])


# -- timing inputs: float64 only, no reference (cheap at large N) ---------------------------


def timing_inputs(task, rng, n):
    """Inputs for timing, made in float64 directly (no reference needed)."""
    q = random_quaternions(rng, n)
    if task == "q2m":
        return (q,)
    if task in ("m2q", "m2rv"):
        return (_matrices64(q),)
    if task == "mul":
        return (random_quaternions(rng, n), q)
    if task == "rv2m":
        return (rotvec_from_quat(q),)
    if task == "rotate":
        return (q, rng.normal(size=(n, 3)))
    if task == "se3_exp":
        return (motion.random_twists(rng, n, rotvec_from_quat(q)),)
    if task == "se3_log":
        T = np.zeros((n, 4, 4))
        T[:, :3, :3] = _matrices64(q)
        T[:, :3, 3] = rng.normal(size=(n, 3))
        T[:, 3, 3] = 1.0
        return (T,)
    if task == "absolute_orientation":
        return motion.registration_problems(rng, _matrices64(q))
    raise KeyError(task)


def _matrices64(q):
    """Active rotation matrices of unit quaternions in float64 (for large N, cheaper)."""
    w, x, y, z = np.moveaxis(q, -1, 0)
    R = np.empty(q.shape[:-1] + (3, 3))
    R[..., 0, 0] = 1 - 2 * (y * y + z * z)
    R[..., 0, 1] = 2 * (x * y - z * w)
    R[..., 0, 2] = 2 * (x * z + y * w)
    R[..., 1, 0] = 2 * (x * y + z * w)
    R[..., 1, 1] = 1 - 2 * (x * x + z * z)
    R[..., 1, 2] = 2 * (y * z - x * w)
    R[..., 2, 0] = 2 * (x * z - y * w)
    R[..., 2, 1] = 2 * (y * z + x * w)
    R[..., 2, 2] = 1 - 2 * (x * x + y * y)
    return R
