# The replication workflow: `snakemake all` regenerates every paper's figures, tables, comparison,
# recordings and results/REPORT.md. Each paper's rules live in papers/<paper>/workflow.smk.
# Change a parameter: edit papers/<paper>/config.yaml, or `snakemake all --config p3_dc_motor='{seed: 4}'`.

from snakemake.utils import min_version

from common.config import ConfigError, load_paper_config
from common.overrides import config_params, parsed_overrides
from common.rule_inputs import rule_code
from common.workflow import pin_numerics, sections
from papers.robustness_registry import main_tables

min_version("9.0")
pin_numerics()  # inherited by every job: one BLAS thread, one SIMD level (docs/ARCHITECTURE.md, "Determinism")

PAPERS = {
    "p1_kmpc": "Koopman MPC with Legendre lifting and a selective scheme for a slack-wire continuum manipulator",
    "p2_narx_fuzzy": "NARX identification and hybrid PID-fuzzy position control of a two-section tendon arm",
    "p3_dc_motor": "Koopman models and MPC for speed control of an encoder DC motor",
    "p4_bcm_hybrid": "Hybrid NN + PCC inverse kinematics and Jacobian-tuned cascaded PI of a pneumatic trunk",
}

_unknown = sorted(set(config) - set(PAPERS) - {"cross"})
if _unknown:
    raise ConfigError(f"unknown top-level config key(s) {_unknown}; allowed: {sorted([*PAPERS, 'cross'])}")
CFG = {name: load_paper_config(f"papers/{name}", parsed_overrides(name, config.get(name))) for name in PAPERS}
FIGURES = {}  # paper -> its figure PNGs; each workflow.smk fills in its own, the report links them


include: "papers/p1_kmpc/workflow.smk"
include: "papers/p2_narx_fuzzy/workflow.smk"
include: "papers/p3_dc_motor/workflow.smk"
include: "papers/p4_bcm_hybrid/workflow.smk"
include: "papers/cross/workflow.smk"


# ---- robustness (docs/ARCHITECTURE.md, "Robustness"): each assumption at both ends of its range, one at a
# time, through the paper's own seed row, beside its seed sweep and its declared readings. Variant and
# reading rows are not committed. `all` builds no sweep: each paper's is built by `pN_sweep` (`robustness`:
# all four), committed, and carries the hash of its inputs, which `bash run.sh test` checks
# (scripts/sweep_hash.py); the test also rebuilds the cheap ones (`rebuilt_by_test`) and diffs them.
import yaml as _yaml

from common.readings import reading_variants as _reading_variants, seed_readings as _seed_readings
from common.robustness import variants as _variants

from papers.robustness_registry import REFRESH_COMMAND, SWEPT as ROBUSTNESS, module_path as _module_path
from papers.robustness_registry import robustness_outputs as _robustness_outputs
from papers.robustness_registry import sweep_hash_function as _sweep_hash_function
from papers.robustness_registry import readings_outputs as _readings_outputs, sweep_outputs as _sweep_outputs
from papers.robustness_registry import row_chunks as _row_chunks, sweep_seeds as _sweep_seeds
from papers.robustness_registry import consistency_outputs as _consistency_outputs
from papers.robustness_registry import consistency_row_files as _consistency_row_files
from papers.robustness_registry import consistency_samples as _consistency_samples
from papers.robustness_registry import rebuilt_outputs as _rebuilt_outputs
from papers.robustness_registry import search_outputs as _search_outputs
from papers.robustness_registry import sensitivity_outputs as _sensitivity_outputs
from papers.robustness_registry import sensitivity_row_files as _sensitivity_row_files
from papers.robustness_registry import sensitivity_samples as _sensitivity_samples

_PUBLISHED = {p: _yaml.safe_load(open(f"papers/{p}/published.yaml")) for p in ROBUSTNESS}
VARIANTS = {p: _variants(_PUBLISHED[p]["assumptions"]) for p in ROBUSTNESS}
READINGS = {p: _reading_variants(_PUBLISHED[p]["readings"]) for p in ROBUSTNESS}
SEED_READINGS = {p: _seed_readings(_PUBLISHED[p]["readings"]) for p in ROBUSTNESS}  # run at every sweep seed
ROBUSTNESS_OUT = {p: _robustness_outputs(p) for p in ROBUSTNESS}
READINGS_OUT = {p: _readings_outputs(p) for p in ROBUSTNESS}

sweep_hash_of = _sweep_hash_function(CFG)  # paper -> the hash of today's inputs of its sweep, when needed


rule all:
    default_target: True
    input:
        rules.p1_all.input,
        rules.p2_all.input,
        rules.p3_all.input,
        rules.p4_all.input,
        rules.cross_all.input,
        "results/REPORT.md",


rule report:
    input:
        expand("results/{paper}/comparison.csv", paper=PAPERS),
        expand("results/{paper}/claims.csv", paper=PAPERS),
        [png for pngs in FIGURES.values() for png in pngs],
        rules.cross_tables.output,  # the study's sweep (claims, seed summary) is read, as the papers' are
        expand("results/cross/figures/{fig}.png", fig=cross.FIGURES),
        # the committed sweeps (robustness_claims.csv, readings.csv) are read, not inputs: else `all` would
        # run every sweep; the report says of each whether it was computed from today's inputs
        reasons=expand("papers/{paper}/reasons.yaml", paper=PAPERS),
        code=rule_code("scripts/report.py"),
    output:
        report="results/REPORT.md",
    params:
        papers=lambda wildcards: [
            {
                "name": p,
                "title": t,
                "results_dir": f"results/{p}",
                "readme": f"../papers/{p}/README.md",
                "reasons": f"papers/{p}/reasons.yaml",
                "figures": FIGURES[p],
                "sweep_hash": sweep_hash_of(p),
                "sweep_refresh": f"bash run.sh sweep {p}",
            }
            for p, t in PAPERS.items()
        ],
        cross=lambda wildcards: {
            "results_dir": "results/cross",
            "readme": "../papers/cross/README.md",
            "figures": [f"results/cross/figures/{f}.png" for f in cross.FIGURES],
            "sweep_hash": cross_sweep_hash(),
            "sweep_refresh": cross_sweep.REFRESH_COMMAND,
        },
    log:
        "results/logs/report.log",
    benchmark:
        "results/benchmarks/report.tsv"
    conda:
        "environment.yml"
    script:
        "scripts/report.py"


rule robustness:
    input:  # each paper's seed tables, robustness tables and chart, and readings matrix; the study's seed sweep
        [f for p in ROBUSTNESS for f in _sweep_outputs(p)],
        rules.cross_sweep.input,


rule rebuilt_sweeps:
    input:  # the sweeps the test command regenerates and diffs against the committed ones, and the first
        # consistency sample's row of each (its chunk; tests/test_consistency.py calls the seed row there)
        [f for p in ROBUSTNESS if ROBUSTNESS[p]["rebuilt_by_test"] for f in _rebuilt_outputs(p)],
        [_consistency_row_files(p)[0] for p in ROBUSTNESS
         if ROBUSTNESS[p]["rebuilt_by_test"] and _consistency_row_files(p)],


for _paper, _spec in ROBUSTNESS.items():

    rule:
        name:
            f"{_paper}_sweep"
        input:
            _sweep_outputs(_paper),

    # the sweep's rows (the seed rows, each assumption's ends, each declared reading at the config seed and
    # the readings marked over_seeds at every sweep seed) in chunks of `rows_per_job`, one job each
    for _k, _chunk in enumerate(_row_chunks(_paper, VARIANTS[_paper], READINGS[_paper], SEED_READINGS[_paper],
                                            CFG[_paper]["seed"])):

        rule:
            name:
                f"{_paper}_rows_{_k}"
            input:
                code=rule_code("scripts/rows.py", _module_path(_paper)),
            output:
                [r["output"] for r in _chunk],
            params:
                cfg=sections(CFG[_paper], *_spec["sections"]),
                module=_spec["module"],
                rows=[{k: r[k] for k in ("label", "seed", "changes", "extra")} for r in _chunk],
            log:
                f"results/rows/{_paper}/logs/rows_{_k}.log",
            benchmark:
                f"results/rows/{_paper}/benchmarks/rows_{_k}.tsv"
            conda:
                "environment.yml"
            script:
                "scripts/rows.py"

    rule:
        name:
            f"{_paper}_readings"
        input:
            readings=[f"results/readings/{_paper}/{r}.json" for r in READINGS[_paper]],
            seed_readings=[f"results/readings/{_paper}/seeds/{r}/seed_{s}.json"
                           for r in SEED_READINGS[_paper] for s in _sweep_seeds(_paper)],
            variants=[f"results/variants/{_paper}/{v}.json" for v in VARIANTS[_paper]],
            seeds=lambda wc, p=_paper: getattr(rules, f"{p.split('_')[0]}_seeds").input.rows,
            published=f"papers/{_paper}/published.yaml",
            code=rule_code("scripts/readings.py"),
        output:
            table=READINGS_OUT[_paper][0],
            table_md=READINGS_OUT[_paper][1],
            cells=READINGS_OUT[_paper][2],
            over_seeds=READINGS_OUT[_paper][3],
            over_seeds_md=READINGS_OUT[_paper][4],
        params:
            seed=CFG[_paper]["seed"],
            inputs_hash=lambda wildcards, p=_paper: sweep_hash_of(p),
            refresh=REFRESH_COMMAND,
            title=f"{_paper}: every claim and checked number under each declared reading (config seed)",
            cells_title=f"{_paper}: every number and claim of every seed, variant and reading row",
            over_seeds_title=f"{_paper}: each claim under the readings run over the seeds, beside the default",
        log:
            f"results/{_paper}/logs/readings.log",
        conda:
            "environment.yml"
        script:
            "scripts/readings.py"

    rule:
        name:
            f"{_paper}_robustness"
        input:
            variants=[f"results/variants/{_paper}/{v}.json" for v in VARIANTS[_paper]],
            seeds=lambda wc, p=_paper: getattr(rules, f"{p.split('_')[0]}_seeds").input.rows,
            published=f"papers/{_paper}/published.yaml",
            code=rule_code("scripts/robustness.py"),
        output:
            numbers=ROBUSTNESS_OUT[_paper][0],
            numbers_md=ROBUSTNESS_OUT[_paper][1],
            claims=ROBUSTNESS_OUT[_paper][2],
            claims_md=ROBUSTNESS_OUT[_paper][3],
            png=ROBUSTNESS_OUT[_paper][4],
            pdf=ROBUSTNESS_OUT[_paper][5],
        params:
            seed=CFG[_paper]["seed"],
            headline=_spec["headline"],
            inputs_hash=lambda wildcards, p=_paper: sweep_hash_of(p),
            refresh=REFRESH_COMMAND,
            titles={
                "numbers": f"{_paper}: every checked number at the ends of each assumption's range and over seeds",
                "claims": f"{_paper}: each claim at the default, over seeds, and which assumption flips it",
                "figure": f"{_paper}: each assumption's effect on the headline numbers (low and high end)",
            },
        log:
            f"results/{_paper}/logs/robustness.log",
        conda:
            "environment.yml"
        script:
            "scripts/robustness.py"

    # the plants the paper's own numbers allow (docs/ARCHITECTURE.md, "Consistency"): a paper whose
    # published.yaml declares a `consistency:` block; its samples are rows of the sweep's chunks
    _consistency = _consistency_outputs(_paper)
    if _consistency:
        if CFG[_paper]["seed"] not in _sweep_seeds(_paper):
            raise ValueError(f"{_paper}: the consistency analysis' default plant is the seed row at the config seed "
                             f"{CFG[_paper]['seed']}, which is not among the sweep's seeds")

        rule:
            name:
                f"{_paper}_consistency"
            input:
                samples=_consistency_row_files(_paper),
                default=f"results/{_paper}/runs/seeds/seed_{CFG[_paper]['seed']}.json",
                published=f"papers/{_paper}/published.yaml",
                code=rule_code("scripts/consistency.py"),
            output:
                table=_consistency[0],
                table_md=_consistency[1],
                png=_consistency[2],
                pdf=_consistency[3],
            params:
                samples=_consistency_samples(_paper),
                inputs_hash=lambda wildcards, p=_paper: sweep_hash_of(p),
                refresh=REFRESH_COMMAND,
                title=f"{_paper}: the plants its own numbers allow: calibration rows met, held-out rows and claims "
                "on the consistent plants, on all samples and at the default plant",
                figure_title=f"{_paper}: consistent plants (the closest tenth) against the priors, and the held-out rows",
            log:
                f"results/{_paper}/logs/consistency.log",
            conda:
                "environment.yml"
            script:
                "scripts/consistency.py"

    # the sequential search for band plants (common.consistency_search): a consistency block that declares a
    # `search:`; its generations run in this one job, after the consistency samples
    _search = _search_outputs(_paper)
    if _search:

        rule:
            name:
                f"{_paper}_consistency_search"
            input:
                samples=_consistency_row_files(_paper),
                published=f"papers/{_paper}/published.yaml",
                code=rule_code("scripts/consistency_search.py", _module_path(_paper)),
            output:
                table=_search[0],
                table_md=_search[1],
            params:
                cfg=sections(CFG[_paper], *_spec["sections"]),
                module=_spec["module"],
                inputs_hash=lambda wildcards, p=_paper: sweep_hash_of(p),
                refresh=REFRESH_COMMAND,
                title=f"{_paper}: the sequential search for plants with every calibration row within the "
                "same-order band, generation by generation",
            log:
                f"results/{_paper}/logs/consistency_search.log",
            conda:
                "environment.yml"
            script:
                "scripts/consistency_search.py"

    # the Sobol' indices (common.sensitivity): a consistency block that sets `sobol_base_samples`; the
    # Saltelli design's points are rows of chunks of their own
    _sensitivity = _sensitivity_outputs(_paper)
    if _sensitivity:

        rule:
            name:
                f"{_paper}_sensitivity"
            input:
                rows=_sensitivity_row_files(_paper),
                published=f"papers/{_paper}/published.yaml",
                code=rule_code("scripts/sensitivity.py"),
            output:
                table=_sensitivity[0],
                table_md=_sensitivity[1],
                png=_sensitivity[2],
                pdf=_sensitivity[3],
            params:
                points=[{k: p[k] for k in ("matrix", "index", "seed")} for p in _sensitivity_samples(_paper)],
                inputs_hash=lambda wildcards, p=_paper: sweep_hash_of(p),
                refresh=REFRESH_COMMAND,
                title=f"{_paper}: first-order and total Sobol' indices of the most-missed check rows and of each "
                "claim's margin, over the declared assumptions and the seed (95 % bootstrap intervals)",
                figure_title=f"{_paper}: Sobol' indices over the declared assumptions and the seed",
            log:
                f"results/{_paper}/logs/sensitivity.log",
            conda:
                "environment.yml"
            script:
                "scripts/sensitivity.py"
