// A 1 kHz control loop in C++ through taut::Solver: the paper's robot (Ouyang & Shang 2016,
// section 5, straight pairing, limits 1-540 N, orientation (2, 3, 1) degrees Z-Y-X) follows a smooth
// circle around the centre of its frame while the wrench w = [5.5, 5, 5.5, 0.4, 0.5, 0.4] of the
// paper's Fig. 9 is held. Each period the loop reads the pose, asks the Solver for the tensions
// (warm-started from the previous period, no heap, noexcept) and sleeps until the next period with
// clock_nanosleep on an absolute time, so that a late step does not shift the ones after it.
//
//   control_loop_cpp [seconds]     (default 1; at most 3600)
//
// stdout: what was commanded (steps, statuses, the sum of tensions on the first and the last step);
// stderr: the timing, which varies from run to run: the solve's time per step (median, p99, worst),
// the wake-up latency after each sleep, and the deadline misses (a step that ended after its
// period's end). On a loaded or non-real-time system misses are expected: run it on an isolated
// core with a real-time scheduling policy to judge a controller.
#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <vector>

#include "taut/taut.hpp"

namespace {

constexpr long kPeriodNs = 1'000'000;  // 1 kHz

long long to_ns(const timespec& t) { return static_cast<long long>(t.tv_sec) * 1'000'000'000LL + t.tv_nsec; }

timespec from_ns(long long ns) {
    timespec t;
    t.tv_sec = static_cast<time_t>(ns / 1'000'000'000LL);
    t.tv_nsec = static_cast<long>(ns % 1'000'000'000LL);
    return t;
}

long long now_ns() {
    timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return to_ns(t);
}

double percentile(std::vector<double> v, double q) {
    std::sort(v.begin(), v.end());
    return v[static_cast<std::size_t>(q * static_cast<double>(v.size() - 1))];
}

}  // namespace

int main(int argc, char** argv) {
    double seconds = 1.0;
    if (argc > 1) {
        char* end = nullptr;
        seconds = std::strtod(argv[1], &end);
        if (!end || *end || !(seconds > 0.0 && seconds <= 3600.0)) {
            std::fprintf(stderr, "control_loop_cpp: seconds must be a number in (0, 3600], got '%s'\n", argv[1]);
            return 2;
        }
    }
    const double deg = 3.14159265358979323846 / 180.0;
    // Cable i sits in the octant with bits i = 4X + 2Y + Z (1 = high side), as in
    // models/ouyang-shang-2016.yaml.
    auto side = [](int i, int bit) { return (i >> bit) & 1 ? 1.0 : -1.0; };
    taut::Geometry robot;
    robot.kind = taut::PlatformKind::SPATIAL;
    robot.anchors.resize(3, 8);
    robot.attachments.resize(3, 8);
    double t_min[8], t_max[8], cost[8];
    for (int i = 0; i < 8; ++i) {
        const double sx = side(i, 2), sy = side(i, 1), sz = side(i, 0);
        robot.anchors.col(i) << 0.5 + 0.5 * sx, 0.5 + 0.5 * sy, 0.5 + 0.5 * sz;
        robot.attachments.col(i) << 0.15 * sx, 0.10 * sy, 0.05 * sz;
        t_min[i] = 1.0;
        t_max[i] = 540.0;
        cost[i] = 1.0;
    }

    // Configured once: everything a solve needs is allocated here, none of it in the loop.
    taut::SolverOptions options;
    options.method = taut::Method::OUYANG_SHANG;
    options.on_infeasible = taut::OnInfeasible::HOLD;  // never leave the winches without a command
    taut::Solver solver(robot, t_min, t_max, cost, options);
    const Eigen::Matrix3d R = taut::rotation_zyx(2 * deg, 3 * deg, 1 * deg);
    taut::Wrench w(6);
    w << 5.5, 5.0, 5.5, 0.4, 0.5, 0.4;
    taut::Result result;

    const long steps = std::max(1L, std::lround(seconds * 1e9 / kPeriodNs));
    std::vector<double> solve_ns, wake_ns;
    solve_ns.reserve(steps);
    wake_ns.reserve(steps);
    long misses = 0, balanced = 0, held = 0, other = 0;
    double first_sum = NAN, last_sum = NAN;

    long long next = now_ns() + kPeriodNs;
    for (long k = 0; k < steps; ++k) {
        // The set point: a circle of radius 0.05 m in a tilted plane, once every 2 s.
        const double t = 1e-9 * static_cast<double>(k) * kPeriodNs, phase = 3.14159265358979323846 * t;
        const Eigen::Vector3d position(0.5 + 0.05 * std::cos(phase), 0.5 + 0.05 * std::sin(phase),
                                       0.5 + 0.02 * std::sin(phase));
        const long long start = now_ns();
        const taut::Status status = solver.solve(position, R, w, result);
        const long long stop = now_ns();
        solve_ns.push_back(static_cast<double>(stop - start));
        if (taut::balances(status)) ++balanced;
        else if (status == taut::Status::HELD) ++held;
        else ++other;
        if (taut::succeeded(status)) {
            last_sum = result.tensions.sum();
            if (k == 0) first_sum = last_sum;
        }
        // (Here a controller would send result.tensions to the winches.)
        if (stop > next) ++misses;
        // Sleep until the next period on an absolute time; a late step skips no period.
        const timespec wake_at = from_ns(next);
        while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &wake_at, nullptr) == EINTR) {
        }
        wake_ns.push_back(static_cast<double>(now_ns() - next));
        next += kPeriodNs;
    }

    std::printf("%ld steps at 1 kHz: %ld balanced, %ld held, %ld other; sum of tensions %.6f N first, %.6f N last\n",
                steps, balanced, held, other, first_sum, last_sum);
    std::fprintf(stderr,
                 "solve per step: median %.0f ns, p99 %.0f ns, worst %.0f ns; wake-up latency: median %.0f ns, "
                 "worst %.0f ns; deadline misses: %ld of %ld\n",
                 percentile(solve_ns, 0.5), percentile(solve_ns, 0.99), percentile(solve_ns, 1.0),
                 percentile(wake_ns, 0.5), percentile(wake_ns, 1.0), misses, steps);
    return other == 0 ? 0 : 1;
}
