# Installs quatframe from BUILD_DIR into a fresh prefix, then configures, builds and runs the
# consumer project CONSUMER_DIR against it with find_package(quatframe COMPONENTS …), as a user
# would, for each combination of components: the core alone (with toml++ made unfindable, as on
# a machine without it; SLEEF is never looked for), core + batch, core + frames_file, and all
# three. Each is built with -O3 -march=native and every warning an error on quatframe's headers.
file(REMOVE_RECURSE ${WORK_DIR})
set(prefix ${WORK_DIR}/prefix)
execute_process(COMMAND ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${prefix} RESULT_VARIABLE rc OUTPUT_QUIET)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "cmake --install failed")
endif()
if(NOT EXISTS ${prefix}/include/quatframe/quatframe.hpp)
  message(FATAL_ERROR "headers not installed")
endif()
foreach(combination "core" "core;batch" "core;frames_file" "core;batch;frames_file")
  string(REPLACE ";" "+" tag "${combination}")
  set(build ${WORK_DIR}/build-${tag})
  set(extra)
  if(combination STREQUAL "core")
    set(extra -DCMAKE_DISABLE_FIND_PACKAGE_tomlplusplus=ON)
  endif()
  execute_process(COMMAND ${CMAKE_COMMAND} -S ${CONSUMER_DIR} -B ${build} -DCMAKE_PREFIX_PATH=${prefix}
                          "-DCONSUMER_COMPONENTS=${combination}" -DCONSUMER_STRICT=ON ${extra}
    RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "consumer (${tag}) configure failed:\n${out}\n${err}")
  endif()
  execute_process(COMMAND ${CMAKE_COMMAND} --build ${build} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "consumer (${tag}) build failed:\n${out}\n${err}")
  endif()
  execute_process(COMMAND ${build}/consumer RESULT_VARIABLE rc OUTPUT_VARIABLE out)
  message(STATUS "consumer (${tag}) printed: ${out}")
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "consumer (${tag}) failed (exit ${rc}): ${out}")
  endif()
endforeach()
# Asking for a component that does not exist fails at configure time, naming it.
execute_process(COMMAND ${CMAKE_COMMAND} -S ${CONSUMER_DIR} -B ${WORK_DIR}/build-unknown -DCMAKE_PREFIX_PATH=${prefix}
                        "-DCONSUMER_COMPONENTS=core;python"
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(rc EQUAL 0 OR NOT "${out}${err}" MATCHES "unknown quatframe component 'python'")
  message(FATAL_ERROR "an unknown component was not refused by name:\n${out}\n${err}")
endif()
