"""Interference: where cables touch each other or run through the platform.

Each cable is the straight segment of its free length, from its platform attachment to where it
leaves the frame (the anchor, or with a pulley the tangent point: the arc on the pulley is not
checked). The rules, and the exact segment distance, are written in ``include/taut/interference.hpp``:

* **cable–cable**: two cables interfere when the distance between their segments is below the cable
  ``diameter`` (the distance between centre lines at which two cables of that diameter touch), or
  when they meet: a distance within rounding (1e-12 of the coordinates) is reported as 0, so that
  the default diameter 0 finds the cables that cross. Pairs that share an end by design — the same platform attachment (IPAnema 1 joins two cables at
  each platform point) or the same frame anchor — meet there at every pose and are not checked.
* **cable–platform**: a cable interferes when it passes through the interior of the platform's
  convex body: the hull of ``platform_shape.vertices`` from the robot file, else of the
  attachments. Touching the surface is not interference. A flat body (a plate, e.g. IPAnema 1's
  square of attachments) has no interior in space: a cable enters it when it crosses the plate's
  polygon or runs in its plane over it. Point masses have no body.

A planar robot's cables all lie in its one plane, so cables that cross in the plane touch here; a
real machine that crosses them runs them in different planes, which the planar model does not
describe (``planar-5``'s two lower cables cross by design).
"""

from __future__ import annotations

import itertools
from dataclasses import dataclass

import numpy as np

from . import _core
from ._checks import real_array, real_scalar

__all__ = ["interference", "interference_sweep", "InterferenceResult", "InterferenceSweep", "ConvexBody", "convex_body",
           "platform_body", "segment_distances"]

# Relative size below which a body's spread along a direction is none (the body is flat).
_FLAT = 1e-9


@dataclass(frozen=True)
class ConvexBody:
    """A convex body as half-spaces ``normals[k]·x ≤ offsets[k]`` (unit normals) in the platform frame,
    3-D coordinates (z = 0 for a planar robot). A flat body (``plane`` not None: [n, c] with n·x = c)
    is a polygon in that plane, its faces are its edges. ``tolerance`` [m]: the depth a cable must
    reach inside to count."""

    normals: np.ndarray   # (f, 3)
    offsets: np.ndarray   # (f,)
    plane: np.ndarray | None
    tolerance: float

    def depths(self, points) -> np.ndarray:
        """(k,) how deep each point (k, dim) lies inside the body [m]: min over the faces of
        offset − n·x (and, flat, minus the distance to the plane); negative outside."""
        x = np.asarray(points, dtype=float)
        x = np.pad(x, ((0, 0), (0, 3 - x.shape[1])))
        depth = (self.offsets[np.newaxis, :] - x @ self.normals.T).min(axis=1)
        if self.plane is not None:
            depth = np.minimum(depth, -np.abs(x @ self.plane[:3] - self.plane[3]))
        return depth

    def _core_args(self):
        faces = np.ascontiguousarray(np.column_stack([self.normals, self.offsets]))
        plane = np.zeros(4) if self.plane is None else np.ascontiguousarray(self.plane, dtype=float)
        return faces, self.plane is not None, plane, float(self.tolerance)


_NO_BODY = ConvexBody(np.zeros((0, 3)), np.zeros(0), None, 0.0)


def _hull_faces(points: np.ndarray, tolerance: float):
    """Facets of the hull of points (k, d) in d = 1, 2 or 3 coordinates, as (normals (f, d), offsets):
    every hyperplane through d of the points with all of them on one side. Brute force over the
    subsets, fine for a few dozen points."""
    k, d = points.shape
    normals, offsets = [], []
    for subset in itertools.combinations(range(k), d):
        if d == 1:
            normal = np.ones(1)
        elif d == 2:
            edge = points[subset[1]] - points[subset[0]]
            normal = np.array([-edge[1], edge[0]])
        else:
            normal = np.cross(points[subset[1]] - points[subset[0]], points[subset[2]] - points[subset[0]])
        size = np.linalg.norm(normal)
        if size <= _FLAT * max(1.0, np.abs(points).max()) ** (d - 1):
            continue
        normal = normal / size
        offset = normal @ points[subset[0]]
        side = points @ normal - offset
        for sign in (1.0, -1.0):
            if np.all(sign * side <= tolerance):
                n, c = sign * normal, sign * offset
                if not any(np.abs(n - m).max() <= 1e-9 and abs(c - o) <= tolerance for m, o in zip(normals, offsets)):
                    normals.append(n)
                    offsets.append(c)
    return np.array(normals).reshape(-1, d), np.array(offsets)


def convex_body(vertices) -> ConvexBody:
    """The convex hull of ``vertices`` (k, 2) or (k, 3) as a ``ConvexBody``. 2-D vertices (a planar
    robot) give a polygon in the plane z = 0 (or, all on one line, a flat segment)."""
    v = real_array("vertices", vertices)
    if v.ndim != 2 or v.shape[1] not in (2, 3) or len(v) == 0:
        raise ValueError(f"vertices must have shape (k, 2) or (k, 3), got {v.shape}")
    planar = v.shape[1] == 2
    centre = v.mean(axis=0)
    centred = v - centre
    scale = max(float(np.abs(centred).max()), 1e-12)
    tolerance = 1e-9 * max(1.0, scale)
    _, spread, directions = np.linalg.svd(centred)
    rank = int(np.sum(spread > _FLAT * scale * np.sqrt(len(v))))
    full = v.shape[1]
    if rank == 0:
        raise ValueError("all the vertices are one point: a body needs extent")
    if rank < full - 1:
        raise ValueError("the vertices all lie on one line: a body needs extent in two directions")
    basis = directions[:rank]  # (rank, full): the body's own coordinates
    local = centred @ basis.T
    normals_local, offsets = _hull_faces(local, tolerance)
    normals = normals_local @ basis  # back to the robot's coordinates
    offsets = offsets + normals @ centre
    plane = None
    if rank < full:
        plane_normal = directions[rank]
        plane = np.append(plane_normal, plane_normal @ centre)
    normals3 = np.pad(normals, ((0, 0), (0, 3 - full)))
    if plane is not None and planar:  # a segment in the plane z = 0: its "plane" is the line
        plane = np.array([plane[0], plane[1], 0.0, plane[2]])
    if len(normals3) > 64:
        raise ValueError(f"the hull has {len(normals3)} faces: at most 64")
    return ConvexBody(np.ascontiguousarray(normals3), np.ascontiguousarray(offsets), plane, tolerance)


def platform_body(robot) -> ConvexBody | None:
    """The platform's body for the cable–platform check: the hull of ``robot.platform_shape``, else of
    the attachments; None for a point mass."""
    if robot.kind in ("point2", "point3"):
        return None
    shape = robot.platform_shape
    return convex_body(robot.attachments if shape is None else shape)


def _geometry(robot):
    from .robot import _CORE_KIND

    return _CORE_KIND[robot.kind], robot._anchors3, robot._attachments3, robot._pulleys7


def _diameter(diameter) -> float:
    d = real_scalar("diameter", diameter)
    if d < 0:
        raise ValueError(f"diameter = {d!r}: must be non-negative (m)")
    return d


_KIND_NAMES = {0: "none", 1: "cable-cable", 2: "cable-platform", -1: "no direction"}


@dataclass(frozen=True)
class InterferenceResult:
    """Interference at one pose. ``distances`` (m, m): the distance between cables i and j [m], NaN on
    the diagonal and for pairs not checked (a shared end); ``pairs`` the (i, j), i < j, closer than
    the diameter; ``platform_cables`` the cables that enter the platform's body; ``clearance`` the
    smallest distance checked; ``kind`` "none", "cable-cable" (when any pair interferes) or
    "cable-platform"."""

    kind: str
    pairs: list
    platform_cables: list
    distances: np.ndarray
    clearance: float
    diameter: float

    @property
    def interferes(self) -> bool:
        return bool(self.pairs or self.platform_cables)


def interference(robot, position, orientation=None, *, diameter: float = 0.0, platform: bool = True) -> InterferenceResult:
    """Cable–cable and cable–platform interference of ``robot`` at one pose (see the module docstring).

    position, orientation: as in ``robot.structure_matrix``. diameter: the cables' diameter [m]
    (0: only cables that meet). platform: False skips the cable–platform check.
    Raises ValueError when a cable has no direction at this pose.
    """
    p = real_array("position", position)
    if p.shape != (robot.dim,):
        raise ValueError(f"position must have shape ({robot.dim},) for a {robot.kind!r} robot, got shape {p.shape}")
    R = np.ascontiguousarray(robot._rotation(orientation))
    d = _diameter(diameter)
    body = platform_body(robot) if platform else None
    m = robot.n_cables
    flat_distances = np.empty(m * (m - 1) // 2)
    entering = np.zeros(m, dtype=np.uint8)
    p3 = np.pad(p, (0, 3 - robot.dim))
    kind, a, _, _, clearance = _core.interference(*_geometry(robot), d, *(body or _NO_BODY)._core_args(), p3, R,
                                                  flat_distances, entering)
    if int(kind) == int(_core.InterferenceKind.NO_DIRECTION):
        robot._no_direction(p3[np.newaxis], R[np.newaxis], (0, a), True)
    distances = np.full((m, m), np.nan)
    upper = np.triu_indices(m, 1)
    distances[upper] = flat_distances
    distances.T[upper] = flat_distances
    # interference.hpp's cables_touch: below the diameter, or meeting (the core reports 0 for those)
    pairs = [(int(i), int(j)) for i, j in zip(*upper)
             if flat_distances[_pair(i, j, m)] < d or flat_distances[_pair(i, j, m)] == 0.0]
    return InterferenceResult(_KIND_NAMES[int(kind)], pairs, [int(i) for i in np.flatnonzero(entering)], distances,
                              float(clearance), d)


def _pair(i, j, m):
    return i * (2 * m - i - 1) // 2 + (j - i - 1)


@dataclass(frozen=True)
class InterferenceSweep:
    """Interference over positions × orientations: per position, ``kind`` (0 none, 1 cable–cable,
    2 cable–platform, −1 a cable without direction) at the first interfering orientation, that
    ``orientation`` (−1 when none), the pair ``cable_a``, ``cable_b`` (``cable_b`` −1 for the
    platform), and the ``clearance`` (smallest pair distance over the orientations) [m]."""

    kind: np.ndarray
    orientation: np.ndarray
    cable_a: np.ndarray
    cable_b: np.ndarray
    clearance: np.ndarray
    diameter: float

    @property
    def free(self) -> np.ndarray:
        """(k,) bool: no interference at any orientation of the set."""
        return self.kind == 0


def interference_sweep(robot, positions3: np.ndarray, rotations: np.ndarray, *, diameter: float = 0.0,
                       platform: bool = True, threads: int = 0) -> InterferenceSweep:
    """The sweep in C++ over positions3 (k, 3) (z = 0 in a plane) and rotations (q, 3, 3), on
    ``threads`` threads (0: every core). ``taut.workspace(..., interference=True)`` calls it."""
    d = _diameter(diameter)
    body = platform_body(robot) if platform else None
    k = len(positions3)
    kind, orientation = np.empty(k, dtype=np.int32), np.empty(k, dtype=np.int32)
    a, b, clearance = np.empty(k, dtype=np.int32), np.empty(k, dtype=np.int32), np.empty(k)
    _core.interference_sweep(*_geometry(robot), d, *(body or _NO_BODY)._core_args(),
                             np.ascontiguousarray(positions3, dtype=float), np.ascontiguousarray(rotations, dtype=float),
                             int(threads), kind, orientation, a, b, clearance)
    return InterferenceSweep(kind, orientation, a, b, clearance, d)


def segment_distances(a, b, c, d) -> np.ndarray:
    """(k, 3): the distance between segments a–b and c–d (each (k, 3)) and the parameters s, t of
    the closest points a + s·(b − a), c + t·(d − c) (exact; ``include/taut/interference.hpp``)."""
    arrays = []
    for name, x in zip("abcd", (a, b, c, d)):
        x = real_array(name, x)
        if x.ndim not in (1, 2) or x.shape[-1] != 3:
            raise ValueError(f"{name} must have shape (3,) or (k, 3) (points in space), got shape {x.shape}")
        arrays.append(np.ascontiguousarray(x.reshape(-1, 3)))
    if len({len(x) for x in arrays}) != 1:
        raise ValueError(f"a, b, c and d must hold as many points each, got {[len(x) for x in arrays]}")
    out = np.empty((len(arrays[0]), 3))
    _core.segment_distances(*arrays, out)
    return out
