// taut::Solver (solver.hpp): the same answers as solve(), the on_infeasible modes, the relax LP
// against a brute-force enumeration of its own basic solutions, and the stack one solve needs.
#include <gtest/gtest.h>

#include "problems.hpp"
#include "taut/taut.hpp"

#include <pthread.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <memory>
#include <random>
#include <utility>
#include <vector>

using namespace taut;
using namespace taut_test;

namespace {

SolverOptions options_for(Method method, OnInfeasible mode = OnInfeasible::FAIL) {
    SolverOptions o;
    o.method = method;
    o.on_infeasible = mode;
    return o;
}

std::unique_ptr<Solver> solver_for(const Problem& p, const SolverOptions& o) {
    return std::make_unique<Solver>(p.n_dof(), p.n_cables(), p.t_min.data(), p.t_max.data(), p.cost.data(), o);
}

// The relax LP written out as a cable Problem, for the brute-force enumeration of problems.hpp:
// columns T, e⁺, e⁻; stage 1 costs s on the errors; stage 2 adds the row Σ s(e⁺ + e⁻) = e* and costs c.
Problem relax_lp(const Problem& p, const Wrench& s, int stage, double e_star) {
    const int n = p.n_dof(), m = p.n_cables(), cols = m + 2 * n;
    double big = p.w.cwiseAbs().maxCoeff();
    for (int j = 0; j < m; ++j) big += p.A.col(j).cwiseAbs().maxCoeff() * std::fmax(std::fabs(p.t_min[j]), std::fabs(p.t_max[j]));
    Problem q;
    q.A.setZero(stage == 1 ? n : n + 1, cols);
    q.A.topLeftCorner(n, m) = p.A;
    q.w.resize(q.A.rows());
    q.w.head(n) = p.w;
    q.t_min.resize(cols);
    q.t_max.resize(cols);
    q.cost.resize(cols);
    for (int j = 0; j < m; ++j) {
        q.t_min[j] = p.t_min[j];
        q.t_max[j] = p.t_max[j];
        q.cost[j] = stage == 1 ? 0.0 : p.cost[j];
    }
    for (int i = 0; i < n; ++i) {
        q.A(i, m + i) = -1.0;
        q.A(i, m + n + i) = 1.0;
        for (int k : {m + i, m + n + i}) {
            q.t_min[k] = 0.0;
            q.t_max[k] = 2.0 * big + 1.0;
            q.cost[k] = stage == 1 ? s[i] : 0.0;
            if (stage == 2) q.A(n, k) = s[i];
        }
    }
    if (stage == 2) q.w[n] = e_star;
    return q;
}

double weighted_l1(const Wrench& e, const Wrench& s) { return (e.cwiseAbs().array() * s.array()).sum(); }

}  // namespace

TEST(Solver, SameAnswersAsSolveOnFeasiblePoses) {
    std::mt19937 rng(11);
    for (Method method : {Method::AUTO, Method::OUYANG_SHANG, Method::FEASIBLE_CENTER, Method::SIMPLEX,
                          Method::MIN_NORM, Method::CENTROID, Method::MAX_MARGIN, Method::CLOSED_FORM}) {
        for (int trial = 0; trial < 20; ++trial) {
            const Problem p = random_problem(rng, 6, 8);
            for (OnInfeasible mode : {OnInfeasible::FAIL, OnInfeasible::RELAX, OnInfeasible::HOLD}) {
                const auto solver = solver_for(p, options_for(method, mode));
                Result expected, got;
                solve_untimed(p, method, expected);
                EXPECT_EQ(solver->solve(p.A, p.w, got), expected.status) << method_name(method) << " " << trial;
                ASSERT_EQ(got.tensions.size(), expected.tensions.size());
                for (int j = 0; j < p.n_cables(); ++j)
                    if (succeeded(expected.status)) EXPECT_EQ(got.tensions[j], expected.tensions[j]) << method_name(method);
                EXPECT_EQ(got.wrench_error.size(), 0);
            }
        }
    }
}

TEST(Solver, FailIsTodaysInfeasible) {
    const Problem p = square_point_mass(0.0, 1000.0);
    const auto solver = solver_for(p, options_for(Method::AUTO));
    Result r;
    EXPECT_EQ(solver->solve(p.A, p.w, r), Status::INFEASIBLE);
    EXPECT_TRUE(std::isnan(r.tensions[0]));
    // Its Farkas vector becomes the next pose's hint (types.hpp), which reset() forgets with the rest.
    ASSERT_EQ(r.certificate.size(), p.n_dof());
    ASSERT_EQ(solver->problem().certificate_hint.size(), r.certificate.size());
    EXPECT_TRUE(solver->problem().certificate_hint == r.certificate);
    solver->reset();
    EXPECT_EQ(solver->problem().certificate_hint.size(), 0);
}

TEST(Solver, RelaxOnAHandMadeLine) {
    // n = 1, m = 2: A = [1, −1], limits [0, 10], w = 25: the best is T = (10, 0), error −15.
    Problem p;
    p.A.resize(1, 2);
    p.A << 1.0, -1.0;
    p.w.setConstant(1, 25.0);
    p.t_min.setConstant(2, 0.0);
    p.t_max.setConstant(2, 10.0);
    p.cost.setOnes(2);
    const auto solver = solver_for(p, options_for(Method::SIMPLEX, OnInfeasible::RELAX));
    Result r;
    ASSERT_EQ(solver->solve(p.A, p.w, r), Status::RELAXED);
    EXPECT_EQ(r.tensions[0], 10.0);
    EXPECT_EQ(r.tensions[1], 0.0);
    ASSERT_EQ(r.wrench_error.size(), 1);
    EXPECT_EQ(r.wrench_error[0], -15.0);
    EXPECT_EQ(r.residual, 15.0);
    EXPECT_TRUE(std::isfinite(r.info.certificate_gap));  // the normal solve's certificate stays
}

TEST(Solver, WrenchWeightsChooseWhatGivesWay) {
    // A = [[1, 0, 1], [0, 1, 1]], limits [0, 1], w = (3, 0). T = (1, 0, t₃) errs by (t₃ − 2, t₃):
    // weights (10, 1) give 20 − 9 t₃ (t₃ = 1), weights (1, 10) give 2 + 9 t₃ (t₃ = 0).
    Problem p;
    p.A.resize(2, 3);
    p.A << 1, 0, 1, 0, 1, 1;
    p.w.resize(2);
    p.w << 3.0, 0.0;
    p.t_min.setZero(3);
    p.t_max.setOnes(3);
    p.cost.setOnes(3);
    for (double first : {10.0, 1.0}) {
        SolverOptions o = options_for(Method::SIMPLEX, OnInfeasible::RELAX);
        o.wrench_weights.resize(2);
        o.wrench_weights << first, 11.0 - first;
        const auto solver = solver_for(p, o);
        Result r;
        ASSERT_EQ(solver->solve(p.A, p.w, r), Status::RELAXED);
        EXPECT_EQ(r.tensions[0], 1.0);
        EXPECT_EQ(r.tensions[1], 0.0);
        EXPECT_EQ(r.tensions[2], first == 10.0 ? 1.0 : 0.0);
    }
}

TEST(Solver, RelaxedEqualsTheEnumeratedLexicographicOptimum) {
    // Random infeasible problems small enough for the brute force (m + 2n ≤ 16 columns), with
    // random positive weights, on every method (stage 2 minimises cᵀT for all of them).
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> uniform(0.2, 3.0);
    int relaxed = 0;
    const Method methods[] = {Method::AUTO, Method::SIMPLEX, Method::MIN_NORM, Method::MAX_MARGIN, Method::CLOSED_FORM};
    for (int trial = 0; trial < 150; ++trial) {
        const int n = 2 + (trial / 2) % 2, m = n + 2 + trial % 3;
        // Every other problem decouples: row 0 on cables 0 and 1 only, pushed far out of reach, the
        // other rows on the other cables, balanced by tensions inside the limits. Stage 1 then leaves
        // those cables a whole feasible set, and stage 2 must pick its cost optimum (a generic
        // problem's stage-1 optimum is a single point, where stage 2 decides nothing).
        Problem p = random_problem(rng, n, m, trial % 2 ? 0.0 : 0.05 + 0.5 * uniform(rng));
        if (trial % 2) {
            for (int j = 2; j < m; ++j) p.A(0, j) = 0.0;
            for (int i = 1; i < n; ++i) p.A(i, 0) = p.A(i, 1) = 0.0;
            Tensions inside(m);
            for (int j = 0; j < m; ++j) inside[j] = p.t_min[j] + (p.t_max[j] - p.t_min[j]) * uniform(rng) / 3.0;
            p.w = p.A * inside;
            p.w[0] = (uniform(rng) < 0.5 ? -1.0 : 1.0) * 2.0 * (std::fabs(p.A(0, 0)) + std::fabs(p.A(0, 1))) * p.t_max.maxCoeff();
        }
        SolverOptions o = options_for(methods[trial % 5], OnInfeasible::RELAX);
        o.wrench_weights.resize(n);
        for (int i = 0; i < n; ++i) o.wrench_weights[i] = uniform(rng);
        const auto solver = solver_for(p, o);
        Result normal, r;
        solve_untimed(p, o.method, normal);
        const Status s = solver->solve(p.A, p.w, r);
        if (normal.status != Status::INFEASIBLE) {
            EXPECT_EQ(s, normal.status);
            continue;
        }
        ASSERT_EQ(s, Status::RELAXED) << trial;
        ++relaxed;
        for (int j = 0; j < m; ++j) EXPECT_TRUE(r.tensions[j] >= p.t_min[j] && r.tensions[j] <= p.t_max[j]) << trial;
        const Wrench error = p.A * r.tensions - p.w;
        const double size = 1.0 + p.w.cwiseAbs().maxCoeff() + (p.A.cwiseAbs() * r.tensions.cwiseAbs()).maxCoeff();
        EXPECT_LE((error - r.wrench_error).cwiseAbs().maxCoeff(), kResidualTolerance * size) << trial;
        const Reference first = enumerate_basic_solutions(relax_lp(p, o.wrench_weights, 1, 0.0));
        ASSERT_TRUE(first.feasible);
        EXPECT_TRUE(same_objective(weighted_l1(r.wrench_error, o.wrench_weights), first.objective))
            << trial << ": " << weighted_l1(r.wrench_error, o.wrench_weights) << " vs " << first.objective;
        const Reference second = enumerate_basic_solutions(relax_lp(p, o.wrench_weights, 2, first.objective));
        ASSERT_TRUE(second.feasible) << trial;
        EXPECT_TRUE(same_objective(r.objective, second.objective)) << trial << ": " << r.objective << " vs " << second.objective;
    }
    EXPECT_GT(relaxed, 100);
}

TEST(Solver, HoldGivesTheLastValidTensions) {
    const Problem good = square_point_mass(1.0, 2.0), bad = square_point_mass(0.0, 1000.0);
    const auto solver = solver_for(good, options_for(Method::AUTO, OnInfeasible::HOLD));
    Result r;
    EXPECT_EQ(solver->solve(bad.A, bad.w, r), Status::INFEASIBLE);  // nothing to hold yet
    ASSERT_EQ(solver->solve(good.A, good.w, r), Status::OPTIMAL);
    const Tensions valid = r.tensions;
    ASSERT_EQ(solver->solve(bad.A, bad.w, r), Status::HELD);
    for (int j = 0; j < 4; ++j) EXPECT_EQ(r.tensions[j], valid[j]);
    const Wrench error = bad.A * valid - bad.w;
    ASSERT_EQ(r.wrench_error.size(), 2);
    for (int i = 0; i < 2; ++i) EXPECT_NEAR(r.wrench_error[i], error[i], 1e-12 * 1000.0);
}

// Limits that change between solves (a trajectory's per-sample limits): the held command is moved
// onto the limits it is sent under, and its wrench error and margin are of what is sent.
TEST(Solver, HeldTensionsStayWithinTheCurrentLimits) {
    const Problem good = square_point_mass(1.0, 2.0), bad = square_point_mass(0.0, 1000.0);
    const auto solver = solver_for(good, options_for(Method::AUTO, OnInfeasible::HOLD));
    Result r;
    ASSERT_EQ(solver->solve(good.A, good.w, r), Status::OPTIMAL);
    const Tensions valid = r.tensions;
    const double lo = valid.minCoeff(), hi = valid.maxCoeff();
    ASSERT_LT(lo, hi);  // so that the new limits below cut some tensions and keep others
    const double cut_lo = lo + 0.25 * (hi - lo), cut_hi = hi - 0.25 * (hi - lo);
    solver->problem().t_min.setConstant(cut_lo);
    solver->problem().t_max.setConstant(cut_hi);
    ASSERT_EQ(solver->solve(bad.A, bad.w, r), Status::HELD);
    int moved = 0;
    for (int j = 0; j < 4; ++j) {
        EXPECT_GE(r.tensions[j], cut_lo);
        EXPECT_LE(r.tensions[j], cut_hi);
        const double expected = std::min(std::max(valid[j], cut_lo), cut_hi);
        EXPECT_EQ(r.tensions[j], expected);
        moved += r.tensions[j] != valid[j];
    }
    EXPECT_GT(moved, 0);
    EXPECT_GE(r.margin, 0.0);
    const Wrench error = bad.A * r.tensions - bad.w;
    for (int i = 0; i < 2; ++i) EXPECT_NEAR(r.wrench_error[i], error[i], 1e-12 * 1000.0);
}

// Settings outside settings_valid() are bad input on every path: the Solver, solve(), a batch.
TEST(Solver, SettingsOutsideTheirRangeAreInvalidInput) {
    const Problem p = square_point_mass(1.0, 2.0);
    Result r;
    ASSERT_EQ(solve(p, Method::SIMPLEX).status, Status::OPTIMAL);
    for (int which = 0; which < 4; ++which)
        for (const double bad : {-1.0, 0.0, 0.5, -double(INFINITY), double(NAN)}) {
            Settings s;
            if (which == 0) s.feasibility_tolerance = bad;
            if (which == 1) s.residual_tolerance = bad;
            if (which == 2) s.rank_tolerance = bad;
            if (which == 3) s.iteration_limit = bad < 0.0 ? -1 : 0;
            EXPECT_FALSE(settings_valid(s));
            for (Method method : {Method::AUTO, Method::SIMPLEX, Method::MIN_NORM, Method::MAX_MARGIN}) {
                EXPECT_EQ(solve(p, method, s).status, Status::INVALID_INPUT) << which << " " << bad;
                SolverOptions o = options_for(method, OnInfeasible::RELAX);
                o.settings = s;
                const auto solver = solver_for(p, o);
                EXPECT_EQ(solver->solve(p.A, p.w, r), Status::INVALID_INPUT);
                for (const bool warm : {false, true}) {
                    double T[4], objective, residual;
                    int status = 0;
                    solve_batch(1, 2, 4, p.A.data(), p.w.data(), 0, p.t_min.data(), p.t_max.data(), p.cost.data(),
                                method, 1, BatchOutput{&status, T, &objective, &residual}, s, warm);
                    EXPECT_EQ(status, static_cast<int>(Status::INVALID_INPUT)) << warm;
                }
            }
        }
    Settings limit;
    limit.iteration_limit = 10000001;
    EXPECT_FALSE(settings_valid(limit));
    limit.iteration_limit = 10000000;
    EXPECT_TRUE(settings_valid(limit));
}

TEST(Solver, InvalidInputIsAStatus) {
    const Problem p = square_point_mass(1.0, 2.0);
    SolverOptions o = options_for(Method::AUTO, OnInfeasible::RELAX);
    o.wrench_weights.resize(2);
    o.wrench_weights << 1.0, 0.0;  // weights must be > 0
    Result r;
    EXPECT_EQ(solver_for(p, o)->solve(p.A, p.w, r), Status::INVALID_INPUT);
    const auto solver = solver_for(p, options_for(Method::AUTO));
    const StructureMatrix wrong = StructureMatrix::Zero(2, 3);
    EXPECT_EQ(solver->solve(wrong, p.w, r), Status::INVALID_INPUT);
    EXPECT_EQ(solver->solve(Eigen::Vector3d(0, 0, 0), Eigen::Matrix3d::Identity(), p.w, r), Status::INVALID_INPUT);  // no geometry
}

// The Solver checks the limits, cost, weights, t_ref and preferred free cables again only when they
// change: every change made through problem() between solves is still seen, and each solve agrees
// with check_problem() and solve() on the problem as it then stands.
TEST(Solver, SeesEveryChangeOfTheSharedDataBetweenSolves) {
    std::mt19937 rng(23);
    for (Method method : {Method::OUYANG_SHANG, Method::MIN_NORM, Method::SIMPLEX}) {
        const Problem p = random_problem(rng, 6, 8);
        const auto solver = solver_for(p, options_for(method));
        Result got, expected;
        for (int change = 0; change < 14; ++change) {
            Problem& q = solver->problem();
            switch (change % 7) {
                case 0: q.t_min[2] = NAN; break;
                case 1: q.t_min[2] = p.t_min[2]; q.t_max[5] = q.t_min[5] - 1.0; break;  // t_min > t_max
                case 2: q.t_max[5] = p.t_max[5]; q.cost[0] = INFINITY; break;
                case 3: q.cost[0] = p.cost[0]; q.weights = Tensions::Constant(8, 1.0); q.weights[3] = -1.0; break;
                case 4: q.weights.resize(0); q.t_ref = Tensions::Constant(8, NAN); break;
                case 5: q.t_ref.resize(0); q.preferred_free_cables[0] = q.preferred_free_cables[1] = 4; break;
                case 6: q.preferred_free_cables[0] = q.preferred_free_cables[1] = -1; break;  // valid again
            }
            // The second solve meets the same data unchanged, except that a failure forgets the
            // preferred free cables (commit()) and a success sets them.
            for (int again = 0; again < 2; ++again) {
                Problem now = q;
                now.A = p.A;
                now.w = p.w;
                const bool valid = check_problem(now).error == InputError::NONE;
                if (again == 0) EXPECT_EQ(valid, change % 7 == 6) << change;
                const Status s = solver->solve(p.A, p.w, got);
                EXPECT_EQ(s == Status::INVALID_INPUT, !valid) << method_name(method) << " change " << change;
                if (!valid) continue;
                solve_untimed(now, method, expected);
                EXPECT_EQ(s, expected.status) << method_name(method) << " change " << change;
            }
        }
    }
}

TEST(Solver, PoseOverloadBuildsTheStructureMatrix) {
    const Geometry g = paper_geometry();
    const Problem p = paper_robot(0.45, 0.52, 0.55, table1_wrench());
    const double deg = 3.14159265358979323846 / 180.0;
    Solver solver(g, p.t_min.data(), p.t_max.data(), p.cost.data());
    Result expected, got;
    solve_untimed(p, Method::AUTO, expected);
    ASSERT_EQ(solver.solve(Eigen::Vector3d(0.45, 0.52, 0.55), rotation_zyx(2 * deg, 3 * deg, 1 * deg), p.w, got), Status::OPTIMAL);
    for (int j = 0; j < 8; ++j) EXPECT_EQ(got.tensions[j], expected.tensions[j]);
}

// A pose the Solver refuses itself (a cable of zero length) forgets the warm starts, as every answer
// that does not balance the wrench does: the next pose is solved as by a fresh Solver, bit for bit.
TEST(Solver, ItsOwnInvalidInputForgetsTheWarmStarts) {
    const Geometry g = paper_geometry();
    const Problem p = paper_robot(0.45, 0.52, 0.55, table1_wrench());
    const Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
    Solver warm(g, p.t_min.data(), p.t_max.data(), p.cost.data()), fresh(g, p.t_min.data(), p.t_max.data(), p.cost.data());
    Result r, expected;
    for (int k = 0; k < 20; ++k)
        ASSERT_EQ(warm.solve(Eigen::Vector3d(0.45 + 0.002 * k, 0.5, 0.5), R, p.w, r), Status::OPTIMAL);
    ASSERT_TRUE(warm.problem().plane_warm_start.has_vertex());
    const Eigen::Vector3d on_anchor = g.anchors.col(0) - g.attachments.col(0);  // R = I: cable 0 has no length
    ASSERT_EQ(warm.solve(on_anchor, R, p.w, r), Status::INVALID_INPUT);
    EXPECT_FALSE(warm.problem().plane_warm_start.has_vertex());
    const Eigen::Vector3d next(0.49, 0.5, 0.5);
    ASSERT_EQ(warm.solve(next, R, p.w, r), Status::OPTIMAL);
    ASSERT_EQ(fresh.solve(next, R, p.w, expected), Status::OPTIMAL);
    for (int j = 0; j < 8; ++j) EXPECT_EQ(r.tensions[j], expected.tensions[j]);
}

// The stack of one solve, measured by painting: the solve runs on a thread whose stack is a buffer
// filled with a pattern; the bytes the pattern no longer holds are the ones the call used.
namespace {

constexpr std::size_t kPaintedStack = 1 << 20;
constexpr unsigned char kPaint = 0xA5;

struct StackJob {
    Solver* solver;
    const Problem* problem;
    Result* result;
    Status status;
};

void* run_job(void* argument) {
    auto* job = static_cast<StackJob*>(argument);
    job->status = job->solver->solve(job->problem->A, job->problem->w, *job->result);
    return nullptr;
}

long stack_used(Solver& solver, const Problem& p, Result& r, Status& status) {
    std::vector<unsigned char> stack(kPaintedStack, kPaint);
    pthread_attr_t attr;
    pthread_attr_init(&attr);
    pthread_attr_setstack(&attr, stack.data(), stack.size());
    StackJob job{&solver, &p, &r, Status::NOT_RUN};
    pthread_t thread;
    if (pthread_create(&thread, &attr, run_job, &job) != 0) return -1;
    pthread_join(thread, nullptr);
    pthread_attr_destroy(&attr);
    status = job.status;
    std::size_t untouched = 0;  // the stack grows down from the buffer's end
    while (untouched < stack.size() && stack[untouched] == kPaint) ++untouched;
    return static_cast<long>(stack.size() - untouched);
}

}  // namespace

TEST(Solver, AWrittenThroughProblemIsFactoredAfresh) {
    // A Solver keeps its factors while A repeats; a caller who wrote a nearby A2 into problem().A
    // and then solved (problem().A, or A2 itself) was given the factors of A1: 7 of these 300 came
    // back NUMERICAL_ERROR or OPTIMAL at a vertex that is not the optimum. Each is now the cold one.
    std::mt19937_64 rng(7);
    std::normal_distribution<double> normal;
    std::uniform_real_distribution<double> uniform(0.0, 1.0);
    const int sizes[4][2] = {{6, 8}, {3, 5}, {2, 4}, {4, 6}};
    for (int t = 0; t < 300; ++t) {
        const int n = sizes[t % 4][0], m = sizes[t % 4][1];
        Problem p;
        p.t_min.resize(m);
        p.t_max.resize(m);
        p.cost.setOnes(m);
        for (int j = 0; j < m; ++j) {
            p.t_min[j] = 1.0 + 5.0 * uniform(rng);
            p.t_max[j] = p.t_min[j] + 50.0 + 100.0 * uniform(rng);
        }
        StructureMatrix A1(n, m), A2(n, m);
        for (int i = 0; i < n; ++i)
            for (int j = 0; j < m; ++j) {
                A1(i, j) = normal(rng);
                A2(i, j) = A1(i, j) + 0.02 * normal(rng);
            }
        Tensions T0(m);
        for (int j = 0; j < m; ++j) T0[j] = p.t_min[j] + uniform(rng) * (p.t_max[j] - p.t_min[j]);
        const Wrench w1 = A1 * T0, w2 = A2 * T0;
        p.A = A2;
        p.w = w2;
        const Result cold = solve(p);
        for (bool pass_the_problems_own : {true, false}) {
            Solver s(n, m, p.t_min.data(), p.t_max.data(), p.cost.data());
            Result r;
            s.solve(A1, w1, r);
            s.solve(A1, Wrench(1.01 * w1), r);  // the same A: its factors are kept
            s.problem().A = A2;
            if (pass_the_problems_own)
                s.solve(std::as_const(s).problem().A, w2, r);
            else
                s.solve(A2, w2, r);
            ASSERT_EQ(r.status, cold.status) << t;
            if (succeeded(cold.status)) ASSERT_NEAR(r.objective, cold.objective, 1e-9 * std::fabs(cold.objective)) << t;
        }
    }
}

TEST(Solver, BatchesAndTrajectoriesBeyondTheCapacitiesAreInvalidInput) {
    // n or m beyond kMaxDof / kMaxCables (or below 1): every item INVALID_INPUT, and nothing of
    // those sizes written into the Problem or the Solver (it was: Eigen's asserts, or a SEGV).
    for (const auto& [n, m] : std::vector<std::pair<int, int>>{{6, 17}, {7, 8}, {6, -2}, {0, 8}}) {
        const std::size_t cells = static_cast<std::size_t>(std::max(1, n) * std::max(1, m));
        std::vector<double> A(2 * cells, 0.5), w(2 * std::max(1, n), 1.0), lo(std::max(1, m), 1.0),
            hi(std::max(1, m), 10.0), cost(std::max(1, m), 1.0), T(2 * std::max(1, m)), objective(2), residual(2);
        std::vector<int> status(2, 0);
        for (bool warm : {false, true}) {
            BatchOutput out{status.data(), T.data(), objective.data(), residual.data()};
            solve_batch(2, n, m, A.data(), w.data(), n, lo.data(), hi.data(), cost.data(), Method::AUTO, 1, out,
                        Settings(), warm);
            EXPECT_EQ(status[0], static_cast<int>(Status::INVALID_INPUT)) << n << " x " << m;
            EXPECT_EQ(status[1], static_cast<int>(Status::INVALID_INPUT)) << n << " x " << m;
        }
        TrajectoryInput in;
        in.k = 2;
        in.n = n;
        in.m = m;
        in.A = A.data();
        in.w = w.data();
        in.t_min = lo.data();
        in.t_max = hi.data();
        in.cost = cost.data();
        in.weights = cost.data();
        in.t_ref = lo.data();
        std::vector<int> free_cables(4);
        std::vector<double> margin(2);
        std::vector<unsigned char> exceeded(2);
        solve_trajectory(in, {status.data(), T.data(), free_cables.data(), margin.data(), exceeded.data()});
        EXPECT_EQ(status[0], static_cast<int>(Status::INVALID_INPUT)) << n << " x " << m;
        EXPECT_EQ(status[1], static_cast<int>(Status::INVALID_INPUT)) << n << " x " << m;
    }
}

TEST(Solver, StackOfOneSolveIsWithinTheStatedBound) {
    std::mt19937 rng(2);
    struct Case {
        const char* name;
        Problem p;
        Method method;
        OnInfeasible mode;
        Status expected;
    };
    const Case cases[] = {
        {"paper robot, auto", paper_robot(0.45, 0.52, 0.55, table1_wrench()), Method::AUTO, OnInfeasible::FAIL, Status::OPTIMAL},
        {"6 x 16 simplex", random_problem(rng, 6, 16), Method::SIMPLEX, OnInfeasible::FAIL, Status::OPTIMAL},
        {"6 x 16 min-norm", random_problem(rng, 6, 16), Method::MIN_NORM, OnInfeasible::FAIL, Status::OPTIMAL},
        {"6 x 16 max-margin", random_problem(rng, 6, 16), Method::MAX_MARGIN, OnInfeasible::FAIL, Status::OPTIMAL},
        {"6 x 8 min-norm", paper_robot(0.45, 0.52, 0.55, table1_wrench()), Method::MIN_NORM, OnInfeasible::FAIL, Status::OPTIMAL},
        {"6 x 16 relaxed", random_problem(rng, 6, 16, 1.0), Method::SIMPLEX, OnInfeasible::RELAX, Status::RELAXED},
        {"6 x 16 max-margin relaxed", random_problem(rng, 6, 16, 1.0), Method::MAX_MARGIN, OnInfeasible::RELAX, Status::RELAXED},
    };
    long worst = 0;
    for (const Case& c : cases) {
        const auto solver = solver_for(c.p, options_for(c.method, c.mode));
        Result r;
        Status status = Status::NOT_RUN;
        const long used = stack_used(*solver, c.p, r, status);
        ASSERT_GT(used, 0) << c.name;
        EXPECT_EQ(status, c.expected) << c.name;
        std::printf("stack of one solve, %-28s %6ld bytes\n", c.name, used);
        worst = std::max(worst, used);
    }
#ifdef TAUT_SANITIZE_BUILD
    std::printf("sanitizer build: the stack bound (%ld bytes) is not checked here\n", kSolverStackBytes);
#else
    EXPECT_LE(worst, kSolverStackBytes);
#endif
}
