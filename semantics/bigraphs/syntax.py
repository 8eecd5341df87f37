"""Abstract syntax of BGM terms, and the parser that produces it (grammar/bgm.lark).

The syntax tree keeps the position of everything, so that the reader of a term
(:mod:`semantics.bigraphs.terms`) and of a model file (:mod:`semantics.bigraphs.bgm`) can say where a
semantic error is (``FILE:LINE:COL``).  Parsing is pure: text in, tree out.

    >>> t = parse("a:A[x].$0 | nil", "term", "city.bgm")
    >>> type(t).__name__, [type(item).__name__ for item in t.items]
    ('Merge', ['NodeTerm', 'NilTerm'])
    >>> print(t.items[0].control, t.items[0].links, t.items[0].body.pos)
    A ('x',) city.bgm:1:8
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cache
from importlib import resources

from lark import Lark, Token, Transformer, UnexpectedInput, v_args
from lark.exceptions import UnexpectedCharacters, UnexpectedEOF, UnexpectedToken, VisitError

from semantics.errors import Position, SourceError

IDLE = "-"
"""An unlinked port in a link list (never a name, so it cannot be confused with one)."""


@dataclass(frozen=True)
class NodeTerm:
    """``name``, ``id:Control`` or ``name[links]``, optionally ``.body``.

    ``links`` is None when no link list was written; ``-`` is kept as :data:`IDLE`."""

    name: str
    control: str | None
    links: tuple[str, ...] | None
    body: Term | None
    pos: Position


@dataclass(frozen=True)
class SiteTerm:
    label: int
    pos: Position


@dataclass(frozen=True)
class NilTerm:
    pos: Position


@dataclass(frozen=True)
class EmptyTerm:
    pos: Position


@dataclass(frozen=True)
class WiringTerm:
    """``outer/inner`` (an inner name linked to a name), or ``outer/`` (an idle name)."""

    outer: str
    inner: str | None
    pos: Position


@dataclass(frozen=True)
class Merge:
    """``A | B | …`` inside one region."""

    items: tuple[Term, ...]
    pos: Position


@dataclass(frozen=True)
class Regions:
    """``A || B || …``."""

    items: tuple[Term, ...]
    pos: Position


@dataclass(frozen=True)
class Closure:
    """``/e /f T``: the names e, f of T become closed edges."""

    names: tuple[str, ...]
    body: Term
    pos: Position


Term = NodeTerm | SiteTerm | NilTerm | EmptyTerm | WiringTerm | Merge | Regions | Closure


# ---- model files ----


@dataclass(frozen=True)
class ControlDecl:
    name: str
    arity: int
    active: bool
    pos: Position


@dataclass(frozen=True)
class NameDecl:
    name: str
    kind: str  # "name", "outer" or "inner"
    pos: Position


@dataclass(frozen=True)
class RuleDecl:
    name: str | None
    parameters: tuple[str, ...]
    redex: Term
    reactum: Term
    pos: Position


@dataclass(frozen=True)
class ModelTermDecl:
    term: Term
    pos: Position


@dataclass(frozen=True)
class PropertyDecl:
    name: str
    expr: PropertyExpr
    pos: Position


@dataclass(frozen=True)
class CheckDecl:
    pos: Position


# ---- property expressions (BigMC) ----


@dataclass(frozen=True)
class PCall:
    """``terminal()``, ``size()``, ``matches(T)``, ``equal(T)``, ``empty()``…"""

    function: str
    argument: Term | None
    pos: Position


@dataclass(frozen=True)
class PPred:
    """``$pred->f(…)`` or ``$succ->f(…)``: the call evaluated at a neighbour state."""

    which: str
    call: PCall
    pos: Position


@dataclass(frozen=True)
class PInt:
    value: int
    pos: Position


@dataclass(frozen=True)
class PNot:
    operand: PropertyExpr
    pos: Position


@dataclass(frozen=True)
class PBinary:
    """``a || b``, ``a && b``, or a comparison ``a < b`` (op is the operator text)."""

    op: str
    left: PropertyExpr
    right: PropertyExpr
    pos: Position


PropertyExpr = PCall | PPred | PInt | PNot | PBinary


# ---- the parser ----


@cache
def _parser() -> Lark:
    grammar = resources.files("semantics.bigraphs.grammar").joinpath("bgm.lark").read_text(encoding="utf-8")
    return Lark(grammar, parser="lalr", start=["model", "term", "rule_call"], propagate_positions=True)


class _ToAst(Transformer):
    def __init__(self, source: str, first_line: int) -> None:
        super().__init__()
        self.source = source
        self.offset = first_line - 1

    def _pos(self, meta_or_token) -> Position:
        return Position(self.source, meta_or_token.line + self.offset, meta_or_token.column)

    # terms

    def closure(self, children):
        name, body = children
        if isinstance(body, Closure):
            return Closure((str(name), *body.names), body.body, self._pos(name))
        return Closure((str(name),), body, self._pos(name))

    @v_args(meta=True)
    def regions(self, meta, children):
        return children[0] if len(children) == 1 else Regions(tuple(children), self._pos(meta))

    @v_args(meta=True)
    def parallel(self, meta, children):
        return children[0] if len(children) == 1 else Merge(tuple(children), self._pos(meta))

    def group(self, children):
        return children[0]

    def site(self, children):
        (token,) = children
        return SiteTerm(int(token[1:]), self._pos(token))

    def nil(self, children):
        return NilTerm(self._pos(children[0]))

    def empty(self, children):
        return EmptyTerm(self._pos(children[0]))

    def wiring(self, children):
        outer, inner = children
        return WiringTerm(str(outer), str(inner), self._pos(outer))

    def idle_name(self, children):
        (outer,) = children
        return WiringTerm(str(outer), None, self._pos(outer))

    def node_term(self, children):
        node = children[0]
        if len(children) == 2:
            return NodeTerm(node.name, node.control, node.links, children[1], node.pos)
        return node

    def node(self, children):
        name = children[0]
        control = None
        links = None
        for child in children[1:]:
            if isinstance(child, Token):
                control = str(child)
            else:
                links = child
        return NodeTerm(str(name), control, links, None, self._pos(name))

    def links(self, children):
        return tuple(c for c in children if c is not None)

    def link(self, children):
        (token,) = children
        return IDLE if token.type == "IDLE_LINK" else str(token)

    def rule_call(self, children):
        name, *arguments = children
        return str(name), tuple(str(a) for a in arguments if a is not None)

    # model files

    def model(self, children):
        return children

    def active(self, children):
        _, name, arity = children
        return ControlDecl(str(name), int(arity), True, self._pos(name))

    def passive(self, children):
        _, name, arity = children
        return ControlDecl(str(name), int(arity), False, self._pos(name))

    def name_decl(self, children):
        return NameDecl(str(children[1]), "name", self._pos(children[1]))

    def outer_decl(self, children):
        return NameDecl(str(children[1]), "outer", self._pos(children[1]))

    def inner_decl(self, children):
        return NameDecl(str(children[1]), "inner", self._pos(children[1]))

    def parameters(self, children):
        return tuple(str(c) for c in children if c is not None)

    def named_rule(self, children):
        keyword, name, *rest = children
        parameters: tuple[str, ...] = ()
        if len(rest) == 3:
            parameters, redex, reactum = rest
        else:
            redex, reactum = rest
        return RuleDecl(str(name), parameters, redex, reactum, self._pos(keyword))

    @v_args(meta=True)
    def term_statement(self, meta, children):
        if len(children) == 2:
            return RuleDecl(None, (), children[0], children[1], self._pos(meta))
        return ModelTermDecl(children[0], self._pos(meta))

    def property(self, children):
        keyword, name, expr = children
        return PropertyDecl(str(name), expr, self._pos(keyword))

    def check(self, children):
        return CheckDecl(self._pos(children[0]))

    # property expressions

    @v_args(meta=True)
    def p_or(self, meta, children):
        return PBinary("||", children[0], children[1], self._pos(meta))

    @v_args(meta=True)
    def p_and(self, meta, children):
        return PBinary("&&", children[0], children[1], self._pos(meta))

    @v_args(meta=True)
    def p_not(self, meta, children):
        return PNot(children[0], self._pos(meta))

    @v_args(meta=True)
    def p_cmp(self, meta, children):
        left, op, right = children
        return PBinary(str(op), left, right, self._pos(meta))

    def p_int(self, children):
        return PInt(int(children[0]), self._pos(children[0]))

    def p_pred(self, children):
        which, call = children
        return PPred(str(which)[1:], call, self._pos(which))

    @v_args(meta=True)
    def pcall(self, meta, children):
        name = children[0]
        argument = children[1] if len(children) > 1 else None
        return PCall(str(name), argument, self._pos(name))


_READABLE = {
    "NAME": "a name",
    "INT": "a number",
    "SITE": "a site ($0)",
    "NIL": "nil",
    "EMPTY": "ε",
    "IDLE_LINK": "-",
    "PRED": "$pred",
    "CMP": "a comparison",
    "ADD": "+ or -",
    "MUL": "*, / or %",
    "$END": "end of input",
}


def _describe_expected(parser: Lark, expected: set[str]) -> str:
    words = []
    for name in sorted(expected):
        if name in _READABLE:
            words.append(_READABLE[name])
            continue
        try:
            pattern = parser.get_terminal(name).pattern
        except KeyError:
            words.append(name)
            continue
        words.append(f"'{pattern.value}'" if pattern.type == "str" else name)
    return ", ".join(dict.fromkeys(words))


def run_parser(parser: Lark, text: str, start: str | None, source: str, first_line: int = 1):
    """Parse with ``parser``; a refusal becomes a :class:`SourceError` that says where
    and what was expected, in words (``text`` begins at line ``first_line``)."""
    try:
        return parser.parse(text, start=start) if start else parser.parse(text)
    except UnexpectedInput as e:
        raise _refusal(parser, text, source, e, first_line - 1) from None


def _refusal(parser: Lark, text: str, source: str, e: UnexpectedInput, offset: int) -> SourceError:
    if isinstance(e, UnexpectedEOF) or (isinstance(e, UnexpectedToken) and e.token.type == "$END"):
        line, column = _end_position(text)
        expected = _describe_expected(parser, set(e.expected))
        return SourceError(f"unexpected end of input; expected {expected}", Position(source, line + offset, column))
    if isinstance(e, UnexpectedToken):
        expected = _describe_expected(parser, e.expected)
        hint = _hint(text, e)
        message = (
            f"unexpected {e.token.value!r}: {hint}" if hint else f"unexpected {e.token.value!r}; expected {expected}"
        )
    elif isinstance(e, UnexpectedCharacters):
        message = f"unexpected character {e.char!r}"  # lark's text[e.pos_in_stream]
    else:  # any other lark refusal still names its place
        message = str(e).splitlines()[0]
    return SourceError(message, Position(source, e.line + offset, e.column))


def _hint(text: str, e: UnexpectedToken) -> str:
    """What the common mistakes behind a refusal look like, said: ``=`` for ``==``, a
    case with several statements and no braces, a missing ``;``."""
    lines = text.split("\n")
    here = lines[e.line - 1] if 0 < e.line <= len(lines) else ""
    if e.token.value == "=" and "CMP" in e.expected:
        return "to compare, write == (a single = assigns, in a statement: x = e;)"
    if set(e.expected) <= {"CASE", "RBRACE"} and "=>" in here[: e.column - 1]:
        return "a case with more than one statement takes braces (case v => { s1; s2; })"
    if "SEMICOLON" in e.expected and not here[: e.column - 1].strip() and e.line > 1:
        return f"is a ; missing at the end of line {e.line - 1}?"
    return ""


TOO_DEEP = "the text nests deeper than this reader can follow (Python's recursion limit)"


def parse(text: str, start: str, source: str = "<string>", first_line: int = 1):
    """Parse ``text`` from the grammar rule ``start`` (``model``, ``term`` or
    ``rule_call``) into the syntax tree above, or raise :class:`SourceError` with the
    position (``text`` begins at line ``first_line`` of ``source``)."""
    try:
        tree = run_parser(_parser(), text, start, source, first_line)
        return _ToAst(source, first_line).transform(tree)
    except VisitError as e:  # an int too large for a site, for instance
        meta = getattr(e.obj, "meta", None)
        line, column = (meta.line, meta.column) if meta is not None and not meta.empty else (1, 1)
        where = Position(source, line + first_line - 1, column)
        if isinstance(e.orig_exc, RecursionError):
            raise SourceError(TOO_DEEP, where) from None
        raise SourceError(f"cannot read this term: {e.orig_exc}", where) from None
    except RecursionError:
        raise SourceError(TOO_DEEP, Position(source, first_line, 1)) from None


def _end_position(text: str) -> tuple[int, int]:
    lines = text.split("\n")
    # Point after the last non-blank character, where the missing text belongs.
    while len(lines) > 1 and not lines[-1].strip():
        lines.pop()
    last = lines[-1].rstrip()
    return len(lines), len(last) + 1


# ---- printing the syntax tree (as written, with normalised spacing) ----


def format_syntax(term: Term) -> str:
    """The text of a term as written (sibling order kept), with normalised spacing.

    Used for rules and patterns, whose names are resolved only when they are used;
    a bigraph prints with :func:`semantics.bigraphs.terms.format_term`."""
    if isinstance(term, NodeTerm):
        text = term.name if term.control is None else f"{term.name}:{term.control}"
        if term.links is not None:
            text += "[" + ",".join(term.links) + "]"
        if term.body is not None:
            inner = format_syntax(term.body)
            text += f".({inner})" if isinstance(term.body, (Merge, Regions)) else f".{inner}"
        return text
    if isinstance(term, SiteTerm):
        return f"${term.label}"
    if isinstance(term, NilTerm):
        return "nil"
    if isinstance(term, EmptyTerm):
        return "ε"
    if isinstance(term, WiringTerm):
        return f"{term.outer}/{term.inner or ''}"
    if isinstance(term, Merge):
        return " | ".join(format_syntax(t) for t in term.items)
    if isinstance(term, Regions):
        return " || ".join(format_syntax(t) for t in term.items)
    if isinstance(term, Closure):
        body = format_syntax(term.body)
        if isinstance(term.body, (Merge, Regions)):
            body = f"({body})"
        return " ".join(f"/{n}" for n in term.names) + " " + body
    raise AssertionError(term)  # pragma: no cover


def format_property(expr: PropertyExpr) -> str:
    """A BigMC property expression, fully parenthesised where it nests."""
    if isinstance(expr, PCall):
        return f"{expr.function}({format_syntax(expr.argument) if expr.argument is not None else ''})"
    if isinstance(expr, PPred):
        return f"${expr.which}->{format_property(expr.call)}"
    if isinstance(expr, PInt):
        return str(expr.value)
    if isinstance(expr, PNot):
        inner = format_property(expr.operand)
        return f"!{inner}" if isinstance(expr.operand, (PCall, PPred, PNot)) else f"!({inner})"
    left, right = format_property(expr.left), format_property(expr.right)
    if isinstance(expr.left, PBinary) and expr.left.op != expr.op:
        left = f"({left})"
    if isinstance(expr.right, PBinary):
        right = f"({right})"
    return f"{left} {expr.op} {right}"
