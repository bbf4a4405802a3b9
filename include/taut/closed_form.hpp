// Pott's closed form and improved closed form: fast, not optimising, and they can miss a feasible
// answer (then METHOD_FAILED; the shared final check keeps them from ever reporting tensions outside
// the limits as a success).
//
// Closed form (Pott et al.): the tensions nearest, in the 2-norm, to the mid-range tensions
//     T = T_m + A⁺(w − A·T_m),    T_m = (t_min + t_max)/2,    A⁺ = Aᵀ(AAᵀ)⁻¹ (rank A = n).
// taut computes A⁺ρ as the minimum-norm solution of the eliminated system C·z = B⁻¹ρ of
// tableau.hpp (C = B⁻¹A, same solutions as A·z = ρ, so the same minimum-norm one):
// z = Cᵀ(CCᵀ)⁻¹B⁻¹ρ, with CCᵀ ⪰ I since C contains the identity, so this Cholesky solve is well
// conditioned where AAᵀ, with A's condition number squared, need not be.
//
// Improved closed form (Pott 2013): while some cable violates its limits, clamp the one that
// violates most (in newtons) to that limit, move its pull into the wrench (w ← w − a_j·T_j) and apply
// the closed form to the cables still free. It stops with FEASIBLE when every tension is within its
// limits, or with METHOD_FAILED when fewer than n cables remain free or the free ones lose rank.
#pragma once

#include "taut/tableau.hpp"
#include "taut/types.hpp"

#include <Eigen/Cholesky>

#include <cmath>

namespace taut {
namespace closed_form {

// One closed-form pass over the cables with is_free set; the others keep their tensions in T.
// Returns false when the free columns have rank < n. tolerance (optional) receives the
// feasibility tolerance of this pass's tableau.
inline bool pass(const Problem& p, const bool* is_free, Tensions& T, double* tolerance = nullptr) noexcept {
    const int n = p.n_dof(), m = p.n_cables();
    int cable_of[kMaxCables];
    int count = 0;
    for (int j = 0; j < m; ++j)
        if (is_free[j]) cable_of[count++] = j;
    StructureMatrix A(n, count);  // the free cables' columns
    Wrench w = p.w;               // minus the fixed cables' pull
    for (int i = 0; i < count; ++i) A.col(i) = p.A.col(cable_of[i]);
    for (int j = 0; j < m; ++j)
        if (!is_free[j]) w -= p.A.col(j) * T[j];
    Tableau t;
    if (!eliminate(A, w, t)) return false;
    if (tolerance) *tolerance = feasibility_tolerance(p, t);

    // C = B⁻¹A is the identity on the basic cables and E = M on the others: C·Cᵀ = I + E·Eᵀ.
    using Small = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::ColMajor, kMaxDof, kMaxDof>;
    Wrench rho(n);  // B⁻¹(w − A·T_m)
    Small G(n, n);  // C·Cᵀ
    double mid[kMaxCables];
    for (int i = 0; i < count; ++i) mid[i] = 0.5 * (p.t_min[cable_of[i]] + p.t_max[cable_of[i]]);
    for (int a = 0; a < n; ++a) {
        double v = t.rhs(a) - mid[t.basic_of_row[a]];
        for (int i = 0; i < count; ++i)
            if (!t.is_basic(i)) v -= t.M[a][i] * mid[i];
        rho[a] = v;
        for (int b = 0; b <= a; ++b) {
            double s = a == b ? 1.0 : 0.0;
            for (int i = 0; i < count; ++i)
                if (!t.is_basic(i)) s += t.M[a][i] * t.M[b][i];
            G(a, b) = G(b, a) = s;
        }
    }
    const Eigen::LLT<Small> llt(G);
    if (llt.info() != Eigen::Success) return false;
    const Wrench y = llt.solve(rho);
    for (int i = 0; i < count; ++i) {
        double z = 0.0;
        if (t.is_basic(i)) {
            z = y[t.row_of[i]];
        } else {
            for (int a = 0; a < n; ++a) z += t.M[a][i] * y[a];
        }
        T[cable_of[i]] = mid[i] + z;
    }
    return true;
}

// The cable violating its limits most, or −1 when all are within them up to tol.
inline int worst_violation(const Problem& p, const bool* is_free, const Tensions& T, double tol) noexcept {
    int worst = -1;
    double most = tol;
    for (int j = 0; j < p.n_cables(); ++j) {
        if (!is_free[j]) continue;
        const double v = max_of(p.t_min[j] - T[j], T[j] - p.t_max[j]);
        if (v > most) { most = v; worst = j; }
    }
    return worst;
}

// Pott's closed form (m ≥ n) into tensions (m).
inline Answer solve(const Problem& p, Tensions& tensions) noexcept {
    bool is_free[kMaxCables];
    for (int j = 0; j < p.n_cables(); ++j) is_free[j] = true;
    tensions.resize(p.n_cables());
    Answer answer;
    answer.iterations = 1;
    if (!pass(p, is_free, tensions, &answer.tolerance)) {
        answer.status = Status::RANK_DEFICIENT;
        return answer;
    }
    answer.status = worst_violation(p, is_free, tensions, answer.tolerance) < 0 ? Status::FEASIBLE
                                                                               : Status::METHOD_FAILED;
    return answer;
}

// Pott's improved closed form (m ≥ n) into tensions (m).
inline Answer solve_improved(const Problem& p, Tensions& tensions) noexcept {
    const int n = p.n_dof(), m = p.n_cables();
    bool is_free[kMaxCables];
    for (int j = 0; j < m; ++j) is_free[j] = true;
    tensions.resize(m);
    Answer answer;
    for (int free_count = m;; --free_count) {
        if (free_count < n) { answer.status = Status::METHOD_FAILED; return answer; }
        const bool first = answer.iterations == 0;
        ++answer.iterations;
        if (!pass(p, is_free, tensions, first ? &answer.tolerance : nullptr)) {
            answer.status = first ? Status::RANK_DEFICIENT : Status::METHOD_FAILED;
            return answer;
        }
        const int worst = worst_violation(p, is_free, tensions, answer.tolerance);
        if (worst < 0) { answer.status = Status::FEASIBLE; return answer; }
        tensions[worst] = tensions[worst] < p.t_min[worst] ? p.t_min[worst] : p.t_max[worst];
        is_free[worst] = false;
    }
}

}  // namespace closed_form
}  // namespace taut
