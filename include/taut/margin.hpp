// Max-margin tensions (Borgstrom et al. 2009, "optimally safe"), exact, for any redundancy:
//
//     s* = max s   subject to   A·T = w,   t_min + s ≤ T ≤ t_max − s.
//
// This LP always has an optimum (s → −∞ is feasible, s ≤ min_j (t_max_j − t_min_j)/2 bounds it),
// and the problem is feasible exactly when s* ≥ 0, so s* is also a signed distance to
// infeasibility. Both forms below are solved by one dense two-phase simplex (standard form
// min cᵀz, E z = f, z ≥ 0; Bland's rule, so it cannot cycle), on fixed arrays.
//
// r = 2, on the plane of ouyang_shang::reduce: every strip gives two constraints s ≤ c_k·p + e_k,
// (c, e) = ((a_j, b_j), −lo_j) and ((−a_j, −b_j), hi_j). LP duality turns max s into
//     s* = min Σ_k e_k λ_k   subject to   Σ_k λ_k c_k = 0,   Σ_k λ_k = 1,   λ ≥ 0,
// three rows and 2m columns: a few pivots.
// Any r: with T = t_min + (s₀ + σ)·1 + u, u, v, σ ≥ 0, where s₀ is the margin of the least-norm
// solution of A·T = w (so s* ≥ s₀ and σ ≥ 0 loses nothing):
//     min −σ   subject to   A u + (A·1) σ = w − A (t_min + s₀·1),   u_j + v_j + 2σ = t_max_j − t_min_j − 2 s₀,
// n + m rows and 2m + 1 columns.
//
// Ties. When the final simplex basis proves the optimum unique (r = 2: a nondegenerate basis of
// the dual LP, whose dual — the point — is then determined; any r: every nonbasic reduced cost
// positive) that vertex is the answer. Otherwise several tensions may share the margin s* (often:
// the narrowest cable held at its mid-range leaves a segment of optima), and taut returns the one
// closest to the mid-range (t_min + t_max)/2 in the 2-norm among them: the min-norm QP of qp.hpp
// with the limits shrunk by s*, whose tolerance (kQpTolerance × the feasibility tolerance) absorbs
// the rounding of s*. That point is unique, does not depend on the free cables and moves
// continuously with the problem where the optimal set does. Either way the margin is s* up to
// rounding. The problem counts as INFEASIBLE when s* < −tol (tol the feasibility tolerance): some
// tensions are then within tol of every limit, the rule of the final check in solve.hpp. For
// −tol ≤ s* < 0 (feasible only within the tolerance) the LP's vertex is the answer, ties aside.
#pragma once

#include "taut/ouyang_shang.hpp"
#include "taut/qp.hpp"
#include "taut/types.hpp"

#include <cmath>

namespace taut {
namespace margin {

namespace detail {

constexpr int kMaxRows = kMaxDof + kMaxCables;
constexpr int kMaxStructural = 2 * kMaxCables + 1;
constexpr int kMaxColumns = kMaxStructural + kMaxRows + 1;  // structural, artificial, right-hand side
constexpr double kPivotTolerance = 1e-11;                   // rows are scaled to a largest entry of 1
constexpr double kCostTolerance = 1e-11;                    // relative to the largest cost
constexpr double kUniqueTolerance = 1e-9;                   // basic values / reduced costs above it are not zero
constexpr double kQpTolerance = 0.1;                        // the tie rule's QP tolerance, × the feasibility tolerance

// min cᵀz, E z = f, z ≥ 0: fill rows, cols, t[i][j] (E), t[i][cols] (f) and cost, then run().
struct Simplex {
    int rows = 0, cols = 0;
    double t[kMaxRows + 1][kMaxColumns];
    double cost[kMaxStructural];
    int basis[kMaxRows];
    double row_scale[kMaxRows];

    // After run(): the optimal multiplier of row i (the dual LP's variable: max fᵀπ, Eᵀπ ≤ c).
    double dual(int i) const noexcept { return -t[rows][cols + i] * row_scale[i]; }

    // After run(): every basic variable above `eps` (a nondegenerate basis, so the dual LP's
    // optimum is unique: its constraints of the basic columns are tight and determine it).
    bool nondegenerate(double eps) const noexcept {
        for (int i = 0; i < rows; ++i)
            if (basis[i] >= cols || !(t[i][rhs()] > eps)) return false;
        return true;
    }

    // After run(): every nonbasic reduced cost above `eps` (so this optimum is the only one).
    bool unique_optimum(double eps) const noexcept {
        for (int j = 0; j < cols; ++j) {
            bool basic = false;
            for (int i = 0; i < rows && !basic; ++i) basic = basis[i] == j;
            if (!basic && !(t[rows][j] > eps)) return false;
        }
        return true;
    }

    int rhs() const noexcept { return cols + rows; }

    void pivot(int r, int c) noexcept {
        const int last = rhs();
        const double inv = 1.0 / t[r][c];
        for (int j = 0; j <= last; ++j) t[r][j] *= inv;
        t[r][c] = 1.0;
        for (int i = 0; i <= rows; ++i) {
            if (i == r) continue;
            const double f = t[i][c];
            if (f == 0.0) continue;
            for (int j = 0; j <= last; ++j) t[i][j] -= f * t[r][j];
            t[i][c] = 0.0;
        }
        basis[r] = c;
    }

    // Simplex iterations on the cost row t[rows]; entering columns are structural only.
    Status iterate(double cost_tolerance, int& budget) noexcept {
        const int last = rhs();
        while (true) {
            int enter = -1;
            for (int j = 0; j < cols; ++j)
                if (t[rows][j] < -cost_tolerance) { enter = j; break; }
            if (enter < 0) return Status::OPTIMAL;
            int leave = -1;
            double best = INFINITY;
            for (int i = 0; i < rows; ++i) {
                if (!(t[i][enter] > kPivotTolerance)) continue;
                const double ratio = t[i][last] / t[i][enter];
                const double tie = 1e-14 * (1.0 + std::fabs(best));
                if (leave < 0 || ratio < best - tie) {
                    best = ratio;
                    leave = i;
                } else if (ratio <= best + tie && basis[i] < basis[leave]) {  // Bland: lowest index
                    best = min_of(best, ratio);
                    leave = i;
                }
            }
            if (leave < 0) return Status::NUMERICAL_ERROR;  // unbounded: impossible for the LPs here
            if (--budget < 0) return Status::ITERATION_LIMIT;
            pivot(leave, enter);
        }
    }

    // Two phases; z receives cols values.
    Status run(double* z) noexcept {
        const int last = rhs();
        for (int i = 0; i < rows; ++i) {
            double size = 0.0;
            for (int j = 0; j < cols; ++j) size = max_of(size, std::fabs(t[i][j]));
            const double scale = (size > 0.0 ? 1.0 / size : 1.0) * (t[i][cols] < 0.0 ? -1.0 : 1.0);
            row_scale[i] = scale;
            for (int j = 0; j < cols; ++j) t[i][j] *= scale;
            t[i][last] = t[i][cols] * scale;
            for (int j = cols; j < last; ++j) t[i][j] = j - cols == i ? 1.0 : 0.0;
            basis[i] = cols + i;
        }
        // Phase 1: minimise the sum of the artificials.
        double f_size = 0.0;
        for (int j = 0; j <= last; ++j) t[rows][j] = 0.0;
        for (int i = 0; i < rows; ++i) {
            for (int j = 0; j < cols; ++j) t[rows][j] -= t[i][j];
            t[rows][last] -= t[i][last];
            f_size += t[i][last];
        }
        int budget = 50 * (rows + cols);
        Status s = iterate(kCostTolerance, budget);
        if (!succeeded(s)) return s;
        if (-t[rows][last] > 1e-9 * (1.0 + f_size)) return Status::INFEASIBLE;
        // Artificials left in the basis sit at zero: swap in any structural column of their row
        // (a row with none is redundant and stays as it is).
        for (int i = 0; i < rows; ++i) {
            if (basis[i] < cols) continue;
            for (int j = 0; j < cols; ++j)
                if (std::fabs(t[i][j]) > kPivotTolerance) { pivot(i, j); break; }
        }
        // Phase 2: the real costs, reduced against the basis.
        double c_size = 0.0;
        for (int j = 0; j < cols; ++j) c_size = max_of(c_size, std::fabs(cost[j]));
        for (int j = 0; j <= last; ++j) t[rows][j] = j < cols ? cost[j] : 0.0;
        for (int i = 0; i < rows; ++i) {
            const double cb = basis[i] < cols ? cost[basis[i]] : 0.0;
            if (cb == 0.0) continue;
            for (int j = 0; j <= last; ++j) t[rows][j] -= cb * t[i][j];
        }
        s = iterate(kCostTolerance * max_of(c_size, 1e-300), budget);
        if (!succeeded(s)) return s;
        for (int j = 0; j < cols; ++j) z[j] = 0.0;
        for (int i = 0; i < rows; ++i)
            if (basis[i] < cols) z[basis[i]] = t[i][last];
        return Status::OPTIMAL;
    }
};

}  // namespace detail

// r = 2: s* on the plane (the dual LP of the header comment) and an optimal point (x, y): the
// dual LP's multipliers are (−x, −y, s). unique: the basis proves (x, y) the only optimum.
inline Status plane_margin(const ouyang_shang::Reduced& red, double& s_star, double& x, double& y,
                           bool& unique) noexcept {
    detail::Simplex lp;
    lp.rows = 3;
    lp.cols = 2 * red.m;
    for (int j = 0; j < red.m; ++j) {
        const int lower = 2 * j, upper = 2 * j + 1;
        lp.t[0][lower] = red.a[j]; lp.t[0][upper] = -red.a[j];
        lp.t[1][lower] = red.b[j]; lp.t[1][upper] = -red.b[j];
        lp.t[2][lower] = 1.0;      lp.t[2][upper] = 1.0;
        lp.cost[lower] = -red.lo[j];
        lp.cost[upper] = red.hi[j];
    }
    lp.t[0][lp.cols] = 0.0;
    lp.t[1][lp.cols] = 0.0;
    lp.t[2][lp.cols] = 1.0;
    double lambda[detail::kMaxStructural];
    const Status s = lp.run(lambda);
    if (!succeeded(s)) return s == Status::INFEASIBLE ? Status::NUMERICAL_ERROR : s;
    s_star = 0.0;
    for (int k = 0; k < lp.cols; ++k) s_star += lp.cost[k] * lambda[k];
    x = -lp.dual(0);
    y = -lp.dual(1);
    unique = lp.nondegenerate(detail::kUniqueTolerance);
    return Status::OPTIMAL;
}

namespace detail {

// The tie rule: the tensions closest to mid-range among those with margin ≥ s_star, i.e. the QP of
// qp.hpp with the limits shrunk by s_star (its tolerance absorbs the rounding of s_star).
inline bool closest_to_mid_range(const Problem& p, double s_star, double tolerance, double* T) noexcept {
    const int m = p.n_cables();
    double lo[kMaxCables], hi[kMaxCables], mid[kMaxCables], ones[kMaxCables];
    for (int j = 0; j < m; ++j) {
        lo[j] = p.t_min[j] + s_star;
        hi[j] = p.t_max[j] - s_star;
        mid[j] = 0.5 * (p.t_min[j] + p.t_max[j]);
        ones[j] = 1.0;
    }
    const qp::MinNorm q{&p.A, &p.w, lo, hi, ones, mid};
    return qp::min_norm(q, kQpTolerance * tolerance, T).status == Status::OPTIMAL;
}

}  // namespace detail

// r = 2: s* from the plane LP, and the max-margin tensions T (m values, tie rule of the header
// comment). tolerance: the plane's (Reduced::tolerance).
inline Status plane_max_margin(const ouyang_shang::Reduced& red, const Problem& p, double* T, double& s_star) noexcept {
    s_star = NAN;
    double vx, vy;
    bool unique;
    const Status s = plane_margin(red, s_star, vx, vy, unique);
    if (!succeeded(s)) return s;
    if (s_star < -red.tolerance) return Status::INFEASIBLE;
    const bool vertex_ok = red.contains(vx, vy);
    if (!(unique && vertex_ok) && s_star >= 0.0 && detail::closest_to_mid_range(p, s_star, red.tolerance, T))
        return Status::OPTIMAL;
    if (!vertex_ok) return Status::NUMERICAL_ERROR;
    for (int j = 0; j < red.m; ++j) T[j] = red.tension(j, vx, vy);
    return Status::OPTIMAL;
}

// Any r: s* from the general LP and the max-margin tensions T (m values). tolerance: the
// feasibility tolerance (N).
inline Status max_margin(const Problem& p, double tolerance, double* T, double& s_star) noexcept {
    const int n = p.n_dof(), m = p.n_cables();
    s_star = NAN;
    double T0[kMaxCables];
    if (!qp::least_norm(p.A, p.w, T0)) return Status::RANK_DEFICIENT;
    double s0 = INFINITY;
    for (int j = 0; j < m; ++j) s0 = min_of(s0, min_of(T0[j] - p.t_min[j], p.t_max[j] - T0[j]));
    // Columns: u_0..u_{m−1}, v_0..v_{m−1}, σ.
    detail::Simplex lp;
    lp.rows = n + m;
    lp.cols = 2 * m + 1;
    const int sigma = 2 * m;
    for (int i = 0; i < lp.rows; ++i)
        for (int j = 0; j <= lp.cols; ++j) lp.t[i][j] = 0.0;
    for (int i = 0; i < n; ++i) {
        double row_sum = 0.0, rhs = p.w[i];
        for (int j = 0; j < m; ++j) {
            lp.t[i][j] = p.A(i, j);
            row_sum += p.A(i, j);
            rhs -= p.A(i, j) * (p.t_min[j] + s0);
        }
        lp.t[i][sigma] = row_sum;
        lp.t[i][lp.cols] = rhs;
    }
    for (int j = 0; j < m; ++j) {
        lp.t[n + j][j] = 1.0;
        lp.t[n + j][m + j] = 1.0;
        lp.t[n + j][sigma] = 2.0;
        lp.t[n + j][lp.cols] = p.t_max[j] - p.t_min[j] - 2.0 * s0;
    }
    for (int j = 0; j < lp.cols; ++j) lp.cost[j] = j == sigma ? -1.0 : 0.0;
    double z[detail::kMaxStructural];
    const Status s = lp.run(z);
    if (!succeeded(s)) return s == Status::INFEASIBLE ? Status::NUMERICAL_ERROR : s;
    s_star = s0 + z[sigma];
    if (s_star < -tolerance) return Status::INFEASIBLE;
    if (!lp.unique_optimum(detail::kUniqueTolerance) && s_star >= 0.0 && detail::closest_to_mid_range(p, s_star, tolerance, T))
        return Status::OPTIMAL;
    // A unique optimum, or rounding defeated the tie rule in a nearly degenerate optimal set: the
    // LP's own vertex, which is optimal either way.
    for (int j = 0; j < m; ++j) T[j] = p.t_min[j] + s_star + z[j];
    return Status::OPTIMAL;
}

}  // namespace margin
}  // namespace taut
