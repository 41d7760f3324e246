"""What the workflow files give a rule as its code inputs: the project modules its script runs, found from
the imports (``code_inputs``), as an input function computed when one of the rule's jobs enters the DAG
rather than while the workflow is parsed (a cluster job parses the whole workflow for its one job). No
seed row imports this module, so editing it leaves the committed sweeps' hashes as they are."""

from __future__ import annotations

import ast
import functools
import os
from collections.abc import Callable
from pathlib import Path


@functools.cache
def _imported_names(path: Path, mtime_ns: int, size: int) -> tuple[str, ...]:
    """Every module name a file imports, at its top or inside functions (cached per version of the file)."""
    names: list[str] = []
    for node in ast.walk(ast.parse(path.read_text(), str(path))):
        if isinstance(node, ast.Import):
            names += [a.name for a in node.names]
        elif isinstance(node, ast.ImportFrom) and node.module and node.level == 0:
            names += [node.module, *(f"{node.module}.{a.name}" for a in node.names)]
    return tuple(names)


def code_inputs(*scripts: str, root: str | os.PathLike = ".") -> list[str]:
    """The project modules a rule runs: its ``scripts`` and every ``common`` / ``papers`` module they
    import, followed transitively (imports inside functions included), as paths relative to ``root``.

    Declared as a rule's inputs, so that editing library code reruns exactly the rules that run it
    (Snakemake's own triggers watch a rule's script, not the modules the script imports). Each file is
    parsed once per version (its modification time and size), however many rules import it.
    """
    root = Path(root)
    seen: set[Path] = set()
    todo = [Path(s) for s in scripts]

    def module_file(name: str) -> Path | None:
        if name.split(".")[0] not in ("common", "papers"):
            return None
        base = Path(*name.split("."))
        for candidate in (base.with_suffix(".py"), base / "__init__.py"):
            if (root / candidate).is_file():
                return candidate
        return None

    while todo:
        path = todo.pop()
        if path in seen:
            continue
        seen.add(path)
        full = (root / path).resolve()
        st = full.stat()
        names = _imported_names(full, st.st_mtime_ns, st.st_size)
        todo += [f for f in map(module_file, names) if f is not None and f not in seen]
    return sorted(str(p) for p in seen)


@functools.cache
def _code_of(scripts: tuple[str, ...]) -> tuple[str, ...]:
    return tuple(code_inputs(*scripts))


def rule_code(*scripts: str) -> Callable:
    """A rule's code inputs (``code_inputs`` of its ``scripts``) as an input function, computed once per
    rule, the first time one of its jobs is scheduled."""
    return lambda wildcards: list(_code_of(scripts))
