"""results/REPORT.md: every paper's verdict summary, claims, comparison rows and figure links."""

from __future__ import annotations

from pathlib import Path

from common.compare import summary
from common.robustness import committed_hash
from common.tables import markdown_table, read_table


def _held(claim: dict) -> str:
    """A claim's cell at the config seed: True / False, 'unresolved' (its margin inside the claim's
    resolution) or with 'identical runs' (a tie), from claims.csv's ``resolved`` column."""
    status = claim.get("resolved", "resolved")
    if status == "unresolved":
        return "unresolved"
    return f"{claim['holds']}, identical runs" if status == "tie" else claim["holds"]


def _read_if(path: Path) -> list[dict]:
    return read_table(path) if path.exists() else []


def _over_seeds(robustness: dict | None) -> list[str]:
    """A claim over the seeds: the verdict from its margin's median interval, k of n seeds with the exact
    interval and the seeds without numbers, the margin's median and interval, and its robustness
    verdict (``common.robustness.claim_rows``)."""
    if robustness is None:
        return ["not swept", "", "", "not swept"]
    return [robustness["over_seeds"], robustness["held_at_seeds"], robustness["seed_margin"],
            robustness["robustness"]]  # fmt: skip


def sweep_status(md: Path, today: str, refresh: str, sweep: str = "Seed, robustness and readings sweep",
                 columns: str = "the over-seeds, robustness and readings columns") -> str:  # fmt: skip
    """Whether a committed sweep was computed from today's inputs: the hash its Markdown table ``md``
    carries against ``today``'s (``robustness_registry.sweep_hash``, ``papers.cross.sweep.sweep_hash``)."""
    committed = committed_hash(md.read_text()) if md.exists() else None
    if committed == today:
        return f"{sweep}: computed from today's code, config and seeds (inputs hash `{today[:12]}`)."
    was = f"from inputs `{committed[:12]}`" if committed else "not yet"
    return (f"{sweep}: **stale**, computed {was}, today's are `{today[:12]}`; {columns} below are not "
            f"today's: run `{refresh}`.")  # fmt: skip


def figure_links(results_dir: Path, figures: list[str]) -> list[str]:
    """A section's line linking its figures (PNG paths), relative to results/, and a blank line; none
    without figures."""
    if not figures:
        return []
    links = [f"[{Path(f).stem}]({Path(f).relative_to(results_dir.parent)})" for f in figures]
    return ["Figures: " + ", ".join(links), ""]


def consistency_lines(name: str, consistency: dict) -> list[str]:
    """The consistency analysis' sentence (``common.consistency``), none where the paper has none."""
    if not consistency:
        return []
    counts = consistency[("samples", "run, with a run diverged or failed, consistent")]
    return [f"Consistency analysis ([{name}/consistency.md]({name}/consistency.md)): the declared "
            f"assumptions drawn jointly, {counts['all_samples']}; consistent plants: "
            f"{counts['consistent_band']} with every calibration row within the same-order band, "
            f"{counts['consistent_closest']} nearest the calibration rows. *Consistent plants*: how often a "
            "claim holds on the nearest ones, k of n with the exact 95 % interval; a held-out row's "
            "*consistent plant reproduces* says whether any consistent plant reproduces it (no: the miss is "
            "the method's or the reading's, not the plant's).", ""]  # fmt: skip


def paper_section(name: str, title: str, results_dir: Path, readme: str, figures: list[str],
                  sweep_hash: str, sweep_refresh: str) -> str:  # fmt: skip
    rows = read_table(results_dir / "comparison.csv")
    consistency = {(r["part"], r["item"]): r for r in _read_if(results_dir / "consistency.csv")}
    counts = summary(rows)
    checks = sum(counts.values())
    lines = [f'<a id="{name}"></a>', "", f"## {name}: {title}", ""]
    lines.append(
        f"{checks} published numbers checked: **{counts['reproduced']} reproduced**, "
        f"{counts['same order']} same order, {counts['deviates']} deviate. "
        f"Why each row that is not reproduced differs: [{readme}]({readme})."
    )
    lines += ["", sweep_status(results_dir / "robustness_claims.md", sweep_hash, sweep_refresh), ""]
    lines += consistency_lines(name, consistency)
    claims_path = results_dir / "claims.csv"
    readings = _read_if(results_dir / "readings.csv")
    if claims_path.exists():
        claims = read_table(claims_path)
        held = sum(c["holds"] == "True" for c in claims)
        unresolved = sum(c.get("resolved") == "unresolved" for c in claims)
        robustness = {r["row"]: r for r in _read_if(results_dir / "robustness_claims.csv")}
        swept = "" if robustness else " (robustness: not swept yet)"
        inside = f", {unresolved} unresolved (a margin inside the claim's resolution)" if unresolved else ""
        lines += [f"Claims: {held} of {len(claims)} hold{inside}{swept}. *Over seeds*: the verdict from the "
                  "claim's "
                  "margin (positive where it holds) over the seed sweep, its median and distribution-free "
                  "95 % interval (a seed where a run it reads diverged or failed counts as minus infinity); "
                  "*held at*: k of n seeds with the exact 95 % interval.", ""]  # fmt: skip
        on_consistent = ["consistent plants"] if consistency else []
        lines.append(
            markdown_table(
                ["claim", "holds", "over seeds", "held at", "margin over seeds", "robustness", *on_consistent,
                 "text"],
                [[c["id"], _held(c), *_over_seeds(robustness.get(c["id"])),
                  *([consistency[("claim", c["id"])]["consistent_closest"]] if consistency else []),
                  c["text"]] for c in claims],
            )
        )  # fmt: skip
    if readings:
        lines += ["Every claim and check row under each declared reading (config seed), with the paper's "
                  f"words each rests on: [{name}/readings.md]({name}/readings.md).", ""]  # fmt: skip
    discriminates = {r["row"]: r["discriminates"] for r in readings}
    cols = ["id", "published", "reproduced", "unit", "deviation", "verdict"]
    judged = [r for r in rows if not r["verdict"].startswith("setting")]
    lines.append(
        "*Discriminates*: whether any declared reading or assumption variant changes the row's "
        "verdict; *no* marks a row that does not tell the readings apart (it may test a setting, "
        "not the method); blank: the seed row does not carry it.\n"
    )
    def reproducible(row_id: str) -> list[str]:  # the consistency column, where the paper has the analysis
        if not consistency:
            return []
        held = consistency.get(("held-out row", row_id))
        return [held["any_consistent_reproduces"] if held else "calibrates"]

    cells = [[*(r[c] for c in cols), discriminates.get(r["id"], ""), *reproducible(r["id"]),
              r.get("note", "")] for r in judged]  # fmt: skip
    extra = ["consistent plant reproduces"] if consistency else []
    lines.append(markdown_table([*cols, "discriminates", *extra, "note"], cells))
    n_settings = len(rows) - len(judged)
    lines += [f"The {n_settings} settings the paper states and we use as given are listed in "
              f"[{name}/comparison.md]({name}/comparison.md).", ""]  # fmt: skip
    lines += figure_links(results_dir, figures)
    return "\n".join(lines)


#: the metrics the report's cross-study table shows for each plant: its own paper's headline number and the
#: staircase's mean error
CROSS_HEADLINES = {
    "p1_slack_wire": ("mean_abs_error_rad", "stairs_mean_abs_error_pct"),
    "p3_dc_motor": ("rmse_rpm", "stairs_mean_abs_error_pct"),
    "p2_tendon_arm": ("settling_iterations", "stairs_tip_error_mean_mm"),
    "p4_trunk": ("tip_error_mean_mm", "stairs_tip_error_mean_mm"),
}


def cross_section(results_dir: Path, readme: str, figures: list[str], sweep_hash: str,
                  sweep_refresh: str) -> str:  # fmt: skip
    """The method-by-plant study: each claim over the seeds, stated with its margin (the committed seed
    sweep, with whether it is today's), then each cell's headline number on its plant's own task and on
    the staircase, at the config seed and over the seeds."""
    claims = read_table(results_dir / "claims.csv")
    rows = read_table(results_dir / "method_by_plant.csv")
    over = {(r["plant"], r["method"], r["metric"]): r for r in _read_if(results_dir / "seed_summary.csv")}
    status = sweep_status(results_dir / "claims.md", sweep_hash, sweep_refresh, "Seed sweep",
                          "the claims' verdicts and the over-seeds column")  # fmt: skip
    lines = ["## Method by plant: each method on each plant of its family", "",
             "Each method identified on the other plant of its family (SISO: p1's slack wire and p3's motor; "
             "task space: p2's arm and p4's trunk) by its own paper's recipe (scaled to that plant's input "
             "range) and run on that plant's own task and on the family's staircase, over the study's seeds. "
             f"How a method is wired to a plant, the assumptions and the findings: [{readme}]({readme}).", "",
             status, "",
             "What generalises: each claim's verdict from its margin over the seeds (positive where it "
             "holds; median and distribution-free 95 % interval), held at k of n seeds (exact 95 % "
             "interval), and the verdict after Holm's adjustment of the margins' sign tests over all the "
             f"study's {len(claims)} claims (family-wise 5 %):", ""]  # fmt: skip
    for c in claims:
        holm = f"after Holm: {c['over_seeds_holm']}, p {float(c['holm_p']):.3g}"
        lines.append(f"- **{c['over_seeds']}** (held at {c['held_at_seeds']}; margin {c['seed_margin']}; "
                     f"{holm}): {c['text']}")  # fmt: skip
    lines += [
        "",
        "Each cell's headline number at its plant's config seed, its median [distribution-free 95 % "
        "interval] over the seeds, and the plant's paper's number where the cell is that paper's method on "
        "its own rig:",
        "",
    ]
    cells = []
    for r in rows:
        if r["metric"] in (*CROSS_HEADLINES.get(r["plant"], ()), "(not applicable)"):
            s = over.get((r["plant"], r["method"], r["metric"]))
            seeds = f"median {s['seed_median']} [{s['median_ci_low']}, {s['median_ci_high']}]" if s else ""
            own = r["own_paper_on_own_rig"]
            note = s["note"] if s else r["note"]  # the sweep's names each failure's seeds
            cells.append([r["plant"], r["method"], r["metric"], r["value"], seeds, own, note])
    header = ["plant", "method", "metric", "config seed", "over seeds", "own paper, own rig", "note"]
    lines += [
        markdown_table(header, cells),
        "Every metric: [cross/method_by_plant.md](cross/method_by_plant.md) (config seed), "
        "[cross/seed_summary.md](cross/seed_summary.md) (over the seeds).",
        "",
    ]
    lines += family_lines(results_dir)
    lines += figure_links(results_dir, figures)
    return "\n".join(lines)


def family_lines(results_dir: Path) -> list[str]:
    """Each family's methods over all its plants and seeds: the interquartile mean of the staircase error
    normalised by doing nothing, with its stratified bootstrap interval (the committed sweep's
    ``family_scores``)."""
    rows = _read_if(results_dir / "family_scores.csv")
    if not rows:
        return []
    cells = [[r["family"], r["method"], r["iqm_failed_as_do_nothing"],
              f"[{r['iqm_failed_as_do_nothing_ci95_low']}, {r['iqm_failed_as_do_nothing_ci95_high']}]",
              r["iqm_failed_as_worst"], f"{r['failed_runs']} of {r['runs']}"] for r in rows]  # fmt: skip
    header = ["family", "method", "IQM (failed run = rest)", "95 % interval", "IQM (failed run = worst)",
              "failed runs"]  # fmt: skip
    return ["Each family's methods over its plants and seeds: interquartile mean of the staircase error over "
            "the do-nothing baseline's on the same draw (0 perfect, 1 no better than rest; stratified "
            "bootstrap interval):", "", markdown_table(header, cells),
            "Pairs of methods: [cross/improvement.md](cross/improvement.md) (probability of improvement). "
            "Each method's score against its identification budget, over a grid from the family's smallest "
            "paper's budget to its largest: [cross/budget_curve.md](cross/budget_curve.md) and its figures "
            "[budget_curve_siso](cross/figures/budget_curve_siso.png) and "
            "[budget_curve_task_space](cross/figures/budget_curve_task_space.png).", ""]  # fmt: skip


#: the README carries the report's verdict table between these two lines (tests/test_readme.py compares them)
VERDICTS_BEGIN, VERDICTS_END = "<!-- verdicts: generated in results/REPORT.md -->", "<!-- end of verdicts -->"


def _claims_over_seeds(results_dir: Path) -> str:
    """How many claims hold, fail or are not resolved over the seed sweep (the committed
    robustness_claims.csv), 'not swept' without it."""
    rows = _read_if(results_dir / "robustness_claims.csv")
    if not rows:
        return "not swept"
    held = sum(r["over_seeds"] == "holds" for r in rows)
    failed = sum(r["over_seeds"] == "fails" for r in rows)
    return f"{held} hold, {failed} fail, {len(rows) - held - failed} not resolved"


def _claims_on_consistent_plants(results_dir: Path) -> str:
    """How many claims hold on at least half of the consistent plants (the nearest tenth of the consistency
    samples), 'not analysed' where the paper has no consistency analysis."""
    rows = [r for r in _read_if(results_dir / "consistency.csv") if r["part"] == "claim"]
    if not rows:
        return "not analysed"
    k_of_n = [tuple(map(int, r["consistent_closest"].split(" [")[0].split(" of "))) for r in rows]
    return f"{sum(2 * k >= n for k, n in k_of_n)} of {len(rows)} on at least half"


def verdict_table(papers: list[dict]) -> str:
    """Per paper: its check rows' verdicts, and its claims at the config seed, over the seeds and on the
    consistent plants, between the markers the README copies it by."""
    header = ["paper", "check rows: reproduced / same order / deviate", "claims at the config seed",
              "claims over seeds", "claims on consistent plants"]  # fmt: skip
    cells = []
    for p in papers:
        results = Path(p["results_dir"])
        counts = summary(read_table(results / "comparison.csv"))
        claims = read_table(results / "claims.csv")
        held = sum(c["holds"] == "True" for c in claims)
        cells.append([p["name"],
                      " / ".join(str(counts[v]) for v in ("reproduced", "same order", "deviates")),
                      f"{held} of {len(claims)} hold", _claims_over_seeds(results),
                      _claims_on_consistent_plants(results)])  # fmt: skip
    return "\n".join([VERDICTS_BEGIN, markdown_table(header, cells).rstrip("\n"), VERDICTS_END])


def _verdict_word(cell: str) -> str:
    return cell.split(" (")[0]


def reason_lines(name: str, reasons_path: Path, results_dir: Path) -> list[str]:
    """The paper's main reasons (``reasons.yaml``), each with what its cited readings measure at the config
    seed (readings.csv: check rows reproduced and claims holding against the default, and the claims whose
    verdict each changes)."""
    import yaml

    reasons = yaml.safe_load(reasons_path.read_text())["reasons"]
    readings = _read_if(results_dir / "readings.csv")
    by_row = {r["row"]: r for r in readings}
    lines = []
    for reason in reasons:
        measured = []
        for reading in reason["cites"]:
            if not readings or reading not in readings[0]:
                raise ValueError(f"{reasons_path}: cites reading {reading!r}, which readings.csv lacks")
            counts = [f"{what} {by_row[what]['default']} -> {by_row[what][reading]}"
                      for what in ("check rows reproduced", "claims holding")]  # fmt: skip
            claims = [r for r in readings if r["row"].startswith("claim ")]
            moved = [f"{r['row'].removeprefix('claim ')} {_verdict_word(r['default'])} -> "
                     f"{_verdict_word(r[reading])}" for r in claims
                     if _verdict_word(r[reading]) != _verdict_word(r["default"])]  # fmt: skip
            measured.append(f"reading `{reading}`: " + ", ".join(counts)
                            + (f"; {', '.join(moved)}" if moved else ""))  # fmt: skip
        lines.append(f"- {' '.join(reason['text'].split())} *Measured (config seed)*: {'; '.join(measured)}.")
    return lines


def summary_section(papers: list[dict]) -> list[str]:
    """The report's first screen: the verdict table, then per paper its verdicts in a sentence and its main
    reasons with what the readings they cite measure."""
    lines = ["## Summary", "", verdict_table(papers), "",
             "*Over seeds*: each claim's verdict from its margin's median and distribution-free 95 % "
             "interval over the paper's seed sweep; *on consistent plants*: the claims that hold on at least "
             "half of the nearest tenth of the plants drawn from the declared assumptions "
             "(docs/ARCHITECTURE.md, \"Consistency\"). Each paper's main reasons, each with the readings "
             "that isolate it and what they measure:", ""]  # fmt: skip
    for p in papers:
        results = Path(p["results_dir"])
        counts = summary(read_table(results / "comparison.csv"))
        lines += [f"**{p['name']}** ({p['title']}): {counts['reproduced']} of {sum(counts.values())} checked "
                  f"numbers reproduced; [section below](#{p['name']}), [full account]({p['readme']}).",
                  ""]  # fmt: skip
        lines += reason_lines(p["name"], Path(p["reasons"]), results) + [""]
    return lines


def write_report(papers: list[dict], out: str | Path, cross: dict | None = None) -> None:
    """``papers``: dicts with name, title, results_dir, readme (relative to results/), reasons (its
    reasons.yaml), figures (PNG paths), sweep_hash (today's inputs hash of its sweep) and sweep_refresh
    (the command that rebuilds it);
    ``cross``: the method-by-plant study's results_dir, readme, figures, sweep_hash and sweep_refresh, for
    its section."""
    parts = [
        "# Replication report",
        "",
        "Generated by `snakemake all`; every reproduced number below was read from the workflow's own "
        "result tables (the seed, robustness and readings sweeps from their committed tables, built by "
        "`bash run.sh robustness`). Verdicts: relative deviation <= 25 % reproduced; ours / paper within "
        "a factor of two (same sign) same order; otherwise deviates; a row with a declared scale (a signed "
        'mean near zero) is judged by deviation / scale, <= 100 % same order (docs/ARCHITECTURE.md, '
        '"Published numbers").',
        "",
    ]
    parts += summary_section(papers)
    for p in papers:
        parts.append(paper_section(p["name"], p["title"], Path(p["results_dir"]), p["readme"], p["figures"],
                                   p["sweep_hash"], p["sweep_refresh"]))  # fmt: skip
    if cross is not None:
        parts.append(cross_section(Path(cross["results_dir"]), cross["readme"], cross["figures"],
                                   cross["sweep_hash"], cross["sweep_refresh"]))  # fmt: skip
    Path(out).write_text("\n".join(parts))
