// Workspace sweeps: where, over a set of platform positions, can the robot hold its loads?
//
// The query. A robot (geometry, limits t_min ≤ T ≤ t_max), q orientations R_o and, for each
// orientation, s wrenches w_o1 … w_os (the wrenches may depend on the orientation: the moment of the
// platform's weight does). Positions p_1 … p_k.
//
// Wrench-feasible. p is wrench-feasible when for every orientation o and every wrench w_oj
//     ∃ T:  A(p, R_o)·T = w_oj,   t_min ≤ T ≤ t_max.
// Each (o, j) is one solve() by an exact method (Method::AUTO resolves to the best exact method for
// r = m − n), so the flag is the solver's verdict and inherits its checks; the first failure ends the
// position, and its status is the position's status. A box of wrenches is checked through its 2ⁿ
// vertices, which is exact: the wrenches the cables can supply at one pose, {A·T : t_min ≤ T ≤ t_max},
// form a convex set (a zonotope), which holds the box iff it holds every vertex.
//
// Margin (optional). For one wrench, the max-margin value (margin.hpp)
//     s*(p, R, w) = max { s : A(p, R)·T = w,  t_min + s ≤ T ≤ t_max − s },
// the largest distance from its limits that some balancing tensions keep: s* ≥ 0 exactly where the
// wrench is feasible, and −s* is how much wider the limits would have to be where it is not. The
// position's margin is the smallest s* over the set, so it is ≥ 0 exactly where the position is
// wrench-feasible (up to the solvers' tolerance of about 1e-10 of the tension scale). It is solved by
// the max-margin LP (margin.hpp), a second exact LP per wrench beside the feasibility solve.
//
// Wrench-closure. p is wrench-closure for the orientations when, for every R_o, the cables can
// balance every wrench with positive tensions and no upper limit. For A of rank n that holds iff
// some T > 0 has A·T = 0: then a particular solution T₀ of A·T = w plus λ·T is positive for λ large
// enough; conversely, if every wrench is a positive combination of the columns a_j, so is −Σ a_j,
// and T + 1 > 0 lies in the null space. The test is homogeneous and exact, with no stand-in for an
// infinite upper limit: with the closure ratio
//     ρ(A) = max { s : A·T = 0,  s ≤ T_j ≤ 1 for every j }      (T = 0 gives ρ ≥ 0; ρ ≤ 1)
// closure ⇔ rank A = n and ρ > kClosureTolerance. ρ > 0 iff some T > 0 has A·T = 0, and then ρ is
// the best ratio min_j T_j / max_j T_j over such T (scale the best T to max_j T_j = 1).
// For r = 2 the Ouyang–Shang reduction of A·T = 0 gives T_j = a_j·x + b_j·y in the free tensions
// (x, y) (ouyang_shang.hpp, with g = 0). T > 0 needs x, y > 0, and the ratio is scale-free, so
// x + y = 1: with x = t ∈ [0, 1], T_j(t) = b_j + (a_j − b_j)·t, and max_j T_j(t) ≥ max(t, 1 − t) ≥ ½.
// min_j T_j(t) and max_j T_j(t) are piecewise linear with breakpoints where two lines T_i, T_j
// cross; between breakpoints their ratio is linear-fractional, hence monotone, so the best ratio is
// attained at t = 0, t = 1 or a crossing in (0, 1): O(m²) candidates, each evaluated exactly, and
// ρ = max(0, best ratio). For any other r the same ρ comes from one max-margin solve: with w = 0
// and limits [0, 2], the largest s with s ≤ T ≤ 2 − s is s₂ = 2ρ/(1 + ρ) (scale the best T so that
// λ·min T = 2 − λ·max T), so ρ = s₂ / (2 − s₂), and s₂ = 0 without closure. The tests check ρ against
// HiGHS on the LP above.
//
// Sag (optional, sag.hpp): the lower limits become, pose by pose, the larger of t_min and the
// tension that keeps each cable's sag (or eigenfrequency) within bounds at that pose.
//
// Every position is evaluated by evaluate_pose() without touching the heap; workspace() runs the
// positions on several threads (parallel_for) with one scratch per thread. The limits are checked
// once per scratch (per pose with sag), A and w per solve. The feasibility solves run on the
// scratch's Solver (solver.hpp), so each starts from the previous one's warm start (Ouyang–Shang's
// pivot order and optimal vertex; its factors across the wrenches of one orientation; outside the
// workspace, the last infeasible pose's Farkas vector, which proves most of its neighbours
// infeasible without an elimination): the same statuses as cold solves (test_workspace), faster
// along a grid whose neighbours share them.
#pragma once

#include "taut/kinematics.hpp"
#include "taut/margin.hpp"
#include "taut/ouyang_shang.hpp"
#include "taut/parallel.hpp"
#include "taut/sag.hpp"
#include "taut/solve.hpp"
#include "taut/solver.hpp"
#include "taut/types.hpp"

#include <Eigen/Core>

#include <cmath>
#include <cstddef>
#include <vector>

namespace taut {

// ρ must exceed this for closure: ρ is a ratio of tensions, so rounding errors are about 1e-15.
constexpr double kClosureTolerance = 1e-9;

// What every position is asked. Sizes: n = geometry.n_dof(), m = geometry.n_cables(), q orientations,
// s wrenches per orientation. The pointers are borrowed and must outlive the sweep.
struct WorkspaceQuery {
    Geometry geometry;
    Tensions t_min;                     // m
    Tensions t_max;                     // m
    int n_orientations = 1;             // q ≥ 1
    const double* rotations = nullptr;  // q row-major 3 × 3 matrices
    int n_wrenches = 0;                 // s ≥ 0 per orientation; 0 skips the feasibility check
    const double* wrenches = nullptr;   // q × s × n: wrench j of orientation o starts at (o·s + j)·n
    Method method = Method::AUTO;       // the feasibility method; keep it exact for an exact workspace
    bool margin = false;                // compute the margin as well (the max-margin LP)
    bool closure = false;               // compute ρ as well
    Settings settings;                  // the numerical model of every solve (types.hpp)
    const SagLimits* sag = nullptr;     // per-pose t_min from cable sag (sag.hpp); null: t_min as given
    // > 0: the positions are a grid's in rows of this many (its last axis, C order), so position
    // i − row is i's neighbour in the previous row. An infeasible position's Farkas vector is then
    // tried at that neighbour where the previous position's fails (Problem::second_certificate_hint):
    // along a grid's last axis the reason a position is infeasible often changes from one position
    // to the next, from one row to the next far less, and each position it proves is a plane solve
    // saved. A hint, as the others: the statuses are the same.
    std::ptrdiff_t row = 0;
};

// The verdict on one position.
struct PoseVerdict {
    Status status = Status::NOT_RUN;  // the first failing solve over the set, else the last success;
                                      // INVALID_INPUT when a cable has zero length at this position;
                                      // INFEASIBLE where a sag limit exceeds the cable's t_max
    double margin = NAN;              // min over the set of s*; NaN when a solve had no s* (rank A < n,
                                      // a cable of zero length) or the margin was not asked
    double closure_ratio = NAN;       // min over orientations of ρ ∈ [0, 1]; NaN if rank A < n for one
                                      // of them (or a cable has zero length), or closure was not asked
    bool feasible() const noexcept { return succeeded(status); }
    bool closure() const noexcept { return closure_ratio > kClosureTolerance; }
};

// Per-thread working memory, so that evaluate_pose() never allocates.
struct WorkspaceScratch {
    Problem problem;          // A, w and the robot's limits
    Solver solver;            // the feasibility solves, with the warm starts one position hands the next
    Problem closure_problem;  // A, w = 0 and limits [0, 2]: ρ for r ≠ 2
    Result result;
    Result margin_result;
    bool limits_valid = false;  // check_shared() of problem, made once (per pose with sag)
};

// ρ of the header comment from the reduction of A·T = 0 (red.g = 0), r = 2.
inline double closure_ratio(const ouyang_shang::Reduced& red) noexcept {
    const int m = red.m;
    const auto ratio_at = [&red, m](double t) noexcept {
        double lowest = INFINITY, highest = -INFINITY;
        for (int j = 0; j < m; ++j) {
            const double tension = red.b[j] + (red.a[j] - red.b[j]) * t;
            lowest = min_of(lowest, tension);
            highest = max_of(highest, tension);
        }
        return lowest / highest;
    };
    double best = max_of(ratio_at(0.0), ratio_at(1.0));
    for (int i = 0; i < m; ++i) {
        const double slope_i = red.a[i] - red.b[i];
        for (int j = i + 1; j < m; ++j) {
            const double slope_gap = slope_i - (red.a[j] - red.b[j]);
            if (slope_gap == 0.0) continue;  // parallel lines never cross
            const double t = (red.b[j] - red.b[i]) / slope_gap;
            if (t > 0.0 && t < 1.0) best = max_of(best, ratio_at(t));
        }
    }
    return max_of(best, 0.0);
}

// Sets up the scratch for a query (sizes and limits); call once per thread before evaluate_pose().
inline void prepare_scratch(const WorkspaceQuery& query, WorkspaceScratch& scratch) noexcept {
    const int n = query.geometry.n_dof(), m = query.geometry.n_cables();
    Problem& p = scratch.problem;
    p.A.resize(n, m);
    p.w.resize(n);
    p.t_min = query.t_min;
    p.t_max = query.t_max;
    p.cost.setOnes(m);
    scratch.limits_valid = check_shared(p).error == InputError::NONE;
    SolverOptions options;
    options.method = query.method;
    options.settings = query.settings;
    scratch.solver = Solver(n, m, p.t_min.data(), p.t_max.data(), p.cost.data(), options);
    Problem& c = scratch.closure_problem;
    c.w.setZero(n);
    c.t_min.setZero(m);
    c.t_max.setConstant(m, 2.0);
    c.cost.setOnes(m);
}

// s* of the header comment for the problem in scratch.problem; NaN when rank A < n. For r = 2 the
// plane's LP alone (margin::plane_margin): the value, without the tie-broken tensions of a full solve.
inline double max_margin_value(WorkspaceScratch& scratch, const Settings& settings) noexcept {
    const Problem& p = scratch.problem;
    if (p.n_cables() != p.n_dof() + 2) {
        solve_untimed(p, Method::MAX_MARGIN, scratch.margin_result, nullptr, settings);
        return scratch.margin_result.margin;
    }
    ouyang_shang::Reduced red;
    double s_star = NAN, x, y;
    bool unique;
    const int none[2] = {-1, -1};
    if (!succeeded(ouyang_shang::reduce(p, red, none, settings)) ||
        !succeeded(margin::plane_margin(red, p, s_star, x, y, unique, settings)))
        return NAN;
    return s_star;
}

// ρ of the header comment by one max-margin solve (any r), at the structure matrix A; NaN when
// rank A < n.
inline double closure_ratio_by_max_margin(const StructureMatrix& A, WorkspaceScratch& scratch,
                                          const Settings& settings) noexcept {
    Problem& c = scratch.closure_problem;
    c.A = A;
    solve_untimed(c, Method::MAX_MARGIN, scratch.margin_result, nullptr, settings);
    if (!succeeded(scratch.margin_result.status)) return NAN;
    const double s2 = max_of(scratch.margin_result.margin, 0.0);
    return s2 / (2.0 - s2);
}

// ρ at the structure matrix in scratch.problem.A (its w is overwritten); NaN when rank A < n.
inline double closure_ratio_at(WorkspaceScratch& scratch, const Settings& settings) noexcept {
    Problem& p = scratch.problem;
    if (p.n_cables() != p.n_dof() + 2) return closure_ratio_by_max_margin(p.A, scratch, settings);
    p.w.setZero();
    ouyang_shang::Reduced red;
    return succeeded(ouyang_shang::reduce(p, red)) ? closure_ratio(red) : NAN;
}

// The verdict on position (x, y, z); the scratch must have been prepared for this query.
inline PoseVerdict evaluate_pose(const WorkspaceQuery& query, const Eigen::Vector3d& position,
                                 WorkspaceScratch& scratch) noexcept {
    using RowMajor3 = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>;
    const int n = query.geometry.n_dof();
    Problem& p = scratch.problem;
    PoseVerdict verdict;
    bool closure_lost = false;  // some orientation had rank A < n: ρ stays NaN
    bool margin_lost = false;   // some solve had no s*: the margin stays NaN
    double ratio = INFINITY, margin = INFINITY;
    for (int o = 0; o < query.n_orientations; ++o) {
        const bool still_feasible = verdict.status == Status::NOT_RUN || succeeded(verdict.status);
        if (!still_feasible && !query.closure && !query.margin) break;  // decided, nothing else asked
        const Eigen::Matrix3d R = RowMajor3(query.rotations + 9 * o);
        if (structure_matrix(query.geometry, position, R, p.A) >= 0 ||
            (query.sag && sag_min_tensions(query.geometry, position, R, *query.sag, query.t_min, p.t_min) >= 0)) {
            verdict.status = Status::INVALID_INPUT;
            return verdict;
        }
        if (query.sag) {
            // A sag limit above the cable's t_max leaves no tensions at all: INFEASIBLE, the limits
            // being their own proof (no solve; check_shared would call them malformed input).
            bool crossed = false;
            for (int j = 0; j < p.n_cables(); ++j) crossed |= p.t_min[j] > p.t_max[j];
            if (crossed && still_feasible) verdict.status = Status::INFEASIBLE;
            scratch.limits_valid = check_shared(p).error == InputError::NONE;
        }
        if (query.closure && !closure_lost) {
            const double rho = closure_ratio_at(scratch, query.settings);
            if (std::isnan(rho)) closure_lost = true;
            ratio = min_of(ratio, rho);
        }
        if (!still_feasible && !query.margin) continue;
        const double* w = query.wrenches + static_cast<std::ptrdiff_t>(o) * query.n_wrenches * n;
        bool solver_has_A = false;  // the Solver's A is this orientation's (its wrenches share A)
        for (int j = 0; j < query.n_wrenches; ++j, w += n) {
            for (int i = 0; i < n; ++i) p.w[i] = w[i];
            if (verdict.status == Status::NOT_RUN || succeeded(verdict.status)) {
                const bool valid = scratch.limits_valid && check_pose(p).error == InputError::NONE;
                Problem& q = scratch.solver.problem();
                if (!solver_has_A) {
                    q.A = p.A;
                    if (query.sag) q.t_min = p.t_min;
                }
                q.w = p.w;
                verdict.status = scratch.solver.solve_checked(valid, solver_has_A, scratch.result);
                solver_has_A = true;
            }
            if (query.margin && !margin_lost) {
                const double s = max_margin_value(scratch, query.settings);
                if (std::isnan(s)) margin_lost = true;
                margin = min_of(margin, s);
            } else if (!succeeded(verdict.status)) {
                break;
            }
        }
    }
    if (query.margin && !margin_lost && query.n_wrenches > 0) verdict.margin = margin;
    if (query.closure && !closure_lost) verdict.closure_ratio = ratio;
    return verdict;
}

// Where workspace() writes: k entries each.
struct WorkspaceOutput {
    int* status;
    double* margin;         // may be null when the query has no margin
    double* closure_ratio;  // may be null when the query has no closure
};

// Evaluates positions[3·i … 3·i + 2] for i < k. threads ≤ 0 means one per hardware thread.
inline void workspace(const WorkspaceQuery& query, std::ptrdiff_t k, const double* positions, int threads,
                      WorkspaceOutput out) {
    parallel_for(k, threads, 256, [&](std::ptrdiff_t begin, std::ptrdiff_t end) {
        WorkspaceScratch scratch;
        prepare_scratch(query, scratch);
        // The Farkas vectors of the last row's infeasible positions (query.row), by i mod row, with
        // the position each came from (−1: none).
        const int n = query.geometry.n_dof();
        const std::ptrdiff_t row = query.row > 0 && query.row < end - begin ? query.row : 0;
        std::vector<double> row_certificates(static_cast<std::size_t>(row * n));
        std::vector<std::ptrdiff_t> row_source(static_cast<std::size_t>(row), -1);
        Wrench& second = scratch.solver.problem().second_certificate_hint;
        for (std::ptrdiff_t i = begin; i < end; ++i) {
            const std::ptrdiff_t slot = row ? i % row : 0;
            if (row && row_source[slot] == i - row)
                second = Eigen::Map<const Wrench>(row_certificates.data() + slot * n, n);
            else
                second.resize(0);
            const Eigen::Vector3d position(positions[3 * i], positions[3 * i + 1], positions[3 * i + 2]);
            const PoseVerdict v = evaluate_pose(query, position, scratch);
            if (row) {
                const bool certified = v.status == Status::INFEASIBLE && scratch.result.certificate.size() == n;
                if (certified)
                    Eigen::Map<Wrench>(row_certificates.data() + slot * n, n) = scratch.result.certificate;
                row_source[slot] = certified ? i : -1;
            }
            out.status[i] = static_cast<int>(v.status);
            if (out.margin) out.margin[i] = v.margin;
            if (out.closure_ratio) out.closure_ratio[i] = v.closure_ratio;
        }
    });
}

}  // namespace taut
