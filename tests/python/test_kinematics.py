"""Kinematics: rotation matrices, Euler angles, structure matrices and wrenches.

Every expected value is computed here, independently of taut (numpy from the definitions, or by
hand), never read back from the function under test.
"""

import math

import numpy as np
import pytest

import taut
from taut.kinematics import ROTATION_TOLERANCE, check_rotation, euler_zyx, rotation_zyx

RNG = np.random.default_rng(20160231)


def paper_matrix(a, b, g):
    """The matrix printed in Ouyang & Shang (2016), section 2, typed in entry by entry."""
    ca, sa, cb, sb, cg, sg = math.cos(a), math.sin(a), math.cos(b), math.sin(b), math.cos(g), math.sin(g)
    return np.array(
        [
            [ca * cb, -sa * cg + ca * sb * sg, sa * sg + ca * sb * cg],
            [sa * cb, ca * cg + sa * sb * sg, -ca * sg + sa * sb * cg],
            [-sb, cb * sg, cb * cg],
        ]
    )


def rx(t):
    return np.array([[1, 0, 0], [0, math.cos(t), -math.sin(t)], [0, math.sin(t), math.cos(t)]])


def ry(t):
    return np.array([[math.cos(t), 0, math.sin(t)], [0, 1, 0], [-math.sin(t), 0, math.cos(t)]])


def rz(t):
    return np.array([[math.cos(t), -math.sin(t), 0], [math.sin(t), math.cos(t), 0], [0, 0, 1]])


def random_angles(k):
    return np.column_stack(
        [RNG.uniform(-math.pi, math.pi, k), RNG.uniform(-math.pi / 2, math.pi / 2, k), RNG.uniform(-math.pi, math.pi, k)]
    )


# --- rotation_zyx ----------------------------------------------------------------------------------

@pytest.mark.parametrize("angles", [(0.0, 0.0, 0.0), tuple(np.radians([2, 3, 1])), (1.0, -0.5, 2.5), *random_angles(20)])
def test_rotation_zyx_is_the_papers_matrix(angles):
    R = rotation_zyx(*angles)
    assert R.shape == (3, 3) and R.dtype == np.float64
    expected = paper_matrix(*angles)
    for i in range(3):
        for j in range(3):
            assert R[i, j] == pytest.approx(expected[i, j], abs=1e-15), (i, j)


@pytest.mark.parametrize("angles", random_angles(20))
def test_rotation_zyx_is_rz_ry_rx(angles):
    a, b, g = angles
    np.testing.assert_allclose(rotation_zyx(a, b, g), rz(a) @ ry(b) @ rx(g), atol=1e-15)


def test_rotation_zyx_elementary_rotations():
    t = 0.3
    np.testing.assert_allclose(rotation_zyx(t, 0, 0), rz(t), atol=1e-16)
    np.testing.assert_allclose(rotation_zyx(0, t, 0), ry(t), atol=1e-16)
    np.testing.assert_allclose(rotation_zyx(0, 0, t), rx(t), atol=1e-16)
    # a quarter turn about z takes x to y
    np.testing.assert_allclose(rotation_zyx(math.pi / 2, 0, 0) @ [1, 0, 0], [0, 1, 0], atol=1e-16)


@pytest.mark.parametrize("angles", random_angles(20))
def test_rotation_zyx_is_a_rotation(angles):
    R = rotation_zyx(*angles)
    np.testing.assert_allclose(R.T @ R, np.eye(3), atol=1e-15)
    assert np.linalg.det(R) == pytest.approx(1.0, abs=1e-14)


def test_rotation_zyx_accepts_ints_and_numpy_scalars():
    np.testing.assert_allclose(rotation_zyx(1, np.float32(0.5), np.float64(0.25)), paper_matrix(1, float(np.float32(0.5)), 0.25), atol=1e-15)


@pytest.mark.parametrize(
    "args, error, words",
    [
        (("0.1", 0, 0), TypeError, "alpha"),
        ((0, None, 0), TypeError, "beta"),
        ((0, 0, True), TypeError, "gamma"),
        ((0, 0, [0.1]), TypeError, "gamma"),
        ((math.nan, 0, 0), ValueError, "alpha is nan"),
        ((0, math.inf, 0), ValueError, "beta is inf"),
    ],
)
def test_rotation_zyx_bad_arguments(args, error, words):
    with pytest.raises(error, match=words):
        rotation_zyx(*args)


# --- euler_zyx -------------------------------------------------------------------------------------

@pytest.mark.parametrize("angles", random_angles(50))
def test_euler_zyx_round_trip(angles):
    a, b, g = euler_zyx(rz(angles[0]) @ ry(angles[1]) @ rx(angles[2]))
    np.testing.assert_allclose([a, b, g], angles, atol=1e-12)


@pytest.mark.parametrize("angles", random_angles(20))
def test_euler_zyx_ranges_and_rebuild(angles):
    # any rotation, also one built from angles outside the ranges, comes back in range and rebuilds R
    a0, b0, g0 = angles + RNG.uniform(-7, 7, 3)
    R = rz(a0) @ ry(b0) @ rx(g0)
    a, b, g = euler_zyx(R)
    assert -math.pi < a <= math.pi and -math.pi / 2 <= b <= math.pi / 2 and -math.pi < g <= math.pi
    np.testing.assert_allclose(rz(a) @ ry(b) @ rx(g), R, atol=1e-13)


@pytest.mark.parametrize("beta", [math.pi / 2, -math.pi / 2])
@pytest.mark.parametrize("alpha, gamma", [(0.3, 0.0), (0.3, 0.7), (-2.0, 1.1), (3.0, -3.0)])
def test_euler_zyx_gimbal_lock_convention(alpha, beta, gamma):
    R = rz(alpha) @ ry(beta) @ rx(gamma)
    a, b, g = euler_zyx(R)
    assert g == 0.0
    assert b == pytest.approx(beta, abs=1e-15)
    # only alpha - gamma (beta = +pi/2) or alpha + gamma (beta = -pi/2) is defined; gamma = 0 takes it all
    combined = alpha - gamma if beta > 0 else alpha + gamma
    assert math.remainder(a - combined, 2 * math.pi) == pytest.approx(0.0, abs=1e-12)
    np.testing.assert_allclose(rz(a) @ ry(b) @ rx(g), R, atol=1e-14)


@pytest.mark.parametrize("offset", [1e-13, 1e-10, 1e-7, 1e-4])
def test_euler_zyx_near_gimbal_lock_rebuilds(offset):
    for sign in (1, -1):
        R = rz(0.4) @ ry(sign * (math.pi / 2 - offset)) @ rx(-1.2)
        a, b, g = euler_zyx(R)
        np.testing.assert_allclose(rz(a) @ ry(b) @ rx(g), R, atol=1e-13)


def test_euler_zyx_half_open_range():
    assert euler_zyx(rz(math.pi)) == pytest.approx((math.pi, 0.0, 0.0), abs=1e-15)
    assert euler_zyx(rz(math.pi))[0] > 0
    assert euler_zyx(rx(math.pi))[2] > 0


# --- rotation checks -------------------------------------------------------------------------------

def test_check_rotation_accepts_rotations():
    R = rz(0.2) @ ry(0.1) @ rx(-0.3)
    np.testing.assert_array_equal(check_rotation(R), R)
    stack = np.stack([R, np.eye(3)])
    np.testing.assert_array_equal(check_rotation(stack), stack)
    # within tolerance
    check_rotation(R + 0.1 * ROTATION_TOLERANCE)


@pytest.mark.parametrize(
    "R, error, words",
    [
        (np.eye(2), ValueError, r"orientation must be a \(3, 3\) rotation matrix.*\(2, 2\)"),
        (np.eye(3).ravel(), ValueError, r"orientation must be a \(3, 3\).*\(9,\)"),
        (np.where(np.eye(3) == 1, np.nan, 0.0), ValueError, r"orientation\[0, 0\] is nan"),
        ([["a", 0, 0], [0, 1, 0], [0, 0, 1]], TypeError, "orientation"),
        (2 * np.eye(3), ValueError, r"orientation is not a rotation matrix: it is not orthonormal, max \|RᵀR − I\| = 3"),
        (np.eye(3) + 1e-7, ValueError, "orientation is not a rotation matrix: it is not orthonormal"),
        (np.diag([1.0, 1.0, -1.0]), ValueError, "orientation is not a rotation matrix: its determinant is -1"),
        (-np.eye(3), ValueError, "determinant is -1.*reflection"),
    ],
)
def test_check_rotation_rejects(R, error, words):
    with pytest.raises(error, match=words):
        check_rotation(R)


def test_check_rotation_names_the_bad_matrix_of_a_stack():
    stack = np.stack([np.eye(3), np.eye(3), np.diag([1.0, -1.0, 1.0])])
    with pytest.raises(ValueError, match=r"orientations\[2\] is not a rotation matrix"):
        check_rotation(stack, "orientations")


def test_euler_zyx_rejects_non_rotations():
    with pytest.raises(ValueError, match="R is not a rotation matrix"):
        euler_zyx(np.diag([1.0, 1.0, 2.0]))
    with pytest.raises(ValueError, match="R must be one"):
        euler_zyx(np.stack([np.eye(3)] * 2))


# --- structure matrices ----------------------------------------------------------------------------

def expected_columns(kind, anchors, attachments, p, R):
    """Structure matrix from the definitions, in numpy: column i is [u; r × u] (spatial),
    [u_x, u_y, (r × u)_z] (planar) or [u] (points), u from attachment to anchor."""
    dim = anchors.shape[1]
    b = np.zeros((len(anchors), 3)); b[:, :dim] = anchors
    a = np.zeros((len(anchors), 3)); a[:, :dim] = attachments
    p3 = np.zeros(3); p3[:dim] = p
    cols = []
    for bi, ai in zip(b, a):
        r = R @ ai
        d = bi - p3 - r
        u = d / np.linalg.norm(d)
        m = np.cross(r, u)
        if kind == "spatial":
            cols.append(np.concatenate([u, m]))
        elif kind == "planar":
            cols.append([u[0], u[1], m[2]])
        elif kind == "point2":
            cols.append(u[:2])
        else:
            cols.append(u)
    return np.array(cols).T


def random_robot(kind, m):
    dim = 3 if kind in ("spatial", "point3") else 2
    d = {
        "name": f"random-{kind}",
        "kind": kind,
        "frame_anchors": RNG.uniform(-2, 2, (m, dim)).tolist(),
        "tension_limits": {"min": 0.0, "max": 100.0},
        "mass": 1.5,
    }
    if kind in ("spatial", "planar"):
        d["platform_attachments"] = RNG.uniform(-0.3, 0.3, (m, dim)).tolist()
    return taut.Robot.from_dict(d)


def random_pose(robot):
    p = RNG.uniform(-0.5, 0.5, robot.dim)
    if robot.kind == "spatial":
        angles = random_angles(1)[0]
        R = rz(angles[0]) @ ry(angles[1]) @ rx(angles[2])
        return p, R, R
    if robot.kind == "planar":
        t = RNG.uniform(-math.pi, math.pi)
        return p, t, rz(t)
    return p, None, np.eye(3)


KIND_SIZES = [("spatial", 8), ("spatial", 6), ("spatial", 16), ("planar", 5), ("planar", 4), ("point2", 4), ("point2", 3), ("point3", 5)]


@pytest.mark.parametrize("kind, m", KIND_SIZES)
def test_structure_matrix_against_numpy(kind, m):
    robot = random_robot(kind, m)
    n = {"spatial": 6, "planar": 3, "point2": 2, "point3": 3}[kind]
    for _ in range(10):
        p, orientation, R = random_pose(robot)
        A = robot.structure_matrix(p, orientation)
        assert A.shape == (n, m) and A.dtype == np.float64
        np.testing.assert_allclose(A, expected_columns(kind, robot.anchors, robot.attachments, p, R), atol=1e-14)
        # the force part of every column is a unit vector
        np.testing.assert_allclose(np.linalg.norm(A[: robot.dim], axis=0), 1.0, atol=1e-14)


def exit_points(robot, p, R):
    """Where each cable leaves the frame: its anchor, or with a pulley the tangent point of the
    closed form CASPR, WireX and cdpyr share (BRIEF §7), written out here with numpy."""
    dim = robot.dim
    points = robot.anchors.copy()
    if not robot.has_pulleys:
        return points
    pad = np.zeros(3 - dim)
    for i, pulley in enumerate(robot.pulleys):
        if pulley is None:
            continue
        F = np.concatenate([robot.anchors[i], pad])
        v = np.concatenate([pulley["axis"], pad])
        B = np.concatenate([p, pad]) + R @ np.concatenate([robot.attachments[i], pad])
        n = np.cross(v, B - F)
        n_hat = n / np.linalg.norm(n)
        e = np.cross(n, v)
        C = F + pulley["radius"] * e / np.linalg.norm(e)
        k = pulley["radius"] / np.linalg.norm(B - C)
        P = C + k * k * (B - C) - k * math.sqrt(1 - k * k) * np.cross(n_hat, B - C)
        points[i] = P[:dim]
    return points


@pytest.mark.parametrize("name", taut.shipped_models())
def test_structure_matrix_of_shipped_models_against_numpy(name):
    robot = taut.Robot.load(taut.model_path(name))
    for _ in range(5):
        p, orientation, R = random_pose(robot)
        centre = 0.5 * (robot.anchors.min(axis=0) + robot.anchors.max(axis=0))
        p = centre + 0.2 * p
        np.testing.assert_allclose(
            robot.structure_matrix(p, orientation),
            expected_columns(robot.kind, exit_points(robot, p, R), robot.attachments, p, R),
            atol=1e-13,
        )


def test_structure_matrix_hand_example():
    # one cable from the platform point (1, 0, 0) (platform frame) to the anchor (1, 2, 0), platform
    # at the origin turned a quarter turn about z: r = (0, 1, 0), u = (1, 1, 0)/√2, r × u = (0, 0, −1/√2)
    d = {
        "name": "hand",
        "kind": "spatial",
        "frame_anchors": [[1, 2, 0], [5, 5, 5], [-5, 5, 5], [5, -5, 5], [-5, -5, 5], [0, 0, -5]],
        "platform_attachments": [[1, 0, 0], [0.1, 0, 0], [0, 0.1, 0], [0, 0, 0.1], [0.1, 0.1, 0], [0, 0.1, 0.1]],
        "tension_limits": {"min": 0, "max": 1},
    }
    A = taut.Robot.from_dict(d).structure_matrix([0, 0, 0], rz(math.pi / 2))
    s = 1 / math.sqrt(2)
    np.testing.assert_allclose(A[:, 0], [s, s, 0, 0, 0, -s], atol=1e-15)


@pytest.mark.parametrize("kind, m", KIND_SIZES)
def test_structure_matrices_batch_against_numpy(kind, m):
    robot = random_robot(kind, m)
    poses = [random_pose(robot) for _ in range(7)]
    P = np.array([p for p, _, _ in poses])
    Rs = [R for _, _, R in poses]
    expected = np.array([expected_columns(kind, robot.anchors, robot.attachments, p, R) for p, R in zip(P, Rs)])
    if kind == "spatial":
        orientations = np.array([o for _, o, _ in poses])
    elif kind == "planar":
        orientations = np.array([o for _, o, _ in poses])
    else:
        orientations = None
    np.testing.assert_allclose(robot.structure_matrices(P, orientations), expected, atol=1e-14)
    # one orientation for every pose, and None
    if kind in ("spatial", "planar"):
        one, R0 = poses[0][1], poses[0][2]
        same = np.array([expected_columns(kind, robot.anchors, robot.attachments, p, R0) for p in P])
        np.testing.assert_allclose(robot.structure_matrices(P, one), same, atol=1e-14)
    ident = np.array([expected_columns(kind, robot.anchors, robot.attachments, p, np.eye(3)) for p in P])
    np.testing.assert_allclose(robot.structure_matrices(P), ident, atol=1e-14)


def test_structure_matrices_empty_batch():
    robot = random_robot("spatial", 8)
    assert robot.structure_matrices(np.zeros((0, 3))).shape == (0, 6, 8)


def test_structure_matrix_zero_length_cable():
    robot = random_robot("spatial", 8)
    R = rz(0.3) @ ry(-0.2) @ rx(0.1)
    # put cable 3's attachment exactly on its anchor: p = b_3 − R·r_3^p
    p = robot.anchors[3] - R @ robot.attachments[3]
    with pytest.raises(ValueError, match=r"cable 4 \(index 3\) has zero length at position .*: the platform attachment coincides with the frame anchor"):
        robot.structure_matrix(p, R)
    P = np.stack([p + 0.5, p, p - 0.5])
    with pytest.raises(ValueError, match=r"cable 4 \(index 3\) has zero length at pose 1 \(position"):
        robot.structure_matrices(P, R)


@pytest.mark.parametrize("kind", ["point2", "point3", "planar"])
def test_structure_matrix_zero_length_cable_other_kinds(kind):
    robot = random_robot(kind, 5)
    if kind == "planar":
        p = robot.anchors[2] - (rz(0.7) @ np.append(robot.attachments[2], 0.0))[:2]
        args = (p, 0.7)
    else:
        args = (robot.anchors[2],)
    with pytest.raises(ValueError, match=r"cable 3 \(index 2\) has zero length"):
        robot.structure_matrix(*args)


@pytest.mark.parametrize(
    "kind, position, orientation, error, words",
    [
        ("spatial", [0, 0], None, ValueError, r"position must have shape \(3,\)"),
        ("spatial", [0, 0, np.nan], None, ValueError, r"position\[2\] is nan"),
        ("spatial", ["a", 0, 0], None, TypeError, "position"),
        ("spatial", [0, 0, 0], np.diag([1.0, 1.0, -1.0]), ValueError, "orientation is not a rotation matrix"),
        ("spatial", [0, 0, 0], 0.3, ValueError, "orientation must be a"),
        ("planar", [0, 0, 0], None, ValueError, r"position must have shape \(2,\)"),
        ("planar", [0, 0], np.eye(3), TypeError, "orientation must be a real number"),
        ("planar", [0, 0], math.nan, ValueError, "orientation is nan"),
        ("point2", [0, 0], 0.0, ValueError, "orientation must be None for a point mass"),
        ("point3", [0, 0, 0], np.eye(3), ValueError, "orientation must be None for a point mass"),
    ],
)
def test_structure_matrix_bad_arguments(kind, position, orientation, error, words):
    robot = random_robot(kind, 8)
    with pytest.raises(error, match=words):
        robot.structure_matrix(position, orientation)


@pytest.mark.parametrize(
    "kind, positions, orientations, words",
    [
        ("spatial", np.zeros(3), None, r"positions must have shape \(k, 3\)"),
        ("spatial", np.zeros((4, 2)), None, r"positions must have shape \(k, 3\)"),
        ("spatial", np.zeros((4, 3)), np.stack([np.eye(3)] * 3), "3 rotation matrices for 4 positions"),
        ("spatial", np.zeros((2, 3)), np.stack([np.eye(3), 2 * np.eye(3)]), r"orientations\[1\] is not a rotation"),
        ("planar", np.zeros((4, 2)), np.zeros(3), "3 angles for 4 positions"),
        ("planar", np.zeros((4, 2)), np.zeros((4, 1)), "orientations must have 1 dimension"),
        ("point2", np.zeros((4, 2)), np.zeros(4), "orientations must be None"),
    ],
)
def test_structure_matrices_bad_arguments(kind, positions, orientations, words):
    robot = random_robot(kind, 8)
    with pytest.raises(ValueError, match=words):
        robot.structure_matrices(positions, orientations)


# --- wrenches --------------------------------------------------------------------------------------

def spatial_robot(**extra):
    d = {
        "name": "w",
        "kind": "spatial",
        "frame_anchors": [[5, 5, 5], [-5, 5, 5], [5, -5, 5], [-5, -5, 5], [5, 5, -5], [-5, 5, -5], [5, -5, -5], [-5, -5, -5]],
        "platform_attachments": [[0.1, 0.1, 0.1], [-0.1, 0.1, 0.1], [0.1, -0.1, 0.1], [-0.1, -0.1, 0.1],
                                 [0.1, 0.1, -0.1], [-0.1, 0.1, -0.1], [0.1, -0.1, -0.1], [-0.1, -0.1, -0.1]],
        "tension_limits": {"min": 0, "max": 100},
    }
    d.update(extra)
    return taut.Robot.from_dict(d)


def planar_robot(**extra):
    d = {
        "name": "w",
        "kind": "planar",
        "frame_anchors": [[0, 0], [2, 0], [2, 1.5], [1, 1.5], [0, 1.5]],
        "platform_attachments": [[0.15, -0.1], [-0.15, -0.1], [0.15, 0.1], [0, 0.1], [-0.15, 0.1]],
        "tension_limits": {"min": 0, "max": 100},
    }
    d.update(extra)
    return taut.Robot.from_dict(d)


def test_wrench_spatial_with_offset_centre_of_mass_by_hand():
    robot = spatial_robot(mass=2.0, center_of_mass=[0.1, 0.0, 0.05])
    # quarter turn about z: R·c = (0, 0.1, 0.05); weight W = (0, 0, −19.62) N
    # (R·c) × W = (0.1·(−19.62) − 0.05·0, 0.05·0 − 0·(−19.62), 0·0 − 0.1·0) = (−1.962, 0, 0)
    w = robot.wrench(force=[1, 2, 3], moment=[0.1, 0.2, 0.3], orientation=rz(math.pi / 2))
    np.testing.assert_allclose(w, [-1.0, -2.0, -(3 - 19.62), -(0.1 - 1.962), -0.2, -0.3], atol=1e-12)
    # identity: R·c = (0.1, 0, 0.05); (R·c) × W = (0·(−19.62) − 0.05·0, 0.05·0 − 0.1·(−19.62), 0) = (0, 1.962, 0)
    w = robot.wrench(orientation=np.eye(3))
    np.testing.assert_allclose(w, [0, 0, 19.62, 0, -1.962, 0], atol=1e-12)


def test_wrench_spatial_tilted_against_numpy():
    robot = spatial_robot(mass=3.0, center_of_mass=[0.02, -0.03, 0.05], gravity=[0.5, 0.0, -9.8])
    R = rz(0.4) @ ry(-0.3) @ rx(0.2)
    F, M = np.array([1.0, -2.0, 0.5]), np.array([0.3, 0.1, -0.2])
    weight = 3.0 * np.array([0.5, 0.0, -9.8])
    expected = -np.concatenate([F + weight, M + np.cross(R @ [0.02, -0.03, 0.05], weight)])
    np.testing.assert_allclose(robot.wrench(F, M, orientation=R), expected, atol=1e-12)


def test_wrench_planar_by_hand():
    robot = planar_robot(mass=2.0, center_of_mass=[0.1, 0.0])
    # theta = 0: R·c = (0.1, 0), W = (0, −19.62): (R·c × W)_z = 0.1·(−19.62) − 0·0 = −1.962
    np.testing.assert_allclose(robot.wrench([1.0, 2.0], 0.5, orientation=0.0), [-1.0, -(2 - 19.62), -(0.5 - 1.962)], atol=1e-12)
    # theta = 90°: R·c = (0, 0.1), parallel to W: no moment
    np.testing.assert_allclose(robot.wrench(orientation=math.pi / 2), [0.0, 19.62, 0.0], atol=1e-12)
    # theta = 180°: R·c = (−0.1, 0): +1.962
    np.testing.assert_allclose(robot.wrench(orientation=math.pi), [0.0, 19.62, -1.962], atol=1e-12)


def test_wrench_point_masses_by_hand():
    p2 = taut.Robot.from_dict({"name": "p", "kind": "point2", "frame_anchors": [[0, 0], [1, 0], [1, 1], [0, 1]],
                               "tension_limits": {"min": 0, "max": 10}, "mass": 0.5})
    np.testing.assert_allclose(p2.wrench([1.0, 1.0]), [-1.0, -(1.0 - 4.905)], atol=1e-12)
    p3 = taut.Robot.from_dict({"name": "p", "kind": "point3", "frame_anchors": [[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]],
                               "tension_limits": {"min": 0, "max": 10}, "mass": 2.0})
    np.testing.assert_allclose(p3.wrench(), [0.0, 0.0, 19.62], atol=1e-12)
    with pytest.raises(ValueError, match="moment must be None for a point mass"):
        p3.wrench(moment=[0, 0, 1])
    with pytest.raises(ValueError, match="orientation must be None for a point mass"):
        p2.wrench(orientation=0.0)


def test_wrench_gravity_switch_and_no_mass():
    robot = spatial_robot(mass=2.0, center_of_mass=[0.1, 0.0, 0.0])
    np.testing.assert_allclose(robot.wrench([1, 2, 3], [4, 5, 6], gravity=False), [-1, -2, -3, -4, -5, -6])
    no_mass = spatial_robot()
    assert no_mass.mass is None
    np.testing.assert_allclose(no_mass.wrench([1, 2, 3], [4, 5, 6]), [-1, -2, -3, -4, -5, -6])
    np.testing.assert_array_equal(no_mass.wrench(), np.zeros(6))
    assert not np.signbit(no_mass.wrench()).any()  # 0.0, not −0.0


def test_wrench_needs_orientation_only_when_centre_of_mass_is_off():
    off = spatial_robot(mass=2.0, center_of_mass=[0.0, 0.0, 0.05])
    with pytest.raises(ValueError, match="orientation is needed: the centre of mass"):
        off.wrench()
    off.wrench(gravity=False)  # no gravity, no need
    np.testing.assert_allclose(spatial_robot(mass=2.0).wrench(), [0, 0, 19.62, 0, 0, 0], atol=1e-12)
    with pytest.raises(ValueError, match="orientation is needed"):
        planar_robot(mass=1.0, center_of_mass=[0.0, 0.1]).wrench()


@pytest.mark.parametrize(
    "kwargs, error, words",
    [
        ({"force": [1, 2]}, ValueError, r"force must have shape \(3,?\)"),
        ({"force": [1, 2, np.inf]}, ValueError, r"force\[2\] is inf"),
        ({"moment": [1, 2]}, ValueError, r"moment must have shape \(3,?\)"),
        ({"moment": "x"}, TypeError, "moment"),
        ({"gravity": 1}, TypeError, "gravity must be True or False"),
        ({"orientation": 2 * np.eye(3)}, ValueError, "orientation is not a rotation matrix"),
    ],
)
def test_wrench_bad_arguments(kwargs, error, words):
    with pytest.raises(error, match=words):
        spatial_robot(mass=1.0).wrench(**kwargs)


def test_wrench_planar_bad_moment():
    with pytest.raises(ValueError, match="moment must be a scalar"):
        planar_robot().wrench(moment=[0, 0, 1])
