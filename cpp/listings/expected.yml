# What must fail among the listings of this directory, and how: tests/test_listings.py compiles
# each source with g++ (C locale, so that its quotes are ASCII) against Eigen 3.4 and expects
# it to be refused with every diagnostic listed, each a substring of the compiler's messages.
# `claim` says where the chapter "From Eigen to NumPy" (book/eigen_to_numpy.ipynb) states it.
does_not_compile:
  - source: mixed_scalars.cpp
    claim: listing §4.1.1, line 57 (a float matrix times a double vector)
    diagnostics:
      - "ScalarBinaryOpTraits<float, double"
      - "no type named 'ReturnType'"
  - source: wrong_dimensions.cpp
    claim: snippet of §2.8.3, line 2 (a 2x1 product into a fixed-size 2x3 matrix)
    diagnostics:
      - "YOU_MIXED_MATRICES_OF_DIFFERENT_SIZES"
  - source: double_declaration.cpp
    claim: snippet of §2.8.3, lines 4 and 6 (the "correct" version declares one name twice)
    diagnostics:
      - "conflicting declaration 'auto result_correct_dimension'"
  # The listing as the notes print it: eigen_matrix.cpp without the errata's fix of line 108.
  - source: eigen_matrix.cpp
    without: "clock_t time_stt = clock(); /* the errata's fix */ "
    line: 108
    claim: listing §4.1.1, lines 106-112 (time_stt is used but never declared)
    diagnostics:
      - "'time_stt' was not declared in this scope"

# Compiles, and is refused at run time by Eigen's assertion, unless NDEBUG is defined: then
# it runs and prints the shape of its (meaningless) result.
fails_at_run_time:
  - source: dynamic_dimensions.cpp
    claim: the dynamic-size variant of the snippet of §2.8.3 (a 2x3 times a 2x1 MatrixXd)
    diagnostics:
      - "invalid matrix product"
    with_ndebug_prints: "2x1"
