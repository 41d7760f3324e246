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


class NamedIntegrator(Integrator):
    outputs = ("position_m",)
    inputs = ("velocity_m_s",)


def test_a_run_carries_its_signal_names_through_save_and_load(tmp_path, rng):
    traj = run_closed_loop(NamedIntegrator(), Proportional(), np.ones((5, 1)), 4, rng)
    assert traj.names == {"y": ("position_m",), "u": ("velocity_m_s",), "r": ("position_reference_m",)}
    traj.save(tmp_path / "t.npz")
    assert Trajectory.load(tmp_path / "t.npz").names == traj.names
    open_loop = run_open_loop(NamedIntegrator(), np.ones(3), rng)
    assert open_loop.names == {"y": ("position_m",), "u": ("velocity_m_s",)}  # no reference, none named


def test_signal_labels_put_the_unit_in_brackets():
    from common.recording import label

    assert label("motor_angle_rad") == "motor angle [rad]"
    assert label("speed_rpm") == "speed [RPM]"
    assert label("servo3_deg") == "servo3 [deg]"
