// A dense bounded-variable primal simplex for the LP of types.hpp, any r = m − n ≥ 0, written for
// n ≤ 6 rows and m ≤ 16 boxed variables. Allocation-free: the tableau is a fixed-size array.
//
// State. A basis is n basic cables; every nonbasic cable sits on one of its limits (at_upper says
// which). The tableau M = [B⁻¹A | B⁻¹w] of tableau.hpp gives the basic tensions
//     T_B(k) = M(k, m) − Σ_{j nonbasic} M(k, j)·T_j
// and the reduced costs d_j = c_j − Σ_k c_{B(k)}·M(k, j). Raising nonbasic cable j by θ changes the
// cost by θ·d_j and T_B(k) by −θ·M(k, j). A basis whose basic tensions are within the limits is
// optimal when no nonbasic cable can improve: d_j ≥ 0 at t_min, d_j ≤ 0 at t_max (cables with
// t_min = t_max never move). Every variable is boxed, so the LP is never unbounded.
//
// Start. Cold: the complete-pivoting basis of tableau.hpp (rank(A) < n shows up there, exactly as
// for the other methods), each nonbasic cable on the limit its reduced cost prefers (d_j < 0:
// t_max), so the start is dual feasible and often optimal at once. Warm: a Basis kept from a previous
// solve (a trajectory's next pose); if its columns are singular for the new A, the cold start is
// used instead; if it is not primal feasible, phase 1 repairs it like any other start.
//
// Phase 1 (composite, no artificial variables): while some basic tension is outside its limits by
// more than the tolerance, the cost is the gradient of the sum of infeasibilities, −1 for a basic
// cable below t_min, +1 above t_max, 0 otherwise, and a step may not carry a feasible cable outside
// its limits; an infeasible cable blocks where it reaches the limit it violates (the first
// breakpoint of the piecewise-linear sum, up to which the slope d_j is exact). No improving cable
// with infeasibility left proves the problem INFEASIBLE: the point then minimises that linear cost
// over a relaxation of the feasible set on which it is ≤ 0, yet its own value is > 0. Once every basic
// tension is within its limits the cost becomes c (phase 2); nothing else changes.
//
// Pricing: Dantzig's rule (largest |d_j|), and Bland's rule after a degenerate step (one that moved
// the leaving cable by no more than the tolerance): the lowest-index improving cable enters and the
// lowest-index candidate leaves (among those with an acceptable pivot, see the ratio test). While
// steps stay degenerate the cost and the set of infeasible cables do not change, so this is Bland's
// rule on one fixed LP, which cannot cycle in exact arithmetic; a non-degenerate step strictly
// lowers the cost. Tolerances and the pivot threshold make that an argument, not a proof, so the
// iteration cap (pivots plus bound flips) ends any run with ITERATION_LIMIT instead of a hang.
//
// Ratio test (Harris, two passes): pass 1 finds the largest step that keeps every blocking cable
// within its limit widened by the tolerance; pass 2 picks, among the cables that block no later
// than that, the one with the largest pivot |M(k, j)|, or under Bland's rule the lowest-index one
// among those whose pivot is at least kRelativePivot of the largest (a tiny pivot would leave an
// ill-conditioned basis, whose tensions rounding then pushes off a degenerate vertex).
// If the entering cable's own range is shorter, it flips to its other limit without a pivot.
// Entries |M(k, j)| ≤ kPivotTolerance never pivot; M does not change when rows of A are scaled.
//
// Accuracy. Steps update the tensions incrementally; before any verdict they are recomputed from
// the tableau, and if they then balance the wrench worse than kDriftTolerance (relative) the
// tableau itself is recomputed from A and w (eliminate() on the current basic columns), as it is
// every kRefactorInterval pivots. OPTIMAL or INFEASIBLE is only declared on tensions so checked,
// and the pricing is repeated on them. The shared final check in solve.hpp then checks limits and
// residual once more.
#pragma once

#include "taut/tableau.hpp"
#include "taut/types.hpp"

#include <cmath>

namespace taut {
namespace simplex {

constexpr int kIterationLimit = 1000;       // pivots plus bound flips, both phases
constexpr int kRefactorInterval = 32;       // pivots between fresh tableaux
constexpr double kDriftTolerance = 1e-12;   // ‖A·T − w‖∞ (relative, see balance()) that calls for a fresh tableau
constexpr double kPivotTolerance = 1e-9;    // |M(k, j)| at or below this never pivots
constexpr double kRelativePivot = 0.1;      // Bland's choice: pivots at least this fraction of the largest
constexpr double kOptimalityTolerance = 1e-11;  // |d_j| relative to max|c| (phase 1: to 1)

// A basis to start the next solve from. Keep it between calls; a default-constructed one (or one of
// other sizes) means a cold start. Filled by every solve that got past the rank check.
struct Basis {
    int n = 0, m = 0;               // the sizes it belongs to
    int basic[kMaxDof] = {};        // the basic cables
    bool at_upper[kMaxCables] = {}; // for each nonbasic cable: on t_max (else on t_min)

    bool fits(int n_dof, int n_cables) const noexcept { return n > 0 && n == n_dof && m == n_cables; }
};

// Solves p into tensions (m). basis: optional warm start in, the final basis out.
inline Answer solve(const Problem& p, Tensions& tensions, Basis* basis = nullptr,
                    int iteration_limit = kIterationLimit) noexcept {
    const int n = p.n_dof(), m = p.n_cables();
    const double* lo = p.t_min.data();
    const double* hi = p.t_max.data();
    const double* c = p.cost.data();
    Answer answer;
    Tableau t;
    const bool warm = basis && basis->fits(n, m) && eliminate(p.A, p.w, t, basis->basic);
    if (!warm && !eliminate(p.A, p.w, t)) {
        if (basis) *basis = Basis{};
        answer.status = Status::RANK_DEFICIENT;
        return answer;
    }
    t.fill_basic_columns();
    const double tol = feasibility_tolerance(p, t);
    answer.tolerance = tol;
    double c_max = 0.0;
    for (int j = 0; j < m; ++j) c_max = max_of(c_max, std::fabs(c[j]));
    const double cost_tol = kOptimalityTolerance * c_max;

    double x[kMaxCables];       // every cable: nonbasic on a limit, basic from the tableau
    bool upper[kMaxCables];     // side of each nonbasic cable
    double weight[kMaxDof];     // the cost of each row's basic cable in the current phase
    const int* B = t.basic_of_row;

    auto reduced_cost = [&](int j, bool phase1) noexcept {
        double d = phase1 ? 0.0 : c[j];
        for (int k = 0; k < n; ++k) d -= weight[k] * t.M[k][j];
        return d;
    };
    auto basics_from_tableau = [&]() noexcept {
        for (int k = 0; k < n; ++k) {
            double v = t.rhs(k);
            for (int j = 0; j < m; ++j)
                if (!t.is_basic(j)) v -= t.M[k][j] * x[j];
            x[B[k]] = v;
        }
    };

    for (int k = 0; k < n; ++k) weight[k] = c[B[k]];
    for (int j = 0; j < m; ++j) {
        if (t.is_basic(j)) continue;
        upper[j] = warm ? basis->at_upper[j] : reduced_cost(j, false) < 0.0;
        x[j] = upper[j] ? hi[j] : lo[j];
    }
    basics_from_tableau();

    bool fresh = true;   // the basic tensions come straight from the tableau, not from steps
    bool bland = false;  // the previous step was degenerate
    int since_refactor = 0;
    auto refactor = [&]() noexcept {
        int columns[kMaxDof];
        for (int k = 0; k < n; ++k) columns[k] = B[k];
        if (!eliminate(p.A, p.w, t, columns)) return false;
        t.fill_basic_columns();
        basics_from_tableau();
        fresh = true;
        since_refactor = 0;
        return true;
    };

    for (;;) {
        bool phase1 = false;
        for (int k = 0; k < n; ++k) {
            const int j = B[k];
            weight[k] = x[j] < lo[j] - tol ? -1.0 : x[j] > hi[j] + tol ? 1.0 : 0.0;
            phase1 = phase1 || weight[k] != 0.0;
        }
        if (!phase1)
            for (int k = 0; k < n; ++k) weight[k] = c[B[k]];
        const double d_tol = phase1 ? kOptimalityTolerance : cost_tol;

        // Pricing.
        int q = -1;
        double best = 0.0;
        for (int j = 0; j < m; ++j) {
            if (t.is_basic(j) || !(lo[j] < hi[j])) continue;
            const double d = reduced_cost(j, phase1);
            if (!(upper[j] ? d > d_tol : d < -d_tol)) continue;
            if (bland) { q = j; break; }
            if (std::fabs(d) > best) { best = std::fabs(d); q = j; }
        }
        if (q < 0) {
            if (!fresh) {  // verify on basic tensions recomputed from the tableau, refactored if it drifted
                basics_from_tableau();
                fresh = true;
                const Balance b = balance(p, x);
                if (since_refactor > 0 && !(b.residual <= kDriftTolerance * b.size) && !refactor()) {
                    answer.status = Status::NUMERICAL_ERROR;
                    break;
                }
                continue;
            }
            answer.status = phase1 ? Status::INFEASIBLE : Status::OPTIMAL;
            break;
        }
        if (answer.iterations >= iteration_limit) { answer.status = Status::ITERATION_LIMIT; break; }
        ++answer.iterations;

        // Ratio test. Along the step, T_q moves by dir·θ and T_B(k) by rate_k·θ.
        const double dir = upper[q] ? -1.0 : 1.0;
        double rate[kMaxDof], target[kMaxDof];
        bool blocks[kMaxDof];
        double pass1 = INFINITY;
        for (int k = 0; k < n; ++k) {
            blocks[k] = false;
            const double a = t.M[k][q];
            if (!(std::fabs(a) > kPivotTolerance)) continue;
            const int j = B[k];
            const double v = x[j];
            rate[k] = -dir * a;
            if (rate[k] > 0.0) {
                if (v > hi[j] + tol) continue;  // infeasible and moving away: no limit on the step
                target[k] = v < lo[j] - tol ? lo[j] : hi[j];
            } else {
                if (v < lo[j] - tol) continue;
                target[k] = v > hi[j] + tol ? hi[j] : lo[j];
            }
            blocks[k] = true;
            pass1 = min_of(pass1, (target[k] - v) / rate[k] + tol / std::fabs(rate[k]));
        }
        const double range = hi[q] - lo[q];
        int r = -1;
        double theta = range;
        if (pass1 < range) {
            double ratio[kMaxDof], largest = 0.0;
            for (int k = 0; k < n; ++k) {
                if (!blocks[k]) continue;
                ratio[k] = (target[k] - x[B[k]]) / rate[k];
                if (ratio[k] <= pass1) largest = max_of(largest, std::fabs(rate[k]));
                else blocks[k] = false;
            }
            for (int k = 0; k < n; ++k) {
                if (!blocks[k]) continue;
                if (bland ? std::fabs(rate[k]) >= kRelativePivot * largest && (r < 0 || B[k] < B[r])
                          : std::fabs(rate[k]) == largest && r < 0)
                    r = k;
            }
            theta = max_of(ratio[r], 0.0);
        }

        // Step.
        for (int k = 0; k < n; ++k) x[B[k]] -= dir * theta * t.M[k][q];
        fresh = false;
        if (r < 0) {  // bound flip
            upper[q] = !upper[q];
            x[q] = upper[q] ? hi[q] : lo[q];
            bland = false;
        } else {
            const int leaving = B[r];
            bland = !(std::fabs(rate[r]) * theta > tol);
            x[q] += dir * theta;
            x[leaving] = target[r];
            upper[leaving] = target[r] == hi[leaving] && target[r] != lo[leaving];
            t.pivot(r, q);
            if (++since_refactor >= kRefactorInterval && !refactor()) {
                answer.status = Status::NUMERICAL_ERROR;
                break;
            }
        }
    }

    tensions.resize(m);
    for (int j = 0; j < m; ++j) tensions[j] = x[j];
    if (basis) {
        basis->n = n;
        basis->m = m;
        for (int k = 0; k < n; ++k) basis->basic[k] = B[k];
        for (int j = 0; j < m; ++j) basis->at_upper[j] = !t.is_basic(j) && upper[j];
    }
    return answer;
}

}  // namespace simplex
}  // namespace taut
