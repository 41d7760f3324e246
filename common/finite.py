"""Run-time guard against NaN and infinity: a closed loop, a fit or a training that produces a non-finite
state, command or weight stops there, naming the run, the step and the signal, instead of leaving NaN in a
table with no word of where it came from; and the errors that stop a run this way or by a failing solver
(``RUN_ERRORS``: what ``common.outcomes`` records as a failed run)."""

from __future__ import annotations

import numpy as np


class NonFiniteError(FloatingPointError):
    """A NaN or an infinity where a number is needed; the message names where, when and which signal."""


class SolverFailure(RuntimeError):
    """A numerical solver (an MPC's QP) returned no solution; the message names the solver and its status."""


#: the errors that stop a run as an outcome, not as a bug: a non-finite signal, a failing solver, a
#: singular matrix
RUN_ERRORS = (FloatingPointError, SolverFailure, np.linalg.LinAlgError)


def require_finite(values, signal: str, where: str) -> None:
    """Raise ``NonFiniteError`` if any entry of ``values`` is NaN or infinite, naming ``signal`` (what the
    values are, with the first bad entry's index and value) and ``where`` (the run or fit, and its step)."""
    a = np.asarray(values, dtype=float).reshape(-1)
    bad = np.flatnonzero(~np.isfinite(a))
    if bad.size:
        first = f"entry {bad[0]} = {a[bad[0]]}, {bad.size} of {a.size}"
        raise NonFiniteError(f"{where}: {signal} is not finite ({first})")
