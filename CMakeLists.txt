cmake_minimum_required(VERSION 3.21)
project(quatframe VERSION 0.1.0 DESCRIPTION "Quaternions, rotations and frame transforms in the notation of the seed" LANGUAGES CXX)

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)

# The library: header-only, C++17, on Eigen.
add_library(quatframe INTERFACE)
add_library(quatframe::quatframe ALIAS quatframe)
target_include_directories(quatframe INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(quatframe INTERFACE Eigen3::Eigen)
target_compile_features(quatframe INTERFACE cxx_std_17)

# The batch component: the float and double batch kernels (include/quatframe/batch.hpp),
# compiled once per instruction set under target attributes and dispatched at run time
# (src/batch/). A static library, position-independent so that a shared library or a Python
# module can take it in. SLEEF (libsleef-dev) gives its kernels their SIMD atan2; without it
# (QUATFRAME_USE_SLEEF=OFF) they use libm's. Neither changes a public header.
option(QUATFRAME_BUILD_BATCH "Build the compiled batch component (quatframe::batch)" ON)
option(QUATFRAME_USE_SLEEF "Use SLEEF's vector atan2 (libsleef-dev) in the batch component" ON)
if(QUATFRAME_BUILD_BATCH)
  add_library(quatframe_batch STATIC src/batch/batch.cpp)
  add_library(quatframe::batch ALIAS quatframe_batch)
  set_target_properties(quatframe_batch PROPERTIES EXPORT_NAME batch POSITION_INDEPENDENT_CODE ON
                                                   CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON CXX_EXTENSIONS OFF)
  target_link_libraries(quatframe_batch PUBLIC quatframe)
  # The kernels' loops are vectorised per target: -O3 unless the build is for debugging.
  target_compile_options(quatframe_batch PRIVATE $<$<NOT:$<CONFIG:Debug>>:-O3>)
  if(QUATFRAME_USE_SLEEF)
    find_path(QUATFRAME_SLEEF_INCLUDE_DIR sleef.h)
    find_library(QUATFRAME_SLEEF_LIBRARY sleef)
    if(NOT QUATFRAME_SLEEF_INCLUDE_DIR OR NOT QUATFRAME_SLEEF_LIBRARY)
      message(FATAL_ERROR "SLEEF not found: install libsleef-dev (scripts/setup does), or configure with "
                          "-DQUATFRAME_USE_SLEEF=OFF to use libm's atan2 in the batch kernels")
    endif()
    target_include_directories(quatframe_batch PRIVATE ${QUATFRAME_SLEEF_INCLUDE_DIR})
    target_compile_definitions(quatframe_batch PRIVATE QUATFRAME_BATCH_SLEEF=1)
    # By name, so that the installed target needs nothing but the library on the linker path.
    target_link_libraries(quatframe_batch PRIVATE sleef)
  else()
    target_compile_definitions(quatframe_batch PRIVATE QUATFRAME_BATCH_SLEEF=0)
  endif()
  list(APPEND QUATFRAME_INSTALL_TARGETS quatframe_batch)
endif()

# The frames-file loader (<quatframe/frames_file.hpp>) also needs toml++: built when toml++ is
# there (the tool needs it; scripts/setup installs it), left out otherwise.
find_package(tomlplusplus 3 QUIET)
if(tomlplusplus_FOUND)
  add_library(quatframe_frames_file INTERFACE)
  add_library(quatframe::frames_file ALIAS quatframe_frames_file)
  set_target_properties(quatframe_frames_file PROPERTIES EXPORT_NAME frames_file)
  target_link_libraries(quatframe_frames_file INTERFACE quatframe tomlplusplus::tomlplusplus)
  list(APPEND QUATFRAME_INSTALL_TARGETS quatframe_frames_file)
else()
  message(STATUS "toml++ not found: the frames_file component (and the tool) are not built")
endif()

install(TARGETS quatframe ${QUATFRAME_INSTALL_TARGETS} EXPORT quatframeTargets)
install(DIRECTORY include/quatframe DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
set(QUATFRAME_CMAKE_DIR ${CMAKE_INSTALL_DATADIR}/cmake/quatframe)
install(EXPORT quatframeTargets NAMESPACE quatframe:: DESTINATION ${QUATFRAME_CMAKE_DIR})
configure_package_config_file(cmake/quatframeConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/quatframeConfig.cmake
  INSTALL_DESTINATION ${QUATFRAME_CMAKE_DIR})
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/quatframeConfigVersion.cmake
  COMPATIBILITY SameMinorVersion ARCH_INDEPENDENT)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/quatframeConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/quatframeConfigVersion.cmake
        DESTINATION ${QUATFRAME_CMAKE_DIR})

if(PROJECT_IS_TOP_LEVEL)
  option(QUATFRAME_BUILD_TOOLS "Build the quatframe command-line tool" ON)
  option(QUATFRAME_BUILD_TESTS "Build the tests" ON)

  if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
    set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
  endif()
  set(CMAKE_CXX_STANDARD 17)  # explicit -std=c++17 for our own targets (and clang-tidy)
  set(CMAKE_CXX_STANDARD_REQUIRED ON)
  set(CMAKE_CXX_EXTENSIONS OFF)
  include(cmake/Sanitizers.cmake)
  # Warnings for our own targets only, never in the INTERFACE of quatframe.
  set(QUATFRAME_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)

  if(QUATFRAME_BUILD_TOOLS)
    if(NOT TARGET quatframe_frames_file OR NOT TARGET quatframe_batch)
      message(FATAL_ERROR "the tool needs toml++ (libtomlplusplus-dev) and the batch component: run scripts/setup, "
                          "or configure with -DQUATFRAME_BUILD_TOOLS=OFF -DQUATFRAME_BUILD_TESTS=OFF for the library alone")
    endif()
    add_subdirectory(tools/draw)
    add_subdirectory(tools/quatframe)
    add_subdirectory(tools/accuracy)
  endif()
  if(QUATFRAME_BUILD_TESTS)
    enable_testing()
    add_subdirectory(tests)
  endif()
  # The Python package (python/): pybind11 on Debian's python3 and numpy. /usr/bin/python3 is
  # preferred to a python3 earlier on PATH, which may lack Debian's numpy and scipy.
  option(QUATFRAME_BUILD_PYTHON "Build the Python package quatframe (pybind11-dev, python3-dev, python3-numpy)" ON)
  if(QUATFRAME_BUILD_PYTHON)
    if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
      set(Python_EXECUTABLE /usr/bin/python3)
    endif()
    set(PYBIND11_FINDPYTHON ON)
    find_package(Python 3.9 COMPONENTS Interpreter Development.Module NumPy)
    find_package(pybind11 2.10 CONFIG)
    if(NOT pybind11_FOUND OR NOT Python_NumPy_FOUND OR NOT TARGET quatframe_batch OR NOT TARGET quatframe_frames_file)
      message(FATAL_ERROR "the Python package needs pybind11-dev, python3-dev, python3-numpy, toml++ and the batch "
                          "component: run scripts/setup, or configure with -DQUATFRAME_BUILD_PYTHON=OFF")
    endif()
    add_subdirectory(python)
  endif()
  option(QUATFRAME_BUILD_BENCHMARKS "Build the benchmarks (Google Benchmark, Eigen, GLM)" ON)
  if(QUATFRAME_BUILD_BENCHMARKS)
    add_subdirectory(benchmarks)
  endif()
  option(QUATFRAME_BUILD_FUZZERS "Build the libFuzzer targets (clang only)" OFF)
  if(QUATFRAME_BUILD_FUZZERS)
    add_subdirectory(tests/fuzz)
  endif()
  # The frame buffer's thread stress test (tests/stress): built by the tests, or alone in a
  # ThreadSanitizer build (scripts/test: -DQUATFRAME_TSAN=ON -DQUATFRAME_BUILD_TESTS=OFF).
  if(QUATFRAME_BUILD_TESTS OR QUATFRAME_TSAN)
    add_subdirectory(tests/stress)
  endif()
endif()
