"""The ``taut`` command.

    taut solve      tensions for one pose of a robot (default: the paper's robot)
    taut workspace  where the robot holds its loads: wrench-feasible (and wrench-closure) positions
    taut robots     the shipped robot models, with their pulleys and provenance
    taut import     a CASPR or WireX model as a taut robot file
    taut methods    the solver methods
    taut reproduce  the paper's Tables 1 and 2, timed against other solvers
    taut trajectory tensions along a trajectory read from a CSV file, with a continuity check
                    (--html: an interactive view of it)
    taut plot-polygon  one pose's feasible polygon (two redundant cables) as an image
    taut show       a picture of the robot at one pose, cables coloured by tension
    taut study      a design study: a robot family swept over many designs (on Dask), to Parquet
    taut --version

Exit codes: 0 success, 1 the problem has no solution (a status such as INFEASIBLE), 2 an error in
the command or its input (one line on stderr, no traceback), or a picture asked for whose optional
dependency is missing (the line says how to install it).

Numbering: in the command's text, tables and CSV columns cables are numbered from 1 (cable 1, t1 …
tm), as in the figures; Python's arrays and indices (``Result.free_cables``, ``prefer_free_cables``,
robot files' lists) count from 0. Samples of a trajectory are numbered from 0 in both, as the
``sample`` column of its CSV.
"""

from __future__ import annotations

import argparse
import json
import math
import re
import sys
from pathlib import Path

import numpy as np

from . import __version__
from ._extras import MissingExtra, require
from .solver import Status, methods, solve

DEFAULT_ROBOT = "ouyang-shang-2016"


class CommandError(Exception):
    """A mistake in the command line, reported as one line."""


def _warn(args, text: str) -> None:
    """One line on stderr for an input that is probably not what was meant; the command goes on.
    Kept until _emit_warnings, once the input has passed every check (an error is one line)."""
    args.warnings.append(f"taut {args.command}: warning: {text}")


def _emit_warnings(args) -> None:
    for line in args.warnings:
        print(line, file=sys.stderr)
    args.warnings.clear()


def _looks_like_degrees(values) -> bool:
    """Angles given in radians that read like degrees: more than a full turn, or all whole numbers
    with one of at least 1 (2 3 1 rad is 115°, 172°, 57°)."""
    a = np.abs(np.asarray(values, dtype=float))
    return bool(a.size) and (bool(np.any(a > 2 * math.pi)) or (bool(np.all(a == np.round(a))) and bool(np.any(a >= 1))))


def _check_angles(args, values, flag: str = "--orientation") -> None:
    if values is None or args.degrees or not _looks_like_degrees(values):
        return
    shown = np.asarray(values, dtype=float).reshape(-1)[:6]
    as_degrees = ", ".join(f"{math.degrees(v):.0f}°" for v in shown)
    _warn(args, f"{flag} {' '.join(f'{v:g}' for v in shown)} is read in radians ({as_degrees}); "
                f"add --degrees if these are degrees")


def _frame_box(robot):
    """The box of the frame anchors, (lower, upper), unbounded along an axis where the anchors
    spread less than a tenth of their largest spread (a suspended robot's anchors, all at about the
    ceiling's height, as CAROCA's and COGIRO's): the platform works below them, so that axis bounds
    nothing."""
    anchors = robot.anchors
    lower, upper = anchors.min(axis=0), anchors.max(axis=0)
    slack = 1e-9 * max(1.0, float(np.max(np.abs(anchors))))
    flat = upper - lower <= 0.1 * np.max(upper - lower) + slack
    return np.where(flat, -np.inf, lower - slack), np.where(flat, np.inf, upper + slack)


def _outside_frame(robot, positions) -> np.ndarray:
    """(k,) bool: the positions outside the box of the frame anchors."""
    lower, upper = _frame_box(robot)
    positions = np.atleast_2d(np.asarray(positions, dtype=float))
    return np.any((positions < lower) | (positions > upper), axis=1)


def _box_text(robot) -> str:
    lower, upper = robot.anchors.min(axis=0), robot.anchors.max(axis=0)
    bounded = np.isfinite(_frame_box(robot)[0])
    return " × ".join(f"[{lo:g}, {hi:g}]" if b else "(any)" for lo, hi, b in zip(lower, upper, bounded)) + " m"


def _check_output(path, flag: str) -> None:
    """A file the command will write: its folder must exist, checked before any work."""
    if path is None or str(path) == "-":
        return
    folder = Path(path).parent
    if not folder.is_dir():
        raise CommandError(f"{flag} {str(path)!r}: the folder {str(folder)!r} does not exist")


def _check_position(args, robot, position) -> None:
    if _outside_frame(robot, position).any():
        _warn(args, f"--position {' '.join(f'{v:g}' for v in position)} lies outside the frame of {robot.name} "
                    f"(the box of its anchors, {_box_text(robot)})")


def _check_html(args) -> None:
    """--html FILE: an .html name, and plotly present, checked before any work."""
    if args.html is None:
        return
    if Path(args.html).suffix.lower() not in (".html", ".htm"):
        raise CommandError(f"--html {args.html!r}: the file name must end in .html")
    _check_output(args.html, "--html")
    require("plotly", f"--html {args.html}")


def _picture(args, flag: str, path) -> Path:
    """The checked file name of a picture the command will draw, and matplotlib present: checked
    before any work, so that nothing computed is lost."""
    from .figures import check_image_path

    try:
        path = check_image_path(path, flag)
    except ValueError as exc:
        raise CommandError(str(exc)) from None
    require("matplotlib", f"{flag} {path}")
    return path


def _check_method(args) -> None:
    names = [m["name"] for m in methods()]
    if args.method not in names:
        raise CommandError(f"--method {args.method!r}: not a method; one of {', '.join(names)} (see `taut methods`)")


def _load_robot(spec: str, flag: str = "--robot"):
    from .robot import Robot, model_path, shipped_models

    if spec in shipped_models():
        return Robot.load(model_path(spec))
    path = Path(spec)
    if not path.exists():
        raise CommandError(f"{flag} {spec!r}: no such file, and not a shipped model ({', '.join(shipped_models())})")
    return Robot.load(path)


def _orientation(robot, values, degrees: bool):
    """The orientation argument of Robot.structure_matrix from the command line's angles."""
    from .kinematics import rotation_zyx

    kind = robot.kind
    if values is None:
        return None
    angles = [math.radians(v) if degrees else v for v in values]
    if kind == "spatial":
        if len(angles) != 3:
            raise CommandError(f"--orientation takes 3 Z-Y-X Euler angles (alpha beta gamma) for a spatial robot, got {len(angles)}")
        return rotation_zyx(*angles)
    if kind == "planar":
        if len(angles) != 1:
            raise CommandError(f"--orientation takes 1 angle for a planar robot, got {len(angles)}")
        return angles[0]
    raise CommandError(f"--orientation does not apply to a point-mass robot ({robot.name})")


def _wrench(robot, args, orientation):
    if args.wrench is None and args.force is None and args.moment is None and not (robot.mass is not None and args.gravity):
        _warn(args, "no --wrench, --force or --moment given (and no weight): solving for w = 0")
    if (orientation is None and args.wrench is None and args.gravity and robot.mass is not None
            and robot.kind in ("spatial", "planar") and np.any(robot.center_of_mass != 0.0)):
        raise CommandError(f"the centre of mass of {robot.name} is off its platform reference point, so the moment of "
                           f"its weight depends on the orientation: give --orientation, or --no-gravity")
    if args.wrench is not None:
        if args.force is not None or args.moment is not None:
            raise CommandError("give either --wrench or --force/--moment, not both")
        if len(args.wrench) != robot.n_dof:
            raise CommandError(f"--wrench needs {robot.n_dof} values for {robot.name}, got {len(args.wrench)}")
        return np.array(args.wrench, dtype=float)
    moment = args.moment
    if moment is not None and len(moment) == 1:
        moment = moment[0]
    return robot.wrench(force=args.force, moment=moment, gravity=args.gravity, orientation=orientation)


def _format_time(seconds: float) -> str:
    if seconds < 1e-6:
        return f"{seconds * 1e9:.0f} ns"
    if seconds < 1e-3:
        return f"{seconds * 1e6:.2f} µs"
    return f"{seconds * 1e3:.2f} ms"


def _cost_option(robot, cost):
    if cost is not None and len(cost) != robot.n_cables:
        raise CommandError(f"--cost needs {robot.n_cables} values for {robot.name}, got {len(cost)}")
    return cost


def _pose_problem(args):
    """The robot, position, orientation (as structure_matrix takes it), A, w and cost that the options
    of _add_pose_arguments give. Without --position the pose is the model's home pose (position and
    orientation), else the centre of the anchors; args.pose_notes says which, for the printout."""
    robot = _load_robot(args.robot)
    if hasattr(args, "method"):
        _check_method(args)
    position = args.position
    home = robot.home_position
    notes = {"position": "", "orientation": "the identity   (no --orientation)"}
    if position is None:
        position = list(np.mean(robot.anchors, axis=0) if home is None else home)
        notes["position"] = ("   (no --position: the model's home pose)" if home is not None else
                             "   (no --position: the centre of the frame anchors)")
    elif len(position) == robot.dim:
        _check_position(args, robot, position)
    _check_angles(args, args.orientation)
    orientation = _orientation(robot, args.orientation, args.degrees)
    if args.orientation is None and args.position is None and robot.home_orientation is not None:
        orientation = robot.home_orientation
        angles = np.atleast_1d(robot.home_angles)
        shown = [math.degrees(a) for a in angles] if args.degrees else list(angles)
        unit = "°" if args.degrees else " rad"
        notes["orientation"] = f"{', '.join(f'{v:g}' for v in shown)}{unit}   (no --orientation: the model's home pose)"
    args.pose_notes = notes
    A = robot.structure_matrix(position, orientation)
    w = _wrench(robot, args, orientation)
    return robot, position, orientation, A, w, _cost_option(robot, args.cost)


def _cmd_solve(args) -> int:
    robot, position, orientation, A, w, cost = _pose_problem(args)
    _emit_warnings(args)
    result = solve(A, w, robot.t_min, robot.t_max, cost=cost, method=args.method)
    if args.json:
        out = {
            "robot": robot.name,
            "position": [float(v) for v in position],
            "orientation": (list(args.orientation) if args.orientation is not None else
                            None if orientation is None else
                            [math.degrees(a) if args.degrees else float(a) for a in np.atleast_1d(robot.home_angles)]),
            "orientation_unit": "deg" if args.degrees else "rad",
            "wrench": [float(v) for v in w],
            "method": result.method,
            "status": result.status.name,
            "message": result.message,
            "ok": result.ok,
            "tensions": [float(t) for t in result.tensions] if result.ok else None,
            "objective": float(result.objective) if result.ok else None,
            "residual": float(result.residual) if result.ok else None,
            "solve_time": result.solve_time,
            "free_cable_numbers": [int(c) + 1 for c in result.free_cables if c >= 0],  # from 1, as in the text
            "certificate": None if result.certificate is None else [float(v) for v in result.certificate],
        }
        print(json.dumps(out, indent=2))
    else:
        unit = "°" if args.degrees else " rad"
        print(f"taut {__version__} · {robot.name} ({robot.kind}, {robot.n_dof} DOF, {robot.n_cables} cables)")
        print(f"position     {', '.join(f'{v:g}' for v in position)} m{args.pose_notes['position']}")
        if args.orientation is not None:
            print(f"orientation  {', '.join(f'{v:g}' for v in args.orientation)}{unit}")
        elif robot.kind != "point2" and robot.kind != "point3":
            print(f"orientation  {args.pose_notes['orientation']}")
        loaded = args.wrench is not None or args.force is not None or args.moment is not None
        source = "" if loaded else ("; no --wrench: the weight alone" if robot.mass is not None and args.gravity else "; no --wrench: w = 0")
        print(f"wrench w     {', '.join(f'{v:g}' for v in w)}   (the wrench the cables supply, w = −(F; M){source})")
        print(f"method       {result.method}")
        print(f"status       {result.status.name}: {result.message}")
        if result.certificate is not None:
            y = result.certificate
            g = A.T @ y
            reach = np.sort(np.stack([g * robot.t_min, g * robot.t_max]), axis=0).sum(axis=1)
            print(f"certificate  y = ({', '.join(f'{v:.6g}' for v in y)}): every T with A·T = w has (Aᵀy)·T = y·w = "
                  f"{float(y @ w):.6g}, which T within the limits cannot reach ({reach[0]:.6g} … {reach[1]:.6g})")
        if result.ok:
            print()
            print(" cable   tension [N]   limits [N]      (cables numbered from 1)")
            for i, t in enumerate(result.tensions):
                lo, hi = robot.t_min[i], robot.t_max[i]
                near = 1e-9 * (1.0 + abs(t))
                mark = "  at limit" if min(abs(t - lo), abs(t - hi)) <= near else ""
                print(f"  {i + 1:>4}  {t:12.6f}   {lo:g} – {hi:g}{mark}")
            print()
            label = "sum of tensions" if cost is None else "objective cᵀT"
            print(f"{label:<22}{result.objective:.9g} N")
            print(f"{'residual ‖A·T − w‖∞':<22}{result.residual:.2e}")
            print(f"{'solve time':<22}{_format_time(result.solve_time)}")
            if result.free_cables[0] >= 0:
                print(f"{'free cables':<22}{result.free_cables[0] + 1} and {result.free_cables[1] + 1} (the plane coordinates)")
    return 0 if result.ok else 1


def _pulley_summary(robot) -> str:
    if not robot.has_pulleys:
        return "none"
    radii = sorted({p["radius"] for p in robot.pulleys if p is not None})
    count = sum(p is not None for p in robot.pulleys)
    return f"{count} of {robot.n_cables}, radius " + "/".join(f"{r:g}" for r in radii) + " m"


def _cmd_robots(args) -> int:
    from .robot import Robot, model_path, shipped_models

    if args.draw is not None:
        robot = _load_robot(args.draw, "--draw")
        if robot.home_position is None:
            raise CommandError(f"--draw {args.draw!r}: the robot has no home_pose to draw it at")
        out = args.output or f"{robot.name}.png"
        if not str(out).lower().endswith(".png"):
            raise CommandError(f"-o {out!r}: the drawing is a PNG file")
        require("matplotlib", f"--draw {args.draw}")
        from .drawing import draw_robot

        draw_robot(robot, robot.home_position, robot.home_orientation, out)
        print(f"wrote {out}: {robot.name} at its home pose {robot.home_position.tolist()} m")
        return 0
    rows = []
    for name in shipped_models():
        robot = Robot.load(model_path(name))
        rows.append({"name": name, "kind": robot.kind, "dof": robot.n_dof, "cables": robot.n_cables,
                     "description": " ".join(robot.description.split()), "source": " ".join(robot.source.split()),
                     "pulleys": robot.pulleys, "pulley_summary": _pulley_summary(robot),
                     "provenance": robot.provenance})
    if args.json:
        print(json.dumps(rows, indent=2))
    else:
        width = max(len(r["name"]) for r in rows)
        for r in rows:
            summary = r["description"].split(":")[0]
            if len(summary) > 60:
                summary = summary[:59] + "…"
            print(f"{r['name']:<{width}}  {r['kind']:<8} {r['dof']} DOF {r['cables']:>2} cables  {summary}")
            if r["pulleys"] is not None:
                print(f"{'':<{width}}  pulleys: {r['pulley_summary']}")
            prov = r["provenance"]
            if prov is not None:
                where = prov.get("project", "")
                if prov.get("cable_set"):
                    where += f", cable set {prov['cable_set']}"
                files = prov.get("files", [])
                commits = prov.get("commits") or ([prov["commit"]] * len(files) if prov.get("commit") else [])
                print(f"{'':<{width}}  from {where}")
                for i, path in enumerate(files):
                    at = f" @ {commits[i][:12]}" if i < len(commits) else ""
                    print(f"{'':<{width}}    {path}{at}")
        print("\n`taut robots --json` gives each model's full description, source, pulleys and provenance.")
    return 0


def _cmd_import(args) -> int:
    from .importers import ModelImportError  # noqa: F401  (a ValueError: reported as one line by main)
    from .robot import Robot

    if args.format == "caspr":
        if len(args.files) != 2:
            raise CommandError("taut import caspr takes two files: BODIES.xml CABLES.xml")
        if args.t_min is not None or args.t_max is not None:
            raise CommandError("--t-min / --t-max apply to WireX models (CASPR files give their limits)")
        options = {"mass": args.mass, "inertia": args.inertia}
        if args.name:
            options["name"] = args.name
        robot = Robot.from_caspr(args.files[0], args.files[1], args.cable_set, **options)
    else:
        if len(args.files) != 1:
            raise CommandError("taut import wirex takes one file: ROBOT.wcrfx")
        if args.cable_set is not None:
            raise CommandError("--cable-set applies to CASPR models only")
        if not args.inertia:
            raise CommandError("--no-inertia applies to CASPR models (WireX files give no inertia)")
        robot = Robot.from_wirex(args.files[0], name=args.name, mass=args.mass, t_min=args.t_min, t_max=args.t_max)
    text = robot.to_yaml()
    if args.output in (None, "-"):
        sys.stdout.write(text)
    else:
        out = Path(args.output)
        if out.suffix.lower() not in (".yaml", ".yml"):
            raise CommandError(f"-o {args.output!r}: the robot file is written as YAML (.yaml or .yml)")
        out.write_text(text, encoding="utf-8")
        print(f"wrote {out} ({robot.kind}, {robot.n_dof} DOF, {robot.n_cables} cables"
              + (f", {_pulley_summary(robot)} pulleys" if robot.has_pulleys else "") + ")")
    return 0


def _cmd_methods(args) -> int:
    rows = methods()
    if args.json:
        print(json.dumps(rows, indent=2))
    else:
        for r in rows:
            exact = "exact" if r["exact"] else "not optimising"
            print(f"{r['name']:<22} {r['redundancy']:<8} {exact:<15} {r['description']}")
    return 0


def _workspace_grid(robot, args):
    from .workspace import Grid, frame_box

    dim = robot.dim
    if args.grid is None:  # the anchors' box, stretched to the home pose (suspended robots: below the anchors)
        lower, upper = frame_box(robot)
    else:
        if len(args.grid) != 2 * dim:
            raise CommandError(
                f"--grid takes {2 * dim} values for {robot.name} ({robot.kind}): "
                + " ".join(f"{a.upper()}0 {a.upper()}1" for a in "xyz"[:dim])
            )
        lower, upper = args.grid[0::2], args.grid[1::2]
    for flag, values in (("--step", args.step), ("--count", args.count)):
        if values is not None and len(values) not in (1, dim):
            raise CommandError(f"{flag} takes 1 value or {dim} (one per axis), got {len(values)}")
    if args.step is not None:
        return Grid.from_step(lower, upper, args.step)
    return Grid.from_count(lower, upper, args.count if args.count is not None else 21)


def _workspace_wrenches(robot, args):
    from .workspace import wrench_box

    n = robot.n_dof
    sets = []
    for values in args.wrench or []:
        if len(values) != n:
            raise CommandError(f"--wrench needs {n} values for {robot.name}, got {len(values)}")
        sets.append(np.array(values, dtype=float).reshape(1, n))
    if args.wrench_box is not None:
        if len(args.wrench_box) != 2 * n:
            raise CommandError(f"--wrench-box needs {2 * n} values for {robot.name}: {n} lower bounds, then {n} upper")
        sets.append(wrench_box(args.wrench_box[:n], args.wrench_box[n:]))
    return np.vstack(sets) if sets else None


def _cmd_workspace(args) -> int:
    from .workspace import WorkspaceTooLarge, byte_size, check_memory, memory_needed, plot_workspace, workspace

    robot = _load_robot(args.robot)
    _check_method(args)
    grid = _workspace_grid(robot, args)
    orientations = None
    if args.orientation:
        _check_angles(args, [v for values in args.orientation for v in values])
        found = [_orientation(robot, values, args.degrees) for values in args.orientation]
        orientations = np.array(found) if robot.kind == "spatial" else np.array(found, dtype=float)
    wrenches = _workspace_wrenches(robot, args)
    if args.diameter is not None and not args.interference:
        raise CommandError(f"--diameter {args.diameter:g} is the cables' diameter for --interference, which was not given")
    if args.diameter is not None and not (np.isfinite(args.diameter) and args.diameter >= 0):
        raise CommandError(f"--diameter {args.diameter:g}: the cables' diameter must be a non-negative length in m")
    if args.wrench is None and args.wrench_box is None and not (robot.mass is not None and args.gravity):
        _warn(args, "no --wrench or --wrench-box given (and no weight): the wrench set is w = 0")
    lower, upper = _frame_box(robot)
    if np.any(np.array(grid.lower) < lower) or np.any(np.array(grid.upper) > upper):
        _warn(args, f"the grid reaches outside the frame of {robot.name} (the box of its anchors, {_box_text(robot)})")
    if args.output is not None and Path(args.output).suffix not in (".npz", ".csv"):
        raise CommandError(f"--output {args.output!r}: the file name must end in .npz or .csv")
    _check_output(args.output, "--output")
    if args.plot is not None:
        _picture(args, "--plot", args.plot)
    _check_html(args)
    try:
        check_memory(grid.size, len(grid.count), args.margin, args.closure)
    except WorkspaceTooLarge as exc:
        raise CommandError(_too_large(args, grid, exc)) from None
    needed = memory_needed(grid.size, len(grid.count), args.margin, args.closure)
    if needed > 1 << 30:  # fits, but not a size to take without saying so
        _warn(args, f"{grid.size:,} positions: the results take {byte_size(needed)} of memory")
    accelerations = None
    if args.acceleration_box is not None:
        n = robot.n_dof
        if len(args.acceleration_box) != 2 * n:
            raise CommandError(f"--acceleration-box needs {2 * n} values for {robot.name} ({n} lower bounds, then {n} "
                               f"upper: the reference point's acceleration in m/s², then the angular one in rad/s²), "
                               f"got {len(args.acceleration_box)}")
        accelerations = (args.acceleration_box[:n], args.acceleration_box[n:])
        if robot.mass is None:  # as `taut trajectory` warns of a motion on a robot without a mass
            _warn(args, f"{robot.name} has no mass, so --acceleration-box adds no inertial wrench: the wrench set is "
                        f"the same without it (give a robot file with a mass, e.g. --robot ouyang-shang-2016-dynamic)")
    if args.threads is not None and args.threads < 1:
        raise CommandError(f"--threads {args.threads}: give at least 1 (or leave it out for every core)")
    _emit_warnings(args)
    result = workspace(robot, grid, orientations, wrenches, gravity=args.gravity, margin=args.margin, closure=args.closure,
                       method=args.method, threads=args.threads, progress=args.progress, accelerations=accelerations,
                       interference=args.interference, diameter=args.diameter or 0.0)
    free = result.interference_free  # None without --interference
    written = []
    if args.output is not None:
        written.append(str(result.save(args.output)))
    if args.plot is not None:
        written.append(str(plot_workspace(result, args.plot, robot=robot)))
    if args.html is not None:
        from .html import workspace_html

        written.append(str(workspace_html(result, args.html, robot=robot)))

    measure, unit = {3: ("volume", "m³"), 2: ("area", "m²"), 1: ("length", "m")}.get(grid.dimension, ("volume", ""))
    extent = grid.dimension > 0  # a grid of one point has no volume (NaN; null in the JSON)
    margin = None
    if result.margin is not None:
        held = result.margin[result.feasible & np.isfinite(result.margin)]
        margin = {"min": float(held.min()), "median": float(np.median(held)), "max": float(held.max())} if held.size else {}
    not_feasible = {k: v for k, v in result.status_counts().items() if k not in ("OPTIMAL", "FEASIBLE")}
    if args.json:
        out = {
            "robot": robot.name,
            "grid": {"lower": list(grid.lower), "upper": list(grid.upper), "count": list(grid.count),
                     "step": list(grid.step), "positions": grid.size},
            "orientations": len(result.rotations),
            "wrenches_per_orientation": int(result.wrenches.shape[1]),
            "gravity": bool(args.gravity and robot.mass is not None),
            "method": result.method,
            "feasible": int(result.feasible.sum()),
            "fraction": result.fraction,
            "volume": result.volume if extent else None,
            "volume_unit": unit,
            "not_feasible": not_feasible,
            "margin": margin,
            "closure": None if result.closure is None else int(result.closure.sum()),
            "closure_fraction": result.closure_fraction,
            "closure_volume": result.closure_volume if extent else None,
            "interference_free": None if free is None else int(free.sum()),
            "feasible_and_interference_free": None if free is None else int((free & result.feasible).sum()),
            "cable_diameter": None if free is None else result.interference.diameter,
            "elapsed": result.elapsed,
            "threads": result.threads,
            "poses_per_second": result.poses_per_second,
            "written": written,
        }
        print(json.dumps(out, indent=2))
        return 0
    axes = ", ".join(f"{a} {lo:g} … {hi:g}" for a, lo, hi in zip("xyz", grid.lower, grid.upper))
    counts = " × ".join(str(c) for c in grid.count)
    steps = ", ".join(f"{s:g}" for s in (grid.step[:1] if len(set(grid.step)) == 1 else grid.step))
    print(f"taut {__version__} · workspace of {robot.name} ({robot.kind}, {robot.n_dof} DOF, {robot.n_cables} cables)")
    print(f"grid             {axes} m; {counts} = {grid.size:,} positions, step {steps} m")
    if args.orientation:
        unit_angle = "°" if args.degrees else " rad"
        listed = "; ".join(", ".join(f"{v:g}" for v in values) + unit_angle for values in args.orientation[:4])
        more = f"; … ({len(args.orientation)} in all)" if len(args.orientation) > 4 else ""
        print(f"orientations     {listed}{more}")
    else:
        print("orientations     the identity   (no --orientation)")
    if robot.mass is None or not args.gravity:
        weight = "no gravity" if robot.mass is not None else "no mass, so no gravity"
    else:
        weight = f"plus the weight of {robot.mass:g} kg"
    if args.acceleration_box is not None:
        weight += (", plus the inertial wrench of each vertex of the acceleration box" if robot.mass is not None else
                   "; the acceleration box adds nothing")
    print(f"wrenches         {result.wrenches.shape[1]} per orientation (w as given, {weight})")
    print(f"method           {result.method}")
    print(f"wrench-feasible  {int(result.feasible.sum()):,} positions ({100 * result.fraction:.2f} %), "
          f"{measure} {result.volume:.6g} {unit}".rstrip())
    if not_feasible:
        why = {"INVALID_INPUT": " (a cable of zero length: the position is on an anchor)", "NOT_RUN": " (not checked)"}
        print("not feasible     " + ", ".join(f"{k} {v:,}{why.get(k, '')}" for k, v in not_feasible.items()))
    if margin:
        print(f"margin           {margin['min']:.4g} … {margin['max']:.4g} N over the feasible positions "
              f"(median {margin['median']:.4g} N)")
    if result.closure is not None:
        print(f"wrench-closure   {int(result.closure.sum()):,} positions ({100 * result.closure_fraction:.2f} %), "
              f"{measure} {result.closure_volume:.6g} {unit}".rstrip())
    if free is not None:
        usable = free & result.feasible
        print(f"interference     none at {int(free.sum()):,} positions ({100 * free.mean():.2f} %), cable diameter "
              f"{1000 * result.interference.diameter:g} mm; wrench-feasible and free of it: {int(usable.sum()):,} "
              f"({100 * usable.mean():.2f} %)")
    print(f"time             {result.elapsed:.3f} s on {result.threads} thread{'s' if result.threads > 1 else ''}, "
          f"{result.poses_per_second:,.0f} poses/s")
    if written:
        print(f"wrote            {', '.join(written)}")
    return 0


def _too_large(args, grid, exc) -> str:
    """The refusal of a sweep too large for memory, with the options that make it fit."""
    from .workspace import byte_size

    dims = len(grid.count)
    per_axis = max(2, int(exc.fits ** (1.0 / dims)))
    options = [f"--count {per_axis} fits"]
    if args.margin:
        options.append("--no-margin keeps less per position")
    return (f"the grid has {' × '.join(map(str, grid.count))} = {grid.size:,} positions, whose results would take "
            f"{byte_size(exc.needed)}, more than half the {byte_size(exc.available)} of memory free; "
            + "; ".join(options) + " (or split --grid into parts)")


def _cmd_reproduce(args) -> int:
    from .reproduce import run

    mode = "quick" if args.quick else ("full" if args.full else "default")
    run(mode, out_dir=args.out, cpp=args.cpp, peers=args.peers, bench_path=args.bench, plot=args.plot,
        progress=args.progress)
    return 0


def _cmd_plot_polygon(args) -> int:
    from .figures import plot_polygon
    from .polygon import feasible_polygon

    out = _picture(args, "--output", args.output)
    robot, position, _, A, w, cost = _pose_problem(args)
    if robot.n_cables != robot.n_dof + 2:
        raise CommandError(f"{robot.name} has {robot.n_cables} cables for {robot.n_dof} DOF: the feasible polygon "
                           f"needs two redundant cables (m = n + 2)")
    poly = feasible_polygon(A, w, robot.t_min, robot.t_max)
    _emit_warnings(args)
    plot_polygon(A, w, robot.t_min, robot.t_max, out, cost=cost,
                 title=f"{robot.name} at ({', '.join(f'{v:g}' for v in position)}) m")
    print(f"feasible set: {poly.kind.name.lower()}, {len(poly.vertices_xy)} vertices, area {poly.area:.6g} N², "
          f"free cables {poly.free_cables[0] + 1} and {poly.free_cables[1] + 1}")
    print(f"written to {out}")
    return 0 if not poly.empty else 1


def _cmd_show(args) -> int:
    from .figures import plot_robot

    if args.robot_name is not None:
        if args.robot != DEFAULT_ROBOT:
            raise CommandError(f"give the robot once: {args.robot_name!r} or --robot {args.robot!r}")
        args.robot = args.robot_name
    out = _picture(args, "--output", args.output)
    robot, position, orientation, A, w, cost = _pose_problem(args)
    _emit_warnings(args)
    result = solve(A, w, robot.t_min, robot.t_max, cost=cost, method=args.method)
    plot_robot(robot, (np.asarray(position, dtype=float), orientation), result.tensions if result.ok else None,
               wrench=w, ax=out, status=f"{result.status.name} ({result.method})")
    print(f"{robot.name} at ({', '.join(f'{v:g}' for v in position)}) m: {result.status.name} ({result.method})"
          + (f", tensions {float(np.min(result.tensions)):.4g} … {float(np.max(result.tensions)):.4g} N" if result.ok else
             ": the cables are drawn grey, without tensions"))
    print(f"written to {out}")
    return 0 if result.ok else 1


# Columns of a trajectory CSV, by robot kind: position, optional orientation, then w1 … wn.
_POSITION_COLUMNS = {"spatial": ["x", "y", "z"], "planar": ["x", "y"], "point2": ["x", "y"], "point3": ["x", "y", "z"]}
_ORIENTATION_COLUMNS = {"spatial": ["alpha", "beta", "gamma"], "planar": ["theta"], "point2": [], "point3": []}


def _csv_table(path: Path) -> list[list[str]]:
    """The rows of a CSV file without its blank and comment (#) rows, the header first (stripped), a
    UTF-8 byte-order mark dropped; a column named twice is an error (which one would count?)."""
    import csv

    with open(path, newline="", encoding="utf-8-sig") as f:
        rows = [r for r in csv.reader(f) if r and any(c.strip() for c in r) and not r[0].lstrip().startswith("#")]
    if rows:
        rows[0] = [c.strip() for c in rows[0]]
        twice = sorted({c for c in rows[0] if rows[0].count(c) > 1})
        if twice:
            raise CommandError(f"{path}: column(s) {', '.join(map(repr, twice))} given more than once")
    return rows


def _read_trajectory_csv(path: Path, robot, degrees: bool, args=None):
    """positions (k, dim), orientations (per Robot.structure_matrices) and wrenches (k, n) from a CSV."""
    from .kinematics import rotation_zyx

    kind, n = robot.kind, robot.n_dof
    pos_cols, ori_cols = _POSITION_COLUMNS[kind], _ORIENTATION_COLUMNS[kind]
    w_cols = [f"w{i + 1}" for i in range(n)]
    rows = _csv_table(path)
    if not rows:
        raise CommandError(f"{path}: empty file (expected a header row: {','.join(pos_cols + ori_cols + w_cols)})")
    header = rows[0]
    known = set(pos_cols + ori_cols + w_cols)
    for c in header:
        if c not in known:
            raise CommandError(f"{path}: unknown column {c!r}; a {kind} robot takes {', '.join(pos_cols + ori_cols + w_cols)}"
                               + (" (orientation columns optional)" if ori_cols else ""))
    missing = [c for c in pos_cols + w_cols if c not in header]
    if missing:
        raise CommandError(f"{path}: missing column(s) {', '.join(missing)}")
    has_ori = [c in header for c in ori_cols]
    if any(has_ori) and not all(has_ori):
        raise CommandError(f"{path}: give all of the orientation columns {', '.join(ori_cols)} or none")
    data = np.empty((len(rows) - 1, len(header)))
    for r, row in enumerate(rows[1:], start=2):
        if len(row) != len(header):
            raise CommandError(f"{path}, line {r}: {len(row)} values for {len(header)} columns")
        for c, cell in enumerate(row):
            try:
                data[r - 2, c] = float(cell)
            except ValueError:
                raise CommandError(f"{path}, line {r}, column {header[c]!r}: {cell.strip()!r} is not a number") from None
    if not np.isfinite(data).all():
        r, c = np.argwhere(~np.isfinite(data))[0]
        raise CommandError(f"{path}, line {r + 2}, column {header[c]!r}: values must be finite")
    if data.shape[0] == 0:
        raise CommandError(f"{path}: no samples after the header")
    col = {c: data[:, header.index(c)] for c in header}
    positions = np.stack([col[c] for c in pos_cols], axis=1)
    wrenches = np.stack([col[c] for c in w_cols], axis=1)
    orientations = None
    if ori_cols and all(has_ori):
        angles = np.stack([col[c] for c in ori_cols], axis=1)
        if args is not None:
            _check_angles(args, angles, f"the {'/'.join(ori_cols)} columns")
        if degrees:
            angles = np.radians(angles)
        orientations = np.array([rotation_zyx(*a) for a in angles]) if kind == "spatial" else angles[:, 0]
    return positions, orientations, wrenches


def _trajectory_input(src: Path, robot, args):
    """positions, orientations and wrenches of `taut trajectory`'s input: a CSV of samples with their
    wrenches, a CSV of waypoints (a t column, no w columns) made into a spline, or a CASPR
    trajectory (*_trajectories.xml, .traj); the last two get w from the motion (the platform's
    weight and inertia: a robot without a mass gets w = 0, and a warning)."""
    motion = None
    if src.suffix.lower() in (".xml", ".traj"):
        from .importers.caspr_trajectories import read_caspr_motion

        for flag, given in (("--spline", args.spline), ("--step", args.step is not None)):
            if given:  # the file says how it is interpolated and sampled
                raise CommandError(f"{flag} applies to waypoints (a t column); a CASPR trajectory gives its own "
                                   f"spline and time_step (a .traj file, its samples)")
        motion = read_caspr_motion(src, robot.kind, args.caspr_trajectory)
    elif args.caspr_trajectory is not None:
        raise CommandError("--caspr-trajectory applies to a CASPR *_trajectories.xml file")
    else:
        rows = _csv_table(src)
        if rows and "t" in rows[0]:
            motion = _waypoint_motion(src, rows, robot, args)
    if motion is None:
        for flag, given in (("--spline", args.spline), ("--step", args.step is not None),
                            ("--quasi-static", args.quasi_static)):
            if given:
                raise CommandError(f"{flag} applies to waypoints (a t column) or a CASPR trajectory, not to samples "
                                   f"with their wrenches")
        return (*_read_trajectory_csv(src, robot, args.degrees, args), None)
    if robot.mass is None:
        _warn(args, f"{robot.name} has no mass, so the wrench this motion needs is w = 0 at every sample "
                    f"(give a robot file with a mass, e.g. --robot ouyang-shang-2016-dynamic)")
    return (motion.positions, motion.orientations, motion.wrenches(robot, dynamic=not args.quasi_static),
            motion.times)


def _waypoint_motion(src: Path, rows: list[list[str]], robot, args):
    """The Motion of a waypoint CSV (its rows by _csv_table): t, the position and (optionally) the
    orientation columns."""
    from .motion import Spline

    kind = robot.kind
    pos_cols, ori_cols = _POSITION_COLUMNS[kind], _ORIENTATION_COLUMNS[kind]
    names = rows[0]
    values = np.empty((len(rows) - 1, len(names)))
    for r, row in enumerate(rows[1:]):
        if len(row) != len(names):
            raise CommandError(f"{src}: waypoint {r}: {len(row)} values for {len(names)} columns")
        for c, cell in enumerate(row):
            try:
                values[r, c] = float(cell)
            except ValueError:
                raise CommandError(f"{src}: waypoint {r}, column {names[c]!r}: {cell.strip()!r} is not a number") from None
    data = {c: values[:, i] for i, c in enumerate(names)}
    for c in names:
        if c not in ["t"] + pos_cols + ori_cols:
            raise CommandError(f"{src}: unknown column {c!r} in a waypoint file; a {kind} robot takes "
                               f"t,{','.join(pos_cols + ori_cols)} (orientation columns optional)")
    missing = [c for c in pos_cols if c not in names]
    if missing:
        raise CommandError(f"{src}: missing column(s) {', '.join(missing)}")
    if any(c in names for c in ori_cols) and not all(c in names for c in ori_cols):
        raise CommandError(f"{src}: give all of the orientation columns {', '.join(ori_cols)} or none")
    columns = [data["t"]] + [data[c] for c in pos_cols]
    angles = [data[c] if c in names else np.zeros(values.shape[0]) for c in ori_cols]
    if args.degrees:
        angles = [np.radians(a) for a in angles]
    values = np.column_stack(columns + angles)
    if not np.isfinite(values).all():
        raise CommandError(f"{src}: every waypoint value must be a finite number")
    step = 0.01 if args.step is None else args.step
    if not step > 0:
        raise CommandError(f"--step {step:g}: the time between samples must be positive (s)")
    try:
        spline = Spline.through(kind, values[:, 0], values[:, 1:], args.spline or "cubic")
        return spline.sample(step=step)
    except ValueError as e:  # the waypoints' times (too few, not increasing) or too many samples
        raise CommandError(f"{src}: {e}") from None


def _json_flat_lists(obj: dict) -> str:
    """Indented JSON with each innermost list on one line (lists of samples can be long)."""

    return re.sub(r"\[[^\[\]{}]*\]", lambda m: json.dumps(json.loads(m.group(0))), json.dumps(obj, indent=2))


def _cmd_trajectory(args) -> int:
    from .trajectory import solve_trajectory

    robot = _load_robot(args.robot)
    _check_method(args)
    src = Path(args.input)
    if not src.is_file():
        raise CommandError(f"{src}: no such file")
    to_stdout = args.output == "-"
    if to_stdout and args.json:
        raise CommandError("--json and -o - would both write to stdout: give -o FILE for the tensions, or leave out --json")
    _check_output(args.output, "--output")
    _check_html(args)
    positions, orientations, wrenches, times = _trajectory_input(src, robot, args)
    outside = np.flatnonzero(_outside_frame(robot, positions))
    if outside.size:
        _warn(args, f"{outside.size} sample(s) lie outside the frame of {robot.name} (the box of its anchors, "
                    f"{_box_text(robot)}): samples {', '.join(map(str, outside[:8]))}" + (", …" if outside.size > 8 else ""))
    for name, values in (("--weights", args.weights), ("--t-ref", args.t_ref)):
        if values is not None and len(values) != robot.n_cables:
            raise CommandError(f"{name} needs {robot.n_cables} values for {robot.name}, got {len(values)}")
    if args.wrench_weights is not None and len(args.wrench_weights) != robot.n_dof:
        raise CommandError(f"--wrench-weights needs {robot.n_dof} values for {robot.name}, got {len(args.wrench_weights)}")
    cost = _cost_option(robot, args.cost)
    if args.max_rate is not None and not args.max_rate > 0:
        raise CommandError(f"--max-rate {args.max_rate:g}: the largest tension change per sample must be positive (N)")
    _emit_warnings(args)
    res = solve_trajectory(robot, positions, orientations, wrenches, method=args.method, t_ref=args.t_ref,
                           weights=args.weights, cost=cost, max_rate=args.max_rate,
                           on_infeasible=args.on_infeasible, wrench_weights=args.wrench_weights)
    m = robot.n_cables
    out = None if to_stdout else Path(args.output or src.with_name(src.stem + "-tensions.csv"))
    errors = res.wrench_error is not None  # relax or hold: A·T − w columns
    lines = ["sample," + ("time," if times is not None else "") + "status,"
             + ",".join(f"t{j + 1}" for j in range(m)) + ",margin,rate_exceeded"
             + "".join(f",e{i + 1}" for i in range(robot.n_dof) if errors)]
    for s in range(len(res)):
        status = Status(int(res.status[s])).name
        time = f"{times[s]:.10g}," if times is not None else ""
        values = ",".join("" if not np.isfinite(t) else f"{t:.10g}" for t in res.tensions[s])
        margin = "" if not np.isfinite(res.margin[s]) else f"{res.margin[s]:.10g}"
        error = "".join("," if not np.isfinite(e) else f",{e:.10g}" for e in res.wrench_error[s]) if errors else ""
        lines.append(f"{s},{time}{status},{values},{margin},{int(res.rate_exceeded[s])}{error}")
    text = "\n".join(lines) + "\n"
    if to_stdout:
        sys.stdout.write(text)
    else:
        out.write_text(text)
    if args.html is not None:
        from .html import trajectory_html

        trajectory_html(robot, positions, orientations, res, args.html,
                        **({} if times is None else {"x": times, "xlabel": "time [s]"}))
    report = sys.stderr if to_stdout else sys.stdout
    c = res.continuity
    ok = int(res.ok.sum())
    if args.json:
        print(_json_flat_lists({
            "robot": robot.name, "method": res.method, "samples": len(res), "solved": ok,
            "failed": [int(i) for i in np.flatnonzero(~res.ok)], "continuous": c.continuous if c.judged else None,
            "max_step": None if c.max_step_at < 0 else c.max_step, "max_step_at": c.max_step_at,
            "max_score": None if c.max_score_at < 0 else c.max_score, "jumps": [int(i) for i in c.jump_indices],
            "rate_exceeded": [int(i) for i in np.flatnonzero(res.rate_exceeded)],
            "relaxed": [int(i) for i in np.flatnonzero(res.status == Status.RELAXED)],
            "held": [int(i) for i in np.flatnonzero(res.status == Status.HELD)],
            "output": None if to_stdout else str(out), "html": args.html,
        }), file=report)
    else:
        print(f"taut {__version__} · {robot.name} · {len(res)} samples · method {res.method}", file=report)
        failed = np.flatnonzero(~res.ok)
        print(f"solved       {ok} of {len(res)}" + (f" (failed at samples {', '.join(map(str, failed[:8]))}"
                                                   + (", …" if failed.size > 8 else "") + ")" if failed.size else ""),
              file=report)
        for status, word in ((Status.RELAXED, "relaxed"), (Status.HELD, "held")):
            at = np.flatnonzero(res.status == status)
            if at.size:
                print(f"{word:<12} {at.size} sample(s), the wrench not met: samples {', '.join(map(str, at[:8]))}"
                      + (", …" if at.size > 8 else "") + " (columns e1 … en: A·T − w)", file=report)
        print(f"continuity   {c.summary()}", file=report)
        if args.max_rate is not None:
            over = np.flatnonzero(res.rate_exceeded)
            print(f"max rate     {args.max_rate:g} N per sample: " + (
                "kept at every step" if not over.size else
                f"not feasible at samples {', '.join(map(str, over[:8]))}" + (", …" if over.size > 8 else "")
                + " (solved there without it)"), file=report)
        if not to_stdout:
            print(f"tensions     written to {out}", file=report)
        if args.html is not None:
            print(f"view         written to {args.html} (open it in a browser)", file=report)
    return 0 if ok == len(res) else 1


def _cmd_study(args) -> int:
    from .study import METRICS, StudyError, load_study, plot_study, study

    for module in ("pandas", "pyarrow", "distributed"):
        require(module, "taut study")
    try:
        spec = load_study(args.study)
    except (StudyError, OSError) as exc:
        raise CommandError(str(exc)) from None
    for flag, value, low in (("--count", args.count, 1), ("--batch-size", args.batch_size, 1),
                             ("--threads", args.threads, 1), ("--top", args.top, 0)):
        if value is not None and value < low:
            raise CommandError(f"{flag} {value}: give at least {low}")
    designs = spec["designs"]
    if args.designs is not None:
        designs = "grid" if args.designs == "grid" else {"sample": args.designs,
                                                         "count": 32 if args.count is None else args.count,
                                                         "seed": args.seed}
    elif args.count is not None or args.seed is not None:
        if not isinstance(designs, dict) or "sample" not in designs:
            raise CommandError("--count and --seed change a sample: give --designs random or lhs, or a study file "
                               "whose designs are a sample")
        designs = {**designs, **({"count": args.count} if args.count is not None else {}),
                   **({"seed": args.seed} if args.seed is not None else {})}
    summary = spec.get("summary") or {}
    optimum = designs.get("optimise") if isinstance(designs, dict) else None
    metric = summary.get("metric") or (optimum and (optimum.get("maximise") or "-" + str(optimum.get("minimise"))))
    metric = metric or "feasible_volume"
    column = metric.lstrip("-")
    if column not in METRICS:
        raise CommandError(f"summary.metric = {metric!r}: not a metric; the metrics are {', '.join(METRICS)}")
    pareto = summary.get("pareto")  # (checked by load_study)
    out = Path(args.out)
    if args.plot:
        _picture(args, "figures", out / "study-parameters.png")
    client = args.scheduler  # connected (and checked) by study() before any work
    table = study(spec["family"], designs, spec["evaluation"], client=client, out=out, resume=args.resume,
                  batch_size=spec.get("batch_size") if args.batch_size is None else args.batch_size,
                  threads=spec.get("threads") if args.threads is None else args.threads,
                  progress=args.progress)
    written = [str(out / "results.parquet")]
    info = table.attrs["taut.study"]
    kept = None
    if optimum:  # the designs that keep every constraint
        from .study import kept_constraints

        kept = kept_constraints(table, spec["family"], optimum)
    valid = table[table["valid"] if kept is None else kept]
    if args.plot:
        written += [str(p) for p in plot_study(table, out, column, tuple(pareto) if pareto else None, kept)]
    ranked = valid.sort_values(column, ascending=metric.startswith("-"), na_position="last").head(args.top)
    names = spec["family"].names
    if args.json:
        print(json.dumps({"study": spec["name"], "designs": len(table), "valid": int(table["valid"].sum()),
                          "seconds": float(table["seconds"].sum()), "metric": metric,
                          "best": json.loads(ranked[["design", *names, *METRICS]].to_json(orient="records")),
                          "optimum": info.get("optimum"), "written": written}, indent=2))
        return 0
    print(f"taut {__version__} · study {spec['name']}: {spec['family'].name}, {len(table):,} designs "
          f"({', '.join(names)}), {info['engine']}")
    invalid = table[~table["valid"]]
    kept_text = "" if kept is None else f" ({int(kept.sum()):,} keeping the constraints)"
    print(f"designs          {int(table['valid'].sum()):,} valid{kept_text}, {len(invalid):,} invalid"
          + (f" (design {int(invalid['design'].iloc[0])}: {invalid['reason'].iloc[0]})" if len(invalid) else ""))
    print(f"evaluation       {int(table['poses'].max()):,} poses per design, {table['seconds'].sum():.2f} s of "
          f"evaluation in all")
    if info.get("optimum"):
        best = info["optimum"]
        shown = ", ".join(f"{k} = {v:.4g}" for k, v in best["values"].items())
        value = table.loc[table["design"] == best["design"], column].iloc[0]  # (the summary's metric, not always the optimised one)
        print(f"optimum          design {best['design']}: {shown}; {column} {value:.4g}"
              f"{'' if best['feasible'] else ' (breaks a constraint: no design kept them all)'}")
    print(f"best by {metric}" + (" (keeping the constraints):" if optimum else ":"))
    shown_metrics = [m for m in METRICS if table[m].notna().any()]
    header = ["design", *names, *shown_metrics]
    lines = [[f"{int(r['design'])}"] + [f"{r[c]:.4g}" for c in header[1:]] for _, r in ranked.iterrows()]
    widths = [max(len(h), *(len(line[i]) for line in lines)) if lines else len(h) for i, h in enumerate(header)]
    print("  " + "  ".join(h.rjust(w) for h, w in zip(header, widths)))
    for line in lines:
        print("  " + "  ".join(v.rjust(w) for v, w in zip(line, widths)))
    print(f"wrote            {', '.join(written)}")
    return 0


def _add_pose_arguments(p) -> None:
    """--robot and the options of one pose and its wrench, shared by solve and plot-polygon."""
    p.add_argument("--robot", default=DEFAULT_ROBOT, help=f"a shipped model name or a robot file (default {DEFAULT_ROBOT})")
    p.add_argument("--position", type=_finite, nargs="+", metavar="X",
                   help="platform position in m (default: the model's home pose, else the centre of the frame anchors)")
    p.add_argument("--orientation", type=_finite, nargs="+", metavar="ANGLE",
                   help="Z-Y-X Euler angles alpha beta gamma (spatial) or one angle (planar), radians unless --degrees")
    p.add_argument("--degrees", action="store_true", help="orientation angles in degrees")
    p.add_argument("--wrench", type=_finite, nargs="+", metavar="W", help="the wrench w the cables supply (n values), used as given")
    p.add_argument("--force", type=_finite, nargs="+", metavar="F", help="external force on the platform in N (w = −(F; M) − gravity)")
    p.add_argument("--moment", type=_finite, nargs="+", metavar="M", help="external moment in N·m")
    p.add_argument("--no-gravity", dest="gravity", action="store_false", help="leave the platform's weight out of w")
    p.add_argument("--cost", type=_finite, nargs="+", metavar="C", help="cost vector c of min cᵀT (default: all ones)")


def _finite(text: str) -> float:
    """A command-line number: finite (NaN and ±inf are refused by argparse, naming the option)."""
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r} is not a number") from None
    if not math.isfinite(value):
        raise argparse.ArgumentTypeError(f"{text} is not a finite number")
    return value


class _Parser(argparse.ArgumentParser):
    """argparse, but a value such as -5e-1 or -1E2 is a negative number, as -0.5 is, not an unknown
    option (argparse before Python 3.13 knows only -5 and -0.5 as numbers)."""

    def __init__(self, *args, **kwargs):
        super().__init__(*args, **kwargs)
        self._negative_number_matcher = re.compile(r"^-(\d+\.?\d*|\.\d+)([eE][-+]?\d+)?$")


def _parser() -> argparse.ArgumentParser:
    parser = _Parser(prog="taut", description="Exact, real-time cable tensions for cable-driven parallel robots.")
    parser.add_argument("--version", action="version", version=f"taut {__version__}")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND")

    p = sub.add_parser("solve", help="tensions for one pose", description="Tensions for one pose of a robot.")
    _add_pose_arguments(p)
    p.add_argument("--method", default="auto", help="solver method (see `taut methods`; default auto)")
    p.add_argument("--json", action="store_true", help="machine-readable output")
    p.set_defaults(func=_cmd_solve)

    p = sub.add_parser("workspace", help="wrench-feasible (and wrench-closure) positions on a grid",
                       description="Where the robot holds its loads: for every position of a grid, whether every "
                                   "orientation and every wrench of the set is feasible within the tension limits, "
                                   "and optionally whether the robot has wrench closure there.")
    p.add_argument("--robot", default=DEFAULT_ROBOT, help=f"a shipped model name or a robot file (default {DEFAULT_ROBOT})")
    p.add_argument("--grid", type=_finite, nargs="+", metavar="BOUND",
                   help="grid bounds X0 X1 Y0 Y1 [Z0 Z1] in m (default: the box of the frame anchors and the home position)")
    size = p.add_mutually_exclusive_group()
    size.add_argument("--step", type=_finite, nargs="+", metavar="S", help="grid step in m, one for all axes or one per axis")
    size.add_argument("--count", type=int, nargs="+", metavar="N", help="points per axis, ends included (default 21)")
    p.add_argument("--orientation", type=_finite, nargs="+", action="append", metavar="ANGLE",
                   help="one orientation of the set: Z-Y-X Euler angles alpha beta gamma (spatial) or one angle "
                        "(planar), radians unless --degrees; repeat for several (default: the identity)")
    p.add_argument("--degrees", action="store_true", help="orientation angles in degrees")
    p.add_argument("--wrench", type=_finite, nargs="+", action="append", metavar="W",
                   help="one wrench w of the set (n values, w = −(F; M)); repeat for several")
    p.add_argument("--wrench-box", type=_finite, nargs="+", metavar="W",
                   help="a box of wrenches: n lower bounds then n upper bounds; its 2^n vertices join the set")
    p.add_argument("--no-gravity", dest="gravity", action="store_false", help="leave the platform's weight out")
    p.add_argument("--acceleration-box", type=_finite, nargs="+", metavar="A",
                   help="the dynamic workspace: a box of accelerations to reach from rest, n lower bounds then n upper "
                        "(the reference point's in m/s², then the angular one in rad/s²); exact through its vertices "
                        "(see taut.workspace)")
    p.add_argument("--no-margin", dest="margin", action="store_false",
                   help="flags only: skip the margin (the max-margin value, a second LP per pose)")
    p.add_argument("--closure", action="store_true", help="wrench-closure as well")
    p.add_argument("--interference", action="store_true",
                   help="also check, at every position and orientation, that no two cables come closer than "
                        "--diameter and no cable passes through the platform (see taut.interference)")
    p.add_argument("--diameter", type=_finite, metavar="M",
                   help="with --interference: the cables' diameter in m (default 0: their axes must not cross)")
    p.add_argument("--method", default="auto", help="feasibility method (default auto: exact for the robot's redundancy)")
    p.add_argument("--threads", type=int, help="worker threads (default: every core)")
    p.add_argument("-o", "--output", metavar="FILE", help="write positions, flags and ratios to FILE (.npz or .csv)")
    p.add_argument("--plot", metavar="FILE", help="draw slices and a 3-D view to FILE (.png, .pdf, .svg, .jpg, …; "
                                                  "needs matplotlib: pip install '.[plot]')")
    p.add_argument("--html", metavar="FILE", help="an interactive view as one self-contained HTML file: z slices under "
                                                  "a slider, coloured by margin (needs plotly: pip install '.[html]')")
    bar = p.add_mutually_exclusive_group()
    bar.add_argument("--progress", dest="progress", action="store_true", default=None,
                     help="show progress on stderr (default: on a terminal, for grids of more than 65,536 positions)")
    bar.add_argument("--no-progress", dest="progress", action="store_false")
    p.add_argument("--json", action="store_true", help="machine-readable summary")
    p.set_defaults(func=_cmd_workspace)

    p = sub.add_parser("robots", help="list the shipped robot models, with pulleys and provenance")
    p.add_argument("--json", action="store_true")
    p.add_argument("--draw", metavar="ROBOT", help="draw a model (or robot file) at its home pose, with its pulleys")
    p.add_argument("-o", "--output", metavar="FILE.png", help="--draw: the PNG to write (default ROBOT.png)")
    p.set_defaults(func=_cmd_robots)

    p = sub.add_parser("import", help="a CASPR or WireX model as a taut robot file",
                       description="Read a CASPR model (BODIES.xml CABLES.xml) or a WireX model (ROBOT.wcrfx) and "
                                   "write it as a taut robot file. Anything taut cannot represent is refused with one "
                                   "line naming the file, line and element, and nothing is written.")
    p.add_argument("format", choices=["caspr", "wirex"])
    p.add_argument("files", nargs="+", metavar="FILE")
    p.add_argument("-o", "--output", metavar="ROBOT.yaml", help="the robot file to write (default: stdout)")
    p.add_argument("--cable-set", help="CASPR: the cable set's id (default: the file's default_cable_set)")
    p.add_argument("--name", help="the robot's name (default from the files)")
    p.add_argument("--no-mass", dest="mass", action="store_false",
                   help="leave the model's mass (and inertia) out: a placeholder")
    p.add_argument("--no-inertia", dest="inertia", action="store_false",
                   help="CASPR: leave the model's inertia out (a placeholder, e.g. the identity to_caspr writes for "
                        "a robot without one)")
    p.add_argument("--t-min", type=_finite, help="WireX: the cables' lower force limit in N (replaces the file's)")
    p.add_argument("--t-max", type=_finite, help="WireX: the cables' upper force limit in N (replaces the file's)")
    p.set_defaults(func=_cmd_import)

    p = sub.add_parser("methods", help="list the solver methods")
    p.add_argument("--json", action="store_true")
    p.set_defaults(func=_cmd_methods)

    p = sub.add_parser(
        "reproduce", help="the paper's Tables 1 and 2, timed against other solvers",
        description="Ouyang & Shang (2016), section 5, Tables 1 and 2 on the paper's robot: taut's methods and the "
                    "solvers a user would pick instead (GLPK, qpOASES and DAQP from C++, HiGHS and scipy from Python), "
                    "side by side with the paper's MATLAB figures, then a random family, instruction counts "
                    "(valgrind), warm-started trajectory steps and the workspace; every result goes to a folder. "
                    "Peers that are not "
                    "installed are skipped: pip install highspy scipy matplotlib cmeel-qpoases, and for GLPK "
                    "apt-get install libglpk-dev before installing taut.")
    length = p.add_mutually_exclusive_group()
    length.add_argument("--quick", action="store_true", help="a fast smoke run on part of the grids (a few seconds)")
    length.add_argument("--full", action="store_true", help="every peer on every problem, more repetitions (minutes)")
    p.add_argument("--out", metavar="DIR", help="results folder (default results/reproduce-<date>-<time>)")
    p.add_argument("--no-cpp", dest="cpp", action="store_false", help="skip the C++ benchmark taut_bench")
    p.add_argument("--no-peers", dest="peers", action="store_false", help="skip the Python peers (HiGHS, scipy)")
    p.add_argument("--bench", metavar="PATH", help="a taut_bench executable to use instead of the installed one")
    p.add_argument("--no-plot", dest="plot", action="store_false", help="do not draw per_solve_time.png")
    p.add_argument("--no-progress", dest="progress", action="store_false", help="no progress display on stderr")
    p.set_defaults(func=_cmd_reproduce)

    p = sub.add_parser(
        "trajectory", help="tensions along a trajectory from a CSV file, with a continuity check",
        description="Solves the samples of a CSV file in order (as taut.solve_trajectory) and writes their tensions "
                    "to a CSV file. Input columns, with a header row: the position (x,y,z for spatial and point3 "
                    "robots, x,y for planar and point2), optionally the orientation (alpha,beta,gamma Z-Y-X Euler "
                    "angles for spatial, theta for planar; radians unless --degrees), and the wrench the cables "
                    "supply w1 … wn (n = the robot's DOF, w = −(F; M), gravity included: used as given). Lines "
                    "starting with # are skipped. Output columns: sample,status,t1 … tm,margin,rate_exceeded "
                    "(margin: the smallest distance of the tensions to a limit, N; from waypoints or a CASPR "
                    "trajectory a time column, s, follows sample). Then it prints a continuity "
                    "summary: the largest tension step, and the steps out of proportion to the motion, each step's "
                    "rate of change against its neighbours' (the test is defined in taut.trajectory). Exit code 1 "
                    "when a sample has no solution (RELAXED and HELD samples count as answered). Instead of samples with their wrenches the input can be waypoints, "
                    "a CSV with a t column (s), the position and optionally the orientation columns and no w columns, "
                    "sampled from a spline (--spline, --step), or a CASPR trajectory (*_trajectories.xml, "
                    "--caspr-trajectory ID; .traj); w is then the wrench the motion needs (Newton–Euler with the robot's "
                    "mass and inertia, gravity included), or with --quasi-static the weight alone.")
    p.add_argument("input", metavar="INPUT.csv", help="the samples, waypoints (a t column) or a CASPR trajectory file")
    p.add_argument("--spline", choices=["linear", "cubic", "quintic"],
                   help="waypoints: the spline through them (default cubic: C², at rest at both ends; quintic: rest "
                        "to rest at every waypoint; see taut.motion)")
    p.add_argument("--step", type=_finite, metavar="S", help="waypoints: seconds between samples, from the first waypoint's time; the last waypoint's time is "
                        "a sample too (default 0.01)")
    p.add_argument("--quasi-static", action="store_true",
                   help="waypoints or CASPR trajectories: w from the weight alone, not from the motion (Newton–Euler)")
    p.add_argument("--caspr-trajectory", metavar="ID", help="the trajectory of a CASPR *_trajectories.xml file to run "
                                                            "(needed when it holds several)")
    p.add_argument("-o", "--output", metavar="FILE", help="output CSV (default INPUT-tensions.csv beside the input; - for stdout)")
    p.add_argument("--robot", default=DEFAULT_ROBOT, help=f"a shipped model name or a robot file (default {DEFAULT_ROBOT})")
    p.add_argument("--method", default="auto", help="solver method (see `taut methods`; default auto)")
    p.add_argument("--degrees", action="store_true", help="orientation angles in degrees")
    p.add_argument("--max-rate", type=_finite, metavar="N", help="largest tension change per sample in N, kept where feasible")
    p.add_argument("--t-ref", type=_finite, nargs="+", metavar="T", help="min-norm: reference tensions (m values, N)")
    p.add_argument("--weights", type=_finite, nargs="+", metavar="D", help="min-norm: weights (m values, > 0)")
    p.add_argument("--cost", type=_finite, nargs="+", metavar="C", help="cost vector c of min cᵀT (default: all ones)")
    p.add_argument("--on-infeasible", choices=("fail", "relax", "hold"), default="fail",
                   help="a sample without a solution: fail (default), relax (limits kept, the wrench gives way: least "
                        "weighted l1 error, status RELAXED) or hold (the last valid tensions, HELD); relax and hold add "
                        "the columns e1 … en = A·T − w")
    p.add_argument("--wrench-weights", type=_finite, nargs="+", metavar="S",
                   help="relax: per-DOF priorities of the wrench error (n values, > 0; default all ones)")
    p.add_argument("--json", action="store_true", help="the summary as JSON")
    p.add_argument("--html", metavar="FILE", help="an interactive view as one self-contained HTML file: the robot moving "
                                                  "under a time slider beside the tension plot (needs plotly: pip install "
                                                  "'.[html]')")
    p.set_defaults(func=_cmd_trajectory)

    p = sub.add_parser(
        "plot-polygon", help="one pose's feasible polygon as an image",
        description="Draws the feasible polygon of one pose of a robot with two redundant cables (m = n + 2), on the "
                    "plane of its two free cables, with the LP optimum, the Theorem 1 point, the centroid, the "
                    "min-norm and the max-margin point marked. Pose and wrench options as for `taut solve`.")
    _add_pose_arguments(p)
    p.add_argument("-o", "--output", default="polygon.png", metavar="FILE",
                   help="image file, .png, .pdf, .svg, .jpg, … (default polygon.png; needs matplotlib: pip install '.[plot]')")
    p.set_defaults(func=_cmd_plot_polygon)

    p = sub.add_parser(
        "show", help="a picture of the robot at one pose, its cables coloured by tension",
        description="Solves one pose (as `taut solve`) and draws the robot in 3-D (2-D for a planar or point2 robot): "
                    "the frame anchors and their box, the platform, the cables coloured and sized by tension on a "
                    "colour bar spanning the limits (dashed on a limit; grey when the pose has no solution), cables "
                    "numbered from 1, and the load on the platform (−w) as arrows.")
    p.add_argument("robot_name", nargs="?", metavar="ROBOT", help=f"a shipped model or a robot file (default {DEFAULT_ROBOT})")
    _add_pose_arguments(p)
    p.add_argument("--method", default="auto", help="solver method (see `taut methods`; default auto)")
    p.add_argument("-o", "--output", default="robot.png", metavar="FILE",
                   help="image file, .png, .pdf, .svg, .jpg, … (default robot.png; needs matplotlib: pip install '.[plot]')")
    p.set_defaults(func=_cmd_show)

    p = sub.add_parser(
        "study", help="a design study: a robot family swept over many designs, results to Parquet",
        description="Evaluates every design of a robot family (a base model and transforms whose amounts are "
                    "expressions of named parameters) with the C++ workspace sweep, on Dask: in-process by default, "
                    "on a cluster with --scheduler. The study file names the family, the designs (a grid, a random "
                    "or Latin-hypercube sample, or differential evolution maximising a metric subject to others) and "
                    "the evaluation (the metrics: feasible fraction and volume, margin statistics, closure fraction, "
                    "the largest wrench box at a reference pose, the mean sum of tensions along a trajectory); see "
                    "taut.study. Each finished batch is written to DIR/parts at once; --resume goes on from there. "
                    "At the end: DIR/results.parquet (with the study, taut's version and the machine in its "
                    "metadata), the best designs, and figures of the summary metric against each parameter and the "
                    "Pareto front of two metrics.")
    p.add_argument("study", metavar="STUDY.yaml", help="the study file")
    p.add_argument("--out", required=True, metavar="DIR", help="the results folder")
    p.add_argument("--scheduler", metavar="ADDR", help="a Dask scheduler, e.g. tcp://host:8786 (default: in-process)")
    p.add_argument("--resume", action="store_true", help="go on with the study in DIR: only the designs not done run")
    p.add_argument("--designs", choices=["grid", "random", "lhs"], help="replace the file's designs: the full grid, "
                                                                         "or a sample of --count designs")
    p.add_argument("--count", type=int, metavar="N", help="designs of a sample (default 32 with --designs)")
    p.add_argument("--seed", type=int, help="the sample's seed")
    p.add_argument("--batch-size", type=int, metavar="N", help="designs per Dask task (default: sized from the work)")
    p.add_argument("--threads", type=int, metavar="N",
                   help="sweep threads per task (default: every core in-process, 1 on a cluster)")
    p.add_argument("--top", type=int, default=5, metavar="K", help="best designs to list (default 5)")
    p.add_argument("--no-plot", dest="plot", action="store_false", help="no figures (they need matplotlib)")
    bar = p.add_mutually_exclusive_group()
    bar.add_argument("--progress", dest="progress", action="store_true", default=None,
                     help="designs done, rate and time left on stderr (default: on a terminal)")
    bar.add_argument("--no-progress", dest="progress", action="store_false")
    p.add_argument("--json", action="store_true", help="the summary as JSON")
    p.set_defaults(func=_cmd_study)
    return parser


def main(argv=None) -> int:
    parser = _parser()
    args = parser.parse_args(argv)
    if args.command is None:
        parser.print_help()
        return 2
    args.warnings = []
    try:
        return args.func(args)
    except BrokenPipeError:  # the reader went away (e.g. `| head`): not an error of ours
        sys.stderr.close()
        return 0
    except (CommandError, MissingExtra, ValueError, TypeError, OSError) as exc:
        print(f"taut {args.command}: error: {exc}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())
