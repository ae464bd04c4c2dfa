"""Input checks shared by the public functions.

Every public function of :mod:`rigidmotion` validates its arguments here before it calls a
generated kernel, so that bad input gets an error that names the function, the argument,
what was expected and what came, instead of a silent NaN or a wrong answer.
"""

from __future__ import annotations

import functools

import numpy as np

__all__ = ["as_array", "batch_shape", "own_errstate", "require_nonzero"]

#: numpy's default floating-point error state, under which every public function runs.
_DEFAULT_ERRSTATE = {"divide": "warn", "over": "warn", "under": "ignore", "invalid": "warn"}


def own_errstate(func):
    """Run the public function ``func`` under numpy's default floating-point error state.

    The caller's ``np.errstate`` is the caller's: under ``np.errstate(under="raise")``, say,
    valid input with tiny components must give the same result as without, on both paths
    (the compiled loops never see numpy's error state). The package decides itself where an
    overflow or an invalid operation is an error, and raises a ``ValueError`` that says so.
    """
    @functools.wraps(func)
    def public(*args, **kwargs):
        with np.errstate(**_DEFAULT_ERRSTATE):
            return func(*args, **kwargs)
    return public


def _fmt(shape) -> str:
    return "(" + ", ".join(str(n) for n in shape) + ("," if len(shape) == 1 else "") + ")"


def _expected(trailing) -> str:
    return "(..., " + ", ".join(map(str, trailing)) + ")" if trailing else "(...)"


def as_array(value, name: str, func: str, trailing: tuple[int, ...],
             finite: bool = True) -> np.ndarray:
    """Return ``value`` as a finite float64 array of shape ``(..., *trailing)``.

    Parameters
    ----------
    value : array-like
        The argument as given.
    name, func : str
        Argument and function name, for the error message.
    trailing : tuple of int
        Required trailing dimensions; ``()`` for a batch of scalars.
    finite : bool
        Check for NaN and infinite values. ``False`` only where a guarded kernel (see
        :mod:`rigidmotion.codegen`) checks them in the same pass, and the caller validates again
        with ``finite=True`` when the kernel refuses an item.

    Raises
    ------
    TypeError
        If the values are not real numbers (complex, strings, objects), or ``value`` is a
        masked array: its mask would be lost without a word, so the caller decides what the
        masked items mean (``value.filled(...)``, or ``value.compressed()``).
    ValueError
        If the value is not an array (a ragged nested list), the trailing dimensions are
        wrong or a value is NaN or infinite.
    """
    if isinstance(value, np.ma.MaskedArray):
        raise TypeError(f"{func}: argument '{name}' is a masked array; pass a plain array, "
                        "e.g. value.filled(...) or value.compressed()")
    try:
        arr = np.asarray(value)
    except ValueError:   # numpy refuses ragged nested sequences
        raise ValueError(f"{func}: argument '{name}' must be an array of shape "
                         f"{_expected(trailing)}; got a ragged nested sequence") from None
    if arr.dtype.kind not in "biuf":
        raise TypeError(
            f"{func}: argument '{name}' must hold real numbers, got dtype {arr.dtype}")
    arr = arr.astype(np.float64, copy=False)
    n = len(trailing)
    if arr.ndim < n or arr.shape[arr.ndim - n:] != tuple(trailing):
        raise ValueError(f"{func}: argument '{name}' must have shape {_expected(trailing)}, "
                         f"got shape {_fmt(arr.shape)}")
    if finite and not _all_finite(arr):
        raise ValueError(f"{func}: argument '{name}' contains NaN or infinite values")
    return arr


def _all_finite(arr: np.ndarray) -> bool:
    """Whether every value is finite.

    For large arrays, one pass without a boolean temporary: the sum of finite values is finite
    unless it overflows, and only then (or for a real NaN or inf) is every value checked.
    """
    if arr.size < 4096:
        return bool(np.isfinite(arr).all())
    with np.errstate(over="ignore", invalid="ignore"):
        total = arr.sum()
    return bool(np.isfinite(total)) or bool(np.isfinite(arr).all())


def batch_shape(func: str, **arrays_and_trailing) -> tuple[int, ...]:
    """Broadcast the leading (batch) dimensions of several validated arguments.

    Call as ``batch_shape("f", p=(p, 1), q=(q, 1))`` where the number is how many trailing
    dimensions belong to one item.
    """
    shapes = {}
    for name, (arr, n) in arrays_and_trailing.items():
        shapes[name] = arr.shape[: arr.ndim - n]
    try:
        return np.broadcast_shapes(*shapes.values())
    except ValueError:
        listed = ", ".join(f"'{k}' has batch shape {_fmt(v)}" for k, v in shapes.items())
        raise ValueError(f"{func}: incompatible batch shapes: {listed}") from None


def require_nonzero(norm: np.ndarray, name: str, func: str, what: str,
                    where: np.ndarray | None = None) -> None:
    """Raise if any ``norm`` is zero (where ``where`` is true, if given)."""
    bad = norm == 0.0
    if where is not None:
        bad &= where
    if bad.any():
        count = int(np.count_nonzero(bad))
        raise ValueError(f"{func}: argument '{name}' has {count} item(s) with {what}")
