"""Figures of motions: the tensions and the wrench along a dynamic trajectory, and a point-to-point
motion run fast and slow against its quasi-static tensions (matplotlib, imported when drawing).

``point_to_point_figure(path)`` draws, for the paper's robot with its assumed inertia
(``ouyang-shang-2016-dynamic``) and IPAnema 1 (CASPR's inertia), the quintic rest-to-rest motion of
``POINT_TO_POINT_MOVES`` run in FAST and SLOW seconds: the min-norm tensions of the dynamic wrench
beside those of the quasi-static one (the weight alone, the motion ignored), and how far apart they
are for durations from 0.5 s to 16 s. Every term the motion adds to w (m·a_G, I·α, ω × I·ω) scales
as 1/duration², so the gap falls four-fold per doubling of the duration while no limit is reached.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

#: model → (start, end) pose vectors (x, y, z, α, β, γ), m and rad (Z-Y-X angles).
POINT_TO_POINT_MOVES = {
    "ouyang-shang-2016-dynamic": ([0.45, 0.45, 0.45, 0.03490658503988659, 0.05235987755982989, 0.017453292519943295],
                                  [0.55, 0.55, 0.55, 0.1, 0.05, 0.0]),
    "ipanema-1": ([-0.8, -0.5, 0.8, 0.0, 0.0, 0.0], [0.8, 0.5, 1.2, 0.05, 0.0, 0.0]),
}
FAST, SLOW = 1.0, 8.0  # s
DURATIONS = (0.5, 1.0, 2.0, 4.0, 8.0, 16.0)  # s, for the gap
SAMPLES = 201
METHOD = "min-norm"  # unique and continuous in w: the gap measures the wrench, not a choice among optima


def point_to_point(robot, duration: float, samples: int = SAMPLES):
    """The Motion of ``POINT_TO_POINT_MOVES[robot.name]`` in ``duration`` seconds, ``samples`` samples."""
    from .motion import Spline

    start, end = POINT_TO_POINT_MOVES[robot.name]
    spline = Spline.through(robot.kind, [0.0, duration], [start, end], "quintic")
    return spline.sample(np.linspace(0.0, duration, samples))


def tension_gaps(robot, durations=DURATIONS, samples: int = SAMPLES) -> np.ndarray:
    """max over samples and cables of |T_dynamic − T_quasi-static| [N] for each duration (NaN where a
    sample has no solution)."""
    from .trajectory import solve_trajectory

    gaps = []
    for duration in durations:
        motion = point_to_point(robot, duration, samples)
        dynamic = solve_trajectory(robot, motion, method=METHOD)
        static = solve_trajectory(robot, motion, wrenches="quasi-static", method=METHOD)
        ok = dynamic.ok.all() and static.ok.all()
        gaps.append(float(np.max(np.abs(dynamic.tensions - static.tensions))) if ok else float("nan"))
    return np.array(gaps)


def plot_motion(robot, motion, path, *, method: str = "auto", title: str | None = None) -> Path:
    """Tensions (top) and the wrench w the cables supply (bottom) along ``motion`` (a ``taut.Motion``),
    dynamic (solid) and quasi-static (dashed), against time; written to ``path`` (.png, .pdf, ...)."""
    from .figures import _pyplot, check_image_path
    from .trajectory import solve_trajectory

    path = check_image_path(path)
    plt = _pyplot("drawing a motion")
    dynamic = solve_trajectory(robot, motion, method=method)
    static = solve_trajectory(robot, motion, wrenches="quasi-static", method=method)
    w_dyn, w_static = motion.wrenches(robot), motion.wrenches(robot, dynamic=False)
    fig, (top, bottom) = plt.subplots(2, 1, figsize=(7.5, 6.4), dpi=110, sharex=True)
    colors = plt.get_cmap("tab10").colors
    t = motion.times
    for j in range(robot.n_cables):
        top.plot(t, dynamic.tensions[:, j], color=colors[j % 10], lw=1.5, label=f"$t_{{{j + 1}}}$")
        top.plot(t, static.tensions[:, j], color=colors[j % 10], lw=0.9, ls="--")
    top.set_ylabel("cable tension [N]")
    top.legend(ncol=1, fontsize=8, loc="center left", bbox_to_anchor=(1.01, 0.5), frameon=False)
    names = {6: ["$F_x$", "$F_y$", "$F_z$", "$M_x$", "$M_y$", "$M_z$"], 3: ["$F_x$", "$F_y$", "$M_z$"]}
    labels = names.get(robot.n_dof, [f"$w_{i + 1}$" for i in range(robot.n_dof)])
    if robot.kind == "point3":
        labels = ["$F_x$", "$F_y$", "$F_z$"]
    for i in range(robot.n_dof):
        bottom.plot(t, w_dyn[:, i], color=colors[i % 10], lw=1.5, label=labels[i])
        bottom.plot(t, w_static[:, i], color=colors[i % 10], lw=0.9, ls="--")
    bottom.set_ylabel("w [N, N·m]")
    bottom.set_xlabel("time [s]")
    bottom.legend(ncol=1, fontsize=8, loc="center left", bbox_to_anchor=(1.01, 0.5), frameon=False)
    for ax in (top, bottom):
        ax.grid(True, color="0.9", lw=0.6)
        ax.set_xlim(t[0], t[-1])
    top.set_title(title or f"{robot.name}: dynamic (solid) and quasi-static (dashed), method {dynamic.method}",
                  fontsize=10)
    fig.tight_layout()
    fig.savefig(path)
    plt.close(fig)
    return path


def point_to_point_figure(path) -> dict:
    """The README's figure (see the module docstring); returns {model: gaps per duration}."""
    from .figures import _pyplot, check_image_path
    from .robot import Robot, model_path
    from .trajectory import solve_trajectory

    path = check_image_path(path)
    plt = _pyplot("drawing the point-to-point figure")
    names = list(POINT_TO_POINT_MOVES)
    fig, axes = plt.subplots(len(names), 3, figsize=(12, 3.3 * len(names)), dpi=100,
                             gridspec_kw={"width_ratios": [1, 1, 0.8]})
    colors = plt.get_cmap("tab10").colors
    gaps = {}
    for row, name in enumerate(names):
        robot = Robot.load(model_path(name))
        for col, duration in enumerate((FAST, SLOW)):
            motion = point_to_point(robot, duration)
            dynamic = solve_trajectory(robot, motion, method=METHOD)
            static = solve_trajectory(robot, motion, wrenches="quasi-static", method=METHOD)
            ax = axes[row, col]
            s = motion.times / duration
            for j in range(robot.n_cables):
                ax.plot(s, dynamic.tensions[:, j], color=colors[j % 10], lw=1.4)
                ax.plot(s, static.tensions[:, j], color=colors[j % 10], lw=0.9, ls="--")
            ax.set_title(f"{name}, {duration:g} s: dynamic (solid), quasi-static (dashed)", fontsize=8.5)
            ax.set_xlabel("t / duration")
            ax.set_ylabel("tension [N]")
            ax.grid(True, color="0.9", lw=0.6)
            ax.set_xlim(0, 1)
        gaps[name] = tension_gaps(robot)
        ax = axes[row, 2]
        d = np.array(DURATIONS)
        ax.loglog(d, gaps[name], "o-", color="C3", lw=1.4, label="max |T − T_static|")
        ref = gaps[name][-1] * (d[-1] / d) ** 2
        ax.loglog(d, ref, color="0.5", lw=0.8, ls=":", label="∝ 1/duration²")
        ax.set_xlabel("duration [s]")
        ax.set_ylabel("gap [N]")
        ax.set_title("largest tension gap", fontsize=9)
        ax.grid(True, which="both", color="0.9", lw=0.6)
        ax.legend(fontsize=7.5, frameon=False)
    fig.text(0.01, 0.005, f"Quintic rest-to-rest motions (taut.dynamics_figures.POINT_TO_POINT_MOVES), {SAMPLES} samples, "
                          f"method {METHOD}; paper's robot: assumed 16.2 kg aluminium block; IPAnema 1: CASPR's 25 kg, "
                          f"14 kg·m².", fontsize=7, color="0.3")
    fig.tight_layout(rect=(0, 0.02, 1, 1))
    fig.savefig(path)
    plt.close(fig)
    return gaps
