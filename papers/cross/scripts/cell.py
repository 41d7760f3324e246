"""Rules cross_cell, cross_seed_cell and cross_variant_cell: one method on one plant (``papers.cross.cells``)
at the seeds the rule passes: the plant's config seed (its runs saved and recorded), every seed of the
study, or the config seed under one declared variant (``variants`` in config.yaml: its changes are merged
into the configs the rule passes)."""

import json
import math
from pathlib import Path

import numpy as np

from common.workflow import Progress, rule_logger, stage
from papers.cross.cells import run_cell
from papers.cross.registry import PLANTS


def save_runs(smk, cell: dict) -> None:
    """The config seed's two runs (the plant's task, the staircase) as npz, and their Rerun recording; a run
    the method could not make is saved as the reason (``failure``). Only rule cross_cell records, so rerun
    is imported here."""
    import rerun as rr
    import rerun.blueprint as rrb

    from common.recording import log_trajectory, open_recording, send_blueprint

    runs = cell["runs"]
    own = next((k for k in runs if k != "staircase"), None)
    for key, path in ((own, smk.output.own), ("staircase", smk.output.stairs)):
        if key in runs:
            runs[key].save(path)
        else:
            np.savez(path, failure=np.array(cell["failure"]))
    rec = open_recording(smk.output.rrd, "cross")
    views = {}
    for task, traj in runs.items():
        paths = log_trajectory(rec, f"/{task}/{smk.wildcards.method}", traj)
        views[f"{task}: output [{traj.names['y'][0]}]"] = [*paths["outputs"], *paths["references"]]
        views[f"{task}: input [{traj.names['u'][0]}]"] = paths["inputs"]
    if views:
        send_blueprint(rec, views)
    else:  # no run to show: the recording says why
        rec.log("/failure", rr.TextDocument(cell["failure"]), static=True)
        rec.send_blueprint(
            rrb.Blueprint(rrb.TextDocumentView(origin="/failure", name="why this cell has no run"))
        )
    rec.flush()


def main(smk):
    log = rule_logger(smk)
    method, plant = smk.wildcards.method, smk.wildcards.plant
    cfgs, cross = smk.params.paper_cfgs, smk.params.cross
    config_seed, runs_at = cfgs[PLANTS[plant]]["seed"], smk.params.seeds
    if config_seed not in runs_at:
        raise ValueError(f"{PLANTS[plant]}'s config seed {config_seed} is not among the seeds {runs_at}")
    # the method's paper's own trained models, for its method on its own plant at the config seed
    models = Path(smk.input.models[0]).parent if smk.input.get("models") else None
    seeds, progress = {}, Progress(log, f"{method} on {plant}")
    with stage(log, f"{method} on {plant}, {len(runs_at)} seeds"):
        for i, seed in enumerate(runs_at):
            cell = run_cell(method, plant, cfgs, cross, seed, models if seed == config_seed else None)
            seeds[str(seed)] = {"metrics": cell["metrics"], "failure": cell["failure"]}
            if seed == config_seed and "rrd" in smk.output.keys():
                save_runs(smk, cell)
            progress(i + 1, len(runs_at))
    for seed, s in seeds.items():
        log.info("seed %s: %s %s", seed, s["failure"], {k: round(v, 5) for k, v in s["metrics"].items()})
    nan_free = {s: {**v, "metrics": {k: (x if math.isfinite(x) else None) for k, x in v["metrics"].items()}}
                for s, v in seeds.items()}  # fmt: skip
    with open(smk.output.cell, "w") as f:
        json.dump({"method": method, "plant": plant, "seeds": nan_free}, f, indent=1)


if "snakemake" in globals():
    main(snakemake)  # noqa: F821
