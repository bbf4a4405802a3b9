// Kinematics: platform orientation and the structure matrix A(pose) of paper eq. (2).
//
//   R = Rz(α) · Ry(β) · Rx(γ)        Z-Y-X Euler angles, exactly the matrix of paper §2
//   u_i = (b_i − p − R·r_i^p) / |b_i − p − R·r_i^p|     unit vector, platform → frame anchor
//   r_i = R·r_i^p                                        attachment in the base frame
//   column i of A:  spatial  [u_i ; r_i × u_i]        (n = 6)
//                   planar   [u_ix ; u_iy ; (r_i × u_i)_z]   (n = 3, motion in the x-y plane)
//                   point    [u_i]                    (n = 2: x-y plane, or n = 3)
//
// Planar and 2-D point platforms store their points with z = 0 and turn about z only.
#pragma once

#include "taut/types.hpp"

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace taut {

enum class PlatformKind : int {
    POINT_2D = 0,  // point mass in a plane, n = 2
    POINT_3D = 1,  // point mass in space, n = 3
    PLANAR = 2,    // planar platform with rotation about z, n = 3
    SPATIAL = 3,   // 6-DOF platform, n = 6
};

inline int dof_of(PlatformKind kind) noexcept {
    switch (kind) {
        case PlatformKind::POINT_2D: return 2;
        case PlatformKind::POINT_3D: return 3;
        case PlatformKind::PLANAR: return 3;
        case PlatformKind::SPATIAL: return 6;
    }
    return 0;
}

// R = Rz(alpha)·Ry(beta)·Rx(gamma), radians.
inline Eigen::Matrix3d rotation_zyx(double alpha, double beta, double gamma) noexcept {
    const double ca = std::cos(alpha), sa = std::sin(alpha);
    const double cb = std::cos(beta), sb = std::sin(beta);
    const double cg = std::cos(gamma), sg = std::sin(gamma);
    Eigen::Matrix3d R;
    R << ca * cb, -sa * cg + ca * sb * sg, sa * sg + ca * sb * cg,
         sa * cb, ca * cg + sa * sb * sg, -ca * sg + sa * sb * cg,
         -sb, cb * sg, cb * cg;
    return R;
}

using Points = Eigen::Matrix<double, 3, Eigen::Dynamic, Eigen::ColMajor, 3, kMaxCables>;

// The geometry of a robot: frame anchors b_i (base frame) and platform attachments r_i^p
// (platform frame), one column per cable.
struct Geometry {
    PlatformKind kind = PlatformKind::SPATIAL;
    Points anchors;
    Points attachments;

    int n_dof() const noexcept { return dof_of(kind); }
    int n_cables() const noexcept { return static_cast<int>(anchors.cols()); }
};

// Cables shorter than this (m) have no direction: an error, not a NaN.
constexpr double kMinCableLength = 1e-12;

// Fills A (n × m) for the platform at position p with orientation R.
// Returns -1 on success, or the index of the first cable whose length is below kMinCableLength
// (A is then unspecified).
inline int structure_matrix(const Geometry& g, const Eigen::Vector3d& p, const Eigen::Matrix3d& R,
                            StructureMatrix& A) noexcept {
    const int m = g.n_cables();
    A.resize(g.n_dof(), m);
    for (int i = 0; i < m; ++i) {
        const Eigen::Vector3d r = R * g.attachments.col(i);
        Eigen::Vector3d u = g.anchors.col(i) - p - r;
        const double length = u.norm();
        if (!(length >= kMinCableLength)) return i;
        u /= length;
        switch (g.kind) {
            case PlatformKind::POINT_2D: A.col(i) << u.x(), u.y(); break;
            case PlatformKind::POINT_3D: A.col(i) = u; break;
            case PlatformKind::PLANAR: A.col(i) << u.x(), u.y(), r.x() * u.y() - r.y() * u.x(); break;
            case PlatformKind::SPATIAL: A.col(i).head<3>() = u; A.col(i).tail<3>() = r.cross(u); break;
        }
    }
    return -1;
}

}  // namespace taut
