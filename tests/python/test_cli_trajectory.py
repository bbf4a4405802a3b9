"""`taut trajectory` and `taut plot-polygon`: files, summaries, exit codes, one-line errors."""

import json

import numpy as np
import pytest

import taut
from taut.cli import main
from taut.figures import paper_trajectories


def run(capsys, *argv):
    code = main([str(a) for a in argv])
    out, err = capsys.readouterr()
    return code, out, err


def write_line_csv(path, degrees=True):
    s = paper_trajectories()["line"]["x"]
    angles = "2,3,1" if degrees else ",".join(str(v) for v in np.radians([2, 3, 1]))
    rows = ["# the paper's line", "x,y,z,alpha,beta,gamma,w1,w2,w3,w4,w5,w6"]
    rows += [f"{v},{v},{v},{angles},5.5,5,5.5,0.4,0.5,0.4" for v in s]
    path.write_text("\n".join(rows) + "\n")


def read_csv(path):
    lines = path.read_text().splitlines()
    header = lines[0].split(",")
    rows = [line.split(",") for line in lines[1:]]
    return header, rows


@pytest.mark.parametrize("method", ["min-norm", "centroid", "feasible-center"])
def test_trajectory_csv_matches_solve_trajectory(tmp_path, capsys, method):
    src = tmp_path / "line.csv"
    write_line_csv(src)
    code, out, err = run(capsys, "trajectory", src, "--degrees", "--method", method)
    assert code == 0 and err == ""
    assert "continuous" in out and "126 of 126" in out
    header, rows = read_csv(tmp_path / "line-tensions.csv")
    assert header == ["sample", "status"] + [f"t{j}" for j in range(1, 9)] + ["margin", "rate_exceeded"]
    T = np.array([[float(v) for v in r[2:10]] for r in rows])
    robot = taut.Robot.load(taut.model_path("ouyang-shang-2016"))
    tr = paper_trajectories()["line"]
    ref = taut.solve_trajectory(robot, tr["positions"], tr["orientation"], tr["wrenches"], method=method)
    np.testing.assert_allclose(T, ref.tensions, rtol=1e-9, atol=1e-9)
    assert {r[1] for r in rows} == {"OPTIMAL" if method == "min-norm" else "FEASIBLE"}


def test_radians_json_stdout_and_rate(tmp_path, capsys):
    src = tmp_path / "line.csv"
    write_line_csv(src, degrees=False)
    code, out, err = run(capsys, "trajectory", src, "--method", "min-norm", "-o", "-", "--max-rate", "0.2")
    assert code == 0
    assert out.startswith("sample,status,") and "continuous" in err  # the CSV alone on stdout, the report on stderr
    tensions = tmp_path / "t.csv"
    code, out, err = run(capsys, "trajectory", src, "--method", "min-norm", "-o", tensions, "--max-rate", "0.2", "--json")
    assert code == 0
    summary = json.loads(out)  # the JSON alone on stdout
    assert summary["samples"] == 126 and summary["solved"] == 126 and summary["continuous"]
    assert summary["rate_exceeded"]  # the last steps of the line exceed 0.2 N
    assert summary["output"] == str(tensions) and tensions.read_text().startswith("sample,status,")


def test_planar_robot_with_theta_column(tmp_path, capsys):
    src = tmp_path / "planar.csv"
    robot = taut.Robot.load(taut.model_path("planar-5"))
    rows = ["x,y,theta,w1,w2,w3"]
    for x in np.linspace(0.9, 1.1, 11):
        rows.append(f"{x},0.75,0.1,{robot.wrench()[0]},{robot.wrench()[1]},{robot.wrench()[2]}")
    src.write_text("\n".join(rows))
    code, out, _ = run(capsys, "trajectory", src, "--robot", "planar-5", "--method", "centroid", "-o", tmp_path / "o.csv")
    assert code == 0 and "11 of 11" in out
    assert len(read_csv(tmp_path / "o.csv")[1]) == 11


def test_infeasible_samples_give_exit_code_1(tmp_path, capsys):
    src = tmp_path / "heavy.csv"
    src.write_text("x,y,z,w1,w2,w3,w4,w5,w6\n0.5,0.5,0.5,5,5,5,0,0,0\n0.5,0.5,0.5,5000,0,0,0,0,0\n")
    code, out, _ = run(capsys, "trajectory", src, "--method", "min-norm")
    assert code == 1 and "1 of 2" in out and "failed at samples 1" in out
    _, rows = read_csv(tmp_path / "heavy-tensions.csv")
    assert rows[1][1] == "INFEASIBLE" and rows[1][2] == ""


@pytest.mark.parametrize(
    "content, argv, words",
    [
        ("x,y,z,w1\n1,2,3,4\n", [], ["missing column", "w2"]),
        ("x,y,z,alpha,w1,w2,w3,w4,w5,w6\n" + "0.5," * 9 + "0.5\n", [], ["orientation columns"]),
        ("x,y,z,foo,w1,w2,w3,w4,w5,w6\n" + "0.5," * 9 + "0.5\n", [], ["unknown column", "foo"]),
        ("x,y,z,w1,w2,w3,w4,w5,w6\n0.5,0.5,0.5,a,0,0,0,0,0\n", [], ["line 2", "w1", "not a number"]),
        ("x,y,z,w1,w2,w3,w4,w5,w6\n0.5,0.5\n", [], ["line 2", "values"]),
        ("x,y,z,w1,w2,w3,w4,w5,w6\n", [], ["no samples"]),
        ("", [], ["empty"]),
        ("x,y,z,w1,w2,w3,w4,w5,w6\n0.5,0.5,0.5,5,5,5,0,0,0\n", ["--method", "centroid", "--t-ref"] + ["1"] * 8,
         ["min-norm"]),
        ("x,y,z,w1,w2,w3,w4,w5,w6\n0.5,0.5,0.5,5,5,5,0,0,0\n", ["--weights", "1", "2"], ["--weights", "8"]),
        ("x,y,z,w1,w2,w3,w4,w5,w6\n0.5,0.5,0.5,5,5,5,0,0,0\n", ["--max-rate", "-1"], ["--max-rate", "positive"]),
    ],
)
def test_errors_are_one_line_and_exit_code_2(tmp_path, capsys, content, argv, words):
    src = tmp_path / "in.csv"
    src.write_text(content)
    code, out, err = run(capsys, "trajectory", src, *argv)
    assert code == 2 and out == ""
    assert err.startswith("taut trajectory: error:") and err.count("\n") == 1, err
    for word in words:
        assert word in err


def test_missing_input_file(tmp_path, capsys):
    code, _, err = run(capsys, "trajectory", tmp_path / "nope.csv")
    assert code == 2 and "no such file" in err and err.count("\n") == 1


def test_plot_polygon(tmp_path, capsys):
    pytest.importorskip("matplotlib")
    out_png = tmp_path / "poly.png"
    code, out, err = run(capsys, "plot-polygon", "--position", 0.5, 0.5, 0.5, "--orientation", 2, 3, 1, "--degrees",
                         "--wrench", 5.5, 5, 5.5, 0.4, 0.5, 0.4, "-o", out_png)
    assert code == 0 and err == ""
    assert "polygon, 4 vertices" in out and out_png.read_bytes().startswith(b"\x89PNG")
    code, out, err = run(capsys, "plot-polygon", "--robot", "ipanema-1", "-o", out_png)
    assert code == 0
    code, _, err = run(capsys, "plot-polygon", "--robot", "planar-5", "--position", 1, 0.75, "--orientation", 0.1,
                       "-o", out_png)
    assert code == 0, err
    code, _, err = run(capsys, "plot-polygon", "--robot", "no-such", "-o", out_png)
    assert code == 2 and err.count("\n") == 1
    code, _, err = run(capsys, "plot-polygon", "--wrench", 5000, 0, 0, 0, 0, 0, "-o", out_png)
    assert code == 1  # empty: drawn, and said so by the exit code
