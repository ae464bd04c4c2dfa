// Line 57 of the notes' §4.1.1 uncommented, with the declarations it needs (lines 20, 24, 26
// and 53-54): a float matrix times a double vector, which does not compile (expected.yml).
#include <Eigen/Core>
using namespace Eigen;

int main()
{
    Matrix<float, 2, 3> matrix_23;
    Vector3d v_3d;
    matrix_23 << 1, 2, 3, 4, 5, 6;
    v_3d << 3, 2, 1;

    // 但是在Eigen里你不能混合两种不同类型的矩阵, 像这样是错的
    Matrix<double, 2, 1> result_wrong_type = matrix_23 * v_3d;
    return 0;
}
