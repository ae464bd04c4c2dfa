"""How a public function calls its kernels: outputs, aliasing, the one pass and the refusal.

Every public function validates its arguments (:mod:`rigidmotion._validate`), allocates or
checks its outputs with :func:`check_out`, and then makes one call here:

:func:`call`
    an unguarded kernel: it is valid for every validated input.
:func:`one_pass`
    a *guarded* kernel (see :mod:`rigidmotion.codegen`): one pass over the data that also
    checks the inputs for NaN and infinity and for magnitudes where the closed form could
    over- or underflow. If it refuses an item, the inputs are validated again strictly
    (which raises for NaN and infinity, naming the argument), and the function's *careful
    path* runs chunk by chunk. The careful path is the one thing a wrapper supplies.
:func:`chunked`
    the careful path alone, for a function that has no one-pass kernel.

A careful path is a function ``careful(*inputs, *outputs)`` of one chunk: each argument is
flattened to ``(n, *item)`` with at most :data:`CHUNK` items, and it writes the outputs of
those items. It returns ``None``, or a dict ``{problem: count}`` that says how many items of
the chunk it could not compute and why, e.g. ``{"argument 'q' has {count} item(s) with zero
norm": 2}``. The counts are summed over the batch and the first problem raises a
``ValueError`` that starts with the function's name (the outputs are then unspecified).

Outputs behave like numpy's ``out=``: an input that overlaps an output (the same array, or a
view at an offset) is copied first (:func:`apart`), so the result is what it would be
without the overlap, and a strided ``out`` is written through a contiguous buffer.
"""

from __future__ import annotations

import math

import numpy as np

from rigidmotion import _backend
from rigidmotion._validate import as_array

__all__ = ["CHUNK", "apart", "attempt", "call", "check_out", "chunked", "one_pass"]

#: Items per chunk of a careful path (the numpy path of a kernel chunks the same way).
CHUNK = _backend.CHUNK


def check_out(out, shape: tuple[int, ...], func: str, name: str = "out") -> np.ndarray:
    """Return a fresh float64 array of ``shape``, or ``out`` after checking it fits.

    Raises
    ------
    ValueError
        If ``out`` is not a writeable float64 ndarray of exactly ``shape``.
    """
    if out is None:
        return np.empty(shape)
    if not isinstance(out, np.ndarray):
        raise ValueError(f"{func}: argument '{name}' must be a numpy array, got "
                         f"{type(out).__name__}")
    if out.dtype != np.float64:
        raise ValueError(f"{func}: argument '{name}' must have dtype float64, got {out.dtype}")
    if out.shape != tuple(shape):
        raise ValueError(f"{func}: argument '{name}' must have shape {tuple(shape)}, got "
                         f"shape {out.shape}")
    if not out.flags.writeable:
        raise ValueError(f"{func}: argument '{name}' is read-only")
    return out


def apart(outs, *arrays) -> tuple:
    """``arrays``, each copied first if it may share memory with ``outs`` (an array or a tuple).

    The kernels write outputs while they read inputs, chunk by chunk, and a refused batch is
    read again after the first pass has written: an output that overlaps an input would be
    read after it is overwritten. As with numpy's ufuncs, the result is then what it would be
    without the overlap.
    """
    outs = outs if type(outs) is tuple else (outs,)
    if len(outs) == 1:   # the common case, without a generator per input
        o = outs[0]
        return tuple(np.array(a) if np.may_share_memory(o, a) else a for a in arrays)
    return tuple(np.array(a) if any(np.may_share_memory(o, a) for o in outs) else a
                 for a in arrays)


def call(kernel, *args):
    """Evaluate the unguarded ``kernel(*inputs, *outputs)``; return the output(s).

    The outputs are float64 arrays of shape ``batch + item``; the inputs' batch dimensions
    broadcast to ``batch``. An output that overlaps an input is handled (see :func:`apart`).
    """
    return _backend.run(kernel, *args)


def attempt(kernel, *args) -> int:
    """Evaluate the guarded ``kernel(*inputs, *outputs)`` once; how many items it refused.

    For a careful path that calls a guarded kernel on a chunk it has prepared (0: done).
    """
    return _backend.run_guarded(kernel, *args)


def chunked(func: str, inputs: dict, out, careful):
    """Run ``careful`` chunk by chunk over a batch; return ``out``.

    Parameters
    ----------
    func : str
        The public function's name, for the error message.
    inputs : dict of str to (ndarray, int)
        Argument name -> (validated array, number of trailing item dimensions). The batch
        dimensions broadcast to those of the outputs.
    out : (ndarray, int) or tuple of them
        The output and its number of trailing item dimensions; a tuple of such pairs for
        several outputs (all of the same batch shape).
    careful : callable
        ``careful(*inputs, *outputs)`` of one chunk (see the module docstring).

    The chunks are the blocks of :func:`rigidmotion._backend.blocks`: an input broadcast
    along some batch axes is copied one chunk at a time (never at the size of the batch), and
    an output is written through views of its chunks, or, if it is strided, through a buffer
    of one chunk.
    """
    pairs = out if isinstance(out[0], tuple) else (out,)
    first, t0 = pairs[0]
    batch = first.shape[:first.ndim - t0]
    views = _backend._broadcast([a for a, _ in inputs.values()], batch,
                                [t for _, t in inputs.values()])
    items_in = [v.shape[len(batch):] for v in views]
    items_out = [o.shape[o.ndim - t:] for o, t in pairs]
    problems: dict = {}
    for index, shape in _backend.blocks(batch, CHUNK):
        m = math.prod(shape)
        # a view, unless the chunk of a broadcast input is not one: then a copy of one chunk
        chunk_ins = [v[index].reshape((m,) + item)
                     for v, item in zip(views, items_in, strict=True)]
        targets = [o[index] for o, _ in pairs]
        chunk_outs = [b.reshape((m,) + item) if b.flags.c_contiguous else np.empty((m,) + item)
                      for b, item in zip(targets, items_out, strict=True)]
        found = careful(*chunk_ins, *chunk_outs)
        for problem, count in (found or {}).items():
            problems[problem] = problems.get(problem, 0) + count
        for b, f in zip(targets, chunk_outs, strict=True):
            if not b.flags.c_contiguous:
                b[...] = f.reshape(b.shape)
    for problem, count in problems.items():
        if count:
            raise ValueError(f"{func}: " + problem.format(count=count))
    return tuple(o for o, _ in pairs) if len(pairs) > 1 else first


def one_pass(func: str, kernel, inputs: dict, out, careful, *, accept=None):
    """The guarded ``kernel`` in one pass; where it refuses, strict validation and ``careful``.

    Parameters
    ----------
    func : str
        The public function's name, for the error messages.
    kernel : generated kernel
        A guarded kernel whose inputs are ``inputs`` (in this order) and whose first outputs
        are ``out``. Its ``signature`` gives every argument's item dimensions.
    inputs : dict of str to ndarray
        Argument name -> the array as validated *without* the finiteness check (the guard
        checks NaN and infinity in the same pass). Names are those of the public function.
    out : ndarray or tuple of ndarray
        The checked output(s) (see :func:`check_out`); returned.
    careful : callable
        The careful path of one chunk (see the module docstring), valid for every finite input.
    accept : callable, optional
        For a kernel with more outputs than ``out`` (a determinant, say): the runner allocates
        them for a block of at most :data:`EXTRA_BLOCK` items at a time, and ``accept(*extra)``
        says whether the one pass may stand for that block. If not, the careful path runs as
        for a refusal.
    """
    outs = out if type(out) is tuple else (out,)
    arrays = apart(outs, *inputs.values())
    if accept is None:
        if not _backend.run_guarded(kernel, *arrays, *outs):
            return out
    elif _with_extra_outputs(kernel, arrays, outs, accept):
        return out
    # Refused: strict validation first (raises for NaN and infinity, naming the argument).
    item_in, item_out = _items(kernel)
    if len(item_in) != len(arrays):
        raise TypeError(f"{func}: kernel {kernel.__name__} takes {len(item_in)} inputs, "
                        f"given {len(arrays)}")
    for name, a, t in zip(inputs, arrays, item_in, strict=True):
        as_array(a, name, func, a.shape[a.ndim - t:])
    chunked(func, {name: (a, t) for name, a, t in zip(inputs, arrays, item_in, strict=True)},
            tuple(zip(outs, item_out, strict=False)), careful)
    return out


def _items(kernel) -> tuple[list[int], list[int]]:
    """The number of item dimensions of each input and each output of ``kernel``."""
    sig = kernel.signature
    return ([len(s) for s in sig["inputs"].values()], [len(s) for s in sig["outputs"].values()])


#: Items per pass of a kernel with outputs beyond the caller's (a determinant): each pass
#: allocates them for its items only, so that a call holds no array of them for the whole
#: batch (a determinant per item is a quarter of a quaternion's output). A multiple of the
#: parallel threshold, so that the compiled path still runs each pass on all cores.
EXTRA_BLOCK = 2 * _backend.PARALLEL

_extra_shapes: dict = {}   # (kernel, number of outputs given) -> (item ndims, extra shapes)


def _with_extra_outputs(kernel, arrays, outs, accept) -> bool:
    """The one pass of ``kernel``, whose outputs beyond ``outs`` are allocated per block of
    at most :data:`EXTRA_BLOCK` items; whether no item was refused and ``accept`` took every
    block's extra outputs."""
    key = (kernel, len(outs))
    try:
        items_in, first, shapes = _extra_shapes[key]
    except KeyError:
        sig = kernel.signature
        items = list(sig["outputs"].values())
        _extra_shapes[key] = (items_in, first, shapes) = (
            [len(s) for s in sig["inputs"].values()], len(items[0]),
            [tuple(s) for s in items[len(outs):]])
    batch = outs[0].shape[:outs[0].ndim - first]
    if math.prod(batch) <= EXTRA_BLOCK:
        extra = [np.empty(batch + s) for s in shapes]
        return not _backend.run_guarded(kernel, *arrays, *outs, *extra) and accept(*extra)
    views = _backend._broadcast(arrays, batch, items_in)
    for index, shape in _backend.blocks(batch, EXTRA_BLOCK):
        extra = [np.empty(shape + s) for s in shapes]
        if (_backend.run_guarded(kernel, *(v[index] for v in views), *(o[index] for o in outs),
                                 *extra) or not accept(*extra)):
            return False
    return True
