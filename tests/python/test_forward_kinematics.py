"""Forward kinematics: every shipped model's random poses recovered from their cable lengths (with
pulleys where the model has them, and with pulleys added to models without), from a start 5 cm and
5° away, to 1e-9 m and 1e-9 rad; honest statuses where no pose has the lengths; bad input."""

from __future__ import annotations

import numpy as np
import pytest

import taut
from taut.kinematics import ForwardKinematicsStatus as FK

MODELS = taut.shipped_models()


def _turn(axis, angle):
    """Rotation by angle about a unit axis (Rodrigues), written here, not taken from the library."""
    axis = np.asarray(axis, dtype=float) / np.linalg.norm(axis)
    K = np.array([[0, -axis[2], axis[1]], [axis[2], 0, -axis[0]], [-axis[1], axis[0], 0]])
    return np.eye(3) + np.sin(angle) * K + (1 - np.cos(angle)) * K @ K


def _angle_between(R1, R2):
    c = (np.trace(R1 @ R2.T) - 1) / 2
    s = np.linalg.norm([R1 @ R2.T - (R1 @ R2.T).T]) / (2 * np.sqrt(2))  # |sin| from the skew part
    return float(np.arctan2(s, c))


def _centre(robot):
    """The model's home position, else the middle of its frame anchors."""
    return robot.home_position if robot.home_position is not None else robot.anchors.mean(axis=0)


def _random_pose(robot, rng):
    spread = 0.1 * np.ptp(robot.anchors, axis=0)
    p = _centre(robot) + rng.uniform(-1, 1, robot.dim) * spread
    if robot.kind == "spatial":
        home = robot.home_orientation if robot.home_orientation is not None else np.eye(3)
        return p, _turn(rng.normal(size=3), rng.uniform(0, 0.3)) @ home
    if robot.kind == "planar":
        return p, float(rng.uniform(-0.3, 0.3))
    return p, None


def _start(robot, p, orientation, rng):
    """A start 5 cm and 5° away from the pose."""
    direction = rng.normal(size=robot.dim)
    p0 = p + 0.05 * direction / np.linalg.norm(direction)
    if robot.kind == "spatial":
        return p0, _turn(rng.normal(size=3), np.radians(5)) @ orientation
    if robot.kind == "planar":
        return p0, orientation + rng.choice([-1, 1]) * np.radians(5)
    return p0, None


def _with_pulleys(robot, radius=0.02):
    """The model with a pulley at every anchor whose axis points from the anchor to the frame's middle."""
    d = robot.to_dict()
    middle = robot.anchors.mean(axis=0)
    d["pulleys"] = [{"radius": radius, "axis": (middle - a).tolist()} for a in robot.anchors]
    d["name"] = robot.name + "-pulleys"
    return taut.Robot.from_dict(d)


def _recover(robot, rng, count):
    worst_position = worst_angle = 0.0
    for _ in range(count):
        p, orientation = _random_pose(robot, rng)
        lengths = robot.cable_lengths(p, orientation)
        p0, o0 = _start(robot, p, orientation, rng)
        result = robot.forward_kinematics(lengths, p0, o0)
        assert result.status == FK.CONVERGED, (robot.name, p, result)
        assert result.residual <= 1e-12
        worst_position = max(worst_position, float(np.abs(result.position - p).max()))
        if robot.kind == "spatial":
            worst_angle = max(worst_angle, _angle_between(result.orientation, orientation))
        elif robot.kind == "planar":
            worst_angle = max(worst_angle, abs(result.orientation - orientation))
    return worst_position, worst_angle


@pytest.mark.parametrize("name", MODELS)
def test_recovers_random_poses_of_every_model(name, rng, report):
    robot = taut.Robot.load(taut.model_path(name))
    position, angle = _recover(robot, rng, 40)
    assert position <= 1e-9
    assert angle <= 1e-9
    if robot.kind in ("spatial", "planar") and not robot.has_pulleys:
        position_p, angle_p = _recover(_with_pulleys(robot), rng, 40)
        assert position_p <= 1e-9
        assert angle_p <= 1e-9


def test_a_trajectory_of_samples_is_warm_started(rng):
    robot = taut.Robot.load(taut.model_path("caroca-pulleys"))
    t = np.linspace(0, 1, 50)
    positions = robot.home_position + np.column_stack([0.3 * np.sin(3 * t), 0.2 * t, 0.1 * np.cos(2 * t) - 0.1])
    rotations = np.stack([taut.rotation_zyx(0.2 * s, -0.1 * s, 0.05 * s) for s in t])
    lengths = np.stack([robot.cable_lengths(p, R) for p, R in zip(positions, rotations)])
    result = robot.forward_kinematics(lengths, robot.home_position, np.eye(3))
    assert (result.status == int(FK.CONVERGED)).all(), result.message
    assert np.abs(result.position - positions).max() <= 1e-9
    assert max(_angle_between(a, b) for a, b in zip(result.orientation, rotations)) <= 1e-9
    assert result.iterations[1:].max() <= 6  # each sample starts from the previous pose


def test_lengths_no_pose_has_are_never_claimed(rng):
    robot = taut.Robot.load(taut.model_path("ouyang-shang-2016"))
    home = np.array([0.5, 0.5, 0.5])
    # far from the workspace: three times the lengths at the home pose (no pose inside or near the
    # frame has them all)
    lengths = 3 * robot.cable_lengths(home, np.eye(3))
    result = robot.forward_kinematics(lengths, home, np.eye(3))
    assert result.status in (FK.STATIONARY, FK.NOT_CONVERGED)
    assert result.residual > 0.1
    # random lengths from random starts: CONVERGED only with the residual within the tolerance
    seen = set()
    for _ in range(300):
        lengths = rng.uniform(0.0, 3.0, robot.n_cables)
        start = rng.uniform(-2, 3, 3)
        result = robot.forward_kinematics(lengths, start, _turn(rng.normal(size=3), rng.uniform(0, np.pi)))
        seen.add(result.status)
        if result.status == FK.CONVERGED:
            assert result.residual <= 1e-12
        else:
            assert result.residual > 1e-12 or result.status == FK.SINGULAR
    assert FK.STATIONARY in seen
    # noise on one cable of a redundant robot: the best fit, reported as such, close to the pose
    p = home + [0.03, -0.02, 0.01]
    noisy = robot.cable_lengths(p, np.eye(3)) + np.eye(robot.n_cables)[2] * 1e-4
    result = robot.forward_kinematics(noisy, home, np.eye(3))
    assert result.status == FK.STATIONARY
    assert 1e-6 < result.residual < 1e-4
    assert np.abs(result.position - p).max() < 1e-3
    loose = robot.forward_kinematics(noisy, home, np.eye(3), tolerance=2e-4)
    assert loose.status == FK.CONVERGED and loose.residual <= 2e-4


def test_iteration_limit_and_singular():
    robot = taut.Robot.load(taut.model_path("ouyang-shang-2016"))
    lengths = robot.cable_lengths([0.5, 0.5, 0.5], np.eye(3))
    result = robot.forward_kinematics(lengths, [0.4, 0.6, 0.55], np.eye(3), iteration_limit=1)
    assert result.status == FK.NOT_CONVERGED and result.iterations == 1 and result.residual > 1e-12
    line = taut.Robot.from_dict({"name": "line", "kind": "point2", "frame_anchors": [[0, 0], [1, 0]],
                                 "tension_limits": {"min": 0, "max": 10}})
    result = line.forward_kinematics([0.4, 0.6], [0.45, 0.0])
    assert result.status == FK.SINGULAR and result.residual <= 1e-12
    assert result.conditioning < 1e-9


def test_bad_input_names_the_argument():
    robot = taut.Robot.load(taut.model_path("ouyang-shang-2016"))
    lengths = robot.cable_lengths([0.5, 0.5, 0.5], np.eye(3))
    with pytest.raises(ValueError, match=r"lengths must have shape \(8,\)"):
        robot.forward_kinematics(lengths[:7], [0.5, 0.5, 0.5])
    with pytest.raises(ValueError, match=r"lengths\[3\] = -0.5"):
        robot.forward_kinematics(np.where(np.arange(8) == 3, -0.5, lengths), [0.5, 0.5, 0.5])
    with pytest.raises(ValueError, match="lengths"):
        robot.forward_kinematics(np.where(np.arange(8) == 3, np.nan, lengths), [0.5, 0.5, 0.5])
    with pytest.raises(ValueError, match="initial_position"):
        robot.forward_kinematics(lengths, [0.5, 0.5])
    with pytest.raises(ValueError, match="initial_orientation is not a rotation"):
        robot.forward_kinematics(lengths, [0.5, 0.5, 0.5], 1.1 * np.eye(3))
    with pytest.raises(ValueError, match="tolerance = -1"):
        robot.forward_kinematics(lengths, [0.5, 0.5, 0.5], tolerance=-1.0)
    for name in ("step_tolerance", "rank_tolerance"):
        with pytest.raises(ValueError, match=f"^{name} = -1.0: must be non-negative"):
            robot.forward_kinematics(lengths, [0.5, 0.5, 0.5], **{name: -1.0})
    start_on_anchor = robot.anchors[0] - robot.attachments[0]
    assert robot.forward_kinematics(lengths, start_on_anchor).status == FK.NO_DIRECTION
