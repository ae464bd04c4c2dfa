// Eigen's geometry module beside rigidmotion.hpp: the quantities from which the chapter "The
// derivations as C++" (book/cpp.ipynb) checks each row of its table of conventions. The
// chapter compiles this program and runs it; by hand, from the repository's root:
//
//   flags="-std=c++17 -O2 -Wall -Wextra -Werror -I cpp/include $(pkg-config --cflags eigen3)"
//   g++ $flags cpp/probes/eigen_conventions.cpp -o eigen_conventions && ./eigen_conventions
//
// Every line it prints is "<name> <rows> <cols>: <values, row by row>", each value rounded to
// nine decimals, far above the rounding errors of these computations (about 1e-15), and a value
// below 5e-10 in magnitude printed as 0, so that the output is the same on every machine. The
// program prints what Eigen and rigidmotion compute and compares nothing: the chapter does.
// The lines between "// [snippet <name>]" and "// [end]" are shown in the chapter.
#include <cmath>
#include <cstdio>
#include <optional>
#include <string>
#include <utility>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <unsupported/Eigen/MatrixFunctions>

#include <rigidmotion.hpp>

namespace {

namespace g = rigidmotion::generated;

template <typename Derived>
void print(const char* name, const Eigen::MatrixBase<Derived>& m) {
  std::printf("%s %d %d:", name, static_cast<int>(m.rows()), static_cast<int>(m.cols()));
  for (Eigen::Index i = 0; i < m.rows(); ++i) {
    for (Eigen::Index j = 0; j < m.cols(); ++j) {
      const double v = m(i, j);
      std::printf(" %.9f", std::abs(v) < 5e-10 ? 0.0 : v);
    }
  }
  std::printf("\n");
}

void print(const char* name, double v) {
  print(name, Eigen::Matrix<double, 1, 1>(v));
}

// A quaternion of Eigen as the 4-vector [w, x, y, z] of rigidmotion.
Eigen::Vector4d wxyz(const Eigen::Quaterniond& q) {
  return Eigen::Vector4d(q.w(), q.x(), q.y(), q.z());
}

// The 4x4 matrix of the twist xi = [rho, phi] (translation first).
Eigen::Matrix4d twist_matrix(const Eigen::Matrix<double, 6, 1>& xi) {
  Eigen::Matrix4d X = Eigen::Matrix4d::Zero();
  X.block<3, 3>(0, 0) << 0, -xi(5), xi(4), xi(5), 0, -xi(3), -xi(4), xi(3), 0;
  X.block<3, 1>(0, 3) = xi.head<3>();
  return X;
}

}  // namespace

int main() {
  print("eigen.version", EIGEN_WORLD_VERSION * 10000 + EIGEN_MAJOR_VERSION * 100
        + EIGEN_MINOR_VERSION);

  // -- storage order and constructor order of Quaterniond ---------------------------------
  const Eigen::Quaterniond q1234(1.0, 2.0, 3.0, 4.0);   // Quaterniond(w, x, y, z)
  print("eigen.q1234.wxyz", wxyz(q1234));
  print("eigen.q1234.coeffs", q1234.coeffs());
  print("eigen.q1234.data", Eigen::Map<const Eigen::Vector4d>(q1234.coeffs().data()));
  // the constructor from a 4-vector reads it in storage order, [x, y, z, w]
  print("eigen.q_of_vector4_1234.wxyz", wxyz(Eigen::Quaterniond(Eigen::Vector4d(1, 2, 3, 4))));

  // -- the rotation matrix of a quaternion -----------------------------------------------
  const Eigen::Vector4d q = Eigen::Vector4d(0.9, -0.3, 0.2, 0.4).normalized();   // [w, x, y, z]
  print("in.q", q);
  {
    // [snippet eigen rotation_matrix_from_quat]
    const Eigen::Quaterniond Q(q(0), q(1), q(2), q(3));   // w, x, y, z
    const Eigen::Matrix3d R = Q.toRotationMatrix();
    // [end]
    print("eigen.R_of_q", R);
  }
  {
    // [snippet rigidmotion rotation_matrix_from_quat]
    Eigen::Matrix3d R;
    const bool written = rigidmotion::generated::rotation_matrix_from_quat(q, R);
    // the function of rigidmotion.hpp: std::nullopt where the Python function raises
    const std::optional<Eigen::Matrix3d> R_or_none =
        rigidmotion::rotation_matrix_from_quat(q);
    // [end]
    print("rm.R_of_q.written", written ? 1.0 : 0.0);
    print("rm.R_of_q", R);
    print("rm.R_of_q.optional", *R_or_none);
  }
  // the same four numbers given to the 4-vector constructor
  print("eigen.R_of_q_as_vector4", Eigen::Quaterniond(q).toRotationMatrix());
  // a quaternion that is not of unit norm
  const Eigen::Vector4d q_long(1.0, 2.0, 3.0, 4.0);
  print("in.q_long", q_long);
  print("eigen.R_of_q_long", Eigen::Quaterniond(1.0, 2.0, 3.0, 4.0).toRotationMatrix());
  print("eigen.R_of_q_long_normalized",
        Eigen::Quaterniond(1.0, 2.0, 3.0, 4.0).normalized().toRotationMatrix());
  print("rm.R_of_q_long", *rigidmotion::rotation_matrix_from_quat(q_long));
  print("rm.R_of_zero_q.has_value",
        rigidmotion::rotation_matrix_from_quat(Eigen::Vector4d::Zero().eval()).has_value()
        ? 1.0 : 0.0);

  // -- the product of two quaternions ----------------------------------------------------
  const Eigen::Vector4d p = Eigen::Vector4d(0.3, 0.5, -0.7, 0.2).normalized();
  print("in.p", p);
  {
    // [snippet eigen quat_mul]
    const Eigen::Quaterniond P(p(0), p(1), p(2), p(3)), Q(q(0), q(1), q(2), q(3));
    const Eigen::Quaterniond PQ = P * Q;   // PQ.w(), PQ.x(), PQ.y(), PQ.z()
    // [end]
    print("eigen.pq", wxyz(PQ));
    print("eigen.R_of_pq", PQ.toRotationMatrix());
    print("eigen.R_of_p_times_R_of_q", P.toRotationMatrix() * Q.toRotationMatrix());
  }
  {
    // [snippet rigidmotion quat_mul]
    Eigen::Vector4d pq;
    rigidmotion::generated::quat_mul(p, q, pq);   // [w, x, y, z]
    // [end]
    print("rm.pq", pq);
    Eigen::Vector4d qp;
    g::quat_mul(q, p, qp);
    print("rm.qp", qp);
  }

  // -- AngleAxisd -------------------------------------------------------------------------
  const double angle = 2.0;
  const Eigen::Vector3d axis = Eigen::Vector3d(1.0, 2.0, 2.0) / 3.0;
  const Eigen::Vector3d v(1.0, 2.0, 3.0);
  print("in.angle", angle);
  print("in.axis", axis);
  print("in.v", v);
  const Eigen::AngleAxisd aa(angle, axis);
  print("eigen.R_of_angle_axis", aa.toRotationMatrix());
  print("eigen.angle_axis_times_v", aa * v);
  print("eigen.quarter_turn_z_times_x",
        Eigen::AngleAxisd(EIGEN_PI / 2, Eigen::Vector3d::UnitZ()) * Eigen::Vector3d::UnitX());
  {
    Eigen::Matrix3d R, C;
    g::rotation_matrix_from_rotvec(Eigen::Vector3d(angle * axis), R);
    g::dcm_from_axis_angle(axis, angle, C);
    print("rm.R_of_rotvec", R);
    print("rm.C_of_axis_angle", C);
    print("rm.R_of_rotvec_times_v", R * v);
  }

  // -- Quaterniond(Matrix3d) and the sign of q --------------------------------------------
  // 2.5 rad about an axis with a negative x component: trace < 0, largest diagonal entry R(0, 0)
  const Eigen::Matrix3d R_big =
      Eigen::AngleAxisd(2.5, Eigen::Vector3d(-1.0, 0.2, 0.1).normalized()).toRotationMatrix();
  const Eigen::Matrix3d R_small =
      Eigen::AngleAxisd(0.5, Eigen::Vector3d(-1.0, 0.2, 0.1).normalized()).toRotationMatrix();
  print("in.R_big", R_big);
  print("in.R_small", R_small);
  for (const auto& [name, R] : {std::pair{"big", R_big}, std::pair{"small", R_small}}) {
    const Eigen::Quaterniond QE(R);
    Eigen::Vector4d qr;
    const bool written = g::quat_from_rotation_matrix(R, qr);
    const std::string tag(name);
    print(("eigen.q_of_R_" + tag).c_str(), wxyz(QE));
    print(("rm.q_of_R_" + tag + ".written").c_str(), written ? 1.0 : 0.0);
    print(("rm.q_of_R_" + tag).c_str(), qr);
    print(("eigen.R_of_eigen_q_of_R_" + tag).c_str(), QE.toRotationMatrix());
    print(("rm.R_of_rm_q_of_R_" + tag).c_str(), *rigidmotion::rotation_matrix_from_quat(qr));
  }

  // -- Euler angles z-y-x -----------------------------------------------------------------
  const Eigen::Vector3d ypr(-0.3, 0.2, 0.1);   // yaw, pitch, roll
  print("in.ypr", ypr);
  const Eigen::Matrix3d R_zyx = (Eigen::AngleAxisd(ypr(0), Eigen::Vector3d::UnitZ())
                                 * Eigen::AngleAxisd(ypr(1), Eigen::Vector3d::UnitY())
                                 * Eigen::AngleAxisd(ypr(2), Eigen::Vector3d::UnitX()))
                                    .toRotationMatrix();
  print("eigen.R_zyx", R_zyx);
  const Eigen::Vector3d ea = R_zyx.eulerAngles(2, 1, 0);
  print("eigen.euler_zyx", ea);
  print("eigen.R_of_eigen_euler", (Eigen::AngleAxisd(ea(0), Eigen::Vector3d::UnitZ())
                                   * Eigen::AngleAxisd(ea(1), Eigen::Vector3d::UnitY())
                                   * Eigen::AngleAxisd(ea(2), Eigen::Vector3d::UnitX()))
                                      .toRotationMatrix());
  {
    Eigen::Vector3d angles, back;
    double first_locked = 0;
    g::euler_from_dcm_zyx(Eigen::Matrix3d(R_zyx.transpose()), angles, first_locked);
    Eigen::Matrix3d C;
    g::dcm_from_euler_zyx(angles, C);
    print("rm.euler_zyx", angles);
    print("rm.R_of_rm_euler", C.transpose());
  }

  // -- Isometry3d, transform and the SE(3) exponential ------------------------------------
  const Eigen::Vector3d t(0.5, -1.0, 2.0);
  print("in.t", t);
  {
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.rotate(aa);
    T.pretranslate(t);
    print("eigen.T", T.matrix());
    print("eigen.T_times_v", T * v);
    print("eigen.T_inverse", T.inverse().matrix());
    const Eigen::Matrix3d R = aa.toRotationMatrix();
    Eigen::Matrix4d Tr, Ti;
    Eigen::Vector3d Tv;
    g::transform(R, t, Tr);
    g::transform_point(R, t, v, Tv);
    g::transform_inv(R, t, Ti);
    print("rm.T", Tr);
    print("rm.T_times_v", Tv);
    print("rm.T_inv", Ti);
  }
  Eigen::Matrix<double, 6, 1> xi;
  xi << 0.5, -1.0, 2.0, 0.3, -0.6, 0.9;   // [rho, phi]: translation first
  print("in.xi", xi);
  {
    // [snippet eigen se3_exp]
    // Eigen has no SE(3) exponential: the matrix exponential of the unsupported module
    // (scaling and squaring of a Pade approximant), of the 4x4 twist matrix
    const Eigen::Matrix4d T = twist_matrix(xi).exp();
    // [end]
    print("eigen.exp_of_twist_matrix", T);
    // an Isometry3d that takes phi for the rotation and rho for the translation
    Eigen::Isometry3d T_naive = Eigen::Isometry3d::Identity();
    T_naive.rotate(Eigen::AngleAxisd(xi.tail<3>().norm(), xi.tail<3>().normalized()));
    T_naive.pretranslate(xi.head<3>());
    print("eigen.isometry_of_phi_and_rho", T_naive.matrix());
  }
  {
    // [snippet rigidmotion se3_exp]
    Eigen::Matrix4d T;
    const bool written = rigidmotion::generated::se3_exp(xi, T);   // xi = [rho, phi]
    // [end]
    print("rm.se3_exp.written", written ? 1.0 : 0.0);
    print("rm.se3_exp", T);
    Eigen::Matrix<double, 6, 1> swapped;
    swapped << xi.tail<3>(), xi.head<3>();
    g::se3_exp(swapped, T);
    print("rm.se3_exp_of_swapped_halves", T);
  }
  return 0;
}
