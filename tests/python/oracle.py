"""The reference oracle of the trust tests: HiGHS (through scipy) and quadprog, each answer
re-verified before it is believed, with a tolerance ten times tighter than the one taut is held to.

For a problem  A·T = w,  t_min ≤ T ≤ t_max  (A of shape (n, m), cost c) the oracle finds:

* the margin  s* = max s  s.t.  A·T = w,  t_min + s ≤ T ≤ t_max − s  (T and s free;
  ``problems.max_margin_highs``). s* ≥ 0 exactly when the problem is feasible, and a negative s* says
  by how much it is not. The oracle brackets it, s_low ≤ s* ≤ s_high:
    s_low  = min_j min(T_j − t_min_j, t_max_j − T_j) at HiGHS's T, refined (``refine``), less T's
             distance to {A·T = w} (``distance_to_balance``);
    s_high = (h(d) − yᵀw)/‖d‖₁, d = Aᵀy, for HiGHS's multipliers y of A·T = w, with
             h(d) = Σ_j max(d_j t_min_j, d_j t_max_j): for T with margin s, yᵀw = dᵀT ≤ h(d) − s‖d‖₁
             (weak duality, any y), or the least half-width min_j (t_max_j − t_min_j)/2 if smaller
             (the dual may weight a cable's two limits against each other). A negative s_high is a
             Farkas certificate of infeasibility.
  A cable with t_min = t_max has margin 0 at every point, which would put every problem with one
  into the boundary band; its tension is fixed, so s* is measured on the other cables (their
  limits, A·T = w with the fixed tensions moved to the right-hand side). The max-margin objective
  itself is then 0 (``Oracle.max_margin``).
* the LP optimum  f* = min cᵀT  (``problems.highs``), bracketed f* ∈ [f_low, cᵀT]: T is HiGHS's,
  refined and on the limits; f_low = wᵀy + Σ_j min(d_j t_min_j, d_j t_max_j), d = c − Aᵀy (weak
  duality, any y), for HiGHS's y and for y re-solved on the cables strictly inside their limits.
* the min-norm optimum  T_qp = argmin ½‖T‖²  (``problems.min_norm_reference``, quadprog; where
  quadprog gives up, as Goldfarb–Idnani does on some degenerate sets, quadprog with the limits
  1e-9·scale wider), believed when, refined and on the limits, it balances w within
  ``ORACLE_RESIDUAL``, its KKT residual (``problems.min_norm_kkt_residual``, independent of any
  QP solver) is at most ``ORACLE_KKT`` and its distance to {A·T = w} at most ``ORACLE_GAP``·max(1, ‖T‖∞).

The brackets are computed in the form gap = Σ_j |d_j|·(slack of T_j against the limit d_j pushes
towards) + |y|ᵀ(|A·T − w| + its rounding), which has no cancellation and charges T's imbalance at
its worst (``imbalance``): with cond(A) = 1e8 a residual of 1e-14 can move the objective by 1e-7.
A reduced cost d_j within rounding of zero (|d_j| ≤ 64·ε·(|c_j| + (|A|ᵀ|y|)_j)) counts as zero: it
is zero at the exact optimum, and its rounding noise times a limit of 1e12 would otherwise swamp
the bound. Apart from that the brackets
are weak duality, so no trust in HiGHS is needed.

An answer is *sure* when its bracket is at most ``ORACLE_GAP`` times max(1, |value|) (the margin:
times max(scale, |s*|)); where it is not, the oracle is *unsure* of it, and the comparisons that
need it are counted as unsure rather than made against an answer that failed its own verification.
The verdict rules use s_low and s_high as the bounds they are, however wide the bracket.

scale = max(1, ‖T_lp‖∞) with T_lp the oracle's LP tensions: the size of the answer's tensions, not of
the limits, so that a limit of 1e12 N on tensions of 10 N does not widen the band in which either
verdict is allowed. When the LP is infeasible (or unsure), T_lp is the LP optimum of the problem with
its limits widened by |s_low|, the nearest feasible relaxation (and if HiGHS finds no tensions at
all, the largest limit). When the max-margin LP fails, s_high comes from the direct formula with the
left singular vectors of A as y.
"""

from __future__ import annotations

import math
from fractions import Fraction
from dataclasses import dataclass

import numpy as np

import problems as P

EPS = np.finfo(float).eps
TAUT_RESIDUAL = 1e-9  # the residual bound every success of taut must meet (relative, see residual_bound)
ORACLE_RESIDUAL = 1e-10  # the oracle's own
ORACLE_GAP = 1e-10  # the widest bracket of a sure answer (relative)
ORACLE_KKT = 1e-10  # the largest KKT residual of a sure min-norm answer
NOISE = 64.0  # reduced costs within NOISE·ε of their terms' size count as zero


def residual_bound(A, w, T, rel: float = TAUT_RESIDUAL) -> float:
    """What 'balances w' means: ‖A·T − w‖∞ ≤ rel·max(1 + ‖w‖∞, maxᵢ Σⱼ |Aᵢⱼ Tⱼ|)."""
    return rel * max(1.0 + float(np.max(np.abs(w))), float(np.max(np.abs(A) @ np.abs(T))))


def residual(A, w, T) -> float:
    return float(np.max(np.abs(A @ T - w)))


def balances(A, w, T, rel: float = TAUT_RESIDUAL) -> bool:
    return bool(np.all(np.isfinite(T))) and residual(A, w, T) <= residual_bound(A, w, T, rel)


def refine(A, w, T, lo, hi, rounds: int = 3):
    """T on its limits, then A·T = w re-solved (least squares) on the cables strictly inside them, a
    few rounds, each kept only if it lowers the residual. Only ever checked, never trusted."""
    T = np.clip(np.asarray(T, dtype=float), lo, hi)
    best = residual(A, w, T)
    for _ in range(rounds):
        inside = (T > lo) & (T < hi)
        if not inside.any() or best == 0.0:
            break
        step = np.linalg.lstsq(A[:, inside], w - A @ T, rcond=None)[0]
        trial = T.copy()
        trial[inside] += step
        trial = np.clip(trial, lo, hi)
        if not residual(A, w, trial) < best:
            break
        T, best = trial, residual(A, w, trial)
    return T


def _reduced(d, size):
    """d with the entries within rounding of zero set to zero (see the module docstring)."""
    return np.where(np.abs(d) <= NOISE * EPS * size, 0.0, d)


def product_rounding(A, w, T) -> np.ndarray:
    """A bound on the rounding error of A·T − w as computed: (m + 1)·ε·(|A|·|T| + |w|), 2ε spare."""
    return (A.shape[1] + 3) * EPS * (np.abs(A) @ np.abs(T) + np.abs(w))


def imbalance(A, w, T, y) -> float:
    """|y|ᵀ(|A·T − w| + its rounding): what T's imbalance can be worth in a dual bound. T does not
    balance w exactly, so cᵀT is an upper bound on f* only up to this (and s_low a lower bound on s*);
    with a large y (near-singular A) it keeps the bracket honest."""
    return float(np.abs(y) @ (np.abs(A @ T - w) + product_rounding(A, w, T)))


def distance_to_balance(A, w, T) -> float:
    """An upper bound on how far T is from {T : A·T = w} (2-norm): (‖A·T − w‖₂ + its rounding)/σ_min(A)."""
    rounding = product_rounding(A, w, T)
    sigma_min = float(np.linalg.svd(A, compute_uv=False)[-1])
    return math.inf if sigma_min == 0.0 else float(np.linalg.norm(np.abs(A @ T - w) + rounding)) / sigma_min


def lp_gap(A, w, c, lo, hi, T, y) -> float:
    """The bracket of f* from T (within the limits) and y: cᵀT − f_low(y) =
    Σ_j (d_j T_j − min(d_j lo_j, d_j hi_j)) + yᵀ(A·T − w), the last term bounded by ``imbalance``."""
    d = _reduced(c - A.T @ y, np.abs(c) + np.abs(A).T @ np.abs(y))
    slack = np.where(d > 0, T - lo, hi - T)
    return float(np.sum(np.abs(d) * slack) + imbalance(A, w, T, y))


def margin_upper(A, w, lo, hi, T, y) -> float:
    """s_high(y) = (h(d) − yᵀw)/‖d‖₁, d = Aᵀy, written Σ_j |d_j| σ_j + yᵀ(A·T − w) over ‖d‖₁ with σ_j
    the distance of T_j to the limit d_j pushes towards; +inf when d is zero."""
    half_width = float(np.min(hi - lo)) / 2.0
    d = _reduced(A.T @ y, np.abs(A).T @ np.abs(y))
    norm = float(np.sum(np.abs(d)))
    if norm == 0.0:  # yᵀA = 0: yᵀw ≠ 0 (beyond rounding) means no T balances w at all
        off = float(y @ (A @ T - w))
        return -math.inf if abs(off) > NOISE * EPS * float(np.abs(y) @ (np.abs(A) @ np.abs(T) + np.abs(w))) else half_width
    sigma = np.where(d > 0, hi - T, T - lo)
    return min(half_width, float((np.sum(np.abs(d) * sigma) + imbalance(A, w, T, y)) / norm))


def margin_upper_direct(A, w, lo, hi, y) -> float:
    """s_high(y) = (h(d) − yᵀw)/‖d‖₁ without a T (when HiGHS gives none), its rounding added."""
    half_width = float(np.min(hi - lo)) / 2.0
    d = _reduced(A.T @ y, np.abs(A).T @ np.abs(y))
    h = np.maximum(d * lo, d * hi)
    rounding = (A.shape[1] + 3) * EPS * float(np.sum(np.abs(h)) + np.abs(y) @ np.abs(w))
    excess = float(np.sum(h) - y @ w)
    norm = float(np.sum(np.abs(d)))
    if norm == 0.0:  # yᵀA = 0: yᵀw ≠ 0 (beyond rounding) means no T balances w at all
        return -math.inf if abs(excess) > rounding else half_width
    return min(half_width, (excess + rounding) / norm)


@dataclass
class Oracle:
    """The oracle's answers for one problem; see the module docstring."""

    margin_low: float  # s_low (−inf when unsure)
    margin_high: float  # s_high (+inf when unsure)
    margin_T: np.ndarray | None  # the refined max-margin tensions of the cables that are not fixed
    lp_status: str  # "optimal", "infeasible" or "unsure"
    lp_objective: float  # cᵀT_lp (NaN unless optimal)
    lp_T: np.ndarray | None
    qp_T: np.ndarray | None  # min-norm tensions (None unless sure)
    scale: float
    note: str = ""  # why something is unsure
    fixed_cable: bool = False  # some cable has t_min = t_max: the max-margin objective is 0

    @property
    def margin(self) -> float:
        """s* (the refined primal value; within the sure bracket when margin_sure)."""
        return self.margin_low

    @property
    def margin_sure(self) -> bool:
        width = self.margin_high - self.margin_low
        return math.isfinite(width) and width <= ORACLE_GAP * max(self.scale, abs(self.margin_low))

    @property
    def margin_precise(self) -> bool:
        """The max-margin objective is sure to the precision of its comparison (relative to max(1, |s*|))."""
        width = self.margin_high - self.margin_low
        return self.fixed_cable or (math.isfinite(width) and width <= ORACLE_GAP * max(1.0, abs(self.margin_low)))

    @property
    def max_margin(self) -> float:
        """The optimum of the max-margin objective, min_j min(T_j − t_min_j, t_max_j − T_j)."""
        return 0.0 if self.fixed_cable else self.margin_low

    @property
    def qp_objective(self) -> float:
        return float("nan") if self.qp_T is None else 0.5 * float(self.qp_T @ self.qp_T)

    def clearly_feasible(self, level: float = 1e-6) -> bool:
        """s* > level·scale for sure."""
        return self.margin_low > level * self.scale

    def clearly_infeasible(self, level: float = 1e-6) -> bool:
        """s* < −level·scale for sure."""
        return self.margin_high < -level * self.scale

    def surely_above(self, level: float) -> bool:
        """s* ≥ level·scale for sure (then INFEASIBLE is false)."""
        return self.margin_low >= level * self.scale


def _margin(A, w, lo, hi):
    ref = P.max_margin_highs(A, w, lo, hi)
    for method in ("highs-ds", "highs-ipm"):  # on near-singular A HiGHS's default sometimes gives up
        if ref.status == "optimal":
            break
        ref = P.max_margin_highs(A, w, lo, hi, method=method, bounded=True, time_limit=5.0)
    if ref.status != "optimal":
        # no T at all: bound s* from above with the left singular vectors of A as y (direct formula)
        U = np.linalg.svd(A)[0]
        high = min(margin_upper_direct(A, w, lo, hi, y) for u in U.T for y in (u, -u))
        return -math.inf, high, None, f"max-margin LP: {ref.message}"
    T = refine(A, w, ref.x, np.full_like(lo, -np.inf), np.full_like(hi, np.inf))
    # the margin of T less how far T may be from balancing w: a lower bound on s* whatever T's residual
    low = float(np.min(np.minimum(T - lo, hi - T))) - distance_to_balance(A, w, T)
    note = "" if math.isfinite(low) else "max-margin T: no lower bound (σ_min(A) = 0)"
    high = min(margin_upper(A, w, lo, hi, T, y) for y in (ref.duals, -ref.duals))
    return low, high, T, note


def _lp(A, w, lo, hi, c):
    """(status, objective, T, gap, note) of min cᵀT; gap the width of the bracket."""
    ref = P.highs(A, w, lo, hi, c)
    if ref.status == "infeasible":
        return "infeasible", math.nan, None, math.inf, ""
    if ref.status != "optimal":
        return "unsure", math.nan, None, math.inf, f"LP: {ref.message}"
    T = refine(A, w, ref.x, lo, hi)
    if not balances(A, w, T, ORACLE_RESIDUAL):
        return "unsure", math.nan, None, math.inf, f"LP T does not balance w (residual {residual(A, w, T):.3g})"
    candidates = [ref.duals, -ref.duals]
    inside = (T > lo) & (T < hi)
    if inside.any():
        candidates.append(np.linalg.lstsq(A[:, inside].T, c[inside], rcond=None)[0])
    gap = min(lp_gap(A, w, c, lo, hi, T, y) for y in candidates)
    return "optimal", float(c @ T), T, gap, ""


def _min_norm(A, w, lo, hi, scale):
    T = P.min_norm_reference(A, w, lo, hi)
    if T is None:  # Goldfarb–Idnani gives up on some degenerate sets: limits 1e-9·scale wider, then refined
        widen = 1e-9 * scale
        T = P.min_norm_reference(A, w, lo - widen, hi + widen)
    if T is None:
        return None, "quadprog found no solution"
    T = refine(A, w, T, lo, hi)
    if not balances(A, w, T, ORACLE_RESIDUAL):
        return None, f"min-norm T does not balance w (residual {residual(A, w, T):.3g})"
    kkt = P.min_norm_kkt_residual(A, T, lo, hi)
    if not kkt <= ORACLE_KKT:
        return None, f"min-norm KKT residual {kkt:.3g}"
    off = distance_to_balance(A, w, T)  # the minimiser may be this far (near-singular A: 1e-14 × 1e8)
    if not off <= ORACLE_GAP * max(1.0, float(np.max(np.abs(T)))):
        return None, f"min-norm T known only to {off:.3g} (residual over σ_min(A))"
    return T, ""


def oracle(A, w, t_min, t_max, cost, min_norm: bool = True) -> Oracle:
    A = np.asarray(A, dtype=float)
    m = A.shape[1]
    lo = np.array(np.broadcast_to(t_min, (m,)), dtype=float)
    hi = np.array(np.broadcast_to(t_max, (m,)), dtype=float)
    c = np.array(np.broadcast_to(cost, (m,)), dtype=float)
    notes = []
    fixed = lo == hi
    free = ~fixed if fixed.any() and not fixed.all() else np.ones(m, dtype=bool)
    s_low, s_high, T_mm, note = _margin(A[:, free], w - A[:, ~free] @ lo[~free], lo[free], hi[free])
    notes.append(note)
    status, f, T_lp, gap, note = _lp(A, w, lo, hi, c)
    if status == "optimal" and not gap <= ORACLE_GAP * max(1.0, abs(f)):
        status, note = "unsure", f"LP bracket {gap:.3g} wide"
    if status == "optimal" and s_high < -ORACLE_GAP * max(1.0, float(np.max(np.abs(T_lp)))):
        status, note = "unsure", f"LP optimal but s_high = {s_high:.3g} < 0"  # beyond rounding
    if status == "infeasible" and not s_high < 0.0:
        status, note = "unsure", f"LP infeasible without a certificate (s_high = {s_high:.3g})"
    notes.append(note)
    if T_lp is not None:  # HiGHS's optimum, balancing w (sure or not, it sizes the answer)
        scale = max(1.0, float(np.max(np.abs(T_lp))))
    else:
        widen = abs(s_low) if math.isfinite(s_low) else 0.0
        relaxed = P.highs(A, w, lo - widen, hi + widen, c)
        if relaxed.feasible:
            scale = max(1.0, float(np.max(np.abs(relaxed.x))))
        else:
            # no tensions from HiGHS at all: the limits size the problem
            T_any = np.concatenate([lo, hi]) if T_mm is None else T_mm
            scale = max(1.0, float(np.max(np.abs(T_any))))
            notes.append("no relaxed LP for the scale")
    T_qp = None
    if min_norm and s_high >= -ORACLE_GAP * scale:  # feasible, or infeasible by rounding only
        T_qp, note = _min_norm(A, w, lo, hi, scale)
        notes.append(note)
    return Oracle(s_low, s_high, T_mm, status, f if status == "optimal" else math.nan,
                  T_lp if status == "optimal" else None, T_qp, scale, "; ".join(n for n in notes if n), bool(fixed.any()))


# --------------------------------------------------------------------------------------------------
# What must hold for every answer of taut (issue 9's acceptance), checked against the oracle.

RULES = {
    "verify": "a success has every tension within [t_min, t_max] exactly and ‖A·T − w‖∞ within residual_bound",
    "nan": "a failure has NaN tensions",
    "false-infeasible": "INFEASIBLE only when s* < 1e-9·scale",
    "no-verdict": "s* > 1e-6·scale: a success (heuristics: or METHOD_FAILED; near-singular: or ILL_CONDITIONED; "
                  "numerical rank < n: or RANK_DEFICIENT)",
    "missed-infeasible": "s* < −1e-6·scale: INFEASIBLE (heuristics: or METHOD_FAILED; near-singular: or ILL_CONDITIONED; "
                         "numerical rank < n: or RANK_DEFICIENT)",
    "objective": "exact methods within 1e-9·max(1, |reference|) of the oracle (min-norm: the tensions too; max-margin: of max(1, |s*|, 1e-6·‖T‖∞), the margin being a difference of tensions)",
    "contradicts": "no INFEASIBLE where another method's success verifies (in the band too: one verdict per problem)",
    "certificate": "INFEASIBLE comes with result.certificate, a Farkas vector y that proves it here (exact "
                   "rational sums on the float64 data): y·w lies outside the range of (Aᵀy)·T over the box; any "
                   "other status has none",
}
FEASIBLE_LEVEL = 1e-6  # s* above this (× scale): clearly feasible
INFEASIBLE_BAND = 1e-9  # INFEASIBLE is allowed below this (× scale): the honest boundary band
OBJECTIVE_TOL = 1e-9
HEURISTICS = ("closed-form", "improved-closed-form")  # may fail with METHOD_FAILED on any problem
LP_METHODS = ("auto", "ouyang-shang", "simplex", "interval")


def ill_conditioned_status():
    """Status.ILL_CONDITIONED ("too ill-conditioned to decide") where the core has it, else None."""
    import taut

    return getattr(taut.Status, "ILL_CONDITIONED", None)


@dataclass
class Finding:
    violations: list  # [(rule, text)]
    error: float = math.nan  # relative objective error against the oracle (NaN when not compared)
    unsure: bool = False  # the oracle could not give what a check needed (a verdict or a reference)


def verifies(A, w, t_min, t_max, result) -> bool:
    """A success whose tensions are within the limits exactly and balance w (RULES["verify"])."""
    T = np.asarray(result.tensions)
    return (result.ok and bool(np.all(np.isfinite(T))) and bool(np.all((T >= t_min) & (T <= t_max)))
            and balances(np.asarray(A, dtype=float), w, T))


def check(A, w, t_min, t_max, cost, o: Oracle, method: str, result, ill_conditioned_allowed: bool,
          verified_elsewhere: str | None = None) -> Finding:
    """The rules of RULES for one answer of one method; verified_elsewhere names another method
    whose success on the same problem verifies, if any."""
    import taut

    A = np.asarray(A, dtype=float)
    m = A.shape[1]
    lo = np.broadcast_to(np.asarray(t_min, dtype=float), (m,))
    hi = np.broadcast_to(np.asarray(t_max, dtype=float), (m,))
    c = np.broadcast_to(np.asarray(cost, dtype=float), (m,))
    status, T = result.status, np.asarray(result.tensions)
    out = Finding([])
    ill = ill_conditioned_status()
    honest = {taut.Status.METHOD_FAILED} if method in HEURISTICS else set()
    if ill is not None and ill_conditioned_allowed:
        honest.add(ill)
    if np.linalg.matrix_rank(A) < A.shape[0]:  # numpy's tolerance, σ_max·max(n, m)·ε: rank deficient in fact
        honest.add(taut.Status.RANK_DEFICIENT)
    if result.ok:
        if T.shape != (m,) or not np.all(np.isfinite(T)):
            out.violations.append(("verify", f"tensions {T.tolist()}"))
        else:
            bad = np.flatnonzero((T < lo) | (T > hi))
            if bad.size:
                j = int(bad[0])
                out.violations.append(("verify", f"T[{j}] = {T[j]!r} outside [{lo[j]!r}, {hi[j]!r}] ({bad.size} cables)"))
            if not balances(A, w, T):
                out.violations.append(("verify", f"‖A·T − w‖∞ = {residual(A, w, T):.3g} > {residual_bound(A, w, T):.3g}"))
    elif not np.all(np.isnan(T)):
        out.violations.append(("nan", f"{status.name} with tensions {T.tolist()}"))
    # s_low and s_high are bounds whatever the bracket's width: the verdict rules use them as such,
    # and are unsure only where a wide bracket leaves the problem's side undecided
    out.unsure = not o.margin_sure and not (o.clearly_feasible(FEASIBLE_LEVEL) or o.clearly_infeasible(FEASIBLE_LEVEL))
    s = f"s* in [{o.margin_low:.6g}, {o.margin_high:.6g}], scale {o.scale:.6g}"
    if status == taut.Status.INFEASIBLE and o.surely_above(INFEASIBLE_BAND):
        out.violations.append(("false-infeasible", f"INFEASIBLE, {s}"))
    if status == taut.Status.INFEASIBLE and verified_elsewhere:
        out.violations.append(("contradicts", f"INFEASIBLE, but {verified_elsewhere}'s answer verifies"))
    if o.clearly_feasible(FEASIBLE_LEVEL) and not result.ok and status not in honest:
        out.violations.append(("no-verdict", f"{status.name}, {s}"))
    if o.clearly_infeasible(FEASIBLE_LEVEL) and status != taut.Status.INFEASIBLE and status not in honest:
        out.violations.append(("missed-infeasible", f"{status.name}, {s}"))
    y = getattr(result, "certificate", None)
    if status == taut.Status.INFEASIBLE and (y is None or not farkas_gap(A, w, lo, hi, y) > 0.0):
        out.violations.append(("certificate", "INFEASIBLE without a certificate" if y is None
                               else f"certificate {np.asarray(y).tolist()} proves nothing here"))
    if status != taut.Status.INFEASIBLE and y is not None:
        out.violations.append(("certificate", f"{status.name} with a certificate"))
    if result.ok and T.shape == (m,) and np.all(np.isfinite(T)):
        if method in LP_METHODS:
            if o.lp_status != "optimal":
                out.unsure = True
            else:
                out.error = abs(float(c @ T) - o.lp_objective) / max(1.0, abs(o.lp_objective))
                if not out.error <= OBJECTIVE_TOL:
                    out.violations.append(("objective", f"cᵀT = {float(c @ T)!r}, oracle {o.lp_objective!r}"))
        elif method == "min-norm":
            if o.qp_T is None:
                out.unsure = True
            else:
                f = 0.5 * float(T @ T)
                out.error = abs(f - o.qp_objective) / max(1.0, o.qp_objective)
                dev = float(np.max(np.abs(T - o.qp_T))) / max(1.0, float(np.max(np.abs(o.qp_T))))
                if not out.error <= OBJECTIVE_TOL:
                    out.violations.append(("objective", f"½‖T‖² = {f!r}, quadprog {o.qp_objective!r}"))
                if not dev <= OBJECTIVE_TOL:
                    out.violations.append(("objective", f"tensions off quadprog's by {dev:.3g} (relative)"))
        elif method == "max-margin" and not o.margin_precise:
            out.unsure = True
        elif method == "max-margin":
            margin = float(np.min(np.minimum(T - lo, hi - T)))
            # The margin is a difference of tensions: its rounding is relative to them, ~ε·‖T‖∞, so
            # the comparison is relative to max(1, |s*|, 1e-6·‖T‖∞) (1e-9 of that is ~5ε·‖T‖∞).
            out.error = abs(margin - o.max_margin) / max(1.0, abs(o.max_margin), 1e-6 * float(np.max(np.abs(T))))
            if not out.error <= OBJECTIVE_TOL:
                out.violations.append(("objective", f"margin {margin!r}, oracle {o.max_margin!r}"))
    return out


def farkas_gap(A, w, t_min, t_max, y) -> float:
    """How far y·w lies outside the range of (Aᵀy)·T over t_min ≤ T ≤ t_max, in exact rational
    arithmetic on the float64 data (no rounding, so no bound on it either): > 0 proves that no T
    within the limits has A·T = w."""
    A = np.asarray(A, dtype=float)
    n, m = A.shape
    w = np.asarray(w, dtype=float)
    lo = np.broadcast_to(np.asarray(t_min, dtype=float), (m,))
    hi = np.broadcast_to(np.asarray(t_max, dtype=float), (m,))
    y = np.asarray(y, dtype=float)
    if y.shape != (n,) or not (np.all(np.isfinite(y)) and np.all(np.isfinite(A)) and np.all(np.isfinite(w))):
        return float("nan")
    y = [Fraction(float(v)) for v in y]
    yw = sum(Fraction(float(w[i])) * y[i] for i in range(n))
    top = bottom = Fraction(0)
    for j in range(m):
        g = sum(Fraction(float(A[i, j])) * y[i] for i in range(n))
        low, high = g * Fraction(float(lo[j])), g * Fraction(float(hi[j]))
        top += max(low, high)
        bottom += min(low, high)
    return float(max(yw - top, bottom - yw))


def verified_by(A, w, t_min, t_max, results: dict) -> str | None:
    """A method whose success verifies (``verifies``), if any, of results (method → taut.Result)."""
    return next((m for m, r in results.items() if verifies(A, w, t_min, t_max, r)), None)


def check_all(A, w, t_min, t_max, cost, o: Oracle, results: dict, ill_conditioned_allowed: bool) -> dict:
    """``check`` for every answer of results (method → taut.Result) to one problem: method → Finding."""
    m = np.asarray(A).shape[1]
    lo = np.broadcast_to(np.asarray(t_min, dtype=float), (m,))
    hi = np.broadcast_to(np.asarray(t_max, dtype=float), (m,))
    elsewhere = verified_by(A, w, lo, hi, results)
    return {method: check(A, w, t_min, t_max, cost, o, method, r, ill_conditioned_allowed,
                          None if elsewhere == method else elsewhere)
            for method, r in results.items()}
