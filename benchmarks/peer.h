// The interface between the benchmark (taut_bench) and a peer solver plugin.
//
// Each external solver lives in its own shared module (taut_peer_<name>.so, '-' in the name written
// '_'; DAQP has four: daqp_lp, daqp_lp_warm, daqp_qp, daqp_qp_warm), loaded with dlopen at
// run time. The benchmark itself links nothing but taut and Eigen, so it starts and runs whatever
// peers are missing: a module that was not built, or whose solver library cannot be loaded, is
// reported as skipped with the loader's message.
//
// Every peer solves the same problem as one of taut's methods, the LP (ouyang-shang, simplex)
//     minimise cᵀT  subject to  A·T = w,  t_min ≤ T ≤ t_max
// or, if it says so (taut_peer_objective), min-norm's QP: minimise ½‖T‖² on the same set,
// with A given column-major (n × m), as Eigen stores it. A peer keeps its problem object between
// calls and updates only what changed (the wrench always, the matrix when it differs from the
// previous call), warm-starting from the previous solution, as a user solving a sequence would
// (or, if its settings line says "cold", restarting at every call).
#pragma once

#ifdef __cplusplus
extern "C" {
#endif

typedef struct taut_peer taut_peer;

// The module's exported functions; the benchmark looks up each name with dlsym.
typedef const char* (*taut_peer_name_fn)(void);      // "glpk", "qpoases", "daqp-lp", ...
typedef const char* (*taut_peer_version_fn)(void);   // the solver library's version
typedef const char* (*taut_peer_settings_fn)(void);  // how it is called, one line for the report
// Optional: which objective the peer minimises, "lp" (cᵀT, the default when absent) or "min-norm"
// (½‖T‖², taut's min-norm with its default weights and reference).
typedef const char* (*taut_peer_objective_fn)(void);
// Returns NULL on failure.
typedef taut_peer* (*taut_peer_create_fn)(int n, int m, const double* t_min, const double* t_max, const double* cost);
// Returns 0 when the solver reports an optimum (T and *objective filled), else a non-zero code.
typedef int (*taut_peer_solve_fn)(taut_peer* peer, const double* A_colmajor, const double* w, double* T,
                                  double* objective);
// How many solves needed a fallback (e.g. a cold restart after a singular warm-start basis).
typedef long (*taut_peer_fallbacks_fn)(const taut_peer* peer);
typedef void (*taut_peer_destroy_fn)(taut_peer* peer);

#ifdef __cplusplus
}
#endif
