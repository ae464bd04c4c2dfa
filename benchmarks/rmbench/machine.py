"""The machine a run was measured on, and which rigidmotion it measured."""

from __future__ import annotations

import hashlib
import os
import pathlib
import platform
import subprocess

import numpy as np

from rmbench import ROOT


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
    repo = ROOT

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
