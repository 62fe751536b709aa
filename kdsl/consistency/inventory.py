"""Consistency stage: the inventory of one target — what its files hold, as its own reader saw it.

A reader (kdsl/consistency/read_*.py) turns a target's generated files into an
:class:`Inventory`: names by kind (``class``, ``action``, ``predicate``, ...) with a small
JSON detail each (an arity, a parent, a file), and the files that did not reload. It is
plain data with no model spans, so it can be cached by the content of the files it was read
from (kdsl/consistency/cache.py); the comparison with the model (compare.py) adds the spans.

A reload failure carries an *anchor*, ``(kind, name)`` of the model element the failing text
came from when the reader can tell (the action around a PDDL syntax error, the world
instance of an XML validation error), so the diagnostic can point at the model source.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

# Kinds of names an inventory holds (one namespace each; "attribute" names are "Class.attr").
CLASS, ATTRIBUTE, TYPE, ACTION, PREDICATE, FUNCTION, SCENARIO, OBJECT = (
    "class", "attribute", "type", "action", "predicate", "function", "scenario", "object"
)  # fmt: skip
COMMANDS = "commands"  # action → its command rows, [[step, command, arguments], ...]


@dataclass(frozen=True)
class Failure:
    """A generated file that its reader rejected: where, the reader's own message, and the anchor."""

    file: str  # relative path under generated/
    message: str
    tool: str  # "pddl", "unified-planning", "owlready2", "xmlschema", "sqlite", "csv"
    line: int | None = None
    column: int | None = None
    anchor: tuple[str, str] | None = None  # (kind, model name) of the element the text came from
    severity: str = "error"

    def to_json(self) -> dict[str, Any]:
        return {
            "file": self.file,
            "message": self.message,
            "tool": self.tool,
            "line": self.line,
            "column": self.column,
            "anchor": list(self.anchor) if self.anchor else None,
            "severity": self.severity,
        }

    @classmethod
    def from_json(cls, d: dict[str, Any]) -> "Failure":
        anchor = d.get("anchor")
        return cls(
            d["file"], d["message"], d["tool"], d.get("line"), d.get("column"),
            tuple(anchor) if anchor else None, d.get("severity", "error"),  # type: ignore[arg-type]
        )  # fmt: skip


@dataclass
class Inventory:
    """Names by kind (name → JSON detail) and the files that did not reload, for one target."""

    target: str
    names: dict[str, dict[str, Any]] = field(default_factory=dict)
    failures: list[Failure] = field(default_factory=list)
    files: dict[str, str] = field(default_factory=dict)  # kind:name → the file it was found in

    def add(self, kind: str, name: str, detail: Any = None, file: str | None = None) -> None:
        self.names.setdefault(kind, {}).setdefault(name, detail)
        if file is not None:
            self.files.setdefault(f"{kind}:{name}", file)

    def has(self, kind: str, name: str) -> bool:
        return name in self.names.get(kind, {})

    def get(self, kind: str, name: str) -> Any:
        return self.names.get(kind, {}).get(name)

    def of(self, kind: str) -> dict[str, Any]:
        return self.names.get(kind, {})

    def file_of(self, kind: str, name: str) -> str | None:
        return self.files.get(f"{kind}:{name}")

    def fail(self, failure: Failure) -> None:
        if failure not in self.failures:
            self.failures.append(failure)

    def merge(self, other: "Inventory") -> None:
        for kind, names in other.names.items():
            for name, detail in names.items():
                self.add(kind, name, detail)
        for key, file in other.files.items():
            self.files.setdefault(key, file)
        for f in other.failures:
            self.fail(f)

    def failed(self, file: str) -> bool:
        return any(f.file == file and f.severity == "error" for f in self.failures)

    def to_json(self) -> dict[str, Any]:
        return {
            "target": self.target,
            "names": self.names,
            "files": self.files,
            "failures": [f.to_json() for f in self.failures],
        }

    @classmethod
    def from_json(cls, d: dict[str, Any]) -> "Inventory":
        return cls(d["target"], d["names"], [Failure.from_json(f) for f in d["failures"]], d.get("files", {}))
