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
