"""Shared pytest options and fixtures.

    pytest --seed 7             # another set of random problems
    pytest --count-scale 10     # ten times as many random problems in every family (a long run)

Every random test derives its own generator from the seed and its test id, so a failure is
reproduced by rerunning the one test with the same --seed.
"""

from __future__ import annotations

import os
import sys
import zlib

import numpy as np
import pytest

sys.path.insert(0, os.path.dirname(__file__))  # make problems.py importable from every test file

DEFAULT_SEED = 20161


def pytest_addoption(parser):
    group = parser.getgroup("taut")
    group.addoption("--seed", type=int, default=DEFAULT_SEED, help=f"seed of the random problems (default {DEFAULT_SEED})")
    group.addoption(
        "--count-scale",
        type=float,
        default=1.0,
        help="multiplier on the number of random problems of every family (default 1)",
    )


@pytest.fixture(scope="session")
def base_seed(request) -> int:
    return int(request.config.getoption("--seed"))


@pytest.fixture(scope="session")
def count_scale(request) -> float:
    scale = float(request.config.getoption("--count-scale"))
    if not scale > 0:
        raise pytest.UsageError("--count-scale must be positive")
    return scale


@pytest.fixture
def seed(request, base_seed) -> int:
    """A seed for this test alone: the --seed and the test's id."""
    return int(np.random.SeedSequence([base_seed, zlib.crc32(request.node.nodeid.encode())]).generate_state(1)[0])


@pytest.fixture
def rng(seed) -> np.random.Generator:
    return np.random.default_rng(seed)


# Lines that tests want shown after the run (coverage tables and the like).
_SUMMARY_KEY = pytest.StashKey[list]()


@pytest.fixture
def report(request):
    """report(title, lines): print a block in the terminal summary at the end of the run."""
    store = request.config.stash.setdefault(_SUMMARY_KEY, [])

    def add(title: str, lines):
        store.append((title, list(lines)))

    return add


def pytest_terminal_summary(terminalreporter, exitstatus, config):
    for title, lines in config.stash.get(_SUMMARY_KEY, []):
        terminalreporter.section(title)
        for line in lines:
            terminalreporter.write_line(line)
