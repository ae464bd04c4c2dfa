# Generated from book/absolute_orientation.ipynb by rigidmotion.codegen -- do not edit.
# Regenerate with `make export` after changing the notebook.
"""Rotation and pose from matched points (beyond the notes: Horn's closed form).

Kernels derived in book/absolute_orientation.ipynb. Each takes float arrays whose trailing
dimensions are given in its ``signature`` and whose leading dimensions broadcast, and writes every
output component into the preallocated ``out`` arrays. A kernel whose signature says it is not
guarded returns its ``out`` arrays; a guarded one returns the number of items its guard refused (0:
every output is written). Each kernel's ``loop`` is its twin in
``rigidmotion._generated._loops.registration``. The public, validated functions that call these
kernels live in the modules of :mod:`rigidmotion`.
"""

import numpy

from rigidmotion._generated._loops import registration as _loops

__all__ = ["horn_matrix", "horn_quartic", "horn_adjugate"]


def horn_matrix(M, out_N):
    """Horn's symmetric 4x4 matrix N(M) of a cross-covariance matrix M = sum w a' b'^T.
    Notes eq. (2.59)-(2.60); book eq. (ao-horn-blocks).

    M : array, shape (..., 3, 3)
    out_N : array, shape (..., 4, 4)
    """
    # inputs
    M_00 = M[..., 0, 0]
    M_01 = M[..., 0, 1]
    M_02 = M[..., 0, 2]
    M_10 = M[..., 1, 0]
    M_11 = M[..., 1, 1]
    M_12 = M[..., 1, 2]
    M_20 = M[..., 2, 0]
    M_21 = M[..., 2, 1]
    M_22 = M[..., 2, 2]
    # common subexpressions
    x0 = M_11 + M_22
    x1 = M_12 - M_21
    x2 = M_20 - M_02
    x3 = M_01 - M_10
    x4 = M_01 + M_10
    x5 = M_02 + M_20
    x6 = M_12 + M_21
    # outputs
    numpy.add(x0, M_00, out=out_N[..., 0, 0])
    out_N[..., 0, 1] = x1
    out_N[..., 0, 2] = x2
    out_N[..., 0, 3] = x3
    out_N[..., 1, 0] = x1
    numpy.subtract(M_00, x0, out=out_N[..., 1, 1])
    out_N[..., 1, 2] = x4
    out_N[..., 1, 3] = x5
    out_N[..., 2, 0] = x2
    out_N[..., 2, 1] = x4
    numpy.subtract(M_11, M_00 + M_22, out=out_N[..., 2, 2])
    out_N[..., 2, 3] = x6
    out_N[..., 3, 0] = x3
    out_N[..., 3, 1] = x5
    out_N[..., 3, 2] = x6
    numpy.subtract(M_22, M_00 + M_11, out=out_N[..., 3, 3])
    return out_N


horn_matrix.signature = {"inputs": {"M": (3, 3)}, "outputs": {"N": (4, 4)}, "guarded": False}
horn_matrix.loop = _loops.horn_matrix


def horn_quartic(M, out_c2, out_c1, out_c0):
    """Coefficients of p(lambda) = lambda^4 + c2 lambda^2 + c1 lambda + c0 of N(M).
    Notes eq. (2.59)-(2.60); book eq. (ao-charpoly).

    M : array, shape (..., 3, 3)
    out_c2 : array, shape (...)
    out_c1 : array, shape (...)
    out_c0 : array, shape (...)
    """
    # inputs
    M_00 = M[..., 0, 0]
    M_01 = M[..., 0, 1]
    M_02 = M[..., 0, 2]
    M_10 = M[..., 1, 0]
    M_11 = M[..., 1, 1]
    M_12 = M[..., 1, 2]
    M_20 = M[..., 2, 0]
    M_21 = M[..., 2, 1]
    M_22 = M[..., 2, 2]
    # common subexpressions
    x0 = M_01 + M_10
    x1 = M_01 - M_10
    x2 = M_02 + M_20
    x3 = M_20 - M_02
    x4 = M_00 + M_22
    x5 = x4 + M_11
    x6 = M_12 - M_21
    x7 = M_12 + M_21
    x8 = M_11 - x4
    x9 = M_22 - M_00 - M_11
    x10 = M_00 - M_11 - M_22
    # outputs
    numpy.subtract(
        0,
        2 * M_00**2
        + 2 * M_01**2
        + 2 * M_02**2
        + 2 * M_10**2
        + 2 * M_11**2
        + 2 * M_12**2
        + 2 * M_20**2
        + 2 * M_21**2
        + 2 * M_22**2,
        out=out_c2[...],
    )
    numpy.subtract(
        8 * M_00 * M_12 * M_21 + 8 * M_01 * M_10 * M_22 + 8 * M_02 * M_11 * M_20,
        8 * M_00 * M_11 * M_22 + 8 * M_01 * M_12 * M_20 + 8 * M_02 * M_10 * M_21,
        out=out_c1[...],
    )
    numpy.add(
        (x2 * x3 - x0 * x1) ** 2
        + (x8 * x9 - x7**2) * (x10 * x5 - x6**2)
        + (x0 * x6 - x10 * x3) * (x3 * x9 - x1 * x7)
        + (x0 * x7 - x2 * x8) * (x2 * x5 - x1 * x6)
        + (x3 * x6 - x0 * x5) * (x0 * x9 - x2 * x7),
        (x1 * x10 - x2 * x6) * (x3 * x7 - x1 * x8),
        out=out_c0[...],
    )
    return out_c2, out_c1, out_c0


horn_quartic.signature = {
    "inputs": {"M": (3, 3)},
    "outputs": {"c2": (), "c1": (), "c0": ()},
    "guarded": False,
}
horn_quartic.loop = _loops.horn_quartic


def horn_adjugate(M, lam, out_A):
    """The adjugate of N(M) - lam E_4, whose columns at the top eigenvalue are along q.
    Notes eq. (2.59)-(2.60); book eq. (ao-adjugate).

    M : array, shape (..., 3, 3)
    lam : array, shape (...)
    out_A : array, shape (..., 4, 4)
    """
    # inputs
    M_00 = M[..., 0, 0]
    M_01 = M[..., 0, 1]
    M_02 = M[..., 0, 2]
    M_10 = M[..., 1, 0]
    M_11 = M[..., 1, 1]
    M_12 = M[..., 1, 2]
    M_20 = M[..., 2, 0]
    M_21 = M[..., 2, 1]
    M_22 = M[..., 2, 2]
    lam = lam[...]
    # common subexpressions
    x0 = M_00**3
    x1 = -(lam**3)
    x2 = M_01**2
    x3 = M_00 * x2
    x4 = M_02**2
    x5 = M_00 * x4
    x6 = M_10**2
    x7 = M_00 * x6
    x8 = M_20**2
    x9 = M_00 * x8
    x10 = M_00**2
    x11 = lam * x10
    x12 = lam * x2
    x13 = lam * x4
    x14 = lam * x6
    x15 = M_11**2
    x16 = lam * x15
    x17 = M_12**2
    x18 = lam * x17
    x19 = lam * x8
    x20 = M_21**2
    x21 = lam * x20
    x22 = M_22**2
    x23 = lam * x22
    x24 = M_00 * x15
    x25 = M_00 * x17
    x26 = M_00 * x20
    x27 = M_00 * x22
    x28 = lam**2
    x29 = M_00 * x28
    x30 = 2 * M_00
    x31 = M_12 * M_21
    x32 = -x30 * x31
    x33 = 2 * M_22
    x34 = M_01 * M_10
    x35 = -x33 * x34
    x36 = M_02 * M_20
    x37 = 2 * M_11
    x38 = -x36 * x37
    x39 = M_11 * x33
    x40 = lam * x39
    x41 = M_22 * x30
    x42 = M_11 * x41
    x43 = x34 * x37
    x44 = 2 * M_01
    x45 = M_12 * M_20
    x46 = x44 * x45
    x47 = M_21 * x44
    x48 = M_20 * x47
    x49 = M_02 * M_12
    x50 = 2 * M_10
    x51 = x49 * x50
    x52 = M_21 * x50
    x53 = M_02 * x52
    x54 = x33 * x36
    x55 = 2 * lam
    x56 = x31 * x55
    x57 = (
        x0
        + x1
        + x11
        + x12
        + x13
        + x14
        + x16
        + x18
        + x19
        + x21
        + x23
        + x3
        + x32
        + x35
        + x38
        + x42
        + x43
        + x46
        + x48
        + x5
        + x51
        + x53
        + x54
        + x56
        + x7
        + x9
        - x24
        - x25
        - x26
        - x27
        - x29
        - x40
    )
    x58 = M_11**3
    x59 = M_11 * x2
    x60 = M_11 * x6
    x61 = M_11 * x17
    x62 = M_11 * x20
    x63 = M_11 * x10
    x64 = M_11 * x4
    x65 = M_11 * x8
    x66 = M_11 * x22
    x67 = M_11 * x28
    x68 = lam * x30
    x69 = M_22 * x68
    x70 = x30 * x34
    x71 = x44 * x49
    x72 = x36 * x55
    x73 = M_20 * x52
    x74 = x31 * x33
    x75 = (
        x58
        + x59
        + x60
        + x61
        + x62
        + x70
        + x71
        + x72
        + x73
        + x74
        - x63
        - x64
        - x65
        - x66
        - x67
        - x69
    )
    x76 = M_22**3
    x77 = M_22 * x4
    x78 = M_22 * x17
    x79 = M_22 * x8
    x80 = M_22 * x20
    x81 = M_22 * x10
    x82 = M_22 * x2
    x83 = M_22 * x6
    x84 = M_22 * x15
    x85 = M_22 * x28
    x86 = M_11 * x68
    x87 = x30 * x36
    x88 = M_02 * x47
    x89 = x34 * x55
    x90 = x45 * x50
    x91 = x31 * x37
    x92 = (
        x76
        + x77
        + x78
        + x79
        + x80
        + x87
        + x88
        + x89
        + x90
        + x91
        - x81
        - x82
        - x83
        - x84
        - x85
        - x86
    )
    x93 = M_12**3
    x94 = M_12 * x10
    x95 = M_12 * x2
    x96 = M_12 * x8
    x97 = M_12 * x20
    x98 = M_12 * x28
    x99 = lam * x44
    x100 = M_20 * x99
    x101 = M_02 * M_10
    x102 = M_01 * x30
    x103 = M_01 * M_02
    x104 = M_10 * M_20
    x105 = (
        M_21**3
        + M_20 * x102
        + x103 * x33
        + x104 * x37
        + M_21 * x15
        + M_21 * x2
        + M_21 * x22
        + M_12 * x39
        + M_12 * x68
        + M_21 * x8
        - M_21 * x10
        - x101 * x55
        - M_21 * x17
        - M_21 * x28
        - M_21 * x4
        - M_21 * x6
    )
    x106 = (
        x93
        + M_12 * x15
        + M_12 * x22
        + M_12 * x4
        + M_12 * x6
        + 2 * M_00 * M_02 * M_10
        + 2 * M_00 * M_21 * lam
        + 2 * M_01 * M_02 * M_11
        + 2 * M_10 * M_20 * M_22
        + 2 * M_11 * M_21 * M_22
        - x100
        - x105
        - x94
        - x95
        - x96
        - x97
        - x98
    )
    x107 = M_20**3
    x108 = M_20 * x2
    x109 = M_20 * x4
    x110 = M_20 * x15
    x111 = M_20 * x17
    x112 = M_20 * x28
    x113 = M_12 * x99
    x114 = M_10 * M_21
    x115 = M_10 * M_12
    x116 = M_01 * x33
    x117 = lam * x37
    x118 = (
        M_02**3
        + M_02 * x10
        + x115 * x30
        + M_21 * x116
        + M_20 * x117
        + M_02 * x17
        + M_02 * x2
        + M_02 * x22
        + M_20 * x41
        + M_01 * M_12 * x37
        - x114 * x55
        - M_02 * x15
        - M_02 * x20
        - M_02 * x28
        - M_02 * x6
        - M_02 * x8
    )
    x119 = (
        x107
        + M_20 * x10
        + M_20 * x20
        + M_20 * x22
        + M_20 * x6
        + 2 * M_00 * M_01 * M_21
        + 2 * M_00 * M_02 * M_22
        + 2 * M_02 * M_11 * lam
        + 2 * M_10 * M_11 * M_21
        + 2 * M_10 * M_12 * M_22
        - x108
        - x109
        - x110
        - x111
        - x112
        - x113
        - x118
    )
    x120 = M_10**3
    x121 = M_10 * x2
    x122 = M_10 * x4
    x123 = M_10 * x20
    x124 = M_10 * x22
    x125 = M_10 * x28
    x126 = M_10 * x10
    x127 = M_10 * x15
    x128 = M_10 * x17
    x129 = M_10 * x8
    x130 = M_11 * x102
    x131 = x30 * x49
    x132 = lam * x116
    x133 = M_20 * M_21
    x134 = x133 * x37
    x135 = x33 * x45
    x136 = M_02 * M_21
    x137 = x136 * x55
    x138 = (
        M_01**3
        + M_01 * x10
        + x133 * x30
        + x136 * x33
        + M_01 * x15
        + M_01 * x20
        + x37 * x49
        + M_01 * x4
        + M_10 * M_11 * x30
        + M_10 * lam * x33
        - M_01 * x17
        - M_01 * x22
        - M_01 * x28
        - x45 * x55
        - M_01 * x6
        - M_01 * x8
    )
    x139 = (
        x121
        + x122
        + x123
        + x124
        + x125
        + x137
        + x138
        - x120
        - x126
        - x127
        - x128
        - x129
        - x130
        - x131
        - x132
        - x134
        - x135
    )
    x140 = (
        x81
        + x82
        + x83
        + x84
        + x85
        + x86
        - x76
        - x77
        - x78
        - x79
        - x80
        - x87
        - x88
        - x89
        - x90
        - x91
    )
    x141 = (
        x63
        + x64
        + x65
        + x66
        + x67
        + x69
        - x58
        - x59
        - x60
        - x61
        - x62
        - x70
        - x71
        - x72
        - x73
        - x74
    )
    x142 = (
        x120
        + x126
        + x127
        + x128
        + x129
        + x130
        + x131
        + x132
        + x134
        + x135
        + x138
        - x121
        - x122
        - x123
        - x124
        - x125
        - x137
    )
    x143 = (
        x107
        + x118
        + M_20 * x10
        + M_21 * x102
        + x114 * x37
        + x115 * x33
        + M_02 * x117
        + M_20 * x20
        + M_20 * x22
        + M_02 * x41
        + M_20 * x6
        - x108
        - x109
        - x110
        - x111
        - x112
        - x113
    )
    x144 = (
        x1
        + x11
        + x12
        + x13
        + x14
        + x16
        + x18
        + x19
        + x21
        + x23
        + x24
        + x25
        + x26
        + x27
        + x29
        + x32
        + x35
        + x38
        + x40
        + x42
        + x46
        + x53
        - x0
        - x3
        - x43
        - x48
        - x5
        - x51
        - x54
        - x56
        - x7
        - x9
    )
    x145 = (
        x105
        + x93
        + x101 * x30
        + x103 * x37
        + x104 * x33
        + M_12 * x15
        + M_12 * x22
        + M_21 * x39
        + M_12 * x4
        + M_12 * x6
        + M_21 * x68
        - x100
        - x94
        - x95
        - x96
        - x97
        - x98
    )
    # outputs
    numpy.add(x57 + x75, x92, out=out_A[..., 0, 0])
    out_A[..., 0, 1] = x106
    out_A[..., 0, 2] = x119
    out_A[..., 0, 3] = x139
    out_A[..., 1, 0] = x106
    numpy.add(x140 + x141, x57, out=out_A[..., 1, 1])
    out_A[..., 1, 2] = x142
    out_A[..., 1, 3] = x143
    out_A[..., 2, 0] = x119
    out_A[..., 2, 1] = x142
    numpy.add(x140 + x144, x75, out=out_A[..., 2, 2])
    out_A[..., 2, 3] = x145
    out_A[..., 3, 0] = x139
    out_A[..., 3, 1] = x143
    out_A[..., 3, 2] = x145
    numpy.add(x141 + x144, x92, out=out_A[..., 3, 3])
    return out_A


horn_adjugate.signature = {
    "inputs": {"M": (3, 3), "lam": ()},
    "outputs": {"A": (4, 4)},
    "guarded": False,
}
horn_adjugate.loop = _loops.horn_adjugate
