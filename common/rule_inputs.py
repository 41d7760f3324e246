"""What the workflow files give a rule as inputs, found when one of its jobs enters the DAG rather than
while the workflow is parsed: a cluster job parses the whole workflow for its one job."""

from __future__ import annotations

import functools
from collections.abc import Callable

from common.workflow import code_inputs


@functools.cache
def _code_of(scripts: tuple[str, ...]) -> tuple[str, ...]:
    return tuple(code_inputs(*scripts))


def rule_code(*scripts: str) -> Callable:
    """A rule's code inputs (``common.workflow.code_inputs`` of its ``scripts``) as an input function,
    computed once per rule, the first time one of its jobs is scheduled."""
    return lambda wildcards: list(_code_of(scripts))
