// Generated from book/quaternions.ipynb by rigidmotion.codegen — do not edit.
// Regenerate with `make export` after changing the notebook.
//
// Quaternions and their product (notes §2.5.1-2.5.2).
//
// The kernels of rigidmotion._generated.quaternion, derived in book/quaternions.ipynb, printed from
// the same common-subexpression-eliminated scalar expressions, as function templates on the scalar
// type in the namespace rigidmotion::generated. A vector item is an Eigen::Matrix<Scalar, n, 1> (a
// quaternion [w, x, y, z], scalar first), a matrix item an Eigen::Matrix<Scalar, n, m>; outputs are
// written through the references out_<name>, and may be the same objects as inputs. A guarded
// kernel returns true when every output is written, and false, writing nothing, when its guard
// refuses the item (non-finite input, or outside the range where the closed form is valid); its
// bounds are those of rigidmotion.numerics, for double.
#ifndef RIGIDMOTION_QUATERNION_HPP
#define RIGIDMOTION_QUATERNION_HPP

#include <cmath>
#include <limits>

#include <Eigen/Core>

namespace rigidmotion::generated {

// Hamilton product pq of two quaternions [w, x, y, z]. Notes eq. (2.58), corrected, (2.62).
//
// p : Eigen::Matrix<Scalar, 4, 1>
// q : Eigen::Matrix<Scalar, 4, 1>
// out_pq : Eigen::Matrix<Scalar, 4, 1>
template <typename Scalar>
void quat_mul(const Eigen::Matrix<Scalar, 4, 1>& p, const Eigen::Matrix<Scalar, 4, 1>& q,
    Eigen::Matrix<Scalar, 4, 1>& out_pq) noexcept {
  // inputs
  const Scalar p_0 = p(0);
  const Scalar p_1 = p(1);
  const Scalar p_2 = p(2);
  const Scalar p_3 = p(3);
  const Scalar q_0 = q(0);
  const Scalar q_1 = q(1);
  const Scalar q_2 = q(2);
  const Scalar q_3 = q(3);
  // outputs
  out_pq(0) = p_0*q_0 - p_1*q_1 - p_2*q_2 - p_3*q_3;
  out_pq(1) = p_0*q_1 + p_1*q_0 + p_2*q_3 - p_3*q_2;
  out_pq(2) = p_0*q_2 + p_2*q_0 + p_3*q_1 - p_1*q_3;
  out_pq(3) = p_0*q_3 + p_1*q_2 + p_3*q_0 - p_2*q_1;
}

// Hamilton product pq of two quaternions, refusing items whose product could overflow (or with a
// NaN or an infinity). Notes eq. (2.58), corrected, (2.62).
//
// p : Eigen::Matrix<Scalar, 4, 1>
// q : Eigen::Matrix<Scalar, 4, 1>
// out_pq : Eigen::Matrix<Scalar, 4, 1>
//
// Guard: the bounds tested first hold. Returns false where the guard fails (no output is written),
// true when every output is written.
template <typename Scalar>
bool quat_mul_checked(const Eigen::Matrix<Scalar, 4, 1>& p, const Eigen::Matrix<Scalar, 4, 1>& q,
    Eigen::Matrix<Scalar, 4, 1>& out_pq) noexcept {
  static_assert(std::numeric_limits<Scalar>::digits >= std::numeric_limits<double>::digits &&
      std::numeric_limits<Scalar>::max_exponent >= std::numeric_limits<double>::max_exponent &&
      std::numeric_limits<Scalar>::min_exponent <= std::numeric_limits<double>::min_exponent,
      "quat_mul_checked: its bounds are for double or wider");
  // inputs
  const Scalar p_0 = p(0);
  const Scalar p_1 = p(1);
  const Scalar p_2 = p(2);
  const Scalar p_3 = p(3);
  const Scalar q_0 = q(0);
  const Scalar q_1 = q(1);
  const Scalar q_2 = q(2);
  const Scalar q_3 = q(3);
  // guard
  if (!((((p_0*p_0) + (p_1*p_1) + (p_2*p_2) + (p_3*p_3) <= Scalar(1e+300)) && ((q_0*q_0) + (q_1*q_1)
      + (q_2*q_2) + (q_3*q_3) <= Scalar(1e+300))))) {
    return false;
  }
  // outputs
  out_pq(0) = p_0*q_0 - p_1*q_1 - p_2*q_2 - p_3*q_3;
  out_pq(1) = p_0*q_1 + p_1*q_0 + p_2*q_3 - p_3*q_2;
  out_pq(2) = p_0*q_2 + p_2*q_0 + p_3*q_1 - p_1*q_3;
  out_pq(3) = p_0*q_3 + p_1*q_2 + p_3*q_0 - p_2*q_1;
  return true;
}

// Conjugate q* = [s, -v] of a quaternion. Notes eq. (2.64), corrected, (2.65).
//
// q : Eigen::Matrix<Scalar, 4, 1>
// out_q_conj : Eigen::Matrix<Scalar, 4, 1>
template <typename Scalar>
void quat_conj(const Eigen::Matrix<Scalar, 4, 1>& q,
    Eigen::Matrix<Scalar, 4, 1>& out_q_conj) noexcept {
  // inputs
  const Scalar q_0 = q(0);
  const Scalar q_1 = q(1);
  const Scalar q_2 = q(2);
  const Scalar q_3 = q(3);
  // outputs
  out_q_conj(0) = q_0;
  out_q_conj(1) = -q_1;
  out_q_conj(2) = -q_2;
  out_q_conj(3) = -q_3;
}

// Norm ||q|| = sqrt(q q*) of a quaternion. Notes eq. (2.46), (2.66).
//
// q : Eigen::Matrix<Scalar, 4, 1>
// out_norm : Scalar
template <typename Scalar>
void quat_norm(const Eigen::Matrix<Scalar, 4, 1>& q, Scalar& out_norm) noexcept {
  // inputs
  const Scalar q_0 = q(0);
  const Scalar q_1 = q(1);
  const Scalar q_2 = q(2);
  const Scalar q_3 = q(3);
  // outputs
  out_norm = std::sqrt((q_0*q_0) + (q_1*q_1) + (q_2*q_2) + (q_3*q_3));
}

// Inverse q* / ||q||^2 of a non-zero quaternion (the caller checks q != 0). Notes eq. (2.68).
//
// q : Eigen::Matrix<Scalar, 4, 1>
// out_q_inv : Eigen::Matrix<Scalar, 4, 1>
template <typename Scalar>
void quat_inv(const Eigen::Matrix<Scalar, 4, 1>& q,
    Eigen::Matrix<Scalar, 4, 1>& out_q_inv) noexcept {
  // inputs
  const Scalar q_0 = q(0);
  const Scalar q_1 = q(1);
  const Scalar q_2 = q(2);
  const Scalar q_3 = q(3);
  // common subexpressions
  const Scalar x0 = (1/((q_0*q_0) + (q_1*q_1) + (q_2*q_2) + (q_3*q_3)));
  // outputs
  out_q_inv(0) = q_0*x0;
  out_q_inv(1) = -q_1*x0;
  out_q_inv(2) = -q_2*x0;
  out_q_inv(3) = -q_3*x0;
}

// Left multiplication matrix L(q), with q p = L(q) p. Notes eq. (2.59).
//
// q : Eigen::Matrix<Scalar, 4, 1>
// out_L : Eigen::Matrix<Scalar, 4, 4>
template <typename Scalar>
void quat_left(const Eigen::Matrix<Scalar, 4, 1>& q, Eigen::Matrix<Scalar, 4, 4>& out_L) noexcept {
  // inputs
  const Scalar q_0 = q(0);
  const Scalar q_1 = q(1);
  const Scalar q_2 = q(2);
  const Scalar q_3 = q(3);
  // common subexpressions
  const Scalar x0 = -q_1;
  const Scalar x1 = -q_2;
  const Scalar x2 = -q_3;
  // outputs
  out_L(0, 0) = q_0;
  out_L(0, 1) = x0;
  out_L(0, 2) = x1;
  out_L(0, 3) = x2;
  out_L(1, 0) = q_1;
  out_L(1, 1) = q_0;
  out_L(1, 2) = x2;
  out_L(1, 3) = q_2;
  out_L(2, 0) = q_2;
  out_L(2, 1) = q_3;
  out_L(2, 2) = q_0;
  out_L(2, 3) = x0;
  out_L(3, 0) = q_3;
  out_L(3, 1) = x1;
  out_L(3, 2) = q_1;
  out_L(3, 3) = q_0;
}

// Right multiplication matrix R(q), with p q = R(q) p. Notes eq. (2.60), corrected.
//
// q : Eigen::Matrix<Scalar, 4, 1>
// out_R : Eigen::Matrix<Scalar, 4, 4>
template <typename Scalar>
void quat_right(const Eigen::Matrix<Scalar, 4, 1>& q, Eigen::Matrix<Scalar, 4, 4>& out_R) noexcept {
  // inputs
  const Scalar q_0 = q(0);
  const Scalar q_1 = q(1);
  const Scalar q_2 = q(2);
  const Scalar q_3 = q(3);
  // common subexpressions
  const Scalar x0 = -q_1;
  const Scalar x1 = -q_2;
  const Scalar x2 = -q_3;
  // outputs
  out_R(0, 0) = q_0;
  out_R(0, 1) = x0;
  out_R(0, 2) = x1;
  out_R(0, 3) = x2;
  out_R(1, 0) = q_1;
  out_R(1, 1) = q_0;
  out_R(1, 2) = q_3;
  out_R(1, 3) = x1;
  out_R(2, 0) = q_2;
  out_R(2, 1) = x2;
  out_R(2, 2) = q_0;
  out_R(2, 3) = q_1;
  out_R(3, 0) = q_3;
  out_R(3, 1) = q_2;
  out_R(3, 2) = x0;
  out_R(3, 3) = q_0;
}

}  // namespace rigidmotion::generated

#endif  // RIGIDMOTION_QUATERNION_HPP
