"""Make the stored LP reference solutions in tests/data/ with scipy's HiGHS.

Regenerate them all (from the repository root; needs numpy and scipy, not taut):

    python scripts/make_reference.py

This writes tests/data/lp_reference_n{2,3,6}.npz: for each r = 1 … 6, the random problems of
tests/python/random_problems.py (every kind, PER_KIND of each, seed SEED) and HiGHS's verdict.
Keys, for r in 1 … 6: r{r}_A (k, n, n + r), r{r}_w (k, n), r{r}_t_min, r{r}_t_max, r{r}_cost (k, m),
r{r}_kind (k,) str, r{r}_status (k,) "optimal" / "infeasible", r{r}_objective (k,) NaN unless
optimal; and "made_with", the versions of scipy and numpy that made the file.
It also refreshes tests/data/lp_regressions.npz, problems that once made a method fail, kept as
found (keys case{i}_A … case{i}_kind, one problem each, and case{i}_origin): their HiGHS answers
case{i}_status and case{i}_objective are recomputed. Add one with
--add-regression SEED N R COUNT INDEX "why", which takes problem_set(SEED, N, R, COUNT)[INDEX].
tests/python/test_methods.py loads both and checks every exact method against them.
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


def regressions(path: Path, add=None) -> dict:
    """The kept problems of path, plus add = (seed, n, r, count, index, why), with fresh answers."""
    kept = dict(np.load(path)) if path.exists() else {}
    cases = sorted({key.split("_")[0] for key in kept}, key=lambda c: int(c[4:]))
    problems = [({name: kept[f"{c}_{name}"] for name in ("A", "w", "t_min", "t_max", "cost", "kind")},
                 str(kept[f"{c}_origin"])) for c in cases]
    if add:
        seed, n, r, count, index, why = add
        p = problem_set(int(seed), int(n), int(r), int(count))[int(index)]
        problems.append((p, f"problem_set({seed}, {n}, {r}, {count})[{index}] when it was added: {why}"))
    arrays = {}
    for i, (p, origin) in enumerate(problems):
        status, objective = highs(p)
        for name in ("A", "w", "t_min", "t_max", "cost", "kind"):
            arrays[f"case{i}_{name}"] = np.asarray(p[name])
        arrays[f"case{i}_status"] = np.array(status)
        arrays[f"case{i}_objective"] = np.array(objective)
        arrays[f"case{i}_origin"] = np.array(origin)
    return arrays


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", type=Path, default=ROOT / "tests" / "data", help="directory for the .npz files")
    parser.add_argument("--seed", type=int, default=SEED)
    parser.add_argument("--per-kind", type=int, default=PER_KIND, help="problems of each kind for each (n, r)")
    parser.add_argument("--add-regression", nargs=6, metavar=("SEED", "N", "R", "COUNT", "INDEX", "WHY"),
                        help="keep problem_set(SEED, N, R, COUNT)[INDEX] in lp_regressions.npz")
    args = parser.parse_args(argv)
    args.out.mkdir(parents=True, exist_ok=True)
    for n in DOFS:
        arrays = reference(n, args.seed, args.per_kind)
        path = args.out / f"lp_reference_n{n}.npz"
        np.savez_compressed(path, **arrays)
        counts = {r: len(arrays[f"r{r}_kind"]) for r in REDUNDANCIES}
        infeasible = sum(int((arrays[f"r{r}_status"] == "infeasible").sum()) for r in REDUNDANCIES)
        print(f"{path.name}: {sum(counts.values())} problems ({infeasible} infeasible), per r: {counts}")
    path = args.out / "lp_regressions.npz"
    arrays = regressions(path, args.add_regression)
    np.savez_compressed(path, **arrays)
    print(f"{path.name}: {len([k for k in arrays if k.endswith('_origin')])} problems")
    return 0


if __name__ == "__main__":
    sys.exit(main())
