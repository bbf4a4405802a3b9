"""Tensions along a trajectory, and whether they are continuous.

``solve_trajectory(robot, positions, orientations, wrenches, method=...)`` solves k samples in order
(the loop runs in C++, see ``include/taut/trajectory.hpp``): each sample keeps the previous one's
free cables while they stay well conditioned (so the plane coordinates of r = 2 methods do not
change without reason), warm-starts the QP of min-norm for r ≠ 2, and with ``max_rate`` keeps each
step within T_prev ± max_rate when it can. ``solve_sequence`` does the same from structure matrices.
With ``on_infeasible="relax"`` or ``"hold"`` a sample without a solution gets the answer of
``taut.Solver`` (status RELAXED or HELD, ``wrench_error`` = A·T − w); relaxed tensions enter and
leave an infeasible stretch without a jump (include/taut/trajectory.hpp says why, and where the
ℓ₁ problem itself must jump: where the DOFs that absorb the error change).

Continuity (``Continuity``). For consecutive samples s − 1, s that both succeeded:

* the step is ΔT_s = max_j |T_s,j − T_{s−1},j| [N];
* the change of the data is δ_s = ‖w_s − w_{s−1}‖∞ + τ · ‖A_s − A_{s−1}‖∞ [N], with ‖·‖∞ of a
  matrix its largest row sum of absolute values and τ the median over the samples of ‖T_s‖∞:
  to first order a solution moves by A⁺(Δw − ΔA·T), so δ_s is the size of that cause in newtons;
* the rate ρ_s = ΔT_s / δ_s (tension change per unit of data change);
* the local typical rate ρ̃_s = the median of ρ over the judged steps s' ≠ s with |s' − s| ≤ 3
  (up to six neighbours, fewer at the ends), and the score ρ_s / ρ̃_s.

A step is a jump (``jumps[s]``) when its score exceeds jump_factor (default 3) and ΔT_s > 1e-9·(1 + τ)
(rounding is no jump). A step whose data did not change (δ_s = 0) is a jump as soon as it moves by
more than rounding. The trajectory is ``continuous`` when no step is a jump. Steps next to a failed
sample, and steps without a neighbour to compare with, are not judged (NaN score).

Why local: along a smooth trajectory ρ drifts (the paper's LP optimum along x = y = z speeds up
2.3-fold), so no single typical rate fits the whole of it, but next to each step it changes little.
Where a smooth solution has a kink (a cable reaches or leaves a limit) the step lies between the
rates on its two sides and scores below 2 against a centred window; a jump adds a change that does
not shrink with the sampling, and scores (jump + normal step) / normal step.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from . import _core
from ._checks import NON_NEGATIVE, limit, limits, real_array, real_scalar
from ._text import status_summary
from .realtime import _on_infeasible_options
from .solver import Status, _cost, _method, _objective_options, _preferred_free_cables, _settings, _sizes

DEFAULT_JUMP_FACTOR = 3.0
NEIGHBOURS = 3  # steps on each side that make the local typical rate


@dataclass(frozen=True)
class Continuity:
    """How the tensions of a trajectory change from sample to sample (see the module docstring).

    Arrays have one entry per sample s (the step from s − 1 to s); entry 0 and steps next to a
    failed sample are NaN (``jumps`` False).
    """

    steps: np.ndarray          # (k,) ΔT_s [N]
    data_steps: np.ndarray     # (k,) δ_s [N]
    rates: np.ndarray          # (k,) ρ_s = ΔT_s / δ_s
    scores: np.ndarray         # (k,) ρ_s / ρ̃_s, the step against its neighbours
    jumps: np.ndarray          # (k,) bool
    jump_factor: float
    max_step: float            # the largest ΔT_s [N], NaN when there is no step
    max_step_at: int           # its sample s (the step from s − 1 to s), −1 when there is none
    max_score: float           # the largest score, NaN when no step was judged
    max_score_at: int

    @property
    def continuous(self) -> bool:
        return not bool(self.jumps.any())

    @property
    def jump_indices(self) -> np.ndarray:
        return np.flatnonzero(self.jumps)

    @property
    def judged(self) -> bool:
        """Whether any step was compared with its neighbours: False when fewer than two consecutive
        samples succeeded, and then ``continuous`` says nothing."""
        return self.max_step_at >= 0

    def __repr__(self) -> str:
        return f"Continuity({self.summary()}; {len(self.steps)} samples, jump_factor {self.jump_factor:g})"

    def summary(self) -> str:
        """One line: continuous or not, the largest step and where, the worst score."""
        if self.max_step_at < 0:
            return "no consecutive successful samples: continuity not judged"
        if self.continuous:
            head = "continuous"
        else:
            head = f"DISCONTINUOUS: {int(self.jumps.sum())} jump(s) at samples {_list(self.jump_indices)}"
        text = f"{head}; largest step {self.max_step:.4g} N at sample {self.max_step_at}"
        if self.max_score_at >= 0:
            text += f"; worst step {self.max_score:.2f}× its neighbours' rate at sample {self.max_score_at}"
        return text


def _list(indices, limit: int = 8) -> str:
    shown = ", ".join(str(int(i)) for i in indices[:limit])
    return shown + (", …" if len(indices) > limit else "")


@dataclass(frozen=True)
class TrajectoryResult:
    """The answers along a trajectory of k samples; ``status`` holds the integer codes of ``Status``."""

    status: np.ndarray          # (k,) int32
    tensions: np.ndarray        # (k, m), NaN rows where not ok
    free_cables: np.ndarray     # (k, 2) the plane's cables for r = 2 methods, −1 otherwise
    margin: np.ndarray          # (k,) smallest distance to a limit [N] (max-margin: s*, also when < 0)
    rate_exceeded: np.ndarray   # (k,) bool: max_rate could not be kept at this sample (solved without it;
                                # RELAXED and HELD: their step exceeds it)
    method: str
    continuity: Continuity
    wrench_error: np.ndarray | None = None  # (k, n) A·T − w at RELAXED and HELD samples, NaN elsewhere

    @property
    def ok(self) -> np.ndarray:
        return self.status >= 0

    @property
    def continuous(self) -> bool:
        return self.continuity.continuous

    def __len__(self) -> int:
        return len(self.status)

    def __repr__(self) -> str:
        return (f"TrajectoryResult({len(self)} samples × {self.tensions.shape[1]} cables, method {self.method!r}, "
                f"{status_summary(self.status)}; {self.continuity.summary()})")



def continuity(A, w, tensions, ok=None, jump_factor: float = DEFAULT_JUMP_FACTOR) -> Continuity:
    """The continuity diagnostics of tensions (k, m) solved for A (k, n, m) and w (k, n).

    ok: (k,) bool, the samples that succeeded (default: the rows without NaN).
    """
    A = np.asarray(A, dtype=float)
    w = np.asarray(w, dtype=float)
    T = np.asarray(tensions, dtype=float)
    k = T.shape[0]
    ok = np.all(np.isfinite(T), axis=1) if ok is None else np.asarray(ok, dtype=bool)
    jump_factor = real_scalar("jump_factor", jump_factor)
    if not jump_factor > 1.0:
        raise ValueError(f"jump_factor must be greater than 1, got {jump_factor}")
    steps, data_steps, rates, scores = (np.full(k, np.nan) for _ in range(4))
    jumps = np.zeros(k, dtype=bool)
    valid = np.zeros(k, dtype=bool)
    valid[1:] = ok[1:] & ok[:-1]
    if not valid.any():
        return Continuity(steps, data_steps, rates, scores, jumps, jump_factor, float("nan"), -1, float("nan"), -1)
    tau = float(np.median(np.max(np.abs(T[ok]), axis=1)))
    s = np.flatnonzero(valid)
    steps[s] = np.max(np.abs(T[s] - T[s - 1]), axis=1)
    dA = np.max(np.sum(np.abs(A[s] - A[s - 1]), axis=2), axis=1)
    dw = np.max(np.abs(w[s] - w[s - 1]), axis=1)
    data_steps[s] = dw + tau * dA
    moved = s[data_steps[s] > 0]
    rates[moved] = steps[moved] / data_steps[moved]
    floor = 1e-9 * (1.0 + tau)
    for i in s:
        if data_steps[i] == 0.0:
            jumps[i] = steps[i] > floor
            continue
        window = rates[max(0, i - NEIGHBOURS): i + NEIGHBOURS + 1]
        neighbours = np.delete(window, i - max(0, i - NEIGHBOURS))
        neighbours = neighbours[np.isfinite(neighbours)]
        if neighbours.size == 0:
            continue
        typical = float(np.median(neighbours))
        if typical > 0.0:
            scores[i] = rates[i] / typical
            jumps[i] = scores[i] > jump_factor and steps[i] > floor
        else:  # the neighbours did not move at all
            scores[i] = np.inf if steps[i] > floor else 0.0
            jumps[i] = steps[i] > floor
    at = int(s[np.argmax(steps[s])])
    judged = np.flatnonzero(~np.isnan(scores))
    score_at = int(judged[np.argmax(scores[judged])]) if judged.size else -1
    return Continuity(steps, data_steps, rates, scores, jumps, jump_factor, float(steps[at]), at,
                      float(scores[score_at]) if score_at >= 0 else float("nan"), score_at)


def _sample_limits(t_min, t_max, k: int, m: int):
    """The limits as the core takes them: (m,) each, or (k·m,) each for per-sample rows; each
    checked as taut.solve checks its limits (finite, non-negative, t_min ≤ t_max), named by
    argument, sample and cable."""
    if np.ndim(t_min) != 2 and np.ndim(t_max) != 2:
        return limits(t_min, t_max, m)
    rows = []
    for name, value in (("t_min", t_min), ("t_max", t_max)):
        arr = real_array(name, value)
        if arr.shape not in ((), (m,), (k, m)):
            raise ValueError(f"{name} must be a scalar, ({m},) or ({k}, {m}) (a row per sample), got shape {arr.shape}")
        if arr.ndim < 2:  # one row for every sample, checked as taut.solve checks it
            arr = np.broadcast_to(limit(name, arr, m), (k, m))
        else:
            negative = np.argwhere(arr < 0.0)
            if negative.size:
                s, j = (int(x) for x in negative[0])
                raise ValueError(f"{name}[{s}, {j}] = {float(arr[s, j])!r}: {NON_NEGATIVE}")
        rows.append(np.ascontiguousarray(arr))
    lo, hi = rows
    bad = np.argwhere(lo > hi)
    if bad.size:
        s, j = (int(x) for x in bad[0])
        raise ValueError(f"t_min[{s}, {j}] = {lo[s, j]} is greater than t_max[{s}, {j}] = {hi[s, j]}")
    return lo.ravel(), hi.ravel()


def solve_sequence(A, w, t_min, t_max, method: str = "auto", *, cost=None, weights=None, t_ref=None,
                   max_rate=None, prefer_free_cables=None, jump_factor: float = DEFAULT_JUMP_FACTOR,
                   settings=None, on_infeasible: str = "fail", wrench_weights=None) -> TrajectoryResult:
    """``solve_trajectory`` from the structure matrices: k samples solved in order.

    A: (k, n, m). w: (k, n), or (n,) for every sample. t_min, t_max: scalars or (m,) for every
    sample, or (k, m): a row per sample (e.g. ``taut.sag_min_tensions`` along the trajectory).
    cost: (m,) or None. weights: min-norm only, scalar or (m,). t_ref: min-norm only, (m,) for every
    sample or (k, m). max_rate: None or N per sample (> 0). prefer_free_cables: the first sample's
    free cables (r = 2), None for taut's choice; later samples keep the previous sample's.
    settings: a ``taut.Settings``, None for the defaults. on_infeasible ("fail", "relax", "hold") and
    wrench_weights ((n,) > 0): as ``taut.Solver``, for the samples whose own limits have no solution.
    """
    A = real_array("A", A, ndim=3)
    k = A.shape[0]
    n, m = _sizes(A)
    w = real_array("w", w)
    if w.shape == (n,):
        w = np.ascontiguousarray(np.broadcast_to(w, (k, n)))
    elif w.shape != (k, n):
        raise ValueError(f"w must have shape ({k}, {n}) or ({n},) to match A of shape {A.shape}, got {w.shape}")
    lo, hi = _sample_limits(t_min, t_max, k, m)
    c = _cost(cost, m)
    chosen = _method(method, n, m)
    ref_rows = None
    if t_ref is not None and np.ndim(t_ref) == 2:
        ref_rows = real_array("t_ref", t_ref, shape=(k, m))
        d, _ = _objective_options(method, chosen, weights, ref_rows[0] if k else np.zeros(m), m)
    else:
        d, ref = _objective_options(method, chosen, weights, t_ref, m)
        ref_rows = ref.reshape(1, m) if ref.size else np.empty((0, m))
    if max_rate is None:
        rate = float("inf")
    else:
        rate = real_scalar("max_rate", max_rate)
        if not rate > 0:
            raise ValueError(f"max_rate must be positive (N per sample), got {rate}")
    first = _preferred_free_cables(prefer_free_cables, n, m)
    mode, s = _on_infeasible_options(on_infeasible, wrench_weights, n)
    status = np.empty(k, dtype=np.int32)
    tensions = np.empty((k, m))
    free = np.empty((k, 2), dtype=np.int32)
    margin = np.empty(k)
    exceeded = np.empty(k, dtype=np.uint8)
    error = np.empty((k, n))
    if k:
        _core.solve_trajectory(A, w, lo, hi, c, d, np.ascontiguousarray(ref_rows), chosen, rate, *first,
                               status, tensions, free, margin, exceeded, *_settings(settings)._core_args,
                               mode, s, error)
    ok = status >= 0
    return TrajectoryResult(
        status=status,
        tensions=tensions,
        free_cables=free,
        margin=margin,
        rate_exceeded=exceeded.astype(bool),
        method=_core.method_name(chosen),
        continuity=continuity(A, w, tensions, ok, jump_factor),
        wrench_error=error if on_infeasible != "fail" else None,
    )


def solve_trajectory(robot, positions, orientations=None, wrenches=None, method: str = "auto", *, t_ref=None, max_rate=None,
                     weights=None, cost=None, prefer_free_cables=None,
                     jump_factor: float = DEFAULT_JUMP_FACTOR, t_min=None, t_max=None,
                     settings=None, on_infeasible: str = "fail", wrench_weights=None) -> TrajectoryResult:
    """Tensions for k samples of a robot's trajectory, solved in order, with continuity diagnostics.

    robot: a ``taut.Robot``. positions: (k, dim) [m]. orientations: as ``Robot.structure_matrices``
    (spatial: (k, 3, 3), one (3, 3) or None; planar: (k,) angles [rad], a scalar or None; point
    masses: None). wrenches: (k, n) or (n,), the wrench w the cables supply at each sample.
    method, t_ref, max_rate, weights, cost, prefer_free_cables, jump_factor, settings, on_infeasible,
    wrench_weights: as ``solve_sequence``.
    t_min, t_max: the robot's limits unless given, as ``solve_sequence`` takes them ((k, m) for a row
    per sample, e.g. ``taut.sag_min_tensions(robot, positions, orientations, ...)``).

    positions may instead be a ``taut.Motion`` (e.g. ``Spline.sample``): orientations is then None
    and wrenches is "dynamic" (None, the default: Newton–Euler, ``Motion.wrenches``),
    "quasi-static" (the weight only) or the (k, n) / (n,) wrenches to use as given.
    """
    from .motion import Motion

    if isinstance(positions, Motion):
        positions, orientations, wrenches = _motion_problem(robot, positions, orientations, wrenches)
    elif wrenches is None:
        raise ValueError("wrenches is needed: the wrench w the cables supply at each sample ((k, n) or (n,)), "
                         "unless positions is a taut.Motion")
    A = robot.structure_matrices(positions, orientations)
    w = real_array("wrenches", wrenches)
    k, n = A.shape[0], robot.n_dof
    if w.shape != (n,) and w.shape != (k, n):  # named here: solve_sequence's w is not an argument of ours
        raise ValueError(f"wrenches must have shape ({k}, {n}) (one per position) or ({n},) (the same for every "
                         f"sample) for {robot.name} and {k} positions, got {w.shape}")
    lo = robot.t_min if t_min is None else t_min
    hi = robot.t_max if t_max is None else t_max
    return solve_sequence(A, w, lo, hi, method, cost=cost, weights=weights, t_ref=t_ref,
                          max_rate=max_rate, prefer_free_cables=prefer_free_cables, jump_factor=jump_factor,
                          settings=settings, on_infeasible=on_infeasible, wrench_weights=wrench_weights)


def _motion_problem(robot, motion, orientations, wrenches):
    """positions, orientations and wrenches of a taut.Motion (see solve_trajectory)."""
    if orientations is not None:
        raise ValueError("orientations must be None when positions is a taut.Motion: the motion holds them")
    if wrenches is None or (isinstance(wrenches, str) and wrenches in ("dynamic", "quasi-static")):
        wrenches = motion.wrenches(robot, dynamic=wrenches != "quasi-static")
    elif isinstance(wrenches, str):
        raise ValueError(f"wrenches = {wrenches!r}: 'dynamic', 'quasi-static' or an array of wrenches")
    return motion.positions, motion.orientations, wrenches
