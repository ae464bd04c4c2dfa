"""The errors of every adapter against the extended-precision reference.

On the random inputs and on the hard cases of ``rmbench.cases``: the largest error, where it
happens, NaNs and other non-finite items, warnings and exceptions; for rotation vectors also
whether every output is minimal (``|r| <= pi``).
"""

from __future__ import annotations

import math
import warnings

import numpy as np

from rmbench.cases import LD, MOTION_TASKS, make_case, make_hard_case

# A rotation vector of angle t and its equivalent r - 2 pi r / |r| (angle 2 pi - t) are both
# minimal only where t is within rounding of pi; only there is the second one accepted.
PI_WINDOW = 1e-15


def errors(task, out, ref, equivalent=False, alternative=None):
    """Per-item error of an output against the reference.

    Matrices, products and rotated vectors (unit vectors here): the largest absolute entry error.
    Quaternions from matrices: the same, up to the sign (q and -q are one rotation).
    Rotation vectors: against the minimal reference r (angle in [0, pi]); at an angle within
    PI_WINDOW of pi also against r - 2 pi r / |r|, so that either direction of the axis counts
    as correct there. With ``equivalent=True`` that second form is accepted at every angle:
    the error of the rotation described, whatever representative the library returns.
    Twists (``se3_log``): the largest entry error against the reference, or against
    ``alternative`` (the twist of the other direction of the axis, the same motion, which the
    case gives where the angle is within ``PI_WINDOW`` of pi; ``equivalent`` changes nothing
    here). Rigid motions and registrations ``[R | t]``: the largest absolute entry error
    (unit-scale translations).
    """
    out = np.asarray(out, dtype=LD)
    if task == "se3_log":
        err = np.max(np.abs(out - ref), axis=-1)
        if alternative is None:
            return err
        return np.minimum(err, np.max(np.abs(out - alternative), axis=-1))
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


def max_error(result):
    """The max error of an accuracy result; inf for an exception or a non-finite output."""
    e = result.get("max_error")
    return math.inf if e is None else e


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
    err = errors(task, out, case.reference, alternative=case.alternative)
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
    if task == "se3_log":
        norms = np.linalg.norm(out[..., 3:], axis=-1)
        result["max_angle_minus_pi"] = float(np.nanmax(norms) - np.pi)
        result["minimal"] = bool(np.all(norms <= np.pi * (1 + 4 * np.finfo(float).eps)))
    return result


#: Random inputs of the accuracy check of a task of rigid motions, at most: its loop peers
#: take up to 0.5 ms an item (spatialmath's log), and its target is on the hard cases.
MOTION_ACCURACY_N = 10**4


def run_accuracy(variants, cfg, rng, log):
    rows = []
    for task in variants:
        log(f"accuracy {task}")
        n = cfg["n_accuracy"]
        if task in MOTION_TASKS:
            n = min(n, MOTION_ACCURACY_N)
        random_case = make_case(task, rng, n)
        hard_case = make_hard_case(task)
        for v in variants[task]:
            rows.append({"task": task, "library": v.library, "variant": v.name,
                         "default": v.default,
                         "random": evaluate(task, v, random_case),
                         "hard": evaluate(task, v, hard_case)})
    return rows
