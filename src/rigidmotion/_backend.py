"""Run a generated kernel: the numpy module in cache-sized chunks, or its compiled loop.

The dispatch layer. The public functions do not call it directly: they call
:mod:`rigidmotion._runner`, which owns outputs, aliasing and the recovery from a refused
batch, and evaluates kernels with :func:`run` and :func:`run_guarded` here. What this module
knows of a kernel is what the code generator emitted beside it, as data: its ``signature``
(each argument's item shape, and whether it is guarded) and its ``loop`` twin. Two variants of
each kernel exist, both printed by :mod:`rigidmotion.codegen` from the same sympy expressions:

``numpy``
    ``rigidmotion._generated.<module>``: whole-array numpy code. A batch is evaluated in
    chunks of at most :data:`CHUNK` items (the blocks of :func:`blocks`), so that the
    kernel's temporaries stay in cache; the kernel reads each chunk of its inputs and writes
    each chunk of its outputs through views (reading strided components costs less than
    copying them into contiguous buffers first). A broadcast input is read through a stride-0
    view and is never copied at the size of the batch: a call holds its outputs and about one
    chunk more. For at most :data:`SMALL` items the loop variant runs uncompiled
    instead: a Python loop over a few items costs less than numpy's overhead per call.
``numba``
    ``kernel.loop``, from ``rigidmotion._generated._loops.<module>``: one loop over the
    flattened batch, compiled by ``numba.njit(cache=True)`` on first use and cached on disk (in
    ``__pycache__`` beside the loop modules; where that is not writeable, as in a read-only
    installation, numba falls back to a user-wide directory, ``$XDG_CACHE_HOME/numba`` or
    ``~/.cache/numba``, and ``NUMBA_CACHE_DIR`` overrides both). A batch whose arguments are not
    all C-contiguous, writeable arrays of the batch's shape (a broadcast input, a strided
    ``out``) runs in blocks of at most :data:`CHUNK` items (:func:`blocks`), each argument
    copied for its block only (serially: the copies dominate such a call). A batch of at least
    :data:`PARALLEL` items, on a machine whose load leaves a core free for each thread
    (:func:`_cores_free`), runs a second compilation of the same loop, with ``parallel=True``,
    which spreads the items over numba's threads (as many as ``numba.get_num_threads()``:
    ``NUMBA_NUM_THREADS=1`` or ``numba.set_num_threads(1)`` turns threads off). One parallel
    kernel runs at a time: a call from a second Python thread meanwhile runs the serial loop,
    since numba's built-in ``workqueue`` threading layer does not allow concurrent parallel
    calls. A process forked after its parent ran a parallel loop runs the serial loops only (GNU
    OpenMP, numba's usual threading layer, is not safe across ``fork``; see
    :func:`_parallel_allowed`). The results do not depend on the number of threads: every item
    is computed by the same code on its own.

Which path runs. ``RIGIDMOTION_BACKEND=numpy`` (or :func:`set_backend`, :func:`using`)
forces the numpy path; ``numba`` forces the compiled path at every size (and fails if numba
is missing): the test suite runs every function on both paths that way, and the benchmarks
time each path. By default, with numba installed, the compiled path runs a batch of at least
:data:`COMPILE_MIN` items, and a smaller batch only if that kernel's compiled loop is loaded
already in this process (by a large call before, or by :func:`warm_up`); otherwise a small
batch runs on the numpy path. Importing numba and loading the first kernel from its cache
costs more than half a second, which a script that converts a few poses would pay for
nothing; a program that processes data in bulk pays it once, at its first large call, and
from then on its small calls of the same kernels are compiled too. So ``import rigidmotion``
never imports numba, nor does any batch below :data:`COMPILE_MIN` items before a large one.
:func:`backend` says ``"numba"`` in that default mode. A kernel whose ``loop`` is ``None``
(a mutant of the numpy code in the tests) runs on the numpy path on either backend; a
function without a ``signature`` is refused.
"""

from __future__ import annotations

import contextlib
import importlib
import importlib.util
import math
import os
import threading
import time
import types

import numpy as np

__all__ = ["CHUNK", "COMPILE_MIN", "PARALLEL", "available", "backend", "blocks", "run",
           "run_guarded", "set_backend", "using", "warm_up"]

#: Items per chunk on the numpy path, and per block of the compiled path when an argument
#: needs a copy (broadcast, strided or read-only). The numpy kernels keep a dozen or more
#: temporaries of a chunk alive at once; at 4096 items each is 32 kB and together they stay
#: in a core's L2 cache (1.25 MB here), at 8192 they spill. Measured on the numpy path at
#: N = 1e5 (2 cores, best of 7, ms; 1024 / 2048 / 4096 / 8192): rotation_matrix_from_quat
#: 10.1 / 9.3 / 7.5 / 7.7, quat_mul 12.8 / 9.3 / 5.2 / 6.9, rotation_matrix_from_rotvec
#: 16.7 / 10.6 / 10.2 / 10.2, the three others level from 4096; smaller chunks pay numpy's
#: cost per call more often. Larger blocks do not help the compiled path either: the copies,
#: not the loop, dominate a broadcast call (quat_mul of (1000, 1, 4) x (1, 1000, 4): 14-16
#: ms with blocks of 8192 items, serial or parallel, against 15-38 ms with 65536).
CHUNK = 4096
#: Up to this many items the numpy path runs the uncompiled loop variant.
SMALL = 8
#: Options of the compiled loops: cached on disk; IEEE division (inf/nan, as numpy gives)
#: instead of Python's ZeroDivisionError.
NJIT_OPTIONS = {"cache": True, "error_model": "numpy", "nogil": True}
#: From this many items on, the compiled path runs the parallel loop, if there are threads
#: and the machine has a core free for each of them (:func:`_cores_free`). Measured on 2
#: cores (GNU OpenMP threading layer), forced compiled path, median time per call in us,
#: serial/parallel, for rotation_matrix_from_quat, quat_from_rotation_matrix, quat_mul,
#: rotation_matrix_from_rotvec, rotvec_from_rotation_matrix, quat_rotate. With one other
#: process busy (the quietest state available; load 1.3):
#:   N = 1e3:  57/229   89/376   57/230   92/316  136/602   65/246
#:   N = 4e3: 141/561  243/982  146/755 358/1282 348/1112  174/345
#:   N = 1e4:  97/127  168/103    87/63  283/200  410/350   107/79
#:   N = 3e4: 261/187  447/385  247/161  865/616      -         -   (rv, rotate: noise)
#:   N = 1e6: 46.7/39.3 106/85  61/51    153/131  258/235  100/90    (ms)
#: so the parallel loop pays from about 3e4 items on a quiet machine. With the machine
#: loaded (load 2.6-4.4: other processes on both cores, or two busy loops besides), the
#: parallel loop was slower than one thread at every size: 1e3: 3-20 times, 1e4 and 3e4:
#: 2-5 times, 1e5: 1.1-3 times, 1e6: 0.9-1.1 (a parallel region waits for its slowest
#: thread, and a thread that has lost its core stalls all of it). No threshold of size alone
#: is never slower than one thread there, hence the load check as well. The benchmark's
#: six tasks at 1e5 items, after the loops over small items were vectorised (all cores over
#: one thread, in one run): the product 0.86 and rotating vectors 0.81, slower, the other
#: four 1.2-1.6; at 1e6 all six 1.0-2.0. The cheap loops are bound by memory, and two
#: threads only add their start-up there: the threshold is above 1e5.
PARALLEL = 131072
#: In the default mode, a batch of fewer items runs on the numpy path unless the kernel's
#: compiled loop is loaded already (see the module docstring). Measured on 2 cores, warm
#: cache: the numpy path of the six bulk conversions (quaternion <-> matrix, rotation vector
#: <-> matrix, product, rotating vectors) costs 0.5-2.3 ms a call at 1e4 items, the compiled
#: loop 3-6 times less; importing numba and loading the first cached kernel costs about
#: 0.65 s (numba's own start-up: 0.25-0.4 s for the import, 0.4 s for the first dispatch),
#: each further cached kernel about 5 ms. Compiling pays for itself only over many calls,
#: so the threshold is not the break-even of one call (which is near 1e6 items) but the
#: size from which a program is processing data in bulk and makes such calls over and over:
#: at 1e4 items the saving per call is already 0.4-1.9 ms, and a script that converts a
#: few poses never pays the 0.65 s.
COMPILE_MIN = 10_000

_ENV = "RIGIDMOTION_BACKEND"
_CHOICES = ("numpy", "numba")
_PACKAGE = "rigidmotion._generated."

_selected: list[str | None] = [None]   # the mode ("numpy", "numba", "auto"), or None
_forced: list[str | None] = [None]     # set_backend() overrides the environment
_specs: dict = {}                      # kernel -> (trailing ndims of each argument, n inputs)
_loops: dict = {}                      # numpy kernel -> its loop variant, or None
_compiled: dict = {}                   # numpy kernel -> its compiled loop variant, or None
_parallel: dict = {}                   # numpy kernel -> its compiled parallel loop, or None
_parallel_lock = threading.Lock()      # held while a parallel loop runs
_parallel_pid: list[int | None] = [None]   # the process that first ran a parallel loop


def _resolve() -> str:
    """The mode: ``"numpy"``, ``"numba"`` (forced), or ``"auto"`` (numba installed, nothing
    forced: compiled from :data:`COMPILE_MIN` items, or once a kernel's loop is loaded)."""
    name = _forced[0] or os.environ.get(_ENV, "").strip().lower() or "auto"
    if name not in _CHOICES + ("auto",):
        raise ValueError(f"{_ENV} must be 'numpy' or 'numba', got {name!r}")
    if name == "auto":
        return "auto" if importlib.util.find_spec("numba") is not None else "numpy"
    if name == "numba" and importlib.util.find_spec("numba") is None:
        raise ImportError(f"{_ENV}=numba, but numba is not installed "
                          "(pip install 'rigidmotion[fast]')")
    return name


def _mode() -> str:
    mode = _selected[0]
    if mode is None:
        mode = _selected[0] = _resolve()
    return mode


def backend() -> str:
    """The backend that runs the kernels: ``"numba"`` or ``"numpy"``.

    ``"numba"`` also in the default mode, where a batch below :data:`COMPILE_MIN` items may
    still run on the numpy path (see the module docstring).
    """
    return "numpy" if _mode() == "numpy" else "numba"


def set_backend(name: str | None) -> None:
    """Force ``"numpy"`` or ``"numba"``; ``None`` goes back to ``RIGIDMOTION_BACKEND``/auto."""
    if name is not None and name not in _CHOICES:
        raise ValueError(f"backend must be 'numpy' or 'numba', got {name!r}")
    _forced[0] = name
    _selected[0] = None


def available() -> tuple[str, ...]:
    """The backends this installation can run: ``("numpy",)`` or ``("numpy", "numba")``."""
    return _CHOICES if importlib.util.find_spec("numba") is not None else _CHOICES[:1]


@contextlib.contextmanager
def using(name: str):
    """``with using("numpy"):`` runs the kernels on one backend, then goes back to the choice
    made before (:func:`set_backend`, or ``RIGIDMOTION_BACKEND``). The choice is global to
    the process, not to a thread."""
    previous = _forced[0]
    set_backend(name)
    try:
        yield name
    finally:
        set_backend(previous)


def _spec(kernel):
    """Trailing (per-item) dimensions of each argument, the number of inputs, and a guard flag.

    Read once per kernel from the ``signature`` that the code generator attaches to it, as
    data (see :mod:`rigidmotion.codegen`). A function without one is not a kernel: a test
    that stands in for a kernel gives its stand-in the signature of the kernel it replaces.
    """
    try:
        return _specs[kernel]
    except KeyError:
        pass
    try:
        sig = kernel.signature
    except AttributeError:
        raise TypeError(f"{getattr(kernel, '__name__', kernel)!r} is not a generated kernel: "
                        "it has no signature") from None
    shapes = (*sig["inputs"].values(), *sig["outputs"].values())
    spec = (tuple(len(s) for s in shapes), len(sig["inputs"]), bool(sig["guarded"]))
    _specs[kernel] = spec
    return spec


def _loop_variant(kernel):
    """The loop variant of a kernel: its ``loop`` attribute, emitted beside it as data.

    ``None`` for a kernel without a loop twin (a mutant of the numpy variant in the tests,
    say), which then runs on the numpy path on either backend.
    """
    try:
        return _loops[kernel]
    except KeyError:
        pass
    variant = getattr(kernel, "loop", None)
    _loops[kernel] = variant
    return variant


def _compiled_variant(kernel):
    """The loop variant compiled by numba (imported here, at the first call)."""
    try:
        return _compiled[kernel]
    except KeyError:
        pass
    loop = _loop_variant(kernel)
    if loop is not None:
        import numba

        loop = numba.njit(**NJIT_OPTIONS)(loop)
    _compiled[kernel] = loop
    return loop


def _parallel_variant(kernel):
    """The loop variant compiled with ``parallel=True``, its ``prange`` bound to numba's.

    A copy of the loop function whose globals bind ``prange`` to ``numba.prange``; its
    qualified name ends in ``_parallel`` so that numba caches it apart from the serial loop.
    """
    try:
        return _parallel[kernel]
    except KeyError:
        pass
    loop = _loop_variant(kernel)
    if loop is not None:
        import numba

        scope = dict(loop.__globals__, prange=numba.prange)
        copy = types.FunctionType(loop.__code__, scope, loop.__name__, loop.__defaults__,
                                  loop.__closure__)
        copy.__qualname__ = loop.__qualname__ + "_parallel"
        loop = numba.njit(parallel=True, **NJIT_OPTIONS)(copy)
    _parallel[kernel] = loop
    return loop


def _threads() -> int:
    import numba

    return numba.get_num_threads()


def _parallel_allowed() -> bool:
    """Whether this process may run a parallel loop: not in a child forked after its parent
    ran one.

    numba's threading layer is usually GNU OpenMP, which is not safe across ``fork``: a child
    that starts a parallel region its parent had started is terminated ("fork() called from
    a process already using GNU OpenMP"), and a ``multiprocessing.Pool`` then never returns.
    Such a child runs the serial loops instead. Processes started by ``spawn`` or
    ``forkserver`` are new interpreters and run parallel loops as usual.
    """
    owner = _parallel_pid[0]
    return owner is None or owner == os.getpid()


#: This process's own busy threads, averaged like the 1-minute load average: [wall clock,
#: CPU time of the process, average] at the last look (see :func:`_cores_free`).
_own: list[float] = [time.perf_counter(), time.process_time(), 0.0]
#: The time constant of the kernel's 1-minute load average, in seconds.
_LOAD_WINDOW = 60.0


def _cores_free(threads: int) -> bool:
    """Whether ``threads`` cores are free of other processes' work, about.

    The 1-minute load average (runnable tasks, ``os.getloadavg``) minus this process's own
    busy threads averaged over the same window (its CPU time per wall-clock second, as an
    exponential average with the load average's time constant): what the other processes
    run. Without the correction, a program running parallel loops would count its own
    threads as load and turn them off. Where there is no load average, the cores are free.
    The cost is a few microseconds, once per call of at least :data:`PARALLEL` items.
    """
    try:
        load = os.getloadavg()[0]
    except (AttributeError, OSError):
        return True
    now, cpu = time.perf_counter(), time.process_time()
    wall, used, own = _own
    if now > wall:
        keep = math.exp(-(now - wall) / _LOAD_WINDOW)
        own = keep * own + (1.0 - keep) * (cpu - used) / (now - wall)
        _own[:] = now, cpu, own
    try:
        cores = len(os.sched_getaffinity(0))
    except AttributeError:
        cores = os.cpu_count() or 1
    return cores - max(load - own, 0.0) >= threads - 0.5


def _call_compiled(kernel, variant, args, n):
    """Call the compiled loop, or its parallel variant for a large batch when possible."""
    if (n >= PARALLEL and _parallel_allowed() and (threads := _threads()) > 1
            and _cores_free(threads) and _parallel_lock.acquire(blocking=False)):
        try:
            _parallel_pid[0] = os.getpid()
            return _parallel_variant(kernel)(*args)
        finally:
            _parallel_lock.release()
    return variant(*args)


def blocks(batch: tuple[int, ...], limit: int):
    """The blocks of a batch shape in C order, each of at most ``limit`` items (or one item).

    Yields ``(index, shape)``: ``a[index]`` is the block of an array ``a`` of shape
    ``batch + item`` (``a[index].shape == shape + item``). A block takes whole trailing axes
    of the batch and a range of the axis before them: the last axes whose product is at most
    ``limit`` are whole, the axis before them is cut into ranges of ``limit // that product``,
    and the axes before that one are indexed singly. A block of a C-contiguous array is
    therefore contiguous (``a[index].reshape((-1, *item))`` is a view), and a block of a
    broadcast view (``np.broadcast_to``) is a view that a copy of at most ``limit`` items makes
    contiguous. A batch of at most ``limit`` items (or of none) is one block, ``(...,)``.
    """
    inner, k = 1, len(batch)
    while k and inner * batch[k - 1] <= limit:
        k -= 1
        inner *= batch[k]
    if k == 0 or 0 in batch:
        yield (Ellipsis,), batch
        return
    axis, step, rest = k - 1, limit // inner, batch[k:]
    size = batch[axis]
    for lead in np.ndindex(batch[:axis]):
        for start in range(0, size, step):
            stop = min(start + step, size)
            yield (*lead, slice(start, stop)), (stop - start, *rest)


def _broadcast(ins, batch, dims):
    """Each input broadcast to ``batch + item``: the input itself if its batch is ``batch``,
    else a read-only view with stride 0 along the broadcast axes (nothing is copied)."""
    views = []
    for a, t in zip(ins, dims, strict=False):
        item = a.shape[a.ndim - t:]
        views.append(a if a.shape[:a.ndim - t] == batch else np.broadcast_to(a, batch + item))
    return views


def _separate(ins, outs):
    """The inputs, each copied first (at its own size, not broadcast) if it may share memory
    with an output: the blocked paths read a block of the inputs after writing the blocks
    before it."""
    return [np.array(a) if any(np.may_share_memory(o, a) for o in outs) else a for a in ins]


def _flat_already(args, dims, n) -> bool:
    """Every argument is a C-contiguous, writeable ``(n, *item)`` array."""
    for a, t in zip(args, dims, strict=True):
        if a.ndim != t + 1 or a.shape[0] != n:
            return False
        flags = a.flags
        if not (flags.c_contiguous and flags.writeable):
            return False
    return True


def run(kernel, *args):
    """Evaluate ``kernel(*args)`` (inputs, then outputs); return the outputs.

    The outputs are preallocated float64 arrays of shape ``batch + item_shape``; the inputs'
    batch dimensions broadcast to ``batch``.
    """
    dims, n_in, _ = _spec(kernel)
    _evaluate(kernel, args, dims, n_in, False)
    outs = args[n_in:]
    return outs[0] if len(outs) == 1 else tuple(outs)


def run_guarded(kernel, *args) -> int:
    """Evaluate a guarded kernel like :func:`run`; return how many items fail its guard.

    0 means every output was written. Otherwise the outputs are not valid (evaluation may
    stop at the first chunk that fails), and the caller takes its path that is valid
    everywhere, or raises.
    """
    dims, n_in, guarded = _spec(kernel)
    if not guarded:
        raise TypeError(f"{getattr(kernel, '__name__', kernel)!r} is not a guarded kernel")
    return _evaluate(kernel, args, dims, n_in, True)


#: The floating-point error state of the numpy path, whatever the caller's ``np.errstate``:
#: IEEE results without warnings or exceptions, as the compiled loops give
#: (``error_model="numpy"``). The guards and the public functions' checks are what refuse
#: bad items; a caller's ``np.errstate(under="raise")`` must not make valid input fail on one
#: path only.
ERRSTATE = {"all": "ignore"}


def _evaluate(kernel, args, dims, n_in, guarded) -> int:
    """The work of :func:`run`; the number of items that failed the guard (if ``guarded``)."""
    ins, outs = args[:n_in], args[n_in:]
    first = outs[0]
    batch = first.shape[:first.ndim - dims[n_in]]
    mode = _selected[0] or _mode()
    if mode != "numpy":
        # "auto": compiled if the loop is loaded already, or if the batch is large enough
        variant = _compiled.get(kernel)
        if variant is None and (mode == "numba" or math.prod(batch) >= COMPILE_MIN):
            variant = _compiled_variant(kernel)
        if variant is not None:
            return _evaluate_compiled(kernel, variant, args, batch, dims, n_in, guarded)
    with np.errstate(**ERRSTATE):
        return _evaluate_numpy(kernel, ins, outs, batch, dims, n_in, guarded)


def _evaluate_compiled(kernel, variant, args, batch, dims, n_in, guarded) -> int:
    """The compiled path of :func:`_evaluate`: one call over the whole batch if every
    argument is a C-contiguous, writeable array of its batch shape (a view as ``(n, *item)``),
    else blocks of at most :data:`CHUNK` items, each argument copied only for its block."""
    if len(batch) == 1 and _flat_already(args, dims, batch[0]):
        # the common case (the public functions pass flattened chunks): no reshaping
        return _count(_call_compiled(kernel, variant, args, batch[0]), guarded)
    items = [a.shape[a.ndim - t:] for a, t in zip(args, dims, strict=True)]
    if all(a.shape[:a.ndim - t] == batch and a.flags.c_contiguous and a.flags.writeable
           for a, t in zip(args, dims, strict=True)):
        n = math.prod(batch)
        whole = [a.reshape((n,) + item) for a, item in zip(args, items, strict=True)]
        return _count(_call_compiled(kernel, variant, whole, n), guarded)
    ins, outs = args[:n_in], args[n_in:]
    views = _broadcast(_separate(ins, outs), batch, dims)
    for index, shape in blocks(batch, CHUNK):
        failed = _compiled_block(kernel, variant, views, outs, items, index, math.prod(shape))
        if guarded and failed:
            return int(failed)
    return 0


def _compiled_block(kernel, variant, views, outs, items, index, m):
    """The compiled loop on one block of the batch (a function of its own, so that the copies
    of one block are freed before the next block's are made)."""
    args = []
    for v, item in zip(views, items, strict=False):
        b = v[index]
        if not (b.flags.c_contiguous and b.flags.writeable):
            b = np.array(b, order="C")   # order "K" would keep a broadcast layout
        args.append(b.reshape((m,) + item))
    targets = [o[index] for o in outs]
    for b, item in zip(targets, items[len(views):], strict=True):
        args.append(b.reshape((m,) + item) if b.flags.c_contiguous else np.empty((m,) + item))
    returned = _call_compiled(kernel, variant, args, m)
    for b, f in zip(targets, args[len(views):], strict=True):
        if not b.flags.c_contiguous:
            b[...] = f.reshape(b.shape)
    return returned


def _evaluate_numpy(kernel, ins, outs, batch, dims, n_in, guarded) -> int:
    """The numpy path of :func:`_evaluate`, under :data:`ERRSTATE`."""
    n = math.prod(batch)
    if n <= SMALL:
        loop = _loop_variant(kernel)
        if loop is not None:
            returned = _run_loop(loop, ins, outs, batch, n, dims, n_in)
            if returned is not _RAISED:
                return _count(returned, guarded)
    # The kernel reads its inputs through views while it writes the outputs, block by block:
    # an input that overlaps an output (out= given as one of the inputs) is copied first.
    ins = _separate(ins, outs)
    if n <= CHUNK:
        return _count(kernel(*ins, *outs), guarded)
    # Each block's inputs and outputs are views (a broadcast input a stride-0 one): the
    # kernel reads its input components strided, which costs less than copying them into
    # contiguous buffers first, and its temporaries are of one block.
    views = _broadcast(ins, batch, dims)
    for index, _ in blocks(batch, CHUNK):
        failed = _count(kernel(*(v[index] for v in views), *(o[index] for o in outs)),
                        guarded)
        if failed:
            return failed
    return 0


def _count(returned, guarded) -> int:
    """What a kernel returned, as the number of failed items (0 for an unguarded kernel)."""
    return int(returned) if guarded else 0


_RAISED = object()


def _run_loop(loop, ins, outs, batch, n, dims, n_in):
    """Run the uncompiled loop on a few items; what it returns, or _RAISED if math raised.

    The loop's arithmetic is on numpy scalars, whose overflow, division by zero and invalid
    operations are made to raise here (instead of warning): the numpy variant then runs,
    which handles such items as it is designed to (a guard refuses them, or the caller checks).
    """
    if len(batch) == 1 and _flat_already(ins + outs, dims, n):
        try:
            with np.errstate(all="raise"):
                return loop(*ins, *outs)
        except (ArithmeticError, ValueError):
            return _RAISED
    flat_ins = [np.reshape(v, (n,) + v.shape[len(batch):])     # at most SMALL items
                for v in _broadcast(ins, batch, dims)]
    flat_outs = [np.empty((n,) + o.shape[o.ndim - t:])
                 for o, t in zip(outs, dims[n_in:], strict=True)]
    try:
        with np.errstate(all="raise"):
            returned = loop(*flat_ins, *flat_outs)
    except (ArithmeticError, ValueError):   # math.sqrt(-1), a division by zero, ...
        return _RAISED
    for o, f in zip(outs, flat_outs, strict=True):
        o[...] = f.reshape(o.shape)
    return returned


def warm_up() -> int:
    """Compile (or load from numba's cache) every kernel now, serial and parallel; return how
    many kernels.

    Nothing to do on the numpy path. Useful before timing, or in a test session whose tests
    have deadlines: the first call of a kernel otherwise pays for importing numba and
    compiling (or loading) that kernel. In the default mode, the kernels loaded here then
    run compiled at every size (see the module docstring).
    """
    if backend() != "numba":
        return 0
    import pathlib

    count = 0
    here = pathlib.Path(__file__).resolve().parent / "_generated"
    for path in sorted(here.glob("[!_]*.py")):
        module = importlib.import_module(_PACKAGE + path.stem)
        for name in module.__all__:
            kernel = getattr(module, name)
            variant = _compiled_variant(kernel)
            if variant is not None:
                sig = kernel.signature
                shapes = (*sig["inputs"].values(), *sig["outputs"].values())
                args = [np.full((1, *s), 0.5) for s in shapes]
                variant(*args)
                if _parallel_allowed() and _threads() > 1:   # whatever the load
                    with _parallel_lock:
                        _parallel_pid[0] = os.getpid()
                        _parallel_variant(kernel)(*args)
            count += 1
    return count
