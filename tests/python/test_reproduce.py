"""Smoke tests of `taut reproduce --quick`: the files it writes and the agreement of every method.

No timing is asserted here (the machines are shared and noisy): the benchmark's figures are
measured and reported by `taut reproduce` itself.
"""

import csv
import importlib.util
import json
import sys

import numpy as np
import pytest

from taut import cli, reproduce

TOLERANCE = 1e-6  # N, on the sum of tensions (LP) and on the tensions (min-norm)


def _check_answers(results, where):
    """Every method of a taut_bench run: no answer that fails the check, the same verdicts and the
    same optimum as its reference (ouyang-shang for an LP, taut's min-norm for a QP)."""
    for r in results:
        assert r["wrong_answers"] == 0, (where, r["method"])
        assert r["verdict_mismatches"] == 0, (where, r["method"])
        assert r["reference"] in ("ouyang-shang", "min-norm"), (where, r["method"])
        difference = r["max_objective_difference"] if r["objective"] == "lp" else r["max_tension_difference"]
        assert difference is not None and difference <= TOLERANCE, (where, r["method"], difference)


def _check_random_family(bench, problems):
    random = bench["random"]
    assert random["problems"] == problems
    # About half infeasible, so that every solver is timed on both outcomes.
    assert 0.3 * problems <= random["infeasible"] <= 0.7 * problems
    names = {r["method"] for r in random["results"]}
    assert {"ouyang-shang", "min-norm"} <= names
    peers = {p["name"]: p for p in bench["peers"]}
    for name in ("daqp-lp", "daqp-lp-warm", "daqp-qp", "daqp-qp-warm"):  # DAQP is vendored: always built
        assert peers[name]["available"], peers[name]
        assert name in names
    assert peers["daqp-qp"]["objective"] == "min-norm" and peers["daqp-lp"]["objective"] == "lp"
    for r in random["results"]:
        # An infeasible problem is a failure for every solver, never a timed success.
        assert r["failures"] == random["infeasible"], r["method"]
        assert r["samples"] == problems * r["repeat"]
    _check_answers(random["results"], "random family")


def _check_trajectories(trajectories):
    assert "trajectories" in trajectories, trajectories
    labels = [t["label"] for t in trajectories["trajectories"]]
    assert len(labels) == 3 and labels[0].startswith("Figs. 9-10") and labels[1].startswith("Fig. 11")
    for t in trajectories["trajectories"]:
        assert t["infeasible"] == 0  # the paper's paths and the random smooth one stay in the workspace
        expected = {"ouyang-shang", "simplex", "min-norm", "daqp-lp-warm", "daqp-qp-warm"} | {
            p["name"] for p in trajectories["peers"] if p["available"]}
        assert expected <= {r["method"] for r in t["results"]}
        for r in t["results"]:
            assert r["p999_ns"] >= r["p99_ns"] >= r["median_ns"] > 0
        _check_answers(t["results"], t["label"])




def test_quick_run_writes_every_file_and_all_methods_agree(tmp_path, capfd):
    code = cli.main(["reproduce", "--quick", "--out", str(tmp_path), "--no-progress"])
    assert code == 0
    printed = capfd.readouterr().out
    # Both tables, with the paper's MATLAB figures beside ours.
    for figure in ("6.03 s", "35.55 s", "5.88 s", "34.23 s", "4.57 s", "54.63 s", "2.82 s", "50.30 s"):
        assert figure in printed
    assert "Table 1" in printed and "Table 2" in printed
    assert "w of A·T = w" in printed
    assert "lists w = [5.5, 5.0, 5.5, 0.4, 0.5, 0.4] twice" in printed  # Table 1's repeated row, explained
    assert "Copyright" not in printed and "Running HiGHS" not in printed  # highspy's banner stays out
    for line in ("median ≤ 1 µs", "100×", "5×", "1,000,000 solves/s"):
        assert line in printed

    for name in ("summary.md", "results.json", "per_solve.csv", "objectives.csv"):
        assert (tmp_path / name).is_file(), name
    if importlib.util.find_spec("matplotlib"):
        assert (tmp_path / "per_solve_time.png").stat().st_size > 1000

    data = json.loads((tmp_path / "results.json").read_text())
    for key in ("machine", "versions", "date", "robot", "targets", "batch", "agreement", "methods"):
        assert key in data
    assert data["machine"]["cores"] >= 1 and data["versions"]["taut"]
    assert len(data["rows"]) == 6
    assert [r["problems"] for r in data["rows"]] == [9261] * 3 + [15625] * 3
    assert data["agreement"]["failures"] == 0
    assert data["agreement"]["max_objective_difference"] <= TOLERANCE
    for m in data["methods"]:
        assert m["pooled"]["max_diff"] <= TOLERANCE, m["label"]
    assert len(data["targets"]) == 13  # 4 of the first benchmark, 6 of "Speed close to the limit", 3 of "Controller grade"
    for t in data["targets"]:
        assert t["pass"] in (True, False, None)
    for line in ("≤ 250 ns on the paper grid and on the random family", "DAQP's LP (cold) on the random family",
                 "min-norm faster than DAQP's QP", "p99 ≤ 2× the median", "6,000,000 solves/s", "101³ workspace",
                 "warm-started GLPK", "warm-started DAQP LP"):
        assert line in printed, line

    bench = data["cpp_benchmark"]
    if bench is not None:  # the installed package has taut_bench (the default build)
        _check_random_family(bench, reproduce.PLANS["quick"].random)
        _check_trajectories(data["trajectories"])
        assert "skipped" in data["callgrind"]  # --quick does not count instructions

    # The Ouyang–Shang optimum is there for every problem, and every other column agrees with it.
    with open(tmp_path / "objectives.csv") as f:
        reader = csv.DictReader(f)
        rows = list(reader)
    assert len(rows) == 3 * 9261 + 3 * 15625
    ref = np.array([float(r["ouyang-shang"]) for r in rows])
    assert np.isfinite(ref).all()
    for column in reader.fieldnames[12:]:
        values = np.array([float(r[column]) if r[column] else np.nan for r in rows])
        ok = ~np.isnan(values)
        assert ok.any(), column
        assert np.max(np.abs(values[ok] - ref[ok])) <= TOLERANCE, column

    summary = (tmp_path / "summary.md").read_text()
    assert "35.55 s" in summary and "Targets" in summary and "machine:" in summary


def test_the_grids_are_the_papers():
    robot = reproduce.paper_robot()
    rows = reproduce.paper_rows(robot, reproduce.rotation())
    t1 = rows[0]
    assert t1.size == 9261
    assert np.allclose(np.unique(t1.positions[:, 0]), np.round(np.arange(0.40, 0.605, 0.01), 2))
    assert np.allclose(rows[1].wrenches[0], [5.5, 5.0, 5.5, 0.4, 0.5, 0.4])
    assert np.array_equal(rows[1].wrenches, rows[2].wrenches)  # listed twice in the paper
    t2 = rows[3]
    assert t2.size == 15625
    assert np.allclose(np.unique(t2.wrenches[:, 0]), [4.5, 5.0, 5.5, 6.0, 6.5])
    assert np.allclose(np.unique(t2.wrenches[:, 5]), [0.4, 0.5, 0.6, 0.7, 0.8])
    assert np.allclose(rows[4].positions[0], [0.5, 0.55, 0.5])


def test_missing_peers_are_skipped_not_fatal(tmp_path, monkeypatch, capfd):
    monkeypatch.setitem(sys.modules, "highspy", None)  # import fails as if not installed
    monkeypatch.setitem(sys.modules, "scipy", None)
    data = reproduce.run("quick", out_dir=str(tmp_path), bench_path=str(tmp_path / "no-such-taut_bench"),
                         plot=False, progress=False)
    printed = capfd.readouterr().out
    skipped = " ".join(s["what"] + " " + s["reason"] for s in data["skipped"])
    assert "highspy" in skipped and "scipy" in skipped and "C++ benchmark" in skipped
    assert "Skipped:" in printed
    assert data["agreement"]["failures"] == 0
    assert (tmp_path / "summary.md").is_file()


@pytest.mark.skipif(reproduce.find_bench() is None, reason="taut_bench is not in this installation")
def test_instructions_per_solve_under_callgrind(tmp_path):
    import shutil

    plan = reproduce.Plan("test", 1, 1, 1, 1, None, None, 1, 2000, 2000, 300, 0)
    robot_file = tmp_path / "robot.txt"
    reproduce.write_bench_robot(reproduce.paper_robot(), robot_file)
    counts = reproduce._callgrind(reproduce.find_bench(), robot_file, plan, reproduce.Progress(False),
                                  {"ouyang-shang", "daqp-lp"})
    if shutil.which("valgrind") is None:
        assert "valgrind is not installed" in counts["skipped"]
        return
    for family in ("paper", "random"):
        per = counts["families"][family]
        assert set(per) == {"ouyang-shang", "daqp-lp", "empty loop"}
        # A solve is thousands of instructions, the loop around it a few hundred at most.
        assert 1000 < per["ouyang-shang"]["instructions_per_solve"] < 200_000, per
        assert 1000 < per["daqp-lp"]["instructions_per_solve"] < 1_000_000, per
        assert 0 < per["empty loop"]["instructions_per_solve"] < 1000, per


@pytest.mark.skipif(reproduce.find_bench() is None, reason="taut_bench is not in this installation")
def test_random_family_is_the_same_problems_every_run():
    import subprocess

    # The checksum of the optima over the family: the same problems give the same digits.
    cmd = [str(reproduce.find_bench()), "--count-only", "ouyang-shang", "--family", "random", "--random", "500"]
    first, second = (subprocess.run(cmd, check=True, capture_output=True, text=True).stdout for _ in range(2))
    assert "500 solves on the random family" in first and first == second


@pytest.mark.skipif(reproduce.find_bench() is None, reason="taut_bench is not in this installation")
def test_count_only_walks_a_trajectory_through_the_solver():
    import subprocess

    # Figs. 9-10 through a warm Solver: every step feasible (the paper's figures), none needing the
    # simplex to confirm a verdict.
    cmd = [str(reproduce.find_bench()), "--count-only", "ouyang-shang", "--family", "trajectory", "--steps", "400"]
    out = subprocess.run(cmd, check=True, capture_output=True, text=True).stdout
    assert "400 solves on the trajectory family (400 problems)" in out, out
    assert "0 infeasible, 0 checked by the simplex (fallback)" in out, out


@pytest.mark.skipif(reproduce.find_bench() is None, reason="taut_bench is not in this installation")
def test_count_only_sweeps_the_workspace_grid_with_and_without_the_certificate_hint():
    import re
    import subprocess

    # The workspace sweep's grid through a warm Solver: the previous pose's Farkas vector proves
    # many infeasible poses; forgetting it changes no verdict and no optimum (the same checksum).
    cmd = [str(reproduce.find_bench()), "--count-only", "ouyang-shang", "--family", "workspace", "--grid-count", "15"]
    runs = [subprocess.run(cmd + extra, check=True, capture_output=True, text=True).stdout
            for extra in ([], ["--no-certificate-hint"])]
    pattern = r"checksum (\S+)\n\s+(\d+) infeasible, 0 checked by the simplex \(fallback\), \d+ refined by the exactness step; (\d+) proved by the previous pose's certificate"
    found = [re.search(pattern, out) for out in runs]
    assert all(found), runs
    (sum_hint, infeasible_hint, by_hint), (sum_cold, infeasible_cold, by_cold) = (f.groups() for f in found)
    assert "3375 solves on the workspace family (3375 problems)" in runs[0], runs[0]
    assert sum_hint == sum_cold and infeasible_hint == infeasible_cold
    assert int(by_cold) == 0 and int(infeasible_hint) // 3 < int(by_hint) < int(infeasible_hint)


@pytest.mark.skipif(reproduce.find_bench() is None, reason="taut_bench is not in this installation")
def test_verdicts_split_the_random_family_as_the_solver_does():
    import subprocess

    bench = str(reproduce.find_bench())
    out = subprocess.run([bench, "--verdicts", "1", "--random", "400"], check=True, capture_output=True, text=True).stdout
    rows = {tuple(line.split()[:2]): int(line.split()[2]) for line in out.splitlines()[2:]}
    counted = subprocess.run([bench, "--count-only", "ouyang-shang", "--family", "random", "--random", "400"],
                             check=True, capture_output=True, text=True).stdout
    infeasible = int(counted.split("\n")[1].split()[0])
    for method in ("ouyang-shang", "simplex", "min-norm"):
        assert rows[(method, "all")] == 400, out
        assert rows[(method, "infeasible")] == infeasible, (out, counted)
        assert rows[(method, "feasible")] == 400 - infeasible, out


@pytest.mark.skipif(reproduce.find_bench() is None, reason="taut_bench is not in this installation")
def test_count_only_records_every_status_and_tension(tmp_path):
    import re
    import subprocess

    import taut

    # --record: per solve the status and the m tensions, raw; the same bytes from run to run, the
    # sum of the optima the printed checksum (cost all ones), NaN tensions where the status failed.
    bench = str(reproduce.find_bench())
    cmd = [bench, "--count-only", "ouyang-shang", "--family", "random", "--random", "300"]
    outs, records = [], []
    for k in range(2):
        path = tmp_path / f"random{k}.bin"
        outs.append(subprocess.run(cmd + ["--record", str(path)], check=True, capture_output=True, text=True).stdout)
        records.append(path.read_bytes())
    assert records[0] == records[1] and outs[0] == outs[1]
    rows = np.frombuffer(records[0], dtype=np.float64).reshape(300, 9)
    status, tensions = rows[:, 0].astype(int), rows[:, 1:]
    checksum = float(re.search(r"checksum (\S+)", outs[0]).group(1))
    infeasible = int(re.search(r"\n\s+(\d+) infeasible", outs[0]).group(1))
    succeeded = status >= 0
    assert (status == int(taut.Status.INFEASIBLE)).sum() == infeasible
    assert np.isnan(tensions[~succeeded]).all() and np.isfinite(tensions[succeeded]).all()
    assert abs(tensions[succeeded].sum() - checksum) <= 1e-9 * abs(checksum)
    refused = subprocess.run([bench, "--count-only", "empty", "--record", str(tmp_path / "x.bin")],
                             capture_output=True, text=True)
    assert refused.returncode != 0 and "--record needs" in refused.stderr


def test_the_report_says_where_taut_s_times_came_from():
    """Under --no-cpp (or without taut_bench) the totals and ratios are Python's taut.solve, timing the
    solve alone; the report called them the C++ per-pose times all the same."""
    rows = reproduce.paper_rows(reproduce.paper_robot(), reproduce.rotation())

    def method(key, stage):
        stats = {"median_ns": 1000.0, "p99_ns": 2000.0, "worst_ns": 3000.0}
        per_row = {(r.table, r.row): {"stats": stats, "total_s": 1e-6 * r.size, "max_diff": 0.0, "timed": r.size}
                   for r in rows}
        return reproduce.Method(key, key, "C++" if key.startswith("cpp") else "Python", stage, per_row,
                                dict(stats, max_diff=0.0))

    python = [method("python:taut:ouyang-shang", "solve"), method("python:taut:simplex", "solve")]
    cpp = [method("cpp:ouyang-shang:pose", "pose → tensions"), method("cpp:simplex:pose", "pose → tensions"),
           method("cpp:ouyang-shang:solve", "solve")]
    batch = {"problems": 1, "runs": [], "pose_to_tensions": {"threads": 1, "solves_per_s": 1.0}}
    for ms, says, header in ((python, "taut's are Python taut.solve's times (the solve alone", "vs taut.solve (Python)"),
                             (cpp + python, "taut's are the C++ per-pose times", "vs taut C++ solve")):
        txt, md = reproduce._report(rows, ms, batch, [], {"skipped": []})
        for text in ("\n".join(txt), "\n".join(md)):
            assert says in text and header in text
            assert ("C++ per-pose" in text) == (ms is not python)
            assert ("vs taut C++ solve" in text) == (ms is not python)
