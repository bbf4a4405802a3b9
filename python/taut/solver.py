"""Tension solvers: ``solve`` for one problem, ``solve_batch`` for many.

The problem (the maths is written once, in ``include/taut/types.hpp``)::

    minimise cᵀT  subject to  A·T = w,  t_min ≤ T ≤ t_max

with A of shape (n, m), n ≤ 6 platform DOF and m ≤ 16 cables; other objectives by method
("min-norm": ½‖D(T − T_ref)‖², "max-margin": the largest distance to the limits). Malformed input raises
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
    "min-norm": _core.Method.MIN_NORM,
    "centroid": _core.Method.CENTROID,
    "max-margin": _core.Method.MAX_MARGIN,
}

#: Methods that need m = n + 2 (two redundant cables), and those that take weights / t_ref.
_TWO_REDUNDANT = {"ouyang-shang", "feasible-center", "centroid"}
_WEIGHTED = {"min-norm"}

_METHOD_INFO = {
    "ouyang-shang": ("min cᵀT (LP)", "r = 2", True, "Ouyang & Shang 2016: exact LP optimum on the feasible polygon"),
    "feasible-center": ("none (a feasible point)", "r = 2", False, "Theorem 1 of Ouyang & Shang 2016: centre of the polygon's bounding box"),
    "min-norm": ("min ½‖D(T − T_ref)‖² (QP)", "any r", True, "closest to a reference tension: on the feasible polygon for r = 2, a dual active-set QP otherwise"),
    "centroid": ("none (a feasible point)", "r = 2", False, "area centroid of the feasible polygon (Mikelsons et al. 2008; Lamaury & Gouttefarde 2013)"),
    "max-margin": ("max min distance to a limit (LP)", "any r", True, "Borgstrom et al. 2009, optimally safe: exact LP; ties go to the closest to mid-range"),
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
    # min_j min(T_j − t_min_j, t_max_j − T_j); for max-margin s*, negative when INFEASIBLE
    margin: float = float("nan")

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
    if _core.method_name(chosen) in _TWO_REDUNDANT and m != n + 2:
        raise ValueError(
            f"method {method!r} needs m = n + 2 cables (two redundant), got n = {n}, m = {m}"
        )
    return chosen


def _objective_options(method: str, chosen, weights, t_ref, m: int) -> tuple[np.ndarray, np.ndarray]:
    """weights and t_ref as arrays of length m, or empty for the defaults; only min-norm takes them."""
    name = _core.method_name(chosen)
    if (weights is not None or t_ref is not None) and name not in _WEIGHTED:
        given = " and ".join(a for a, v in (("weights", weights), ("t_ref", t_ref)) if v is not None)
        raise ValueError(f"{given} apply to method 'min-norm' only, not {method!r}")
    empty = np.empty(0)
    if weights is None:
        d = empty
    else:
        scalar = np.ndim(weights) == 0
        d = real_array("weights", weights)  # a scalar comes back with shape (1,)
        if scalar:
            d = np.full(m, float(d[0]))
        elif d.shape != (m,):
            raise ValueError(f"weights must be a scalar or have shape ({m},), got {d.shape}")
        bad = np.flatnonzero(d <= 0)
        if bad.size:
            raise ValueError(f"weights[{int(bad[0])}] = {d[bad[0]]}: weights must be positive")
    ref = empty if t_ref is None else real_array("t_ref", t_ref, shape=(m,))
    return d, ref


def _preferred_free_cables(prefer, n: int, m: int) -> tuple[int, int]:
    """Two distinct cable indices (0-based) for an r = 2 method, or (-1, -1)."""
    if prefer is None:
        return (-1, -1)
    if m != n + 2:
        raise ValueError(f"prefer_free_cables applies to m = n + 2 cables only, got n = {n}, m = {m}")
    try:
        pair = [int(c) for c in prefer]
    except (TypeError, ValueError):
        raise TypeError(f"prefer_free_cables must be two cable indices, got {prefer!r}") from None
    if len(pair) != 2 or pair[0] == pair[1] or not all(0 <= c < m for c in pair):
        raise ValueError(f"prefer_free_cables must be two different cable indices in 0 … {m - 1}, got {prefer!r}")
    return pair[0], pair[1]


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


def solve(A, w, t_min, t_max, cost=None, method: str = "auto", *, weights=None, t_ref=None,
          prefer_free_cables=None) -> Result:
    """Cable tensions T with A·T = w and t_min ≤ T ≤ t_max, optimal for ``cost`` (default: sum).

    A: (n, m) structure matrix. w: (n,) wrench the cables supply. t_min, t_max: scalars or (m,).
    cost: (m,) or None for all ones; negative entries are allowed. method: see ``methods()``.
    weights, t_ref: for "min-norm" only, min ½ Σ (weights_j (T_j − t_ref_j))²; weights (m,) or a
    scalar, > 0 (default 1), t_ref (m,) in N (default 0).
    prefer_free_cables: for m = n + 2, two cable indices (0-based) to keep as the plane coordinates
    while they are well conditioned (see ``feasible_polygon``); None lets taut choose.
    ``objective`` is cᵀT whatever the method; ``margin`` is the smallest distance to a limit.
    """
    A = real_array("A", A, ndim=2)
    n, m = _sizes(A)
    w = real_array("w", w, shape=(n,))
    lo, hi = limits(t_min, t_max, m)
    c = _cost(cost, m)
    chosen = _method(method, n, m)
    d, ref = _objective_options(method, chosen, weights, t_ref, m)
    preferred = _preferred_free_cables(prefer_free_cables, n, m)
    tensions = np.empty(m)
    status, ran, objective, residual, seconds, free, margin = _core.solve(
        A, w, lo, hi, c, chosen, tensions, d, ref, *preferred
    )
    return Result(Status(status), tensions, objective, residual, _core.method_name(ran), seconds, tuple(free), margin)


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
