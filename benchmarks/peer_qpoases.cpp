// qpOASES as a benchmark peer (PyPI: pip install cmeel-qpoases).
//
// qpOASES is an active-set QP solver; with a zero Hessian (HST_ZERO) it solves the LP. Used the way
// a user solving a sequence would: one SQProblem built once; the first problem is solved with init(),
// every later one with hotstart() from the previous active set, passing the new matrix only when it
// changed (SQProblem::hotstart with matrices, else QProblem::hotstart with new bounds only);
// print level PL_NONE, otherwise default options. A failed hotstart is followed by a cold init()
// (counted as a fallback).
#include "peer.h"

#include <qpOASES.hpp>

#include <cstring>
#include <vector>

namespace {
#ifndef TAUT_QPOASES_VERSION
#define TAUT_QPOASES_VERSION "3.2"
#endif
const char kVersion[] = TAUT_QPOASES_VERSION;
constexpr int kMaxWorkingSetChanges = 1000;
}  // namespace

struct taut_peer {
    qpOASES::SQProblem qp;
    int n = 0, m = 0;
    bool initialised = false;
    std::vector<double> g, lb, ub, A_rows, last_A;
    long fallbacks = 0;
    taut_peer(int n_, int m_) : qp(m_, n_, qpOASES::HST_ZERO), n(n_), m(m_) {}
};

extern "C" {

const char* taut_peer_name(void) { return "qpoases"; }
const char* taut_peer_version(void) { return kVersion; }
const char* taut_peer_settings(void) {
    return "SQProblem with a zero Hessian (HST_ZERO, the LP); init() once, then hotstart() from the previous "
           "active set, the matrix passed only when it changed; PL_NONE, default options";
}

taut_peer* taut_peer_create(int n, int m, const double* t_min, const double* t_max, const double* cost) {
    auto* p = new taut_peer(n, m);
    qpOASES::Options options;
    options.printLevel = qpOASES::PL_NONE;
    p->qp.setOptions(options);
    p->g.assign(cost, cost + m);
    p->lb.assign(t_min, t_min + m);
    p->ub.assign(t_max, t_max + m);
    p->A_rows.assign(n * m, 0.0);
    return p;
}

int taut_peer_solve(taut_peer* p, const double* A, const double* w, double* T, double* objective) {
    const int n = p->n, m = p->m;
    const bool new_matrix = p->last_A.empty() || std::memcmp(p->last_A.data(), A, sizeof(double) * n * m) != 0;
    if (new_matrix) {
        p->last_A.assign(A, A + n * m);
        for (int i = 0; i < n; ++i)
            for (int j = 0; j < m; ++j) p->A_rows[i * m + j] = A[j * n + i];  // qpOASES wants row-major
    }
    const qpOASES::real_t* no_hessian = nullptr;
    qpOASES::int_t nwsr = kMaxWorkingSetChanges;
    qpOASES::returnValue ret;
    if (!p->initialised) {
        ret = p->qp.init(no_hessian, p->g.data(), p->A_rows.data(), p->lb.data(), p->ub.data(), w, w, nwsr);
    } else if (new_matrix) {
        ret = p->qp.hotstart(no_hessian, p->g.data(), p->A_rows.data(), p->lb.data(), p->ub.data(), w, w, nwsr);
    } else {
        ret = p->qp.hotstart(p->g.data(), p->lb.data(), p->ub.data(), w, w, nwsr);
    }
    if (ret != qpOASES::SUCCESSFUL_RETURN && p->initialised) {
        ++p->fallbacks;
        p->qp.reset();
        nwsr = kMaxWorkingSetChanges;
        ret = p->qp.init(no_hessian, p->g.data(), p->A_rows.data(), p->lb.data(), p->ub.data(), w, w, nwsr);
    }
    if (ret != qpOASES::SUCCESSFUL_RETURN) {
        p->initialised = false;
        return static_cast<int>(ret) == 0 ? -1 : static_cast<int>(ret);
    }
    p->initialised = true;
    p->qp.getPrimalSolution(T);
    double obj = 0.0;
    for (int j = 0; j < m; ++j) obj += p->g[j] * T[j];
    *objective = obj;
    return 0;
}

long taut_peer_fallbacks(const taut_peer* p) { return p->fallbacks; }

void taut_peer_destroy(taut_peer* p) { delete p; }

}  // extern "C"
