# libFuzzer targets (clang: -DCMAKE_CXX_COMPILER=clang++ -DQUATFRAME_BUILD_FUZZERS=ON); scripts/fuzz
# builds and runs them. Seed corpora: tests/fuzz/corpus/<target>/. fuzz_input.hpp: the byte reader.
set(QUATFRAME_FUZZ_FLAGS -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all)
# fuzz_lines compiles the tool's reading and writing into itself, so that its coverage guides the
# fuzzer (quatframe_tool_core is built without -fsanitize=fuzzer).
set(TOOL ${PROJECT_SOURCE_DIR}/tools/quatframe)
set(fuzz_lines_sources ${TOOL}/stream.cpp ${TOOL}/text.cpp ${TOOL}/record.cpp ${TOOL}/output.cpp ${TOOL}/rotation_io.cpp)
foreach(target fuzz_numbers fuzz_frames_file fuzz_conversions fuzz_calculus fuzz_lines)
  add_executable(${target} ${target}.cpp ${${target}_sources})
  target_compile_options(${target} PRIVATE ${QUATFRAME_FUZZ_FLAGS} -g -O1)
  target_link_options(${target} PRIVATE ${QUATFRAME_FUZZ_FLAGS})
endforeach()
target_link_libraries(fuzz_numbers PRIVATE quatframe_tool_core)
target_link_libraries(fuzz_frames_file PRIVATE quatframe::frames_file)
target_link_libraries(fuzz_conversions PRIVATE quatframe::quatframe)
target_link_libraries(fuzz_calculus PRIVATE quatframe::quatframe)
find_package(fmt REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
target_include_directories(fuzz_lines PRIVATE ${TOOL})
target_link_libraries(fuzz_lines PRIVATE quatframe::quatframe fmt::fmt nlohmann_json::nlohmann_json)
