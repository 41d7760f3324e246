# Paper 3 (DC motor, Koopman MPC): collect -> identify -> open loop / MPC runs -> figures, tables -> compare.
# Predictors, tables and figures are named once, in papers/p3_dc_motor/registry.py.

from papers.p3_dc_motor import registry as p3

P3 = CFG["p3_dc_motor"]
P3R = "results/p3_dc_motor"
# what an MPC run reads of the config, with the given readings of the MPC block (one for a run; all for its rule)
P3_MPC_CONFIG = lambda *controllers: {**sections(P3, "seed", "plant"), "mpc": {
    **P3["mpc"], "controllers": {c: P3["mpc"]["controllers"][c] for c in controllers}}}
FIGURES["p3_dc_motor"] = [f"{P3R}/figures/{fig}.png" for fig in p3.FIGURES]


rule p3_all:
    input:
        expand(f"{P3R}/figures/{{fig}}.{{ext}}", fig=p3.FIGURES, ext=["png", "pdf"]),
        expand(f"{P3R}/tables/{{t}}.{{ext}}", t=main_tables(p3.TABLES), ext=["csv", "md"]),
        expand(f"{P3R}/recordings/{{r}}.rrd", r=p3.RECORDINGS),
        f"{P3R}/comparison.csv",
        f"{P3R}/claims.csv",


rule p3_collect:
    input:
        code=rule_code("papers/p3_dc_motor/scripts/collect.py"),
    output:
        data=[f"{P3R}/data/{run}.npz" for run in p3.STEP_RUNS],
        rrd=[f"{P3R}/recordings/{run}.rrd" for run in p3.STEP_RUNS],
    params:
        **config_params(sections(P3, "seed", "plant", "collect")),
    log:
        f"{P3R}/logs/collect.log",
    benchmark:
        f"{P3R}/benchmarks/collect.tsv"
    conda:
        "../../environment.yml"
    script:
        "scripts/collect.py"


rule p3_identify:
    input:
        data=f"{P3R}/data/step_response.npz",
        code=rule_code("papers/p3_dc_motor/scripts/identify.py"),
    output:
        models=expand(f"{P3R}/models/{{p}}.json", p=p3.PREDICTORS),
        table1=f"{P3R}/tables/table1_observables.csv",
        table1_md=f"{P3R}/tables/table1_observables.md",
        tf_table=f"{P3R}/tables/tf_model.csv",
        tf_table_md=f"{P3R}/tables/tf_model.md",
    params:
        **config_params(sections(P3, "plant", "predictors")),
    log:
        f"{P3R}/logs/identify.log",
    benchmark:
        f"{P3R}/benchmarks/identify.tsv"
    conda:
        "../../environment.yml"
    script:
        "scripts/identify.py"


rule p3_open_loop:
    input:
        data=f"{P3R}/data/step_response.npz",
        validation=f"{P3R}/data/validation_step.npz",
        models=rules.p3_identify.output.models,
        code=rule_code("papers/p3_dc_motor/scripts/open_loop.py"),
    output:
        run=f"{P3R}/runs/open_loop.npz",
        table=f"{P3R}/tables/open_loop_rmse.csv",
        table_md=f"{P3R}/tables/open_loop_rmse.md",
        identification=f"{P3R}/tables/open_loop_identification_rmse.csv",
        identification_md=f"{P3R}/tables/open_loop_identification_rmse.md",
        ablation=f"{P3R}/tables/ablation_open_loop.csv",
        ablation_md=f"{P3R}/tables/ablation_open_loop.md",
        rrd=f"{P3R}/recordings/open_loop.rrd",
    params:
        **config_params(sections(P3, "validation")),
    log:
        f"{P3R}/logs/open_loop.log",
    benchmark:
        f"{P3R}/benchmarks/open_loop.tsv"
    conda:
        "../../environment.yml"
    script:
        "scripts/open_loop.py"


rule p3_spread:
    input:
        code=rule_code("papers/p3_dc_motor/scripts/spread.py"),
    output:
        table=f"{P3R}/tables/ablation_open_loop_spread.csv",
        table_md=f"{P3R}/tables/ablation_open_loop_spread.md",
    params:
        **config_params(sections(P3, "seed", "plant", "collect", "predictors", "validation")),
    log:
        f"{P3R}/logs/spread.log",
    benchmark:
        f"{P3R}/benchmarks/spread.tsv"
    conda:
        "../../environment.yml"
    script:
        "scripts/spread.py"


rule p3_seeds:
    input:
        rows=[f"{P3R}/runs/seeds/seed_{s}.json" for s in p3.SWEEP_SEEDS],
        published="papers/p3_dc_motor/published.yaml",
        code=rule_code("scripts/seeds.py"),
    output:
        table=f"{P3R}/tables/seed_sweep.csv",
        table_md=f"{P3R}/tables/seed_sweep.md",
        summary=f"{P3R}/tables/seed_summary.csv",
        summary_md=f"{P3R}/tables/seed_summary.md",
    params:
        titles={"table": p3.TABLES["seed_sweep"], "summary": p3.TABLES["seed_summary"]},
    log:
        f"{P3R}/logs/seeds.log",
    benchmark:
        f"{P3R}/benchmarks/seeds.tsv"
    conda:
        "../../environment.yml"
    script:
        "../../scripts/seeds.py"


rule p3_mpc:
    input:
        model=f"{P3R}/models/{{predictor}}.json",
        code=rule_code("papers/p3_dc_motor/scripts/mpc.py"),
    output:
        run=f"{P3R}/runs/mpc_{{controller}}_{{predictor}}.npz",
        rrd=f"{P3R}/recordings/mpc_{{controller}}_{{predictor}}.rrd",
    wildcard_constraints:
        controller="|".join(p3.CONTROLLERS),
        predictor="|".join(p3.PREDICTORS),
    params:  # the run's own reading of the MPC block only: a change to another reading reruns nothing here
        **config_params(P3_MPC_CONFIG(*p3.CONTROLLERS), lambda wildcards: P3_MPC_CONFIG(wildcards.controller)),
    log:
        f"{P3R}/logs/mpc_{{controller}}_{{predictor}}.log",
    benchmark:
        f"{P3R}/benchmarks/mpc_{{controller}}_{{predictor}}.tsv"
    conda:
        "../../environment.yml"
    script:
        "scripts/mpc.py"


rule p3_table2:
    input:
        runs=[f"{P3R}/runs/{run}.npz" for run in p3.MPC_RUNS],
        steps=rules.p3_collect.output.data,
        code=rule_code("papers/p3_dc_motor/scripts/table2.py"),
    output:
        table=f"{P3R}/tables/table2_closed_loop.csv",
        table_md=f"{P3R}/tables/table2_closed_loop.md",
        ablation=f"{P3R}/tables/ablation_table2_metrics.csv",
        ablation_md=f"{P3R}/tables/ablation_table2_metrics.md",
        conditions=f"{P3R}/tables/bench_conditions.csv",
        conditions_md=f"{P3R}/tables/bench_conditions.md",
    params:
        **config_params({"stepinfo": P3["stepinfo"], "paper_controller": P3["mpc"]["paper_controller"]}),
    log:
        f"{P3R}/logs/table2.log",
    benchmark:
        f"{P3R}/benchmarks/table2.tsv"
    conda:
        "../../environment.yml"
    script:
        "scripts/table2.py"


rule p3_figures:
    input:
        data=f"{P3R}/data/step_response.npz",
        open_loop=rules.p3_open_loop.output.run,
        runs=expand(f"{P3R}/runs/mpc_{P3['mpc']['paper_controller']}_{{p}}.npz", p=p3.PREDICTORS),
        published="papers/p3_dc_motor/published.yaml",
        code=rule_code("papers/p3_dc_motor/scripts/figures.py"),
    output:
        png=[report(f"{P3R}/figures/{fig}.png", caption="../../report/figure.rst", category="p3_dc_motor",
                    labels={"figure": fig, "caption": caption}) for fig, caption in p3.FIGURES.items()],
        pdf=[f"{P3R}/figures/{fig}.pdf" for fig in p3.FIGURES],
    log:
        f"{P3R}/logs/figures.log",
    benchmark:
        f"{P3R}/benchmarks/figures.tsv"
    conda:
        "../../environment.yml"
    script:
        "scripts/figures.py"


rule p3_compare:
    input:
        published="papers/p3_dc_motor/published.yaml",
        tables=[rules.p3_open_loop.output.table, rules.p3_table2.output.table],
        code=rule_code("scripts/compare.py"),
    output:
        comparison=f"{P3R}/comparison.csv",
        comparison_md=f"{P3R}/comparison.md",
        claims=f"{P3R}/claims.csv",
        claims_md=f"{P3R}/claims.md",
    log:
        f"{P3R}/logs/compare.log",
    benchmark:
        f"{P3R}/benchmarks/compare.tsv"
    conda:
        "../../environment.yml"
    script:
        "../../scripts/compare.py"
