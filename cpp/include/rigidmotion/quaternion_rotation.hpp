// Generated from book/quaternion_rotation.ipynb by rigidmotion.codegen — do not edit.
// Regenerate with `make export` after changing the notebook.
//
// Rotation by quaternions (notes §2.5.3).
//
// The kernels of rigidmotion._generated.quaternion_rotation, derived in
// book/quaternion_rotation.ipynb, printed from the same common-subexpression-eliminated scalar
// expressions, as function templates on the scalar type in the namespace rigidmotion::generated. A
// vector item is an Eigen::Matrix<Scalar, n, 1> (a quaternion [w, x, y, z], scalar first), a matrix
// item an Eigen::Matrix<Scalar, n, m>; outputs are written through the references out_<name>, and
// may be the same objects as inputs. A guarded kernel returns true when every output is written,
// and false, writing nothing, when its guard refuses the item (non-finite input, or outside the
// range where the closed form is valid); its bounds are those of rigidmotion.numerics, for double.
#ifndef RIGIDMOTION_QUATERNION_ROTATION_HPP
#define RIGIDMOTION_QUATERNION_ROTATION_HPP

#include <cmath>
#include <limits>

#include <Eigen/Core>

namespace rigidmotion::generated {

// Unit quaternion [cos(angle/2), sin(angle/2) axis] of a rotation about a unit axis. Notes eq.
// (2.78).
//
// axis : Eigen::Matrix<Scalar, 3, 1>
// angle : Scalar
// out_q : Eigen::Matrix<Scalar, 4, 1>
template <typename Scalar>
void quat_from_axis_angle(const Eigen::Matrix<Scalar, 3, 1>& axis, const Scalar angle,
    Eigen::Matrix<Scalar, 4, 1>& out_q) noexcept {
  // inputs
  const Scalar axis_0 = axis(0);
  const Scalar axis_1 = axis(1);
  const Scalar axis_2 = axis(2);
  // common subexpressions
  const Scalar x0 = (Scalar(1)/Scalar(2))*angle;
  const Scalar x1 = std::sin(x0);
  // outputs
  out_q(0) = std::cos(x0);
  out_q(1) = axis_0*x1;
  out_q(2) = axis_1*x1;
  out_q(3) = axis_2*x1;
}

// Axis q_v/|q_v| and angle 2 atan2(|q_v|, q_0) of a quaternion with q_0 >= 0. Notes eq.
// (2.81)-(2.82).
//
// q : Eigen::Matrix<Scalar, 4, 1>
// out_axis : Eigen::Matrix<Scalar, 3, 1>
// out_angle : Scalar
template <typename Scalar>
void axis_angle_from_quat(const Eigen::Matrix<Scalar, 4, 1>& q,
    Eigen::Matrix<Scalar, 3, 1>& out_axis, Scalar& out_angle) noexcept {
  // inputs
  const Scalar q_0 = q(0);
  const Scalar q_1 = q(1);
  const Scalar q_2 = q(2);
  const Scalar q_3 = q(3);
  // common subexpressions
  const Scalar x0 = std::sqrt((q_1*q_1) + (q_2*q_2) + (q_3*q_3));
  const Scalar x1 = (1/x0);
  // outputs
  out_axis(0) = q_1*x1;
  out_axis(1) = q_2*x1;
  out_axis(2) = q_3*x1;
  out_angle = 2*std::atan2(x0, q_0);
}

// Vector part of q v q^-1 for any quaternion q, as v + w u + q_v x u, u = 2 (q_v x v)/(q.q). Notes
// eq. (2.78), (2.80).
//
// q : Eigen::Matrix<Scalar, 4, 1>
// v : Eigen::Matrix<Scalar, 3, 1>
// out_v : Eigen::Matrix<Scalar, 3, 1>
//
// Guard: the bounds tested first hold. Returns false where the guard fails (no output is written),
// true when every output is written.
template <typename Scalar>
bool quat_rotate(const Eigen::Matrix<Scalar, 4, 1>& q, const Eigen::Matrix<Scalar, 3, 1>& v,
    Eigen::Matrix<Scalar, 3, 1>& out_v) noexcept {
  static_assert(std::numeric_limits<Scalar>::digits >= std::numeric_limits<double>::digits &&
      std::numeric_limits<Scalar>::max_exponent >= std::numeric_limits<double>::max_exponent &&
      std::numeric_limits<Scalar>::min_exponent <= std::numeric_limits<double>::min_exponent,
      "quat_rotate: its bounds are for double or wider");
  // inputs
  const Scalar q_0 = q(0);
  const Scalar q_1 = q(1);
  const Scalar q_2 = q(2);
  const Scalar q_3 = q(3);
  const Scalar v_0 = v(0);
  const Scalar v_1 = v(1);
  const Scalar v_2 = v(2);
  // guard
  const Scalar x0 = (v_0*v_0) + (v_1*v_1) + (v_2*v_2);
  const Scalar n2 = (q_0*q_0) + (q_1*q_1) + (q_2*q_2) + (q_3*q_3);
  if (!(((n2 >= Scalar(1e-280)) && (n2 <= Scalar(1e+290)) && (x0 <= Scalar(1e+290)) && ((x0 >=
      Scalar(1e-280)) || ((n2 >= Scalar(0.25)) && (n2 <= 4)))))) {
    return false;
  }
  // steps and common subexpressions
  const Scalar s = 2/n2;
  const Scalar c_0 = q_2*v_2 - q_3*v_1;
  const Scalar c_1 = q_3*v_0 - q_1*v_2;
  const Scalar c_2 = q_1*v_1 - q_2*v_0;
  const Scalar u_0 = c_0*s;
  const Scalar u_1 = c_1*s;
  const Scalar u_2 = c_2*s;
  // outputs
  out_v(0) = v_0 + q_0*u_0 + q_2*u_2 - q_3*u_1;
  out_v(1) = v_1 + q_0*u_1 + q_3*u_0 - q_1*u_2;
  out_v(2) = v_2 + q_0*u_2 + q_1*u_1 - q_2*u_0;
  return true;
}

// Vector part of q v q* for a unit quaternion q, as v + w t + q_v x t, t = 2 q_v x v. Notes eq.
// (2.78), (2.80).
//
// q : Eigen::Matrix<Scalar, 4, 1>
// v : Eigen::Matrix<Scalar, 3, 1>
// out_v : Eigen::Matrix<Scalar, 3, 1>
template <typename Scalar>
void quat_rotate_unit(const Eigen::Matrix<Scalar, 4, 1>& q, const Eigen::Matrix<Scalar, 3, 1>& v,
    Eigen::Matrix<Scalar, 3, 1>& out_v) noexcept {
  // inputs
  const Scalar q_0 = q(0);
  const Scalar q_1 = q(1);
  const Scalar q_2 = q(2);
  const Scalar q_3 = q(3);
  const Scalar v_0 = v(0);
  const Scalar v_1 = v(1);
  const Scalar v_2 = v(2);
  // common subexpressions
  const Scalar x0 = 2*q_2;
  const Scalar x1 = 2*v_1;
  const Scalar x2 = v_2*x0 - q_3*x1;
  const Scalar x3 = q_1*x1 - v_0*x0;
  const Scalar x4 = 2*q_3*v_0 - 2*q_1*v_2;
  // outputs
  out_v(0) = v_0 + q_0*x2 + q_2*x3 - q_3*x4;
  out_v(1) = v_1 + q_3*x2 + q_0*x4 - q_1*x3;
  out_v(2) = v_2 + q_0*x3 + q_1*x4 - q_2*x2;
}

}  // namespace rigidmotion::generated

#endif  // RIGIDMOTION_QUATERNION_ROTATION_HPP
