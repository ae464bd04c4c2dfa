// Generated from book/dcm.ipynb by rigidmotion.codegen — do not edit.
// Regenerate with `make export` after changing the notebook.
//
// Direction cosine matrices (notes §2.2).
//
// The kernels of rigidmotion._generated.dcm, derived in book/dcm.ipynb, printed from the same
// common-subexpression-eliminated scalar expressions, as function templates on the scalar type in
// the namespace rigidmotion::generated. A vector item is an Eigen::Matrix<Scalar, n, 1> (a
// quaternion [w, x, y, z], scalar first), a matrix item an Eigen::Matrix<Scalar, n, m>; outputs are
// written through the references out_<name>, and may be the same objects as inputs. A guarded
// kernel returns true when every output is written, and false, writing nothing, when its guard
// refuses the item (non-finite input, or outside the range where the closed form is valid); its
// bounds are those of rigidmotion.numerics, for double.
#ifndef RIGIDMOTION_DCM_HPP
#define RIGIDMOTION_DCM_HPP

#include <cmath>

#include <Eigen/Core>

namespace rigidmotion::generated {

// The six constraint residuals of a direction cosine matrix. Notes eq. (2.14)-(2.15).
//
// C : Eigen::Matrix<Scalar, 3, 3>
// out_r : Eigen::Matrix<Scalar, 6, 1>
template <typename Scalar>
void dcm_constraints(const Eigen::Matrix<Scalar, 3, 3>& C,
    Eigen::Matrix<Scalar, 6, 1>& out_r) noexcept {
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
  // outputs
  out_r(0) = (C_00*C_00) + (C_01*C_01) + (C_02*C_02) - 1;
  out_r(1) = (C_10*C_10) + (C_11*C_11) + (C_12*C_12) - 1;
  out_r(2) = (C_20*C_20) + (C_21*C_21) + (C_22*C_22) - 1;
  out_r(3) = C_00*C_10 + C_01*C_11 + C_02*C_12;
  out_r(4) = C_00*C_20 + C_01*C_21 + C_02*C_22;
  out_r(5) = C_10*C_20 + C_11*C_21 + C_12*C_22;
}

// The determinant of a direction cosine matrix, the triple product of its rows. Notes eq.
// (2.18)-(2.19).
//
// C : Eigen::Matrix<Scalar, 3, 3>
// out_d : Scalar
template <typename Scalar>
void dcm_det(const Eigen::Matrix<Scalar, 3, 3>& C, Scalar& out_d) noexcept {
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
  // outputs
  out_d = C_20*(C_01*C_12 - C_02*C_11) + C_21*(C_02*C_10 - C_00*C_12) + C_22*(C_00*C_11 -
      C_01*C_10);
}

}  // namespace rigidmotion::generated

#endif  // RIGIDMOTION_DCM_HPP
