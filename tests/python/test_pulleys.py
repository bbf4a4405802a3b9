"""Pulley kinematics and cable lengths: A = −(∂L/∂pose)ᵀ by finite differences on every shipped
model, with and without pulleys, and the pulley geometry checked against its defining properties
(the tangent point on the circle, the cable tangent there, the centre in the pulley plane), all
computed here with numpy, never read back from the function under test.
"""

import math

import numpy as np
import pytest

import taut
from taut import Robot

SHIPPED = taut.shipped_models()

# Finite differences: central, step H; the acceptance bound on the relative error.
H = 1e-6
RELATIVE_ERROR = 1e-6


def skew(v):
    return np.array([[0.0, -v[2], v[1]], [v[2], 0.0, -v[0]], [-v[1], v[0], 0.0]])


def expm_so3(w):
    """exp([w]×) by Rodrigues' formula."""
    angle = np.linalg.norm(w)
    if angle == 0.0:
        return np.eye(3)
    K = skew(w / angle)
    return np.eye(3) + math.sin(angle) * K + (1 - math.cos(angle)) * K @ K


def random_rotation(rng, spread):
    return expm_so3(rng.normal(size=3) * spread)


def finite_difference_matrix(robot, position, orientation):
    """−(∂L/∂pose)ᵀ by central differences: translations along the axes, then small rotations
    exp([δθ]×)·R about the base axes (spatial) or δθ about z (planar)."""
    position = np.asarray(position, dtype=float)
    columns = []
    for j in range(robot.dim):
        step = np.zeros(robot.dim)
        step[j] = H
        columns.append(-(robot.cable_lengths(position + step, orientation)
                         - robot.cable_lengths(position - step, orientation)) / (2 * H))
    if robot.kind == "spatial":
        R = np.eye(3) if orientation is None else orientation
        for j in range(3):
            step = np.zeros(3)
            step[j] = H
            columns.append(-(robot.cable_lengths(position, expm_so3(step) @ R)
                             - robot.cable_lengths(position, expm_so3(-step) @ R)) / (2 * H))
    elif robot.kind == "planar":
        theta = 0.0 if orientation is None else orientation
        columns.append(-(robot.cable_lengths(position, theta + H) - robot.cable_lengths(position, theta - H)) / (2 * H))
    return np.array(columns)


def assert_gradient(robot, position, orientation):
    A = robot.structure_matrix(position, orientation)
    fd = finite_difference_matrix(robot, position, orientation)
    assert fd.shape == A.shape
    for i in range(robot.n_cables):
        error = np.abs(fd[:, i] - A[:, i]).max() / np.abs(A[:, i]).max()
        assert error <= RELATIVE_ERROR, (robot.name, i, position, error, A[:, i], fd[:, i])


def centre_of(robot):
    home = robot.home_position
    return np.mean(robot.anchors, axis=0) if home is None else home


def random_poses(robot, rng, count):
    """Poses around the model's home (or the anchors' centre): positions within 20 % of the
    anchors' spread, rotations up to about 0.2 rad."""
    centre = centre_of(robot)
    spread = np.ptp(robot.anchors, axis=0)
    for _ in range(count):
        position = centre + rng.uniform(-0.2, 0.2, robot.dim) * spread
        if robot.kind == "spatial":
            orientation = random_rotation(rng, 0.1)
            base = robot.home_orientation
            if base is not None:
                orientation = orientation @ base
        elif robot.kind == "planar":
            orientation = float(rng.uniform(-0.3, 0.3))
        else:
            orientation = None
        yield position, orientation


def with_pulleys(robot, rng, radius_scale=0.02):
    """The robot with a swivelling pulley at every anchor: random axes, radius 2 % of the frame."""
    d = robot.to_dict()
    size = float(np.ptp(robot.anchors, axis=0).max())
    pulleys = []
    for _ in range(robot.n_cables):
        axis = rng.normal(size=robot.dim)
        pulleys.append({"radius": radius_scale * size * rng.uniform(0.5, 1.5), "axis": (axis / np.linalg.norm(axis)).tolist()})
    d["pulleys"] = pulleys
    d["name"] = robot.name + "-pulleys"
    return Robot.from_dict(d)


@pytest.mark.parametrize("name", SHIPPED)
def test_structure_matrix_is_minus_the_gradient_of_the_cable_lengths(name, rng):
    robot = Robot.load(taut.model_path(name))
    for position, orientation in random_poses(robot, rng, 10):
        assert_gradient(robot, position, orientation)


@pytest.mark.parametrize("name", SHIPPED)
def test_gradient_holds_with_pulleys_on_every_cable(name, rng):
    base = Robot.load(taut.model_path(name))
    for _ in range(3):
        robot = with_pulleys(base, rng)
        for position, orientation in random_poses(robot, rng, 5):
            assert_gradient(robot, position, orientation)


def test_without_pulleys_lengths_are_the_anchor_distances(rng):
    robot = Robot.load(taut.model_path("ouyang-shang-2016"))
    for position, R in random_poses(robot, rng, 5):
        expected = np.linalg.norm(robot.anchors - (position + robot.attachments @ R.T), axis=1)
        runs = robot.cable_runs(position, R)
        np.testing.assert_allclose(runs.lengths, expected, rtol=1e-15)
        np.testing.assert_array_equal(runs.exit_points, robot.anchors)
        assert np.all(runs.wrap_angles == 0.0) and np.all(np.isnan(runs.swivel_angles))


def pulley_robot(axis, radius=0.1, zero_direction=None):
    """One cable over a pulley entering at the origin, three plain ones to make a point3 robot."""
    pulley = {"radius": radius, "axis": axis}
    if zero_direction is not None:
        pulley["zero_direction"] = zero_direction
    return Robot.from_dict({
        "name": "one-pulley", "kind": "point3",
        "frame_anchors": [[0, 0, 0], [2, 0, 0], [0, 2, 0], [0, 0, 2]],
        "pulleys": [pulley, None, None, None],
        "tension_limits": {"min": 0, "max": 100},
    })


def check_pulley_geometry(robot, B, i=0):
    """The defining properties of the tangent point, from numpy."""
    runs = robot.cable_runs(B)
    pulley = robot.pulleys[i]
    F = robot.anchors[i]
    v = np.asarray(pulley["axis"])
    rho = pulley["radius"]
    C, P = runs.centers[i], runs.exit_points[i]
    assert np.linalg.norm(C - F) == pytest.approx(rho, rel=1e-12)
    assert abs(np.dot(C - F, v)) < 1e-12                      # F − C ⊥ v: the cable enters tangentially along v
    assert np.linalg.norm(P - C) == pytest.approx(rho, rel=1e-12)  # P on the circle
    assert abs(np.dot(P - C, B - P)) < 1e-12                  # the free cable is tangent at P
    normal = np.cross(v, C - F)
    assert abs(np.dot(normal, P - C)) < 1e-12 and abs(np.dot(normal, B - C)) < 1e-12  # one plane
    u = (P - B) / np.linalg.norm(P - B)
    np.testing.assert_allclose(runs.directions[i], u, atol=1e-14)
    # the wrap angle: the arc from F to P in the direction of travel (along v at F)
    e = (C - F) / rho
    phi = math.atan2(np.dot(P - C, v), -np.dot(P - C, e)) % (2 * math.pi)
    assert runs.wrap_angles[i] == pytest.approx(phi, abs=1e-12)
    # the cable leaves P towards B, continuing the direction of travel around the circle
    travel = math.sin(phi) * e + math.cos(phi) * v
    assert np.dot(travel, -u) == pytest.approx(1.0, abs=1e-12)
    assert runs.lengths[i] == pytest.approx(rho * phi + np.linalg.norm(B - P), rel=1e-14)
    return runs


def test_quarter_turn_pulley_by_hand():
    # entering at the origin going up (+z), radius 0.1; platform far out along +x at the pulley's
    # height: centre (0.1, 0, 0), the cable leaves at the top of the circle after a quarter turn.
    robot = pulley_robot([0, 0, 1])
    B = np.array([5.0, 0.0, 0.1])
    runs = check_pulley_geometry(robot, B)
    np.testing.assert_allclose(runs.centers[0], [0.1, 0.0, 0.0], atol=1e-15)
    np.testing.assert_allclose(runs.exit_points[0], [0.1, 0.0, 0.1], atol=1e-15)
    assert runs.wrap_angles[0] == pytest.approx(math.pi / 2, abs=1e-15)
    assert runs.lengths[0] == pytest.approx(0.1 * math.pi / 2 + 4.9, abs=1e-14)
    assert runs.swivel_angles[0] == pytest.approx(0.0, abs=1e-15)  # default zero direction: +x


@pytest.mark.parametrize("B", [[3.0, 1.0, 2.0], [0.5, -0.3, -2.0], [0.02, 0.4, -0.05], [-1.0, -1.0, 0.3]])
def test_pulley_tangent_point_and_wrap(B):
    robot = pulley_robot([0, 0, 1], radius=0.15)
    check_pulley_geometry(robot, np.asarray(B))


def test_wrap_beyond_half_a_turn_keeps_the_gradient():
    # the platform below and behind the pulley, against the entry direction: wrap > π, where
    # CASPR's unsigned angle would be wrong; the directed one keeps A = −∂L/∂p
    robot = pulley_robot([0, 0, 1], radius=0.2)
    B = np.array([0.1, 0.05, -1.5])
    runs = check_pulley_geometry(robot, B)
    assert runs.wrap_angles[0] > math.pi
    assert_gradient(robot, B, None)


def test_swivel_angle_follows_the_platform_about_the_axis():
    robot = pulley_robot([0, 0, 1], zero_direction=[1, 0, 0])
    for angle in (-2.5, -1.0, 0.0, 0.7, 2.0, 3.0):
        B = np.array([2 * math.cos(angle), 2 * math.sin(angle), 0.5])
        assert robot.cable_runs(B).swivel_angles[0] == pytest.approx(angle, abs=1e-13)


def test_pulley_matches_caspr_closed_form():
    # CASPR's BaseRotatingPulleyAttachment.ComputePulleyLeavingLocation, re-derived with numpy:
    # n = v × (B − F), C = F + ρ·unit(n × v), k = ρ/|B − C|, P = C + k²(B − C) − k√(1−k²)·(n̂ × (B − C)),
    # arc = ρ·acos(unit(F − C)·unit(P − C)) (valid up to half a turn)
    rng = np.random.default_rng(4)
    for _ in range(20):
        v = rng.normal(size=3)
        v /= np.linalg.norm(v)
        robot = pulley_robot(v.tolist(), radius=0.08)
        B = rng.normal(size=3) * 1.5
        F = np.zeros(3)
        n = np.cross(v, B - F)
        n_hat = n / np.linalg.norm(n)
        fc = np.cross(n, v)
        C = F + 0.08 * fc / np.linalg.norm(fc)
        k = 0.08 / np.linalg.norm(B - C)
        P = C + k * k * (B - C) - k * math.sqrt(1 - k * k) * np.cross(n_hat, B - C)
        runs = robot.cable_runs(B)
        np.testing.assert_allclose(runs.exit_points[0], P, atol=1e-13)
        if runs.wrap_angles[0] <= math.pi:
            cos_arc = np.dot((F - C) / 0.08, (P - C) / 0.08)
            arc = 0.08 * math.acos(max(-1.0, min(1.0, cos_arc)))
            assert runs.lengths[0] == pytest.approx(arc + np.linalg.norm(B - P), rel=1e-9)


def test_planar_robot_with_pulleys():
    robot = Robot.load(taut.model_path("planar-5"))
    d = robot.to_dict()
    d["pulleys"] = [{"radius": 0.05, "axis": [0.0, -1.0]}, None, {"radius": 0.03, "axis": [1.0, 0.0]}, None,
                    {"radius": 0.04, "axis": [0.6, 0.8]}]
    robot = Robot.from_dict(d)
    for position, theta in random_poses(robot, np.random.default_rng(3), 10):
        assert_gradient(robot, position, theta)
        runs = robot.cable_runs(position, theta)
        assert runs.exit_points.shape == (5, 2) and runs.directions.shape == (5, 2)


def test_degenerate_pulley_pose_is_an_error_naming_the_cable():
    robot = pulley_robot([0, 0, 1], radius=0.1)
    with pytest.raises(ValueError, match=r"cable 1 \(index 0\) has no direction .*swivel axis"):
        robot.structure_matrix([0.0, 0.0, 1.0])   # on the swivel axis
    with pytest.raises(ValueError, match=r"cable 1 \(index 0\) has no direction"):
        robot.cable_lengths([0.15, 0.0, 0.01])    # inside the pulley's circle
    with pytest.raises(ValueError, match=r"pose 1 .*cable 1 \(index 0\) has no direction|cable 1 \(index 0\) has no direction at pose 1"):
        robot.structure_matrices([[1.0, 1.0, 1.0], [0.0, 0.0, 1.0]])


# --- the robot file: pulleys, home pose, provenance ------------------------------------------------

def base_dict():
    return Robot.load(taut.model_path("ipanema-1")).to_dict()


@pytest.mark.parametrize("pulleys, message", [
    ([{"radius": 0.1, "axis": [0, 0, 1]}] * 7, r"pulleys = .*: must be a list of 8 entries"),
    ([{"radius": -0.1, "axis": [0, 0, 1]}] + [None] * 7, r"pulleys\[0\]\.radius = -0\.1: must be positive"),
    ([None, {"radius": 0.1, "axis": [0, 0, 0]}] + [None] * 6, r"pulleys\[1\]\.axis = \[0\.0, 0\.0, 0\.0\]: the swivel axis"),
    ([None, None, {"radius": 0.1, "axis": [0, 1]}] + [None] * 5, r"pulleys\[2\]\.axis = \[0, 1\]: must be a list of 3 numbers"),
    ([{"radius": "big", "axis": [0, 0, 1]}] + [None] * 7, r"pulleys\[0\]\.radius = 'big': not a number"),
    ([{"radius": 0.1, "axis": [0, 0, 1], "zero_direction": [0, 0, 2]}] + [None] * 7,
     r"pulleys\[0\]\.zero_direction = \[0\.0, 0\.0, 2\.0\]: must not be parallel to the axis"),
    ([{"radius": 0.1, "axes": [0, 0, 1]}] + [None] * 7, r"unknown key 'pulleys\[0\]\.axes' \(did you mean 'axis'\?\)"),
    ([{"axis": [0, 0, 1]}] + [None] * 7, r"missing key 'pulleys\[0\]\.radius'"),
])
def test_pulley_errors_name_the_field_and_value(pulleys, message):
    d = base_dict()
    d["pulleys"] = pulleys
    with pytest.raises(taut.RobotFileError, match=message):
        Robot.from_dict(d)


def test_home_pose_and_provenance_errors():
    d = base_dict()
    d["home_pose"] = {"position": [0, 0]}
    with pytest.raises(taut.RobotFileError, match=r"home_pose\.position = \[0, 0\]: must be a list of 3 numbers"):
        Robot.from_dict(d)
    d["home_pose"] = {"position": [0, 0, 1], "orientation": [0, "x", 0]}
    with pytest.raises(taut.RobotFileError, match=r"home_pose\.orientation\[1\] = 'x': not a number"):
        Robot.from_dict(d)
    d["home_pose"] = {"position": [0, 0, 1]}
    d["provenance"] = {"project": "CASPR", "commit": 123}
    with pytest.raises(taut.RobotFileError, match=r"provenance\.commit = 123: must be a string"):
        Robot.from_dict(d)
    d["provenance"] = {"projet": "CASPR"}
    with pytest.raises(taut.RobotFileError, match=r"unknown key 'provenance\.projet' \(did you mean 'project'\?\)"):
        Robot.from_dict(d)


def test_file_with_pulleys_round_trips_and_old_files_load(tmp_path):
    d = Robot.load(taut.model_path("ouyang-shang-2016")).to_dict()
    assert "pulleys" not in d and "home_pose" not in d and "provenance" not in d  # a file of before, unchanged
    d = base_dict()
    d["pulleys"] = [None, {"radius": 0.045, "axis": [0, 0, 2]}] + [None] * 6
    d["home_pose"] = {"position": [0.0, 0.0, 1.0], "orientation": [0.1, 0.0, 0.0]}
    d["provenance"] = {"project": "CASPR", "files": ["a.xml", "b.xml"], "commit": "0123abc"}
    robot = Robot.from_dict(d)
    assert robot.has_pulleys and robot.pulleys[0] is None
    assert robot.pulleys[1] == {"radius": 0.045, "axis": [0.0, 0.0, 1.0], "zero_direction": [1.0, 0.0, 0.0]}
    assert robot.to_dict()["pulleys"][1] == {"radius": 0.045, "axis": [0.0, 0.0, 2.0]}  # as written
    np.testing.assert_allclose(robot.home_orientation, taut.rotation_zyx(0.1, 0.0, 0.0))
    path = tmp_path / "robot.yaml"
    import yaml
    path.write_text(yaml.safe_dump(robot.to_dict(), sort_keys=False))
    again = Robot.load(path)
    assert again == robot
    np.testing.assert_array_equal(again.structure_matrix([0.1, 0.2, 0.9]), robot.structure_matrix([0.1, 0.2, 0.9]))
    # the pulley changes cable 1 only
    plain = Robot.from_dict(base_dict())
    A, B = robot.structure_matrix([0.1, 0.2, 0.9]), plain.structure_matrix([0.1, 0.2, 0.9])
    assert np.abs(A[:, 1] - B[:, 1]).max() > 1e-3
    np.testing.assert_array_equal(np.delete(A, 1, axis=1), np.delete(B, 1, axis=1))


def test_attachments_measured_from_the_centre_of_mass():
    d = Robot.load(taut.model_path("ipanema-2")).to_dict()  # centre of mass (0, 0, 0.5)
    shifted = dict(d, attachment_reference="center_of_mass",
                   platform_attachments=(np.array(d["platform_attachments"]) - [0.0, 0.0, 0.5]).tolist())
    robot, same = Robot.from_dict(d), Robot.from_dict(shifted)
    np.testing.assert_allclose(same.attachments, robot.attachments, atol=1e-15)
    np.testing.assert_allclose(same.structure_matrix([0.3, -0.2, 3.0]), robot.structure_matrix([0.3, -0.2, 3.0]), atol=1e-15)
    assert Robot.from_dict(same.to_dict()) == same and same.to_dict()["attachment_reference"] == "center_of_mass"
    assert "attachment_reference" not in robot.to_dict()
    with pytest.raises(taut.RobotFileError, match=r"attachment_reference = 'com': must be one of reference_point, center_of_mass"):
        Robot.from_dict(dict(d, attachment_reference="com"))
