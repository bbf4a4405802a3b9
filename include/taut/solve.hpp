// solve(): one entry point for every method. Never throws, never allocates.
//
// Every answer is checked before it is called a success (the model of types.hpp): the tensions
// must lie within the limits (entries off by no more than τ, i.e. rounding, are set onto the limit;
// the exactness step then re-solves A·T = w on the cables inside their limits if snapping upset it)
// and balance the wrench, ‖A·T − w‖∞ ≤ residual_tolerance · max(1 + ‖w‖∞, max_i Σ_j |A_ij T_j|);
// otherwise the status is NUMERICAL_ERROR. INFEASIBLE needs a Farkas certificate that checks on the
// problem's data; a method's INFEASIBLE without one is checked by the simplex (phase 1 finds a
// certificate or tensions), and when neither checks out the status is ILL_CONDITIONED. On failure
// the tensions are NaN. The check also sets Result::margin and Result::info.
#pragma once

#include "taut/closed_form.hpp"
#include "taut/closest_point.hpp"
#include "taut/interval.hpp"
#include "taut/margin.hpp"
#include "taut/ouyang_shang.hpp"
#include "taut/polygon.hpp"
#include "taut/qp.hpp"
#include "taut/simplex.hpp"
#include "taut/tableau.hpp"
#include "taut/types.hpp"

#include <chrono>
#include <cmath>

namespace taut {

constexpr double kResidualTolerance = Settings().residual_tolerance;  // the default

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
        case Method::AUTO: return {0, kMaxCables - 1};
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
// Every choice is exact: r = 0 the closed form (the unique solution), r = 1 the interval, r = 2
// Ouyang–Shang, r ≥ 3 the simplex.
inline Method resolve_method(Method method, int n, int m) noexcept {
    if (method != Method::AUTO) return method;
    const int r = m - n;
    if (r == 0) return Method::CLOSED_FORM;  // the unique solution, exact
    if (r == 1) return Method::INTERVAL;
    if (r == 2) return Method::OUYANG_SHANG;
    if (r >= 3) return Method::SIMPLEX;
    return Method::AUTO;
}

namespace detail {

inline void fail(Status s, int m, Result& out, Evidence evidence) noexcept {
    out.status = s;
    out.tensions.setConstant(m, NAN);
    out.objective = NAN;
    out.residual = NAN;
    out.margin = NAN;
    out.info.evidence = evidence;
}

// The exactness step of types.hpp: while A·T − w fails the residual check, solve A_F·δ = w − A·T on
// the cables F more than τ inside their limits (the basic solution of complete pivoting, so δ is
// carried by a well-conditioned set of them) and add δ, snapping what lands within τ of a limit.
// False when too few cables are inside, the correction pushes one out, or two rounds do not do.
inline bool make_exact(const Problem& p, const Tolerance& tol, Tensions& T, const Settings& settings) noexcept {
    const int n = p.n_dof(), m = p.n_cables();
    for (int round = 0; round < 3; ++round) {
        const Balance b = balance(p, T.data());
        if (b.within(settings.residual_tolerance)) return true;
        if (round == 2) return false;
        int cable[kMaxCables], count = 0;
        for (int j = 0; j < m; ++j)
            if (T[j] > p.t_min[j] + tol.at(p.t_min[j]) && T[j] < p.t_max[j] - tol.at(p.t_max[j])) cable[count++] = j;
        if (count < n) return false;
        StructureMatrix A_F(n, count);
        Wrench r = p.w;
        for (int c = 0; c < count; ++c) A_F.col(c) = p.A.col(cable[c]);
        for (int j = 0; j < m; ++j) r -= p.A.col(j) * T[j];
        Tableau t;
        if (!eliminate(A_F, r, t, nullptr, nullptr, settings.rank_tolerance)) return false;
        for (int k = 0; k < n; ++k) T[cable[t.basic_of_row[k]]] += t.rhs(k);
        if (!snap_to_limits(p, tol, T)) return false;
    }
    return false;
}

// The final check on the tensions a method left in out.tensions; false (nothing changed but the
// tensions) when they do not check out. on_limits_exactly: Answer's (nothing to snap, margin 0).
inline bool check_tensions(const Problem& p, const Tolerance& tol, Result& out, const Settings& settings,
                           bool on_limits_exactly = false) noexcept {
    const int m = p.n_cables();
    // Snap what is off by τ (and the rounding of a point found on limits widened by it, see
    // ouyang_shang::decide) onto the limit.
    Tolerance snap = tol;
    snap.relative *= 1.001;
    if (!on_limits_exactly && !snap_to_limits(p, snap, out.tensions)) return false;
    Balance b = balance(p, out.tensions.data());
    if (!b.within(settings.residual_tolerance)) {
        if (!make_exact(p, snap, out.tensions, settings)) return false;
        out.info.refined = true;
        b = balance(p, out.tensions.data());
    }
    out.residual = b.residual;
    out.objective = p.cost.head(m).dot(out.tensions);
    out.margin = on_limits_exactly && !out.info.refined ? 0.0 : tension_margin(p, out.tensions);
    out.info.evidence = Evidence::CHECKED_TENSIONS;
    return true;
}

// Methods whose objective is the LP's: the simplex's optimum is theirs too.
inline bool lp_objective(Method m) noexcept {
    return m == Method::OUYANG_SHANG || m == Method::SIMPLEX || m == Method::INTERVAL;
}

// INFEASIBLE, with the Farkas vector y (n values) that certify_infeasible() passed with margin gap.
inline void certified_infeasible(const Problem& p, const double* y, double gap, Result& out) noexcept {
    const int n = p.n_dof();
    fail(Status::INFEASIBLE, p.n_cables(), out, Evidence::FARKAS_CERTIFICATE);
    out.info.certificate_gap = gap;
    out.certificate.resize(n);
    for (int i = 0; i < n; ++i) out.certificate[i] = y[i];
}

// Problem::certificate_hint is taken when its margin (certify_infeasible(), newtons of tension the
// limits lack) exceeds this, relative to size = max(1, |limits|, ‖w‖∞): every T with A·T = w then
// violates some limit by at least margin / m ≥ 1e-6 · size / 16 (Σ_j |g_j| v_j ≥ margin · max_j |g_j|
// for the violations v_j), over 600 times the methods' tolerance τ = 1e-10 · max(S, |limit|) unless
// the scale S of their basic solution exceeds size by as much, so they would all have said
// INFEASIBLE. A pose infeasible by less is left to them.
constexpr double kCertificateHintMargin = 1e-6;

// INFEASIBLE from p.certificate_hint, or else p.second_certificate_hint, when one proves that by
// the margin above; false otherwise.
inline bool infeasible_by_hint(const Problem& p, Result& out, const Settings& settings) noexcept {
    const int n = p.n_dof(), m = p.n_cables();
    const bool first = p.certificate_hint.size() == n, second = p.second_certificate_hint.size() == n;
    if (!first && !second) return false;  // every feasible step of a trajectory: nothing more to do
    double size = max_of(1.0, p.w.cwiseAbs().maxCoeff());
    for (int j = 0; j < m; ++j) size = max_of(size, max_of(std::fabs(p.t_min[j]), std::fabs(p.t_max[j])));
    for (const double* y : {first ? p.certificate_hint.data() : nullptr, second ? p.second_certificate_hint.data() : nullptr}) {
        if (!y) continue;
        const double gap = certify_infeasible(p, y);
        if (!(gap > kCertificateHintMargin * size)) continue;
        certified_infeasible(p, y, gap, out);
        out.info.tolerance = tension_tolerance(p, settings).base();
        return true;
    }
    return false;
}

// INFEASIBLE when the answer's certificate checks out, as it is or sharpened
// (sharpen_certificate); false otherwise.
inline bool certified_by(const Problem& p, const Answer& answer, Result& out) noexcept {
    if (!answer.has_certificate) return false;
    const double gap = certify_infeasible(p, answer.certificate);
    if (gap > 0.0) {
        certified_infeasible(p, answer.certificate, gap, out);
        return true;
    }
    double sharp[kMaxDof];
    const double sharp_gap = sharpen_certificate(p, answer.certificate, sharp);
    if (!(sharp_gap > 0.0)) return false;
    certified_infeasible(p, sharp, sharp_gap, out);
    return true;
}

// A method said INFEASIBLE: the certificate it gave, else the simplex's, must check out.
inline void confirm_infeasible(const Problem& p, const Answer& answer, Method method, Result& out,
                               const Settings& settings) noexcept {
    const int m = p.n_cables();
    if (certified_by(p, answer, out)) return;
    out.info.fallback = true;
    const Answer lp = simplex::solve(p, out.tensions, nullptr, settings);
    out.info.iterations += lp.iterations;
    if (lp.status == Status::INFEASIBLE) {
        if (certified_by(p, lp, out)) return;
        return fail(Status::ILL_CONDITIONED, m, out, Evidence::FAILED_CHECK);
    }
    if (lp.status == Status::OPTIMAL && check_tensions(p, lp.tolerance, out, settings)) {
        // Feasible after all: the method's verdict was wrong. The LP methods share the simplex's
        // objective, so its optimum is their answer; the others could not give theirs.
        if (lp_objective(method)) {
            out.status = Status::OPTIMAL;
            return;
        }
        return fail(Status::NUMERICAL_ERROR, m, out, Evidence::FAILED_CHECK);
    }
    fail(Status::ILL_CONDITIONED, m, out, Evidence::FAILED_CHECK);
}

// The final check every method shares (see the header comment).
inline void finish(const Problem& p, const Answer& answer, Method method, Result& out, const Settings& settings) noexcept {
    const int m = p.n_cables();
    out.info.iterations = answer.iterations;
    out.info.smallest_pivot = answer.smallest_pivot;
    out.info.tolerance = answer.tolerance.base();
    if (answer.status == Status::INFEASIBLE) return confirm_infeasible(p, answer, method, out, settings);
    if (!succeeded(answer.status))
        return fail(answer.status, m, out,
                    answer.status == Status::RANK_DEFICIENT ? Evidence::RANK_TEST
                    : answer.status == Status::INVALID_INPUT ? Evidence::INPUT_CHECK
                                                             : Evidence::METHOD);
    if (!check_tensions(p, answer.tolerance, out, settings, answer.on_limits_exactly)) {
        // A heuristic's answer that does not check out is a miss like any other.
        const bool heuristic = method == Method::CLOSED_FORM || method == Method::IMPROVED_CLOSED_FORM;
        return fail(heuristic ? Status::METHOD_FAILED : Status::NUMERICAL_ERROR, m, out, Evidence::FAILED_CHECK);
    }
    out.status = answer.status;
}

// The tensions of a plane point, handed to finish() with the plane's tolerance; for an empty plane,
// its Fourier–Motzkin certificate.
inline Answer plane_answer(const Problem& p, const ouyang_shang::Reduced& red, const ouyang_shang::PlanePoint& pt,
                           Result& out) noexcept {
    Answer answer;
    answer.status = pt.status;
    answer.tolerance = red.tolerance;
    if (pt.status == Status::INFEASIBLE) answer.has_certificate = ouyang_shang::certificate(red, p, pt, answer.certificate);
    if (!succeeded(pt.status)) return answer;
    out.tensions.resize(p.n_cables());
    red.tensions(p, pt.x, pt.y, out.tensions.data());
    return answer;
}

// The reduction to the plane for the r = 2 methods (the caller's preferred free cables kept where
// they can be), recording the free cables in the result. hint, next and factors: Ouyang–Shang's warm
// start (ouyang_shang::reduce), or null.
inline Status reduce_plane(const Problem& p, ouyang_shang::Reduced& red, Result& out, const Settings& settings,
                           double& smallest_pivot, const PlaneWarmStart* hint = nullptr,
                           PlaneWarmStart* next = nullptr, ouyang_shang::WarmFactors* factors = nullptr) noexcept {
    const Status s = ouyang_shang::reduce(p, red, p.preferred_free_cables, settings, &smallest_pivot, hint, next, factors);
    if (succeeded(s)) {
        out.free_cables[0] = red.free_cables[0];
        out.free_cables[1] = red.free_cables[1];
    }
    return s;
}

// Ouyang–Shang and its Theorem 1 point: the plane point, then the tensions. Ouyang–Shang starts from
// p.plane_warm_start and leaves the next one in out.plane_warm_start (types.hpp, PlaneWarmStart).
// factors: the Solver's WarmFactors (ouyang_shang.hpp), or null.
inline Answer plane_method(const Problem& p, bool optimum, Result& out, const Settings& settings,
                           ouyang_shang::WarmFactors* factors = nullptr) noexcept {
    const PlaneWarmStart& hint = p.plane_warm_start;
    PlaneWarmStart* next = optimum ? &out.plane_warm_start : nullptr;
    const int n = p.n_dof(), m = p.n_cables();
    // The previous vertex as an LP basis (ouyang_shang::basis_vertex), when the preferred free
    // cables (if any) are the two outside the warm start's pivot order; the plane's free cables and
    // the warm start stay those of the hint.
    int outside[2];
    const int f0 = p.preferred_free_cables[0], f1 = p.preferred_free_cables[1];
    if (optimum && hint.has_vertex() && ouyang_shang::detail::cables_outside(hint, n, m, outside) &&
        (f0 < 0 || (f0 == outside[0] && f1 == outside[1]) || (f0 == outside[1] && f1 == outside[0]))) {
        Answer answer;
        out.tensions.resize(m);
        int row_order[kMaxDof];
        if (ouyang_shang::basis_vertex(p, hint, settings, out.tensions.data(), answer.smallest_pivot, answer.tolerance,
                                       row_order, factors)) {
            answer.status = Status::OPTIMAL;
            answer.on_limits_exactly = true;  // T_B more than τ inside its limits, T_i and T_j on theirs
            out.free_cables[0] = outside[0];
            out.free_cables[1] = outside[1];
            *next = hint;
            for (int k = 0; k < n; ++k) next->row_order[k] = row_order[k];
            return answer;
        }
    }
    ouyang_shang::Reduced red;
    double pivot = NAN;
    const Status reduced = optimum ? reduce_plane(p, red, out, settings, pivot, &hint, next, factors)
                                   : reduce_plane(p, red, out, settings, pivot);
    if (!succeeded(reduced)) {
        Answer failed;
        failed.status = reduced;
        return failed;
    }
    const ouyang_shang::PlanePoint pt =
        optimum ? ouyang_shang::optimum(red, p, &hint, next) : ouyang_shang::theorem1_point(red);
    if (pt.degenerate) {
        // More lines through the vertex than its two: the plane holds those two on their limits and
        // computes the rest, with the reduction's rounding (cond(A)·ε of the tensions), which on a
        // cable that carries the cost and whose line also passes there costs the objective more than
        // the LP's rounding. The simplex's basis holds its nonbasic cables on their limits exactly.
        Answer exact = simplex::solve(p, out.tensions, nullptr, settings);
        if (exact.status == Status::OPTIMAL) {
            exact.smallest_pivot = pivot;
            return exact;
        }
    }
    Answer answer = plane_answer(p, red, pt, out);
    answer.smallest_pivot = pivot;
    return answer;
}

// min-norm, centroid and max-margin (polygon.hpp, qp.hpp, margin.hpp). s_star receives max-margin's
// s*, which the result keeps as its margin even when the problem is infeasible.
inline Answer smooth_method(const Problem& p, Method method, Result& out, double& s_star, const Settings& settings,
                            qp::ActiveSet* active_set = nullptr) noexcept {
    const int n = p.n_dof(), m = p.n_cables();
    double d2[kMaxCables], ref[kMaxCables];
    qp::objective_of(p, d2, ref);
    Answer answer;
    out.tensions.resize(m);
    const qp::MinNorm q{&p.A, &p.w, p.t_min.data(), p.t_max.data(), d2, ref};
    // r = 0: A·T = w has one solution, every objective's optimum. The closed form gives it as AUTO
    // does (OPTIMAL, or INFEASIBLE with a certificate), its tolerance at the scale of the solution,
    // where the QP's, at the lower limits' scale, refused the rounding of tensions near 1e11 N.
    if (m == n && method == Method::MIN_NORM) return closed_form::solve(p, out.tensions);
    if (m == n + 2) {
        ouyang_shang::Reduced red;
        double pivot = NAN;
        answer.status = reduce_plane(p, red, out, settings, pivot);
        if (!succeeded(answer.status)) return answer;
        if (method == Method::MAX_MARGIN) {
            answer = margin::plane_max_margin(red, p, out.tensions.data(), s_star, settings);
            answer.smallest_pivot = pivot;
            return answer;
        }
        // min-norm by the QP on the problem itself (exact at any scale), with the plane's tolerance.
        const auto by_qp = [&]() noexcept {
            Answer exact;
            const qp::Outcome o = qp::min_norm(q, red.tolerance, out.tensions.data(), nullptr, settings);
            exact.status = o.status;
            exact.tolerance = red.tolerance;
            exact.iterations = o.iterations;
            exact.smallest_pivot = pivot;
            return exact;
        };
        if (method == Method::MIN_NORM) {
            // The closest point on the plane (closest_point.hpp); a point far out (a limit of 1e12 N
            // for "none") has lost the digits of its small tensions: the QP, exact at any scale.
            const closest_point::Closest c = closest_point::min_norm(red, d2, ref);
            const double far = simplex::kFarBound * red.tolerance.scale;
            if (c.point.status == Status::OPTIMAL && (std::fabs(c.point.x) > far || std::fabs(c.point.y) > far))
                return by_qp();
            // Where more lines meet than are active, the reduction's rounding can move the corner: the
            // QP, keeping the plane's answer if it gives none.
            if (c.point.status == Status::OPTIMAL && c.degenerate) {
                const Answer exact = by_qp();
                if (exact.status == Status::OPTIMAL) return exact;
            }
            if (c.point.status == Status::OPTIMAL || c.point.status == Status::INFEASIBLE) {
                answer.status = c.point.status;
                answer.tolerance = red.tolerance;
                answer.iterations = c.steps;
                answer.smallest_pivot = pivot;
                if (c.point.status == Status::INFEASIBLE)
                    answer.has_certificate = closest_point::certificate(red, p, c.weights, answer.certificate);
                else
                    red.tensions(p, c.point.x, c.point.y, out.tensions.data());
                return answer;
            }
            // A set that exists only within rounding: on the clipped polygon, below.
        }
        FeasiblePolygon poly;
        polygon::build(red, poly);
        if (method == Method::CENTROID) {
            answer = plane_answer(p, red, polygon::centroid_point(poly), out);
            answer.smallest_pivot = pivot;
            // A segment's centroid from its ends' exact tensions where they have them (polygon.hpp).
            if (poly.kind == PolygonKind::SEGMENT && succeeded(answer.status)) {
                Tensions exact;
                if (polygon::centroid_tensions(p, red, poly, exact)) out.tensions = exact;
            }
            return answer;
        }
        // A polygon reaching far out (a limit of 1e12 N for "none") loses the digits of its small
        // tensions in the clipping: the QP, exact at any scale, finds min-norm there.
        double reach = 0.0;
        for (int k = 0; k < poly.count; ++k) reach = max_of(reach, max_of(std::fabs(poly.x[k]), std::fabs(poly.y[k])));
        if (reach > simplex::kFarBound * red.tolerance.scale) return by_qp();
        // A point or a segment is known only to within the polygon's widening (polygon.hpp), which
        // can move a steep cable by more than the tolerance: the QP is exact there. The polygon's
        // own point remains the answer if the QP cannot give one, so the verdict stays the plane's.
        if (poly.kind == PolygonKind::POINT || poly.kind == PolygonKind::SEGMENT) {
            const Answer exact = by_qp();
            if (exact.status == Status::OPTIMAL) return exact;
        }
        const ouyang_shang::PlanePoint pt = polygon::min_norm_point(red, poly, d2, ref);
        // A polygon reaching far out (a limit of 1e12 N for "none") has vertices whose rounding can
        // exceed τ near the small ones: then the QP, which is exact at any scale.
        if (pt.status == Status::OPTIMAL && !red.contains(pt.x, pt.y)) return by_qp();
        answer = plane_answer(p, red, pt, out);
        answer.smallest_pivot = pivot;
        return answer;
    }
    if (method == Method::MAX_MARGIN) return margin::max_margin(p, out.tensions.data(), s_star, settings);
    answer.tolerance = tension_tolerance(p, settings);
    const qp::Outcome o = qp::min_norm(q, answer.tolerance, out.tensions.data(), active_set, settings);
    answer.status = o.status;
    answer.iterations = o.iterations;
    return answer;
}

}  // namespace detail

// Solves without timing (the batch loop uses this); out.solve_time is left alone. basis: the
// simplex's warm start in and its final basis out (see simplex.hpp); active_set: the QP's (min-norm
// with r ≠ 2, see qp.hpp); other methods ignore them.
namespace detail {

// solve_untimed() with the input check already done: valid_input is check_problem(p) passing (a
// batch whose items share everything but A and w makes it of check_shared() once and check_pose()
// per item). factors: Ouyang–Shang's WarmFactors (ouyang_shang.hpp), kept by a Solver, or null.
inline void solve_checked(const Problem& p, bool valid_input, Method method, Result& out, simplex::Basis* basis,
                          const Settings& settings, qp::ActiveSet* active_set,
                          ouyang_shang::WarmFactors* factors = nullptr) noexcept {
    const int n = p.n_dof(), m = p.n_cables();
    out.free_cables[0] = out.free_cables[1] = -1;
    out.plane_warm_start = PlaneWarmStart();
    out.certificate.resize(0);
    out.info = Info();
    const Method chosen = resolve_method(method, n, m);
    out.method = chosen;
    if (!valid_input || chosen == Method::AUTO || !redundancy_range(chosen).contains(m - n))
        return detail::fail(Status::INVALID_INPUT, m > 0 && m <= kMaxCables ? m : 0, out, Evidence::INPUT_CHECK);
    // Max-margin reports s* at an infeasible pose too, which the hint cannot give.
    if (chosen != Method::MAX_MARGIN && detail::infeasible_by_hint(p, out, settings)) {
        if (active_set) active_set->m = 0;
        return;
    }
    Answer answer;
    double s_star = NAN;
    switch (chosen) {
        case Method::OUYANG_SHANG: answer = detail::plane_method(p, true, out, settings, factors); break;
        case Method::FEASIBLE_CENTER: answer = detail::plane_method(p, false, out, settings); break;
        case Method::SIMPLEX: answer = simplex::solve(p, out.tensions, basis, settings); break;
        case Method::INTERVAL: answer = interval::solve(p, out.tensions, settings); break;
        case Method::CLOSED_FORM: answer = closed_form::solve(p, out.tensions); break;
        case Method::IMPROVED_CLOSED_FORM: answer = closed_form::solve_improved(p, out.tensions); break;
        case Method::MIN_NORM:
        case Method::CENTROID:
        case Method::MAX_MARGIN: answer = detail::smooth_method(p, chosen, out, s_star, settings, active_set); break;
        case Method::AUTO: break;
    }
    detail::finish(p, answer, chosen, out, settings);
    if (chosen == Method::MAX_MARGIN && out.status == Status::INFEASIBLE) out.margin = s_star;
    if (active_set && !succeeded(out.status)) active_set->m = 0;
}

}  // namespace detail

inline void solve_untimed(const Problem& p, Method method, Result& out, simplex::Basis* basis = nullptr,
                          const Settings& settings = Settings(), qp::ActiveSet* active_set = nullptr,
                          ouyang_shang::WarmFactors* factors = nullptr) noexcept {
    detail::solve_checked(p, check_problem(p).error == InputError::NONE && settings_valid(settings), method, out, basis,
                          settings, active_set,
                          factors);
}

inline void solve(const Problem& p, Method method, Result& out, simplex::Basis* basis = nullptr,
                  const Settings& settings = Settings()) noexcept {
    const auto start = std::chrono::steady_clock::now();
    solve_untimed(p, method, out, basis, settings);
    out.solve_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

inline Result solve(const Problem& p, Method method = Method::AUTO, const Settings& settings = Settings()) noexcept {
    Result out;
    solve(p, method, out, nullptr, settings);
    return out;
}

}  // namespace taut
