"""Minimum tensions from sag and eigenfrequency: the parabolic sag formula against the exact
catenary, the frequency formula, the inclination factor by hand, and the limits in a solve."""

import math

import numpy as np
import pytest
from scipy.optimize import linprog

import taut
from taut import Robot, sag_min_tensions


def two_point_robot(anchor):
    """A point3 robot whose cable 0 runs from `anchor` to the platform point; three more cables."""
    return Robot.from_dict({
        "name": "span", "kind": "point3",
        "frame_anchors": [anchor, [10.0, 10.0, 10.0], [-10.0, 10.0, 10.0], [0.0, -10.0, 10.0]],
        "tension_limits": {"min": 0.0, "max": 1e6},
    })


def exact_catenary_sag(H, w, span):
    """Mid-span sag of a level catenary with horizontal tension H and weight w per metre."""
    return H / w * (math.cosh(w * span / (2 * H)) - 1.0)


def test_level_span_sag_matches_the_catenary():
    robot = two_point_robot([0.0, 0.0, 0.0])
    mu, span = 0.05, 4.0  # kg/m, m
    for s_max in (0.004, 0.02):  # sag / span = 1e-3, 5e-3
        T = sag_min_tensions(robot, [span, 0.0, 0.0], linear_density=mu, max_sag=s_max)[0]
        sag = exact_catenary_sag(T, mu * 9.81, span)
        assert sag == pytest.approx(s_max, rel=2 * (s_max / span))  # shallow-cable error ~ (s/L)
        assert T == pytest.approx(mu * 9.81 * span ** 2 / (8 * s_max), rel=1e-12)


def test_inclination_and_relative_sag_and_frequency_by_hand():
    robot = two_point_robot([0.0, 0.0, 0.0])
    mu = 0.1
    p = np.array([3.0, 0.0, 4.0])  # a 5 m chord at cos θ = 3/5 to the horizontal
    T = sag_min_tensions(robot, p, linear_density=mu, max_relative_sag=0.01)[0]
    assert T == pytest.approx(mu * 9.81 * 0.6 * 5.0 / (8 * 0.01), rel=1e-12)
    T = sag_min_tensions(robot, p, linear_density=mu, min_frequency=2.0)[0]
    assert T == pytest.approx(mu * (2 * 5.0 * 2.0) ** 2, rel=1e-12)
    assert math.sqrt(T / mu) / (2 * 5.0) == pytest.approx(2.0, rel=1e-12)
    vertical = sag_min_tensions(robot, [0.0, 0.0, 5.0], linear_density=mu, max_sag=0.01)[0]
    assert vertical == pytest.approx(0.0, abs=1e-9)  # a vertical cable does not sag


def test_pulley_cables_use_their_free_span():
    robot = Robot.load(taut.model_path("caroca-pulleys"))
    p, R = robot.home_position, robot.home_orientation
    runs = robot.cable_runs(p, R)
    free = runs.lengths - 0.045 * runs.wrap_angles
    T = sag_min_tensions(robot, p, R, linear_density=0.02, min_frequency=3.0)
    np.testing.assert_allclose(T, np.maximum(robot.t_min, 0.02 * (2 * free * 3.0) ** 2), rtol=1e-12)


def test_sag_limits_in_a_solve_are_met():
    robot = Robot.load(taut.model_path("ipanema-1"))
    positions = np.array([[0.0, 0.0, 1.0], [1.0, 0.5, 0.8], [-1.2, -0.6, 1.4]])
    limits = sag_min_tensions(robot, positions, linear_density=0.05, max_relative_sag=1e-3)
    assert limits.shape == (3, 8) and np.all(limits > robot.t_min)
    for p, t_min in zip(positions, limits):
        A = robot.structure_matrix(p)
        w = robot.wrench()
        result = taut.solve(A, w, t_min, robot.t_max)
        lp = linprog(np.ones(8), A_eq=A, b_eq=w, bounds=list(zip(t_min, robot.t_max)), method="highs")
        assert result.ok == (lp.status == 0)
        if result.ok:
            assert np.all(result.tensions >= t_min - 1e-9)
            assert result.objective == pytest.approx(lp.fun, rel=1e-9)


def test_errors_name_the_argument():
    robot = Robot.load(taut.model_path("ipanema-1"))
    with pytest.raises(ValueError, match="give max_sag, max_relative_sag or min_frequency"):
        sag_min_tensions(robot, [0, 0, 1], linear_density=0.1)
    with pytest.raises(ValueError, match=r"max_sag = -1\.0: must be positive"):
        sag_min_tensions(robot, [0, 0, 1], linear_density=0.1, max_sag=-1.0)
    with pytest.raises(ValueError, match=r"linear_density must be a positive scalar or 8 positive values"):
        sag_min_tensions(robot, [0, 0, 1], linear_density=[0.1, 0.2], max_sag=0.01)


@pytest.mark.parametrize("max_rate", [None, 40.0])
def test_per_sample_limits_along_a_trajectory(max_rate):
    robot = Robot.load(taut.model_path("caroca-pulleys"))
    z = np.linspace(0.8, 2.2, 30)
    positions = np.column_stack([0.3 * np.sin(3 * z), -0.2 + 0.1 * z, z])
    limits = sag_min_tensions(robot, positions, linear_density=0.05, max_relative_sag=1e-3)
    assert np.ptp(limits, axis=0).max() > 1.0  # the limits change along the path
    w = robot.wrench()
    result = taut.solve_trajectory(robot, positions, None, w, method="ouyang-shang", t_min=limits, max_rate=max_rate)
    A = robot.structure_matrices(positions)
    for s in range(len(z)):
        lp = linprog(np.ones(8), A_eq=A[s], b_eq=w, bounds=list(zip(limits[s], robot.t_max)), method="highs")
        assert (result.status[s] >= 0) == (lp.status == 0), s
        if lp.status == 0:
            T = result.tensions[s]
            assert np.all(T >= limits[s] - 1e-9) and np.all(T <= robot.t_max + 1e-9)
            if max_rate is None:  # the optimum of the sample's own problem
                assert T.sum() == pytest.approx(lp.fun, rel=1e-9)
    assert (result.status >= 0).sum() >= 10
    # one row for all samples is the old behaviour
    same = taut.solve_trajectory(robot, positions, None, w, method="ouyang-shang",
                                 t_min=np.broadcast_to(limits[0], limits.shape), max_rate=max_rate)
    ref = taut.solve_trajectory(robot, positions, None, w, method="ouyang-shang", t_min=limits[0], max_rate=max_rate)
    np.testing.assert_array_equal(same.tensions, ref.tensions)
    with pytest.raises(ValueError, match=r"t_min\[0, 1\] = 2000\.0 is greater than t_max\[0, 1\] = 1000\.0"):
        bad = limits.copy()
        bad[0, 1] = 2000.0
        taut.solve_trajectory(robot, positions, None, w, t_min=bad)


def test_workspace_with_sag_limits_agrees_with_highs():
    robot = Robot.load(taut.model_path("caroca-pulleys"))
    grid = taut.Grid.from_count([-1.2, -2.0, 0.6], [1.2, 2.0, 2.6], [4, 5, 4])
    sag = {"linear_density": 0.02, "max_relative_sag": 5e-3}
    result = taut.workspace(robot, grid, sag=sag, margin=False)
    plain = taut.workspace(robot, grid, margin=False)
    w = robot.wrench()
    for i, p in enumerate(result.positions):
        t_min = sag_min_tensions(robot, p, **sag)
        lp = linprog(np.zeros(8), A_eq=robot.structure_matrix(p), b_eq=w, bounds=list(zip(t_min, robot.t_max)),
                     method="highs")
        assert bool(result.feasible[i]) == (lp.status == 0), (i, p)
    assert 0 < result.feasible.sum() < plain.feasible.sum()  # the sag limits shrink the workspace
    with pytest.raises(ValueError, match="sag has an unknown key 'max_sags'"):
        taut.workspace(robot, grid, sag={"linear_density": 0.2, "max_sags": 0.01})
    tight = taut.workspace(robot, [[0.0, 0.0, 1.0]], sag={"linear_density": 5.0, "max_sag": 1e-4}, margin=False)
    assert sag_min_tensions(robot, [0.0, 0.0, 1.0], linear_density=5.0, max_sag=1e-4).max() > robot.t_max.max()
    assert tight.status_counts() == {"INFEASIBLE": 1}  # a sag limit above t_max: no tensions at all
    assert not tight.feasible.any()
