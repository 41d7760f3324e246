"""Rule p1_tables: Table II, the Fig. 6, 8, 9 and 11 numbers, the selective scheme's summary and the
inverse maps' (``papers/p1_kmpc/result_tables.py`` computes each; this script loads and writes)."""

from pathlib import Path

import numpy as np

from common.simulate import Trajectory
from common.tables import write_table
from common.workflow import rule_logger
from papers.p1_kmpc import result_tables
from papers.p1_kmpc.registry import TABLES, tables_of


def main(smk):
    log = rule_logger(smk)
    runs = {Path(p).stem: Trajectory.load(p) for p in smk.input.runs}
    analysis = dict(np.load(smk.input.analysis))
    out = {Path(p).stem: Path(p).with_suffix("") for p in smk.output if p.endswith(".csv")}
    names = tables_of("tables")
    for name in names:
        rows = getattr(result_tables, name)(smk.params.cfg, runs, analysis)
        write_table(rows, out[name], title=TABLES[name].title)
    log.info("wrote %d tables", len(names))


if "snakemake" in globals():
    main(snakemake)  # noqa: F821
