"""solve_trajectory: the same answers as solve() sample by sample, consistent free cables, the rate
limit, and continuity diagnostics that find real jumps and only those."""

import numpy as np
import pytest

import taut
from taut import Status
from taut.figures import paper_trajectories
import problems as P

PAPER = taut.Robot.load(taut.model_path("ouyang-shang-2016"))
POINT = taut.Robot.load(taut.model_path("point-mass-4"))


def paper(name):
    tr = paper_trajectories()[name]
    return tr["positions"], tr["orientation"], tr["wrenches"]


@pytest.mark.parametrize("name", ["line", "sweep"])
@pytest.mark.parametrize("method", ["min-norm", "centroid", "ouyang-shang", "max-margin", "feasible-center"])
def test_the_papers_trajectories_are_continuous(name, method):
    res = taut.solve_trajectory(PAPER, *paper(name), method=method)
    assert res.ok.all() and len(res) == (126 if name == "line" else 91)
    c = res.continuity
    assert c.continuous, c.summary()
    assert c.max_score < 2.0  # every step within a factor 2 of its neighbours' rate
    # the free cables stay put along the way
    assert len(np.unique(res.free_cables, axis=0)) == 1


@pytest.mark.parametrize("method", ["min-norm", "centroid", "ouyang-shang", "max-margin"])
def test_samples_agree_with_solve(method):
    # These methods do not depend on the free cables, so solve() per sample must agree.
    P, R, W = paper("line")
    res = taut.solve_trajectory(PAPER, P, R, W, method=method)
    A = PAPER.structure_matrices(P, R)
    for s in range(0, len(res), 5):
        r = taut.solve(A[s], W[s], PAPER.t_min, PAPER.t_max, method=method)
        np.testing.assert_allclose(res.tensions[s], r.tensions, atol=1e-7)
        assert res.status[s] == int(r.status)
        assert res.margin[s] == pytest.approx(r.margin, abs=1e-7)


def test_consistent_free_cables_keep_the_theorem1_point_continuous():
    # Solved pose by pose, the reduction's own choice of free cables changes along the line, and the
    # Theorem 1 point (centre of the bounding box in those coordinates) jumps with it; the
    # trajectory solver keeps the first choice while it stays well conditioned.
    P, R, W = paper("line")
    A = PAPER.structure_matrices(P, R)
    alone = [taut.solve(a, w, PAPER.t_min, PAPER.t_max, method="feasible-center") for a, w in zip(A, W)]
    assert len({r.free_cables for r in alone}) > 1
    c = taut.continuity(A, W, np.array([r.tensions for r in alone]))
    assert not c.continuous and c.max_step > 10
    res = taut.solve_trajectory(PAPER, P, R, W, method="feasible-center")
    assert res.continuous
    assert (res.free_cables == res.free_cables[0]).all()
    # and the first sample's choice can be given
    res = taut.solve_trajectory(PAPER, P, R, W, method="feasible-center", prefer_free_cables=(6, 7))
    assert tuple(res.free_cables[0]) == (6, 7)


def test_a_real_jump_is_found_and_grows_with_finer_sampling():
    # max-margin on the point mass holding (10, 3) N, moving along y = 0.5: its optimum leaves
    # one vertex for another at x = 0.5 (an LP's discontinuity); min-norm and centroid stay smooth.
    scores = []
    for k in (61, 601):
        x = np.linspace(0.2, 0.8, k)
        P = np.stack([x, np.full(k, 0.5)], axis=1)
        mm = taut.solve_trajectory(POINT, P, None, [10.0, 3.0], method="max-margin")
        assert not mm.continuous
        jumps = mm.continuity.jump_indices
        assert np.all(np.abs(x[jumps] - 0.5) < 0.02), x[jumps]
        scores.append(mm.continuity.max_score)
        for method in ("min-norm", "centroid"):
            assert taut.solve_trajectory(POINT, P, None, [10.0, 3.0], method=method).continuous
    assert scores[1] > 5 * scores[0]  # the step stays while the motion shrinks


def test_continuity_definition_on_hand_made_data():
    k = 20
    A = np.zeros((k, 1, 2))
    A[:, 0, 0] = np.linspace(1.0, 2.0, k)  # the data moves uniformly
    A[:, 0, 1] = 1.0
    w = np.ones((k, 1))
    T = np.stack([np.linspace(10, 20, k), np.full(k, 5.0)], axis=1)
    c = taut.continuity(A, w, T)
    assert c.continuous and c.max_score == pytest.approx(1.0)
    # a kink (the rate triples) is no jump
    T2 = T.copy()
    T2[10:, 0] = T[10, 0] + 3 * (T[10:, 0] - T[10, 0])
    assert taut.continuity(A, w, T2).continuous
    # a jump of 4 normal steps is
    T3 = T.copy()
    T3[12:, 0] += 4 * (T[1, 0] - T[0, 0])
    c3 = taut.continuity(A, w, T3)
    assert list(c3.jump_indices) == [12] and c3.max_step_at == 12
    # a failed sample is skipped, and steps next to it are not judged
    T4 = T.copy()
    T4[5] = np.nan
    c4 = taut.continuity(A, w, T4)
    assert np.isnan(c4.steps[5]) and np.isnan(c4.steps[6]) and c4.continuous
    # no data change but a change of tensions is a jump
    A5 = A.copy()
    A5[8] = A5[7]
    T5 = T.copy()
    T5[8] = T5[7] + 0.5
    T5[9:] += 0.5
    assert 8 in taut.continuity(A5, w, T5).jump_indices


def test_max_rate_keeps_steps_within_the_band():
    P, R, W = paper("line")
    free = taut.solve_trajectory(PAPER, P, R, W, method="centroid")
    rate = 3.0  # below the centroid's largest step (about 4 N)
    assert free.continuity.max_step > rate
    res = taut.solve_trajectory(PAPER, P, R, W, method="centroid", max_rate=rate)
    assert res.ok.all()
    steps = np.max(np.abs(np.diff(res.tensions, axis=0)), axis=1)
    within = ~res.rate_exceeded[1:]
    assert within.any()
    assert np.all(steps[within] <= rate + 1e-9)
    # a rate far above every step changes nothing
    loose = taut.solve_trajectory(PAPER, P, R, W, method="min-norm", max_rate=100.0)
    plain = taut.solve_trajectory(PAPER, P, R, W, method="min-norm")
    np.testing.assert_allclose(loose.tensions, plain.tensions, atol=1e-9)
    assert not loose.rate_exceeded.any()
    # a rate too small to follow the motion is reported, and those samples are solved without it
    tight = taut.solve_trajectory(PAPER, P, R, W, method="feasible-center", max_rate=0.01)
    assert tight.rate_exceeded.sum() > 0 and tight.ok.all()
    with pytest.raises(ValueError, match="max_rate"):
        taut.solve_trajectory(PAPER, P, R, W, max_rate=0)


def test_general_redundancy_with_warm_start_and_reference_per_sample(rng):
    while True:  # r = 4: the general QP, warm-started from sample to sample
        p = P.any_redundancy_problem(rng, 3, 7)
        if p.expect == "feasible":
            break
    k = 40
    t = np.linspace(0, 1, k)[:, None, None]
    A = p.A + 0.05 * np.sin(3 * t) * rng.normal(size=p.A.shape)
    w = np.tile(p.w, (k, 1)) * (1 + 0.2 * t[:, :, 0])
    t_ref = np.tile(p.t_min + 0.3 * (p.t_max - p.t_min), (k, 1)) + t[:, :, 0]
    res = taut.solve_sequence(A, w, p.t_min, p.t_max, method="min-norm", t_ref=t_ref)
    scale = 1 + np.max(np.abs(p.t_max))
    for s in range(k):
        single = taut.solve(A[s], w[s], p.t_min, p.t_max, method="min-norm", t_ref=t_ref[s])
        assert res.status[s] == int(single.status)
        if res.ok[s]:  # the warm start changes nothing in the answer
            np.testing.assert_allclose(res.tensions[s], single.tensions, atol=1e-9 * scale)
            ref = P.min_norm_reference(A[s], w[s], p.t_min, p.t_max, None, t_ref[s])
            if ref is not None:
                np.testing.assert_allclose(res.tensions[s], ref, atol=1e-6 * scale)
    assert res.ok.any()
    assert (res.free_cables == -1).all()


def test_input_checks():
    P, R, W = paper("line")
    with pytest.raises(ValueError, match="min-norm"):
        taut.solve_trajectory(PAPER, P, R, W, method="centroid", t_ref=np.ones(8))
    with pytest.raises(ValueError, match="t_ref"):
        taut.solve_trajectory(PAPER, P, R, W, method="min-norm", t_ref=np.ones((3, 8)))
    with pytest.raises(ValueError, match="w must have shape"):
        taut.solve_sequence(PAPER.structure_matrices(P, R), np.ones((5, 6)), 1, 540)
    with pytest.raises(ValueError, match="jump_factor"):
        taut.solve_trajectory(PAPER, P, R, W, jump_factor=0.5)
    empty = taut.solve_sequence(np.empty((0, 6, 8)), np.empty((0, 6)), 1, 540)
    assert len(empty) == 0 and empty.continuous
    assert Status.OPTIMAL == taut.solve_trajectory(PAPER, P[:1], R, W[:1]).status[0]
