// solve_batch(): many problems that share their size, limits and cost, on several threads.
//
// A holds k row-major n × m matrices back to back (numpy's C order for shape (k, n, m)); w holds
// k wrenches of length n, or one wrench used for every item (w_stride = 0). Outputs: status (k),
// tensions (k × m, row-major), objective (k), residual (k). Nothing is allocated but the worker
// threads; the input check of the shared limits and cost is made once per range, A's and w's per
// item. The calling thread solves one range itself.
//
// Cold (warm_start = false, the default): every item exactly as solve_untimed() solves it, its bits.
//
// Warm (warm_start = true), for batches in pose order (a grid, a trajectory). The items are taken
// in blocks of kBatchBlock; within a block each solve runs on one taut::Solver (solver.hpp) and
// starts from the previous item's warm start, as solve_trajectory and the workspace do, and each
// block starts afresh. So an item's answer depends on its block alone, never on the number of
// threads (the threads take whole blocks), and where neighbouring items are neighbouring poses most
// cost one n × n factorisation (none where an item repeats the previous one's A, as in a wrench
// sweep at one pose: the Solver's kept factors, the same bits). Every answer is checked as a cold one is, and every claim holds
// (OPTIMAL is verified, INFEASIBLE certified), but the statuses are the Solver's, which are the cold
// ones away from the edges: where solve() refuses (RANK_DEFICIENT, ILL_CONDITIONED) a warm item
// may decide instead (the previous item's Farkas vector proves it infeasible; the previous basis
// gives verified tensions), or refuse where solve() decides (NUMERICAL_ERROR); within the
// feasibility tolerance of the workspace's edge, or at an iteration limit, either may answer. The
// tensions are the same optimum to rounding where it is unique, another optimal point on a tie.
// Feasible-center is always solved cold: its point (the centre of the polygon's bounding box in the
// free tensions' coordinates) depends on which free cables the reduction keeps, which a warm start
// hands on. On items in no particular order warm starts cost more than they save.
//
// Stack: a warm range keeps its Solver (about 12 KB) on its thread's stack, beside the solve's own
// (kSolverStackBytes, solver.hpp); a cold one a Problem and a Result (about 2 KB).
#pragma once

#include "taut/parallel.hpp"
#include "taut/solve.hpp"
#include "taut/solver.hpp"

#include <algorithm>
#include <cstddef>
#include <cstring>

namespace taut {

constexpr std::ptrdiff_t kBatchBlock = 256;  // warm: items that hand their warm starts on (one cold start each)

struct BatchOutput {
    int* status;
    double* tensions;
    double* objective;
    double* residual;
};

namespace detail {

// Items [begin, end) into p (its limits and cost the batch's), solved into r by solve_item(k, valid)
// (valid: A and w pass check_pose()) and written out; for the common sizes the copies run in
// fixed-size packets.
template <class SolveItem>
inline void batch_items(std::ptrdiff_t begin, std::ptrdiff_t end, int n, int m, const double* A, const double* w,
                        std::ptrdiff_t w_stride, Problem& p, bool shared_valid, Result& r, BatchOutput out,
                        const SolveItem& solve_item) noexcept {
    with_common_sizes(n, m, [&](auto N, auto M) {
        for (std::ptrdiff_t k = begin; k < end; ++k) {
            const double *Ak = A + k * n * m, *wk = w + k * w_stride;
            if constexpr (N > 0) {
                Eigen::Map<Eigen::Matrix<double, N, M>>(p.A.data()) =
                    Eigen::Map<const Eigen::Matrix<double, N, M, Eigen::RowMajor>>(Ak);
                Eigen::Map<Eigen::Matrix<double, N, 1>>(p.w.data()) = Eigen::Map<const Eigen::Matrix<double, N, 1>>(wk);
            } else {
                for (int i = 0; i < n; ++i)
                    for (int j = 0; j < m; ++j) p.A(i, j) = Ak[i * m + j];
                for (int i = 0; i < n; ++i) p.w[i] = wk[i];
            }
            solve_item(k, shared_valid && check_pose(p).error == InputError::NONE);
            out.status[k] = static_cast<int>(r.status);
            if constexpr (M > 0) {
                Eigen::Map<Eigen::Matrix<double, M, 1>>(out.tensions + k * m) =
                    Eigen::Map<const Eigen::Matrix<double, M, 1>>(r.tensions.data());
            } else {
                for (int j = 0; j < m; ++j) out.tensions[k * m + j] = r.tensions[j];
            }
            out.objective[k] = r.objective;
            out.residual[k] = r.residual;
        }
    });
}

}  // namespace detail

// Items [begin, end); warm: the blocks of kBatchBlock counted from item 0 (begin on a block's start
// for the answers of solve_batch).
inline void solve_batch_range(std::ptrdiff_t begin, std::ptrdiff_t end, int n, int m, const double* A,
                              const double* w, std::ptrdiff_t w_stride, const double* t_min,
                              const double* t_max, const double* cost, Method method, BatchOutput out,
                              const Settings& settings = Settings(), bool warm_start = false) noexcept {
    if (n < 1 || n > kMaxDof || m < 1 || m > kMaxCables) {  // before any storage of those sizes is touched
        for (std::ptrdiff_t k = begin; k < end; ++k) {
            out.status[k] = static_cast<int>(Status::INVALID_INPUT);
            for (int j = 0; j < m; ++j) out.tensions[k * m + j] = NAN;
            out.objective[k] = out.residual[k] = NAN;
        }
        return;
    }
    Result r;
    if (!warm_start || method == Method::FEASIBLE_CENTER) {  // (see the header comment)
        Problem p;
        p.A.resize(n, m);
        p.w.resize(n);
        p.t_min = Eigen::Map<const Eigen::VectorXd>(t_min, m);
        p.t_max = Eigen::Map<const Eigen::VectorXd>(t_max, m);
        p.cost = Eigen::Map<const Eigen::VectorXd>(cost, m);
        const bool shared_valid = check_shared(p).error == InputError::NONE && settings_valid(settings);
        detail::batch_items(begin, end, n, m, A, w, w_stride, p, shared_valid, r, out, [&](std::ptrdiff_t, bool valid) {
            detail::solve_checked(p, valid, method, r, nullptr, settings, nullptr);
        });
        return;
    }
    SolverOptions options;
    options.method = method;
    options.settings = settings;
    Solver solver(n, m, t_min, t_max, cost, options);
    Problem& p = solver.problem();
    const bool shared_valid = solver.configured() && check_shared(p).error == InputError::NONE;
    const std::ptrdiff_t size = static_cast<std::ptrdiff_t>(n) * m;
    detail::batch_items(begin, end, n, m, A, w, w_stride, p, shared_valid, r, out, [&](std::ptrdiff_t k, bool valid) {
        if (k % kBatchBlock == 0) {  // a block starts afresh
            solver.reset();
            solver.solve_checked(valid, false, r);
            return;
        }
        // Item k − 1's A again, bit for bit (and solved by this Solver): its kept factors, the same bits.
        const bool same_A = k > begin && std::memcmp(A + k * size, A + (k - 1) * size, sizeof(double) * size) == 0;
        solver.solve_checked(valid, same_A, r);
    });
}

// threads ≤ 0 means one per hardware thread. Warm, each thread takes whole blocks.
inline void solve_batch(std::ptrdiff_t k, int n, int m, const double* A, const double* w, std::ptrdiff_t w_stride,
                        const double* t_min, const double* t_max, const double* cost, Method method, int threads,
                        BatchOutput out, const Settings& settings = Settings(), bool warm_start = false) {
    if (!warm_start || method == Method::FEASIBLE_CENTER) {
        parallel_for(k, threads, 64, [&](std::ptrdiff_t begin, std::ptrdiff_t end) {
            solve_batch_range(begin, end, n, m, A, w, w_stride, t_min, t_max, cost, method, out, settings, false);
        });
        return;
    }
    const std::ptrdiff_t blocks = (k + kBatchBlock - 1) / kBatchBlock;
    parallel_for(blocks, threads, 1, [&](std::ptrdiff_t first, std::ptrdiff_t last) {
        solve_batch_range(first * kBatchBlock, std::min(k, last * kBatchBlock), n, m, A, w, w_stride, t_min, t_max,
                          cost, method, out, settings, true);
    });
}

}  // namespace taut
