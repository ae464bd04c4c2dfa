# The C++ benchmark (bench.cpp): rigidmotion's generated kernels against Eigen's geometry
# module on 1e6 items per task, and both on the hard cases of the Python benchmark.
#
#   cmake -S benchmarks/cpp -B _build/bench-cpp && cmake --build _build/bench-cpp
#   _build/bench-cpp/bench --cases benchmarks/cpp/hard_cases.tsv --output benchmarks/results-cpp.json
#
# (`make bench-cpp` does both.) The optimisation flags are given here rather than taken from
# CMake's defaults for a release build (-O3): -O2 -DNDEBUG, and no -march, so that the code
# is compiled for the architecture's baseline (x86-64: SSE2), as a default build of a user's
# program is, and the numbers mean the same on every machine of the architecture. NDEBUG
# turns off Eigen's run-time assertions, as in any release build. The flags are recorded in
# the results file.
cmake_minimum_required(VERSION 3.16)
project(rigidmotion_bench_cpp LANGUAGES CXX)

if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
if(NOT CMAKE_BUILD_TYPE STREQUAL "Release")
  message(FATAL_ERROR "the benchmark is built as Release (-O2 -DNDEBUG), not ${CMAKE_BUILD_TYPE}")
endif()
set(CMAKE_CXX_FLAGS_RELEASE "-O2 -DNDEBUG")
set(RMBENCH_WARNINGS -Wall -Wextra -Werror)

# The headers of cpp/ (the target rigidmotion::rigidmotion, which finds Eigen 3.3 or newer).
add_subdirectory(${CMAKE_CURRENT_SOURCE_DIR}/../../cpp ${CMAKE_CURRENT_BINARY_DIR}/rigidmotion)

add_executable(bench bench.cpp)
set_target_properties(bench PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON
                      CXX_EXTENSIONS OFF)
target_compile_options(bench PRIVATE ${RMBENCH_WARNINGS})
target_link_libraries(bench PRIVATE rigidmotion::rigidmotion)
string(JOIN " " RMBENCH_FLAGS ${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_RELEASE} -std=c++17
       ${RMBENCH_WARNINGS})
target_compile_definitions(bench PRIVATE "RMBENCH_FLAGS=\"${RMBENCH_FLAGS}\"")
