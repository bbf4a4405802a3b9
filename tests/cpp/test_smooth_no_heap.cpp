// The smooth solve paths (min-norm, centroid, max-margin, the polygon, the trajectory loop with its
// warm starts) never touch the heap: Eigen's runtime guard and a count of every operator new
// (heap_guard.hpp; test_no_heap shows that both fire). Each path is shown to be reached: the
// statuses are asserted, and the warm-started QP of an r = 3 trajectory is shown to start from the
// previous sample's active set.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include "heap_guard.hpp"
#include "problems.hpp"
#include "taut/taut.hpp"

using namespace taut;
using namespace taut_test;

namespace {

// k samples along a trajectory: A_s = A + (s/k)·0.05·ΔA, w_s = A_s·T0 with T0 within the limits,
// so every sample is feasible; row-major as TrajectoryInput wants.
struct Samples {
    int k, n, m;
    std::vector<double> A, w;
};

Samples samples_around(const Problem& p, const Tensions& T0, int k, std::mt19937& rng) {
    std::normal_distribution<double> normal;
    const int n = p.n_dof(), m = p.n_cables();
    StructureMatrix dA(n, m);
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < m; ++j) dA(i, j) = normal(rng);
    Samples s{k, n, m, std::vector<double>(k * n * m), std::vector<double>(k * n)};
    for (int t = 0; t < k; ++t) {
        const StructureMatrix A = p.A + (0.05 * t / k) * dA;
        const Wrench w = A * T0;
        for (int i = 0; i < n; ++i) {
            for (int j = 0; j < m; ++j) s.A[(t * n + i) * m + j] = A(i, j);
            s.w[t * n + i] = w[i];
        }
    }
    return s;
}

Problem sample_problem(const Samples& s, const Problem& limits, int t) {
    Problem p = limits;
    for (int i = 0; i < s.n; ++i) {
        for (int j = 0; j < s.m; ++j) p.A(i, j) = s.A[(t * s.n + i) * s.m + j];
        p.w[i] = s.w[t * s.n + i];
    }
    return p;
}

}  // namespace

TEST(SmoothNoHeap, EverySmoothMethodOnEveryRedundancy) {
    // Feasible by construction (w = A·T0, T0 within the limits), with weights and a reference.
    std::mt19937 rng(1);
    std::vector<Problem> problems;
    for (int r = 0; r <= 4; ++r) problems.push_back(taut_test::random_problem(rng, 4, 4 + r));
    problems.push_back(taut_test::random_problem(rng, 6, 8));
    for (Problem& p : problems) {
        p.weights.setConstant(p.n_cables(), 2.0);
        p.t_ref.setConstant(p.n_cables(), 30.0);
    }
    const Method methods[] = {Method::MIN_NORM, Method::MAX_MARGIN, Method::CENTROID};
    Status seen[6][3];
    Result r;
    ouyang_shang::Reduced red;
    FeasiblePolygon poly;
    Status reduced = Status::NOT_RUN;
    const Problem& spatial = problems.back();
    const long allocated = without_heap([&] {
        for (std::size_t i = 0; i < problems.size(); ++i)
            for (int k = 0; k < 3; ++k) {
                solve(problems[i], methods[k], r);
                seen[i][k] = r.status;
            }
        reduced = ouyang_shang::reduce(spatial, red, spatial.preferred_free_cables);
        polygon::build(red, poly);
    });
    EXPECT_EQ(allocated, 0);
    for (std::size_t i = 0; i < problems.size(); ++i) {
        const int rr = problems[i].n_cables() - problems[i].n_dof();
        EXPECT_EQ(seen[i][0], Status::OPTIMAL) << "min-norm, r = " << rr;
        EXPECT_EQ(seen[i][1], Status::OPTIMAL) << "max-margin, r = " << rr;
        EXPECT_EQ(seen[i][2], rr == 2 ? Status::FEASIBLE : Status::INVALID_INPUT) << "centroid, r = " << rr;
    }
    EXPECT_EQ(reduced, Status::OPTIMAL);
    EXPECT_EQ(poly.kind, PolygonKind::POLYGON);
}

TEST(SmoothNoHeap, PlaneTrajectories) {
    // The paper's robot along a short path, rate-limited: the r = 2 methods on the polygon, the
    // free cables carried from sample to sample.
    const int k = 8, n = 6, m = 8;
    std::vector<double> A(k * n * m), w(k * n), T(k * m), margin(k);
    std::vector<int> status(k), free_cables(2 * k);
    std::vector<unsigned char> exceeded(k);
    for (int s = 0; s < k; ++s) {
        const Problem p = taut_test::paper_robot(0.45 + 0.01 * s, 0.5, 0.52, taut_test::table1_wrench());
        for (int i = 0; i < n; ++i) {
            for (int j = 0; j < m; ++j) A[(s * n + i) * m + j] = p.A(i, j);
            w[s * n + i] = p.w[i];
        }
    }
    const Problem limits = taut_test::paper_robot(0.5, 0.5, 0.5, taut_test::table1_wrench());
    TrajectoryInput in;
    in.k = k; in.n = n; in.m = m;
    in.A = A.data(); in.w = w.data();
    in.t_min = limits.t_min.data(); in.t_max = limits.t_max.data(); in.cost = limits.cost.data();
    in.max_rate = 5.0;
    const TrajectoryOutput out{status.data(), T.data(), free_cables.data(), margin.data(), exceeded.data()};
    for (Method method : {Method::MIN_NORM, Method::CENTROID, Method::FEASIBLE_CENTER}) {
        in.method = method;
        const long allocated = without_heap([&] { solve_trajectory(in, out); });
        EXPECT_EQ(allocated, 0) << method_name(method);
        const Status expected = method == Method::MIN_NORM ? Status::OPTIMAL : Status::FEASIBLE;
        for (int s = 0; s < k; ++s) {
            EXPECT_EQ(static_cast<Status>(status[s]), expected) << method_name(method) << " sample " << s;
            EXPECT_EQ(free_cables[2 * s], free_cables[0]) << method_name(method) << " sample " << s;
            EXPECT_EQ(free_cables[2 * s + 1], free_cables[1]) << method_name(method) << " sample " << s;
        }
        EXPECT_GE(free_cables[0], 0) << method_name(method);
        // Where the rate band held (rate_exceeded 0), no tension moved by more than max_rate.
        for (int s = 1; s < k; ++s)
            for (int j = 0; j < m; ++j)
                if (!exceeded[s]) EXPECT_LE(std::fabs(T[s * m + j] - T[(s - 1) * m + j]), in.max_rate * (1 + 1e-12)) << method_name(method) << " sample " << s;
    }
}

TEST(SmoothNoHeap, WarmStartedQpTrajectory) {
    // r = 3 (4 × 7), min-norm with the default weights and reference (T_ref = 0), w = A·T0 with T0
    // near t_min: the minimum-norm tensions want to be small, so the optimum holds a cable at a
    // bound and the active set carried from sample to sample is not empty.
    std::mt19937 rng(3);
    const Problem base = taut_test::random_problem(rng, 4, 7);
    Tensions T0(7);
    for (int j = 0; j < 7; ++j) T0[j] = base.t_min[j] + 0.1 * (base.t_max[j] - base.t_min[j]);
    const int k = 12;
    const Samples s = samples_around(base, T0, k, rng);
    std::vector<double> T(k * 7), margin(k);
    std::vector<int> status(k), free_cables(2 * k);
    std::vector<unsigned char> exceeded(k);
    TrajectoryInput in;
    in.k = k; in.n = 4; in.m = 7;
    in.A = s.A.data(); in.w = s.w.data();
    in.t_min = base.t_min.data(); in.t_max = base.t_max.data(); in.cost = base.cost.data();
    in.method = Method::MIN_NORM;
    const TrajectoryOutput out{status.data(), T.data(), free_cables.data(), margin.data(), exceeded.data()};
    const long allocated = without_heap([&] { solve_trajectory(in, out); });
    EXPECT_EQ(allocated, 0);
    for (int t = 0; t < k; ++t) EXPECT_EQ(static_cast<Status>(status[t]), Status::OPTIMAL) << "sample " << t;

    // The same samples through the Solver the trajectory runs on and through the QP
    // with and without the carried active set: each sample hands a non-empty active set to the next,
    // the warm-started QP starts from it (it needs fewer rounds than from scratch) and ends at the
    // same tensions as the trajectory.
    SolverOptions options;
    options.method = Method::MIN_NORM;
    Solver solver(4, 7, base.t_min.data(), base.t_max.data(), base.cost.data(), options);
    qp::ActiveSet carried;
    int fewer_rounds = 0;
    for (int t = 0; t < k; ++t) {
        const Problem p = sample_problem(s, base, t);
        Result r;
        ASSERT_EQ(solver.solve(p.A, p.w, r), Status::OPTIMAL) << "sample " << t;
        ASSERT_EQ(solver.active_set().m, 7) << "sample " << t;
        int active = 0;
        for (int j = 0; j < 7; ++j) active += solver.active_set().bound[j] != qp::FREE;
        EXPECT_GT(active, 0) << "sample " << t;
        for (int j = 0; j < 7; ++j) EXPECT_EQ(r.tensions[j], T[t * 7 + j]) << "sample " << t << " cable " << j;

        double d2[kMaxCables], ref[kMaxCables], T_warm[kMaxCables], T_cold[kMaxCables];
        qp::objective_of(p, d2, ref);
        const qp::MinNorm q{&p.A, &p.w, p.t_min.data(), p.t_max.data(), d2, ref};
        const Tolerance tolerance = tension_tolerance(p);
        const qp::Outcome cold = qp::min_norm(q, tolerance, T_cold);
        const qp::Outcome warmed = qp::min_norm(q, tolerance, T_warm, &carried);
        ASSERT_EQ(cold.status, Status::OPTIMAL) << "sample " << t;
        ASSERT_EQ(warmed.status, Status::OPTIMAL) << "sample " << t;
        EXPECT_GT(cold.iterations, 0) << "sample " << t;
        if (t > 0 && warmed.iterations < cold.iterations) ++fewer_rounds;
        for (int j = 0; j < 7; ++j) EXPECT_NEAR(T_warm[j], T_cold[j], 1e-9 * (1.0 + std::fabs(T_cold[j]))) << "sample " << t;
    }
    EXPECT_EQ(fewer_rounds, k - 1);
}
