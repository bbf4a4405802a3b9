// Forward kinematics (forward_kinematics.hpp): random poses recovered from their cable lengths from
// a start 5 cm and 5° away, with and without pulleys, for every kind of platform; honest statuses
// for lengths no pose has; bad input.
#include <gtest/gtest.h>

#include "problems.hpp"
#include "taut/taut.hpp"

#include <Eigen/Geometry>

#include <cmath>
#include <random>

using namespace taut;
using taut_test::paper_geometry;

namespace {

constexpr double kPi = 3.14159265358979323846;

// The paper's robot with a 0.03 m pulley at every frame corner, entering along the diagonal into the cube.
Geometry paper_with_pulleys() {
    Geometry g = paper_geometry();
    g.has_pulleys = true;
    for (int i = 0; i < 8; ++i) {
        const Eigen::Vector3d axis = (Eigen::Vector3d::Constant(0.5) - g.anchors.col(i)).normalized();
        Eigen::Vector3d zero = axis.unitOrthogonal();
        g.pulleys[i] = Pulley{axis, zero, 0.03};
    }
    return g;
}

// models/planar-5.yaml: a 0.3 × 0.2 m platform on 5 cables in a 2 × 1.5 m frame.
Geometry planar_five() {
    Geometry g;
    g.kind = PlatformKind::PLANAR;
    g.anchors.resize(3, 5);
    g.anchors << 0, 2, 2, 1, 0, 0, 0, 1.5, 1.5, 1.5, 0, 0, 0, 0, 0;
    g.attachments.resize(3, 5);
    g.attachments << 0.15, -0.15, 0.15, 0, -0.15, -0.1, -0.1, 0.1, 0.1, 0.1, 0, 0, 0, 0, 0;
    return g;
}

Geometry point_mass(PlatformKind kind) {
    Geometry g;
    g.kind = kind;
    const int m = kind == PlatformKind::POINT_2D ? 4 : 5;
    g.anchors.resize(3, m);
    g.attachments.setZero(3, m);
    if (m == 4) g.anchors << 0, 1, 1, 0, 0, 0, 1, 1, 0, 0, 0, 0;
    else g.anchors << 0, 1, 1, 0, 0.5, 0, 0, 1, 1, 0.5, 1, 1, 1, 1, 0;
    return g;
}

// A rotation by `angle` about a random axis.
Eigen::Matrix3d random_turn(std::mt19937& rng, double angle) {
    std::normal_distribution<double> normal;
    const Eigen::Vector3d axis = Eigen::Vector3d(normal(rng), normal(rng), normal(rng)).normalized();
    return Eigen::AngleAxisd(angle, axis).toRotationMatrix();
}

double rotation_angle(const Eigen::Matrix3d& R) { return Eigen::AngleAxisd(R).angle(); }

// Random poses near the middle of the frame; a start 5 cm and 5° away; the pose must come back.
void expect_recovers(const Geometry& g, Eigen::Vector3d centre, double spread, int count, unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> uniform(-1.0, 1.0);
    std::normal_distribution<double> normal;
    const bool spatial = g.kind == PlatformKind::SPATIAL, planar = g.kind == PlatformKind::PLANAR;
    const bool in_plane = planar || g.kind == PlatformKind::POINT_2D;
    for (int trial = 0; trial < count; ++trial) {
        Eigen::Vector3d p = centre + spread * Eigen::Vector3d(uniform(rng), uniform(rng), uniform(rng));
        if (in_plane) p.z() = 0.0;
        Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
        if (spatial) R = random_turn(rng, 0.3 * std::fabs(uniform(rng)));
        if (planar) R = rotation_zyx(0.3 * uniform(rng), 0, 0);
        CableLengths measured;
        ASSERT_EQ(cable_lengths(g, p, R, measured), -1);
        Eigen::Vector3d offset(normal(rng), normal(rng), in_plane ? 0.0 : normal(rng));
        const Eigen::Vector3d p0 = p + 0.05 * offset.normalized();
        Eigen::Matrix3d R0 = R;
        if (spatial) R0 = random_turn(rng, 5 * kPi / 180) * R;
        if (planar) R0 = rotation_zyx((uniform(rng) > 0 ? 5.0 : -5.0) * kPi / 180, 0, 0) * R;
        ForwardKinematicsResult out;
        forward_kinematics(g, measured, p0, R0, out);
        ASSERT_EQ(out.status, ForwardKinematicsStatus::CONVERGED) << "kind " << static_cast<int>(g.kind) << " trial " << trial << " residual " << out.residual << " iterations " << out.iterations;
        EXPECT_LE(out.residual, 1e-12);
        EXPECT_LE((out.position - p).cwiseAbs().maxCoeff(), 1e-9) << "trial " << trial;
        EXPECT_LE(rotation_angle(out.orientation * R.transpose()), 1e-9) << "trial " << trial;
        EXPECT_LE(out.iterations, 20);
        EXPECT_GT(out.conditioning, 1e-9);
    }
}

}  // namespace

TEST(ForwardKinematics, RecoversRandomPosesOfThePaperRobot) {
    expect_recovers(paper_geometry(), Eigen::Vector3d::Constant(0.5), 0.15, 300, 1);
}

TEST(ForwardKinematics, RecoversRandomPosesWithPulleys) {
    expect_recovers(paper_with_pulleys(), Eigen::Vector3d::Constant(0.5), 0.15, 300, 2);
}

TEST(ForwardKinematics, RecoversPlanarAndPointMassPoses) {
    expect_recovers(planar_five(), Eigen::Vector3d(1.0, 0.75, 0), 0.3, 200, 3);
    expect_recovers(point_mass(PlatformKind::POINT_2D), Eigen::Vector3d(0.5, 0.5, 0), 0.3, 200, 4);
    expect_recovers(point_mass(PlatformKind::POINT_3D), Eigen::Vector3d(0.5, 0.5, 0.5), 0.3, 200, 5);
}

TEST(ForwardKinematics, LengthsNoPoseHasAreNotConverged) {
    // Every cable 0.1 m: the platform would have to be near all eight corners at once.
    const Geometry g = paper_geometry();
    CableLengths measured = CableLengths::Constant(8, 0.1);
    ForwardKinematicsResult out;
    forward_kinematics(g, measured, Eigen::Vector3d::Constant(0.5), Eigen::Matrix3d::Identity(), out);
    EXPECT_TRUE(out.status == ForwardKinematicsStatus::STATIONARY || out.status == ForwardKinematicsStatus::NOT_CONVERGED)
        << static_cast<int>(out.status);
    EXPECT_GT(out.residual, 0.1);
    // The lengths of a pose, one of them 1 cm off: the best fit, not a solution.
    CableLengths noisy;
    ASSERT_EQ(cable_lengths(g, Eigen::Vector3d(0.5, 0.45, 0.55), Eigen::Matrix3d::Identity(), noisy), -1);
    noisy[3] += 0.01;
    forward_kinematics(g, noisy, Eigen::Vector3d(0.5, 0.5, 0.5), Eigen::Matrix3d::Identity(), out);
    EXPECT_EQ(out.status, ForwardKinematicsStatus::STATIONARY);
    EXPECT_GT(out.residual, 1e-3);
    EXPECT_LT(out.residual, 0.01);
    // Never CONVERGED above the tolerance: random lengths and random starts.
    std::mt19937 rng(9);
    std::uniform_real_distribution<double> length(0.0, 3.0), where(-2.0, 3.0);
    for (int trial = 0; trial < 200; ++trial) {
        for (int i = 0; i < 8; ++i) measured[i] = length(rng);
        forward_kinematics(g, measured, Eigen::Vector3d(where(rng), where(rng), where(rng)), random_turn(rng, 3.0), out);
        if (out.status == ForwardKinematicsStatus::CONVERGED) EXPECT_LE(out.residual, 1e-12);
        EXPECT_NE(out.status, ForwardKinematicsStatus::INVALID_INPUT);
    }
}

TEST(ForwardKinematics, IterationLimitIsReported) {
    const Geometry g = paper_geometry();
    CableLengths measured;
    ASSERT_EQ(cable_lengths(g, Eigen::Vector3d(0.5, 0.5, 0.5), Eigen::Matrix3d::Identity(), measured), -1);
    ForwardKinematicsSettings settings;
    settings.iteration_limit = 1;
    ForwardKinematicsResult out;
    forward_kinematics(g, measured, Eigen::Vector3d(0.3, 0.6, 0.5), Eigen::Matrix3d::Identity(), out, settings);
    EXPECT_EQ(out.status, ForwardKinematicsStatus::NOT_CONVERGED);
    EXPECT_GT(out.residual, 1e-12);
    EXPECT_EQ(out.iterations, 1);
}

TEST(ForwardKinematics, RankDeficientPoseIsSingular) {
    // A point mass in the plane with its two cables along one line: the lengths fix x, not y.
    Geometry g;
    g.kind = PlatformKind::POINT_2D;
    g.anchors.resize(3, 2);
    g.anchors << 0, 1, 0, 0, 0, 0;
    g.attachments.setZero(3, 2);
    CableLengths measured(2);
    measured << 0.4, 0.6;
    ForwardKinematicsResult out;
    forward_kinematics(g, measured, Eigen::Vector3d(0.45, 0.0, 0), Eigen::Matrix3d::Identity(), out);
    EXPECT_EQ(out.status, ForwardKinematicsStatus::SINGULAR);
    EXPECT_LE(out.residual, 1e-12);
}

TEST(ForwardKinematics, BadInputIsInvalid) {
    const Geometry g = paper_geometry();
    CableLengths measured = CableLengths::Constant(8, 0.8);
    ForwardKinematicsResult out;
    const Eigen::Vector3d p(0.5, 0.5, 0.5);
    forward_kinematics(g, CableLengths::Constant(7, 0.8), p, Eigen::Matrix3d::Identity(), out);
    EXPECT_EQ(out.status, ForwardKinematicsStatus::INVALID_INPUT);
    measured[2] = NAN;
    forward_kinematics(g, measured, p, Eigen::Matrix3d::Identity(), out);
    EXPECT_EQ(out.status, ForwardKinematicsStatus::INVALID_INPUT);
    measured[2] = -0.1;
    forward_kinematics(g, measured, p, Eigen::Matrix3d::Identity(), out);
    EXPECT_EQ(out.status, ForwardKinematicsStatus::INVALID_INPUT);
    measured[2] = 0.8;
    forward_kinematics(g, measured, p, 1.01 * Eigen::Matrix3d::Identity(), out);
    EXPECT_EQ(out.status, ForwardKinematicsStatus::INVALID_INPUT);
    forward_kinematics(g, measured, Eigen::Vector3d(0, 0, 0) + g.anchors.col(0) - g.attachments.col(0),
                       Eigen::Matrix3d::Identity(), out);
    EXPECT_EQ(out.status, ForwardKinematicsStatus::NO_DIRECTION);
}
