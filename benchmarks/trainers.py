"""The trainers' time per epoch beside the arithmetic they do, on one core.

    python benchmarks/trainers.py [--samples 2868] [--repeat 20]

LM (``common.lm.train_lm``, MATLAB's ``trainlm``) at p4's forward network (6 pressures -> 20 tanh
neurons -> 6 lengths, P = 266 weights) on ``--samples`` training rows (p4's forward network trains on
2868, 70 % of its 4096 samples): the Gauss-Newton system J^T J, J^T e as ``common.lm.gauss_newton``
builds it in blocks, beside what forming it costs, a product J^T J of a (n K x P) matrix (the
arithmetic a trainer that forms J does each epoch, J's construction not counted), and the solve of
(J^T J + mu I) dw = -J^T e. Momentum MLP (p4's ``train_mlp_momentum``) at NN_1's Table 1 shape (3
inputs -> 24 sigmoid neurons -> 6 outputs): one epoch's forward and backward pass, and apart its five
products and its logistic, the two parts an epoch cannot do without. Each is set beside
its floating-point operations (multiply-adds counted as two) and the rate they imply; the GEMM's rate is
the machine's practical peak on one core.
"""

from __future__ import annotations

import argparse
import time

from common.workflow import pin_numerics

pin_numerics()  # one thread and the kernels a workflow job runs, before numpy loads

import numpy as np  # noqa: E402
import torch  # noqa: E402

from common.lm import forward, gauss_newton, nguyen_widrow  # noqa: E402
from papers.p4_bcm_hybrid.networks import train_mlp_momentum  # noqa: E402


def best_time(fn, repeat: int) -> float:
    """The fastest of ``repeat`` calls (s): this machine's timing noise is of the order of a call."""
    fn()
    times = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t0)
    return min(times)


def lm_rows(n: int, repeat: int) -> list[tuple[str, float, float]]:
    shape = (6, 20, 6)
    n_in, n_h, n_out = shape
    rng = np.random.default_rng(0)
    w = nguyen_widrow(shape, rng)
    P = len(w)
    X = torch.from_numpy(rng.uniform(-1, 1, (n, n_in)))
    e = forward(w, X, shape)[0] - torch.from_numpy(rng.normal(size=(n, n_out)))
    J = torch.from_numpy(rng.normal(size=(n * n_out, P)))
    A, g = gauss_newton(w, X, e, shape)
    eye = torch.eye(P, dtype=torch.float64)
    m, f = n_in + 1, n_h + 1
    blocked_flops = 2 * n * ((n_h * m) ** 2 + n_h * m * f + f * f) + 2 * n * n_h * m
    formed_flops = 2.0 * n * n_out * P**2
    return [
        ("LM: J^T J formed (a GEMM of J's shape)", best_time(lambda: J.T @ J, repeat), formed_flops),
        ("LM: J^T J, J^T e in blocks (gauss_newton)", best_time(lambda: gauss_newton(w, X, e, shape), repeat),
         blocked_flops),
        ("LM: the solve (J^T J + mu I) dw = -J^T e", best_time(lambda: torch.linalg.solve(A + 1e-3 * eye, -g),
                                                               repeat), P**3 / 3.0 * 2),
    ]  # fmt: skip


def mlp_rows(n: int, repeat: int) -> list[tuple[str, float, float | None]]:
    """One momentum epoch at NN_1's Table 1 shape, and its two parts: the five products alone (at the
    epoch's shapes and layouts) and the logistic alone (``torch.sigmoid`` on the n x h pre-activations, no
    floating-point operations counted: its cost is the exponential's)."""
    rng = np.random.default_rng(0)
    X, T = rng.uniform(0, 2, (n, 3)), rng.normal(size=(n, 6))
    epochs = 50
    elapsed = best_time(lambda: train_mlp_momentum(X, T, 24, np.random.default_rng(1), epochs=epochs), repeat)
    i, h, k = 4, 24, 6  # inputs with the bias, hidden, outputs
    flops = 2 * n * (2 * i * h + 3 * (h + 1) * k)  # forward, output gradient, backward, input gradient
    Xa, W1, W2 = rng.uniform(-1, 1, (n, i)), rng.normal(size=(i, h)), rng.normal(size=(h + 1, k))
    Ha, err, back = rng.random((n, h + 1)), rng.normal(size=(n, k)), rng.normal(size=(n, h))
    Z = np.empty((n, h))

    def products():
        np.matmul(Xa, W1, out=Z)
        Ha @ W2
        Ha.T @ err
        np.matmul(err, W2[:-1].T, out=Z)
        Xa.T @ back

    Z_t, H_t = torch.from_numpy(rng.normal(0.0, 2.0, (n, h))), torch.empty(n, h, dtype=torch.float64)
    return [
        ("MLP: one momentum epoch (NN_1, 24 neurons)", elapsed / epochs, float(flops)),
        ("MLP: the epoch's five products alone", best_time(products, repeat), float(flops)),
        (f"MLP: the epoch's logistic alone ({n} x {h}, torch.sigmoid)",
         best_time(lambda: torch.sigmoid(Z_t, out=H_t), repeat), None),
    ]  # fmt: skip


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--samples", type=int, default=2868, help="training rows")
    ap.add_argument("--repeat", type=int, default=20)
    a = ap.parse_args()
    torch.set_num_threads(1)
    print("| step | time | floating-point operations | rate |")
    print("| --- | --- | --- | --- |")
    for name, seconds, flops in [*lm_rows(a.samples, a.repeat), *mlp_rows(a.samples, max(3, a.repeat // 5))]:
        if flops is None:
            print(f"| {name} | {seconds * 1e3:.2f} ms | | |")
        else:
            rate = flops / seconds / 1e9
            print(f"| {name} | {seconds * 1e3:.2f} ms | {flops / 1e6:.0f} M | {rate:.1f} GFLOP/s |")


if __name__ == "__main__":
    main()
