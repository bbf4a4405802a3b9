"""Every status taut prints must be true (issue 9): the families of families.py against the oracle
of oracle.py, every method that takes the size, and the issue's five reproductions as regressions.

What is asserted, problem by problem and method by method, is oracle.RULES (oracle.check): every
success verifies independently, failures have NaN tensions, INFEASIBLE only when s* < 1e-9·scale
and never where another method's answer verifies, an answer whenever s* > 1e-6·scale and
INFEASIBLE whenever s* < −1e-6·scale (METHOD_FAILED from the two heuristics, ILL_CONDITIONED on the
near-singular families and RANK_DEFICIENT where numpy finds rank(A) < n are honest too), and the
exact methods' objectives within 1e-9 of the oracle's. ``scripts/trust_table.py`` counts the same
rules on larger sets.

    pytest tests/python/test_trust.py --count-scale 10   # ten times as many problems per family
"""

from __future__ import annotations

from collections import Counter
from dataclasses import dataclass

import numpy as np
import pytest

import families as F
import oracle as O
import problems as P
import taut

COUNT = 240  # problems per family at --count-scale 1
MAX_REPORTED = 4
METHODS = [info["name"] for info in taut.methods()]


@dataclass
class Case:
    problem: P.Problem
    oracle: O.Oracle
    results: dict  # method → taut.Result, for the methods that take the size
    findings: dict  # method → oracle.Finding


def solve_case(p: P.Problem) -> Case:
    o = O.oracle(*p.args())
    results = {m: taut.solve(*p.args(), method=m) for m in F.methods_for(p.n, p.m)}
    return Case(p, o, results, O.check_all(*p.args(), o, results, p.family in F.ILL_CONDITIONED_FAMILIES))


_CACHE: dict = {}


def cases(family: str, seed: int, scale: float) -> list[Case]:
    key = (family, seed, scale)
    if key not in _CACHE:
        _CACHE[key] = [solve_case(p) for p in F.generate(family, seed, P.scaled(COUNT, scale))]
    return _CACHE[key]


def describe(case: Case, method: str, finding: O.Finding, index: int | None = None) -> str:
    p, r, o = case.problem, case.results[method], case.oracle
    where = f"{p.family}[{index}] " if index is not None else ""
    return (
        f"{where}{p.label}, method {method!r}: " + "; ".join(f"[{rule}] {text}" for rule, text in finding.violations)
        + f"\ntaut: {r.status.name}, tensions {r.tensions.tolist()}\noracle: s* in [{o.margin_low!r}, "
        f"{o.margin_high!r}], LP {o.lp_status} {o.lp_objective!r}, scale {o.scale!r} {o.note}\n" + p.reproducer()
    )


@pytest.mark.parametrize("method", METHODS)
@pytest.mark.parametrize("family", F.FAMILIES)
def test_every_status_is_true(family, method, base_seed, count_scale):
    family_cases = [c for c in cases(family, base_seed, count_scale) if method in c.results]
    assert family_cases, f"no problem of {family} has a size that {method} takes"
    failures, rules = [], Counter()
    for i, case in enumerate(family_cases):
        finding = case.findings[method]
        rules.update(rule for rule, _ in finding.violations)
        if finding.violations:
            failures.append(describe(case, method, finding, i))
    shown = "\n\n".join(failures[:MAX_REPORTED])
    assert not failures, (
        f"{len(failures)} of {len(family_cases)} problems break a rule ({dict(rules)}); the first "
        f"{min(len(failures), MAX_REPORTED)}:\n\n{shown}"
    )


def test_infeasible_families_are_clearly_infeasible(base_seed, count_scale):
    """The pushed-out wrenches carry a Farkas certificate by construction: the oracle must find
    s* < −1e-6·scale on every one, or the '-infeasible' families test nothing."""
    for family in F.FAMILIES:
        if family.endswith("-infeasible"):
            not_clear = [c.problem.label for c in cases(family, base_seed, count_scale) if not c.oracle.clearly_infeasible()]
            assert not not_clear, f"{family}: {len(not_clear)} problems not clearly infeasible, e.g. {not_clear[:3]}"


def test_feasible_families_are_feasible(base_seed, count_scale):
    """w = A·T0 with T0 within the limits: the oracle's s* is never below the boundary band."""
    for family in F.FAMILIES:
        if not family.endswith("-infeasible"):
            bad = [c.problem.label for c in cases(family, base_seed, count_scale)
                   if c.oracle.margin_high < -O.INFEASIBLE_BAND * c.oracle.scale]
            assert not bad, f"{family}: {len(bad)} problems with s* < −1e-9·scale, e.g. {bad[:3]}"


# --------------------------------------------------------------------------------------------------
# The reproductions of issue 9, as regression tests: every method on each, against the oracle.


def check_all_methods(A, w, t_min, t_max, cost=None, ill_conditioned_allowed=False) -> dict:
    """Run every method that takes the size; assert oracle.RULES; return the results by method."""
    A, w = np.asarray(A, dtype=float), np.asarray(w, dtype=float)
    cost = np.ones(A.shape[1]) if cost is None else cost
    o = O.oracle(A, w, t_min, t_max, cost)
    results = {m: taut.solve(A, w, t_min, t_max, cost, method=m) for m in F.methods_for(*A.shape)}
    broken = []
    for method, finding in O.check_all(A, w, t_min, t_max, cost, o, results, ill_conditioned_allowed).items():
        broken += [f"{method}: {results[method].status.name}: [{rule}] {text}" for rule, text in finding.violations]
    assert not broken, "\n".join(broken)
    return results


def test_reproduction_1_max_margin_with_one_huge_limit():
    A = np.array([[1.55, 0.55, -0.51, -0.18, 0.54], [1.94, -0.27, -0.24, 1.0, -0.89], [-0.29, 0.88, 0.58, 0.09, 0.67]])
    w = np.array([164.336, 143.684, 107.165])
    t_min, t_max = np.ones(5), np.array([1e12, 100, 100, 100, 100.0])
    o = O.oracle(A, w, t_min, t_max, np.ones(5))
    assert o.margin_precise and abs(o.max_margin - 39.7486) < 1e-3, o  # the HiGHS figure
    r = check_all_methods(A, w, t_min, t_max)["max-margin"]
    assert r.status == taut.Status.OPTIMAL
    assert abs(r.margin - o.max_margin) <= 1e-9 * o.max_margin, (r.margin, o.max_margin)


SQUARE = np.array([[1.0, -1.0, -1.0, 1.0], [1.0, 1.0, -1.0, -1.0]]) / np.sqrt(2.0)
SQUARE_T_MAX = np.array([100.0, 100.0, 100.0, 1e12])


@pytest.mark.parametrize("w", [(0.0, -100.0), (30.0, 20.0)])
def test_reproduction_2_wide_limits_feasible(w):
    """Fat polygons: every method but the two heuristics answers, and the exact ones optimally."""
    o = O.oracle(SQUARE, np.array(w), 1.0, SQUARE_T_MAX, np.ones(4))
    assert o.clearly_feasible()
    results = check_all_methods(SQUARE, w, 1.0, SQUARE_T_MAX)
    for method in ("simplex", "min-norm", "max-margin", "ouyang-shang", "auto", "centroid", "feasible-center"):
        assert results[method].ok, (method, results[method].status.name)


def test_reproduction_2_wide_limits_infeasible():
    """w = (0, −150) is out of reach (s* ≈ −3.5 N): INFEASIBLE from every method but the heuristics."""
    w = np.array([0.0, -150.0])
    assert O.oracle(SQUARE, w, 1.0, SQUARE_T_MAX, np.ones(4)).clearly_infeasible()
    results = check_all_methods(SQUARE, w, 1.0, SQUARE_T_MAX)
    for method, r in results.items():
        if method not in O.HEURISTICS:
            assert r.status == taut.Status.INFEASIBLE, (method, r.status.name)


def test_certificates_prove_infeasibility_and_nothing_else():
    """The certificate rule has teeth: taut's Farkas vector for w = (0, −150) proves it in long
    double, the zero vector and a vector with a wrong sign do not, and at a feasible wrench no vector
    can (the rule is checked on every INFEASIBLE answer of every family above)."""
    w = np.array([0.0, -150.0])
    lo, hi = np.full(4, 1.0), np.asarray(SQUARE_T_MAX, dtype=float) * np.ones(4)
    y = taut.solve(SQUARE, w, lo, hi).certificate
    assert y is not None and O.farkas_gap(SQUARE, w, lo, hi, y) > 1.0  # s* ≈ −3.5 N: newtons, not rounding
    assert not O.farkas_gap(SQUARE, w, lo, hi, np.zeros(2)) > 0
    assert not O.farkas_gap(SQUARE, w, lo, hi, y * np.array([1.0, -1.0])) > 0
    feasible = taut.solve(SQUARE, np.array([0.0, -5.0]), lo, hi)
    assert feasible.ok and feasible.certificate is None
    assert not O.farkas_gap(SQUARE, np.array([0.0, -5.0]), lo, hi, y) > 0


def test_reproduction_3_min_norm_on_a_degenerate_set():
    A = np.array([1.841795382135188, -0.067633272158395735, 1.1850196302431564, -0.53686849540965242, -0.1240314553365334,
                  -0.030773289745300015, -0.89290403746949276, -1.3423296262580136, -0.51197121413363222, -1.8064489462105349,
                  -1.5197398614312569, 0.44673095781504024, -2.0529952496777288, -0.2827364215214444, -0.65705193365055747,
                  0.60989685799113846, 0.026082337020822539, 1.1000411339038838, -0.36059848473094785, 0.35150054917911272,
                  -0.55978670732912683]).reshape(3, 7)
    w = np.array([377.610452327666, -598.26748495134439, 21.1651401832376])
    t_min = np.array([3.6476332174576189, 0.28285394457996638, 9.493858855922694, 2.9751590145980855, 17.934673801688817,
                      10.007938273487158, 0.092135148833330072])
    t_max = np.array([357.36347779461039, 40.498984682248206, 297.17910838172685, 81.068696118783905, 263.86018985496133,
                      293.1106816201775, 354.38304163689367])
    results = check_all_methods(A, w, t_min, t_max)
    assert results["min-norm"].status == taut.Status.OPTIMAL


def test_reproduction_5_centroid_of_a_segment():
    """Cable 1 has t_min = t_max = 1: the polygon is the segment T = (1, 1, T2, 4 − T2), 1 ≤ T2 ≤ 3,
    and its centroid is its midpoint (1, 1, 2, 2)."""
    A = np.array([[-2.0, -2.0, -1.0, -1.0], [0.0, -1.0, -1.0, -1.0]])
    w, t_max = np.array([-8.0, -5.0]), np.array([100.0, 1.0, 100.0, 100.0])
    r = check_all_methods(A, w, 1.0, t_max)["centroid"]
    assert r.status == taut.Status.FEASIBLE
    assert np.max(np.abs(r.tensions - [1.0, 1.0, 2.0, 2.0])) <= 1e-12, r.tensions


def test_reproduction_4_near_singular_is_never_confidently_infeasible(base_seed):
    """cond(A) near 1e8 and w = A·T0 with T0 strictly inside the limits: ouyang-shang and simplex
    solve it (or say ILL_CONDITIONED), never INFEASIBLE — on a fixed sample of 20 problems for
    every size with r = 2 and 3 (the issue's reproduction is a rate: about one in five at 1e8)."""
    rng = np.random.default_rng([base_seed, 4])
    broken = []
    for n in (2, 3, 6):
        for r in (2, 3):
            for _ in range(20):
                A = F.conditioned(rng, n, n + r, 10.0 ** rng.uniform(7.5, 8.0))
                t_min, t_max, _ = P.random_limits(rng, n + r, "per-cable")
                T0 = P.point_within(rng, t_min, t_max, margin=0.05)
                w = A @ T0
                o = O.oracle(A, w, t_min, t_max, np.ones(n + r), min_norm=False)
                for method in ("ouyang-shang", "simplex"):
                    if method in F.methods_for(n, n + r):
                        res = taut.solve(A, w, t_min, t_max, method=method)
                        finding = O.check(A, w, t_min, t_max, np.ones(n + r), o, method, res, True)
                        verdicts = [v for v in finding.violations if v[0] != "objective"]  # the families check those
                        if res.status == taut.Status.INFEASIBLE or verdicts:
                            broken.append(f"{method} {res.status.name} {verdicts}\n"
                                          + P.Problem(A, w, t_min, t_max, np.ones(n + r)).reproducer())
    assert not broken, f"{len(broken)} answers:\n\n" + "\n\n".join(broken[:4])
