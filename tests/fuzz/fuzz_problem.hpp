// The fuzz target's two halves, shared by fuzz_solve.cpp (libFuzzer) and fuzz_replay.cpp (prints a
// reproducer as a readable problem): decode bytes into a Problem and a Method, and check what
// solve() must guarantee on any input.
//
// Byte format (every byte string decodes; missing bytes read as 0):
//   header     n = 1 + b % 6;  m = clamp(n + (b % 13) − 2, 0, 16), so r = m − n runs from −2 to 10
//              (m < n, r = 0 and m = 0 included); method = b % 10 (every taut::Method);
//              flags (below); A scale 10^(b % 19 − 6) and tension scale 10^(b % 19 − 6) (1e-6 … 1e12)
//   value(s)   RAW: 8 bytes, a little-endian double; otherwise a signed 16-bit integer / 256 · s
//   A          per column a mode byte: 4 an exact duplicate of an earlier column, 5 a zero column,
//              6 an earlier column times (1 + ε) plus ε on one entry (near-parallel, ε = 10^−(3…15)),
//              7 a plain column times an extra 10^(−6 … 12), else plain (n values)
//   limits     per cable (SCALAR_LIMITS: once for all): RAW: t_min, t_max as read (any order, any sign);
//              else t_min ≥ 0 and a width mode: zero width, t_max = 1e12 (the user's "no limit"),
//              [0, wide], or t_min + a positive width
//   w          FEASIBLE_W: A·T0 with T0 within the limits (each entry at t_min, at t_max or between),
//              optionally pushed by a random wrench; else n values
//   cost       COST_READ: m values (unscaled); else all ones
//   weights    WEIGHTS: m positive values; t_ref (T_REF): m values times the tension scale
//   preferred  PREFERRED: two indices in −1 … m (m and repeats are bad input)
//   corruption CORRUPT: one entry made NaN or inf, two limits swapped, a weight ≤ 0, or a vector of
//              the wrong length, so that bad input is exercised too
//
// The guarantees (violated_invariant), from solve.hpp and types.hpp:
//   * the status is one of the Status table and not NOT_RUN;
//   * check_problem objects exactly when the problem breaks a rule of types.hpp (checked here
//     independently: well_formed), and the argument and index it names are really wrong;
//   * INVALID_INPUT exactly when check_problem objects or the method (AUTO resolved) does not
//     handle r = m − n;
//   * a failure leaves every tension NaN; after a run on valid input result.method is not AUTO;
//   * a success: result.method is the method that ran, every tension finite and within
//     [t_min, t_max] exactly, and ‖A·T − w‖∞ ≤ 1e-9 · max(1 + ‖w‖∞, max_i Σ_j |A_ij T_j|),
//     recomputed here in long double;
//   * strict only (TAUT_FUZZ_STRICT=1): no INFEASIBLE when w was built from tensions T0 within the limits.
// fuzz_solve.cpp adds: no crash, no sanitizer report, no failed assertion, no heap use in solve().
#pragma once

#include "taut/taut.hpp"

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstdio>
#include <cstring>
#include <string>
#include <utility>

namespace taut_fuzz {

using namespace taut;

enum Flag : std::uint8_t {
    RAW = 1,
    FEASIBLE_W = 2,
    WEIGHTS = 4,
    T_REF = 8,
    COST_READ = 16,
    PREFERRED = 32,
    CORRUPT = 64,
    SCALAR_LIMITS = 128,
};

class Bytes {
public:
    Bytes(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}
    std::uint8_t byte() noexcept { return pos_ < size_ ? data_[pos_++] : 0; }
    std::int16_t int16() noexcept {
        const std::uint16_t lo = byte(), hi = byte();
        return static_cast<std::int16_t>(static_cast<std::uint16_t>(lo | (hi << 8)));
    }
    std::uint16_t uint16() noexcept { return static_cast<std::uint16_t>(int16()); }
    double raw() noexcept {
        std::uint8_t b[8];
        for (std::uint8_t& x : b) x = byte();
        double v;
        std::memcpy(&v, b, sizeof v);  // the fuzz machines are little-endian
        return v;
    }

private:
    const std::uint8_t* data_;
    std::size_t size_, pos_ = 0;
};

inline double power_of_ten(int e) { return std::pow(10.0, e); }
inline double scale_of(std::uint8_t b) { return power_of_ten(b % 19 - 6); }  // 1e-6 … 1e12

struct Decoded {
    Problem problem;
    Method method = Method::AUTO;
    // FEASIBLE_W without a push: the T0 that w was built from, tensions within the limits that
    // balance w up to the rounding of A·T0 (see the strict check of violated_invariant).
    bool has_witness = false;
    Tensions witness;
};

inline Decoded decode(const std::uint8_t* data, std::size_t size) {
    Bytes in(data, size);
    Decoded d;
    Problem& p = d.problem;
    const int n = 1 + in.byte() % 6;
    int m = n + in.byte() % 13 - 2;
    m = m < 0 ? 0 : m > kMaxCables ? kMaxCables : m;
    d.method = static_cast<Method>(in.byte() % 10);
    const std::uint8_t flags = in.byte();
    const double a_scale = scale_of(in.byte()), t_scale = scale_of(in.byte());
    const bool raw = flags & RAW;
    auto value = [&](double scale) { return raw ? in.raw() : in.int16() / 256.0 * scale; };

    p.A.resize(n, m);
    for (int j = 0; j < m; ++j) {
        const std::uint8_t mode = in.byte();
        const int kind = mode % 8, source = j > 0 ? (mode >> 3) % j : -1;
        if (kind == 4 && source >= 0) {
            p.A.col(j) = p.A.col(source);
        } else if (kind == 5) {
            p.A.col(j).setZero();
        } else if (kind == 6 && source >= 0) {
            const double eps = power_of_ten(-(3 + in.byte() % 13));
            p.A.col(j) = p.A.col(source) * (1.0 + eps);
            p.A(in.byte() % n, j) += eps * a_scale;
        } else {
            const double extra = kind == 7 ? scale_of(in.byte()) : 1.0;
            for (int i = 0; i < n; ++i) p.A(i, j) = value(a_scale) * extra;
        }
    }

    p.t_min.resize(m);
    p.t_max.resize(m);
    const int limit_count = (flags & SCALAR_LIMITS) ? (m > 0 ? 1 : 0) : m;
    for (int j = 0; j < limit_count; ++j) {
        double lo, hi;
        if (raw) {
            lo = in.raw();
            hi = in.raw();
        } else {
            lo = in.uint16() / 256.0 * t_scale;
            const std::uint8_t mode = in.byte();
            const double width = (1 + in.uint16()) / 256.0 * t_scale;
            switch (mode % 8) {
                case 0: hi = lo; break;
                case 1: hi = 1e12; break;
                case 2: lo = 0.0; hi = width * power_of_ten((mode >> 3) % 7); break;
                default: hi = lo + width; break;
            }
        }
        p.t_min[j] = lo;
        p.t_max[j] = hi;
    }
    for (int j = limit_count; j < m; ++j) {
        p.t_min[j] = p.t_min[0];
        p.t_max[j] = p.t_max[0];
    }

    p.w.resize(n);
    if (flags & FEASIBLE_W) {
        Tensions T0(m);
        for (int j = 0; j < m; ++j) {
            const std::uint8_t f = in.byte();
            T0[j] = f % 4 == 0 ? p.t_min[j] : f % 4 == 1 ? p.t_max[j] : p.t_min[j] + (p.t_max[j] - p.t_min[j]) * (f / 255.0);
        }
        p.w = p.A * T0;
        d.witness = T0;
        d.has_witness = true;
        if (in.byte() % 4 == 0) {
            d.has_witness = false;
            for (int i = 0; i < n; ++i) p.w[i] += value(a_scale * t_scale);
        }
    } else {
        for (int i = 0; i < n; ++i) p.w[i] = value(a_scale * t_scale);
    }

    p.cost.resize(m);
    for (int j = 0; j < m; ++j) p.cost[j] = (flags & COST_READ) ? value(1.0) : 1.0;
    if (flags & WEIGHTS) {
        p.weights.resize(m);
        for (int j = 0; j < m; ++j) p.weights[j] = raw ? in.raw() : (1 + in.uint16()) / 4096.0;
    }
    if (flags & T_REF) {
        p.t_ref.resize(m);
        for (int j = 0; j < m; ++j) p.t_ref[j] = value(t_scale);
    }
    if (flags & PREFERRED) {
        p.preferred_free_cables[0] = in.byte() % (m + 2) - 1;
        p.preferred_free_cables[1] = in.byte() % (m + 2) - 1;
    }

    if (flags & CORRUPT) {
        const std::uint8_t kind = in.byte(), at = in.byte();
        const double bad = (at & 1) ? NAN : ((at & 2) ? INFINITY : -INFINITY);
        switch (kind % 8) {
            case 0: if (m > 0) p.A(at % n, (at >> 3) % m) = bad; break;
            case 1: p.w[at % n] = bad; break;
            case 2: if (m > 0) ((at & 4) ? p.t_max : p.t_min)[(at >> 3) % m] = bad; break;
            case 3: if (m > 0) std::swap(p.t_min[at % m], p.t_max[at % m]); break;
            case 4: if (p.weights.size() > 0) p.weights[at % m] = (at & 8) ? 0.0 : -1.0; break;
            case 5: p.w.resize(n < kMaxDof ? n + 1 : n - 1); p.w.setOnes(); break;
            case 6: {
                Tensions& v = (at % 4 == 0) ? p.t_min : (at % 4 == 1) ? p.t_max : (at % 4 == 2) ? p.cost : p.weights;
                const int size = m < kMaxCables ? m + 1 : m - 1;
                v.resize(size);
                v.setOnes();
                break;
            }
            case 7: {
                if (m == 0) break;
                Tensions& v = (at % 3 == 0) ? p.cost : (at % 3 == 1) ? p.t_ref : p.weights;
                if (v.size() > 0) v[(at >> 2) % v.size()] = bad;
                break;
            }
        }
    }
    return d;
}

// Independent of check_problem: is the named entry of p really wrong? (argument and index as
// InputCheck reports them; index −1: the argument as a whole.)
inline bool really_wrong(const Problem& p, const InputCheck& c) {
    const int n = static_cast<int>(p.A.rows()), m = static_cast<int>(p.A.cols());
    const std::string a = c.argument;
    switch (c.error) {
        case InputError::NONE: return false;
        case InputError::BAD_SIZE:
            if (a == "A") return n < 1 || n > kMaxDof || m < 1 || m > kMaxCables;
            if (a == "w") return p.w.size() != n;
            if (a == "t_min") return p.t_min.size() != m;
            if (a == "t_max") return p.t_max.size() != m;
            if (a == "cost") return p.cost.size() != m;
            if (a == "weights") return p.weights.size() != 0 && p.weights.size() != m;
            if (a == "t_ref") return p.t_ref.size() != 0 && p.t_ref.size() != m;
            return false;
        case InputError::NOT_FINITE: {
            const int i = c.index;
            if (a == "A") return i >= 0 && i < n * m && !std::isfinite(p.A(i / m, i % m));
            auto not_finite = [i](const auto& v) { return i >= 0 && i < v.size() && !std::isfinite(v[i]); };
            if (a == "w") return not_finite(p.w);
            if (a == "t_min") return not_finite(p.t_min);
            if (a == "t_max") return not_finite(p.t_max);
            if (a == "cost") return not_finite(p.cost);
            if (a == "weights") return not_finite(p.weights);
            if (a == "t_ref") return not_finite(p.t_ref);
            return false;
        }
        case InputError::NEGATIVE_LIMIT: {
            const Tensions& v = a == "t_min" ? p.t_min : p.t_max;
            return (a == "t_min" || a == "t_max") && c.index >= 0 && c.index < v.size() && v[c.index] < 0.0;
        }
        case InputError::LIMITS_ORDER:
            return c.index >= 0 && c.index < p.t_min.size() && c.index < p.t_max.size() && p.t_min[c.index] > p.t_max[c.index];
        case InputError::NOT_POSITIVE:
            return a == "weights" && c.index >= 0 && c.index < p.weights.size() && !(p.weights[c.index] > 0.0);
        case InputError::BAD_INDEX: {
            const int f0 = p.preferred_free_cables[0], f1 = p.preferred_free_cables[1];
            return !(f0 == -1 && f1 == -1) && (f0 < 0 || f0 >= m || f1 < 0 || f1 >= m || f0 == f1);
        }
    }
    return false;
}

// Independent of check_problem: is the problem well formed (the rules of types.hpp)?
inline bool well_formed(const Problem& p) {
    const int n = static_cast<int>(p.A.rows()), m = static_cast<int>(p.A.cols());
    if (n < 1 || n > kMaxDof || m < 1 || m > kMaxCables) return false;
    if (p.w.size() != n || p.t_min.size() != m || p.t_max.size() != m || p.cost.size() != m) return false;
    if ((p.weights.size() != 0 && p.weights.size() != m) || (p.t_ref.size() != 0 && p.t_ref.size() != m)) return false;
    if (!p.A.allFinite() || !p.w.allFinite() || !p.cost.allFinite() || !p.t_min.allFinite() || !p.t_max.allFinite()) return false;
    if (!p.weights.allFinite() || !p.t_ref.allFinite()) return false;
    for (int j = 0; j < m; ++j)
        if (p.t_min[j] < 0.0 || p.t_max[j] < 0.0 || p.t_min[j] > p.t_max[j]) return false;
    for (int j = 0; j < p.weights.size(); ++j)
        if (!(p.weights[j] > 0.0)) return false;
    const int f0 = p.preferred_free_cables[0], f1 = p.preferred_free_cables[1];
    if (!(f0 == -1 && f1 == -1) && (f0 < 0 || f0 >= m || f1 < 0 || f1 >= m || f0 == f1)) return false;
    return true;
}

// ‖A·T − w‖∞ and max(1 + ‖w‖∞, max_i Σ_j |A_ij T_j|), computed here in long double (not with
// taut's balance()).
struct Residual {
    long double residual = 0, size = 0;
};

inline Residual residual_of(const Problem& p, const Tensions& T) {
    Residual r;
    long double w_max = 0;
    for (int i = 0; i < p.n_dof(); ++i) w_max = std::fmax(w_max, std::fabs(static_cast<long double>(p.w[i])));
    r.size = 1 + w_max;
    for (int i = 0; i < p.n_dof(); ++i) {
        long double sum = 0, magnitude = 0;
        for (int j = 0; j < p.n_cables(); ++j) {
            const long double term = static_cast<long double>(p.A(i, j)) * T[j];
            sum += term;
            magnitude += std::fabs(term);
        }
        r.residual = std::fmax(r.residual, std::fabs(sum - p.w[i]));
        r.size = std::fmax(r.size, magnitude);
    }
    return r;
}

// The strict check, off unless the environment sets TAUT_FUZZ_STRICT=1 (scripts/fuzz --strict):
// INFEASIBLE is a false verdict when the decoder knows tensions within the limits that balance w
// to 1e-12 of the size. Off by default because today's core still says INFEASIBLE on some such
// problems (issue 9, items 3 and 4) that a certificate-based core must answer or call undecided.
inline bool strict() {
    static const bool on = [] {
        const char* v = std::getenv("TAUT_FUZZ_STRICT");
        return v && std::strcmp(v, "1") == 0;
    }();
    return on;
}

// What solve(p, method) must guarantee (solve.hpp, types.hpp), given its result; null when all
// holds, else which guarantee failed. witness: tensions known to balance w within the limits, or null.
inline const char* violated_invariant(const Problem& p, Method method, const Result& out, const Tensions* witness = nullptr) {
    const int n = static_cast<int>(p.A.rows()), m = static_cast<int>(p.A.cols());
    if (std::strcmp(status_message(out.status), "unknown status") == 0) return "status outside the Status table";
    if (out.status == Status::NOT_RUN) return "status NOT_RUN after a run";

    const InputCheck check = check_problem(p);
    if ((check.error == InputError::NONE) != well_formed(p)) return "check_problem disagrees with the rules of types.hpp";
    if (check.error != InputError::NONE && !really_wrong(p, check)) return "check_problem names an argument that is not wrong";
    const Method chosen = resolve_method(method, n, m);
    const bool handled = chosen != Method::AUTO && redundancy_range(chosen).contains(m - n);
    const bool invalid = check.error != InputError::NONE || !handled;
    if (invalid != (out.status == Status::INVALID_INPUT))
        return invalid ? "bad input (or a redundancy the method does not handle) not reported as INVALID_INPUT"
                       : "INVALID_INPUT on valid input";

    if (strict() && !invalid && witness && out.status == Status::INFEASIBLE && witness->size() == m) {
        bool within = true;
        for (int j = 0; j < m; ++j) within = within && (*witness)[j] >= p.t_min[j] && (*witness)[j] <= p.t_max[j];
        const Residual r = residual_of(p, *witness);
        if (within && r.residual <= 1e-12L * r.size) return "INFEASIBLE although tensions within the limits balance w (strict)";
    }
    if (!succeeded(out.status)) {
        for (int j = 0; j < out.tensions.size(); ++j)
            if (!std::isnan(out.tensions[j])) return "a failure left a tension that is not NaN";
        if (m >= 1 && m <= kMaxCables && out.tensions.size() != m) return "a failure left tensions of the wrong length";
        if (!invalid && out.method == Method::AUTO) return "result.method is AUTO after a run with valid input";
        return nullptr;
    }
    if (out.method == Method::AUTO) return "result.method is AUTO after a success";
    if (out.method != chosen) return "result.method is not the method that ran";
    if (out.tensions.size() != m) return "tensions of the wrong length";
    for (int j = 0; j < m; ++j) {
        if (!std::isfinite(out.tensions[j])) return "a success with a tension that is not finite";
        if (!(out.tensions[j] >= p.t_min[j] && out.tensions[j] <= p.t_max[j])) return "a success with a tension outside its limits";
    }
    // solve.hpp's check: ‖A·T − w‖∞ ≤ 1e-9 · size. Recomputed here in long double, so the sums
    // differ from taut's double ones by at most about m·ε·size: that much is allowed on top.
    const Residual r = residual_of(p, out.tensions);
    const long double rounding = 4.0L * kMaxCables * 1.1102230246251565e-16L * r.size;
    if (!(r.residual <= 1e-9L * r.size + rounding)) return "a success whose tensions do not balance w (‖A·T − w‖∞ > 1e-9 · size)";
    return nullptr;
}

// The problem as text, for a reproducer.
inline void print_problem(std::FILE* f, const Problem& p, Method method) {
    const int n = static_cast<int>(p.A.rows()), m = static_cast<int>(p.A.cols());
    auto vector = [&](const char* name, const auto& v) {
        std::fprintf(f, "%s (%d) = [", name, static_cast<int>(v.size()));
        for (int j = 0; j < v.size(); ++j) std::fprintf(f, "%s%.17g", j ? ", " : "", v[j]);
        std::fprintf(f, "]\n");
    };
    std::fprintf(f, "method = %s (%d), n = %d, m = %d, r = %d\n", method_name(method), static_cast<int>(method), n, m, m - n);
    std::fprintf(f, "A (%d x %d) = [\n", n, m);
    for (int i = 0; i < n; ++i) {
        std::fprintf(f, "  [");
        for (int j = 0; j < m; ++j) std::fprintf(f, "%s%.17g", j ? ", " : "", p.A(i, j));
        std::fprintf(f, "],\n");
    }
    std::fprintf(f, "]\n");
    vector("w", p.w);
    vector("t_min", p.t_min);
    vector("t_max", p.t_max);
    vector("cost", p.cost);
    vector("weights", p.weights);
    vector("t_ref", p.t_ref);
    std::fprintf(f, "preferred_free_cables = [%d, %d]\n", p.preferred_free_cables[0], p.preferred_free_cables[1]);
}

}  // namespace taut_fuzz
