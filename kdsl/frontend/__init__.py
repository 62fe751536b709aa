"""Front ends: the DSL and YAML spellings of a model, both producing the same Model IR."""
