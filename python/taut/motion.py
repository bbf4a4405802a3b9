"""Motions: waypoints with times made into splines, sampled with their derivatives, and the wrench
the cables must supply along them.

A ``Spline`` runs through waypoints q_0 … q_p at times t_0 < … < t_p. A waypoint is the robot's pose
vector: spatial (x, y, z, α, β, γ) with Z-Y-X Euler angles (R = Rz(α)·Ry(β)·Rx(γ), ``euler="zyx"``,
taut's convention) or CASPR's X-Y-Z angles (R = Rx(a)·Ry(b)·Rz(g), ``euler="xyz"``); planar
(x, y, θ); point masses (x, y) or (x, y, z). Metres, radians, seconds. Each coordinate is
interpolated on its own, between consecutive waypoints:

* ``linear``: straight segments; the velocity is constant on each segment and jumps at the
  waypoints (the acceleration there is an impulse, reported as 0 — use it for kinematics only);
* ``cubic``: with ``velocities`` given at every waypoint, the cubic Hermite segment matching both
  ends' position and velocity (CASPR's cubic spline); without, the C² cubic spline through the
  waypoints with zero velocity at both ends (the motion starts and ends at rest);
* ``quintic``: the quintic Hermite segment matching both ends' position, velocity and
  acceleration, each given per waypoint (``velocities``, ``accelerations``; zero when not given: a
  point-to-point motion from rest to rest, q = q_0 + (q_1 − q_0)·(10s³ − 15s⁴ + 6s⁵), s = t/T).

``Spline.sample(times)`` or ``Spline.sample(step=dt)`` gives a ``Motion``: k samples with the pose
and its first two derivatives, the orientation as rotation matrices and the angular velocity ω
and acceleration α in the base frame (from the angle rates, ``angular_velocity_zyx``). A ``Motion``
can also be built from samples whose derivatives are known (``Motion(...)``).

``motion.wrenches(robot)`` is w for every sample: dynamic (Newton–Euler, ``Robot.dynamic_wrench``)
by default, quasi-static (``dynamic=False``: the weight and the external wrench only, as
``Robot.wrench``). ``taut.solve_trajectory(robot, motion)`` solves the tensions along it.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from . import _core
from ._checks import flag, real_array, real_scalar

__all__ = ["Spline", "Motion", "ORDERS", "angular_velocity_zyx", "angular_velocity_euler"]

#: The spline orders.
ORDERS = ("linear", "cubic", "quintic")

# euler convention → the axes of R = R1(θ1)·R2(θ2)·R3(θ3) (0 = x, 1 = y, 2 = z)
_EULER_AXES = {"zyx": (2, 1, 0), "xyz": (0, 1, 2)}

# kind → (coordinates of a waypoint, position coordinates)
_WAYPOINT_SIZE = {"spatial": (6, 3), "planar": (3, 2), "point2": (2, 2), "point3": (3, 3)}


def _euler_axes(euler: str):
    if euler not in _EULER_AXES:
        raise ValueError(f"euler = {euler!r}: the conventions are 'zyx' (taut: R = Rz·Ry·Rx) and 'xyz' "
                         f"(CASPR's SPATIAL_EULER_XYZ: R = Rx·Ry·Rz)")
    return _EULER_AXES[euler]


def angular_velocity_euler(angles, rates, accelerations=None, euler: str = "zyx"):
    """(ω, α): the angular velocity and acceleration in the base frame of R = R1(θ1)·R2(θ2)·R3(θ3)
    from three angles, their rates and (optionally) their second derivatives, (3,) or (k, 3) each.

    ω = Σ θ̇_k·u_k and α = Σ (θ̈_k·u_k + θ̇_k·ω_{<k} × u_k), u_k the k-th rotation's axis in the base
    frame (``include/taut/dynamics.hpp``: euler_rates). euler: "zyx" (taut, R = Rz(α)·Ry(β)·Rx(γ))
    or "xyz" (CASPR, R = Rx(a)·Ry(b)·Rz(g)).
    """
    axes = _euler_axes(euler)
    q = real_array("angles", angles)
    single = q.ndim == 1
    if q.shape[-1:] != (3,) or q.ndim not in (1, 2):
        raise ValueError(f"angles must have shape (3,) or (k, 3), got shape {q.shape}")
    q = q.reshape(-1, 3)
    qd = real_array("rates", rates, shape=q.shape if not single else (3,)).reshape(-1, 3)
    qdd = (np.zeros_like(q) if accelerations is None
           else real_array("accelerations", accelerations, shape=q.shape if not single else (3,)).reshape(-1, 3))
    omega, alpha = np.empty_like(q), np.empty_like(q)
    _core.euler_rates(*axes, np.ascontiguousarray(q), np.ascontiguousarray(qd), np.ascontiguousarray(qdd), omega, alpha)
    return (omega[0], alpha[0]) if single else (omega, alpha)


def angular_velocity_zyx(angles, rates, accelerations=None):
    """(ω, α) in the base frame from Z-Y-X Euler angles (α, β, γ), their rates and second
    derivatives: ``angular_velocity_euler(..., euler="zyx")``. With E = [ẑ, Rz(α)·ŷ, Rz(α)·Ry(β)·x̂],
    ω = E·(α̇, β̇, γ̇) and α = E·(α̈, β̈, γ̈) + Ė·(α̇, β̇, γ̇)."""
    return angular_velocity_euler(angles, rates, accelerations, "zyx")


def _rotations(angles: np.ndarray, euler: str) -> np.ndarray:
    """(k, 3, 3) rotation matrices of k angle triples in the given convention."""
    axes = _EULER_AXES[euler]
    out = np.empty((angles.shape[0], 3, 3))
    for s, triple in enumerate(angles):
        R = np.eye(3)
        for axis, angle in zip(axes, triple):
            c, n = np.cos(angle), np.sin(angle)
            i, j = [(1, 2), (2, 0), (0, 1)][axis]
            E = np.eye(3)
            E[i, i] = E[j, j] = c
            E[i, j], E[j, i] = -n, n
            R = R @ E
        out[s] = R
    return out


def _times(times) -> np.ndarray:
    t = real_array("times", times, ndim=1)
    if t.size < 2:
        raise ValueError(f"times has {t.size} value(s): a spline needs at least two waypoints")
    bad = np.flatnonzero(np.diff(t) <= 0)
    if bad.size:
        i = int(bad[0]) + 1
        raise ValueError(f"times[{i}] = {float(t[i])!r} is not greater than times[{i - 1}] = {float(t[i - 1])!r}: waypoint times "
                         f"must increase")
    return t


def _clamped_cubic_velocities(t: np.ndarray, q: np.ndarray) -> np.ndarray:
    """Knot velocities of the C² cubic spline through (t, q) with zero end velocities (p + 1, d)."""
    h = np.diff(t)
    p = len(h)
    v = np.zeros_like(q)
    if p == 1:
        return v
    # continuity of the second derivative at interior knots i = 1 … p − 1:
    # h_i·v_{i−1} + 2(h_{i−1} + h_i)·v_i + h_{i−1}·v_{i+1} = 3(h_i·Δ_{i−1}/h_{i−1} + h_{i−1}·Δ_i/h_i)
    slopes = np.diff(q, axis=0) / h[:, None]
    M = np.zeros((p - 1, p - 1))
    rhs = 3.0 * (h[1:, None] * slopes[:-1] + h[:-1, None] * slopes[1:])
    for r in range(p - 1):
        i = r + 1
        M[r, r] = 2.0 * (h[i - 1] + h[i])
        if r > 0:
            M[r, r - 1] = h[i]
        if r < p - 2:
            M[r, r + 1] = h[i - 1]
    v[1:-1] = np.linalg.solve(M, rhs)
    return v


@dataclass(frozen=True)
class Spline:
    """A spline through waypoints; see the module docstring. Build it with ``Spline.through``."""

    kind: str
    order: str
    times: np.ndarray          # (p + 1,) s, increasing
    waypoints: np.ndarray      # (p + 1, d) pose vectors
    velocities: np.ndarray     # (p + 1, d) at the waypoints (the spline's own for linear / clamped cubic)
    accelerations: np.ndarray  # (p + 1, d) at the waypoints (quintic; zeros otherwise)
    euler: str = "zyx"

    @classmethod
    def through(cls, kind: str, times, waypoints, order: str = "cubic", velocities=None, accelerations=None,
                euler: str = "zyx") -> "Spline":
        """The spline of the given order through ``waypoints`` (p + 1, d) at ``times`` (p + 1,).

        kind: the robot's kind (``robot.kind``), which fixes d. velocities, accelerations: (p + 1, d)
        at the waypoints, for cubic (velocities) and quintic (both); see the module docstring.
        euler: the spatial angles' convention, "zyx" (taut) or "xyz" (CASPR).
        """
        if kind not in _WAYPOINT_SIZE:
            raise ValueError(f"kind = {kind!r}: the kinds are {', '.join(_WAYPOINT_SIZE)}")
        if order not in ORDERS:
            raise ValueError(f"order = {order!r}: not a spline order; the orders are {', '.join(ORDERS)}")
        _euler_axes(euler)
        t = _times(times)
        d = _WAYPOINT_SIZE[kind][0]
        q = real_array("waypoints", waypoints)
        if q.shape != (t.size, d):
            raise ValueError(f"waypoints must have shape ({t.size}, {d}): {t.size} waypoints (one per time) of "
                             f"{d} coordinates for a {kind!r} robot, got shape {q.shape}")
        given = {}
        for name, value in (("velocities", velocities), ("accelerations", accelerations)):
            given[name] = None if value is None else real_array(name, value, shape=(t.size, d))
        if order == "linear":
            for name in given:
                if given[name] is not None:
                    raise ValueError(f"{name}: a linear spline takes waypoints only (its velocity is set by them)")
            v = np.diff(q, axis=0) / np.diff(t)[:, None]
            v = np.vstack([v, v[-1:]])
            a = np.zeros_like(q)
        elif order == "cubic":
            if given["accelerations"] is not None:
                raise ValueError("accelerations: a cubic spline takes velocities only (quintic takes accelerations)")
            v = _clamped_cubic_velocities(t, q) if given["velocities"] is None else given["velocities"]
            a = np.zeros_like(q)
        else:
            v = np.zeros_like(q) if given["velocities"] is None else given["velocities"]
            a = np.zeros_like(q) if given["accelerations"] is None else given["accelerations"]
        for arr in (t, q, v, a):
            arr.flags.writeable = False
        return cls(kind, order, t, q, v, a, euler)

    @property
    def duration(self) -> float:
        return float(self.times[-1] - self.times[0])

    def evaluate(self, times):
        """(q, q̇, q̈), each (k, d): the pose vector and its derivatives at k times within
        [times[0], times[-1]] (a time outside is a ValueError)."""
        t = real_array("times", times, ndim=1)
        lo, hi = self.times[0], self.times[-1]
        outside = np.flatnonzero((t < lo) | (t > hi))
        if outside.size:
            i = int(outside[0])
            raise ValueError(f"times[{i}] = {float(t[i])!r} is outside the spline's times {float(lo)!r} … {float(hi)!r}")
        segment = np.clip(np.searchsorted(self.times, t, side="right") - 1, 0, len(self.times) - 2)
        t0, h = self.times[segment], np.diff(self.times)[segment]
        s = ((t - t0) / h)[:, None]
        h = h[:, None]
        q0, q1 = self.waypoints[segment], self.waypoints[segment + 1]
        if self.order == "linear":
            v = (q1 - q0) / h
            return q0 + s * (q1 - q0), v, np.zeros_like(v)
        v0, v1 = self.velocities[segment] * h, self.velocities[segment + 1] * h  # per unit s
        if self.order == "cubic":
            # q(s) = q0 + v0·s + (3Δ − 2v0 − v1)·s² + (v0 + v1 − 2Δ)·s³,  Δ = q1 − q0
            delta = q1 - q0
            c2 = 3 * delta - 2 * v0 - v1
            c3 = v0 + v1 - 2 * delta
            q = q0 + s * (v0 + s * (c2 + s * c3))
            dq = v0 + s * (2 * c2 + 3 * s * c3)
            ddq = 2 * c2 + 6 * s * c3
            return q, dq / h, ddq / h**2
        a0, a1 = self.accelerations[segment] * h**2, self.accelerations[segment + 1] * h**2
        # quintic Hermite: q(s) = Σ c_j s^j with c0 = q0, c1 = v0, c2 = a0/2 and the end conditions
        delta = q1 - q0
        c0, c1, c2 = q0, v0, a0 / 2
        c3 = 10 * delta - 6 * v0 - 4 * v1 - 1.5 * a0 + 0.5 * a1
        c4 = -15 * delta + 8 * v0 + 7 * v1 + 1.5 * a0 - a1
        c5 = 6 * delta - 3 * v0 - 3 * v1 - 0.5 * a0 + 0.5 * a1
        q = c0 + s * (c1 + s * (c2 + s * (c3 + s * (c4 + s * c5))))
        dq = c1 + s * (2 * c2 + s * (3 * c3 + s * (4 * c4 + s * 5 * c5)))
        ddq = 2 * c2 + s * (6 * c3 + s * (12 * c4 + s * 20 * c5))
        return q, dq / h, ddq / h**2

    def sample(self, times=None, *, step: float | None = None, per_segment: bool = False) -> "Motion":
        """The ``Motion`` at the given times (k,), or every ``step`` seconds: t_0, t_0 + step, … and
        the last waypoint's time t_end (also when step does not divide the span).

        per_segment=True samples as CASPR does (``JointTrajectory.m``), for a CASPR trajectory's
        samples to be CASPR's: each segment every step from its own start, t_i, t_i + step, … ≤
        t_{i+1}, the first sample of each later segment left out (it is the previous segment's
        end only when step divides that segment), and no t_end added: waypoints between two
        steps are not samples, and the spacing restarts at each segment."""
        if (times is None) == (step is None):
            raise ValueError("give the sample times or step=, not both and not neither")
        if step is not None:
            step = real_scalar("step", step)
            per_segment = flag("per_segment", per_segment)
            if not (np.isfinite(step) and step > 0):
                raise ValueError(f"step = {step!r}: the time between samples must be positive")
            if (self.times[-1] - self.times[0]) / step > 1e8:
                raise ValueError(f"step = {step!r}: more than 1e8 samples over {self.times[-1] - self.times[0]:g} s")

            def every_step(t0, t1):
                count = int(np.floor((t1 - t0) / step + 1e-9)) + 1
                part = t0 + step * np.arange(count)
                # a whole number of steps ends on t1, not a rounding past it (0.1·3 is 0.30000000000000004)
                if abs(part[-1] - t1) <= 1e-9 * step:
                    part[-1] = t1
                return part

            if per_segment:
                times = np.concatenate([every_step(self.times[i], self.times[i + 1])[1 if i else 0:]
                                        for i in range(len(self.times) - 1)])
            else:
                times = every_step(self.times[0], self.times[-1])
                if times[-1] < self.times[-1]:
                    times = np.append(times, self.times[-1])
        t = real_array("times", times, ndim=1)
        q, dq, ddq = self.evaluate(t)
        return Motion.from_coordinates(self.kind, t, q, dq, ddq, euler=self.euler)


@dataclass(frozen=True)
class Motion:
    """k samples of a motion with their derivatives, base frame; the orientation in the form
    ``Robot.structure_matrices`` takes.

    times (k,) s; positions, velocities, accelerations (k, dim) of the reference point;
    orientations: spatial (k, 3, 3) rotation matrices, planar (k,) angles [rad], point masses None;
    angular_velocities, angular_accelerations: spatial (k, 3) [rad/s, rad/s²], planar (k,),
    point masses None.
    """

    kind: str
    times: np.ndarray
    positions: np.ndarray
    orientations: np.ndarray | None
    velocities: np.ndarray
    angular_velocities: np.ndarray | None
    accelerations: np.ndarray
    angular_accelerations: np.ndarray | None

    def __post_init__(self):
        if self.kind not in _WAYPOINT_SIZE:
            raise ValueError(f"kind = {self.kind!r}: the kinds are {', '.join(_WAYPOINT_SIZE)}")
        k = real_array("times", self.times, ndim=1).size
        dim = _WAYPOINT_SIZE[self.kind][1]
        for name in ("positions", "velocities", "accelerations"):
            real_array(name, getattr(self, name), shape=(k, dim))
        rotating = self.kind in ("spatial", "planar")
        for name in ("orientations", "angular_velocities", "angular_accelerations"):
            value = getattr(self, name)
            if not rotating:
                if value is not None:
                    raise ValueError(f"{name} must be None for a point mass ({self.kind!r})")
                continue
            shape = {"orientations": (k, 3, 3)}.get(name, (k, 3)) if self.kind == "spatial" else (k,)
            real_array(name, value, shape=shape)

    def __len__(self) -> int:
        return len(self.times)

    @classmethod
    def from_coordinates(cls, kind: str, times, q, dq, ddq, euler: str = "zyx") -> "Motion":
        """The motion of pose vectors q (k, d) with their time derivatives dq, ddq (k, d), as a
        ``Spline`` has them (spatial: Euler angles in the given convention, converted to rotation
        matrices and to ω, α in the base frame)."""
        if kind not in _WAYPOINT_SIZE:
            raise ValueError(f"kind = {kind!r}: the kinds are {', '.join(_WAYPOINT_SIZE)}")
        d, dim = _WAYPOINT_SIZE[kind]
        t = real_array("times", times, ndim=1)
        q, dq, ddq = (real_array(name, x, shape=(t.size, d)) for name, x in (("q", q), ("dq", dq), ("ddq", ddq)))
        if kind == "spatial":
            omega, alpha = angular_velocity_euler(q[:, 3:], dq[:, 3:], ddq[:, 3:], euler)
            return cls(kind, t, q[:, :3].copy(), _rotations(q[:, 3:], euler), dq[:, :3].copy(), omega.reshape(-1, 3),
                       ddq[:, :3].copy(), alpha.reshape(-1, 3))
        if kind == "planar":
            return cls(kind, t, q[:, :2].copy(), q[:, 2].copy(), dq[:, :2].copy(), dq[:, 2].copy(), ddq[:, :2].copy(),
                       ddq[:, 2].copy())
        return cls(kind, t, q.copy(), None, dq.copy(), None, ddq.copy(), None)

    def wrenches(self, robot, dynamic: bool = True, force=None, moment=None, gravity: bool = True) -> np.ndarray:
        """(k, n): w for every sample. dynamic: Newton–Euler (``Robot.dynamic_wrench``); False: the
        quasi-static wrench (the weight and the external wrench, the motion ignored). force, moment:
        the external wrench, as ``Robot.dynamic_wrench`` takes them ((dim,) for every sample or
        (k, dim); moment per the kind)."""
        if robot.kind != self.kind:
            raise ValueError(f"the motion is of a {self.kind!r} platform, the robot {robot.name} is {robot.kind!r}")
        dynamic = flag("dynamic", dynamic)
        if dynamic:
            return robot.dynamic_wrench(self.positions, self.orientations, self.velocities, self.angular_velocities,
                                        self.accelerations, self.angular_accelerations, force, moment, gravity)
        return robot.dynamic_wrench(self.positions, self.orientations, force=force, moment=moment, gravity=gravity)


def acceleration_wrench_sets(robot, orientations: list, wrench_sets: np.ndarray, accelerations) -> np.ndarray:
    """The workspace's wrench sets (q, s, n) with a box of accelerations added (``taut.workspace``'s
    ``accelerations``): (q, s·v, n), every wrench of the set plus the inertial wrench of every
    vertex of the box, at zero velocity.

    accelerations: (lower, upper), each n values: the reference point's acceleration (dim values,
    m/s²) then the angular acceleration (spatial 3, planar 1, rad/s²), base frame.

    Exact: at zero velocity w = w_0(R) + L(R)·(a; α) is affine in the accelerations, so the box
    maps onto the convex hull of its vertices' images, and the wrenches the cables can supply at a
    pose form a convex set: holding every vertex's sum is holding the whole box. With a velocity the
    terms ω × (I·ω) and m·ω × (ω × c) are quadratic in ω: one known ω only shifts the set (still
    exact); a range of velocities is not a polytope's image and its vertices would not suffice.
    """
    from .workspace import wrench_box

    n, dim = robot.n_dof, robot.dim
    try:
        lower, upper = accelerations
    except (TypeError, ValueError):
        raise ValueError(f"accelerations must be a pair (lower, upper) of {n} values each (the reference point's "
                         f"acceleration, then the angular acceleration), got {accelerations!r}") from None
    lower = real_array("accelerations lower", lower, shape=(n,))
    upper = real_array("accelerations upper", upper, shape=(n,))
    bad = np.flatnonzero(lower > upper)
    if bad.size:
        i = int(bad[0])
        raise ValueError(f"accelerations: lower[{i}] = {lower[i]} is greater than upper[{i}] = {upper[i]}")
    vertices = wrench_box(lower, upper)
    v = len(vertices)
    linear = vertices[:, :dim]
    angular = None
    if robot.kind == "spatial":
        angular = vertices[:, dim:]
    elif robot.kind == "planar":
        angular = vertices[:, dim]
    positions = np.zeros((v, dim))
    q, s = wrench_sets.shape[:2]
    out = np.empty((q, s * v, n))
    for o, orientation in enumerate(orientations):
        if robot.kind == "spatial":
            rotations = np.broadcast_to(np.eye(3) if orientation is None else orientation, (v, 3, 3))
        elif robot.kind == "planar":
            rotations = np.full(v, 0.0 if orientation is None else float(orientation))
        else:
            rotations = None
        inertial = robot.dynamic_wrench(positions, rotations, acceleration=linear, angular_acceleration=angular,
                                        gravity=False)
        out[o] = (wrench_sets[o][:, np.newaxis, :] + inertial[np.newaxis, :, :]).reshape(s * v, n)
    return np.ascontiguousarray(out)
