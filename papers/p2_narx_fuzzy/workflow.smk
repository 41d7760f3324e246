# Paper 2 (tendon arm, NARX + fuzzy PID): collect -> identify -> control runs -> tables, figures -> compare.

P2 = CFG["p2_narx_fuzzy"]
P2R = "results/p2_narx_fuzzy"
P2_RUNS = [f"control_{p}_{t}_{g}" for p in ("narx", "arm") for t in ("near", "far") for g in ("fuzzy", "fixed")]
P2_FIGURES = [
    "fig04_excitation",
    "fig05_workspace",
    "fig10_narx_x",
    "fig11_narx_y",
    "fig12_narx_z",
    "fig13_control_near",
    "fig14_control_far",
]
P2_TABLES = ["table2_narx_structure", "narx_fit", "control_response"]
FIGURES["p2_narx_fuzzy"] = [f"{P2R}/figures/{fig}.png" for fig in P2_FIGURES]


wildcard_constraints:
    record="training|validation",
    plant="narx|arm",
    target="near|far",
    gains="fuzzy|fixed",


rule p2_all:
    input:
        expand(f"{P2R}/figures/{{fig}}.{{ext}}", fig=P2_FIGURES, ext=["png", "pdf"]),
        expand(f"{P2R}/tables/{{t}}.{{ext}}", t=P2_TABLES, ext=["csv", "md"]),
        expand(f"{P2R}/recordings/{{r}}.rrd", r=P2_RUNS),
        f"{P2R}/comparison.csv",
        f"{P2R}/claims.csv",


rule p2_collect:
    output:
        data=f"{P2R}/data/{{record}}.npz",
    params:
        cfg={k: P2[k] for k in ("seed", "plant", "excitation")},
    log:
        f"{P2R}/logs/collect_{{record}}.log",
    benchmark:
        f"{P2R}/benchmarks/collect_{{record}}.tsv"
    conda:
        "../../environment.yml"
    script:
        "scripts/collect.py"


rule p2_identify:
    input:
        training=f"{P2R}/data/training.npz",
        validation=f"{P2R}/data/validation.npz",
    output:
        model=f"{P2R}/models/narx.json",
        estimates=f"{P2R}/runs/narx_estimates.npz",
        fit=f"{P2R}/tables/narx_fit.csv",
        fit_md=f"{P2R}/tables/narx_fit.md",
        table2=f"{P2R}/tables/table2_narx_structure.csv",
        table2_md=f"{P2R}/tables/table2_narx_structure.md",
    params:
        cfg={k: P2[k] for k in ("seed", "plant", "narx")},
    log:
        f"{P2R}/logs/identify.log",
    benchmark:
        f"{P2R}/benchmarks/identify.tsv"
    conda:
        "../../environment.yml"
    script:
        "scripts/identify.py"


rule p2_control:
    input:
        model=rules.p2_identify.output.model,
    output:
        run=f"{P2R}/runs/control_{{plant}}_{{target}}_{{gains}}.npz",
        rrd=f"{P2R}/recordings/control_{{plant}}_{{target}}_{{gains}}.rrd",
    params:
        cfg=P2,
    log:
        f"{P2R}/logs/control_{{plant}}_{{target}}_{{gains}}.log",
    benchmark:
        f"{P2R}/benchmarks/control_{{plant}}_{{target}}_{{gains}}.tsv"
    conda:
        "../../environment.yml"
    script:
        "scripts/control.py"


rule p2_tables:
    input:
        runs=expand(f"{P2R}/runs/{{r}}.npz", r=P2_RUNS),
    output:
        table=f"{P2R}/tables/control_response.csv",
        table_md=f"{P2R}/tables/control_response.md",
    params:
        cfg=P2,
    log:
        f"{P2R}/logs/tables.log",
    benchmark:
        f"{P2R}/benchmarks/tables.tsv"
    conda:
        "../../environment.yml"
    script:
        "scripts/tables.py"


rule p2_figures:
    input:
        training=f"{P2R}/data/training.npz",
        estimates=rules.p2_identify.output.estimates,
        runs=expand(f"{P2R}/runs/{{r}}.npz", r=P2_RUNS),
    output:
        expand(f"{P2R}/figures/{{fig}}.{{ext}}", fig=P2_FIGURES, ext=["png", "pdf"]),
    params:
        cfg=P2,
    log:
        f"{P2R}/logs/figures.log",
    benchmark:
        f"{P2R}/benchmarks/figures.tsv"
    conda:
        "../../environment.yml"
    script:
        "scripts/figures.py"


rule p2_compare:
    input:
        published="papers/p2_narx_fuzzy/published.yaml",
        tables=[f"{P2R}/tables/{t}.csv" for t in P2_TABLES],
    output:
        comparison=f"{P2R}/comparison.csv",
        comparison_md=f"{P2R}/comparison.md",
        claims=f"{P2R}/claims.csv",
        claims_md=f"{P2R}/claims.md",
    log:
        f"{P2R}/logs/compare.log",
    benchmark:
        f"{P2R}/benchmarks/compare.tsv"
    conda:
        "../../environment.yml"
    script:
        "../../scripts/compare.py"
