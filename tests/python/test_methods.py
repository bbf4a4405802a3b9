"""Every method against scipy's HiGHS and against each other, on random problems with r = 1 … 6.

- Exact methods (simplex, auto, interval for r = 1, ouyang-shang for r = 2): the same status as
  HiGHS and the same objective to 1e-9 relative; RANK_DEFICIENT for a rank-deficient A.
- Ouyang–Shang and the simplex agree on every r = 2 problem.
- Closed forms: every success balances the wrench within the limits (and HiGHS finds the problem
  feasible); every other answer is METHOD_FAILED (RANK_DEFICIENT for a rank-deficient A).
- The stored reference solutions (tests/data/, made by scripts/make_reference.py) still hold.

Seed and size come from the pytest options --seed and --count-scale (conftest.py): there are
round(PROBLEMS_PER_KIND × count scale), at least 1, problems of each kind for each (n, r).
"""

from __future__ import annotations

import functools
from pathlib import Path

import numpy as np
import pytest

import taut
from taut import Status

pytest.importorskip("scipy")

from random_problems import KINDS, highs, problem_set  # noqa: E402

PROBLEMS_PER_KIND = 4
DOFS = (2, 3, 6)
REDUNDANCIES = (1, 2, 3, 4, 5, 6)
RELATIVE = 1e-9
DATA = Path(__file__).resolve().parents[1] / "data"


@pytest.fixture(scope="module")
def settings(base_seed, count_scale):
    return base_seed, max(1, round(PROBLEMS_PER_KIND * count_scale))


@functools.lru_cache(maxsize=None)
def _cases(seed: int, count: int, n: int, r: int):
    """The problem set for (n, r) with HiGHS's answer for each."""
    return [(p, *highs(p)) for p in problem_set(seed, n, r, count)]


def _solve(p, method, **kwargs):
    return taut.solve(p["A"], p["w"], p["t_min"], p["t_max"], p["cost"], method=method, **kwargs)


def _exact_methods(r: int):
    return ["simplex", "auto"] + (["interval"] if r == 1 else []) + (["ouyang-shang"] if r == 2 else [])


def _same_objective(a: float, b: float) -> bool:
    return abs(a - b) <= RELATIVE * max(1.0, abs(b))


def _verdict(p, reference: str, objective: float, result) -> str | None:
    """Why result disagrees with HiGHS's (reference, objective), or None when it agrees."""
    if p["kind"] == "rank-deficient":
        return None if result.status == Status.RANK_DEFICIENT else f"{result.status.name}, expected RANK_DEFICIENT"
    if reference == "optimal":
        if result.status != Status.OPTIMAL:
            return f"{result.status.name}, HiGHS optimal {objective!r}"
        if not _same_objective(result.objective, objective):
            return f"objective {result.objective!r}, HiGHS {objective!r}"
        return None
    if reference == "infeasible":
        return None if result.status == Status.INFEASIBLE else f"{result.status.name}, HiGHS infeasible"
    return f"HiGHS gave no verdict: {reference}"


def _balances_within_limits(p, T) -> bool:
    A, w = p["A"], p["w"]
    scale = 1.0 + np.abs(w).max() + (np.abs(A) @ np.abs(T)).max()
    return bool(np.all(T >= p["t_min"]) and np.all(T <= p["t_max"]) and np.abs(A @ T - w).max() <= 1e-9 * scale)


@pytest.mark.parametrize("r", REDUNDANCIES)
@pytest.mark.parametrize("n", DOFS)
def test_exact_methods_match_highs(settings, n, r):
    seed, count = settings
    cases = _cases(seed, count, n, r)
    failures, statuses = [], set()
    for index, (p, reference, objective) in enumerate(cases):
        for method in _exact_methods(r):
            result = _solve(p, method)
            statuses.add(result.status)
            why = _verdict(p, reference, objective, result)
            if why:
                failures.append(f"#{index} {p['kind']} {method}: {why}")
    assert not failures, f"{len(failures)} disagreements (seed {seed}):\n" + "\n".join(failures[:20])
    assert {Status.OPTIMAL, Status.INFEASIBLE, Status.RANK_DEFICIENT} <= statuses
    assert len(cases) == count * len(KINDS)


@pytest.mark.parametrize("n", DOFS)
def test_ouyang_shang_and_simplex_agree(settings, n):
    seed, count = settings
    failures = []
    for index, (p, _, _) in enumerate(_cases(seed, count, n, 2)):
        os_, sx = _solve(p, "ouyang-shang"), _solve(p, "simplex")
        if os_.status != sx.status or (os_.ok and not _same_objective(sx.objective, os_.objective)):
            failures.append(f"#{index} {p['kind']}: {os_.status.name} {os_.objective!r} vs {sx.status.name} {sx.objective!r}")
    assert not failures, "\n".join(failures[:20])


@pytest.mark.parametrize("r", REDUNDANCIES)
@pytest.mark.parametrize("n", DOFS)
def test_closed_forms_never_report_violated_limits(settings, n, r):
    seed, count = settings
    failures = []
    for index, (p, reference, _) in enumerate(_cases(seed, count, n, r)):
        for method in ("closed-form", "improved-closed-form"):
            result = _solve(p, method)
            where = f"#{index} {p['kind']} {method}"
            if result.ok:
                if result.status != Status.FEASIBLE:
                    failures.append(f"{where}: success status {result.status.name}")
                if not _balances_within_limits(p, result.tensions):
                    failures.append(f"{where}: success with tensions {result.tensions} that fail A·T = w or the limits")
                if reference != "optimal" or p["kind"] == "rank-deficient":
                    failures.append(f"{where}: success where HiGHS says {reference} (kind {p['kind']})")
            else:
                expected = Status.RANK_DEFICIENT if p["kind"] == "rank-deficient" else Status.METHOD_FAILED
                if result.status != expected:
                    failures.append(f"{where}: {result.status.name}, expected {expected.name}")
                if not np.isnan(result.tensions).all():
                    failures.append(f"{where}: failure with tensions that are not NaN")
    assert not failures, "\n".join(failures[:20])


def test_improved_closed_form_covers_at_least_the_closed_form(settings):
    seed, count = settings
    covered = {"closed-form": 0, "improved-closed-form": 0}
    for n in DOFS:
        for r in REDUNDANCIES:
            for p, reference, _ in _cases(seed, count, n, r):
                ok = {m: _solve(p, m).ok for m in covered}
                assert not ok["closed-form"] or ok["improved-closed-form"], "the first pass is the closed form itself"
                for m in covered:
                    covered[m] += ok[m]
    assert 0 < covered["closed-form"] < covered["improved-closed-form"]


def test_closed_form_is_potts_formula():
    rng = np.random.default_rng(4)
    for n, m in ((2, 4), (3, 5), (6, 8), (6, 13)):
        A = rng.standard_normal((n, m))
        mid = np.full(m, 250.0)
        w = A @ rng.uniform(100.0, 400.0, m)
        result = taut.solve(A, w, 0.0, 500.0, method="closed-form")
        pott = mid + np.linalg.pinv(A) @ (w - A @ mid)
        if result.ok:
            np.testing.assert_allclose(result.tensions, pott, rtol=1e-10, atol=1e-9)
        else:
            assert result.status == Status.METHOD_FAILED and ((pott < 0) | (pott > 500)).any()


def _reference_files():
    return sorted(DATA.glob("lp_reference_n*.npz"))


def test_reference_files_exist():
    assert [f.name for f in _reference_files()] == [f"lp_reference_n{n}.npz" for n in DOFS]


@pytest.mark.parametrize("path", _reference_files(), ids=lambda p: p.stem)
def test_stored_reference_solutions(path):
    data = np.load(path)
    checked = 0
    for r in REDUNDANCIES:
        key = f"r{r}"
        if f"{key}_A" not in data:
            continue
        A, w, lo, hi, cost = (data[f"{key}_{name}"] for name in ("A", "w", "t_min", "t_max", "cost"))
        kinds, statuses, objectives = data[f"{key}_kind"], data[f"{key}_status"], data[f"{key}_objective"]
        for i in range(len(A)):
            p = {"A": A[i], "w": w[i], "t_min": lo[i], "t_max": hi[i], "cost": cost[i], "kind": str(kinds[i])}
            for method in _exact_methods(r):
                why = _verdict(p, str(statuses[i]), float(objectives[i]), _solve(p, method))
                assert why is None, f"{path.name} r = {r} #{i} {p['kind']} {method}: {why}"
                checked += 1
    assert checked > 0


def test_regressions():
    data = np.load(DATA / "lp_regressions.npz")
    cases = sorted({key.split("_")[0] for key in data.files})
    assert cases
    for case in cases:
        p = {name: data[f"{case}_{name}"] for name in ("A", "w", "t_min", "t_max", "cost")}
        p["kind"] = str(data[f"{case}_kind"])
        n, m = p["A"].shape
        for method in _exact_methods(m - n):
            why = _verdict(p, str(data[f"{case}_status"]), float(data[f"{case}_objective"]), _solve(p, method))
            assert why is None, f"{data[f'{case}_origin']} ({method}): {why}"


def test_batch_accepts_every_method():
    rng = np.random.default_rng(9)
    for name in (m["name"] for m in taut.methods()):
        r = 1 if name == "interval" else 2 if name in ("ouyang-shang", "feasible-center", "centroid") else 4
        n, m, k = 3, 3 + r, 40
        A = rng.standard_normal((k, n, m))
        T0 = rng.uniform(10.0, 90.0, (k, m))
        w = np.einsum("knm,km->kn", A, T0)
        w[::5] *= 50.0  # some infeasible
        cold = taut.solve_batch(A, w, 1.0, 100.0, method=name, threads=2, warm_start=False)
        warm = taut.solve_batch(A, w, 1.0, 100.0, method=name, threads=2, warm_start=True)  # from unrelated items
        for i in range(k):
            one = taut.solve(A[i], w[i], 1.0, 100.0, method=name)
            assert cold.status[i] == warm.status[i] == int(one.status), (name, i)
            if one.ok:
                np.testing.assert_array_equal(cold.tensions[i], one.tensions)  # cold: solve's bits
                np.testing.assert_allclose(warm.tensions[i], one.tensions, rtol=0.0, atol=1e-9 * 100.0, err_msg=name)
        assert cold.method == warm.method == taut.solve(A[0], w[0], 1.0, 100.0, method=name).method


def test_methods_lists_every_method():
    listed = {m["name"]: m for m in taut.methods()}
    assert set(listed) == {"auto", "ouyang-shang", "feasible-center", "simplex", "interval", "closed-form", "improved-closed-form",
                           "min-norm", "centroid", "max-margin"}
    assert {name for name, m in listed.items() if m["exact"]} == {"auto", "ouyang-shang", "simplex", "interval", "min-norm",
                                                                 "max-margin"}
    assert listed["interval"]["redundancy"] == "r = 1"
    assert listed["ouyang-shang"]["redundancy"] == "r = 2"
    assert listed["simplex"]["redundancy"] == "r ≥ 1"
    assert listed["closed-form"]["redundancy"] == "r ≥ 0"
    assert listed["min-norm"]["redundancy"] == listed["max-margin"]["redundancy"] == "r ≥ 0"
    assert listed["centroid"]["redundancy"] == "r = 2"
    for m in listed.values():
        assert m["objective"] and m["description"]


@pytest.mark.parametrize(
    "method, n, m, match",
    [
        ("interval", 3, 5, r"m = n \+ 1 cables \(r = 1"),
        ("ouyang-shang", 3, 4, r"m = n \+ 2 cables \(r = 2"),
        ("simplex", 3, 3, r"m ≥ n \+ 1 cables \(r ≥ 1"),
        ("closed-form", 3, 2, r"fewer cables \(columns\) than DOF .* needs m ≥ n"),  # for any method
        ("improved-closed-form", 6, 5, r"fewer cables \(columns\) than DOF .* needs m ≥ n"),
        ("auto", 3, 2, r"fewer cables \(columns\) than DOF"),
    ],
)
def test_size_checks_per_method(method, n, m, match):
    with pytest.raises(ValueError, match=match):
        taut.solve(np.ones((n, m)), np.zeros(n), 0.0, 1.0, method=method)


def test_closed_forms_take_a_square_system():
    result = taut.solve(np.eye(3), [1.0, 2.0, 3.0], 0.0, 5.0, method="closed-form")
    assert result.status == Status.OPTIMAL  # the unique solution
    np.testing.assert_allclose(result.tensions, [1.0, 2.0, 3.0])
    outside = taut.solve(np.eye(3), [1.0, 2.0, 6.0], 0.0, 5.0)  # auto: the closed form, and a certificate
    assert outside.method == "closed-form" and outside.status == Status.INFEASIBLE
    assert outside.info.evidence == "Farkas certificate" and abs(outside.info.certificate_gap - 1.0) < 1e-12


def test_auto_names_the_method_it_ran():
    rng = np.random.default_rng(2)
    for r, expected in ((0, "closed-form"), (1, "interval"), (2, "ouyang-shang"), (3, "simplex"), (6, "simplex")):
        A = rng.standard_normal((3, 3 + r))
        assert taut.solve(A, A @ np.full(3 + r, 5.0), 1.0, 10.0).method == expected


def test_warm_start_gives_the_cold_answer():
    rng = np.random.default_rng(12)
    n, m = 6, 11
    A = rng.standard_normal((n, m))
    T0 = rng.uniform(20.0, 80.0, m)
    previous = None
    for step in range(30):
        A_step = A + 0.01 * step * np.sin(np.arange(n * m).reshape(n, m))  # a smooth "trajectory"
        w = A_step @ T0 * (1.0 + 0.02 * step)
        cost = np.linspace(1.0, 2.0, m)
        warm = taut.solve(A_step, w, 1.0, 100.0, cost, method="simplex", warm_start=previous)
        cold = taut.solve(A_step, w, 1.0, 100.0, cost, method="simplex")
        assert warm.status == cold.status
        if cold.ok:
            assert _same_objective(warm.objective, cold.objective)
        assert warm.basis is not None and len(warm.basis[0]) == n and len(warm.basis[1]) == m
        previous = warm
    assert taut.solve(A[:, :8], A[:, :8] @ T0[:8], 1.0, 100.0, method="ouyang-shang").basis is None


def test_warm_start_errors():
    A = np.random.default_rng(0).standard_normal((3, 6))
    w = A @ np.full(6, 5.0)
    first = taut.solve(A, w, 1.0, 10.0, method="simplex")
    with pytest.raises(TypeError, match="warm_start"):
        taut.solve(A, w, 1.0, 10.0, method="simplex", warm_start=first.basis)
    with pytest.raises(ValueError, match="warm_start"):
        taut.solve(A[:, :5], A[:, :5] @ np.full(5, 5.0), 1.0, 10.0, method="simplex", warm_start=first)
    # a result without a basis (another method) is a cold start, not an error
    other = taut.solve(A, w, 1.0, 10.0, method="closed-form")
    assert taut.solve(A, w, 1.0, 10.0, method="simplex", warm_start=other).ok
