// GLPK as a benchmark peer (Debian: apt-get install libglpk-dev).
//
// Used the way a user solving a sequence of problems would: one problem object built once (rows
// fixed at w, columns double-bounded by the tension limits, the cost set once); per solve, the row
// bounds are set to the new w and the constraint matrix is reloaded only when it changed; the
// simplex starts from the previous optimal basis (GLPK keeps it in the problem object), with the
// presolver off and all terminal output off. Should the previous basis be singular for the new
// matrix, an advanced initial basis is built and the solve repeated (counted as a fallback).
#include "peer.h"

#include <glpk.h>

#include <cstring>
#include <vector>

struct taut_peer {
    glp_prob* lp = nullptr;
    glp_smcp parm{};
    int n = 0, m = 0;
    std::vector<double> last_A;
    std::vector<int> ia, ja;
    std::vector<double> ar;
    long fallbacks = 0;
};

extern "C" {

const char* taut_peer_name(void) { return "glpk"; }
const char* taut_peer_version(void) { return glp_version(); }
const char* taut_peer_settings(void) {
    return "problem object built once; per solve: row bounds = w, matrix reloaded only when it changed; "
           "dual simplex (GLP_DUALP) warm-started from the previous basis; presolve off; messages off";
}

taut_peer* taut_peer_create(int n, int m, const double* t_min, const double* t_max, const double* cost) {
    glp_term_out(GLP_OFF);
    auto* p = new taut_peer;
    p->n = n;
    p->m = m;
    p->lp = glp_create_prob();
    glp_set_obj_dir(p->lp, GLP_MIN);
    glp_add_rows(p->lp, n);
    glp_add_cols(p->lp, m);
    for (int j = 0; j < m; ++j) {
        if (t_min[j] == t_max[j])
            glp_set_col_bnds(p->lp, j + 1, GLP_FX, t_min[j], t_max[j]);
        else
            glp_set_col_bnds(p->lp, j + 1, GLP_DB, t_min[j], t_max[j]);
        glp_set_obj_coef(p->lp, j + 1, cost[j]);
    }
    for (int i = 0; i < n; ++i) glp_set_row_bnds(p->lp, i + 1, GLP_FX, 0.0, 0.0);
    // GLPK's arrays are 1-based: entry 0 is unused.
    p->ia.assign(n * m + 1, 0);
    p->ja.assign(n * m + 1, 0);
    p->ar.assign(n * m + 1, 0.0);
    for (int j = 0; j < m; ++j)
        for (int i = 0; i < n; ++i) {
            const int k = 1 + j * n + i;
            p->ia[k] = i + 1;
            p->ja[k] = j + 1;
        }
    glp_init_smcp(&p->parm);
    p->parm.msg_lev = GLP_MSG_OFF;
    p->parm.presolve = GLP_OFF;
    p->parm.meth = GLP_DUALP;
    glp_adv_basis(p->lp, 0);
    return p;
}

int taut_peer_solve(taut_peer* p, const double* A, const double* w, double* T, double* objective) {
    const int n = p->n, m = p->m;
    if (p->last_A.empty() || std::memcmp(p->last_A.data(), A, sizeof(double) * n * m) != 0) {
        p->last_A.assign(A, A + n * m);
        std::memcpy(p->ar.data() + 1, A, sizeof(double) * n * m);
        glp_load_matrix(p->lp, n * m, p->ia.data(), p->ja.data(), p->ar.data());
    }
    for (int i = 0; i < n; ++i) glp_set_row_bnds(p->lp, i + 1, GLP_FX, w[i], w[i]);
    int ret = glp_simplex(p->lp, &p->parm);
    if (ret == GLP_EBADB || ret == GLP_ESING || ret == GLP_ECOND) {
        ++p->fallbacks;
        glp_adv_basis(p->lp, 0);
        ret = glp_simplex(p->lp, &p->parm);
    }
    if (ret != 0) return 1000 + ret;
    if (glp_get_status(p->lp) != GLP_OPT) return glp_get_status(p->lp);
    for (int j = 0; j < m; ++j) T[j] = glp_get_col_prim(p->lp, j + 1);
    *objective = glp_get_obj_val(p->lp);
    return 0;
}

long taut_peer_fallbacks(const taut_peer* p) { return p->fallbacks; }

void taut_peer_destroy(taut_peer* p) {
    if (!p) return;
    glp_delete_prob(p->lp);
    delete p;
}

}  // extern "C"
