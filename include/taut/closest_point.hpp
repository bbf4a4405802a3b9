// Min-norm for two redundant cables (r = 2) straight from the strips of ouyang_shang::reduce, without
// building the polygon: the point of a convex polygon closest to the unconstrained minimiser.
//
// On the plane, T_j = g_j + n_j·p with n_j = (a_j, b_j) and p = (x, y), and the objective of types.hpp is
//     q(p) = ½ Σ_j d_j² (g_j − ref_j + n_j·p)² = ½ |R (p − u)|² + const,
// a least-squares problem in the rows d_j n_j: R (2 × 2, upper triangular, RᵀR = H = Σ_j d_j² n_j n_jᵀ)
// and u, the unconstrained minimiser, come from Gram–Schmidt on its two columns, never from H, so u is
// as accurate as cond(D·N) allows rather than its square. The free cables' rows are d·(1, 0) and
// d·(0, 1), so N has full column rank for every reduction and H is positive definite: min-norm on the
// plane is never unbounded (rank(A) < n is RANK_DEFICIENT before the plane exists).
//
// In v = R(p − u) the objective is ½|v|², and strip j reads  lo_j − n_j·u ≤ m_j·v ≤ hi_j − n_j·u  with
// m_j = R⁻ᵀ n_j; each side's offset is the tension's distance from that limit at u, and g·v − h for a side
// g·v ≤ h is the tension's excess over its limit, in newtons. So the answer is the point closest to the
// origin of a convex polygon given by 2m half-planes, found by the dual active-set method of Goldfarb &
// Idnani (qp.hpp) in two dimensions, where it is short: at most two sides are active (two independent
// normals fix v), each step is O(m), and a few steps do.
//   * W = ∅, v = 0 (u itself). While some side p outside W is violated (by more than kAddTolerance·τ),
//     move towards it: the primal direction z is −g_p projected on the lines of W (z = 0 when W fixes v
//     or g_p is parallel to W's side), the dual one r solves G_W r = g_p (g_p's component in W's
//     normals). The full step g_p·v = h_p adds p; a multiplier of W reaching zero first (u_j − t·r_j)
//     drops j and the step goes on. After each full step v and the multipliers are recomputed from W,
//     so rounding does not accumulate.
//   * z = 0 and no r_j > 0: g_p = Σ_W r_j g_j with r_j ≤ 0 and h_p − Σ r_j h_j = −(p's violation) < 0,
//     so the sides p and W, with weights 1 and −r_j, have no common point: a Farkas certificate on the
//     plane. Its weights give the cables' μ (Σ_j μ_j n_j = 0), and y = A_B⁻ᵀ μ_B is one for A·T = w
//     (certificate()), as for the Fourier–Motzkin pairs of ouyang_shang::certificate.
// Every full step raises ½|v|² (the dual objective) strictly, so no active set repeats.
//
// Tolerances (types.hpp). Active sides hold with equality, so the answer's active cables are on their
// limits up to rounding; a side is added only when violated by more than kAddTolerance·τ, so the others
// are within that of their limits, which the final check snaps onto. Parallel means
// |g_p × g_k| ≤ kParallelTolerance·|g_p|·|g_k| (ouyang_shang.hpp). Feasibility is the plane methods'
// (ouyang_shang::decide): INFEASIBLE only when the conflicting sides still conflict widened by their τ
// (by more than 10⁻³·τ); otherwise, or when the point found fails Reduced::contains, or the steps run
// past kMaxSteps, the status is NOT_RUN and the caller decides on the clipped polygon (polygon.hpp):
// a set that exists only within rounding.
// A third side within kDegenerateSlack·S of its limit at the answer (S the tension scale) means several
// lines meet there: the polygon may be a point or a sliver that rounding in the reduction has moved by
// more than the final check's tolerance on the objective. The answer is then flagged `degenerate`, and
// the caller asks the QP on the problem itself (qp.hpp), which is exact at any scale, keeping this
// answer if the QP gives none.
#pragma once

#include "taut/ouyang_shang.hpp"
#include "taut/types.hpp"

#include <cmath>

namespace taut {
namespace closest_point {

constexpr double kAddTolerance = 1e-3;  // a side violated by less than this · τ is not added
constexpr int kMaxSteps = 64;           // beyond these (rounding in a degenerate corner): NOT_RUN
constexpr double kDegenerateSlack = 1e-6;  // · S: a third side this near the answer makes it degenerate

struct Closest {
    ouyang_shang::PlanePoint point;  // OPTIMAL, INFEASIBLE, or NOT_RUN (header comment)
    int steps = 0;                   // full and partial steps
    bool degenerate = false;         // OPTIMAL at a point where more sides meet than are active
    double weights[kMaxCables];      // INFEASIBLE: μ_j (+ on an upper side, − on a lower one), Σ_j μ_j n_j = 0
};

// The minimiser of ½ Σ_j d2_j (T_j − ref_j)² on the plane (header comment). d2 (the squared weights d_j²)
// and ref point at red.m values.
inline Closest min_norm(const ouyang_shang::Reduced& red, const double* d2, const double* ref) noexcept {
    const int m = red.m;
    Closest out;
    out.point.status = Status::NOT_RUN;
    // Gram–Schmidt on the columns c1 = d·a, c2 = d·b of  min |c1·x + c2·y + r|²,  r = d·(g − ref).
    double c1[kMaxCables], c2[kMaxCables], r[kMaxCables];
    double s11 = 0.0, s12 = 0.0, s1r = 0.0;
    for (int j = 0; j < m; ++j) {
        const double root = std::sqrt(d2[j]);
        c1[j] = root * red.a[j];
        c2[j] = root * red.b[j];
        r[j] = root * (red.g[j] - ref[j]);
        s11 += c1[j] * c1[j];
        s12 += c1[j] * c2[j];
        s1r += c1[j] * r[j];
    }
    const double r11 = std::sqrt(s11), r12 = s12 / r11, beta1 = s1r / r11;
    const double along_c1 = s12 / s11;
    double s22 = 0.0, s2r = 0.0;
    for (int j = 0; j < m; ++j) {
        const double rest = c2[j] - along_c1 * c1[j];  // c2 orthogonalised against c1
        s22 += rest * rest;
        s2r += rest * r[j];
    }
    const double r22 = std::sqrt(s22), beta2 = s2r / r22;
    const double uy = -beta2 / r22, ux = (-beta1 - r12 * uy) / r11;
    if (!(std::isfinite(ux) && std::isfinite(uy))) return out;
    // Side s = 2j (lower) or 2j + 1 (upper) of strip j:  g_s·v ≤ h_s,  g = ∓m_j.
    double mx[kMaxCables], my[kMaxCables], below[kMaxCables], above[kMaxCables];
    for (int j = 0; j < m; ++j) {
        const double at_u = red.a[j] * ux + red.b[j] * uy;
        below[j] = red.lo[j] - at_u;
        above[j] = red.hi[j] - at_u;
        mx[j] = red.a[j] / r11;
        my[j] = (red.b[j] - r12 * mx[j]) / r22;
    }
    const auto gx = [&](int s) { return s & 1 ? mx[s >> 1] : -mx[s >> 1]; };
    const auto gy = [&](int s) { return s & 1 ? my[s >> 1] : -my[s >> 1]; };
    const auto h = [&](int s) { return s & 1 ? above[s >> 1] : -below[s >> 1]; };
    const auto tau = [&](int s) { return s & 1 ? red.tol_hi[s >> 1] : red.tol_low; };
    int active[2];
    double u[2];
    int count = 0;
    double vx = 0.0, vy = 0.0;
    // v and the multipliers from the active sides alone (v = −Σ u_k g_k, g_k·v = h_k).
    const auto from_active = [&]() {
        if (count == 1) {
            const int s = active[0];
            const double scale = h(s) / (gx(s) * gx(s) + gy(s) * gy(s));
            vx = scale * gx(s); vy = scale * gy(s);
            u[0] = max_of(0.0, -scale);
        } else {
            const int s = active[0], k = active[1];
            const double det = gx(s) * gy(k) - gy(s) * gx(k);
            vx = (h(s) * gy(k) - h(k) * gy(s)) / det;
            vy = (gx(s) * h(k) - gx(k) * h(s)) / det;
            u[0] = max_of(0.0, (vy * gx(k) - vx * gy(k)) / det);
            u[1] = max_of(0.0, (vx * gy(s) - vy * gx(s)) / det);
        }
    };
    double nearest = INFINITY;  // the smallest slack of a side outside W, newtons
    while (true) {
        // The most violated side outside W.
        int p = -1;
        double violation = 0.0;
        nearest = INFINITY;
        for (int j = 0; j < m; ++j) {
            const double t = mx[j] * vx + my[j] * vy;
            const double over = t - above[j], under = below[j] - t;
            const bool held = (count > 0 && active[0] >> 1 == j) || (count > 1 && active[1] >> 1 == j);
            if (held) continue;
            nearest = min_of(nearest, -max_of(over, under));
            if (over > kAddTolerance * red.tol_hi[j] && over > violation) { violation = over; p = 2 * j + 1; }
            if (under > kAddTolerance * red.tol_low && under > violation) { violation = under; p = 2 * j; }
        }
        if (p < 0) break;
        double u_p = 0.0;
        while (true) {
            if (++out.steps > kMaxSteps) return out;
            const double px = gx(p), py = gy(p);
            double zx = 0.0, zy = 0.0, dual[2] = {0.0, 0.0};
            if (count == 0) {
                zx = -px; zy = -py;
            } else if (count == 1) {
                const int k = active[0];
                const double kx = gx(k), ky = gy(k), kk = kx * kx + ky * ky;
                dual[0] = (px * kx + py * ky) / kk;
                const bool parallel = std::fabs(px * ky - py * kx) <=
                                      ouyang_shang::kParallelTolerance * std::sqrt((px * px + py * py) * kk);
                if (!parallel) { zx = dual[0] * kx - px; zy = dual[0] * ky - py; }
            } else {
                const int s = active[0], k = active[1];
                const double det = gx(s) * gy(k) - gy(s) * gx(k);
                dual[0] = (px * gy(k) - py * gx(k)) / det;
                dual[1] = (gx(s) * py - gy(s) * px) / det;
            }
            const double zz = zx * zx + zy * zy;  // −g_p·z
            const double full = zz > 0.0 ? violation / zz : INFINITY;
            double partial = INFINITY;
            int blocking = -1;
            for (int c = 0; c < count; ++c)
                if (dual[c] > 0.0 && u[c] / dual[c] < partial) { partial = u[c] / dual[c]; blocking = c; }
            if (!(full < INFINITY) && !(partial < INFINITY)) {
                // No common point of p and W: infeasible if they conflict still, widened by their τ.
                double widened = tau(p) - violation;
                for (int c = 0; c < count; ++c) widened -= dual[c] * tau(active[c]);
                if (!(widened < -1e-3 * red.tolerance.base())) return out;
                for (int j = 0; j < m; ++j) out.weights[j] = 0.0;
                out.weights[p >> 1] += p & 1 ? 1.0 : -1.0;
                for (int c = 0; c < count; ++c) out.weights[active[c] >> 1] -= active[c] & 1 ? dual[c] : -dual[c];
                out.point = {Status::INFEASIBLE, NAN, NAN};
                return out;
            }
            const double t = min_of(full, partial);
            if (zz > 0.0) { vx += t * zx; vy += t * zy; violation -= t * zz; }
            for (int c = 0; c < count; ++c) u[c] -= t * dual[c];
            u_p += t;
            if (full <= partial) {
                active[count] = p;
                u[count] = u_p;
                ++count;
                from_active();
                break;
            }
            if (blocking == 0) { active[0] = active[1]; u[0] = u[1]; }
            --count;
        }
    }
    // p = u + R⁻¹ v.
    const double dy = vy / r22, dx = (vx - r12 * dy) / r11;
    const double x = ux + dx, y = uy + dy;
    if (red.contains(x, y)) out.point = {Status::OPTIMAL, x, y};
    out.degenerate = count > 0 && nearest <= kDegenerateSlack * red.tolerance.scale;
    return out;
}

// The Farkas certificate y (n values) of a plane whose sides conflict, from their weights μ (Closest):
// A_Bᵀ y = μ_B on the basic cables, so that Aᵀy = μ (header comment). False when A_B is singular.
inline bool certificate(const ouyang_shang::Reduced& red, const Problem& p, const double* weights, double* y) noexcept {
    return ouyang_shang::basic_multipliers(red, p, weights, y);
}

}  // namespace closest_point
}  // namespace taut
