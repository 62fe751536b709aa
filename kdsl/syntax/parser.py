"""Syntax stage: text → lark parse tree, with syntax errors turned into diagnostics.

The grammar lives in ``grammar/kdsl.lark`` (a data file, as lark intends). Indentation is
handled by lark's Indenter post-lexer; a depth guard in the same post-lexer refuses
pathologically deep nesting before it can exhaust the recursion of later stages.

Whole files are parsed without lark's ``propagate_positions``: the transformer takes every
span from the tokens (kdsl/syntax/transformer.py), and positions on each of the tree's tens
of thousands of nodes were a fifth of the parse time. YAML fragments keep them, since
``parse_fragment`` moves the tree's positions into the YAML file.
"""

from __future__ import annotations

from functools import lru_cache
from typing import Callable, Iterator

from lark import Lark, Token, Tree
from lark.exceptions import UnexpectedCharacters, UnexpectedEOF, UnexpectedInput, UnexpectedToken
from lark.indenter import DedentError, Indenter

from kdsl.diagnostics import Diagnostic
from kdsl.ir import Span
from kdsl.resources import grammar_path, lark_cache

MAX_DEPTH = 64  # parentheses, brackets and indented blocks together

_TOKEN_WORDS = {
    "NAME": "a name",
    "STRING": "a string",
    "NUMBER": "a number",
    "_NL": "the end of the line",
    "_INDENT": "an indented block",
    "_DEDENT": "the end of the block",
    "LPAR": "'('",
    "RPAR": "')'",
    "LSQB": "'['",
    "RSQB": "']'",
    "LBRACE": "'{'",
    "RBRACE": "'}'",
    "COMMA": "','",
    "COLON": "':'",
    "EQUAL": "'='",
    "DOT": "'.'",
    "PERCENT": "'%'",
    "COMPARE_OP": "a comparison",
    "BOUND_OP": "a bound such as '> 0'",
    "ADD_OP": "'+' or '-'",
    "MUL_OP": "'*' or '/'",
    "$END": "the end of the file",
}


class DepthError(Exception):
    def __init__(self, token: Token) -> None:
        self.token = token


class _KdslIndenter(Indenter):
    NL_type = "_NL"
    OPEN_PAREN_types = ["LPAR", "LSQB", "LBRACE"]
    CLOSE_PAREN_types = ["RPAR", "RSQB", "RBRACE"]
    INDENT_type = "_INDENT"
    DEDENT_type = "_DEDENT"
    tab_len = 8

    def handle_NL(self, token: Token) -> Iterator[Token]:
        self.last_nl = token  # where a DedentError happens: the line this token ends on,
        self.open_levels = list(self.indent_level)  # and the indentations it could have had
        yield from super().handle_NL(token)

    def _process(self, stream: Iterator[Token]) -> Iterator[Token]:
        self.open_parens: list[Token] = []  # the unclosed brackets, for "'(' is not closed"
        self.last_nl: Token | None = None
        opening, closing = frozenset(self.OPEN_PAREN_types), frozenset(self.CLOSE_PAREN_types)
        after_open = False
        for tok in super()._process(stream):
            # The depth grows only at an indented block (its level is counted from its
            # _INDENT on) and after an opening bracket (counted once lark has passed it on).
            if (after_open or tok.type == "_INDENT") and self.paren_level + len(self.indent_level) > MAX_DEPTH:
                raise DepthError(tok)
            after_open = tok.type in opening
            if after_open:
                self.open_parens.append(tok)
            elif tok.type in closing and self.open_parens:
                self.open_parens.pop()
            yield tok


def _lark(name: str, **options: object) -> Lark:
    """The grammar as one LALR parser; whole files and fragments differ in start rules and positions."""
    return Lark(
        grammar_path().read_text(encoding="utf-8"),
        parser="lalr",
        postlex=_KdslIndenter(),
        maybe_placeholders=True,
        cache=lark_cache(name),  # the tables, built once per grammar and lark version
        **options,
    )


@lru_cache(maxsize=1)
def _parser() -> Lark:
    return _lark("kdsl", propagate_positions=False)


def token_span(tok: Token, file: str) -> Span:
    return Span(
        file=file,
        line=tok.line or 1,
        column=tok.column or 1,
        end_line=tok.end_line,
        end_column=tok.end_column,
    )


def _describe(tok: Token) -> str:
    if tok.type == "$END":
        return "the end of the file"
    if tok.type == "_NL":
        return "the end of the line"
    if tok.type == "_INDENT":
        return "an indented block"
    if tok.type == "_DEDENT":
        return "the end of an indented block"
    return f"'{tok.value}'"


def _expected(names: set[str]) -> str:
    words = sorted({_TOKEN_WORDS.get(n, f"'{n.lower()}'") for n in names if not n.startswith("__")})
    if len(words) > 6:
        words = words[:6] + ["..."]
    return ", ".join(words)


def _eof_span(text: str, file: str) -> Span:
    lines = text.split("\n")
    while len(lines) > 1 and lines[-1].strip() == "":
        lines.pop()
    return Span(file=file, line=len(lines), column=len(lines[-1]) + 1)


def parse_text(text: str, file: str) -> tuple[Tree | None, Diagnostic | None]:
    """Parse one file's text; return the tree, or the syntax error as a diagnostic."""
    from kdsl.syntax.errors import syntax_error

    source = text if text.endswith("\n") else text + "\n"
    parser = _parser()
    try:
        tree = parser.parse(source)
    except DepthError as e:
        return None, _depth_error(token_span(e.token, file))
    except (DedentError, UnexpectedInput) as e:
        return None, syntax_error(e, text, source, file, parser, parser.options.postlex)
    deep = too_deep(tree, file)
    if deep is not None:
        return None, deep
    return tree, None


MAX_TREE_DEPTH = 200  # rule nesting (a `not not ... not` chain, a long `a + b + ...`), for later stages
PARENTHESES = frozenset({"formula_atom", "factor"})  # `( formula )`, `( expr )`: no level in the IR


def _depth_error(span: Span) -> Diagnostic:
    return Diagnostic(
        "KD009",
        f"nesting is deeper than {MAX_DEPTH} levels",
        span,
        hint="split the expression or block into smaller definitions",
    )


def too_deep(tree: Tree, file: str) -> Diagnostic | None:
    """KD009 when the parse tree is deeper than later stages can walk (they recurse).

    Depth is counted as the IR nests: parentheses are a node of the tree but not of the IR.
    The tree is walked level by level; the node shown is the last one of the first level
    too deep.
    """
    level = [tree]
    depth = 1
    while level:
        while any(node.data in PARENTHESES for node in level):  # ( ( x ) ): x is at this level
            level = [c for node in level for c in (_subtrees(node) if node.data in PARENTHESES else (node,))]
        if depth > MAX_TREE_DEPTH and level:
            first = _first_token(level[-1])
            line = first.line if first is not None else 1
            col = first.column if first is not None else 1
            return Diagnostic(
                "KD009",
                f"this expression is nested more than {MAX_TREE_DEPTH} levels deep",
                Span(file=file, line=line, column=col, end_line=line, end_column=col + 1),
                hint="split it into smaller definitions (a relation can use other relations)",
            )
        level = [c for node in level for c in node.children if isinstance(c, Tree)]
        depth += 1
    return None


def _subtrees(node: Tree) -> list[Tree]:
    return [c for c in node.children if isinstance(c, Tree)]


def _first_token(node: Tree) -> Token | None:
    """The token a node's text starts with."""
    while True:
        child = next((c for c in node.children if c is not None), None)
        if not isinstance(child, Tree):
            return child
        node = child


def _span_for_layout_token(source: str, tok: Token, file: str) -> Span:
    """Layout tokens sit at the end of a line; point at the first non-blank of the next line."""
    lines = source.split("\n")
    line = tok.end_line or tok.line or 1
    if tok.type == "_NL":
        return Span(file=file, line=tok.line or 1, column=tok.column or 1)
    while line <= len(lines) and lines[line - 1].strip() == "":
        line += 1
    if line > len(lines):
        line = len(lines)
    text = lines[line - 1]
    col = len(text) - len(text.lstrip()) + 1
    return Span(file=file, line=line, column=col, end_line=line, end_column=len(text.rstrip()) + 1)


def _dedent_line(source: str, message: str) -> int:
    """Find the first line whose indentation is not one of the open block levels."""
    levels = [0]
    for no, raw in enumerate(source.split("\n"), start=1):
        stripped = raw.strip()
        if not stripped or stripped.startswith("#"):
            continue
        indent = len(raw.expandtabs(8)) - len(raw.expandtabs(8).lstrip())
        if indent > levels[-1]:
            levels.append(indent)
        else:
            while indent < levels[-1]:
                levels.pop()
            if indent != levels[-1]:
                return no
    return 1


def _hint_for(tok: Token, expected: set[str]) -> str | None:
    if tok.type == "_INDENT":
        return "only the body of a block is indented; align this line with the one above"
    if tok.type == "NAME" and "COLON" in expected:
        return "attributes and parameters are written 'name: Type'"
    if "RPAR" in expected and tok.type == "NAME":
        return "separate arguments with ','"
    if tok.type == "NAME" and tok.value in {"True", "False"}:
        return "booleans are written true and false"
    return None


# ---------------------------------------------------------------- fragments (the YAML front end)
#
# The YAML spelling writes formulas, conditions, effects, commands and values as strings in the
# DSL's own notation. They are parsed by the same grammar, started at the rule for that kind of
# text; positions are moved into the YAML file so spans and carets point at the YAML source.

# start rule → whether its grammar rule ends with a line break (_NL), which is then supplied
FRAGMENT_RULES: dict[str, bool] = {
    "formula": False,
    "condition": False,
    "effect": False,
    "command_line": True,
    "value": False,
    "detector": False,
    "percent": False,
    "attribute": True,
    "type_def": True,
}

Locate = Callable[[int], tuple[int, int]]


@lru_cache(maxsize=1)
def _fragment_parser() -> Lark:
    return _lark("kdsl-fragments", start=list(FRAGMENT_RULES), propagate_positions=True)


def parse_fragment(
    text: str, rule: str, file: str, line: int = 1, col: int = 1, *, locate: Locate | None = None
) -> tuple[Tree | None, Diagnostic | None]:
    """Parse ``text`` as one ``rule`` of the grammar (a condition, a formula, a command, ...).

    A fragment is one logical line: line breaks in it count as spaces. Positions in the tree
    and in the error are moved to the file: by default the fragment starts at ``line``:``col``
    on one line; ``locate`` maps an offset in ``text`` to a (line, column) of the file instead
    (for quoted or folded YAML scalars, whose text is not the source character for character).
    """
    if rule not in FRAGMENT_RULES:
        raise ValueError(f"no fragment rule {rule!r}")
    if locate is None:
        locate = lambda offset: (line, col + offset)  # noqa: E731
    body = text.replace("\r", " ").replace("\n", " ")
    source = body + "\n" if FRAGMENT_RULES[rule] else body
    try:
        tree = _fragment_parser().parse(source, start=rule)
    except DepthError as e:
        return None, Diagnostic(
            "KD009",
            f"nesting is deeper than {MAX_DEPTH} levels",
            _fragment_span(file, locate, e.token.start_pos or 0, e.token.end_pos or 0),
            hint="split the expression into smaller definitions",
        )
    except UnexpectedCharacters as e:
        pos = e.pos_in_stream or 0
        ch = source[pos] if pos < len(source) else "?"
        hint = "strings are written in double quotes" if ch == "'" else None
        span = _fragment_span(file, locate, pos, pos + 1)
        return None, Diagnostic("KD001", f"unexpected character {ch!r}", span, hint=hint)
    except UnexpectedToken as e:
        tok = e.token
        if tok.type in ("$END", "_NL", "_DEDENT") or (tok.start_pos or 0) >= len(body):
            return None, _fragment_eof(body, file, locate, set(e.expected))
        span = _fragment_span(file, locate, tok.start_pos or 0, tok.end_pos or 0)
        message = f"unexpected {_describe(tok)}; expected {_fragment_expected(set(e.expected))}"
        return None, Diagnostic("KD002", message, span, hint=_hint_for(tok, set(e.expected)))
    except UnexpectedEOF as e:
        return None, _fragment_eof(body, file, locate, set(e.expected))
    except UnexpectedInput as e:  # pragma: no cover - other lark input errors
        pos = getattr(e, "pos_in_stream", 0) or 0
        return None, Diagnostic("KD002", str(e).splitlines()[0], _fragment_span(file, locate, pos, pos + 1))
    _move_positions(tree, locate)
    deep = too_deep(tree, file)  # as for whole files: later stages recurse over the tree
    if deep is not None:
        return None, deep
    return tree, None


def _fragment_eof(body: str, file: str, locate: Locate, expected: set[str]) -> Diagnostic:
    end = len(body.rstrip())
    shown = body.strip()
    if len(shown) > 40:
        shown = shown[:37] + "..."
    return Diagnostic(
        "KD003",
        f"'{shown}' ends too early; expected {_fragment_expected(expected)}",
        _fragment_span(file, locate, end, end + 1),
    )


def _fragment_expected(names: set[str]) -> str:
    words = _expected(names)
    for end in ("the end of the line", "the end of the file"):
        words = words.replace(end, "the end of the text")
    return words


def _fragment_span(file: str, locate: Locate, start: int, end: int) -> Span:
    line, col = locate(start)
    end_line, end_col = locate(max(start, end - 1))
    return Span(file=file, line=line, column=col, end_line=end_line, end_column=end_col + 1)


def _move_positions(tree: Tree, locate: Locate) -> None:
    """Rewrite the line/column of every token and tree node with ``locate``."""

    def move(obj, start: int, end: int) -> None:
        obj.line, obj.column = locate(start)
        end_line, end_col = locate(max(start, end - 1))
        obj.end_line, obj.end_column = end_line, end_col + 1

    stack: list = [tree]
    while stack:
        node = stack.pop()
        if isinstance(node, Tree):
            meta = node.meta
            if not getattr(meta, "empty", True):
                move(meta, meta.start_pos, meta.end_pos)
            stack.extend(node.children)
        elif isinstance(node, Token) and node.start_pos is not None:
            move(node, node.start_pos, node.end_pos if node.end_pos is not None else node.start_pos + len(node))


@lru_cache(maxsize=1)
def name_pattern() -> "re.Pattern[str]":
    """The grammar's NAME terminal as a regular expression (names written outside the grammar)."""
    import re

    return re.compile(_fragment_parser().get_terminal("NAME").pattern.to_regexp())
