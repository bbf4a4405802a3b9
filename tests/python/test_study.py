"""Design studies (taut.family, taut.study, `taut study`): the metrics against independent
computations, the Dask engine against the serial run (with a worker killed mid-study), Parquet
results and resume, and every bad input refused before any work."""

from __future__ import annotations

import json
import os
import re
import signal
import subprocess
import sys
import time

import numpy as np
import pytest

pd = pytest.importorskip("pandas")
pytest.importorskip("pyarrow")
distributed = pytest.importorskip("distributed")

import taut  # noqa: E402
from taut.family import Family, FamilyError  # noqa: E402
from taut.study import METRICS, RUN_COLUMNS, Evaluation, StudyError, designs_of, pareto_front, read_metadata, study  # noqa: E402

from scipy.optimize import linprog  # noqa: E402

W = [5.0, 5.5, 5.0, 0.5, 0.4, 0.5]
PAPER_FAMILY = {
    "base": "ouyang-shang-2016",
    "parameters": {"frame_scale": {"range": [0.7, 1.3], "count": 3}, "platform_scale": {"range": [0.5, 2.5], "count": 4}},
    "transforms": [{"scale_frame": "frame_scale"}, {"scale_platform": "platform_scale"}],
}
EVALUATION = {
    "grid": {"lower": [0.3, 0.3, 0.3], "upper": [0.7, 0.7, 0.7], "count": 7},
    "orientations": [[2, 3, 1]], "degrees": True, "wrenches": [W], "closure": True,
    "reference": {"position": [0.5, 0.5, 0.5], "orientation": [2, 3, 1], "box": [1, 1, 1, 0.1, 0.1, 0.1]},
    "trajectory": {"from": [0.4, 0.4, 0.4], "to": [0.6, 0.6, 0.6], "samples": 11, "orientation": [2, 3, 1], "wrench": W},
}


def same_rows(a, b):
    """Every column but the run's own (time, worker) equal, row for row."""
    columns = [c for c in a.columns if c not in RUN_COLUMNS]
    pd.testing.assert_frame_equal(a[columns].reset_index(drop=True), b[columns].reset_index(drop=True),
                                  check_exact=True)


@pytest.fixture(scope="module")
def serial_table():
    return study(PAPER_FAMILY, "grid", EVALUATION, client=False)


# --- the family and the metrics ---------------------------------------------------------------------

def test_family_builds_the_transformed_robot():
    family = Family.from_dict(PAPER_FAMILY)
    base = taut.Robot.load(taut.model_path("ouyang-shang-2016"))
    robot = family.robot({"frame_scale": 1.2, "platform_scale": 0.5})
    np.testing.assert_allclose(robot.anchors, 0.5 + 1.2 * (base.anchors - 0.5))
    np.testing.assert_allclose(robot.attachments, 0.5 * base.attachments)
    moved = Family.from_dict({
        "base": "ipanema-1", "parameters": {"dx": {"range": [0, 1]}, "t": {"values": [500, 900]}},
        "transforms": [{"move_anchors": {"cables": [0, 3], "by": ["dx", 0, "dx / 2"]}},
                       {"tension_limits": {"min": 1, "max": "t"}}, {"mass": "20 + 10 * dx"}]})
    robot = moved.robot({"dx": 0.4, "t": 900})
    ipanema = taut.Robot.load(taut.model_path("ipanema-1"))
    expected = ipanema.anchors.copy()
    expected[[0, 3]] += [0.4, 0, 0.2]
    np.testing.assert_allclose(robot.anchors, expected)
    assert robot.t_max.tolist() == [900.0] * 8 and robot.t_min.tolist() == [1.0] * 8 and robot.mass == 24.0


def test_metrics_agree_with_the_sweep_built_by_hand(serial_table):
    # a design of the grid that is neither all feasible nor nothing, with its trajectory solved
    partial = serial_table[(serial_table.feasible_fraction < 1) & (serial_table.feasible_fraction > 0)
                           & serial_table.tension_sum_mean.notna()]
    assert len(partial)
    row = partial.iloc[0]
    base = taut.Robot.load(taut.model_path("ouyang-shang-2016")).to_dict()
    base["frame_anchors"] = (0.5 + row.frame_scale * (np.array(base["frame_anchors"]) - 0.5)).tolist()
    base["platform_attachments"] = (row.platform_scale * np.array(base["platform_attachments"])).tolist()
    robot = taut.Robot.from_dict(base)
    R = taut.rotation_zyx(*np.radians([2, 3, 1]))
    result = taut.workspace(robot, taut.Grid.from_count([0.3] * 3, [0.7] * 3, 7), R, W, closure=True)
    assert row.feasible_fraction == result.fraction and row.feasible_volume == result.volume
    assert row.margin_min == result.margin[result.feasible].min()
    assert row.closure_fraction == result.closure_fraction
    positions = np.linspace([0.4] * 3, [0.6] * 3, 11)
    sums = [taut.solve(robot.structure_matrix(p, R), W, robot.t_min, robot.t_max).tensions.sum() for p in positions]
    assert row.tension_sum_mean == pytest.approx(np.mean(sums), rel=1e-9)


@pytest.mark.parametrize("scale", [0.7, 1.3])
def test_wrench_box_is_the_largest_box_held(scale):
    """s* against scipy's HiGHS on the same LPs, and against the workspace's verdict on the box's
    vertices just inside and just outside s*."""
    family = Family.from_dict(PAPER_FAMILY)
    evaluation = Evaluation.from_dict(EVALUATION)
    robot = family.robot({"frame_scale": scale, "platform_scale": 1.0})
    s = evaluation.wrench_box(robot)
    R = taut.rotation_zyx(*np.radians([2, 3, 1]))
    A = robot.structure_matrix([0.5, 0.5, 0.5], R)
    h = np.array([1, 1, 1, 0.1, 0.1, 0.1])
    best = np.inf
    for d in taut.wrench_box(-h, h):  # max s: A·T − s·d = 0 (no mass: w0 = 0)
        lp = linprog(np.r_[np.zeros(8), -1.0], A_eq=np.c_[A, -d], b_eq=np.zeros(6),
                     bounds=[(1, 540)] * 8 + [(0, None)], method="highs")
        assert lp.status == 0
        best = min(best, lp.x[-1])
    assert s == pytest.approx(best, rel=1e-7)
    inside = taut.workspace(robot, [[0.5, 0.5, 0.5]], R, taut.wrench_box(-(1 - 1e-6) * s * h, (1 - 1e-6) * s * h),
                            margin=False)
    outside = taut.workspace(robot, [[0.5, 0.5, 0.5]], R, taut.wrench_box(-(1 + 1e-4) * s * h, (1 + 1e-4) * s * h),
                             margin=False)
    assert inside.feasible[0] and not outside.feasible[0]


def test_samples_and_grid():
    family = Family.from_dict(PAPER_FAMILY)
    assert len(designs_of(family, "grid")) == 12
    lhs = designs_of(family, {"sample": "lhs", "count": 10, "seed": 4})
    assert lhs == designs_of(family, {"sample": "lhs", "count": 10, "seed": 4})
    scales = np.array([d["frame_scale"] for d in lhs])
    assert np.all((scales >= 0.7) & (scales <= 1.3))
    # Latin hypercube: one sample in each tenth of every range
    assert sorted(np.floor((scales - 0.7) / 0.06 + 1e-12).astype(int).tolist()) == list(range(10))
    discrete = Family.from_dict({**PAPER_FAMILY, "parameters": {"frame_scale": {"values": [0.8, 1.2]},
                                                                "platform_scale": {"range": [0.5, 1]}}})
    drawn = designs_of(discrete, {"sample": "random", "count": 20, "seed": 0})
    assert {d["frame_scale"] for d in drawn} == {0.8, 1.2}


def test_pareto_front():
    table = pd.DataFrame({"valid": [True] * 4 + [False], "wrench_box": [1.0, 2.0, 3.0, 2.0, 9.0],
                          "tension_sum_mean": [10.0, 30.0, 50.0, 40.0, 1.0]})
    front = pareto_front(table, "wrench_box", "-tension_sum_mean")
    assert front["wrench_box"].tolist() == [1.0, 2.0, 3.0]  # (2, 40) is beaten by (2, 30); the invalid row is out


# --- the engine ---------------------------------------------------------------------------------------

@pytest.fixture(scope="module")
def cluster():
    from distributed import Client, LocalCluster

    with LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=":0") as c, Client(c) as client:
        yield client


def test_two_worker_processes_give_the_serial_table(cluster, serial_table):
    streamed = []
    table = study(PAPER_FAMILY, "grid", EVALUATION, client=cluster, batch_size=2, on_batch=streamed.append)
    same_rows(table, serial_table)
    assert len(streamed) == 6 and set(table["worker"]) != {"local"}
    assert table["valid"].all() and table["poses"].eq(7 ** 3).all()
    by_address = study(PAPER_FAMILY, "grid", EVALUATION, client=cluster.scheduler.address, batch_size=5)  # --scheduler
    same_rows(by_address, serial_table)


def test_a_worker_killed_mid_study_loses_no_design(cluster, serial_table):
    pids = cluster.run(os.getpid)
    killed = []

    def kill_a_busy_worker(rows):
        if killed:
            return
        busy = [address for address, keys in cluster.processing().items() if keys]
        if busy:
            os.kill(pids[busy[0]], signal.SIGKILL)
            killed.append(busy[0])

    table = study(PAPER_FAMILY, "grid", EVALUATION, client=cluster, batch_size=1, on_batch=kill_a_busy_worker)
    assert killed, "no worker was busy when the first batch came back"
    same_rows(table, serial_table)
    cluster.wait_for_workers(2, timeout=60)  # the nanny brings it back
    assert killed[0] not in cluster.scheduler_info()["workers"]


def test_in_process_default_and_invalid_rows(tmp_path):
    """A winch moved through another one halfway along its range: that design is a row marked
    invalid with its reason, the rest runs."""
    family = {"base": "ouyang-shang-2016", "parameters": {"dz": {"range": [0, 2], "count": 3, "nominal": 0}},
              "transforms": [{"move_anchors": {"cables": [0], "by": [0, 0, "dz"]}}]}
    evaluation = {"grid": {"lower": [0.4] * 3, "upper": [0.6] * 3, "count": 3}, "wrenches": [W]}
    table = study(family, "grid", evaluation, out=tmp_path / "run")  # in-process Dask
    assert table["valid"].tolist() == [True, False, True]
    assert "frame anchors 0 and 1 coincide at (0, 0, 1)" in table["reason"][1]
    assert np.isnan(table.loc[1, list(METRICS)].astype(float)).all() and table.loc[0, "feasible_fraction"] > 0


# --- results that last -----------------------------------------------------------------------------

def test_parquet_metadata_and_resume(tmp_path, serial_table):
    out = tmp_path / "study"

    class Stop(Exception):
        pass

    def stop_after_two(rows, seen=[]):
        seen.append(rows)
        if len(seen) == 2:
            raise Stop

    with pytest.raises(Stop):
        study(PAPER_FAMILY, "grid", EVALUATION, client=False, out=out, batch_size=3, on_batch=stop_after_two)
    assert len(list((out / "parts").glob("*.parquet"))) == 2 and not (out / "results.parquet").exists()
    with pytest.raises(StudyError, match="already holds a study"):
        study(PAPER_FAMILY, "grid", EVALUATION, client=False, out=out)
    with pytest.raises(StudyError, match="holds another study"):
        study(PAPER_FAMILY, "grid", {**EVALUATION, "closure": False}, client=False, out=out, resume=True)
    again = []
    table = study(PAPER_FAMILY, "grid", EVALUATION, client=False, out=out, batch_size=3, resume=True,
                  on_batch=again.append)
    assert sum(len(rows) for rows in again) == 12 - 6
    same_rows(table, serial_table)
    same_rows(pd.read_parquet(out / "results.parquet"), serial_table)
    meta = read_metadata(out / "results.parquet")
    assert meta["taut"] == taut.__version__ and meta["machine"]["cores"] == os.cpu_count()
    assert meta["study"]["family"]["base"] == "ouyang-shang-2016" and meta["study"]["evaluation"]["grid"]["count"] == 7


def test_repeated_designs_keep_their_rows_and_ids(tmp_path):
    """Two designs with the same values are two rows with their own ids, in the parts and the table
    (rows keyed by values overwrote each other: a sample of 5 came back as designs 3, 3, 3, 4, 4)."""
    family = {"base": "ouyang-shang-2016", "parameters": {"frame_scale": {"values": [0.9, 1.1]}},
              "transforms": [{"scale_frame": "frame_scale"}]}
    evaluation = {"grid": {"lower": [0.3] * 3, "upper": [0.7] * 3, "count": 3}, "wrenches": [W]}
    sample = study(family, {"sample": "random", "count": 5, "seed": 0}, evaluation, client=False)
    assert sample["design"].tolist() == [0, 1, 2, 3, 4] and sample["frame_scale"].nunique() == 2
    listed = [{"frame_scale": 0.9}, {"frame_scale": 1.1}, {"frame_scale": 0.9}]
    out = tmp_path / "listed"

    def stop_after(design):
        def on_batch(rows):
            if rows[-1]["design"] == design:
                raise KeyboardInterrupt
        return on_batch

    with pytest.raises(KeyboardInterrupt):  # designs 0 and 1 done, then resumed
        study(family, listed, evaluation, client=False, out=out, batch_size=1, on_batch=stop_after(1))
    table = study(family, listed, evaluation, client=False, out=out, batch_size=1, resume=True)
    assert table["design"].tolist() == [0, 1, 2] and table["frame_scale"].tolist() == [0.9, 1.1, 0.9]
    metrics = list(METRICS)
    pd.testing.assert_frame_equal(table.loc[[0], metrics].reset_index(drop=True), table.loc[[2], metrics].reset_index(drop=True))
    parts = pd.concat([pd.read_parquet(p) for p in sorted((out / "parts").glob("*.parquet"))])
    same_rows(parts.sort_values("design"), table)
    same_rows(pd.read_parquet(out / "results.parquet"), table)
    ranged = {**family, "parameters": {"frame_scale": {"range": [0.9, 1.1]}}}
    unseeded = {"sample": "random", "count": 2}
    with pytest.raises(KeyboardInterrupt):
        study(ranged, unseeded, evaluation, client=False, out=tmp_path / "unseeded", batch_size=1,
              on_batch=stop_after(0))
    with pytest.raises(StudyError, match="--resume: design 0 in the folder's parts .* needs a seed"):
        study(ranged, unseeded, evaluation, client=False, out=tmp_path / "unseeded", resume=True)


def test_optimiser_keeps_the_constraint():
    family = {**PAPER_FAMILY, "parameters": {"frame_scale": {"range": [0.7, 1.3]},
                                             "platform_scale": {"range": [0.5, 2.5]}}}
    evaluation = {k: EVALUATION[k] for k in ("grid", "orientations", "degrees", "wrenches", "reference")}
    designs = {"optimise": {"maximise": "wrench_box", "subject_to": {"margin_min": {"min": 40}},
                            "population": 4, "generations": 3, "seed": 2}}
    table = study(family, designs, evaluation, client=False)
    assert len(table) <= 8 * 4 and table["generation"].max() == 3
    optimum = table.attrs["taut.study"]["optimum"]
    kept = table[table["margin_min"] >= 40]
    assert optimum["feasible"] and len(kept) < len(table)  # the constraint binds
    assert optimum["wrench_box"] == kept["wrench_box"].max()


SMALL_EVALUATION = {"grid": {"lower": [0.4] * 3, "upper": [0.6] * 3, "count": 2}, "wrenches": [W], "gravity": False}
TWO_RANGES = {**PAPER_FAMILY, "parameters": {"frame_scale": {"range": [0.8, 1.2]}, "platform_scale": {"range": [0.5, 1.5]}}}
SMALL_OPTIMISE = {"optimise": {"maximise": "margin_min", "population": 2, "generations": 2, "seed": 1}}


def test_optimiser_proposals_per_generation_are_scipys_and_the_budget_counts_them(capsys):
    """Population 2 × 2 parameters: scipy proposes 5 a generation (its smallest population), not 4;
    the progress line's total was 12 for the 15 designs."""
    table = study(TWO_RANGES, SMALL_OPTIMISE, SMALL_EVALUATION, client=False, progress=True)
    assert len(table) == 15 and table["generation"].value_counts().to_dict() == {0: 5, 1: 5, 2: 5}
    assert "15/15 designs" in capsys.readouterr().err


def test_a_resumed_optimisation_is_the_uninterrupted_one(tmp_path):
    """Rows were stored before their generation was set: resumed, every reloaded row was generation 0."""
    full = study(TWO_RANGES, SMALL_OPTIMISE, SMALL_EVALUATION, client=False)
    out = tmp_path / "run"

    def stop_after_four(rows, seen=[]):
        seen.append(rows)
        if len(seen) == 4:  # generation 0 (2 + 2 + 1 designs) and part of generation 1
            raise KeyboardInterrupt

    with pytest.raises(KeyboardInterrupt):
        study(TWO_RANGES, SMALL_OPTIMISE, SMALL_EVALUATION, client=False, out=out, batch_size=2,
              on_batch=stop_after_four)
    again = []
    resumed = study(TWO_RANGES, SMALL_OPTIMISE, SMALL_EVALUATION, client=False, out=out, batch_size=2, resume=True,
                    on_batch=again.append)
    assert sum(map(len, again)) == 15 - 7
    same_rows(resumed, full)
    same_rows(pd.read_parquet(out / "results.parquet"), full)
    assert resumed.attrs["taut.study"]["optimum"] == full.attrs["taut.study"]["optimum"]
    unseeded = {"optimise": {**SMALL_OPTIMISE["optimise"], "seed": None}}
    with pytest.raises(KeyboardInterrupt):
        study(TWO_RANGES, unseeded, SMALL_EVALUATION, client=False, out=tmp_path / "unseeded", batch_size=2,
              on_batch=lambda rows: (_ for _ in ()).throw(KeyboardInterrupt))
    with pytest.raises(StudyError, match="--resume: an optimisation without a seed .*give designs.optimise.seed"):
        study(TWO_RANGES, unseeded, SMALL_EVALUATION, client=False, out=tmp_path / "unseeded", resume=True,
              on_batch=lambda rows: pytest.fail("work started"))


# --- bad input, before any work ----------------------------------------------------------------------

def no_work(tmp_path):
    return {"out": tmp_path / "never", "on_batch": lambda rows: pytest.fail("work started")}


@pytest.mark.parametrize("family, message", [
    ({**PAPER_FAMILY, "transforms": [{"scale_frame": "frame_scal"}, {"scale_platform": "platform_scale"}]},
     "unknown parameter 'frame_scal'.*did you mean 'frame_scale'"),
    ({**PAPER_FAMILY, "transforms": [{"scale_frame": "sqr(frame_scale)"}]}, r"sqr\(\) is not a function"),
    ({**PAPER_FAMILY, "transforms": [{"scale_frame": "frame_scale"}, {"shift_frame": 1}]}, "unknown transform 'shift_frame'"),
    ({**PAPER_FAMILY, "parameters": {"frame_scale": {"range": [0.0, 1.3], "count": 3},
                                     "platform_scale": {"range": [0.5, 2.5], "count": 4}}},
     r"frame_scale: the range 0 … 1.3 makes an invalid robot at frame_scale = 0 .*frame anchors 0 and 1 coincide"),
    ({**PAPER_FAMILY, "base": {"name": "five", "kind": "spatial", "frame_anchors": [[0, 0, 0], [1, 0, 0], [0, 1, 0],
                                                                                    [1, 1, 0], [0, 0, 1]],
                               "platform_attachments": [[0, 0, 0], [0.1, 0, 0], [0, 0.1, 0], [0.1, 0.1, 0], [0, 0, 0.1]],
                               "tension_limits": {"min": 1, "max": 100}}},
     "5 cables: a 'spatial' robot has 6 DOF and needs at least 6 cables"),
])
def test_bad_family_fails_before_any_work(tmp_path, family, message):
    with pytest.raises(FamilyError, match=message):
        study(family, "grid", EVALUATION, client=False, **no_work(tmp_path))
    assert not (tmp_path / "never").exists()


def fewer_cables(cables):
    robot = taut.Robot.load(taut.model_path("ouyang-shang-2016")).to_dict()
    robot["frame_anchors"] = robot["frame_anchors"][:int(cables)]
    robot["platform_attachments"] = robot["platform_attachments"][:int(cables)]
    return robot


def test_callable_family_with_too_few_cables(tmp_path):
    family = Family.from_callable(fewer_cables, {"cables": {"values": [8, 7, 5]}})
    evaluation = {"grid": {"lower": [0.4] * 3, "upper": [0.6] * 3, "count": 2}, "wrenches": [W]}
    with pytest.raises(FamilyError, match="cables = 5 .*needs at least 6 cables"):
        study(family, "grid", evaluation, client=False, **no_work(tmp_path))
    enough = Family.from_callable(fewer_cables, {"cables": {"values": [8, 7]}})
    assert study(enough, "grid", evaluation, client=False)["valid"].all()


@pytest.mark.parametrize("designs, message", [
    ([{"frame_scale": 1.0, "platform_size": 1.0}], "designs\\[0\\]: unknown parameter 'platform_size'"),
    ([{"frame_scale": 2.0, "platform_scale": 1.0}], "frame_scale = 2: outside its range 0.7 … 1.3"),
    ({"sample": "sobol", "count": 4}, "random or lhs"),
    ({"optimise": {"maximise": "volume"}}, "maximise = 'volume': not a metric"),
    ({"sample": "lhs", "count": 3, "seed": "x"}, "designs.seed = 'x': a whole number ≥ 0"),
    ({"sample": "random", "count": 3, "seed": -1}, "designs.seed = -1: a whole number ≥ 0"),
    *(({"optimise": {"maximise": "margin_min", "seed": seed}}, f"designs.optimise.seed = {seed!r}: a whole number")
      for seed in ("x", 1.5, -1, True, 2**32)),
    *(({"optimise": {"maximise": "margin_min", "tol": tol}}, f"designs.optimise.tol = {tol!r}: a finite number ≥ 0")
      for tol in ("abc", -1, float("inf"))),
    ({"optimise": {"maximise": "margin_min", "subject_to": ["margin_min"]}},
     r"designs.optimise.subject_to = \['margin_min'\]: must be a mapping"),
    ({"optimise": {"maximise": "margin_min", "subject_to": {"margin_minn": {"min": 1}}}},
     "unknown key 'designs.optimise.subject_to.margin_minn'.*did you mean 'margin_min'"),
    ({"optimise": {"maximise": "margin_min"}, "count": 3}, "unknown key 'designs.count'; designs has optimise"),
])
def test_bad_designs_fail_before_any_work(tmp_path, designs, message):
    with pytest.raises((FamilyError, StudyError), match=message):
        study(PAPER_FAMILY, designs, EVALUATION, client=False, **no_work(tmp_path))
    assert not (tmp_path / "never").exists()  # study.json neither


@pytest.mark.parametrize("optimise, evaluation, message", [
    ({"maximise": "wrench_box"}, {}, r"designs.optimise.maximise: this evaluation does not compute wrench_box .*"
                                     r"give evaluation.reference"),
    ({"maximise": "margin_min", "subject_to": {"closure_fraction": {"min": 0.5}}}, {},
     "designs.optimise.subject_to.closure_fraction: this evaluation does not compute closure_fraction .*closure: true"),
    ({"minimise": "tension_sum_mean"}, {}, "does not compute tension_sum_mean .*give evaluation.trajectory"),
    ({"maximise": "margin_mean"}, {"margin": False}, "does not compute margin_mean .*give evaluation.margin: true"),
])
def test_an_optimised_metric_the_evaluation_does_not_compute_fails_before_any_work(tmp_path, optimise, evaluation,
                                                                                    message):
    """Every design scored the same penalty, and scipy stopped after one generation."""
    with pytest.raises(StudyError, match=message):
        study(TWO_RANGES, {"optimise": optimise}, {**SMALL_EVALUATION, **evaluation}, client=False, **no_work(tmp_path))
    assert not (tmp_path / "never").exists()


def test_bad_evaluation_fails_before_any_work(tmp_path):
    with pytest.raises(StudyError, match=r"evaluation.wrenches\[0\]"):
        study(PAPER_FAMILY, "grid", {**EVALUATION, "wrenches": [[1, 2, 3]]}, client=False, **no_work(tmp_path))
    with pytest.raises(StudyError, match="unknown key 'evaluation.orientation'"):
        study(PAPER_FAMILY, "grid", {**EVALUATION, "orientation": [0, 0, 0]}, client=False, **no_work(tmp_path))


def test_a_method_or_thread_count_that_fits_no_design_fails_before_any_work(tmp_path):
    """They made every design an "invalid" row (method interval on the r = 2 robot, threads -2)."""
    with pytest.raises(StudyError, match="evaluation.method = 'interval' cannot solve ouyang-shang-2016 .*: method "
                                         "'interval' needs m = n [+] 1 cables"):
        study(PAPER_FAMILY, "grid", {**EVALUATION, "method": "interval"}, client=False, **no_work(tmp_path))
    for threads in (-2, 0, 1.5, True):
        with pytest.raises(StudyError, match=f"threads = {threads!r}: a positive integer"):
            study(PAPER_FAMILY, "grid", EVALUATION, client=False, threads=threads, **no_work(tmp_path))
    assert not (tmp_path / "never").exists()


def test_within_frame_is_taut_workspaces_default_box_and_inset_is_checked(capsys):
    """CAROCA's anchors are all at z = 3.221 m: their box alone made a flat grid at the ceiling."""
    from taut.cli import main

    caroca = taut.Robot.load(taut.model_path("caroca"))
    grid = Evaluation.from_dict({"grid": {"within": "frame", "count": 3}}).grid(caroca)
    assert grid.dimension == 3 and grid.lower == (-1.659, -3.159, 1.0) and grid.upper == (1.659, 3.159, 3.221)
    assert main(["workspace", "--robot", "caroca", "--count", "3", "--no-margin", "--json"]) == 0
    shown = json.loads(capsys.readouterr().out)["grid"]
    assert (tuple(shown["lower"]), tuple(shown["upper"])) == (grid.lower, grid.upper)
    inset = Evaluation.from_dict({"grid": {"within": "frame", "count": 3, "inset": 0.25}}).grid(caroca)
    np.testing.assert_allclose(inset.lower, [-1.659 / 2, -3.159 / 2, 1.0 + 2.221 / 4], rtol=1e-12)
    for bad in ("abc", [0.1], True, 0.5, -0.1, float("nan")):
        with pytest.raises(StudyError, match=re.escape(f"evaluation.grid.inset = {bad!r}: a share of each side")):
            Evaluation.from_dict({"grid": {"within": "frame", "count": 3, "inset": bad}})


def test_unreachable_scheduler_fails_before_any_work(tmp_path):
    with pytest.raises(StudyError, match="'tcp://127.0.0.1:9': no Dask scheduler answers there"):
        study(PAPER_FAMILY, "grid", EVALUATION, client="tcp://127.0.0.1:9", **no_work(tmp_path))
    assert not (tmp_path / "never").exists()


# --- the command ------------------------------------------------------------------------------------

def test_cli_study_resume_and_errors(tmp_path, capsys):
    import yaml

    from taut.cli import main

    spec = {"family": PAPER_FAMILY, "designs": "grid", "evaluation": EVALUATION,
            "summary": {"metric": "margin_min", "pareto": ["wrench_box", "-tension_sum_mean"]}}
    path = tmp_path / "paper.yaml"
    path.write_text(yaml.safe_dump(spec))
    out = tmp_path / "out"

    def taut_study(*args):
        code = main(["study", str(path), *args])
        out, err = capsys.readouterr()
        return subprocess.CompletedProcess(args, code, out, err)

    run = taut_study("--out", str(out), "--progress")
    assert run.returncode == 0, run.stderr
    assert "12 designs" in run.stdout and "best by margin_min" in run.stdout
    assert "designs, " in run.stderr and "left" in run.stderr  # the progress line: done, rate, time left
    for name in ("results.parquet", "study.json", "study-parameters.png", "study-pareto.png"):
        assert (out / name).exists(), name
    best = pd.read_parquet(out / "results.parquet").sort_values("margin_min").iloc[-1]
    assert f"{int(best.design)}  " in run.stdout.split("best by margin_min")[1].splitlines()[2]
    again = taut_study("--out", str(out))
    assert again.returncode == 2 and "--resume" in again.stderr
    resumed = taut_study("--out", str(out), "--resume", "--json")
    assert resumed.returncode == 0 and json.loads(resumed.stdout)["designs"] == 12
    sample = taut_study("--out", str(tmp_path / "sample"), "--designs", "lhs", "--count", "4", "--seed", "1",
                        "--no-plot", "--json")
    assert sample.returncode == 0 and json.loads(sample.stdout)["designs"] == 4
    bad = taut_study("--out", str(tmp_path / "other"), "--scheduler", "tcp://127.0.0.1:9")
    assert bad.returncode == 2 and "tcp://127.0.0.1:9" in bad.stderr and "Traceback" not in bad.stderr


def test_cli_study_options_are_checked_before_any_work(tmp_path, capsys):
    """0 and negative counts were taken as "the default" (`or`) or made every design invalid."""
    import yaml

    from taut.cli import main

    path, out = tmp_path / "paper.yaml", tmp_path / "never"
    path.write_text(yaml.safe_dump({"family": PAPER_FAMILY, "designs": "grid", "evaluation": EVALUATION}))
    for args, message in ((["--designs", "random", "--count", "0"], "--count 0: give at least 1"),
                          (["--batch-size", "0"], "--batch-size 0: give at least 1"),
                          (["--threads", "0"], "--threads 0: give at least 1"),
                          (["--threads", "-2"], "--threads -2: give at least 1"),
                          (["--top", "-1"], "--top -1: give at least 0")):
        assert main(["study", str(path), "--out", str(out), *args]) == 2
        err = capsys.readouterr().err
        assert message in err and err.count("\n") == 1, err
    path.write_text(yaml.safe_dump({"family": PAPER_FAMILY, "designs": "grid",
                                    "evaluation": {**EVALUATION, "method": "interval"}}))
    assert main(["study", str(path), "--out", str(out)]) == 2
    assert "error: evaluation.method = 'interval' cannot solve" in capsys.readouterr().err
    assert not out.exists()


def test_cli_optimum_line_shows_the_summary_metric_from_its_row(tmp_path, capsys):
    """summary.metric other than the optimised metric: a KeyError traceback after the whole optimisation."""
    import yaml

    from taut.cli import main

    path = tmp_path / "optimise.yaml"
    path.write_text(yaml.safe_dump({"family": TWO_RANGES, "designs": SMALL_OPTIMISE, "evaluation": SMALL_EVALUATION,
                                    "summary": {"metric": "feasible_volume"}}))
    assert main(["study", str(path), "--out", str(tmp_path / "out"), "--no-plot"]) == 0
    line = next(line for line in capsys.readouterr().out.splitlines() if line.startswith("optimum"))
    table = pd.read_parquet(tmp_path / "out" / "results.parquet")
    design = int(re.search(r"design (\d+):", line).group(1))
    assert line.endswith(f"feasible_volume {table.set_index('design').loc[design, 'feasible_volume']:.4g}"), line


@pytest.mark.parametrize("summary, message", [
    ({"pareto": ["feasible_volume", "margin_minn"]}, "summary.pareto[1]: 'margin_minn' is not a metric (did you mean "
                                                    "'margin_min'?)"),
    ({"metric": "feasible_volume", "paretto": ["feasible_volume", "margin_min"]}, "unknown key 'summary.paretto'"),
    ({"pareto": ["feasible_volume"]}, "summary.pareto = ['feasible_volume']: two metrics"),
])
def test_cli_summary_is_checked_before_any_work(tmp_path, capsys, summary, message):
    """A bad pareto metric was reported after the study ran; an unknown key in summary was ignored."""
    import yaml

    from taut.cli import main

    path = tmp_path / "grid.yaml"
    path.write_text(yaml.safe_dump({"family": PAPER_FAMILY, "designs": "grid", "evaluation": SMALL_EVALUATION,
                                    "summary": summary}))
    assert main(["study", str(path), "--out", str(tmp_path / "never")]) == 2
    err = capsys.readouterr().err
    assert message in err and err.count("\n") == 1, err
    assert not (tmp_path / "never").exists()


def test_cli_on_a_scheduler_started_by_hand(tmp_path, capsys):
    """`dask scheduler` and `dask worker` on loopback, as on a real cluster, and `taut study --scheduler`."""
    import socket

    import yaml

    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        port = s.getsockname()[1]
    address = f"tcp://127.0.0.1:{port}"
    dask = [sys.executable, "-m", "distributed.cli.dask_scheduler"]
    scheduler = subprocess.Popen([*dask, "--host", "127.0.0.1", "--port", str(port), "--no-dashboard"],
                                 stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    worker = subprocess.Popen([sys.executable, "-m", "distributed.cli.dask_worker", address, "--nthreads", "1",
                               "--no-dashboard"], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    try:
        path = tmp_path / "paper.yaml"
        path.write_text(yaml.safe_dump({"family": PAPER_FAMILY, "designs": "grid", "evaluation": EVALUATION}))
        from distributed import Client

        deadline = time.monotonic() + 60
        while True:  # the scheduler and its worker are up
            try:
                with Client(address, timeout="2s") as client:
                    client.wait_for_workers(1, timeout=60)
                break
            except OSError:
                if time.monotonic() > deadline:
                    raise
                time.sleep(0.5)
        from taut.cli import main

        assert main(["study", str(path), "--out", str(tmp_path / "out"), "--scheduler", address, "--no-plot",
                     "--json"]) == 0
        assert json.loads(capsys.readouterr().out)["designs"] == 12
        table = pd.read_parquet(tmp_path / "out" / "results.parquet")
        assert "dask 1 worker thread(s)" == read_metadata(tmp_path / "out" / "results.parquet")["engine"]
        assert (table["worker"] != "local").all()
    finally:
        worker.terminate()
        scheduler.terminate()
        worker.wait(timeout=30)
        scheduler.wait(timeout=30)


def test_pulley_radius_and_expression_checks():
    family = Family.from_dict({"base": "caroca-pulleys", "parameters": {"r": {"range": [0.02, 0.1], "count": 3}},
                               "transforms": [{"pulley_radius": "r"}]})
    small, large = family.robot({"r": 0.02}), family.robot({"r": 0.1})
    assert {p["radius"] for p in small.to_dict()["pulleys"]} == {0.02}
    home = small.home_position
    assert not np.allclose(small.cable_lengths(home, np.eye(3)), large.cable_lengths(home, np.eye(3)))
    with pytest.raises(FamilyError, match="has no pulleys to resize"):
        Family.from_dict({"base": "ipanema-1", "parameters": {"r": {"range": [0.02, 0.1]}},
                          "transforms": [{"pulley_radius": "r"}]})
    for bad, message in (("frame_scale.real", "Attribute is not allowed"), ("__import__('os')", r"__import__\(\) is not"),
                         ("frame_scale +", "not an expression"), ("'a'", "'a' is not a number")):
        with pytest.raises(FamilyError, match=message):
            Family.from_dict({**PAPER_FAMILY, "transforms": [{"scale_frame": bad}, {"scale_platform": "platform_scale"}]})
    with pytest.raises(FamilyError, match="no transform uses it"):
        Family.from_dict({**PAPER_FAMILY, "transforms": [{"scale_frame": "frame_scale"}]})


def test_a_design_whose_evaluation_fails_is_a_row_with_the_reason():
    """A winch moved onto the platform's attachment at the reference pose: that design's row says so."""
    family = {"base": "ouyang-shang-2016", "parameters": {"dx": {"values": [-0.1, 0.0, 0.1], "nominal": 0.1}},
              "transforms": [{"move_anchors": {"cables": [0], "by": ["dx", 0, 0]}}]}
    evaluation = {"grid": {"lower": [0.4] * 3, "upper": [0.6] * 3, "count": 2}, "wrenches": [W],
                  "reference": {"position": [0.15, 0.10, 0.05], "box": [1, 1, 1, 0.1, 0.1, 0.1]}}
    table = study(family, "grid", evaluation, client=False)
    assert table["valid"].tolist() == [True, False, True]
    assert table["reason"][1].startswith("evaluation: cable 1 (index 0) has zero length at position [0.15, 0.1, 0.05]")
    with pytest.raises(StudyError, match="evaluation.method = 'simplx': not a method .*did you mean 'simplex'"):
        study(family, "grid", {**evaluation, "method": "simplx"}, client=False)
