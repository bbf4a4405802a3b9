"""Robot files: loading, validation, round trips, and the shipped models."""

import copy
import json
import math
import pickle

import numpy as np
import pytest
import yaml
from scipy.optimize import linprog

import taut
from taut import Robot, RobotFileError

SHIPPED = [
    "acrobot", "cable-robot-simulator", "caroca", "caroca-pulleys", "cogiro", "fast", "ipanema-1", "ipanema-1-iros-2016",
    "ipanema-2", "ipanema-2-iros-2016", "kntu-planar", "macarm", "nist-robocrane", "ouyang-shang-2016",
    "ouyang-shang-2016-dynamic", "planar-5", "point-mass-4", "segesta",
]
# (n DOF, m cables) of every shipped model
SIZES = {name: (6, 8) for name in SHIPPED}
SIZES.update({"fast": (6, 6), "nist-robocrane": (6, 6), "segesta": (6, 10), "kntu-planar": (3, 4), "planar-5": (3, 5),
              "point-mass-4": (2, 4)})


def deg(*angles):
    return [math.radians(a) for a in angles]


def valid_spatial():
    """A valid 8-cable spatial robot dict (the paper's geometry, written out here)."""
    return {
        "name": "test-robot",
        "description": "a robot for tests",
        "source": "tests",
        "kind": "spatial",
        "frame_anchors": [[x, y, z] for x in (0.0, 1.0) for y in (0.0, 1.0) for z in (0.0, 1.0)],
        "platform_attachments": [[x, y, z] for x in (-0.15, 0.15) for y in (-0.1, 0.1) for z in (-0.05, 0.05)],
        "tension_limits": {"min": 1.0, "max": 540.0},
        "mass": 2.0,
        "center_of_mass": [0.0, 0.0, 0.01],
        "gravity": [0.0, 0.0, -9.81],
    }


def valid_point2():
    return {"name": "p", "kind": "point2", "frame_anchors": [[0, 0], [1, 0], [1, 1], [0, 1]],
            "tension_limits": {"min": 1, "max": 10}}


def valid_planar():
    return {"name": "q", "kind": "planar", "frame_anchors": [[0, 0], [2, 0], [2, 1.5], [1, 1.5], [0, 1.5]],
            "platform_attachments": [[0.15, -0.1], [-0.15, -0.1], [0.15, 0.1], [0, 0.1], [-0.15, 0.1]],
            "tension_limits": {"min": 1, "max": 100}}


# --- shipped models --------------------------------------------------------------------------------

def test_shipped_models_are_listed():
    assert taut.shipped_models() == SHIPPED


@pytest.mark.parametrize("name", SHIPPED)
def test_shipped_model_loads(name):
    path = taut.model_path(name)
    assert path.name == name + ".yaml" and path.is_file()
    robot = Robot.load(path)
    assert Robot.load(str(path)) == robot
    assert robot.name == name
    assert robot.description.strip() and robot.source.strip()
    assert robot.kind in taut.robot.KINDS
    m = robot.n_cables
    assert robot.anchors.shape == robot.attachments.shape == (m, robot.dim)
    assert robot.t_min.shape == robot.t_max.shape == (m,)
    assert (robot.n_dof, robot.n_cables) == SIZES[name]
    # every file starts with a comment header explaining the geometry
    assert path.read_text(encoding="utf-8").startswith("# ")


def test_model_path_unknown_name_lists_the_models():
    with pytest.raises(ValueError, match=r"unknown model 'ouyang-shang'.*did you mean 'ouyang-shang-2016'.*shipped models: acrobot, "):
        taut.model_path("ouyang-shang")
    with pytest.raises(ValueError, match="unknown model"):
        taut.model_path("../models/macarm")


def test_ouyang_shang_geometry():
    robot = Robot.load(taut.model_path("ouyang-shang-2016"))
    assert robot.kind == "spatial" and robot.mass is None
    corners = {(x, y, z) for x in (0.0, 1.0) for y in (0.0, 1.0) for z in (0.0, 1.0)}
    assert {tuple(b) for b in robot.anchors} == corners
    np.testing.assert_array_equal(np.abs(robot.attachments), np.tile([0.15, 0.10, 0.05], (8, 1)))
    # straight pairing: the anchor and the attachment are in the same octant, from the centres
    np.testing.assert_array_equal(np.sign(robot.anchors - 0.5), np.sign(robot.attachments))
    np.testing.assert_array_equal(robot.t_min, np.full(8, 1.0))
    np.testing.assert_array_equal(robot.t_max, np.full(8, 540.0))
    assert "straight pairing" in robot.description.lower()


def test_ipanema_1_geometry():
    robot = Robot.load(taut.model_path("ipanema-1"))
    xy = [(-2, 1.5), (2, 1.5), (2, -1.5), (-2, -1.5)]
    np.testing.assert_array_equal(robot.anchors, [[x, y, 2] for x, y in xy] + [[x, y, 0] for x, y in xy])
    plat = [(-0.06, 0.06, 0), (0.06, 0.06, 0), (0.06, -0.06, 0), (-0.06, -0.06, 0)]
    np.testing.assert_array_equal(robot.attachments, plat + plat)
    np.testing.assert_array_equal(robot.t_min, 0.0)
    np.testing.assert_array_equal(robot.t_max, 720.0)
    assert robot.mass == 25.0


def test_ipanema_2_geometry():
    robot = Robot.load(taut.model_path("ipanema-2"))
    signs = [(-1, 1), (1, 1), (1, -1), (-1, -1)]  # (∓, ±) read corner by corner
    np.testing.assert_array_equal(robot.anchors, [[4 * sx, 3 * sy, 5] for sx, sy in signs] + [[4 * sx, 3 * sy, 1] for sx, sy in signs])
    np.testing.assert_array_equal(
        robot.attachments,
        [[0.65 * sx, 0.125 * sy, 0.25] for sx, sy in signs] + [[0.75 * sx, 0.10 * sy, 0.75] for sx, sy in signs],
    )
    # cable i's anchor and attachment have the same x and y signs
    np.testing.assert_array_equal(np.sign(robot.anchors[:, :2]), np.sign(robot.attachments[:, :2]))
    np.testing.assert_array_equal(robot.t_max, 200.0)
    assert robot.mass == 10.0


def test_macarm_geometry():
    robot = Robot.load(taut.model_path("macarm"))
    assert {tuple(b) for b in robot.anchors} == {(x, y, z) for x in (0, 2.34) for y in (0, 2.34) for z in (0, 2.34)}
    np.testing.assert_array_equal(np.abs(robot.attachments), np.tile([0.255, 0.165, 0.025], (8, 1)))
    np.testing.assert_array_equal(np.sign(robot.anchors - 1.17), np.sign(robot.attachments))
    np.testing.assert_array_equal(robot.t_max, 310.0)
    assert robot.mass is None


def test_point_and_planar_models():
    p = Robot.load(taut.model_path("point-mass-4"))
    assert (p.kind, p.n_dof, p.n_cables) == ("point2", 2, 4)
    assert {tuple(b) for b in p.anchors} == {(0, 0), (1, 0), (1, 1), (0, 1)}
    np.testing.assert_array_equal(p.attachments, 0.0)
    q = Robot.load(taut.model_path("planar-5"))
    assert (q.kind, q.n_dof, q.n_cables) == ("planar", 3, 5)
    np.testing.assert_array_equal(q.gravity, [0.0, -9.81])


def lp_optimum(A, w, lo, hi):
    res = linprog(np.ones(A.shape[1]), A_eq=A, b_eq=w, bounds=list(zip(lo, hi)), method="highs")
    assert res.status == 0, res.message
    return res.fun


# name: (position, orientation, wrench or None for the robot's own gravity wrench, extra force)
CENTRAL = {
    "ouyang-shang-2016": ([0.5, 0.5, 0.5], "paper", [5.0, 5.5, 5.0, 0.5, 0.4, 0.5]),
    "ipanema-1": ([0.0, 0.0, 1.0], None, None),
    "ipanema-2": ([0.0, 0.0, 3.0], np.eye(3), None),
    "macarm": ([1.17, 1.17, 1.17], None, "payload"),
    "point-mass-4": ([0.5, 0.5], None, None),
    "planar-5": ([1.0, 0.75], 0.0, None),
}


@pytest.mark.parametrize("name", sorted(CENTRAL))
def test_shipped_model_solves_at_its_central_pose(name):
    robot = Robot.load(taut.model_path(name))
    position, orientation, w = CENTRAL[name]
    if isinstance(orientation, str):
        orientation = taut.rotation_zyx(*deg(2, 3, 1))
    A = robot.structure_matrix(position, orientation)
    assert np.linalg.matrix_rank(A) == robot.n_dof
    if w is None:
        w = robot.wrench(orientation=orientation)
        assert robot.mass is not None and np.abs(w).max() > 1.0  # the weight is really there
    elif w == "payload":  # no published mass: a 5 kg load hanging from the reference point
        w = robot.wrench(force=[0.0, 0.0, -5 * 9.81])
    w = np.asarray(w, dtype=float)
    result = taut.solve(A, w, robot.t_min, robot.t_max)
    assert result.status == taut.Status.OPTIMAL, result
    T = result.tensions
    assert np.all(T >= robot.t_min) and np.all(T <= robot.t_max)
    np.testing.assert_allclose(A @ T, w, atol=1e-9 * (1 + np.abs(w).max()))
    assert result.objective == pytest.approx(lp_optimum(A, w, robot.t_min, robot.t_max), rel=1e-9, abs=1e-9)


def test_planar_5_holds_its_weight_while_turned():
    robot = Robot.load(taut.model_path("planar-5"))
    for theta in (-0.7, -0.3, 0.3, 0.7):
        A = robot.structure_matrix([1.0, 0.75], theta)
        assert taut.solve(A, robot.wrench(orientation=theta), robot.t_min, robot.t_max).status == taut.Status.OPTIMAL


# --- round trips, immutability ---------------------------------------------------------------------

@pytest.mark.parametrize("name", SHIPPED)
def test_round_trip_dict_json_yaml(name, tmp_path):
    robot = Robot.load(taut.model_path(name))
    d = robot.to_dict()
    again = Robot.from_dict(d)
    assert again == robot and again.to_dict() == d
    (tmp_path / "r.json").write_text(json.dumps(d, indent=2), encoding="utf-8")
    assert Robot.load(tmp_path / "r.json") == robot
    (tmp_path / "r.yml").write_text(yaml.safe_dump(d, allow_unicode=True), encoding="utf-8")
    assert Robot.load(tmp_path / "r.yml") == robot
    assert pickle.loads(pickle.dumps(robot)) == robot
    # the values themselves, not just equality of two to_dicts
    np.testing.assert_array_equal(Robot.load(tmp_path / "r.json").anchors, robot.anchors)


def test_round_trip_keeps_per_cable_limits_and_optional_fields():
    d = valid_spatial()
    d["tension_limits"] = {"min": [1, 2, 3, 4, 5, 6, 7, 8], "max": 100}
    robot = Robot.from_dict(d)
    out = robot.to_dict()
    assert out["tension_limits"] == {"min": [1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0], "max": 100.0}
    assert out["mass"] == 2.0 and out["center_of_mass"] == [0.0, 0.0, 0.01]
    assert Robot.from_dict(out) == robot
    np.testing.assert_array_equal(robot.t_min, [1, 2, 3, 4, 5, 6, 7, 8])
    np.testing.assert_array_equal(robot.t_max, np.full(8, 100.0))


def test_robot_is_immutable():
    robot = Robot.from_dict(valid_spatial())
    with pytest.raises(AttributeError):
        robot.name = "other"
    with pytest.raises(AttributeError):
        robot.mass = 3.0
    with pytest.raises(AttributeError):
        robot._f = {}
    a = robot.anchors
    a[0, 0] = 99.0
    assert robot.anchors[0, 0] == 0.0
    t = robot.t_min
    t[:] = -5
    assert robot.t_min[0] == 1.0
    g = robot.gravity
    g[2] = 0
    assert robot.gravity[2] == -9.81


def test_from_dict_does_not_keep_the_callers_lists():
    d = valid_spatial()
    robot = Robot.from_dict(d)
    d["frame_anchors"][0][0] = 42.0
    assert robot.anchors[0, 0] == 0.0


def test_from_dict_accepts_numpy_arrays():
    d = valid_spatial()
    d["frame_anchors"] = np.array(d["frame_anchors"])
    d["tension_limits"] = {"min": np.ones(8), "max": np.float64(540)}
    d["mass"] = np.float32(2.0)
    assert Robot.from_dict(d).to_dict()["frame_anchors"] == valid_spatial()["frame_anchors"]


@pytest.mark.parametrize(
    "kind, gravity",
    [("spatial", [0, 0, -9.81]), ("point3", [0, 0, -9.81]), ("planar", [0, -9.81]), ("point2", [0, -9.81])],
)
def test_gravity_defaults(kind, gravity):
    d = {"spatial": valid_spatial, "planar": valid_planar, "point2": valid_point2}.get(kind, valid_spatial)()
    if kind == "point3":
        d = {"name": "p3", "kind": "point3", "frame_anchors": [[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]],
             "tension_limits": {"min": 0, "max": 1}}
    d.pop("gravity", None)
    robot = Robot.from_dict(d)
    np.testing.assert_array_equal(robot.gravity, gravity)


def test_optional_fields_default():
    d = valid_spatial()
    for key in ("description", "source", "mass", "center_of_mass", "gravity"):
        del d[key]
    robot = Robot.from_dict(d)
    assert robot.description == "" and robot.source == "" and robot.mass is None
    np.testing.assert_array_equal(robot.center_of_mass, [0, 0, 0])
    p = Robot.from_dict(valid_point2())
    np.testing.assert_array_equal(p.attachments, np.zeros((4, 2)))


def test_point_mass_may_give_zero_attachments():
    d = valid_point2()
    d["platform_attachments"] = [[0, 0]] * 4
    Robot.from_dict(d)


def test_shared_anchor_or_shared_attachment_is_allowed():
    d = valid_spatial()
    d["frame_anchors"][1] = list(d["frame_anchors"][0])  # two cables from one pulley, different attachments
    Robot.from_dict(d)
    d = valid_spatial()
    d["platform_attachments"][1] = list(d["platform_attachments"][0])  # one platform point, two anchors
    Robot.from_dict(d)


def test_m_equal_n_is_accepted():
    d = valid_spatial()
    d["frame_anchors"] = d["frame_anchors"][:6]
    d["platform_attachments"] = d["platform_attachments"][:6]
    assert Robot.from_dict(d).n_cables == 6


def test_yaml_exponents_without_dot_are_numbers(tmp_path):
    text = yaml.safe_dump(valid_spatial()).replace("max: 540.0", "max: 5.4e2")
    assert "5.4e2" in text
    (tmp_path / "r.yaml").write_text(text, encoding="utf-8")
    np.testing.assert_array_equal(Robot.load(tmp_path / "r.yaml").t_max, 540.0)


def test_yaml_signed_numbers_without_a_leading_digit_are_numbers(tmp_path):
    d = valid_spatial()
    d["center_of_mass"] = ["-.1", "+.2", "-.5e-1"]  # written below without quotes
    text = yaml.safe_dump(d).replace("'-.1'", "-.1").replace("'+.2'", "+.2").replace("'-.5e-1'", "-.5e-1")
    (tmp_path / "r.yaml").write_text(text, encoding="utf-8")
    np.testing.assert_array_equal(Robot.load(tmp_path / "r.yaml").center_of_mass, [-0.1, 0.2, -0.05])


# --- validation errors -----------------------------------------------------------------------------

def _set(path, value):
    def edit(d):
        target = d
        for key in path[:-1]:
            target = target[key]
        target[path[-1]] = value
    return edit


def _delete(*path):
    def edit(d):
        target = d
        for key in path[:-1]:
            target = target[key]
        del target[path[-1]]
    return edit


def _cables(m):
    def edit(d):
        anchors = [[float(i), float(i % 3), 2.0 + i] for i in range(m)]
        d["frame_anchors"] = anchors
        d["platform_attachments"] = [[0.1 * (i % 2), 0.1 * (i % 3), 0.05 * (i % 5)] for i in range(m)]
    return edit


def _limit_list(which, index, value):
    def edit(d):
        values = [1.0] * 8 if which == "min" else [540.0] * 8
        values[index] = value
        d["tension_limits"][which] = values
    return edit


def _duplicate(i, j):
    def edit(d):
        d["frame_anchors"][j] = list(d["frame_anchors"][i])
        d["platform_attachments"][j] = list(d["platform_attachments"][i])
    return edit


def _on_a_line(d):
    d["platform_attachments"] = [[0.1 * i - 0.35, 0.0, 0.0] for i in range(8)]


# (case id, base dict, edit, words every message must contain)
ERRORS = [
    ("missing-kind", valid_spatial, _delete("kind"), ["missing key 'kind'"]),
    ("missing-name", valid_spatial, _delete("name"), ["missing key 'name'"]),
    ("missing-anchors", valid_spatial, _delete("frame_anchors"), ["missing key 'frame_anchors'"]),
    ("missing-limits", valid_spatial, _delete("tension_limits"), ["missing key 'tension_limits'"]),
    ("missing-attachments", valid_spatial, _delete("platform_attachments"), ["missing key 'platform_attachments'", "'spatial'"]),
    ("missing-limit-max", valid_spatial, _delete("tension_limits", "max"), ["missing key 'tension_limits.max'"]),
    ("unknown-key", valid_spatial, _set(("tension_limit",), 3), ["unknown key 'tension_limit'", "did you mean 'tension_limits'"]),
    ("unknown-key-com", valid_spatial, _set(("centre_of_mass",), [0, 0, 0]), ["unknown key 'centre_of_mass'", "did you mean 'center_of_mass'"]),
    ("unknown-limit-key", valid_spatial, _set(("tension_limits", "maximum"), 3), ["unknown key 'tension_limits.maximum'"]),
    ("unknown-kind", valid_spatial, _set(("kind",), "spacial"), ["kind = 'spacial'", "did you mean 'spatial'", "planar, point2, point3"]),
    ("kind-not-string", valid_spatial, _set(("kind",), 6), ["kind = 6", "unknown kind"]),
    ("name-not-string", valid_spatial, _set(("name",), 12), ["name = 12", "must be a string"]),
    ("name-empty", valid_spatial, _set(("name",), " "), ["name is empty"]),
    ("description-not-string", valid_spatial, _set(("description",), ["a"]), ["description = ['a']"]),
    ("not-a-mapping", lambda: [1, 2], lambda d: None, ["a robot is a mapping", "list"]),
    ("anchors-not-list", valid_spatial, _set(("frame_anchors",), 5), ["frame_anchors = 5", "list of points"]),
    ("anchors-empty", valid_spatial, _set(("frame_anchors",), []), ["frame_anchors is an empty list"]),
    ("anchor-2-coords", valid_spatial, _set(("frame_anchors", 2), [0.0, 1.0]), ["frame_anchors[2] = [0.0, 1.0]", "3 coordinates"]),
    ("planar-anchor-3-coords", valid_planar, _set(("frame_anchors", 4), [0, 1.5, 0]), ["frame_anchors[4] = [0, 1.5, 0]", "2 coordinates"]),
    ("attachment-count", valid_spatial, lambda d: d["platform_attachments"].pop(), ["platform_attachments has 7 points but frame_anchors has 8"]),
    ("anchor-nan", valid_spatial, _set(("frame_anchors", 1, 2), math.nan), ["frame_anchors[1, 2] is nan", "finite"]),
    ("attachment-inf", valid_spatial, _set(("platform_attachments", 5, 0), math.inf), ["platform_attachments[5, 0] is inf"]),
    ("anchor-text", valid_spatial, _set(("frame_anchors", 0, 1), "abc"), ["frame_anchors[0, 1] = 'abc'", "not a number"]),
    ("anchor-quoted-number", valid_spatial, _set(("frame_anchors", 0, 1), "1.5"), ["frame_anchors[0, 1] = '1.5'", "written as text"]),
    ("anchor-bool", valid_spatial, _set(("frame_anchors", 3, 0), True), ["frame_anchors[3, 0] = True", "not a number"]),
    ("anchor-null", valid_spatial, _set(("frame_anchors", 3, 0), None), ["frame_anchors[3, 0] is empty"]),
    ("limit-text", valid_spatial, _set(("tension_limits", "max"), "lots"), ["tension_limits.max = 'lots'", "not a number"]),
    ("limit-nan", valid_spatial, _set(("tension_limits", "min"), math.nan), ["tension_limits.min is nan"]),
    ("limit-list-length", valid_spatial, _set(("tension_limits", "max"), [540.0] * 7), ["tension_limits.max", "7 values for 8 cables"]),
    ("limit-negative", valid_spatial, _limit_list("min", 3, -1.0), ["tension_limits.min[3] = -1.0", "non-negative"]),
    ("limit-negative-scalar", valid_spatial, _set(("tension_limits", "max"), -0.5), ["tension_limits.max = -0.5", "non-negative"]),
    ("min-above-max", valid_spatial, _limit_list("min", 5, 600.0), ["tension_limits", "t_min[5] = 600.0 is greater than t_max[5] = 540.0"]),
    ("min-above-max-scalar", valid_spatial, _set(("tension_limits", "min"), 541), ["t_min[0] = 541.0 is greater than t_max[0] = 540.0"]),
    ("duplicate-cable", valid_spatial, _duplicate(2, 5), ["cables 2 and 5 are the same cable", "frame_anchors[2] = frame_anchors[5] = [0.0, 1.0, 0.0]"]),
    ("mass-zero", valid_spatial, _set(("mass",), 0), ["mass = 0.0", "must be positive"]),
    ("mass-negative", valid_spatial, _set(("mass",), -2.5), ["mass = -2.5", "must be positive"]),
    ("mass-text", valid_spatial, _set(("mass",), "heavy"), ["mass = 'heavy'", "not a number"]),
    ("mass-inf", valid_spatial, _set(("mass",), math.inf), ["mass is inf"]),
    ("too-few-cables", valid_spatial, _cables(5), ["frame_anchors has 5 cables", "6 DOF", "at least 6"]),
    ("too-few-cables-point2", valid_point2, lambda d: d["frame_anchors"].pop() and d["frame_anchors"].pop() and d["frame_anchors"].pop(),
     ["frame_anchors has 1 cable:", "'point2' robot has 2 DOF"]),
    ("too-many-cables", valid_spatial, _cables(17), ["frame_anchors has 17 cables", "at most 16"]),
    ("point-mass-attachment", valid_point2, _set(("platform_attachments",), [[0, 0], [0.1, 0], [0, 0], [0, 0]]),
     ["platform_attachments[1] = [0.1, 0.0]", "point mass", "must be zero"]),
    ("point-mass-com", valid_point2, _set(("center_of_mass",), [0.0, 0.1]), ["center_of_mass = [0.0, 0.1]", "must be zero"]),
    ("spatial-attachments-on-a-line", valid_spatial, _on_a_line, ["platform_attachments are all on one line", "'point3'"]),
    ("planar-attachments-one-point", valid_planar, _set(("platform_attachments",), [[0.1, 0.1]] * 5), ["platform_attachments are all one point", "'point2'"]),
    ("planar-attachments-null", valid_planar, _set(("platform_attachments",), None), ["platform_attachments is empty"]),
    ("com-length", valid_spatial, _set(("center_of_mass",), [0, 0]), ["center_of_mass = [0, 0]", "3 numbers"]),
    ("gravity-text", valid_spatial, _set(("gravity",), [0, 0, "down"]), ["gravity[2] = 'down'", "not a number"]),
    ("gravity-length-planar", valid_planar, _set(("gravity",), [0, 0, -9.81]), ["gravity = [0, 0, -9.81]", "2 numbers"]),
    ("limits-not-mapping", valid_spatial, _set(("tension_limits",), [1, 540]), ["tension_limits = [1, 540]", "min' and 'max'"]),
    ("home-orientation-nan", valid_spatial, _set(("home_pose",), {"position": [0.5, 0.5, 0.5], "orientation": [0, float("nan"), 0]}),
     ["home_pose.orientation[1] is nan"]),
]


def _bad(base, edit):
    d = copy.deepcopy(base())
    edit(d)
    return d


@pytest.mark.parametrize("case, base, edit, words", ERRORS, ids=[e[0] for e in ERRORS])
def test_validation_error_from_dict(case, base, edit, words):
    with pytest.raises(RobotFileError) as info:
        Robot.from_dict(_bad(base, edit))
    message = str(info.value)
    for word in words:
        assert word in message, f"{word!r} not in {message!r}"
    assert isinstance(info.value, ValueError)


@pytest.mark.parametrize("case, base, edit, words", ERRORS, ids=[e[0] for e in ERRORS])
@pytest.mark.parametrize("suffix", [".yaml", ".json"])
def test_validation_error_from_file_starts_with_file_name(case, base, edit, words, suffix, tmp_path):
    d = _bad(base, edit)
    path = tmp_path / f"my-robot{suffix}"
    path.write_text(json.dumps(d) if suffix == ".json" else yaml.safe_dump(d), encoding="utf-8")
    with pytest.raises(RobotFileError) as info:
        Robot.load(path)
    message = str(info.value)
    assert message.startswith(f"my-robot{suffix}: "), message
    for word in words:
        assert word in message, f"{word!r} not in {message!r}"


def test_the_briefs_example_message(tmp_path):
    d = Robot.load(taut.model_path("ouyang-shang-2016")).to_dict()
    d["tension_limits"]["min"] = [1.0, 1.0, 1.0, -1.0, 1.0, 1.0, 1.0, 1.0]
    path = tmp_path / "ouyang-shang-2016.yaml"
    path.write_text(yaml.safe_dump(d), encoding="utf-8")
    with pytest.raises(RobotFileError) as info:
        Robot.load(path)
    assert str(info.value) == "ouyang-shang-2016.yaml: tension_limits.min[3] = -1.0: limits must be non-negative"


def test_unknown_file_type(tmp_path):
    path = tmp_path / "robot.xml"
    path.write_text("<robot/>", encoding="utf-8")
    with pytest.raises(ValueError, match=r"robot.xml: unknown file type '.xml'.*\.yaml, \.yml or \.json"):
        Robot.load(path)


def test_missing_file_is_an_os_error(tmp_path):
    with pytest.raises(FileNotFoundError):
        Robot.load(tmp_path / "nowhere.yaml")


def test_yaml_syntax_error_names_the_file(tmp_path):
    path = tmp_path / "broken.yaml"
    path.write_text("name: x\nframe_anchors: [[0, 0, 0]\n", encoding="utf-8")
    with pytest.raises(RobotFileError, match=r"^broken.yaml: not valid YAML"):
        Robot.load(path)


def test_duplicate_key_in_yaml(tmp_path):
    text = yaml.safe_dump(valid_spatial()) + "mass: 3.0\n"
    path = tmp_path / "twice.yaml"
    path.write_text(text, encoding="utf-8")
    with pytest.raises(RobotFileError, match=r"^twice.yaml: .*key 'mass' is given twice"):
        Robot.load(path)


def test_duplicate_key_in_json(tmp_path):
    text = json.dumps(valid_spatial())[:-1] + ', "mass": 3.0}'
    path = tmp_path / "twice.json"
    path.write_text(text, encoding="utf-8")
    with pytest.raises(RobotFileError, match=r"^twice.json: not valid JSON: key 'mass' is given twice"):
        Robot.load(path)


def test_json_nan_is_rejected(tmp_path):
    d = valid_spatial()
    d["mass"] = math.nan
    path = tmp_path / "nan.json"
    path.write_text(json.dumps(d), encoding="utf-8")  # json writes NaN
    with pytest.raises(RobotFileError, match=r"^nan.json: mass is nan"):
        Robot.load(path)
