"""CASPR import: the shipped models against the numbers they were transcribed from, the mapping of
CASPR's conventions, a round trip through the exporter, and bad files.

The CASPR originals are not part of taut. ``tests/data/caspr/`` holds our own minimal files in
CASPR's format (only the elements the importer reads), written for these tests, that carry the
numbers of CASPR's model files at the commits recorded in each shipped model's provenance.
Importing them must give the shipped robot exactly: geometry, pulleys, limits, mass, centre of
mass, gravity and home pose; the texts (name, description, source, provenance) are the shipped
file's own and are passed in.
"""

import math
import pathlib
import subprocess
import sys

import numpy as np
import pytest
import yaml

import taut
from taut import Robot
from taut.importers import ModelImportError, caspr_rotation, read_caspr

FIXTURES = pathlib.Path(__file__).parent.parent / "data" / "caspr"

# shipped model → (CASPR model, options of the import)
FROM_CASPR = {
    "acrobot": ("ACROBOT", {}),
    "cable-robot-simulator": ("The_Cable_Robot_Simulator", {}),
    "caroca": ("CAROCA", {}),
    "caroca-pulleys": ("CAROCA", {}),
    "cogiro": ("CoGiRo", {}),
    "fast": ("FAST", {}),
    "ipanema-1": ("IPAnema_1", {}),
    "ipanema-1-iros-2016": ("IPAnema_1", {}),
    "ipanema-2": ("IPAnema_2", {}),
    "ipanema-2-iros-2016": ("IPAnema_2", {}),
    "kntu-planar": ("KNTU_planar", {}),
    "macarm": ("MACARM", {"mass": False}),  # CASPR's 1 kg is a placeholder (see the model's notes)
    "nist-robocrane": ("NIST_RoboCrane", {}),
    "segesta": ("SEGESTA", {}),
}


def fixture_files(model):
    return FIXTURES / f"{model}_bodies.xml", FIXTURES / f"{model}_cables.xml"


def test_every_caspr_model_is_checked():
    from_caspr = [n for n in taut.shipped_models()
                  if (Robot.load(taut.model_path(n)).provenance or {}).get("project") == "CASPR"]
    assert sorted(from_caspr) == sorted(FROM_CASPR)


@pytest.mark.parametrize("name", sorted(FROM_CASPR))
def test_importing_the_transcribed_numbers_reproduces_the_shipped_model(name):
    shipped = Robot.load(taut.model_path(name))
    model, options = FROM_CASPR[name]
    prov = shipped.provenance
    assert [pathlib.Path(f).name for f in prov["files"]] == [p.name for p in fixture_files(model)]
    assert len(prov["commits"]) == 2 and all(len(c) == 40 for c in prov["commits"])
    d = read_caspr(*fixture_files(model), prov["cable_set"], name=name, **options)
    assert d["provenance"]["conventions"] == prov["conventions"]
    d.update(description=shipped.description, source=shipped.source, provenance=prov)
    imported = Robot.from_dict(d)
    assert imported.to_dict() == shipped.to_dict()
    assert imported == shipped


def test_every_fixture_carries_caspr_inertia():
    # Every CASPR bodies file at the recorded commits has an <inertia>: a fixture without one would
    # let a shipped model drop it unnoticed (the comparison above would pass on both sides).
    for name, (model, options) in FROM_CASPR.items():
        bodies, _ = fixture_files(model)
        assert "<inertia ref=" in bodies.read_text(), model
        shipped = Robot.load(taut.model_path(name))
        assert (shipped.inertia is not None) == options.get("mass", True), name


def test_caspr_cable_sets_default_and_named():
    bodies, cables = fixture_files("IPAnema_1")
    default = Robot.from_caspr(bodies, cables)
    assert default.provenance["cable_set"] == "original"
    iros = Robot.from_caspr(bodies, cables, "IROS_CASPR_2016")
    assert iros.t_max.tolist() == [720, 720, 720, 720, 720, 200, 720, 720]
    with pytest.raises(ModelImportError, match=r"IPAnema_1_cables\.xml:2: <cables>: no cable set 'IROS'; the sets are: original, IROS_CASPR_2016"):
        Robot.from_caspr(bodies, cables, "IROS")


def test_caspr_pulleys_are_read():
    robot = Robot.load(taut.model_path("caroca-pulleys"))
    plain = Robot.load(taut.model_path("caroca"))
    np.testing.assert_array_equal(robot.anchors, plain.anchors)
    assert all(p == {"radius": 0.045, "axis": [0.0, 0.0, 1.0], "zero_direction": [1.0, 0.0, 0.0]} for p in robot.pulleys)


def write_model(tmp_path, bodies_physical="<mass>2</mass><com_location>0.1 0.2 0.3</com_location>",
                joint='<joint type="SPATIAL_EULER_XYZ" q_initial="1 2 3 0.3 -0.2 0.5"/>', cables=None, reference="com"):
    bodies = tmp_path / "M_bodies.xml"
    bodies.write_text(f"""<?xml version="1.0"?>
<bodies_system>
  <links>
    <link_rigid num="1" name="m">
      {joint}
      <physical>{bodies_physical}</physical>
    </link_rigid>
  </links>
</bodies_system>
""")
    if cables is None:
        rows = []
        for i, (x, y, z) in enumerate([(0, 0, 0), (0, 0, 3), (0, 3, 0), (0, 3, 3), (3, 0, 0), (3, 0, 3), (3, 3, 0), (3, 3, 3)]):
            px, py, pz = (0.1 if x else -0.1), (0.2 if y else -0.2), (0.05 if z else -0.05)
            rows.append(f"""    <cable_ideal name="c{i}" attachment_reference="{reference}">
      <properties><force_min>1</force_min><force_max>{100 + i}</force_max></properties>
      <attachments>
        <attachment><link>0</link><location>{x} {y} {z}</location></attachment>
        <attachment><link>1</link><location>{px} {py} {pz}</location></attachment>
      </attachments>
    </cable_ideal>""")
        cables = "\n".join(rows)
    cables_path = tmp_path / "M_cables.xml"
    cables_path.write_text(f"""<?xml version="1.0"?>
<cables default_cable_set="s">
  <cable_set id="s">
{cables}
  </cable_set>
</cables>
""")
    return bodies, cables_path


def test_caspr_conventions_com_reference_orientation_and_per_cable_limits(tmp_path):
    robot = Robot.from_caspr(*write_model(tmp_path))
    # com-referenced platform points are moved by com_location to the joint (taut's reference point)
    np.testing.assert_allclose(robot.attachments[0], [-0.1 + 0.1, -0.2 + 0.2, -0.05 + 0.3])
    np.testing.assert_allclose(robot.center_of_mass, [0.1, 0.2, 0.3])
    assert robot.t_max.tolist() == [100 + i for i in range(8)] and robot.t_min.tolist() == [1.0] * 8
    # q_initial's orientation is R = Rx(a)·Ry(b)·Rz(g): written out here entry by entry
    a, b, g = 0.3, -0.2, 0.5
    rx = np.array([[1, 0, 0], [0, math.cos(a), -math.sin(a)], [0, math.sin(a), math.cos(a)]])
    ry = np.array([[math.cos(b), 0, math.sin(b)], [0, 1, 0], [-math.sin(b), 0, math.cos(b)]])
    rz = np.array([[math.cos(g), -math.sin(g), 0], [math.sin(g), math.cos(g), 0], [0, 0, 1]])
    np.testing.assert_allclose(caspr_rotation(a, b, g), rx @ ry @ rz, atol=1e-15)
    np.testing.assert_allclose(robot.home_orientation, rx @ ry @ rz, atol=1e-14)
    np.testing.assert_array_equal(robot.home_position, [1, 2, 3])
    # the same geometry with joint-referenced points: the platform points are taken as written
    joint = Robot.from_caspr(*write_model(tmp_path, reference="joint"))
    np.testing.assert_allclose(joint.attachments[0], [-0.1, -0.2, -0.05])


def test_planar_caspr_model_has_no_gravity_in_its_plane():
    robot = Robot.load(taut.model_path("kntu-planar"))
    assert robot.kind == "planar" and robot.gravity.tolist() == [0.0, 0.0]
    np.testing.assert_array_equal(robot.wrench(orientation=0.0), [0.0, 0.0, 0.0])


@pytest.mark.parametrize("name", [n for n in taut.shipped_models() if n not in ("point-mass-4", "planar-5")])
def test_export_then_import_round_trips(name, tmp_path):
    robot = Robot.load(taut.model_path(name))
    robot.to_caspr(tmp_path / "r_bodies.xml", tmp_path / "r_cables.xml")
    options = {"mass": robot.mass is not None, "inertia": robot.inertia is not None}
    back = Robot.from_caspr(tmp_path / "r_bodies.xml", tmp_path / "r_cables.xml", name=robot.name, **options).to_dict()
    want = robot.to_dict()
    for key in ("description", "source", "provenance"):
        back.pop(key, None)
        want.pop(key, None)
    if "home_pose" in want and robot.kind == "spatial":  # through CASPR's X-Y-Z angles and back
        np.testing.assert_allclose(back.pop("home_pose")["orientation"], want.pop("home_pose")["orientation"], atol=1e-12)
    assert back == want


def test_what_caspr_cannot_express_is_not_exported(tmp_path):
    robot = Robot.load(taut.model_path("point-mass-4"))
    with pytest.raises(ValueError, match="a 2-D point mass has no CASPR joint"):
        robot.to_caspr(tmp_path / "b.xml", tmp_path / "c.xml")
    robot = Robot.load(taut.model_path("planar-5"))  # a vertical plane: gravity in the plane
    with pytest.raises(ValueError, match=r"gravity \[0\.0, -9\.81\] cannot be written for CASPR"):
        robot.to_caspr(tmp_path / "b.xml", tmp_path / "c.xml")
    assert not (tmp_path / "b.xml").exists()


def test_export_escapes_names_and_refuses_what_would_come_back_changed(tmp_path):
    d = Robot.load(taut.model_path("caroca-pulleys")).to_dict()
    d["name"] = 'CAROCA "big" & <small>'
    robot = Robot.from_dict(d)
    robot.to_caspr(tmp_path / "b.xml", tmp_path / "c.xml", cable_set="a&b")
    back = Robot.from_caspr(tmp_path / "b.xml", tmp_path / "c.xml", "a&b", name=robot.name)
    assert back.provenance["cable_set"] == "a&b"
    np.testing.assert_array_equal(back.anchors, robot.anchors)
    d["pulleys"][2]["zero_direction"] = [0.0, 1.0, 0.0]  # CASPR has no such field
    with pytest.raises(ValueError, match=r"cable 3's pulley has zero_direction \[0\.0, 1\.0, 0\.0\]"):
        Robot.from_dict(d).to_caspr(tmp_path / "b2.xml", tmp_path / "c2.xml")


def test_a_joint_offset_from_the_base_origin_is_refused(tmp_path):
    bodies, cables = write_model(tmp_path)
    text = bodies.read_text().replace("</physical>", "</physical><parent><num>0</num><location>0.5 0 0</location></parent>")
    bodies.write_text(text)
    with pytest.raises(ModelImportError, match=r"M_bodies\.xml:\d+: <location>: '0\.5 0 0': the link's joint is offset"):
        Robot.from_caspr(bodies, cables)
    bodies.write_text(text.replace("0.5 0 0", "0 0 0"))
    assert Robot.from_caspr(bodies, cables).n_cables > 0


# --- bad files: one line naming the file, the line and the element; nothing written -----------------

def run_import(*args):
    return subprocess.run([sys.executable, "-m", "taut.cli", "import", *map(str, args)], capture_output=True, text=True)


def break_file(tmp_path, kind):
    bodies, cables = write_model(tmp_path)
    text = cables.read_text()
    if kind == "truncated":
        cables.write_text(text[: len(text) // 2])
        return bodies, cables, r"M_cables\.xml:\d+: not valid XML inside <\w+> \(line \d+\): (unclosed token|no element found)"
    if kind == "missing element":
        cables.write_text(text.replace("<force_max>103</force_max>", "", 1))
        return bodies, cables, r"M_cables\.xml:\d+: <properties>: missing element <force_max>"
    if kind == "non-numeric location":
        cables.write_text(text.replace("<location>3 0 0</location>", "<location>3 O 0</location>", 1))
        return bodies, cables, r"M_cables\.xml:\d+: <location>: '3 O 0' is not a list of numbers \('O'\)"
    if kind == "unsupported cable type":
        cables.write_text(text.replace('<cable_ideal name="c2"', '<cable_linear_spring name="c2"', 1)
                          .replace("</cable_ideal>\n    <cable_ideal name=\"c3\"", "</cable_linear_spring>\n    <cable_ideal name=\"c3\"", 1))
        return bodies, cables, r"M_cables\.xml:\d+: <cable_linear_spring>: unsupported cable type"
    if kind == "multi-link model":
        b = bodies.read_text()
        link = b[b.index("    <link_rigid"):b.index("  </links>")]
        bodies.write_text(b.replace("  </links>", link.replace('num="1"', 'num="2"') + "  </links>"))
        return bodies, cables, r"M_bodies\.xml:\d+: <link_rigid>: a multi-link model \(2 links\)"
    if kind == "cable through three points":
        cables.write_text(text.replace("<attachment><link>1</link><location>-0.1 -0.2 -0.05</location></attachment>",
                                       "<attachment><link>1</link><location>-0.1 -0.2 -0.05</location></attachment>"
                                       "<attachment><link>1</link><location>0 0 0</location></attachment>", 1))
        return bodies, cables, r"M_cables\.xml:\d+: <attachment>: a cable routed through 3 points"
    raise AssertionError(kind)


@pytest.mark.parametrize("kind", ["truncated", "missing element", "non-numeric location", "unsupported cable type",
                                  "multi-link model", "cable through three points"])
def test_bad_caspr_file_is_one_line_naming_file_line_and_element(tmp_path, kind):
    bodies, cables, message = break_file(tmp_path, kind)
    with pytest.raises(ModelImportError, match=message):
        Robot.from_caspr(bodies, cables)
    out = tmp_path / "robot.yaml"
    done = run_import("caspr", bodies, cables, "-o", out)
    assert done.returncode == 2
    assert done.stdout == ""
    lines = done.stderr.strip().splitlines()
    assert len(lines) == 1, done.stderr
    assert lines[0].startswith("taut import: error: M_")
    import re
    assert re.search(message, lines[0]), lines[0]
    assert not out.exists()


def test_line_numbers_point_at_the_element(tmp_path):
    bodies, cables, _ = break_file(tmp_path, "non-numeric location")
    with pytest.raises(ModelImportError) as caught:
        Robot.from_caspr(bodies, cables)
    line = int(str(caught.value).split(":")[1])
    assert "3 O 0" in cables.read_text().splitlines()[line - 1]


def test_taut_import_writes_the_robot(tmp_path):
    out = tmp_path / "caroca.yaml"
    done = run_import("caspr", *fixture_files("CAROCA"), "--cable-set", "with_rotating_pulleys", "--name", "c", "-o", out)
    assert done.returncode == 0, done.stderr
    assert "8 of 8, radius 0.045 m pulleys" in done.stdout
    robot = Robot.load(out)
    assert robot.has_pulleys and robot.name == "c"
    assert yaml.safe_load(out.read_text())["pulleys"][0] == {"radius": 0.045, "axis": [0.0, 0.0, 1.0]}
    assert robot.inertia is not None
    done = run_import("caspr", *fixture_files("CAROCA"), "--no-inertia", "-o", out)
    assert done.returncode == 0, done.stderr
    assert Robot.load(out).inertia is None and Robot.load(out).mass == 150
    done = run_import("wirex", WIREX, "--no-inertia")
    assert done.returncode == 2 and "--no-inertia applies to CASPR models" in done.stderr


@pytest.mark.parametrize("name, feasible_at_home", [("fast", False), ("nist-robocrane", True)])
def test_robots_without_redundancy_have_unique_tensions(name, feasible_at_home):
    # m = n: the tensions are A⁻¹·w, feasible exactly when they are within the limits. FAST at
    # CASPR's home pose (z = 100 m) needs 98.4 kN per cable, below CASPR's 120 kN minimum.
    robot = Robot.load(taut.model_path(name))
    R = robot.home_orientation
    A = robot.structure_matrix(robot.home_position, R)
    w = robot.wrench(orientation=R)
    T = np.linalg.solve(A, w)
    within = bool(np.all(T >= robot.t_min) and np.all(T <= robot.t_max))
    assert within == feasible_at_home
    result = taut.solve(A, w, robot.t_min, robot.t_max, method="closed-form")
    assert result.ok == within, result
    if within:
        np.testing.assert_allclose(result.tensions, T, rtol=1e-9)


# --- WireX -------------------------------------------------------------------------------------------

WIREX = pathlib.Path(__file__).parent.parent / "data" / "wirex" / "ipanema1-pulleys.wcrfx"


def test_wirex_model_reads_chains_pulley_frames_mass_and_limits():
    # tests/data/wirex/ipanema1-pulleys.wcrfx is ours: IPAnema 1's geometry in WireX's format with
    # 0.045 m pulleys, swivel axes up for the top winches and down for the bottom ones
    robot = Robot.from_wirex(WIREX)
    ipanema = Robot.load(taut.model_path("ipanema-1"))
    np.testing.assert_array_equal(robot.anchors, ipanema.anchors)
    np.testing.assert_array_equal(robot.attachments, ipanema.attachments)
    np.testing.assert_array_equal(robot.t_max, ipanema.t_max)
    assert robot.mass == 25.0 and robot.name == "IPAnema 1 with pulleys"
    assert [p["axis"] for p in robot.pulleys] == [[0.0, 0.0, 1.0]] * 4 + [[0.0, 0.0, -1.0]] * 4
    assert all(p["radius"] == 0.045 and p["zero_direction"] == [1.0, 0.0, 0.0] for p in robot.pulleys)
    # the pulleys turn the cables: the columns of A differ from the fixed-anchor ones
    A, A0 = robot.structure_matrix([0.3, 0.2, 1.1]), ipanema.structure_matrix([0.3, 0.2, 1.1])
    assert 1e-3 < np.abs(A - A0).max() < 0.2
    replaced = Robot.from_wirex(WIREX, t_min=5.0, t_max=500.0, mass=False)
    assert replaced.t_min.tolist() == [5.0] * 8 and replaced.mass is None


@pytest.mark.parametrize("edit, message", [
    (lambda s: s[: len(s) // 2], r"ipanema1-pulleys\.wcrfx:\d+: not valid XML"),
    (lambda s: s.replace(' y="-1.5" z="2.0"', ' y="-1.5"', 1), r"ipanema1-pulleys\.wcrfx:\d+: <base>: missing attribute 'z'"),
    (lambda s: s.replace('x="0.06" y="0.06"', 'x="0,06" y="0.06"', 1),
     r"ipanema1-pulleys\.wcrfx:\d+: <platform x>: '0,06' is not a number"),
    (lambda s: s.replace('    <limits fmin="0" fmax="720"/>\n', ""), r"ipanema1-pulleys\.wcrfx:3: <robot>: no cable force limits"),
    (lambda s: s.replace("  </robot>", '    <platform id="1" mass="2"/>\n  </robot>'),
     r"ipanema1-pulleys\.wcrfx:\d+: <platform>: 2 platforms"),
    (lambda s: s.replace('motionpattern="3R3T"', 'motionpattern="2R3T"'), r"<robot>: motionpattern = '2R3T' is not imported"),
    (lambda s: s.replace('<chain id="1" platform_id="1"', '<chain id="1" platform_id="2"', 1),
     r"ipanema1-pulleys\.wcrfx:9: <chain>: platform_id = '2', where an earlier chain has 1: taut imports robots with one"),
    (lambda s: s.replace('a31="0" a32="0" a33="1"', 'a31="0" a32="0" a33="0"', 1),
     r"ipanema1-pulleys\.wcrfx:6: <base>: the pulley frame a11 … a33 is not a rotation"),
    (lambda s: s.replace('a11="1" a12="0"', 'a11="2" a12="0"', 1),
     r"ipanema1-pulleys\.wcrfx:6: <base>: the pulley frame a11 … a33 is not a rotation .*: 2 0 0 0 1 0 0 0 1"),
])
def test_bad_wirex_file_is_one_line_naming_file_line_and_element(tmp_path, edit, message):
    bad = tmp_path / WIREX.name
    bad.write_text(edit(WIREX.read_text()))
    with pytest.raises(ModelImportError, match=message):
        Robot.from_wirex(bad)
    out = tmp_path / "robot.yaml"
    done = run_import("wirex", bad, "-o", out)
    assert done.returncode == 2 and len(done.stderr.strip().splitlines()) == 1, done.stderr
    assert not out.exists()


def test_wirex_chains_may_name_their_one_platform_by_any_id(tmp_path):
    renumbered = tmp_path / WIREX.name  # the same name: the file's name is part of the description
    renumbered.write_text(WIREX.read_text().replace('platform_id="1"', 'platform_id="0"'))
    assert Robot.from_wirex(renumbered) == Robot.from_wirex(WIREX)


def test_taut_import_wirex(tmp_path):
    out = tmp_path / "r.yaml"
    done = run_import("wirex", WIREX, "--t-max", "700", "-o", out)
    assert done.returncode == 0, done.stderr
    robot = Robot.load(out)
    assert robot.t_max.tolist() == [700.0] * 8 and robot.has_pulleys


def inertia_xml(ref, xx, yy, zz, xy, xz, yz):
    return (f'<inertia ref="{ref}"><Ixx>{xx}</Ixx><Iyy>{yy}</Iyy><Izz>{zz}</Izz><Ixy>{xy}</Ixy><Ixz>{xz}</Ixz>'
            f'<Iyz>{yz}</Iyz></inertia>')


def test_caspr_inertia_about_the_com_or_the_joint(tmp_path):
    physical = "<mass>2</mass><com_location>0.1 0.2 0.3</com_location>"
    com = Robot.from_caspr(*write_model(tmp_path, physical + inertia_xml("com", 0.5, 0.6, 0.7, 0.01, 0.02, 0.03)))
    # CASPR's parser puts Ixy, Ixz, Iyz into the tensor as they are
    want = np.array([[0.5, 0.01, 0.02], [0.01, 0.6, 0.03], [0.02, 0.03, 0.7]])
    np.testing.assert_array_equal(com.inertia, want)
    # about the joint: the same body's tensor moved by the parallel-axis theorem, I_O = I_G + m(|r|²·1 − r·rᵀ)
    r = np.array([0.1, 0.2, 0.3])
    about_joint = want + 2 * (r @ r * np.eye(3) - np.outer(r, r))
    joint = Robot.from_caspr(*write_model(tmp_path, physical + inertia_xml("joint", *np.diag(about_joint),
                                                                            about_joint[0, 1], about_joint[0, 2],
                                                                            about_joint[1, 2])))
    np.testing.assert_allclose(joint.inertia, want, atol=1e-15)
    assert Robot.from_caspr(*write_model(tmp_path, physical + inertia_xml("com", 1, 1, 1, 0, 0, 0)),
                            inertia=False).inertia is None
    with pytest.raises(ModelImportError, match=r"<inertia>: ref = 'body'"):
        Robot.from_caspr(*write_model(tmp_path, physical + inertia_xml("body", 1, 1, 1, 0, 0, 0)))
    with pytest.raises(taut.RobotFileError, match=r"break the triangle inequality"):
        Robot.from_caspr(*write_model(tmp_path, physical + inertia_xml("com", 1, 1, 3, 0, 0, 0)))


def test_caspr_planar_inertia_keeps_izz(tmp_path):
    cables = "\n".join(f"""    <cable_ideal name="c{i}" attachment_reference="joint">
      <properties><force_min>1</force_min><force_max>100</force_max></properties>
      <attachments>
        <attachment><link>0</link><location>{x} {y} 0</location></attachment>
        <attachment><link>1</link><location>{px} {py} 0</location></attachment>
      </attachments>
    </cable_ideal>""" for i, (x, y, px, py) in enumerate([(0, 0, -0.1, -0.1), (2, 0, 0.1, -0.1), (2, 2, 0.1, 0.1),
                                                          (0, 2, -0.1, 0.1)]))
    robot = Robot.from_caspr(*write_model(
        tmp_path, "<mass>3</mass><com_location>0 0 0</com_location>" + inertia_xml("com", 0.2, 0.3, 0.4, 0, 0, 0),
        joint='<joint type="PLANAR_XY" q_initial="1 1 0"/>', cables=cables))
    assert robot.kind == "planar" and robot.inertia == 0.4
