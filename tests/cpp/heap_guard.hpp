// The heap guard of the no-heap tests, shared by every test of the checked test program
// (tests/cpp/CMakeLists.txt builds it with EIGEN_RUNTIME_NO_MALLOC and without NDEBUG): Eigen's
// runtime malloc guard, an eigen_assert, and a count of every C++ allocation (heap_guard.cpp
// replaces the global operator new and delete).
#pragma once

#ifndef EIGEN_RUNTIME_NO_MALLOC
#error "the checked tests must be compiled with EIGEN_RUNTIME_NO_MALLOC (tests/cpp/CMakeLists.txt)"
#endif
#ifdef NDEBUG
#error "the checked tests must be compiled without NDEBUG, or Eigen's guard checks nothing"
#endif

#include <Eigen/Core>

#include <atomic>

namespace taut_test {

// Every operator new of the program so far.
extern std::atomic<long> heap_allocations;

// Runs f with Eigen's guard armed; returns the number of operator-new calls it made.
template <typename F>
long without_heap(F&& f) {
    const long before = heap_allocations.load();
    Eigen::internal::set_is_malloc_allowed(false);
    f();
    Eigen::internal::set_is_malloc_allowed(true);
    return heap_allocations.load() - before;
}

}  // namespace taut_test
