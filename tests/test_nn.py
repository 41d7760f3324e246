import numpy as np
import pytest
import torch
from torch.func import jacrev

from common.lm import forward, gauss_newton, nguyen_widrow, train_lm
from common.nn import FittedNet, input_jacobian


@pytest.mark.parametrize("cascade", [False, True])
def test_blocked_gauss_newton_system_equals_the_autograd_jacobians(rng, cascade):
    """J^T J and J^T e in blocks (J never formed) equal those of torch.func.jacrev's J, for a net with
    more than one input and output (the blocks' K and I are exercised) and one with one of each."""
    for shape in ((3, 5, 2), (1, 4, 1)):
        X = torch.from_numpy(rng.normal(size=(7, shape[0])))
        w = nguyen_widrow(shape, rng, cascade)
        e = forward(w, X, shape)[0] - torch.from_numpy(rng.normal(size=(7, shape[2])))
        J = jacrev(lambda v, s=shape, x=X: forward(v, x, s)[0].reshape(-1))(w)
        JtJ, Jte = gauss_newton(w, X, e, shape)
        np.testing.assert_allclose(JtJ.numpy(), (J.T @ J).numpy(), rtol=1e-12, atol=1e-12)
        np.testing.assert_allclose(Jte.numpy(), (J.T @ e.reshape(-1)).numpy(), rtol=1e-12, atol=1e-12)


def test_numpy_net_equals_the_torch_forward_pass_it_was_trained_with(rng):
    X = rng.uniform(-1, 1, size=(50, 2))
    fit = train_lm(X, np.sin(X[:, :1]) * X[:, 1:], 4, np.random.default_rng(1), max_epochs=5)
    w = torch.from_numpy(np.concatenate([a.ravel() for a in (fit.W1, fit.b1, fit.W2, fit.b2)]))
    torch_out = forward(w, torch.from_numpy(fit.x_map.forward(X)), fit.shape)[0].numpy()
    np.testing.assert_allclose(fit.predict(X), fit.y_map.inverse(torch_out), atol=1e-13)


@pytest.mark.parametrize("cascade", [False, True])
def test_input_jacobian_equals_finite_differences(rng, cascade):
    X = rng.uniform(-1, 1, size=(80, 3))
    Y = np.column_stack([X[:, 0] * X[:, 1], np.cos(X[:, 2])])
    fit = train_lm(X, Y, 6, rng, max_epochs=30, cascade=cascade)
    assert (fit.W0 is not None) == cascade
    x, h = np.array([0.2, -0.4, 0.1]), 1e-6
    fd = np.column_stack([(fit.predict(x + h * e[None]) - fit.predict(x - h * e[None]))[0] / (2 * h)
                          for e in np.eye(3)])  # fmt: skip
    np.testing.assert_allclose(input_jacobian(fit, x), fd, atol=1e-7)


def test_lm_fits_a_known_network_to_near_zero_error(rng):
    """Targets made by a 2-4-1 tanh net are fitted almost exactly by a 2-4-1 net."""
    W1, b1, W2, b2 = rng.normal(size=(4, 2)), rng.normal(size=4), rng.normal(size=(1, 4)), rng.normal(size=1)
    X = rng.uniform(-1, 1, size=(200, 2))
    Y = np.tanh(X @ W1.T + b1) @ W2.T + b2
    fits = [train_lm(X, Y, 4, np.random.default_rng(s), max_epochs=500, val_fraction=0, test_fraction=0)
            for s in range(3)]  # fmt: skip
    best = min(float(np.mean((f.predict(X) - Y) ** 2)) for f in fits)
    assert best < 1e-10 * float(np.var(Y)) + 1e-12


def test_lm_is_deterministic_for_a_seed(rng):
    X = rng.uniform(-1, 1, size=(80, 1))
    Y = np.sin(2 * X)
    a = train_lm(X, Y, 10, np.random.default_rng(5), max_epochs=50)
    b = train_lm(X, Y, 10, np.random.default_rng(5), max_epochs=50)
    np.testing.assert_array_equal(a.predict(X), b.predict(X))
    assert a.record.epochs == b.record.epochs


def test_validation_stop_keeps_the_best_validation_epoch(rng):
    X = rng.uniform(-1, 1, size=(60, 1))
    Y = X**2 + 0.3 * rng.normal(size=X.shape)  # noisy: training error keeps falling, validation does not
    fit = train_lm(X, Y, 10, np.random.default_rng(2), max_epochs=500)
    assert fit.record.stop_reason == "validation stop"
    assert fit.record.best_epoch == int(np.argmin(fit.record.val_mse)) + 1


@pytest.mark.parametrize("cascade", [False, True])
def test_saved_net_predicts_the_same(tmp_path, rng, cascade):
    X = rng.uniform(-1, 1, size=(40, 2))
    fit = train_lm(X, X[:, :1] * X[:, 1:], 3, np.random.default_rng(0), max_epochs=20, cascade=cascade)
    fit.save(tmp_path / "n.json")
    np.testing.assert_array_equal(FittedNet.load(tmp_path / "n.json").predict(X), fit.predict(X))


@pytest.mark.parametrize("n_in,n_out", [(1, 1), (18, 3)])
def test_shapes(n_in, n_out, rng):
    fit = train_lm(rng.normal(size=(30, n_in)), rng.normal(size=(30, n_out)), 10, rng, max_epochs=3)
    assert fit.predict(rng.normal(size=(4, n_in))).shape == (4, n_out)


def test_the_cascade_net_with_its_hidden_layer_removed_is_the_linear_least_squares_fit(rng):
    X = rng.uniform(-2, 3, size=(120, 4))
    Y = X @ rng.normal(size=(4, 2)) + rng.normal(size=2) + 0.1 * rng.normal(size=(120, 2))
    fit = train_lm(X, Y, 0, np.random.default_rng(3), max_epochs=50, val_fraction=0, test_fraction=0,
                   cascade=True)  # fmt: skip
    A = np.column_stack([X, np.ones(len(X))])
    ls = A @ np.linalg.lstsq(A, Y, rcond=None)[0]
    np.testing.assert_allclose(fit.predict(X), ls, atol=1e-8)


def test_a_plain_net_draws_the_same_initial_weights_as_before_cascade_existed():
    """The cascade layer's weights come last in the stream, so p1's and p4's nets are unchanged."""
    plain = nguyen_widrow((3, 5, 2), np.random.default_rng(0))
    cascade = nguyen_widrow((3, 5, 2), np.random.default_rng(0), cascade=True)
    np.testing.assert_array_equal(cascade[: len(plain)], plain)


def test_a_separate_validation_record_trains_on_every_row_and_stops_on_that_record(rng):
    X = rng.uniform(-1, 1, size=(60, 1))
    Y = X**2 + 0.3 * rng.normal(size=X.shape)
    Xv = rng.uniform(-1, 1, size=(60, 1))
    Yv = Xv**2 + 0.3 * rng.normal(size=Xv.shape)
    fit = train_lm(X, Y, 10, np.random.default_rng(2), max_epochs=500, validation=(Xv, Yv))
    assert fit.record.stop_reason == "validation stop"
    val_mse = [float(np.mean((fit.y_map.forward(Yv) - fit.y_map.forward(fit.predict(Xv))) ** 2))]
    assert min(fit.record.val_mse) == pytest.approx(val_mse[0], rel=1e-9)  # the kept weights: best on Xv
