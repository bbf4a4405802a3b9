"""The Python peers of ``taut reproduce``: the LP solvers a Python user would pick instead of taut.

Each peer solves the same problem as taut, ``min cᵀT  s.t.  A·T = w,  t_min ≤ T ≤ t_max``, one
problem at a time, in grid order, and is used the fastest way a user would call it:

- ``highspy``: one ``Highs`` object for the whole sequence, presolve off, output off. When only w
  changes (Table 2) the row bounds are changed in place; when A changes (Table 1) the model is
  passed again and the previous optimal basis set on it (a warm start), which is faster here than
  changing the 48 matrix entries one ``changeCoeff`` call at a time. The time inside ``run()`` is
  reported apart from the whole call: that part is HiGHS's own C++ work.
- ``scipy.optimize.linprog(method="highs")``: one call per problem (it has no warm start).

A peer whose package is missing is reported as skipped with the reason; nothing here raises for
that. highspy prints a banner on stdout when its first ``Highs`` object is made: it is sent to
/dev/null (at the file-descriptor level, since it is written from C++).
"""

from __future__ import annotations

import contextlib
import os
import sys
import time

import numpy as np


@contextlib.contextmanager
def _stdout_silenced():
    """Send whatever is written to file descriptor 1 (C or Python) to /dev/null."""
    sys.stdout.flush()
    saved = os.dup(1)
    devnull = os.open(os.devnull, os.O_WRONLY)
    try:
        os.dup2(devnull, 1)
        yield
    finally:
        sys.stdout.flush()
        os.dup2(saved, 1)
        os.close(saved)
        os.close(devnull)


class Skipped(Exception):
    """A peer that cannot run here; the message says why and how to get it."""


class HighsPeer:
    name = "highspy"
    label = "HiGHS (highspy)"
    settings = (
        "one Highs object; presolve off, output off; A unchanged: row bounds changed in place; "
        "A changed: model passed again with the previous optimal basis set (warm start)"
    )

    def __init__(self, t_min, t_max, cost):
        try:
            import highspy
        except ImportError as exc:
            raise Skipped(f"highspy is not installed (pip install highspy): {exc}") from None
        self._hs = highspy
        with _stdout_silenced():
            self._h = highspy.Highs()
        self._h.setOptionValue("output_flag", False)
        self._h.setOptionValue("presolve", "off")
        self.version = self._h.version() if hasattr(self._h, "version") else getattr(highspy, "__version__", "?")
        self._m = len(cost)
        self._t_min, self._t_max, self._cost = (np.asarray(v, dtype=float) for v in (t_min, t_max, cost))
        self._A = None
        self._basis = None
        self._rows = None

    def _lp(self, A, w):
        hs = self._hs
        n, m = A.shape
        lp = hs.HighsLp()
        lp.num_col_ = m
        lp.num_row_ = n
        lp.col_cost_ = self._cost
        lp.col_lower_ = self._t_min
        lp.col_upper_ = self._t_max
        lp.row_lower_ = w
        lp.row_upper_ = w
        lp.a_matrix_.format_ = hs.MatrixFormat.kColwise
        lp.a_matrix_.start_ = np.arange(0, n * m + 1, n, dtype=np.int32)
        lp.a_matrix_.index_ = np.tile(np.arange(n, dtype=np.int32), m)
        lp.a_matrix_.value_ = np.ascontiguousarray(A.T).ravel()
        return lp

    def solve(self, A, w):
        """(objective or NaN, seconds inside run()) for one problem."""
        h = self._h
        if self._A is not None and A.shape == self._A.shape and np.array_equal(A, self._A):
            h.changeRowsBounds(len(w), self._rows, w, w)
        else:
            h.passModel(self._lp(A, w))
            if self._basis is not None:
                h.setBasis(self._basis)
            self._A = A.copy()
            self._rows = np.arange(len(w), dtype=np.int32)
        start = time.perf_counter_ns()
        h.run()
        run_ns = time.perf_counter_ns() - start
        if h.getModelStatus() != self._hs.HighsModelStatus.kOptimal:
            self._basis = None
            return float("nan"), run_ns
        self._basis = h.getBasis()
        return float(h.getInfo().objective_function_value), run_ns


class ScipyPeer:
    name = "scipy"
    label = "scipy linprog (HiGHS)"
    settings = 'scipy.optimize.linprog(method="highs"), one call per problem (no warm start)'

    def __init__(self, t_min, t_max, cost):
        try:
            import scipy
            from scipy.optimize import linprog
        except ImportError as exc:
            raise Skipped(f"scipy is not installed (pip install scipy): {exc}") from None
        self.version = scipy.__version__
        self._linprog = linprog
        self._bounds = list(zip(np.asarray(t_min, float), np.asarray(t_max, float)))
        self._cost = np.asarray(cost, dtype=float)

    def solve(self, A, w):
        r = self._linprog(self._cost, A_eq=A, b_eq=w, bounds=self._bounds, method="highs")
        return (float(r.fun) if r.status == 0 else float("nan")), None


PEERS = (HighsPeer, ScipyPeer)
