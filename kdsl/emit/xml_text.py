"""Emitter helpers for the XML targets: escaping, names and the spelling of values as text."""

from __future__ import annotations

import re
import textwrap

from markupsafe import Markup

from kdsl import ir
from kdsl.emit.base import format_number

# XML 1.0 Name productions (NCName: no colon), restricted to what kdsl names use plus the
# Unicode letters the spec allows; enough to refuse what would make a document ill-formed.
NCNAME = re.compile(r"^[A-Za-z_\u00C0-\uFFFF][A-Za-z0-9_.\-\u00B7\u00C0-\uFFFF]*$")
NMTOKEN = re.compile(r"^[A-Za-z0-9_.:\-\u00B7\u00C0-\uFFFF]+$")
# Characters XML 1.0 cannot carry at all (§2.2): C0 controls other than tab, LF, CR.
_FORBIDDEN = re.compile("[\x00-\x08\x0b\x0c\x0e-\x1f\ufffe\uffff]")


def has_forbidden_chars(text: str) -> bool:
    return bool(_FORBIDDEN.search(text))


def xml_text(text: str) -> Markup:
    """Character data: ``&``, ``<`` and ``>`` escaped; line breaks as character references, so a
    value stays on one line and no output normalisation can change it."""
    out = text.replace("&", "&amp;").replace("<", "&lt;").replace(">", "&gt;")
    out = out.replace("\r", "&#13;").replace("\n", "&#10;")
    return Markup(out)


def doc_lines(doc: str | None, width: int = 66) -> list[Markup]:
    """Documentation wrapped as NIST wraps it (about 70 columns), escaped."""
    if not doc:
        return []
    text = " ".join(doc.split())
    return [xml_text(line) for line in textwrap.wrap(text, width=width, break_long_words=False, break_on_hyphens=False)]


def scalar_text(value: ir.Value) -> str | None:
    """The lexical form of a scalar value in an XML element, or None for a non-scalar."""
    if isinstance(value, ir.Number):
        return format_number(value.value)
    if isinstance(value, ir.Bool):
        return "true" if value.value else "false"
    if isinstance(value, ir.String):
        return value.value
    if isinstance(value, ir.Ref):
        return value.name
    return None


def comment_text(text: str) -> Markup:
    """Text for an XML comment: no ``--`` (XML 1.0 §2.5), no line breaks."""
    text = " ".join(text.split())
    while "--" in text:
        text = text.replace("--", "- -")
    return Markup(text)
