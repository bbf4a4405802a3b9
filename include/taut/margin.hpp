// Max-margin tensions (Borgstrom et al. 2009, "optimally safe"), exact, for any redundancy:
//
//     s* = max s   subject to   A·T = w,   t_min + s ≤ T ≤ t_max − s.
//
// This LP always has an optimum (s → −∞ is feasible, s ≤ min_j (t_max_j − t_min_j)/2 bounds it),
// and the problem is feasible exactly when s* ≥ 0, so s* is also a signed distance to
// infeasibility.
//
// The LP is solved on the null space of A, by taut's one LP engine (simplex.hpp). The tableau of
// tableau.hpp writes every solution of A·T = w as T = g + Z·p, p ∈ R^r the tensions of the r
// nonbasic cables (Z_j = e_j for those, −M(k, ·) for the basic cable of row k; r = 2 is the plane of
// ouyang_shang::reduce). Every cable gives two constraints s ≤ c·p + e:
//     lower side  c = Z_j,   e = g_j − t_min_j;        upper side  c = −Z_j,  e = t_max_j − g_j.
// LP duality turns max s into
//     s* = min Σ_k e_k λ_k   subject to   Σ_k λ_k c_k = 0 (r rows),   Σ_k λ_k = 1,   0 ≤ λ ≤ 1,
// r + 1 rows and 2m columns, whose multipliers are (−p, s): the optimal tensions. (λ ≤ 1 is implied
// by Σλ = 1; it boxes every column, as the engine wants.)
//
// Infeasible. With μ_j = λ_upper,j − λ_lower,j the dual constraints say μ ⊥ the null space, so
// μ = Aᵀy for some y and μᵀT = yᵀw for every solution; and s* = max_box μᵀT − yᵀw (when each cable
// has one side in the basis). So s* < 0 makes y, from Bᵀy = μ_B, a Farkas certificate of
// infeasibility, which the final check (solve.hpp) verifies on the original data.
//
// Ties. When the dual basis is nondegenerate (every basic λ above kUniqueTolerance) the dual optimum
// determines the primal one uniquely and that vertex is the answer. Otherwise several tensions may
// share the margin s* (often: the narrowest cable held at its mid-range leaves a segment of optima),
// and taut returns the one closest to the mid-range (t_min + t_max)/2 in the 2-norm among them: the
// min-norm QP of qp.hpp with the limits shrunk by s*, whose tolerance (kQpTolerance × τ) absorbs the
// rounding of s*. For r = 2 the same point is the closest one of the plane's strips shrunk by s*
// (closest_point.hpp), tried first; where several lines meet at it (closest_point's `degenerate`), or
// it fails the check below, the QP decides. That point is unique, does not depend on the free cables
// and moves continuously with the problem where the optimal set does. Either way the margin is s* up to rounding.
// Feasibility within the tolerance (−τ ≲ s* < 0) is decided as for every other method: the
// vertex is handed to the final check, which accepts it when it is within τ of its limits.
#pragma once

#include "taut/closest_point.hpp"
#include "taut/ouyang_shang.hpp"
#include "taut/qp.hpp"
#include "taut/simplex.hpp"
#include "taut/tableau.hpp"
#include "taut/types.hpp"

#include <cmath>

namespace taut {
namespace margin {

constexpr double kUniqueTolerance = 1e-9;  // basic λ above it are not zero
constexpr double kQpTolerance = 0.1;       // the tie rule's QP tolerance, × τ

// The solutions of A·T = w as T = g + Z·p (p: the tensions of the r nonbasic cables).
struct NullSpace {
    int m = 0, r = 0;
    int basic[kMaxDof];       // the basic cables (n = m − r)
    double g[kMaxCables];
    double Z[kMaxCables][kMaxCables];  // Z[j][f], f < r

    double tension(int j, const double* p) const noexcept {
        double t = g[j];
        for (int f = 0; f < r; ++f) t += Z[j][f] * p[f];
        return t;
    }
};

// From a tableau of A (nonbasic cables in increasing order are p's coordinates).
inline void null_space_of(const Tableau& t, NullSpace& ns) noexcept {
    const int n = t.n, m = t.m;
    ns.m = m;
    ns.r = m - n;
    int f = 0;
    for (int j = 0; j < m; ++j) {
        if (t.is_basic(j)) continue;
        for (int j2 = 0; j2 < m; ++j2) ns.Z[j2][f] = 0.0;
        ns.Z[j][f] = 1.0;
        ns.g[j] = 0.0;
        for (int k = 0; k < n; ++k) ns.Z[t.basic_of_row[k]][f] = -t.M[k][j];
        ++f;
    }
    for (int k = 0; k < n; ++k) {
        ns.basic[k] = t.basic_of_row[k];
        ns.g[t.basic_of_row[k]] = t.rhs(k);
    }
}

// From the plane of ouyang_shang::reduce (r = 2, p = (x, y)); basic receives nothing useful.
inline void null_space_of(const ouyang_shang::Reduced& red, NullSpace& ns) noexcept {
    ns.m = red.m;
    ns.r = 2;
    int k = 0;
    for (int j = 0; j < red.m; ++j) {
        ns.g[j] = red.g[j];
        ns.Z[j][0] = red.a[j];
        ns.Z[j][1] = red.b[j];
        if (j != red.free_cables[0] && j != red.free_cables[1] && k < kMaxDof) ns.basic[k++] = j;
    }
}

// What the margin LP found.
struct Optimum {
    Status status = Status::NOT_RUN;
    double s_star = NAN;
    double p[kMaxCables];   // the optimal nonbasic tensions (r values)
    double mu[kMaxCables];  // λ_upper − λ_lower per cable: the certificate's combination when s* < 0
    bool unique = false;    // the dual basis proves p the only optimum
    int iterations = 0;
};

// The dual LP of the header comment on the engine.
inline Optimum solve_lp(const NullSpace& ns, const double* t_min, const double* t_max,
                        const Settings& settings) noexcept {
    constexpr int R = kMaxCables, C = 2 * kMaxCables;
    const int m = ns.m, r = ns.r, rows = r + 1, cols = 2 * m;
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::ColMajor, R, C> E(rows, cols);
    Eigen::Matrix<double, Eigen::Dynamic, 1, Eigen::ColMajor, R, 1> f(rows);
    double lo[C], hi[C], cost[C], lambda[C];
    for (int j = 0; j < m; ++j) {
        const int lower = 2 * j, upper = 2 * j + 1;
        for (int i = 0; i < r; ++i) {
            E(i, lower) = ns.Z[j][i];
            E(i, upper) = -ns.Z[j][i];
        }
        E(r, lower) = E(r, upper) = 1.0;
        cost[lower] = ns.g[j] - t_min[j];
        cost[upper] = t_max[j] - ns.g[j];
        lo[lower] = lo[upper] = 0.0;
        hi[lower] = hi[upper] = 1.0;
    }
    for (int i = 0; i < r; ++i) f[i] = 0.0;
    f[r] = 1.0;
    TableauOf<R, C> t;
    const simplex::Outcome<R> o = simplex::run(E, f, lo, hi, cost, 1.0, settings, t, lambda);
    Optimum out;
    out.iterations = o.iterations;
    // The LP is feasible and bounded by construction: anything else is a numerical failure.
    if (o.status != Status::OPTIMAL) {
        out.status = o.status == Status::ITERATION_LIMIT ? o.status : Status::NUMERICAL_ERROR;
        return out;
    }
    double s = 0.0;
    for (int k = 0; k < cols; ++k) s += cost[k] * lambda[k];
    // Multipliers π = B⁻ᵀ c_B: (−p, s).
    double c_basic[R], pi[R];
    for (int k = 0; k < rows; ++k) c_basic[k] = cost[t.basic_of_row[k]];
    if (!solve_transposed<R>(E, t.basic_of_row, c_basic, pi)) {
        out.status = Status::NUMERICAL_ERROR;
        return out;
    }
    out.status = Status::OPTIMAL;
    for (int i = 0; i < r; ++i) out.p[i] = -pi[i];
    // s* as the margin of the optimal point itself: Σ e_k λ_k would carry the rounding of tiny basic
    // λ times the huge e_k of a limit given as 1e12 N; the two agree up to rounding otherwise.
    double vertex = INFINITY;
    for (int j = 0; j < m; ++j) {
        const double T = ns.tension(j, out.p);
        vertex = min_of(vertex, min_of(T - t_min[j], t_max[j] - T));
    }
    out.s_star = std::isfinite(vertex) ? vertex : s;
    for (int j = 0; j < m; ++j) out.mu[j] = lambda[2 * j + 1] - lambda[2 * j];
    out.unique = true;
    for (int k = 0; k < rows; ++k)
        if (!(lambda[t.basic_of_row[k]] > kUniqueTolerance)) out.unique = false;
    return out;
}

// r = 2: s* on the plane and an optimal point (x, y). unique: the basis proves (x, y) the only
// optimum. (The workspace's margin, without a full solve.)
inline Status plane_margin(const ouyang_shang::Reduced& red, const Problem& p, double& s_star, double& x, double& y,
                           bool& unique, const Settings& settings = Settings()) noexcept {
    NullSpace ns;
    null_space_of(red, ns);
    const Optimum o = solve_lp(ns, p.t_min.data(), p.t_max.data(), settings);
    if (!succeeded(o.status)) return o.status;
    s_star = o.s_star;
    x = o.p[0];
    y = o.p[1];
    unique = o.unique;
    return Status::OPTIMAL;
}

namespace detail {

// The tie rule: the tensions closest to mid-range among those with margin ≥ s_star, i.e. the QP of
// qp.hpp with the limits shrunk by s_star (its tolerance absorbs the rounding of s_star); with `plane`
// (r = 2), the closest point of its strips so shrunk instead, false where that is degenerate.
inline bool closest_to_mid_range(const Problem& p, double s_star, const Tolerance& tolerance, double* T,
                                 const Settings& settings, const ouyang_shang::Reduced* plane = nullptr) noexcept {
    const int m = p.n_cables();
    double lo[kMaxCables], hi[kMaxCables], mid[kMaxCables], ones[kMaxCables];
    for (int j = 0; j < m; ++j) {
        lo[j] = p.t_min[j] + s_star;
        hi[j] = p.t_max[j] - s_star;
        mid[j] = 0.5 * (p.t_min[j] + p.t_max[j]);
        ones[j] = 1.0;
    }
    if (plane) {
        ouyang_shang::Reduced shrunk = *plane;
        for (int j = 0; j < m; ++j) {
            shrunk.lo[j] = lo[j] - plane->g[j];
            shrunk.hi[j] = hi[j] - plane->g[j];
            shrunk.tol_hi[j] *= kQpTolerance;
        }
        shrunk.tol_low *= kQpTolerance;
        shrunk.tolerance.relative *= kQpTolerance;
        const closest_point::Closest c = closest_point::min_norm(shrunk, ones, mid);
        if (c.point.status != Status::OPTIMAL || c.degenerate) return false;
        for (int j = 0; j < m; ++j) T[j] = plane->tension(j, c.point.x, c.point.y);
        return true;
    }
    const qp::MinNorm q{&p.A, &p.w, lo, hi, ones, mid};
    Tolerance qp_tol = tolerance;
    qp_tol.relative *= kQpTolerance;
    return qp::min_norm(q, qp_tol, T, nullptr, settings).status == Status::OPTIMAL;
}

// From the LP's optimum to the answer: the vertex or the tie rule's tensions (T, m values), or the
// certificate when s* < 0 and the vertex is not within the tolerance of its limits.
inline Answer finish(const Problem& p, const NullSpace& ns, const Optimum& o, const Tolerance& tolerance,
                     const Settings& settings, double* T, const ouyang_shang::Reduced* plane = nullptr) noexcept {
    Answer answer;
    answer.tolerance = tolerance;
    answer.iterations = o.iterations;
    answer.status = o.status;
    if (!succeeded(o.status)) return answer;
    const int m = p.n_cables(), n = p.n_dof();
    answer.status = Status::OPTIMAL;
    // The tie rule's tensions, unless rounding cost them margin or balance (limits far apart put
    // their size into the QP's reference); the LP's vertex is optimal either way.
    // On the plane first (r = 2), then by the QP.
    const auto keeps_margin_and_balance = [&]() {
        double kept = INFINITY;
        for (int j = 0; j < m; ++j) kept = min_of(kept, min_of(T[j] - p.t_min[j], p.t_max[j] - T[j]));
        return kept >= o.s_star - tolerance.base() && balance(p, T).within(settings.residual_tolerance);
    };
    if (!o.unique && o.s_star >= 0.0) {
        if (plane && closest_to_mid_range(p, o.s_star, tolerance, T, settings, plane) && keeps_margin_and_balance())
            return answer;
        if (closest_to_mid_range(p, o.s_star, tolerance, T, settings) && keeps_margin_and_balance()) return answer;
    }
    for (int j = 0; j < m; ++j) T[j] = ns.tension(j, o.p);
    if (o.s_star >= 0.0) return answer;
    // s* < 0: feasible only if the vertex is within τ of every limit; else certified infeasible.
    bool within = true;
    for (int j = 0; j < m && within; ++j)
        within = T[j] >= p.t_min[j] - tolerance.at(p.t_min[j]) && T[j] <= p.t_max[j] + tolerance.at(p.t_max[j]);
    if (within) return answer;
    answer.status = Status::INFEASIBLE;
    double mu_basic[kMaxDof];
    for (int k = 0; k < n; ++k) mu_basic[k] = o.mu[ns.basic[k]];
    answer.has_certificate = solve_transposed<kMaxDof>(p.A, ns.basic, mu_basic, answer.certificate);
    return answer;
}

}  // namespace detail

// r = 2, on the plane already reduced: s* and the max-margin tensions T (m values).
inline Answer plane_max_margin(const ouyang_shang::Reduced& red, const Problem& p, double* T, double& s_star,
                               const Settings& settings = Settings()) noexcept {
    NullSpace ns;
    null_space_of(red, ns);
    const Optimum o = solve_lp(ns, p.t_min.data(), p.t_max.data(), settings);
    s_star = o.s_star;
    return detail::finish(p, ns, o, red.tolerance, settings, T, &red);
}

// Any r: s* and the max-margin tensions T (m values).
inline Answer max_margin(const Problem& p, double* T, double& s_star, const Settings& settings = Settings()) noexcept {
    Tableau t;
    Answer answer;
    double pivot = NAN;
    s_star = NAN;
    if (!eliminate(p.A, p.w, t, nullptr, &pivot, settings.rank_tolerance)) {
        answer.status = Status::RANK_DEFICIENT;
        return answer;
    }
    NullSpace ns;
    null_space_of(t, ns);
    const Tolerance tolerance = feasibility_tolerance(p, t, settings);
    const Optimum o = solve_lp(ns, p.t_min.data(), p.t_max.data(), settings);
    s_star = o.s_star;
    answer = detail::finish(p, ns, o, tolerance, settings, T);
    answer.smallest_pivot = pivot;
    return answer;
}

}  // namespace margin
}  // namespace taut
