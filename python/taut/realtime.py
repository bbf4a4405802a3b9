"""``taut.Solver``: the real-time solver object (C++ ``taut::Solver``, include/taut/solver.hpp).

Configured once (robot or sizes, limits, method, settings, what to do at an infeasible pose), it
keeps every warm start from one call to the next (the simplex's basis, the QP's active set, the
free cables of the r = 2 methods, the last valid tensions) and allocates nothing in C++ per call.

At an infeasible pose (``on_infeasible``):

* ``"fail"`` (default): status INFEASIBLE, tensions NaN, as ``taut.solve``.
* ``"relax"``: the limits stay hard and the wrench gives way: first the least
  ‖S·(A·T − w)‖₁ within the limits (S = diag(``wrench_weights``), default all ones), then the least
  cᵀT among those tensions (the LP cost for every method: min-norm and max-margin do not use their own
  objective in this second stage). Status RELAXED, ``wrench_error`` = A·T − w. Only a certified
  INFEASIBLE is relaxed, so a feasible pose gets exactly the normal answer.
* ``"hold"``: after any failed solve (not invalid input), the last valid tensions, status HELD and
  ``wrench_error`` = A·T − w; before any valid tensions, the normal result. Where the limits changed
  since (a trajectory's limits per sample), each held tension is moved onto the current limit it
  lies beyond, so that the command is always within the limits it is sent under.

``limit_shortfall(A, w, t_min, t_max)`` says, for analysis, how far an infeasible pose is from
feasible: by how many newtons every limit would have to widen.
"""

from __future__ import annotations

import numpy as np

from . import _core
from ._checks import limits, real_array, whole_numbers
from .kinematics import ROTATION_TOLERANCE
from .solver import Result, Status, _cost, _method, _objective_options, _preferred_free_cables, _settings, _sizes

_MODES = {"fail": 0, "relax": 1, "hold": 2}
_NO_POINTS = np.zeros((0, 3))
_EMPTY = np.zeros(0)


def _on_infeasible_options(on_infeasible: str, wrench_weights, n: int) -> tuple[int, np.ndarray]:
    """The core's mode code and the (n,) wrench weights, checked."""
    if not isinstance(on_infeasible, str) or on_infeasible not in _MODES:
        raise ValueError(f"on_infeasible must be one of {', '.join(map(repr, _MODES))}, got {on_infeasible!r}")
    if wrench_weights is None:
        return _MODES[on_infeasible], np.ones(n)
    if on_infeasible != "relax":  # they weigh the wrench's shortfall, which only "relax" allows
        raise ValueError(f"wrench_weights apply to on_infeasible='relax', got on_infeasible={on_infeasible!r}")
    s = real_array("wrench_weights", wrench_weights, shape=(n,))
    low = np.flatnonzero(s <= 0)
    if low.size:
        raise ValueError(f"wrench_weights[{int(low[0])}] = {s[low[0]]}: wrench weights must be positive")
    return _MODES[on_infeasible], s


def limit_shortfall(A, w, t_min, t_max, *, settings=None) -> float:
    """How much the limits lack at a pose, in N (C++ ``taut::limit_shortfall``, solver.hpp).

    The least δ ≥ 0 such that widening every cable's limits by δ on both sides,
    t_min − δ ≤ T ≤ t_max + δ, lets some tensions balance the wrench (A·T = w): −s* of the
    max-margin LP (s* = max s with t_min + s ≤ T ≤ t_max − s, ``taut.solve(..., method="max-margin")``'s
    ``margin``) where the pose is infeasible, and **0 where it is feasible** (a feasible pose lacks
    nothing; its positive margin is max-margin's). Feasibility is decided as ``taut.solve`` decides
    it, within the feasibility tolerance, so a pose feasible within it has shortfall 0. For a fixed A
    the shortfall is a convex piecewise-linear function of w, growing from 0 at the edge of the
    wrench-feasible set.

    A: (n, m). w: (n,). t_min, t_max: scalars or (m,). settings: a ``taut.Settings`` or None.
    Returns NaN when max-margin decides nothing (A of rank < n, a numerical failure).
    """
    A = real_array("A", A, ndim=2)
    n, m = _sizes(A)
    w = real_array("w", w, shape=(n,))
    lo, hi = limits(t_min, t_max, m)
    value, _status = _core.limit_shortfall(A, w, lo, hi, *_settings(settings)._core_args)
    return float(value)


_INVALID_INPUT = Status.INVALID_INPUT


class Solver:
    """A solver configured once and called many times (a controller's loop, a trajectory).

    robot_or_sizes: a ``taut.Robot`` (then ``solve(position, orientation, wrench)``; its limits
    unless t_min / t_max are given) or ``(n, m)`` (then ``solve(A, w)``; t_min and t_max required).
    method, settings, cost, weights, t_ref, prefer_free_cables: as in ``taut.solve``.
    on_infeasible: "fail", "relax" or "hold" (module docstring). wrench_weights: (n,) > 0, the
    per-DOF priorities of "relax" (default all ones).

    ``solve(...)`` returns a ``taut.Result``; ``step(...)`` is the same solve for a loop: it returns
    the ``Status`` and leaves the tensions in ``solver.tensions`` (and A·T − w, for RELAXED and HELD,
    in ``solver.wrench_error``), arrays that the next call overwrites. Both carry the warm starts.
    """

    def __init__(self, robot_or_sizes, t_min=None, t_max=None, cost=None, method: str = "auto", *,
                 settings=None, on_infeasible: str = "fail", wrench_weights=None, weights=None, t_ref=None,
                 prefer_free_cables=None):
        from .robot import _CORE_KIND, Robot

        robot = robot_or_sizes if isinstance(robot_or_sizes, Robot) else None
        if robot is not None:
            n, m = robot.n_dof, robot.n_cables
            t_min = robot.t_min if t_min is None else t_min
            t_max = robot.t_max if t_max is None else t_max
        else:
            sizes = whole_numbers("robot_or_sizes", robot_or_sizes, "a taut.Robot or (n, m)")
            if len(sizes) != 2:
                raise TypeError(f"robot_or_sizes must be a taut.Robot or (n, m), got {robot_or_sizes!r}")
            n, m = sizes
            if not (1 <= n <= _core.MAX_DOF and n <= m <= _core.MAX_CABLES):
                raise ValueError(f"robot_or_sizes (n, m) = ({n}, {m}): need 1 ≤ n ≤ {_core.MAX_DOF} and "
                                 f"n ≤ m ≤ {_core.MAX_CABLES}")
            if t_min is None or t_max is None:
                raise ValueError("t_min and t_max are required when robot_or_sizes is (n, m)")
        lo, hi = limits(t_min, t_max, m)
        bad = np.flatnonzero(lo > hi)
        if bad.size:
            j = int(bad[0])
            raise ValueError(f"t_min[{j}] = {lo[j]} > t_max[{j}] = {hi[j]}")
        c = _cost(cost, m)
        chosen = _method(method, n, m)
        d, ref = _objective_options(method, chosen, weights, t_ref, m)
        preferred = _preferred_free_cables(prefer_free_cables, n, m)
        mode, s = _on_infeasible_options(on_infeasible, wrench_weights, n)
        config = _settings(settings)
        geometry = (True, _CORE_KIND[robot.kind], robot._anchors3, robot._attachments3, robot._pulleys7) if robot is not None else \
            (False, _core.PlatformKind.SPATIAL, _NO_POINTS, _NO_POINTS, np.empty((0, 7)))
        self._core = _core.Solver(n, lo, hi, c, chosen, mode, s, d, ref, *preferred,
                                  *config._core_args, *geometry, ROTATION_TOLERANCE)
        self._robot = robot
        self._n, self._m = n, m
        self._method = _core.method_name(chosen)
        self._spatial = robot is not None and robot.kind == "spatial"
        self._identity = np.eye(3)
        self.on_infeasible = on_infeasible
        # Every call's outputs, views of the core's own storage that each call overwrites.
        self._tensions, self._wrench_error = self._core.outputs()
        self._solve_core, self._step_core = ((self._core.solve, self._core.step) if robot is None else
                                             (self._core.solve_pose, self._core.step_pose))
        # Arguments go straight to the core (_core_call) for sizes and spatial robots; a planar
        # robot's position (2 values) and angle are always converted.
        self._direct = robot is None or self._spatial

    @property
    def tensions(self) -> np.ndarray:
        """The last call's tensions (m), an array that every call overwrites in place."""
        return self._tensions

    @property
    def wrench_error(self) -> np.ndarray:
        """The last call's A·T − w (n) for RELAXED and HELD, else NaN; overwritten in place."""
        return self._wrench_error

    def __repr__(self) -> str:
        what = self._robot.name if self._robot is not None else f"n = {self._n}, m = {self._m}"
        return f"Solver({what}, method {self._method!r}, on_infeasible {self.on_infeasible!r})"

    def reset(self) -> None:
        """Forget every warm start and the last valid tensions."""
        self._core.reset()

    def _arrays(self, args, name="solve"):
        """The core's arguments for one call, (A, w) or (position3, R, w), as C-contiguous float64
        arrays of the core's shapes, for a call that did not pass them so (_core_call); the checks
        that need a scan (finiteness, a rotation's orthonormality, a zero-length cable) are the
        core's, and _explain names them."""
        robot = self._robot
        n = self._n
        if robot is None:
            if len(args) != 2:
                raise TypeError(f"this Solver was made from sizes: call {name}(A, w), got {len(args)} arguments")
            A, w = args
            return (real_array("A", A, shape=(n, self._m), finite=False),
                    real_array("w", w, shape=(n,), finite=False))
        if len(args) != 3:
            raise TypeError(f"this Solver was made from a robot: call {name}(position, orientation, wrench), "
                            f"got {len(args)} arguments")
        position, orientation, w = args
        p = real_array("position", position, finite=False)
        if p.shape != (robot.dim,):
            raise ValueError(f"position must have shape ({robot.dim},) for a {robot.kind!r} robot, got shape {p.shape}")
        p3 = p if robot.dim == 3 else np.concatenate([p, np.zeros(3 - robot.dim)])
        spatial = self._spatial
        if spatial and orientation is None:
            R = self._identity
        elif spatial and type(orientation) is np.ndarray and orientation.dtype == np.float64 and orientation.shape == (3, 3):
            R = np.ascontiguousarray(orientation)  # its orthonormality is checked in the core
        else:
            R = robot._rotation(orientation)
        return p3, R, real_array("wrench", w, shape=(n,), finite=False)

    def _explain(self, args):
        """Name what made the core answer INVALID_INPUT."""
        if self._robot is None:
            real_array("A", args[0])
            real_array("w", args[1])
        else:
            real_array("position", args[0])
            real_array("wrench", args[2])
            self._robot.structure_matrix(args[0], args[1])  # a rotation that is not one; a zero-length cable
        raise ValueError("invalid input: " + _core.status_message(_core.Status.INVALID_INPUT))

    def _core_call(self, args, call, name):
        """call(*args) straight away (sizes and spatial robots): the core takes C-contiguous float64
        arrays of its shapes as they are and answers None for anything else, without an exception;
        then (and for planar robots and point masses) call(*args converted and checked, _arrays)."""
        if self._direct:
            if len(args) == 3 and args[1] is None and self._robot is not None:
                args = (args[0], self._identity, args[2])  # a spatial robot's orientation None
            try:
                out = call(*args)
            except TypeError:  # not as many arguments as the core takes: _arrays names the mistake
                out = None
            if out is not None:
                return out
        return self._converted_call(args, call, name)

    def _converted_call(self, args, call, name):
        out = call(*self._arrays(args, name))
        if out is None:  # _arrays gives the core's form: a refusal now is taut's bug, not the caller's
            raise RuntimeError("taut.Solver: the core refused the converted arrays")
        return out

    def solve(self, *args) -> Result:
        """One pose: ``solve(A, w)`` (made from sizes) or ``solve(position, orientation, wrench)``
        (made from a robot; orientation as in ``Robot.structure_matrix``). Returns a ``Result``."""
        out = self._core_call(args, self._solve_core, "solve")
        status, ran, objective, residual, f0, f1, margin, seconds = out
        if status is _INVALID_INPUT:
            self._explain(args)
        error = self._wrench_error.copy() if status in (Status.RELAXED, Status.HELD) else None
        certificate = None
        if status < 0 or error is not None:  # the Farkas vector of an infeasible pose
            y = np.empty(len(self._wrench_error))
            certificate = y if self._core.certificate(y) else None
        return Result(status, self._tensions.copy(), objective, residual, _core.method_name(ran), seconds, (f0, f1),
                      None, margin, self._core.info(), error, None, certificate)

    def step(self, *args) -> Status:
        """``solve`` for a loop: the same arguments; returns the status, the tensions are in
        ``self.tensions`` (and A·T − w in ``self.wrench_error`` for RELAXED and HELD)."""
        status = self._core_call(args, self._step_core, "step")
        if status is _INVALID_INPUT:
            self._explain(args)
        return status
