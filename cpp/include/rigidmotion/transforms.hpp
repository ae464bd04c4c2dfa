// Generated from book/transforms.ipynb by rigidmotion.codegen — do not edit.
// Regenerate with `make export` after changing the notebook.
//
// Euclidean transforms in homogeneous coordinates (notes §2.6).
//
// The kernels of rigidmotion._generated.transforms, derived in book/transforms.ipynb, printed from
// the same common-subexpression-eliminated scalar expressions, as function templates on the scalar
// type in the namespace rigidmotion::generated. A vector item is an Eigen::Matrix<Scalar, n, 1> (a
// quaternion [w, x, y, z], scalar first), a matrix item an Eigen::Matrix<Scalar, n, m>; outputs are
// written through the references out_<name>, and may be the same objects as inputs. A guarded
// kernel returns true when every output is written, and false, writing nothing, when its guard
// refuses the item (non-finite input, or outside the range where the closed form is valid); its
// bounds are those of rigidmotion.numerics, for double.
#ifndef RIGIDMOTION_TRANSFORMS_HPP
#define RIGIDMOTION_TRANSFORMS_HPP

#include <cmath>

#include <Eigen/Core>

namespace rigidmotion::generated {

// Homogeneous matrix T = [[R, t], [0^T, 1]] of the transform a' = R a + t. Notes eq.
// (2.100)-(2.102).
//
// R : Eigen::Matrix<Scalar, 3, 3>
// t : Eigen::Matrix<Scalar, 3, 1>
// out_T : Eigen::Matrix<Scalar, 4, 4>
template <typename Scalar>
void transform(const Eigen::Matrix<Scalar, 3, 3>& R, const Eigen::Matrix<Scalar, 3, 1>& t,
    Eigen::Matrix<Scalar, 4, 4>& out_T) noexcept {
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
  out_T(0, 0) = R_00;
  out_T(0, 1) = R_01;
  out_T(0, 2) = R_02;
  out_T(0, 3) = t_0;
  out_T(1, 0) = R_10;
  out_T(1, 1) = R_11;
  out_T(1, 2) = R_12;
  out_T(1, 3) = t_1;
  out_T(2, 0) = R_20;
  out_T(2, 1) = R_21;
  out_T(2, 2) = R_22;
  out_T(2, 3) = t_2;
  out_T(3, 0) = 0;
  out_T(3, 1) = 0;
  out_T(3, 2) = 0;
  out_T(3, 3) = 1;
}

// Inverse [[R^T, -R^T t], [0^T, 1]] of the transform with rotation R and translation t. Notes eq.
// (2.104).
//
// R : Eigen::Matrix<Scalar, 3, 3>
// t : Eigen::Matrix<Scalar, 3, 1>
// out_T_inv : Eigen::Matrix<Scalar, 4, 4>
template <typename Scalar>
void transform_inv(const Eigen::Matrix<Scalar, 3, 3>& R, const Eigen::Matrix<Scalar, 3, 1>& t,
    Eigen::Matrix<Scalar, 4, 4>& out_T_inv) noexcept {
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
  out_T_inv(0, 0) = R_00;
  out_T_inv(0, 1) = R_10;
  out_T_inv(0, 2) = R_20;
  out_T_inv(0, 3) = 0 - (R_00*t_0 + R_10*t_1 + R_20*t_2);
  out_T_inv(1, 0) = R_01;
  out_T_inv(1, 1) = R_11;
  out_T_inv(1, 2) = R_21;
  out_T_inv(1, 3) = 0 - (R_01*t_0 + R_11*t_1 + R_21*t_2);
  out_T_inv(2, 0) = R_02;
  out_T_inv(2, 1) = R_12;
  out_T_inv(2, 2) = R_22;
  out_T_inv(2, 3) = 0 - (R_02*t_0 + R_12*t_1 + R_22*t_2);
  out_T_inv(3, 0) = 0;
  out_T_inv(3, 1) = 0;
  out_T_inv(3, 2) = 0;
  out_T_inv(3, 3) = 1;
}

// The point R p + t, the first three rows of T [p; 1]. Notes eq. (2.100), (2.102).
//
// R : Eigen::Matrix<Scalar, 3, 3>
// t : Eigen::Matrix<Scalar, 3, 1>
// p : Eigen::Matrix<Scalar, 3, 1>
// out_q : Eigen::Matrix<Scalar, 3, 1>
template <typename Scalar>
void transform_point(const Eigen::Matrix<Scalar, 3, 3>& R, const Eigen::Matrix<Scalar, 3, 1>& t,
    const Eigen::Matrix<Scalar, 3, 1>& p, Eigen::Matrix<Scalar, 3, 1>& out_q) noexcept {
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
  const Scalar p_0 = p(0);
  const Scalar p_1 = p(1);
  const Scalar p_2 = p(2);
  // outputs
  out_q(0) = t_0 + R_00*p_0 + R_01*p_1 + R_02*p_2;
  out_q(1) = t_1 + R_10*p_0 + R_11*p_1 + R_12*p_2;
  out_q(2) = t_2 + R_20*p_0 + R_21*p_1 + R_22*p_2;
}

}  // namespace rigidmotion::generated

#endif  // RIGIDMOTION_TRANSFORMS_HPP
