"""Reaction rules ``R → R'`` (thesis §2.1, Def 2.5; Fig 3.11; Fig 4.19).

The instantiation map η is the identity: site ``$j`` of R' receives the parameter of site
``$j`` of R (R' may leave a site out, which discards that parameter).  A rule is written
once, as a *template*, and instantiated for one use:

* a named, parametric rule ``MOVE_HOST_TO(loc)`` uses its parameters as nodes (or, in a
  link list, as link names), and ``HOST`` stands for the requesting bigActor's host,
  bound when the rule is used (D7);
* nodes written with an identity match only that node; anonymous nodes match any node
  of their control (D1);
* a link name that the model declares, or that is a link of the current bigraph (an
  outer name in use, not an idle one), matches literally; any other name is a variable
  bound by the match (D2);
* an identified node written without links keeps its links: its ports become variables
  shared by R and R' (so ``MOVE_HOST_TO`` works for hosts of any arity).

Which node of R' *is* which node of R (needed to keep identities through a reaction):
identified nodes by identity; anonymous nodes of one control in the order written (the
k-th ``Smart`` of R is the k-th ``Smart`` of R').  Other nodes of R are deleted and other
nodes of R' created.

    >>> from semantics.bigraphs.bgm import read_model
    >>> m = read_model("%active A : 0; %active B : 0; %rule flip A -> B; A;")
    >>> rule = m.rule("flip").instantiate(m.agent)
    >>> print(rule.redex, "→", rule.reactum)
    A → B
"""

from __future__ import annotations

from collections.abc import Iterable, Iterator, Mapping, Sequence
from dataclasses import dataclass
from functools import cached_property

from semantics.bigraphs.algebra import with_outer_names
from semantics.bigraphs.bigraph import Bigraph, is_anonymous
from semantics.bigraphs.syntax import Closure, Merge, NodeTerm, Regions, SiteTerm, Term
from semantics.bigraphs.terms import Reference, TermReader
from semantics.errors import Position, RuleError, SourceError

HOST = "HOST"


@dataclass(frozen=True)
class Rule:
    """A concrete reaction rule, ready to match: ``redex → reactum``."""

    name: str
    arguments: tuple[str, ...]
    redex: Bigraph
    reactum: Bigraph
    eta: tuple[int, ...]
    """Site k of the reactum receives the parameter of site ``eta[k]`` of the redex."""
    correspondence: Mapping[str, str]
    """Node of the reactum → the node of the redex it is (created nodes are absent)."""
    literal: frozenset[str]
    """The outer names that match literally (D2); the others are variables."""

    @cached_property
    def created(self) -> tuple[str, ...]:
        """The reactum's nodes that are no node of the redex, with an identity written."""
        return tuple(v for v in self.reactum.nodes if v not in self.correspondence and not is_anonymous(v))

    @property
    def label(self) -> str:
        """``MOVE_HOST_TO(street1)``: the rule as a bigActor's control command names it."""
        return f"{self.name}({', '.join(self.arguments)})" if self.arguments else self.name

    def __str__(self) -> str:
        return f"{self.label}: {self.redex} -> {self.reactum}"


@dataclass(frozen=True)
class RuleTemplate:
    """A rule as written: ``%rule NAME(params) redex -> reactum;``."""

    name: str
    parameters: tuple[str, ...]
    redex: Term
    reactum: Term
    position: Position | None = None

    @property
    def uses_host(self) -> bool:
        return any(
            n.name == HOST and n.control is None for n in template_nodes(self.redex) + template_nodes(self.reactum)
        )

    @property
    def link_parameters(self) -> frozenset[str]:
        """The parameters written where links go (they stand for link names)."""
        found: set[str] = set()
        for node in template_nodes(self.redex) + template_nodes(self.reactum):
            found |= set(node.links or ()) & set(self.parameters)
        return frozenset(found)

    def signature_text(self) -> str:
        return f"{self.name}({', '.join(self.parameters)})" if self.parameters else self.name

    def instantiate(
        self,
        agent: Bigraph,
        arguments: Sequence[str] = (),
        *,
        host: str | None = None,
        reader: TermReader | None = None,
        declared: Iterable[str] = (),
    ) -> Rule:
        """The concrete rule for this use, against the current ``agent``.

        ``declared`` are the model's declared names (D2); together with the agent's
        outer names they are the names that match literally.  Raises
        :class:`RuleError` saying which value does not fit."""
        if len(arguments) != len(self.parameters):
            raise RuleError(
                f"{self.signature_text()} takes {len(self.parameters)} argument"
                f"{'' if len(self.parameters) == 1 else 's'}, {len(arguments)} given"
            )
        reader = reader or TermReader(agent.signature)
        references: dict[str, Reference] = {}
        for parameter, argument in zip(self.parameters, arguments, strict=False):
            references[parameter] = Reference(argument, _control_in(agent, argument))
        # A parameter written where a link goes stands for a link name.
        links = dict(zip(self.parameters, arguments, strict=False))
        if self.uses_host:
            if host is None:
                raise RuleError(f"{self.signature_text()} uses HOST, but no host is given")
            if host not in agent:
                raise RuleError(f"the host {host} is not a node of the bigraph")
            references[HOST] = Reference(host, agent.control_name(host))
        # D2: a name the model declares, or a link of the current bigraph (an outer
        # name some point uses: an idle name links nothing), matches literally.
        literal = frozenset(declared) | frozenset(y for y in agent.outer if agent.points(y))
        try:
            redex, reactum = (
                reader.read(
                    side, references=references, any_site_labels=True, unwritten_links="keep", link_arguments=links
                )
                for side in (self.redex, self.reactum)
            )
        except SourceError as e:
            raise RuleError(
                f"{self.signature_text()}: {e.message}" + (f" (at {e.position})" if e.position else "")
            ) from None
        return _concrete(self, tuple(arguments), redex, reactum, literal)


def _control_in(agent: Bigraph, node: str) -> str | None:
    return agent.control_name(node) if node in agent else None


def _concrete(template: RuleTemplate, arguments, redex, reactum, literal: frozenset[str]) -> Rule:
    what = template.signature_text()
    R, R1 = redex.bigraph, reactum.bigraph
    if R.regions != R1.regions:
        raise RuleError(f"{what}: the redex has {R.regions} regions but the reactum {R1.regions}")
    eta = []
    for label in sorted(reactum.site_labels, key=reactum.site_labels.get):
        if label not in redex.site_labels:
            raise RuleError(f"{what}: the reactum's site ${label} is not a site of the redex")
        eta.append(redex.site_labels[label])
    unbound = sorted(R1.outer - R.outer - literal)
    if unbound:
        raise RuleError(
            f"{what}: the reactum's name{'s' if len(unbound) > 1 else ''} {', '.join(unbound)} "
            "is neither linked in the redex nor a name of the model"
        )
    names = R.outer | R1.outer
    R, R1 = with_outer_names(R, names), with_outer_names(R1, names)
    return Rule(
        template.name,
        arguments,
        R,
        R1,
        tuple(eta),
        _correspondence(redex, reactum),
        frozenset(n for n in names if n in literal),
    )


def _correspondence(redex, reactum) -> dict[str, str]:
    R, R1 = redex.bigraph, reactum.bigraph
    found = {v: v for v in R1.nodes if not is_anonymous(v) and v in R}
    waiting: dict[str, list[str]] = {}
    for v in redex.anonymous_order:
        waiting.setdefault(R.control_name(v), []).append(v)
    for v in reactum.anonymous_order:
        queue = waiting.get(R1.control_name(v))
        if queue:
            found[v] = queue.pop(0)
    return found


# ---- checks on the text of a template, at load time ----


def _subterms(term: Term) -> Iterator[Term]:
    """``term`` and every term inside it, in the order written."""
    yield term
    if isinstance(term, NodeTerm) and term.body is not None:
        yield from _subterms(term.body)
    elif isinstance(term, (Merge, Regions)):
        for item in term.items:
            yield from _subterms(item)
    elif isinstance(term, Closure):
        yield from _subterms(term.body)


def template_nodes(term: Term) -> list[NodeTerm]:
    """The node terms of a rule's side, in the order written."""
    return [t for t in _subterms(term) if isinstance(t, NodeTerm)]


def _sites(term: Term) -> list[SiteTerm]:
    return [t for t in _subterms(term) if isinstance(t, SiteTerm)]


def _region_count(term: Term) -> int:
    if isinstance(term, Closure):
        return _region_count(term.body)
    return len(term.items) if isinstance(term, Regions) else 1


def check_template(template: RuleTemplate, reader: TermReader) -> None:
    """What can be checked before a template is used: every node name resolves (to a
    control, a known node, a parameter or HOST), sites and regions agree.  Raises
    :class:`SourceError` at the offending place."""
    stand_ins = {*template.parameters, HOST}
    for node in template_nodes(template.redex) + template_nodes(template.reactum):
        if node.name in stand_ins:
            if node.control is not None:  # `loc:Location`: the control must exist
                reader.control_for(node.control, None if node.links is None else len(node.links), node.pos)
            continue
        ident, control = reader.resolve(node, {})
        arity = reader.control_for(control, None if node.links is None else len(node.links), node.pos).arity
        if ident is None and node.links is None and arity:
            raise SourceError(
                f"node {node.name} has control {control} of arity {arity}: give its "
                f"{arity} link{'s' if arity > 1 else ''} (only identified nodes keep theirs unwritten)",
                node.pos,
            )
    labels = {s.label for s in _sites(template.redex)}
    for side in (template.redex, template.reactum):
        seen: set[int] = set()
        for s in _sites(side):
            if s.label in seen:
                raise SourceError(f"site ${s.label} occurs twice", s.pos)
            seen.add(s.label)
    for s in _sites(template.reactum):
        if s.label not in labels:
            raise SourceError(f"the reactum's site ${s.label} is not a site of the redex", s.pos)
    if _region_count(template.redex) != _region_count(template.reactum):
        raise SourceError(
            f"the redex of {template.name} has {_region_count(template.redex)} regions but its "
            f"reactum {_region_count(template.reactum)}",
            template.position,
        )
