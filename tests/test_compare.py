import math

import pytest
import yaml

from common.compare import DEVIATES, REPRODUCED, SAME_ORDER, compare, evaluate, verdict


def test_verdict_thresholds_are_25_percent_and_a_factor_of_two():
    assert verdict(10.0, 12.5) == (0.25, REPRODUCED)
    assert verdict(10.0, 7.5) == (0.25, REPRODUCED)
    assert verdict(10.0, 12.6)[1] == SAME_ORDER
    assert verdict(10.0, 20.0)[1] == SAME_ORDER
    assert verdict(10.0, 20.1)[1] == DEVIATES
    assert verdict(10.0, math.nan)[1] == DEVIATES


@pytest.mark.parametrize("factor", [1.4, 1.7, 2.0, 2.1, 10.0, 100.0])
def test_same_order_is_as_wide_below_the_published_value_as_above(factor):
    """A factor f too large and a factor f too small get the same verdict (beyond the 25 % band both ways)."""
    assert verdict(15.44, 15.44 * factor)[1] == verdict(15.44, 15.44 / factor)[1]
    assert verdict(-3.0, -3.0 * factor)[1] == verdict(-3.0, -3.0 / factor)[1]


def test_a_zero_or_the_wrong_sign_is_not_the_same_order():
    assert verdict(15.44, 0.0)[1] == DEVIATES  # Table 2's overshoot of Koopman_3 against our 0
    assert verdict(15.44, 0.1544)[1] == DEVIATES  # one hundred times smaller
    assert verdict(10.0, -10.0)[1] == DEVIATES


def test_a_signed_mean_near_zero_is_judged_on_its_scale():
    assert verdict(0.001, 0.02, scale=0.1)[1] == REPRODUCED
    assert verdict(0.001, -0.08, scale=0.1)[1] == SAME_ORDER  # within one scale: the ratio means nothing
    assert verdict(0.001, 0.2, scale=0.1)[1] == DEVIATES
    with pytest.raises(ValueError, match="scale"):
        verdict(0.0, 0.1)


def test_claim_expressions():
    names = {"a": 1.0, "b": 2.0, "c": 3.0}
    assert evaluate("a < b < c", names) is True
    assert evaluate("max(a, b) < c and not a > b", names) is True
    assert evaluate("abs(a - c) <= 0.5 * b", names) is False
    with pytest.raises(KeyError, match="unknown name"):
        evaluate("d < a", names)
    with pytest.raises(ValueError, match="unsupported"):
        evaluate("__import__('os')", names)
    assert evaluate("a == 1 and not b == 1", names) is True  # equality: a claim's tie_if
    with pytest.raises(ValueError, match="unsupported comparison NotEq"):
        evaluate("a != 1", names)


def test_compare_reads_reproduced_values_from_the_result_tables(tmp_path):
    (tmp_path / "tables").mkdir()
    (tmp_path / "tables" / "t.csv").write_text("name,err\nA,1.1\nB,5.0\n")
    published = {
        "numbers": [
            {"id": "a", "what": "x", "source": "T1", "value": 1.0, "role": "check",
             "reproduced": {"table": "tables/t.csv", "row": "A", "column": "err"}},
            {"id": "b", "what": "y", "source": "T1", "value": 1.0, "role": "calibration"},
        ],
        "claims": [{"id": "c", "text": "A beats B", "holds_if": "a < b", "margin": "b - a",
                    "uses": {"a": {"table": "tables/t.csv", "row": "A", "column": "err"},
                             "b": {"table": "tables/t.csv", "row": "B", "column": "err"}}}],
    }  # fmt: skip
    path = tmp_path / "published.yaml"
    path.write_text(yaml.safe_dump(published))
    rows, claims = compare(path, tmp_path)
    assert rows[0]["reproduced"] == 1.1 and rows[0]["verdict"] == REPRODUCED
    assert rows[1]["verdict"].startswith("calibration")
    assert claims[0]["holds"] is True


def test_a_check_row_without_a_source_table_is_refused(tmp_path):
    path = tmp_path / "published.yaml"
    path.write_text(
        yaml.safe_dump({"numbers": [{"id": "a", "what": "x", "source": "s", "value": 1, "role": "check"}]})
    )
    with pytest.raises(ValueError, match="reproduced"):
        compare(path, tmp_path)


PAPERS = ("p1_kmpc", "p2_narx_fuzzy", "p3_dc_motor", "p4_bcm_hybrid")


@pytest.mark.parametrize("paper", PAPERS)
def test_every_declared_assumption_is_the_value_the_config_uses(repo, paper):
    from common.compare import config_value, load_published
    from common.config import load_paper_config

    cfg = load_paper_config(repo / "papers" / paper)
    for a in load_published(repo / "papers" / paper / "published.yaml").get("assumptions", []):
        assert config_value(cfg, a["key"]) == a["value"], a["id"]


def test_an_assumption_without_a_range_around_its_value_is_refused(tmp_path):
    from common.compare import load_published

    bad = {"numbers": [], "assumptions": [{"id": "k", "key": "plant.k", "value": 3, "range": [4, 5],
                                           "low_reason": "a", "high_reason": "b"}]}  # fmt: skip
    (tmp_path / "published.yaml").write_text(yaml.safe_dump(bad))
    with pytest.raises(ValueError, match="range"):
        load_published(tmp_path / "published.yaml")
    del bad["assumptions"][0]["high_reason"]
    (tmp_path / "published.yaml").write_text(yaml.safe_dump(bad))
    with pytest.raises(ValueError, match="high_reason"):
        load_published(tmp_path / "published.yaml")
