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


def _sigmoid(z):
    return 1.0 / (1.0 + np.exp(-z))


@dataclass
class SigmoidNet:
    """A three-layer network r = W2^T f1(W1^T p) (p4 eq. 8): sigmoid hidden layer, linear output, biases
    as an appended constant input; inputs and outputs min-max normalised; outputs bounded to the
    training range (p4 Sec. V-A: "the output must be bounded")."""

    W1: np.ndarray
    W2: np.ndarray
    x_map: MinMax
    y_map: MinMax

    def hidden(self, Xn: np.ndarray) -> np.ndarray:
        return _sigmoid(np.hstack([Xn, np.ones((len(Xn), 1))]) @ self.W1)

    def forward_normalised(self, Xn: np.ndarray) -> np.ndarray:
        H = self.hidden(Xn)
        return np.hstack([H, np.ones((len(H), 1))]) @ self.W2

    def predict(self, X: np.ndarray) -> np.ndarray:
        X = np.atleast_2d(np.asarray(X, float))
        Y = self.y_map.inverse(np.clip(self.forward_normalised(self.x_map.forward(X)), -1.0, 1.0))
        return Y

    def to_dict(self) -> dict:
        return {
            "W1": self.W1.tolist(),
            "W2": self.W2.tolist(),
            "x_map": [self.x_map.lo.tolist(), self.x_map.hi.tolist()],
            "y_map": [self.y_map.lo.tolist(), self.y_map.hi.tolist()],
        }

    @classmethod
    def from_dict(cls, d: dict) -> SigmoidNet:
        return cls(
            np.array(d["W1"]),
            np.array(d["W2"]),
            MinMax(*map(np.array, d["x_map"])),
            MinMax(*map(np.array, d["y_map"])),
        )


def _mse(net: SigmoidNet, Xn, Tn) -> float:
    return float(np.mean((net.forward_normalised(Xn) - Tn) ** 2))


def train_separate_learning(
    X, T, n_hidden: int, rng, lam: float = 1e-3, iterations: int = 60, X_val=None, T_val=None
) -> tuple[SigmoidNet, dict]:
    """The layer-by-layer "separate learning" (SL) scheme p4 cites [48] and describes (Sec. III-B).

    Inferred from p4's description (it does not spell the algorithm out): the network is split into the
    hidden->output and input->hidden sub-networks, trained in turn. (1) H-O: with the hidden outputs H
    fixed, W2 minimises ||[H 1] W2 - T||^2 + lambda ||W2||^2 (eq. 9's empirical risk with the penalty;
    damped least squares). (2) The ideal hidden values H* minimise ||H* W2 - T||^2 + lambda ||H* - H||^2
    per sample (a Newton step on the risk with respect to H), clipped into the sigmoid's range. (3) I-H:
    W1 fits the pre-activations logit(H*) by damped least squares. Repeated ``iterations`` times; the
    weights with the lowest validation (or training) MSE are kept. No random hidden targets, no
    perturbation: "divide and conquer".
    """
    X, T = np.atleast_2d(np.asarray(X, float)), np.atleast_2d(np.asarray(T, float))
    x_map, y_map = MinMax.fit(X), MinMax.fit(T)
    Xn, Tn = x_map.forward(X), y_map.forward(T)
    Xa = np.hstack([Xn, np.ones((len(Xn), 1))])
    has_val = X_val is not None
    Xv, Tv = (
        (x_map.forward(np.atleast_2d(X_val)), y_map.forward(np.atleast_2d(T_val))) if has_val else (Xn, Tn)
    )
    W1 = rng.normal(0.0, 1.0 / np.sqrt(Xa.shape[1]), size=(Xa.shape[1], n_hidden))
    eye_h = np.eye(n_hidden + 1)
    eye_x = np.eye(Xa.shape[1])
    best, best_mse, history = None, np.inf, []
    for _ in range(iterations):
        H = _sigmoid(Xa @ W1)
        Ha = np.hstack([H, np.ones((len(H), 1))])
        W2 = np.linalg.solve(Ha.T @ Ha + lam * eye_h, Ha.T @ Tn)
        net = SigmoidNet(W1.copy(), W2, x_map, y_map)
        v = _mse(net, Xv, Tv)
        history.append((_mse(net, Xn, Tn), v))
        if v < best_mse:
            best, best_mse = net, v
        Wh, b2 = W2[:-1], W2[-1]
        H_star = np.linalg.solve(Wh @ Wh.T + lam * np.eye(n_hidden), (Wh @ (Tn - b2).T + lam * H.T)).T
        H_star = np.clip(H_star, 1e-3, 1 - 1e-3)
        W1 = np.linalg.solve(Xa.T @ Xa + lam * eye_x, Xa.T @ np.log(H_star / (1 - H_star)))
    return best, {
        "train_mse": _mse(best, Xn, Tn),
        "val_mse": best_mse if has_val else np.nan,
        "history": history,
    }


def train_mlp_momentum(
    X,
    T,
    n_hidden: int,
    rng,
    learning_rate: float = 0.01,
    momentum: float = 0.5,
    epochs: int = 2000,
    X_val=None,
    T_val=None,
) -> tuple[SigmoidNet, dict]:
    """The plain multilayer-perceptron baseline: full-batch back-propagation with momentum (p4 Sec. V-A:
    learning rate 0.01 and momentum 0.5 from its grid search) on the same network and normalisation."""
    X, T = np.atleast_2d(np.asarray(X, float)), np.atleast_2d(np.asarray(T, float))
    x_map, y_map = MinMax.fit(X), MinMax.fit(T)
    Xn, Tn = x_map.forward(X), y_map.forward(T)
    Xa = np.hstack([Xn, np.ones((len(Xn), 1))])
    W1 = rng.normal(0.0, 1.0 / np.sqrt(Xa.shape[1]), size=(Xa.shape[1], n_hidden))
    W2 = rng.normal(0.0, 1.0 / np.sqrt(n_hidden + 1), size=(n_hidden + 1, Tn.shape[1]))
    v1, v2 = np.zeros_like(W1), np.zeros_like(W2)
    n = len(Xn)
    for _ in range(epochs):
        H = _sigmoid(Xa @ W1)
        Ha = np.hstack([H, np.ones((n, 1))])
        err = Ha @ W2 - Tn
        g2 = Ha.T @ err / n
        g1 = Xa.T @ ((err @ W2[:-1].T) * H * (1 - H)) / n
        v2 = momentum * v2 - learning_rate * g2
        v1 = momentum * v1 - learning_rate * g1
        W2, W1 = W2 + v2, W1 + v1
    net = SigmoidNet(W1, W2, x_map, y_map)
    has_val = X_val is not None
    val = (
        _mse(net, x_map.forward(np.atleast_2d(X_val)), y_map.forward(np.atleast_2d(T_val)))
        if has_val
        else np.nan
    )
    return net, {"train_mse": _mse(net, Xn, Tn), "val_mse": val}
