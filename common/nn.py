"""Small feed-forward networks trained by Levenberg-Marquardt, in the manner of MATLAB's ``trainlm``.

MATLAB's fitting networks, which p1 (and p2, p4) use: inputs and targets mapped to [-1, 1] per channel
(``mapminmax``), one tanh hidden layer, a linear output layer, Nguyen-Widrow initial weights, random
70/15/15 division into training/validation/test samples, and ``trainlm``: each epoch solves
(J^T J + mu I) dw = -J^T e, mu starting at 1e-3, x0.1 after a step that lowers the error and x10 until
one does, stopping at ``max_epochs``, ``mu > mu_max`` or after ``max_fail`` epochs in a row without a
lower validation error (the weights of the best validation epoch are kept). No library ships this
trainer for torch, so it is written here; the Jacobian comes from ``torch.func.jacrev``.
Torch runs in float64 and on one thread (small problems run faster so on 2 cores).
"""

from __future__ import annotations

import json
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import torch

torch.set_num_threads(1)
DTYPE = torch.float64


@dataclass
class MinMax:
    """``mapminmax``: y = 2 (x - lo) / (hi - lo) - 1 per column (constant columns map to 0)."""

    lo: np.ndarray
    hi: np.ndarray

    @classmethod
    def fit(cls, X: np.ndarray) -> MinMax:
        return cls(X.min(axis=0), X.max(axis=0))

    def _span(self):
        span = self.hi - self.lo
        return np.where(span > 0, span, 1.0)

    def forward(self, X):
        return 2.0 * (X - self.lo) / self._span() - 1.0

    def inverse(self, Z):
        return (Z + 1.0) * self._span() / 2.0 + self.lo


class MLP(torch.nn.Module):
    def __init__(self, n_in: int, n_hidden: int, n_out: int):
        super().__init__()
        self.hidden = torch.nn.Linear(n_in, n_hidden, dtype=DTYPE)
        self.out = torch.nn.Linear(n_hidden, n_out, dtype=DTYPE)

    def forward(self, x):
        return self.out(torch.tanh(self.hidden(x)))


def nguyen_widrow(net: MLP, rng: np.random.Generator) -> None:
    """Nguyen-Widrow initial hidden weights for inputs in [-1, 1]; output weights uniform in [-1, 1]."""
    n_hidden, n_in = net.hidden.weight.shape
    beta = 0.7 * n_hidden ** (1.0 / n_in)
    W = rng.uniform(-1, 1, size=(n_hidden, n_in))
    W *= beta / np.linalg.norm(W, axis=1, keepdims=True)
    b = beta * np.linspace(-1, 1, n_hidden) * np.sign(W[:, 0]) if n_hidden > 1 else np.zeros(1)
    with torch.no_grad():
        net.hidden.weight.copy_(torch.from_numpy(W))
        net.hidden.bias.copy_(torch.from_numpy(b))
        net.out.weight.copy_(torch.from_numpy(rng.uniform(-1, 1, size=net.out.weight.shape)))
        net.out.bias.copy_(torch.from_numpy(rng.uniform(-1, 1, size=net.out.bias.shape)))


@dataclass
class TrainingRecord:
    epochs: int = 0
    stop_reason: str = ""
    train_mse: list[float] = field(default_factory=list)
    val_mse: list[float] = field(default_factory=list)
    best_epoch: int = 0


@dataclass
class FittedNet:
    """A trained network with its input/output normalisation; ``predict`` works in physical units."""

    net: MLP
    x_map: MinMax
    y_map: MinMax
    record: TrainingRecord

    def predict(self, X: np.ndarray) -> np.ndarray:
        X = np.atleast_2d(np.asarray(X, float).T).T
        with torch.no_grad():
            Z = self.net(torch.from_numpy(self.x_map.forward(X)))
        return self.y_map.inverse(Z.numpy())

    def save(self, path: str | Path) -> None:
        state = {k: v.tolist() for k, v in self.net.state_dict().items()}
        d = {
            "shape": [self.net.hidden.in_features, self.net.hidden.out_features, self.net.out.out_features],
            "state": state,
            "x_map": [self.x_map.lo.tolist(), self.x_map.hi.tolist()],
            "y_map": [self.y_map.lo.tolist(), self.y_map.hi.tolist()],
            "record": self.record.__dict__,
        }
        Path(path).write_text(json.dumps(d))

    @classmethod
    def load(cls, path: str | Path) -> FittedNet:
        d = json.loads(Path(path).read_text())
        net = MLP(*d["shape"])
        net.load_state_dict({k: torch.tensor(v, dtype=DTYPE) for k, v in d["state"].items()})
        x_map, y_map = (MinMax(np.array(lo), np.array(hi)) for lo, hi in (d["x_map"], d["y_map"]))
        return cls(net, x_map, y_map, TrainingRecord(**d["record"]))


def flatten(net: MLP) -> torch.Tensor:
    """The weight vector [W1, b1, W2, b2] (row-major), the order ``jacobian`` uses."""
    return torch.cat([p.detach().reshape(-1) for p in net.parameters()])


def unflatten(w: torch.Tensor, shape: tuple[int, int, int]):
    n_in, n_h, n_out = shape
    sizes = [n_h * n_in, n_h, n_out * n_h, n_out]
    W1, b1, W2, b2 = torch.split(w, sizes)
    return W1.view(n_h, n_in), b1, W2.view(n_out, n_h), b2


def forward(w: torch.Tensor, X: torch.Tensor, shape):
    """Outputs (n, K) and hidden activations (n, H) of the net with weight vector w."""
    W1, b1, W2, b2 = unflatten(w, shape)
    h = torch.tanh(X @ W1.T + b1)
    return h @ W2.T + b2, h


def jacobian(w: torch.Tensor, X: torch.Tensor, shape) -> torch.Tensor:
    """d vec(outputs) / d w, shape (n K, P), for y = W2 tanh(W1 x + b1) + b2 (closed form)."""
    W2 = unflatten(w, shape)[2]
    n, K = X.shape[0], shape[2]
    _, h = forward(w, X, shape)
    a = 1.0 - h**2  # tanh'
    db1 = W2[None, :, :] * a[:, None, :]  # (n, K, H)
    dW1 = db1[..., None] * X[:, None, None, :]  # (n, K, H, I)
    eye = torch.eye(K, dtype=w.dtype)
    dW2 = eye[None, :, :, None] * h[:, None, None, :]  # (n, K, K, H)
    db2 = eye.expand(n, K, K)
    return torch.cat([t.reshape(n * K, -1) for t in (dW1, db1, dW2, db2)], dim=1)


def divide_random(n: int, rng: np.random.Generator, val: float = 0.15, test: float = 0.15):
    """``dividerand``: random train / validation / test index sets."""
    order = rng.permutation(n)
    n_val, n_test = int(round(val * n)), int(round(test * n))
    return np.sort(order[n_val + n_test :]), np.sort(order[:n_val]), np.sort(order[n_val : n_val + n_test])


def train_lm(
    X: np.ndarray,
    Y: np.ndarray,
    n_hidden: int,
    rng: np.random.Generator,
    max_epochs: int = 1000,
    mu: float = 1e-3,
    mu_dec: float = 0.1,
    mu_inc: float = 10.0,
    mu_max: float = 1e10,
    max_fail: int = 6,
    goal: float = 0.0,
    min_grad: float = 1e-7,
    val_fraction: float = 0.15,
    test_fraction: float = 0.15,
) -> FittedNet:
    """Fit Y ~ net(X) (rows are samples) by Levenberg-Marquardt on the normalised MSE (``trainlm``)."""
    X = np.atleast_2d(np.asarray(X, float).T).T
    Y = np.atleast_2d(np.asarray(Y, float).T).T
    x_map, y_map = MinMax.fit(X), MinMax.fit(Y)
    Xn, Yn = torch.from_numpy(x_map.forward(X)), torch.from_numpy(y_map.forward(Y))
    tr, va, _ = divide_random(len(X), rng, val_fraction, test_fraction)
    net = MLP(X.shape[1], n_hidden, Y.shape[1])
    nguyen_widrow(net, rng)
    shape = (X.shape[1], n_hidden, Y.shape[1])

    def residual(w, idx):
        return (forward(w, Xn[idx], shape)[0] - Yn[idx]).reshape(-1)

    def mse(w, idx):
        return float(torch.mean(residual(w, idx) ** 2))

    w = flatten(net)
    record = TrainingRecord()
    has_val = len(va) > 0
    best_w, best_val, fails = w.clone(), mse(w, va) if has_val else np.inf, 0
    err = mse(w, tr)
    eye = torch.eye(len(w), dtype=DTYPE)
    for epoch in range(1, max_epochs + 1):
        e = residual(w, tr)
        J = jacobian(w, Xn[tr], shape)
        JtJ, g = J.T @ J, J.T @ e
        if float(torch.linalg.norm(g)) < min_grad:
            record.stop_reason = "minimum gradient"
            break
        while mu <= mu_max:
            step = torch.linalg.solve(JtJ + mu * eye, -g)
            new_err = mse(w + step, tr)
            if new_err < err:
                w, err, mu = w + step, new_err, mu * mu_dec
                break
            mu *= mu_inc
        else:
            record.stop_reason = "mu reached its maximum"
            break
        record.train_mse.append(err)
        record.epochs = epoch
        if has_val:
            v = mse(w, va)
            record.val_mse.append(v)
            if v < best_val:
                best_w, best_val, fails, record.best_epoch = w.clone(), v, 0, epoch
            else:
                fails += 1
                if fails >= max_fail:
                    record.stop_reason = "validation stop"
                    break
        else:
            best_w, record.best_epoch = w.clone(), epoch
        if err <= goal:
            record.stop_reason = "performance goal met"
            break
    else:
        record.stop_reason = "maximum epochs"
    with torch.no_grad():
        for p, t in zip(net.parameters(), unflatten(best_w, shape), strict=True):
            p.copy_(t)
    return FittedNet(net, x_map, y_map, record)


def input_jacobian(fit: FittedNet, x: np.ndarray) -> np.ndarray:
    """d outputs / d inputs (K x I) of a fitted one-hidden-layer net at x, in physical units."""
    W1, b1 = fit.net.hidden.weight.detach().numpy(), fit.net.hidden.bias.detach().numpy()
    W2 = fit.net.out.weight.detach().numpy()
    z = fit.x_map.forward(np.asarray(x, float))
    h = np.tanh(W1 @ z + b1)
    dz_dx = 2.0 / fit.x_map._span()
    dy_dn = fit.y_map._span() / 2.0
    return dy_dn[:, None] * (W2 * (1.0 - h**2)) @ (W1 * dz_dx[None, :])
