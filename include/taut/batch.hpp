// solve_batch(): many problems that share their size, limits and cost, on several threads.
//
// A holds k row-major n × m matrices back to back (numpy's C order for shape (k, n, m)); w holds
// k wrenches of length n, or one wrench used for every item (w_stride = 0). Outputs: status (k),
// tensions (k × m, row-major), objective (k), residual (k). Each item is solved as solve_untimed()
// solves it, allocation-free, with the input check of the shared limits and cost made once per
// range; only the worker threads are created on the heap.
#pragma once

#include "taut/parallel.hpp"
#include "taut/solve.hpp"

#include <cstddef>

namespace taut {

struct BatchOutput {
    int* status;
    double* tensions;
    double* objective;
    double* residual;
};

inline void solve_batch_range(std::ptrdiff_t begin, std::ptrdiff_t end, int n, int m, const double* A,
                              const double* w, std::ptrdiff_t w_stride, const double* t_min,
                              const double* t_max, const double* cost, Method method, BatchOutput out,
                              const Settings& settings = Settings()) noexcept {
    Problem p;
    p.A.resize(n, m);
    p.w.resize(n);
    p.t_min = Eigen::Map<const Eigen::VectorXd>(t_min, m);
    p.t_max = Eigen::Map<const Eigen::VectorXd>(t_max, m);
    p.cost = Eigen::Map<const Eigen::VectorXd>(cost, m);
    Result r;
    // The limits and the cost are the batch's: checked once, and A and w item by item.
    const bool shared_valid = check_shared(p).error == InputError::NONE;
    for (std::ptrdiff_t k = begin; k < end; ++k) {
        const double* Ak = A + k * n * m;
        for (int i = 0; i < n; ++i)
            for (int j = 0; j < m; ++j) p.A(i, j) = Ak[i * m + j];
        for (int i = 0; i < n; ++i) p.w[i] = w[k * w_stride + i];
        const bool valid = shared_valid && check_pose(p).error == InputError::NONE;
        detail::solve_checked(p, valid, method, r, nullptr, settings, nullptr);
        out.status[k] = static_cast<int>(r.status);
        for (int j = 0; j < m; ++j) out.tensions[k * m + j] = r.tensions[j];
        out.objective[k] = r.objective;
        out.residual[k] = r.residual;
    }
}

// threads ≤ 0 means one per hardware thread.
inline void solve_batch(std::ptrdiff_t k, int n, int m, const double* A, const double* w, std::ptrdiff_t w_stride,
                        const double* t_min, const double* t_max, const double* cost, Method method, int threads,
                        BatchOutput out, const Settings& settings = Settings()) {
    parallel_for(k, threads, 64, [&](std::ptrdiff_t begin, std::ptrdiff_t end) {
        solve_batch_range(begin, end, n, m, A, w, w_stride, t_min, t_max, cost, method, out, settings);
    });
}

}  // namespace taut
