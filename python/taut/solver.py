"""Tension solvers: ``solve`` for one problem, ``solve_batch`` for many.

The problem (the maths is written once, in ``include/taut/types.hpp``)::

    minimise cᵀT  subject to  A·T = w,  t_min ≤ T ≤ t_max

with A of shape (n, m), n ≤ 6 platform DOF and m ≤ 16 cables; other objectives by method
("min-norm": ½‖D(T − T_ref)‖², "max-margin": the largest distance to the limits). Malformed input raises
``ValueError`` / ``TypeError`` naming the argument; a problem without a solution is a status
(``Status.INFEASIBLE``, ``Status.RANK_DEFICIENT``, ...), and its tensions are NaN.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from . import _core
from ._checks import flag, limits, real_array, thread_count, whole_numbers

Status = _core.Status


@dataclass(frozen=True)
class Settings:
    """The constants of taut's numerical model (written out in ``include/taut/types.hpp``).

    feasibility_tolerance: relative; a tension within τ(L) = feasibility_tolerance · max(S, |L|) of a
    limit L is on it (S: the tension scale of the computation, ≥ 1 N), so a cable given a huge limit
    does not loosen the others. residual_tolerance: relative; success needs
    ‖A·T − w‖∞ ≤ residual_tolerance · max(1 + ‖w‖∞, max_i Σ_j |A_ij T_j|). rank_tolerance: a pivot
    below it times max|A| means rank(A) < n. iteration_limit: simplex pivots plus bound flips, QP
    steps (a backstop; the simplex's anti-cycling rule ends every run before it).
    The defaults are the library's; every entry point takes ``settings=``.
    """

    feasibility_tolerance: float = 1e-10
    residual_tolerance: float = 1e-9
    rank_tolerance: float = 1e-11
    iteration_limit: int = 1000

    def __post_init__(self):
        for name in ("feasibility_tolerance", "residual_tolerance", "rank_tolerance"):
            value = getattr(self, name)
            if isinstance(value, bool) or not isinstance(value, (int, float, np.floating, np.integer)):
                raise TypeError(f"Settings.{name} must be a number, got {type(value).__name__}")
            if not (0.0 < float(value) < 1e-2):
                raise ValueError(f"Settings.{name} = {value!r}: must lie in (0, 0.01)")
            object.__setattr__(self, name, float(value))
        limit = self.iteration_limit
        if isinstance(limit, bool) or not isinstance(limit, (int, np.integer)) or not 1 <= limit <= 10**7:
            raise ValueError(f"Settings.iteration_limit = {limit!r}: must be an integer in 1 … 10000000")
        object.__setattr__(self, "iteration_limit", int(limit))
        object.__setattr__(self, "_core_args", (self.feasibility_tolerance, self.residual_tolerance,
                                                 self.rank_tolerance, self.iteration_limit))


_DEFAULT_SETTINGS = Settings()


def _settings(settings) -> Settings:
    if settings is None:
        return _DEFAULT_SETTINGS
    if not isinstance(settings, Settings):
        raise TypeError(f"settings must be a taut.Settings or None, got {type(settings).__name__}")
    return settings


@dataclass(frozen=True)
class Info:
    """Diagnostics of one solve (``Result.info``).

    evidence: what decided the status ("checked tensions", "Farkas certificate", "rank test",
    "input check", "method", "failed check"). iterations: simplex pivots and flips, QP steps,
    closed-form passes. smallest_pivot: of the elimination the method started from, relative to
    max|A| (about 1/cond of the basis). tolerance: τ at the tension scale, in N. certificate_gap:
    for INFEASIBLE, how many newtons of tension the limits lack along the certificate. refined: the
    exactness step re-solved A·T = w after snapping onto limits. fallback: the simplex was run to
    check the method's INFEASIBLE.
    """

    evidence: str
    iterations: int
    smallest_pivot: float
    tolerance: float
    certificate_gap: float
    refined: bool
    fallback: bool

#: Public method names and the core's enum; see ``methods()``.
_METHODS = {
    "auto": _core.Method.AUTO,
    "ouyang-shang": _core.Method.OUYANG_SHANG,
    "feasible-center": _core.Method.FEASIBLE_CENTER,
    "simplex": _core.Method.SIMPLEX,
    "interval": _core.Method.INTERVAL,
    "closed-form": _core.Method.CLOSED_FORM,
    "improved-closed-form": _core.Method.IMPROVED_CLOSED_FORM,
    "min-norm": _core.Method.MIN_NORM,
    "centroid": _core.Method.CENTROID,
    "max-margin": _core.Method.MAX_MARGIN,
}

#: The methods that take weights and t_ref.
_WEIGHTED = {"min-norm"}

#: name: (objective, exact, description); the redundancies each handles come from the core.
_METHOD_INFO = {
    "auto": ("min cᵀT (LP)", True, "the exact method for the size: closed-form (r = 0, the unique solution), interval (r = 1), ouyang-shang (r = 2), simplex (r ≥ 3)"),
    "ouyang-shang": ("min cᵀT (LP)", True, "Ouyang & Shang 2016: exact LP optimum on the feasible polygon"),
    "feasible-center": ("none (a feasible point)", False, "Theorem 1 of Ouyang & Shang 2016: centre of the polygon's bounding box"),
    "simplex": ("min cᵀT (LP)", True, "dense bounded-variable primal simplex; warm start with solve(..., warm_start=result)"),
    "interval": ("min cᵀT (LP)", True, "Fang et al. 2004: the feasible set is an interval of the null-space line"),
    "closed-form": ("min ‖T − T_m‖₂ without limits (a heuristic)", False, "Pott's closed form T = T_m + A⁺(w − A·T_m); may miss feasible poses"),
    "improved-closed-form": ("none (a feasible point)", False, "Pott 2013: clamp the most violating cable, repeat on the rest; may miss feasible poses"),
    "min-norm": ("min ½‖D(T − T_ref)‖² (QP)", True, "closest to a reference tension: on the feasible polygon for r = 2, a dual active-set QP otherwise"),
    "centroid": ("none (a feasible point)", False, "area centroid of the feasible polygon (Mikelsons et al. 2008; Lamaury & Gouttefarde 2013)"),
    "max-margin": ("max min distance to a limit (LP)", True, "Borgstrom et al. 2009, optimally safe: exact LP; ties go to the closest to mid-range"),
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
    free_cables: tuple[int, int] = field(default=(-1, -1))  # r = 2: the cables of the plane coordinates, 0-based indices
    #: simplex only: (basic cables, on-t_max flag per cable), the warm start for the next solve
    basis: tuple[tuple[int, ...], tuple[bool, ...]] | None = field(default=None, repr=False)
    # min_j min(T_j − t_min_j, t_max_j − T_j); for max-margin s*, negative when INFEASIBLE
    margin: float = float("nan")
    _info: tuple = field(default=("none", 0, float("nan"), float("nan"), float("nan"), False, False), repr=False)
    #: RELAXED and HELD (``taut.Solver``): A·T − w, (n,); None otherwise
    wrench_error: np.ndarray | None = None
    #: ouyang-shang only: (pivot order, reference pivot, (strip i, strip j), (upper i, upper j), row
    #: order), the warm start for the next solve (C++ ``taut::PlaneWarmStart``)
    plane_warm_start: tuple | None = field(default=None, repr=False)
    #: INFEASIBLE (and a Solver's RELAXED or HELD after it): the Farkas vector y, (n,), that certified
    #: it: every T with A·T = w has (Aᵀy)·T = y·w, a value no T within the limits reaches. None otherwise.
    certificate: np.ndarray | None = field(default=None, repr=False)

    @property
    def info(self) -> Info:
        """How the status was decided (see ``Info``)."""
        return Info(*self._info)

    @property
    def ok(self) -> bool:
        """Success (status ≥ 0). RELAXED and HELD are successes whose tensions do not balance w:
        see ``wrench_error``."""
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

    def __bool__(self) -> bool:
        """``ok``: true for a success, status ≥ 0. From ``taut.solve`` that is OPTIMAL or FEASIBLE;
        from a ``Solver`` with ``on_infeasible`` also RELAXED and HELD, whose tensions do not balance
        w (``wrench_error``): test ``status`` where that matters."""
        return self.ok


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

    def __repr__(self) -> str:  # short, as numpy's: the shape and the counts, not every row
        from ._text import status_summary

        k, m = self.tensions.shape
        return f"BatchResult({k:,} problems × {m} cables, method {self.method!r}, {status_summary(self.status)})"


def _method(method: str, n: int, m: int):
    if not isinstance(method, str) or method not in _METHODS:
        raise ValueError(f"method must be one of {sorted(_METHODS)}, got {method!r}")
    chosen = _core.resolve_method(_METHODS[method], n, m)
    if chosen == _core.Method.AUTO:
        raise ValueError(
            f"method 'auto' needs at least as many cables as DOF (m ≥ n), got n = {n} DOF and m = {m} cables"
        )
    low, high = _core.redundancy_range(chosen)
    if not low <= m - n <= high:
        raise ValueError(
            f"method {method!r} needs {_cables_text(chosen)} cables ({_redundancy_text(chosen)} redundant), "
            f"got n = {n} DOF and m = {m} cables"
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
        d = real_array("weights", weights)
        if scalar:
            d = np.full(m, float(d.reshape(-1)[0]))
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
    pair = whole_numbers("prefer_free_cables", prefer, "two cable indices")
    if len(pair) != 2 or pair[0] == pair[1] or not all(0 <= c < m for c in pair):
        raise ValueError(f"prefer_free_cables must be two different cable indices in 0 … {m - 1}, got {prefer!r}")
    return pair[0], pair[1]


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


def _warm_plane(warm_start, n: int) -> tuple[np.ndarray, float]:
    """The core's Ouyang–Shang warm start (2n + 4 ints: pivot order, two strips, their upper-side
    flags, the basis vertex's row order) and its reference pivot (0: none). Only its sizes are
    checked here: the core checks every entry before it uses one and falls back to the cold path
    when it does not fit."""
    plane = np.full(2 * n + 4, -1, dtype=np.int32)
    if warm_start is None or warm_start.plane_warm_start is None:
        return plane, 0.0
    held = tuple(warm_start.plane_warm_start)
    if len(held) == 4:  # without a row order (none: the core takes A's own)
        held += ((-1,) * n,)
    if len(held) != 5:
        raise ValueError(f"warm_start.plane_warm_start must hold 5 entries, got {len(held)}")
    order, reference, strips, upper, rows = held
    if len(order) != n:
        raise ValueError(f"warm_start holds an Ouyang–Shang warm start for n = {len(order)}; this problem has n = {n}")
    if len(strips) != 2 or len(upper) != 2 or len(rows) != n:
        raise ValueError(f"warm_start.plane_warm_start: strips, upper sides and row order must hold 2, 2 and n = {n} "
                         f"entries, got {len(strips)}, {len(upper)} and {len(rows)}")
    plane[:n] = order
    plane[n:n + 2] = strips
    plane[n + 2:n + 4] = [bool(u) for u in upper]
    plane[n + 4:] = rows
    return plane, float(reference)


def _warm_certificate(warm_start, n: int) -> tuple[np.ndarray, bool]:
    """The core's certificate array (n; in: the hint, out: this answer's Farkas vector) and whether
    it holds a hint. The core takes the hint only where it proves this problem infeasible."""
    y = np.empty(n)
    hint = None if warm_start is None else warm_start.certificate
    if hint is None:
        return y, False
    hint = real_array("warm_start.certificate", hint)
    if hint.shape != (n,):
        raise ValueError(f"warm_start holds a certificate for n = {hint.size}; this problem has n = {n}")
    y[:] = hint
    return y, True


def _sizes(A: np.ndarray) -> tuple[int, int]:
    n, m = A.shape[-2], A.shape[-1]
    if not 1 <= n <= _core.MAX_DOF:
        raise ValueError(f"A has {n} rows (DOF); taut handles 1 to {_core.MAX_DOF}")
    if not 1 <= m <= _core.MAX_CABLES:
        raise ValueError(f"A has {m} columns (cables); taut handles 1 to {_core.MAX_CABLES}")
    if m < n:  # before the limits and w are measured against m: they are not what is wrong
        raise ValueError(f"A has shape (n, m) = {A.shape[-2:]}: fewer cables (columns) than DOF (rows); a cable "
                         f"robot needs m ≥ n (is A transposed?)")
    return n, m


def _cost(cost, m: int) -> np.ndarray:
    if cost is None:
        return np.ones(m)
    return real_array("cost", cost, shape=(m,))


def solve(A, w, t_min, t_max, cost=None, method: str = "auto", warm_start: Result | None = None, *,
          weights=None, t_ref=None, prefer_free_cables=None, settings: Settings | None = None) -> Result:
    """Cable tensions T with A·T = w and t_min ≤ T ≤ t_max, optimal for ``cost`` (default: sum).

    A: (n, m) structure matrix. w: (n,) wrench the cables supply. t_min, t_max: scalars or (m,).
    cost: (m,) or None for all ones; negative entries are allowed. method: see ``methods()``.
    warm_start: the Result of a previous solve of the same robot (e.g. the previous pose of a
    trajectory); the simplex starts from its basis (a basis that does not fit the new problem is
    repaired or dropped, never trusted), Ouyang–Shang from its pivot order and optimal vertex
    (``Result.plane_warm_start``, each checked before it is used), and every method but max-margin
    from an INFEASIBLE one's ``certificate``, which decides this problem when it proves it
    infeasible by a wide margin. Other methods ignore the rest. (``taut.Solver`` carries only the
    certificate from an answer that does not balance its wrench.)
    weights, t_ref: for "min-norm" only, min ½ Σ (weights_j (T_j − t_ref_j))²; weights (m,) or a
    scalar, > 0 (default 1; only their ratios matter), t_ref (m,) in N (default 0).
    prefer_free_cables: for m = n + 2, two cable indices (0-based) to keep as the plane coordinates
    while they are well conditioned (see ``feasible_polygon``); None lets taut choose.
    settings: a ``taut.Settings`` (tolerances, iteration cap); None for the defaults.
    ``objective`` is cᵀT whatever the method; ``margin`` is the smallest distance to a limit;
    ``info`` says what decided the status. INFEASIBLE always comes with a Farkas certificate that
    was checked; ILL_CONDITIONED means neither tensions nor a certificate checked out.
    """
    # Shapes and dtypes here; finiteness and t_min ≤ t_max in the core, which answers INVALID_INPUT
    # (the full checks below then name the argument): the fast path costs no numpy scan.
    A_in, w_in, lo_in, hi_in, cost_in = A, w, t_min, t_max, cost
    A = real_array("A", A, ndim=2, finite=False)
    n, m = _sizes(A)
    w = real_array("w", w, shape=(n,), finite=False)
    lo, hi = limits(t_min, t_max, m, checked=False)
    c = np.ones(m) if cost is None else real_array("cost", cost, shape=(m,), finite=False)
    chosen = _method(method, n, m)
    d, ref = _objective_options(method, chosen, weights, t_ref, m)
    preferred = _preferred_free_cables(prefer_free_cables, n, m)
    basis, warm = _warm_basis(warm_start, n, m)
    plane, reference = _warm_plane(warm_start, n)
    certificate, hinted = _warm_certificate(warm_start, n)
    config = _settings(settings)
    tensions = np.empty(m)
    (status, ran, objective, residual, seconds, free, has_basis, margin, info, has_plane, next_reference,
     has_certificate) = _core.solve(A, w, lo, hi, c, chosen, tensions, basis, warm, d, ref, *preferred, plane, reference,
                                    certificate, hinted, *config._core_args)
    if status == _core.Status.INVALID_INPUT:
        real_array("A", A_in, ndim=2)
        real_array("w", w_in, shape=(n,))
        limits(lo_in, hi_in, m)
        _cost(cost_in, m)
        raise ValueError(f"invalid input: {_core.status_message(Status(status))}")
    # tolist(): Python ints in one call (a generator of int(numpy scalar) costs a microsecond each).
    if has_basis:
        held = basis.tolist()
        kept = (tuple(held[:n]), tuple(bool(b) for b in held[n:]))
    else:
        kept = None
    if has_plane:
        held = plane.tolist()
        plane_kept = (tuple(held[:n]), float(next_reference), (held[n], held[n + 1]),
                      (bool(held[n + 2]), bool(held[n + 3])), tuple(held[n + 4:]))
    else:
        plane_kept = None
    return Result(Status(status), tensions, objective, residual, _core.method_name(ran), seconds, tuple(free), kept,
                  margin, info, None, plane_kept, certificate if has_certificate else None)


def solve_batch(A, w, t_min, t_max, cost=None, method: str = "auto", threads: int | None = None, *,
                settings: Settings | None = None, warm_start: bool = False) -> BatchResult:
    """``solve`` for k problems at once, looped in C++ on several threads.

    A: (k, n, m). w: (k, n), or (n,) for the same wrench everywhere. t_min, t_max: scalars or (m,).
    cost: (m,) or None. threads: None for every core, or a positive count. settings: see ``solve``.

    warm_start (default False: every item exactly as ``solve`` solves it, bit for bit). True, for
    batches in pose order (a grid, a trajectory): the items are taken in blocks of 256, and within a
    block each solve starts from the previous item's warm start (one ``Solver`` per block, as
    ``solve_trajectory`` and ``workspace`` do), so that where neighbouring items are neighbouring
    poses most cost one n × n factorisation; an item's answer depends on its block only, never on
    ``threads``. Every answer is checked as a cold one is and every claim holds (OPTIMAL verified,
    INFEASIBLE certified), with the Solver's statuses: those of ``solve`` away from the edges, but
    where ``solve`` refuses (RANK_DEFICIENT, ILL_CONDITIONED) a warm item may decide (a neighbour's
    Farkas vector, a neighbour's basis), or refuse (NUMERICAL_ERROR) where ``solve`` decides, and
    within the feasibility tolerance of the edge either may answer. The tensions are the same
    optimum to rounding where it is unique. feasible-center is always solved cold (its point depends
    on the plane's coordinates, which a warm start hands on). On items in no particular order warm
    starts cost more than they save.
    """
    # A's and w's finiteness: the core checks every item (INVALID_INPUT), and only then is the
    # offending entry looked for, by name, below (a scan of a large A costs about 5 % of its solves).
    A = real_array("A", A, ndim=3, finite=False)
    k = A.shape[0]
    n, m = _sizes(A)
    w = given_w = real_array("w", w, finite=False)
    if w.shape == (n,):
        w = w.reshape(1, n)
    elif w.shape != (k, n):
        raise ValueError(f"w must have shape ({k}, {n}) or ({n},) to match A of shape {A.shape}, got {w.shape}")
    lo, hi = limits(t_min, t_max, m)
    c = _cost(cost, m)
    chosen = _method(method, n, m)
    threads = thread_count(threads)
    warm_start = flag("warm_start", warm_start)
    config = _settings(settings)
    status = np.empty(k, dtype=np.int32)
    tensions = np.empty((k, m))
    objective = np.empty(k)
    residual = np.empty(k)
    if k:
        _core.solve_batch(A, w, lo, hi, c, chosen, int(threads), status, tensions, objective, residual,
                          *config._core_args, warm_start)
    if not k or (status == int(Status.INVALID_INPUT)).any():
        real_array("A", A)  # raise the ValueError naming the first non-finite entry
        real_array("w", given_w)
    return BatchResult(status, tensions, objective, residual, _core.method_name(chosen))
