// Generated from book/quaternion_lie.ipynb by rigidmotion.codegen — do not edit.
// Regenerate with `make export` after changing the notebook.
//
// Unit quaternions: exponential, logarithm, interpolation and integration (the book's own results).
//
// The kernels of rigidmotion._generated.quaternion_lie, derived in book/quaternion_lie.ipynb,
// printed from the same common-subexpression-eliminated scalar expressions, as function templates
// on the scalar type in the namespace rigidmotion::generated. A vector item is an
// Eigen::Matrix<Scalar, n, 1> (a quaternion [w, x, y, z], scalar first), a matrix item an
// Eigen::Matrix<Scalar, n, m>; outputs are written through the references out_<name>, and may be
// the same objects as inputs. A guarded kernel returns true when every output is written, and
// false, writing nothing, when its guard refuses the item (non-finite input, or outside the range
// where the closed form is valid); its bounds are those of rigidmotion.numerics, for double.
#ifndef RIGIDMOTION_QUATERNION_LIE_HPP
#define RIGIDMOTION_QUATERNION_LIE_HPP

#include <cmath>
#include <limits>

#include <Eigen/Core>

namespace rigidmotion::generated {

// Unit quaternion exp([0, v/2]) of the rotation vector v. Book eq. (ql-exp-rotvec).
//
// v : Eigen::Matrix<Scalar, 3, 1>
// out_q : Eigen::Matrix<Scalar, 4, 1>
//
// Guard: the bounds tested first hold. Returns false where the guard fails (no output is written),
// true when every output is written.
template <typename Scalar>
bool quat_exp(const Eigen::Matrix<Scalar, 3, 1>& v, Eigen::Matrix<Scalar, 4, 1>& out_q) noexcept {
  static_assert(std::numeric_limits<Scalar>::digits >= std::numeric_limits<double>::digits &&
      std::numeric_limits<Scalar>::max_exponent >= std::numeric_limits<double>::max_exponent &&
      std::numeric_limits<Scalar>::min_exponent <= std::numeric_limits<double>::min_exponent,
      "quat_exp: its bounds are for double or wider");
  // inputs
  const Scalar v_0 = v(0);
  const Scalar v_1 = v(1);
  const Scalar v_2 = v(2);
  // guard
  const Scalar theta_sq = (v_0*v_0) + (v_1*v_1) + (v_2*v_2);
  if (!((theta_sq <= Scalar(1e+290)))) {
    return false;
  }
  // steps and common subexpressions
  const Scalar theta = std::sqrt(theta_sq);
  const bool x0 = (theta > Scalar(0.022));
  const Scalar x1 = (theta*theta);
  const Scalar k_x = (x0 ? theta : 1);
  const Scalar k = (x0 ? std::sin((Scalar(1)/Scalar(2))*k_x)/k_x : Scalar(1)/Scalar(2) +
      x1*((Scalar(1)/Scalar(3840))*x1 - Scalar(1)/Scalar(48)));
  // outputs
  out_q(0) = std::cos((Scalar(1)/Scalar(2))*theta);
  out_q(1) = k*v_0;
  out_q(2) = k*v_1;
  out_q(3) = k*v_2;
  return true;
}

// Rotation vector of the quaternion q / |q|, angle in [0, pi]. Book eq. (ql-log).
//
// q : Eigen::Matrix<Scalar, 4, 1>
// out_v : Eigen::Matrix<Scalar, 3, 1>
//
// Guard: the bounds tested first hold. Returns false where the guard fails (no output is written),
// true when every output is written.
template <typename Scalar>
bool quat_log(const Eigen::Matrix<Scalar, 4, 1>& q, Eigen::Matrix<Scalar, 3, 1>& out_v) noexcept {
  static_assert(std::numeric_limits<Scalar>::digits >= std::numeric_limits<double>::digits &&
      std::numeric_limits<Scalar>::max_exponent >= std::numeric_limits<double>::max_exponent &&
      std::numeric_limits<Scalar>::min_exponent <= std::numeric_limits<double>::min_exponent,
      "quat_log: its bounds are for double or wider");
  // inputs
  const Scalar q_0 = q(0);
  const Scalar q_1 = q(1);
  const Scalar q_2 = q(2);
  const Scalar q_3 = q(3);
  // guard
  const Scalar x0 = (q_1*q_1) + (q_2*q_2) + (q_3*q_3);
  const Scalar n_sq = x0 + (q_0*q_0);
  if (!(((n_sq >= Scalar(1e-280)) && (n_sq <= Scalar(1e+290))))) {
    return false;
  }
  // steps and common subexpressions
  const Scalar n = std::sqrt(n_sq);
  const Scalar x1 = (1/n);
  const Scalar sigma = ((q_0 < 0) ? -1 : 1);
  const Scalar x2 = sigma*x1;
  const Scalar c = q_0*x2;
  const Scalar s = std::sqrt(x0)*x1;
  const bool x3 = (s > Scalar(0.0044));
  const Scalar x4 = (s*s);
  const Scalar f_x = (x3 ? s : 1);
  const Scalar f = (x3 ? 2*std::atan2(f_x, c)/f_x : 2 + x4*(Scalar(1)/Scalar(3) +
      (Scalar(3)/Scalar(20))*x4));
  const Scalar x5 = f*x2;
  // outputs
  out_v(0) = q_1*x5;
  out_v(1) = q_2*x5;
  out_v(2) = q_3*x5;
  return true;
}

// Shortest-path spherical linear interpolation of q0 / |q0| and q1 / |q1| at t. Book eq.
// (ql-slerp-closed), (ql-slerp-angle), (ql-slerp-sinc).
//
// q0 : Eigen::Matrix<Scalar, 4, 1>
// q1 : Eigen::Matrix<Scalar, 4, 1>
// t : Scalar
// out_q : Eigen::Matrix<Scalar, 4, 1>
//
// Guard: the bounds tested first hold. Returns false where the guard fails (no output is written),
// true when every output is written.
template <typename Scalar>
bool quat_slerp(const Eigen::Matrix<Scalar, 4, 1>& q0, const Eigen::Matrix<Scalar, 4, 1>& q1,
    const Scalar t, Eigen::Matrix<Scalar, 4, 1>& out_q) noexcept {
  static_assert(std::numeric_limits<Scalar>::digits >= std::numeric_limits<double>::digits &&
      std::numeric_limits<Scalar>::max_exponent >= std::numeric_limits<double>::max_exponent &&
      std::numeric_limits<Scalar>::min_exponent <= std::numeric_limits<double>::min_exponent,
      "quat_slerp: its bounds are for double or wider");
  // inputs
  const Scalar q0_0 = q0(0);
  const Scalar q0_1 = q0(1);
  const Scalar q0_2 = q0(2);
  const Scalar q0_3 = q0(3);
  const Scalar q1_0 = q1(0);
  const Scalar q1_1 = q1(1);
  const Scalar q1_2 = q1(2);
  const Scalar q1_3 = q1(3);
  // guard
  const Scalar x7 = (t*t);
  const Scalar n0_sq = (q0_0*q0_0) + (q0_1*q0_1) + (q0_2*q0_2) + (q0_3*q0_3);
  const Scalar n1_sq = (q1_0*q1_0) + (q1_1*q1_1) + (q1_2*q1_2) + (q1_3*q1_3);
  if (!(((n0_sq >= Scalar(1e-280)) && (n1_sq >= Scalar(1e-280)) && (n0_sq <= Scalar(1e+290)) &&
      (n1_sq <= Scalar(1e+290)) && (x7 <= Scalar(1e+290))))) {
    return false;
  }
  // steps and common subexpressions
  const Scalar x8 = t - 1;
  const Scalar x11 = (x8*x8);
  const Scalar x0 = (1/std::sqrt(n0_sq));
  const Scalar a_0 = q0_0*x0;
  const Scalar a_1 = q0_1*x0;
  const Scalar a_2 = q0_2*x0;
  const Scalar a_3 = q0_3*x0;
  const Scalar dot = a_0*q1_0 + a_1*q1_1 + a_2*q1_2 + a_3*q1_3;
  const Scalar sign1 = ((dot < 0) ? -1 : 1);
  const Scalar x1 = sign1/std::sqrt(n1_sq);
  const Scalar b_0 = q1_0*x1;
  const Scalar b_1 = q1_1*x1;
  const Scalar b_2 = q1_2*x1;
  const Scalar b_3 = q1_3*x1;
  const Scalar d_minus = std::sqrt(((a_0 - b_0)*(a_0 - b_0)) + ((a_1 - b_1)*(a_1 - b_1)) + ((a_2 -
      b_2)*(a_2 - b_2)) + ((a_3 - b_3)*(a_3 - b_3)));
  const Scalar d_plus = std::sqrt(((a_0 + b_0)*(a_0 + b_0)) + ((a_1 + b_1)*(a_1 + b_1)) + ((a_2 +
      b_2)*(a_2 + b_2)) + ((a_3 + b_3)*(a_3 + b_3)));
  const Scalar Omega = 2*std::atan2(d_minus, d_plus);
  const bool x2 = (Omega > Scalar(0.011));
  const Scalar x3 = (Omega*Omega);
  const Scalar x4 = (Scalar(1)/Scalar(120))*x3;
  const Scalar x5 = Omega*std::fabs(t);
  const bool x6 = (x5 > Scalar(0.011));
  const Scalar x9 = Omega*std::fabs(x8);
  const bool x10 = (x9 > Scalar(0.011));
  const Scalar sinc_om_x = (x2 ? Omega : 1);
  const Scalar sinc_om = (x2 ? std::sin(sinc_om_x)/sinc_om_x : 1 + x3*(x4 - Scalar(1)/Scalar(6)));
  const Scalar x12 = (1/sinc_om);
  const Scalar sinc_t_x = (x6 ? x5 : 1);
  const Scalar sinc_t = (x6 ? std::sin(sinc_t_x)/sinc_t_x : 1 + x3*x7*(x4*x7 -
      Scalar(1)/Scalar(6)));
  const Scalar sinc_s_x = (x10 ? x9 : 1);
  const Scalar sinc_s = (x10 ? std::sin(sinc_s_x)/sinc_s_x : 1 + x11*x3*(x11*x4 -
      Scalar(1)/Scalar(6)));
  const Scalar k0 = -sinc_s*x12*x8;
  const Scalar k1 = sinc_t*t*x12;
  // outputs
  out_q(0) = a_0*k0 + b_0*k1;
  out_q(1) = a_1*k0 + b_1*k1;
  out_q(2) = a_2*k0 + b_2*k1;
  out_q(3) = a_3*k0 + b_3*k1;
  return true;
}

// q quat_exp(omega dt): one exact step of a constant body-frame angular velocity omega. Book eq.
// (ql-integrate-exact).
//
// q : Eigen::Matrix<Scalar, 4, 1>
// omega : Eigen::Matrix<Scalar, 3, 1>
// dt : Scalar
// out_q_next : Eigen::Matrix<Scalar, 4, 1>
//
// Guard: omega_0 + omega_1 + omega_2 + dt is finite, and the bounds tested first hold. Returns
// false where the guard fails (no output is written), true when every output is written.
template <typename Scalar>
bool quat_integrate(const Eigen::Matrix<Scalar, 4, 1>& q, const Eigen::Matrix<Scalar, 3, 1>& omega,
    const Scalar dt, Eigen::Matrix<Scalar, 4, 1>& out_q_next) noexcept {
  static_assert(std::numeric_limits<Scalar>::digits >= std::numeric_limits<double>::digits &&
      std::numeric_limits<Scalar>::max_exponent >= std::numeric_limits<double>::max_exponent &&
      std::numeric_limits<Scalar>::min_exponent <= std::numeric_limits<double>::min_exponent,
      "quat_integrate: its bounds are for double or wider");
  // inputs
  const Scalar q_0 = q(0);
  const Scalar q_1 = q(1);
  const Scalar q_2 = q(2);
  const Scalar q_3 = q(3);
  const Scalar omega_0 = omega(0);
  const Scalar omega_1 = omega(1);
  const Scalar omega_2 = omega(2);
  // guard
  const Scalar qq = (q_0*q_0) + (q_1*q_1) + (q_2*q_2) + (q_3*q_3);
  const Scalar phi_0 = dt*omega_0;
  const Scalar phi_1 = dt*omega_1;
  const Scalar phi_2 = dt*omega_2;
  const Scalar theta_sq = (phi_0*phi_0) + (phi_1*phi_1) + (phi_2*phi_2);
  if (!(std::isfinite(omega_0 + omega_1 + omega_2 + dt) && ((qq <= Scalar(1e+300)) && (theta_sq <=
      Scalar(1e+290))))) {
    return false;
  }
  // steps and common subexpressions
  const Scalar theta = std::sqrt(theta_sq);
  const bool x0 = (theta > Scalar(0.022));
  const Scalar x1 = (theta*theta);
  const Scalar x5 = std::cos((Scalar(1)/Scalar(2))*theta);
  const Scalar k_x = (x0 ? theta : 1);
  const Scalar k = (x0 ? std::sin((Scalar(1)/Scalar(2))*k_x)/k_x : Scalar(1)/Scalar(2) +
      x1*((Scalar(1)/Scalar(3840))*x1 - Scalar(1)/Scalar(48)));
  const Scalar x2 = k*phi_0;
  const Scalar x3 = k*q_2;
  const Scalar x4 = k*q_3;
  const Scalar x6 = k*phi_1;
  const Scalar x7 = k*phi_2;
  // outputs
  out_q_next(0) = q_0*x5 - q_1*x2 - phi_1*x3 - phi_2*x4;
  out_q_next(1) = q_0*x2 + phi_2*x3 + q_1*x5 - phi_1*x4;
  out_q_next(2) = q_3*x2 + q_2*x5 + q_0*x6 - q_1*x7;
  out_q_next(3) = q_3*x5 + q_1*x6 + q_0*x7 - q_2*x2;
  return true;
}

}  // namespace rigidmotion::generated

#endif  // RIGIDMOTION_QUATERNION_LIE_HPP
