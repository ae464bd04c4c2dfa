"""The libraries compared, each through its public API, and the loading of those installed.

Every adapter takes the task's float64 arrays (scalar-first quaternions, active matrices,
rotation vectors ``angle * axis``, twists ``[rho, phi]`` translation first, 4x4 rigid motions,
point sets) and returns float64 arrays of the same layout; converting to and from a library's
own types and orders (pytransform3d's exponential coordinates are rotation first) is part of
the call, and so of its time. A library's first adapter of a task is its default path; the
others change one thing, named in ``Variant.name``.

sophuspy lives in its own interpreter (``.venv-sophus``: numpy 1, see
``requirements-sophus.txt``), so its adapters run there in a subprocess: for the checks the
arrays go there and back as ``.npy`` files, and its timings are taken there, by the same loop
as ``harness.measure`` (:data:`SOPHUS_TIMER`), so that no process start is in a time.
"""

from __future__ import annotations

import dataclasses
import importlib.metadata
import inspect
import json
import os
import pathlib
import subprocess
import tempfile
from collections.abc import Callable

import numpy as np

from rmbench import ROOT
from rmbench.cases import TASKS

LIBRARIES = {
    # key: (label, distribution name for the version, module to import)
    "rigidmotion": ("rigidmotion", "rigidmotion", "rigidmotion"),
    "scipy": ("scipy Rotation", "scipy", "scipy.spatial.transform"),
    "numpy-quaternion": ("numpy-quaternion", "numpy-quaternion", "quaternion"),
    "quaternionic": ("quaternionic", "quaternionic", "quaternionic"),
    "pytransform3d": ("pytransform3d (batch)", "pytransform3d",
                      "pytransform3d.batch_rotations"),
    "transforms3d": ("transforms3d (loop)", "transforms3d", "transforms3d"),
    "sophuspy": ("sophuspy (loop)", "sophuspy", "sophuspy"),
    "spatialmath": ("spatialmath-python (loop)", "spatialmath-python", "spatialmath"),
}

#: The rigidmotion functions of the tasks of rigid motions, by task; a task whose function
#: the installed rigidmotion lacks is left out of the run and named in its ``libraries``.
MOTION_FUNCTIONS = {"se3_exp": "se3_exp", "se3_log": "se3_log",
                    "absolute_orientation": "absolute_orientation"}


@dataclasses.dataclass
class Variant:
    library: str
    name: str          # "default", or what the faster path changes
    call: str          # the public call, as a user writes it
    fn: Callable
    default: bool = True
    loop: bool = False  # a Python loop over items (timed up to loop_limit, then extrapolated)
    # timer(args, repeats, min_sample) -> (median, number, samples), for a library timed in
    # another interpreter (sophuspy); None: harness.measure in this process
    timer: Callable | None = None


def numba_threads():
    """numba's thread count (``NUMBA_NUM_THREADS``, or the cores), or None without numba."""
    try:
        import numba
    except ImportError:
        return None
    return numba.get_num_threads()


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


def _registration(fn):
    """[R | t] (..., 3, 4) of rigidmotion's absolute_orientation(a, b)."""
    def call(a, b):
        r = fn(a, b)
        return np.concatenate([r.R, r.t[..., None]], axis=-1)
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
    for task, name in MOTION_FUNCTIONS.items():
        fn = getattr(rm, name, None)
        if fn is None:
            continue
        if task == "absolute_orientation":
            calls[task] = ("r = absolute_orientation(a, b); [r.R | r.t]", _registration(fn))
        else:
            calls[task] = (f"{name}({'xi' if task == 'se3_exp' else 'T'})", fn)
    variants = {task: [("default", call, fn)] for task, (call, fn) in calls.items()}
    if _backend.backend() == "numba" and numba_threads() > 1:
        # The compiled path spreads large batches over numba's threads; the same call on one
        # thread, timed in the same run, shows what the serial loop does (the target "never
        # slower than one thread"; the summary and the other targets take the default call).
        for task, (call, fn) in calls.items():
            variants[task].append(("one thread", f"{call} with numba.set_num_threads(1)",
                                   _one_thread(fn)))
    return variants


def _scipy_registration(Rotation):
    """One ``Rotation.align_vectors`` per problem (it solves one rotation about the origin):
    centre both point sets, align, then t = mean(b) - R mean(a). ``align_vectors(x, y)``
    minimises sum |x_i - R y_i|^2, so b goes first."""
    def call(a, b):
        out = np.empty(a.shape[:-2] + (3, 4))
        for i in range(len(a)):
            ca, cb = a[i].mean(axis=0), b[i].mean(axis=0)
            rot, _ = Rotation.align_vectors(b[i] - cb, a[i] - ca)
            R = rot.as_matrix()
            out[i, :, :3] = R
            out[i, :, 3] = cb - R @ ca
        return out
    return call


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
        "absolute_orientation": [("default", "[align_vectors(b_i - mean, a_i - mean) for "
                                  "each problem]; t = mean(b) - R mean(a)",
                                  _scipy_registration(Rotation), "loop")],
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
    from pytransform3d import trajectories as ptr

    # exponential coordinates are rotation first, [omega theta, v theta]: the reorder of the
    # twist [rho, phi] is part of the call
    def se3_exp(xi):
        return ptr.transforms_from_exponential_coordinates(
            np.concatenate([xi[..., 3:], xi[..., :3]], axis=-1))

    def se3_log(T):
        e = ptr.exponential_coordinates_from_transforms(T)
        return np.concatenate([e[..., 3:], e[..., :3]], axis=-1)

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
        "se3_exp": [("default", "transforms_from_exponential_coordinates(xi[:, [3,4,5,0,1,2]])",
                     se3_exp)],
        "se3_log": [("default", "exponential_coordinates_from_transforms(T)[:, [3,4,5,0,1,2]]",
                     se3_log)],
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


def sophus_python():
    """The interpreter of sophuspy: ``RIGIDMOTION_SOPHUS_PYTHON``, or ``.venv-sophus``."""
    return pathlib.Path(os.environ.get("RIGIDMOTION_SOPHUS_PYTHON")
                        or ROOT / ".venv-sophus" / "bin" / "python")


#: The calls of sophuspy per task, as run in its interpreter (``x``: the inputs).
SOPHUS_CALLS = {
    "se3_exp": ("[SE3.exp(x).matrix() for x in xi]",
                "lambda xi: np.array([sp.SE3.exp(x).matrix() for x in xi])"),
    "se3_log": ("[SE3(M).log() for M in T]",
                "lambda T: np.array([sp.SE3(M).log() for M in T])"),
}

_SOPHUS_PROGRAM = """
import gc, json, math, statistics, sys, time
import numpy as np
import sophuspy as sp
folder, what, repeats, min_sample = sys.argv[1], sys.argv[2], int(sys.argv[3]), float(sys.argv[4])
fn = {call}
args = [np.load(f"{{folder}}/in{{i}}.npy") for i in range({count})]

def sample(number):
    t0 = time.perf_counter()
    for _ in range(number):
        fn(*args)
    return time.perf_counter() - t0

if what == "call":
    np.save(f"{{folder}}/out.npy", np.asarray(fn(*args), dtype=float))
    print("{{}}")
else:  # the loop of rmbench.harness.measure
    gc.collect()
    gc.disable()
    fn(*args)
    first = sample(1)
    number = 1
    if first < min_sample:
        number = max(1, math.ceil(min_sample / max(first, 1e-7)))
        samples = [sample(number) / number for _ in range(repeats)]
    else:
        samples = [first] + [sample(1) for _ in range(repeats - 1)]
    print(json.dumps({{"median": statistics.median(samples), "number": number,
                      "samples": samples}}))
"""


def _sophus_run(python, task, what, args, repeats=1, min_sample=0.0):
    program = _SOPHUS_PROGRAM.format(call=SOPHUS_CALLS[task][1], count=len(args))
    with tempfile.TemporaryDirectory() as folder:
        for i, a in enumerate(args):
            np.save(f"{folder}/in{i}.npy", np.ascontiguousarray(a, dtype=np.float64))
        proc = subprocess.run([str(python), "-c", program, folder, what, str(repeats),
                               str(min_sample)], capture_output=True, text=True, timeout=1200)
        if proc.returncode != 0:
            raise RuntimeError(f"sophuspy ({task}) failed in {python.name}:\n{proc.stderr}")
        if what == "call":
            return np.load(f"{folder}/out.npy")
        return json.loads(proc.stdout.strip().splitlines()[-1])


def _sophuspy():
    python = sophus_python()
    if not python.is_file():
        raise ImportError(f"no sophuspy interpreter (.venv-sophus, or RIGIDMOTION_SOPHUS_PYTHON)"
                          f" at {python.parent.parent.name}/bin/{python.name}")
    probe = subprocess.run(
        [str(python), "-c", "import importlib.metadata as m, sophuspy; "
         "print(m.version('sophuspy'), m.version('numpy'))"],
        capture_output=True, text=True, timeout=120)
    if probe.returncode != 0:
        raise ImportError(f"sophuspy does not import in its interpreter: "
                          f"{probe.stderr.strip().splitlines()[-1:]}")
    version, numpy_version = probe.stdout.split()

    def adapter(task):
        def call(*args):
            return _sophus_run(python, task, "call", args)

        def timer(args, repeats, min_sample):
            r = _sophus_run(python, task, "time", args, repeats, min_sample)
            return r["median"], r["number"], r["samples"]
        return call, timer

    table = {}
    for task, (call, _) in SOPHUS_CALLS.items():
        fn, timer = adapter(task)
        table[task] = [("default", call, fn, "loop", timer)]
    return table, {"version": version, "interpreter": "own interpreter (.venv-sophus), numpy "
                   + numpy_version, "timed": "in its interpreter, by the loop of "
                   "harness.measure; the arrays pass as .npy files outside the times"}


def _spatialmath():
    import spatialmath as sm
    from spatialmath import base as smb

    return {
        "se3_exp": [("default", "[SE3.Exp(x).A for x in xi]",
                     lambda xi: np.array([sm.SE3.Exp(x).A for x in xi]), "loop"),
                    ("base.trexp", "[base.trexp(x) for x in xi]",
                     lambda xi: np.array([smb.trexp(x) for x in xi]), "loop")],
        "se3_log": [("default", "[SE3(M).log(twist=True) for M in T]",
                     lambda T: np.array([sm.SE3(M).log(twist=True) for M in T]), "loop"),
                    ("base.trlog", "[base.trlog(M, twist=True) for M in T]",
                     lambda T: np.array([smb.trlog(M, twist=True) for M in T]), "loop")],
    }


BUILDERS = {
    "rigidmotion": _rigidmotion,
    "scipy": _scipy,
    "numpy-quaternion": _numpy_quaternion,
    "quaternionic": _quaternionic,
    "pytransform3d": _pytransform3d,
    "transforms3d": _transforms3d,
    "sophuspy": _sophuspy,
    "spatialmath": _spatialmath,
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
        if isinstance(table, tuple):  # a library in its own interpreter: what it reports
            table, extra = table
            entry.update(extra)
        entry["installed"] = True
        entry["tasks"] = sorted(table)
        for task, rows in table.items():
            for i, row in enumerate(rows):
                name, call, fn = row[:3]
                variants[task].append(Variant(key, name, call, fn, default=i == 0,
                                              loop=len(row) > 3 and row[3] == "loop",
                                              timer=row[4] if len(row) > 4 else None))
        if key == "rigidmotion":
            absent = [t for t in TASKS if t not in table]
            if absent:
                entry["tasks_not_measured"] = {
                    t: f"not measured: rigidmotion has no {MOTION_FUNCTIONS.get(t, t)}"
                    for t in absent}
        info[key] = entry
    # a task is measured only where rigidmotion has its function (the first variant)
    variants = {t: rows for t, rows in variants.items()
                if rows and rows[0].library == "rigidmotion"}
    if "scipy" in info and info["scipy"]["installed"]:
        from scipy.spatial.transform import Rotation
        info["scipy"]["assume_valid_keyword"] = (
            "assume_valid" in inspect.signature(Rotation.from_matrix).parameters)
    return variants, info
