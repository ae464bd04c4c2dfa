# The header-only C++17 library of the book: cpp/include/rigidmotion/*.hpp, printed by
# rigidmotion.codegen from the chapters' derivations (`make export` regenerates them), and
# cpp/include/rigidmotion.hpp, which includes them all and adds the functions that handle
# invalid input as the Python package does.
#
#   cmake -S cpp -B build && cmake --install build --prefix <prefix>
#
# installs the headers and a package configuration, so that a project uses them with
#
#   find_package(rigidmotion REQUIRED)
#   target_link_libraries(<target> PRIVATE rigidmotion::rigidmotion)
#
# With -DRIGIDMOTION_BUILD_TESTS=ON the test program of cpp/tests is built too.
cmake_minimum_required(VERSION 3.16)
project(rigidmotion VERSION 0.1.0 LANGUAGES CXX)

include(CMakePackageConfigHelpers)
include(GNUInstallDirs)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)

add_library(rigidmotion INTERFACE)
add_library(rigidmotion::rigidmotion ALIAS rigidmotion)
target_compile_features(rigidmotion INTERFACE cxx_std_17)
target_include_directories(rigidmotion INTERFACE
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(rigidmotion INTERFACE Eigen3::Eigen)

install(DIRECTORY include/rigidmotion DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
        FILES_MATCHING PATTERN "*.hpp")
install(FILES include/rigidmotion.hpp DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS rigidmotion EXPORT rigidmotionTargets)
set(RIGIDMOTION_CMAKE_DIR ${CMAKE_INSTALL_DATADIR}/rigidmotion/cmake)
install(EXPORT rigidmotionTargets NAMESPACE rigidmotion:: DESTINATION ${RIGIDMOTION_CMAKE_DIR})
configure_package_config_file(cmake/rigidmotionConfig.cmake.in
    ${CMAKE_CURRENT_BINARY_DIR}/rigidmotionConfig.cmake
    INSTALL_DESTINATION ${RIGIDMOTION_CMAKE_DIR})
# header-only: the same package for any architecture
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/rigidmotionConfigVersion.cmake
    COMPATIBILITY SameMinorVersion ARCH_INDEPENDENT)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/rigidmotionConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/rigidmotionConfigVersion.cmake
        DESTINATION ${RIGIDMOTION_CMAKE_DIR})

option(RIGIDMOTION_BUILD_TESTS "Build the test program of cpp/tests" OFF)
if(RIGIDMOTION_BUILD_TESTS)
  add_subdirectory(tests)
endif()
