// Problems for the tests: random feasible ones and the paper's robot (Ouyang & Shang 2016, §5).
#pragma once

#include <random>

#include "taut/taut.hpp"

namespace taut_test {

// A random n × m structure matrix with unit columns, limits in [1, 100] and w = A·T for a T inside
// the limits, so the problem is feasible (sometimes barely, when T lands near a limit).
inline taut::Problem random_problem(std::mt19937& rng, int n, int m) {
    std::normal_distribution<double> normal(0.0, 1.0);
    std::uniform_real_distribution<double> uniform(0.0, 1.0);
    taut::Problem p;
    p.A.resize(n, m);
    for (int j = 0; j < m; ++j) {
        for (int i = 0; i < n; ++i) p.A(i, j) = normal(rng);
        p.A.col(j).normalize();
    }
    p.t_min.resize(m);
    p.t_max.resize(m);
    taut::Tensions T(m);
    for (int j = 0; j < m; ++j) {
        p.t_min[j] = 1.0 + 10.0 * uniform(rng);
        p.t_max[j] = p.t_min[j] + 20.0 + 80.0 * uniform(rng);
        T[j] = p.t_min[j] + (p.t_max[j] - p.t_min[j]) * uniform(rng);
    }
    p.w = p.A * T;
    p.cost.setOnes(m);
    return p;
}

// The paper's robot: frame cube [0,1]^3, platform block 0.3 × 0.2 × 0.1 m, straight pairing.
inline taut::Geometry paper_robot() {
    const int sx[8] = {-1, 1, 1, -1, -1, 1, 1, -1};
    const int sy[8] = {-1, -1, 1, 1, -1, -1, 1, 1};
    const int sz[8] = {-1, -1, -1, -1, 1, 1, 1, 1};
    taut::Geometry g;
    g.kind = taut::PlatformKind::SPATIAL;
    g.anchors.resize(3, 8);
    g.attachments.resize(3, 8);
    for (int i = 0; i < 8; ++i) {
        g.anchors.col(i) << 0.5 + 0.5 * sx[i], 0.5 + 0.5 * sy[i], 0.5 + 0.5 * sz[i];
        g.attachments.col(i) << 0.15 * sx[i], 0.10 * sy[i], 0.05 * sz[i];
    }
    return g;
}

inline taut::Problem paper_problem(double x, double y, double z, const double (&w)[6]) {
    const double deg = 3.14159265358979323846 / 180.0;
    taut::Problem p;
    taut::structure_matrix(paper_robot(), Eigen::Vector3d(x, y, z), taut::rotation_zyx(2 * deg, 3 * deg, 1 * deg), p.A);
    p.w = Eigen::Map<const Eigen::Matrix<double, 6, 1>>(w);
    p.t_min.setConstant(8, 1.0);
    p.t_max.setConstant(8, 540.0);
    p.cost.setOnes(8);
    return p;
}

}  // namespace taut_test
