// Workspace sweeps on robots whose workspaces are known by hand; evaluate_pose() is checked to run
// without the heap (Eigen's guard: heap_guard.hpp).
#include <gtest/gtest.h>

#include "heap_guard.hpp"
#include "problems.hpp"
#include "taut/taut.hpp"

#include <vector>

using namespace taut;
using taut_test::paper_geometry;

namespace {

// A point mass in the x-y plane, 4 cables to the corners of the unit square, limits 1–100 N.
// Its wrench-closure workspace is the open square: a point mass has closure exactly where it lies
// strictly inside the convex hull of the anchors.
struct SquareRobot {
    WorkspaceQuery query;
    std::vector<double> rotations;
    std::vector<double> wrenches;

    // wrenches: q × s × 2 values, for q orientations (a point mass ignores them)
    SquareRobot(int q, std::vector<double> w) : rotations(9 * q, 0.0), wrenches(std::move(w)) {
        query.geometry.kind = PlatformKind::POINT_2D;
        query.geometry.anchors.resize(3, 4);
        query.geometry.anchors << 0, 1, 1, 0,
                                  0, 0, 1, 1,
                                  0, 0, 0, 0;
        query.geometry.attachments.setZero(3, 4);
        query.t_min.setConstant(4, 1.0);
        query.t_max.setConstant(4, 100.0);
        for (int o = 0; o < q; ++o) rotations[9 * o] = rotations[9 * o + 4] = rotations[9 * o + 8] = 1.0;
        query.n_orientations = q;
        query.rotations = rotations.data();
        query.n_wrenches = q ? static_cast<int>(wrenches.size()) / (2 * q) : 0;
        query.wrenches = wrenches.data();
    }

    PoseVerdict at(double x, double y) const {
        WorkspaceScratch scratch;
        prepare_scratch(query, scratch);
        return evaluate_pose(query, Eigen::Vector3d(x, y, 0.0), scratch);
    }
};

}  // namespace

TEST(Workspace, ClosureIsTheOpenSquareForAPointMass) {
    SquareRobot robot(1, {});
    robot.query.closure = true;
    for (double x : {0.01, 0.3, 0.5, 0.99})
        for (double y : {0.02, 0.5, 0.97}) {
            const PoseVerdict v = robot.at(x, y);
            EXPECT_TRUE(v.closure()) << x << ", " << y << ": rho = " << v.closure_ratio;
        }
    for (double x : {-0.5, 1.2, 3.0})
        for (double y : {-0.1, 0.5, 1.5}) {
            const PoseVerdict v = robot.at(x, y);
            EXPECT_FALSE(v.closure()) << x << ", " << y << ": rho = " << v.closure_ratio;
            EXPECT_EQ(v.closure_ratio, 0.0) << x << ", " << y;  // only T = 0 is in the LP's reach
        }
    // On an edge the two cables of that edge are collinear and nothing pulls outwards: rho = 0.
    EXPECT_FALSE(robot.at(0.5, 0.0).closure());
    EXPECT_LE(robot.at(0.5, 0.0).closure_ratio, 1e-12);
    EXPECT_FALSE(robot.at(1.0, 0.4).closure());
    // At the centre equal tensions balance: the best ratio min T / max T is 1.
    EXPECT_NEAR(robot.at(0.5, 0.5).closure_ratio, 1.0, 1e-12);
    EXPECT_EQ(robot.at(0.5, 0.5).status, Status::NOT_RUN);  // no wrenches: feasibility not asked
}

TEST(Workspace, ClosureRatioIsTheBestTensionRatio) {
    // Against the definition: scan the null space, normalised by T_3 + T_4 = 1, finely.
    SquareRobot robot(1, {});
    robot.query.closure = true;
    const double x = 0.25, y = 0.4;
    StructureMatrix A;
    ASSERT_LT(structure_matrix(robot.query.geometry, Eigen::Vector3d(x, y, 0), Eigen::Matrix3d::Identity(), A), 0);
    // Null space of the 2 × 4 matrix: T = N·(s, 1 − s) with N from the last two columns free.
    Eigen::Matrix2d A1 = A.leftCols(2);
    Eigen::Matrix2d B = A.rightCols(2);
    Eigen::Matrix2d K = -A1.inverse() * B;  // T_basic = K·(T_3, T_4)
    double best = -INFINITY;
    for (int i = 0; i <= 200000; ++i) {
        const double s = i / 200000.0;
        Eigen::Vector4d T;
        T << K * Eigen::Vector2d(s, 1 - s), s, 1 - s;
        best = std::max(best, T.minCoeff() / T.maxCoeff());
    }
    // The scan's step is 5e-6 and the ratio's slope is O(1): the exact value is at least the scan's.
    EXPECT_GE(robot.at(x, y).closure_ratio, best - 1e-12);
    EXPECT_NEAR(robot.at(x, y).closure_ratio, best, 1e-4);
    EXPECT_GT(best, 0.1);
}

TEST(Workspace, FeasibilityOfAWrenchSet) {
    // Holding 10 N upwards is easy at the centre; 150 N upwards needs more than two top cables give.
    SquareRobot easy(1, {0.0, 10.0, 0.0, -10.0, 5.0, 5.0});
    EXPECT_EQ(easy.at(0.5, 0.5).status, Status::OPTIMAL);
    EXPECT_TRUE(easy.at(0.5, 0.5).feasible());
    SquareRobot hard(1, {0.0, 10.0, 0.0, 150.0, 5.0, 5.0});
    EXPECT_EQ(hard.at(0.5, 0.5).status, Status::INFEASIBLE);
    EXPECT_FALSE(hard.at(0.5, 0.5).feasible());
    // Outside the square the cables cannot push back at all.
    EXPECT_EQ(easy.at(1.5, 0.5).status, Status::INFEASIBLE);
}

TEST(Workspace, EachOrientationHasItsOwnWrenches) {
    // Orientation 0 asks for 10 N, orientation 1 for 150 N: the position fails on orientation 1 only.
    SquareRobot robot(2, {0.0, 10.0, 0.0, 150.0});
    EXPECT_EQ(robot.at(0.5, 0.5).status, Status::INFEASIBLE);
    SquareRobot both_held(2, {0.0, 10.0, 0.0, 12.0});
    EXPECT_EQ(both_held.at(0.5, 0.5).status, Status::OPTIMAL);
}

TEST(Workspace, ACableOfZeroLengthIsAnInvalidPosition) {
    SquareRobot robot(1, {0.0, 10.0});
    robot.query.closure = true;
    const PoseVerdict v = robot.at(1.0, 1.0);  // on an anchor
    EXPECT_EQ(v.status, Status::INVALID_INPUT);
    EXPECT_TRUE(std::isnan(v.closure_ratio));
    EXPECT_FALSE(v.closure());
}

TEST(Workspace, ThreadsDoNotChangeTheAnswer) {
    SquareRobot robot(1, {0.0, 60.0});
    robot.query.closure = true;
    std::vector<double> positions;
    for (int i = 0; i < 60; ++i)
        for (int j = 0; j < 60; ++j) {
            positions.push_back(-0.2 + 1.4 * i / 59.0);
            positions.push_back(-0.2 + 1.4 * j / 59.0);
            positions.push_back(0.0);
        }
    const std::ptrdiff_t k = static_cast<std::ptrdiff_t>(positions.size() / 3);
    std::vector<int> status1(k), status3(k);
    std::vector<double> ratio1(k), ratio3(k);
    workspace(robot.query, k, positions.data(), 1, {status1.data(), nullptr, ratio1.data()});
    workspace(robot.query, k, positions.data(), 3, {status3.data(), nullptr, ratio3.data()});
    int feasible = 0, closure = 0;
    for (std::ptrdiff_t i = 0; i < k; ++i) {
        EXPECT_EQ(status1[i], status3[i]) << i;
        EXPECT_EQ(ratio1[i], ratio3[i]) << i;  // NaN never occurs here: no position is on an anchor
        feasible += status1[i] >= 0;
        closure += ratio1[i] > kClosureTolerance;
    }
    EXPECT_GT(feasible, 0);
    EXPECT_LT(feasible, k);
    EXPECT_GT(closure, 0);
    EXPECT_LT(closure, k);
    WorkspaceOutput no_ratio{status3.data(), nullptr, nullptr};
    workspace(robot.query, k, positions.data(), 2, no_ratio);
    for (std::ptrdiff_t i = 0; i < k; ++i) EXPECT_EQ(status1[i], status3[i]) << i;
}

TEST(Workspace, WarmStartedSweepsGiveTheStatusesOfColdSolves) {
    // The paper robot on a 17³ grid reaching beyond its workspace, two orientations with two
    // wrenches each: the statuses of workspace() (warm starts carried from position to position,
    // factors across one orientation's wrenches) are those of cold solve()s, pose by pose.
    WorkspaceQuery query;
    query.geometry = paper_geometry();
    query.t_min.setConstant(8, 1.0);
    query.t_max.setConstant(8, 540.0);
    const double deg = 3.14159265358979323846 / 180.0;
    std::vector<double> rotations;
    for (const Eigen::Matrix3d& R : {rotation_zyx(2 * deg, 3 * deg, 1 * deg), rotation_zyx(-10 * deg, 5 * deg, 8 * deg)})
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j) rotations.push_back(R(i, j));
    std::vector<double> wrenches;
    const double w[4][6] = {{5.0, 5.5, 5.0, 0.5, 0.4, 0.5}, {6.0, 4.0, 7.0, 0.6, 0.3, 0.5},
                            {5.5, 5.0, 5.5, 0.4, 0.5, 0.4}, {4.0, 6.0, 5.0, 0.3, 0.6, 0.4}};
    for (const auto& row : w) wrenches.insert(wrenches.end(), row, row + 6);
    query.n_orientations = 2;
    query.rotations = rotations.data();
    query.n_wrenches = 2;
    query.wrenches = wrenches.data();
    std::vector<double> positions;
    for (int i = 0; i < 17; ++i)
        for (int j = 0; j < 17; ++j)
            for (int l = 0; l < 17; ++l)
                for (int v : {i, j, l}) positions.push_back(0.25 + 0.5 * v / 16.0);
    const std::ptrdiff_t k = static_cast<std::ptrdiff_t>(positions.size() / 3);
    std::vector<int> status(k), by_rows(k);
    workspace(query, k, positions.data(), 2, {status.data(), nullptr, nullptr});
    query.row = 17;  // the previous row's Farkas vectors as hints too: the same statuses
    workspace(query, k, positions.data(), 2, {by_rows.data(), nullptr, nullptr});
    EXPECT_EQ(status, by_rows);
    int feasible = 0;
    for (std::ptrdiff_t s = 0; s < k; ++s) {
        Status expected = Status::NOT_RUN;
        for (int o = 0; o < 2 && (expected == Status::NOT_RUN || succeeded(expected)); ++o)
            for (int j = 0; j < 2 && (expected == Status::NOT_RUN || succeeded(expected)); ++j) {
                Problem p;
                const Eigen::Matrix3d R = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(rotations.data() + 9 * o);
                structure_matrix(query.geometry, Eigen::Vector3d(positions[3 * s], positions[3 * s + 1], positions[3 * s + 2]), R, p.A);
                p.w = Eigen::Map<const Eigen::Matrix<double, 6, 1>>(wrenches.data() + 6 * (2 * o + j));
                p.t_min = query.t_min;
                p.t_max = query.t_max;
                p.cost.setOnes(8);
                expected = solve(p).status;
            }
        ASSERT_EQ(status[s], static_cast<int>(expected)) << s;
        feasible += succeeded(expected);
    }
    EXPECT_GT(feasible, k / 5);
    EXPECT_LT(feasible, k);
}

TEST(Workspace, TheMarginIsTheSmallestMaxMarginValueOverTheSet) {
    const std::vector<double> w = {0.0, 10.0, 30.0, -20.0, 0.0, 60.0};  // three wrenches
    SquareRobot robot(1, w);
    robot.query.margin = true;
    int feasible = 0, infeasible = 0;
    for (double x : {-0.2, 0.1, 0.3, 0.5, 0.8, 1.3})
        for (double y : {0.05, 0.4, 0.6, 0.9, 1.2}) {
            const PoseVerdict v = robot.at(x, y);
            // Against one max-margin solve per wrench at the same pose.
            Problem p;
            p.A.resize(2, 4);
            ASSERT_LT(structure_matrix(robot.query.geometry, Eigen::Vector3d(x, y, 0), Eigen::Matrix3d::Identity(), p.A), 0);
            p.t_min = robot.query.t_min;
            p.t_max = robot.query.t_max;
            p.cost.setOnes(4);
            double smallest = INFINITY;
            for (int j = 0; j < 3; ++j) {
                p.w.resize(2);
                p.w << w[2 * j], w[2 * j + 1];
                smallest = std::min(smallest, solve(p, Method::MAX_MARGIN).margin);
            }
            // A full solve returns tie-broken tensions whose margin may be s* less a slack of
            // about 1e-10 of the tension scale (margin.hpp); the sweep reports s* itself.
            EXPECT_GE(v.margin, smallest - 1e-12) << x << ", " << y;
            EXPECT_NEAR(v.margin, smallest, 1e-8) << x << ", " << y;
            EXPECT_EQ(v.feasible(), v.margin >= -1e-9) << x << ", " << y << ": margin " << v.margin;
            feasible += v.feasible();
            infeasible += !v.feasible();
        }
    EXPECT_GT(feasible, 0);
    EXPECT_GT(infeasible, 0);
}

TEST(Workspace, ClosureForAnyRedundancyIsTheInsideOfTheAnchorsHull) {
    // A point mass: 3 cables in a triangle (r = 1), 8 cables at the corners of a cube (r = 5).
    WorkspaceQuery triangle;
    triangle.geometry.kind = PlatformKind::POINT_2D;
    triangle.geometry.anchors.resize(3, 3);
    triangle.geometry.anchors << 0, 2, 0,
                                 0, 0, 2,
                                 0, 0, 0;
    triangle.geometry.attachments.setZero(3, 3);
    WorkspaceQuery cube;
    cube.geometry.kind = PlatformKind::POINT_3D;
    cube.geometry.anchors.resize(3, 8);
    for (int c = 0; c < 8; ++c) cube.geometry.anchors.col(c) << (c & 1), (c >> 1) & 1, (c >> 2) & 1;
    cube.geometry.attachments.setZero(3, 8);
    const Eigen::Matrix<double, 3, 3, Eigen::RowMajor> identity = Eigen::Matrix3d::Identity();
    for (WorkspaceQuery* q : {&triangle, &cube}) {
        const int m = q->geometry.n_cables();
        q->t_min.setZero(m);
        q->t_max.setConstant(m, 1.0);
        q->rotations = identity.data();
        q->closure = true;
    }
    const auto rho = [](const WorkspaceQuery& q, double x, double y, double z) {
        WorkspaceScratch scratch;
        prepare_scratch(q, scratch);
        Eigen::internal::set_is_malloc_allowed(false);  // the max-margin path is heap-free too
        const double value = evaluate_pose(q, Eigen::Vector3d(x, y, z), scratch).closure_ratio;
        Eigen::internal::set_is_malloc_allowed(true);
        return value;
    };
    EXPECT_GT(rho(triangle, 0.5, 0.5, 0), kClosureTolerance);
    EXPECT_GT(rho(triangle, 0.1, 1.8, 0), kClosureTolerance);
    EXPECT_LE(rho(triangle, 1.2, 1.2, 0), kClosureTolerance);  // beyond the hypotenuse
    EXPECT_LE(rho(triangle, -0.1, 0.5, 0), kClosureTolerance);
    EXPECT_NEAR(rho(cube, 0.5, 0.5, 0.5), 1.0, 1e-9);  // equal tensions balance at the centre
    EXPECT_GT(rho(cube, 0.1, 0.8, 0.3), kClosureTolerance);
    EXPECT_LE(rho(cube, 1.1, 0.5, 0.5), kClosureTolerance);
    EXPECT_LE(rho(cube, 0.5, 0.5, -0.3), kClosureTolerance);
}

TEST(Workspace, BothClosureTestsAgreeForTwoRedundantCables) {
    // r = 2: the direct 1-D test against the max-margin formula ρ = s₂ / (2 − s₂).
    SquareRobot robot(1, {});
    robot.query.closure = true;
    WorkspaceScratch scratch;
    prepare_scratch(robot.query, scratch);
    int closure = 0;
    for (double x = -0.3; x < 1.35; x += 0.1)
        for (double y = -0.25; y < 1.3; y += 0.1) {
            ASSERT_LT(structure_matrix(robot.query.geometry, Eigen::Vector3d(x, y, 0), Eigen::Matrix3d::Identity(),
                                       scratch.problem.A), 0);
            const double direct = closure_ratio_at(scratch, Settings());
            const double by_lp = closure_ratio_by_max_margin(scratch.problem.A, scratch, Settings());
            EXPECT_NEAR(direct, by_lp, 1e-9) << x << ", " << y;
            closure += direct > kClosureTolerance;
        }
    EXPECT_GT(closure, 20);
}

TEST(Workspace, EvaluatePoseDoesNotAllocate) {
    SquareRobot robot(2, {0.0, 10.0, 3.0, 4.0, 0.0, 150.0, 1.0, 1.0});
    robot.query.closure = true;
    robot.query.margin = true;
    WorkspaceScratch scratch;
    prepare_scratch(robot.query, scratch);
    Eigen::internal::set_is_malloc_allowed(false);
    const PoseVerdict inside = evaluate_pose(robot.query, Eigen::Vector3d(0.4, 0.6, 0.0), scratch);
    const PoseVerdict outside = evaluate_pose(robot.query, Eigen::Vector3d(1.4, 0.6, 0.0), scratch);
    Eigen::internal::set_is_malloc_allowed(true);
    EXPECT_EQ(inside.status, Status::INFEASIBLE);  // orientation 1 asks for 150 N
    EXPECT_LT(inside.margin, 0.0);
    EXPECT_TRUE(inside.closure());
    EXPECT_FALSE(outside.closure());
}

TEST(Workspace, TheMallocGuardIsArmed) {
    // Without this the test above could pass with the guard compiled out.
    EXPECT_DEATH(
        {
            Eigen::internal::set_is_malloc_allowed(false);
            Eigen::VectorXd v(50);
            v.setZero();
        },
        "");
}
