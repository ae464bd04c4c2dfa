"""Rotation and pose from matched points: absolute orientation (book chapter "Rotation and
pose from matched points").

Derived in ``book/absolute_orientation.ipynb``, the book's own chapter beyond the notes:
Horn's closed form with unit quaternions, built from the product matrices of notes
eq. (2.59)–(2.60), and its equivalence with the SVD form of Kabsch and Umeyama.
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np

from rigidmotion import _runner
from rigidmotion._generated import registration as _gen
from rigidmotion._validate import as_array, batch_shape, own_errstate
from rigidmotion.euler_parameters import rotation_matrix_from_quat
from rigidmotion.numerics import exponent_of_largest

__all__ = ["GAP_RTOL", "Registration", "absolute_orientation"]

#: The rotation is refused as undetermined where the gap between the two largest eigenvalues
#: of Horn's matrix N is at most ``GAP_RTOL * sqrt(sigma_a * sigma_b)`` (book:
#: ao-gap-threshold). ``sqrt(sigma_a sigma_b)`` bounds every eigenvalue of N (Cauchy-Schwarz:
#: ``|tr(R M)| <= sum w |a'| |b'|``), so it is the scale of N, and the rounding errors of M,
#: of N and of the symmetric eigensolver move each eigenvalue by a few ``eps`` times it. The
#: computed eigenvector then errs by about ``eps * scale / gap`` (Davis-Kahan); the threshold
#: refuses exactly where that error bound exceeds ``sqrt(eps)`` = 2**-26, i.e. where fewer than
#: half of the digits of the rotation would be determined by the data. Exactly degenerate
#: inputs (collinear or coincident points, fewer than three points) give computed gaps of a
#: few ``eps`` times the scale, ten million times below it; the chapter checks both sides.
GAP_RTOL = 2.0**-26

#: Binary exponents of the largest magnitudes (points, weights) within which a batch is solved
#: without scaling. The largest products are the cubes of the bound B of the eigenvalues in
#: the adjugate, B <= n w |a| |b| <= n 2^(3 MODERATE): their cubes, and those of the smallest
#: spread of a cloud (about eps 2^-MODERATE), stay far inside the float64 range (2^+-1022).
MODERATE = 64


class Registration(NamedTuple):
    """The result of :func:`absolute_orientation`: ``R``, ``t``, ``s`` and ``residual``.

    The first three fields unpack by index like a tuple ``(R, t, s)``: ``R, t, s, _ =
    absolute_orientation(a, b)``, or ``result[:3]``.
    """

    R: np.ndarray
    t: np.ndarray
    s: np.ndarray
    residual: np.ndarray


_F = "absolute_orientation"


def _points(value, name):
    arr = as_array(value, name, _F, (3,))
    if arr.ndim < 2:
        raise ValueError(f"{_F}: argument '{name}' must have shape (..., n, 3), got shape "
                         f"{arr.shape}")
    return arr


def _raise(count, what):
    if count:
        raise ValueError(f"{_F}: " + what.format(count=int(count)))


@own_errstate
def absolute_orientation(a, b, weights=None, with_scale=False):
    r"""Rotation, translation and scale that best map the points ``a`` onto ``b``
    (book: ao-cost, ao-translation, ao-horn-blocks, ao-rayleigh, ao-scale, ao-charpoly,
    ao-adjugate, ao-gap-threshold).

    The absolute-orientation problem (Horn's closed form with unit quaternions): find the
    active rotation :math:`R`, the translation :math:`t` and (optionally) the scale
    :math:`s > 0` that minimise

    .. math::

        \sum_i w_i \,\lVert b_i - (s R a_i + t) \rVert^2 .

    With the weighted centroids :math:`\bar a, \bar b`, the centred points
    :math:`a_i' = a_i - \bar a`, :math:`b_i' = b_i - \bar b` and the cross-covariance matrix
    :math:`M = \sum_i w_i a_i' b_i'^\mathsf{T}`, the rotation is that of the unit
    quaternion :math:`q` of the largest eigenvalue :math:`\lambda` of Horn's symmetric
    :math:`4\times4` matrix :math:`N(M) = \sum_i w_i L(b_i')^\mathsf{T} R(a_i')`, the product
    matrices of notes eq. (2.59)–(2.60); then

    .. math::

        s = \frac{\lambda}{\sum_i w_i \lVert a_i' \rVert^2}, \qquad
        t = \bar b - s R \bar a .

    The result equals the SVD form of Kabsch and Umeyama, :math:`R = U \operatorname{diag}(1,
    1, \det U V^\mathsf{T}) V^\mathsf{T}` for :math:`M^\mathsf{T} = U D V^\mathsf{T}`: always
    a rotation (determinant +1), never a reflection, even where a reflection would fit better.

    Parameters
    ----------
    a : array-like, shape (..., n, 3)
        The points :math:`a_i` of each problem (one problem per batch index).
    b : array-like, shape (..., n, 3)
        The matched points :math:`b_i`, the same number ``n`` per problem.
    weights : array-like, shape (..., n), optional
        Weights :math:`w_i \ge 0` of the pairs (all 1 if not given); broadcast over the
        problems like the batch dimensions of ``a`` and ``b``. Only their ratios matter for
        ``R``, ``t`` and ``s``.
    with_scale : bool, optional
        Also estimate the scale ``s`` (a similarity transform, Umeyama). If False (default),
        ``s`` is 1.

    Returns
    -------
    Registration
        A named tuple whose first three fields unpack by index like ``(R, t, s)``:

        R : ndarray, shape (..., 3, 3)
            The active rotation matrix (it acts on the points ``a``).
        t : ndarray, shape (...) + (3,)
            The translation.
        s : ndarray, shape (...)
            The scale (1.0 where ``with_scale`` is False); a numpy float for one problem.
        residual : ndarray, shape (...)
            The minimised cost :math:`\sum_i w_i \lVert b_i - (s R a_i + t)\rVert^2`,
            evaluated at the solution from the centred points.

    Raises
    ------
    ValueError
        If ``a`` or ``b`` is not of shape (..., n, 3) with the same ``n >= 1``, ``weights``
        not of shape (..., n), the batch shapes do not broadcast, a value is NaN or
        infinite, a weight is negative, the weights of a problem sum to zero, or the
        rotation of a problem is not determined by its points: the largest eigenvalue of
        :math:`N` is double (to within ``GAP_RTOL``) when the points with positive weight
        are coincident, collinear (every rotation about the line then fits equally well: a
        one-parameter family of solutions, which is refused rather than one of it picked),
        fewer than three, or when all the ``b`` are equal. The message counts the problems
        concerned. Also if ``t``, ``s`` or the residual exceeds the float64 range.

    Notes
    -----
    There is no ``out=``: the four results are new arrays (the work per problem, a weighted
    sum over its points and a 4x4 eigenproblem, dwarfs their allocation). The largest
    eigenvalue comes from Newton's method on the characteristic polynomial of :math:`N`, the
    eigenvector from a column of the adjugate of :math:`N - \lambda_1 E_4`; a problem whose
    eigenvalue gap this does not certify to be at least 1/64 of the bound of the eigenvalues
    goes to ``numpy.linalg.eigh`` (batched), which also decides the refusal by
    :data:`GAP_RTOL`. Such a problem's ``R`` may differ between machines by the rounding of
    LAPACK.

    See Also
    --------
    rotation_matrix_from_quat : the rotation matrix of the eigenvector.
    quat_left, quat_right : the product matrices that :math:`N` is built from.

    Examples
    --------
    >>> a = np.array([[0.0, 0, 0], [1, 0, 0], [0, 2, 0], [0, 0, 3]])
    >>> R_true = np.array([[0.0, -1, 0], [1, 0, 0], [0, 0, 1]])   # a quarter turn about z
    >>> b = 2.0 * a @ R_true.T + [1.0, 2.0, 3.0]
    >>> R, t, s, residual = absolute_orientation(a, b, with_scale=True)
    >>> R.round(12) + 0.0
    array([[ 0., -1.,  0.],
           [ 1.,  0.,  0.],
           [ 0.,  0.,  1.]])
    >>> t.round(12) + 0.0, float(s.round(12)), bool(residual < 1e-24)
    (array([1., 2., 3.]), 2.0, True)
    >>> absolute_orientation(a[:2], b[:2])  # two points: any turn about their line fits
    Traceback (most recent call last):
    ...
    ValueError: absolute_orientation: the rotation of 1 problem(s) is not determined by the
    points: fewer than three non-collinear points a (or b) with positive weight (the two
    largest eigenvalues of Horn's matrix N agree to within GAP_RTOL)
    """
    a = _points(a, "a")
    b = _points(b, "b")
    n = a.shape[-2]
    if b.shape[-2] != n:
        raise ValueError(f"{_F}: arguments 'a' and 'b' must hold the same number of points, "
                         f"got {n} and {b.shape[-2]}")
    if n == 0:
        raise ValueError(f"{_F}: argument 'a' holds no points (shape (..., 0, 3))")
    if weights is None:
        w = np.ones((n,))
    else:
        w = as_array(weights, "weights", _F, ())
        if w.ndim < 1 or w.shape[-1] != n:
            raise ValueError(f"{_F}: argument 'weights' must have shape (..., {n}) for {n} "
                             f"points, got shape {w.shape}")
    batch = batch_shape(_F, a=(a, 2), b=(b, 2), weights=(w, 1))
    count = int(np.prod(batch, dtype=np.int64))
    a = np.broadcast_to(a, batch + (n, 3)).reshape(count, n, 3)
    b = np.broadcast_to(b, batch + (n, 3)).reshape(count, n, 3)
    w = np.broadcast_to(w, batch + (n,)).reshape(count, n)
    _raise(np.count_nonzero((w < 0).any(axis=-1)),
           "argument 'weights' has negative values in {count} problem(s) (weights must be >= 0)")
    _raise(np.count_nonzero(~(w > 0).any(axis=-1)),
           "argument 'weights' sums to zero in {count} problem(s) (no pair has a positive "
           "weight)")
    if count == 0:      # an empty batch: empty results of the right shapes
        R, t, s, residual = np.empty((0, 3, 3)), np.empty((0, 3)), np.empty(0), np.empty(0)
    else:
        R, t, s, residual = _solve(a, b, w, bool(with_scale))
    one = s.reshape(batch)
    return Registration(R.reshape(batch + (3, 3)), t.reshape(batch + (3,)), one[()],
                        residual.reshape(batch)[()])


def _solve(a, b, w, with_scale):
    """The problems (p, n, 3), (p, n, 3), (p, n) with valid weights: R, t, s, residual."""
    # Each problem's a, b and weights are scaled by powers of two (exact) so that their
    # largest magnitude among the pairs with positive weight lies in [0.5, 1): no square or
    # product below can over- or underflow. R does not change; t, s and the residual are
    # scaled back at the end, and an infinity there is a true overflow. Where every problem's
    # magnitudes lie within 2^+-MODERATE, no product can leave the float64 range either, and
    # the scaling is skipped (the exponents are then 0).
    if (w > 0).all():
        e_a = exponent_of_largest(a, axes=(-2, -1))
        e_b = exponent_of_largest(b, axes=(-2, -1))
    else:
        used = (w > 0)[..., None]
        e_a = exponent_of_largest(np.where(used, a, 0.0), axes=(-2, -1))
        e_b = exponent_of_largest(np.where(used, b, 0.0), axes=(-2, -1))
    e_w = exponent_of_largest(w)
    if all(np.abs(e).max() <= MODERATE for e in (e_a, e_b, e_w)):
        e_a = e_b = e_w = np.zeros(a.shape[0], dtype=int)
    else:
        a = np.ldexp(a, -e_a[:, None, None])
        b = np.ldexp(b, -e_b[:, None, None])
        w = np.ldexp(w, -e_w[:, None])
    total = w.sum(axis=-1)
    wc = w[..., None]
    a_bar = np.einsum("pn,pni->pi", w, a) / total[:, None]      # (book: ao-translation)
    b_bar = np.einsum("pn,pni->pi", w, b) / total[:, None]
    a_c = a - a_bar[:, None, :]
    b_c = b - b_bar[:, None, :]
    wa = wc * a_c
    M = np.matmul(np.swapaxes(wa, -1, -2), b_c)             # (book: ao-cross-covariance)
    sigma_a = np.einsum("pni,pni->p", wa, a_c)
    sigma_b = np.einsum("pn,pni,pni->p", w, b_c, b_c)
    q = _top_eigenvector(M, np.sqrt(sigma_a * sigma_b))
    R = rotation_matrix_from_quat(q)
    lam = np.einsum("pij,pji->p", R, M)                    # tr(R M) = lambda_1 (ao-rayleigh)
    Ra_c = np.matmul(a_c, np.swapaxes(R, -1, -2))            # R a_i' for every point
    Ra_bar = np.einsum("pij,pj->pi", R, a_bar)
    with np.errstate(over="ignore", under="ignore"):
        if with_scale:
            s_scaled = lam / sigma_a                           # (book: ao-scale)
            s = np.ldexp(s_scaled, e_b - e_a)
            t = np.ldexp(b_bar - s_scaled[:, None] * Ra_bar, e_b[:, None])
            d = b_c - s_scaled[:, None, None] * Ra_c
            e_r = 2 * e_b
        else:
            s = np.ones(lam.shape)
            e = np.maximum(e_a, e_b)
            t = np.ldexp(np.ldexp(b_bar, (e_b - e)[:, None]) - np.ldexp(Ra_bar, (e_a - e)[:, None]),
                         e[:, None])
            d = (np.ldexp(b_c, (e_b - e)[:, None, None])
                 - np.ldexp(Ra_c, (e_a - e)[:, None, None]))
            e_r = 2 * e
        residual = np.ldexp(np.einsum("pn,pni,pni->p", w, d, d), e_r + e_w)
    _raise(np.count_nonzero(~np.isfinite(s)),
           "the scale s of {count} problem(s) exceeds the float64 range (about 1.8e308)")
    _raise(np.count_nonzero(~np.isfinite(t).all(axis=-1)),
           "the translation t of {count} problem(s) exceeds the float64 range (about 1.8e308)")
    _raise(np.count_nonzero(~np.isfinite(residual)),
           "the residual of {count} problem(s) exceeds the float64 range (about 1.8e308)")
    return R, t, s, residual


#: Newton steps on the characteristic polynomial at most; a problem still moving after them
#: (a nearly double root converges only linearly) goes to the eigensolver.
NEWTON_STEPS_MAX = 60
#: The adjugate route is taken where (book: ao-adjugate) certifies a gap of at least B / 64:
#: p'(lambda_1) >= B^3 / 16. Its eigenvector then errs by at most about 64^2 rounding errors
#: (the square: lambda_1 from the polynomial errs by eps B^2 / gap, and the column by that
#: error over the gap); in practice by a few.
CERTIFIED_GAP = 1.0 / 64.0


def _top_eigenvector(M, scale):
    """The unit eigenvector of the largest eigenvalue of N(M), per problem (p, 3, 3) -> (p, 4);
    raises for a problem whose largest eigenvalue is double to within GAP_RTOL * scale.

    Newton's method on (book: ao-charpoly) from the bound B >= lambda_1, then the column of the
    adjugate (book: ao-adjugate); the eigensolver numpy.linalg.eigh for the problems where
    the adjugate's trace does not certify the gap, and it decides the refusal
    (book: ao-gap-threshold).
    """
    count = M.shape[0]
    c2, c1, c0 = _runner.call(_gen.horn_quartic, M, np.empty(count), np.empty(count),
                              np.empty(count))
    tiny = 4.0 * np.finfo(float).eps
    with np.errstate(all="ignore"):
        # |N|_F = 2 |M|_F and -c2 = 2 |M|_F^2; a NaN bound leaves the problem uncertified
        bound = np.minimum(scale, 2.0 * np.sqrt(-0.5 * c2))
        lam = bound.copy()
        active = np.flatnonzero(bound > 0)
        for _ in range(NEWTON_STEPS_MAX):
            x, a2, a1, a0 = lam[active], c2[active], c1[active], c0[active]
            xx = x * x
            step = (((xx + a2) * x + a1) * x + a0) / ((4.0 * xx + 2.0 * a2) * x + a1)
            lam[active] = x - step
            active = active[step > tiny * bound[active]]    # NaN steps stop, and fail below
            if not active.size:
                break
        A = _runner.call(_gen.horn_adjugate, M, lam, np.empty((count, 4, 4)))
        diagonal = -np.einsum("pii->pi", A)                  # -p'(lambda_1) q_i^2 <= 0 ...
        p_prime = diagonal.sum(axis=-1)                      # ... so these are >= 0
        column = np.argmax(diagonal, axis=-1)
        q = np.take_along_axis(A, column[:, None, None], axis=2)[:, :, 0]
        certified = ((p_prime >= CERTIFIED_GAP * 0.25 * bound**3)
                     & (CERTIFIED_GAP * bound > GAP_RTOL * scale) & np.isfinite(p_prime))
    certified[active] = False                               # Newton did not settle
    rest = np.flatnonzero(~certified)
    if rest.size:
        N = _runner.call(_gen.horn_matrix, M[rest], np.empty((rest.size, 4, 4)))
        values, vectors = np.linalg.eigh(N)                  # ascending eigenvalues
        # (book: ao-gap-threshold): a double largest eigenvalue leaves R undetermined.
        _raise(np.count_nonzero(values[:, 3] - values[:, 2] <= GAP_RTOL * scale[rest]),
               "the rotation of {count} problem(s) is not determined by the points: fewer "
               "than three non-collinear points a (or b) with positive weight (the two "
               "largest eigenvalues of Horn's matrix N agree to within GAP_RTOL)")
        q[rest] = vectors[:, :, 3]
    return q
