// kernel_stages_bench: where the time of one Ouyang–Shang solve goes, stage by stage.
//
// 256 random 6 x 8 problems (A standard normal, w ten times that, cost 1; seed 7), small enough
// to stay in the cache, solved over and over. Each stage is timed as the mean over one pass of the
// 256, and the median (and the best) over --rounds passes is printed:
//   eliminate        [A | w] by complete pivoting (tableau.hpp)
//   reduce           the plane of the two free cables (ouyang_shang::reduce: eliminate and the strips)
//   reduce+project   and the projection along λ (28 pairs of strips)
//   reduce+optimum   and the optimal plane point (decide() where the projection cannot)
//   solve            the whole checked solve (solve_untimed: the plane point, the tensions, the final
//                    check, the certificate when the plane is empty)
//   simplex          taut's simplex on the same problems, for scale
// Differences between the rows are what a stage costs. With the default limits (T in [-8, 8], shifted
// to [0, 16]) about half the problems are infeasible (the certificate path); --feasible widens them
// to ±10⁶ so that none is.
//
//   kernel_stages_bench [--rounds N] [--feasible]
#include "taut/solve.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <random>
#include <vector>

namespace {

using Clock = std::chrono::steady_clock;

template <class Stage>
void time_stage(const char* name, std::vector<taut::Problem>& problems, int rounds, Stage stage) {
    std::vector<double> mean_ns;
    double sink = 0.0;  // keeps the stages' results alive
    for (int round = 0; round < rounds; ++round) {
        const auto t0 = Clock::now();
        for (taut::Problem& p : problems) sink += stage(p);
        const auto t1 = Clock::now();
        mean_ns.push_back(std::chrono::duration<double, std::nano>(t1 - t0).count() / problems.size());
    }
    std::sort(mean_ns.begin(), mean_ns.end());
    std::printf("%-16s %8.1f ns   (best %8.1f)%s\n", name, mean_ns[mean_ns.size() / 2], mean_ns[0],
                sink == 12345.678 ? " " : "");
}

}  // namespace

int main(int argc, char** argv) {
    int rounds = 301;
    bool feasible = false;
    for (int i = 1; i < argc; ++i) {
        if (!std::strcmp(argv[i], "--rounds") && i + 1 < argc) {
            rounds = std::atoi(argv[++i]);
        } else if (!std::strcmp(argv[i], "--feasible")) {
            feasible = true;
        } else {
            std::fprintf(stderr, "usage: kernel_stages_bench [--rounds N] [--feasible]\n");
            return 2;
        }
    }
    if (rounds < 1) rounds = 1;
    using namespace taut;
    std::mt19937 rng(7);
    std::normal_distribution<double> normal;
    std::vector<Problem> problems(256);
    const double limit = feasible ? 1e6 : 8.0;
    int infeasible = 0;
    for (Problem& p : problems) {
        p.A.resize(6, 8);
        p.w.resize(6);
        for (int i = 0; i < 6; ++i) {
            for (int j = 0; j < 8; ++j) p.A(i, j) = normal(rng);
            p.w[i] = 10.0 * normal(rng);
        }
        // Limits [−L, L] on T are [0, 2L] on T' = T + L (tensions cannot be negative): the same
        // problem, with w' = w + A·(L, …, L).
        p.w += p.A * Eigen::VectorXd::Constant(8, limit);
        p.t_min.setZero(8);
        p.t_max.setConstant(8, 2.0 * limit);
        p.cost.setOnes(8);
        Result r;
        solve_untimed(p, Method::OUYANG_SHANG, r);
        if (r.status == Status::INVALID_INPUT) {
            std::fprintf(stderr, "kernel_stages_bench: a problem is invalid input (%s)\n", status_message(r.status));
            return 1;
        }
        infeasible += r.status == Status::INFEASIBLE;
    }
    std::printf("kernel_stages_bench: 256 random 6 x 8 problems, %d infeasible; median of %d passes\n",
                infeasible, rounds);
    time_stage("eliminate", problems, rounds, [](Problem& p) {
        Tableau t;
        return eliminate(p.A, p.w, t) ? t.rhs(0) : 0.0;
    });
    time_stage("reduce", problems, rounds, [](Problem& p) {
        ouyang_shang::Reduced red;
        return succeeded(ouyang_shang::reduce(p, red)) ? red.g[0] : 0.0;
    });
    time_stage("reduce+project", problems, rounds, [](Problem& p) {
        ouyang_shang::Reduced red;
        if (!succeeded(ouyang_shang::reduce(p, red))) return 0.0;
        return static_cast<double>(ouyang_shang::project(red, red.lambda[0], red.lambda[1]).strip[0]);
    });
    time_stage("reduce+optimum", problems, rounds, [](Problem& p) {
        ouyang_shang::Reduced red;
        if (!succeeded(ouyang_shang::reduce(p, red))) return 0.0;
        return static_cast<double>(ouyang_shang::optimum(red, p).status);
    });
    time_stage("solve", problems, rounds, [](Problem& p) {
        Result r;
        solve_untimed(p, Method::OUYANG_SHANG, r);
        return static_cast<double>(r.status);
    });
    time_stage("simplex", problems, rounds, [](Problem& p) {
        Result r;
        solve_untimed(p, Method::SIMPLEX, r);
        return static_cast<double>(r.status);
    });
    return 0;
}
