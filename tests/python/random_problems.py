"""Random tension problems for the cross-method tests and scripts/make_reference.py.

Every problem is a dict with A (n, m), w (n,), t_min, t_max, cost (m,) and kind (a str). Kinds:

- ``geometry``: a structure matrix of a random robot at a random pose (spatial for n = 6,
  planar with rotation for n = 3, a planar point mass for n = 2), w = A·T0 for T0 inside the limits.
- ``dense``: Gaussian A, w = A·T0 for T0 inside the limits.
- ``vertex``: w = A·T0 where several cables of T0 sit on a limit (degenerate optima).
- ``duplicate``: two cables with the same column (and a vertex-style w).
- ``tight``: some cables with t_min = t_max (their tension is fixed).
- ``infeasible``: w pushed far outside the reachable set (HiGHS decides; almost always infeasible).
- ``random-w``: w drawn on the scale of A·T: feasible or not.
- ``rank-deficient``: one row of A a combination of two others, w consistent with A.
- ``support``: w on the boundary of the reachable set {A·T : T within limits}: w = A·T* with
  T* maximising yᵀA·T for a random y (each cable on the limit the sign of (Aᵀy)_j picks), so T* is
  the only feasible point, a vertex where every cable is on a limit.
- ``near-inside`` / ``near-outside``: w = w_mid + (1 ∓ 1e-4)(w_support − w_mid), w_mid = A·T_mid:
  feasible just inside the boundary / infeasible just outside it (by construction).

Costs are all ones, random with negative entries, or zero (a flat objective), picked at random.
Numbers come from numpy's default_rng only, so a seed reproduces a problem set.

problems.py holds the problems with r = 2 and the pieces used here too: the independent
structure matrix, and the HiGHS reference with its tolerances.
"""

from __future__ import annotations

import numpy as np

from problems import highs as _highs
from problems import rotation_zyx, structure_matrix

KINDS = (
    "geometry", "dense", "vertex", "duplicate", "tight", "infeasible", "random-w", "rank-deficient",
    "support", "near-inside", "near-outside",
)


def _geometry_matrix(rng, n, m):
    """A structure matrix (types.hpp) of m cables for random anchors around a platform at a random
    pose: spatial for n = 6, planar with rotation for n = 3, a planar point mass for n = 2."""
    if n == 6:
        anchors = rng.uniform(-1.0, 1.0, (m, 3)) * np.array([2.0, 1.5, 1.0])
        attachments = rng.uniform(-1.0, 1.0, (m, 3)) * np.array([0.15, 0.10, 0.05])
        R = rotation_zyx(*rng.uniform(-0.2, 0.2, 3))
        return structure_matrix("spatial", anchors, attachments, rng.uniform(-0.3, 0.3, 3), R)
    angle = rng.uniform(0, 2 * np.pi, m)
    ring = np.column_stack([np.cos(angle), np.sin(angle), np.zeros(m)])
    if n == 3:
        attachments = np.column_stack([rng.uniform(-0.2, 0.2, (m, 2)), np.zeros(m)])
        position = np.array([*rng.uniform(-0.5, 0.5, 2), 0.0])
        return structure_matrix("planar", 2.0 * ring, attachments, position, rotation_zyx(rng.uniform(-0.3, 0.3), 0, 0))
    position = np.array([*rng.uniform(-0.4, 0.4, 2), 0.0])
    return structure_matrix("point2", ring, np.zeros((m, 3)), position, np.eye(3))


def random_problem(rng, n: int, m: int, kind: str) -> dict:
    """One problem of the given kind (see the module docstring)."""
    geometric = kind == "geometry" or (kind.startswith(("support", "near")) and rng.random() < 0.5)
    A = _geometry_matrix(rng, n, m) if geometric else rng.standard_normal((n, m))
    t_min = rng.uniform(0.0, 20.0, m)
    t_max = t_min + rng.uniform(1.0, 500.0, m)
    T0 = rng.uniform(t_min, t_max)
    if kind in ("vertex", "duplicate"):
        on_limit = rng.choice(m, size=rng.integers(1, m + 1), replace=False)
        T0[on_limit] = np.where(rng.random(on_limit.size) < 0.5, t_min[on_limit], t_max[on_limit])
    if kind == "duplicate":
        i, j = rng.choice(m, size=2, replace=False)
        A[:, i] = A[:, j]
    if kind == "tight":
        fixed = rng.choice(m, size=rng.integers(1, max(2, m - n + 1)), replace=False)
        t_min[fixed] = t_max[fixed] = T0[fixed]
    if kind == "rank-deficient" and n >= 3:
        i, j, k = rng.choice(n, size=3, replace=False)
        A[i] = rng.uniform(-1, 1) * A[j] + rng.uniform(-1, 1) * A[k]
    elif kind == "rank-deficient":
        A[1] = rng.uniform(-2, 2) * A[0]
    w = A @ T0
    if kind == "infeasible":
        push = rng.standard_normal(n)
        w = w + push / np.linalg.norm(push) * 10.0 * np.abs(A).sum() * t_max.max()
    if kind in ("support", "near-inside", "near-outside"):
        support = A @ np.where(rng.standard_normal(n) @ A > 0, t_max, t_min)
        middle = A @ ((t_min + t_max) / 2)
        factor = {"support": 1.0, "near-inside": 1.0 - 1e-4, "near-outside": 1.0 + 1e-4}[kind]
        w = middle + factor * (support - middle)
    if kind == "random-w":
        w = rng.standard_normal(n) * (np.abs(A) @ ((t_min + t_max) / 2)) / np.sqrt(m)
    choice = rng.random()
    cost = np.ones(m) if choice < 0.4 else np.zeros(m) if choice < 0.5 else rng.uniform(-1.0, 2.0, m)
    return {"A": A, "w": w, "t_min": t_min, "t_max": t_max, "cost": cost, "kind": kind}


def problem_set(seed: int, n: int, r: int, count: int, kinds=KINDS) -> list[dict]:
    """count problems of each kind for n DOF and m = n + r cables."""
    rng = np.random.default_rng([seed, n, r])
    return [random_problem(rng, n, n + r, kind) for kind in kinds for _ in range(count)]


def highs(problem: dict):
    """HiGHS (problems.highs) on a problem: ("optimal", objective), ("infeasible", nan) or
    ("other", nan) when it could not decide."""
    ref = _highs(problem["A"], problem["w"], problem["t_min"], problem["t_max"], problem["cost"])
    return ref.status, ref.objective
