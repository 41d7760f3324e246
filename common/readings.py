"""Readings: what a paper's text leaves open, declared and run (docs/ARCHITECTURE.md, "Readings").

A paper's ``published.yaml`` lists, beside its ``assumptions:``, its ``readings:``: each an alternative
way to read a step the text states ambiguously or not at all, given as the dotted config keys it changes
from the default (the config as it is), the paper's words it rests on, and why it is or is not the
default. Each reading runs through the paper's own seed row at the config's seed (rule
``pN_reading_row``, the same script as the robustness variants), so every check row and every claim is
computed under every reading; the *readings matrix* sets them side by side. A reading marked
``over_seeds: true`` (one a README cites as the cause of a claim) also runs at every seed of the sweep
(rule ``pN_reading_seed_row``): ``over_seeds_rows`` sets each claim's k of n under it beside the default's.

A README that gives a cause for a deviating row or a failed claim cites the reading or assumption variant
that changes that cause alone, as ``reading `<id>` `` or ``variant `<assumption>_<low|high>` ``;
``cited_ids`` finds them for the test that checks each exists.
"""

from __future__ import annotations

import math
import re

from common.compare import DEFAULT_READING, TIE, UNRESOLVED, verdict
from common.robustness import value_at
from common.seeds import cell, hold_text, judge_claim, margin_cell, margin_text, over_seeds

_CITED = re.compile(r"\b(reading|variant)s? `([A-Za-z0-9_.]+)`")


def reading_variants(readings: list[dict]) -> dict[str, dict]:
    """Each reading's id -> the overlay its row applies (``changes``), as a robustness variant carries it."""
    return {r["id"]: {"reading": r["id"], "changes": dict(r["changes"])} for r in readings}


def _cell(value: float, judged: str) -> str:
    shown = cell(value)
    return f"{shown:.4g} ({judged})" if isinstance(shown, float) else f"{shown} ({judged})"


def claim_word(judged: dict) -> str:
    """A claim's verdict at one row: 'holds', 'fails', 'unresolved' (its margin inside the claim's
    resolution) or 'holds, identical runs' / 'fails, identical runs' (``common.seeds.judge_claim``)."""
    if judged["status"] == UNRESOLVED:
        return "unresolved"
    word = "holds" if judged["holds"] else "fails"
    return f"{word}, identical runs" if judged["status"] == TIE else word


def _claim_cell(judged: dict) -> str:
    """'holds (+0.012)', or 'fails (diverged run)': a claim's verdict and margin under one reading."""
    margin = margin_cell(judged)
    shown = f"{margin:+.3g}" if isinstance(margin, float) else margin
    return f"{claim_word(judged)} ({shown})"


def matrix(published: dict, default: dict, reading_rows: dict[str, dict], variant_rows: dict[str, dict]):
    """The readings matrix: one row per claim (holds / fails, with its margin) and per check row the seed
    row carries (value and verdict), one column per reading with the default first; per check row
    whether any reading or assumption variant changes its verdict (``discriminates``); and two count rows,
    the reproduced check rows and the holding claims under each reading."""
    columns = {DEFAULT_READING: default, **reading_rows}
    rows, reproduced, holding = [], dict.fromkeys(columns, 0), dict.fromkeys(columns, 0)
    for c in published["claims"]:
        cells = {}
        for name, row in columns.items():
            judged = judge_claim(c, row)
            holding[name] += judged["holds"]
            cells[name] = _claim_cell(judged)
        verdicts = {judge_claim(c, r)["holds"] for r in (*columns.values(), *variant_rows.values())}
        rows.append({"row": f"claim {c['id']}", "published": "", **cells,
                     "discriminates": "yes" if len(verdicts) > 1 else "no"})  # fmt: skip
    for n in published["numbers"]:
        if n["role"] != "check" or math.isnan(value_at(default, n["reproduced"])):  # NaN: not carried
            continue
        judged = {}
        for name, row in {**columns, **variant_rows}.items():
            value = value_at(row, n["reproduced"])
            judged[name] = (value, verdict(float(n["value"]), value, n.get("scale"))[1])
        for name in columns:
            reproduced[name] += judged[name][1] == "reproduced"
        cells = {name: _cell(*judged[name]) for name in columns}
        discriminates = len({v for _, v in judged.values()}) > 1
        rows.append({"row": n["id"], "published": f"{float(n['value']):.4g}", **cells,
                     "discriminates": "yes" if discriminates else "no"})  # fmt: skip
    checks = len(rows) - len(published["claims"])
    rows.append({"row": "check rows reproduced", "published": str(checks),
                 **{k: str(v) for k, v in reproduced.items()}, "discriminates": ""})  # fmt: skip
    rows.append({"row": "claims holding", "published": str(len(published["claims"])),
                 **{k: str(v) for k, v in holding.items()}, "discriminates": ""})  # fmt: skip
    return rows


def seed_readings(readings: list[dict]) -> list[str]:
    """The ids of the readings that run at every seed of the sweep (``over_seeds: true``)."""
    return [r["id"] for r in readings if r.get("over_seeds", False)]


def over_seeds_rows(published: dict, default_rows: list[dict], reading_rows: dict[str, list[dict]]):
    """Each claim under each reading run over the seeds, beside the default: k of n with its exact
    interval and the seeds without a verdict (``common.seeds.hold_text``), the margin's median with its
    interval and the verdict from it, and by how many seeds the hold count moves (the same seeds, the
    same plant draws: only the reading differs)."""
    rows = []
    for reading, at_seeds in reading_rows.items():
        if sorted(r["seed"] for r in at_seeds) != sorted(r["seed"] for r in default_rows):
            raise ValueError(f"reading {reading}: its seeds differ from the default sweep's")
        for c in published["claims"]:
            base, moved = over_seeds(c, default_rows), over_seeds(c, at_seeds)
            rows.append({"row": f"{reading}: {c['id']}", "reading": reading, "claim": c["id"],
                         "default_held": base["held"], "reading_held": moved["held"], "seeds": moved["seeds"],
                         "held_change": moved["held"] - base["held"], "default": hold_text(base),
                         "under_reading": hold_text(moved), "default_margin": margin_text(base),
                         "reading_margin": margin_text(moved),
                         "reading_verdict": moved["verdict"]})  # fmt: skip
    return rows


def cited_ids(text: str) -> list[tuple[str, str]]:
    """Every ``reading `<id>` `` and ``variant `<id>` `` a README cites: (kind, id) pairs in order."""
    return [(kind, ident) for kind, ident in _CITED.findall(text)]


def sweep_cells(published: dict, named_rows: dict[str, dict]) -> list[dict]:
    """The long table of a sweep: one line per (sweep row, result table, table row, column) for every
    number a seed row carries, and per claim its verdict and margin, for every named row (``seed_<n>``,
    each assumption variant, each reading), so that any number a README quotes from a variant or a reading
    can be read without a rerun. The run's outcome (``common.outcomes``) stands beside a number of a run
    that gave none. The seed row's own columns (those of ``seed_sweep``: a chosen ridge, a first-input
    run's error) are lines of the table ``seed_row``."""
    out = []
    for name, row in named_rows.items():
        for column, value in row.items():
            if column == "seed" or isinstance(value, bool) or not isinstance(value, int | float):
                continue
            out.append({"sweep_row": name, "table": "seed_row", "row": "", "column": column,
                        "value": cell(float(value)), "outcome": ""})  # fmt: skip
        for table, rows in row["tables"].items():
            outcomes = row.get("outcomes", {}).get(table, {})
            for key, columns in rows.items():
                ran = outcomes.get(str(key), {}).get("outcome", "")
                for column, value in columns.items():
                    if isinstance(value, bool) or not isinstance(value, int | float):
                        continue
                    out.append({"sweep_row": name, "table": table, "row": str(key), "column": column,
                                "value": cell(float(value)), "outcome": ran})  # fmt: skip
        for c in published["claims"]:
            judged = judge_claim(c, row)
            out.append({"sweep_row": name, "table": "claims", "row": c["id"], "column": "margin",
                        "value": margin_cell(judged), "outcome": claim_word(judged)})  # fmt: skip
    return out
