// taut's C ABI (include/taut/taut.h) over taut::Solver. Every entry point is noexcept: nothing
// throws in the core, and the one allocation (create) uses the nothrow new.
#include "taut/taut.h"

#include "taut/kinematics.hpp"
#include "taut/solver.hpp"
#include "taut/version.hpp"

#include <cmath>
#include <new>
#include <utility>

using namespace taut;

// The C codes are the C++ ones.
static_assert(TAUT_OPTIMAL == static_cast<int>(Status::OPTIMAL) && TAUT_FEASIBLE == static_cast<int>(Status::FEASIBLE) &&
              TAUT_RELAXED == static_cast<int>(Status::RELAXED) && TAUT_HELD == static_cast<int>(Status::HELD) &&
              TAUT_NOT_RUN == static_cast<int>(Status::NOT_RUN) && TAUT_INFEASIBLE == static_cast<int>(Status::INFEASIBLE) &&
              TAUT_RANK_DEFICIENT == static_cast<int>(Status::RANK_DEFICIENT) &&
              TAUT_NUMERICAL_ERROR == static_cast<int>(Status::NUMERICAL_ERROR) &&
              TAUT_METHOD_FAILED == static_cast<int>(Status::METHOD_FAILED) &&
              TAUT_ITERATION_LIMIT == static_cast<int>(Status::ITERATION_LIMIT) &&
              TAUT_ILL_CONDITIONED == static_cast<int>(Status::ILL_CONDITIONED) &&
              TAUT_INVALID_INPUT == static_cast<int>(Status::INVALID_INPUT),
              "taut.h status codes differ from taut::Status");
static_assert(TAUT_METHOD_AUTO == static_cast<int>(Method::AUTO) && TAUT_METHOD_MAX_MARGIN == static_cast<int>(Method::MAX_MARGIN) &&
              TAUT_METHOD_MIN_NORM == static_cast<int>(Method::MIN_NORM) && TAUT_METHOD_SIMPLEX == static_cast<int>(Method::SIMPLEX),
              "taut.h method codes differ from taut::Method");
static_assert(TAUT_ON_INFEASIBLE_RELAX == static_cast<int>(OnInfeasible::RELAX) &&
              TAUT_ON_INFEASIBLE_HOLD == static_cast<int>(OnInfeasible::HOLD), "taut.h on_infeasible codes differ");
static_assert(TAUT_SPATIAL == static_cast<int>(PlatformKind::SPATIAL) && TAUT_POINT_2D == static_cast<int>(PlatformKind::POINT_2D),
              "taut.h platform kinds differ from taut::PlatformKind");

struct taut_solver {
    Solver solver;
    Result result;
    StructureMatrix A;
    Wrench w;

    taut_solver(int n, int m, const double* t_min, const double* t_max, const double* cost, const SolverOptions& o) noexcept
        : solver(n, m, t_min, t_max, cost, o) {}
    taut_solver(const Geometry& g, const double* t_min, const double* t_max, const double* cost, const SolverOptions& o) noexcept
        : solver(g, t_min, t_max, cost, o) {}
};

namespace {

Settings settings_of(const taut_settings& c) noexcept {
    return {c.feasibility_tolerance, c.residual_tolerance, c.rank_tolerance, c.iteration_limit};
}

SolverOptions options_of(const taut_options* c, int n) noexcept {
    SolverOptions o;
    if (!c) return o;
    o.method = static_cast<Method>(c->method);
    o.on_infeasible = static_cast<OnInfeasible>(c->on_infeasible);
    o.settings = settings_of(c->settings);
    if (c->wrench_weights) o.wrench_weights = Eigen::Map<const Eigen::VectorXd>(c->wrench_weights, n);
    return o;
}

bool valid_codes(const taut_options* c) noexcept {
    return !c || (c->method >= TAUT_METHOD_AUTO && c->method <= TAUT_METHOD_MAX_MARGIN &&
                  c->on_infeasible >= TAUT_ON_INFEASIBLE_FAIL && c->on_infeasible <= TAUT_ON_INFEASIBLE_HOLD &&
                  settings_valid(settings_of(c->settings)));
}

// The cost, or all ones when the caller gave none.
const double* cost_or_ones(const double* cost, double* ones, int m) noexcept {
    if (cost) return cost;
    for (int j = 0; j < m; ++j) ones[j] = 1.0;
    return ones;
}

int answer(taut_solver* s, double* tensions, double* wrench_error) noexcept {
    const Result& r = s->result;
    const int n = std::as_const(s->solver).problem().n_dof(), m = std::as_const(s->solver).problem().n_cables();
    for (int j = 0; j < m; ++j) tensions[j] = j < r.tensions.size() ? r.tensions[j] : NAN;
    if (wrench_error)
        for (int i = 0; i < n; ++i) wrench_error[i] = r.wrench_error.size() == n ? r.wrench_error[i] : NAN;
    return static_cast<int>(r.status);
}

}  // namespace

extern "C" {

void taut_default_options(taut_options* options) {
    if (!options) return;
    const Settings d;
    options->method = TAUT_METHOD_AUTO;
    options->on_infeasible = TAUT_ON_INFEASIBLE_FAIL;
    options->settings = {d.feasibility_tolerance, d.residual_tolerance, d.rank_tolerance, d.iteration_limit};
    options->wrench_weights = nullptr;
}

taut_solver* taut_solver_create(int n, int m, const double* t_min, const double* t_max, const double* cost,
                                const taut_options* options) {
    if (n < 1 || n > kMaxDof || m < n || m > kMaxCables || !t_min || !t_max || !valid_codes(options)) return nullptr;
    double ones[kMaxCables];
    return new (std::nothrow) taut_solver(n, m, t_min, t_max, cost_or_ones(cost, ones, m), options_of(options, n));
}

taut_solver* taut_solver_create_geometry(int kind, int m, const double* anchors, const double* attachments,
                                         const double* t_min, const double* t_max, const double* cost,
                                         const taut_options* options) {
    if (kind < TAUT_POINT_2D || kind > TAUT_SPATIAL || !anchors || !attachments) return nullptr;
    Geometry g;
    g.kind = static_cast<PlatformKind>(kind);
    const int n = g.n_dof();
    if (m < n || m > kMaxCables || !t_min || !t_max || !valid_codes(options)) return nullptr;
    using Rows3 = Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>>;
    g.anchors = Rows3(anchors, m, 3).transpose();
    g.attachments = Rows3(attachments, m, 3).transpose();
    double ones[kMaxCables];
    return new (std::nothrow) taut_solver(g, t_min, t_max, cost_or_ones(cost, ones, m), options_of(options, n));
}

void taut_solver_destroy(taut_solver* solver) { delete solver; }

void taut_solver_reset(taut_solver* solver) {
    if (solver) solver->solver.reset();
}

int taut_solve(taut_solver* s, const double* A, const double* w, double* tensions, double* wrench_error) {
    if (!s || !A || !w || !tensions) return TAUT_INVALID_INPUT;
    const int n = std::as_const(s->solver).problem().n_dof(), m = std::as_const(s->solver).problem().n_cables();
    s->A.resize(n, m);
    s->w.resize(n);
    for (int i = 0; i < n; ++i) {
        for (int j = 0; j < m; ++j) s->A(i, j) = A[i * m + j];
        s->w[i] = w[i];
    }
    s->solver.solve(s->A, s->w, s->result);
    return answer(s, tensions, wrench_error);
}

int taut_solve_pose(taut_solver* s, const double* position, const double* rotation, const double* w, double* tensions,
                    double* wrench_error) {
    if (!s || !position || !rotation || !w || !tensions) return TAUT_INVALID_INPUT;
    const int n = std::as_const(s->solver).problem().n_dof();
    s->w.resize(n);
    for (int i = 0; i < n; ++i) s->w[i] = w[i];
    const Eigen::Matrix3d R = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(rotation);
    s->solver.solve(Eigen::Vector3d(position[0], position[1], position[2]), R, s->w, s->result);
    return answer(s, tensions, wrench_error);
}

void taut_solver_info(const taut_solver* s, taut_info* info) {
    if (!s || !info) return;
    const Result& r = s->result;
    info->status = static_cast<int>(r.status);
    info->method = static_cast<int>(r.method);
    info->objective = r.objective;
    info->residual = r.residual;
    info->margin = r.margin;
    info->iterations = r.info.iterations;
    info->free_cables[0] = r.free_cables[0];
    info->free_cables[1] = r.free_cables[1];
}

int taut_solver_certificate(const taut_solver* s, double* y) {
    if (!s || !y) return 0;
    const Wrench& c = s->result.certificate;
    for (Eigen::Index i = 0; i < c.size(); ++i) y[i] = c[i];
    return static_cast<int>(c.size());
}

void taut_rotation_zyx(double alpha, double beta, double gamma, double* rotation) {
    if (!rotation) return;
    const Eigen::Matrix3d R = rotation_zyx(alpha, beta, gamma);
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) rotation[3 * i + j] = R(i, j);
}

const char* taut_status_message(int status) {
    switch (status) {
        case TAUT_OPTIMAL: case TAUT_FEASIBLE: case TAUT_RELAXED: case TAUT_HELD: case TAUT_NOT_RUN:
        case TAUT_INFEASIBLE: case TAUT_RANK_DEFICIENT: case TAUT_NUMERICAL_ERROR: case TAUT_METHOD_FAILED:
        case TAUT_ITERATION_LIMIT: case TAUT_ILL_CONDITIONED: case TAUT_INVALID_INPUT:
            return status_message(static_cast<Status>(status));
    }
    return "unknown status";
}

const char* taut_version(void) { return kVersion; }

}  // extern "C"
