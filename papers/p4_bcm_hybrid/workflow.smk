# Paper 4 (pneumatic trunk, hybrid IK + cascaded PI): data -> networks -> paths -> tables, figures -> compare.

P4 = CFG["p4_bcm_hybrid"]
P4R = "results/p4_bcm_hybrid"
P4_RUNS = [
    "circle_open_0.33", "circle_closed_0.5", "circle_closed_0.33", "circle_closed_0.2",
    "double_open_0.33", "double_closed_0.5", "double_closed_0.33",
    "lissajous_open_0.33", "lissajous_closed_0.5", "lissajous_closed_0.33",
]  # fmt: skip
P4_FIGURES = ["fig04_clusters", "fig12_workspace", "fig13_circle", "fig14_circle_xy", "fig15_lengths",
              "fig16_17_double_circle", "fig18_20_lissajous"]  # fmt: skip
P4_TABLES = ["table1_networks", "table1_all_trainings", "table2_accuracy", "path_errors", "update_rate_reductions"]
FIGURES["p4_bcm_hybrid"] = [f"{P4R}/figures/{fig}.png" for fig in P4_FIGURES]


wildcard_constraints:
    path="circle|double|lissajous",
    loop="open|closed",
    hz="0.5|0.33|0.2",


rule p4_all:
    input:
        expand(f"{P4R}/figures/{{fig}}.{{ext}}", fig=P4_FIGURES, ext=["png", "pdf"]),
        expand(f"{P4R}/tables/{{t}}.{{ext}}", t=P4_TABLES, ext=["csv", "md"]),
        expand(f"{P4R}/recordings/{{r}}.rrd", r=P4_RUNS),
        f"{P4R}/comparison.csv",
        f"{P4R}/claims.csv",


rule p4_data:
    output:
        factorial=f"{P4R}/data/factorial.npz",
        validation=f"{P4R}/data/validation.npz",
        clusters=f"{P4R}/data/clusters.npz",
    params:
        cfg={k: P4[k] for k in ("seed", "plant", "data")},
    log:
        f"{P4R}/logs/data.log",
    benchmark:
        f"{P4R}/benchmarks/data.tsv"
    conda:
        "../../environment.yml"
    script:
        "scripts/data.py"


rule p4_networks:
    input:
        factorial=rules.p4_data.output.factorial,
        validation=rules.p4_data.output.validation,
    output:
        models=directory(f"{P4R}/models"),
        all_runs=f"{P4R}/tables/table1_all_trainings.csv",
        all_runs_md=f"{P4R}/tables/table1_all_trainings.md",
        times=f"{P4R}/benchmarks/table1_times.csv",
        times_md=f"{P4R}/benchmarks/table1_times.md",
        table1=f"{P4R}/tables/table1_networks.csv",
        table1_md=f"{P4R}/tables/table1_networks.md",
        table2=f"{P4R}/tables/table2_accuracy.csv",
        table2_md=f"{P4R}/tables/table2_accuracy.md",
    params:
        cfg={k: P4[k] for k in ("seed", "plant", "networks")},
        table2_cited=P4["table2_cited"],
    log:
        f"{P4R}/logs/networks.log",
    benchmark:
        f"{P4R}/benchmarks/networks.tsv"
    conda:
        "../../environment.yml"
    script:
        "scripts/networks.py"


rule p4_path:
    input:
        models=rules.p4_networks.output.models,
    output:
        run=f"{P4R}/runs/{{path}}_{{loop}}_{{hz}}.npz",
        rrd=f"{P4R}/recordings/{{path}}_{{loop}}_{{hz}}.rrd",
    params:
        cfg=P4,
    log:
        f"{P4R}/logs/path_{{path}}_{{loop}}_{{hz}}.log",
    benchmark:
        f"{P4R}/benchmarks/path_{{path}}_{{loop}}_{{hz}}.tsv"
    conda:
        "../../environment.yml"
    script:
        "scripts/path.py"


rule p4_tables:
    input:
        runs=expand(f"{P4R}/runs/{{r}}.npz", r=P4_RUNS),
    output:
        errors=f"{P4R}/tables/path_errors.csv",
        errors_md=f"{P4R}/tables/path_errors.md",
        reductions=f"{P4R}/tables/update_rate_reductions.csv",
        reductions_md=f"{P4R}/tables/update_rate_reductions.md",
    params:
        cfg=P4,
    log:
        f"{P4R}/logs/tables.log",
    benchmark:
        f"{P4R}/benchmarks/tables.tsv"
    conda:
        "../../environment.yml"
    script:
        "scripts/tables.py"


rule p4_figures:
    input:
        runs=expand(f"{P4R}/runs/{{r}}.npz", r=P4_RUNS),
        clusters=rules.p4_data.output.clusters,
        factorial=rules.p4_data.output.factorial,
    output:
        expand(f"{P4R}/figures/{{fig}}.{{ext}}", fig=P4_FIGURES, ext=["png", "pdf"]),
    params:
        cfg=P4,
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
        tables=[f"{P4R}/tables/{t}.csv" for t in P4_TABLES],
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
