"""How much each verdict depends on what the paper leaves unsaid (docs/ARCHITECTURE.md, "Robustness").

Every assumption of a paper's ``published.yaml`` is moved to the low and to the high end of its range, one
at a time, and the paper's seed row (the same function its seed sweep runs, ``pN_seed_row``) is computed
there at the config's seed: a *variant row*. Beside the seed sweep's rows this gives, for every check row
the seed row carries, the default value, the least and the greatest value over the variants (and which
variant gives it), and the seed median with its order-statistic interval (``common.seeds``); for every
claim whether it holds at the default, at how many seeds (k of n, with the exact interval and the seeds
where a run diverged or failed), its margin's median over the seeds with the verdict from its interval,
and which assumption, if any, flips it within its range. A claim is judged on every row as the seed sweep
judges it (``common.seeds.judge_claim``): a diverged run counts as its ``if_diverged`` says.
"""

from __future__ import annotations

import hashlib
import json
import math
import re
from pathlib import Path

from common.seeds import cell, hold_text, judge_claim, margin_cell, margin_text, median_interval, over_seeds

ENDS = ("low", "high")

#: how a committed robustness table names the hash of its inputs (its last line)
HASH_LINE = (
    "Inputs hash (code, published.yaml, locked libraries, config, seeds): `{digest}`; refresh: `{command}`"
)
_HASH_PATTERN = re.compile(r"Inputs hash \(.*\): `([0-9a-f]{64})`")


def variants(assumptions: list[dict]) -> dict[str, dict]:
    """``<id>_low`` and ``<id>_high`` of every assumption: the config key, the value it takes there, and the
    same as the overlay a variant row applies (``changes``, as a reading carries it)."""
    return {f"{a['id']}_{end}": {"assumption": a["id"], "key": a["key"], "value": a["range"][i],
                                 "changes": {a["key"]: a["range"][i]}}
            for a in assumptions for i, end in enumerate(ENDS)}  # fmt: skip


def value_at(row: dict, where: dict) -> float:
    """A check row's value in a seed or variant row's ``tables``, NaN where the row does not carry it."""
    try:
        return float(row["tables"][where["table"]][str(where["row"])][where["column"]])
    except KeyError:
        return math.nan


def number_rows(
    numbers: list[dict], default: dict, variant_rows: dict[str, dict], seed_rows: list[dict]
) -> list[dict]:
    """Per check row the seed rows carry: published, default, min and max over the variants with the
    variant that gives each, and the median over the seeds of its finite values with the order-statistic
    interval (a seed without a value, a diverged run's, is counted, not averaged)."""
    out = []
    for n in numbers:
        if n.get("role") != "check" or math.isnan(value_at(default, n["reproduced"])):
            continue
        by_variant = {name: value_at(row, n["reproduced"]) for name, row in variant_rows.items()}
        finite = {k: v for k, v in by_variant.items() if math.isfinite(v)}
        low = min(finite, key=finite.get) if finite else ""
        high = max(finite, key=finite.get) if finite else ""
        at_seeds = [value_at(r, n["reproduced"]) for r in seed_rows]
        finite_seeds = [v for v in at_seeds if math.isfinite(v)]
        median, lo, hi, _ = median_interval(finite_seeds) if finite_seeds else (math.nan,) * 4
        none = "no 95 % interval at these seeds"
        at_default = value_at(default, n["reproduced"])
        out.append({"row": n["id"], "published": float(n["value"]), "default": cell(at_default),
                    "variant_min": cell(finite.get(low, math.nan)), "min_at": low or "none finite",
                    "variant_max": cell(finite.get(high, math.nan)), "max_at": high or "none finite",
                    "seed_median": cell(median), "seed_median_ci_low": cell(lo, none),
                    "seed_median_ci_high": cell(hi, none),
                    "seeds_with_value": f"{len(finite_seeds)} of {len(at_seeds)}"})  # fmt: skip
    return out


def claim_rows(
    claims: list[dict], default: dict, variant_rows: dict[str, dict], seed_rows: list[dict]
) -> list[dict]:
    """Per claim: holds at the default and its margin there, k of n seeds with the exact interval and
    the seeds without numbers, the margin's median over the seeds with its interval and verdict
    (``common.seeds.over_seeds``), the variants that flip it, and the verdict holds robustly / fragile
    (flipped by ...) / fails robustly."""
    out = []
    for c in claims:
        judged = judge_claim(c, default)
        at_default = judged["holds"]
        flipped = sorted(
            name for name, row in variant_rows.items() if judge_claim(c, row)["holds"] != at_default
        )
        s = over_seeds(c, seed_rows)
        if flipped:
            verdict = "fragile (flipped by " + ", ".join(flipped) + ")"
        elif at_default and s["held"] == s["seeds"]:
            verdict = "holds robustly"
        elif not at_default and s["held"] == 0:
            verdict = "fails robustly"
        else:
            verdict = f"fragile (holds at {s['held']} of {s['seeds']} seeds)"
        out.append({"row": c["id"], "holds_at_default": at_default, "margin_at_default": margin_cell(judged),
                    "held_at_seeds": hold_text(s), "seed_margin": margin_text(s), "over_seeds": s["verdict"],
                    "flipped_by": ", ".join(flipped), "robustness": verdict})  # fmt: skip
    return out


def tornado_effects(number: dict, assumptions: list[dict], variant_rows: dict[str, dict], default: float):
    """For one check row: per assumption, its low and high ends' values minus the default."""

    def end(a, which):
        return value_at(variant_rows[f"{a['id']}_{which}"], number["reproduced"]) - default

    return [(a["id"], end(a, "low"), end(a, "high")) for a in assumptions]


def inputs_hash(files: list[str], settings: dict) -> str:
    """SHA-256 over each file's path and bytes (sorted by path) and the canonical JSON of ``settings``."""
    h = hashlib.sha256()
    for f in sorted(set(files)):
        h.update(f.encode() + b"\0" + Path(f).read_bytes() + b"\0")
    h.update(json.dumps(settings, sort_keys=True, default=str).encode())
    return h.hexdigest()


def committed_hash(markdown: str) -> str | None:
    """The inputs hash a robustness table's Markdown carries (``HASH_LINE``), or None."""
    found = _HASH_PATTERN.search(markdown)
    return found.group(1) if found else None
