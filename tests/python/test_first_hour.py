"""What a new user meets first: missing extras, sizes that do not fit, one rule for the limits, one
numbering, short reprs, messages in the words of the surface used, hints for likely mistakes."""

from __future__ import annotations

import json
import os
import subprocess
import sys
import textwrap

import numpy as np
import pytest

import taut
from taut.cli import main

PAPER = "ouyang-shang-2016"
W = [5.0, 5.5, 5.0, 0.5, 0.4, 0.5]
PAPER_POSE = ["--position", "0.5", "0.5", "0.5", "--orientation", "2", "3", "1", "--degrees"]
PAPER_W = ["--wrench", *map(str, W)]


def run(capsys, *argv):
    code = main(list(argv))
    out, err = capsys.readouterr()
    return code, out, err


def paper_robot():
    return taut.Robot.load(taut.model_path(PAPER))


def paper_matrix():
    return paper_robot().structure_matrix([0.5, 0.5, 0.5], taut.rotation_zyx(*np.radians([2, 3, 1])))


# --------------------------------------------------------------------------------------------------
# 1 and the acceptance: every command without the optional dependencies, in a fresh interpreter


#: Modules of the extras (plot, html, bench); blocked, an import of any of them fails as if not installed.
EXTRA_MODULES = ["matplotlib", "plotly", "scipy", "highspy", "quadprog"]


def run_without_extras(tmp_path, *argv):
    """`taut ARGV` in a new Python whose imports of the extras fail; (exit code, stdout, stderr)."""
    script = textwrap.dedent(f"""
        import sys
        for name in {EXTRA_MODULES!r}:
            sys.modules[name] = None
        from taut.cli import main
        sys.exit(main(sys.argv[1:]))
    """)
    done = subprocess.run([sys.executable, "-c", script, *argv], cwd=tmp_path, capture_output=True, text=True,
                          timeout=300, env={**os.environ, "PYTHONWARNINGS": "ignore"})
    return done.returncode, done.stdout, done.stderr


def test_every_command_without_the_extras_gives_no_traceback(tmp_path):
    samples = tmp_path / "line.csv"
    samples.write_text("x,y,z,w1,w2,w3,w4,w5,w6\n" + "".join(
        f"{s:.3f},{s:.3f},{s:.3f},5.5,5,5.5,0.4,0.5,0.4\n" for s in np.linspace(0.45, 0.55, 6)))
    # (argv, expected exit code, text that must be in the output)
    commands = [
        (["--version"], 0, "taut"),
        (["solve", *PAPER_POSE, *PAPER_W], 0, "OPTIMAL"),
        (["solve", *PAPER_POSE, *PAPER_W, "--json"], 0, '"OPTIMAL"'),
        (["robots"], 0, PAPER),
        (["methods"], 0, "ouyang-shang"),
        (["workspace", "--count", "5", "--wrench", *map(str, W), "-o", "ws.csv"], 0, "wrench-feasible"),
        (["workspace", "--count", "5", "--wrench", *map(str, W), "--plot", "ws.png"], 2, "pip install '.[plot]'"),
        (["trajectory", "line.csv"], 0, "continuity"),
        (["plot-polygon", *PAPER_POSE, *PAPER_W], 2, "pip install '.[plot]'"),
        (["show", PAPER, *PAPER_POSE, *PAPER_W], 2, "pip install '.[plot]'"),
        (["robots", "--draw", "caroca-pulleys", "-o", "c.png"], 2, "pip install '.[plot]'"),
        (["reproduce", "--quick", "--no-cpp", "--out", "rq", "--no-progress"], 0, "Results in"),
    ]
    for argv, expected, text in commands:
        code, out, err = run_without_extras(tmp_path, *argv)
        assert "Traceback" not in out + err, (argv, err)
        assert code == expected, (argv, code, err)
        assert text in out + err, (argv, out, err)
        if expected == 2:
            assert err.count("error:") == 1, (argv, err)
    # the reproduce run lost nothing: every result is written, the pictures are skipped in one line
    for name in ("summary.md", "results.json", "per_solve.csv", "objectives.csv"):
        assert (tmp_path / "rq" / name).is_file(), name
    data = json.loads((tmp_path / "rq" / "results.json").read_text())
    skipped = {s["what"]: s["reason"] for s in data["skipped"]}
    assert "pip install '.[plot]'" in skipped["figures"] and "pip install '.[plot]'" in skipped["plot"]
    assert not (tmp_path / "ws.png").exists() and (tmp_path / "ws.csv").is_file()


def test_a_missing_extra_in_python_names_the_install_line(monkeypatch):
    monkeypatch.setitem(sys.modules, "matplotlib", None)
    with pytest.raises(ImportError, match=r"plot_polygon needs matplotlib.*pip install '\.\[plot\]'"):
        taut.figures.plot_polygon(paper_matrix(), W, 1, 540)


# --------------------------------------------------------------------------------------------------
# 2. sizes that do not fit are refused before anything is allocated


def test_a_workspace_too_large_for_memory_is_refused_with_the_option_that_fits(capsys):
    code, out, err = run(capsys, "workspace", "--count", "3000", "--wrench", *map(str, W))
    assert code == 2 and out == ""
    assert "27,000,000,000 positions" in err and "--count" in err and "fits" in err and "Traceback" not in err
    fits = int(err.split("--count ")[1].split()[0])
    assert 2 <= fits < 3000
    with pytest.raises(taut.WorkspaceTooLarge) as info:
        taut.workspace(paper_robot(), taut.Grid.from_count([0, 0, 0], [1, 1, 1], 3000), None, W)
    assert isinstance(info.value, ValueError) and 0 < info.value.fits < 3000**3
    assert info.value.needed == 3000**3 * (3 * 8 + 4 + 8)  # positions, status, margin


def test_a_large_workspace_that_fits_says_how_much_memory_it_takes(capsys, monkeypatch):
    module = sys.modules["taut.workspace"]  # (taut.workspace is the function)
    monkeypatch.setattr(module, "available_memory", lambda: 1 << 40)  # 1 TiB free: 700³ fits

    def no_sweep(*args, **kwargs):
        raise ValueError("stopped before the sweep")

    monkeypatch.setattr(module, "workspace", no_sweep)
    code, out, err = run(capsys, "workspace", "--count", "700", "--wrench", *map(str, W))
    assert "343,000,000 positions: the results take 11.5 GiB of memory" in err  # 700³ × (24 + 4 + 8) bytes
    assert code == 2 and "stopped before the sweep" in err


def test_grid_positions_are_the_meshgrid_in_c_order():
    grid = taut.Grid.from_count([0, 1, 2], [1, 2, 4], [3, 4, 5])
    mesh = np.meshgrid(*grid.axes, indexing="ij")
    np.testing.assert_array_equal(grid.positions(), np.column_stack([a.ravel() for a in mesh]))


def test_python_workspace_shows_progress_when_asked(capfd):
    robot = taut.Robot.load(taut.model_path("point-mass-4"))
    grid = taut.Grid.from_count([0.1, 0.1], [0.9, 0.9], [400, 400])  # 160,000 positions: three chunks
    taut.workspace(robot, grid, progress=True, margin=False)
    err = capfd.readouterr().err
    assert "workspace: 160,000 positions" in err and "100 %" in err
    taut.workspace(robot, grid, progress=False, margin=False)
    assert capfd.readouterr().err == ""


# --------------------------------------------------------------------------------------------------
# 3. one rule for the limits: robot files and every solver call refuse t_min < 0


def test_negative_limits_are_refused_everywhere_as_in_robot_files():
    A = paper_matrix()
    lows = np.ones(8)
    lows[3] = -1.0
    calls = {
        "solve": lambda lo: taut.solve(A, W, lo, 540),
        "solve_batch": lambda lo: taut.solve_batch(np.stack([A] * 3), W, lo, 540),
        "solve_sequence": lambda lo: taut.solve_sequence(np.stack([A] * 3), W, lo, 540),
        "feasible_polygon": lambda lo: taut.feasible_polygon(A, W, lo, 540),
    }
    for name, call in calls.items():
        with pytest.raises(ValueError) as info:
            call(lows)
        assert str(info.value) == "t_min[3] = -1.0: limits must be non-negative", name
        with pytest.raises(ValueError) as info:
            call(-10)
        assert str(info.value) == "t_min = -10.0: limits must be non-negative", name
        call(0.0)  # zero is a limit: a slack cable


# --------------------------------------------------------------------------------------------------
# 4. one numbering per surface, said where the numbers are shown


def test_cli_numbers_cables_from_1_and_says_so(capsys):
    code, out, _ = run(capsys, "solve", *PAPER_POSE, *PAPER_W, "--json")
    data = json.loads(out)
    result = taut.solve(paper_matrix(), W, 1, 540)
    assert "free_cables" not in data
    assert data["free_cable_numbers"] == [c + 1 for c in result.free_cables]
    code, out, _ = run(capsys, "solve", *PAPER_POSE, *PAPER_W)
    assert "cables numbered from 1" in out
    f0, f1 = result.free_cables
    assert f"free cables           {f0 + 1} and {f1 + 1}" in out
    assert [line.split()[0] for line in out.splitlines() if line.strip()[:1].isdigit()][:8] == list("12345678")


# --------------------------------------------------------------------------------------------------
# 5. trajectory: one stream per format, and no verdict where none was judged


def test_trajectory_json_and_csv_never_share_stdout(capsys, tmp_path):
    src = tmp_path / "t.csv"
    src.write_text("x,y,z,w1,w2,w3,w4,w5,w6\n0.5,0.5,0.5,5,5,5,0.4,0.4,0.4\n")
    code, out, err = run(capsys, "trajectory", str(src), "--json", "-o", "-")
    assert code == 2 and out == "" and "--json and -o -" in err
    code, out, err = run(capsys, "trajectory", str(src), "--json", "-o", str(tmp_path / "out.csv"))
    data = json.loads(out)  # stdout is the JSON alone
    assert data["samples"] == 1 and data["continuous"] is None  # one sample: continuity not judged
    code, out, err = run(capsys, "trajectory", str(src), "-o", "-")
    assert out.startswith("sample,status,t1,") and "continuity not judged" in err


# --------------------------------------------------------------------------------------------------
# 6. short reprs


def test_reprs_are_one_short_line():
    robot = paper_robot()
    A = robot.structure_matrix([0.5, 0.5, 0.5])
    w = np.tile(W, (1000, 1))
    w[:2] *= 1e4  # two infeasible
    batch = taut.solve_batch(np.stack([A] * 1000), w, robot.t_min, robot.t_max)
    assert repr(batch) == "BatchResult(1,000 problems × 8 cables, method 'ouyang-shang', OPTIMAL 998, INFEASIBLE 2)"
    line = np.linspace(0.45, 0.55, 200)
    trajectory = taut.solve_trajectory(robot, np.column_stack([line] * 3), None, W)
    for text in (repr(trajectory), repr(trajectory.continuity)):
        assert "\n" not in text and len(text) < 250 and "continuous" in text, text
    assert "200 samples" in repr(trajectory) and "OPTIMAL 200" in repr(trajectory)
    ws = taut.workspace(robot, taut.Grid.from_count([0.3] * 3, [0.7] * 3, 5), None, W)
    assert "\n" not in repr(ws) and "125 positions (grid 5 × 5 × 5)" in repr(ws)


# --------------------------------------------------------------------------------------------------
# 7. the CLI speaks in its own options


def test_cli_messages_name_options_not_python_arguments(capsys):
    # A position without an orientation (the model's home pose would supply both).
    code, _, err = run(capsys, "solve", "--robot", "ipanema-2", "--position", "0", "0", "3")
    assert code == 2 and "--orientation" in err and "--no-gravity" in err and "gravity=False" not in err
    code, out, err = run(capsys, "solve", "--position", "0.5", "0.5", "0.5")
    assert code == 0 and "w = 0" in err and "no --wrench" in out and "no --orientation" in out
    code, out, err = run(capsys, "workspace", "--count", "3", "--wrench", *map(str, W))
    assert "the identity   (no --orientation)" in out


# --------------------------------------------------------------------------------------------------
# 8. the blame goes where the mistake is


def test_errors_blame_the_argument_that_is_wrong(tmp_path, capsys):
    A = np.random.default_rng(0).normal(size=(6, 4))
    with pytest.raises(ValueError, match=r"^A has shape .*fewer cables \(columns\) than DOF"):
        taut.solve(A, np.ones(6), np.ones(8), 540)
    with pytest.raises(ValueError, match=r"^A has shape"):
        taut.solve_batch(np.stack([A] * 2), np.ones(6), np.ones(8), 540)
    robot = paper_robot()
    with pytest.raises(ValueError, match=r"^wrenches must have shape \(5, 6\) .*got \(4, 6\)"):
        taut.solve_trajectory(robot, np.full((5, 3), 0.5), None, np.ones((4, 6)))
    with pytest.raises(taut.RobotFileError, match="a directory, not a robot file"):
        taut.Robot.load(tmp_path)
    code, _, err = run(capsys, "solve", "--robot", str(tmp_path))
    assert code == 2 and "a directory" in err


# --------------------------------------------------------------------------------------------------
# 9. hints for inputs that are probably wrong


def test_warnings_for_degrees_read_as_radians_and_positions_outside_the_frame(capsys, tmp_path):
    code, _, err = run(capsys, "solve", "--position", "0.5", "0.5", "0.5", "--orientation", "2", "3", "1", *PAPER_W)
    assert code == 1 and "read in radians (115°, 172°, 57°); add --degrees" in err
    code, _, err = run(capsys, "solve", *PAPER_POSE, *PAPER_W)
    assert code == 0 and err == ""
    code, _, err = run(capsys, "solve", "--position", "0.5", "0.5", "0.5", "--orientation", "0.03", "0.05", "0.02", *PAPER_W)
    assert err == ""
    code, _, err = run(capsys, "solve", "--position", "5", "5", "5", *PAPER_W)
    assert "--position 5 5 5 lies outside the frame" in err and "[0, 1] × [0, 1] × [0, 1] m" in err
    src = tmp_path / "t.csv"
    src.write_text("x,y,z,alpha,beta,gamma,w1,w2,w3,w4,w5,w6\n0.5,0.5,0.5,2,3,1,5,5,5,0.4,0.4,0.4\n"
                   "1.5,0.5,0.5,2,3,1,5,5,5,0.4,0.4,0.4\n")
    code, _, err = run(capsys, "trajectory", str(src))
    assert "samples 1" in err and "outside the frame" in err and "add --degrees" in err
    code, _, err = run(capsys, "workspace", "--grid", "-1", "2", "0", "1", "0", "1", "--count", "3", "--wrench", *map(str, W))
    assert "the grid reaches outside the frame" in err


# --------------------------------------------------------------------------------------------------
# 10. truth of a result, one status format for CSV files, the image types, one redundancy rule


def test_bool_of_a_result_is_ok():
    A = paper_matrix()
    assert taut.solve(A, W, 1, 540)
    infeasible = taut.solve(A, np.array(W) * 1e4, 1, 540)
    assert infeasible.status == taut.Status.INFEASIBLE and not infeasible


def test_readme_redundancies_are_the_methods_own():
    readme = open(os.path.join(os.path.dirname(__file__), "..", "..", "README.md"), encoding="utf-8").read()
    rows = {}
    for line in readme.split("## Methods")[1].split("\n\n")[2].splitlines()[2:]:
        cells = [c.strip() for c in line.strip("|").split("|")]
        rows[cells[0].strip("`")] = cells[2]
    assert {r["name"]: r["redundancy"] for r in taut.methods()} == rows


def test_plots_take_every_image_type(tmp_path, capsys):
    pytest.importorskip("matplotlib")
    code, out, err = run(capsys, "workspace", "--robot", "point-mass-4", "--count", "5", "--plot", str(tmp_path / "ws.jpg"))
    assert code == 0 and (tmp_path / "ws.jpg").read_bytes()[:2] == b"\xff\xd8"
    code, out, err = run(capsys, "plot-polygon", *PAPER_POSE, *PAPER_W, "-o", str(tmp_path / "p.svg"))
    assert code == 0 and b"<svg" in (tmp_path / "p.svg").read_bytes()[:500]
    code, out, err = run(capsys, "plot-polygon", *PAPER_POSE, *PAPER_W, "-o", str(tmp_path / "p.txt"))
    assert code == 2 and ".png" in err


# --------------------------------------------------------------------------------------------------
# 11. what a first hour found: each default said as it is, each mistake named once, before any work


def test_the_default_pose_is_said_as_solved_and_drawn(capsys, monkeypatch):
    # caroca: a home pose (0, 0, 1), anchors centred far above it
    code, out, _ = run(capsys, "solve", "--robot", "caroca")
    assert "0, 0, 1 m   (no --position: the model's home pose)" in out
    assert "(no --orientation: the model's home pose)" in out and "the identity" not in out
    # its home orientation is 2°, 3°, 1°: the tensions are those of that orientation, given
    code, out, _ = run(capsys, "solve", "--robot", "ouyang-shang-2016-dynamic", "--json")
    home = json.loads(out)
    code, out, _ = run(capsys, "solve", "--robot", "ouyang-shang-2016-dynamic", "--position", "0.5", "0.5", "0.5",
                       "--orientation", "2", "3", "1", "--degrees", "--json")
    given = json.loads(out)
    assert home["tensions"] == given["tensions"]
    assert np.allclose(np.degrees(home["orientation"]), [2, 3, 1]) and home["orientation_unit"] == "rad"
    # no home pose: the centre of the anchors and the identity, as before
    code, out, _ = run(capsys, "solve", *PAPER_W)
    assert "(no --position: the centre of the frame anchors)" in out and "the identity   (no --orientation)" in out
    # show draws the platform where it solved it
    drawn = {}
    monkeypatch.setattr(taut.figures, "plot_robot", lambda robot, pose, *a, **k: drawn.setdefault("pose", pose))
    code, out, _ = run(capsys, "show", "ouyang-shang-2016-dynamic", "-o", "unused.png")
    assert np.allclose(drawn["pose"][1], taut.rotation_zyx(*np.radians([2, 3, 1])))


def test_a_motion_on_a_robot_without_mass_warns_that_w_is_zero(capsys, tmp_path):
    src = tmp_path / "move.csv"
    src.write_text("t,x,y,z,alpha,beta,gamma\n0,0.45,0.45,0.45,2,3,1\n0.8,0.55,0.55,0.55,6,3,0\n")
    code, _, err = run(capsys, "trajectory", str(src), "--degrees", "--spline", "quintic", "--step", "0.02")
    assert code == 0 and "has no mass, so the wrench this motion needs is w = 0" in err
    code, _, err = run(capsys, "trajectory", str(src), "--degrees", "--step", "0.02", "--robot", "ouyang-shang-2016-dynamic")
    assert "no mass" not in err


def test_no_shipped_model_is_outside_its_own_frame_at_its_home_pose(capsys):
    for name in taut.shipped_models():
        robot = taut.Robot.load(taut.model_path(name))
        if robot.home_position is None:
            continue
        code, _, err = run(capsys, "solve", "--robot", name, "--position", *map(str, robot.home_position),
                           "--no-gravity", "--wrench", *["0"] * robot.n_dof)
        assert "outside the frame" not in err, (name, err)
    # a suspended robot (every anchor at the ceiling): the README's grid below it warns of nothing
    code, _, err = run(capsys, "workspace", "--robot", "caroca", "--grid", "-1.5", "1.5", "-2.5", "2.5", "0.5", "2.5",
                       "--count", "3", "3", "3", "--no-margin")
    assert "outside the frame" not in err
    code, _, err = run(capsys, "solve", "--robot", "caroca", "--position", "9", "0", "1")
    assert "lies outside the frame" in err and "(any)" in err


def test_a_grid_too_fine_to_count_is_refused_exactly(capsys):
    grid = taut.Grid.from_step([0, 0, 0], [1, 1, 1], 1e-9)
    assert grid.size == 1_000_000_001 ** 3
    for argv in (["--step", "1e-9"], ["--count", "3000000"]):
        code, _, err = run(capsys, "workspace", "--grid", "0", "1", "0", "1", "0", "1", *argv, "--no-margin")
        assert code == 2 and err.count("\n") == 1 and "fits" in err, err
    assert "27,000,000,000,000,000,000 positions" in err


def test_numbers_in_exponent_form_may_be_negative(capsys):
    code, out, _ = run(capsys, "solve", "--wrench", "-5e-1", "5.5", "5", "0.5", "0.4", "0.5", "--json")
    code2, out2, _ = run(capsys, "solve", "--wrench", "-0.5", "5.5", "5", "0.5", "0.4", "0.5", "--json")
    assert json.loads(out)["tensions"] == json.loads(out2)["tensions"]
    code, out, _ = run(capsys, "solve", "--force", "0", "0", "-1E2", "--json")
    assert code == 0 and json.loads(out)["wrench"][2] == 100.0


def test_each_mistake_is_named_once_by_the_option_or_file_it_is_in(capsys, tmp_path):
    code, _, err = run(capsys, "robots", "--draw", "nosuch")
    assert code == 2 and err.startswith("taut robots: error: --draw 'nosuch'")
    binary = tmp_path / "robot.yaml"
    binary.write_bytes(b"\xff\xfe")
    code, _, err = run(capsys, "solve", "--robot", str(binary))
    assert code == 2 and "robot.yaml: not a text file in UTF-8" in err
    for argv, flag in ((["solve", "--wrench", "nan", "1", "1", "1", "1", "1"], "--wrench"),
                       (["solve", "--orientation", "inf", "0", "0"], "--orientation"),
                       (["workspace", "--grid", "nan", "1", "0", "1", "0", "1"], "--grid"),
                       (["solve", "--cost", "nan", *["1"] * 7], "--cost")):
        with pytest.raises(SystemExit) as stop:
            main(argv)
        err = capsys.readouterr().err
        assert stop.value.code == 2 and f"argument {flag}: " in err and "finite" in err and "warning" not in err, err
    # checked before any work, and without a warning first
    for argv in (["workspace", "--count", "5", "-o", str(tmp_path / "no" / "ws.npz")],
                 ["workspace", "--count", "5", "--threads", "0"],
                 ["trajectory", str(tmp_path / "move.csv"), "-o", str(tmp_path / "no" / "t.csv")]):
        (tmp_path / "move.csv").write_text("t,x,y,z\n0,0.45,0.45,0.45\n1,0.55,0.55,0.55\n")
        code, out, err = run(capsys, *argv)
        assert code == 2 and err.count("\n") == 1 and "warning" not in err and out == "", (argv, err)
    solver = taut.Solver(paper_robot())
    with pytest.raises(TypeError, match=r"call step\(position, orientation, wrench\)"):
        solver.step(paper_matrix(), W)


def test_study_file_mistakes_are_one_line_naming_the_key(tmp_path):
    from taut.study import StudyError, designs_of, load_study

    def study_file(text):
        path = tmp_path / "s.yaml"
        path.write_text(text)
        return path

    with pytest.raises(StudyError, match=r"^s\.yaml: missing key 'family'$"):
        load_study(study_file("name: x\n"))
    with pytest.raises(StudyError, match=r"^s\.yaml: not valid YAML at line 3, column 1: expected ',' or ']'"):
        load_study(study_file("designs: [1,\n  b: 2\n"))
    with pytest.raises(StudyError, match=r"^s\.yaml: unknown key 'desings' \(did you mean 'designs'\?\)"):
        load_study(study_file("desings: grid\n"))
    with pytest.raises(StudyError, match=r"designs = 'gird': .*\(did you mean 'grid'\?\)"):
        designs_of(None, "gird")
    from taut.study import Evaluation

    evaluation = Evaluation.from_dict({"grid": {"lower": [0, 0, 0], "upper": [1, 1, 1], "count": 2}, "wrenches": 5})
    with pytest.raises(StudyError, match=r"^evaluation\.wrenches = 5: a list of wrenches, each 6 numbers$"):
        evaluation.wrenches(paper_robot())


def test_grid_and_segment_arguments_are_named_when_wrong():
    with pytest.raises(TypeError, match="step"):
        taut.Grid.from_step([0, 0], [1, 1], "a")
    with pytest.raises(ValueError, match=r"^step must be one number or 2"):
        taut.Grid.from_step([0, 0], [1, 1], [0.5, 0.5, 0.5])
    with pytest.raises(ValueError, match=r"^count must be one integer or 2"):
        taut.Grid.from_count([0, 0], [1, 1], [2, 3, 4])
    assert taut.Grid.from_count([0, 0], [1, 1], [2, 3]).count == (2, 3)
    from taut.interference import segment_distances

    with pytest.raises(ValueError, match=r"^a must have shape \(3,\) or \(k, 3\)"):
        segment_distances(np.zeros(4), np.ones(4), np.zeros(4), np.ones(4))
    with pytest.raises(ValueError, match="as many points"):
        segment_distances(np.zeros((2, 3)), np.ones((2, 3)), np.zeros((1, 3)), np.ones((1, 3)))
    assert segment_distances([0, 0, 0], [1, 0, 0], [0, 1, 0], [1, 1, 0])[0, 0] == 1.0
