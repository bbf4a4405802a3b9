# The examples as a C++ user builds them: against an installed taut, found with find_package.
#   cmake -S examples -B build-examples -DCMAKE_PREFIX_PATH="<taut prefix>;<Eigen prefix>"
cmake_minimum_required(VERSION 3.18)
project(taut_examples LANGUAGES C CXX)

# Optimised unless told otherwise, as the library's own build: control_loop_cpp prints timings.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

if(NOT TARGET taut::taut)
  find_package(taut REQUIRED)
endif()

add_executable(solve_one_pose solve_one_pose.cpp)
target_link_libraries(solve_one_pose PRIVATE taut::taut)

# The C ABI's example: plain C against taut::c (the shared library taut_c).
add_executable(control_loop control_loop.c)
target_link_libraries(control_loop PRIVATE taut::c)

# The same kind of loop in C++ through taut::Solver, at 1 kHz with timing statistics.
add_executable(control_loop_cpp control_loop.cpp)
target_link_libraries(control_loop_cpp PRIVATE taut::taut)
