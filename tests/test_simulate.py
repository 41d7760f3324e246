import numpy as np

from common.simulate import Trajectory, run_closed_loop, run_open_loop


class Integrator:
    dt = 0.5

    def reset(self, rng):
        self.x = 0.0
        return np.array([self.x])

    def step(self, u):
        self.x += self.dt * float(u[0])
        return np.array([self.x])

    @property
    def true_state(self):
        return {"x": self.x}


class Proportional:
    def reset(self):
        pass

    def step(self, y, r):
        return np.array([1.0 * (r[0] - y[0])])


def test_p_control_of_an_integrator_converges_geometrically(rng):
    traj = run_closed_loop(Integrator(), Proportional(), np.ones((11, 1)), 10, rng)
    np.testing.assert_allclose(traj.y[:, 0], 1 - 0.5 ** np.arange(11), atol=1e-12)
    assert traj.u.shape == (11, 1) and np.isnan(traj.u[-1, 0])
    np.testing.assert_allclose(traj.t, 0.5 * np.arange(11))


def test_open_loop_replays_the_inputs_and_round_trips(tmp_path, rng):
    traj = run_open_loop(Integrator(), np.ones(4), rng)
    np.testing.assert_allclose(traj.y[:, 0], [0, 0.5, 1.0, 1.5, 2.0])
    traj.save(tmp_path / "t.npz")
    back = Trajectory.load(tmp_path / "t.npz")
    np.testing.assert_array_equal(back.extras["x"], traj.extras["x"])
