"""CASPR models (``*_bodies.xml`` and ``*_cables.xml``) to taut robots, and back.

CASPR (D. Lau et al., https://github.com/darwinlau/CASPR) describes a robot in two files; their
structure is defined by CASPR's parser (``src/Model/...``), which this module follows:

- bodies: ``<bodies_system>`` → ``<links>`` → one ``<link_rigid>`` with ``<joint type=...
  q_initial=...>`` and ``<physical>`` (``mass``, ``com_location``, optionally ``<inertia
  ref="com|joint">`` with ``Ixx Iyy Izz Ixy Ixz Iyz``, ...). Joint types imported:
  ``SPATIAL_EULER_XYZ`` (q = [x y z a b g], orientation R = Rx(a)·Ry(b)·Rz(g)) → ``spatial``;
  ``PLANAR_XY`` (q = [x y θ], R = Rz(θ)) → ``planar``; ``TRANSLATIONAL_XYZ`` → ``point3``.
- cables: ``<cables default_cable_set=...>`` → ``<cable_set id=...>`` → ``<cable_ideal name
  attachment_reference="joint|com">`` with ``<properties>`` (``force_min``, ``force_max``) and
  ``<attachments>``: two ``<attachment>`` (``<link>`` 0 for the frame, 1 for the platform,
  ``<location>x y z</location>``), or a ``<base_rotating_pulley>`` (``fixed_location``,
  ``pulley_radius``, ``cable_entry_vector``) followed by the platform's ``<attachment>``.

The mapping to taut (stated in each imported robot's ``provenance.conventions``):

- taut's platform reference point p is CASPR's joint position (q's translation); platform points
  are relative to it: ``attachment_reference="com"`` locations are moved by ``com_location``
  (CASPR's r_PA = r_PG + r_GA), ``"joint"`` ones are taken as they are.
- Orientation: CASPR's R = Rx(a)·Ry(b)·Rz(g) is a rotation matrix like any other; taut's
  ``home_pose.orientation`` holds the same R as taut's Z-Y-X angles (``taut.euler_zyx``), and
  ``caspr_rotation(a, b, g)`` turns CASPR angles into the matrix ``Robot.structure_matrix`` takes.
  CASPR's own structure matrix is in its generalised (Euler-rate) coordinates: compare geometry,
  not its matrices.
- Gravity: CASPR's is 9.81 m/s² along −z in the base frame; for a ``PLANAR_XY`` model it is
  perpendicular to the plane of motion, so the taut robot has ``gravity: [0, 0]``.
- The pulley's ``fixed_location`` is taut's frame anchor and ``cable_entry_vector`` its axis.
- Inertia: CASPR's parser puts Ixx … Iyz into the tensor as they are, [[Ixx Ixy Ixz] [Ixy Iyy Iyz]
  [Ixz Iyz Izz]] (the off-diagonal entries are the tensor's, not products of inertia of the opposite
  sign), in the link frame: taut's ``inertia``, about the centre of mass in the platform frame.
  ``ref="joint"`` gives it about the joint, moved to the centre of mass as CASPR does (parallel
  axes: I_G = I_O − m·(|r_G|²·1 − r_G·r_Gᵀ)). A planar model keeps I_zz.

Not imported (an error naming the file, line and element; nothing is half imported): several
links, other joint types, cables other than ``cable_ideal`` (springs, variable stiffness), cables
routed through more than two points, screw-drive pulleys, points off the plane of a planar model.
"""

from __future__ import annotations

import math
import pathlib
from xml.sax.saxutils import escape, quoteattr

import numpy as np

from ..kinematics import euler_zyx
from ._xml import Element, ModelImportError, parse

__all__ = ["read_caspr", "write_caspr", "caspr_rotation", "CASPR_URL"]

CASPR_URL = "https://github.com/darwinlau/CASPR"

_JOINTS = {"SPATIAL_EULER_XYZ": "spatial", "PLANAR_XY": "planar", "TRANSLATIONAL_XYZ": "point3"}
_GRAVITY = 9.81
_CONVENTIONS = {
    "spatial": "CASPR joint SPATIAL_EULER_XYZ, q = [x y z a b g], R = Rx(a)·Ry(b)·Rz(g); taut's home_pose "
               "holds the same R as Z-Y-X angles. Platform points relative to the joint (com-referenced "
               "locations moved by com_location). Gravity 9.81 m/s² along -z.",
    "planar": "CASPR joint PLANAR_XY, q = [x y theta], R = Rz(theta). Platform points relative to the joint "
              "(com-referenced locations moved by com_location). CASPR's gravity (-z) is perpendicular to "
              "the plane of motion: gravity [0, 0].",
    "point3": "CASPR joint TRANSLATIONAL_XYZ, q = [x y z]. Gravity 9.81 m/s² along -z.",
}


def caspr_rotation(a: float, b: float, g: float) -> np.ndarray:
    """CASPR's SPATIAL_EULER_XYZ orientation R = Rx(a)·Ry(b)·Rz(g) (radians) as a (3, 3) matrix."""
    ca, sa, cb, sb, cg, sg = math.cos(a), math.sin(a), math.cos(b), math.sin(b), math.cos(g), math.sin(g)
    rx = np.array([[1.0, 0.0, 0.0], [0.0, ca, -sa], [0.0, sa, ca]])
    ry = np.array([[cb, 0.0, sb], [0.0, 1.0, 0.0], [-sb, 0.0, cb]])
    rz = np.array([[cg, -sg, 0.0], [sg, cg, 0.0], [0.0, 0.0, 1.0]])
    return rx @ ry @ rz


def _link(bodies: Element):
    """The one rigid link of a bodies file."""
    links = bodies if bodies.tag == "links" else bodies.require("links")
    if bodies.tag not in ("bodies_system", "links"):
        bodies.fail("not a CASPR bodies file: the root element is <bodies_system>")
    rigid = []
    for child in links.children:
        if child.tag != "link_rigid":
            child.fail(f"unsupported link type: taut imports models of one <link_rigid>")
        rigid.append(child)
    if not rigid:
        links.fail("no <link_rigid>: the model has no platform")
    if len(rigid) > 1:
        rigid[1].fail(f"a multi-link model ({len(rigid)} links): taut imports single-link models (one platform)")
    return rigid[0]


def _in_plane(element: Element, point: list[float], kind: str) -> list[float]:
    if kind != "planar":
        return point
    if abs(point[2]) > 1e-12:
        element.fail(f"{element.text!r}: a point of a PLANAR_XY model lies in z = 0")
    return point[:2]


def _bodies(path) -> dict:
    root = parse(path)
    link = _link(root)
    joint = link.require("joint")
    joint_type = joint.attrib.get("type")
    if joint_type not in _JOINTS:
        joint.fail(f"joint type {joint_type!r} is not imported; taut imports {', '.join(_JOINTS)}")
    kind = _JOINTS[joint_type]
    physical = link.require("physical")
    mass = physical.require("mass").positive("the mass")
    com_element = physical.require("com_location")
    com = _in_plane(com_element, com_element.numbers(3), kind)
    if kind == "point3" and any(com):
        com_element.fail(f"{com_element.text!r}: a TRANSLATIONAL_XYZ point mass has its centre of mass at its point")
    inertia = _inertia(physical, kind, mass, com)
    parent = link.find("parent")
    location = None if parent is None else parent.find("location")
    if location is not None and any(location.numbers(3)):
        location.fail(f"{location.text!r}: the link's joint is offset from the base frame's origin; taut imports "
                      f"links jointed at the origin (0 0 0)")
    home = None
    q = joint.attribute_numbers("q_initial", {"spatial": 6, "planar": 3, "point3": 3}[kind])
    if q is not None:
        if kind == "spatial":
            home = {"position": q[:3], "orientation": [x + 0.0 for x in euler_zyx(caspr_rotation(*q[3:]))]}
        elif kind == "planar":
            home = {"position": q[:2], "orientation": q[2]}
        else:
            home = {"position": q}
    return {"kind": kind, "mass": mass, "com": com, "inertia": inertia, "home": home, "joint": joint_type}


def _inertia(physical: Element, kind: str, mass: float, com: list[float]):
    """The ``<inertia>`` of a link about its centre of mass (see the module docstring), or None."""
    element = physical.find("inertia")
    if element is None or kind == "point3":
        return None
    reference = element.attrib.get("ref")
    if reference not in ("com", "joint"):
        element.fail(f"ref = {reference!r}: the inertia is about the 'com' or the 'joint'")
    entries = {name: element.require(name).number() for name in ("Ixx", "Iyy", "Izz", "Ixy", "Ixz", "Iyz")}
    tensor = np.array([[entries["Ixx"], entries["Ixy"], entries["Ixz"]],
                       [entries["Ixy"], entries["Iyy"], entries["Iyz"]],
                       [entries["Ixz"], entries["Iyz"], entries["Izz"]]])
    if reference == "joint":
        r = np.array(list(com) + [0.0] * (3 - len(com)))
        tensor = tensor - mass * (r.dot(r) * np.eye(3) - np.outer(r, r))
    if kind == "planar":
        return float(tensor[2, 2])
    return (tensor + 0.0).tolist()


def _cable_set(root: Element, cable_set: str | None) -> Element:
    if root.tag != "cables":
        root.fail("not a CASPR cables file: the root element is <cables>")
    sets = root.all("cable_set")
    ids = [s.attrib.get("id", "") for s in sets]
    if not sets:
        root.fail("no <cable_set>")
    wanted = cable_set if cable_set is not None else root.attrib.get("default_cable_set")
    if wanted is None:
        if len(sets) == 1:
            return sets[0]
        root.fail(f"no default_cable_set and {len(sets)} cable sets ({', '.join(ids)}): name one")
    if wanted not in ids:
        root.fail(f"no cable set {wanted!r}; the sets are: {', '.join(ids)}")
    return sets[ids.index(wanted)]


def _cable(cable: Element, kind: str, com: list[float]):
    """(anchor, attachment, pulley or None, t_min, t_max) of one <cable_ideal>."""
    if cable.tag != "cable_ideal":
        cable.fail("unsupported cable type: taut imports <cable_ideal> cables (no springs, no variable stiffness)")
    reference = cable.attrib.get("attachment_reference")
    if reference not in ("joint", "com"):
        cable.fail(f"attachment_reference = {reference!r}: must be 'joint' or 'com'")
    properties = cable.require("properties")
    t_min = properties.require("force_min").number()
    t_max = properties.require("force_max").number()
    attachments = cable.require("attachments")
    points = attachments.children
    if len(points) < 2:
        attachments.fail(f"{len(points)} attachment(s): a cable joins two points")
    if len(points) > 2:
        points[2].fail(f"a cable routed through {len(points)} points: taut imports cables with two ends")
    pulley = None
    anchor = attachment = None
    for index, point in enumerate(points):
        if point.tag == "base_rotating_pulley":
            if index != 0:
                point.fail("a base pulley must be the cable's first attachment (on the frame)")
            fixed = point.require("fixed_location")
            anchor = _in_plane(fixed, fixed.numbers(3), kind)
            radius = point.require("pulley_radius").positive("the pulley radius")
            entry = point.require("cable_entry_vector")
            axis = _in_plane(entry, entry.numbers(3), kind)
            if not any(axis):
                entry.fail(f"{entry.text!r}: the cable entry vector must not be zero")
            pulley = {"radius": radius, "axis": axis}
            continue
        if point.tag != "attachment":
            point.fail("unsupported attachment type: taut imports <attachment> and <base_rotating_pulley>")
        link_element = point.require("link")
        link = link_element.number()
        if link not in (0.0, 1.0):
            link_element.fail(f"{link_element.text!r}: link 0 (the frame) or 1 (the platform) in a single-link model")
        location = point.require("location")
        xyz = location.numbers(3)
        if link == 1.0:
            if attachment is not None:
                link_element.fail("both ends of the cable are on the platform")
            if reference == "com":
                xyz = [x + c for x, c in zip(xyz, com + [0.0] * (3 - len(com)))]
            attachment = _in_plane(location, xyz, kind)
        else:
            if anchor is not None:
                link_element.fail("both ends of the cable are on the frame")
            anchor = _in_plane(location, xyz, kind)
    if attachment is None:
        attachments.fail("no attachment on the platform (link 1)")
    return anchor, attachment, pulley, t_min, t_max


def read_caspr(bodies_xml, cables_xml, cable_set: str | None = None, *, name: str | None = None,
               mass: bool = True, inertia: bool = True) -> dict:
    """The robot dict (taut's robot-file format) of a CASPR model; see the module docstring.

    cable_set: the cable set's id (default: the file's default_cable_set). name: the robot's name
    (default from the files and the set). mass: False leaves the mass out (for a model whose mass
    is a placeholder, and the inertia with it). inertia: False leaves the inertia out (a placeholder
    one, e.g. the identity ``write_caspr`` writes for a robot without one). Raises ModelImportError (``file:line: <element>: ...``) for what it cannot
    import; the dict is then checked by ``Robot.from_dict``.
    """
    bodies_path, cables_path = pathlib.Path(bodies_xml), pathlib.Path(cables_xml)
    body = _bodies(bodies_path)
    kind = body["kind"]
    root = parse(cables_path)
    chosen = _cable_set(root, cable_set)
    if not chosen.children:
        chosen.fail("the cable set has no cables")
    anchors, attachments, pulleys, t_min, t_max = [], [], [], [], []
    for cable in chosen.children:
        anchor, attachment, pulley, lo, hi = _cable(cable, kind, body["com"])
        anchors.append(anchor)
        attachments.append(attachment)
        pulleys.append(pulley)
        t_min.append(lo)
        t_max.append(hi)
    set_id = chosen.attrib.get("id", "")
    model = cables_path.name[: -len("_cables.xml")] if cables_path.name.endswith("_cables.xml") else cables_path.stem
    d = {
        "name": name or f"{model}-{set_id}",
        "description": f"Imported from CASPR model {model}, cable set {set_id!r}.",
        "source": f"CASPR (D. Lau et al., {CASPR_URL}), model {model}.",
        "kind": kind,
        "frame_anchors": anchors,
        "platform_attachments": attachments,
    }
    if any(p is not None for p in pulleys):
        d["pulleys"] = pulleys
    d["tension_limits"] = {"min": _collapse(t_min), "max": _collapse(t_max)}
    if mass:
        d["mass"] = body["mass"]
    d["center_of_mass"] = body["com"] if kind != "point3" else [0.0, 0.0, 0.0]
    if mass and inertia and body["inertia"] is not None:
        d["inertia"] = body["inertia"]
    d["gravity"] = [0.0, 0.0] if kind == "planar" else [0.0, 0.0, -_GRAVITY]
    if body["home"] is not None:
        d["home_pose"] = body["home"]
    d["provenance"] = {
        "project": "CASPR", "url": CASPR_URL, "files": [bodies_path.name, cables_path.name],
        "cable_set": set_id, "conventions": _CONVENTIONS[kind],
    }
    return d


def _collapse(values: list[float]):
    return values[0] if all(v == values[0] for v in values) else values


def write_caspr(robot, bodies_xml, cables_xml, cable_set: str = "original") -> None:
    """Writes a taut robot as a CASPR model (one link, ideal cables, attachment_reference joint):
    the inverse of ``read_caspr`` for what both describe. Point masses are written as
    TRANSLATIONAL_XYZ, planar robots as PLANAR_XY (z = 0); the inertia about the centre of mass
    (ref="com"), the identity for a robot without one (CASPR needs one: read it back with
    ``inertia=False``). A robot with a mass whose gravity CASPR cannot express (anything but 9.81
    m/s² along -z; in-plane gravity of a planar robot) is a ValueError, as is a 2-D point mass."""
    kind = robot.kind
    if kind == "point2":
        raise ValueError(f"robot {robot.name!r}: a 2-D point mass has no CASPR joint; make it 'planar' or 'point3'")
    joint = {v: k for k, v in _JOINTS.items()}[kind]
    caspr_gravity = [0.0, 0.0] if kind == "planar" else [0.0, 0.0, -_GRAVITY]
    if robot.mass is not None and robot.gravity.tolist() != caspr_gravity:
        raise ValueError(
            f"robot {robot.name!r}: gravity {robot.gravity.tolist()} cannot be written for CASPR, whose gravity is "
            f"9.81 m/s² along -z (for a PLANAR_XY model, perpendicular to the plane: {caspr_gravity})"
        )

    def xyz(point):
        point = list(point) + [0.0] * (3 - len(point))
        return " ".join(repr(float(x)) for x in point)

    home = robot.to_dict().get("home_pose")
    q = ""
    if home is not None:
        if kind == "spatial":
            R = robot.home_orientation
            a, b, g = _caspr_angles(np.eye(3) if R is None else R)
            q = f' q_initial="{xyz(home["position"])} {a!r} {b!r} {g!r}"'
        elif kind == "planar":
            x, y = (float(v) for v in home["position"])
            q = f' q_initial="{x!r} {y!r} {float(home.get("orientation") or 0.0)!r}"'
        else:
            q = f' q_initial="{xyz(home["position"])}"'
    _check_zero_directions(robot)
    mass = robot.mass if robot.mass is not None else 1.0
    pathlib.Path(bodies_xml).write_text(
        '<?xml version="1.0" encoding="utf-8"?>\n<bodies_system>\n  <links>\n'
        f'    <link_rigid num="1" name={quoteattr(robot.name)}>\n      <joint type="{joint}"{q}/>\n'
        f'      <physical>\n        <mass>{mass!r}</mass>\n        <com_location>{xyz(robot.center_of_mass)}</com_location>\n'
        f'        <end_location>0 0 0</end_location>\n        <inertia ref="com">{_inertia_xml(robot)}</inertia>\n'
        '      </physical>\n'
        '      <parent><num>0</num><location>0 0 0</location></parent>\n    </link_rigid>\n  </links>\n</bodies_system>\n',
        encoding="utf-8")
    lines = ['<?xml version="1.0" encoding="utf-8"?>', f'<cables default_cable_set={quoteattr(cable_set)}>',
             f'  <cable_set id={quoteattr(cable_set)}>']
    pulleys = robot.to_dict().get("pulleys") or [None] * robot.n_cables
    for i in range(robot.n_cables):
        lines += [f'    <cable_ideal name="cable {i + 1}" attachment_reference="joint">',
                  f'      <properties><force_min>{float(robot.t_min[i])!r}</force_min>'
                  f'<force_max>{float(robot.t_max[i])!r}</force_max></properties>', '      <attachments>']
        if pulleys[i] is not None:
            lines += ['        <base_rotating_pulley>', f'          <fixed_location>{xyz(robot.anchors[i])}</fixed_location>',
                      f'          <pulley_radius>{float(pulleys[i]["radius"])!r}</pulley_radius>',
                      f'          <cable_entry_vector>{xyz(pulleys[i]["axis"])}</cable_entry_vector>',
                      '        </base_rotating_pulley>']
        else:
            lines.append(f'        <attachment><link>0</link><location>{xyz(robot.anchors[i])}</location></attachment>')
        lines += [f'        <attachment><link>1</link><location>{xyz(robot.attachments[i])}</location></attachment>',
                  '      </attachments>', '    </cable_ideal>']
    lines += ['  </cable_set>', '</cables>', '']
    pathlib.Path(cables_xml).write_text("\n".join(lines), encoding="utf-8")


def _check_zero_directions(robot) -> None:
    """CASPR's pulleys have no zero_direction (where the swivel angle is 0): a robot that gives one
    other than the default would come back with other swivel angles, so it is refused."""
    if not robot.has_pulleys:
        return
    d = robot.to_dict()
    for entry in d["pulleys"]:
        if entry is not None:
            entry.pop("zero_direction", None)
    defaults = type(robot).from_dict(d).pulleys
    for i, (given, default) in enumerate(zip(robot.pulleys, defaults)):
        if given is not None and not np.allclose(given["zero_direction"], default["zero_direction"], rtol=0, atol=1e-12):
            raise ValueError(
                f"robot {robot.name!r}: cable {i + 1}'s pulley has zero_direction {given['zero_direction']}, which "
                f"CASPR's pulleys cannot hold (read back, the swivel angles would be measured from "
                f"{default['zero_direction']}); leave zero_direction out to export")


def _inertia_xml(robot) -> str:
    """The robot's inertia about the centre of mass as CASPR's Ixx … Iyz elements (the identity
    for a robot without one; a planar robot's I_zz with 1 about x and y, which its motion never uses)."""
    I = robot.inertia
    if I is None:
        I = np.eye(3)
    elif robot.kind == "planar":
        I = np.diag([1.0, 1.0, I])
    names = (("Ixx", 0, 0), ("Iyy", 1, 1), ("Izz", 2, 2), ("Ixy", 0, 1), ("Ixz", 0, 2), ("Iyz", 1, 2))
    return "".join(f"<{name}>{float(I[i, j])!r}</{name}>" for name, i, j in names)


def _caspr_angles(R: np.ndarray) -> tuple[float, float, float]:
    """(a, b, g) with Rx(a)·Ry(b)·Rz(g) = R (CASPR's own extraction, away from gimbal lock)."""
    b = math.asin(max(-1.0, min(1.0, R[0, 2])))
    g = -math.atan2(R[0, 1], R[0, 0])
    a = -math.atan2(R[1, 2], R[2, 2])
    return a, b, g
