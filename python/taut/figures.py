"""The paper's figures and the feasible polygon, drawn with matplotlib (Agg, PNG files).

``paper_figures(out_dir)`` draws Ouyang & Shang (2016), section 5, on the shipped robot
``ouyang-shang-2016`` (straight pairing, the model file's cable order, orientation (2°, 3°, 1°)):

* Fig. 9: the Theorem 1 point (method feasible-center) along x = y = z from 0.40 m to 0.65 m,
  step 0.002 m, w = [5.5, 5, 5.5, 0.4, 0.5, 0.4];
* Fig. 10: the LP optimum (ouyang-shang, min sum of tensions) along the same line;
* Fig. 11: the LP optimum at (0.5, 0.5, 0.5) for w1 = 5, w2 = w3 = 6·sin φ, w4 = w5 = w6 = 0.4,
  φ from 45° to 90° in steps of 0.5°;
* the same two trajectories with min-norm, centroid and max-margin, for comparison.

Each trajectory is solved in order by ``solve_trajectory`` and judged by its continuity diagnostics.
``plot_polygon`` draws one pose's feasible polygon with the points of the methods marked.
"""

from __future__ import annotations

import os
from pathlib import Path

import numpy as np

from .drawing import cable_paths

#: The paper's trajectories: (name, x label, description).
LINE_WRENCH = (5.5, 5.0, 5.5, 0.4, 0.5, 0.4)
PAPER_ORIENTATION_DEG = (2.0, 3.0, 1.0)

# (key, file, trajectory, method, title)
_FIGURES = [
    ("fig9", "fig9_theorem1_line.png", "line", "feasible-center", "Fig. 9: Theorem 1 point (feasible-center)"),
    ("fig10", "fig10_lp_line.png", "line", "ouyang-shang", "Fig. 10: LP optimum, min ΣT (ouyang-shang)"),
    ("fig11", "fig11_lp_wrench_sweep.png", "sweep", "ouyang-shang", "Fig. 11: LP optimum, min ΣT (ouyang-shang)"),
    ("line_min_norm", "line_min_norm.png", "line", "min-norm", "min ‖T‖² (min-norm)"),
    ("line_centroid", "line_centroid.png", "line", "centroid", "Centroid of the feasible polygon"),
    ("line_max_margin", "line_max_margin.png", "line", "max-margin", "Largest margin to the limits (max-margin)"),
    ("sweep_min_norm", "sweep_min_norm.png", "sweep", "min-norm", "min ‖T‖² (min-norm)"),
    ("sweep_centroid", "sweep_centroid.png", "sweep", "centroid", "Centroid of the feasible polygon"),
    ("sweep_max_margin", "sweep_max_margin.png", "sweep", "max-margin", "Largest margin to the limits (max-margin)"),
]


#: The file types the figures are written as (matplotlib's, by the file name's ending).
IMAGE_SUFFIXES = (".png", ".pdf", ".svg", ".jpg", ".jpeg", ".webp", ".tif", ".tiff", ".eps", ".ps")


def check_image_path(path, name: str = "path") -> Path:
    """path as a Path whose ending is one of IMAGE_SUFFIXES, else a ValueError naming it."""
    path = Path(path)
    if path.suffix.lower() not in IMAGE_SUFFIXES:
        raise ValueError(f"{name} {str(path)!r}: the file name must end in one of {', '.join(IMAGE_SUFFIXES)}")
    return path


def _pyplot(purpose: str = "drawing a figure"):
    from ._extras import require

    matplotlib = require("matplotlib", purpose)
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def paper_trajectories(robot=None) -> dict:
    """The two trajectories of section 5 as arrays: {"line": ..., "sweep": ...}, each a dict with
    positions (k, 3), orientation (3, 3), wrenches (k, 6), the abscissa x (k,) and its label."""
    from .kinematics import rotation_zyx

    R = rotation_zyx(*np.radians(PAPER_ORIENTATION_DEG))
    s = np.round(0.40 + 0.002 * np.arange(126), 10)  # 0.40 … 0.65 m
    phi = 45.0 + 0.5 * np.arange(91)  # 45 … 90°
    sweep_w = np.zeros((phi.size, 6))
    sweep_w[:, 0] = 5.0
    sweep_w[:, 1] = sweep_w[:, 2] = 6.0 * np.sin(np.radians(phi))
    sweep_w[:, 3:] = 0.4
    return {
        "line": {
            "positions": np.stack([s, s, s], axis=1),
            "orientation": R,
            "wrenches": np.tile(LINE_WRENCH, (s.size, 1)),
            "x": s,
            "xlabel": "platform position x = y = z [m]",
            "note": "w = [5.5, 5, 5.5, 0.4, 0.5, 0.4] (N, N·m)",
        },
        "sweep": {
            "positions": np.tile([0.5, 0.5, 0.5], (phi.size, 1)),
            "orientation": R,
            "wrenches": sweep_w,
            "x": phi,
            "xlabel": "φ [°]   (w₂ = w₃ = 6·sin φ N)",
            "note": "position (0.5, 0.5, 0.5) m; w₁ = 5 N, w₄ = w₅ = w₆ = 0.4 N·m",
        },
    }


def _draw_tensions(plt, x, tensions, xlabel, title, note, verdict, path, t_min):
    m = tensions.shape[1]
    fig, ax = plt.subplots(figsize=(7.5, 4.6), dpi=110)
    colors = plt.get_cmap("tab10").colors
    for j in range(m):  # the second half dashed: cables whose tensions coincide stay visible
        label = f"$t_{{{j + 1}}}$"
        if np.all(np.abs(tensions[:, j] - t_min) <= 1e-9 * (1.0 + abs(t_min))):
            label += f" = {t_min:g} N"  # on the lower limit throughout: the lines overlap there
        style = "-" if j < (m + 1) // 2 else (0, (5, 2.5))
        ax.plot(x, tensions[:, j], linestyle=style, color=colors[j % 10], lw=1.7, label=label)
    ax.axhline(t_min, color="0.5", lw=0.8, ls=":")
    ax.set_xlabel(xlabel)
    ax.set_ylabel("cable tension [N]")
    ax.set_title(title, fontsize=11)
    ax.set_xlim(x[0], x[-1])
    ax.grid(True, color="0.9", lw=0.6)
    ax.legend(ncol=1, fontsize=8.5, loc="center left", bbox_to_anchor=(1.01, 0.5), frameon=False, title="cable",
              title_fontsize=8.5)
    fig.text(0.01, 0.01, f"{note}; lower limit 1 N dotted. {verdict}", fontsize=7.5, color="0.3")
    fig.tight_layout(rect=(0, 0.04, 1, 1))
    fig.savefig(path)
    plt.close(fig)


def paper_figures(out_dir) -> dict:
    """Draws the paper's Figs. 9–11 and the comparison trajectories as PNG files in out_dir.

    Returns one entry per figure, keyed fig9, fig10, fig11, line_min_norm, line_centroid,
    line_max_margin, sweep_min_norm, sweep_centroid, sweep_max_margin; each a dict with
    file (name in out_dir), path, title, trajectory ("line" or "sweep"), method, samples, ok (every
    sample solved), continuous (bool, from the continuity diagnostics of ``solve_trajectory``),
    max_step [N] and max_step_at (its sample), max_score (the worst step against its neighbours'
    rate) and jumps (the samples flagged), summary (one line).
    """
    from .robot import Robot, model_path
    from .trajectory import solve_trajectory

    plt = _pyplot("the paper's figures")
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    robot = Robot.load(model_path("ouyang-shang-2016"))
    trajectories = paper_trajectories()
    results = {}
    for key, file, name, method, title in _FIGURES:
        tr = trajectories[name]
        res = solve_trajectory(robot, tr["positions"], tr["orientation"], tr["wrenches"], method=method)
        c = res.continuity
        verdict = ("continuous" if c.continuous else f"discontinuous at samples {list(map(int, c.jump_indices))}") + (
            f" (largest step {c.max_step:.3g} N)" if c.max_step_at >= 0 else "")
        where = "along x = y = z" if name == "line" else "wrench sweep"
        _draw_tensions(plt, tr["x"], res.tensions, tr["xlabel"], f"{title}, {where}", tr["note"], verdict,
                       out / file, float(robot.t_min.min()))
        results[key] = {
            "file": file,
            "path": str(out / file),
            "title": title,
            "trajectory": name,
            "method": method,
            "samples": len(res),
            "ok": bool(res.ok.all()),
            "continuous": bool(c.continuous),
            "max_step": c.max_step,
            "max_step_at": c.max_step_at,
            "max_score": c.max_score,
            "jumps": [int(i) for i in c.jump_indices],
            "summary": c.summary(),
        }
    return results


def plot_polygon(A, w, t_min, t_max, ax=None, *, cost=None, title=None):
    """Draws the feasible polygon of one pose (m = n + 2) with the methods' points marked.

    Marked: the LP optimum (ouyang-shang, for ``cost``, default the sum), the Theorem 1 point
    (feasible-center) with the bounding box it is the centre of, the centroid, the min-norm point
    and the max-margin point. Axes are the tensions of the two free cables.
    ax: a matplotlib Axes to draw into, a file path to save a PNG to, or None for a new figure.
    Returns the Axes, or the path when one was given (a file type of IMAGE_SUFFIXES).
    Free cables are labelled as in text, from 1 (``poly.free_cables`` holds 0-based indices).
    """
    from .polygon import PolygonKind, feasible_polygon
    from .solver import solve

    plt = _pyplot("plot_polygon")
    path = None
    if isinstance(ax, (str, os.PathLike)):
        path, ax = check_image_path(ax, "ax"), None
    if ax is None:
        fig, ax = plt.subplots(figsize=(8.0, 5.2), dpi=110)
    else:
        fig = ax.figure
    poly = feasible_polygon(A, w, t_min, t_max)
    f0, f1 = poly.free_cables
    ax.set_xlabel(f"$t_{{{f0 + 1}}}$ (free cable {f0 + 1}) [N]")
    ax.set_ylabel(f"$t_{{{f1 + 1}}}$ (free cable {f1 + 1}) [N]")
    ax.set_title(title or f"Feasible polygon: {poly.kind.name.lower()}, {len(poly.vertices_xy)} vertices", fontsize=11)
    if poly.kind == PolygonKind.EMPTY:
        ax.text(0.5, 0.5, "no feasible tensions" if f0 >= 0 else "rank(A) < n", transform=ax.transAxes,
                ha="center", va="center")
    else:
        V = poly.vertices_xy
        closed = np.vstack([V, V[:1]])
        if poly.kind == PolygonKind.POLYGON:
            ax.fill(V[:, 0], V[:, 1], color="#cfe3f3", zorder=1)
        ax.plot(closed[:, 0], closed[:, 1], "-", color="#2b6a99", lw=1.5, zorder=2, label="feasible set")
        ax.plot(V[:, 0], V[:, 1], "o", color="#2b6a99", ms=3.5, zorder=3)
        lo, hi = V.min(axis=0), V.max(axis=0)
        ax.add_patch(plt.Rectangle(lo, *(hi - lo), fill=False, ls="--", lw=0.9, ec="0.45", zorder=2,
                                   label="bounding box"))
        marks = [  # the LP optimum and min-norm often coincide: the second mark is smaller
            ("ouyang-shang", "LP optimum (min cᵀT)", "s", "#c0392b", 11),
            ("feasible-center", "Theorem 1 point", "D", "#7f7f7f", 8.5),
            ("centroid", "centroid", "o", "#27ae60", 9),
            ("min-norm", "min-norm (min ‖T‖²)", "^", "#8e44ad", 6.5),
            ("max-margin", "max-margin", "v", "#e67e22", 9.5),
        ]
        for method, label, marker, color, size in marks:
            r = solve(A, w, t_min, t_max, cost=cost if method == "ouyang-shang" else None, method=method,
                      prefer_free_cables=(f0, f1))
            if r.ok:
                ax.plot(r.tensions[f0], r.tensions[f1], marker, color=color, ms=size, mec="white", mew=0.8,
                        zorder=4, label=label)
        pad = 0.06 * max(float(np.max(hi - lo)), 1.0)
        ax.set_xlim(lo[0] - pad, hi[0] + pad)
        ax.set_ylim(lo[1] - pad, hi[1] + pad)
        ax.legend(fontsize=8, loc="upper left", bbox_to_anchor=(1.02, 1.0), frameon=False)
    ax.grid(True, color="0.92", lw=0.6)
    if path is not None:
        fig.tight_layout()
        fig.savefig(path)
        plt.close(fig)
        return path
    return ax


def tension_scale(t_lo: float, t_hi: float):
    """(forward, inverse, name): the colour scale of tensions from the limits t_lo … t_hi onto
    0 … 1. Logarithmic when t_lo > 0 and the limits are at least 20× apart, square root when t_lo
    is 0, linear otherwise: the tensions of a pose are often far below t_max and would all get
    one colour on a linear scale."""
    t_hi = t_hi if t_hi > t_lo else t_lo + 1.0
    if t_lo > 0 and t_hi / t_lo >= 20:
        a, b = np.log(t_lo), np.log(t_hi)
        return (lambda t: (np.log(np.maximum(t, t_lo)) - a) / (b - a)), (lambda s: np.exp(a + s * (b - a))), "log scale"
    span = t_hi - t_lo
    if t_lo == 0:
        return (lambda t: np.sqrt(np.clip(t, 0, None) / span)), (lambda s: span * np.square(s)), "square-root scale"
    return (lambda t: (t - t_lo) / span), (lambda s: t_lo + s * span), ""


def tension_ticks(t_lo: float, t_hi: float, forward) -> tuple[list[float], list[str]]:
    """Colour-bar ticks: the two limits (labelled t_min, t_max) and round values between them."""
    inner = [v for v in (1, 2, 5, 10, 20, 50, 100, 200, 500, 1000, 2000, 5000, 10000)
             if t_lo < v < t_hi and forward(v) - forward(t_lo) > 0.08 and forward(t_hi) - forward(v) > 0.08]
    if len(inner) > 5:
        inner = inner[::2]
    return [t_lo] + inner + [t_hi], [f"{t_lo:g} (t_min)"] + [f"{v:g}" for v in inner] + [f"{t_hi:g} (t_max)"]


def _pose_of(robot, pose):
    """(position (dim,), orientation as Robot.structure_matrix takes it) from a position or a
    (position, orientation) pair."""
    if isinstance(pose, tuple) and len(pose) == 2 and np.ndim(pose[0]) == 1:
        return np.asarray(pose[0], dtype=float), pose[1]
    return np.asarray(pose, dtype=float), None


def _box_edges(lower, upper):
    """The 12 edges of the box [lower, upper] as pairs of corners (3-D)."""
    corners = np.array([[(lower, upper)[b >> k & 1][k] for k in range(3)] for b in range(8)])
    return [(corners[a], corners[b]) for a in range(8) for b in range(a + 1, 8) if bin(a ^ b).count("1") == 1]


def plot_robot(robot, pose, tensions=None, *, wrench=None, ax=None, title=None, status=None):
    """Draws the robot at one pose: the frame anchors and their box, the platform, the cables and
    (given ``wrench``) the load on the platform as arrows.

    robot: a ``taut.Robot``. pose: the platform position (dim,), or (position, orientation) with
    the orientation as ``Robot.structure_matrix`` takes it (a rotation matrix, a planar angle).
    tensions: (m,) N, or None: the cables are then drawn thin and grey; with tensions each cable
    is coloured and sized by its tension on a colour bar that spans the robot's limits (marked), and
    a cable on a limit is dashed. wrench: (n,) the wrench w the cables supply; the load on the
    platform, −w, is drawn as a force arrow (and a moment arrow, right-hand rule) at the reference
    point, their lengths scaled to the frame, their magnitudes in the legend. status: a text for
    the title (e.g. "OPTIMAL"). Cables are labelled from 1 at their anchors, as in text.
    ax: a matplotlib Axes (3-D for a spatial or point3 robot), a file path to save to (a type of
    IMAGE_SUFFIXES), or None for a new figure. Returns the Axes, or the path when one was given.
    """
    plt = _pyplot("plot_robot")
    from matplotlib import cm, colors
    from matplotlib.lines import Line2D

    position, orientation = _pose_of(robot, pose)
    if position.shape != (robot.dim,):
        raise ValueError(f"pose: the position must have shape ({robot.dim},) for {robot.name}, got {position.shape}")
    R = robot._rotation(orientation, "pose orientation")
    m, dim = robot.n_cables, robot.dim
    space = dim == 3
    anchors = np.pad(robot.anchors, ((0, 0), (0, 3 - dim)))
    local = np.pad(robot.attachments, ((0, 0), (0, 3 - dim)))
    p3 = np.pad(position, (0, 3 - dim))
    points = p3 + local @ R.T  # the platform's cable exits, base frame
    if tensions is not None:
        tensions = np.asarray(tensions, dtype=float)
        if tensions.shape != (m,):
            raise ValueError(f"tensions must have shape ({m},) for {robot.name}, got {tensions.shape}")

    path = None
    if isinstance(ax, (str, os.PathLike)):
        path, ax = check_image_path(ax, "ax"), None
    if ax is None:
        fig = plt.figure(figsize=(8.6, 7.0) if space else (8.6, 6.4), dpi=110)
        ax = fig.add_subplot(projection="3d" if space else None)
    else:
        fig = ax.figure
    pick = slice(None) if space else slice(0, 2)

    def line(a, b, **kw):
        return ax.plot(*np.stack([a, b])[:, pick].T, **kw)

    # the frame: its anchors and the box they span
    lower, upper = anchors.min(axis=0), anchors.max(axis=0)
    if space:
        for a, b in _box_edges(lower, upper):
            line(a, b, color="0.82", lw=0.8, zorder=1)
    else:
        ax.add_patch(plt.Rectangle(lower[:2], *(upper - lower)[:2], fill=False, ec="0.82", lw=0.8))
    ax.scatter(*anchors[:, pick].T, s=30, c="k", marker="s", zorder=5, **({"depthshade": False} if space else {}))
    size = float(np.max(upper - lower)) or 1.0

    # the platform: the box of its attachments in its own frame, turned and moved to the pose
    lo_p, hi_p = local.min(axis=0), local.max(axis=0)
    if robot.kind in ("point2", "point3"):
        ax.scatter(*p3[pick], s=60, c="#444444", zorder=6)
    elif space:
        from mpl_toolkits.mplot3d.art3d import Poly3DCollection

        corner = lambda bits: p3 + R @ np.array([(lo_p, hi_p)[bits >> k & 1][k] for k in range(3)])
        faces = [[corner(b) for b in face] for face in
                 ([0, 1, 3, 2], [4, 5, 7, 6], [0, 1, 5, 4], [2, 3, 7, 6], [0, 2, 6, 4], [1, 3, 7, 5])]
        ax.add_collection3d(Poly3DCollection(faces, facecolor="#9fb7cc", edgecolor="#3d5a73", lw=0.8, alpha=0.55))
    else:
        outline = np.array([[lo_p[0], lo_p[1], 0], [hi_p[0], lo_p[1], 0], [hi_p[0], hi_p[1], 0], [lo_p[0], hi_p[1], 0]])
        ax.add_patch(plt.Polygon((p3 + outline @ R.T)[:, :2], fc="#9fb7cc", ec="#3d5a73", lw=0.8, alpha=0.8, zorder=4))

    # the cables
    t_lo, t_hi = float(robot.t_min.min()), float(robot.t_max.max())
    forward, inverse, scale = tension_scale(t_lo, t_hi)
    t_hi = float(inverse(1.0))
    norm = colors.FuncNorm((forward, inverse), t_lo, t_hi)
    cmap = plt.get_cmap("plasma_r")
    # each cable from its platform point to where it leaves the frame, and over its pulley's arc
    courses = cable_paths(robot, position, orientation) if robot.has_pulleys else [np.stack(e) for e in zip(points, anchors)]
    for i in range(m):
        course = courses[i][:, pick].T
        if tensions is None or not np.isfinite(tensions[i]):
            ax.plot(*course, color="0.55", lw=1.0, zorder=3)
            continue
        t = tensions[i]
        on_limit = min(abs(t - robot.t_min[i]), abs(t - robot.t_max[i])) <= 1e-9 * (1.0 + abs(t))
        share = float(np.clip(norm(t), 0.0, 1.0))
        ax.plot(*course, color=cmap(0.08 + 0.92 * share), lw=1.4 + 3.6 * share,
                ls=(0, (3, 1.5)) if on_limit else "-", zorder=3, solid_capstyle="round")
    offset = 0.035 * size
    for i in range(m):  # the label sits just outside the anchor, away from the frame's centre
        away = anchors[i] - (lower + upper) / 2
        away = away / (np.linalg.norm(away) or 1.0)
        ax.text(*(anchors[i] + offset * away)[pick], str(i + 1), fontsize=8, color="0.25", ha="center", va="center")

    handles = [Line2D([], [], ls="", marker="s", color="k", markersize=5, label="frame anchor, cable number (from 1)")]
    if tensions is not None:
        bar = fig.colorbar(cm.ScalarMappable(norm=norm, cmap=colors.ListedColormap(cmap(np.linspace(0.08, 1, 256)))),
                           ax=ax, shrink=0.62, pad=0.09 if space else 0.03)
        bar.set_label("cable tension [N]" + (f", {scale}" if scale else "") + "; width too, dashed on a limit")
        ticks, tick_labels = tension_ticks(t_lo, t_hi, forward)
        bar.set_ticks(ticks, labels=tick_labels)
        bar.minorticks_off()
        shown = tensions[np.isfinite(tensions)]
        if shown.size:  # the span of this pose's tensions, beside the bar
            bar.ax.plot([0.5, 0.5], [shown.min(), shown.max()], color="k", lw=3, solid_capstyle="butt")
            handles.append(Line2D([], [], color="k", lw=3, label=f"tensions {shown.min():.3g} … {shown.max():.3g} N "
                                                                  f"(bar on the colour scale)"))
    # the load on the platform, −w: force (and moment) arrows scaled to the frame
    if wrench is not None:
        w = np.asarray(wrench, dtype=float)
        force = np.pad(-w[:dim], (0, 3 - dim))
        moment = -w[dim:] if w.size > dim else np.zeros(0)
        if moment.size == 1:
            moment = np.array([0.0, 0.0, moment[0]])
        arrows = [("load force", force, "#1a7f37", "N"), ("load moment", moment, "#b35900", "N·m")]
        for label, vector, colour, unit in arrows:
            magnitude = float(np.linalg.norm(vector)) if vector.size else 0.0
            if magnitude == 0.0:
                continue
            shaft = 0.3 * size * vector / magnitude
            if space:  # the moment from the platform's top, so that it stands apart from the force
                base = p3 if label == "load force" else p3 + R @ np.array([0.0, 0.0, hi_p[2]])
                ax.quiver(*base, *shaft, color=colour, lw=2.4, arrow_length_ratio=0.18, zorder=7)
            elif label == "load force":
                ax.annotate("", xy=(p3 + shaft)[:2], xytext=p3[:2],
                            arrowprops=dict(arrowstyle="-|>", color=colour, lw=2.2), zorder=7)
            else:  # a planar moment about z: a curved arrow, anticlockwise when positive
                sign = np.sign(vector[2])
                ax.annotate("", xy=p3[:2] + 0.09 * size * np.array([-1, 0.4 * sign]), xytext=p3[:2] + 0.09 * size * np.array([1, 0.4 * sign]),
                            arrowprops=dict(arrowstyle="-|>", color=colour, lw=1.8, connectionstyle=f"arc3,rad={0.6 * sign}"))
            handles.append(Line2D([], [], color=colour, lw=2.2, label=f"{label} {magnitude:.3g} {unit} (−w)"))
    fig.legend(handles=handles, loc="lower left", fontsize=8, frameon=False, ncol=2)

    pad = 0.08 * size
    if space:
        ax.set_xlim(lower[0] - pad, upper[0] + pad)
        ax.set_ylim(lower[1] - pad, upper[1] + pad)
        ax.set_zlim(lower[2] - pad, upper[2] + pad)
        ax.set_box_aspect(np.maximum(upper - lower, 1e-9 * size) + 2 * pad)
        ax.set_zlabel("z [m]")
        ax.view_init(elev=22, azim=-58)
    else:
        ax.set_xlim(lower[0] - pad, upper[0] + pad)
        ax.set_ylim(lower[1] - pad, upper[1] + pad)
        ax.set_aspect("equal")
        ax.grid(True, color="0.93", lw=0.6)
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    where = ", ".join(f"{v:g}" for v in position)
    ax.set_title(title or f"{robot.name} at ({where}) m" + (f": {status}" if status else ""), fontsize=11)
    if path is not None:
        fig.savefig(path, bbox_inches="tight")
        plt.close(fig)
        return path
    return ax
