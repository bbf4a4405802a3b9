// Forward kinematics: the platform pose from measured cable lengths, as a controller with winch
// encoders needs it, warm-started from the previous pose.
//
// The lengths L(x) of kinematics.hpp (with pulleys: the free length plus the wound arc, pulley.hpp)
// are matched to the measured ones ℓ in the least-squares sense over all m cables:
//
//   minimise  ½ ‖e(x)‖²,   e(x) = L(x) − ℓ        (m residuals, n ≤ m pose coordinates)
//
// The pose increment δ has the coordinates of the rows of A (kinematics.hpp):
//   spatial   δ = (δp ; δθ): p ← p + δp,  R ← exp([δθ]×)·R   (δθ a rotation vector in the base frame,
//             composed with R: no Euler-angle addition, no gimbal lock)
//   planar    δ = (δx, δy, δθ): θ ← θ + δθ about z
//   point     δ = δp
// and A = −(∂L/∂x)ᵀ for exactly these increments (the Jacobian test of test_pulleys), so
//
//   e(x ⊕ δ) ≈ e − Aᵀ·δ,    gradient of ½‖e‖²: −A·e,    Gauss–Newton matrix H = A·Aᵀ (n × n).
//
// Levenberg–Marquardt (Marquardt's scaling, Nielsen's damping update): each step solves
//   (H + λ·D)·δ = A·e,   D = diag(H) (floored at 1e-12·max diag H, so a direction A does not see
//                                    is still damped),
// and is kept when ½‖e‖² decreases; λ shrinks after a good step and doubles (then quadruples...)
// after a rejected one. Near a solution with e = 0 the steps are Gauss–Newton's: quadratic convergence.
//
// Outcome (a status, never an exception; the residual is always the one at the pose returned):
//   CONVERGED      max_i |e_i| ≤ length_tolerance, and A has full rank there (σ_min/σ_max of Aᵀ
//                  above rank_tolerance): the lengths fix the pose locally.
//   SINGULAR       the lengths are matched, but rank A < n at that pose (to rank_tolerance): moving
//                  along a null direction keeps them to first order, the pose is one of many.
//   STATIONARY     the fit stopped at a stationary point whose residual is above the tolerance: the
//                  lengths are inconsistent (noise on a redundant robot: the pose is then the best
//                  fit) or the start was too far and the iteration found a local minimum.
//   NOT_CONVERGED  iteration_limit steps without meeting the tolerance.
//   NO_DIRECTION   a cable has no direction at the start pose (zero length, degenerate pulley).
//   INVALID_INPUT  wrong number of lengths, a non-finite or negative length, a non-finite start, a
//                  start orientation that is not a rotation (max |RᵀR − I|, |det R − 1| > 1e-9).
// CONVERGED is returned only with residual ≤ length_tolerance.
//
// Nothing here touches the heap: every matrix has a fixed maximum size (kMaxDof, kMaxCables).
#pragma once

#include "taut/kinematics.hpp"
#include "taut/types.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

#include <cmath>

namespace taut {

// Values are append-only; ≥ 0 is success.
enum class ForwardKinematicsStatus : int {
    CONVERGED = 0,
    SINGULAR = 1,
    NOT_RUN = -1,
    NOT_CONVERGED = -100,
    STATIONARY = -101,
    NO_DIRECTION = -102,
    INVALID_INPUT = -300,
};

inline const char* forward_kinematics_message(ForwardKinematicsStatus s) noexcept {
    switch (s) {
        case ForwardKinematicsStatus::CONVERGED: return "converged: the pose matches every cable length to the tolerance";
        case ForwardKinematicsStatus::SINGULAR: return "singular: the lengths are matched, but rank A < n at this pose, so they do not fix it";
        case ForwardKinematicsStatus::NOT_RUN: return "not run";
        case ForwardKinematicsStatus::NOT_CONVERGED: return "not converged: the iteration limit was reached before the lengths matched";
        case ForwardKinematicsStatus::STATIONARY: return "stationary: the best fit found leaves a residual above the tolerance (inconsistent lengths, or a local minimum from a distant start)";
        case ForwardKinematicsStatus::NO_DIRECTION: return "no direction: a cable has zero length or a degenerate pulley at the start pose";
        case ForwardKinematicsStatus::INVALID_INPUT: return "invalid input: wrong number of lengths, a non-finite or negative length, or a start that is not a pose";
    }
    return "unknown status";
}

struct ForwardKinematicsSettings {
    double length_tolerance = 1e-12;  // m: converged when every |L_i − ℓ_i| is at most this
    int iteration_limit = 100;        // Levenberg–Marquardt steps, accepted or not
    double step_tolerance = 1e-15;    // stationary when an accepted step is below this · (1 + |x|)
    double rank_tolerance = 1e-9;     // singular when σ_min/σ_max of Aᵀ is below this
};

struct ForwardKinematicsResult {
    ForwardKinematicsStatus status = ForwardKinematicsStatus::NOT_RUN;
    Eigen::Vector3d position = Eigen::Vector3d::Constant(NAN);     // p [m]; z = 0 in the plane
    Eigen::Matrix3d orientation = Eigen::Matrix3d::Constant(NAN);  // R; Rz(θ) planar, I for a point
    double residual = NAN;     // max_i |L_i(pose) − ℓ_i| [m] at the pose returned
    double conditioning = NAN; // σ_min/σ_max of Aᵀ at the pose returned (0: singular)
    int iterations = 0;        // steps tried
};

namespace detail {

// Orthonormal with det +1 to within tolerance (as kinematics.py's check_rotation).
inline bool is_rotation(const Eigen::Matrix3d& R, double tolerance) noexcept {
    if (!R.allFinite()) return false;
    const double off = (R.transpose() * R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
    return off <= tolerance && std::fabs(R.determinant() - 1.0) <= tolerance;
}

// The pose a planar or point robot can take: z = 0 in a plane, a rotation about z or none.
inline void project_pose(PlatformKind kind, Eigen::Vector3d& p, Eigen::Matrix3d& R) noexcept {
    if (kind == PlatformKind::POINT_2D || kind == PlatformKind::PLANAR) p.z() = 0.0;
    if (kind == PlatformKind::PLANAR) {
        const double theta = std::atan2(R(1, 0), R(0, 0));
        R = rotation_zyx(theta, 0.0, 0.0);
    } else if (kind != PlatformKind::SPATIAL) {
        R.setIdentity();
    }
}

// x ⊕ δ (see the header comment).
inline void apply_step(PlatformKind kind, const Wrench& delta, Eigen::Vector3d& p, Eigen::Matrix3d& R) noexcept {
    switch (kind) {
        case PlatformKind::POINT_2D: p.x() += delta[0]; p.y() += delta[1]; break;
        case PlatformKind::POINT_3D: p += delta.head<3>(); break;
        case PlatformKind::PLANAR:
            p.x() += delta[0];
            p.y() += delta[1];
            R = rotation_zyx(std::atan2(R(1, 0), R(0, 0)) + delta[2], 0.0, 0.0);
            break;
        case PlatformKind::SPATIAL: {
            p += delta.head<3>();
            const Eigen::Vector3d turn = delta.tail<3>();
            const double angle = turn.norm();
            if (angle > 0.0) R = Eigen::AngleAxisd(angle, turn / angle).toRotationMatrix() * R;
            break;
        }
    }
}

// e = L(p, R) − ℓ; false when a cable has no direction.
inline bool length_residuals(const Geometry& g, const CableLengths& measured, const Eigen::Vector3d& p,
                             const Eigen::Matrix3d& R, CableLengths& e) noexcept {
    if (cable_lengths(g, p, R, e) >= 0) return false;
    e -= measured;
    return e.allFinite();
}

using NormalMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::ColMajor, kMaxDof, kMaxDof>;

// σ_min/σ_max of Aᵀ, from the eigenvalues of H = A·Aᵀ.
inline double conditioning_of(const NormalMatrix& H) noexcept {
    Eigen::SelfAdjointEigenSolver<NormalMatrix> eigen(H, Eigen::EigenvaluesOnly);
    if (eigen.info() != Eigen::Success) return 0.0;
    const double largest = eigen.eigenvalues().maxCoeff();
    const double smallest = max_of(eigen.eigenvalues().minCoeff(), 0.0);
    return largest > 0.0 ? std::sqrt(smallest / largest) : 0.0;
}

}  // namespace detail

// The pose whose cable lengths match `measured` (m values, g.n_cables()), from the start (p0, R0):
// R0 is read as a rotation about z for a planar robot (θ = atan2(R10, R00)) and ignored for a point
// mass; p0.z is ignored in a plane. See the header comment for the method and the statuses.
inline void forward_kinematics(const Geometry& g, const CableLengths& measured, const Eigen::Vector3d& p0,
                               const Eigen::Matrix3d& R0, ForwardKinematicsResult& out,
                               const ForwardKinematicsSettings& settings = ForwardKinematicsSettings()) noexcept {
    using Status = ForwardKinematicsStatus;
    out = ForwardKinematicsResult();
    const int n = g.n_dof(), m = g.n_cables();
    const bool rotation_read = g.kind == PlatformKind::SPATIAL || g.kind == PlatformKind::PLANAR;
    if (measured.size() != m || !measured.allFinite() || measured.minCoeff() < 0.0 || !p0.allFinite() ||
        (rotation_read && !detail::is_rotation(R0, 1e-9)) || !(settings.length_tolerance >= 0.0) ||
        settings.iteration_limit < 0) {
        out.status = Status::INVALID_INPUT;
        return;
    }
    Eigen::Vector3d p = p0;
    Eigen::Matrix3d R = R0;
    detail::project_pose(g.kind, p, R);
    out.position = p;
    out.orientation = R;

    CableLengths e, trial_e;
    StructureMatrix A;
    if (!detail::length_residuals(g, measured, p, R, e) || structure_matrix(g, p, R, A) >= 0) {
        out.status = Status::NO_DIRECTION;
        return;
    }
    detail::NormalMatrix H = A * A.transpose();
    double cost = 0.5 * e.squaredNorm();
    double lambda = 1e-4, growth = 2.0;
    Status status = Status::NOT_CONVERGED;
    int k = 0;
    for (; k < settings.iteration_limit; ++k) {
        if (e.cwiseAbs().maxCoeff() <= settings.length_tolerance) {
            status = Status::CONVERGED;
            break;
        }
        const Wrench gradient = A * e;  // minus the gradient of ½‖e‖²
        detail::NormalMatrix damped = H;
        const double floor = 1e-12 * max_of(H.diagonal().maxCoeff(), 1e-300);
        for (int j = 0; j < n; ++j) damped(j, j) += lambda * max_of(H(j, j), floor);
        Eigen::LLT<detail::NormalMatrix> llt(damped);
        Wrench delta;
        if (llt.info() == Eigen::Success) delta = llt.solve(gradient);
        const bool solved = llt.info() == Eigen::Success && delta.allFinite();
        Eigen::Vector3d trial_p = p;
        Eigen::Matrix3d trial_R = R;
        double trial_cost = INFINITY;
        if (solved) {
            detail::apply_step(g.kind, delta, trial_p, trial_R);
            if (detail::length_residuals(g, measured, trial_p, trial_R, trial_e)) trial_cost = 0.5 * trial_e.squaredNorm();
        }
        // predicted decrease of ½‖e‖² by the linear model: ½·δᵀ(A·e + λ·D·δ)
        const double predicted = solved ? 0.5 * delta.dot(gradient + (damped - H) * delta) : 0.0;
        bool accepted = trial_cost < cost;
        if (accepted && structure_matrix(g, trial_p, trial_R, A) >= 0) {
            structure_matrix(g, p, R, A);  // no direction at the trial pose: keep the current A
            accepted = false;
        }
        if (accepted) {
            const double rho = predicted > 0.0 ? (cost - trial_cost) / predicted : 0.0;
            p = trial_p;
            R = trial_R;
            e = trial_e;
            cost = trial_cost;
            H = A * A.transpose();
            const double t = 2.0 * rho - 1.0;
            lambda *= max_of(1.0 / 3.0, 1.0 - t * t * t);
            growth = 2.0;
            const double size = p.norm() + (g.kind == PlatformKind::SPATIAL ? 1.0 : 0.0);
            if (delta.norm() <= settings.step_tolerance * (1.0 + size) &&
                e.cwiseAbs().maxCoeff() > settings.length_tolerance) {
                status = Status::STATIONARY;
                ++k;
                break;
            }
        } else {
            lambda *= growth;
            growth *= 2.0;
            if (!(lambda < 1e20)) {  // no step decreases the cost: a minimum, to rounding
                status = Status::STATIONARY;
                ++k;
                break;
            }
        }
    }
    out.iterations = k;
    out.position = p;
    out.orientation = R;
    out.residual = e.cwiseAbs().maxCoeff();
    out.conditioning = detail::conditioning_of(H);
    if (out.residual <= settings.length_tolerance) status = Status::CONVERGED;  // the last step may have met it
    if (status == Status::CONVERGED && !(out.conditioning > settings.rank_tolerance)) status = Status::SINGULAR;
    out.status = status;
}

}  // namespace taut
