"""Syntax stage, errors: a lark exception → one readable diagnostic at the right place.

The generic message names what was found and what the grammar expected there. Common
mistakes get a message of their own, found the lark way (``match_examples``): a small
catalogue of wrong snippets, each labelled with what is wrong; the failing parser state of
the user's text is compared with the states the snippets fail in. Layout problems are
reported where a reader sees them: an unclosed '(' at the '(', a block without a body at
its header, a bad indentation at the line's first character.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

from lark import Lark, Token
from lark.exceptions import UnexpectedCharacters, UnexpectedEOF, UnexpectedInput, UnexpectedToken
from lark.indenter import DedentError
from lark.lexer import PatternStr

from kdsl.diagnostics import Diagnostic, did_you_mean
from kdsl.ir import Span

# ------------------------------------------------------------------ words for what was expected

_WORDS = {
    "NAME": "a name",
    "STRING": "a string",
    "NUMBER": "a number",
    "COMPARE_OP": "a comparison (<, <=, =, !=, >=, >)",
    "BOUND_OP": "a bound (>, >=, <, <=)",
    "ADD_OP": "'+' or '-'",
    "MUL_OP": "'*' or '/'",
    "_NL": "the end of the line",
    "_INDENT": "an indented block",
    "_DEDENT": "the end of the block",
    "$END": "the end of the file",
}
_LAYOUT = ("_NL", "_INDENT", "_DEDENT", "$END")
MAX_WORDS = 6  # beyond this many, 'one of a, b, ...'


def expected_words(parser: Lark, names: set[str]) -> str:
    """'a name, ':' or the end of the line': what the grammar accepts, in words."""
    patterns = {t.name: t.pattern for t in parser.terminals}
    named, keywords, layout = [], [], []
    for n in names:
        if n.startswith("__") and n not in patterns:
            continue
        if n in _LAYOUT:
            layout.append(_WORDS[n])
        elif n in _WORDS:
            named.append(_WORDS[n])
        elif isinstance(patterns.get(n), PatternStr):
            keywords.append(f"'{patterns[n].value}'")
        else:
            named.append(n.lower())
    words = sorted(set(named)) + sorted(set(keywords)) + sorted(set(layout))
    if len(words) > MAX_WORDS:  # a long list: the words that start something, not the layout
        return "one of " + ", ".join(w for w in words if w not in layout)
    if len(words) <= 1:
        return "".join(words) or "something else"
    return ", ".join(words[:-1]) + " or " + words[-1]


def keyword_of(parser: Lark, name: str) -> str | None:
    for t in parser.terminals:
        if t.name == name and isinstance(t.pattern, PatternStr) and t.pattern.value.isalpha():
            return t.pattern.value
    return None


# ------------------------------------------------------------------ common mistakes (match_examples)


@dataclass(frozen=True)
class Mistake:
    message: str
    hint: str


MISTAKES: list[tuple[Mistake, list[str]]] = [
    (
        Mistake("missing ':' between the name and its type", "write 'name: Type'"),
        [
            "class A\n    x decimal\n",
            "class A\n    x ref A\n",
            "predicate p(a A)\n",
            "predicate p(a: A, b B)\n",
            "function f(a A)\n",
            "action a(x A)\n    effects\n        p(x)\n",
            "scenario s\n    objects\n        a A\n",
            "scenario s\n    objects\n        a, b A\n",
            "scenario s\n    world\n        a A\n",
        ],
    ),
    (
        Mistake("missing ',' between two items of a list", "separate arguments and values with ',': p(a, b)"),
        [
            "action a(x: A)\n    requires\n        p(x y)\n",
            "action a(x: A)\n    effects\n        p(x y)\n",
            "relation R(a, b) = x-DC(a b)\n",
            "relation R(a b) = x-DC(a, b)\n",
            "scenario s\n    init\n        p(x y)\n",
            "scenario s\n    goal\n        p(x y)\n",
        ],
    ),
    (
        Mistake("a class header is 'class Name [is Parent] [abstract]'", "write 'class Kit is SolidObject'"),
        ["class A B\n", "class A extends B\n", "class A: B\n", "class A(B)\n"],
    ),
    (
        Mistake("a cardinality is written [min..max], [min..*] or ?", "for example [0..1], [1..*] or ?"),
        ["class A\n    x: T [1]\n", "class A\n    x: T [1-2]\n", "class A\n    x: T [1..]\n", "class A\n    x: T [..2]\n"],
    ),
    (
        Mistake("a relation is defined with '=': relation Name(a, b) = formula", "write 'relation R(a, b) = x-EC(a, b)'"),
        ["relation R(a, b) x-DC(a, b)\n", "relation R(a, b): x-DC(a, b)\n"],
    ),
    (
        Mistake("a simple type is 'type Name = base [bounds]'", "write 'type PositiveDecimal = decimal > 0'"),
        ["type T decimal\n", "type T: decimal\n", "type T = decimal 0\n"],
    ),
    (
        Mistake("an enumeration lists its values in braces", "write 'enum Unit { meter, inch }'"),
        ["enum E a, b\n", "enum E = { a, b }\n"],
    ),
    (
        Mistake("an import names a file in double quotes", "write 'import \"objects.kdsl\"'"),
        ["import objects\n"],
    ),
    (
        Mistake(
            "a numeric effect is 'increase f(args) by n', 'decrease f(args) by n' or 'assign f(args) to n'",
            "for example 'increase quantity-kit(kit, tray) by 1'",
        ),
        [
            "action a(x: A)\n    effects\n        increase f(x) 1\n",
            "action a(x: A)\n    effects\n        increase f(x) = 1\n",
            "action a(x: A)\n    effects\n        assign f(x) = 1\n",
            "action a(x: A)\n    effects\n        assign f(x) by 1\n",
        ],
    ),
    (
        Mistake("an occurrence is a percentage: 'occurrence 60%'", "add '%' after the number"),
        ['action a(x: A)\n    failure "f" occurrence 60\n        cause "c"\n'],
    ),
    (
        Mistake("a failure effect is 'effect \"what happens\" severity n'", "for example 'effect \"Part damage\" severity 5'"),
        [
            'action a(x: A)\n    failure "f"\n        effect "e" 5\n',
            'action a(x: A)\n    failure "f"\n        effect "e"\n',
        ],
    ),
    (
        Mistake("detecting predicates are listed as 'detected by p, not q'", "write 'detected by robot-holds-part'"),
        ['action a(x: A)\n    failure "f"\n        detected p\n'],
    ),
    (
        Mistake("a predicate's spatial definition is 'holds when formula'", "write 'holds when In-Contact-With(a, b)'"),
        ["predicate p(a: A)\n    holds x-DC(a, a)\n"],
    ),
]


def accepted(e: UnexpectedToken) -> set[str]:
    """The terminals the parser accepts where it failed (from its LALR table).

    ``e.expected`` is less precise when the contextual lexer fails: it then names what that
    lexer state can match, which always includes the end of the line.
    """
    state = getattr(e, "state", None)
    try:
        actions = state.parse_conf.parse_table.states[state.position]
    except (AttributeError, KeyError, TypeError):
        return set(e.expected)
    return {name for name in actions if name.upper() == name}


Key = tuple[int, "str | None", bool]  # LALR state, token type (None: any), inside brackets


@lru_cache(maxsize=1)
def _mistake_table() -> dict[Key, Mistake]:
    """(parser state, token type, inside brackets) → mistake, from the catalogue's snippets.

    States are compared by their LALR state number, not by the depth of the stack (as
    lark's ``match_examples`` does), so one snippet covers the first and the tenth
    definition of a file alike; whether the error is inside brackets tells apart the
    merged states of a name list (``p(x y)`` is not ``objects: x y``).
    """
    from kdsl.syntax.parser import _parser

    parser = _parser()
    table: dict[Key, Mistake] = {}
    for mistake, snippets in MISTAKES:
        for snippet in snippets:
            try:
                parser.parse(snippet)
            except UnexpectedToken as ut:
                if ut.state is None:
                    continue
                inside = bool(getattr(parser.options.postlex, "open_parens", ()))
                table.setdefault((ut.state.position, ut.token.type, inside), mistake)
                table.setdefault((ut.state.position, None, inside), mistake)
            except Exception:  # a snippet failing otherwise teaches nothing
                continue
    return table


def match_mistake(e: UnexpectedInput, inside_brackets: bool) -> Mistake | None:
    state = getattr(e, "state", None)
    if not isinstance(e, UnexpectedToken) or state is None:
        return None
    table = _mistake_table()
    return table.get((state.position, e.token.type, inside_brackets)) or table.get(
        (state.position, None, inside_brackets)
    )


# ------------------------------------------------------------------ positions


def _lines(source: str) -> list[str]:
    return source.split("\n")


def _indent_of(line: str, tab_len: int = 8) -> int:
    raw = line[: len(line) - len(line.lstrip(" \t"))]
    return raw.count(" ") + raw.count("\t") * tab_len  # as lark's Indenter counts


def _first_char_span(file: str, lines: list[str], lineno: int) -> Span:
    text = lines[lineno - 1] if 1 <= lineno <= len(lines) else ""
    col = len(text) - len(text.lstrip(" \t")) + 1
    end = len(text.rstrip()) + 1
    return Span(file=file, line=lineno, column=col, end_line=lineno, end_column=max(end, col + 1))


def _is_code(line: str) -> bool:
    s = line.strip()
    return bool(s) and not s.startswith("#")


def _next_code_line(lines: list[str], after: int) -> int | None:
    """The first line after line ``after`` (1-based) with code on it."""
    for no in range(after + 1, len(lines) + 1):
        if _is_code(lines[no - 1]):
            return no
    return None


def _prev_code_line(lines: list[str], before: int) -> int | None:
    for no in range(min(before, len(lines) + 1) - 1, 0, -1):
        if _is_code(lines[no - 1]):
            return no
    return None


def eof_span(text: str, file: str) -> Span:
    lines = _lines(text)
    last = _prev_code_line(lines, len(lines) + 1) or 1
    line = lines[last - 1] if lines else ""
    end = len(line.rstrip()) + 1
    return Span(file=file, line=last, column=end, end_line=last, end_column=end + 1)


def tok_span(tok: Token, file: str) -> Span:
    return Span(file=file, line=tok.line or 1, column=tok.column or 1, end_line=tok.end_line, end_column=tok.end_column)


def _mixes_tabs(lines: list[str]) -> bool:
    tabs = spaces = False
    for line in lines:
        lead = line[: len(line) - len(line.lstrip(" \t"))]
        if _is_code(line):
            tabs |= "\t" in lead
            spaces |= " " in lead
    return tabs and spaces


_TABS_HINT = "this file indents with both tabs and spaces, and a tab counts as 8 spaces; indent with spaces only"


# ------------------------------------------------------------------ the translation


def syntax_error(e: Exception, text: str, source: str, file: str, parser: Lark, indenter: object) -> Diagnostic:
    """Translate a lark (or indenter) exception raised on ``source`` into a diagnostic.

    ``indenter`` is the parser's post-lexer, in the state the error left it: its open
    brackets and its last line break say where a layout error is.
    """
    lines = _lines(source)
    open_parens = list(getattr(indenter, "open_parens", None) or [])
    if isinstance(e, DedentError):
        return _dedent(lines, file, getattr(indenter, "last_nl", None), list(getattr(indenter, "open_levels", [0])))
    if isinstance(e, UnexpectedCharacters):
        return _bad_character(e, source, lines, file)
    if isinstance(e, UnexpectedToken):
        return _bad_token(e, text, lines, file, parser, open_parens)
    if isinstance(e, UnexpectedEOF):
        return Diagnostic("KD003", f"the file ends too early; expected {expected_words(parser, set(e.expected))}", eof_span(text, file))
    line = getattr(e, "line", 1) or 1
    return Diagnostic("KD002", str(e).splitlines()[0], Span(file=file, line=line, column=getattr(e, "column", 1) or 1))


def _dedent(lines: list[str], file: str, nl: Token | None, levels: list[int]) -> Diagnostic:
    """A line dedented to a column no enclosing block starts at (the line ``nl`` ends on)."""
    if nl is None or nl.end_line is None:
        return Diagnostic("KD004", "the indentation matches no enclosing block", Span(file=file, line=1, column=1))
    no = nl.end_line
    indent = _indent_of(str(nl).rsplit("\n", 1)[-1] + "x")
    columns = [str(lv + 1) for lv in levels or [0]]
    shown = columns[0] if len(columns) == 1 else ", ".join(columns[:-1]) + " or " + columns[-1]
    hint = f"indent it to column {shown}, where the enclosing blocks start"
    if _mixes_tabs(lines):
        hint = _TABS_HINT
    return Diagnostic(
        "KD004",
        f"this line's indentation ({indent}) matches no enclosing block",
        _first_char_span(file, lines, no),
        hint=hint,
    )


def _bad_character(e: UnexpectedCharacters, source: str, lines: list[str], file: str) -> Diagnostic:
    pos = e.pos_in_stream if e.pos_in_stream is not None else 0
    ch = source[pos] if pos < len(source) else "?"
    line, col = e.line, e.column
    if ch == '"':
        rest = lines[line - 1][col - 1 :] if 1 <= line <= len(lines) else '"'
        return Diagnostic(
            "KD010",
            "unterminated string: it has no closing '\"' on this line",
            Span(file=file, line=line, column=col, end_line=line, end_column=col + len(rest.rstrip())),
            hint="close the string on the same line; write a line break inside it as \\n",
        )
    shown = repr(ch) if ch.isprintable() else f"U+{ord(ch):04X}"
    if ch.isprintable() and not ch.isascii():
        shown = f"{ch!r} (U+{ord(ch):04X})"
    hint = None
    if ch == "'":
        hint = "strings are written in double quotes"
    elif ch == ";":
        hint = "a line needs no ';' at its end; put one definition or condition on each line"
    elif ch in "&|!" :
        hint = "formulas use the words and, or, not"
    elif ch.isalpha() or ch.isdigit():
        hint = "names are ASCII letters, digits, '_' and single '-' between parts"
    return Diagnostic("KD001", f"unexpected character {shown}", Span(file=file, line=line, column=col, end_line=line, end_column=col + 1), hint=hint)


def _header_span(lines: list[str], before: int, file: str) -> tuple[Span, str]:
    """The header line that opened a block which has no body: its first word(s)."""
    no = _prev_code_line(lines, before) or 1
    text = lines[no - 1]
    words = text.split("#", 1)[0].split()
    head = " ".join(words[:2]) if words and words[0] in ("action", "scenario", "class", "predicate", "failure") else (words[0] if words else "")
    if "(" in head:
        head = head.split("(", 1)[0]
    col = len(text) - len(text.lstrip()) + 1
    return Span(file=file, line=no, column=col, end_line=no, end_column=col + len(text.strip().split("#")[0].rstrip())), head


def _bad_token(e: UnexpectedToken, text: str, lines: list[str], file: str, parser: Lark, open_parens: list[Token]) -> Diagnostic:
    tok = e.token
    expected = accepted(e)
    words = expected_words(parser, expected)
    at_eof = tok.type == "$END" or tok.line is None or (
        tok.type == "_DEDENT" and _next_code_line(lines, tok.line) is None
    )
    code_eof = "KD003"

    # an unclosed bracket: line breaks inside brackets are ignored, so the error surfaces later
    if open_parens:
        opener = open_parens[-1]
        closer = {"(": ")", "[": "]", "{": "}"}.get(str(opener), ")")
        later = tok.type == "$END" or tok.line is None or tok.line > (opener.line or 0)
        if later:
            where = "the end of the file" if tok.type in ("$END",) or tok.line is None else f"'{tok}' at line {tok.line}"
            return Diagnostic(
                code_eof if at_eof else "KD002",
                f"'{opener}' is not closed",
                tok_span(opener, file),
                hint=f"add '{closer}' before {where}",
            )

    # a block header without its indented body
    if expected == {"_INDENT"}:
        if tok.type == "$END" or tok.line is None:
            line = len(lines) + 1
        else:  # layout tokens sit at the end of the header line; others start the next line
            line = tok.line + 1 if tok.type in _LAYOUT else tok.line
        span, head = _header_span(lines, line, file)
        if at_eof:
            return Diagnostic(code_eof, f"the file ends before the body of '{head}'", span,
                              hint="indent the lines of the block under its header")
        return Diagnostic("KD002", f"'{head}' has no body", span, hint="indent the lines of the block under its header")

    if tok.type == "$END" or (at_eof and tok.type == "_DEDENT"):
        return Diagnostic(code_eof, f"the file ends too early; expected {words}", eof_span(text, file))

    mistake = match_mistake(e, bool(open_parens))

    if tok.type == "_INDENT":
        line = _next_code_line(lines, tok.line or 1) or (tok.line or 1)
        hint = "only the body of a block is indented; align this line with the one above"
        if _mixes_tabs(lines):
            hint = _TABS_HINT
        return Diagnostic("KD004", "unexpected indentation: the line above opens no block", _first_char_span(file, lines, line), hint=hint)

    if tok.type == "_DEDENT":
        line = _next_code_line(lines, tok.line or 1) or (tok.line or 1)
        return Diagnostic("KD002", f"the block ends too early; expected {words}", _first_char_span(file, lines, line),
                          hint=mistake.hint if mistake else None)

    if tok.type == "_NL":
        span = Span(file=file, line=tok.line or 1, column=tok.column or 1, end_line=tok.line or 1, end_column=(tok.column or 1) + 1)
        if mistake:
            return Diagnostic("KD002", mistake.message, span, hint=mistake.hint)
        return Diagnostic("KD002", f"the line ends too early; expected {words}", span)

    span = tok_span(tok, file)
    if mistake:
        return Diagnostic("KD002", f"{mistake.message}; found '{tok}'", span, hint=mistake.hint)
    hint = _hint_for_token(tok, expected, parser)
    return Diagnostic("KD002", f"unexpected '{tok}'; expected {words}", span, hint=hint)


def _hint_for_token(tok: Token, expected: set[str], parser: Lark) -> str | None:
    value = str(tok)
    keywords = [k for k in (keyword_of(parser, n) for n in expected) if k]
    if tok.type == "NAME" and keywords:
        mean = did_you_mean(value, keywords)
        if mean:
            return mean
    if keyword_of(parser, tok.type) and "NAME" in expected:
        return f"'{value}' is a keyword of the language here; choose another name"
    if value in ("True", "False"):
        return "booleans are written true and false"
    if tok.type == "NAME" and "COLON" in expected:
        return "write 'name: Type'"
    if "RPAR" in expected and tok.type == "NAME":
        return "separate arguments with ','"
    return None
