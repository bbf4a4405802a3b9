"""The interactive HTML view of a trajectory, loaded in headless Chromium (Debian's package).

The page must load with no JavaScript error, draw the robot and the tension plot, and move the robot
when the slider's frames are played. Skipped where plotly or chromium is missing, unless
TAUT_REQUIRE_BROWSER=1 (as in CI), where that is a failure.
"""

from __future__ import annotations

import json
import os
import re
import shutil
import subprocess

import numpy as np
import pytest

import taut

REQUIRED = os.environ.get("TAUT_REQUIRE_BROWSER") == "1"
CHROMIUM = shutil.which("chromium") or shutil.which("chromium-browser")
FLAGS = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-background-networking", "--disable-component-update",
         "--disable-sync", "--no-first-run"]

# Records every error and console.error of the page into its title, with what it drew and the
# slider: its steps, and where cable 1 starts in the frame of one sample (the platform's exit point
# there). Plotly.animate itself waits for animation frames, which headless Chromium's virtual time
# does not give, so the frame's data are read as the slider would play them.
PROBE = """<script>
window.tautErrors = [];
window.addEventListener("error", e => window.tautErrors.push(String(e.message)));
const consoleError = console.error;
console.error = (...a) => { window.tautErrors.push(a.map(String).join(" ")); consoleError(...a); };
const values = v => {  // plotly.py sends arrays as base64 typed arrays: {dtype, bdata}
  if (!v || !v.bdata) return Array.from(v);
  const bytes = Uint8Array.from(atob(v.bdata), c => c.charCodeAt(0));
  return Array.from(new Float64Array(bytes.buffer));
};
const first = v => values(v)[0];
window.addEventListener("load", () => setTimeout(() => {
  const gd = document.querySelector(".plotly-graph-div");
  const state = {errors: window.tautErrors, svg: document.querySelectorAll(".main-svg").length,
                 webgl: document.querySelectorAll("canvas").length, plot: Boolean(gd && window.Plotly)};
  if (state.plot) {
    const frame = gd._transitionData._frameHash["SAMPLE"];
    state.steps = gd.layout.sliders[0].steps.length;
    state.frames = gd._transitionData._frames.length;
    state.cable1 = [first(frame.data[0].x), first(frame.data[0].y), first(frame.data[0].z)];
    state.course1 = [values(frame.data[0].x), values(frame.data[0].y), values(frame.data[0].z)];
    state.shown = [gd._fullData[0].x[0], gd._fullData[0].y[0], gd._fullData[0].z[0]];
  }
  document.title = "TAUT " + JSON.stringify(state);
}, 500));
</script>"""


def browser(*args, timeout=120):
    return subprocess.run([CHROMIUM, *FLAGS, *args], capture_output=True, text=True, timeout=timeout)


@pytest.fixture
def tools():
    missing = [name for name, ok in (("plotly", _has_plotly()), ("chromium", CHROMIUM is not None)) if not ok]
    if missing:
        if REQUIRED:
            pytest.fail(f"TAUT_REQUIRE_BROWSER=1 but {', '.join(missing)} is missing")
        pytest.skip(f"needs {', '.join(missing)}")


def _has_plotly() -> bool:
    try:
        import plotly  # noqa: F401
    except ImportError:
        return False
    return True


def test_trajectory_view_loads_without_errors_and_plays(tools, tmp_path):
    robot = taut.Robot.load(taut.model_path("ouyang-shang-2016"))
    line = np.round(0.40 + 0.002 * np.arange(126), 10)
    positions = np.column_stack([line] * 3)
    R = taut.rotation_zyx(*np.radians([2, 3, 1]))
    result = taut.solve_trajectory(robot, positions, R, [5.5, 5, 5.5, 0.4, 0.5, 0.4])
    page = taut.html.trajectory_html(robot, positions, R, result, tmp_path / "view.html")
    text = page.read_text()
    assert not re.findall(r"<(?:script|link)[^>]*(?:src|href)=", text)  # self-contained: plotly.js inline, nothing fetched
    sample = 60
    probed = tmp_path / "probed.html"
    probed.write_text(text.replace("<head>", "<head>" + PROBE.replace("SAMPLE", str(sample)), 1))
    dom = browser("--virtual-time-budget=15000", "--dump-dom", probed.as_uri()).stdout
    found = re.search(r"<title>TAUT (.*?)</title>", dom)
    assert found, dom[:2000]
    state = json.loads(found.group(1).replace("&quot;", '"').replace("&amp;", "&"))
    assert state["plot"] and state["errors"] == [], state
    assert state["svg"] >= 1 and state["webgl"] >= 1, state  # the tension plot (SVG) and the 3-D scene (WebGL)
    assert state["steps"] == state["frames"] == 126  # one slider step per sample
    np.testing.assert_allclose(state["cable1"], positions[sample] + R @ robot.attachments[0], atol=1e-9)
    np.testing.assert_allclose(state["shown"], positions[0] + R @ robot.attachments[0], atol=1e-9)  # sample 0 at first
    shot = tmp_path / "view.png"
    browser("--window-size=1300,700", "--virtual-time-budget=8000", f"--screenshot={shot}", page.as_uri())
    assert shot.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and shot.stat().st_size > 50_000  # a blank page is ~5 kB


def test_cables_run_over_their_pulleys_in_the_view(tools, tmp_path):
    # Platform point → the tangent point where the cable leaves the frame → the wound arc → the anchor
    # (drawing.cable_paths); the view drew the cable straight to the anchor, ~8.6 cm off the exit.
    robot = taut.Robot.load(taut.model_path("caroca-pulleys"))
    positions = np.array([[1.2, -1.5, 1.0], [1.2, -1.45, 1.0], [1.2, -1.4, 1.0]])
    result = taut.solve_trajectory(robot, positions, np.eye(3), robot.wrench(orientation=np.eye(3)))
    assert result.ok.all()
    page = taut.html.trajectory_html(robot, positions, np.eye(3), result, tmp_path / "view.html")
    probed = tmp_path / "probed.html"
    probed.write_text(page.read_text().replace("<head>", "<head>" + PROBE.replace("SAMPLE", "1"), 1))
    found = re.search(r"<title>TAUT (.*?)</title>", browser("--virtual-time-budget=15000", "--dump-dom", probed.as_uri()).stdout)
    assert found
    state = json.loads(found.group(1).replace("&quot;", '"').replace("&amp;", "&"))
    assert state["errors"] == [], state
    course = np.array(state["course1"]).T
    want = taut.drawing.cable_paths(robot, positions[1], np.eye(3))[0]
    np.testing.assert_allclose(course, want, atol=1e-12)
    np.testing.assert_allclose(course[1], robot.cable_runs(positions[1], np.eye(3)).exit_points[0], atol=1e-12)
    np.testing.assert_allclose(course[-1], robot.anchors[0], atol=1e-12)


def test_the_command_writes_the_view_and_names_the_missing_extra(tmp_path, capsys, monkeypatch):
    from taut.cli import main

    src = tmp_path / "line.csv"
    src.write_text("x,y,w1,w2\n" + "".join(f"{v:.3f},0.5,0,2\n" for v in np.linspace(0.3, 0.7, 9)))
    page = tmp_path / "view.html"
    if _has_plotly():
        code = main(["trajectory", str(src), "--robot", "point-mass-4", "--html", str(page), "-o", str(tmp_path / "t.csv")])
        assert code == 0 and page.stat().st_size > 1_000_000 and "view         written to" in capsys.readouterr().out
    monkeypatch.setitem(__import__("sys").modules, "plotly", None)
    code = main(["trajectory", str(src), "--robot", "point-mass-4", "--html", str(tmp_path / "v2.html")])
    err = capsys.readouterr().err
    assert code == 2 and "pip install '.[html]'" in err and not (tmp_path / "v2.html").exists()


def test_workspace_view_loads_without_errors_with_a_slice_per_level(tools, tmp_path, capsys):
    from taut.cli import main

    page = tmp_path / "ws.html"
    code = main(["workspace", "--count", "9", "--orientation", "2", "3", "1", "--degrees", "--wrench", "5", "5.5", "5",
                 "0.5", "0.4", "0.5", "--html", str(page), "--json"])
    assert code == 0 and str(page) in json.loads(capsys.readouterr().out)["written"]
    probed = tmp_path / "probed.html"
    probed.write_text(page.read_text().replace("<head>", "<head>" + PROBE.replace("SAMPLE", "4"), 1))
    dom = browser("--virtual-time-budget=15000", "--dump-dom", probed.as_uri()).stdout
    found = re.search(r"<title>TAUT (.*?)</title>", dom)
    assert found, dom[:2000]
    state = json.loads(found.group(1).replace("&quot;", '"').replace("&amp;", "&"))
    assert state["plot"] and state["errors"] == [] and state["svg"] >= 1, state
    assert state["steps"] == state["frames"] == 9  # one slider step per z level of the grid
    result = taut.workspace(taut.Robot.load(taut.model_path("ouyang-shang-2016")),
                            taut.Grid.from_count([0, 0, 0], [1, 1, 1], 9), taut.rotation_zyx(*np.radians([2, 3, 1])),
                            [5, 5.5, 5, 0.5, 0.4, 0.5])
    with pytest.raises(ValueError, match="Grid"):
        taut.html.workspace_html(taut.workspace(taut.Robot.load(taut.model_path("point-mass-4")), [[0.5, 0.5]]),
                                 tmp_path / "no.html")
    assert taut.html.workspace_html(result, tmp_path / "api.html").stat().st_size > 1_000_000


def test_workspace_view_of_a_vertical_slice_shows_its_two_axes(tmp_path, monkeypatch):
    """A grid at fixed y was drawn as a strip of one y per z level, under a slider of 41 levels."""
    go = pytest.importorskip("plotly.graph_objects")
    drawn = []
    monkeypatch.setattr(go.Figure, "write_html", lambda fig, *args, **kwargs: drawn.append(fig))
    paper = taut.Robot.load(taut.model_path("ouyang-shang-2016"))
    result = taut.workspace(paper, taut.Grid.from_count([0, 0.5, 0], [1, 0.5, 1], [41, 1, 41]), margin=False)
    assert 0 < result.feasible.sum() < result.feasible.size
    taut.html.workspace_html(result, tmp_path / "xz.html", robot=paper)
    fig = drawn[0]
    assert (fig.layout.xaxis.title.text, fig.layout.yaxis.title.text) == ("x [m]", "z [m]")
    assert len(fig.frames) == 1 and not fig.layout.sliders
    shown = np.asarray(fig.data[1].z, dtype=float)  # rows z, columns x; NaN where infeasible
    np.testing.assert_array_equal(np.isfinite(shown), result.feasible.reshape(41, 41).T)
    np.testing.assert_array_equal(fig.data[2].y, paper.anchors[:, 2])  # the anchors' z, not their y
