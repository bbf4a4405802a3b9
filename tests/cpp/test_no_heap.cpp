// The solve path never touches the heap: every method runs once with Eigen's runtime malloc guard
// armed, and with every C++ allocation (operator new) counted (heap_guard.hpp; one test below
// proves that the guard does fire).
#include <gtest/gtest.h>

#include "heap_guard.hpp"
#include "problems.hpp"
#include "taut/taut.hpp"

#include <new>
#include <vector>

// The C ABI's own source, compiled here under the guard: its calls after taut_solver_create must
// not allocate either (the shared library taut_c is the same code without the guard).
#include "../../src/c/taut_c.cpp"

using namespace taut;
using namespace taut_test;

TEST(NoHeap, EveryMethodSolvesWithoutAllocating) {
    // Problems built beforehand; each method gets a size it handles and a non-trivial answer.
    const Problem r2 = paper_robot(0.45, 0.52, 0.55, table1_wrench());  // 6 × 8
    std::mt19937 rng(1);
    const Problem r1 = random_problem(rng, 6, 7);
    const Problem r4 = random_problem(rng, 6, 10, 0.0, true);
    const Problem r10 = random_problem(rng, 6, 16);
    Problem tight = r2;
    tight.t_max[0] = 20.0;  // pushes the closed form into clamping
    const Problem infeasible = square_point_mass(0.0, 1000.0);
    Result out;
    simplex::Basis basis;
    Status seen[16];
    int k = 0;
    bool warm_basis = false;
    Tensions clamped_tight;
    const long allocations = without_heap([&] {
        solve(r2, Method::OUYANG_SHANG, out); seen[k++] = out.status;
        solve(r2, Method::FEASIBLE_CENTER, out); seen[k++] = out.status;
        solve(r2, Method::SIMPLEX, out, &basis); seen[k++] = out.status;
        warm_basis = basis.fits(6, 8);
        solve(r2, Method::SIMPLEX, out, &basis); seen[k++] = out.status;  // warm
        solve(r4, Method::SIMPLEX, out); seen[k++] = out.status;
        solve(r10, Method::AUTO, out); seen[k++] = out.status;
        solve(r1, Method::INTERVAL, out); seen[k++] = out.status;
        solve(r1, Method::AUTO, out); seen[k++] = out.status;
        solve(r2, Method::CLOSED_FORM, out); seen[k++] = out.status;
        solve(tight, Method::CLOSED_FORM, out); seen[k++] = out.status;
        solve(tight, Method::IMPROVED_CLOSED_FORM, out); seen[k++] = out.status;
        clamped_tight = out.tensions;
        solve(r2, Method::AUTO, out); seen[k++] = out.status;
        solve(infeasible, Method::SIMPLEX, out); seen[k++] = out.status;
        solve(infeasible, Method::IMPROVED_CLOSED_FORM, out); seen[k++] = out.status;
    });
    EXPECT_EQ(allocations, 0);
    const Status expected[] = {Status::OPTIMAL, Status::FEASIBLE, Status::OPTIMAL, Status::OPTIMAL,
                               Status::OPTIMAL, Status::OPTIMAL, Status::OPTIMAL, Status::OPTIMAL,
                               Status::FEASIBLE, Status::METHOD_FAILED, Status::FEASIBLE, Status::OPTIMAL,
                               Status::INFEASIBLE, Status::METHOD_FAILED};
    ASSERT_EQ(k, 14);
    EXPECT_TRUE(warm_basis);  // the second simplex solve started from the first one's basis
    // The tight limit defeats the plain closed form (METHOD_FAILED above); the improved one gets
    // there by clamping: a cable ends exactly on a limit.
    int on_limit = 0;
    for (int j = 0; j < 8; ++j) on_limit += clamped_tight[j] == tight.t_min[j] || clamped_tight[j] == tight.t_max[j];
    EXPECT_GT(on_limit, 0);
    for (int i = 0; i < k; ++i) EXPECT_EQ(seen[i], expected[i]) << i;
}

TEST(NoHeap, BatchLoopWithoutAllocating) {
    const int n = 6, m = 8, count = 4;
    std::vector<double> A(count * n * m), w(n), T(count * m), objective(count), residual(count);
    std::vector<int> status(count);
    for (int s = 0; s < count; ++s) {
        const Problem p = paper_robot(0.45 + 0.03 * s, 0.5, 0.5, table1_wrench());
        for (int i = 0; i < n; ++i)
            for (int j = 0; j < m; ++j) A[(s * n + i) * m + j] = p.A(i, j);
    }
    for (int i = 0; i < n; ++i) w[i] = table1_wrench()[i];
    const Problem p0 = paper_robot(0.5, 0.5, 0.5, table1_wrench());
    const BatchOutput out{status.data(), T.data(), objective.data(), residual.data()};
    for (const bool warm : {true, false})
        for (Method method : {Method::AUTO, Method::SIMPLEX, Method::MIN_NORM, Method::CLOSED_FORM, Method::IMPROVED_CLOSED_FORM}) {
            const long allocations = without_heap([&] {
                solve_batch_range(0, count, n, m, A.data(), w.data(), 0, p0.t_min.data(), p0.t_max.data(),
                                  p0.cost.data(), method, out, Settings(), warm);
            });
            EXPECT_EQ(allocations, 0) << method_name(method) << (warm ? " warm" : " cold");
            const Status expected = method == Method::CLOSED_FORM || method == Method::IMPROVED_CLOSED_FORM
                                        ? Status::FEASIBLE : Status::OPTIMAL;
            for (int s = 0; s < count; ++s) EXPECT_EQ(static_cast<Status>(status[s]), expected) << method_name(method) << " " << s;
        }
}

TEST(NoHeap, SolverWithoutAllocatingAfterConstruction) {
    // Every method, the warm-started second call, and the three on_infeasible modes at an
    // infeasible pose; the Solvers are constructed before the guard is armed.
    std::mt19937 rng(4);
    const Problem r2 = paper_robot(0.45, 0.52, 0.55, table1_wrench());
    const Problem r2_next = paper_robot(0.46, 0.52, 0.55, table1_wrench());
    const Problem r4 = random_problem(rng, 6, 10);
    const Problem r1 = random_problem(rng, 6, 7);
    const Problem far = random_problem(rng, 6, 10, 1.0);  // infeasible
    const Problem r2_far = paper_robot(0.45, 0.52, 0.55, 200.0 * table1_wrench());  // infeasible, r = 2
    const Problem r2_far_next = paper_robot(0.46, 0.52, 0.55, 200.0 * table1_wrench());
    Problem r1_far = r1;
    r1_far.w *= 1000.0;
    struct Case {
        const Problem* first;
        const Problem* second;
        Method method;
        OnInfeasible mode;
        Status expected_first, expected_second;
    };
    const Case cases[] = {
        {&r2, &r2_next, Method::OUYANG_SHANG, OnInfeasible::FAIL, Status::OPTIMAL, Status::OPTIMAL},
        {&r2, &r2_next, Method::FEASIBLE_CENTER, OnInfeasible::FAIL, Status::FEASIBLE, Status::FEASIBLE},
        {&r2, &r2_next, Method::CENTROID, OnInfeasible::FAIL, Status::FEASIBLE, Status::FEASIBLE},
        {&r2, &r2_next, Method::MIN_NORM, OnInfeasible::FAIL, Status::OPTIMAL, Status::OPTIMAL},
        {&r2, &r2_next, Method::MAX_MARGIN, OnInfeasible::FAIL, Status::OPTIMAL, Status::OPTIMAL},
        {&r2, &r2_next, Method::CLOSED_FORM, OnInfeasible::FAIL, Status::FEASIBLE, Status::FEASIBLE},
        {&r2, &r2_next, Method::IMPROVED_CLOSED_FORM, OnInfeasible::FAIL, Status::FEASIBLE, Status::FEASIBLE},
        {&r1, &r1, Method::INTERVAL, OnInfeasible::FAIL, Status::OPTIMAL, Status::OPTIMAL},
        {&r4, &r4, Method::SIMPLEX, OnInfeasible::FAIL, Status::OPTIMAL, Status::OPTIMAL},
        {&r4, &r4, Method::MIN_NORM, OnInfeasible::FAIL, Status::OPTIMAL, Status::OPTIMAL},
        {&r4, &far, Method::SIMPLEX, OnInfeasible::FAIL, Status::OPTIMAL, Status::INFEASIBLE},
        {&far, &far, Method::SIMPLEX, OnInfeasible::RELAX, Status::RELAXED, Status::RELAXED},  // second: warm relax LP
        {&r4, &far, Method::MIN_NORM, OnInfeasible::RELAX, Status::OPTIMAL, Status::RELAXED},
        {&r4, &far, Method::MAX_MARGIN, OnInfeasible::RELAX, Status::OPTIMAL, Status::RELAXED},
        {&r4, &far, Method::SIMPLEX, OnInfeasible::HOLD, Status::OPTIMAL, Status::HELD},
        // Relaxed answers on every method that certifies INFEASIBLE (the closed forms cannot: METHOD_FAILED).
        {&r2, &r2_far, Method::AUTO, OnInfeasible::RELAX, Status::OPTIMAL, Status::RELAXED},
        {&r2, &r2_far, Method::OUYANG_SHANG, OnInfeasible::RELAX, Status::OPTIMAL, Status::RELAXED},
        {&r2, &r2_far, Method::FEASIBLE_CENTER, OnInfeasible::RELAX, Status::FEASIBLE, Status::RELAXED},
        {&r2, &r2_far, Method::CENTROID, OnInfeasible::RELAX, Status::FEASIBLE, Status::RELAXED},
        {&r2, &r2_far, Method::MIN_NORM, OnInfeasible::RELAX, Status::OPTIMAL, Status::RELAXED},
        {&r2, &r2_far, Method::MAX_MARGIN, OnInfeasible::RELAX, Status::OPTIMAL, Status::RELAXED},
        {&r2_far, &r2_far, Method::SIMPLEX, OnInfeasible::RELAX, Status::RELAXED, Status::RELAXED},
        {&r2, &r2_far, Method::IMPROVED_CLOSED_FORM, OnInfeasible::RELAX, Status::FEASIBLE, Status::METHOD_FAILED},
        {&r1, &r1_far, Method::INTERVAL, OnInfeasible::RELAX, Status::OPTIMAL, Status::RELAXED},
        {&r2, &r2_far, Method::OUYANG_SHANG, OnInfeasible::HOLD, Status::OPTIMAL, Status::HELD},
        // The second infeasible pose proved by the first's Farkas vector (Problem::certificate_hint).
        {&r2_far, &r2_far_next, Method::OUYANG_SHANG, OnInfeasible::FAIL, Status::INFEASIBLE, Status::INFEASIBLE},
        {&r2_far, &r2_far_next, Method::MIN_NORM, OnInfeasible::HOLD, Status::INFEASIBLE, Status::INFEASIBLE},
    };
    for (const Case& c : cases) {
        SolverOptions options;
        options.method = c.method;
        options.on_infeasible = c.mode;
        Solver solver(c.first->n_dof(), c.first->n_cables(), c.first->t_min.data(), c.first->t_max.data(),
                      c.first->cost.data(), options);
        Result out;
        Status first = Status::NOT_RUN, second = Status::NOT_RUN;
        Wrench first_certificate;
        const long allocations = without_heap([&] {
            first = solver.solve(c.first->A, c.first->w, out);
            first_certificate = out.certificate;
            second = solver.solve(c.second->A, c.second->w, out);
        });
        EXPECT_EQ(allocations, 0) << method_name(c.method);
        if (first == Status::INFEASIBLE && second == Status::INFEASIBLE)  // the second by the first's vector
            EXPECT_TRUE(first_certificate.size() > 0 && out.certificate == first_certificate) << method_name(c.method);
        EXPECT_EQ(first, c.expected_first) << method_name(c.method) << " mode " << static_cast<int>(c.mode);
        EXPECT_EQ(second, c.expected_second) << method_name(c.method) << " mode " << static_cast<int>(c.mode);
    }
}

TEST(NoHeap, WarmStartedOuyangShangAlongALineWithoutAllocating) {
    // Fig. 9's line through a Solver: every step after the first starts from the previous one's
    // warm start (ouyang_shang.hpp), which must be used and must not allocate.
    std::vector<Problem> line;
    for (int i = 0; i <= 125; ++i) line.push_back(paper_robot(0.40 + 0.002 * i, 0.40 + 0.002 * i, 0.40 + 0.002 * i, table1_wrench()));
    SolverOptions options;
    options.method = Method::OUYANG_SHANG;
    Solver solver(6, 8, line[0].t_min.data(), line[0].t_max.data(), line[0].cost.data(), options);
    Result out;
    int optimal = 0, warm = 0;
    const long allocations = without_heap([&] {
        for (const Problem& p : line) {
            const double reference = solver.problem().plane_warm_start.reference_pivot;
            optimal += solver.solve(p.A, p.w, out) == Status::OPTIMAL;
            warm += out.plane_warm_start.reference_pivot == reference;  // the warm elimination was kept
        }
    });
    EXPECT_EQ(allocations, 0);
    EXPECT_EQ(optimal, static_cast<int>(line.size()));
    EXPECT_GT(warm, static_cast<int>(line.size()) / 2);
}

TEST(NoHeap, RelaxedTrajectoryAndShortfallWithoutAllocating) {
    // The paper robot along x = y = z out of its workspace (the wrench grows past what it holds):
    // solve_trajectory with RELAX, and limit_shortfall at the last sample.
    constexpr int k = 40, n = 6, m = 8;
    static double A[k * n * m], w[k * n], tensions[k * m], margin[k], error[k * n];
    static int status[k], free_cables[2 * k];
    static unsigned char exceeded[k];
    Problem last;
    for (int s = 0; s < k; ++s) {
        last = paper_robot(0.45 + 0.002 * s, 0.45 + 0.002 * s, 0.45 + 0.002 * s, (1.0 + 3.0 * s) * table1_wrench());
        for (int i = 0; i < n; ++i) {
            for (int j = 0; j < m; ++j) A[s * n * m + i * m + j] = last.A(i, j);
            w[s * n + i] = last.w[i];
        }
    }
    TrajectoryInput in;
    in.k = k;
    in.n = n;
    in.m = m;
    in.A = A;
    in.w = w;
    in.t_min = last.t_min.data();
    in.t_max = last.t_max.data();
    in.cost = last.cost.data();
    in.on_infeasible = OnInfeasible::RELAX;
    const TrajectoryOutput out{status, tensions, free_cables, margin, exceeded, error};
    Result scratch;
    double shortfall = NAN;
    const long allocations = without_heap([&] {
        solve_trajectory(in, out);
        shortfall = limit_shortfall(last, scratch);
    });
    EXPECT_EQ(allocations, 0);
    int relaxed = 0;
    for (int s = 0; s < k; ++s) {
        EXPECT_TRUE(status[s] == static_cast<int>(Status::OPTIMAL) || status[s] == static_cast<int>(Status::RELAXED)) << s;
        relaxed += status[s] == static_cast<int>(Status::RELAXED);
    }
    EXPECT_GT(relaxed, 0);
    EXPECT_EQ(status[0], static_cast<int>(Status::OPTIMAL));
    EXPECT_EQ(status[k - 1], static_cast<int>(Status::RELAXED));
    EXPECT_GT(shortfall, 0.0);
}

TEST(NoHeap, CApiWithoutAllocatingAfterCreate) {
    const Problem inside = paper_robot(0.45, 0.52, 0.55, table1_wrench());
    const Problem outside = paper_robot(0.45, 0.52, 0.55, 200.0 * table1_wrench());
    const Geometry g = paper_geometry();
    double anchors[24], attachments[24];
    for (int j = 0; j < 8; ++j)
        for (int i = 0; i < 3; ++i) {
            anchors[3 * j + i] = g.anchors(i, j);
            attachments[3 * j + i] = g.attachments(i, j);
        }
    double A_in[48], A_out[48], R[9], T[8], error[6];
    for (int i = 0; i < 6; ++i)
        for (int j = 0; j < 8; ++j) A_in[i * 8 + j] = inside.A(i, j), A_out[i * 8 + j] = outside.A(i, j);
    const double deg = 3.14159265358979323846 / 180.0;
    taut_rotation_zyx(2 * deg, 3 * deg, 1 * deg, R);
    const double position[3] = {0.45, 0.52, 0.55};
    taut_options relax, hold;
    taut_default_options(&relax);
    taut_default_options(&hold);
    relax.on_infeasible = TAUT_ON_INFEASIBLE_RELAX;
    hold.on_infeasible = TAUT_ON_INFEASIBLE_HOLD;
    taut_solver* plain = taut_solver_create(6, 8, inside.t_min.data(), inside.t_max.data(), nullptr, &relax);
    taut_solver* posed = taut_solver_create_geometry(TAUT_SPATIAL, 8, anchors, attachments, inside.t_min.data(),
                                                     inside.t_max.data(), nullptr, &hold);
    ASSERT_NE(plain, nullptr);
    ASSERT_NE(posed, nullptr);
    int status[6];
    taut_info info;
    const long allocations = without_heap([&] {
        status[0] = taut_solve(plain, A_in, inside.w.data(), T, error);
        status[1] = taut_solve(plain, A_out, outside.w.data(), T, error);
        taut_solver_info(plain, &info);
        taut_solver_reset(plain);
        status[2] = taut_solve(plain, A_out, outside.w.data(), T, nullptr);
        status[3] = taut_solve_pose(posed, position, R, inside.w.data(), T, error);
        status[4] = taut_solve_pose(posed, position, R, outside.w.data(), T, error);
        status[5] = taut_solve(plain, nullptr, inside.w.data(), T, error);
    });
    EXPECT_EQ(allocations, 0);
    const int expected[6] = {TAUT_OPTIMAL, TAUT_RELAXED, TAUT_RELAXED, TAUT_OPTIMAL, TAUT_HELD, TAUT_INVALID_INPUT};
    for (int k = 0; k < 6; ++k) EXPECT_EQ(status[k], expected[k]) << k;
    EXPECT_EQ(info.status, TAUT_RELAXED);
    taut_solver_destroy(plain);
    taut_solver_destroy(posed);
}

TEST(NoHeap, WorkspacePosesWithoutAllocating) {
    // evaluate_pose() (workspace.hpp) along x = y = z, into the paper robot's workspace for a large
    // moment and out of it, with the margin and the closure ratio: the warm starts, the certificate hint of the
    // infeasible poses and the margin LPs, all on the scratch prepared before the guard is armed.
    WorkspaceQuery query;
    query.geometry = paper_geometry();
    query.t_min.setConstant(8, 1.0);
    query.t_max.setConstant(8, 540.0);
    const Eigen::Matrix3d R = rotation_zyx(0.035, 0.052, 0.017);
    double rotation[9];
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) rotation[3 * i + j] = R(i, j);
    const double w[6] = {5.0, 5.5, 5.0, 20.0, 16.0, 20.0};  // Table 1's first forces, 40 times its moments
    query.rotations = rotation;
    query.n_wrenches = 1;
    query.wrenches = w;
    query.margin = true;
    query.closure = true;
    WorkspaceScratch scratch;
    prepare_scratch(query, scratch);
    int feasible = 0, infeasible = 0;
    const long allocations = without_heap([&] {
        for (int i = 0; i <= 60; ++i) {
            const double x = 0.16 + 0.0113 * i;
            const PoseVerdict v = evaluate_pose(query, Eigen::Vector3d(x, x, x), scratch);
            feasible += v.feasible();
            infeasible += v.status == Status::INFEASIBLE;
        }
    });
    EXPECT_EQ(allocations, 0);
    EXPECT_GT(feasible, 10);
    EXPECT_GT(infeasible, 20);
}

TEST(NoHeap, ForwardKinematicsAndInterferenceWithoutAllocating) {
    Geometry g = paper_geometry();
    Geometry pulleys = g;
    pulleys.has_pulleys = true;
    for (int i = 0; i < 8; ++i)
        pulleys.pulleys[i] = Pulley{(Eigen::Vector3d::Constant(0.5) - g.anchors.col(i)).normalized(),
                                    (Eigen::Vector3d::Constant(0.5) - g.anchors.col(i)).normalized().unitOrthogonal(), 0.03};
    const Eigen::Vector3d p(0.45, 0.52, 0.55), p0(0.48, 0.5, 0.52);
    const Eigen::Matrix3d R = rotation_zyx(0.05, -0.03, 0.02);
    CableLengths measured, measured_pulleys;
    ASSERT_EQ(cable_lengths(g, p, R, measured), -1);
    ASSERT_EQ(cable_lengths(pulleys, p, R, measured_pulleys), -1);
    PlatformShape box;
    for (int axis = 0; axis < 3; ++axis)
        for (int sign : {-1, 1}) {
            box.normals[box.n_faces] = sign * Eigen::Vector3d::Unit(axis);
            box.offsets[box.n_faces++] = g.attachments.col(7)[axis];
        }
    InterferenceQuery q;
    q.geometry = pulleys;
    q.diameter = 0.01;
    q.shape = &box;
    skip_shared_ends(q);
    ForwardKinematicsResult out, out_pulleys;
    InterferenceReport report;
    const long allocations = without_heap([&] {
        forward_kinematics(g, measured, p0, Eigen::Matrix3d::Identity(), out);
        forward_kinematics(pulleys, measured_pulleys, p0, Eigen::Matrix3d::Identity(), out_pulleys);
        interference(q, p, R, report);
    });
    EXPECT_EQ(allocations, 0);
    EXPECT_EQ(out.status, ForwardKinematicsStatus::CONVERGED);
    EXPECT_EQ(out_pulleys.status, ForwardKinematicsStatus::CONVERGED);
    EXPECT_EQ(report.kind, InterferenceKind::NONE);
    EXPECT_GT(report.clearance, 0.01);
}

TEST(NoHeap, TheCounterSeesAnAllocation) {
    const long allocations = without_heap([] {
        void* p = ::operator new(64);  // a call, not a new-expression: the compiler may not elide it
        ::operator delete(p);
    });
    EXPECT_EQ(allocations, 1);
}

TEST(NoHeapDeathTest, EigensGuardFires) {
    EXPECT_DEATH(
        {
            Eigen::internal::set_is_malloc_allowed(false);
            Eigen::MatrixXd dynamic(20, 20);
            dynamic.setZero();
        },
        "heap allocation is forbidden");
}
