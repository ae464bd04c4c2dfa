"""Execute notebooks in place, top to bottom, storing only what the code printed.

    python tools/execute_notebooks.py book/vectors.ipynb [book/dcm.ipynb ...]

The one way the repository re-runs a notebook (``make export`` and ``make bench`` call it),
so that a notebook whose derivation did not change comes back byte for byte: no execution
timestamps in the cells' metadata, what a cell printed as one output however the kernel split
it into messages, and no Python patch version of the machine in the notebook's metadata. Each
notebook runs with its own directory as the working directory, as nbval runs it.
"""

from __future__ import annotations

import argparse
import pathlib
import sys

import nbformat
from nbclient import NotebookClient

#: Cell metadata that records the machine or the moment, not the derivation.
VOLATILE_CELL_METADATA = ("execution", "ExecuteTime")


def coalesce_streams(outputs) -> list:
    """Adjacent outputs of one stream (stdout, stderr) as one output.

    How a kernel splits what a cell prints into messages depends on timing (a ``print`` may
    arrive as its text and its newline apart), not on the code.
    """
    merged = []
    for out in outputs:
        if (out.get("output_type") == "stream" and merged
                and merged[-1].get("output_type") == "stream"
                and merged[-1].get("name") == out.get("name")):
            merged[-1]["text"] = merged[-1]["text"] + out["text"]
        else:
            merged.append(out)
    return merged


def strip_volatile(nb) -> None:
    """Remove what depends on the run rather than on the code: timings, how the printed text
    was split into messages, the Python version."""
    for cell in nb.cells:
        for key in VOLATILE_CELL_METADATA:
            cell.metadata.pop(key, None)
        if cell.cell_type == "code":
            cell.outputs = coalesce_streams(cell.outputs)
    info = nb.metadata.get("language_info", {})
    info.pop("version", None)


def execute(path: pathlib.Path, timeout: int) -> None:
    nb = nbformat.read(path, as_version=4)
    client = NotebookClient(nb, timeout=timeout, kernel_name="python3", record_timing=False,
                            resources={"metadata": {"path": str(path.parent)}})
    client.execute()
    strip_volatile(nb)
    nbformat.write(nb, path)


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("notebooks", nargs="+", type=pathlib.Path)
    parser.add_argument("--timeout", type=int, default=1800, help="seconds per cell")
    args = parser.parse_args(argv)
    for path in args.notebooks:
        print(f"executing {path}", flush=True)
        execute(path, args.timeout)
    return 0


if __name__ == "__main__":
    sys.exit(main())
