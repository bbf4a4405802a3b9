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
//   T      (m)      cable tensions [N]; t_min, t_max (m) their limits; c (m) the cost vector.
//   n ≤ kMaxDof, m ≤ kMaxCables; r = m − n is the redundancy.
//
// Every size is bounded at compile time, so nothing on the solve path touches the heap.
//
// Two separate axes report what happened (as in OSQP / HiGHS):
//   * Status — the outcome of a solve that ran: success (≥ 0) or not (< 0, grouped by hundreds).
//     Values are append-only: a number, once published, keeps its meaning.
//   * invalid input never reaches a solver from Python (it raises); in C++ it gives
//     Status::INVALID_INPUT, and check_problem() tells which argument is wrong.
#pragma once

#include <Eigen/Core>

#include <cmath>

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
    // not run
    NOT_RUN = -1,
    // the problem has no solution
    INFEASIBLE = -100,       // no tensions within the limits balance w
    RANK_DEFICIENT = -101,   // rank(A) < n: the cables cannot produce every wrench at this pose
    // the method could not answer
    NUMERICAL_ERROR = -200,  // the answer failed its own check (A·T = w, limits); nothing is claimed
    METHOD_FAILED = -201,    // a heuristic method found no answer; the problem may still be feasible
    ITERATION_LIMIT = -202,  // an iterative method stopped at its iteration cap
    // the input is malformed (C++ only; Python raises instead)
    INVALID_INPUT = -300,
};

inline const char* status_message(Status s) noexcept {
    switch (s) {
        case Status::OPTIMAL: return "optimal: exact optimum of the objective";
        case Status::FEASIBLE: return "feasible: tensions within limits that balance the wrench (not optimised)";
        case Status::NOT_RUN: return "not run";
        case Status::INFEASIBLE: return "infeasible: no tensions within the limits balance the wrench";
        case Status::RANK_DEFICIENT: return "rank deficient: the structure matrix has rank < n at this pose";
        case Status::NUMERICAL_ERROR: return "numerical error: the computed tensions failed their own check";
        case Status::METHOD_FAILED: return "method failed: this method found no tensions within the limits (the problem may be feasible)";
        case Status::ITERATION_LIMIT: return "iteration limit: the method stopped before reaching an answer";
        case Status::INVALID_INPUT: return "invalid input: wrong size, non-finite value or t_min > t_max";
    }
    return "unknown status";
}

// max/min for finite values: unlike std::fmax these inline to one instruction.
inline double max_of(double a, double b) noexcept { return a > b ? a : b; }
inline double min_of(double a, double b) noexcept { return a < b ? a : b; }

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
    }
    return "unknown";
}

// One tension-distribution problem. Sizes: A n×m, w n, t_min / t_max / cost m.
struct Problem {
    StructureMatrix A;
    Wrench w;
    Tensions t_min;
    Tensions t_max;
    Tensions cost;  // c; all ones is the sum of tensions (the paper's objective)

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
};

// What is wrong with a problem, for callers that want to know which argument.
enum class InputError : int {
    NONE = 0,
    BAD_SIZE,        // n or m out of range, or w / t_min / t_max / cost of the wrong length
    NOT_FINITE,      // NaN or inf in A, w, cost, t_min or t_max
    LIMITS_ORDER,    // t_min[i] > t_max[i]
};

struct InputCheck {
    InputError error = InputError::NONE;
    const char* argument = "";  // "A", "w", "t_min", "t_max", "cost"
    int index = -1;             // flat index of the offending entry, or -1
};

inline InputCheck check_problem(const Problem& p) noexcept {
    const int n = p.n_dof(), m = p.n_cables();
    if (n < 1 || n > kMaxDof || m < 1 || m > kMaxCables) return {InputError::BAD_SIZE, "A", -1};
    if (p.w.size() != n) return {InputError::BAD_SIZE, "w", -1};
    if (p.t_min.size() != m) return {InputError::BAD_SIZE, "t_min", -1};
    if (p.t_max.size() != m) return {InputError::BAD_SIZE, "t_max", -1};
    if (p.cost.size() != m) return {InputError::BAD_SIZE, "cost", -1};
    // x·0 is 0 for a finite x and NaN otherwise: one pass decides, the scan below names the culprit.
    double probe = 0.0;
    for (int j = 0; j < m; ++j) {
        for (int i = 0; i < n; ++i) probe += p.A(i, j) * 0.0;
        probe += (p.cost[j] + p.t_min[j] + p.t_max[j]) * 0.0;
    }
    for (int i = 0; i < n; ++i) probe += p.w[i] * 0.0;
    if (probe != 0.0) {
        for (int i = 0; i < n; ++i)
            for (int j = 0; j < m; ++j)
                if (!std::isfinite(p.A(i, j))) return {InputError::NOT_FINITE, "A", i * m + j};
        for (int i = 0; i < n; ++i)
            if (!std::isfinite(p.w[i])) return {InputError::NOT_FINITE, "w", i};
        for (int j = 0; j < m; ++j) {
            if (!std::isfinite(p.cost[j])) return {InputError::NOT_FINITE, "cost", j};
            if (!std::isfinite(p.t_min[j])) return {InputError::NOT_FINITE, "t_min", j};
            if (!std::isfinite(p.t_max[j])) return {InputError::NOT_FINITE, "t_max", j};
        }
    }
    for (int j = 0; j < m; ++j)
        if (p.t_min[j] > p.t_max[j]) return {InputError::LIMITS_ORDER, "t_min", j};
    return {};
}

}  // namespace taut
