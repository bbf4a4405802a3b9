"""Design studies on Dask: designs per second with 1 and 2 workers on a LocalCluster, and Dask's
overhead per task against the C++ sweep time of the designs it carries.

    python benchmarks/study_bench.py [--designs 256] [--count 9] [--repeat 3]

The study: the paper's robot with its frame scaled and its platform resized (a Latin-hypercube
sample), each design swept over a count³ grid with margins. Every run is timed whole (wall), the
sweep on one thread per task, on a LocalCluster of worker processes with one thread each. The
rows give the designs' own evaluation time (``seconds``: the robot, the C++ sweep, the metrics)
and the C++ sweep's part of it (``sweep_seconds``), summed per run. With one worker the tasks run
one after another, so what a run spends outside the evaluations, wall − Σ seconds, is Dask's share
(sending the task, scheduling, the result back) plus the study's own (the checks, the table), which
the serial run (client=False: the same study in this process, no Dask) measures alone. Dask's
overhead = (wall − Σ seconds) − (the serial run's wall − Σ seconds): per task (beside the C++ sweep
time per task), and as a share of the wall. Both come from the same run's clocks, so a neighbour
that slows the machine slows both sides. It is measured for one design per task and for the batch
size taut.study chooses by itself (about TASK_SECONDS of work per task, and at least two tasks per
worker thread), whose share must stay under 5 %. Medians of --repeat runs, after a warm-up run of
each setup (imports, worker start).
"""

from __future__ import annotations

import argparse
import math
import statistics
import sys
import time

from taut.family import Family
from taut.study import TASK_SECONDS, study

FAMILY = {
    "base": "ouyang-shang-2016",
    "parameters": {"frame_scale": {"range": [0.7, 1.3]}, "platform_scale": {"range": [0.5, 2.5]}},
    "transforms": [{"scale_frame": "frame_scale"}, {"scale_platform": "platform_scale"}],
}


def evaluation(count: int) -> dict:
    return {"grid": {"lower": [0.3, 0.3, 0.3], "upper": [0.7, 0.7, 0.7], "count": count},
            "orientations": [[2, 3, 1]], "degrees": True, "wrenches": [[5.0, 5.5, 5.0, 0.5, 0.4, 0.5]]}


def timed(designs, spec, client, batch_size):
    start = time.perf_counter()
    table = study(FAMILY, designs, spec, client=client, batch_size=batch_size, threads=1, progress=False)
    wall = time.perf_counter() - start
    size = table.attrs["taut.study"]["batch_size"]
    return wall, float(table["seconds"].sum()), math.ceil(len(table) / size), size, float(table["sweep_seconds"].sum())


def median(runs, i):
    return statistics.median(r[i] for r in runs)


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--designs", type=int, default=256, help="designs per study (default 256)")
    parser.add_argument("--count", type=int, default=9, help="grid points per axis (default 9: 729 positions)")
    parser.add_argument("--repeat", type=int, default=3, help="runs per setting, median reported (default 3)")
    args = parser.parse_args(argv)

    from distributed import Client, LocalCluster

    designs = {"sample": "lhs", "count": args.designs, "seed": 0}
    spec = evaluation(args.count)
    family = Family.from_dict(FAMILY)
    print(f"study: {args.designs} designs of {family.name}, {args.count}³ = {args.count ** 3} positions each, "
          f"margin on; LocalCluster worker processes, 1 thread each, the sweep on 1 thread per task")
    timed({"sample": "lhs", "count": 4, "seed": 9}, spec, False, 4)  # warm up: imports
    serial = [timed(designs, spec, False, args.designs) for _ in range(args.repeat)]
    serial_wall = median(serial, 0)
    serial_outside = statistics.median(r[0] - r[1] for r in serial)
    print(f"serial (no Dask): {serial_wall:.3f} s, {args.designs / serial_wall:.1f} designs/s, "
          f"{median(serial, 1) / args.designs * 1e3:.2f} ms of evaluation per design, of which the C++ sweep "
          f"{median(serial, 4) / args.designs * 1e3:.2f} ms, "
          f"{serial_outside * 1e3:.1f} ms outside the evaluations")

    rows = []
    for workers in (1, 2):
        with LocalCluster(n_workers=workers, threads_per_worker=1, processes=True, dashboard_address=":0") as cluster, \
                Client(cluster) as client:
            timed({"sample": "lhs", "count": 4, "seed": 9}, spec, client, 1)  # warm the workers up
            for batch in (1, None):
                runs = [timed(designs, spec, client, batch) for _ in range(args.repeat)]
                outside = statistics.median(r[0] - r[1] for r in runs)
                rows.append((workers, "auto" if batch is None else "fixed", runs[0][3], runs[0][2], median(runs, 0),
                             max(outside - serial_outside, 0.0), median(runs, 1), median(runs, 4)))
    print()
    print(f"{'workers':>7} {'designs/task':>12} {'tasks':>5} {'wall [s]':>9} {'Σ seconds':>10} {'designs/s':>10} "
          f"{'Dask per task':>14} {'share':>7} {'C++ sweep per task':>19}")
    for workers, how, size, tasks, wall, extra, work, sweep in rows:
        shown = f"{size} ({how})" if how == "auto" else str(size)
        line = f"{workers:>7} {shown:>12} {tasks:>5} {wall:>9.3f} {work:>10.3f} {args.designs / wall:>10.1f}"
        if workers == 1:  # tasks one after another: what is outside the evaluations is Dask's
            line += f" {extra / tasks * 1e3:>11.2f} ms {100 * extra / wall:>6.1f} % {sweep / tasks * 1e3:>16.2f} ms"
        print(line)
    one = next(r for r in rows if r[0] == 1 and r[1] == "auto")
    two = next(r for r in rows if r[0] == 2 and r[1] == "auto")
    print()
    print(f"2 workers over 1 at taut.study's own task size: {one[4] / two[4]:.2f}× the designs per second "
          f"(Σ seconds, the evaluations' own time, grows when the two workers do not get a core each)")
    share = one[5] / one[4]
    verdict = "PASS" if share < 0.05 else "MISS"
    print(f"{verdict}: Dask's overhead at taut.study's own task size ({one[2]} designs per task, about "
          f"{TASK_SECONDS:g} s of work) is {100 * share:.1f} % of the wall time (target < 5 %)")
    return 0 if share < 0.05 else 1


if __name__ == "__main__":
    sys.exit(main())
