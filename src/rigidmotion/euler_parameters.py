"""Euler parameters and the direction cosine matrix (book chapter "Euler parameters and the
direction cosine matrix").

Derived in ``book/euler_parameters.ipynb`` from notes §2.5.4, eq. (2.83)–(2.99): the rotation
matrices of a unit quaternion (theorems 2.8 and 2.9) and the quaternion of a direction cosine
matrix by the largest of the four pivots (2.92)–(2.96), Shepperd's method.
"""

from __future__ import annotations

import numpy as np

from rigidmotion import _runner
from rigidmotion._generated import euler_parameters as _gen
from rigidmotion._validate import as_array, own_errstate
from rigidmotion.dcm import DET_WINDOW, _normalised_for_conversion, _not_a_rotation
from rigidmotion.numerics import unit_rows

__all__ = ["dcm_from_quat", "quat_from_dcm", "quat_from_rotation_matrix",
           "rotation_matrix_from_quat", "rotvec_from_rotation_matrix"]

def _branches():
    """The kernels of the four branches of (2.92)-(2.95), in the order of the pivots
    4 q_0^2, ..., 4 q_3^2."""
    return (_gen.quat_from_dcm_branch0, _gen.quat_from_dcm_branch1,
            _gen.quat_from_dcm_branch2, _gen.quat_from_dcm_branch3)


_ZERO_Q = "argument 'q' has {count} item(s) with zero norm (a rotation needs a non-zero quaternion)"


def _matrix_of_quat(kernel, q, out, func):
    """Validate ``q`` (..., 4) and evaluate the normalising ``kernel`` (eq. ep-R-fused).

    One guarded pass: the kernel divides by ``q.q`` inside the closed form. If any item has
    ``q.q`` outside [``SQUARES_MIN``, ``SQUARES_MAX``] of :mod:`rigidmotion.numerics` (zero, tiny
    or huge quaternions), the careful path runs
    instead, chunk by chunk: each chunk is normalised (dividing by the largest magnitude first
    where the sum of squares could underflow or overflow) and the same kernel, whose guard the
    unit rows pass, turns it into matrices; a zero quaternion raises.
    """
    # NaN and infinity are checked by the guarded kernel in its one pass over the data; only
    # if it refuses an item is ``q`` checked again here, which raises for them.
    q = as_array(q, "q", func, (4,), finite=False)
    out = _runner.check_out(out, q.shape[:-1] + (3, 3), func)

    def careful(q, out):
        unit, zero = unit_rows(q)
        if zero is not None:
            return {_ZERO_Q: int(np.count_nonzero(zero))}
        _runner.attempt(kernel, unit, out)   # |unit| = 1: inside the guard
        return None

    return _runner.one_pass(func, kernel, {"q": q}, out, careful)


@own_errstate
def rotation_matrix_from_quat(q, *, out=None):
    r"""Active vector rotation matrix :math:`R_{ba}(q)` of a quaternion.

    .. math::

        R_{ba}(q) = \begin{bmatrix}
        1 - 2(q_2^2 + q_3^2) & 2(q_1 q_2 - q_3 q_0) & 2(q_1 q_3 + q_2 q_0) \\
        2(q_1 q_2 + q_3 q_0) & 1 - 2(q_1^2 + q_3^2) & 2(q_2 q_3 - q_1 q_0) \\
        2(q_3 q_1 - q_2 q_0) & 2(q_2 q_3 + q_1 q_0) & 1 - 2(q_1^2 + q_2^2)
        \end{bmatrix}

    Notes eq. (2.86) (theorem 2.8): the lower-right block of :math:`L(q) R(q^*)`, so that
    ``R @ a`` is the vector part of the Hamilton product :math:`q\,[0, a]\,q^*` (2.78), the
    vector ``a`` turned by the angle :math:`\Phi` about the axis :math:`e` when
    :math:`q = [\cos\frac{\Phi}{2}, e \sin\frac{\Phi}{2}]`. It is the transpose of
    :func:`dcm_from_quat`; ``q`` and ``-q`` give the same matrix.

    Parameters
    ----------
    q : array-like, shape (..., 4)
        Quaternions, Hamilton convention, scalar first ``[w, x, y, z]``. A quaternion that is
        not of unit norm is normalised first.
    out : ndarray, shape (..., 3, 3), optional
        Preallocated float64 array of exactly the result's shape to write into (it is
        returned); a wrong shape or dtype raises ValueError.

    Returns
    -------
    ndarray, shape (..., 3, 3)
        The rotation matrices (orthogonal, determinant +1).

    Raises
    ------
    ValueError
        If ``q`` does not have shape (..., 4), holds NaN or infinite values, or has an item
        equal to zero.

    See Also
    --------
    dcm_from_quat : the passive matrix :math:`C_{ba} = R_{ba}^T`.
    quat_from_dcm : the inverse map.

    Examples
    --------
    A third of a turn about :math:`(1, 1, 1)`, given as a quaternion of norm 2:

    >>> rotation_matrix_from_quat([1.0, 1.0, 1.0, 1.0])
    array([[0., 0., 1.],
           [1., 0., 0.],
           [0., 1., 0.]])
    """
    return _matrix_of_quat(_gen.rotation_matrix_from_quat, q, out, "rotation_matrix_from_quat")


@own_errstate
def dcm_from_quat(q, *, out=None):
    r"""Direction cosine matrix :math:`C_{ba}(q)` of a quaternion (passive).

    .. math::

        C_{ba}(q) = (1 - 2 \mathbf{q}^T \mathbf{q}) E_3 + 2 \mathbf{q} \mathbf{q}^T
        - 2 q_0 \mathbf{q}^\times = R_{ba}(q)^T

    Notes eq. (2.87) (theorem 2.9) and (2.90), with :math:`q = [q_0, \mathbf{q}]`. It maps the
    components of a fixed vector in frame a to its components in frame b,
    ``u_b = C @ u_a``, which is the vector part of :math:`q^*\,[0, u_a]\,q` (2.88). The
    quaternion ``q`` is the one of the rotation that carries the axes of frame a onto those of
    frame b; ``q`` and ``-q`` give the same matrix.

    Parameters
    ----------
    q : array-like, shape (..., 4)
        Quaternions, Hamilton convention, scalar first ``[w, x, y, z]``. A quaternion that is
        not of unit norm is normalised first.
    out : ndarray, shape (..., 3, 3), optional
        Preallocated float64 array of exactly the result's shape to write into (it is
        returned); a wrong shape or dtype raises ValueError.

    Returns
    -------
    ndarray, shape (..., 3, 3)
        The direction cosine matrices (orthogonal, determinant +1).

    Raises
    ------
    ValueError
        If ``q`` does not have shape (..., 4), holds NaN or infinite values, or has an item
        equal to zero.

    See Also
    --------
    rotation_matrix_from_quat : the active matrix :math:`R_{ba} = C_{ba}^T`.
    quat_from_dcm : the inverse map.

    Notes
    -----
    With this (Hamilton, passive) convention, composition reverses the order of the product:
    ``dcm_from_quat(quat_mul(p, q))`` equals ``dcm_from_quat(q) @ dcm_from_quat(p)``. So for
    frames, :math:`C_{ca} = C_{cb} C_{ba}` belongs to :math:`q_{ca} = q_{ba} q_{cb}`, the reverse
    of the order stated in the notes after eq. (2.98); see the book chapter for the derivation.

    Examples
    --------
    >>> dcm_from_quat([1.0, 1.0, 1.0, 1.0])
    array([[0., 1., 0.],
           [0., 0., 1.],
           [1., 0., 0.]])
    """
    return _matrix_of_quat(_gen.dcm_from_quat, q, out, "dcm_from_quat")


@own_errstate
def quat_from_dcm(C, *, out=None, assume_valid=False):
    r"""Unit quaternion (Euler parameters) of a direction cosine matrix, by Shepperd's method.

    The entries of :math:`C_{ba}` determine every product :math:`4 q_i q_j` linearly
    (notes eq. 2.91), which gives the four formulas (2.92)–(2.95). Formula :math:`i` divides
    by :math:`4 q_i` and is singular where :math:`q_i = 0`. For each matrix this function
    takes the four pivots of (2.96),

    .. math::

        4 q_0^2 = 1 + C_{11} + C_{22} + C_{33}, \quad
        4 q_1^2 = 1 + C_{11} - C_{22} - C_{33}, \quad \ldots,

    and uses the formula of the largest one, :math:`b`: its result is proportional to column
    :math:`b` of :math:`K = 4 q q^T`, so it is computed in one pass as that column divided by
    its norm (see :func:`quat_from_rotation_matrix`). The pivots sum to 4, so the largest is
    at least 1 and the result is accurate to machine precision for every rotation. Of the two
    quaternions ``q`` and ``-q`` of a rotation, the one with ``w >= 0`` is returned. The
    one-pass kernel also computes :math:`\det C`; matrices outside the window
    :math:`|\det C - 1| \le 2^{-20}`, and matrices with huge entries, where the squared
    norm of the column could overflow (the kernel's guard refuses them), take the careful
    path (rescaled as described below, then the kernel again, or the branch path: pivots,
    each formula on its items, and a normalisation).

    Parameters
    ----------
    C : array-like, shape (..., 3, 3)
        Direction cosine matrices :math:`C_{ba}` (passive, ``u_b = C @ u_a``), rotation
        matrices or approximations of them with positive determinant (see the policy below).
    out : ndarray, shape (..., 4), optional
        Preallocated float64 array of exactly the result's shape to write into (it is
        returned); a wrong shape or dtype raises ValueError.
    assume_valid : bool, default False
        Skip the determinant check (scipy's keyword): see the policy below.

    Returns
    -------
    ndarray, shape (..., 4)
        Unit quaternions, Hamilton convention, scalar first ``[w, x, y, z]``, with ``w >= 0``,
        such that ``dcm_from_quat(quat_from_dcm(C))`` is ``C`` for a rotation matrix ``C``.

    Raises
    ------
    ValueError
        If ``C`` does not have shape (..., 3, 3), holds NaN or infinite values, or (unless
        ``assume_valid``) has an item whose determinant is not positive.
    TypeError
        If ``C`` does not hold real numbers or ``assume_valid`` is not a bool.

    Notes
    -----
    Policy for matrices that are not exactly rotations (the same as scipy's
    ``Rotation.from_matrix``, which refuses a determinant that is not positive and takes any
    other matrix as an approximation of a rotation):

    * a matrix whose determinant is not positive (a reflection, a singular matrix, or one whose
      determinant is below about 1e-308 times the cube of its largest entry) raises
      ValueError;
    * any other finite matrix :math:`M` is taken as an approximation of a rotation. If
      :math:`|\det M - 1| \le 2^{-20}` (``rigidmotion.dcm.DET_WINDOW``) the result is
      Shepperd's column of :math:`M` itself, normalised; otherwise it is that of
      :math:`M / (\det M)^{1/3}` (computed without overflow or underflow, after scaling
      :math:`M` by a power of two of its largest entry). A positive multiple :math:`sR` of a
      rotation :math:`R` therefore gives the result of :math:`R`, whatever :math:`s` (from
      subnormal to 1e308; within :math:`|s - 1|` when :math:`s^3` is inside the window).
      For :math:`M = R + E` near a rotation :math:`R` the result differs from that of
      :math:`R` by at most about :math:`10 \max_{ij} |E_{ij}|` (distance of the quaternions),
      not in general the quaternion of the nearest rotation, which scipy computes at several
      times the cost.

    ``assume_valid=True`` (scipy's keyword) skips the determinant, which the one-pass kernel
    otherwise computes as a second output (one more number written per matrix, checked
    against the window in numpy): the matrices are assumed to be rotations. The
    result is then Shepperd's normalised column of whatever matrix is given (finite, of unit
    norm, meaningless for a matrix that is not a rotation, and wrong for a reflection); only
    a batch that the kernel's guard refuses (entries so large that the column's squared norm
    overflows) is rescaled as above, without raising.

    See Also
    --------
    dcm_from_quat : the inverse map.
    quat_from_rotation_matrix : the same for an active matrix ``R = C^T``.

    Examples
    --------
    >>> quat_from_dcm([[0.0, 1.0, 0.0], [0.0, 0.0, 1.0], [1.0, 0.0, 0.0]])
    array([0.5, 0.5, 0.5, 0.5])

    A half turn about the x axis (:math:`q_0 = 0`, where formula (2.92) is singular):

    >>> quat_from_dcm([[1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, -1.0]])
    array([0., 1., 0., 0.])

    A positive multiple of a rotation is that rotation; a reflection is refused:

    >>> quat_from_dcm(1e308 * np.eye(3))
    array([1., 0., 0., 0.])
    >>> quat_from_dcm(np.diag([1.0, 1.0, -1.0]))
    Traceback (most recent call last):
    ...
    ValueError: quat_from_dcm: argument 'C' has 1 item(s) with determinant <= 0 (a reflection
    or a singular matrix is not a rotation; a determinant below ~1e-308 times the cube of the
    largest entry counts as 0)
    """
    return _quat_of_matrix(C, out, assume_valid, "quat_from_dcm", "C", False)


def _check_bool(value, name: str, func: str) -> bool:
    if not isinstance(value, (bool, np.bool_)):
        raise TypeError(f"{func}: argument '{name}' must be a bool, got {type(value).__name__}")
    return bool(value)


def _in_window(d: np.ndarray) -> bool:
    """Every determinant ``d`` within ``DET_WINDOW`` of 1 (false for a NaN)."""
    return d.size == 0 or bool(d.min() >= 1.0 - DET_WINDOW and d.max() <= 1.0 + DET_WINDOW)


def _one_pass(func, name, kernels, M, out, check, careful):
    """:func:`rigidmotion._runner.one_pass` of a conversion: ``kernels`` is the pair (kernel,
    the same with the determinant); with ``check`` the second runs, and its determinants must
    lie within ``DET_WINDOW`` of 1."""
    if not check:
        return _runner.one_pass(func, kernels[0], {name: M}, out, careful)
    return _runner.one_pass(func, kernels[1], {name: M}, out, careful, accept=_in_window)


def _prepared(P, check, name):
    """A chunk of matrices prepared for a conversion, or the problem of its ``det <= 0``."""
    P, bad = _normalised_for_conversion(P, check)
    return P, ({_not_a_rotation(name): bad} if bad else None)


def _quat_of_matrix(M, out, assume_valid, func, name, active):
    """The quaternion conversions: one guarded pass, else the careful path chunk by chunk.

    ``active``: ``M`` is an active ``R`` (its transpose is the passive ``C`` of the formulas).
    """
    check = not _check_bool(assume_valid, "assume_valid", func)
    M = as_array(M, name, func, (3, 3), finite=False)   # the kernel checks NaN and inf
    out = _runner.check_out(out, M.shape[:-2] + (4,), func)
    kernels = ((_gen.quat_from_rotation_matrix, _gen.quat_from_rotation_matrix_and_det)
               if active else (_gen.quat_from_dcm, _gen.quat_from_dcm_and_det))
    kernel = kernels[0]

    def careful(M, q):
        P, problem = _prepared(M, check, name)
        if problem is None and _runner.attempt(kernel, P, q):
            _quat_from_dcm_chunk(np.swapaxes(P, -1, -2) if active else P, q)
        return problem

    return _one_pass(func, name, kernels, M, out, check, careful)


def _quat_by_branches(C, out):
    """The branch path of Shepperd's method, for matrices the fused kernel refuses.

    Pivots first, then each formula (2.92)-(2.95) on the items whose largest pivot it has, then
    a normalisation; valid for every finite matrix whose pivots do not overflow (the public
    functions call it only on matrices rescaled by ``rigidmotion.dcm``, entries below 1e108).
    """
    return _runner.chunked("quat_from_dcm", {"C": (C, 2)}, (out, 1), _quat_from_dcm_chunk)


@own_errstate
def quat_from_rotation_matrix(R, *, out=None, assume_valid=False):
    r"""Unit quaternion of an active rotation matrix :math:`R_{ba}`, by Shepperd's method.

    The same as :func:`quat_from_dcm` applied to :math:`C_{ba} = R_{ba}^T`, in one pass: the
    symmetric matrix :math:`K = 4 q q^T` is linear in the entries of ``R`` (notes eq. 2.91 with
    :math:`C = R^T`), its diagonal holds the pivots (2.96), and with :math:`b` the largest
    pivot the column :math:`n = K e_b = 4 q_b q` gives

    .. math::

        q = \sigma \frac{n}{|n|}, \qquad \sigma = -1 \text{ if } n_0 < 0 \text{ else } 1,

    the quaternion with ``w >= 0`` (the largest pivot is at least 1, so :math:`|n| \ge 1`).

    Parameters
    ----------
    R : array-like, shape (..., 3, 3)
        Active rotation matrices (``b = R @ a``), or approximations of them with positive
        determinant, as for :func:`quat_from_dcm` (the same policy, with ``R`` for ``C``).
    out : ndarray, shape (..., 4), optional
        Preallocated float64 array of exactly the result's shape to write into (it is
        returned); a wrong shape or dtype raises ValueError.
    assume_valid : bool, default False
        Skip the determinant check (scipy's keyword), as for :func:`quat_from_dcm`.

    Returns
    -------
    ndarray, shape (..., 4)
        Unit quaternions, Hamilton convention, scalar first ``[w, x, y, z]``, with ``w >= 0``,
        such that ``rotation_matrix_from_quat(quat_from_rotation_matrix(R))`` is ``R`` for a
        rotation matrix ``R``.

    Raises
    ------
    ValueError
        If ``R`` does not have shape (..., 3, 3), holds NaN or infinite values, or (unless
        ``assume_valid``) has an item whose determinant is not positive.
    TypeError
        If ``R`` does not hold real numbers or ``assume_valid`` is not a bool.

    See Also
    --------
    quat_from_dcm : the same for the passive matrix :math:`C_{ba} = R_{ba}^T`.
    rotation_matrix_from_quat : the inverse map.
    rotvec_from_rotation_matrix : the rotation vector of ``R``.

    Examples
    --------
    A third of a turn about :math:`(1, 1, 1)`, x to y to z:

    >>> quat_from_rotation_matrix([[0.0, 0.0, 1.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]])
    array([0.5, 0.5, 0.5, 0.5])
    """
    return _quat_of_matrix(R, out, assume_valid, "quat_from_rotation_matrix", "R", True)


@own_errstate
def rotvec_from_rotation_matrix(R, *, out=None, assume_valid=False):
    r"""Rotation vector :math:`r = \Phi e` of an active rotation matrix, angle in :math:`[0, \pi]`.

    From the column :math:`n = K e_b` of Shepperd's method (see
    :func:`quat_from_rotation_matrix`; notes eq. (2.91)–(2.96)), with
    :math:`\mathbf n = [n_1, n_2, n_3]`, the half angle
    :math:`h = \operatorname{atan2}(|\mathbf n|, |n_0|)` and

    .. math::

        r = \frac{2 \sigma \mathbf n}{|n| \operatorname{sinc} h}
          = 2 h \frac{\mathbf q}{|\mathbf q|} , \qquad
        \operatorname{sinc} h = \frac{\sin h}{h} ,

    which is :math:`\Phi e` for :math:`q = [\cos\frac{\Phi}{2}, e \sin\frac{\Phi}{2}]`
    (notes eq. (2.78)) with :math:`q_0 \ge 0`. The sinc form has no small divisor: it is exact
    at :math:`\Phi = 0` and accurate near :math:`\pi`, where the largest pivot is a vector
    component. At :math:`\Phi = \pi` both :math:`r` and :math:`-r` are valid; one of them is
    returned. ``R @ a`` turns ``a`` by :math:`\Phi = |r|` about :math:`e = r / |r|`
    (right-handed).

    Parameters
    ----------
    R : array-like, shape (..., 3, 3)
        Active rotation matrices (``b = R @ a``), or approximations of them with positive
        determinant: the result is the rotation vector of the unit quaternion that
        :func:`quat_from_rotation_matrix` returns, under the same policy (see
        :func:`quat_from_dcm`); so ``1e308 * np.eye(3)`` gives ``[0, 0, 0]``.
    out : ndarray, shape (..., 3), optional
        Preallocated float64 array of exactly the result's shape to write into (it is
        returned); a wrong shape or dtype raises ValueError.
    assume_valid : bool, default False
        Skip the determinant check (scipy's keyword), as for :func:`quat_from_dcm`.

    Returns
    -------
    ndarray, shape (..., 3)
        Rotation vectors :math:`\Phi e` with :math:`0 \le \Phi \le \pi`.

    Raises
    ------
    ValueError
        If ``R`` does not have shape (..., 3, 3), holds NaN or infinite values, or (unless
        ``assume_valid``) has an item whose determinant is not positive.
    TypeError
        If ``R`` does not hold real numbers or ``assume_valid`` is not a bool.

    See Also
    --------
    quat_from_rotation_matrix : the unit quaternion of ``R``.
    rigidmotion.axis_angle.axis_angle_from_dcm : axis and angle of a passive matrix.

    Examples
    --------
    A half turn about z:

    >>> rotvec_from_rotation_matrix([[-1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, 1.0]])
    array([0.        , 0.        , 3.14159265])
    """
    func = "rotvec_from_rotation_matrix"
    check = not _check_bool(assume_valid, "assume_valid", func)
    R = as_array(R, "R", func, (3, 3), finite=False)
    out = _runner.check_out(out, R.shape[:-2] + (3,), func)
    kernel = _gen.rotvec_from_rotation_matrix

    def careful(R, r):
        # The matrices rescaled (or refused, for det <= 0), then the kernel again; where it
        # still refuses (huge entries), the unit quaternion by the branch path and its matrix,
        # which the kernel accepts: a rotation matrix built from q has the same rotation vector.
        P, problem = _prepared(R, check, "R")
        if problem is None and _runner.attempt(kernel, P, r):
            q = np.empty((P.shape[0], 4))
            _quat_from_dcm_chunk(np.swapaxes(P, -1, -2), q)
            failed = _runner.attempt(kernel, rotation_matrix_from_quat(q), r)
            assert not failed, "a matrix of a unit quaternion is inside the guard"
        return problem

    kernels = (kernel, _gen.rotvec_from_rotation_matrix_and_det)
    return _one_pass(func, "R", kernels, R, out, check, careful)


def _quat_from_dcm_chunk(C, q):
    """Shepperd's method on one chunk: matrices ``C`` (n, 3, 3) into quaternions ``q`` (n, 4)."""
    n = C.shape[0]
    pivots = _runner.call(_gen.quat_from_dcm_pivots, C, np.empty((n, 4)))
    choice = np.argmax(pivots, axis=-1)
    # One vectorised call per formula on the items that use it (at most four calls, never a
    # loop over items). The other formulas are not evaluated, so their singularities cannot
    # produce warnings or NaNs.
    for branch, kernel in enumerate(_branches()):
        if n == 1:
            items = slice(None) if choice[0] == branch else None
        else:
            items = np.flatnonzero(choice == branch)
            items = items if items.size else None
            if items is not None and items.size == n:
                items = slice(None)
        if items is not None:
            sub = C[items]
            q[items] = _runner.call(kernel, sub, np.empty((sub.shape[0], 4)))
    # For a rotation matrix the norm is already 1 to rounding; for any other matrix this makes
    # the result a unit quaternion (without overflow or underflow of the sum of squares).
    q[...] = unit_rows(q)[0]
