import numpy as np
import pytest
import torch
from torch.func import functional_call, jacrev

from common.nn import MLP, flatten, jacobian, train_lm, unflatten


def test_closed_form_jacobian_equals_autograd(rng):
    net = MLP(3, 5, 2).double()
    X = torch.from_numpy(rng.normal(size=(7, 3)))
    w = flatten(net)
    shape = (3, 5, 2)
    names = [n for n, _ in net.named_parameters()]

    def f(v):
        params = dict(zip(names, unflatten(v, shape), strict=True))
        return functional_call(net, params, (X,)).reshape(-1)

    np.testing.assert_allclose(jacobian(w, X, shape).numpy(), jacrev(f)(w).numpy(), atol=1e-12)


def test_lm_fits_a_known_network_to_near_zero_error(rng):
    """Targets made by a 2-4-1 tanh net are fitted almost exactly by a 2-4-1 net."""
    teacher = MLP(2, 4, 1)
    with torch.no_grad():
        for p in teacher.parameters():
            p.copy_(torch.from_numpy(rng.normal(size=p.shape)))
    X = rng.uniform(-1, 1, size=(200, 2))
    with torch.no_grad():
        Y = teacher(torch.from_numpy(X)).numpy()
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


def test_saved_net_predicts_the_same(tmp_path, rng):
    from common.nn import FittedNet

    X = rng.uniform(-1, 1, size=(40, 2))
    fit = train_lm(X, X[:, :1] * X[:, 1:], 3, np.random.default_rng(0), max_epochs=20)
    fit.save(tmp_path / "n.json")
    np.testing.assert_array_equal(FittedNet.load(tmp_path / "n.json").predict(X), fit.predict(X))


@pytest.mark.parametrize("n_in,n_out", [(1, 1), (18, 3)])
def test_shapes(n_in, n_out, rng):
    fit = train_lm(rng.normal(size=(30, n_in)), rng.normal(size=(30, n_out)), 10, rng, max_epochs=3)
    assert fit.predict(rng.normal(size=(4, n_in))).shape == (4, n_out)
