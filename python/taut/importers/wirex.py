"""WireX models (``.wcrfx``) to taut robots.

WireX (A. Pott; MIT licence) stores a robot as XML. WireX's own
parser was not available to this project; the structure read here is the one BRIEF §7 states and
that cdpyr's ``.wcrfx`` reader and writer (P. Tempel, https://github.com/cable-robots/cdpyr) use::

    <models version="...">
      <robot name="..." motionpattern="3R3T">
        <geometry>
          <chain id="0" platform_id="1" cable_id="1">
            <base x= y= z= a11= ... a33= radius= />    the winch's pulley frame and its radius
            <platform x= y= z= ... />                  the platform attachment (platform frame)
          </chain>
          ...
        </geometry>
        <platform id= name= mass=>
          <centerofgravity x= y= z= />
        </platform>
        <limits fmin= fmax= />                         cable force limits [N] (see below)
      </robot>
    </models>

Mapping to taut, stated where it is an assumption:

- motion patterns ``3R3T`` → ``spatial``, ``1R2T`` → ``planar`` (points in z = 0), ``3T`` →
  ``point3``, ``2T`` → ``point2``.
- ``base`` x, y, z is the frame anchor: with ``radius`` > 0, the point where the cable enters a
  swivelling pulley whose swivel axis is the base frame's z axis (a13, a23, a33) and whose swivel
  angle is 0 along the frame's x axis (a11, a21, a31), as in Pott's pulley model; radius 0 or
  missing is a fixed anchor.
- cable force limits: ``<limits fmin fmax>`` under ``<robot>`` (the element name is taut's
  assumption), or given to the importer (``t_min``/``t_max``, CLI ``--t-min``/``--t-max``), which
  take precedence; without either the import is refused.
- gravity 9.81 m/s² along −z (spatial, point3) or −y (planar, point2), taut's defaults.

Refused with ``file:line: <element>: ...``: several platforms, a chain on another platform, a
motion pattern other than those above, non-numeric or missing coordinates.
"""

from __future__ import annotations

import pathlib

import numpy as np

from ._xml import Element, parse

__all__ = ["read_wirex"]

_PATTERNS = {"3R3T": ("spatial", 3), "1R2T": ("planar", 2), "3T": ("point3", 3), "2T": ("point2", 2)}


def _attribute(element: Element, name: str, default: float | None = None) -> float:
    if name not in element.attrib:
        if default is not None:
            return default
        element.fail(f"missing attribute {name!r}")
    return element.attribute_numbers(name, 1)[0]


def _point(element: Element, dim: int) -> list[float]:
    xyz = [_attribute(element, c) for c in "xyz"]
    if dim == 2:
        if abs(xyz[2]) > 1e-12:
            element.fail(f"z = {xyz[2]!r}: a planar model's points lie in z = 0")
        return xyz[:2]
    return xyz


def read_wirex(path, *, name: str | None = None, mass: bool = True, t_min=None, t_max=None) -> dict:
    """The robot dict (taut's robot-file format) of a WireX ``.wcrfx`` model; see the module
    docstring. t_min, t_max: cable force limits (scalars or per cable) that replace the file's."""
    path = pathlib.Path(path)
    root = parse(path)
    robot = root.require("robot") if root.tag == "models" else root
    if robot.tag != "robot":
        root.fail("not a WireX model: the root element is <models> holding a <robot>")
    pattern = robot.attrib.get("motionpattern", "3R3T")
    if pattern not in _PATTERNS:
        robot.fail(f"motionpattern = {pattern!r} is not imported; taut imports {', '.join(_PATTERNS)}")
    kind, dim = _PATTERNS[pattern]
    geometry = robot.require("geometry")
    chains = geometry.all("chain")
    if not chains:
        geometry.fail("no <chain>: the robot has no cables")
    platforms = robot.all("platform")
    if len(platforms) > 1:
        platforms[1].fail(f"{len(platforms)} platforms: taut imports robots with one platform")
    anchors, attachments, pulleys = [], [], []
    platform_ids = {}  # the chains' platform_id values: one platform, so one value
    for chain in chains:
        if "platform_id" in chain.attrib:
            platform_ids.setdefault(chain.attribute_numbers("platform_id", 1)[0], chain)
            if len(platform_ids) > 1:
                first = next(iter(platform_ids))
                chain.fail(f"platform_id = {chain.attrib['platform_id']!r}, where an earlier chain has "
                           f"{first:g}: taut imports robots with one platform")
        base = chain.require("base")
        anchors.append(_point(base, dim))
        attachments.append(_point(chain.require("platform"), dim))
        radius = _attribute(base, "radius", 0.0)
        if radius < 0:
            base.fail(f"radius = {radius!r}: a pulley radius is >= 0 (0: a fixed anchor)")
        if radius > 0:
            frame = np.array([[_attribute(base, f"a{r}{c}", 1.0 if r == c else 0.0) for c in (1, 2, 3)] for r in (1, 2, 3)])
            axis, zero = frame[:, 2], frame[:, 0]
            # The frame is a rotation, written to a few digits: more than rounding off is refused.
            if np.abs(frame.T @ frame - np.eye(3)).max() > 1e-3:
                base.fail("the pulley frame a11 … a33 is not a rotation (its columns are not orthonormal): "
                          + " ".join(f"{x:g}" for x in frame.ravel()))
            if dim == 2:
                if abs(axis[2]) > 1e-12 or abs(zero[2]) > 1e-12:
                    base.fail("a planar model's pulley axis and zero direction lie in the plane (a33 = a31 = 0)")
                axis, zero = axis[:2], zero[:2]
            pulleys.append({"radius": radius, "axis": (axis + 0.0).tolist(), "zero_direction": (zero + 0.0).tolist()})
        else:
            pulleys.append(None)
    m = len(chains)
    limits = robot.find("limits")
    lo, hi = t_min, t_max
    if lo is None or hi is None:
        if limits is None:
            robot.fail("no cable force limits: the file has no <limits fmin fmax>; give them to the import "
                       "(--t-min / --t-max)")
        lo = _attribute(limits, "fmin") if lo is None else lo
        hi = _attribute(limits, "fmax") if hi is None else hi
    d = {
        "name": name or robot.attrib.get("name") or path.stem,
        "description": f"Imported from WireX model {path.name}.",
        "source": "WireX (A. Pott), model file " + path.name + ".",
        "kind": kind,
        "frame_anchors": anchors,
        "platform_attachments": attachments,
    }
    if any(p is not None for p in pulleys):
        d["pulleys"] = pulleys
    d["tension_limits"] = {"min": _as_plain(lo, m), "max": _as_plain(hi, m)}
    if platforms:
        platform = platforms[0]
        if mass and "mass" in platform.attrib:
            d["mass"] = _attribute(platform, "mass")
        cog = platform.find("centerofgravity")
        if cog is not None and kind in ("spatial", "planar"):
            d["center_of_mass"] = _point(cog, dim)
    d["provenance"] = {"project": "WireX", "files": [path.name],
                       "conventions": "WireX base frame: pulley swivel axis = its z axis (a13 a23 a33), zero "
                                      "swivel angle along its x axis (a11 a21 a31)."}
    return d


def _as_plain(value, m):
    arr = np.asarray(value, dtype=float)
    return float(arr) if arr.ndim == 0 else arr.tolist()
