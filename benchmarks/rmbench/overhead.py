"""The per-call cost of validation at N = 1: each task's public call against its bare kernel."""

from __future__ import annotations

import numpy as np

from rmbench.harness import measure


def run_overhead(rm_backend, log, tasks=None):
    """Per-call cost of validation at N = 1: each task's call against its bare kernel call.

    The kernel call is what remains when the arguments are already validated float64 arrays
    of the flattened layout and the output is preallocated: ``_backend.run_guarded`` on the
    guarded kernel the public function calls first. ``tasks``: these only (default: the six
    rotation tasks, the only ones measured here).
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
        if tasks is not None and task not in tasks:
            continue
        t_public = measure(public, args, 5, 0.05)[0]
        t_kernel = measure(lambda *a, k=kernel: _backend.run_guarded(k, *a), kargs, 5, 0.05)[0]
        out[task] = {"call_s": t_public, "kernel_s": t_kernel,
                     "validation_and_allocation_s": t_public - t_kernel}
    return out
