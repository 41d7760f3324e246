"""What became of a closed-loop run (docs/ARCHITECTURE.md, "Outcomes"): settled, not settled, completed,
diverged or failed, with its reason.

A seed row records the outcome of every closed-loop run it summarises, keyed like the claims' ``uses``
({table path: {row: outcome}}), so a claim that reads a run knows what became of it:

- *settled* / *not settled*: a run that holds a set point ran to its end inside its plant's physical
  bound, and its output entered and stayed in its band (or did not);
- *completed*: a tracking run (a path, a profile) ran to its end inside the bound (it has no settling);
- *diverged*: the plant's state left its physical ``Bound``, a state the real plant cannot reach (a model
  used as the plant running away, say): the run's numbers are kept out of every mean;
- *failed*: a solver or numerical error stopped the run (its message is the reason); no numbers.

How a diverged or failed run counts for a claim is the claim's (``published.yaml``, ``if_diverged``):
by default the claim fails on that seed.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from common.finite import RUN_ERRORS

SETTLED, NOT_SETTLED, COMPLETED = "settled", "not settled", "completed"
DIVERGED, FAILED = "diverged", "failed"
OUTCOMES = (SETTLED, NOT_SETTLED, COMPLETED, DIVERGED, FAILED)
#: outcomes whose run gives no numbers
NO_NUMBERS = (DIVERGED, FAILED)


@dataclass(frozen=True)
class Bound:
    """A plant's physical bound: ``quantity`` (its unit in brackets) can never exceed ``limit`` on the real
    plant, for ``reason``; a run whose quantity does is diverged."""

    quantity: str
    limit: float
    reason: str

    def exceeded_by(self, values) -> str:
        """'' if every value is finite and within the limit, else what was exceeded, where and by how much."""
        v = np.abs(np.asarray(values, float).reshape(-1))
        bad = np.flatnonzero(~(v <= self.limit))  # NaN counts as beyond
        if bad.size == 0:
            return ""
        worst = float(np.nanmax(v)) if np.isfinite(v).any() else math.nan
        return (f"{self.quantity} passed {self.limit:.4g} ({self.reason}) at sample {int(bad[0])} and "
                f"reached {worst:.4g}")  # fmt: skip


def outcome(kind: str, reason: str = "") -> dict:
    """An outcome record: its kind (one of ``OUTCOMES``) and its reason."""
    if kind not in OUTCOMES:
        raise ValueError(f"outcome must be one of {OUTCOMES}, got {kind!r}")
    return {"outcome": kind, "reason": reason}


def judge_run(values, bound: Bound, settled: bool | None) -> dict:
    """The outcome of a run that ran to its end: diverged where ``values`` (the bounded quantity, sample
    by sample) leave ``bound``; else settled / not settled (``settled``), or completed for a tracking run
    (``settled`` None)."""
    beyond = bound.exceeded_by(values)
    if beyond:
        return outcome(DIVERGED, beyond)
    if settled is None:
        return outcome(COMPLETED)
    return outcome(SETTLED) if settled else outcome(NOT_SETTLED, "outside its band at the last sample")


def guarded(run, *args, **kwargs) -> tuple[object, dict | None]:
    """``run(*args, **kwargs)`` and None, or None and a *failed* outcome with the error's message where a
    solver or numerical error (``common.finite.RUN_ERRORS``) stopped it. Any other exception propagates:
    a wrong config or a bug is not an outcome."""
    try:
        return run(*args, **kwargs), None
    except RUN_ERRORS as e:
        return None, outcome(FAILED, f"{type(e).__name__}: {e}")


def kept_out(metrics: dict, result: dict) -> dict:
    """A run's metrics as a seed row keeps them: NaN for every one where the run diverged or failed (its
    numbers enter no mean; the outcome says why)."""
    if result["outcome"] in NO_NUMBERS:
        return dict.fromkeys(metrics, math.nan)
    return metrics


_SEVERITY = {SETTLED: 0, COMPLETED: 0, NOT_SETTLED: 1, DIVERGED: 2, FAILED: 3}


def worst(results) -> dict:
    """The outcome of a number computed from several runs (a reduction between two update rates, say):
    the worst of theirs (failed, then diverged, then not settled), with its reason."""
    return max(results, key=lambda r: _SEVERITY[r["outcome"]])
