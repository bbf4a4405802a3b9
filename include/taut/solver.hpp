// taut::Solver: the real-time solver object. Configured once (sizes, limits, cost, method, Settings,
// what to do at an infeasible pose); then solve(A, w, out) as often as the control loop needs, with
// no heap, no locks, no I/O (ros2_control's rule: allocate in on_configure(), never in update()).
//
// It owns every piece of state one solve hands to the next, so warm starts live here only
// (solve_trajectory() in trajectory.hpp runs on a Solver):
//   * the preferred free cables of the r = 2 methods (Problem::preferred_free_cables): the previous
//     success's, so the plane coordinates stay the same while that choice stays well conditioned;
//   * Ouyang–Shang's warm start (Problem::plane_warm_start: the previous pivot order, its reference
//     pivot, the optimal vertex's pair of lines and the row order of its basis; types.hpp,
//     PlaneWarmStart): one n × n factorisation and no plane while the previous vertex stays
//     optimal (ouyang_shang::basis_vertex), and with the same A as the previous solve (a pose held
//     while the wrench changes) not even that: the factors it kept (ouyang_shang::WarmFactors), the
//     same bits;
//   * the simplex's basis (simplex.hpp) and the QP's active set (qp.hpp, min-norm with r ≠ 2);
//   * the last valid tensions (those of the last OPTIMAL or FEASIBLE answer);
//   * the Farkas vector of the last infeasible pose (Problem::certificate_hint, types.hpp): along an
//     infeasible stretch, or outside the workspace on a grid, the next pose is usually proved
//     infeasible by it in one pass over A, with no elimination;
//   * the bases of the relax LP's two stages, and every scratch array it needs.
// A solve that does not balance the wrench forgets the warm starts (the next one starts afresh), as
// solve_trajectory always did, but for that Farkas vector.
//
// At an infeasible pose (OnInfeasible):
//   FAIL   today's behaviour: the normal result (INFEASIBLE, tensions NaN). The default.
//   RELAX  the tension limits stay hard and the wrench gives way, lexicographically:
//              stage 1   e* = min ‖S·(A·T − w)‖₁   over t_min ≤ T ≤ t_max,   S = diag(wrench_weights) > 0
//              stage 2   min cᵀT   over the T of stage 1's optimum (‖S·(A·T − w)‖₁ = e*)
//          on taut's engine (simplex.hpp), with A·T − w = e⁺ − e⁻ split:
//              variables  T (m, in [t_min, t_max]),  e⁺, e⁻ (n each, in [0, big])
//              rows       A·T − e⁺ + e⁻ = w
//              costs      stage 1  Σ_i s_i (e⁺_i + e⁻_i);   stage 2  cᵀT
//          Stage 2 runs on stage 1's optimal face, not on an extra row Σ s_i (e⁺_i + e⁻_i) = e*: with
//          the multipliers π = B⁻ᵀ c_B of stage 1's optimal basis, complementary slackness says the
//          optimal set is exactly the feasible x with every x_j whose reduced cost c_j − πᵀE_j is
//          not zero held on its bound, so stage 2 fixes those (a reduced cost is zero within
//          kZeroReducedCost of its terms) and starts from stage 1's basis, already feasible. (The row
//          held at e* was infeasible by rounding at poses just outside the workspace of ACROBOT,
//          COGIRO and the Cable Robot Simulator: false INFEASIBLE answers.)
//          big = 2·(‖w‖∞ + Σ_j ‖a_j‖∞ max(|t_min_j|, |t_max_j|)) + 1 bounds |A·T − w| over the box,
//          so it never binds. Stage 2 minimises the LP cost cᵀT for every method: for the LP methods
//          (ouyang-shang, simplex, interval, auto) that is their own objective; for min-norm,
//          max-margin, centroid, feasible-center and the closed forms it is not (their objective is
//          not used among the minimisers of stage 1). Relaxing happens only when the normal solve
//          says INFEASIBLE (certified by a Farkas vector, types.hpp), so at a feasible pose the
//          answer is exactly the normal one; the closed forms, which answer METHOD_FAILED rather
//          than INFEASIBLE (they cannot tell), are therefore never relaxed. The answer is checked like every other: the tensions
//          lie within their limits exactly (entries within τ snapped onto them), and the LP's
//          e⁺ − e⁻ agrees with A·T − w to the residual check of types.hpp; then the status is
//          RELAXED and Result::wrench_error = A·T − w (computed from the returned tensions), residual
//          its ‖·‖∞. If the LP does not reach an optimum, its status is returned instead.
//   HOLD   any failure other than INVALID_INPUT returns the last valid tensions with status HELD and
//          wrench_error = A·T − w; with no valid tensions yet, the normal result. Where the limits
//          have changed since (a trajectory's limits per sample, as cable sag gives them), each held
//          tension is moved onto the nearer of its current limits that it lies beyond, so that the
//          command stays within the limits it is sent under.
//
// Stack. One solve (any method, relax included) needs at most kSolverStackBytes = 40 KiB of stack
// beyond the caller's frame. Measured by test_solver (Solver.StackOfOneSolveIsWithinTheStatedBound,
// which paints a thread's stack and prints the figures; GCC 12, Release, x86-64): max-margin on
// 6 × 16 about 29 KB when its test file is compiled alone and 33 KB in the test suite's unity build
// (the same code, inlined differently in a larger unit), min-norm 6 × 16 about 21 KB, the paper
// robot (auto) about 15 KB, the simplex and the relax LP about 8–9 KB; clang 14 with
// AddressSanitizer (scripts/test --sanitize), max-margin about 36 KB. Most of max-margin's share is
// its dual LP's three 16 × 32 dense arrays (the matrix, the tableau, the factors). The figures
// depend on the compiler and its inlining: measure on yours.
#pragma once

#include "taut/kinematics.hpp"
#include "taut/simplex.hpp"
#include "taut/solve.hpp"
#include "taut/tableau.hpp"
#include "taut/types.hpp"

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>

namespace taut {

constexpr long kSolverStackBytes = 40 * 1024;  // the bound test_solver.cpp checks

// What the Solver does when the normal solve fails (see the header comment); values are append-only.
enum class OnInfeasible : int { FAIL = 0, RELAX = 1, HOLD = 2 };

// OPTIMAL or FEASIBLE: tensions that balance the wrench (RELAXED and HELD succeed without doing so).
inline bool balances(Status s) noexcept { return s == Status::OPTIMAL || s == Status::FEASIBLE; }

struct SolverOptions {
    Method method = Method::AUTO;
    Settings settings;
    OnInfeasible on_infeasible = OnInfeasible::FAIL;
    Wrench wrench_weights;  // RELAX: s (n values > 0); empty means all ones
};

namespace relax {

constexpr int kRows = kMaxDof + 1;                  // the n rows of A·T − e⁺ + e⁻ = w (one to spare)
constexpr int kColumns = kMaxCables + 2 * kMaxDof;  // T, e⁺, e⁻
using Matrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::ColMajor, kRows, kColumns>;
using Vector = Eigen::Matrix<double, Eigen::Dynamic, 1, Eigen::ColMajor, kRows, 1>;
using Basis = simplex::BasisOf<kRows, kColumns>;

// The relax LP's arrays, kept by the Solver so that a solve builds nothing on the stack but the
// engine's own locals.
struct Scratch {
    Matrix E;  // A·T − e⁺ + e⁻ (n rows)
    Vector f;
    double lo[kColumns], hi[kColumns], lo2[kColumns], hi2[kColumns], cost1[kColumns], cost2[kColumns], x[kColumns];
    TableauOf<kRows, kColumns> tableau;
    Basis basis1, basis2;  // stage 1's warm start (kept between solves); stage 2's start
};

// The lexicographic LP of the header comment for p (A, w, limits, cost) and weights s (n values),
// into out (status RELAXED and wrench_error on success). out.info is kept but for its iterations.
inline void solve(const Problem& p, const double* s, const Settings& settings, Scratch& z, Result& out) noexcept {
    const int n = p.n_dof(), m = p.n_cables(), cols = m + 2 * n;
    double big = p.w.cwiseAbs().maxCoeff();
    for (int j = 0; j < m; ++j)
        big += p.A.col(j).cwiseAbs().maxCoeff() * max_of(std::fabs(p.t_min[j]), std::fabs(p.t_max[j]));
    big = 2.0 * big + 1.0;
    z.E.setZero(n, cols);
    z.E.leftCols(m) = p.A;
    z.f = p.w;
    for (int i = 0; i < n; ++i) {
        z.E(i, m + i) = -1.0;
        z.E(i, m + n + i) = 1.0;
    }
    for (int j = 0; j < m; ++j) {
        z.lo[j] = p.t_min[j];
        z.hi[j] = p.t_max[j];
        z.cost1[j] = 0.0;
        z.cost2[j] = p.cost[j];
    }
    for (int k = m; k < cols; ++k) {
        z.lo[k] = 0.0;
        z.hi[k] = big;
        z.cost1[k] = s[(k - m) % n];
        z.cost2[k] = 0.0;
    }
    const double scale = tension_tolerance(p, settings).scale;
    const simplex::Outcome<kRows> first =
        simplex::run(z.E, z.f, z.lo, z.hi, z.cost1, scale, settings, z.tableau, z.x, &z.basis1);
    out.info.iterations += first.iterations;
    if (first.status != Status::OPTIMAL) return detail::fail(first.status, m, out, Evidence::METHOD);

    // Stage 1's optimal face: the nonbasic columns with a reduced cost stay on their bounds.
    double c_basic[kRows], pi[kRows];
    for (int k = 0; k < n; ++k) c_basic[k] = z.cost1[z.tableau.basic_of_row[k]];
    if (!solve_transposed<kRows>(z.E, z.tableau.basic_of_row, c_basic, pi))
        return detail::fail(Status::NUMERICAL_ERROR, m, out, Evidence::METHOD);
    for (int k = 0; k < cols; ++k) {
        double d = z.cost1[k], size = std::fabs(z.cost1[k]);
        for (int i = 0; i < n; ++i) {
            d -= pi[i] * z.E(i, k);
            size += std::fabs(pi[i] * z.E(i, k));
        }
        const bool on_face_boundary = !z.tableau.is_basic(k) && std::fabs(d) > kZeroReducedCost * size;
        z.lo2[k] = on_face_boundary ? z.x[k] : z.lo[k];
        z.hi2[k] = on_face_boundary ? z.x[k] : z.hi[k];
    }
    z.basis2 = z.basis1;
    const simplex::Outcome<kRows> second =
        simplex::run(z.E, z.f, z.lo2, z.hi2, z.cost2, scale, settings, z.tableau, z.x, &z.basis2);
    out.info.iterations += second.iterations;
    if (second.status != Status::OPTIMAL) return detail::fail(second.status, m, out, Evidence::METHOD);

    // The check: limits exact, and the LP's e⁺ − e⁻ is A·T − w to the residual check.
    out.tensions.resize(m);
    for (int j = 0; j < m; ++j) out.tensions[j] = z.x[j];
    Tolerance snap{settings.feasibility_tolerance * 1.001, max_of(scale, second.scale)};
    if (!snap_to_limits(p, snap, out.tensions)) return detail::fail(Status::NUMERICAL_ERROR, m, out, Evidence::FAILED_CHECK);
    out.wrench_error.resize(n);
    double deviation = 0.0, size = 1.0 + p.w.cwiseAbs().maxCoeff();
    for (int i = 0; i < n; ++i) {
        double sum = -p.w[i], magnitude = 0.0;
        for (int j = 0; j < m; ++j) {
            sum += p.A(i, j) * out.tensions[j];
            magnitude += std::fabs(p.A(i, j) * out.tensions[j]);
        }
        out.wrench_error[i] = sum;
        deviation = max_of(deviation, std::fabs(sum - (z.x[m + i] - z.x[m + n + i])));
        size = max_of(size, magnitude);
    }
    if (!(deviation <= settings.residual_tolerance * size)) {
        out.wrench_error.resize(0);  // only RELAXED and HELD have one
        return detail::fail(Status::NUMERICAL_ERROR, m, out, Evidence::FAILED_CHECK);
    }
    out.status = Status::RELAXED;
    out.residual = out.wrench_error.cwiseAbs().maxCoeff();
    out.objective = p.cost.head(m).dot(out.tensions);
    out.margin = tension_margin(p, out.tensions);
    out.info.evidence = Evidence::CHECKED_TENSIONS;
}

}  // namespace relax

// How much the limits lack at a pose, in N: the least δ ≥ 0 such that widening every cable's limits
// by δ on both sides, t_min − δ ≤ T ≤ t_max + δ, lets some T balance the wrench (A·T = w). That is
// −s* of the max-margin LP (margin.hpp: s* = max s with t_min + s ≤ T ≤ t_max − s) where the
// problem is infeasible, and 0 where it is feasible: a feasible pose lacks nothing (its positive
// margin is max-margin's Result::margin). Feasible is decided as every solve decides it (the
// tolerance τ of types.hpp; INFEASIBLE only with a checked Farkas certificate), so a pose feasible
// within τ has shortfall 0, and an infeasible one has shortfall −s* > 0 (to the rounding of s*).
// For fixed A it is a convex piecewise-linear function of w (s* is concave in w), growing from 0
// at the edge of the wrench-feasible set. NaN when max-margin decides nothing (RANK_DEFICIENT, a
// numerical failure, INVALID_INPUT: out.status says which). out: scratch, left holding max-margin's
// result. tests/python/test_limit_shortfall.py compares it with HiGHS.
inline double limit_shortfall(const Problem& p, Result& out, const Settings& settings = Settings()) noexcept {
    solve_untimed(p, Method::MAX_MARGIN, out, nullptr, settings);
    if (succeeded(out.status)) return 0.0;
    if (out.status == Status::INFEASIBLE && out.margin < 0.0) return -out.margin;
    return NAN;
}

class Solver {
public:
    // n DOF, m cables; t_min, t_max, cost: m values each. Invalid sizes or options (Settings outside
    // settings_valid(), wrench weights not > 0) make every solve return INVALID_INPUT
    // (check_problem() on problem() tells which argument of the problem).
    Solver(int n, int m, const double* t_min, const double* t_max, const double* cost,
           const SolverOptions& options = SolverOptions()) noexcept
        : options_(options) {
        const bool sized = n >= 1 && n <= kMaxDof && m >= 1 && m <= kMaxCables;
        if (!sized) n = m = 1;
        problem_.A.setZero(n, m);
        problem_.w.setZero(n);
        problem_.t_min = Eigen::Map<const Eigen::VectorXd>(t_min, m);
        problem_.t_max = Eigen::Map<const Eigen::VectorXd>(t_max, m);
        problem_.cost = Eigen::Map<const Eigen::VectorXd>(cost, m);
        if (options_.wrench_weights.size() == 0) options_.wrench_weights.setOnes(n);
        valid_options_ = sized && options_.wrench_weights.size() == n && settings_valid(options_.settings);
        for (int i = 0; valid_options_ && i < n; ++i)
            valid_options_ = std::isfinite(options_.wrench_weights[i]) && options_.wrench_weights[i] > 0.0;
        last_tensions_.setZero(m);
    }

    // An unconfigured Solver (every solve INVALID_INPUT), for a holder that assigns a configured one.
    Solver() noexcept : Solver(0, 0, kNoLimits, kNoLimits, kNoLimits) {}

    // With a geometry: solve(position, orientation, w, out) builds A(pose) itself (kinematics.hpp).
    Solver(const Geometry& geometry, const double* t_min, const double* t_max, const double* cost,
           const SolverOptions& options = SolverOptions()) noexcept
        : Solver(geometry.n_dof(), geometry.n_cables(), t_min, t_max, cost, options) {
        geometry_ = geometry;
        has_geometry_ = true;
    }

    // The problem as the next solve sees it: the limits, cost, min-norm weights and t_ref, and the
    // first preferred free cables may be changed between solves (sizes fixed; nothing allocates
    // within the capacities of types.hpp). A and w are overwritten by solve().
    // Writing through it (A too) is allowed: the next solve(A, w) then takes A as new, never
    // reusing factors kept for the A that was there (touched_). Read through a const Solver.
    Problem& problem() noexcept {
        touched_ = true;
        return problem_;
    }
    const Problem& problem() const noexcept { return problem_; }
    const SolverOptions& options() const noexcept { return options_; }
    bool has_last_tensions() const noexcept { return have_last_; }
    const Tensions& last_tensions() const noexcept { return last_tensions_; }
    const simplex::Basis& basis() const noexcept { return basis_; }       // the simplex's warm start
    const qp::ActiveSet& active_set() const noexcept { return active_set_; }  // the QP's warm start
    const ouyang_shang::WarmFactors& warm_factors() const noexcept { return factors_; }  // Ouyang–Shang's, same A

    // Forgets every warm start and the last valid tensions.
    void reset() noexcept {
        basis_ = simplex::Basis();
        active_set_ = qp::ActiveSet();
        relax_.basis1 = relax::Basis();
        relax_.basis2 = relax::Basis();
        have_last_ = false;
        problem_.preferred_free_cables[0] = problem_.preferred_free_cables[1] = -1;
        problem_.plane_warm_start = PlaneWarmStart();
        problem_.certificate_hint.resize(0);
        problem_.second_certificate_hint.resize(0);
        factors_.forget();
    }

    // One pose: A (n × m) and w (n). Returns out.status.
    Status solve(const StructureMatrix& A, const Wrench& w, Result& out) noexcept {
        if (A.rows() != problem_.n_dof() || A.cols() != problem_.n_cables() || w.size() != problem_.n_dof())
            return invalid(out);
        return solve_known(out, load(A, w));
    }

    // One pose of the configured geometry: position p, orientation R (kinematics.hpp). A cable of
    // zero length is INVALID_INPUT, as is a Solver made without a geometry.
    Status solve(const Eigen::Vector3d& position, const Eigen::Matrix3d& orientation, const Wrench& w,
                 Result& out) noexcept {
        if (!has_geometry_ || w.size() != problem_.n_dof()) return invalid(out);
        StructureMatrix A;
        if (structure_matrix(geometry_, position, orientation, A) >= 0) return invalid(out);
        return solve_known(out, load(A, w));
    }

    // problem() as it stands (A and w included): the normal solve, the on_infeasible mode, commit().
    Status solve_loaded(Result& out) noexcept { return solve_known(out, false); }

    // Whether the sizes and options are usable (else every solve is INVALID_INPUT).
    bool configured() const noexcept { return valid_options_; }

    // The normal solve of problem() as it stands, with the warm starts carried over (commit()) and
    // no on_infeasible mode, for a caller that has checked the input itself (valid_input:
    // check_problem() passes; a workspace sweep checks the shared limits once) and knows whether A
    // is, bit for bit, the previous solve's (matrix_unchanged).
    Status solve_checked(bool valid_input, bool matrix_unchanged, Result& out) noexcept {
        attempt_checked(out, valid_input && valid_options_, matrix_unchanged);
        commit(out);
        return out.status;
    }

    // The lower level, for a caller that tries several limits per sample (solve_trajectory's rate
    // band): the normal solve of problem() with the warm starts, and no on_infeasible mode ...
    void attempt(Result& out) noexcept { attempt(out, false); }
    // ... then the on_infeasible mode on an attempt that failed (nothing on one that succeeded), on
    // problem() as it stands ...
    void give_way(Result& out) noexcept {
        if (out.status == Status::INFEASIBLE && options_.on_infeasible == OnInfeasible::RELAX) {
            relax::solve(problem_, options_.wrench_weights.data(), options_.settings, relax_, out);
        } else if (options_.on_infeasible == OnInfeasible::HOLD && !succeeded(out.status) &&
                   out.status != Status::INVALID_INPUT && have_last_) {
            hold(out);
        }
    }
    // ... then the carry-over: tensions that balance the wrench become the last valid ones and their
    // free cables the preferred ones; anything else forgets the warm starts, but for the Farkas
    // vector of an infeasible pose (RELAXED and HELD ones too), the next pose's certificate hint.
    void commit(const Result& out) noexcept {
        problem_.certificate_hint = out.certificate;  // empty unless the normal solve was INFEASIBLE
        if (balances(out.status)) {
            last_tensions_ = out.tensions;
            have_last_ = true;
            problem_.preferred_free_cables[0] = out.free_cables[0];
            problem_.preferred_free_cables[1] = out.free_cables[1];
            problem_.plane_warm_start = out.plane_warm_start;
        } else {  // the relax LP's bases stay: the next infeasible pose starts from them
            basis_ = simplex::Basis();
            active_set_ = qp::ActiveSet();
            problem_.preferred_free_cables[0] = problem_.preferred_free_cables[1] = -1;
            problem_.plane_warm_start = PlaneWarmStart();
        }
    }

private:
    // A and w (w of A's rows) into problem(); true when A is, bit for bit, the previous one. For the
    // common sizes, when problem() still has A's (its sizes are fixed), the copies run in fixed-size
    // packets.
    bool load(const StructureMatrix& A, const Wrench& w) noexcept {
        const bool unchanged = !touched_ && same_bits(problem_.A, A);
        touched_ = false;
        const int n = static_cast<int>(A.rows()), m = static_cast<int>(A.cols());
        const bool same_sizes = problem_.n_dof() == n && problem_.n_cables() == m;  // then w has n too
        problem_.w.resize(n);
        with_common_sizes(same_sizes ? n : 0, m, [&](auto N, auto M) {
            if constexpr (N > 0) {
                Eigen::Map<Eigen::Matrix<double, N, M>>(problem_.A.data()) = Eigen::Map<const Eigen::Matrix<double, N, M>>(A.data());
                Eigen::Map<Eigen::Matrix<double, N, 1>>(problem_.w.data()) = Eigen::Map<const Eigen::Matrix<double, N, 1>>(w.data());
            } else {
                problem_.A = A;
                problem_.w = w;
            }
        });
        return unchanged;
    }

    // solve_loaded(), told whether problem().A is, bit for bit, the one of the previous solve (then
    // Ouyang–Shang reuses its factors: ouyang_shang::WarmFactors).
    Status solve_known(Result& out, bool matrix_unchanged) noexcept {
        if (!valid_options_) return invalid(out);
        attempt(out, matrix_unchanged);
        give_way(out);
        commit(out);
        return out.status;
    }

    void attempt(Result& out, bool matrix_unchanged) noexcept { attempt_checked(out, input_valid(), matrix_unchanged); }

    // check_problem(problem_) passes. Its check_shared() part is made again only when what it reads
    // (limits, cost, weights, t_ref, preferred free cables) differs, bit for bit, from what it
    // passed or refused last time: along a trajectory only A and w change.
    bool input_valid() noexcept {
        const Problem& p = problem_;
        if (check_sizes(p).error != InputError::NONE || check_pose(p).error != InputError::NONE) return false;
        SharedData& c = checked_;
        const int m = p.n_cables();  // the limits and the cost have m entries (check_sizes)
        const bool same = has_checked_ && c.t_min.size() == m && c.t_max.size() == m && c.cost.size() == m &&
                          with_common_sizes(p.n_dof(), m, [&](auto, auto M) {
                              return same_words<M>(c.t_min.data(), p.t_min.data(), m) &
                                     same_words<M>(c.t_max.data(), p.t_max.data(), m) &
                                     same_words<M>(c.cost.data(), p.cost.data(), m);
                          }) &&
                          same_bits(c.weights, p.weights) && same_bits(c.t_ref, p.t_ref) &&
                          c.preferred_free_cables[0] == p.preferred_free_cables[0] &&
                          c.preferred_free_cables[1] == p.preferred_free_cables[1];
        if (!same) {
            shared_valid_ = check_shared(p).error == InputError::NONE;
            c.t_min = p.t_min;
            c.t_max = p.t_max;
            c.cost = p.cost;
            c.weights = p.weights;
            c.t_ref = p.t_ref;
            c.preferred_free_cables[0] = p.preferred_free_cables[0];
            c.preferred_free_cables[1] = p.preferred_free_cables[1];
            has_checked_ = true;
        }
        return shared_valid_;
    }

    void attempt_checked(Result& out, bool valid_input, bool matrix_unchanged) noexcept {
        out.wrench_error.resize(0);
        factors_.matrix_unchanged = matrix_unchanged;
        if (!matrix_unchanged) factors_.matrix_changed();  // they factor an earlier A
        detail::solve_checked(problem_, valid_input, options_.method, out, &basis_, options_.settings, &active_set_,
                              &factors_);
    }

    // Whether x and y (count values, kCount if > 0) are the same bits: the words XOR-ed and OR-ed,
    // with no call and no early exit, for the short vectors that are mostly unchanged.
    template <int kCount>
    static bool same_words(const double* x, const double* y, int count) noexcept {
        std::uint64_t differ = 0;
        for (int k = 0; k < (kCount > 0 ? kCount : count); ++k) {
            std::uint64_t a, b;
            std::memcpy(&a, x + k, sizeof a);
            std::memcpy(&b, y + k, sizeof b);
            differ |= a ^ b;
        }
        return differ == 0;
    }

    template <typename Dense>
    static bool same_bits(const Dense& a, const Dense& b) noexcept {
        // (Empty ones, as weights and t_ref mostly are, without a call.)
        return a.rows() == b.rows() && a.cols() == b.cols() &&
               (a.size() == 0 ||
                std::memcmp(a.data(), b.data(), sizeof(double) * static_cast<std::size_t>(a.size())) == 0);
    }

    // INVALID_INPUT before the normal solve (sizes, options, a cable of zero length), which forgets
    // the warm starts as every answer that does not balance the wrench does (commit()).
    Status invalid(Result& out) noexcept {
        out.wrench_error.resize(0);
        out.certificate.resize(0);
        out.method = resolve_method(options_.method, problem_.n_dof(), problem_.n_cables());
        out.info = Info();
        detail::fail(Status::INVALID_INPUT, problem_.n_cables(), out, Evidence::INPUT_CHECK);
        commit(out);
        return out.status;
    }

    void hold(Result& out) noexcept {
        const Problem& p = problem_;
        const int n = p.n_dof(), m = p.n_cables();
        out.status = Status::HELD;
        out.tensions = last_tensions_;
        for (int j = 0; j < m; ++j) out.tensions[j] = min_of(max_of(out.tensions[j], p.t_min[j]), p.t_max[j]);
        out.wrench_error.resize(n);
        for (int i = 0; i < n; ++i) {
            double sum = -p.w[i];
            for (int j = 0; j < m; ++j) sum += p.A(i, j) * out.tensions[j];
            out.wrench_error[i] = sum;
        }
        out.residual = out.wrench_error.cwiseAbs().maxCoeff();
        out.objective = p.cost.head(m).dot(out.tensions);
        out.margin = tension_margin(p, out.tensions);
    }

    static constexpr double kNoLimits[1] = {0.0};  // the unconfigured Solver's one cable

    SolverOptions options_;
    bool valid_options_ = false;
    Problem problem_;
    Geometry geometry_;
    bool has_geometry_ = false;
    simplex::Basis basis_;
    qp::ActiveSet active_set_;
    ouyang_shang::WarmFactors factors_;
    relax::Scratch relax_;
    Tensions last_tensions_;
    bool have_last_ = false;
    struct SharedData {  // what check_shared() reads
        Tensions t_min, t_max, cost, weights, t_ref;
        int preferred_free_cables[2] = {-1, -1};
    };
    SharedData checked_;  // as input_valid() last checked it
    bool has_checked_ = false, shared_valid_ = false;
    bool touched_ = false;  // problem() was handed out since the last load(): A may not be the factored one
};

}  // namespace taut
