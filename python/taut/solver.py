"""Tension solvers: ``solve`` for one problem, ``solve_batch`` for many.

The problem (the maths is written once, in ``include/taut/types.hpp``)::

    minimise cᵀT  subject to  A·T = w,  t_min ≤ T ≤ t_max

with A of shape (n, m), n ≤ 6 platform DOF and m ≤ 16 cables. Malformed input raises
``ValueError`` / ``TypeError`` naming the argument; a problem without a solution is a status
(``Status.INFEASIBLE``, ``Status.RANK_DEFICIENT``, ...), and its tensions are NaN.
"""

from __future__ import annotations

import os
from dataclasses import dataclass, field

import numpy as np

from . import _core
from ._checks import limits, real_array

Status = _core.Status

#: Public method names and the core's enum; see ``methods()``.
_METHODS = {
    "auto": _core.Method.AUTO,
    "ouyang-shang": _core.Method.OUYANG_SHANG,
    "feasible-center": _core.Method.FEASIBLE_CENTER,
}

_METHOD_INFO = {
    "ouyang-shang": ("min cᵀT (LP)", "r = 2", True, "Ouyang & Shang 2016: exact LP optimum on the feasible polygon"),
    "feasible-center": ("none (a feasible point)", "r = 2", False, "Theorem 1 of Ouyang & Shang 2016: centre of the polygon's bounding box"),
}


def methods() -> list[dict]:
    """Every method: its objective, the redundancies r = m − n it handles, and whether it is exact."""
    return [
        {"name": name, "objective": obj, "redundancy": red, "exact": exact, "description": text}
        for name, (obj, red, exact, text) in _METHOD_INFO.items()
    ]


def status_message(status) -> str:
    """The one-line explanation of a status."""
    return _core.status_message(Status(status))


@dataclass(frozen=True)
class Result:
    """The answer to one problem. ``tensions`` is NaN unless ``ok``."""

    status: Status
    tensions: np.ndarray
    objective: float
    residual: float  # ‖A·T − w‖∞
    method: str  # the method that ran ("auto" resolved)
    solve_time: float  # seconds, measured in C++ around the solve
    free_cables: tuple[int, int] = field(default=(-1, -1))  # r = 2: the cables of the plane coordinates

    @property
    def ok(self) -> bool:
        return int(self.status) >= 0

    @property
    def message(self) -> str:
        return status_message(self.status)

    def __repr__(self) -> str:
        t = np.array2string(self.tensions, precision=6, separator=", ")
        return (
            f"Result(status={self.status.name}, method={self.method!r}, objective={self.objective:.9g}, "
            f"residual={self.residual:.3g}, tensions={t})"
        )


@dataclass(frozen=True)
class BatchResult:
    """Answers to k problems; ``status`` holds the integer codes of ``Status``."""

    status: np.ndarray  # (k,) int32
    tensions: np.ndarray  # (k, m), NaN rows where not ok
    objective: np.ndarray  # (k,)
    residual: np.ndarray  # (k,)
    method: str

    @property
    def ok(self) -> np.ndarray:
        return self.status >= 0

    def __len__(self) -> int:
        return len(self.status)


def _method(method: str, n: int, m: int):
    if not isinstance(method, str) or method not in _METHODS:
        raise ValueError(f"method must be one of {sorted(_METHODS)}, got {method!r}")
    chosen = _core.resolve_method(_METHODS[method], n, m)
    if chosen == _core.Method.AUTO:
        raise ValueError(
            f"method 'auto' has no method for n = {n} DOF and m = {m} cables yet; "
            f"taut solves m = n + 2 (two redundant cables)"
        )
    if chosen in (_core.Method.OUYANG_SHANG, _core.Method.FEASIBLE_CENTER) and m != n + 2:
        raise ValueError(
            f"method {method!r} needs m = n + 2 cables (two redundant), got n = {n}, m = {m}"
        )
    return chosen


def _sizes(A: np.ndarray) -> tuple[int, int]:
    n, m = A.shape[-2], A.shape[-1]
    if not 1 <= n <= _core.MAX_DOF:
        raise ValueError(f"A has {n} rows (DOF); taut handles 1 to {_core.MAX_DOF}")
    if not 1 <= m <= _core.MAX_CABLES:
        raise ValueError(f"A has {m} columns (cables); taut handles 1 to {_core.MAX_CABLES}")
    return n, m


def _cost(cost, m: int) -> np.ndarray:
    if cost is None:
        return np.ones(m)
    return real_array("cost", cost, shape=(m,))


def solve(A, w, t_min, t_max, cost=None, method: str = "auto") -> Result:
    """Cable tensions T with A·T = w and t_min ≤ T ≤ t_max, optimal for ``cost`` (default: sum).

    A: (n, m) structure matrix. w: (n,) wrench the cables supply. t_min, t_max: scalars or (m,).
    cost: (m,) or None for all ones; negative entries are allowed. method: see ``methods()``.
    """
    A = real_array("A", A, ndim=2)
    n, m = _sizes(A)
    w = real_array("w", w, shape=(n,))
    lo, hi = limits(t_min, t_max, m)
    c = _cost(cost, m)
    chosen = _method(method, n, m)
    tensions = np.empty(m)
    status, ran, objective, residual, seconds, free = _core.solve(A, w, lo, hi, c, chosen, tensions)
    return Result(Status(status), tensions, objective, residual, _core.method_name(ran), seconds, tuple(free))


def solve_batch(A, w, t_min, t_max, cost=None, method: str = "auto", threads: int | None = None) -> BatchResult:
    """``solve`` for k problems at once, looped in C++ on several threads.

    A: (k, n, m). w: (k, n), or (n,) for the same wrench everywhere. t_min, t_max: scalars or (m,).
    cost: (m,) or None. threads: None for every core, or a positive count.
    """
    A = real_array("A", A, ndim=3)
    k = A.shape[0]
    n, m = _sizes(A)
    w = real_array("w", w)
    if w.shape == (n,):
        w = w.reshape(1, n)
    elif w.shape != (k, n):
        raise ValueError(f"w must have shape ({k}, {n}) or ({n},) to match A of shape {A.shape}, got {w.shape}")
    lo, hi = limits(t_min, t_max, m)
    c = _cost(cost, m)
    chosen = _method(method, n, m)
    if threads is None:
        threads = os.cpu_count() or 1
    if isinstance(threads, bool) or not isinstance(threads, (int, np.integer)) or threads < 1:
        raise ValueError(f"threads must be a positive integer or None, got {threads!r}")
    status = np.empty(k, dtype=np.int32)
    tensions = np.empty((k, m))
    objective = np.empty(k)
    residual = np.empty(k)
    if k:
        _core.solve_batch(A, w, lo, hi, c, chosen, int(threads), status, tensions, objective, residual)
    return BatchResult(status, tensions, objective, residual, _core.method_name(chosen))
