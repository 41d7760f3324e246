"""What every rule shares: the numerics every job runs with (threads, SIMD level), the code and config
sections a rule declares (``code_inputs``, ``sections``), and the thin scripts' logging, stage timing,
progress reports and named random streams."""

from __future__ import annotations

import logging
import os
import sys
import time
from contextlib import contextmanager

#: The SIMD level every job computes at on x86-64, whatever the machine offers: OpenBLAS, numpy's
#: dispatched loops, MKL (inside torch) and ATen each pick kernels by CPU, and kernels of different width
#: sum in a different order, so the same code gave tables differing in the 4th digit between an AVX2
#: and a wider machine (README, "Identical results on every machine"). AVX2 (x86-64-v3) is the widest
#: level all the machines this project runs on share.
X86_V3_PINS = {
    "OPENBLAS_CORETYPE": "Haswell",  # OpenBLAS's AVX2 kernels (it reports Haswell on AVX2 AMD too)
    "NPY_DISABLE_CPU_FEATURES": "X86_V4 AVX512_ICL AVX512_SPR",  # numpy: no AVX-512 loops
    "MKL_CBWR": "AVX2",  # MKL's conditional numerical reproducibility at AVX2
    "ATEN_CPU_CAPABILITY": "avx2",  # torch's own vectorised kernels
}

#: glibc's malloc keeps the memory numpy's large temporaries free for the next one: by default an array
#: over 128 KiB may be a fresh mmap (or a heap top trimmed back) each time, whose pages are faulted in
#: again (p4's 16 SL trainings of NN_1 for Table 1, alone on one core: 1.81 and 1.84 s so, 1.60 and 1.67
#: s with these). Only where memory comes from changes, not a value.
MALLOC_REUSE = {
    "MALLOC_MMAP_THRESHOLD_": str(32 * 2**20),  # arrays up to 32 MiB from the heap (glibc's largest)
    "MALLOC_TRIM_THRESHOLD_": str(128 * 2**20),  # and up to 128 MiB of freed heap kept for reuse
}


def _has_avx2() -> bool:
    try:
        with open("/proc/cpuinfo") as f:
            return any(line.startswith("flags") and " avx2" in line for line in f)
    except OSError:
        return False


def pin_numerics() -> None:
    """One BLAS / OpenMP thread per job (on 2 cores small problems run faster so, and Snakemake runs
    jobs in parallel), malloc reusing freed memory (``MALLOC_REUSE``) and, on x86-64 with AVX2, the
    kernels of ``X86_V3_PINS``, so that tables and figures are the same on every machine. Must run before
    numpy is imported to reach its libraries (malloc's variables act on the processes started after it:
    the jobs); the Snakefile calls it, so every job inherits it. A variable already set is left as it is."""
    import platform

    for var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
        os.environ.setdefault(var, "1")
    for var, value in MALLOC_REUSE.items():
        os.environ.setdefault(var, value)
    if platform.machine() == "x86_64" and _has_avx2():
        for var, value in X86_V3_PINS.items():
            os.environ.setdefault(var, value)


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


class Progress:
    """A progress report for a long loop: ``progress(done, total, note)`` logs "what: done/total, elapsed"
    at most every ``every_s`` seconds, and always at the end."""

    def __init__(self, log: logging.Logger, what: str, every_s: float = 5.0):
        self.log, self.what, self.every_s = log, what, every_s
        self.t0 = self.last = time.perf_counter()

    def __call__(self, done: int, total: int, note: str = "") -> None:
        now = time.perf_counter()
        if done == total or now - self.last >= self.every_s:
            self.last = now
            self.log.info("%s: %d/%d, %.1f s elapsed%s", self.what, done, total, now - self.t0,
                          f"; {note}" if note else "")  # fmt: skip


def rng_for(seed: int, name: str):
    """A Generator for one named experiment: independent streams per name, reproducible per seed."""
    import zlib

    import numpy as np

    return np.random.default_rng([int(seed), zlib.crc32(name.encode())])


def sections(cfg: dict, *keys: str) -> dict:
    """The parts of a paper's config a rule reads, passed as the rule's params: a change elsewhere in the
    config does not rerun it, and a section its code reads but the rule did not declare is a KeyError."""
    return {k: cfg[k] for k in keys}

