"""Published vs reproduced, row by row, with one verdict rule for all papers (docs/ARCHITECTURE.md,
"Published numbers").

Each ``check`` row of ``published.yaml`` names where its reproduced value is read from:

    reproduced: {table: tables/table2_closed_loop.csv, row: Koopman_1, column: rise_time_s}

(the file is relative to the paper's results folder, ``row`` matches the table's first column). The
value is never typed in. Verdict: relative deviation |ours - paper| / |paper| <= 25 %: reproduced; else
ours / paper between 1/2 and 2 (so the same sign): same order, a band as wide below as above; otherwise
deviates. A row that states a ``scale`` (a signed mean near zero, a published zero) is judged by
|ours - paper| / scale: <= 25 % reproduced, <= 100 % same order, as a ratio to a number near zero says
nothing.
A ``measured`` row is a machine-dependent number (a training time): it is listed with where our
measurement is (``measured_in``), and not judged, so that two runs give the same comparison.
"""

from __future__ import annotations

import ast
import math
import operator
from pathlib import Path

import numpy as np
import yaml

from common.tables import number, read_table, write_table

REPRODUCED, SAME_ORDER, DEVIATES = "reproduced", "same order", "deviates"
ROLES = ("check", "calibration", "setting", "measured")


#: the factor-of-two band of "same order": ours / paper within [1 / SAME_ORDER_FACTOR, SAME_ORDER_FACTOR]
SAME_ORDER_FACTOR = 2.0


def verdict(published: float, reproduced: float, scale: float | None = None) -> tuple[float, str]:
    """(relative deviation, verdict): reproduced within 25 %; same order where ours / paper lies within a
    factor of two (or, for a row with a ``scale``, where the deviation is at most one scale); otherwise
    deviates. No reproduced value (None, NaN, infinite) deviates, its deviation NaN."""
    if reproduced is None or not math.isfinite(reproduced):
        return math.nan, DEVIATES
    denom = abs(scale) if scale else abs(published)
    if denom == 0:
        raise ValueError("published value 0 needs a 'scale' to be judged")
    dev = abs(reproduced - published) / denom
    if dev <= 0.25:
        return dev, REPRODUCED
    if scale:
        return dev, SAME_ORDER if dev <= 1.0 else DEVIATES
    ratio = reproduced / published
    return dev, SAME_ORDER if 1.0 / SAME_ORDER_FACTOR <= ratio <= SAME_ORDER_FACTOR else DEVIATES


def load_published(path: str | Path) -> dict:
    data = yaml.safe_load(Path(path).read_text())
    ids = set()
    for row in data["numbers"]:
        for key in ("id", "what", "source", "value", "role"):
            if key not in row:
                raise ValueError(f"{path}: row {row.get('id', row)} lacks '{key}'")
        if row["role"] not in ROLES:
            raise ValueError(f"{path}: row {row['id']} has role {row['role']!r}; allowed: {ROLES}")
        if row["role"] == "check" and "reproduced" not in row:
            raise ValueError(f"{path}: check row {row['id']} lacks 'reproduced' (where to read our value)")
        if row["id"] in ids:
            raise ValueError(f"{path}: duplicate id {row['id']}")
        ids.add(row["id"])
    for c in data.get("claims", []):
        missing = [k for k in ("id", "text", "uses", "holds_if", "margin") if k not in c]
        if missing:
            raise ValueError(f"{path}: claim {c.get('id', c)} lacks {missing}")
        check_if_diverged(path, c)
        check_resolution(path, c)
    for a in data.get("assumptions", []):
        check_assumption(path, a)
    for r in data.get("readings", []):
        check_reading(path, r)
    duplicated = {r["id"] for r in data.get("readings", [])} & {a["id"] for a in data.get("assumptions", [])}
    if duplicated:
        raise ValueError(f"{path}: ids {sorted(duplicated)} name both a reading and an assumption")
    return data


def check_if_diverged(path, claim: dict) -> None:
    """A claim's ``if_diverged`` (optional: without it a diverged run fails the claim on that seed) says
    how a run that left its plant's physical bound counts (``counts``: holds or fails) and rests on the
    paper's words (``quote``) with the reason (``why``)."""
    spec = claim.get("if_diverged")
    if spec is None:
        return
    missing = [k for k in ("counts", "quote", "why") if k not in spec]
    if missing or spec["counts"] not in ("holds", "fails"):
        raise ValueError(f"{path}: claim {claim['id']}: if_diverged needs counts (holds or fails), quote and "
                         f"why; got {spec}")  # fmt: skip


def check_resolution(path, claim: dict) -> None:
    """A claim's ``resolution`` (optional) is the smallest margin the measurement resolves, in the margin's
    units: a number or an expression over the claim's ``uses`` (``value``), with the reason (``why``); its
    ``tie_if`` (optional) an expression over the same names that is true where the runs compared are
    identical."""
    spec = claim.get("resolution")
    if spec is not None and (not isinstance(spec, dict) or {"value", "why"} - set(spec)):
        raise ValueError(f"{path}: claim {claim['id']}: resolution needs value (a number or an expression "
                         f"over its uses) and why; got {spec}")  # fmt: skip
    if "tie_if" in claim and not isinstance(claim["tie_if"], str):
        raise ValueError(f"{path}: claim {claim['id']}: tie_if must be an expression over its uses")


#: a claim's status at one set of values beside judged: inside its resolution, or identical runs
UNRESOLVED, TIE = "unresolved", "tie"


def resolution_status(claim: dict, names: dict[str, float], margin: float) -> tuple[str | None, str]:
    """Whether a claim's judged margin says nothing: ``TIE`` where its ``tie_if`` holds (the runs it
    compares are identical), ``UNRESOLVED`` where |margin| lies below its ``resolution`` (what the sensor
    resolves, ``check_resolution``); (None, '') otherwise. With the reason."""
    if "tie_if" in claim and evaluate(claim["tie_if"], names):
        return TIE, f"identical runs ({claim['tie_if']})"
    spec = claim.get("resolution")
    if spec is None:
        return None, ""
    value = spec["value"]
    resolution = float(value) if isinstance(value, int | float) else float(evaluate(value, names))
    if abs(margin) < resolution:
        return UNRESOLVED, f"|margin| {abs(margin):.3g} below the resolution {resolution:.3g}"
    return None, ""


ASSUMPTION_KEYS = ("id", "key", "value", "range", "low_reason", "high_reason")


def check_assumption(path, a: dict) -> None:
    """An assumption names the config key it sets, its value, a range (low, high) holding the value, and
    the reasoning for both ends (docs/ARCHITECTURE.md, "Assumptions"). A vector value (p4's play weights)
    has vector ends, held element by element."""
    missing = [k for k in ASSUMPTION_KEYS if k not in a]
    if missing:
        raise ValueError(f"{path}: assumption {a.get('id', a)} lacks {missing}")
    rng = a["range"]
    value = np.atleast_1d(np.asarray(a["value"], float))
    if not (
        isinstance(rng, list)
        and len(rng) == 2
        and all(np.shape(np.atleast_1d(end)) == value.shape for end in rng)
        and np.all(np.asarray(rng[0], float) <= value)
        and np.all(value <= np.asarray(rng[1], float))
    ):
        raise ValueError(f"{path}: assumption {a['id']}: range {rng} must be [low, high] around {a['value']}")


READING_KEYS = ("id", "changes", "quote", "section", "why")
DEFAULT_READING = "default"


def check_reading(path, r: dict) -> None:
    """A reading (docs/ARCHITECTURE.md, "Readings") names its id, the dotted config keys it changes (a
    non-empty mapping), the paper's words it rests on (quote and section) and why it is or is not the
    default."""
    missing = [k for k in READING_KEYS if k not in r]
    if missing:
        raise ValueError(f"{path}: reading {r.get('id', r)} lacks {missing}")
    if not isinstance(r["changes"], dict) or not r["changes"]:
        raise ValueError(f"{path}: reading {r['id']}: 'changes' must map dotted config keys to values")
    if r["id"] == DEFAULT_READING:
        raise ValueError(
            f"{path}: '{DEFAULT_READING}' names the config as it is; give the reading another id"
        )
    if not isinstance(r.get("over_seeds", False), bool):
        raise ValueError(f"{path}: reading {r['id']}: over_seeds must be true or false")


def config_value(cfg: dict, key: str):
    """The value at a dotted config key (``plant.count_window_samples``)."""
    node = cfg
    for part in key.split("."):
        node = node[part]
    return node


def read_reproduced(results_dir: Path, where: dict) -> float:
    """The value at (row, column) of a result table; the row is matched on the table's first column."""
    rows = read_table(results_dir / where["table"])
    key = next(iter(rows[0]))
    for r in rows:
        if r[key] == str(where["row"]):
            return number(r[where["column"]])
    raise KeyError(f"{where['table']}: no row {where['row']!r} in column {key!r}")


_OPS = {
    ast.Lt: operator.lt,
    ast.LtE: operator.le,
    ast.Gt: operator.gt,
    ast.GtE: operator.ge,
    ast.Eq: operator.eq,
    ast.Add: operator.add,
    ast.Sub: operator.sub,
    ast.Mult: operator.mul,
    ast.Div: operator.truediv,
    ast.USub: operator.neg,
}


def _propagating(pick):
    """min or max that returns NaN when any argument is NaN (the built-ins keep or drop a NaN by its
    position), so a claim or margin over a run that produced no number is NaN, not a neighbour's value."""

    def f(*args):
        return math.nan if any(math.isnan(a) for a in args) else pick(args)

    return f


_FUNCS = {"abs": abs, "min": _propagating(min), "max": _propagating(max)}


def evaluate(expression: str, names: dict[str, float]):
    """Evaluate a claim's ``holds_if``: comparisons, and/or/not, + - * /, abs/min/max, names, numbers."""

    def ev(node):
        match node:
            case ast.Expression(body=b):
                return ev(b)
            case ast.Constant(value=v) if isinstance(v, int | float):
                return v
            case ast.Name(id=n):
                if n not in names:
                    raise KeyError(f"claim uses unknown name {n!r}; known: {sorted(names)}")
                return names[n]
            case ast.BoolOp(op=ast.And(), values=vs):
                return all(ev(v) for v in vs)
            case ast.BoolOp(op=ast.Or(), values=vs):
                return any(ev(v) for v in vs)
            case ast.UnaryOp(op=ast.Not(), operand=o):
                return not ev(o)
            case ast.UnaryOp(op=op, operand=o) if type(op) in _OPS:
                return _OPS[type(op)](ev(o))
            case ast.BinOp(left=a, op=op, right=b) if type(op) in _OPS:
                return _OPS[type(op)](ev(a), ev(b))
            case ast.Compare(left=a, ops=ops, comparators=cs):
                left = ev(a)
                for op, c in zip(ops, cs, strict=True):
                    if type(op) not in _OPS:
                        name = type(op).__name__
                        raise ValueError(f"unsupported comparison {name} in claim; use < <= > >= ==")
                    right = ev(c)
                    if not _OPS[type(op)](left, right):
                        return False
                    left = right
                return True
            case ast.Call(func=ast.Name(id=f), args=args) if f in _FUNCS:
                return _FUNCS[f](*(ev(a) for a in args))
        raise ValueError(f"unsupported syntax in claim: {ast.dump(node)}")

    return ev(ast.parse(expression, mode="eval"))


def compare(published_path: str | Path, results_dir: str | Path) -> tuple[list[dict], list[dict]]:
    """Comparison rows (every number) and claim rows (every claim) for one paper."""
    results_dir = Path(results_dir)
    data = load_published(published_path)
    rows = []
    for p in data["numbers"]:
        ours, dev, v = "", "", ""
        if p["role"] == "check":
            ours = read_reproduced(results_dir, p["reproduced"])
            dev, v = verdict(float(p["value"]), ours, p.get("scale"))
        elif p["role"] == "calibration":
            v = "calibration (not counted)"
        elif p["role"] == "measured":
            v = "machine-dependent (see " + p.get("measured_in", "the benchmarks") + ")"
        else:
            v = "setting (used as given)"
        rows.append(
            {
                "id": p["id"],
                "what": p["what"],
                "source": p["source"],
                "unit": p.get("unit", ""),
                "published": float(p["value"]),
                "reproduced": ours,
                "deviation": dev,
                "verdict": v,
                "note": p.get("note", ""),
            }
        )
    claims = []
    for c in data.get("claims", []):
        names = {k: read_reproduced(results_dir, w) for k, w in c["uses"].items()}
        holds = bool(evaluate(c["holds_if"], names))
        status, why = resolution_status(c, names, float(evaluate(c["margin"], names)))
        if status == UNRESOLVED:
            holds = False
        claims.append({"id": c["id"], "text": c["text"], "holds_if": c["holds_if"], "holds": holds,
                       "resolved": status or "resolved", "why_unresolved": why})  # fmt: skip
    return rows, claims


def write_comparison(published_path, results_dir, out_stem) -> None:
    """Write comparison.csv/.md (numbers) and claims.csv/.md beside it."""
    rows, claims = compare(published_path, results_dir)
    write_table(rows, out_stem, title="Published vs reproduced")
    if claims:
        write_table(claims, Path(out_stem).with_name("claims"), title="Claims")


def summary(rows: list[dict]) -> dict[str, int]:
    counts = {REPRODUCED: 0, SAME_ORDER: 0, DEVIATES: 0}
    for r in rows:
        if r["verdict"] in counts:
            counts[r["verdict"]] += 1
    return counts
