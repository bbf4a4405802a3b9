"""Platform orientation (Z-Y-X Euler angles and rotation matrices) and forward kinematics.

The orientation of the platform frame P with respect to the base frame O is the rotation matrix
(Ouyang & Shang 2016, section 2)::

    R = Rz(α) · Ry(β) · Rx(γ)

        ⎡ cα·cβ   −sα·cγ + cα·sβ·sγ    sα·sγ + cα·sβ·cγ ⎤
      = ⎢ sα·cβ    cα·cγ + sα·sβ·sγ   −cα·sγ + sα·sβ·cγ ⎥
        ⎣ −sβ      cβ·sγ               cβ·cγ            ⎦

α about z, then β about the new y, then γ about the newest x (equivalently: γ about the fixed x,
then β about the fixed y, then α about the fixed z). Angles are in radians. A vector given in the
platform frame, r^p, is R·r^p in the base frame.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from . import _core
from ._checks import real_array, real_scalar

__all__ = [
    "rotation_zyx", "euler_zyx", "check_rotation", "ROTATION_TOLERANCE", "forward_kinematics", "ForwardKinematicsResult",
    "ForwardKinematicsStatus",
]

#: Largest accepted deviation of a user's rotation matrix from a rotation: max |RᵀR − I| and |det R − 1|.
ROTATION_TOLERANCE = 1e-9

_EYE = np.eye(3)

# Below this, cos β is taken as zero (gimbal lock) by ``euler_zyx``.
_GIMBAL_LOCK = 1e-12


def rotation_zyx(alpha, beta, gamma) -> np.ndarray:
    """R = Rz(alpha)·Ry(beta)·Rx(gamma) as a (3, 3) float64 array; angles in radians.

    This is exactly the matrix printed in Ouyang & Shang (2016), section 2 (see the module
    docstring); it is computed by the C++ core (``taut::rotation_zyx``).
    """
    a = real_scalar("alpha", alpha)
    b = real_scalar("beta", beta)
    g = real_scalar("gamma", gamma)
    out = np.empty((3, 3))
    _core.rotation_zyx(a, b, g, out)
    return out


def check_rotation(R, name: str = "orientation") -> np.ndarray:
    """``R`` as a C-contiguous float64 rotation matrix, or a ValueError / TypeError naming ``name``.

    Accepts shape (3, 3), or (k, 3, 3) for k matrices (each is checked; the error names the first
    bad one as ``name[i]``). A rotation matrix is finite and orthonormal with determinant +1:
    max |RᵀR − I| ≤ ROTATION_TOLERANCE and |det R − 1| ≤ ROTATION_TOLERANCE (1e-9). Matrices built
    from angles rounded to a few digits are rotations; matrices whose *entries* were rounded are not.
    """
    arr = real_array(name, R)
    if arr.ndim == 2:
        if arr.shape != (3, 3):
            raise ValueError(f"{name} must be a (3, 3) rotation matrix, got shape {arr.shape}")
        stack, single = arr[np.newaxis], True
    elif arr.ndim == 3 and arr.shape[1:] == (3, 3):
        stack, single = arr, False
    else:
        raise ValueError(f"{name} must be a (3, 3) rotation matrix or a (k, 3, 3) stack of them, got shape {arr.shape}")
    if single:
        # plain floats: for one 3×3 matrix this is several times faster than numpy's small-array calls
        (a, b, c), (d, e, f), (g, h, i) = arr.tolist()
        off = max(
            abs(a * a + d * d + g * g - 1.0), abs(b * b + e * e + h * h - 1.0), abs(c * c + f * f + i * i - 1.0),
            abs(a * b + d * e + g * h), abs(a * c + d * f + g * i), abs(b * c + e * f + h * i),
        )
        det = a * (e * i - f * h) - b * (d * i - f * g) + c * (d * h - e * g)
        if off <= ROTATION_TOLERANCE and abs(det - 1.0) <= ROTATION_TOLERANCE:
            return arr
        off, det = np.array([off]), np.array([det])
    elif stack.shape[0] == 0:
        return arr
    else:
        gram = np.matmul(stack.transpose(0, 2, 1), stack)
        gram -= _EYE
        off = np.abs(gram).max(axis=(1, 2))
        # det R = R[:, 0] · (R[:, 1] × R[:, 2]), written out (np.linalg.det costs more than the rest)
        c0, c1, c2 = stack[:, :, 0], stack[:, :, 1], stack[:, :, 2]
        det = (
            c0[:, 0] * (c1[:, 1] * c2[:, 2] - c1[:, 2] * c2[:, 1])
            + c0[:, 1] * (c1[:, 2] * c2[:, 0] - c1[:, 0] * c2[:, 2])
            + c0[:, 2] * (c1[:, 0] * c2[:, 1] - c1[:, 1] * c2[:, 0])
        )
    bad_ortho = off > ROTATION_TOLERANCE
    bad_det = np.abs(det - 1.0) > ROTATION_TOLERANCE
    if not (bad_ortho.any() or bad_det.any()):
        return arr
    i = int(np.flatnonzero(bad_ortho | bad_det)[0])
    label = name if single else f"{name}[{i}]"
    matrix = np.array2string(stack[i], separator=", ")
    if bad_ortho[i]:
        raise ValueError(
            f"{label} is not a rotation matrix: it is not orthonormal, max |RᵀR − I| = {off[i]:.3g} "
            f"(tolerance {ROTATION_TOLERANCE:g}); matrix {matrix}"
        )
    raise ValueError(
        f"{label} is not a rotation matrix: its determinant is {det[i]:.12g}, not +1 "
        f"(an orthonormal matrix with det −1 is a reflection); matrix {matrix}"
    )


def euler_zyx(R) -> tuple[float, float, float]:
    """The Z-Y-X Euler angles (alpha, beta, gamma) of a rotation matrix: the inverse of ``rotation_zyx``.

    Ranges: alpha ∈ (−π, π], beta ∈ [−π/2, π/2], gamma ∈ (−π, π]; for every rotation matrix R,
    ``rotation_zyx(*euler_zyx(R))`` equals R to rounding.

    Gimbal lock: when cos β = 0 (β = ±π/2; taken as |cos β| < 1e-12) only α − γ (β = +π/2) or
    α + γ (β = −π/2) is defined by R. Then gamma is returned as exactly 0.0, beta as ±π/2 and alpha
    carries the whole rotation about the vertical axis.

    R: (3, 3), checked as a rotation matrix (see ``check_rotation``; the argument is named ``R``).
    """
    R = check_rotation(R, "R")
    if R.ndim != 2:
        raise ValueError(f"R must be one (3, 3) rotation matrix, got shape {R.shape}")
    cos_beta = math.hypot(R[0, 0], R[1, 0])
    beta = math.atan2(-R[2, 0], cos_beta)
    if cos_beta < _GIMBAL_LOCK:
        # R[0, 1] = −sin(α ∓ γ), R[1, 1] = cos(α ∓ γ) for β = ±π/2; choose γ = 0.
        return _half_open(math.atan2(-R[0, 1], R[1, 1])), math.copysign(math.pi / 2, beta), 0.0
    alpha = math.atan2(R[1, 0], R[0, 0])
    # γ from what remains once α and β are undone: M = Ry(β)ᵀ·Rz(α)ᵀ·R is Rx(γ) up to rounding.
    # Computed this way, γ stays consistent with α and β even close to gimbal lock.
    ca, sa = math.cos(alpha), math.sin(alpha)
    cb, sb = math.cos(beta), math.sin(beta)
    # rows 1 and 2 of Rz(α)ᵀ·R, then the y and z rows of Ry(β)ᵀ applied to them
    row_y = [-sa * R[0, j] + ca * R[1, j] for j in range(3)]
    row_x = [ca * R[0, j] + sa * R[1, j] for j in range(3)]
    row_z = [sb * row_x[j] + cb * R[2, j] for j in range(3)]
    gamma = math.atan2(row_z[1], row_y[1])
    return _half_open(alpha), beta, _half_open(gamma)


def _half_open(angle: float) -> float:
    """atan2 gives −π for a negative zero; report that angle as +π, so the range is (−π, π]."""
    return math.pi if angle == -math.pi else angle


ForwardKinematicsStatus = _core.ForwardKinematicsStatus


@dataclass(frozen=True)
class ForwardKinematicsResult:
    """What ``forward_kinematics`` found. With one sample of lengths: ``position`` (dim,),
    ``orientation`` as the robot takes it (spatial: (3, 3); planar: θ [rad]; point masses: None),
    ``status`` a ``ForwardKinematicsStatus``, the others floats / ints. With k samples: arrays with a
    leading axis k (``orientation`` (k, 3, 3) or (k,) angles; ``status`` (k,) int32 codes)."""

    position: np.ndarray
    orientation: object
    status: object
    residual: object      # max_i |L_i(pose) − lengths_i| [m] at the pose returned
    conditioning: object  # σ_min/σ_max of Aᵀ at the pose returned
    iterations: object

    @property
    def converged(self):
        """True (or a (k,) bool array) where the lengths were matched to the tolerance and fix the pose."""
        return np.asarray(self.status) == int(ForwardKinematicsStatus.CONVERGED) if np.ndim(self.status) else (
            self.status == ForwardKinematicsStatus.CONVERGED)

    @property
    def message(self) -> str:
        """The status in words (one sample), or how many samples ended with each status."""
        if np.ndim(self.status) == 0:
            return _core.forward_kinematics_message(self.status)
        values, counts = np.unique(self.status, return_counts=True)
        return ", ".join(f"{ForwardKinematicsStatus(int(v)).name}: {c}" for v, c in zip(values, counts))


def forward_kinematics(robot, lengths, initial_position, initial_orientation=None, *, tolerance: float = 1e-12,
                       iteration_limit: int = 100, step_tolerance: float = 1e-15,
                       rank_tolerance: float = 1e-9) -> ForwardKinematicsResult:
    """The platform pose whose cable lengths are ``lengths``: damped Gauss–Newton (Levenberg–Marquardt)
    on the length residuals L(pose) − lengths over all cables (least squares for a redundant robot),
    with A as the Jacobian (A = −∂L/∂pose), from a start pose, in C++ (the maths and the statuses are
    in ``include/taut/forward_kinematics.hpp``). The lengths are those of ``robot.cable_lengths``:
    with pulleys, the free length plus the wound arc.

    lengths: (m,) one measurement, or (k, m) samples in time order: each sample starts from the
    previous one's result (the first from the start pose), as a controller warm-starts from its last
    pose. initial_position: (dim,) [m]. initial_orientation: as in ``robot.structure_matrix`` (spatial:
    a (3, 3) rotation matrix, None for the identity; planar: θ [rad]; point masses: None).
    tolerance: converged when every |L_i − lengths_i| ≤ tolerance [m] (the default 1e-12 m asks for
    exact lengths: with measured lengths, give the encoders' resolution; a redundant robot's noisy
    lengths otherwise end STATIONARY, at the best fit). iteration_limit: steps; step_tolerance:
    stationary when a step is below this · (1 + |x|); rank_tolerance: SINGULAR when σ_min/σ_max of
    Aᵀ at the solution is below it.

    The result's status is CONVERGED only with residual ≤ tolerance; far from the workspace, or
    from a start too far away, it is STATIONARY or NOT_CONVERGED and the pose is the last iterate.
    """
    from .robot import _CORE_KIND

    m, dim = robot.n_cables, robot.dim
    L = real_array("lengths", lengths)
    single = L.ndim == 1
    if L.ndim not in (1, 2) or L.shape[-1] != m:
        raise ValueError(f"lengths must have shape ({m},) or (k, {m}) for {robot.name} ({m} cables), got {L.shape}")
    L = np.ascontiguousarray(L.reshape(-1, m))
    negative = np.argwhere(L < 0)
    if negative.size:
        index = tuple(int(i) for i in negative[0])
        where = f"lengths[{index[1]}]" if single else f"lengths[{index[0]}, {index[1]}]"
        raise ValueError(f"{where} = {float(L[index])!r}: cable lengths are non-negative")
    p0 = real_array("initial_position", initial_position)
    if p0.shape != (dim,):
        raise ValueError(f"initial_position must have shape ({dim},) for a {robot.kind!r} robot, got shape {p0.shape}")
    R0 = np.ascontiguousarray(robot._rotation(initial_orientation, "initial_orientation"))
    tol = real_scalar("tolerance", tolerance)
    if tol < 0:
        raise ValueError(f"tolerance = {tol!r}: must be non-negative")
    if isinstance(iteration_limit, bool) or not isinstance(iteration_limit, (int, np.integer)) or iteration_limit < 0:
        raise ValueError(f"iteration_limit = {iteration_limit!r}: must be a non-negative integer")
    step = real_scalar("step_tolerance", step_tolerance)
    rank = real_scalar("rank_tolerance", rank_tolerance)
    for name, value in (("step_tolerance", step), ("rank_tolerance", rank)):
        if value < 0:  # a negative rank tolerance would turn every SINGULAR into CONVERGED
            raise ValueError(f"{name} = {value!r}: must be non-negative")
    k = L.shape[0]
    positions, rotations = np.empty((k, 3)), np.empty((k, 3, 3))
    status, iterations = np.empty(k, dtype=np.int32), np.empty(k, dtype=np.int32)
    residual, conditioning = np.empty(k), np.empty(k)
    _core.forward_kinematics(_CORE_KIND[robot.kind], robot._anchors3, robot._attachments3, robot._pulleys7, L,
                             np.pad(p0, (0, 3 - dim)), R0, tol, int(iteration_limit), step, rank, positions, rotations,
                             status, iterations, residual, conditioning)
    if robot.kind == "spatial":
        orientation = rotations
    elif robot.kind == "planar":
        orientation = np.arctan2(rotations[:, 1, 0], rotations[:, 0, 0])
    else:
        orientation = None
    positions = positions[:, :dim]
    if single:
        return ForwardKinematicsResult(
            positions[0], None if orientation is None else (orientation[0] if robot.kind == "spatial" else float(orientation[0])),
            ForwardKinematicsStatus(int(status[0])), float(residual[0]), float(conditioning[0]), int(iterations[0]),
        )
    return ForwardKinematicsResult(positions, orientation, status, residual, conditioning, iterations)
