"""Small feed-forward networks in numpy: MATLAB-style fitting nets (``mapminmax``, one tanh hidden layer,
linear outputs) once trained, and p4's sigmoid networks with their two trainers.

``FittedNet`` is what ``common.lm.train_lm`` (MATLAB's ``trainlm``, in torch) returns: plain weight
arrays, so that loading, predicting and the input Jacobian need no torch, and a control loop that calls
the net every sample pays no framework overhead.
"""

from __future__ import annotations

import json
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np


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


@dataclass
class TrainingRecord:
    epochs: int = 0
    stop_reason: str = ""
    train_mse: list[float] = field(default_factory=list)
    val_mse: list[float] = field(default_factory=list)
    best_epoch: int = 0


@dataclass
class FittedNet:
    """A trained fitting net y = W2 tanh(W1 xn + b1) + b2 on normalised xn, outputs mapped back by
    ``y_map``; ``predict`` works in physical units, rows are samples."""

    W1: np.ndarray  # (hidden, inputs)
    b1: np.ndarray  # (hidden,)
    W2: np.ndarray  # (outputs, hidden)
    b2: np.ndarray  # (outputs,)
    x_map: MinMax
    y_map: MinMax
    record: TrainingRecord

    @property
    def shape(self) -> tuple[int, int, int]:
        """(inputs, hidden neurons, outputs)."""
        return self.W1.shape[1], self.W1.shape[0], self.W2.shape[0]

    def predict(self, X: np.ndarray) -> np.ndarray:
        X = np.atleast_2d(np.asarray(X, float).T).T
        h = np.tanh(self.x_map.forward(X) @ self.W1.T + self.b1)
        return self.y_map.inverse(h @ self.W2.T + self.b2)

    def save(self, path: str | Path) -> None:
        d = {
            **{k: getattr(self, k).tolist() for k in ("W1", "b1", "W2", "b2")},
            "x_map": [self.x_map.lo.tolist(), self.x_map.hi.tolist()],
            "y_map": [self.y_map.lo.tolist(), self.y_map.hi.tolist()],
            "record": self.record.__dict__,
        }
        Path(path).write_text(json.dumps(d))

    @classmethod
    def load(cls, path: str | Path) -> FittedNet:
        d = json.loads(Path(path).read_text())
        x_map, y_map = (MinMax(np.array(lo), np.array(hi)) for lo, hi in (d["x_map"], d["y_map"]))
        weights = (np.array(d[k], float) for k in ("W1", "b1", "W2", "b2"))
        return cls(*weights, x_map, y_map, TrainingRecord(**d["record"]))


def input_jacobian(fit: FittedNet, x: np.ndarray) -> np.ndarray:
    """d outputs / d inputs (K x I) of a fitted one-hidden-layer net at x, in physical units."""
    z = fit.x_map.forward(np.asarray(x, float))
    h = np.tanh(fit.W1 @ z + fit.b1)
    dz_dx = 2.0 / fit.x_map._span()
    dy_dn = fit.y_map._span() / 2.0
    return dy_dn[:, None] * (fit.W2 * (1.0 - h**2)) @ (fit.W1 * dz_dx[None, :])


def divide_random(n: int, rng: np.random.Generator, val: float = 0.15, test: float = 0.15):
    """``dividerand``: random train / validation / test index sets."""
    order = rng.permutation(n)
    n_val, n_test = int(round(val * n)), int(round(test * n))
    return np.sort(order[n_val + n_test :]), np.sort(order[:n_val]), np.sort(order[n_val : n_val + n_test])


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
