# libFuzzer targets (clang: -DCMAKE_CXX_COMPILER=clang++ -DQUATFRAME_BUILD_FUZZERS=ON); scripts/fuzz
# builds and runs them. Seed corpora: tests/fuzz/corpus/<target>/.
set(QUATFRAME_FUZZ_FLAGS -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all)
foreach(target fuzz_numbers fuzz_frames_file fuzz_conversions fuzz_calculus)
  add_executable(${target} ${target}.cpp)
  target_compile_options(${target} PRIVATE ${QUATFRAME_FUZZ_FLAGS} -g -O1)
  target_link_options(${target} PRIVATE ${QUATFRAME_FUZZ_FLAGS})
endforeach()
target_link_libraries(fuzz_numbers PRIVATE quatframe_tool_core)
target_link_libraries(fuzz_frames_file PRIVATE quatframe::frames_file)
target_link_libraries(fuzz_conversions PRIVATE quatframe::quatframe)
target_link_libraries(fuzz_calculus PRIVATE quatframe::quatframe)
