// Generated from book/lie_so3.ipynb by rigidmotion.codegen — do not edit.
// Regenerate with `make export` after changing the notebook.
//
// Rotations as a Lie group: the Jacobians of SO(3).
//
// The kernels of rigidmotion._generated.so3, derived in book/lie_so3.ipynb, printed from the same
// common-subexpression-eliminated scalar expressions, as function templates on the scalar type in
// the namespace rigidmotion::generated. A vector item is an Eigen::Matrix<Scalar, n, 1> (a
// quaternion [w, x, y, z], scalar first), a matrix item an Eigen::Matrix<Scalar, n, m>; outputs are
// written through the references out_<name>, and may be the same objects as inputs. A guarded
// kernel returns true when every output is written, and false, writing nothing, when its guard
// refuses the item (non-finite input, or outside the range where the closed form is valid); its
// bounds are those of rigidmotion.numerics, for double.
#ifndef RIGIDMOTION_SO3_HPP
#define RIGIDMOTION_SO3_HPP

#include <cmath>
#include <limits>

#include <Eigen/Core>

namespace rigidmotion::generated {

// Left Jacobian J_l(phi) of the exponential map of SO(3). Book eq. (so3-jl).
//
// phi : Eigen::Matrix<Scalar, 3, 1>
// out_J : Eigen::Matrix<Scalar, 3, 3>
//
// Guard: the bounds tested first hold. Returns false where the guard fails (no output is written),
// true when every output is written.
template <typename Scalar>
bool so3_left_jacobian(const Eigen::Matrix<Scalar, 3, 1>& phi,
    Eigen::Matrix<Scalar, 3, 3>& out_J) noexcept {
  static_assert(std::numeric_limits<Scalar>::digits >= std::numeric_limits<double>::digits &&
      std::numeric_limits<Scalar>::max_exponent >= std::numeric_limits<double>::max_exponent &&
      std::numeric_limits<Scalar>::min_exponent <= std::numeric_limits<double>::min_exponent,
      "so3_left_jacobian: its bounds are for double or wider");
  // inputs
  const Scalar phi_0 = phi(0);
  const Scalar phi_1 = phi(1);
  const Scalar phi_2 = phi(2);
  // guard
  const Scalar x0 = (phi_0*phi_0);
  const Scalar x1 = (phi_1*phi_1);
  const Scalar x2 = (phi_2*phi_2);
  const Scalar x3 = x1 + x2;
  const Scalar theta_sq = x0 + x3;
  if (!((theta_sq <= Scalar(1e+290)))) {
    return false;
  }
  // steps and common subexpressions
  const Scalar theta = std::sqrt(theta_sq);
  const bool x4 = (theta > Scalar(0.075));
  const Scalar x5 = (theta*theta);
  const bool x6 = (theta > Scalar(0.58));
  const Scalar a_x = (x4 ? theta : 1);
  const Scalar a = (x4 ?
      2*(std::sin((Scalar(1)/Scalar(2))*a_x)*std::sin((Scalar(1)/Scalar(2))*a_x))/(a_x*a_x) :
      Scalar(1)/Scalar(2) + x5*(x5*(Scalar(1)/Scalar(720) - (Scalar(1)/Scalar(40320))*x5) -
      Scalar(1)/Scalar(24)));
  const Scalar x7 = a*phi_2;
  const Scalar x8 = a*phi_1;
  const Scalar x10 = a*phi_0;
  const Scalar b_x = (x6 ? theta : 1);
  const Scalar b = (x6 ? (b_x - std::sin(b_x))/(b_x*b_x*b_x) : Scalar(1)/Scalar(6) +
      x5*(x5*(Scalar(1)/Scalar(5040) + x5*(x5*(Scalar(1)/Scalar(39916800) -
      (Scalar(1)/Scalar(6227020800))*x5) - Scalar(1)/Scalar(362880))) - Scalar(1)/Scalar(120)));
  const Scalar x9 = b*phi_0;
  // outputs
  out_J(0, 0) = 1 - b*x3;
  out_J(0, 1) = b*phi_0*phi_1 - x7;
  out_J(0, 2) = x8 + phi_2*x9;
  out_J(1, 0) = x7 + phi_1*x9;
  out_J(1, 1) = 1 + b*(0 - (x0 + x2));
  out_J(1, 2) = b*phi_1*phi_2 - x10;
  out_J(2, 0) = b*phi_0*phi_2 - x8;
  out_J(2, 1) = x10 + b*phi_1*phi_2;
  out_J(2, 2) = 1 + b*(0 - (x0 + x1));
  return true;
}

// Right Jacobian J_r(phi) = J_l(phi)^T. Book eq. (so3-jr).
//
// phi : Eigen::Matrix<Scalar, 3, 1>
// out_J : Eigen::Matrix<Scalar, 3, 3>
//
// Guard: the bounds tested first hold. Returns false where the guard fails (no output is written),
// true when every output is written.
template <typename Scalar>
bool so3_right_jacobian(const Eigen::Matrix<Scalar, 3, 1>& phi,
    Eigen::Matrix<Scalar, 3, 3>& out_J) noexcept {
  static_assert(std::numeric_limits<Scalar>::digits >= std::numeric_limits<double>::digits &&
      std::numeric_limits<Scalar>::max_exponent >= std::numeric_limits<double>::max_exponent &&
      std::numeric_limits<Scalar>::min_exponent <= std::numeric_limits<double>::min_exponent,
      "so3_right_jacobian: its bounds are for double or wider");
  // inputs
  const Scalar phi_0 = phi(0);
  const Scalar phi_1 = phi(1);
  const Scalar phi_2 = phi(2);
  // guard
  const Scalar x0 = (phi_0*phi_0);
  const Scalar x1 = (phi_1*phi_1);
  const Scalar x2 = (phi_2*phi_2);
  const Scalar x3 = x1 + x2;
  const Scalar theta_sq = x0 + x3;
  if (!((theta_sq <= Scalar(1e+290)))) {
    return false;
  }
  // steps and common subexpressions
  const Scalar theta = std::sqrt(theta_sq);
  const bool x4 = (theta > Scalar(0.075));
  const Scalar x5 = (theta*theta);
  const bool x6 = (theta > Scalar(0.58));
  const Scalar a_x = (x4 ? theta : 1);
  const Scalar a = (x4 ?
      2*(std::sin((Scalar(1)/Scalar(2))*a_x)*std::sin((Scalar(1)/Scalar(2))*a_x))/(a_x*a_x) :
      Scalar(1)/Scalar(2) + x5*(x5*(Scalar(1)/Scalar(720) - (Scalar(1)/Scalar(40320))*x5) -
      Scalar(1)/Scalar(24)));
  const Scalar x7 = a*phi_2;
  const Scalar x9 = a*phi_1;
  const Scalar x10 = a*phi_0;
  const Scalar b_x = (x6 ? theta : 1);
  const Scalar b = (x6 ? (b_x - std::sin(b_x))/(b_x*b_x*b_x) : Scalar(1)/Scalar(6) +
      x5*(x5*(Scalar(1)/Scalar(5040) + x5*(x5*(Scalar(1)/Scalar(39916800) -
      (Scalar(1)/Scalar(6227020800))*x5) - Scalar(1)/Scalar(362880))) - Scalar(1)/Scalar(120)));
  const Scalar x8 = b*phi_0;
  // outputs
  out_J(0, 0) = 1 - b*x3;
  out_J(0, 1) = x7 + phi_1*x8;
  out_J(0, 2) = b*phi_0*phi_2 - x9;
  out_J(1, 0) = b*phi_0*phi_1 - x7;
  out_J(1, 1) = 1 + b*(0 - (x0 + x2));
  out_J(1, 2) = x10 + b*phi_1*phi_2;
  out_J(2, 0) = x9 + phi_2*x8;
  out_J(2, 1) = b*phi_1*phi_2 - x10;
  out_J(2, 2) = 1 + b*(0 - (x0 + x1));
  return true;
}

// Inverse of the left Jacobian of SO(3). Book eq. (so3-jl-inv).
//
// phi : Eigen::Matrix<Scalar, 3, 1>
// out_J : Eigen::Matrix<Scalar, 3, 3>
//
// Guard: the bounds tested first hold. Returns false where the guard fails (no output is written),
// true when every output is written.
template <typename Scalar>
bool so3_left_jacobian_inv(const Eigen::Matrix<Scalar, 3, 1>& phi,
    Eigen::Matrix<Scalar, 3, 3>& out_J) noexcept {
  static_assert(std::numeric_limits<Scalar>::digits >= std::numeric_limits<double>::digits &&
      std::numeric_limits<Scalar>::max_exponent >= std::numeric_limits<double>::max_exponent &&
      std::numeric_limits<Scalar>::min_exponent <= std::numeric_limits<double>::min_exponent,
      "so3_left_jacobian_inv: its bounds are for double or wider");
  // inputs
  const Scalar phi_0 = phi(0);
  const Scalar phi_1 = phi(1);
  const Scalar phi_2 = phi(2);
  // guard
  const Scalar x0 = (phi_0*phi_0);
  const Scalar x1 = (phi_1*phi_1);
  const Scalar x2 = (phi_2*phi_2);
  const Scalar x3 = x1 + x2;
  const Scalar theta_sq = x0 + x3;
  if (!((theta_sq <= Scalar(1e+290)))) {
    return false;
  }
  // steps and common subexpressions
  const Scalar x7 = (Scalar(1)/Scalar(2))*phi_2;
  const Scalar x10 = (Scalar(1)/Scalar(2))*phi_1;
  const Scalar x12 = (Scalar(1)/Scalar(2))*phi_0;
  const Scalar theta = std::sqrt(theta_sq);
  const bool x4 = (theta > Scalar(0.5));
  const Scalar x6 = (theta*theta);
  const Scalar c_x = (x4 ? theta : 1);
  const Scalar x5 = (Scalar(1)/Scalar(2))*c_x;
  const Scalar c = (x4 ? (1 - x5*std::cos(x5)/std::sin(x5))/(c_x*c_x) : Scalar(1)/Scalar(12) +
      x6*(Scalar(1)/Scalar(720) + x6*(Scalar(1)/Scalar(30240) + x6*(Scalar(1)/Scalar(1209600) +
      x6*(Scalar(1)/Scalar(47900160) + (Scalar(691)/Scalar(1307674368000))*x6)))));
  const Scalar x8 = c*phi_0;
  const Scalar x9 = phi_1*x8;
  const Scalar x11 = phi_2*x8;
  const Scalar x13 = c*phi_1*phi_2;
  // outputs
  out_J(0, 0) = 1 - c*x3;
  out_J(0, 1) = x7 + x9;
  out_J(0, 2) = x11 - x10;
  out_J(1, 0) = x9 - x7;
  out_J(1, 1) = 1 + c*(0 - (x0 + x2));
  out_J(1, 2) = x12 + x13;
  out_J(2, 0) = x10 + x11;
  out_J(2, 1) = x13 - x12;
  out_J(2, 2) = 1 + c*(0 - (x0 + x1));
  return true;
}

// Inverse of the right Jacobian of SO(3). Book eq. (so3-jr-inv).
//
// phi : Eigen::Matrix<Scalar, 3, 1>
// out_J : Eigen::Matrix<Scalar, 3, 3>
//
// Guard: the bounds tested first hold. Returns false where the guard fails (no output is written),
// true when every output is written.
template <typename Scalar>
bool so3_right_jacobian_inv(const Eigen::Matrix<Scalar, 3, 1>& phi,
    Eigen::Matrix<Scalar, 3, 3>& out_J) noexcept {
  static_assert(std::numeric_limits<Scalar>::digits >= std::numeric_limits<double>::digits &&
      std::numeric_limits<Scalar>::max_exponent >= std::numeric_limits<double>::max_exponent &&
      std::numeric_limits<Scalar>::min_exponent <= std::numeric_limits<double>::min_exponent,
      "so3_right_jacobian_inv: its bounds are for double or wider");
  // inputs
  const Scalar phi_0 = phi(0);
  const Scalar phi_1 = phi(1);
  const Scalar phi_2 = phi(2);
  // guard
  const Scalar x0 = (phi_0*phi_0);
  const Scalar x1 = (phi_1*phi_1);
  const Scalar x2 = (phi_2*phi_2);
  const Scalar x3 = x1 + x2;
  const Scalar theta_sq = x0 + x3;
  if (!((theta_sq <= Scalar(1e+290)))) {
    return false;
  }
  // steps and common subexpressions
  const Scalar x7 = (Scalar(1)/Scalar(2))*phi_2;
  const Scalar x10 = (Scalar(1)/Scalar(2))*phi_1;
  const Scalar x12 = (Scalar(1)/Scalar(2))*phi_0;
  const Scalar theta = std::sqrt(theta_sq);
  const bool x4 = (theta > Scalar(0.5));
  const Scalar x6 = (theta*theta);
  const Scalar c_x = (x4 ? theta : 1);
  const Scalar x5 = (Scalar(1)/Scalar(2))*c_x;
  const Scalar c = (x4 ? (1 - x5*std::cos(x5)/std::sin(x5))/(c_x*c_x) : Scalar(1)/Scalar(12) +
      x6*(Scalar(1)/Scalar(720) + x6*(Scalar(1)/Scalar(30240) + x6*(Scalar(1)/Scalar(1209600) +
      x6*(Scalar(1)/Scalar(47900160) + (Scalar(691)/Scalar(1307674368000))*x6)))));
  const Scalar x8 = c*phi_0;
  const Scalar x9 = phi_1*x8;
  const Scalar x11 = phi_2*x8;
  const Scalar x13 = c*phi_1*phi_2;
  // outputs
  out_J(0, 0) = 1 - c*x3;
  out_J(0, 1) = x9 - x7;
  out_J(0, 2) = x10 + x11;
  out_J(1, 0) = x7 + x9;
  out_J(1, 1) = 1 + c*(0 - (x0 + x2));
  out_J(1, 2) = x13 - x12;
  out_J(2, 0) = x11 - x10;
  out_J(2, 1) = x12 + x13;
  out_J(2, 2) = 1 + c*(0 - (x0 + x1));
  return true;
}

}  // namespace rigidmotion::generated

#endif  // RIGIDMOTION_SO3_HPP
