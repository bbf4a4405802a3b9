"""CASPR trajectories: ``*_trajectories.xml`` splines and ``.traj`` sample files, as taut motions.

The structure follows CASPR's parser (``src/Model/Bodies/Trajectory/JointTrajectory.m``):

- ``<trajectories>`` → ``<joint_trajectories>`` → one element per trajectory, its kind by tag:
  ``linear_spline_trajectory`` (each ``<point>`` has ``<q>``), ``cubic_spline_trajectory``
  (``<q>``, ``<q_dot>``), ``quintic_spline_trajectory`` (``<q>``, ``<q_dot>``, ``<q_ddot>``),
  ``cubic_spline_average_velocity_trajectory`` (``<q>``; ``<q_dot>`` at the first and last point,
  each interior velocity the mean of its two segments' average velocities). Attributes ``id``,
  ``time_definition`` ("relative": each point's ``time`` is the duration of the segment that ends
  there; "absolute": the time itself; the first point is at 0) and ``time_step`` (the sampling).
  ``parabolic_blend_trajectory`` is not imported (an error naming the element).
- ``.traj``: a first line ending in ``t,<time step>``, then one line per sample
  ``q,<q…>,v,<q̇…>,a,<q̈…>,f,<cable forces…>,``.

q is CASPR's joint vector: SPATIAL_EULER_XYZ (x y z a b g) with R = Rx(a)·Ry(b)·Rz(g), so a
spatial spline has ``euler="xyz"`` and q̇, q̈ are those angles' rates (turned into ω, α in the base
frame when sampled); PLANAR_XY (x y θ); TRANSLATIONAL_XYZ (x y z). Each coordinate is interpolated
on its own, as CASPR does, and sampled as CASPR samples: every ``time_step`` from each segment's
start, the first sample of each later segment left out, no end added
(``Spline.sample(step=..., per_segment=True)``).
"""

from __future__ import annotations

import pathlib

import numpy as np

from ..motion import Motion, Spline
from ._xml import Element, ModelImportError, parse

__all__ = ["read_caspr_trajectories", "read_caspr_motion", "read_caspr_traj"]

_ORDERS = {
    "linear_spline_trajectory": "linear",
    "cubic_spline_trajectory": "cubic",
    "quintic_spline_trajectory": "quintic",
    "cubic_spline_average_velocity_trajectory": "cubic",
}
_SIZES = {"spatial": 6, "planar": 3, "point3": 3}


def _kind(kind: str) -> str:
    if kind not in _SIZES:
        raise ValueError(f"kind = {kind!r}: CASPR's joints give spatial, planar or point3 motions")
    return kind


def _trajectory(element: Element, kind: str):
    """(Spline, time step) of one trajectory element."""
    tag = element.tag
    if tag not in _ORDERS:
        element.fail(f"trajectory type <{tag}> is not imported; taut imports {', '.join(_ORDERS)}")
    definition = element.attrib.get("time_definition")
    if definition not in ("relative", "absolute"):
        element.fail(f"time_definition = {definition!r}: must be 'relative' or 'absolute'")
    step = element.attribute_numbers("time_step", 1)
    if step is None or not step[0] > 0:
        element.fail("time_step: a positive sampling time is needed")
    points = element.require("points").all("point")
    if len(points) < 2:
        element.fail(f"{len(points)} point(s): a trajectory needs at least two")
    d = _SIZES[kind]
    order = _ORDERS[tag]
    average = tag == "cubic_spline_average_velocity_trajectory"
    times, q, qd, qdd = [], [], [], []
    for i, point in enumerate(points):
        if i == 0:
            times.append(0.0)
        else:
            t = point.attribute_numbers("time", 1)
            if t is None:
                point.fail("no time attribute")
            times.append(t[0] if definition == "absolute" else times[-1] + t[0])
        q.append(point.require("q").numbers(d))
        wants_velocity = order in ("cubic", "quintic") and (not average or i in (0, len(points) - 1))
        qd.append(point.require("q_dot").numbers(d) if wants_velocity else [0.0] * d)
        qdd.append(point.require("q_ddot").numbers(d) if order == "quintic" else [0.0] * d)
    t, q, qd, qdd = (np.array(x, dtype=float) for x in (times, q, qd, qdd))
    if average:
        slopes = np.diff(q, axis=0) / np.diff(t)[:, None]
        qd[1:-1] = 0.5 * (slopes[:-1] + slopes[1:])
    options = {"linear": {}, "cubic": {"velocities": qd}, "quintic": {"velocities": qd, "accelerations": qdd}}[order]
    try:
        spline = Spline.through(kind, t, q, order, euler="xyz" if kind == "spatial" else "zyx", **options)
    except ValueError as exc:
        element.fail(str(exc))
    return spline, float(step[0])


def read_caspr_trajectories(path, kind: str) -> dict:
    """Every trajectory of a CASPR ``*_trajectories.xml`` file: id → (``Spline``, time step [s]).

    kind: the robot's kind (``robot.kind``: spatial, planar or point3), which CASPR's file leaves
    to its bodies file. Raises ModelImportError (``file:line: <element>: ...``)."""
    kind = _kind(kind)
    root = parse(pathlib.Path(path))
    if root.tag != "trajectories":
        root.fail("not a CASPR trajectories file: the root element is <trajectories>")
    joint = root.require("joint_trajectories")
    out = {}
    for element in joint.children:
        name = element.attrib.get("id")
        if not name:
            element.fail("no id")
        out[name] = _trajectory(element, kind)
    return out


def read_caspr_motion(path, kind: str, trajectory: str | None = None) -> Motion:
    """The ``Motion`` of a CASPR trajectory: a ``.traj`` file's samples, or the named trajectory
    of a ``*_trajectories.xml`` file (the only one when not named) sampled at its time step."""
    path = pathlib.Path(path)
    if path.suffix == ".traj":
        if trajectory is not None:
            raise ValueError(f"trajectory = {trajectory!r}: a .traj file holds one trajectory")
        return read_caspr_traj(path, kind)[0]
    splines = read_caspr_trajectories(path, kind)
    if trajectory is None:
        if len(splines) != 1:
            raise ValueError(f"{path.name} holds {len(splines)} trajectories ({', '.join(splines)}): name one")
        trajectory = next(iter(splines))
    if trajectory not in splines:
        raise ValueError(f"{path.name}: no trajectory {trajectory!r}; the trajectories are {', '.join(splines)}")
    spline, step = splines[trajectory]
    return spline.sample(step=step, per_segment=True)


def read_caspr_traj(path, kind: str):
    """(``Motion``, cable forces (k, m)) of a CASPR ``.traj`` file (see the module docstring)."""
    kind = _kind(kind)
    path = pathlib.Path(path)
    d = _SIZES[kind]
    lines = [line.strip() for line in path.read_text(encoding="utf-8").splitlines() if line.strip()]

    def fail(number, message):
        raise ModelImportError(f"{path.name}:{number}: {message}")

    if not lines or "t," not in lines[0]:
        fail(1, "the first line gives the time step: ...t,<time step>")
    try:
        step = float(lines[0].split("t,")[-1].strip().rstrip(","))
    except ValueError:
        fail(1, f"{lines[0]!r}: the time step is not a number")
    if not step > 0:
        fail(1, f"time step {step!r}: must be positive")
    rows, forces = [], []
    for number, line in enumerate(lines[1:], start=2):
        fields = [f.strip() for f in line.split(",")]
        try:
            iq, iv, ia, i_f = (fields.index(tag) for tag in ("q", "v", "a", "f"))
        except ValueError:
            fail(number, "a sample line is q,<…>,v,<…>,a,<…>,f,<…>")
        try:
            values = [[float(x) for x in fields[lo + 1:hi]] for lo, hi in ((iq, iv), (iv, ia), (ia, i_f))]
            force = [float(x) for x in fields[i_f + 1:] if x != ""]
        except ValueError as exc:
            fail(number, f"not a number: {exc}")
        for name, vals in zip(("q", "v", "a"), values):
            if len(vals) != d:
                fail(number, f"{name} has {len(vals)} values; a {kind} motion has {d}")
        rows.append(values)
        forces.append(force)
    if not rows:
        fail(2, "no samples")
    data = np.array(rows)
    times = step * np.arange(len(rows))
    motion = Motion.from_coordinates(kind, times, data[:, 0], data[:, 1], data[:, 2],
                                     euler="xyz" if kind == "spatial" else "zyx")
    width = max(len(f) for f in forces)
    cable_forces = np.full((len(rows), width), np.nan)
    for s, f in enumerate(forces):
        cable_forces[s, :len(f)] = f
    return motion, cable_forces
