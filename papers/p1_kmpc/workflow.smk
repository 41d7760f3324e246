# Paper 1 (slack-wire continuum manipulator, Legendre K-MPC):
# collect -> identify -> runs, analysis -> tables, figures; seed rows -> seed tables; all -> compare.
# Runs, tables and figures are named once, in papers/p1_kmpc/registry.py.

from papers.p1_kmpc import registry as p1

P1 = CFG["p1_kmpc"]
P1R = "results/p1_kmpc"
FIGURES["p1_kmpc"] = [f"{P1R}/figures/{fig}.png" for fig in p1.FIGURES]
P1_TABLE_FILES = {  # rule -> the CSV and Markdown files of its tables
    writer: [f"{P1R}/tables/{t}.{ext}" for t in p1.tables_of(writer) for ext in ("csv", "md")]
    for writer in ("identify", "tables", "ablation")
}


rule p1_all:
    input:
        expand(f"{P1R}/figures/{{fig}}.{{ext}}", fig=p1.FIGURES, ext=["png", "pdf"]),
        expand(f"{P1R}/tables/{{t}}.{{ext}}", t=main_tables(p1.TABLES), ext=["csv", "md"]),
        expand(f"{P1R}/recordings/{{r}}.rrd", r=p1.RECORDINGS),
        f"{P1R}/comparison.csv",
        f"{P1R}/claims.csv",


rule p1_collect:
    input:
        code=rule_code("papers/p1_kmpc/scripts/collect.py"),
    output:
        data=f"{P1R}/data/sweep_{{state}}.npz",
    wildcard_constraints:
        state="tight|slack",
    params:
        **config_params(sections(P1, "seed", "plant", "identification")),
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
        code=rule_code("papers/p1_kmpc/scripts/identify.py"),
    output:
        kmpc=f"{P1R}/models/kmpc.json",
        nn=f"{P1R}/models/nn.json",
        tables=P1_TABLE_FILES["identify"],
    params:
        **config_params(sections(P1, "seed", "identification", "nn")),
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
        unpack(lambda wc: {m: f"{P1R}/models/{m}.json" for m in p1.RUNS[wc.experiment].models}),
        code=rule_code("papers/p1_kmpc/scripts/run.py"),
    output:
        run=f"{P1R}/runs/{{experiment}}.npz",
        rrd=f"{P1R}/recordings/{{experiment}}.rrd",
    wildcard_constraints:
        experiment="|".join(p1.RUNS),
    params:
        # each run its own sections: a change to a section no run of an experiment reads reruns none of its runs
        **config_params(sections(P1, *dict.fromkeys(s for run in p1.RUNS.values() for s in run.sections)),
                        lambda wc: sections(P1, *p1.RUNS[wc.experiment].sections)),
    log:
        f"{P1R}/logs/run_{{experiment}}.log",
    benchmark:
        f"{P1R}/benchmarks/run_{{experiment}}.tsv"
    conda:
        "../../environment.yml"
    script:
        "scripts/run.py"


rule p1_analysis:
    input:
        kmpc=rules.p1_identify.output.kmpc,
        nn=rules.p1_identify.output.nn,
        data=f"{P1R}/data/sweep_slack.npz",
        code=rule_code("papers/p1_kmpc/scripts/analysis.py"),
    output:
        analysis=f"{P1R}/runs/analysis.npz",
    params:
        **config_params(sections(P1, "plant", "method1", "mpc", "verification", "cosine")),
    log:
        f"{P1R}/logs/analysis.log",
    benchmark:
        f"{P1R}/benchmarks/analysis.tsv"
    conda:
        "../../environment.yml"
    script:
        "scripts/analysis.py"


rule p1_tables:
    input:
        runs=expand(f"{P1R}/runs/{{e}}.npz", e=p1.RUNS),
        analysis=rules.p1_analysis.output.analysis,
        code=rule_code("papers/p1_kmpc/scripts/tables.py"),
    output:
        P1_TABLE_FILES["tables"],
    params:
        **config_params(sections(P1, "plant", "method1")),
    log:
        f"{P1R}/logs/tables.log",
    benchmark:
        f"{P1R}/benchmarks/tables.tsv"
    conda:
        "../../environment.yml"
    script:
        "scripts/tables.py"


rule p1_seeds:
    input:
        rows=[f"{P1R}/runs/seeds/seed_{s}.json" for s in p1.SWEEP_SEEDS],
        published="papers/p1_kmpc/published.yaml",
        code=rule_code("scripts/seeds.py"),
    output:
        table=f"{P1R}/tables/seed_sweep.csv",
        table_md=f"{P1R}/tables/seed_sweep.md",
        summary=f"{P1R}/tables/seed_summary.csv",
        summary_md=f"{P1R}/tables/seed_summary.md",
    params:
        titles={"table": p1.TABLES["seed_sweep"].title, "summary": p1.TABLES["seed_summary"].title},
    log:
        f"{P1R}/logs/seeds.log",
    benchmark:
        f"{P1R}/benchmarks/seeds.tsv"
    conda:
        "../../environment.yml"
    script:
        "../../scripts/seeds.py"


rule p1_ablation:
    input:
        runs=expand(f"{P1R}/runs/cosine_{{m}}.npz", m=["nn", "kmpc", "kmpc_first_input", "branch_oracle"]),
        kmpc=rules.p1_identify.output.kmpc,
        data=f"{P1R}/data/sweep_slack.npz",
        code=rule_code("papers/p1_kmpc/scripts/ablation.py"),
    output:
        P1_TABLE_FILES["ablation"],
    params:
        **config_params(sections(P1, "seed", "plant", "method1", "identification", "nn", "mpc", "verification",
                                 "cosine", "excitation_ablation")),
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
        runs=expand(f"{P1R}/runs/{{e}}.npz", e=p1.RUNS),
        sweeps=expand(f"{P1R}/data/sweep_{{s}}.npz", s=["slack", "tight"]),
        analysis=rules.p1_analysis.output.analysis,
        published="papers/p1_kmpc/published.yaml",
        code=rule_code("papers/p1_kmpc/scripts/figures.py"),
    output:
        png=[report(f"{P1R}/figures/{fig}.png", caption="../../report/figure.rst", category="p1_kmpc",
                    labels={"figure": fig, "caption": caption}) for fig, caption in p1.FIGURES.items()],
        pdf=[f"{P1R}/figures/{fig}.pdf" for fig in p1.FIGURES],
    params:
        **config_params(sections(P1, "plant", "method1", "verification", "targets")),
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
        tables=[f"{P1R}/tables/{t}.csv" for t in main_tables(p1.TABLES)],
        code=rule_code("scripts/compare.py"),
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
