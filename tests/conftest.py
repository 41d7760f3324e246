import sys
from pathlib import Path

from common.workflow import pin_numerics

if "numpy" in sys.modules:
    raise RuntimeError("numpy was imported before tests/conftest.py could pin its kernels (pin_numerics)")
pin_numerics()  # the kernels every workflow job runs, so a test's own call computes what a job computed

import numpy as np  # noqa: E402
import pytest  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]


@pytest.fixture
def rng():
    return np.random.default_rng(12345)


@pytest.fixture
def repo():
    return ROOT


@pytest.fixture
def results_of(repo):
    """results/<paper>, failing (not skipping) when the workflow has not produced it."""

    def get(paper: str):
        path = repo / "results" / paper
        if not (path / "comparison.csv").exists():
            pytest.fail(f"results/{paper} is missing: run `snakemake all` first")
        return path

    return get
