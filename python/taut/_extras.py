"""Optional dependencies: one message, with the install line, when one is missing.

The core (solve, robots, trajectories, workspaces) needs only numpy and pyyaml. Pictures need
matplotlib (the ``plot`` extra), the interactive HTML views plotly (the ``html`` extra), design
studies (``taut.study``) dask.distributed, pandas and pyarrow (the ``study`` extra).
"""

from __future__ import annotations

import importlib

#: module: (the extra that installs it, the pip package)
EXTRAS = {"matplotlib": ("plot", "matplotlib"), "plotly": ("html", "plotly"), "distributed": ("study", "'dask[distributed]'"),
          "pandas": ("study", "pandas"), "pyarrow": ("study", "pyarrow")}


class MissingExtra(ImportError):
    """An optional dependency is not installed; the message says what needs it and how to install it."""


def install_line(module: str) -> str:
    extra, package = EXTRAS[module]
    return f"pip install {package} (or pip install '.[{extra}]' in taut's source folder)"


def require(module: str, purpose: str):
    """The module, imported; MissingExtra naming ``purpose`` and the install line if it is missing."""
    try:
        return importlib.import_module(module)
    except ImportError:
        raise MissingExtra(f"{purpose} needs {module}, which is not installed: {install_line(module)}") from None


def available(module: str) -> bool:
    try:
        importlib.import_module(module)
    except ImportError:
        return False
    return True
