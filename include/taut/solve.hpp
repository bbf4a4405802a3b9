// solve(): one entry point for every method. Never throws, never allocates.
//
// Every answer is checked before it is called a success: the tensions must lie within the limits
// (entries off by no more than the feasibility tolerance, i.e. rounding, are set onto the limit)
// and balance the wrench, ‖A·T − w‖∞ ≤ kResidualTolerance · max(1 + ‖w‖∞, max_i Σ_j |A_ij T_j|);
// otherwise the status is NUMERICAL_ERROR. On failure the tensions are NaN. The check also sets
// Result::margin.
#pragma once

#include "taut/closed_form.hpp"
#include "taut/interval.hpp"
#include "taut/margin.hpp"
#include "taut/ouyang_shang.hpp"
#include "taut/polygon.hpp"
#include "taut/qp.hpp"
#include "taut/simplex.hpp"
#include "taut/tableau.hpp"
#include "taut/types.hpp"

#include <chrono>

namespace taut {

constexpr double kResidualTolerance = 1e-9;

// The redundancies r = m − n a method handles (AUTO: those it has a method for).
struct RedundancyRange {
    int min, max;
    bool contains(int r) const noexcept { return min <= r && r <= max; }
};

inline RedundancyRange redundancy_range(Method method) noexcept {
    switch (method) {
        case Method::OUYANG_SHANG:
        case Method::FEASIBLE_CENTER: return {2, 2};
        case Method::INTERVAL: return {1, 1};
        case Method::AUTO:
        case Method::SIMPLEX: return {1, kMaxCables - 1};
        case Method::CLOSED_FORM:
        case Method::IMPROVED_CLOSED_FORM:
        case Method::MIN_NORM:
        case Method::MAX_MARGIN: return {0, kMaxCables - 1};
        case Method::CENTROID: return {2, 2};
    }
    return {1, 0};  // handles nothing
}

// The method AUTO stands for, for a problem of n DOF and m cables; AUTO itself when none fits.
// Every choice is exact: r = 1 the interval, r = 2 Ouyang–Shang, r ≥ 3 the simplex.
inline Method resolve_method(Method method, int n, int m) noexcept {
    if (method != Method::AUTO) return method;
    const int r = m - n;
    if (r == 1) return Method::INTERVAL;
    if (r == 2) return Method::OUYANG_SHANG;
    if (r >= 3) return Method::SIMPLEX;
    return Method::AUTO;
}

namespace detail {

inline void fail(Status s, int m, Result& out) noexcept {
    out.status = s;
    out.tensions.setConstant(m, NAN);
    out.objective = NAN;
    out.residual = NAN;
    out.margin = NAN;
}

// The final check every method shares (see the header comment), on the tensions the method left in
// out.tensions: limits, with entries within the tolerance set onto the limit, then the residual.
inline void finish(const Problem& p, const Answer& answer, Result& out) noexcept {
    const int m = p.n_cables();
    if (!succeeded(answer.status)) return fail(answer.status, m, out);
    // Snap what is off by the method's tolerance (and the rounding of a point found on limits
    // widened by it, see ouyang_shang::decide) onto the limit.
    if (!snap_to_limits(p, 1.001 * answer.tolerance, out.tensions)) return fail(Status::NUMERICAL_ERROR, m, out);
    const Balance b = balance(p, out.tensions.data());
    if (!(b.residual <= kResidualTolerance * b.size)) return fail(Status::NUMERICAL_ERROR, m, out);
    out.status = answer.status;
    out.residual = b.residual;
    out.objective = p.cost.head(m).dot(out.tensions);
    out.margin = tension_margin(p, out.tensions);
}

// The tensions of a plane point, handed to finish() with the plane's tolerance.
inline Answer plane_answer(const Problem& p, const ouyang_shang::Reduced& red, const ouyang_shang::PlanePoint& pt,
                           Result& out) noexcept {
    Answer answer;
    answer.status = pt.status;
    answer.tolerance = red.tolerance;
    if (!succeeded(pt.status)) return answer;
    out.tensions.resize(p.n_cables());
    for (int j = 0; j < p.n_cables(); ++j) out.tensions[j] = red.tension(j, pt.x, pt.y);
    return answer;
}

// The reduction to the plane for the r = 2 methods (the caller's preferred free cables kept where
// they can be), recording the free cables in the result.
inline Status reduce_plane(const Problem& p, ouyang_shang::Reduced& red, Result& out) noexcept {
    const Status s = ouyang_shang::reduce(p, red, p.preferred_free_cables);
    if (succeeded(s)) {
        out.free_cables[0] = red.free_cables[0];
        out.free_cables[1] = red.free_cables[1];
    }
    return s;
}

// Ouyang–Shang and its Theorem 1 point: the plane point, then the tensions.
inline Answer plane_method(const Problem& p, bool optimum, Result& out) noexcept {
    Answer answer;
    ouyang_shang::Reduced red;
    answer.status = reduce_plane(p, red, out);
    if (!succeeded(answer.status)) return answer;
    const ouyang_shang::PlanePoint pt = optimum ? ouyang_shang::optimum(red, p) : ouyang_shang::theorem1_point(red);
    return plane_answer(p, red, pt, out);
}

// min-norm, centroid and max-margin (polygon.hpp, qp.hpp, margin.hpp). s_star receives max-margin's
// s*, which the result keeps as its margin even when the problem is infeasible.
inline Answer smooth_method(const Problem& p, Method method, Result& out, double& s_star) noexcept {
    const int n = p.n_dof(), m = p.n_cables();
    double d2[kMaxCables], ref[kMaxCables];
    qp::objective_of(p, d2, ref);
    Answer answer;
    out.tensions.resize(m);
    const qp::MinNorm q{&p.A, &p.w, p.t_min.data(), p.t_max.data(), d2, ref};
    if (m == n + 2) {
        ouyang_shang::Reduced red;
        answer.status = reduce_plane(p, red, out);
        if (!succeeded(answer.status)) return answer;
        answer.tolerance = red.tolerance;
        if (method == Method::MAX_MARGIN) {
            answer.status = margin::plane_max_margin(red, p, out.tensions.data(), s_star);
            return answer;
        }
        FeasiblePolygon poly;
        polygon::build(red, poly);
        if (method == Method::CENTROID) return plane_answer(p, red, polygon::centroid_point(poly), out);
        // A point or a segment is known only to within the polygon's widening (polygon.hpp), which
        // can move a steep cable by more than the tolerance: the QP is exact there. The polygon's
        // own point remains the answer if the QP cannot give one, so the verdict stays the plane's.
        if (poly.kind == PolygonKind::POINT || poly.kind == PolygonKind::SEGMENT) {
            const qp::Outcome o = qp::min_norm(q, red.tolerance, out.tensions.data());
            if (o.status == Status::OPTIMAL) {
                answer.status = Status::OPTIMAL;
                return answer;
            }
        }
        return plane_answer(p, red, polygon::min_norm_point(red, poly, d2, ref), out);
    }
    answer.tolerance = tension_tolerance(p);
    if (method == Method::MAX_MARGIN) {
        answer.status = margin::max_margin(p, answer.tolerance, out.tensions.data(), s_star);
        return answer;
    }
    const qp::Outcome o = qp::min_norm(q, answer.tolerance, out.tensions.data());
    answer.status = o.status;
    answer.iterations = o.iterations;
    return answer;
}

}  // namespace detail

// Solves without timing (the batch loop uses this); out.solve_time is left alone. basis: the
// simplex's warm start in and its final basis out (see simplex.hpp); other methods ignore it.
inline void solve_untimed(const Problem& p, Method method, Result& out, simplex::Basis* basis = nullptr) noexcept {
    const int n = p.n_dof(), m = p.n_cables();
    out.free_cables[0] = out.free_cables[1] = -1;
    const Method chosen = resolve_method(method, n, m);
    out.method = chosen;
    if (check_problem(p).error != InputError::NONE || chosen == Method::AUTO || !redundancy_range(chosen).contains(m - n))
        return detail::fail(Status::INVALID_INPUT, m > 0 && m <= kMaxCables ? m : 0, out);
    Answer answer;
    double s_star = NAN;
    switch (chosen) {
        case Method::OUYANG_SHANG: answer = detail::plane_method(p, true, out); break;
        case Method::FEASIBLE_CENTER: answer = detail::plane_method(p, false, out); break;
        case Method::SIMPLEX: answer = simplex::solve(p, out.tensions, basis); break;
        case Method::INTERVAL: answer = interval::solve(p, out.tensions); break;
        case Method::CLOSED_FORM: answer = closed_form::solve(p, out.tensions); break;
        case Method::IMPROVED_CLOSED_FORM: answer = closed_form::solve_improved(p, out.tensions); break;
        case Method::MIN_NORM:
        case Method::CENTROID:
        case Method::MAX_MARGIN: answer = detail::smooth_method(p, chosen, out, s_star); break;
        case Method::AUTO: break;
    }
    detail::finish(p, answer, out);
    if (chosen == Method::MAX_MARGIN && out.status == Status::INFEASIBLE) out.margin = s_star;
}

inline void solve(const Problem& p, Method method, Result& out, simplex::Basis* basis = nullptr) noexcept {
    const auto start = std::chrono::steady_clock::now();
    solve_untimed(p, method, out, basis);
    out.solve_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

inline Result solve(const Problem& p, Method method = Method::AUTO) noexcept {
    Result out;
    solve(p, method, out);
    return out;
}

}  // namespace taut
