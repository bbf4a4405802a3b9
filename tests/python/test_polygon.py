"""taut.feasible_polygon against a brute-force half-plane intersection written with numpy alone."""

import numpy as np
import pytest

import taut
from taut import PolygonKind, Status
from _problems import plane_polygon, random_problem, shoelace

S = np.sqrt(0.5)
SQUARE = np.array([[-S, S, S, -S], [-S, -S, S, S]])  # a point mass at the centre of the unit square


@pytest.mark.parametrize("n", [2, 3, 4, 6])
def test_vertices_area_and_centroid_match_an_independent_intersection(n):
    rng = np.random.default_rng(100 + n)
    compared = 0
    for _ in range(150):
        A, w, lo, hi = random_problem(rng, n, n + 2)
        poly = taut.feasible_polygon(A, w, lo, hi)
        assert poly.status == Status.FEASIBLE and not poly.empty
        P, T = plane_polygon(A, w, lo, hi, list(poly.free_cables))
        if poly.kind != PolygonKind.POLYGON:
            continue
        assert len(poly.vertices_xy) == len(P)
        # the same cyclic order, counter-clockwise
        start = int(np.argmin(np.hypot(*(poly.vertices_xy - P[0]).T)))
        rolled = np.roll(poly.vertices_xy, -start, axis=0)
        np.testing.assert_allclose(rolled, P, atol=1e-7)
        np.testing.assert_allclose(np.roll(poly.vertices, -start, axis=0), T, atol=1e-7)
        area, centroid = shoelace(P)
        assert area > 0
        assert poly.area == pytest.approx(area, rel=1e-9)
        np.testing.assert_allclose(poly.centroid_xy, centroid, atol=1e-8)
        # the vertex tensions balance the wrench and keep the limits exactly
        np.testing.assert_allclose(poly.vertices @ A.T, np.tile(w, (len(P), 1)), atol=1e-9)
        assert np.all(poly.vertices >= lo) and np.all(poly.vertices <= hi)
        compared += 1
    assert compared > 100


def test_centroid_tensions_do_not_depend_on_the_free_cables():
    rng = np.random.default_rng(7)
    for _ in range(40):
        A, w, lo, hi = random_problem(rng, 3, 5)
        default = taut.feasible_polygon(A, w, lo, hi)
        for pair in [(0, 1), (1, 3), (2, 4), (0, 4)]:
            poly = taut.feasible_polygon(A, w, lo, hi, prefer_free_cables=pair)
            if poly.free_cables != pair:
                continue  # that A₁ was too poorly conditioned: taut kept its own choice
            np.testing.assert_allclose(poly.centroid, default.centroid, atol=1e-8)
            np.testing.assert_allclose(poly.vertices_xy, poly.vertices[:, list(pair)], atol=1e-12)


def test_the_centroid_method_is_the_polygon_centroid():
    rng = np.random.default_rng(8)
    for _ in range(60):
        A, w, lo, hi = random_problem(rng, 4, 6)
        poly = taut.feasible_polygon(A, w, lo, hi)
        r = taut.solve(A, w, lo, hi, method="centroid")
        assert r.status == Status.FEASIBLE
        P, _ = plane_polygon(A, w, lo, hi, list(r.free_cables))
        if len(P) >= 3:
            _, c = shoelace(P)
            np.testing.assert_allclose(r.tensions[list(r.free_cables)], c, atol=1e-8)
        np.testing.assert_allclose(r.tensions, poly.centroid, atol=1e-9)


def test_degenerate_kinds():
    full = taut.feasible_polygon(SQUARE, [0, 0], 1, 100)
    assert full.kind == PolygonKind.POLYGON and full.area == pytest.approx(99 ** 2)
    np.testing.assert_allclose(full.centroid, 50.5)
    lo, hi = np.ones(4), np.full(4, 100.0)
    lo[0] = hi[0] = 30.0
    seg = taut.feasible_polygon(SQUARE, [0, 0], lo, hi)
    assert seg.kind == PolygonKind.SEGMENT and seg.area == 0 and len(seg.vertices) == 2
    np.testing.assert_allclose(seg.vertices[:, [0, 2]], 30.0, atol=1e-8)
    assert sorted(seg.vertices[:, 1]) == pytest.approx([1.0, 100.0], abs=1e-8)
    np.testing.assert_allclose(seg.centroid[1], 50.5, atol=1e-8)
    lo[1] = hi[1] = 40.0
    point = taut.feasible_polygon(SQUARE, [0, 0], lo, hi)
    assert point.kind == PolygonKind.POINT and len(point.vertices) == 1
    np.testing.assert_allclose(point.vertices[0], [30, 40, 30, 40], atol=1e-8)
    empty = taut.feasible_polygon(SQUARE, [0, 1000], 1, 100)
    assert empty.kind == PolygonKind.EMPTY and empty.status == Status.INFEASIBLE
    assert empty.vertices.shape == (0, 4) and np.isnan(empty.centroid).all()
    flat = taut.feasible_polygon(np.array([[1.0, 1, 1, 1], [1.0, 1, 1, 1]]), [1, 1], 0, 1)
    assert flat.status == Status.RANK_DEFICIENT


def test_bad_input_is_a_clear_error():
    with pytest.raises(ValueError, match="m = n \\+ 2"):
        taut.feasible_polygon(np.ones((2, 5)), [0, 0], 1, 2)
    with pytest.raises(ValueError, match="prefer_free_cables"):
        taut.feasible_polygon(SQUARE, [0, 0], 1, 100, prefer_free_cables=(1, 1))
    with pytest.raises(ValueError, match="w must have shape"):
        taut.feasible_polygon(SQUARE, [0, 0, 0], 1, 100)
