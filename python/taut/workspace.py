"""Workspace sweeps: where can the robot hold its loads?

``workspace(robot, where, orientations, wrenches)`` asks, for every position of ``where`` (an array
of positions or a ``Grid``), whether the robot is

* **wrench-feasible**: for every orientation and every wrench of the set, some tensions within the
  robot's limits balance it (``A(p, R)·T = w``, ``t_min ≤ T ≤ t_max``), decided by an exact solver;
* with a **margin** (``margin=True``, the default): the smallest over the set of the max-margin
  value, the largest distance from the limits that some balancing tensions keep (N; negative where
  infeasible: how much the limits lack);
* **interference-free** (``interference=True``): for every orientation, no two cables closer than
  ``diameter`` and no cable through the platform's body (``taut.interference``; the rules are in
  ``python/taut/interference.py``);
* **wrench-closure** (``closure=True``): for every orientation, the cables can balance every wrench
  with positive tensions and no upper limit: rank A = n and some T > 0 has A·T = 0. The test is the
  closure ratio ρ = max{s : A·T = 0, s ≤ T ≤ 1}, computed exactly, and closure is ρ > 1e-9
  (the derivation is in ``include/taut/workspace.hpp``).

The whole sweep runs in C++ on every core, one call per chunk of positions, with nothing done per
position in Python.
"""

from __future__ import annotations

import itertools
import math
import os
import sys
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Callable

import numpy as np

from . import _core
from ._checks import real_array, thread_count
from .kinematics import check_rotation
from .robot import _CORE_KIND, _rz
from ._text import status_summary
from .sag import sag_options
from .solver import Status, _method, _settings

#: ρ must exceed this for closure (workspace.hpp: kClosureTolerance).
CLOSURE_TOLERANCE = _core.CLOSURE_TOLERANCE


@dataclass(frozen=True)
class Grid:
    """A regular grid of positions: ``count[i]`` points from ``lower[i]`` to ``upper[i]`` on each axis.

    Build it with ``Grid.from_step(lower, upper, step)`` or ``Grid.from_count(lower, upper, count)``;
    one axis per coordinate of the robot's positions (``robot.dim``: 2 for planar and point2, 3 for
    spatial and point3). Positions run with the last axis fastest (numpy's C order for an array of
    shape ``count``).
    """

    lower: tuple[float, ...]
    upper: tuple[float, ...]
    count: tuple[int, ...]

    def __post_init__(self):
        d = len(self.lower)
        if d not in (2, 3) or len(self.upper) != d or len(self.count) != d:
            raise ValueError(
                f"a grid has 2 or 3 axes with one lower bound, upper bound and count each; got "
                f"lower={self.lower}, upper={self.upper}, count={self.count}"
            )
        for i, (lo, hi, c) in enumerate(zip(self.lower, self.upper, self.count)):
            if not (math.isfinite(lo) and math.isfinite(hi)):
                raise ValueError(f"grid axis {i}: bounds must be finite, got {lo}, {hi}")
            if hi < lo:
                raise ValueError(f"grid axis {i}: upper bound {hi} is below lower bound {lo}")
            if c < 1 or (c == 1 and hi != lo):
                raise ValueError(f"grid axis {i}: {c} point(s) cannot span {lo} … {hi}; give at least 2")
            if c > 1 and hi == lo:
                raise ValueError(f"grid axis {i}: {c} points on the zero-length span {lo} … {hi} would repeat one "
                                 f"position {c} times; give count 1 for a fixed coordinate")

    @classmethod
    def from_count(cls, lower, upper, count) -> "Grid":
        """``count`` points per axis (an int for every axis, or one per axis), ends included."""
        lower, upper = _bounds(lower, upper)
        counts = np.asarray(count)
        if counts.dtype.kind not in "iu":
            raise TypeError(f"count must be integer(s), got {count!r}")
        if counts.ndim > 1 or counts.size not in (1, len(lower)):
            raise ValueError(f"count must be one integer or {len(lower)} (one per axis), got {count!r}")
        counts = np.broadcast_to(counts, (len(lower),))
        counts = tuple(int(c) for c in counts)
        counts = tuple(1 if lo == hi else c for lo, hi, c in zip(lower, upper, counts))
        return cls(lower, upper, counts)

    @classmethod
    def from_step(cls, lower, upper, step) -> "Grid":
        """Points ``lower + i·step`` up to ``upper`` on each axis; the span must be a whole number of
        steps (to 1e-9 relative), so that ``upper`` is on the grid."""
        lower, upper = _bounds(lower, upper)
        steps = real_array("step", step)
        if steps.ndim > 1 or steps.size not in (1, len(lower)):
            raise ValueError(f"step must be one number or {len(lower)} (one per axis), got {step!r}")
        steps = np.broadcast_to(steps, (len(lower),))
        counts = []
        for i, (lo, hi, s) in enumerate(zip(lower, upper, steps)):
            if lo == hi:
                counts.append(1)
                continue
            if not s > 0:
                raise ValueError(f"step[{i}] is {s}: steps must be positive")
            intervals = (hi - lo) / s
            whole = round(intervals)
            if whole < 1 or abs(intervals - whole) > 1e-9 * max(1.0, intervals):
                raise ValueError(
                    f"grid axis {i}: the span {lo} … {hi} is {intervals:.6g} steps of {s}, not a whole "
                    f"number; adjust the bounds or give a count instead"
                )
            counts.append(whole + 1)
        return cls(lower, upper, tuple(counts))

    @property
    def shape(self) -> tuple[int, ...]:
        return self.count

    @property
    def size(self) -> int:
        return math.prod(self.count)  # Python's integers: a huge grid's size is exact, not wrapped

    @property
    def axes(self) -> list[np.ndarray]:
        return [np.linspace(lo, hi, c) for lo, hi, c in zip(self.lower, self.upper, self.count)]

    @property
    def step(self) -> tuple[float, ...]:
        """The spacing per axis (0 for an axis of one point)."""
        return tuple((hi - lo) / (c - 1) if c > 1 else 0.0 for lo, hi, c in zip(self.lower, self.upper, self.count))

    @property
    def dimension(self) -> int:
        """The number of axes with more than one point: 3 for a volume, 2 for an area."""
        return sum(c > 1 for c in self.count)

    @property
    def cell_volume(self) -> float:
        """The volume (area, length) an interior point stands for: the product of the steps of the
        axes with more than one point; NaN for a grid of one point, which has no extent."""
        return math.prod(s for s, c in zip(self.step, self.count) if c > 1) if self.dimension else math.nan

    def volume_of(self, inside) -> float:
        """The volume (area, length) of the set whose indicator on the grid's points is ``inside``
        ((size,) bool), by the trapezoid rule: a point stands for its cell, halved on each axis where
        it is at an end (a face point for half a cell, a corner of a box for an eighth). A box that
        is inside at every point has exactly the box's volume; points × cell volume would be
        (count/(count − 1))^d times it. NaN for a grid of one point (no extent)."""
        v = np.asarray(inside).reshape(self.count)
        for c in reversed(self.count):  # one axis at a time: no per-point array of weights
            ends = 0.5 * v[..., 0] + 0.5 * v[..., -1] if c > 1 else 0.0
            v = v.sum(axis=-1, dtype=float) - ends
        return float(v) * self.cell_volume

    def positions(self) -> np.ndarray:
        """All points, shape (size, number of axes)."""
        out = np.empty((self.size, len(self.count)))
        view = out.reshape(self.count + (len(self.count),))  # written in place: no meshgrid copies
        for i, axis in enumerate(self.axes):
            view[..., i] = axis.reshape([-1 if j == i else 1 for j in range(len(self.count))])
        return out


def _bounds(lower, upper) -> tuple[tuple[float, ...], tuple[float, ...]]:
    lower = real_array("lower", lower, ndim=1)
    upper = real_array("upper", upper, shape=lower.shape)
    return tuple(float(v) for v in lower), tuple(float(v) for v in upper)


def frame_box(robot) -> tuple[np.ndarray, np.ndarray]:
    """(lower, upper): the box of the frame anchors, stretched to take in the home pose, where the
    robot has one (a suspended robot's anchors are all at about one height and its platform works
    below them: the anchors alone give a flat box). The default grid of ``taut workspace`` and
    ``within: frame`` in a study."""
    points = robot.anchors if robot.home_position is None else np.vstack([robot.anchors, robot.home_position])
    return points.min(axis=0), points.max(axis=0)


def wrench_box(lower, upper) -> np.ndarray:
    """The vertices of the box ``lower ≤ w ≤ upper`` of wrenches, shape (2^d, n) with d the number
    of components whose bounds differ. Checking them is checking the whole box: the wrenches the
    cables can supply at one pose form a convex set."""
    lower = real_array("lower", lower, ndim=1)
    upper = real_array("upper", upper, shape=lower.shape)
    bad = np.flatnonzero(lower > upper)
    if bad.size:
        i = int(bad[0])
        raise ValueError(f"wrench box: lower[{i}] = {lower[i]} is greater than upper[{i}] = {upper[i]}")
    choices = [(lo,) if lo == hi else (lo, hi) for lo, hi in zip(lower, upper)]
    return np.array(list(itertools.product(*choices)), dtype=float)


@dataclass(frozen=True)
class WorkspaceResult:
    """The verdict on every position. Arrays have one entry per position, in the order given (for a
    grid: C order of ``grid.shape``; ``grid_view`` reshapes)."""

    positions: np.ndarray  # (k, dim): dim = robot.dim, 2 for a robot in a plane
    status: np.ndarray  # (k,) int32: the first failing solve's status, else its success status; INVALID_INPUT
    # where a cable has zero length (the position on an anchor), INFEASIBLE where a sag limit exceeds t_max
    margin: np.ndarray | None  # (k,) N: min over the set of the max-margin value s*; None unless asked
    closure_ratio: np.ndarray | None  # (k,) ρ ∈ [0, 1], min over orientations; NaN where rank A < n
    rotations: np.ndarray  # (q, 3, 3)
    wrenches: np.ndarray  # (q, s, n): the wrenches checked, gravity included
    method: str
    elapsed: float  # seconds, the whole sweep
    threads: int
    grid: Grid | None = None
    robot_name: str = ""
    interference: object = None  # an InterferenceSweep (taut.interference) when asked for, else None

    def __len__(self) -> int:
        return len(self.status)

    def __repr__(self) -> str:  # short, as numpy's: sizes and shares, not every position
        where = f" (grid {' × '.join(map(str, self.grid.count))})" if self.grid is not None else ""
        text = (f"WorkspaceResult({self.robot_name or 'robot'}: {len(self):,} positions{where}, {len(self.rotations)} "
                f"orientation(s) × {self.wrenches.shape[1]} wrench(es), method {self.method!r}; wrench-feasible "
                f"{100 * self.fraction:.2f} %")
        if self.closure is not None:
            text += f", wrench-closure {100 * self.closure_fraction:.2f} %"
        return text + f"; {status_summary(self.status)})"

    @property
    def feasible(self) -> np.ndarray:
        """(k,) bool: wrench-feasible for every orientation and wrench of the set."""
        return self.status >= 0

    @property
    def interference_free(self) -> np.ndarray | None:
        """(k,) bool: no interference at any orientation of the set (None unless asked)."""
        return None if self.interference is None else self.interference.free

    @property
    def closure(self) -> np.ndarray | None:
        """(k,) bool: wrench-closure for every orientation (None unless asked)."""
        if self.closure_ratio is None:
            return None
        with np.errstate(invalid="ignore"):
            return self.closure_ratio > CLOSURE_TOLERANCE

    @property
    def fraction(self) -> float:
        """The share of positions that are wrench-feasible."""
        return float(self.feasible.mean()) if len(self) else float("nan")

    @property
    def closure_fraction(self) -> float | None:
        c = self.closure
        return None if c is None else float(c.mean()) if len(c) else float("nan")

    @property
    def volume(self) -> float | None:
        """The wrench-feasible volume (m³; m² for a plane of the grid), by the trapezoid rule over the
        grid (``Grid.volume_of``: a grid feasible everywhere gives its box's volume); None without a
        grid, NaN for a grid of one point."""
        return None if self.grid is None else self.grid.volume_of(self.feasible)

    @property
    def closure_volume(self) -> float | None:
        """The wrench-closure volume, as ``volume``."""
        c = self.closure
        return None if self.grid is None or c is None else self.grid.volume_of(c)

    @property
    def poses(self) -> int:
        """Positions × orientations: the poses asked about."""
        return len(self) * len(self.rotations)

    @property
    def poses_per_second(self) -> float:
        return self.poses / self.elapsed if self.elapsed > 0 else float("inf")

    def status_counts(self) -> dict[str, int]:
        """How many positions ended with each status, by name."""
        values, counts = np.unique(self.status, return_counts=True)
        return {Status(int(v)).name: int(c) for v, c in zip(values, counts)}

    def grid_view(self, values: np.ndarray) -> np.ndarray:
        """A per-position array reshaped to the grid's shape."""
        if self.grid is None:
            raise ValueError("the positions were not given as a Grid")
        return np.asarray(values).reshape(self.grid.shape)

    def columns(self) -> dict[str, np.ndarray]:
        """The per-position columns written by ``save``."""
        out = {axis: self.positions[:, i] for i, axis in enumerate("xyz"[: self.positions.shape[1]])}
        out.update({
            "status": self.status,
            "feasible": self.feasible,
        })
        if self.margin is not None:
            out["margin"] = self.margin
        if self.closure_ratio is not None:
            out["closure"] = self.closure
            out["closure_ratio"] = self.closure_ratio
        if self.interference is not None:
            out["interference_free"] = self.interference.free
            out["clearance"] = self.interference.clearance
        return out

    def save(self, path) -> Path:
        """Writes the result: ``.npz`` (the columns plus the sets checked and the grid) or ``.csv``
        (one row per position, a header line)."""
        path = Path(path)
        cols = self.columns()
        if path.suffix == ".npz":
            extra = {"rotations": self.rotations, "wrenches": self.wrenches, "method": np.array(self.method),
                     "robot": np.array(self.robot_name)}
            if self.grid is not None:
                extra.update(grid_lower=np.array(self.grid.lower), grid_upper=np.array(self.grid.upper),
                             grid_count=np.array(self.grid.count))
            np.savez_compressed(path, **cols, **extra)
        elif path.suffix == ".csv":  # status by name, as in the trajectory CSV; the .npz keeps the codes
            names = list(cols)
            codes, which = np.unique(cols["status"], return_inverse=True)
            text = {c: np.char.mod("%.10g" if cols[c].dtype.kind == "f" else "%d", cols[c]) for c in names if c != "status"}
            text["status"] = np.array([Status(int(v)).name for v in codes], dtype=str)[which]
            with open(path, "w") as f:
                f.write(",".join(names) + "\n")
                for begin in range(0, len(self), CHUNK):
                    rows = np.column_stack([text[c][begin:begin + CHUNK] for c in names])
                    f.writelines(",".join(row) + "\n" for row in rows)
        else:
            raise ValueError(f"output {str(path)!r}: the file name must end in .npz or .csv")
        return path


def _positions(robot, where) -> tuple[np.ndarray, Grid | None]:
    """(k, dim) positions and the grid they came from, if any."""
    dim = robot.dim
    if isinstance(where, Grid):
        if len(where.count) != dim:
            raise ValueError(
                f"the grid has {len(where.count)} axes, but positions of {robot.name} ({robot.kind}) have {dim} "
                f"coordinates"
            )
        return where.positions(), where
    positions = real_array("positions", where)
    if positions.ndim == 1:
        positions = positions.reshape(1, -1)
    if positions.ndim != 2 or positions.shape[1] != dim:
        raise ValueError(f"positions must have shape (k, {dim}) for {robot.name} ({robot.kind}), got {positions.shape}")
    return positions, None


def _orientation_set(robot, orientations) -> tuple[np.ndarray, list]:
    """The orientation set as (q, 3, 3) rotation matrices, and each orientation as ``Robot.wrench``
    takes it: rotation matrices (spatial), angles about z in rad (planar), None (point masses); None
    is the identity."""
    kind = robot.kind
    if orientations is None:
        identity = {"spatial": np.eye(3), "planar": 0.0}.get(kind)
        return np.eye(3).reshape(1, 3, 3), [identity]
    if kind == "spatial":
        R = check_rotation(orientations, "orientations")
        R = R.reshape(-1, 3, 3)
        if len(R) == 0:
            raise ValueError("orientations is empty: give at least one rotation matrix, or None")
        return np.ascontiguousarray(R), list(R)
    if kind == "planar":
        angles = real_array("orientations", orientations)
        if angles.ndim > 1:  # a rotation matrix would become 9 angles
            raise ValueError(f"orientations of a planar robot ({robot.name}) are angles about z: one number or "
                             f"shape (q,), got shape {angles.shape}")
        angles = angles.reshape(-1)
        if angles.size == 0:
            raise ValueError("orientations is empty: give at least one angle, or None")
        return _rz(angles), [float(a) for a in angles]
    raise ValueError(f"orientations must be None for a point mass ({kind!r}): it has no orientation")


def _wrench_sets(robot, orientations: list, wrenches, gravity: bool) -> np.ndarray:
    """(q, s, n): each wrench of the set plus, with gravity, the weight's share for each orientation."""
    n = robot.n_dof
    if wrenches is None:
        w = np.zeros((1, n))
    else:
        w = real_array("wrenches", wrenches)
        if w.shape == (n,):
            w = w.reshape(1, n)
        if w.ndim != 2 or w.shape[1] != n:
            raise ValueError(f"wrenches must have shape ({n},) or (s, {n}) for {robot.name}, got {w.shape}")
    sets = np.repeat(w[np.newaxis], len(orientations), axis=0)
    if gravity:
        for o, orientation in enumerate(orientations):
            sets[o] += robot.wrench(gravity=True, orientation=orientation)
    return np.ascontiguousarray(sets)


#: Positions per C++ call: large enough that starting threads costs nothing, small enough for a
#: progress bar that moves.
CHUNK = 1 << 16


def memory_needed(positions: int, dim: int, margin: bool, closure: bool) -> int:
    """Bytes a sweep of that many positions keeps: the positions (dim float64 each), the status
    (int32) and, when asked, the margin and the closure ratio (float64 each)."""
    return positions * (8 * dim + 4 + 8 * bool(margin) + 8 * bool(closure))


def available_memory() -> int | None:
    """Bytes of memory free for a new allocation (Linux: MemAvailable), None where unknown."""
    try:
        with open("/proc/meminfo") as f:
            for line in f:
                if line.startswith("MemAvailable:"):
                    return int(line.split()[1]) * 1024
    except OSError:
        pass
    try:
        return os.sysconf("SC_AVPHYS_PAGES") * os.sysconf("SC_PAGE_SIZE")
    except (AttributeError, ValueError, OSError):
        return None


#: The share of the free memory a sweep may take: the rest is left to the machine.
MEMORY_SHARE = 0.5


class WorkspaceTooLarge(ValueError):
    """A sweep whose results would not fit in memory, refused before anything is allocated."""

    def __init__(self, positions: int, needed: int, available: int, fits: int):
        self.positions, self.needed, self.available, self.fits = positions, needed, available, fits
        super().__init__(
            f"{positions:,} positions would keep {byte_size(needed)} of results, more than half the {byte_size(available)} "
            f"of memory free; at most {fits:,} positions fit: a coarser grid, margin=False, or the positions in parts"
        )


def byte_size(n: float) -> str:
    """'11.5 GiB': a number of bytes in binary units."""
    for unit in ("B", "KiB", "MiB", "GiB", "TiB"):
        if n < 1024 or unit == "TiB":
            return f"{n:.3g} {unit}" if unit != "B" else f"{int(n)} B"
        n /= 1024


def check_memory(positions: int, dim: int, margin: bool, closure: bool) -> None:
    """Raises WorkspaceTooLarge when the sweep's results would take more than MEMORY_SHARE of the
    free memory."""
    available = available_memory()
    needed = memory_needed(positions, dim, margin, closure)
    if available is not None and needed > MEMORY_SHARE * available:
        fits = int(MEMORY_SHARE * available // memory_needed(1, dim, margin, closure))
        raise WorkspaceTooLarge(positions, needed, available, fits)


def _progress_callback(progress, total: int):
    """A progress(done, total) callable, or None: True draws a bar on stderr; None does when
    stderr is a terminal and the sweep takes more than one chunk."""
    if callable(progress):
        return progress, None
    if progress is None:
        progress = sys.stderr.isatty() and total > CHUNK
    if not progress:
        return None, None
    from .reproduce import Progress

    bar = Progress(True, lines=True)
    bar.stage(f"workspace: {total:,} positions")
    return bar.update, bar


def workspace(
    robot,
    where,
    orientations=None,
    wrenches=None,
    *,
    gravity: bool = True,
    margin: bool = True,
    closure: bool = False,
    feasibility: bool = True,
    method: str = "auto",
    threads: int | None = None,
    progress: bool | Callable[[int, int], None] | None = None,
    sag: dict | None = None,
    settings=None,
    accelerations=None,
    interference: bool = False,
    diameter: float = 0.0,
) -> WorkspaceResult:
    """Wrench-feasibility (and optionally wrench-closure) of ``robot`` at every position of ``where``.

    robot: a ``taut.Robot``. where: a ``Grid`` or positions, shape (k, robot.dim). orientations: None (the identity), a rotation matrix (3, 3)
    or q of them (q, 3, 3) for a spatial robot; an angle or q angles (rad) for a planar one.
    wrenches: the set the cables must supply at every orientation, shape (n,) or (s, n), in the
    convention of ``solve`` (w = −(F; M), the external wrench with its sign turned); ``wrench_box``
    gives a box's vertices; None is the zero wrench. gravity: add the weight of ``robot.mass`` at
    each orientation. margin: compute the margin too, the smallest over the set of the max-margin
    value s* = max{s : A·T = w, t_min + s ≤ T ≤ t_max − s} (≥ 0 exactly where feasible; a second LP
    per wrench). closure: compute the closure ratio too. feasibility: False skips the wrench
    set (closure only; ``status`` is then NOT_RUN). method: the feasibility solver ("auto": the exact
    method for the robot's redundancy). progress: True for a progress bar on stderr, False for none,
    None (default) for a bar when stderr is a terminal and the sweep is large, or a callable
    progress(done, total) called after each chunk of positions.
    A sweep whose results would take more than half the free memory is refused before it starts
    (``WorkspaceTooLarge``, a ValueError, saying how many positions fit).
    settings: a ``taut.Settings`` for every solve, None for the defaults.
    accelerations: None, or a box (lower, upper) of n values each — the reference point's
    acceleration (dim values, m/s²) then the angular acceleration (spatial 3, planar 1, rad/s²),
    base frame — that the platform must reach from rest at every position and orientation (the
    dynamic feasible workspace). At zero velocity the wrench is affine in the accelerations, so the
    box's vertices, added to every wrench of the set, decide it exactly
    (``taut.motion.acceleration_wrench_sets``, where what changes with a velocity is said too). A
    robot without a mass needs no wrench to accelerate (``Robot.dynamic_wrench``): the box then
    adds nothing (``taut workspace`` warns of it).
    interference: also check cable–cable and cable–platform interference at every position and
    orientation (``result.interference``, ``result.interference_free``); diameter: the cables'
    diameter [m] for it.
    sag: None, or the keyword arguments of ``taut.sag_min_tensions`` (linear_density, max_sag,
    max_relative_sag, min_frequency, gravity) as a dict: the lower limits then follow each cable's
    sag at every position and orientation; where one exceeds the cable's t_max the position's status
    is INFEASIBLE (no tensions are allowed at all: the limits are their own proof).
    """
    total = where.size if isinstance(where, Grid) else None
    if total is not None:
        check_memory(total, len(where.count), margin, closure)
    positions, grid = _positions(robot, where)
    if total is None:
        check_memory(len(positions), positions.shape[1], margin, closure)
    rotations, orientation_list = _orientation_set(robot, orientations)
    w = _wrench_sets(robot, orientation_list, wrenches, gravity)
    if accelerations is not None:
        from .motion import acceleration_wrench_sets

        w = acceleration_wrench_sets(robot, orientation_list, w, accelerations)
    if not feasibility:
        w = w[:, :0, :]
    n, m = robot.n_dof, robot.n_cables
    chosen = _method(method, n, m) if feasibility else _core.Method.AUTO  # no feasibility solve: no method
    threads = thread_count(threads)
    pad = (0, 3 - robot.dim)
    anchors = np.ascontiguousarray(np.pad(robot.anchors, ((0, 0), pad)))
    attachments = np.ascontiguousarray(np.pad(robot.attachments, ((0, 0), pad)))
    t_min, t_max = robot.t_min, robot.t_max
    no_sag = (np.empty(0), 0.0, 0.0, 0.0, np.zeros(3))
    sag_arguments = no_sag if sag is None else sag_options(robot, sag)
    k = len(positions)
    status = np.empty(k, dtype=np.int32)
    margins = np.empty(k if margin else 0)
    ratio = np.empty(k if closure else 0)
    report, bar = _progress_callback(progress, k)
    config = _settings(settings)
    start = time.perf_counter()
    for begin in range(0, k, CHUNK):
        end = min(k, begin + CHUNK)
        chunk3 = np.ascontiguousarray(np.pad(positions[begin:end], ((0, 0), pad)))  # a chunk at a time: no copy of all
        _core.workspace(_CORE_KIND[robot.kind], anchors, attachments, t_min, t_max, chunk3, rotations, w,
                        chosen, margin, closure, threads, status[begin:end], margins[begin:end], ratio[begin:end],
                        robot._pulleys7, *sag_arguments, *config._core_args, grid.count[-1] if grid is not None else 0)
        if report is not None:
            report(end, k)
    sweep = None
    if interference:
        from .interference import interference_sweep

        sweep = interference_sweep(robot, np.pad(positions, ((0, 0), pad)), rotations, diameter=diameter,
                                   threads=threads)
    elapsed = time.perf_counter() - start
    if bar is not None:
        bar.done()
    return WorkspaceResult(positions, status, margins if margin else None, ratio if closure else None, rotations, w,
                           _core.method_name(chosen), elapsed, threads, grid, robot.name, sweep)


def _boundary(inside: np.ndarray) -> np.ndarray:
    """Grid points of ``inside`` with a grid neighbour outside it (or on the grid's edge)."""
    padded = np.pad(inside, 1, constant_values=False)
    core = tuple(slice(1, -1) for _ in inside.shape)
    interior = inside.copy()
    for axis in range(inside.ndim):
        for shift in (-1, 1):
            interior &= np.roll(padded, shift, axis=axis)[core]
    return inside & ~interior


def _slice_levels(categories: np.ndarray, slices: int) -> list[int]:
    """Up to ``slices`` z indices, evenly spread over the levels where anything is feasible (or has
    closure), so that no panel is spent on an empty end of the grid."""
    nz = categories.shape[2]
    busy = np.flatnonzero(categories.reshape(-1, nz).max(axis=0) > 0)
    first, last = (busy[0], busy[-1]) if busy.size else (0, nz - 1)
    return sorted(set(np.linspace(first, last, min(slices, last - first + 1)).round().astype(int)))


def _panels(grid: Grid):
    """The axes a picture of the grid shows, (panel x, panel y, slice) — x, y at each z, or for a flat
    grid its two axes with extent (x, z for a vertical slice) — and a function that turns a
    per-position array into an array of those three axes."""
    shape = grid.shape + (1,) * (3 - len(grid.shape))  # a robot in a plane: its grid has two axes
    order = sorted(range(3), key=lambda i: shape[i] == 1) if grid.dimension <= 2 else [0, 1, 2]
    return order, lambda values: np.asarray(values).reshape(shape).transpose(order)


def plot_workspace(result: WorkspaceResult, path, robot=None, slices: int = 6) -> Path:
    """A PNG of the result: slices of a grid at evenly spaced z (or the plane of a 2-D grid),
    coloured by margin where one was computed and by feasibility otherwise, beside a 3-D scatter of
    the feasible set's boundary coloured by height (of the feasible positions, coloured by margin,
    when there is no grid). ``robot`` adds its frame anchors."""
    from .figures import _pyplot, check_image_path

    path = check_image_path(path)
    plt = _pyplot("plot_workspace")
    from matplotlib.colors import ListedColormap

    grid = result.grid
    feasible = result.feasible
    closure = result.closure
    quantity = result.margin
    title = f"{result.robot_name or 'robot'}: wrench-feasible {100 * result.fraction:.1f} % of {len(result):,} positions"
    if closure is not None:
        title += f", wrench-closure {100 * result.closure_fraction:.1f} %"
    if result.interference is not None:
        title += (f"; interference (red, cable diameter {1000 * result.interference.diameter:g} mm) at "
                  f"{100 * (1 - result.interference_free.mean()):.1f} %")
    # Categories when there is no margin: 0 neither, 1 closure only, 2 feasible.
    categories = feasible.astype(int) * 2
    if closure is not None:
        categories = np.maximum(categories, closure.astype(int))
    category_colours = ListedColormap(["#d9d9d9", "#9ecae1", "#08519c"])
    category_names = ["infeasible", "closure only", "wrench-feasible"] if closure is not None else ["infeasible", "", "wrench-feasible"]

    planar = grid is not None and grid.dimension <= 2
    if grid is not None:
        (a, b, c), panel = _panels(grid)
        extra = 3 - len(grid.count)
        lows, highs = grid.lower + (0.0,) * extra, grid.upper + (0.0,) * extra
        steps, grid_axes = grid.step + (0.0,) * extra, grid.axes + [np.zeros(1)] * extra
    if planar:
        aspect = (highs[b] - lows[b]) / max(highs[a] - lows[a], 1e-12)
        size = (10, float(np.clip(1.3 + 7.5 * aspect, 4, 11)))
    else:
        size = (17, 7.5) if grid is not None else (10, 8)
    fig = plt.figure(figsize=size, layout="constrained")
    fig.suptitle(title, fontsize=13)
    image = None
    if grid is not None:
        cats = panel(categories)
        values = None if quantity is None else panel(np.where(feasible, quantity, np.nan))
        levels = _slice_levels(cats, slices)
        cols = 1 if planar else 3
        rows = math.ceil(len(levels) / cols)
        sub = fig.subfigures(1, 1 if planar else 2, width_ratios=None if planar else [1.35, 1])
        slice_fig = sub if planar else sub[0]
        axes = np.atleast_1d(slice_fig.subplots(rows, cols, sharex=True, sharey=True, squeeze=False)).ravel()
        xs, ys, zs = grid_axes[a], grid_axes[b], grid_axes[c]
        extent = [xs[0] - steps[a] / 2, xs[-1] + steps[a] / 2, ys[0] - steps[b] / 2, ys[-1] + steps[b] / 2]
        for ax, level in zip(axes, levels):
            if values is None:
                image = ax.imshow(cats[:, :, level].T, origin="lower", extent=extent, cmap=category_colours,
                                  vmin=-0.5, vmax=2.5, interpolation="nearest")
            else:
                ax.imshow(np.ones_like(cats[:, :, level].T), origin="lower", extent=extent,
                          cmap=ListedColormap(["#d9d9d9"]), interpolation="nearest")
                image = ax.imshow(values[:, :, level].T, origin="lower", extent=extent, cmap="viridis",
                                  vmin=np.nanmin(values) if np.isfinite(values).any() else 0,
                                  vmax=np.nanmax(values) if np.isfinite(values).any() else 1, interpolation="nearest")
            if robot is not None:  # the anchors that lie in the slice's rectangle, with room to see them
                anchors = np.asarray(robot.anchors)[:, [a, b]]
                seen = ((anchors >= np.array(extent[0::2]) - 1e-9) & (anchors <= np.array(extent[1::2]) + 1e-9)).all(axis=1)
                if seen.any():
                    ax.scatter(anchors[seen, 0], anchors[seen, 1], s=40, c="k", marker="s", zorder=3, clip_on=False)
                    pad = 0.03 * max(extent[1] - extent[0], extent[3] - extent[2])
                    ax.set_xlim(extent[0] - pad, extent[1] + pad)
                    ax.set_ylim(extent[2] - pad, extent[3] + pad)
            share = panel(feasible)[:, :, level].mean()
            free = result.interference_free
            if free is not None:  # interfering positions hatched in red over the slice
                clash = ~panel(free)[:, :, level].T
                ax.contourf(np.linspace(extent[0], extent[1], clash.shape[1] + 1)[:-1] + steps[a] / 2,
                            np.linspace(extent[2], extent[3], clash.shape[0] + 1)[:-1] + steps[b] / 2,
                            clash.astype(float), levels=[0.5, 1.5], colors="none", hatches=["xxx"]) if clash.any() else None
                ax.imshow(np.ma.masked_where(~clash, clash), origin="lower", extent=extent, cmap=ListedColormap(["#d62728"]),
                          alpha=0.45, interpolation="nearest", vmin=0, vmax=1)
            if not planar:
                ax.set_title(f"z = {zs[level]:.3g} m · {100 * share:.0f} % feasible", fontsize=11)
            ax.set_aspect("equal")
        for ax in axes[len(levels):]:
            ax.set_visible(False)
        for ax in axes[(rows - 1) * cols:]:
            ax.set_xlabel(f"{'xyz'[a]} [m]")
        for ax in axes[::cols]:
            ax.set_ylabel(f"{'xyz'[b]} [m]")
        if values is None:
            bar = slice_fig.colorbar(image, ax=axes.tolist(), ticks=[0, 1, 2], shrink=0.8)
            bar.ax.set_yticklabels(category_names)
        else:
            slice_fig.colorbar(image, ax=axes.tolist(), shrink=0.8, label="margin [N] (grey: infeasible)")
        scatter_fig = None if planar else sub[1]
    else:
        scatter_fig = fig
    if scatter_fig is not None:
        from matplotlib.lines import Line2D

        space = result.positions.shape[1] == 3
        ax = scatter_fig.add_subplot(projection="3d" if space else None)
        if grid is not None:  # the shape of the set; the slices show the margin
            shown = _boundary(feasible.reshape(grid.shape)).ravel()
            label, colours, colour_label = "boundary of the wrench-feasible set", None, "z [m]"
        else:
            shown = feasible
            label = "wrench-feasible positions"
            colours, colour_label = (None, "z [m]") if quantity is None else (quantity[shown], "margin [N]")
        points = result.positions[shown]
        limit = 40_000
        if len(points) > limit:
            pick = np.random.default_rng(0).choice(len(points), limit, replace=False)
            points = points[pick]
            colours = None if colours is None else colours[pick]
        if not space and colours is None:
            colours, colour_label = np.zeros(len(points)), "feasible"
        coordinates = points.T if space else points.T[:2]
        dots = ax.scatter(*coordinates, s=2 if space else 6, c=points[:, 2] if colours is None else colours,
                          cmap="viridis")
        scatter_fig.colorbar(dots, ax=ax, shrink=0.6, label=colour_label)
        handles = [Line2D([], [], ls="", marker="o", markersize=5, color=dots.cmap(0.6), label=label)]
        if robot is not None:
            anchors = np.asarray(robot.anchors)
            ax.scatter(*anchors.T, s=40, c="k", marker="s")
            handles.append(Line2D([], [], ls="", marker="s", markersize=6, color="k", label="frame anchors"))
        ax.set_xlabel("x [m]")
        ax.set_ylabel("y [m]")
        ax.set_title(f"{label} (colour: {colour_label.split()[0]})", fontsize=11)
        ax.legend(handles=handles, loc="upper left" if space else "best", fontsize=9)
        extent = np.ptp(np.vstack([result.positions] + ([np.asarray(robot.anchors)] if robot is not None else [])), axis=0)
        if space:
            ax.set_zlabel("z [m]")
            ax.set_box_aspect(extent + 1e-9)
        else:
            ax.set_aspect("equal")
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path
