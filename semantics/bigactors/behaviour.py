"""Behaviours of bigActors (Fig 3.12) and expressions of the host language ``e_λ``.

    b   ::= cmd | ready(x) | new(b) | b; b | e_λ | nil
    cmd ::= send(a, v) | observe(q) | control(u) | migrate(h)

A behaviour is a sequence of statements (``b; b``).  The host language is small and
deterministic: assignments, ``if``, ``while``, ``loop``, calls of named behaviours, and
``print``; each of its statements is one ⟨fun⟩ step, except ``loop``, whose unfolding
is only syntax (its body must contain a statement).  The spec language adds sugar that
becomes these statements when it is read (``receive``, ``for``, ``spawn at``).

Every statement carries a *program point* (``pp``), unique in its system: statements
compare and hash by it, which keeps continuations cheap to compare and their
fingerprints stable.

    >>> tick = Print(2, Lit("tick"))
    >>> [str(s) for s in unfold((Loop(1, (tick,)), Nil(3)))]
    ['print("tick")', 'loop {…}', 'nil']
    >>> next_step((Nil(3),)) is None, Print(2, Lit("tock")) == tick
    (True, True)
"""

from __future__ import annotations

from collections.abc import Iterator
from dataclasses import dataclass, field, fields, is_dataclass

from semantics.bigactors.values import Value, show
from semantics.bigraphs.queries import Query
from semantics.errors import Position

# ---- expressions ----


@dataclass(frozen=True)
class Lit:
    value: Value
    pos: Position | None = None

    def __str__(self) -> str:
        return show(self.value)


@dataclass(frozen=True)
class Var:
    name: str
    pos: Position | None = None

    def __str__(self) -> str:
        return self.name


@dataclass(frozen=True)
class SelfName:
    """``self``: the name of the bigActor evaluating it."""

    pos: Position | None = None

    def __str__(self) -> str:
        return "self"


@dataclass(frozen=True)
class ListE:
    items: tuple[Expr, ...]
    pos: Position | None = None

    def __str__(self) -> str:
        return "[" + ", ".join(map(str, self.items)) + "]"


@dataclass(frozen=True)
class TupleE:
    items: tuple[Expr, ...]
    pos: Position | None = None

    def __str__(self) -> str:
        return "(" + ", ".join(map(str, self.items)) + ")"


@dataclass(frozen=True)
class MapE:
    pairs: tuple[tuple[Expr, Expr], ...]
    pos: Position | None = None

    def __str__(self) -> str:
        return "{" + ", ".join(f"{k}: {v}" for k, v in self.pairs) + "}"


@dataclass(frozen=True)
class Lambda:
    """``x => e``, only as an argument of ``filter``, ``map``, ``any``, ``all``."""

    param: str
    body: Expr
    pos: Position | None = None

    def __str__(self) -> str:
        return f"{self.param} => {self.body}"


@dataclass(frozen=True)
class Apply:
    """A call of a built-in function of the host language."""

    function: str
    args: tuple[Expr, ...]
    pos: Position | None = None

    def __str__(self) -> str:
        return f"{self.function}({', '.join(map(str, self.args))})"


@dataclass(frozen=True)
class BinOp:
    op: str
    left: Expr
    right: Expr
    pos: Position | None = None

    def __str__(self) -> str:
        return f"({self.left} {self.op} {self.right})"


@dataclass(frozen=True)
class Not:
    operand: Expr
    pos: Position | None = None

    def __str__(self) -> str:
        return f"!{self.operand}"


@dataclass(frozen=True)
class Index:
    target: Expr
    index: Expr
    pos: Position | None = None

    def __str__(self) -> str:
        return f"{self.target}[{self.index}]"


Expr = Lit | Var | SelfName | ListE | TupleE | MapE | Lambda | Apply | BinOp | Not | Index


# ---- statements ----


@dataclass(frozen=True, eq=False)
class Stmt:
    """A statement at program point ``pp``; equal statements are the same statement."""

    pp: int
    pos: Position | None = field(default=None, kw_only=True)

    def __eq__(self, other: object) -> bool:
        return isinstance(other, Stmt) and other.pp == self.pp

    def __hash__(self) -> int:
        return self.pp


@dataclass(frozen=True, eq=False)
class Send(Stmt):
    to: Expr
    value: Expr

    def __str__(self) -> str:
        return f"send({self.to}, {self.value})"


@dataclass(frozen=True, eq=False)
class Observe(Stmt):
    query: Query

    def __str__(self) -> str:
        return f"observe({self.query})"


@dataclass(frozen=True, eq=False)
class ControlCommand(Stmt):
    rule: str
    args: tuple[Expr, ...]

    def __str__(self) -> str:
        # a link name given to a link parameter is a name, not a string: print it bare
        args = [a.value if isinstance(a, Lit) and isinstance(a.value, str) else str(a) for a in self.args]
        call = f"{self.rule}({', '.join(args)})" if args else self.rule
        return f"control({call})"


@dataclass(frozen=True, eq=False)
class Migrate(Stmt):
    to: Expr

    def __str__(self) -> str:
        return f"migrate({self.to})"


@dataclass(frozen=True, eq=False)
class Ready(Stmt):
    var: str

    def __str__(self) -> str:
        return f"ready({self.var})"


@dataclass(frozen=True, eq=False)
class New(Stmt):
    """``new(b)``; ``bind`` names a variable of the creator that receives the new name."""

    body: tuple[Stmt, ...]
    bind: str | None = None

    def __str__(self) -> str:
        head = f"{self.bind} = new" if self.bind else "new"
        return f"{head}({'; '.join(map(str, self.body))})"


@dataclass(frozen=True, eq=False)
class Assign(Stmt):
    var: str
    expr: Expr

    def __str__(self) -> str:
        return f"{self.var} = {self.expr}"


@dataclass(frozen=True, eq=False)
class If(Stmt):
    cond: Expr
    then: tuple[Stmt, ...]
    otherwise: tuple[Stmt, ...] = ()

    def __str__(self) -> str:
        return f"if {self.cond} {{…}}" + (" else {…}" if self.otherwise else "")


@dataclass(frozen=True, eq=False)
class While(Stmt):
    cond: Expr
    body: tuple[Stmt, ...]

    def __str__(self) -> str:
        return f"while {self.cond} {{…}}"


@dataclass(frozen=True, eq=False)
class Loop(Stmt):
    body: tuple[Stmt, ...]

    def __str__(self) -> str:
        return "loop {…}"


@dataclass(frozen=True, eq=False)
class CallDef(Stmt):
    """A call of a named behaviour: its parameters are bound, its body runs."""

    name: str
    args: tuple[Expr, ...]

    def __str__(self) -> str:
        return f"{self.name}({', '.join(map(str, self.args))})"


@dataclass(frozen=True, eq=False)
class Print(Stmt):
    expr: Expr

    def __str__(self) -> str:
        return f"print({self.expr})"


@dataclass(frozen=True, eq=False)
class Nil(Stmt):
    def __str__(self) -> str:
        return "nil"


FUN_STATEMENTS = (Assign, If, While, CallDef, Print)
"""The statements of e_λ: each is one ⟨fun⟩ step."""


@dataclass(frozen=True)
class Definition:
    """``def name(params) { body }``: a named, possibly recursive, behaviour."""

    name: str
    params: tuple[str, ...]
    body: tuple[Stmt, ...]
    pos: Position | None = None


def subterms(node: object) -> Iterator[object]:
    """``node`` and every value inside it — a dataclass's fields, a tuple's items — at any
    depth, but not the statements a tuple holds (a body: other steps than this one).

        >>> step = Print(0, BinOp("+", Var("x"), Lit(1)))
        >>> [n.name for n in subterms(step) if isinstance(n, Var)]
        ['x']
    """
    yield node
    if isinstance(node, tuple):
        for item in node:
            if not isinstance(item, Stmt):
                yield from subterms(item)
    elif is_dataclass(node) and not isinstance(node, type):
        for f in fields(node):
            yield from subterms(getattr(node, f.name))


def unfold(continuation: tuple[Stmt, ...]) -> tuple[Stmt, ...]:
    """The continuation with leading ``loop``s unfolded (``loop b; k`` = ``b; loop b; k``),
    so that its head is the next step.  A loop's body always holds a statement that is
    not a loop (the reader checks), so this ends."""
    while continuation and isinstance(continuation[0], Loop):
        loop = continuation[0]
        continuation = loop.body + continuation
    return continuation


def next_step(continuation: tuple[Stmt, ...]) -> Stmt | None:
    """The statement the behaviour executes next (None: it is ``nil``)."""
    head = unfold(continuation)
    if not head or isinstance(head[0], Nil):
        return None
    return head[0]
