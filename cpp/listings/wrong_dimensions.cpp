// Line 2 of the snippet of the notes' §2.8.3 uncommented, with the declarations of §4.1.1 it
// needs: a 2x1 product assigned to a fixed 2x3 matrix, which does not compile (expected.yml).
#include <Eigen/Core>

int main()
{
    Eigen::Matrix<float, 2, 3> matrix_23;
    Eigen::Vector3d v_3d;
    matrix_23 << 1, 2, 3, 4, 5, 6;
    v_3d << 3, 2, 1;

    // 错误示范
    Eigen::Matrix<double, 2, 3> result_wrong_dimension = matrix_23.cast<double>() * v_3d;
    return 0;
}
