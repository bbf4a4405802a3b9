"""Platform orientation: Z-Y-X Euler angles and rotation matrices.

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

import numpy as np

from . import _core
from ._checks import real_array, real_scalar

__all__ = ["rotation_zyx", "euler_zyx", "check_rotation", "ROTATION_TOLERANCE"]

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
