# Paper 2 (tendon arm, NARX + fuzzy PID): collect -> identify -> control runs -> tables, figures -> compare.
# Runs, tables and figures are named once, in papers/p2_narx_fuzzy/registry.py.

from papers.p2_narx_fuzzy import registry as p2

P2 = CFG["p2_narx_fuzzy"]
P2R = "results/p2_narx_fuzzy"
FIGURES["p2_narx_fuzzy"] = [f"{P2R}/figures/{fig}.png" for fig in p2.FIGURES]


rule p2_all:
    input:
        expand(f"{P2R}/figures/{{fig}}.{{ext}}", fig=p2.FIGURES, ext=["png", "pdf"]),
        expand(f"{P2R}/tables/{{t}}.{{ext}}", t=main_tables(p2.TABLES), ext=["csv", "md"]),
        expand(f"{P2R}/recordings/{{r}}.rrd", r=p2.RECORDINGS),
        f"{P2R}/comparison.csv",
        f"{P2R}/claims.csv",


rule p2_collect:
    input:
        code=rule_code("papers/p2_narx_fuzzy/scripts/collect.py"),
    output:
        data=f"{P2R}/data/{{record}}.npz",
    wildcard_constraints:
        record="training|validation|test",
    params:
        **config_params(sections(P2, "seed", "plant", "excitation")),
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
        test=f"{P2R}/data/test.npz",
        code=rule_code("papers/p2_narx_fuzzy/scripts/identify.py"),
    output:
        model=f"{P2R}/models/narx.json",
        estimates=f"{P2R}/runs/narx_estimates.npz",
        fit=f"{P2R}/tables/narx_fit.csv",
        fit_md=f"{P2R}/tables/narx_fit.md",
        table2=f"{P2R}/tables/table2_narx_structure.csv",
        table2_md=f"{P2R}/tables/table2_narx_structure.md",
    params:
        **config_params(sections(P2, "seed", "plant", "narx")),
    log:
        f"{P2R}/logs/identify.log",
    benchmark:
        f"{P2R}/benchmarks/identify.tsv"
    conda:
        "../../environment.yml"
    script:
        "scripts/identify.py"


rule p2_narx_ablation:
    input:
        training=f"{P2R}/data/training.npz",
        validation=f"{P2R}/data/validation.npz",
        test=f"{P2R}/data/test.npz",
        code=rule_code("papers/p2_narx_fuzzy/scripts/narx_ablation.py"),
    output:
        row=f"{P2R}/runs/narx_ablation_{{variant}}.json",
    wildcard_constraints:
        variant="|".join(p2.NARX_ABLATIONS),
    params:
        **config_params(sections(P2, "seed", "plant", "narx")),
    log:
        f"{P2R}/logs/narx_ablation_{{variant}}.log",
    benchmark:
        f"{P2R}/benchmarks/narx_ablation_{{variant}}.tsv"
    conda:
        "../../environment.yml"
    script:
        "scripts/narx_ablation.py"


rule p2_seeds:
    input:
        rows=[f"{P2R}/runs/seeds/seed_{s}.json" for s in p2.SWEEP_SEEDS],
        published="papers/p2_narx_fuzzy/published.yaml",
        code=rule_code("scripts/seeds.py"),
    output:
        table=f"{P2R}/tables/seed_sweep.csv",
        table_md=f"{P2R}/tables/seed_sweep.md",
        summary=f"{P2R}/tables/seed_summary.csv",
        summary_md=f"{P2R}/tables/seed_summary.md",
    params:
        titles={"table": p2.TABLES["seed_sweep"], "summary": p2.TABLES["seed_summary"]},
    log:
        f"{P2R}/logs/seeds.log",
    benchmark:
        f"{P2R}/benchmarks/seeds.tsv"
    conda:
        "../../environment.yml"
    script:
        "../../scripts/seeds.py"


rule p2_control:
    input:
        model=rules.p2_identify.output.model,
        code=rule_code("papers/p2_narx_fuzzy/scripts/control.py"),
    output:
        run=f"{P2R}/runs/control_{{plant}}_{{target}}_{{gains}}.npz",
        rrd=f"{P2R}/recordings/control_{{plant}}_{{target}}_{{gains}}.rrd",
    wildcard_constraints:
        plant="|".join(p2.PLANTS),
        target="|".join(p2.TARGETS),
        gains="|".join((*p2.GAINS, *p2.GAIN_ABLATIONS)),
    params:
        **config_params(sections(P2, "seed", "plant", "excitation", "narx", "control")),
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
        runs=expand(f"{P2R}/runs/{{r}}.npz", r=p2.RUNS),
        training=f"{P2R}/data/training.npz",
        model=rules.p2_identify.output.model,
        fit=rules.p2_identify.output.fit,
        ablations=[f"{P2R}/runs/narx_ablation_{v}.json" for v in p2.NARX_ABLATIONS],
        code=rule_code("papers/p2_narx_fuzzy/scripts/tables.py"),
    output:
        table=f"{P2R}/tables/control_response.csv",
        table_md=f"{P2R}/tables/control_response.md",
        gains=f"{P2R}/tables/ultimate_gain.csv",
        gains_md=f"{P2R}/tables/ultimate_gain.md",
        targets=f"{P2R}/tables/targets.csv",
        targets_md=f"{P2R}/tables/targets.md",
        far_approach=f"{P2R}/tables/far_approach.csv",
        far_approach_md=f"{P2R}/tables/far_approach.md",
        ablation=f"{P2R}/tables/ablation_narx.csv",
        ablation_md=f"{P2R}/tables/ablation_narx.md",
    params:
        **config_params(sections(P2, "seed", "plant", "excitation", "narx", "control")),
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
        runs=expand(f"{P2R}/runs/{{r}}.npz", r=p2.RUNS),
        code=rule_code("papers/p2_narx_fuzzy/scripts/figures.py"),
    output:
        png=[report(f"{P2R}/figures/{fig}.png", caption="../../report/figure.rst", category="p2_narx_fuzzy",
                    labels={"figure": fig, "caption": caption}) for fig, caption in p2.FIGURES.items()],
        pdf=[f"{P2R}/figures/{fig}.pdf" for fig in p2.FIGURES],
    params:
        **config_params(sections(P2, "plant", "control")),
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
        tables=[f"{P2R}/tables/{t}.csv" for t in main_tables(p2.TABLES)],
        code=rule_code("scripts/compare.py"),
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
