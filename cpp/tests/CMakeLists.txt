# The test program: every generated kernel evaluated on items read from a file (see
# evaluate.cpp). Its dispatch table, kernels.inc, is written by tests/test_cpp.py from the
# kernels' signatures into the directory RIGIDMOTION_TEST_TABLE.
set(RIGIDMOTION_TEST_TABLE "" CACHE PATH "Directory that holds kernels.inc")
if(NOT EXISTS "${RIGIDMOTION_TEST_TABLE}/kernels.inc")
  message(FATAL_ERROR "RIGIDMOTION_TEST_TABLE must name the directory of kernels.inc "
                      "(written by tests/test_cpp.py)")
endif()
add_executable(rigidmotion_evaluate evaluate.cpp)
set_target_properties(rigidmotion_evaluate PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON
                      CXX_EXTENSIONS OFF)
target_include_directories(rigidmotion_evaluate PRIVATE "${RIGIDMOTION_TEST_TABLE}")
target_compile_options(rigidmotion_evaluate PRIVATE -Wall -Wextra -Werror -O2)
target_link_libraries(rigidmotion_evaluate PRIVATE rigidmotion::rigidmotion)
