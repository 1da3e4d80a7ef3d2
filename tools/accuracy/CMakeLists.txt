# The accuracy report (docs/accuracy.md) and its regression check.
add_executable(quatframe_accuracy accuracy.cpp)
set_target_properties(quatframe_accuracy PROPERTIES OUTPUT_NAME accuracy)
target_link_libraries(quatframe_accuracy PRIVATE quatframe::quatframe quatframe::batch)
target_compile_options(quatframe_accuracy PRIVATE ${QUATFRAME_WARNINGS} -Wno-conversion)
