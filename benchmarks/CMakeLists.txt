# Google Benchmark suite: quatframe beside Eigen and GLM (benchmarks/run builds it -O3 -march=native
# and writes the table; the test suite only runs each benchmark once, briefly, to prove it works).
find_package(benchmark REQUIRED)
find_package(glm QUIET)
add_executable(quatframe_benchmarks bench.cpp se3_bench.cpp)
target_link_libraries(quatframe_benchmarks PRIVATE quatframe::quatframe quatframe::batch benchmark::benchmark)
# The old header-only batch kernels (legacy/batch_v0.hpp) used SLEEF through its own header.
target_compile_definitions(quatframe_benchmarks PRIVATE QUATFRAME_HAVE_SLEEF=1)
target_link_libraries(quatframe_benchmarks PRIVATE sleef)
if(TARGET glm::glm)
  target_link_libraries(quatframe_benchmarks PRIVATE glm::glm)
endif()
option(QUATFRAME_NATIVE "Compile the benchmarks with -march=native" OFF)
if(QUATFRAME_NATIVE)
  target_compile_options(quatframe_benchmarks PRIVATE -march=native)
endif()

# The frame buffer beside tf2's BufferCore (Debian libtf2-dev: ROS 1 geometry2, no catkin needed),
# when tf2 is installed (scripts/setup --test-tools installs it).
find_path(QUATFRAME_TF2_INCLUDE_DIR tf2/buffer_core.h)
find_library(QUATFRAME_TF2_LIBRARY tf2)
find_library(QUATFRAME_ROSTIME_LIBRARY rostime)
find_library(QUATFRAME_CPP_COMMON_LIBRARY cpp_common)
if(QUATFRAME_TF2_INCLUDE_DIR AND QUATFRAME_TF2_LIBRARY AND QUATFRAME_ROSTIME_LIBRARY AND QUATFRAME_CPP_COMMON_LIBRARY)
  add_executable(quatframe_frame_buffer_benchmarks frame_buffer_vs_tf2.cpp)
  target_include_directories(quatframe_frame_buffer_benchmarks SYSTEM PRIVATE ${QUATFRAME_TF2_INCLUDE_DIR})
  target_link_libraries(quatframe_frame_buffer_benchmarks PRIVATE quatframe::quatframe benchmark::benchmark
    ${QUATFRAME_TF2_LIBRARY} ${QUATFRAME_ROSTIME_LIBRARY} ${QUATFRAME_CPP_COMMON_LIBRARY})
  if(QUATFRAME_NATIVE)
    target_compile_options(quatframe_frame_buffer_benchmarks PRIVATE -march=native)
  endif()
  if(QUATFRAME_BUILD_TESTS)
    # Once, briefly: it runs, and the two buffers agree on every lookup (BM_SidesAgree).
    add_test(NAME benchmarks.frame_buffer_vs_tf2 COMMAND quatframe_frame_buffer_benchmarks --benchmark_min_time=0.001)
    set_tests_properties(benchmarks.frame_buffer_vs_tf2 PROPERTIES TIMEOUT 300 LABELS benchmark
      FAIL_REGULAR_EXPRESSION "disagree|ERROR OCCURRED")
  endif()
else()
  message(STATUS "tf2 (libtf2-dev) not found: the frame buffer benchmark beside tf2 is not built")
endif()
