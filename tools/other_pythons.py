"""Print the other Python interpreters of this machine that the package supports, one a line.

``make test`` runs the unit tests once more under each of them (see the Makefile). An
interpreter counts if it runs, is CPython 3.11 or newer, and is of a minor version other than
the one running this script; one per minor version, the newest patch release. Looked for as
``python3.N`` on ``PATH`` and under pyenv's ``versions/`` directory (``PYENV_ROOT``, by default
``~/.pyenv``), where a shim on ``PATH`` may not run a version that is not selected.
"""

from __future__ import annotations

import os
import pathlib
import shutil
import subprocess
import sys

MINIMUM = (3, 11)


def _version(python: str) -> tuple[int, int, int] | None:
    try:
        done = subprocess.run([python, "-c", "import sys; print(*sys.version_info[:3])"],
                              capture_output=True, text=True, timeout=60)
    except (OSError, subprocess.TimeoutExpired):
        return None
    if done.returncode != 0:
        return None
    try:
        major, minor, micro = map(int, done.stdout.split())
    except ValueError:
        return None
    return major, minor, micro


def candidates():
    for minor in range(MINIMUM[1], 20):
        found = shutil.which(f"python3.{minor}")
        if found:
            yield found
    root = pathlib.Path(os.environ.get("PYENV_ROOT", pathlib.Path.home() / ".pyenv"))
    yield from sorted(str(p) for p in root.glob("versions/3.*/bin/python3"))


def main() -> None:
    best: dict[tuple[int, int], tuple[tuple[int, int, int], str]] = {}
    for python in candidates():
        version = _version(python)
        if version is None or version[:2] < MINIMUM or version[:2] == sys.version_info[:2]:
            continue
        if version[:2] not in best or version > best[version[:2]][0]:
            best[version[:2]] = (version, python)
    for _, python in sorted(best.values()):
        print(python)


if __name__ == "__main__":
    main()
