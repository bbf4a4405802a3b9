find_package(GTest REQUIRED)
find_package(Threads REQUIRED)

# The GoogleTest suite is two programs, so that every translation unit of one program sees the same
# macros (one definition of every inline function):
#   taut_tests          the library as users build it (NDEBUG);
#   taut_tests_checked  the no-heap and guard tests: Eigen's runtime malloc guard, assertions on,
#                       and a count of every operator new (heap_guard.hpp, heap_guard.cpp).
# Each test_*.cpp compiles the whole header-only library again, which is most of its build time, so
# the test files are built in unity batches (a few files per translation unit): about half the
# build time of one unit per file. -DTAUT_TESTS_UNITY_BUILD=OFF builds them one by one, for editing
# one test file.
option(TAUT_TESTS_UNITY_BUILD "Build the C++ test files in unity batches" ON)

set(TAUT_CHECKED_TESTS test_no_heap test_pulleys test_sanitizers test_smooth_no_heap test_workspace)

file(GLOB TAUT_TEST_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp")
if(NOT TARGET taut_c)  # test_c_api needs the C ABI's library
  list(REMOVE_ITEM TAUT_TEST_SOURCES "${CMAKE_CURRENT_SOURCE_DIR}/test_c_api.cpp")
endif()
set(checked_sources "${CMAKE_CURRENT_SOURCE_DIR}/heap_guard.cpp")
set(plain_sources "")
foreach(source IN LISTS TAUT_TEST_SOURCES)
  get_filename_component(name "${source}" NAME_WE)
  if(name IN_LIST TAUT_CHECKED_TESTS)
    list(APPEND checked_sources "${source}")
  else()
    list(APPEND plain_sources "${source}")
  endif()
endforeach()

add_executable(taut_tests ${plain_sources})
add_executable(taut_tests_checked ${checked_sources})
# 2 batches for the plain program, 1 for the checked one: three units, about even, on CI's 2 cores.
list(LENGTH plain_sources plain_count)
math(EXPR plain_batch "(${plain_count} + 1) / 2")
set_target_properties(taut_tests PROPERTIES UNITY_BUILD ${TAUT_TESTS_UNITY_BUILD}
                      UNITY_BUILD_BATCH_SIZE ${plain_batch})
set_target_properties(taut_tests_checked PROPERTIES UNITY_BUILD ${TAUT_TESTS_UNITY_BUILD}
                      UNITY_BUILD_BATCH_SIZE 0)
# heap_guard.cpp replaces the global operator new: a unit of its own, not pasted into a batch.
set_source_files_properties("${CMAKE_CURRENT_SOURCE_DIR}/heap_guard.cpp" PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)

target_compile_definitions(taut_tests_checked PRIVATE EIGEN_RUNTIME_NO_MALLOC)
target_compile_options(taut_tests_checked PRIVATE -UNDEBUG)

foreach(target taut_tests taut_tests_checked)
  target_link_libraries(${target} PRIVATE taut::taut GTest::gtest_main Threads::Threads)
  # The sanitizer build says so to test_sanitizers (which then checks that each sanitizer fires)
  # and to test_solver (whose stack bound is not checked under the sanitizers' larger frames).
  if(TAUT_SANITIZE)
    target_compile_definitions(${target} PRIVATE TAUT_SANITIZE_BUILD)
  endif()
  gtest_discover_tests(${target} DISCOVERY_TIMEOUT 60)
endforeach()
if(TARGET taut_c)
  target_link_libraries(taut_tests PRIVATE taut::c)
endif()
