// taut_bench: single-solve timings on the grids of Ouyang & Shang (2016), section 5, with no Python
// in the way.
//
// For every problem of the paper's Tables 1 and 2 (the robot of the paper's section 5, or the one
// given with --robot) it times, one solve at a time:
//   pose   position and R → structure matrix A (eq. 2) → tensions     (taut's methods)
//   solve  A, w → tensions, A computed beforehand                      (taut's methods and the peers)
// and reports the median, the 99th percentile and the worst case in nanoseconds, the total per
// table row (to set beside the paper's MATLAB totals), and the largest difference of each method's
// optimum from the Ouyang–Shang one. The C++ peers (GLPK, qpOASES) are plugins loaded at run time;
// a missing one is reported as skipped. The tables' "external wrench" is used as w of A·T = w.
//
//   taut_bench [--repeat N] [--peer-repeat N] [--every K] [--robot FILE] [--json FILE]
//              [--peers-dir DIR] [--no-peers] [--progress-lines] [--quiet]
//
// Timer: std::chrono::steady_clock around each solve; its own cost (two back-to-back reads, median)
// is reported and included in every figure. The methods take turns on blocks of 256 problems, so
// that a busy neighbour on a shared machine slows them alike and the ratios stay meaningful. The worst case on a shared machine includes the
// operating system's interruptions.
#include "peer.h"

#include "taut/taut.hpp"

#include <dlfcn.h>
#include <sched.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <functional>
#include <memory>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#ifndef TAUT_BENCH_BUILD_INFO
#define TAUT_BENCH_BUILD_INFO "unknown"
#endif
#ifndef TAUT_BENCH_PEERS
#define TAUT_BENCH_PEERS ""
#endif

namespace {

using Clock = std::chrono::steady_clock;
constexpr double kPi = 3.14159265358979323846;

// ---------------------------------------------------------------------------------------------
// The robot

struct Robot {
    std::string name = "ouyang-shang-2016 (built in)";
    taut::Geometry geometry;
    taut::Tensions t_min, t_max, cost;
    double euler_deg[3] = {2.0, 3.0, 1.0};
    Eigen::Matrix3d R;
};

// The paper's robot (section 5): frame the cube [0,1]^3 with a winch at each vertex, platform a
// 0.3 × 0.2 × 0.1 m block with a cable at each vertex, straight pairing (frame and platform vertex
// in the same octant), limits 1–540 N, orientation (2°, 3°, 1°) Z-Y-X. The same numbers as the
// shipped model file; `taut reproduce` passes that file's geometry with --robot.
Robot paper_robot() {
    // Cable i sits in the octant with bits i = 4X + 2Y + Z (1 = high side), the order of
    // models/ouyang-shang-2016.yaml.
    auto side = [](int i, int bit) { return (i >> bit) & 1 ? 1.0 : -1.0; };
    Robot r;
    r.geometry.kind = taut::PlatformKind::SPATIAL;
    r.geometry.anchors.resize(3, 8);
    r.geometry.attachments.resize(3, 8);
    for (int i = 0; i < 8; ++i) {
        const double sx = side(i, 2), sy = side(i, 1), sz = side(i, 0);
        r.geometry.anchors.col(i) << 0.5 + 0.5 * sx, 0.5 + 0.5 * sy, 0.5 + 0.5 * sz;
        r.geometry.attachments.col(i) << 0.15 * sx, 0.10 * sy, 0.05 * sz;
    }
    r.t_min.setConstant(8, 1.0);
    r.t_max.setConstant(8, 540.0);
    r.cost.setOnes(8);
    return r;
}

[[noreturn]] void die(const std::string& message) {
    std::fprintf(stderr, "taut_bench: error: %s\n", message.c_str());
    std::exit(2);
}

// A plain text robot: one keyword per line followed by numbers ('#' starts a comment).
//   name NAME | anchors x y z ... (3m) | attachments x y z ... (3m) | t_min v... (1 or m)
//   t_max v... | cost c... (optional, m) | orientation_zyx_deg alpha beta gamma
Robot read_robot(const std::string& path) {
    std::ifstream in(path);
    if (!in) die("--robot " + path + ": cannot open the file");
    Robot r;
    std::vector<double> anchors, attachments, t_min, t_max, cost;
    std::string line;
    while (std::getline(in, line)) {
        const auto hash = line.find('#');
        if (hash != std::string::npos) line.resize(hash);
        std::istringstream words(line);
        std::string key;
        if (!(words >> key)) continue;
        if (key == "name") {
            std::getline(words >> std::ws, r.name);
            continue;
        }
        std::vector<double> values;
        double v;
        while (words >> v) values.push_back(v);
        if (key == "anchors") anchors = values;
        else if (key == "attachments") attachments = values;
        else if (key == "t_min") t_min = values;
        else if (key == "t_max") t_max = values;
        else if (key == "cost") cost = values;
        else if (key == "orientation_zyx_deg" && values.size() == 3) std::copy(values.begin(), values.end(), r.euler_deg);
        else die("--robot " + path + ": unknown or malformed line '" + key + " ...'");
    }
    const int m = static_cast<int>(anchors.size() / 3);
    if (m < 7 || m > taut::kMaxCables || anchors.size() != 3u * m || attachments.size() != anchors.size())
        die("--robot " + path + ": needs 3m anchor and 3m attachment coordinates for a spatial robot, 7 <= m <= 16");
    r.geometry.kind = taut::PlatformKind::SPATIAL;
    r.geometry.anchors.resize(3, m);
    r.geometry.attachments.resize(3, m);
    for (int i = 0; i < m; ++i)
        for (int k = 0; k < 3; ++k) {
            r.geometry.anchors(k, i) = anchors[3 * i + k];
            r.geometry.attachments(k, i) = attachments[3 * i + k];
        }
    auto per_cable = [&](const std::vector<double>& v, const char* what, double fallback) {
        taut::Tensions t(m);
        if (v.empty()) t.setConstant(fallback);
        else if (v.size() == 1) t.setConstant(v[0]);
        else if (static_cast<int>(v.size()) == m) for (int i = 0; i < m; ++i) t[i] = v[i];
        else die(std::string("--robot ") + path + ": " + what + " needs 1 or " + std::to_string(m) + " values");
        return t;
    };
    if (t_min.empty() || t_max.empty()) die("--robot " + path + ": t_min and t_max are required");
    r.t_min = per_cable(t_min, "t_min", 0.0);
    r.t_max = per_cable(t_max, "t_max", 0.0);
    r.cost = per_cable(cost, "cost", 1.0);
    return r;
}

// ---------------------------------------------------------------------------------------------
// The paper's experiments

struct Case {
    int table = 0, row = 0;  // the paper's table and row; 0 for the random family and the trajectories
    std::string label;
    bool poses = true;       // positions (and the robot's R) give A: the "pose" stage can be timed
    taut::Tensions t_min, t_max, cost;
    std::size_t infeasible = 0;  // problems taut's ouyang-shang finds infeasible (set after the run)
    std::vector<Eigen::Vector3d> positions;  // one per problem
    std::vector<taut::Wrench> wrenches;      // one per problem
    std::vector<taut::StructureMatrix> A;    // one per problem (Table 1) or one for all (Table 2)
    const taut::StructureMatrix& A_of(std::size_t i) const { return A.size() == 1 ? A[0] : A[i]; }
    std::size_t size() const { return positions.size(); }
};

taut::Wrench wrench6(double a, double b, double c, double d, double e, double f) {
    taut::Wrench w(6);
    w << a, b, c, d, e, f;
    return w;
}

std::string vec_label(const double* v, int n) {
    std::ostringstream s;
    s << "[";
    for (int i = 0; i < n; ++i) s << (i ? ", " : "") << v[i];
    s << "]";
    return s.str();
}

// steps values lo, lo + step, ...; computed from integers so that the grid is exact.
std::vector<double> grid(double lo, double step, int count) {
    std::vector<double> v(count);
    for (int i = 0; i < count; ++i) v[i] = lo + step * i;
    return v;
}

std::vector<Case> paper_cases(const Robot& robot, int every) {
    std::vector<Case> cases;
    const double t1_wrenches[3][6] = {{5.0, 5.5, 5.0, 0.5, 0.4, 0.5},
                                      {5.5, 5.0, 5.5, 0.4, 0.5, 0.4},
                                      {5.5, 5.0, 5.5, 0.4, 0.5, 0.4}};  // listed twice in the paper
    const auto xs = grid(0.40, 0.01, 21);
    for (int r = 0; r < 3; ++r) {
        Case c;
        c.table = 1;
        c.row = r + 1;
        c.label = "w = " + vec_label(t1_wrenches[r], 6);
        const double* w = t1_wrenches[r];
        std::size_t index = 0;
        for (double x : xs)
            for (double y : xs)
                for (double z : xs)
                    if (index++ % every == 0) {
                        c.positions.emplace_back(x, y, z);
                        c.wrenches.push_back(wrench6(w[0], w[1], w[2], w[3], w[4], w[5]));
                    }
        cases.push_back(std::move(c));
    }
    const double t2_positions[3][3] = {{0.5, 0.5, 0.5}, {0.5, 0.55, 0.5}, {0.45, 0.5, 0.45}};
    const auto f = grid(4.5, 0.5, 5), mo = grid(0.4, 0.1, 5);
    for (int r = 0; r < 3; ++r) {
        Case c;
        c.table = 2;
        c.row = r + 1;
        c.label = "p = " + vec_label(t2_positions[r], 3);
        const Eigen::Vector3d p(t2_positions[r][0], t2_positions[r][1], t2_positions[r][2]);
        std::size_t index = 0;
        for (double f1 : f)
            for (double f2 : f)
                for (double f3 : f)
                    for (double m1 : mo)
                        for (double m2 : mo)
                            for (double m3 : mo)
                                if (index++ % every == 0) {
                                    c.positions.push_back(p);
                                    c.wrenches.push_back(wrench6(f1, f2, f3, m1, m2, m3));
                                }
        cases.push_back(std::move(c));
    }
    for (auto& c : cases) {
        c.t_min = robot.t_min;
        c.t_max = robot.t_max;
        c.cost = robot.cost;
        const std::size_t distinct = c.table == 1 ? c.size() : 1;
        c.A.resize(distinct);
        for (std::size_t i = 0; i < distinct; ++i)
            if (taut::structure_matrix(robot.geometry, c.positions[i], robot.R, c.A[i]) >= 0)
                die("a cable of zero length on the grid");
    }
    return cases;
}

// ---------------------------------------------------------------------------------------------
// Peers

struct Peer {
    std::string name, file, version, settings, reason;
    std::string objective = "lp";  // "lp" (min cᵀT, compared with ouyang-shang) or "min-norm" (with taut's min-norm)
    bool available = false;
    void* handle = nullptr;
    taut_peer_create_fn create = nullptr;
    taut_peer_solve_fn solve = nullptr;
    taut_peer_fallbacks_fn fallbacks = nullptr;
    taut_peer_destroy_fn destroy = nullptr;
};

std::string executable_dir() {
    char buffer[4096];
    const ssize_t len = readlink("/proc/self/exe", buffer, sizeof(buffer) - 1);
    if (len <= 0) return ".";
    buffer[len] = '\0';
    std::string path(buffer);
    const auto slash = path.rfind('/');
    return slash == std::string::npos ? "." : path.substr(0, slash);
}

Peer load_peer(const std::string& name, const std::string& dir, bool built) {
    Peer p;
    p.name = name;
    std::string file_name = name;
    std::replace(file_name.begin(), file_name.end(), '-', '_');
    p.file = dir + "/taut_peer_" + file_name + ".so";
    if (!built) {
        p.reason = name == "glpk"      ? "not built: GLPK was not found when taut was built (apt-get install libglpk-dev, then rebuild)"
                   : name == "qpoases" ? "not built: qpOASES was not found when taut was built (pip install cmeel-qpoases, then rebuild)"
                                       : "not built in this build of taut_bench";
        return p;
    }
    p.handle = dlopen(p.file.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!p.handle) {
        const char* e = dlerror();
        p.reason = std::string("cannot load the plugin: ") + (e ? e : "unknown error");
        if (name == "qpoases") p.reason += " (pip install cmeel-qpoases)";
        if (name == "glpk") p.reason += " (apt-get install libglpk-dev)";
        return p;
    }
    auto sym = [&](const char* s) { return dlsym(p.handle, s); };
    auto name_fn = reinterpret_cast<taut_peer_name_fn>(sym("taut_peer_name"));
    auto version_fn = reinterpret_cast<taut_peer_version_fn>(sym("taut_peer_version"));
    auto settings_fn = reinterpret_cast<taut_peer_settings_fn>(sym("taut_peer_settings"));
    p.create = reinterpret_cast<taut_peer_create_fn>(sym("taut_peer_create"));
    p.solve = reinterpret_cast<taut_peer_solve_fn>(sym("taut_peer_solve"));
    p.fallbacks = reinterpret_cast<taut_peer_fallbacks_fn>(sym("taut_peer_fallbacks"));
    p.destroy = reinterpret_cast<taut_peer_destroy_fn>(sym("taut_peer_destroy"));
    if (!name_fn || !version_fn || !settings_fn || !p.create || !p.solve || !p.fallbacks || !p.destroy) {
        p.reason = "the plugin lacks the taut_peer_* functions";
        return p;
    }
    p.version = version_fn();
    p.settings = settings_fn();
    // Optional: peers without it solve the LP.
    if (auto objective_fn = reinterpret_cast<taut_peer_objective_fn>(sym("taut_peer_objective"))) p.objective = objective_fn();
    p.available = true;
    return p;
}

// ---------------------------------------------------------------------------------------------
// Timing

struct Stats {
    double median = NAN, p99 = NAN, p999 = NAN, worst = NAN, mean = NAN, best = NAN;
    std::size_t samples = 0;
};

Stats stats_of(std::vector<double> v) {
    Stats s;
    s.samples = v.size();
    if (v.empty()) return s;
    std::sort(v.begin(), v.end());
    auto at = [&](double q) {
        const double pos = q * static_cast<double>(v.size() - 1);
        const std::size_t lo = static_cast<std::size_t>(pos);
        const std::size_t hi = std::min(lo + 1, v.size() - 1);
        return v[lo] + (pos - lo) * (v[hi] - v[lo]);
    };
    s.median = at(0.5);
    s.p99 = at(0.99);
    s.p999 = at(0.999);
    s.worst = v.back();
    s.best = v.front();
    double sum = 0.0;
    for (double x : v) sum += x;
    s.mean = sum / v.size();
    return s;
}

double timer_overhead_ns() {
    std::vector<double> d(20001);
    for (auto& x : d) {
        const auto a = Clock::now();
        const auto b = Clock::now();
        x = std::chrono::duration<double, std::nano>(b - a).count();
    }
    return stats_of(d).median;
}

// ---------------------------------------------------------------------------------------------
// The random family: problems that do not come in grid order

// splitmix64: a seeded generator whose output is the same with every compiler and library (the
// standard distributions are not), so the family is the same problems everywhere.
struct Random {
    std::uint64_t state;
    explicit Random(std::uint64_t seed) : state(seed) {}
    std::uint64_t next() {
        std::uint64_t z = (state += 0x9E3779B97F4A7C15ull);
        z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
        z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
        return z ^ (z >> 31);
    }
    double uniform(double lo, double hi) { return lo + (hi - lo) * static_cast<double>(next() >> 11) * 0x1.0p-53; }
};

// Limits, pose range and wrench scale of the family: with these, about half of the problems are
// infeasible (taut_bench reports the fraction it found: 45 % of the first 4000).
constexpr double kRandomTMin = 1.0, kRandomTMax = 100.0, kRandomForce = 20.0, kRandomReach = 0.3, kRandomAngle = 0.15;

// count random 6 × 8 problems, each from its own box-in-box robot: a frame box with half-sides
// 0.5 … 2.5 m and a winch at each vertex, a platform box with half-sides 0.05 … 0.35 of the frame's
// smallest and a cable at each vertex (straight pairing, as the paper's robot), the platform at a
// random position within ±kRandomReach of each half-side from the centre, with Z-Y-X Euler angles
// within ±kRandomAngle rad, and a random wrench: forces uniform in ±kRandomForce N per axis, moments
// the same times the platform's mean half-side. Independent draws, so the order is random: nothing carries over from one problem
// to the next (A changes every time).
Case random_case(std::size_t count, std::uint64_t seed) {
    Case c;
    c.label = "random 6x8 box-in-box robots, random order";
    c.poses = false;
    c.t_min.setConstant(8, kRandomTMin);
    c.t_max.setConstant(8, kRandomTMax);
    c.cost.setOnes(8);
    Random rng(seed);
    taut::Geometry g;
    g.kind = taut::PlatformKind::SPATIAL;
    g.anchors.resize(3, 8);
    g.attachments.resize(3, 8);
    auto side = [](int i, int bit) { return (i >> bit) & 1 ? 1.0 : -1.0; };
    while (c.size() < count) {
        const Eigen::Vector3d half(rng.uniform(0.5, 2.5), rng.uniform(0.5, 2.5), rng.uniform(0.5, 2.5));
        const double smallest = half.minCoeff();
        const Eigen::Vector3d platform(rng.uniform(0.05, 0.35) * smallest, rng.uniform(0.05, 0.35) * smallest,
                                       rng.uniform(0.05, 0.35) * smallest);
        for (int i = 0; i < 8; ++i) {
            const Eigen::Vector3d sign(side(i, 2), side(i, 1), side(i, 0));
            g.anchors.col(i) = sign.cwiseProduct(half);
            g.attachments.col(i) = sign.cwiseProduct(platform);
        }
        const Eigen::Vector3d p(rng.uniform(-kRandomReach, kRandomReach) * half[0], rng.uniform(-kRandomReach, kRandomReach) * half[1],
                                rng.uniform(-kRandomReach, kRandomReach) * half[2]);
        const Eigen::Matrix3d R = taut::rotation_zyx(rng.uniform(-kRandomAngle, kRandomAngle), rng.uniform(-kRandomAngle, kRandomAngle), rng.uniform(-kRandomAngle, kRandomAngle));
        const double arm = platform.mean();
        taut::Wrench w(6);
        for (int k = 0; k < 6; ++k) w[k] = rng.uniform(-kRandomForce, kRandomForce) * (k < 3 ? 1.0 : arm);
        taut::StructureMatrix A;
        if (taut::structure_matrix(g, p, R, A) >= 0) continue;  // a cable of zero length: draw again
        c.positions.push_back(p);
        c.wrenches.push_back(w);
        c.A.push_back(A);
    }
    return c;
}

// The workspace sweep of `taut reproduce` (taut.workspace, benchmarks/workspace_bench.py) on a
// coarser grid: count³ positions where the platform fits in the frame (x 0.15 … 0.85, y 0.10 … 0.90,
// z 0.05 … 0.95 m; z fastest, as taut.Grid orders them), the robot's orientation, Table 1's first
// wrench. --count-only walks it through one taut::Solver, as taut::workspace() does.
Case workspace_case(const Robot& robot, int count) {
    Case c;
    c.label = "workspace grid " + std::to_string(count) + "^3, w = [5, 5.5, 5, 0.5, 0.4, 0.5]";
    c.t_min = robot.t_min;
    c.t_max = robot.t_max;
    c.cost = robot.cost;
    const double lower[3] = {0.15, 0.10, 0.05}, upper[3] = {0.85, 0.90, 0.95};
    auto at = [&](int axis, int i) { return lower[axis] + (upper[axis] - lower[axis]) * i / (count - 1); };
    for (int i = 0; i < count; ++i)
        for (int j = 0; j < count; ++j)
            for (int k = 0; k < count; ++k) {
                const Eigen::Vector3d p(at(0, i), at(1, j), at(2, k));
                taut::StructureMatrix A;
                if (taut::structure_matrix(robot.geometry, p, robot.R, A) >= 0) continue;  // not a pose
                c.positions.push_back(p);
                c.wrenches.push_back(wrench6(5.0, 5.5, 5.0, 0.5, 0.4, 0.5));
                c.A.push_back(A);
            }
    return c;
}

// ---------------------------------------------------------------------------------------------
// Trajectories (taut_bench --trajectory)

// The paper's Figs. 9–11 (section 5) and a long random smooth path, all on the paper's robot with its
// orientation R. A short path is walked back and forth until it has `steps` steps, so that every
// step follows its neighbour, as in a control loop.
std::vector<Case> trajectory_cases(const Robot& robot, std::size_t steps, std::size_t random_steps) {
    std::vector<Case> out;
    auto finish = [&](Case c, bool back_and_forth) {
        c.t_min = robot.t_min;
        c.t_max = robot.t_max;
        c.cost = robot.cost;
        if (back_and_forth && c.size() > 1) {
            const std::size_t k = c.size();
            std::vector<std::size_t> order;
            for (std::size_t i = 0; order.size() < steps; ++i) {
                const std::size_t phase = i % (2 * k - 2);
                order.push_back(phase < k ? phase : 2 * k - 2 - phase);
            }
            Case walked = c;
            walked.positions.clear();
            walked.wrenches.clear();
            for (std::size_t i : order) {
                walked.positions.push_back(c.positions[i]);
                walked.wrenches.push_back(c.wrenches[i]);
            }
            c = std::move(walked);
        }
        c.A.resize(c.size());
        for (std::size_t i = 0; i < c.size(); ++i)
            if (taut::structure_matrix(robot.geometry, c.positions[i], robot.R, c.A[i]) >= 0)
                die("a cable of zero length on a trajectory");
        out.push_back(std::move(c));
    };
    {  // Figs. 9 and 10: x = y = z from 0.40 to 0.65 m, step 0.002 m, w fixed
        Case c;
        c.label = "Figs. 9-10: x = y = z = 0.40 ... 0.65 m, step 0.002 m, w = [5.5, 5, 5.5, 0.4, 0.5, 0.4]";
        for (int i = 0; i <= 125; ++i) {
            const double x = 0.40 + 0.002 * i;
            c.positions.emplace_back(x, x, x);
            c.wrenches.push_back(wrench6(5.5, 5.0, 5.5, 0.4, 0.5, 0.4));
        }
        finish(std::move(c), true);
    }
    {  // Fig. 11: position fixed, w2 = w3 = 6 sin(phi), phi = 45 ... 90 degrees, step 0.5 degree
        Case c;
        c.label = "Fig. 11: p = (0.5, 0.5, 0.5), w = [5, 6 sin(phi), 6 sin(phi), 0.4, 0.4, 0.4], phi = 45 ... 90 deg";
        for (int i = 0; i <= 90; ++i) {
            const double phi = (45.0 + 0.5 * i) * kPi / 180.0;
            c.positions.emplace_back(0.5, 0.5, 0.5);
            c.wrenches.push_back(wrench6(5.0, 6.0 * std::sin(phi), 6.0 * std::sin(phi), 0.4, 0.4, 0.4));
        }
        finish(std::move(c), true);
    }
    {  // A long smooth path: 1 kHz samples of a sum of three sines per axis (periods 1.3 … 9 s),
       // within ±0.1 m of the centre, with the wrench of Figs. 9–10 varying by ±10 % the same way.
        Case c;
        c.label = "random smooth path: " + std::to_string(random_steps) +
                  " steps at 1 kHz, |p - (0.5, 0.5, 0.5)| <= 0.1 m per axis, w within 10 % of Figs. 9-10's";
        Random rng(20161);
        double amplitude[9][3], omega[9][3], phase[9][3];
        for (int a = 0; a < 9; ++a)
            for (int k = 0; k < 3; ++k) {
                amplitude[a][k] = rng.uniform(0.2, 1.0);
                omega[a][k] = 2 * kPi / rng.uniform(1.3, 9.0);
                phase[a][k] = rng.uniform(0.0, 2 * kPi);
            }
        auto wave = [&](int a, double t) {  // in [-1, 1]
            double v = 0.0, norm = 0.0;
            for (int k = 0; k < 3; ++k) {
                v += amplitude[a][k] * std::sin(omega[a][k] * t + phase[a][k]);
                norm += amplitude[a][k];
            }
            return v / norm;
        };
        const double w0[6] = {5.5, 5.0, 5.5, 0.4, 0.5, 0.4};
        for (std::size_t i = 0; i < random_steps; ++i) {
            const double t = 1e-3 * static_cast<double>(i);
            c.positions.emplace_back(0.5 + 0.1 * wave(0, t), 0.5 + 0.1 * wave(1, t), 0.5 + 0.1 * wave(2, t));
            taut::Wrench w(6);
            for (int k = 0; k < 6; ++k) w[k] = w0[k] * (1.0 + 0.1 * wave(3 + k, t));
            c.wrenches.push_back(w);
        }
        finish(std::move(c), false);
    }
    return out;
}

// Pins the calling thread to the CPU it runs on, so that a trajectory's steps do not migrate.
// Returns the CPU, or -1 when the system refuses.
int pin_this_thread() {
    const int cpu = sched_getcpu();
    if (cpu < 0) return -1;
    cpu_set_t set;
    CPU_ZERO(&set);
    CPU_SET(cpu, &set);
    return sched_setaffinity(0, sizeof(set), &set) == 0 ? cpu : -1;
}

// ---------------------------------------------------------------------------------------------
// Running the methods

struct TautMethod {
    std::string name;
    taut::Method method;
    bool available;
    std::string objective;  // "lp" or "min-norm", as Peer::objective
};

struct Run {  // one method, one stage, one case
    std::string method, stage, objective, reference;
    std::vector<double> ns;         // every sample of every repetition
    std::vector<double> objective_value;  // per problem, from the last repetition (NaN where it failed)
    std::vector<double> tensions;   // per problem (m values), from the last repetition
    std::vector<char> ok;           // per problem: an answer that passed the check below
    std::size_t failures = 0;       // problems without an answer (last repetition)
    std::size_t wrong = 0;          // answers the solver called optimal that fail the check (counted as failures)
    std::size_t verdict_mismatches = 0;  // answer where the reference has none, or the reverse
    long fallbacks = 0;
    double max_diff = NAN;          // lp: max |cᵀT − reference's|; min-norm: max |T − reference's T|∞
    int repeat = 1;
};

struct Progress {
    bool lines = false, quiet = false;
    std::size_t done = 0, total = 0;
    std::string label;
    Clock::time_point last = Clock::now() - std::chrono::seconds(1);
    void step(std::size_t k) {
        done += k;
        const auto now = Clock::now();
        if (now - last < std::chrono::milliseconds(200) && done < total) return;
        last = now;
        if (lines) {
            std::fprintf(stderr, "progress %zu %zu %s\n", done, total, label.c_str());
            std::fflush(stderr);
        } else if (!quiet && isatty(2)) {
            std::fprintf(stderr, "\r  %5.1f%%  %-60s", 100.0 * done / std::max<std::size_t>(total, 1), label.c_str());
            std::fflush(stderr);
        }
    }
    void finish() {
        if (!lines && !quiet && isatty(2)) std::fprintf(stderr, "\r%-80s\r", "");
    }
};

struct Options {
    int repeat = 3, peer_repeat = 3, every = 1;
    std::size_t random = 20000, steps = 20000, random_steps = 20000, solves = 0, verdicts = 0;
    std::string robot_file, json_file, peers_dir, count_only, record_file, family = "paper";
    int grid_count = 41;
    bool peers = true, progress_lines = false, quiet = false, trajectory = false, certificate_hint = true;
};

// An answer passes when it balances w and keeps within the limits to 1e-6 relative (DAQP's and
// GLPK's default feasibility tolerances are of that order; taut's own check is far tighter).
bool answer_holds(const taut::StructureMatrix& A, const taut::Wrench& w, const taut::Tensions& t_min,
                  const taut::Tensions& t_max, const double* T) {
    const int n = static_cast<int>(A.rows()), m = static_cast<int>(A.cols());
    double scale = 1.0 + w.cwiseAbs().maxCoeff();
    for (int j = 0; j < m; ++j) {
        if (!std::isfinite(T[j])) return false;
        scale += A.col(j).cwiseAbs().maxCoeff() * std::fabs(T[j]);
        const double limit_tol = 1e-6 * (1.0 + std::fabs(t_max[j]));
        if (T[j] < t_min[j] - limit_tol || T[j] > t_max[j] + limit_tol) return false;
    }
    for (int i = 0; i < n; ++i) {
        double r = -w[i];
        for (int j = 0; j < m; ++j) r += A(i, j) * T[j];
        if (std::fabs(r) > 1e-6 * scale) return false;
    }
    return true;
}

// Times every method on every problem of c, one solve at a time, and checks the answers.
// through_solver: taut's methods run through a taut::Solver (warm starts kept, as along a
// trajectory); otherwise through solve_untimed, every problem on its own.
std::vector<Run> time_case(const Case& c, const Robot& robot, const std::vector<TautMethod>& methods,
                           std::vector<Peer>& peers, const Options& opt, Progress& progress, bool through_solver) {
    const std::size_t k = c.size();
    const int n = 6, m = static_cast<int>(c.t_min.size());
    taut::Problem prob;
    prob.t_min = c.t_min;
    prob.t_max = c.t_max;
    prob.cost = c.cost;
    prob.A = c.A_of(0);
    prob.w = c.wrenches[0];
    taut::Result result;
    // A little warm-up, so that the first samples do not pay for cold caches.
    for (int i = 0; i < 200; ++i) taut::solve_untimed(prob, taut::Method::OUYANG_SHANG, result);

    // Every timed method of this case, in the order they run on each block of problems.
    struct Timed {
        Run run;
        const TautMethod* method = nullptr;  // taut's, or
        Peer* peer = nullptr;                // a peer's
        taut_peer* handle = nullptr;
        std::unique_ptr<taut::Solver> solver;  // taut's method along a trajectory
        bool pose = false;
        int repeat = 1;
    };
    std::vector<Timed> timed;
    for (const auto& tm : methods) {
        if (!tm.available) continue;
        for (bool pose : {true, false}) {
            if (pose && !c.poses) continue;
            Timed t;
            t.run.method = tm.name;
            t.run.stage = pose ? "pose" : "solve";
            t.run.objective = tm.objective;
            t.method = &tm;
            t.pose = pose;
            t.repeat = opt.repeat;
            if (through_solver) {
                taut::SolverOptions so;
                so.method = tm.method;
                t.solver = std::make_unique<taut::Solver>(robot.geometry, c.t_min.data(), c.t_max.data(), c.cost.data(), so);
            }
            timed.push_back(std::move(t));
        }
    }
    for (auto& peer : peers) {
        if (!peer.available) continue;
        Timed t;
        t.handle = peer.create(n, m, c.t_min.data(), c.t_max.data(), c.cost.data());
        if (!t.handle) {
            peer.available = false;
            peer.reason = "the solver could not create its problem object";
            continue;
        }
        t.run.method = peer.name;
        t.run.stage = "solve";
        t.run.objective = peer.objective;
        t.peer = &peer;
        t.repeat = opt.peer_repeat;
        timed.push_back(std::move(t));
    }
    for (auto& t : timed) {
        t.run.repeat = t.repeat;
        t.run.objective_value.assign(k, NAN);
        t.run.tensions.assign(k * m, NAN);
        t.run.ok.assign(k, 0);
        t.run.ns.reserve(k * t.repeat);
    }

    // The methods take turns on blocks of problems, so that all of them meet the same conditions
    // of a shared machine; within a block each goes through the problems in order (warm starts
    // carry over from the previous problem, across blocks too). Repetitions are whole passes, so no
    // method sees the same few problems twice in a row.
    constexpr std::size_t kBlock = 256;
    double T[taut::kMaxCables];
    double A_buf[taut::kMaxDof * taut::kMaxCables], w_buf[taut::kMaxDof];
    const int passes = std::max(opt.repeat, opt.peer_repeat);
    for (int rep = 0; rep < passes; ++rep) {
        for (std::size_t begin = 0; begin < k; begin += kBlock) {
            const std::size_t end = std::min(k, begin + kBlock);
            for (auto& t : timed) {
                if (rep >= t.repeat) continue;
                const bool last = rep == t.repeat - 1;
                for (std::size_t i = begin; i < end; ++i) {
                    bool ok;
                    double objective = NAN;
                    Clock::time_point start, stop;
                    if (t.method) {
                        const auto& A = c.A_of(i);
                        const auto& w = c.wrenches[i];
                        if (t.solver && t.pose) {
                            start = Clock::now();
                            t.solver->solve(c.positions[i], robot.R, w, result);
                            stop = Clock::now();
                        } else if (t.solver) {
                            start = Clock::now();
                            t.solver->solve(A, w, result);
                            stop = Clock::now();
                        } else if (t.pose) {
                            start = Clock::now();
                            taut::structure_matrix(robot.geometry, c.positions[i], robot.R, prob.A);
                            prob.w = w;
                            taut::solve_untimed(prob, t.method->method, result);
                            stop = Clock::now();
                        } else {
                            // Solve alone: the matrix is copied into the problem before the clock starts.
                            prob.A = A;
                            prob.w = w;
                            start = Clock::now();
                            taut::solve_untimed(prob, t.method->method, result);
                            stop = Clock::now();
                        }
                        ok = taut::succeeded(result.status);
                        objective = result.objective;
                        if (ok) std::copy(result.tensions.data(), result.tensions.data() + m, T);
                    } else {
                        // The peer gets A column-major, as Eigen holds it, copied before the clock starts.
                        const auto& A = c.A_of(i);
                        for (int j = 0; j < m; ++j)
                            for (int r = 0; r < n; ++r) A_buf[j * n + r] = A(r, j);
                        for (int r = 0; r < n; ++r) w_buf[r] = c.wrenches[i][r];
                        start = Clock::now();
                        const int code = t.peer->solve(t.handle, A_buf, w_buf, T, &objective);
                        stop = Clock::now();
                        ok = code == 0;
                    }
                    t.run.ns.push_back(std::chrono::duration<double, std::nano>(stop - start).count());
                    if (last) {
                        if (ok && !answer_holds(c.A_of(i), c.wrenches[i], c.t_min, c.t_max, T)) {
                            ok = false;
                            ++t.run.wrong;
                        }
                        t.run.ok[i] = ok;
                        if (ok) {
                            // The LP objective from the tensions, the same formula for everyone.
                            double cT = 0.0;
                            for (int j = 0; j < m; ++j) cT += c.cost[j] * T[j];
                            t.run.objective_value[i] = cT;
                            std::copy(T, T + m, t.run.tensions.begin() + i * m);
                        } else {
                            ++t.run.failures;
                        }
                    }
                }
                progress.step(end - begin);
            }
        }
    }
    std::vector<Run> runs;
    for (auto& t : timed) {
        if (t.peer) {
            t.run.fallbacks = t.peer->fallbacks(t.handle);
            t.peer->destroy(t.handle);
        }
        runs.push_back(std::move(t.run));
    }

    // Agreement: an LP answer with the Ouyang–Shang optimum (objective), a min-norm answer with
    // taut's min-norm (tensions: the optimum is unique); both with the reference's verdict.
    auto find = [&](const char* name) -> const Run* {
        for (const auto& r : runs)
            if (r.method == name && r.stage == "solve") return &r;
        return nullptr;
    };
    const Run* lp_reference = find("ouyang-shang");
    const Run* qp_reference = find("min-norm");
    for (auto& r : runs) {
        const bool lp = r.objective == "lp";
        const Run* ref = lp ? lp_reference : qp_reference;
        if (!ref) continue;
        r.reference = ref->method;
        double worst = 0.0;
        for (std::size_t i = 0; i < k; ++i) {
            if (r.ok[i] != ref->ok[i]) ++r.verdict_mismatches;
            if (!r.ok[i] || !ref->ok[i]) continue;
            if (lp) {
                worst = std::max(worst, std::fabs(r.objective_value[i] - ref->objective_value[i]));
            } else {
                for (int j = 0; j < m; ++j)
                    worst = std::max(worst, std::fabs(r.tensions[i * m + j] - ref->tensions[i * m + j]));
            }
        }
        r.max_diff = worst;
    }
    return runs;
}

std::size_t progress_work(const Case& c, const std::vector<TautMethod>& methods, const std::vector<Peer>& peers,
                          const Options& opt) {
    std::size_t total = 0;
    for (const auto& tm : methods)
        if (tm.available) total += (c.poses ? 2 : 1) * c.size() * opt.repeat;
    for (const auto& p : peers)
        if (p.available) total += c.size() * opt.peer_repeat;
    return total;
}

// ---------------------------------------------------------------------------------------------
// --count-only: a fixed number of solves, untimed, for an instruction counter (callgrind)

// What taut_bench_count_loop (below, outside this namespace) runs: a taut method, a peer, or
// neither (the empty loop: the same copies and the same checksum, no solve).
struct CountJob {
    std::vector<const taut::StructureMatrix*> As;
    std::vector<const taut::Wrench*> ws;
    std::size_t solves = 0;
    taut::Problem prob;
    const TautMethod* method = nullptr;
    Peer* peer = nullptr;
    taut_peer* handle = nullptr;
    taut::Solver* solver = nullptr;  // the trajectory and workspace families: taut's method through a Solver, warm
    bool without_certificate_hint = false;  // the Solver's Farkas vector forgotten before every solve
    std::size_t infeasible = 0, fallbacks = 0, refined = 0, by_hint = 0;  // tallies of taut's results
    std::vector<double>* record = nullptr;  // --record: each taut solve's status and m tensions
};

double count_loop(CountJob& job) {
    const auto& As = job.As;
    const auto& ws = job.ws;
    auto& prob = job.prob;
    const std::size_t solves = job.solves;
    const TautMethod* method = job.method;
    Peer* peer = job.peer;
    taut_peer* handle = job.handle;
    taut::Result result;
    const int n = 6, m = static_cast<int>(prob.t_min.size());
    double T[taut::kMaxCables], A_buf[taut::kMaxDof * taut::kMaxCables], w_buf[taut::kMaxDof];
    double checksum = 0.0;
    for (std::size_t s = 0; s < solves; ++s) {
        const std::size_t i = s % As.size();
        if (peer) {
            const auto& A = *As[i];
            for (int j = 0; j < m; ++j)
                for (int r = 0; r < n; ++r) A_buf[j * n + r] = A(r, j);
            for (int r = 0; r < n; ++r) w_buf[r] = (*ws[i])[r];
            double objective = 0.0;
            if (peer->solve(handle, A_buf, w_buf, T, &objective) == 0) checksum += objective;
        } else {
            prob.A = *As[i];
            prob.w = *ws[i];
            if (job.solver || method) {
                if (job.solver) {
                    if (job.without_certificate_hint) job.solver->problem().certificate_hint.resize(0);
                    // (read through a const Solver: a written problem() makes the next solve factor A afresh)
                    const taut::Wrench given = std::as_const(*job.solver).problem().certificate_hint;
                    job.solver->solve(prob.A, prob.w, result);
                    job.by_hint += given.size() > 0 && result.certificate.size() == given.size() &&
                                   result.certificate == given;  // the given vector came back
                } else {
                    taut::solve_untimed(prob, method->method, result);
                }
                if (taut::succeeded(result.status)) checksum += result.objective;
                if (job.record) {
                    job.record->push_back(static_cast<double>(result.status));
                    job.record->insert(job.record->end(), result.tensions.data(), result.tensions.data() + m);
                }
                job.infeasible += result.status == taut::Status::INFEASIBLE;
                job.fallbacks += result.info.fallback;
                job.refined += result.info.refined;
            } else {
                checksum += prob.w[0];
            }
        }
    }
    return checksum;
}

}  // namespace

// The solves of --count-only, in one function of its own that callgrind can count alone
// (--toggle-collect=taut_bench_count_loop): exported (ENABLE_EXPORTS in CMakeLists.txt), so that
// its name stays in the dynamic symbol table of an installed, stripped executable.
extern "C" __attribute__((noinline, visibility("default"))) double taut_bench_count_loop(void* job) {
    return count_loop(*static_cast<CountJob*>(job));
}

namespace {

// ---------------------------------------------------------------------------------------------
// Output

std::string json_string(const std::string& s) {
    std::string out = "\"";
    for (char ch : s) {
        if (ch == '"' || ch == '\\') { out += '\\'; out += ch; }
        else if (static_cast<unsigned char>(ch) < 0x20) { char b[8]; std::snprintf(b, sizeof b, "\\u%04x", ch); out += b; }
        else out += ch;
    }
    return out + "\"";
}

std::string json_number(double v) {
    if (!std::isfinite(v)) return "null";
    char b[32];
    std::snprintf(b, sizeof b, "%.9g", v);
    return b;
}

void json_stats(std::ostream& o, const Stats& s) {
    o << "\"median_ns\": " << json_number(s.median) << ", \"p99_ns\": " << json_number(s.p99)
      << ", \"p999_ns\": " << json_number(s.p999) << ", \"worst_ns\": " << json_number(s.worst)
      << ", \"best_ns\": " << json_number(s.best) << ", \"mean_ns\": " << json_number(s.mean)
      << ", \"samples\": " << s.samples;
}

void json_run(std::ostream& o, const Run& r, std::size_t problems) {
    const Stats s = stats_of(r.ns);
    o << "{\"method\": " << json_string(r.method) << ", \"stage\": " << json_string(r.stage)
      << ", \"objective\": " << json_string(r.objective) << ", ";
    json_stats(o, s);
    o << ", \"total_s\": " << json_number(s.mean * problems * 1e-9) << ", \"repeat\": " << r.repeat
      << ", \"failures\": " << r.failures << ", \"wrong_answers\": " << r.wrong
      << ", \"verdict_mismatches\": " << r.verdict_mismatches << ", \"fallbacks\": " << r.fallbacks
      << ", \"reference\": " << json_string(r.reference)
      << ", \"max_objective_difference\": " << json_number(r.objective == "lp" ? r.max_diff : NAN)
      << ", \"max_tension_difference\": " << json_number(r.objective == "lp" ? NAN : r.max_diff) << "}";
}

void json_case(std::ostream& o, const Case& c, const std::vector<Run>& runs, const char* indent) {
    o << "{\"table\": " << c.table << ", \"row\": " << c.row << ", \"label\": " << json_string(c.label)
      << ", \"problems\": " << c.size() << ", \"infeasible\": " << c.infeasible << ", \"results\": [";
    for (std::size_t ri = 0; ri < runs.size(); ++ri) {
        o << (ri ? "," : "") << "\n" << indent << "  ";
        json_run(o, runs[ri], c.size());
    }
    o << "]}";
}

void print_runs(const std::vector<Run>& runs, bool p999) {
    std::printf("%-14s %-6s %10s %10s %s%12s %9s %7s  %s\n", "method", "stage", "median ns", "p99 ns",
                p999 ? " p99.9 ns " : "", "worst ns", "failures", "wrong", "agreement");
    double os_solve = NAN;
    for (const auto& r : runs)
        if (r.method == "ouyang-shang" && r.stage == "solve") os_solve = stats_of(r.ns).median;
    for (const auto& r : runs) {
        const Stats s = stats_of(r.ns);
        std::printf("%-14s %-6s %10.0f %10.0f ", r.method.c_str(), r.stage.c_str(), s.median, s.p99);
        if (p999) std::printf("%10.0f ", s.p999);
        std::printf("%12.0f %9zu %7zu  ", s.worst, r.failures, r.wrong);
        if (!r.reference.empty())
            std::printf("%s %.2e vs %s, %zu verdicts differ", r.objective == "lp" ? "|dobj|" : "|dT|", r.max_diff,
                        r.reference.c_str(), r.verdict_mismatches);
        if (r.stage == "solve" && r.method != "ouyang-shang" && std::isfinite(os_solve))
            std::printf("; %.2fx the ouyang-shang solve", s.median / os_solve);
        std::printf("\n");
    }
}

Options parse(int argc, char** argv) {
    Options o;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        auto value = [&]() -> std::string {
            if (i + 1 >= argc) die(a + " needs a value");
            return argv[++i];
        };
        auto count = [&](const std::string& v, long lo, long hi) {
            char* end = nullptr;
            const long n = std::strtol(v.c_str(), &end, 10);
            if (!end || *end || n < lo || n > hi)
                die(a + " needs an integer from " + std::to_string(lo) + " to " + std::to_string(hi) + ", got '" + v + "'");
            return n;
        };
        if (a == "--repeat") o.repeat = static_cast<int>(count(value(), 1, 1000000));
        else if (a == "--peer-repeat") o.peer_repeat = static_cast<int>(count(value(), 1, 1000000));
        else if (a == "--every") o.every = static_cast<int>(count(value(), 1, 1000000));
        else if (a == "--random") o.random = static_cast<std::size_t>(count(value(), 0, 10000000));
        else if (a == "--trajectory") o.trajectory = true;
        else if (a == "--verdicts") o.verdicts = static_cast<std::size_t>(count(value(), 1, 1000));
        else if (a == "--steps") o.steps = static_cast<std::size_t>(count(value(), 2, 100000000));
        else if (a == "--random-steps") o.random_steps = static_cast<std::size_t>(count(value(), 2, 100000000));
        else if (a == "--count-only") o.count_only = value();
        else if (a == "--record") o.record_file = value();
        else if (a == "--solves") o.solves = static_cast<std::size_t>(count(value(), 1, 1000000000));
        else if (a == "--family") {
            o.family = value();
            if (o.family != "paper" && o.family != "random" && o.family != "trajectory" && o.family != "workspace")
                die("--family needs 'paper', 'random', 'trajectory' or 'workspace', got '" + o.family + "'");
        }
        else if (a == "--grid-count") o.grid_count = static_cast<int>(count(value(), 2, 201));
        else if (a == "--no-certificate-hint") o.certificate_hint = false;
        else if (a == "--robot") o.robot_file = value();
        else if (a == "--json") o.json_file = value();
        else if (a == "--peers-dir") o.peers_dir = value();
        else if (a == "--no-peers") o.peers = false;
        else if (a == "--progress-lines") o.progress_lines = true;
        else if (a == "--quiet") o.quiet = true;
        else if (a == "-h" || a == "--help") {
            std::printf(
                "taut_bench: single-solve timings on the grids of Ouyang & Shang (2016), Tables 1 and 2, and on\n"
                "a family of random problems; with --trajectory, warm-started steps along trajectories.\n\n"
                "  --repeat N        passes over each grid for taut's methods (default 3)\n"
                "  --peer-repeat N   passes over each grid for the peers (default 3)\n"
                "  --every K         use every K-th problem of each grid (default 1: all)\n"
                "  --random N        random 6x8 box-in-box problems in random order, one pass (default 20000;\n"
                "                    0: none)\n"
                "  --verdicts K      instead: each problem of the random family timed K times (taut's\n"
                "                    methods, one after another), the fastest of the K kept per problem,\n"
                "                    and their median and p99 by verdict: the cost of each path without\n"
                "                    the machine's noise\n"
                "  --trajectory      instead: the paper's Figs. 9-11 trajectories and a long random smooth\n"
                "                    path through taut::Solver (warm starts), the thread pinned\n"
                "  --steps N         steps per paper trajectory, walked back and forth (default 20000)\n"
                "  --random-steps N  steps of the random smooth path (default 20000)\n"
                "  --count-only NAME instead: --solves N solves of one method or peer (or 'empty': the loop\n"
                "                    alone), untimed, in taut_bench_count_loop(), for valgrind\n"
                "                    --tool=callgrind --toggle-collect=taut_bench_count_loop\n"
                "  --solves N        solves for --count-only (default: one pass over the family)\n"
                "  --record FILE     --count-only with a taut method: write each solve's status and its m\n"
                "                    tensions to FILE as raw doubles, to compare two builds bit for bit\n"
                "  --family F        --count-only's problems: paper (Tables 1 and 2, grid order), random,\n"
                "                    trajectory (Figs. 9-10 walked for --steps steps, through a\n"
                "                    taut::Solver with warm starts), or workspace (the workspace sweep's\n"
                "                    grid, --grid-count N points per axis (default 41), through a Solver)\n"
                "  --no-certificate-hint  trajectory and workspace: the Solver forgets the last infeasible\n"
                "                    pose's Farkas vector before every solve (types.hpp, certificate_hint)\n"
                "  --robot FILE      robot in taut_bench's text format (default: the paper's robot)\n"
                "  --json FILE       write every figure as JSON to FILE\n"
                "  --peers-dir DIR   where the taut_peer_*.so plugins are (default: beside this program)\n"
                "  --no-peers        time taut only\n"
                "  --progress-lines  progress as 'progress DONE TOTAL LABEL' lines on stderr\n"
                "  --quiet           no summary on stdout\n");
            std::exit(0);
        } else die("unknown argument '" + a + "' (see --help)");
    }
    return o;
}

std::string json_peers(const std::vector<Peer>& peers) {
    std::ostringstream o;
    o << "[";
    for (std::size_t i = 0; i < peers.size(); ++i) {
        const auto& p = peers[i];
        o << (i ? ", " : "") << "\n    {\"name\": " << json_string(p.name) << ", \"available\": "
          << (p.available ? "true" : "false") << ", \"objective\": " << json_string(p.objective);
        if (p.available) o << ", \"version\": " << json_string(p.version) << ", \"settings\": " << json_string(p.settings);
        else o << ", \"reason\": " << json_string(p.reason);
        o << "}";
    }
    o << "]";
    return o.str();
}

}  // namespace

int main(int argc, char** argv) {
    const Options opt = parse(argc, argv);
    Robot robot = opt.robot_file.empty() ? paper_robot() : read_robot(opt.robot_file);
    robot.R = taut::rotation_zyx(robot.euler_deg[0] * kPi / 180, robot.euler_deg[1] * kPi / 180,
                                 robot.euler_deg[2] * kPi / 180);
    const int n = 6, m = robot.geometry.n_cables();

    // Which of taut's methods this build has: a method it lacks answers INVALID_INPUT.
    std::vector<TautMethod> methods = {{"ouyang-shang", taut::Method::OUYANG_SHANG, true, "lp"},
                                       {"simplex", taut::Method::SIMPLEX, false, "lp"},
                                       {"min-norm", taut::Method::MIN_NORM, false, "min-norm"}};
    {
        const std::vector<Case> first = paper_cases(robot, 1000);
        taut::Problem p;
        p.A = first[0].A_of(0);
        p.w = first[0].wrenches[0];
        p.t_min = robot.t_min;
        p.t_max = robot.t_max;
        p.cost = robot.cost;
        for (auto& tm : methods) {
            taut::Result r;
            taut::solve_untimed(p, tm.method, r);
            tm.available = r.status != taut::Status::INVALID_INPUT;
        }
    }

    const std::string built_peers = TAUT_BENCH_PEERS;
    const std::string dir = opt.peers_dir.empty() ? executable_dir() : opt.peers_dir;
    std::vector<Peer> peers;
    for (const char* name : {"glpk", "qpoases", "daqp-lp", "daqp-lp-warm", "daqp-qp", "daqp-qp-warm"}) {
        if (!opt.peers) {
            Peer p;
            p.name = name;
            p.reason = "--no-peers";
            peers.push_back(p);
            continue;
        }
        const bool built = built_peers.find(std::string(",") + name + ",") != std::string::npos;
        peers.push_back(load_peer(name, dir, built));
    }

    if (!opt.count_only.empty()) {
        std::vector<Case> cases;
        if (opt.family == "paper") cases = paper_cases(robot, opt.every);
        else if (opt.family == "trajectory") cases.push_back(trajectory_cases(robot, opt.steps, 0).front());
        else if (opt.family == "workspace") cases.push_back(workspace_case(robot, opt.grid_count));
        else cases.push_back(random_case(opt.random ? opt.random : 2000, 2016));
        std::vector<const taut::StructureMatrix*> As;
        std::vector<const taut::Wrench*> ws;
        for (const auto& c : cases)
            for (std::size_t i = 0; i < c.size(); ++i) {
                As.push_back(&c.A_of(i));
                ws.push_back(&c.wrenches[i]);
            }
        const TautMethod* method = nullptr;
        Peer* peer = nullptr;
        for (const auto& tm : methods)
            if (tm.name == opt.count_only && tm.available) method = &tm;
        for (auto& p : peers)
            if (p.name == opt.count_only && p.available) peer = &p;
        if (!method && !peer && opt.count_only != "empty")
            die("--count-only " + opt.count_only + ": not an available method or peer of this build");
        CountJob job;
        job.As = std::move(As);
        job.ws = std::move(ws);
        job.prob.t_min = cases[0].t_min;
        job.prob.t_max = cases[0].t_max;
        job.prob.cost = cases[0].cost;
        job.method = method;
        job.peer = peer;
        job.handle = peer ? peer->create(n, static_cast<int>(job.prob.t_min.size()), job.prob.t_min.data(),
                                         job.prob.t_max.data(), job.prob.cost.data())
                          : nullptr;
        if (peer && !job.handle) die("--count-only " + opt.count_only + ": the peer could not create its problem object");
        std::unique_ptr<taut::Solver> solver;
        if ((opt.family == "trajectory" || opt.family == "workspace") && method) {
            taut::SolverOptions so;
            so.method = method->method;
            solver = std::make_unique<taut::Solver>(n, static_cast<int>(job.prob.t_min.size()), job.prob.t_min.data(),
                                                    job.prob.t_max.data(), job.prob.cost.data(), so);
            job.solver = solver.get();
            job.without_certificate_hint = !opt.certificate_hint;
        }
        const std::size_t solves = job.solves = opt.solves ? opt.solves : job.As.size();
        std::vector<double> record;
        if (!opt.record_file.empty()) {
            if (!method) die("--record needs --count-only with one of taut's methods");
            record.reserve(solves * (1 + job.prob.t_min.size()));
            job.record = &record;
        }
        const double checksum = taut_bench_count_loop(&job);
        if (!opt.record_file.empty()) {
            std::FILE* f = std::fopen(opt.record_file.c_str(), "wb");
            if (!f || std::fwrite(record.data(), sizeof(double), record.size(), f) != record.size() || std::fclose(f) != 0)
                die("--record " + opt.record_file + ": could not write it");
        }
        if (peer) peer->destroy(job.handle);
        std::printf("count-only %s: %zu solves on the %s family (%zu problems), checksum %.17g\n",
                    opt.count_only.c_str(), solves, opt.family.c_str(), job.As.size(), checksum);
        if (method)
            std::printf("  %zu infeasible, %zu checked by the simplex (fallback), %zu refined by the exactness step; "
                        "%zu proved by the previous pose's certificate\n",
                        job.infeasible, job.fallbacks, job.refined, job.by_hint);
        return 0;
    }

    if (opt.verdicts) {
        pin_this_thread();
        const Case c = random_case(opt.random ? opt.random : 20000, 2016);
        taut::Problem prob;
        prob.t_min = c.t_min;
        prob.t_max = c.t_max;
        prob.cost = c.cost;
        taut::Result result;
        std::printf("taut_bench %s --verdicts %zu: %zu random problems, each timed %zu times, the fastest kept\n",
                    taut::kVersion, opt.verdicts, c.size(), opt.verdicts);
        std::printf("%-14s %-10s %8s %10s %10s %10s\n", "method", "verdict", "problems", "median ns", "p99 ns", "p99/all");
        for (const auto& tm : methods) {
            if (!tm.available) continue;
            std::vector<double> fastest(c.size(), INFINITY);
            std::vector<char> infeasible(c.size(), 0);
            for (std::size_t pass = 0; pass < opt.verdicts; ++pass)
                for (std::size_t i = 0; i < c.size(); ++i) {
                    prob.A = c.A_of(i);
                    prob.w = c.wrenches[i];
                    const auto start = Clock::now();
                    taut::solve_untimed(prob, tm.method, result);
                    const auto stop = Clock::now();
                    fastest[i] = std::min(fastest[i], std::chrono::duration<double, std::nano>(stop - start).count());
                    infeasible[i] = result.status == taut::Status::INFEASIBLE;
                }
            const double all_median = stats_of(fastest).median;
            for (int v = 0; v < 3; ++v) {
                std::vector<double> d;
                for (std::size_t i = 0; i < c.size(); ++i)
                    if (v == 2 || infeasible[i] == v) d.push_back(fastest[i]);
                if (d.empty()) continue;
                const Stats st = stats_of(d);
                std::printf("%-14s %-10s %8zu %10.0f %10.0f %9.2fx\n", tm.name.c_str(),
                            v == 0 ? "feasible" : v == 1 ? "infeasible" : "all", st.samples, st.median, st.p99,
                            st.p99 / all_median);
            }
        }
        return 0;
    }

    if (opt.trajectory) {
        const int cpu = pin_this_thread();
        std::vector<Case> cases = trajectory_cases(robot, opt.steps, opt.random_steps);
        Progress progress;
        progress.lines = opt.progress_lines;
        progress.quiet = opt.quiet;
        for (const auto& c : cases) progress.total += progress_work(c, methods, peers, opt);
        const double overhead = timer_overhead_ns();
        const auto wall_start = Clock::now();
        std::vector<std::vector<Run>> runs;
        for (auto& c : cases) {
            progress.label = c.label.substr(0, c.label.find(':'));
            runs.push_back(time_case(c, robot, methods, peers, opt, progress, true));
            for (const auto& r : runs.back())
                if (r.method == "ouyang-shang" && r.stage == "solve") c.infeasible = r.failures;
        }
        progress.finish();
        const double wall = std::chrono::duration<double>(Clock::now() - wall_start).count();
        if (!opt.json_file.empty()) {
            std::ofstream o(opt.json_file);
            if (!o) die("--json " + opt.json_file + ": cannot write the file");
            o << "{\n  \"program\": \"taut_bench --trajectory\",\n  \"taut_version\": " << json_string(taut::kVersion)
              << ",\n  \"build\": " << json_string(TAUT_BENCH_BUILD_INFO)
              << ",\n  \"timer\": \"std::chrono::steady_clock around each step\""
              << ",\n  \"timer_overhead_ns\": " << json_number(overhead) << ",\n  \"pinned_cpu\": " << cpu
              << ",\n  \"repeat\": " << opt.repeat << ",\n  \"peer_repeat\": " << opt.peer_repeat
              << ",\n  \"wall_s\": " << json_number(wall) << ",\n  \"robot\": {\"name\": " << json_string(robot.name)
              << ", \"cables\": " << m << "},\n  \"peers\": " << json_peers(peers) << ",\n  \"trajectories\": [";
            for (std::size_t ci = 0; ci < cases.size(); ++ci) {
                o << (ci ? "," : "") << "\n    ";
                json_case(o, cases[ci], runs[ci], "    ");
            }
            o << "]\n}\n";
        }
        if (!opt.quiet) {
            std::printf("taut_bench %s --trajectory: robot %s, %d cables; taut through taut::Solver (warm starts),\n"
                        "the peers warm-started as they say below; thread pinned to CPU %d; timer overhead %.0f ns "
                        "(included).\n",
                        taut::kVersion, robot.name.c_str(), m, cpu, overhead);
            for (std::size_t ci = 0; ci < cases.size(); ++ci) {
                std::printf("\n%s: %zu steps, %zu infeasible\n", cases[ci].label.c_str(), cases[ci].size(),
                            cases[ci].infeasible);
                print_runs(runs[ci], true);
            }
            for (const auto& p : peers)
                if (p.available) std::printf("%s %s: %s\n", p.name.c_str(), p.version.c_str(), p.settings.c_str());
                else std::printf("%-14s skipped: %s\n", p.name.c_str(), p.reason.c_str());
            std::printf("wall time %.1f s\n", wall);
        }
        return 0;
    }

    std::vector<Case> cases = paper_cases(robot, opt.every);
    const bool with_random = opt.random > 0;
    Case random = with_random ? random_case(opt.random, 2016) : Case();
    // One pass over the random family for everyone: its 20,000 problems give enough samples, and a
    // warm start has nothing to carry from one pass to the next.
    Options once = opt;
    once.repeat = once.peer_repeat = 1;

    Progress progress;
    progress.lines = opt.progress_lines;
    progress.quiet = opt.quiet;
    for (const auto& c : cases) progress.total += progress_work(c, methods, peers, opt);
    if (with_random) progress.total += progress_work(random, methods, peers, once);

    const double overhead = timer_overhead_ns();
    std::vector<std::vector<Run>> runs(cases.size());
    const auto wall_start = Clock::now();
    for (std::size_t ci = 0; ci < cases.size(); ++ci) {
        progress.label = "table " + std::to_string(cases[ci].table) + " row " + std::to_string(cases[ci].row);
        runs[ci] = time_case(cases[ci], robot, methods, peers, opt, progress, false);
    }
    std::vector<Run> random_runs;
    if (with_random) {
        progress.label = "random family";
        random_runs = time_case(random, robot, methods, peers, once, progress, false);
        for (const auto& r : random_runs)
            if (r.method == "ouyang-shang" && r.stage == "solve") random.infeasible = r.failures;
    }
    progress.finish();
    const double wall = std::chrono::duration<double>(Clock::now() - wall_start).count();

    // Pooled over the paper's grids ("all"), per table, and the random family.
    struct Pool {
        std::string method, stage, table;
        Run merged;
    };
    std::vector<Pool> pools;
    auto add = [&](const std::string& table, const Run& r) {
        auto it = std::find_if(pools.begin(), pools.end(), [&](const Pool& p) {
            return p.method == r.method && p.stage == r.stage && p.table == table;
        });
        if (it == pools.end()) {
            Pool p{r.method, r.stage, table, Run()};
            p.merged.method = r.method;
            p.merged.stage = r.stage;
            p.merged.objective = r.objective;
            p.merged.reference = r.reference;
            p.merged.repeat = r.repeat;
            p.merged.max_diff = 0.0;
            pools.push_back(std::move(p));
            it = pools.end() - 1;
        }
        Run& g = it->merged;
        g.ns.insert(g.ns.end(), r.ns.begin(), r.ns.end());
        g.failures += r.failures;
        g.wrong += r.wrong;
        g.verdict_mismatches += r.verdict_mismatches;
        g.fallbacks += r.fallbacks;
        if (std::isfinite(r.max_diff)) g.max_diff = std::max(g.max_diff, r.max_diff);
    };
    for (const char* table : {"all", "1", "2"})
        for (std::size_t ci = 0; ci < cases.size(); ++ci) {
            if (std::string(table) != "all" && std::to_string(cases[ci].table) != table) continue;
            for (const auto& r : runs[ci]) add(table, r);
        }
    for (const auto& r : random_runs) add("random", r);

    if (!opt.json_file.empty()) {
        std::ofstream o(opt.json_file);
        if (!o) die("--json " + opt.json_file + ": cannot write the file");
        o << "{\n  \"program\": \"taut_bench\",\n  \"taut_version\": " << json_string(taut::kVersion)
          << ",\n  \"build\": " << json_string(TAUT_BENCH_BUILD_INFO)
#ifdef __VERSION__
          << ",\n  \"compiler\": " << json_string(__VERSION__)
#endif
          << ",\n  \"timer\": \"std::chrono::steady_clock around each solve\""
          << ",\n  \"timer_overhead_ns\": " << json_number(overhead) << ",\n  \"repeat\": " << opt.repeat
          << ",\n  \"peer_repeat\": " << opt.peer_repeat << ",\n  \"every\": " << opt.every
          << ",\n  \"wall_s\": " << json_number(wall) << ",\n  \"robot\": {\"name\": " << json_string(robot.name)
          << ", \"cables\": " << m << ", \"orientation_zyx_deg\": [" << robot.euler_deg[0] << ", "
          << robot.euler_deg[1] << ", " << robot.euler_deg[2] << "]},\n  \"wrench_convention\": "
          << json_string("the tables' external wrench is used as w of A*T = w") << ",\n  \"methods\": [";
        for (std::size_t i = 0; i < methods.size(); ++i)
            o << (i ? ", " : "") << "{\"name\": " << json_string(methods[i].name)
              << ", \"available\": " << (methods[i].available ? "true" : "false")
              << ", \"objective\": " << json_string(methods[i].objective)
              << (methods[i].available ? "" : ", \"reason\": \"not in this build of taut\"") << "}";
        o << "],\n  \"peers\": " << json_peers(peers) << ",\n  \"cases\": [";
        for (std::size_t ci = 0; ci < cases.size(); ++ci) {
            o << (ci ? "," : "") << "\n    ";
            json_case(o, cases[ci], runs[ci], "    ");
        }
        o << "],\n  \"random\": ";
        if (with_random) {
            json_case(o, random, random_runs, "  ");
            o << ",\n  \"random_family\": {\"seed\": 2016, \"t_min\": " << kRandomTMin << ", \"t_max\": " << kRandomTMax
              << ", \"force\": " << kRandomForce << "}";
        } else {
            o << "null";
        }
        o << ",\n  \"pooled\": [";
        for (std::size_t i = 0; i < pools.size(); ++i) {
            const auto& p = pools[i];
            o << (i ? "," : "") << "\n    {\"table\": "
              << (p.table == "1" || p.table == "2" ? p.table : json_string(p.table)) << ", ";
            std::ostringstream one;
            json_run(one, p.merged, 0);
            o << one.str().substr(1);  // the run's fields after the table
        }
        o << "]\n}\n";
    }

    if (!opt.quiet) {
        std::printf("taut_bench %s: Ouyang & Shang (2016) Tables 1 and 2, robot %s, %d cables\n", taut::kVersion,
                    robot.name.c_str(), m);
        std::printf("w of A*T = w is the tables' external wrench. Timer overhead %.0f ns (included).\n", overhead);
        std::printf("taut: %d pass(es) per grid; peers: %d pass(es); every %d-th problem.\n\n", opt.repeat,
                    opt.peer_repeat, opt.every);
        std::vector<Run> all;
        for (const auto& p : pools)
            if (p.table == "all") all.push_back(p.merged);
        print_runs(all, false);
        if (with_random) {
            std::printf("\n%s: %zu problems, %zu infeasible (ouyang-shang's verdict)\n", random.label.c_str(),
                        random.size(), random.infeasible);
            print_runs(random_runs, false);
        }
        std::printf("\n");
        for (const auto& tm : methods)
            if (!tm.available) std::printf("%-14s skipped: not in this build of taut\n", tm.name.c_str());
        for (const auto& p : peers)
            if (!p.available) std::printf("%-14s skipped: %s\n", p.name.c_str(), p.reason.c_str());
        for (const auto& p : peers)
            if (p.available) std::printf("%s %s: %s\n", p.name.c_str(), p.version.c_str(), p.settings.c_str());
        std::printf("wall time %.1f s\n", wall);
    }
    return 0;
}
