"""Reading ``.bas`` files ("BigActor system") into :class:`semantics.bigactors.system.System`.

The grammar is ``specs/bas.lark`` (it imports the query grammar).  Reading checks every
name once, when the spec is loaded, so that a run never stops halfway on a typo:
unknown rules, nodes, actors, variables, functions and behaviours, and wrong numbers of
arguments, are errors with ``FILE:LINE:COL``.

Names in expressions are resolved in this order: a variable of the bigActor, a
bigActor of the spec, a node (of the initial bigraph, of the model's declarations, or
of a ``nodes`` line), a control.  Sugar becomes the statements of Fig 3.12:

* ``receive x { case e1 => b1 … case _ => b }`` is ``ready(x); if e1 {b1} else … {b}``
  (no ``case _``: nothing is done with an unmatched message);
* ``for x in e { b }`` is ``_for = e; while !empty(_for) { x = first(_for);
  _for = rest(_for); b }``;
* ``spawn at h { b }`` is ``new { migrate(h); b }``; ``x = new {…}`` and
  ``x = spawn at h {…}`` also bind x, in the creator, to the new bigActor's name.

    >>> system = read_spec('''
    ...   model { %active Room : 0; %active Bot : 1; r0:Room.b0:Bot[w] | r1:Room; }
    ...   bigactor a hosted_at b0 { observe(PARENT(HOST)); ready(where); print(where); }
    ... ''')
    >>> [str(s) for s in system.actors[0].body]
    ['observe(PARENT(HOST))', 'ready(where)', 'print(where)']
"""

from __future__ import annotations

import itertools
from functools import cache
from importlib import resources
from pathlib import Path

from lark import Lark, Token, Tree

import semantics.bigraphs.grammar
from semantics.bigactors.behaviour import (
    Apply,
    Assign,
    BinOp,
    CallDef,
    ControlCommand,
    Definition,
    Expr,
    If,
    Index,
    Lambda,
    ListE,
    Lit,
    Loop,
    MapE,
    Migrate,
    New,
    Nil,
    Not,
    Observe,
    Print,
    Ready,
    SelfName,
    Send,
    Stmt,
    TupleE,
    Var,
    While,
)
from semantics.bigactors.family import Family
from semantics.bigactors.host_language import BUILTINS, EvalError, evaluate
from semantics.bigactors.invariants import CONFIGURATION_FUNCTIONS, Invariant
from semantics.bigactors.system import ActorSpec, Rule, System
from semantics.bigactors.values import ActorName, Atom, ControlName, NodeName
from semantics.bigraphs import sorting as formation
from semantics.bigraphs.bgm import Model, read_model
from semantics.bigraphs.library import BARS
from semantics.bigraphs.locality import Locality
from semantics.bigraphs.queries import ChildrenOf, Host, HostedAt, LinkedTo, ParentOf, Query, parse_query
from semantics.bigraphs.syntax import parse, run_parser
from semantics.errors import Position, RuleError, SourceError
from semantics.logical_space.physical import Connection, EnvironmentEvent, Location, PhysicalModel
from semantics.logical_space.system import SpatialSystem
from semantics.readings import Readings

HIGHER_ORDER = ("filter", "map", "any", "all")


def rules_of(semantics: str) -> tuple[Rule, ...]:
    """The rules of the semantics a spec names (``semantics NAME;``), in its figure's
    order; each imported only when a spec asks for it."""
    if semantics == "actor":
        from semantics.bigactors.actor_rules import RULES
    elif semantics == "logical-space":
        from semantics.logical_space.rules import RULES
    else:
        from semantics.bigactors.rules import RULES
    return RULES


@cache
def _parser() -> Lark:
    grammar_dir = str(Path(semantics.bigraphs.grammar.__file__).parent)
    grammar = resources.files("specs").joinpath("bas.lark")
    with resources.as_file(grammar) as path:
        return Lark.open(str(path), parser="lalr", import_paths=[grammar_dir], propagate_positions=True)


def load_spec(path: str) -> System:
    """Read a ``.bas`` file; a ``model "file.bgm"`` is found next to it."""
    text = _read(Path(path), None)
    return read_spec(text, path, base=Path(path).parent)


def _read(path: Path, at: Position | None) -> str:
    try:
        return path.read_text(encoding="utf-8")
    except FileNotFoundError:
        raise SourceError(f"{path}: no such file", at) from None
    except IsADirectoryError:
        raise SourceError(f"{path}: is a directory, not a file", at) from None
    except UnicodeDecodeError as e:
        raise SourceError(f"{path}: not UTF-8 text (byte {e.start})", at) from None
    except OSError as e:  # worded as checker/loading.py words a file it cannot read
        raise SourceError(f"{path}: cannot read it ({e.strerror})", at) from None


def read_spec(text: str, source: str = "<spec>", *, base: Path | None = None) -> System:
    """Read a spec's text.  Raises :class:`SourceError` at the first problem."""
    tree = run_parser(_parser(), text, "start", source)
    return _Compiler(source, base or Path.cwd()).system(tree)


def _written_out(e: Expr) -> bool:
    """A literal, or a list, tuple or map of them: a value the text gives outright."""
    if isinstance(e, Lit):
        return True
    if isinstance(e, (ListE, TupleE)):
        return all(_written_out(item) for item in e.items)
    if isinstance(e, MapE):
        return all(_written_out(k) and _written_out(v) for k, v in e.pairs)
    return False


def parse_expression(text: str) -> Expr:
    """A host-language expression over literal values only (for tests and examples)."""
    spec = read_spec(f"semantics actor; actor probe {{ value = {text}; }}")
    return spec.actors[0].body[0].expr


class _Compiler:
    def __init__(self, source: str, base: Path) -> None:
        self.source = source
        self.base = base
        self.points = itertools.count()
        self.model: Model | None = None
        self.actor_names: set[str] = set()
        self.definitions: dict[str, tuple[tuple[str, ...], Tree, Position]] = {}
        self.nodes: set[str] = set()
        self.functions: dict | None = None

    def pos(self, item) -> Position:
        if isinstance(item, Token):
            return Position(self.source, item.line, item.column)
        return Position(self.source, item.meta.line, item.meta.column)

    def error(self, message: str, item) -> SourceError:
        return SourceError(message, self.pos(item))

    # -- the file ----------------------------------------------------------------------

    def system(self, tree: Tree) -> System:
        items = tree.children
        name = Path(self.source).stem
        semantics = "bigactor"
        locality = Locality()
        seen: dict[str, Tree] = {}
        for item in items:
            kind = item.data
            if kind in (
                "system_decl",
                "semantics_decl",
                "locality_decl",
                "agent_decl",
                "sorting_decl",
            ) or kind.startswith("model_"):
                key = "model" if kind.startswith("model_") else kind
                if key in seen:
                    raise self.error(
                        f"a second {key.replace('_decl', '')} line (the first is at {self.pos(seen[key])})", item
                    )
                seen[key] = item
            if kind == "system_decl":
                name = str(item.children[0])
            elif kind == "semantics_decl":
                semantics = str(item.children[0])
            elif kind == "model_file":
                path = self.base / _string(item.children[0], self.source)
                self.model = read_model(_read(path, self.pos(item)), str(path))
            elif kind == "model_inline":
                block = item.children[0]
                text = " " * block.column + str(block)[1:-1]
                self.model = read_model(text, self.source, first_line=block.line)
            elif kind == "nodes_decl":
                self.nodes.update(str(n) for n in item.children)
            elif kind == "def_decl":
                def_name, *params, body = item.children
                if str(def_name) in self.definitions:
                    raise self.error(f"behaviour {def_name} is defined twice", item)
                self.definitions[str(def_name)] = (tuple(str(p) for p in params if p is not None), body, self.pos(item))
            elif kind == "actor_decl":
                actor_name = str(item.children[1])
                if actor_name in self.actor_names:
                    raise self.error(f"bigActor {actor_name} is declared twice", item)
                self.actor_names.add(actor_name)
        if "agent_decl" in seen:
            self.model = self.agent(seen["agent_decl"])
        for item in items:
            if item.data == "rules_decl":
                self.library(item)
        if semantics == "actor" and self.model is not None:
            raise self.error("semantics actor has no bigraph: remove the model line", seen["model"])
        if semantics != "logical-space":
            for kind in ("physical_decl", "beta_decl", "environment_decl"):
                for item in items:
                    if item.data == kind:
                        raise self.error(f"{kind.replace('_decl', '')} {{ … }} is for semantics logical-space", item)
        if semantics in ("bigactor", "logical-space") and self.model is None:
            raise SourceError(
                'a bigActor system needs a model (model "file.bgm"; or model { … })', Position(self.source, 1, 1)
            )
        if self.model is not None and self.model.agent is None:
            raise self.error(
                f"the model ({self.model.source}) has no model term: give the initial bigraph there, or with bigraph {{ … }}",
                seen.get("model", tree),
            )
        if self.model is not None:
            self.nodes |= set(self.model.agent.nodes if self.model.agent else ()) | set(self.model.ids)
        families = self.families([item for item in items if item.data == "family_decl"], semantics)
        if "locality_decl" in seen:
            locality = self.locality(seen["locality_decl"])
        definitions = {n: self.definition(n, *d) for n, d in self.definitions.items()}
        actors = [self.actor(item, semantics) for item in items if item.data == "actor_decl"]
        if "sorting_decl" in seen and self.model is None:
            raise self.error("a sorting needs a model", seen["sorting_decl"])
        sorting = self.sorting(seen["sorting_decl"]) if "sorting_decl" in seen else None
        invariants = self.invariants([item for item in items if item.data == "invariant_decl"])
        for item in items:
            if item.data == "option_decl":
                option = str(item.children[0])
                hint = (
                    ": ⟨nil⟩ keeps host(a) by default, as Fig 3.13 writes it (`reading nil = drop-host;` drops it)"
                    if option == "keep_hosts"
                    else ""
                )
                raise self.error(f"unknown option {option}{hint}", item)
        readings = Readings()
        for item in items:
            if item.data == "reading_decl":
                try:
                    readings = readings.choose(str(item.children[0]), str(item.children[1]))
                except ValueError as e:
                    raise self.error(str(e), item) from None
        physical, beta, environment = self.physical_space(items) if semantics == "logical-space" else (None, (), ())
        parts = (name, semantics, self.model, tuple(actors), definitions, locality, self.source, sorting, invariants)
        if semantics == "logical-space":
            return SpatialSystem(
                *parts,
                readings=readings,
                rules=rules_of(semantics),
                physical=physical or PhysicalModel(),
                beta=beta,
                environment=environment,
            )
        return System(*parts, readings=readings, rules=rules_of(semantics), families=families)

    def families(self, items: list[Tree], semantics: str) -> tuple[Family, ...]:
        """``family NAME: LOW..HIGH CONTROL in PLACE, …;``: checked against the model, its
        nodes' names added to those the behaviours may use."""
        found: list[Family] = []
        for item in items:
            if semantics != "bigactor":
                raise self.error(f"family is for semantics bigactor, not {semantics}", item)
            assert self.model is not None and self.model.agent is not None  # checked above for bigactor
            name, low, high, control, *places = (str(t) for t in item.children)
            family = Family(name, control, int(low), int(high), tuple(places), self.pos(item))
            if family.low > family.high:
                raise self.error(f"family {name}: {low}..{high} is empty ({low} > {high})", item)
            signature = self.model.signature
            if control not in signature:
                raise self.error(f"family {name}: {control} is not a control of the model", item)
            if signature[control].arity:
                raise self.error(
                    f"family {name}: {control} has {signature[control].arity} port(s); a family's nodes have none",
                    item,
                )
            for place in places:
                if place not in self.model.agent:
                    raise self.error(f"family {name}: {place} is not a node of the initial bigraph", item)
            clash = sorted(n for n in family.names if n in self.nodes)
            if clash:
                raise self.error(f"family {name}: {', '.join(clash)} is already a node name", item)
            self.nodes.update(family.names)
            found.append(family)
        return tuple(found)

    # -- the physical model (logical-space semantics) -----------------------------------

    def physical_space(self, items: list[Tree]):
        """P, β and the environment events of a logical-space spec.  β defaults to the
        same names (the thesis's footnote 4): a logical name that names a location or
        a connection is interpreted by it; ``beta { l -> p; }`` says otherwise."""
        locations, connections = [], []
        for item in (i for i in items if i.data == "physical_decl"):
            for part in item.children:
                if part.data == "location":
                    locations.append(self.location(part))
                else:
                    connections.append(self.connection(part))
        try:
            P = PhysicalModel.make(locations, connections)
        except ValueError as e:
            raise SourceError(str(e), Position(self.source, 1, 1)) from None
        logical = set(self.model.agent.nodes) | set(self.model.agent.outer)
        beta = {n: n for n in sorted(logical) if n in P.domain}
        for item in (i for i in items if i.data == "beta_decl"):
            for pair in item.children:
                name, place = (str(t) for t in pair.children)
                if name not in logical:
                    raise self.error(f"beta: {name} is neither a node nor a link name of the initial bigraph", pair)
                if place not in P.domain:
                    raise self.error(f"beta: {place} is not a location or connection of the physical model", pair)
                beta[name] = place
        events = []
        for item in (i for i in items if i.data == "environment_decl"):
            for event in item.children:
                events.append(self.event(event, P))
        names = [e.name for e in events]
        twice = sorted({n for n in names if names.count(n) > 1})
        if twice:
            raise SourceError(f"environment: {', '.join(twice)} named twice", Position(self.source, 1, 1))
        return P, tuple(sorted(beta.items())), tuple(events)

    def location(self, part: Tree) -> Location:
        name, shape, *rest = part.children
        coords = [c for c in rest if isinstance(c, Tree)]
        radius = [float(t) for t in rest if isinstance(t, Token)]
        try:
            return Location(
                str(name),
                str(shape),
                tuple((float(a), float(b)) for a, b in (c.children for c in coords)),
                radius[0] if radius else 0.0,
            )
        except ValueError as e:
            raise self.error(str(e), part) from None

    def connection(self, part: Tree) -> Connection:
        if part.data == "connection":
            part = part.children[0]
        name, *members = part.children
        return Connection(str(name), frozenset(str(m) for m in members if m is not None))

    def event(self, event: Tree, P: PhysicalModel) -> EnvironmentEvent:
        name, *args = event.children
        action = event.data.removeprefix("env_")
        if action == "add":
            return EnvironmentEvent(str(name), "add", location=self.location(args[0]))
        if action == "connect":
            return EnvironmentEvent(str(name), "connect", connection=self.connection(args[0]))
        target = str(args[0])
        if action == "move":
            a, b = args[1].children
            return EnvironmentEvent(str(name), "move", target=target, to=(float(a), float(b)))
        return EnvironmentEvent(str(name), action, target=target)

    def invariants(self, items: list[Tree]) -> tuple[Invariant, ...]:
        found: dict[str, Invariant] = {}
        self.functions = {**{k: v[0] for k, v in BUILTINS.items()}, **CONFIGURATION_FUNCTIONS}
        try:
            for item in items:
                name, expr = item.children
                if str(name) in found:
                    raise self.error(f"invariant {name} is defined twice", item)
                found[str(name)] = Invariant(str(name), self.expr(expr, set()), self.pos(item))
        finally:
            self.functions = None
        return tuple(found.values())

    def sorting(self, item: Tree) -> formation.PlaceSorting:
        """``sorting { … }`` (Def 2.2): a sort per control, and the formation rules."""
        sort_of: dict[str, str] = {}
        rules: list = []
        roots = None
        for part in item.children:
            lists = [[str(n) for n in t.children] for t in part.children if isinstance(t, Tree)]
            if part.data == "sort_of":
                sort = str(part.children[-1])
                for control in lists[0]:
                    if control not in self.model.signature:
                        raise self.error(f"sorting: {control} is not a control of the model", part)
                    sort_of[control] = sort
            elif part.data == "atomic":
                rules.append(formation.Atomic(lists[0]))
            elif part.data == "children_of":
                rules.append(formation.MayContain(lists[0], lists[1]))
            elif part.data == "parents_of":
                places = lists[1]
                rules.append(formation.MayBeIn(lists[0], [p for p in places if p != "region"], root="region" in places))
            elif part.data == "linked_to":
                count, target = part.children[1], part.children[2]
                rules.append(formation.MustLink(lists[0], str(target), int(count)))
            else:  # roots
                roots = [frozenset(lists[0])]
        unsorted = sorted(set(self.model.signature) - set(sort_of))
        if unsorted:
            raise self.error(f"sorting: no sort for {', '.join(unsorted)}", item)
        return formation.PlaceSorting(sort_of, rules, roots)

    def agent(self, item: Tree) -> Model:
        """``bigraph { TERM }``: the initial bigraph, read with the model's signature."""
        if self.model is None:
            raise self.error("bigraph { … } needs a model line before it (for the signature and rules)", item)
        block = item.children[0]
        text = " " * block.column + str(block)[1:-1]
        reader = self.model.reader()
        agent = reader.read(parse(text, "term", self.source, block.line), names=self.model.names).bigraph
        if not agent.is_ground():
            raise self.error("the initial bigraph must be ground: no sites, no inner names", item)
        return self.model.with_agent(agent)

    def library(self, item: Tree) -> None:
        name = str(item.children[0])
        if name != "bars":
            raise self.error(f"unknown rule library {name} (known: bars)", item)
        if self.model is None:
            raise self.error("rules bars; needs a model line before it", item)
        try:
            self.model = self.model.with_library(BARS)
        except RuleError as e:
            raise self.error(str(e), item) from None

    def definition(self, name: str, params: tuple[str, ...], body: Tree, pos: Position) -> Definition:
        scope = set(params) | _assigned(body)
        return Definition(name, params, self.block(body, scope), pos)

    def actor(self, item: Tree, semantics: str) -> ActorSpec:
        kind, name_token, *rest = item.children
        name = str(name_token)
        body = rest[-1]
        host = None
        locality = None
        env: dict = {}
        scope = _assigned(body)
        for part in rest[:-1]:
            if part.data == "hosting":
                host = str(part.children[0])
            elif part.data == "locality_clause":
                locality = self.locality(part)
            elif part.data == "with_clause":
                for binding in part.children:
                    var, expr = binding.children
                    value_expr = self.expr(expr, set(env))
                    try:
                        env[str(var)] = evaluate(value_expr, env, name)
                    except EvalError as e:
                        raise self.error(f"{var} = {value_expr}: {e}", binding) from None
        scope |= set(env)
        if semantics in ("bigactor", "logical-space"):
            if str(kind) != "bigactor":
                raise self.error(f"in semantics {semantics}, {name} must be a `bigactor … hosted_at NODE`", item)
            if host is None:
                raise self.error(f"bigActor {name} needs a host: bigactor {name} hosted_at NODE", item)
            if host not in self.model.agent:
                raise self.error(f"{name} is hosted at {host}, which is not a node of the initial bigraph", item)
        elif str(kind) != "actor" or host is not None or locality is not None:
            raise self.error(f"in semantics actor, {name} is a plain `actor` with no host and no locality", item)
        return ActorSpec(name, host, tuple(env.items()), self.block(body, scope), locality, self.pos(item))

    # -- statements --------------------------------------------------------------------

    def block(self, tree: Tree, scope: set[str]) -> tuple[Stmt, ...]:
        found: list[Stmt] = []
        for child in tree.children:
            found += self.statement(child, scope)
        return tuple(found)

    def point(self) -> int:
        return next(self.points)

    def statement(self, tree: Tree, scope: set[str]) -> list[Stmt]:
        kind = tree.data
        at = self.pos(tree)
        c = tree.children
        if kind == "send":
            return [Send(self.point(), self.expr(c[0], scope), self.expr(c[1], scope), pos=at)]
        if kind == "observe":
            return [Observe(self.point(), self.query(c[0]), pos=at)]
        if kind == "control":
            rule, args = self.rule_call(c[0], scope)
            return [ControlCommand(self.point(), rule, args, pos=at)]
        if kind == "migrate":
            return [Migrate(self.point(), self.expr(c[0], scope), pos=at)]
        if kind == "ready":
            return [Ready(self.point(), str(c[0]), pos=at)]
        if kind == "assign":
            return [Assign(self.point(), str(c[0]), self.expr(c[1], scope), pos=at)]
        if kind == "print":
            return [Print(self.point(), self.expr(c[0], scope), pos=at)]
        if kind == "nil":
            return [Nil(self.point(), pos=at)]
        if kind == "call":
            return [self.call(c[0], [a for a in c[1:] if a is not None], scope, tree)]
        if kind in ("new", "new_bound"):
            bind = str(c[0]) if kind == "new_bound" else None
            return [New(self.point(), self.block(c[-1], scope | _assigned(c[-1])), bind, pos=at)]
        if kind in ("spawn", "spawn_bound"):
            bind = str(c[0]) if kind == "spawn_bound" else None
            where = c[-2]
            body = self.block(c[-1], scope | _assigned(c[-1]))
            return [
                New(
                    self.point(),
                    (Migrate(self.point(), self.expr(where, scope), pos=self.pos(where)), *body),
                    bind,
                    pos=at,
                )
            ]
        if kind == "if_stmt":
            return [self.if_(tree, scope)]
        if kind == "while_":
            return [While(self.point(), self.expr(c[0], scope), self.block(c[1], scope), pos=at)]
        if kind == "loop":
            body = self.block(c[0], scope)
            if not _has_step(body):
                raise self.error("a loop needs a statement in its body (it would unfold forever)", tree)
            return [Loop(self.point(), body, pos=at)]
        if kind == "for_":
            return self.for_(tree, scope)
        if kind == "receive":
            return self.receive(tree, scope)
        raise AssertionError(kind)  # pragma: no cover - the grammar has no other statement

    def if_(self, tree: Tree, scope: set[str]) -> If:
        cond, then, *otherwise = tree.children
        rest: tuple[Stmt, ...] = ()
        if otherwise and otherwise[0] is not None:
            branch = otherwise[0]
            rest = (self.if_(branch, scope),) if branch.data == "if_stmt" else self.block(branch, scope)
        return If(self.point(), self.expr(cond, scope), self.block(then, scope), rest, pos=self.pos(tree))

    def for_(self, tree: Tree, scope: set[str]) -> list[Stmt]:
        var, collection, body = tree.children
        at = self.pos(tree)
        hidden = f"_for{self.point()}"
        items = Var(hidden, at)
        loop_body = (
            Assign(self.point(), str(var), Apply("first", (items,), at), pos=at),
            Assign(self.point(), hidden, Apply("rest", (items,), at), pos=at),
            *self.block(body, scope),
        )
        return [
            Assign(self.point(), hidden, self.expr(collection, scope), pos=at),
            While(self.point(), Not(Apply("empty", (items,), at), at), loop_body, pos=at),
        ]

    def receive(self, tree: Tree, scope: set[str]) -> list[Stmt]:
        var, *cases = tree.children
        ready = Ready(self.point(), str(var), pos=self.pos(tree))
        branches: list[tuple[Expr | None, tuple[Stmt, ...], Tree]] = []
        for case in cases:
            guard, action = case.children
            if branches and branches[-1][0] is None:
                raise self.error("case _ matches every message: it must be the last case", branches[-1][2])
            body = self.block(action, scope) if action.data == "block" else tuple(self.statement(action, scope))
            test = None if isinstance(guard, Token) and guard.type == "ANY" else self.expr(guard, scope)
            branches.append((test, body, case))
        chain: tuple[Stmt, ...] = ()
        for test, body, case in reversed(branches):
            chain = body if test is None else (If(self.point(), test, body, chain, pos=self.pos(case)),)
        return [ready, *chain]

    def call(self, name_token: Token, args: list, scope: set[str], tree: Tree) -> Stmt:
        name = str(name_token)
        if name not in self.definitions:
            known = ", ".join(sorted(self.definitions)) or "none"
            raise self.error(f"unknown behaviour {name}() (defined: {known})", tree)
        params = self.definitions[name][0]
        if len(args) != len(params):
            raise self.error(
                f"{name} takes {len(params)} argument{'s' if len(params) != 1 else ''}, {len(args)} given", tree
            )
        return CallDef(self.point(), name, tuple(self.expr(a, scope) for a in args), pos=self.pos(tree))

    def rule_call(self, tree: Tree, scope: set[str]) -> tuple[str, tuple[Expr, ...]]:
        name_token, *args = tree.children
        args = [a for a in args if a is not None]
        name = str(name_token)
        if self.model is None:
            raise self.error("control needs a model with rules", tree)
        templates = {t.name: t for t in self.model.templates}
        if name not in templates:
            known = ", ".join(t.signature_text() for t in self.model.templates) or "none"
            raise self.error(f"unknown rule {name} (rules: {known})", tree)
        template = templates[name]
        if len(args) != len(template.parameters):
            raise self.error(
                f"{template.signature_text()} takes {len(template.parameters)} argument"
                f"{'s' if len(template.parameters) != 1 else ''}, {len(args)} given",
                tree,
            )
        links = template.link_parameters
        compiled = []
        for parameter, arg in zip(template.parameters, args, strict=False):
            if (
                parameter in links
                and isinstance(arg, Tree)
                and arg.data == "name"
                and str(arg.children[0]) not in scope
            ):
                compiled.append(Lit(str(arg.children[0]), self.pos(arg)))  # a link name
            else:
                compiled.append(self.expr(arg, scope))
        return name, tuple(compiled)

    # -- queries -----------------------------------------------------------------------

    def locality(self, tree: Tree) -> Locality:
        parts = tree.children
        if len(parts) == 1 and isinstance(parts[0], Token) and parts[0].type == "EVERYWHERE":
            return Locality(everywhere=True)
        return Locality(tuple(self.query(q) for q in parts))

    def query(self, tree: Tree) -> Query:
        kind = tree.data.split("__")[-1]
        if kind == "host":
            return Host()
        inner = self.query(tree.children[0])
        return {"parent": ParentOf, "children": ChildrenOf, "linked_to": LinkedTo, "hosted_at": HostedAt}[kind](inner)

    # -- expressions -------------------------------------------------------------------

    def expr(self, tree, scope: set[str]) -> Expr:
        if isinstance(tree, Token):  # pragma: no cover - every expression is a tree
            raise AssertionError(tree)
        kind = tree.data
        at = self.pos(tree)
        c = tree.children
        if kind == "int_":
            if len(c[0]) > MAX_DIGITS:  # reading the digits is quadratic in their number
                raise self.error(f"an integer literal of {len(c[0])} digits: at most {MAX_DIGITS} are read", tree)
            return Lit(int(c[0]), at)
        if kind == "string":
            return Lit(_string(c[0], self.source), at)
        if kind == "atom":
            return Lit(Atom(str(c[0])[1:]), at)
        if kind in ("true", "false"):
            return Lit(kind == "true", at)
        if kind == "self_":
            return SelfName(at)
        if kind == "name":
            return self.name(c[0], scope)
        if kind == "list_":
            return ListE(tuple(self.expr(e, scope) for e in c if e is not None), at)
        if kind == "tuple_":
            return TupleE(tuple(self.expr(e, scope) for e in c), at)
        if kind == "map_":
            pairs = [p for p in c if p is not None]
            return MapE(tuple((self.expr(p.children[0], scope), self.expr(p.children[1], scope)) for p in pairs), at)
        if kind == "binop":
            return self.known(BinOp(str(c[1]), self.expr(c[0], scope), self.expr(c[2], scope), at), tree)
        if kind == "not_":
            return self.known(Not(self.expr(c[0], scope), at), tree)
        if kind == "negate":
            return self.known(BinOp("-", Lit(0, at), self.expr(c[0], scope), at), tree)
        if kind == "index":
            return self.known(Index(self.expr(c[0], scope), self.expr(c[1], scope), at), tree)
        if kind == "apply":
            return self.apply(tree, scope)
        if kind == "lambda_":
            raise self.error("a function x => … can only be the second argument of filter, map, any or all", tree)
        raise AssertionError(kind)  # pragma: no cover

    def known(self, operation: BinOp | Not | Index, tree: Tree) -> Expr:
        """An operator whose operands are all written out (literals, names of nodes) has
        one value whatever the run: if it has none (``"a" + 1``), that is said now, not
        when a run gets there and waits for ever."""
        operands = (
            (operation.left, operation.right)
            if isinstance(operation, BinOp)
            else (operation.operand,)
            if isinstance(operation, Not)
            else (operation.target, operation.index)
        )
        if all(_written_out(e) for e in operands):
            try:
                evaluate(operation, {}, "<spec>")
            except EvalError as e:
                raise self.error(f"{operation}: {e}", tree) from None
        return operation

    def apply(self, tree: Tree, scope: set[str]) -> Expr:
        name_token, *args = tree.children
        args = [a for a in args if a is not None]
        name = str(name_token)
        functions = self.functions or {k: v[0] for k, v in BUILTINS.items()}
        if name not in functions:
            raise self.error(f"unknown function {name}() (functions: {', '.join(sorted(functions))})", tree)
        arity = functions[name]
        if name == "observe" and len(args) == 2:
            query = args[1]
            if query.data != "string":
                raise self.error("observe()'s second argument is a query, written as a string", query)
            try:
                parse_query(_string(query.children[0], self.source))
            except SourceError as e:
                raise self.error(f"observe(): {e.message}", query) from None
        if len(args) not in arity:
            wanted = " or ".join(str(n) for n in sorted(arity))
            raise self.error(
                f"{name}() takes {wanted} argument{'s' if max(arity) != 1 else ''}, {len(args)} given", tree
            )
        compiled = []
        for k, arg in enumerate(args):
            if name in HIGHER_ORDER and k == 1:
                if arg.data != "lambda_":
                    raise self.error(f"{name}()'s second argument is a function: x => …", arg)
                param, body = arg.children
                compiled.append(Lambda(str(param), self.expr(body, scope | {str(param)}), self.pos(arg)))
            else:
                compiled.append(self.expr(arg, scope))
        return Apply(name, tuple(compiled), self.pos(tree))

    def name(self, token: Token, scope: set[str]) -> Expr:
        name = str(token)
        at = self.pos(token)
        if name in scope:
            return Var(name, at)
        if name in self.actor_names:
            return Lit(ActorName(name), at)
        if name in self.nodes:
            return Lit(NodeName(name), at)
        if self.model is not None and name in self.model.signature:
            return Lit(ControlName(name), at)
        raise SourceError(f"unknown name {name}: not a variable, bigActor, node or control", at)


MAX_DIGITS = 4300
"""The longest integer literal a spec may write (Python's own guard for text → int);
computed numbers may grow longer."""

ESCAPES = {'"': '"', "\\": "\\", "n": "\n", "t": "\t", "r": "\r", "/": "/"}


def _string(token: Token, source: str) -> str:
    """A string literal's text.  ``\\"``, ``\\\\``, ``\\n``, ``\\t``, ``\\r``, ``\\/`` and
    ``\\uXXXX`` are escapes; any other character stands for itself (a TAB too).  A
    SourceError, at the escape, for a backslash that starts none of these."""
    text, out, k = str(token)[1:-1], [], 0
    while k < len(text):
        if text[k] != "\\":
            out.append(text[k])
            k += 1
            continue
        escape = text[k + 1 : k + 2]
        digits = text[k + 2 : k + 6]
        if escape in ESCAPES:
            out.append(ESCAPES[escape])
            k += 2
        elif escape == "u" and len(digits) == 4 and all(c in "0123456789abcdefABCDEF" for c in digits):
            out.append(chr(int(digits, 16)))
            k += 6
        else:
            at = Position(source, token.line or 1, (token.column or 1) + k + 1)
            known = '\\" \\\\ \\n \\t \\r \\/ \\uXXXX'
            raise SourceError(f"\\{escape} is not an escape of a string (known: {known})", at)
    return "".join(out)


def _assigned(tree) -> set[str]:
    """Every variable a block assigns (anywhere inside it): assignments, ready,
    receive, for, and the names bound by new and spawn."""
    found: set[str] = set()
    if not isinstance(tree, Tree):
        return found
    kind = tree.data
    if kind in ("assign", "ready", "receive", "for_", "new_bound", "spawn_bound"):
        found.add(str(tree.children[0]))
    for child in tree.children:
        found |= _assigned(child)
    return found


def _has_step(body: tuple[Stmt, ...]) -> bool:
    return any(not isinstance(s, Loop) or _has_step(s.body) for s in body)
