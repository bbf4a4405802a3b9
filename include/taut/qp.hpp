// An exact QP for any redundancy: the min-norm objective of types.hpp,
//
//     minimise ½ Σ_j d_j (T_j − ref_j)²   subject to   A·T = w,   lo ≤ T ≤ hi,      (d_j = weight_j² > 0)
//
// by the dual active-set method of Goldfarb & Idnani (1983), specialised to bound constraints.
//
// Active set W: cables held at a bound (at_lower or at_upper); the others are free (F). For a given
// W the equality-constrained minimiser is, with a_j the column j of A and μ ∈ Rⁿ,
//     T_j = bound_j (j ∈ W),   T_j = ref_j + a_j·μ / d_j (j ∈ F),   M μ = w − Σ_W a_j T_j − Σ_F a_j ref_j,
//     M = Σ_F a_j a_jᵀ / d_j   (n × n, positive definite while A_F has rank n),
// and the bound multipliers are u_j = σ_j (d_j (T_j − ref_j) − a_j·μ), σ_j = +1 at lower, −1 at upper.
// The dual method starts from W = ∅ (the least-norm solution of A·T = w, every u ≥ 0 trivially)
// and keeps u ≥ 0 throughout. Each round takes the most violated bound p (side σ) and moves
// towards it: with M r = σ a_p / d_p (M over F, p ∈ F),
//     primal direction  z_j = (σ[j = p] − a_j·r) / d_j (j ∈ F),  z_j = 0 (j ∈ W)
//     dual direction    r_j = −σ_j a_j·r (j ∈ W)
// The full step t₂ = violation_p / (σ z_p) makes p active; the partial step t₁ = min u_j / r_j over
// r_j > 0 is where a multiplier of W reaches zero first, and that cable is freed. When z = 0 (the
// other free columns alone have rank < n, so p's bound depends on the active ones; decided as rank
// is everywhere, by eliminate()'s pivot test on those columns) and no r_j > 0, the bound cannot be
// met: INFEASIBLE, which solve.hpp checks with the simplex's certificate. Every full
// step raises the dual objective strictly, so no active set repeats and the method ends in finitely
// many steps at the exact optimum (up to rounding). After each full step T, μ and u are recomputed
// from W, so rounding does not accumulate. Every solve with M (T, μ, r and z) goes through
// least_norm_solution() of tableau.hpp on the scaled free columns, never through M itself, whose
// condition number is cond(A_F)².
//
// Warm start: a previous active set is a valid start when its multipliers are ≥ 0 (cables with a
// negative one are freed first); this is what a trajectory passes from one sample to the next.
//
// Fixed sizes (n ≤ kMaxDof, m ≤ kMaxCables), plain arrays, no allocation.
#pragma once

#include "taut/tableau.hpp"
#include "taut/types.hpp"

#include <cmath>

namespace taut {
namespace qp {

constexpr double kDependentTolerance = 1e-12;  // σ z_p d_p ∈ [0, 1] below this: p's bound depends on the active ones

enum Bound : signed char { FREE = 0, AT_LOWER = 1, AT_UPPER = -1 };

// Which cables sit at a bound; carried from one solve to the next for a warm start.
struct ActiveSet {
    int m = 0;  // 0: no warm start
    signed char bound[kMaxCables] = {};
};

// The data of one QP. d and ref point at m values.
struct MinNorm {
    const StructureMatrix* A;
    const Wrench* w;
    const double* lo;
    const double* hi;
    const double* d;
    const double* ref;
};

// The squared weights d_j² and the reference tensions of a problem's min-norm objective (defaults:
// weights 1, reference 0), into d2 and ref of m values each.
// The weights are divided by the largest, which scales the objective and moves no minimiser, so
// that a uniform weight of any size is the default (1e-200 squared is 0, which made every feasible
// point a minimiser).
inline void objective_of(const Problem& p, double* d2, double* ref) noexcept {
    const int m = p.n_cables();
    const bool weighted = p.weights.size() != 0;
    const double largest = weighted ? p.weights.head(m).maxCoeff() : 1.0;
    for (int j = 0; j < m; ++j) {
        const double d = weighted ? p.weights[j] / largest : 1.0;
        d2[j] = d * d;
        ref[j] = p.t_ref.size() ? p.t_ref[j] : 0.0;
    }
}

struct Outcome {
    Status status = Status::NOT_RUN;
    int iterations = 0;
};

namespace detail {

// The minimiser for the active set `bound`, its μ and the multipliers u of the held cables. With
// z_j = √d_j (T_j − ref_j) on the free cables this is the least-norm z of Ã·z = ρ, Ã_j = a_j / √d_j,
// ρ = w − Σ_W a_j T_j − Σ_F a_j ref_j, solved by least_norm_solution() (tableau.hpp), which never
// forms M (whose condition number is cond(A_F)²), so T is as accurate as the free columns allow.
inline bool equality_minimiser(const MinNorm& q, const signed char* bound, double* T, double* u,
                               double rank_tolerance = kRankTolerance) noexcept {
    const StructureMatrix& A = *q.A;
    const int n = static_cast<int>(A.rows()), m = static_cast<int>(A.cols());
    int cable[kMaxCables], count = 0;
    double root[kMaxCables];
    Wrench rho = *q.w;
    for (int j = 0; j < m; ++j) {
        T[j] = bound[j] == AT_LOWER ? q.lo[j] : bound[j] == AT_UPPER ? q.hi[j] : q.ref[j];
        rho -= A.col(j) * T[j];
        if (bound[j] == FREE) cable[count++] = j;
    }
    if (count < n) return false;
    StructureMatrix scaled(n, count);
    for (int c = 0; c < count; ++c) {
        root[c] = std::sqrt(q.d[cable[c]]);
        scaled.col(c) = A.col(cable[c]) / root[c];
    }
    double z[kMaxCables], mu[kMaxDof];
    if (!least_norm_solution(scaled, rho, z, mu, rank_tolerance)) return false;
    for (int c = 0; c < count; ++c) T[cable[c]] += z[c] / root[c];
    for (int j = 0; j < m; ++j) {
        if (bound[j] == FREE) {
            u[j] = 0.0;
            continue;
        }
        double a_mu = 0.0;
        for (int i = 0; i < n; ++i) a_mu += A(i, j) * mu[i];
        u[j] = bound[j] * (q.d[j] * (T[j] - q.ref[j]) - a_mu);
    }
    return true;
}

}  // namespace detail

// Solves the QP of the header comment. tolerance: a free cable within τ outside its limits counts as
// within them. T receives m tensions. `warm` (may be null) gives a starting active set when warm->m
// equals m, and receives the final one.
inline Outcome min_norm(const MinNorm& q, const Tolerance& tolerance, double* T, ActiveSet* warm = nullptr,
                        const Settings& settings = Settings()) noexcept {
    const StructureMatrix& A = *q.A;
    const int n = static_cast<int>(A.rows()), m = static_cast<int>(A.cols());
    Outcome out;
    signed char bound[kMaxCables] = {};
    double u[kMaxCables];
    bool started = false;
    if (warm && warm->m == m) {
        for (int j = 0; j < m; ++j) bound[j] = warm->bound[j];
        // Free the cables whose multiplier is negative, most negative first, until all are ≥ 0.
        for (int round = 0; round <= m && !started; ++round) {
            if (!detail::equality_minimiser(q, bound, T, u, settings.rank_tolerance)) break;
            int worst = -1;
            double worst_u = -tolerance.base();  // u in N per unit of d: compare with the same scale
            for (int j = 0; j < m; ++j)
                if (bound[j] != FREE && u[j] < worst_u) { worst_u = u[j]; worst = j; }
            if (worst < 0) started = true;
            else bound[worst] = FREE;
        }
    }
    if (!started) {
        for (int j = 0; j < m; ++j) bound[j] = FREE;
        if (!detail::equality_minimiser(q, bound, T, u, settings.rank_tolerance)) {
            // The rank is A's: where A passes the test and only its columns scaled by the weights
            // fail it, the weights spread too far for the arithmetic, which says nothing of the pose.
            Tableau t;
            const bool full_rank = eliminate(A, *q.w, t, nullptr, nullptr, settings.rank_tolerance);
            out.status = full_rank ? Status::NUMERICAL_ERROR : Status::RANK_DEFICIENT;
            return out;
        }
    }
    for (int j = 0; j < m; ++j)
        if (u[j] < 0.0) u[j] = 0.0;
    const int max_iterations = settings.iteration_limit;
    while (true) {
        // The most violated bound of a free cable.
        int p = -1;
        double violation = 0.0;
        signed char side = FREE;
        for (int j = 0; j < m; ++j) {
            if (bound[j] != FREE) continue;
            const double below = q.lo[j] - T[j], above = T[j] - q.hi[j];
            if (below > tolerance.at(q.lo[j]) && below > violation) { violation = below; p = j; side = AT_LOWER; }
            if (above > tolerance.at(q.hi[j]) && above > violation) { violation = above; p = j; side = AT_UPPER; }
        }
        if (p < 0) break;
        while (true) {
            if (++out.iterations > max_iterations) {
                out.status = Status::ITERATION_LIMIT;
                return out;
            }
            // With Ã = the free columns scaled by 1/√d (scaled_free), x = Ã⁺ã_p and M⁻¹ã_p = μ_p:
            // r = σ μ_p / √d_p, a_j·r = σ √(d_j / d_p) x_j on the free cables, σ z_p d_p = 1 − x_p.
            int cable[kMaxCables], count = 0, column_of_p = -1;
            for (int j = 0; j < m; ++j)
                if (bound[j] == FREE) {
                    if (j == p) column_of_p = count;
                    cable[count++] = j;
                }
            StructureMatrix scaled(n, count);
            for (int c = 0; c < count; ++c) scaled.col(c) = A.col(cable[c]) / std::sqrt(q.d[cable[c]]);
            const Wrench a_p = scaled.col(column_of_p);
            double x[kMaxCables], mu_p[kMaxDof];
            if (!least_norm_solution(scaled, a_p, x, mu_p, settings.rank_tolerance)) {
                out.status = Status::NUMERICAL_ERROR;  // the active set stays independent in exact arithmetic
                return out;
            }
            const double root_p = std::sqrt(q.d[p]);
            double z[kMaxCables], dual[kMaxCables];
            for (int j = 0; j < m; ++j) {
                z[j] = 0.0;
                dual[j] = 0.0;
                if (bound[j] == FREE) continue;
                double a_mu = 0.0;
                for (int i = 0; i < n; ++i) a_mu += A(i, j) * mu_p[i];
                dual[j] = -bound[j] * side * a_mu / root_p;
            }
            for (int c = 0; c < count; ++c) {
                const int j = cable[c];
                z[j] = ((j == p ? side : 0) - side * std::sqrt(q.d[j]) / root_p * x[c]) / q.d[j];
            }
            // Partial step: the first multiplier of W to reach zero.
            double t1 = INFINITY;
            int k = -1;
            for (int j = 0; j < m; ++j)
                if (bound[j] != FREE && dual[j] > 0.0 && u[j] / dual[j] < t1) { t1 = u[j] / dual[j]; k = j; }
            // Full step: p reaches its bound, unless its bound depends on the active ones (z = 0):
            // decided as rank is everywhere, by whether the free columns without p keep rank n
            // (eliminate()'s pivot test), since z itself carries rounding of the order of cond·ε.
            const double rise = side * z[p];
            const double gap = side == AT_LOWER ? q.lo[p] - T[p] : T[p] - q.hi[p];
            bool independent = count - 1 >= n && rise * q.d[p] > kDependentTolerance;
            if (independent) {
                StructureMatrix rest(n, count - 1);
                for (int c = 0, d = 0; c < count; ++c)
                    if (c != column_of_p) rest.col(d++) = scaled.col(c);
                Tableau t;
                independent = eliminate(rest, a_p, t, nullptr, nullptr, settings.rank_tolerance);
            }
            const double t2 = independent ? gap / rise : INFINITY;
            const double t = min_of(t1, t2);
            if (!(t < INFINITY)) {
                out.status = Status::INFEASIBLE;
                return out;
            }
            for (int j = 0; j < m; ++j) {
                if (t2 < INFINITY) T[j] += t * z[j];
                if (bound[j] != FREE) u[j] -= t * dual[j];
            }
            if (t2 <= t1) {
                bound[p] = side;
                if (!detail::equality_minimiser(q, bound, T, u, settings.rank_tolerance)) {
                    out.status = Status::NUMERICAL_ERROR;
                    return out;
                }
                for (int j = 0; j < m; ++j)
                    if (u[j] < 0.0) u[j] = 0.0;
                break;
            }
            bound[k] = FREE;
            u[k] = 0.0;
        }
    }
    if (warm) {
        warm->m = m;
        for (int j = 0; j < m; ++j) warm->bound[j] = bound[j];
    }
    out.status = Status::OPTIMAL;
    return out;
}

// The least-norm solution of A·T = w (every cable free, d = 1, ref = 0); false when rank(A) < n.
inline bool least_norm(const StructureMatrix& A, const Wrench& w, double* T) noexcept {
    const int m = static_cast<int>(A.cols());
    double ones[kMaxCables], zeros[kMaxCables], u[kMaxCables];
    signed char bound[kMaxCables] = {};
    for (int j = 0; j < m; ++j) { ones[j] = 1.0; zeros[j] = 0.0; bound[j] = FREE; }
    const MinNorm q{&A, &w, zeros, zeros, ones, zeros};
    return detail::equality_minimiser(q, bound, T, u);
}

}  // namespace qp
}  // namespace taut
