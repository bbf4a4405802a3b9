/* taut's C ABI: the real-time solver (include/taut/solver.hpp) behind an opaque handle, for C,
 * firmware, PLC runtimes and FFI (Rust, Julia, MATLAB). Link with the shared library taut_c
 * (CMake target taut::c).
 *
 * Plain arrays of double, row-major: A is n x m (A[i*m + j]), anchors and attachments m x 3, the
 * rotation 3 x 3. Status codes are those of taut::Status (types.hpp), values append-only: >= 0
 * success (RELAXED and HELD succeed without balancing w: see wrench_error), < 0 failure. No C++
 * exception crosses this boundary; nothing allocates after taut_solver_create.
 *
 * The problem and the on_infeasible modes are written out in types.hpp and solver.hpp. */
#ifndef TAUT_H
#define TAUT_H

#if defined(_WIN32)
#  if defined(TAUT_C_BUILDING)
#    define TAUT_C_API __declspec(dllexport)
#  else
#    define TAUT_C_API __declspec(dllimport)
#  endif
#else
#  define TAUT_C_API __attribute__((visibility("default")))
#endif

#ifdef __cplusplus
extern "C" {
#endif

enum {
    TAUT_OPTIMAL = 0,
    TAUT_FEASIBLE = 1,
    TAUT_RELAXED = 2,
    TAUT_HELD = 3,
    TAUT_NOT_RUN = -1,
    TAUT_INFEASIBLE = -100,
    TAUT_RANK_DEFICIENT = -101,
    TAUT_NUMERICAL_ERROR = -200,
    TAUT_METHOD_FAILED = -201,
    TAUT_ITERATION_LIMIT = -202,
    TAUT_ILL_CONDITIONED = -203,
    TAUT_INVALID_INPUT = -300
};

/* taut::Method */
enum {
    TAUT_METHOD_AUTO = 0,
    TAUT_METHOD_OUYANG_SHANG = 1,
    TAUT_METHOD_FEASIBLE_CENTER = 2,
    TAUT_METHOD_SIMPLEX = 3,
    TAUT_METHOD_INTERVAL = 4,
    TAUT_METHOD_CLOSED_FORM = 5,
    TAUT_METHOD_IMPROVED_CLOSED_FORM = 6,
    TAUT_METHOD_MIN_NORM = 7,
    TAUT_METHOD_CENTROID = 8,
    TAUT_METHOD_MAX_MARGIN = 9
};

/* taut::OnInfeasible */
enum { TAUT_ON_INFEASIBLE_FAIL = 0, TAUT_ON_INFEASIBLE_RELAX = 1, TAUT_ON_INFEASIBLE_HOLD = 2 };

/* taut::PlatformKind */
enum { TAUT_POINT_2D = 0, TAUT_POINT_3D = 1, TAUT_PLANAR = 2, TAUT_SPATIAL = 3 };

/* taut::Settings; taut_default_options fills the library's defaults. */
typedef struct taut_settings {
    double feasibility_tolerance;
    double residual_tolerance;
    double rank_tolerance;
    int iteration_limit;
} taut_settings;

typedef struct taut_options {
    int method;                    /* TAUT_METHOD_* */
    int on_infeasible;             /* TAUT_ON_INFEASIBLE_* */
    taut_settings settings;
    const double* wrench_weights;  /* relax: n values > 0, copied at create; NULL for all ones */
} taut_options;

/* What the last solve gave besides the tensions. */
typedef struct taut_info {
    int status;
    int method;            /* the method that ran (AUTO resolved) */
    double objective;      /* c'T */
    double residual;       /* ||A T - w||_inf */
    double margin;         /* min_j min(T_j - t_min_j, t_max_j - T_j) */
    int iterations;
    int free_cables[2];    /* r = 2 methods: the plane's cables, else -1 */
} taut_info;

typedef struct taut_solver taut_solver;

TAUT_C_API void taut_default_options(taut_options* options);

/* n DOF (1..6), m cables (n..16); t_min, t_max: m values; cost: m values or NULL (all ones);
 * options: NULL for the defaults. NULL on bad sizes, NULL arrays, codes out of range, settings
 * outside taut::settings_valid (each tolerance in (0, 0.01), iteration_limit 1..10^7) or no memory. */
TAUT_C_API taut_solver* taut_solver_create(int n, int m, const double* t_min, const double* t_max, const double* cost,
                                           const taut_options* options);
/* With a geometry (kinematics.hpp) for taut_solve_pose: kind TAUT_SPATIAL etc., anchors and
 * attachments m x 3 (base frame and platform frame). */
TAUT_C_API taut_solver* taut_solver_create_geometry(int kind, int m, const double* anchors, const double* attachments,
                                                    const double* t_min, const double* t_max, const double* cost,
                                                    const taut_options* options);
TAUT_C_API void taut_solver_destroy(taut_solver* solver);
/* Forget every warm start and the last valid tensions. */
TAUT_C_API void taut_solver_reset(taut_solver* solver);

/* One pose: A (n x m, row-major) and w (n). tensions receives m values (NaN on failure);
 * wrench_error, if not NULL, n values: A T - w for RELAXED and HELD, NaN otherwise. Returns the
 * status (TAUT_INVALID_INPUT for a NULL pointer). */
TAUT_C_API int taut_solve(taut_solver* solver, const double* A, const double* w, double* tensions, double* wrench_error);
/* One pose of the geometry: position (3), rotation (3 x 3, row-major), w (n). */
TAUT_C_API int taut_solve_pose(taut_solver* solver, const double* position, const double* rotation, const double* w,
                               double* tensions, double* wrench_error);
/* The last solve's details. */
TAUT_C_API void taut_solver_info(const taut_solver* solver, taut_info* info);
/* The last solve's Farkas vector y (n values into y) when its normal solve was INFEASIBLE (also
 * under RELAXED and HELD): every T with A T = w has (A'y)'T = y'w, which no T within the limits
 * reaches. Returns n, or 0 (y untouched) when there is none or an argument is NULL. */
TAUT_C_API int taut_solver_certificate(const taut_solver* solver, double* y);

/* R = Rz(alpha) Ry(beta) Rx(gamma), radians, row-major into rotation (9 values). */
TAUT_C_API void taut_rotation_zyx(double alpha, double beta, double gamma, double* rotation);
/* A static string explaining a status code. */
TAUT_C_API const char* taut_status_message(int status);
/* The library's version, e.g. "0.4.0". */
TAUT_C_API const char* taut_version(void);

#ifdef __cplusplus
}
#endif

#endif /* TAUT_H */
