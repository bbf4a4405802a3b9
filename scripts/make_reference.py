"""Make the stored LP reference solutions in tests/data/ with scipy's HiGHS.

Regenerate them all (from the repository root; needs numpy and scipy, not taut):

    python scripts/make_reference.py

This writes tests/data/lp_reference_n{2,3,6}.npz: for each r = 1 … 6, the random problems of
tests/python/random_problems.py (every kind, PER_KIND of each, seed SEED) and HiGHS's verdict.
Keys, for r in 1 … 6: r{r}_A (k, n, n + r), r{r}_w (k, n), r{r}_t_min, r{r}_t_max, r{r}_cost (k, m),
r{r}_kind (k,) str, r{r}_status (k,) "optimal" / "infeasible", r{r}_objective (k,) NaN unless
optimal; and "made_with", the versions of scipy and numpy that made the file.
It also writes tests/data/lp_regressions.npz: problems that once failed, picked out of a problem
set by (seed, n, r, count, index) in REGRESSIONS, under keys case{i}_A … case{i}_objective as above
(one problem each) plus case{i}_origin.
tests/python/test_methods.py loads them and checks every exact method against them.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np
import scipy

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "tests" / "python"))

from random_problems import highs, problem_set  # noqa: E402

SEED = 7
PER_KIND = 2
DOFS = (2, 3, 6)
REDUNDANCIES = (1, 2, 3, 4, 5, 6)

# (seed, n, r, count, index) into problem_set(seed, n, r, count), with why it is kept.
REGRESSIONS = [
    ((202, 6, 4, 100, 207), "every cable on a limit; Bland's rule once pivoted on 1e-5 and said INFEASIBLE"),
]


def reference(n: int, seed: int, per_kind: int) -> dict:
    arrays = {}
    for r in REDUNDANCIES:
        problems = problem_set(seed, n, r, per_kind)
        answers = [highs(p) for p in problems]
        bad = [a for a in answers if a[0] not in ("optimal", "infeasible")]
        if bad:
            raise RuntimeError(f"HiGHS gave no verdict for n = {n}, r = {r}: {bad[0]}")
        for name in ("A", "w", "t_min", "t_max", "cost"):
            arrays[f"r{r}_{name}"] = np.stack([p[name] for p in problems])
        arrays[f"r{r}_kind"] = np.array([p["kind"] for p in problems])
        arrays[f"r{r}_status"] = np.array([a[0] for a in answers])
        arrays[f"r{r}_objective"] = np.array([a[1] for a in answers])
    arrays["made_with"] = np.array(f"scipy {scipy.__version__} (HiGHS), numpy {np.__version__}, seed {seed}")
    return arrays


def regressions() -> dict:
    arrays = {}
    for i, ((seed, n, r, count, index), why) in enumerate(REGRESSIONS):
        p = problem_set(seed, n, r, count)[index]
        status, objective = highs(p)
        for name in ("A", "w", "t_min", "t_max", "cost", "kind"):
            arrays[f"case{i}_{name}"] = np.asarray(p[name])
        arrays[f"case{i}_status"] = np.array(status)
        arrays[f"case{i}_objective"] = np.array(objective)
        arrays[f"case{i}_origin"] = np.array(f"problem_set({seed}, {n}, {r}, {count})[{index}]: {why}")
    return arrays


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", type=Path, default=ROOT / "tests" / "data", help="directory for the .npz files")
    parser.add_argument("--seed", type=int, default=SEED)
    parser.add_argument("--per-kind", type=int, default=PER_KIND, help="problems of each kind for each (n, r)")
    args = parser.parse_args(argv)
    args.out.mkdir(parents=True, exist_ok=True)
    for n in DOFS:
        arrays = reference(n, args.seed, args.per_kind)
        path = args.out / f"lp_reference_n{n}.npz"
        np.savez_compressed(path, **arrays)
        counts = {r: len(arrays[f"r{r}_kind"]) for r in REDUNDANCIES}
        infeasible = sum(int((arrays[f"r{r}_status"] == "infeasible").sum()) for r in REDUNDANCIES)
        print(f"{path.name}: {sum(counts.values())} problems ({infeasible} infeasible), per r: {counts}")
    np.savez_compressed(args.out / "lp_regressions.npz", **regressions())
    print(f"lp_regressions.npz: {len(REGRESSIONS)} problems")
    return 0


if __name__ == "__main__":
    sys.exit(main())
