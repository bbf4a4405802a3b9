// solve_batch(): many problems that share their size, limits and cost, on several threads.
//
// A holds k row-major n × m matrices back to back (numpy's C order for shape (k, n, m)); w holds
// k wrenches of length n, or one wrench used for every item (w_stride = 0). Outputs: status (k),
// tensions (k × m, row-major), objective (k), residual (k). Nothing is allocated but the worker
// threads; the input check of the shared limits and cost is made once per range, A's and w's per item.
//
// Warm starts (warm_start = true, the default). Items are taken in blocks of kBatchBlock; within a
// block each solve runs on one taut::Solver (solver.hpp) and starts from the previous item's warm
// start, as solve_trajectory and the workspace do, and each block starts afresh. So an item's answer
// depends on its block alone, never on the number of threads (the threads take whole blocks), and
// batches whose neighbouring items are neighbouring poses (a grid, a trajectory) solve most items
// by one n × n factorisation. The statuses are the cold solves' (the warm paths decide only with a
// margin; tests/python/test_trust_warm.py, test_solve_vs_highs.py); the tensions are the same
// optimum to rounding where it is unique, and on a tie another optimal point. Feasible-center is
// always solved cold: its point (the centre of the polygon's bounding box in the free tensions'
// coordinates) depends on which free cables the reduction keeps, which a warm start hands on.
// warm_start = false: every item is solved cold, exactly as solve_untimed() solves it (its bits).
#pragma once

#include "taut/parallel.hpp"
#include "taut/solve.hpp"
#include "taut/solver.hpp"

#include <cstddef>

namespace taut {

constexpr std::ptrdiff_t kBatchBlock = 256;  // items that hand their warm starts on (one cold start each)

struct BatchOutput {
    int* status;
    double* tensions;
    double* objective;
    double* residual;
};

inline void solve_batch_range(std::ptrdiff_t begin, std::ptrdiff_t end, int n, int m, const double* A,
                              const double* w, std::ptrdiff_t w_stride, const double* t_min,
                              const double* t_max, const double* cost, Method method, BatchOutput out,
                              const Settings& settings = Settings(), bool warm_start = true) noexcept {
    warm_start = warm_start && method != Method::FEASIBLE_CENTER;  // (see the header comment)
    SolverOptions options;
    options.method = method;
    options.settings = settings;
    Solver solver(n, m, t_min, t_max, cost, options);
    Problem& p = solver.problem();  // A and w item by item; the limits and cost are the batch's
    Result r;
    const bool shared_valid = solver.configured() && check_shared(p).error == InputError::NONE;
    with_common_sizes(n, m, [&](auto N, auto M) {  // for the common sizes the copies in fixed-size packets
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
            const bool valid = shared_valid && check_pose(p).error == InputError::NONE;
            if (warm_start) {
                if (k % kBatchBlock == 0) solver.reset();  // a block starts afresh
                solver.solve_checked(valid, false, r);
            } else {
                detail::solve_checked(p, valid, method, r, nullptr, settings, nullptr);
            }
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

// threads ≤ 0 means one per hardware thread. With warm starts each thread takes whole blocks.
inline void solve_batch(std::ptrdiff_t k, int n, int m, const double* A, const double* w, std::ptrdiff_t w_stride,
                        const double* t_min, const double* t_max, const double* cost, Method method, int threads,
                        BatchOutput out, const Settings& settings = Settings(), bool warm_start = true) {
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
