"""The relay experiment (common.relay) against python-control's stability margins of a known plant."""

import warnings

import control
import numpy as np
import pytest

from common.relay import relay_experiment


def test_relay_finds_the_ultimate_gain_and_period_of_a_third_order_lag():
    """G(s) = 1 / (s + 1)^3 sampled at 0.01 s: python-control's gain margin is Ku (about 8) at the phase
    crossover w (about sqrt 3), Tu = 2 pi / w. The describing function neglects the output's harmonics,
    which this plant attenuates about 18-fold at 3 w: the relay's Ku within 5 %, its Tu within 3 %."""
    dt = 0.01
    plant = control.c2d(control.tf([1], [1, 3, 3, 1]), dt)
    with warnings.catch_warnings():  # python-control falls back to its frequency-response method here
        warnings.simplefilter("ignore", UserWarning)
        gm, _, wcg, _ = control.margin(plant)
    ss = control.tf2ss(plant)
    A, B, C = (np.asarray(m) for m in (ss.A, ss.B, ss.C))
    state = np.zeros((A.shape[0], 1))

    def step(u):
        nonlocal state
        state = A @ state + B * u
        return float((C @ state)[0, 0])

    cycle = relay_experiment(step, 0.0, 0.0, amplitude=1.0, hysteresis=0.0, samples=5000, dt=dt)
    assert cycle.detected
    assert cycle.ku == pytest.approx(gm, rel=0.05)
    assert cycle.tu_s == pytest.approx(2 * np.pi / wcg, rel=0.03)


def test_a_relay_that_never_switches_finds_no_cycle():
    """A plant that does not answer the relay (its output stays within the hysteresis) has no cycle."""
    cycle = relay_experiment(lambda u: 0.0, 0.0, 0.0, amplitude=1.0, hysteresis=0.5, samples=200, dt=0.1)
    assert not cycle.detected and cycle.ku == np.inf and np.isnan(cycle.tu_s)


def test_a_cycle_within_twice_the_hysteresis_is_not_counted():
    """The output swings +-0.6 around the reference with hysteresis 0.5: a cycle, but one the hysteresis
    dominates (sqrt(a^2 - eps^2) is a third of a), so it is not taken as an ultimate cycle."""
    state = {"y": 0.0}

    def step(u):
        state["y"] = 0.6 * np.sign(u)
        return state["y"]

    cycle = relay_experiment(step, 0.0, 0.0, amplitude=1.0, hysteresis=0.5, samples=200, dt=0.1)
    assert cycle.cycles >= 3 and not cycle.detected


def test_a_sine_test_finds_the_phase_crossover_python_control_finds():
    """The sine test (common.sine_test) on the same sampled third-order lag, the loop closed as the
    relay's (u from the previous output): Ku and Tu within 1 % of python-control's gain margin and phase
    crossover, where the relay's describing function is only within 5 and 3 %."""
    from common.sine_test import sine_crossover

    dt = 0.01
    plant = control.c2d(control.tf([1], [1, 3, 3, 1]), dt)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", UserWarning)
        gm, _, wcg, _ = control.margin(plant)
    ss = control.tf2ss(plant)
    A, B, C = (np.asarray(m) for m in (ss.A, ss.B, ss.C))

    def fresh():
        state = np.zeros((A.shape[0], 1))

        def step(u):
            nonlocal state
            state = A @ state + B * u
            return float((C @ state)[0, 0])

        return step

    found = sine_crossover(fresh, 1.0, dt, samples=4000, grid_hz=np.arange(0.05, 1.0, 0.05), bisections=12)
    assert found.detected
    assert found.ku == pytest.approx(gm, rel=0.01)
    assert found.tu_s == pytest.approx(2 * np.pi / wcg, rel=0.01)

