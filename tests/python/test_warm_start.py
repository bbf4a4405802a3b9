"""Ouyang–Shang's warm start through ``taut.Solver`` on the shipped models (m = n + 2): along smooth
trajectories that leave the wrench-feasible workspace and come back, every step has the status and
the objective of a cold ``taut.solve``, ``taut.solve`` handed the previous result
(``warm_start=``, ``prefer_free_cables=``) gives the Solver's bits, and a sample of the optimal steps
agrees with HiGHS."""

import dataclasses

import numpy as np
import pytest

import oracle as O
import problems as P
import taut

R2_MODELS = [name for name in taut.shipped_models()
             if (lambda r: r.n_cables == r.n_dof + 2)(taut.Robot.load(taut.model_path(name)))]


def smooth(rng, k: int, dims: int) -> np.ndarray:
    """(k, dims) in [-1, 1]: per coordinate a sum of two sines with random periods of 60 … 400 steps."""
    t = np.arange(k)[:, None]
    amplitude = rng.uniform(0.2, 1.0, (2, dims))
    omega = 2 * np.pi / rng.uniform(60.0, 400.0, (2, dims))
    phase = rng.uniform(0.0, 2 * np.pi, (2, dims))
    wave = sum(amplitude[s] * np.sin(omega[s] * t + phase[s]) for s in range(2))
    return wave / amplitude.sum(axis=0)


@pytest.mark.parametrize("name", R2_MODELS)
def test_warm_steps_of_shipped_models_give_the_cold_answers(name, rng, count_scale, report):
    robot = taut.Robot.load(taut.model_path(name))
    n, m, dim = robot.n_dof, robot.n_cables, robot.dim
    low, high = robot.anchors[:, :dim].min(axis=0), robot.anchors[:, :dim].max(axis=0)
    half = (high - low) / 2
    centre = robot.home_position if robot.home_position is not None else (low + high) / 2
    k = int(round(400 * count_scale))
    path = smooth(rng, k, dim + 3 + n)
    solver = taut.Solver(robot, method="ouyang-shang")
    carried = None  # the previous answer: the Solver carries its warm starts, or its certificate
    counts = {"steps": 0, "optimal": 0, "highs": 0, "infeasible": 0, "by_certificate": 0}
    mismatches = []
    scale = float(np.max(robot.t_max))
    for s in range(k):
        reach = 0.2 + 1.0 * np.sin(np.pi * s / k)  # from near the centre out beyond the workspace and back
        position = centre + reach * half * path[s, :dim]
        angles = 0.1 * path[s, dim:dim + 3]
        if robot.kind == "spatial":
            orientation = taut.rotation_zyx(*angles)
        elif robot.kind == "planar":
            orientation = float(angles[0])
        else:
            orientation = None
        w = robot.wrench(orientation=orientation) if robot.mass is not None else np.zeros(n)
        w = w + 0.02 * scale * path[s, dim + 3:]
        try:
            A = robot.structure_matrix(position, orientation)
        except ValueError:  # a zero-length cable: not a pose
            continue
        got = solver.solve(position, orientation, w)
        cold = taut.solve(A, w, robot.t_min, robot.t_max, method="ouyang-shang")
        prefer = carried.free_cables if carried is not None and carried.ok else None
        handed = taut.solve(A, w, robot.t_min, robot.t_max, method="ouyang-shang", warm_start=carried,
                            prefer_free_cables=prefer)
        counts["steps"] += 1
        label = f"{name} step {s} at {np.round(position, 3)}"
        if not (got.status == cold.status == handed.status):
            mismatches.append(f"{label}: Solver {got.status.name}, cold {cold.status.name}, handed {handed.status.name}")
        elif got.status == taut.Status.INFEASIBLE:
            counts["infeasible"] += 1
            if not (np.array_equal(got.certificate, handed.certificate) and O.farkas_gap(A, w, robot.t_min, robot.t_max, got.certificate) > 0):
                mismatches.append(f"{label}: certificate {got.certificate} vs solve handed its hints {handed.certificate}")
            if carried is not None and carried.certificate is not None and np.array_equal(got.certificate, carried.certificate):
                counts["by_certificate"] += 1
        elif got.ok:
            counts["optimal"] += 1
            if not np.array_equal(got.tensions, handed.tensions):
                mismatches.append(f"{label}: Solver {got.tensions} vs solve handed its hints {handed.tensions}")
            if not np.isclose(got.objective, cold.objective, rtol=1e-9, atol=1e-9):
                mismatches.append(f"{label}: objective {got.objective!r} warm vs {cold.objective!r} cold")
            if s % 10 == 0:
                ref = P.highs(A, w, robot.t_min, robot.t_max, np.ones(m))
                counts["highs"] += 1
                if not (ref.status == "optimal" and np.isclose(got.objective, ref.objective, rtol=1e-7, atol=1e-7)):
                    mismatches.append(f"{label}: objective {got.objective!r}, HiGHS {ref.status} {ref.objective!r}")
        # The Solver keeps only the certificate of an answer that does not balance the wrench.
        carried = handed if handed.ok else dataclasses.replace(handed, plane_warm_start=None, basis=None)
    report(f"warm start: {name}", [f"{counts['steps']} steps, {counts['optimal']} optimal "
                                   f"({counts['highs']} checked against HiGHS), {counts['infeasible']} infeasible "
                                   f"({counts['by_certificate']} proved by the previous step's certificate)"])
    assert not mismatches, f"{len(mismatches)} mismatches:\n" + "\n".join(mismatches[:10])
    assert 0 < counts["optimal"] < counts["steps"], "the path should leave the workspace and come back"


def test_warm_start_entries_of_the_wrong_size_are_clear_errors():
    """A warm start for another problem size is a ValueError naming what does not fit; one without
    the basis vertex's row order (four entries, as results before it had) still warm-starts, with
    the status and objective of the full one."""
    robot = taut.Robot.load(taut.model_path("ouyang-shang-2016"))
    R = taut.rotation_zyx(*np.radians([2.0, 3.0, 1.0]))
    w = np.array([5.5, 5.0, 5.5, 0.4, 0.5, 0.4])
    A0 = robot.structure_matrix(np.array([0.45, 0.45, 0.45]), R)
    A1 = robot.structure_matrix(np.array([0.452, 0.452, 0.452]), R)
    first = taut.solve(A0, w, robot.t_min, robot.t_max)
    assert first.status == taut.Status.OPTIMAL and len(first.plane_warm_start) == 5
    full = taut.solve(A1, w, robot.t_min, robot.t_max, warm_start=first)
    older = dataclasses.replace(first, plane_warm_start=first.plane_warm_start[:4])
    without_rows = taut.solve(A1, w, robot.t_min, robot.t_max, warm_start=older)
    assert without_rows.status == full.status == taut.Status.OPTIMAL
    assert abs(without_rows.objective - full.objective) <= 1e-9 * abs(full.objective)
    order, reference, strips, upper, rows = first.plane_warm_start
    for bad, what in ((dataclasses.replace(first, plane_warm_start=(order, reference, strips, upper, rows[:3])), "row order must hold"),
                      (dataclasses.replace(first, plane_warm_start=(order, reference)), "5 entries"),
                      (dataclasses.replace(first, certificate=np.ones(4)), "certificate for n = 4")):
        with pytest.raises(ValueError, match=what):
            taut.solve(A1, w, robot.t_min, robot.t_max, warm_start=bad)
