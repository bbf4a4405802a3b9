"""Coverage of the paper's case analysis (Ouyang & Shang 2016, §4.2), checked against HiGHS.

For λ1, λ2 > 0 the optimum lies on the polygon's lower-left boundary chain, between the vertex at
x_min (V1) and the vertex at y_min (V2), and the paper distinguishes the shape of that chain:

* corner — x_min and y_min are attained at one vertex (the chain is a single point, paper Fig. 4);
* Case 1 — one edge V1V2 (L_x and L_y are the same line);
* Case 2 — two edges, meeting at V3 = L_x ∩ L_y;
* Case 3 — three or more edges;
* Cases 4–6 — x_min and/or y_min lies on a free cable's own limit (a vertical / horizontal edge of
  the polygon): Case 4 with one edge between V1 and V2, Case 5 with two or more edges and one of the
  two on a limit, Case 6 with two or more edges and both on a limit (the paper's definitions).
  Where x_min is on a limit, V1 is the lower end of the vertical edge; where y_min is, V2 is the
  left end of the horizontal edge.

The other sign combinations of λ are mirror images (reflect x when λ1 < 0, y when λ2 < 0); λ with
a zero component, and λ = 0, are extra buckets (the optimal set is then a face of the polygon or
the whole polygon).

The classifier here is independent of taut: it recomputes the reduction to the plane from A, w and
``result.free_cables`` (``problems.reduce_plane``), enumerates the polygon's vertices by brute force,
orders and reflects them, and reads the case off the vertex list. Random 2×4, 3×5 and 6×8 problems
are drawn until every bucket holds at least N of them (N = 20 × --count-scale); taut's optimum is
checked against HiGHS and against the vertices of the classifier's polygon for every problem drawn.
"""

from __future__ import annotations

from collections import Counter

import numpy as np
import pytest

import problems as P
import taut

QUADRANTS = {(1, 1): "λ1>0 λ2>0", (-1, 1): "λ1<0 λ2>0", (-1, -1): "λ1<0 λ2<0", (1, -1): "λ1>0 λ2<0"}
CASES = ["corner", "case 1", "case 2", "case 3", "case 4", "case 5", "case 6"]
AXES = {(0, 1): "λ1=0 λ2>0", (0, -1): "λ1=0 λ2<0", (1, 0): "λ1>0 λ2=0", (-1, 0): "λ1<0 λ2=0"}
BUCKETS = [f"{q}: {c}" for q in QUADRANTS.values() for c in CASES] + [
    f"{a}: optimal {f}" for a in AXES.values() for f in ("vertex", "edge")
] + ["λ=0"]
PER_BUCKET = 20
KINDS = ["point2", "planar", "spatial"]  # 2×4, 3×5, 6×8
M = {"point2": 4, "planar": 5, "spatial": 8}


def lambda_signs(lam: np.ndarray, cost: np.ndarray, N: np.ndarray) -> tuple[int, int]:
    """Signs of λ = Nᵀc, with components below rounding (relative to |c|·|N|) taken as zero."""
    size = float(np.abs(cost) @ (1.0 + np.abs(N).sum(axis=1)))
    return tuple(0 if abs(v) <= 1e-12 * max(size, 1e-300) else int(np.sign(v)) for v in lam)


def classify(vertices: np.ndarray, signs: tuple[int, int], tol: float) -> tuple[str, dict]:
    """The bucket of a polygon (vertices counter-clockwise, at least 3, not collinear) for λ signs."""
    flip = np.array([-1.0 if s < 0 else 1.0 for s in signs])
    V = vertices * flip
    if flip.prod() < 0:  # one reflection turns counter-clockwise into clockwise
        V = V[::-1]
    k = len(V)
    x_min, y_min = V[:, 0].min(), V[:, 1].min()
    left = np.flatnonzero(V[:, 0] <= x_min + tol)
    bottom = np.flatnonzero(V[:, 1] <= y_min + tol)
    left_edge = np.ptp(V[left, 1]) > tol  # a vertical edge at x_min: a free cable on its limit
    bottom_edge = np.ptp(V[bottom, 0]) > tol
    info = {"left_edge": bool(left_edge), "bottom_edge": bool(bottom_edge), "vertices": k}
    if signs == (0, 0):
        return "λ=0", info
    if 0 in signs:
        axis = AXES[signs]
        face_is_edge = bottom_edge if signs[0] == 0 else left_edge
        return f"{axis}: optimal {'edge' if face_is_edge else 'vertex'}", info
    v1 = left[np.argmin(V[left, 1])]  # lowest point of the x_min face
    v2 = bottom[np.argmin(V[bottom, 0])]  # leftmost point of the y_min face
    edges = int((v2 - v1) % k)  # counter-clockwise from V1 down to V2: the lower-left chain
    info["chain_edges"] = edges
    if edges == 0:
        case = "corner"
    elif not (left_edge or bottom_edge):
        case = {1: "case 1", 2: "case 2"}.get(edges, "case 3")
    elif edges == 1:
        case = "case 4"
    elif left_edge and bottom_edge:
        case = "case 6"
    else:
        case = "case 5"
    return f"{QUADRANTS[signs]}: {case}", info


def fine_label(info: dict) -> str:
    edges = info.get("chain_edges")
    if edges is None:
        return ""
    e = {0: "0 edges", 1: "1 edge", 2: "2 edges"}.get(edges, "≥3 edges")
    f = {(False, False): "no limit face", (True, False): "x on limit", (False, True): "y on limit",
         (True, True): "x and y on limit"}[(info["left_edge"], info["bottom_edge"])]
    return f"{e}, {f}"


def random_polygon_problem(rng, kind: str, where: str = "anywhere"):
    """A random feasible problem of the given kind: a random pose, random limits, w = A·T0, and a
    random cost with entries of either sign. Where T0 lies shapes the polygon:

    * "anywhere": T0 anywhere in range, or towards the low end of it;
    * "near-limits": the n basic cables within 2 % of a limit, the two free cables (from a first
      solve; they depend on A only) mid-range: many strips pass close to T0 and the polygon has many
      short edges, so long boundary chains (Case 3) are several times likelier;
    * "mid-range": every cable in the middle 40 % of its range: large polygons that reach the free
      cables' own limits on several sides (Cases 5 and 6).
    """
    A, _ = P.GEOMETRIES[kind](rng)
    m = A.shape[1]
    t_min, t_max, _ = P.random_limits(rng, m, rng.choice(["paper", "per-cable", "per-cable"]))
    span = t_max - t_min
    if where == "near-limits":
        free = list(taut.solve(A, A @ (t_min + 0.5 * span), t_min, t_max, method="ouyang-shang").free_cables)
        d = rng.uniform(0.0, 0.02, m) * span
        T0 = np.where(rng.random(m) < 0.5, t_min + d, t_max - d)
        T0[free] = t_min[free] + span[free] * rng.uniform(0.3, 0.7, 2)
    elif where == "mid-range":
        T0 = P.point_within(rng, t_min, t_max, margin=0.3)
    else:
        T0 = P.point_within(rng, t_min, t_min + span * rng.uniform(0.05, 1.0), on_limit=0.05)
    cost = rng.uniform(-1.0, 1.0, m)
    return P.Problem(A, A @ T0, t_min, t_max, cost, family="paper-cases", label=f"{kind}/T0-{where}/random-cost", T0=T0)


def cost_for(rng, A, N, signs) -> np.ndarray:
    """A cost whose λ = Nᵀc has the given signs: c = N(NᵀN)⁻¹λ* + Aᵀμ for a random λ* of those
    signs (zero components exactly zero) and a random μ (Aᵀμ adds nothing to λ: N spans ker A)."""
    lam = np.array([s * rng.uniform(0.1, 2.0) for s in signs])
    return N @ np.linalg.solve(N.T @ N, lam) + A.T @ rng.normal(size=A.shape[0])


def plane_of(p: P.Problem, free):
    g, N = P.reduce_plane(p.A, p.w, free)
    return g, N, P.polygon(g, N, p.t_min, p.t_max)


def check_against_polygon(p: P.Problem, r: taut.Result, poly: P.Polygon, g, N, ref: P.Reference | None) -> tuple[str | None, list[str]]:
    """Classify the problem and check taut's answer against the polygon's vertices (and HiGHS when
    ``ref`` is given); returns (bucket, errors)."""
    errors = []
    if r.status != taut.Status.OPTIMAL:
        return None, [f"status {r.status.name} for a problem feasible by construction"]
    if ref is not None:
        if not ref.feasible:
            return None, [f"HiGHS says {ref.status} for a problem feasible by construction"]
        if not abs(r.objective - ref.objective) <= 1e-9 * max(1.0, abs(ref.objective)):
            errors.append(f"objective {r.objective!r} vs HiGHS {ref.objective!r}")
    if np.any(r.tensions < p.t_min) or np.any(r.tensions > p.t_max):
        errors.append("tensions outside the limits")
    if len(poly.vertices) < 3:
        return "degenerate", errors
    fx, fy = r.free_cables
    lam = N.T @ p.cost
    h = float(p.cost @ g)
    bucket, _info = classify(poly.vertices, lambda_signs(lam, p.cost, N), poly.tol)
    # taut's point in the plane, and the classifier's own optimum over the vertices
    point = np.array([r.tensions[fx], r.tensions[fy]])
    values = poly.vertices @ lam + h
    best = float(values.min())
    if not abs(best - r.objective) <= 1e-9 * max(1.0, abs(best)):
        errors.append(f"objective {r.objective!r}, best vertex of the polygon {best!r}")
    spread = max(1.0, float(np.abs(poly.vertices).max()))
    if bucket == "λ=0":
        x0, x1, y0, y1 = poly.bounds()
        centre = np.array([0.5 * (x0 + x1), 0.5 * (y0 + y1)])
        if not np.max(np.abs(point - centre)) <= 1e-7 * spread:
            errors.append(f"λ = 0: point {point.tolist()}, centre of the bounding box {centre.tolist()}")
    else:
        optimal = poly.vertices[values <= best + 1e-9 * max(1.0, abs(best))]
        if len(optimal) == 1 or bucket.endswith("optimal edge"):
            # a unique optimal vertex, or a constructed tie (λ ⟂ an edge): the vertex or the midpoint
            # of the optimal edge (its two extreme vertices along the edge)
            along = optimal @ np.array([-lam[1], lam[0]])
            target = 0.5 * (optimal[np.argmin(along)] + optimal[np.argmax(along)])
            if not np.max(np.abs(point - target)) <= 1e-7 * spread:
                errors.append(f"point {point.tolist()}, expected {target.tolist()} (optimal vertices {optimal.tolist()})")
    return bucket, errors


ALL_SIGNS = list(QUADRANTS) + list(AXES) + [(0, 0)]


def test_every_case_of_the_paper_is_covered_and_solved(rng, count_scale, report):
    """Draw random problems; for each, classify its polygon for every sign pattern of λ, and keep it
    — with its random cost when that lands in a bucket still short of N, or else with a cost
    constructed for the rarest short bucket its polygon offers. Every problem, drawn or constructed,
    is checked against HiGHS and against the classifier's polygon."""
    need = max(1, int(round(PER_BUCKET * count_scale)))
    counts, fine, failures, kinds, by_kind = Counter(), Counter(), [], Counter(), Counter()
    drawn = kept = 0
    limit = 2000 * need
    while drawn < limit:
        missing = {b for b in BUCKETS if counts[b] < need}
        if not missing:
            break
        # the rarest shapes (long chains) come mostly from the 6×8 robots
        kind = KINDS[drawn % 3] if len(missing) > 8 or drawn % 4 == 0 else "spatial"
        drawn += 1
        kinds[kind] += 1
        # steer where T0 lies towards the polygon shapes still missing (see random_polygon_problem)
        where = ["anywhere"]
        if any(b.endswith("case 3") for b in missing):
            where.append("near-limits")
        if any(b.endswith("case 6") for b in missing):
            where.append("mid-range")
        p = random_polygon_problem(rng, kind, where[int(rng.integers(0, len(where)))])
        r = taut.solve(*p.args(), method="ouyang-shang")
        if r.status != taut.Status.OPTIMAL:
            failures.append(f"{p.label}: status {r.status.name} for a problem feasible by construction "
                            f"(HiGHS: {P.reference(p).status})\n" + p.reproducer())
            continue
        g, N, poly = plane_of(p, r.free_cables)
        bucket, errors = check_against_polygon(p, r, poly, g, N, P.reference(p))
        if errors:
            failures.append(f"{p.label} [{bucket}]: " + "; ".join(errors) + "\n" + p.reproducer())
        if bucket == "degenerate" or len(poly.vertices) < 3:
            continue
        if bucket not in missing:
            offers = {classify(poly.vertices, s, poly.tol)[0]: s for s in ALL_SIGNS}
            wanted = [b for b in offers if b in missing]
            if not wanted:
                continue
            bucket = min(wanted, key=lambda b: counts[b])
            cost = cost_for(rng, p.A, N, offers[bucket])
            p = P.Problem(p.A, p.w, p.t_min, p.t_max, cost, family=p.family, label=f"{p.label.rsplit('/', 1)[0]}/cost-for-{bucket}", T0=p.T0)
            r = taut.solve(*p.args(), method="ouyang-shang")
        kept += 1
        got, errors = check_against_polygon(p, r, poly, g, N, P.reference(p))
        if got != bucket:
            errors.append(f"constructed for bucket {bucket!r}, classified {got!r}")
        if errors:
            failures.append(f"{p.label} [{got}]: " + "; ".join(errors) + "\n" + p.reproducer())
        if got is None:
            continue
        counts[got] += 1
        by_kind[got, kind] += 1
        if got in BUCKETS[:28]:
            _, info = classify(poly.vertices, lambda_signs(N.T @ p.cost, p.cost, N), poly.tol)
            fine[f"{got.split(':')[0]}: {fine_label(info)}"] += 1

    size = {"point2": "2×4", "planar": "3×5", "spatial": "6×8"}
    table = [f"{b:28s} {counts[b]:6d}   (" + ", ".join(f"{size[k]} {by_kind[b, k]}" for k in KINDS) + ")" for b in BUCKETS]
    table.append(f"problems drawn: {drawn} ({', '.join(f'{size[k]} {v}' for k, v in kinds.items())}); kept {kept} "
                 f"(with a constructed cost where needed); {drawn + kept} solved and checked against HiGHS and "
                 f"the polygon; at least {need} per bucket asked")
    table.append("kept problems by chain shape (edges from V1 to V2; faces on a free cable's limit):")
    table += [f"  {k:48s} {v:6d}" for k, v in sorted(fine.items())]
    report("paper §4.2 cases: problems per bucket", table)
    assert not failures, f"{len(failures)} problems failed; first:\n\n" + "\n\n".join(failures[:5])
    empty = [b for b in BUCKETS if counts[b] == 0]
    assert not empty, "buckets never hit:\n" + "\n".join(empty) + "\n\n" + "\n".join(table)
    short = [b for b in BUCKETS if counts[b] < need]
    assert not short, f"buckets with fewer than {need} problems:\n" + "\n".join(short) + "\n\n" + "\n".join(table)


# --------------------------------------------------------------------------------------------------
# The classifier itself, on polygons whose case is known by hand.


def _square_like(points):
    v = np.array(points, dtype=float)
    c = v.mean(axis=0)
    return v[np.argsort(np.arctan2(v[:, 1] - c[1], v[:, 0] - c[0]))]


@pytest.mark.parametrize(
    "points, signs, expected",
    [
        ([(0, 0), (1, 0), (1, 1), (0, 1)], (1, 1), "λ1>0 λ2>0: corner"),
        ([(0, 1), (1, 0), (2, 1), (1, 2)], (1, 1), "λ1>0 λ2>0: case 1"),
        ([(0, 2), (1, 0.5), (3, 0), (3, 3)], (1, 1), "λ1>0 λ2>0: case 2"),
        ([(0, 3), (0.5, 1.5), (1.5, 0.5), (3, 0), (3, 3)], (1, 1), "λ1>0 λ2>0: case 3"),
        ([(0, 3), (0, 1), (1, 0), (3, 0), (3, 3)], (1, 1), "λ1>0 λ2>0: case 4"),  # both on limits, one edge
        ([(0, 3), (0, 2), (1, 0), (3, 1), (3, 3)], (1, 1), "λ1>0 λ2>0: case 4"),
        ([(0, 3), (0, 2), (1, 0.5), (2, 0), (3, 1), (3, 3)], (1, 1), "λ1>0 λ2>0: case 5"),
        ([(0, 3), (0, 2), (1, 0.5), (2, 0), (3, 0), (3, 3)], (1, 1), "λ1>0 λ2>0: case 6"),
        ([(0, 0), (1, 0), (1, 1), (0, 1)], (-1, -1), "λ1<0 λ2<0: corner"),
        ([(0, 3), (0.5, 1.5), (1.5, 0.5), (3, 0), (3, 3)], (-1, -1), "λ1<0 λ2<0: corner"),
        ([(0, 3), (0.5, 1.5), (1.5, 0.5), (3, 0), (3, 3)], (-1, 1), "λ1<0 λ2>0: corner"),  # (3, 0)
        ([(3, 2), (2, 0.5), (0, 0), (0, 3)], (-1, 1), "λ1<0 λ2>0: case 2"),  # mirror image of case 2
        ([(0, 0), (2, 0), (3, 1), (1, 3), (0, 2)], (-1, -1), "λ1<0 λ2<0: case 1"),
        ([(0, 3), (0.5, 1.5), (1.5, 0.5), (3, 0), (3, 3)], (0, 1), "λ1=0 λ2>0: optimal vertex"),
        ([(0, 3), (0.5, 1.5), (1.5, 0.5), (3, 0), (3, 3)], (0, -1), "λ1=0 λ2<0: optimal edge"),
        ([(0, 3), (0.5, 1.5), (1.5, 0.5), (3, 0), (3, 3)], (0, 0), "λ=0"),
    ],
)
def test_classifier_on_hand_made_polygons(points, signs, expected):
    bucket, _ = classify(_square_like(points), signs, 1e-9)
    assert bucket == expected
