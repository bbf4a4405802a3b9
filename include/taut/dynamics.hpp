// Dynamics: the wrench w the cables must supply for the platform to follow a motion (Newton–Euler).
//
// Written about the platform reference point p (the point whose position the pose gives), all
// vectors in the base (world) frame:
//
//   c   = R·c^p                          centre of mass from p (c^p in the platform frame)
//   I   = R·I^p·Rᵀ                       inertia tensor about the centre of mass (I^p in the platform frame)
//   a_G = a + α × c + ω × (ω × c)        acceleration of the centre of mass
//         a = p̈ the reference point's acceleration, ω the angular velocity, α = ω̇
//
// The cables' wrench (F_c ; M_c about p) plus the external one (F ; M about p) plus gravity (m·g
// at the centre of mass) give the body's rates of momentum:
//
//   F_c + F + m·g                 = m·a_G
//   M_c + M + c × m·g             = I·α + ω × (I·ω) + c × m·a_G
//
// so the wrench the cables supply, A·T = w, is
//
//   w = ( m·(a_G − g) − F ;  I·α + ω × (I·ω) + c × m·(a_G − g) − M )
//
// At rest (a = α = ω = 0) this is −(F + m·g ; M + c × m·g), the quasi-static wrench of Robot.wrench.
// In free fall (no external wrench, a_G = g and the torque-free Euler equations I·α + ω × (I·ω) = 0)
// it is zero. The reference point's velocity does not appear: a rigid body's equations of motion
// hold its acceleration, its angular velocity and its angular acceleration only.
//
// Kinds (kinematics.hpp) use the same 3-D equations with their own components:
//   spatial   w = (F_x, F_y, F_z, M_x, M_y, M_z)   n = 6
//   planar    w = (F_x, F_y, M_z)                  n = 3: points, a, g in the x-y plane (z = 0),
//             ω = ω_z·ẑ, α = α_z·ẑ; only I_zz about the centre of mass enters (ω × (I·ω) has no
//             z component when ω ∥ ẑ, and the rotation about z keeps I_zz)
//   point     w = (F_x, F_y) or (F_x, F_y, F_z)    n = 2 or 3: c = 0, no rotation, w = m·(a − g) − F
//
// The mass may be zero (a robot without one): w = −(F ; M) then, whatever the motion.
#pragma once

#include "taut/kinematics.hpp"

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace taut {

// The platform as a rigid body. Sizes: every vector 3-D (planar and 2-D point kinds use z = 0);
// inertia about the centre of mass in the platform frame, symmetric positive semi-definite
// (checked by the Python package when the robot file is read).
struct RigidBody {
    PlatformKind kind = PlatformKind::SPATIAL;
    double mass = 0.0;                                       // kg, ≥ 0
    Eigen::Vector3d center_of_mass = Eigen::Vector3d::Zero();  // c^p [m], platform frame
    Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();         // I^p [kg·m²] about the centre of mass
    Eigen::Vector3d gravity = Eigen::Vector3d(0.0, 0.0, -9.81);  // g [m/s²], base frame
};

// One sample of a motion, base frame. velocity is the reference point's; it does not enter w.
struct MotionState {
    Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();  // R (platform → base)
    Eigen::Vector3d angular_velocity = Eigen::Vector3d::Zero();      // ω [rad/s]
    Eigen::Vector3d acceleration = Eigen::Vector3d::Zero();          // a = p̈ [m/s²]
    Eigen::Vector3d angular_acceleration = Eigen::Vector3d::Zero();  // α = ω̇ [rad/s²]
};

// w (dof_of(body.kind) values) for the motion state, the external force F and moment M about p
// (3-D; the kind's components are used) and, when with_gravity, the body's weight. No allocation.
inline void dynamic_wrench(const RigidBody& body, const MotionState& s, const Eigen::Vector3d& force,
                           const Eigen::Vector3d& moment, bool with_gravity, double* w) noexcept {
    const double m = body.mass;
    const Eigen::Vector3d c = s.rotation * body.center_of_mass;
    const Eigen::Vector3d& omega = s.angular_velocity;
    const Eigen::Vector3d& alpha = s.angular_acceleration;
    const Eigen::Vector3d a_G = s.acceleration + alpha.cross(c) + omega.cross(omega.cross(c));
    const Eigen::Vector3d g = with_gravity ? body.gravity : Eigen::Vector3d::Zero();
    const Eigen::Vector3d net = m * (a_G - g);  // what the cables and the external force must add up to
    const Eigen::Matrix3d I = s.rotation * body.inertia * s.rotation.transpose();
    const Eigen::Vector3d f = net - force;
    const Eigen::Vector3d tau = I * alpha + omega.cross(I * omega) + c.cross(net) - moment;
    switch (body.kind) {
        case PlatformKind::POINT_2D: w[0] = f.x(); w[1] = f.y(); break;
        case PlatformKind::POINT_3D: w[0] = f.x(); w[1] = f.y(); w[2] = f.z(); break;
        case PlatformKind::PLANAR: w[0] = f.x(); w[1] = f.y(); w[2] = tau.z(); break;
        case PlatformKind::SPATIAL:
            for (int i = 0; i < 3; ++i) { w[i] = f[i]; w[3 + i] = tau[i]; }
            break;
    }
}

// Angular velocity and acceleration (base frame) of R = R1(θ1)·R2(θ2)·R3(θ3), a product of
// rotations about the coordinate axes axes[0], axes[1], axes[2] (0 = x, 1 = y, 2 = z), from the
// angles θ, their rates θ̇ and second derivatives θ̈:
//
//   ω = Σ_k θ̇_k·u_k,   u_k = R1···R_{k−1}·e_{axes[k]}   (the k-th joint's axis in the base frame)
//   α = Σ_k (θ̈_k·u_k + θ̇_k·ω_{<k} × u_k),   ω_{<k} = Σ_{j<k} θ̇_j·u_j   (u̇_k = ω_{<k} × u_k)
//
// taut's Z-Y-X angles (α, β, γ) are axes {2, 1, 0}; CASPR's SPATIAL_EULER_XYZ (a, b, g) {0, 1, 2}.
inline void euler_rates(const int axes[3], const double angles[3], const double rates[3], const double accelerations[3],
                        Eigen::Vector3d& omega, Eigen::Vector3d& alpha) noexcept {
    Eigen::Matrix3d frame = Eigen::Matrix3d::Identity();
    omega.setZero();
    alpha.setZero();
    for (int k = 0; k < 3; ++k) {
        const Eigen::Vector3d axis = Eigen::Vector3d::Unit(axes[k]);
        const Eigen::Vector3d u = frame * axis;
        alpha += accelerations[k] * u + rates[k] * omega.cross(u);
        omega += rates[k] * u;
        frame = frame * Eigen::AngleAxisd(angles[k], axis).toRotationMatrix();
    }
}

}  // namespace taut
