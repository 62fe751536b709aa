"""Check stage, shared part: what every rule works with, and the wording of common findings."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Iterable

from kdsl import ir
from kdsl.check.spans import Locator
from kdsl.diagnostics import Diagnostics, did_you_mean

if TYPE_CHECKING:
    from kdsl.check.names import Symbols


@dataclass
class Context:
    model: ir.Model
    diags: Diagnostics
    loc: Locator
    sym: "Symbols" = field(init=False)

    def error(self, code: str, message: str, span: ir.Span | None, hint: str | None = None) -> None:
        self.diags.error(code, message, span, hint)

    def warning(self, code: str, message: str, span: ir.Span | None, hint: str | None = None) -> None:
        self.diags.warning(code, message, span, hint)

    def unknown(
        self,
        what: str,
        name: str,
        span: ir.Span | None,
        candidates: Iterable[str],
        hint: str | None = None,
        code: str = "KD101",
    ) -> None:
        """``unknown <what> 'name'`` with a 'did you mean' from the candidates, else ``hint``."""
        self.error(code, f"unknown {what} '{name}'", span, did_you_mean(name, candidates) or hint)


def where(span: ir.Span | None) -> str:
    return f" at {span}" if span is not None else ""


def plural(n: int, word: str) -> str:
    return f"{n} {word}" if n == 1 else f"{n} {word}s"
