"""Consistency stage: the instances of a scenario's world, nested ones included, in document order."""

from __future__ import annotations

from typing import Iterator

from kdsl import ir


def instances(scenario: ir.Scenario) -> Iterator[ir.Instance]:
    """Every world instance of ``scenario``: each top-level one, then the ones nested in it."""
    for inst in scenario.world:
        yield from _walk(inst)


def _walk(inst: ir.Instance) -> Iterator[ir.Instance]:
    yield inst
    for slot in inst.slots:
        values = slot.value.items if isinstance(slot.value, ir.ListValue) else (slot.value,)
        for value in values:
            if isinstance(value, ir.Instance):
                yield from _walk(value)
