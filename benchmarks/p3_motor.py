"""p3's motor alone on one core: the time of one 0.1 s sample (100 sub-steps), and a digest of the outputs.

    PYTHONPATH=. python benchmarks/p3_motor.py [--samples 3000] [--repeat 3]
    PYTHONPATH=/path/to/another/checkout python benchmarks/p3_motor.py     that checkout's motor

Steps the configured motor (``papers.p3_dc_motor.plant``) through three input records of ``--samples``
samples each, drawn from a fixed seed: uniform voltages over the range, a sequence of levels inside and
outside the dead zone (the rotor sticking, stopping and starting again), and a slow sine. Prints the best
of ``--repeat`` times per sample and the SHA-256 of every measured output and state, so two revisions'
runs can be compared bit for bit by their digests.
"""

from __future__ import annotations

import argparse
import hashlib
import os
import time

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

import numpy as np  # noqa: E402

from common.config import load_paper_config  # noqa: E402
from papers.p3_dc_motor import plant as motor  # noqa: E402


def inputs(kind: int, samples: int, rng: np.random.Generator) -> np.ndarray:
    """The commanded voltages of one record (``kind`` 0, 1, 2: uniform, levels, sine)."""
    if kind == 0:
        return rng.uniform(0.0, 12.0, samples)
    if kind == 1:
        return rng.choice([0.0, 0.3, 0.6, 1.0, 2.0, 12.0], samples)
    return 6.0 + 6.0 * np.sin(np.arange(samples) / 10.0) + rng.normal(0.0, 0.5, samples)


def run(samples: int) -> tuple[float, str]:
    """Seconds per sample over the three records, and the digest of their outputs and states."""
    cfg = load_paper_config(os.path.dirname(motor.__file__))  # the config of the code on the path
    digest, elapsed, count = hashlib.sha256(), 0.0, 0
    for kind in range(3):
        rng = np.random.default_rng(kind)
        plant = motor.make_plant(cfg["plant"])
        plant.reset(np.random.default_rng(100 + kind))
        record = inputs(kind, samples, rng)
        out = np.empty((samples, 5))
        t0 = time.perf_counter()
        for n, u in enumerate(record):
            out[n, 0] = plant.step(np.array([u]))[0]
            out[n, 1:4], out[n, 4] = plant.x, plant.edges
        elapsed += time.perf_counter() - t0
        count += samples
        digest.update(out.tobytes())
    return elapsed / count, digest.hexdigest()


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--samples", type=int, default=3000)
    ap.add_argument("--repeat", type=int, default=3)
    args = ap.parse_args()
    runs = [run(args.samples) for _ in range(args.repeat)]
    best = min(t for t, _ in runs)
    print(f"{best * 1e3:.3f} ms per sample (best of {args.repeat}); outputs {runs[0][1][:16]}")


if __name__ == "__main__":
    main()
