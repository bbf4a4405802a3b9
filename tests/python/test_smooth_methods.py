"""min-norm, max-margin and centroid through taut.solve, against independent solvers: quadprog for
the QP, scipy's HiGHS for the LP, and a numpy half-plane intersection for the centroid (test_polygon)."""

import numpy as np
import pytest

import taut
from taut import Status
from _problems import random_problem, reference_max_margin, reference_min_norm

# (n, m) pairs: r = m − n from 0 to 4, r = 2 on the polygon, the others through the general QP / LP
SIZES = [(2, 4), (3, 5), (4, 6), (6, 8), (3, 3), (3, 4), (6, 7), (2, 5), (4, 7), (3, 7), (6, 10)]


@pytest.mark.parametrize("n, m", SIZES)
def test_min_norm_matches_quadprog(n, m):
    rng = np.random.default_rng(n * 100 + m)
    for trial in range(120):
        A, w, lo, hi = random_problem(rng, n, m)
        weights = 0.5 + rng.random(m) if trial % 2 else None
        t_ref = 120 * rng.random(m) if trial % 3 == 0 else None
        r = taut.solve(A, w, lo, hi, method="min-norm", weights=weights, t_ref=t_ref)
        assert r.status == Status.OPTIMAL and r.method == "min-norm"
        ref = reference_min_norm(A, w, lo, hi, weights, t_ref)
        np.testing.assert_allclose(r.tensions, ref, atol=1e-7)
        assert r.residual <= 1e-9 * 111
        assert np.all(r.tensions >= lo) and np.all(r.tensions <= hi)
        assert r.margin == pytest.approx(np.min(np.minimum(r.tensions - lo, hi - r.tensions)), abs=1e-12)


@pytest.mark.parametrize("n, m", SIZES)
def test_max_margin_matches_highs(n, m):
    rng = np.random.default_rng(n * 1000 + m)
    infeasible = 0
    for trial in range(120):
        A, w, lo, hi = random_problem(rng, n, m)
        if trial % 3 == 0:
            w = w * 2.5  # often beyond the limits
        r = taut.solve(A, w, lo, hi, method="max-margin")
        s_star, _ = reference_max_margin(A, w, lo, hi)
        assert r.margin == pytest.approx(s_star, abs=1e-7), trial
        if s_star < -1e-7:
            assert r.status == Status.INFEASIBLE and np.isnan(r.tensions).all()
            infeasible += 1
            continue
        assert r.status == Status.OPTIMAL
        margins = np.minimum(r.tensions - lo, hi - r.tensions)
        assert margins.min() == pytest.approx(s_star, abs=1e-7)
        np.testing.assert_allclose(A @ r.tensions, w, atol=1e-9 * 111)
    assert infeasible > 5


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


def test_methods_agree_where_they_must():
    # With t_ref = the LP optimum, min-norm returns it; with one feasible point every method does.
    rng = np.random.default_rng(5)
    for _ in range(30):
        A, w, lo, hi = random_problem(rng, 4, 6)
        lp = taut.solve(A, w, lo, hi, method="ouyang-shang")
        qp = taut.solve(A, w, lo, hi, method="min-norm", t_ref=lp.tensions)
        np.testing.assert_allclose(qp.tensions, lp.tensions, atol=1e-7)


def test_statuses():
    rng = np.random.default_rng(3)
    A, w, lo, hi = random_problem(rng, 3, 5)
    assert taut.solve(A, w, lo, hi, method="centroid").status == Status.FEASIBLE
    assert taut.solve(A, w, lo, hi, method="feasible-center").status == Status.FEASIBLE
    assert taut.solve(A, w, lo, hi, method="min-norm").status == Status.OPTIMAL
    assert taut.solve(A, w, lo, hi, method="max-margin").status == Status.OPTIMAL
    for method in ("min-norm", "centroid", "max-margin"):
        r = taut.solve(A, 100 * w, lo, hi, method=method)
        assert r.status == Status.INFEASIBLE and np.isnan(r.tensions).all()
    B = A.copy()
    B[2] = B[1]
    for method in ("min-norm", "max-margin", "centroid"):
        assert taut.solve(B, w, lo, hi, method=method).status == Status.RANK_DEFICIENT
    assert taut.solve(A[:, :2], w, lo[:2], hi[:2], method="min-norm").status == Status.RANK_DEFICIENT


def test_options_are_checked():
    rng = np.random.default_rng(4)
    A, w, lo, hi = random_problem(rng, 3, 5)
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


def test_prefer_free_cables_keeps_the_answer_of_invariant_methods():
    rng = np.random.default_rng(6)
    for _ in range(30):
        A, w, lo, hi = random_problem(rng, 4, 6)
        for method in ("min-norm", "centroid", "max-margin", "ouyang-shang"):
            a = taut.solve(A, w, lo, hi, method=method)
            b = taut.solve(A, w, lo, hi, method=method, prefer_free_cables=(2, 5))
            np.testing.assert_allclose(a.tensions, b.tensions, atol=1e-7)


def test_methods_listed():
    names = {m["name"]: m for m in taut.methods()}
    assert {"min-norm", "centroid", "max-margin"} <= set(names)
    assert names["min-norm"]["exact"] and names["max-margin"]["exact"] and not names["centroid"]["exact"]
