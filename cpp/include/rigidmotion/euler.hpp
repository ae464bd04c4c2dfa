// Generated from book/euler_angles.ipynb by rigidmotion.codegen — do not edit.
// Regenerate with `make export` after changing the notebook.
//
// Euler angles: elementary rotations and the twelve sequences (notes §2.3).
//
// The kernels of rigidmotion._generated.euler, derived in book/euler_angles.ipynb, printed from the
// same common-subexpression-eliminated scalar expressions, as function templates on the scalar type
// in the namespace rigidmotion::generated. A vector item is an Eigen::Matrix<Scalar, n, 1> (a
// quaternion [w, x, y, z], scalar first), a matrix item an Eigen::Matrix<Scalar, n, m>; outputs are
// written through the references out_<name>, and may be the same objects as inputs. A guarded
// kernel returns true when every output is written, and false, writing nothing, when its guard
// refuses the item (non-finite input, or outside the range where the closed form is valid); its
// bounds are those of rigidmotion.numerics, for double.
#ifndef RIGIDMOTION_EULER_HPP
#define RIGIDMOTION_EULER_HPP

#include <cmath>

#include <Eigen/Core>

namespace rigidmotion::generated {

// Elementary direction cosine matrix C_x(angle): frame turned about its x axis (passive). Notes eq.
// (2.21).
//
// angle : Scalar
// out_C : Eigen::Matrix<Scalar, 3, 3>
template <typename Scalar>
void dcm_x(const Scalar angle, Eigen::Matrix<Scalar, 3, 3>& out_C) noexcept {
  // common subexpressions
  const Scalar x0 = std::cos(angle);
  const Scalar x1 = std::sin(angle);
  // outputs
  out_C(0, 0) = 1;
  out_C(0, 1) = 0;
  out_C(0, 2) = 0;
  out_C(1, 0) = 0;
  out_C(1, 1) = x0;
  out_C(1, 2) = x1;
  out_C(2, 0) = 0;
  out_C(2, 1) = -x1;
  out_C(2, 2) = x0;
}

// Elementary direction cosine matrix C_y(angle): frame turned about its y axis (passive). Notes
// (2.21) prints sin for the (3, 3) entry; it is cos. Notes eq. (2.21), corrected.
//
// angle : Scalar
// out_C : Eigen::Matrix<Scalar, 3, 3>
template <typename Scalar>
void dcm_y(const Scalar angle, Eigen::Matrix<Scalar, 3, 3>& out_C) noexcept {
  // common subexpressions
  const Scalar x0 = std::cos(angle);
  const Scalar x1 = std::sin(angle);
  // outputs
  out_C(0, 0) = x0;
  out_C(0, 1) = 0;
  out_C(0, 2) = -x1;
  out_C(1, 0) = 0;
  out_C(1, 1) = 1;
  out_C(1, 2) = 0;
  out_C(2, 0) = x1;
  out_C(2, 1) = 0;
  out_C(2, 2) = x0;
}

// Elementary direction cosine matrix C_z(angle): frame turned about its z axis (passive). Notes eq.
// (2.21).
//
// angle : Scalar
// out_C : Eigen::Matrix<Scalar, 3, 3>
template <typename Scalar>
void dcm_z(const Scalar angle, Eigen::Matrix<Scalar, 3, 3>& out_C) noexcept {
  // common subexpressions
  const Scalar x0 = std::cos(angle);
  const Scalar x1 = std::sin(angle);
  // outputs
  out_C(0, 0) = x0;
  out_C(0, 1) = x1;
  out_C(0, 2) = 0;
  out_C(1, 0) = -x1;
  out_C(1, 1) = x0;
  out_C(1, 2) = 0;
  out_C(2, 0) = 0;
  out_C(2, 1) = 0;
  out_C(2, 2) = 1;
}

// C_ba = C_z(a3) C_x(a2) C_z(a1), angles in the order applied (moving axes). Notes eq.
// (2.20)-(2.24).
//
// angles : Eigen::Matrix<Scalar, 3, 1>
// out_C : Eigen::Matrix<Scalar, 3, 3>
template <typename Scalar>
void dcm_from_euler_zxz(const Eigen::Matrix<Scalar, 3, 1>& angles,
    Eigen::Matrix<Scalar, 3, 3>& out_C) noexcept {
  // inputs
  const Scalar angles_0 = angles(0);
  const Scalar angles_1 = angles(1);
  const Scalar angles_2 = angles(2);
  // common subexpressions
  const Scalar x0 = std::cos(angles_0);
  const Scalar x1 = std::cos(angles_2);
  const Scalar x2 = std::cos(angles_1);
  const Scalar x3 = std::sin(angles_0);
  const Scalar x4 = std::sin(angles_2);
  const Scalar x5 = x3*x4;
  const Scalar x6 = x1*x3;
  const Scalar x7 = x0*x4;
  const Scalar x8 = std::sin(angles_1);
  // outputs
  out_C(0, 0) = x0*x1 - x2*x5;
  out_C(0, 1) = x6 + x2*x7;
  out_C(0, 2) = x4*x8;
  out_C(1, 0) = 0 - (x7 + x2*x6);
  out_C(1, 1) = x0*x1*x2 - x5;
  out_C(1, 2) = x1*x8;
  out_C(2, 0) = x3*x8;
  out_C(2, 1) = -x0*x8;
  out_C(2, 2) = x2;
}

// C_ba = C_x(a3) C_y(a2) C_x(a1), angles in the order applied (moving axes). Notes eq.
// (2.20)-(2.24).
//
// angles : Eigen::Matrix<Scalar, 3, 1>
// out_C : Eigen::Matrix<Scalar, 3, 3>
template <typename Scalar>
void dcm_from_euler_xyx(const Eigen::Matrix<Scalar, 3, 1>& angles,
    Eigen::Matrix<Scalar, 3, 3>& out_C) noexcept {
  // inputs
  const Scalar angles_0 = angles(0);
  const Scalar angles_1 = angles(1);
  const Scalar angles_2 = angles(2);
  // common subexpressions
  const Scalar x0 = std::cos(angles_1);
  const Scalar x1 = std::sin(angles_0);
  const Scalar x2 = std::sin(angles_1);
  const Scalar x3 = std::cos(angles_0);
  const Scalar x4 = std::sin(angles_2);
  const Scalar x5 = std::cos(angles_2);
  const Scalar x6 = x1*x4;
  const Scalar x7 = x1*x5;
  const Scalar x8 = x3*x4;
  // outputs
  out_C(0, 0) = x0;
  out_C(0, 1) = x1*x2;
  out_C(0, 2) = -x2*x3;
  out_C(1, 0) = x2*x4;
  out_C(1, 1) = x3*x5 - x0*x6;
  out_C(1, 2) = x7 + x0*x8;
  out_C(2, 0) = x2*x5;
  out_C(2, 1) = 0 - (x8 + x0*x7);
  out_C(2, 2) = x0*x3*x5 - x6;
}

// C_ba = C_y(a3) C_z(a2) C_y(a1), angles in the order applied (moving axes). Notes eq.
// (2.20)-(2.24).
//
// angles : Eigen::Matrix<Scalar, 3, 1>
// out_C : Eigen::Matrix<Scalar, 3, 3>
template <typename Scalar>
void dcm_from_euler_yzy(const Eigen::Matrix<Scalar, 3, 1>& angles,
    Eigen::Matrix<Scalar, 3, 3>& out_C) noexcept {
  // inputs
  const Scalar angles_0 = angles(0);
  const Scalar angles_1 = angles(1);
  const Scalar angles_2 = angles(2);
  // common subexpressions
  const Scalar x0 = std::sin(angles_0);
  const Scalar x1 = std::sin(angles_2);
  const Scalar x2 = x0*x1;
  const Scalar x3 = std::cos(angles_0);
  const Scalar x4 = std::cos(angles_1);
  const Scalar x5 = std::cos(angles_2);
  const Scalar x6 = std::sin(angles_1);
  const Scalar x7 = x1*x3;
  const Scalar x8 = x0*x5;
  // outputs
  out_C(0, 0) = x3*x4*x5 - x2;
  out_C(0, 1) = x5*x6;
  out_C(0, 2) = 0 - (x7 + x4*x8);
  out_C(1, 0) = -x3*x6;
  out_C(1, 1) = x4;
  out_C(1, 2) = x0*x6;
  out_C(2, 0) = x8 + x4*x7;
  out_C(2, 1) = x1*x6;
  out_C(2, 2) = x3*x5 - x2*x4;
}

// C_ba = C_z(a3) C_y(a2) C_z(a1), angles in the order applied (moving axes). Notes eq.
// (2.20)-(2.24).
//
// angles : Eigen::Matrix<Scalar, 3, 1>
// out_C : Eigen::Matrix<Scalar, 3, 3>
template <typename Scalar>
void dcm_from_euler_zyz(const Eigen::Matrix<Scalar, 3, 1>& angles,
    Eigen::Matrix<Scalar, 3, 3>& out_C) noexcept {
  // inputs
  const Scalar angles_0 = angles(0);
  const Scalar angles_1 = angles(1);
  const Scalar angles_2 = angles(2);
  // common subexpressions
  const Scalar x0 = std::sin(angles_0);
  const Scalar x1 = std::sin(angles_2);
  const Scalar x2 = x0*x1;
  const Scalar x3 = std::cos(angles_0);
  const Scalar x4 = std::cos(angles_1);
  const Scalar x5 = std::cos(angles_2);
  const Scalar x6 = x1*x3;
  const Scalar x7 = x0*x5;
  const Scalar x8 = std::sin(angles_1);
  // outputs
  out_C(0, 0) = x3*x4*x5 - x2;
  out_C(0, 1) = x6 + x4*x7;
  out_C(0, 2) = -x5*x8;
  out_C(1, 0) = 0 - (x7 + x4*x6);
  out_C(1, 1) = x3*x5 - x2*x4;
  out_C(1, 2) = x1*x8;
  out_C(2, 0) = x3*x8;
  out_C(2, 1) = x0*x8;
  out_C(2, 2) = x4;
}

// C_ba = C_x(a3) C_z(a2) C_x(a1), angles in the order applied (moving axes). Notes eq.
// (2.20)-(2.24).
//
// angles : Eigen::Matrix<Scalar, 3, 1>
// out_C : Eigen::Matrix<Scalar, 3, 3>
template <typename Scalar>
void dcm_from_euler_xzx(const Eigen::Matrix<Scalar, 3, 1>& angles,
    Eigen::Matrix<Scalar, 3, 3>& out_C) noexcept {
  // inputs
  const Scalar angles_0 = angles(0);
  const Scalar angles_1 = angles(1);
  const Scalar angles_2 = angles(2);
  // common subexpressions
  const Scalar x0 = std::cos(angles_1);
  const Scalar x1 = std::sin(angles_1);
  const Scalar x2 = std::cos(angles_0);
  const Scalar x3 = std::sin(angles_0);
  const Scalar x4 = std::cos(angles_2);
  const Scalar x5 = std::sin(angles_2);
  const Scalar x6 = x3*x5;
  const Scalar x7 = x2*x5;
  const Scalar x8 = x3*x4;
  // outputs
  out_C(0, 0) = x0;
  out_C(0, 1) = x1*x2;
  out_C(0, 2) = x1*x3;
  out_C(1, 0) = -x1*x4;
  out_C(1, 1) = x0*x2*x4 - x6;
  out_C(1, 2) = x7 + x0*x8;
  out_C(2, 0) = x1*x5;
  out_C(2, 1) = 0 - (x8 + x0*x7);
  out_C(2, 2) = x2*x4 - x0*x6;
}

// C_ba = C_y(a3) C_x(a2) C_y(a1), angles in the order applied (moving axes). Notes eq.
// (2.20)-(2.24).
//
// angles : Eigen::Matrix<Scalar, 3, 1>
// out_C : Eigen::Matrix<Scalar, 3, 3>
template <typename Scalar>
void dcm_from_euler_yxy(const Eigen::Matrix<Scalar, 3, 1>& angles,
    Eigen::Matrix<Scalar, 3, 3>& out_C) noexcept {
  // inputs
  const Scalar angles_0 = angles(0);
  const Scalar angles_1 = angles(1);
  const Scalar angles_2 = angles(2);
  // common subexpressions
  const Scalar x0 = std::cos(angles_0);
  const Scalar x1 = std::cos(angles_2);
  const Scalar x2 = std::cos(angles_1);
  const Scalar x3 = std::sin(angles_0);
  const Scalar x4 = std::sin(angles_2);
  const Scalar x5 = x3*x4;
  const Scalar x6 = std::sin(angles_1);
  const Scalar x7 = x1*x3;
  const Scalar x8 = x0*x4;
  // outputs
  out_C(0, 0) = x0*x1 - x2*x5;
  out_C(0, 1) = x4*x6;
  out_C(0, 2) = 0 - (x7 + x2*x8);
  out_C(1, 0) = x3*x6;
  out_C(1, 1) = x2;
  out_C(1, 2) = x0*x6;
  out_C(2, 0) = x8 + x2*x7;
  out_C(2, 1) = -x1*x6;
  out_C(2, 2) = x0*x1*x2 - x5;
}

// C_ba = C_z(a3) C_y(a2) C_x(a1), angles in the order applied (moving axes). Notes eq.
// (2.20)-(2.24).
//
// angles : Eigen::Matrix<Scalar, 3, 1>
// out_C : Eigen::Matrix<Scalar, 3, 3>
template <typename Scalar>
void dcm_from_euler_xyz(const Eigen::Matrix<Scalar, 3, 1>& angles,
    Eigen::Matrix<Scalar, 3, 3>& out_C) noexcept {
  // inputs
  const Scalar angles_0 = angles(0);
  const Scalar angles_1 = angles(1);
  const Scalar angles_2 = angles(2);
  // common subexpressions
  const Scalar x0 = std::cos(angles_1);
  const Scalar x1 = std::cos(angles_2);
  const Scalar x2 = std::sin(angles_2);
  const Scalar x3 = std::cos(angles_0);
  const Scalar x4 = x2*x3;
  const Scalar x5 = std::sin(angles_1);
  const Scalar x6 = std::sin(angles_0);
  const Scalar x7 = x1*x6;
  const Scalar x8 = x2*x6;
  // outputs
  out_C(0, 0) = x0*x1;
  out_C(0, 1) = x4 + x5*x7;
  out_C(0, 2) = x8 - x1*x3*x5;
  out_C(1, 0) = -x0*x2;
  out_C(1, 1) = x1*x3 - x5*x8;
  out_C(1, 2) = x7 + x4*x5;
  out_C(2, 0) = x5;
  out_C(2, 1) = -x0*x6;
  out_C(2, 2) = x0*x3;
}

// C_ba = C_x(a3) C_z(a2) C_y(a1), angles in the order applied (moving axes). Notes eq.
// (2.20)-(2.24).
//
// angles : Eigen::Matrix<Scalar, 3, 1>
// out_C : Eigen::Matrix<Scalar, 3, 3>
template <typename Scalar>
void dcm_from_euler_yzx(const Eigen::Matrix<Scalar, 3, 1>& angles,
    Eigen::Matrix<Scalar, 3, 3>& out_C) noexcept {
  // inputs
  const Scalar angles_0 = angles(0);
  const Scalar angles_1 = angles(1);
  const Scalar angles_2 = angles(2);
  // common subexpressions
  const Scalar x0 = std::cos(angles_0);
  const Scalar x1 = std::cos(angles_1);
  const Scalar x2 = std::sin(angles_1);
  const Scalar x3 = std::sin(angles_0);
  const Scalar x4 = std::sin(angles_2);
  const Scalar x5 = x3*x4;
  const Scalar x6 = std::cos(angles_2);
  const Scalar x7 = x0*x4;
  const Scalar x8 = x3*x6;
  // outputs
  out_C(0, 0) = x0*x1;
  out_C(0, 1) = x2;
  out_C(0, 2) = -x1*x3;
  out_C(1, 0) = x5 - x0*x2*x6;
  out_C(1, 1) = x1*x6;
  out_C(1, 2) = x7 + x2*x8;
  out_C(2, 0) = x8 + x2*x7;
  out_C(2, 1) = -x1*x4;
  out_C(2, 2) = x0*x6 - x2*x5;
}

// C_ba = C_y(a3) C_x(a2) C_z(a1), angles in the order applied (moving axes). Notes eq.
// (2.20)-(2.24).
//
// angles : Eigen::Matrix<Scalar, 3, 1>
// out_C : Eigen::Matrix<Scalar, 3, 3>
template <typename Scalar>
void dcm_from_euler_zxy(const Eigen::Matrix<Scalar, 3, 1>& angles,
    Eigen::Matrix<Scalar, 3, 3>& out_C) noexcept {
  // inputs
  const Scalar angles_0 = angles(0);
  const Scalar angles_1 = angles(1);
  const Scalar angles_2 = angles(2);
  // common subexpressions
  const Scalar x0 = std::cos(angles_0);
  const Scalar x1 = std::cos(angles_2);
  const Scalar x2 = std::sin(angles_1);
  const Scalar x3 = std::sin(angles_0);
  const Scalar x4 = std::sin(angles_2);
  const Scalar x5 = x3*x4;
  const Scalar x6 = x1*x3;
  const Scalar x7 = x0*x4;
  const Scalar x8 = std::cos(angles_1);
  // outputs
  out_C(0, 0) = x0*x1 - x2*x5;
  out_C(0, 1) = x6 + x2*x7;
  out_C(0, 2) = -x4*x8;
  out_C(1, 0) = -x3*x8;
  out_C(1, 1) = x0*x8;
  out_C(1, 2) = x2;
  out_C(2, 0) = x7 + x2*x6;
  out_C(2, 1) = x5 - x0*x1*x2;
  out_C(2, 2) = x1*x8;
}

// C_ba = C_y(a3) C_z(a2) C_x(a1), angles in the order applied (moving axes). Notes eq.
// (2.20)-(2.24).
//
// angles : Eigen::Matrix<Scalar, 3, 1>
// out_C : Eigen::Matrix<Scalar, 3, 3>
template <typename Scalar>
void dcm_from_euler_xzy(const Eigen::Matrix<Scalar, 3, 1>& angles,
    Eigen::Matrix<Scalar, 3, 3>& out_C) noexcept {
  // inputs
  const Scalar angles_0 = angles(0);
  const Scalar angles_1 = angles(1);
  const Scalar angles_2 = angles(2);
  // common subexpressions
  const Scalar x0 = std::cos(angles_1);
  const Scalar x1 = std::cos(angles_2);
  const Scalar x2 = std::sin(angles_0);
  const Scalar x3 = std::sin(angles_2);
  const Scalar x4 = x2*x3;
  const Scalar x5 = std::sin(angles_1);
  const Scalar x6 = std::cos(angles_0);
  const Scalar x7 = x1*x6;
  const Scalar x8 = x1*x2;
  // outputs
  out_C(0, 0) = x0*x1;
  out_C(0, 1) = x4 + x5*x7;
  out_C(0, 2) = x5*x8 - x3*x6;
  out_C(1, 0) = -x5;
  out_C(1, 1) = x0*x6;
  out_C(1, 2) = x0*x2;
  out_C(2, 0) = x0*x3;
  out_C(2, 1) = x3*x5*x6 - x8;
  out_C(2, 2) = x7 + x4*x5;
}

// C_ba = C_x(a3) C_y(a2) C_z(a1), angles in the order applied (moving axes). Notes eq.
// (2.20)-(2.24).
//
// angles : Eigen::Matrix<Scalar, 3, 1>
// out_C : Eigen::Matrix<Scalar, 3, 3>
template <typename Scalar>
void dcm_from_euler_zyx(const Eigen::Matrix<Scalar, 3, 1>& angles,
    Eigen::Matrix<Scalar, 3, 3>& out_C) noexcept {
  // inputs
  const Scalar angles_0 = angles(0);
  const Scalar angles_1 = angles(1);
  const Scalar angles_2 = angles(2);
  // common subexpressions
  const Scalar x0 = std::cos(angles_0);
  const Scalar x1 = std::cos(angles_1);
  const Scalar x2 = std::sin(angles_0);
  const Scalar x3 = std::sin(angles_1);
  const Scalar x4 = std::cos(angles_2);
  const Scalar x5 = x2*x4;
  const Scalar x6 = std::sin(angles_2);
  const Scalar x7 = x0*x4;
  const Scalar x8 = x2*x6;
  // outputs
  out_C(0, 0) = x0*x1;
  out_C(0, 1) = x1*x2;
  out_C(0, 2) = -x3;
  out_C(1, 0) = x0*x3*x6 - x5;
  out_C(1, 1) = x7 + x3*x8;
  out_C(1, 2) = x1*x6;
  out_C(2, 0) = x8 + x3*x7;
  out_C(2, 1) = x3*x5 - x0*x6;
  out_C(2, 2) = x1*x4;
}

// C_ba = C_z(a3) C_x(a2) C_y(a1), angles in the order applied (moving axes). Notes eq.
// (2.20)-(2.24).
//
// angles : Eigen::Matrix<Scalar, 3, 1>
// out_C : Eigen::Matrix<Scalar, 3, 3>
template <typename Scalar>
void dcm_from_euler_yxz(const Eigen::Matrix<Scalar, 3, 1>& angles,
    Eigen::Matrix<Scalar, 3, 3>& out_C) noexcept {
  // inputs
  const Scalar angles_0 = angles(0);
  const Scalar angles_1 = angles(1);
  const Scalar angles_2 = angles(2);
  // common subexpressions
  const Scalar x0 = std::cos(angles_0);
  const Scalar x1 = std::cos(angles_2);
  const Scalar x2 = x0*x1;
  const Scalar x3 = std::sin(angles_1);
  const Scalar x4 = std::sin(angles_0);
  const Scalar x5 = std::sin(angles_2);
  const Scalar x6 = x4*x5;
  const Scalar x7 = std::cos(angles_1);
  const Scalar x8 = x1*x4;
  // outputs
  out_C(0, 0) = x2 + x3*x6;
  out_C(0, 1) = x5*x7;
  out_C(0, 2) = x0*x3*x5 - x8;
  out_C(1, 0) = x3*x8 - x0*x5;
  out_C(1, 1) = x1*x7;
  out_C(1, 2) = x6 + x2*x3;
  out_C(2, 0) = x4*x7;
  out_C(2, 1) = -x3;
  out_C(2, 2) = x0*x7;
}

// Regular zxz angles by atan2, and the first angle at gimbal lock with the third set to 0 (notes
// (2.23), (2.25) corrected: atan2 for the quadrant; in (2.25) theta and phi swapped back and a sign
// restored). Notes eq. (2.23), (2.25), corrected.
//
// C : Eigen::Matrix<Scalar, 3, 3>
// out_angles : Eigen::Matrix<Scalar, 3, 1>
// out_first_locked : Scalar
template <typename Scalar>
void euler_from_dcm_zxz(const Eigen::Matrix<Scalar, 3, 3>& C,
    Eigen::Matrix<Scalar, 3, 1>& out_angles, Scalar& out_first_locked) noexcept {
  // inputs
  const Scalar C_00 = C(0, 0);
  const Scalar C_01 = C(0, 1);
  const Scalar C_02 = C(0, 2);
  const Scalar C_12 = C(1, 2);
  const Scalar C_20 = C(2, 0);
  const Scalar C_21 = C(2, 1);
  const Scalar C_22 = C(2, 2);
  // outputs
  out_angles(0) = std::atan2(C_20, -C_21);
  out_angles(1) = std::atan2(std::sqrt((C_20*C_20) + (C_21*C_21)), C_22);
  out_angles(2) = std::atan2(C_02, C_12);
  out_first_locked = std::atan2(C_01, C_00);
}

// Regular xyx angles by atan2, and the first angle at gimbal lock with the third set to 0 (notes
// (2.23), (2.25) corrected: atan2 for the quadrant; in (2.25) theta and phi swapped back and a sign
// restored). Notes eq. (2.23), (2.25), corrected.
//
// C : Eigen::Matrix<Scalar, 3, 3>
// out_angles : Eigen::Matrix<Scalar, 3, 1>
// out_first_locked : Scalar
template <typename Scalar>
void euler_from_dcm_xyx(const Eigen::Matrix<Scalar, 3, 3>& C,
    Eigen::Matrix<Scalar, 3, 1>& out_angles, Scalar& out_first_locked) noexcept {
  // inputs
  const Scalar C_00 = C(0, 0);
  const Scalar C_01 = C(0, 1);
  const Scalar C_02 = C(0, 2);
  const Scalar C_10 = C(1, 0);
  const Scalar C_11 = C(1, 1);
  const Scalar C_12 = C(1, 2);
  const Scalar C_20 = C(2, 0);
  // outputs
  out_angles(0) = std::atan2(C_01, -C_02);
  out_angles(1) = std::atan2(std::sqrt((C_01*C_01) + (C_02*C_02)), C_00);
  out_angles(2) = std::atan2(C_10, C_20);
  out_first_locked = std::atan2(C_12, C_11);
}

// Regular yzy angles by atan2, and the first angle at gimbal lock with the third set to 0 (notes
// (2.23), (2.25) corrected: atan2 for the quadrant; in (2.25) theta and phi swapped back and a sign
// restored). Notes eq. (2.23), (2.25), corrected.
//
// C : Eigen::Matrix<Scalar, 3, 3>
// out_angles : Eigen::Matrix<Scalar, 3, 1>
// out_first_locked : Scalar
template <typename Scalar>
void euler_from_dcm_yzy(const Eigen::Matrix<Scalar, 3, 3>& C,
    Eigen::Matrix<Scalar, 3, 1>& out_angles, Scalar& out_first_locked) noexcept {
  // inputs
  const Scalar C_01 = C(0, 1);
  const Scalar C_10 = C(1, 0);
  const Scalar C_11 = C(1, 1);
  const Scalar C_12 = C(1, 2);
  const Scalar C_20 = C(2, 0);
  const Scalar C_21 = C(2, 1);
  const Scalar C_22 = C(2, 2);
  // outputs
  out_angles(0) = std::atan2(C_12, -C_10);
  out_angles(1) = std::atan2(std::sqrt((C_10*C_10) + (C_12*C_12)), C_11);
  out_angles(2) = std::atan2(C_21, C_01);
  out_first_locked = std::atan2(C_20, C_22);
}

// Regular zyz angles by atan2, and the first angle at gimbal lock with the third set to 0 (notes
// (2.23), (2.25) corrected: atan2 for the quadrant; in (2.25) theta and phi swapped back and a sign
// restored). Notes eq. (2.23), (2.25), corrected.
//
// C : Eigen::Matrix<Scalar, 3, 3>
// out_angles : Eigen::Matrix<Scalar, 3, 1>
// out_first_locked : Scalar
template <typename Scalar>
void euler_from_dcm_zyz(const Eigen::Matrix<Scalar, 3, 3>& C,
    Eigen::Matrix<Scalar, 3, 1>& out_angles, Scalar& out_first_locked) noexcept {
  // inputs
  const Scalar C_02 = C(0, 2);
  const Scalar C_10 = C(1, 0);
  const Scalar C_11 = C(1, 1);
  const Scalar C_12 = C(1, 2);
  const Scalar C_20 = C(2, 0);
  const Scalar C_21 = C(2, 1);
  const Scalar C_22 = C(2, 2);
  // outputs
  out_angles(0) = std::atan2(C_21, C_20);
  out_angles(1) = std::atan2(std::sqrt((C_20*C_20) + (C_21*C_21)), C_22);
  out_angles(2) = std::atan2(C_12, -C_02);
  out_first_locked = std::atan2(-C_10, C_11);
}

// Regular xzx angles by atan2, and the first angle at gimbal lock with the third set to 0 (notes
// (2.23), (2.25) corrected: atan2 for the quadrant; in (2.25) theta and phi swapped back and a sign
// restored). Notes eq. (2.23), (2.25), corrected.
//
// C : Eigen::Matrix<Scalar, 3, 3>
// out_angles : Eigen::Matrix<Scalar, 3, 1>
// out_first_locked : Scalar
template <typename Scalar>
void euler_from_dcm_xzx(const Eigen::Matrix<Scalar, 3, 3>& C,
    Eigen::Matrix<Scalar, 3, 1>& out_angles, Scalar& out_first_locked) noexcept {
  // inputs
  const Scalar C_00 = C(0, 0);
  const Scalar C_01 = C(0, 1);
  const Scalar C_02 = C(0, 2);
  const Scalar C_10 = C(1, 0);
  const Scalar C_20 = C(2, 0);
  const Scalar C_21 = C(2, 1);
  const Scalar C_22 = C(2, 2);
  // outputs
  out_angles(0) = std::atan2(C_02, C_01);
  out_angles(1) = std::atan2(std::sqrt((C_01*C_01) + (C_02*C_02)), C_00);
  out_angles(2) = std::atan2(C_20, -C_10);
  out_first_locked = std::atan2(-C_21, C_22);
}

// Regular yxy angles by atan2, and the first angle at gimbal lock with the third set to 0 (notes
// (2.23), (2.25) corrected: atan2 for the quadrant; in (2.25) theta and phi swapped back and a sign
// restored). Notes eq. (2.23), (2.25), corrected.
//
// C : Eigen::Matrix<Scalar, 3, 3>
// out_angles : Eigen::Matrix<Scalar, 3, 1>
// out_first_locked : Scalar
template <typename Scalar>
void euler_from_dcm_yxy(const Eigen::Matrix<Scalar, 3, 3>& C,
    Eigen::Matrix<Scalar, 3, 1>& out_angles, Scalar& out_first_locked) noexcept {
  // inputs
  const Scalar C_00 = C(0, 0);
  const Scalar C_01 = C(0, 1);
  const Scalar C_02 = C(0, 2);
  const Scalar C_10 = C(1, 0);
  const Scalar C_11 = C(1, 1);
  const Scalar C_12 = C(1, 2);
  const Scalar C_21 = C(2, 1);
  // outputs
  out_angles(0) = std::atan2(C_10, C_12);
  out_angles(1) = std::atan2(std::sqrt((C_10*C_10) + (C_12*C_12)), C_11);
  out_angles(2) = std::atan2(C_01, -C_21);
  out_first_locked = std::atan2(-C_02, C_00);
}

// Regular xyz angles by atan2, and the first angle at gimbal lock with the third set to 0 (notes
// (2.23), (2.25) corrected: atan2 for the quadrant; in (2.25) theta and phi swapped back and a sign
// restored). Notes eq. (2.23), (2.25), corrected.
//
// C : Eigen::Matrix<Scalar, 3, 3>
// out_angles : Eigen::Matrix<Scalar, 3, 1>
// out_first_locked : Scalar
template <typename Scalar>
void euler_from_dcm_xyz(const Eigen::Matrix<Scalar, 3, 3>& C,
    Eigen::Matrix<Scalar, 3, 1>& out_angles, Scalar& out_first_locked) noexcept {
  // inputs
  const Scalar C_00 = C(0, 0);
  const Scalar C_10 = C(1, 0);
  const Scalar C_11 = C(1, 1);
  const Scalar C_12 = C(1, 2);
  const Scalar C_20 = C(2, 0);
  const Scalar C_21 = C(2, 1);
  const Scalar C_22 = C(2, 2);
  // outputs
  out_angles(0) = std::atan2(-C_21, C_22);
  out_angles(1) = std::atan2(C_20, std::sqrt((C_21*C_21) + (C_22*C_22)));
  out_angles(2) = std::atan2(-C_10, C_00);
  out_first_locked = std::atan2(C_12, C_11);
}

// Regular yzx angles by atan2, and the first angle at gimbal lock with the third set to 0 (notes
// (2.23), (2.25) corrected: atan2 for the quadrant; in (2.25) theta and phi swapped back and a sign
// restored). Notes eq. (2.23), (2.25), corrected.
//
// C : Eigen::Matrix<Scalar, 3, 3>
// out_angles : Eigen::Matrix<Scalar, 3, 1>
// out_first_locked : Scalar
template <typename Scalar>
void euler_from_dcm_yzx(const Eigen::Matrix<Scalar, 3, 3>& C,
    Eigen::Matrix<Scalar, 3, 1>& out_angles, Scalar& out_first_locked) noexcept {
  // inputs
  const Scalar C_00 = C(0, 0);
  const Scalar C_01 = C(0, 1);
  const Scalar C_02 = C(0, 2);
  const Scalar C_11 = C(1, 1);
  const Scalar C_20 = C(2, 0);
  const Scalar C_21 = C(2, 1);
  const Scalar C_22 = C(2, 2);
  // outputs
  out_angles(0) = std::atan2(-C_02, C_00);
  out_angles(1) = std::atan2(C_01, std::sqrt((C_00*C_00) + (C_02*C_02)));
  out_angles(2) = std::atan2(-C_21, C_11);
  out_first_locked = std::atan2(C_20, C_22);
}

// Regular zxy angles by atan2, and the first angle at gimbal lock with the third set to 0 (notes
// (2.23), (2.25) corrected: atan2 for the quadrant; in (2.25) theta and phi swapped back and a sign
// restored). Notes eq. (2.23), (2.25), corrected.
//
// C : Eigen::Matrix<Scalar, 3, 3>
// out_angles : Eigen::Matrix<Scalar, 3, 1>
// out_first_locked : Scalar
template <typename Scalar>
void euler_from_dcm_zxy(const Eigen::Matrix<Scalar, 3, 3>& C,
    Eigen::Matrix<Scalar, 3, 1>& out_angles, Scalar& out_first_locked) noexcept {
  // inputs
  const Scalar C_00 = C(0, 0);
  const Scalar C_01 = C(0, 1);
  const Scalar C_02 = C(0, 2);
  const Scalar C_10 = C(1, 0);
  const Scalar C_11 = C(1, 1);
  const Scalar C_12 = C(1, 2);
  const Scalar C_22 = C(2, 2);
  // outputs
  out_angles(0) = std::atan2(-C_10, C_11);
  out_angles(1) = std::atan2(C_12, std::sqrt((C_10*C_10) + (C_11*C_11)));
  out_angles(2) = std::atan2(-C_02, C_22);
  out_first_locked = std::atan2(C_01, C_00);
}

// Regular xzy angles by atan2, and the first angle at gimbal lock with the third set to 0 (notes
// (2.23), (2.25) corrected: atan2 for the quadrant; in (2.25) theta and phi swapped back and a sign
// restored). Notes eq. (2.23), (2.25), corrected.
//
// C : Eigen::Matrix<Scalar, 3, 3>
// out_angles : Eigen::Matrix<Scalar, 3, 1>
// out_first_locked : Scalar
template <typename Scalar>
void euler_from_dcm_xzy(const Eigen::Matrix<Scalar, 3, 3>& C,
    Eigen::Matrix<Scalar, 3, 1>& out_angles, Scalar& out_first_locked) noexcept {
  // inputs
  const Scalar C_00 = C(0, 0);
  const Scalar C_10 = C(1, 0);
  const Scalar C_11 = C(1, 1);
  const Scalar C_12 = C(1, 2);
  const Scalar C_20 = C(2, 0);
  const Scalar C_21 = C(2, 1);
  const Scalar C_22 = C(2, 2);
  // outputs
  out_angles(0) = std::atan2(C_12, C_11);
  out_angles(1) = std::atan2(-C_10, std::sqrt((C_11*C_11) + (C_12*C_12)));
  out_angles(2) = std::atan2(C_20, C_00);
  out_first_locked = std::atan2(-C_21, C_22);
}

// Regular zyx angles by atan2, and the first angle at gimbal lock with the third set to 0 (notes
// (2.23), (2.25) corrected: atan2 for the quadrant; in (2.25) theta and phi swapped back and a sign
// restored). Notes eq. (2.23), (2.25), corrected.
//
// C : Eigen::Matrix<Scalar, 3, 3>
// out_angles : Eigen::Matrix<Scalar, 3, 1>
// out_first_locked : Scalar
template <typename Scalar>
void euler_from_dcm_zyx(const Eigen::Matrix<Scalar, 3, 3>& C,
    Eigen::Matrix<Scalar, 3, 1>& out_angles, Scalar& out_first_locked) noexcept {
  // inputs
  const Scalar C_00 = C(0, 0);
  const Scalar C_01 = C(0, 1);
  const Scalar C_02 = C(0, 2);
  const Scalar C_10 = C(1, 0);
  const Scalar C_11 = C(1, 1);
  const Scalar C_12 = C(1, 2);
  const Scalar C_22 = C(2, 2);
  // outputs
  out_angles(0) = std::atan2(C_01, C_00);
  out_angles(1) = std::atan2(-C_02, std::sqrt((C_00*C_00) + (C_01*C_01)));
  out_angles(2) = std::atan2(C_12, C_22);
  out_first_locked = std::atan2(-C_10, C_11);
}

// Regular yxz angles by atan2, and the first angle at gimbal lock with the third set to 0 (notes
// (2.23), (2.25) corrected: atan2 for the quadrant; in (2.25) theta and phi swapped back and a sign
// restored). Notes eq. (2.23), (2.25), corrected.
//
// C : Eigen::Matrix<Scalar, 3, 3>
// out_angles : Eigen::Matrix<Scalar, 3, 1>
// out_first_locked : Scalar
template <typename Scalar>
void euler_from_dcm_yxz(const Eigen::Matrix<Scalar, 3, 3>& C,
    Eigen::Matrix<Scalar, 3, 1>& out_angles, Scalar& out_first_locked) noexcept {
  // inputs
  const Scalar C_00 = C(0, 0);
  const Scalar C_01 = C(0, 1);
  const Scalar C_02 = C(0, 2);
  const Scalar C_11 = C(1, 1);
  const Scalar C_20 = C(2, 0);
  const Scalar C_21 = C(2, 1);
  const Scalar C_22 = C(2, 2);
  // outputs
  out_angles(0) = std::atan2(C_20, C_22);
  out_angles(1) = std::atan2(-C_21, std::sqrt((C_20*C_20) + (C_22*C_22)));
  out_angles(2) = std::atan2(C_01, C_11);
  out_first_locked = std::atan2(-C_02, C_00);
}

}  // namespace rigidmotion::generated

#endif  // RIGIDMOTION_EULER_HPP
