# A project that uses an installed quatframe, as a user's would.
cmake_minimum_required(VERSION 3.16)
project(quatframe_consumer LANGUAGES CXX)

find_package(quatframe 0.1 REQUIRED)
message(STATUS "quatframe found in ${quatframe_DIR}")

add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE quatframe::quatframe)
