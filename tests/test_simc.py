"""The study's SIMC PI baseline (papers.cross.simc): Smith's two-point fit recovers a first-order-plus-dead-
time plant, the SIMC rule gives Skogestad's numbers, and the PI brings such a plant to its reference."""

import numpy as np
import pytest

from papers.cross.simc import Fopdt, SimcPI, StepFitFailure, fopdt_step_fit, simc_gains


def fopdt_step(gain, tau, theta, u_step, dt=1e-3, t_end=8.0):
    t = np.arange(0.0, t_end, dt)
    y = np.where(t > theta, gain * u_step * (1 - np.exp(-(t - theta) / tau)), 0.0)
    return t, y


@pytest.mark.parametrize(("gain", "tau", "theta", "u_step"), [(2.0, 0.5, 0.2, 3.0), (-1.3, 1.0, 0.0, 0.5)])
def test_smiths_fit_recovers_a_first_order_plant_with_dead_time(gain, tau, theta, u_step):
    model = fopdt_step_fit(*fopdt_step(gain, tau, theta, u_step), u_step)
    assert model.gain == pytest.approx(gain, rel=1e-3)
    assert model.tau_s == pytest.approx(tau, rel=2e-3)  # 1.5 (ln(1/0.368) - ln(1/0.717)) = 1.0005
    assert model.theta_s == pytest.approx(theta, abs=2e-3)


def test_a_step_that_does_not_move_the_output_has_no_model():
    t = np.arange(0, 1, 0.1)
    with pytest.raises(StepFitFailure):
        fopdt_step_fit(t, np.zeros_like(t), 1.0)


def test_simc_gives_skogestads_tight_pi():
    """tau_c = theta: Kc = tau / (K 2 theta), tau_I = min(tau, 8 theta); a sampled PI adds dt / 2 to theta."""
    assert simc_gains(Fopdt(1.0, 1.0, 0.1), 0.0) == pytest.approx((5.0, 0.8))
    assert simc_gains(Fopdt(2.0, 10.0, 0.5), 0.0) == pytest.approx((5.0, 4.0))
    assert simc_gains(Fopdt(1.0, 1.0, 0.0), 0.2) == pytest.approx((5.0, 0.8))


def test_the_pi_brings_a_first_order_plant_with_dead_time_to_its_reference_and_stops_integrating_on_a_limit():
    gain, tau, theta, dt = 2.0, 0.5, 0.2, 0.01
    kc, tau_i = simc_gains(fopdt_step_fit(*fopdt_step(gain, tau, theta, 1.0), 1.0), dt)
    delay = int(round(theta / dt))
    for reference, u_range in ((1.0, (0.0, 10.0)), (3.0, (0.0, 1.2))):  # the second: the limit holds it short
        pi, y, queue, out = SimcPI(kc, tau_i, dt, 0.0, u_range), 0.0, [0.0] * delay, []
        for _ in range(int(10 / dt)):
            queue.append(float(pi.step([y], [reference])[0]))
            y += dt / tau * (gain * queue.pop(0) - y)
            out.append(y)
        if reference == 1.0:
            assert abs(out[-1] - reference) < 1e-3 and max(out) < 1.2 * reference
        else:
            assert out[-1] == pytest.approx(gain * 1.2, rel=1e-3)  # on the limit, the integral held
            assert pi.integral * kc < 10.0
