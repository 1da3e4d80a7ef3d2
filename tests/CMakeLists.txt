find_package(GTest REQUIRED)
find_package(rapidcheck REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

# One binary for the library's unit, conformance and property tests.
add_executable(quatframe_tests
  seed_conformance_test.cpp
  quaternion_test.cpp
  representations_test.cpp
  euler_test.cpp
  frame_rotation_test.cpp
  properties_test.cpp
  conventions_test.cpp
  scipy_reference_test.cpp
  transform_test.cpp
  frame_graph_test.cpp
  frame_buffer_test.cpp
  frames_file_test.cpp
  batch_test.cpp
  so3_test.cpp
  calculus_test.cpp
  typed_calculus_test.cpp
  se3_test.cpp
  dual_quaternion_test.cpp
  nearest_rotation_test.cpp
  davenport_test.cpp
  symmetry_test.cpp
  time_series_test.cpp
  align_exact_test.cpp
  atan2_test.cpp
  try_forms_test.cpp
  hostile_numbers_test.cpp)
find_path(QUATFRAME_CERES_JET_DIR ceres/jet.h)
if(QUATFRAME_CERES_JET_DIR)
  target_sources(quatframe_tests PRIVATE jet_test.cpp)  # ceres Jet, header only
endif()
target_link_libraries(quatframe_tests PRIVATE quatframe::quatframe quatframe::batch quatframe::frames_file GTest::gtest GTest::gtest_main rapidcheck rapidcheck_gtest
  nlohmann_json::nlohmann_json)
target_compile_definitions(quatframe_tests PRIVATE QUATFRAME_REFERENCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}/reference"
  QUATFRAME_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples")
target_compile_options(quatframe_tests PRIVATE ${QUATFRAME_WARNINGS})
include(GoogleTest)
gtest_discover_tests(quatframe_tests DISCOVERY_TIMEOUT 60)

# Each dispatch target of the batch component, forced by QUATFRAME_BATCH_TARGET: the batch
# tests (which include the streaming stores above 8 MiB and every SLEEF width) and the accuracy
# report's batch rows run once per target this CPU has; Batch.DispatchFollowsTheEnvironment
# checks that the forced target is the one in use. Detected at configure time with the same
# builtins the dispatcher uses.
include(CheckCXXSourceRuns)
check_cxx_source_runs("int main() { return __builtin_cpu_supports(\"avx2\") && __builtin_cpu_supports(\"fma\") ? 0 : 1; }"
  QUATFRAME_HOST_HAS_AVX2)
check_cxx_source_runs("int main() { return __builtin_cpu_supports(\"avx512f\") && __builtin_cpu_supports(\"avx512dq\") &&
  __builtin_cpu_supports(\"avx512vl\") && __builtin_cpu_supports(\"avx512bw\") ? 0 : 1; }" QUATFRAME_HOST_HAS_AVX512)
set(_dispatch_targets baseline)
if(QUATFRAME_HOST_HAS_AVX2)
  list(APPEND _dispatch_targets avx2)
endif()
if(QUATFRAME_HOST_HAS_AVX512)
  list(APPEND _dispatch_targets avx512)
endif()
foreach(target IN LISTS _dispatch_targets)
  add_test(NAME dispatch.${target}.batch COMMAND quatframe_tests --gtest_filter=Batch.*)
  set_tests_properties(dispatch.${target}.batch PROPERTIES ENVIRONMENT "QUATFRAME_BATCH_TARGET=${target}"
    LABELS dispatch)
endforeach()

# No public header mentions an instruction set or an optional library, and no function of the
# batch component outside its per-target kernel namespaces uses AVX registers (so no inline
# function another translation unit also defines can be the AVX-512 copy).
add_test(NAME dispatch.headers_have_no_isa_macros
  COMMAND ${CMAKE_COMMAND} -DINCLUDE_DIR=${PROJECT_SOURCE_DIR}/include -P ${CMAKE_CURRENT_SOURCE_DIR}/dispatch/check_headers.cmake)
find_program(QUATFRAME_OBJDUMP NAMES objdump)
if(QUATFRAME_OBJDUMP AND TARGET quatframe_batch)
  add_test(NAME dispatch.wide_registers_only_in_target_kernels
    COMMAND ${CMAKE_COMMAND} -DOBJDUMP=${QUATFRAME_OBJDUMP} -DLIBRARY=$<TARGET_FILE:quatframe_batch>
      -P ${CMAKE_CURRENT_SOURCE_DIR}/dispatch/check_object.cmake)
endif()
# Two translation units, one built with -mavx512f and one without, in one program: it links,
# both see one dispatcher, and the results agree.
add_executable(quatframe_two_tu_test dispatch/two_tu_main.cpp dispatch/two_tu_other.cpp)
target_link_libraries(quatframe_two_tu_test PRIVATE quatframe::quatframe quatframe::batch)
if(QUATFRAME_HOST_HAS_AVX512)
  set_source_files_properties(dispatch/two_tu_other.cpp PROPERTIES COMPILE_OPTIONS "-mavx512f;-mavx2;-mfma")
endif()
add_test(NAME dispatch.two_translation_units COMMAND quatframe_two_tu_test)
set_tests_properties(dispatch.two_translation_units PROPERTIES LABELS dispatch)

# The non-throwing forms in a build without exceptions (-fno-exceptions, every warning an error).
add_executable(quatframe_no_exceptions_test no_exceptions/no_exceptions.cpp)
target_link_libraries(quatframe_no_exceptions_test PRIVATE quatframe::quatframe)
target_compile_options(quatframe_no_exceptions_test PRIVATE -fno-exceptions ${QUATFRAME_WARNINGS} -Werror)
add_test(NAME no_exceptions.try_forms COMMAND quatframe_no_exceptions_test)

# Compile-only checks: programs that must compile (the controls: every warning an error), and
# programs that must NOT, each matched on its quatframe message (every error line must be it:
# check_compile.cmake), by the build's compiler and by clang when it is installed (scripts/setup
# installs it). Eigen is a system include, as CMake gives it to a consumer; quatframe is not.
get_target_property(_eigen_inc Eigen3::Eigen INTERFACE_INCLUDE_DIRECTORIES)
set(_static_flags -std=c++17 -fsyntax-only -I${PROJECT_SOURCE_DIR}/include -isystem ${_eigen_inc}
    -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Werror)
set(_static_compilers gcc ${CMAKE_CXX_COMPILER})
find_program(QUATFRAME_CLANGXX NAMES clang++ clang++-14)
if(QUATFRAME_CLANGXX)
  list(APPEND _static_compilers clang ${QUATFRAME_CLANGXX})
endif()
function(quatframe_static_test name source)
  cmake_parse_arguments(ARG "WILL_FAIL" "EXPECT_ERROR" "DEFINES" ${ARGN})
  set(compilers ${_static_compilers})
  while(compilers)
    list(POP_FRONT compilers tag compiler)
    add_test(NAME static.${tag}.${name}
      COMMAND ${CMAKE_COMMAND}
        -DCOMPILER=${compiler}
        "-DFLAGS=${_static_flags}"
        "-DDEFINES=${ARG_DEFINES}"
        -DSOURCE=${CMAKE_CURRENT_SOURCE_DIR}/static/${source}
        "-DEXPECT_ERROR=${ARG_EXPECT_ERROR}"
        -P ${CMAKE_CURRENT_SOURCE_DIR}/static/check_compile.cmake)
    set_tests_properties(static.${tag}.${name} PROPERTIES LABELS static)
    if(ARG_WILL_FAIL)
      set_tests_properties(static.${tag}.${name} PROPERTIES WILL_FAIL TRUE)
    endif()
  endwhile()
endfunction()
set(_chain "quatframe: frames do not chain")
set(_other "quatframe: the frames differ")
set(_swapped "quatframe: the frames are the other way round")
set(_scalar "quatframe: the scalar types differ")
quatframe_static_test(frames_chain_compiles frame_chain.cpp)
quatframe_static_test(mismatched_product_fails frame_chain.cpp DEFINES QUATFRAME_MISMATCHED_PRODUCT EXPECT_ERROR ${_chain})
quatframe_static_test(mismatched_assignment_fails frame_chain.cpp
  DEFINES QUATFRAME_MISMATCHED_ASSIGNMENT EXPECT_ERROR ${_swapped})
quatframe_static_test(inverse_is_not_same_type_fails frame_chain.cpp
  DEFINES QUATFRAME_INVERSE_AS_SAME_TYPE EXPECT_ERROR ${_swapped})
quatframe_static_test(other_frames_fail frame_chain.cpp DEFINES QUATFRAME_OTHER_FRAMES EXPECT_ERROR ${_other})
quatframe_static_test(rotation_narrowing_fails frame_chain.cpp DEFINES QUATFRAME_SCALAR_NARROWING EXPECT_ERROR ${_scalar})
quatframe_static_test(rotation_times_vector4_fails frame_chain.cpp
  DEFINES QUATFRAME_VECTOR4 EXPECT_ERROR "quatframe: a FrameRotation carries 3-vectors")
quatframe_static_test(vector_narrowing_fails frame_chain.cpp
  DEFINES QUATFRAME_VECTOR_NARROWING EXPECT_ERROR "quatframe: the vector's scalar type is not the rotation's")
# The checker's own tests: an unrelated error does not pass for a quatframe one, alone or beside it.
quatframe_static_test(checker_refuses_an_unrelated_error frame_chain.cpp WILL_FAIL
  DEFINES QUATFRAME_UNRELATED_ERROR EXPECT_ERROR ${_swapped})
quatframe_static_test(checker_refuses_a_second_error frame_chain.cpp WILL_FAIL
  DEFINES QUATFRAME_MISMATCHED_ASSIGNMENT QUATFRAME_UNRELATED_ERROR EXPECT_ERROR ${_swapped})
quatframe_static_test(transforms_compile transform_types.cpp)
quatframe_static_test(core_header_is_light core_is_light.cpp)
quatframe_static_test(point_plus_point_fails transform_types.cpp
  DEFINES QUATFRAME_POINT_PLUS_POINT EXPECT_ERROR "quatframe: two points do not add")
quatframe_static_test(transform_of_bare_vector_fails transform_types.cpp
  DEFINES QUATFRAME_TRANSFORM_RAW_VECTOR EXPECT_ERROR "wrap it in Point<From> or Direction<From>")
quatframe_static_test(point_in_wrong_frame_fails transform_types.cpp
  DEFINES QUATFRAME_POINT_WRONG_FRAME EXPECT_ERROR "quatframe: the vector is not in the transform's From frame")
quatframe_static_test(mismatched_transforms_fail transform_types.cpp
  DEFINES QUATFRAME_TRANSFORM_MISMATCH EXPECT_ERROR ${_chain})
quatframe_static_test(swapped_transform_fails transform_types.cpp
  DEFINES QUATFRAME_TRANSFORM_SWAPPED EXPECT_ERROR ${_swapped})
quatframe_static_test(point_as_direction_fails transform_types.cpp
  DEFINES QUATFRAME_POINT_BECOMES_DIRECTION EXPECT_ERROR "quatframe: a Point is not a Direction")
quatframe_static_test(vector_in_other_frame_fails transform_types.cpp
  DEFINES QUATFRAME_VECTOR_OTHER_FRAME EXPECT_ERROR "quatframe: the vector is in another frame")
quatframe_static_test(mixed_frames_fail transform_types.cpp
  DEFINES QUATFRAME_MIXED_FRAMES EXPECT_ERROR "quatframe: the two vectors are in different frames")
quatframe_static_test(point_scaled_fails transform_types.cpp
  DEFINES QUATFRAME_POINT_SCALED EXPECT_ERROR "quatframe: a point does not scale")
quatframe_static_test(point_norm_fails transform_types.cpp
  DEFINES QUATFRAME_POINT_NORM EXPECT_ERROR "quatframe: a point has no length")
quatframe_static_test(point_dot_fails transform_types.cpp
  DEFINES QUATFRAME_POINT_DOT EXPECT_ERROR "quatframe: dot takes two directions")

quatframe_static_test(typed_calculus_compiles typed_calculus.cpp)
set(_tangent "quatframe: a tangent of FrameRotation<To, From> is written in To")
quatframe_static_test(tangent_of_third_frame_fails typed_calculus.cpp
  DEFINES QUATFRAME_TANGENT_THIRD_FRAME EXPECT_ERROR ${_tangent})
quatframe_static_test(tangent_of_same_frames_fails typed_calculus.cpp
  DEFINES QUATFRAME_TANGENT_SAME_FRAMES EXPECT_ERROR "quatframe: To and From are the same type")
quatframe_static_test(log_in_third_frame_fails typed_calculus.cpp
  DEFINES QUATFRAME_LOG_THIRD_FRAME EXPECT_ERROR "is written in To or From, not in a third frame")
quatframe_static_test(jacobian_of_other_input_fails typed_calculus.cpp
  DEFINES QUATFRAME_JACOBIAN_WRONG_INPUT EXPECT_ERROR "quatframe: the Jacobian's input is written in another frame")
quatframe_static_test(jacobians_that_do_not_chain_fail typed_calculus.cpp
  DEFINES QUATFRAME_JACOBIAN_CHAIN EXPECT_ERROR "quatframe: Jacobians do not chain")
quatframe_static_test(compose_with_mixed_forms_fails typed_calculus.cpp
  DEFINES QUATFRAME_COMPOSE_MIXED_FORMS EXPECT_ERROR "quatframe: compose's Jacobians name the tangent frames of one form")
quatframe_static_test(inverse_jacobian_in_wrong_frame_fails typed_calculus.cpp
  DEFINES QUATFRAME_INVERSE_JACOBIAN EXPECT_ERROR "quatframe: the inverse's tangent is written in the other frame")
quatframe_static_test(spline_rate_in_third_frame_fails typed_calculus.cpp
  DEFINES QUATFRAME_SPLINE_THIRD_FRAME EXPECT_ERROR "quatframe: the spline's angular velocity is written in its To or From")
quatframe_static_test(swapped_alignment_fails typed_calculus.cpp
  DEFINES QUATFRAME_ALIGN_SWAPPED EXPECT_ERROR ${_swapped})
quatframe_static_test(batch_in_wrong_frame_fails typed_calculus.cpp
  DEFINES QUATFRAME_BATCH_WRONG_FRAME EXPECT_ERROR "quatframe: the input vectors are not in the rotation's From frame")
quatframe_static_test(batch_compose_without_chain_fails typed_calculus.cpp
  DEFINES QUATFRAME_BATCH_NO_CHAIN EXPECT_ERROR "quatframe: frames do not chain: a")
quatframe_static_test(graph_tag_without_name_fails typed_calculus.cpp
  DEFINES QUATFRAME_GRAPH_UNNAMED_TAG EXPECT_ERROR "quatframe: a frame tag used with the frame graph carries its run-time name")

# Every public template explicitly instantiated for each scalar type quatframe claims (float,
# double, long double, Eigen's AutoDiffScalar, ceres' Jet from Debian's libceres-dev, header only),
# by GCC and clang with every warning an error.
find_path(QUATFRAME_CERES_JET_DIR ceres/jet.h)
if(NOT QUATFRAME_CERES_JET_DIR)
  message(WARNING "ceres/jet.h not found (Debian libceres-dev; scripts/setup --test-tools installs it): "
                  "the ceres Jet tests will fail")
  add_test(NAME generic.ceres_jet_is_installed COMMAND ${CMAKE_COMMAND} -E false)
endif()
set(_scalar_names float double long_double autodiff jet)
foreach(index RANGE 1 5)
  math(EXPR _i "${index} - 1")
  list(GET _scalar_names ${_i} _name)
  quatframe_static_test(instantiate_${_name} ../generic/instantiate.cpp DEFINES QF_SCALAR=${index})
endforeach()

# The installed package, used by a consumer project as a user would.
add_test(NAME install.consumer
  COMMAND ${CMAKE_COMMAND}
    -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
    -DBUILD_DIR=${PROJECT_BINARY_DIR}
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/install_consumer
    -DCONSUMER_DIR=${PROJECT_SOURCE_DIR}/examples/consumer
    -P ${CMAKE_CURRENT_SOURCE_DIR}/install/check_install.cmake)
set_tests_properties(install.consumer PROPERTIES TIMEOUT 600 LABELS install)

if(QUATFRAME_BUILD_BENCHMARKS)
  # Every benchmark once, briefly: proves they run; no timing is judged in tests.
  add_test(NAME benchmarks.smoke COMMAND quatframe_benchmarks --benchmark_min_time=0.0001 --benchmark_filter=-/10000000)
  set_tests_properties(benchmarks.smoke PROPERTIES TIMEOUT 600 LABELS benchmark)
endif()
if(QUATFRAME_BUILD_TOOLS)
  add_subdirectory(cli)
  # Accuracy regressions: every case of docs/accuracy.md within its bound.
  add_test(NAME accuracy.check COMMAND quatframe_accuracy --samples 3000 --check)
  set_tests_properties(accuracy.check PROPERTIES TIMEOUT 600)
endif()

# The pictures' geometry (tools/draw): the view, the panels, the Euler turns, the example sheet.
if(TARGET quatframe_draw)
  add_executable(quatframe_draw_tests draw/draw_test.cpp)
  target_link_libraries(quatframe_draw_tests PRIVATE quatframe_draw GTest::gtest GTest::gtest_main)
  target_compile_options(quatframe_draw_tests PRIVATE ${QUATFRAME_WARNINGS})
  gtest_discover_tests(quatframe_draw_tests DISCOVERY_TIMEOUT 60)
endif()

# The pictures in headless Chromium: every kind of SVG rendered, its pixels read where the
# axis tips must be (tests/pictures, pytest with Pillow); xmllint on each SVG.
if(TARGET quatframe_tool)
  find_program(QUATFRAME_CHROMIUM NAMES chromium chromium-browser)
  find_program(QUATFRAME_XMLLINT xmllint)
  if(NOT QUATFRAME_CHROMIUM OR NOT QUATFRAME_XMLLINT)
    # Missing is a failure, not a skip: scripts/setup --test-tools installs them.
    add_test(NAME pictures.chromium_and_xmllint_are_installed COMMAND ${CMAKE_COMMAND} -E false)
  else()
    if(NOT DEFINED Python_EXECUTABLE)
      set(Python_EXECUTABLE /usr/bin/python3)
    endif()
    add_test(NAME pictures.svg_in_chromium
      COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/pictures)
    set_tests_properties(pictures.svg_in_chromium PROPERTIES ENVIRONMENT
      "QUATFRAME_TOOL=$<TARGET_FILE:quatframe_tool>;QUATFRAME_SOURCE_DIR=${PROJECT_SOURCE_DIR};CHROMIUM=${QUATFRAME_CHROMIUM}")
  endif()
endif()

# The converter page (web/): built by scripts/web with Debian's emscripten into build/web (a
# fixture, so ctest builds it once), then driven in headless Chromium (tests/web): values typed,
# every output read back from the DOM and compared with `quatframe convert`.
if(TARGET quatframe_tool)
  find_program(QUATFRAME_EMCC emcc)
  if(NOT QUATFRAME_EMCC OR NOT QUATFRAME_CHROMIUM)
    add_test(NAME web.emscripten_and_chromium_are_installed COMMAND ${CMAKE_COMMAND} -E false)
  else()
    add_test(NAME web.build COMMAND ${PROJECT_SOURCE_DIR}/scripts/web ${CMAKE_BINARY_DIR}/web)
    set_tests_properties(web.build PROPERTIES FIXTURES_SETUP web_page TIMEOUT 600)
    add_test(NAME web.page_in_chromium
      COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/web)
    set_tests_properties(web.page_in_chromium PROPERTIES FIXTURES_REQUIRED web_page ENVIRONMENT
      "QUATFRAME_TOOL=$<TARGET_FILE:quatframe_tool>;QUATFRAME_WEB_DIR=${CMAKE_BINARY_DIR}/web;CHROMIUM=${QUATFRAME_CHROMIUM}")
  endif()
endif()

# The API reference builds without a warning (scripts/docs, Doxygen).
find_program(QUATFRAME_DOXYGEN doxygen)
if(QUATFRAME_DOXYGEN)
  add_test(NAME docs.doxygen COMMAND ${PROJECT_SOURCE_DIR}/scripts/docs ${CMAKE_BINARY_DIR}/docs)
else()
  add_test(NAME docs.doxygen_is_installed COMMAND ${CMAKE_COMMAND} -E false)
endif()
