"""Check stage: the list of semantic rules, in the order they run (each ``rule(ctx)``).

Every rule reads the model and the symbol tables in ``ctx`` and adds its findings to
``ctx.diags``; none raises or stops the others, so one run reports every problem.
"""

from __future__ import annotations

from typing import Callable

from kdsl.check.actions import check_actions
from kdsl.check.classes import check_classes, check_types
from kdsl.check.context import Context
from kdsl.check.scenarios import check_scenarios, check_settings, check_usecases
from kdsl.check.signatures import check_signatures
from kdsl.check.usage import check_unused
from kdsl.check.worlds import check_worlds


Rule = Callable[[Context], None]

RULES: list[Rule] = [
    check_types,
    check_classes,
    check_signatures,
    check_actions,
    check_scenarios,
    check_worlds,
    check_usecases,
    check_settings,
    check_unused,
]
# Robot commands (KD4xx) are checked by the CRCL target's check (kdsl/emit/crcl.py, with
# kdsl/check/crcl.py), which the build runs once, right after these rules, whatever they found.
