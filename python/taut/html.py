"""Interactive views as one self-contained HTML file (plotly; no server, nothing fetched).

``trajectory_html(robot, positions, orientations, result, path)`` writes a page with the robot in
3-D (2-D for planar and point2 robots) moving along the trajectory under a time slider and a play
button, its cables coloured by tension on the scale of ``taut.figures.plot_robot`` (the robot's
limits at the ends of the colour bar), and beside it the tension of every cable against the
sample, with a marker at the sample shown. Cables are numbered from 1, samples from 0, as in the
trajectory CSV. ``workspace_html(result, path)`` writes the z slices of a workspace sweep under a
slider, coloured by margin. Needs plotly: ``pip install '.[html]'``.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from ._extras import require
from .drawing import cable_paths
from .figures import tension_scale, tension_ticks

#: At most this many animation frames; a longer trajectory shows every k-th sample in the 3-D view
#: (the tension plot keeps every sample).
MAX_FRAMES = 300


def _platform_outline(robot, position3, R) -> np.ndarray:
    """(k, 3) a closed path along the edges of the box of the platform's attachments, at the pose
    (one point for a point mass); NaN rows break the path between edges."""
    local = np.pad(robot.attachments, ((0, 0), (0, 3 - robot.dim)))
    lo, hi = local.min(axis=0), local.max(axis=0)
    if robot.kind in ("point2", "point3"):
        return position3.reshape(1, 3)
    corners = np.array([[(lo, hi)[b >> k & 1][k] for k in range(3)] for b in range(8)])
    if robot.dim == 2:
        path = corners[[0, 1, 3, 2, 0]]
    else:
        edges = [(a, b) for a in range(8) for b in range(a + 1, 8) if bin(a ^ b).count("1") == 1]
        path = np.concatenate([np.vstack([corners[a], corners[b], [np.nan] * 3]) for a, b in edges])
    return position3 + path @ R.T


def trajectory_html(robot, positions, orientations, result, path, *, x=None, xlabel: str = "sample",
                    title: str | None = None) -> Path:
    """Writes the interactive view of a solved trajectory to ``path`` (.html) and returns it.

    robot: the ``taut.Robot``. positions, orientations: as given to ``taut.solve_trajectory``.
    result: its ``TrajectoryResult``. x: (k,) the abscissa of the tension plot (default the sample
    number), xlabel its label. Samples that failed are drawn with grey cables and leave a gap in
    the tension plot.
    """
    require("plotly", "trajectory_html")
    import plotly.colors as pcolors
    import plotly.graph_objects as go
    from plotly.subplots import make_subplots

    path = Path(path)
    if path.suffix.lower() not in (".html", ".htm"):
        raise ValueError(f"path {str(path)!r}: the file name must end in .html")
    positions = np.asarray(positions, dtype=float)
    k, m, dim = len(result), robot.n_cables, robot.dim
    if positions.shape != (k, dim):
        raise ValueError(f"positions must have shape ({k}, {dim}) for {robot.name} and the {k} samples of result, "
                         f"got {positions.shape}")
    rotations = robot._rotations(orientations, k)
    x = np.arange(k) if x is None else np.asarray(x, dtype=float)
    if x.shape != (k,):
        raise ValueError(f"x must have shape ({k},), got {x.shape}")
    tensions = np.where(result.ok[:, None], result.tensions, np.nan)
    space = dim == 3
    anchors = np.pad(robot.anchors, ((0, 0), (0, 3 - dim)))
    local = np.pad(robot.attachments, ((0, 0), (0, 3 - dim)))
    p3 = np.pad(positions, ((0, 0), (0, 3 - dim)))
    t_lo, t_hi = float(robot.t_min.min()), float(robot.t_max.max())
    forward, inverse, scale = tension_scale(t_lo, t_hi)
    t_hi = float(inverse(1.0))
    colorscale = "Plasma_r"

    def colour(t):
        if not np.isfinite(t):
            return "rgb(160, 160, 160)"
        return pcolors.sample_colorscale(colorscale, [float(np.clip(0.08 + 0.92 * forward(t), 0, 1))])[0]

    def width(t):
        return 2.0 if not np.isfinite(t) else 2.5 + 6.0 * float(np.clip(forward(t), 0, 1))

    def xyz(points):
        pts = np.atleast_2d(points)
        return dict(x=pts[:, 0], y=pts[:, 1], z=pts[:, 2]) if space else dict(x=pts[:, 0], y=pts[:, 1])

    Scatter = go.Scatter3d if space else go.Scatter

    def courses(s):  # each cable from its platform point to the frame, over its pulley's arc
        if not robot.has_pulleys:
            return [np.stack(ends) for ends in zip(p3[s] + local @ rotations[s].T, anchors)]
        angle = {"spatial": rotations[s], "planar": float(np.arctan2(rotations[s][1, 0], rotations[s][0, 0]))}
        return cable_paths(robot, positions[s], angle.get(robot.kind))

    def cable_traces(s):
        course = courses(s)
        return [Scatter(**xyz(course[i]), mode="lines", showlegend=False,
                        line=dict(color=colour(tensions[s, i]), width=width(tensions[s, i])),
                        hovertext=f"cable {i + 1}: " + (f"{tensions[s, i]:.4g} N" if np.isfinite(tensions[s, i]) else "no solution"),
                        hoverinfo="text")
                for i in range(m)]

    def platform_trace(s):
        outline = _platform_outline(robot, p3[s], rotations[s])
        if len(outline) == 1:
            return Scatter(**xyz(outline), mode="markers", marker=dict(size=7, color="#3d5a73"), showlegend=False,
                           hoverinfo="skip")
        return Scatter(**xyz(outline), mode="lines", line=dict(color="#3d5a73", width=4), showlegend=False,
                       hoverinfo="skip", connectgaps=False)

    def marker_trace(s):
        return go.Scatter(x=[x[s], x[s]], y=[t_lo, np.nanmax(tensions) if np.isfinite(tensions).any() else t_hi],
                          mode="lines", line=dict(color="black", width=1.5, dash="dot"), showlegend=False,
                          hoverinfo="skip")

    fig = make_subplots(rows=1, cols=2, column_widths=[0.55, 0.45], horizontal_spacing=0.15,
                        specs=[[{"type": "scene" if space else "xy"}, {"type": "xy"}]],
                        subplot_titles=("the robot at the sample", "cable tensions [N]"))
    # the traces that move, first, so that every frame replaces the same indices
    for trace in cable_traces(0):
        fig.add_trace(trace, row=1, col=1)
    fig.add_trace(platform_trace(0), row=1, col=1)
    fig.add_trace(marker_trace(0), row=1, col=2)
    moving = list(range(m + 2))
    # the traces that stay: anchors with their numbers, the platform's path, the colour bar, the curves
    fig.add_trace(Scatter(**xyz(anchors), mode="markers+text", text=[str(i + 1) for i in range(m)],
                          textposition="top center", marker=dict(size=5 if space else 9, color="black", symbol="square"),
                          name="frame anchors (cable numbers)", hoverinfo="text",
                          hovertext=[f"anchor of cable {i + 1}" for i in range(m)]), row=1, col=1)
    fig.add_trace(Scatter(**xyz(p3), mode="lines", line=dict(color="#8aa4bb", width=2, dash="dash"),
                          name="platform path", hoverinfo="skip"), row=1, col=1)
    ticks, labels = tension_ticks(t_lo, t_hi, forward)
    fig.add_trace(Scatter(**xyz(anchors[:1]), mode="markers", showlegend=False, hoverinfo="skip",
                          marker=dict(size=0.1, opacity=0, color=[0.0], cmin=0.0, cmax=1.0,
                                      colorscale=[[s, pcolors.sample_colorscale(colorscale, [0.08 + 0.92 * s])[0]]
                                                  for s in np.linspace(0, 1, 11)],
                                      colorbar=dict(title=dict(text="tension [N]" + (f"<br>{scale}" if scale else ""),
                                                               side="top"),
                                                    tickvals=[float(forward(t)) for t in ticks], ticktext=labels,
                                                    x=0.49, xanchor="left", thickness=14, len=0.8))), row=1, col=1)
    palette = pcolors.qualitative.D3
    for i in range(m):
        fig.add_trace(go.Scatter(x=x, y=tensions[:, i], mode="lines", name=f"cable {i + 1}",
                                 line=dict(color=palette[i % len(palette)], width=1.8,
                                           dash="solid" if i < (m + 1) // 2 else "dash")), row=1, col=2)
    fig.add_hline(y=t_lo, line=dict(color="grey", width=1, dash="dot"), row=1, col=2)

    shown = np.unique(np.linspace(0, k - 1, min(k, MAX_FRAMES)).round().astype(int))
    frames = [go.Frame(name=str(s), traces=moving, data=cable_traces(s) + [platform_trace(s), marker_trace(s)])
              for s in shown]
    fig.frames = frames
    steps = [dict(method="animate", label=f"{x[s]:.4g}",
                  args=[[str(s)], dict(mode="immediate", frame=dict(duration=0, redraw=True), transition=dict(duration=0))])
             for s in shown]
    fig.update_layout(
        title=dict(text=title or f"{robot.name}: {k} samples, method {result.method} · {result.continuity.summary()}",
                   font=dict(size=13)),
        sliders=[dict(active=0, steps=steps, x=0.0, len=0.55, y=0.0, currentvalue=dict(prefix=f"{xlabel}: "),
                      pad=dict(t=30))],
        updatemenus=[dict(type="buttons", direction="left", x=0.0, y=-0.02, xanchor="right", yanchor="top",
                          buttons=[dict(label="▶", method="animate",
                                        args=[None, dict(frame=dict(duration=60, redraw=True), fromcurrent=True)]),
                                   dict(label="❚❚", method="animate",
                                        args=[[None], dict(mode="immediate", frame=dict(duration=0, redraw=False))])])],
        legend=dict(x=1.02, y=1.0), height=640, margin=dict(l=30, r=30, t=80, b=90),
    )
    lower, upper = anchors.min(axis=0), anchors.max(axis=0)
    pad = 0.08 * float(np.max(upper - lower) or 1.0)
    if space:
        extent = upper - lower + 2 * pad
        fig.update_scenes(xaxis=dict(range=[lower[0] - pad, upper[0] + pad], title="x [m]"),
                          yaxis=dict(range=[lower[1] - pad, upper[1] + pad], title="y [m]"),
                          zaxis=dict(range=[lower[2] - pad, upper[2] + pad], title="z [m]"),
                          aspectmode="manual", aspectratio=dict(zip("xyz", extent / extent.max())),
                          camera=dict(eye=dict(x=1.55, y=-1.65, z=0.85)))
    else:
        fig.update_xaxes(range=[lower[0] - pad, upper[0] + pad], title="x [m]", row=1, col=1)
        fig.update_yaxes(range=[lower[1] - pad, upper[1] + pad], title="y [m]", scaleanchor="x", row=1, col=1)
    fig.update_xaxes(title=xlabel, row=1, col=2)
    fig.write_html(path, include_plotlyjs=True, full_html=True, auto_play=False)
    return path


def workspace_html(result, path, *, robot=None, title: str | None = None) -> Path:
    """Writes the interactive view of a workspace sweep on a grid to ``path`` (.html): one z slice
    at a time under a slider (a 2-D grid is its one slice), each position coloured by its margin
    (N; the max-margin value, ≥ 0 where wrench-feasible) when the sweep computed it, else by
    feasibility; infeasible positions are grey. ``robot`` adds the frame anchors of the slice's
    plane. Needs plotly: ``pip install '.[html]'``.
    """
    require("plotly", "workspace_html")
    import plotly.graph_objects as go

    path = Path(path)
    if path.suffix.lower() not in (".html", ".htm"):
        raise ValueError(f"path {str(path)!r}: the file name must end in .html")
    grid = result.grid
    if grid is None:
        raise ValueError("workspace_html draws a sweep on a Grid; these positions were given as an array")
    from .workspace import _panels

    (a, b, c), panel = _panels(grid)  # x, y at each z; a flat grid on its two axes with extent (x, z)
    names = ["xyz"[i] for i in (a, b, c)]
    feasible = panel(result.feasible)
    by_margin = result.margin is not None
    values = np.where(feasible, panel(result.margin), np.nan) if by_margin else np.where(feasible, 1.0, np.nan)
    xs, ys, zs = (grid.axes[i] if i < len(grid.axes) else np.zeros(1) for i in (a, b, c))
    finite = values[np.isfinite(values)]
    vmin, vmax = (float(finite.min()), float(finite.max())) if finite.size else (0.0, 1.0)
    if vmax <= vmin:
        vmax = vmin + 1.0

    def layers(level):
        infeasible = np.where(feasible[:, :, level], np.nan, 0.0).T
        share = 100.0 * feasible[:, :, level].mean()
        return [go.Heatmap(x=xs, y=ys, z=infeasible, colorscale=[[0, "#d9d9d9"], [1, "#d9d9d9"]], showscale=False,
                           hoverinfo="skip"),
                go.Heatmap(x=xs, y=ys, z=values[:, :, level].T, zmin=vmin, zmax=vmax, colorscale="Viridis",
                           showscale=by_margin, colorbar=dict(title=dict(text="margin [N]", side="top")),
                           hovertemplate=f"{names[0]} %{{x:.4g}} m, {names[1]} %{{y:.4g}} m"
                                         + (": margin %{z:.4g} N" if by_margin else "")
                                         + f"<extra>{names[2]} = {zs[level]:.4g} m, {share:.0f} % feasible</extra>")]

    levels = list(range(len(zs)))
    start = int(np.argmax(feasible.reshape(-1, len(zs)).sum(axis=0)))  # the slice with the most feasible positions
    fig = go.Figure(data=layers(start))
    if robot is not None:
        anchors = np.asarray(robot.anchors)
        fig.add_trace(go.Scatter(x=anchors[:, a], y=anchors[:, b], mode="markers+text", name="frame anchors",
                                 text=[str(i + 1) for i in range(len(anchors))], textposition="top center",
                                 marker=dict(symbol="square", size=9, color="black")))
    fig.frames = [go.Frame(name=str(level), traces=[0, 1], data=layers(level)) for level in levels]
    steps = [dict(method="animate", label=f"{zs[level]:.4g}",
                  args=[[str(level)], dict(mode="immediate", frame=dict(duration=0, redraw=True), transition=dict(duration=0))])
             for level in levels]
    colour = "margin (grey: not wrench-feasible)" if by_margin else "wrench-feasible positions (grey: not)"
    fig.update_layout(
        title=dict(text=title or f"{result.robot_name or 'robot'}: wrench-feasible {100 * result.fraction:.1f} % of "
                                 f"{len(result):,} positions; colour: {colour}", font=dict(size=13)),
        sliders=[dict(active=start, steps=steps, currentvalue=dict(prefix=f"{names[2]} [m]: "), pad=dict(t=40))]
        if len(zs) > 1 else [],
        xaxis=dict(title=f"{names[0]} [m]"), yaxis=dict(title=f"{names[1]} [m]", scaleanchor="x"), height=720,
        legend=dict(x=0.0, y=1.08, orientation="h"),
    )
    fig.write_html(path, include_plotlyjs=True, full_html=True, auto_play=False)
    return path
