"""rigidmotion: rotations and rigid-body motion for visual SLAM.

Every function is derived in a chapter of the book (the notebooks in ``book/``), generated
from the sympy derivation into plain numpy code, and batched over leading dimensions.

Conventions (those of the notes)
--------------------------------
* Quaternions are Hamilton quaternions stored scalar first, ``[w, x, y, z]``.
* ``C_ba`` is a *passive* direction cosine matrix: it maps the components of a fixed vector
  in frame a to its components in frame b, ``u_b = C_ba u_a`` (notes eq. 2.13).
* ``R_ba`` is an *active* vector rotation within one frame, ``b = R_ba a`` (notes eq. 2.31),
  and ``R_ba = C_ba^T`` for the same axis and angle (notes eq. 2.34).

``import rigidmotion`` imports numpy only; sympy is needed only to rerun the derivations
(:mod:`rigidmotion.codegen`).
"""

from rigidmotion.axis_angle import (
    axis_angle_from_dcm,
    dcm_from_axis_angle,
    rotation_matrix_from_axis_angle,
)
from rigidmotion.dcm import dcm_constraints, is_rotation_matrix
from rigidmotion.quaternion import (
    quat_conj,
    quat_inv,
    quat_left,
    quat_mul,
    quat_norm,
    quat_right,
)
from rigidmotion.vectors import skew, vee

__version__ = "0.1.0"

__all__ = [
    "axis_angle_from_dcm",
    "dcm_constraints",
    "dcm_from_axis_angle",
    "is_rotation_matrix",
    "quat_conj",
    "quat_inv",
    "quat_left",
    "quat_mul",
    "quat_norm",
    "quat_right",
    "rotation_matrix_from_axis_angle",
    "skew",
    "vee",
]
