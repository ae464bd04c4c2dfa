// The wrong product of §2.8.3 with dynamic sizes, a 2x3 times a 2x1 MatrixXd: it compiles, and
// only Eigen's run-time assertion refuses it, which -DNDEBUG leaves out (expected.yml).
#include <iostream>
#include <Eigen/Core>
using namespace Eigen;

int main()
{
    MatrixXd a = MatrixXd::Ones(2, 3);
    MatrixXd b = MatrixXd::Ones(2, 1);
    MatrixXd c = a * b;
    std::cout << c.rows() << "x" << c.cols() << "\n";
    return 0;
}
