# The method-by-plant study (papers/cross/README.md): each SISO method identified on each SISO plant by its
# own paper's recipe, run on the plant's own task and on the staircase. `all` runs each cell at its plant's
# config seed; the seed sweep (every cell at the study's ten seeds, its tables and claims) is built by
# `cross_sweep` with the declared variants, as the papers' sweeps hold their variants and readings,
# committed with the hash of its inputs (papers/cross/sweep.py) and read by the report.
import functools as _functools

import papers.cross.budgets as cross_budgets
import papers.cross.registry as cross
import papers.cross.sweep as cross_sweep
from papers.cross.configs import cell_configs, checked as _checked_variants, own_models, variant_cell_configs

CR = "results/cross"
CROSS_CFG = load_paper_config("papers/cross", parsed_overrides("cross", config.get("cross")))
CROSS_VARIANTS = _checked_variants(CROSS_CFG["variants"], CFG, CROSS_CFG)
CROSS_VARIANT_CELLS = [f"{v}/{c}" for v, spec in CROSS_VARIANTS.items() for c in spec["cells"]]
CROSS_CONFIG_SEEDS = {plant: CFG[paper]["seed"] for plant, paper in cross.PLANTS.items()}
# what a cell reads of the study's config: all but the variants (adding one reruns only its own cells) and the
# statistics over the cells (the sweep's tables read them)
# and the budget grid (a budget cell's rule sets its recipe's length)
CROSS_CELL_CFG = {k: v for k, v in CROSS_CFG.items()
                  if k not in ("variants", "statistics", "budgets", "budget_seeds")}
CROSS_BUDGET_CELLS = cross_budgets.budget_cells(CROSS_CFG["budgets"])
# a budget cell's (paper configs, study config): its recipe set to the budget (papers.cross.budgets.at_budget),
# computed once per cell for its two params
CROSS_AT_BUDGET = _functools.cache(lambda method, plant, budget: cross_budgets.at_budget(
    method, plant, cell_configs(method, plant, CFG), CROSS_CELL_CFG, int(budget)))
cross_sweep_hash = _functools.cache(lambda: cross_sweep.sweep_hash(CFG, CROSS_CFG))  # asked for when needed


rule cross_all:
    input:
        f"{CR}/method_by_plant.csv",
        expand(f"{CR}/figures/{{fig}}.{{ext}}", fig=cross.FIGURES, ext=["png", "pdf"]),
        expand(f"{CR}/recordings/{{cell}}.rrd", cell=cross.CELLS),


#: a paper's own trained models, which its method on its own plant reads at the plant's config seed instead
#: of training them again: p2's NARX network on p2's arm, p4's networks on its trunk
CROSS_OWN_MODELS = {
    "p2_fuzzy_pid@p2_tendon_arm": [rules.p2_identify.output.model],
    "p4_hybrid_pi@p4_trunk": P4_MODELS,
}


rule cross_cell:
    input:
        code=rule_code("papers/cross/scripts/cell.py"),
        models=lambda wc: own_models(f"{wc.method}@{wc.plant}", CROSS_OWN_MODELS),
    output:
        cell=f"{CR}/cells/{{method}}@{{plant}}.json",
        own=f"{CR}/runs/{{method}}@{{plant}}/own_task.npz",
        stairs=f"{CR}/runs/{{method}}@{{plant}}/staircase.npz",
        rrd=f"{CR}/recordings/{{method}}@{{plant}}.rrd",
    wildcard_constraints:
        method="|".join(cross.METHODS),
        plant="|".join(cross.PLANTS),
    params:
        paper_cfgs=lambda wc: cell_configs(wc.method, wc.plant, CFG),
        cross=CROSS_CELL_CFG,
        seeds=lambda wc: [CROSS_CONFIG_SEEDS[wc.plant]],  # the tables' seed (the sweep runs all ten)
    log:
        f"{CR}/logs/cell_{{method}}@{{plant}}.log",
    benchmark:
        f"{CR}/benchmarks/cell_{{method}}@{{plant}}.tsv"
    conda:
        "../../environment.yml"
    script:
        "scripts/cell.py"


rule cross_seed_cell:
    input:
        code=rule_code("papers/cross/scripts/cell.py"),
    output:
        cell=f"{CR}/seeds/{{method}}@{{plant}}.json",
    wildcard_constraints:
        method="|".join(cross.METHODS),
        plant="|".join(cross.PLANTS),
    params:
        paper_cfgs=lambda wc: cell_configs(wc.method, wc.plant, CFG),
        cross=CROSS_CELL_CFG,
        seeds=CROSS_CFG["seeds"],
    log:
        f"{CR}/logs/seeds_{{method}}@{{plant}}.log",
    benchmark:
        f"{CR}/benchmarks/seeds_{{method}}@{{plant}}.tsv"
    priority: 5  # ten seeds a job, the motor cells 25-45 s: started early, they do not end the sweep alone
    conda:
        "../../environment.yml"
    script:
        "scripts/cell.py"


rule cross_seed_tables:
    input:
        cells=expand(f"{CR}/seeds/{{cell}}.json", cell=cross.CELLS),
        variant_cells=expand(f"{CR}/variants/{{vc}}.json", vc=CROSS_VARIANT_CELLS),
        claims="papers/cross/published.yaml",
        code=rule_code("papers/cross/scripts/seed_tables.py"),
    output:
        **{t: f"{CR}/{t}.csv" for t in cross_sweep.SEED_TABLES},
        **{f"{t}_md": f"{CR}/{t}.md" for t in cross_sweep.SEED_TABLES},
    params:
        config_seeds=CROSS_CONFIG_SEEDS,
        seeds=CROSS_CFG["seeds"],
        statistics=CROSS_CFG["statistics"],
        variant_cells=CROSS_VARIANT_CELLS,
        inputs_hash=lambda wildcards: cross_sweep_hash(),
        refresh=cross_sweep.REFRESH_COMMAND,
    log:
        f"{CR}/logs/seed_tables.log",
    benchmark:
        f"{CR}/benchmarks/seed_tables.tsv"
    conda:
        "../../environment.yml"
    script:
        "scripts/seed_tables.py"


rule cross_budget_cell:
    input:
        code=rule_code("papers/cross/scripts/cell.py"),
    output:
        cell=f"{CR}/budgets/{{budget}}/{{method}}@{{plant}}.json",
    wildcard_constraints:
        budget=r"\d+",
        method="|".join(cross.METHODS),
        plant="|".join(cross.PLANTS),
    params:
        paper_cfgs=lambda wc: CROSS_AT_BUDGET(wc.method, wc.plant, wc.budget)[0],
        cross=lambda wc: CROSS_AT_BUDGET(wc.method, wc.plant, wc.budget)[1],
        seeds=lambda wc: CROSS_CFG["budget_seeds"][cross.family_of(wc.plant)],
    log:
        f"{CR}/logs/budget_{{budget}}_{{method}}@{{plant}}.log",
    benchmark:
        f"{CR}/benchmarks/budget_{{budget}}_{{method}}@{{plant}}.tsv"
    conda:
        "../../environment.yml"
    script:
        "scripts/cell.py"


rule cross_budget_tables:
    input:
        cells=expand(f"{CR}/budgets/{{bc}}.json", bc=CROSS_BUDGET_CELLS),
        rest=expand(f"{CR}/seeds/do_nothing@{{plant}}.json",  # the normaliser, on the same draws
                    plant=[p for family in CROSS_CFG["budgets"] for p in cross.FAMILIES[family]["plants"]]),
        code=rule_code("papers/cross/scripts/budget_tables.py"),
    output:
        table=f"{CR}/{cross_sweep.BUDGET_TABLE}.csv",
        table_md=f"{CR}/{cross_sweep.BUDGET_TABLE}.md",
        **{f"figure_{family}": f"{CR}/{stem}.png" for family, stem in cross_sweep.BUDGET_FIGURES.items()},
        **{f"figure_{family}_pdf": f"{CR}/{stem}.pdf" for family, stem in cross_sweep.BUDGET_FIGURES.items()},
    params:
        budget_cells=CROSS_BUDGET_CELLS,
        budgets=CROSS_CFG["budgets"],
        seeds=CROSS_CFG["budget_seeds"],
        statistics=CROSS_CFG["statistics"],
        inputs_hash=lambda wildcards: cross_sweep_hash(),
        refresh=cross_sweep.REFRESH_COMMAND,
    log:
        f"{CR}/logs/budget_tables.log",
    benchmark:
        f"{CR}/benchmarks/budget_tables.tsv"
    conda:
        "../../environment.yml"
    script:
        "scripts/budget_tables.py"


rule cross_sweep:
    input:
        rules.cross_seed_tables.output,
        rules.cross_budget_tables.output,


rule cross_variant_cell:
    input:
        code=rule_code("papers/cross/scripts/cell.py"),
        models=lambda wc: own_models(f"{wc.method}@{wc.plant}", CROSS_OWN_MODELS, CROSS_VARIANTS[wc.variant]),
    output:
        cell=f"{CR}/variants/{{variant}}/{{method}}@{{plant}}.json",
    wildcard_constraints:
        variant="|".join(CROSS_VARIANTS),
        method="|".join(cross.METHODS),
        plant="|".join(cross.PLANTS),
    params:
        paper_cfgs=lambda wc: variant_cell_configs(CROSS_VARIANTS[wc.variant], wc.method, wc.plant, CFG, CROSS_CFG)[0],
        cross=lambda wc: variant_cell_configs(CROSS_VARIANTS[wc.variant], wc.method, wc.plant, CFG, CROSS_CELL_CFG)[1],
        seeds=lambda wc: [CROSS_CONFIG_SEEDS[wc.plant]],  # the config seed, as the papers' variants
    log:
        f"{CR}/logs/variant_{{variant}}_{{method}}@{{plant}}.log",
    benchmark:
        f"{CR}/benchmarks/variant_{{variant}}_{{method}}@{{plant}}.tsv"
    conda:
        "../../environment.yml"
    script:
        "scripts/cell.py"


rule cross_tables:
    input:
        cells=expand(f"{CR}/cells/{{cell}}.json", cell=cross.CELLS),
        published=[f"papers/{p}/published.yaml" for p in sorted(set(cross.PLANTS.values()))],
        claims="papers/cross/published.yaml",
        code=rule_code("papers/cross/scripts/tables.py"),
    output:
        table=f"{CR}/method_by_plant.csv",
        table_md=f"{CR}/method_by_plant.md",
    params:
        papers=sorted(set(cross.PLANTS.values())),
        config_seeds=CROSS_CONFIG_SEEDS,
    log:
        f"{CR}/logs/tables.log",
    benchmark:
        f"{CR}/benchmarks/tables.tsv"
    conda:
        "../../environment.yml"
    script:
        "scripts/tables.py"


rule cross_figures:
    input:
        own=lambda wc: expand(f"{CR}/runs/{{cell}}/own_task.npz", cell=cross.figure_cells(wc.fig)),
        stairs=lambda wc: expand(f"{CR}/runs/{{cell}}/staircase.npz", cell=cross.figure_cells(wc.fig)),
        code=rule_code("papers/cross/scripts/figures.py"),
    output:
        png=f"{CR}/figures/{{fig}}.png",
        pdf=f"{CR}/figures/{{fig}}.pdf",
    wildcard_constraints:
        fig="|".join(cross.FIGURES),
    params:
        cells=lambda wc: cross.figure_cells(wc.fig),
        caption=lambda wc: cross.FIGURES[wc.fig],
    log:
        f"{CR}/logs/figure_{{fig}}.log",
    benchmark:
        f"{CR}/benchmarks/figure_{{fig}}.tsv"
    conda:
        "../../environment.yml"
    script:
        "scripts/figures.py"
