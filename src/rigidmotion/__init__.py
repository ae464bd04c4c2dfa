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
    rotation_matrix_from_rotvec,
)
from rigidmotion.dcm import dcm_constraints, is_rotation_matrix
from rigidmotion.euler import (
    GimbalLockWarning,  # noqa: F401  (a class, importable here; __all__ lists functions)
    dcm_from_euler,
    dcm_x,
    dcm_y,
    dcm_z,
    euler_from_dcm,
)
from rigidmotion.euler_parameters import (
    dcm_from_quat,
    quat_from_dcm,
    quat_from_rotation_matrix,
    rotation_matrix_from_quat,
    rotvec_from_rotation_matrix,
)
from rigidmotion.planar_slam import (
    planar_motion,
    planar_motion_jacobians,
    range_bearing,
    range_bearing_jacobians,
)
from rigidmotion.quaternion import (
    quat_conj,
    quat_inv,
    quat_left,
    quat_mul,
    quat_norm,
    quat_right,
)
from rigidmotion.quaternion_lie import quat_exp, quat_integrate, quat_log, quat_slerp
from rigidmotion.quaternion_rotation import (
    axis_angle_from_quat,
    quat_from_axis_angle,
    quat_rotate,
)
from rigidmotion.registration import absolute_orientation
from rigidmotion.se3 import (
    se3_adjoint,
    se3_exp,
    se3_hat,
    se3_left_jacobian,
    se3_log,
    se3_right_jacobian,
    se3_vee,
)
from rigidmotion.so3 import (
    so3_left_jacobian,
    so3_left_jacobian_inv,
    so3_right_jacobian,
    so3_right_jacobian_inv,
)
from rigidmotion.transforms import transform, transform_inv, transform_point
from rigidmotion.vectors import skew, vee

__version__ = "0.1.0"

__all__ = [
    "absolute_orientation",
    "axis_angle_from_dcm",
    "axis_angle_from_quat",
    "dcm_constraints",
    "dcm_from_axis_angle",
    "dcm_from_euler",
    "dcm_from_quat",
    "dcm_x",
    "dcm_y",
    "dcm_z",
    "euler_from_dcm",
    "is_rotation_matrix",
    "planar_motion",
    "planar_motion_jacobians",
    "quat_conj",
    "quat_exp",
    "quat_from_axis_angle",
    "quat_from_dcm",
    "quat_from_rotation_matrix",
    "quat_integrate",
    "quat_inv",
    "quat_left",
    "quat_log",
    "quat_mul",
    "quat_norm",
    "quat_right",
    "quat_rotate",
    "quat_slerp",
    "range_bearing",
    "range_bearing_jacobians",
    "rotation_matrix_from_axis_angle",
    "rotation_matrix_from_quat",
    "rotation_matrix_from_rotvec",
    "rotvec_from_rotation_matrix",
    "se3_adjoint",
    "se3_exp",
    "se3_hat",
    "se3_left_jacobian",
    "se3_log",
    "se3_right_jacobian",
    "se3_vee",
    "skew",
    "so3_left_jacobian",
    "so3_left_jacobian_inv",
    "so3_right_jacobian",
    "so3_right_jacobian_inv",
    "transform",
    "transform_inv",
    "transform_point",
    "vee",
]
