"""Result tables: one CSV (for machines) and one Markdown (for readers) per table, same content."""

from __future__ import annotations

import csv
from pathlib import Path


def format_value(v, digits: int = 4) -> str:
    """Numbers to ``digits`` significant digits (so reruns compare as text); others as str."""
    if isinstance(v, bool) or v is None:
        return str(v)
    if isinstance(v, int):
        return str(v)
    if isinstance(v, float):
        if v != v:  # NaN
            return "nan"
        return f"{v:.{digits}g}"
    return str(v)


def write_table(rows: list[dict], stem: str | Path, title: str = "", digits: int = 4) -> None:
    """Write ``stem``.csv and ``stem``.md from a list of equal-keyed dicts."""
    stem = Path(stem)
    stem.parent.mkdir(parents=True, exist_ok=True)
    if not rows:
        raise ValueError(f"table {stem.name} has no rows")
    header = list(rows[0])
    cells = [[format_value(r[h], digits) for h in header] for r in rows]
    with open(stem.with_suffix(".csv"), "w", newline="") as f:
        w = csv.writer(f, lineterminator="\n")
        w.writerow(header)
        w.writerows(cells)
    stem.with_suffix(".md").write_text(markdown_table(header, cells, title))


def markdown_table(header: list[str], cells: list[list[str]], title: str = "") -> str:
    lines = [f"**{title}**", ""] if title else []
    lines.append("| " + " | ".join(header) + " |")
    lines.append("| " + " | ".join("---" for _ in header) + " |")
    lines += ["| " + " | ".join(c.replace("|", "\\|") for c in row) + " |" for row in cells]
    return "\n".join(lines) + "\n"


def read_table(path: str | Path) -> list[dict[str, str]]:
    with open(path, newline="") as f:
        return list(csv.DictReader(f))
