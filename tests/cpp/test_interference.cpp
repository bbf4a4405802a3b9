// Interference (interference.hpp): segment distances against a dense sampling of both segments
// refined near the minimum, the degenerate cases by hand, a hand-built crossing, the platform body.
#include <gtest/gtest.h>

#include "problems.hpp"
#include "taut/taut.hpp"

#include <cmath>
#include <algorithm>
#include <random>
#include <vector>

using namespace taut;

namespace {

// min |X(s) − Y(t)| without the closed form: a dense grid (an upper bound), then a nested
// golden-section search over s and, for each s, over t. The distance is convex in (s, t), and so is
// its minimum over t as a function of s, so the nested search converges to the global minimum; the
// ends 0 and 1 are tried as well, since the minimiser is often there and the search only nears it.
double sampled_distance(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c,
                        const Eigen::Vector3d& d) {
    const auto f = [&](double s, double t) { return (a + s * (b - a) - c - t * (d - c)).norm(); };
    double grid = INFINITY;
    const int n = 40;
    for (int i = 0; i <= n; ++i)
        for (int j = 0; j <= n; ++j) grid = std::min(grid, f(double(i) / n, double(j) / n));
    const auto minimum = [](auto&& g) {  // min of a convex g on [0, 1]
        const double r = (std::sqrt(5.0) - 1.0) / 2.0;
        double lo = 0.0, hi = 1.0, x1 = hi - r * (hi - lo), x2 = lo + r * (hi - lo), f1 = g(x1), f2 = g(x2);
        for (int k = 0; k < 60; ++k) {  // 0.618^60 ≈ 3e-13 of the segment
            if (f1 <= f2) { hi = x2; x2 = x1; f2 = f1; x1 = hi - r * (hi - lo); f1 = g(x1); }
            else { lo = x1; x1 = x2; f1 = f2; x2 = lo + r * (hi - lo); f2 = g(x2); }
        }
        return std::min(std::min(g(0.5 * (lo + hi)), g(0.0)), g(1.0));
    };
    const double refined = minimum([&](double s) { return minimum([&](double t) { return f(s, t); }); });
    EXPECT_LE(refined, grid + 1e-12);
    return std::min(refined, grid);
}

}  // namespace

TEST(Interference, SegmentDistanceMatchesSampling) {
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    const auto point = [&] { return Eigen::Vector3d(u(rng), u(rng), u(rng)); };
    for (int trial = 0; trial < 2000; ++trial) {
        Eigen::Vector3d a = point(), b = point(), c = point(), d = point();
        switch (trial % 5) {
            case 1: d = c + 0.7 * (b - a); break;          // parallel
            case 2: b = a; break;                          // a point and a segment
            case 3: b = a; d = c; break;                   // two points
            case 4: c = a + 0.3 * (b - a) + 1e-3 * point(); d = a + 1.4 * (b - a); break;  // nearly collinear
            default: break;
        }
        const SegmentDistance got = segment_distance(a, b, c, d);
        const double expected = sampled_distance(a, b, c, d);
        EXPECT_NEAR(got.distance, expected, 1e-9) << "trial " << trial;
        EXPECT_LE(got.distance, expected + 1e-15);
        // the closest points are on the segments and at that distance
        ASSERT_GE(got.s, 0.0); ASSERT_LE(got.s, 1.0); ASSERT_GE(got.t, 0.0); ASSERT_LE(got.t, 1.0);
        EXPECT_NEAR((a + got.s * (b - a) - c - got.t * (d - c)).norm(), got.distance, 1e-15);
    }
}

TEST(Interference, DegenerateCasesByHand) {
    const Eigen::Vector3d o = Eigen::Vector3d::Zero(), x = Eigen::Vector3d::UnitX(), y = Eigen::Vector3d::UnitY();
    EXPECT_DOUBLE_EQ(segment_distance(o, x, y, x + y).distance, 1.0);                    // parallel, overlapping
    EXPECT_DOUBLE_EQ(segment_distance(o, x, 3 * x + y, 4 * x + y).distance, std::sqrt(5.0));  // parallel, apart
    EXPECT_DOUBLE_EQ(segment_distance(o, x, 2 * x, 3 * x).distance, 1.0);                // collinear
    EXPECT_DOUBLE_EQ(segment_distance(o, x, 0.5 * x, 3 * x).distance, 0.0);              // collinear, overlapping
    EXPECT_DOUBLE_EQ(segment_distance(o, o, y, y).distance, 1.0);                        // two points
    EXPECT_DOUBLE_EQ(segment_distance(0.5 * x + y, 0.5 * x + y, o, x).distance, 1.0);    // point over a segment
    EXPECT_DOUBLE_EQ(segment_distance(o, x, 0.5 * x - y, 0.5 * x + y).distance, 0.0);    // crossing
    const SegmentDistance skew = segment_distance(o, 2 * x, x - y + 0.25 * Eigen::Vector3d::UnitZ(),
                                                  x + y + 0.25 * Eigen::Vector3d::UnitZ());
    EXPECT_DOUBLE_EQ(skew.distance, 0.25);
    EXPECT_DOUBLE_EQ(skew.s, 0.5);
    EXPECT_DOUBLE_EQ(skew.t, 0.5);
}

TEST(Interference, CrossingCablesAreFoundWithTheirPair) {
    // The paper's robot with the attachments of cables 0 and 1 swapped: at the centre both run in the
    // vertical plane through the z axis and the platform's (−, −) corner, from the frame's (0, 0, 0)
    // and (0, 0, 1) to the platform's upper and lower corner: they cross.
    Geometry g = taut_test::paper_geometry();
    const Eigen::Vector3d a0 = g.attachments.col(0);
    g.attachments.col(0) = g.attachments.col(1);
    g.attachments.col(1) = a0;
    InterferenceQuery q;
    q.geometry = g;
    q.diameter = 0.004;
    skip_shared_ends(q);
    InterferenceReport report;
    interference(q, Eigen::Vector3d::Constant(0.5), Eigen::Matrix3d::Identity(), report);
    EXPECT_EQ(report.kind, InterferenceKind::CABLE_CABLE);
    EXPECT_EQ(report.cable_a, 0);
    EXPECT_EQ(report.cable_b, 1);
    EXPECT_EQ(report.cable_pairs, 1);
    EXPECT_NEAR(report.distances[pair_index(0, 1, 8)], 0.0, 1e-15);
    // The straight pairing at the same pose: no pair closer than 4 mm.
    q.geometry = taut_test::paper_geometry();
    skip_shared_ends(q);
    interference(q, Eigen::Vector3d::Constant(0.5), Eigen::Matrix3d::Identity(), report);
    EXPECT_EQ(report.kind, InterferenceKind::NONE);
    EXPECT_GT(report.clearance, 0.004);
}

TEST(Interference, CablesThroughThePlatformBody) {
    // The paper's block as its body: six faces of the 0.3 × 0.2 × 0.1 m box.
    PlatformShape box;
    const double half[3] = {0.15, 0.1, 0.05};
    for (int axis = 0; axis < 3; ++axis)
        for (int sign : {-1, 1}) {
            box.normals[box.n_faces] = sign * Eigen::Vector3d::Unit(axis);
            box.offsets[box.n_faces++] = half[axis];
        }
    const Eigen::Vector3d corner(0.15, 0.1, 0.05);
    EXPECT_FALSE(segment_enters(box, corner, corner + Eigen::Vector3d(1, 1, 1)));   // leaves outwards
    EXPECT_TRUE(segment_enters(box, corner, corner - Eigen::Vector3d(1, 0.5, 0.2)));  // through the block
    EXPECT_FALSE(segment_enters(box, corner, corner - Eigen::Vector3d(1, 0, 0)));   // along an edge: touching
    EXPECT_FALSE(segment_enters(box, corner, Eigen::Vector3d(-0.15, 0.1, 1)));      // over the top face's edge
    // A plate z = 0 spanning the block's outline: crossing it counts, leaving from its edge does not.
    PlatformShape plate = box;
    plate.n_faces = 4;
    plate.flat = true;
    EXPECT_TRUE(segment_enters(plate, Eigen::Vector3d(0, 0, -1), Eigen::Vector3d(0, 0, 1)));
    EXPECT_FALSE(segment_enters(plate, Eigen::Vector3d(0.2, 0, -1), Eigen::Vector3d(0.2, 0, 1)));
    EXPECT_FALSE(segment_enters(plate, Eigen::Vector3d(0.15, 0.1, 0), Eigen::Vector3d(1, 1, 0.01)));
    EXPECT_TRUE(segment_enters(plate, Eigen::Vector3d(0.15, 0.1, 0), Eigen::Vector3d(-1, 0, 0)));  // in its plane, over it

    // Turned far enough, a cable of the paper's robot runs through its own block.
    InterferenceQuery q;
    q.geometry = taut_test::paper_geometry();
    q.shape = &box;
    skip_shared_ends(q);
    InterferenceReport report;
    interference(q, Eigen::Vector3d::Constant(0.5), Eigen::Matrix3d::Identity(), report);
    EXPECT_EQ(report.platform_cables, 0u);
    // Half a turn about (1, −1, 0) sends the direction from the centre to anchor 0 onto the block's
    // diagonal towards corner 7: cable 0 leaves its corner into the block.
    const Eigen::Matrix3d half_turn =
        Eigen::AngleAxisd(3.14159265358979323846, Eigen::Vector3d(1, -1, 0).normalized()).toRotationMatrix();
    interference(q, Eigen::Vector3d::Constant(0.5), half_turn, report);
    EXPECT_TRUE(report.platform_cables & 1u);
    EXPECT_TRUE(report.kind == InterferenceKind::CABLE_PLATFORM || report.kind == InterferenceKind::CABLE_CABLE);
}

TEST(Interference, SweepMatchesOnePoseAtATime) {
    InterferenceQuery q;
    q.geometry = taut_test::paper_geometry();
    skip_shared_ends(q);
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> u(0.2, 0.8), angle(-1.2, 1.2);
    const int k = 300, n_orient = 3;
    std::vector<double> positions(3 * k), rotations(9 * n_orient);
    for (double& x : positions) x = u(rng);
    for (int o = 0; o < n_orient; ++o) {
        const Eigen::Matrix3d R = rotation_zyx(angle(rng), angle(rng), angle(rng));
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j) rotations[9 * o + 3 * i + j] = R(i, j);
    }
    std::vector<int> kind(k), which(k), a(k), b(k);
    std::vector<double> clearance(k);
    const InterferenceSweepOutput out{kind.data(), which.data(), a.data(), b.data(), clearance.data()};
    q.diameter = 0.0;  // first the clearances; then a diameter that about half the positions exceed
    interference_sweep(q, k, positions.data(), n_orient, rotations.data(), 2, out);
    std::vector<double> sorted = clearance;
    std::nth_element(sorted.begin(), sorted.begin() + k / 2, sorted.end());
    q.diameter = sorted[k / 2];
    interference_sweep(q, k, positions.data(), n_orient, rotations.data(), 2, out);
    int interfering = 0;
    for (int s = 0; s < k; ++s) {
        const Eigen::Vector3d p(positions[3 * s], positions[3 * s + 1], positions[3 * s + 2]);
        double smallest = INFINITY;
        int first = -1;
        InterferenceReport report;
        for (int o = 0; o < n_orient; ++o) {
            interference(q, p, Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(&rotations[9 * o]), report);
            smallest = std::min(smallest, report.clearance);
            if (first < 0 && report.kind != InterferenceKind::NONE) first = o;
        }
        EXPECT_EQ(which[s], first);
        EXPECT_EQ(clearance[s], smallest);
        EXPECT_EQ(kind[s] != 0, first >= 0);
        interfering += first >= 0;
    }
    EXPECT_GT(interfering, 0);  // the set is not trivially free
    EXPECT_LT(interfering, k);
}
