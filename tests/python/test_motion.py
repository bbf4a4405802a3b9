"""Splines and motions (taut.motion), CASPR trajectory files, tensions along a dynamic trajectory, and
the dynamic feasible workspace."""

import pathlib

import numpy as np
import pytest
from scipy.optimize import linprog

import taut
from taut import Motion, Robot, Spline
from taut.importers import ModelImportError
from taut.importers.caspr import caspr_rotation
from taut.importers.caspr_trajectories import read_caspr_motion, read_caspr_traj, read_caspr_trajectories

CASPR = pathlib.Path(__file__).parent.parent / "data" / "caspr"
PAPER = Robot.load(taut.model_path("ouyang-shang-2016-dynamic"))
IPANEMA = Robot.load(taut.model_path("ipanema-1"))


def central_difference(spline, t, h=1e-5):
    q_plus, dq_plus, _ = spline.evaluate(t + h)
    q_minus, dq_minus, _ = spline.evaluate(t - h)
    return (q_plus - q_minus) / (2 * h), (dq_plus - dq_minus) / (2 * h)


@pytest.mark.parametrize("order", ["linear", "cubic", "quintic"])
def test_splines_pass_the_waypoints_and_their_derivatives_are_the_derivatives(order):
    rng = np.random.default_rng(7)
    times = np.cumsum(rng.uniform(0.3, 1.5, 5))
    q = rng.normal(size=(5, 6))
    options = {}
    if order == "quintic":
        options = {"velocities": rng.normal(size=(5, 6)), "accelerations": rng.normal(size=(5, 6))}
    spline = Spline.through("spatial", times, q, order, **options)
    at, dq, ddq = spline.evaluate(times)
    np.testing.assert_allclose(at, q, atol=1e-12)
    if order == "quintic":
        np.testing.assert_allclose(dq, options["velocities"], atol=1e-10)
        np.testing.assert_allclose(ddq, options["accelerations"], atol=1e-9)
    inside = np.concatenate([np.linspace(a + 1e-3, b - 1e-3, 7) for a, b in zip(times[:-1], times[1:])])
    _, dq, ddq = spline.evaluate(inside)
    fd_dq, fd_ddq = central_difference(spline, inside)
    np.testing.assert_allclose(dq, fd_dq, atol=1e-7)
    np.testing.assert_allclose(ddq, fd_ddq, atol=1e-5)


def test_clamped_cubic_is_twice_continuously_differentiable_and_starts_and_stops_at_rest():
    rng = np.random.default_rng(8)
    times = np.cumsum(rng.uniform(0.3, 1.5, 6))
    spline = Spline.through("planar", times, rng.normal(size=(6, 3)), "cubic")
    eps = 1e-9
    _, dq_left, ddq_left = spline.evaluate(times[1:-1] - eps)
    _, dq_right, ddq_right = spline.evaluate(times[1:-1] + eps)
    np.testing.assert_allclose(dq_left, dq_right, atol=1e-6)
    np.testing.assert_allclose(ddq_left, ddq_right, atol=1e-6)
    _, dq_ends, _ = spline.evaluate(times[[0, -1]])
    np.testing.assert_allclose(dq_ends, 0.0, atol=1e-12)


def test_quintic_point_to_point_is_the_rest_to_rest_polynomial():
    spline = Spline.through("point2", [0.0, 2.0], [[0.0, 0.0], [1.0, -2.0]], "quintic")
    t = np.linspace(0, 2, 9)
    s = t / 2
    q, dq, ddq = spline.evaluate(t)
    shape = 10 * s**3 - 15 * s**4 + 6 * s**5
    np.testing.assert_allclose(q, np.outer(shape, [1.0, -2.0]), atol=1e-14)
    np.testing.assert_allclose(dq, np.outer((30 * s**2 - 60 * s**3 + 30 * s**4) / 2, [1.0, -2.0]), atol=1e-13)
    np.testing.assert_allclose(ddq, np.outer((60 * s - 180 * s**2 + 120 * s**3) / 4, [1.0, -2.0]), atol=1e-13)


def test_spatial_samples_hold_rotations_and_base_frame_angular_velocity():
    rng = np.random.default_rng(9)
    spline = Spline.through("spatial", [0, 1, 2], rng.normal(size=(3, 6)) * 0.5, "cubic")
    motion = spline.sample(step=0.25)
    np.testing.assert_allclose(motion.times, np.arange(0, 2.01, 0.25))
    q, dq, ddq = spline.evaluate(motion.times)
    for s in range(len(motion)):
        np.testing.assert_allclose(motion.orientations[s], taut.rotation_zyx(*q[s, 3:]), atol=1e-15)
    omega, alpha = taut.angular_velocity_zyx(q[:, 3:], dq[:, 3:], ddq[:, 3:])
    np.testing.assert_array_equal(motion.angular_velocities, omega)
    np.testing.assert_array_equal(motion.angular_accelerations, alpha)


@pytest.mark.parametrize("times, message", [
    ([0.0, 1.0, 1.0], r"times\[2\] = 1\.0 is not greater than times\[1\] = 1\.0: waypoint times must increase"),
    ([0.0, 2.0, 1.0], r"times\[2\] = 1\.0 is not greater than times\[1\] = 2\.0"),
])
def test_non_increasing_times_are_an_error_naming_the_value(times, message):
    with pytest.raises(ValueError, match=message):
        Spline.through("point2", times, np.zeros((3, 2)), "cubic")


def test_bad_spline_input_names_the_value():
    with pytest.raises(ValueError, match=r"order = 'quartic': not a spline order; the orders are linear, cubic, quintic"):
        Spline.through("point2", [0, 1], np.zeros((2, 2)), "quartic")
    with pytest.raises(ValueError, match=r"waypoints must have shape \(2, 6\)"):
        Spline.through("spatial", [0, 1], np.zeros((2, 3)))
    with pytest.raises(ValueError, match=r"euler = 'zxz'"):
        Spline.through("spatial", [0, 1], np.zeros((2, 6)), euler="zxz")
    spline = Spline.through("point2", [0, 1], np.zeros((2, 2)))
    with pytest.raises(ValueError, match=r"times\[0\] = 1\.5 is outside the spline's times 0\.0 … 1\.0"):
        spline.evaluate([1.5])


# --- CASPR trajectories --------------------------------------------------------------------------

def test_caspr_splines_import_with_their_times_and_sampling():
    splines = read_caspr_trajectories(CASPR / "example_trajectories.xml", "spatial")
    assert list(splines) == ["line", "cubic", "quintic", "average"]
    line, step = splines["line"]
    assert line.order == "linear" and step == 0.1 and line.euler == "xyz"
    np.testing.assert_array_equal(line.times, [0.0, 1.0, 1.5])  # absolute
    cubic, _ = splines["cubic"]
    np.testing.assert_array_equal(cubic.times, [0.0, 1.0, 1.5])  # relative: 1.0 then 0.5 more
    np.testing.assert_array_equal(cubic.velocities[1], [0.2, 0, 0, 0, 0, 0.1])
    average, _ = splines["average"]
    # interior velocities: the mean of the two neighbouring segments' average velocities
    np.testing.assert_allclose(average.velocities[1], 0.5 * (np.array([1, 0, 0, 0, 0, 0]) + np.array([0.5, 0.5, 0, 0, 0, 0.25])))
    motion = read_caspr_motion(CASPR / "example_trajectories.xml", "spatial", "quintic")
    assert len(motion) == 101 and motion.times[-1] == pytest.approx(1.0)
    # CASPR's q holds X-Y-Z angles: R = Rx(a)·Ry(b)·Rz(g)
    np.testing.assert_allclose(motion.orientations[0], caspr_rotation(0.2, -0.4, 0.1), atol=1e-15)
    np.testing.assert_allclose(motion.positions[-1], [1, 0.5, 0.5], atol=1e-15)


def test_caspr_traj_file_imports_its_samples():
    motion, forces = read_caspr_traj(CASPR / "example.traj", "spatial")
    np.testing.assert_array_equal(motion.times, [0.0, 0.5, 1.0])
    np.testing.assert_array_equal(motion.positions[:, 0], [0.0, 0.125, 0.5])
    np.testing.assert_array_equal(motion.accelerations[:, 0], [1, 1, 1])
    # rates of g (about z, the last of Rx·Ry·Rz) with a = b = 0: ω = (0, 0, ġ)
    np.testing.assert_allclose(motion.angular_velocities, [[0, 0, 0], [0, 0, 1], [0, 0, 2]], atol=1e-15)
    np.testing.assert_array_equal(forces[:, 0], [10, 11, 12])


def test_bad_caspr_trajectory_names_the_element(tmp_path):
    text = (CASPR / "example_trajectories.xml").read_text().replace('time_definition="relative" time_step="0.05"',
                                                                       'time_definition="sideways" time_step="0.05"')
    bad = tmp_path / "bad_trajectories.xml"
    bad.write_text(text)
    with pytest.raises(ModelImportError, match=r"bad_trajectories\.xml:\d+: <cubic_spline_trajectory>: "
                                               r"time_definition = 'sideways'"):
        read_caspr_trajectories(bad, "spatial")
    text = (CASPR / "example_trajectories.xml").read_text().replace('<point time="0.5">', '<point time="-0.5">')
    bad.write_text(text)
    with pytest.raises(ModelImportError, match=r"times\[2\] = 0\.5 is not greater than times\[1\] = 1\.0"):
        read_caspr_trajectories(bad, "spatial")


# --- tensions along a motion ---------------------------------------------------------------------

def point_to_point(robot, start, end, duration, samples=101):
    spline = Spline.through(robot.kind, [0.0, duration], [start, end], "quintic")
    return spline.sample(np.linspace(0.0, duration, samples))


from taut.dynamics_figures import POINT_TO_POINT_MOVES as MOVES  # noqa: E402  (the README figure's moves)


@pytest.mark.parametrize("name", sorted(MOVES))
def test_tensions_converge_to_the_quasi_static_ones_as_the_motion_slows(name):
    robot = Robot.load(taut.model_path(name))
    start, end = MOVES[name]
    gaps = []
    for duration in (1.0, 2.0, 4.0, 8.0):
        motion = point_to_point(robot, start, end, duration)
        dynamic = taut.solve_trajectory(robot, motion, method="min-norm")
        static = taut.solve_trajectory(robot, motion, wrenches="quasi-static", method="min-norm")
        assert dynamic.ok.all() and static.ok.all()
        gaps.append(np.max(np.abs(dynamic.tensions - static.tensions)))
    # w − w_static is m·a_G, I·α + ω × I·ω, … : all ∝ 1/duration², so the gap shrinks ~4× per doubling
    ratios = np.array(gaps[:-1]) / np.array(gaps[1:])
    assert np.all(ratios > 3.0), (gaps, ratios)
    assert gaps[-1] < 0.05 * gaps[0]


def test_motion_wrenches_are_the_dynamic_wrench_per_sample():
    robot, (start, end) = IPANEMA, MOVES["ipanema-1"]
    motion = point_to_point(robot, start, end, 1.5, samples=11)
    w = motion.wrenches(robot)
    for s in range(len(motion)):
        np.testing.assert_array_equal(w[s], robot.dynamic_wrench(
            motion.positions[s], motion.orientations[s], motion.velocities[s], motion.angular_velocities[s],
            motion.accelerations[s], motion.angular_accelerations[s]))
    np.testing.assert_allclose(motion.wrenches(robot, dynamic=False),
                               [robot.wrench(orientation=R) for R in motion.orientations], rtol=1e-14, atol=1e-12)
    with pytest.raises(ValueError, match=r"the motion is of a 'spatial' platform, the robot point-mass-4 is 'point2'"):
        motion.wrenches(Robot.load(taut.model_path("point-mass-4")))


def test_solve_trajectory_takes_a_motion_or_wrenches():
    robot, (start, end) = PAPER, MOVES["ouyang-shang-2016-dynamic"]
    motion = point_to_point(robot, start, end, 1.0, samples=21)
    given = taut.solve_trajectory(robot, motion.positions, motion.orientations, motion.wrenches(robot))
    from_motion = taut.solve_trajectory(robot, motion)
    np.testing.assert_array_equal(given.tensions, from_motion.tensions)
    with pytest.raises(ValueError, match=r"wrenches = 'fast'"):
        taut.solve_trajectory(robot, motion, wrenches="fast")
    with pytest.raises(ValueError, match=r"wrenches is needed"):
        taut.solve_trajectory(robot, motion.positions, motion.orientations)


# --- the dynamic feasible workspace --------------------------------------------------------------

def feasible(A, w, t_min, t_max):
    res = linprog(np.zeros(A.shape[1]), A_eq=A, b_eq=w, bounds=list(zip(t_min, t_max)), method="highs")
    return res.status == 0


def test_acceleration_box_workspace_matches_sampled_accelerations():
    rng = np.random.default_rng(11)
    robot = PAPER
    R = robot.home_orientation
    box = (np.array([-6, -6, -6, -60, -60, -60.0]), np.array([6, 6, 6, 60, 60, 60.0]))
    positions = rng.uniform(0.3, 0.7, (60, 3))
    result = taut.workspace(robot, positions, R, accelerations=box, margin=False)
    static = taut.workspace(robot, positions, R, margin=False)
    assert np.all(static.feasible | ~result.feasible)  # reaching accelerations never adds positions
    assert 0 < result.feasible.sum() < static.feasible.sum()
    for p, ok in zip(positions, result.feasible):
        A = robot.structure_matrix(p, R)
        if ok:  # every acceleration inside the box is reachable (random samples of it)
            for _ in range(20):
                a = rng.uniform(box[0], box[1])
                w = robot.dynamic_wrench(p, R, acceleration=a[:3], angular_acceleration=a[3:])
                assert feasible(A, w, robot.t_min, robot.t_max)
        else:  # some vertex of the box is not
            vertices = taut.wrench_box(*box)
            w = robot.dynamic_wrench(np.zeros((len(vertices), 3)), np.broadcast_to(R, (len(vertices), 3, 3)),
                                     acceleration=vertices[:, :3], angular_acceleration=vertices[:, 3:])
            assert not all(feasible(A, wj, robot.t_min, robot.t_max) for wj in w)


def test_zero_acceleration_box_is_the_static_workspace():
    robot = IPANEMA
    grid = taut.Grid.from_count([-1.5, -1, 0.5], [1.5, 1, 1.5], 5)
    zero = np.zeros(6)
    a = taut.workspace(robot, grid, accelerations=(zero, zero), margin=False)
    b = taut.workspace(robot, grid, margin=False)
    np.testing.assert_array_equal(a.status, b.status)
    with pytest.raises(ValueError, match=r"accelerations: lower\[2\] = 1\.0 is greater than upper\[2\] = 0\.0"):
        taut.workspace(robot, grid, accelerations=([0, 0, 1, 0, 0, 0], zero))


def test_motion_figures_are_written(tmp_path):
    pytest.importorskip("matplotlib")
    from taut import dynamics_figures

    motion = dynamics_figures.point_to_point(IPANEMA, 1.0, samples=31)
    path = dynamics_figures.plot_motion(IPANEMA, motion, tmp_path / "motion.png", method="min-norm")
    assert path.stat().st_size > 10_000
    gaps = dynamics_figures.point_to_point_figure(tmp_path / "p2p.png")
    assert (tmp_path / "p2p.png").stat().st_size > 10_000
    np.testing.assert_array_equal(gaps["ipanema-1"], dynamics_figures.tension_gaps(IPANEMA))
    assert np.all(np.diff(gaps["ouyang-shang-2016-dynamic"]) < 0)


@pytest.mark.parametrize("name, start, end", [
    ("planar-5", [0.8, 0.6, -0.2], [1.2, 0.9, 0.3]),
    ("point-mass-4", [0.3, 0.4], [0.7, 0.6]),
])
def test_planar_and_point_mass_motions(name, start, end):
    robot = Robot.load(taut.model_path(name))
    motion = Spline.through(robot.kind, [0.0, 1.0, 2.0], [start, end, start], "cubic").sample(step=0.05)
    w = motion.wrenches(robot)
    for s in range(0, len(motion), 7):
        rotating = robot.kind == "planar"
        np.testing.assert_array_equal(w[s], robot.dynamic_wrench(
            motion.positions[s], motion.orientations[s] if rotating else None, motion.velocities[s],
            motion.angular_velocities[s] if rotating else None, motion.accelerations[s],
            motion.angular_accelerations[s] if rotating else None))
    result = taut.solve_trajectory(robot, motion)
    assert result.ok.all()
    np.testing.assert_allclose(np.einsum("kij,kj->ki", robot.structure_matrices(motion.positions, motion.orientations),
                                         result.tensions), w, atol=1e-9)


def test_readme_quotes_the_gaps_and_the_dynamic_workspace_it_shows():
    readme = (pathlib.Path(__file__).parent.parent.parent / "README.md").read_text(encoding="utf-8")
    section = readme.split("## Motion: the wrench a trajectory needs")[1].split("\n## ")[0]
    from taut import dynamics_figures

    for name in ("ouyang-shang-2016-dynamic", "ipanema-1"):
        gaps = ", ".join(f"{g:.3g}" for g in dynamics_figures.tension_gaps(Robot.load(taut.model_path(name))))
        assert " ".join(f"{gaps} N".split()) in " ".join(section.split()), (name, gaps)
    grid = taut.Grid.from_count([0.3] * 3, [0.7] * 3, 9)
    still = taut.workspace(PAPER, grid, PAPER.home_orientation, margin=False)
    moving = taut.workspace(PAPER, grid, PAPER.home_orientation, margin=False,
                            accelerations=([-5] * 3 + [-50] * 3, [5] * 3 + [50] * 3))
    quoted = f"({int(still.feasible.sum())} of {grid.size}) and ±5 m/s² with ±50 rad/s² at {int(moving.feasible.sum())}"
    assert quoted in " ".join(section.split())


def test_step_samples_are_uniform_from_the_start_and_end_on_the_last_waypoint():
    spline = taut.Spline.through("point3", np.array([0.0, 0.25, 0.5]), np.full((3, 3), 0.5), "cubic")
    np.testing.assert_allclose(spline.sample(step=0.1).times, [0.0, 0.1, 0.2, 0.3, 0.4, 0.5], atol=1e-15)
    short = taut.Spline.through("point3", np.array([0.0, 0.25]), np.full((2, 3), 0.5), "cubic")
    np.testing.assert_allclose(short.sample(step=0.1).times, [0.0, 0.1, 0.2, 0.25], atol=1e-15)
    # CASPR's own sampling: each segment from its start, its first sample dropped after the first,
    # no end added (JointTrajectory.m: t_p:time_step:t_{p+1}, then time_section(:, 1) = [] for p > 1)
    np.testing.assert_allclose(spline.sample(step=0.1, per_segment=True).times, [0.0, 0.1, 0.2, 0.35, 0.45],
                               atol=1e-15)
    np.testing.assert_allclose(short.sample(step=0.1, per_segment=True).times, [0.0, 0.1, 0.2], atol=1e-15)
    even = taut.Spline.through("point3", np.array([0.0, 1.0, 1.5]), np.full((3, 3), 0.5), "cubic")
    np.testing.assert_allclose(even.sample(step=0.1, per_segment=True).times, np.linspace(0, 1.5, 16), atol=1e-12)


def test_a_step_that_divides_a_segment_ends_on_its_waypoint():
    # 0.1 · 3 is 0.30000000000000004: the last sample of [0, 0.3] is 0.3, not past the spline's end
    for times in ([0.0, 0.3], [0.0, 1.0, 1.7], [0.0, 0.7, 1.4, 2.1]):
        waypoints = np.linspace(0.4, 0.6, len(times))[:, None] * np.ones((1, 3))
        spline = taut.Spline.through("point3", np.array(times), waypoints, "cubic")
        motion = spline.sample(step=0.1)
        assert motion.times[-1] == times[-1] and np.all(np.diff(motion.times) > 0.05)
        assert len(motion.times) == round((times[-1] - times[0]) / 0.1) + 1
    spline = taut.Spline.through("point3", np.array([0.0, 1.0]), np.full((2, 3), 0.5), "cubic")
    for bad, error in ((True, TypeError), ("a", TypeError), (1e-300, ValueError), (-0.1, ValueError)):
        with pytest.raises(error, match="step"):
            spline.sample(step=bad)
