# The frame buffer under real threads: two writers at 1 kHz, a static updater, readers checking
# every lookup against the known motion. Here for 3 s with the normal build; scripts/test also
# runs it under ThreadSanitizer (QUATFRAME_TSAN=ON) for $QUATFRAME_TSAN_SECONDS.
find_package(Threads REQUIRED)
add_executable(quatframe_frame_buffer_stress frame_buffer_stress.cpp)
target_link_libraries(quatframe_frame_buffer_stress PRIVATE quatframe::quatframe Threads::Threads)
target_compile_options(quatframe_frame_buffer_stress PRIVATE ${QUATFRAME_WARNINGS})
if(QUATFRAME_BUILD_TESTS)
  add_test(NAME stress.frame_buffer COMMAND quatframe_frame_buffer_stress 3 2)
  set_tests_properties(stress.frame_buffer PROPERTIES LABELS stress TIMEOUT 60)
endif()
