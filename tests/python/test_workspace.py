"""taut.workspace: flags against scipy's HiGHS on every shipped robot, wrench-closure against an
independent LP and against geometry, grids, wrench boxes, files, pictures and the CLI."""

from __future__ import annotations

import json

import numpy as np
import pytest
from scipy.optimize import linprog
from scipy.spatial import Delaunay

import taut
from taut.cli import main
from taut.workspace import CHUNK, Grid, plot_workspace, workspace, wrench_box

MODELS = taut.shipped_models()
PAPER = "ouyang-shang-2016"
PAPER_ORIENTATION = taut.rotation_zyx(*np.radians([2.0, 3.0, 1.0]))
PAPER_W = [5.0, 5.5, 5.0, 0.5, 0.4, 0.5]


def robot(name):
    return taut.Robot.load(taut.model_path(name))


def margin_lp(A, w, t_min, t_max):
    """HiGHS: the largest s with t_min + s ≤ T ≤ t_max − s and A·T = w (−inf when A·T = w has no
    solution at all). Feasible ⇔ s ≥ 0."""
    n, m = A.shape
    c = np.zeros(m + 1)
    c[-1] = -1.0
    eye = np.eye(m)
    A_ub = np.block([[-eye, np.ones((m, 1))], [eye, np.ones((m, 1))]])
    b_ub = np.concatenate([-t_min, t_max])
    res = linprog(c, A_ub=A_ub, b_ub=b_ub, A_eq=np.hstack([A, np.zeros((n, 1))]), b_eq=w,
                  bounds=[(None, None)] * (m + 1), method="highs")
    if res.status == 2:
        return -np.inf
    assert res.status == 0, res.message
    return -res.fun


def closure_lp(A):
    """HiGHS: ρ = max{s : A·T = 0, s ≤ T ≤ 1}, and the rank of A (numpy's SVD)."""
    n, m = A.shape
    c = np.zeros(m + 1)
    c[-1] = -1.0
    A_ub = np.hstack([-np.eye(m), np.ones((m, 1))])
    res = linprog(c, A_ub=A_ub, b_ub=np.zeros(m), A_eq=np.hstack([A, np.zeros((n, 1))]), b_eq=np.zeros(n),
                  bounds=[(None, 1.0)] * m + [(None, 1.0)], method="highs")
    assert res.status == 0, res.message
    return -res.fun, np.linalg.matrix_rank(A)


# Every anchor at the top: gravity keeps the cables taut.
SUSPENDED = {"acrobot", "caroca", "caroca-pulleys", "cogiro", "fast", "nist-robocrane"}


def random_sets(r, rng, positions: int):
    """Positions (80 % inside the box of the anchors and the home position, 20 % around it), two
    orientations (none for a point mass) and two wrenches whose size gives a mix of feasible and
    infeasible positions. The home position matters for suspended robots, whose anchors all lie
    at one height: the box then reaches down to where the platform works."""
    points = r.anchors if r.home_position is None else np.vstack([r.anchors, r.home_position])
    if r.name in SUSPENDED:  # as far below the home position as the anchors are above it
        points = np.vstack([points, 2 * r.home_position - r.anchors.max(axis=0)])
    lo, hi = points.min(axis=0), points.max(axis=0)
    if r.name == "fast":
        # FAST (CASPR's numbers) holds its cabin only in a thin column about the axis above z ≈ 120 m,
        # where the unique tensions A⁻¹·w exceed the 120 kN minimum: sample around it
        lo, hi = np.array([-30.0, -30.0, 100.0]), np.array([30.0, 30.0, 260.0])
    span = hi - lo
    inside = int(0.8 * positions)
    P = np.vstack([rng.uniform(lo + 0.05 * span, hi - 0.05 * span, (inside, r.dim)),
                   rng.uniform(lo - 0.1 * span, hi + 0.1 * span, (positions - inside, r.dim))])
    if r.kind == "spatial":
        tilt = 0.02 if r.name == "fast" else 0.1  # FAST, without redundancy, turns only a little
        orientations = np.array([taut.rotation_zyx(*rng.uniform(-tilt, tilt, 3)) for _ in range(2)])
        objects = list(orientations)
    elif r.kind == "planar":
        orientations = rng.uniform(-0.3, 0.3, 2)
        objects = list(orientations)
    else:
        orientations, objects = None, [None]
    scale = (1.0 if r.kind.startswith("point") else 0.1) * r.t_max.max()  # a point mass has no moments to hold
    if r.name in SUSPENDED:  # gravity keeps them taut: wrenches beside the weight, not beyond it
        scale = (0.01 if r.name == "fast" else 0.3) * r.mass * 9.81  # FAST: no redundancy to absorb them
    wrenches = rng.uniform(-scale, scale, (2, r.n_dof))
    wrenches[:, r.dim:] *= np.linalg.norm(r.attachments, axis=1).max()  # moments: force × platform size
    return P, orientations, objects, wrenches


# Robots with other redundancies than the shipped ones (r = 2): a point mass on 3 cables (r = 1) and
# one on 8 cables at the corners of a cube (r = 5).
OTHER_R = {
    "triangle-r1": {"name": "triangle-r1", "kind": "point2", "frame_anchors": [[0, 0], [2, 0], [0, 2]],
                    "tension_limits": {"min": 1.0, "max": 100.0}, "mass": 1.0},
    "cube-r5": {"name": "cube-r5", "kind": "point3",
                "frame_anchors": [[x, y, z] for x in (0, 1) for y in (0, 1) for z in (0, 1)],
                "tension_limits": {"min": 1.0, "max": 100.0}, "mass": 1.0},
}


def robot_or_test_robot(name):
    return taut.Robot.from_dict(OTHER_R[name]) if name in OTHER_R else robot(name)


@pytest.mark.parametrize("name", MODELS + list(OTHER_R))
def test_flags_agree_with_highs_on_every_shipped_robot(name, rng, count_scale):
    r = robot_or_test_robot(name)
    P, orientations, objects, wrenches = random_sets(r, rng, int(round(120 * count_scale)))
    # m = n (r = 0): the tensions are unique, A⁻¹·w, which the closed form gives exactly
    result = workspace(r, P, orientations, wrenches, method="closed-form" if r.n_cables == r.n_dof else "auto")
    agree = ambiguous = 0
    feasible_seen = infeasible_seen = 0
    tol = 1e-7 * r.t_max.max()
    for i, p in enumerate(P):
        margins = []
        for orientation in objects:
            A = r.structure_matrix(p, orientation)
            gravity = r.wrench(gravity=True, orientation=orientation)
            margins += [margin_lp(A, w + gravity, r.t_min, r.t_max) for w in wrenches]
        worst = min(margins)
        assert result.margin[i] == pytest.approx(worst, abs=tol), (name, i, p)
        if abs(worst) <= tol:
            ambiguous += 1  # on the boundary, to rounding: either answer is right
            continue
        assert result.feasible[i] == (worst > 0), (name, i, p, worst, taut.Status(int(result.status[i])).name)
        agree += 1
        feasible_seen += worst > 0
        infeasible_seen += worst < 0
    assert ambiguous <= 1
    assert feasible_seen >= 5 and infeasible_seen >= 5, (feasible_seen, infeasible_seen)
    print(f"{name}: {agree} of {len(P)} positions agree with HiGHS ({ambiguous} on the boundary)")


# Robots that have wrench closure nowhere, whose closure test can only see positions without it:
# suspended robots (every anchor at the top: no cable pulls the platform down) and robots with
# as many cables as DOF (A·T = 0 with T > 0 needs m > n).
NO_CLOSURE = SUSPENDED


@pytest.mark.parametrize("name", MODELS)
def test_closure_agrees_with_an_independent_lp(name, rng, count_scale):
    r = robot(name)
    P, orientations, objects, _ = random_sets(r, rng, int(round(120 * count_scale)))
    result = workspace(r, P, orientations, feasibility=False, closure=True)
    assert (result.status == int(taut.Status.NOT_RUN)).all()
    seen = {True: 0, False: 0}
    ambiguous = 0
    for i, p in enumerate(P):
        values = [closure_lp(r.structure_matrix(p, o)) for o in objects]
        rho = min(v for v, _ in values)
        full_rank = all(rank == r.n_dof for _, rank in values)
        if full_rank and 1e-9 < rho <= 1e-6:
            ambiguous += 1  # on the boundary of the closure workspace, to rounding
            continue
        expected = full_rank and rho > 1e-6  # without closure only T = 0 is feasible: ρ = 0
        assert result.closure[i] == expected, (name, i, p, rho, result.closure_ratio[i])
        if expected:
            assert result.closure_ratio[i] == pytest.approx(rho, abs=1e-7)
        else:
            assert not result.closure_ratio[i] > 1e-7
        seen[expected] += 1
    assert ambiguous <= 1
    assert seen[True] >= (0 if name in NO_CLOSURE else 5) and seen[False] >= 5, seen
    print(f"{name}: closure of {sum(seen.values())} of {len(P)} positions agrees with HiGHS "
          f"({seen[True]} closure, {ambiguous} on the boundary)")


@pytest.mark.parametrize("kind, anchors", [
    ("point2", [[0, 0], [2, 0], [0, 2]]),                                          # r = 1
    ("point3", [[x, y, z] for x in (0, 1) for y in (0, 1) for z in (0, 1)]),      # r = 5
])
def test_closure_for_other_redundancies_agrees_with_highs(kind, anchors, rng):
    r = taut.Robot.from_dict({"name": f"test-{kind}", "kind": kind, "frame_anchors": anchors,
                              "tension_limits": {"min": 0.0, "max": 10.0}})
    lo, hi = r.anchors.min(axis=0), r.anchors.max(axis=0)
    P = rng.uniform(lo - 0.2 * (hi - lo), hi + 0.2 * (hi - lo), (80, r.dim))
    result = workspace(r, P, feasibility=False, closure=True)
    seen = {True: 0, False: 0}
    for i, p in enumerate(P):
        rho, rank = closure_lp(r.structure_matrix(p))
        if rank == r.n_dof and 1e-9 < rho <= 1e-6:
            continue
        expected = rank == r.n_dof and rho > 1e-6
        assert result.closure[i] == expected, (kind, p, rho, result.closure_ratio[i])
        if expected:
            assert result.closure_ratio[i] == pytest.approx(rho, abs=1e-7)
        seen[expected] += 1
    assert seen[True] >= 5 and seen[False] >= 5, seen


def test_point_mass_closure_is_the_inside_of_the_anchors_hull():
    # A point mass has wrench closure exactly strictly inside the convex hull of its anchors.
    r = robot("point-mass-4")
    grid = Grid.from_count([-0.25, -0.25], [1.25, 1.25], 61)  # steps of 0.025: the square's edges are on it
    result = workspace(r, grid, closure=True, feasibility=False)
    P = result.positions
    inside = Delaunay(r.anchors).find_simplex(P) >= 0
    on_edge = inside & ((np.abs(P) < 1e-12) | (np.abs(P - 1) < 1e-12)).any(axis=1)
    assert on_edge.sum() > 0
    np.testing.assert_array_equal(result.closure, inside & ~on_edge)
    corners = (np.abs(P[:, :, None] - np.array([0.0, 1.0])) < 1e-12).any(axis=2).all(axis=1)
    assert np.isnan(result.closure_ratio[corners]).all()  # a cable of zero length
    assert (result.status[corners] == int(taut.Status.INVALID_INPUT)).all()


def test_a_box_of_wrenches_is_held_everywhere_inside_when_its_vertices_are():
    r = robot(PAPER)
    lower = np.array(PAPER_W) - [40, 40, 40, 2, 2, 2]
    upper = np.array(PAPER_W) + [40, 40, 40, 2, 2, 2]
    vertices = wrench_box(lower, upper)
    assert vertices.shape == (64, 6)
    P = np.array([[0.5, 0.5, 0.5], [0.35, 0.6, 0.45], [0.2, 0.5, 0.5], [0.7, 0.3, 0.65], [0.5, 0.5, 0.15]])
    result = workspace(r, P, PAPER_ORIENTATION, vertices)
    assert result.feasible.any() and not result.feasible.all()
    inner = np.random.default_rng(3).uniform(lower, upper, (200, 6))
    for p, feasible in zip(P, result.feasible):
        A = r.structure_matrix(p, PAPER_ORIENTATION)
        if feasible:
            assert all(taut.solve(A, w, r.t_min, r.t_max).ok for w in inner)
        else:
            assert not all(taut.solve(A, w, r.t_min, r.t_max).ok for w in vertices)


def test_wrench_box_vertices():
    v = wrench_box([0, -1, 2], [1, 1, 2])  # the last component is fixed
    assert v.shape == (4, 3)
    assert {tuple(x) for x in v} == {(0, -1, 2), (0, 1, 2), (1, -1, 2), (1, 1, 2)}
    with pytest.raises(ValueError, match=r"lower\[1\]"):
        wrench_box([0, 2], [1, 1])


def test_each_orientation_gets_its_own_weight():
    # IPAnema 2 has its centre of mass off the reference point: the weight's moment turns with R.
    r = robot("ipanema-2")
    R = np.array([taut.rotation_zyx(0.0, 0.0, 0.0), taut.rotation_zyx(0.3, 0.2, -0.1)])
    w = np.array([[1.0, 2.0, 3.0, 0.1, 0.2, 0.3]])
    result = workspace(r, [[0.0, 0.0, 3.0]], R, w)
    for o in range(2):
        np.testing.assert_allclose(result.wrenches[o, 0], w[0] + r.wrench(gravity=True, orientation=R[o]))
    assert not np.allclose(result.wrenches[0], result.wrenches[1])
    no_weight = workspace(r, [[0.0, 0.0, 3.0]], R, w, gravity=False)
    np.testing.assert_array_equal(no_weight.wrenches, np.stack([w, w]))


def test_grid_from_step_and_count():
    g = Grid.from_step([0.4, 0.4, 0.4], [0.6, 0.6, 0.6], 0.01)  # the paper's Table 1 grid
    assert g.shape == (21, 21, 21) and g.size == 9261
    np.testing.assert_allclose(g.step, 0.01)
    assert g.cell_volume == pytest.approx(1e-6)
    P = g.positions()
    assert P.shape == (9261, 3)
    np.testing.assert_allclose(P[1], [0.4, 0.4, 0.41])  # the last axis runs fastest
    np.testing.assert_allclose(P[-1], [0.6, 0.6, 0.6])
    flat = Grid.from_count([0, 0, 0.5], [1, 2, 0.5], [3, 5, 7])  # z fixed: an area
    assert flat.shape == (3, 5, 1) and flat.dimension == 2 and flat.cell_volume == pytest.approx(0.5 * 0.5)
    with pytest.raises(ValueError, match="whole"):
        Grid.from_step([0, 0, 0], [1, 1, 1], 0.3)
    with pytest.raises(ValueError, match="below"):
        Grid.from_count([0, 1, 0], [1, 0, 1], 5)
    with pytest.raises(ValueError, match="at least 2"):
        Grid.from_count([0, 0, 0], [1, 1, 1], 1)
    with pytest.raises(ValueError, match="axis 2: 4 points on the zero-length span 0.5 … 0.5 would repeat"):
        Grid((0.3, 0.3, 0.5), (0.7, 0.7, 0.5), (3, 3, 4))  # 36 positions, 9 of them different
    assert np.isnan(Grid.from_count([0.5] * 3, [0.5] * 3, 3).cell_volume)  # one point: no extent (was 1)


def test_fraction_volume_and_files(tmp_path):
    r = robot(PAPER)
    grid = Grid.from_count([0.3, 0.3, 0.3], [0.7, 0.7, 0.7], 9)
    result = workspace(r, grid, PAPER_ORIENTATION, PAPER_W, closure=True)
    assert result.fraction == pytest.approx(result.feasible.mean())
    assert result.feasible.all() and result.volume == pytest.approx(0.4**3, rel=1e-12)  # the box's
    assert result.grid_view(result.feasible).shape == (9, 9, 9)
    data = np.load(result.save(tmp_path / "ws.npz"))
    np.testing.assert_array_equal(data["feasible"], result.feasible)
    np.testing.assert_array_equal(data["status"], result.status)
    np.testing.assert_array_equal(data["closure_ratio"], result.closure_ratio)
    np.testing.assert_array_equal(np.column_stack([data["x"], data["y"], data["z"]]), result.positions)
    np.testing.assert_array_equal(data["grid_count"], [9, 9, 9])
    np.testing.assert_array_equal(data["margin"], result.margin)
    table = np.genfromtxt(result.save(tmp_path / "ws.csv"), delimiter=",", names=True)
    assert table.dtype.names == ("x", "y", "z", "status", "feasible", "margin", "closure", "closure_ratio")
    np.testing.assert_allclose(table["margin"], result.margin, rtol=1e-9)
    np.testing.assert_allclose(table["x"], result.positions[:, 0], rtol=1e-9)
    np.testing.assert_array_equal(table["feasible"], result.feasible)
    with open(tmp_path / "ws.csv") as f:  # status by name, as in the trajectory CSV
        names = [line.split(",")[3] for line in f.read().splitlines()[1:]]
    assert names == [taut.Status(int(v)).name for v in result.status]
    with pytest.raises(ValueError, match=".npz or .csv"):
        result.save(tmp_path / "ws.txt")


def test_a_box_feasible_everywhere_has_the_box_volume(capsys):
    """Not (count/(count − 1))^d times it, as counting every point as a whole cell gave (1.95 times
    for 5³ points); a grid of one point has no volume (it was 1)."""
    r = robot(PAPER)
    box = workspace(r, Grid.from_count([0.4] * 3, [0.6] * 3, 5), margin=False, closure=True)
    assert box.feasible.all() and box.closure.all()
    assert box.volume == pytest.approx(0.2**3, rel=1e-12) and box.closure_volume == pytest.approx(0.2**3, rel=1e-12)
    plane = workspace(r, Grid.from_count([0.4, 0.4, 0.5], [0.6, 0.7, 0.5], 5), margin=False)
    assert plane.feasible.all() and plane.volume == pytest.approx(0.2 * 0.3, rel=1e-12)
    part = workspace(r, Grid.from_count([0.1] * 3, [0.9] * 3, 9), PAPER_ORIENTATION, PAPER_W, margin=False)
    assert 0 < part.feasible.sum() < 729
    ends = np.where(np.isin(np.arange(9), [0, 8]), 0.5, 1.0)  # the trapezoid rule: half a cell per end
    weights = ends[:, None, None] * ends[None, :, None] * ends[None, None, :]
    assert part.volume == pytest.approx((weights.ravel() * part.feasible).sum() * 0.1**3, rel=1e-12)
    point = workspace(r, Grid.from_count([0.5] * 3, [0.5] * 3, 1), margin=False)
    assert point.feasible.all() and np.isnan(point.volume)
    code, out, _ = run(capsys, "workspace", "--grid", "0.4", "0.6", "0.4", "0.6", "0.4", "0.6", "--count", "5", "--json")
    assert code == 0 and json.loads(out)["volume"] == pytest.approx(0.2**3, rel=1e-12)
    code, out, _ = run(capsys, "workspace", "--grid", "0.5", "0.5", "0.5", "0.5", "0.5", "0.5", "--json")
    assert code == 0 and json.loads(out)["volume"] is None
    code, out, _ = run(capsys, "workspace", "--grid", "0.4", "0.6", "0.4", "0.7", "0.5", "0.5", "--count", "5")
    assert code == 0 and "area 0.06 m²" in out


def test_threads_and_chunks_do_not_change_the_answer():
    r = robot("point-mass-4")
    grid = Grid.from_count([-0.1, -0.1], [1.1, 1.1], [300, 250])  # 75,000 positions: two chunks
    assert grid.size > CHUNK
    calls = []
    many = workspace(r, grid, closure=True, progress=lambda done, total: calls.append((done, total)))
    one = workspace(r, grid, closure=True, threads=1)
    np.testing.assert_array_equal(many.status, one.status)
    np.testing.assert_array_equal(many.closure_ratio, one.closure_ratio)
    assert calls == [(CHUNK, grid.size), (grid.size, grid.size)]


def test_bad_input_names_the_argument():
    paper, point = robot(PAPER), robot("point-mass-4")
    with pytest.raises(ValueError, match=r"positions must have shape \(k, 3\)"):
        workspace(paper, [[0.5, 0.5]])
    with pytest.raises(ValueError, match="grid has 3 axes"):
        workspace(point, Grid.from_count([0, 0, 0], [1, 1, 1], 3))
    with pytest.raises(ValueError, match="point mass"):
        workspace(point, [[0.5, 0.5]], orientations=[0.1])
    with pytest.raises(ValueError, match="orientations"):
        workspace(paper, [[0.5, 0.5, 0.5]], orientations=np.ones((3, 3)))
    with pytest.raises(ValueError, match=r"orientations of a planar robot \(planar-5\) .*got shape \(3, 3\)"):
        workspace(robot("planar-5"), [[1.0, 0.75]], orientations=np.eye(3))  # was 9 angles
    with pytest.raises(ValueError, match=r"wrenches must have shape \(6,\) or \(s, 6\)"):
        workspace(paper, [[0.5, 0.5, 0.5]], wrenches=[1.0, 2.0])
    with pytest.raises(ValueError, match="positions.*finite"):
        workspace(paper, [[0.5, np.nan, 0.5]])
    with pytest.raises(ValueError, match="threads"):
        workspace(paper, [[0.5, 0.5, 0.5]], threads=0)
    with pytest.raises(ValueError, match="method"):
        workspace(paper, [[0.5, 0.5, 0.5]], method="nope")


def test_picture(tmp_path):
    pytest.importorskip("matplotlib")
    r = robot(PAPER)
    result = workspace(r, Grid.from_count([0.1] * 3, [0.9] * 3, 15), PAPER_ORIENTATION, PAPER_W, closure=True)
    path = plot_workspace(result, tmp_path / "ws.png", robot=r)
    assert path.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    flat = workspace(robot("planar-5"), Grid.from_count([0, 0], [2, 1.5], 21))
    assert plot_workspace(flat, tmp_path / "planar.png").stat().st_size > 0


def test_a_vertical_slice_is_drawn_on_its_own_two_axes(tmp_path, monkeypatch):
    """A grid at fixed y was drawn as 41 empty x–y strips, one per z."""
    pytest.importorskip("matplotlib")
    from matplotlib.figure import Figure

    drawn = []
    monkeypatch.setattr(Figure, "savefig", lambda fig, *args, **kwargs: drawn.append(fig))
    result = workspace(robot(PAPER), Grid.from_count([0, 0.5, 0], [1, 0.5, 1], [41, 1, 41]), margin=False)
    assert 0 < result.feasible.sum() < result.feasible.size
    plot_workspace(result, tmp_path / "xz.png", robot=robot(PAPER))
    panels = [ax for ax in drawn[0].get_axes() if ax.images]
    assert len(panels) == 1 and (panels[0].get_xlabel(), panels[0].get_ylabel()) == ("x [m]", "z [m]")
    shown = np.asarray(panels[0].images[0].get_array())  # rows z, columns x
    np.testing.assert_array_equal(shown, 2 * result.feasible.reshape(41, 41).T)
    assert panels[0].get_ylim()[1] > 0.9  # z up to 1 m, not a strip of one point


def run(capsys, *argv):
    code = main(list(argv))
    out, err = capsys.readouterr()
    return code, out, err


def test_cli_prints_the_fraction_and_writes_the_files(capsys, tmp_path):
    pytest.importorskip("matplotlib")
    npz, png = tmp_path / "ws.npz", tmp_path / "ws.png"
    code, out, err = run(capsys, "workspace", "--grid", "0.3", "0.7", "0.3", "0.7", "0.3", "0.7", "--step", "0.05",
                         "--orientation", "2", "3", "1", "--degrees", "--wrench", *map(str, PAPER_W),
                         "--closure", "-o", str(npz), "--plot", str(png))
    assert code == 0 and err == ""
    result = workspace(robot(PAPER), Grid.from_step([0.3] * 3, [0.7] * 3, 0.05), PAPER_ORIENTATION, PAPER_W)
    assert f"({100 * result.fraction:.2f} %)" in out
    assert "9 × 9 × 9 = 729 positions" in out and "wrench-closure" in out
    np.testing.assert_array_equal(np.load(npz)["feasible"], result.feasible)
    assert png.stat().st_size > 0


def test_cli_json_and_csv(capsys, tmp_path):
    csv = tmp_path / "ws.csv"
    code, out, _ = run(capsys, "workspace", "--robot", "point-mass-4", "--count", "11", "--wrench-box", "-5", "-5",
                       "5", "5", "--json", "-o", str(csv))
    assert code == 0
    data = json.loads(out)
    assert data["grid"]["positions"] == 121 and data["wrenches_per_orientation"] == 4 and data["gravity"]
    table = np.genfromtxt(csv, delimiter=",", names=True)
    assert len(table) == 121 and int(table["feasible"].sum()) == data["feasible"]
    assert data["fraction"] == pytest.approx(data["feasible"] / 121)
    held = table["margin"][table["feasible"] == 1]
    assert data["margin"]["min"] == pytest.approx(held.min()) and (held >= 0).all()
    code, out, _ = run(capsys, "workspace", "--robot", "point-mass-4", "--count", "11", "--no-margin", "--json")
    assert code == 0 and json.loads(out)["margin"] is None


@pytest.mark.parametrize(
    "argv, message",
    [
        (["--grid", "0", "1", "0", "1"], "--grid takes 6 values"),
        (["--count", "3", "4"], "--count takes 1 value or 3"),
        (["--wrench", "1", "2"], "--wrench needs 6 values"),
        (["--wrench-box", "1", "2"], "--wrench-box needs 12 values"),
        (["-o", "out.txt"], ".npz or .csv"),
        (["--step", "0.3"], "whole number"),
    ],
)
def test_cli_errors_are_one_line(capsys, argv, message):
    code, out, err = run(capsys, "workspace", *argv)
    assert code == 2 and out == ""
    assert message in err and err.count("\n") == 1
