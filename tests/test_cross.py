"""The method-by-plant study (papers/cross): its wiring, and its outputs (run `snakemake all` first)."""

import math

import numpy as np
import pytest
from rerun.chunk import RrdReader

from common.config import ConfigError, load_paper_config
from common.relay import RelayCycle
from common.robustness import committed_hash
from common.tables import format_value, read_table
from papers.cross import siso, sweep, task_cells, task_space
from papers.cross.configs import SECTIONS, checked, configs_under
from papers.cross.registry import CELLS, FAMILIES, OWN_RIG, OWN_RUN, PLANTS
from papers.cross.relay_acceptance import accepted, quiet_floor


@pytest.fixture(scope="module")
def cfgs4():
    return load_paper_config("papers/p4_bcm_hybrid")


@pytest.fixture(scope="module")
def cfgs():
    return {p: load_paper_config(f"papers/{p}") for p in ("p1_kmpc", "p3_dc_motor")}


@pytest.fixture
def cross_results(repo):
    path = repo / "results" / "cross"
    if not (path / "method_by_plant.csv").exists():
        pytest.fail("results/cross is missing: run `snakemake all` first")
    return path


def test_the_registrys_plants_are_the_ones_each_family_builds_from_its_paper():
    builders = {**siso.PLANT_BUILDERS, **task_space.PLANT_BUILDERS}
    assert PLANTS == {name: paper for name, (paper, _) in builders.items()}
    assert set(FAMILIES["siso"]["plants"]) == set(siso.PLANT_BUILDERS)
    assert set(FAMILIES["task_space"]["plants"]) == set(task_space.PLANT_BUILDERS)


def test_every_method_runs_on_every_plant_of_its_family():
    pairs = sum(len(f["plants"]) * len(f["methods"]) for f in FAMILIES.values())
    assert len(CELLS) == len(set(CELLS)) == pairs


def test_method_1_on_the_motor_is_its_nameplate_inverse(cfgs):
    """Known answers: the bottom, the middle and the top of the speed range ask for 0, 6 and 12 V; a speed
    above the range asks for the top of the input range (the command is clipped)."""
    from papers.cross.controllers import NameplateInverse

    motor = siso.build_plant("p3_dc_motor", cfgs, 1)
    inverse = NameplateInverse(motor)
    (u_lo, u_hi), (y_lo, y_hi) = motor.u_range, motor.y_range
    for r, u in ((y_lo, u_lo), ((y_lo + y_hi) / 2, (u_lo + u_hi) / 2), (y_hi, u_hi), (2 * y_hi, u_hi)):
        np.testing.assert_allclose(inverse.step([0.0], [r]), [u], rtol=1e-12)


def test_p1s_sweep_on_the_motor_spans_its_input_range_and_holds_each_command(cfgs):
    motor = siso.build_plant("p3_dc_motor", cfgs, 3)
    record = siso.sweep_record(motor, cfgs["p1_kmpc"], hold_samples=2)
    u = record["u"]
    assert u[0] == 0.0 and u[40] == 12.0 and u[-1] == 0.0 and len(u) == 81  # eq. (29), scaled to 0..12 V
    np.testing.assert_allclose(np.diff(u[:41]), 0.3)
    assert record["measured"].shape == (cfgs["p1_kmpc"]["identification"]["repetitions"], 81)


def test_p3s_step_on_the_wire_is_the_top_of_its_motor_range(cfgs):
    wire = siso.build_plant("p1_slack_wire", cfgs, 1)
    record = siso.step_record(wire, cfgs["p3_dc_motor"])
    assert len(record.t) == 101  # p3's record: 10 s at 0.1 s
    np.testing.assert_array_equal(record.u[:-1, 0], cfgs["p1_kmpc"]["mpc"]["u_max_rad"])


def test_the_staircase_is_at_fractions_of_each_plants_output_range(cfgs):
    stairs = {"levels": [0.25, 0.75, 0.5], "hold_samples": 3}
    wire, motor = siso.build_plant("p1_slack_wire", cfgs, 1), siso.build_plant("p3_dc_motor", cfgs, 3)
    limit = cfgs["p1_kmpc"]["plant"]["bend_limit_rad"]
    np.testing.assert_allclose(siso.staircase_reference(wire, stairs)[:-1:3, 0], [-limit / 2, limit / 2, 0.0])
    np.testing.assert_allclose(siso.staircase_reference(motor, stairs)[:-1:3, 0], [65.0, 195.0, 130.0])
    assert math.isnan(siso.staircase_reference(motor, stairs)[-1, 0])


def test_a_variant_cannot_set_a_key_its_paper_does_not_have_nor_name_a_cell_that_does_not_run(cfgs):
    cross = load_paper_config("papers/cross")
    bad_key = {"v": {"changes": {"p3_dc_motor": {"mpc": {"no_such_key": 1}}}, "cells": ["p3_tf@p3_dc_motor"]}}
    with pytest.raises(ConfigError, match="p3_dc_motor under cross.variants.v"):
        checked(bad_key, cfgs, cross)
    no_cell = {
        "v": {
            "changes": {"cross": {"recipes": {"sweep_hold_samples": 1}}},
            "cells": ["p4_hybrid_pi@p3_dc_motor"],  # p4's method is not in the motor's family
        }
    }
    with pytest.raises(ConfigError, match="no such cell"):
        checked(no_cell, cfgs, cross)
    papers, own = configs_under({"cross": {"recipes": {"sweep_hold_samples": 1}}}, {}, cross)
    assert own["recipes"]["sweep_hold_samples"] == 1 and papers == {}


def test_the_studys_acceptance_readings_of_a_relay_cycle():
    """p2's rule wants twice the hysteresis; the noise-floor reading an amplitude above the quiet record's
    half peak-to-peak (after the relay's transient share); both want three cycles and a finite Ku."""
    quiet = np.r_[np.full(25, 9.0), np.zeros(70), [0.4, -0.2, 0.1, 0.0, -0.6]]  # the first quarter skipped
    assert quiet_floor(quiet) == pytest.approx(0.5)
    swing = RelayCycle(ku=2.0, tu_s=1.0, amplitude=1.2, cycles=30, hysteresis=1.0)
    assert not accepted(swing, "hysteresis", 0.5) and accepted(swing, "noise_floor", 0.5)
    assert not accepted(swing, "noise_floor", 1.2)  # no larger than the noise alone
    assert not accepted(RelayCycle(2.0, 1.0, 5.0, 2, 1.0), "noise_floor", 0.5)  # two cycles are not three
    assert accepted(RelayCycle(2.0, 1.0, 2.5, 3, 1.0), "hysteresis", 9.0)
    with pytest.raises(ValueError):
        accepted(swing, "twice", 0.5)


def test_a_relay_that_never_switched_reports_its_cycles_not_an_amplitude(cross_results):
    """On an axis where the relay never switched twice the cell says so (0 cycles) and has no amplitude:
    a placeholder 0 would read as a measured swing."""
    table = read_table(cross_results / "method_by_plant.csv")
    rows = {(r["plant"], r["method"], r["metric"]): r["value"] for r in table}
    silent = [k for k, v in rows.items() if k[2].startswith("relay_cycles_") and float(v) == 0]
    assert ("p4_trunk", "p2_fuzzy_pid", "relay_cycles_z") in silent  # the trunk's z never switches
    for plant, method, metric in silent:
        assert (plant, method, f"relay_amplitude_{metric[-1]}_mm") not in rows

def test_a_method_on_its_own_papers_plant_runs_that_papers_own_run(repo, cross_results):
    """Known answer: the cell of a paper's method on its own plant, at its config seed, is that paper's own
    result table's number (same data, same noise streams, same controller)."""
    rows = {
        (r["method"], r["plant"], r["metric"]): r for r in read_table(cross_results / "method_by_plant.csv")
    }
    assert OWN_RIG and OWN_RUN
    for (method, plant, metric), (paper, table, row, column) in {**OWN_RIG, **OWN_RUN}.items():
        theirs = {r[next(iter(r))]: r for r in read_table(repo / "results" / paper / table)}[row][column]
        assert rows[(method, plant, metric)]["value"] == theirs, (method, plant, metric)


def test_every_cell_is_tabled_and_swept_over_ten_seeds(cross_results):
    rows, summary = (read_table(cross_results / f"{t}.csv") for t in ("method_by_plant", "seed_summary"))
    for cell in CELLS:
        method, plant = cell.split("@")
        assert [r for r in rows if (r["method"], r["plant"]) == (method, plant)], cell
        swept = [r for r in summary if (r["method"], r["plant"]) == (method, plant)]
        assert swept and all(r["seeds"] == "10" for r in swept), cell


def test_the_committed_seed_sweep_at_each_config_seed_is_what_all_computes_today(cross_results):
    """The seed sweep is committed and checked by its inputs' hash; `all` reruns every cell at its plant's
    config seed, and that row of the sweep must be the same numbers, metric for metric (a metric the cell
    reports at other seeds, of a task that failed at this one, says "no value" and the failure)."""

    def key(r):
        return r["plant"], r["method"], r["metric"]

    today = {key(r): r for r in read_table(cross_results / "method_by_plant.csv")}
    config_seed = {(r["plant"], r["method"]): r["config_seed"] for r in today.values()}
    swept = read_table(cross_results / "seed_sweep.csv")
    at_config = [r for r in swept if r["seed"] == config_seed[r["plant"], r["method"]]]
    assert set(today) <= {key(r) for r in at_config}
    for r in at_config:
        if key(r) not in today:  # a metric of a task that ran at other seeds and failed at this one
            assert r["value"] == "no value" and r["failure"], r
            continue
        assert (r["value"], r["failure"]) == (today[key(r)]["value"], today[key(r)]["note"]), r


def test_a_claim_holds_exactly_where_its_margin_is_positive(cross_results):
    """A margin that is a word (no value, a failed run) never holds; a number holds exactly where it is
    positive."""
    for c in read_table(cross_results / "claims.csv"):
        try:
            margin = float(c["margin"])
        except ValueError:
            assert c["holds"] == "False" and c["margin"] in ("no value", "failed run", "diverged run"), c
            continue
        assert (c["holds"] == "True") == (margin > 0), c["id"]


def test_holms_adjustment_only_raises_each_claims_p_value_and_its_verdict_follows_it(cross_results):
    claims = read_table(cross_results / "claims.csv")
    digits = 1 + 1e-3  # the table's four significant digits
    for c in claims:
        p, adjusted = float(c["sign_test_p"]), float(c["holm_p"])
        assert p <= adjusted * digits and adjusted <= min(1.0, len(claims) * p) * digits, c["id"]
        if c["over_seeds_holm"] in ("holds", "fails"):
            assert adjusted <= 0.05 and c["over_seeds"] == c["over_seeds_holm"], c["id"]
        else:
            assert c["over_seeds_holm"] == f"not resolved after Holm over {len(claims)} claims", c["id"]


def test_the_family_scores_are_normalised_by_doing_nothing_on_the_same_draw(cross_results):
    """Doing nothing scores exactly 1 at every resample and commands nothing at every run; every method's
    runs are every plant of its family at every seed, its failed runs among those that command nothing;
    each probability of improvement lies in its interval, within [0, 1]."""
    seeds = len(load_paper_config("papers/cross")["seeds"])
    scores = read_table(cross_results / "family_scores.csv")
    methods = {(f, m) for f, spec in FAMILIES.items() for m in spec["methods"]}
    assert {(r["family"], r["method"]) for r in scores} == methods
    for r in scores:
        assert int(r["runs"]) == seeds * len(FAMILIES[r["family"]]["plants"])
        assert 0 <= int(r["failed_runs"]) <= int(r["runs"])
        idle = int(r["commands_nothing"].split(" of ")[0])
        assert int(r["failed_runs"]) <= idle <= int(r["runs"])  # a failed run scores as the plant at rest
        if r["method"] == "do_nothing":
            columns = ("iqm_failed_as_do_nothing", "iqm_failed_as_do_nothing_ci95_low",
                       "iqm_failed_as_do_nothing_ci95_high")  # fmt: skip
            assert [float(r[c]) for c in columns] == [1.0, 1.0, 1.0]
            assert r["commands_nothing"].startswith(f"{r['runs']} of {r['runs']} ")
    for r in read_table(cross_results / "improvement.csv"):
        low, p, high = (float(r[c]) for c in ("ci95_low", "p_x_below_y", "ci95_high"))
        assert 0 <= low <= p <= high <= 1, r



def test_the_structure_tables_gain_is_the_paired_median_of_the_seed_sweep(cross_results):
    """Each model x structure row's gain is the median over the seeds of static minus offset-free, as
    the seed sweep has them (recomputed here from ``seed_sweep.csv``, rows where every seed has both)."""
    swept = {(r["plant"], r["method"], r["metric"], int(r["seed"])): r["value"]
             for r in read_table(cross_results / "seed_sweep.csv")}  # fmt: skip
    checked = 0
    for r in read_table(cross_results / "structure.csv"):
        if r["seeds_without_value"] != "none":
            continue
        seeds = sorted(s for (p, m, q, s) in swept if (p, m, q) == (r["plant"], r["model"], r["metric"]))
        static = [float(swept[r["plant"], r["model"], r["metric"], s]) for s in seeds]
        corrected = [float(swept[r["plant"], f"{r['model']}_offset_free", r["metric"], s]) for s in seeds]
        gain = float(np.median(np.subtract(static, corrected)))
        assert float(r["gain_median"]) == pytest.approx(gain, rel=5e-3, abs=2e-3 * max(static)), r  # 4 digits
        checked += 1
    assert checked >= 10

def test_every_cell_is_recorded_on_the_two_timelines_with_a_blueprint_or_says_why_it_has_no_run(
    cross_results,
):
    for cell in CELLS:
        reader = RrdReader(cross_results / "recordings" / f"{cell}.rrd")
        chunks = list(reader.stream())
        assert reader.blueprints(), cell
        with np.load(cross_results / "runs" / cell / "own_task.npz") as run:
            failure = str(run["failure"]) if "failure" in run.files else ""
        if failure:
            texts = [t for c in chunks if c.entity_path == "/failure"
                     for t in c.to_record_batch().to_pydict().get("TextDocument:text", [])]  # fmt: skip
            assert [failure] in texts, cell
            continue
        assert set().union(*(set(c.timeline_names) for c in chunks)) == {"step", "time"}, cell


def test_the_report_states_every_claim_with_its_verdict_and_links_the_figure(repo, cross_results):
    report = (repo / "results" / "REPORT.md").read_text()
    section = report[report.index("## Method by plant") :]
    for c in read_table(cross_results / "claims.csv"):
        stated = (f"**{c['over_seeds']}** (held at {c['held_at_seeds']}; margin {c['seed_margin']}; "
                  f"after Holm: {c['over_seeds_holm']}, p {float(c['holm_p']):.3g})")  # fmt: skip
        assert stated in section, c["id"]
    for r in read_table(cross_results / "family_scores.csv"):
        assert f"| {r['family']} | {r['method']} | {r['iqm_failed_as_do_nothing']} |" in section
    assert "[siso_responses](cross/figures/siso_responses.png)" in section
    assert "[task_space_responses](cross/figures/task_space_responses.png)" in section


def test_the_study_sweeps_hash_moves_with_what_a_cell_reads_and_only_with_it(repo, monkeypatch):
    monkeypatch.chdir(repo)
    papers = {p: load_paper_config(f"papers/{p}") for p in SECTIONS}
    cross = load_paper_config("papers/cross")
    today = sweep.sweep_hash(papers, cross)
    motor = papers["p3_dc_motor"]
    moved = {**motor, "plant": {**motor["plant"], "resistance_ohm": motor["plant"]["resistance_ohm"] * 1.01}}
    assert sweep.sweep_hash({**papers, "p3_dc_motor": moved}, cross) != today
    assert sweep.sweep_hash(papers, {**cross, "seeds": cross["seeds"][:-1]}) != today
    unread = {**motor, "validation": {"x": 1}}  # p3's validation section: no cell reads it
    assert "validation" not in SECTIONS["p3_dc_motor"]
    assert sweep.sweep_hash({**papers, "p3_dc_motor": unread}, cross) == today
    assert sweep.sweep_hash(papers, {**cross, "variants": {}}) != today  # the sweep runs the variants


def test_the_committed_seed_sweep_carries_todays_inputs_hash(repo, monkeypatch):
    monkeypatch.chdir(repo)
    today = sweep.sweep_hash({p: load_paper_config(f"papers/{p}") for p in SECTIONS},
                             load_paper_config("papers/cross"))  # fmt: skip
    for md in [f for f in sweep.sweep_outputs() if f.endswith(".md")]:
        stale = f"{md} is stale: run `{sweep.REFRESH_COMMAND}`"
        assert committed_hash((repo / md).read_text()) == today, stale


def test_the_circles_metrics_of_a_tip_tracker_are_p4s_own_on_p4s_run(repo, cfgs4):
    """p2's PID on the trunk is judged on p4's circle by ``task_cells.circle_metrics``: on p4's own closed
    loop at 0.33 Hz it gives p4's path-error row, column for column (p4's ``path_error_rows``)."""
    with np.load(repo / "results" / "p4_bcm_hybrid" / "runs" / "circle_closed_0.33.npz") as run:
        mine = task_cells.circle_metrics(cfgs4, run["tips"])
    table = read_table(repo / "results" / "p4_bcm_hybrid" / "tables" / "path_errors.csv")
    (row,) = [r for r in table if r["row"] == "circle_circle_closed_0.33"]
    assert set(mine) <= set(row)
    for k, v in mine.items():
        assert format_value(v, 4) == row[k], k


def test_the_task_staircase_holds_each_target_after_the_untimed_first_and_measures_each_holds_end():
    targets = np.array([[1.0, 2.0, 3.0], [4.0, 5.0, 6.0]])
    reference, hold, pre = task_cells.staircase_schedule(targets, {"hold_samples": 3, "preposition_holds": 2})
    assert (hold, pre) == (3, 2) and reference.shape == (3 * 4 + 1, 3)
    np.testing.assert_array_equal(reference[:9], np.repeat(targets[[0, 0, 0]], 3, axis=0))
    np.testing.assert_array_equal(reference[9:12], np.repeat(targets[[1]], 3, axis=0))
    assert np.isnan(reference[-1]).all()
    y = np.arange(13 * 3, dtype=float).reshape(13, 3)  # the sample after each hold's last command
    traj = type("T", (), {"y": y})()
    np.testing.assert_array_equal(task_cells.timed_tips(traj, hold, pre, 2), y[[9, 12]])
    assert task_space.staircase_metrics(targets + [[3.0, 4.0, 0.0], [0.0, 0.0, 0.0]], targets) == {
        "stairs_tip_error_mean_mm": 2.5,
        "stairs_tip_error_max_mm": 5.0,
    }


def test_the_staircases_targets_are_tips_the_plant_reaches(cfgs4):
    """Every target is the tip the trunk settles at under its inputs: held there again from rest, with
    another noise stream, the trunk's true tip ends within a millimetre of it."""
    stairs = load_paper_config("papers/cross")["task_staircase"]
    plant = task_space.build_plant("p4_trunk", {"p4_bcm_hybrid": cfgs4}, cfgs4["seed"])
    targets = task_space.staircase_targets(plant, stairs)
    assert targets.shape == (len(stairs["inputs"]), 3)
    for fractions, target in zip(stairs["inputs"], targets, strict=True):
        trunk = plant.make()
        trunk.reset(np.random.default_rng(0))
        for _ in range(stairs["hold_samples"]):
            trunk.step(plant.scaled(fractions))
        assert np.linalg.norm(trunk.true_state["tip_mm"] - target) < 1.0
