// Problems for the C++ tests: hand-made ones with known answers, the paper's robot, random ones,
// and an independent reference (enumeration of every basic solution) to compare the LP methods with.
#pragma once

#include "taut/taut.hpp"

#include <Eigen/LU>

#include <bitset>
#include <cmath>
#include <cstring>
#include <random>

namespace taut_test {

using namespace taut;

// The same double, bit for bit (any NaN matching any NaN).
inline bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0 || (std::isnan(a) && std::isnan(b)); }

// A 2-DOF point mass with 4 cables to the corners of the unit square, at the centre; limits 1–100 N.
inline Problem square_point_mass(double wx, double wy) {
    Problem p;
    const double s = std::sqrt(0.5);
    p.A.resize(2, 4);
    p.A << -s, s, s, -s,
           -s, -s, s, s;
    p.w.resize(2);
    p.w << wx, wy;
    p.t_min.setConstant(4, 1.0);
    p.t_max.setConstant(4, 100.0);
    p.cost.setOnes(4);
    return p;
}

// The paper's robot (brief §2): frame cube [0, 1]³, platform block 0.3 × 0.2 × 0.1 m, straight
// pairing, limits 1–540 N, orientation (2°, 3°, 1°), sum of tensions.
inline Geometry paper_geometry() {
    Geometry g;
    g.kind = PlatformKind::SPATIAL;
    g.anchors.resize(3, 8);
    g.attachments.resize(3, 8);
    int i = 0;
    for (int a = 0; a < 2; ++a)
        for (int b = 0; b < 2; ++b)
            for (int c = 0; c < 2; ++c, ++i) {
                g.anchors.col(i) << a, b, c;
                g.attachments.col(i) << (a ? 0.15 : -0.15), (b ? 0.1 : -0.1), (c ? 0.05 : -0.05);
            }
    return g;
}

inline Problem paper_robot(double x, double y, double z, const Wrench& w) {
    const Geometry g = paper_geometry();
    const double deg = 3.14159265358979323846 / 180.0;
    Problem p;
    structure_matrix(g, Eigen::Vector3d(x, y, z), rotation_zyx(2 * deg, 3 * deg, 1 * deg), p.A);
    p.w = w;
    p.t_min.setConstant(8, 1.0);
    p.t_max.setConstant(8, 540.0);
    p.cost.setOnes(8);
    return p;
}

inline Wrench table1_wrench() {
    Wrench w(6);
    w << 5.0, 5.5, 5.0, 0.5, 0.4, 0.5;
    return w;
}

// A random problem: Gaussian A, limits in [0, 20] and up to 500 N wider, cost in [−1, 2];
// w = A·T0 with T0 inside the limits (feasible) or, with push > 0, moved by push·‖A‖·t_max along a
// random direction (then almost always infeasible). with_vertex puts half of T0 on its limits.
inline Problem random_problem(std::mt19937& rng, int n, int m, double push = 0.0, bool with_vertex = false) {
    std::normal_distribution<double> normal;
    std::uniform_real_distribution<double> uniform;
    Problem p;
    p.A.resize(n, m);
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < m; ++j) p.A(i, j) = normal(rng);
    p.t_min.resize(m);
    p.t_max.resize(m);
    p.cost.resize(m);
    Tensions T0(m);
    for (int j = 0; j < m; ++j) {
        p.t_min[j] = 20.0 * uniform(rng);
        p.t_max[j] = p.t_min[j] + 1.0 + 500.0 * uniform(rng);
        p.cost[j] = -1.0 + 3.0 * uniform(rng);
        T0[j] = p.t_min[j] + (p.t_max[j] - p.t_min[j]) * uniform(rng);
        if (with_vertex && uniform(rng) < 0.5) T0[j] = uniform(rng) < 0.5 ? p.t_min[j] : p.t_max[j];
    }
    p.w = p.A * T0;
    if (push > 0.0) {
        Wrench d(n);
        for (int i = 0; i < n; ++i) d[i] = normal(rng);
        p.w += d.normalized() * push * p.A.cwiseAbs().sum() * p.t_max.maxCoeff();
    }
    return p;
}

// The LP by brute force: every choice of n basic columns and of a limit for each other cable.
// The optimum of a feasible LP with boxed variables and rank(A) = n is one of these basic solutions.
struct Reference {
    bool feasible = false;
    double objective = INFINITY;
};

inline Reference enumerate_basic_solutions(const Problem& p) {
    const int n = p.n_dof(), m = p.n_cables();
    const double tol = 1e-9 * std::fmax(1.0, std::fmax(p.t_max.cwiseAbs().maxCoeff(), p.t_min.cwiseAbs().maxCoeff()));
    Reference ref;
    for (unsigned subset = 0; subset < (1u << m); ++subset) {
        if (static_cast<int>(std::bitset<kMaxCables>(subset).count()) != n) continue;
        Eigen::MatrixXd B(n, n), N(n, m - n);
        int cols[kMaxCables], b = 0, k = 0;
        for (int j = 0; j < m; ++j) {
            if (subset & (1u << j)) B.col(b++) = p.A.col(j);
            else { N.col(k) = p.A.col(j); cols[k++] = j; }
        }
        const Eigen::FullPivLU<Eigen::MatrixXd> lu(B);
        if (lu.rank() < n) continue;
        for (unsigned sides = 0; sides < (1u << (m - n)); ++sides) {
            Eigen::VectorXd xn(m - n);
            for (int i = 0; i < m - n; ++i) xn[i] = (sides & (1u << i)) ? p.t_max[cols[i]] : p.t_min[cols[i]];
            const Eigen::VectorXd xb = lu.solve(p.w - N * xn);
            bool inside = true;
            double objective = 0.0;
            for (int j = 0, bi = 0, ni = 0; j < m; ++j) {
                const double v = (subset & (1u << j)) ? xb[bi++] : xn[ni++];
                inside = inside && v >= p.t_min[j] - tol && v <= p.t_max[j] + tol;
                objective += p.cost[j] * v;
            }
            if (inside) {
                ref.feasible = true;
                ref.objective = std::fmin(ref.objective, objective);
            }
        }
    }
    return ref;
}

// |a − b| ≤ 1e-9 · max(1, |b|)
inline bool same_objective(double a, double b) { return std::fabs(a - b) <= 1e-9 * std::fmax(1.0, std::fabs(b)); }

// A·T = w (to the solver's residual tolerance) and the limits, exactly.
inline bool balances_within_limits(const Problem& p, const Tensions& T) {
    for (int j = 0; j < p.n_cables(); ++j)
        if (!(T[j] >= p.t_min[j] && T[j] <= p.t_max[j])) return false;
    const double scale = 1.0 + p.w.cwiseAbs().maxCoeff() + (p.A.cwiseAbs() * T.cwiseAbs()).maxCoeff();
    return (p.A * T - p.w).cwiseAbs().maxCoeff() <= kResidualTolerance * scale;
}

}  // namespace taut_test
