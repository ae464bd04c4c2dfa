// Generated from book/absolute_orientation.ipynb by rigidmotion.codegen — do not edit.
// Regenerate with `make export` after changing the notebook.
//
// Rotation and pose from matched points (beyond the notes: Horn's closed form).
//
// The kernels of rigidmotion._generated.registration, derived in book/absolute_orientation.ipynb,
// printed from the same common-subexpression-eliminated scalar expressions, as function templates
// on the scalar type in the namespace rigidmotion::generated. A vector item is an
// Eigen::Matrix<Scalar, n, 1> (a quaternion [w, x, y, z], scalar first), a matrix item an
// Eigen::Matrix<Scalar, n, m>; outputs are written through the references out_<name>, and may be
// the same objects as inputs. A guarded kernel returns true when every output is written, and
// false, writing nothing, when its guard refuses the item (non-finite input, or outside the range
// where the closed form is valid); its bounds are those of rigidmotion.numerics, for double.
#ifndef RIGIDMOTION_REGISTRATION_HPP
#define RIGIDMOTION_REGISTRATION_HPP

#include <cmath>

#include <Eigen/Core>

namespace rigidmotion::generated {

// Horn's symmetric 4x4 matrix N(M) of a cross-covariance matrix M = sum w a' b'^T. Notes eq.
// (2.59)-(2.60); book eq. (ao-horn-blocks).
//
// M : Eigen::Matrix<Scalar, 3, 3>
// out_N : Eigen::Matrix<Scalar, 4, 4>
template <typename Scalar>
void horn_matrix(const Eigen::Matrix<Scalar, 3, 3>& M,
    Eigen::Matrix<Scalar, 4, 4>& out_N) noexcept {
  // inputs
  const Scalar M_00 = M(0, 0);
  const Scalar M_01 = M(0, 1);
  const Scalar M_02 = M(0, 2);
  const Scalar M_10 = M(1, 0);
  const Scalar M_11 = M(1, 1);
  const Scalar M_12 = M(1, 2);
  const Scalar M_20 = M(2, 0);
  const Scalar M_21 = M(2, 1);
  const Scalar M_22 = M(2, 2);
  // common subexpressions
  const Scalar x0 = M_11 + M_22;
  const Scalar x1 = M_12 - M_21;
  const Scalar x2 = M_20 - M_02;
  const Scalar x3 = M_01 - M_10;
  const Scalar x4 = M_01 + M_10;
  const Scalar x5 = M_02 + M_20;
  const Scalar x6 = M_12 + M_21;
  // outputs
  out_N(0, 0) = x0 + M_00;
  out_N(0, 1) = x1;
  out_N(0, 2) = x2;
  out_N(0, 3) = x3;
  out_N(1, 0) = x1;
  out_N(1, 1) = M_00 - x0;
  out_N(1, 2) = x4;
  out_N(1, 3) = x5;
  out_N(2, 0) = x2;
  out_N(2, 1) = x4;
  out_N(2, 2) = M_11 - M_00 - M_22;
  out_N(2, 3) = x6;
  out_N(3, 0) = x3;
  out_N(3, 1) = x5;
  out_N(3, 2) = x6;
  out_N(3, 3) = M_22 - M_00 - M_11;
}

// Coefficients of p(lambda) = lambda^4 + c2 lambda^2 + c1 lambda + c0 of N(M). Notes eq.
// (2.59)-(2.60); book eq. (ao-charpoly).
//
// M : Eigen::Matrix<Scalar, 3, 3>
// out_c2 : Scalar
// out_c1 : Scalar
// out_c0 : Scalar
template <typename Scalar>
void horn_quartic(const Eigen::Matrix<Scalar, 3, 3>& M, Scalar& out_c2, Scalar& out_c1,
    Scalar& out_c0) noexcept {
  // inputs
  const Scalar M_00 = M(0, 0);
  const Scalar M_01 = M(0, 1);
  const Scalar M_02 = M(0, 2);
  const Scalar M_10 = M(1, 0);
  const Scalar M_11 = M(1, 1);
  const Scalar M_12 = M(1, 2);
  const Scalar M_20 = M(2, 0);
  const Scalar M_21 = M(2, 1);
  const Scalar M_22 = M(2, 2);
  // common subexpressions
  const Scalar x0 = M_01 + M_10;
  const Scalar x1 = M_01 - M_10;
  const Scalar x2 = M_02 + M_20;
  const Scalar x3 = M_20 - M_02;
  const Scalar x4 = M_00 + M_22;
  const Scalar x5 = x4 + M_11;
  const Scalar x6 = M_12 - M_21;
  const Scalar x7 = M_12 + M_21;
  const Scalar x8 = M_11 - x4;
  const Scalar x9 = M_22 - M_00 - M_11;
  const Scalar x10 = M_00 - M_11 - M_22;
  // outputs
  out_c2 = 0 - (2*(M_00*M_00) + 2*(M_01*M_01) + 2*(M_02*M_02) + 2*(M_10*M_10) + 2*(M_11*M_11) +
      2*(M_12*M_12) + 2*(M_20*M_20) + 2*(M_21*M_21) + 2*(M_22*M_22));
  out_c1 = 8*M_00*M_12*M_21 + 8*M_01*M_10*M_22 + 8*M_02*M_11*M_20 - 8*M_00*M_11*M_22 -
      8*M_01*M_12*M_20 - 8*M_02*M_10*M_21;
  out_c0 = ((x2*x3 - x0*x1)*(x2*x3 - x0*x1)) + (x8*x9 - (x7*x7))*(x10*x5 - (x6*x6)) + (x0*x6 -
      x10*x3)*(x3*x9 - x1*x7) + (x0*x7 - x2*x8)*(x2*x5 - x1*x6) + (x3*x6 - x0*x5)*(x0*x9 - x2*x7) +
      (x1*x10 - x2*x6)*(x3*x7 - x1*x8);
}

// The adjugate of N(M) - lam E_4, whose columns at the top eigenvalue are along q. Notes eq.
// (2.59)-(2.60); book eq. (ao-adjugate).
//
// M : Eigen::Matrix<Scalar, 3, 3>
// lam : Scalar
// out_A : Eigen::Matrix<Scalar, 4, 4>
template <typename Scalar>
void horn_adjugate(const Eigen::Matrix<Scalar, 3, 3>& M, const Scalar lam,
    Eigen::Matrix<Scalar, 4, 4>& out_A) noexcept {
  // inputs
  const Scalar M_00 = M(0, 0);
  const Scalar M_01 = M(0, 1);
  const Scalar M_02 = M(0, 2);
  const Scalar M_10 = M(1, 0);
  const Scalar M_11 = M(1, 1);
  const Scalar M_12 = M(1, 2);
  const Scalar M_20 = M(2, 0);
  const Scalar M_21 = M(2, 1);
  const Scalar M_22 = M(2, 2);
  // common subexpressions
  const Scalar x0 = (M_00*M_00*M_00);
  const Scalar x1 = -(lam*lam*lam);
  const Scalar x2 = (M_01*M_01);
  const Scalar x3 = M_00*x2;
  const Scalar x4 = (M_02*M_02);
  const Scalar x5 = M_00*x4;
  const Scalar x6 = (M_10*M_10);
  const Scalar x7 = M_00*x6;
  const Scalar x8 = (M_20*M_20);
  const Scalar x9 = M_00*x8;
  const Scalar x10 = (M_00*M_00);
  const Scalar x11 = lam*x10;
  const Scalar x12 = lam*x2;
  const Scalar x13 = lam*x4;
  const Scalar x14 = lam*x6;
  const Scalar x15 = (M_11*M_11);
  const Scalar x16 = lam*x15;
  const Scalar x17 = (M_12*M_12);
  const Scalar x18 = lam*x17;
  const Scalar x19 = lam*x8;
  const Scalar x20 = (M_21*M_21);
  const Scalar x21 = lam*x20;
  const Scalar x22 = (M_22*M_22);
  const Scalar x23 = lam*x22;
  const Scalar x24 = M_00*x15;
  const Scalar x25 = M_00*x17;
  const Scalar x26 = M_00*x20;
  const Scalar x27 = M_00*x22;
  const Scalar x28 = (lam*lam);
  const Scalar x29 = M_00*x28;
  const Scalar x30 = 2*M_00;
  const Scalar x31 = M_12*M_21;
  const Scalar x32 = -x30*x31;
  const Scalar x33 = 2*M_22;
  const Scalar x34 = M_01*M_10;
  const Scalar x35 = -x33*x34;
  const Scalar x36 = M_02*M_20;
  const Scalar x37 = 2*M_11;
  const Scalar x38 = -x36*x37;
  const Scalar x39 = M_11*x33;
  const Scalar x40 = lam*x39;
  const Scalar x41 = M_22*x30;
  const Scalar x42 = M_11*x41;
  const Scalar x43 = x34*x37;
  const Scalar x44 = 2*M_01;
  const Scalar x45 = M_12*M_20;
  const Scalar x46 = x44*x45;
  const Scalar x47 = M_21*x44;
  const Scalar x48 = M_20*x47;
  const Scalar x49 = M_02*M_12;
  const Scalar x50 = 2*M_10;
  const Scalar x51 = x49*x50;
  const Scalar x52 = M_21*x50;
  const Scalar x53 = M_02*x52;
  const Scalar x54 = x33*x36;
  const Scalar x55 = 2*lam;
  const Scalar x56 = x31*x55;
  const Scalar x57 = x0 + x1 + x11 + x12 + x13 + x14 + x16 + x18 + x19 + x21 + x23 + x3 + x32 + x35
      + x38 + x42 + x43 + x46 + x48 + x5 + x51 + x53 + x54 + x56 + x7 + x9 - x24 - x25 - x26 - x27 -
      x29 - x40;
  const Scalar x58 = (M_11*M_11*M_11);
  const Scalar x59 = M_11*x2;
  const Scalar x60 = M_11*x6;
  const Scalar x61 = M_11*x17;
  const Scalar x62 = M_11*x20;
  const Scalar x63 = M_11*x10;
  const Scalar x64 = M_11*x4;
  const Scalar x65 = M_11*x8;
  const Scalar x66 = M_11*x22;
  const Scalar x67 = M_11*x28;
  const Scalar x68 = lam*x30;
  const Scalar x69 = M_22*x68;
  const Scalar x70 = x30*x34;
  const Scalar x71 = x44*x49;
  const Scalar x72 = x36*x55;
  const Scalar x73 = M_20*x52;
  const Scalar x74 = x31*x33;
  const Scalar x75 = x58 + x59 + x60 + x61 + x62 + x70 + x71 + x72 + x73 + x74 - x63 - x64 - x65 -
      x66 - x67 - x69;
  const Scalar x76 = (M_22*M_22*M_22);
  const Scalar x77 = M_22*x4;
  const Scalar x78 = M_22*x17;
  const Scalar x79 = M_22*x8;
  const Scalar x80 = M_22*x20;
  const Scalar x81 = M_22*x10;
  const Scalar x82 = M_22*x2;
  const Scalar x83 = M_22*x6;
  const Scalar x84 = M_22*x15;
  const Scalar x85 = M_22*x28;
  const Scalar x86 = M_11*x68;
  const Scalar x87 = x30*x36;
  const Scalar x88 = M_02*x47;
  const Scalar x89 = x34*x55;
  const Scalar x90 = x45*x50;
  const Scalar x91 = x31*x37;
  const Scalar x92 = x76 + x77 + x78 + x79 + x80 + x87 + x88 + x89 + x90 + x91 - x81 - x82 - x83 -
      x84 - x85 - x86;
  const Scalar x93 = (M_12*M_12*M_12);
  const Scalar x94 = M_12*x10;
  const Scalar x95 = M_12*x2;
  const Scalar x96 = M_12*x8;
  const Scalar x97 = M_12*x20;
  const Scalar x98 = M_12*x28;
  const Scalar x99 = lam*x44;
  const Scalar x100 = M_20*x99;
  const Scalar x101 = M_02*M_10;
  const Scalar x102 = M_01*x30;
  const Scalar x103 = M_01*M_02;
  const Scalar x104 = M_10*M_20;
  const Scalar x105 = (M_21*M_21*M_21) + M_20*x102 + x103*x33 + x104*x37 + M_21*x15 + M_21*x2 +
      M_21*x22 + M_12*x39 + M_12*x68 + M_21*x8 - M_21*x10 - x101*x55 - M_21*x17 - M_21*x28 - M_21*x4
      - M_21*x6;
  const Scalar x106 = x93 + M_12*x15 + M_12*x22 + M_12*x4 + M_12*x6 + 2*M_00*M_02*M_10 +
      2*M_00*M_21*lam + 2*M_01*M_02*M_11 + 2*M_10*M_20*M_22 + 2*M_11*M_21*M_22 - x100 - x105 - x94 -
      x95 - x96 - x97 - x98;
  const Scalar x107 = (M_20*M_20*M_20);
  const Scalar x108 = M_20*x2;
  const Scalar x109 = M_20*x4;
  const Scalar x110 = M_20*x15;
  const Scalar x111 = M_20*x17;
  const Scalar x112 = M_20*x28;
  const Scalar x113 = M_12*x99;
  const Scalar x114 = M_10*M_21;
  const Scalar x115 = M_10*M_12;
  const Scalar x116 = M_01*x33;
  const Scalar x117 = lam*x37;
  const Scalar x118 = (M_02*M_02*M_02) + M_02*x10 + x115*x30 + M_21*x116 + M_20*x117 + M_02*x17 +
      M_02*x2 + M_02*x22 + M_20*x41 + M_01*M_12*x37 - x114*x55 - M_02*x15 - M_02*x20 - M_02*x28 -
      M_02*x6 - M_02*x8;
  const Scalar x119 = x107 + M_20*x10 + M_20*x20 + M_20*x22 + M_20*x6 + 2*M_00*M_01*M_21 +
      2*M_00*M_02*M_22 + 2*M_02*M_11*lam + 2*M_10*M_11*M_21 + 2*M_10*M_12*M_22 - x108 - x109 - x110
      - x111 - x112 - x113 - x118;
  const Scalar x120 = (M_10*M_10*M_10);
  const Scalar x121 = M_10*x2;
  const Scalar x122 = M_10*x4;
  const Scalar x123 = M_10*x20;
  const Scalar x124 = M_10*x22;
  const Scalar x125 = M_10*x28;
  const Scalar x126 = M_10*x10;
  const Scalar x127 = M_10*x15;
  const Scalar x128 = M_10*x17;
  const Scalar x129 = M_10*x8;
  const Scalar x130 = M_11*x102;
  const Scalar x131 = x30*x49;
  const Scalar x132 = lam*x116;
  const Scalar x133 = M_20*M_21;
  const Scalar x134 = x133*x37;
  const Scalar x135 = x33*x45;
  const Scalar x136 = M_02*M_21;
  const Scalar x137 = x136*x55;
  const Scalar x138 = (M_01*M_01*M_01) + M_01*x10 + x133*x30 + x136*x33 + M_01*x15 + M_01*x20 +
      x37*x49 + M_01*x4 + M_10*M_11*x30 + M_10*lam*x33 - M_01*x17 - M_01*x22 - M_01*x28 - x45*x55 -
      M_01*x6 - M_01*x8;
  const Scalar x139 = x121 + x122 + x123 + x124 + x125 + x137 + x138 - x120 - x126 - x127 - x128 -
      x129 - x130 - x131 - x132 - x134 - x135;
  const Scalar x140 = x81 + x82 + x83 + x84 + x85 + x86 - x76 - x77 - x78 - x79 - x80 - x87 - x88 -
      x89 - x90 - x91;
  const Scalar x141 = x63 + x64 + x65 + x66 + x67 + x69 - x58 - x59 - x60 - x61 - x62 - x70 - x71 -
      x72 - x73 - x74;
  const Scalar x142 = x120 + x126 + x127 + x128 + x129 + x130 + x131 + x132 + x134 + x135 + x138 -
      x121 - x122 - x123 - x124 - x125 - x137;
  const Scalar x143 = x107 + x118 + M_20*x10 + M_21*x102 + x114*x37 + x115*x33 + M_02*x117 +
      M_20*x20 + M_20*x22 + M_02*x41 + M_20*x6 - x108 - x109 - x110 - x111 - x112 - x113;
  const Scalar x144 = x1 + x11 + x12 + x13 + x14 + x16 + x18 + x19 + x21 + x23 + x24 + x25 + x26 +
      x27 + x29 + x32 + x35 + x38 + x40 + x42 + x46 + x53 - x0 - x3 - x43 - x48 - x5 - x51 - x54 -
      x56 - x7 - x9;
  const Scalar x145 = x105 + x93 + x101*x30 + x103*x37 + x104*x33 + M_12*x15 + M_12*x22 + M_21*x39 +
      M_12*x4 + M_12*x6 + M_21*x68 - x100 - x94 - x95 - x96 - x97 - x98;
  // outputs
  out_A(0, 0) = x57 + x75 + x92;
  out_A(0, 1) = x106;
  out_A(0, 2) = x119;
  out_A(0, 3) = x139;
  out_A(1, 0) = x106;
  out_A(1, 1) = x140 + x141 + x57;
  out_A(1, 2) = x142;
  out_A(1, 3) = x143;
  out_A(2, 0) = x119;
  out_A(2, 1) = x142;
  out_A(2, 2) = x140 + x144 + x75;
  out_A(2, 3) = x145;
  out_A(3, 0) = x139;
  out_A(3, 1) = x143;
  out_A(3, 2) = x145;
  out_A(3, 3) = x141 + x144 + x92;
}

}  // namespace rigidmotion::generated

#endif  // RIGIDMOTION_REGISTRATION_HPP
