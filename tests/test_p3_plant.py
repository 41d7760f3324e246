"""The p3 plant shows the phenomena it models: rated speed, friction dead zone, PWM quantisation and
saturation, encoder-count quantisation; and it is deterministic per seed."""

import dataclasses
from pathlib import Path

import numpy as np
import pytest

from common.config import load_paper_config
from papers.p3_dc_motor.plant import EncoderDCMotor, make_plant

#: the configured motor's parameters; tests vary one of them or the measurement chain
MOTOR = make_plant(load_paper_config(Path(__file__).parents[1] / "papers" / "p3_dc_motor")["plant"]).p


def settle(plant, u, steps=40, seed=0):
    plant.reset(np.random.default_rng(seed))
    for _ in range(steps):
        y = plant.step(u)
    return y[0], plant.true_state


def test_rated_voltage_gives_rated_no_load_speed():
    params = dataclasses.replace(MOTOR, full_duty_voltage_v=12.0)
    _, state = settle(EncoderDCMotor(params, 0.1, 1, 0.1), 12.0)
    assert state["output_speed_rpm"] == pytest.approx(260.0, rel=1e-3)


def test_coulomb_friction_gives_a_dead_zone():
    p = MOTOR
    dead_zone_v = p.friction[0] / p.torque_constant * p.resistance_ohm
    plant = EncoderDCMotor(p, 0.1, 1, 0.1)
    assert settle(plant, 0.8 * dead_zone_v)[1]["output_speed_rpm"] == 0.0
    assert settle(plant, 1.5 * dead_zone_v)[1]["output_speed_rpm"] > 0.5


def test_driver_quantises_to_8_bits_and_saturates():
    plant = EncoderDCMotor(MOTOR, 0.1, 1, 0.1)
    assert plant.driver_voltage(20.0) == pytest.approx(11.84)
    assert plant.driver_voltage(-3.0) == 0.0
    step = 11.84 / 255
    v = plant.driver_voltage(5.0)
    assert v / step == pytest.approx(round(v / step), abs=1e-9)


def test_measured_speed_is_quantised_by_the_edge_count_not_by_added_noise():
    plant = EncoderDCMotor(MOTOR, 0.1, 1, 0.0)  # no low-pass: raw counts / window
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
        plant = EncoderDCMotor(MOTOR, 0.1, window, 0.0)
        plant.reset(np.random.default_rng(2))
        ys[window] = [plant.step(3.0)[0] for _ in range(60)][20:]
    assert np.ptp(ys[4]) < np.ptp(ys[1])


def test_same_seed_same_run_other_seed_other_quantisation():
    def run(seed):
        plant = EncoderDCMotor(MOTOR, 0.1, 1, 0.1)
        plant.reset(np.random.default_rng(seed))
        return np.array([plant.step(4.0)[0] for _ in range(50)])

    np.testing.assert_array_equal(run(7), run(7))
    assert not np.array_equal(run(7), run(8))
