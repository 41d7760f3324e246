"""Paper 2: the multi-sine, the fuzzy scheduler, the controller on a linear plant, the arm's physics."""

import numpy as np
import pytest

from common.config import load_paper_config
from papers.p2_narx_fuzzy import experiments as ex
from papers.p2_narx_fuzzy.fuzzy import ALPHA_RULES, CENTRES, KD_RULES, KP_RULES, TaskSpacePID, schedule
from papers.p2_narx_fuzzy.narx import regressors
from papers.p2_narx_fuzzy.plant import equilibrium, make_plant, tendon_geometry


@pytest.fixture
def cfg(repo):
    return load_paper_config(repo / "papers" / "p2_narx_fuzzy")


def test_multisine_has_the_spectrum_it_was_asked_for(cfg):
    c = {**cfg, "excitation": {**cfg["excitation"], "samples": 2**14}}
    q, f, A = ex.multisine(c, np.random.default_rng(0))
    dt = cfg["plant"]["sample_time_s"]
    n = len(q)
    window = np.hanning(n)
    spectrum = 2 * np.abs(np.fft.rfft((q[:, 0] - q[:, 0].mean()) * window)) / window.sum()
    freqs = np.fft.rfftfreq(n, dt)
    for fj, aj in zip(f[0], A[0], strict=True):
        k = np.argmin(np.abs(freqs - fj))
        assert spectrum[k - 2 : k + 3].max() == pytest.approx(aj, rel=0.1)
    lo, hi = cfg["excitation"]["min_frequency_hz"], cfg["excitation"]["max_frequency_hz"]
    assert np.all((f >= lo) & (f <= hi))
    far = (freqs > 2 * hi) & (freqs < 5 * hi)
    assert spectrum[far].max() < 0.02 * A[0].max()  # nothing outside the band


def test_scheduler_returns_each_table_value_at_the_centre_of_its_cell():
    for i, e in enumerate(CENTRES):
        for j, de in enumerate(CENTRES):
            kp, kd, alpha = schedule(e, de)
            assert (kp, kd, alpha) == pytest.approx((KP_RULES[i, j], KD_RULES[i, j], ALPHA_RULES[i, j]))


def test_scheduler_stays_within_its_bounds_everywhere(rng):
    for e, de in rng.uniform(-3, 3, size=(2000, 2)):
        kp, kd, alpha = schedule(e, de)
        assert 0.0 <= kp <= 1.0 and 0.0 <= kd <= 1.0 and 2.0 <= alpha <= 5.0


def test_pid_converges_on_a_simple_linear_plant():
    """x = J q with a first-order lag: the task-space PID reaches the target without steady error."""
    rng = np.random.default_rng(1)
    J = rng.normal(size=(3, 6))
    pid = TaskSpacePID(0.05, (0.3, 0.6), (0.001, 0.002), 50.0, 500.0, lambda q, x: J, np.zeros(6), -1e3, 1e3)
    x, target = np.zeros(3), np.array([10.0, -5.0, 3.0])
    for _ in range(300):
        q = pid.step(x, target)
        x = 0.6 * x + 0.4 * (J @ q)
    np.testing.assert_allclose(x, target, atol=1e-3)


def test_tendons_never_push(rng, cfg):
    arm = make_plant(cfg["plant"])
    arm.reset(rng)
    for q in rng.uniform(-20, 150, size=(200, 6)):
        arm.step(q)
        assert np.all(arm.tensions() >= 0.0)


def test_equilibrium_is_the_minimum_of_the_energy(rng, cfg):
    p = make_plant(cfg["plant"]).p
    G = tendon_geometry(p.tendon_radius_mm)
    K = np.diag(np.repeat(p.bending_stiffness - p.gravity_softening(), 2))
    pull = rng.uniform(-2, 8, 6)
    u = equilibrium(pull, G, K, p.tendon_stiffness_n_per_mm)

    def energy(v):
        return 0.5 * v @ K @ v + 0.5 * p.tendon_stiffness_n_per_mm * np.sum(np.maximum(0, pull - G @ v) ** 2)

    for _ in range(200):
        assert energy(u) <= energy(u + rng.normal(scale=1e-3, size=4)) + 1e-12


def test_pulling_a_proximal_tendon_bends_the_arm_towards_it(cfg):
    arm = make_plant(cfg["plant"])
    arm.reset(np.random.default_rng(0))
    straight = arm.tip()
    for _ in range(100):
        arm.step([60, 0, 0, 0, 0, 0])  # tendon 1 sits at psi = 0, on +x
    assert arm.tip()[0] > straight[0] + 50
    assert arm.tip()[2] < straight[2]


def test_narx_regressors_have_18_inputs():
    q, x = np.arange(60.0).reshape(10, 6), np.arange(30.0).reshape(10, 3)
    phi, target = regressors(q, x)
    assert phi.shape == (8, 18) and target.shape == (8, 3)
    np.testing.assert_array_equal(phi[0], np.concatenate([q[1], q[0], x[1], x[0]]))
