// Every generated kernel evaluated on items read from a file, and what it computes printed, so
// that tests/test_cpp.py compares the C++ headers with the Python package.
//
//   rigidmotion_evaluate <cases file>
//
// The file is a sequence of cases: a line "<kernel> <number of items>", then a line per item
// with the components of its inputs, in the order of the kernel's parameters, each argument
// row-major, as C99 hexadecimal floats (exact both ways), "inf", "-inf" or "nan". For each case
// the program prints the same first line and a line per item: 1 and the components of its
// outputs (in the same layout), or 0 alone where a guarded kernel refused the item.
//
// The dispatch table kernels.inc (one branch per kernel, which also instantiates the kernel for
// float or long double) is written by the test from the kernels' signatures: a kernel of the
// Python package that a header lacks does not compile.
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <string>

#include <Eigen/Core>

namespace evaluate_io {

inline double read_value(std::istream& in) {
  std::string word;
  in >> word;
  return std::strtod(word.c_str(), nullptr);
}

inline void read(std::istream& in, double& x) { x = read_value(in); }

template <int Rows, int Cols>
void read(std::istream& in, Eigen::Matrix<double, Rows, Cols>& m) {
  for (int i = 0; i < Rows; ++i) {
    for (int j = 0; j < Cols; ++j) {
      m(i, j) = read_value(in);
    }
  }
}

inline void write(double x) { std::printf(" %a", x); }

template <int Rows, int Cols>
void write(const Eigen::Matrix<double, Rows, Cols>& m) {
  for (int i = 0; i < Rows; ++i) {
    for (int j = 0; j < Cols; ++j) {
      write(m(i, j));
    }
  }
}

}  // namespace evaluate_io

using evaluate_io::read;
using evaluate_io::write;

// bool evaluate(const std::string& kernel, long items, std::istream& in): false for an unknown
// kernel
#include "kernels.inc"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s <cases file>\n", argv[0]);
    return 2;
  }
  std::ifstream in(argv[1]);
  if (!in) {
    std::fprintf(stderr, "cannot read %s\n", argv[1]);
    return 2;
  }
  std::string kernel;
  long items = 0;
  while (in >> kernel >> items) {
    std::printf("%s %ld\n", kernel.c_str(), items);
    if (!evaluate(kernel, items, in)) {
      std::fprintf(stderr, "unknown kernel %s\n", kernel.c_str());
      return 1;
    }
  }
  return 0;
}
