"""Workspace benchmark: the paper's robot on a 101³ grid (1,030,301 poses).

    python benchmarks/workspace_bench.py                 # every core, 3 runs, then 1 thread
    python benchmarks/workspace_bench.py --count 51 --repeat 5 --json

The robot is Ouyang & Shang (2016)'s 6-DOF, 8-cable robot (straight cable pairing, limits 1–540 N),
at the paper's orientation (α, β, γ) = (2°, 3°, 1°) with the fixed wrench w = [5, 5.5, 5, 0.5, 0.4,
0.5] of its Table 1 (used as w of A·T = w; the model has no mass, so no gravity is added). The grid
spans the positions where the 0.3 × 0.2 × 0.1 m platform fits inside the unit-cube frame:
x 0.15 … 0.85, y 0.10 … 0.90, z 0.05 … 0.95 m. Each pose is one call chain structure matrix →
exact solve (method auto: Ouyang–Shang), in C++ on the threads, one C++ call per chunk of 65,536
positions: the flags alone (the headline run), then with the margin (a second LP per pose, the
max-margin value) and with wrench-closure. Times are wall-clock for the whole taut.workspace() call, building the grid's positions
included; the machine is shared, so the worst run is reported beside the best and the mean.
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import statistics
import time

import numpy as np

import taut
from taut.workspace import Grid, workspace

LOWER = (0.15, 0.10, 0.05)
UPPER = (0.85, 0.90, 0.95)
ORIENTATION_DEG = (2.0, 3.0, 1.0)
WRENCH = (5.0, 5.5, 5.0, 0.5, 0.4, 0.5)


def run(robot, grid, R, threads, repeat, margin=False, closure=False):
    times, result = [], None
    for _ in range(repeat):
        start = time.perf_counter()
        result = workspace(robot, grid, R, WRENCH, margin=margin, closure=closure, threads=threads)
        times.append(time.perf_counter() - start)
    poses = grid.size
    return {
        "threads": result.threads,
        "margin": margin,
        "closure": closure,
        "runs": repeat,
        "best_s": min(times),
        "mean_s": statistics.fmean(times),
        "worst_s": max(times),
        "poses_per_s_best": poses / min(times),
        "poses_per_s_worst": poses / max(times),
        "feasible_fraction": result.fraction,
        "closure_fraction": result.closure_fraction,
    }


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--count", type=int, default=101, help="grid points per axis (default 101)")
    parser.add_argument("--repeat", type=int, default=3, help="runs per configuration (default 3)")
    parser.add_argument("--threads", type=int, default=os.cpu_count() or 1, help="threads of the main run (default: every core)")
    parser.add_argument("--json", action="store_true", help="machine-readable output")
    args = parser.parse_args(argv)

    robot = taut.Robot.load(taut.model_path("ouyang-shang-2016"))
    R = taut.rotation_zyx(*np.radians(ORIENTATION_DEG))
    grid = Grid.from_count(LOWER, UPPER, args.count)
    workspace(robot, Grid.from_count(LOWER, UPPER, 11), R, WRENCH)  # warm-up: imports, first call
    rows = [run(robot, grid, R, args.threads, args.repeat)]
    if args.threads != 1:
        rows.append(run(robot, grid, R, 1, args.repeat))
    rows.append(run(robot, grid, R, args.threads, args.repeat, margin=True))
    rows.append(run(robot, grid, R, args.threads, args.repeat, closure=True))
    report = {
        "taut": taut.__version__,
        "robot": robot.name,
        "grid": {"lower": LOWER, "upper": UPPER, "count": grid.count, "poses": grid.size},
        "orientation_deg": ORIENTATION_DEG,
        "wrench": WRENCH,
        "machine": {"cpus": os.cpu_count(), "processor": platform.processor() or platform.machine(),
                    "python": platform.python_version()},
        "runs": rows,
    }
    if args.json:
        print(json.dumps(report, indent=2))
        return 0
    print(f"taut {taut.__version__} workspace benchmark · {robot.name} (straight pairing), "
          f"orientation {ORIENTATION_DEG} deg, w = {list(WRENCH)}")
    print(f"grid x {LOWER[0]} … {UPPER[0]}, y {LOWER[1]} … {UPPER[1]}, z {LOWER[2]} … {UPPER[2]} m: "
          f"{' × '.join(map(str, grid.count))} = {grid.size:,} poses; {os.cpu_count()} CPUs")
    print()
    print(f"{'threads':>7}  {'margin':>6}  {'closure':>7}  {'best [s]':>9}  {'mean [s]':>9}  {'worst [s]':>9}  "
          f"{'poses/s (best)':>15}  {'poses/s (worst)':>15}  feasible")
    for r in rows:
        print(f"{r['threads']:>7}  {'yes' if r['margin'] else 'no':>6}  {'yes' if r['closure'] else 'no':>7}  {r['best_s']:9.3f}  {r['mean_s']:9.3f}  "
              f"{r['worst_s']:9.3f}  {r['poses_per_s_best']:15,.0f}  {r['poses_per_s_worst']:15,.0f}  "
              f"{100 * r['feasible_fraction']:.2f} %")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
