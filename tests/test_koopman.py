import numpy as np
import pytest

from common.koopman import Dictionary, KoopmanPredictor, Legendre, LiftedState, UserDefined, edmd_with_input


def random_stable(rng, n, m):
    A = rng.normal(size=(n, n))
    A *= 0.9 / max(abs(np.linalg.eigvals(A)))
    return A, rng.normal(size=(n, m))


def trajectory(rng, A, B, steps):
    X = np.zeros((steps + 1, A.shape[0]))
    X[0] = rng.normal(size=A.shape[0])
    U = rng.normal(size=(steps, B.shape[1]))
    for k in range(steps):
        X[k + 1] = A @ X[k] + B @ U[k]
    return X[:-1], X[1:], U


def test_edmd_recovers_a_linear_system_exactly(rng):
    A, B = random_stable(rng, 4, 2)
    X, Y, U = trajectory(rng, A, B, 200)
    model = edmd_with_input(X, Y, U, Dictionary([]))
    np.testing.assert_allclose(model.A, A, atol=1e-10)
    np.testing.assert_allclose(model.B, B, atol=1e-10)
    np.testing.assert_array_equal(model.C, np.eye(4))


def test_svd_fit_equals_paper3_eq5_normal_equations_when_well_conditioned(rng):
    """K = M G^+ (p3 eq. 5) and the SVD least squares agree where the normal equations are harmless."""
    A, B = random_stable(rng, 2, 1)
    X, Y, U = trajectory(rng, A, B, 300)
    lift = Dictionary.from_spec([{"kind": "trigonometric"}])
    model = edmd_with_input(X, Y, U, lift)
    Zx, Zy = lift(X), lift(Y)
    W = np.hstack([Zx, U])
    m = len(X)
    M = Zy.T @ W / (m + 1)
    G = W.T @ W / (m + 1)
    K = M @ np.linalg.pinv(G)
    np.testing.assert_allclose(np.hstack([model.A, model.B]), K, atol=1e-8)


def test_known_nonlinear_system_is_exact_in_its_koopman_invariant_lift(rng):
    """x1+ = a x1, x2+ = b x2 + c x1^2 is linear in [x1, x2, x1^2]: EDMD must find it exactly."""
    a, b, c = 0.9, 0.5, 0.3
    X = rng.uniform(-1, 1, size=(100, 2))
    Y = np.column_stack([a * X[:, 0], b * X[:, 1] + c * X[:, 0] ** 2])
    lift = Dictionary([UserDefined(lambda X: X[:, :1] ** 2)])
    model = edmd_with_input(X, Y, np.zeros((100, 1)), lift)
    np.testing.assert_allclose(model.A, [[a, 0, 0], [0, b, c], [0, 0, a * a]], atol=1e-10)
    x0 = np.array([0.7, -0.2])
    pred = model.simulate(x0, np.zeros((5, 1)))
    x = x0.copy()
    for k in range(5):
        x = np.array([a * x[0], b * x[1] + c * x[0] ** 2])
        np.testing.assert_allclose(pred[k + 1], x, atol=1e-10)


def test_legendre_order_28_is_well_conditioned_on_minmax_normalised_one_sided_data(rng):
    x = rng.uniform(0.0, 0.6, size=(400, 1))  # one-sided, like a bending angle
    lift = Dictionary([Legendre(28)]).fit(x)
    Z = lift(x)
    assert Z.shape == (400, 29)
    assert np.linalg.matrix_rank(Z) == 29
    assert np.linalg.cond(Z) < 1e6
    xi = lift.terms[1].normalise(x)
    assert xi.min() == pytest.approx(-1.0) and xi.max() == pytest.approx(1.0)


def test_legendre_first_polynomials_are_the_closed_forms():
    leg = Legendre(3, lo=[-1.0], hi=[1.0])
    x = np.linspace(-1, 1, 7)[:, None]
    np.testing.assert_allclose(
        leg(x), np.column_stack([x, (3 * x**2 - 1) / 2, (5 * x**3 - 3 * x) / 2]), atol=1e-14
    )


def test_predictor_round_trips_through_json(tmp_path, rng):
    X = rng.uniform(0, 3, size=(50, 1))
    Y = 0.8 * X + 0.1 * X**2
    model = edmd_with_input(
        X, Y, rng.normal(size=(50, 1)), Dictionary.from_spec([{"kind": "legendre", "order": 4}])
    )
    model.save(tmp_path / "m.json")
    back = KoopmanPredictor.load(tmp_path / "m.json")
    np.testing.assert_array_equal(back.A, model.A)
    np.testing.assert_array_equal(back.lift(X), model.lift(X))
    np.testing.assert_array_equal(LiftedState(back.lift)([1.5]), model.lift_state([1.5]))


def test_unknown_lift_kind_names_the_allowed_ones():
    with pytest.raises(ValueError, match="allowed"):
        Dictionary.from_spec([{"kind": "wavelet"}])
