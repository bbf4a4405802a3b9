"""taut: exact, real-time cable tensions for cable-driven parallel robots.

    >>> import taut
    >>> robot = taut.Robot.load(taut.model_path("ouyang-shang-2016"))
    >>> A = robot.structure_matrix([0.5, 0.5, 0.5], taut.rotation_zyx(0.0349, 0.0524, 0.0175))
    >>> result = taut.solve(A, [5.0, 5.5, 5.0, 0.5, 0.4, 0.5], robot.t_min, robot.t_max)
    >>> result.status, result.tensions
"""

from ._core import __version__
from .kinematics import euler_zyx, rotation_zyx
from .motion import Motion, Spline, angular_velocity_euler, angular_velocity_zyx
from .robot import CableRuns, Robot, RobotFileError, model_path, shipped_models
from .sag import sag_min_tensions
from .solver import BatchResult, Info, Result, Settings, Status, methods, solve, solve_batch, status_message
from .realtime import Solver, limit_shortfall
from .polygon import FeasiblePolygon, PolygonKind, feasible_polygon
from .trajectory import Continuity, TrajectoryResult, continuity, solve_sequence, solve_trajectory
from .workspace import Grid, WorkspaceResult, WorkspaceTooLarge, plot_workspace, workspace, wrench_box
from .family import Family, FamilyError, InvalidDesign
from .study import Evaluation, StudyError, study  # dask, pandas and pyarrow are imported only when a study runs
from .kinematics import ForwardKinematicsResult, ForwardKinematicsStatus, forward_kinematics
from .interference import InterferenceResult, interference
from . import figures  # matplotlib is imported only when a figure is drawn
from . import html  # plotly is imported only when a view is written

__all__ = [
    "__version__",
    "angular_velocity_euler",
    "angular_velocity_zyx",
    "BatchResult",
    "CableRuns",
    "Continuity",
    "Evaluation",
    "Family",
    "FamilyError",
    "FeasiblePolygon",
    "ForwardKinematicsResult",
    "ForwardKinematicsStatus",
    "Grid",
    "Info",
    "InvalidDesign",
    "Motion",
    "InterferenceResult",
    "PolygonKind",
    "Result",
    "Robot",
    "RobotFileError",
    "Settings",
    "Solver",
    "Spline",
    "Status",
    "StudyError",
    "TrajectoryResult",
    "WorkspaceResult",
    "WorkspaceTooLarge",
    "continuity",
    "euler_zyx",
    "feasible_polygon",
    "limit_shortfall",
    "figures",
    "forward_kinematics",
    "interference",
    "methods",
    "model_path",
    "plot_workspace",
    "rotation_zyx",
    "sag_min_tensions",
    "shipped_models",
    "solve",
    "solve_batch",
    "solve_sequence",
    "solve_trajectory",
    "status_message",
    "study",
    "workspace",
    "wrench_box",
]
