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
// invertible. taut runs LU elimination on [A | w] with complete pivoting (tableau.hpp, shared with
// the other methods): each step takes the largest remaining entry as pivot, so the n pivot columns
// form a well-conditioned A₁ and the two columns never chosen are the free cables. A pivot below
// kRankTolerance · max|A| means rank(A) < n.
// Along a trajectory a caller may prefer two free cables (e.g. the previous sample's) so that the
// plane coordinates do not change without reason: reduce(p, red, preferred) keeps them while the
// smallest pivot of their A₁ (the other n columns, partial pivoting) is at least
// kPreferredPivotRatio times the smallest pivot of the default choice, i.e. while their A₁ is not
// much worse conditioned than the best; otherwise it answers the default. reduce(p, red) is the
// default alone.
// With a warm start (Problem::plane_warm_start: the previous solve's pivot order and reference
// pivot, the smallest pivot of the last complete pivoting), the elimination runs first on the
// previous basic cables in their pivot order (partial pivoting) and is accepted while its smallest
// pivot is at least kPreferredPivotRatio times the reference: one elimination instead of two. The
// reference is that of the last complete pivoting, not of this pose: the rule bounds how far the
// conditioning may fall along the way. When the test fails, complete pivoting runs (and refreshes
// the reference), and the warm tableau is still kept if it passes the rule above against the new
// best. A caller's preferred free cables that are basic in the pivot order win over it (the rule
// above, from scratch).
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
//
// Warm start of the vertex. Along a trajectory the optimal vertex is usually met by the same two
// lines as at the previous pose (Problem::plane_warm_start: strips i, j and which side of each).
// That pair's bound for d = λ, with the arithmetic of the projection's winner, is a valid lower
// bound whenever its dual weights α, β have the signs that pick those sides; if it is not a tie
// (Extreme::tie), its vertex lies in every strip (Reduced::contains) and no other strip's side
// passes within its τ of the vertex (not degenerate), the vertex attains the bound and is the
// optimum by weak duality, without the projection over every pair. Otherwise (and for infeasible,
// flat-objective and degenerate cases) the cold path runs. Either way the answer is the same vertex
// as the cold path's whenever the projection's winner is that pair, bit for bit.
// Before any of that, the Ouyang–Shang solve (solve.hpp) tries the same vertex as an LP basis
// (basis_vertex()): the two lines' cables held on their limits, the other n basic. That needs one
// n × n factorisation and no plane at all: T_B = A_B⁻¹(w − a_i T_i − a_j T_j) must lie more than τ
// inside its limits, and the reduced costs c − Aᵀy of the two cables (y = A_B⁻ᵀ c_B) must keep
// them on their sides, clearly non-zero; these are the conditions above (the dual weights α, β are
// minus those reduced costs), so the vertex is the same, to rounding rather than bit for bit. Its
// rows are taken in the order the previous basis vertex pivoted them (PlaneWarmStart::row_order),
// so that partial pivoting rarely swaps, and a Solver keeps its factors while A is held.
//
// Feasible means: some point violates no strip side by more than its tolerance τ (types.hpp: relative
// to the limit of that side and to the scale of B⁻¹w), i.e. the polygon with its strips widened by τ
// is non-empty. When it is empty, the widened y-range of §4.1 has y_min > y_max, and the two pairs of
// lines that give y_min and y_max combine four cable constraints into a Farkas certificate
// (certificate()): their weights cancel x and y, so Σ μ_j T_j is the same for every solution of
// A·T = w, yet lies outside its range over the limits.
// Every method on the plane decides it the same way (decide()), so that they agree on feasibility
// even for a polygon that is empty, or a point, within rounding.
// Ties are broken towards the centre of the optimal set: the midpoint of an optimal edge, and the
// Theorem 1 point when λ = 0 (every feasible point is optimal).
//
// Theorem 1 (paper §4.1): the centre of the polygon's bounding box is feasible whenever the polygon
// is non-empty (it may lie on the boundary; where rounding puts it outside, enumerate_vertices takes
// the mean of the vertices instead).
#pragma once

#include "taut/tableau.hpp"
#include "taut/types.hpp"

#include <cmath>
#include <utility>

namespace taut {
namespace ouyang_shang {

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
    double tol_low = 0.0;       // τ of every lower side: tolerance.at(t_min_j) = tolerance.base(), as the
                                // scale counts every |t_min_j|
    double tol_hi[kMaxCables];  // τ of each upper side: tolerance.at(t_max_j)
    double lambda[2] = {0.0, 0.0};  // cᵀT = h + λ·(x, y)
    double h = 0.0;
    Tolerance tolerance;  // τ(L) = tolerance.at(L); tolerance.base() is τ at the scale
    Factors factors;      // of the basic columns, when reduce() kept them (for basic_multipliers())

    double tension(int j, double x, double y) const noexcept { return g[j] + a[j] * x + b[j] * y; }

    // A point is within a side when it misses it by no more than the side's τ plus the rounding of
    // the terms a_j x + b_j y it is measured by (bounded by kTermRounding of |a_j x| + |b_j y|). On
    // a polygon reaching 1e9 N (limits of 6e9 N) those terms round by ~1e-7 N, where τ of a lower
    // limit of a few newtons is 1e-9 N: without it a vertex would miss its own lines.
    static constexpr double kTermRounding = 4.0 * 2.220446049250313e-16;
    double term_rounding(int j, double x, double y) const noexcept {
        return kTermRounding * (std::fabs(a[j] * x) + std::fabs(b[j] * y));
    }

    // The tensions at (x, y) into T (m values), each set onto a limit it misses by no more than a
    // point within that side can (its τ, the test's rounding and that of g_j + a_j x + b_j y): so
    // the Theorem 1 point of a polygon reaching 1e9 N, which may lie on a side (paper §4.1), gets
    // the limit of that side, not a tension 1e-8 N beyond it. The final check's balance still holds
    // the tensions to A·T = w.
    void tensions(const Problem& p, double x, double y, double* T) const noexcept {
        double terms = 0.0;
        for (int j = 0; j < m; ++j) {
            const double ax = a[j] * x, by = b[j] * y;
            T[j] = g[j] + ax + by;
            terms = max_of(terms, std::fabs(ax) + std::fabs(by));
        }
        // Near the limits' scale the rounding is below 1e-3·τ, which the final check allows.
        if (!(3.0 * kTermRounding * terms > 1e-3 * tol_low)) return;
        for (int j = 0; j < m; ++j) {
            const double t = T[j], lo_j = p.t_min[j], hi_j = p.t_max[j];
            // That of g_j (≤ ε·|g_j| ≤ ε·S) is within τ; the test's and the sum's, 3 × kTermRounding.
            const double rounding = 3.0 * term_rounding(j, x, y);
            T[j] = t < lo_j && t >= lo_j - (tol_low + rounding)     ? lo_j
                   : t > hi_j && t <= hi_j + (tol_hi[j] + rounding) ? hi_j
                                                                    : t;
        }
    }

    // Largest violation of any strip at (x, y), in newtons (≤ 0 inside).
    double violation(double x, double y) const noexcept {
        double worst = -INFINITY;
        for (int j = 0; j < m; ++j) {
            const double v = a[j] * x + b[j] * y;
            worst = max_of(worst, max_of(lo[j] - v, v - hi[j]));
        }
        return worst;
    }
    // Largest excess over the strips widened by widen·τ and the rounding of their terms, in newtons
    // (≤ 0 inside them).
    double excess(double x, double y, double widen = 1.0) const noexcept {
        double worst = -INFINITY;
        for (int j = 0; j < m; ++j) {
            const double v = a[j] * x + b[j] * y, r = term_rounding(j, x, y);
            worst = max_of(worst, max_of(lo[j] - widen * tol_low - r - v, v - hi[j] - widen * tol_hi[j] - r));
        }
        return worst;
    }
    bool contains(double x, double y) const noexcept {
        return std::isfinite(x) && std::isfinite(y) && excess(x, y) <= 0.0;
    }
};

// What a warm elimination keeps for the next one on the same A (a pose held while the wrench
// changes, as along Fig. 11): the tableau's free columns depend on A alone, and B⁻¹w is computed
// again from the stored row swaps, multipliers and triangular factor with the full elimination's
// arithmetic, so the answer is the same, bit for bit, as without them. The Solver owns one and
// sets matrix_unchanged when it knows that A is, bit for bit, the previous solve's; the factors are
// stored only then (the second time a matrix is met), so a trajectory whose A changes at every step
// does not pay for them.
struct WarmFactors {
    bool matrix_unchanged = false;  // set by the owner before each solve
    bool has_factors = false;
    int n = 0, m = 0;
    double rank_tolerance = 0.0;
    double smallest_pivot = NAN;
    int cable[kMaxCables];                     // the basic cables in pivot order, then the free ones
    double free_column[kMaxDof][kMaxCables];   // the tableau's entry of row i, column cable[c] (c ≥ n)
    int swap_row[kMaxDof];                     // step k swapped rows k and swap_row[k]
    double multiplier[kMaxDof][kMaxDof];       // step k took multiplier[k][i] × row k from row i > k
    double upper[kMaxDof][kMaxDof];            // the triangular factor: upper[i][l], l > i
    double inv_pivot[kMaxDof];

    // The basis vertex's (basis_vertex()): P·A_B = L·U for the vertex's two strips, column by column
    // (lu[c][r] is entry (r, c)): L's multipliers below the diagonal, U on and above it; order[r]
    // is the row of A that is row r of P·A_B.
    struct Vertex {
        bool valid = false;
        int strip[2] = {-1, -1};
        int order[kMaxDof];
        double rank_tolerance = 0.0;
        double smallest_pivot = NAN;
        double lu[kMaxDof][kMaxDof];
        double inv_pivot[kMaxDof];  // 1 / U(k, k)
    } vertex;

    void forget() noexcept { matrix_unchanged = has_factors = vertex.valid = false; }
    // What the owner calls when A is not the previous solve's: every factor is of an A gone.
    void matrix_changed() noexcept { has_factors = vertex.valid = false; }
    // Whether any factors are kept (for the next solve on the same A).
    bool kept() const noexcept { return has_factors || vertex.valid; }

    // Whether they factor this problem's A pivoted on columns with this rank tolerance.
    bool hold(int rows, int cols, const int* columns, double tolerance) const noexcept {
        if (!(matrix_unchanged && has_factors) || rows != n || cols != m || tolerance != rank_tolerance) return false;
        for (int k = 0; k < n; ++k)
            if (columns[k] != cable[k]) return false;
        return true;
    }
};

namespace detail {

// The plane of a tableau whose two nonbasic cables are the free ones. kN, kM: the sizes when known
// at compile time (0: p's), for loops the compiler can unroll; the same arithmetic either way.
template <int kN, int kM>
inline void reduce_from_sized(const Problem& p, const Tableau& t, Reduced& red, const Settings& settings) noexcept {
    const int n = kN > 0 ? kN : p.n_dof(), m = kM > 0 ? kM : p.n_cables();
    // x is the lower-numbered free cable, y the other.
    int f = 0;
    for (int j = 0; j < m && f < 2; ++j)
        if (!t.is_basic(j)) red.free_cables[f++] = j;
    const int fx = red.free_cables[0], fy = red.free_cables[1];
    red.m = m;
    red.g[fx] = 0.0; red.a[fx] = 1.0; red.b[fx] = 0.0;
    red.g[fy] = 0.0; red.a[fy] = 0.0; red.b[fy] = 1.0;
    for (int i = 0; i < n; ++i) {
        const int j = t.basic_of_row[i];
        red.g[j] = t.rhs(i);
        red.a[j] = -t.M[i][fx];
        red.b[j] = -t.M[i][fy];
    }
    double lx = p.cost[fx], ly = p.cost[fy], h = 0.0;
    double scale = 1.0;  // feasibility_tolerance()'s: 1 N, every |t_min_j| and every |g_j| (= B⁻¹w)
    for (int j = 0; j < m; ++j) {
        red.lo[j] = p.t_min[j] - red.g[j];
        red.hi[j] = p.t_max[j] - red.g[j];
        scale = max_of(scale, max_of(std::fabs(p.t_min[j]), std::fabs(red.g[j])));
        if (j != fx && j != fy) {
            lx += p.cost[j] * red.a[j];
            ly += p.cost[j] * red.b[j];
            h += p.cost[j] * red.g[j];
        }
    }
    red.lambda[0] = lx;
    red.lambda[1] = ly;
    red.h = h;
    red.tolerance = {settings.feasibility_tolerance, scale};
    red.tol_low = red.tolerance.base();
    for (int j = 0; j < m; ++j) red.tol_hi[j] = red.tolerance.at(p.t_max[j]);
}

inline void reduce_from(const Problem& p, const Tableau& t, Reduced& red, const Settings& settings) noexcept {
    with_common_sizes(p.n_dof(), p.n_cables(), [&](auto N, auto M) { reduce_from_sized<N, M>(p, t, red, settings); });
}

}  // namespace detail

namespace detail {

// The tableau of [A | w] on the n given basic columns, pivoted in that order with partial pivoting
// (tableau.hpp's rule for given columns), for the warm start: the columns are gathered in pivot
// order once, so the elimination needs neither a column search nor column swaps, and the sizes are
// known at compile time where eliminate() knows them (the loops are unrolled: the warm step's
// largest cost). False as eliminate() with columns: a pivot below rank_tolerance·max|A|, or a
// column out of range or repeated. smallest_pivot receives the smallest |pivot| relative to max|A|.
// factors (optional, the Solver's): with the A, columns and rank tolerance of the elimination they
// hold, only B⁻¹w is computed, from them, with the same arithmetic (the same bits); otherwise they
// receive this elimination's.
template <int N, int M>
inline bool eliminate_on_columns_sized(const StructureMatrix& A, const Wrench& w, Tableau& t, const int* columns,
                                       double& smallest_pivot, double rank_tolerance, WarmFactors* factors) noexcept {
    const int n = N > 0 ? N : static_cast<int>(A.rows()), m = M > 0 ? M : static_cast<int>(A.cols());
    constexpr bool kFixed = N > 0 && M > 0;  // every loop below unrolled in full (for_each_index)
    t.n = n;
    t.m = m;
    if (m < n) return false;
    if (factors && factors->hold(n, m, columns, rank_tolerance)) {
        double r[kMaxDof];
        for_each_index<kFixed>(0, n, [&](int i) { r[i] = w[i]; });
        for_each_index<kFixed>(0, n, [&](int k) {
            std::swap(r[k], r[factors->swap_row[k]]);
            for_each_index<kFixed>(k + 1, n, [&](int i) { r[i] -= factors->multiplier[k][i] * r[k]; });
        });
        for_each_index<kFixed>(0, n, [&](int from_bottom) {
            const int i = n - 1 - from_bottom;
            double v = r[i];
            for_each_index<kFixed>(i + 1, n, [&](int l) { v -= factors->upper[i][l] * r[l]; });
            r[i] = v * factors->inv_pivot[i];
        });
        for_each_index<kFixed>(0, n, [&](int i) {
            for_each_index<kFixed>(n, m, [&](int c) { t.M[i][factors->cable[c]] = factors->free_column[i][c]; });
            t.M[i][m] = r[i];
            t.basic_of_row[i] = factors->cable[i];
        });
        for_each_index<kFixed>(0, m, [&](int c) { t.row_of[factors->cable[c]] = c < n ? c : -1; });
        smallest_pivot = factors->smallest_pivot;
        return true;
    }
    const bool keep = factors && factors->matrix_unchanged;  // met twice: its factors are worth keeping
    if (factors) factors->has_factors = false;
    int cable[kMaxCables];  // column c of L is cable[c]: the basic ones in pivot order, then the free ones
    bool basic[kMaxCables] = {};
    const bool distinct = for_each_index<kFixed>(0, n, [&](int k) {
        const int j = columns[k];
        if (j < 0 || j >= m || basic[j]) return false;
        basic[j] = true;
        cable[k] = j;
        return true;
    });
    if (!distinct) return false;
    int next_free = n;
    for_each_index<kFixed>(0, m, [&](int j) {
        if (!basic[j]) cable[next_free++] = j;
    });
    double L[kMaxDof][kMaxCables + 1];
    double a_max = 0.0;
    const double* a = A.data();  // column-major, leading dimension n
    for_each_index<kFixed>(0, m, [&](int c) {
        const double* column = a + cable[c] * n;
        for_each_index<kFixed>(0, n, [&](int i) {
            L[i][c] = column[i];
            a_max = max_of(a_max, std::fabs(column[i]));
        });
    });
    for_each_index<kFixed>(0, n, [&](int i) { L[i][m] = w[i]; });
    if (!(a_max > 0.0)) return false;
    const double threshold = rank_tolerance * a_max;
    double smallest = INFINITY, inv_pivot_of[kMaxDof], multiplier[kMaxDof][kMaxDof];
    int swap_row[kMaxDof];
    const bool pivoted = for_each_index<kFixed>(0, n, [&](int k) {
        int best_row = k;
        double best = std::fabs(L[k][k]);
        for_each_index<kFixed>(k + 1, n, [&](int i) {
            const double v = std::fabs(L[i][k]);
            if (v > best) { best = v; best_row = i; }
        });
        if (!(best > threshold)) return false;
        smallest = min_of(smallest, best);
        swap_row[k] = best_row;
        // The entries left of k are not read again.
        for_each_index<kFixed>(k, m + 1, [&](int c) { std::swap(L[k][c], L[best_row][c]); });
        const double inv_pivot = inv_pivot_of[k] = 1.0 / L[k][k];
        for_each_index<kFixed>(k + 1, n, [&](int i) {
            const double f = multiplier[k][i] = L[i][k] * inv_pivot;
            for_each_index<kFixed>(k + 1, m + 1, [&](int c) { L[i][c] -= f * L[k][c]; });
        });
        return true;
    });
    if (!pivoted) return false;
    smallest_pivot = smallest / a_max;
    if (keep) {  // the factors of the free columns and of w
        for_each_index<kFixed>(0, n, [&](int i) {
            for_each_index<kFixed>(i + 1, n, [&](int l) { factors->upper[i][l] = L[i][l]; });
            factors->inv_pivot[i] = inv_pivot_of[i];
            factors->swap_row[i] = swap_row[i];
            for_each_index<kFixed>(i + 1, n, [&](int l) { factors->multiplier[i][l] = multiplier[i][l]; });
        });
    }
    for_each_index<kFixed>(0, n, [&](int from_bottom) {  // back substitution of the free columns and w
        const int i = n - 1 - from_bottom;
        const double inv_pivot = inv_pivot_of[i];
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
    if (keep) {
        factors->n = n;
        factors->m = m;
        factors->rank_tolerance = rank_tolerance;
        for_each_index<kFixed>(0, m, [&](int c) { factors->cable[c] = cable[c]; });
        for_each_index<kFixed>(0, n, [&](int i) {
            for_each_index<kFixed>(n, m, [&](int c) { factors->free_column[i][c] = L[i][c]; });
        });
        factors->smallest_pivot = smallest_pivot;
        factors->has_factors = true;
    }
    return true;
}

inline bool eliminate_on_columns(const StructureMatrix& A, const Wrench& w, Tableau& t, const int* columns,
                                 double& smallest_pivot, double rank_tolerance, WarmFactors* factors) noexcept {
    return with_common_sizes(static_cast<int>(A.rows()), static_cast<int>(A.cols()), [&](auto N, auto M) {
        return eliminate_on_columns_sized<N, M>(A, w, t, columns, smallest_pivot, rank_tolerance, factors);
    });
}

// Whether the warm start's pivot order can be used with the preferred free cables: none preferred,
// or neither of them basic in it.
inline bool pivot_order_fits(const PlaneWarmStart& hint, const int preferred[2], int n) noexcept {
    if (!hint.has_pivot_order()) return false;
    if (preferred[0] < 0) return true;
    for (int k = 0; k < n; ++k)
        if (hint.pivot_order[k] == preferred[0] || hint.pivot_order[k] == preferred[1]) return false;
    return true;
}

// The two cables outside the warm start's pivot order, in increasing order, into outside: false
// when there is no pivot order, or it is not n distinct cables of m = n + 2.
inline bool cables_outside(const PlaneWarmStart& hint, int n, int m, int outside[2]) noexcept {
    if (!hint.has_pivot_order() || m != n + 2 || m > kMaxCables) return false;
    unsigned basic = 0;  // bit j: cable j is in the pivot order
    for (int k = 0; k < n; ++k) {
        const unsigned j = static_cast<unsigned>(hint.pivot_order[k]);  // a negative one wraps beyond m
        if (j >= static_cast<unsigned>(m) || (basic >> j & 1u)) return false;
        basic |= 1u << j;
    }
    // n distinct of n + 2: exactly two bits are clear; each found as the index of a lowest set bit
    // (a de Bruijn sequence: the top five bits of that power of two times it are distinct).
    static constexpr int kIndexOfBit[32] = {0,  1,  28, 2,  29, 14, 24, 3, 30, 22, 20, 15, 25, 17, 4,  8,
                                            31, 27, 13, 23, 21, 19, 16, 7, 26, 12, 18, 6,  11, 5,  10, 9};
    const unsigned free = ~basic & ((1u << m) - 1u), rest = free & (free - 1u);
    outside[0] = kIndexOfBit[((free & (0u - free)) * 0x077CB531u) >> 27];
    outside[1] = kIndexOfBit[((rest & (0u - rest)) * 0x077CB531u) >> 27];
    return true;
}

// The warm start a reduction hands on: the pivot order of the tableau it chose and the reference.
inline void record_reduction(const Tableau& t, double reference_pivot, PlaneWarmStart* next) noexcept {
    if (!next) return;
    for (int k = 0; k < t.n; ++k) next->pivot_order[k] = t.basic_of_row[k];
    next->reference_pivot = reference_pivot;
}

}  // namespace detail

// Reduction (eqs. 4–7) from the tableau of complete pivoting (tableau.hpp), keeping the cables
// preferred[0], preferred[1] free while their A₁ is well conditioned (see "Choice of free cables");
// preferred = {-1, -1} is the default choice. Returns RANK_DEFICIENT when rank(A) < n, else
// OPTIMAL (meaning: done).
// smallest_pivot (optional) receives the smallest pivot of the chosen A₁, relative to max|A|.
// hint (optional): the warm start of "Choice of free cables"; next (optional) receives the one for
// the following solve (its pivot order and reference; the vertex is optimum()'s to fill).
// factors (optional): the warm elimination's, kept between calls (WarmFactors).
inline Status reduce(const Problem& p, Reduced& red, const int preferred[2], const Settings& settings = Settings(),
                     double* smallest_pivot = nullptr, const PlaneWarmStart* hint = nullptr,
                     PlaneWarmStart* next = nullptr, WarmFactors* factors = nullptr) noexcept {
    const int n = p.n_dof();
    red.factors.valid = false;  // until the complete pivoting below keeps its own
    Tableau kept;
    double kept_pivot = NAN;
    const bool warm = hint && detail::pivot_order_fits(*hint, preferred, n);
    const bool kept_valid =
        warm && detail::eliminate_on_columns(p.A, p.w, kept, hint->pivot_order, kept_pivot, settings.rank_tolerance, factors);
    if (kept_valid && kept_pivot >= kPreferredPivotRatio * hint->reference_pivot) {
        detail::reduce_from(p, kept, red, settings);
        if (smallest_pivot) *smallest_pivot = kept_pivot;
        detail::record_reduction(kept, hint->reference_pivot, next);
        return Status::OPTIMAL;
    }
    Tableau t;
    double best_pivot;
    if (!eliminate(p.A, p.w, t, nullptr, &best_pivot, settings.rank_tolerance, &red.factors))
        return Status::RANK_DEFICIENT;
    if (smallest_pivot) *smallest_pivot = best_pivot;
    const int f0 = preferred[0], f1 = preferred[1];
    bool keep = kept_valid && kept_pivot >= kPreferredPivotRatio * best_pivot;  // the warm tableau, against this best
    if (!warm && f0 >= 0 && f1 >= 0 && (t.is_basic(f0) || t.is_basic(f1))) {
        int columns[kMaxDof];
        int k = 0;
        for (int j = 0; j < p.n_cables(); ++j)
            if (j != f0 && j != f1) columns[k++] = j;
        keep = eliminate(p.A, p.w, kept, columns, &kept_pivot, settings.rank_tolerance) &&
               kept_pivot >= kPreferredPivotRatio * best_pivot;
    }
    if (keep) {
        detail::reduce_from(p, kept, red, settings);
        red.factors.valid = false;  // those are of the default choice's basis
        if (smallest_pivot) *smallest_pivot = kept_pivot;
        detail::record_reduction(kept, best_pivot, next);
        return Status::OPTIMAL;
    }
    detail::reduce_from(p, t, red, settings);
    detail::record_reduction(t, best_pivot, next);
    return Status::OPTIMAL;
}

// The default choice of free cables.
inline Status reduce(const Problem& p, Reduced& red) noexcept {
    const int none[2] = {-1, -1};
    return reduce(p, red, none);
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

namespace detail {

// The pair of strips i < j along d, each line on the side its dual weight picks: side_i and side_j
// hold (lower, upper) of each strip. value is the pair's bound −(α·s_i + β·s_j) and (x, y) the
// lines' intersection: the arithmetic of every pair of the projection below, written once.
// D = a_i·b_j − b_i·a_j ≠ 0 is the caller's to ensure.
inline Extreme pair_of_lines(const Reduced& red, int i, int j, const double side_i[2], const double side_j[2],
                             double dx, double dy) noexcept {
    const double ai = red.a[i], bi = red.b[i], aj = red.a[j], bj = red.b[j];
    const double inv_D = 1.0 / (ai * bj - bi * aj);
    const double alpha = (dy * aj - dx * bj) * inv_D;
    const double beta = (dx * bi - dy * ai) * inv_D;
    const double si = side_i[alpha >= 0.0], sj = side_j[beta >= 0.0];
    Extreme e;
    e.value = -(alpha * si + beta * sj);
    e.strip[0] = i; e.strip[1] = j;
    e.upper[0] = alpha >= 0.0; e.upper[1] = beta >= 0.0;
    e.weight[0] = std::fabs(alpha); e.weight[1] = std::fabs(beta);
    e.x = (si * bj - bi * sj) * inv_D;
    e.y = (ai * sj - si * aj) * inv_D;
    return e;
}

// Fourier–Motzkin projection along d (header comment), of the strips widened by widen·τ when
// kWidened; the plain projection is the hot path and computes no widening. kM is m when known at
// compile time (0: red.m).
//
// Straight-line code: every pair's bound is computed independently (a pair of (nearly) parallel
// strips gives −∞ instead of being skipped, the picked sides are loads at an index), then reduced
// with max, and the first pair attaining the largest is looked up; only where that search stops
// depends on the data (on random problems the branches of a loop that skips and compares
// mispredict about half the time). The winner is exactly the pair, with the same arithmetic, of a loop that keeps
// the first strictly larger bound.
// kOpposite: the projection along −d as well, into *opposite, from the same pairs: along −d a
// pair's α and β change sign (exactly), so its D, 1/D and sides are shared and only the bound and
// the max are computed twice; each result is the one-direction call's, up to the sign of a zero.
template <bool kWidened, bool kOpposite, int kM>
inline Extreme project_strips_sized(const Reduced& red, double dx, double dy, double widen,
                                    Extreme* opposite = nullptr) noexcept {
    const int m = kM > 0 ? kM : red.m;
    const double low = kWidened ? widen * red.tol_low : 0.0;
    constexpr bool kFixed = kM > 0;  // the loops below unrolled in full (for_each_index)
    double side[kMaxCables][2], size[kMaxCables];  // side[j][1] the upper side, side[j][0] the lower
    for_each_index<kFixed>(0, m, [&](int j) {
        side[j][0] = red.lo[j] - low;
        side[j][1] = kWidened ? red.hi[j] + widen * red.tol_hi[j] : red.hi[j];
        size[j] = std::fabs(red.a[j]) + std::fabs(red.b[j]);
    });
    constexpr int kPairs = (kM > 0 ? kM : kMaxCables) * ((kM > 0 ? kM : kMaxCables) - 1) / 2;
    double bound[kPairs], bound_opposite[kOpposite ? kPairs : 1];
    int first_of[kPairs], second_of[kPairs];
    int count = 0;
    for_each_index<kFixed>(0, m, [&](int i) {
        const double ai = red.a[i], bi = red.b[i], parallel_i = kParallelTolerance * size[i];
        for_each_index<kFixed>(i + 1, m, [&](int j) {
            const double aj = red.a[j], bj = red.b[j];
            const double D = ai * bj - bi * aj;
            const bool crossing = std::fabs(D) > parallel_i * size[j];  // false for NaN
            const double inv_D = 1.0 / (crossing ? D : 1.0);
            const double alpha = (dy * aj - dx * bj) * inv_D;
            const double beta = (dx * bi - dy * ai) * inv_D;
            const double si = side[i][alpha >= 0.0], sj = side[j][beta >= 0.0];  // an index, not a jump
            bound[count] = crossing ? -(alpha * si + beta * sj) : -INFINITY;
            if (kOpposite) {
                const double oi = side[i][-alpha >= 0.0], oj = side[j][-beta >= 0.0];
                bound_opposite[count] = crossing ? -(-alpha * oi + -beta * oj) : -INFINITY;
            }
            first_of[count] = i;
            second_of[count] = j;
            ++count;
        });
    });
    // The first pair attaining the largest bound (NaN bounds are never chosen): one jump that the
    // data decide; then the winner's lines, with the arithmetic that gave its bound.
    auto extreme = [&](const double* bounds, double ex, double ey) {
        double best = -INFINITY;
        for_each_index<kFixed>(0, count, [&](int k) { best = max_of(bounds[k], best); });
        if (!(best > -INFINITY)) return Extreme();
        int winner = 0;
        while (bounds[winner] != best) ++winner;
        const int i = first_of[winner], j = second_of[winner];
        Extreme e = pair_of_lines(red, i, j, side[i], side[j], ex, ey);
        e.value = best;
        return e;
    };
    if (kOpposite) *opposite = extreme(bound_opposite, -dx, -dy);
    return extreme(bound, dx, dy);
}

template <bool kWidened, bool kOpposite = false>
inline Extreme project_strips(const Reduced& red, double dx, double dy, double widen,
                              Extreme* opposite = nullptr) noexcept {
    switch (red.m) {  // the common robots' sizes, with loops the compiler can unroll
        case 8: return project_strips_sized<kWidened, kOpposite, 8>(red, dx, dy, widen, opposite);
        case 5: return project_strips_sized<kWidened, kOpposite, 5>(red, dx, dy, widen, opposite);
        case 4: return project_strips_sized<kWidened, kOpposite, 4>(red, dx, dy, widen, opposite);
        default: return project_strips_sized<kWidened, kOpposite, 0>(red, dx, dy, widen, opposite);
    }
}

}  // namespace detail

// Fourier–Motzkin projection along d: see the header comment.
inline Extreme project(const Reduced& red, double dx, double dy) noexcept {
    return detail::project_strips<false>(red, dx, dy, 0.0);
}

// The same, of the polygon whose strip sides are moved out by widen·τ.
inline Extreme project(const Reduced& red, double dx, double dy, double widen) noexcept {
    return detail::project_strips<true>(red, dx, dy, widen);
}

// The widened projections along +e_y and −e_y (the y-range of §4.1), from one pass over the pairs:
// the same as project(red, 0, 1, widen) and project(red, 0, −1, widen).
inline void project_y_range(const Reduced& red, double widen, Extreme& bottom, Extreme& top) noexcept {
    bottom = detail::project_strips<true, true>(red, 0.0, 1.0, widen, &top);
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
    // INFEASIBLE from decide()'s y-range: the widened projections whose lines certificate()
    // combines, so that it need not project again (has_range false: not known).
    bool has_range = false;
    Extreme bottom, top;
    // optimum(): the vertex has a strip other than its two within τ (and rounding) of it, so that
    // which cables the answer holds on their limits, and which it computes, is a choice between
    // bases; the rounding of a computed one can cost the objective more than the LP's (solve.hpp).
    bool degenerate = false;

    PlanePoint() = default;
    // A verdict and its point, the projections not known (a constructor rather than an aggregate's
    // braces, which -Wextra would flag in every program that includes taut with -I).
    PlanePoint(Status verdict, double px, double py) noexcept : status(verdict), x(px), y(py) {}
};

// Exact fallback: every vertex of the polygon is the intersection of two lines of different strips.
// Enumerates them all (O(m³)) and returns the optimum of λ·p (centre of the optimal set on ties),
// or, with theorem1 set, the centre of the bounding box; INFEASIBLE when there is no vertex.
// With widen > 0 the strips are widened by widen·τ (and points within that of a strip accepted).
inline PlanePoint enumerate_vertices(const Reduced& red, bool theorem1, double widen = 0.0) noexcept {
    const int m = red.m;
    const double l0 = red.lambda[0], l1 = red.lambda[1];
    constexpr int kMaxVertices = 2 * kMaxCables * (kMaxCables - 1);  // 4 per pair of strips
    double vx[kMaxVertices], vy[kMaxVertices], vobj[kMaxVertices];
    // A vertex of the widened strips violates the true ones by widen·τ: accept that, and rounding.
    const double accept = widen > 0.0 ? widen * (1.0 + 1e-4) : 1.0;
    auto inside = [&](double x, double y) {
        return std::isfinite(x) && std::isfinite(y) && red.excess(x, y, accept) <= 0.0;
    };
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
                const double si = (side & 1) ? red.hi[i] + widen * red.tol_hi[i] : red.lo[i] - widen * red.tol_low;
                const double sj = (side & 2) ? red.hi[j] + widen * red.tol_hi[j] : red.lo[j] - widen * red.tol_low;
                const double x = (si * bj - bi * sj) / D;
                const double y = (ai * sj - si * aj) / D;
                if (!inside(x, y)) continue;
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
        if (!inside(out.x, out.y)) {
            // The centre lies on the boundary when the polygon meets its box only at corners (a
            // right triangle with its legs on two sides), and rounding can put it outside: the mean
            // of the vertices, a convex combination of them, is inside.
            double sx = 0.0, sy = 0.0;
            for (int k = 0; k < count; ++k) {
                sx += vx[k];
                sy += vy[k];
            }
            out.x = sx / count;
            out.y = sy / count;
        }
    } else {
        // The optimal set is a vertex or an edge; along the edge (direction ⟂ λ) take its midpoint.
        const double tie = lambda_size * red.tolerance.base();
        int lo_k = -1, hi_k = -1;
        double t_lo = INFINITY, t_hi = -INFINITY;
        for (int k = 0; k < count; ++k) {
            if (vobj[k] > best + tie) continue;
            const double t = -l1 * vx[k] + l0 * vy[k];
            if (t < t_lo) { t_lo = t; lo_k = k; }
            if (t > t_hi) { t_hi = t; hi_k = k; }
        }
        if (lo_k < 0 || hi_k < 0) {  // no vertex compared (NaN objectives or t): nothing is claimed
            out.status = Status::NUMERICAL_ERROR;
            out.x = out.y = NAN;
            return out;
        }
        out.x = 0.5 * (vx[lo_k] + vx[hi_k]);
        out.y = 0.5 * (vy[lo_k] + vy[hi_k]);
    }
    out.status = inside(out.x, out.y) ? Status::OPTIMAL : Status::NUMERICAL_ERROR;
    return out;
}

// The slow path every method on the plane shares, so that all of them decide feasibility alike:
// a problem is feasible when some point violates no strip side by more than its τ (and the
// rounding of its terms, Reduced::excess), i.e. when the polygon with its strips so widened is
// non-empty.
inline PlanePoint decide(const Reduced& red, bool theorem1) noexcept {
    // The y-range of §4.1 of the widened polygon: y_min > y_max is a Fourier–Motzkin certificate.
    // Empty by no more than the rounding of its ends (far out, where that exceeds τ), the vertices
    // decide, with the rounding that Reduced::contains allows.
    PlanePoint empty(Status::INFEASIBLE, NAN, NAN);
    empty.has_range = true;
    project_y_range(red, 1.0, empty.bottom, empty.top);
    const double y_min = empty.bottom.value, y_max = -empty.top.value;
    const double ends = std::fabs(y_min) + std::fabs(y_max);
    const double rounding = std::isfinite(ends) ? Reduced::kTermRounding * ends : 0.0;
    if (y_min > y_max + 1e-3 * red.tolerance.base() + rounding) return empty;
    const PlanePoint exact = enumerate_vertices(red, theorem1);
    if (exact.status != Status::INFEASIBLE) return exact;
    // Empty, or non-empty only within the tolerance: a point of the widened polygon, if any.
    return enumerate_vertices(red, theorem1, 1.0);
}

// The y (n values) with A_Bᵀ·y = μ_B on the plane's basic cables B, μ given per cable (m values):
// from the factors of reduce()'s elimination when it kept them, else by a factorisation of A_B.
// False when A_B is singular.
inline bool basic_multipliers(const Reduced& red, const Problem& p, const double* mu, double* y) noexcept {
    if (red.factors.valid) {
        red.factors.solve_transposed(mu, y);
        return true;
    }
    int basic[kMaxDof];
    double v[kMaxDof];
    int n = 0;
    for (int j = 0; j < red.m; ++j)
        if (j != red.free_cables[0] && j != red.free_cables[1]) { basic[n] = j; v[n] = mu[j]; ++n; }
    return solve_transposed(p.A, basic, v, y);
}

// The Farkas certificate of an empty plane (header comment), into y (n values): from the pairs of
// lines at the widened y_min and y_max. False when the projection has no such pairs or the basic
// columns are singular; certify_infeasible() then says whether y proves anything.
// bottom and top: the widened projections along +e_y and −e_y.
inline bool certificate(const Reduced& red, const Problem& p, const Extreme& bottom, const Extreme& top,
                        double* y) noexcept {
    if (bottom.strip[0] < 0 || top.strip[0] < 0) return false;
    double mu[kMaxCables];
    for (int j = 0; j < red.m; ++j) mu[j] = 0.0;
    for (const Extreme* e : {&bottom, &top})
        for (int k = 0; k < 2; ++k) mu[e->strip[k]] += e->upper[k] ? e->weight[k] : -e->weight[k];
    return basic_multipliers(red, p, mu, y);
}

// The same, for a verdict pt on the plane (its projections when decide() kept them).
inline bool certificate(const Reduced& red, const Problem& p, const PlanePoint& pt, double* y) noexcept {
    if (pt.has_range) return certificate(red, p, pt.bottom, pt.top, y);
    Extreme bottom, top;
    project_y_range(red, 1.0, bottom, top);
    return certificate(red, p, bottom, top, y);
}

// λ below this (relative to the cost's size) is zero: every feasible point is optimal.
inline bool objective_is_flat(const Reduced& red, const Problem& p) noexcept {
    double c_size = 0.0;
    for (int j = 0; j < red.m; ++j) c_size += std::fabs(p.cost[j]) * (1.0 + std::fabs(red.a[j]) + std::fabs(red.b[j]));
    return std::fabs(red.lambda[0]) + std::fabs(red.lambda[1]) <= kFlatObjectiveTolerance * c_size;
}

// The paper's Theorem 1 point: the centre of the bounding box found by the projection.
inline PlanePoint theorem1_point(const Reduced& red) noexcept {
    const Projection pr = project_axes(red);
    const double x = 0.5 * (pr.x_min.value + pr.x_max.value);
    const double y = 0.5 * (pr.y_min.value + pr.y_max.value);
    if (red.contains(x, y)) return {Status::FEASIBLE, x, y};
    // Empty, or a box edge came from nearly parallel lines: decide exactly.
    PlanePoint v = decide(red, true);
    if (v.status == Status::OPTIMAL) v.status = Status::FEASIBLE;
    return v;
}

namespace detail {

// The bound and vertex of the pair of lines (strips i, j, sides upper) along d, with exactly the
// arithmetic of project_strips_sized's winner; strip[0] = −1 when the pair does not apply: an index
// out of range, (nearly) parallel lines, or dual weights whose signs pick other sides (then its
// bound is not a valid one).
inline Extreme pair_extreme(const Reduced& red, const int strip[2], const bool upper[2], double dx, double dy) noexcept {
    Extreme e;
    const bool ordered = strip[0] < strip[1];  // the projection's pairs have i < j
    const int i = ordered ? strip[0] : strip[1], j = ordered ? strip[1] : strip[0];
    const bool upper_i = ordered ? upper[0] : upper[1], upper_j = ordered ? upper[1] : upper[0];
    if (i < 0 || j >= red.m || i == j) return e;
    const double ai = red.a[i], bi = red.b[i], aj = red.a[j], bj = red.b[j];
    const double D = ai * bj - bi * aj;
    const double size_i = std::fabs(ai) + std::fabs(bi), size_j = std::fabs(aj) + std::fabs(bj);
    if (!(std::fabs(D) > kParallelTolerance * size_i * size_j)) return e;
    const double side_i[2] = {red.lo[i], red.hi[i]}, side_j[2] = {red.lo[j], red.hi[j]};
    const Extreme pair = pair_of_lines(red, i, j, side_i, side_j, dx, dy);
    if (pair.upper[0] != upper_i || pair.upper[1] != upper_j) return e;
    return pair;
}

// Reduced::contains(e.x, e.y), and whether a strip other than e's two has a side within its τ (and
// the rounding of its terms) of that vertex (it is degenerate), in one pass over the strips.
template <int kM>
inline bool vertex_inside_sized(const Reduced& red, const Extreme& e, bool& degenerate) noexcept {
    const int m = kM > 0 ? kM : red.m;
    const double x = e.x, y = e.y;
    double worst = -INFINITY;    // Reduced::excess(x, y), to rounding (its terms in another order)
    double nearest = -INFINITY;  // ≥ 0: a strip not e's is within its τ and rounding of a side
    for (int k = 0; k < m; ++k) {
        const double ax = red.a[k] * x, by = red.b[k] * y, v = ax + by;
        const double r = Reduced::kTermRounding * (std::fabs(ax) + std::fabs(by));
        const double below = red.lo[k] - v, above = v - red.hi[k];  // > 0: beyond that side
        worst = max_of(worst, max_of(below - red.tol_low, above - red.tol_hi[k]) - r);
        // Inside, it is within τ + r of a side when below or above is at least −(τ + r).
        const double near = max_of(below + red.tol_low, above + red.tol_hi[k]) + r;
        const bool other = (k != e.strip[0]) & (k != e.strip[1]);
        nearest = max_of(nearest, other ? near : -INFINITY);
    }
    degenerate = nearest >= 0.0;
    return std::isfinite(x) && std::isfinite(y) && worst <= 0.0;
}

// Reduced::contains(e.x, e.y); degenerate: some strip other than e's two has a side within its τ
// (and the rounding of its terms) of that vertex.
inline bool vertex_inside(const Reduced& red, const Extreme& e, bool& degenerate) noexcept {
    switch (red.m) {
        case 8: return vertex_inside_sized<8>(red, e, degenerate);
        case 5: return vertex_inside_sized<5>(red, e, degenerate);
        case 4: return vertex_inside_sized<4>(red, e, degenerate);
        default: return vertex_inside_sized<0>(red, e, degenerate);
    }
}

// Inside, and not degenerate.
inline bool simple_vertex_inside(const Reduced& red, const Extreme& e) noexcept {
    bool degenerate = false;
    return vertex_inside(red, e, degenerate) && !degenerate;
}

inline void record_vertex(const Extreme& e, PlaneWarmStart* next) noexcept {
    if (!next) return;
    next->strip[0] = e.strip[0]; next->strip[1] = e.strip[1];
    next->upper[0] = e.upper[0]; next->upper[1] = e.upper[1];
}

}  // namespace detail

namespace detail {

// The columns of basis_vertex()'s factorisation, each padded to an even number of rows: column c of
// [A_B | r] is C[c], so that the update of a column runs over pairs of rows (two-lane vector code).
constexpr int kBasisRows = (kMaxDof + 1) & ~1;
using BasisColumns = double[kMaxDof + 1][kBasisRows];

// basis_vertex()'s factorisation: [A_B | r] (r, in C[n], the caller's) with A's rows taken in
// `order`, P·A_B = L·U by partial pivoting into C, column by column (the multipliers below the diagonal,
// U on and above it, the eliminated right-hand side in column n), order permuted as the rows are,
// and inv_pivot[k] = 1 / U(k, k), so that the triangular solves multiply (a division's latency on
// each step of their chains costs more than the rounding of the reciprocal).
// Along a trajectory the order handed in is the previous pose's, so a swap is rare; it is made with
// constant indices only (each candidate row tested), so that no index into C depends on the data.
// A column's update runs from an even row on: a row at or above the pivot has multiplier zero and
// keeps its entry exactly (A is finite). False when a pivot is below rank_tolerance·max|A| (max over
// A_B, a_i and a_j); smallest_pivot receives the smallest, relative to that.
template <int N>
inline bool factor_basis(const Problem& p, const int* basic, const double* a_i, const double* a_j,
                         double rank_tolerance, int* order, BasisColumns& C, double* inv_pivot,
                         double& smallest_pivot) noexcept {
    const int n = N > 0 ? N : p.n_dof(), rows = (n + 1) & ~1;
    constexpr bool kFixed = N > 0;  // every loop below unrolled in full (for_each_index)
    const double* a = p.A.data();   // column-major, leading dimension n
    for_each_index<kFixed>(0, n, [&](int c) {
        const double* column = a + basic[c] * n;
        for_each_index<kFixed>(0, n, [&](int r) { C[c][r] = column[order[r]]; });
    });
    // max|A| over the basic columns and the two held on their limits, i.e. all n + 2 (for a fixed
    // size in Eigen's two-lane packets, over A's storage; A is finite, so the order is no matter).
    double a_max = 0.0;
    if constexpr (kFixed) {
        a_max = Eigen::Map<const Eigen::Matrix<double, N, N + 2>>(a).cwiseAbs().maxCoeff();
    } else {
        for (int c = 0; c < n; ++c)
            for (int r = 0; r < n; ++r) a_max = max_of(a_max, std::fabs(C[c][r]));
        for (int i = 0; i < n; ++i) a_max = max_of(a_max, max_of(std::fabs(a_i[i]), std::fabs(a_j[i])));
    }
    for_each_index<kFixed>(n, rows, [&](int r) {
        for_each_index<kFixed>(0, n + 1, [&](int c) { C[c][r] = 0.0; });
    });
    if (!(a_max > 0.0)) return false;
    const double threshold = rank_tolerance * a_max;
    double smallest = INFINITY;
    const bool pivoted = for_each_index<kFixed>(0, n, [&](int k) {
        int best_row = k;
        double best = std::fabs(C[k][k]);
        // The row to swap in, if any, is the first of the largest entries below that beats the
        // diagonal; mostly none does (the order is the last pose's), which one max tells.
        double below = 0.0;
        for_each_index<kFixed>(k + 1, n, [&](int r) { below = max_of(std::fabs(C[k][r]), below); });  // NaN skipped
        if (below > best) {
            for_each_index<kFixed>(k + 1, n, [&](int r) {
                const double v = std::fabs(C[k][r]);
                if (v > best) { best = v; best_row = r; }
            });
        }
        if (!(best > threshold)) return false;
        smallest = min_of(smallest, best);
        if (best_row != k) {
            for_each_index<kFixed>(k + 1, n, [&](int r) {
                if (r != best_row) return;
                for_each_index<kFixed>(0, n + 1, [&](int c) { std::swap(C[c][k], C[c][r]); });
                std::swap(order[k], order[r]);
            });
        }
        const double inv = inv_pivot[k] = 1.0 / C[k][k];
        const int first = (k + 1) & ~1;  // the updates start at an even row
        double f[kBasisRows];
        for_each_index<kFixed>(first, rows, [&](int r) { f[r] = r > k && r < n ? C[k][r] * inv : 0.0; });
        for_each_index<kFixed>(k + 1, n, [&](int r) { C[k][r] = f[r]; });
        for_each_index<kFixed>(k + 1, n + 1, [&](int c) {
            const double pivot_entry = C[c][k];
            for_each_index<kFixed>(first, rows, [&](int r) { C[c][r] -= f[r] * pivot_entry; });
        });
        return true;
    });
    if (!pivoted) return false;
    smallest_pivot = smallest / a_max;
    return true;
}

// basis_vertex() with the sizes known at compile time where N, M > 0 (0: p's).
template <int N, int M>
inline bool basis_vertex_sized(const Problem& p, const PlaneWarmStart& hint, const Settings& settings, double* T,
                               double& smallest_pivot, Tolerance& tolerance, int* row_order,
                               WarmFactors* factors) noexcept {
    const int n = N > 0 ? N : p.n_dof(), m = M > 0 ? M : p.n_cables();
    constexpr bool kFixed = N > 0 && M > 0;  // every loop below unrolled in full (for_each_index)
    const int fi = hint.strip[0], fj = hint.strip[1];
    if (m != n + 2 || fi < 0 || fj < 0 || fi >= m || fj >= m || fi == fj) return false;
    int basic[kMaxCables];  // the n basic cables in increasing order: k, passed each held one
    const int lo = fi < fj ? fi : fj, hi = fi < fj ? fj : fi;
    for_each_index<kFixed>(0, n, [&](int k) { basic[k] = k + (k >= lo) + (k + 1 >= hi); });
    const double* a = p.A.data();  // column-major, leading dimension n
    const double *a_i = a + fi * n, *a_j = a + fj * n;
    const double T_i = hint.upper[0] ? p.t_max[fi] : p.t_min[fi], T_j = hint.upper[1] ? p.t_max[fj] : p.t_min[fj];
    // A's rows in the hint's order (when it is a permutation), else in their own.
    int order[kMaxDof];
    unsigned seen = 0;  // bit i: row i of A is in the hint's order
    for_each_index<kFixed>(0, n, [&](int r) {
        const unsigned from = static_cast<unsigned>(hint.row_order[r]);  // a negative one wraps beyond n
        seen |= from < static_cast<unsigned>(n) ? 1u << from : 0u;
    });
    const bool permutation = seen == (1u << n) - 1u;  // n rows, each once
    for_each_index<kFixed>(0, n, [&](int r) { order[r] = permutation ? hint.row_order[r] : r; });
    alignas(16) BasisColumns C;
    double inv_pivot[kMaxDof];
    WarmFactors::Vertex* kept = factors ? &factors->vertex : nullptr;
    bool held = kept && factors->matrix_unchanged && kept->valid && kept->strip[0] == fi && kept->strip[1] == fj &&
                kept->rank_tolerance == settings.rank_tolerance;
    for_each_index<kFixed>(0, n, [&](int r) { held = held && kept->order[r] == order[r]; });
    for_each_index<kFixed>(0, n, [&](int r) {  // r = w − a_i T_i − a_j T_j, in the rows' order
        const int i = order[r];
        C[n][r] = p.w[i] - a_i[i] * T_i - a_j[i] * T_j;
    });
    if (held) {
        // The same A, basis and row order: the kept factors, and the right-hand side eliminated with
        // the arithmetic of factor_basis() (the same bits).
        for_each_index<kFixed>(0, n, [&](int c) {
            for_each_index<kFixed>(0, n, [&](int r) { C[c][r] = kept->lu[c][r]; });
            inv_pivot[c] = kept->inv_pivot[c];
        });
        for_each_index<kFixed>(0, n, [&](int k) {
            for_each_index<kFixed>(k + 1, n, [&](int r) { C[n][r] -= C[k][r] * C[n][k]; });
        });
        smallest_pivot = kept->smallest_pivot;
    } else {
        if (kept) kept->valid = false;
        if (!factor_basis<N>(p, basic, a_i, a_j, settings.rank_tolerance, order, C, inv_pivot, smallest_pivot))
            return false;
        if (kept && factors->matrix_unchanged) {  // met twice: its factors are worth keeping
            kept->valid = true;
            kept->strip[0] = fi;
            kept->strip[1] = fj;
            kept->rank_tolerance = settings.rank_tolerance;
            kept->smallest_pivot = smallest_pivot;
            for_each_index<kFixed>(0, n, [&](int c) {
                kept->order[c] = order[c];
                kept->inv_pivot[c] = inv_pivot[c];
                for_each_index<kFixed>(0, n, [&](int r) { kept->lu[c][r] = C[c][r]; });
            });
        }
    }
    if (!(smallest_pivot >= kPreferredPivotRatio * hint.reference_pivot)) return false;
    // T_B = U⁻¹ (L⁻¹ P r), and y = A_B⁻ᵀ c_B: Uᵀ z = c_B, Lᵀ u = z, y = Pᵀ u (U(r, l) = C[l][r]).
    // Each sum takes its terms oldest first, so that only the newest one waits on the previous step.
    double t_basic[kMaxDof], u[kMaxDof], y[kMaxDof];
    for_each_index<kFixed>(0, n, [&](int from_bottom) {
        const int r = n - 1 - from_bottom;
        double v = C[n][r];
        for_each_index<kFixed>(0, from_bottom, [&](int q) { v -= C[n - 1 - q][r] * t_basic[n - 1 - q]; });
        t_basic[r] = v * inv_pivot[r];
    });
    for_each_index<kFixed>(0, n, [&](int k) {
        double v = p.cost[basic[k]];
        for_each_index<kFixed>(0, k, [&](int l) { v -= C[k][l] * u[l]; });
        u[k] = v * inv_pivot[k];
    });
    for_each_index<kFixed>(0, n, [&](int from_bottom) {
        const int r = n - 1 - from_bottom;
        double v = u[r];
        for_each_index<kFixed>(0, from_bottom, [&](int q) { v -= C[r][n - 1 - q] * u[n - 1 - q]; });
        u[r] = v;
    });
    for_each_index<kFixed>(0, n, [&](int r) { y[order[r]] = u[r]; });  // row order[r] of A is row r of P·A_B
    // The two reduced costs d = c − aᵀy: each must keep its cable on its side (t_max: d < 0, t_min:
    // d > 0) and be far from zero, relative to its terms and to the other (not a tie).
    double d_i = p.cost[fi], d_j = p.cost[fj], size_i = std::fabs(d_i), size_j = std::fabs(d_j);
    if constexpr (kFixed) {  // the terms in Eigen's two-lane packets, summed pairwise
        using Column = Eigen::Matrix<double, N, 1>;
        const Column y_column = Eigen::Map<const Column>(y);
        const Column terms_i = Eigen::Map<const Column>(a_i).cwiseProduct(y_column);
        const Column terms_j = Eigen::Map<const Column>(a_j).cwiseProduct(y_column);
        d_i -= terms_i.sum();
        d_j -= terms_j.sum();
        size_i += terms_i.cwiseAbs().sum();
        size_j += terms_j.cwiseAbs().sum();
    } else {
        for (int r = 0; r < n; ++r) {
            d_i -= a_i[r] * y[r];
            d_j -= a_j[r] * y[r];
            size_i += std::fabs(a_i[r] * y[r]);
            size_j += std::fabs(a_j[r] * y[r]);
        }
    }
    const bool sides = (hint.upper[0] ? d_i < 0.0 : d_i > 0.0) && (hint.upper[1] ? d_j < 0.0 : d_j > 0.0);
    const double least = min_of(std::fabs(d_i), std::fabs(d_j)), most = max_of(std::fabs(d_i), std::fabs(d_j));
    if (!(sides && std::fabs(d_i) > kZeroReducedCost * size_i && std::fabs(d_j) > kZeroReducedCost * size_j &&
          least > kTieTolerance * most))
        return false;
    // Every basic cable more than its τ inside its limits: the vertex is not degenerate.
    double scale = 1.0;
    if constexpr (kFixed) {  // in Eigen's two-lane packets (the same maximum)
        scale = max_of(scale, max_of(Eigen::Map<const Eigen::Array<double, M, 1>>(p.t_min.data()).abs().maxCoeff(),
                                     Eigen::Map<const Eigen::Array<double, N, 1>>(t_basic).abs().maxCoeff()));
    } else {
        for (int j = 0; j < m; ++j) scale = max_of(scale, std::fabs(p.t_min[j]));
        for (int k = 0; k < n; ++k) scale = max_of(scale, std::fabs(t_basic[k]));
    }
    tolerance = {settings.feasibility_tolerance, scale};
    const double tol_low = tolerance.base();
    const bool inside = for_each_index<kFixed>(0, n, [&](int k) {
        const int j = basic[k];
        return t_basic[k] > p.t_min[j] + tol_low && t_basic[k] < p.t_max[j] - tolerance.at(p.t_max[j]);
    });
    if (!inside) return false;
    for_each_index<kFixed>(0, n, [&](int k) { T[basic[k]] = t_basic[k]; });
    T[fi] = T_i;
    T[fj] = T_j;
    for_each_index<kFixed>(0, n, [&](int r) { row_order[r] = order[r]; });
    return true;
}

}  // namespace detail

// The warm start of the vertex as an LP basis (header comment, "Warm start of the vertex"): the
// hint's two lines held on their limits, the other n cables basic. One factorisation of A_B gives
// T_B = A_B⁻¹(w − a_i T_i − a_j T_j) and the multipliers y = A_B⁻ᵀ c_B; the vertex is the optimum,
// by the simplex's test, when T_B lies more than τ inside its limits (primal feasible and not
// degenerate) and both reduced costs c − aᵀy keep their cables on their sides, clearly non-zero
// (dual feasible, unique). False, with T unspecified, when any of that fails, A_B is singular or
// its smallest pivot is below kPreferredPivotRatio times hint.reference_pivot (the rule of the warm
// elimination); else T (m values), A_B's smallest pivot relative to max|A|, and the tolerance τ
// (at the scale of 1 N, the lower limits and T_B).
inline bool basis_vertex(const Problem& p, const PlaneWarmStart& hint, const Settings& settings, double* T,
                         double& smallest_pivot, Tolerance& tolerance, int* row_order,
                         WarmFactors* factors = nullptr) noexcept {
    return with_common_sizes(p.n_dof(), p.n_cables(), [&](auto N, auto M) {
        return detail::basis_vertex_sized<N, M>(p, hint, settings, T, smallest_pivot, tolerance, row_order, factors);
    });
}

// The LP optimum on the plane. hint (optional): the previous optimal vertex's pair of lines, tried
// first (header comment, "Warm start of the vertex"); next (optional) receives the pair of this
// answer's vertex, or none (−1) when the answer is not a vertex found by the projection.
inline PlanePoint optimum(const Reduced& red, const Problem& p, const PlaneWarmStart* hint = nullptr,
                          PlaneWarmStart* next = nullptr) noexcept {
    if (next) next->strip[0] = next->strip[1] = -1;
    if (objective_is_flat(red, p)) {  // every feasible point is optimal: the Theorem 1 point
        PlanePoint v = theorem1_point(red);
        if (v.status == Status::FEASIBLE) v.status = Status::OPTIMAL;
        return v;
    }
    if (hint && hint->has_vertex()) {
        const Extreme w = detail::pair_extreme(red, hint->strip, hint->upper, red.lambda[0], red.lambda[1]);
        if (w.strip[0] >= 0 && !w.tie() && detail::simple_vertex_inside(red, w)) {
            detail::record_vertex(w, next);
            return {Status::OPTIMAL, w.x, w.y};
        }
    }
    const Extreme e = project(red, red.lambda[0], red.lambda[1]);
    bool degenerate = false;
    if (e.strip[0] >= 0 && !e.tie() && detail::vertex_inside(red, e, degenerate)) {
        detail::record_vertex(e, next);
        PlanePoint v(Status::OPTIMAL, e.x, e.y);
        v.degenerate = degenerate;
        return v;
    }
    return decide(red, false);
}

}  // namespace ouyang_shang
}  // namespace taut
