"""`taut trajectory` from waypoints and from CASPR trajectory files: the tensions are those of
solve_trajectory on the same spline's samples, with the dynamic or the quasi-static wrench."""

import pathlib

import numpy as np
import pytest

import taut
from taut.cli import main

CASPR = pathlib.Path(__file__).parent.parent / "data" / "caspr"


def run(capsys, *argv):
    code = main([str(a) for a in argv])
    out, err = capsys.readouterr()
    return code, out, err


def tensions_of(path):
    lines = path.read_text().splitlines()
    first = lines[0].split(",").index("t1")
    return np.array([[float(v) for v in line.split(",")[first:first + 8]] for line in lines[1:]])


@pytest.mark.parametrize("quasi_static", [False, True])
def test_waypoints_run_as_a_spline(tmp_path, capsys, quasi_static):
    src = tmp_path / "waypoints.csv"
    src.write_text("# a point-to-point move\nt,x,y,z,alpha,beta,gamma\n0,0.45,0.45,0.45,2,3,1\n0.8,0.55,0.55,0.55,6,3,0\n")
    flags = ["--quasi-static"] if quasi_static else []
    code, out, err = run(capsys, "trajectory", src, "--robot", "ouyang-shang-2016-dynamic", "--degrees",
                         "--spline", "quintic", "--step", "0.02", "--method", "min-norm", *flags)
    assert code == 0 and err == "" and "41 of 41" in out
    robot = taut.Robot.load(taut.model_path("ouyang-shang-2016-dynamic"))
    q = [[0.45, 0.45, 0.45, *np.radians([2, 3, 1])], [0.55, 0.55, 0.55, *np.radians([6, 3, 0])]]
    motion = taut.Spline.through("spatial", [0, 0.8], q, "quintic").sample(step=0.02)
    want = taut.solve_trajectory(robot, motion, wrenches="quasi-static" if quasi_static else "dynamic", method="min-norm")
    np.testing.assert_allclose(tensions_of(tmp_path / "waypoints-tensions.csv"), want.tensions, rtol=1e-9, atol=1e-8)


def test_caspr_trajectory_file_runs(tmp_path, capsys):
    out_csv = tmp_path / "t.csv"
    code, out, err = run(capsys, "trajectory", CASPR / "example_trajectories.xml", "--robot", "ipanema-1",
                         "--caspr-trajectory", "line", "-o", out_csv)
    assert "16 samples" in out  # 0 … 1 s every 0.1 s, then 1.1 … 1.5 s
    code, out, err = run(capsys, "trajectory", CASPR / "example_trajectories.xml", "--robot", "ipanema-1")
    assert code == 2 and "holds 4 trajectories (line, cubic, quintic, average): name one" in err
    for flag in (["--step", "0.05"], ["--spline", "quintic"]):  # they were ignored: the file's time_step ruled
        code, out, err = run(capsys, "trajectory", CASPR / "example_trajectories.xml", "--robot", "ipanema-1",
                             "--caspr-trajectory", "line", *flag, "-o", out_csv)
        assert code == 2 and f"{flag[0]} applies to waypoints" in err, err


def test_waypoint_errors_are_one_line(tmp_path, capsys):
    src = tmp_path / "bad.csv"
    src.write_text("t,x,y,z\n0,0,0,1\n0,0.1,0,1\n")
    code, out, err = run(capsys, "trajectory", src, "--robot", "ipanema-1")
    assert code == 2 and "times[1] = 0.0 is not greater than times[0] = 0.0: waypoint times must increase" in err
    samples = tmp_path / "samples.csv"
    samples.write_text("x,y,z,w1,w2,w3,w4,w5,w6\n0,0,1,0,0,245,0,0,0\n")
    code, out, err = run(capsys, "trajectory", samples, "--robot", "ipanema-1", "--spline", "cubic")
    assert code == 2 and "--spline applies to waypoints" in err


def test_workspace_acceleration_box(capsys):
    argv = ["workspace", "--robot", "ouyang-shang-2016-dynamic", "--grid", 0.3, 0.7, 0.3, 0.7, 0.3, 0.7, "--count", 5,
            "--orientation", 2, 3, 1, "--degrees", "--no-margin"]
    box = [-5, -5, -5, -50, -50, -50, 5, 5, 5, 50, 50, 50]
    code, out, err = run(capsys, *argv, "--acceleration-box", *box)
    assert code == 0 and "64 per orientation" in out and "acceleration box" in out
    robot = taut.Robot.load(taut.model_path("ouyang-shang-2016-dynamic"))
    grid = taut.Grid.from_count([0.3] * 3, [0.7] * 3, 5)
    want = taut.workspace(robot, grid, robot.home_orientation, accelerations=(box[:6], box[6:]), margin=False)
    assert f"wrench-feasible  {int(want.feasible.sum()):,} positions" in out
    code, out, err = run(capsys, *argv, "--acceleration-box", 1, 2, 3)
    assert code == 2 and "--acceleration-box needs 12 values" in err
    assert "no mass" not in err
    massless = ["--robot", "ouyang-shang-2016", *argv[3:]]  # the paper's robot: no mass, nothing to accelerate
    code, out, err = run(capsys, "workspace", *massless, "--acceleration-box", *box)
    assert code == 0 and "warning: ouyang-shang-2016 has no mass, so --acceleration-box adds no inertial wrench" in err
    assert "no mass, so no gravity; the acceleration box adds nothing" in out and "inertial wrench of each" not in out


def test_samples_of_waypoints_carry_their_times(tmp_path, capsys):
    src = tmp_path / "waypoints.csv"
    src.write_text("\ufefft,x,y,z\n0,0,0,1\n0.25,0.1,0,1\n0.5,0.1,0.1,1\n")  # a byte-order mark, as Excel writes
    code, out, err = run(capsys, "trajectory", src, "--robot", "ipanema-1", "--step", "0.1", "--quasi-static")
    assert code == 0, err
    lines = (tmp_path / "waypoints-tensions.csv").read_text().splitlines()
    assert lines[0].startswith("sample,time,status,t1,")
    assert [float(line.split(",")[1]) for line in lines[1:]] == [0.0, 0.1, 0.2, 0.3, 0.4, 0.5]


@pytest.mark.parametrize("content, argv, words", [
    ("t,x,y,z\n0,0,0,1\n", [], ["bad.csv", "times has 1 value"]),
    ("t,x,y,z\n0,0,0,1\n1,0.1,0,1\n", ["--step", "0"], ["--step 0", "positive"]),
    ("t,x,y,z,gamma\n0,0,0,1,0\n1,0.1,0,1,0\n", [], ["orientation columns alpha, beta, gamma"]),
    ("t,x,y,z,t\n0,0,0,1,5\n1,0.1,0,1,6\n", [], ["'t' given more than once"]),
])
def test_waypoint_files_that_cannot_be_read_as_meant(tmp_path, capsys, content, argv, words):
    src = tmp_path / "bad.csv"
    src.write_text(content)
    code, out, err = run(capsys, "trajectory", src, "--robot", "ipanema-1", *argv)
    assert code == 2 and err.count("\n") == 1, err
    for word in words:
        assert word in err, err


def test_sample_files_refuse_a_column_given_twice(tmp_path, capsys):
    src = tmp_path / "twice.csv"
    src.write_text("x,y,z,w1,w2,w3,w4,w5,w6,x\n0,0,1,0,0,245,0,0,0,0.9\n")
    code, out, err = run(capsys, "trajectory", src, "--robot", "ipanema-1")
    assert code == 2 and "'x' given more than once" in err


def test_caspr_trajectory_suffix_in_capitals(tmp_path, capsys):
    src = tmp_path / "EXAMPLE_TRAJECTORIES.XML"
    src.write_bytes((CASPR / "example_trajectories.xml").read_bytes())
    code, out, err = run(capsys, "trajectory", src, "--robot", "ipanema-1", "--caspr-trajectory", "line",
                         "-o", tmp_path / "t.csv")
    assert "16 samples" in out, err
