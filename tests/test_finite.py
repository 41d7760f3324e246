"""Run-time non-finite values stop with their source (``common.finite``): a closed loop names the step and
the signal, a trainer the epoch and the weights."""

import numpy as np
import pytest

from common.finite import NonFiniteError, require_finite
from common.simulate import run_closed_loop


class Integrator:
    """x+ = x + u dt, measured exactly; its state grows without bound when u does."""

    inputs = ("u",)
    outputs = ("x",)
    dt = 0.1

    def reset(self, rng):
        self.x = 0.0
        return np.array([self.x])

    def step(self, u):
        self.x = self.x + float(u[0]) * self.dt
        return np.array([self.x])

    @property
    def true_state(self):
        return {"x": np.array(self.x)}


class NanAt:
    """Commands 1 until step ``k``, then NaN."""

    def __init__(self, k):
        self.k = k

    def reset(self):
        self.i = 0

    def step(self, y, r):
        self.i += 1
        return np.array([np.nan if self.i > self.k else 1.0])


def test_a_nan_command_stops_the_run_naming_the_step_and_the_signal(rng):
    with pytest.raises(NonFiniteError, match=r"NanAt on Integrator, step 3: the command u \('u',\)"):
        run_closed_loop(Integrator(), NanAt(3), None, 10, rng)


def test_an_infinite_state_stops_the_run_naming_the_state(rng):
    class Huge(NanAt):
        def step(self, y, r):
            return np.array([1e308])

    plant = Integrator()
    plant.dt = 10.0  # x = 1e308 * 10 = inf after the first step
    with pytest.raises(NonFiniteError, match=r"Huge on Integrator, step 1: the plant's state 'x'"):
        run_closed_loop(plant, Huge(0), None, 10, rng)


def test_a_finite_run_is_untouched(rng):
    traj = run_closed_loop(Integrator(), NanAt(100), None, 10, rng)
    np.testing.assert_allclose(traj.y[-1], [1.0])


def test_require_finite_names_the_first_bad_entry():
    require_finite([1.0, 2.0], "w", "here")
    with pytest.raises(NonFiniteError, match=r"here: w is not finite \(entry 1 = inf, 2 of 3\)"):
        require_finite([0.0, np.inf, np.nan], "w", "here")


def test_levenberg_marquardt_refuses_non_finite_targets(rng):
    from common.lm import train_lm

    X = rng.normal(size=(30, 2))
    Y = X[:, :1].copy()
    Y[4] = np.nan
    with pytest.raises(NonFiniteError, match="the targets Y"):
        train_lm(X, Y, 3, rng, max_epochs=2)


def test_the_mlp_trainer_names_the_epoch_its_weights_diverge_at(rng):
    from papers.p4_bcm_hybrid.networks import train_mlp_momentum

    X = rng.normal(size=(50, 2))
    with pytest.raises(NonFiniteError, match=r"MLP training, epoch \d+"):
        train_mlp_momentum(X, 1e3 * X, 4, rng, learning_rate=1e3, momentum=0.9, epochs=500)
