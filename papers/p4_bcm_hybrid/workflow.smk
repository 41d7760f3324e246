# Paper 4 (pneumatic trunk, hybrid IK + cascaded PI): data -> Table 1 trainings -> networks -> paths ->
# tables, figures -> compare. Networks, runs, tables and figures are named once, in
# papers/p4_bcm_hybrid/registry.py.

from papers.p4_bcm_hybrid import registry as p4

P4 = CFG["p4_bcm_hybrid"]
P4R = "results/p4_bcm_hybrid"
P4_MODELS = [f"{P4R}/models/{n}.json" for n in (*p4.NETWORKS, *p4.LM_NETWORKS)]
P4_PATH_KEYS = {"circle": "circle", "double": "double_circle", "lissajous": "lissajous"}
# what a path run reads of the config, for the given paths' sections (one for a run; all of them for its rule)
P4_PATH_CONFIG = lambda *path_sections: (sections(P4, "seed", "plant", "controller")
    | {"networks": sections(P4["networks"], "posture_selection", "sl_lambda")}
    | {"paths": sections(P4["paths"], *path_sections, "preposition_steps", "workspace", "circle")})
P4_CHAIN = 10  # the priority of p4's chain (data, Table 1, networks, paths, ablations): the critical path
FIGURES["p4_bcm_hybrid"] = [f"{P4R}/figures/{fig}.png" for fig in p4.FIGURES]


rule p4_all:
    input:
        expand(f"{P4R}/figures/{{fig}}.{{ext}}", fig=p4.FIGURES, ext=["png", "pdf"]),
        expand(f"{P4R}/tables/{{t}}.{{ext}}", t=p4.TABLES, ext=["csv", "md"]),
        expand(f"{P4R}/recordings/{{r}}.rrd", r=p4.RECORDINGS),
        f"{P4R}/comparison.csv",
        f"{P4R}/claims.csv",


rule p4_data:
    input:
        code=rule_code("papers/p4_bcm_hybrid/scripts/data.py"),
    output:
        factorial=f"{P4R}/data/factorial.npz",
        validation=f"{P4R}/data/validation.npz",
        clusters=f"{P4R}/data/clusters.npz",
    params:
        **config_params(sections(P4, "seed", "plant", "data")),
    log:
        f"{P4R}/logs/data.log",
    benchmark:
        f"{P4R}/benchmarks/data.tsv"
    priority: P4_CHAIN
    conda:
        "../../environment.yml"
    script:
        "scripts/data.py"


rule p4_table1_training:
    input:
        factorial=rules.p4_data.output.factorial,
        code=rule_code("papers/p4_bcm_hybrid/scripts/table1_training.py"),
    output:
        rows=f"{P4R}/runs/table1/{{network}}_{{algorithm}}.json",
    wildcard_constraints:
        network="|".join(p4.NETWORKS),
        algorithm="|".join(p4.ALGORITHMS),
    params:
        **config_params(sections(P4, "seed", "plant", "networks")),
    log:
        f"{P4R}/logs/table1_{{network}}_{{algorithm}}.log",
    benchmark:
        f"{P4R}/benchmarks/table1_{{network}}_{{algorithm}}.tsv"
    priority: P4_CHAIN
    conda:
        "../../environment.yml"
    script:
        "scripts/table1_training.py"


rule p4_table1:
    input:
        rows=expand(f"{P4R}/runs/table1/{{n}}_{{a}}.json", n=p4.NETWORKS, a=p4.ALGORITHMS),
        code=rule_code("papers/p4_bcm_hybrid/scripts/table1.py"),
    output:
        all_runs=f"{P4R}/tables/table1_all_trainings.csv",
        all_runs_md=f"{P4R}/tables/table1_all_trainings.md",
        table1=f"{P4R}/tables/table1_networks.csv",
        table1_md=f"{P4R}/tables/table1_networks.md",
        times=f"{P4R}/benchmarks/table1_times.csv",
        times_md=f"{P4R}/benchmarks/table1_times.md",
        sizes=f"{P4R}/runs/table1/best_sl_sizes.json",
    log:
        f"{P4R}/logs/table1.log",
    benchmark:
        f"{P4R}/benchmarks/table1.tsv"
    priority: P4_CHAIN
    conda:
        "../../environment.yml"
    script:
        "scripts/table1.py"


rule p4_sl_network:
    input:
        factorial=rules.p4_data.output.factorial,
        sizes=rules.p4_table1.output.sizes,
        code=rule_code("papers/p4_bcm_hybrid/scripts/sl_network.py"),
    output:
        model=f"{P4R}/models/{{network}}.json",
    wildcard_constraints:
        network="|".join(p4.NETWORKS),
    params:
        **config_params(sections(P4, "seed", "plant", "networks")),
    log:
        f"{P4R}/logs/sl_network_{{network}}.log",
    benchmark:
        f"{P4R}/benchmarks/sl_network_{{network}}.tsv"
    priority: P4_CHAIN
    conda:
        "../../environment.yml"
    script:
        "scripts/sl_network.py"


rule p4_lm_network:
    input:
        factorial=rules.p4_data.output.factorial,
        code=rule_code("papers/p4_bcm_hybrid/scripts/lm_network.py"),
    output:
        model=f"{P4R}/models/{{lm}}.json",
    wildcard_constraints:
        lm="|".join(p4.LM_NETWORKS),
    params:
        **config_params(sections(P4, "seed", "networks")),
    log:
        f"{P4R}/logs/lm_network_{{lm}}.log",
    benchmark:
        f"{P4R}/benchmarks/lm_network_{{lm}}.tsv"
    priority: P4_CHAIN
    conda:
        "../../environment.yml"
    script:
        "scripts/lm_network.py"


rule p4_accuracy:
    input:
        run=f"{P4R}/runs/{p4.TABLE2_RUN}.npz",
        code=rule_code("papers/p4_bcm_hybrid/scripts/accuracy.py"),
    output:
        table2=f"{P4R}/tables/table2_accuracy.csv",
        table2_md=f"{P4R}/tables/table2_accuracy.md",
    params:
        **config_params(sections(P4, "plant", "table2_cited")),
    log:
        f"{P4R}/logs/accuracy.log",
    benchmark:
        f"{P4R}/benchmarks/accuracy.tsv"
    conda:
        "../../environment.yml"
    script:
        "scripts/accuracy.py"


rule p4_path:
    input:
        models=P4_MODELS,
        factorial=rules.p4_data.output.factorial,  # the double circle and the Lissajous are placed on its workspace
        code=rule_code("papers/p4_bcm_hybrid/scripts/path.py"),
    output:
        run=f"{P4R}/runs/{{path}}_{{loop}}_{{hz}}.npz",
        rrd=f"{P4R}/recordings/{{path}}_{{loop}}_{{hz}}.rrd",
    wildcard_constraints:
        path="|".join(P4_PATH_KEYS),
        loop="open|closed",
        hz=r"\d+(\.\d+)?",
    params:
        **config_params(P4_PATH_CONFIG(*P4_PATH_KEYS.values()), lambda wc: P4_PATH_CONFIG(P4_PATH_KEYS[wc.path])),
    log:
        f"{P4R}/logs/path_{{path}}_{{loop}}_{{hz}}.log",
    benchmark:
        f"{P4R}/benchmarks/path_{{path}}_{{loop}}_{{hz}}.tsv"
    priority: P4_CHAIN
    conda:
        "../../environment.yml"
    script:
        "scripts/path.py"


rule p4_tables:
    input:
        runs=expand(f"{P4R}/runs/{{r}}.npz", r=p4.RUNS),
        code=rule_code("papers/p4_bcm_hybrid/scripts/tables.py"),
    output:
        errors=f"{P4R}/tables/path_errors.csv",
        errors_md=f"{P4R}/tables/path_errors.md",
        reductions=f"{P4R}/tables/update_rate_reductions.csv",
        reductions_md=f"{P4R}/tables/update_rate_reductions.md",
    params:
        **config_params(sections(P4, "paths")),
    log:
        f"{P4R}/logs/tables.log",
    benchmark:
        f"{P4R}/benchmarks/tables.tsv"
    conda:
        "../../environment.yml"
    script:
        "scripts/tables.py"


rule p4_ablation:
    input:
        models=P4_MODELS,
        factorial=rules.p4_data.output.factorial,
        validation=rules.p4_data.output.validation,
        sizes=rules.p4_table1.output.sizes,
        table1=rules.p4_table1.output.table1,
        run=f"{P4R}/runs/{p4.TABLE2_RUN}.npz",
        main_runs=expand(f"{P4R}/runs/{{r}}.npz", r=p4.RUNS),  # the method's own rows
        path_errors=rules.p4_tables.output.errors,
        code=rule_code("papers/p4_bcm_hybrid/scripts/ablation.py"),
    output:
        table=f"{P4R}/tables/ablation_{{ablation}}.csv",
        table_md=f"{P4R}/tables/ablation_{{ablation}}.md",
    wildcard_constraints:
        ablation="|".join(a for a in p4.ABLATIONS if a != "mlp_budget"),  # its own rules below
    params:
        **config_params(sections(P4, "seed", "plant", "data", "networks", "controller", "paths")),
    log:
        f"{P4R}/logs/ablation_{{ablation}}.log",
    benchmark:
        f"{P4R}/benchmarks/ablation_{{ablation}}.tsv"
    priority: P4_CHAIN
    conda:
        "../../environment.yml"
    script:
        "scripts/ablation.py"


rule p4_mlp_budget_training:
    input:
        factorial=rules.p4_data.output.factorial,
        table1=rules.p4_table1.output.table1,
        code=rule_code("papers/p4_bcm_hybrid/scripts/mlp_budget.py"),
    output:
        row=f"{P4R}/runs/mlp_budget/{{network}}.json",
    wildcard_constraints:
        network="|".join(p4.NETWORKS),
    params:
        **config_params(sections(P4, "seed", "plant", "networks")),
    log:
        f"{P4R}/logs/mlp_budget_{{network}}.log",
    benchmark:
        f"{P4R}/benchmarks/mlp_budget_{{network}}.tsv"
    priority: P4_CHAIN
    conda:
        "../../environment.yml"
    script:
        "scripts/mlp_budget.py"


rule p4_ablation_mlp_budget:
    input:
        table1=rules.p4_table1.output.table1,
        trainings=expand(f"{P4R}/runs/table1/{{n}}_MLP.json", n=p4.NETWORKS),
        longer=expand(f"{P4R}/runs/mlp_budget/{{n}}.json", n=p4.NETWORKS),
        code=rule_code("papers/p4_bcm_hybrid/scripts/mlp_budget.py"),
    output:
        table=f"{P4R}/tables/ablation_mlp_budget.csv",
        table_md=f"{P4R}/tables/ablation_mlp_budget.md",
    params:
        **config_params(sections(P4, "networks")),
    log:
        f"{P4R}/logs/ablation_mlp_budget.log",
    conda:
        "../../environment.yml"
    script:
        "scripts/mlp_budget.py"


rule p4_figures:
    input:
        runs=expand(f"{P4R}/runs/{{r}}.npz", r=p4.RUNS),
        clusters=rules.p4_data.output.clusters,
        factorial=rules.p4_data.output.factorial,
        published="papers/p4_bcm_hybrid/published.yaml",
        code=rule_code("papers/p4_bcm_hybrid/scripts/figures.py"),
    output:
        png=[report(f"{P4R}/figures/{fig}.png", caption="../../report/figure.rst", category="p4_bcm_hybrid",
                    labels={"figure": fig, "caption": caption}) for fig, caption in p4.FIGURES.items()],
        pdf=[f"{P4R}/figures/{fig}.pdf" for fig in p4.FIGURES],
    params:
        **config_params(sections(P4, "paths")),
    log:
        f"{P4R}/logs/figures.log",
    benchmark:
        f"{P4R}/benchmarks/figures.tsv"
    conda:
        "../../environment.yml"
    script:
        "scripts/figures.py"


rule p4_compare:
    input:
        published="papers/p4_bcm_hybrid/published.yaml",
        tables=[f"{P4R}/tables/{t}.csv" for t in p4.TABLES],
        code=rule_code("scripts/compare.py"),
    output:
        comparison=f"{P4R}/comparison.csv",
        comparison_md=f"{P4R}/comparison.md",
        claims=f"{P4R}/claims.csv",
        claims_md=f"{P4R}/claims.md",
    log:
        f"{P4R}/logs/compare.log",
    benchmark:
        f"{P4R}/benchmarks/compare.tsv"
    conda:
        "../../environment.yml"
    script:
        "../../scripts/compare.py"


# The seed sweep (papers/p4_bcm_hybrid/sweep.py): about 4 min of one core per seed, so it is built by
# `snakemake p4_robustness` (not by p4_all), committed, and checked by its inputs' hash (Snakefile).
rule p4_seeds:
    input:
        rows=[f"{P4R}/runs/seeds/seed_{s}.json" for s in p4.SWEEP_SEEDS],
        published="papers/p4_bcm_hybrid/published.yaml",
        code=rule_code("scripts/seeds.py"),
    output:
        table=f"{P4R}/tables/seed_sweep.csv",
        table_md=f"{P4R}/tables/seed_sweep.md",
        summary=f"{P4R}/tables/seed_summary.csv",
        summary_md=f"{P4R}/tables/seed_summary.md",
    params:
        titles=p4.SWEEP_TABLES,
    log:
        f"{P4R}/logs/seeds.log",
    benchmark:
        f"{P4R}/benchmarks/seeds.tsv"
    conda:
        "../../environment.yml"
    script:
        "../../scripts/seeds.py"
