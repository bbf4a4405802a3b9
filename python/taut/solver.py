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
    "simplex": _core.Method.SIMPLEX,
    "interval": _core.Method.INTERVAL,
    "closed-form": _core.Method.CLOSED_FORM,
    "improved-closed-form": _core.Method.IMPROVED_CLOSED_FORM,
}

#: name: (objective, exact, description); the redundancies each handles come from the core.
_METHOD_INFO = {
    "auto": ("min cᵀT (LP)", True, "the exact method for the size: interval (r = 1), ouyang-shang (r = 2), simplex (r ≥ 3)"),
    "ouyang-shang": ("min cᵀT (LP)", True, "Ouyang & Shang 2016: exact LP optimum on the feasible polygon"),
    "feasible-center": ("none (a feasible point)", False, "Theorem 1 of Ouyang & Shang 2016: centre of the polygon's bounding box"),
    "simplex": ("min cᵀT (LP)", True, "dense bounded-variable primal simplex; warm start with solve(..., warm_start=result)"),
    "interval": ("min cᵀT (LP)", True, "Fang et al. 2004: the feasible set is an interval of the null-space line"),
    "closed-form": ("min ‖T − T_m‖₂ without limits (a heuristic)", False, "Pott's closed form T = T_m + A⁺(w − A·T_m); may miss feasible poses"),
    "improved-closed-form": ("none (a feasible point)", False, "Pott 2013: clamp the most violating cable, repeat on the rest; may miss feasible poses"),
}


def _redundancy_text(method) -> str:
    low, high = _core.redundancy_range(method)
    return f"r = {low}" if low == high else f"r ≥ {low}"


def _cables_text(method) -> str:
    low, high = _core.redundancy_range(method)
    extra = f" + {low}" if low else ""
    return f"m = n{extra}" if low == high else f"m ≥ n{extra}"


def methods() -> list[dict]:
    """Every method: its objective, the redundancies r = m − n it handles, and whether it is exact."""
    return [
        {"name": name, "objective": obj, "redundancy": _redundancy_text(_METHODS[name]), "exact": exact, "description": text}
        for name, (obj, exact, text) in _METHOD_INFO.items()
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
    #: simplex only: (basic cables, on-t_max flag per cable), the warm start for the next solve
    basis: tuple[tuple[int, ...], tuple[bool, ...]] | None = field(default=None, repr=False)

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
            f"method 'auto' needs at least one redundant cable (r = m − n ≥ 1), got n = {n} DOF and m = {m} "
            f"cables; 'closed-form' and 'improved-closed-form' also take m = n"
        )
    low, high = _core.redundancy_range(chosen)
    if not low <= m - n <= high:
        raise ValueError(
            f"method {method!r} needs {_cables_text(chosen)} cables ({_redundancy_text(chosen)} redundant), "
            f"got n = {n} DOF and m = {m} cables"
        )
    return chosen


def _warm_basis(warm_start, n: int, m: int) -> tuple[np.ndarray, bool]:
    """The core's basis array (n basic cables, then m on-t_max flags) and whether it is a warm start."""
    basis = np.zeros(n + m, dtype=np.int32)
    if warm_start is None:
        return basis, False
    if not isinstance(warm_start, Result):
        raise TypeError(f"warm_start must be a taut.Result from a previous solve, or None; got {type(warm_start).__name__}")
    if warm_start.basis is None:
        return basis, False
    basic, at_upper = warm_start.basis
    if len(basic) != n or len(at_upper) != m:
        raise ValueError(
            f"warm_start holds a basis for n = {len(basic)}, m = {len(at_upper)}; this problem has n = {n}, m = {m}"
        )
    basis[:n] = basic
    basis[n:] = at_upper
    return basis, True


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


def solve(A, w, t_min, t_max, cost=None, method: str = "auto", warm_start: Result | None = None) -> Result:
    """Cable tensions T with A·T = w and t_min ≤ T ≤ t_max, optimal for ``cost`` (default: sum).

    A: (n, m) structure matrix. w: (n,) wrench the cables supply. t_min, t_max: scalars or (m,).
    cost: (m,) or None for all ones; negative entries are allowed. method: see ``methods()``.
    warm_start: the Result of a previous solve of the same robot (e.g. the previous pose of a
    trajectory); the simplex starts from its basis (a basis that does not fit the new problem is
    repaired or dropped, never trusted). Other methods ignore it.
    """
    A = real_array("A", A, ndim=2)
    n, m = _sizes(A)
    w = real_array("w", w, shape=(n,))
    lo, hi = limits(t_min, t_max, m)
    c = _cost(cost, m)
    chosen = _method(method, n, m)
    basis, warm = _warm_basis(warm_start, n, m)
    tensions = np.empty(m)
    status, ran, objective, residual, seconds, free, has_basis = _core.solve(
        A, w, lo, hi, c, chosen, tensions, basis, warm
    )
    kept = (tuple(int(j) for j in basis[:n]), tuple(bool(b) for b in basis[n:])) if has_basis else None
    return Result(Status(status), tensions, objective, residual, _core.method_name(ran), seconds, tuple(free), kept)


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
