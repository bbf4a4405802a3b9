"""Robot models: geometry, tension limits and mass of a cable-driven parallel robot.

A ``Robot`` is read from a robot file (``Robot.load``) or a dict (``Robot.from_dict``), checked once,
and never changes afterwards. It gives the structure matrix A(pose) and the wrench w the cables
must supply, the two inputs of ``taut.solve(A, w, robot.t_min, robot.t_max)``: quasi-static
(``Robot.wrench``: the weight and an external wrench) or for a motion (``Robot.dynamic_wrench``:
Newton–Euler with the mass, centre of mass and inertia, ``include/taut/dynamics.hpp``).

Kinds of robot
--------------
===========  =====  ======  =========================================================================
kind         n DOF  coords  platform
===========  =====  ======  =========================================================================
``spatial``  6      3       rigid body in space: position (x, y, z), orientation a rotation matrix
``planar``   3      2       rigid body moving in the x-y plane: position (x, y), a rotation angle
                            θ about z (radians, counter-clockwise)
``point2``   2      2       point mass in the x-y plane: position (x, y), no orientation
``point3``   3      3       point mass in space: position (x, y, z), no orientation
===========  =====  ======  =========================================================================

"coords" is the number of coordinates of every point in the file (frame anchors, platform
attachments, centre of mass, gravity) and of the platform position.

Conventions (as in the rest of taut; the maths is written in ``include/taut/types.hpp``)
-----------------------------------------------------------------------------------------
- SI units: m, rad, N, N·m, kg.
- ``frame_anchors[i]`` (b_i) is in the base frame; ``platform_attachments[i]`` (r_i^p) in the
  platform frame, whose origin is the platform reference point p.
- Column i of A is [u_i ; r_i × u_i] (spatial), [u_i ; (r_i × u_i)_z] (planar) or [u_i] (point),
  with u_i the unit vector from the attachment to the anchor and r_i = R·r_i^p.
- Orientation R = Rz(α)·Ry(β)·Rx(γ) (``taut.rotation_zyx``); a planar angle θ is Rz(θ).
- w = −(F ; M), F and M the external force and moment on the platform about p, gravity included.
- Gravity defaults to (0, 0, −9.81) m/s² for ``spatial`` and ``point3`` (z up) and to
  (0, −9.81) m/s² for ``planar`` and ``point2``: the plane of motion is vertical, y up. A planar
  robot lying on a table sets ``gravity: [0, 0]``.

Robot file format
-----------------
YAML (``.yaml``, ``.yml``) or JSON (``.json``) holding one mapping with these keys::

    name: my-robot                 # required, a non-empty string
    description: what it is        # optional text; state the cable pairing and poses used
    source: citation               # optional text: where the geometry comes from
    kind: spatial                  # required: spatial, planar, point2 or point3
    frame_anchors:                 # required: m points, one per cable, in cable order
      - [0.0, 0.0, 1.0]
      - ...
    platform_attachments:          # m points in the platform frame, same order; required for
      - [-0.15, -0.10, 0.05]       # spatial and planar; for point2 / point3 omit it or give
      - ...                        # all zeros
    attachment_reference: reference_point  # optional: the platform attachments are measured from
                                   # the reference point p (default) or from center_of_mass
    pulleys:                       # optional: per cable, null or a swivelling pulley whose
      - radius: 0.045              #   cable enters at the frame anchor along axis (m > 0;
        axis: [0, 0, 1]            #   the axis need not be unit length); zero_direction,
        zero_direction: [1, 0, 0]  #   optional, is where the swivel angle is 0 (default below)
      - null
      - ...
    tension_limits:                # required; N
      min: 1.0                     # a scalar for every cable, or a list of m values
      max: [540, 540, 540, 540, 540, 540, 540, 540]
    mass: 2.5                      # optional, kg, > 0; without it gravity contributes nothing
    center_of_mass: [0, 0, 0.01]   # optional, platform frame, m; default the reference point
    inertia:                       # optional, kg·m²: the inertia tensor about the centre of mass,
      - [0.0675, 0.0, 0.0]         #   in the platform frame (spatial: 3 x 3, the tensor's own
      - [0.0, 0.135, 0.0]          #   entries, off-diagonals = −∫xy dm; planar: one number, I_zz
      - [0.0, 0.0, 0.1755]         #   about the axis through the centre of mass ⊥ the plane);
                                   #   needs mass; used by dynamic_wrench (angular motion)
    gravity: [0, 0, -9.81]         # optional, m/s²; default see above
    platform_shape:                # optional: the platform's body for cable–platform interference,
      vertices:                    #   the convex hull of these points (platform frame, m; up to 32);
        - [-0.15, -0.10, -0.05]    #   default the hull of the attachments. No attachment may lie
        - ...                      #   inside it (its cable would always enter the body)
    home_pose:                     # optional: the model's reference pose, the CLI's default
      position: [0, 0, 1]          #   m
      orientation: [0, 0, 0]       #   spatial: Z-Y-X Euler angles (α, β, γ), rad; planar: θ, rad
    provenance:                    # optional: where the numbers were transcribed from
      project: CASPR               #   strings: project, url, commit (quote it), cable_set,
      files: [path/in/project.xml] #   conventions, notes; files a list of paths, commits
      commits: ["16386930..."]     #   (optional) the commit each file was read at

Pulleys (the maths is written in ``include/taut/pulley.hpp``): the pulley plane holds the axis
and the platform attachment, the cable leaves the pulley at the tangent point, and its direction
from there is what enters A; lengths (``Robot.cable_lengths``) include the wound arc. The default
zero direction is, in space, the base axis (x, then y, then z) least aligned with the pulley axis,
made perpendicular to it; in the plane, the axis turned by +90° about z. ``to_dict`` gives the
pulleys as written (``Robot.pulleys`` the resolved unit vectors).

Rules checked on load (a ``RobotFileError`` names the field and the value; loaded from a file, the
message starts with the file name, e.g.
``ouyang-shang-2016.yaml: tension_limits.min[3] = -1.0: limits must be non-negative``):

- every required key is present and no other key appears (typo protection); a key given twice is
  an error too;
- numbers are real numbers (not text, not booleans) and finite; points have the kind's number of
  coordinates; ``platform_attachments`` has as many points as ``frame_anchors``;
- 1 ≤ m ≤ 16, and m ≥ n: fewer cables than DOF can never balance every wrench. m = n is accepted
  (a suspended robot kept taut by gravity can work with it); taut's exact LP methods need m > n
  (see ``taut.methods()``), the closed forms and min-norm take m = n too;
- a point mass's attachments are all zero and its centre of mass is zero; a spatial robot's
  attachments do not all lie on one line and a planar robot's are not all one point (the robot
  could then never resist a moment about that line or point: at every pose rank A < n; such a
  robot is a point mass);
- no two cables are the same cable: the same frame anchor *and* the same platform attachment
  (within 1e-12 m). Two cables may share a frame anchor (two cables leaving one pulley) or a
  platform attachment (IPAnema 1 joins two cables at each of its four platform points): their
  columns of A still differ;
- tension limits are non-negative and t_min[i] ≤ t_max[i] for every cable;
- ``mass`` > 0;
- ``inertia`` needs a ``mass`` and a platform that rotates (not a point mass); a spatial tensor is
  symmetric (to 1e-12 of its largest entry), positive semi-definite, and its principal moments
  λ₁ ≤ λ₂ ≤ λ₃ satisfy the triangle inequality λ₁ + λ₂ ≥ λ₃ (every mass distribution does:
  λ_i + λ_j − λ_k = 2∫x_k² dm ≥ 0); a planar I_zz is ≥ 0. The error names the entry or gives the
  principal moments, e.g. ``inertia[0][1] = 0.5 but inertia[1][0] = 0.4: the inertia tensor must
  be symmetric``;
- a pulley's radius is > 0, its axis is not zero and its zero direction not parallel to the axis;
  ``pulleys`` has one entry per cable.

YAML note: plain YAML 1.1 (PyYAML) reads ``1e3`` or ``2.5e-2`` as text; robot files accept these
as numbers, as YAML 1.2 and JSON do.
"""

from __future__ import annotations

import difflib
import json
import numbers
import os
import pathlib
import re
from collections.abc import Mapping
from importlib import resources
from typing import NamedTuple

import numpy as np
import yaml

from . import _core
from ._checks import flag, limits, real_array, real_scalar
from .kinematics import check_rotation, rotation_zyx

__all__ = ["Robot", "RobotFileError", "CableRuns", "KINDS", "model_path", "shipped_models"]

#: kind → (n DOF, coordinates per point)
KINDS = {"spatial": (6, 3), "planar": (3, 2), "point2": (2, 2), "point3": (3, 3)}

_CORE_KIND = {
    "spatial": _core.PlatformKind.SPATIAL,
    "planar": _core.PlatformKind.PLANAR,
    "point2": _core.PlatformKind.POINT_2D,
    "point3": _core.PlatformKind.POINT_3D,
}

_GRAVITY = {"spatial": (0.0, 0.0, -9.81), "point3": (0.0, 0.0, -9.81), "planar": (0.0, -9.81), "point2": (0.0, -9.81)}

_REQUIRED = ("name", "kind", "frame_anchors", "tension_limits")
# every key of a robot file, in the order to_dict writes them
_KEYS = (
    "name", "description", "source", "kind", "frame_anchors", "platform_attachments", "attachment_reference", "pulleys",
    "tension_limits", "mass", "center_of_mass", "inertia", "gravity", "home_pose", "provenance", "platform_shape",
)
# what platform_attachments are measured from
_REFERENCES = ("reference_point", "center_of_mass")
_LIMIT_KEYS = ("min", "max")
_PULLEY_KEYS = ("radius", "axis", "zero_direction")
_HOME_KEYS = ("position", "orientation")
_PROVENANCE_KEYS = ("project", "url", "files", "commits", "commit", "cable_set", "conventions", "notes")

# Two points closer than this (m) are the same point.
_SAME_POINT = 1e-12

# Rounding allowed in the inertia checks, relative to the tensor's largest entry.
_INERTIA_ROUNDING = 1e-12


class RobotFileError(ValueError):
    """A robot file or dict that is not a valid robot. The message names the field and the value,
    and starts with the file name when the robot was loaded from a file."""


def _fail(message: str):
    raise RobotFileError(message)


def _show(value) -> str:
    """A short rendering of a value for an error message."""
    if isinstance(value, np.ndarray):
        value = value.tolist()
    text = repr(value)
    return text if len(text) <= 80 else text[:77] + "..."


def _suggest(word, choices) -> str:
    if not isinstance(word, str):
        return ""
    close = difflib.get_close_matches(word, choices, n=1)
    return f" (did you mean {close[0]!r}?)" if close else ""


def _is_real(x) -> bool:
    return isinstance(x, numbers.Real) and not isinstance(x, (bool, np.bool_))


def _number(label: str, x) -> None:
    """Fails unless x is a real number (finiteness is checked later, by real_array / real_scalar)."""
    if _is_real(x):
        return
    if isinstance(x, str):
        try:
            float(x)
        except ValueError:
            _fail(f"{label} = {x!r}: not a number")
        _fail(f"{label} = {x!r}: a number written as text; write it without quotes")
    if x is None:
        _fail(f"{label} is empty (null): a number is needed")
    _fail(f"{label} = {_show(x)}: not a number")


def _as_list(value):
    return value.tolist() if isinstance(value, np.ndarray) else value


def _points(field: str, value, kind: str) -> np.ndarray:
    """A list of points with the kind's number of coordinates, as an (m, dim) float64 array."""
    dim = KINDS[kind][1]
    value = _as_list(value)
    if not isinstance(value, (list, tuple)):
        _fail(f"{field} = {_show(value)}: must be a list of points, each a list of {dim} numbers")
    if len(value) == 0:
        _fail(f"{field} is an empty list: a robot needs at least one cable")
    for i, point in enumerate(value):
        point = _as_list(point)
        if not isinstance(point, (list, tuple)) or len(point) != dim:
            _fail(
                f"{field}[{i}] = {_show(point)}: a point of a {kind!r} robot is a list of {dim} coordinates "
                f"({', '.join('xyz'[:dim])})"
            )
        for j, x in enumerate(point):
            _number(f"{field}[{i}, {j}]", x)
    try:
        return real_array(field, value, shape=(None, dim))
    except (TypeError, ValueError) as exc:
        _fail(str(exc))


def _vector(field: str, value, kind: str) -> np.ndarray:
    dim = KINDS[kind][1]
    value = _as_list(value)
    if not isinstance(value, (list, tuple)) or len(value) != dim:
        _fail(f"{field} = {_show(value)}: must be a list of {dim} numbers ({', '.join('xyz'[:dim])}) for a {kind!r} robot")
    for j, x in enumerate(value):
        _number(f"{field}[{j}]", x)
    try:
        return real_array(field, value, shape=(dim,))
    except (TypeError, ValueError) as exc:
        _fail(str(exc))


def _scalar(field: str, value) -> float:
    _number(field, value)
    try:
        return real_scalar(field, value)
    except (TypeError, ValueError) as exc:
        _fail(str(exc))


def _limit(field: str, value, m: int):
    """One tension limit: a scalar, or a list of m values; finite and non-negative."""
    value = _as_list(value)
    if isinstance(value, (list, tuple)):
        if len(value) != m:
            _fail(f"{field} = {_show(value)}: has {len(value)} values for {m} cables (give one per cable, or one scalar)")
        for i, x in enumerate(value):
            _number(f"{field}[{i}]", x)
        try:
            arr = real_array(field, value, shape=(m,))
        except (TypeError, ValueError) as exc:
            _fail(str(exc))
        negative = np.flatnonzero(arr < 0)
        if negative.size:
            i = int(negative[0])
            _fail(f"{field}[{i}] = {float(arr[i])!r}: limits must be non-negative")
        return arr
    x = _scalar(field, value)
    if x < 0:
        _fail(f"{field} = {x!r}: limits must be non-negative")
    return x


def _validate(d) -> dict:
    """Checks a robot dict; returns its fields as Python / numpy values. Raises RobotFileError."""
    if not isinstance(d, Mapping):
        _fail(f"a robot is a mapping of keys ({', '.join(_REQUIRED)}, ...), got {type(d).__name__}: {_show(d)}")
    for key in d:
        if key not in _KEYS:
            _fail(f"unknown key {key!r}{_suggest(key, _KEYS)}; the keys of a robot are: {', '.join(_KEYS)}")
    for key in _REQUIRED:
        if key not in d:
            _fail(f"missing key {key!r}: a robot needs {', '.join(_REQUIRED)}")

    out = {}
    for key in ("name", "description", "source"):
        value = d.get(key, "")
        if not isinstance(value, str):
            _fail(f"{key} = {_show(value)}: must be a string")
        out[key] = value
    if not out["name"].strip():
        _fail("name is empty: give the robot a name")

    kind = d["kind"]
    if not isinstance(kind, str) or kind not in KINDS:
        _fail(f"kind = {_show(kind)}: unknown kind{_suggest(kind, KINDS)}; the kinds are: {', '.join(KINDS)}")
    out["kind"] = kind
    n, dim = KINDS[kind]

    anchors = _points("frame_anchors", d["frame_anchors"], kind)
    m = anchors.shape[0]
    cables = f"{m} cable" + ("" if m == 1 else "s")
    if m > _core.MAX_CABLES:
        _fail(f"frame_anchors has {cables}: taut handles at most {_core.MAX_CABLES}")
    if m < n:
        _fail(
            f"frame_anchors has {cables}: a {kind!r} robot has {n} DOF and needs at least {n} cables "
            f"(taut's exact solvers need more than {n})"
        )

    point_mass = kind in ("point2", "point3")
    if d.get("platform_attachments") is None and "platform_attachments" in d and not point_mass:
        _fail(f"platform_attachments is empty (null): a {kind!r} robot needs one attachment point per cable")
    if "platform_attachments" in d and d["platform_attachments"] is not None:
        attachments = _points("platform_attachments", d["platform_attachments"], kind)
        if attachments.shape[0] != m:
            _fail(
                f"platform_attachments has {attachments.shape[0]} points but frame_anchors has {m}: "
                f"give one attachment per cable, in the same order"
            )
    elif point_mass:
        attachments = np.zeros((m, dim))
    else:
        _fail(f"missing key 'platform_attachments': a {kind!r} robot needs one attachment point per cable")

    if point_mass:
        nonzero = np.flatnonzero(np.any(attachments != 0.0, axis=1))
        if nonzero.size:
            i = int(nonzero[0])
            _fail(
                f"platform_attachments[{i}] = {_show(attachments[i])}: a point mass ({kind!r}) has every cable "
                f"at its one point, so attachments must be zero (or omit platform_attachments)"
            )
    else:
        spread = np.linalg.svd(attachments - attachments[0], compute_uv=False) if m > 1 else np.zeros(1)
        rank = int(np.sum(spread > _SAME_POINT))
        if kind == "spatial" and rank <= 1:
            _fail(
                "platform_attachments are all on one line: the cables can never resist a moment about it "
                "(rank A < 6 at every pose); a platform reduced to a point is kind 'point3'"
            )
        if kind == "planar" and rank == 0:
            _fail(
                "platform_attachments are all one point: the cables can never resist a moment about it "
                "(rank A < 3 at every pose); a platform reduced to a point is kind 'point2'"
            )

    for i in range(m):
        for j in range(i + 1, m):
            if (np.abs(anchors[i] - anchors[j]).max() <= _SAME_POINT
                    and np.abs(attachments[i] - attachments[j]).max() <= _SAME_POINT):
                _fail(
                    f"cables {i} and {j} are the same cable: frame_anchors[{i}] = frame_anchors[{j}] = "
                    f"{_show(anchors[i])} and platform_attachments[{i}] = platform_attachments[{j}] = "
                    f"{_show(attachments[i])}"
                )
    out["frame_anchors"] = anchors
    out["platform_attachments"] = attachments

    tl = d["tension_limits"]
    if not isinstance(tl, Mapping):
        _fail(f"tension_limits = {_show(tl)}: must be a mapping with keys 'min' and 'max'")
    for key in tl:
        if key not in _LIMIT_KEYS:
            _fail(f"unknown key 'tension_limits.{key}'{_suggest(key, _LIMIT_KEYS)}: tension_limits has keys min and max")
    for key in _LIMIT_KEYS:
        if key not in tl:
            _fail(f"missing key 'tension_limits.{key}': tension_limits needs min and max")
    lo = _limit("tension_limits.min", tl["min"], m)
    hi = _limit("tension_limits.max", tl["max"], m)
    try:
        out["t_min"], out["t_max"] = limits(lo, hi, m)
    except ValueError as exc:
        _fail(f"tension_limits: {exc} (tension_limits.min must not exceed tension_limits.max)")

    mass = d.get("mass")
    if mass is not None:
        mass = _scalar("mass", mass)
        if not mass > 0:
            _fail(f"mass = {mass!r}: must be positive (omit mass for a robot without one)")
    out["mass"] = mass

    com = d.get("center_of_mass")
    com = np.zeros(dim) if com is None else _vector("center_of_mass", com, kind)
    if point_mass and np.any(com != 0.0):
        _fail(f"center_of_mass = {_show(com)}: a point mass ({kind!r}) has its mass at its one point; it must be zero")
    out["center_of_mass"] = com

    out["inertia"] = _inertia(d.get("inertia"), kind, mass)

    gravity = d.get("gravity")
    out["gravity"] = np.array(_GRAVITY[kind]) if gravity is None else _vector("gravity", gravity, kind)

    reference = d.get("attachment_reference", "reference_point")
    if reference not in _REFERENCES:
        _fail(f"attachment_reference = {_show(reference)}: must be one of {', '.join(_REFERENCES)}{_suggest(reference, _REFERENCES)}")
    out["attachment_reference"] = reference
    out["attachments_as_written"] = out["platform_attachments"]
    if reference == "center_of_mass":  # taut works from the reference point: r_i^p = c + (r_i from c)
        out["platform_attachments"] = out["platform_attachments"] + out["center_of_mass"]

    out["pulleys"] = _pulleys(d.get("pulleys"), kind, m)
    out["home_pose"] = _home_pose(d.get("home_pose"), kind)
    out["platform_shape"] = _platform_shape(d.get("platform_shape"), kind, out["platform_attachments"])
    out["provenance"] = _provenance(d.get("provenance"))
    return out


def _inertia(value, kind: str, mass):
    """None, or the inertia tensor about the centre of mass in the platform frame as a (3, 3) array
    (planar: only I_zz, the rest zero). Checks: a mass is given; symmetric; positive semi-definite;
    the principal moments satisfy the triangle inequalities (λ_i + λ_j ≥ λ_k, which every mass
    distribution meets: λ_i + λ_j − λ_k = 2∫x_k² dm)."""
    if value is None:
        return None
    if kind in ("point2", "point3"):
        _fail(f"inertia = {_show(value)}: a point mass ({kind!r}) has no rotation, so no inertia; omit it")
    if mass is None:
        _fail(f"inertia = {_show(value)}: an inertia needs a mass; give mass too")
    if kind == "planar":
        izz = _scalar("inertia", value)
        if izz < 0:
            _fail(f"inertia = {izz!r}: the moment of inertia about z (through the centre of mass) must be non-negative")
        tensor = np.zeros((3, 3))
        tensor[2, 2] = izz
        return tensor
    value = _as_list(value)
    if not isinstance(value, (list, tuple)) or len(value) != 3 or not all(
            isinstance(_as_list(row), (list, tuple)) and len(_as_list(row)) == 3 for row in value):
        _fail(f"inertia = {_show(value)}: must be a 3 x 3 matrix (three rows of three numbers, kg·m²) for a spatial robot")
    for i, row in enumerate(value):
        for j, x in enumerate(_as_list(row)):
            _number(f"inertia[{i}][{j}]", x)
    try:
        tensor = real_array("inertia", [list(_as_list(row)) for row in value], shape=(3, 3))
    except (TypeError, ValueError) as exc:
        _fail(str(exc))
    rounding = _INERTIA_ROUNDING * max(1.0, float(np.abs(tensor).max()))
    for i, j in ((0, 1), (0, 2), (1, 2)):
        if abs(tensor[i, j] - tensor[j, i]) > rounding:
            _fail(f"inertia[{i}][{j}] = {float(tensor[i, j])!r} but inertia[{j}][{i}] = {float(tensor[j, i])!r}: the inertia tensor "
                  f"must be symmetric")
    moments = np.linalg.eigvalsh(0.5 * (tensor + tensor.T))
    shown = "[" + ", ".join(f"{x:.6g}" for x in moments) + "]"
    if moments[0] < -rounding:
        _fail(f"inertia = {_show(tensor)}: principal moment {moments[0]:.6g} is negative (principal moments {shown}); "
              f"the tensor must be positive semi-definite")
    if moments[0] + moments[1] < moments[2] - rounding:
        _fail(f"inertia = {_show(tensor)}: principal moments {shown} break the triangle inequality "
              f"({moments[0]:.6g} + {moments[1]:.6g} < {moments[2]:.6g}): no mass distribution has them")
    return tensor


def _mapping(field: str, value, keys, required=()) -> Mapping:
    if not isinstance(value, Mapping):
        _fail(f"{field} = {_show(value)}: must be a mapping with keys {', '.join(keys)}")
    for key in value:
        if key not in keys:
            _fail(f"unknown key '{field}.{key}'{_suggest(key, keys)}: {field} has keys {', '.join(keys)}")
    for key in required:
        if key not in value:
            _fail(f"missing key '{field}.{key}': {field} needs {', '.join(required)}")
    return value


def _unit_perpendicular(v: np.ndarray) -> np.ndarray:
    """The default zero direction of a pulley with unit axis v: in the plane (2-D points), v turned
    by +90° about z; in space, the base axis (x, then y, then z) least aligned with v, with its
    component along v removed."""
    if v.shape[0] == 2:
        return np.array([-v[1], v[0]])
    axis = np.eye(3)[int(np.argmin(np.abs(v)))]
    x0 = axis - axis.dot(v) * v
    return x0 / np.linalg.norm(x0)


def _pulleys(value, kind: str, m: int):
    """None, or a list of m entries, each None or {radius, axis, zero_direction}: returned as
    (given entries, (m, 7) core rows [unit axis, unit zero direction, radius] padded to 3-D)."""
    if value is None:
        return None
    value = _as_list(value)
    if not isinstance(value, (list, tuple)) or len(value) != m:
        _fail(
            f"pulleys = {_show(value)}: must be a list of {m} entries, one per cable in cable order "
            f"(null for a cable without a pulley)"
        )
    dim = KINDS[kind][1]
    rows = np.zeros((m, 7))
    given = []
    for i, entry in enumerate(value):
        if entry is None:
            given.append(None)
            continue
        field = f"pulleys[{i}]"
        _mapping(field, entry, _PULLEY_KEYS, required=("radius", "axis"))
        radius = _scalar(f"{field}.radius", entry["radius"])
        if not radius > 0:
            _fail(f"{field}.radius = {radius!r}: must be positive (write null for a cable without a pulley)")
        axis = _vector(f"{field}.axis", entry["axis"], kind)
        length = float(np.linalg.norm(axis))
        if not length > _SAME_POINT:
            _fail(f"{field}.axis = {_show(axis)}: the swivel axis (the cable's entry direction) must not be zero")
        v = axis / length
        item = {"radius": radius, "axis": axis.tolist()}
        if entry.get("zero_direction") is not None:
            zero = _vector(f"{field}.zero_direction", entry["zero_direction"], kind)
            across = zero - zero.dot(v) * v
            if not np.linalg.norm(across) > 1e-9 * (1.0 + np.linalg.norm(zero)):
                _fail(f"{field}.zero_direction = {_show(zero)}: must not be parallel to the axis {_show(axis)}")
            x0 = across / np.linalg.norm(across)
            item["zero_direction"] = zero.tolist()
        else:
            x0 = _unit_perpendicular(v)
        rows[i, :dim] = v
        rows[i, 3:3 + dim] = x0
        rows[i, 6] = radius
        given.append(item)
    if all(item is None for item in given):
        return None
    return given, rows


def _home_pose(value, kind: str):
    if value is None:
        return None
    _mapping("home_pose", value, _HOME_KEYS, required=("position",))
    position = _vector("home_pose.position", value["position"], kind)
    orientation = value.get("orientation")
    if orientation is not None:
        if kind == "spatial":
            orientation = _as_list(orientation)
            if not isinstance(orientation, (list, tuple)) or len(orientation) != 3:
                _fail(f"home_pose.orientation = {_show(orientation)}: Z-Y-X Euler angles (alpha, beta, gamma) in rad, 3 numbers")
            for j, x in enumerate(orientation):
                _number(f"home_pose.orientation[{j}]", x)
            try:
                orientation = real_array("home_pose.orientation", orientation, shape=(3,)).tolist()
            except (TypeError, ValueError) as exc:
                _fail(str(exc))
        elif kind == "planar":
            orientation = _scalar("home_pose.orientation", orientation)
        else:
            _fail(f"home_pose.orientation = {_show(orientation)}: a point mass ({kind!r}) has no orientation")
    return {"position": position.tolist(), "orientation": orientation}


#: At most this many vertices in platform_shape (the hull then has at most 60 faces, within the core's 64).
MAX_SHAPE_VERTICES = 32


def _platform_shape(value, kind: str, attachments: np.ndarray):
    """platform_shape.vertices as an (k, dim) array, or None; checked against the attachments."""
    if value is None:
        return None
    if kind in ("point2", "point3"):
        _fail(f"platform_shape = {_show(value)}: a point mass ({kind!r}) has no body")
    _mapping("platform_shape", value, ("vertices",), required=("vertices",))
    vertices = _points("platform_shape.vertices", value["vertices"], kind)
    if len(vertices) > MAX_SHAPE_VERTICES:
        _fail(f"platform_shape.vertices has {len(vertices)} points: at most {MAX_SHAPE_VERTICES}")
    from .interference import convex_body  # the hull; imported here, as interference.py imports this module

    try:
        body = convex_body(vertices)
    except ValueError as exc:
        _fail(f"platform_shape.vertices: {exc}")
    inside = body.depths(attachments)
    deepest = int(np.argmax(inside))
    if inside[deepest] > body.tolerance:
        _fail(
            f"platform_attachments[{deepest}] = {_show(attachments[deepest])} lies {inside[deepest]:.3g} m inside "
            f"platform_shape: its cable would always enter the platform's body; attachments lie on its surface or outside"
        )
    return vertices


def _provenance(value):
    if value is None:
        return None
    _mapping("provenance", value, _PROVENANCE_KEYS)
    out = {}
    for key, item in value.items():
        if key in ("files", "commits"):
            item = _as_list(item)
            if not isinstance(item, (list, tuple)) or not all(isinstance(x, str) for x in item):
                what = "file paths" if key == "files" else "commits, one per file"
                _fail(f"provenance.{key} = {_show(item)}: must be a list of {what} (strings)")
            out[key] = list(item)
        elif not isinstance(item, str):
            _fail(f"provenance.{key} = {_show(item)}: must be a string")
        else:
            out[key] = item
    if "commits" in out and len(out["commits"]) != len(out.get("files", [])):
        _fail(f"provenance.commits = {_show(out['commits'])}: give one commit per file of provenance.files")
    return out


# --- file reading ----------------------------------------------------------------------------------

class _RobotYamlLoader(yaml.SafeLoader):
    """SafeLoader that rejects a key given twice and reads 1e3, 2.5e-2 and -.5 as numbers (YAML 1.2)."""


def _construct_mapping(loader, node, deep=False):
    loader.flatten_mapping(node)
    seen = set()
    for key_node, _ in node.value:
        key = loader.construct_object(key_node, deep=deep)
        try:
            duplicate = key in seen
            seen.add(key)
        except TypeError:  # unhashable key: SafeLoader reports it
            break
        if duplicate:
            raise yaml.constructor.ConstructorError(
                "while reading a mapping", node.start_mark, f"key {key!r} is given twice", key_node.start_mark
            )
    return loader.construct_mapping(node, deep)


_RobotYamlLoader.add_constructor(yaml.resolver.BaseResolver.DEFAULT_MAPPING_TAG, _construct_mapping)
_RobotYamlLoader.add_implicit_resolver(
    "tag:yaml.org,2002:float",
    re.compile(r"^[-+]?[0-9][0-9_]*(?:\.[0-9_]*)?[eE][-+]?[0-9]+$"),
    list("-+0123456789"),
)
_RobotYamlLoader.add_implicit_resolver(  # -.5 and +.5 (YAML 1.1 reads .5 only)
    "tag:yaml.org,2002:float",
    re.compile(r"^[-+]\.[0-9][0-9_]*(?:[eE][-+]?[0-9]+)?$"),
    list("-+"),
)


def _json_object(pairs):
    out = {}
    for key, value in pairs:
        if key in out:
            raise ValueError(f"key {key!r} is given twice")
        out[key] = value
    return out


def read_utf8(path: pathlib.Path, error=ValueError) -> str:
    """The text of a file in UTF-8; ``error`` naming the file and the first byte that is not."""
    try:
        return path.read_text(encoding="utf-8")
    except UnicodeDecodeError as exc:
        raise error(f"{path.name}: not a text file in UTF-8 (byte {exc.start} is {exc.object[exc.start]:#04x})") from None


def yaml_problem(exc) -> str:
    """A PyYAML error in one line: "not valid YAML[ at line L, column C]: what"."""
    if isinstance(exc, yaml.MarkedYAMLError):
        mark = exc.problem_mark or exc.context_mark
        where = f" at line {mark.line + 1}, column {mark.column + 1}" if mark is not None else ""
        return f"not valid YAML{where}: {' '.join(str(exc.problem or exc.context or '').split())}"
    return f"not valid YAML: {' '.join(str(exc).split())}"


def _read(path: pathlib.Path):
    if path.is_dir():
        raise RobotFileError(f"{path}: a directory, not a robot file (a .yaml, .yml or .json file)")
    suffix = path.suffix.lower()
    if suffix not in (".yaml", ".yml", ".json"):
        raise RobotFileError(f"{path.name}: unknown file type {path.suffix!r}: a robot file ends in .yaml, .yml or .json")
    text = read_utf8(path, RobotFileError)
    try:
        if suffix == ".json":
            return json.loads(text, object_pairs_hook=_json_object)
        return yaml.load(text, Loader=_RobotYamlLoader)
    except yaml.YAMLError as exc:
        raise RobotFileError(f"{path.name}: {yaml_problem(exc)}") from None
    except ValueError as exc:  # JSON's errors, and the robot loader's own (e.g. a key given twice)
        kind = "JSON" if suffix == ".json" else "YAML"
        raise RobotFileError(f"{path.name}: not valid {kind}: {' '.join(str(exc).split())}") from None


# --- the robot -------------------------------------------------------------------------------------

class Robot:
    """A cable-driven parallel robot; immutable. Make one with ``Robot.load`` or ``Robot.from_dict``.

    Sizes: n = ``n_dof``, m = ``n_cables``, dim = ``dim`` (3 for spatial / point3, 2 for planar /
    point2). Arrays returned by the properties are fresh copies.
    """

    __slots__ = ("_f", "_m", "_anchors3", "_attachments3", "_pulleys7")

    def __init__(self, d: Mapping):
        """The robot described by ``d`` (the file format as a dict; see the module docstring)."""
        fields = _validate(d)
        for key in ("frame_anchors", "platform_attachments", "t_min", "t_max", "center_of_mass", "gravity"):
            fields[key] = np.array(fields[key], dtype=np.float64)
            fields[key].flags.writeable = False
        m, dim = fields["frame_anchors"].shape
        pad = np.zeros((m, 3))
        anchors3, attachments3 = pad.copy(), pad.copy()
        anchors3[:, :dim] = fields["frame_anchors"]
        attachments3[:, :dim] = fields["platform_attachments"]
        anchors3.flags.writeable = attachments3.flags.writeable = False
        pulleys = fields["pulleys"]
        pulleys7 = np.zeros((0, 7)) if pulleys is None else np.ascontiguousarray(pulleys[1])
        pulleys7.flags.writeable = False
        object.__setattr__(self, "_pulleys7", pulleys7)
        object.__setattr__(self, "_f", fields)
        object.__setattr__(self, "_m", m)
        object.__setattr__(self, "_anchors3", anchors3)
        object.__setattr__(self, "_attachments3", attachments3)

    def __setattr__(self, name, value):
        raise AttributeError(f"a Robot is immutable: cannot set {name!r}; make a new one with Robot.from_dict")

    def __delattr__(self, name):
        raise AttributeError(f"a Robot is immutable: cannot delete {name!r}")

    def __reduce__(self):
        return (Robot.from_dict, (self.to_dict(),))

    def __eq__(self, other):
        return isinstance(other, Robot) and self.to_dict() == other.to_dict()

    __hash__ = None

    def __repr__(self) -> str:
        return f"Robot(name={self.name!r}, kind={self.kind!r}, n_dof={self.n_dof}, n_cables={self.n_cables})"

    # --- construction ------------------------------------------------------------------------------

    @classmethod
    def from_dict(cls, d: Mapping) -> "Robot":
        """The robot described by ``d``, a dict in the robot-file format. Raises RobotFileError."""
        return cls(d)

    @classmethod
    def load(cls, path) -> "Robot":
        """The robot in a YAML (``.yaml``, ``.yml``) or JSON (``.json``) robot file.

        Raises RobotFileError (a ValueError) whose message starts with the file name for a file
        that is not a valid robot, ``OSError`` (e.g. FileNotFoundError) when it cannot be read.
        """
        path = pathlib.Path(os.fspath(path))
        d = _read(path)
        try:
            return cls(d)
        except RobotFileError as exc:
            raise RobotFileError(f"{path.name}: {exc}") from None

    @classmethod
    def from_caspr(cls, bodies_xml, cables_xml, cable_set: str | None = None, **options) -> "Robot":
        """The robot of a CASPR model: its ``*_bodies.xml`` and ``*_cables.xml`` files, the named
        cable set (default: the file's default one). Options: ``name``, ``mass`` (False leaves a
        placeholder mass out), ``inertia`` (False leaves a placeholder inertia out). The conventions and what is refused: ``taut.importers.caspr``.
        Raises ModelImportError (a RobotFileError) naming the file, line and element."""
        from .importers.caspr import read_caspr

        d = read_caspr(bodies_xml, cables_xml, cable_set, **options)
        try:
            return cls(d)
        except RobotFileError as exc:
            raise RobotFileError(f"{pathlib.Path(cables_xml).name}: {exc}") from None

    @classmethod
    def from_wirex(cls, path, **options) -> "Robot":
        """The robot of a WireX ``.wcrfx`` model. Options: ``name``, ``mass`` (False leaves it out),
        ``t_min`` / ``t_max`` (force limits replacing the file's). The structure read and the
        conventions assumed: ``taut.importers.wirex``. Raises ModelImportError naming the file, line
        and element."""
        from .importers.wirex import read_wirex

        d = read_wirex(path, **options)
        try:
            return cls(d)
        except RobotFileError as exc:
            raise RobotFileError(f"{pathlib.Path(path).name}: {exc}") from None

    def to_caspr(self, bodies_xml, cables_xml, cable_set: str = "original") -> None:
        """Writes the robot as a CASPR model (``taut.importers.caspr.write_caspr``)."""
        from .importers.caspr import write_caspr

        write_caspr(self, bodies_xml, cables_xml, cable_set)

    def to_yaml(self) -> str:
        """The robot file as YAML text (points and lists of numbers on one line each); loading it
        gives back an equal robot."""
        class Dumper(yaml.SafeDumper):
            pass

        def represent_list(dumper, data):
            flat = all(_is_real(x) or x is None for x in data)
            return dumper.represent_sequence("tag:yaml.org,2002:seq", data, flow_style=flat)

        Dumper.add_representer(list, represent_list)
        return yaml.dump(self.to_dict(), Dumper=Dumper, sort_keys=False, allow_unicode=True, width=100)

    def to_dict(self) -> dict:
        """The robot in the robot-file format, as plain Python values (lists and floats);
        ``Robot.from_dict(robot.to_dict()) == robot``, and the dict can be written as JSON or YAML."""
        f = self._f

        def limit(arr):
            return float(arr[0]) if np.all(arr == arr[0]) else arr.tolist()

        d = {
            "name": f["name"],
            "description": f["description"],
            "source": f["source"],
            "kind": f["kind"],
            "frame_anchors": f["frame_anchors"].tolist(),
            "platform_attachments": f["attachments_as_written"].tolist(),
        }
        if f["attachment_reference"] != "reference_point":
            d["attachment_reference"] = f["attachment_reference"]
        if f["pulleys"] is not None:
            d["pulleys"] = [None if item is None else dict(item) for item in f["pulleys"][0]]
        d["tension_limits"] = {"min": limit(f["t_min"]), "max": limit(f["t_max"])}
        if f["mass"] is not None:
            d["mass"] = f["mass"]
        d["center_of_mass"] = f["center_of_mass"].tolist()
        if f["inertia"] is not None:
            d["inertia"] = float(f["inertia"][2, 2]) if f["kind"] == "planar" else f["inertia"].tolist()
        d["gravity"] = f["gravity"].tolist()
        if f["home_pose"] is not None:
            home = {"position": list(f["home_pose"]["position"])}
            if f["home_pose"]["orientation"] is not None:
                home["orientation"] = f["home_pose"]["orientation"]
            d["home_pose"] = home
        if f["platform_shape"] is not None:
            d["platform_shape"] = {"vertices": f["platform_shape"].tolist()}
        if f["provenance"] is not None:
            d["provenance"] = {k: (list(v) if isinstance(v, list) else v) for k, v in f["provenance"].items()}
        return d

    # --- properties --------------------------------------------------------------------------------

    @property
    def name(self) -> str:
        return self._f["name"]

    @property
    def description(self) -> str:
        return self._f["description"]

    @property
    def source(self) -> str:
        """Where the geometry comes from (a citation)."""
        return self._f["source"]

    @property
    def kind(self) -> str:
        """'spatial' (n = 6), 'planar' (n = 3), 'point2' (n = 2) or 'point3' (n = 3)."""
        return self._f["kind"]

    @property
    def n_dof(self) -> int:
        """n, the platform's degrees of freedom: the rows of A and the length of w."""
        return KINDS[self.kind][0]

    @property
    def n_cables(self) -> int:
        """m, the number of cables: the columns of A and the length of the tensions."""
        return self._m

    @property
    def dim(self) -> int:
        """Coordinates per point: 3 for spatial / point3, 2 for planar / point2."""
        return KINDS[self.kind][1]

    @property
    def anchors(self) -> np.ndarray:
        """(m, dim) frame anchors b_i in the base frame [m]."""
        return self._f["frame_anchors"].copy()

    @property
    def attachments(self) -> np.ndarray:
        """(m, dim) platform attachments r_i^p in the platform frame [m], from the reference point
        (a file's ``attachment_reference: center_of_mass`` is applied); zeros for a point mass."""
        return self._f["platform_attachments"].copy()

    @property
    def t_min(self) -> np.ndarray:
        """(m,) lower tension limits [N]."""
        return self._f["t_min"].copy()

    @property
    def t_max(self) -> np.ndarray:
        """(m,) upper tension limits [N]."""
        return self._f["t_max"].copy()

    @property
    def mass(self) -> float | None:
        """Platform mass [kg], or None when the file gives none (gravity then contributes nothing)."""
        return self._f["mass"]

    @property
    def center_of_mass(self) -> np.ndarray:
        """(dim,) centre of mass in the platform frame [m]; zeros unless the file gives one."""
        return self._f["center_of_mass"].copy()

    @property
    def inertia(self):
        """The inertia about the centre of mass in the platform frame [kg·m²]: spatial — the (3, 3)
        tensor; planar — I_zz, the moment about the axis through the centre of mass perpendicular
        to the plane; None when the file gives none (and always for point masses)."""
        tensor = self._f["inertia"]
        if tensor is None:
            return None
        return float(tensor[2, 2]) if self.kind == "planar" else tensor.copy()

    @property
    def gravity(self) -> np.ndarray:
        """(dim,) gravitational acceleration in the base frame [m/s²]; default (0, 0, −9.81) for
        spatial / point3 and (0, −9.81) for planar / point2 (a vertical plane, y up)."""
        return self._f["gravity"].copy()

    @property
    def _core_kind(self):
        return _CORE_KIND[self.kind]

    @property
    def has_pulleys(self) -> bool:
        """True when at least one cable runs over a swivelling pulley."""
        return self._pulleys7.shape[0] > 0

    @property
    def pulleys(self) -> list | None:
        """Per cable, None or the pulley as a dict: ``radius`` [m], ``axis`` (unit swivel axis, the
        cable's entry direction) and ``zero_direction`` (unit, ⊥ axis: where the swivel angle is 0),
        both with ``dim`` coordinates and resolved (normalised, the default filled in); the frame
        anchor is the point where the cable enters the pulley. None for a robot without pulleys."""
        if not self.has_pulleys:
            return None
        dim = self.dim
        out = []
        for i, item in enumerate(self._f["pulleys"][0]):
            row = self._pulleys7[i]
            out.append(None if item is None else {
                "radius": float(row[6]), "axis": row[:dim].tolist(), "zero_direction": row[3:3 + dim].tolist(),
            })
        return out

    @property
    def home_position(self) -> np.ndarray | None:
        """(dim,) the model's home position [m] (``home_pose.position``), or None."""
        home = self._f["home_pose"]
        return None if home is None else np.array(home["position"])

    @property
    def home_orientation(self):
        """The home orientation in the form ``structure_matrix`` takes: spatial — a (3, 3) rotation
        matrix from the file's Z-Y-X angles; planar — the angle [rad]; None when not given."""
        home = self._f["home_pose"]
        if home is None or home["orientation"] is None:
            return None
        if self.kind == "spatial":
            return rotation_zyx(*home["orientation"])
        return home["orientation"]

    @property
    def home_angles(self):
        """The home orientation as the file gives it: spatial — the (3,) Z-Y-X Euler angles
        (alpha, beta, gamma) [rad]; planar — the angle [rad]; None when not given."""
        home = self._f["home_pose"]
        if home is None or home["orientation"] is None:
            return None
        return np.array(home["orientation"]) if self.kind == "spatial" else float(home["orientation"])

    @property
    def platform_shape(self) -> np.ndarray | None:
        """(k, dim) the vertices of the platform's declared body (platform frame), None when not
        declared: interference then uses the convex hull of the attachments."""
        shape = self._f["platform_shape"]
        return None if shape is None else shape.copy()

    def forward_kinematics(self, lengths, initial_position, initial_orientation=None, **options):
        """The pose whose cable lengths are ``lengths``, found from the start pose given (usually the
        previous one): ``taut.forward_kinematics(self, ...)``, see there."""
        from .kinematics import forward_kinematics

        return forward_kinematics(self, lengths, initial_position, initial_orientation, **options)

    @property
    def provenance(self) -> dict | None:
        """Where the model was transcribed from: project, url, files, commit, cable_set,
        conventions, notes (those given), or None."""
        prov = self._f["provenance"]
        return None if prov is None else {k: (list(v) if isinstance(v, list) else v) for k, v in prov.items()}

    # --- poses -------------------------------------------------------------------------------------

    def _rotation(self, orientation, name: str = "orientation") -> np.ndarray:
        """One orientation as a (3, 3) rotation matrix (identity for None)."""
        kind = self.kind
        if kind == "spatial":
            if orientation is None:
                return np.eye(3)
            R = check_rotation(orientation, name)
            if R.ndim != 2:
                raise ValueError(f"{name} must be one (3, 3) rotation matrix, got shape {R.shape}")
            return R
        if kind == "planar":
            if isinstance(orientation, np.ndarray) and orientation.ndim == 0:
                orientation = orientation.item()
            return np.eye(3) if orientation is None else _rz(np.array([real_scalar(name, orientation)]))[0]
        if orientation is not None:
            raise ValueError(f"{name} must be None for a point mass ({kind!r}): it has no orientation, got {_show(orientation)}")
        return np.eye(3)

    def _rotations(self, orientations, k: int) -> np.ndarray:
        """k orientations as a (k, 3, 3) C-contiguous array."""
        kind = self.kind
        if orientations is None:
            return np.ascontiguousarray(np.broadcast_to(np.eye(3), (k, 3, 3)))
        if kind == "spatial":
            R = check_rotation(orientations, "orientations")
            if R.ndim == 2:
                return np.ascontiguousarray(np.broadcast_to(R, (k, 3, 3)))
            if R.shape[0] != k:
                raise ValueError(f"orientations has {R.shape[0]} rotation matrices for {k} positions")
            return R
        if kind == "planar":
            if np.ndim(orientations) == 0:
                return np.ascontiguousarray(np.broadcast_to(self._rotation(orientations, "orientations"), (k, 3, 3)))
            angles = real_array("orientations", orientations, ndim=1)
            if angles.shape[0] != k:
                raise ValueError(f"orientations has {angles.shape[0]} angles for {k} positions")
            return _rz(angles)
        raise ValueError(f"orientations must be None for a point mass ({kind!r}): it has no orientation")

    def _positions(self, positions, name: str) -> np.ndarray:
        dim = self.dim
        p = real_array(name, positions)
        if p.ndim != 2 or p.shape[1] != dim:
            raise ValueError(
                f"{name} must have shape (k, {dim}): k positions of a {self.kind!r} robot, got shape {p.shape}"
            )
        if dim == 3:
            return p
        out = np.zeros((p.shape[0], 3))
        out[:, :dim] = p
        return out

    def _fill(self, positions3: np.ndarray, rotations: np.ndarray, single: bool) -> np.ndarray:
        k = positions3.shape[0]
        out = np.empty((k, self.n_dof, self.n_cables))
        if k == 0:
            return out
        bad = _core.structure_matrices(
            _CORE_KIND[self.kind], self._anchors3, self._attachments3, positions3, rotations, out, self._pulleys7
        )
        if bad is not None:
            self._no_direction(positions3, rotations, bad, single)
        return out

    def _no_direction(self, positions3, rotations, bad, single: bool):
        """Raises the ValueError for cable i at pose s, which has no direction."""
        s, i = int(bad[0]), int(bad[1])
        where = f"position {_show(positions3[s, : self.dim])}"
        if not single:
            where = f"pose {s} ({where})"
        if self._pulleys7.shape[0] and self._pulleys7[i, 6] > 0:
            radius = float(self._pulleys7[i, 6])
            raise ValueError(
                f"cable {i + 1} (index {i}) has no direction at {where}: its platform attachment is on the pulley's swivel axis "
                f"or within the pulley radius {radius:g} m of the pulley's centre"
            )
        raise ValueError(
            f"cable {i + 1} (index {i}) has zero length at {where}: the platform attachment coincides with the frame anchor"
        )

    def cable_runs(self, position, orientation=None) -> "CableRuns":
        """Where every cable runs at one pose: lengths, exit (tangent) points, directions and, with
        pulleys, the wrap and swivel angles (the maths is in ``include/taut/pulley.hpp``).

        position, orientation: as in ``structure_matrix``. Raises ValueError when a cable has no
        direction at this pose.
        """
        p = real_array("position", position)
        if p.shape != (self.dim,):
            raise ValueError(f"position must have shape ({self.dim},) for a {self.kind!r} robot, got shape {p.shape}")
        R = np.ascontiguousarray(self._rotation(orientation)[np.newaxis])
        p3 = self._positions(p.reshape(1, -1), "position")
        m, dim = self.n_cables, self.dim
        lengths, wrap, swivel = np.empty((1, m)), np.empty((1, m)), np.empty((1, m))
        exits, centers, directions = np.empty((1, m, 3)), np.empty((1, m, 3)), np.empty((1, m, 3))
        bad = _core.cable_runs(_CORE_KIND[self.kind], self._anchors3, self._attachments3, self._pulleys7, p3, R,
                               lengths, wrap, swivel, exits, centers, directions)
        if bad is not None:
            self._no_direction(p3, R, bad, True)
        return CableRuns(lengths[0], wrap[0], swivel[0], exits[0, :, :dim], centers[0, :, :dim], directions[0, :, :dim])

    def cable_lengths(self, position, orientation=None) -> np.ndarray:
        """(m,) cable lengths [m] at one pose: from the frame anchor (or, with a pulley, from the point
        where the cable enters the pulley, the wound arc included) to the platform attachment.
        A = −(∂L/∂pose)ᵀ: the structure matrix is minus the gradient of these lengths."""
        return self.cable_runs(position, orientation).lengths

    def structure_matrix(self, position, orientation=None) -> np.ndarray:
        """A (n, m), the structure matrix at one pose (paper eq. 2); A·T = w.

        position: (dim,) platform reference point in the base frame [m].
        orientation: spatial — a (3, 3) rotation matrix (see ``taut.rotation_zyx``), None for the
        identity; planar — the angle θ about z [rad], None for 0; point masses — must be None.
        Raises ValueError when a cable has zero length at this pose.
        """
        p = real_array("position", position)
        if p.shape != (self.dim,):
            raise ValueError(f"position must have shape ({self.dim},) for a {self.kind!r} robot, got shape {p.shape}")
        R = self._rotation(orientation)
        return self._fill(self._positions(p.reshape(1, -1), "position"), np.ascontiguousarray(R[np.newaxis]), True)[0]

    def structure_matrices(self, positions, orientations=None) -> np.ndarray:
        """A for k poses at once, (k, n, m), computed in one C++ call.

        positions: (k, dim). orientations: spatial — (k, 3, 3), one (3, 3) for every pose, or None
        (identity); planar — (k,) angles [rad], one scalar angle, or None (0); point masses — None.
        Raises ValueError naming the pose and cable when a cable has zero length.
        """
        p3 = self._positions(positions, "positions")
        return self._fill(p3, self._rotations(orientations, p3.shape[0]), False)

    def wrench(self, force=None, moment=None, gravity: bool = True, orientation=None) -> np.ndarray:
        """w = −(F_total ; M_total), (n,): the wrench the cables must supply (paper eq. 1).

        F_total = F + mass·g and M_total = M + (R·c) × (mass·g), with c the centre of mass in the
        platform frame and g the robot's ``gravity``; the gravity terms are there when ``gravity``
        is True and the robot has a mass (without a mass, gravity contributes nothing). M is about
        the platform reference point.

        force: (dim,) external force on the platform [N], None for zero.
        moment: spatial — (3,) [N·m]; planar — the scalar moment about z; point masses — must be
        None. None is zero.
        orientation: as in ``structure_matrix``; needed only for the moment of gravity when the
        centre of mass is off the reference point (an error if it is needed and missing).
        Returns (n,): [−F] (point masses), [−F; −M_z] (planar) or [−F; −M] (spatial).
        """
        kind, dim = self.kind, self.dim
        F = np.zeros(dim) if force is None else real_array("force", force, shape=(dim,))
        if kind == "spatial":
            M = np.zeros(3) if moment is None else real_array("moment", moment, shape=(3,))
        elif kind == "planar":
            if isinstance(moment, np.ndarray) and moment.ndim == 0:
                moment = moment.item()
            if moment is not None and np.ndim(moment) != 0:
                raise ValueError(f"moment must be a scalar (the moment about z) for a planar robot, got {_show(moment)}")
            M = np.zeros(1) if moment is None else np.array([real_scalar("moment", moment)])
        else:
            if moment is not None:
                raise ValueError(f"moment must be None for a point mass ({kind!r}): it takes no moment, got {_show(moment)}")
            M = np.zeros(0)
        gravity = flag("gravity", gravity)
        R = self._rotation(orientation)
        f = self._f
        if gravity and f["mass"] is not None:
            weight = f["mass"] * f["gravity"]
            F = F + weight
            com = f["center_of_mass"]
            if M.size and np.any(com != 0.0):
                if orientation is None:
                    raise ValueError(
                        f"orientation is needed: the centre of mass {_show(com)} is off the platform reference point, "
                        f"so the moment of gravity depends on the orientation (pass orientation, or gravity=False)"
                    )
                c3 = R @ np.pad(com, (0, 3 - dim))
                tau = np.cross(c3, np.pad(weight, (0, 3 - dim)))
                M = M + (tau if kind == "spatial" else tau[2:])
        w = -np.concatenate([F, M])
        w += 0.0  # −0.0 → 0.0
        return w

    def dynamic_wrench(self, position, orientation=None, velocity=None, angular_velocity=None, acceleration=None,
                       angular_acceleration=None, force=None, moment=None, gravity: bool = True) -> np.ndarray:
        """w, the wrench the cables must supply for the platform to move as given (Newton–Euler about
        the platform reference point; the equations are written in ``include/taut/dynamics.hpp``):

            w = ( m·(a_G − g) − F ;  I·α + ω × (I·ω) + c × m·(a_G − g) − M ),
            a_G = a + α × c + ω × (ω × c),   c = R·center_of_mass,   I = R·inertia·Rᵀ,

        so that A·T = w; at rest it is ``wrench(force, moment, gravity, orientation)``, and in free
        fall (a_G = g, no external wrench) it is zero. Every vector is in the base (world) frame.

        One sample, or k at once (computed in one C++ call): give position as (dim,) for one, (k, dim)
        for k; every other argument is then the one-sample form or k of them.

        position: (dim,) the reference point [m] (checked, not used: the wrench does not depend on it).
        orientation: as ``structure_matrix`` (spatial (3, 3) or (k, 3, 3); planar θ or (k,); point: None).
        velocity: (dim,) the reference point's velocity [m/s]; it does not enter w (a rigid body's
        equations hold accelerations and the angular velocity only); None is zero.
        angular_velocity ω, angular_acceleration α: spatial (3,) [rad/s, rad/s²]; planar the scalar
        about z; point masses None. acceleration a: (dim,) of the reference point [m/s²]. None is zero.
        ``taut.angular_velocity_zyx`` turns Z-Y-X Euler-angle rates into ω and α.
        force, moment: the external wrench on the platform, about the reference point, as ``wrench``.
        gravity: add the weight m·g at the centre of mass (True, default) or not.

        A robot without a mass gives −(F ; M). With a mass but no ``inertia`` in the file, an
        angular velocity or acceleration other than zero is a ValueError (the inertia is needed).
        """
        kind, dim, n = self.kind, self.dim, self.n_dof
        p = real_array("position", position)
        if p.ndim not in (1, 2) or p.shape[-1] != dim:
            raise ValueError(f"position must have shape ({dim},) or (k, {dim}) for a {kind!r} robot, got shape {p.shape}")
        single = p.ndim == 1
        k = 1 if single else p.shape[0]
        gravity = flag("gravity", gravity)
        rotations = (np.ascontiguousarray(self._rotation(orientation)[np.newaxis]) if single
                     else self._rotations(orientation, k))

        def vectors(name, value, width):
            """(k, 3): value as (width,) for every sample or (k, width), zero-padded to 3-D."""
            out = np.zeros((k, 3))
            if value is None:
                return out
            arr = real_array(name, value)
            if arr.shape == (width,) or (not single and arr.shape == (k, width)):
                out[:, :width] = arr
            else:
                shapes = f"({width},)" if single else f"({width},) or ({k}, {width})"
                raise ValueError(f"{name} must have shape {shapes} for a {kind!r} robot, got shape {arr.shape}")
            return out

        def about_z(name, value):
            """(k, 3) of a planar robot's scalar about z: a scalar, or (k,) values."""
            out = np.zeros((k, 3))
            if value is None:
                return out
            arr = real_array(name, value)
            if arr.ndim == 0 or (not single and arr.shape == (k,)):
                out[:, 2] = arr
            else:
                raise ValueError(f"{name} must be a scalar (about z) {'' if single else f'or ({k},) values '}"
                                 f"for a planar robot, got shape {arr.shape}")
            return out

        def angular(name, value):
            if kind == "spatial":
                return vectors(name, value, 3)
            if kind == "planar":
                return about_z(name, value)
            if value is not None:
                raise ValueError(f"{name} must be None for a point mass ({kind!r}): it has no rotation, got {_show(value)}")
            return np.zeros((k, 3))

        vectors("velocity", velocity, dim)  # checked only
        omega = angular("angular_velocity", angular_velocity)
        alpha = angular("angular_acceleration", angular_acceleration)
        acc = vectors("acceleration", acceleration, dim)
        F = vectors("force", force, dim)
        if kind in ("point2", "point3") and moment is not None:
            raise ValueError(f"moment must be None for a point mass ({kind!r}): it takes no moment, got {_show(moment)}")
        M = angular("moment", moment)
        f = self._f
        mass = 0.0 if f["mass"] is None else f["mass"]
        inertia = f["inertia"]
        if inertia is None:
            if mass > 0 and (np.any(omega != 0.0) or np.any(alpha != 0.0)):
                raise ValueError(
                    f"{self.name} has a mass but no inertia: an angular velocity or acceleration needs one "
                    f"(add inertia to the robot file: the tensor about the centre of mass, in the platform frame)")
            inertia = np.zeros((3, 3))
        pad = 3 - dim
        com = np.ascontiguousarray(np.pad(f["center_of_mass"], (0, pad)))
        g = np.ascontiguousarray(np.pad(f["gravity"], (0, pad)))
        out = np.empty((k, n))
        _core.dynamic_wrenches(_CORE_KIND[kind], float(mass), com, np.ascontiguousarray(inertia), g, rotations,
                               omega, acc, alpha, F, M, bool(gravity and f["mass"] is not None), out)
        out += 0.0  # −0.0 → 0.0
        return out[0] if single else out


class CableRuns(NamedTuple):
    """Where each cable runs at one pose (``Robot.cable_runs``); m rows, dim coordinates."""

    lengths: np.ndarray        #: (m,) cable length [m]: free length plus the arc wound on the pulley
    wrap_angles: np.ndarray    #: (m,) angle of cable wound on the pulley [rad]; 0 without a pulley
    swivel_angles: np.ndarray  #: (m,) pulley plane's angle about the axis from zero_direction [rad]; NaN without
    exit_points: np.ndarray    #: (m, dim) where the cable leaves the frame: the tangent point, or the anchor
    centers: np.ndarray        #: (m, dim) pulley centres (the anchor without a pulley)
    directions: np.ndarray     #: (m, dim) unit vectors from the platform attachment to the exit point


def _rz(angles: np.ndarray) -> np.ndarray:
    """(k, 3, 3) rotations about z by the given angles: Rz(θ) = rotation_zyx(θ, 0, 0)."""
    c, s = np.cos(angles), np.sin(angles)
    out = np.zeros((angles.shape[0], 3, 3))
    out[:, 0, 0] = c
    out[:, 0, 1] = -s
    out[:, 1, 0] = s
    out[:, 1, 1] = c
    out[:, 2, 2] = 1.0
    return out


# --- shipped models --------------------------------------------------------------------------------

def _models_dir():
    return resources.files("taut").joinpath("models")


def shipped_models() -> list[str]:
    """Names of the robot models shipped with taut (use with ``model_path``), sorted."""
    folder = _models_dir()
    if not folder.is_dir():
        return []
    return sorted(p.name[: -len(".yaml")] for p in folder.iterdir() if p.name.endswith(".yaml"))


def model_path(name: str) -> pathlib.Path:
    """The path of a shipped robot model, e.g. ``model_path("ouyang-shang-2016")``; load it with
    ``Robot.load``. Raises ValueError listing the shipped models for an unknown name."""
    available = shipped_models()
    if not isinstance(name, str) or name not in available:
        raise ValueError(
            f"unknown model {name!r}{_suggest(name, available)}; shipped models: {', '.join(available) or '(none)'}"
        )
    return pathlib.Path(os.fspath(_models_dir().joinpath(name + ".yaml")))
