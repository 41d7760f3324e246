"""How much each verdict depends on what the paper leaves unsaid (docs/ARCHITECTURE.md, "Robustness").

Every assumption of a paper's ``published.yaml`` is moved to the low and to the high end of its range, one
at a time, and the paper's seed row (the same function its seed sweep runs, ``pN_seed_row``) is computed
there at the config's seed: a *variant row*. Beside the seed sweep's rows this gives, for every check row
the seed row carries, the default value, the least and the greatest value over the variants (and which
variant gives it), and the seed mean with its 95 % interval; for every claim whether it holds at the
default, at what fraction of seeds, and which assumption, if any, flips it within its range.
"""

from __future__ import annotations

import copy
import hashlib
import json
import math
import re
from pathlib import Path

from common.seeds import claim_holds, claim_margin, margin_verdict, mean_interval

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


def with_value(cfg: dict, key: str, value) -> dict:
    """A deep copy of ``cfg`` with the dotted ``key`` set to ``value`` (it must exist already)."""
    out = copy.deepcopy(cfg)
    *parents, leaf = key.split(".")
    parent = out
    for part in parents:
        parent = parent[part]
    if leaf not in parent:
        raise KeyError(f"config key {key!r} is not in the rule's config sections")
    parent[leaf] = value
    return out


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
    variant that gives each, and the seed mean with its two-sided 95 % t interval."""
    out = []
    for n in numbers:
        if n.get("role") != "check" or math.isnan(value_at(default, n["reproduced"])):
            continue
        by_variant = {name: value_at(row, n["reproduced"]) for name, row in variant_rows.items()}
        finite = {k: v for k, v in by_variant.items() if math.isfinite(v)}
        low = min(finite, key=finite.get) if finite else ""
        high = max(finite, key=finite.get) if finite else ""
        mean, lo, hi = mean_interval([value_at(r, n["reproduced"]) for r in seed_rows])
        at_default = value_at(default, n["reproduced"])
        out.append({"row": n["id"], "published": float(n["value"]), "default": at_default,
                    "variant_min": finite.get(low, math.nan), "min_at": low,
                    "variant_max": finite.get(high, math.nan), "max_at": high,
                    "seed_mean": mean, "seed_ci95_low": lo, "seed_ci95_high": hi})  # fmt: skip
    return out


def claim_rows(
    claims: list[dict], default: dict, variant_rows: dict[str, dict], seed_rows: list[dict]
) -> list[dict]:
    """Per claim: holds at the default and its margin there, the fraction of seeds, the margin's mean and
    95 % interval over the seeds with its verdict (``common.seeds.margin_verdict``), the variants that
    flip it, and the verdict holds robustly / fragile (flipped by ...) / fails robustly."""
    out = []
    for c in claims:
        at_default = claim_holds(c, default["tables"])
        flipped = sorted(
            name for name, row in variant_rows.items() if claim_holds(c, row["tables"]) != at_default
        )
        fraction = sum(claim_holds(c, r["tables"]) for r in seed_rows) / len(seed_rows)
        over_seeds = margin_verdict([claim_margin(c, r["tables"]) for r in seed_rows])
        if flipped:
            verdict = "fragile (flipped by " + ", ".join(flipped) + ")"
        elif at_default and fraction == 1.0:
            verdict = "holds robustly"
        elif not at_default and fraction == 0.0:
            verdict = "fails robustly"
        else:
            verdict = f"fragile (holds at {fraction:.0%} of seeds)"
        out.append({"row": c["id"], "holds_at_default": at_default,
                    "margin_at_default": claim_margin(c, default["tables"]), "seed_fraction": fraction,
                    "seed_margin_mean": over_seeds["mean"], "seed_margin_ci95_low": over_seeds["ci95_low"],
                    "seed_margin_ci95_high": over_seeds["ci95_high"], "over_seeds": over_seeds["verdict"],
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
