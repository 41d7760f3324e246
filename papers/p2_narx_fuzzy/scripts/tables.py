"""Rule p2_tables: the response of every closed loop (Figs. 13, 14) as numbers."""

from pathlib import Path

from common.simulate import Trajectory
from common.tables import write_table
from common.workflow import rule_logger
from papers.p2_narx_fuzzy.experiments import response_metrics
from papers.p2_narx_fuzzy.registry import RUNS, TABLES


def main(smk):
    log = rule_logger(smk)
    band = smk.params.cfg["control"]["settle_band_mm"]
    rows = []
    for path in smk.input.runs:
        plant, target, gains = RUNS[Path(path).stem]
        m = response_metrics(Trajectory.load(path), band)
        settled = bool(m["settling_iterations"] <= 200)
        rows.append({"row": f"{plant}_{target}_{gains}", "plant": plant, "target": target, "gains": gains,
                     **m, "settled_within_200": settled})  # fmt: skip
        log.info("%s", rows[-1])
    write_table(rows, Path(smk.output.table).with_suffix(""), title=TABLES["control_response"])


if "snakemake" in globals():
    main(snakemake)  # noqa: F821
