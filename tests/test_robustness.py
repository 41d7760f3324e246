"""The robustness sweep (common.robustness): variants, config overrides, the claim verdicts on known rows,
the hash of a sweep's inputs and the staleness check, and the workflow's robustness tables against the main
tables."""

import hashlib
import importlib.util

import pytest
import yaml

from common.config import load_paper_config
from common.overlays import with_value
from common.robustness import claim_rows, committed_hash, inputs_hash, number_rows, variants
from common.tables import read_table
from papers.robustness_registry import REFRESH_COMMAND, SWEPT, sweep_hash

ASSUMPTIONS = [{"id": "k", "key": "plant.k", "value": 2.0, "range": [1.0, 4.0]},
               {"id": "tau", "key": "plant.tau", "value": 0.1, "range": [0.0, 0.5]}]  # fmt: skip
CLAIM = {
    "id": "small",
    "uses": {"x": {"table": "t.csv", "row": "r", "column": "c"}},
    "holds_if": "x < 3",
    "margin": "3 - x",
}
NUMBER = {
    "id": "n",
    "role": "check",
    "value": 2.5,
    "reproduced": {"table": "t.csv", "row": "r", "column": "c"},
}


def row(x: float, seed: int = 1) -> dict:
    return {"seed": seed, "tables": {"t.csv": {"r": {"c": x}}}}


def test_every_assumption_gives_a_low_and_a_high_variant():
    v = variants(ASSUMPTIONS)
    assert v == {"k_low": {"assumption": "k", "key": "plant.k", "value": 1.0, "changes": {"plant.k": 1.0}},
                 "k_high": {"assumption": "k", "key": "plant.k", "value": 4.0, "changes": {"plant.k": 4.0}},
                 "tau_low": {"assumption": "tau", "key": "plant.tau", "value": 0.0,
                             "changes": {"plant.tau": 0.0}},
                 "tau_high": {"assumption": "tau", "key": "plant.tau", "value": 0.5,
                              "changes": {"plant.tau": 0.5}}}  # fmt: skip


def test_a_variant_sets_one_dotted_key_and_leaves_the_config_alone():
    cfg = {"plant": {"k": 2.0, "tau": 0.1}, "mpc": {"N": 3}}
    out = with_value(cfg, "plant.k", 4.0)
    assert out == {"plant": {"k": 4.0, "tau": 0.1}, "mpc": {"N": 3}} and cfg["plant"]["k"] == 2.0
    with pytest.raises(KeyError, match="plant.nope"):
        with_value(cfg, "plant.nope", 1.0)


@pytest.mark.parametrize(
    "default, ends, seeds, verdict",
    [
        (2.0, (1.0, 2.5), (2.0, 2.9), "holds robustly"),
        (2.0, (1.0, 3.5), (2.0, 2.9), "fragile (flipped by k_high)"),
        (4.0, (3.5, 5.0), (4.0, 3.2), "fails robustly"),
        (2.0, (1.0, 2.5), (2.0, 3.2), "fragile (holds at 1 of 2 seeds)"),
    ],
)
def test_claim_verdicts_on_known_rows(default, ends, seeds, verdict):
    variant_rows = {
        "k_low": row(ends[0]),
        "k_high": row(ends[1]),
        "tau_low": row(default),
        "tau_high": row(default),
    }
    seed_rows = [row(x, s) for s, x in enumerate(seeds)]
    (out,) = claim_rows([CLAIM], row(default), variant_rows, seed_rows)
    assert out["robustness"] == verdict


def test_number_rows_name_the_variant_that_gives_the_least_and_the_greatest_value():
    variant_rows = {"k_low": row(1.5), "k_high": row(3.5), "tau_low": row(2.0), "tau_high": row(2.1)}
    (out,) = number_rows([NUMBER], row(2.0), variant_rows, [row(2.0, 1), row(2.2, 2)])
    assert (out["variant_min"], out["min_at"], out["variant_max"], out["max_at"]) == (
        1.5,
        "k_low",
        3.5,
        "k_high",
    )
    assert out["seed_median"] == pytest.approx(2.1) and out["published"] == 2.5
    assert out["seed_median_ci_low"] == "no 95 % interval at these seeds"
    assert out["seeds_with_value"] == "2 of 2"
    assert number_rows([{**NUMBER, "reproduced": {"table": "other.csv", "row": "r", "column": "c"}}],
                       row(2.0), variant_rows, [row(2.0)]) == []  # fmt: skip


@pytest.mark.parametrize("paper", list(SWEPT))
def test_the_robustness_tables_start_from_the_main_tables(repo, paper):
    """The default column is the workflow's own reproduced value, the default verdict its own claim."""
    results = repo / "results" / paper
    comparison = {r["id"]: r for r in read_table(results / "comparison.csv")}
    numbers = read_table(results / "robustness.csv")
    published = yaml.safe_load((repo / "papers" / paper / "published.yaml").read_text())
    names = set(variants(published["assumptions"]))
    assert numbers, "no checked number is carried by the seed row"
    for r in numbers:
        ours = comparison[r["row"]]["reproduced"]
        if ours == "unbounded":  # a loop that never settles: both tables say so
            assert r["default"] == ours, r["row"]
        else:
            assert float(r["default"]) == pytest.approx(float(ours), rel=1e-3), r["row"]
        assert {r["min_at"], r["max_at"]} <= names | {"none finite"}, r["row"]
        if "none finite" in (r["min_at"], r["max_at"]):  # no variant gives a finite value
            assert r["variant_min"] == r["variant_max"] == "no value", r["row"]
    claims = {c["id"]: c["holds"] for c in read_table(results / "claims.csv")}
    for c in read_table(results / "robustness_claims.csv"):
        assert c["holds_at_default"] == claims[c["row"]], c["row"]
    assert (results / "figures" / "robustness_tornado.png").stat().st_size > 10_000


def test_the_inputs_hash_is_sha256_over_paths_bytes_and_settings(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    (tmp_path / "b.py").write_bytes(b"x = 1\n")
    (tmp_path / "a.py").write_bytes(b"y = 2\n")
    expected = hashlib.sha256(b"a.py\0y = 2\n\0" + b"b.py\0x = 1\n\0" + b'{"k": 1}').hexdigest()
    assert inputs_hash(["b.py", "a.py", "b.py"], {"k": 1}) == expected
    assert inputs_hash([], {}) == hashlib.sha256(b"{}").hexdigest()
    (tmp_path / "a.py").write_bytes(b"y = 3\n")
    assert inputs_hash(["a.py", "b.py"], {"k": 1}) != expected


def test_a_sweeps_hash_moves_with_the_config_it_reads_and_only_with_it(repo, monkeypatch):
    monkeypatch.chdir(repo)
    cfg = load_paper_config(repo / "papers" / "p3_dc_motor")
    today = sweep_hash("p3_dc_motor", cfg)
    moved = {**cfg, "plant": {**cfg["plant"], "resistance_ohm": cfg["plant"]["resistance_ohm"] * 1.01}}
    assert sweep_hash("p3_dc_motor", moved) != today
    assert sweep_hash("p3_dc_motor", {**cfg, "seed": cfg["seed"] + 1}) != today
    unread = {**cfg, "unread_section": {"x": 1}}
    assert sweep_hash("p3_dc_motor", unread) == today


@pytest.mark.parametrize("paper", list(SWEPT))
def test_the_committed_sweeps_carry_todays_inputs_hash(repo, monkeypatch, paper):
    """The committed robustness tables were computed from today's code and config (else: the refresh)."""
    monkeypatch.chdir(repo)
    today = sweep_hash(paper, load_paper_config(repo / "papers" / paper))
    for table in ("robustness.md", "robustness_claims.md", "readings.md"):
        md = (repo / "results" / paper / table).read_text()
        assert committed_hash(md) == today, f"{paper}/{table} is stale: run `{REFRESH_COMMAND}`"


def test_the_staleness_check_fails_naming_the_refresh_command(repo, monkeypatch, capsys):
    spec = importlib.util.spec_from_file_location("sweep_hash_script", repo / "scripts" / "sweep_hash.py")
    script = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(script)
    monkeypatch.chdir(repo)
    monkeypatch.setattr(script, "sweep_hash", lambda paper, cfg: "0" * 64)
    assert script.main(["check"]) == 1
    out = capsys.readouterr().out
    assert f"`{REFRESH_COMMAND}`" in out and all(f"`bash run.sh sweep {p}`" in out for p in SWEPT)
    assert script.main(["kept"]) == 0
    kept = capsys.readouterr().out.split()
    assert all(any(f"results/{p}/robustness_claims.md" == k for k in kept) for p in SWEPT)
    assert "results/cross/claims.md" in kept  # the method-by-plant study's seed sweep
    assert script.main(["rebuilt"]) == 0
    rebuilt = capsys.readouterr().out.split()
    assert set(rebuilt) < set(kept)
    # the study's sweep (results/cross) is checked by its hash only
    assert {k.split("/")[1] for k in rebuilt} == {p for p in SWEPT if SWEPT[p]["rebuilt_by_test"]}
