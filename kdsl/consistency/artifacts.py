"""Consistency stage: cross-artifact checks (every model element present in every target)."""

from __future__ import annotations

from kdsl.build import BuildResult
from kdsl.diagnostics import Diagnostics


def check_artifacts(result: BuildResult, diags: Diagnostics, reason: bool = False) -> None:
    """Filled in as targets land: each target's files are read back by an independent tool."""
