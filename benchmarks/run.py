#!/usr/bin/env python
"""Benchmark of rigidmotion against its peers: speed, accuracy and import cost.

Six tasks, each on N random inputs (fixed seed), every library through its own public API:

=========  ======================================================================
task       input -> output
=========  ======================================================================
q2m        unit quaternions [w, x, y, z] (N, 4) -> active rotation matrices (N, 3, 3)
m2q        active rotation matrices (N, 3, 3) -> unit quaternions [w, x, y, z] (N, 4)
mul        two batches of quaternions (N, 4), (N, 4) -> Hamilton products (N, 4)
rv2m       rotation vectors r = axis * angle (N, 3) -> active rotation matrices (N, 3, 3)
m2rv       active rotation matrices (N, 3, 3) -> rotation vectors (N, 3), |r| <= pi
rotate     quaternions (N, 4) and vectors (N, 3), paired -> rotated vectors (N, 3)
=========  ======================================================================

Every library gets the same arrays and must return plain float arrays in the layout above
(scalar first, active matrices). Converting to and from a library's own types (scipy's
``Rotation``, numpy-quaternion's dtype, quaternionic's array) is part of the timed call.
rigidmotion is called through its functions of active matrices and rotation vectors, which
take and return these layouts as they are. Each mapping is checked numerically against an
independent extended-precision reference and against rigidmotion before anything is timed.

The floor is numpy's ``a * b`` with ``a`` and ``b`` preallocated and the result freshly
allocated, the three arrays together as large as the task's input plus output: the time to
stream that many bytes through memory once, with one allocation, as numpy does it.

Usage::

    python benchmarks/run.py            # full run (~5-10 min on 2 cores), writes results.json
    python benchmarks/run.py --quick    # N up to 1e5, few repeats
    python benchmarks/run.py --smoke    # tiny N, one repeat: checks that everything runs
"""

from __future__ import annotations

import argparse
import dataclasses
import datetime
import gc
import hashlib
import importlib
import importlib.metadata
import inspect
import json
import math
import os
import pathlib
import platform
import statistics
import subprocess
import sys
import tempfile
import time
import warnings
from collections.abc import Callable

import numpy as np

HERE = pathlib.Path(__file__).resolve().parent
SEED = 20260101
LD = np.longdouble

MODES = {
    # sizes, repeats (samples per cell), minimum duration of one sample (s), the largest N at
    # which a per-item Python loop is measured (larger N is extrapolated linearly), the number
    # of random inputs of the accuracy check, the number of import timings.
    "full": dict(sizes=(1, 10**3, 10**5, 10**6), repeats=7, min_sample=0.05, loop_limit=10**3,
                 n_accuracy=10**5, import_repeats=15),
    "quick": dict(sizes=(1, 10**3, 10**5), repeats=3, min_sample=0.01, loop_limit=10**3,
                  n_accuracy=10**4, import_repeats=5),
    "smoke": dict(sizes=(1, 16), repeats=1, min_sample=0.0, loop_limit=1,
                  n_accuracy=200, import_repeats=1),
}

TASKS = {
    # name: (title, float64 values read + written per item)
    "q2m": ("quaternion → matrix", 4 + 9),
    "m2q": ("matrix → quaternion", 9 + 4),
    "mul": ("quaternion product", 4 + 4 + 4),
    "rv2m": ("rotation vector → matrix", 3 + 9),
    "m2rv": ("matrix → rotation vector", 9 + 3),
    "rotate": ("rotate vectors", 4 + 3 + 3),
}

LIBRARIES = {
    # key: (label, distribution name for the version, module to import)
    "rigidmotion": ("rigidmotion", "rigidmotion", "rigidmotion"),
    "scipy": ("scipy Rotation", "scipy", "scipy.spatial.transform"),
    "numpy-quaternion": ("numpy-quaternion", "numpy-quaternion", "quaternion"),
    "quaternionic": ("quaternionic", "quaternionic", "quaternionic"),
    "pytransform3d": ("pytransform3d (batch)", "pytransform3d",
                      "pytransform3d.batch_rotations"),
    "transforms3d": ("transforms3d (loop)", "transforms3d", "transforms3d"),
}

FORBIDDEN_IMPORTS = ("sympy", "scipy", "numba", "matplotlib")

# Agreement required of every mapping, against the reference and against rigidmotion, on
# well-conditioned random inputs (the accuracy section measures the real errors).
VERIFY_TOL = 1e-12


@dataclasses.dataclass
class Variant:
    library: str
    name: str          # "default", or what the faster path changes
    call: str          # the public call, as a user writes it
    fn: Callable
    default: bool = True
    loop: bool = False  # a Python loop over items (timed up to loop_limit, then extrapolated)


# --------------------------------------------------------------------------------------------
# The libraries, each through its public API
# --------------------------------------------------------------------------------------------

def _one_thread(fn):
    """``fn`` called with numba limited to one thread (the compiled path's serial loop)."""
    import numba

    def call(*args):
        threads = numba.get_num_threads()
        numba.set_num_threads(1)
        try:
            return fn(*args)
        finally:
            numba.set_num_threads(threads)
    return call


def _rigidmotion():
    import rigidmotion as rm
    from rigidmotion import _backend

    calls = {
        "q2m": ("rotation_matrix_from_quat(q)", rm.rotation_matrix_from_quat),
        "m2q": ("quat_from_rotation_matrix(R)", rm.quat_from_rotation_matrix),
        "mul": ("quat_mul(p, q)", rm.quat_mul),
        "rv2m": ("rotation_matrix_from_rotvec(r)", rm.rotation_matrix_from_rotvec),
        "m2rv": ("rotvec_from_rotation_matrix(R)", rm.rotvec_from_rotation_matrix),
        "rotate": ("quat_rotate(q, v)", rm.quat_rotate),
    }
    variants = {task: [("default", call, fn)] for task, (call, fn) in calls.items()}
    if _backend.backend() == "numba":
        # The compiled path spreads large batches over numba's threads; the same call on one
        # thread shows what the serial loop does (reported, not used for the targets).
        for task, (call, fn) in calls.items():
            variants[task].append(("one thread", f"{call} with numba.set_num_threads(1)",
                                   _one_thread(fn)))
    return variants


def _scipy():
    from scipy.spatial.transform import Rotation

    # scalar_first exists since scipy 1.14, assume_valid since 1.16 (checked, not assumed).
    if "scalar_first" in inspect.signature(Rotation.from_quat).parameters:
        def from_q(q):
            return Rotation.from_quat(q, scalar_first=True)

        def as_q(r):
            return r.as_quat(scalar_first=True)
        qin, qout = "from_quat(q, scalar_first=True)", ".as_quat(scalar_first=True)"
    else:
        def from_q(q):
            return Rotation.from_quat(q[..., [1, 2, 3, 0]])

        def as_q(r):
            return r.as_quat()[..., [3, 0, 1, 2]]
        qin, qout = "from_quat(q[..., [1, 2, 3, 0]])", ".as_quat()[..., [3, 0, 1, 2]]"

    tasks = {
        "q2m": [("default", f"R.{qin}.as_matrix()", lambda q: from_q(q).as_matrix())],
        "m2q": [("default", f"R.from_matrix(R){qout}", lambda R: as_q(Rotation.from_matrix(R)))],
        "mul": [("default", f"(R.{qin} * R.{qin.replace('(q', '(p')}){qout}",
                 lambda p, q: as_q(from_q(p) * from_q(q)))],
        "rv2m": [("default", "R.from_rotvec(r).as_matrix()",
                  lambda r: Rotation.from_rotvec(r).as_matrix())],
        "m2rv": [("default", "R.from_matrix(R).as_rotvec()",
                  lambda R: Rotation.from_matrix(R).as_rotvec())],
        "rotate": [("default", f"R.{qin}.apply(v)", lambda q, v: from_q(q).apply(v))],
    }
    if "assume_valid" in inspect.signature(Rotation.from_matrix).parameters:
        tasks["m2q"].append(("assume_valid", f"R.from_matrix(R, assume_valid=True){qout}",
                             lambda R: as_q(Rotation.from_matrix(R, assume_valid=True))))
        tasks["m2rv"].append(("assume_valid", "R.from_matrix(R, assume_valid=True).as_rotvec()",
                              lambda R: Rotation.from_matrix(R, assume_valid=True).as_rotvec()))
    return tasks


def _numpy_quaternion():
    import quaternion as nq

    A, F = nq.as_quat_array, nq.as_float_array  # views, no copies

    def rotate_sandwich(q, v):
        Q = A(q)
        return nq.as_vector_part(Q * nq.from_vector_part(v) * np.conjugate(Q))

    def rotate_matrix(q, v):
        return np.einsum("nij,nj->ni", nq.as_rotation_matrix(A(q)), v)

    return {
        "q2m": [("default", "as_rotation_matrix(as_quat_array(q))",
                 lambda q: nq.as_rotation_matrix(A(q)))],
        "m2q": [("default", "as_float_array(from_rotation_matrix(R))",
                 lambda R: F(nq.from_rotation_matrix(R)), "loop"),
                ("nonorthogonal=False", "as_float_array(from_rotation_matrix(R, False))",
                 lambda R: F(nq.from_rotation_matrix(R, nonorthogonal=False)))],
        "mul": [("default", "as_float_array(as_quat_array(p) * as_quat_array(q))",
                 lambda p, q: F(A(p) * A(q)))],
        "rv2m": [("default", "as_rotation_matrix(from_rotation_vector(r))",
                  lambda r: nq.as_rotation_matrix(nq.from_rotation_vector(r)))],
        "m2rv": [("default", "as_rotation_vector(from_rotation_matrix(R))",
                  lambda R: nq.as_rotation_vector(nq.from_rotation_matrix(R)), "loop"),
                 ("nonorthogonal=False", "as_rotation_vector(from_rotation_matrix(R, False))",
                  lambda R: nq.as_rotation_vector(nq.from_rotation_matrix(R,
                                                                          nonorthogonal=False)))],
        # rotate_vectors(q, v) rotates every vector by every quaternion (an outer product), so
        # the paired task uses the two formulas its documentation recommends instead.
        "rotate": [("default", "as_vector_part(Q * from_vector_part(v) * Q.conj())",
                    rotate_sandwich),
                   ("matrix", "einsum(as_rotation_matrix(Q), v)", rotate_matrix)],
    }


def _quaternionic():
    import quaternionic as qn

    QA = qn.array

    def rotate_sandwich(q, v):
        Q = QA(q)
        return np.asarray((Q * QA.from_vector_part(v) * Q.conjugate()).vector)

    def rotate_matrix(q, v):
        return np.einsum("nij,nj->ni", QA(q).to_rotation_matrix, v)

    return {
        "q2m": [("default", "array(q).to_rotation_matrix", lambda q: QA(q).to_rotation_matrix)],
        "m2q": [("default", "array.from_rotation_matrix(R).ndarray",
                 lambda R: QA.from_rotation_matrix(R).ndarray, "loop"),
                ("nonorthogonal=False", "array.from_rotation_matrix(R, False).ndarray",
                 lambda R: QA.from_rotation_matrix(R, nonorthogonal=False).ndarray)],
        "mul": [("default", "(array(p) * array(q)).ndarray", lambda p, q: (QA(p) * QA(q)).ndarray)],
        "rv2m": [("default", "array.from_rotation_vector(r).to_rotation_matrix",
                  lambda r: QA.from_rotation_vector(r).to_rotation_matrix)],
        "m2rv": [("default", "array.from_rotation_matrix(R).to_rotation_vector",
                  lambda R: np.asarray(QA.from_rotation_matrix(R).to_rotation_vector), "loop"),
                 ("nonorthogonal=False", "array.from_rotation_matrix(R, False).to_rotation_vector",
                  lambda R: np.asarray(QA.from_rotation_matrix(R, nonorthogonal=False)
                                       .to_rotation_vector))],
        "rotate": [("default", "(Q * array.from_vector_part(v) * Q.conjugate()).vector",
                    rotate_sandwich),
                   ("matrix", "einsum(Q.to_rotation_matrix, v)", rotate_matrix)],
    }


def _pytransform3d():
    from pytransform3d import batch_rotations as pbr

    def m2rv(R):
        a = pbr.axis_angles_from_matrices(R)
        return a[..., :3] * a[..., 3:]

    # No batch function rotates vectors by quaternions: convert to matrices, then multiply.
    def rotate(q, v):
        return np.einsum("nij,nj->ni", pbr.matrices_from_quaternions(q), v)

    def rotate_unnormalised(q, v):
        return np.einsum("nij,nj->ni",
                         pbr.matrices_from_quaternions(q, normalize_quaternions=False), v)

    return {
        "q2m": [("default", "matrices_from_quaternions(q)", pbr.matrices_from_quaternions),
                ("normalize_quaternions=False",
                 "matrices_from_quaternions(q, normalize_quaternions=False)",
                 lambda q: pbr.matrices_from_quaternions(q, normalize_quaternions=False))],
        "m2q": [("default", "quaternions_from_matrices(R)", pbr.quaternions_from_matrices)],
        "mul": [("default", "batch_concatenate_quaternions(p, q)",
                 pbr.batch_concatenate_quaternions)],
        "rv2m": [("default", "matrices_from_compact_axis_angles(r)",
                  pbr.matrices_from_compact_axis_angles)],
        "m2rv": [("default", "a = axis_angles_from_matrices(R); a[:, :3] * a[:, 3:]", m2rv)],
        "rotate": [("default", "einsum(matrices_from_quaternions(q), v)", rotate),
                   ("normalize_quaternions=False",
                    "einsum(matrices_from_quaternions(q, normalize_quaternions=False), v)",
                    rotate_unnormalised)],
    }


def _transforms3d():
    from transforms3d import axangles, quaternions

    def m2rv(R):
        out = np.empty(R.shape[:-1])
        for i, M in enumerate(R):
            axis, angle = axangles.mat2axangle(M)
            out[i] = axis * angle
        return out

    return {
        "q2m": [("default", "[quat2mat(x) for x in q]",
                 lambda q: np.array([quaternions.quat2mat(x) for x in q]), "loop")],
        "m2q": [("default", "[mat2quat(M) for M in R]",
                 lambda R: np.array([quaternions.mat2quat(M) for M in R]), "loop")],
        "mul": [("default", "[qmult(a, b) for a, b in zip(p, q)]",
                 lambda p, q: np.array([quaternions.qmult(a, b)
                                        for a, b in zip(p, q, strict=True)]), "loop")],
        "rv2m": [("default", "[axangle2mat(x, norm(x)) for x in r]",
                  lambda r: np.array([axangles.axangle2mat(x, np.linalg.norm(x)) for x in r]),
                  "loop")],
        "m2rv": [("default", "[e * a for e, a in map(mat2axangle, R)]", m2rv, "loop")],
        "rotate": [("default", "[rotate_vector(x, y) for x, y in zip(v, q)]",
                    lambda q, v: np.array([quaternions.rotate_vector(x, y)
                                           for x, y in zip(v, q, strict=True)]), "loop")],
    }


BUILDERS = {
    "rigidmotion": _rigidmotion,
    "scipy": _scipy,
    "numpy-quaternion": _numpy_quaternion,
    "quaternionic": _quaternionic,
    "pytransform3d": _pytransform3d,
    "transforms3d": _transforms3d,
}


def load_libraries():
    """Import every library that is installed; return its variants per task and its info."""
    variants = {task: [] for task in TASKS}
    info = {}
    for key, (label, dist, module) in LIBRARIES.items():
        entry = {"label": label, "module": module}
        try:
            entry["version"] = importlib.metadata.version(dist)
        except importlib.metadata.PackageNotFoundError:
            entry["version"] = None
        try:
            table = BUILDERS[key]()
        except ImportError as exc:
            entry["installed"] = False
            entry["note"] = f"not installed ({exc.__class__.__name__}: {exc})"
            info[key] = entry
            continue
        entry["installed"] = True
        for task, rows in table.items():
            for i, row in enumerate(rows):
                name, call, fn = row[:3]
                variants[task].append(Variant(key, name, call, fn, default=i == 0,
                                              loop=len(row) > 3 and row[3] == "loop"))
        info[key] = entry
    if "scipy" in info and info["scipy"]["installed"]:
        from scipy.spatial.transform import Rotation
        info["scipy"]["assume_valid_keyword"] = (
            "assume_valid" in inspect.signature(Rotation.from_matrix).parameters)
    return variants, info


# --------------------------------------------------------------------------------------------
# Inputs and exact references (numpy longdouble: 64-bit significand on x86-64)
# --------------------------------------------------------------------------------------------

def random_quaternions(rng, n):
    """Uniformly distributed random rotations as unit quaternions (both signs of w)."""
    q = rng.normal(size=(n, 4))
    return q / np.linalg.norm(q, axis=-1, keepdims=True)


def ld_unit(q):
    q = np.asarray(q, dtype=LD)
    return q / np.sqrt(np.sum(q * q, axis=-1, keepdims=True))


def ld_skew(v):
    z = np.zeros(v.shape[:-1], dtype=LD)
    x, y, w = v[..., 0], v[..., 1], v[..., 2]
    return np.stack([np.stack([z, -w, y], -1), np.stack([w, z, -x], -1),
                     np.stack([-y, x, z], -1)], -2)


def ref_matrix_from_quat(q):
    """Active R(q) = (w^2 - v.v) I + 2 v v^T + 2 w [v]x of the normalised q, in longdouble."""
    q = ld_unit(q)
    w, v = q[..., 0], q[..., 1:]
    eye = np.eye(3, dtype=LD)
    return ((w * w - np.sum(v * v, -1))[..., None, None] * eye
            + 2 * v[..., :, None] * v[..., None, :] + 2 * w[..., None, None] * ld_skew(v))


def ref_matrix_from_rotvec(r):
    """Rodrigues: R = cos t I + 2 sin^2(t/2) e e^T + sin t [e]x, t = |r|, in longdouble."""
    r = np.asarray(r, dtype=LD)
    t = np.sqrt(np.sum(r * r, -1))
    e = r / np.where(t == 0, 1, t)[..., None]
    eye = np.eye(3, dtype=LD)
    return (np.cos(t)[..., None, None] * eye
            + (2 * np.sin(t / 2) ** 2)[..., None, None] * e[..., :, None] * e[..., None, :]
            + np.sin(t)[..., None, None] * ld_skew(e))


def ref_product(p, q):
    p, q = np.asarray(p, dtype=LD), np.asarray(q, dtype=LD)
    s, v, t, u = p[..., 0], p[..., 1:], q[..., 0], q[..., 1:]
    w = s * t - np.sum(v * u, -1)
    vec = s[..., None] * u + t[..., None] * v + np.cross(v, u)
    return np.concatenate([w[..., None], vec], -1)


def ref_rotate(q, v):
    return np.einsum("nij,nj->ni", ref_matrix_from_quat(q), np.asarray(v, dtype=LD))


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
        return Case(task, (q,), ref_matrix_from_quat(q))
    if task == "m2q":
        return Case(task, (ref_matrix_from_quat(q).astype(np.float64),), ld_unit(q))
    if task == "mul":
        p = random_quaternions(rng, n)
        return Case(task, (p, q), ref_product(p, q))
    if task == "rv2m":
        r = rotvec_from_quat(q)
        return Case(task, (r,), ref_matrix_from_rotvec(r))
    if task == "m2rv":
        r = rotvec_from_quat(q)
        return Case(task, (ref_matrix_from_rotvec(r).astype(np.float64),), r.astype(LD))
    if task == "rotate":
        v = rng.normal(size=(n, 3))
        v /= np.linalg.norm(v, axis=-1, keepdims=True)  # unit: absolute = relative error
        return Case(task, (q, v), ref_rotate(q, v))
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
    axes = ld_unit(np.array(HARD_AXES, dtype=LD))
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
    axes = ld_unit(np.array(HARD_AXES, dtype=LD)).astype(np.float64)
    rs, labels = [], []
    for a, e in zip(HARD_AXES, axes, strict=True):
        for name, t in HARD_ANGLES:
            rs.append(e * t)
            labels.append(f"axis {_axis_name(a)}, angle {name}")
    return np.array(rs), labels


def make_hard_case(task):
    q, qlabels = hard_quaternions()
    if task == "q2m":
        return Case(task, (q,), ref_matrix_from_quat(q), qlabels)
    if task == "m2q":
        return Case(task, (ref_matrix_from_quat(q).astype(np.float64),), ld_unit(q), qlabels)
    if task == "mul":
        # every hard quaternion times itself and times its neighbour in the list
        n = len(q)
        p = np.concatenate([q, q])
        other = np.concatenate([q, np.roll(q, 1, axis=0)])
        labels = [f"({qlabels[i]}) * itself" for i in range(n)]
        labels += [f"({qlabels[i]}) * ({qlabels[i - 1]})" for i in range(n)]
        return Case(task, (p, other), ref_product(p, other), labels)
    if task == "rv2m":
        r, labels = hard_rotvecs()
        return Case(task, (r,), ref_matrix_from_rotvec(r), labels)
    if task == "m2rv":
        r, labels = hard_rotvecs()
        return Case(task, (ref_matrix_from_rotvec(r).astype(np.float64),), r.astype(LD), labels)
    if task == "rotate":
        vs = [(1, 0, 0), (0, 1, 0), (0, 0, 1), (1, 2, 3), (-3, 1, 2)]
        picks = [vs[i % len(vs)] for i in range(len(q))]
        v = ld_unit(np.array(picks, dtype=LD)).astype(np.float64)
        labels = [f"{label}, v along {_axis_name(x)}"
                  for label, x in zip(qlabels, picks, strict=True)]
        return Case(task, (q, v), ref_rotate(q, v), labels)
    raise KeyError(task)


# A rotation vector of angle t and its equivalent r - 2 pi r / |r| (angle 2 pi - t) are both
# minimal only where t is within rounding of pi; only there is the second one accepted.
PI_WINDOW = 1e-15


def errors(task, out, ref, equivalent=False):
    """Per-item error of an output against the reference.

    Matrices, products and rotated vectors (unit vectors here): the largest absolute entry error.
    Quaternions from matrices: the same, up to the sign (q and -q are one rotation).
    Rotation vectors: against the minimal reference r (angle in [0, pi]); at an angle within
    PI_WINDOW of pi also against r - 2 pi r / |r|, so that either direction of the axis counts
    as correct there. With ``equivalent=True`` that second form is accepted at every angle:
    the error of the rotation described, whatever representative the library returns.
    """
    out = np.asarray(out, dtype=LD)
    axes = tuple(range(1, ref.ndim))
    if task == "m2q":
        return np.minimum(np.max(np.abs(out - ref), axis=axes),
                          np.max(np.abs(out + ref), axis=axes))
    if task == "m2rv":
        t = np.sqrt(np.sum(ref * ref, -1))
        alt = ref - (2 * LD(np.pi)) * ref / np.where(t == 0, 1, t)[..., None]
        use = (t > 0) & (equivalent | (t > LD(np.pi) - LD(PI_WINDOW)))
        alt = np.where(use[..., None], alt, ref)
        return np.minimum(np.max(np.abs(out - ref), axis=-1), np.max(np.abs(out - alt), axis=-1))
    return np.max(np.abs(out - ref), axis=axes)


def canonical(out):
    return np.asarray(out, dtype=np.float64)


# --------------------------------------------------------------------------------------------
# Verification of every mapping, before anything is timed
# --------------------------------------------------------------------------------------------

def verify(variants, rng, n):
    """Every variant must agree with the exact reference and with rigidmotion on n inputs."""
    checks = []
    for task in TASKS:
        case = make_case(task, rng, n)
        ours = None
        for v in variants[task]:
            out = canonical(v.fn(*case.inputs))
            expected_shape = case.reference.shape
            assert out.shape == expected_shape, (
                f"{v.library} {v.name} {task}: shape {out.shape}, expected {expected_shape}")
            # Rotation vectors: the same rotation is enough here (minimality is reported by
            # the accuracy check).
            err_ref = float(np.max(errors(task, out, case.reference, equivalent=True)))
            if v.library == "rigidmotion":
                ours = out
            assert ours is not None, "rigidmotion must come first"
            err_rm = float(np.max(errors(task, out, ours.astype(LD), equivalent=True)))
            assert err_ref < VERIFY_TOL and err_rm < VERIFY_TOL, (
                f"mapping of {v.library} ({v.name}) for {task} disagrees: "
                f"{err_ref:.2e} from the reference, {err_rm:.2e} from rigidmotion")
            checks.append({"task": task, "library": v.library, "variant": v.name, "n": n,
                           "max_diff_reference": err_ref, "max_diff_rigidmotion": err_rm})
    return checks


# --------------------------------------------------------------------------------------------
# Timing
# --------------------------------------------------------------------------------------------

def _sample(fn, args, number):
    t0 = time.perf_counter()
    for _ in range(number):
        fn(*args)
    return time.perf_counter() - t0


def measure(fn, args, repeats, min_sample):
    """Median time of one warm call: warm up, choose a loop count, take ``repeats`` samples."""
    gc.collect()
    enabled = gc.isenabled()
    gc.disable()
    try:
        fn(*args)  # warm-up: JIT compilation, caches, first-touch of memory
        first = _sample(fn, args, 1)
        number = 1
        if first < min_sample:
            number = max(1, math.ceil(min_sample / max(first, 1e-7)))
            samples = [_sample(fn, args, number) / number for _ in range(repeats)]
        else:
            samples = [first] + [_sample(fn, args, 1) for _ in range(repeats - 1)]
    finally:
        if enabled:
            gc.enable()
    return statistics.median(samples), number, samples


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


def floor_call(values_per_item, n):
    """numpy a * b, the three arrays together holding values_per_item * n float64 values."""
    m = max(1, math.ceil(values_per_item * n / 3))
    a, b = np.full(m, 1.000001), np.full(m, 0.999999)
    return np.multiply, (a, b)


def run_timings(variants, cfg, rng, log):
    results = {}
    for task, (title, values) in TASKS.items():
        log(f"timing {task} ({title})")
        rows = [{"library": v.library, "variant": v.name, "call": v.call, "default": v.default,
                 "loop": v.loop, "times": {}, "min_times": {}, "extrapolated": {},
                 "loops": {}}
                for v in variants[task]]
        floor = {"times": {}, "min_times": {}, "call": "np.multiply(a, b)",
                 "values_per_item": values}
        for n in cfg["sizes"]:
            args = timing_inputs(task, rng, n)
            for v, row in zip(variants[task], rows, strict=True):
                if v.loop and n > cfg["loop_limit"]:
                    n0 = max(k for k in cfg["sizes"] if k <= cfg["loop_limit"])
                    row["times"][str(n)] = row["times"][str(n0)] * n / n0
                    row["extrapolated"][str(n)] = n0
                    continue
                t, number, samples = measure(v.fn, args, cfg["repeats"], cfg["min_sample"])
                row["times"][str(n)] = t
                row["min_times"][str(n)] = min(samples)
                row["loops"][str(n)] = number
            fn, fargs = floor_call(values, n)
            t, _, samples = measure(fn, fargs, cfg["repeats"], cfg["min_sample"])
            floor["times"][str(n)] = t
            floor["min_times"][str(n)] = min(samples)
            del args, fargs
            log(f"  N={n:>8}: " + "  ".join(
                f"{r['library']}/{r['variant']}={r['times'][str(n)] * 1e3:.3g}ms"
                for r in rows if r["default"]) + f"  floor={floor['times'][str(n)] * 1e3:.3g}ms")
        results[task] = {"title": title, "bytes_per_item": 8 * values, "variants": rows,
                         "floor": floor}
    return results


# --------------------------------------------------------------------------------------------
# Accuracy
# --------------------------------------------------------------------------------------------

def evaluate(task, v, case):
    """Run one variant on a case: errors, NaNs, warnings, exceptions."""
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        try:
            out = canonical(v.fn(*case.inputs))
        except Exception as exc:  # a peer may refuse a hard case: that is a result too
            return {"exception": f"{exc.__class__.__name__}: {exc}"[:200]}
    messages = sorted({f"{w.category.__name__}: {w.message}"[:160] for w in caught})
    bad = ~np.isfinite(out)
    nonfinite = bad.reshape(len(out), -1).any(axis=1)
    err = errors(task, out, case.reference)
    err = np.where(nonfinite, np.inf, err)
    worst = int(np.argmax(err))
    result = {"n": len(out),
              "max_error": float(err[worst]) if np.isfinite(err[worst]) else None,
              "nan": bool(np.isnan(out).any()), "nonfinite_items": int(nonfinite.sum()),
              "warnings": messages}
    if case.labels is not None:
        result["worst_case"] = case.labels[worst]
    if task == "m2rv":
        eq = np.where(nonfinite, np.inf, errors(task, out, case.reference, equivalent=True))
        result["max_error_equivalent"] = (float(np.max(eq)) if np.all(np.isfinite(eq))
                                          else None)
        norms = np.linalg.norm(out, axis=-1)
        result["max_angle_minus_pi"] = float(np.nanmax(norms) - np.pi)
        result["minimal"] = bool(np.all(norms <= np.pi * (1 + 4 * np.finfo(float).eps)))
    return result


def run_accuracy(variants, cfg, rng, log):
    rows = []
    for task in TASKS:
        log(f"accuracy {task}")
        random_case = make_case(task, rng, cfg["n_accuracy"])
        hard_case = make_hard_case(task)
        for v in variants[task]:
            rows.append({"task": task, "library": v.library, "variant": v.name,
                         "default": v.default,
                         "random": evaluate(task, v, random_case),
                         "hard": evaluate(task, v, hard_case)})
    return rows


# --------------------------------------------------------------------------------------------
# Import cost
# --------------------------------------------------------------------------------------------

_INCREMENT = """
import json, sys, time
import numpy
before = set(sys.modules)
t0 = time.perf_counter()
import {module}
t1 = time.perf_counter()
print(json.dumps({{"seconds": t1 - t0, "modules": sorted(set(sys.modules) - before)}}))
"""


def _python(code, env):
    t0 = time.perf_counter()
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                         check=True, env=env)
    return time.perf_counter() - t0, out.stdout


def run_imports(info, repeats, log, cache_dir):
    """Import costs in fresh interpreters, with warm bytecode caches (as a user has them).

    PYTHONDONTWRITEBYTECODE may be set on this machine; the subprocesses get a private
    PYTHONPYCACHEPREFIX instead, filled by one untimed import of each module first.
    """
    log("import times")
    env = {k: v for k, v in os.environ.items() if k != "PYTHONDONTWRITEBYTECODE"}
    env["PYTHONPYCACHEPREFIX"] = str(cache_dir)
    for entry in info.values():
        if entry["installed"]:
            _python(f"import numpy, {entry['module']}", env)
    wall_numpy, wall_rm, increments = [], [], {}
    for _ in range(repeats):  # interleaved, so that drift affects both alike
        wall_numpy.append(_python("import numpy", env)[0])
        wall_rm.append(_python("import rigidmotion", env)[0])
    modules = None
    for key, entry in info.items():
        if not entry["installed"]:
            continue
        samples = []
        # the peers' import costs are context, measured fewer times
        for _ in range(repeats if key == "rigidmotion" else max(1, repeats // 3)):
            data = json.loads(_python(_INCREMENT.format(module=entry["module"]), env)[1])
            samples.append(data["seconds"])
            if key == "rigidmotion":
                modules = data["modules"]
        increments[key] = statistics.median(samples)
    top = sorted({m.split(".")[0] for m in modules})
    forbidden = [m for m in FORBIDDEN_IMPORTS if m in top]
    return {
        "repeats": repeats,
        "bytecode": "cached (a private PYTHONPYCACHEPREFIX, warmed by one untimed import)",
        "python_import_numpy_s": statistics.median(wall_numpy),
        "python_import_rigidmotion_s": statistics.median(wall_rm),
        "rigidmotion_minus_numpy_s": statistics.median(wall_rm) - statistics.median(wall_numpy),
        "after_numpy_in_process_s": increments,
        "rigidmotion_modules": [m for m in modules if m.split(".")[0] == "rigidmotion"],
        "rigidmotion_other_top_level_modules": [m for m in top if m != "rigidmotion"],
        "forbidden_checked": list(FORBIDDEN_IMPORTS),
        "forbidden_imported": forbidden,
    }


_FIRST_CALLS = """
import time
t0 = time.perf_counter()
import numpy as np
import rigidmotion as rm
t1 = time.perf_counter()
q = np.array([[0.5, 0.5, 0.5, 0.5]]); v = np.array([[1.0, 2.0, 3.0]])
R = rm.rotation_matrix_from_quat(q)
rm.quat_from_rotation_matrix(R); rm.quat_mul(q, q)
rm.rotation_matrix_from_rotvec(v); rm.rotvec_from_rotation_matrix(R); rm.quat_rotate(q, v)
t2 = time.perf_counter()
# a large batch: the parallel loops (compiled separately) when numba has several threads
q = np.tile(q, (8192, 1)); v = np.tile(v, (8192, 1)); R = rm.rotation_matrix_from_quat(q)
rm.quat_from_rotation_matrix(R); rm.quat_mul(q, q)
rm.rotation_matrix_from_rotvec(v); rm.rotvec_from_rotation_matrix(R); rm.quat_rotate(q, v)
t3 = time.perf_counter()
import json
print(json.dumps({"import_s": t1 - t0, "first_calls_s": t2 - t1, "first_large_calls_s": t3 - t2}))
"""


def run_compile(log, cache_dir):
    """First calls of the six tasks' functions in fresh processes, on the compiled path.

    Once with an empty numba cache (compiling every kernel the six calls use), then twice more
    with the cache that the first process wrote (loading the compiled kernels from disk).
    """
    log("compiled path: first-call times")
    env = dict(os.environ, NUMBA_CACHE_DIR=str(cache_dir), RIGIDMOTION_BACKEND="numba")
    runs = [json.loads(_python(_FIRST_CALLS, env)[1]) for _ in range(3)]
    return {
        "what": "the first call of each of the six tasks' functions on one item, in a fresh "
                "process; 'empty cache' compiles, 'cached' loads numba's on-disk cache; then "
                "the first calls on 8192 items (the parallel loops)",
        "empty_cache_first_calls_s": runs[0]["first_calls_s"],
        "cached_first_calls_s": min(r["first_calls_s"] for r in runs[1:]),
        "empty_cache_first_large_calls_s": runs[0]["first_large_calls_s"],
        "cached_first_large_calls_s": min(r["first_large_calls_s"] for r in runs[1:]),
        "import_rigidmotion_s": min(r["import_s"] for r in runs),
    }


def run_overhead(rm_backend, log):
    """Per-call cost of validation at N = 1: each task's call against its bare kernel call.

    The kernel call is what remains when the arguments are already validated float64 arrays
    of the flattened layout and the output is preallocated: ``_backend.run_guarded`` on the
    guarded kernel the public function calls first.
    """
    import rigidmotion as rm
    from rigidmotion import _backend
    from rigidmotion._generated import axis_angle as g_aa
    from rigidmotion._generated import euler_parameters as g_ep
    from rigidmotion._generated import quaternion as g_q
    from rigidmotion._generated import quaternion_rotation as g_qr

    log("validation overhead at N = 1")
    q, v = np.array([[0.5, 0.5, 0.5, 0.5]]), np.array([[0.1, 0.2, 0.3]])
    R = rm.rotation_matrix_from_quat(q)
    cases = {
        "q2m": (rm.rotation_matrix_from_quat, (q,), g_ep.rotation_matrix_from_quat,
                (q, np.empty((1, 3, 3)))),
        "m2q": (rm.quat_from_rotation_matrix, (R,), g_ep.quat_from_rotation_matrix,
                (R, np.empty((1, 4)))),
        "mul": (rm.quat_mul, (q, q), g_q.quat_mul_checked, (q, q, np.empty((1, 4)))),
        "rv2m": (rm.rotation_matrix_from_rotvec, (v,), g_aa.rotation_matrix_from_rotvec,
                 (v, np.empty((1, 3, 3)))),
        "m2rv": (rm.rotvec_from_rotation_matrix, (R,), g_ep.rotvec_from_rotation_matrix,
                 (R, np.empty((1, 3)))),
        "rotate": (rm.quat_rotate, (q, v), g_qr.quat_rotate, (q, v, np.empty((1, 3)))),
    }
    out = {"backend": rm_backend}
    for task, (public, args, kernel, kargs) in cases.items():
        t_public = measure(public, args, 5, 0.05)[0]
        t_kernel = measure(lambda *a, k=kernel: _backend.run_guarded(k, *a), kargs, 5, 0.05)[0]
        out[task] = {"call_s": t_public, "kernel_s": t_kernel,
                     "validation_and_allocation_s": t_public - t_kernel}
    return out


# --------------------------------------------------------------------------------------------
# Machine
# --------------------------------------------------------------------------------------------

def machine_info():
    cpu, flags = platform.machine(), []
    try:
        for line in pathlib.Path("/proc/cpuinfo").read_text().splitlines():
            key, _, value = line.partition(":")
            if key.strip() == "model name":
                cpu = value.strip()
            elif key.strip() == "flags" and not flags:
                flags = value.split()
    except OSError:
        pass
    memory = None
    try:
        for line in pathlib.Path("/proc/meminfo").read_text().splitlines():
            if line.startswith("MemTotal:"):
                memory = round(int(line.split()[1]) / 2**20, 1)
    except OSError:
        pass
    try:
        affinity = len(os.sched_getaffinity(0))
    except AttributeError:
        affinity = None
    config = np.show_config(mode="dicts")
    deps = config.get("Build Dependencies", {})
    blas = {k: {f: deps[k].get(f) for f in ("name", "version", "openblas configuration")
                if f in deps[k]} for k in ("blas", "lapack") if k in deps}
    simd = config.get("SIMD Extensions", {})
    env = {k: v for k, v in sorted(os.environ.items())
           if any(s in k for s in ("BLAS", "OMP_", "MKL", "NUMBA", "NUMEXPR", "NVPL",
                                   "VECLIB", "PYTHONHASHSEED", "PYTHONDONTWRITEBYTECODE"))}
    return {
        "cpu_model": cpu,
        "cpu_flags_avx": sorted(f for f in flags if f.startswith(("avx", "fma", "sse4"))),
        "logical_cpus": os.cpu_count(),
        "usable_cpus": affinity,
        "memory_gib": memory,
        "os": platform.platform(),
        "python": platform.python_version(),
        "python_implementation": platform.python_implementation(),
        "numpy": np.__version__,
        "numpy_blas": blas,
        "numpy_simd": simd,
        "longdouble_eps": float(np.finfo(np.longdouble).eps),
        "load_average_at_end": [round(x, 2) for x in os.getloadavg()],
        "environment": env,
        "note": ("The kernels timed here are elementwise numpy (or numba) loops, single "
                 "threaded; BLAS settings such as OPENBLAS_CORETYPE do not affect them."),
    }


def package_source():
    """Which rigidmotion was measured: where it was imported from, a hash of its sources, the
    git commit of this repository, and the files that differ from that commit.

    Another version of the package is measured by putting its ``src`` first on ``PYTHONPATH``.
    """
    import rigidmotion

    package = pathlib.Path(rigidmotion.__file__).resolve().parent
    repo = HERE.parent

    def git(*args):
        try:
            out = subprocess.run(["git", *args], capture_output=True, cwd=repo, timeout=30)
        except (OSError, subprocess.SubprocessError):
            return None
        return out.stdout if out.returncode == 0 else None

    commit = git("rev-parse", "HEAD")
    digest = hashlib.sha256()
    differ = []
    for path in sorted(package.rglob("*.py")):
        rel = path.relative_to(package).as_posix()
        data = path.read_bytes()
        digest.update(rel.encode() + b"\0" + data)
        if commit is not None and git("show", f"HEAD:src/rigidmotion/{rel}") != data:
            differ.append(rel)
    return {"imported_from_this_work_tree": package == repo / "src" / "rigidmotion",
            "commit": commit.decode().strip() if commit else None,
            "sources_sha256": digest.hexdigest(),
            "files_differing_from_commit": differ}


# --------------------------------------------------------------------------------------------
# Summary: ratios and the targets
# --------------------------------------------------------------------------------------------

def fastest(rows, library, n):
    best = None
    for r in rows:
        if r["library"] == library and str(n) in r["times"]:
            if best is None or r["times"][str(n)] < best["times"][str(n)]:
                best = r
    return best


def max_error(result):
    """The max error of an accuracy result; inf for an exception or a non-finite output."""
    e = result.get("max_error")
    return math.inf if e is None else e


# Targets of the compiled path at N = 1e6: ahead of every peer on every task, and within these
# multiples of the memory-bandwidth floor.
COMPILED_FLOOR_TARGETS = {"q2m": 2.0, "m2q": 2.0, "mul": 2.0, "rotate": 2.0,
                          "rv2m": 7.0, "m2rv": 7.0}


def summarise(timings, accuracy, sizes, rm_backend="numpy"):
    out = {}
    for task, res in timings.items():
        rows = res["variants"]
        libs = list(dict.fromkeys(r["library"] for r in rows))
        per_n = {}
        for n in sizes:
            key = str(n)
            t_rm = fastest(rows, "rigidmotion", n)["times"][key]
            entry = {"rigidmotion_s": t_rm, "floor_s": res["floor"]["times"][key],
                     "rigidmotion_over_floor": t_rm / res["floor"]["times"][key],
                     "peers": {}}
            best_peer = None
            for lib in libs:
                if lib == "rigidmotion":
                    continue
                f = fastest(rows, lib, n)
                d = next(r for r in rows if r["library"] == lib and r["default"])
                entry["peers"][lib] = {
                    "fastest_variant": f["variant"], "fastest_s": f["times"][key],
                    "default_s": d["times"][key],
                    "speedup_vs_fastest": f["times"][key] / t_rm,
                    "speedup_vs_default": d["times"][key] / t_rm,
                    "extrapolated": key in f["extrapolated"]}
                if best_peer is None or f["times"][key] < best_peer[1]:
                    best_peer = (lib, f["times"][key], f["variant"])
            if best_peer:
                entry["fastest_peer"] = {"library": best_peer[0], "variant": best_peer[2],
                                         "seconds": best_peer[1],
                                         "speedup": best_peer[1] / t_rm}
            per_n[key] = entry
        out[task] = per_n
    targets = []
    big = str(max(sizes))
    for task in TASKS:
        e = out[task][big]
        n = max(sizes)
        if rm_backend == "numba":
            if "fastest_peer" in e:
                s = e["fastest_peer"]["speedup"]
                # the product: "at least level" with numpy-quaternion, within 5 %
                need = 1 / 1.05 if task == "mul" else 1.0
                name = ("compiled: level with the fastest peer" if task == "mul"
                        else "compiled: ahead of every peer")
                targets.append({"task": task, "n": n, "target": name, "value": s,
                                "met": s >= need})
            limit = COMPILED_FLOOR_TARGETS[task]
            r = e["rigidmotion_over_floor"]
            targets.append({"task": task, "n": n,
                            "target": f"compiled: within {limit:g}x of the floor",
                            "value": r, "met": r <= limit})
        else:
            if "scipy" in e["peers"]:
                s = e["peers"]["scipy"]["speedup_vs_default"]
                targets.append({"task": task, "n": n, "target": "faster than scipy default",
                                "value": s, "met": s > 1.0})
            if task == "q2m" and "fastest_peer" in e:
                s = e["fastest_peer"]["speedup"]
                targets.append({"task": task, "n": n, "target": "within 1.2x of fastest peer",
                                "value": s, "met": s >= 1 / 1.2})
            if task in ("m2q", "rv2m", "m2rv", "rotate") and "fastest_peer" in e:
                s = e["fastest_peer"]["speedup"]
                targets.append({"task": task, "n": n, "target": "no slower than fastest peer",
                                "value": s, "met": s >= 1.0})
        one = out[task].get("1")
        if one is not None and "scipy" in one["peers"]:
            s = one["peers"]["scipy"]["speedup_vs_default"]
            targets.append({"task": task, "n": 1, "target": "N=1 no slower than scipy",
                            "value": s, "met": s >= 1.0})
    worst = max((max(max_error(a["random"]), max_error(a["hard"]))
                 for a in accuracy if a["library"] == "rigidmotion"), default=math.nan)
    targets.append({"task": "all", "n": None, "target": "accuracy within 3e-15",
                    "value": worst, "met": worst <= 3e-15})
    return out, targets


# --------------------------------------------------------------------------------------------
# Printing
# --------------------------------------------------------------------------------------------

def fmt_time(t):
    if t < 1e-3:
        return f"{t * 1e6:8.2f} us"
    if t < 1:
        return f"{t * 1e3:8.2f} ms"
    return f"{t:8.2f} s "


def print_report(timings, summary, accuracy, imports, info):
    print()
    print("Median time of one warm call; 'x' = time of the peer / time of rigidmotion "
          "(> 1: rigidmotion is faster); '/floor' = time / time of the floor; "
          "'~' = extrapolated from a smaller N (a Python loop per item).")
    for task, res in timings.items():
        print()
        print(f"== {task}: {res['title']}  ({res['bytes_per_item']} bytes per item) ==")
        for n in sorted(int(k) for k in res["floor"]["times"]):
            key = str(n)
            e = summary[task][key]
            print(f"  N = {n:<8d} rigidmotion {fmt_time(e['rigidmotion_s'])} "
                  f"({e['rigidmotion_over_floor']:6.1f} /floor)   floor {fmt_time(e['floor_s'])}")
            for r in res["variants"]:
                if r["library"] == "rigidmotion":
                    continue
                t = r["times"][key]
                mark = "~" if key in r["extrapolated"] else " "
                print(f"      {mark}{r['library'] + ' ' + r['variant']:<42s} {fmt_time(t)} "
                      f"x{t / e['rigidmotion_s']:8.2f}  ({t / e['floor_s']:7.1f} /floor)")
    print()
    print("== accuracy: max error against the longdouble reference (random | hard cases) ==")
    for a in accuracy:
        cells = []
        for part in ("random", "hard"):
            r = a[part]
            if "exception" in r:
                cells.append(f"raises {r['exception'][:40]}")
            else:
                flag = " NaN" if r["nan"] else ""
                flag += " warn" if r["warnings"] else ""
                cells.append(f"{max_error(r):9.2e}{flag}")
        extra = ""
        if a["task"] == "m2rv" and "minimal" in a["hard"]:
            if a["hard"]["minimal"] and a["random"].get("minimal"):
                extra = "  minimal"
            else:
                eq = max(max_error({"max_error": a[k].get("max_error_equivalent")})
                         for k in ("random", "hard"))
                extra = f"  NOT minimal (error against the equivalent form: {eq:.2e})"
        print(f"  {a['task']:<7s} {a['library'] + ' ' + a['variant']:<44s} "
              f"{cells[0]:>16s} | {cells[1]:<16s}{extra}")
    print()
    print(f"== import: 'import rigidmotion' - 'import numpy' = "
          f"{imports['rigidmotion_minus_numpy_s'] * 1e3:.1f} ms (subprocess medians); "
          "after numpy, in process: " + ", ".join(
              f"{k} {v * 1e3:.1f} ms" for k, v in imports["after_numpy_in_process_s"].items()))
    print(f"   rigidmotion imports {len(imports['rigidmotion_modules'])} modules of its own "
          f"and {imports['rigidmotion_other_top_level_modules'] or 'nothing else'}; forbidden "
          f"({', '.join(imports['forbidden_checked'])}) imported: "
          f"{imports['forbidden_imported'] or 'none'}")
    missing = [k for k, e in info.items() if not e["installed"]]
    if missing:
        print(f"   not installed, skipped: {', '.join(missing)}")


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    group = parser.add_mutually_exclusive_group()
    group.add_argument("--quick", action="store_true", help="N up to 1e5, few repeats")
    group.add_argument("--smoke", action="store_true",
                       help="tiny N, one repeat: only checks that everything runs")
    parser.add_argument("--output", type=pathlib.Path, default=HERE / "results.json",
                        help="where to write the results (default: benchmarks/results.json)")
    args = parser.parse_args(argv)
    mode = "smoke" if args.smoke else "quick" if args.quick else "full"
    cfg = MODES[mode]
    start = time.perf_counter()

    def log(msg):
        print(f"[{time.perf_counter() - start:7.1f} s] {msg}", flush=True)

    log(f"mode {mode}: sizes {cfg['sizes']}, {cfg['repeats']} repeats; "
        f"load average {os.getloadavg()[0]:.2f}")
    load_start = [round(x, 2) for x in os.getloadavg()]
    variants, info = load_libraries()
    assert info["rigidmotion"]["installed"], "rigidmotion is not importable"
    for key, entry in info.items():
        log(f"{key}: {entry['version'] if entry['installed'] else entry['note']}")

    source = package_source()
    from rigidmotion import _backend
    rm_backend = _backend.backend()
    log(f"rigidmotion backend: {rm_backend} (RIGIDMOTION_BACKEND=numpy|numba selects it)")
    rng = np.random.default_rng(SEED)
    checks = verify(variants, rng, 16 if mode == "smoke" else 1000)
    log(f"correctness: {len(checks)} mappings verified against the longdouble reference and "
        f"rigidmotion (tolerance {VERIFY_TOL:g})")

    timings = run_timings(variants, cfg, rng, log)
    accuracy = run_accuracy(variants, cfg, rng, log)
    with tempfile.TemporaryDirectory() as cache_dir:
        imports = run_imports(info, cfg["import_repeats"], log, cache_dir)
    compile_times = None
    if rm_backend == "numba":
        with tempfile.TemporaryDirectory() as cache_dir:
            compile_times = run_compile(log, cache_dir)
    overhead = run_overhead(rm_backend, log)
    summary, targets = summarise(timings, accuracy, cfg["sizes"], rm_backend)
    extra = imports["rigidmotion_minus_numpy_s"]
    targets.append({"task": "import", "n": None,
                    "target": "within 40 ms of numpy, no forbidden module",
                    "value": extra, "met": extra <= 0.040 and not imports["forbidden_imported"]})

    results = {
        "schema": 1,
        "mode": mode,
        "date_utc": datetime.datetime.now(datetime.UTC).strftime("%Y-%m-%dT%H:%M:%SZ"),
        "seed": SEED,
        "settings": {k: (list(v) if isinstance(v, tuple) else v) for k, v in cfg.items()},
        "machine": dict(machine_info(), load_average_at_start=load_start),
        "libraries": info,
        "rigidmotion_backend": rm_backend,
        "package_source": dict(source, changed_during_run=package_source() != source),
        "tasks": timings,
        "summary": summary,
        "targets": targets,
        "accuracy": accuracy,
        "imports": imports,
        "compile": compile_times,
        "overhead_n1": overhead,
        "verification": {"tolerance": VERIFY_TOL, "count": len(checks), "checks": checks},
        "duration_s": None,
    }
    print_report(timings, summary, accuracy, imports, info)
    results["duration_s"] = round(time.perf_counter() - start, 1)
    args.output.parent.mkdir(parents=True, exist_ok=True)
    args.output.write_text(json.dumps(results, indent=1, allow_nan=True) + "\n",
                           encoding="utf-8")
    print()
    for t in targets:
        where = f"N={t['n']}" if t["n"] is not None else ""
        print(f"target {t['task']:<7s}{where:<10s} {t['target']:<30s} "
              f"{t['value']:9.3g}  {'met' if t['met'] else 'NOT met'}")
    log(f"wrote {args.output}")
    if imports["forbidden_imported"]:
        print(f"ERROR: import rigidmotion imported {imports['forbidden_imported']}")
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
