"""min-norm, max-margin and centroid through taut.solve, against independent solvers: quadprog for
the QP, scipy's HiGHS for the LP (problems.py), and the brute-force polygon for the centroid
(test_polygon.py); on the families of problems.py (r = 2) and dense problems of every redundancy."""

import numpy as np
import pytest

import problems as P
import taut
from taut import Status

R2_FAMILIES = ["spatial-6x8", "planar-3x5", "point-3x5", "dense-nx(n+2)", "crane-8", "tight-limits",
               "duplicate-cables", "segment-polygon", "point-polygon", "infeasible-far"]
# (n, m): r = m − n from 0 to 4 (r = 2 is on the polygon, the others use the general QP / LP)
SIZES = [(3, 3), (2, 3), (6, 7), (3, 5), (6, 8), (2, 5), (4, 7), (3, 7), (6, 10), (6, 16)]


def scale_of(p):
    return 1.0 + max(np.max(np.abs(p.t_min)), np.max(np.abs(p.t_max)))


def expected_verdict(p):
    """feasible / infeasible by construction, else by HiGHS's s*; "marginal" within rounding."""
    if p.expect in ("feasible", "infeasible"):
        return p.expect
    s_star = P.max_margin_reference(p.A, p.w, p.t_min, p.t_max)
    if abs(s_star) < 10 * 1e-10 * scale_of(p):
        return "marginal"
    return "feasible" if s_star > 0 else "infeasible"


def check_min_norm(p, weights=None, t_ref=None):
    """taut's min-norm against quadprog; where quadprog refuses a degenerate problem (a cable with
    t_min = t_max, duplicate columns, r = 0), HiGHS decides feasibility and the KKT conditions
    optimality."""
    r = taut.solve(*p.args(), method="min-norm", weights=weights, t_ref=t_ref)
    if r.status == Status.RANK_DEFICIENT:
        return "rank"
    verdict = expected_verdict(p)
    if verdict == "marginal":
        return verdict
    if verdict == "infeasible":
        assert r.status == Status.INFEASIBLE, p.reproducer()
        return verdict
    assert r.status == Status.OPTIMAL, (r.status, p.reproducer())
    ref = P.min_norm_reference(p.A, p.w, p.t_min, p.t_max, weights, t_ref)
    if ref is not None:
        np.testing.assert_allclose(r.tensions, ref, atol=1e-6 * scale_of(p), err_msg=p.reproducer())
    assert P.min_norm_kkt_residual(p.A, r.tensions, p.t_min, p.t_max, weights, t_ref) < 1e-7, p.reproducer()
    np.testing.assert_allclose(p.A @ r.tensions, p.w, atol=1e-8 * (1 + np.abs(p.A) @ np.abs(r.tensions)).max())
    assert np.all(r.tensions >= p.t_min) and np.all(r.tensions <= p.t_max)
    assert r.margin == pytest.approx(np.min(np.minimum(r.tensions - p.t_min, p.t_max - r.tensions)), abs=1e-12)
    return "optimal"


def check_max_margin(p):
    r = taut.solve(*p.args(), method="max-margin")
    if r.status == Status.RANK_DEFICIENT:
        return "rank"
    s_star = P.max_margin_reference(p.A, p.w, p.t_min, p.t_max)
    assert r.margin == pytest.approx(s_star, abs=1e-7 * scale_of(p)), p.reproducer()
    verdict = expected_verdict(p)
    if verdict == "marginal":
        return verdict
    if verdict == "infeasible":
        assert r.status == Status.INFEASIBLE and np.isnan(r.tensions).all(), p.reproducer()
        return verdict
    assert r.status == Status.OPTIMAL, p.reproducer()
    margins = np.minimum(r.tensions - p.t_min, p.t_max - r.tensions)
    assert margins.min() == pytest.approx(s_star, abs=1e-7 * scale_of(p))
    np.testing.assert_allclose(p.A @ r.tensions, p.w, atol=1e-8 * (1 + np.abs(p.A) @ np.abs(r.tensions)).max())
    return "optimal"


@pytest.mark.parametrize("family", R2_FAMILIES)
def test_min_norm_matches_quadprog_on_the_families(family, base_seed, count_scale, rng):
    outcomes = {"optimal": 0, "feasible": 0, "infeasible": 0, "marginal": 0, "rank": 0}
    for k, p in enumerate(P.generate(family, base_seed, 0.1 * count_scale)):
        weights = 0.5 + rng.random(p.m) if k % 2 else None
        t_ref = p.t_min + (p.t_max - p.t_min) * rng.random(p.m) if k % 3 == 0 else None
        outcomes[check_min_norm(p, weights, t_ref)] += 1
    assert outcomes["optimal"] > 0 or family == "infeasible-far"


@pytest.mark.parametrize("n, m", SIZES)
def test_min_norm_matches_quadprog_for_every_redundancy(n, m, rng, count_scale):
    outcomes = {"optimal": 0, "feasible": 0, "infeasible": 0, "marginal": 0, "rank": 0}
    for k in range(P.scaled(60, count_scale)):
        p = P.any_redundancy_problem(rng, n, m)
        weights = 0.5 + rng.random(m) if k % 2 else None
        t_ref = p.t_min + (p.t_max - p.t_min) * rng.random(m) if k % 3 == 0 else None
        outcomes[check_min_norm(p, weights, t_ref)] += 1
    assert outcomes["optimal"] > 10


@pytest.mark.parametrize("family", R2_FAMILIES)
def test_max_margin_matches_highs_on_the_families(family, base_seed, count_scale):
    for p in P.generate(family, base_seed, 0.1 * count_scale):
        check_max_margin(p)


@pytest.mark.parametrize("n, m", SIZES)
def test_max_margin_matches_highs_for_every_redundancy(n, m, rng, count_scale):
    outcomes = {"optimal": 0, "feasible": 0, "infeasible": 0, "marginal": 0, "rank": 0}
    for _ in range(P.scaled(60, count_scale)):
        outcomes[check_max_margin(P.any_redundancy_problem(rng, n, m))] += 1
    assert outcomes["optimal"] > 10 and outcomes["infeasible"] > 0


def test_max_margin_ties_go_to_the_closest_to_mid_range():
    # The square point mass at rest: s* = 49.5 is reached by T1 = T3 = T2 = T4 = 50.5 only; with a
    # narrow cable 1 (limits 20–30) s* = 5 and a whole segment of tensions reaches it.
    S = np.sqrt(0.5)
    A = np.array([[-S, S, S, -S], [-S, -S, S, S]])
    r = taut.solve(A, [0, 0], 1, 100, method="max-margin")
    np.testing.assert_allclose(r.tensions, 50.5, atol=1e-9)
    lo, hi = np.array([20.0, 1, 1, 1]), np.array([30.0, 100, 100, 100])
    r = taut.solve(A, [0, 0], lo, hi, method="max-margin")
    assert r.margin == pytest.approx(5.0)
    # optimal set: T1 = T3 = 25, T2 = T4 in [6, 95]; closest to mid (25, 50.5, 50.5, 50.5): T2 = T4 = 50.5
    np.testing.assert_allclose(r.tensions, [25, 50.5, 25, 50.5], atol=1e-7)


def test_min_norm_returns_its_reference_when_it_is_feasible(rng):
    for _ in range(30):
        p = P.any_redundancy_problem(rng, 4, 6)
        lp = taut.solve(*p.args(), method="ouyang-shang")
        if not lp.ok:
            continue
        qp = taut.solve(*p.args(), method="min-norm", t_ref=lp.tensions)
        np.testing.assert_allclose(qp.tensions, lp.tensions, atol=1e-7 * scale_of(p))


def feasible_dense(rng, n, m):
    while True:
        p = P.any_redundancy_problem(rng, n, m)
        if p.expect == "feasible":
            return p.A, p.w, p.t_min, p.t_max


def test_statuses(rng):
    A, w, lo, hi = feasible_dense(rng, 3, 5)
    assert taut.solve(A, w, lo, hi, method="centroid").status == Status.FEASIBLE
    assert taut.solve(A, w, lo, hi, method="feasible-center").status == Status.FEASIBLE
    assert taut.solve(A, w, lo, hi, method="min-norm").status == Status.OPTIMAL
    assert taut.solve(A, w, lo, hi, method="max-margin").status == Status.OPTIMAL
    for method in ("min-norm", "centroid", "max-margin"):
        r = taut.solve(A, P.far_wrench(rng, A, lo, hi), lo, hi, method=method)
        assert r.status == Status.INFEASIBLE and np.isnan(r.tensions).all()
    B = A.copy()
    B[2] = B[1]
    for method in ("min-norm", "max-margin", "centroid"):
        assert taut.solve(B, w, lo, hi, method=method).status == Status.RANK_DEFICIENT
    with pytest.raises(ValueError, match=r"^A has shape .* fewer cables"):  # fewer cables than DOF: A is to blame
        taut.solve(A[:, :2], w, lo[:2], hi[:2], method="min-norm")


def test_options_are_checked(rng):
    A, w, lo, hi = feasible_dense(rng, 3, 5)
    for method in ("ouyang-shang", "centroid", "max-margin", "feasible-center", "auto"):
        with pytest.raises(ValueError, match="min-norm"):
            taut.solve(A, w, lo, hi, method=method, weights=np.ones(5))
        with pytest.raises(ValueError, match="t_ref"):
            taut.solve(A, w, lo, hi, method=method, t_ref=np.ones(5))
    with pytest.raises(ValueError, match="positive"):
        taut.solve(A, w, lo, hi, method="min-norm", weights=[1, 1, 0, 1, 1])
    with pytest.raises(ValueError, match="weights"):
        taut.solve(A, w, lo, hi, method="min-norm", weights=[1, 1])
    with pytest.raises(ValueError, match="t_ref"):
        taut.solve(A, w, lo, hi, method="min-norm", t_ref=[1, np.nan, 1, 1, 1])
    with pytest.raises(ValueError, match="m = n \\+ 2"):
        taut.solve(A[:, :4], w, lo[:4], hi[:4], method="centroid")
    with pytest.raises(ValueError, match="prefer_free_cables"):
        taut.solve(A[:, :4], w, lo[:4], hi[:4], method="min-norm", prefer_free_cables=(0, 1))
    with pytest.raises(ValueError, match="prefer_free_cables"):
        taut.solve(A, w, lo, hi, prefer_free_cables=(0, 5))
    # a scalar weight is every cable's, and scales nothing
    a = taut.solve(A, w, lo, hi, method="min-norm", weights=3.0)
    b = taut.solve(A, w, lo, hi, method="min-norm")
    np.testing.assert_allclose(a.tensions, b.tensions, atol=1e-9)
    # the old signature still works, positionally
    assert taut.solve(A, w, lo, hi, None, "auto").status == Status.OPTIMAL


def test_prefer_free_cables_keeps_the_answer_of_invariant_methods(rng):
    for _ in range(30):
        A, w, lo, hi = feasible_dense(rng, 4, 6)
        for method in ("min-norm", "centroid", "max-margin", "ouyang-shang"):
            a = taut.solve(A, w, lo, hi, method=method)
            b = taut.solve(A, w, lo, hi, method=method, prefer_free_cables=(2, 5))
            np.testing.assert_allclose(a.tensions, b.tensions, atol=1e-7 * (1 + np.max(np.abs(hi))))


def test_methods_listed():
    names = {m["name"]: m for m in taut.methods()}
    assert {"min-norm", "centroid", "max-margin"} <= set(names)
    assert names["min-norm"]["exact"] and names["max-margin"]["exact"] and not names["centroid"]["exact"]


# --- weights: only their ratios matter, and they never make a pose's rank -----------------------


def test_min_norm_weights_only_their_ratios_matter(rng):
    # A uniform weight scales the objective and moves no minimiser: 1e-200 squared underflowed to
    # 0, which made every feasible point "optimal", and 1e160 squared overflowed the rank test.
    checked = 0
    for _ in range(40):
        n = int(rng.integers(2, 7))
        m = int(rng.integers(n + 1, min(n + 5, 16) + 1))
        A, w, lo, hi = feasible_dense(rng, n, m)
        plain = taut.solve(A, w, lo, hi, method="min-norm")
        if plain.status != Status.OPTIMAL:
            continue
        checked += 1
        for d in (1e-200, 3.7, 1e160):
            r = taut.solve(A, w, lo, hi, method="min-norm", weights=d)
            assert r.status == Status.OPTIMAL and np.array_equal(r.tensions, plain.tensions), (n, m, d)
        d = rng.uniform(0.5, 2.0, m)
        weighted = taut.solve(A, w, lo, hi, method="min-norm", weights=d)
        for c in (1e-150, 1e150):
            r = taut.solve(A, w, lo, hi, method="min-norm", weights=c * d)
            assert r.status == weighted.status
            if weighted.ok:
                assert np.allclose(r.tensions, weighted.tensions, rtol=1e-12, atol=1e-12 * np.max(hi)), (n, m, c)
    assert checked >= 20


def test_min_norm_weights_never_decide_the_rank():
    # m = n: one solution whatever the weights, so they are not used
    A = np.array([[1.0, 0.5, 0.0], [0.0, 1.0, 0.5], [0.5, 0.0, 1.0]])
    w = A @ np.array([5.0, 6.0, 7.0])
    for weights in ([1.0, 1.0, 1e-12], [1e-300, 1.0, 1e300]):
        r = taut.solve(A, w, 0.0, 100.0, method="min-norm", weights=weights)
        assert r.status == Status.OPTIMAL and np.allclose(r.tensions, [5, 6, 7], atol=1e-12)
    # r = 1, A of full rank (cond 2.2): a weight spread the arithmetic cannot carry is a numerical
    # failure, not RANK_DEFICIENT (which says the pose cannot make every wrench)
    A2 = np.hstack([A, [[1.0], [0.3], [0.6]]])
    w2 = A2 @ np.array([5.0, 6.0, 7.0, 3.0])
    r = taut.solve(A2, w2, 0.0, 100.0, method="min-norm", weights=[1.0, 1.0, 1.0, 1e-12])
    assert r.status in (Status.OPTIMAL, Status.NUMERICAL_ERROR), r.status
    # a matrix whose rank is short stays RANK_DEFICIENT, weighted or not
    short = np.hstack([A2[:, :2], A2[:, :2]])
    for weights in (None, [1.0, 1e-12, 1.0, 1.0]):
        r = taut.solve(short, short @ np.ones(4), 0.0, 100.0, method="min-norm", weights=weights)
        assert r.status == Status.RANK_DEFICIENT


def test_min_norm_with_as_many_cables_as_dof_is_the_one_solution(rng):
    # r = 0: every objective's optimum is the one solution of A·T = w; min-norm gives AUTO's answer
    # (the closed form), also where the limits are wide and the point sits on one of them (the
    # QP's tolerance, at the lower limits' scale, refused those: NUMERICAL_ERROR on 356 of 998).
    same = 0
    for trial in range(400):
        n = int(rng.integers(1, 7))
        A = rng.normal(size=(n, n))
        if np.linalg.cond(A) > 1e3:
            continue
        t_min = rng.uniform(0.0, 20.0, n)
        t_max = t_min + (10.0 ** rng.uniform(1, 12, n) if trial % 2 else rng.uniform(1, 100, n))
        T = np.where(rng.random(n) < 0.5, t_min, t_max) if trial % 3 else rng.uniform(t_min, t_max)
        w = A @ T
        if trial % 5 == 0:
            w = w + rng.normal(size=n) * np.abs(w).max()  # mostly infeasible
        auto = taut.solve(A, w, t_min, t_max)
        for weights in (None, rng.uniform(1e-3, 1e3, n)):
            r = taut.solve(A, w, t_min, t_max, method="min-norm", weights=weights)
            assert r.status == auto.status, (trial, r.status, auto.status)
            assert np.array_equal(r.tensions, auto.tensions, equal_nan=True)
        same += auto.ok
    assert same >= 150
