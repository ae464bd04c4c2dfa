// Generated from book/axis_angle.ipynb by rigidmotion.codegen — do not edit.
// Regenerate with `make export` after changing the notebook.
//
// Euler axis/angle and the Rodrigues formula (notes §2.4).
//
// The kernels of rigidmotion._generated.axis_angle, derived in book/axis_angle.ipynb, printed from
// the same common-subexpression-eliminated scalar expressions, as function templates on the scalar
// type in the namespace rigidmotion::generated. A vector item is an Eigen::Matrix<Scalar, n, 1> (a
// quaternion [w, x, y, z], scalar first), a matrix item an Eigen::Matrix<Scalar, n, m>; outputs are
// written through the references out_<name>, and may be the same objects as inputs. A guarded
// kernel returns true when every output is written, and false, writing nothing, when its guard
// refuses the item (non-finite input, or outside the range where the closed form is valid); its
// bounds are those of rigidmotion.numerics, for double.
#ifndef RIGIDMOTION_AXIS_ANGLE_HPP
#define RIGIDMOTION_AXIS_ANGLE_HPP

#include <cmath>
#include <limits>

#include <Eigen/Core>

namespace rigidmotion::generated {

// Active vector rotation matrix R_ba about the unit axis e by the angle phi. Notes eq.
// (2.31)-(2.33).
//
// e : Eigen::Matrix<Scalar, 3, 1>
// phi : Scalar
// out_R : Eigen::Matrix<Scalar, 3, 3>
template <typename Scalar>
void rotation_matrix_from_axis_angle(const Eigen::Matrix<Scalar, 3, 1>& e, const Scalar phi,
    Eigen::Matrix<Scalar, 3, 3>& out_R) noexcept {
  // inputs
  const Scalar e_0 = e(0);
  const Scalar e_1 = e(1);
  const Scalar e_2 = e(2);
  // common subexpressions
  const Scalar x0 = std::cos(phi);
  const Scalar x1 = 1 - x0;
  const Scalar x2 = std::sin(phi);
  const Scalar x3 = e_2*x2;
  const Scalar x4 = e_0*x1;
  const Scalar x5 = e_1*x4;
  const Scalar x6 = e_1*x2;
  const Scalar x7 = e_2*x4;
  const Scalar x8 = e_0*x2;
  // outputs
  out_R(0, 0) = x0 + (e_0*e_0)*x1;
  out_R(0, 1) = x5 - x3;
  out_R(0, 2) = x6 + x7;
  out_R(1, 0) = x3 + x5;
  out_R(1, 1) = x0 + (e_1*e_1)*x1;
  out_R(1, 2) = e_1*e_2*x1 - x8;
  out_R(2, 0) = x7 - x6;
  out_R(2, 1) = x8 + e_1*e_2*x1;
  out_R(2, 2) = x0 + (e_2*e_2)*x1;
}

// Passive direction cosine matrix C_ba = R_ba^T for the unit axis e and angle phi. Notes eq.
// (2.34)-(2.35).
//
// e : Eigen::Matrix<Scalar, 3, 1>
// phi : Scalar
// out_C : Eigen::Matrix<Scalar, 3, 3>
template <typename Scalar>
void dcm_from_axis_angle(const Eigen::Matrix<Scalar, 3, 1>& e, const Scalar phi,
    Eigen::Matrix<Scalar, 3, 3>& out_C) noexcept {
  // inputs
  const Scalar e_0 = e(0);
  const Scalar e_1 = e(1);
  const Scalar e_2 = e(2);
  // common subexpressions
  const Scalar x0 = std::cos(phi);
  const Scalar x1 = 1 - x0;
  const Scalar x2 = std::sin(phi);
  const Scalar x3 = e_2*x2;
  const Scalar x4 = e_0*x1;
  const Scalar x5 = e_1*x4;
  const Scalar x6 = e_1*x2;
  const Scalar x7 = e_2*x4;
  const Scalar x8 = e_0*x2;
  // outputs
  out_C(0, 0) = x0 + (e_0*e_0)*x1;
  out_C(0, 1) = x3 + x5;
  out_C(0, 2) = x7 - x6;
  out_C(1, 0) = x5 - x3;
  out_C(1, 1) = x0 + (e_1*e_1)*x1;
  out_C(1, 2) = x8 + e_1*e_2*x1;
  out_C(2, 0) = x6 + x7;
  out_C(2, 1) = e_1*e_2*x1 - x8;
  out_C(2, 2) = x0 + (e_2*e_2)*x1;
}

// sin(Phi) e, cos(Phi) and (1 - cos(Phi)) e e^T of a direction cosine matrix C. Notes eq.
// (2.36)-(2.38).
//
// C : Eigen::Matrix<Scalar, 3, 3>
// out_sin_axis : Eigen::Matrix<Scalar, 3, 1>
// out_cos_angle : Scalar
// out_sym : Eigen::Matrix<Scalar, 3, 3>
template <typename Scalar>
void axis_angle_terms(const Eigen::Matrix<Scalar, 3, 3>& C,
    Eigen::Matrix<Scalar, 3, 1>& out_sin_axis, Scalar& out_cos_angle,
    Eigen::Matrix<Scalar, 3, 3>& out_sym) noexcept {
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
  const Scalar x0 = (Scalar(1)/Scalar(2))*C_12;
  const Scalar x1 = (Scalar(1)/Scalar(2))*C_21;
  const Scalar x2 = (Scalar(1)/Scalar(2))*C_02;
  const Scalar x3 = (Scalar(1)/Scalar(2))*C_01;
  const Scalar x4 = (Scalar(1)/Scalar(2))*C_10;
  const Scalar x5 = (Scalar(1)/Scalar(2))*C_11;
  const Scalar x6 = (Scalar(1)/Scalar(2))*C_00;
  const Scalar x7 = (Scalar(1)/Scalar(2))*C_22;
  const Scalar x8 = x6 + x7 - Scalar(1)/Scalar(2);
  const Scalar x9 = -x5;
  const Scalar x10 = x6 - x7;
  const Scalar x11 = x3 + x4;
  const Scalar x12 = x2 + (Scalar(1)/Scalar(2))*C_20;
  const Scalar x13 = x0 + x1;
  // outputs
  out_sin_axis(0) = x0 - x1;
  out_sin_axis(1) = (Scalar(1)/Scalar(2))*C_20 - x2;
  out_sin_axis(2) = x3 - x4;
  out_cos_angle = x5 + x8;
  out_sym(0, 0) = Scalar(1)/Scalar(2) + x10 + x9;
  out_sym(0, 1) = x11;
  out_sym(0, 2) = x12;
  out_sym(1, 0) = x11;
  out_sym(1, 1) = 0 - (x8 + x9);
  out_sym(1, 2) = x13;
  out_sym(2, 0) = x12;
  out_sym(2, 1) = x13;
  out_sym(2, 2) = Scalar(1)/Scalar(2) - x10 - x5;
}

// Active rotation matrix R_ba of the rotation vector r = Phi e (e = r/|r|, Phi = |r|). Notes eq.
// (2.31)-(2.33).
//
// r : Eigen::Matrix<Scalar, 3, 1>
// out_R : Eigen::Matrix<Scalar, 3, 3>
//
// Guard: the bounds tested first hold. Returns false where the guard fails (no output is written),
// true when every output is written.
template <typename Scalar>
bool rotation_matrix_from_rotvec(const Eigen::Matrix<Scalar, 3, 1>& r,
    Eigen::Matrix<Scalar, 3, 3>& out_R) noexcept {
  static_assert(std::numeric_limits<Scalar>::digits >= std::numeric_limits<double>::digits &&
      std::numeric_limits<Scalar>::max_exponent >= std::numeric_limits<double>::max_exponent &&
      std::numeric_limits<Scalar>::min_exponent <= std::numeric_limits<double>::min_exponent,
      "rotation_matrix_from_rotvec: its bounds are for double or wider");
  // inputs
  const Scalar r_0 = r(0);
  const Scalar r_1 = r(1);
  const Scalar r_2 = r(2);
  // guard
  const Scalar theta_sq = (r_0*r_0) + (r_1*r_1) + (r_2*r_2);
  if (!((theta_sq <= Scalar(1e+290)))) {
    return false;
  }
  // steps and common subexpressions
  const Scalar theta = std::sqrt(theta_sq);
  const bool x0 = (theta > 0);
  const Scalar t = std::tan((Scalar(1)/Scalar(4))*theta);
  const Scalar x2 = (t*t);
  const Scalar u_num = (x0 ? t : 1);
  const Scalar u_den = (x0 ? theta : 4);
  const Scalar x1 = u_num/u_den;
  const Scalar sigma_0 = r_0*x1;
  const Scalar x13 = (sigma_0*sigma_0);
  const Scalar sigma_1 = r_1*x1;
  const Scalar x3 = (sigma_1*sigma_1);
  const Scalar sigma_2 = r_2*x1;
  const Scalar x4 = (sigma_2*sigma_2);
  const Scalar w = (1/(1 + x2));
  const Scalar x5 = (w*w);
  const Scalar x6 = 8*x5;
  const Scalar x7 = sigma_0*x6;
  const Scalar x8 = sigma_1*x7;
  const Scalar x9 = 4*x5*(1 - x2);
  const Scalar x10 = sigma_2*x9;
  const Scalar x11 = sigma_2*x7;
  const Scalar x12 = sigma_1*x9;
  const Scalar x14 = sigma_0*x9;
  // outputs
  out_R(0, 0) = 1 + x6*(0 - (x3 + x4));
  out_R(0, 1) = x8 - x10;
  out_R(0, 2) = x11 + x12;
  out_R(1, 0) = x10 + x8;
  out_R(1, 1) = 1 + x6*(0 - (x13 + x4));
  out_R(1, 2) = 8*sigma_1*sigma_2*x5 - x14;
  out_R(2, 0) = x11 - x12;
  out_R(2, 1) = x14 + sigma_1*sigma_2*x6;
  out_R(2, 2) = 1 + x6*(0 - (x13 + x3));
  return true;
}

}  // namespace rigidmotion::generated

#endif  // RIGIDMOTION_AXIS_ANGLE_HPP
