// The interval method, the closed forms, the dispatch in solve() and the final check they share.
#include <gtest/gtest.h>

#include "problems.hpp"
#include "taut/taut.hpp"

#include <Eigen/LU>

#include <vector>

using namespace taut;
using namespace taut_test;

namespace {

// One DOF, two opposite cables: T0 − T1 = w.
Problem tug_of_war(double w) {
    Problem p;
    p.A.resize(1, 2);
    p.A << 1.0, -1.0;
    p.w.resize(1);
    p.w << w;
    p.t_min.setConstant(2, 1.0);
    p.t_max.setConstant(2, 100.0);
    p.cost.setOnes(2);
    return p;
}

const Method kAllMethods[] = {Method::AUTO, Method::OUYANG_SHANG, Method::FEASIBLE_CENTER, Method::SIMPLEX,
                              Method::INTERVAL, Method::CLOSED_FORM, Method::IMPROVED_CLOSED_FORM};

}  // namespace

TEST(Interval, EndsOfTheIntervalForEachCostSign) {
    Problem p = tug_of_war(5.0);
    Result r = solve(p, Method::INTERVAL);
    ASSERT_EQ(r.status, Status::OPTIMAL);
    EXPECT_DOUBLE_EQ(r.tensions[0], 6.0);
    EXPECT_DOUBLE_EQ(r.tensions[1], 1.0);
    p.cost << -1.0, 0.0;  // pull cable 0 as hard as the limits allow
    r = solve(p, Method::INTERVAL);
    ASSERT_EQ(r.status, Status::OPTIMAL);
    EXPECT_DOUBLE_EQ(r.tensions[0], 100.0);
    EXPECT_DOUBLE_EQ(r.tensions[1], 95.0);
    EXPECT_DOUBLE_EQ(r.objective, -100.0);
}

TEST(Interval, FlatCostGivesTheMidpoint) {
    Problem p = tug_of_war(5.0);
    p.cost << 1.0, -1.0;  // constant (= w) on the feasible line
    const Result r = solve(p, Method::INTERVAL);
    ASSERT_EQ(r.status, Status::OPTIMAL);
    EXPECT_NEAR(r.tensions[1], 48.0, 1e-12);  // T1 ∈ [1, 95]
    EXPECT_NEAR(r.tensions[0], 53.0, 1e-12);
}

TEST(Interval, InfeasibleAndRankDeficient) {
    EXPECT_EQ(solve(tug_of_war(200.0), Method::INTERVAL).status, Status::INFEASIBLE);
    EXPECT_EQ(solve(tug_of_war(99.0), Method::INTERVAL).status, Status::OPTIMAL);   // T = (100, 1): one point
    EXPECT_EQ(solve(tug_of_war(99.5), Method::INTERVAL).status, Status::INFEASIBLE);
    Problem p = tug_of_war(0.0);
    p.A.setZero();
    EXPECT_EQ(solve(p, Method::INTERVAL).status, Status::RANK_DEFICIENT);
}

TEST(Interval, AgreesWithEnumerationAndTheSimplex) {
    std::mt19937 rng(7);
    int feasible = 0;
    for (int n = 1; n <= 6; ++n)
        for (int trial = 0; trial < 60; ++trial) {
            const Problem p = random_problem(rng, n, n + 1, trial % 3 == 2 ? 0.05 : 0.0, trial % 2 == 1);
            const Reference ref = enumerate_basic_solutions(p);
            const Result iv = solve(p, Method::INTERVAL), sx = solve(p, Method::SIMPLEX);
            ASSERT_EQ(iv.status, ref.feasible ? Status::OPTIMAL : Status::INFEASIBLE) << n << " " << trial;
            ASSERT_EQ(sx.status, iv.status);
            if (!ref.feasible) continue;
            ++feasible;
            EXPECT_TRUE(same_objective(iv.objective, ref.objective)) << iv.objective << " vs " << ref.objective;
            EXPECT_TRUE(same_objective(sx.objective, iv.objective));
            EXPECT_TRUE(balances_within_limits(p, iv.tensions));
        }
    EXPECT_GT(feasible, 150);
}

TEST(ClosedForm, MidRangeWhenItBalances) {
    const Result r = solve(square_point_mass(0.0, 0.0), Method::CLOSED_FORM);
    ASSERT_EQ(r.status, Status::FEASIBLE);
    for (int j = 0; j < 4; ++j) EXPECT_NEAR(r.tensions[j], 50.5, 1e-12);
}

TEST(ClosedForm, IsPottsFormula) {
    std::mt19937 rng(11);
    for (int n = 1; n <= 6; ++n) {
        const Problem p = random_problem(rng, n, n + 3);
        Tensions T;  // Pott's point, inside the limits or not
        ASSERT_NE(closed_form::solve(p, T).status, Status::RANK_DEFICIENT);
        const Eigen::MatrixXd A = p.A;
        const Eigen::VectorXd mid = (p.t_min + p.t_max) / 2;
        const Eigen::VectorXd pott = mid + A.transpose() * (A * A.transpose()).lu().solve(p.w - A * mid);
        EXPECT_LE((T - pott).cwiseAbs().maxCoeff(), 1e-9 * pott.cwiseAbs().maxCoeff()) << n;
    }
}

TEST(ClosedForm, FailsRatherThanViolatingTheLimits) {
    Problem p = square_point_mass(0.0, 0.0);
    p.t_max[0] = 20.0;  // Pott's point pulls cable 0 above it: T = T_m + A⁺(−A·T_m) gives T0 = 30.5 N
    ASSERT_EQ(solve(p, Method::SIMPLEX).status, Status::OPTIMAL);
    const Result cf = solve(p, Method::CLOSED_FORM);
    EXPECT_EQ(cf.status, Status::METHOD_FAILED);
    for (int j = 0; j < 4; ++j) EXPECT_TRUE(std::isnan(cf.tensions[j]));
    const Result icf = solve(p, Method::IMPROVED_CLOSED_FORM);
    ASSERT_EQ(icf.status, Status::FEASIBLE);
    EXPECT_TRUE(balances_within_limits(p, icf.tensions));
    EXPECT_EQ(icf.tensions[0], 20.0);  // the clamped cable
}

TEST(ClosedForm, InfeasibleAndRankDeficient) {
    EXPECT_EQ(solve(square_point_mass(0.0, 1000.0), Method::CLOSED_FORM).status, Status::METHOD_FAILED);
    EXPECT_EQ(solve(square_point_mass(0.0, 1000.0), Method::IMPROVED_CLOSED_FORM).status, Status::METHOD_FAILED);
    Problem p = square_point_mass(0.0, 0.0);
    p.A.row(1) = p.A.row(0);
    EXPECT_EQ(solve(p, Method::CLOSED_FORM).status, Status::RANK_DEFICIENT);
    EXPECT_EQ(solve(p, Method::IMPROVED_CLOSED_FORM).status, Status::RANK_DEFICIENT);
}

TEST(ClosedForm, SquareSystem) {
    Problem p;
    p.A = Eigen::Matrix2d::Identity();
    p.w = Eigen::Vector2d(5.0, 6.0);
    p.t_min.setConstant(2, 1.0);
    p.t_max.setConstant(2, 10.0);
    p.cost.setOnes(2);
    const Result r = solve(p, Method::CLOSED_FORM);
    ASSERT_EQ(r.status, Status::OPTIMAL);  // m = n: the unique solution
    EXPECT_DOUBLE_EQ(r.tensions[0], 5.0);
    EXPECT_DOUBLE_EQ(r.tensions[1], 6.0);
    EXPECT_EQ(solve(p, Method::IMPROVED_CLOSED_FORM).status, Status::FEASIBLE);
    const Result a = solve(p, Method::AUTO);  // no redundancy: the closed form, exact
    EXPECT_EQ(a.status, Status::OPTIMAL);
    EXPECT_EQ(a.method, Method::CLOSED_FORM);
    p.t_max[1] = 5.5;  // the unique solution T1 = 6 lies outside: certified
    const Result out = solve(p, Method::AUTO);
    EXPECT_EQ(out.status, Status::INFEASIBLE);
    EXPECT_EQ(out.info.evidence, Evidence::FARKAS_CERTIFICATE);
    EXPECT_NEAR(out.info.certificate_gap, 0.5, 1e-9);
}

TEST(ClosedForm, EverySuccessIsFeasibleOnRandomProblems) {
    std::mt19937 rng(3);
    int successes[2] = {0, 0}, failures = 0;
    for (int n = 1; n <= 5; ++n)
        for (int r = 0; r <= 3; ++r)
            for (int trial = 0; trial < 30; ++trial) {
                const Problem p = random_problem(rng, n, n + r, trial % 3 == 2 ? 0.02 : 0.0, trial % 2 == 1);
                const bool feasible = enumerate_basic_solutions(p).feasible;
                for (int k = 0; k < 2; ++k) {
                    const Result c = solve(p, k ? Method::IMPROVED_CLOSED_FORM : Method::CLOSED_FORM);
                    const bool exact = r == 0 && k == 0;  // the closed form of a square system
                    if (succeeded(c.status)) {
                        ++successes[k];
                        EXPECT_EQ(c.status, exact ? Status::OPTIMAL : Status::FEASIBLE);
                        EXPECT_TRUE(feasible);
                        EXPECT_TRUE(balances_within_limits(p, c.tensions));
                    } else {
                        ++failures;
                        EXPECT_EQ(c.status, exact ? Status::INFEASIBLE : Status::METHOD_FAILED);
                        if (exact) EXPECT_FALSE(feasible);
                    }
                }
            }
    EXPECT_GT(successes[0], 20);
    EXPECT_GT(successes[1], successes[0]);  // the improved form covers more
    EXPECT_GT(failures, 20);
}

TEST(Dispatch, AutoPicksAnExactMethodForEveryRedundancy) {
    EXPECT_EQ(resolve_method(Method::AUTO, 6, 7), Method::INTERVAL);
    EXPECT_EQ(resolve_method(Method::AUTO, 6, 8), Method::OUYANG_SHANG);
    for (int m = 9; m <= kMaxCables; ++m) EXPECT_EQ(resolve_method(Method::AUTO, 6, m), Method::SIMPLEX);
    EXPECT_EQ(resolve_method(Method::AUTO, 6, 6), Method::CLOSED_FORM);  // the unique solution
    EXPECT_EQ(resolve_method(Method::AUTO, 6, 5), Method::AUTO);         // m < n: nothing fits
    EXPECT_EQ(resolve_method(Method::CLOSED_FORM, 6, 6), Method::CLOSED_FORM);
    std::mt19937 rng(5);
    for (int r = 1; r <= 6; ++r) {
        const Problem p = random_problem(rng, 3, 3 + r);
        const Result a = solve(p, Method::AUTO), s = solve(p, Method::SIMPLEX);
        EXPECT_EQ(a.method, resolve_method(Method::AUTO, 3, 3 + r));
        ASSERT_EQ(a.status, Status::OPTIMAL);
        EXPECT_TRUE(same_objective(a.objective, s.objective));
    }
}

TEST(Dispatch, SizesEachMethodHandles) {
    EXPECT_TRUE(redundancy_range(Method::INTERVAL).contains(1));
    EXPECT_FALSE(redundancy_range(Method::INTERVAL).contains(2));
    EXPECT_FALSE(redundancy_range(Method::SIMPLEX).contains(0));
    EXPECT_TRUE(redundancy_range(Method::CLOSED_FORM).contains(0));
    EXPECT_FALSE(redundancy_range(Method::OUYANG_SHANG).contains(3));
    const Problem p = square_point_mass(0.0, 0.0);  // r = 2
    const Result r = solve(p, Method::INTERVAL);
    EXPECT_EQ(r.status, Status::INVALID_INPUT);
    EXPECT_EQ(r.method, Method::INTERVAL);
    for (Method m : kAllMethods) EXPECT_STRNE(method_name(m), "unknown");
}

TEST(FinalCheck, RejectsTensionsOutsideTheLimitsOrOffBalance) {
    const Problem p = square_point_mass(0.0, 0.0);
    Answer answer;
    answer.status = Status::OPTIMAL;
    answer.tolerance = {1e-8, 1.0};
    const Settings settings;
    Result out;
    out.tensions.setConstant(4, 1.0 - 1e-9);  // within the tolerance: set onto the limit
    detail::finish(p, answer, Method::SIMPLEX, out, settings);
    ASSERT_EQ(out.status, Status::OPTIMAL);
    EXPECT_EQ(out.tensions[0], 1.0);
    EXPECT_DOUBLE_EQ(out.objective, 4.0);
    out.tensions.setConstant(4, 1.0 - 1e-6);  // beyond it
    detail::finish(p, answer, Method::SIMPLEX, out, settings);
    EXPECT_EQ(out.status, Status::NUMERICAL_ERROR);
    EXPECT_TRUE(std::isnan(out.tensions[0]));
    out.tensions.setConstant(4, 2.0);
    out.tensions[0] = 2.0 + 1e-3;  // within the limits, but A·T ≠ w beyond what the exactness step may mend
    detail::finish(p, answer, Method::SIMPLEX, out, settings);
    EXPECT_EQ(out.status, Status::OPTIMAL);  // mended: re-solved on the cables inside their limits
    EXPECT_TRUE(out.info.refined);
    EXPECT_LE(out.residual, 1e-12);
}

TEST(FinalCheck, InfeasibleNeedsACertificateThatChecks) {
    const Settings settings;
    Answer answer;
    answer.status = Status::INFEASIBLE;  // claimed without a certificate on a feasible problem
    answer.tolerance = {1e-10, 1.0};
    Result out;
    detail::finish(square_point_mass(0.0, 0.0), answer, Method::OUYANG_SHANG, out, settings);
    EXPECT_EQ(out.status, Status::OPTIMAL);  // the simplex's optimum is the LP method's answer
    EXPECT_TRUE(out.info.fallback);
    detail::finish(square_point_mass(0.0, 0.0), answer, Method::MIN_NORM, out, settings);
    EXPECT_EQ(out.status, Status::NUMERICAL_ERROR);  // min-norm could not give its own optimum
    EXPECT_TRUE(std::isnan(out.tensions[0]));
    // A wrong certificate is not believed either; the simplex's is.
    const Problem far = square_point_mass(1e4, 0.0);
    answer.has_certificate = true;
    answer.certificate[0] = 0.0;
    answer.certificate[1] = 1.0;
    detail::finish(far, answer, Method::OUYANG_SHANG, out, settings);
    EXPECT_EQ(out.status, Status::INFEASIBLE);
    EXPECT_EQ(out.info.evidence, Evidence::FARKAS_CERTIFICATE);
    EXPECT_TRUE(out.info.fallback);
    EXPECT_GT(out.info.certificate_gap, 0.0);
    EXPECT_TRUE(std::isnan(out.tensions[0]));
}

TEST(Batch, EveryMethodMatchesOneByOne) {
    const int k = 150, n = 6, m = 8;
    std::vector<double> A(k * n * m), w(n);
    std::vector<Problem> problems;
    for (int s = 0; s < k; ++s) {
        const Problem p = paper_robot(0.40 + 0.2 * s / k, 0.5, 0.60 - 0.2 * s / k, table1_wrench());
        for (int i = 0; i < n; ++i)
            for (int j = 0; j < m; ++j) A[(s * n + i) * m + j] = p.A(i, j);
        problems.push_back(p);
    }
    for (int i = 0; i < n; ++i) w[i] = table1_wrench()[i];
    const Problem& p0 = problems[0];
    for (Method method : kAllMethods)
        for (const bool warm : {false, true}) {
            if (method == Method::INTERVAL) continue;  // r = 2 here
            std::vector<int> status(k);
            std::vector<double> T(k * m), objective(k), residual(k);
            solve_batch(k, n, m, A.data(), w.data(), 0, p0.t_min.data(), p0.t_max.data(), p0.cost.data(), method, 2,
                        {status.data(), T.data(), objective.data(), residual.data()}, Settings(), warm);
            for (int s = 0; s < k; ++s) {
                const Result one = solve(problems[s], method);
                ASSERT_EQ(status[s], static_cast<int>(one.status)) << method_name(method) << " " << s;
                if (!succeeded(one.status)) continue;
                // Cold, and feasible-center always (its point depends on the plane's coordinates): solve()'s bits.
                if (!warm || method == Method::FEASIBLE_CENTER) EXPECT_EQ(objective[s], one.objective);
                EXPECT_NEAR(objective[s], one.objective, 1e-9 * std::fabs(one.objective)) << method_name(method) << " " << s;
            }
        }
}

// A warm batch is a Solver loop that starts afresh at every kBatchBlock-th item, whatever the
// number of threads: the same bits on 1, 2 and 3 threads as one Solver fed the items in order.
TEST(Batch, WarmBlocksAreSolverLoopsWhateverTheThreads) {
    const int k = static_cast<int>(2 * kBatchBlock + 77), n = 6, m = 8;
    std::vector<double> A(k * n * m), w(k * n);
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> jitter(-1.0, 1.0);
    for (int s = 0; s < k; ++s) {  // a wandering path with wrenches that leave the workspace now and then,
        const double t = 2.0 * M_PI * (s / 3) / k;  // each pose held for three wrenches (the kept factors)
        Wrench wrench = table1_wrench() * (1.0 + 60.0 * std::max(0.0, std::sin(3.0 * t)));
        wrench[0] += jitter(rng);
        const Problem p = paper_robot(0.5 + 0.08 * std::cos(t), 0.5 + 0.08 * std::sin(2.0 * t), 0.5, wrench);
        for (int i = 0; i < n; ++i) {
            w[s * n + i] = p.w[i];
            for (int j = 0; j < m; ++j) A[(s * n + i) * m + j] = p.A(i, j);
        }
    }
    const Problem p0 = paper_robot(0.5, 0.5, 0.5, table1_wrench());
    for (Method method : {Method::OUYANG_SHANG, Method::SIMPLEX, Method::MIN_NORM, Method::MAX_MARGIN}) {
        SolverOptions options;
        options.method = method;
        Solver solver(n, m, p0.t_min.data(), p0.t_max.data(), p0.cost.data(), options);
        std::vector<int> loop_status(k);
        std::vector<double> loop_T(k * m);
        Result r;
        int infeasible = 0;
        for (int s = 0; s < k; ++s) {
            if (s % kBatchBlock == 0) solver.reset();
            StructureMatrix As(n, m);
            Wrench ws(n);
            for (int i = 0; i < n; ++i) {
                ws[i] = w[s * n + i];
                for (int j = 0; j < m; ++j) As(i, j) = A[(s * n + i) * m + j];
            }
            solver.solve(As, ws, r);  // the Solver's own test of an unchanged A
            loop_status[s] = static_cast<int>(r.status);
            infeasible += r.status == Status::INFEASIBLE;
            for (int j = 0; j < m; ++j) loop_T[s * m + j] = r.tensions[j];
        }
        EXPECT_GT(infeasible, 0) << method_name(method);  // the certificate hint is exercised too
        EXPECT_LT(infeasible, k / 2) << method_name(method);
        for (int threads : {1, 2, 3}) {
            std::vector<int> status(k);
            std::vector<double> T(k * m), objective(k), residual(k);
            solve_batch(k, n, m, A.data(), w.data(), n, p0.t_min.data(), p0.t_max.data(), p0.cost.data(), method,
                        threads, {status.data(), T.data(), objective.data(), residual.data()}, Settings(), true);
            for (int s = 0; s < k; ++s) {
                ASSERT_EQ(status[s], loop_status[s]) << method_name(method) << " threads " << threads << " item " << s;
                for (int j = 0; j < m; ++j)
                    ASSERT_TRUE(same_bits(T[s * m + j], loop_T[s * m + j]))
                        << method_name(method) << " threads " << threads << " item " << s;
            }
        }
    }
}
