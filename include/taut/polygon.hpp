// The feasible polygon of two redundant cables (r = 2), on the plane of ouyang_shang::reduce.
//
// On that plane (x, y) = (T_f0, T_f1), the tensions of the free cables, and cable j's limits are the
// strip lo_j ≤ a_j·x + b_j·y ≤ hi_j. The feasible set is the box of the free cables' own limits
// clipped by the 2(m − 2) half-planes of the basic cables' strips. Clipping a convex polygon by one
// half-plane (Sutherland–Hodgman) adds at most one vertex, so the polygon has at most
// 4 + 2(m − 2) = 2m vertices and costs O(m²), on fixed arrays.
//
// Kinds and tolerances (tol = Reduced::tolerance.base(), newtons; strip sides are widened by their
// own τ, types.hpp). On the plane a step of length ε moves
// cable j's tension by up to |(a_j, b_j)|·ε, so distances on the plane are judged against
// ε_p = tol / max(1, max_j |(a_j, b_j)|): vertices closer than ε_p are one, and a vertex within ε_p
// of the line through its neighbours is no corner. The polygon clipped exactly is a POLYGON when it
// keeps an area above ε_p · (its bounding box's longer side), i.e. when it is wider than about ε_p. Otherwise the set is at most a sliver. Whether it exists at all is
// decided as for the other r = 2 methods, by ouyang_shang::decide (the polygon with its strips
// widened by tol is non-empty); if not, it is EMPTY. Its shape comes from
// clipping again with every half-plane widened by δ = kRelaxation·τ and by 2δ. Widening a point
// by δ gives a small polygon v + δ·K around it (K set by the lines through v), so its size doubles
// from δ to 2δ, while a segment keeps its length: when the diameter grows by more than half it is a
// POINT, located at v = 2·c(δ) − c(2δ) from the vertex means c (exact for that homothety; c(δ)
// itself if v falls outside the tolerance), else a SEGMENT between the two vertices of the δ-clip
// farthest apart. When even the δ-clip is empty (the set exists only within the tolerance) it is
// the POINT the enumeration found. So every vertex reported satisfies every strip within the
// tolerance that ouyang_shang::Reduced::contains accepts; a segment's ends lie within about δ of
// the exact ones.
//
// Area and centroid. The shoelace sums, taken about the first vertex against cancellation:
//     area = ½ Σ_i c_i,   centroid = Σ_i (v_i + v_{i+1}) c_i / (6·area),   c_i = v_i × v_{i+1}.
// Degenerate kinds have area 0; their centroid is the segment's midpoint or the point itself.
// Affine maps keep area centroids and midpoints, and any two choices of free cables are related by
// an affine map of the plane, so the centroid's tensions do not depend on which cables are free
// (unlike the Theorem 1 point, the centre of the bounding box).
//
// Min-norm on the polygon. With T_j = g_j + a_j·x + b_j·y the objective ½ Σ_j d_j²(T_j − T_ref,j)²
// is q(p) = ½ pᵀH p + fᵀp + const,  H = Σ_j d_j² (a_j, b_j)ᵀ(a_j, b_j),  f = Σ_j d_j² (g_j − T_ref,j)(a_j, b_j)ᵀ,
// and H is positive definite (the free cables alone give diag(d_f0², d_f1²)). Its minimiser over a
// convex polygon is −H⁻¹f when that lies inside; otherwise it lies on the boundary and is the best
// of the minimisers of q on the edges, each a clamped 1-D quadratic. Exact, O(m + vertices), for a
// POLYGON; a POINT or SEGMENT is only as exact as its widening, and solve() gives those to qp.hpp.
// solve() finds min-norm without the polygon (closest_point.hpp) and comes here only for a set that
// exists only within rounding.
#pragma once

#include "taut/ouyang_shang.hpp"
#include "taut/types.hpp"

#include <cmath>

namespace taut {

enum class PolygonKind : int {
    EMPTY = 0,    // no feasible tensions
    POINT = 1,    // one vertex
    SEGMENT = 2,  // two vertices
    POLYGON = 3,  // three or more, counter-clockwise
};

inline const char* polygon_kind_name(PolygonKind k) noexcept {
    switch (k) {
        case PolygonKind::EMPTY: return "empty";
        case PolygonKind::POINT: return "point";
        case PolygonKind::SEGMENT: return "segment";
        case PolygonKind::POLYGON: return "polygon";
    }
    return "unknown";
}

constexpr int kMaxPolygonVertices = 2 * kMaxCables;

// The feasible set on the plane of the free cables (x = T_free_cables[0], y = T_free_cables[1]).
struct FeasiblePolygon {
    PolygonKind kind = PolygonKind::EMPTY;
    int count = 0;                   // vertices: 0, 1, 2, or ≥ 3 in counter-clockwise order
    double x[kMaxPolygonVertices];
    double y[kMaxPolygonVertices];
    double area = 0.0;               // N²
    double centroid[2] = {NAN, NAN}; // area centroid; midpoint of a segment; the point itself
};

namespace polygon {

constexpr double kRelaxation = 0.5;  // see "Kinds and tolerances"
constexpr double kPointGrowth = 1.5;  // diameter(2δ) / diameter(δ) above this: a point
constexpr double kFarRange = 1e6;     // a free cable's range beyond this · S is clipped to the polygon's extent

namespace detail {

// A convex polygon while it is being clipped; rounding can add a few nearly coincident vertices
// beyond the 2m of exact arithmetic, which the clean-up after each clip removes.
constexpr int kRingCapacity = 2 * kMaxPolygonVertices + 8;
struct Ring {
    int count = 0;
    double x[kRingCapacity];
    double y[kRingCapacity];
    void push(double px, double py) noexcept {
        if (count < kRingCapacity) { x[count] = px; y[count] = py; ++count; }
    }
};

// The part of `in` where a·x + b·y ≤ c.
inline void clip(const Ring& in, double a, double b, double c, Ring& out) noexcept {
    out.count = 0;
    const int k = in.count;
    for (int i = 0; i < k; ++i) {
        const int j = i + 1 == k ? 0 : i + 1;
        const double si = a * in.x[i] + b * in.y[i] - c, sj = a * in.x[j] + b * in.y[j] - c;
        const bool inside_i = si <= 0.0, inside_j = sj <= 0.0;
        if (inside_i) out.push(in.x[i], in.y[i]);
        if (inside_i != inside_j) {
            const double t = si / (si - sj);
            out.push(in.x[i] + t * (in.x[j] - in.x[i]), in.y[i] + t * (in.y[j] - in.y[i]));
        }
    }
}

inline double distance(double x0, double y0, double x1, double y1) noexcept { return std::hypot(x1 - x0, y1 - y0); }

// ε_p of "Kinds and tolerances": a distance on the plane that moves no tension by more than tol.
inline double plane_tolerance(const ouyang_shang::Reduced& red) noexcept {
    double steepest = 1.0;
    for (int j = 0; j < red.m; ++j) steepest = max_of(steepest, std::hypot(red.a[j], red.b[j]));
    return red.tolerance.base() / steepest;
}

// Removes vertices within tol of their predecessor and vertices within tol of the line through
// their neighbours (no corner).
inline void clean(Ring& r, double tol) noexcept {
    int k = 0;
    for (int i = 0; i < r.count; ++i) {
        if (k > 0 && distance(r.x[k - 1], r.y[k - 1], r.x[i], r.y[i]) <= tol) continue;
        r.x[k] = r.x[i]; r.y[k] = r.y[i]; ++k;
    }
    while (k > 1 && distance(r.x[k - 1], r.y[k - 1], r.x[0], r.y[0]) <= tol) --k;
    r.count = k;
    bool removed = true;
    while (removed && r.count > 2) {
        removed = false;
        for (int i = 0; i < r.count && r.count > 2; ++i) {
            const int h = i == 0 ? r.count - 1 : i - 1, j = i + 1 == r.count ? 0 : i + 1;
            const double ex = r.x[j] - r.x[h], ey = r.y[j] - r.y[h];
            const double length = std::hypot(ex, ey);
            const double off = std::fabs(ex * (r.y[i] - r.y[h]) - ey * (r.x[i] - r.x[h]));
            if (off <= tol * length) {
                for (int t = i; t + 1 < r.count; ++t) { r.x[t] = r.x[t + 1]; r.y[t] = r.y[t + 1]; }
                --r.count;
                removed = true;
                --i;
            }
        }
    }
}

// The box of the free cables clipped by every basic cable's strip, all sides widened by relax·τ;
// vertices closer than `merge` are one.
// A free cable whose range is far beyond the tension scale (a limit of 1e12 N for "none") would put its
// size into the rounding of every vertex clipped off the box: its side of the box then starts at the
// polygon's own extent (the Fourier–Motzkin projection of §4.1, a hair wider).
inline void clip_strips(const ouyang_shang::Reduced& red, double relax, double merge, Ring& out) noexcept {
    const int fx = red.free_cables[0], fy = red.free_cables[1];
    const double far = kFarRange * red.tolerance.scale;
    const auto extent = [&](double dx, double dy) { return ouyang_shang::project(red, dx, dy, relax).value; };
    const auto hair = [](double v) { return 1e-9 * (1.0 + std::fabs(v)); };
    double x0 = red.lo[fx] - relax * red.tol_low, x1 = red.hi[fx] + relax * red.tol_hi[fx];
    double y0 = red.lo[fy] - relax * red.tol_low, y1 = red.hi[fy] + relax * red.tol_hi[fy];
    if (x1 - x0 > far) {
        const double px0 = extent(1.0, 0.0), px1 = -extent(-1.0, 0.0);
        if (std::isfinite(px0)) x0 = max_of(x0, px0 - hair(px0));
        if (std::isfinite(px1)) x1 = min_of(x1, px1 + hair(px1));
    }
    if (y1 - y0 > far) {
        const double py0 = extent(0.0, 1.0), py1 = -extent(0.0, -1.0);
        if (std::isfinite(py0)) y0 = max_of(y0, py0 - hair(py0));
        if (std::isfinite(py1)) y1 = min_of(y1, py1 + hair(py1));
    }
    out.count = 0;
    if (!(x0 <= x1 && y0 <= y1)) return;
    out.push(x0, y0); out.push(x1, y0); out.push(x1, y1); out.push(x0, y1);
    Ring other;
    Ring* a = &out;
    Ring* b = &other;
    for (int j = 0; j < red.m; ++j) {
        if (j == fx || j == fy) continue;
        clip(*a, red.a[j], red.b[j], red.hi[j] + relax * red.tol_hi[j], *b);
        clean(*b, merge);
        clip(*b, -red.a[j], -red.b[j], -red.lo[j] + relax * red.tol_low, *a);
        clean(*a, merge);
        if (a->count == 0) break;
    }
}

// The largest distance between two vertices, and which.
inline double diameter(const Ring& r, int& i0, int& i1) noexcept {
    double longest = 0.0;
    i0 = i1 = 0;
    for (int i = 0; i < r.count; ++i)
        for (int j = i + 1; j < r.count; ++j) {
            const double d = distance(r.x[i], r.y[i], r.x[j], r.y[j]);
            if (d > longest) { longest = d; i0 = i; i1 = j; }
        }
    return longest;
}

inline void vertex_mean(const Ring& r, double& x, double& y) noexcept {
    x = y = 0.0;
    for (int i = 0; i < r.count; ++i) { x += r.x[i]; y += r.y[i]; }
    x /= r.count;
    y /= r.count;
}

// Twice the signed area, taken about the first vertex.
inline double twice_area(const Ring& r) noexcept {
    double sum = 0.0;
    for (int i = 1; i + 1 < r.count; ++i)
        sum += (r.x[i] - r.x[0]) * (r.y[i + 1] - r.y[0]) - (r.x[i + 1] - r.x[0]) * (r.y[i] - r.y[0]);
    return sum;
}

}  // namespace detail

// Builds the feasible polygon.
inline void build(const ouyang_shang::Reduced& red, FeasiblePolygon& out) noexcept {
    const double plane_tol = detail::plane_tolerance(red);
    detail::Ring ring;
    detail::clip_strips(red, 0.0, plane_tol, ring);
    double twice = 0.0, side = 0.0;
    if (ring.count >= 3) {
        twice = detail::twice_area(ring);
        double x0 = INFINITY, x1 = -INFINITY, y0 = INFINITY, y1 = -INFINITY;
        for (int i = 0; i < ring.count; ++i) {
            x0 = min_of(x0, ring.x[i]); x1 = max_of(x1, ring.x[i]);
            y0 = min_of(y0, ring.y[i]); y1 = max_of(y1, ring.y[i]);
        }
        side = max_of(x1 - x0, y1 - y0);
    }
    out.area = 0.0;
    out.centroid[0] = out.centroid[1] = NAN;
    if (ring.count >= 3 && 0.5 * twice > plane_tol * side && ring.count <= kMaxPolygonVertices) {
        out.kind = PolygonKind::POLYGON;
        out.count = ring.count;
        double cx = 0.0, cy = 0.0;
        for (int i = 0; i < ring.count; ++i) {
            out.x[i] = ring.x[i];
            out.y[i] = ring.y[i];
            if (i >= 1 && i + 1 < ring.count) {
                const double ux = ring.x[i] - ring.x[0], uy = ring.y[i] - ring.y[0];
                const double vx = ring.x[i + 1] - ring.x[0], vy = ring.y[i + 1] - ring.y[0];
                const double c = ux * vy - vx * uy;
                cx += (ux + vx) * c;
                cy += (uy + vy) * c;
            }
        }
        out.area = 0.5 * twice;
        out.centroid[0] = ring.x[0] + cx / (3.0 * twice);
        out.centroid[1] = ring.y[0] + cy / (3.0 * twice);
        return;
    }
    // At most a sliver: the plane methods' verdict, then the shape from the widened strips.
    const ouyang_shang::PlanePoint any = ouyang_shang::decide(red, true);
    if (!succeeded(any.status)) {
        out.kind = PolygonKind::EMPTY;
        out.count = 0;
        return;
    }
    // Widened clips keep their small vertices apart, so that their shapes scale with the widening.
    detail::clip_strips(red, kRelaxation, 1e-3 * plane_tol, ring);
    if (ring.count == 0) {
        out.kind = PolygonKind::POINT;
        out.count = 1;
        out.x[0] = out.centroid[0] = any.x;
        out.y[0] = out.centroid[1] = any.y;
        return;
    }
    detail::Ring wider;
    detail::clip_strips(red, 2.0 * kRelaxation, 1e-3 * plane_tol, wider);
    int i0 = 0, i1 = 0;
    const double longest = detail::diameter(ring, i0, i1);
    int j0, j1;
    if (detail::diameter(wider, j0, j1) > kPointGrowth * longest) {
        double cx, cy, wx, wy;
        detail::vertex_mean(ring, cx, cy);
        detail::vertex_mean(wider, wx, wy);
        const double vx = 2.0 * cx - wx, vy = 2.0 * cy - wy;
        const bool extrapolated = red.contains(vx, vy);
        out.kind = PolygonKind::POINT;
        out.count = 1;
        out.x[0] = out.centroid[0] = extrapolated ? vx : cx;
        out.y[0] = out.centroid[1] = extrapolated ? vy : cy;
        return;
    }
    // The segment from its lower-left end (smaller x, then smaller y).
    const bool first_is_lower = ring.x[i0] < ring.x[i1] || (ring.x[i0] == ring.x[i1] && ring.y[i0] <= ring.y[i1]);
    const int a = first_is_lower ? i0 : i1, b = first_is_lower ? i1 : i0;
    out.kind = PolygonKind::SEGMENT;
    out.count = 2;
    out.x[0] = ring.x[a]; out.y[0] = ring.y[a];
    out.x[1] = ring.x[b]; out.y[1] = ring.y[b];
    out.centroid[0] = 0.5 * (out.x[0] + out.x[1]);
    out.centroid[1] = 0.5 * (out.y[0] + out.y[1]);
}

// The centroid as a plane point: FEASIBLE, or INFEASIBLE for an empty polygon.
inline ouyang_shang::PlanePoint centroid_point(const FeasiblePolygon& poly) noexcept {
    if (poly.kind == PolygonKind::EMPTY) return {Status::INFEASIBLE, NAN, NAN};
    return {Status::FEASIBLE, poly.centroid[0], poly.centroid[1]};
}

// The minimiser of ½ Σ_j d2_j (T_j − ref_j)² over the polygon (see the header comment); d2 (the
// squared weights) and ref point at m values, or are null for ones and zeros.
inline ouyang_shang::PlanePoint min_norm_point(const ouyang_shang::Reduced& red, const FeasiblePolygon& poly,
                                               const double* d2, const double* ref) noexcept {
    if (poly.kind == PolygonKind::EMPTY) return {Status::INFEASIBLE, NAN, NAN};
    if (poly.kind == PolygonKind::POINT) return {Status::OPTIMAL, poly.x[0], poly.y[0]};
    double hxx = 0.0, hxy = 0.0, hyy = 0.0, fx = 0.0, fy = 0.0;
    for (int j = 0; j < red.m; ++j) {
        const double d = d2 ? d2[j] : 1.0, e = red.g[j] - (ref ? ref[j] : 0.0);
        hxx += d * red.a[j] * red.a[j];
        hxy += d * red.a[j] * red.b[j];
        hyy += d * red.b[j] * red.b[j];
        fx += d * e * red.a[j];
        fy += d * e * red.b[j];
    }
    const double plane_tol = detail::plane_tolerance(red);
    const auto q = [&](double x, double y) { return 0.5 * (hxx * x * x + 2.0 * hxy * x * y + hyy * y * y) + fx * x + fy * y; };
    if (poly.kind == PolygonKind::POLYGON) {
        const double det = hxx * hyy - hxy * hxy;
        const double ux = (hxy * fy - hyy * fx) / det, uy = (hxy * fx - hxx * fy) / det;
        bool inside = std::isfinite(ux) && std::isfinite(uy);
        for (int i = 0; i < poly.count && inside; ++i) {
            const int j = i + 1 == poly.count ? 0 : i + 1;
            const double ex = poly.x[j] - poly.x[i], ey = poly.y[j] - poly.y[i];
            inside = ex * (uy - poly.y[i]) - ey * (ux - poly.x[i]) >= -plane_tol * std::hypot(ex, ey);
        }
        if (inside) return {Status::OPTIMAL, ux, uy};
    }
    // On the boundary: the best edge minimiser (a segment is one edge, walked both ways).
    double best = INFINITY, bx = NAN, by = NAN;
    for (int i = 0; i < poly.count; ++i) {
        const int j = i + 1 == poly.count ? 0 : i + 1;
        const double vx = poly.x[i], vy = poly.y[i], ex = poly.x[j] - vx, ey = poly.y[j] - vy;
        const double curvature = hxx * ex * ex + 2.0 * hxy * ex * ey + hyy * ey * ey;
        const double slope = ex * (hxx * vx + hxy * vy + fx) + ey * (hxy * vx + hyy * vy + fy);
        double t = curvature > 0.0 ? -slope / curvature : 0.0;
        t = t < 0.0 ? 0.0 : (t > 1.0 ? 1.0 : t);
        const double px = vx + t * ex, py = vy + t * ey, value = q(px, py);
        if (value < best) { best = value; bx = px; by = py; }
    }
    return {Status::OPTIMAL, bx, by};
}

// The tensions (m) of a point of the polygon, within the limits and balancing w. A vertex lies on two
// strip lines, and far out on the plane (a cable given 1e12 N) its plane coordinates carry rounding
// that moves the small tensions by more than τ: so when snapping onto the limits fails, the two
// cables nearest their limits (relative to τ) are set on them and the other n re-solved from A·T = w
// (the exactness of solve.hpp's final check, for a point whose cables on limits are known).
// False when even that leaves a cable farther than τ outside its limits.
// exact: re-solve even when the plane point's tensions snap (a vertex known only to within the
// widening, such as a segment's end).
inline bool point_tensions(const Problem& p, const ouyang_shang::Reduced& red, double x, double y, Tensions& T,
                           bool exact = false) noexcept {
    const int n = p.n_dof(), m = p.n_cables();
    T.resize(m);
    red.tensions(p, x, y, T.data());
    Tensions plain = T;
    if (!exact && snap_to_limits(p, red.tolerance, T)) return true;
    T = plain;
    // The cables by nearness to a limit (relative to τ); the vertex's two are among the first few.
    int order[kMaxCables];
    double nearness[kMaxCables], value[kMaxCables];
    for (int j = 0; j < m; ++j) {
        const double below = std::fabs(T[j] - p.t_min[j]) / red.tolerance.at(p.t_min[j]);
        const double above = std::fabs(T[j] - p.t_max[j]) / red.tolerance.at(p.t_max[j]);
        nearness[j] = min_of(below, above);
        value[j] = below <= above ? p.t_min[j] : p.t_max[j];
        order[j] = j;
    }
    for (int i = 1; i < m; ++i)
        for (int k = i; k > 0 && nearness[order[k]] < nearness[order[k - 1]]; --k) {
            const int swap = order[k]; order[k] = order[k - 1]; order[k - 1] = swap;
        }
    // Set a pair on its limits and solve the rest; several cables may be on limits at a degenerate
    // vertex, so try the pairs of the nearest four until the rest is a basis.
    const int candidates = m < 4 ? m : 4;
    for (int a = 0; a < candidates; ++a)
        for (int b = a + 1; b < candidates; ++b) {
            const int f0 = order[a], f1 = order[b];
            int columns[kMaxDof], k = 0;
            for (int j = 0; j < m && k < n; ++j)
                if (j != f0 && j != f1) columns[k++] = j;
            const Wrench rhs = p.w - p.A.col(f0) * value[f0] - p.A.col(f1) * value[f1];
            StructureMatrix B(n, n);
            for (int c = 0; c < n; ++c) B.col(c) = p.A.col(columns[c]);
            Tableau t;
            if (!eliminate(B, rhs, t)) continue;
            T[f0] = value[f0];
            T[f1] = value[f1];
            for (int r = 0; r < n; ++r) T[columns[t.basic_of_row[r]]] = t.rhs(r);
            if (snap_to_limits(p, red.tolerance, T)) return true;
            T = plain;
        }
    return false;
}

// The centroid's tensions (m): for a segment, the midpoint of its ends' exact tensions
// (point_tensions), so that it is exact although the ends are only known to within the widening on
// the plane, when both ends are exact vertices; otherwise the plane point's. False as point_tensions.
inline bool centroid_tensions(const Problem& p, const ouyang_shang::Reduced& red, const FeasiblePolygon& poly,
                              Tensions& T) noexcept {
    if (poly.kind == PolygonKind::SEGMENT) {
        Tensions other;
        if (point_tensions(p, red, poly.x[0], poly.y[0], T, true) &&
            point_tensions(p, red, poly.x[1], poly.y[1], other, true)) {
            T = 0.5 * (T + other);
            return true;
        }
        // A sliver whose ends are no exact vertices (feasible only within τ): the plane point's.
    }
    return point_tensions(p, red, poly.centroid[0], poly.centroid[1], T);
}

}  // namespace polygon
}  // namespace taut
