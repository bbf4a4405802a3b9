"""Problem families of the trust tests (issue 9): where tension solvers give false verdicts.

Every family draws problems of every size n = 2, 3, 6 with r = m − n = 1, 2, 3, 4 in turn (the
tiny-set family: r = 1, 2), each built so that what the answer must be is known by construction:

* ``wide-limits``: t_min in 0…10 N, t_max log-uniform in 1e3…1e12 N (per cable or shared), and
  w = A·T0 with T0 below about 10 N (some cables exactly on t_min); cost ones or positive.
* ``one-huge-limit``: ordinary limits, one cable with t_max = 1e12 ("no practical limit").
* ``degenerate``: A = U·diag(σ)·Vᵀ with cond(A) log-uniform in 1…1e4, w = A·T0 where T0 has many
  cables exactly on t_min and some on t_max.
* ``near-singular``: the same A with cond(A) in 1e6…1e8, T0 strictly inside the limits.
* ``tiny-sets``: feasible sets that are a point, a segment or 1e-9 across. r = 1: two cables on
  limits that bound the null-space line from either side (an interval of length 0), or one of them
  1e-9·scale inside it, or a cable with t_min = t_max. r = 2: three cables on limits whose null-space
  rows positively span the plane (a point; problems._signs_for_single_point), one of them 1e-9·scale
  inside (a triangle 1e-9 across), one cable with t_min = t_max (a segment), or two (a point).
* ``ordinary``: random_problems.random_problem's feasible kinds (random robots and dense matrices,
  limits and costs of every sort), the baseline.
* ``<family>-infeasible`` for each: the same problem with w pushed out of reach along a y (the best
  of a few random directions): yᵀw' = h(Aᵀy) + γ with h(d) = Σ_j max(d_j t_min_j, d_j t_max_j) the
  most yᵀA·T reaches within the limits, γ = ρ·‖Aᵀy‖₁·max(1, ‖T0‖∞), ρ log-uniform in 1e-5…1. So
  y is a Farkas certificate, and s* ≤ −ρ·max(1, ‖T0‖∞).

Problems are ``problems.Problem``; numbers come from numpy's default_rng only, so ``--seed``
reproduces a set.
"""

from __future__ import annotations

import re
import zlib

import numpy as np

import problems as P
import random_problems as R
import taut

SIZES = [(n, r) for n in (2, 3, 6) for r in (1, 2, 3, 4)]
TINY_SIZES = [(n, r) for n in (2, 3, 6) for r in (1, 2)]


def methods_for(n: int, m: int) -> list[str]:
    """Every method of taut.methods() that takes a problem of n DOF and m cables."""
    out = []
    for info in taut.methods():
        match = re.fullmatch(r"r ([=≥]) (\d+)", info["redundancy"])
        if match is None:
            raise ValueError(f"method {info['name']!r}: unreadable redundancy {info['redundancy']!r}")
        low = int(match.group(2))
        if m - n == low or (match.group(1) == "≥" and m - n > low):
            out.append(info["name"])
    return out


def haar(rng, k: int) -> np.ndarray:
    """A random orthogonal k × k matrix (Haar distributed)."""
    Q, Rm = np.linalg.qr(rng.standard_normal((k, k)))
    return Q * np.sign(np.diag(Rm))


def conditioned(rng, n: int, m: int, cond: float) -> np.ndarray:
    """A = U·diag(σ)·Vᵀ (n × m): σ from σ_max down to σ_max/cond (the inner ones log-uniform between),
    σ_max in 0.5…2, U and V random orthogonal."""
    inner = np.sort(rng.uniform(0.0, 1.0, max(0, n - 2)))[::-1]
    exponents = np.concatenate([[0.0], inner, [1.0]])[:n] if n > 1 else np.array([0.0])
    sigma = rng.uniform(0.5, 2.0) * cond ** -exponents
    return haar(rng, n) @ np.diag(sigma) @ haar(rng, m)[:n]


def robot_or_dense(rng, n: int, m: int) -> np.ndarray:
    """The structure matrix of a random robot (random_problems' geometry) or a Gaussian matrix."""
    return R._geometry_matrix(rng, n, m) if rng.random() < 0.6 else rng.standard_normal((n, m))


def positive_cost(rng, m: int):
    return (np.ones(m), "ones") if rng.random() < 0.6 else (rng.uniform(0.1, 2.0, m), "positive")


def _make(A, T0, t_min, t_max, cost, label) -> P.Problem:
    return P.Problem(A, A @ T0, t_min, t_max, cost, label=label, expect="feasible", T0=T0)


def wide_limits(rng, n, m):
    A = robot_or_dense(rng, n, m)
    t_min = rng.uniform(0.0, 10.0, m)
    exponent = rng.uniform(3.0, 12.0, m) if rng.random() < 0.6 else np.full(m, rng.uniform(3.0, 12.0))
    t_max = 10.0 ** exponent
    T0 = t_min + rng.uniform(0.0, 1.0, m) * np.maximum(10.0 - t_min, 0.5)
    on_min = rng.random(m) < 0.3
    T0[on_min] = t_min[on_min]
    cost, cname = positive_cost(rng, m)
    return _make(A, T0, t_min, t_max, cost, f"{n}x{m}/t_max 1e{exponent.min():.1f}…1e{exponent.max():.1f}/{cname}")


def one_huge_limit(rng, n, m):
    A = robot_or_dense(rng, n, m)
    t_min, t_max, lname = P.random_limits(rng, m, rng.choice(["paper", "per-cable"]))
    T0 = P.point_within(rng, t_min, t_max, on_limit=0.15)
    huge = int(rng.integers(0, m))
    t_max = t_max.copy()
    t_max[huge] = 1e12
    cost, cname = positive_cost(rng, m) if rng.random() < 0.7 else P.random_cost(rng, m, "zero-entries")
    return _make(A, T0, t_min, t_max, cost, f"{n}x{m}/{lname}/t_max[{huge}] = 1e12/{cname}")


def degenerate(rng, n, m):
    cond = 10.0 ** rng.uniform(0.0, 4.0)
    A = conditioned(rng, n, m, cond)
    t_min, t_max, lname = P.random_limits(rng, m, rng.choice(["paper", "per-cable", "per-cable"]))
    T0 = P.point_within(rng, t_min, t_max)
    order = rng.permutation(m)
    at_min = int(rng.integers(max(1, m // 3), m))  # many on t_min
    at_max = int(rng.integers(0, min(2, m - at_min) + 1))  # and some on t_max
    T0[order[:at_min]] = t_min[order[:at_min]]
    T0[order[at_min:at_min + at_max]] = t_max[order[at_min:at_min + at_max]]
    cost, cname = P.random_cost(rng, m)
    return _make(A, T0, t_min, t_max, cost, f"{n}x{m}/cond {cond:.3g}/{at_min} on t_min, {at_max} on t_max/{lname}/{cname}")


def near_singular(rng, n, m):
    cond = 10.0 ** rng.uniform(6.0, 8.0)
    A = conditioned(rng, n, m, cond)
    t_min, t_max, lname = P.random_limits(rng, m, rng.choice(["paper", "per-cable"]))
    T0 = P.point_within(rng, t_min, t_max, margin=0.05)
    cost, cname = P.random_cost(rng, m)
    return _make(A, T0, t_min, t_max, cost, f"{n}x{m}/cond {cond:.3g}/{lname}/{cname}")


def _tiny_r1(rng, A, t_min, t_max, T0):
    """r = 1: T = T0 + λz on the null-space line; cable j bounds λ ≥ 0, cable k bounds λ ≤ 0 (or
    λ ≤ 1e-9·scale), or one cable has t_min = t_max."""
    z = P.null_basis(A)[:, 0]
    usable = np.flatnonzero(np.abs(z) > 1e-3 * np.max(np.abs(z)))
    if usable.size < 2:
        return None
    j, k = (int(v) for v in rng.choice(usable, 2, replace=False))
    how = rng.choice(["point", "1e-9", "tight"])
    if how == "tight":
        t_min[j] = t_max[j] = T0[j]
        return "r1/tight"
    # λ ≥ 0: T_j = T0_j + λ z_j stays within its limits only on this side
    T0[j] = t_min[j] if z[j] > 0 else t_max[j]
    # λ ≤ 0 (point) or λ ≤ δ (an interval 1e-9·scale long)
    T0[k] = t_min[k] if z[k] < 0 else t_max[k]
    if how == "1e-9":
        T0[k] += -np.sign(z[k]) * 1e-9 * max(1.0, float(np.max(np.abs(T0)))) * abs(z[k])
        T0[k] = np.clip(T0[k], t_min[k], t_max[k])
    return f"r1/{how}"


def _tiny_r2(rng, A, t_min, t_max, T0):
    """r = 2: three cables on limits meeting only at T0 (or a triangle 1e-9 across), or one / two
    cables with t_min = t_max (a segment / a point)."""
    m = A.shape[1]
    how = rng.choice(["point", "1e-9", "segment", "two-tight"])
    if how in ("segment", "two-tight"):
        fixed = rng.choice(m, 1 if how == "segment" else 2, replace=False)
        t_min[fixed] = t_max[fixed] = T0[fixed]
        return f"r2/{how}"
    Z = P.null_basis(A)
    for _ in range(10):
        idx = rng.choice(m, 3, replace=False)
        sig = P._signs_for_single_point(Z[idx])
        if sig is not None:
            break
    else:
        return None
    # σ = +1: T_k may only grow from T0 → on t_min; σ = −1 → on t_max
    T0[idx] = np.where(sig > 0, t_min[idx], t_max[idx])
    if how == "1e-9":
        k = idx[0]
        T0[k] += sig[0] * 1e-9 * max(1.0, float(np.max(np.abs(T0)))) * np.linalg.norm(Z[k])
        T0[k] = np.clip(T0[k], t_min[k], t_max[k])
    return f"r2/{how}"


def tiny_sets(rng, n, m):
    while True:
        A = robot_or_dense(rng, n, m)
        t_min, t_max, lname = P.random_limits(rng, m, rng.choice(["paper", "per-cable"]))
        t_min, t_max = t_min.copy(), t_max.copy()
        T0 = P.point_within(rng, t_min, t_max, margin=0.1)
        how = (_tiny_r1 if m - n == 1 else _tiny_r2)(rng, A, t_min, t_max, T0)
        if how is not None:
            cost, cname = P.random_cost(rng, m)
            return _make(A, T0, t_min, t_max, cost, f"{n}x{m}/{how}/{lname}/{cname}")


ORDINARY_KINDS = ("geometry", "dense", "vertex", "duplicate", "tight")


def ordinary(rng, n, m):
    kind = str(rng.choice(ORDINARY_KINDS))
    q = R.random_problem(rng, n, m, kind)
    return P.Problem(q["A"], q["w"], q["t_min"], q["t_max"], q["cost"], label=f"{n}x{m}/{kind}", expect="feasible")


def support(A, t_min, t_max, y) -> float:
    """h(Aᵀy) = max of yᵀA·T over t_min ≤ T ≤ t_max."""
    d = A.T @ y
    return float(np.sum(np.maximum(d * t_min, d * t_max)))


def pushed_out(rng, p: P.Problem, tries: int = 8) -> P.Problem:
    """p with w moved out of reach along the y (of a few random ones) whose boundary is nearest in
    tension units, (h(Aᵀy) − yᵀw)/‖Aᵀy‖₁ (the margin s* could keep along y)."""
    best = None
    for _ in range(tries):
        y = rng.standard_normal(p.n)
        y /= np.linalg.norm(y)
        distance = support(p.A, p.t_min, p.t_max, y) - y @ p.w
        key = distance / float(np.sum(np.abs(p.A.T @ y)))
        if best is None or key < best[0]:
            best = (key, distance, y)
    _, distance, y = best
    rho = 10.0 ** rng.uniform(-5.0, 0.0)
    T0 = p.T0 if p.T0 is not None else np.linalg.lstsq(p.A, p.w, rcond=None)[0]
    size = max(1.0, float(np.max(np.abs(T0))))
    gamma = rho * float(np.sum(np.abs(p.A.T @ y))) * size
    w = p.w + (distance + gamma) * y
    return P.Problem(p.A, w, p.t_min, p.t_max, p.cost, label=f"{p.label}/pushed out, ρ = {rho:.3g}",
                     expect="infeasible")


BASE = {
    "wide-limits": (wide_limits, SIZES),
    "one-huge-limit": (one_huge_limit, SIZES),
    "degenerate": (degenerate, SIZES),
    "near-singular": (near_singular, SIZES),
    "tiny-sets": (tiny_sets, TINY_SIZES),
    "ordinary": (ordinary, SIZES),
}
FAMILIES = [name for base in BASE for name in (base, f"{base}-infeasible")]
#: ILL_CONDITIONED ("too ill-conditioned to decide") is an honest answer on these families only.
ILL_CONDITIONED_FAMILIES = ("near-singular", "near-singular-infeasible")


def generate(name: str, seed: int, count: int) -> list[P.Problem]:
    """count problems of the family, the sizes in turn."""
    base = name.removesuffix("-infeasible")
    make, sizes = BASE[base]
    rng = np.random.default_rng([int(seed), zlib.crc32(name.encode())])
    out = []
    for i in range(count):
        n, r = sizes[i % len(sizes)]
        p = make(rng, n, n + r)
        if name != base:
            p = pushed_out(rng, p)
        p.family = name
        out.append(p)
    return out
