// dynamics.hpp: Newton–Euler against a cloud of point masses (d'Alembert, no inertia tensor), the
// quasi-static wrench at rest, free fall, and the Euler-angle rates against Ṙ·Rᵀ.
#include "taut/dynamics.hpp"

#include <gtest/gtest.h>

#include <random>
#include <vector>

namespace {

using Eigen::Matrix3d;
using Eigen::Vector3d;

struct Cloud {
    std::vector<double> masses;
    std::vector<Vector3d> points;  // platform frame, from the reference point
};

Cloud random_cloud(std::mt19937& gen) {
    std::uniform_real_distribution<double> mass(0.2, 3.0), coordinate(-0.3, 0.3);
    Cloud c;
    for (int k = 0; k < 7; ++k) {
        c.masses.push_back(mass(gen));
        c.points.emplace_back(coordinate(gen), coordinate(gen), coordinate(gen));
    }
    return c;
}

taut::RigidBody body_of(const Cloud& c, const Vector3d& gravity) {
    taut::RigidBody b;
    for (double m : c.masses) b.mass += m;
    b.center_of_mass.setZero();
    for (std::size_t k = 0; k < c.masses.size(); ++k) b.center_of_mass += c.masses[k] * c.points[k] / b.mass;
    b.inertia.setZero();
    for (std::size_t k = 0; k < c.masses.size(); ++k) {
        const Vector3d r = c.points[k] - b.center_of_mass;
        b.inertia += c.masses[k] * (r.squaredNorm() * Matrix3d::Identity() - r * r.transpose());
    }
    b.gravity = gravity;
    return b;
}

Vector3d random_vector(std::mt19937& gen, double scale) {
    std::normal_distribution<double> n(0.0, scale);
    return Vector3d(n(gen), n(gen), n(gen));
}

Matrix3d random_rotation(std::mt19937& gen) {
    std::uniform_real_distribution<double> angle(-3.14, 3.14);
    return taut::rotation_zyx(angle(gen), angle(gen), angle(gen));
}

TEST(Dynamics, SpatialWrenchEqualsTheParticleSum) {
    std::mt19937 gen(15);
    for (int trial = 0; trial < 200; ++trial) {
        const Cloud cloud = random_cloud(gen);
        const taut::RigidBody body = body_of(cloud, random_vector(gen, 5.0));
        taut::MotionState s;
        s.rotation = random_rotation(gen);
        s.angular_velocity = random_vector(gen, 3.0);
        s.acceleration = random_vector(gen, 5.0);
        s.angular_acceleration = random_vector(gen, 10.0);
        const Vector3d F = random_vector(gen, 20.0), M = random_vector(gen, 5.0);
        double w[6];
        taut::dynamic_wrench(body, s, F, M, true, w);
        Vector3d force = -F, moment = -M;
        for (std::size_t k = 0; k < cloud.masses.size(); ++k) {
            const Vector3d r = s.rotation * cloud.points[k];
            const Vector3d a = s.acceleration + s.angular_acceleration.cross(r) +
                               s.angular_velocity.cross(s.angular_velocity.cross(r));
            const Vector3d f = cloud.masses[k] * (a - body.gravity);
            force += f;
            moment += r.cross(f);
        }
        double scale = 1.0;
        for (int i = 0; i < 3; ++i) scale = std::max({scale, std::abs(force[i]), std::abs(moment[i])});
        for (int i = 0; i < 3; ++i) {
            EXPECT_NEAR(w[i], force[i], 1e-12 * scale);
            EXPECT_NEAR(w[3 + i], moment[i], 1e-12 * scale);
        }
    }
}

TEST(Dynamics, AtRestIsTheQuasiStaticWrenchAndFreeFallIsZero) {
    std::mt19937 gen(16);
    const taut::RigidBody body = body_of(random_cloud(gen), Vector3d(0.0, 0.0, -9.81));
    taut::MotionState s;
    s.rotation = random_rotation(gen);
    double w[6];
    taut::dynamic_wrench(body, s, Vector3d::Zero(), Vector3d::Zero(), true, w);
    const Vector3d weight = body.mass * body.gravity;
    const Vector3d tau = (s.rotation * body.center_of_mass).cross(weight);
    for (int i = 0; i < 3; ++i) {
        EXPECT_NEAR(w[i], -weight[i], 1e-13);
        EXPECT_NEAR(w[3 + i], -tau[i], 1e-13);
    }
    s.acceleration = body.gravity;  // dropped without spin
    taut::dynamic_wrench(body, s, Vector3d::Zero(), Vector3d::Zero(), true, w);
    for (double x : w) EXPECT_NEAR(x, 0.0, 1e-12);
}

TEST(Dynamics, PlanarAndPointKindsTakeTheirComponents) {
    taut::RigidBody body;
    body.kind = taut::PlatformKind::PLANAR;
    body.mass = 2.0;
    body.center_of_mass = Vector3d(0.1, 0.0, 0.0);
    body.inertia(2, 2) = 0.3;
    body.gravity = Vector3d(0.0, -9.81, 0.0);
    taut::MotionState s;
    s.angular_acceleration = Vector3d(0.0, 0.0, 4.0);
    double w[3];
    taut::dynamic_wrench(body, s, Vector3d::Zero(), Vector3d::Zero(), false, w);
    // a_G = α ẑ × c = (0, 0.4, 0): F = m·a_G, M_z = I_zz·α + (c × m·a_G)_z
    EXPECT_NEAR(w[0], 0.0, 1e-15);
    EXPECT_NEAR(w[1], 0.8, 1e-15);
    EXPECT_NEAR(w[2], 0.3 * 4.0 + 0.1 * 0.8, 1e-15);
    body.kind = taut::PlatformKind::POINT_2D;
    body.center_of_mass.setZero();
    s = taut::MotionState();
    s.acceleration = Vector3d(1.0, 2.0, 0.0);
    taut::dynamic_wrench(body, s, Vector3d(0.5, 0.0, 0.0), Vector3d::Zero(), true, w);
    EXPECT_NEAR(w[0], 2.0 - 0.5, 1e-15);
    EXPECT_NEAR(w[1], 2.0 * (2.0 + 9.81), 1e-13);
}

TEST(Dynamics, ZyxRatesGiveTheAngularVelocityOfTheRotation) {
    std::mt19937 gen(17);
    std::normal_distribution<double> n(0.0, 1.0);
    const int zyx[3] = {2, 1, 0};
    for (int trial = 0; trial < 50; ++trial) {
        const double q[3] = {n(gen), n(gen), n(gen)}, qd[3] = {n(gen), n(gen), n(gen)}, qdd[3] = {0.0, 0.0, 0.0};
        Vector3d omega, alpha;
        taut::euler_rates(zyx, q, qd, qdd, omega, alpha);
        const double h = 1e-6;
        const Matrix3d plus = taut::rotation_zyx(q[0] + h * qd[0], q[1] + h * qd[1], q[2] + h * qd[2]);
        const Matrix3d minus = taut::rotation_zyx(q[0] - h * qd[0], q[1] - h * qd[1], q[2] - h * qd[2]);
        const Matrix3d S = (plus - minus) / (2 * h) * taut::rotation_zyx(q[0], q[1], q[2]).transpose();
        EXPECT_NEAR(S(2, 1), omega.x(), 1e-8);
        EXPECT_NEAR(S(0, 2), omega.y(), 1e-8);
        EXPECT_NEAR(S(1, 0), omega.z(), 1e-8);
    }
}

}  // namespace
