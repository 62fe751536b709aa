"""Check stage: the list of semantic rules (each ``rule(model, diags)``)."""

RULES: list = []
