"""The study's identification budgets (papers/cross/budgets.py): the samples each recipe is said to collect
are the samples its record holds, a budget sets that count, and the curve's rows score a failed run as an
outcome."""

import math

import numpy as np
import pytest

from common.config import load_paper_config
from common.seeds import median_interval
from papers.cross import budgets, p2_siso, siso
from papers.cross.configs import cell_configs
from papers.cross.registry import FAMILIES


@pytest.fixture(scope="module")
def paper_cfgs():
    return {p: load_paper_config(f"papers/{p}") for p in ("p1_kmpc", "p2_narx_fuzzy", "p3_dc_motor",
                                                           "p4_bcm_hybrid")}  # fmt: skip


@pytest.fixture(scope="module")
def cross():
    return load_paper_config("papers/cross")


def recorded_samples(method: str, plant_name: str, cfgs: dict, cross: dict) -> int:
    """The samples the method's recipe records on the plant, counted on the record itself as its paper
    counts them: the sweep's settled outputs (times the hold), the step's intervals (its samples after the
    start), the multi-sine's samples per record (the first at rest)."""
    plant = siso.build_plant(plant_name, cfgs, 1)
    recipe = budgets.METHODS[method].recipe
    if recipe == "sweep":
        hold = 1 if plant.paper == "p1_kmpc" else cross["recipes"]["sweep_hold_samples"]
        return siso.sweep_record(plant, cfgs["p1_kmpc"], hold)["measured"].size * hold
    if recipe == "step":
        return len(siso.step_record(plant, cfgs["p3_dc_motor"]).t) - 1
    p2cfg = cfgs["p2_narx_fuzzy"]
    return sum(len(p2_siso.collect(plant, p2cfg, cross["p2"], r)["q"]) for r in ("training", "validation"))


@pytest.mark.parametrize("plant", FAMILIES["siso"]["plants"])
@pytest.mark.parametrize("method", ["p1_kmpc", "p3_koopman_1", "simc_pi", "p2_fuzzy_pid"])
def test_the_stated_samples_are_the_records_and_a_budget_sets_them(paper_cfgs, cross, method, plant):
    """At each paper's own length and at a budget of the grid the stated count is the record's; the step
    and the multi-sine meet a budget exactly (the multi-sine to the even number below), the sweep to whole
    sweeps."""
    cfgs = {p: {**c, "seed": 1} for p, c in cell_configs(method, plant, paper_cfgs).items()}
    assert budgets.identification_samples(method, plant, cfgs, cross) == recorded_samples(method, plant, cfgs,
                                                                                          cross)  # fmt: skip
    at, cross_at = budgets.at_budget(method, plant, cfgs, cross, 274)
    assert cross_at is cross  # these recipes' lengths are their papers' configs
    stated = budgets.identification_samples(method, plant, at, cross)
    assert stated == recorded_samples(method, plant, at, cross)
    recipe = budgets.METHODS[method].recipe
    hold = 1 if plant == "p1_slack_wire" else cross["recipes"]["sweep_hold_samples"]
    per_sweep = budgets.SWEEP_COMMANDS * hold
    expected = {"step": 274, "multisine": 274, "sweep": max(1, round(274 / per_sweep)) * per_sweep}[recipe]
    assert stated == expected


def test_the_paper_budgets_are_the_papers_own(paper_cfgs, cross):
    """p3's step 100 samples, p1's nine sweeps of 81 on its wire, p2's two records of 2800, p4's 4^6 sets
    of 60 samples; nothing for the baselines that identify nothing."""
    expected = {("p3_tf", "p3_dc_motor"): 100, ("p1_nn", "p1_slack_wire"): 729,
                ("p2_fuzzy_pid", "p2_tendon_arm"): 5600, ("p4_hybrid_pi", "p4_trunk"): 245_760,
                ("do_nothing", "p3_dc_motor"): 0, ("p1_method1", "p1_slack_wire"): 0}  # fmt: skip
    for (method, plant), samples in expected.items():
        assert budgets.identification_samples(method, plant, paper_cfgs, cross) == samples


def test_a_budget_keeps_that_many_of_p4s_factorial_sets_in_the_designs_order(paper_cfgs, cross):
    """At p2's 5600 samples p4's campaign keeps 93 of its 4096 sets of 60 (5580 samples), a seeded draw in
    the full design's order, and holds out p4's fraction of them by p4's draw (``campaign.held_out``);
    with every set kept it is p4's own design, in p4's order, with p4's fraction held out."""
    from papers.cross import factorial, p4_task
    from papers.p4_bcm_hybrid import campaign

    cfgs, at = budgets.at_budget("p4_hybrid_pi", "p2_tendon_arm", paper_cfgs, cross, 5600)
    assert cfgs is paper_cfgs and at["recipes"]["factorial_sets"] == 93
    assert budgets.identification_samples("p4_hybrid_pi", "p2_tendon_arm", paper_cfgs, at) == 5580
    p4 = paper_cfgs["p4_bcm_hybrid"]
    levels, seed = p4["data"]["levels_bar"], p4["seed"]
    full = factorial.design(levels, None, seed)
    kept = factorial.design(levels, 93, seed)
    rows = [int(np.flatnonzero((full == s).all(axis=1))[0]) for s in kept]
    assert len(kept) == 93 and rows == sorted(set(rows))  # distinct sets, in the full design's order
    assert not np.array_equal(kept, factorial.design(levels, 93, seed + 1))  # drawn from the seed
    fraction, quick = p4["data"]["validation_fraction"], {**p4, "data": {**p4["data"], "settle_samples": 1}}
    assert campaign.held_out(93, fraction, seed).sum() == 14
    at_budget = p4_task.factorial_data(quick, 93)
    np.testing.assert_array_equal(at_budget["pressure"], kept)
    np.testing.assert_array_equal(at_budget["validation"], campaign.held_out(93, fraction, seed))
    assert np.array_equal(factorial.design(levels, 4096, seed), full) and len(full) == 4096
    own = campaign.factorial_data(quick)
    np.testing.assert_array_equal(own["pressure"], full)
    assert own["validation"].sum() == round(fraction * 4096) == 614
    np.testing.assert_array_equal(p4_task.factorial_data(quick)["validation"], own["validation"])


def test_a_budget_leaves_a_method_that_identifies_nothing_as_it_is(paper_cfgs, cross):
    at, cross_at = budgets.at_budget("do_nothing", "p3_dc_motor", paper_cfgs, cross, 500)
    assert at is paper_cfgs and cross_at is cross
    assert "do_nothing" not in budgets.budget_methods("siso")
    assert "p1_method1_offset_free" not in budgets.budget_methods("siso")


def _cell(values: dict[int, float]) -> dict:
    return {"seeds": {str(s): {"failure": "", "metrics": {"stairs_mean_abs_error_pct": v,
                                                          "identification_samples": 100.0}}
                      for s, v in values.items()}}  # fmt: skip


def test_the_curve_normalises_by_doing_nothing_on_the_same_seed_and_scores_a_failure_as_configured():
    """Known answer: errors 1, -, -, 15, 5 over rest's 10 at each seed give scores 0.1, 1, 1, 1.5, 0.5 when
    a failed run scores as rest (median 1), 0.1, inf, inf, 1.5, 0.5 when it scores as the worst (median
    1.5); two seeds without an error; five seeds give no distribution-free 95 % interval."""
    seeds = [1, 2, 3, 4, 5]
    errors = dict(zip(seeds, [1.0, math.nan, math.nan, 15.0, 5.0], strict=True))
    cells = {"100/p3_tf@p3_dc_motor": _cell(errors)}
    rest = {"do_nothing@p3_dc_motor": _cell(dict.fromkeys(seeds, 10.0))}
    (row,) = budgets.curve_rows(cells, rest, {"siso": seeds}, "do_nothing")
    assert row["score_median"] == pytest.approx(1.0)
    assert row["runs_with_error"] == "3 of 5" and row["seeds_without_error"] == "2, 3"
    assert row["samples"] == 100 and row["error_median"] == pytest.approx(15.0)
    assert row["score_ci_low"] == row["score_ci_high"] == "no 95 % interval"
    (worst,) = budgets.curve_rows(cells, rest, {"siso": seeds}, "worst")
    assert worst["score_median"] == pytest.approx(1.5)
    six = budgets.curve_rows({"100/p3_tf@p3_dc_motor": _cell({**errors, 6: 2.0})},
                             {"do_nothing@p3_dc_motor": _cell(dict.fromkeys([*seeds, 6], 10.0))},
                             {"siso": [*seeds, 6]}, "do_nothing")[0]  # fmt: skip
    assert (six["score_ci_low"], six["score_ci_high"]) == median_interval([0.1, 1, 1, 1.5, 0.5, 0.2])[1:3]


def test_range_scaled_weights_are_the_papers_in_range_units(paper_cfgs):
    """Bryson's rule relative to the paper's rig: each weight times the square of the plant's range (the
    linear slack times the range) is the paper's weight times the square of its own; on the paper's own
    plant the weights are the paper's; the paper's weights are kept under ``paper_weights``."""
    from papers.cross import tuning

    cfgs = {p: {**c, "seed": 1} for p, c in paper_cfgs.items()}
    wire, motor = (siso.build_plant(p, cfgs, 1) for p in ("p1_slack_wire", "p3_dc_motor"))
    p1, p3 = cfgs["p1_kmpc"], cfgs["p3_dc_motor"]
    span = lambda r: r[1] - r[0]  # noqa: E731
    m = tuning.p1_mpc(p1, motor, "range_scaled")
    assert m["Q"] * span(motor.y_range) ** 2 == pytest.approx(p1["mpc"]["Q"] * span(wire.y_range) ** 2)
    assert m["R"] * span(motor.u_range) ** 2 == pytest.approx(p1["mpc"]["R"] * span(wire.u_range) ** 2)
    assert m["input_range"] == motor.u_range
    assert tuning.p1_mpc(p1, motor, "paper_weights")["Q"] == p1["mpc"]["Q"]
    name = p3["mpc"]["paper_controller"]
    own, scaled = p3["mpc"]["controllers"][name], tuning.p3_mpc(p3, wire, "range_scaled")["controllers"][name]
    for key, power, plant_span, own_span in (("Q", 2, wire.y_range, motor.y_range),
                                             ("soft_linear", 1, wire.y_range, motor.y_range),
                                             ("R_du", 2, wire.u_range, motor.u_range)):  # fmt: skip
        assert scaled[key] * span(plant_span) ** power == pytest.approx(own[key] * span(own_span) ** power)
    same = tuning.p3_mpc(p3, motor, "range_scaled")["controllers"][name]
    weights = ("Q", "R_u", "R_du", "soft_quadratic", "soft_linear")
    assert all(same[k] == pytest.approx(own[k]) for k in weights)
    with pytest.raises(ValueError, match="unknown tuning"):
        tuning.p1_mpc(p1, motor, "bryson")


def test_the_committed_curve_covers_the_grid_and_meets_each_cell_at_its_own_budget(repo, cross):
    """budget_curve.csv (the study's sweep) holds every method that identifies on every plant of each family
    at every budget of its grid; where a budget's samples are the ones the method's own recipe collects
    (p3's step at 100, p1's nine sweeps at 748 on the wire, p2's two records at 5600 in both families,
    p4's whole campaign at 245 760), the budget cell is the seed sweep's cell at the grid's seeds, so its
    median staircase error is the seed sweep's over those seeds (same seeds, same draws)."""
    import statistics

    from common.tables import number, read_table
    from papers.cross.family_scores import FAMILY_SCORE

    rows = read_table(repo / "results" / "cross" / "budget_curve.csv")
    got = {(r["plant"], r["method"], int(r["budget"])) for r in rows}
    grid = {(p, m, b) for family, spec in FAMILIES.items() for b in cross["budgets"][family]
            for p in spec["plants"] for m in budgets.budget_methods(family)}  # fmt: skip
    assert got == grid
    swept = {(r["plant"], r["method"], int(r["seed"]), r["metric"]): number(r["value"])
             for r in read_table(repo / "results" / "cross" / "seed_sweep.csv")}  # fmt: skip
    met = 0
    for r in rows:
        seeds = cross["budget_seeds"][r["family"]]
        own = [swept.get((r["plant"], r["method"], s, "identification_samples"), math.nan) for s in seeds]
        errors = [swept.get((r["plant"], r["method"], s, FAMILY_SCORE[r["family"]]), math.nan) for s in seeds]
        finite = all(math.isfinite(e) for e in errors)
        if own == pytest.approx([float(r["samples"])] * len(seeds), rel=1e-3) and finite:  # 4 digits
            assert float(r["error_median"]) == pytest.approx(statistics.median(errors), rel=1e-3), r
            met += 1
    # the step methods at 100 on both plants, the sweep's at 748 on the wire, p2's at 5600 on the motor
    # (14, SISO); p2's at 5600 on the arm and p4's at 245 760 on both plants (the trunk's p2 has no error)
    assert met >= 17
