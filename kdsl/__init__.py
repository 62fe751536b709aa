"""kdsl: a knowledge-driven toolchain for robot work cells."""

__version__ = "0.1.0"
