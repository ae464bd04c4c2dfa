// Generated from book/lie_se3.ipynb by rigidmotion.codegen — do not edit.
// Regenerate with `make export` after changing the notebook.
//
// Poses as a Lie group: SE(3) (the book's own results).
//
// The kernels of rigidmotion._generated.se3, derived in book/lie_se3.ipynb, printed from the same
// common-subexpression-eliminated scalar expressions, as function templates on the scalar type in
// the namespace rigidmotion::generated. A vector item is an Eigen::Matrix<Scalar, n, 1> (a
// quaternion [w, x, y, z], scalar first), a matrix item an Eigen::Matrix<Scalar, n, m>; outputs are
// written through the references out_<name>, and may be the same objects as inputs. A guarded
// kernel returns true when every output is written, and false, writing nothing, when its guard
// refuses the item (non-finite input, or outside the range where the closed form is valid); its
// bounds are those of rigidmotion.numerics, for double.
#ifndef RIGIDMOTION_SE3_HPP
#define RIGIDMOTION_SE3_HPP

#include <cmath>
#include <limits>

#include <Eigen/Core>

namespace rigidmotion::generated {

// The 4x4 twist matrix xi^ of the twist xi = [rho, phi]. Book eq. (se3-hat).
//
// xi : Eigen::Matrix<Scalar, 6, 1>
// out_X : Eigen::Matrix<Scalar, 4, 4>
template <typename Scalar>
void se3_hat(const Eigen::Matrix<Scalar, 6, 1>& xi, Eigen::Matrix<Scalar, 4, 4>& out_X) noexcept {
  // inputs
  const Scalar xi_0 = xi(0);
  const Scalar xi_1 = xi(1);
  const Scalar xi_2 = xi(2);
  const Scalar xi_3 = xi(3);
  const Scalar xi_4 = xi(4);
  const Scalar xi_5 = xi(5);
  // outputs
  out_X(0, 0) = 0;
  out_X(0, 1) = -xi_5;
  out_X(0, 2) = xi_4;
  out_X(0, 3) = xi_0;
  out_X(1, 0) = xi_5;
  out_X(1, 1) = 0;
  out_X(1, 2) = -xi_3;
  out_X(1, 3) = xi_1;
  out_X(2, 0) = -xi_4;
  out_X(2, 1) = xi_3;
  out_X(2, 2) = 0;
  out_X(2, 3) = xi_2;
  out_X(3, 0) = 0;
  out_X(3, 1) = 0;
  out_X(3, 2) = 0;
  out_X(3, 3) = 0;
}

// The twist [rho, phi] of a 4x4 twist matrix (skew part of the rotation block). Book eq. (se3-hat).
//
// X : Eigen::Matrix<Scalar, 4, 4>
// out_xi : Eigen::Matrix<Scalar, 6, 1>
template <typename Scalar>
void se3_vee(const Eigen::Matrix<Scalar, 4, 4>& X, Eigen::Matrix<Scalar, 6, 1>& out_xi) noexcept {
  // inputs
  const Scalar X_01 = X(0, 1);
  const Scalar X_02 = X(0, 2);
  const Scalar X_03 = X(0, 3);
  const Scalar X_10 = X(1, 0);
  const Scalar X_12 = X(1, 2);
  const Scalar X_13 = X(1, 3);
  const Scalar X_20 = X(2, 0);
  const Scalar X_21 = X(2, 1);
  const Scalar X_23 = X(2, 3);
  // outputs
  out_xi(0) = X_03;
  out_xi(1) = X_13;
  out_xi(2) = X_23;
  out_xi(3) = (Scalar(1)/Scalar(2))*X_21 - (Scalar(1)/Scalar(2))*X_12;
  out_xi(4) = (Scalar(1)/Scalar(2))*X_02 - (Scalar(1)/Scalar(2))*X_20;
  out_xi(5) = (Scalar(1)/Scalar(2))*X_10 - (Scalar(1)/Scalar(2))*X_01;
}

// The pose exp(xi^) = [[R, V rho], [0, 1]] of a twist xi = [rho, phi]. Book eq. (se3-exp), (se3-v).
//
// xi : Eigen::Matrix<Scalar, 6, 1>
// out_T : Eigen::Matrix<Scalar, 4, 4>
//
// Guard: the bounds tested first hold. Returns false where the guard fails (no output is written),
// true when every output is written.
template <typename Scalar>
bool se3_exp(const Eigen::Matrix<Scalar, 6, 1>& xi, Eigen::Matrix<Scalar, 4, 4>& out_T) noexcept {
  static_assert(std::numeric_limits<Scalar>::digits >= std::numeric_limits<double>::digits &&
      std::numeric_limits<Scalar>::max_exponent >= std::numeric_limits<double>::max_exponent &&
      std::numeric_limits<Scalar>::min_exponent <= std::numeric_limits<double>::min_exponent,
      "se3_exp: its bounds are for double or wider");
  // inputs
  const Scalar xi_0 = xi(0);
  const Scalar xi_1 = xi(1);
  const Scalar xi_2 = xi(2);
  const Scalar xi_3 = xi(3);
  const Scalar xi_4 = xi(4);
  const Scalar xi_5 = xi(5);
  // guard
  const Scalar x0 = (xi_3*xi_3);
  const Scalar x1 = (xi_4*xi_4);
  const Scalar x2 = (xi_5*xi_5);
  const Scalar x3 = x1 + x2;
  const Scalar theta_sq = x0 + x3;
  const Scalar rho_sq = (xi_0*xi_0) + (xi_1*xi_1) + (xi_2*xi_2);
  if (!(((rho_sq <= Scalar(1e+290)) && (theta_sq <= Scalar(1e+290)) && (rho_sq*(theta_sq*theta_sq)
      <= Scalar(1e+290))))) {
    return false;
  }
  // steps and common subexpressions
  const Scalar x8 = -x3;
  const Scalar x16 = 0 - (x0 + x2);
  const Scalar x20 = 0 - (x0 + x1);
  const Scalar theta = std::sqrt(theta_sq);
  const bool x4 = (theta > Scalar(4.5e-08));
  const bool x5 = (theta > Scalar(8.2e-08));
  const bool x6 = (theta > Scalar(0.88));
  const Scalar x7 = (theta*theta);
  const Scalar sin_a_x = (x4 ? theta : 1);
  const Scalar sin_a = (x4 ? std::sin(sin_a_x)/sin_a_x : 1);
  const Scalar x9 = sin_a*xi_5;
  const Scalar x12 = sin_a*xi_4;
  const Scalar x17 = sin_a*xi_3;
  const Scalar cos_b_x = (x5 ? theta : 1);
  const Scalar cos_b = (x5 ? 2*(std::sin((Scalar(1)/Scalar(2))*cos_b_x)*std::sin((Scalar(1)/
      Scalar(2))*cos_b_x))/(cos_b_x*cos_b_x) : Scalar(1)/Scalar(2));
  const Scalar x10 = cos_b*xi_4;
  const Scalar x11 = x10*xi_3;
  const Scalar x13 = cos_b*xi_5;
  const Scalar x14 = x13*xi_3;
  const Scalar x18 = x13*xi_4;
  const Scalar x19 = cos_b*xi_3;
  const Scalar v_c_x = (x6 ? theta : 1);
  const Scalar v_c = (x6 ? (v_c_x - std::sin(v_c_x))/(v_c_x*v_c_x*v_c_x) : Scalar(1)/Scalar(6) +
      x7*(x7*(Scalar(1)/Scalar(5040) + x7*(x7*(Scalar(1)/Scalar(39916800) +
      x7*((Scalar(1)/Scalar(1307674368000))*x7 - Scalar(1)/Scalar(6227020800))) -
      Scalar(1)/Scalar(362880))) - Scalar(1)/Scalar(120)));
  const Scalar x15 = v_c*xi_3;
  // outputs
  out_T(0, 0) = 1 + cos_b*x8;
  out_T(0, 1) = x11 - x9;
  out_T(0, 2) = x12 + x14;
  out_T(0, 3) = xi_0*(1 + v_c*x8) + xi_1*(v_c*xi_3*xi_4 - x13) + xi_2*(x10 + x15*xi_5);
  out_T(1, 0) = x11 + x9;
  out_T(1, 1) = 1 + cos_b*x16;
  out_T(1, 2) = x18 - x17;
  out_T(1, 3) = xi_0*(x13 + x15*xi_4) + xi_1*(1 + v_c*x16) + xi_2*(v_c*xi_4*xi_5 - x19);
  out_T(2, 0) = x14 - x12;
  out_T(2, 1) = x17 + x18;
  out_T(2, 2) = 1 + cos_b*x20;
  out_T(2, 3) = xi_0*(v_c*xi_3*xi_5 - x10) + xi_1*(x19 + v_c*xi_4*xi_5) + xi_2*(1 + v_c*x20);
  out_T(3, 0) = 0;
  out_T(3, 1) = 0;
  out_T(3, 2) = 0;
  out_T(3, 3) = 1;
  return true;
}

// The twist [V^-1 t, phi] of the pose with rotation vector phi and translation t. Book eq.
// (se3-vinv).
//
// phi : Eigen::Matrix<Scalar, 3, 1>
// t : Eigen::Matrix<Scalar, 3, 1>
// out_xi : Eigen::Matrix<Scalar, 6, 1>
//
// Guard: the bounds tested first hold. Returns false where the guard fails (no output is written),
// true when every output is written.
template <typename Scalar>
bool se3_log_of(const Eigen::Matrix<Scalar, 3, 1>& phi, const Eigen::Matrix<Scalar, 3, 1>& t,
    Eigen::Matrix<Scalar, 6, 1>& out_xi) noexcept {
  static_assert(std::numeric_limits<Scalar>::digits >= std::numeric_limits<double>::digits &&
      std::numeric_limits<Scalar>::max_exponent >= std::numeric_limits<double>::max_exponent &&
      std::numeric_limits<Scalar>::min_exponent <= std::numeric_limits<double>::min_exponent,
      "se3_log_of: its bounds are for double or wider");
  // inputs
  const Scalar phi_0 = phi(0);
  const Scalar phi_1 = phi(1);
  const Scalar phi_2 = phi(2);
  const Scalar t_0 = t(0);
  const Scalar t_1 = t(1);
  const Scalar t_2 = t(2);
  // guard
  const Scalar x0 = (phi_0*phi_0);
  const Scalar x1 = (phi_1*phi_1);
  const Scalar x2 = (phi_2*phi_2);
  const Scalar x3 = x1 + x2;
  const Scalar theta_sq = x0 + x3;
  const Scalar rho_sq = (t_0*t_0) + (t_1*t_1) + (t_2*t_2);
  if (!(((rho_sq <= Scalar(1e+290)) && (theta_sq <= Scalar(1e+290))))) {
    return false;
  }
  // steps and common subexpressions
  const Scalar x7 = (Scalar(1)/Scalar(2))*t_2;
  const Scalar x8 = (Scalar(1)/Scalar(2))*phi_2;
  const Scalar x10 = phi_0*phi_1;
  const Scalar theta = std::sqrt(theta_sq);
  const bool x4 = (theta > Scalar(1.6));
  const Scalar x6 = (theta*theta);
  const Scalar vinv_d_x = (x4 ? theta : 1);
  const Scalar x5 = (Scalar(1)/Scalar(2))*vinv_d_x;
  const Scalar vinv_d = (x4 ? (1 - x5*std::cos(x5)/std::sin(x5))/(vinv_d_x*vinv_d_x) :
      Scalar(1)/Scalar(12) + x6*(Scalar(1)/Scalar(720) + x6*(Scalar(1)/Scalar(30240) +
      x6*(Scalar(1)/Scalar(1209600) + x6*(Scalar(1)/Scalar(47900160) +
      x6*(Scalar(691)/Scalar(1307674368000) + x6*(Scalar(1)/Scalar(74724249600) +
      x6*(Scalar(3.3896802963225827e-13) + x6*(Scalar(8.586062056277845e-15) +
      x6*(Scalar(2.174868698558062e-16) + x6*(Scalar(5.5090028283602295e-18) +
      (Scalar(1.3954464685812522e-19))*x6)))))))))));
  const Scalar x9 = t_1*vinv_d;
  const Scalar x11 = t_2*vinv_d;
  const Scalar x12 = phi_2*x11;
  const Scalar x13 = t_0*vinv_d;
  // outputs
  out_xi(0) = t_0 + x10*x9 + phi_0*x12 + t_1*x8 - x13*x3 - phi_1*x7;
  out_xi(1) = t_1 + x10*x13 + phi_1*x12 + phi_0*x7 + x9*(0 - (x0 + x2)) - t_0*x8;
  out_xi(2) = t_2 + x11*(0 - (x0 + x1)) + (Scalar(1)/Scalar(2))*phi_1*t_0 + phi_0*phi_2*x13 +
      phi_1*phi_2*x9 - (Scalar(1)/Scalar(2))*phi_0*t_1;
  out_xi(3) = phi_0;
  out_xi(4) = phi_1;
  out_xi(5) = phi_2;
  return true;
}

// The 6x6 adjoint [[R, t^ R], [0, R]] of a pose. Book eq. (se3-adjoint).
//
// R : Eigen::Matrix<Scalar, 3, 3>
// t : Eigen::Matrix<Scalar, 3, 1>
// out_Ad : Eigen::Matrix<Scalar, 6, 6>
template <typename Scalar>
void se3_adjoint(const Eigen::Matrix<Scalar, 3, 3>& R, const Eigen::Matrix<Scalar, 3, 1>& t,
    Eigen::Matrix<Scalar, 6, 6>& out_Ad) noexcept {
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
  const Scalar t_0 = t(0);
  const Scalar t_1 = t(1);
  const Scalar t_2 = t(2);
  // outputs
  out_Ad(0, 0) = R_00;
  out_Ad(0, 1) = R_01;
  out_Ad(0, 2) = R_02;
  out_Ad(0, 3) = R_20*t_1 - R_10*t_2;
  out_Ad(0, 4) = R_21*t_1 - R_11*t_2;
  out_Ad(0, 5) = R_22*t_1 - R_12*t_2;
  out_Ad(1, 0) = R_10;
  out_Ad(1, 1) = R_11;
  out_Ad(1, 2) = R_12;
  out_Ad(1, 3) = R_00*t_2 - R_20*t_0;
  out_Ad(1, 4) = R_01*t_2 - R_21*t_0;
  out_Ad(1, 5) = R_02*t_2 - R_22*t_0;
  out_Ad(2, 0) = R_20;
  out_Ad(2, 1) = R_21;
  out_Ad(2, 2) = R_22;
  out_Ad(2, 3) = R_10*t_0 - R_00*t_1;
  out_Ad(2, 4) = R_11*t_0 - R_01*t_1;
  out_Ad(2, 5) = R_12*t_0 - R_02*t_1;
  out_Ad(3, 0) = 0;
  out_Ad(3, 1) = 0;
  out_Ad(3, 2) = 0;
  out_Ad(3, 3) = R_00;
  out_Ad(3, 4) = R_01;
  out_Ad(3, 5) = R_02;
  out_Ad(4, 0) = 0;
  out_Ad(4, 1) = 0;
  out_Ad(4, 2) = 0;
  out_Ad(4, 3) = R_10;
  out_Ad(4, 4) = R_11;
  out_Ad(4, 5) = R_12;
  out_Ad(5, 0) = 0;
  out_Ad(5, 1) = 0;
  out_Ad(5, 2) = 0;
  out_Ad(5, 3) = R_20;
  out_Ad(5, 4) = R_21;
  out_Ad(5, 5) = R_22;
}

// The 6x6 left Jacobian [[J, Q], [0, J]] of a twist xi = [rho, phi]. Book eq. (se3-q).
//
// xi : Eigen::Matrix<Scalar, 6, 1>
// out_J : Eigen::Matrix<Scalar, 6, 6>
//
// Guard: the bounds tested first hold. Returns false where the guard fails (no output is written),
// true when every output is written.
template <typename Scalar>
bool se3_left_jacobian(const Eigen::Matrix<Scalar, 6, 1>& xi,
    Eigen::Matrix<Scalar, 6, 6>& out_J) noexcept {
  static_assert(std::numeric_limits<Scalar>::digits >= std::numeric_limits<double>::digits &&
      std::numeric_limits<Scalar>::max_exponent >= std::numeric_limits<double>::max_exponent &&
      std::numeric_limits<Scalar>::min_exponent <= std::numeric_limits<double>::min_exponent,
      "se3_left_jacobian: its bounds are for double or wider");
  // inputs
  const Scalar xi_0 = xi(0);
  const Scalar xi_1 = xi(1);
  const Scalar xi_2 = xi(2);
  const Scalar xi_3 = xi(3);
  const Scalar xi_4 = xi(4);
  const Scalar xi_5 = xi(5);
  // guard
  const Scalar x0 = (xi_3*xi_3);
  const Scalar x1 = (xi_4*xi_4);
  const Scalar x2 = (xi_5*xi_5);
  const Scalar x3 = x1 + x2;
  const Scalar theta_sq = x0 + x3;
  const Scalar rho_sq = (xi_0*xi_0) + (xi_1*xi_1) + (xi_2*xi_2);
  if (!(((rho_sq <= Scalar(1e+290)) && (theta_sq <= Scalar(1e+290)) &&
      (rho_sq*(theta_sq*theta_sq*theta_sq) <= Scalar(1e+290))))) {
    return false;
  }
  // steps and common subexpressions
  const Scalar x9 = -x3;
  const Scalar x16 = xi_1*xi_4;
  const Scalar x17 = 2*x16;
  const Scalar x18 = xi_2*xi_5;
  const Scalar x19 = 2*x18;
  const Scalar x20 = xi_0*xi_4;
  const Scalar x21 = x20*xi_3;
  const Scalar x22 = 0 - (x16 + x18);
  const Scalar x23 = x22*xi_4 - x21;
  const Scalar x24 = xi_0*xi_5;
  const Scalar x25 = x24*xi_3;
  const Scalar x26 = x22*xi_5;
  const Scalar x27 = x25 - x26;
  const Scalar x28 = x9*xi_1 - x21;
  const Scalar x29 = x9*xi_2;
  const Scalar x30 = x25 - x29;
  const Scalar x31 = (Scalar(1)/Scalar(2))*xi_2;
  const Scalar x32 = xi_1*xi_3;
  const Scalar x33 = x20 + x32;
  const Scalar x34 = 3*x16;
  const Scalar x35 = 3*x18;
  const Scalar x36 = 0 - (x34 + x35);
  const Scalar x37 = x32*xi_5;
  const Scalar x38 = xi_2*xi_3;
  const Scalar x39 = -x38*xi_4;
  const Scalar x40 = 0 - (x37 + x39);
  const Scalar x41 = (Scalar(1)/Scalar(2))*xi_1;
  const Scalar x42 = x22*xi_4;
  const Scalar x43 = x24 + x38;
  const Scalar x45 = 0 - (x0 + x2);
  const Scalar x49 = xi_0*xi_3;
  const Scalar x50 = 0 - (x18 + x49);
  const Scalar x51 = x50*xi_5;
  const Scalar x52 = x16*xi_5;
  const Scalar x53 = 3*x49;
  const Scalar x54 = 0 - (x35 + x53);
  const Scalar x55 = x20*xi_5;
  const Scalar x56 = x39 + x55;
  const Scalar x57 = x50*xi_3;
  const Scalar x58 = x16*xi_3 - x57;
  const Scalar x59 = x45*xi_0;
  const Scalar x60 = xi_1*xi_3*xi_4 - x59;
  const Scalar x61 = 2*x49;
  const Scalar x62 = x50*xi_5 - x52;
  const Scalar x63 = x45*xi_2 - x52;
  const Scalar x64 = (Scalar(1)/Scalar(2))*xi_0;
  const Scalar x65 = xi_1*xi_5 + xi_2*xi_4;
  const Scalar x68 = 0 - (x0 + x1);
  const Scalar x70 = 0 - (x16 + x49);
  const Scalar x71 = x70*xi_4;
  const Scalar x72 = x18*xi_4 - x71;
  const Scalar x73 = 0 - (x34 + x53);
  const Scalar x74 = x68*xi_1;
  const Scalar x75 = x37 - x55;
  const Scalar x76 = x18*xi_3;
  const Scalar x77 = x70*xi_3 - x76;
  const Scalar x78 = -x76;
  const Scalar x79 = x68*xi_0;
  const Scalar x80 = x78 + x79;
  const Scalar x81 = x70*xi_3;
  const Scalar x82 = xi_2*xi_4*xi_5 - x74;
  const Scalar theta = std::sqrt(theta_sq);
  const bool x4 = (theta > Scalar(8.2e-08));
  const bool x5 = (theta > Scalar(0.88));
  const Scalar x6 = (theta*theta);
  const bool x7 = (theta > Scalar(1.9));
  const bool x8 = (theta > Scalar(2.8));
  const Scalar cos_b_x = (x4 ? theta : 1);
  const Scalar cos_b = (x4 ? 2*(std::sin((Scalar(1)/Scalar(2))*cos_b_x)*std::sin((Scalar(1)/
      Scalar(2))*cos_b_x))/(cos_b_x*cos_b_x) : Scalar(1)/Scalar(2));
  const Scalar x11 = cos_b*xi_5;
  const Scalar x13 = cos_b*xi_4;
  const Scalar x47 = cos_b*xi_3;
  const Scalar v_c_x = (x5 ? theta : 1);
  const Scalar v_c = (x5 ? (v_c_x - std::sin(v_c_x))/(v_c_x*v_c_x*v_c_x) : Scalar(1)/Scalar(6) +
      x6*(x6*(Scalar(1)/Scalar(5040) + x6*(x6*(Scalar(1)/Scalar(39916800) +
      x6*((Scalar(1)/Scalar(1307674368000))*x6 - Scalar(1)/Scalar(6227020800))) -
      Scalar(1)/Scalar(362880))) - Scalar(1)/Scalar(120)));
  const Scalar x10 = 1 + v_c*x9;
  const Scalar x12 = v_c*xi_3*xi_4 - x11;
  const Scalar x14 = v_c*xi_3;
  const Scalar x15 = x13 + x14*xi_5;
  const Scalar x44 = x11 + x14*xi_4;
  const Scalar x46 = 1 + v_c*x45;
  const Scalar x48 = v_c*xi_4*xi_5 - x47;
  const Scalar x66 = v_c*xi_3*xi_5 - x13;
  const Scalar x67 = x47 + v_c*xi_4*xi_5;
  const Scalar x69 = 1 + v_c*x68;
  const Scalar q_c2_x = (x7 ? theta : 1);
  const Scalar q_c2 = (x7 ? (Scalar(1)/Scalar(2))*((q_c2_x*q_c2_x) + 2*std::cos(q_c2_x) -
      2)/(q_c2_x*q_c2_x*q_c2_x*q_c2_x) : Scalar(1)/Scalar(24) + x6*(x6*(Scalar(1)/Scalar(40320) +
      x6*(x6*(Scalar(1)/Scalar(479001600) + x6*(x6*(Scalar(1)/Scalar(20922789888000) +
      x6*((Scalar(4.110317623312165e-19))*x6 - Scalar(1)/Scalar(6402373705728000))) -
      Scalar(1)/Scalar(87178291200))) - Scalar(1)/Scalar(3628800))) - Scalar(1)/Scalar(720)));
  const Scalar q_c3_x = (x8 ? theta : 1);
  const Scalar q_c3 = (x8 ? (Scalar(1)/Scalar(2))*(2*q_c3_x + q_c3_x*std::cos(q_c3_x) -
      3*std::sin(q_c3_x))/std::pow(q_c3_x, 5) : Scalar(1)/Scalar(120) +
      x6*(x6*(Scalar(1)/Scalar(120960) + x6*(x6*(Scalar(1)/Scalar(1245404160) +
      x6*(x6*(Scalar(1)/Scalar(50812489728000) + x6*(x6*(Scalar(1.7615646957052136e-19) +
      x6*((Scalar(7.091645312822921e-25))*x6 - Scalar(3.868170170630684e-22))) -
      Scalar(6.576508197299464e-17))) - Scalar(1)/Scalar(217945728000))) -
      Scalar(1)/Scalar(9979200))) - Scalar(1)/Scalar(2520)));
  // outputs
  out_J(0, 0) = x10;
  out_J(0, 1) = x12;
  out_J(0, 2) = x15;
  out_J(0, 3) = q_c3*(x27*xi_5 + x30*xi_5 - x23*xi_4 - x28*xi_4) + v_c*(0 - (x17 + x19));
  out_J(0, 4) = q_c2*(x0*xi_2 + x36*xi_5 - x26 - x29 - 2*x25) + q_c3*(x23*xi_3 + x28*xi_3 -
      x40*xi_5) + v_c*(x27 + x33) - x31;
  out_J(0, 5) = x41 + q_c2*(x42 + 2*x21 + x9*xi_1 - x0*xi_1 - x36*xi_4) + q_c3*(x40*xi_4 - x27*xi_3
      - x30*xi_3) + v_c*(x42 + x43 - x21);
  out_J(1, 0) = x44;
  out_J(1, 1) = x46;
  out_J(1, 2) = x48;
  out_J(1, 3) = x31 + q_c2*(x51 + x17*xi_5 + x45*xi_2 - x1*xi_2 - x54*xi_5) + q_c3*(x56*xi_5 -
      x58*xi_4 - x60*xi_4) + v_c*(x33 + x51 - x52);
  out_J(1, 4) = q_c3*(x58*xi_3 + x60*xi_3 - x62*xi_5 - x63*xi_5) + v_c*(0 - (x19 + x61));
  out_J(1, 5) = q_c2*(x1*xi_0 + x54*xi_3 - x57 - x59 - x17*xi_3) + q_c3*(x62*xi_4 + x63*xi_4 -
      x56*xi_3) + v_c*(x58 + x65) - x64;
  out_J(2, 0) = x66;
  out_J(2, 1) = x67;
  out_J(2, 2) = x69;
  out_J(2, 3) = q_c2*(x2*xi_1 + x73*xi_4 - x71 - x74 - x19*xi_4) + q_c3*(x77*xi_5 + x80*xi_5 -
      x75*xi_4) + v_c*(x43 + x72) - x41;
  out_J(2, 4) = x64 + q_c2*(x79 + x81 + x19*xi_3 - x2*xi_0 - x73*xi_3) + q_c3*(x75*xi_3 - x72*xi_5 -
      x82*xi_5) + v_c*(x65 + x78 + x81);
  out_J(2, 5) = q_c3*(x72*xi_4 + x82*xi_4 - x77*xi_3 - x80*xi_3) + v_c*(0 - (x17 + x61));
  out_J(3, 0) = 0;
  out_J(3, 1) = 0;
  out_J(3, 2) = 0;
  out_J(3, 3) = x10;
  out_J(3, 4) = x12;
  out_J(3, 5) = x15;
  out_J(4, 0) = 0;
  out_J(4, 1) = 0;
  out_J(4, 2) = 0;
  out_J(4, 3) = x44;
  out_J(4, 4) = x46;
  out_J(4, 5) = x48;
  out_J(5, 0) = 0;
  out_J(5, 1) = 0;
  out_J(5, 2) = 0;
  out_J(5, 3) = x66;
  out_J(5, 4) = x67;
  out_J(5, 5) = x69;
  return true;
}

}  // namespace rigidmotion::generated

#endif  // RIGIDMOTION_SE3_HPP
