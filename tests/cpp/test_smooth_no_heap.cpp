// The new solve paths (min-norm, centroid, max-margin, the polygon, the trajectory loop) never
// touch the heap: Eigen's runtime guard (an eigen_assert, hence NDEBUG undone here) and a count of
// every operator new.
#undef NDEBUG
#define EIGEN_RUNTIME_NO_MALLOC
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>
#include <random>
#include <vector>

#include "problems.hpp"
#include "taut/taut.hpp"

namespace {
std::atomic<long> allocations{0};
}

// GCC cannot tell that these replace the global pair, and warns about free() after new.
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
void* operator new(std::size_t size) {
    ++allocations;
    if (void* p = std::malloc(size ? size : 1)) return p;
    throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

using namespace taut;

TEST(SmoothNoHeap, TheCounterCounts) {
    const long before = allocations;
    std::vector<int> v(3);
    EXPECT_GT(allocations - before, 0);
}

TEST(SmoothNoHeap, SolvesAndTrajectories) {
    std::mt19937 rng(1);
    std::vector<Problem> problems;
    for (int r = 0; r <= 4; ++r) problems.push_back(taut_test::random_problem(rng, 4, 4 + r));
    problems.push_back(taut_test::random_problem(rng, 6, 8));
    for (Problem& p : problems) {
        p.weights.setConstant(p.n_cables(), 2.0);
        p.t_ref.setConstant(p.n_cables(), 30.0);
    }
    std::vector<double> A(8 * 6 * 8), w(8 * 6), T(8 * 8), margin(8);
    std::vector<int> status(8), free_cables(16);
    std::vector<unsigned char> exceeded(8);
    const Problem& paper = problems.back();
    for (int s = 0; s < 8; ++s) {
        for (int i = 0; i < 6; ++i)
            for (int j = 0; j < 8; ++j) A[s * 48 + i * 8 + j] = paper.A(i, j) * (1.0 + 0.001 * s);
        for (int i = 0; i < 6; ++i) w[s * 6 + i] = paper.w[i];
    }
    TrajectoryInput in;
    in.k = 8; in.n = 6; in.m = 8;
    in.A = A.data(); in.w = w.data();
    in.t_min = paper.t_min.data(); in.t_max = paper.t_max.data(); in.cost = paper.cost.data();
    in.max_rate = 5.0;
    const TrajectoryOutput out{status.data(), T.data(), free_cables.data(), margin.data(), exceeded.data()};

    Result r;
    const long before = allocations;
    Eigen::internal::set_is_malloc_allowed(false);
    for (const Problem& p : problems)
        for (Method method : {Method::MIN_NORM, Method::MAX_MARGIN, Method::CENTROID}) solve(p, method, r);
    ouyang_shang::Reduced red;
    FeasiblePolygon poly;
    ouyang_shang::reduce(paper, red, paper.preferred_free_cables);
    polygon::build(red, poly);
    for (Method method : {Method::MIN_NORM, Method::CENTROID, Method::FEASIBLE_CENTER}) {
        in.method = method;
        solve_trajectory(in, out);
    }
    in.n = 4; in.m = 7; in.method = Method::MIN_NORM;  // r = 3: the warm-started QP
    solve_trajectory(in, out);
    Eigen::internal::set_is_malloc_allowed(true);
    EXPECT_EQ(allocations - before, 0);
    EXPECT_EQ(poly.kind, PolygonKind::POLYGON);
}
