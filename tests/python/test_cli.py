"""The `taut` command: output, JSON, exit codes, and one-line errors."""

import json
import subprocess
import sys

import numpy as np
import pytest
from scipy.optimize import linprog

import taut
from taut.cli import main

PAPER_POSE = ["--position", "0.5", "0.5", "0.5", "--orientation", "2", "3", "1", "--degrees"]
PAPER_W = ["--wrench", "5", "5.5", "5", "0.5", "0.4", "0.5"]


def run(capsys, *argv):
    code = main(list(argv))
    out, err = capsys.readouterr()
    return code, out, err


def test_solve_json_matches_an_independent_lp(capsys):
    code, out, err = run(capsys, "solve", *PAPER_POSE, *PAPER_W, "--json")
    assert code == 0 and err == ""
    data = json.loads(out)
    assert data["status"] == "OPTIMAL" and data["ok"]
    robot = taut.Robot.load(taut.model_path("ouyang-shang-2016"))
    A = robot.structure_matrix([0.5, 0.5, 0.5], taut.rotation_zyx(*np.radians([2, 3, 1])))
    ref = linprog(np.ones(8), A_eq=A, b_eq=data["wrench"], bounds=[(1, 540)] * 8, method="highs")
    assert ref.status == 0
    assert data["objective"] == pytest.approx(ref.fun, rel=1e-9)
    assert np.allclose(A @ np.array(data["tensions"]), data["wrench"], atol=1e-9)


def test_solve_table_shows_every_cable_and_the_status(capsys):
    code, out, _ = run(capsys, "solve", *PAPER_POSE, *PAPER_W)
    assert code == 0
    assert "OPTIMAL" in out and "sum of tensions" in out
    rows = [line for line in out.splitlines() if line.strip()[:1].isdigit() and "–" in line]
    assert len(rows) == 8


def test_infeasible_is_exit_code_1_with_the_status(capsys):
    code, out, err = run(capsys, "solve", "--position", "0.5", "0.5", "0.5", "--wrench", "5000", "0", "0", "0", "0", "0")
    assert code == 1 and err == ""
    assert "INFEASIBLE" in out and "tension [N]" not in out
    assert "certificate  y = (" in out and "which T within the limits cannot reach" in out


def test_infeasible_json_carries_a_certificate_that_proves_it(capsys):
    import oracle as O

    code, out, err = run(capsys, "solve", "--position", "0.5", "0.5", "0.5", "--wrench", "5000", "0", "0", "0", "0", "0",
                         "--json")
    data = json.loads(out)
    assert code == 1 and data["status"] == "INFEASIBLE"
    robot = taut.Robot.load(taut.model_path("ouyang-shang-2016"))
    A = robot.structure_matrix([0.5, 0.5, 0.5], robot.home_orientation)  # the command's default orientation
    assert O.farkas_gap(A, np.array([5000.0, 0, 0, 0, 0, 0]), robot.t_min, robot.t_max, data["certificate"]) > 1.0
    code, out, err = run(capsys, "solve", *PAPER_POSE, *PAPER_W, "--json")
    assert json.loads(out)["certificate"] is None


@pytest.mark.parametrize(
    "argv, words",
    [
        (["solve", "--robot", "no-such-robot"], ["--robot", "no-such-robot"]),
        (["solve", "--wrench", "1", "2"], ["--wrench", "6"]),
        (["solve", "--orientation", "1", "2"], ["--orientation", "3"]),
        (["solve", "--position", "0.5", "0.5"], ["position"]),
        (["solve", "--cost", "1", "2"], ["--cost", "8"]),
        (["solve", "--method", "magic"], ["method", "magic"]),
        (["solve", "--robot", "point-mass-4", "--orientation", "1"], ["--orientation", "point"]),
        (["solve", "--wrench", "1", "2", "3", "4", "5", "6", "--force", "1", "2", "3"], ["--wrench", "--force"]),
    ],
)
def test_errors_are_one_line_and_exit_code_2(capsys, argv, words):
    code, out, err = run(capsys, *argv)
    assert code == 2
    assert out == ""
    assert len(err.strip().splitlines()) == 1 and "Traceback" not in err
    for word in words:
        assert word in err


def test_robots_lists_every_shipped_model(capsys):
    code, out, _ = run(capsys, "robots", "--json")
    assert code == 0
    names = [r["name"] for r in json.loads(out)]
    assert names == taut.shipped_models()
    assert all(r["source"] for r in json.loads(out))


def test_version_and_the_installed_command():
    done = subprocess.run(["taut", "--version"], capture_output=True, text=True)
    assert done.returncode == 0 and done.stdout.strip() == f"taut {taut.__version__}"
    done = subprocess.run([sys.executable, "-m", "taut.cli", "solve", "--wrench", "1"], capture_output=True, text=True)
    assert done.returncode == 2 and "Traceback" not in done.stderr
    done = subprocess.run([sys.executable, "-m", "taut", "--version"], capture_output=True, text=True)
    assert done.returncode == 0 and done.stdout.strip() == f"taut {taut.__version__}"
    done = subprocess.run([sys.executable, "-m", "taut", "solve", "--wrench", "1"], capture_output=True, text=True)
    assert done.returncode == 2 and "taut solve: error:" in done.stderr and "Traceback" not in done.stderr


def test_workspace_interference(capsys, tmp_path):
    """--interference: the sweep's verdicts are those of taut.interference pose by pose, and the
    summary counts what the saved file holds (CAROCA: some positions interfere, some are usable)."""
    out_file = tmp_path / "ws.npz"
    argv = ["workspace", "--robot", "caroca", "--count", "6", "--no-margin"]
    code, out, err = run(capsys, *argv, "--interference", "--diameter", "0.05", "--json", "-o", str(out_file))
    assert code == 0, err
    summary = json.loads(out)
    data = np.load(out_file)
    robot = taut.Robot.load(taut.model_path("caroca"))
    positions = np.column_stack([data["x"], data["y"], data["z"]])
    free = np.array([not taut.interference(robot, p, None, diameter=0.05).interferes for p in positions])
    np.testing.assert_array_equal(data["interference_free"], free)
    usable = free & data["feasible"]
    assert 0 < summary["interference_free"] == free.sum() < len(free)
    assert 0 < summary["feasible_and_interference_free"] == usable.sum() < data["feasible"].sum()
    assert summary["cable_diameter"] == 0.05
    code, out, err = run(capsys, *argv, "--interference")
    touching = sum(not taut.interference(robot, p, None).interferes for p in positions)
    assert code == 0 and f"interference     none at {touching:,} positions" in out and "cable diameter 0 mm" in out
    code, out, err = run(capsys, *argv, "--diameter", "0.02")
    assert code == 2 and "--diameter 0.02 is the cables' diameter for --interference" in err
    code, out, err = run(capsys, *argv, "--interference", "--diameter", "-1")
    assert code == 2 and "must be a non-negative length" in err
