"""taut.feasible_polygon against the brute-force polygon of problems.py (numpy alone), on the
problem families of the other tests."""

import numpy as np
import pytest

import problems as P
import taut
from taut import PolygonKind, Status

S = np.sqrt(0.5)
SQUARE = np.array([[-S, S, S, -S], [-S, -S, S, S]])  # a point mass at the centre of the unit square

R2_FAMILIES = ["spatial-6x8", "planar-3x5", "point-2x4", "dense-nx(n+2)", "tight-limits", "duplicate-cables"]


def matches_brute_force(p, poly):
    """The polygon's vertices, order, area, centroid and vertex tensions against problems.polygon."""
    g, N = P.reduce_plane(p.A, p.w, poly.free_cables)
    ref = P.polygon(g, N, p.t_min, p.t_max)
    scale = ref.scale
    assert len(poly.vertices_xy) == len(ref.vertices), (len(poly.vertices_xy), len(ref.vertices))
    start = int(np.argmin(np.max(np.abs(poly.vertices_xy - ref.vertices[0]), axis=1)))
    rolled = np.roll(poly.vertices_xy, -start, axis=0)
    np.testing.assert_allclose(rolled, ref.vertices, atol=1e-7 * scale)
    area, centroid = P.shoelace(ref.vertices)
    assert area > 0  # counter-clockwise
    assert poly.area == pytest.approx(area, rel=1e-7, abs=1e-9 * scale**2)
    np.testing.assert_allclose(poly.centroid_xy, centroid, atol=1e-7 * scale)
    np.testing.assert_allclose(poly.vertices, g + poly.vertices_xy @ N.T, atol=1e-7 * scale)
    np.testing.assert_allclose(poly.centroid, g + centroid @ N.T, atol=1e-7 * scale)


@pytest.mark.parametrize("family", R2_FAMILIES)
def test_polygons_match_the_brute_force_one(family, base_seed, count_scale):
    cases = P.generate(family, base_seed, 0.25 * count_scale)
    kinds = {k: 0 for k in PolygonKind.__members__}
    for p in cases:
        poly = taut.feasible_polygon(*p.args()[:4])
        kinds[poly.kind.name] += 1
        lp = taut.solve(*p.args(), method="ouyang-shang")
        if lp.status == Status.RANK_DEFICIENT:
            assert poly.status == Status.RANK_DEFICIENT
            continue
        # the same verdict as the other plane methods (ouyang_shang::decide)
        assert poly.empty == (lp.status == Status.INFEASIBLE), p.reproducer()
        if poly.kind == PolygonKind.POLYGON:
            matches_brute_force(p, poly)
            assert np.all(poly.vertices >= p.t_min) and np.all(poly.vertices <= p.t_max)
            # the LP optimum is a vertex (or an edge's midpoint): never below the best vertex
            assert lp.objective == pytest.approx(np.min(poly.vertices @ p.cost), abs=1e-7 * (1 + abs(lp.objective)))
        elif not poly.empty:  # a point or a segment: its vertices balance the wrench
            np.testing.assert_allclose(poly.vertices @ p.A.T, np.tile(p.w, (len(poly.vertices), 1)),
                                       atol=1e-8 * (1 + np.max(np.abs(p.w))))
    if family == "tight-limits":  # narrow limits: segments and points as well
        assert kinds["SEGMENT"] + kinds["POINT"] > len(cases) // 4
    else:
        assert kinds["POLYGON"] > len(cases) // 3


@pytest.mark.parametrize("family, kind", [("segment-polygon", PolygonKind.SEGMENT), ("point-polygon", PolygonKind.POINT)])
def test_degenerate_families_have_the_right_kind(family, kind, base_seed, count_scale):
    cases = P.generate(family, base_seed, 0.5 * count_scale)
    right = 0
    for p in cases:
        poly = taut.feasible_polygon(*p.args()[:4])
        assert not poly.empty, p.reproducer()
        # within the tolerance of the exact point or segment through T0
        np.testing.assert_allclose(poly.vertices @ p.A.T, np.tile(p.w, (len(poly.vertices), 1)),
                                   atol=1e-8 * (1 + np.max(np.abs(p.w))))
        right += poly.kind == kind
    assert right >= 0.9 * len(cases)  # a segment shorter than the tolerance counts as a point


def test_centroid_tensions_do_not_depend_on_the_free_cables(rng):
    for _ in range(40):
        p = P.any_redundancy_problem(rng, 3, 5)
        default = taut.feasible_polygon(*p.args()[:4])
        if default.empty:
            continue
        for pair in [(0, 1), (1, 3), (2, 4), (0, 4)]:
            poly = taut.feasible_polygon(*p.args()[:4], prefer_free_cables=pair)
            if poly.free_cables != pair:
                continue  # that A₁ was too poorly conditioned: taut kept its own choice
            np.testing.assert_allclose(poly.centroid, default.centroid, atol=1e-7 * (1 + np.max(np.abs(p.t_max))))
            np.testing.assert_allclose(poly.vertices_xy, poly.vertices[:, list(pair)], atol=1e-12)


def test_the_centroid_method_is_the_polygon_centroid(base_seed, count_scale):
    for p in P.generate("dense-nx(n+2)", base_seed, 0.1 * count_scale):
        poly = taut.feasible_polygon(*p.args()[:4])
        r = taut.solve(*p.args(), method="centroid")
        if poly.empty:
            assert r.status in (Status.INFEASIBLE, Status.RANK_DEFICIENT)
            continue
        assert r.status == Status.FEASIBLE
        np.testing.assert_allclose(r.tensions, poly.centroid, atol=1e-9 * (1 + np.max(np.abs(p.t_max))))


def test_vertices_xy_are_the_vertex_tensions_free_cables_with_a_no_limit_t_max():
    # t_max = 1e12 ("no practical limit"): the clip's interpolation along edges 1e12 long left a
    # vertex near the origin ~1e-4 N off, beside its re-solved tensions; xy now are those tensions'.
    robot = taut.Robot.load(taut.model_path("point-mass-4"))
    A, w = robot.structure_matrix([0.3, 0.6]), robot.wrench()
    poly = taut.feasible_polygon(A, w, 1.0, 1e12)
    assert poly.kind.name == "POLYGON"
    f0, f1 = poly.free_cables
    np.testing.assert_array_equal(poly.vertices_xy, poly.vertices[:, [f0, f1]])
    near = np.abs(poly.vertices_xy).max(axis=1) < 1e3
    assert near.any()
    for T in poly.vertices[near]:  # a vertex: two cables on a limit, the wrench balanced
        assert np.sum(np.isclose(T, 1.0, rtol=0, atol=1e-12)) >= 2
        np.testing.assert_allclose(A @ T, w, rtol=0, atol=1e-9)


def test_degenerate_kinds_by_hand():
    full = taut.feasible_polygon(SQUARE, [0, 0], 1, 100)
    assert full.kind == PolygonKind.POLYGON and full.area == pytest.approx(99 ** 2)
    np.testing.assert_allclose(full.centroid, 50.5)
    lo, hi = np.ones(4), np.full(4, 100.0)
    lo[0] = hi[0] = 30.0
    seg = taut.feasible_polygon(SQUARE, [0, 0], lo, hi)
    assert seg.kind == PolygonKind.SEGMENT and seg.area == 0 and len(seg.vertices) == 2
    np.testing.assert_allclose(seg.vertices[:, [0, 2]], 30.0, atol=1e-8)
    assert sorted(seg.vertices[:, 1]) == pytest.approx([1.0, 100.0], abs=1e-7)
    np.testing.assert_allclose(seg.centroid[1], 50.5, atol=1e-7)
    lo[1] = hi[1] = 40.0
    point = taut.feasible_polygon(SQUARE, [0, 0], lo, hi)
    assert point.kind == PolygonKind.POINT and len(point.vertices) == 1
    np.testing.assert_allclose(point.vertices[0], [30, 40, 30, 40], atol=1e-7)
    empty = taut.feasible_polygon(SQUARE, [0, 1000], 1, 100)
    assert empty.kind == PolygonKind.EMPTY and empty.status == Status.INFEASIBLE
    assert empty.vertices.shape == (0, 4) and np.isnan(empty.centroid).all()
    flat = taut.feasible_polygon(np.array([[1.0, 1, 1, 1], [1.0, 1, 1, 1]]), [1, 1], 0, 1)
    assert flat.status == Status.RANK_DEFICIENT


def test_one_verdict_just_outside_a_single_point():
    """The case of test_solve_vs_highs: w a wrench δ beyond the single point (540, 1, 540) of
    A = [−2, 1, −0.01], infeasible by δ/3.01 N, within the tolerance (1e-10 × 542 N) up to
    δ = 1e-7: the polygon and every method on the plane give one verdict (ouyang_shang::decide),
    feasible while within the tolerance."""
    A = np.array([[-2.0, 1.0, -0.01]])
    for delta in (0.0, 1e-12, 1e-10, 1e-9, 1e-8, 1e-7, 1e-6, 1e-5):
        w = np.array([-1084.4 - delta])
        ok = {m: taut.solve(A, w, 1.0, 540.0, method=m).ok
              for m in ("ouyang-shang", "feasible-center", "centroid", "min-norm", "max-margin")}
        poly = taut.feasible_polygon(A, w, 1.0, 540.0)
        assert len(set(ok.values())) == 1 and ok["centroid"] == (not poly.empty), (delta, ok, poly)
        assert ok["centroid"] == (delta <= 1e-7)
        if not poly.empty:
            assert poly.kind == PolygonKind.POINT
            np.testing.assert_allclose(poly.vertices[0], [540, 1, 540], atol=1e-7)


def test_bad_input_is_a_clear_error():
    with pytest.raises(ValueError, match="m = n \\+ 2"):
        taut.feasible_polygon(np.ones((2, 5)), [0, 0], 1, 2)
    with pytest.raises(ValueError, match="prefer_free_cables"):
        taut.feasible_polygon(SQUARE, [0, 0], 1, 100, prefer_free_cables=(1, 1))
    with pytest.raises(ValueError, match="w must have shape"):
        taut.feasible_polygon(SQUARE, [0, 0, 0], 1, 100)
