"""``taut reproduce``: the experiments of Ouyang & Shang (2016), section 5, Tables 1 and 2.

On the paper's robot (the shipped model ``ouyang-shang-2016``) this runs

- Table 1: three fixed wrenches (the paper lists the second one twice; the three rows are kept as
  printed), 9261 positions each (x, y, z = 0.40 … 0.60 m, step 0.01);
- Table 2: three fixed positions, 15625 wrenches each (forces 4.5 … 6.5 N step 0.5, moments
  0.4 … 0.8 N·m step 0.1);

for taut's Ouyang–Shang method, taut's own simplex and min-norm (when this build has them), and for
the peers a user would pick instead: GLPK, qpOASES and DAQP (LP and QP, cold and warm) from C++ (the
benchmark executable ``taut_bench``, built with the package), HiGHS through highspy and scipy's
``linprog`` from Python. The tables' "external wrench" is used as w of A·T = w. Every method's
optimum is checked against the Ouyang–Shang one (min-norm's against taut's min-norm), problem by
problem. Beside the paper's grids: ``taut_bench``'s random family (random robots in random order),
instructions per solve under callgrind (when valgrind is installed), warm-started trajectory steps
(``taut_bench --trajectory``), the ``solve_batch`` throughput and the 101³ workspace, each with its
targets as PASS/MISS lines. Results go to a folder: ``results.json`` (everything, with the machine,
the versions and the date), CSV files, ``summary.md`` and a plot of the per-solve times.
"""

from __future__ import annotations

import datetime as _dt
import json
import math
import os
import platform
import shutil
import subprocess
import sys
import tempfile
import threading
import time
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from . import __version__, _core
from ._extras import MissingExtra, install_line
from .figures import paper_figures
from .solver import methods, solve, solve_batch

PAPER_MACHINE = "MATLAB on an Intel Core i3-2120 3.3 GHz, 4 GB RAM"
# The paper's figures, seconds for the whole grid of each row: (proposed method, simplex method).
PAPER_TABLE1 = [
    ([5.0, 5.5, 5.0, 0.5, 0.4, 0.5], 6.03, 35.55),
    ([5.5, 5.0, 5.5, 0.4, 0.5, 0.4], 5.88, 34.23),
    ([5.5, 5.0, 5.5, 0.4, 0.5, 0.4], 5.85, 34.33),  # listed twice in the paper
]
PAPER_TABLE2 = [
    ([0.5, 0.5, 0.5], 4.57, 54.63),
    ([0.5, 0.55, 0.5], 2.82, 50.73),
    ([0.45, 0.5, 0.45], 4.43, 50.30),
]
EULER_DEG = (2.0, 3.0, 1.0)
WRENCH_NOTE = 'the tables\' "external wrench" is used as w of A·T = w (the wrench the cables supply), as given'

TARGETS = {
    "pose_median_ns": 1000.0,  # Ouyang–Shang pose → tensions, C++, single thread
    "vs_highs": 100.0,
    "vs_glpk": 5.0,
    "batch_per_s": 1_000_000.0,  # solve_batch, Table 1 grid, 2 threads
    # "Speed close to the limit" (A given, C++, one solve at a time, ratios in one run)
    "solve_median_ns": 250.0,  # ouyang-shang, on the paper grid and on the random family
    "vs_daqp_lp_random": 4.0,  # DAQP's LP (cold) median over ouyang-shang's, random family
    "p99_over_median": 2.0,  # every taut method
    "batch_per_s_fast": 6_000_000.0,  # solve_batch, Table 1 grid, 2 threads
    "workspace_s": 0.15,  # the 101³ workspace, feasibility only, 2 threads
    # "Controller grade": warm-started trajectory steps through taut::Solver (C++)
    "step_median_ns": 250.0,
    "step_vs_glpk": 5.0,
    "step_vs_daqp": 2.0,
}
# The 101³ workspace grid of benchmarks/workspace_bench.py (where the platform fits in the frame).
WORKSPACE_LOWER, WORKSPACE_UPPER, WORKSPACE_COUNT = (0.15, 0.10, 0.05), (0.85, 0.90, 0.95), 101


# ------------------------------------------------------------------------------------------------
# Settings of the three run lengths

@dataclass(frozen=True)
class Plan:
    name: str
    cpp_repeat: int  # passes over each grid for taut's methods in taut_bench
    cpp_peer_repeat: int
    cpp_every: int  # every k-th problem in taut_bench
    python_every: int  # taut.solve timed one call at a time on every k-th problem
    highs_per_row: int | None  # None: every problem
    scipy_per_row: int | None
    batch_repeat: int
    random: int  # problems of taut_bench's random family
    trajectory_steps: int  # steps per trajectory of taut_bench --trajectory
    callgrind_solves: int | None  # solves counted per method and family (None: not counted)
    workspace_repeat: int  # runs of the 101³ workspace (0: not run)


PLANS = {
    "quick": Plan("quick", 1, 1, 25, 25, 40, 10, 2, 2000, 2000, None, 0),
    "default": Plan("default", 3, 3, 1, 1, None, 300, 5, 20000, 20000, 2000, 2),
    "full": Plan("full", 20, 20, 1, 1, None, None, 20, 20000, 100000, 20000, 5),
}


# ------------------------------------------------------------------------------------------------
# The robot and the grids

@dataclass
class PaperRobot:
    """What the experiments need of the robot, taken from the shipped model file."""

    name: str
    source: str
    anchors: np.ndarray  # (m, 3) frame anchors b_i
    attachments: np.ndarray  # (m, 3) platform attachments r_i^p
    t_min: np.ndarray
    t_max: np.ndarray
    model: object = None

    @property
    def n_cables(self) -> int:
        return len(self.anchors)


def paper_robot() -> PaperRobot:
    """The paper's robot: the shipped model ``ouyang-shang-2016`` (brief and paper §5)."""
    from .robot import Robot, model_path

    path = model_path("ouyang-shang-2016")
    robot = Robot.load(path)
    m = robot.n_cables
    return PaperRobot(
        name="ouyang-shang-2016",
        source=f"models/{Path(path).name}",
        anchors=np.array(robot.anchors, dtype=float).reshape(m, 3),
        attachments=np.array(robot.attachments, dtype=float).reshape(m, 3),
        t_min=np.broadcast_to(np.asarray(robot.t_min, dtype=float), (m,)).copy(),
        t_max=np.broadcast_to(np.asarray(robot.t_max, dtype=float), (m,)).copy(),
        model=robot,
    )


def rotation() -> np.ndarray:
    R = np.empty((3, 3))
    _core.rotation_zyx(*np.radians(EULER_DEG), R)
    return R


def structure_matrices(robot: PaperRobot, positions: np.ndarray, R: np.ndarray) -> np.ndarray:
    """A for every position, (k, 6, m), in one C++ call."""
    return np.ascontiguousarray(robot.model.structure_matrices(np.ascontiguousarray(positions, dtype=float), R))


def _steps(lo: float, step: float, count: int) -> np.ndarray:
    return lo + step * np.arange(count)  # from integers, so that the grid is exact


@dataclass
class Row:
    table: int
    row: int
    label: str  # the fixed wrench or position, as printed in the paper
    paper_proposed_s: float
    paper_simplex_s: float
    positions: np.ndarray  # (k, 3)
    wrenches: np.ndarray  # (k, 6)
    A: np.ndarray = None  # (k, 6, m)
    results: dict = field(default_factory=dict)  # method key → measurements

    @property
    def size(self) -> int:
        return len(self.positions)


def paper_rows(robot: PaperRobot, R: np.ndarray) -> list[Row]:
    rows = []
    xs = _steps(0.40, 0.01, 21)
    grid = np.array(np.meshgrid(xs, xs, xs, indexing="ij")).reshape(3, -1).T  # x outer, z inner
    for r, (w, tp, ts) in enumerate(PAPER_TABLE1):
        rows.append(Row(1, r + 1, "[" + ", ".join(f"{v:.1f}" for v in w) + "]", tp, ts, grid.copy(),
                        np.tile(np.array(w), (len(grid), 1))))
    f, mo = _steps(4.5, 0.5, 5), _steps(0.4, 0.1, 5)
    wgrid = np.array(np.meshgrid(f, f, f, mo, mo, mo, indexing="ij")).reshape(6, -1).T
    for r, (p, tp, ts) in enumerate(PAPER_TABLE2):
        rows.append(Row(2, r + 1, "[" + ", ".join(f"{v:g}" for v in p) + "]", tp, ts,
                        np.tile(np.array(p), (len(wgrid), 1)), wgrid.copy()))
    for row in rows:
        if row.table == 1:
            row.A = structure_matrices(robot, row.positions, R)
        else:
            row.A = np.ascontiguousarray(np.broadcast_to(structure_matrices(robot, row.positions[:1], R),
                                                         (row.size, 6, robot.n_cables)))
    return rows


def _sample(k: int, count: int | None, every: int = 1) -> np.ndarray:
    """Evenly spread indices into a grid of k problems."""
    if count is None:
        return np.arange(0, k, every)
    return np.unique(np.linspace(0, k - 1, min(count, k)).round().astype(int))


# ------------------------------------------------------------------------------------------------
# Progress

class Progress:
    """One line on stderr, rewritten in place on a terminal; a line per stage otherwise."""

    def __init__(self, enabled: bool = True, lines: bool = False):
        self.enabled = enabled
        self.tty = enabled and sys.stderr.isatty()
        self.lines = enabled and lines  # not on a terminal: a line at every tenth of the work
        self._tenth = 0
        self.start = time.perf_counter()
        self._last = 0.0
        self._stage = ""

    def stage(self, text: str):
        self._stage = text
        if not self.enabled:
            return
        if self.tty:
            self._write(f"{text} …")
        else:
            print(f"  [{time.perf_counter() - self.start:5.1f} s] {text}", file=sys.stderr, flush=True)

    def update(self, done: int, total: int, detail: str = ""):
        if not self.tty:
            tenth = 10 * done // max(total, 1)
            if self.lines and tenth > self._tenth:
                self._tenth = tenth
                print(f"  [{time.perf_counter() - self.start:5.1f} s] {self._stage}: {10 * tenth} %", file=sys.stderr,
                      flush=True)
            return
        now = time.perf_counter()
        if now - self._last < 0.1 and done < total:
            return
        self._last = now
        pct = 100.0 * done / max(total, 1)
        self._write(f"{self._stage}: {pct:5.1f}%  {detail}")

    def _write(self, text: str):
        width = shutil.get_terminal_size((100, 20)).columns - 1
        line = f"  [{time.perf_counter() - self.start:5.1f} s] {text}"
        sys.stderr.write("\r" + line[:width].ljust(width))
        sys.stderr.flush()

    def done(self):
        if self.tty:
            width = shutil.get_terminal_size((100, 20)).columns - 1
            sys.stderr.write("\r" + " " * width + "\r")
            sys.stderr.flush()


# ------------------------------------------------------------------------------------------------
# Statistics

def stats(ns) -> dict:
    a = np.asarray(ns, dtype=float)
    if a.size == 0:
        return {"samples": 0}
    return {
        "samples": int(a.size),
        "median_ns": float(np.median(a)),
        "p99_ns": float(np.percentile(a, 99)),
        "worst_ns": float(a.max()),
        "best_ns": float(a.min()),
        "mean_ns": float(a.mean()),
    }


def _max_diff(objective: np.ndarray, reference: np.ndarray) -> float:
    ok = ~np.isnan(objective)
    return float(np.max(np.abs(objective[ok] - reference[ok]))) if ok.any() else float("nan")


# ------------------------------------------------------------------------------------------------
# The measurements

def _taut_python(rows: list[Row], robot: PaperRobot, names: list[str], plan: Plan, progress: Progress):
    """Reference optima (solve_batch) and one-call-at-a-time timings of taut.solve."""
    cost = np.ones(robot.n_cables)
    for name in names:
        for row in rows:
            progress.stage(f"taut {name}, Table {row.table} row {row.row}: solve_batch and taut.solve")
            batch = solve_batch(row.A, row.wrenches, robot.t_min, robot.t_max, method=name)
            idx = _sample(row.size, None, plan.python_every)
            ns = np.empty(len(idx))
            objective = np.full(row.size, np.nan)
            for j, i in enumerate(idx):
                start = time.perf_counter_ns()
                r = solve(row.A[i], row.wrenches[i], robot.t_min, robot.t_max, cost, method=name)
                ns[j] = time.perf_counter_ns() - start
                objective[i] = r.objective if r.ok else np.nan
                if j % 512 == 0:
                    progress.update(j, len(idx))
            row.results[f"taut-python:{name}"] = {
                "objective_all": np.where(batch.ok, batch.objective, np.nan),
                "objective": objective,
                "failures": int((~batch.ok).sum()),
                "statuses": sorted({_core.Status(int(s)).name for s in np.unique(batch.status)}),
                "timed": len(idx),
                "ns": ns,
            }


def _python_peers(rows: list[Row], robot: PaperRobot, plan: Plan, progress: Progress, peers_info: dict):
    from .bench_peers import PEERS, Skipped

    cost = np.ones(robot.n_cables)
    for cls in PEERS:
        count = plan.highs_per_row if cls.name == "highspy" else plan.scipy_per_row
        try:
            cls(robot.t_min, robot.t_max, cost)
        except Skipped as exc:
            peers_info[cls.name] = {"label": cls.label, "language": "Python", "available": False, "reason": str(exc)}
            continue
        peer = None
        for row in rows:
            peer = cls(robot.t_min, robot.t_max, cost)  # a fresh solver object per grid, as the C++ peers
            idx = _sample(row.size, count)
            progress.stage(f"{cls.label}, Table {row.table} row {row.row}: {len(idx)} problems")
            ns = np.empty(len(idx))
            inner = np.empty(len(idx))
            objective = np.full(row.size, np.nan)
            for j, i in enumerate(idx):
                start = time.perf_counter_ns()
                obj, run_ns = peer.solve(row.A[i], row.wrenches[i])
                ns[j] = time.perf_counter_ns() - start
                inner[j] = np.nan if run_ns is None else run_ns
                objective[i] = obj
                if j % 64 == 0:
                    progress.update(j, len(idx))
            row.results[f"peer-python:{cls.name}"] = {"objective": objective, "ns": ns, "timed": len(idx),
                                                      "inner_ns": inner if cls.name == "highspy" else None,
                                                      "failures": int(np.isnan(objective[idx]).sum())}
        peers_info[cls.name] = {"label": cls.label, "language": "Python", "available": True,
                                "version": str(peer.version), "settings": cls.settings}


def _batch_throughput(rows: list[Row], robot: PaperRobot, plan: Plan, progress: Progress) -> dict:
    """taut.solve_batch over the Table 1 grid (3 × 9261 problems in grid order, solve alone), 1 and
    all threads, warm (warm_start=True, the option for batches in pose order) and cold (the
    default), taking turns."""
    table1 = [r for r in rows if r.table == 1]
    k = sum(r.size for r in table1)
    out = {"problems": k, "method": "ouyang-shang", "repeat": plan.batch_repeat, "runs": []}
    cpus = os.cpu_count() or 1
    for threads in sorted({1, 2, cpus}):
        progress.stage(f"solve_batch throughput, Table 1 grid ({k} problems), {threads} thread(s)")
        seconds = {True: [], False: []}
        for _ in range(plan.batch_repeat):
            for warm in (True, False):
                start = time.perf_counter()
                for r in table1:
                    solve_batch(r.A, r.wrenches[0], robot.t_min, robot.t_max, method="ouyang-shang", threads=threads,
                                warm_start=warm)
                seconds[warm].append(time.perf_counter() - start)
        med, cold = float(np.median(seconds[True])), float(np.median(seconds[False]))
        out["runs"].append({"threads": threads, "median_s": med, "best_s": float(min(seconds[True])),
                            "solves_per_s": k / med, "best_solves_per_s": k / min(seconds[True]),
                            "cold_median_s": cold, "cold_solves_per_s": k / cold})
    # With the structure matrices computed in the same timed region (pose → tensions, in batch).
    R = rotation()
    seconds = []
    for _ in range(plan.batch_repeat):
        start = time.perf_counter()
        for r in table1:
            A = structure_matrices(robot, r.positions, R)
            solve_batch(A, r.wrenches[0], robot.t_min, robot.t_max, method="ouyang-shang", threads=cpus, warm_start=True)
        seconds.append(time.perf_counter() - start)
    out["pose_to_tensions"] = {"threads": cpus, "median_s": float(np.median(seconds)),
                               "solves_per_s": k / float(np.median(seconds)),
                               "note": "structure_matrices (one C++ call, one thread) + solve_batch"}
    return out


def find_bench() -> Path | None:
    """The taut_bench executable installed inside the package, if it was built."""
    from importlib import resources

    try:
        path = Path(str(resources.files("taut") / "bin" / "taut_bench"))
    except Exception:
        return None
    return path if path.is_file() and os.access(path, os.X_OK) else None


def write_bench_robot(robot: PaperRobot, path: Path):
    flat = lambda a: " ".join(repr(float(v)) for v in np.asarray(a).ravel())  # noqa: E731
    path.write_text(
        f"# the paper's robot for taut_bench ({robot.source})\n"
        f"name {robot.name} ({robot.source})\n"
        f"anchors {flat(robot.anchors)}\nattachments {flat(robot.attachments)}\n"
        f"t_min {flat(robot.t_min)}\nt_max {flat(robot.t_max)}\n"
        f"orientation_zyx_deg {' '.join(repr(v) for v in EULER_DEG)}\n"
    )


def _run_bench(bench: Path, robot_file: Path, json_file: Path, plan: Plan, progress: Progress) -> dict:
    cmd = [str(bench), "--robot", str(robot_file), "--json", str(json_file), "--repeat", str(plan.cpp_repeat),
           "--peer-repeat", str(plan.cpp_peer_repeat), "--every", str(plan.cpp_every), "--random", str(plan.random),
           "--progress-lines", "--quiet"]
    return _bench_json(cmd, json_file, progress, "C++ benchmark taut_bench (taut and the C++ peers, one solve at a time)")


def _run_trajectories(bench: Path, robot_file: Path, json_file: Path, plan: Plan, progress: Progress) -> dict:
    cmd = [str(bench), "--trajectory", "--robot", str(robot_file), "--json", str(json_file), "--repeat", "1",
           "--peer-repeat", "1", "--steps", str(plan.trajectory_steps), "--random-steps", str(plan.trajectory_steps),
           "--progress-lines", "--quiet"]
    return _bench_json(cmd, json_file, progress, "taut_bench --trajectory (warm-started steps, thread pinned)")


def _bench_json(cmd: list[str], json_file: Path, progress: Progress, stage: str) -> dict:
    progress.stage(stage)
    proc = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    errors = []

    def read_stderr():
        for line in proc.stderr:
            if line.startswith("progress "):
                parts = line.split(" ", 3)
                progress.update(int(parts[1]), int(parts[2]), parts[3].strip() if len(parts) > 3 else "")
            else:
                errors.append(line.rstrip())

    reader = threading.Thread(target=read_stderr, daemon=True)
    reader.start()
    proc.stdout.read()
    proc.wait()
    reader.join()
    if proc.returncode != 0:
        raise RuntimeError(f"taut_bench exited with {proc.returncode}: {' '.join(errors)[-500:]}")
    data = json.loads(json_file.read_text())
    data["command"] = " ".join(["taut_bench"] + cmd[1:])
    return data


# The methods and peers whose instructions per solve are counted, and the problems they are counted on.
CALLGRIND_NAMES = ("ouyang-shang", "simplex", "min-norm", "daqp-lp", "daqp-qp")
CALLGRIND_EVERY = 37  # the paper family: every 37th problem of both tables (2,018 problems, spread over the grids)
CALLGRIND_RANDOM = 2000  # the random family: its first 2,000 problems


def _callgrind_one(valgrind: str, bench: Path, robot_file: Path, name: str, family: str, solves: int) -> dict:
    cmd = [valgrind, "--tool=callgrind", "--callgrind-out-file=/dev/null", "--branch-sim=yes",
           "--toggle-collect=taut_bench_count_loop", str(bench), "--robot", str(robot_file), "--count-only", name,
           "--solves", str(solves), "--family", family, "--every", str(CALLGRIND_EVERY),
           "--random", str(CALLGRIND_RANDOM)]
    proc = subprocess.run(cmd, capture_output=True, text=True)
    if proc.returncode != 0:
        raise RuntimeError(f"{' '.join(cmd[-11:])}: exit {proc.returncode}: {proc.stderr.strip()[-300:]}")
    for line in proc.stderr.splitlines():
        if "Collected :" in line:
            # The events Ir Bc Bcm Bi Bim; callgrind leaves out trailing zeros.
            counts = [int(v) for v in line.split(":", 1)[1].split()]
            if not counts or len(counts) > 5 or counts[0] == 0:
                raise RuntimeError(f"callgrind counted {counts} in taut_bench_count_loop for {name} on the {family} "
                                   "family (expected Ir > 0: is the symbol exported?)")
            ir, _bc, bcm, _bi, bim = counts + [0] * (5 - len(counts))
            return {"instructions": ir, "mispredictions": bcm + bim}
    raise RuntimeError(f"callgrind printed no 'Collected' line for {name} on the {family} family")


def _callgrind(bench: Path, robot_file: Path, plan: Plan, progress: Progress, available: set[str]) -> dict:
    """Instructions (and simulated branch mispredictions) per solve, from callgrind: taut_bench
    --count-only runs a fixed number of solves in taut_bench_count_loop(), which alone is counted;
    the same loop without the solve ("empty") is subtracted."""
    valgrind = shutil.which("valgrind")
    if valgrind is None:
        return {"skipped": "valgrind is not installed (apt-get install valgrind)"}
    if plan.callgrind_solves is None:
        return {"skipped": f"not counted in the {plan.name} run (taut reproduce counts them by default)"}
    names = [n for n in CALLGRIND_NAMES if n in available]
    solves = plan.callgrind_solves
    jobs = [(name, family) for family in ("paper", "random") for name in ["empty"] + names]
    progress.stage(f"instructions per solve under callgrind ({len(jobs)} runs of {solves:,} solves)")
    from concurrent.futures import ThreadPoolExecutor

    with ThreadPoolExecutor(max_workers=min(2, os.cpu_count() or 1)) as pool:
        counted = dict(zip(jobs, pool.map(lambda j: _callgrind_one(valgrind, bench, robot_file, j[0], j[1], solves), jobs)))
    out = {"solves": solves, "tool": "valgrind --tool=callgrind --branch-sim=yes", "families": {}}
    for family in ("paper", "random"):
        empty = counted[("empty", family)]
        out["families"][family] = {
            name: {"instructions_per_solve": (counted[(name, family)]["instructions"] - empty["instructions"]) / solves,
                   "mispredictions_per_solve": (counted[(name, family)]["mispredictions"] - empty["mispredictions"]) / solves}
            for name in names}
        out["families"][family]["empty loop"] = {"instructions_per_solve": empty["instructions"] / solves,
                                                 "mispredictions_per_solve": empty["mispredictions"] / solves}
    return out


def _workspace_time(plan: Plan, progress: Progress) -> dict:
    """The 101³ workspace of the paper's robot (feasibility only), on 2 threads: wall time per call."""
    from .robot import Robot, model_path
    from .workspace import Grid, workspace

    if plan.workspace_repeat == 0:
        return {"skipped": f"not run in the {plan.name} run (taut reproduce runs it by default)"}
    if (os.cpu_count() or 1) < 2:
        return {"skipped": "this machine has fewer than 2 cores"}
    robot = Robot.load(model_path("ouyang-shang-2016"))
    grid = Grid.from_count(WORKSPACE_LOWER, WORKSPACE_UPPER, WORKSPACE_COUNT)
    R = rotation()
    w = PAPER_TABLE1[0][0]
    progress.stage(f"the {WORKSPACE_COUNT}³ workspace, feasibility only, 2 threads ({plan.workspace_repeat} runs)")
    workspace(robot, Grid.from_count(WORKSPACE_LOWER, WORKSPACE_UPPER, 11), R, w, margin=False, closure=False, threads=2)
    seconds, result = [], None
    for _ in range(plan.workspace_repeat):
        start = time.perf_counter()
        result = workspace(robot, grid, R, w, margin=False, closure=False, threads=2)
        seconds.append(time.perf_counter() - start)
    return {"poses": grid.size, "threads": 2, "runs": len(seconds), "median_s": float(np.median(seconds)),
            "best_s": float(min(seconds)), "feasible_fraction": float(result.fraction),
            "grid": {"lower": WORKSPACE_LOWER, "upper": WORKSPACE_UPPER, "count": WORKSPACE_COUNT}, "wrench": w}


# ------------------------------------------------------------------------------------------------
# Machine and versions

def machine_info() -> dict:
    cpu = platform.processor() or platform.machine()
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                cpu = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    memory = None
    try:
        for line in Path("/proc/meminfo").read_text().splitlines():
            if line.startswith("MemTotal"):
                memory = f"{int(line.split()[1]) / 1024 ** 2:.0f} GiB"
    except OSError:
        pass
    try:
        load = [round(v, 2) for v in os.getloadavg()]
    except OSError:
        load = None
    return {"cpu": cpu, "cores": os.cpu_count(), "memory": memory, "os": platform.platform(),
            "python": platform.python_version(), "load_average_at_start": load}


def versions() -> dict:
    out = {"taut": __version__, "numpy": np.__version__}
    from importlib import metadata

    for name in ("scipy", "highspy", "matplotlib", "cmeel-qpoases"):
        try:
            out[name] = metadata.version(name)
        except metadata.PackageNotFoundError:
            out[name] = None
    return out


# ------------------------------------------------------------------------------------------------
# Formatting

def fmt_time(ns: float | None) -> str:
    if ns is None or not math.isfinite(ns):
        return "—"
    if ns < 1e3:
        return f"{ns:.0f} ns"
    if ns < 1e6:
        return f"{ns / 1e3:.2f} µs" if ns < 1e4 else f"{ns / 1e3:.1f} µs"
    if ns < 1e9:
        return f"{ns / 1e6:.2f} ms" if ns < 1e7 else f"{ns / 1e6:.1f} ms"
    return f"{ns / 1e9:.2f} s"


def fmt_ratio(x: float | None) -> str:
    if x is None or not math.isfinite(x):
        return "—"
    return f"{x:.0f}×" if x >= 100 else f"{x:.1f}×"


def fmt_diff(x: float | None) -> str:
    return "—" if x is None or not math.isfinite(x) else f"{x:.1e}"


def table_text(header: list[str], rows: list[list[str]], align: str) -> list[str]:
    """A plain text table; align holds one 'l' or 'r' per column."""
    widths = [max(len(h), *(len(r[i]) for r in rows)) if rows else len(h) for i, h in enumerate(header)]

    def line(cells):
        return "  ".join(c.ljust(w) if a == "l" else c.rjust(w) for c, w, a in zip(cells, widths, align)).rstrip()

    return [line(header), line(["-" * w for w in widths])] + [line(r) for r in rows]


def table_md(header: list[str], rows: list[list[str]], align: str) -> list[str]:
    sep = ["---:" if a == "r" else ":---" for a in align]
    esc = lambda cells: [c.replace("|", "\\|") for c in cells]  # noqa: E731
    return (["| " + " | ".join(esc(header)) + " |", "| " + " | ".join(sep) + " |"]
            + ["| " + " | ".join(esc(r)) + " |" for r in rows])


# ------------------------------------------------------------------------------------------------
# Putting it together

@dataclass
class Method:
    """One line of the per-solve table: a method, where it runs and what is timed."""

    key: str
    label: str
    language: str
    stage: str  # "pose → tensions" or "solve"
    per_row: dict  # (table, row) → {"stats":..., "total_s":..., "max_diff":..., "timed":..., "failures":...}
    pooled: dict
    note: str = ""


def _collect(rows: list[Row], bench: dict | None, peers_info: dict, taut_names: list[str]) -> list[Method]:
    out = []
    ref = {(r.table, r.row): r.results["taut-python:ouyang-shang"]["objective_all"] for r in rows}
    # C++ (taut_bench)
    if bench:
        every = bench.get("every", 1)
        labels = CPP_LABELS
        keys = []
        for case in bench["cases"]:
            for r in case["results"]:
                k = (r["method"], r["stage"])
                if k not in keys:
                    keys.append(k)
        for method, stage in keys:
            per_row = {}
            for case in bench["cases"]:
                for r in case["results"]:
                    if (r["method"], r["stage"]) == (method, stage):
                        full = len(rows[0].positions) if case["table"] == 1 else len(rows[3].positions)
                        per_row[(case["table"], case["row"])] = {
                            "stats": {k: r[k] for k in ("median_ns", "p99_ns", "worst_ns", "mean_ns", "samples")},
                            "total_s": r["mean_ns"] * full * 1e-9,
                            "max_diff": _difference(r), "timed": case["problems"],
                            "failures": r["failures"], "fallbacks": r.get("fallbacks", 0)}
            pooled = next(p for p in bench["pooled"] if p["table"] == "all" and p["method"] == method and p["stage"] == stage)
            pooled = dict(pooled, max_diff=_difference(pooled))
            is_taut = method in TAUT_CPP_METHODS
            note = "" if is_taut else next((p.get("settings", "") for p in bench["peers"] if p["name"] == method), "")
            out.append(Method(f"cpp:{method}:{stage}", labels.get(method, method), "C++",
                              "pose → tensions" if stage == "pose" else "solve", per_row, pooled,
                              note + (f" (every {every}-th problem)" if every > 1 else "")))
    # Python: taut.solve, then the peers
    for name in taut_names:
        per_row, all_ns, diffs = {}, [], []
        for r in rows:
            res = r.results[f"taut-python:{name}"]
            d = _max_diff(res["objective_all"], ref[(r.table, r.row)])
            s = stats(res["ns"])
            per_row[(r.table, r.row)] = {"stats": s, "total_s": s["mean_ns"] * r.size * 1e-9, "max_diff": d,
                                         "timed": res["timed"], "failures": res["failures"]}
            all_ns.append(res["ns"])
            diffs.append(d)
        out.append(Method(f"python:taut:{name}", f"taut.solve ({name})", "Python", "solve", per_row,
                          dict(stats(np.concatenate(all_ns)), max_diff=max(diffs)),
                          "one Python call per problem, input checks included"))
    for peer, info in peers_info.items():
        if not info["available"]:
            continue
        for inner in ((False, True) if peer == "highspy" else (False,)):
            per_row, all_ns, diffs = {}, [], []
            for r in rows:
                res = r.results[f"peer-python:{peer}"]
                ns = res["inner_ns"] if inner else res["ns"]
                d = _max_diff(res["objective"], ref[(r.table, r.row)])
                s = stats(ns)
                per_row[(r.table, r.row)] = {"stats": s, "total_s": s["mean_ns"] * r.size * 1e-9, "max_diff": d,
                                             "timed": res["timed"], "failures": res["failures"]}
                all_ns.append(ns)
                diffs.append(d)
            label = info["label"] + (": run() alone" if inner else "")
            note = ("the time inside Highs.run(), HiGHS's own C++ work" if inner else info["settings"])
            out.append(Method(f"python:{peer}{':run' if inner else ''}", label, "Python" if not inner else "C++ in Python",
                              "solve", per_row, dict(stats(np.concatenate(all_ns)), max_diff=max(diffs)), note))
    return out


CPP_LABELS = {"ouyang-shang": "taut ouyang-shang", "simplex": "taut simplex", "min-norm": "taut min-norm",
              "glpk": "GLPK", "qpoases": "qpOASES", "daqp-lp": "DAQP LP, cold", "daqp-lp-warm": "DAQP LP, warm",
              "daqp-qp": "DAQP QP (H = I), cold", "daqp-qp-warm": "DAQP QP (H = I), warm"}
TAUT_CPP_METHODS = ("ouyang-shang", "simplex", "min-norm")


def _difference(result: dict) -> float:
    """The largest difference from the method's reference in taut_bench: the sum of tensions from
    ouyang-shang's for an LP, the tensions (∞-norm) from taut's min-norm for min-norm and DAQP's QP."""
    d = result.get("max_objective_difference")
    return d if d is not None else result.get("max_tension_difference")


def _bench_result(results: list[dict], method: str, stage: str = "solve") -> dict | None:
    return next((r for r in results if r["method"] == method and r["stage"] == stage), None)


def _find(ms: list[Method], key: str) -> Method | None:
    return next((m for m in ms if m.key == key), None)


def _targets(ms: list[Method], batch: dict) -> list[dict]:
    out = []
    pose = _find(ms, "cpp:ouyang-shang:pose")
    solve_ = _find(ms, "cpp:ouyang-shang:solve")
    v = pose.pooled["median_ns"] if pose else None
    out.append({"target": "Ouyang–Shang pose → tensions, C++, one thread: median ≤ 1 µs",
                "value": fmt_time(v) if v else "not measured (taut_bench not available)",
                "pass": None if v is None else v <= TARGETS["pose_median_ns"]})
    highs = _find(ms, "python:highspy:run")
    highs_call = _find(ms, "python:highspy")
    if solve_ and highs:
        ratio = highs.pooled["median_ns"] / solve_.pooled["median_ns"]
        whole = highs_call.pooled["median_ns"] / solve_.pooled["median_ns"]
        out.append({"target": "≥ 100× faster per solve than HiGHS (medians: HiGHS run() alone vs taut C++ solve)",
                    "value": f"{fmt_ratio(ratio)} ({fmt_time(highs.pooled['median_ns'])} vs "
                             f"{fmt_time(solve_.pooled['median_ns'])}; the whole highspy call: {fmt_ratio(whole)})",
                    "pass": ratio >= TARGETS["vs_highs"]})
    else:
        out.append({"target": "≥ 100× faster per solve than HiGHS", "value": "not measured (highspy or taut_bench missing)", "pass": None})
    glpk = _find(ms, "cpp:glpk:solve")
    if solve_ and glpk:
        ratio = glpk.pooled["median_ns"] / solve_.pooled["median_ns"]
        out.append({"target": "≥ 5× faster per solve than GLPK (medians, C++, same run, same problems)",
                    "value": f"{fmt_ratio(ratio)} ({fmt_time(glpk.pooled['median_ns'])} vs {fmt_time(solve_.pooled['median_ns'])})",
                    "pass": ratio >= TARGETS["vs_glpk"]})
    else:
        out.append({"target": "≥ 5× faster per solve than GLPK", "value": "not measured (GLPK peer skipped)", "pass": None})
    two = next((r for r in batch["runs"] if r["threads"] == 2), None)
    if two and (os.cpu_count() or 1) >= 2:
        out.append({"target": "solve_batch on the Table 1 grid, 2 threads: ≥ 1,000,000 solves/s",
                    "value": f"{two['solves_per_s']:,.0f} solves/s with warm_start=True, {two['cold_solves_per_s']:,.0f} "
                             f"cold (medians of {batch['repeat']})",
                    "pass": two["solves_per_s"] >= TARGETS["batch_per_s"]})
    else:
        out.append({"target": "solve_batch on the Table 1 grid, 2 threads: ≥ 1,000,000 solves/s",
                    "value": "this machine has fewer than 2 cores", "pass": None})
    return out


def _ratio_text(slow: dict, fast: dict) -> str:
    return f"{fmt_ratio(slow['median_ns'] / fast['median_ns'])} ({fmt_time(slow['median_ns'])} vs {fmt_time(fast['median_ns'])})"


def _speed_targets(bench: dict | None, batch: dict, workspace_run: dict) -> list[dict]:
    """The targets of "Speed close to the limit": C++, A given, one solve at a time, ratios in one run."""
    out = []
    paper = {r["method"]: r for r in (bench or {}).get("pooled", []) if r["table"] == "all" and r["stage"] == "solve"}
    paper_pose = {r["method"]: r for r in (bench or {}).get("pooled", []) if r["table"] == "all" and r["stage"] == "pose"}
    random = {r["method"]: r for r in ((bench or {}).get("random") or {}).get("results", []) if r["stage"] == "solve"}
    missing = "not measured (taut_bench not available)" if not bench else None

    os_paper, os_random = paper.get("ouyang-shang"), random.get("ouyang-shang")
    target = f"ouyang-shang, A given: median ≤ {TARGETS['solve_median_ns']:.0f} ns on the paper grid and on the random family"
    if os_paper and os_random:
        out.append({"target": target, "value": f"{fmt_time(os_paper['median_ns'])} and {fmt_time(os_random['median_ns'])}",
                    "pass": max(os_paper["median_ns"], os_random["median_ns"]) <= TARGETS["solve_median_ns"]})
    else:
        out.append({"target": target, "value": missing or "not measured (random family not run)", "pass": None})

    daqp_lp = random.get("daqp-lp")
    target = f"≥ {TARGETS['vs_daqp_lp_random']:g}× faster than DAQP's LP (cold) on the random family (medians)"
    if os_random and daqp_lp:
        ratio = daqp_lp["median_ns"] / os_random["median_ns"]
        warm = random.get("daqp-lp-warm")
        out.append({"target": target, "value": _ratio_text(daqp_lp, os_random)
                    + (f"; DAQP warm: {fmt_ratio(warm['median_ns'] / os_random['median_ns'])}" if warm else ""),
                    "pass": ratio >= TARGETS["vs_daqp_lp_random"]})
    else:
        out.append({"target": target, "value": missing or "not measured (DAQP peer or random family missing)", "pass": None})

    target = "min-norm faster than DAQP's QP (H = I, cold) on both families (medians)"
    pairs = [(fam.get("daqp-qp"), fam.get("min-norm")) for fam in (paper, random)]
    if all(a and b for a, b in pairs):
        ratios = [a["median_ns"] / b["median_ns"] for a, b in pairs]
        out.append({"target": target, "value": "paper grid " + _ratio_text(*pairs[0]) + ", random " + _ratio_text(*pairs[1]),
                    "pass": min(ratios) > 1.0})
    else:
        out.append({"target": target, "value": missing or "not measured (min-norm, DAQP or random family missing)", "pass": None})

    target = f"p99 ≤ {TARGETS['p99_over_median']:g}× the median for every taut method (both families, A given and from the pose)"
    spreads = [(f"{name} {where}", r["p99_ns"] / r["median_ns"])
               for where, fam in (("paper", paper), ("paper pose", paper_pose), ("random", random))
               for name, r in fam.items() if name in TAUT_CPP_METHODS]
    if spreads:
        worst = max(spreads, key=lambda x: x[1])
        out.append({"target": target, "value": f"worst {worst[1]:.2f}× ({worst[0]})",
                    "pass": worst[1] <= TARGETS["p99_over_median"]})
    else:
        out.append({"target": target, "value": missing, "pass": None})

    two = next((r for r in batch["runs"] if r["threads"] == 2), None)
    target = f"solve_batch on the Table 1 grid, 2 threads: ≥ {TARGETS['batch_per_s_fast']:,.0f} solves/s"
    if two and (os.cpu_count() or 1) >= 2:
        out.append({"target": target, "value": f"{two['solves_per_s']:,.0f} solves/s with warm_start=True, "
                                               f"{two['cold_solves_per_s']:,.0f} cold (medians of {batch['repeat']})",
                    "pass": two["solves_per_s"] >= TARGETS["batch_per_s_fast"]})
    else:
        out.append({"target": target, "value": "this machine has fewer than 2 cores", "pass": None})

    target = f"the {WORKSPACE_COUNT}³ workspace (feasibility only), 2 threads: ≤ {TARGETS['workspace_s']:g} s"
    if "median_s" in workspace_run:
        out.append({"target": target, "value": f"{workspace_run['median_s']:.2f} s (median of {workspace_run['runs']})",
                    "pass": workspace_run["median_s"] <= TARGETS["workspace_s"]})
    else:
        out.append({"target": target, "value": workspace_run.get("skipped", "not run"), "pass": None})
    return out


def _trajectory_targets(trajectories: dict | None) -> list[dict]:
    """The targets of "Controller grade": warm-started steps through taut::Solver, on every trajectory."""
    names = (f"warm-started trajectory steps (ouyang-shang through taut::Solver, A given): median ≤ "
             f"{TARGETS['step_median_ns']:.0f} ns on the paper robot",
             f"trajectory steps ≥ {TARGETS['step_vs_glpk']:g}× faster than warm-started GLPK (medians)",
             f"trajectory steps ≥ {TARGETS['step_vs_daqp']:g}× faster than warm-started DAQP LP (medians)")
    if not trajectories or "trajectories" not in trajectories:
        why = (trajectories or {}).get("skipped", "not measured (taut_bench not available)")
        return [{"target": n, "value": why, "pass": None} for n in names]
    per = []
    for t in trajectories["trajectories"]:
        short = t["label"].split(":")[0]
        per.append((short, _bench_result(t["results"], "ouyang-shang"), _bench_result(t["results"], "glpk"),
                    _bench_result(t["results"], "daqp-lp-warm")))
    out = []
    medians = [(short, taut_["median_ns"]) for short, taut_, _, _ in per if taut_]
    out.append({"target": names[0], "value": ", ".join(f"{s} {fmt_time(v)}" for s, v in medians),
                "pass": max(v for _, v in medians) <= TARGETS["step_median_ns"] if medians else None})
    for index, (name, limit) in enumerate(((names[1], TARGETS["step_vs_glpk"]), (names[2], TARGETS["step_vs_daqp"]))):
        ratios = [(short, peer["median_ns"] / taut_["median_ns"]) for short, taut_, *peers in per
                  for peer in [peers[index]] if taut_ and peer]
        if ratios:
            out.append({"target": name, "value": ", ".join(f"{s} {fmt_ratio(r)}" for s, r in ratios),
                        "pass": min(r for _, r in ratios) >= limit})
        else:
            out.append({"target": name, "value": "not measured (peer skipped)", "pass": None})
    return out


def _mark(p) -> str:
    return "PASS" if p is True else ("MISS" if p is False else "n/a ")


def _run_rows(results: list[dict], p999: bool = False) -> tuple[list[str], list[list[str]], str]:
    """A table of taut_bench results: one line per method, ratios to ouyang-shang's solve."""
    ref = _bench_result(results, "ouyang-shang")
    header = ["method", "what is timed", "median", "p99"] + (["p99.9"] if p999 else []) + [
        "worst", "vs taut ouyang-shang", "no answer", "wrong", "max |Δ| vs", "verdicts differ"]
    body = []
    for r in results:
        body.append([CPP_LABELS.get(r["method"], r["method"]), "pose → tensions" if r["stage"] == "pose" else "solve",
                     fmt_time(r["median_ns"]), fmt_time(r["p99_ns"])] + ([fmt_time(r.get("p999_ns"))] if p999 else []) + [
                     fmt_time(r["worst_ns"]), fmt_ratio(r["median_ns"] / ref["median_ns"]) if ref else "—",
                     f"{r['failures']:,}", f"{r.get('wrong_answers', 0):,}",
                     f"{fmt_diff(_difference(r))} {r.get('reference') or ''}".strip(), f"{r.get('verdict_mismatches', 0):,}"])
    return header, body, "ll" + "r" * (len(header) - 2)


def _extra_sections(extra: dict) -> tuple[list[str], list[str]]:
    """The random family, the instruction counts, the trajectories and the workspace run."""
    txt, md = [], []
    bench, counts, traj, ws = extra.get("bench"), extra.get("callgrind") or {}, extra.get("trajectories"), extra.get("workspace") or {}
    random = (bench or {}).get("random")
    if random:
        fam = bench.get("random_family", {})
        title = (f"Random order — {random['problems']:,} random 6 × 8 problems from box-in-box robots, "
                 f"{random['infeasible']:,} infeasible ({100 * random['infeasible'] / random['problems']:.0f} %), A given")
        header, body, align = _run_rows(random["results"])
        note = (f"Each problem its own robot and pose (frame box with a winch at each vertex, platform box, straight "
                f"pairing; limits {fam.get('t_min', '?'):g}–{fam.get('t_max', '?'):g} N; seed {fam.get('seed', '?')}; "
                "benchmarks/taut_bench.cpp, random_case), so A changes at every solve and a warm start has nothing "
                "to reuse. `no answer`: infeasible or failed; `wrong`: called optimal by the solver but failing "
                "taut_bench's own check (A·T = w and the limits to 1e-6); `max |Δ|`: the largest difference from "
                "the reference (LP: the sum of tensions vs ouyang-shang; QP: the tensions vs taut's min-norm).")
        txt += [title, ""] + table_text(header, body, align) + ["  " + note, ""]
        md += [f"### {title}", ""] + table_md(header, body, align) + ["", note, ""]
    if counts.get("families"):
        title = f"Instructions per solve (callgrind, {counts['solves']:,} solves per method and family, the empty loop subtracted)"
        names = [n for n in counts["families"]["paper"] if n != "empty loop"] + ["empty loop"]
        header = ["method", "paper grid: instructions", "mispredicted branches", "random: instructions", "mispredicted branches"]
        body = []
        for n in names:
            a, b = counts["families"]["paper"][n], counts["families"]["random"][n]
            body.append([CPP_LABELS.get(n, n), f"{a['instructions_per_solve']:,.0f}", f"{a['mispredictions_per_solve']:,.1f}",
                         f"{b['instructions_per_solve']:,.0f}", f"{b['mispredictions_per_solve']:,.1f}"])
        note = ("taut_bench --count-only under `valgrind --tool=callgrind --branch-sim=yes --toggle-collect=taut_bench_count_loop`; "
                "mispredictions are callgrind's simulated predictor's (conditional and indirect), not the CPU's. "
                "The paper grid: every 37th problem of both tables; the random family: its first 2,000 problems.")
        txt += [title, ""] + table_text(header, body, "lrrrr") + ["  " + note, ""]
        md += [f"### {title}", ""] + table_md(header, body, "lrrrr") + ["", note, ""]
    elif counts.get("skipped"):
        txt += [f"Instructions per solve: skipped, {counts['skipped']}", ""]
        md += [f"Instructions per solve: skipped, {counts['skipped']}.", ""]
    if traj and "trajectories" in traj:
        for t in traj["trajectories"]:
            title = f"Trajectory — {t['label']} ({t['problems']:,} steps, thread pinned)"
            header, body, align = _run_rows(t["results"], p999=True)
            txt += [title, ""] + table_text(header, body, align) + [""]
            md += [f"### {title}", ""] + table_md(header, body, align) + [""]
        note = ("taut's methods through one taut::Solver each (warm starts: free cables, simplex basis, QP active set, "
                "Ouyang–Shang's pivot order, optimal pair of lines and, while A is unchanged, its factors); "
                "GLPK, qpOASES and DAQP keep their problem objects and warm-start from the previous step as they say "
                "below; DAQP 'cold' resets its working set at every step. A short path is walked back and forth.")
        txt += ["  " + note, ""]
        md += [note, ""]
    elif traj and traj.get("skipped"):
        txt += [f"Trajectories: skipped, {traj['skipped']}", ""]
    if "median_s" in ws:
        line = (f"The {WORKSPACE_COUNT}³ workspace of the paper's robot ({ws['poses']:,} poses, feasibility only, "
                f"2 threads, taut.workspace): {ws['median_s']:.2f} s median of {ws['runs']} "
                f"(best {ws['best_s']:.2f} s); {100 * ws['feasible_fraction']:.1f} % feasible.")
        txt += [line, ""]
        md += [line, ""]
    return txt, md


def _report(rows, ms, batch, targets, info, sections=None) -> tuple[list[str], list[str]]:
    """The text printed on the terminal and the markdown summary."""
    txt, md = [], []
    cpp_pose = _find(ms, "cpp:ouyang-shang:pose")
    cpp_simplex = _find(ms, "cpp:simplex:pose")
    py_os = _find(ms, "python:taut:ouyang-shang")
    py_simplex = _find(ms, "python:taut:simplex")
    peers = [m for m in ms if m.key in ("cpp:glpk:solve", "cpp:qpoases:solve", "python:highspy", "python:scipy")]

    def all_diff(key):
        vals = [m.per_row[key]["max_diff"] for m in ms if key in m.per_row and m.per_row[key]["max_diff"] is not None]
        vals = [v for v in vals if math.isfinite(v)]
        return max(vals) if vals else float("nan")

    for table in (1, 2):
        trs = [r for r in rows if r.table == table]
        k = trs[0].size
        if table == 1:
            title = f"Table 1 — wrench w fixed, {k} positions (x, y, z = 0.40 … 0.60 m, step 0.01)"
            first = "w [N, N·m]"
        else:
            title = f"Table 2 — position fixed, {k} wrenches (forces 4.5 … 6.5 N step 0.5, moments 0.4 … 0.8 N·m step 0.1)"
            first = "position [m]"
        header = [first, "paper proposed", "paper simplex", "ratio", "taut ouyang-shang", "taut simplex", "ratio",
                  "per solve", "max |Δ| [N]"]
        body = []
        for r in trs:
            key = (r.table, r.row)
            os_total = cpp_pose.per_row[key]["total_s"] if cpp_pose else (py_os.per_row[key]["total_s"] if py_os else None)
            sx = cpp_simplex or py_simplex
            sx_total = sx.per_row[key]["total_s"] if sx else None
            med = cpp_pose.per_row[key]["stats"]["median_ns"] if cpp_pose else py_os.per_row[key]["stats"]["median_ns"]
            body.append([r.label, f"{r.paper_proposed_s:.2f} s", f"{r.paper_simplex_s:.2f} s",
                         fmt_ratio(r.paper_simplex_s / r.paper_proposed_s),
                         fmt_time(os_total * 1e9) if os_total else "—",
                         fmt_time(sx_total * 1e9) if sx_total else "skipped",
                         fmt_ratio(sx_total / os_total) if sx_total and os_total else "—",
                         fmt_time(med), fmt_diff(all_diff(key))])
        align = "lrrrrrrrr"
        labels = [r.label for r in trs]
        repeated = sorted({label for label in labels if labels.count(label) > 1})
        note = ([f"(The paper lists w = {', '.join(repeated)} twice, with two sets of times; both rows are kept, "
                 f"so taut runs the same problems twice.)", ""] if repeated else [])
        txt += [title, ""] + table_text(header, body, align) + [""] + note
        md += [f"### {title}", ""] + table_md(header, body, align) + [""] + note
        # Peers on the same problems: totals for the whole grid (estimated from a sample where marked).
        if peers:
            header = [first] + [f"{m.label} ({m.language})" for m in peers]
            body = []
            for r in trs:
                key = (r.table, r.row)
                cells = [r.label]
                for m in peers:
                    pr = m.per_row.get(key)
                    if not pr:
                        cells.append("—")
                        continue
                    est = "" if pr["timed"] >= r.size else f" (est. from {pr['timed']})"
                    cells.append(f"{fmt_time(pr['total_s'] * 1e9)}{est}")
                body.append(cells)
            align = "l" + "r" * len(peers)
            txt += ["  the peers on the same problems, total for the grid (solve alone):"] + [
                "  " + line for line in table_text(header, body, align)] + [""]
            md += ["The peers on the same problems, total for the grid (solve alone):", ""] + table_md(header, body, align) + [""]
    # where taut's totals came from: taut_bench, else (--no-cpp, no taut_bench) Python's taut.solve
    source = ("the C++ per-pose times (position → structure matrix → tensions)" if cpp_pose else
              "Python taut.solve's times (the solve alone, one call per problem, input checks included; the "
              "structure matrices made beforehand; the C++ benchmark did not run)")
    txt.append(f"  Totals: the paper's are MATLAB seconds for the whole grid; taut's are {source} summed over the grid.")
    md.append(f"Totals: the paper's are MATLAB seconds for the whole grid; taut's are {source} summed over the grid. "
              "`max |Δ|`: the largest difference of any "
              "method's optimum from its reference on any problem of the row: for the LP solvers the sum of tensions "
              "from the Ouyang–Shang optimum, for min-norm and DAQP's QP the tensions from taut's min-norm.")
    md.append("")

    # Per-solve times over both tables.
    cpp_ref = _find(ms, "cpp:ouyang-shang:solve")
    ref = cpp_ref or py_os
    header = ["method", "runs in", "what is timed", "problems", "median", "p99", "worst",
              "vs taut C++ solve" if cpp_ref else "vs taut.solve (Python)", "max |Δ| [N]"]
    body = []
    for m in ms:
        timed = sum(pr["timed"] for pr in m.per_row.values())
        body.append([m.label, m.language, m.stage, f"{timed:,}", fmt_time(m.pooled.get("median_ns")),
                     fmt_time(m.pooled.get("p99_ns")), fmt_time(m.pooled.get("worst_ns")),
                     fmt_ratio(m.pooled["median_ns"] / ref.pooled["median_ns"]) if ref else "—",
                     fmt_diff(m.pooled.get("max_diff"))])
    align = "lllrrrrrr"
    title = "Per-solve times, both tables (one solve at a time, in grid order)"
    skipped = [f"{name}: skipped, {reason}" for name, reason in info["skipped"]]
    txt += [title, ""] + table_text(header, body, align) + ["  " + s for s in skipped] + [""]
    md += [f"### {title}", ""] + table_md(header, body, align) + [""] + [f"- {s}" for s in skipped] + [""]
    md += ["How each peer is called:", ""] + [f"- **{m.label}** ({m.language}): {m.note}" for m in ms if m.note] + [""]

    # Batch throughput.
    title = f"taut.solve_batch throughput, Table 1 grid ({batch['problems']:,} problems, solve alone)"
    header = ["threads", "time (median)", "solves/s (median)", "solves/s (best)", "cold: solves/s (median)"]
    body = [[str(r["threads"]), fmt_time(r["median_s"] * 1e9), f"{r['solves_per_s']:,.0f}", f"{r['best_solves_per_s']:,.0f}",
             f"{r['cold_solves_per_s']:,.0f}"] for r in batch["runs"]]
    ptt = batch["pose_to_tensions"]
    extra = (f"solve_batch(..., warm_start=True): warm starts item to item, for batches in pose order; cold: the "
             f"default, every item as taut.solve solves it, timed in turn with the warm runs; with the structure matrices in the timed region (pose → tensions), "
             f"{ptt['threads']} threads: {ptt['solves_per_s']:,.0f} solves/s")
    txt += [title, ""] + table_text(header, body, "rrrrr") + ["  " + extra, ""]
    md += [f"### {title}", ""] + table_md(header, body, "rrrrr") + ["", extra, ""]

    more_txt, more_md = _extra_sections(sections or {})
    txt += more_txt
    md += more_md

    # Targets.
    txt.append("Targets")
    md += ["### Targets", ""]
    for t in targets:
        txt.append(f"  {_mark(t['pass'])}  {t['target']}: {t['value']}")
        md.append(f"- **{_mark(t['pass']).strip()}** {t['target']}: {t['value']}")
    txt.append("")
    md.append("")
    return txt, md


def _plot(ms: list[Method], path: Path, info: dict) -> bool:
    try:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        return False
    ms = sorted(ms, key=lambda m: m.pooled["median_ns"])
    med = np.array([m.pooled["median_ns"] for m in ms]) / 1e3
    p99 = np.array([m.pooled["p99_ns"] for m in ms]) / 1e3
    worst = np.array([m.pooled["worst_ns"] for m in ms]) / 1e3
    labels = [f"{m.label}: {fmt_time(v * 1e3)}\n{m.language}, {m.stage}" for m, v in zip(ms, med)]
    colors = ["#1f6f3f" if m.label.startswith("taut") else "#8a8a8a" for m in ms]
    fig, ax = plt.subplots(figsize=(8.5, 0.55 * len(ms) + 2.0))
    y = np.arange(len(ms))
    left = 10 ** np.floor(np.log10(med.min() / 2))
    ax.barh(y, med - left, left=left, color=colors, height=0.6, label="median")
    ax.errorbar(med, y, xerr=[np.zeros_like(med), p99 - med], fmt="none", ecolor="black", capsize=3, label="p99")
    ax.plot(worst, y, "x", color="#b22222", label="worst case")
    ax.set_xscale("log")
    ax.set_xlim(left, worst.max() * 2)
    ax.set_yticks(y, labels, fontsize=8)
    ax.invert_yaxis()
    ax.set_xlabel("time per solve [µs], log scale (green: taut; grey: other solvers)")
    ax.set_title("Ouyang & Shang (2016) Tables 1 and 2, the paper's robot: time per solve by method", fontsize=10)
    ax.grid(axis="x", which="both", alpha=0.3)
    ax.legend(loc="upper center", bbox_to_anchor=(0.5, -0.16), ncol=3, fontsize=8, frameon=False)
    fig.text(0.01, 0.01, f"taut {info['versions']['taut']} · taut reproduce{info['flag']} · {info['machine']['cpu']}, "
             f"{info['machine']['cores']} cores · {info['date'][:10]}", fontsize=7, color="#555555")
    fig.tight_layout(rect=(0, 0.03, 1, 1))
    fig.savefig(path, dpi=120)
    plt.close(fig)
    return True


def _jsonable(o):
    if isinstance(o, dict):
        return {str(k) if not isinstance(k, tuple) else f"table{k[0]}-row{k[1]}": _jsonable(v) for k, v in o.items()}
    if isinstance(o, (list, tuple)):
        return [_jsonable(v) for v in o]
    if isinstance(o, np.ndarray):
        return _jsonable(o.tolist())
    if isinstance(o, (np.floating, float)):
        return float(o) if math.isfinite(o) else None
    if isinstance(o, np.integer):
        return int(o)
    return o


def run(mode: str = "default", out_dir: str | None = None, cpp: bool = True, peers: bool = True,
        bench_path: str | None = None, plot: bool = True, progress: bool = True, stream=None) -> dict:
    """Runs the experiments and writes the results folder; returns what was written to results.json."""
    stream = stream or sys.stdout
    plan = PLANS[mode]
    wall = time.perf_counter()
    date = _dt.datetime.now().astimezone()
    out = Path(out_dir) if out_dir else Path("results") / f"reproduce-{date:%Y%m%d-%H%M%S}"
    out.mkdir(parents=True, exist_ok=True)
    prog = Progress(progress)
    flag = "" if mode == "default" else f" --{mode}"

    robot = paper_robot()
    R = rotation()
    info = {"date": date.isoformat(timespec="seconds"), "machine": machine_info(), "versions": versions(),
            "mode": mode, "flag": flag, "skipped": []}
    print(f"taut {__version__} reproduce{flag}: Ouyang & Shang (2016), section 5, Tables 1 and 2", file=stream)
    print(f"robot   {robot.name} ({robot.source}): frame the cube [0,1]³ m with a winch at each vertex; platform a "
          f"0.3 × 0.2 × 0.1 m block, a cable at each vertex, straight pairing (same octant); limits "
          f"{robot.t_min.min():g}–{robot.t_max.max():g} N; (α, β, γ) = (2°, 3°, 1°) Z-Y-X", file=stream)
    print(f"wrench  {WRENCH_NOTE}; objective: the sum of tensions", file=stream)
    m_ = info["machine"]
    load = m_["load_average_at_start"]
    print(f"machine {m_['cpu']}, {m_['cores']} cores, {m_['memory']}, {m_['os']}, Python {m_['python']}"
          + (f"; load average {load[0]:g} at start" if load else ""), file=stream)
    print(f"paper   {PAPER_MACHINE}", file=stream)
    print("", file=stream, flush=True)

    prog.stage("structure matrices for both tables")
    rows = paper_rows(robot, R)
    taut_names = [m["name"] for m in methods() if m["name"] in ("ouyang-shang", "simplex")]
    if "simplex" not in taut_names:
        info["skipped"].append(("taut simplex", "not in this build of taut (method 'simplex' is not in taut.methods())"))
    _taut_python(rows, robot, taut_names, plan, prog)

    peers_info = {}
    if peers:
        _python_peers(rows, robot, plan, prog, peers_info)
    for name, p in peers_info.items():
        if not p["available"]:
            info["skipped"].append((p["label"], p["reason"]))

    bench = trajectories = callgrind = None
    bench_exe = Path(bench_path) if bench_path else find_bench()
    if not cpp:
        info["skipped"].append(("C++ benchmark", "--no-cpp"))
    elif bench_path and not (bench_exe.is_file() and os.access(bench_exe, os.X_OK)):
        info["skipped"].append(("C++ benchmark", f"--bench {bench_path}: no such executable"))
    elif bench_exe is None:
        info["skipped"].append(("C++ benchmark", "taut_bench is not in this installation (built with the Python "
                                "package by default; TAUT_BUILD_BENCHMARKS=OFF turns it off)"))
    else:
        robot_file = out / "robot.txt"
        write_bench_robot(robot, robot_file)
        try:
            bench = _run_bench(bench_exe, robot_file, out / "bench.json", plan, prog)
        except (OSError, RuntimeError, ValueError) as exc:
            bench = None
            info["skipped"].append(("C++ benchmark", f"taut_bench failed: {exc}"))
        for p in (bench or {}).get("peers", []):
            if not p["available"]:
                info["skipped"].append(({"glpk": "GLPK", "qpoases": "qpOASES"}.get(p["name"], p["name"]) + " (C++)",
                                        p["reason"]))
        for mth in (bench or {}).get("methods", []):
            if not mth["available"] and mth["name"] != "simplex":
                info["skipped"].append((f"taut {mth['name']} (C++)", mth.get("reason", "")))
        try:
            trajectories = _run_trajectories(bench_exe, robot_file, out / "trajectories.json", plan, prog)
        except (OSError, RuntimeError, ValueError) as exc:
            trajectories = {"skipped": f"taut_bench --trajectory failed: {exc}"}
        if bench:
            available = {m["name"] for m in bench["methods"] if m["available"]} | {
                p["name"] for p in bench["peers"] if p["available"]}
            try:
                callgrind = _callgrind(bench_exe, robot_file, plan, prog, available)
            except (OSError, RuntimeError, ValueError) as exc:
                callgrind = {"skipped": f"callgrind failed: {exc}"}
    if bench is None:
        callgrind = {"skipped": "the C++ benchmark was not run"}
    if trajectories is None:
        trajectories = {"skipped": "the C++ benchmark was not run"}

    batch = _batch_throughput(rows, robot, plan, prog)
    workspace_run = _workspace_time(plan, prog)
    prog.done()

    ms = _collect(rows, bench, peers_info, taut_names)
    targets = (_targets(ms, batch) + _speed_targets(bench, batch, workspace_run) + _trajectory_targets(trajectories))
    sections = {"bench": bench, "callgrind": callgrind, "trajectories": trajectories, "workspace": workspace_run}
    txt, md = _report(rows, ms, batch, targets, info, sections)
    print("\n".join(txt), file=stream)

    # Every problem: did every method find the same optimum?
    agree = []
    for r in rows:
        diffs = [m.per_row[(r.table, r.row)]["max_diff"] for m in ms if (r.table, r.row) in m.per_row]
        fails = sum(m.per_row[(r.table, r.row)]["failures"] for m in ms if (r.table, r.row) in m.per_row)
        agree.append({"table": r.table, "row": r.row,
                      "max_objective_difference": max([d for d in diffs if math.isfinite(d)], default=0.0),
                      "failures": int(fails)})
    worst = max(a["max_objective_difference"] for a in agree)
    failures = sum(a["failures"] for a in agree)
    tol = 1e-6
    # The random family and the trajectories: answers the peers called optimal that fail the check,
    # verdicts (optimal or not) that differ from taut's, optima that differ.
    others = [("random family", r) for r in ((bench or {}).get("random") or {}).get("results", [])] + [
        ("trajectory", r) for t in (trajectories or {}).get("trajectories", []) for r in t["results"]]
    wrong = sum(r.get("wrong_answers", 0) + r.get("verdict_mismatches", 0) for _, r in others)
    worst_other = max((d for _, r in others if (d := _difference(r)) is not None), default=0.0)
    worst = max(worst, worst_other)
    verdict = ("all methods reached the same optimum on every problem they solved" if worst <= tol and failures == 0
               and wrong == 0 else f"DISAGREEMENT: largest difference {worst:.3g} N, {failures} failed solves on "
               f"the paper's grids, {wrong} wrong answers or differing verdicts elsewhere")
    print(f"Agreement: {verdict} (largest difference {worst:.1e} N, tolerance {tol:g} N).", file=stream)

    plot_file = None
    if plot and _plot(ms, out / "per_solve_time.png", info):
        plot_file = "per_solve_time.png"
    elif plot:
        info["skipped"].append(("plot", "per_solve_time.png needs matplotlib, which is not installed: "
                                        + install_line("matplotlib")))

    # Figs. 9-11 and the same trajectories with the smooth methods, with their continuity.
    figures = {}
    if plot:
        prog.stage("the paper's Figs. 9-11 and the smooth methods' trajectories")
        try:
            figures = paper_figures(out / "figures")
        except MissingExtra as exc:  # a picture is skipped, the results are still written
            prog.done()
            info["skipped"].append(("figures", str(exc)))
        else:
            prog.done()
            print("", file=stream)
            print("Figures (along x = y = z, and the wrench sweep of Fig. 11), continuity from the trajectory "
                  "diagnostics:", file=stream)
            for f in figures.values():
                print(f"  {'figures/' + f['file']:<36} {f['summary']}", file=stream)

    elapsed = time.perf_counter() - wall
    # Files.
    data = {
        "command": f"taut reproduce{flag}",
        "date": info["date"],
        "elapsed_s": elapsed,
        "machine": info["machine"],
        "versions": info["versions"],
        "paper": {"machine": PAPER_MACHINE, "table1": PAPER_TABLE1, "table2": PAPER_TABLE2},
        "robot": {"name": robot.name, "source": robot.source, "anchors": robot.anchors, "attachments": robot.attachments,
                  "t_min": robot.t_min, "t_max": robot.t_max, "orientation_zyx_deg": EULER_DEG,
                  "pairing": "straight: cable i joins the frame vertex and the platform vertex in the same octant"},
        "wrench_convention": WRENCH_NOTE,
        "plan": plan.__dict__,
        "rows": [{"table": r.table, "row": r.row, "label": r.label, "problems": r.size,
                  "paper_proposed_s": r.paper_proposed_s, "paper_simplex_s": r.paper_simplex_s} for r in rows],
        "methods": [{"key": m.key, "label": m.label, "language": m.language, "stage": m.stage, "note": m.note,
                     "pooled": m.pooled, "per_row": m.per_row} for m in ms],
        "batch": batch,
        "targets": targets,
        "agreement": {"rows": agree, "max_objective_difference": worst, "failures": failures, "tolerance": tol,
                      "verdict": verdict},
        "skipped": [{"what": a, "reason": b} for a, b in info["skipped"]],
        "cpp_benchmark": bench,
        "trajectories": trajectories,
        "callgrind": callgrind,
        "workspace": workspace_run,
        "plot": plot_file,
        "figures": {k: {kk: v for kk, v in f.items() if kk != "path"} for k, f in figures.items()},
    }
    (out / "results.json").write_text(json.dumps(_jsonable(data), indent=1, ensure_ascii=False) + "\n")
    with open(out / "per_solve.csv", "w") as f:
        f.write("table,row,method,language,stage,problems_timed,median_ns,p99_ns,worst_ns,mean_ns,"
                "total_for_grid_s,max_objective_difference_N,failures\n")
        for m in ms:
            for (t, rr), pr in m.per_row.items():
                s = pr["stats"]
                f.write(f"{t},{rr},{m.label},{m.language},{m.stage},{pr['timed']},{s['median_ns']:.1f},{s['p99_ns']:.1f},"
                        f"{s['worst_ns']:.1f},{s['mean_ns']:.1f},{pr['total_s']:.6g},{pr['max_diff']:.3g},{pr['failures']}\n")
    with open(out / "objectives.csv", "w") as f:
        cols = [k for k in rows[0].results if k.startswith("taut-python:")]
        peer_cols = [k for k in rows[0].results if k.startswith("peer-python:")]
        f.write("table,row,index,x,y,z,w1,w2,w3,w4,w5,w6," + ",".join(c.split(":")[1] for c in cols + peer_cols) + "\n")
        for r in rows:
            series = [r.results[c]["objective_all"] for c in cols] + [r.results[c]["objective"] for c in peer_cols]
            for i in range(r.size):
                vals = ",".join("" if np.isnan(s[i]) else f"{s[i]:.12g}" for s in series)
                p, w = r.positions[i], r.wrenches[i]
                f.write(f"{r.table},{r.row},{i},{p[0]:.2f},{p[1]:.2f},{p[2]:.2f},"
                        + ",".join(f"{v:g}" for v in w) + f",{vals}\n")
    summary = [
        "# taut reproduce: Ouyang & Shang (2016), Tables 1 and 2",
        "",
        f"- command: `taut reproduce{flag}` ({elapsed:.0f} s)",
        f"- date: {info['date']}",
        f"- machine: {m_['cpu']}, {m_['cores']} cores, {m_['memory']}, {m_['os']}, Python {m_['python']}"
        + (f"; load average {load[0]:g} at start" if load else ""),
        "- versions: " + ", ".join(f"{k} {v}" for k, v in info["versions"].items() if v),
        "- C++ benchmark: " + (f"taut_bench built with {bench['build'].strip()}; timer overhead "
                               f"{bench['timer_overhead_ns']:.0f} ns, included in every figure" if bench else "not run"),
        f"- robot: {robot.name} ({robot.source}), straight pairing, limits {robot.t_min.min():g}–{robot.t_max.max():g} N, "
        "(α, β, γ) = (2°, 3°, 1°)",
        f"- wrench: {WRENCH_NOTE}",
        f"- paper: {PAPER_MACHINE}",
        f"- agreement: {verdict} (largest difference {worst:.1e} N)",
        "",
    ] + md
    if info["skipped"]:
        summary += ["### Skipped", ""] + [f"- {a}: {b}" for a, b in info["skipped"]] + [""]
    if plot_file:
        summary += [f"![time per solve by method]({plot_file})", ""]
    if figures:
        summary += ["## The paper's figures", ""] + [f"- [{f['file']}](figures/{f['file']}): {f['summary']}"
                                                    for f in figures.values()] + [""]
    (out / "summary.md").write_text("\n".join(summary))
    if info["skipped"]:
        print("Skipped: " + "; ".join(f"{a} ({b})" for a, b in info["skipped"]), file=stream)
    print(f"Results in {out}/ (summary.md, results.json, per_solve.csv, objectives.csv"
          + (", per_solve_time.png" if plot_file else "") + (", figures/" if figures else "")
          + f"); {elapsed:.1f} s in all.", file=stream)
    return data
