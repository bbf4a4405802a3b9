"""Interference: cable–cable distances against a brute-force sampling of both segments (a dense grid,
refined by a nested ternary search: the distance is convex in the two segment parameters) on
thousands of random poses; cable–platform against the depth of the segment in scipy's convex hull
(sampled, then refined: the depth is concave along the segment); a hand-built crossing; the sweep
of ``taut.workspace(..., interference=True)`` against one pose at a time; robot-file checks."""

from __future__ import annotations

import numpy as np
import pytest
from scipy.spatial import ConvexHull

import taut
from taut.interference import convex_body, segment_distances


def _brute_distance(a, b, c, d):
    """min over s, t ∈ [0, 1] of |a + s(b − a) − c − t(d − c)| for k pairs at once, (k, 3) each."""
    (ux, uy, uz), (vx, vy, vz), (wx, wy, wz) = (b - a).T, (d - c).T, (a - c).T

    def f(s, t):
        return np.sqrt((wx + s * ux - t * vx) ** 2 + (wy + s * uy - t * vy) ** 2 + (wz + s * uz - t * vz) ** 2)

    k = len(a)
    grid = np.linspace(0, 1, 21)
    best = np.full(k, np.inf)
    for s in grid:
        for t in grid:
            best = np.minimum(best, f(np.full(k, s), np.full(k, t)))

    def golden(g):
        """A minimiser of a convex g on [0, 1], for k problems at once (golden-section search)."""
        r = (np.sqrt(5) - 1) / 2
        lo, hi = np.zeros(k), np.ones(k)
        x1, x2 = hi - r * (hi - lo), lo + r * (hi - lo)
        f1, f2 = g(x1), g(x2)
        for _ in range(50):  # 0.618^50 ≈ 4e-11 of the segment: below 1e-10 m on these robots
            left = f1 <= f2
            hi, lo = np.where(left, x2, hi), np.where(left, lo, x1)
            new = np.where(left, hi - r * (hi - lo), lo + r * (hi - lo))
            fn = g(new)
            x1, x2 = np.where(left, new, x2), np.where(left, x1, new)
            f1, f2 = np.where(left, fn, f2), np.where(left, f1, fn)
        # the minimiser is often an end (the cables' common platform side): the search only nears it
        candidates = np.stack([(lo + hi) / 2, np.zeros(k), np.ones(k)])
        values = np.stack([g(x) for x in candidates])
        return candidates[np.argmin(values, axis=0), np.arange(k)]

    def inner(s):
        return f(s, golden(lambda t: f(s, t)))

    refined = inner(golden(inner))
    assert np.all(refined <= best + 1e-10)  # the search found the grid's minimum or better
    return np.minimum(refined, best)


def _segments(robot, p, R):
    """Both ends of every cable, from the robot's own description (exit points from cable_runs)."""
    runs = robot.cable_runs(p, R)
    dim = robot.dim
    R3 = np.eye(3) if R is None else (taut.rotation_zyx(R, 0, 0) if np.ndim(R) == 0 else R)
    platform = (np.pad(p, (0, 3 - dim)) + np.pad(robot.attachments, ((0, 0), (0, 3 - dim))) @ R3.T)
    frame = np.pad(runs.exit_points, ((0, 0), (0, 3 - dim)))
    return platform, frame


def _random_poses(robot, rng, count):
    centre = robot.home_position if robot.home_position is not None else robot.anchors.mean(axis=0)
    spread = 0.25 * np.ptp(robot.anchors, axis=0)
    for _ in range(count):
        p = centre + rng.uniform(-1, 1, robot.dim) * spread
        if robot.kind == "spatial":
            yield p, taut.rotation_zyx(*rng.uniform(-0.8, 0.8, 3))
        elif robot.kind == "planar":
            yield p, float(rng.uniform(-0.8, 0.8))
        else:
            yield p, None


def test_segment_distance_agrees_with_sampling_with_degenerate_cases(rng):
    k = 3000
    a, b, c, d = (rng.uniform(-1, 1, (k, 3)) for _ in range(4))
    d[0::6] = c[0::6] + 0.6 * (b[0::6] - a[0::6])  # parallel
    b[1::6] = a[1::6]  # a point against a segment
    b[2::6], d[2::6] = a[2::6], c[2::6]  # two points
    c[3::6] = a[3::6] + 0.2 * (b[3::6] - a[3::6])  # collinear, overlapping
    d[3::6] = a[3::6] + 1.5 * (b[3::6] - a[3::6])
    d[4::6] = c[4::6] + (b[4::6] - a[4::6]) + 1e-7 * rng.normal(size=(len(d[4::6]), 3))  # nearly parallel
    got = segment_distances(a, b, c, d)
    expected = _brute_distance(a, b, c, d)
    np.testing.assert_allclose(got[:, 0], expected, rtol=0, atol=1e-9)
    assert np.all((got[:, 1:] >= 0) & (got[:, 1:] <= 1))
    points = np.linalg.norm(a + got[:, 1:2] * (b - a) - c - got[:, 2:3] * (d - c), axis=1)
    np.testing.assert_allclose(points, got[:, 0], rtol=0, atol=1e-14)


@pytest.mark.parametrize("name, count", [("ouyang-shang-2016", 800), ("ipanema-1", 400), ("caroca-pulleys", 400),
                                         ("planar-5", 400)])
def test_cable_distances_agree_with_sampling_on_random_poses(name, count, rng):
    robot = taut.Robot.load(taut.model_path(name))
    m = robot.n_cables
    rows, results = [], []
    for p, R in _random_poses(robot, rng, count):
        try:
            platform, frame = _segments(robot, p, R)
        except ValueError:  # a cable without direction (a pulley's degenerate pose): not this test's case
            continue
        diameter = float(rng.uniform(0, 0.05))
        result = taut.interference(robot, p, R, diameter=diameter)
        results.append(result)
        rows.append((platform, frame))
    i, j = np.triu_indices(m, 1)
    a = np.concatenate([pl[i] for pl, _ in rows])
    b = np.concatenate([fr[i] for _, fr in rows])
    c = np.concatenate([pl[j] for pl, _ in rows])
    d = np.concatenate([fr[j] for _, fr in rows])
    brute = _brute_distance(a, b, c, d).reshape(len(rows), -1)
    shared = (np.abs(robot.attachments[i] - robot.attachments[j]).max(axis=1) <= 1e-12) | (
        np.abs(robot.anchors[i] - robot.anchors[j]).max(axis=1) <= 1e-12)
    got = np.stack([r.distances[i, j] for r in results])
    assert np.isnan(got[:, shared]).all()
    np.testing.assert_allclose(got[:, ~shared], brute[:, ~shared], rtol=0, atol=1e-9)
    for result, distances in zip(results, brute):
        expected = {(int(x), int(y)) for x, y, dist, skip in zip(i, j, distances, shared)
                    if not skip and dist < result.diameter - 1e-9}
        ambiguous = {(int(x), int(y)) for x, y, dist in zip(i, j, distances) if abs(dist - result.diameter) <= 1e-9}
        assert expected <= set(result.pairs) <= expected | ambiguous
    assert len(rows) >= 0.9 * count


def _depth_along(hull: ConvexHull, a, b):
    """The largest depth inside the hull of each segment a–b ((k, 3) each) past its first end:
    scipy's facet equations n·x + c ≤ 0; the depth min_k −(n_k·x + c_k) is concave in t, so a grid
    and a ternary search around its best point find the maximum."""
    eq = hull.equations

    def depth(t):  # t (k, j) → (k, j)
        x = a[:, None, :] + t[..., None] * (b - a)[:, None, :]
        return (-(x @ eq[:, :3].T + eq[:, 3])).min(axis=2)

    samples = 200
    t = np.broadcast_to(np.linspace(1e-6, 1, samples), (len(a), samples))
    values = depth(t)
    best = t[0, np.argmax(values, axis=1)]
    lo, hi = np.maximum(best - 1 / samples, 1e-6), np.minimum(best + 1 / samples, 1.0)
    for _ in range(50):
        m1, m2 = lo + (hi - lo) / 3, hi - (hi - lo) / 3
        left = depth(m1[:, None])[:, 0] >= depth(m2[:, None])[:, 0]
        hi, lo = np.where(left, m2, hi), np.where(left, lo, m1)
    return np.maximum(values.max(axis=1), depth(((lo + hi) / 2)[:, None])[:, 0])


def test_cables_through_the_platform_agree_with_the_hull(rng):
    robot = taut.Robot.load(taut.model_path("ouyang-shang-2016"))
    hull = ConvexHull(robot.attachments)
    body = convex_body(robot.attachments)
    a, b, flagged = [], [], []
    for p, _ in _random_poses(robot, rng, 600):
        R = taut.rotation_zyx(*rng.uniform(-np.pi, np.pi, 3))
        try:
            result = taut.interference(robot, p, R)
        except ValueError:
            continue
        platform, frame = _segments(robot, p, R)
        a.append((platform - p) @ R)  # the platform frame: Rᵀ·(x − p) for each row
        b.append((frame - p) @ R)
        flagged.append(np.isin(np.arange(robot.n_cables), result.platform_cables))
    depth = _depth_along(hull, np.concatenate(a), np.concatenate(b))
    flagged = np.concatenate(flagged)
    clear = np.abs(depth - body.tolerance) > 1e-9  # at the tolerance either answer is right
    np.testing.assert_array_equal(flagged[clear], depth[clear] > body.tolerance)
    assert flagged.sum() > 100  # the test saw cables run through the block


def test_a_hand_built_crossing_is_found_with_its_pair():
    # The paper's robot with the attachments of cables 0 and 1 swapped: at the centre both cables run
    # in the vertical plane through the z axis and the platform's (−, −) edge, from (0, 0, 0) up to the
    # upper corner and from (0, 0, 1) down to the lower one: they cross.
    d = taut.Robot.load(taut.model_path("ouyang-shang-2016")).to_dict()
    d["platform_attachments"][0], d["platform_attachments"][1] = d["platform_attachments"][1], d["platform_attachments"][0]
    crossed = taut.Robot.from_dict(d)
    result = taut.interference(crossed, [0.5, 0.5, 0.5], np.eye(3), diameter=0.005)
    assert result.kind == "cable-cable" and result.interferes
    assert result.pairs == [(0, 1)]
    assert result.distances[0, 1] == pytest.approx(0.0, abs=1e-15)
    straight = taut.interference(taut.Robot.load(taut.model_path("ouyang-shang-2016")), [0.5, 0.5, 0.5], np.eye(3),
                                 diameter=0.005)
    assert straight.kind == "none" and straight.pairs == [] and straight.clearance > 0.005


def test_workspace_sweep_agrees_with_one_pose_at_a_time(rng):
    robot = taut.Robot.load(taut.model_path("ouyang-shang-2016"))
    grid = taut.Grid.from_count([0.2, 0.2, 0.2], [0.8, 0.8, 0.8], 5)
    orientations = np.stack([taut.rotation_zyx(*rng.uniform(-1.2, 1.2, 3)) for _ in range(3)])
    result = taut.workspace(robot, grid, orientations, interference=True, diameter=0.05, margin=False)
    sweep = result.interference
    assert 0 < result.interference_free.sum() < len(result)
    for k, p in enumerate(result.positions):
        single = [taut.interference(robot, p, R, diameter=0.05) for R in orientations]
        first = next((o for o, s in enumerate(single) if s.interferes), -1)
        assert sweep.orientation[k] == first
        assert sweep.clearance[k] == min(s.clearance for s in single)
        if first >= 0:
            s = single[first]
            if s.kind == "cable-cable":
                assert (sweep.cable_a[k], sweep.cable_b[k]) == s.pairs[0]
            else:
                assert sweep.kind[k] == 2 and sweep.cable_a[k] == s.platform_cables[0] and sweep.cable_b[k] == -1
    assert "interference_free" in result.columns()


def test_platform_shape_in_the_robot_file():
    d = taut.Robot.load(taut.model_path("ipanema-1")).to_dict()
    box = [[x, y, z] for x in (-0.06, 0.06) for y in (-0.06, 0.06) for z in (0.0, 0.1)]  # above the plate
    d["platform_shape"] = {"vertices": box}
    robot = taut.Robot.from_dict(d)
    assert robot.platform_shape.shape == (8, 3)
    assert taut.Robot.from_dict(robot.to_dict()) == robot
    # At the centre every cable leaves its corner of the box outwards (the upper ones up and out,
    # the lower ones down); half a turn about z sends the upper ones inwards and up, through the box.
    assert taut.interference(robot, [0, 0, 1], np.eye(3)).platform_cables == []
    turned = taut.interference(robot, [0, 0, 1], taut.rotation_zyx(np.pi, 0, 0))
    assert turned.platform_cables == [0, 1, 2, 3]
    # ... and crossed over, neighbouring cables meet (an X between the platform and the frame): with
    # the default diameter 0 that is cable-cable, which the kind names first
    assert turned.kind == "cable-cable" and (0, 1) in turned.pairs and turned.distances[0, 1] == 0.0
    assert taut.interference(robot, [0, 0, 1], taut.rotation_zyx(np.pi, 0, 0), platform=False).platform_cables == []
    # without the box, the flat square of attachments: a cable can only cross it, and none does here
    plain = taut.Robot.load(taut.model_path("ipanema-1"))
    assert taut.interference(plain, [0, 0, 1], taut.rotation_zyx(np.pi, 0, 0)).platform_cables == []
    with pytest.raises(taut.RobotFileError, match=r"platform_attachments\[0\].*inside platform_shape"):
        taut.Robot.from_dict({**d, "platform_shape": {"vertices": [[2 * x, 2 * y, z - 0.05] for x, y, z in box]}})
    with pytest.raises(taut.RobotFileError, match="unknown key 'platform_shape.vertex'"):
        taut.Robot.from_dict({**d, "platform_shape": {"vertex": box}})
    with pytest.raises(taut.RobotFileError, match="one line"):
        taut.Robot.from_dict({**d, "platform_shape": {"vertices": [[0, 0, 0], [1, 0, 0], [2, 0, 0]]}})


def test_bad_input_names_the_argument():
    robot = taut.Robot.load(taut.model_path("ouyang-shang-2016"))
    with pytest.raises(ValueError, match="diameter = -0.1"):
        taut.interference(robot, [0.5, 0.5, 0.5], diameter=-0.1)
    with pytest.raises(ValueError, match="position must have shape"):
        taut.interference(robot, [0.5, 0.5])
    with pytest.raises(ValueError, match=r"cable 1 \(index 0\) has zero length"):
        taut.interference(robot, robot.anchors[0] - robot.attachments[0])


def test_the_readme_example_runs():
    import os

    readme = open(os.path.join(os.path.dirname(__file__), "..", "..", "README.md"), encoding="utf-8").read()
    block = readme.split("## Forward kinematics and interference")[1].split("```python")[1].split("```")[0]
    names = {"np": np, "taut": taut}
    exec(block, names)
    assert names["fk"].status == taut.ForwardKinematicsStatus.CONVERGED
    assert (names["track"].status == 0).all()
    assert names["hit"].kind == "none"
    assert 0 < names["ws"].interference_free.mean() <= 1


def test_workspace_figure_marks_the_interfering_positions(tmp_path):
    pytest.importorskip("matplotlib")
    robot = taut.Robot.load(taut.model_path("ipanema-2"))
    turns = np.stack([taut.rotation_zyx(a, 0.0, 0.0) for a in np.radians([-15.0, 15.0])])
    grid = taut.Grid.from_count([-3.5, -2.5, 2.0], [3.5, 2.5, 3.0], [15, 11, 2])
    result = taut.workspace(robot, grid, turns, interference=True, diameter=0.01)
    assert 0 < result.interference_free.mean() < 1
    path = taut.plot_workspace(result, tmp_path / "ws.png", robot)
    assert path.read_bytes()[:4] == b"\x89PNG"


def test_cables_that_meet_interfere_with_the_default_diameter():
    # "0: only cables that meet": two crossing cables' computed distance is ~1e-17 m, reported as 0
    anchors = [[0.2, 2, 3], [0.4, 1.8, 3], [2, 2, 3], [-2, 2, 3], [-2, -2, 3], [2, -2, 3], [2, -2, 0], [-2, -2, 0]]
    attach = [[0.2, 0, 0], [0, 0.2, 0], [0.1, 0.1, 0.1], [-0.1, 0.1, 0.1], [-0.1, -0.1, 0.1], [0.1, -0.1, 0.1],
              [0.1, -0.1, -0.1], [-0.1, -0.1, -0.1]]
    robot = taut.Robot.from_dict({"name": "cross", "kind": "spatial", "frame_anchors": anchors,
                                  "platform_attachments": attach, "tension_limits": {"min": 0, "max": 10}})
    hit = taut.interference(robot, [0.0, 0.0, 1.0], np.eye(3))  # cables 0 and 1 both pass (0.2, 1, 2)
    assert hit.kind == "cable-cable" and (0, 1) in hit.pairs and hit.distances[0, 1] == 0.0
    # cables 0 and 1 cross at their midpoints at every translation (their ends are offset by ±d);
    # turning the platform about z parts them
    turned = taut.rotation_zyx(0.3, 0, 0)
    ws = taut.workspace(robot, [[0.0, 0.0, 1.0]], [np.eye(3)], interference=True, feasibility=False,
                        progress=False, threads=1)
    ws_turned = taut.workspace(robot, [[0.0, 0.0, 1.0]], [turned], interference=True, feasibility=False,
                               progress=False, threads=1)
    assert ws.interference_free.tolist() == [False] and ws_turned.interference_free.tolist() == [True]
    # planar-5's two lower cables cross by design (the module docstring)
    five = taut.interference(taut.Robot.load(taut.model_path("planar-5")), [-0.1, 0.2], 0.0)
    assert five.kind == "cable-cable" and five.distances[0, 1] == 0.0
    # cables apart by more than rounding keep their distance and do not meet
    apart = taut.interference(robot, [0.0, 0.0, 1.0], turned)
    assert apart.kind == "none" and apart.distances[0, 1] > 1e-3
