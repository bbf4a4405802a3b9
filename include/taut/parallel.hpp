// parallel_for(): the one threading pattern of taut's batch loops. [0, k) is cut into contiguous
// ranges, one per worker, and body(begin, end) runs on each, the last on the calling thread, which
// then waits for the others.
// Only the worker threads are created on the heap; the body itself decides what it allocates.
#pragma once

#include <algorithm>
#include <cstddef>
#include <thread>
#include <vector>

namespace taut {

// threads ≤ 0 means one per hardware thread. Fewer workers are used when each would get fewer
// than min_items, since starting a thread costs about as much as tens of solves.
template <typename Body>
void parallel_for(std::ptrdiff_t k, int threads, std::ptrdiff_t min_items, const Body& body) {
    if (threads <= 0) threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    const std::ptrdiff_t workers =
        std::min<std::ptrdiff_t>(threads, std::max<std::ptrdiff_t>(1, k / std::max<std::ptrdiff_t>(1, min_items)));
    if (workers <= 1) {
        body(std::ptrdiff_t{0}, k);
        return;
    }
    // The calling thread takes the last range itself: one thread fewer to start.
    std::vector<std::thread> pool;
    pool.reserve(static_cast<std::size_t>(workers - 1));
    for (std::ptrdiff_t t = 0; t + 1 < workers; ++t)
        pool.emplace_back([&body, begin = k * t / workers, end = k * (t + 1) / workers] { body(begin, end); });
    body(k * (workers - 1) / workers, k);
    for (auto& th : pool) th.join();
}

}  // namespace taut
