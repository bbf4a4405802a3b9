"""taut against an independent LP solver (HiGHS, through scipy) on random problems of every family.

Each family of ``problems.FAMILIES`` is generated once (``--seed``, ``--count-scale``) and solved
by HiGHS once; the tests below then check, problem by problem:

* ``ouyang-shang`` through ``solve``: the same status class as HiGHS (optimal ↔ OPTIMAL,
  infeasible ↔ INFEASIBLE; rank(A) < n ↔ RANK_DEFICIENT), the objective within 1e-9·max(1, |f*|)
  of HiGHS's f* (where it is not, of the trust oracle's certified f*; a problem whose conditioning
  leaves f* uncertain beyond that is reported, and may be at most 0.2 % of a family), the limits held exactly, the wrench balanced (``residual_bound``), NaN when not ok;
  plus what each construction promises (a single feasible point, the midpoint of an optimal edge on
  a tie, the Theorem 1 point for a flat objective).
* ``feasible-center``: FEASIBLE exactly when HiGHS finds the problem feasible; the point within the
  limits, balancing w, and at the centre of the polygon's bounding box in the coordinates of
  ``result.free_cables`` (the box from four HiGHS LPs).
* ``solve_batch`` on the same problems (grouped by shared limits and cost), on 1 and 2 threads:
  cold (the default), the same status and tensions as ``solve``; warm (``warm_start=True``), the
  same status, and for ouyang-shang HiGHS's optimum with the limits held and the wrench balanced.
"""

from __future__ import annotations

import math
from collections import Counter, defaultdict
from dataclasses import dataclass

import numpy as np
import pytest

import oracle as O
import problems as P
import taut

FAMILIES = list(P.FAMILIES)
OBJECTIVE_TOL = 1e-9  # relative to max(1, |objective|)
RESIDUAL_TOL = 1e-9
POINT_TOL = 1e-7  # relative tolerance on points computed by HiGHS LPs (box centre, edge midpoint)
MAX_REPORTED = 5


def residual_bound(A, w, T) -> float:
    """What 'balances w' means here: ‖A·T − w‖∞ ≤ 1e-9·(1 + ‖w‖∞ + ‖A‖∞·‖T‖∞), with ‖A‖∞ the
    largest absolute row sum. (It bounds taut's own check, 1e-9·(1 + ‖w‖∞ + maxᵢ Σⱼ|Aᵢⱼ Tⱼ|).)"""
    return RESIDUAL_TOL * (1.0 + np.max(np.abs(w)) + np.max(np.abs(A).sum(axis=1)) * np.max(np.abs(T)))


def tension_scale(p: P.Problem) -> float:
    return max(1.0, float(np.max(np.abs(p.t_min))), float(np.max(np.abs(p.t_max))))


@dataclass
class Case:
    index: int
    problem: P.Problem
    ref: P.Reference | None  # None for rank-deficient problems (no reference needed)
    os: taut.Result  # method "ouyang-shang"
    fc: taut.Result  # method "feasible-center"
    auto: taut.Result  # method "auto" (= ouyang-shang for m = n + 2)

    def where(self) -> str:
        p = self.problem
        return f"{p.family}[{self.index}] ({p.label})"


_CACHE: dict = {}


def cases(family: str, seed: int, scale: float) -> list[Case]:
    key = (family, seed, scale)
    if key not in _CACHE:
        out = []
        for i, p in enumerate(P.generate(family, seed, scale)):
            ref = None if p.expect == "rank-deficient" else P.reference(p)
            out.append(Case(i, p, ref, taut.solve(*p.args(), method="ouyang-shang"),
                            taut.solve(*p.args(), method="feasible-center"), taut.solve(*p.args())))
        _CACHE[key] = out
    return _CACHE[key]


@pytest.fixture
def family_cases(request, base_seed, count_scale):
    return cases(request.param, base_seed, count_scale)


UNSURE_SHARE = 0.002  # at most this share of a family's objectives may be undecidable (below)


def objective_finding(case: Case, objective: float) -> str | None:
    """None when ``objective`` is HiGHS's f* within OBJECTIVE_TOL·max(1, |f*|); else what is wrong,
    or "unsure" when the problem's own data do not fix f* that finely. HiGHS's f* is a number with
    its own rounding: where it differs, the trust oracle (oracle.py) brackets f* by weak duality, and
    a sure bracket decides; an unsure one means the conditioning leaves f* uncertain beyond the
    tolerance (tight-limits[1994] at --seed 32 --count-scale 5: one feasible point, cond(A_B) 3.7e5,
    HiGHS 1.2e-9 and taut 2.9e-9 from the exact rational optimum)."""
    ref = case.ref
    if abs(objective - ref.objective) <= OBJECTIVE_TOL * max(1.0, abs(ref.objective)):
        return None
    o = O.oracle(*case.problem.args(), min_norm=False)
    if o.lp_status == "unsure":
        return "unsure"
    if o.lp_status == "optimal" and abs(objective - o.lp_objective) <= OBJECTIVE_TOL * max(1.0, abs(o.lp_objective)):
        return None
    return (f"objective {objective!r} vs HiGHS {ref.objective!r} (difference {abs(objective - ref.objective):.3g}); "
            f"the trust oracle: {o.lp_status} {o.lp_objective!r}")


def assert_few_unsure(unsure: list[str], total: int) -> None:
    assert len(unsure) <= max(1, UNSURE_SHARE * total), (
        f"{len(unsure)} of {total} objectives undecidable by the oracle, more than {UNSURE_SHARE:.1%}: " + "; ".join(unsure[:5]))


def fail_report(failures: list[str], total: int) -> str:
    shown = "\n\n".join(failures[:MAX_REPORTED])
    return f"{len(failures)} of {total} problems failed; the first {min(len(failures), MAX_REPORTED)}:\n\n{shown}"


def check_common(case: Case, r: taut.Result, expected_ok_status) -> list[str]:
    """Checks every answer must pass; returns what is wrong."""
    p, errors = case.problem, []
    if p.expect == "rank-deficient":
        if r.status != taut.Status.RANK_DEFICIENT:
            errors.append(f"status {r.status.name}, expected RANK_DEFICIENT (rank(A) < n by construction)")
    else:
        ref = case.ref
        if ref.status == "other":
            errors.append(f"HiGHS could not decide: {ref.message}")
            return errors
        if p.expect == "feasible" and not ref.feasible:
            errors.append(f"HiGHS says {ref.status} for a problem feasible by construction")
        if p.expect == "infeasible" and ref.feasible:
            errors.append("HiGHS says optimal for a wrench beyond the cables' reach")
        want = expected_ok_status if ref.feasible else taut.Status.INFEASIBLE
        if r.status != want:
            errors.append(f"status {r.status.name}, HiGHS says {ref.status} (expected {want.name})")
    T = r.tensions
    if T.shape != (p.m,):
        errors.append(f"tensions of shape {T.shape}")
        return errors
    if r.ok:
        if not np.all(np.isfinite(T)):
            errors.append(f"non-finite tensions {T}")
            return errors
        below, above = np.flatnonzero(T < p.t_min), np.flatnonzero(T > p.t_max)
        for j in below:
            errors.append(f"T[{j}] = {T[j]!r} < t_min = {p.t_min[j]!r}")
        for j in above:
            errors.append(f"T[{j}] = {T[j]!r} > t_max = {p.t_max[j]!r}")
        res = float(np.max(np.abs(p.A @ T - p.w)))
        bound = residual_bound(p.A, p.w, T)
        if not res <= bound:
            errors.append(f"‖A·T − w‖∞ = {res:.3g} > {bound:.3g}")
        if not (0.0 <= r.residual <= bound):
            errors.append(f"reported residual {r.residual!r} outside [0, {bound:.3g}]")
        obj = float(p.cost @ T)
        if not abs(r.objective - obj) <= 1e-12 * max(1.0, float(np.abs(p.cost) @ np.abs(T))):
            errors.append(f"reported objective {r.objective!r} ≠ cost·T = {obj!r}")
        fx, fy = r.free_cables
        if not (0 <= fx < p.m and 0 <= fy < p.m and fx != fy):
            errors.append(f"free_cables = {r.free_cables}")
    else:
        if not np.all(np.isnan(T)):
            errors.append(f"status {r.status.name} but tensions {T} are not all NaN")
        if not math.isnan(r.objective):
            errors.append(f"status {r.status.name} but objective {r.objective!r} is not NaN")
    if not (r.solve_time >= 0.0 and math.isfinite(r.solve_time)):
        errors.append(f"solve_time {r.solve_time!r}")
    return errors


def with_context(case: Case, r: taut.Result, errors: list[str]) -> str:
    p = case.problem
    ref = "" if case.ref is None else f"HiGHS: {case.ref.status}, objective {case.ref.objective!r}\n"
    return (
        f"{case.where()}: " + "; ".join(errors) + "\n"
        f"taut: {r.status.name}, objective {r.objective!r}, free cables {r.free_cables}, tensions {r.tensions.tolist()}\n"
        + ref + p.reproducer()
    )


# --------------------------------------------------------------------------------------------------


@pytest.mark.parametrize("family_cases", FAMILIES, indirect=True)
def test_ouyang_shang_matches_highs(family_cases, report):
    failures, statuses, unsure = [], Counter(), []
    for case in family_cases:
        p, r, ref = case.problem, case.os, case.ref
        statuses[r.status.name] += 1
        errors = check_common(case, r, taut.Status.OPTIMAL)
        if r.method != "ouyang-shang":
            errors.append(f"method {r.method!r}")
        if r.status == taut.Status.OPTIMAL and ref is not None and ref.feasible:
            finding = objective_finding(case, r.objective)
            if finding == "unsure":
                unsure.append(case.where())
            elif finding:
                errors.append(finding)
        if r.ok and p.single_point:
            # the feasible set is {T0}: the answer must be T0
            dev = float(np.max(np.abs(r.tensions - p.T0)))
            if not dev <= POINT_TOL * tension_scale(p):
                errors.append(f"single feasible point T0 = {p.T0.tolist()}, |T − T0|∞ = {dev:.3g}")
        if r.ok and p.flat:
            # λ = 0: the Theorem 1 point, the same as feasible-center's
            if not case.fc.ok:
                errors.append(f"flat cost: feasible-center says {case.fc.status.name}")
            else:
                dev = float(np.max(np.abs(r.tensions - case.fc.tensions)))
                if not dev <= 1e-9 * tension_scale(p):
                    errors.append(f"flat cost: not the Theorem 1 point ({case.fc.tensions.tolist()}), off by {dev:.3g}")
        # auto resolves to ouyang-shang for m = n + 2: the very same answer
        a = case.auto
        if a.status != r.status or a.method != r.method or not np.array_equal(a.tensions, r.tensions, equal_nan=True):
            errors.append(f"method 'auto' differs: {a.status.name} {a.method} {a.tensions.tolist()}")
        if errors:
            failures.append(with_context(case, r, errors))
    report(f"ouyang-shang vs HiGHS: {family_cases[0].problem.family}",
           [f"{len(family_cases)} problems: " + ", ".join(f"{k} {v}" for k, v in sorted(statuses.items()))
            + (f"; objective undecidable by the oracle: {', '.join(unsure)}" if unsure else "")])
    assert not failures, fail_report(failures, len(family_cases))
    assert_few_unsure(unsure, len(family_cases))


@pytest.mark.parametrize("family_cases", FAMILIES, indirect=True)
def test_feasible_center_matches_highs(family_cases, count_scale):
    """FEASIBLE exactly when HiGHS finds the problem feasible; a feasible point at the centre of the
    polygon's bounding box in the free-cable coordinates: the box of the polygon's vertices
    (brute-force enumeration on the plane recomputed from A, w and free_cables) for every problem,
    and the box from four HiGHS LPs for the first 50 (× --count-scale) feasible ones per family."""
    failures = []
    box_budget = P.scaled(50, count_scale)  # 4 LPs each; the first feasible problems of the family
    for case in family_cases:
        p, r = case.problem, case.fc
        errors = check_common(case, r, taut.Status.FEASIBLE)
        if r.method != "feasible-center":
            errors.append(f"method {r.method!r}")
        if r.ok and case.os.ok and tuple(r.free_cables) != tuple(case.os.free_cables):
            errors.append(f"free cables {r.free_cables} differ from ouyang-shang's {case.os.free_cables}")
        if r.ok and not errors:
            # the box from the classifier's brute-force vertex enumeration (problems.polygon), for all
            g, N = P.reduce_plane(p.A, p.w, r.free_cables)
            poly = P.polygon(g, N, p.t_min, p.t_max)
            if poly.empty:
                errors.append("no vertex found by brute force, yet FEASIBLE")
            else:
                x0, x1, y0, y1 = poly.bounds()
                centre = np.array([0.5 * (x0 + x1), 0.5 * (y0 + y1)])
                point = r.tensions[list(r.free_cables)]
                if not np.max(np.abs(point - centre)) <= POINT_TOL * max(1.0, float(np.max(np.abs([x0, x1, y0, y1])))):
                    errors.append(f"free-cable point {point.tolist()}, centre of the vertices' box {centre.tolist()}")
        if r.ok and not errors and box_budget > 0:
            # and for a sample, the box from HiGHS: min and max of each free cable's tension
            box_budget -= 1
            for axis, j in enumerate(r.free_cables):
                lo, hi = P.highs_range(p, j)
                centre = 0.5 * (lo + hi)
                tol = POINT_TOL * max(1.0, abs(lo), abs(hi))
                if not abs(r.tensions[j] - centre) <= tol:
                    errors.append(f"free cable {j}: T = {r.tensions[j]!r}, box [{lo!r}, {hi!r}] has centre {centre!r}")
        if errors:
            failures.append(with_context(case, r, errors))
    assert not failures, fail_report(failures, len(family_cases))


def test_ties_give_the_midpoint_of_the_optimal_edge(base_seed, count_scale):
    """cost = s·e_j + Aᵀμ with w = A·T0, T0_j on a limit and the rest strictly inside: the optimal
    set is the edge T_j = limit, and taut answers its midpoint. The edge's ends come from HiGHS
    (min and max of the cable that varies most along it, with cable j held on its limit)."""
    failures = []
    sample = cases("edge-tie", base_seed, count_scale)[: P.scaled(150, count_scale)]
    for case in sample:
        p, r, errors = case.problem, case.os, []
        j = p.tie_cable
        if not r.ok:
            continue  # reported by test_ouyang_shang_matches_highs
        limit = p.T0[j]
        if not abs(r.tensions[j] - limit) <= 1e-12 * tension_scale(p):  # on the limit, up to rounding
            errors.append(f"T[{j}] = {r.tensions[j]!r}, the optimal edge has T[{j}] = {limit!r}")
        D = P.null_basis(np.vstack([p.A, np.eye(p.m)[j]]))  # the edge's direction in tension space
        if D.shape[1] != 1:
            errors.append(f"edge direction space of dimension {D.shape[1]}")
        else:
            k = int(np.argmax(np.abs(D[:, 0])))
            lo, hi = p.t_min.copy(), p.t_max.copy()
            lo[j] = hi[j] = limit
            a, b = P.highs_range(p, k, lo, hi)
            mid = 0.5 * (a + b)
            if not abs(r.tensions[k] - mid) <= POINT_TOL * max(1.0, abs(a), abs(b)):
                errors.append(f"T[{k}] = {r.tensions[k]!r}; along the optimal edge T[{k}] ∈ [{a!r}, {b!r}], midpoint {mid!r}")
        if errors:
            failures.append(with_context(case, r, errors))
    assert not failures, fail_report(failures, len(sample))


# --------------------------------------------------------------------------------------------------
# solve_batch gives what solve gives


def _groups(family_cases):
    by = defaultdict(list)
    for case in family_cases:
        by[case.problem.group].append(case)
    return list(by.values())


@pytest.mark.parametrize("threads", [1, 2])
@pytest.mark.parametrize("method", ["ouyang-shang", "feasible-center"])
@pytest.mark.parametrize("family_cases", FAMILIES, indirect=True)
def test_batch_matches_single(family_cases, method, threads):
    failures = []
    for group in _groups(family_cases):
        first = group[0].problem
        for case in group:  # the generator promises shared limits and cost within a group
            q = case.problem
            assert np.array_equal(q.t_min, first.t_min) and np.array_equal(q.t_max, first.t_max)
            assert np.array_equal(q.cost, first.cost) and q.A.shape == first.A.shape
        A = np.stack([c.problem.A for c in group])
        w = np.stack([c.problem.w for c in group])
        out = taut.solve_batch(A, w, first.t_min, first.t_max, first.cost, method=method, threads=threads,
                               warm_start=False)
        assert out.method == method and len(out) == len(group)
        for k, case in enumerate(group):
            single = case.os if method == "ouyang-shang" else case.fc
            Tb, Ts = out.tensions[k], single.tensions
            same_nan = np.array_equal(np.isnan(Tb), np.isnan(Ts))
            close = np.all(np.abs(Tb - Ts)[~np.isnan(Ts)] <= 1e-12 * np.maximum(1.0, np.abs(Ts[~np.isnan(Ts)])))
            errors = []
            if out.status[k] != int(single.status):
                errors.append(f"batch status {out.status[k]}, single {int(single.status)} ({single.status.name})")
            if not (same_nan and close):
                errors.append(f"batch tensions {Tb.tolist()} vs single {Ts.tolist()}")
            if bool(out.ok[k]) != single.ok:
                errors.append("ok differs")
            if single.ok and not (abs(out.objective[k] - single.objective) <= 1e-12 * max(1.0, abs(single.objective))
                                  and abs(out.residual[k] - single.residual) <= 1e-12 * max(1.0, abs(single.residual))):
                errors.append(f"objective/residual {out.objective[k]!r}/{out.residual[k]!r} vs {single.objective!r}/{single.residual!r}")
            if errors:
                failures.append(with_context(case, single, errors))
    assert not failures, fail_report(failures, len(family_cases))


@pytest.mark.parametrize("threads", [1, 2])
@pytest.mark.parametrize("family_cases", FAMILIES, indirect=True)
def test_warm_batch_keeps_the_statuses_and_the_optimum(family_cases, threads):
    """solve_batch with its warm starts (warm_start=True), each group in its generated order: the status
    of solve item by item; ouyang-shang's objective within OBJECTIVE_TOL of HiGHS's optimum (the same
    optimum, or another point of an optimal edge), the limits held exactly and the wrench balanced;
    feasible-center, solved cold by design, solve's bits."""
    failures, unsure = [], []
    for group in _groups(family_cases):
        first = group[0].problem
        A = np.stack([c.problem.A for c in group])
        w = np.stack([c.problem.w for c in group])
        for method in ("ouyang-shang", "feasible-center"):
            out = taut.solve_batch(A, w, first.t_min, first.t_max, first.cost, method=method, threads=threads,
                                   warm_start=True)
            for k, case in enumerate(group):
                p, single = case.problem, case.os if method == "ouyang-shang" else case.fc
                T, errors = out.tensions[k], []
                if out.status[k] != int(single.status):
                    errors.append(f"{method}: warm batch status {out.status[k]}, solve {single.status.name}")
                elif method == "feasible-center" and not np.array_equal(T, single.tensions, equal_nan=True):
                    errors.append(f"feasible-center: batch tensions {T.tolist()} vs solve {single.tensions.tolist()}")
                elif out.ok[k]:
                    if np.any(T < p.t_min) or np.any(T > p.t_max):
                        errors.append(f"{method}: tensions {T.tolist()} outside their limits")
                    res, bound = float(np.max(np.abs(p.A @ T - p.w))), residual_bound(p.A, p.w, T)
                    if not (res <= bound and 0.0 <= out.residual[k] <= bound):
                        errors.append(f"{method}: ‖A·T − w‖∞ = {res:.3g}, reported {out.residual[k]:.3g}, bound {bound:.3g}")
                    ref = case.ref
                    if method == "ouyang-shang" and ref is not None and ref.feasible:
                        finding = objective_finding(case, float(out.objective[k]))
                        if finding == "unsure":
                            unsure.append(case.where())
                        elif finding:
                            errors.append(finding)
                elif not np.all(np.isnan(T)):
                    errors.append(f"{method}: status {out.status[k]} with tensions {T.tolist()}")
                if errors:
                    failures.append(with_context(case, single, errors))
    assert not failures, fail_report(failures, len(family_cases))
    assert_few_unsure(unsure, len(family_cases))


def test_warm_batch_is_a_solver_loop_in_blocks(base_seed, count_scale):
    """A warm batch is one taut.Solver fed the items in order, started afresh every 256 items: the
    same bits, on 1, 2 and 3 threads (so never dependent on how the blocks fall to the threads)."""
    family = cases("spatial-6x8", base_seed, count_scale)
    p = family[0].problem
    A = np.stack([c.problem.A for c in family] * 3)  # several blocks
    w = np.stack([c.problem.w for c in family] * 3)
    assert len(A) > 2 * 256
    for method in ("ouyang-shang", "simplex", "min-norm", "centroid"):
        loop_status, loop_tensions = [], []
        for k in range(len(A)):
            if k % 256 == 0:
                solver = taut.Solver((p.n, p.m), p.t_min, p.t_max, p.cost, method=method)
            r = solver.solve(A[k], w[k])
            loop_status.append(int(r.status))
            loop_tensions.append(np.array(r.tensions))
        for threads in (1, 2, 3):
            out = taut.solve_batch(A, w, p.t_min, p.t_max, p.cost, method=method, threads=threads, warm_start=True)
            assert out.status.tolist() == loop_status, (method, threads)
            assert np.array_equal(out.tensions, np.array(loop_tensions), equal_nan=True), (method, threads)


def test_large_batch_on_two_threads(base_seed, count_scale):
    """Every spatial matrix of the family in one batch (limits and cost of its first group), large
    enough to be split over two workers: the same answers as solve, item by item."""
    family = cases("spatial-6x8", base_seed, count_scale)
    p = family[0].problem
    A = np.stack([c.problem.A for c in family])
    w = np.stack([c.problem.w for c in family])
    for method in ("ouyang-shang", "feasible-center"):
        out = taut.solve_batch(A, w, p.t_min, p.t_max, p.cost, method=method, threads=2, warm_start=False)
        for k in range(len(family)):
            single = taut.solve(A[k], w[k], p.t_min, p.t_max, p.cost, method=method)
            assert out.status[k] == int(single.status), k
            assert np.array_equal(out.tensions[k], single.tensions, equal_nan=True), k


def test_batch_with_one_wrench_for_all(base_seed, count_scale):
    """w of shape (n,) is used for every item, the same as repeating it."""
    group = next(g for g in _groups(cases("spatial-6x8", base_seed, count_scale)) if len(g) >= 2)
    p = group[0].problem
    A = np.stack([c.problem.A for c in group])
    shared = taut.solve_batch(A, p.w, p.t_min, p.t_max, p.cost, method="ouyang-shang", threads=2, warm_start=False)
    repeated = taut.solve_batch(A, np.tile(p.w, (len(group), 1)), p.t_min, p.t_max, p.cost, method="ouyang-shang",
                                threads=2, warm_start=False)
    assert np.array_equal(shared.status, repeated.status)
    assert np.array_equal(shared.tensions, repeated.tensions, equal_nan=True)
    for k in range(len(group)):
        single = taut.solve(A[k], p.w, p.t_min, p.t_max, p.cost, method="ouyang-shang")
        assert shared.status[k] == int(single.status)
        assert np.array_equal(shared.tensions[k], single.tensions, equal_nan=True)


def test_default_count_is_at_least_ten_thousand():
    total = sum(count for _, count in P.FAMILIES.values())
    assert total >= 10_000, total


# --------------------------------------------------------------------------------------------------
# The two methods share the reduction and the tolerance: they must agree on feasibility.


def test_methods_agree_on_feasibility_just_outside_a_single_point():
    """A·T = w with A = [−2, 1, −0.01] (n = 1, m = 3) and 1 ≤ T ≤ 540: w = −1084.4 is the least
    wrench the cables reach, at the single point T = (540, 1, 540). A wrench δ below it is
    infeasible by δ/3.01 N in the max-norm — within taut's feasibility tolerance (1e-10 × 542 N)
    for the δ below — so either both methods answer T ≈ (540, 1, 540) or both say INFEASIBLE."""
    A = np.array([[-2.0, 1.0, -0.01]])
    for delta in (0.0, 1e-12, 1e-10, 1e-9, 1e-8, 1e-7):
        w = np.array([-1084.4 - delta])
        os_ = taut.solve(A, w, 1.0, 540.0, method="ouyang-shang")
        fc = taut.solve(A, w, 1.0, 540.0, method="feasible-center")
        assert os_.ok == fc.ok, (
            f"δ = {delta:g}: ouyang-shang {os_.status.name}, feasible-center {fc.status.name} "
            f"(tensions {fc.tensions.tolist()}, residual {fc.residual:.3g})"
        )


def test_methods_agree_on_feasibility_near_the_boundary(base_seed, count_scale, report):
    """Single-point polygons (w on the boundary of the reachable wrenches, constructed exactly) with
    w moved by ±s·‖w‖∞ in a random direction, s = 1e-12 … 1e-6: on one side the polygon is a tiny
    triangle, on the other empty by about s·‖w‖∞ — tolerance-sized, so either verdict is defensible,
    but ouyang-shang and feasible-center work on the same reduced problem with the same tolerance
    and must give the same one."""
    rng = P.family_rng(base_seed, "near-boundary")
    problems = P.degenerate_polygon_family(point=True)(rng, P.scaled(300, count_scale))
    disagree, verdicts = [], Counter()
    for p in problems:
        d = rng.normal(size=p.n)
        d /= np.linalg.norm(d)
        for s in (1e-12, 1e-10, 1e-8, 1e-6):
            for sign in (1.0, -1.0):
                w = p.w + sign * s * max(1.0, float(np.max(np.abs(p.w)))) * d
                a = taut.solve(p.A, w, p.t_min, p.t_max, p.cost, method="ouyang-shang")
                b = taut.solve(p.A, w, p.t_min, p.t_max, p.cost, method="feasible-center")
                verdicts[s, a.ok, b.ok] += 1
                if a.ok != b.ok:
                    q = P.Problem(p.A, w, p.t_min, p.t_max, p.cost)
                    disagree.append(f"{p.label}, s = {s:g}: ouyang-shang {a.status.name}, feasible-center "
                                    f"{b.status.name} {b.tensions.tolist()}\n{q.reproducer()}")
    report("ouyang-shang / feasible-center verdicts near the boundary (s, OS ok, FC ok: count)",
           [f"{s:g} {a} {b}: {v}" for (s, a, b), v in sorted(verdicts.items())])
    assert not disagree, fail_report(disagree, 8 * len(problems))
