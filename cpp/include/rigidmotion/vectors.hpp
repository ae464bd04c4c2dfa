// Generated from book/vectors.ipynb by rigidmotion.codegen — do not edit.
// Regenerate with `make export` after changing the notebook.
//
// Vectors and the cross-product matrix (notes §2.1).
//
// The kernels of rigidmotion._generated.vectors, derived in book/vectors.ipynb, printed from the
// same common-subexpression-eliminated scalar expressions, as function templates on the scalar type
// in the namespace rigidmotion::generated. A vector item is an Eigen::Matrix<Scalar, n, 1> (a
// quaternion [w, x, y, z], scalar first), a matrix item an Eigen::Matrix<Scalar, n, m>; outputs are
// written through the references out_<name>, and may be the same objects as inputs. A guarded
// kernel returns true when every output is written, and false, writing nothing, when its guard
// refuses the item (non-finite input, or outside the range where the closed form is valid); its
// bounds are those of rigidmotion.numerics, for double.
#ifndef RIGIDMOTION_VECTORS_HPP
#define RIGIDMOTION_VECTORS_HPP

#include <cmath>

#include <Eigen/Core>

namespace rigidmotion::generated {

// Cross-product matrix u^x of u, so that u^x v = u x v. Notes eq. (2.5).
//
// u : Eigen::Matrix<Scalar, 3, 1>
// out_S : Eigen::Matrix<Scalar, 3, 3>
template <typename Scalar>
void skew(const Eigen::Matrix<Scalar, 3, 1>& u, Eigen::Matrix<Scalar, 3, 3>& out_S) noexcept {
  // inputs
  const Scalar u_0 = u(0);
  const Scalar u_1 = u(1);
  const Scalar u_2 = u(2);
  // outputs
  out_S(0, 0) = 0;
  out_S(0, 1) = -u_2;
  out_S(0, 2) = u_1;
  out_S(1, 0) = u_2;
  out_S(1, 1) = 0;
  out_S(1, 2) = -u_0;
  out_S(2, 0) = -u_1;
  out_S(2, 1) = u_0;
  out_S(2, 2) = 0;
}

// Vector of the skew-symmetric part (S - S^T)/2 of S; the inverse of skew. Notes eq. (2.5)-(2.6).
//
// S : Eigen::Matrix<Scalar, 3, 3>
// out_u : Eigen::Matrix<Scalar, 3, 1>
template <typename Scalar>
void vee(const Eigen::Matrix<Scalar, 3, 3>& S, Eigen::Matrix<Scalar, 3, 1>& out_u) noexcept {
  // inputs
  const Scalar S_01 = S(0, 1);
  const Scalar S_02 = S(0, 2);
  const Scalar S_10 = S(1, 0);
  const Scalar S_12 = S(1, 2);
  const Scalar S_20 = S(2, 0);
  const Scalar S_21 = S(2, 1);
  // outputs
  out_u(0) = (Scalar(1)/Scalar(2))*S_21 - (Scalar(1)/Scalar(2))*S_12;
  out_u(1) = (Scalar(1)/Scalar(2))*S_02 - (Scalar(1)/Scalar(2))*S_20;
  out_u(2) = (Scalar(1)/Scalar(2))*S_10 - (Scalar(1)/Scalar(2))*S_01;
}

}  // namespace rigidmotion::generated

#endif  // RIGIDMOTION_VECTORS_HPP
