"""``taut.Solver``: RELAXED answers against an independent HiGHS LP of the same lexicographic problem,
feasible poses against ``taut.solve``, and the loop (``step``) against ``solve``.

The reference (scipy's linprog, HiGHS), on variables T (m), e⁺, e⁻ (n each) with
A·T − e⁺ + e⁻ = w, t_min ≤ T ≤ t_max, e± ≥ 0:

* stage 1: f₁ = min Σ s_i (e⁺_i + e⁻_i);
* stage 2: f₂ = min cᵀT with the extra row Σ s_i (e⁺_i + e⁻_i) ≤ f₁ + δ, δ = 1e-11·size (the size
  of the terms of A·T − w; an exact equality can be infeasible to HiGHS by rounding), taken back to
  δ = 0 along the row's multiplier λ: f₂ = f₂(δ) − λ·δ (exact while δ lies before the first
  breakpoint of the piecewise-linear f₂(δ)).

taut must give RELAXED exactly when ``taut.solve`` says INFEASIBLE, tensions within their limits
exactly, ``wrench_error`` equal to A·T − w (recomputed here), Σ s_i |wrench_error_i| equal to f₁
and cᵀT equal to f₂ (both to ``LP_TOL`` relative to the size of the terms), on random robots and
random problems of every family, and on the shipped models at positions beyond their workspace.
"""

from __future__ import annotations

import numpy as np
import pytest
from scipy.optimize import linprog

import random_problems as RP
import taut
from problems import HIGHS_OPTIONS

LP_TOL = 1e-8  # relative to the size of the terms (below)
RESIDUAL_TOL = 1e-9
STAGE2_SLACK = 1e-11  # × the size of the terms: stage 1's optimum kept up to rounding in stage 2
HIGHS_SECONDS = 10.0  # a time limit for each HiGHS try


def size_of(A, w, t_min, t_max) -> float:
    """1 + ‖w‖∞ + ‖A‖∞·max|limit|: the size of every term of A·T − w over the box."""
    return 1.0 + np.max(np.abs(w)) + np.max(np.abs(A).sum(axis=1)) * max(np.max(np.abs(t_min)), np.max(np.abs(t_max)))


def answer_sizes(A, w, cost, T, tol=LP_TOL):
    """The sizes the errors of an answer T are measured against: that of the terms of A·T − w at T
    (1 + ‖w‖∞ + ‖|A|·|T|‖∞), not at the largest limit (1e12 N would excuse any error), and that of
    the cost, cᵀ|T| plus what rounding of those equations can move T by, ‖A⁺‖·ε·size (a pushed-out
    wrench of 1e11 N leaves T uncertain by 1e-4 N), over tol so that tol·cost_size holds both."""
    size = 1.0 + np.max(np.abs(w)) + np.max(np.abs(A) @ np.abs(T))
    rounding = 1e3 * np.linalg.cond(A) * np.finfo(float).eps * float(np.abs(cost).sum()) * size / np.linalg.norm(A, 2)
    return size, 1.0 + float(np.abs(cost) @ np.abs(T)) + rounding / tol


def highs(*args, **kwargs):
    """linprog with HiGHS at the tight options of problems.py, retried with HiGHS's defaults, then its
    interior point, when it ends without a verdict (status 4: HiGHS's own numerical trouble). Each
    try has a time limit: on one near-singular problem (cond(A) ≈ 1e8) HiGHS's defaults ran for
    half an hour."""
    result = linprog(*args, method="highs", options={**HIGHS_OPTIONS, "time_limit": HIGHS_SECONDS}, **kwargs)
    for method in ("highs", "highs-ipm"):
        if result.status != 4:
            break
        result = linprog(*args, method=method, options={"time_limit": HIGHS_SECONDS}, **kwargs)
    assert result.status == 0, result.message
    return result


def highs_lexicographic(A, w, t_min, t_max, cost, s):
    """(f₁, f₂) of the module docstring, by HiGHS."""
    n, m = A.shape
    E = np.hstack([A, -np.eye(n), np.eye(n)])
    bounds = [(lo, hi) for lo, hi in zip(np.broadcast_to(t_min, (m,)), np.broadcast_to(t_max, (m,)))] + [(0, None)] * (2 * n)
    c1 = np.concatenate([np.zeros(m), s, s])
    first = highs(c1, A_eq=E, b_eq=w, bounds=bounds)
    # Stage 2 keeps stage 1's optimum up to its rounding: an equality row at exactly f₁ can be
    # infeasible for HiGHS by 1e-16 relative, so the row is Σ s(e⁺ + e⁻) ≤ f₁ + SLACK·size.
    # The size of the terms over the box, with the limits capped at ten times stage 1's largest
    # tension: a limit of 1e12 N, which the answer does not come near, would make the slack large
    # enough to trade error for cost.
    c2 = np.concatenate([cost, np.zeros(2 * n)])
    cap = 10.0 * max(1.0, float(np.max(np.abs(first.x[:m]))))
    slack = STAGE2_SLACK * size_of(A, w, np.minimum(t_min, cap), np.minimum(t_max, cap))
    second = highs(c2, A_ub=c1[np.newaxis], b_ub=[first.fun + slack], A_eq=E, b_eq=w, bounds=bounds)
    # f₂ at f₁ itself: along the slack, f₂ is linear with slope the row's multiplier (≤ 0) while the
    # slack stays below the first breakpoint, which so small a slack does.
    return float(first.fun), float(second.fun) - float(second.ineqlin.marginals[0]) * slack


def check_relaxed(label, A, w, t_min, t_max, cost, s, result, failures):
    """The checks of the module docstring for one RELAXED result; failures get a line each."""
    T = result.tensions
    if result.status != taut.Status.RELAXED:
        failures.append(f"{label}: status {result.status.name}, expected RELAXED")
        return
    if not (np.all(T >= t_min) and np.all(T <= t_max)):
        failures.append(f"{label}: tensions outside their limits: {T}")
    error = A @ T - w
    bound = RESIDUAL_TOL * (1.0 + np.max(np.abs(w)) + np.max(np.abs(A) @ np.abs(T)))
    if not np.max(np.abs(error - result.wrench_error)) <= bound:
        failures.append(f"{label}: wrench_error {result.wrench_error} differs from A·T − w {error}")
    f1, f2 = highs_lexicographic(A, w, t_min, t_max, cost, s)
    size, cost_size = answer_sizes(A, w, cost, T)
    got1 = float(np.sum(s * np.abs(result.wrench_error)))
    if not abs(got1 - f1) <= LP_TOL * size:
        failures.append(f"{label}: weighted l1 error {got1!r}, HiGHS {f1!r} (difference {got1 - f1:.3g}, size {size:.3g})")
    got2 = float(cost @ T)
    if not abs(got2 - f2) <= LP_TOL * cost_size:
        failures.append(f"{label}: cost {got2!r}, HiGHS {f2!r} (difference {got2 - f2:.3g}, size {cost_size:.3g})")


def decoupled(rng, A, t_min, t_max):
    """Row 0 on cables 0 and 1 only, pushed out of reach; the other rows on the other cables,
    balanced inside the limits. Stage 1 then leaves those cables a whole feasible set and stage 2
    decides among it (a generic problem's stage-1 optimum is a single point)."""
    A = A.copy()
    A[0, 2:] = 0.0
    A[1:, :2] = 0.0
    w = A @ (t_min + (t_max - t_min) * rng.uniform(0.0, 1.0 / 3.0, A.shape[1]))
    w[0] = rng.choice([-1.0, 1.0]) * 2.0 * np.abs(A[0, :2]).sum() * np.max(t_max)
    return A, w


SIZES = [(2, 4), (2, 5), (3, 5), (3, 6), (3, 8), (6, 7), (6, 8), (6, 9), (6, 10), (6, 12), (6, 16)]
METHODS = ["auto", "simplex", "min-norm", "max-margin"]


def test_relaxed_equals_highs_on_random_problems(rng, count_scale, report):
    """Random robots (the ``geometry`` family) and dense, degenerate and near-boundary problems."""
    count = int(round(24 * count_scale))
    failures, relaxed, feasible = [], 0, 0
    for n, m in SIZES:
        for kind in ("geometry", "infeasible", "random-w", "near-outside", "vertex", "dense", "decoupled"):
            for i in range(count):
                p = RP.random_problem(rng, n, m, "dense" if kind == "decoupled" else kind)
                A, w, lo, hi, c = p["A"], p["w"], p["t_min"], p["t_max"], p["cost"]
                if kind == "decoupled":
                    A, w = decoupled(rng, A, lo, hi)
                elif kind in ("geometry", "vertex", "dense"):  # push w beyond what the box reaches
                    direction = rng.normal(size=n)
                    w = w + direction / np.linalg.norm(direction) * rng.uniform(0.05, 2.0) * np.abs(A).sum() * np.max(hi)
                method = METHODS[i % len(METHODS)] if m - n != 2 or i % 2 else "ouyang-shang"
                s = rng.uniform(0.1, 5.0, n) if i % 3 else np.ones(n)
                solver = taut.Solver((n, m), lo, hi, c, method, on_infeasible="relax", wrench_weights=s)
                normal = taut.solve(A, w, lo, hi, c, method)
                result = solver.solve(A, w)
                label = f"{kind} n={n} m={m} #{i} {method}"
                if normal.status == taut.Status.INFEASIBLE:
                    relaxed += 1
                    check_relaxed(label, A, w, lo, hi, c, s, result, failures)
                else:
                    feasible += 1
                    if result.status != normal.status or not np.array_equal(result.tensions, normal.tensions, equal_nan=True):
                        failures.append(f"{label}: Solver {result.status.name} {result.tensions}, solve {normal.status.name} {normal.tensions}")
    report("Solver RELAXED vs HiGHS: random problems", [f"{relaxed} relaxed (checked against HiGHS), {feasible} others (equal to taut.solve)"])
    assert not failures, f"{len(failures)} of {relaxed} relaxed / {feasible} other:\n" + "\n".join(failures[:10])
    assert relaxed >= 0.6 * len(SIZES) * 7 * count


def test_feasible_problems_get_the_normal_answer(rng, count_scale, report):
    """Relax changes nothing where the pose is feasible: a fresh relaxing Solver gives the status
    and tensions of taut.solve, bit for bit, on feasible problems of several families and methods."""
    count = int(round(20 * count_scale))
    mismatches, compared = [], 0
    for n, m in SIZES:
        for kind in ("geometry", "dense", "vertex", "tight", "near-inside"):
            for i in range(count):
                p = RP.random_problem(rng, n, m, kind)
                method = METHODS[i % len(METHODS)]
                solver = taut.Solver((n, m), p["t_min"], p["t_max"], p["cost"], method, on_infeasible="relax")
                normal = taut.solve(p["A"], p["w"], p["t_min"], p["t_max"], p["cost"], method)
                got = solver.solve(p["A"], p["w"])
                compared += 1
                if got.status != normal.status or not np.array_equal(got.tensions, normal.tensions, equal_nan=True):
                    mismatches.append(f"{kind} n={n} m={m} #{i} {method}: {got.status.name} vs {normal.status.name}")
    report("Solver on feasible problems", [f"{compared} problems, relaxing Solver equal to taut.solve"])
    assert not mismatches, "\n".join(mismatches[:10])


@pytest.mark.parametrize("name", taut.shipped_models())
def test_relaxed_equals_highs_beyond_the_workspace_of_shipped_models(name, rng, count_scale, report):
    """The shipped robots at positions out to twice their frame (most beyond the wrench-feasible
    workspace), with their weight (or a random wrench where the file gives no mass), through the
    Solver's pose overload."""
    robot = taut.Robot.load(taut.model_path(name))
    n, m, dim = robot.n_dof, robot.n_cables, robot.dim
    low, high = robot.anchors[:, :dim].min(axis=0), robot.anchors[:, :dim].max(axis=0)
    centre, half = (low + high) / 2, (high - low) / 2
    relax = taut.Solver(robot, on_infeasible="relax")
    count = int(round(200 * count_scale))
    failures, relaxed = [], 0
    c = np.ones(m)
    carried = None  # what the Solver carries to the next pose: the previous answer, when it balanced
    for i in range(count):
        position = centre + half * rng.uniform(-2.0, 2.0, dim)
        if robot.kind == "spatial":
            orientation = taut.rotation_zyx(*rng.uniform(-0.3, 0.3, 3))
        elif robot.kind == "planar":
            orientation = float(rng.uniform(-0.5, 0.5))
        else:
            orientation = None
        if robot.mass is not None and i % 2 == 0:
            w = robot.wrench(orientation=orientation)
        else:
            w = rng.normal(size=n) * 0.3 * float(np.max(robot.t_max))
        try:
            A = robot.structure_matrix(position, orientation)
        except ValueError:  # a zero-length cable: not a pose
            continue
        normal = taut.solve(A, w, robot.t_min, robot.t_max)
        result = relax.solve(position, orientation, w)
        label = f"{name} #{i} at {np.round(position, 3)}"
        if normal.status == taut.Status.INFEASIBLE:
            relaxed += 1
            check_relaxed(label, A, w, robot.t_min, robot.t_max, c, np.ones(n), result, failures)
        else:
            # The Solver keeps the previous success's free cables and warm start (r = 2): the same for
            # the reference.
            if carried is not None:
                prefer = carried.free_cables if carried.free_cables[0] >= 0 else None
                normal = taut.solve(A, w, robot.t_min, robot.t_max, warm_start=carried, prefer_free_cables=prefer)
            if result.status != normal.status or not np.array_equal(result.tensions, normal.tensions, equal_nan=True):
                failures.append(f"{label}: Solver {result.status.name} {result.tensions}, solve {normal.status.name} {normal.tensions}")
        carried = normal if normal.status in (taut.Status.OPTIMAL, taut.Status.FEASIBLE) else None
    report(f"Solver RELAXED vs HiGHS: {name}", [f"{relaxed} of {count} poses relaxed (checked against HiGHS)"])
    assert not failures, f"{len(failures)} failures of {relaxed} relaxed:\n" + "\n".join(failures[:10])
    assert relaxed >= count // 3, f"only {relaxed} of {count} poses were infeasible"


def test_feasible_trajectory_through_solver_equals_solve_bit_for_bit():
    """The paper robot along its Fig. 9 line: step() and solve() of a warm-started Solver give the
    tensions of taut.solve handed the same warm starts (the previous result's basis and free
    cables), bit for bit, for every method that keeps state."""
    robot = taut.Robot.load(taut.model_path("ouyang-shang-2016"))
    R = taut.rotation_zyx(*np.radians([2.0, 3.0, 1.0]))
    w = np.array([5.5, 5.0, 5.5, 0.4, 0.5, 0.4])
    for method in ("auto", "ouyang-shang", "simplex", "min-norm", "max-margin", "feasible-center"):
        stepper = taut.Solver(robot, method=method)
        solver = taut.Solver((6, 8), robot.t_min, robot.t_max, method=method)
        previous = None
        for x in np.arange(0.40, 0.65, 0.002):
            position = np.array([x, x, x])
            A = robot.structure_matrix(position, R)
            prefer = previous.free_cables if previous is not None and previous.free_cables[0] >= 0 else None
            expected = taut.solve(A, w, robot.t_min, robot.t_max, method=method, warm_start=previous,
                                  prefer_free_cables=prefer)
            status = stepper.step(position, R, w)
            got = solver.solve(A, w)
            assert status == expected.status == got.status, (method, x)
            assert np.array_equal(stepper.tensions, expected.tensions, equal_nan=True), (method, x)
            assert np.array_equal(got.tensions, expected.tensions, equal_nan=True), (method, x)
            previous = expected if expected.ok else None



def test_arrays_the_core_refuses_are_converted_to_the_same_answer():
    """step and solve hand C-contiguous float64 arrays straight to the core; any other form of the
    same numbers (Fortran order, a transposed view, float32, integers, lists) is converted first and
    gives the same status and bits, and what cannot be numbers is refused by name."""
    robot = taut.Robot.load(taut.model_path("ouyang-shang-2016"))
    position, w = np.array([0.5, 0.5, 0.5]), np.array([5.0, 5.0, 5.0, 0.0, 0.0, 0.0])
    R = taut.rotation_zyx(*np.radians([2.0, 3.0, 1.0]))
    A = robot.structure_matrix(position, R)
    sizes = taut.Solver((6, 8), robot.t_min, robot.t_max)
    poses = taut.Solver(robot)
    A = A.astype(np.float32).astype(np.float64)  # the same numbers as a float32 copy
    expected = taut.solve(A, w, robot.t_min, robot.t_max)
    assert expected.status == taut.Status.OPTIMAL
    for A_form, w_form in ((A, w), (np.asfortranarray(A), w), (A, w.tolist()), (A.astype(np.float32), w),
                           (A.tolist(), np.array([5, 5, 5, 0, 0, 0])), (np.repeat(A, 2, axis=0)[::2], w[::-1][::-1])):
        sizes.reset()
        assert sizes.step(A_form, w_form) == taut.Status.OPTIMAL
        assert np.array_equal(sizes.tensions, expected.tensions)
        sizes.reset()
        assert np.array_equal(sizes.solve(A_form, w_form).tensions, expected.tensions)
    expected = poses.solve(position, R, w)
    for p_form, R_form in ((position.tolist(), R), (position, np.asfortranarray(R)), (position, R.T.copy().T),
                           (np.array([0.5, 0.5, 0.5], dtype=np.float32), R)):
        poses.reset()
        assert poses.step(p_form, R_form, w) == expected.status
        assert np.array_equal(poses.tensions, expected.tensions)
    poses.reset()
    identity = poses.solve(position, np.eye(3), w)
    for orientation in (None, np.eye(3), np.asfortranarray(np.eye(3))):
        poses.reset()
        assert poses.step(position, orientation, w) == identity.status
        assert np.array_equal(poses.tensions, identity.tensions)
    with pytest.raises(TypeError, match="A must hold real numbers"):
        sizes.step(A > 0, w)
    with pytest.raises(TypeError, match="w must be an array of real numbers"):
        sizes.step(A, "w")
    with pytest.raises(ValueError, match=r"w must have shape \(6,\)"):
        sizes.step(A, w[:5])
    with pytest.raises(TypeError, match="made from sizes"):
        sizes.step(A)
    with pytest.raises(TypeError, match="made from a robot"):
        poses.step(position, w)
    planar = taut.Solver(taut.Robot.load(taut.model_path("planar-5")))
    with pytest.raises(ValueError, match="position must have shape \\(2,\\)"):
        planar.step(position, None, np.zeros(3))  # a spatial position is refused, not solved


def test_outputs_are_views_that_every_call_overwrites():
    """solver.tensions and solver.wrench_error are the core's storage, overwritten in place by
    each call, kept alive by the arrays themselves, and not to be replaced."""
    A = np.sqrt(0.5) * np.array([[-1.0, 1, 1, -1], [-1, -1, 1, 1]])
    solver = taut.Solver((2, 4), 1.0, 100.0, on_infeasible="hold")
    tensions, error = solver.tensions, solver.wrench_error
    assert np.isnan(tensions).all() and np.isnan(error).all()
    assert solver.step(A, [1.0, 2.0]) == taut.Status.OPTIMAL
    first = tensions.copy()
    np.testing.assert_allclose(A @ first, [1.0, 2.0], atol=1e-12)
    assert np.isnan(error).all()
    assert solver.step(A, [0.0, 1000.0]) == taut.Status.HELD
    assert np.array_equal(tensions, first)
    np.testing.assert_allclose(error, A @ first - [0.0, 1000.0], atol=1e-9)
    with pytest.raises(AttributeError):
        solver.tensions = np.zeros(4)
    del solver
    import gc
    gc.collect()
    assert np.array_equal(tensions, first)  # the views keep the core alive

def test_hold_and_fail():
    A = np.sqrt(0.5) * np.array([[-1.0, 1, 1, -1], [-1, -1, 1, 1]])
    good, bad = np.array([1.0, 2.0]), np.array([0.0, 1000.0])
    fail = taut.Solver((2, 4), 1.0, 100.0)
    assert fail.solve(A, bad).status == taut.Status.INFEASIBLE
    hold = taut.Solver((2, 4), 1.0, 100.0, on_infeasible="hold")
    assert hold.solve(A, bad).status == taut.Status.INFEASIBLE  # nothing valid to hold yet
    valid = hold.solve(A, good)
    held = hold.solve(A, bad)
    assert held.status == taut.Status.HELD and held.ok
    assert np.array_equal(held.tensions, valid.tensions)
    np.testing.assert_allclose(held.wrench_error, A @ valid.tensions - bad, rtol=0, atol=1e-9)
    assert valid.wrench_error is None


def test_bad_arguments_name_themselves():
    with pytest.raises(ValueError, match="on_infeasible"):
        taut.Solver((2, 4), 1.0, 100.0, on_infeasible="relaxed")
    with pytest.raises(ValueError, match=r"wrench_weights\[1\]"):
        taut.Solver((2, 4), 1.0, 100.0, on_infeasible="relax", wrench_weights=[1.0, 0.0])
    for mode in ("fail", "hold"):  # weights of a shortfall that only "relax" allows: they would do nothing
        with pytest.raises(ValueError, match=f"wrench_weights apply to on_infeasible='relax', got on_infeasible='{mode}'"):
            taut.Solver((2, 4), 1.0, 100.0, on_infeasible=mode, wrench_weights=[1.0, 2.0])
    with pytest.raises(ValueError, match="t_min and t_max"):
        taut.Solver((2, 4))
    solver = taut.Solver((2, 4), 1.0, 100.0)
    with pytest.raises(ValueError, match="A must have shape"):
        solver.solve(np.zeros((2, 3)), [0.0, 0.0])
    with pytest.raises(ValueError, match=r"w\[1\]"):
        solver.solve(np.eye(2, 4), [0.0, np.nan])
    with pytest.raises(TypeError, match="solve\\(A, w\\)"):
        solver.solve([0.5, 0.5, 0.5], None, [0.0, 0.0])


def test_bad_poses_name_themselves():
    """The pose path leaves the scans to the core; its INVALID_INPUT is then explained in Python."""
    robot = taut.Robot.load(taut.model_path("ouyang-shang-2016"))
    solver = taut.Solver(robot)
    w = np.array([5.0, 5.5, 5.0, 0.5, 0.4, 0.5])
    good = np.array([0.5, 0.5, 0.5])
    assert solver.step(good, np.eye(3), w) == taut.Status.OPTIMAL
    for call in (solver.step, solver.solve):
        with pytest.raises(ValueError, match="orientation"):
            call(good, 2.0 * np.eye(3), w)
        with pytest.raises(ValueError, match="position"):
            call(np.array([0.5, np.nan, 0.5]), np.eye(3), w)
        with pytest.raises(ValueError, match="wrench"):
            call(good, np.eye(3), np.array([0.0, 0.0, np.inf, 0.0, 0.0, 0.0]))
        with pytest.raises(ValueError, match="position must have shape"):
            call([0.5, 0.5], None, w)
    # After the errors the solver still answers as before.
    assert solver.step(good, None, w) == taut.Status.OPTIMAL


def test_relaxed_equals_highs_on_the_trust_families(base_seed, count_scale, report):
    """The pushed-out problems of the trust families (families.py: wide and huge limits, degenerate
    and near-singular matrices, tiny feasible sets), every method that takes the size in turn. Here
    the errors are measured against the size of the terms at the answers (1 + ‖w‖∞ + ‖|A|·|T|‖∞),
    not at the largest limit: a limit of 1e12 N would otherwise excuse any error. On the near-singular
    family stage 1 is compared to cond(A)·ε and stage 2 not at all (see below)."""
    import families as F

    failures, unsure, relaxed, other, stage_one_only = [], [], 0, 0, 0
    for family in F.FAMILIES:
        if not family.endswith("-infeasible"):
            continue
        for i, p in enumerate(F.generate(family, base_seed, max(1, int(round(48 * count_scale))))):
            A, w, lo, hi, c = p.args()
            n, m = A.shape
            methods = [x for x in F.methods_for(n, m) if x not in ("closed-form", "improved-closed-form")]
            method = methods[i % len(methods)]
            s = np.ones(n) if i % 2 else np.random.default_rng([base_seed, i]).uniform(0.1, 5.0, n)
            normal = taut.solve(A, w, lo, hi, c, method)
            result = taut.Solver((n, m), lo, hi, c, method, on_infeasible="relax", wrench_weights=s).solve(A, w)
            label = f"{family}[{i}] {p.label} {method}"
            if normal.status != taut.Status.INFEASIBLE:
                other += 1
                if result.status != normal.status:
                    failures.append(f"{label}: Solver {result.status.name}, solve {normal.status.name}")
                continue
            relaxed += 1
            if result.status != taut.Status.RELAXED:
                failures.append(f"{label}: status {result.status.name}, expected RELAXED")
                continue
            T = result.tensions
            if not (np.all(T >= lo) and np.all(T <= hi)):
                failures.append(f"{label}: tensions outside their limits: {T}")
            try:
                f1, f2 = highs_lexicographic(A, w, lo, hi, c, s)
            except AssertionError as e:  # HiGHS ended without an optimum, every way it was asked
                unsure.append(f"{label}: {str(e).splitlines()[0]}")
                continue
            # At cond(A) ≈ 1e8 (near-singular) neither LP is determined better than cond·ε, relative.
            ill = family in F.ILL_CONDITIONED_FAMILIES
            tol = max(LP_TOL, 100.0 * np.linalg.cond(A) * np.finfo(float).eps) if ill else LP_TOL
            size, cost_size = answer_sizes(A, w, c, T, tol)
            got1 = float(np.sum(s * np.abs(A @ T - w)))
            if not abs(got1 - f1) <= tol * size:
                failures.append(f"{label}: weighted l1 error {got1!r}, HiGHS {f1!r} (difference {got1 - f1:.3g}, size {size:.3g})")
            got2 = float(c @ T)
            if ill:
                # At cond(A) ≈ 1e8 a relative 1e-9 of wrench error above f₁ buys ~50 of cost
                # (HiGHS, near-singular-infeasible[29] at --seed 9: a slope of cond(A)): stage 2's
                # optimum is not determined by double-precision data, and HiGHS's f₂ (taken at a
                # slack) says nothing of it. These answers are held to stage 1 only.
                stage_one_only += 1
            elif not abs(got2 - f2) <= tol * cost_size:
                failures.append(f"{label}: cost {got2!r}, HiGHS {f2!r} (difference {got2 - f2:.3g}, size {cost_size:.3g})")
    report("Solver RELAXED vs HiGHS: the trust families",
           [f"{relaxed} relaxed (checked against HiGHS; {stage_one_only} near-singular ones in stage 1 only; "
            f"{len(unsure)} HiGHS could not solve), {other} others"] + unsure)
    assert not failures, f"{len(failures)} of {relaxed} relaxed / {other} other:\n" + "\n".join(failures[:10])
    assert all(u.startswith("near-singular") for u in unsure), unsure  # HiGHS solves the others
    assert relaxed - len(unsure) >= 0.8 * 6 * 48 * count_scale
