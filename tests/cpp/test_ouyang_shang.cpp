// The Ouyang–Shang solver on hand-made problems whose answers are known exactly.
#include <gtest/gtest.h>

#include "problems.hpp"
#include "taut/taut.hpp"

using namespace taut;

using taut_test::square_point_mass;

TEST(OuyangShang, SymmetricPointMassAtRest) {
    // w = 0: opposite cables balance, so T1 = T3, T2 = T4 and the optimum is all at t_min.
    const Result r = solve(square_point_mass(0.0, 0.0), Method::OUYANG_SHANG);
    ASSERT_EQ(r.status, Status::OPTIMAL);
    for (int j = 0; j < 4; ++j) EXPECT_NEAR(r.tensions[j], 1.0, 1e-12);
    EXPECT_NEAR(r.objective, 4.0, 1e-12);
    EXPECT_LE(r.residual, 1e-12);
}

TEST(OuyangShang, PointMassUnderLoad) {
    // Hold 10 N upwards: cables 3 and 4 (top) carry it; the bottom ones stay at t_min.
    // (T3 − T4)s = 0 + (T1 − T2)s… solve by hand: T1 = T2 = 1, T3 = T4 = 1 + 10/(2s).
    const Result r = solve(square_point_mass(0.0, 10.0), Method::OUYANG_SHANG);
    ASSERT_EQ(r.status, Status::OPTIMAL);
    const double s = std::sqrt(0.5);
    EXPECT_NEAR(r.tensions[0], 1.0, 1e-12);
    EXPECT_NEAR(r.tensions[1], 1.0, 1e-12);
    EXPECT_NEAR(r.tensions[2], 1.0 + 10.0 / (2 * s), 1e-12);
    EXPECT_NEAR(r.tensions[3], 1.0 + 10.0 / (2 * s), 1e-12);
}

TEST(OuyangShang, InfeasibleWhenTheLoadExceedsTheLimits) {
    const Result r = solve(square_point_mass(0.0, 1000.0), Method::OUYANG_SHANG);
    EXPECT_EQ(r.status, Status::INFEASIBLE);
    EXPECT_FALSE(succeeded(r.status));
    for (int j = 0; j < 4; ++j) EXPECT_TRUE(std::isnan(r.tensions[j]));
}

TEST(OuyangShang, RankDeficientStructureMatrix) {
    Problem p = square_point_mass(0.0, 0.0);
    p.A.row(1) = p.A.row(0);  // every cable pulls along one line
    EXPECT_EQ(solve(p, Method::OUYANG_SHANG).status, Status::RANK_DEFICIENT);
}

TEST(OuyangShang, FlatObjectiveGivesTheTheorem1Point) {
    // cost = 0: every feasible point is optimal; taut answers the centre of the bounding box.
    Problem p = square_point_mass(0.0, 0.0);
    p.cost.setZero(4);
    const Result flat = solve(p, Method::OUYANG_SHANG);
    const Result centre = solve(p, Method::FEASIBLE_CENTER);
    ASSERT_EQ(flat.status, Status::OPTIMAL);
    ASSERT_EQ(centre.status, Status::FEASIBLE);
    for (int j = 0; j < 4; ++j) EXPECT_NEAR(flat.tensions[j], centre.tensions[j], 1e-12);
}

TEST(OuyangShang, TightLimitsMakeASegment) {
    Problem p = square_point_mass(0.0, 0.0);
    p.t_min[0] = p.t_max[0] = 30.0;  // cable 1 fixed: the polygon is a segment
    const Result r = solve(p, Method::OUYANG_SHANG);
    ASSERT_EQ(r.status, Status::OPTIMAL);
    EXPECT_DOUBLE_EQ(r.tensions[0], 30.0);
    EXPECT_NEAR(r.tensions[2], 30.0, 1e-12);  // its opposite cable must match it
}

TEST(OuyangShang, InvalidInputIsAStatusInCpp) {
    Problem p = square_point_mass(0.0, 0.0);
    p.t_min[2] = 200.0;
    const InputCheck check = check_problem(p);
    EXPECT_EQ(check.error, InputError::LIMITS_ORDER);
    EXPECT_EQ(check.index, 2);
    EXPECT_EQ(solve(p, Method::OUYANG_SHANG).status, Status::INVALID_INPUT);
    Problem q = square_point_mass(NAN, 0.0);
    EXPECT_EQ(check_problem(q).error, InputError::NOT_FINITE);
    EXPECT_STREQ(check_problem(q).argument, "w");
}

TEST(OuyangShang, TheFinitenessTestIsExactAtEveryEntryAndWhereASumOverflows) {
    // The common sizes test A and w by one sum (types.hpp, sum_is_finite): a non-finite entry
    // anywhere is named, and huge finite entries whose sum overflows are still valid input.
    const Wrench w6 = (Wrench(6) << 5.0, 5.5, 5.0, 0.5, 0.4, 0.5).finished();
    for (Problem p : {taut_test::paper_robot(0.5, 0.5, 0.5, w6), square_point_mass(0.0, 0.0)}) {
        const int n = p.n_dof(), m = p.n_cables();
        ASSERT_EQ(check_problem(p).error, InputError::NONE);
        for (double bad : {NAN, INFINITY, -INFINITY}) {
            for (int i = 0; i < n; ++i) {
                for (int j = 0; j < m; ++j) {
                    Problem q = p;
                    q.A(i, j) = bad;
                    const InputCheck c = check_problem(q);
                    EXPECT_EQ(c.error, InputError::NOT_FINITE);
                    EXPECT_STREQ(c.argument, "A");
                    EXPECT_EQ(c.index, i * m + j);
                }
                Problem q = p;
                q.w[i] = bad;
                EXPECT_EQ(check_problem(q).error, InputError::NOT_FINITE);
                EXPECT_STREQ(check_problem(q).argument, "w");
                EXPECT_EQ(check_problem(q).index, i);
            }
        }
        Problem huge = p;
        huge.A(0, 0) = huge.A(1, 1) = 1.5e308;  // finite, their sum is not
        huge.w[0] = huge.w[1] = -1.7e308;
        EXPECT_EQ(check_problem(huge).error, InputError::NONE);
    }
}

TEST(OuyangShang, ANegativeLimitIsInvalidInput) {
    // A cable can only pull (Python's rule too): t_min's sign, then t_max's, then their order, as
    // Python checks them; every method and the Solver refuse the problem.
    struct Case {
        double t_min, t_max;
        const char* argument;
    };
    for (const Case& c : {Case{-1.0, 100.0, "t_min"}, Case{-2.0, -1.0, "t_min"}, Case{-1.0, -2.0, "t_min"},
                          Case{0.0, -1.0, "t_max"}, Case{-0.0, 100.0, ""}}) {
        Problem p = square_point_mass(3.0, -2.0);
        p.t_min[1] = c.t_min;
        p.t_max[1] = c.t_max;
        const InputCheck check = check_problem(p);
        if (*c.argument == '\0') {  // −0 is not negative
            EXPECT_EQ(check.error, InputError::NONE);
            EXPECT_EQ(solve(p, Method::OUYANG_SHANG).status, Status::OPTIMAL);
            continue;
        }
        EXPECT_EQ(check.error, InputError::NEGATIVE_LIMIT) << c.t_min << " " << c.t_max;
        EXPECT_STREQ(check.argument, c.argument);
        EXPECT_EQ(check.index, 1);
        for (Method method : {Method::AUTO, Method::OUYANG_SHANG, Method::SIMPLEX, Method::MIN_NORM,
                              Method::MAX_MARGIN, Method::CLOSED_FORM})
            EXPECT_EQ(solve(p, method).status, Status::INVALID_INPUT) << method_name(method);
        Solver solver(2, 4, p.t_min.data(), p.t_max.data(), p.cost.data());
        Result r;
        EXPECT_EQ(solver.solve(p.A, p.w, r), Status::INVALID_INPUT);
    }
}

TEST(OuyangShang, StatusesHaveMessages) {
    for (Status s : {Status::OPTIMAL, Status::FEASIBLE, Status::NOT_RUN, Status::INFEASIBLE, Status::RANK_DEFICIENT,
                     Status::NUMERICAL_ERROR, Status::METHOD_FAILED, Status::ITERATION_LIMIT, Status::INVALID_INPUT})
        EXPECT_STRNE(status_message(s), "unknown status");
}
