"""Helpers for the thin rule scripts: log to the rule's log file and the console, time each stage."""

from __future__ import annotations

import logging
import os
import sys
import time
from contextlib import contextmanager


def pin_threads() -> None:
    """One BLAS / OpenMP / torch thread per job: on 2 cores small problems run faster so, and Snakemake
    runs jobs in parallel. Must run before numpy is imported to reach BLAS."""
    for var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
        os.environ.setdefault(var, "1")


def rule_logger(smk) -> logging.Logger:
    """A logger writing to the rule's ``log:`` file and to stderr, named after the rule."""
    log = logging.getLogger(smk.rule)
    log.setLevel(logging.INFO)
    log.handlers.clear()
    fmt = logging.Formatter(f"[{smk.rule}] %(asctime)s %(message)s", "%H:%M:%S")
    handlers = [logging.StreamHandler(sys.stderr)]
    if smk.log:
        handlers.append(logging.FileHandler(smk.log[0], mode="w"))
    for h in handlers:
        h.setFormatter(fmt)
        log.addHandler(h)
    return log


@contextmanager
def stage(log: logging.Logger, what: str):
    """Log the start and the duration of one stage of a rule."""
    log.info("%s ...", what)
    t0 = time.perf_counter()
    yield
    log.info("%s done in %.2f s", what, time.perf_counter() - t0)


def rng_for(seed: int, name: str):
    """A Generator for one named experiment: independent streams per name, reproducible per seed."""
    import zlib

    import numpy as np

    return np.random.default_rng([int(seed), zlib.crc32(name.encode())])
