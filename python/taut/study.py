"""Design studies: a robot family swept over many designs, each reduced to metrics, on Dask.

``study(family, designs, evaluation, client=None, out=None)`` builds the robot of every design
(``taut.family``), evaluates it with the C++ workspace sweep and returns a pandas DataFrame, one
row per design: the parameters, ``valid`` and ``reason`` (why a design's robot is invalid), and
the metrics of the evaluation.

Metrics (NaN where they do not apply: an invalid design, nothing feasible, a part not asked for):

* ``feasible_fraction``: the share of the evaluation's positions that are wrench-feasible for every
  orientation and wrench of its set (``taut.workspace``); ``feasible_volume``: the feasible volume by the
  trapezoid rule over the grid (``WorkspaceResult.volume``: a box feasible everywhere gives the
  box's volume; m³, m² in a plane, NaN for a grid of one point);
* ``margin_min``, ``margin_median``, ``margin_mean``: the margin (the max-margin value s*, N) over the
  feasible positions (``margin: true``, the default);
* ``closure_fraction``: the share with wrench closure (``closure: true``);
* ``wrench_box``: at the reference pose (``reference``), the largest s such that every wrench of the
  box w0 ± s·h is held, h the box's half-widths per unit of s. A box is held exactly when its
  vertices are (the wrenches the cables supply at one pose form a convex set), so s is the smallest,
  over the 2^n vertex directions d of h, of the LP max{s : A·T − s·(d∘h) = w0, t_min ≤ T ≤ t_max};
  NaN where w0 itself is not held;
* ``tension_sum_mean``: the mean over the reference trajectory's samples (``trajectory``) of the sum
  of tensions (``taut.solve_trajectory``, min Σ T), NaN unless every sample is solved;
  ``trajectory_solved``: the share of samples solved.

Designs: ``"grid"`` (every combination of the parameters' values), ``{"sample": "random" | "lhs",
"count": N, "seed": S}`` (uniform or Latin-hypercube over the ranges, ``scipy.stats.qmc``), a list
of mappings (one per design), or ``{"optimise": {"maximise": METRIC, "subject_to": {METRIC:
{"min": a, "max": b}}, "generations": G, "population": P, "seed": S, "tol": t}}``: scipy's
``differential_evolution`` (max(5, P × parameters) proposals per generation, scipy's smallest
population being 5, evaluated together; the initial population and all G generations unless ``tol``
> 0 stops it earlier, scipy's relative convergence test; the ``generation`` column says which); a
design that breaks a constraint, is invalid or has a NaN objective scores worse than every design
that keeps them. A seed is a whole number ≥ 0 (an optimisation's at most 2³² − 1). The metric and
the constraints must be ones the evaluation computes (``closure_fraction`` needs ``closure: true``,
``wrench_box`` a ``reference``, the trajectory's metrics a ``trajectory``, the margins ``margin``):
else a StudyError before any work.

Engine: Dask. Each task evaluates a batch of designs (``batch_size``; by default sized from the
work per design so that a task holds about 0.5 s of work, far above Dask's overhead per task, and
every worker thread gets at least two tasks); results stream back as tasks finish
(``distributed.as_completed``). ``client=None`` starts an in-process cluster (one worker thread,
the sweep on every core: nothing to start); a ``distributed.Client`` or a scheduler address
("tcp://host:8786") uses a cluster (the sweep on ``threads`` cores per task, default 1: Dask's
worker threads are the parallelism); ``client=False`` runs serially in this process without Dask.
A task whose worker dies is run again elsewhere (Dask's retries).

Results: with ``out=DIR``, every finished batch is written at once as ``DIR/parts/*.parquet``; at
the end ``DIR/results.parquet`` holds the table, with the study (family, evaluation, designs), taut's
version and the machine in its metadata (key ``taut.study``, JSON; also ``DIR/study.json``).
``resume=True`` keeps the designs already in ``DIR/parts`` and evaluates only the others (a
different study in DIR is an error, and so is a sample or an optimisation without a seed, whose
designs differ from run to run). Every design of a list or sample is its own row with its own id, designs with
the same values included. ``seconds`` (the design's evaluation time), ``sweep_seconds``
(the C++ workspace sweep's part of it) and ``worker`` differ from run to run; every other column is
the same on any engine and after ``resume``.
"""

from __future__ import annotations

import datetime
import itertools
import json
import math
import os
import pathlib
import shutil
import socket
import sys
import time
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Callable

import numpy as np

from . import __version__
from ._extras import require
from .family import Family, FamilyError, InvalidDesign, _suggest, checked_mapping
from .kinematics import rotation_zyx
from .robot import Robot, read_utf8, yaml_problem
from .solver import _method, methods, solve_batch
from .trajectory import solve_trajectory
from .workspace import Grid, frame_box, workspace, wrench_box

__all__ = ["Evaluation", "StudyError", "METRICS", "study", "load_study", "designs_of", "pareto_front"]

#: metric columns, in table order
METRICS = ("feasible_fraction", "feasible_volume", "margin_min", "margin_median", "margin_mean", "closure_fraction",
           "wrench_box", "tension_sum_mean", "trajectory_solved")
#: columns that change from run to run: the design's whole evaluation time, the C++ workspace
#: sweep's part of it (s), and the Dask worker that ran it
RUN_COLUMNS = ("seconds", "sweep_seconds", "worker")
#: a task's target amount of work (s) on an idle core, far above what Dask adds per task (benchmarks/study_bench.py)
TASK_SECONDS = 0.5
#: the cost model of one design, for sizing tasks: seconds per LP of the sweep on one core, and
#: seconds per design around it (building the robot, the metrics); benchmarks/study_bench.py checks it
SECONDS_PER_SOLVE = 1.5e-6
SECONDS_PER_DESIGN = 6e-4


class StudyError(ValueError):
    """A study that cannot run as given (its file, an option, the scheduler): raised before any work."""


def _mapping(where: str, value, keys, required=()) -> Mapping:
    return checked_mapping(where, value, keys, required, StudyError)


def _floats(where: str, value, size: int | None = None) -> np.ndarray:
    try:
        arr = np.asarray(value, dtype=float)
    except (TypeError, ValueError):
        raise StudyError(f"{where} = {value!r}: must be numbers") from None
    if not np.all(np.isfinite(arr)) or (size is not None and arr.shape != (size,)):
        raise StudyError(f"{where} = {value!r}: must be {size if size else ''} finite numbers".replace("  ", " "))
    return arr


# --- evaluation ------------------------------------------------------------------------------------

_EVALUATION_KEYS = ("grid", "orientations", "degrees", "wrenches", "wrench_box", "gravity", "margin", "closure",
                    "method", "reference", "trajectory")


@dataclass(frozen=True)
class Evaluation:
    """What is computed for each design (the study file's ``evaluation``; see the module docstring).

    grid: {lower, upper, count | step} fixed positions, or {within: frame, count | step, inset}: the
    box of each design's frame anchors, stretched to its home pose (``taut.workspace.frame_box``, as
    ``taut workspace``'s default grid), shrunk by ``inset`` (a share of each side, default 0) on
    every side. orientations: a list of Z-Y-X angle triples (spatial) or angles (planar), radians
    unless ``degrees: true``. wrenches: a list of w (w = −(F; M), as ``taut.workspace``);
    wrench_box: {lower, upper}, its vertices join the set. gravity (default true), margin (true),
    closure (false), method ("auto"). reference: {position, orientation, wrench, box}: the pose of
    the ``wrench_box`` metric (position default: the home pose, else the centre of the anchors;
    orientation default: the identity),
    the box's centre w0 (default 0, plus the weight with gravity) and half-widths h (one per DOF,
    ≥ 0). trajectory: {from, to, samples, orientation, wrench}: a straight line of positions for
    ``tension_sum_mean``.
    """

    spec: dict

    @classmethod
    def from_dict(cls, spec) -> "Evaluation":
        spec = dict(_mapping("evaluation", spec, _EVALUATION_KEYS, ("grid",)))
        grid = _mapping("evaluation.grid", spec["grid"], ("lower", "upper", "count", "step", "within", "inset"))
        if "within" in grid:
            if grid["within"] != "frame":
                raise StudyError(f"evaluation.grid.within = {grid['within']!r}: the only box is 'frame'")
            if "lower" in grid or "upper" in grid:
                raise StudyError("evaluation.grid: give within: frame, or lower and upper, not both")
            inset = grid.get("inset", 0.0)
            if isinstance(inset, bool) or not isinstance(inset, (int, float)) or not 0 <= inset < 0.5:
                raise StudyError(f"evaluation.grid.inset = {inset!r}: a share of each side, a number in [0, 0.5)")
        elif "lower" not in grid or "upper" not in grid:
            raise StudyError("evaluation.grid: give lower and upper, or within: frame")
        if ("count" in grid) == ("step" in grid):
            raise StudyError("evaluation.grid: give count or step (one of them)")
        if "within" in grid and "step" in grid:
            raise StudyError("evaluation.grid: within: frame takes a count per axis (a step need not divide every "
                             "design's frame)")
        method = spec.get("method", "auto")
        names = [m["name"] for m in methods()]
        if method not in names:
            raise StudyError(f"evaluation.method = {method!r}: not a method{_suggest(str(method), names)}; one of "
                             f"{', '.join(names)}")
        for key in ("gravity", "margin", "closure", "degrees"):
            if key in spec and not isinstance(spec[key], bool):
                raise StudyError(f"evaluation.{key} = {spec[key]!r}: true or false")
        if "reference" in spec:
            _mapping("evaluation.reference", spec["reference"], ("position", "orientation", "wrench", "box"), ("box",))
        if "trajectory" in spec:
            trajectory = _mapping("evaluation.trajectory", spec["trajectory"],
                                  ("from", "to", "samples", "orientation", "wrench"), ("from", "to"))
            samples = trajectory.get("samples", 21)
            if isinstance(samples, bool) or not isinstance(samples, int) or samples < 2:
                raise StudyError(f"evaluation.trajectory.samples = {samples!r}: an integer ≥ 2")
        return cls(spec)

    # parts, for one robot (all checked against it by ``check``)
    def _angles(self, robot: Robot, value, where: str):
        scale = math.pi / 180 if self.spec.get("degrees", False) else 1.0
        if robot.kind == "spatial":
            a = _floats(where, value, 3) * scale
            return rotation_zyx(*a)
        if robot.kind == "planar":
            return float(_floats(where, [value] if np.ndim(value) == 0 else value, 1)[0]) * scale
        raise StudyError(f"{where}: {robot.name} is a point mass ({robot.kind}): it has no orientation")

    def grid(self, robot: Robot) -> Grid:
        g = self.spec["grid"]
        if g.get("within") == "frame":
            lower, upper = frame_box(robot)  # as taut workspace's default grid: a suspended robot's is not flat
            inset = float(g.get("inset", 0.0)) * (upper - lower)
            lower, upper = lower + inset, upper - inset
        else:
            lower = _floats("evaluation.grid.lower", g["lower"], robot.dim)
            upper = _floats("evaluation.grid.upper", g["upper"], robot.dim)
        try:
            if "count" in g:
                return Grid.from_count(lower, upper, g["count"])
            return Grid.from_step(lower, upper, g["step"])
        except (TypeError, ValueError) as exc:
            raise StudyError(f"evaluation.grid: {exc}") from None

    def orientations(self, robot: Robot):
        given = self.spec.get("orientations")
        if given is None:
            return None
        if not isinstance(given, list) or not given:
            raise StudyError(f"evaluation.orientations = {given!r}: a non-empty list")
        found = [self._angles(robot, v, f"evaluation.orientations[{i}]") for i, v in enumerate(given)]
        return np.array(found) if robot.kind == "spatial" else np.array(found, dtype=float)

    def wrenches(self, robot: Robot):
        n = robot.n_dof
        sets = []
        given = self.spec.get("wrenches") or []
        if not isinstance(given, list):
            raise StudyError(f"evaluation.wrenches = {given!r}: a list of wrenches, each {n} numbers")
        for i, w in enumerate(given):
            sets.append(_floats(f"evaluation.wrenches[{i}]", w, n).reshape(1, n))
        if "wrench_box" in self.spec:
            box = _mapping("evaluation.wrench_box", self.spec["wrench_box"], ("lower", "upper"), ("lower", "upper"))
            sets.append(wrench_box(_floats("evaluation.wrench_box.lower", box["lower"], n),
                                   _floats("evaluation.wrench_box.upper", box["upper"], n)))
        return np.vstack(sets) if sets else None

    def _pose(self, robot: Robot, spec: Mapping, where: str):
        if "position" in spec:
            position = _floats(f"{where}.position", spec["position"], robot.dim)
        elif robot.home_position is not None:
            position = robot.home_position
        else:
            position = 0.5 * (robot.anchors.min(axis=0) + robot.anchors.max(axis=0))
        orientation = None
        if "orientation" in spec:
            orientation = self._angles(robot, spec["orientation"], f"{where}.orientation")
        elif robot.kind == "spatial":
            orientation = np.eye(3)
        elif robot.kind == "planar":
            orientation = 0.0
        return position, orientation

    def _wrench(self, robot: Robot, spec: Mapping, where: str, orientation):
        w = np.zeros(robot.n_dof) if "wrench" not in spec else _floats(f"{where}.wrench", spec["wrench"], robot.n_dof)
        if self.spec.get("gravity", True):
            w = w + robot.wrench(gravity=True, orientation=orientation)
        return w

    def check(self, robot: Robot) -> None:
        """Every part read against one robot (the family's nominal design): wrong sizes fail here,
        before any work."""
        method = self.spec.get("method", "auto")
        try:  # a method for other redundancies would fail every design alike, not one
            _method(method, robot.n_dof, robot.n_cables)
        except ValueError as exc:
            raise StudyError(f"evaluation.method = {method!r} cannot solve {robot.name}: {exc}") from None
        self.grid(robot)
        self.orientations(robot)
        self.wrenches(robot)
        if "reference" in self.spec:
            spec = self.spec["reference"]
            _, R = self._pose(robot, spec, "evaluation.reference")
            self._wrench(robot, spec, "evaluation.reference", R)
            h = _floats("evaluation.reference.box", spec["box"], robot.n_dof)
            if np.any(h < 0) or not np.any(h > 0):
                raise StudyError(f"evaluation.reference.box = {spec['box']!r}: half-widths ≥ 0, not all zero")
        if "trajectory" in self.spec:
            spec = self.spec["trajectory"]
            _floats("evaluation.trajectory.from", spec["from"], robot.dim)
            _floats("evaluation.trajectory.to", spec["to"], robot.dim)
            _, R = self._pose(robot, spec, "evaluation.trajectory")
            self._wrench(robot, spec, "evaluation.trajectory", R)

    def needs(self, metric: str) -> str | None:
        """The setting this evaluation lacks to compute ``metric`` (None: it computes it)."""
        s = self.spec
        if metric.startswith("margin_") and not s.get("margin", True):
            return "margin: true"
        if metric == "closure_fraction" and not s.get("closure", False):
            return "closure: true"
        if metric == "wrench_box" and "reference" not in s:
            return "reference: {box: [...]}"
        if metric in ("tension_sum_mean", "trajectory_solved") and "trajectory" not in s:
            return "trajectory: {from: [...], to: [...]}"
        return None

    def solves(self, robot: Robot) -> int:
        """The LPs one design takes, roughly: for sizing tasks."""
        grid = self.grid(robot)
        q = len(self.spec.get("orientations") or [None])
        w = self.wrenches(robot)
        s = 1 if w is None else len(w)
        count = grid.size * q * s * (2 if self.spec.get("margin", True) else 1)
        if self.spec.get("closure", False):
            count += grid.size * q
        if "reference" in self.spec:
            count += 2 ** robot.n_dof
        if "trajectory" in self.spec:
            count += self.spec["trajectory"].get("samples", 21)
        return count

    def metrics(self, robot: Robot, threads: int) -> dict:
        """The metrics of one robot (see the module docstring)."""
        s = self.spec
        margin, closure = s.get("margin", True), s.get("closure", False)
        result = workspace(robot, self.grid(robot), self.orientations(robot), self.wrenches(robot),
                           gravity=s.get("gravity", True), margin=margin, closure=closure,
                           method=s.get("method", "auto"), threads=threads, progress=False)
        out = dict.fromkeys(METRICS, math.nan)
        out["feasible_fraction"] = result.fraction
        out["feasible_volume"] = result.volume
        if margin:
            held = result.margin[result.feasible]
            if held.size:
                out["margin_min"], out["margin_median"] = float(held.min()), float(np.median(held))
                out["margin_mean"] = float(held.mean())
        if closure:
            out["closure_fraction"] = result.closure_fraction
        if "reference" in s:
            out["wrench_box"] = self.wrench_box(robot, threads)
        if "trajectory" in s:
            out["tension_sum_mean"], out["trajectory_solved"] = self.trajectory_tensions(robot)
        out["poses"] = result.poses
        out["sweep_seconds"] = result.elapsed
        return out

    def wrench_box(self, robot: Robot, threads: int = 1) -> float:
        """The ``wrench_box`` metric: the largest s with the box w0 ± s·h held at the reference pose."""
        spec = self.spec["reference"]
        position, R = self._pose(robot, spec, "evaluation.reference")
        w0 = self._wrench(robot, spec, "evaluation.reference", R)
        h = _floats("evaluation.reference.box", spec["box"], robot.n_dof)
        A = robot.structure_matrix(position, R)
        n, m = A.shape
        axes = np.flatnonzero(h > 0)
        signs = np.array(list(itertools.product((-1.0, 1.0), repeat=len(axes))))
        directions = np.zeros((len(signs), n))
        directions[:, axes] = signs * h[axes]
        # s never exceeds what the cables can supply along the component of the largest |d_k|:
        # s·|d_k| ≤ Σ_j |A_kj|·t_max_j + |w0_k|, a finite bound for the LP's box
        reach = np.abs(A) @ robot.t_max + np.abs(w0)
        k = int(axes[np.argmax(h[axes])])
        s_max = reach[k] / h[k] + 1.0
        stacked = np.empty((len(signs), n, m + 1))
        stacked[:, :, :m] = A
        stacked[:, :, m] = -directions
        lo = np.append(robot.t_min, 0.0)
        hi = np.append(robot.t_max, s_max)
        cost = np.append(np.zeros(m), -1.0)
        found = solve_batch(stacked, w0, lo, hi, cost, method="simplex", threads=threads)
        if not np.all(found.ok):
            return math.nan  # w0 itself is not held (s = 0 infeasible for some direction)
        return float(found.tensions[:, m].min())

    def trajectory_tensions(self, robot: Robot) -> tuple[float, float]:
        spec = self.spec["trajectory"]
        samples = spec.get("samples", 21)
        start = _floats("evaluation.trajectory.from", spec["from"], robot.dim)
        end = _floats("evaluation.trajectory.to", spec["to"], robot.dim)
        positions = start + np.linspace(0.0, 1.0, samples)[:, None] * (end - start)
        _, R = self._pose(robot, spec, "evaluation.trajectory")
        w = self._wrench(robot, spec, "evaluation.trajectory", R)
        result = solve_trajectory(robot, positions, R, w)
        solved = float(result.ok.mean())
        total = float(result.tensions.sum(axis=1).mean()) if result.ok.all() else math.nan
        return total, solved


# --- designs ---------------------------------------------------------------------------------------

def _grid_designs(family: Family) -> list[dict]:
    missing = [p.name for p in family.parameters.values() if p.values is None]
    if missing:
        raise StudyError(f"designs: grid needs values for every parameter; {missing[0]!r} has a range only: give it "
                         f"count, step or values")
    names = family.names
    return [dict(zip(names, combo)) for combo in itertools.product(*(family.parameters[n].values for n in names))]


def _sampled_designs(family: Family, how: str, count: int, seed) -> list[dict]:
    from scipy.stats import qmc

    d = len(family.parameters)
    if how == "lhs":
        unit = qmc.LatinHypercube(d=d, seed=seed).random(count)
    else:
        unit = np.random.default_rng(seed).random((count, d))
    return [{name: p.from_unit(float(u[i])) for i, (name, p) in enumerate(family.parameters.items())} for u in unit]


def designs_of(family: Family, designs) -> list[dict]:
    """The design list of ``designs`` ("grid", {sample: random | lhs, count, seed}, or a list of
    mappings), every value checked; StudyError / FamilyError before any work."""
    if isinstance(designs, str):
        if designs not in ("grid", "random", "lhs"):
            raise StudyError(f"designs = {designs!r}: grid, a sample (random, lhs), optimise, or a list of "
                             f"designs{_suggest(designs, ('grid', 'random', 'lhs'))}")
        designs = {designs: True} if designs == "grid" else {"sample": designs}
    if isinstance(designs, Mapping):
        if "grid" in designs:
            _mapping("designs", designs, ("grid",))
            found = _grid_designs(family)
        elif "sample" in designs:
            spec = _mapping("designs", designs, ("sample", "count", "seed"), ("sample", "count"))
            how, count = spec["sample"], spec["count"]
            if how not in ("random", "lhs"):
                raise StudyError(f"designs.sample = {how!r}: random or lhs (Latin hypercube)")
            if isinstance(count, bool) or not isinstance(count, int) or count < 1:
                raise StudyError(f"designs.count = {count!r}: a positive integer")
            found = _sampled_designs(family, how, count, _seed("designs.seed", spec.get("seed")))
        else:
            raise StudyError(f"designs = {dict(designs)!r}: grid, sample (random, lhs), optimise, or a list of designs")
    elif isinstance(designs, (list, tuple)):
        found = list(designs)
        if not found:
            raise StudyError("designs: the list is empty")
    else:
        raise StudyError(f"designs = {designs!r}: grid, a sample, optimise, or a list of designs")
    return [family.design(values, f"designs[{i}]: ") for i, values in enumerate(found)]


# --- the work of one task --------------------------------------------------------------------------

def _worker_name() -> str:
    """The Dask worker's name, "local" outside a worker (the serial engine need not import Dask)."""
    if "distributed" not in sys.modules:
        return "local"
    from distributed import get_worker

    try:
        worker = get_worker()
    except ValueError:
        return "local"
    return worker.name if isinstance(worker.name, str) else str(worker.address)


def evaluate_batch(family: Family, evaluation: Evaluation, batch: list, threads: int) -> list[dict]:
    """The rows of a batch of (design id, values): what one Dask task does."""
    worker = _worker_name()
    rows = []
    for design_id, values in batch:
        start = time.perf_counter()
        row = {"design": design_id, **values, "valid": True, "reason": ""}
        try:
            robot = family.robot(values)
            row.update(evaluation.metrics(robot, threads))
        except (InvalidDesign, ValueError) as exc:  # this design's robot, or its evaluation (a cable of zero length)
            reason = str(exc) if isinstance(exc, InvalidDesign) else f"evaluation: {exc}"
            row.update({"valid": False, "reason": reason, **dict.fromkeys(METRICS, math.nan), "poses": 0,
                        "sweep_seconds": 0.0})
        row["seconds"] = time.perf_counter() - start
        row["worker"] = worker
        rows.append(row)
    return rows


# --- the store -------------------------------------------------------------------------------------

def machine() -> dict:
    from .reproduce import machine_info

    return {"host": socket.gethostname(), **machine_info()}


class _Store:
    """The study's folder: study.json, parts/*.parquet (one per finished batch), results.parquet."""

    def __init__(self, out, fingerprint: dict, resume: bool):
        self.dir = pathlib.Path(out)
        self.parts = self.dir / "parts"
        self.fingerprint = fingerprint
        self.count = 0
        self.done: list[dict] = []
        meta_file = self.dir / "study.json"
        existing = sorted(self.parts.glob("*.parquet")) if self.parts.exists() else []
        if existing and not resume:
            raise StudyError(f"--out {str(out)!r} already holds a study ({len(existing)} finished batch(es)): "
                             f"--resume to go on with it, or another folder")
        if resume and meta_file.exists():
            before = json.loads(meta_file.read_text())
            if before.get("study") != json.loads(json.dumps(fingerprint)):
                raise StudyError(f"--resume: {str(out)!r} holds another study (its family, evaluation or designs "
                                 f"differ from this one's); use the same study file, or another folder")
        if resume and existing:
            pd = require("pandas", "a study")
            for path in existing:
                self.done.extend(pd.read_parquet(path).to_dict("records"))
            self.count = len(existing)

    def write_meta(self, info: dict) -> None:
        """Writes study.json (and makes the folder: nothing is made before the engine is up)."""
        self.parts.mkdir(parents=True, exist_ok=True)
        (self.dir / "study.json").write_text(json.dumps(info, indent=2, default=str) + "\n")

    def add(self, rows: list[dict]) -> None:
        pd = require("pandas", "a study")
        frame = pd.DataFrame(rows)
        path = self.parts / f"part-{self.count:06d}.parquet"
        tmp = path.with_suffix(".tmp")
        frame.to_parquet(tmp, index=False)
        os.replace(tmp, path)  # a part is there whole or not at all
        self.count += 1

    def finish(self, table, info: dict) -> pathlib.Path:
        pa = require("pyarrow", "writing a study's results")
        import pyarrow.parquet as pq

        arrow = pa.Table.from_pandas(table, preserve_index=False)
        meta = dict(arrow.schema.metadata or {})
        meta[b"taut.study"] = json.dumps(info, default=str).encode()
        path = self.dir / "results.parquet"
        pq.write_table(arrow.replace_schema_metadata(meta), path)
        return path


def read_metadata(path) -> dict:
    """The ``taut.study`` metadata of a results.parquet."""
    import pyarrow.parquet as pq

    return json.loads(pq.read_schema(path).metadata[b"taut.study"])


# --- the engine ------------------------------------------------------------------------------------

class _Engine:
    """Batches of designs on Dask (or serially), results as they finish."""

    def __init__(self, client, threads):
        self.own = None
        if client is False:
            self.client, self.threads = None, threads or os.cpu_count() or 1
            self.slots = 1
            return
        require("distributed", "a study on Dask")
        from distributed import Client

        if client is None:
            self.own = Client(processes=False, n_workers=1, threads_per_worker=1, dashboard_address=":0")
            self.client, self.threads = self.own, threads or os.cpu_count() or 1
        elif isinstance(client, str):
            self.client, self.threads = connect(client), threads or 1
            self.own = self.client
        else:
            self.client, self.threads = client, threads or 1
        info = self.client.scheduler_info()["workers"]
        self.slots = max(1, sum(w.get("nthreads", 1) for w in info.values()))

    def close(self):
        if self.own is not None:
            cluster = getattr(self.own, "cluster", None)
            self.own.close()
            if cluster is not None:
                cluster.close()

    def run(self, family, evaluation, batches, retries: int):
        """Yields each batch's rows as it finishes."""
        if self.client is None:
            for batch in batches:
                yield evaluate_batch(family, evaluation, batch, self.threads)
            return
        from distributed import as_completed

        # family and evaluation go with every task (a few kB): nothing is lost with a worker that dies
        futures = [self.client.submit(evaluate_batch, family, evaluation, batch, self.threads,
                                      retries=retries, pure=False) for batch in batches]
        for future in as_completed(futures):
            rows = future.result()
            future.release()
            yield rows


def connect(address: str):
    """A distributed.Client on the scheduler at ``address``; StudyError naming it when none answers."""
    from distributed import Client

    try:
        return Client(address, timeout="5s")
    except (OSError, TimeoutError) as exc:
        raise StudyError(f"--scheduler {address!r}: no Dask scheduler answers there ({type(exc).__name__}: "
                         f"{str(exc).splitlines()[0] if str(exc) else 'timed out'})") from None


def _key(values: Mapping, names) -> tuple:
    return tuple(float(values[n]) for n in names)


def _check_resumed(done: dict, listed: Mapping, names) -> None:
    """The rows kept from DIR/parts must be this study's designs (listed: id → values), id for id (a
    sample without a seed draws other designs each run)."""
    for i, row in done.items():
        if i not in listed or _key(row, names) != _key(listed[i], names):
            raise StudyError(f"--resume: design {i} in the folder's parts ({dict(zip(names, _key(row, names)))}) is "
                             f"not this study's design {i}{f' ({listed[i]})' if i in listed else ''}; a sample "
                             f"needs a seed to be resumed")


def _batches(pending: list, size: int) -> list:
    return [pending[i:i + size] for i in range(0, len(pending), size)]


def auto_batch_size(family: Family, evaluation: Evaluation, designs: int, slots: int, threads: int) -> int:
    """Designs per task: about TASK_SECONDS of sweeps, and at least two tasks per worker thread."""
    solves = evaluation.solves(family.robot(family.nominal()))
    per_design = SECONDS_PER_DESIGN + solves * SECONDS_PER_SOLVE / max(threads, 1)
    by_time = max(1, math.ceil(TASK_SECONDS / max(per_design, 1e-9)))
    spread = max(1, math.ceil(designs / (2 * slots)))
    return min(by_time, spread)


class _Progress:
    """Designs done, rate and time left on stderr: one line rewritten in place on a terminal, a
    line at every tenth of the study otherwise."""

    def __init__(self, enabled, total: int):
        self.enabled, self.tty = bool(enabled), sys.stderr.isatty()
        self.total, self.done, self.start, self.tenth, self.last = total, 0, time.perf_counter(), 0, 0.0

    def add(self, count: int, total: int | None = None):
        self.done += count
        self.total = total or self.total
        if not self.enabled:
            return
        now = time.perf_counter()
        elapsed = now - self.start
        rate = self.done / elapsed if elapsed > 0 else 0.0
        left = (self.total - self.done) / rate if rate > 0 else math.inf
        eta = "?" if not math.isfinite(left) else str(datetime.timedelta(seconds=round(left)))
        line = f"study: {self.done:,}/{self.total:,} designs, {rate:.3g} designs/s, {eta} left"
        if self.tty:
            if now - self.last >= 0.1 or self.done >= self.total:
                self.last = now
                sys.stderr.write("\r" + line[: shutil.get_terminal_size((100, 20)).columns - 1])
                sys.stderr.flush()
            return
        tenth = 10 * self.done // max(self.total, 1)
        if tenth > self.tenth:
            self.tenth = tenth
            print(f"  [{elapsed:6.1f} s] {line}", file=sys.stderr, flush=True)

    def close(self):
        if self.enabled and self.tty:
            sys.stderr.write("\n")
            sys.stderr.flush()


def _as_family(family, relative_to=None) -> Family:
    if isinstance(family, Family):
        return family
    if isinstance(family, (str, pathlib.Path)):
        return Family.load(family)
    return Family.from_dict(family, relative_to)


def study(family, designs, evaluation, client=None, *, out=None, resume: bool = False, batch_size: int | None = None,
          threads: int | None = None, progress=None, retries: int = 3, on_batch: Callable | None = None):
    """Evaluates every design of a family; returns the table (a pandas DataFrame, one row per design,
    ordered by ``design``). See the module docstring for the designs, the metrics and the engine.

    family: a ``Family``, its mapping or a family YAML file. designs: "grid", {sample, count, seed},
    {optimise: {...}}, or a list of mappings. evaluation: an ``Evaluation`` or its mapping. client:
    None (in-process Dask), False (serial, no Dask), a ``distributed.Client`` or a scheduler
    address. out: a folder for the Parquet results (None: nothing written); resume: go on with the
    study in ``out``. batch_size: designs per task (default: sized automatically). threads: the
    sweep's threads per task. progress: True for a progress line on stderr (None: on a terminal).
    retries: runs of a failed task. on_batch(rows): called after each finished batch (for tests and
    dashboards).
    Every check (family, designs, evaluation, scheduler, folder) comes before any work.
    """
    pd = require("pandas", "a study")
    family = _as_family(family)
    evaluation = evaluation if isinstance(evaluation, Evaluation) else Evaluation.from_dict(evaluation)
    family.check()
    evaluation.check(family.robot(family.nominal()))
    optimise = isinstance(designs, Mapping) and "optimise" in designs
    plan = _optimiser_plan(family, _mapping("designs", designs, ("optimise",))["optimise"], evaluation) if optimise else None
    listed = None if optimise else designs_of(family, designs)
    for name, value in (("batch_size", batch_size), ("threads", threads)):
        if value is not None and (isinstance(value, bool) or not isinstance(value, int) or value < 1):
            raise StudyError(f"{name} = {value!r}: a positive integer (or None for the default)")
    fingerprint = {"family": family.describe(), "evaluation": evaluation.spec,
                   "designs": designs if optimise or isinstance(designs, (str, Mapping)) else listed}
    store = _Store(out, fingerprint, resume) if out is not None else None
    if optimise and store is not None and store.done and plan["seed"] is None:
        raise StudyError("--resume: an optimisation without a seed proposes other designs each run; give "
                         "designs.optimise.seed to resume it")
    info = {"study": fingerprint, "taut": __version__, "machine": machine(),
            "started": datetime.datetime.now(datetime.timezone.utc).isoformat(timespec="seconds")}
    if progress is None:
        progress = sys.stderr.isatty()
    engine = _Engine(client, threads)  # connects first: an unreachable scheduler fails before any work
    try:
        info["engine"] = "serial" if engine.client is None else f"dask {engine.slots} worker thread(s)"
        if store is not None:
            store.write_meta(info)
        # rows by design id: two designs with the same values are two rows (keyed by values, the
        # second overwrote the first and the table repeated its id)
        cache = {int(r["design"]): r for r in (store.done if store else [])}
        if listed is not None:
            _check_resumed(cache, dict(enumerate(listed)), family.names)
        bar = _Progress(progress, len(listed) if listed is not None else plan["budget"])
        if cache:
            bar.add(len(cache))

        def evaluate(pending: list[tuple[int, dict]], total=None, generation=None) -> None:
            todo = [(i, v) for i, v in pending if i not in cache]
            if not todo:
                return
            size = batch_size or auto_batch_size(family, evaluation, len(todo), engine.slots, engine.threads)
            info["batch_size"] = size
            for rows in engine.run(family, evaluation, _batches(todo, size), retries):
                for row in rows:
                    if generation is not None:  # in the row before it is stored: a resumed run reads it back
                        row["generation"] = generation
                    cache[int(row["design"])] = row
                if store is not None:
                    store.add(rows)
                if on_batch is not None:
                    on_batch(rows)
                bar.add(len(rows), total)

        if optimise:
            best = _optimise(family, plan, evaluate, cache)
            info["optimum"] = best
        else:
            evaluate(list(enumerate(listed)))
        bar.close()
    finally:
        engine.close()
    rows = list(cache.values())
    table = pd.DataFrame(rows)
    columns = ["design", *family.names, *(["generation"] if optimise else []), "valid", "reason", *METRICS, "poses",
               *RUN_COLUMNS]
    table = table.reindex(columns=columns).sort_values("design", kind="stable").reset_index(drop=True)
    table["valid"] = table["valid"].astype(bool)
    table["poses"] = table["poses"].fillna(0).astype("int64")
    info["finished"] = datetime.datetime.now(datetime.timezone.utc).isoformat(timespec="seconds")
    table.attrs["taut.study"] = info
    if store is not None:
        store.write_meta(info)
        store.finish(table, info)
    return table


# --- the optimiser ---------------------------------------------------------------------------------

def _seed(where: str, value, top: int | None = None):
    """A seed: None or a whole number ≥ 0 (at most ``top``), else StudyError naming where."""
    if value is not None and (isinstance(value, bool) or not isinstance(value, int) or value < 0
                              or (top is not None and value > top)):
        raise StudyError(f"{where} = {value!r}: a whole number ≥ 0{f' (at most {top})' if top else ''}, or left out")
    return value


def _optimiser_plan(family: Family, spec, evaluation: Evaluation | None = None) -> dict:
    """The optimiser's settings, checked (with ``evaluation``: also that it computes every metric named)."""
    keys = ("maximise", "minimise", "subject_to", "generations", "population", "seed", "tol")
    spec = _mapping("designs.optimise", spec, keys)
    goals = [k for k in ("maximise", "minimise") if k in spec]
    if len(goals) != 1:
        raise StudyError("designs.optimise: give maximise: METRIC or minimise: METRIC (one of them)")
    metric = spec[goals[0]]
    if metric not in METRICS:
        raise StudyError(f"designs.optimise.{goals[0]} = {metric!r}: not a metric{_suggest(str(metric), METRICS)}; "
                         f"the metrics are {', '.join(METRICS)}")
    constraints = []
    for name, bound in _mapping("designs.optimise.subject_to", spec.get("subject_to") or {}, METRICS).items():
        bound = _mapping(f"designs.optimise.subject_to.{name}", bound, ("min", "max"))
        for side in ("min", "max"):
            if side in bound:
                constraints.append((name, side, float(_floats(f"designs.optimise.subject_to.{name}.{side}",
                                                              [bound[side]], 1)[0])))
    generations = spec.get("generations", 10)
    population = spec.get("population", 8)
    for label, value in (("generations", generations), ("population", population)):
        if isinstance(value, bool) or not isinstance(value, int) or value < 1:
            raise StudyError(f"designs.optimise.{label} = {value!r}: a positive integer")
    tol = spec.get("tol", 0.0)
    if isinstance(tol, bool) or not isinstance(tol, (int, float)) or not 0 <= tol < math.inf:
        raise StudyError(f"designs.optimise.tol = {tol!r}: a finite number ≥ 0 (0: run every generation)")
    if evaluation is not None:
        for where, name in ((f"designs.optimise.{goals[0]}", metric),
                            *((f"designs.optimise.subject_to.{n}", n) for n in dict.fromkeys(c[0] for c in constraints))):
            need = evaluation.needs(name)
            if need:
                raise StudyError(f"{where}: this evaluation does not compute {name} (it would be NaN for every "
                                 f"design); give evaluation.{need}")
    size = max(5, population * len(family.parameters))  # scipy's population: at least 5
    return {"metric": metric, "sign": -1.0 if goals[0] == "maximise" else 1.0, "constraints": constraints,
            "generations": generations, "population": population,
            "seed": _seed("designs.optimise.seed", spec.get("seed"), 2**32 - 1),  # numpy's RandomState's limit
            "tol": float(tol), "budget": size * (generations + 1)}


#: the score of a design that breaks a constraint (plus how far), is invalid or has no objective
PENALTY = 1e12


def _score(row: Mapping, plan: dict) -> float:
    if not row["valid"]:
        return 2 * PENALTY
    value = row[plan["metric"]]
    broken = 0.0
    for name, side, bound in plan["constraints"]:
        v = row[name]
        if not math.isfinite(v):
            broken += 1.0
        elif side == "min" and v < bound:
            broken += (bound - v) / (abs(bound) + 1.0)
        elif side == "max" and v > bound:
            broken += (v - bound) / (abs(bound) + 1.0)
    if broken > 0 or not math.isfinite(value):
        return PENALTY * (1.0 + broken)
    return plan["sign"] * value


def kept_constraints(table, family: Family, optimise: Mapping):
    """(rows,) bool: the valid designs of the table that keep every constraint of ``optimise``."""
    plan = _optimiser_plan(family, optimise)
    return np.array([_score(row, plan) < PENALTY for _, row in table.iterrows()], dtype=bool)


def _optimise(family: Family, plan: dict, evaluate, cache: dict) -> dict:
    """scipy's differential_evolution over the family's ranges; every proposal a design row."""
    from scipy.optimize import differential_evolution

    params = list(family.parameters.values())
    bounds = [(0.0, len(p.values) - 1.0) if p.discrete else (p.lower, p.upper) for p in params]
    integrality = [p.discrete for p in params]
    generation = itertools.count()
    # a design's values → its id, in the order proposed: with the seed, a resumed run proposes the
    # same designs in the same order, so they get the same ids and those in DIR/parts are not run again;
    # a proposal made before in this run is not run again either
    ids: dict[tuple, int] = {}

    def values_of(x) -> dict:
        return {p.name: (sorted(p.values)[int(round(v))] if p.discrete else float(np.clip(v, p.lower, p.upper)))
                for p, v in zip(params, x)}

    def population_map(_function, population):
        designs = [values_of(x) for x in population]
        keys = [_key(values, family.names) for values in designs]
        pending = []
        for key, values in zip(keys, designs):
            if key not in ids:
                ids[key] = len(ids)
                pending.append((ids[key], values))
        _check_resumed({i: cache[i] for i, _ in pending if i in cache}, dict(pending), family.names)
        evaluate(pending, plan["budget"], next(generation))
        return [_score(cache[ids[key]], plan) for key in keys]

    result = differential_evolution(
        lambda x: math.nan, bounds, maxiter=plan["generations"], popsize=plan["population"], seed=plan["seed"],
        tol=plan["tol"], polish=False, updating="deferred", workers=population_map, integrality=integrality,
        init="latinhypercube")
    best = values_of(result.x)
    row = cache[ids[_key(best, family.names)]]
    return {"design": int(row["design"]), "values": best, plan["metric"]: row[plan["metric"]],
            "feasible": bool(_score(row, plan) < PENALTY), "generations": int(result.nit)}


# --- reading a study file --------------------------------------------------------------------------

_STUDY_KEYS = ("name", "family", "designs", "evaluation", "batch_size", "threads", "summary")


def load_study(path) -> dict:
    """A study file: {family, designs, evaluation} (and name, batch_size, threads, summary: {metric,
    pareto: [METRIC, METRIC]}), the family's base robot file relative to the study file."""
    import yaml

    path = pathlib.Path(path)
    try:
        spec = yaml.safe_load(read_utf8(path, StudyError))
    except yaml.YAMLError as exc:
        raise StudyError(f"{path.name}: {yaml_problem(exc)}") from None
    try:
        spec = dict(_mapping("", spec, _STUDY_KEYS, ("family", "designs", "evaluation")))
        spec["family"] = Family.from_dict(spec["family"], relative_to=path.parent)
        spec["evaluation"] = Evaluation.from_dict(spec["evaluation"])
        if spec.get("summary") is not None:
            _check_summary(_mapping("summary", spec["summary"], ("metric", "pareto")))
    except (FamilyError, StudyError) as exc:
        raise StudyError(f"{path.name}: {exc}") from None
    spec.setdefault("name", path.stem)
    return spec


def _check_summary(summary: Mapping) -> None:
    pareto = summary.get("pareto")
    if pareto is not None and (not isinstance(pareto, list) or len(pareto) != 2):
        raise StudyError(f"summary.pareto = {pareto!r}: two metrics, e.g. [feasible_volume, -tension_sum_mean]")
    named = ([("summary.metric", summary["metric"])] if "metric" in summary else []) + [
        (f"summary.pareto[{i}]", name) for i, name in enumerate(pareto or [])]
    for where, name in named:
        try:
            _direction(str(name))
        except StudyError as exc:
            raise StudyError(f"{where}: {exc}") from None


# --- reading the table -------------------------------------------------------------------------------

def _direction(name: str) -> tuple[str, float]:
    """'metric' (larger is better) or '-metric' (smaller is better): the column and its sign."""
    column, sign = (name[1:], -1.0) if name.startswith("-") else (name, 1.0)
    if column not in METRICS:
        raise StudyError(f"{name!r} is not a metric{_suggest(column, METRICS)} (a leading - for smaller is better); "
                         f"the metrics are {', '.join(METRICS)}")
    return column, sign


def pareto_front(table, first: str, second: str):
    """The rows of valid designs that no other valid design beats on both metrics, sorted by the
    first. A metric is larger-is-better; written '-metric', smaller-is-better."""
    (a_name, a_sign), (b_name, b_sign) = _direction(first), _direction(second)
    rows = table[table["valid"] & np.isfinite(table[a_name]) & np.isfinite(table[b_name])]
    a, b = a_sign * rows[a_name].to_numpy(), b_sign * rows[b_name].to_numpy()
    keep = np.array([not np.any((a >= a[i]) & (b >= b[i]) & ((a > a[i]) | (b > b[i]))) for i in range(len(rows))],
                    dtype=bool)
    return rows[keep].sort_values(a_name)


def plot_study(table, out_dir, metric: str, pareto: tuple[str, str] | None = None, kept=None) -> list[pathlib.Path]:
    """Figures: ``metric`` against each parameter (study-parameters.png, invalid designs marked, and
    with ``kept``, a (rows,) bool mask, the designs that break a constraint) and the Pareto front
    of two metrics (study-pareto.png)."""
    from .figures import _pyplot

    plt = _pyplot("plot_study")
    out_dir = pathlib.Path(out_dir)
    params = [c for c in table.columns if c not in ("design", "generation", "valid", "reason", "poses", *METRICS,
                                                   *RUN_COLUMNS)]
    valid = table["valid"].to_numpy()
    written = []
    fig, axes = plt.subplots(1, len(params), figsize=(4.2 * len(params), 3.8), squeeze=False, layout="constrained")
    kept = valid if kept is None else valid & np.asarray(kept, dtype=bool)
    for ax, name in zip(axes[0], params):
        ax.scatter(table[name][kept], table[metric][kept], s=14, c="#08519c", label="designs")
        if (valid & ~kept).any():
            ax.scatter(table[name][valid & ~kept], table[metric][valid & ~kept], s=14, c="#bdbdbd",
                       label="breaks a constraint")
            ax.legend(fontsize=8)
        if (~valid).any():
            low = np.nanmin(table[metric][valid]) if valid.any() and np.isfinite(table[metric][valid]).any() else 0.0
            ax.scatter(table[name][~valid], np.full((~valid).sum(), low), s=22, marker="x", c="#cb181d",
                       label="invalid robot")
            ax.legend(fontsize=8)
        ax.set_xlabel(name)
        ax.set_ylabel(metric)
        ax.grid(alpha=0.3)
    fig.suptitle(f"{metric} against each parameter ({len(table)} designs)", fontsize=11)
    path = out_dir / "study-parameters.png"
    fig.savefig(path, dpi=110)
    plt.close(fig)
    written.append(path)
    if pareto is not None:
        front = pareto_front(table, *pareto)
        (first, a_sign), (second, b_sign) = _direction(pareto[0]), _direction(pareto[1])
        fig, ax = plt.subplots(figsize=(6, 4.5), layout="constrained")
        ax.scatter(table[first][valid], table[second][valid], s=14, c="#9ecae1", label="designs")
        ax.plot(front[first], front[second], "o-", c="#08519c", ms=5, label=f"Pareto front ({len(front)})")
        ax.set_xlabel(first)
        ax.set_ylabel(second)
        better = {1.0: "larger", -1.0: "smaller"}
        ax.set_title(f"{first} ({better[a_sign]} is better) against {second} ({better[b_sign]})", fontsize=10)
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
        path = out_dir / "study-pareto.png"
        fig.savefig(path, dpi=110)
        plt.close(fig)
        written.append(path)
    return written
