// Ouyang–Shang's warm start (ouyang_shang.hpp, "Choice of free cables" and "Warm start of the
// vertex"; types.hpp, PlaneWarmStart): along trajectories of random robots the Solver's warm answers
// have the status and the objective of a cold solve; hints that do not fit are never trusted; a
// rejected hint falls back to complete pivoting; solve() handed the Solver's hints gives its bits.
#include <gtest/gtest.h>

#include "problems.hpp"
#include "taut/taut.hpp"

#include <cmath>
#include <cstdio>
#include <cstring>
#include <random>
#include <vector>

using namespace taut;
using namespace taut_test;

namespace {

constexpr double kPi = 3.14159265358979323846;

// A box-in-box robot: a frame box with a winch at each vertex, a platform box with a cable at each
// vertex, straight pairing (cable i joins the frame and platform vertices of octant i).
Geometry box_in_box(std::mt19937& rng) {
    std::uniform_real_distribution<double> frame(0.6, 2.0), platform(0.05, 0.3);
    const double F[3] = {frame(rng), frame(rng), frame(rng)}, P[3] = {platform(rng), platform(rng), platform(rng)};
    Geometry g;
    g.kind = PlatformKind::SPATIAL;
    g.anchors.resize(3, 8);
    g.attachments.resize(3, 8);
    for (int i = 0; i < 8; ++i)
        for (int k = 0; k < 3; ++k) {
            const double side = (i >> (2 - k)) & 1 ? 0.5 : -0.5;
            g.anchors(k, i) = side * F[k];
            g.attachments(k, i) = side * P[k];
        }
    return g;
}

// k steps of a smooth path: each of the 3 position, 3 angle and 6 wrench coordinates a sum of two
// sines with random periods; `reach` scales the excursion (about 1: out of the wrench-feasible
// workspace on part of the path).
std::vector<Problem> smooth_path(std::mt19937& rng, const Geometry& g, int k, double reach, double t_min, double t_max) {
    std::uniform_real_distribution<double> u(0.0, 1.0);
    double amplitude[12][2], omega[12][2], phase[12][2];
    for (int a = 0; a < 12; ++a)
        for (int s = 0; s < 2; ++s) {
            amplitude[a][s] = 0.2 + u(rng);
            omega[a][s] = 2 * kPi / (50.0 + 400.0 * u(rng));
            phase[a][s] = 2 * kPi * u(rng);
        }
    const double half[3] = {0.5 * g.anchors.row(0).maxCoeff(), 0.5 * g.anchors.row(1).maxCoeff(),
                            0.5 * g.anchors.row(2).maxCoeff()};
    std::vector<Problem> steps;
    for (int s = 0; s < k; ++s) {
        double v[12];
        for (int a = 0; a < 12; ++a)
            v[a] = (amplitude[a][0] * std::sin(omega[a][0] * s + phase[a][0]) +
                    amplitude[a][1] * std::sin(omega[a][1] * s + phase[a][1])) /
                   (amplitude[a][0] + amplitude[a][1]);
        Problem p;
        const Eigen::Vector3d position(reach * half[0] * v[0], reach * half[1] * v[1], reach * half[2] * v[2]);
        if (structure_matrix(g, position, rotation_zyx(0.3 * v[3], 0.3 * v[4], 0.3 * v[5]), p.A) >= 0) continue;
        p.w.resize(6);
        for (int i = 0; i < 6; ++i) p.w[i] = (0.02 + 0.1 * reach) * t_max * v[6 + i] * (i < 3 ? 1.0 : 0.2);
        p.t_min.setConstant(8, t_min);
        p.t_max.setConstant(8, t_max);
        p.cost.setOnes(8);
        steps.push_back(p);
    }
    return steps;
}

// The paper robot at the centre with R = I, where Σ_j A_j = 0: w = s·w0 with s through 0, so that
// at s = 0 every cable on t_min balances w and all eight strips' lower lines meet at the optimum.
std::vector<Problem> through_a_degenerate_pose() {
    const Geometry g = paper_geometry();
    std::vector<Problem> steps;
    for (int s = -40; s <= 40; ++s) {
        Problem p;
        structure_matrix(g, Eigen::Vector3d(0.5, 0.5, 0.5), Eigen::Matrix3d::Identity(), p.A);
        p.w = (s / 400.0) * table1_wrench();
        p.t_min.setConstant(8, 1.0);
        p.t_max.setConstant(8, 540.0);
        p.cost.setOnes(8);
        steps.push_back(p);
    }
    return steps;
}

// Fig. 11: the paper robot held at (0.5, 0.5, 0.5) while w2 = w3 = 6 sin φ sweeps φ = 45 … 90°, walked
// there and back: A is the same at every step, so the Solver reuses its factors (WarmFactors).
std::vector<Problem> fig11_sweep() {
    std::vector<Problem> steps;
    for (int i = 0; i <= 180; ++i) {
        const double phi = (45.0 + 0.5 * (i <= 90 ? i : 180 - i)) * kPi / 180.0;
        Wrench w(6);
        w << 5.0, 6.0 * std::sin(phi), 6.0 * std::sin(phi), 0.4, 0.4, 0.4;
        steps.push_back(paper_robot(0.5, 0.5, 0.5, w));
    }
    return steps;
}

struct Tally {
    int steps = 0, optimal = 0, warm_elimination = 0, same_pair = 0, refreshed = 0;
    int infeasible = 0, by_certificate_hint = 0;  // infeasible steps, and those the previous one's Farkas vector proved
};

bool same_bits(const Wrench& a, const Wrench& b) {
    return a.size() == b.size() && std::memcmp(a.data(), b.data(), sizeof(double) * a.size()) == 0;
}

// The Solver (warm) along the steps against a cold solve() of each: the same status, the same
// objective (same_objective), tensions that check out; and solve() handed the Solver's hints (the
// previous answer's warm start and free cables) gives the Solver's bits.
void compare_along(const std::vector<Problem>& steps, Tally& tally, const char* label) {
    const Problem& first = steps.front();
    SolverOptions o;
    o.method = Method::OUYANG_SHANG;
    Solver solver(first.n_dof(), first.n_cables(), first.t_min.data(), first.t_max.data(), first.cost.data(), o);
    Result warm, cold, chained, previous;
    bool have_previous = false;
    Wrench previous_certificate;  // the previous step's Farkas vector, when it was infeasible
    for (std::size_t s = 0; s < steps.size(); ++s) {
        const Problem& p = steps[s];
        const PlaneWarmStart hint = solver.problem().plane_warm_start;
        ASSERT_TRUE(same_bits(solver.problem().certificate_hint, previous_certificate)) << label << " step " << s;
        solver.solve(p.A, p.w, warm);
        solve(p, Method::OUYANG_SHANG, cold);
        ASSERT_EQ(warm.status, cold.status) << label << " step " << s;
        Problem handed = p;
        if (have_previous) {
            handed.plane_warm_start = previous.plane_warm_start;
            handed.preferred_free_cables[0] = previous.free_cables[0];
            handed.preferred_free_cables[1] = previous.free_cables[1];
        }
        handed.certificate_hint = previous_certificate;
        solve(handed, Method::OUYANG_SHANG, chained);
        ASSERT_EQ(chained.status, warm.status) << label << " step " << s;
        ASSERT_TRUE(same_bits(chained.certificate, warm.certificate)) << label << " step " << s;
        ++tally.steps;
        if (warm.status == Status::INFEASIBLE) {
            ++tally.infeasible;
            EXPECT_GT(certify_infeasible(p, warm.certificate.data()), 0.0) << label << " step " << s;
            if (previous_certificate.size() > 0 && same_bits(warm.certificate, previous_certificate)) ++tally.by_certificate_hint;
        } else {
            EXPECT_EQ(warm.certificate.size(), 0) << label << " step " << s;
        }
        previous_certificate = chained.certificate;
        if (succeeded(warm.status)) {
            ++tally.optimal;
            EXPECT_TRUE(same_objective(warm.objective, cold.objective))
                << label << " step " << s << ": " << warm.objective << " vs " << cold.objective;
            EXPECT_TRUE(balances_within_limits(p, warm.tensions)) << label << " step " << s;
            // The result's figures are those of its tensions (the basis vertex's margin is set, not
            // measured: two cables on their limits make it 0).
            EXPECT_EQ(warm.margin, tension_margin(p, warm.tensions)) << label << " step " << s;
            EXPECT_EQ(warm.residual, balance(p, warm.tensions.data()).residual) << label << " step " << s;
            for (int j = 0; j < p.n_cables(); ++j) ASSERT_EQ(chained.tensions[j], warm.tensions[j]) << label << " step " << s;
            if (hint.has_pivot_order()) {
                const PlaneWarmStart& next = warm.plane_warm_start;
                if (next.reference_pivot == hint.reference_pivot) ++tally.warm_elimination;
                else ++tally.refreshed;
                if (next.strip[0] == hint.strip[0] && next.strip[1] == hint.strip[1]) ++tally.same_pair;
            }
        }
        have_previous = warm.status == Status::OPTIMAL;
        if (have_previous) previous = chained;
    }
}

}  // namespace

TEST(WarmStart, TrajectoriesOfRandomRobotsGiveTheColdAnswers) {
    std::mt19937 rng(2016);
    Tally tally;
    for (int robot = 0; robot < 12; ++robot) {
        const Geometry g = box_in_box(rng);
        for (double reach : {0.2, 0.6, 1.2}) compare_along(smooth_path(rng, g, 400, reach, 1.0, 100.0), tally, "random");
    }
    compare_along(through_a_degenerate_pose(), tally, "degenerate");
    compare_along(fig11_sweep(), tally, "Fig. 11");
    // A held, then infeasible there (the warm starts are forgotten), then a nearby A held: the
    // factors of the first must not be taken for the second.
    std::vector<Problem> held_lost_held(3, fig11_sweep()[0]);
    held_lost_held.push_back(paper_robot(0.5, 0.5, 0.5, 200.0 * table1_wrench()));
    for (int i = 0; i < 4; ++i) held_lost_held.push_back(paper_robot(0.5 + 1e-7, 0.5, 0.5, fig11_sweep()[0].w));
    compare_along(held_lost_held, tally, "held, lost, held");
    std::printf("warm start: %d steps, %d optimal; of those with a hint, %d kept the warm elimination, %d "
                "refreshed the reference, %d kept the pair of lines; %d infeasible, %d of them proved by the "
                "previous step's certificate\n",
                tally.steps, tally.optimal, tally.warm_elimination, tally.refreshed, tally.same_pair, tally.infeasible,
                tally.by_certificate_hint);
    // The paths leave the workspace and come back, and the warm paths are taken most of the time.
    EXPECT_GT(tally.optimal, tally.steps / 4);
    EXPECT_LT(tally.optimal, tally.steps);
    EXPECT_GT(tally.warm_elimination, tally.optimal / 2);
    EXPECT_GT(tally.refreshed, 0);
    EXPECT_GT(tally.same_pair, tally.optimal / 2);
    EXPECT_GT(tally.by_certificate_hint, tally.infeasible / 2);
}

// ouyang_shang::basis_vertex says yes only to the optimum: on poses of random robots (in and out of
// the workspace) it is handed every pair of strips with every choice of sides, and every one it
// takes must be the cold solve's optimal vertex, its tensions those of the cold answer to rounding;
// the cold answer's own vertex is taken wherever it is not degenerate. A row order that is not a
// permutation is ignored, and a pivot too small against the reference refuses.
TEST(WarmStart, TheBasisVertexIsTheOptimumOrNothing) {
    std::mt19937 rng(7);
    int poses = 0, optimal = 0, own_tried = 0, own_taken = 0, others_tried = 0;
    for (int robot = 0; robot < 6; ++robot) {
        const Geometry g = box_in_box(rng);
        for (double reach : {0.3, 1.2}) {
            for (const Problem& p : smooth_path(rng, g, 60, reach, 1.0, 100.0)) {
                ++poses;
                Result cold;
                solve(p, Method::OUYANG_SHANG, cold);
                const PlaneWarmStart& found = cold.plane_warm_start;
                const bool vertex = cold.status == Status::OPTIMAL && found.has_vertex() && found.has_pivot_order();
                optimal += vertex;
                for (int i = 0; i < 8; ++i)
                    for (int j = 0; j < 8; ++j)
                        for (int sides = 0; sides < 4; ++sides) {
                            if (i == j) continue;
                            PlaneWarmStart hint;
                            hint.pivot_order[0] = 0;
                            hint.reference_pivot = 1e-300;  // no conditioning demand here
                            hint.strip[0] = i;
                            hint.strip[1] = j;
                            hint.upper[0] = sides & 1;
                            hint.upper[1] = (sides & 2) != 0;
                            double T[8], pivot;
                            Tolerance tol;
                            int rows[kMaxDof];
                            const bool taken = ouyang_shang::basis_vertex(p, hint, Settings(), T, pivot, tol, rows);
                            const bool own = vertex && ((found.strip[0] == i && found.strip[1] == j &&
                                                         found.upper[0] == hint.upper[0] && found.upper[1] == hint.upper[1]) ||
                                                        (found.strip[0] == j && found.strip[1] == i &&
                                                         found.upper[0] == hint.upper[1] && found.upper[1] == hint.upper[0]));
                            others_tried += !own;
                            own_tried += own;
                            if (!taken) continue;
                            own_taken += own;
                            ASSERT_EQ(cold.status, Status::OPTIMAL) << "pose " << poses << " pair " << i << ", " << j;
                            ASSERT_TRUE(own) << "pose " << poses << ": pair " << i << ", " << j << " sides " << sides
                                             << " taken, the optimum is at " << found.strip[0] << ", " << found.strip[1];
                            for (int c = 0; c < 8; ++c)
                                ASSERT_NEAR(T[c], cold.tensions[c], 1e-9 * (1.0 + std::fabs(cold.tensions[c])));
                        }
            }
        }
    }
    std::printf("basis vertex: %d poses, %d with an optimal vertex; its own pair (either way round) taken %d times "
                "of %d, %d other pairs and sides refused\n",
                poses, optimal, own_taken, own_tried, others_tried);
    EXPECT_GT(optimal, poses / 4);
    EXPECT_EQ(own_tried, 2 * optimal);
    EXPECT_GT(own_taken, own_tried * 9 / 10);

    // The paper robot at a pose of Fig. 9: its own vertex, through a row order that is no
    // permutation (ignored) and then a reference pivot it cannot meet (refused).
    const Problem p = paper_robot(0.45, 0.45, 0.45, table1_wrench());
    Result cold;
    solve(p, Method::OUYANG_SHANG, cold);
    ASSERT_EQ(cold.status, Status::OPTIMAL);
    PlaneWarmStart hint = cold.plane_warm_start;
    ASSERT_TRUE(hint.has_vertex());
    double T[8], pivot;
    Tolerance tol;
    int rows[kMaxDof];
    for (int r = 0; r < 6; ++r) hint.row_order[r] = r % 3;
    ASSERT_TRUE(ouyang_shang::basis_vertex(p, hint, Settings(), T, pivot, tol, rows));
    for (int c = 0; c < 8; ++c) EXPECT_NEAR(T[c], cold.tensions[c], 1e-9 * (1.0 + std::fabs(cold.tensions[c])));
    bool seen[kMaxDof] = {};
    for (int r = 0; r < 6; ++r) {
        ASSERT_TRUE(rows[r] >= 0 && rows[r] < 6 && !seen[rows[r]]);
        seen[rows[r]] = true;
    }
    hint.reference_pivot = 8.1 * pivot;
    EXPECT_FALSE(ouyang_shang::basis_vertex(p, hint, Settings(), T, pivot, tol, rows));
}

// Problem::certificate_hint (types.hpp, solve.hpp): taken only where it proves infeasibility by far
// more than the tolerance; otherwise, or when it is no proof at all, the method's own answer, bit
// for bit; ignored by max-margin, whose s* it cannot give.
TEST(WarmStart, ACertificateHintDecidesOnlyClearlyInfeasiblePoses) {
    // Four cables of limits [0, 1] pulling along x: w_x beyond 4 is infeasible by w_x − 4, which
    // y = (3, 0) proves (any positive multiple of e_x does).
    const auto line = [](double w_x) {
        Problem p;
        p.A.resize(2, 4);
        p.A << 1, 1, 1, 1, 0, 1, 0, -1;
        p.w.resize(2);
        p.w << w_x, 0.0;
        p.t_min.setZero(4);
        p.t_max.setOnes(4);
        p.cost.setOnes(4);
        return p;
    };
    Wrench y(2);
    y << 3.0, 0.0;
    for (Method method : {Method::OUYANG_SHANG, Method::SIMPLEX, Method::MIN_NORM, Method::FEASIBLE_CENTER}) {
        Problem far = line(5.0);
        far.certificate_hint = y;
        Result r;
        solve(far, method, r);
        EXPECT_EQ(r.status, Status::INFEASIBLE) << method_name(method);
        EXPECT_EQ(r.info.evidence, Evidence::FARKAS_CERTIFICATE);
        EXPECT_TRUE(same_bits(r.certificate, y)) << method_name(method);  // the hint, not the method's own
        EXPECT_TRUE(std::isnan(r.info.smallest_pivot));                  // no elimination ran
        EXPECT_NEAR(r.info.certificate_gap, 1.0, 1e-12);
        // Infeasible by 1e-7 N, below the hint's margin (1e-6 of |w| = 4): the method decides.
        Problem near = line(4.0 + 1e-7), plain = near;
        near.certificate_hint = y;
        Result hinted, cold;
        solve(near, method, hinted);
        solve(plain, method, cold);
        EXPECT_EQ(hinted.status, Status::INFEASIBLE) << method_name(method);
        EXPECT_TRUE(same_bits(hinted.certificate, cold.certificate)) << method_name(method);
    }
    // Max-margin reports s* = −(w_x − 4)/4 below zero with or without a hint.
    Problem far = line(5.0), plain = far;
    far.certificate_hint = y;
    Result hinted, cold;
    solve(far, Method::MAX_MARGIN, hinted);
    solve(plain, Method::MAX_MARGIN, cold);
    EXPECT_EQ(hinted.status, Status::INFEASIBLE);
    EXPECT_EQ(hinted.margin, cold.margin);
    EXPECT_NEAR(hinted.margin, -0.25, 1e-12);
}

TEST(WarmStart, CertificateHintsThatProveNothingGiveTheColdBits) {
    std::mt19937 rng(7);
    std::normal_distribution<double> normal(0.0, 1.0);
    int compared = 0;
    for (int i = 0; i < 400; ++i) {
        const int n = i % 3 == 0 ? 3 : 6, m = n + 2 + (i % 4 == 3 ? 2 : 0);
        Problem p = random_problem(rng, n, m, i % 5 == 0 ? 0.3 : 0.0, i % 2 == 0);
        const Method method = i % 4 == 0 ? Method::SIMPLEX : i % 4 == 1 ? Method::MIN_NORM : Method::AUTO;
        Result cold, hinted;
        solve(p, method, cold);
        switch (i % 3) {
            case 0: p.certificate_hint.resize(n); for (int k = 0; k < n; ++k) p.certificate_hint[k] = normal(rng); break;
            case 1: p.certificate_hint.setConstant(n, NAN); break;
            case 2: p.certificate_hint.setOnes(n - 1); break;  // the wrong size
        }
        solve(p, method, hinted);
        if (succeeded(cold.status)) {
            ++compared;
            ASSERT_EQ(hinted.status, cold.status) << i;
            for (int j = 0; j < m; ++j) ASSERT_EQ(hinted.tensions[j], cold.tensions[j]) << i;
        } else {
            // A random vector may prove an infeasible problem infeasible: then it is the certificate.
            ASSERT_EQ(hinted.status, cold.status) << i;
        }
    }
    EXPECT_GT(compared, 150);
}

TEST(WarmStart, HintsThatDoNotFitGiveTheColdBits) {
    std::mt19937 rng(11);
    int compared = 0;
    for (int i = 0; i < 300; ++i) {
        const int n = i % 3 == 0 ? 3 : 6;
        Problem p = random_problem(rng, n, n + 2, i % 5 == 0 ? 0.3 : 0.0, i % 2 == 0);
        Result cold, hinted;
        solve(p, Method::OUYANG_SHANG, cold);
        PlaneWarmStart& hint = p.plane_warm_start;
        hint.reference_pivot = 0.5;
        for (int k = 0; k < n; ++k) hint.pivot_order[k] = k;
        switch (i % 4) {
            case 0: hint.pivot_order[n - 1] = 0; break;      // repeated
            case 1: hint.pivot_order[n - 1] = n + 2; break;  // out of range
            case 2: hint.pivot_order[1] = -3; break;         // negative
            case 3: hint.pivot_order[0] = -1; break;         // none
        }
        hint.strip[0] = i % 2 ? n + 2 : 1;  // out of range, or a pair of one strip
        hint.strip[1] = i % 2 ? 0 : 1;
        solve(p, Method::OUYANG_SHANG, hinted);
        ASSERT_EQ(hinted.status, cold.status) << i;
        if (!succeeded(cold.status)) continue;
        ++compared;
        for (int j = 0; j < p.n_cables(); ++j) ASSERT_EQ(hinted.tensions[j], cold.tensions[j]) << i;
    }
    EXPECT_GT(compared, 100);
}

TEST(WarmStart, RejectedHintsFallBackToCompletePivotingAndTheProjection) {
    std::mt19937 rng(7);
    int compared = 0, vertex_rejected = 0;
    for (int i = 0; i < 200; ++i) {
        Problem p = random_problem(rng, 6, 8, 0.0, i % 2 == 0);
        Result cold;
        solve(p, Method::OUYANG_SHANG, cold);
        if (cold.status != Status::OPTIMAL || cold.plane_warm_start.strip[0] < 0) continue;
        ++compared;
        // A reference no elimination reaches: the warm elimination is refused, complete pivoting
        // runs and refreshes the reference (to the cold solve's), and the answer is the cold one.
        Problem refused = p;
        refused.plane_warm_start = cold.plane_warm_start;
        refused.plane_warm_start.reference_pivot = 1e300;
        Result fallback;
        solve(refused, Method::OUYANG_SHANG, fallback);
        ASSERT_EQ(fallback.status, Status::OPTIMAL) << i;
        EXPECT_EQ(fallback.plane_warm_start.reference_pivot, cold.plane_warm_start.reference_pivot) << i;
        EXPECT_TRUE(same_objective(fallback.objective, cold.objective)) << i;
        // The optimal pair with a side flipped: its weights' signs pick the other side, so the warm
        // vertex is refused and the projection gives the cold vertex, bit for bit (the reduction is
        // the cold one: no pivot order).
        Problem flipped = p;
        flipped.plane_warm_start = cold.plane_warm_start;
        flipped.plane_warm_start.pivot_order[0] = -1;
        flipped.plane_warm_start.upper[0] = !flipped.plane_warm_start.upper[0];
        Result projected;
        solve(flipped, Method::OUYANG_SHANG, projected);
        ASSERT_EQ(projected.status, Status::OPTIMAL) << i;
        for (int j = 0; j < 8; ++j) ASSERT_EQ(projected.tensions[j], cold.tensions[j]) << i;
        EXPECT_EQ(projected.plane_warm_start.upper[0], cold.plane_warm_start.upper[0]) << i;
        ++vertex_rejected;
        // The cold solve's own hints: accepted, and the same vertex.
        Problem accepted = p;
        accepted.plane_warm_start = cold.plane_warm_start;
        accepted.preferred_free_cables[0] = cold.free_cables[0];
        accepted.preferred_free_cables[1] = cold.free_cables[1];
        Result again;
        solve(accepted, Method::OUYANG_SHANG, again);
        ASSERT_EQ(again.status, Status::OPTIMAL) << i;
        EXPECT_EQ(again.plane_warm_start.reference_pivot, cold.plane_warm_start.reference_pivot) << i;
        EXPECT_EQ(again.plane_warm_start.strip[0], cold.plane_warm_start.strip[0]) << i;
        EXPECT_EQ(again.plane_warm_start.strip[1], cold.plane_warm_start.strip[1]) << i;
        EXPECT_TRUE(same_objective(again.objective, cold.objective)) << i;
    }
    EXPECT_GT(compared, 50);
    EXPECT_EQ(vertex_rejected, compared);
}

TEST(WarmStart, PreferredFreeCablesBasicInThePivotOrderWin) {
    // A caller's preferred free cables that the warm start's pivot order makes basic: the rule
    // from scratch (reduce() without a hint), which keeps them while they are well conditioned.
    Problem p = paper_robot(0.5, 0.5, 0.5, table1_wrench());
    Result cold;
    solve(p, Method::OUYANG_SHANG, cold);
    ASSERT_EQ(cold.status, Status::OPTIMAL);
    int other[2], k = 0;
    for (int j = 0; j < 8 && k < 2; ++j)
        if (j != cold.free_cables[0] && j != cold.free_cables[1]) other[k++] = j;
    Problem preferring = p;
    preferring.preferred_free_cables[0] = other[0];
    preferring.preferred_free_cables[1] = other[1];
    Result by_rule, with_hint;
    solve(preferring, Method::OUYANG_SHANG, by_rule);
    preferring.plane_warm_start = cold.plane_warm_start;
    solve(preferring, Method::OUYANG_SHANG, with_hint);
    ASSERT_EQ(with_hint.status, Status::OPTIMAL);
    EXPECT_EQ(with_hint.free_cables[0], by_rule.free_cables[0]);
    EXPECT_EQ(with_hint.free_cables[1], by_rule.free_cables[1]);
    EXPECT_TRUE(same_objective(with_hint.objective, cold.objective));
}

TEST(WarmStart, AHeldMatrixReusesItsFactors) {
    // Along Fig. 11 the Solver stores the factors the second time it meets A and uses them after;
    // a new A (another position) makes it forget them. The bits are those of solve() handed the same
    // hints (TrajectoriesOfRandomRobotsGiveTheColdAnswers, "Fig. 11").
    const std::vector<Problem> sweep = fig11_sweep();
    SolverOptions o;
    o.method = Method::OUYANG_SHANG;
    Solver solver(6, 8, sweep[0].t_min.data(), sweep[0].t_max.data(), sweep[0].cost.data(), o);
    Result out;
    int with_factors = 0;
    for (const Problem& p : sweep) {
        ASSERT_EQ(solver.solve(p.A, p.w, out), Status::OPTIMAL);
        with_factors += solver.warm_factors().kept();
    }
    EXPECT_GE(with_factors, static_cast<int>(sweep.size()) - 2);
    const Problem moved = paper_robot(0.51, 0.5, 0.5, sweep[0].w);
    ASSERT_EQ(solver.solve(moved.A, moved.w, out), Status::OPTIMAL);
    EXPECT_FALSE(solver.warm_factors().kept());
    // Also when the new A is solved without the warm elimination (no pivot order to start from):
    // the factors are of an A that is gone.
    for (int i = 0; i < 3; ++i) ASSERT_EQ(solver.solve(sweep[0].A, sweep[0].w, out), Status::OPTIMAL);
    ASSERT_TRUE(solver.warm_factors().kept());
    solver.problem().plane_warm_start = PlaneWarmStart();
    ASSERT_EQ(solver.solve(moved.A, moved.w, out), Status::OPTIMAL);
    EXPECT_FALSE(solver.warm_factors().kept());
    solver.reset();
    EXPECT_FALSE(solver.warm_factors().kept());
}
