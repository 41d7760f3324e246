from pathlib import Path

import numpy as np
import pytest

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
