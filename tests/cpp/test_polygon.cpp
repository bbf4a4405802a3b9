// The feasible polygon (r = 2) against hand-made cases and an independent vertex enumeration, and
// the centroid method built on it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "problems.hpp"
#include "taut/taut.hpp"

using namespace taut;

namespace {

using taut_test::square_point_mass;

FeasiblePolygon polygon_of(const Problem& p, ouyang_shang::Reduced& red) {
    EXPECT_EQ(ouyang_shang::reduce(p, red), Status::OPTIMAL);
    FeasiblePolygon poly;
    polygon::build(red, poly);
    return poly;
}

struct Point { double x, y; };

// Every feasible intersection of two strip lines, deduplicated and sorted counter-clockwise
// around their mean: the polygon's vertices, found without clipping.
std::vector<Point> enumerated_vertices(const ouyang_shang::Reduced& red) {
    std::vector<Point> pts;
    for (int i = 0; i < red.m; ++i)
        for (int j = i + 1; j < red.m; ++j) {
            const double D = red.a[i] * red.b[j] - red.b[i] * red.a[j];
            if (std::fabs(D) < 1e-12) continue;
            for (double si : {red.lo[i], red.hi[i]})
                for (double sj : {red.lo[j], red.hi[j]}) {
                    const Point q{(si * red.b[j] - red.b[i] * sj) / D, (red.a[i] * sj - si * red.a[j]) / D};
                    if (red.violation(q.x, q.y) > 1e-9) continue;
                    bool seen = false;
                    for (const Point& o : pts) seen = seen || std::hypot(o.x - q.x, o.y - q.y) < 1e-7;
                    if (!seen) pts.push_back(q);
                }
        }
    double mx = 0, my = 0;
    for (const Point& q : pts) { mx += q.x; my += q.y; }
    mx /= pts.size(); my /= pts.size();
    std::sort(pts.begin(), pts.end(), [&](const Point& a, const Point& b) {
        return std::atan2(a.y - my, a.x - mx) < std::atan2(b.y - my, b.x - mx);
    });
    return pts;
}

}  // namespace

TEST(Polygon, SquarePointMassAtRestIsTheWholeBox) {
    ouyang_shang::Reduced red;
    const FeasiblePolygon poly = polygon_of(square_point_mass(0, 0), red);
    ASSERT_EQ(poly.kind, PolygonKind::POLYGON);
    EXPECT_EQ(poly.count, 4);
    EXPECT_NEAR(poly.area, 99.0 * 99.0, 1e-9);
    EXPECT_NEAR(poly.centroid[0], 50.5, 1e-12);
    EXPECT_NEAR(poly.centroid[1], 50.5, 1e-12);
}

TEST(Polygon, FixedCableMakesASegmentTwoMakeAPoint) {
    Problem p = square_point_mass(0, 0);
    p.t_min[0] = p.t_max[0] = 30.0;
    ouyang_shang::Reduced red;
    FeasiblePolygon poly = polygon_of(p, red);
    ASSERT_EQ(poly.kind, PolygonKind::SEGMENT);
    ASSERT_EQ(poly.count, 2);
    EXPECT_EQ(poly.area, 0.0);
    // T1 = T3 = 30 along it, and T2 = T4 runs over [1, 100] (to within the relaxation of a sliver,
    // kRelaxation · 1e-10 · 100 N).
    double t2[2];
    for (int k = 0; k < 2; ++k) {
        EXPECT_NEAR(red.tension(0, poly.x[k], poly.y[k]), 30.0, 1e-8);
        EXPECT_NEAR(red.tension(2, poly.x[k], poly.y[k]), 30.0, 1e-8);
        t2[k] = red.tension(1, poly.x[k], poly.y[k]);
    }
    EXPECT_NEAR(std::min(t2[0], t2[1]), 1.0, 1e-8);
    EXPECT_NEAR(std::max(t2[0], t2[1]), 100.0, 1e-8);
    EXPECT_NEAR(red.tension(1, poly.centroid[0], poly.centroid[1]), 50.5, 1e-8);

    p.t_min[1] = p.t_max[1] = 40.0;
    poly = polygon_of(p, red);
    ASSERT_EQ(poly.kind, PolygonKind::POINT);
    EXPECT_NEAR(red.tension(1, poly.x[0], poly.y[0]), 40.0, 1e-8);
    EXPECT_NEAR(red.tension(3, poly.x[0], poly.y[0]), 40.0, 1e-8);
    // The methods on a point all answer it.
    for (Method method : {Method::CENTROID, Method::MIN_NORM, Method::MAX_MARGIN, Method::OUYANG_SHANG}) {
        const Result r = solve(p, method);
        ASSERT_TRUE(succeeded(r.status)) << method_name(method);
        EXPECT_NEAR(r.tensions[1], 40.0, 1e-8) << method_name(method);
    }
}

TEST(Polygon, OverloadIsEmpty) {
    ouyang_shang::Reduced red;
    EXPECT_EQ(polygon_of(square_point_mass(0, 1000), red).kind, PolygonKind::EMPTY);
    EXPECT_EQ(solve(square_point_mass(0, 1000), Method::CENTROID).status, Status::INFEASIBLE);
}

TEST(Polygon, VerticesMatchAnIndependentEnumeration) {
    std::mt19937 rng(5);
    int compared = 0;
    for (int trial = 0; trial < 400; ++trial) {
        const int n = 2 + trial % 5;
        const Problem p = taut_test::random_problem(rng, n, n + 2);
        ouyang_shang::Reduced red;
        const FeasiblePolygon poly = polygon_of(p, red);
        ASSERT_NE(poly.kind, PolygonKind::EMPTY);  // random_problem is feasible
        if (poly.kind != PolygonKind::POLYGON) continue;
        const std::vector<Point> expected = enumerated_vertices(red);
        ASSERT_EQ(poly.count, static_cast<int>(expected.size())) << "trial " << trial;
        // Same cyclic order: find the first expected vertex among the polygon's, then walk both.
        int start = -1;
        for (int k = 0; k < poly.count; ++k)
            if (std::hypot(poly.x[k] - expected[0].x, poly.y[k] - expected[0].y) < 1e-7) start = k;
        ASSERT_GE(start, 0);
        for (int k = 0; k < poly.count; ++k) {
            const int i = (start + k) % poly.count;
            EXPECT_NEAR(poly.x[i], expected[k].x, 1e-7);
            EXPECT_NEAR(poly.y[i], expected[k].y, 1e-7);
        }
        EXPECT_GT(poly.area, 0.0);  // counter-clockwise
        // The area centroid lies inside and the LP optimum is the best vertex.
        EXPECT_TRUE(red.contains(poly.centroid[0], poly.centroid[1]));
        double best = INFINITY;
        for (const Point& v : expected) best = std::min(best, red.lambda[0] * v.x + red.lambda[1] * v.y);
        const Result lp = solve(p, Method::OUYANG_SHANG);
        ASSERT_EQ(lp.status, Status::OPTIMAL);
        EXPECT_NEAR(lp.objective, red.h + best, 1e-8 * (1.0 + std::fabs(lp.objective)));
        ++compared;
    }
    EXPECT_GT(compared, 300);
}

TEST(Polygon, CentroidTensionsDoNotDependOnTheFreeCables) {
    std::mt19937 rng(11);
    for (int trial = 0; trial < 100; ++trial) {
        Problem p = taut_test::random_problem(rng, 3, 5);
        const Result def = solve(p, Method::CENTROID);
        ASSERT_EQ(def.status, Status::FEASIBLE);
        // Another pair of free cables whose A₁ is invertible.
        for (int f0 = 0; f0 < 5; ++f0)
            for (int f1 = f0 + 1; f1 < 5; ++f1) {
                const int preferred[2] = {f0, f1};
                ouyang_shang::Reduced red;
                ASSERT_EQ(ouyang_shang::reduce(p, red, preferred), Status::OPTIMAL);
                if (red.free_cables[0] != f0 || red.free_cables[1] != f1) continue;  // kept the default
                FeasiblePolygon poly;
                polygon::build(red, poly);
                for (int j = 0; j < 5; ++j)
                    EXPECT_NEAR(red.tension(j, poly.centroid[0], poly.centroid[1]), def.tensions[j], 1e-8);
            }
    }
}

TEST(Polygon, PreferredFreeCablesAreKeptWhileWellConditioned) {
    std::mt19937 rng(3);
    for (int trial = 0; trial < 50; ++trial) {
        Problem p = taut_test::random_problem(rng, 4, 6);
        ouyang_shang::Reduced def, kept;
        ASSERT_EQ(ouyang_shang::reduce(p, def), Status::OPTIMAL);
        // The default's own choice is kept as it is.
        ASSERT_EQ(ouyang_shang::reduce(p, kept, def.free_cables), Status::OPTIMAL);
        EXPECT_EQ(kept.free_cables[0], def.free_cables[0]);
        EXPECT_EQ(kept.free_cables[1], def.free_cables[1]);
        // Every preferred pair is either kept or replaced by the default, never anything else.
        for (int f0 = 0; f0 < 6; ++f0)
            for (int f1 = f0 + 1; f1 < 6; ++f1) {
                const int preferred[2] = {f1, f0};
                ASSERT_EQ(ouyang_shang::reduce(p, kept, preferred), Status::OPTIMAL);
                const bool is_preferred = kept.free_cables[0] == f0 && kept.free_cables[1] == f1;
                const bool is_default = kept.free_cables[0] == def.free_cables[0] && kept.free_cables[1] == def.free_cables[1];
                EXPECT_TRUE(is_preferred || is_default);
                // Through solve(): the min-norm tensions do not depend on the choice.
                p.preferred_free_cables[0] = f0;
                p.preferred_free_cables[1] = f1;
                const Result a = solve(p, Method::MIN_NORM);
                p.preferred_free_cables[0] = p.preferred_free_cables[1] = -1;
                const Result b = solve(p, Method::MIN_NORM);
                ASSERT_EQ(a.status, Status::OPTIMAL);
                EXPECT_EQ(a.free_cables[0], kept.free_cables[0]);
                for (int j = 0; j < 6; ++j) EXPECT_NEAR(a.tensions[j], b.tensions[j], 1e-8);
            }
    }
    Problem p = square_point_mass(0, 0);
    p.preferred_free_cables[0] = p.preferred_free_cables[1] = 2;
    EXPECT_EQ(check_problem(p).error, InputError::BAD_INDEX);
}
