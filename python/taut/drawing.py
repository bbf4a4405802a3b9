"""A robot at one pose, drawn with matplotlib: frame anchors, pulleys with the wound arc, tangent
points, cables and platform points; with pulleys, a second panel zooms onto one of them (a pulley
is centimetres on a frame of metres). ``taut robots --draw NAME`` draws a shipped model at its home
pose."""

from __future__ import annotations

import numpy as np

__all__ = ["draw_robot", "cable_paths"]


def _arc(center, entry, axis, radius, angle, count=60):
    """Points of a pulley's circle from the entry point F (φ = 0) through φ = angle, in travel order:
    C + ρ·(−cos φ·e + sin φ·v) with e = (C − F)/ρ."""
    e = (center - entry) / radius
    phi = np.linspace(0.0, angle, count)[:, None]
    return center + radius * (-np.cos(phi) * e + np.sin(phi) * axis)


def cable_paths(robot, position, orientation=None) -> list[np.ndarray]:
    """Each cable's course at one pose as a polyline (q, 3) in the base frame (z = 0 for a planar
    robot): from its platform attachment to where it leaves the frame (the anchor, or with a pulley
    the tangent point) and, with a pulley, on along the wound arc to the anchor F."""
    runs = robot.cable_runs(position, orientation)
    dim = robot.dim
    pad = (lambda a: np.pad(np.asarray(a, dtype=float), [(0, 0)] * (np.ndim(a) - 1) + [(0, 3 - dim)]))
    B = pad(np.asarray(position, dtype=float)) + pad(robot.attachments) @ robot._rotation(orientation).T
    P, C, F = pad(runs.exit_points), pad(runs.centers), pad(robot.anchors)
    paths = []
    for i, pulley in enumerate(robot.pulleys or [None] * robot.n_cables):
        if pulley is None:
            paths.append(np.stack([B[i], F[i]]))
        else:
            arc = _arc(C[i], F[i], pad(np.array(pulley["axis"])), pulley["radius"], runs.wrap_angles[i])
            paths.append(np.vstack([B[i], P[i], arc[::-1]]))
    return paths


def draw_robot(robot, position, orientation=None, path=None, *, close_up: int | None = None, title=None):
    """Draws the robot at (position, orientation) and returns the matplotlib figure (written to
    ``path`` as PNG when given). close_up: the cable whose pulley the second panel shows (default:
    the first with a pulley; no second panel without pulleys)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    runs = robot.cable_runs(position, orientation)
    dim, m = robot.dim, robot.n_cables
    pad = (lambda a: np.pad(np.asarray(a, dtype=float), [(0, 0)] * (np.ndim(a) - 1) + [(0, 3 - dim)]))
    R = np.eye(3) if orientation is None or robot.kind != "spatial" else np.asarray(orientation)
    if robot.kind == "planar":
        c, s = np.cos(orientation or 0.0), np.sin(orientation or 0.0)
        R = np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])
    B = pad(position) + pad(robot.attachments) @ R.T
    P, C, F = pad(runs.exit_points), pad(runs.centers), pad(robot.anchors)
    pulleys = robot.pulleys or [None] * m
    with_pulley = [i for i in range(m) if pulleys[i] is not None]
    if close_up is None and with_pulley:
        close_up = with_pulley[0]
    panels = 2 if close_up is not None else 1
    space = dim == 3
    fig = plt.figure(figsize=(6.5 * panels, 6))
    for panel in range(panels):
        ax = fig.add_subplot(1, panels, panel + 1, projection="3d" if space else None)
        cables = range(m) if panel == 0 else [close_up]
        for i in cables:
            line = np.array([P[i], B[i]])
            if panel == 1:  # the first few pulley radii of the free cable
                line[1] = P[i] + 3 * pulleys[i]["radius"] * (B[i] - P[i]) / np.linalg.norm(B[i] - P[i])
            ax.plot(*line[:, :dim].T, color="C0", lw=1.2)
            if pulleys[i] is not None:
                axis = pad(np.array(pulleys[i]["axis"]))
                radius = pulleys[i]["radius"]
                circle = _arc(C[i], F[i], axis, radius, 2 * np.pi)
                wound = _arc(C[i], F[i], axis, radius, runs.wrap_angles[i])
                ax.plot(*circle[:, :dim].T, color="0.6", lw=0.8)
                ax.plot(*wound[:, :dim].T, color="C0", lw=2.0)
                ax.scatter(*P[i, :dim], color="C3", s=18, zorder=4)
                if panel == 1:
                    incoming = np.array([F[i] - 2 * radius * axis, F[i]])
                    ax.plot(*incoming[:, :dim].T, color="C0", lw=1.2, ls="--")
            ax.scatter(*F[i, :dim], color="k", marker="s", s=20, zorder=3)
        if panel == 0:
            ax.scatter(*B[:, :dim].T, color="C2", s=14, zorder=3)
            ax.set_title(title or f"{robot.name} at {np.round(np.asarray(position, float), 3).tolist()} m")
        else:
            radius = pulleys[close_up]["radius"]
            centre = C[close_up]
            lim = [(centre[k] - 2.2 * radius, centre[k] + 2.2 * radius) for k in range(dim)]
            ax.set_xlim(*lim[0])
            ax.set_ylim(*lim[1])
            if space:
                ax.set_zlim(*lim[2])
                ax.set_box_aspect((1, 1, 1))
                # look along the normal of the pulley plane, so the circle shows as a circle
                axis = pad(np.array(pulleys[close_up]["axis"]))
                normal = np.cross((C[close_up] - F[close_up]) / radius, axis)
                ax.view_init(elev=float(np.degrees(np.arcsin(np.clip(normal[2], -1, 1)))),
                             azim=float(np.degrees(np.arctan2(normal[1], normal[0]))))
            ax.set_title(f"cable {close_up + 1}: pulley r = {radius:g} m, wrap {np.degrees(runs.wrap_angles[close_up]):.1f}°, "
                         f"swivel {np.degrees(runs.swivel_angles[close_up]):.1f}°", fontsize=9)
        ax.set_xlabel("x [m]")
        ax.set_ylabel("y [m]")
        if space:
            ax.set_zlabel("z [m]")
        else:
            ax.set_aspect("equal")
    fig.tight_layout()
    if path is not None:
        fig.savefig(path, dpi=110)
        plt.close(fig)
    return fig
