"""DSL front end: one ``.kdsl`` file → its top-level IR items and imports."""

from __future__ import annotations

from pathlib import Path

from kdsl.diagnostics import Diagnostics
from kdsl.frontend.files import FileItems, display_path
from kdsl.syntax.parser import parse_text
from kdsl.syntax.transformer import ImportStmt, ToIR, _Section


def read_dsl(path: Path, text: str, diags: Diagnostics) -> FileItems:
    shown = display_path(path)
    tree, error = parse_text(text, shown)
    if error is not None:
        diags.add(error)
        return FileItems()
    out = FileItems()
    for item in ToIR(shown, diags).transform(tree):
        if isinstance(item, ImportStmt):
            out.imports.append((item.path, item.span))
        elif isinstance(item, _Section):  # a settings block: its lines are top-level settings
            out.items.extend(item.items)
        else:
            out.items.append(item)
    return out
