"""Euler angles: elementary rotations and the twelve rotation sequences (book chapter "Euler
angles").

Derived in ``book/euler_angles.ipynb`` from notes §2.3, definition 2.3, eq. (2.21)–(2.25).

Convention
----------
All matrices are *passive* direction cosine matrices :math:`C_{ba}` (``u_b = C_ba @ u_a``).
A sequence ``seq`` such as ``"zxy"`` names the three axes in the order the rotations are
applied, each about an axis of the frame that the previous rotations produced (a moving
frame; scipy calls these *intrinsic* sequences and writes them in uppercase, ``"ZXY"``).
The angles come in the same order, so

``dcm_from_euler([a1, a2, a3], "zxy") == dcm_y(a3) @ dcm_x(a2) @ dcm_z(a1)``

which is ``Rotation.from_euler("ZXY", [a1, a2, a3]).as_matrix().T`` in scipy (whose matrices
are active). The notes' ZXZ matrix (2.22) is ``dcm_from_euler([psi, theta, phi], "zxz")`` and
their ZXY matrix (2.24) is ``dcm_from_euler([psi, phi, theta], "zxy")``.
"""

from __future__ import annotations

import warnings

import numpy as np

from rigidmotion import _runner
from rigidmotion._generated import euler as _gen
from rigidmotion._validate import as_array, own_errstate
from rigidmotion.dcm import ROTATION_ATOL, _require_rotation

__all__ = [
    "EULER_SEQUENCES",
    "GIMBAL_LOCK_TOL",
    "GimbalLockWarning",
    "dcm_from_euler",
    "dcm_x",
    "dcm_y",
    "dcm_z",
    "euler_from_dcm",
]

#: The twelve valid sequences: six proper Euler sequences (first axis = third axis) and six
#: Tait–Bryan sequences (three different axes).
EULER_SEQUENCES = ("zxz", "xyx", "yzy", "zyz", "xzx", "yxy",
                   "xyz", "yzx", "zxy", "xzy", "zyx", "yxz")

#: Gimbal lock is declared when the middle angle is within this many radians of a singular
#: value (0 or pi for proper Euler sequences, +-pi/2 for Tait–Bryan sequences). It is the
#: threshold scipy uses too. Closer to the singularity than this, the first and third angles
#: are determined only to about ``eps / GIMBAL_LOCK_TOL`` ~ 1e-9 rad by the regular formulas,
#: and the split of the free rotation between them means nothing.
GIMBAL_LOCK_TOL = 1e-7


class GimbalLockWarning(UserWarning):
    """The middle Euler angle is at a singular value: only a combination of the first and
    third angles is determined, so the third angle was set to zero.

    Silence it with ``euler_from_dcm(..., warn=False)`` or with the warnings filter,
    ``warnings.simplefilter("ignore", GimbalLockWarning)``.
    """


def _check_seq(seq, func: str) -> str:
    if not isinstance(seq, str) or seq not in EULER_SEQUENCES:
        hint = ""
        if isinstance(seq, str) and seq.lower() in EULER_SEQUENCES:
            hint = (f" (sequences are lowercase here; scipy's intrinsic {seq.upper()!r} is "
                    f"{seq.lower()!r})")
        raise ValueError(
            f"{func}: argument 'seq' must be one of " + ", ".join(map(repr, EULER_SEQUENCES))
            + f"; got {seq!r}{hint}")
    return seq


def _elementary(kernel, angle, func: str):
    angle = as_array(angle, "angle", func, ())
    out = np.empty(angle.shape + (3, 3))
    return _runner.call(kernel, angle, out)


@own_errstate
def dcm_x(angle):
    r"""Elementary direction cosine matrix :math:`C_x(\varphi)`: frame b is frame a turned by
    ``angle`` about their common x axis.

    .. math::

        C_x(\varphi) = \begin{bmatrix} 1 & 0 & 0 \\ 0 & \cos\varphi & \sin\varphi \\
        0 & -\sin\varphi & \cos\varphi \end{bmatrix}

    Notes eq. (2.21), derived from the dot products of the basis vectors,
    :math:`(C_{ba})_{mn} = \bm{e}_{b,m} \cdot \bm{e}_{a,n}`. Passive: ``u_b = dcm_x(a) @ u_a``;
    the active rotation of a vector by the same angle is the transpose. A positive angle turns
    the frame right-handedly about x.

    Parameters
    ----------
    angle : array-like, shape (...)
        Angle in radians.

    Returns
    -------
    ndarray, shape (..., 3, 3)

    Raises
    ------
    ValueError
        If ``angle`` holds NaN or infinite values.

    See Also
    --------
    dcm_y, dcm_z, dcm_from_euler

    Examples
    --------
    >>> dcm_x(np.pi / 2).round(12) + 0.0
    array([[ 1.,  0.,  0.],
           [ 0.,  0.,  1.],
           [ 0., -1.,  0.]])
    >>> dcm_x([0.1, 0.2, 0.3]).shape
    (3, 3, 3)
    """
    return _elementary(_gen.dcm_x, angle, "dcm_x")


@own_errstate
def dcm_y(angle):
    r"""Elementary direction cosine matrix :math:`C_y(\theta)`: frame b is frame a turned by
    ``angle`` about their common y axis.

    .. math::

        C_y(\theta) = \begin{bmatrix} \cos\theta & 0 & -\sin\theta \\ 0 & 1 & 0 \\
        \sin\theta & 0 & \cos\theta \end{bmatrix}

    Notes eq. (2.21), corrected: the notes print :math:`\sin\theta` in the (3, 3) entry, which
    would make the matrix non-orthogonal. Passive: ``u_b = dcm_y(a) @ u_a``.

    Parameters
    ----------
    angle : array-like, shape (...)
        Angle in radians.

    Returns
    -------
    ndarray, shape (..., 3, 3)

    Raises
    ------
    ValueError
        If ``angle`` holds NaN or infinite values.

    See Also
    --------
    dcm_x, dcm_z, dcm_from_euler

    Examples
    --------
    >>> dcm_y(np.pi / 2).round(12) + 0.0
    array([[ 0.,  0., -1.],
           [ 0.,  1.,  0.],
           [ 1.,  0.,  0.]])
    """
    return _elementary(_gen.dcm_y, angle, "dcm_y")


@own_errstate
def dcm_z(angle):
    r"""Elementary direction cosine matrix :math:`C_z(\psi)`: frame b is frame a turned by
    ``angle`` about their common z axis.

    .. math::

        C_z(\psi) = \begin{bmatrix} \cos\psi & \sin\psi & 0 \\ -\sin\psi & \cos\psi & 0 \\
        0 & 0 & 1 \end{bmatrix}

    Notes eq. (2.21). Passive: ``u_b = dcm_z(a) @ u_a``.

    Parameters
    ----------
    angle : array-like, shape (...)
        Angle in radians.

    Returns
    -------
    ndarray, shape (..., 3, 3)

    Raises
    ------
    ValueError
        If ``angle`` holds NaN or infinite values.

    See Also
    --------
    dcm_x, dcm_y, dcm_from_euler

    Examples
    --------
    >>> dcm_z(np.pi / 2).round(12) + 0.0
    array([[ 0.,  1.,  0.],
           [-1.,  0.,  0.],
           [ 0.,  0.,  1.]])
    """
    return _elementary(_gen.dcm_z, angle, "dcm_z")


@own_errstate
def dcm_from_euler(angles, seq):
    r"""Direction cosine matrix :math:`C_{ba}` of three successive elementary rotations.

    For ``seq = "ijk"`` (axis names, in the order the rotations are applied) and
    ``angles = [a1, a2, a3]`` in the same order,

    .. math::

        C_{ba} = C_k(a_3)\, C_j(a_2)\, C_i(a_1)

    Frame 1 is frame a turned by :math:`a_1` about its axis i, frame 2 is frame 1 turned by
    :math:`a_2` about *its* axis j, and frame b is frame 2 turned by :math:`a_3` about its axis
    k (a moving frame), composed by :math:`C_{ca} = C_{cb} C_{ba}` (notes eq. 2.20). This is
    scipy's intrinsic sequence ``seq.upper()``, transposed:
    ``Rotation.from_euler(seq.upper(), angles).as_matrix().T``.

    Notes eq. (2.22) (ZXZ: ``dcm_from_euler([psi, theta, phi], "zxz")``) and (2.24) (ZXY:
    ``dcm_from_euler([psi, phi, theta], "zxy")``), and the other ten sequences built from the
    same elementary matrices (2.21).

    Parameters
    ----------
    angles : array-like, shape (..., 3)
        The three angles in radians, in the order the rotations are applied.
    seq : str
        One of the twelve lowercase names in :data:`EULER_SEQUENCES`: the proper Euler
        sequences ``zxz, xyx, yzy, zyz, xzx, yxy`` and the Tait–Bryan sequences
        ``xyz, yzx, zxy, xzy, zyx, yxz``.

    Returns
    -------
    ndarray, shape (..., 3, 3)
        The passive matrix :math:`C_{ba}`, ``u_b = C_ba @ u_a``.

    Raises
    ------
    ValueError
        If ``seq`` is not one of the twelve names (the message lists them), ``angles`` does not
        have shape (..., 3), or holds NaN or infinite values.

    See Also
    --------
    euler_from_dcm : the inverse.
    dcm_x, dcm_y, dcm_z : the elementary matrices.

    Examples
    --------
    >>> C = dcm_from_euler([0.1, 0.2, 0.3], "zxy")
    >>> bool(np.allclose(C, dcm_y(0.3) @ dcm_x(0.2) @ dcm_z(0.1)))
    True
    >>> dcm_from_euler(np.zeros((4, 2, 3)), "zyx").shape
    (4, 2, 3, 3)
    >>> dcm_from_euler([0.1, 0.2, 0.3], "ZXY")
    Traceback (most recent call last):
    ...
    ValueError: dcm_from_euler: argument 'seq' must be one of 'zxz', 'xyx', 'yzy', 'zyz',
    'xzx', 'yxy', 'xyz', 'yzx', 'zxy', 'xzy', 'zyx', 'yxz'; got 'ZXY' (sequences are lowercase
    here; scipy's intrinsic 'ZXY' is 'zxy')
    """
    func = "dcm_from_euler"
    seq = _check_seq(seq, func)
    angles = as_array(angles, "angles", func, (3,))
    out = np.empty(angles.shape[:-1] + (3, 3))
    # Look the kernel up at call time, through the module object (tests may swap it).
    return _runner.call(getattr(_gen, "dcm_from_euler_" + seq), angles, out)


@own_errstate
def euler_from_dcm(C, seq, warn=True):
    r"""Euler angles of a direction cosine matrix for a rotation sequence.

    The inverse of :func:`dcm_from_euler`: returns ``[a1, a2, a3]`` with
    ``dcm_from_euler([a1, a2, a3], seq) == C``. Every angle comes from ``arctan2`` of two
    entries of ``C`` (derived in the book for the twelve sequences from the axis indices and
    their parity; notes eq. (2.23) and (2.25) are the ZXZ and ZXY cases, which the notes write
    with a plain arctan of a ratio and so lose the quadrant), so every quadrant is recovered.

    Ranges of the returned angles:

    * first and third angle in :math:`(-\pi, \pi]`;
    * middle angle in :math:`[0, \pi]` for proper Euler sequences (``zxz`` ...), in
      :math:`[-\pi/2, \pi/2]` for Tait–Bryan sequences (``xyz`` ...).

    Within these ranges the angles are unique, except at gimbal lock.

    Gimbal lock: when the middle angle is within :data:`GIMBAL_LOCK_TOL` (1e-7 rad) of a
    singular value (0 or :math:`\pi` for proper sequences, :math:`\pm\pi/2` for Tait–Bryan
    ones), the matrix depends on the first and third angle only through their sum or
    difference. The function then returns the middle angle as computed, the third angle
    exactly 0, and the first angle that, with these two, rebuilds ``C`` (read from the row of
    ``C`` of the middle axis; exact at the singular value, within about the tolerance near
    it). This is also scipy's choice for intrinsic sequences. A :class:`GimbalLockWarning` is
    emitted once per call if any item is locked, unless ``warn=False``.

    Parameters
    ----------
    C : array-like, shape (..., 3, 3)
        Passive direction cosine matrices :math:`C_{ba}`. They must pass the package's one
        rotation test, :func:`rigidmotion.dcm.is_rotation_matrix` with its default tolerance
        :data:`rigidmotion.dcm.ROTATION_ATOL` (1e-6): every constraint residual, that is every
        entry of :math:`C C^\mathsf{T} - E_3`, at most 1e-6 in magnitude, and a positive
        determinant. Any other matrix is refused, a positive multiple of a rotation too (unlike
        :func:`rigidmotion.euler_parameters.quat_from_dcm`, which takes it as that rotation): a
        matrix with an entry near 1e308 is refused without overflow.
    seq : str
        One of the twelve lowercase names in :data:`EULER_SEQUENCES`, meaning as in
        :func:`dcm_from_euler`.
    warn : bool, default True
        Emit a :class:`GimbalLockWarning` if any item is at gimbal lock.

    Returns
    -------
    ndarray, shape (..., 3)
        ``[a1, a2, a3]`` in radians, in the order the rotations are applied.

    Raises
    ------
    ValueError
        If ``seq`` is not one of the twelve names, ``C`` does not have shape (..., 3, 3),
        holds NaN or infinite values, or an item is not a rotation matrix.
    TypeError
        If ``warn`` is not a bool.

    Warns
    -----
    GimbalLockWarning
        If any item is at gimbal lock and ``warn`` is true.

    See Also
    --------
    dcm_from_euler : the forward map.

    Examples
    --------
    >>> C = dcm_from_euler([2.5, -1.0, -3.0], "zxy")
    >>> euler_from_dcm(C, "zxy").round(12)
    array([ 2.5, -1. , -3. ])

    At gimbal lock (ZXY with middle angle pi/2) only ``a1 + a3`` is determined:

    >>> C = dcm_from_euler([0.3, np.pi / 2, 0.5], "zxy")
    >>> euler_from_dcm(C, "zxy", warn=False).round(12) + 0.0
    array([0.8       , 1.57079633, 0.        ])
    """
    func = "euler_from_dcm"
    seq = _check_seq(seq, func)
    if not isinstance(warn, (bool, np.bool_)):
        raise TypeError(f"{func}: argument 'warn' must be a bool, got {type(warn).__name__}")
    C = as_array(C, "C", func, (3, 3))
    _require_rotation(C, func, "C", ROTATION_ATOL)
    batch = C.shape[:-2]
    angles = np.empty(batch + (3,))
    first_locked = np.empty(batch)
    # The kernel evaluates both branches: the regular angles, and the first angle of the
    # locked decomposition (third angle = 0), read from the row of the middle axis.
    _runner.call(getattr(_gen, "euler_from_dcm_" + seq), C, angles, first_locked)

    # Branch choice. The regular first and third angles are arctan2(f sin a, f cos a) with
    # f = sin(a2) (proper) or cos(a2) (Tait–Bryan); at the singular middle angle f = 0 and both
    # arguments are rounding noise. Decide on the middle angle itself, which is accurate
    # everywhere (arctan2 of sin and cos, never arccos/arcsin of a rounded entry).
    middle = angles[..., 1]
    if seq[0] == seq[2]:  # proper Euler: singular at a2 = 0 and a2 = pi
        locked = (middle <= GIMBAL_LOCK_TOL) | (middle >= np.pi - GIMBAL_LOCK_TOL)
    else:  # Tait–Bryan: singular at a2 = +-pi/2
        locked = np.abs(np.abs(middle) - np.pi / 2) <= GIMBAL_LOCK_TOL
    angles[..., 0] = np.where(locked, first_locked, angles[..., 0])
    angles[..., 2] = np.where(locked, 0.0, angles[..., 2])

    # arctan2 returns -pi for a negative zero first argument (arctan2(-0.0, -1.0)); the
    # documented range of the first and third angles is (-pi, pi], so fold -pi onto pi.
    outer = angles[..., ::2]
    outer[outer <= -np.pi] += 2 * np.pi

    if warn and locked.any():
        warnings.warn(
            f"{func}: gimbal lock in {int(np.count_nonzero(locked))} item(s) for sequence "
            f"{seq!r} (middle angle within {GIMBAL_LOCK_TOL:g} rad of a singular value); "
            "the third angle was set to 0 and the whole free rotation put in the first",
            GimbalLockWarning, stacklevel=2)
    return angles
