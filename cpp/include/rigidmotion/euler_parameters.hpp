// Generated from book/euler_parameters.ipynb by rigidmotion.codegen — do not edit.
// Regenerate with `make export` after changing the notebook.
//
// Euler parameters and the direction cosine matrix (notes §2.5.4).
//
// The kernels of rigidmotion._generated.euler_parameters, derived in book/euler_parameters.ipynb,
// printed from the same common-subexpression-eliminated scalar expressions, as function templates
// on the scalar type in the namespace rigidmotion::generated. A vector item is an
// Eigen::Matrix<Scalar, n, 1> (a quaternion [w, x, y, z], scalar first), a matrix item an
// Eigen::Matrix<Scalar, n, m>; outputs are written through the references out_<name>, and may be
// the same objects as inputs. A guarded kernel returns true when every output is written, and
// false, writing nothing, when its guard refuses the item (non-finite input, or outside the range
// where the closed form is valid); its bounds are those of rigidmotion.numerics, for double.
#ifndef RIGIDMOTION_EULER_PARAMETERS_HPP
#define RIGIDMOTION_EULER_PARAMETERS_HPP

#include <cmath>
#include <limits>

#include <Eigen/Core>

namespace rigidmotion::generated {

// Active rotation matrix R_ba(q/|q|) of a non-zero quaternion q = [q0, q1, q2, q3]. Notes eq.
// (2.86).
//
// q : Eigen::Matrix<Scalar, 4, 1>
// out_R : Eigen::Matrix<Scalar, 3, 3>
//
// Guard: the bounds tested first hold. Returns false where the guard fails (no output is written),
// true when every output is written.
template <typename Scalar>
bool rotation_matrix_from_quat(const Eigen::Matrix<Scalar, 4, 1>& q,
    Eigen::Matrix<Scalar, 3, 3>& out_R) noexcept {
  static_assert(std::numeric_limits<Scalar>::digits >= std::numeric_limits<double>::digits &&
      std::numeric_limits<Scalar>::max_exponent >= std::numeric_limits<double>::max_exponent &&
      std::numeric_limits<Scalar>::min_exponent <= std::numeric_limits<double>::min_exponent,
      "rotation_matrix_from_quat: its bounds are for double or wider");
  // inputs
  const Scalar q_0 = q(0);
  const Scalar q_1 = q(1);
  const Scalar q_2 = q(2);
  const Scalar q_3 = q(3);
  // guard
  const Scalar n2 = (q_0*q_0) + (q_1*q_1) + (q_2*q_2) + (q_3*q_3);
  if (!(((n2 >= Scalar(1e-280)) && (n2 <= Scalar(1e+290))))) {
    return false;
  }
  // steps and common subexpressions
  const Scalar s = 2/n2;
  const Scalar u_1 = q_1*s;
  const Scalar u_2 = q_2*s;
  const Scalar u_3 = q_3*s;
  const Scalar p_22 = q_2*u_2;
  const Scalar p_33 = q_3*u_3;
  const Scalar x0 = p_33 - 1;
  const Scalar p_03 = q_0*u_3;
  const Scalar p_12 = q_1*u_2;
  const Scalar p_02 = q_0*u_2;
  const Scalar p_13 = q_1*u_3;
  const Scalar p_11 = q_1*u_1;
  const Scalar p_01 = q_0*u_1;
  const Scalar p_23 = q_2*u_3;
  // outputs
  out_R(0, 0) = 0 - (x0 + p_22);
  out_R(0, 1) = p_12 - p_03;
  out_R(0, 2) = p_02 + p_13;
  out_R(1, 0) = p_03 + p_12;
  out_R(1, 1) = 0 - (x0 + p_11);
  out_R(1, 2) = p_23 - p_01;
  out_R(2, 0) = p_13 - p_02;
  out_R(2, 1) = p_01 + p_23;
  out_R(2, 2) = 1 - p_11 - p_22;
  return true;
}

// Direction cosine matrix C_ba(q/|q|) = R_ba(q/|q|)^T of a non-zero quaternion. Notes eq. (2.87).
//
// q : Eigen::Matrix<Scalar, 4, 1>
// out_C : Eigen::Matrix<Scalar, 3, 3>
//
// Guard: the bounds tested first hold. Returns false where the guard fails (no output is written),
// true when every output is written.
template <typename Scalar>
bool dcm_from_quat(const Eigen::Matrix<Scalar, 4, 1>& q,
    Eigen::Matrix<Scalar, 3, 3>& out_C) noexcept {
  static_assert(std::numeric_limits<Scalar>::digits >= std::numeric_limits<double>::digits &&
      std::numeric_limits<Scalar>::max_exponent >= std::numeric_limits<double>::max_exponent &&
      std::numeric_limits<Scalar>::min_exponent <= std::numeric_limits<double>::min_exponent,
      "dcm_from_quat: its bounds are for double or wider");
  // inputs
  const Scalar q_0 = q(0);
  const Scalar q_1 = q(1);
  const Scalar q_2 = q(2);
  const Scalar q_3 = q(3);
  // guard
  const Scalar n2 = (q_0*q_0) + (q_1*q_1) + (q_2*q_2) + (q_3*q_3);
  if (!(((n2 >= Scalar(1e-280)) && (n2 <= Scalar(1e+290))))) {
    return false;
  }
  // steps and common subexpressions
  const Scalar s = 2/n2;
  const Scalar u_1 = q_1*s;
  const Scalar u_2 = q_2*s;
  const Scalar u_3 = q_3*s;
  const Scalar p_22 = q_2*u_2;
  const Scalar p_33 = q_3*u_3;
  const Scalar x0 = p_33 - 1;
  const Scalar p_03 = q_0*u_3;
  const Scalar p_12 = q_1*u_2;
  const Scalar p_02 = q_0*u_2;
  const Scalar p_13 = q_1*u_3;
  const Scalar p_11 = q_1*u_1;
  const Scalar p_01 = q_0*u_1;
  const Scalar p_23 = q_2*u_3;
  // outputs
  out_C(0, 0) = 0 - (x0 + p_22);
  out_C(0, 1) = p_03 + p_12;
  out_C(0, 2) = p_13 - p_02;
  out_C(1, 0) = p_12 - p_03;
  out_C(1, 1) = 0 - (x0 + p_11);
  out_C(1, 2) = p_01 + p_23;
  out_C(2, 0) = p_02 + p_13;
  out_C(2, 1) = p_23 - p_01;
  out_C(2, 2) = 1 - p_11 - p_22;
  return true;
}

// Unit quaternion (w >= 0) of C by the column of K(C) of the largest pivot. Notes eq.
// (2.91)-(2.96).
//
// C : Eigen::Matrix<Scalar, 3, 3>
// out_q : Eigen::Matrix<Scalar, 4, 1>
//
// Guard: the sum of the inputs is finite, and the bounds tested first hold. Returns false where the
// guard fails (no output is written), true when every output is written.
template <typename Scalar>
bool quat_from_dcm(const Eigen::Matrix<Scalar, 3, 3>& C,
    Eigen::Matrix<Scalar, 4, 1>& out_q) noexcept {
  static_assert(std::numeric_limits<Scalar>::digits >= std::numeric_limits<double>::digits &&
      std::numeric_limits<Scalar>::max_exponent >= std::numeric_limits<double>::max_exponent &&
      std::numeric_limits<Scalar>::min_exponent <= std::numeric_limits<double>::min_exponent,
      "quat_from_dcm: its bounds are for double or wider");
  // inputs
  const Scalar C_00 = C(0, 0);
  const Scalar C_01 = C(0, 1);
  const Scalar C_02 = C(0, 2);
  const Scalar C_10 = C(1, 0);
  const Scalar C_11 = C(1, 1);
  const Scalar C_12 = C(1, 2);
  const Scalar C_20 = C(2, 0);
  const Scalar C_21 = C(2, 1);
  const Scalar C_22 = C(2, 2);
  // guard
  const Scalar x0 = C_00 + C_11;
  const Scalar x1 = x0 + C_22;
  const Scalar x2 = -C_22;
  const Scalar x3 = x0 + x2;
  const Scalar x4 = C_00 - C_11;
  const Scalar x5 = x4 + C_22;
  const Scalar x6 = C_11 + C_22 - C_00;
  const bool x7 = ((x1 >= -x3) && (x1 >= -x5) && (x1 >= -x6));
  const Scalar x8 = C_12 - C_21;
  const bool x9 = ((x6 <= x3) && (x6 <= x5));
  const Scalar x10 = C_20 - C_02;
  const bool x11 = (x5 <= x3);
  const Scalar x12 = C_01 - C_10;
  const Scalar x13 = C_01 + C_10;
  const Scalar x14 = C_02 + C_20;
  const Scalar x15 = C_12 + C_21;
  const Scalar n_0 = (x7 ? 1 + x1 : (x9 ? x8 : (x11 ? x10 : x12)));
  const Scalar n_1 = (x7 ? x8 : (x9 ? 1 + x2 + x4 : (x11 ? x13 : x14)));
  const Scalar n_2 = (x7 ? x10 : (x9 ? x13 : (x11 ? 1 - x5 : x15)));
  const Scalar n_3 = (x7 ? x12 : (x9 ? x14 : (x11 ? x15 : 1 - x3)));
  const Scalar nv_sq = (n_1*n_1) + (n_2*n_2) + (n_3*n_3);
  const Scalar n_sq = nv_sq + (n_0*n_0);
  if (!(std::isfinite(C_00 + C_01 + C_02 + C_10 + C_11 + C_12 + C_20 + C_21 + C_22) && ((n_sq >=
      Scalar(1e-280)) && (n_sq <= Scalar(1e+290))))) {
    return false;
  }
  // steps and common subexpressions
  const Scalar x16 = ((n_0 < 0) ? -1 : 1)/std::sqrt(n_sq);
  // outputs
  out_q(0) = n_0*x16;
  out_q(1) = n_1*x16;
  out_q(2) = n_2*x16;
  out_q(3) = n_3*x16;
  return true;
}

// Unit quaternion (w >= 0) of an active R = C^T by the column of K of the largest pivot. Notes eq.
// (2.91)-(2.96).
//
// R : Eigen::Matrix<Scalar, 3, 3>
// out_q : Eigen::Matrix<Scalar, 4, 1>
//
// Guard: the sum of the inputs is finite, and the bounds tested first hold. Returns false where the
// guard fails (no output is written), true when every output is written.
template <typename Scalar>
bool quat_from_rotation_matrix(const Eigen::Matrix<Scalar, 3, 3>& R,
    Eigen::Matrix<Scalar, 4, 1>& out_q) noexcept {
  static_assert(std::numeric_limits<Scalar>::digits >= std::numeric_limits<double>::digits &&
      std::numeric_limits<Scalar>::max_exponent >= std::numeric_limits<double>::max_exponent &&
      std::numeric_limits<Scalar>::min_exponent <= std::numeric_limits<double>::min_exponent,
      "quat_from_rotation_matrix: its bounds are for double or wider");
  // inputs
  const Scalar R_00 = R(0, 0);
  const Scalar R_01 = R(0, 1);
  const Scalar R_02 = R(0, 2);
  const Scalar R_10 = R(1, 0);
  const Scalar R_11 = R(1, 1);
  const Scalar R_12 = R(1, 2);
  const Scalar R_20 = R(2, 0);
  const Scalar R_21 = R(2, 1);
  const Scalar R_22 = R(2, 2);
  // guard
  const Scalar x0 = R_00 + R_11;
  const Scalar x1 = x0 + R_22;
  const Scalar x2 = -R_22;
  const Scalar x3 = x0 + x2;
  const Scalar x4 = R_00 - R_11;
  const Scalar x5 = x4 + R_22;
  const Scalar x6 = R_11 + R_22 - R_00;
  const bool x7 = ((x1 >= -x3) && (x1 >= -x5) && (x1 >= -x6));
  const Scalar x8 = R_21 - R_12;
  const bool x9 = ((x6 <= x3) && (x6 <= x5));
  const Scalar x10 = R_02 - R_20;
  const bool x11 = (x5 <= x3);
  const Scalar x12 = R_10 - R_01;
  const Scalar x13 = R_01 + R_10;
  const Scalar x14 = R_02 + R_20;
  const Scalar x15 = R_12 + R_21;
  const Scalar n_0 = (x7 ? 1 + x1 : (x9 ? x8 : (x11 ? x10 : x12)));
  const Scalar n_1 = (x7 ? x8 : (x9 ? 1 + x2 + x4 : (x11 ? x13 : x14)));
  const Scalar n_2 = (x7 ? x10 : (x9 ? x13 : (x11 ? 1 - x5 : x15)));
  const Scalar n_3 = (x7 ? x12 : (x9 ? x14 : (x11 ? x15 : 1 - x3)));
  const Scalar nv_sq = (n_1*n_1) + (n_2*n_2) + (n_3*n_3);
  const Scalar n_sq = nv_sq + (n_0*n_0);
  if (!(std::isfinite(R_00 + R_01 + R_02 + R_10 + R_11 + R_12 + R_20 + R_21 + R_22) && ((n_sq >=
      Scalar(1e-280)) && (n_sq <= Scalar(1e+290))))) {
    return false;
  }
  // steps and common subexpressions
  const Scalar x16 = ((n_0 < 0) ? -1 : 1)/std::sqrt(n_sq);
  // outputs
  out_q(0) = n_0*x16;
  out_q(1) = n_1*x16;
  out_q(2) = n_2*x16;
  out_q(3) = n_3*x16;
  return true;
}

// Rotation vector (angle in [0, pi]) of an active R from the column of K of the largest pivot.
// Notes eq. (2.91)-(2.96).
//
// R : Eigen::Matrix<Scalar, 3, 3>
// out_r : Eigen::Matrix<Scalar, 3, 1>
//
// Guard: the sum of the inputs is finite, and the bounds tested first hold. Returns false where the
// guard fails (no output is written), true when every output is written.
template <typename Scalar>
bool rotvec_from_rotation_matrix(const Eigen::Matrix<Scalar, 3, 3>& R,
    Eigen::Matrix<Scalar, 3, 1>& out_r) noexcept {
  static_assert(std::numeric_limits<Scalar>::digits >= std::numeric_limits<double>::digits &&
      std::numeric_limits<Scalar>::max_exponent >= std::numeric_limits<double>::max_exponent &&
      std::numeric_limits<Scalar>::min_exponent <= std::numeric_limits<double>::min_exponent,
      "rotvec_from_rotation_matrix: its bounds are for double or wider");
  // inputs
  const Scalar R_00 = R(0, 0);
  const Scalar R_01 = R(0, 1);
  const Scalar R_02 = R(0, 2);
  const Scalar R_10 = R(1, 0);
  const Scalar R_11 = R(1, 1);
  const Scalar R_12 = R(1, 2);
  const Scalar R_20 = R(2, 0);
  const Scalar R_21 = R(2, 1);
  const Scalar R_22 = R(2, 2);
  // guard
  const Scalar x0 = R_00 + R_11;
  const Scalar x1 = x0 + R_22;
  const Scalar x2 = -R_22;
  const Scalar x3 = x0 + x2;
  const Scalar x4 = R_00 - R_11;
  const Scalar x5 = x4 + R_22;
  const Scalar x6 = R_11 + R_22 - R_00;
  const bool x7 = ((x1 >= -x3) && (x1 >= -x5) && (x1 >= -x6));
  const Scalar x8 = R_21 - R_12;
  const bool x9 = ((x6 <= x3) && (x6 <= x5));
  const Scalar x10 = R_02 - R_20;
  const bool x11 = (x5 <= x3);
  const Scalar x12 = R_10 - R_01;
  const Scalar x13 = R_01 + R_10;
  const Scalar x14 = R_02 + R_20;
  const Scalar x15 = R_12 + R_21;
  const Scalar n_0 = (x7 ? 1 + x1 : (x9 ? x8 : (x11 ? x10 : x12)));
  const Scalar n_1 = (x7 ? x8 : (x9 ? 1 + x2 + x4 : (x11 ? x13 : x14)));
  const Scalar n_2 = (x7 ? x10 : (x9 ? x13 : (x11 ? 1 - x5 : x15)));
  const Scalar n_3 = (x7 ? x12 : (x9 ? x14 : (x11 ? x15 : 1 - x3)));
  const Scalar nv_sq = (n_1*n_1) + (n_2*n_2) + (n_3*n_3);
  const Scalar n_sq = nv_sq + (n_0*n_0);
  if (!(std::isfinite(R_00 + R_01 + R_02 + R_10 + R_11 + R_12 + R_20 + R_21 + R_22) && ((n_sq >=
      Scalar(1e-280)) && (n_sq <= Scalar(1e+290))))) {
    return false;
  }
  // steps and common subexpressions
  const Scalar x16 = std::fabs(n_0);
  const bool x17 = (nv_sq > 0);
  const Scalar nv = std::sqrt(nv_sq);
  const Scalar h = std::atan2(nv, x16);
  const Scalar f_num = (x17 ? h : 1);
  const Scalar f_den = (x17 ? nv : x16);
  const Scalar x18 = 2*f_num*((n_0 < 0) ? -1 : 1)/f_den;
  // outputs
  out_r(0) = n_1*x18;
  out_r(1) = n_2*x18;
  out_r(2) = n_3*x18;
  return true;
}

// quat_from_dcm, and det C for the window (ep-det-window). Notes eq. (2.18), (2.91)-(2.96).
//
// C : Eigen::Matrix<Scalar, 3, 3>
// out_q : Eigen::Matrix<Scalar, 4, 1>
// out_d : Scalar
//
// Guard: the sum of the inputs is finite, and the bounds tested first hold. Returns false where the
// guard fails (no output is written), true when every output is written.
template <typename Scalar>
bool quat_from_dcm_and_det(const Eigen::Matrix<Scalar, 3, 3>& C, Eigen::Matrix<Scalar, 4, 1>& out_q,
    Scalar& out_d) noexcept {
  static_assert(std::numeric_limits<Scalar>::digits >= std::numeric_limits<double>::digits &&
      std::numeric_limits<Scalar>::max_exponent >= std::numeric_limits<double>::max_exponent &&
      std::numeric_limits<Scalar>::min_exponent <= std::numeric_limits<double>::min_exponent,
      "quat_from_dcm_and_det: its bounds are for double or wider");
  // inputs
  const Scalar C_00 = C(0, 0);
  const Scalar C_01 = C(0, 1);
  const Scalar C_02 = C(0, 2);
  const Scalar C_10 = C(1, 0);
  const Scalar C_11 = C(1, 1);
  const Scalar C_12 = C(1, 2);
  const Scalar C_20 = C(2, 0);
  const Scalar C_21 = C(2, 1);
  const Scalar C_22 = C(2, 2);
  // guard
  const Scalar x0 = C_00 + C_11;
  const Scalar x1 = x0 + C_22;
  const Scalar x2 = -C_22;
  const Scalar x3 = x0 + x2;
  const Scalar x4 = C_00 - C_11;
  const Scalar x5 = x4 + C_22;
  const Scalar x6 = C_11 + C_22 - C_00;
  const bool x7 = ((x1 >= -x3) && (x1 >= -x5) && (x1 >= -x6));
  const Scalar x8 = C_12 - C_21;
  const bool x9 = ((x6 <= x3) && (x6 <= x5));
  const Scalar x10 = C_20 - C_02;
  const bool x11 = (x5 <= x3);
  const Scalar x12 = C_01 - C_10;
  const Scalar x13 = C_01 + C_10;
  const Scalar x14 = C_02 + C_20;
  const Scalar x15 = C_12 + C_21;
  const Scalar n_0 = (x7 ? 1 + x1 : (x9 ? x8 : (x11 ? x10 : x12)));
  const Scalar n_1 = (x7 ? x8 : (x9 ? 1 + x2 + x4 : (x11 ? x13 : x14)));
  const Scalar n_2 = (x7 ? x10 : (x9 ? x13 : (x11 ? 1 - x5 : x15)));
  const Scalar n_3 = (x7 ? x12 : (x9 ? x14 : (x11 ? x15 : 1 - x3)));
  const Scalar nv_sq = (n_1*n_1) + (n_2*n_2) + (n_3*n_3);
  const Scalar n_sq = nv_sq + (n_0*n_0);
  if (!(std::isfinite(C_00 + C_01 + C_02 + C_10 + C_11 + C_12 + C_20 + C_21 + C_22) && ((n_sq >=
      Scalar(1e-280)) && (n_sq <= Scalar(1e+290))))) {
    return false;
  }
  // steps and common subexpressions
  const Scalar x16 = ((n_0 < 0) ? -1 : 1)/std::sqrt(n_sq);
  const Scalar det_C = C_20*(C_01*C_12 - C_02*C_11) + C_21*(C_02*C_10 - C_00*C_12) + C_22*(C_00*C_11
      - C_01*C_10);
  // outputs
  out_q(0) = n_0*x16;
  out_q(1) = n_1*x16;
  out_q(2) = n_2*x16;
  out_q(3) = n_3*x16;
  out_d = det_C;
  return true;
}

// quat_from_rotation_matrix, and det R for the window (ep-det-window). Notes eq. (2.18),
// (2.91)-(2.96).
//
// R : Eigen::Matrix<Scalar, 3, 3>
// out_q : Eigen::Matrix<Scalar, 4, 1>
// out_d : Scalar
//
// Guard: the sum of the inputs is finite, and the bounds tested first hold. Returns false where the
// guard fails (no output is written), true when every output is written.
template <typename Scalar>
bool quat_from_rotation_matrix_and_det(const Eigen::Matrix<Scalar, 3, 3>& R,
    Eigen::Matrix<Scalar, 4, 1>& out_q, Scalar& out_d) noexcept {
  static_assert(std::numeric_limits<Scalar>::digits >= std::numeric_limits<double>::digits &&
      std::numeric_limits<Scalar>::max_exponent >= std::numeric_limits<double>::max_exponent &&
      std::numeric_limits<Scalar>::min_exponent <= std::numeric_limits<double>::min_exponent,
      "quat_from_rotation_matrix_and_det: its bounds are for double or wider");
  // inputs
  const Scalar R_00 = R(0, 0);
  const Scalar R_01 = R(0, 1);
  const Scalar R_02 = R(0, 2);
  const Scalar R_10 = R(1, 0);
  const Scalar R_11 = R(1, 1);
  const Scalar R_12 = R(1, 2);
  const Scalar R_20 = R(2, 0);
  const Scalar R_21 = R(2, 1);
  const Scalar R_22 = R(2, 2);
  // guard
  const Scalar x0 = R_00 + R_11;
  const Scalar x1 = x0 + R_22;
  const Scalar x2 = -R_22;
  const Scalar x3 = x0 + x2;
  const Scalar x4 = R_00 - R_11;
  const Scalar x5 = x4 + R_22;
  const Scalar x6 = R_11 + R_22 - R_00;
  const bool x7 = ((x1 >= -x3) && (x1 >= -x5) && (x1 >= -x6));
  const Scalar x8 = R_21 - R_12;
  const bool x9 = ((x6 <= x3) && (x6 <= x5));
  const Scalar x10 = R_02 - R_20;
  const bool x11 = (x5 <= x3);
  const Scalar x12 = R_10 - R_01;
  const Scalar x13 = R_01 + R_10;
  const Scalar x14 = R_02 + R_20;
  const Scalar x15 = R_12 + R_21;
  const Scalar n_0 = (x7 ? 1 + x1 : (x9 ? x8 : (x11 ? x10 : x12)));
  const Scalar n_1 = (x7 ? x8 : (x9 ? 1 + x2 + x4 : (x11 ? x13 : x14)));
  const Scalar n_2 = (x7 ? x10 : (x9 ? x13 : (x11 ? 1 - x5 : x15)));
  const Scalar n_3 = (x7 ? x12 : (x9 ? x14 : (x11 ? x15 : 1 - x3)));
  const Scalar nv_sq = (n_1*n_1) + (n_2*n_2) + (n_3*n_3);
  const Scalar n_sq = nv_sq + (n_0*n_0);
  if (!(std::isfinite(R_00 + R_01 + R_02 + R_10 + R_11 + R_12 + R_20 + R_21 + R_22) && ((n_sq >=
      Scalar(1e-280)) && (n_sq <= Scalar(1e+290))))) {
    return false;
  }
  // steps and common subexpressions
  const Scalar x16 = ((n_0 < 0) ? -1 : 1)/std::sqrt(n_sq);
  const Scalar det_C = R_20*(R_01*R_12 - R_02*R_11) + R_21*(R_02*R_10 - R_00*R_12) + R_22*(R_00*R_11
      - R_01*R_10);
  // outputs
  out_q(0) = n_0*x16;
  out_q(1) = n_1*x16;
  out_q(2) = n_2*x16;
  out_q(3) = n_3*x16;
  out_d = det_C;
  return true;
}

// rotvec_from_rotation_matrix, and det R for the window (ep-det-window). Notes eq. (2.18),
// (2.91)-(2.96).
//
// R : Eigen::Matrix<Scalar, 3, 3>
// out_r : Eigen::Matrix<Scalar, 3, 1>
// out_d : Scalar
//
// Guard: the sum of the inputs is finite, and the bounds tested first hold. Returns false where the
// guard fails (no output is written), true when every output is written.
template <typename Scalar>
bool rotvec_from_rotation_matrix_and_det(const Eigen::Matrix<Scalar, 3, 3>& R,
    Eigen::Matrix<Scalar, 3, 1>& out_r, Scalar& out_d) noexcept {
  static_assert(std::numeric_limits<Scalar>::digits >= std::numeric_limits<double>::digits &&
      std::numeric_limits<Scalar>::max_exponent >= std::numeric_limits<double>::max_exponent &&
      std::numeric_limits<Scalar>::min_exponent <= std::numeric_limits<double>::min_exponent,
      "rotvec_from_rotation_matrix_and_det: its bounds are for double or wider");
  // inputs
  const Scalar R_00 = R(0, 0);
  const Scalar R_01 = R(0, 1);
  const Scalar R_02 = R(0, 2);
  const Scalar R_10 = R(1, 0);
  const Scalar R_11 = R(1, 1);
  const Scalar R_12 = R(1, 2);
  const Scalar R_20 = R(2, 0);
  const Scalar R_21 = R(2, 1);
  const Scalar R_22 = R(2, 2);
  // guard
  const Scalar x0 = R_00 + R_11;
  const Scalar x1 = x0 + R_22;
  const Scalar x2 = -R_22;
  const Scalar x3 = x0 + x2;
  const Scalar x4 = R_00 - R_11;
  const Scalar x5 = x4 + R_22;
  const Scalar x6 = R_11 + R_22 - R_00;
  const bool x7 = ((x1 >= -x3) && (x1 >= -x5) && (x1 >= -x6));
  const Scalar x8 = R_21 - R_12;
  const bool x9 = ((x6 <= x3) && (x6 <= x5));
  const Scalar x10 = R_02 - R_20;
  const bool x11 = (x5 <= x3);
  const Scalar x12 = R_10 - R_01;
  const Scalar x13 = R_01 + R_10;
  const Scalar x14 = R_02 + R_20;
  const Scalar x15 = R_12 + R_21;
  const Scalar n_0 = (x7 ? 1 + x1 : (x9 ? x8 : (x11 ? x10 : x12)));
  const Scalar n_1 = (x7 ? x8 : (x9 ? 1 + x2 + x4 : (x11 ? x13 : x14)));
  const Scalar n_2 = (x7 ? x10 : (x9 ? x13 : (x11 ? 1 - x5 : x15)));
  const Scalar n_3 = (x7 ? x12 : (x9 ? x14 : (x11 ? x15 : 1 - x3)));
  const Scalar nv_sq = (n_1*n_1) + (n_2*n_2) + (n_3*n_3);
  const Scalar n_sq = nv_sq + (n_0*n_0);
  if (!(std::isfinite(R_00 + R_01 + R_02 + R_10 + R_11 + R_12 + R_20 + R_21 + R_22) && ((n_sq >=
      Scalar(1e-280)) && (n_sq <= Scalar(1e+290))))) {
    return false;
  }
  // steps and common subexpressions
  const Scalar x16 = std::fabs(n_0);
  const bool x17 = (nv_sq > 0);
  const Scalar nv = std::sqrt(nv_sq);
  const Scalar h = std::atan2(nv, x16);
  const Scalar f_num = (x17 ? h : 1);
  const Scalar f_den = (x17 ? nv : x16);
  const Scalar x18 = 2*f_num*((n_0 < 0) ? -1 : 1)/f_den;
  const Scalar det_C = R_20*(R_01*R_12 - R_02*R_11) + R_21*(R_02*R_10 - R_00*R_12) + R_22*(R_00*R_11
      - R_01*R_10);
  // outputs
  out_r(0) = n_1*x18;
  out_r(1) = n_2*x18;
  out_r(2) = n_3*x18;
  out_d = det_C;
  return true;
}

// The four pivots 4 q_i^2 of a direction cosine matrix (diagonal of K(C)). Notes eq. (2.96).
//
// C : Eigen::Matrix<Scalar, 3, 3>
// out_t : Eigen::Matrix<Scalar, 4, 1>
template <typename Scalar>
void quat_from_dcm_pivots(const Eigen::Matrix<Scalar, 3, 3>& C,
    Eigen::Matrix<Scalar, 4, 1>& out_t) noexcept {
  // inputs
  const Scalar C_00 = C(0, 0);
  const Scalar C_11 = C(1, 1);
  const Scalar C_22 = C(2, 2);
  // common subexpressions
  const Scalar x0 = 1 + C_00;
  const Scalar x1 = -C_11;
  const Scalar x2 = -C_22;
  const Scalar x3 = C_00 - 1;
  // outputs
  out_t(0) = x0 + C_11 + C_22;
  out_t(1) = x0 + x1 + x2;
  out_t(2) = 0 - (x1 + x3 + C_22);
  out_t(3) = 0 - (x2 + x3 + C_11);
}

// Quaternion of C by the formula with pivot q_0, with q_0 >= 0. Notes eq. (2.92).
//
// C : Eigen::Matrix<Scalar, 3, 3>
// out_q : Eigen::Matrix<Scalar, 4, 1>
template <typename Scalar>
void quat_from_dcm_branch0(const Eigen::Matrix<Scalar, 3, 3>& C,
    Eigen::Matrix<Scalar, 4, 1>& out_q) noexcept {
  // inputs
  const Scalar C_00 = C(0, 0);
  const Scalar C_01 = C(0, 1);
  const Scalar C_02 = C(0, 2);
  const Scalar C_10 = C(1, 0);
  const Scalar C_11 = C(1, 1);
  const Scalar C_12 = C(1, 2);
  const Scalar C_20 = C(2, 0);
  const Scalar C_21 = C(2, 1);
  const Scalar C_22 = C(2, 2);
  // common subexpressions
  const Scalar x0 = std::sqrt(1 + C_00 + C_11 + C_22);
  const Scalar x1 = (Scalar(1)/Scalar(2))/x0;
  // outputs
  out_q(0) = (Scalar(1)/Scalar(2))*x0;
  out_q(1) = x1*(C_12 - C_21);
  out_q(2) = x1*(C_20 - C_02);
  out_q(3) = x1*(C_01 - C_10);
}

// Quaternion of C by the formula with pivot q_1, with q_0 >= 0. Notes eq. (2.93).
//
// C : Eigen::Matrix<Scalar, 3, 3>
// out_q : Eigen::Matrix<Scalar, 4, 1>
template <typename Scalar>
void quat_from_dcm_branch1(const Eigen::Matrix<Scalar, 3, 3>& C,
    Eigen::Matrix<Scalar, 4, 1>& out_q) noexcept {
  // inputs
  const Scalar C_00 = C(0, 0);
  const Scalar C_01 = C(0, 1);
  const Scalar C_02 = C(0, 2);
  const Scalar C_10 = C(1, 0);
  const Scalar C_11 = C(1, 1);
  const Scalar C_12 = C(1, 2);
  const Scalar C_20 = C(2, 0);
  const Scalar C_21 = C(2, 1);
  const Scalar C_22 = C(2, 2);
  // common subexpressions
  const Scalar x0 = C_12 - C_21;
  const Scalar x1 = std::sqrt(1 + C_00 - C_11 - C_22);
  const Scalar x2 = (Scalar(1)/Scalar(2))*((x0 < 0) ? -1 : 1);
  const Scalar x3 = x2/x1;
  // outputs
  out_q(0) = x0*x3;
  out_q(1) = x1*x2;
  out_q(2) = x3*(C_01 + C_10);
  out_q(3) = x3*(C_02 + C_20);
}

// Quaternion of C by the formula with pivot q_2, with q_0 >= 0. Notes eq. (2.94).
//
// C : Eigen::Matrix<Scalar, 3, 3>
// out_q : Eigen::Matrix<Scalar, 4, 1>
template <typename Scalar>
void quat_from_dcm_branch2(const Eigen::Matrix<Scalar, 3, 3>& C,
    Eigen::Matrix<Scalar, 4, 1>& out_q) noexcept {
  // inputs
  const Scalar C_00 = C(0, 0);
  const Scalar C_01 = C(0, 1);
  const Scalar C_02 = C(0, 2);
  const Scalar C_10 = C(1, 0);
  const Scalar C_11 = C(1, 1);
  const Scalar C_12 = C(1, 2);
  const Scalar C_20 = C(2, 0);
  const Scalar C_21 = C(2, 1);
  const Scalar C_22 = C(2, 2);
  // common subexpressions
  const Scalar x0 = C_02 - C_20;
  const Scalar x1 = std::sqrt(1 + C_11 - C_00 - C_22);
  const Scalar x2 = (Scalar(1)/Scalar(2))*((x0 > 0) ? -1 : 1);
  const Scalar x3 = x2/x1;
  // outputs
  out_q(0) = -x0*x3;
  out_q(1) = x3*(C_01 + C_10);
  out_q(2) = x1*x2;
  out_q(3) = x3*(C_12 + C_21);
}

// Quaternion of C by the formula with pivot q_3, with q_0 >= 0. Notes eq. (2.95).
//
// C : Eigen::Matrix<Scalar, 3, 3>
// out_q : Eigen::Matrix<Scalar, 4, 1>
template <typename Scalar>
void quat_from_dcm_branch3(const Eigen::Matrix<Scalar, 3, 3>& C,
    Eigen::Matrix<Scalar, 4, 1>& out_q) noexcept {
  // inputs
  const Scalar C_00 = C(0, 0);
  const Scalar C_01 = C(0, 1);
  const Scalar C_02 = C(0, 2);
  const Scalar C_10 = C(1, 0);
  const Scalar C_11 = C(1, 1);
  const Scalar C_12 = C(1, 2);
  const Scalar C_20 = C(2, 0);
  const Scalar C_21 = C(2, 1);
  const Scalar C_22 = C(2, 2);
  // common subexpressions
  const Scalar x0 = C_01 - C_10;
  const Scalar x1 = std::sqrt(1 + C_22 - C_00 - C_11);
  const Scalar x2 = (Scalar(1)/Scalar(2))*((x0 < 0) ? -1 : 1);
  const Scalar x3 = x2/x1;
  // outputs
  out_q(0) = x0*x3;
  out_q(1) = x3*(C_02 + C_20);
  out_q(2) = x3*(C_12 + C_21);
  out_q(3) = x1*x2;
}

}  // namespace rigidmotion::generated

#endif  // RIGIDMOTION_EULER_PARAMETERS_HPP
