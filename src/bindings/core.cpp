// taut._core: a thin nanobind layer over the C++ core. Arrays arrive already checked (shape, dtype,
// contiguity, finiteness) by the Python package, which also owns every error message; outputs are
// numpy arrays allocated in Python and filled here.
#include <nanobind/nanobind.h>
#include <nanobind/ndarray.h>

#include "taut/taut.hpp"

#include <string>
#include <utility>

namespace nb = nanobind;
using namespace taut;

template <typename... Shape>
using In = nb::ndarray<const double, nb::numpy, nb::c_contig, nb::device::cpu, Shape...>;
template <typename... Shape>
using Out = nb::ndarray<double, nb::numpy, nb::c_contig, nb::device::cpu, Shape...>;
using Ints = nb::ndarray<int, nb::numpy, nb::c_contig, nb::device::cpu, nb::ndim<1>>;
using Vec = Eigen::Map<const Eigen::VectorXd>;

static Problem make_problem(In<nb::ndim<2>> A, In<nb::ndim<1>> w, In<nb::ndim<1>> t_min, In<nb::ndim<1>> t_max,
                            In<nb::ndim<1>> cost) {
    const std::size_t n = A.shape(0), m = A.shape(1);
    if (n < 1 || n > static_cast<std::size_t>(kMaxDof) || m < 1 || m > static_cast<std::size_t>(kMaxCables) ||
        w.shape(0) != n || t_min.shape(0) != m || t_max.shape(0) != m || cost.shape(0) != m)
        throw nb::value_error("solve: inconsistent array shapes");
    Problem p;
    using RowMajor = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
    p.A = Eigen::Map<const RowMajor>(A.data(), static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(m));
    p.w = Vec(w.data(), static_cast<Eigen::Index>(w.shape(0)));
    p.t_min = Vec(t_min.data(), static_cast<Eigen::Index>(t_min.shape(0)));
    p.t_max = Vec(t_max.data(), static_cast<Eigen::Index>(t_max.shape(0)));
    p.cost = Vec(cost.data(), static_cast<Eigen::Index>(cost.shape(0)));
    return p;
}

static Settings make_settings(double feasibility, double residual, double rank, int iterations) {
    Settings s;
    s.feasibility_tolerance = feasibility;
    s.residual_tolerance = residual;
    s.rank_tolerance = rank;
    s.iteration_limit = iterations;
    return s;
}

static nb::tuple info_tuple(const Info& i) {
    return nb::make_tuple(evidence_name(i.evidence), i.iterations, i.smallest_pivot, i.tolerance, i.certificate_gap,
                          i.refined, i.fallback);
}

// pulleys: (m, 7) rows [axis (3), zero direction (3), radius], radius 0 for a cable without one;
// (0, 7) for a robot without pulleys.
static Geometry make_geometry(PlatformKind kind, In<nb::ndim<2>> anchors, In<nb::ndim<2>> attachments,
                              In<nb::ndim<2>> pulleys) {
    const Eigen::Index m = static_cast<Eigen::Index>(anchors.shape(0));
    if (pulleys.shape(1) != 7 || (pulleys.shape(0) != 0 && pulleys.shape(0) != anchors.shape(0)))
        throw nb::value_error("pulleys: inconsistent array shape");
    using Rows3 = Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>>;
    Geometry g;
    g.kind = kind;
    g.anchors = Rows3(anchors.data(), m, 3).transpose();
    g.attachments = Rows3(attachments.data(), m, 3).transpose();
    g.has_pulleys = pulleys.shape(0) != 0;
    for (Eigen::Index i = 0; g.has_pulleys && i < m; ++i) {
        const double* row = pulleys.data() + 7 * i;
        g.pulleys[i].axis = Eigen::Vector3d(row[0], row[1], row[2]);
        g.pulleys[i].zero_direction = Eigen::Vector3d(row[3], row[4], row[5]);
        g.pulleys[i].radius = row[6];
    }
    return g;
}

// The Solver binding's result: one per thread, so that a solve allocates nothing in C++.
static Result& solver_result() {
    thread_local Result r;
    return r;
}

// The Python Solver's core: taut::Solver and the outputs of its calls, which Python sees as two
// arrays over this storage (outputs()), so that a call passes its inputs alone and allocates nothing.
struct BoundSolver : Solver {
    using Solver::Solver;
    double tensions[kMaxCables];   // the last call's tensions (m)
    double wrench_error[kMaxDof];  // its A·T − w (n) for RELAXED and HELD, else NaN
    double rotation_tolerance = 0.0;  // the pose calls' test of a rotation (is_rotation)
};

static void solver_outcome_arrays(BoundSolver& s, const Result& r) {
    const Eigen::Index n = std::as_const(s).problem().n_dof();  // (const: the kept factors stay usable)
    for (Eigen::Index j = 0; j < r.tensions.size(); ++j) s.tensions[j] = r.tensions[j];
    const bool has_error = r.wrench_error.size() == n;
    for (Eigen::Index i = 0; i < n; ++i) s.wrench_error[i] = has_error ? r.wrench_error[i] : NAN;
}

static nb::tuple solver_outcome(BoundSolver& s, const Result& r) {
    solver_outcome_arrays(s, r);
    return nb::make_tuple(r.status, r.method, r.objective, r.residual, r.free_cables[0], r.free_cables[1], r.margin,
                          r.solve_time);
}

// R is a rotation to within tolerance (kinematics.py's check_rotation, in plain arithmetic):
// max |RᵀR − I| and |det R − 1| at most tolerance.
static bool is_rotation(const double* r, double tolerance) {
    const double a = r[0], b = r[1], c = r[2], d = r[3], e = r[4], f = r[5], g = r[6], h = r[7], i = r[8];
    double off = std::fabs(a * a + d * d + g * g - 1.0);
    off = max_of(off, std::fabs(b * b + e * e + h * h - 1.0));
    off = max_of(off, std::fabs(c * c + f * f + i * i - 1.0));
    off = max_of(off, std::fabs(a * b + d * e + g * h));
    off = max_of(off, std::fabs(a * c + d * f + g * i));
    off = max_of(off, std::fabs(b * c + e * f + h * i));
    const double det = a * (e * i - f * h) - b * (d * i - f * g) + c * (d * h - e * g);
    return off <= tolerance && std::fabs(det - 1.0) <= tolerance;
}

// The Python Solver's calls take their arrays as handles, cast without conversion: a call answers
// None (not an exception, which costs nanobind a few µs to build) when one is not a C-contiguous
// float64 array of the core's shape, and the Python side converts them and calls again.

// A and w into the Solver's problem; false when their shapes are not the problem's.
static bool load_solver_problem(BoundSolver& self, nb::handle A_handle, nb::handle w_handle) {
    In<nb::ndim<2>> A;
    In<nb::ndim<1>> w;
    if (!nb::try_cast(A_handle, A, false) || !nb::try_cast(w_handle, w, false)) return false;
    Problem& p = self.problem();
    const std::size_t n = static_cast<std::size_t>(p.n_dof()), m = static_cast<std::size_t>(p.n_cables());
    if (A.shape(0) != n || A.shape(1) != m || w.shape(0) != n) return false;
    using RowMajor = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
    p.A = Eigen::Map<const RowMajor>(A.data(), static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(m));
    p.w = Vec(w.data(), static_cast<Eigen::Index>(n));
    return true;
}

// One pose through the Solver into r; false (nothing solved) when the arrays are not of the core's
// form. A rotation that is not one is INVALID_INPUT, as the C++ Solver cannot tell.
static bool solve_solver_pose(BoundSolver& self, nb::handle position_handle, nb::handle rotation_handle,
                              nb::handle w_handle, Result& r) {
    In<nb::shape<3>> position;
    In<nb::shape<3, 3>> rotation;
    In<nb::ndim<1>> w;
    if (!nb::try_cast(position_handle, position, false) || !nb::try_cast(rotation_handle, rotation, false) ||
        !nb::try_cast(w_handle, w, false))
        return false;
    const Problem& p = std::as_const(self).problem();
    const std::size_t n = static_cast<std::size_t>(p.n_dof()), m = static_cast<std::size_t>(p.n_cables());
    if (w.shape(0) != n) return false;
    if (is_rotation(rotation.data(), self.rotation_tolerance)) {
        const Wrench wrench = Vec(w.data(), static_cast<Eigen::Index>(n));
        using RowMajor3 = Eigen::Matrix<double, 3, 3, Eigen::RowMajor>;
        self.solve(Eigen::Vector3d(position(0), position(1), position(2)), Eigen::Map<const RowMajor3>(rotation.data()),
                   wrench, r);
    } else {
        r.info = Info();
        detail::fail(Status::INVALID_INPUT, static_cast<int>(m), r, Evidence::INPUT_CHECK);
    }
    return true;
}

// The platform body for interference.hpp: faces (f, 4) rows [n (3), c] with n·x ≤ c in the platform
// frame, plane [n (3), c] read when flat; no faces: no platform check.
static PlatformShape make_platform_shape(In<nb::ndim<2>> faces, bool flat, In<nb::shape<4>> plane, double tolerance) {
    if (faces.shape(1) != 4 || faces.shape(0) > static_cast<std::size_t>(kMaxShapeFaces))
        throw nb::value_error("platform shape: inconsistent array shape");
    PlatformShape shape;
    shape.n_faces = static_cast<int>(faces.shape(0));
    for (int k = 0; k < shape.n_faces; ++k) {
        shape.normals[k] = Eigen::Vector3d(faces(k, 0), faces(k, 1), faces(k, 2));
        shape.offsets[k] = faces(k, 3);
    }
    shape.flat = flat;
    shape.plane_normal = Eigen::Vector3d(plane(0), plane(1), plane(2));
    shape.plane_offset = plane(3);
    shape.tolerance = tolerance;
    return shape;
}

NB_MODULE(_core, mod) {
    mod.attr("__version__") = kVersion;
    mod.attr("MAX_DOF") = kMaxDof;
    mod.attr("MAX_CABLES") = kMaxCables;
    mod.attr("CLOSURE_TOLERANCE") = kClosureTolerance;

    nb::enum_<Status>(mod, "Status", nb::is_arithmetic(), "Outcome of a solve; values are stable (append-only). >= 0 is success.")
        .value("OPTIMAL", Status::OPTIMAL)
        .value("FEASIBLE", Status::FEASIBLE)
        .value("RELAXED", Status::RELAXED)
        .value("HELD", Status::HELD)
        .value("NOT_RUN", Status::NOT_RUN)
        .value("INFEASIBLE", Status::INFEASIBLE)
        .value("RANK_DEFICIENT", Status::RANK_DEFICIENT)
        .value("NUMERICAL_ERROR", Status::NUMERICAL_ERROR)
        .value("METHOD_FAILED", Status::METHOD_FAILED)
        .value("ITERATION_LIMIT", Status::ITERATION_LIMIT)
        .value("ILL_CONDITIONED", Status::ILL_CONDITIONED)
        .value("INVALID_INPUT", Status::INVALID_INPUT);
    nb::enum_<Method>(mod, "Method")
        .value("AUTO", Method::AUTO)
        .value("OUYANG_SHANG", Method::OUYANG_SHANG)
        .value("FEASIBLE_CENTER", Method::FEASIBLE_CENTER)
        .value("SIMPLEX", Method::SIMPLEX)
        .value("INTERVAL", Method::INTERVAL)
        .value("CLOSED_FORM", Method::CLOSED_FORM)
        .value("IMPROVED_CLOSED_FORM", Method::IMPROVED_CLOSED_FORM)
        .value("MIN_NORM", Method::MIN_NORM)
        .value("CENTROID", Method::CENTROID)
        .value("MAX_MARGIN", Method::MAX_MARGIN);
    nb::enum_<PolygonKind>(mod, "PolygonKind", "What the feasible set of two redundant cables is.")
        .value("EMPTY", PolygonKind::EMPTY)
        .value("POINT", PolygonKind::POINT)
        .value("SEGMENT", PolygonKind::SEGMENT)
        .value("POLYGON", PolygonKind::POLYGON);
    nb::enum_<PlatformKind>(mod, "PlatformKind")
        .value("POINT_2D", PlatformKind::POINT_2D)
        .value("POINT_3D", PlatformKind::POINT_3D)
        .value("PLANAR", PlatformKind::PLANAR)
        .value("SPATIAL", PlatformKind::SPATIAL);

    mod.def("status_message", [](Status s) { return status_message(s); });
    mod.def("method_name", [](Method m) { return method_name(m); });
    mod.def("resolve_method", [](Method m, int n, int cables) { return resolve_method(m, n, cables); });
    mod.def("redundancy_range", [](Method m) {
        const RedundancyRange r = redundancy_range(m);
        return nb::make_tuple(r.min, r.max);
    });

    mod.def("rotation_zyx", [](double alpha, double beta, double gamma, Out<nb::shape<3, 3>> out) {
        const Eigen::Matrix3d R = rotation_zyx(alpha, beta, gamma);
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j) out(i, j) = R(i, j);
    });

    // Newton–Euler (dynamics.hpp) for k samples: rotations (k, 3, 3), the motion and the external
    // force and moment (k, 3) each, 3-D (z = 0 in a plane); fills out (k, n).
    mod.def("dynamic_wrenches",
            [](PlatformKind kind, double mass, In<nb::shape<3>> com, In<nb::shape<3, 3>> inertia, In<nb::shape<3>> gravity,
               In<nb::ndim<3>> rotations, In<nb::ndim<2>> omega, In<nb::ndim<2>> acceleration, In<nb::ndim<2>> alpha,
               In<nb::ndim<2>> force, In<nb::ndim<2>> moment, bool with_gravity, Out<nb::ndim<2>> out) {
                const std::size_t k = rotations.shape(0), n = static_cast<std::size_t>(dof_of(kind));
                for (const auto* a : {&omega, &acceleration, &alpha, &force, &moment})
                    if (a->shape(0) != k || a->shape(1) != 3) throw nb::value_error("dynamic_wrenches: inconsistent array shapes");
                if (rotations.shape(1) != 3 || rotations.shape(2) != 3 || out.shape(0) != k || out.shape(1) != n)
                    throw nb::value_error("dynamic_wrenches: inconsistent array shapes");
                RigidBody body;
                body.kind = kind;
                body.mass = mass;
                body.center_of_mass = Eigen::Vector3d(com(0), com(1), com(2));
                body.inertia = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(inertia.data());
                body.gravity = Eigen::Vector3d(gravity(0), gravity(1), gravity(2));
                using Row3 = Eigen::Map<const Eigen::Vector3d>;
                nb::gil_scoped_release release;
                MotionState state;
                for (std::size_t s = 0; s < k; ++s) {
                    state.rotation = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(rotations.data() + 9 * s);
                    state.angular_velocity = Row3(omega.data() + 3 * s);
                    state.acceleration = Row3(acceleration.data() + 3 * s);
                    state.angular_acceleration = Row3(alpha.data() + 3 * s);
                    dynamic_wrench(body, state, Row3(force.data() + 3 * s), Row3(moment.data() + 3 * s), with_gravity,
                                   out.data() + n * s);
                }
            });

    // Angular velocity and acceleration (dynamics.hpp: euler_rates) of k samples of three angles about
    // the coordinate axes (0 = x, 1 = y, 2 = z) in the order given: angles, rates, accelerations (k, 3).
    mod.def("euler_rates",
            [](int axis0, int axis1, int axis2, In<nb::ndim<2>> angles, In<nb::ndim<2>> rates, In<nb::ndim<2>> accelerations,
               Out<nb::ndim<2>> omega, Out<nb::ndim<2>> alpha) {
                const std::size_t k = angles.shape(0);
                for (const auto* a : {&angles, &rates, &accelerations})
                    if (a->shape(0) != k || a->shape(1) != 3) throw nb::value_error("euler_rates: inconsistent array shapes");
                if (omega.shape(0) != k || omega.shape(1) != 3 || alpha.shape(0) != k || alpha.shape(1) != 3)
                    throw nb::value_error("euler_rates: inconsistent array shapes");
                const int axes[3] = {axis0, axis1, axis2};
                for (int axis : axes)
                    if (axis < 0 || axis > 2) throw nb::value_error("euler_rates: an axis is 0, 1 or 2");
                Eigen::Vector3d w, a;
                for (std::size_t s = 0; s < k; ++s) {
                    euler_rates(axes, angles.data() + 3 * s, rates.data() + 3 * s, accelerations.data() + 3 * s, w, a);
                    for (int i = 0; i < 3; ++i) { omega(s, i) = w[i]; alpha(s, i) = a[i]; }
                }
            });

    // Fills out (k, n, m) for k poses. Returns None, or (pose, cable) of the first zero-length
    // cable. Shapes are checked here too, since a wrong one would write past the buffers.
    mod.def("structure_matrices",
            [](PlatformKind kind, In<nb::ndim<2>> anchors, In<nb::ndim<2>> attachments, In<nb::ndim<2>> positions,
               In<nb::ndim<3>> rotations, Out<nb::ndim<3>> out, In<nb::ndim<2>> pulleys) -> nb::object {
                const std::size_t m = anchors.shape(0), k = positions.shape(0);
                const std::size_t n = static_cast<std::size_t>(dof_of(kind));
                if (m < 1 || m > static_cast<std::size_t>(kMaxCables) || anchors.shape(1) != 3 ||
                    attachments.shape(0) != m || attachments.shape(1) != 3 || positions.shape(1) != 3 ||
                    rotations.shape(0) != k || rotations.shape(1) != 3 || rotations.shape(2) != 3 ||
                    out.shape(0) != k || out.shape(1) != n || out.shape(2) != m)
                    throw nb::value_error("structure_matrices: inconsistent array shapes");
                const Geometry g = make_geometry(kind, anchors, attachments, pulleys);
                std::ptrdiff_t bad_pose = -1;
                int bad_cable = -1;
                {
                    nb::gil_scoped_release release;
                    StructureMatrix A;
                    for (std::size_t s = 0; s < k && bad_pose < 0; ++s) {
                        const Eigen::Vector3d p(positions(s, 0), positions(s, 1), positions(s, 2));
                        const Eigen::Matrix3d R = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(
                            rotations.data() + 9 * s);
                        bad_cable = structure_matrix(g, p, R, A);
                        if (bad_cable >= 0) { bad_pose = static_cast<std::ptrdiff_t>(s); break; }
                        for (std::size_t i = 0; i < n; ++i)
                            for (std::size_t j = 0; j < m; ++j) out(s, i, j) = A(i, j);
                    }
                }
                if (bad_pose >= 0) return nb::make_tuple(bad_pose, bad_cable);
                return nb::none();
            });

    // Cable runs (kinematics.hpp) for k poses: lengths, wrap and swivel angles (k, m), exit points,
    // pulley centres and directions (k, m, 3). Returns None, or (pose, cable) of the first cable
    // with no direction.
    mod.def("cable_runs",
            [](PlatformKind kind, In<nb::ndim<2>> anchors, In<nb::ndim<2>> attachments, In<nb::ndim<2>> pulleys,
               In<nb::ndim<2>> positions, In<nb::ndim<3>> rotations, Out<nb::ndim<2>> lengths,
               Out<nb::ndim<2>> wrap_angles, Out<nb::ndim<2>> swivel_angles, Out<nb::ndim<3>> exit_points,
               Out<nb::ndim<3>> centers, Out<nb::ndim<3>> directions) -> nb::object {
                const std::size_t m = anchors.shape(0), k = positions.shape(0);
                const auto fits = [k, m](std::size_t rows, std::size_t cols) { return rows == k && cols == m; };
                if (m < 1 || m > static_cast<std::size_t>(kMaxCables) || anchors.shape(1) != 3 ||
                    attachments.shape(0) != m || attachments.shape(1) != 3 || positions.shape(1) != 3 ||
                    rotations.shape(0) != k || rotations.shape(1) != 3 || rotations.shape(2) != 3 ||
                    !fits(lengths.shape(0), lengths.shape(1)) || !fits(wrap_angles.shape(0), wrap_angles.shape(1)) ||
                    !fits(swivel_angles.shape(0), swivel_angles.shape(1)) ||
                    !fits(exit_points.shape(0), exit_points.shape(1)) || exit_points.shape(2) != 3 ||
                    !fits(centers.shape(0), centers.shape(1)) || centers.shape(2) != 3 ||
                    !fits(directions.shape(0), directions.shape(1)) || directions.shape(2) != 3)
                    throw nb::value_error("cable_runs: inconsistent array shapes");
                const Geometry g = make_geometry(kind, anchors, attachments, pulleys);
                std::ptrdiff_t bad_pose = -1, bad_cable = -1;
                {
                    nb::gil_scoped_release release;
                    CableRun run;
                    for (std::size_t s = 0; s < k && bad_pose < 0; ++s) {
                        const Eigen::Vector3d p(positions(s, 0), positions(s, 1), positions(s, 2));
                        const Eigen::Matrix3d R =
                            Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(rotations.data() + 9 * s);
                        for (std::size_t i = 0; i < m; ++i) {
                            if (!cable_run(g, static_cast<int>(i), p, R, run)) {
                                bad_pose = static_cast<std::ptrdiff_t>(s);
                                bad_cable = static_cast<std::ptrdiff_t>(i);
                                break;
                            }
                            lengths(s, i) = run.length;
                            wrap_angles(s, i) = run.wrap_angle;
                            swivel_angles(s, i) = run.swivel_angle;
                            for (std::size_t j = 0; j < 3; ++j) {
                                exit_points(s, i, j) = run.exit_point[j];
                                centers(s, i, j) = run.center[j];
                                directions(s, i, j) = run.direction[j];
                            }
                        }
                    }
                }
                if (bad_pose >= 0) return nb::make_tuple(bad_pose, bad_cable);
                return nb::none();
            });

    // Forward kinematics (forward_kinematics.hpp) for k length samples in order, each warm-started
    // from the previous result (the first from p0, R0). Outputs: positions (k, 3), rotations (k, 3, 3),
    // status, iterations (k) int, residual, conditioning (k).
    nb::enum_<ForwardKinematicsStatus>(mod, "ForwardKinematicsStatus", nb::is_arithmetic(),
                                       "Outcome of forward kinematics; values are stable (append-only). >= 0 is success.")
        .value("CONVERGED", ForwardKinematicsStatus::CONVERGED)
        .value("SINGULAR", ForwardKinematicsStatus::SINGULAR)
        .value("NOT_RUN", ForwardKinematicsStatus::NOT_RUN)
        .value("NOT_CONVERGED", ForwardKinematicsStatus::NOT_CONVERGED)
        .value("STATIONARY", ForwardKinematicsStatus::STATIONARY)
        .value("NO_DIRECTION", ForwardKinematicsStatus::NO_DIRECTION)
        .value("INVALID_INPUT", ForwardKinematicsStatus::INVALID_INPUT);
    mod.def("forward_kinematics_message", [](ForwardKinematicsStatus s) { return forward_kinematics_message(s); });
    mod.def("forward_kinematics",
            [](PlatformKind kind, In<nb::ndim<2>> anchors, In<nb::ndim<2>> attachments, In<nb::ndim<2>> pulleys,
               In<nb::ndim<2>> lengths, In<nb::shape<3>> p0, In<nb::shape<3, 3>> R0, double length_tolerance,
               int iteration_limit, double step_tolerance, double rank_tolerance, Out<nb::ndim<2>> positions,
               Out<nb::ndim<3>> rotations, Ints status, Ints iterations, Out<nb::ndim<1>> residual,
               Out<nb::ndim<1>> conditioning) {
                const std::size_t m = anchors.shape(0), k = lengths.shape(0);
                if (m < 1 || m > static_cast<std::size_t>(kMaxCables) || anchors.shape(1) != 3 ||
                    attachments.shape(0) != m || attachments.shape(1) != 3 || lengths.shape(1) != m ||
                    positions.shape(0) != k || positions.shape(1) != 3 || rotations.shape(0) != k ||
                    rotations.shape(1) != 3 || rotations.shape(2) != 3 || status.shape(0) != k ||
                    iterations.shape(0) != k || residual.shape(0) != k || conditioning.shape(0) != k)
                    throw nb::value_error("forward_kinematics: inconsistent array shapes");
                const Geometry g = make_geometry(kind, anchors, attachments, pulleys);
                ForwardKinematicsSettings settings;
                settings.length_tolerance = length_tolerance;
                settings.iteration_limit = iteration_limit;
                settings.step_tolerance = step_tolerance;
                settings.rank_tolerance = rank_tolerance;
                nb::gil_scoped_release release;
                Eigen::Vector3d p(p0(0), p0(1), p0(2));
                Eigen::Matrix3d R = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(R0.data());
                ForwardKinematicsResult out;
                for (std::size_t s = 0; s < k; ++s) {
                    const CableLengths measured =
                        Eigen::Map<const Eigen::VectorXd>(lengths.data() + m * s, static_cast<Eigen::Index>(m));
                    forward_kinematics(g, measured, p, R, out, settings);
                    status(s) = static_cast<int>(out.status);
                    iterations(s) = out.iterations;
                    residual(s) = out.residual;
                    conditioning(s) = out.conditioning;
                    for (std::size_t i = 0; i < 3; ++i) {
                        positions(s, i) = out.position[i];
                        for (std::size_t j = 0; j < 3; ++j) rotations(s, i, j) = out.orientation(i, j);
                    }
                    if (out.position.allFinite() && out.orientation.allFinite()) {  // the next sample starts here
                        p = out.position;
                        R = out.orientation;
                    }
                }
            });

    // Interference (interference.hpp) at one pose: distances (m(m−1)/2) per pair, NaN when not
    // checked; platform (m) 1 where the cable enters the platform. Returns (kind, cable a, cable b,
    // pairs closer than the diameter, clearance).
    nb::enum_<InterferenceKind>(mod, "InterferenceKind", nb::is_arithmetic())
        .value("NONE", InterferenceKind::NONE)
        .value("CABLE_CABLE", InterferenceKind::CABLE_CABLE)
        .value("CABLE_PLATFORM", InterferenceKind::CABLE_PLATFORM)
        .value("NO_DIRECTION", InterferenceKind::NO_DIRECTION);
    const auto interference_query = [](PlatformKind kind, In<nb::ndim<2>> anchors, In<nb::ndim<2>> attachments,
                                       In<nb::ndim<2>> pulleys, double diameter) {
        const std::size_t m = anchors.shape(0);
        if (m < 1 || m > static_cast<std::size_t>(kMaxCables) || anchors.shape(1) != 3 || attachments.shape(0) != m ||
            attachments.shape(1) != 3)
            throw nb::value_error("interference: inconsistent array shapes");
        InterferenceQuery q;
        q.geometry = make_geometry(kind, anchors, attachments, pulleys);
        q.diameter = diameter;
        skip_shared_ends(q);
        return q;
    };
    mod.def("interference",
            [interference_query](PlatformKind kind, In<nb::ndim<2>> anchors, In<nb::ndim<2>> attachments,
                                 In<nb::ndim<2>> pulleys, double diameter, In<nb::ndim<2>> faces, bool flat,
                                 In<nb::shape<4>> plane, double tolerance, In<nb::shape<3>> position,
                                 In<nb::shape<3, 3>> rotation, Out<nb::ndim<1>> distances,
                                 nb::ndarray<unsigned char, nb::numpy, nb::c_contig, nb::device::cpu, nb::ndim<1>> platform) {
                InterferenceQuery q = interference_query(kind, anchors, attachments, pulleys, diameter);
                const PlatformShape shape = make_platform_shape(faces, flat, plane, tolerance);
                q.shape = &shape;
                const int m = q.geometry.n_cables();
                if (distances.shape(0) != static_cast<std::size_t>(m * (m - 1) / 2) ||
                    platform.shape(0) != static_cast<std::size_t>(m))
                    throw nb::value_error("interference: inconsistent array shapes");
                InterferenceReport report;
                interference(q, Eigen::Vector3d(position(0), position(1), position(2)),
                             Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(rotation.data()), report);
                for (int k = 0; k < m * (m - 1) / 2; ++k) distances(k) = report.distances[k];
                for (int i = 0; i < m; ++i) platform(i) = (report.platform_cables >> i) & 1u;
                return nb::make_tuple(report.kind, report.cable_a, report.cable_b, report.cable_pairs, report.clearance);
            });
    // The sweep over k positions (k, 3) × q orientations (q, 3, 3), on `threads` threads.
    mod.def("interference_sweep",
            [interference_query](PlatformKind kind, In<nb::ndim<2>> anchors, In<nb::ndim<2>> attachments,
                                 In<nb::ndim<2>> pulleys, double diameter, In<nb::ndim<2>> faces, bool flat,
                                 In<nb::shape<4>> plane, double tolerance, In<nb::ndim<2>> positions,
                                 In<nb::ndim<3>> rotations, int threads, Ints kinds, Ints orientation, Ints cable_a,
                                 Ints cable_b, Out<nb::ndim<1>> clearance) {
                InterferenceQuery q = interference_query(kind, anchors, attachments, pulleys, diameter);
                const PlatformShape shape = make_platform_shape(faces, flat, plane, tolerance);
                q.shape = &shape;
                const std::size_t k = positions.shape(0);
                if (positions.shape(1) != 3 || rotations.shape(0) < 1 || rotations.shape(1) != 3 ||
                    rotations.shape(2) != 3 || kinds.shape(0) != k || orientation.shape(0) != k ||
                    cable_a.shape(0) != k || cable_b.shape(0) != k || clearance.shape(0) != k)
                    throw nb::value_error("interference_sweep: inconsistent array shapes");
                const InterferenceSweepOutput out{kinds.data(), orientation.data(), cable_a.data(), cable_b.data(),
                                                  clearance.data()};
                nb::gil_scoped_release release;
                interference_sweep(q, static_cast<std::ptrdiff_t>(k), positions.data(),
                                   static_cast<int>(rotations.shape(0)), rotations.data(), threads, out);
            });
    // Segment distances (interference.hpp) for k segment pairs (a, b) and (c, d), each (k, 3); out (k, 3):
    // distance, s, t.
    mod.def("segment_distances", [](In<nb::ndim<2>> a, In<nb::ndim<2>> b, In<nb::ndim<2>> c, In<nb::ndim<2>> d,
                                    Out<nb::ndim<2>> out) {
        const std::size_t k = a.shape(0);
        if (a.shape(1) != 3 || b.shape(0) != k || b.shape(1) != 3 || c.shape(0) != k || c.shape(1) != 3 ||
            d.shape(0) != k || d.shape(1) != 3 || out.shape(0) != k || out.shape(1) != 3)
            throw nb::value_error("segment_distances: inconsistent array shapes");
        const auto row = [](const In<nb::ndim<2>>& x, std::size_t i) { return Eigen::Vector3d(x(i, 0), x(i, 1), x(i, 2)); };
        for (std::size_t i = 0; i < k; ++i) {
            const SegmentDistance r = segment_distance(row(a, i), row(b, i), row(c, i), row(d, i));
            out(i, 0) = r.distance;
            out(i, 1) = r.s;
            out(i, 2) = r.t;
        }
    });

    // Sag limits (sag.hpp) at k poses into out (k, m). Returns None, or (pose, cable) of the first
    // cable with no direction.
    mod.def("sag_min_tensions",
            [](PlatformKind kind, In<nb::ndim<2>> anchors, In<nb::ndim<2>> attachments, In<nb::ndim<2>> pulleys,
               In<nb::ndim<2>> positions, In<nb::ndim<3>> rotations, In<nb::ndim<1>> t_min, In<nb::ndim<1>> density,
               double max_sag, double max_relative_sag, double min_frequency, In<nb::ndim<1>> gravity,
               Out<nb::ndim<2>> out) -> nb::object {
                const std::size_t m = anchors.shape(0), k = positions.shape(0);
                if (m < 1 || m > static_cast<std::size_t>(kMaxCables) || anchors.shape(1) != 3 ||
                    attachments.shape(0) != m || attachments.shape(1) != 3 || positions.shape(1) != 3 ||
                    rotations.shape(0) != k || rotations.shape(1) != 3 || rotations.shape(2) != 3 ||
                    t_min.shape(0) != m || density.shape(0) != m || gravity.shape(0) != 3 || out.shape(0) != k ||
                    out.shape(1) != m)
                    throw nb::value_error("sag_min_tensions: inconsistent array shapes");
                const Geometry g = make_geometry(kind, anchors, attachments, pulleys);
                SagLimits sag;
                sag.linear_density = Vec(density.data(), static_cast<Eigen::Index>(m));
                sag.max_sag = max_sag;
                sag.max_relative_sag = max_relative_sag;
                sag.min_frequency = min_frequency;
                sag.gravity = Eigen::Vector3d(gravity(0), gravity(1), gravity(2));
                const Tensions lower = Vec(t_min.data(), static_cast<Eigen::Index>(m));
                for (std::size_t s = 0; s < k; ++s) {
                    const Eigen::Vector3d p(positions(s, 0), positions(s, 1), positions(s, 2));
                    const Eigen::Matrix3d R =
                        Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(rotations.data() + 9 * s);
                    Tensions limits;
                    const int bad = sag_min_tensions(g, p, R, sag, lower, limits);
                    if (bad >= 0) return nb::make_tuple(s, bad);
                    for (std::size_t j = 0; j < m; ++j) out(s, j) = limits[static_cast<Eigen::Index>(j)];
                }
                return nb::none();
            });

    // basis holds n + m ints: the simplex's basic cables, then 1 for each nonbasic cable on t_max.
    // In: the warm start when warm is set. Out: the simplex's final basis; the tuple entry after the
    // free cables says whether one was written. weights and t_ref: (m,) or empty for the default;
    // preferred: two cables or (-1, -1). plane holds 2n + 4 ints, Ouyang–Shang's warm start
    // (types.hpp, PlaneWarmStart) with plane_reference its reference pivot: the pivot order, the two
    // strips, 1 for each strip's upper side, then the basis vertex's row order (-1 first: none); in
    // when plane_reference > 0, out always (the tuple's
    // last two entries: whether one was written, and its reference pivot).
    mod.def(
        "solve",
        [](In<nb::ndim<2>> A, In<nb::ndim<1>> w, In<nb::ndim<1>> t_min, In<nb::ndim<1>> t_max,
           In<nb::ndim<1>> cost, Method method, Out<nb::ndim<1>> tensions, Ints basis, bool warm,
           In<nb::ndim<1>> weights, In<nb::ndim<1>> t_ref, int preferred0, int preferred1, Ints plane,
           double plane_reference, Out<nb::ndim<1>> certificate, bool certificate_hint, double feasibility,
           double residual, double rank, int iterations) {
            Problem p = make_problem(A, w, t_min, t_max, cost);
            const int n = p.n_dof(), m = p.n_cables();
            const std::size_t ms = static_cast<std::size_t>(m);
            if (tensions.shape(0) != ms || basis.shape(0) != static_cast<std::size_t>(n + m) ||
                plane.shape(0) != static_cast<std::size_t>(2 * n + 4) || certificate.shape(0) != static_cast<std::size_t>(n) ||
                (weights.shape(0) != 0 && weights.shape(0) != ms) || (t_ref.shape(0) != 0 && t_ref.shape(0) != ms))
                throw nb::value_error("solve: inconsistent array shapes");
            if (plane_reference > 0.0) {
                PlaneWarmStart& hint = p.plane_warm_start;
                for (int k = 0; k < n; ++k) hint.pivot_order[k] = plane(k);
                hint.reference_pivot = plane_reference;
                hint.strip[0] = plane(n);
                hint.strip[1] = plane(n + 1);
                hint.upper[0] = plane(n + 2) != 0;
                hint.upper[1] = plane(n + 3) != 0;
                for (int k = 0; k < n; ++k) hint.row_order[k] = plane(n + 4 + k);
            }
            if (certificate_hint) p.certificate_hint = Eigen::Map<const Eigen::VectorXd>(certificate.data(), n);
            if (weights.shape(0)) p.weights = Vec(weights.data(), static_cast<Eigen::Index>(weights.shape(0)));
            if (t_ref.shape(0)) p.t_ref = Vec(t_ref.data(), static_cast<Eigen::Index>(t_ref.shape(0)));
            p.preferred_free_cables[0] = preferred0;
            p.preferred_free_cables[1] = preferred1;
            simplex::Basis b;
            if (warm) {
                b.n = n;
                b.m = m;
                for (int k = 0; k < n; ++k) b.basic[k] = basis(k);
                for (int j = 0; j < m; ++j) b.at_upper[j] = basis(n + j) != 0;
            }
            Result r;
            solve(p, method, r, &b, make_settings(feasibility, residual, rank, iterations));
            for (int j = 0; j < m; ++j) tensions(j) = r.tensions[j];
            const bool has_basis = r.method == Method::SIMPLEX && b.fits(n, m);
            if (has_basis) {
                for (int k = 0; k < n; ++k) basis(k) = b.basic[k];
                for (int j = 0; j < m; ++j) basis(n + j) = b.at_upper[j] ? 1 : 0;
            }
            const PlaneWarmStart& next = r.plane_warm_start;
            const bool has_plane = next.has_pivot_order();
            if (has_plane) {
                for (int k = 0; k < n; ++k) plane(k) = next.pivot_order[k];
                plane(n) = next.strip[0];
                plane(n + 1) = next.strip[1];
                plane(n + 2) = next.upper[0] ? 1 : 0;
                plane(n + 3) = next.upper[1] ? 1 : 0;
                for (int k = 0; k < n; ++k) plane(n + 4 + k) = next.row_order[0] >= 0 ? next.row_order[k] : -1;
            }
            const bool has_certificate = r.certificate.size() == n;
            for (int i = 0; i < n; ++i) certificate(i) = has_certificate ? r.certificate[i] : NAN;
            return nb::make_tuple(r.status, r.method, r.objective, r.residual, r.solve_time,
                                  nb::make_tuple(r.free_cables[0], r.free_cables[1]), has_basis, r.margin,
                                  info_tuple(r.info), has_plane, next.reference_pivot, has_certificate);
        });

    // limit_shortfall (solver.hpp): (shortfall, status of the max-margin solve that decided it).
    mod.def("limit_shortfall",
            [](In<nb::ndim<2>> A, In<nb::ndim<1>> w, In<nb::ndim<1>> t_min, In<nb::ndim<1>> t_max, double feasibility,
               double residual, double rank, int iterations) {
                Problem p = make_problem(A, w, t_min, t_max, t_max);  // any cost of m values ...
                p.cost.setOnes(p.n_cables());                          // ... max-margin ignores it
                Result r;
                const double value = limit_shortfall(p, r, make_settings(feasibility, residual, rank, iterations));
                return nb::make_tuple(value, r.status);
            });

    // The real-time solver object (solver.hpp). Outputs go to the two arrays of outputs() (tensions
    // (m,), wrench_error (n,)), so a call allocates nothing; each solve returns (status, method,
    // objective, residual, free cable 0, free cable 1, margin, seconds), each step the status; None
    // when the arrays are not of the core's form (load_solver_problem), which Python then converts.
    using Row3 = Eigen::Matrix<double, 3, 3, Eigen::RowMajor>;
    nb::class_<BoundSolver>(mod, "Solver")
        .def("__init__",
             [](BoundSolver* self, int n, In<nb::ndim<1>> t_min, In<nb::ndim<1>> t_max, In<nb::ndim<1>> cost, Method method,
                int on_infeasible, In<nb::ndim<1>> wrench_weights, In<nb::ndim<1>> weights, In<nb::ndim<1>> t_ref,
                int preferred0, int preferred1, double feasibility, double residual, double rank, int iterations,
                bool has_geometry, PlatformKind kind, In<nb::ndim<2>> anchors, In<nb::ndim<2>> attachments,
                In<nb::ndim<2>> pulleys, double rotation_tolerance) {
                 const std::size_t m = t_min.shape(0);
                 if (n < 1 || n > kMaxDof || m < 1 || m > static_cast<std::size_t>(kMaxCables) || t_max.shape(0) != m ||
                     cost.shape(0) != m || wrench_weights.shape(0) != static_cast<std::size_t>(n) ||
                     (weights.shape(0) != 0 && weights.shape(0) != m) || (t_ref.shape(0) != 0 && t_ref.shape(0) != m) ||
                     on_infeasible < 0 || on_infeasible > 2)
                     throw nb::value_error("Solver: inconsistent array shapes");
                 SolverOptions o;
                 o.method = method;
                 o.on_infeasible = static_cast<OnInfeasible>(on_infeasible);
                 o.settings = make_settings(feasibility, residual, rank, iterations);
                 o.wrench_weights = Vec(wrench_weights.data(), n);
                 if (!has_geometry) {
                     new (self) BoundSolver(n, static_cast<int>(m), t_min.data(), t_max.data(), cost.data(), o);
                 } else {
                     if (anchors.shape(0) != m || anchors.shape(1) != 3 || attachments.shape(0) != m ||
                         attachments.shape(1) != 3)
                         throw nb::value_error("Solver: inconsistent geometry shapes");
                     const Geometry geo = make_geometry(kind, anchors, attachments, pulleys);
                     if (geo.n_dof() != n)
                         throw nb::value_error("Solver: the geometry's sizes differ from n and the limits'");
                     new (self) BoundSolver(geo, t_min.data(), t_max.data(), cost.data(), o);
                 }
                 Problem& p = self->problem();
                 if (weights.shape(0)) p.weights = Vec(weights.data(), static_cast<Eigen::Index>(m));
                 if (t_ref.shape(0)) p.t_ref = Vec(t_ref.data(), static_cast<Eigen::Index>(m));
                 p.preferred_free_cables[0] = preferred0;
                 p.preferred_free_cables[1] = preferred1;
                 self->rotation_tolerance = rotation_tolerance;
                 for (double& t : self->tensions) t = NAN;
                 for (double& e : self->wrench_error) e = NAN;
             })
        .def("solve",
             [](BoundSolver& self, nb::handle A, nb::handle w) -> nb::object {
                 if (!load_solver_problem(self, A, w)) return nb::none();
                 Result& r = solver_result();
                 const auto start = std::chrono::steady_clock::now();
                 self.solve_loaded(r);
                 r.solve_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
                 return solver_outcome(self, r);
             })
        .def("solve_pose",
             [](BoundSolver& self, nb::handle position, nb::handle rotation, nb::handle w) -> nb::object {
                 Result& r = solver_result();
                 const auto start = std::chrono::steady_clock::now();
                 if (!solve_solver_pose(self, position, rotation, w, r)) return nb::none();
                 r.solve_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
                 return solver_outcome(self, r);
             })
        // step / step_pose: solve / solve_pose returning the status alone (the loop's fast path).
        .def("step",
             [](BoundSolver& self, nb::handle A, nb::handle w) -> nb::object {
                 if (!load_solver_problem(self, A, w)) return nb::none();
                 Result& r = solver_result();
                 self.solve_loaded(r);
                 solver_outcome_arrays(self, r);
                 return nb::cast(r.status);
             })
        .def("step_pose",
             [](BoundSolver& self, nb::handle position, nb::handle rotation, nb::handle w) -> nb::object {
                 Result& r = solver_result();
                 if (!solve_solver_pose(self, position, rotation, w, r)) return nb::none();
                 solver_outcome_arrays(self, r);
                 return nb::cast(r.status);
             })
        .def("info", [](const BoundSolver&) { return info_tuple(solver_result().info); })
        // The last answer's Farkas vector into y (n values); false (y untouched) when it has none.
        .def("certificate",
             [](const BoundSolver&, Out<nb::ndim<1>> y) {
                 const Result& r = solver_result();
                 if (r.certificate.size() == 0 || y.shape(0) != static_cast<std::size_t>(r.certificate.size())) return false;
                 for (Eigen::Index i = 0; i < r.certificate.size(); ++i) y(i) = r.certificate[i];
                 return true;
             })
        // (tensions, wrench_error): numpy views of the outputs, which keep this object alive.
        .def("outputs",
             [](nb::handle self) {
                 BoundSolver& s = nb::cast<BoundSolver&>(self);
                 const Problem& p = std::as_const(s).problem();
                 const std::size_t n = static_cast<std::size_t>(p.n_dof()), m = static_cast<std::size_t>(p.n_cables());
                 return nb::make_tuple(Out<nb::ndim<1>>(s.tensions, {m}, self), Out<nb::ndim<1>>(s.wrench_error, {n}, self));
             })
        .def("reset", [](BoundSolver& self) { self.reset(); });

    // Fills xy (capacity, 2), vertex tensions (capacity, m) and the centroid's tensions (m); returns
    // (status, kind, count, area, centroid x, centroid y, free cable 0, free cable 1).
    mod.def("max_polygon_vertices", [] { return kMaxPolygonVertices; });
    mod.def(
        "feasible_polygon",
        [](In<nb::ndim<2>> A, In<nb::ndim<1>> w, In<nb::ndim<1>> t_min, In<nb::ndim<1>> t_max, In<nb::ndim<1>> cost,
           int preferred0, int preferred1, Out<nb::ndim<2>> xy, Out<nb::ndim<2>> vertex_tensions,
           Out<nb::ndim<1>> centroid_tensions, double feasibility, double residual, double rank, int iterations) {
            const Settings settings = make_settings(feasibility, residual, rank, iterations);
            Problem p = make_problem(A, w, t_min, t_max, cost);
            const std::size_t m = A.shape(1);
            if (xy.shape(0) < static_cast<std::size_t>(kMaxPolygonVertices) || xy.shape(1) != 2 ||
                vertex_tensions.shape(0) < static_cast<std::size_t>(kMaxPolygonVertices) || vertex_tensions.shape(1) != m ||
                centroid_tensions.shape(0) != m)
                throw nb::value_error("feasible_polygon: inconsistent array shapes");
            p.preferred_free_cables[0] = preferred0;
            p.preferred_free_cables[1] = preferred1;
            ouyang_shang::Reduced red;
            const Status reduced = ouyang_shang::reduce(p, red, p.preferred_free_cables, settings);
            FeasiblePolygon poly;
            if (succeeded(reduced)) polygon::build(red, poly);
            Tensions T(static_cast<Eigen::Index>(m));
            bool snapped = true;  // every point reported lies within τ of its limits
            const auto tensions_at = [&](double x, double y) {  // on the limits where rounding left them
                snapped = polygon::point_tensions(p, red, x, y, T) && snapped;
            };
            for (int k = 0; k < poly.count; ++k) {
                tensions_at(poly.x[k], poly.y[k]);
                for (std::size_t j = 0; j < m; ++j) vertex_tensions(k, j) = T[j];
                // The plane point of those tensions (x, y are the free cables' tensions): the clip
                // interpolates along edges as long as the limits (1e12 N: ~1e-4 N off at a vertex near
                // 0), and point_tensions re-solves the vertex from its two limits.
                xy(k, 0) = T[red.free_cables[0]];
                xy(k, 1) = T[red.free_cables[1]];
            }
            if (poly.kind != PolygonKind::EMPTY) snapped = polygon::centroid_tensions(p, red, poly, T) && snapped;
            for (std::size_t j = 0; j < m; ++j) centroid_tensions(j) = poly.kind != PolygonKind::EMPTY ? T[j] : NAN;
            const Status status = !succeeded(reduced) ? reduced
                                  : poly.kind == PolygonKind::EMPTY ? Status::INFEASIBLE
                                  : !snapped                       ? Status::NUMERICAL_ERROR
                                                                    : Status::FEASIBLE;
            return nb::make_tuple(status, poly.kind, poly.count, poly.area, poly.centroid[0], poly.centroid[1],
                                  red.free_cables[0], red.free_cables[1]);
        });

    // k samples in order (trajectory.hpp). weights (m,) or empty; t_ref (k, m), (1, m) or (0, m);
    // t_min, t_max m values for every sample or k·m, a row per sample.
    mod.def(
        "solve_trajectory",
        [](In<nb::ndim<3>> A, In<nb::ndim<2>> w, In<nb::ndim<1>> t_min, In<nb::ndim<1>> t_max, In<nb::ndim<1>> cost,
           In<nb::ndim<1>> weights, In<nb::ndim<2>> t_ref, Method method, double max_rate, int first0, int first1,
           nb::ndarray<int, nb::numpy, nb::c_contig, nb::device::cpu, nb::ndim<1>> status, Out<nb::ndim<2>> tensions,
           nb::ndarray<int, nb::numpy, nb::c_contig, nb::device::cpu, nb::ndim<2>> free_cables,
           Out<nb::ndim<1>> margin,
           nb::ndarray<unsigned char, nb::numpy, nb::c_contig, nb::device::cpu, nb::ndim<1>> rate_exceeded,
           double feasibility, double residual, double rank, int iterations, int on_infeasible,
           In<nb::ndim<1>> wrench_weights, Out<nb::ndim<2>> wrench_error) {
            const std::size_t k = A.shape(0), n = A.shape(1), m = A.shape(2);
            if (n < 1 || n > static_cast<std::size_t>(kMaxDof) || m < 1 || m > static_cast<std::size_t>(kMaxCables) ||
                w.shape(0) != k || w.shape(1) != n || (t_min.shape(0) != m && t_min.shape(0) != k * m) ||
                t_max.shape(0) != t_min.shape(0) || cost.shape(0) != m ||
                (weights.shape(0) != 0 && weights.shape(0) != m) || t_ref.shape(1) != m ||
                (t_ref.shape(0) > 1 && t_ref.shape(0) != k) || status.shape(0) != k || tensions.shape(0) != k ||
                tensions.shape(1) != m || free_cables.shape(0) != k || free_cables.shape(1) != 2 ||
                margin.shape(0) != k || rate_exceeded.shape(0) != k ||
                (wrench_weights.shape(0) != 0 && wrench_weights.shape(0) != n) || wrench_error.shape(0) != k ||
                wrench_error.shape(1) != n || on_infeasible < 0 || on_infeasible > 2)
                throw nb::value_error("solve_trajectory: inconsistent array shapes");
            TrajectoryInput in;
            in.k = static_cast<std::ptrdiff_t>(k);
            in.n = static_cast<int>(n);
            in.m = static_cast<int>(m);
            in.A = A.data();
            in.w = w.data();
            in.t_min = t_min.data();
            in.t_max = t_max.data();
            in.cost = cost.data();
            in.weights = weights.shape(0) ? weights.data() : nullptr;
            in.t_ref = t_ref.shape(0) ? t_ref.data() : nullptr;
            in.t_ref_stride = t_ref.shape(0) > 1 ? in.m : 0;
            in.limits_stride = t_min.shape(0) != m ? in.m : 0;  // k rows of limits, one per sample
            in.method = method;
            in.max_rate = max_rate;
            in.first_free_cables[0] = first0;
            in.first_free_cables[1] = first1;
            in.settings = make_settings(feasibility, residual, rank, iterations);
            in.on_infeasible = static_cast<OnInfeasible>(on_infeasible);
            in.wrench_weights = wrench_weights.shape(0) ? wrench_weights.data() : nullptr;
            const TrajectoryOutput out{status.data(), tensions.data(), free_cables.data(), margin.data(),
                                       rate_exceeded.data(), wrench_error.data()};
            nb::gil_scoped_release release;
            solve_trajectory(in, out);
        });

    // Workspace sweep (workspace.hpp) over k positions; rotations (q, 3, 3), wrenches (q, s, n).
    // margin_out and closure_ratio have k entries when asked for, none otherwise. row: the count of
    // a grid's last axis when the positions are a grid's in C order (WorkspaceQuery::row), else 0.
    mod.def("workspace",
            [](PlatformKind kind, In<nb::ndim<2>> anchors, In<nb::ndim<2>> attachments, In<nb::ndim<1>> t_min,
               In<nb::ndim<1>> t_max, In<nb::ndim<2>> positions, In<nb::ndim<3>> rotations, In<nb::ndim<3>> wrenches,
               Method method, bool margin, bool closure, int threads,
               nb::ndarray<int, nb::numpy, nb::c_contig, nb::device::cpu, nb::ndim<1>> status,
               Out<nb::ndim<1>> margin_out, Out<nb::ndim<1>> closure_ratio, In<nb::ndim<2>> pulleys,
               In<nb::ndim<1>> sag_density, double max_sag, double max_relative_sag, double min_frequency,
               In<nb::ndim<1>> sag_gravity, double feasibility, double residual, double rank, int iterations,
               std::ptrdiff_t row) {
                const std::size_t m = anchors.shape(0), n = static_cast<std::size_t>(dof_of(kind));
                const std::size_t k = positions.shape(0), q = rotations.shape(0);
                if (m < 1 || m > static_cast<std::size_t>(kMaxCables) || anchors.shape(1) != 3 ||
                    attachments.shape(0) != m || attachments.shape(1) != 3 || t_min.shape(0) != m ||
                    t_max.shape(0) != m || positions.shape(1) != 3 || q < 1 || rotations.shape(1) != 3 ||
                    rotations.shape(2) != 3 || wrenches.shape(0) != q || wrenches.shape(2) != n ||
                    status.shape(0) != k || margin_out.shape(0) != (margin ? k : 0) ||
                    closure_ratio.shape(0) != (closure ? k : 0))
                    throw nb::value_error("workspace: inconsistent array shapes");
                WorkspaceQuery query;
                query.geometry = make_geometry(kind, anchors, attachments, pulleys);
                query.t_min = Vec(t_min.data(), static_cast<Eigen::Index>(m));
                query.t_max = Vec(t_max.data(), static_cast<Eigen::Index>(m));
                query.n_orientations = static_cast<int>(rotations.shape(0));
                query.rotations = rotations.data();
                query.n_wrenches = static_cast<int>(wrenches.shape(1));
                query.wrenches = wrenches.data();
                query.method = method;
                query.margin = margin;
                query.closure = closure;
                query.settings = make_settings(feasibility, residual, rank, iterations);
                query.row = row;  // a grid's last axis: the previous row's Farkas vectors as hints
                SagLimits sag;  // sag_density (m,) asks for sag limits, (0,) does not
                if (sag_density.shape(0) != 0) {
                    if (sag_density.shape(0) != m || sag_gravity.shape(0) != 3)
                        throw nb::value_error("workspace: inconsistent sag array shapes");
                    sag.linear_density = Vec(sag_density.data(), static_cast<Eigen::Index>(m));
                    sag.max_sag = max_sag;
                    sag.max_relative_sag = max_relative_sag;
                    sag.min_frequency = min_frequency;
                    sag.gravity = Eigen::Vector3d(sag_gravity(0), sag_gravity(1), sag_gravity(2));
                    query.sag = &sag;
                }
                const WorkspaceOutput out{status.data(), margin ? margin_out.data() : nullptr,
                                          closure ? closure_ratio.data() : nullptr};
                nb::gil_scoped_release release;
                workspace(query, static_cast<std::ptrdiff_t>(k), positions.data(), threads, out);
            });

    mod.def(
        "solve_batch",
        [](In<nb::ndim<3>> A, In<nb::ndim<2>> w, In<nb::ndim<1>> t_min, In<nb::ndim<1>> t_max,
           In<nb::ndim<1>> cost, Method method, int threads,
           nb::ndarray<int, nb::numpy, nb::c_contig, nb::device::cpu, nb::ndim<1>> status, Out<nb::ndim<2>> tensions,
           Out<nb::ndim<1>> objective, Out<nb::ndim<1>> residual, double feasibility, double residual_tolerance,
           double rank, int iterations, bool warm_start) {
            const std::ptrdiff_t k = static_cast<std::ptrdiff_t>(A.shape(0));
            const int n = static_cast<int>(A.shape(1)), m = static_cast<int>(A.shape(2));
            if (n < 1 || n > kMaxDof || m < 1 || m > kMaxCables || w.shape(1) != static_cast<std::size_t>(n) ||
                (w.shape(0) != 1 && w.shape(0) != A.shape(0)) || t_min.shape(0) != static_cast<std::size_t>(m) ||
                t_max.shape(0) != static_cast<std::size_t>(m) || cost.shape(0) != static_cast<std::size_t>(m) ||
                status.shape(0) != A.shape(0) || tensions.shape(0) != A.shape(0) ||
                tensions.shape(1) != static_cast<std::size_t>(m) || objective.shape(0) != A.shape(0) ||
                residual.shape(0) != A.shape(0))
                throw nb::value_error("solve_batch: inconsistent array shapes");
            const std::ptrdiff_t w_stride = w.shape(0) == 1 ? 0 : n;
            const BatchOutput out{status.data(), tensions.data(), objective.data(), residual.data()};
            nb::gil_scoped_release release;
            solve_batch(k, n, m, A.data(), w.data(), w_stride, t_min.data(), t_max.data(), cost.data(), method,
                        threads, out, make_settings(feasibility, residual_tolerance, rank, iterations), warm_start);
        });
}
