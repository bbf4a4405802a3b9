// Solve one pose of the paper's robot (Ouyang & Shang 2016, section 5) from C++.
// The Python twin is solve_one_pose.py; both print the same tensions.
//
// Frame: the cube [0,1]^3 with a winch at each vertex. Platform: a 0.3 x 0.2 x 0.1 m block with a
// cable at each vertex, "straight" pairing (cable i joins the frame vertex and the platform vertex
// in the same octant). Limits 1-540 N; orientation (2, 3, 1) degrees Z-Y-X.
#include <cstdio>

#include "taut/taut.hpp"

int main() {
    const double deg = 3.14159265358979323846 / 180.0;
    // Cable i sits in the octant with bits i = 4X + 2Y + Z (1 = high side), as in
    // models/ouyang-shang-2016.yaml: frame vertex and platform vertex in the same octant.
    auto side = [](int i, int bit) { return (i >> bit) & 1 ? 1.0 : -1.0; };

    taut::Geometry robot;
    robot.kind = taut::PlatformKind::SPATIAL;
    robot.anchors.resize(3, 8);
    robot.attachments.resize(3, 8);
    for (int i = 0; i < 8; ++i) {
        const double sx = side(i, 2), sy = side(i, 1), sz = side(i, 0);
        robot.anchors.col(i) << 0.5 + 0.5 * sx, 0.5 + 0.5 * sy, 0.5 + 0.5 * sz;
        robot.attachments.col(i) << 0.15 * sx, 0.10 * sy, 0.05 * sz;
    }

    taut::Problem problem;
    const Eigen::Vector3d position(0.5, 0.5, 0.5);
    const Eigen::Matrix3d R = taut::rotation_zyx(2 * deg, 3 * deg, 1 * deg);
    if (taut::structure_matrix(robot, position, R, problem.A) >= 0) return 1;
    problem.w.resize(6);
    problem.w << 5.0, 5.5, 5.0, 0.5, 0.4, 0.5;  // Table 1's first wrench, used as w of A·T = w
    problem.t_min.setConstant(8, 1.0);
    problem.t_max.setConstant(8, 540.0);
    problem.cost.setOnes(8);  // minimise the sum of tensions

    const taut::Result result = taut::solve(problem, taut::Method::OUYANG_SHANG);
    std::printf("taut %s, method %s: %s\n", taut::kVersion, taut::method_name(result.method),
                taut::status_message(result.status));
    if (!taut::succeeded(result.status)) return 1;
    for (int i = 0; i < 8; ++i) std::printf("T%d = %.6f N\n", i + 1, result.tensions[i]);
    std::printf("sum = %.6f N, residual = %.1e\n", result.objective, result.residual);
    return 0;
}
