"""Every adapter is checked before anything is timed: a wrong mapping stops the run.

Each one must agree, on well-conditioned random inputs, with the extended-precision reference
and with rigidmotion to ``VERIFY_TOL`` (the accuracy part measures the real errors).
"""

from __future__ import annotations

import numpy as np

from rmbench.accuracy import canonical, errors
from rmbench.cases import LD, make_case

# Agreement required of every mapping, against the reference and against rigidmotion, on
# well-conditioned random inputs (the accuracy section measures the real errors).
VERIFY_TOL = 1e-12


def verify(variants, rng, n):
    """Every variant must agree with the exact reference and with rigidmotion on n inputs."""
    checks = []
    for task in variants:
        case = make_case(task, rng, n, conditioned=True)
        ours = None
        for v in variants[task]:
            out = canonical(v.fn(*case.inputs))
            expected_shape = case.reference.shape
            assert out.shape == expected_shape, (
                f"{v.library} {v.name} {task}: shape {out.shape}, expected {expected_shape}")
            # Rotation vectors: the same rotation is enough here (minimality is reported by
            # the accuracy check).
            err_ref = float(np.max(errors(task, out, case.reference, equivalent=True,
                                          alternative=case.alternative)))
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
