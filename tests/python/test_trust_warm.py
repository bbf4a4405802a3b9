"""The trust families of test_trust walked with warm starts: every status must stay true when the
solver starts from the previous step's basis, vertex, certificate, active set or free cables.

test_trust solves every problem cold. A warm start takes other paths (the basis vertex of the
Ouyang–Shang solve, the simplex from a basis, the certificate hint, the QP's active set), and each
of those must give the optimum or nothing. Here every problem p of every family of families.py is
walked from its wrench w to a wrench pushed out of reach (families.pushed_out: a Farkas
certificate by construction) and back, through one ``taut.Solver`` per method:

* with A held (the Solver keeps its factors), and with A moving by a relative 1e-6 a step;
* and with ``taut.solve(..., warm_start=...)`` handed the previous problem's result (another
  matrix, the same sizes): a warm start that is wrong by construction.

Every answer at every step is held to oracle.RULES against the HiGHS oracle, as in test_trust.

    pytest tests/python/test_trust_warm.py --count-scale 10   # ten times as many walks
"""

from __future__ import annotations

from collections import Counter

import numpy as np
import pytest

import families as F
import oracle as O
import problems as P
import taut

COUNT = 48  # problems per family at --count-scale 1: four of each size
# Where a step's wrench lies between w (0) and the pushed-out wrench (1): in, out, beyond and back.
PATH = (0.0, 0.5, 0.9, 1.0, 1.5, 1.0, 0.6, 0.2, 0.0)
WARM_METHODS = ("ouyang-shang", "simplex")  # the methods taut.solve warm-starts
MAX_REPORTED = 4


def describe(family, label, step, A, w, p, method, r, finding, o) -> str:
    text = "; ".join(f"[{rule}] {why}" for rule, why in finding.violations)
    q = P.Problem(A, w, p.t_min, p.t_max, p.cost)
    return (f"{family} {label} step {step}, method {method!r}: {text}\ntaut: {r.status.name}, tensions "
            f"{np.asarray(r.tensions).tolist()}\noracle: s* in [{o.margin_low!r}, {o.margin_high!r}], LP "
            f"{o.lp_status} {o.lp_objective!r}\n" + q.reproducer())


def walk(family: str, p: P.Problem, out: P.Problem, rng, moving: bool, failures: list, rules: Counter) -> int:
    """One walk of p: a Solver per method, every step checked; returns the number of answers checked."""
    methods = F.methods_for(p.n, p.m)
    solvers = {m: taut.Solver((p.n, p.m), p.t_min, p.t_max, p.cost, method=m) for m in methods}
    ill = family in F.ILL_CONDITIONED_FAMILIES
    A = p.A.copy()
    checked = 0
    for step, s in enumerate(PATH):
        if moving and step:
            A = A * (1.0 + 1e-6 * rng.uniform(-1.0, 1.0, A.shape))
        w = p.w + s * (out.w - p.w)
        results = {m: solvers[m].solve(A, w) for m in methods}
        o = O.oracle(A, w, p.t_min, p.t_max, p.cost)
        for method, finding in O.check_all(A, w, p.t_min, p.t_max, p.cost, o, results, ill).items():
            checked += 1
            rules.update(rule for rule, _ in finding.violations)
            if finding.violations:
                label = f"{p.label} ({'A moving' if moving else 'A held'}, s = {s})"
                failures.append(describe(family, label, step, A, w, p, method, results[method], finding, o))
    return checked


def base_families():
    return [name for name in F.FAMILIES if not name.endswith("-infeasible")]


@pytest.mark.parametrize("family", base_families())
def test_warm_walks_keep_every_status_true(family, base_seed, count_scale):
    problems = F.generate(family, base_seed, P.scaled(COUNT, count_scale))
    rng = np.random.default_rng([base_seed, len(family)])
    failures, rules, checked = [], Counter(), 0
    for p in problems:
        out = F.pushed_out(rng, p)
        for moving in (False, True):
            checked += walk(family, p, out, rng, moving, failures, rules)
    assert checked >= len(problems) * 2 * len(PATH) * 3
    shown = "\n\n".join(failures[:MAX_REPORTED])
    assert not failures, (f"{len(failures)} of {checked} warm answers break a rule ({dict(rules)}); the first "
                          f"{min(len(failures), MAX_REPORTED)}:\n\n{shown}")


@pytest.mark.parametrize("family", F.FAMILIES)
def test_a_wrong_warm_start_changes_no_verdict(family, base_seed, count_scale):
    """taut.solve warm-started from the previous problem of the same size (another A, other limits):
    every answer still meets the rules, and has the status of the cold solve."""
    problems = F.generate(family, base_seed, P.scaled(COUNT, count_scale))
    ill = family in F.ILL_CONDITIONED_FAMILIES
    previous: dict = {}
    failures, rules, warmed = [], Counter(), 0
    for p in problems:
        methods = [m for m in WARM_METHODS if m in F.methods_for(p.n, p.m)]
        cold = {m: taut.solve(*p.args(), method=m) for m in methods}
        hints = {m: previous.get((p.n, p.m, m)) for m in methods}
        warm = {m: taut.solve(*p.args(), method=m, warm_start=hints[m]) for m in methods}
        warmed += sum(h is not None for h in hints.values())
        o = O.oracle(*p.args())
        for method, finding in O.check_all(*p.args(), o, warm, ill).items():
            violations = list(finding.violations)
            if warm[method].status != cold[method].status:
                violations.append(("cold", f"cold {cold[method].status.name}, warm {warm[method].status.name}"))
            rules.update(rule for rule, _ in violations)
            if violations:
                failures.append(describe(family, p.label, 0, p.A, p.w, p, method, warm[method],
                                         O.Finding(violations), o))
        for m in methods:
            previous[(p.n, p.m, m)] = warm[m]
    assert warmed >= len(problems) // 2, f"only {warmed} warm-started solves"
    shown = "\n\n".join(failures[:MAX_REPORTED])
    assert not failures, (f"{len(failures)} warm answers break a rule ({dict(rules)}); the first "
                          f"{min(len(failures), MAX_REPORTED)}:\n\n{shown}")


@pytest.mark.parametrize("family", F.FAMILIES)
def test_warm_batches_give_the_cold_statuses(family, base_seed, count_scale):
    """Each problem's walk (A moving) as one solve_batch, warm (warm_start=True) and cold: the same status
    at every step for every method (the cold ones are held to the oracle by test_trust), and every
    warm success within its limits with the residual the batch reports."""
    problems = F.generate(family, base_seed, P.scaled(COUNT, count_scale))
    rng = np.random.default_rng([base_seed, len(family), 1])
    failures, items = [], 0
    for p in problems:
        out = F.pushed_out(rng, p)
        A, stacked = p.A.copy(), []
        for step, s in enumerate(PATH):
            if step:
                A = A * (1.0 + 1e-6 * rng.uniform(-1.0, 1.0, A.shape))
            stacked.append((A.copy(), p.w + s * (out.w - p.w)))
        As, ws = np.stack([a for a, _ in stacked]), np.stack([w for _, w in stacked])
        for method in F.methods_for(p.n, p.m):
            warm = taut.solve_batch(As, ws, p.t_min, p.t_max, p.cost, method=method, threads=1, warm_start=True)
            cold = taut.solve_batch(As, ws, p.t_min, p.t_max, p.cost, method=method, threads=1, warm_start=False)
            items += len(As)
            for k in range(len(As)):
                T = warm.tensions[k]
                if warm.status[k] != cold.status[k]:
                    failures.append(f"{p.label} step {k} {method}: warm {taut.Status(warm.status[k]).name}, "
                                    f"cold {taut.Status(cold.status[k]).name}")
                elif warm.ok[k] and (np.any(T < p.t_min) or np.any(T > p.t_max) or
                                     not abs(float(np.max(np.abs(As[k] @ T - ws[k]))) - warm.residual[k]) <=
                                     1e-12 * (1.0 + float(np.max(np.abs(ws[k]))) + float(np.max(np.abs(As[k]) @ np.abs(T))))):
                    failures.append(f"{p.label} step {k} {method}: tensions {T.tolist()} outside their limits "
                                    f"or residual {warm.residual[k]!r} not ‖A·T − w‖∞")
    assert items >= len(problems) * len(PATH)
    shown = "\n".join(failures[:MAX_REPORTED])
    assert not failures, f"{len(failures)} of {items} warm batch items differ:\n{shown}"


def test_a_warm_batch_may_decide_where_solve_refuses():
    """The documented difference (batch.hpp): a rank-deficient item right after an infeasible one is
    proved INFEASIBLE by its neighbour's Farkas vector, where solve refuses it (RANK_DEFICIENT) —
    and the claim is true (HiGHS: infeasible); warm_start=False keeps solve's status."""
    A0 = np.array([[1.0, 1.0, -1.0, -1.0], [1.0, -1.0, 1.0, -1.0]])
    for second_row in (np.zeros(4), 2.0 * A0[0]):  # rank 1: a zero row, a multiple of the first
        A1 = np.array([A0[0], second_row])
        A, w = np.stack([A0, A1]), np.array([1000.0, 0.0])  # beyond 4 cables of 100 N
        for method in ("ouyang-shang", "simplex", "min-norm"):
            single = taut.solve(A1, w, 1.0, 100.0, method=method)
            assert single.status == taut.Status.RANK_DEFICIENT, method
            cold = taut.solve_batch(A, w, 1.0, 100.0, method=method)
            warm = taut.solve_batch(A, w, 1.0, 100.0, method=method, warm_start=True)
            assert [taut.Status(s) for s in cold.status] == [taut.Status.INFEASIBLE, taut.Status.RANK_DEFICIENT]
            assert [taut.Status(s) for s in warm.status] == [taut.Status.INFEASIBLE] * 2, method
            assert O.oracle(A1, w, 1.0, 100.0, np.ones(4), min_norm=False).lp_status == "infeasible"
