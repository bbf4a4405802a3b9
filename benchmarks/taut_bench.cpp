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
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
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
    int table = 0, row = 0;
    std::string label;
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
    p.file = dir + "/taut_peer_" + name + ".so";
    if (!built) {
        p.reason = name == "glpk" ? "not built: GLPK was not found when taut was built (apt-get install libglpk-dev, then rebuild)"
                                  : "not built: qpOASES was not found when taut was built (pip install cmeel-qpoases, then rebuild)";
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
    p.available = true;
    return p;
}

// ---------------------------------------------------------------------------------------------
// Timing

struct Stats {
    double median = NAN, p99 = NAN, worst = NAN, mean = NAN, best = NAN;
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

struct Run {  // one method, one stage, one case
    std::string method, stage;
    std::vector<double> ns;         // every sample of every repetition
    std::vector<double> objective;  // per problem, from the last repetition (NaN where it failed)
    std::size_t failures = 0;       // problems without an optimum (last repetition)
    long fallbacks = 0;
    double max_diff = NAN;          // max |objective − Ouyang–Shang objective|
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
    std::string robot_file, json_file, peers_dir;
    bool peers = true, progress_lines = false, quiet = false;
};

Options parse(int argc, char** argv) {
    Options o;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        auto value = [&]() -> std::string {
            if (i + 1 >= argc) die(a + " needs a value");
            return argv[++i];
        };
        auto positive = [&](const std::string& v) {
            char* end = nullptr;
            const long n = std::strtol(v.c_str(), &end, 10);
            if (!end || *end || n < 1 || n > 1000000) die(a + " needs a positive integer, got '" + v + "'");
            return static_cast<int>(n);
        };
        if (a == "--repeat") o.repeat = positive(value());
        else if (a == "--peer-repeat") o.peer_repeat = positive(value());
        else if (a == "--every") o.every = positive(value());
        else if (a == "--robot") o.robot_file = value();
        else if (a == "--json") o.json_file = value();
        else if (a == "--peers-dir") o.peers_dir = value();
        else if (a == "--no-peers") o.peers = false;
        else if (a == "--progress-lines") o.progress_lines = true;
        else if (a == "--quiet") o.quiet = true;
        else if (a == "-h" || a == "--help") {
            std::printf(
                "taut_bench: single-solve timings on the grids of Ouyang & Shang (2016), Tables 1 and 2.\n\n"
                "  --repeat N        passes over each grid for taut's methods (default 3)\n"
                "  --peer-repeat N   passes over each grid for the peers (default 3)\n"
                "  --every K         use every K-th problem of each grid (default 1: all)\n"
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
      << ", \"worst_ns\": " << json_number(s.worst) << ", \"best_ns\": " << json_number(s.best)
      << ", \"mean_ns\": " << json_number(s.mean) << ", \"samples\": " << s.samples;
}

}  // namespace

int main(int argc, char** argv) {
    const Options opt = parse(argc, argv);
    Robot robot = opt.robot_file.empty() ? paper_robot() : read_robot(opt.robot_file);
    robot.R = taut::rotation_zyx(robot.euler_deg[0] * kPi / 180, robot.euler_deg[1] * kPi / 180,
                                 robot.euler_deg[2] * kPi / 180);
    const int n = 6, m = robot.geometry.n_cables();
    std::vector<Case> cases = paper_cases(robot, opt.every);

    // Which of taut's methods this build has: a method it lacks answers INVALID_INPUT.
    struct TautMethod { std::string name; taut::Method method; bool available; };
    std::vector<TautMethod> methods = {{"ouyang-shang", taut::Method::OUYANG_SHANG, true},
                                       {"simplex", taut::Method::SIMPLEX, false}};
    {
        taut::Problem p;
        p.A = cases[0].A_of(0);
        p.w = cases[0].wrenches[0];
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
    for (const char* name : {"glpk", "qpoases"}) {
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

    // Work, for the progress display.
    Progress progress;
    progress.lines = opt.progress_lines;
    progress.quiet = opt.quiet;
    for (const auto& c : cases) {
        for (const auto& tm : methods)
            if (tm.available) progress.total += 2 * c.size() * opt.repeat;
        for (const auto& p : peers)
            if (p.available) progress.total += c.size() * opt.peer_repeat;
    }

    const double overhead = timer_overhead_ns();
    std::vector<std::vector<Run>> runs(cases.size());
    const auto wall_start = Clock::now();

    for (std::size_t ci = 0; ci < cases.size(); ++ci) {
        const Case& c = cases[ci];
        const std::size_t k = c.size();
        const std::string where = "table " + std::to_string(c.table) + " row " + std::to_string(c.row);
        progress.label = where;
        taut::Problem prob;
        prob.t_min = robot.t_min;
        prob.t_max = robot.t_max;
        prob.cost = robot.cost;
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
            bool pose = false;
            int repeat = 1;
        };
        std::vector<Timed> timed;
        for (const auto& tm : methods) {
            if (!tm.available) continue;
            for (bool pose : {true, false}) {
                Timed t;
                t.run.method = tm.name;
                t.run.stage = pose ? "pose" : "solve";
                t.method = &tm;
                t.pose = pose;
                t.repeat = opt.repeat;
                timed.push_back(std::move(t));
            }
        }
        for (auto& peer : peers) {
            if (!peer.available) continue;
            Timed t;
            t.handle = peer.create(n, m, robot.t_min.data(), robot.t_max.data(), robot.cost.data());
            if (!t.handle) {
                peer.available = false;
                peer.reason = "the solver could not create its problem object";
                continue;
            }
            t.run.method = peer.name;
            t.run.stage = "solve";
            t.peer = &peer;
            t.repeat = opt.peer_repeat;
            timed.push_back(std::move(t));
        }
        for (auto& t : timed) {
            t.run.repeat = t.repeat;
            t.run.objective.assign(k, NAN);
            t.run.ns.reserve(k * t.repeat);
        }

        // The methods take turns on blocks of problems, so that all of them meet the same
        // conditions of a shared machine; within a block each goes through the problems in grid
        // order (the peers warm-start from the previous problem, across blocks too). Repetitions
        // are whole passes over the grid, so no method sees the same few problems twice in a row.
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
                    {
                    for (std::size_t i = begin; i < end; ++i) {
                        bool ok;
                        double objective = NAN;
                        Clock::time_point start, stop;
                        if (t.method && t.pose) {
                            start = Clock::now();
                            taut::structure_matrix(robot.geometry, c.positions[i], robot.R, prob.A);
                            prob.w = c.wrenches[i];
                            taut::solve_untimed(prob, t.method->method, result);
                            stop = Clock::now();
                            ok = taut::succeeded(result.status);
                            objective = result.objective;
                        } else if (t.method) {
                            // Solve alone: the matrix is copied into the problem before the clock starts.
                            prob.A = c.A_of(i);
                            prob.w = c.wrenches[i];
                            start = Clock::now();
                            taut::solve_untimed(prob, t.method->method, result);
                            stop = Clock::now();
                            ok = taut::succeeded(result.status);
                            objective = result.objective;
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
                            t.run.objective[i] = ok ? objective : NAN;
                            if (!ok) ++t.run.failures;
                        }
                    }
                        progress.step(end - begin);
                    }
                }
            }
        }
        for (auto& t : timed) {
            if (t.peer) {
                t.run.fallbacks = t.peer->fallbacks(t.handle);
                t.peer->destroy(t.handle);
            }
            runs[ci].push_back(std::move(t.run));
        }

        // Agreement with the Ouyang–Shang optimum (its "solve" run).
        const Run* reference = nullptr;
        for (const auto& r : runs[ci])
            if (r.method == "ouyang-shang" && r.stage == "solve") reference = &r;
        for (auto& r : runs[ci]) {
            double worst = 0.0;
            for (std::size_t i = 0; i < c.size(); ++i) {
                const double a = r.objective[i], b = reference->objective[i];
                if (std::isnan(a) || std::isnan(b)) continue;
                worst = std::max(worst, std::fabs(a - b));
            }
            r.max_diff = worst;
        }
    }
    progress.finish();
    const double wall = std::chrono::duration<double>(Clock::now() - wall_start).count();

    // Pooled over all cases, per method and stage; and per table.
    struct Pool { std::string method, stage; int table; std::vector<double> ns; std::size_t failures = 0; double max_diff = 0; long fallbacks = 0; };
    std::vector<Pool> pools;
    for (int table : {0, 1, 2})
        for (std::size_t ci = 0; ci < cases.size(); ++ci) {
            if (table && cases[ci].table != table) continue;
            for (const auto& r : runs[ci]) {
                auto it = std::find_if(pools.begin(), pools.end(), [&](const Pool& p) {
                    return p.method == r.method && p.stage == r.stage && p.table == table;
                });
                if (it == pools.end()) { pools.push_back({r.method, r.stage, table, {}, 0, 0.0, 0}); it = pools.end() - 1; }
                it->ns.insert(it->ns.end(), r.ns.begin(), r.ns.end());
                it->failures += r.failures;
                it->max_diff = std::max(it->max_diff, r.max_diff);
                it->fallbacks += r.fallbacks;
            }
        }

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
              << (methods[i].available ? "" : ", \"reason\": \"not in this build of taut\"") << "}";
        o << "],\n  \"peers\": [";
        for (std::size_t i = 0; i < peers.size(); ++i) {
            const auto& p = peers[i];
            o << (i ? ", " : "") << "\n    {\"name\": " << json_string(p.name) << ", \"available\": "
              << (p.available ? "true" : "false");
            if (p.available) o << ", \"version\": " << json_string(p.version) << ", \"settings\": " << json_string(p.settings);
            else o << ", \"reason\": " << json_string(p.reason);
            o << "}";
        }
        o << "],\n  \"cases\": [";
        for (std::size_t ci = 0; ci < cases.size(); ++ci) {
            const auto& c = cases[ci];
            o << (ci ? "," : "") << "\n    {\"table\": " << c.table << ", \"row\": " << c.row << ", \"label\": "
              << json_string(c.label) << ", \"problems\": " << c.size() << ", \"results\": [";
            for (std::size_t ri = 0; ri < runs[ci].size(); ++ri) {
                const auto& r = runs[ci][ri];
                const Stats s = stats_of(r.ns);
                o << (ri ? "," : "") << "\n      {\"method\": " << json_string(r.method) << ", \"stage\": "
                  << json_string(r.stage) << ", ";
                json_stats(o, s);
                o << ", \"total_s\": " << json_number(s.mean * c.size() * 1e-9) << ", \"repeat\": " << r.repeat
                  << ", \"failures\": " << r.failures << ", \"fallbacks\": " << r.fallbacks
                  << ", \"max_objective_difference\": " << json_number(r.max_diff) << "}";
            }
            o << "]}";
        }
        o << "],\n  \"pooled\": [";
        for (std::size_t i = 0; i < pools.size(); ++i) {
            const auto& p = pools[i];
            o << (i ? "," : "") << "\n    {\"table\": " << (p.table ? std::to_string(p.table) : "\"all\"")
              << ", \"method\": " << json_string(p.method) << ", \"stage\": " << json_string(p.stage) << ", ";
            json_stats(o, stats_of(p.ns));
            o << ", \"failures\": " << p.failures << ", \"fallbacks\": " << p.fallbacks
              << ", \"max_objective_difference\": " << json_number(p.max_diff) << "}";
        }
        o << "]\n}\n";
    }

    if (!opt.quiet) {
        std::printf("taut_bench %s: Ouyang & Shang (2016) Tables 1 and 2, robot %s, %d cables\n", taut::kVersion,
                    robot.name.c_str(), m);
        std::printf("w of A*T = w is the tables' external wrench. Timer overhead %.0f ns (included).\n", overhead);
        std::printf("taut: %d pass(es) per grid; peers: %d pass(es); every %d-th problem.\n\n", opt.repeat,
                    opt.peer_repeat, opt.every);
        std::printf("%-14s %-6s %10s %10s %12s %9s %14s\n", "method", "stage", "median ns", "p99 ns", "worst ns",
                    "failures", "max |dobj| N");
        double os_solve = NAN;
        for (const auto& p : pools)
            if (p.table == 0 && p.method == "ouyang-shang" && p.stage == "solve") os_solve = stats_of(p.ns).median;
        for (const auto& p : pools) {
            if (p.table != 0) continue;
            const Stats s = stats_of(p.ns);
            std::printf("%-14s %-6s %10.0f %10.0f %12.0f %9zu %14.2e", p.method.c_str(), p.stage.c_str(), s.median,
                        s.p99, s.worst, p.failures, p.max_diff);
            if (p.method != "ouyang-shang" && p.stage == "solve") std::printf("   %.1fx the Ouyang-Shang solve", s.median / os_solve);
            std::printf("\n");
        }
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
