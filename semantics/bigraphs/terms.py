"""Bigraph terms: reading BGM text into bigraphs, and printing bigraphs as BGM text.

The term language is Fig 4.14's (``.`` nesting, ``|`` merge, ``||`` regions, ``$n`` sites,
``nil``), with BigMC's ``-`` for an unlinked port, and Milner's closure ``/e`` and
wirings ``y/x``, ``y/`` so that every bigraph has a term (the printer's output always
reads back as an equal bigraph).  Node forms follow D1:

* ``id:Control`` — a node with an identity;
* ``Control`` — an anonymous node, when ``Control`` is a declared control;
* ``id`` — the node with that identity, when the reader knows it (a spec's node, a rule
  parameter, ``HOST``);
* ``id_Control`` — BARS's form, read as ``id:Control``; with the *BigMC reading*
  (``bigmc=True``) the whole token is a control instead, as BigMC read it.

    >>> b = parse_term("street2:Street[road].sp:Smart[e] | street3:Street[road]")
    >>> sorted(b.nodes), sorted(b.outer)
    (['sp', 'street2', 'street3'], ['e', 'road'])
    >>> print(b)
    street2:Street[road].sp:Smart[e] | street3:Street[road]

With no signature the controls are inferred from the term (each control's arity is the
number of links it is written with, the same everywhere).
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping
from dataclasses import dataclass

from semantics.bigraphs.algebra import fresh_names
from semantics.bigraphs.bigraph import Bigraph, Parent, Port, Region, Site, is_anonymous
from semantics.bigraphs.signature import Control, Signature, is_name
from semantics.bigraphs.syntax import (
    IDLE,
    Closure,
    EmptyTerm,
    Merge,
    NilTerm,
    NodeTerm,
    Regions,
    SiteTerm,
    Term,
    WiringTerm,
    parse,
)
from semantics.errors import BigraphError, Position, SourceError


@dataclass(frozen=True)
class Reference:
    """A node a term may name without its control: ``HOST``, a rule parameter, a
    node of the model.  ``control`` is the node's control when it is known."""

    node: str
    control: str | None = None


@dataclass
class Built:
    """A bigraph read from a term, with what the reader learned on the way."""

    bigraph: Bigraph
    site_labels: dict[int, int]
    """``$label`` written in the term → site index in the bigraph."""
    positions: dict[str, Position]
    """Where each node was written."""
    anonymous_order: list[str]
    """Anonymous nodes in the order they were written (for rule correspondence)."""


class TermReader:
    """Reads terms into bigraphs under one signature and one reading of names (D1).

    ``signature=None`` infers the controls; :attr:`signature` then holds what was
    learned so far, so one reader can read several terms (the lines of a log, a model
    and its rules) and keep the arities consistent across them."""

    def __init__(
        self,
        signature: Signature | None = None,
        *,
        ids: Mapping[str, str] | None = None,
        bigmc: bool = False,
    ) -> None:
        self.inferring = signature is None
        self._controls: dict[str, Control] = dict(signature.items()) if signature else {}
        self._first_use: dict[str, Position] = {}
        self.ids: dict[str, str] = dict(ids or {})
        self.bigmc = bigmc

    @property
    def signature(self) -> Signature:
        return Signature(self._controls.values())

    def read(
        self,
        term: Term,
        *,
        names: Iterable[str] = (),
        references: Mapping[str, Reference] | None = None,
        any_site_labels: bool = False,
        unwritten_links: str = "error",
        link_arguments: Mapping[str, str] | None = None,
    ) -> Built:
        """Build the bigraph of ``term``.

        ``names`` are outer names to include even when the term does not use them.
        ``references`` are the node names the term may use bare (``HOST``, parameters).
        ``any_site_labels`` allows any distinct site labels (rules: BigMC numbers sites
        freely), otherwise sites must be ``$0 … $m-1``.  ``unwritten_links="keep"`` lets
        an identified node be written without links, meaning "its links, unchanged"
        (each port gets the variable ``_<node>_<i>``, shared by a rule's two sides);
        ``"any"`` lets every node be (patterns: any links).  ``link_arguments`` replaces
        link names (a rule's parameters that stand for links) by the names given."""
        build = _Build(self, references or {}, unwritten_links, link_arguments or {})
        return build.run(term, names, any_site_labels)

    # -- D1 ------------------------------------------------------------------------

    def resolve(self, node: NodeTerm, references: Mapping[str, Reference]) -> tuple[str | None, str]:
        """(the node's id, or None for an anonymous node; its control)."""
        name = node.name
        if name in references:
            ref = references[name]
            if node.control and ref.control and node.control != ref.control:
                raise SourceError(
                    f"{name} is {ref.node}, a node of control {ref.control}, not {node.control}",
                    node.pos,
                )
            control = node.control or ref.control
            if control is None:
                raise SourceError(f"{name} is {ref.node}, which is not a node of the bigraph", node.pos)
            return ref.node, control
        if node.control is not None:
            return name, node.control
        if self.bigmc:
            return None, name
        if name in self.ids:
            return name, self.ids[name]
        if name in self._controls:
            return None, name
        if "_" in name.strip("_"):
            ident, control = name.rsplit("_", 1)
            if is_name(ident) and is_name(control) and (control in self._controls or self.inferring):
                return ident, control
        known = "a declared control" if not self.inferring else "of the form id:Control or id_Control"
        raise SourceError(f"{name} is not {known}, nor a node this term can name; write id:Control", node.pos)

    def control_for(self, name: str, links: int | None, pos: Position) -> Control:
        """The control ``name`` used with ``links`` links (None: not written)."""
        known = self._controls.get(name)
        if known is None:
            if not self.inferring:
                raise SourceError(f"control {name} is not declared", pos)
            known = self._controls[name] = Control(name, links or 0)
            self._first_use[name] = pos
            return known
        if links is not None and links != known.arity:
            first = self._first_use.get(name)
            where = f" (as at {first})" if first else ""
            raise SourceError(
                f"control {name} has arity {known.arity}{where}, but {links} link"
                f"{'' if links == 1 else 's'} {'is' if links == 1 else 'are'} given here",
                pos,
            )
        return known


class _Build:
    """One run of the reader over one term."""

    def __init__(
        self,
        reader: TermReader,
        references: Mapping[str, Reference],
        unwritten: str,
        link_arguments: Mapping[str, str],
    ):
        self.reader = reader
        self.references = references
        self.unwritten = unwritten
        self.link_arguments = link_arguments
        self.controls: dict[str, str] = {}
        self.parent: dict[str, Parent] = {}
        self.ports: dict[str, tuple[str, ...]] = {}
        self.sites: dict[int, tuple[Parent, Position]] = {}
        self.inner: dict[str, str] = {}
        self.inner_pos: dict[str, Position] = {}
        self.outer: set[str] = set()
        self.edges: set[str] = set()
        self.scopes: list[dict[str, str]] = []
        self.positions: dict[str, Position] = {}
        self.anonymous: list[str] = []
        self.regions = 0

    def run(self, term: Term, names: Iterable[str], any_labels: bool) -> Built:
        self.outer.update(names)
        self.top(term)
        labels = sorted(self.sites)
        if not any_labels and labels != list(range(len(labels))):
            present = set(labels)  # the first gap is at most len(labels): no range up to a huge label
            missing = next(k for k in range(len(labels) + 1) if k not in present)
            _, pos = self.sites[max(labels)]
            raise SourceError(f"the sites of a bigraph are numbered from $0: ${missing} is missing", pos)
        site_labels = {label: j for j, label in enumerate(labels)}
        try:
            bigraph = Bigraph(
                self.reader.signature,
                controls=self.controls,
                parent=self.parent,
                ports=self.ports,
                site_parents=[self.sites[label][0] for label in labels],
                regions=self.regions,
                outer=self.outer,
                edges=self.edges,
                inner=self.inner,
            )
        except BigraphError as e:
            raise SourceError(str(e), getattr(term, "pos", None)) from None
        return Built(bigraph, site_labels, self.positions, self.anonymous)

    # -- regions ---------------------------------------------------------------------

    def top(self, term: Term) -> None:
        if isinstance(term, Regions):
            for item in term.items:
                self.region(item)
        elif isinstance(term, Closure) and isinstance(term.body, Regions):
            with _Scope(self, term.names):
                self.top(term.body)
        else:
            self.region(term)

    def region(self, term: Term) -> None:
        parts = term.items if isinstance(term, Merge) else (term,)
        if len(parts) == 1 and isinstance(parts[0], Closure) and isinstance(parts[0].body, Regions):
            self.top(parts[0])
            return
        if all(isinstance(p, (WiringTerm, EmptyTerm)) for p in parts):
            for p in parts:
                self.place(p, None)
            return
        here = Region(self.regions)
        self.regions += 1
        for p in parts:
            self.place(p, here)

    # -- places ----------------------------------------------------------------------

    def place(self, term: Term, parent: Parent | None) -> None:
        """Place ``term`` in ``parent``; None only for the wirings and ε that make up a
        region on their own (see :meth:`region`), which have no place."""
        if isinstance(term, NodeTerm):
            assert parent is not None, "region() places nodes in a region"
            self.node(term, parent)
        elif isinstance(term, Merge):
            for item in term.items:
                self.place(item, parent)
        elif isinstance(term, SiteTerm):
            if term.label in self.sites:
                raise SourceError(f"site ${term.label} occurs twice", term.pos)
            assert parent is not None, "region() places sites in a region"
            self.sites[term.label] = (parent, term.pos)
        elif isinstance(term, NilTerm):
            pass
        elif isinstance(term, WiringTerm):
            self.wiring(term)
        elif isinstance(term, EmptyTerm):
            if isinstance(parent, str):
                raise SourceError("ε has no region, so it cannot be nested in a node", term.pos)
        elif isinstance(term, Closure):
            with _Scope(self, term.names):
                self.place(term.body, parent)
        elif isinstance(term, Regions):
            where = f"inside node {parent}" if isinstance(parent, str) else "inside `|`"
            raise SourceError(f"`||` separates regions, so it cannot appear {where}", term.pos)
        else:  # pragma: no cover - the syntax has no other kind
            raise AssertionError(term)

    def node(self, term: NodeTerm, parent: Parent) -> None:
        ident, control_name = self.reader.resolve(term, self.references)
        links_given = None if term.links is None else len(term.links)
        keep = term.links is None and (self.unwritten == "any" or (ident is not None and self.unwritten == "keep"))
        control = self.reader.control_for(control_name, None if keep else links_given, term.pos)
        if ident is None:
            ident = f"#{len(self.anonymous)}"
            self.anonymous.append(ident)
        elif ident in self.controls:
            raise SourceError(f"node {ident} occurs twice (first at {self.positions[ident]})", term.pos)
        elif not is_name(ident):
            raise SourceError(f"{ident!r} is not a valid node id", term.pos)
        self.controls[ident] = control.name
        self.parent[ident] = parent
        self.positions[ident] = term.pos
        if term.links is None:
            if control.arity and not keep:
                raise SourceError(
                    f"node {term.name} has control {control.name} of arity {control.arity}: "
                    f"give its {control.arity} link{'s' if control.arity > 1 else ''}",
                    term.pos,
                )
            stem = ident.lstrip("#")
            links = tuple(self.name(f"_{stem}_{i}") for i in range(control.arity))
        else:
            links = tuple(self.idle() if l == IDLE else self.name(l) for l in term.links)
        self.ports[ident] = links
        if term.body is not None:
            self.place(term.body, ident)

    def wiring(self, term: WiringTerm) -> None:
        link = self.name(term.outer)
        if term.inner is None:
            return
        if term.inner in self.inner:
            raise SourceError(
                f"inner name {term.inner} occurs twice (first at {self.inner_pos[term.inner]})",
                term.pos,
            )
        self.inner[term.inner] = link
        self.inner_pos[term.inner] = term.pos

    # -- links -----------------------------------------------------------------------

    def name(self, name: str) -> str:
        for scope in reversed(self.scopes):
            if name in scope:
                return scope[name]
        name = self.link_arguments.get(name, name)
        self.outer.add(name)
        return name

    def idle(self) -> str:
        edge = f"-{len(self.edges)}"
        self.edges.add(edge)
        return edge


class _Scope:
    """The closures ``/e`` of a subterm: each closed name becomes a fresh edge."""

    def __init__(self, build: _Build, names: tuple[str, ...]) -> None:
        self.build = build
        self.names = names

    def __enter__(self) -> None:
        scope = {}
        for name in self.names:
            edge = f"/{name}#{len(self.build.edges)}"
            self.build.edges.add(edge)
            scope[name] = edge
        self.build.scopes.append(scope)

    def __exit__(self, *exc: object) -> None:
        self.build.scopes.pop()


def parse_term(
    text: str,
    signature: Signature | None = None,
    *,
    names: Iterable[str] = (),
    ids: Mapping[str, str] | None = None,
    bigmc: bool = False,
    source: str = "<string>",
) -> Bigraph:
    """Read one bigraph term (D1 decides what bare names mean).

    Raises :class:`SourceError` (``FILE:LINE:COL: message``) for bad text."""
    reader = TermReader(signature, ids=ids, bigmc=bigmc)
    return reader.read(parse(text, "term", source), names=names).bigraph


# ---- printing ----------------------------------------------------------------------


def format_term(b: Bigraph, *, bars: bool = False) -> str:
    """A term for ``b`` that reads back (with ``b``'s signature) as an equal bigraph.

    Siblings are sorted, so equal bigraphs with the same identities print alike.
    ``bars=True`` writes identified nodes in BARS's ``id_Control`` form."""
    return _Printer(b, bars).term()


class _Printer:
    def __init__(self, b: Bigraph, bars: bool) -> None:
        self.b = b
        self.bars = bars
        taken = set(b.outer) | set(b.inner)
        wanted = {e: _preferred_edge_name(e) for e in b.edges if self._needs_name(e)}
        self.edge_names: dict[str, str] = {}
        fresh = fresh_names("e", taken | set(wanted.values()))
        for e in sorted(wanted, key=lambda e: (wanted[e] is None, wanted[e] or "", e)):
            name = wanted[e]
            if name is None or name in taken:
                name = next(fresh)
            taken.add(name)
            self.edge_names[e] = name

    def _needs_name(self, edge: str) -> bool:
        points = self.b.points(edge)
        return not (len(points) == 1 and isinstance(points[0], Port))

    def term(self) -> str:
        b = self.b
        regions = [self.merge(Region(i)) for i in range(b.regions)]
        wirings = [f"{self.link(l)}/{x}" for x, l in sorted(b.inner.items())]
        wirings += [f"{y}/" for y in sorted(b.outer) if not b.points(y)]
        if wirings:
            # Wirings have no place: they join the last region, or stand alone.
            if regions:
                regions[-1] = " | ".join([regions[-1], *wirings])
            else:
                regions = [" | ".join(wirings)]
        text = " || ".join(regions) if regions else "ε"
        closures = " ".join(f"/{self.edge_names[e]}" for e in sorted(self.edge_names, key=self.edge_names.__getitem__))
        if not closures:
            return text
        return f"{closures} ({text})"

    def merge(self, parent: Parent) -> str:
        items = sorted(self.place(c) for c in self.b.children(parent))
        return " | ".join(items) if items else "nil"

    def place(self, place) -> str:
        if isinstance(place, Site):
            return f"${place.index}"
        b = self.b
        control = b.control_name(place)
        if is_anonymous(place):
            label = control
        else:
            label = f"{place}_{control}" if self.bars else f"{place}:{control}"
        links = b.ports(place)
        if links:
            label += "[" + ",".join(self.port_link(l) for l in links) + "]"
        children = b.children(place)
        if not children:
            return label
        inside = self.merge(place)
        return f"{label}.({inside})" if len(children) > 1 else f"{label}.{inside}"

    def port_link(self, link: str) -> str:
        return self.link(link) if link not in self.b.edges or link in self.edge_names else IDLE

    def link(self, link: str) -> str:
        return self.edge_names.get(link, link)


def _preferred_edge_name(edge: str) -> str | None:
    """The name a user wrote for a closed edge (``/e`` reads as ``/e#3``), if any."""
    name = edge[1:].split("#", 1)[0] if edge.startswith("/") else edge
    return name if is_name(name) else None


__all__ = [
    "Built",
    "Reference",
    "TermReader",
    "format_term",
    "parse_term",
]
