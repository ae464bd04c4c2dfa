// The C++ form of the rigidmotion package: every generated header, and the functions that give
// a guarded kernel the behaviour of the Python function of the same name on invalid input.
//
// The kernels (namespace rigidmotion::generated, headers rigidmotion/<module>.hpp) are printed
// from the book's derivations by rigidmotion.codegen and must not be edited. A guarded kernel
// returns false, writing no output, where its guard refuses an item: a NaN or an infinity, or a
// value outside the range where its closed form is valid, which includes valid but extreme
// input (a quaternion of norm 1e-200, say). The Python package then takes a careful path; the
// functions below do what that path does for the quaternion conversions, and return
// std::nullopt exactly where the Python function raises ValueError (a zero quaternion, a NaN or
// an infinity). They allocate nothing and throw nothing.
//
// Invalid-input policy of the other guarded kernels (the conversions from a matrix): use the
// kernel and its bool; the Python package's checks of a matrix (orthogonality, determinant
// window) are not ported.
#ifndef RIGIDMOTION_HPP
#define RIGIDMOTION_HPP

#include <cmath>
#include <optional>

#include <Eigen/Core>

#include <rigidmotion/axis_angle.hpp>
#include <rigidmotion/dcm.hpp>
#include <rigidmotion/euler.hpp>
#include <rigidmotion/euler_parameters.hpp>
#include <rigidmotion/planar_slam.hpp>
#include <rigidmotion/quaternion.hpp>
#include <rigidmotion/quaternion_lie.hpp>
#include <rigidmotion/quaternion_rotation.hpp>
#include <rigidmotion/registration.hpp>
#include <rigidmotion/se3.hpp>
#include <rigidmotion/so3.hpp>
#include <rigidmotion/transforms.hpp>
#include <rigidmotion/vectors.hpp>

namespace rigidmotion {

template <typename Scalar>
using Vector3 = Eigen::Matrix<Scalar, 3, 1>;
template <typename Scalar>
using Vector4 = Eigen::Matrix<Scalar, 4, 1>;
template <typename Scalar>
using Matrix3 = Eigen::Matrix<Scalar, 3, 3>;

// 2^-e x, with e the binary exponent of the largest magnitude of x (0 for a zero x): exact, and
// its largest component in [0.5, 1) (rigidmotion.numerics.exponent_of_largest).
template <typename Scalar, int Rows>
Eigen::Matrix<Scalar, Rows, 1> scaled_by_largest(const Eigen::Matrix<Scalar, Rows, 1>& x,
                                                 int& e) noexcept {
  e = 0;
  std::frexp(x.cwiseAbs().maxCoeff(), &e);
  Eigen::Matrix<Scalar, Rows, 1> s;
  for (int i = 0; i < Rows; ++i) {
    s(i) = std::ldexp(x(i), -e);
  }
  return s;
}

// q / |q| for a finite, non-zero quaternion, whatever its magnitude (std::nullopt for zero, a
// NaN or an infinity): q is first scaled by the power of two of its largest component, so that
// its sum of squares neither underflows nor overflows, with the operations of
// rigidmotion.numerics.unit_rows in their order.
template <typename Scalar>
std::optional<Vector4<Scalar>> unit_quat(const Vector4<Scalar>& q) noexcept {
  if (!q.allFinite()) {
    return std::nullopt;
  }
  int e = 0;
  const Vector4<Scalar> s = scaled_by_largest(q, e);
  const Scalar n2 = ((s(0) * s(0) + s(1) * s(1)) + s(2) * s(2)) + s(3) * s(3);
  if (n2 == 0) {
    return std::nullopt;
  }
  const Scalar norm = std::sqrt(n2);
  return Vector4<Scalar>(s(0) / norm, s(1) / norm, s(2) / norm, s(3) / norm);
}

// The active rotation matrix R(q / |q|) (rigidmotion.rotation_matrix_from_quat).
template <typename Scalar>
std::optional<Matrix3<Scalar>> rotation_matrix_from_quat(const Vector4<Scalar>& q) noexcept {
  Matrix3<Scalar> R;
  if (generated::rotation_matrix_from_quat(q, R)) {
    return R;
  }
  const auto unit = unit_quat(q);
  if (!unit || !generated::rotation_matrix_from_quat(*unit, R)) {
    return std::nullopt;
  }
  return R;
}

// The passive rotation matrix (direction cosine matrix) C(q / |q|) = R(q / |q|)^T
// (rigidmotion.dcm_from_quat).
template <typename Scalar>
std::optional<Matrix3<Scalar>> dcm_from_quat(const Vector4<Scalar>& q) noexcept {
  Matrix3<Scalar> C;
  if (generated::dcm_from_quat(q, C)) {
    return C;
  }
  const auto unit = unit_quat(q);
  if (!unit || !generated::dcm_from_quat(*unit, C)) {
    return std::nullopt;
  }
  return C;
}

// The vector v rotated by the quaternion q, q v q^-1 (rigidmotion.quat_rotate): where the
// kernel's guard refuses the item, q is normalised and v scaled by the power of two of its
// largest component, rotated and scaled back, as the Python function does; std::nullopt for a
// zero q, a NaN or an infinity, or a result that overflows.
template <typename Scalar>
std::optional<Vector3<Scalar>> quat_rotate(const Vector4<Scalar>& q,
                                           const Vector3<Scalar>& v) noexcept {
  Vector3<Scalar> out;
  if (generated::quat_rotate(q, v, out)) {
    return out;
  }
  const auto unit = unit_quat(q);
  if (!unit || !v.allFinite()) {
    return std::nullopt;
  }
  int e = 0;
  const Vector3<Scalar> s = scaled_by_largest(v, e);
  generated::quat_rotate_unit(*unit, s, out);
  for (int i = 0; i < 3; ++i) {
    out(i) = std::ldexp(out(i), e);
    if (!std::isfinite(out(i))) {
      return std::nullopt;
    }
  }
  return out;
}

}  // namespace rigidmotion

#endif  // RIGIDMOTION_HPP
