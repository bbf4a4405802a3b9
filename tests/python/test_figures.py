"""The paper's figures and the polygon plot: files written, continuity reported."""

import numpy as np
import pytest

import taut

pytest.importorskip("matplotlib")

PNG = b"\x89PNG\r\n\x1a\n"


def test_paper_figures(tmp_path):
    results = taut.figures.paper_figures(tmp_path)
    assert set(results) == {"fig9", "fig10", "fig11", "line_min_norm", "line_centroid", "line_max_margin",
                            "sweep_min_norm", "sweep_centroid", "sweep_max_margin"}
    for key, r in results.items():
        data = (tmp_path / r["file"]).read_bytes()
        assert data.startswith(PNG) and len(data) > 10_000, key
        assert r["ok"] and r["continuous"] and r["jumps"] == [], (key, r["summary"])
        assert r["samples"] == (126 if r["trajectory"] == "line" else 91)
        assert r["max_step"] > 0 and r["max_step_at"] > 0
    assert results["fig9"]["method"] == "feasible-center" and results["fig10"]["method"] == "ouyang-shang"


def test_plot_polygon_to_a_file_and_into_axes(tmp_path):
    import matplotlib.pyplot as plt

    robot = taut.Robot.load(taut.model_path("ouyang-shang-2016"))
    A = robot.structure_matrix([0.5, 0.5, 0.5], taut.rotation_zyx(*np.radians([2, 3, 1])))
    w = [5.5, 5, 5.5, 0.4, 0.5, 0.4]
    path = taut.figures.plot_polygon(A, w, 1, 540, tmp_path / "p.png")
    assert path.read_bytes().startswith(PNG)
    fig, ax = plt.subplots()
    assert taut.figures.plot_polygon(A, w, 1, 540, ax) is ax
    labels = [t.get_text() for t in ax.get_legend().get_texts()]
    for word in ("LP optimum", "Theorem 1", "centroid", "min-norm", "max-margin"):
        assert any(word in label for label in labels), word
    plt.close(fig)
    # an empty polygon still draws, with a note
    taut.figures.plot_polygon(A, np.array(w) * 1e4, 1, 540, tmp_path / "empty.png")


def cable_lines(ax):
    """The drawn lines with two points that end at a frame anchor, by anchor."""
    return [line for line in ax.get_lines() if len(line.get_xdata()) == 2]


@pytest.mark.parametrize("name", taut.shipped_models())
def test_plot_robot_draws_every_cable_coloured_by_its_tension(name, tmp_path):
    import matplotlib.colors as mcolors
    import matplotlib.pyplot as plt

    robot = taut.Robot.load(taut.model_path(name))
    # The model's home pose where it has one (a suspended robot cannot hold its load everywhere).
    position = np.mean(robot.anchors, axis=0) if robot.home_position is None else robot.home_position
    orientation = {"spatial": np.eye(3), "planar": 0.05}.get(robot.kind)
    if robot.home_position is not None and robot.kind in ("spatial", "planar"):
        orientation = orientation if robot.home_orientation is None else robot.home_orientation
    A = robot.structure_matrix(position, orientation)
    w = robot.wrench(orientation=orientation) if robot.mass is not None else np.ones(robot.n_dof)
    result = taut.solve(A, w, robot.t_min, robot.t_max)
    if not result.ok or not np.any(w[: robot.dim]):
        # A load it cannot hold there (FAST at home) or none to draw (KNTU's weight acts out of its
        # plane): the wrench of tensions spread over the limits.
        w = A @ (robot.t_min + (robot.t_max - robot.t_min) * np.linspace(0.25, 0.75, robot.n_cables))
        result = taut.solve(A, w, robot.t_min, robot.t_max)
    assert result.ok
    ax = taut.figures.plot_robot(robot, (position, orientation), result.tensions, wrench=w)
    fig = ax.figure
    anchors = np.pad(robot.anchors, ((0, 0), (0, 3 - robot.dim)))
    if robot.kind == "spatial":
        R3 = np.asarray(orientation)
    elif robot.kind == "planar":
        c, s_ = np.cos(orientation), np.sin(orientation)
        R3 = np.array([[c, -s_, 0.0], [s_, c, 0.0], [0.0, 0.0, 1.0]])
    else:
        R3 = np.eye(3)
    starts = np.pad(np.asarray(position, float), (0, 3 - robot.dim)) + np.pad(robot.attachments, ((0, 0), (0, 3 - robot.dim))) @ R3.T
    # A cable runs from its platform point to its anchor; over a pulley, by the tangent point where
    # it leaves the frame (Robot.cable_runs) and the wound arc.
    runs = robot.cable_runs(position, orientation)
    exits = np.pad(runs.exit_points, ((0, 0), (0, 3 - robot.dim)))
    drawn = {}
    for line in ax.get_lines():
        data = np.array(line.get_data_3d() if hasattr(line, "get_data_3d") else line.get_data()).T
        if data.shape[0] < 2:
            continue
        data = np.pad(data, ((0, 0), (0, 3 - data.shape[1])))
        # By both ends (some cables share an anchor: NIST RoboCrane) and the exit point.
        hit = np.flatnonzero(np.all(np.abs(anchors - data[-1]) < 1e-12, axis=1)
                             & np.all(np.abs(starts - data[0]) < 1e-9, axis=1)
                             & np.all(np.abs(exits - data[1]) < 1e-9, axis=1))
        if hit.size:
            drawn[int(hit[0])] = (line.get_linewidth(), mcolors.to_rgba(line.get_color()))
    assert sorted(drawn) == list(range(robot.n_cables))  # one line per cable, ending at its anchor
    order = np.argsort(result.tensions)
    widths = [drawn[i][0] for i in order]
    assert widths == sorted(widths)  # wider where the tension is higher
    bar = fig.axes[-1]
    assert "t_min" in bar.get_yticklabels()[0].get_text() and "t_max" in bar.get_yticklabels()[-1].get_text()
    labels = [t.get_text() for t in fig.legends[0].get_texts()]
    assert any(label.startswith("load force") for label in labels)
    numbers = sorted(t.get_text() for t in ax.texts if t.get_text())  # (2-D arrows are empty annotations)
    assert numbers == sorted(str(i + 1) for i in range(robot.n_cables))
    path = taut.figures.plot_robot(robot, (position, orientation), None, ax=tmp_path / "r.png")
    assert path.read_bytes().startswith(PNG)
    plt.close("all")


def test_taut_show_writes_the_picture_and_says_what_it_drew(tmp_path, capsys):
    from taut.cli import main

    out = tmp_path / "robot.png"
    code = main(["show", "ouyang-shang-2016", "--position", "0.5", "0.5", "0.5", "--orientation", "2", "3", "1",
                 "--degrees", "--wrench", "5", "5.5", "5", "0.5", "0.4", "0.5", "-o", str(out)])
    printed = capsys.readouterr()
    assert code == 0 and out.read_bytes().startswith(PNG) and len(out.read_bytes()) > 20_000
    assert "OPTIMAL" in printed.out and str(out) in printed.out and printed.err == ""
    code = main(["show", "--position", "0.5", "0.5", "0.5", "--wrench", "5000", "0", "0", "0", "0", "0", "-o", str(out)])
    assert code == 1 and "INFEASIBLE" in capsys.readouterr().out
    code = main(["show", "ipanema-1", "--robot", "macarm", "-o", str(out)])
    assert code == 2 and "give the robot once" in capsys.readouterr().err
