// DAQP as a benchmark peer (its C sources are vendored in third_party/daqp; see the README there).
//
// DAQP is a dual active-set solver for small dense QPs; with no Hessian it solves an LP by proximal
// point iterations. This file is built four times (CMakeLists.txt), one plugin per way of calling it:
//   daqp-lp        LP   min cᵀT                       working set reset before every solve (cold)
//   daqp-lp-warm   LP   min cᵀT                       working set of the previous solve kept (warm)
//   daqp-qp        QP   min ½‖T‖² (H = I, taut's min-norm)   cold
//   daqp-qp-warm   QP   min ½‖T‖²                            warm
// The variables are T; the tension limits are DAQP's simple bounds, A·T = w its general rows, marked
// as equalities (active and immutable). One workspace is set up once (no allocation per solve); per
// solve the row bounds are set to w and the matrix is refreshed only when it changed
// (daqp_update_ldp with the matching mask), as a user solving a sequence would. Only DAQP's exit
// flag "optimal" counts as an answer; a warm solve that ends in anything but optimal or infeasible
// (cycling, iteration limit) is repeated cold and counted as a fallback.
#include "peer.h"

extern "C" {
#include "api.h"
#include "auxiliary.h"
#include "constants.h"
#include "utils.h"
}

#include <cstring>
#include <vector>

#ifndef TAUT_DAQP_QP
#error "build with TAUT_DAQP_QP=0 (LP) or 1 (QP)"
#endif
#ifndef TAUT_DAQP_WARM
#error "build with TAUT_DAQP_WARM=0 (cold) or 1 (warm)"
#endif
#ifndef TAUT_DAQP_VERSION
#define TAUT_DAQP_VERSION "unknown"
#endif

namespace {
constexpr bool kQp = TAUT_DAQP_QP != 0;
constexpr bool kWarm = TAUT_DAQP_WARM != 0;
constexpr int kEquality = DAQP_ACTIVE | DAQP_IMMUTABLE;
}  // namespace

struct taut_peer {
    int n = 0, m = 0;  // n rows of A (DOF), m cables (DAQP's variables)
    std::vector<double> H, f, A_rows, last_A, upper, lower, x, lam;
    std::vector<int> sense, sense_cold;
    DAQPProblem qp{};
    DAQPWorkspace work{};
    bool set_up = false;
    long fallbacks = 0;
};

namespace {

// Cold start: every inequality leaves the working set; the equalities stay (they are immutable).
int refresh(taut_peer* p, int mask, bool cold) {
    if (cold) {
        daqp_deactivate_constraints(&p->work);
        p->sense = p->sense_cold;
        p->qp.sense = p->sense.data();
        mask |= DAQP_UPDATE_sense;
    } else if (mask & DAQP_UPDATE_M) {
        p->qp.sense = p->work.sense;  // keep the previous working set across a new matrix
        mask |= DAQP_UPDATE_sense;
    }
    return daqp_update_ldp(mask, &p->work, &p->qp);
}

int run(taut_peer* p, double* T, double* objective) {
    DAQPResult res{};
    res.x = p->x.data();
    res.lam = p->lam.data();
    daqp_solve(&res, &p->work);
    if (res.exitflag != DAQP_EXIT_OPTIMAL) return res.exitflag == 0 ? -100 : res.exitflag;
    double obj = 0.0;
    for (int j = 0; j < p->m; ++j) {
        T[j] = p->x[j];
        obj += kQp ? 0.5 * p->x[j] * p->x[j] : p->f[j] * p->x[j];
    }
    *objective = obj;
    return 0;
}

}  // namespace

extern "C" {

const char* taut_peer_name(void) {
    return kQp ? (kWarm ? "daqp-qp-warm" : "daqp-qp") : (kWarm ? "daqp-lp-warm" : "daqp-lp");
}
const char* taut_peer_version(void) { return TAUT_DAQP_VERSION; }
const char* taut_peer_objective(void) { return kQp ? "min-norm" : "lp"; }
const char* taut_peer_settings(void) {
    if (kQp)
        return kWarm ? "QP min 1/2 |T|^2 (H = I, f = 0): one workspace set up once; per solve w as the bounds of the "
                       "equality rows, the matrix refreshed only when it changed, the previous working set kept "
                       "(warm); default settings"
                     : "QP min 1/2 |T|^2 (H = I, f = 0): one workspace set up once; per solve w as the bounds of the "
                       "equality rows, the matrix refreshed only when it changed, the working set reset to the "
                       "equalities (cold); default settings";
    return kWarm ? "LP min c'T (no Hessian: proximal point): one workspace set up once; per solve w as the bounds "
                   "of the equality rows, the matrix refreshed only when it changed, the previous working set kept "
                   "(warm); default settings"
                 : "LP min c'T (no Hessian: proximal point): one workspace set up once; per solve w as the bounds "
                   "of the equality rows, the matrix refreshed only when it changed, the working set reset to the "
                   "equalities (cold); default settings";
}

taut_peer* taut_peer_create(int n, int m, const double* t_min, const double* t_max, const double* cost) {
    auto* p = new taut_peer;
    p->n = n;
    p->m = m;
    const int rows = m + n;  // m simple bounds, then the n rows of A
    if (kQp) {
        p->H.assign(m * m, 0.0);
        for (int j = 0; j < m; ++j) p->H[j * m + j] = 1.0;
    } else {
        p->f.assign(cost, cost + m);
    }
    p->A_rows.assign(n * m, 0.0);
    p->upper.assign(rows, 0.0);
    p->lower.assign(rows, 0.0);
    for (int j = 0; j < m; ++j) {
        p->lower[j] = t_min[j];
        p->upper[j] = t_max[j];
    }
    p->sense_cold.assign(rows, 0);
    for (int i = m; i < rows; ++i) p->sense_cold[i] = kEquality;
    p->sense = p->sense_cold;
    p->x.assign(m, 0.0);
    p->lam.assign(rows, 0.0);
    p->qp.n = m;
    p->qp.m = rows;
    p->qp.ms = m;
    p->qp.H = kQp ? p->H.data() : nullptr;
    p->qp.f = kQp ? nullptr : p->f.data();
    p->qp.A = p->A_rows.data();
    p->qp.bupper = p->upper.data();
    p->qp.blower = p->lower.data();
    p->qp.sense = p->sense.data();
    p->qp.break_points = nullptr;
    p->qp.nh = 0;
    p->qp.problem_type = 0;
    return p;
}

int taut_peer_solve(taut_peer* p, const double* A, const double* w, double* T, double* objective) {
    const int n = p->n, m = p->m;
    int mask = DAQP_UPDATE_d;
    if (p->last_A.empty() || std::memcmp(p->last_A.data(), A, sizeof(double) * n * m) != 0) {
        p->last_A.assign(A, A + n * m);
        for (int i = 0; i < n; ++i)
            for (int j = 0; j < m; ++j) p->A_rows[i * m + j] = A[j * n + i];  // DAQP wants row-major
        mask |= DAQP_UPDATE_M;
    }
    for (int i = 0; i < n; ++i) p->lower[m + i] = p->upper[m + i] = w[i];
    if (!p->set_up) {
        // The first problem sets the workspace up (allocation happens here only).
        p->sense = p->sense_cold;
        p->qp.sense = p->sense.data();
        const int flag = setup_daqp(&p->qp, &p->work, nullptr);
        if (flag < 0) {
            p->work = DAQPWorkspace{};  // setup_daqp has freed what it allocated
            return flag;
        }
        p->set_up = true;
        return run(p, T, objective);
    }
    int flag = refresh(p, mask, !kWarm);
    if (flag < 0) {
        // The new data contradict the kept working set (or the bounds): start again from the equalities.
        if (!kWarm) return flag;
        ++p->fallbacks;
        flag = refresh(p, mask | DAQP_UPDATE_M, true);
        if (flag < 0) return flag;
    }
    int code = run(p, T, objective);
    if (kWarm && code != 0 && code != DAQP_EXIT_INFEASIBLE) {
        ++p->fallbacks;
        if (refresh(p, mask | DAQP_UPDATE_M, true) >= 0) code = run(p, T, objective);
    }
    return code;
}

long taut_peer_fallbacks(const taut_peer* p) { return p->fallbacks; }

void taut_peer_destroy(taut_peer* p) {
    if (!p) return;
    if (p->set_up) {
        free_daqp_workspace(&p->work);
        free_daqp_ldp(&p->work);
    }
    delete p;
}

}  // extern "C"
