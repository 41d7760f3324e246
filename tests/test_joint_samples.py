"""Seed rows are total over the declared ranges: a Latin hypercube of each paper's assumptions, moved
jointly (``common.sampling``), runs through the paper's seed row without raising, and every closed-loop run
it summarises has an outcome. p4's joint samples, at minutes a row, are left to its consistency analysis."""

from importlib import import_module

import numpy as np
import pytest
import yaml

from common.config import load_paper_config
from common.outcomes import OUTCOMES
from common.sampling import joint_samples, sampled_configs
from papers.robustness_registry import SWEPT

#: samples per paper: a handful of seconds-long rows each, drawn with a fixed seed
SAMPLES = 4
DESIGN_SEED = 20261223
JOINT = ("p1_kmpc", "p2_narx_fuzzy", "p3_dc_motor")


def assumptions_of(repo, paper: str) -> list[dict]:
    return yaml.safe_load((repo / "papers" / paper / "published.yaml").read_text())["assumptions"]


def test_a_latin_hypercube_keeps_every_value_in_its_range_and_fills_every_stratum(repo):
    assumptions = assumptions_of(repo, "p3_dc_motor")
    samples = joint_samples(assumptions, 8, DESIGN_SEED)
    for a in assumptions:
        values = np.array([s[a["key"]] for s in samples], float)
        low, high = a["range"]
        assert np.all((low <= values) & (values <= high)), a["id"]
        if isinstance(a["value"], int):
            assert all(isinstance(s[a["key"]], int) for s in samples), a["id"]
        else:  # one draw in each eighth of the range
            strata = np.floor((values - low) / (high - low) * 8).clip(0, 7)
            assert sorted(strata) == list(range(8)), a["id"]
    assert joint_samples(assumptions, 8, DESIGN_SEED) == samples  # the design's seed fixes it


@pytest.mark.parametrize("paper", JOINT)
def test_the_seed_row_runs_on_joint_samples_of_the_declared_assumptions(repo, paper):
    cfg = load_paper_config(repo / "papers" / paper)
    seed_row = import_module(SWEPT[paper]["module"]).seed_row
    for sampled in sampled_configs(cfg, assumptions_of(repo, paper), SAMPLES, DESIGN_SEED):
        row = seed_row(sampled, cfg["seed"])
        outcomes = [r for runs in row["outcomes"].values() for r in runs.values()]
        assert outcomes and all(r["outcome"] in OUTCOMES for r in outcomes), paper
