// solve_trajectory(): k samples in order, as a controller meets them along a trajectory.
//
// Sample s is the problem (A_s, w_s, t_min, t_max, cost, weights, t_ref_s), solved by one Solver
// (solver.hpp, on_infeasible = FAIL), which carries three things over from the previous sample that
// succeeded:
//   * its free cables, as Problem::preferred_free_cables (r = 2 methods): the plane coordinates
//     stay the same while that choice stays well conditioned (ouyang_shang::reduce), so a method
//     that depends on them (feasible-center) does not jump because the reduction changed its mind.
//     The coordinates are those cables' own tensions, so there is no basis whose sign could flip;
//   * its active set or basis, as a warm start: of the QP (min-norm with r ≠ 2) and of the simplex
//     (r ≥ 3; the polygon methods of r = 2 do not iterate);
//   * with max_rate < ∞, its tensions T_prev: the limits become
//       max(t_min, T_prev − max_rate) ≤ T ≤ min(t_max, T_prev + max_rate),
//     a band that contains T_prev, so it is never inverted. When that problem has no solution the
//     sample is solved with its own limits and rate_exceeded[s] = 1.
// A sample that fails carries nothing over; the next one starts afresh (no band, default choice).
//
// on_infeasible (solver.hpp) applies to a sample whose own limits fail (after the band, if any):
// RELAX gives the lexicographic ℓ₁ answer (RELAXED), HOLD the last tensions that balanced (HELD).
// Both succeed, so the next sample's band, with max_rate, is around what this one returned; their
// rate_exceeded[s] says whether their step from the previous sample exceeds max_rate. The relax
// LP's bases carry over from one relaxed sample to the next (warm starts live in the Solver).
//
// Continuity of RELAXED tensions along a trajectory whose A and w change continuously:
//   * In and out. Where the pose leaves the wrench-feasible set, w lies on the boundary of the
//     zonotope Z = {A·T : t_min ≤ T ≤ t_max}, and the tensions that balance it form a face of the box
//     cut by A·T = w: generically a single point (the cables whose column is orthogonal to the
//     boundary's normal y are free and the others sit on the limit that sign(Aᵀy) says; n − 1 free
//     columns in general position fix their tensions). Stage 1's optimal set depends upper
//     semicontinuously on the data (Berge's theorem: a fixed compact box, a continuous cost) and is
//     that point at the boundary, so the RELAXED tensions tend to it from outside and every
//     method's tensions do from inside (the whole feasible set shrinks to it): no jump in or out.
//   * Inside. Stage 1's optimal value e* is continuous and its optimal set upper semicontinuous,
//     so the tensions are continuous wherever that set is a single point, which it generically is
//     (the nearest attainable wrench z* = A·T lies on the boundary of Z, whose fibre is a point as
//     above); stage 2 then has nothing to choose.
//   * Where no rule can make them continuous: a tie in stage 1. At isolated samples (one condition
//     on the data) stage 1's optimal set is a segment: either the fibre over z* (the cables free
//     on either side number n and their columns become dependent: a null-space direction with both
//     ends on limits) or, in wrench space, an edge of Z lying in a face of the ℓ₁ ball
//     {z : ‖S·(z − w)‖₁ = e*} (the DOFs that absorb the error change). On each side the optimal set
//     is a single point near its own end of the segment, so the tensions jump from one end to the
//     other, and every rule among the minimisers (stage 2 included) is forced to: the jump is the
//     lexicographic ℓ₁ problem's, as an LP optimum's at a dual tie. The first kind leaves A·T − w
//     continuous (the jump is an internal tension change along the null space, often hundreds of
//     N). At the tie itself stage 2 takes the cheaper end (the simplex ends on a vertex): one
//     side's limit, never a point in between.
//   * A tie of stage 2. Where stage 1's optimal set is a whole face (the error absorbed by some
//     DOFs leaves the other cables a set to choose from), stage 2's min cᵀT jumps where c meets a
//     tie along that face, exactly as the normal LP methods do inside the workspace (the
//     continuity diagnostics of trajectory.py flag both); a strictly convex stage 2 would not.
//   * A tie of the whole lexicographic problem (c constant along a face of stage 1's optimal set,
//     e.g. c = 1 and a symmetric robot): the simplex's vertex decides, and where that face shrinks
//     to its other end the answer jumps; a rule choosing among the optima could move such a jump.
//     taut has none yet (the test counts these separately).
//   Differing wrench_weights move such samples, they do not remove them; max_rate does not bound
//   them either (a relaxed sample is solved on its own limits; rate_exceeded flags its step).
// tests/python/test_trajectory_relax.py measures this: on trajectories of the shipped models
// through an infeasible stretch, every step shrinks in proportion to the sampling (bisected a
// million-fold) except where HiGHS finds the lexicographic optimum itself jumping, never in or out.
//
// Layout as in batch.hpp: A holds k row-major n × m matrices, w k rows of n, t_ref k rows of m
// (t_ref_stride = m) or one row for all (stride 0) or none (null); t_min and t_max one row of m for
// all samples (limits_stride = 0) or k rows (limits_stride = m: per-sample limits, e.g. a minimum
// tension that grows with the cable length); weights m values or null.
// Outputs: status (k), tensions (k × m), free_cables (k × 2, −1 when not r = 2), margin (k),
// rate_exceeded (k), wrench_error (k × n, may be null: A·T − w for RELAXED and HELD, NaN otherwise).
// No allocation. Sizes or wrench_weights that the Solver refuses make every sample INVALID_INPUT.
#pragma once

#include "taut/solver.hpp"
#include "taut/types.hpp"

#include <cstddef>

namespace taut {

struct TrajectoryInput {
    std::ptrdiff_t k = 0;
    int n = 0, m = 0;
    const double* A = nullptr;
    const double* w = nullptr;
    const double* t_min = nullptr;
    const double* t_max = nullptr;
    const double* cost = nullptr;
    const double* weights = nullptr;   // may be null
    const double* t_ref = nullptr;     // may be null
    std::ptrdiff_t t_ref_stride = 0;
    std::ptrdiff_t limits_stride = 0;  // 0: one row of limits for all samples; m: a row per sample
    Method method = Method::AUTO;
    double max_rate = INFINITY;        // N per sample
    int first_free_cables[2] = {-1, -1};  // preferred free cables of the first sample
    Settings settings;
    OnInfeasible on_infeasible = OnInfeasible::FAIL;
    const double* wrench_weights = nullptr;  // RELAX: n values > 0; null means all ones
};

struct TrajectoryOutput {
    int* status;
    double* tensions;
    int* free_cables;
    double* margin;
    unsigned char* rate_exceeded;
    double* wrench_error = nullptr;
};

inline void solve_trajectory(const TrajectoryInput& in, TrajectoryOutput out) noexcept {
    const int n = in.n, m = in.m;
    SolverOptions options;
    options.method = in.method;
    options.settings = in.settings;
    options.on_infeasible = in.on_infeasible;
    if (in.wrench_weights && n >= 1 && n <= kMaxDof) options.wrench_weights = Eigen::Map<const Eigen::VectorXd>(in.wrench_weights, n);
    Solver solver(n, m, in.t_min, in.t_max, in.cost, options);
    Problem& p = solver.problem();
    if (solver.configured()) {  // else its problem holds one cable and every sample is INVALID_INPUT
        if (in.weights) p.weights = Eigen::Map<const Eigen::VectorXd>(in.weights, m);
        if (in.t_ref) p.t_ref.resize(m);
    }
    p.preferred_free_cables[0] = in.first_free_cables[0];
    p.preferred_free_cables[1] = in.first_free_cables[1];
    const bool rate_limited = in.max_rate < INFINITY;
    Result r;
    Tensions previous;  // the previous sample's tensions, when it succeeded
    bool have_previous = false;
    for (std::ptrdiff_t s = 0; s < in.k; ++s) {
        if (!solver.configured()) {
            out.status[s] = static_cast<int>(Status::INVALID_INPUT);
            for (int j = 0; j < m; ++j) out.tensions[s * m + j] = NAN;
            out.free_cables[2 * s] = out.free_cables[2 * s + 1] = -1;
            out.margin[s] = NAN;
            out.rate_exceeded[s] = 0;
            if (out.wrench_error)
                for (int i = 0; i < n; ++i) out.wrench_error[s * n + i] = NAN;
            continue;
        }
        const double* As = in.A + s * n * m;
        for (int i = 0; i < n; ++i)
            for (int j = 0; j < m; ++j) p.A(i, j) = As[i * m + j];
        for (int i = 0; i < n; ++i) p.w[i] = in.w[s * n + i];
        if (in.t_ref)
            for (int j = 0; j < m; ++j) p.t_ref[j] = in.t_ref[s * in.t_ref_stride + j];
        const double* t_min = in.t_min + s * in.limits_stride;
        const double* t_max = in.t_max + s * in.limits_stride;
        if (in.limits_stride)
            for (int j = 0; j < m; ++j) {
                p.t_min[j] = t_min[j];
                p.t_max[j] = t_max[j];
            }
        const bool banded = rate_limited && have_previous;
        bool exceeded = false;
        if (banded) {
            for (int j = 0; j < m; ++j) {
                p.t_min[j] = max_of(t_min[j], previous[j] - in.max_rate);
                p.t_max[j] = min_of(t_max[j], previous[j] + in.max_rate);
            }
            solver.attempt(r);
            for (int j = 0; j < m; ++j) {
                p.t_min[j] = t_min[j];
                p.t_max[j] = t_max[j];
            }
            exceeded = !succeeded(r.status);
        }
        if (!banded || exceeded) {
            solver.attempt(r);
            solver.give_way(r);  // on the sample's own limits
        }
        solver.commit(r);
        // RELAXED and HELD tensions were not solved within the band: whether their step kept it.
        if (exceeded && succeeded(r.status) && !balances(r.status))
            exceeded = (r.tensions - previous).cwiseAbs().maxCoeff() > in.max_rate;
        out.status[s] = static_cast<int>(r.status);
        for (int j = 0; j < m; ++j) out.tensions[s * m + j] = r.tensions[j];
        out.free_cables[2 * s] = r.free_cables[0];
        out.free_cables[2 * s + 1] = r.free_cables[1];
        out.margin[s] = r.margin;
        out.rate_exceeded[s] = exceeded && succeeded(r.status) ? 1 : 0;
        if (out.wrench_error)
            for (int i = 0; i < n; ++i) out.wrench_error[s * n + i] = r.wrench_error.size() == n ? r.wrench_error[i] : NAN;
        // A sample that fails forgets the last tensions too: the next one has no band.
        have_previous = succeeded(r.status);
        if (have_previous) {
            previous = r.tensions;
        } else {
            solver.reset();
        }
    }
}

}  // namespace taut
