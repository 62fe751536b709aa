"""Check stage: robot commands against NIST's CRCL schema (KD401 command, KD402 argument, KD403 pose).

The decisions are made in kdsl/crcl/translate.py, which the CRCL emitter also uses, so a model
that passes this rule always has a complete command table.
"""

from __future__ import annotations

from kdsl import ir
from kdsl.crcl.translate import translate_model
from kdsl.diagnostics import Diagnostics


def check_robot_commands(model: ir.Model, diags: Diagnostics) -> None:
    """Report every robot command that is not a valid CRCL command template."""
    if any(a.commands for a in model.actions):  # the schema is read only when there are commands
        translate_model(model, diags)
