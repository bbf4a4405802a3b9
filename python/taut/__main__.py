"""`python -m taut`: the `taut` command (pyproject's console script, taut.cli:main)."""

import sys

from .cli import main

sys.exit(main())
