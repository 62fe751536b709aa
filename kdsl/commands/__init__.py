"""CLI commands contributed by later stages; each module defines ``register(app)``."""
