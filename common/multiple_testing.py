"""Claims tested together (docs/ARCHITECTURE.md, "Statistics over seeds"): each claim's exact sign test on
its per-seed margins, and Holm's step-down adjustment of those p-values over every claim of a study, so that
the chance of calling any true null a hold or a failure stays at the level however many claims are tested.

A claim's margin at a seed is positive exactly where it holds there (``common.seeds.judge_claim``); a seed
where a run it reads failed or gave no value has margin minus infinity and counts as a negative sign. The
sign test drops the margins that are exactly zero (identical runs: no sign), as the textbook test does.
"""

from __future__ import annotations

import math

#: the family-wise level of Holm's adjustment
LEVEL = 0.05


def sign_test_p(margins) -> float:
    """The two-sided exact sign test of "the margin's median is zero" on per-seed ``margins`` (infinities
    count by their sign, zeros are dropped): 2 P(B <= min(n+, n-)) for B ~ Binomial(n+ + n-, 1/2), at most
    1; 1 where no margin has a sign (scipy's ``binomtest(n+, n+ + n-).pvalue``)."""
    values = [float(m) for m in margins]
    if any(math.isnan(m) for m in values):
        raise ValueError("sign_test_p: a NaN margin has no sign; count the seed as failed (minus infinity)")
    positive, negative = sum(m > 0 for m in values), sum(m < 0 for m in values)
    if positive + negative == 0:
        return 1.0
    from scipy.stats import binomtest

    return float(binomtest(positive, positive + negative, 0.5).pvalue)


def holm(pvalues: dict[str, float]) -> dict[str, float]:
    """Holm's (1979) step-down adjusted p-values: sorted ascending, the i-th of m (from 1) becomes
    max over j <= i of min(1, (m - j + 1) p_(j)); a claim is rejected at family-wise level alpha exactly
    where its adjusted p-value is at most alpha."""
    order = sorted(pvalues, key=lambda k: (pvalues[k], k))
    m, running, adjusted = len(order), 0.0, {}
    for i, key in enumerate(order):
        running = max(running, min(1.0, (m - i) * pvalues[key]))
        adjusted[key] = running
    return {key: adjusted[key] for key in pvalues}


def holm_verdict(adjusted_p: float, median_margin: float, claims: int, level: float = LEVEL) -> str:
    """A claim's verdict after Holm's adjustment over ``claims`` claims: holds (adjusted p at most
    ``level``, median margin above zero), fails (the same, below zero), or not resolved."""
    if adjusted_p <= level and median_margin > 0:
        return "holds"
    if adjusted_p <= level and median_margin < 0:
        return "fails"
    return f"not resolved after Holm over {claims} claims"
