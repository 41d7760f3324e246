# Paper 1 (slack-wire continuum manipulator, Legendre K-MPC): collect -> identify -> runs -> tables, figures -> compare.

P1 = CFG["p1_kmpc"]
P1R = "results/p1_kmpc"
P1_RUNS = [
    "fig6_tight_method1",
    "cosine_method1",
    "cosine_nn",
    "cosine_kmpc",
    "cosine_kmpc_first_input",  # ablation (README): the plain receding-horizon KMPC
    "cosine_branch_oracle",  # bound (README): the inverse that knows the loop's branches
    "targets_method1",
    "targets_kmpc",
    "selective_tight",
    "selective_slack",
]
P1_FIGURES = [
    "fig04_selective_scheme",
    "fig06_tight_validation",
    "fig07_identification_data",
    "fig08_one_step_prediction",
    "fig09_mpc_verification",
    "fig10_cosine_comparison",
    "fig11_random_targets",
    "fig10s_inverse_maps",
]
P1_TABLES = ["identification", "table2_angle_error", "fig6_tight_validation", "fig8_fig9_kmpc", "fig11_targets", "selective_scheme", "inverse_maps", "seed_sweep", "seed_sweep_summary", "ablation_excitation"]
FIGURES["p1_kmpc"] = [f"{P1R}/figures/{fig}.png" for fig in P1_FIGURES]


wildcard_constraints:
    experiment="|".join(P1_RUNS),
    state="tight|slack",


rule p1_all:
    input:
        expand(f"{P1R}/figures/{{fig}}.{{ext}}", fig=P1_FIGURES, ext=["png", "pdf"]),
        expand(f"{P1R}/tables/{{t}}.{{ext}}", t=P1_TABLES, ext=["csv", "md"]),
        expand(f"{P1R}/recordings/{{e}}.rrd", e=P1_RUNS),
        f"{P1R}/comparison.csv",
        f"{P1R}/claims.csv",


rule p1_collect:
    output:
        data=f"{P1R}/data/sweep_{{state}}.npz",
    params:
        cfg={k: P1[k] for k in ("seed", "plant", "identification")},
    log:
        f"{P1R}/logs/collect_{{state}}.log",
    benchmark:
        f"{P1R}/benchmarks/collect_{{state}}.tsv"
    conda:
        "../../environment.yml"
    script:
        "scripts/collect.py"


rule p1_identify:
    input:
        data=f"{P1R}/data/sweep_slack.npz",
    output:
        kmpc=f"{P1R}/models/kmpc.json",
        nn=f"{P1R}/models/nn.json",
        table=f"{P1R}/tables/identification.csv",
        table_md=f"{P1R}/tables/identification.md",
    params:
        cfg={k: P1[k] for k in ("seed", "identification", "nn")},
    log:
        f"{P1R}/logs/identify.log",
    benchmark:
        f"{P1R}/benchmarks/identify.tsv"
    conda:
        "../../environment.yml"
    script:
        "scripts/identify.py"


rule p1_run:
    input:
        kmpc=rules.p1_identify.output.kmpc,
        nn=rules.p1_identify.output.nn,
    output:
        run=f"{P1R}/runs/{{experiment}}.npz",
        rrd=f"{P1R}/recordings/{{experiment}}.rrd",
    params:
        cfg=P1,
    log:
        f"{P1R}/logs/run_{{experiment}}.log",
    benchmark:
        f"{P1R}/benchmarks/run_{{experiment}}.tsv"
    conda:
        "../../environment.yml"
    script:
        "scripts/run.py"


rule p1_tables:
    input:
        runs=expand(f"{P1R}/runs/{{e}}.npz", e=P1_RUNS),
        kmpc=rules.p1_identify.output.kmpc,
        nn=rules.p1_identify.output.nn,
        data=f"{P1R}/data/sweep_slack.npz",
    output:
        [f"{P1R}/tables/{t}.{ext}" for t in P1_TABLES[1:-3] for ext in ("csv", "md")],
        analysis=f"{P1R}/runs/analysis.npz",
    params:
        cfg=P1,
    log:
        f"{P1R}/logs/tables.log",
    benchmark:
        f"{P1R}/benchmarks/tables.tsv"
    conda:
        "../../environment.yml"
    script:
        "scripts/tables.py"


rule p1_seeds:
    output:
        table=f"{P1R}/tables/seed_sweep.csv",
        table_md=f"{P1R}/tables/seed_sweep.md",
        summary=f"{P1R}/tables/seed_sweep_summary.csv",
        summary_md=f"{P1R}/tables/seed_sweep_summary.md",
    params:
        cfg=P1,
        extra_seeds=10,
    log:
        f"{P1R}/logs/seeds.log",
    benchmark:
        f"{P1R}/benchmarks/seeds.tsv"
    conda:
        "../../environment.yml"
    script:
        "scripts/seeds.py"


rule p1_ablation:
    input:
        runs=expand(f"{P1R}/runs/cosine_{{m}}.npz", m=["nn", "kmpc", "kmpc_first_input", "branch_oracle"]),
        kmpc=rules.p1_identify.output.kmpc,
        data=f"{P1R}/data/sweep_slack.npz",
    output:
        table=f"{P1R}/tables/ablation_excitation.csv",
        table_md=f"{P1R}/tables/ablation_excitation.md",
    params:
        cfg=P1,
    log:
        f"{P1R}/logs/ablation.log",
    benchmark:
        f"{P1R}/benchmarks/ablation.tsv"
    conda:
        "../../environment.yml"
    script:
        "scripts/ablation.py"


rule p1_figures:
    input:
        runs=expand(f"{P1R}/runs/{{e}}.npz", e=P1_RUNS),
        sweeps=expand(f"{P1R}/data/sweep_{{s}}.npz", s=["slack", "tight"]),
        analysis=rules.p1_tables.output.analysis,
    output:
        expand(f"{P1R}/figures/{{fig}}.{{ext}}", fig=P1_FIGURES, ext=["png", "pdf"]),
    params:
        cfg=P1,
    log:
        f"{P1R}/logs/figures.log",
    benchmark:
        f"{P1R}/benchmarks/figures.tsv"
    conda:
        "../../environment.yml"
    script:
        "scripts/figures.py"


rule p1_compare:
    input:
        published="papers/p1_kmpc/published.yaml",
        tables=[f"{P1R}/tables/{t}.csv" for t in P1_TABLES],
    output:
        comparison=f"{P1R}/comparison.csv",
        comparison_md=f"{P1R}/comparison.md",
        claims=f"{P1R}/claims.csv",
        claims_md=f"{P1R}/claims.md",
    log:
        f"{P1R}/logs/compare.log",
    benchmark:
        f"{P1R}/benchmarks/compare.tsv"
    conda:
        "../../environment.yml"
    script:
        "../../scripts/compare.py"
