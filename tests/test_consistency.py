"""The consistency analysis (common/consistency.py): its design, its two rules on a synthetic set with a known
answer, and a sample's row in the sweep equal to the paper's seed row called directly at that sample."""

import json
import math
from importlib import import_module

import numpy as np
import pytest
import yaml

from common.config import load_paper_config
from common.consistency import (
    calibration_rows,
    claim_rows,
    consistent_sets,
    count_rows,
    design,
    distance,
    held_out_rows,
    lost_run_rows,
    split_rows,
)
from common.outcomes import COMPLETED, DIVERGED
from common.overlays import apply_changes
from common.sampling import prior_kind
from common.workflow import sections
from papers.robustness_registry import SWEPT, consistency_row_files, consistency_samples

WIDE = {"id": "wide", "key": "plant.wide", "value": 0.1, "range": [0.01, 1.0]}
NARROW = {"id": "narrow", "key": "plant.narrow", "value": 2.0, "range": [1.0, 4.0]}
COUNT = {"id": "count", "key": "plant.count", "value": 2, "range": [1, 4]}


def test_the_design_is_its_seeds_and_draws_each_prior_in_strata():
    """Ten samples: the same design from the same seed, another from another; every value in its range;
    the log-uniform one in each tenth of its log range once, the uniform one in each tenth of its range
    once, the integer one on integers; every sample at a seed of its own."""
    samples = design([WIDE, NARROW, COUNT], 10, 7)
    assert samples == design([WIDE, NARROW, COUNT], 10, 7) != design([WIDE, NARROW, COUNT], 10, 8)
    assert [prior_kind(a) for a in (WIDE, NARROW, COUNT)] == ["log_uniform", "uniform", "integer"]
    wide = np.array([s["changes"]["plant.wide"] for s in samples])
    narrow = np.array([s["changes"]["plant.narrow"] for s in samples])
    decades = (np.log(wide) - np.log(0.01)) / (np.log(1.0) - np.log(0.01))
    assert sorted(np.floor(decades * 10)) == list(range(10))
    assert sorted(np.floor((narrow - 1.0) / 3.0 * 10)) == list(range(10))
    assert all(isinstance(s["changes"]["plant.count"], int) and 1 <= s["changes"]["plant.count"] <= 4
               for s in samples)  # fmt: skip
    assert len({s["seed"] for s in samples}) == 10


def _number(nid: str, value: float) -> dict:
    where = {"table": "t", "row": nid, "column": "v"}
    return {"id": nid, "value": value, "role": "check", "reproduced": where}


def _row(values: dict, outcome: str = "completed") -> dict:
    return {"tables": {"t": {k: {"v": v} for k, v in values.items()}},
            "outcomes": {"t": {"h": {"outcome": outcome, "reason": ""}}}}  # fmt: skip


NUMBERS = [_number("a", 10.0), _number("b", 1.0), _number("h", 5.0)]
SPEC = {"calibration": ["a", "b"], "held_out": ["h"], "closest_fraction": 0.5, "distance_cap": math.log(10)}
ROWS = [
    _row({"a": 10.0, "b": 1.0, "h": 5.0}),  # at the published values: distance 0, in band, h reproduced
    _row({"a": 15.0, "b": 1.5, "h": 9.0}),  # both 1.5 times: same order, distance ln 1.5, h of the same order
    _row({"a": 30.0, "b": 1.0, "h": 5.5}),  # a three times off: out of band, distance ln 3 / 2, h reproduced
    _row({"a": math.nan, "b": 1.0, "h": 5.0}, "diverged"),  # no a: distance ln 10 / 2 (capped), out of band
]


def test_the_two_rules_on_a_set_with_a_known_answer():
    calibration, held_out = split_rows(NUMBERS, SPEC)
    assert [distance(calibration, r, SPEC["distance_cap"]) for r in ROWS] == pytest.approx(
        [0.0, math.log(1.5), math.log(3) / 2, math.log(10) / 2])
    sets = consistent_sets(calibration, ROWS, SPEC)
    assert sets == {"band": [0, 1], "closest": [0, 1]}
    assert consistent_sets(calibration, ROWS, {**SPEC, "closest_fraction": 0.75})["closest"] == [0, 1, 2]
    (h,) = held_out_rows(held_out, ROWS, ROWS[2], sets)
    assert h["default"] == "reproduced" and h["all_samples"].startswith("3 of 4")
    assert h["consistent_band"].startswith("1 of 2") and h["any_consistent_reproduces"] == "yes"
    a, b = calibration_rows(calibration, ROWS, ROWS[0], sets)
    assert a["all_samples"].startswith("2 of 4") and b["all_samples"].startswith("4 of 4")  # a: 10 and 15
    assert a["default"] == "reproduced" and a["consistent_closest"].startswith("2 of 2")
    (count,) = count_rows(ROWS, sets)
    assert count["all_samples"] == "4 run, 1 with a run diverged or failed"


def test_a_claim_is_counted_on_the_consistent_plants():
    claim = {"id": "h_below_6", "text": "", "uses": {"h": {"table": "t", "row": "h", "column": "v"}},
             "holds_if": "h < 6", "margin": "6 - h"}  # fmt: skip
    calibration, _ = split_rows(NUMBERS, SPEC)
    (row,) = claim_rows([claim], ROWS, ROWS[0], consistent_sets(calibration, ROWS, SPEC))
    assert row["default"] == "holds"
    assert row["all_samples"].startswith("2 of 4")  # the diverged sample's run counts as failing it
    assert row["consistent_band"].startswith("1 of 2") and row["consistent_closest"].startswith("1 of 2")


def test_every_check_row_is_on_one_side_exactly_once():
    with pytest.raises(ValueError, match="missing"):
        split_rows(NUMBERS, {**SPEC, "held_out": []})
    with pytest.raises(ValueError, match="twice"):
        split_rows(NUMBERS, {**SPEC, "held_out": ["h", "a"]})
    with pytest.raises(ValueError, match="not check rows"):
        split_rows(NUMBERS, {**SPEC, "held_out": ["h", "z"]})


def test_a_samples_row_in_the_sweep_is_the_seed_row_called_at_that_sample(repo):
    """p3's first consistency sample, read from the row its sweep chunk wrote (run `bash run.sh sweep
    p3_dc_motor` first), against p3's seed row called here at the sample's overlay and seed."""
    paper = "p3_dc_motor"
    path = repo / consistency_row_files(paper)[0]
    if not path.exists():
        pytest.fail(f"{path} is missing: run `bash run.sh sweep {paper}` first")
    sample = consistency_samples(paper)[0]
    cfg = load_paper_config(repo / "papers" / paper)
    direct = import_module(SWEPT[paper]["module"]).seed_row(
        apply_changes(sections(cfg, *SWEPT[paper]["sections"]), sample["changes"]), sample["seed"])
    swept = {k: v for k, v in json.loads(path.read_text()).items() if k != "sample"}
    assert json.loads(json.dumps(direct)) == swept


def test_p3s_block_splits_its_check_rows_and_names_its_size(repo):
    published = yaml.safe_load((repo / "papers/p3_dc_motor/published.yaml").read_text())
    calibration, held_out = split_rows(published["numbers"], published["consistency"])
    assert len(calibration) == len(held_out) == 10
    assert published["consistency"]["samples"] >= 400


def test_the_lost_runs_rows_name_the_assumption_the_runaways_come_with():
    """Samples lose a run exactly where the first assumption is below 0.5; the second is drawn apart from
    that: the first gets a vanishing p-value and disjoint ranges, the second none of that; no sample, or
    every sample, lost: no rows."""
    u = np.random.default_rng(3).uniform(size=(60, 2))
    assumptions = [{"id": "a", "key": "x.a", "value": 0.5}, {"id": "b", "key": "x.b", "value": 0.5}]
    samples = [{"changes": {"x.a": float(p), "x.b": [float(q), 2 * float(q)]}} for p, q in u]
    rows = [{"outcomes": {"t": {"run": {"outcome": DIVERGED if p < 0.5 else COMPLETED}}}} for p, _ in u]
    by_id = {r["item"]: r["all_samples"] for r in lost_run_rows(assumptions, samples, rows)}
    p_a, p_b = (float(by_id[i].rsplit("p ", 1)[1]) for i in ("a", "b"))
    assert p_a < 1e-8 < 0.05 < p_b
    lost_hi = float(by_id["a"].split(": ")[1].split(" .. ")[1].split(";")[0])
    kept_lo = float(by_id["a"].split("; kept every run")[1].split(": ")[1].split(" .. ")[0])
    assert lost_hi < 0.5 < kept_lo
    kept = [{"outcomes": {"t": {"run": {"outcome": COMPLETED}}}} for _ in u]
    assert lost_run_rows(assumptions, samples, kept) == []
    lost = [{"outcomes": {"t": {"run": {"outcome": DIVERGED}}}} for _ in u]
    assert lost_run_rows(assumptions, samples, lost) == []
