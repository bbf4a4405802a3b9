"""How much of the feasible workspace the closed-form methods cover (reported, not asserted).

    python scripts/closed_form_coverage.py            # needs taut installed (pip install .)

For each robot and wrench below, every pose of the grid is solved with the exact LP (method "auto")
and with each heuristic; the table gives, among the LP-feasible poses, the fraction where the
heuristic returns tensions (a heuristic never succeeds where the LP is infeasible: its answer is
checked against A·T = w and the limits).

Robots (geometry as published; the pairing of frame and platform points is the "straight" one):
- the paper's robot (Ouyang & Shang 2016, §5): frame cube [0, 1]³ with a winch at each vertex,
  platform a 0.3 × 0.2 × 0.1 m block, limits 1–540 N, orientation (α, β, γ) = (2°, 3°, 1°), positions
  0.40 … 0.60 m in steps of 0.01 m on each axis, the two wrenches of its Table 1 taken as w
  (1: [5.0, 5.5, 5.0, 0.5, 0.4, 0.5], 2: [5.5, 5.0, 5.5, 0.4, 0.5, 0.4]); and the
  same robot over most of its frame, 0.15 … 0.85 m in steps of 0.05 m;
- IPAnema 1 (Fraunhofer IPA, as published with CASPR): limits 0–720 N, a 25 kg platform held
  against gravity (w = (0, 0, m·g, 0, 0, 0)), level, on a grid over its frame.
"""

from __future__ import annotations

import argparse
import itertools
import sys

import numpy as np

import taut
from taut import _core

HEURISTICS = ("closed-form", "improved-closed-form", "feasible-center")
GRAVITY = 9.81


def paper_robot():
    signs = np.array(list(itertools.product((0, 1), repeat=3)), dtype=float)  # frame vertices
    anchors = signs
    attachments = (2 * signs - 1) * np.array([0.15, 0.10, 0.05])  # the platform vertex of the same octant
    return anchors, attachments


def ipanema1():
    top = np.array([[-2.0, 1.5, 2.0], [2.0, 1.5, 2.0], [2.0, -1.5, 2.0], [-2.0, -1.5, 2.0]])
    bottom = top * np.array([1.0, 1.0, 0.0])
    square = np.array([[-0.06, 0.06, 0.0], [0.06, 0.06, 0.0], [0.06, -0.06, 0.0], [-0.06, -0.06, 0.0]])
    return np.vstack([top, bottom]), np.vstack([square, square])


def structure_matrices(anchors, attachments, positions, rotation):
    k, m = len(positions), len(anchors)
    out = np.empty((k, 6, m))
    rotations = np.ascontiguousarray(np.broadcast_to(rotation, (k, 3, 3)))
    bad = _core.structure_matrices(
        _core.PlatformKind.SPATIAL, np.ascontiguousarray(anchors), np.ascontiguousarray(attachments),
        np.ascontiguousarray(positions), rotations, out,
    )
    if bad is not None:
        raise ValueError(f"pose {bad[0]}: cable {bad[1]} has zero length")
    return out


def grid(lows, highs, step):
    axes = [np.arange(lo, hi + step / 2, step) for lo, hi in zip(lows, highs)]
    return np.array(list(itertools.product(*axes)))


def cases(step: float):
    """(label, A (k, 6, m), w, t_min, t_max) for every robot and wrench."""
    rotation = np.empty((3, 3))
    _core.rotation_zyx(*np.radians([2.0, 3.0, 1.0]), rotation)
    anchors, attachments = paper_robot()
    A = structure_matrices(anchors, attachments, grid([0.4] * 3, [0.6] * 3, step), rotation)
    table1 = ([5.0, 5.5, 5.0, 0.5, 0.4, 0.5], [5.5, 5.0, 5.5, 0.4, 0.5, 0.4])
    for i, w in enumerate(table1, 1):
        yield f"paper robot, 0.40…0.60 m grid, Table 1 wrench {i}", A, np.array(w), 1.0, 540.0
    A = structure_matrices(anchors, attachments, grid([0.15] * 3, [0.85] * 3, 5 * step), rotation)
    yield "paper robot, 0.15…0.85 m grid, Table 1 wrench 1", A, np.array(table1[0]), 1.0, 540.0
    anchors, attachments = ipanema1()
    positions = grid([-1.5, -1.0, 0.25], [1.5, 1.0, 1.75], 25 * step)
    A = structure_matrices(anchors, attachments, positions, np.eye(3))
    yield "IPAnema 1, 25 kg against gravity", A, np.array([0.0, 0.0, 25.0 * GRAVITY, 0.0, 0.0, 0.0]), 0.0, 720.0


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--step", type=float, default=0.01, help="grid step of the paper robot in m (IPAnema 1: 25×)")
    args = parser.parse_args(argv)
    print(f"{'robot and wrench':50} {'poses':>6} {'LP-feasible':>11}  " + "  ".join(f"{h:>20}" for h in HEURISTICS))
    for label, A, w, t_min, t_max in cases(args.step):
        exact = taut.solve_batch(A, w, t_min, t_max, method="auto")
        feasible = exact.ok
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
        print(f"{label:50} {len(feasible):6d} {int(feasible.sum()):11d}  " + "  ".join(cells))
    return 0


if __name__ == "__main__":
    sys.exit(main())
