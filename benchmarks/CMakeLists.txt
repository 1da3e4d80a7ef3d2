# Google Benchmark suite: quatframe beside Eigen and GLM (benchmarks/run builds it -O3 -march=native
# and writes the table; the test suite only runs each benchmark once, briefly, to prove it works).
find_package(benchmark REQUIRED)
find_package(glm QUIET)
add_executable(quatframe_benchmarks bench.cpp)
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
