# The pictures: projection, layout and SVG (quatframe_draw, also compiled to WebAssembly for the
# page in web/), and the PNG backend through cairo (quatframe_draw_png, the tool's only).
find_package(fmt REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)

add_library(quatframe_draw STATIC picture.cpp scenes.cpp)
target_include_directories(quatframe_draw PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(quatframe_draw PUBLIC quatframe::quatframe quatframe_tool_text fmt::fmt)
target_compile_options(quatframe_draw PRIVATE ${QUATFRAME_WARNINGS})

add_library(quatframe_draw_png STATIC png.cpp)
target_link_libraries(quatframe_draw_png PUBLIC quatframe_draw PRIVATE PkgConfig::CAIRO)
target_compile_options(quatframe_draw_png PRIVATE ${QUATFRAME_WARNINGS})
