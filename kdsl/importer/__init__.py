"""Importers: documents written for other tools → model source (a scenario world in the DSL or YAML)."""
