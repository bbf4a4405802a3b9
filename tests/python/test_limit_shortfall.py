"""``taut.limit_shortfall``: how much the limits lack, against an independent HiGHS LP.

The reference solves max s subject to A·T = w, t_min + s ≤ T ≤ t_max − s (T and s free otherwise)
with scipy's HiGHS; the shortfall is max(0, −s*). taut must give 0 exactly where ``taut.solve`` finds
the problem feasible, −s* where it is infeasible (to ``TOL`` relative to the size of the terms),
on random problems of every family (most beyond reach) and on the shipped models at positions out
to twice their frame; and widening every limit by the shortfall must make the pose feasible.
"""

from __future__ import annotations

import numpy as np
import pytest

import random_problems as RP
import taut
from test_solver_relax import highs, size_of

TOL = 1e-8


def highs_shortfall(A, w, t_min, t_max):
    """max(0, −s*) of the module docstring, by HiGHS."""
    n, m = A.shape
    lo, hi = np.broadcast_to(t_min, (m,)), np.broadcast_to(t_max, (m,))
    cost = np.zeros(m + 1)
    cost[m] = -1.0  # max s
    A_eq = np.hstack([A, np.zeros((n, 1))])
    # −T_j + s ≤ −t_min_j  and  T_j + s ≤ t_max_j
    A_ub = np.block([[-np.eye(m), np.ones((m, 1))], [np.eye(m), np.ones((m, 1))]])
    b_ub = np.concatenate([-lo, hi])
    res = highs(cost, A_ub=A_ub, b_ub=b_ub, A_eq=A_eq, b_eq=w, bounds=[(None, None)] * (m + 1))
    return max(0.0, -float(res.x[m]))


def check(label, A, w, t_min, t_max, failures):
    """The module docstring's checks at one problem; returns whether it was infeasible."""
    got = taut.limit_shortfall(A, w, t_min, t_max)
    normal = taut.solve(A, w, t_min, t_max)
    expected = highs_shortfall(A, w, t_min, t_max)
    if normal.ok:
        if got != 0.0:
            failures.append(f"{label}: feasible ({normal.status.name}) but shortfall {got!r}")
        return False
    if normal.status != taut.Status.INFEASIBLE:
        failures.append(f"{label}: taut.solve {normal.status.name}")
        return False
    if not abs(got - expected) <= TOL * size_of(A, w, t_min, t_max):
        failures.append(f"{label}: shortfall {got!r}, HiGHS {expected!r}")
    wider = got * (1 + 1e-9) + 1e-12 * size_of(A, w, t_min, t_max)
    if wider <= np.min(t_min):  # widened limits stay ≥ 0 (taut refuses negative ones)
        widened = taut.solve(A, w, t_min - wider, t_max + wider)
        if not widened.ok:
            failures.append(f"{label}: limits widened by the shortfall {got!r} still {widened.status.name}")
    return True


SIZES = [(2, 4), (3, 5), (3, 7), (6, 7), (6, 8), (6, 10), (6, 16)]


def test_shortfall_equals_highs_on_random_problems(rng, count_scale, report):
    count = int(round(30 * count_scale))
    failures, infeasible, total = [], 0, 0
    for n, m in SIZES:
        for kind in ("geometry", "infeasible", "near-outside", "near-inside", "support", "random-w", "dense", "vertex"):
            for i in range(count):
                p = RP.random_problem(rng, n, m, kind)
                A, w = p["A"], p["w"]
                if kind in ("geometry", "dense", "vertex") and i % 2:  # push w out of reach
                    d = rng.normal(size=n)
                    w = w + d / np.linalg.norm(d) * rng.uniform(0.05, 1.0) * np.abs(A).sum() * np.max(p["t_max"])
                total += 1
                infeasible += check(f"{kind} n={n} m={m} #{i}", A, w, p["t_min"], p["t_max"], failures)
    report("limit_shortfall vs HiGHS: random problems", [f"{total} problems, {infeasible} infeasible"])
    assert not failures, f"{len(failures)} of {total}:\n" + "\n".join(failures[:10])
    assert infeasible >= total // 3


def test_shortfall_equals_highs_beyond_the_workspace_of_shipped_models(rng, count_scale, report):
    count = int(round(40 * count_scale))
    failures, infeasible, total = [], 0, 0
    for name in taut.shipped_models():
        robot = taut.Robot.load(taut.model_path(name))
        n, dim = robot.n_dof, robot.dim
        low, high = robot.anchors[:, :dim].min(axis=0), robot.anchors[:, :dim].max(axis=0)
        for i in range(count):
            position = (low + high) / 2 + (high - low) / 2 * rng.uniform(-2.0, 2.0, dim)
            orientation = (taut.rotation_zyx(*rng.uniform(-0.3, 0.3, 3)) if robot.kind == "spatial" else
                           float(rng.uniform(-0.5, 0.5)) if robot.kind == "planar" else None)
            w = (robot.wrench(orientation=orientation) if robot.mass is not None and i % 2 == 0 else
                 rng.normal(size=n) * 0.3 * float(np.max(robot.t_max)))
            try:
                A = robot.structure_matrix(position, orientation)
            except ValueError:  # a zero-length cable: not a pose
                continue
            total += 1
            infeasible += check(f"{name} #{i}", A, w, robot.t_min, robot.t_max, failures)
    report("limit_shortfall vs HiGHS: shipped models", [f"{total} poses, {infeasible} infeasible"])
    assert not failures, f"{len(failures)} of {total}:\n" + "\n".join(failures[:10])
    assert infeasible >= total // 3


def test_shortfall_is_the_negative_max_margin_and_zero_inside():
    robot = taut.Robot.load(taut.model_path("ouyang-shang-2016"))
    R = taut.rotation_zyx(*np.radians([2.0, 3.0, 1.0]))
    w = np.array([5.5, 5.0, 5.5, 0.4, 0.5, 0.4])
    inside = robot.structure_matrix([0.5, 0.5, 0.5], R)
    assert taut.limit_shortfall(inside, w, robot.t_min, robot.t_max) == 0.0
    outside = robot.structure_matrix([0.9, 0.9, 0.9], R)
    margin = taut.solve(outside, w, robot.t_min, robot.t_max, method="max-margin")
    assert margin.status == taut.Status.INFEASIBLE and margin.margin < 0
    assert taut.limit_shortfall(outside, w, robot.t_min, robot.t_max) == -margin.margin


def test_rank_deficient_is_nan_and_bad_arguments_name_themselves():
    A = np.array([[1.0, 1.0, 1.0, 1.0], [2.0, 2.0, 2.0, 2.0]])
    assert np.isnan(taut.limit_shortfall(A, [1.0, 2.0], 0.0, 10.0))
    with pytest.raises(ValueError, match="w"):
        taut.limit_shortfall(np.eye(2, 4), [0.0, np.nan], 0.0, 1.0)
    with pytest.raises(ValueError, match="t_min"):
        taut.limit_shortfall(np.eye(2, 4), [0.0, 0.0], 2.0, 1.0)
