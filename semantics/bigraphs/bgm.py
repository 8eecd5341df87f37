"""BGM model files: a signature, names, reaction rules, one agent and properties.

The format is BigMC's (``tests/corpus/bigmc/README.md``), as the original BigActor
runtime also wrote it:

* ``%active C : n;`` / ``%passive C : n;`` declare controls (D1: no reaction inside a
  passive node).  In files that follow BARS's convention — every declaration written
  ``id_Control`` — a declaration declares the node id and its control, unless the
  file is read with BigMC's reading (``bigmc=True``), where the token is one control;
* ``%name x;`` / ``%outer x;`` declare link names (they match literally in rules, D2);
* ``%rule NAME redex -> reactum;`` or ``redex -> reactum;`` (named ``r_0, r_1, …``), and
  this project's parametric form ``%rule MOVE_HOST_TO(loc) … ;`` with ``HOST``;
* one model term ``T;``, the agent;  ``%property NAME expr;``;  ``%check``.

A file without declarations has its controls inferred from its terms.

    >>> m = read_model("%active a : 0; %active b : 0; a.b; a.$0 -> b.$0;")
    >>> print(m.agent)
    a.b
    >>> [t.name for t in m.templates]
    ['r_0']
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field, replace

from semantics.bigraphs.bigraph import Bigraph, is_anonymous
from semantics.bigraphs.rules import Rule, RuleTemplate, check_template
from semantics.bigraphs.signature import Control, Signature
from semantics.bigraphs.syntax import (
    CheckDecl,
    ControlDecl,
    ModelTermDecl,
    NameDecl,
    PBinary,
    PCall,
    PNot,
    PPred,
    PropertyDecl,
    PropertyExpr,
    RuleDecl,
    format_property,
    format_syntax,
    parse,
)
from semantics.bigraphs.terms import TermReader, format_term
from semantics.errors import Position, RuleError, SourceError, remembered


@dataclass(frozen=True)
class Model:
    """A bigraphical reactive system as a file describes it (Def 2.5)."""

    source: str
    signature: Signature
    names: frozenset[str]
    """Declared link names (``%name``, ``%outer``)."""
    templates: tuple[RuleTemplate, ...]
    agent: Bigraph | None
    properties: tuple[PropertyDecl, ...]
    ids: Mapping[str, str]
    """Node identities the model knows (its agent's and its declarations'), to controls."""
    declared_ids: Mapping[str, str]
    """The identities declared BARS-style (``%active u0_UAV : 1;``), to controls."""
    bigmc: bool
    """Read with BigMC's reading of ``id_Control`` tokens."""
    check: bool
    """Whether the file asks for ``%check``."""
    _uses: dict = field(init=False, repr=False, compare=False)
    _last_in_use: tuple[Bigraph, frozenset[str]] | None = field(init=False, repr=False, compare=False)

    def __post_init__(self) -> None:
        # Instantiated rules by everything an instantiation depends on (see use()).
        object.__setattr__(self, "_uses", {})
        object.__setattr__(self, "_last_in_use", None)

    def with_agent(self, agent: Bigraph) -> Model:
        """The same model with another initial bigraph (its node ids become known)."""
        ids = {**self.ids, **{v: agent.control_name(v) for v in agent.nodes if not is_anonymous(v)}}
        return replace(self, agent=agent, ids=ids)

    def with_library(self, library: Mapping) -> Model:
        """The model with the rules of a library too (``rules bars;``)."""
        clash = sorted(name for name in library if any(t.name == name for t in self.templates))
        if clash:
            raise RuleError(f"{', '.join(clash)}: both a rule of {self.source} and of the library")
        return replace(self, templates=self.templates + tuple(library.values()))

    def reader(self) -> TermReader:
        """A reader of further terms in this model's vocabulary (rules, log lines)."""
        return TermReader(self.signature, ids=self.ids, bigmc=self.bigmc)

    def use(self, name: str, arguments: tuple[str, ...], agent: Bigraph, host: str | None) -> Rule:
        """The rule ``name(arguments)`` instantiated against ``agent`` for ``host``,
        remembered: an instantiation depends only on the controls of the nodes it
        names and on which outer names are in use (D2), so equal keys give equal rules."""

        def control(node: str | None) -> str | None:
            return agent.control_name(node) if node is not None and node in agent else None

        in_use = self.names_in_use(agent)
        key = (name, arguments, host, control(host), tuple(control(a) for a in arguments), in_use)
        found = self._uses.get(key)
        if found is None:
            try:
                found = self.rule(name).instantiate(
                    agent, arguments, host=host, reader=self.reader(), declared=self.names
                )
            except RuleError as e:
                found = remembered(e)
            if len(self._uses) > 10_000:
                self._uses.clear()
            self._uses[key] = found
        if isinstance(found, RuleError):
            raise remembered(found)
        return found

    def names_in_use(self, agent: Bigraph) -> frozenset[str]:
        """The agent's outer names that some point is linked to (D2), for the last agent
        asked about: every rule is instantiated against the same state in turn."""
        last = self._last_in_use
        if last is None or last[0] is not agent:
            last = (agent, agent.outer.intersection(agent.linked()))
            object.__setattr__(self, "_last_in_use", last)
        return last[1]

    def rule(self, name: str) -> RuleTemplate:
        for template in self.templates:
            if template.name == name:
                return template
        known = ", ".join(t.signature_text() for t in self.templates) or "none"
        raise RuleError(f"{self.source} has no rule {name} (its rules: {known})")

    def instantiate(self, call: str, agent: Bigraph | None = None, host: str | None = None) -> Rule:
        """The rule named by ``call`` (``MOVE_HOST_TO(street1)``) against ``agent``."""
        try:
            name, arguments = parse(call, "rule_call", "<rule>")
        except SourceError as e:
            raise RuleError(f"cannot read the rule {call!r}: {e.message}") from None
        agent = agent if agent is not None else self.agent
        if agent is None:
            raise RuleError(f"{self.source} has no model term to react on")
        return self.rule(name).instantiate(agent, arguments, host=host, reader=self.reader(), declared=self.names)

    def rules(self, agent: Bigraph | None = None) -> list[Rule]:
        """The rules that need no arguments and no host, against ``agent``."""
        agent = agent if agent is not None else self.agent
        templates = [t for t in self.templates if not t.parameters and not t.uses_host]
        if not templates:
            return []
        if agent is None:
            raise RuleError(f"{self.source} has no model term to react on")
        return [t.instantiate(agent, reader=self.reader(), declared=self.names) for t in templates]


def read_model(text: str, source: str = "<string>", *, bigmc: bool = False, first_line: int = 1) -> Model:
    """Read a model file's text (which begins at line ``first_line`` of ``source``).
    Raises :class:`SourceError` at the first problem."""
    statements = parse(text, "model", source, first_line)
    declarations = [s for s in statements if isinstance(s, ControlDecl)]
    bars = not bigmc and bool(declarations) and all("_" in d.name.strip("_") for d in declarations)
    controls: dict[str, tuple[Control, Position]] = {}
    ids: dict[str, str] = {}  # BARS-style declared identities
    for d in declarations:
        name = d.name
        if bars:
            ident, name = d.name.rsplit("_", 1)
            ids[ident] = name
        control = Control(name, d.arity, d.active)
        known = controls.get(name)
        if known is not None and known[0] != control:
            raise SourceError(
                f"control {name} is declared as {_declared(control)} here but as {_declared(known[0])} at {known[1]}",
                d.pos,
            )
        controls[name] = (control, d.pos)

    names: set[str] = set()
    for s in statements:
        if isinstance(s, NameDecl):
            if s.kind == "inner":
                raise SourceError("%inner: the agent of a model is ground, it has no inner names", s.pos)
            names.add(s.name)

    signature = Signature(c for c, _ in controls.values()) if declarations else None
    reader = TermReader(signature, ids=ids, bigmc=bigmc)

    terms = [s for s in statements if isinstance(s, ModelTermDecl)]
    if len(terms) > 1:
        raise SourceError(f"a second model term (the first is at {terms[0].pos})", terms[1].pos)
    agent = None
    if terms:
        built = reader.read(terms[0].term, names=names)
        agent = built.bigraph
        if agent.sites or agent.inner:
            raise SourceError(
                "the model term must be ground: it has " + ("sites" if agent.sites else "inner names"),
                terms[0].pos,
            )
        reader.ids.update({v: agent.control_name(v) for v in built.positions if v in agent and not is_anonymous(v)})

    templates: list[RuleTemplate] = []
    unnamed = 0
    for s in statements:
        if not isinstance(s, RuleDecl):
            continue
        if s.name is None:
            name = f"r_{unnamed}"
            unnamed += 1
        else:
            name = s.name
        if any(t.name == name for t in templates):
            raise SourceError(f"rule {name} is defined twice", s.pos)
        template = RuleTemplate(name, s.parameters, s.redex, s.reactum, s.pos)
        check_template(template, reader)
        templates.append(template)

    properties = tuple(s for s in statements if isinstance(s, PropertyDecl))
    for p in properties:
        _check_property(p.expr, reader)

    final = reader.signature
    if agent is not None and agent.signature != final:
        agent = Bigraph.trusted(
            final,
            dict(agent._control),
            dict(agent._parent),
            dict(agent._ports),
            agent._site_parent,
            agent.regions,
            agent.outer,
            agent.edges,
            dict(agent.inner),
        )
    model = Model(
        source,
        final,
        frozenset(names),
        tuple(templates),
        agent,
        properties,
        dict(reader.ids),
        dict(ids) if bars else {},
        bigmc,
        any(isinstance(s, CheckDecl) for s in statements),
    )
    if agent is not None:
        for template in templates:
            if template.parameters or template.uses_host:
                continue
            try:
                template.instantiate(agent, reader=model.reader(), declared=model.names)
            except RuleError as e:
                raise SourceError(str(e), template.position) from None
    return model


def _declared(control: Control) -> str:
    return f"{'%active' if control.active else '%passive'} {control.name} : {control.arity}"


_PROPERTY_FUNCTIONS = {"terminal": 0, "size": 0, "empty": 0, "matches": 1, "equal": 1}


def _check_property(expr: PropertyExpr, reader: TermReader) -> None:
    """Property functions exist and take what they are given; their terms read."""
    if isinstance(expr, PBinary):
        _check_property(expr.left, reader)
        _check_property(expr.right, reader)
    elif isinstance(expr, PNot):
        _check_property(expr.operand, reader)
    elif isinstance(expr, PPred):
        _check_property(expr.call, reader)
    elif isinstance(expr, PCall):
        wanted = _PROPERTY_FUNCTIONS.get(expr.function)
        if wanted is None:
            raise SourceError(
                f"unknown property function {expr.function}() (known: "
                + ", ".join(f"{f}()" for f in _PROPERTY_FUNCTIONS)
                + ")",
                expr.pos,
            )
        given = 0 if expr.argument is None else 1
        if given != wanted:
            raise SourceError(f"{expr.function}() takes {'a term' if wanted else 'no argument'}", expr.pos)
        if expr.argument is not None:
            reader.read(expr.argument, any_site_labels=True, unwritten_links="any")


def format_model(model: Model, *, bars: bool = False) -> str:
    """The model as a normalised file: declarations, names, rules, the agent (siblings
    sorted), properties.  It reads back as the same model."""
    lines = []
    covered = set(model.declared_ids.values())
    for ident, control in sorted(model.declared_ids.items()):
        lines.append(f"{_declared(model.signature[control]).replace(' ' + control + ' ', f' {ident}_{control} ', 1)};")
    for declared in model.signature.values():
        if declared.name not in covered:
            lines.append(f"{_declared(declared)};")
    lines += [f"%name {name};" for name in sorted(model.names)]
    for t in model.templates:
        head = f"%rule {t.signature_text()} " if t.parameters else f"%rule {t.name} "
        lines.append(f"{head}{format_syntax(t.redex)} -> {format_syntax(t.reactum)};")
    if model.agent is not None:
        lines.append(f"{format_term(model.agent, bars=bars)};")
    lines += [f"%property {p.name} {format_property(p.expr)};" for p in model.properties]
    if model.check:
        lines.append("%check;")
    return "\n".join(lines) + "\n"
