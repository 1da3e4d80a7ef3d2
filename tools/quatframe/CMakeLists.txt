find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

configure_file(${PROJECT_SOURCE_DIR}/cmake/version.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/quatframe_tool/version.hpp @ONLY)

# The numbers' text (parsing, shortest forms, the seed's exact forms), shared with the pictures.
add_library(quatframe_tool_text STATIC text.cpp)
target_include_directories(quatframe_tool_text PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(quatframe_tool_text PUBLIC quatframe::quatframe fmt::fmt nlohmann_json::nlohmann_json)
target_compile_options(quatframe_tool_text PRIVATE ${QUATFRAME_WARNINGS})

# The tool's parsing, conversion and printing, apart from main() so that fuzzers link it too.
# One file per subcommand, each registering its options and its callback (command.hpp).
add_library(quatframe_tool_core STATIC
  output.cpp record.cpp stream.cpp rotation_io.cpp command.cpp
  example.cpp convert.cpp frames.cpp slerp.cpp mean.cpp align.cpp compose.cpp inverse.cpp relative.cpp apply.cpp series.cpp draw.cpp)
target_include_directories(quatframe_tool_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(quatframe_tool_core PUBLIC quatframe::quatframe quatframe::batch quatframe::frames_file fmt::fmt
  nlohmann_json::nlohmann_json CLI11::CLI11 quatframe_tool_text quatframe_draw_png)
target_compile_options(quatframe_tool_core PRIVATE ${QUATFRAME_WARNINGS})

add_executable(quatframe_tool main.cpp)
set_target_properties(quatframe_tool PROPERTIES OUTPUT_NAME quatframe)
target_include_directories(quatframe_tool PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(quatframe_tool PRIVATE quatframe_tool_core)
target_compile_options(quatframe_tool PRIVATE ${QUATFRAME_WARNINGS})
install(TARGETS quatframe_tool RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
