"""How much of the feasible workspace the closed-form methods cover (reported, not asserted).

    python scripts/closed_form_coverage.py            # needs taut installed (pip install .)

For each shipped robot model and wrench below, every pose of a grid is solved with the exact LP
(method "auto") and with each heuristic; the table gives, among the LP-feasible poses, the share
where the heuristic returns tensions. A heuristic never succeeds where the LP is infeasible (its
answer is checked against A·T = w and the limits); the script stops if one does.

Cases:
- ouyang-shang-2016, the paper's robot (section 5): orientation (α, β, γ) = (2°, 3°, 1°); the
  Table 1 grid (x, y, z each 0.40 … 0.60 m, step 0.01 m) with each of the two Table 1 wrenches as w
  (1: [5.0, 5.5, 5.0, 0.5, 0.4, 0.5], 2: [5.5, 5.0, 5.5, 0.4, 0.5, 0.4]); and the same orientation
  and wrench 1 on a grid over most of the frame (0.15 … 0.85 m, step 0.05 m).
- every other shipped model: identity orientation (θ = 0 for a planar one), its own weight as the
  only load (w = robot.wrench(); a model without a mass, w = 0: the cables hold only each other),
  on a grid over the middle 70 % of `taut workspace`'s default box (the box of its frame anchors,
  stretched to take in its home pose: a suspended robot's anchors alone are flat), 11 points a side in
  space, 41 in the plane.
"""

from __future__ import annotations

import argparse
import itertools
import sys

import numpy as np

import taut
from taut.workspace import frame_box

HEURISTICS = ("closed-form", "improved-closed-form", "feasible-center")
PAPER = "ouyang-shang-2016"
TABLE1 = ([5.0, 5.5, 5.0, 0.5, 0.4, 0.5], [5.5, 5.0, 5.5, 0.4, 0.5, 0.4])


def grid(lows, highs, points: int):
    axes = [np.linspace(lo, hi, points) for lo, hi in zip(lows, highs)]
    return np.array(list(itertools.product(*axes)))


def cases(scale: float):
    """(label, A (k, n, m), w (n,), t_min, t_max) for every case of the module docstring."""
    paper = taut.Robot.load(taut.model_path(PAPER))
    R = taut.rotation_zyx(*np.radians([2.0, 3.0, 1.0]))
    A = paper.structure_matrices(grid([0.4] * 3, [0.6] * 3, 21), R)
    for i, w in enumerate(TABLE1, 1):
        yield f"{PAPER}, Table 1 grid, wrench {i}", A, np.array(w), paper.t_min, paper.t_max
    A = paper.structure_matrices(grid([0.15] * 3, [0.85] * 3, 15), R)
    yield f"{PAPER}, 0.15…0.85 m grid, wrench 1", A, np.array(TABLE1[0]), paper.t_min, paper.t_max
    for name in taut.shipped_models():
        if name == PAPER:
            continue
        robot = taut.Robot.load(taut.model_path(name))
        lo, hi = frame_box(robot)  # a suspended robot's anchors alone span a flat box
        middle, half = (lo + hi) / 2, 0.35 * (hi - lo)
        points = max(2, round((11 if robot.dim == 3 else 41) * scale))
        A = robot.structure_matrices(grid(middle - half, middle + half, points))
        level = np.eye(3) if robot.kind == "spatial" else 0.0 if robot.kind == "planar" else None
        load = "its weight" if robot.mass else "no load (w = 0)"
        yield f"{name}, {load}", A, robot.wrench(orientation=level), robot.t_min, robot.t_max


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--scale", type=float, default=1.0, help="grid points per side of the model grids, × this")
    args = parser.parse_args(argv)
    print(f"{'robot and load':44} {'poses':>6} {'LP-feasible':>11}  " + "  ".join(f"{h:>20}" for h in HEURISTICS))
    for label, A, w, t_min, t_max in cases(args.scale):
        feasible = taut.solve_batch(A, w, t_min, t_max, method="auto").ok
        cells = []
        for heuristic in HEURISTICS:
            if heuristic == "feasible-center" and A.shape[2] - A.shape[1] != 2:
                cells.append(f"{'(r = 2 only)':>20}")
                continue
            ok = taut.solve_batch(A, w, t_min, t_max, method=heuristic).ok
            if np.any(ok & ~feasible):
                raise AssertionError(f"{heuristic} succeeded where the LP is infeasible: {label}")
            share = ok[feasible].mean() if feasible.any() else float("nan")
            cells.append(f"{100 * share:19.2f}%")
        print(f"{label:44} {len(feasible):6d} {int(feasible.sum()):11d}  " + "  ".join(cells))
    return 0


if __name__ == "__main__":
    sys.exit(main())
