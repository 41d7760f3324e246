"""Try a change without touching the committed results: a paper's seed row (every checked number and claim
of the paper, at its config seed) under config overrides, beside the default's, into results/try/<name>/.

    bash run.sh try p3_dc_motor '{plant: {resistance_ohm: 20}}'            (nested, as in the config)
    bash run.sh try p3 'plant.resistance_ohm: 20' r20            (dotted keys; a name for the folder)

Prints every check row and claim whose value differs from the default's, side by side with the published
value and each side's verdict, and writes the same to results/try/<name>/differences.md|csv beside the two
rows (row.json, default.json) and the overrides (overrides.yaml). The default row is computed once per
version of the paper's sweep inputs (cached in results/try/default/<paper>.json with their hash). Nothing
under results/<paper>/ is read or written. A bad override (YAML, an unknown key, a value the schema
refuses) stops with one message naming the paper and the position or the key.
"""

from __future__ import annotations

import argparse
import json
import math
import re
import sys
import time
from importlib import import_module
from pathlib import Path

import yaml

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from common.config import ConfigError, load_paper_config  # noqa: E402
from common.consistency import row_verdict  # noqa: E402
from common.overrides import mapping_overrides  # noqa: E402
from common.robustness import value_at  # noqa: E402
from common.seeds import JUDGED, judge_claim  # noqa: E402
from common.tables import write_table  # noqa: E402
from common.workflow import sections  # noqa: E402
from papers.robustness_registry import SWEPT, sweep_hash  # noqa: E402


class TryError(Exception):
    """A bad command line: printed as one line, exit status 2."""


def paper_name(short: str) -> str:
    """``p3`` or ``p3_dc_motor`` -> ``p3_dc_motor`` (a paper with a seed row)."""
    matches = [p for p in SWEPT if p == short or p.split("_")[0] == short]
    if len(matches) != 1:
        raise TryError(f"unknown paper {short!r}; allowed: {', '.join(SWEPT)} (or p1 .. p4)")
    return matches[0]


def unknown_keys(base: dict, overrides: dict, prefix: str = "") -> list[str]:
    """The dotted keys of ``overrides`` that the paper's config does not have."""
    missing = []
    for key, value in overrides.items():
        if key not in base:
            missing.append(prefix + key)
        elif isinstance(value, dict) and isinstance(base[key], dict):
            missing += unknown_keys(base[key], value, f"{prefix}{key}.")
    return missing


def seed_row(paper: str, cfg: dict) -> dict:
    spec = SWEPT[paper]
    return import_module(spec["module"]).seed_row(sections(cfg, *spec["sections"]), cfg["seed"])


def default_row(paper: str, cfg: dict, out: Path) -> dict:
    """The default's seed row, cached with the hash of the sweep's inputs it was computed from."""
    digest = sweep_hash(paper, cfg)
    if out.exists():
        cached = json.loads(out.read_text())
        if cached.get("inputs_hash") == digest:
            return cached["row"]
    print(f"{paper}: computing the default's seed row (once per version of the code and config) ...")
    row = seed_row(paper, cfg)
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(json.dumps({"inputs_hash": digest, "row": row}))
    return row


def _number(value) -> str:
    return "no value" if value is None or not math.isfinite(value) else f"{value:.4g}"


def differences(published: dict, default: dict, changed: dict) -> list[dict]:
    """Every check row and claim whose value (a claim: its margin or whether it holds) differs."""
    out = []
    for n in (n for n in published["numbers"] if n.get("role") == "check"):
        before, after = value_at(default, n["reproduced"]), value_at(changed, n["reproduced"])
        if before == after or (math.isnan(before) and math.isnan(after)):
            continue
        judged = [row_verdict(n, row) for row in (default, changed)]
        out.append({"kind": "check row", "id": n["id"], "published": n["value"],
                    "default": f"{_number(before)} ({judged[0]})",
                    "changed": f"{_number(after)} ({judged[1]})"})  # fmt: skip
    for c in published["claims"]:
        before, after = judge_claim(c, default), judge_claim(c, changed)
        if (before["holds"], before["margin"]) == (after["holds"], after["margin"]):
            continue

        def text(j):  # with its status where that, not the margin's sign, decides (unresolved, tie, lost)
            status = "" if j["status"] == JUDGED else f", {j['status']}"
            return f"{'holds' if j['holds'] else 'does not hold'} (margin {_number(j['margin'])}{status})"

        out.append({"kind": "claim", "id": c["id"], "published": "", "default": text(before),
                    "changed": text(after)})  # fmt: skip
    return out


def main(argv: list[str]) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("paper", help="p1_kmpc, p2_narx_fuzzy, p3_dc_motor, p4_bcm_hybrid (or p1 .. p4)")
    parser.add_argument("overrides", help="YAML: nested keys or dotted ones, e.g. 'plant.resistance_ohm: 20'")
    parser.add_argument("name", nargs="?", help="the folder under results/try/ (default: from the overrides)")
    args = parser.parse_args(argv)
    try:
        paper = paper_name(args.paper)
        overrides = mapping_overrides(paper, args.overrides)
        paper_dir = ROOT / "papers" / paper
        base = load_paper_config(paper_dir, None)
        missing = unknown_keys(base, overrides)
        if missing:
            raise TryError(f"{paper}: no such config key: {', '.join(missing)} "
                           f"(see papers/{paper}/config.yaml)")  # fmt: skip
        cfg = load_paper_config(paper_dir, overrides)
    except (TryError, ConfigError) as e:  # one line: a schema's list of violations joined
        print(f"error: {' '.join(str(e).split())}", file=sys.stderr)
        return 2
    name = args.name or re.sub(r"[^A-Za-z0-9_.=-]+", "_", f"{paper}_{args.overrides}").strip("_")[:80]
    out = ROOT / "results" / "try" / name
    out.mkdir(parents=True, exist_ok=True)
    (out / "overrides.yaml").write_text(yaml.safe_dump({paper: overrides}, sort_keys=False))
    published = yaml.safe_load((paper_dir / "published.yaml").read_text())
    default = default_row(paper, base, ROOT / "results" / "try" / "default" / f"{paper}.json")
    start = time.perf_counter()
    print(f"{paper}: the seed row under the overrides ...")
    changed = seed_row(paper, cfg)
    print(f"{paper}: done in {time.perf_counter() - start:.1f} s")
    (out / "row.json").write_text(json.dumps(changed))
    (out / "default.json").write_text(json.dumps(default))
    rows = differences(published, default, changed)
    if not rows:
        print(f"{paper}: no check row or claim differs from the default (results/try/{name}/)")
        return 0
    title = f"{paper} under {json.dumps(overrides)}: what differs from the default (config seed)"
    write_table(rows, out / "differences", title=title)
    print((out / "differences.md").read_text())
    print(f"{len(rows)} rows differ; written to results/try/{name}/differences.md|csv")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
