# Compiles SOURCE with FLAGS and DEFINES. Without EXPECT_ERROR it must compile; with it, it must
# fail AND the compiler's output must match the EXPECT_ERROR regex, so that a program failing
# for an unrelated reason (a typo, a missing header) does not pass as a negative test.
set(defs)
foreach(d IN LISTS DEFINES)
  list(APPEND defs -D${d})
endforeach()
execute_process(COMMAND ${COMPILER} ${FLAGS} ${defs} ${SOURCE}
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(EXPECT_ERROR STREQUAL "")
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "expected ${SOURCE} to compile, it did not:\n${err}")
  endif()
else()
  if(rc EQUAL 0)
    message(FATAL_ERROR "expected ${SOURCE} with ${DEFINES} NOT to compile, but it compiled")
  endif()
  if(NOT "${out}${err}" MATCHES "${EXPECT_ERROR}")
    message(FATAL_ERROR "${SOURCE} with ${DEFINES} failed, but not with '${EXPECT_ERROR}':\n${err}")
  endif()
  message(STATUS "failed to compile as expected: ${EXPECT_ERROR}")
endif()
