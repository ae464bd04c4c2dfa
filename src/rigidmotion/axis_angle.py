"""Euler axis/angle and the Rodrigues formula (book chapter "Euler axis/angle and the Rodrigues
formula").

Derived in ``book/axis_angle.ipynb`` from notes §2.4, eq. (2.26)–(2.41); rotation vectors
(axis times angle) through eq. (2.31)–(2.33).
"""

from __future__ import annotations

import numpy as np

from rigidmotion import _runner
from rigidmotion._generated import axis_angle as _gen
from rigidmotion._validate import as_array, batch_shape, own_errstate
from rigidmotion.dcm import _normalised_for_conversion, _not_a_rotation
from rigidmotion.numerics import X_AXIS, norm_rows, unit_axes

__all__ = ["axis_angle_from_dcm", "dcm_from_axis_angle", "rotation_matrix_from_axis_angle",
           "rotation_matrix_from_rotvec"]


_ZERO_AXIS = "argument 'axis' has {count} item(s) with zero norm and a non-zero angle"


def _matrix_of_axis_angle(kernel, axis, angle, out, func):
    """Validate and broadcast ``axis`` and ``angle``; evaluate ``kernel`` chunk by chunk."""
    axis = as_array(axis, "axis", func, (3,))
    angle = as_array(angle, "angle", func, ())
    shape = angle.shape
    if axis.shape[:-1] != shape:  # (equal batch shapes need no broadcasting)
        shape = batch_shape(func, axis=(axis, 1), angle=(angle, 0))
    out = _runner.check_out(out, shape + (3, 3), func)
    (axis, angle) = _runner.apart(out, axis, angle)

    def careful(axis, angle, out):
        unit, bad = unit_axes(axis, angle)
        if bad:
            return {_ZERO_AXIS: bad}
        _runner.call(kernel, unit, angle, out)
        return None

    return _runner.chunked(func, {"axis": (axis, 1), "angle": (angle, 0)}, (out, 2), careful)


@own_errstate
def rotation_matrix_from_axis_angle(axis, angle, *, out=None):
    r"""Active vector rotation matrix :math:`R_{ba}` of a rotation by ``angle`` about ``axis``.

    .. math::

        R_{ba} = \cos\Phi\, E_3 + (1 - \cos\Phi)\, e e^\mathsf{T} + \sin\Phi\, e^\times,
        \qquad b = R_{ba}\, a

    Notes eq. (2.31)–(2.33), the matrix form of the Rodrigues formula (2.28). The rotation is
    *active*: it turns a vector within one frame, right-handed about ``axis`` (a positive angle
    turns counter-clockwise when the axis points at the viewer). It equals the matrix
    exponential :math:`\exp(\Phi e^\times)`.

    Parameters
    ----------
    axis : array-like, shape (..., 3)
        Rotation axis :math:`e`. It need not be a unit vector: it is normalised first. A zero
        axis is allowed only with a zero angle, and then gives the identity.
    angle : array-like, shape (...)
        Rotation angle :math:`\Phi` in radians, any real value.
    out : ndarray, shape (..., 3, 3), optional
        Preallocated float64 array of exactly the result's shape to write into (it is
        returned); a wrong shape or dtype raises ValueError.

    Returns
    -------
    ndarray, shape (..., 3, 3)
        :math:`R_{ba}`, where ``...`` is the broadcast of the batch shapes of ``axis`` and
        ``angle``.

    Raises
    ------
    ValueError
        If ``axis`` is not of shape (..., 3), the batch shapes do not broadcast, a value is
        NaN or infinite, or an axis is zero while its angle is not.

    See Also
    --------
    dcm_from_axis_angle : the passive direction cosine matrix, its transpose.
    rotation_matrix_from_rotvec : the same from a rotation vector ``axis * angle``.
    axis_angle_from_dcm : the inverse problem.

    Examples
    --------
    >>> R = rotation_matrix_from_axis_angle([0.0, 0.0, 2.0], np.pi / 2)
    >>> R.round(12) + 0.0
    array([[ 0., -1.,  0.],
           [ 1.,  0.,  0.],
           [ 0.,  0.,  1.]])
    >>> (R @ [1.0, 0.0, 0.0]).round(12) + 0.0
    array([0., 1., 0.])
    >>> rotation_matrix_from_axis_angle([[1.0, 0.0, 0.0], [0.0, 1.0, 0.0]], [0.1, 0.2, 0.3]).shape
    Traceback (most recent call last):
    ...
    ValueError: rotation_matrix_from_axis_angle: incompatible batch shapes:
        'axis' has batch shape (2,), 'angle' has batch shape (3,)
    """
    return _matrix_of_axis_angle(_gen.rotation_matrix_from_axis_angle, axis, angle, out,
                                 "rotation_matrix_from_axis_angle")



@own_errstate
def rotation_matrix_from_rotvec(r, *, out=None):
    r"""Active rotation matrix :math:`R_{ba}` of a rotation vector :math:`\mathbf r = \Phi e`.

    .. math::

        R_{ba} = E_3 + \operatorname{sinc}\theta\, \mathbf r^\times
        + \tfrac12 \operatorname{sinc}^2\tfrac{\theta}{2}\, (\mathbf r^\times)^2,
        \qquad \theta = \lVert \mathbf r \rVert, \quad
        \operatorname{sinc} x = \frac{\sin x}{x}

    Notes eq. (2.31)–(2.33) with :math:`e = \mathbf r/\theta` and :math:`\Phi = \theta`
    (derived in the chapter). The half-angle form of :math:`1 - \cos\theta =
    2\sin^2\frac{\theta}{2}` has no cancellation near :math:`\theta = 0` and is finite there:
    a zero rotation vector gives the identity. The rotation is *active*, right-handed about
    :math:`\mathbf r`; the same as ``rotation_matrix_from_axis_angle(r, norm(r))`` and as the
    matrix exponential :math:`\exp(\mathbf r^\times)`.

    Parameters
    ----------
    r : array-like, shape (..., 3)
        Rotation vectors: the unit axis times the angle in radians, any finite length. The
        angle is :math:`|\mathbf r|` computed without overflow or underflow, and the
        rotation is that by this float64 angle reduced mod :math:`2\pi` exactly (by the
        sine and cosine, as for any angle): beyond about 1e16 rad the angle of the input is
        not known to within :math:`2\pi`, and the result is the rotation by the float64
        number :math:`|\mathbf r|` rounded, exactly. A norm above the largest float
        (components near 1.7e308) is taken as :math:`2\,|\mathbf r/2|`.
    out : ndarray, shape (..., 3, 3), optional
        Preallocated float64 array of exactly the result's shape to write into (it is
        returned); a wrong shape or dtype raises ValueError.

    Returns
    -------
    ndarray, shape (..., 3, 3)
        :math:`R_{ba}`.

    Raises
    ------
    ValueError
        If ``r`` is not of shape (..., 3) or holds NaN or infinite values.

    See Also
    --------
    rotation_matrix_from_axis_angle : the same from a separate axis and angle.
    axis_angle_from_dcm : the inverse problem (pass ``R.T``; ``axis * angle`` is ``r``).

    Examples
    --------
    >>> R = rotation_matrix_from_rotvec([0.0, 0.0, np.pi / 2])
    >>> R.round(12) + 0.0
    array([[ 0., -1.,  0.],
           [ 1.,  0.,  0.],
           [ 0.,  0.,  1.]])
    >>> rotation_matrix_from_rotvec([0.0, 0.0, 0.0])
    array([[1., 0., 0.],
           [0., 1., 0.],
           [0., 0., 1.]])
    """
    func = "rotation_matrix_from_rotvec"
    r = as_array(r, "r", func, (3,), finite=False)   # the guarded kernel checks NaN and inf
    shape = r.shape[:-1]
    out = _runner.check_out(out, shape + (3, 3), func)
    # One pass: norm, guard and closed form in one kernel. It refuses a batch only if some
    # |r|^2 exceeds SQUARES_MAX (it would overflow); then the angle comes from an
    # overflow-free norm and the axis/angle kernel does the work.
    return _runner.one_pass(func, _gen.rotation_matrix_from_rotvec, {"r": r}, out,
                            _matrix_of_rotvec_carefully)


def _matrix_of_rotvec_carefully(r, out):
    """The careful path of :func:`rotation_matrix_from_rotvec` on one chunk."""
    angle = norm_rows(r)
    huge = np.flatnonzero(np.isinf(angle))
    if huge.size:
        # |r| overflows: the angle 2 h with h = |r / 2| (a float), taken mod 2 pi through
        # the exactly reduced sine and cosine of h.
        h = norm_rows(r[huge] * 0.5)
        angle[huge] = 2.0 * np.arctan2(np.sin(h), np.cos(h))
    axis, _ = unit_axes(r, angle)  # r = 0 only at angle 0: [1, 0, 0] there
    _runner.call(_gen.rotation_matrix_from_axis_angle, axis, angle, out)
    return None


@own_errstate
def dcm_from_axis_angle(axis, angle, *, out=None):
    r"""Passive direction cosine matrix :math:`C_{ba}` of an Euler axis and angle.

    .. math::

        C_{ba} = R_{ba}^\mathsf{T}
        = \cos\Phi\, E_3 + (1 - \cos\Phi)\, e e^\mathsf{T} - \sin\Phi\, e^\times,
        \qquad u_b = C_{ba}\, u_a

    Notes eq. (2.34)–(2.35). Frame :math:`S_b` is frame :math:`S_a` turned (actively) by
    :math:`\Phi` about :math:`e`, whose components are given in :math:`S_a` (and are the same in
    :math:`S_b`). The matrix is *passive*: it maps the components of a fixed vector in frame a
    to its components in frame b.

    Parameters
    ----------
    axis : array-like, shape (..., 3)
        Euler axis :math:`e`. It need not be a unit vector: it is normalised first. A zero axis
        is allowed only with a zero angle, and then gives the identity.
    angle : array-like, shape (...)
        Euler angle :math:`\Phi` in radians, any real value.
    out : ndarray, shape (..., 3, 3), optional
        Preallocated float64 array of exactly the result's shape to write into (it is
        returned); a wrong shape or dtype raises ValueError.

    Returns
    -------
    ndarray, shape (..., 3, 3)
        :math:`C_{ba}`, where ``...`` is the broadcast of the batch shapes of ``axis`` and
        ``angle``.

    Raises
    ------
    ValueError
        If ``axis`` is not of shape (..., 3), the batch shapes do not broadcast, a value is
        NaN or infinite, or an axis is zero while its angle is not.

    See Also
    --------
    rotation_matrix_from_axis_angle : the active rotation matrix, its transpose.
    axis_angle_from_dcm : the inverse problem.

    Examples
    --------
    >>> C = dcm_from_axis_angle([0.0, 0.0, 1.0], np.pi / 2)
    >>> C.round(12) + 0.0
    array([[ 0.,  1.,  0.],
           [-1.,  0.,  0.],
           [ 0.,  0.,  1.]])

    The x axis of frame a, seen from frame b (turned by 90 degrees about z), is minus its y axis:

    >>> (C @ [1.0, 0.0, 0.0]).round(12) + 0.0
    array([ 0., -1.,  0.])
    >>> dcm_from_axis_angle([0.0, 0.0, 0.0], 0.3)
    Traceback (most recent call last):
    ...
    ValueError: dcm_from_axis_angle: argument 'axis' has 1 item(s) with zero norm
        and a non-zero angle
    """
    return _matrix_of_axis_angle(_gen.dcm_from_axis_angle, axis, angle, out,
                                 "dcm_from_axis_angle")


@own_errstate
def axis_angle_from_dcm(C, *, out=None, assume_valid=False):
    r"""Euler axis and angle of a direction cosine matrix :math:`C_{ba}`, the inverse problem.

    The derived quantities (notes eq. (2.36)–(2.38))

    .. math::

        \cos\Phi = \tfrac12(\operatorname{tr} C - 1), \qquad
        \sin\Phi\, e = \tfrac12 \begin{bmatrix} C_{23} - C_{32} \\ C_{31} - C_{13} \\
        C_{12} - C_{21} \end{bmatrix}, \qquad
        \tfrac12 (C + C^\mathsf{T}) - \cos\Phi\, E_3 = (1 - \cos\Phi)\, e e^\mathsf{T}

    are combined so that the result is accurate for every angle: the angle is
    :math:`\Phi = \operatorname{atan2}(|\sin\Phi\, e|, \cos\Phi)` (``arccos`` of the trace
    loses half the digits near 0 and near :math:`\pi`); for :math:`\Phi \le \pi/2` the axis is
    :math:`\sin\Phi\, e` normalised; for :math:`\Phi > \pi/2` it is the column of
    :math:`(1 - \cos\Phi)\, e e^\mathsf{T}` with the largest diagonal entry, normalised, with
    its sign chosen to agree with :math:`\sin\Phi\, e`. The rotation vector
    ``axis * angle`` is then accurate to a few units of rounding for every angle.

    Parameters
    ----------
    C : array-like, shape (..., 3, 3)
        Direction cosine matrices (passive, :math:`u_b = C_{ba} u_a`): rotation matrices, or
        approximations of them with positive determinant. Policy, as for
        :func:`rigidmotion.euler_parameters.quat_from_dcm` (and scipy's
        ``Rotation.from_matrix``): a matrix whose determinant is not positive (a reflection,
        a singular matrix, or one whose determinant is below about 1e-308 times the cube of
        its largest entry) raises ValueError. Any other matrix :math:`M` is taken as an
        approximation of a rotation: if :math:`|\det M - 1| > 2^{-20}`
        (``rigidmotion.dcm.DET_WINDOW``) it is first divided by :math:`(\det M)^{1/3}`
        (without overflow or underflow, after scaling by a power of two of its largest entry),
        so that a positive multiple :math:`sR` of a rotation gives the axis and angle of
        :math:`R`, for any :math:`s` from subnormal to 1e308. For :math:`M = R + E` near a
        rotation the result is that of a nearby rotation: the rotation vector
        ``axis * angle`` differs from that of :math:`R` by a few times
        :math:`\max_{ij}|E_{ij}|`.
    out : tuple of two ndarrays, shapes (..., 3) and (...), optional
        Preallocated float64 arrays for the axes and the angles, of exactly the
        results' shapes, to write into (they are returned); a wrong shape or
        dtype raises ValueError.
    assume_valid : bool, default False
        Skip the determinant check (scipy's keyword), which costs one pass over the
        matrices: they are assumed to be rotations. A matrix with positive determinant far
        from 1 is then not rescaled, and the result for a non-rotation is a finite unit axis
        and an angle in :math:`[0, \pi]` without meaning (a matrix whose entries are so large
        that the formulas overflow is still rescaled, without the check).

    Returns
    -------
    axis : ndarray, shape (..., 3)
        Unit Euler axis :math:`e`, components in frame a. Where the angle is exactly 0 the
        axis is undetermined (notes: :math:`\operatorname{tr} C = 3`) and ``[1, 0, 0]`` is
        returned. At :math:`\Phi = \pi` the axes :math:`e` and :math:`-e` give the same matrix
        (notes eq. (2.38)) and either may be returned.
    angle : ndarray, shape (...)
        Euler angle :math:`\Phi` in :math:`[0, \pi]`, radians.

    Raises
    ------
    ValueError
        If ``C`` is not of shape (..., 3, 3), holds NaN or infinite values, or (unless
        ``assume_valid``) has an item whose determinant is not positive.
    TypeError
        If ``C`` does not hold real numbers or ``assume_valid`` is not a bool.

    See Also
    --------
    dcm_from_axis_angle : the forward map; ``dcm_from_axis_angle(*axis_angle_from_dcm(C))``
        returns ``C`` for a rotation matrix ``C``.
    rotation_matrix_from_axis_angle : the active rotation matrix; pass ``R.T`` here for the
        axis and angle of an active ``R``.

    Examples
    --------
    >>> axis, angle = axis_angle_from_dcm(dcm_from_axis_angle([0.0, 0.0, 2.0], 0.5))
    >>> axis, round(float(angle), 12)
    (array([0., 0., 1.]), 0.5)
    >>> axis_angle_from_dcm(np.eye(3))
    (array([1., 0., 0.]), array(0.))
    >>> axis_angle_from_dcm(1e308 * np.eye(3))
    (array([1., 0., 0.]), array(0.))
    """
    func = "axis_angle_from_dcm"
    if not isinstance(assume_valid, (bool, np.bool_)):
        raise TypeError(f"{func}: argument 'assume_valid' must be a bool, got "
                        f"{type(assume_valid).__name__}")
    C = as_array(C, "C", func, (3, 3))
    shape = C.shape[:-2]
    if out is None:
        out_axis, out_angle = np.empty(shape + (3,)), np.empty(shape)
    else:
        if not (isinstance(out, tuple) and len(out) == 2):
            raise ValueError(f"{func}: argument 'out' must be a tuple of two arrays (axis, angle)")
        out_axis = _runner.check_out(out[0], shape + (3,), func, "out[0]")
        out_angle = _runner.check_out(out[1], shape, func, "out[1]")
        (C,) = _runner.apart((out_axis, out_angle), C)

    def careful(C, axis, angle):
        if not assume_valid:
            C, bad = _normalised_for_conversion(C, True)
            if bad:
                return {_not_a_rotation("C"): bad}
        with np.errstate(over="ignore", invalid="ignore"):   # huge entries: redone below
            _axis_angle_chunk(C, axis, angle)
        if assume_valid and not (np.isfinite(angle).all() and np.isfinite(axis).all()):
            _axis_angle_chunk(_normalised_for_conversion(C, False)[0], axis, angle)
        return None

    return _runner.chunked(func, {"C": (C, 2)}, ((out_axis, 1), (out_angle, 0)), careful)


def _axis_angle_chunk(C, axis, angle):
    """Axes (n, 3) and angles (n,) of one chunk of matrices ``C`` (n, 3, 3)."""
    n = C.shape[0]
    w = np.empty((n, 3))             # sin(Phi) e                     (2.37)
    c = np.empty(n)                  # cos(Phi)                       (2.36)
    B = np.empty((n, 3, 3))          # (1 - cos(Phi)) e e^T           (2.38) at Phi = pi
    _runner.call(_gen.axis_angle_terms, C, w, c, B)

    s = norm_rows(w)                     # sin(Phi) >= 0, since Phi is taken in [0, pi]
    # The angle from both its sine and its cosine. arccos(c) alone is ill-conditioned at
    # c = +-1: d(arccos c)/dc = -1/sin(Phi), so a rounding error of 1e-16 in c becomes an
    # error of ~1e-8 in Phi near 0 and pi (cos(1e-8) rounds to exactly 1.0). atan2 uses the
    # better-conditioned of the two at every angle.
    np.arctan2(s, c, out=angle)

    # Candidate 1, w / |w|, for cos Phi >= 0. The entries of C carry absolute rounding errors
    # of ~1e-16, hence so does w, and the direction w / |w| has an error of ~1e-16 / sin(Phi):
    # fine away from pi (near 0 the error grows too, but the rotation vector axis * angle keeps
    # an absolute error of ~1e-16 * Phi / sin(Phi)), useless near pi where sin(Phi) -> 0.
    # Phi = 0 exactly (s = 0, cos Phi >= 0): C = E_3 and every axis is right (notes: tr C = 3),
    # take [1, 0, 0].
    np.divide(w, s[..., None], out=axis, where=(s != 0.0)[..., None])
    axis[s == 0.0] = X_AXIS

    # Candidate 2, for cos Phi < 0 only (evaluated on those items alone), from
    # B = (1 - cos Phi) e e^T: its column k is (1 - cos Phi) e_k e. Take the column of the
    # largest diagonal entry (1 - cos Phi) e_k^2, which is at least a third of
    # trace B = 1 - cos Phi, so the column has norm >= (1 - cos Phi) / sqrt(3) and its direction
    # carries an error of only ~1e-16 whenever cos Phi < 0. B fixes e only up to sign; take the
    # sign of w, which is still reliable there (it fails only within ~1e-16 of pi, where e and
    # -e describe the same rotation, notes eq. (2.38)).
    # The switch at cos Phi = 0 (Phi = pi/2) is where both candidates are equally good
    # (errors ~1e-16 each); any fixed threshold closer to pi would leave an error of
    # ~1e-16 / sin(threshold) just below it. For cos Phi < 0, trace B = 1 - cos Phi > 1 for
    # every 3x3 input, so the column of candidate 2 is never zero there.
    items = np.flatnonzero(c < 0.0)
    if items.size:
        Bi, wi = B[items], w[items]
        k = np.argmax(np.diagonal(Bi, axis1=-2, axis2=-1), axis=-1)
        col = np.take_along_axis(Bi, k[:, None, None], axis=-1)[..., 0]
        from_b = col / norm_rows(col)[..., None]
        from_b[np.einsum("...i,...i->...", from_b, wi) < 0.0] *= -1.0
        axis[items] = from_b
