"""The six tasks, their inputs (random and hard), and the reference output of each case.

The references are evaluated in extended precision by ``tests/reference.py`` (shared with
the unit tests); matrix inputs are the reference matrices rounded to float64, so that a
library's error is measured against the exact answer for the input it was given.
"""

from __future__ import annotations

import math
import sys

import numpy as np

from rmbench import ROOT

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
}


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

    def __init__(self, task, inputs, reference, labels=None):
        self.task, self.inputs, self.reference = task, inputs, reference
        self.labels = labels


def make_case(task, rng, n):
    """n random inputs of ``task`` and the reference output."""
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
    raise KeyError(task)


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
