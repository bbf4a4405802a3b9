"""``solve_trajectory(..., on_infeasible="relax")`` on trajectories that leave the workspace and come
back (CASPR-style point-to-point moves out of reach), on every shipped model.

Continuity, measured by refinement rather than asserted from one sampling: each step of a 400-sample
trajectory is bisected 20 times (the half with the larger tension change kept), each point solved
afresh. A step where T is continuous shrinks with the bisection (to ≤ 1e-3 of itself; a Lipschitz T
gives 1e-6); a step that does not shrink is a jump. Then:

* no jump where a sample goes in or out of the infeasible stretch (the bracket's two ends are both
  balanced or both RELAXED; include/taut/trajectory.hpp says why);
* every jump inside the stretch is the lexicographic problem's, by HiGHS: at one end at least of
  the final bracket (1e-6 of a sample apart) the lexicographic optimal set lies at ℓ₁ distance at
  least half the jump from the other end's tensions. Counted by kind (trajectory.hpp): forced both
  ways (each side's optimum unique and far from the other's) by a tie of stage 1 (its optimal set
  is that far too: no rule among its minimisers avoids the jump) or by stage 2's cost among stage
  1's minimisers; or at a tie of the whole lexicographic problem (one end's optimal set holds both
  ends' tensions: a rule choosing among optima, which taut does not have, could move the jump).

RELAXED samples of the warm-started trajectory equal the HiGHS lexicographic LP
(``test_solver_relax.check_relaxed``), with per-DOF wrench weights on every other model.
"""

from __future__ import annotations

from types import SimpleNamespace

import numpy as np
import pytest

import taut
from problems import HIGHS_OPTIONS
from test_solver_relax import check_relaxed, highs, highs_lexicographic, size_of

SAMPLES = 400
HALVINGS = 20
SHRUNK = 1e-3       # a continuous step ends the bisection at most this fraction of itself
FORCED = 0.5        # a jump is forced when each side's stage-1 set is this fraction of it away
BALANCED = (taut.Status.OPTIMAL, taut.Status.FEASIBLE)


def out_and_back(robot, u):
    """Positions and orientations at path parameters u ∈ [0, 1]: from home (or the frame's centre)
    out to 1.4 half-frames along a fixed slanted direction at u = ½ and back, with a smooth tilt."""
    dim = robot.dim
    low, high = robot.anchors[:, :dim].min(axis=0), robot.anchors[:, :dim].max(axis=0)
    home = robot.home_position if robot.home_position is not None else (low + high) / 2
    reach = np.sin(np.pi * np.asarray(u, dtype=float))
    positions = home + reach[:, None] * 1.4 * (high - low) / 2 * np.array([1.0, 0.55, 0.3][:dim])
    if robot.kind == "spatial":
        orientations = np.array([taut.rotation_zyx(a, 0.5 * a, -0.3 * a) for a in 0.15 * reach])
    elif robot.kind == "planar":
        orientations = 0.2 * reach
    else:
        orientations = None
    return positions, orientations


def wrench_of(robot):
    """The robot's weight, or for a file without a mass a fixed wrench of 0.3·t_max per DOF."""
    if robot.mass is not None:
        return robot.wrench(orientation=robot.home_orientation)
    return np.random.default_rng(7).normal(size=robot.n_dof) * 0.3 * float(np.max(robot.t_max))


def wrench_weights_of(robot, index):
    """All ones on even models; forces before moments (spatial, planar) on odd ones."""
    s = np.ones(robot.n_dof)
    if index % 2 and robot.kind in ("spatial", "planar"):
        s[robot.dim:] = 0.2
    return s


def distance_to_optimal_set(A, w, t_min, t_max, s, target, stages):
    """min ‖T − target‖₁ over the optimal set of stage 1 (stages = 1: every T in the box with
    Σ s|A·T − w| = f₁) or of the whole lexicographic problem (stages = 2: and cᵀT = f₂, c = 1), by
    HiGHS, each optimum kept up to 1e-9 of the size of its terms (a larger set: a smaller distance)."""
    n, m = A.shape
    E = np.hstack([A, -np.eye(n), np.eye(n)])
    box = [(lo, hi) for lo, hi in zip(t_min, t_max)]
    c1 = np.concatenate([np.zeros(m), s, s])
    f1, f2 = highs_lexicographic(A, w, t_min, t_max, np.ones(m), s)
    # Variables T, e⁺, e⁻, d⁺, d⁻: A·T − e⁺ + e⁻ = w, T − d⁺ + d⁻ = target, min Σ(d⁺ + d⁻).
    eq = np.block([[E, np.zeros((n, 2 * m))], [np.eye(m), np.zeros((m, 2 * n)), -np.eye(m), np.eye(m)]])
    rows = [np.concatenate([c1, np.zeros(2 * m)])]
    bounds = [f1 + 1e-9 * size_of(A, w, t_min, t_max)]
    if stages == 2:
        rows.append(np.concatenate([np.ones(m), np.zeros(2 * n + 2 * m)]))
        bounds.append(f2 + 1e-9 * (1.0 + np.sum(np.maximum(np.abs(t_min), np.abs(t_max)))))
    cost = np.concatenate([np.zeros(m + 2 * n), np.ones(2 * m)])
    near = highs(cost, A_ub=np.array(rows), b_ub=bounds, A_eq=eq, b_eq=np.concatenate([w, target]),
                 bounds=box + [(0, None)] * (2 * n + 2 * m))
    return float(near.fun)


class Fresh:
    """Relaxed answers at any path parameter, each from a reset Solver (no warm start)."""

    def __init__(self, robot, w, s):
        self.robot, self.w = robot, w
        self.solver = taut.Solver(robot, on_infeasible="relax", wrench_weights=s)

    def __call__(self, u):
        positions, orientations = out_and_back(self.robot, [u])
        self.solver.reset()
        result = self.solver.solve(positions[0], None if orientations is None else orientations[0], self.w)
        return result.status, result.tensions


def bisect(fresh, u0, u1):
    """The bracket [u0, u1] after HALVINGS halvings, each keeping the half whose tensions change most;
    returns (u0, u1, status0, status1, T0, T1)."""
    (s0, T0), (s1, T1) = fresh(u0), fresh(u1)
    for _ in range(HALVINGS):
        um = 0.5 * (u0 + u1)
        sm, Tm = fresh(um)
        if np.max(np.abs(Tm - T0)) >= np.max(np.abs(T1 - Tm)):
            u1, s1, T1 = um, sm, Tm
        else:
            u0, s0, T0 = um, sm, Tm
    return u0, u1, s0, s1, T0, T1


@pytest.mark.parametrize("index,name", list(enumerate(taut.shipped_models())))
def test_relaxed_trajectory_is_continuous_in_and_out_and_jumps_only_where_forced(index, name, count_scale, report):
    robot = taut.Robot.load(taut.model_path(name))
    w, s = wrench_of(robot), wrench_weights_of(robot, index)
    u = np.linspace(0.0, 1.0, SAMPLES)
    positions, orientations = out_and_back(robot, u)
    res = taut.solve_trajectory(robot, positions, orientations, w, on_infeasible="relax", wrench_weights=s)
    status = [taut.Status(int(x)) for x in res.status]
    assert all(x in BALANCED or x == taut.Status.RELAXED for x in status), sorted(set(status))
    relaxed = [i for i, x in enumerate(status) if x == taut.Status.RELAXED]
    assert relaxed, f"{name}: the path never leaves the workspace"

    # Warm-started RELAXED samples against HiGHS.
    failures = []
    A = robot.structure_matrices(positions, orientations)
    stride = max(1, int(round(8 / count_scale)))
    for i in relaxed[::stride]:
        result = SimpleNamespace(status=status[i], tensions=res.tensions[i], wrench_error=res.wrench_error[i])
        check_relaxed(f"{name} sample {i}", A[i], w, robot.t_min, robot.t_max, np.ones(robot.n_cables), s, result,
                      failures)
    assert not failures, "\n".join(failures[:10])

    # Continuity by refinement.
    fresh = Fresh(robot, w, s)
    crossings, continuous = 0, 0
    kinds = {"stage 1": 0, "stage 2": 0, "tie": 0}  # the jumps inside, by kind (module docstring)
    problems = []
    for i in range(1, SAMPLES):
        crossing = (status[i] == taut.Status.RELAXED) != (status[i - 1] == taut.Status.RELAXED)
        crossings += crossing
        u0, u1, s0, s1, T0, T1 = bisect(fresh, u[i - 1], u[i])
        jump = float(np.max(np.abs(T1 - T0)))
        start = float(np.max(np.abs(res.tensions[i] - res.tensions[i - 1])))
        if jump <= SHRUNK * start + 1e-9 * (1.0 + float(np.max(np.abs(T0)))):
            continuous += 1
            continue
        label = f"{name} step {i} (u {u0:.12f} … {u1:.12f}): {jump:.4g} N left of a {start:.4g} N step"
        if (s0 == taut.Status.RELAXED) != (s1 == taut.Status.RELAXED):
            problems.append(f"{label}, going {'out' if s1 == taut.Status.RELAXED else 'in'}: a jump in or out")
            continue
        if s0 != taut.Status.RELAXED:
            continue  # a jump of the normal method inside the workspace: not this test's subject
        size = float(np.sum(np.abs(T1 - T0)))
        A0, A1 = (robot.structure_matrices(*out_and_back(robot, [x]))[0] for x in (u0, u1))
        apart = [distance_to_optimal_set(A0, w, robot.t_min, robot.t_max, s, T1, 2),
                 distance_to_optimal_set(A1, w, robot.t_min, robot.t_max, s, T0, 2)]
        if max(apart) < FORCED * size:
            problems.append(f"{label}: neither side's tensions are far from the other's optimal set ({apart[0]:.3g} "
                            f"and {apart[1]:.3g} N, jump {size:.3g} N in ℓ₁): a choice between optima that jumps")
        elif min(apart) < FORCED * size:
            kinds["tie"] += 1  # one end's optimal set holds both ends' tensions
        else:
            stage1 = min(distance_to_optimal_set(A0, w, robot.t_min, robot.t_max, s, T1, 1),
                         distance_to_optimal_set(A1, w, robot.t_min, robot.t_max, s, T0, 1))
            kinds["stage 1" if stage1 >= FORCED * size else "stage 2"] += 1
    report(f"relaxed trajectory: {name}", [
        f"{len(relaxed)} of {SAMPLES} samples RELAXED ({len(relaxed[::stride])} checked against HiGHS), "
        f"{crossings} crossings in or out, {continuous} of {SAMPLES - 1} steps shrink with the bisection, "
        f"jumps inside: {kinds['stage 1']} forced at a tie of stage 1, {kinds['stage 2']} forced by stage 2's cost, "
        f"{kinds['tie']} at a tie of the lexicographic problem (one end's optimal set holds both)"])
    assert not problems, "\n".join(problems[:10])


@pytest.mark.parametrize("name,u", [("acrobot", 0.589523121827), ("cable-robot-simulator", 0.734548427706),
                                    ("ouyang-shang-2016", 1.19508e-07)])
def test_stage_two_holds_stage_one_optimum_without_rounding_trouble(name, u):
    """Poses just outside the workspace where the relax LP's stage 2, then a row held at e*, was
    infeasible (a false INFEASIBLE) or failed its check (NUMERICAL_ERROR) by rounding; stage 2 now
    runs on stage 1's optimal face (solver.hpp)."""
    index = taut.shipped_models().index(name)
    robot = taut.Robot.load(taut.model_path(name))
    w, s = wrench_of(robot), wrench_weights_of(robot, index)
    status, tensions = Fresh(robot, w, s)(u)
    positions, orientations = out_and_back(robot, [u])
    A = robot.structure_matrices(positions, orientations)[0]
    failures = []
    result = SimpleNamespace(status=status, tensions=tensions, wrench_error=A @ tensions - w)
    check_relaxed(f"{name} at u = {u}", A, w, robot.t_min, robot.t_max, np.ones(robot.n_cables), s, result, failures)
    assert not failures, "\n".join(failures)


def test_held_tensions_keep_each_samples_own_limits(rng):
    # Limits per sample (as cable sag gives them) that move while a stretch fails: the held command
    # is moved onto each sample's limits, so it never leaves them (the audit's ±30 % family).
    held = moved = 0
    for _ in range(60):
        n, m = 3, 5
        A0 = rng.normal(size=(n, m))
        As = np.array([A0 + 0.02 * k * rng.normal(size=(n, m)) for k in range(30)])
        T0 = rng.uniform(2.0, 12.0, m)
        ws = np.array([A @ T0 for A in As])
        ws[10:20] *= 50.0  # a stretch no limits below hold
        t_min = rng.uniform(0.7, 1.3, (30, m)) * 1.0
        t_max = rng.uniform(0.7, 1.3, (30, m)) * 15.0
        res = taut.solve_sequence(As, ws, t_min, t_max, on_infeasible="hold")
        for s in np.flatnonzero(res.status == taut.Status.HELD):
            held += 1
            T = res.tensions[s]
            assert np.all(T >= t_min[s]) and np.all(T <= t_max[s]), (s, T, t_min[s], t_max[s])
            last = max(i for i in range(s) if res.status[i] in (taut.Status.OPTIMAL, taut.Status.FEASIBLE))
            moved += not np.array_equal(T, res.tensions[last])
            assert np.allclose(res.wrench_error[s], As[s] @ T - ws[s], atol=1e-9 * np.abs(ws[s]).max())
    assert held >= 100 and moved > 0, (held, moved)
    # limits that stay put: the held tensions are the last valid ones, bit for bit
    res = taut.solve_sequence(As, ws, 1.0, 15.0, on_infeasible="hold")
    for s in np.flatnonzero(res.status == taut.Status.HELD):
        last = max(i for i in range(s) if res.status[i] in (taut.Status.OPTIMAL, taut.Status.FEASIBLE))
        assert np.array_equal(res.tensions[s], res.tensions[last])
