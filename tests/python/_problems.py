"""Problems shared by the tests: random feasible ones, and independent reference solvers."""

import numpy as np
import quadprog
from scipy.optimize import linprog


def random_problem(rng, n, m):
    """A random n × m structure matrix (unit columns), limits in [1, 111] N and w = A·T for a T
    within them, so the problem is feasible."""
    A = rng.normal(size=(n, m))
    A /= np.linalg.norm(A, axis=0)
    lo = 1.0 + 10.0 * rng.random(m)
    hi = lo + 20.0 + 80.0 * rng.random(m)
    T = lo + (hi - lo) * rng.random(m)
    return A, A @ T, lo, hi


def reference_min_norm(A, w, lo, hi, weights=None, t_ref=None):
    """min ½ Σ (d_j (T_j − ref_j))² by quadprog (Goldfarb–Idnani, an independent implementation)."""
    n, m = A.shape
    d2 = np.ones(m) if weights is None else np.asarray(weights, float) ** 2
    ref = np.zeros(m) if t_ref is None else np.asarray(t_ref, float)
    C = np.hstack([A.T, np.eye(m), -np.eye(m)])
    b = np.concatenate([w, lo, -hi])
    return quadprog.solve_qp(np.diag(d2), d2 * ref, C, b, n)[0]


def reference_max_margin(A, w, lo, hi):
    """s* = max s, A·T = w, lo + s ≤ T ≤ hi − s, by scipy's HiGHS; variables (T, s)."""
    n, m = A.shape
    c = np.zeros(m + 1)
    c[-1] = -1.0
    A_ub = np.vstack([np.hstack([-np.eye(m), np.ones((m, 1))]), np.hstack([np.eye(m), np.ones((m, 1))])])
    b_ub = np.concatenate([-lo, hi])
    A_eq = np.hstack([A, np.zeros((n, 1))])
    r = linprog(c, A_ub=A_ub, b_ub=b_ub, A_eq=A_eq, b_eq=w, bounds=[(None, None)] * (m + 1), method="highs")
    assert r.status == 0, r.message
    return -r.fun, r.x[:m]


def plane_polygon(A, w, lo, hi, free):
    """The feasible polygon on the plane of the cables `free`, by brute force: every feasible
    intersection of two strip lines, deduplicated, sorted counter-clockwise. Returns (vertices
    (k, 2), tensions (k, m)) — numpy only, without taut."""
    n, m = A.shape
    basic = [j for j in range(m) if j not in free]
    B = np.linalg.solve(A[:, basic], np.column_stack([w, A[:, free]]))
    g = np.zeros(m)
    G = np.zeros((m, 2))  # T = g + G (x, y)
    g[basic] = B[:, 0]
    G[basic] = -B[:, 1:]
    G[free[0], 0] = G[free[1], 1] = 1.0
    lines = [(G[j], lo[j] - g[j]) for j in range(m)] + [(G[j], hi[j] - g[j]) for j in range(m)]
    pts = []
    for i in range(len(lines)):
        for k in range(i + 1, len(lines)):
            M = np.array([lines[i][0], lines[k][0]])
            if abs(np.linalg.det(M)) < 1e-12:
                continue
            p = np.linalg.solve(M, [lines[i][1], lines[k][1]])
            T = g + G @ p
            if np.all(T >= lo - 1e-9) and np.all(T <= hi + 1e-9) and not any(np.hypot(*(p - q)) < 1e-7 for q in pts):
                pts.append(p)
    if not pts:
        return np.empty((0, 2)), np.empty((0, m))
    P = np.array(pts)
    c = P.mean(axis=0)
    P = P[np.argsort(np.arctan2(P[:, 1] - c[1], P[:, 0] - c[0]))]
    return P, g + P @ G.T


def shoelace(P):
    """Area and area centroid of a counter-clockwise polygon (k ≥ 3)."""
    x, y = P[:, 0], P[:, 1]
    xs, ys = np.roll(x, -1), np.roll(y, -1)
    cross = x * ys - xs * y
    area = cross.sum() / 2
    return area, np.array([((x + xs) * cross).sum(), ((y + ys) * cross).sum()]) / (6 * area)
