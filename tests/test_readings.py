"""Readings and claim margins (common.readings, common.seeds): each paper's declared readings are one-factor
overlays of keys its seed row reads and its schema accepts; the readings matrix on known rows; every
claim's margin agrees in sign with its ``holds_if`` on every seed row; every reading or variant a README
cites exists."""

import math

import pytest
import yaml

from common.compare import config_value
from common.config import load_paper_config
from common.overlays import apply_changes
from common.readings import cited_ids, matrix, reading_variants
from common.robustness import variants
from common.seeds import claim_holds, claim_margin, judge_claim, over_seeds
from common.tables import number, read_table
from papers.robustness_registry import SWEPT

WHERE = {"table": "t.csv", "row": "r", "column": "c"}
CLAIM = {"id": "small", "uses": {"x": WHERE}, "holds_if": "x < 3", "margin": "3 - x"}
NUMBER = {"id": "n", "role": "check", "value": 2.5, "reproduced": WHERE}


def row(x: float) -> dict:
    return {"tables": {"t.csv": {"r": {"c": x}}}}


def published(paper: str, repo) -> dict:
    return yaml.safe_load((repo / "papers" / paper / "published.yaml").read_text())


@pytest.mark.parametrize("paper", list(SWEPT))
def test_each_reading_changes_keys_the_seed_row_reads_to_values_the_schema_accepts(repo, paper):
    cfg = load_paper_config(repo / "papers" / paper)
    readings = published(paper, repo)["readings"]
    assert readings, f"{paper} declares no reading"
    for r in readings:
        for key, value in r["changes"].items():
            assert key.split(".")[0] in SWEPT[paper]["sections"], (
                f"{r['id']}: {key} is not read by the seed row"
            )
            assert config_value(cfg, key) != value, f"{r['id']}: {key} = {value} is the default"
        overrides = {}
        for key, value in r["changes"].items():
            *parents, leaf = key.split(".")
            node = overrides
            for part in parents:
                node = node.setdefault(part, {})
            node[leaf] = value
        changed = load_paper_config(repo / "papers" / paper, overrides)  # validated against the schema
        assert changed == apply_changes(cfg, r["changes"]), r["id"]


def test_apply_changes_sets_every_key_and_leaves_the_config_alone():
    cfg = {"a": {"b": 1, "c": {"d": 2}}, "e": 3}
    out = apply_changes(cfg, {"a.b": 5, "a.c.d": 6})
    assert out == {"a": {"b": 5, "c": {"d": 6}}, "e": 3} and cfg == {"a": {"b": 1, "c": {"d": 2}}, "e": 3}
    with pytest.raises(KeyError, match="a.nope"):
        apply_changes(cfg, {"a.nope": 1})
    reading = {"id": "r1", "changes": {"a.b": 5}, "quote": "q", "section": "s", "why": "w"}
    assert reading_variants([reading]) == {"r1": {"reading": "r1", "changes": {"a.b": 5}}}


def test_the_matrix_judges_every_claim_and_check_row_under_every_reading():
    pub = {
        "claims": [CLAIM],
        "numbers": [NUMBER, {**NUMBER, "id": "unread", "reproduced": {**WHERE, "row": "q"}}],
    }
    rows = {r["row"]: r for r in matrix(pub, row(2.4), {"r1": row(3.5)}, {"v_low": row(2.4)})}
    assert rows["claim small"]["default"] == "holds (+0.6)" and rows["claim small"]["r1"] == "fails (-0.5)"
    assert rows["n"]["default"] == "2.4 (reproduced)" and rows["n"]["r1"] == "3.5 (same order)"
    assert rows["n"]["discriminates"] == "yes" and "unread" not in rows
    assert rows["check rows reproduced"]["default"] == "1" and rows["check rows reproduced"]["r1"] == "0"
    assert rows["claims holding"]["default"] == "1" and rows["claims holding"]["r1"] == "0"
    same = {r["row"]: r for r in matrix(pub, row(2.4), {"r1": row(2.45)}, {"v_low": row(2.3)})}
    assert same["n"]["discriminates"] == "no" and same["claim small"]["discriminates"] == "no"


@pytest.mark.parametrize(
    ("margins", "verdict"),
    [
        ([0.5, 0.6, 0.7, 0.55, 0.52, 0.58], "holds"),
        ([-0.5, -0.6, -0.7, -0.4, -0.45, -0.3], "fails"),
        ([0.5, -0.6, 0.7, -0.4, 0.3, -0.2], "not resolved at 6 seeds"),
        ([0.3, math.nan, 0.4, 0.35, 0.32, 0.31], "not resolved at 6 seeds"),  # no value: minus infinity
        ([0.3, 0.4, 0.35], "not resolved at 3 seeds"),  # three seeds give no 95 % interval of a median
        ([math.inf, 0.2, math.inf, 0.3, 0.25, 0.4], "holds"),
    ],
)
def test_a_claims_margin_over_seeds_holds_only_where_its_medians_interval_lies_above_zero(margins, verdict):
    rows = [{"seed": s, "tables": {"t.csv": {"r": {"c": 3.0 - m}}}} for s, m in enumerate(margins)]
    assert over_seeds(CLAIM, rows)["verdict"] == verdict


@pytest.mark.parametrize("paper", list(SWEPT))
def test_every_claims_margin_is_positive_exactly_where_it_holds_on_every_seed_row(repo, paper):
    """Read from the seed sweep's table (the workflow's, or the committed one of a sweep `all` does not
    build): each seed's holds_<claim> against margin_<claim> > 0 (a margin of exactly 0 is a tie, which
    holds where the claim's comparison is not strict); a seed whose claim lost its numbers says so and
    holds only where the claim's ``if_diverged`` counts a diverged run as holding. A positive margin that
    does not hold must lie inside the claim's declared resolution: judged again here on the seed row's
    numbers from the committed long table, its status is unresolved."""
    claims = published(paper, repo)["claims"]
    rows = read_table(repo / "results" / paper / "tables" / "seed_sweep.csv")
    assert rows
    tables = {}
    for line in read_table(repo / "results" / paper / "sweep_cells.csv"):
        if line["sweep_row"].startswith("seed_") and line["table"] not in ("claims", "seed_row"):
            by_seed = tables.setdefault(line["sweep_row"], {}).setdefault(line["table"], {})
            by_seed.setdefault(line["row"], {})[line["column"]] = number(line["value"])
    for r in rows:
        for c in claims:
            cell, holds = r[f"margin_{c['id']}"], r[f"holds_{c['id']}"] == "True"
            if cell in ("diverged run", "failed run", "no value"):
                lenient = cell == "diverged run" and c.get("if_diverged", {}).get("counts") == "holds"
                assert holds == lenient, (paper, r["seed"], c["id"], cell)
                continue
            margin = number(cell)  # "unbounded" (below): a loop that never settles
            tie = margin == 0 and "<=" in c["holds_if"]
            if margin > 0 and not holds:
                status = judge_claim(c, {"tables": tables[f"seed_{r['seed']}"]})["status"]
                assert status == "unresolved", (paper, r["seed"], c["id"], margin)
                continue
            assert (margin > 0) == holds or (tie and holds), (paper, r["seed"], c["id"], margin)


def test_a_claims_margin_follows_its_holds_if_on_known_values():
    between = {"id": "b", "uses": {"a": WHERE, "b": {**WHERE, "row": "s"}}, "holds_if": "a < b < 3",
               "margin": "min(b - a, 3 - b)"}  # fmt: skip
    tables = {"t.csv": {"r": {"c": 1.0}, "s": {"c": 2.5}}}
    assert claim_holds(between, tables) and claim_margin(between, tables) == pytest.approx(0.5)
    tables["t.csv"]["s"]["c"] = 3.5
    assert not claim_holds(between, tables) and claim_margin(between, tables) == pytest.approx(-0.5)


@pytest.mark.parametrize("paper", list(SWEPT))
def test_every_reading_or_variant_a_readme_cites_exists(repo, paper):
    pub = published(paper, repo)
    known = {"reading": {r["id"] for r in pub["readings"]}, "variant": set(variants(pub["assumptions"]))}
    text = " ".join((repo / "papers" / paper / "README.md").read_text().split())  # citations across lines
    cited = cited_ids(text)
    assert cited, f"{paper}'s README cites no reading or variant"
    unknown = [(kind, ident) for kind, ident in cited if ident not in known[kind]]
    assert not unknown, f"{paper}'s README cites unknown ids: {unknown}"


def test_citations_are_found_in_prose():
    text = "the lift (reading `min_max_lift`: 0.054 rad) and the noise (variant `camera_noise_high`)."
    assert cited_ids(text) == [("reading", "min_max_lift"), ("variant", "camera_noise_high")]


@pytest.mark.parametrize("paper", list(SWEPT))
def test_the_readings_matrix_starts_from_the_main_tables(repo, paper):
    """Its default column is the workflow's own claims and reproduced values, one column per reading."""
    results = repo / "results" / paper
    matrix_rows = {r["row"]: r for r in read_table(results / "readings.csv")}
    assert set(matrix_rows["claims holding"]) >= {
        "default",
        *(r["id"] for r in published(paper, repo)["readings"]),
    }
    for c in read_table(results / "claims.csv"):
        word = "holds" if c["holds"] == "True" else "fails"
        if c["resolved"] == "unresolved":  # a margin inside the claim's resolution: no hold, and said so
            word = "unresolved"
        assert matrix_rows[f"claim {c['id']}"]["default"].startswith(word), c["id"]
    comparison = {r["id"]: r for r in read_table(results / "comparison.csv")}
    for ident, r in matrix_rows.items():
        if ident in comparison:
            shown, ours = r["default"].split()[0], comparison[ident]["reproduced"]
            if ours == "unbounded":  # a loop that never settles: both tables say so
                assert shown == ours, ident
            else:
                assert float(shown) == pytest.approx(float(ours), rel=1e-3), ident


def test_the_long_table_carries_every_number_and_claim_of_every_row():
    """sweep_cells on known rows: one line per number of the row's own columns (table seed_row, its seed
    left out) and of each row's tables (booleans and labels left out) and one per claim, with the claim's
    margin and verdict."""
    from common.readings import sweep_cells

    table = {"t.csv": {"r": {"c": 1.0, "label": "x", "flag": True}}}
    rows = {"seed_1": {"seed": 1, "ridge": 0.1, "tables": table},
            "wide": {"variant": "wide", "tables": {"t.csv": {"r": {"c": 4.0}}}}}  # fmt: skip
    cells = sweep_cells({"claims": [CLAIM]}, rows)
    assert [(c["sweep_row"], c["table"], c["row"], c["column"], c["value"], c["outcome"]) for c in cells] == [
        ("seed_1", "seed_row", "", "ridge", 0.1, ""),
        ("seed_1", "t.csv", "r", "c", 1.0, ""),
        ("seed_1", "claims", "small", "margin", 2.0, "holds"),
        ("wide", "t.csv", "r", "c", 4.0, ""),
        ("wide", "claims", "small", "margin", -1.0, "fails"),
    ]


@pytest.mark.parametrize("paper", list(SWEPT))
def test_the_committed_long_table_agrees_with_the_readings_matrix(repo, paper):
    """results/<paper>/sweep_cells.csv holds every seed, variant and reading row; at the config seed and
    under each reading a claim's verdict there is the readings matrix's."""
    results = repo / "results" / paper
    cells = read_table(results / "sweep_cells.csv")
    names = {c["sweep_row"] for c in cells}
    pub = published(paper, repo)
    seed = load_paper_config(repo / "papers" / paper, None)["seed"]
    assert names >= {f"seed_{seed}", *(r["id"] for r in pub["readings"]), *variants(pub["assumptions"])}
    matrix_rows = {r["row"]: r for r in read_table(results / "readings.csv")}
    claims = {(c["sweep_row"], c["row"]): c["outcome"] for c in cells if c["table"] == "claims"}
    for c in pub["claims"]:
        shown = matrix_rows[f"claim {c['id']}"]
        assert shown["default"].startswith(claims[(f"seed_{seed}", c["id"])]), c["id"]
        for r in pub["readings"]:
            assert shown[r["id"]].startswith(claims[(r["id"], c["id"])]), (c["id"], r["id"])
