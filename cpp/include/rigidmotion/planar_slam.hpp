// Generated from book/slam_problem.ipynb by rigidmotion.codegen — do not edit.
// Regenerate with `make export` after changing the notebook.
//
// Planar SLAM: body-frame odometry and range-bearing observation (notes §1.4).
//
// The kernels of rigidmotion._generated.planar_slam, derived in book/slam_problem.ipynb, printed
// from the same common-subexpression-eliminated scalar expressions, as function templates on the
// scalar type in the namespace rigidmotion::generated. A vector item is an Eigen::Matrix<Scalar, n,
// 1> (a quaternion [w, x, y, z], scalar first), a matrix item an Eigen::Matrix<Scalar, n, m>;
// outputs are written through the references out_<name>, and may be the same objects as inputs. A
// guarded kernel returns true when every output is written, and false, writing nothing, when its
// guard refuses the item (non-finite input, or outside the range where the closed form is valid);
// its bounds are those of rigidmotion.numerics, for double.
#ifndef RIGIDMOTION_PLANAR_SLAM_HPP
#define RIGIDMOTION_PLANAR_SLAM_HPP

#include <cmath>

#include <Eigen/Core>

namespace rigidmotion::generated {

// Pose after a body-frame odometry step u, heading wrapped by atan2. Notes eq. (1.1), (1.3)-(1.5).
//
// x : Eigen::Matrix<Scalar, 3, 1>
// u : Eigen::Matrix<Scalar, 3, 1>
// out_x_next : Eigen::Matrix<Scalar, 3, 1>
template <typename Scalar>
void planar_motion(const Eigen::Matrix<Scalar, 3, 1>& x, const Eigen::Matrix<Scalar, 3, 1>& u,
    Eigen::Matrix<Scalar, 3, 1>& out_x_next) noexcept {
  // inputs
  const Scalar x_0 = x(0);
  const Scalar x_1 = x(1);
  const Scalar x_2 = x(2);
  const Scalar u_0 = u(0);
  const Scalar u_1 = u(1);
  const Scalar u_2 = u(2);
  // common subexpressions
  const Scalar x0 = std::cos(x_2);
  const Scalar x1 = std::sin(x_2);
  const Scalar x2 = u_2 + x_2;
  // outputs
  out_x_next(0) = x_0 + u_0*x0 - u_1*x1;
  out_x_next(1) = x_1 + u_1*x0 + u_0*x1;
  out_x_next(2) = std::atan2(std::sin(x2), std::cos(x2));
}

// Jacobians F = df/dx and G = df/du of the body-frame motion model. Notes eq. (1.1), (1.3)-(1.5).
//
// x : Eigen::Matrix<Scalar, 3, 1>
// u : Eigen::Matrix<Scalar, 3, 1>
// out_F : Eigen::Matrix<Scalar, 3, 3>
// out_G : Eigen::Matrix<Scalar, 3, 3>
template <typename Scalar>
void planar_motion_jacobians(const Eigen::Matrix<Scalar, 3, 1>& x,
    const Eigen::Matrix<Scalar, 3, 1>& u, Eigen::Matrix<Scalar, 3, 3>& out_F,
    Eigen::Matrix<Scalar, 3, 3>& out_G) noexcept {
  // inputs
  const Scalar x_2 = x(2);
  const Scalar u_0 = u(0);
  const Scalar u_1 = u(1);
  // common subexpressions
  const Scalar x0 = std::sin(x_2);
  const Scalar x1 = std::cos(x_2);
  // outputs
  out_F(0, 0) = 1;
  out_F(0, 1) = 0;
  out_F(0, 2) = 0 - (u_0*x0 + u_1*x1);
  out_F(1, 0) = 0;
  out_F(1, 1) = 1;
  out_F(1, 2) = u_0*x1 - u_1*x0;
  out_F(2, 0) = 0;
  out_F(2, 1) = 0;
  out_F(2, 2) = 1;
  out_G(0, 0) = x1;
  out_G(0, 1) = -x0;
  out_G(0, 2) = 0;
  out_G(1, 0) = x0;
  out_G(1, 1) = x1;
  out_G(1, 2) = 0;
  out_G(2, 0) = 0;
  out_G(2, 1) = 0;
  out_G(2, 2) = 1;
}

// Range and heading-relative bearing (atan2) of landmark y seen from pose x (notes (1.7) corrected:
// atan2 for the quadrant, relative to the heading). Notes eq. (1.2), (1.6)-(1.7), corrected.
//
// x : Eigen::Matrix<Scalar, 3, 1>
// y : Eigen::Matrix<Scalar, 2, 1>
// out_z : Eigen::Matrix<Scalar, 2, 1>
template <typename Scalar>
void range_bearing(const Eigen::Matrix<Scalar, 3, 1>& x, const Eigen::Matrix<Scalar, 2, 1>& y,
    Eigen::Matrix<Scalar, 2, 1>& out_z) noexcept {
  // inputs
  const Scalar x_0 = x(0);
  const Scalar x_1 = x(1);
  const Scalar x_2 = x(2);
  const Scalar y_0 = y(0);
  const Scalar y_1 = y(1);
  // common subexpressions
  const Scalar x0 = y_0 - x_0;
  const Scalar x1 = y_1 - x_1;
  const Scalar x2 = std::sin(x_2);
  const Scalar x3 = std::cos(x_2);
  // outputs
  out_z(0) = std::sqrt((x0*x0) + (x1*x1));
  out_z(1) = std::atan2(x1*x3 - x0*x2, x0*x3 + x1*x2);
}

// Jacobians H_x = dh/dx and H_y = dh/dy of the range-bearing model. Notes eq. (1.2), (1.6)-(1.7),
// corrected.
//
// x : Eigen::Matrix<Scalar, 3, 1>
// y : Eigen::Matrix<Scalar, 2, 1>
// out_H_x : Eigen::Matrix<Scalar, 2, 3>
// out_H_y : Eigen::Matrix<Scalar, 2, 2>
template <typename Scalar>
void range_bearing_jacobians(const Eigen::Matrix<Scalar, 3, 1>& x,
    const Eigen::Matrix<Scalar, 2, 1>& y, Eigen::Matrix<Scalar, 2, 3>& out_H_x,
    Eigen::Matrix<Scalar, 2, 2>& out_H_y) noexcept {
  // inputs
  const Scalar x_0 = x(0);
  const Scalar x_1 = x(1);
  const Scalar y_0 = y(0);
  const Scalar y_1 = y(1);
  // common subexpressions
  const Scalar x0 = y_0 - x_0;
  const Scalar x1 = y_1 - x_1;
  const Scalar x2 = (x0*x0) + (x1*x1);
  const Scalar x3 = (1/std::sqrt(x2));
  const Scalar x4 = x0*x3;
  const Scalar x5 = x1*x3;
  const Scalar x6 = (1/x2);
  const Scalar x7 = x1*x6;
  const Scalar x8 = x0*x6;
  // outputs
  out_H_x(0, 0) = -x4;
  out_H_x(0, 1) = -x5;
  out_H_x(0, 2) = 0;
  out_H_x(1, 0) = x7;
  out_H_x(1, 1) = -x8;
  out_H_x(1, 2) = -1;
  out_H_y(0, 0) = x4;
  out_H_y(0, 1) = x5;
  out_H_y(1, 0) = -x7;
  out_H_y(1, 1) = x8;
}

}  // namespace rigidmotion::generated

#endif  // RIGIDMOTION_PLANAR_SLAM_HPP
