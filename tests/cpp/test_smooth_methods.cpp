// min-norm and max-margin: the two exact routes (on the polygon for r = 2, the general QP / LP for
// any r) against each other, and the QP against its optimality (KKT) conditions.
#include <gtest/gtest.h>

#include <Eigen/Dense>

#include <cmath>
#include <cstdio>
#include <random>

#include "problems.hpp"
#include "taut/taut.hpp"

using namespace taut;

namespace {

qp::Outcome general_min_norm(const Problem& p, const double* d2, const double* ref, Tensions& T, qp::ActiveSet* warm = nullptr) {
    T.resize(p.n_cables());
    const qp::MinNorm q{&p.A, &p.w, p.t_min.data(), p.t_max.data(), d2, ref};
    return qp::min_norm(q, tension_tolerance(p), T.data(), warm);
}

// KKT for min ½Σ d2 (T − ref)²: d2_j (T_j − ref_j) = a_j·μ + u_j with u_j ≥ 0 at a lower limit, ≤ 0 at
// an upper one, 0 strictly inside. μ from the cables strictly inside (least squares); returns false
// when they are fewer than n (μ is then not determined by them alone).
bool check_kkt(const Problem& p, const Tensions& T, const double* d2, const double* ref) {
    const int n = p.n_dof(), m = p.n_cables();
    Eigen::MatrixXd At(0, n);
    Eigen::VectorXd g(0);
    for (int j = 0; j < m; ++j)
        if (T[j] > p.t_min[j] + 1e-7 && T[j] < p.t_max[j] - 1e-7) {
            At.conservativeResize(At.rows() + 1, n);
            g.conservativeResize(g.size() + 1);
            At.row(At.rows() - 1) = p.A.col(j).transpose();
            g[g.size() - 1] = d2[j] * (T[j] - ref[j]);
        }
    if (At.rows() < n) return false;
    const Eigen::VectorXd mu = At.colPivHouseholderQr().solve(g);
    const double scale = 1.0 + g.cwiseAbs().maxCoeff();
    EXPECT_LT((At * mu - g).cwiseAbs().maxCoeff(), 1e-7 * scale);
    for (int j = 0; j < m; ++j) {
        const double u = d2[j] * (T[j] - ref[j]) - p.A.col(j).dot(mu);
        if (T[j] <= p.t_min[j] + 1e-7) {
            EXPECT_GT(u, -1e-6 * scale) << "cable " << j << " at its lower limit";
        } else if (T[j] >= p.t_max[j] - 1e-7) {
            EXPECT_LT(u, 1e-6 * scale) << "cable " << j << " at its upper limit";
        }
    }
    return true;
}

}  // namespace

TEST(MinNorm, PolygonAndGeneralQpAgreeForTwoRedundantCables) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> uniform(0.0, 1.0);
    for (int trial = 0; trial < 500; ++trial) {
        const int n = 2 + trial % 5, m = n + 2;
        Problem p = taut_test::random_problem(rng, n, m);
        double d2[kMaxCables], ref[kMaxCables];
        p.weights.resize(m);
        p.t_ref.resize(m);
        for (int j = 0; j < m; ++j) {
            p.weights[j] = 0.5 + uniform(rng);
            p.t_ref[j] = trial % 2 ? 0.0 : 120.0 * uniform(rng);
            d2[j] = p.weights[j] * p.weights[j];
            ref[j] = p.t_ref[j];
        }
        const Result on_polygon = solve(p, Method::MIN_NORM);
        ASSERT_EQ(on_polygon.status, Status::OPTIMAL) << "trial " << trial;
        Tensions T;
        ASSERT_EQ(general_min_norm(p, d2, ref, T).status, Status::OPTIMAL);
        for (int j = 0; j < m; ++j) EXPECT_NEAR(on_polygon.tensions[j], T[j], 1e-7) << "trial " << trial;
        check_kkt(p, on_polygon.tensions, d2, ref);
        EXPECT_NEAR(on_polygon.margin, tension_margin(p, on_polygon.tensions), 0.0);
    }
}

// closest_point.hpp on its own against the general QP (qp.hpp) on the problem itself, on random,
// degenerate (half the cables of T0 on limits; a cable with t_min = t_max, which makes the polygon a
// segment) and infeasible problems: OPTIMAL agrees with the QP, INFEASIBLE carries a certificate
// that checks on the problem's data, and NOT_RUN (left to the clipped polygon) stays rare.
TEST(MinNorm, ClosestPointOnThePlaneMatchesTheGeneralQp) {
    std::mt19937 rng(29);
    std::uniform_real_distribution<double> uniform(0.0, 1.0);
    int optimal = 0, infeasible = 0, not_run = 0, segments = 0, degenerate = 0;
    for (int trial = 0; trial < 3000; ++trial) {
        const int n = 2 + trial % 5, m = n + 2;
        const int kind = trial / 5 % 4;  // 0 random, 1 vertices on limits, 2 a segment, 3 pushed out
        Problem p = taut_test::random_problem(rng, n, m, kind == 3 ? 0.3 * uniform(rng) : 0.0, kind == 1);
        if (kind == 2) {
            const Result any = solve(p, Method::OUYANG_SHANG);
            ASSERT_EQ(any.status, Status::OPTIMAL);
            const int j = trial % m;
            p.t_min[j] = p.t_max[j] = any.tensions[j];
        }
        double d2[kMaxCables], ref[kMaxCables];
        for (int j = 0; j < m; ++j) {
            d2[j] = trial % 2 ? 0.25 + uniform(rng) : 1.0;
            ref[j] = trial % 3 ? 0.0 : p.t_min[j] + (p.t_max[j] - p.t_min[j]) * uniform(rng);
        }
        ouyang_shang::Reduced red;
        ASSERT_EQ(ouyang_shang::reduce(p, red), Status::OPTIMAL);
        const closest_point::Closest c = closest_point::min_norm(red, d2, ref);
        Tensions T;
        const Status general = general_min_norm(p, d2, ref, T).status;
        const double scale = 1.0 + p.t_max.cwiseAbs().maxCoeff();
        if (c.point.status == Status::OPTIMAL) {
            ++optimal;
            segments += kind == 2;
            degenerate += c.degenerate;
            ASSERT_TRUE(red.contains(c.point.x, c.point.y)) << "trial " << trial;
            ASSERT_EQ(general, Status::OPTIMAL) << "trial " << trial;
            for (int j = 0; j < m; ++j)
                EXPECT_NEAR(red.tension(j, c.point.x, c.point.y), T[j], 1e-7 * scale) << "trial " << trial << " cable " << j;
        } else if (c.point.status == Status::INFEASIBLE) {
            ++infeasible;
            double y[kMaxDof];
            ASSERT_TRUE(closest_point::certificate(red, p, c.weights, y)) << "trial " << trial;
            EXPECT_GT(certify_infeasible(p, y), 0.0) << "trial " << trial;
            EXPECT_NE(general, Status::OPTIMAL) << "trial " << trial;
        } else {
            ASSERT_EQ(c.point.status, Status::NOT_RUN) << "trial " << trial;
            ++not_run;
        }
    }
    EXPECT_GT(optimal, 1500);
    EXPECT_GT(infeasible, 300);
    EXPECT_GT(segments, 500);
    EXPECT_LT(not_run, 30);
    std::printf("closest point: %d optimal (%d on a segment, %d degenerate), %d infeasible, %d not run\n", optimal,
                segments, degenerate, infeasible, not_run);
}

TEST(MinNorm, GeneralQpMeetsTheOptimalityConditionsForEveryRedundancy) {
    std::mt19937 rng(9);
    int checked = 0;
    for (int trial = 0; trial < 600; ++trial) {
        const int n = 2 + trial % 5, r = trial % 4, m = n + r;  // r = 0 … 3
        const Problem p = taut_test::random_problem(rng, n, m);
        double d2[kMaxCables], ref[kMaxCables];
        for (int j = 0; j < m; ++j) { d2[j] = 1.0; ref[j] = 0.0; }
        const Result res = solve(p, Method::MIN_NORM);
        ASSERT_EQ(res.status, Status::OPTIMAL) << "trial " << trial;
        EXPECT_LE(res.residual, 1e-9 * 100);
        checked += check_kkt(p, res.tensions, d2, ref);
    }
    EXPECT_GT(checked, 300);
}

TEST(MinNorm, WarmStartGivesTheSameAnswer) {
    std::mt19937 rng(13);
    double d2[kMaxCables], ref[kMaxCables];
    for (int j = 0; j < kMaxCables; ++j) { d2[j] = 1.0; ref[j] = 0.0; }
    for (int trial = 0; trial < 200; ++trial) {
        Problem p = taut_test::random_problem(rng, 4, 7);
        qp::ActiveSet warm;
        Tensions cold, again;
        ASSERT_EQ(general_min_norm(p, d2, ref, cold, &warm).status, Status::OPTIMAL);
        // A nearby problem, from the previous active set.
        p.w *= 1.01;
        Tensions fresh;
        const qp::Outcome a = general_min_norm(p, d2, ref, fresh);
        const qp::Outcome b = general_min_norm(p, d2, ref, again, &warm);
        ASSERT_EQ(a.status, b.status);
        if (a.status != Status::OPTIMAL) continue;
        for (int j = 0; j < 7; ++j) EXPECT_NEAR(fresh[j], again[j], 1e-8);
        EXPECT_LE(b.iterations, a.iterations + 2);
    }
}

TEST(MinNorm, InfeasibleAndRankDeficientAreStatuses) {
    std::mt19937 rng(17);
    for (int trial = 0; trial < 200; ++trial) {
        const int n = 3, m = 3 + trial % 4;
        Problem p = taut_test::random_problem(rng, n, m);
        p.w *= 50.0;  // far outside what the limits allow, most of the time
        const Result qp_result = solve(p, Method::MIN_NORM);
        const Result lp_result = solve(p, Method::MAX_MARGIN);
        EXPECT_EQ(succeeded(qp_result.status), succeeded(lp_result.status)) << "trial " << trial;
        if (succeeded(lp_result.status)) {
            EXPECT_GE(lp_result.margin, 0.0);
        }
        if (m == n + 2) {
            EXPECT_EQ(succeeded(qp_result.status), succeeded(solve(p, Method::OUYANG_SHANG).status));
        }
        if (!succeeded(lp_result.status)) {
            EXPECT_EQ(lp_result.status, Status::INFEASIBLE);
            EXPECT_LT(lp_result.margin, 0.0);
        }
    }
    Problem p = taut_test::random_problem(rng, 3, 5);
    p.A.row(2) = p.A.row(1);
    EXPECT_EQ(solve(p, Method::MIN_NORM).status, Status::RANK_DEFICIENT);
    EXPECT_EQ(solve(p, Method::MAX_MARGIN).status, Status::RANK_DEFICIENT);
    p = taut_test::random_problem(rng, 4, 3);  // fewer cables than DOF: outside every method's range
    EXPECT_EQ(solve(p, Method::MIN_NORM).status, Status::INVALID_INPUT);
}

TEST(MaxMargin, PlaneAndGeneralLpAgree) {
    std::mt19937 rng(19);
    for (int trial = 0; trial < 500; ++trial) {
        const int n = 2 + trial % 5, m = n + 2;
        Problem p = taut_test::random_problem(rng, n, m);
        if (trial % 3 == 0) p.w *= 3.0;  // some infeasible ones
        const Result plane = solve(p, Method::MAX_MARGIN);
        Tensions T(m);
        double s_star;
        const Status general = margin::max_margin(p, T.data(), s_star).status;
        ASSERT_EQ(succeeded(plane.status), succeeded(general)) << "trial " << trial;
        ASSERT_TRUE(plane.status == Status::OPTIMAL || plane.status == Status::INFEASIBLE);
        EXPECT_NEAR(plane.margin, s_star, 1e-8 * (1.0 + std::fabs(s_star))) << "trial " << trial;
        if (!succeeded(general)) continue;
        // The same tie rule, so the same tensions.
        for (int j = 0; j < m; ++j) EXPECT_NEAR(plane.tensions[j], T[j], 1e-6) << "trial " << trial;
    }
}

TEST(MaxMargin, NoBalancingTensionsHaveALargerMargin) {
    // s* against every basic candidate of min-norm solutions shifted around: a necessary check
    // (the independent LP comparison is in the Python tests).
    std::mt19937 rng(23);
    std::normal_distribution<double> normal(0.0, 1.0);
    for (int trial = 0; trial < 100; ++trial) {
        const int n = 3, m = 3 + trial % 5;
        const Problem p = taut_test::random_problem(rng, n, m);
        const Result best = solve(p, Method::MAX_MARGIN);
        ASSERT_EQ(best.status, Status::OPTIMAL);
        // Random balancing tensions T + N·z: none beats s*.
        const Eigen::MatrixXd A = p.A;
        const Eigen::MatrixXd N = Eigen::FullPivLU<Eigen::MatrixXd>(A).kernel();
        for (int k = 0; k < 200 && N.cols() > 0; ++k) {
            const Eigen::VectorXd z = Eigen::VectorXd::NullaryExpr(N.cols(), [&] { return normal(rng); }) * 0.5;
            const Tensions T = best.tensions + N * z;
            EXPECT_LE(tension_margin(p, T), best.margin + 1e-9);
        }
    }
}

TEST(SmoothMethods, PaperRobotAlongTheLine) {
    Wrench w(6);
    w << 5.5, 5.0, 5.5, 0.4, 0.5, 0.4;
    for (int k = 0; k <= 125; ++k) {
        const double s = 0.40 + 0.002 * k;
        const Problem p = taut_test::paper_robot(s, s, s, w);
        for (Method method : {Method::MIN_NORM, Method::CENTROID, Method::MAX_MARGIN}) {
            const Result r = solve(p, method);
            ASSERT_TRUE(succeeded(r.status)) << method_name(method) << " at " << s;
            EXPECT_EQ(r.status, method == Method::CENTROID ? Status::FEASIBLE : Status::OPTIMAL);
            EXPECT_GE(r.margin, 0.0);
        }
    }
}
