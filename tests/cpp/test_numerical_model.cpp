// The numerical model of types.hpp: per-limit tolerances, the Farkas test, certified INFEASIBLE and
// the honest ILL_CONDITIONED, on problems with one huge limit (the "no limit" users write as 1e12).
#include <gtest/gtest.h>

#include "problems.hpp"
#include "taut/taut.hpp"

#include <cmath>
#include <random>

using namespace taut;
using namespace taut_test;

namespace {

// The square point mass with cable 3 given 1e12 N.
Problem wide_square(double wx, double wy) {
    Problem p = square_point_mass(wx, wy);
    p.t_max[3] = 1e12;
    return p;
}

const Method kRedundancyTwo[] = {Method::OUYANG_SHANG, Method::FEASIBLE_CENTER, Method::SIMPLEX,
                                 Method::MIN_NORM,     Method::CENTROID,        Method::MAX_MARGIN};

}  // namespace

TEST(Tolerance, IsRelativeToTheLimitComparedAndTheScale) {
    const Tolerance tol{1e-10, 50.0};
    EXPECT_DOUBLE_EQ(tol.base(), 5e-9);
    EXPECT_DOUBLE_EQ(tol.at(1.0), 5e-9);
    EXPECT_DOUBLE_EQ(tol.at(-1e12), 100.0);
}

TEST(Farkas, ChecksTheCertificateOnTheData) {
    // T0 − T1 = w, 1 ≤ T ≤ 100: w = 150 is out of reach by 51 N along y = 1.
    Problem p;
    p.A.resize(1, 2);
    p.A << 1.0, -1.0;
    p.w.resize(1);
    p.w << 150.0;
    p.t_min.setConstant(2, 1.0);
    p.t_max.setConstant(2, 100.0);
    p.cost.setOnes(2);
    double y = 1.0;
    EXPECT_NEAR(certify_infeasible(p, &y), 51.0, 1e-9);
    y = -1.0;  // the sign does not matter
    EXPECT_NEAR(certify_infeasible(p, &y), 51.0, 1e-9);
    p.w << 99.0;  // reachable (T = (100, 1)): no y certifies
    EXPECT_LE(certify_infeasible(p, &y), 0.0);
    y = 0.0;
    EXPECT_TRUE(std::isnan(certify_infeasible(p, &y)));
}

TEST(Farkas, AHugeLimitDoesNotHideTheGap) {
    // Issue 9, item 2: infeasible by tens of newtons while one limit is 1e12.
    for (Method method : kRedundancyTwo) {
        const Result r = solve(wide_square(0.0, -150.0), method);
        EXPECT_EQ(r.status, Status::INFEASIBLE) << method_name(method);
        EXPECT_EQ(r.info.evidence, Evidence::FARKAS_CERTIFICATE) << method_name(method);
        EXPECT_GT(r.info.certificate_gap, 1.0) << method_name(method);
    }
}

// Found by walking the trust families with warm starts (tests/python/test_trust_warm.py): a pose
// infeasible by 6.8e-4 N (s* from HiGHS) whose phase-1 certificate has g = Aᵀy = 0 up to rounding
// on the cable given 1e12 N. That rounding times 1e12 hid the proof, and every method said
// ILL_CONDITIONED; the sharpened certificate (sharpen_certificate) proves it.
TEST(Farkas, AHugeLimitOnABasicCableIsSharpened) {
    Problem p;
    p.A.resize(6, 7);
    p.A << -0.593454415311417, -0.8862727773416317, 0.3259955537535293, 0.38439035043025793, -0.6240574506888988,
        0.8237137866057174, 0.9181142982921413, 0.19603849629034156, -0.3255245666807225, 0.8023932245980437,
        0.3342053838847347, -0.5925651363326482, 0.5547738063157022, -0.22896238678350728, -0.7806312266984874,
        -0.32947250790577837, 0.49988705289246876, -0.860553741617918, 0.5093334444630869, -0.117125056000103,
        0.3234843051208799, 0.023779981103279165, 0.029677846902673964, -0.023907599589442472,
        -0.01646474143272439, -0.019277854705695367, -0.02658087131992771, -0.00978884329101783,
        0.07376665237111964, -0.01531869530770809, -0.010863894762512613, -0.02820270302754813,
        0.10054048228475457, 0.05125242184150428, 0.017948718470622214, 0.00044688490615550375,
        -0.06469750401882639, 0.03302919629026223, -0.01830729207801642, 0.09335005997828466, 0.055825588885324996,
        0.04048673816925466;
    p.w.resize(6);
    p.w << 466.04568187013115, 150.22222083708277, 305.2805463161038, -21.05758470995449, 69.31545037615388,
        78.34431713807439;
    p.t_min.setConstant(7, 1.0);
    p.t_max.setConstant(7, 540.0);
    p.t_max[2] = 1e12;
    p.cost.resize(7);
    p.cost << 1.501411376441202, 0.7204642843770718, 0.7503280914163892, 1.9590314762401633, 1.976757346132863,
        1.9807604856081114, 1.6836926374700547;
    for (Method method : {Method::AUTO, Method::SIMPLEX, Method::INTERVAL, Method::MIN_NORM, Method::MAX_MARGIN}) {
        const Result r = solve(p, method);
        EXPECT_EQ(r.status, Status::INFEASIBLE) << method_name(method);
        EXPECT_GT(r.info.certificate_gap, 1e-4) << method_name(method);
        ASSERT_EQ(r.certificate.size(), 6);
        EXPECT_GT(certify_infeasible(p, r.certificate.data()), 0.0) << method_name(method);
    }
    // The simplex's own vector does not prove it; sharpened, it does.
    Tensions T(7);
    const Answer lp = simplex::solve(p, T);
    ASSERT_EQ(lp.status, Status::INFEASIBLE);
    ASSERT_TRUE(lp.has_certificate);
    EXPECT_LE(certify_infeasible(p, lp.certificate), 0.0);
    double y[kMaxDof];
    EXPECT_GT(sharpen_certificate(p, lp.certificate, y), 1e-4);
}

// The per-side rounding bound and the sharpening never prove a feasible problem infeasible: random
// problems with T0 partly on its limits and one limit raised to 1e12, against the Farkas vectors of
// their twins pushed slightly out of reach (the nearest a wrong proof can come) and random vectors.
TEST(Farkas, NoCertificateSharpenedOrNotProvesAFeasibleProblem) {
    std::mt19937 rng(2016);
    std::uniform_real_distribution<double> uniform;
    std::normal_distribution<double> normal;
    int twins_infeasible = 0;
    for (int k = 0; k < 3000; ++k) {
        const int n = k % 3 == 0 ? 2 : k % 3 == 1 ? 3 : 6, m = n + 1 + k % 3;
        Problem p = random_problem(rng, n, m, 0.0, true);
        p.t_max[k % m] = 1e12;
        Problem twin = p;
        Wrench d(n);
        for (int i = 0; i < n; ++i) d[i] = normal(rng);
        twin.w += d.normalized() * std::pow(10.0, -14.0 + 12.0 * uniform(rng)) * p.w.cwiseAbs().maxCoeff();
        const Result r = solve(twin, Method::SIMPLEX);
        double y[kMaxDof], sharp[kMaxDof];
        if (r.status == Status::INFEASIBLE) {
            ++twins_infeasible;
            for (int i = 0; i < n; ++i) y[i] = r.certificate[i];
            EXPECT_GT(certify_infeasible(twin, y), 0.0);  // the certificate INFEASIBLE carries
        } else {
            for (int i = 0; i < n; ++i) y[i] = normal(rng);
        }
        EXPECT_FALSE(certify_infeasible(p, y) > 0.0) << "problem " << k;
        EXPECT_FALSE(sharpen_certificate(p, y, sharp) > 0.0) << "problem " << k;
    }
    EXPECT_GT(twins_infeasible, 100);  // the twins test something (186 of 3000)
}

TEST(WideLimits, FatPolygonsSolveExactly) {
    // Issue 9, item 2: feasible problems that the wide limit used to turn into NUMERICAL_ERROR.
    for (double wx : {0.0, 30.0}) {
        const double wy = wx == 0.0 ? -100.0 : 20.0;
        const Result lp = solve(wide_square(wx, wy), Method::OUYANG_SHANG);
        ASSERT_EQ(lp.status, Status::OPTIMAL);
        for (Method method : kRedundancyTwo) {
            const Problem p = wide_square(wx, wy);
            const Result r = solve(p, method);
            ASSERT_TRUE(succeeded(r.status)) << method_name(method);
            for (int j = 0; j < 4; ++j) {
                EXPECT_GE(r.tensions[j], p.t_min[j]);
                EXPECT_LE(r.tensions[j], p.t_max[j]);
            }
            EXPECT_TRUE(balances_within_limits(p, r.tensions)) << method_name(method);
            if (method == Method::SIMPLEX) EXPECT_NEAR(r.objective, lp.objective, 1e-9 * lp.objective);
            if (method == Method::MIN_NORM) EXPECT_NEAR(r.objective, lp.objective, 1e-6 * lp.objective);  // all at t_min
        }
    }
}

// Found by test_trust at --count-scale 10 --seed 11: a polygon 1e11 N across that meets its bounding
// box only at corners, so that the Theorem 1 point lies on an edge near the lower limits (as the
// paper's Theorem 1 allows) and rounding (1e-5 N at that size) put it outside: NUMERICAL_ERROR at a
// clearly feasible pose. The plane's tests count the rounding of their terms (Reduced::excess), and
// the tensions of a point on a side are set onto that side's limit (Reduced::tensions).
TEST(WideLimits, TheTheorem1PointOfAHugePolygonIsFeasible) {
    Problem p;
    p.A.resize(2, 4);
    p.A << 0.3451217027592506, -0.8002425825163705, 1.1065275266223715, 0.7442199787003255, -1.542944991280313,
        -0.1749402892558893, 0.23581480946394032, 0.7165439989220419;
    p.w.resize(2);
    p.w << 16.578854923276467, -7.058118998513093;
    p.t_min.resize(4);
    p.t_min << 5.778498719354156, 1.829814406743916, 9.748090542240595, 8.719231858994522;
    p.t_max.setConstant(4, 363097788161.2159);
    p.cost.setOnes(4);
    const Result r = solve(p, Method::FEASIBLE_CENTER);
    ASSERT_EQ(r.status, Status::FEASIBLE);
    EXPECT_TRUE(balances_within_limits(p, r.tensions));
    EXPECT_EQ(r.tensions[2], p.t_min[2]);  // the edge the centre lies on
    for (int j : {0, 1, 3}) EXPECT_GT(r.tensions[j], 1e10);
}

// Found by test_trust at --count-scale 5 --seed 12 (wide-limits[112]): limits of 6.2e9 N, the
// Theorem 1 point on cable 2's lower-limit line with the free cables at ~3e9 N, where their terms
// round by ~1e-7 N and τ of that limit is 1e-9 N: the point missed the widened strips, the exact
// fallback found no better, and the answer was NUMERICAL_ERROR at a pose with s* = 7.5e8 N.
TEST(WideLimits, TheTheorem1PointOnASmallLimitFarOutIsFeasible) {
    Problem p;
    p.A.resize(3, 5);
    p.A << 0.4228970597570916, 0.9951102670812028, 2.789462902792779, -2.1557149069467307, -0.17325232229852633,
        -1.3489652437219861, 0.6459104034402426, 1.9609962207303928, 0.7330352037310969, 1.292554549665993,
        0.18454158249879044, 0.02685148260839291, -0.7122967164449251, 0.028031660030113068, -0.8852517795683941;
    p.w.resize(3);
    p.w << -1.510754214042649, 16.701550982773014, -9.452790426622082;
    p.t_min.resize(5);
    p.t_min << 9.780251393412469, 2.531093493262232, 4.998780877227066, 7.900910418877563, 9.130966455446629;
    p.t_max.setConstant(5, 6197312228.591229);
    p.cost.setOnes(5);
    const Result r = solve(p, Method::FEASIBLE_CENTER);
    ASSERT_EQ(r.status, Status::FEASIBLE);
    EXPECT_TRUE(balances_within_limits(p, r.tensions));
    EXPECT_EQ(r.tensions[2], p.t_min[2]);
    for (int j : {0, 1, 3, 4}) EXPECT_GT(r.tensions[j], 1e8);
}

// Found by test_trust at --count-scale 10 --seed 11 (degenerate[27]): four lines through the optimal
// vertex, the cost on one cable only. The plane held two other cables on their limits and computed
// the cost-carrying one with the reduction's rounding at cond(A) = 5.4e3: T_0 = 1 + 1.17e-9, the
// objective 1.2e-9 (relative) above the LP's. A degenerate vertex is now the simplex's answer.
TEST(DegenerateVertex, CostsNothingOverTheLP) {
    Problem p;
    p.A.resize(2, 4);
    p.A << 0.25749450946558955, 1.0374509538060905, 0.4652471903807696, -0.5291750624324826, -0.245972313096094,
        -0.9919420308406267, -0.4445293224652995, 0.506210891105655;
    p.w.resize(2);
    p.w << -283.9943410598881, 271.67143753065164;
    p.t_min.setConstant(4, 1.0);
    p.t_max.setConstant(4, 540.0);
    p.cost.setZero(4);
    p.cost[0] = 1.3024842569645991;
    for (Method method : {Method::OUYANG_SHANG, Method::AUTO, Method::SIMPLEX}) {
        const Result r = solve(p, method);
        ASSERT_EQ(r.status, Status::OPTIMAL) << method_name(method);
        EXPECT_TRUE(balances_within_limits(p, r.tensions)) << method_name(method);
        // The optimum holds cable 0 on its lower limit (HiGHS: c^T T = 1.3024842569645991).
        EXPECT_LE(std::fabs(r.objective - p.cost[0]), 1e-12 * p.cost[0]) << method_name(method);
    }
}

TEST(WideLimits, MaxMarginIsNotFooledByTheHugeLimit) {
    // Issue 9, item 1: a wrong OPTIMAL (35.76 instead of 39.75) with t_max[0] = 1e12.
    Problem p;
    p.A.resize(3, 5);
    p.A << 1.55, 0.55, -0.51, -0.18, 0.54, 1.94, -0.27, -0.24, 1.0, -0.89, -0.29, 0.88, 0.58, 0.09, 0.67;
    p.w.resize(3);
    p.w << 164.336, 143.684, 107.165;
    p.t_min.setConstant(5, 1.0);
    p.t_max.setConstant(5, 100.0);
    p.cost.setOnes(5);
    const Result bounded = [&] { Problem q = p; q.t_max[0] = 1e4; return solve(q, Method::MAX_MARGIN); }();
    p.t_max[0] = 1e12;
    const Result wide = solve(p, Method::MAX_MARGIN);
    ASSERT_EQ(bounded.status, Status::OPTIMAL);
    ASSERT_EQ(wide.status, Status::OPTIMAL);
    EXPECT_NEAR(bounded.margin, 39.7485633484, 1e-8);
    EXPECT_NEAR(wide.margin, bounded.margin, 1e-9 * bounded.margin);
}

TEST(IllConditioned, IsSaidRatherThanGuessed) {
    // A feasible set that is a single point, fixed by a null-space slope of 1.6e-7 at tensions of
    // 1e11 N (a fuzzer finding): the rounding of B⁻¹w moves the point by more than τ.
    Problem p;
    p.A.resize(3, 4);
    p.A << 41207031250000, 5019531250000, -90558593750000, 5020033203125, -112070312500000, 17527343750000,
        -94488281250000, 17529096484375, -70683593750000, 48824218750000, 82226562500000, 48829201171875;
    p.w.resize(3);
    p.w << -9.9340440756595075e+24, -1.2747670527165938e+25, 3.6939615276626735e+25;
    p.t_min.resize(4);
    p.t_min << 59769531250, 246449218750, 65402343750, 143582031250;
    p.t_max.resize(4);
    p.t_max << 226789062500, 372937500000, 170000000000, 200761718750;
    p.cost.setOnes(4);
    for (Method method : {Method::SIMPLEX, Method::INTERVAL, Method::MIN_NORM, Method::MAX_MARGIN}) {
        const Result r = solve(p, method);
        // Never INFEASIBLE (tensions exist); a success checks out, anything else is ILL_CONDITIONED.
        EXPECT_NE(r.status, Status::INFEASIBLE) << method_name(method);
        if (!succeeded(r.status)) {
            EXPECT_EQ(r.status, Status::ILL_CONDITIONED) << method_name(method);
            EXPECT_TRUE(std::isnan(r.tensions[0]));
        }
    }
}
