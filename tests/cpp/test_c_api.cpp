// The C ABI (taut.h, library taut_c) against the C++ Solver it wraps: the same status codes and
// messages, the same tensions bit for bit, NULL and bad sizes as answers rather than crashes.
#include <gtest/gtest.h>

#include "problems.hpp"
#include "taut/taut.h"
#include "taut/taut.hpp"

#include <cstring>
#include <random>

using namespace taut;
using namespace taut_test;

TEST(CApi, StatusCodesAndMessagesAreTheCppOnes) {
    for (Status s : {Status::OPTIMAL, Status::FEASIBLE, Status::RELAXED, Status::HELD, Status::NOT_RUN, Status::INFEASIBLE,
                     Status::RANK_DEFICIENT, Status::NUMERICAL_ERROR, Status::METHOD_FAILED, Status::ITERATION_LIMIT,
                     Status::ILL_CONDITIONED, Status::INVALID_INPUT})
        EXPECT_STREQ(taut_status_message(static_cast<int>(s)), status_message(s));
    EXPECT_STREQ(taut_status_message(12345), "unknown status");
    EXPECT_STREQ(taut_version(), kVersion);
}

TEST(CApi, BadArgumentsAreNullOrInvalidInput) {
    const double lo[4] = {1, 1, 1, 1}, hi[4] = {100, 100, 100, 100};
    EXPECT_EQ(taut_solver_create(0, 4, lo, hi, nullptr, nullptr), nullptr);
    EXPECT_EQ(taut_solver_create(2, 17, lo, hi, nullptr, nullptr), nullptr);
    EXPECT_EQ(taut_solver_create(3, 2, lo, hi, nullptr, nullptr), nullptr);
    EXPECT_EQ(taut_solver_create(2, 4, nullptr, hi, nullptr, nullptr), nullptr);
    taut_options o;
    taut_default_options(&o);
    o.method = 42;
    EXPECT_EQ(taut_solver_create(2, 4, lo, hi, nullptr, &o), nullptr);
    // settings outside taut::settings_valid (a negative tolerance read out of an array's bounds)
    for (const double tolerance : {-1.0, 0.0, 0.5, -double(INFINITY), double(NAN)}) {
        taut_default_options(&o);
        o.settings.feasibility_tolerance = tolerance;
        EXPECT_EQ(taut_solver_create(2, 4, lo, hi, nullptr, &o), nullptr) << tolerance;
        taut_default_options(&o);
        o.settings.residual_tolerance = tolerance;
        EXPECT_EQ(taut_solver_create(2, 4, lo, hi, nullptr, &o), nullptr) << tolerance;
        taut_default_options(&o);
        o.settings.rank_tolerance = tolerance;
        EXPECT_EQ(taut_solver_create(2, 4, lo, hi, nullptr, &o), nullptr) << tolerance;
    }
    taut_default_options(&o);
    o.settings.iteration_limit = 0;
    EXPECT_EQ(taut_solver_create(2, 4, lo, hi, nullptr, &o), nullptr);
    taut_solver* s = taut_solver_create(2, 4, lo, hi, nullptr, nullptr);
    ASSERT_NE(s, nullptr);
    double T[4], A[8] = {0}, w[2] = {0, 0};
    EXPECT_EQ(taut_solve(s, nullptr, w, T, nullptr), TAUT_INVALID_INPUT);
    EXPECT_EQ(taut_solve(nullptr, A, w, T, nullptr), TAUT_INVALID_INPUT);
    const double p[3] = {0, 0, 0}, R[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
    EXPECT_EQ(taut_solve_pose(s, p, R, w, T, nullptr), TAUT_INVALID_INPUT);  // no geometry
    const double bad[2] = {0.0, NAN};
    const Problem q = square_point_mass(1.0, 2.0);
    double Aq[8];
    for (int i = 0; i < 2; ++i)
        for (int j = 0; j < 4; ++j) Aq[i * 4 + j] = q.A(i, j);
    EXPECT_EQ(taut_solve(s, Aq, bad, T, nullptr), TAUT_INVALID_INPUT);
    EXPECT_TRUE(std::isnan(T[0]));
    // A cable can only pull: a negative limit makes every solve INVALID_INPUT, as in C++ and Python.
    const double pushing[4] = {1, -1, 1, 1};
    taut_solver* negative = taut_solver_create(2, 4, pushing, hi, nullptr, nullptr);
    ASSERT_NE(negative, nullptr);
    const double w_q[2] = {q.w[0], q.w[1]};
    EXPECT_EQ(taut_solve(negative, Aq, w_q, T, nullptr), TAUT_INVALID_INPUT);
    EXPECT_EQ(taut_solve(s, Aq, w_q, T, nullptr), TAUT_OPTIMAL);  // the same pose with the limits above
    taut_solver_destroy(negative);
    taut_solver_destroy(s);
    taut_solver_destroy(nullptr);
}

TEST(CApi, SameTensionsAsTheCppSolverBitForBit) {
    // Random problems, feasible and not, for each mode; one C solver and one C++ Solver each, fed
    // the same sequence (so the warm starts match too).
    std::mt19937 rng(8);
    for (int mode = TAUT_ON_INFEASIBLE_FAIL; mode <= TAUT_ON_INFEASIBLE_HOLD; ++mode) {
        for (int method : {TAUT_METHOD_AUTO, TAUT_METHOD_SIMPLEX, TAUT_METHOD_MIN_NORM, TAUT_METHOD_MAX_MARGIN}) {
            const Problem base = random_problem(rng, 6, 9);
            taut_options o;
            taut_default_options(&o);
            o.method = method;
            o.on_infeasible = mode;
            taut_solver* c = taut_solver_create(6, 9, base.t_min.data(), base.t_max.data(), base.cost.data(), &o);
            ASSERT_NE(c, nullptr);
            SolverOptions so;
            so.method = static_cast<Method>(method);
            so.on_infeasible = static_cast<OnInfeasible>(mode);
            Solver cpp(6, 9, base.t_min.data(), base.t_max.data(), base.cost.data(), so);
            int relaxed_or_held = 0, certified = 0;
            for (int k = 0; k < 30; ++k) {
                Problem p = base;
                std::normal_distribution<double> normal;
                for (int i = 0; i < 6; ++i) p.w[i] += normal(rng) * (k % 3 == 2 ? 2000.0 : 20.0);
                double A[54], T[9], E[6];
                for (int i = 0; i < 6; ++i)
                    for (int j = 0; j < 9; ++j) A[i * 9 + j] = p.A(i, j);
                const int status = taut_solve(c, A, p.w.data(), T, E);
                Result r;
                ASSERT_EQ(status, static_cast<int>(cpp.solve(p.A, p.w, r))) << k;
                for (int j = 0; j < 9; ++j)
                    EXPECT_TRUE(std::memcmp(&T[j], &r.tensions[j], sizeof(double)) == 0) << k << " " << j;
                if (status == TAUT_RELAXED || status == TAUT_HELD) {
                    ++relaxed_or_held;
                    for (int i = 0; i < 6; ++i) EXPECT_EQ(E[i], r.wrench_error[i]);
                } else {
                    for (int i = 0; i < 6; ++i) EXPECT_TRUE(std::isnan(E[i]));
                }
                taut_info info;
                taut_solver_info(c, &info);
                EXPECT_EQ(info.status, status);
                EXPECT_EQ(info.method, static_cast<int>(r.method));
                double y[6];
                const int has = taut_solver_certificate(c, y);
                ASSERT_EQ(has, static_cast<int>(r.certificate.size())) << k;
                if (has) {
                    ++certified;
                    for (int i = 0; i < 6; ++i) EXPECT_TRUE(std::memcmp(&y[i], &r.certificate[i], sizeof(double)) == 0);
                    EXPECT_GT(certify_infeasible(p, y), 0.0) << k;
                }
            }
            if (mode != TAUT_ON_INFEASIBLE_FAIL) EXPECT_GT(relaxed_or_held, 0);
            EXPECT_GT(certified, 0);
            taut_solver_destroy(c);
        }
    }
}

TEST(CApi, PoseOverloadMatchesSolve) {
    double anchors[24], attachments[24];
    int i = 0;
    for (int a = 0; a < 2; ++a)
        for (int b = 0; b < 2; ++b)
            for (int c = 0; c < 2; ++c, ++i) {
                anchors[3 * i] = a, anchors[3 * i + 1] = b, anchors[3 * i + 2] = c;
                attachments[3 * i] = a ? 0.15 : -0.15, attachments[3 * i + 1] = b ? 0.1 : -0.1,
                attachments[3 * i + 2] = c ? 0.05 : -0.05;
            }
    const Problem p = paper_robot(0.45, 0.52, 0.55, table1_wrench());
    taut_solver* s = taut_solver_create_geometry(TAUT_SPATIAL, 8, anchors, attachments, p.t_min.data(), p.t_max.data(),
                                                 nullptr, nullptr);
    ASSERT_NE(s, nullptr);
    const double deg = 3.14159265358979323846 / 180.0;
    double R[9], T[8];
    taut_rotation_zyx(2 * deg, 3 * deg, 1 * deg, R);
    const double position[3] = {0.45, 0.52, 0.55};
    ASSERT_EQ(taut_solve_pose(s, position, R, p.w.data(), T, nullptr), TAUT_OPTIMAL);
    Result expected;
    solve_untimed(p, Method::AUTO, expected);
    for (int j = 0; j < 8; ++j) EXPECT_EQ(T[j], expected.tensions[j]);
    taut_solver_destroy(s);
}
