"""The p3 plant shows the phenomena it models: rated speed, friction dead zone, PWM quantisation and
saturation, the encoder chain of Sec. II-E; its runs vary with the seed as a bench's do, and are
deterministic per seed."""

import dataclasses
from pathlib import Path

import numpy as np
import pytest

from common.config import load_paper_config
from papers.p3_dc_motor.experiments import collect_step
from papers.p3_dc_motor.plant import BenchSpread, EncoderChain, EncoderDCMotor, make_plant

CFG = load_paper_config(Path(__file__).parents[1] / "papers" / "p3_dc_motor")
#: the configured motor's parameters; tests vary one of them or the measurement chain
MOTOR = make_plant(CFG["plant"]).p
NO_SPREAD = BenchSpread(supply_voltage_sd_v=0.0, friction_sd=0.0)


def motor(params=MOTOR, window=1, tau=0.1, bench=NO_SPREAD):
    return EncoderDCMotor(params, EncoderChain(480, 0.1, window, tau), bench)


def settle(plant, u, steps=40, seed=0):
    plant.reset(np.random.default_rng(seed))
    for _ in range(steps):
        y = plant.step(u)
    return y[0], plant.true_state


def test_rated_voltage_gives_rated_no_load_speed():
    params = dataclasses.replace(MOTOR, full_duty_voltage_v=12.0)
    _, state = settle(motor(params), 12.0)
    assert state["output_speed_rpm"] == pytest.approx(260.0, rel=1e-3)


def test_coulomb_friction_gives_a_dead_zone():
    p = MOTOR
    dead_zone_v = p.friction[0] / p.torque_constant * p.resistance_ohm
    plant = motor(p)
    assert settle(plant, 0.8 * dead_zone_v)[1]["output_speed_rpm"] == 0.0
    assert settle(plant, 1.5 * dead_zone_v)[1]["output_speed_rpm"] > 0.5


def test_driver_quantises_to_8_bits_and_saturates():
    plant = motor()
    assert plant.driver_voltage(20.0) == pytest.approx(11.84)
    assert plant.driver_voltage(-3.0) == 0.0
    step = 11.84 / 255
    v = plant.driver_voltage(5.0)
    assert v / step == pytest.approx(round(v / step), abs=1e-9)


def test_measured_speed_is_quantised_by_the_edge_count_not_by_added_noise():
    plant = motor(tau=0.0)  # no low-pass: raw counts / window
    plant.reset(np.random.default_rng(1))
    rpm_per_count = 60.0 / (480 * 0.1)
    for _ in range(30):
        y = plant.step(6.0)[0]
        assert y / rpm_per_count == pytest.approx(round(y / rpm_per_count), abs=1e-9)
    true = plant.true_state["output_speed_rpm"]
    assert abs(y - true) <= rpm_per_count


def test_a_longer_count_window_gives_a_finer_speed_resolution():
    ys = {}
    for window in (1, 4):
        plant = motor(window=window, tau=0.0)
        plant.reset(np.random.default_rng(2))
        ys[window] = [plant.step(3.0)[0] for _ in range(60)][20:]
    assert np.ptp(ys[4]) < np.ptp(ys[1])


def test_same_seed_same_run_other_seed_other_quantisation():
    def run(seed):
        plant = motor()
        plant.reset(np.random.default_rng(seed))
        return np.array([plant.step(4.0)[0] for _ in range(50)])

    np.testing.assert_array_equal(run(7), run(7))
    assert not np.array_equal(run(7), run(8))


def test_the_counting_chain_gives_1_25_rpm_per_edge_at_k_0_1_s_and_480_counts_per_turn():
    chain = EncoderChain(480, 0.1, 1, 0.0)
    assert chain.sample(0) == 0.0
    assert chain.sample(1) == 1.25  # one edge in 0.1 s: 60 / (480 x 0.1) RPM
    assert chain.rpm_per_count == 1.25
    slow = EncoderChain(480, 0.1, 10, 0.0)  # k = 1 s
    for count in np.linspace(0, 480, 11):
        rpm = slow.sample(int(count))
    assert rpm == 60.0  # one output turn (480 edges) in one second


def test_the_chain_counts_exactly_the_edges_the_shaft_passes():
    plant = motor()
    plant.reset(np.random.default_rng(3))
    for _ in range(20):
        plant.step(6.0)
    expected = np.floor(plant.x[2] * 3 / (2 * np.pi) + plant.phase) - np.floor(plant.phase)
    assert plant.edges == expected
    assert plant.edges / 480 == pytest.approx(plant.x[2] / (2 * np.pi * 160), abs=1 / 480)


def test_the_low_pass_lags_the_count_by_its_time_constant():
    chain = EncoderChain(480, 0.1, 1, 0.2)
    ys = [chain.sample(8 * k) for k in range(1, 40)]  # a constant 10 RPM count rate
    assert ys[0] == pytest.approx(10.0 * (1 - np.exp(-0.5)))
    assert ys[-1] == pytest.approx(10.0, rel=1e-6)


def test_two_seeds_give_different_identification_data_and_one_seed_the_same():
    a, b = (collect_step({**CFG, "seed": s}, "step_response") for s in (7, 11))
    again = collect_step({**CFG, "seed": 7}, "step_response")
    np.testing.assert_array_equal(a.y, again.y)
    assert not np.array_equal(a.y, b.y)
    assert a.extras["supply_voltage_v"][0] != b.extras["supply_voltage_v"][0]
    assert abs(a.y[-20:, 0].mean() - b.y[-20:, 0].mean()) > 0.1  # the steady speed moves, not just the phase


def test_no_spread_keeps_the_measured_supply_voltage():
    plant = motor()
    plant.reset(np.random.default_rng(0))
    assert plant.supply_v == 11.84 and plant.friction_scale == 1.0
    assert plant.driver_voltage(20.0) == pytest.approx(11.84)


def test_the_spread_study_spans_the_declared_assumption_ranges():
    from common.compare import load_published

    assumptions = {a["key"]: a for a in load_published(Path(__file__).parents[1] / "papers" / "p3_dc_motor"
                                                       / "published.yaml")["assumptions"]}  # fmt: skip
    settings = CFG["validation"]["spread_study"]["settings"]
    keys = ("plant.supply_voltage_sd_v", "plant.friction_sd")
    assert settings["top of both ranges"] == [assumptions[k]["range"][1] for k in keys]
    assert settings["configured spread"] == [assumptions[k]["value"] for k in keys]


#: a joint sample of the declared assumptions (Latin hypercube, design seed 12345, sample 26 of 400) on
#: which the MPC loop stalls on stiction: the true shaft speed at the last sample equals the first, 0, so
#: stepinfo has no step; the seed row used to raise there
STALLING = {"plant.count_window_samples": 5, "plant.lowpass_time_constant_s": 0.2828,
            "plant.resistance_ohm": 10.97, "plant.inductance_h": 0.002947, "plant.no_load_current_a": 0.08853,
            "plant.coulomb_share": 0.59995, "plant.mechanical_time_constant_s": 0.01511,
            "plant.supply_voltage_sd_v": 0.02795, "plant.friction_sd": 0.1393,
            "mpc.duration_s": 27.95}  # fmt: skip


def test_the_motor_bound_is_the_frictionless_no_load_speed_of_the_runs_supply():
    from papers.p3_dc_motor.plant import speed_bound

    p = MOTOR
    assert speed_bound(p, p.rated_voltage_v).limit > p.rated_speed_rpm  # the rating is at its no-load current
    rated = speed_bound(p, p.rated_voltage_v).limit
    assert speed_bound(p, 2 * p.rated_voltage_v).limit == pytest.approx(2 * rated)


def test_a_stalled_loop_gives_its_reason_not_an_exception():
    from common.overlays import apply_changes
    from papers.p3_dc_motor.experiments import seed_row

    row = seed_row(apply_changes(CFG, STALLING), CFG["seed"])
    outcomes = row["outcomes"]["tables/table2_closed_loop.csv"]
    stalled = [name for name, r in outcomes.items() if "true speed: the step has no size" in r["reason"]]
    assert stalled
    for name in stalled:
        assert np.isnan(row["tables"]["tables/table2_closed_loop.csv"][name]["true_rise_time_s"])
