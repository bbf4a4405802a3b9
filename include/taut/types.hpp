// taut — cable tensions for cable-driven parallel robots.
//
// The problem, written once (every header uses these names):
//
//     minimise    cᵀ T
//     subject to  A · T = w,        t_min ≤ T ≤ t_max   (element-wise)
//
//   A      (n × m)  structure matrix; column i is [u_i ; r_i × u_i] (spatial, n = 6),
//                   [u_i ; (r_i × u_i)_z] (planar with rotation, n = 3) or [u_i] (point mass,
//                   n = 2 or 3); u_i is the unit vector from the platform attachment to the
//                   frame anchor of cable i (see kinematics.hpp).
//   w      (n)      the wrench the cables must supply: w = −(F ; M), F and M the external force
//                   and moment on the platform (gravity included).
//   T      (m)      cable tensions [N]; t_min, t_max (m) their limits, 0 ≤ t_min ≤ t_max (a cable
//                   can only pull); c (m) the cost vector.
//   n ≤ kMaxDof, m ≤ kMaxCables; r = m − n is the redundancy.
//
// Every size is bounded at compile time, so nothing on the solve path touches the heap.
//
// Objectives other than cᵀT (the method picks one; see Method):
//   min-norm    minimise ½ Σ_j d_j² (T_j − T_ref,j)²   d = Problem::weights (default all ones),
//               T_ref = Problem::t_ref (default zero); a strictly convex QP, so the optimum is unique.
//               Only the weights' ratios matter (qp::objective_of divides them by the largest).
//   max-margin  maximise s  subject to  A·T = w,  t_min + s ≤ T ≤ t_max − s   (Borgstrom et al.
//               2009, "optimally safe"); s* is the largest margin any balancing tensions have.
//               Ties (several T with margin s*): the one closest to the mid-range (t_min + t_max)/2
//               in the 2-norm, which is unique.
//   centroid    not an optimum: the area centroid of the feasible polygon (r = 2), see polygon.hpp.
// The margin of tensions T is  min_j min(T_j − t_min_j, t_max_j − T_j)  (Result::margin).
//
// Two separate axes report what happened (as in OSQP / HiGHS):
//   * Status — the outcome of a solve that ran: success (≥ 0) or not (< 0, grouped by hundreds).
//     Values are append-only: a number, once published, keeps its meaning.
//   * invalid input never reaches a solver from Python (it raises); in C++ it gives
//     Status::INVALID_INPUT, and check_problem() tells which argument is wrong.
//
// The numerical model, shared by every method (Settings holds its constants):
//   * Within a limit. Tension T_j counts as on its limit L when |T_j − L| ≤ τ(L), with
//         τ(L) = feasibility_tolerance · max(S, |L|),
//     S the tension scale of the computation (≥ 1 N: the size of the basic solution B⁻¹w and of
//     the lower limits, see Tolerance). The tolerance is relative to the limit it is compared with
//     and to the numbers the tension is computed from, never to another cable's limit: a cable
//     given 1e12 N for "no limit" does not loosen the others. On the plane of the r = 2 methods
//     (ouyang_shang.hpp) a tension g_j + a_j x + b_j y also counts the rounding of its terms,
//     4ε·(|a_j x| + |b_j y|): far out on a polygon of 6e9 N limits that is ~1e-7 N, where τ of a
//     lower limit of a few newtons is 1e-9 N.
//   * Exact tensions. The final check (solve.hpp) sets entries within τ onto their limit; if the
//     residual then exceeds the residual check, the exactness step re-solves A·T = w on the cables
//     strictly inside their limits (a correction of the order of the rounding), so snapping never
//     leaves A·T ≠ w. Success means: every T_j within [t_min_j, t_max_j] exactly and
//         ‖A·T − w‖∞ ≤ residual_tolerance · max(1 + ‖w‖∞, max_i Σ_j |A_ij T_j|).
//   * Infeasible means certified. INFEASIBLE is reported only with a Farkas certificate y ∈ Rⁿ,
//     checked on A, w and the limits themselves (certify_infeasible): every T with A·T = w has
//     (Aᵀy)ᵀT = yᵀw, and yᵀw lies outside the range of (Aᵀy)ᵀT over the box by more than a bound on
//     the rounding of those sums. The methods find y from their own work (the plane's
//     Fourier–Motzkin pair, the simplex's phase 1, the margin LP's multipliers), sharpened where
//     rounding of Aᵀy on a cable with a huge limit hides the proof (sharpen_certificate,
//     tableau.hpp); when a method's verdict has no certificate that checks, the simplex's phase 1
//     is run to find one.
//     A neighbouring problem's certificate (Problem::certificate_hint: along a trajectory or a
//     workspace grid, the previous pose's) is tried before any method runs: one pass over A. It is
//     taken only when it proves infeasibility by far more than the tolerance, so that every method
//     would have said INFEASIBLE too (solve.hpp, kCertificateHintMargin); otherwise the method runs.
//   * Undecided is a status. When neither tensions nor a certificate check out (rounding of the
//     order of cond(A)·ε hides which it is), the status is ILL_CONDITIONED, never a guess.
#pragma once

#include <Eigen/Core>

#include <cmath>
#include <type_traits>

namespace taut {

constexpr int kMaxDof = 6;
constexpr int kMaxCables = 16;

using StructureMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::ColMajor, kMaxDof, kMaxCables>;
using Wrench = Eigen::Matrix<double, Eigen::Dynamic, 1, Eigen::ColMajor, kMaxDof, 1>;
using Tensions = Eigen::Matrix<double, Eigen::Dynamic, 1, Eigen::ColMajor, kMaxCables, 1>;

enum class Status : int {
    // success
    OPTIMAL = 0,             // the exact optimum of the method's objective
    FEASIBLE = 1,            // tensions within limits that balance w; the method does not optimise
    RELAXED = 2,             // the pose is infeasible; tensions within limits that balance w as nearly as
                             // possible (solver.hpp, on_infeasible = RELAX); Result::wrench_error = A·T − w
    HELD = 3,                // the solve failed; the last valid tensions (onto the current limits where
                             // those changed since), not balancing this w (solver.hpp, on_infeasible =
                             // HOLD); wrench_error = A·T − w
    // not run
    NOT_RUN = -1,
    // the problem has no solution
    INFEASIBLE = -100,       // no tensions within the limits balance w
    RANK_DEFICIENT = -101,   // rank(A) < n: the cables cannot produce every wrench at this pose
    // the method could not answer
    NUMERICAL_ERROR = -200,  // the answer failed its own check (A·T = w, limits); nothing is claimed
    METHOD_FAILED = -201,    // a heuristic method found no answer; the problem may still be feasible
    ITERATION_LIMIT = -202,  // an iterative method stopped at its iteration cap
    ILL_CONDITIONED = -203,  // neither tensions nor an infeasibility certificate check out: the pose is too
                             // ill conditioned to decide in double precision; nothing is claimed
    // the input is malformed (C++ only; Python raises instead)
    INVALID_INPUT = -300,
};

inline const char* status_message(Status s) noexcept {
    switch (s) {
        case Status::OPTIMAL: return "optimal: exact optimum of the objective";
        case Status::FEASIBLE: return "feasible: tensions within limits that balance the wrench (not optimised)";
        case Status::RELAXED: return "relaxed: the wrench cannot be balanced; tensions within the limits that come closest (see wrench_error)";
        case Status::HELD: return "held: the solve failed; the last valid tensions, which do not balance this wrench (see wrench_error)";
        case Status::NOT_RUN: return "not run";
        case Status::INFEASIBLE: return "infeasible: no tensions within the limits balance the wrench";
        case Status::RANK_DEFICIENT: return "rank deficient: the structure matrix has rank < n at this pose";
        case Status::NUMERICAL_ERROR: return "numerical error: the computed tensions failed their own check";
        case Status::METHOD_FAILED: return "method failed: this method found no tensions within the limits (the problem may be feasible)";
        case Status::ITERATION_LIMIT: return "iteration limit: the method stopped before reaching an answer";
        case Status::ILL_CONDITIONED: return "ill conditioned: rounding hides whether the wrench can be balanced (neither tensions nor a certificate of infeasibility check out)";
        case Status::INVALID_INPUT: return "invalid input: wrong size, non-finite value, negative limit or t_min > t_max";
    }
    return "unknown status";
}

// Keeps a cold function out of its callers, so that its frame does not add to theirs.
#if defined(__GNUC__) || defined(__clang__)
#define TAUT_NOINLINE __attribute__((noinline)) inline
#else
#define TAUT_NOINLINE inline
#endif

// A dispatcher that must not add a call of its own.
#if defined(__GNUC__) || defined(__clang__)
#define TAUT_ALWAYS_INLINE __attribute__((always_inline)) inline
#else
#define TAUT_ALWAYS_INLINE inline
#endif

// A lambda that must be inlined however large it is (a kernel's loop body given to for_each_index:
// called, it would leave its own loops with trip counts known only at run time).
#if defined(__GNUC__) || defined(__clang__)
#define TAUT_INLINE_BODY __attribute__((always_inline))
#else
#define TAUT_INLINE_BODY
#endif

// A kernel of short loops that GCC's auto-vectoriser makes slower (measured, see its comment).
#if defined(__GNUC__) && !defined(__clang__)
#define TAUT_SCALAR_KERNEL __attribute__((optimize("no-tree-vectorize"))) inline
#else
#define TAUT_SCALAR_KERNEL inline
#endif

// The kernels are templates on the sizes n × m, 0 meaning "at run time": with the sizes of the
// common robots (6 × 8, 3 × 5, 2 × 4) known at compile time their short loops unroll. Calls
// kernel(N, M) with N, M std::integral_constant<int, …> of those sizes, or of 0 for any other.
template <class Kernel>
TAUT_ALWAYS_INLINE decltype(auto) with_common_sizes(int n, int m, Kernel&& kernel) noexcept {
    using Six = std::integral_constant<int, 6>;
    using Eight = std::integral_constant<int, 8>;
    using Three = std::integral_constant<int, 3>;
    using Five = std::integral_constant<int, 5>;
    using Two = std::integral_constant<int, 2>;
    using Four = std::integral_constant<int, 4>;
    using Any = std::integral_constant<int, 0>;
    if (n == 6 && m == 8) return kernel(Six(), Eight());
    if (n == 3 && m == 5) return kernel(Three(), Five());
    if (n == 2 && m == 4) return kernel(Two(), Four());
    return kernel(Any(), Any());
}

// body(i) for i = begin, …, end − 1, in that order: the loop unrolled in full when kUnrolled (a
// kernel compiled for sizes known at compile time, so that every trip count is), as written
// otherwise. GCC's unroll pragma takes only a literal, and on a run-time trip count it multiplies
// the code and the compile time (a run-time-size elimination grew from 9 KB to 175 KB, a small
// program took 2 min 49 s to compile instead of 19 s). A body that returns bool stops the loop by
// returning false, and for_each_index then returns false.
template <bool kUnrolled, class Body>
TAUT_ALWAYS_INLINE bool for_each_index(int begin, int end, Body&& body) noexcept {
    constexpr bool kStops = std::is_same_v<decltype(body(begin)), bool>;
    if constexpr (kUnrolled) {
        _Pragma("GCC unroll 16")
        for (int i = begin; i < end; ++i) {
            if constexpr (kStops) {
                if (!body(i)) return false;
            } else {
                body(i);
            }
        }
    } else {
        for (int i = begin; i < end; ++i) {
            if constexpr (kStops) {
                if (!body(i)) return false;
            } else {
                body(i);
            }
        }
    }
    return true;
}

// max/min for finite values: unlike std::fmax these inline to one instruction.
inline double max_of(double a, double b) noexcept { return a > b ? a : b; }
inline double min_of(double a, double b) noexcept { return a < b ? a : b; }
// c ? a : b without a jump: compilers turn several ternaries on one condition into a branch,
// which mispredicts when the data decide it (pivot and pair searches).
inline int select_index(bool c, int a, int b) noexcept {
    const int mask = -static_cast<int>(c);
    return (a & mask) | (b & ~mask);
}

inline bool succeeded(Status s) noexcept { return static_cast<int>(s) >= 0; }

// Methods; values are append-only.
enum class Method : int {
    AUTO = 0,             // the best exact method for the problem's size
    OUYANG_SHANG = 1,     // the paper's method, r = 2: exact LP optimum on the feasible polygon
    FEASIBLE_CENTER = 2,  // the paper's Theorem 1 point (centre of the polygon's bounding box), r = 2
    SIMPLEX = 3,          // dense bounded-variable simplex, any r ≥ 1: exact LP optimum
    INTERVAL = 4,         // r = 1: the feasible set is an interval of the null-space line (Fang et al. 2004)
    CLOSED_FORM = 5,      // Pott's closed form T = T_m + A⁺(w − A·T_m); not optimising
    IMPROVED_CLOSED_FORM = 6,  // Pott 2013: clamp the worst cable and repeat; not optimising
    MIN_NORM = 7,         // min ½‖D(T − T_ref)‖²: on the feasible polygon for r = 2, a dual active-set QP otherwise
    CENTROID = 8,         // r = 2: area centroid of the feasible polygon (a feasible point, not an optimum)
    MAX_MARGIN = 9,       // max the smallest distance to a limit, exact LP; any r
};

inline const char* method_name(Method m) noexcept {
    switch (m) {
        case Method::AUTO: return "auto";
        case Method::OUYANG_SHANG: return "ouyang-shang";
        case Method::FEASIBLE_CENTER: return "feasible-center";
        case Method::SIMPLEX: return "simplex";
        case Method::INTERVAL: return "interval";
        case Method::CLOSED_FORM: return "closed-form";
        case Method::IMPROVED_CLOSED_FORM: return "improved-closed-form";
        case Method::MIN_NORM: return "min-norm";
        case Method::CENTROID: return "centroid";
        case Method::MAX_MARGIN: return "max-margin";
    }
    return "unknown";
}

// The constants of the numerical model (header comment); the defaults are the library's.
struct Settings {
    double feasibility_tolerance = 1e-10;  // relative: τ(L) = this · max(S, |L|)
    double residual_tolerance = 1e-9;      // relative, see the header comment
    double rank_tolerance = 1e-11;         // a pivot below this · max|A| means rank(A) < n
    int iteration_limit = 1000;            // simplex pivots plus bound flips; QP active-set steps
};

// Settings the numerical model keeps its promises with, as Python's taut.Settings admits them: each
// tolerance in (0, 0.01), the iteration limit in 1 … 10⁷. Others make every solve INVALID_INPUT (a
// negative feasibility tolerance broke the simplex's ratio test; tolerances of 0.5 and 10 passed
// tensions 18 N off A·T = w).
inline bool settings_valid(const Settings& s) noexcept {
    const auto fits = [](double tolerance) { return tolerance > 0.0 && tolerance < 1e-2; };
    return fits(s.feasibility_tolerance) && fits(s.residual_tolerance) && fits(s.rank_tolerance) &&
           s.iteration_limit >= 1 && s.iteration_limit <= 10000000;
}

// What decided a result's status.
enum class Evidence : int {
    NONE = 0,
    CHECKED_TENSIONS = 1,     // success: the tensions passed the final check
    FARKAS_CERTIFICATE = 2,   // INFEASIBLE: a certificate y checked on A, w and the limits
    RANK_TEST = 3,            // RANK_DEFICIENT: a pivot below rank_tolerance
    INPUT_CHECK = 4,          // INVALID_INPUT: check_problem()
    METHOD = 5,               // the method's own verdict (METHOD_FAILED, ITERATION_LIMIT)
    FAILED_CHECK = 6,         // NUMERICAL_ERROR / ILL_CONDITIONED: an answer that did not check out
};

inline const char* evidence_name(Evidence e) noexcept {
    switch (e) {
        case Evidence::NONE: return "none";
        case Evidence::CHECKED_TENSIONS: return "checked tensions";
        case Evidence::FARKAS_CERTIFICATE: return "Farkas certificate";
        case Evidence::RANK_TEST: return "rank test";
        case Evidence::INPUT_CHECK: return "input check";
        case Evidence::METHOD: return "method";
        case Evidence::FAILED_CHECK: return "failed check";
    }
    return "unknown";
}

// Diagnostics of one solve.
struct Info {
    Evidence evidence = Evidence::NONE;
    int iterations = 0;            // simplex pivots and flips, QP steps, closed-form passes
    double smallest_pivot = NAN;   // of the elimination the method started from, relative to max|A|:
                                   // about 1 / cond of the basis; small means ill conditioned
    double tolerance = NAN;        // τ at the scale S, newtons (feasibility_tolerance · S)
    double certificate_gap = NAN;  // INFEASIBLE: how far yᵀw lies outside its range over the box,
                                   // relative to ‖y‖ (in N where A's rows are unit forces)
    bool refined = false;          // the exactness step re-solved A·T = w after snapping
    bool fallback = false;         // the simplex's phase 1 was run to check the method's verdict
};

// τ(L) of the header comment: relative · max(scale, |L|), newtons.
struct Tolerance {
    double relative = 1e-10;
    double scale = 1.0;  // S, newtons (≥ 1)

    double at(double limit) const noexcept {
        const double a = std::fabs(limit);
        return relative * (a > scale ? a : scale);
    }
    double base() const noexcept { return relative * scale; }
};

// The warm start of Ouyang–Shang along a trajectory (ouyang_shang.hpp, "Choice of free cables" and
// "Warm start of the vertex"): what one solve found (Result::plane_warm_start), handed to the next
// (Problem::plane_warm_start; the Solver does it). Every part is a hint, checked before it is used: a hint that does not fit the
// problem (wrong sizes, indices out of range, a stale pair) costs the cold path, never a wrong answer.
struct PlaneWarmStart {
    int pivot_order[kMaxDof] = {-1};  // the n basic cables in the order pivoted; pivot_order[0] = −1: none
    double reference_pivot = NAN;  // the smallest pivot of the last complete pivoting, relative to max|A|
    int strip[2] = {-1, -1};       // the two strips whose lines met at the optimal vertex (−1: none) ...
    bool upper[2] = {false, false};  // ... and which side of each (t_max or t_min)
    // The rows of A in the order the last basis vertex (ouyang_shang::basis_vertex) pivoted them;
    // row_order[0] = −1: their own order.
    int row_order[kMaxDof] = {-1};

    bool has_pivot_order() const noexcept { return pivot_order[0] >= 0 && reference_pivot > 0.0; }
    bool has_vertex() const noexcept { return strip[0] >= 0 && strip[1] >= 0; }
};

// One tension-distribution problem. Sizes: A n×m, w n, t_min / t_max / cost m; weights and t_ref
// m or empty (empty: the default).
struct Problem {
    StructureMatrix A;
    Wrench w;
    Tensions t_min;
    Tensions t_max;
    Tensions cost;  // c; all ones is the sum of tensions (the paper's objective)
    // Optional, for min-norm only: d (> 0; empty means all ones) and T_ref (empty means zero).
    Tensions weights;
    Tensions t_ref;
    // Optional, for r = 2 methods: two cables to keep as the plane coordinates while their A₁ stays
    // well conditioned (ouyang_shang::reduce); {-1, -1} lets the reduction choose.
    int preferred_free_cables[2] = {-1, -1};
    // Optional, for Ouyang–Shang: the previous solve's warm start (empty: solve from scratch).
    PlaneWarmStart plane_warm_start;
    // Optional, for every method but max-margin: a Farkas vector to try first (n values; a
    // neighbouring infeasible problem's Result::certificate), a hint like the others: one that does
    // not prove this problem infeasible by the margin of solve.hpp is ignored. Empty: none.
    Wrench certificate_hint;
    // Optional: a second one, tried when certificate_hint does not prove it (a workspace grid's
    // neighbour in the previous row: workspace.hpp, WorkspaceQuery::row). Empty: none.
    Wrench second_certificate_hint;

    int n_dof() const noexcept { return static_cast<int>(A.rows()); }
    int n_cables() const noexcept { return static_cast<int>(A.cols()); }
};

struct Result {
    Status status = Status::NOT_RUN;
    Method method = Method::AUTO;   // the method that produced the answer (never AUTO after a run)
    Tensions tensions;              // m; meaningful only when succeeded(status)
    double objective = 0.0;         // cᵀT
    double residual = 0.0;          // ‖A·T − w‖∞
    double solve_time = 0.0;        // seconds, measured around the solve
    int free_cables[2] = {-1, -1};  // r = 2 methods: the cables whose tensions are the 2-D coordinates
    double margin = NAN;            // min_j min(T_j − t_min_j, t_max_j − T_j); max-margin: s*, also when
                                    // negative (INFEASIBLE: the limits lack −s* on each side)
    Wrench wrench_error;            // RELAXED and HELD: A·T − w (n); empty otherwise (Solver only)
    PlaneWarmStart plane_warm_start;  // Ouyang–Shang: the warm start for the next solve (empty otherwise)
    Wrench certificate;             // INFEASIBLE (and a Solver's RELAXED or HELD after it): the Farkas vector
                                    // y that certified the normal solve's verdict (n values); empty otherwise
    Info info;
};

// What is wrong with a problem, for callers that want to know which argument.
enum class InputError : int {
    NONE = 0,
    BAD_SIZE,        // n or m out of range, or w / t_min / t_max / cost of the wrong length
    NOT_FINITE,      // NaN or inf in A, w, cost, t_min or t_max
    LIMITS_ORDER,    // t_min[i] > t_max[i]
    NOT_POSITIVE,    // weights[i] ≤ 0
    BAD_INDEX,       // preferred_free_cables: out of range, or twice the same cable
    NEGATIVE_LIMIT,  // t_min[i] < 0 or t_max[i] < 0: a cable can only pull
};

struct InputCheck {
    InputError error = InputError::NONE;
    const char* argument = "";  // "A", "w", "t_min", "t_max", "cost", "weights", "t_ref", "preferred_free_cables"
    int index = -1;             // flat index of the offending entry, or -1
};

// x·0 is 0 for a finite x and NaN otherwise, so one sum decides whether count entries are all
// finite; four independent sums, since one running sum is a chain of dependent adds as long as the
// data.
inline bool all_finite(const double* x, int count) noexcept {
    double s0 = 0.0, s1 = 0.0, s2 = 0.0, s3 = 0.0;
    int k = 0;
    for (; k + 4 <= count; k += 4) {
        s0 += x[k] * 0.0;
        s1 += x[k + 1] * 0.0;
        s2 += x[k + 2] * 0.0;
        s3 += x[k + 3] * 0.0;
    }
    for (; k < count; ++k) s0 += x[k] * 0.0;
    return (s0 + s1) + (s2 + s3) == 0.0;
}

// Whether the sum of kCount entries (kCount known at compile time; Eigen's two-lane packets) is
// finite: then every entry is. When it is not, an entry is not finite or the sum overflowed, so
// false means "look at each".
template <int kCount>
inline bool sum_is_finite(const double* x) noexcept {
    const double sum = Eigen::Map<const Eigen::Array<double, kCount, 1>>(x).sum();
    return sum - sum == 0.0;
}

// The checks of check_problem() on A and w alone, sizes assumed right: what varies between the
// items of a batch that shares everything else (check_shared()).
inline InputCheck check_pose(const Problem& p) noexcept {
    const int n = p.n_dof(), m = p.n_cables();
    const bool finite = with_common_sizes(n, m, [&](auto N, auto M) {
        if constexpr (N > 0)
            return sum_is_finite<N * M>(p.A.data()) && sum_is_finite<N>(p.w.data());
        else
            return all_finite(p.A.data(), n * m) && all_finite(p.w.data(), n);
    });
    if (finite) return {};
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < m; ++j)
            if (!std::isfinite(p.A(i, j))) return {InputError::NOT_FINITE, "A", i * m + j};
    for (int i = 0; i < n; ++i)
        if (!std::isfinite(p.w[i])) return {InputError::NOT_FINITE, "w", i};
    return {};
}

// check_problem() without the finiteness of A and w: the sizes, and the data a batch shares.
// The sizes of A, w, the limits and the cost: what every other check indexes by.
inline InputCheck check_sizes(const Problem& p) noexcept {
    const int n = p.n_dof(), m = p.n_cables();
    if (n < 1 || n > kMaxDof || m < 1 || m > kMaxCables) return {InputError::BAD_SIZE, "A", -1};
    if (p.w.size() != n) return {InputError::BAD_SIZE, "w", -1};
    if (p.t_min.size() != m) return {InputError::BAD_SIZE, "t_min", -1};
    if (p.t_max.size() != m) return {InputError::BAD_SIZE, "t_max", -1};
    if (p.cost.size() != m) return {InputError::BAD_SIZE, "cost", -1};
    return {};
}

inline InputCheck check_shared(const Problem& p) noexcept {
    const InputCheck sizes = check_sizes(p);
    if (sizes.error != InputError::NONE) return sizes;
    const int m = p.n_cables();
    if (!(all_finite(p.cost.data(), m) && all_finite(p.t_min.data(), m) && all_finite(p.t_max.data(), m)))
        for (int j = 0; j < m; ++j) {
            if (!std::isfinite(p.cost[j])) return {InputError::NOT_FINITE, "cost", j};
            if (!std::isfinite(p.t_min[j])) return {InputError::NOT_FINITE, "t_min", j};
            if (!std::isfinite(p.t_max[j])) return {InputError::NOT_FINITE, "t_max", j};
        }
    // 0 ≤ t_min ≤ t_max in one pass without a jump per cable (this runs on every solve()); where it
    // fails, the first wrong entry in the order of Python's check (_checks.limits): t_min's sign,
    // t_max's, then their order.
    // (For finite values t_max − t_min ≥ 0 exactly when t_min ≤ t_max: with gradual underflow,
    // IEEE's default, the difference of two doubles is zero only when they are equal.)
    const double slack = with_common_sizes(p.n_dof(), m, [&](auto, auto M) {
        const int cables = M > 0 ? int(M) : m;
        double least = INFINITY;
        for (int j = 0; j < cables; ++j) least = min_of(least, min_of(p.t_min[j], p.t_max[j] - p.t_min[j]));
        return least;
    });
    if (!(slack >= 0.0)) {
        for (int j = 0; j < m; ++j)
            if (p.t_min[j] < 0.0) return {InputError::NEGATIVE_LIMIT, "t_min", j};
        for (int j = 0; j < m; ++j)
            if (p.t_max[j] < 0.0) return {InputError::NEGATIVE_LIMIT, "t_max", j};
        for (int j = 0; j < m; ++j)
            if (p.t_min[j] > p.t_max[j]) return {InputError::LIMITS_ORDER, "t_min", j};
    }
    if (p.weights.size() != 0 && p.weights.size() != m) return {InputError::BAD_SIZE, "weights", -1};
    if (p.t_ref.size() != 0 && p.t_ref.size() != m) return {InputError::BAD_SIZE, "t_ref", -1};
    for (int j = 0; j < p.weights.size(); ++j) {
        if (!std::isfinite(p.weights[j])) return {InputError::NOT_FINITE, "weights", j};
        if (!(p.weights[j] > 0.0)) return {InputError::NOT_POSITIVE, "weights", j};
    }
    for (int j = 0; j < p.t_ref.size(); ++j)
        if (!std::isfinite(p.t_ref[j])) return {InputError::NOT_FINITE, "t_ref", j};
    const int f0 = p.preferred_free_cables[0], f1 = p.preferred_free_cables[1];
    if (f0 != -1 || f1 != -1)
        if (f0 < 0 || f0 >= m || f1 < 0 || f1 >= m || f0 == f1) return {InputError::BAD_INDEX, "preferred_free_cables", -1};
    return {};
}

inline InputCheck check_problem(const Problem& p) noexcept {
    const InputCheck sizes = check_sizes(p);
    if (sizes.error != InputError::NONE) return sizes;
    // A and w first, then the rest in check_shared()'s order: the first wrong argument is named.
    const InputCheck pose = check_pose(p);
    return pose.error != InputError::NONE ? pose : check_shared(p);
}

// Sets tensions within τ outside [t_min, t_max] onto the limit: rounding, not a violation. Every
// entry is treated; false when some entry lies farther out or is NaN (those are left as they are).
inline bool snap_to_limits(const Problem& p, const Tolerance& tol, Tensions& T) noexcept {
    bool ok = true;
    for (int j = 0; j < p.n_cables(); ++j) {
        double t = T[j];
        const double lo = p.t_min[j], hi = p.t_max[j];
        if (t < lo && t >= lo - tol.at(lo)) t = lo;
        if (t > hi && t <= hi + tol.at(hi)) t = hi;
        if (!(t >= lo && t <= hi)) { ok = false; continue; }
        T[j] = t;
    }
    return ok;
}

// min_j min(T_j − t_min_j, t_max_j − T_j): how far the tensions keep from their limits.
inline double tension_margin(const Problem& p, const Tensions& T) noexcept {
    double margin = INFINITY;
    for (int j = 0; j < p.n_cables(); ++j) margin = min_of(margin, min_of(T[j] - p.t_min[j], p.t_max[j] - T[j]));
    return margin;
}

}  // namespace taut
