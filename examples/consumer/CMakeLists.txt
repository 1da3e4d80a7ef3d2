# A project that uses an installed quatframe, as a user's would. CONSUMER_COMPONENTS chooses what
# it asks for (default: all three); CONSUMER_STRICT builds it with -O3 -march=native and every
# warning an error, quatframe's headers not treated as system headers (Eigen's still are).
cmake_minimum_required(VERSION 3.16)
project(quatframe_consumer LANGUAGES CXX)

set(CONSUMER_COMPONENTS "core;batch;frames_file" CACHE STRING "quatframe components to ask for")
option(CONSUMER_STRICT "-O3 -march=native, all warnings as errors, on quatframe's headers too" OFF)
find_package(quatframe 0.1 REQUIRED COMPONENTS ${CONSUMER_COMPONENTS})
message(STATUS "quatframe found in ${quatframe_DIR}, components: ${CONSUMER_COMPONENTS}")

add_executable(consumer main.cpp)
set_target_properties(consumer PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON)
target_link_libraries(consumer PRIVATE quatframe::quatframe)
if("batch" IN_LIST CONSUMER_COMPONENTS)
  target_link_libraries(consumer PRIVATE quatframe::batch)
  target_compile_definitions(consumer PRIVATE CONSUMER_BATCH=1)
endif()
if("frames_file" IN_LIST CONSUMER_COMPONENTS)
  target_link_libraries(consumer PRIVATE quatframe::frames_file)
  target_compile_definitions(consumer PRIVATE CONSUMER_FRAMES_FILE=1)
endif()
if(CONSUMER_STRICT)
  set_target_properties(consumer PROPERTIES NO_SYSTEM_FROM_IMPORTED ON)
  find_package(Eigen3 3.4 REQUIRED NO_MODULE)
  get_target_property(eigen_include Eigen3::Eigen INTERFACE_INCLUDE_DIRECTORIES)
  target_include_directories(consumer SYSTEM PRIVATE ${eigen_include})
  target_compile_options(consumer PRIVATE -O3 -march=native -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Werror)
endif()
