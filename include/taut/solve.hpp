// solve(): one entry point for every method. Never throws, never allocates.
//
// Every answer is checked before it is called a success: the tensions must lie within the limits
// (entries off by no more than the feasibility tolerance, i.e. rounding, are set onto the limit)
// and balance the wrench, ‖A·T − w‖∞ ≤ kResidualTolerance · (1 + ‖w‖∞ + max_i Σ_j |A_ij T_j|);
// otherwise the status is NUMERICAL_ERROR. On failure the tensions are NaN. The check is the
// same for every method (finish_tensions); it also sets Result::margin.
#pragma once

#include "taut/margin.hpp"
#include "taut/ouyang_shang.hpp"
#include "taut/polygon.hpp"
#include "taut/qp.hpp"
#include "taut/types.hpp"

#include <chrono>

namespace taut {

constexpr double kResidualTolerance = 1e-9;

// The method AUTO stands for, for a problem of n DOF and m cables; AUTO itself when none fits.
inline Method resolve_method(Method method, int n, int m) noexcept {
    if (method != Method::AUTO) return method;
    if (m == n + 2) return Method::OUYANG_SHANG;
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

// The checks of the header comment on out.tensions (m values), then status, objective, margin.
inline void finish_tensions(const Problem& p, double tolerance, Status status, Result& out) noexcept {
    const int m = p.n_cables();
    if (!snap_to_limits(p, tolerance, out.tensions)) return fail(Status::NUMERICAL_ERROR, m, out);
    double residual = 0.0, size = 1.0 + p.w.cwiseAbs().maxCoeff();
    for (int i = 0; i < p.n_dof(); ++i) {
        double sum = -p.w[i], magnitude = 0.0;
        for (int j = 0; j < m; ++j) {
            sum += p.A(i, j) * out.tensions[j];
            magnitude += std::fabs(p.A(i, j) * out.tensions[j]);
        }
        residual = max_of(residual, std::fabs(sum));
        size = max_of(size, magnitude);
    }
    if (!(residual <= kResidualTolerance * size)) return fail(Status::NUMERICAL_ERROR, m, out);
    out.status = status;
    out.residual = residual;
    out.objective = p.cost.head(m).dot(out.tensions);
    out.margin = tension_margin(p, out.tensions);
}

// Tensions from the plane point, then the shared checks.
inline void finish(const Problem& p, const ouyang_shang::Reduced& red, const ouyang_shang::PlanePoint& pt,
                   Result& out) noexcept {
    const int m = p.n_cables();
    if (!succeeded(pt.status)) return fail(pt.status, m, out);
    out.tensions.resize(m);
    for (int j = 0; j < m; ++j) out.tensions[j] = red.tension(j, pt.x, pt.y);
    finish_tensions(p, red.tolerance, pt.status, out);
}

// The feasibility tolerance for methods that work on T itself (the plane methods use Reduced's).
inline double tension_tolerance(const Problem& p) noexcept {
    double scale = 1.0;
    for (int j = 0; j < p.n_cables(); ++j) scale = max_of(scale, max_of(std::fabs(p.t_min[j]), std::fabs(p.t_max[j])));
    return ouyang_shang::kFeasibilityTolerance * scale;
}

// min-norm, centroid and max-margin.
inline void solve_smooth(const Problem& p, Method method, Result& out) noexcept {
    const int n = p.n_dof(), m = p.n_cables();
    double d2[kMaxCables], ref[kMaxCables];
    for (int j = 0; j < m; ++j) {
        const double d = p.weights.size() ? p.weights[j] : 1.0;
        d2[j] = d * d;
        ref[j] = p.t_ref.size() ? p.t_ref[j] : 0.0;
    }
    if (m == n + 2) {
        ouyang_shang::Reduced red;
        const Status reduced = ouyang_shang::reduce(p, red, p.preferred_free_cables);
        if (!succeeded(reduced)) return fail(reduced, m, out);
        out.free_cables[0] = red.free_cables[0];
        out.free_cables[1] = red.free_cables[1];
        if (method == Method::MAX_MARGIN) {
            double s_star;
            out.tensions.resize(m);
            const Status s = margin::plane_max_margin(red, p, out.tensions.data(), s_star);
            if (!succeeded(s)) {
                fail(s, m, out);
                if (s == Status::INFEASIBLE) out.margin = s_star;
                return;
            }
            return finish_tensions(p, red.tolerance, s, out);
        }
        FeasiblePolygon poly;
        polygon::build(red, poly);
        if (method == Method::CENTROID) return finish(p, red, polygon::centroid_point(poly), out);
        // A point or a segment is known only to within the polygon's widening (polygon.hpp), which
        // can move a steep cable by more than the tolerance: the QP is exact there. The polygon's
        // own point remains the answer if the QP cannot give one, so the verdict stays the plane's.
        if (poly.kind == PolygonKind::POINT || poly.kind == PolygonKind::SEGMENT) {
            const qp::MinNorm q{&p.A, &p.w, p.t_min.data(), p.t_max.data(), d2, ref};
            out.tensions.resize(m);
            if (qp::min_norm(q, red.tolerance, out.tensions.data()).status == Status::OPTIMAL) {
                finish_tensions(p, red.tolerance, Status::OPTIMAL, out);
                if (succeeded(out.status)) return;
            }
        }
        return finish(p, red, polygon::min_norm_point(red, poly, d2, ref), out);
    }
    if (method == Method::CENTROID) return fail(Status::INVALID_INPUT, m, out);
    const double tolerance = tension_tolerance(p);
    out.tensions.resize(m);
    if (method == Method::MAX_MARGIN) {
        double s_star;
        const Status s = margin::max_margin(p, tolerance, out.tensions.data(), s_star);
        if (!succeeded(s)) {
            fail(s, m, out);
            if (s == Status::INFEASIBLE) out.margin = s_star;
            return;
        }
        return finish_tensions(p, tolerance, s, out);
    }
    const qp::MinNorm q{&p.A, &p.w, p.t_min.data(), p.t_max.data(), d2, ref};
    const qp::Outcome r = qp::min_norm(q, tolerance, out.tensions.data());
    if (!succeeded(r.status)) return fail(r.status, m, out);
    finish_tensions(p, tolerance, r.status, out);
}

}  // namespace detail

// Solves without timing (the batch loop uses this); out.solve_time is left alone.
inline void solve_untimed(const Problem& p, Method method, Result& out) noexcept {
    const int n = p.n_dof(), m = p.n_cables();
    out.free_cables[0] = out.free_cables[1] = -1;
    const Method chosen = resolve_method(method, n, m);
    out.method = chosen;
    if (check_problem(p).error != InputError::NONE) return detail::fail(Status::INVALID_INPUT, m > 0 && m <= kMaxCables ? m : 0, out);
    switch (chosen) {
        case Method::OUYANG_SHANG:
        case Method::FEASIBLE_CENTER: {
            if (m != n + 2) return detail::fail(Status::INVALID_INPUT, m, out);
            ouyang_shang::Reduced red;
            const Status reduced = ouyang_shang::reduce(p, red, p.preferred_free_cables);
            if (!succeeded(reduced)) return detail::fail(reduced, m, out);
            out.free_cables[0] = red.free_cables[0];
            out.free_cables[1] = red.free_cables[1];
            const ouyang_shang::PlanePoint pt =
                chosen == Method::OUYANG_SHANG ? ouyang_shang::optimum(red, p) : ouyang_shang::theorem1_point(red);
            return detail::finish(p, red, pt, out);
        }
        case Method::MIN_NORM:
        case Method::CENTROID:
        case Method::MAX_MARGIN:
            return detail::solve_smooth(p, chosen, out);  // m < n: rank(A) < n, found by the solvers
        default: break;  // AUTO with no method for this size
    }
    detail::fail(Status::INVALID_INPUT, m, out);
}

inline void solve(const Problem& p, Method method, Result& out) noexcept {
    const auto start = std::chrono::steady_clock::now();
    solve_untimed(p, method, out);
    out.solve_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

inline Result solve(const Problem& p, Method method = Method::AUTO) noexcept {
    Result out;
    solve(p, method, out);
    return out;
}

}  // namespace taut
