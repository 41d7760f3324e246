"""Rule pN_consistency_search (a paper whose consistency block declares a ``search:``): generations of points
perturbed from the nearest ones found so far, run through the paper's seed row in this one job, until one
meets every calibration row within the same-order band (``common.consistency_search``) ->
consistency_search.csv/.md: per generation its points, lost runs, least and median distance, band points
and the calibration row met least often; each band plant found. The Markdown table ends with the hash of
the sweep's inputs."""

import json
from importlib import import_module
from pathlib import Path

import yaml

from common import consistency
from common.consistency_search import search
from common.robustness import HASH_LINE
from common.tables import write_table
from common.workflow import rule_logger


def table_rows(result: dict) -> list[dict]:
    """The generations, then the band plants found (or a row saying none was)."""
    rows = [{"part": "generation", "item": g["generation"], "points": g["points"], "lost": g["lost"],
             "best_distance": g["best_distance"], "median_distance": g["median_distance"],
             "in_band": g["in_band"],
             "note": f"met least often: {g['fewest_met']} ({g['fewest_met_count']} of {g['points']})"}
            for g in result["generations"]]  # fmt: skip
    for i, plant in enumerate(result["found"]):
        overlay = ", ".join(f"{k} = {v:.4g}" if isinstance(v, float) else f"{k} = {v}"
                            for k, v in plant["changes"].items())  # fmt: skip
        rows.append({"part": "band plant", "item": i, "points": "", "lost": "",
                     "best_distance": plant["distance"], "median_distance": "", "in_band": "",
                     "note": f"generation {plant['generation']}, seed {plant['seed']}: "
                             f"{overlay}"})  # fmt: skip
    if not result["found"]:
        rows.append({"part": "result", "item": "no band plant", "points": sum(g["points"] for g in
                     result["generations"]), "lost": "", "best_distance": result["best_distance"],
                     "median_distance": "", "in_band": 0, "note": "no point of any generation meets every "
                     "calibration row within the same-order band"})  # fmt: skip
    return rows


def main(smk):
    log = rule_logger(smk)
    published = yaml.safe_load(Path(smk.input.published).read_text())
    spec = published["consistency"]
    calibration, _ = consistency.split_rows(published["numbers"], spec)
    first = [json.loads(Path(p).read_text()) for p in smk.input.samples]
    seed_row = import_module(smk.params.module).seed_row
    result = search(seed_row, smk.params.cfg, published["assumptions"], calibration, first, spec, log)
    stem = Path(smk.output.table).with_suffix("")
    write_table(table_rows(result), stem, title=smk.params.title)
    md = stem.with_suffix(".md")
    md.write_text(md.read_text() + "\n" + HASH_LINE.format(digest=smk.params.inputs_hash,
                                                          command=smk.params.refresh) + "\n")  # fmt: skip
    log.info("%d band plants found", len(result["found"]))


if "snakemake" in globals():
    main(snakemake)  # noqa: F821
