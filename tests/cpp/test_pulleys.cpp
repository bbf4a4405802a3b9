// Swivelling pulleys in the C++ core: the structure matrix is minus the gradient of the cable
// lengths (finite differences, translation and small rotations exp([δθ]×)·R), the tangent point's
// defining properties, and no heap on the pulley path (Eigen's guard: heap_guard.hpp).
#include <gtest/gtest.h>

#include "heap_guard.hpp"
#include "taut/taut.hpp"

#include <Eigen/Geometry>

#include <cmath>
#include <random>

using namespace taut;

namespace {

constexpr double kPi = 3.14159265358979323846;

// CAROCA's frame (CASPR, cable set with_rotating_pulleys): eight pulleys of radius 0.045 m whose
// cables enter along +z at these points.
Geometry caroca_with_pulleys() {
    Geometry g;
    g.kind = PlatformKind::SPATIAL;
    g.anchors.resize(3, 8);
    g.anchors << 1.659, 1.350, -1.350, -1.659, -1.659, -1.350, 1.359, 1.659,
                 -2.850, -3.159, -3.159, -2.850, 2.850, 3.159, 3.159, 2.850,
                 3.221, 3.221, 3.221, 3.221, 3.221, 3.221, 3.221, 3.221;
    g.attachments.resize(3, 8);
    g.attachments << 0.16, -0.13, 0.13, -0.16, -0.16, 0.13, -0.13, 0.16,
                     0.14, -0.21, -0.21, 0.14, -0.14, 0.21, 0.21, -0.14,
                     0.105, -0.105, 0.105, -0.105, 0.105, -0.105, 0.105, -0.105;
    g.has_pulleys = true;
    for (int i = 0; i < 8; ++i) g.pulleys[i] = Pulley{Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitX(), 0.045};
    return g;
}

Eigen::VectorXd lengths(const Geometry& g, const Eigen::Vector3d& p, const Eigen::Matrix3d& R) {
    CableLengths out;
    EXPECT_EQ(cable_lengths(g, p, R, out), -1);
    return out;
}

void expect_gradient(const Geometry& g, const Eigen::Vector3d& p, const Eigen::Matrix3d& R) {
    StructureMatrix A;
    ASSERT_EQ(structure_matrix(g, p, R, A), -1);
    const double h = 1e-6;
    Eigen::MatrixXd fd(6, g.n_cables());
    for (int j = 0; j < 3; ++j) {
        const Eigen::Vector3d step = h * Eigen::Vector3d::Unit(j);
        fd.row(j) = -(lengths(g, p + step, R) - lengths(g, p - step, R)).transpose() / (2 * h);
        const Eigen::Matrix3d turn = Eigen::AngleAxisd(h, Eigen::Vector3d::Unit(j)).toRotationMatrix();
        fd.row(3 + j) = -(lengths(g, p, turn * R) - lengths(g, p, turn.transpose() * R)).transpose() / (2 * h);
    }
    for (int i = 0; i < g.n_cables(); ++i) {
        const double scale = A.col(i).cwiseAbs().maxCoeff();
        EXPECT_LE((fd.col(i) - A.col(i)).cwiseAbs().maxCoeff() / scale, 1e-6) << "cable " << i;
    }
}

}  // namespace

TEST(Pulleys, WithoutPulleysTheLengthIsTheAnchorDistance) {
    Geometry g = caroca_with_pulleys();
    g.has_pulleys = false;
    const Eigen::Vector3d p(0.2, -0.1, 1.4);
    const Eigen::Matrix3d R = rotation_zyx(0.05, 0.1, -0.2);
    CableLengths L;
    ASSERT_EQ(cable_lengths(g, p, R, L), -1);
    for (int i = 0; i < 8; ++i)
        EXPECT_DOUBLE_EQ(L[i], (g.anchors.col(i) - p - R * g.attachments.col(i)).norm());
    expect_gradient(g, p, R);
}

TEST(Pulleys, StructureMatrixIsMinusTheLengthGradient) {
    const Geometry g = caroca_with_pulleys();
    std::mt19937 gen(7);
    std::uniform_real_distribution<double> x(-1.0, 1.0), z(0.5, 2.5), angle(-0.2, 0.2);
    for (int k = 0; k < 50; ++k) {
        const Eigen::Vector3d p(x(gen), x(gen), z(gen));
        expect_gradient(g, p, rotation_zyx(angle(gen), angle(gen), angle(gen)));
    }
}

TEST(Pulleys, TangentPointProperties) {
    const Geometry g = caroca_with_pulleys();
    const Eigen::Vector3d p(0.3, -0.4, 1.2);
    const Eigen::Matrix3d R = rotation_zyx(0.1, -0.05, 0.02);
    CableRun run;
    for (int i = 0; i < 8; ++i) {
        ASSERT_TRUE(cable_run(g, i, p, R, run));
        const Eigen::Vector3d B = p + R * g.attachments.col(i);
        EXPECT_NEAR((run.center - g.anchors.col(i)).norm(), 0.045, 1e-14);
        EXPECT_NEAR((run.exit_point - run.center).norm(), 0.045, 1e-14);
        EXPECT_NEAR((run.exit_point - run.center).dot(B - run.exit_point), 0.0, 1e-14);
        EXPECT_NEAR(run.length, 0.045 * run.wrap_angle + (B - run.exit_point).norm(), 1e-14);
        // a platform below the pulleys: the cable turns down by more than a quarter turn
        EXPECT_GT(run.wrap_angle, kPi / 2);
        EXPECT_LT(run.wrap_angle, kPi);
    }
}

TEST(Pulleys, DegeneratePosesReportTheCable) {
    Geometry g = caroca_with_pulleys();
    StructureMatrix A;
    // the platform point of cable 2 on its pulley's swivel axis
    const Eigen::Vector3d p = g.anchors.col(2) - g.attachments.col(2) - Eigen::Vector3d(0, 0, 1.0);
    EXPECT_EQ(structure_matrix(g, p, Eigen::Matrix3d::Identity(), A), 2);
}

TEST(Pulleys, NoHeapOnThePulleyPath) {
    const Geometry g = caroca_with_pulleys();
    StructureMatrix A;
    CableRun run;
    A.resize(6, 8);
    Eigen::internal::set_is_malloc_allowed(false);
    CableLengths L;
    const int bad = structure_matrix(g, Eigen::Vector3d(0.1, 0.2, 1.5), rotation_zyx(0.1, 0.0, 0.0), A);
    const bool ok = cable_run(g, 3, Eigen::Vector3d(0.1, 0.2, 1.5), Eigen::Matrix3d::Identity(), run);
    const int bad_length = cable_lengths(g, Eigen::Vector3d(0.1, 0.2, 1.5), Eigen::Matrix3d::Identity(), L);
    Eigen::internal::set_is_malloc_allowed(true);
    EXPECT_EQ(bad, -1);
    EXPECT_TRUE(ok);
    EXPECT_EQ(bad_length, -1);
}

TEST(Pulleys, SagLimitsByHandAndWithoutTheHeap) {
    // one horizontal 4 m span to a point mass, μ = 0.05 kg/m, sag ≤ 4 mm: T ≥ μ·g·L²/(8·s)
    Geometry g;
    g.kind = PlatformKind::POINT_3D;
    g.anchors.resize(3, 2);
    g.anchors << 0, 0,
                 0, 0,
                 0, 9;
    g.attachments.setZero(3, 2);
    SagLimits sag;
    sag.linear_density.setConstant(2, 0.05);
    sag.max_sag = 0.004;
    Tensions t_min, limits;
    t_min.setConstant(2, 1.0);
    Eigen::internal::set_is_malloc_allowed(false);
    const int bad = sag_min_tensions(g, Eigen::Vector3d(4, 0, 0), Eigen::Matrix3d::Identity(), sag, t_min, limits);
    Eigen::internal::set_is_malloc_allowed(true);
    ASSERT_EQ(bad, -1);
    EXPECT_NEAR(limits[0], 0.05 * 9.81 * 16.0 / (8 * 0.004), 1e-9);
    // cable 1 runs from (4, 0, 0) to (0, 0, 9): cos θ = 4/√97 of the weight across a √97 m span
    EXPECT_NEAR(limits[1], 0.05 * 9.81 * (4.0 / std::sqrt(97.0)) * 97.0 / (8 * 0.004), 1e-9);
}

TEST(Pulleys, TheGuardFires) {
    Eigen::internal::set_is_malloc_allowed(false);
    EXPECT_DEATH({ Eigen::MatrixXd big(50, 50); big.setZero(); }, "");
    Eigen::internal::set_is_malloc_allowed(true);
}
