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
#include <cstdint>
#include <utility>

namespace taut {

constexpr double kRankTolerance = 1e-11;          // relative pivot size below which rank(A) < n
constexpr double kFlatObjectiveTolerance = 1e-13; // a cost slope this small (relative) is zero
constexpr double kZeroReducedCost = 1e-9;         // a reduced cost this small (relative to its terms) is zero

// What a method hands to the shared final check in solve.hpp, with the tensions.
struct Answer {
    Status status = Status::NOT_RUN;
    Tolerance tolerance;          // entries within tolerance.at(limit) of a limit are on it
    int iterations = 0;           // simplex pivots and bound flips; QP steps; closed-form passes
    double smallest_pivot = NAN;  // of the method's elimination, relative to max|A|
    bool has_certificate = false; // INFEASIBLE: certificate holds a Farkas vector y (n values)
    // The method left every tension within its limits exactly and two of them on one (the basis
    // vertex of ouyang_shang.hpp): the final check has nothing to snap and the margin is 0.
    bool on_limits_exactly = false;
    double certificate[kMaxDof];
};

// Capacity R rows × C columns (plus the right-hand side): Tableau for cables (n × m), larger ones for
// the LPs that margin.hpp builds on the same simplex.
template <int R, int C>
struct TableauOf {
    static constexpr int kRows = R, kColumns = C;
    int n = 0, m = 0;
    double M[R][C + 1];
    int basic_of_row[R];
    int row_of[C];  // the row of a basic column, −1 for a nonbasic one

    bool is_basic(int j) const noexcept { return row_of[j] >= 0; }
    double rhs(int k) const noexcept { return M[k][m]; }

    // Writes the basic columns, the identity, which eliminate() leaves out.
    void fill_basic_columns() noexcept {
        for (int i = 0; i < n; ++i)
            for (int k = 0; k < n; ++k) M[i][basic_of_row[k]] = i == k ? 1.0 : 0.0;
    }

    // Gauss–Jordan step on M(row, col), basic columns filled: column col becomes the basic one of
    // row, and the one basic there before (if any) becomes nonbasic.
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

using Tableau = TableauOf<kMaxDof, kMaxCables>;

// What eliminate() leaves behind when asked: its working array, which holds the LU factors of the
// basic columns, so that a system in Bᵀ (a Farkas certificate on the same basis) costs two
// triangular solves rather than a factorisation of its own.
//     P·B = L·U,   B = A's columns cable[0 … n−1] (pivot order),  (P·B)_i = row row[i] of B,
// U on and above the diagonal of work's first n columns, L's multipliers below it (unit diagonal).
template <int R, int C>
struct BasisFactors {
    bool valid = false;  // set by a successful eliminate() that was handed this object
    int n = 0;
    double work[R][C + 1];
    int row[R];
    int cable[C];

    // Solves Bᵀ·y = v with v_k = mu[cable[k]] (mu indexed by cable), into y (n values):
    // Uᵀ z = v (forward), Lᵀ u = z (backward), y_{row[i]} = u_i.
    void solve_transposed(const double* mu, double* y) const noexcept {
        double u[R];
        for (int k = 0; k < n; ++k) {
            double v = mu[cable[k]];
            for (int i = 0; i < k; ++i) v -= work[i][k] * u[i];
            u[k] = v / work[k][k];
        }
        for (int i = n - 1; i >= 0; --i) {
            double v = u[i];
            for (int j = i + 1; j < n; ++j) v -= work[j][i] * u[j];
            u[i] = v;
        }
        for (int i = 0; i < n; ++i) y[row[i]] = u[i];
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
// unrolls in full; eliminate() picks them for the common robots and falls back to run-time sizes.
// Matrix and Vector are Eigen types (or anything with rows(), cols(), (i, j) and [i]) of at most
// R × C entries. smallest_pivot is relative to max|A|.
// Compiled without GCC's auto-vectoriser (TAUT_SCALAR_KERNEL): its two-lane code for these short rows
// made the elimination about 10 % slower (paper robot, random A; the scalar code is the same
// arithmetic, so the results do not change).
template <int N, int M, class Matrix, class Vector, int R, int C>
TAUT_SCALAR_KERNEL bool eliminate_sized(const Matrix& A, const Vector& w, TableauOf<R, C>& t, const int* columns,
                            double* smallest_pivot, double rank_tolerance,
                            BasisFactors<R, C>* factors = nullptr) noexcept {
    const int n = N > 0 ? N : static_cast<int>(A.rows()), m = M > 0 ? M : static_cast<int>(A.cols());
    t.n = n;
    t.m = m;
    if (factors) factors->valid = false;
    if (m < n) return false;
    BasisFactors<R, C> own;
    BasisFactors<R, C>& kept = factors ? *factors : own;
    auto& L = kept.work;
    auto& cable = kept.cable;
    int* row = kept.row;
    constexpr bool kFixed = N > 0 && M > 0;  // every loop below unrolled in full (for_each_index)
    const bool complete = columns == nullptr;  // complete pivoting
    // Complete pivoting's search (step k): the largest |entry| of each row i ≥ k over the columns
    // c ≥ k not yet basic (m excluded), computed where the entries are written (here for step 0,
    // by the elimination's update for the next step), in the order c = k, k + 1, …; NaN entries are
    // never the largest.
    double row_best[R];
    double a_max = 0.0;
    for_each_index<kFixed>(0, n, [&](int i) {
        double b = -1.0;
        for_each_index<kFixed>(0, m, [&](int j) {
            L[i][j] = A(i, j);
            a_max = max_of(a_max, std::fabs(L[i][j]));
            b = max_of(std::fabs(L[i][j]), b);
        });
        row_best[i] = b;
        L[i][m] = w[i];
    });
    for_each_index<kFixed>(0, m, [&](int j) { cable[j] = j; });
    for_each_index<kFixed>(0, n, [&](int i) { row[i] = i; });
    if (!(a_max > 0.0)) return false;
    const double threshold = rank_tolerance * a_max;
    const bool pivoted = for_each_index<kFixed>(0, n, [&](int k) TAUT_INLINE_BODY {
        int best_row = k, best_col = k;
        double best = -1.0;
        if (columns) {
            best_col = -1;
            for_each_index<kFixed>(k, m, [&](int c) {
                if (cable[c] == columns[k]) best_col = c;
            });
            if (best_col < 0) return false;
            for_each_index<kFixed>(k, n, [&](int i) {
                const double v = std::fabs(L[i][best_col]);
                if (v > best) { best = v; best_row = i; }
            });
        } else {
            // The largest entry, then where it first occurs in the scan order (rows, then columns):
            // the pivot of a scan that keeps the first strictly larger entry, found without a
            // compare-and-jump per entry (which mispredicts about once in four on random A): the
            // largest row maximum, the first row that has it, the first column of that row that
            // holds it, each scanned backwards with conditional moves, so that no jump depends on
            // the data.
            for_each_index<kFixed>(k, n, [&](int i) { best = max_of(row_best[i], best); });
            for_each_index<kFixed>(k, n, [&](int from_end) {
                const int i = n - 1 - (from_end - k);
                best_row = row_best[i] == best ? i : best_row;
            });
            for_each_index<kFixed>(k, m, [&](int from_end) {
                const int c = m - 1 - (from_end - k);
                best_col = std::fabs(L[best_row][c]) == best ? c : best_col;
            });
        }
        if (!(best > threshold)) return false;
        if (smallest_pivot) *smallest_pivot = k == 0 ? best : min_of(*smallest_pivot, best);
        // Swapped unconditionally (a row or column swapped with itself is unchanged): cheaper than
        // a branch that the data decides.
        for_each_index<kFixed>(0, m + 1, [&](int c) { std::swap(L[k][c], L[best_row][c]); });
        std::swap(row[k], row[best_row]);
        for_each_index<kFixed>(0, n, [&](int i) { std::swap(L[i][k], L[i][best_col]); });
        std::swap(cable[k], cable[best_col]);
        const double inv_pivot = 1.0 / L[k][k];
        for_each_index<kFixed>(k + 1, n, [&](int i) {
            const double f = L[i][k] * inv_pivot;
            L[i][k] = f;  // the multiplier, for BasisFactors (this entry is not read again here)
            double b = -1.0;  // row_best for step k + 1
            if (f != 0.0) {
                for_each_index<kFixed>(k + 1, m + 1, [&](int c) {
                    L[i][c] -= f * L[k][c];
                    if (complete && c < m) b = max_of(std::fabs(L[i][c]), b);
                });
            } else if (complete) {
                for_each_index<kFixed>(k + 1, m, [&](int c) { b = max_of(std::fabs(L[i][c]), b); });
            }
            row_best[i] = b;
        });
        return true;
    });
    if (!pivoted) return false;
    if (smallest_pivot) *smallest_pivot /= a_max;
    // Back substitution in place: rows below i already hold B⁻¹ applied to columns n … m.
    for_each_index<kFixed>(0, n, [&](int from_bottom) {
        const int i = n - 1 - from_bottom;
        const double inv_pivot = 1.0 / L[i][i];
        for_each_index<kFixed>(n, m + 1, [&](int c) {
            double v = L[i][c];
            for_each_index<kFixed>(i + 1, n, [&](int l) { v -= L[i][l] * L[l][c]; });
            L[i][c] = v * inv_pivot;
        });
    });
    for_each_index<kFixed>(0, n, [&](int i) {
        for_each_index<kFixed>(n, m, [&](int c) { t.M[i][cable[c]] = L[i][c]; });
        t.M[i][m] = L[i][m];
        t.basic_of_row[i] = cable[i];
    });
    for_each_index<kFixed>(0, m, [&](int c) { t.row_of[cable[c]] = c < n ? c : -1; });
    kept.n = n;
    kept.valid = true;
    return true;
}

using Factors = BasisFactors<kMaxDof, kMaxCables>;

inline bool eliminate(const StructureMatrix& A, const Wrench& w, Tableau& t, const int* columns = nullptr,
                      double* smallest_pivot = nullptr, double rank_tolerance = kRankTolerance,
                      Factors* factors = nullptr) noexcept {
    return with_common_sizes(static_cast<int>(A.rows()), static_cast<int>(A.cols()), [&](auto N, auto M) {
        return eliminate_sized<N, M>(A, w, t, columns, smallest_pivot, rank_tolerance, factors);
    });
}

// Any other size and capacity (the LPs of margin.hpp).
template <class Matrix, class Vector, int R, int C>
inline bool eliminate(const Matrix& A, const Vector& w, TableauOf<R, C>& t, const int* columns = nullptr,
                      double* smallest_pivot = nullptr, double rank_tolerance = kRankTolerance) noexcept {
    return eliminate_sized<0, 0>(A, w, t, columns, smallest_pivot, rank_tolerance);
}

// Solves Bᵀ·y = v for the n columns `columns` of A (B = A restricted to them): the multipliers of a
// basis (simplex duals, Farkas vectors). y and v have n entries. False when B is singular.
// R: the capacity (n ≤ R).
// Not inlined: a cold path (certificates, duals) whose frame would add to its callers' stack.
template <int R = kMaxDof, class Matrix>
TAUT_NOINLINE bool solve_transposed(const Matrix& A, const int* columns, const double* v, double* y) noexcept {
    const int n = static_cast<int>(A.rows());
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::ColMajor, R, R> Bt(n, n);
    Eigen::Matrix<double, Eigen::Dynamic, 1, Eigen::ColMajor, R, 1> rhs(n);
    for (int k = 0; k < n; ++k) {
        for (int i = 0; i < n; ++i) Bt(k, i) = A(i, columns[k]);
        rhs[k] = v[k];
    }
    TableauOf<R, R> t;
    const bool solved = n == 6   ? eliminate_sized<6, 6>(Bt, rhs, t, nullptr, nullptr, 1e-15)
                        : n == 3 ? eliminate_sized<3, 3>(Bt, rhs, t, nullptr, nullptr, 1e-15)
                                 : eliminate_sized<0, 0>(Bt, rhs, t, nullptr, nullptr, 1e-15);
    if (!solved) return false;
    for (int k = 0; k < n; ++k) y[t.basic_of_row[k]] = t.rhs(k);
    return true;
}

// The tolerance of a method that works on T itself: the scale is 1 N and the lower limits (τ
// grows with the limit compared, see Tolerance).
inline Tolerance tension_tolerance(const Problem& p, const Settings& settings = Settings()) noexcept {
    double scale = 1.0;
    for (int j = 0; j < p.n_cables(); ++j) scale = max_of(scale, std::fabs(p.t_min[j]));
    return {settings.feasibility_tolerance, scale};
}

// The tolerance of a method that works on a tableau: the scale also counts the basic solution B⁻¹w,
// the numbers the tensions are computed from.
template <int R, int C>
inline Tolerance feasibility_tolerance(const Problem& p, const TableauOf<R, C>& t, const Settings& settings = Settings()) noexcept {
    Tolerance tol = tension_tolerance(p, settings);
    for (int k = 0; k < t.n; ++k) tol.scale = max_of(tol.scale, std::fabs(t.rhs(k)));
    return tol;
}

// How well tensions T (m) balance the wrench: ‖A·T − w‖∞, and the size it is measured against,
// the largest of 1 + ‖w‖∞ and max_i Σ_j |A_ij T_j| (the terms that cancel).
struct Balance {
    double residual = 0.0;
    double size = 1.0;

    // The residual check of types.hpp; never passes when a product overflowed.
    bool within(double tolerance) const noexcept { return size < INFINITY && residual <= tolerance * size; }
};

namespace detail {

// balance() with the sizes known at compile time where kN, kM > 0 (0: p's). A is walked column by
// column (its storage order) with a running sum per row; each row still adds its terms in the
// order j = 0, 1, …, so the sums are the same bits whichever way the loops are nested.
template <int kN, int kM>
inline Balance balance_sized(const Problem& p, const double* T) noexcept {
    if constexpr (kN > 0 && kM > 0) {
        // The same sums as below, the n rows in Eigen's fixed-size vectors (two lanes a packet),
        // which GCC does not find in the loops by itself.
        using Column = Eigen::Matrix<double, kN, 1>;
        const Column w = Eigen::Map<const Column>(p.w.data());
        Column sum = -w, magnitude = Column::Zero();
        _Pragma("GCC unroll 1")  // unrolled, GCC computes every term first and keeps them on the stack
        for (int j = 0; j < kM; ++j) {
            const Column term = Eigen::Map<const Column>(p.A.data() + j * kN) * T[j];
            sum += term;
            magnitude += term.cwiseAbs();
        }
        Balance b;
        b.residual = sum.cwiseAbs().maxCoeff();
        b.size = max_of(1.0 + w.cwiseAbs().maxCoeff(), magnitude.maxCoeff());
        return b;
    }
    const int n = kN > 0 ? kN : p.n_dof(), m = kM > 0 ? kM : p.n_cables();
    const double* A = p.A.data();  // column-major, leading dimension n
    const double* w = p.w.data();
    double sum[kMaxDof], magnitude[kMaxDof], w_max = 0.0;
    for (int i = 0; i < n; ++i) {
        sum[i] = -w[i];
        magnitude[i] = 0.0;
        w_max = max_of(w_max, std::fabs(w[i]));
    }
    for (int j = 0; j < m; ++j) {
        const double t = T[j];
        for (int i = 0; i < n; ++i) {
            const double term = A[j * n + i] * t;
            sum[i] += term;
            magnitude[i] += std::fabs(term);
        }
    }
    Balance b;
    b.size = 1.0 + w_max;
    for (int i = 0; i < n; ++i) {
        b.residual = max_of(b.residual, std::fabs(sum[i]));
        b.size = max_of(b.size, magnitude[i]);
    }
    return b;
}

}  // namespace detail

inline Balance balance(const Problem& p, const double* T) noexcept {
    return with_common_sizes(p.n_dof(), p.n_cables(), [&](auto N, auto M) { return detail::balance_sized<N, M>(p, T); });
}

}  // namespace taut

#include <Eigen/Cholesky>

namespace taut {

// The least-norm solution z of E·z = ρ (E: n × k of rank n, k ≤ kMaxCables) and its multipliers μ
// (z = Eᵀμ, i.e. E·Eᵀ·μ = ρ), without forming E·Eᵀ, whose condition number is cond(E)²: the
// tableau C = B⁻¹E of E has the same solutions and contains the identity, so C·Cᵀ = I + F·Fᵀ ⪰ I
// (F its non-basic columns) is well conditioned; z = Cᵀ·(C·Cᵀ)⁻¹·B⁻¹ρ and μ = B⁻ᵀ·(C·Cᵀ)⁻¹·B⁻¹ρ.
// mu may be null. False when rank(E) < n.
inline bool least_norm_solution(const StructureMatrix& E, const Wrench& rho, double* z, double* mu,
                                double rank_tolerance = kRankTolerance) noexcept {
    const int n = static_cast<int>(E.rows()), k = static_cast<int>(E.cols());
    Tableau t;
    if (!eliminate(E, rho, t, nullptr, nullptr, rank_tolerance)) return false;
    using Small = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::ColMajor, kMaxDof, kMaxDof>;
    Small G(n, n);
    Wrench b(n);
    for (int a = 0; a < n; ++a) {
        b[a] = t.rhs(a);
        for (int c = 0; c <= a; ++c) {
            double v = a == c ? 1.0 : 0.0;
            for (int i = 0; i < k; ++i)
                if (!t.is_basic(i)) v += t.M[a][i] * t.M[c][i];
            G(a, c) = G(c, a) = v;
        }
    }
    const Eigen::LLT<Small> llt(G);
    if (llt.info() != Eigen::Success) return false;
    const Wrench y = llt.solve(b);
    for (int i = 0; i < k; ++i) {
        if (t.is_basic(i)) {
            z[i] = y[t.row_of[i]];
        } else {
            double v = 0.0;
            for (int a = 0; a < n; ++a) v += t.M[a][i] * y[a];
            z[i] = v;
        }
    }
    if (mu && !solve_transposed(E, t.basic_of_row, y.data(), mu)) return false;
    return true;
}

namespace detail {

// The bound on the relative rounding of the certificate's sums (certify_infeasible), and on the
// rounding of one g_j = (Aᵀy)_j relative to Σ_i |A_ij y_i|.
inline double certificate_rounding(int n, int m) noexcept { return 4.0 * (n + m) * 2.220446049250313e-16; }

// certify_infeasible() with the sizes known at compile time where kN, kM > 0 (0: p's).
template <int kN, int kM>
inline double certify_infeasible_sized(const Problem& p, const double* y) noexcept {
    const int n = kN > 0 ? kN : p.n_dof(), m = kM > 0 ? kM : p.n_cables();
    const double* A = p.A.data();  // column-major, leading dimension n
    const double *w = p.w.data(), *t_min = p.t_min.data(), *t_max = p.t_max.data();
    double yw = 0.0, magnitude = 0.0;
    for (int i = 0; i < n; ++i) {
        yw += y[i] * w[i];
        magnitude += std::fabs(y[i] * w[i]);
    }
    // Each side's rounding charges a cable's g at the limit that side takes (t_max for g > 0 on
    // the top, t_min on the bottom), or at the larger limit where the rounding of g hides its sign:
    // a cable given 1e12 N for "no limit" costs nothing when g keeps it on its other limit.
    const double factor = certificate_rounding(n, m);
    double top = 0.0, bottom = 0.0, g_max = 0.0, top_size = magnitude, bottom_size = magnitude;
    for (int j = 0; j < m; ++j) {
        double g = 0.0, g_size = 0.0;
        for (int i = 0; i < n; ++i) {
            g += A[j * n + i] * y[i];
            g_size += std::fabs(A[j * n + i] * y[i]);
        }
        const double lo = g * t_min[j], hi = g * t_max[j];
        top += max_of(lo, hi);
        bottom += min_of(lo, hi);
        const double low_size = std::fabs(t_min[j]), high_size = std::fabs(t_max[j]);
        const double wide = max_of(low_size, high_size), weight = g_size + std::fabs(g);
        const bool sure = std::fabs(g) > factor * g_size;
        top_size += weight * (sure ? (g > 0.0 ? high_size : low_size) : wide);
        bottom_size += weight * (sure ? (g > 0.0 ? low_size : high_size) : wide);
        g_max = max_of(g_max, std::fabs(g));
    }
    const double gap = max_of(yw - top - factor * top_size, bottom - yw - factor * bottom_size);
    return g_max > 0.0 ? gap / g_max : NAN;
}

}  // namespace detail

// The Farkas test of types.hpp, on the problem's own data: with g = Aᵀy, every T with A·T = w has
// gᵀT = yᵀw, and over the box gᵀT ranges over [Σ_j min(g_j t_min_j, g_j t_max_j), Σ_j max(…)]. When
// yᵀw lies outside that range by more than the rounding of the sums can explain (a bound of
// 4(n + m)·ε times the magnitudes summed), no tensions within the limits balance w. Returns that
// margin divided by max_j |g_j| (newtons of tension the limits lack), > 0 when y certifies, ≤ 0
// (or NaN) when it does not.
inline double certify_infeasible(const Problem& p, const double* y) noexcept {
    return with_common_sizes(p.n_dof(), p.n_cables(),
                             [&](auto N, auto M) { return detail::certify_infeasible_sized<N, M>(p, y); });
}

// A Farkas vector found on a basis (the simplex's phase 1, the plane's pairs) has g_j = 0 up to
// rounding on its basic cables, and where such a cable has a huge limit (1e12 N for "no limit")
// that rounding times the limit can swamp the proof. sharpen_certificate() moves y by the least δ
// that gives those cables (at most n − 1, the largest rounding first) a g_j of a clear sign, the
// sign that puts them on the limit nearer zero on the side that y proves: A_Jᵀ(y + δ) = target,
// a few hundred roundings of g_j. Writes y + δ into out (n values) and returns its
// certify_infeasible() margin; NaN when there is nothing to sharpen or A_J is singular.
inline double sharpen_certificate(const Problem& p, const double* y, double* out) noexcept {
    const int n = p.n_dof(), m = p.n_cables();
    const double factor = detail::certificate_rounding(n, m);
    double g[kMaxCables], g_size[kMaxCables];
    double yw = 0.0, top = 0.0, bottom = 0.0;
    for (int i = 0; i < n; ++i) yw += y[i] * p.w[i];
    for (int j = 0; j < m; ++j) {
        g[j] = g_size[j] = 0.0;
        for (int i = 0; i < n; ++i) {
            g[j] += p.A(i, j) * y[i];
            g_size[j] += std::fabs(p.A(i, j) * y[i]);
        }
        top += max_of(g[j] * p.t_min[j], g[j] * p.t_max[j]);
        bottom += min_of(g[j] * p.t_min[j], g[j] * p.t_max[j]);
    }
    const bool upper = yw - top >= bottom - yw;  // y proves yᵀw > max gᵀT (else < min gᵀT)
    // The cables whose g_j has no sure sign, by the rounding they cost (g_size × the wider limit).
    int J[kMaxDof];
    double rounding[kMaxDof];
    int k = 0;
    for (int j = 0; j < m; ++j) {
        if (std::fabs(g[j]) > factor * g_size[j] || p.t_min[j] == p.t_max[j] || !(g_size[j] > 0.0)) continue;
        const double c = g_size[j] * max_of(std::fabs(p.t_min[j]), std::fabs(p.t_max[j]));
        int a;
        if (k < n - 1) a = k++;
        else if (k > 0 && c > rounding[k - 1]) a = k - 1;  // full: the n − 1 costliest stay
        else continue;
        for (; a > 0 && rounding[a - 1] < c; --a) {
            J[a] = J[a - 1];
            rounding[a] = rounding[a - 1];
        }
        J[a] = j;
        rounding[a] = c;
    }
    if (k == 0) return NAN;
    // δ = A_J z with (A_Jᵀ A_J) z = target − g_J: the least move that sets those g_j.
    using Small = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::ColMajor, kMaxDof, kMaxDof>;
    Small G(k, k);
    Wrench r(k);
    for (int a = 0; a < k; ++a) {
        const int j = J[a];
        const bool lower_is_nearer = p.t_min[j] + p.t_max[j] >= 0.0;
        const double sign = lower_is_nearer == upper ? -1.0 : 1.0;  // top: g < 0 takes t_min; bottom: g > 0
        r[a] = sign * 256.0 * factor * g_size[j] - g[j];
        for (int b = 0; b <= a; ++b) G(a, b) = G(b, a) = p.A.col(j).dot(p.A.col(J[b]));
    }
    const Eigen::LLT<Small> llt(G);
    if (llt.info() != Eigen::Success) return NAN;
    const Wrench z = llt.solve(r);
    for (int i = 0; i < n; ++i) {
        double v = y[i];
        for (int a = 0; a < k; ++a) v += p.A(i, J[a]) * z[a];
        out[i] = v;
    }
    return certify_infeasible(p, out);
}

}  // namespace taut
