// The types of the notes' §4.1.1: Matrix<float, 3, 1> of line 26 is not Vector3d, "the same"
// by the comment of line 25, and `auto` on line 60 holds a product expression, not a matrix.
// What it prints is is_same.stdout.
#include <iostream>
#include <type_traits>
#include <Eigen/Core>
using namespace Eigen;

int main()
{
    Matrix<float, 2, 3> matrix_23;
    Vector3d v_3d;
    auto result = matrix_23.cast<double>() * v_3d;
    using Cast = CwiseUnaryOp<internal::scalar_cast_op<float, double>, const Matrix<float, 2, 3>>;
    std::cout << std::boolalpha
              << "Vector3d is Matrix<float, 3, 1>: "
              << std::is_same<Vector3d, Matrix<float, 3, 1>>::value << "\n"
              << "Vector3d is Matrix<double, 3, 1>: "
              << std::is_same<Vector3d, Matrix<double, 3, 1>>::value << "\n"
              << "Vector3f is Matrix<float, 3, 1>: "
              << std::is_same<Vector3f, Matrix<float, 3, 1>>::value << "\n"
              << "auto result is Matrix<double, 2, 1>: "
              << std::is_same<decltype(result), Matrix<double, 2, 1>>::value << "\n"
              << "auto result is Product<CwiseUnaryOp<scalar_cast_op<float, double>, ...>, "
                 "Matrix<double, 3, 1>>: "
              << std::is_same<decltype(result), Product<Cast, Matrix<double, 3, 1>>>::value
              << "\n";
    return 0;
}
