"""Emitters: pure functions from the Model IR to generated files, one module per target."""
