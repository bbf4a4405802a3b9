// The problem in canonical form for a basis: the first step that every method shares.
//
// Choose n basic cables (columns B of A). Gauss–Jordan elimination of [A | w] on them gives
//
//     M = [B⁻¹A | B⁻¹w]      (n × (m + 1)),
//
// row k belonging to the basic cable basic_of_row[k], whose column in M is e_k. Every solution of
// A·T = w then satisfies
//
//     T_basic(k) = M(k, m) − Σ_{j nonbasic} M(k, j)·T_j,
//
// which is the paper's reduction (eqs. 4–7) for r = 2, the null-space line for r = 1, the simplex
// tableau for any r, and a well-conditioned system for the closed forms: C = B⁻¹A has the same
// solutions as A and contains the identity, so C·Cᵀ ⪰ I.
//
// Pivots. With complete pivoting each step takes the largest remaining entry among the columns not
// yet basic and the rows not yet used (ties go to the first entry found, scanning rows, then
// columns, in the current order), so B is well conditioned. With given columns (a simplex basis
// being refactored, or a warm start) each step takes the largest entry of the given column among
// the rows not yet used (partial pivoting). A pivot below kRankTolerance·max|A| means the columns
// are numerically dependent; with complete pivoting that is rank(A) < n. Row scaling of A leaves M
// unchanged, so tolerances on M's entries are absolute.
#pragma once

#include "taut/types.hpp"

#include <cmath>
#include <utility>

namespace taut {

constexpr double kRankTolerance = 1e-11;          // relative pivot size below which rank(A) < n
constexpr double kFeasibilityTolerance = 1e-10;   // "within the limits", relative to the tension scale
constexpr double kFlatObjectiveTolerance = 1e-13; // a cost slope this small (relative) is zero

// What a method hands to the shared final check in solve.hpp, with the tensions.
struct Answer {
    Status status = Status::NOT_RUN;
    double tolerance = 0.0;  // feasibility tolerance in newtons: entries this close to a limit are on it
    int iterations = 0;      // simplex pivots and bound flips; closed-form passes
};

struct Tableau {
    int n = 0, m = 0;
    double M[kMaxDof][kMaxCables + 1];
    int basic_of_row[kMaxDof];
    int row_of[kMaxCables];  // the row of a basic cable, −1 for a nonbasic one

    bool is_basic(int j) const noexcept { return row_of[j] >= 0; }
    double rhs(int k) const noexcept { return M[k][m]; }

    // Writes the basic columns, the identity, which eliminate() leaves out.
    void fill_basic_columns() noexcept {
        for (int i = 0; i < n; ++i)
            for (int k = 0; k < n; ++k) M[i][basic_of_row[k]] = i == k ? 1.0 : 0.0;
    }

    // Gauss–Jordan step on M(row, col), basic columns filled: cable col becomes the basic cable of
    // row, and the cable basic there before (if any) becomes nonbasic.
    void pivot(int row, int col) noexcept {
        double* pr = M[row];
        const double inv = 1.0 / pr[col];
        for (int j = 0; j <= m; ++j) pr[j] *= inv;
        pr[col] = 1.0;
        for (int i = 0; i < n; ++i) {
            if (i == row) continue;
            double* pi = M[i];
            const double f = pi[col];
            if (f == 0.0) continue;
            for (int j = 0; j <= m; ++j) pi[j] -= f * pr[j];
            pi[col] = 0.0;
        }
        if (basic_of_row[row] >= 0) row_of[basic_of_row[row]] = -1;
        basic_of_row[row] = col;
        row_of[col] = row;
    }
};

// Eliminates [A | w] into t: with complete pivoting (columns == nullptr), or on the n given
// columns in that order. Returns false when a pivot is below kRankTolerance·max|A| (t is then
// unspecified), when a given column is out of range or repeated, or when m < n. smallest_pivot,
// when given, receives the smallest |pivot| (a measure of how well conditioned B is).
//
// LU factorisation with the pivoting of the header comment, row-major, columns swapped physically
// (cable[c] is the cable in column c), then back substitution of the m − n free columns and of w
// through the triangular factor: the tableau's entries for the free cables and its right-hand side.
// Its basic columns are the identity and are not written (fill_basic_columns() does, for pivot()).
//
// N and M, when not 0, are the sizes known at compile time: the same code, with loops the compiler
// can unroll; eliminate() picks them for the common robots and falls back to run-time sizes.
template <int N, int M>
inline bool eliminate_sized(const StructureMatrix& A, const Wrench& w, Tableau& t, const int* columns,
                            double* smallest_pivot) noexcept {
    const int n = N > 0 ? N : static_cast<int>(A.rows()), m = M > 0 ? M : static_cast<int>(A.cols());
    t.n = n;
    t.m = m;
    if (m < n) return false;
    double L[kMaxDof][kMaxCables + 1];
    int cable[kMaxCables];
    double a_max = 0.0;
    for (int i = 0; i < n; ++i) {
        for (int j = 0; j < m; ++j) {
            L[i][j] = A(i, j);
            a_max = max_of(a_max, std::fabs(L[i][j]));
        }
        L[i][m] = w[i];
    }
    for (int j = 0; j < m; ++j) cable[j] = j;
    if (!(a_max > 0.0)) return false;
    const double threshold = kRankTolerance * a_max;
    for (int k = 0; k < n; ++k) {
        int best_row = k, best_col = k;
        double best = -1.0;
        if (columns) {
            best_col = -1;
            for (int c = k; c < m; ++c)
                if (cable[c] == columns[k]) best_col = c;
            if (best_col < 0) return false;
            for (int i = k; i < n; ++i) {
                const double v = std::fabs(L[i][best_col]);
                if (v > best) { best = v; best_row = i; }
            }
        } else {
            for (int i = k; i < n; ++i)
                for (int c = k; c < m; ++c) {
                    const double v = std::fabs(L[i][c]);
                    if (v > best) { best = v; best_row = i; best_col = c; }
                }
        }
        if (!(best > threshold)) return false;
        if (smallest_pivot) *smallest_pivot = k == 0 ? best : min_of(*smallest_pivot, best);
        if (best_row != k)
            for (int c = 0; c <= m; ++c) std::swap(L[k][c], L[best_row][c]);
        if (best_col != k) {
            for (int i = 0; i < n; ++i) std::swap(L[i][k], L[i][best_col]);
            std::swap(cable[k], cable[best_col]);
        }
        const double inv_pivot = 1.0 / L[k][k];
        for (int i = k + 1; i < n; ++i) {
            const double f = L[i][k] * inv_pivot;
            if (f == 0.0) continue;
            for (int c = k + 1; c <= m; ++c) L[i][c] -= f * L[k][c];
        }
    }
    // Back substitution in place: rows below i already hold B⁻¹ applied to columns n … m.
    for (int i = n - 1; i >= 0; --i) {
        const double inv_pivot = 1.0 / L[i][i];
        for (int c = n; c <= m; ++c) {
            double v = L[i][c];
            for (int l = i + 1; l < n; ++l) v -= L[i][l] * L[l][c];
            L[i][c] = v * inv_pivot;
        }
    }
    for (int i = 0; i < n; ++i) {
        for (int c = n; c < m; ++c) t.M[i][cable[c]] = L[i][c];
        t.M[i][m] = L[i][m];
        t.basic_of_row[i] = cable[i];
    }
    for (int c = 0; c < m; ++c) t.row_of[cable[c]] = c < n ? c : -1;
    return true;
}

inline bool eliminate(const StructureMatrix& A, const Wrench& w, Tableau& t, const int* columns = nullptr,
                      double* smallest_pivot = nullptr) noexcept {
    const Eigen::Index n = A.rows(), m = A.cols();
    if (n == 6 && m == 8) return eliminate_sized<6, 8>(A, w, t, columns, smallest_pivot);
    if (n == 3 && m == 5) return eliminate_sized<3, 5>(A, w, t, columns, smallest_pivot);
    if (n == 2 && m == 4) return eliminate_sized<2, 4>(A, w, t, columns, smallest_pivot);
    return eliminate_sized<0, 0>(A, w, t, columns, smallest_pivot);
}

// The feasibility tolerance of the methods that work on T itself, in newtons: kFeasibilityTolerance
// times the largest of 1 N and the limits.
inline double tension_tolerance(const Problem& p) noexcept {
    double scale = 1.0;
    for (int j = 0; j < p.n_cables(); ++j) scale = max_of(scale, max_of(std::fabs(p.t_min[j]), std::fabs(p.t_max[j])));
    return kFeasibilityTolerance * scale;
}

// The feasibility tolerance of the methods that work on a tableau: the scale also counts the basic
// solution B⁻¹w.
inline double feasibility_tolerance(const Problem& p, const Tableau& t) noexcept {
    double rhs = 0.0;
    for (int k = 0; k < t.n; ++k) rhs = max_of(rhs, std::fabs(t.rhs(k)));
    return max_of(tension_tolerance(p), kFeasibilityTolerance * rhs);
}

// How well tensions T (m) balance the wrench: ‖A·T − w‖∞, and the size it is measured against,
// the largest of 1 + ‖w‖∞ and max_i Σ_j |A_ij T_j| (the terms that cancel).
struct Balance {
    double residual = 0.0;
    double size = 1.0;
};

inline Balance balance(const Problem& p, const double* T) noexcept {
    Balance b;
    b.size = 1.0 + p.w.cwiseAbs().maxCoeff();
    for (int i = 0; i < p.n_dof(); ++i) {
        double sum = -p.w[i], magnitude = 0.0;
        for (int j = 0; j < p.n_cables(); ++j) {
            const double term = p.A(i, j) * T[j];
            sum += term;
            magnitude += std::fabs(term);
        }
        b.residual = max_of(b.residual, std::fabs(sum));
        b.size = max_of(b.size, magnitude);
    }
    return b;
}

}  // namespace taut
