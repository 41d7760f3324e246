import control
import numpy as np
import pytest

from papers.p3_dc_motor.sysid import ArxState, ContinuousTF, arx_state_space, tfest_2p0z


def test_tfest_recovers_a_known_two_pole_model_from_its_step_response():
    true = ContinuousTF(np.array([5679.0]), np.array([1.0, 35.7, 262.3]))
    u = np.full(101, 11.84)
    fit = tfest_2p0z(u, true.simulate(u, 0.1), 0.1)
    np.testing.assert_allclose(fit.den, true.den, rtol=1e-6)
    np.testing.assert_allclose(fit.num, true.num, rtol=1e-6)


def test_zoh_discretisation_agrees_with_python_control():
    tf = ContinuousTF(np.array([40.0]), np.array([1.0, 12.0, 20.0]))
    num_d, den_d = tf.discretize(0.1)
    ref = control.c2d(control.tf(tf.num, tf.den), 0.1, method="zoh")
    np.testing.assert_allclose(den_d, np.ravel(ref.den[0][0]), atol=1e-12)
    np.testing.assert_allclose(np.trim_zeros(num_d, "f"), np.ravel(ref.num[0][0]), atol=1e-12)


@pytest.mark.parametrize("den", [[1.0, 12.0, 20.0], [1.0, 6.0, 11.0, 6.0]])
def test_arx_state_space_reproduces_the_tf_from_measured_data(rng, den):
    tf = ContinuousTF(np.array([40.0]), np.array(den))
    u = rng.uniform(0, 12, size=60)
    y = tf.simulate(u, 0.1)
    A, B, C = arx_state_space(*tf.discretize(0.1))
    state = ArxState(order=len(den) - 1)
    state.reset()
    for k in range(len(u) - 1):
        z = state(y[k])
        assert (C @ (A @ z + B[:, 0] * u[k]))[0] == pytest.approx(y[k + 1], abs=1e-9)
        state.applied(u[k])
