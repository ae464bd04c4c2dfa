// The geometry program of the chapter "From Eigen to NumPy" (Eigen 3.4); what
// it prints is eigen_geometry.stdout, compared with a live run by the tests.
#include <iostream>
#include <iomanip>
#include <Eigen/Core>
#include <Eigen/Geometry>
using namespace Eigen;
int main() {
  std::cout << std::setprecision(17);
  Vector3d e(1.0 / 3, 2.0 / 3, 2.0 / 3);
  AngleAxisd aa(2.0, e);
  Isometry3d T = Isometry3d::Identity();
  T.rotate(aa);
  T.pretranslate(Vector3d(0.5, -1.0, 2.0));
  std::cout << "T.matrix() =\n" << T.matrix() << "\n";
  std::cout << "T * p =\n" << (T * Vector3d(1.0, 2.0, 3.0)).transpose() << "\n";
  std::cout << "T.inverse().matrix() =\n" << T.inverse().matrix() << "\n";
  std::cout << "eulerAngles(2, 1, 0) =\n"
            << aa.matrix().eulerAngles(2, 1, 0).transpose() << "\n";
  Matrix3d R2 = (AngleAxisd(-0.3, Vector3d::UnitZ())
                 * AngleAxisd(0.2, Vector3d::UnitY())
                 * AngleAxisd(0.1, Vector3d::UnitX())).toRotationMatrix();
  std::cout << "eulerAngles(2, 1, 0) of yaw -0.3 =\n"
            << R2.eulerAngles(2, 1, 0).transpose() << "\n";
  Quaterniond q(0.5, 0.5, -0.5, 0.5);
  std::cout << "coeffs =\n" << q.coeffs().transpose() << "\n";
  std::cout << "x of Quaterniond(Vector4d(1,2,3,4)) = "
            << Quaterniond(Vector4d(1,2,3,4)).x() << "\n";
}
