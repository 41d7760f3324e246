"""The Sobol' indices (``common.sensitivity``): the Ishigami function's closed-form indices recovered, the
estimators equal to scipy's own, the Saltelli design's structure, the rules for an inert factor and a lost
point, and the committed tables of the papers that declare a design."""

import csv
import math
from pathlib import Path

import numpy as np
import pytest
from scipy.stats import sobol_indices

from common import sensitivity
from papers.robustness_registry import SWEPT, consistency_spec, sensitivity_outputs, sensitivity_samples

UNIFORM_PI = [{"id": f"x{i}", "key": f"x{i}", "value": 0.0, "range": [-math.pi, math.pi]} for i in range(3)]
#: the Ishigami function's indices for a = 7, b = 0.1 (Ishigami and Homma 1990; Saltelli et al. 2010)
ISHIGAMI_FIRST = (0.3139, 0.4424, 0.0)
ISHIGAMI_TOTAL = (0.5576, 0.4424, 0.2437)


def ishigami(changes: dict) -> float:
    x1, x2, x3 = (changes[f"x{i}"] for i in range(3))
    return math.sin(x1) + 7.0 * math.sin(x2) ** 2 + 0.1 * x3**4 * math.sin(x1)


def ishigami_outputs(n: int, seed: int):
    points = sensitivity.design(UNIFORM_PI, n, seed)
    values = [ishigami(p["changes"]) for p in points]
    return points, sensitivity.by_matrix(points, values, len(UNIFORM_PI) + 1)


def test_ishigami_indices_are_recovered_within_their_intervals():
    _, (f_A, f_B, f_AB) = ishigami_outputs(2**12, 7)
    found = sensitivity.sobol(f_A, f_B, f_AB, seed=1)
    for i, (first, total) in enumerate(zip(ISHIGAMI_FIRST, ISHIGAMI_TOTAL, strict=True)):
        assert found["first"][i] == pytest.approx(first, abs=0.03)
        assert found["total"][i] == pytest.approx(total, abs=0.03)
        assert found["first_low"][i] <= first <= found["first_high"][i]
        assert found["total_low"][i] <= total <= found["total_high"][i]
    # the seed factor moves nothing here: its indices are 0 exactly, and so are their intervals
    assert all(found[key][3] == 0.0 for key in found)


def test_the_estimators_equal_scipys_sobol_indices_on_the_same_design():
    _, (f_A, f_B, f_AB) = ishigami_outputs(64, 3)
    found = sensitivity.sobol(f_A, f_B, f_AB, seed=1)
    theirs = sobol_indices(func={"f_A": f_A[None], "f_B": f_B[None], "f_AB": f_AB[:, None]}, n=64)
    np.testing.assert_allclose(found["first"], theirs.first_order, rtol=1e-12, atol=1e-15)
    np.testing.assert_allclose(found["total"], theirs.total_order, rtol=1e-12, atol=1e-15)


def test_the_intervals_are_the_same_from_the_same_seed():
    _, outputs = ishigami_outputs(64, 3)
    once, again = sensitivity.sobol(*outputs, seed=5), sensitivity.sobol(*outputs, seed=5)
    assert all(np.array_equal(once[k], again[k]) for k in once)


def test_an_output_with_a_lost_point_or_no_variance_gets_no_index():
    points, (f_A, f_B, f_AB) = ishigami_outputs(8, 3)
    f_AB[1, 2] = -math.inf
    assert sensitivity.sobol(f_A, f_B, f_AB, seed=1) is None
    assert sensitivity.sobol(np.ones(8), np.ones(8), np.ones((4, 8)), seed=1) is None
    with pytest.raises(ValueError, match="power of two"):
        sensitivity.design(UNIFORM_PI, 12, 3)


@pytest.mark.parametrize("paper", [p for p in SWEPT if sensitivity_samples(p)])
def test_the_design_moves_one_factor_between_a_and_each_ab(paper):
    points = sensitivity_samples(paper)
    n = consistency_spec(paper)["sobol_base_samples"]
    import yaml

    assumptions = yaml.safe_load(Path(f"papers/{paper}/published.yaml").read_text())["assumptions"]
    k = len(assumptions) + 1
    assert len(points) == n * (k + 2)
    at = {(p["matrix"], p["index"]): p for p in points}
    for j in range(n):
        a, b = at[("A", j)], at[("B", j)]
        for i in range(k):
            ab = at[(f"AB_{i}", j)]
            moved = {key for key in a["changes"] if a["changes"][key] != ab["changes"][key]}
            if i < len(assumptions):
                assert moved <= {assumptions[i]["key"]} and ab["changes"][assumptions[i]["key"]] == \
                    b["changes"][assumptions[i]["key"]]  # fmt: skip
                assert ab["seed"] == a["seed"]
            else:  # the seed factor: the assumptions of A, the seed of B
                assert not moved and ab["seed"] == b["seed"]


@pytest.mark.parametrize("paper", [p for p in SWEPT if sensitivity_outputs(p)])
def test_the_committed_indices_cover_every_claim_and_factor(paper):
    import yaml

    published = yaml.safe_load(Path(f"papers/{paper}/published.yaml").read_text())
    table_csv, table_md = sensitivity_outputs(paper)[:2]
    rows = list(csv.DictReader(open(table_csv)))
    factors = sensitivity.factors(published["assumptions"])
    claims = {r["item"] for r in rows if r["part"] == "claim margin"}
    assert claims == {c["id"] for c in published["claims"]}
    assert len({r["item"] for r in rows if r["part"] == "check row"}) == sensitivity.MOST_MISSED
    for item in {r["item"] for r in rows}:
        mine = [r for r in rows if r["item"] == item]
        assert [r["factor"] for r in mine] == factors or (len(mine) == 1 and mine[0]["note"].startswith(
            ("no index", "reproduced")) and "no index" in mine[0]["note"])  # fmt: skip
        for r in mine:
            if r["factor"]:
                assert float(r["first_low"]) <= float(r["first_high"])
                assert float(r["total_low"]) <= float(r["total_high"])
    text = Path(table_md).read_text()
    assert "nan" not in text and "inf" not in text
