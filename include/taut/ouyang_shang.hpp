// The Ouyang–Shang method (Ouyang & Shang 2016) for two redundant cables, m = n + 2.
//
// Reduction (paper eqs. 4–7). Split the cables into n basic ones (columns A₁, invertible) and two
// free ones whose tensions are the plane coordinates (x, y) = (T_f0, T_f1). Then
//     T_basic = A₁⁻¹ w − A₁⁻¹ B (x, y)ᵀ
// and every cable j is an affine function of the point p = (x, y):
//     T_j = g_j + a_j·x + b_j·y          (free cables: g = 0 and (a, b) = (1, 0) or (0, 1))
// Its limits make a strip  lo_j ≤ a_j·x + b_j·y ≤ hi_j  with lo_j = t_min_j − g_j,
// hi_j = t_max_j − g_j. The feasible set is the intersection of the m strips, a convex polygon
// inside the box of the free cables' limits, and the objective is cᵀT = h + λ·p with
// λ = (c_f0, c_f1) + Σ_basic c_j (a_j, b_j), h = Σ_basic c_j g_j.
//
// Choice of free cables. The paper takes the last two cables and assumes the first n columns
// invertible. taut runs LU elimination on [A | w] with complete pivoting: each step takes the
// largest remaining entry as pivot, so the n pivot columns form a well-conditioned A₁ and the two
// columns never chosen are the free cables (ties go to the first entry found, scanning rows, then
// columns, in the current order). A pivot below kRankTolerance · max|A| means rank(A) < n.
// Along a trajectory a caller may prefer two free cables (e.g. the previous sample's) so that the
// plane coordinates do not change without reason: reduce(p, red, preferred) keeps them while the
// smallest pivot of their A₁ (complete pivoting over the other n columns) is at least
// kPreferredPivotRatio times the smallest pivot of the default choice, i.e. while their A₁ is not
// much worse conditioned than the best; otherwise it answers the default. reduce(p, red) is the
// default alone.
//
// Projection (paper §4.1). Fourier–Motzkin elimination of one coordinate: for a direction d, every
// pair of strips (i, j) with non-parallel normals n_i, n_j gives one implied bound. Write
// −d = α·n_i + β·n_j; the half-planes picked by the signs of α and β (upper side for a positive
// coefficient, lower side for a negative one) give  d·p ≥ −(α·s_i + β·s_j),  s the picked sides.
// The largest of these bounds over all pairs is min d·p over the polygon (2-D LP duality), and the
// two lines of the pair that attains it meet at the extreme vertex. With d = ±e_x, ±e_y this is the
// paper's projection: x_min … y_max and the lines meeting at the extreme points (brief §2: the
// largest bound, not the last one found).
//
// Optimal vertex (paper §4.2). The paper's six cases and their mirror images for the other signs of
// λ all ask which two lines meet at the vertex that minimises λ·p. The projection along d = λ
// answers that directly, for every sign of λ: the best pair's intersection p* is a lower bound that
// is attained, so when p* lies in every strip it is the exact optimum (weak duality is the
// certificate). When it does not — the polygon is empty, λ is parallel to an edge (a tie), lines
// are (nearly) parallel, or the polygon is a segment or a point — every vertex (pairwise
// intersection of the 2m lines) is enumerated and checked, which is exact and decides emptiness.
// Ties are broken towards the centre of the optimal set: the midpoint of an optimal edge, and the
// Theorem 1 point when λ = 0 (every feasible point is optimal).
//
// Theorem 1 (paper §4.1): the centre of the polygon's bounding box is feasible whenever the polygon
// is non-empty (it may lie on the boundary).
#pragma once

#include "taut/types.hpp"

#include <cmath>
#include <utility>

namespace taut {
namespace ouyang_shang {

constexpr double kRankTolerance = 1e-11;      // relative pivot size below which rank(A) < n
constexpr double kFeasibilityTolerance = 1e-10;  // relative to the tension scale
constexpr double kParallelTolerance = 1e-13;  // |n_i × n_j| relative to |n_i|·|n_j|
constexpr double kTieTolerance = 1e-12;       // a dual weight this small (relative) is a tie
constexpr double kPreferredPivotRatio = 0.125;  // see "Choice of free cables"

// The problem on the plane of the two free cables.
struct Reduced {
    int m = 0;
    int free_cables[2] = {-1, -1};
    double g[kMaxCables];   // T_j = g_j + a_j x + b_j y
    double a[kMaxCables];
    double b[kMaxCables];
    double lo[kMaxCables];  // lo_j ≤ a_j x + b_j y ≤ hi_j
    double hi[kMaxCables];
    double lambda[2] = {0.0, 0.0};  // cᵀT = h + λ·(x, y)
    double h = 0.0;
    double tolerance = 0.0;  // feasibility tolerance in newtons

    double tension(int j, double x, double y) const noexcept { return g[j] + a[j] * x + b[j] * y; }

    // Largest violation of any strip at (x, y), in newtons (≤ 0 inside).
    double violation(double x, double y) const noexcept {
        double worst = -INFINITY;
        for (int j = 0; j < m; ++j) {
            const double v = a[j] * x + b[j] * y;
            worst = max_of(worst, max_of(lo[j] - v, v - hi[j]));
        }
        return worst;
    }
    bool contains(double x, double y) const noexcept {
        return std::isfinite(x) && std::isfinite(y) && violation(x, y) <= tolerance;
    }
};

namespace detail {

// The reduction with the pivot search kept off the columns of cables keep0 and keep1 (when ≥ 0),
// which then are the free cables; smallest_pivot receives the smallest |pivot|.
inline Status reduce_keeping(const Problem& p, Reduced& red, int keep0, int keep1, double& smallest_pivot) noexcept {
    const int n = p.n_dof(), m = p.n_cables();
    // LU with complete pivoting of [A | w], row-major; columns are swapped physically and
    // cable[c] remembers which cable sits in column c.
    double M[kMaxDof][kMaxCables + 1];
    int cable[kMaxCables];
    double a_max = 0.0;
    for (int i = 0; i < n; ++i) {
        for (int j = 0; j < m; ++j) {
            M[i][j] = p.A(i, j);
            a_max = max_of(a_max, std::fabs(M[i][j]));
        }
        M[i][m] = p.w[i];
    }
    for (int j = 0; j < m; ++j) cable[j] = j;
    if (!(a_max > 0.0)) return Status::RANK_DEFICIENT;
    int search_end = m;  // the pivot search covers columns [k, search_end)
    if (keep0 >= 0) {
        const int keep[2] = {keep0, keep1};
        for (int t = 0; t < 2; ++t) {  // move the kept cables to columns n and n + 1
            int c = 0;
            while (cable[c] != keep[t]) ++c;
            const int target = n + t;
            if (c == target) continue;
            for (int i = 0; i < n; ++i) std::swap(M[i][c], M[i][target]);
            std::swap(cable[c], cable[target]);
        }
        search_end = n;
    }
    smallest_pivot = INFINITY;
    for (int k = 0; k < n; ++k) {
        int best_row = k, best_col = k;
        double best = -1.0;
        for (int i = k; i < n; ++i)
            for (int c = k; c < search_end; ++c) {
                const double v = std::fabs(M[i][c]);
                if (v > best) { best = v; best_row = i; best_col = c; }
            }
        if (!(best > kRankTolerance * a_max)) return Status::RANK_DEFICIENT;
        smallest_pivot = min_of(smallest_pivot, best);
        if (best_row != k)
            for (int c = 0; c <= m; ++c) std::swap(M[k][c], M[best_row][c]);
        if (best_col != k) {
            for (int i = 0; i < n; ++i) std::swap(M[i][k], M[i][best_col]);
            std::swap(cable[k], cable[best_col]);
        }
        const double inv_pivot = 1.0 / M[k][k];
        for (int i = k + 1; i < n; ++i) {
            const double f = M[i][k] * inv_pivot;
            if (f == 0.0) continue;
            for (int c = k + 1; c <= m; ++c) M[i][c] -= f * M[k][c];
        }
    }
    // Back substitution for the free columns n, n + 1 and for w (column m): A₁⁻¹B and A₁⁻¹w.
    double X[kMaxDof][3];
    const int rhs[3] = {n, n + 1, m};
    for (int i = n - 1; i >= 0; --i) {
        const double inv_pivot = 1.0 / M[i][i];
        for (int r = 0; r < 3; ++r) {
            double v = M[i][rhs[r]];
            for (int c = i + 1; c < n; ++c) v -= M[i][c] * X[c][r];
            X[i][r] = v * inv_pivot;
        }
    }
    // x is the lower-numbered free cable, y the other.
    const bool swap_xy = cable[n] > cable[n + 1];
    const int fx = swap_xy ? cable[n + 1] : cable[n], fy = swap_xy ? cable[n] : cable[n + 1];
    red.m = m;
    red.free_cables[0] = fx;
    red.free_cables[1] = fy;
    red.g[fx] = 0.0; red.a[fx] = 1.0; red.b[fx] = 0.0;
    red.g[fy] = 0.0; red.a[fy] = 0.0; red.b[fy] = 1.0;
    for (int i = 0; i < n; ++i) {
        const int j = cable[i];
        red.g[j] = X[i][2];
        red.a[j] = -X[i][swap_xy ? 1 : 0];
        red.b[j] = -X[i][swap_xy ? 0 : 1];
    }
    double scale = 1.0, lx = p.cost[fx], ly = p.cost[fy], h = 0.0;
    for (int j = 0; j < m; ++j) {
        red.lo[j] = p.t_min[j] - red.g[j];
        red.hi[j] = p.t_max[j] - red.g[j];
        scale = max_of(scale, max_of(std::fabs(p.t_min[j]), std::fabs(p.t_max[j])));
        scale = max_of(scale, std::fabs(red.g[j]));
        if (j != fx && j != fy) {
            lx += p.cost[j] * red.a[j];
            ly += p.cost[j] * red.b[j];
            h += p.cost[j] * red.g[j];
        }
    }
    red.lambda[0] = lx;
    red.lambda[1] = ly;
    red.h = h;
    red.tolerance = kFeasibilityTolerance * scale;
    return Status::OPTIMAL;
}

}  // namespace detail

// Reduction (eqs. 4–7). Returns RANK_DEFICIENT when rank(A) < n, else OPTIMAL (meaning: done).
inline Status reduce(const Problem& p, Reduced& red) noexcept {
    double smallest_pivot;
    return detail::reduce_keeping(p, red, -1, -1, smallest_pivot);
}

// The same, keeping the cables preferred[0], preferred[1] free while their A₁ is well conditioned
// (see "Choice of free cables"); preferred = {-1, -1} is the default choice.
inline Status reduce(const Problem& p, Reduced& red, const int preferred[2]) noexcept {
    double best_pivot;
    const Status status = detail::reduce_keeping(p, red, -1, -1, best_pivot);
    if (!succeeded(status) || preferred[0] < 0 || preferred[1] < 0) return status;
    const bool in_order = preferred[0] < preferred[1];
    const int f0 = in_order ? preferred[0] : preferred[1], f1 = in_order ? preferred[1] : preferred[0];
    if (red.free_cables[0] == f0 && red.free_cables[1] == f1) return status;
    Reduced kept;
    double kept_pivot;
    if (succeeded(detail::reduce_keeping(p, kept, f0, f1, kept_pivot)) && kept_pivot >= kPreferredPivotRatio * best_pivot)
        red = kept;
    return status;
}

// The result of projecting the polygon on one direction: min d·p and the lines that attain it.
struct Extreme {
    double value = -INFINITY;  // the largest implied lower bound on d·p
    int strip[2] = {-1, -1};   // the pair of strips whose lines meet at the extreme vertex
    bool upper[2] = {false, false};  // which side of each strip (hi or lo) is the line
    double weight[2] = {0.0, 0.0};   // |α|, |β|: the dual weights of the two lines
    double x = NAN, y = NAN;         // the lines' intersection
    bool tie() const noexcept {
        const double big = max_of(weight[0], weight[1]);
        return min_of(weight[0], weight[1]) <= kTieTolerance * big;
    }
};

// Fourier–Motzkin projection along d: see the header comment.
inline Extreme project(const Reduced& red, double dx, double dy) noexcept {
    Extreme e;
    const int m = red.m;
    for (int i = 0; i < m; ++i) {
        const double ai = red.a[i], bi = red.b[i];
        const double ni = std::fabs(ai) + std::fabs(bi);
        for (int j = i + 1; j < m; ++j) {
            const double aj = red.a[j], bj = red.b[j];
            const double D = ai * bj - bi * aj;
            if (!(std::fabs(D) > kParallelTolerance * ni * (std::fabs(aj) + std::fabs(bj)))) continue;
            const double inv_D = 1.0 / D;
            const double alpha = (dy * aj - dx * bj) * inv_D;
            const double beta = (dx * bi - dy * ai) * inv_D;
            const double si = alpha >= 0.0 ? red.hi[i] : red.lo[i];
            const double sj = beta >= 0.0 ? red.hi[j] : red.lo[j];
            const double bound = -(alpha * si + beta * sj);
            if (bound > e.value) {
                e.value = bound;
                e.strip[0] = i; e.strip[1] = j;
                e.upper[0] = alpha >= 0.0; e.upper[1] = beta >= 0.0;
                e.weight[0] = std::fabs(alpha); e.weight[1] = std::fabs(beta);
                e.x = (si * bj - bi * sj) * inv_D;
                e.y = (ai * sj - si * aj) * inv_D;
            }
        }
    }
    return e;
}

// The projection of §4.1: the polygon's x- and y-ranges and the lines at its extreme points.
struct Projection {
    Extreme x_min, x_max, y_min, y_max;  // x_max.value and y_max.value hold the maximum itself
};

inline Projection project_axes(const Reduced& red) noexcept {
    Projection p;
    p.x_min = project(red, 1.0, 0.0);
    p.x_max = project(red, -1.0, 0.0);
    p.x_max.value = -p.x_max.value;
    p.y_min = project(red, 0.0, 1.0);
    p.y_max = project(red, 0.0, -1.0);
    p.y_max.value = -p.y_max.value;
    return p;
}

// A point of the plane and the verdict on it.
struct PlanePoint {
    Status status = Status::NOT_RUN;
    double x = NAN, y = NAN;
};

// Exact fallback: every vertex of the polygon is the intersection of two lines of different strips.
// Enumerates them all (O(m³)) and returns the optimum of λ·p (centre of the optimal set on ties),
// or, with theorem1 set, the centre of the bounding box; INFEASIBLE when there is no vertex.
inline PlanePoint enumerate_vertices(const Reduced& red, bool theorem1) noexcept {
    const int m = red.m;
    const double l0 = red.lambda[0], l1 = red.lambda[1];
    constexpr int kMaxVertices = 2 * kMaxCables * (kMaxCables - 1);  // 4 per pair of strips
    double vx[kMaxVertices], vy[kMaxVertices], vobj[kMaxVertices];
    int count = 0;
    double best = INFINITY;
    for (int i = 0; i < m; ++i) {
        const double ai = red.a[i], bi = red.b[i];
        const double ni = std::fabs(ai) + std::fabs(bi);
        for (int j = i + 1; j < m; ++j) {
            const double aj = red.a[j], bj = red.b[j];
            const double D = ai * bj - bi * aj;
            if (!(std::fabs(D) > kParallelTolerance * ni * (std::fabs(aj) + std::fabs(bj)))) continue;
            for (int side = 0; side < 4; ++side) {
                const double si = (side & 1) ? red.hi[i] : red.lo[i];
                const double sj = (side & 2) ? red.hi[j] : red.lo[j];
                const double x = (si * bj - bi * sj) / D;
                const double y = (ai * sj - si * aj) / D;
                if (!red.contains(x, y)) continue;
                vx[count] = x; vy[count] = y; vobj[count] = l0 * x + l1 * y;
                best = min_of(best, vobj[count]);
                ++count;
            }
        }
    }
    PlanePoint out;
    if (count == 0) { out.status = Status::INFEASIBLE; return out; }
    const double lambda_size = std::fabs(l0) + std::fabs(l1);
    if (theorem1 || !(lambda_size > 0.0)) {
        double x0 = INFINITY, x1 = -INFINITY, y0 = INFINITY, y1 = -INFINITY;
        for (int k = 0; k < count; ++k) {
            x0 = min_of(x0, vx[k]); x1 = max_of(x1, vx[k]);
            y0 = min_of(y0, vy[k]); y1 = max_of(y1, vy[k]);
        }
        out.x = 0.5 * (x0 + x1);
        out.y = 0.5 * (y0 + y1);
    } else {
        // The optimal set is a vertex or an edge; along the edge (direction ⟂ λ) take its midpoint.
        const double tie = lambda_size * red.tolerance;
        int lo_k = -1, hi_k = -1;
        double t_lo = INFINITY, t_hi = -INFINITY;
        for (int k = 0; k < count; ++k) {
            if (vobj[k] > best + tie) continue;
            const double t = -l1 * vx[k] + l0 * vy[k];
            if (t < t_lo) { t_lo = t; lo_k = k; }
            if (t > t_hi) { t_hi = t; hi_k = k; }
        }
        out.x = 0.5 * (vx[lo_k] + vx[hi_k]);
        out.y = 0.5 * (vy[lo_k] + vy[hi_k]);
    }
    out.status = red.contains(out.x, out.y) ? Status::OPTIMAL : Status::NUMERICAL_ERROR;
    return out;
}

// λ below this (relative to the cost's size) is zero: every feasible point is optimal.
inline bool objective_is_flat(const Reduced& red, const Problem& p) noexcept {
    double c_size = 0.0;
    for (int j = 0; j < red.m; ++j) c_size += std::fabs(p.cost[j]) * (1.0 + std::fabs(red.a[j]) + std::fabs(red.b[j]));
    return std::fabs(red.lambda[0]) + std::fabs(red.lambda[1]) <= 1e-13 * c_size;
}

// The LP optimum on the plane.
inline PlanePoint optimum(const Reduced& red, const Problem& p) noexcept {
    if (objective_is_flat(red, p)) return enumerate_vertices(red, true);
    const Extreme e = project(red, red.lambda[0], red.lambda[1]);
    if (e.strip[0] >= 0 && !e.tie() && red.contains(e.x, e.y)) return {Status::OPTIMAL, e.x, e.y};
    // The y-range of §4.1 proves emptiness cheaply (y_min > y_max is a Fourier–Motzkin certificate).
    const double y_min = project(red, 0.0, 1.0).value, y_max = -project(red, 0.0, -1.0).value;
    if (y_min > y_max + red.tolerance) return {Status::INFEASIBLE, NAN, NAN};
    return enumerate_vertices(red, false);
}

// The paper's Theorem 1 point: the centre of the bounding box found by the projection.
inline PlanePoint theorem1_point(const Reduced& red) noexcept {
    const Projection pr = project_axes(red);
    const double x = 0.5 * (pr.x_min.value + pr.x_max.value);
    const double y = 0.5 * (pr.y_min.value + pr.y_max.value);
    if (pr.y_min.value <= pr.y_max.value + red.tolerance && pr.x_min.value <= pr.x_max.value + red.tolerance &&
        red.contains(x, y))
        return {Status::FEASIBLE, x, y};
    // Empty, or a box edge came from nearly parallel lines: decide exactly.
    PlanePoint v = enumerate_vertices(red, true);
    if (v.status == Status::OPTIMAL) v.status = Status::FEASIBLE;
    return v;
}

}  // namespace ouyang_shang
}  // namespace taut
