// Lines 3-6 of the snippet of the notes' §2.8.3 as printed, the "correct" version: its two
// alternatives declare the same name, which does not compile (expected.yml).
#include <Eigen/Core>

int main()
{
    Eigen::Matrix<float, 2, 3> matrix_23;
    Eigen::Vector3d v_3d;
    matrix_23 << 1, 2, 3, 4, 5, 6;
    v_3d << 3, 2, 1;

    // 正确写法
    Eigen::Matrix<double, 2, 1> result_correct_dimension = matrix_23.cast<double>() * v_3d;
    // 可以直接用 auto 类型,但是这样可能会造成后续不知道矩阵维度
    auto result_correct_dimension = matrix_23.cast<double>() * v_3d;
    return 0;
}
