"""Rules p4_mlp_budget_training (one network's Table 1 MLP at its chosen size with the longer epoch
budget, the ``network`` wildcard) and p4_ablation_mlp_budget (the table beside Table 1's own trainings;
``papers.p4_bcm_hybrid.ablations.mlp_budget``). One job per network: the three trainings run side by side,
and none waits for the path runs the other ablations read."""

import json
from pathlib import Path

import numpy as np

from common.tables import number, read_table, write_table
from common.workflow import rule_logger, stage
from papers.p4_bcm_hybrid import ablations
from papers.p4_bcm_hybrid.registry import NETWORKS, TABLES


def chosen_sizes(table1_csv: str) -> list[dict]:
    """Table 1's summary rows, numbers as numbers."""
    return [{k: number(v) if k not in ("row", "network", "algorithm") else v for k, v in r.items()}
            for r in read_table(table1_csv)]  # fmt: skip


def train(smk, log) -> None:
    name = smk.wildcards.network
    size = next(int(r["hidden"]) for r in chosen_sizes(smk.input.table1)
                if r["network"] == name and r["algorithm"] == "MLP")  # fmt: skip
    with stage(log, f"{name}'s MLP, {size} hidden, {smk.params.cfg['networks']['mlp_budget_epochs']} epochs"):
        row = ablations.mlp_budget_training(smk.params.cfg, dict(np.load(smk.input.factorial)), name, size)
    log.info("%s", row)
    Path(smk.output.row).write_text(json.dumps(row, indent=1))


def table(smk, log) -> None:
    def per_network(files):
        return {n: json.loads(Path(f).read_text()) for n, f in zip(NETWORKS, files, strict=True)}

    trainings, longer = per_network(smk.input.trainings), per_network(smk.input.longer)
    rows = ablations.mlp_budget(smk.params.cfg, chosen_sizes(smk.input.table1), trainings, longer)
    for r in rows:
        log.info("%s", r)
    write_table(rows, Path(smk.output.table).with_suffix(""), title=TABLES["ablation_mlp_budget"])


if "snakemake" in globals():
    (train if snakemake.rule == "p4_mlp_budget_training" else table)(snakemake, rule_logger(snakemake))  # noqa: F821
