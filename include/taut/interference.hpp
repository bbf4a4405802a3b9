// Interference: where cables touch each other or the platform.
//
// Each cable is modelled by the straight segment of its free length, from its platform attachment
// B_i = p + R·r_i^p to the point where it leaves the frame: the anchor b_i, or with a pulley the
// tangent point P_i (pulley.hpp; the arc wound on the pulley is not checked).
//
//   cable–cable      cables i and j interfere when the distance between their segments is below
//                    the cable diameter d (the distance between centre lines at which two cables of
//                    diameter d touch), or when they meet: a distance within the rounding of its
//                    computation, kMeetTolerance of the segments' largest coordinate, is reported as
//                    exactly 0 and always interferes, which is what d = 0 asks for (two crossing
//                    cables' computed distance is some 1e-17 m, not 0). Two cables that share an
//                    end by design (the same platform
//                    attachment, or the same frame anchor) meet there at every pose: such a pair is
//                    not checked (its distance is reported as NaN).
//   cable–platform   cable i interferes with the platform when its open segment (B_i, P_i) passes
//                    through the interior of the platform's convex body K: the convex hull of the
//                    attachments or of a declared shape, given as half-spaces n_k·x ≤ c_k in the
//                    platform frame (PlatformShape). Touching the surface is not interference: the
//                    cable must go deeper than PlatformShape::tolerance into K. A flat K (all its
//                    points in one plane: a plate) has no interior in space; a cable enters a plate
//                    when it crosses the plate's polygon, or runs in its plane over the polygon.
//
// The distance between two segments X(s) = a + s·(b − a), Y(t) = c + t·(d − c), s, t ∈ [0, 1], is
// exact (no sampling): |X(s) − Y(t)| is convex in (s, t), so its minimum over the square is either
// the lines' common perpendicular, when its feet lie inside both segments, or on the square's
// boundary, where one of s, t is 0 or 1 and the problem is a point–segment distance. Both are
// computed; the feet of the perpendicular come from n = (b − a) × (d − c):
//   s = ((c − a) × (d − c))·n / |n|²,   t = ((c − a) × (b − a))·n / |n|²
// which keeps |n|² free of the cancellation of |u|²|v|² − (u·v)² for nearly parallel segments;
// parallel segments (n = 0) and zero-length ones have their minimum on the boundary.
//
// Nothing on the per-pose path touches the heap; the sweep over positions runs on parallel_for.
#pragma once

#include "taut/kinematics.hpp"
#include "taut/parallel.hpp"

#include <Eigen/Core>

#include <array>
#include <cmath>
#include <cstdint>

namespace taut {

constexpr int kMaxShapeFaces = 64;
constexpr int kMaxCablePairs = kMaxCables * (kMaxCables - 1) / 2;
constexpr double kMeetTolerance = 1e-12;  // a pair distance within this share of the coordinates: 0

// Whether two cables at this distance (m; 0: they meet) interfere, for cables of this diameter.
inline bool cables_touch(double distance, double diameter) noexcept { return distance < diameter || distance == 0.0; }

// Closest points of two segments: X(s) and Y(t) as in the header comment.
struct SegmentDistance {
    double distance = NAN;
    double s = NAN;
    double t = NAN;
};

// Closest point of the segment c + t·v, t ∈ [0, 1], to x.
inline double closest_on_segment(const Eigen::Vector3d& x, const Eigen::Vector3d& c, const Eigen::Vector3d& v) noexcept {
    const double vv = v.squaredNorm();
    if (!(vv > 0.0)) return 0.0;
    const double t = (x - c).dot(v) / vv;
    return t < 0.0 ? 0.0 : t > 1.0 ? 1.0 : t;
}

inline SegmentDistance segment_distance(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c,
                                        const Eigen::Vector3d& d) noexcept {
    const Eigen::Vector3d u = b - a, v = d - c;
    SegmentDistance best;
    best.distance = INFINITY;
    const auto consider = [&](double s, double t) {
        const double distance = (a + s * u - c - t * v).norm();
        if (distance < best.distance) best = SegmentDistance{distance, s, t};
    };
    const Eigen::Vector3d normal = u.cross(v);
    const double nn = normal.squaredNorm();
    if (nn > 0.0) {  // the common perpendicular, when its feet lie on both segments
        const Eigen::Vector3d w = c - a;
        const double s = w.cross(v).dot(normal) / nn, t = w.cross(u).dot(normal) / nn;
        if (s >= 0.0 && s <= 1.0 && t >= 0.0 && t <= 1.0) consider(s, t);
    }
    // the square's four edges: each end against the other segment
    consider(0.0, closest_on_segment(a, c, v));
    consider(1.0, closest_on_segment(b, c, v));
    consider(closest_on_segment(c, a, u), 0.0);
    consider(closest_on_segment(d, a, u), 1.0);
    return best;
}

// The platform's convex body K in the platform frame (see the header comment). Built by the Python
// package from the robot file (taut.interference): faces are unit normals with offsets; a plate
// (flat) has its plane n·x = c and faces that are its edges (normals in the plane).
struct PlatformShape {
    int n_faces = 0;  // 0: no platform check
    std::array<Eigen::Vector3d, kMaxShapeFaces> normals{};
    std::array<double, kMaxShapeFaces> offsets{};
    bool flat = false;
    Eigen::Vector3d plane_normal = Eigen::Vector3d::UnitZ();
    double plane_offset = 0.0;
    double tolerance = 1e-9;  // m: how deep a cable must go into K to count
};

namespace detail {

// Whether the open segment x(t) = a + t·(b − a), t ∈ (lo, hi), has a point with n_k·x < c_k − tol on
// every face: the strict interior, shrunk by tol (Cyrus–Beck clipping).
inline bool clip_enters(const PlatformShape& shape, const Eigen::Vector3d& a, const Eigen::Vector3d& b, double lo,
                        double hi) noexcept {
    const Eigen::Vector3d v = b - a;
    for (int k = 0; k < shape.n_faces && lo < hi; ++k) {
        const double start = shape.normals[k].dot(a) - shape.offsets[k] + shape.tolerance;  // < 0 inside
        const double rate = shape.normals[k].dot(v);
        if (rate == 0.0) {
            if (!(start < 0.0)) return false;
        } else if (rate > 0.0) {
            hi = min_of(hi, -start / rate);
        } else {
            lo = max_of(lo, -start / rate);
        }
    }
    return lo < hi;
}

}  // namespace detail

// Whether the segment from a to b (platform frame) enters the body (header comment).
inline bool segment_enters(const PlatformShape& shape, const Eigen::Vector3d& a, const Eigen::Vector3d& b) noexcept {
    if (shape.n_faces == 0) return false;
    if (!shape.flat) return detail::clip_enters(shape, a, b, 0.0, 1.0);
    const double side_a = shape.plane_normal.dot(a) - shape.plane_offset;
    const double side_b = shape.plane_normal.dot(b) - shape.plane_offset;
    const double tol = shape.tolerance;
    if (std::fabs(side_a) <= tol && std::fabs(side_b) <= tol) return detail::clip_enters(shape, a, b, 0.0, 1.0);
    if ((side_a > tol && side_b < -tol) || (side_a < -tol && side_b > tol)) {  // crosses the plane once
        const Eigen::Vector3d x = a + (side_a / (side_a - side_b)) * (b - a);
        for (int k = 0; k < shape.n_faces; ++k)
            if (!(shape.normals[k].dot(x) < shape.offsets[k] - tol)) return false;
        return true;
    }
    return false;
}

// Both ends of every cable's segment at one pose (header comment).
struct CableSegments {
    int count = 0;
    std::array<Eigen::Vector3d, kMaxCables> platform_end{};  // B_i
    std::array<Eigen::Vector3d, kMaxCables> frame_end{};     // b_i, or the pulley's tangent point P_i
};

// Returns -1, or the first cable with no direction (then the segments are unspecified).
inline int cable_segments(const Geometry& g, const Eigen::Vector3d& p, const Eigen::Matrix3d& R,
                          CableSegments& out) noexcept {
    out.count = g.n_cables();
    CableRun run;
    for (int i = 0; i < out.count; ++i) {
        out.platform_end[i] = p + R * g.attachments.col(i);
        if (g.has_pulley(i)) {
            if (!pulley_tangent(g.anchors.col(i), g.pulleys[i], out.platform_end[i], run)) return i;
            out.frame_end[i] = run.exit_point;
        } else {
            out.frame_end[i] = g.anchors.col(i);
            if (!((out.frame_end[i] - out.platform_end[i]).norm() >= kMinCableLength)) return i;
        }
    }
    return -1;
}

// Index of pair (i, j), i < j, in the lexicographic order (0, 1), (0, 2), …, (1, 2), …
inline int pair_index(int i, int j, int m) noexcept { return i * (2 * m - i - 1) / 2 + (j - i - 1); }

// What interferes at a pose; values are append-only.
enum class InterferenceKind : int {
    NONE = 0,             // no cable touches another or enters the platform
    CABLE_CABLE = 1,      // two cables closer than the diameter
    CABLE_PLATFORM = 2,   // a cable enters the platform's body
    NO_DIRECTION = -1,    // a cable has no direction at this pose (nothing checked)
};

struct InterferenceQuery {
    Geometry geometry;
    double diameter = 0.0;                 // m, ≥ 0
    const PlatformShape* shape = nullptr;  // nullptr: no platform check
    // pairs that share an end by design and are not checked; fill with skip_shared_ends()
    std::array<bool, kMaxCablePairs> skip{};
};

// Marks the pairs with the same platform attachment or the same frame anchor (within 1e-12 m).
inline void skip_shared_ends(InterferenceQuery& q) noexcept {
    const Geometry& g = q.geometry;
    const int m = g.n_cables();
    for (int i = 0; i < m; ++i)
        for (int j = i + 1; j < m; ++j)
            q.skip[pair_index(i, j, m)] = (g.attachments.col(i) - g.attachments.col(j)).cwiseAbs().maxCoeff() <= 1e-12 ||
                                          (g.anchors.col(i) - g.anchors.col(j)).cwiseAbs().maxCoeff() <= 1e-12;
}

struct InterferenceReport {
    InterferenceKind kind = InterferenceKind::NONE;  // cable–cable first, when both occur
    int cable_a = -1, cable_b = -1;  // the first interfering pair (i < j); or (cable, -1) for the platform
    int cable_pairs = 0;             // pairs closer than the diameter
    std::uint32_t platform_cables = 0;  // bit i: cable i enters the platform
    double clearance = INFINITY;     // smallest distance over the pairs checked [m]
    std::array<double, kMaxCablePairs> distances{};  // per pair (pair_index), NaN when not checked
};

// Everything at one pose.
inline void interference(const InterferenceQuery& q, const Eigen::Vector3d& p, const Eigen::Matrix3d& R,
                         InterferenceReport& out) noexcept {
    out = InterferenceReport();
    CableSegments seg;
    const int bad = cable_segments(q.geometry, p, R, seg);
    const int m = seg.count;
    for (int k = 0; k < kMaxCablePairs; ++k) out.distances[k] = NAN;
    if (bad >= 0) {
        out.kind = InterferenceKind::NO_DIRECTION;
        out.cable_a = bad;
        return;
    }
    double reach[kMaxCables];  // each segment's largest coordinate: the scale of a pair's rounding
    for (int i = 0; i < m; ++i)
        reach[i] = max_of(seg.platform_end[i].cwiseAbs().maxCoeff(), seg.frame_end[i].cwiseAbs().maxCoeff());
    for (int i = 0; i < m; ++i)
        for (int j = i + 1; j < m; ++j) {
            const int k = pair_index(i, j, m);
            if (q.skip[k]) continue;
            double distance =
                segment_distance(seg.platform_end[i], seg.frame_end[i], seg.platform_end[j], seg.frame_end[j]).distance;
            if (distance <= kMeetTolerance * max_of(reach[i], reach[j])) distance = 0.0;  // they meet, to rounding
            out.distances[k] = distance;
            out.clearance = min_of(out.clearance, distance);
            if (cables_touch(distance, q.diameter)) {
                if (out.cable_pairs == 0) {
                    out.kind = InterferenceKind::CABLE_CABLE;
                    out.cable_a = i;
                    out.cable_b = j;
                }
                ++out.cable_pairs;
            }
        }
    if (q.shape == nullptr || q.shape->n_faces == 0) return;
    for (int i = 0; i < m; ++i) {
        // both ends in the platform frame
        const Eigen::Vector3d a = R.transpose() * (seg.platform_end[i] - p);
        const Eigen::Vector3d b = R.transpose() * (seg.frame_end[i] - p);
        if (!segment_enters(*q.shape, a, b)) continue;
        if (out.kind == InterferenceKind::NONE) {
            out.kind = InterferenceKind::CABLE_PLATFORM;
            out.cable_a = i;
        }
        out.platform_cables |= std::uint32_t{1} << i;
    }
}

// The sweep: k positions (3 values each) × q orientations (row-major 3 × 3 each). A position is
// interference-free when no orientation of the set interferes. Per position: the kind at the first
// interfering orientation (NO_DIRECTION first when a cable has no direction), that orientation and
// pair, and the clearance (the smallest pair distance over the orientations).
struct InterferenceSweepOutput {
    int* kind;         // (k) InterferenceKind values
    int* orientation;  // (k) the first interfering orientation, -1 when none
    int* cable_a;      // (k)
    int* cable_b;      // (k)
    double* clearance; // (k) m
};

inline void interference_sweep(const InterferenceQuery& q, std::ptrdiff_t k, const double* positions, int n_orientations,
                               const double* rotations, int threads, const InterferenceSweepOutput& out) {
    parallel_for(k, threads, 64, [&](std::ptrdiff_t begin, std::ptrdiff_t end) {
        InterferenceReport report;
        for (std::ptrdiff_t s = begin; s < end; ++s) {
            const Eigen::Vector3d p(positions[3 * s], positions[3 * s + 1], positions[3 * s + 2]);
            int kind = static_cast<int>(InterferenceKind::NONE), which = -1, a = -1, b = -1;
            double clearance = INFINITY;
            for (int o = 0; o < n_orientations; ++o) {
                const Eigen::Matrix3d R = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(rotations + 9 * o);
                interference(q, p, R, report);
                clearance = min_of(clearance, report.clearance);
                if (report.kind == InterferenceKind::NONE) continue;
                if (which < 0 || (report.kind == InterferenceKind::NO_DIRECTION && kind > 0)) {
                    kind = static_cast<int>(report.kind);
                    which = o;
                    a = report.cable_a;
                    b = report.cable_b;
                }
            }
            out.kind[s] = kind;
            out.orientation[s] = which;
            out.cable_a[s] = a;
            out.cable_b[s] = b;
            out.clearance[s] = clearance;
        }
    });
}

}  // namespace taut
