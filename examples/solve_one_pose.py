"""Solve one pose of the paper's robot (Ouyang & Shang 2016, section 5) from Python.

The C++ twin is solve_one_pose.cpp; both print the same tensions.
"""

import numpy as np

import taut

robot = taut.Robot.load(taut.model_path("ouyang-shang-2016"))
R = taut.rotation_zyx(*np.radians([2.0, 3.0, 1.0]))
A = robot.structure_matrix([0.5, 0.5, 0.5], R)
w = [5.0, 5.5, 5.0, 0.5, 0.4, 0.5]  # Table 1's first wrench, used as w of A·T = w

result = taut.solve(A, w, robot.t_min, robot.t_max, method="ouyang-shang")
print(f"taut {taut.__version__}, method {result.method}: {result.message}")
if not result.ok:
    raise SystemExit(1)
for i, t in enumerate(result.tensions):
    print(f"T{i + 1} = {t:.6f} N")
print(f"sum = {result.objective:.6f} N, residual = {result.residual:.1e}")
