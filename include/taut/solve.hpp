// solve(): one entry point for every method. Never throws, never allocates.
//
// Every answer is checked before it is called a success: the tensions must lie within the limits
// (entries off by no more than the feasibility tolerance, i.e. rounding, are set onto the limit)
// and balance the wrench, ‖A·T − w‖∞ ≤ kResidualTolerance · (1 + ‖w‖∞ + max_i Σ_j |A_ij T_j|);
// otherwise the status is NUMERICAL_ERROR. On failure the tensions are NaN.
#pragma once

#include "taut/ouyang_shang.hpp"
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
}

// Tensions from the plane point, then the checks of the header comment.
inline void finish(const Problem& p, const ouyang_shang::Reduced& red, const ouyang_shang::PlanePoint& pt,
                   Result& out) noexcept {
    const int m = p.n_cables();
    if (!succeeded(pt.status)) return fail(pt.status, m, out);
    out.tensions.resize(m);
    // Snap what is off by the solver's tolerance (and the rounding of a point found on the strips
    // widened by it, see ouyang_shang::decide) onto the limit.
    const double snap = 1.001 * red.tolerance;
    for (int j = 0; j < m; ++j) {
        double t = red.tension(j, pt.x, pt.y);
        if (t < p.t_min[j] && t >= p.t_min[j] - snap) t = p.t_min[j];
        if (t > p.t_max[j] && t <= p.t_max[j] + snap) t = p.t_max[j];
        if (!(t >= p.t_min[j] && t <= p.t_max[j])) return fail(Status::NUMERICAL_ERROR, m, out);
        out.tensions[j] = t;
    }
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
    out.status = pt.status;
    out.residual = residual;
    out.objective = p.cost.head(m).dot(out.tensions);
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
            const Status reduced = ouyang_shang::reduce(p, red);
            if (!succeeded(reduced)) return detail::fail(reduced, m, out);
            out.free_cables[0] = red.free_cables[0];
            out.free_cables[1] = red.free_cables[1];
            const ouyang_shang::PlanePoint pt =
                chosen == Method::OUYANG_SHANG ? ouyang_shang::optimum(red, p) : ouyang_shang::theorem1_point(red);
            return detail::finish(p, red, pt, out);
        }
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
