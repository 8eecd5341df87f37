"""Every reaction of a concrete rule in a bigraph (Def 2.5), computed once per bigraph.

Exploring a BigActor system meets the same bigraph again and again: a step that is not
a reaction (⟨fun⟩, ⟨req⟩, ⟨snd⟩, …) keeps it, and different interleavings of the same
reactions rebuild equal ones.  The occurrences of a rule's redex and the bigraphs its
reactions produce depend on nothing but the bigraph and the rule, so they are kept with
the bigraph (it is immutable) and found again instead of matched and built again.

Two reactions that produce equal bigraphs, if these have no support to rename (every
node named, no closed edge: then equal means identical components), produce the *same*
object, so that what is kept with one is there for the other.  Results are held weakly:
what a caller keeps (an explored state space) stays found; a stream of configurations
(trace checking) keeps nothing alive.

A reactive system's states are met once each, and keep nothing (``keep=False``).  A
result there carries its parent's occurrences instead, until it is expanded: its own
are found from them, matching only near what the reaction changed
(semantics.bigraphs.matching.occurrences_after).

    >>> from semantics.bigraphs.bgm import read_model
    >>> m = read_model("%active A : 0; %active B : 0; %rule r A -> B; A | A;")
    >>> rule = m.use("r", (), m.agent, None)
    >>> [str(found.after) for found in reactions(m.agent, rule)]
    ['A | B', 'A | B']
    >>> reactions(m.agent, rule)[0].after is reactions(m.agent, rule)[0].after
    True
"""

from __future__ import annotations

import weakref
from collections.abc import Set as AbstractSet
from typing import NamedTuple

from semantics.bigraphs.bigraph import Bigraph, Region, _set
from semantics.bigraphs.canonical import Change, exact_key, key_and_change, with_change
from semantics.bigraphs.decomposition import Reaction, key_change, react
from semantics.bigraphs.matching import Changes, Occurrence, occurrences, occurrences_after
from semantics.bigraphs.rules import Rule
from semantics.errors import RuleError, remembered
from semantics.transitions import Footprint, Parts

NO_STEP = Footprint()
"""The footprint of a refused reaction: no step, nothing read or written."""
_INTERNED: weakref.WeakValueDictionary[tuple[object, ...], Bigraph] = weakref.WeakValueDictionary()


class Instance(NamedTuple):
    """One reaction and what it gives: ``B'`` and the reaction's footprint on B, or
    the RuleError that says why there is no ``B'`` (and then nothing is touched)."""

    reaction: Reaction
    after: Bigraph | RuleError
    footprint: Footprint


class RuleReactions:
    """A rule's reactions in one bigraph: each occurrence, its reaction, the result (a
    weak reference to the bigraph, or the RuleError that refused it) and footprint."""

    __slots__ = ("rule", "reactions", "results", "footprints")

    def __init__(self, rule: Rule, b: Bigraph) -> None:
        self.rule = rule  # held, so that the id keying it is not reused
        self.reactions = [Reaction(rule, o) for o in occurrences(b, rule.redex, rule.literal)]
        self.results: list[weakref.ref[Bigraph] | RuleError | None] = [None] * len(self.reactions)
        self.footprints = [NO_STEP] * len(self.reactions)


def reactions(b: Bigraph, rule: Rule, *, keep: bool = True) -> list[Instance]:
    """Each reaction of ``rule`` in ``b``, in the order of its occurrences, with the
    bigraph it gives (``B' = C ∘ R' ∘ d``) or the RuleError that says why there is none
    (a created identity that already exists).  ``keep``: keep them with ``b``, for the
    next time (not for a state met once, as a reactive system's states are)."""
    memo = b._reactions
    found = memo.get(id(rule)) if memo is not None else None
    if found is not None and found.rule is not rule:
        found = None
    if found is None and not keep:  # met once: nothing to remember, or to look up again
        expansion = _expansion(b)
        return [
            Instance(reaction, *expansion.result(b, rule, reaction))
            for reaction in (Reaction(rule, o) for o in expansion.occurrences(b, rule))
        ]
    if found is None:
        found = RuleReactions(rule, b)
        if memo is None:
            memo = b._cache("_reactions", {})
        memo[id(rule)] = found
    out = []
    for n, reaction in enumerate(found.reactions):
        kept = found.results[n]
        after = kept() if isinstance(kept, weakref.ref) else kept
        if after is None:
            after, found.footprints[n] = _result(b, rule, reaction, keep)
            found.results[n] = after if isinstance(after, RuleError) else weakref.ref(after)
        out.append(Instance(reaction, after, found.footprints[n]))
    return out


def _result(b: Bigraph, rule: Rule, reaction: Reaction, keep: bool) -> tuple[Bigraph | RuleError, Footprint]:
    """The bigraph a reaction gives, or the RuleError that refuses it, and its footprint."""
    try:
        after = _interned(react(b, rule, reaction.occurrence))
    except RuleError as e:
        return remembered(e), NO_STEP
    # kept with b, it is made now: a footprint to make later would keep B' alive
    return after, (reaction_footprint(b, after, reaction) if keep else _Later(b, after, reaction))


def reaction_footprint(before: Bigraph, after: Bigraph, reaction: Reaction) -> Footprint:
    """A reaction reads the redex's image, the places it sits in and their links, and
    writes the places it changes (§2.3's ``changed``) and their links before and after."""
    occurrence = reaction.occurrence
    changed = reaction.changed
    read = occurrence.image | frozenset(occurrence.places) | changed
    links = frozenset(occurrence.links.values()) | frozenset(occurrence.edges.values())
    written = frozenset(
        link for b in (before, after) for n in changed if isinstance(n, str) and n in b for link in b.ports(n)
    )
    return Footprint(Parts(places=read, links=links | written), Parts(places=changed, links=written))


class _Later(Footprint):
    """A reaction's footprint, made when first read: a reactive system's exploration,
    which never reads it, does not pay for it.  Equal to the footprint it stands for."""

    _made: Footprint | None
    _of: tuple[Bigraph, Bigraph, Reaction] | None

    def __init__(self, before: Bigraph, after: Bigraph, reaction: Reaction) -> None:
        object.__setattr__(self, "_made", None)
        object.__setattr__(self, "_of", (before, after, reaction))

    def _footprint(self) -> Footprint:
        made = self._made
        if made is None:
            assert self._of is not None
            made = reaction_footprint(*self._of)
            object.__setattr__(self, "_made", made)
            object.__setattr__(self, "_of", None)
        return made

    @property
    def reads(self) -> Parts:
        return self._footprint().reads

    @property
    def writes(self) -> Parts:
        return self._footprint().writes

    def __eq__(self, other: object) -> bool:
        return self._footprint() == other

    def __hash__(self) -> int:
        return hash(self._footprint())


class Found:
    """What one bigraph's expansion found, which its results carry: each rule's
    occurrences, and for each occurrence whose reaction changed only what sits in
    regions, the change its result's key made (canonical.key_and_change)."""

    __slots__ = ("occurrences", "deltas")

    def __init__(self) -> None:
        self.occurrences: dict[int, tuple[Rule, list[Occurrence]]] = {}
        # by the occurrence's id, with the occurrence: a bigraph expanded twice in a row
        # (two of its results remade, checker.engine.workers) finds its occurrences
        # again as new objects, and an id of the first time's may be one of theirs
        self.deltas: dict[int, tuple[Occurrence, Change]] = {}


Carried = tuple[Found, Occurrence, AbstractSet[str], AbstractSet[str]]
"""What a reaction's result carries from the bigraph it was made from: what that one's
expansion found, the reaction's occurrence, the nodes it made and those it took out."""


class _Expansion:
    """One bigraph's expansion: the occurrences of each rule found in it, and each
    reaction's result.  Where the bigraph carries its parent's (``Found``), an
    occurrence that the parent's reaction did not touch is the parent's own
    (matching.occurrences_after), and so is its reaction's change to the key: its
    result is known by its key at once, and built only if something reads it (most are
    found again, and only compared)."""

    __slots__ = ("of", "found", "before", "changes")

    def __init__(self, b: Bigraph) -> None:
        self.of = weakref.ref(b)
        self.found = Found()
        # what b was made from, read once: held by b, it would keep every state's occurrences alive
        carried = b._matched_from
        self.before: Found | None = None
        self.changes: Changes | None = None
        if carried is not None:
            _set(b, "_matched_from", None)
            found, occurrence, made, gone = carried
            self.changes = Changes.of(b, occurrence, made, gone)
            self.before = found if self.changes is not None else None

    def occurrences(self, b: Bigraph, rule: Rule) -> list[Occurrence]:
        before = self.before.occurrences.get(id(rule)) if self.before is not None else None
        if before is not None and before[0] is rule:
            assert self.changes is not None
            found = occurrences_after(b, rule.redex, rule.literal, before[1], self.changes)
        else:
            found = list(occurrences(b, rule.redex, rule.literal))
        self.found.occurrences[id(rule)] = (rule, found)
        return found

    def result(self, b: Bigraph, rule: Rule, reaction: Reaction) -> tuple[Bigraph | RuleError, Footprint]:
        """The bigraph a reaction gives, or the RuleError that refuses it, and its
        footprint (made when read: a reactive system's exploration never reads it)."""
        occurrence = reaction.occurrence
        known = self.before.deltas.get(id(occurrence)) if self.before is not None else None
        delta = known[1] if known is not None and known[0] is occurrence else key_change(b, rule, occurrence)
        if delta is not None and not rule.created:  # (an identity it creates may be b's already)
            later = self._keyed(b, rule, occurrence, delta)
            if later is not None:
                self.found.deltas[id(occurrence)] = (occurrence, delta)
                return later, _Later(b, later, reaction)
        try:
            made = react(b, rule, occurrence)
        except RuleError as e:
            return remembered(e), NO_STEP
        changed = made._made_from
        after = _interned(made)
        if after is made and changed is not None:
            after._cache("_matched_from", (self.found, occurrence, changed[1], changed[2]))
            # its key now (the caller's first question), and with it the change it made
            change = key_and_change(after)[1]
            if change is not None and all(isinstance(p, Region) for p in occurrence.places):
                self.found.deltas[id(occurrence)] = (occurrence, change)
        return after, _Later(b, after, reaction)

    def _keyed(self, b: Bigraph, rule: Rule, occurrence: Occurrence, delta: Change) -> Bigraph | None:
        """The result of reacting at ``occurrence`` in b, known by its key: b's with the
        change the same reaction made to b's parent's regions (the occurrence touches
        nothing that reaction changed, and sits in regions: its image's entries are the
        parent's, and so are those it makes), built when first read."""
        key = exact_key(b)
        if key is None:
            return None
        found = self.found

        def build(later: Bigraph) -> None:
            made = react(b, rule, occurrence)
            changed = made._made_from
            later._fill(made)
            if changed is not None:
                _set(later, "_matched_from", (found, occurrence, changed[1], changed[2]))

        return Bigraph.keyed(b.signature, b.regions, b.outer, with_change(key, delta), build)


def forget_parent(b: Bigraph) -> None:
    """Drop what b carries from the expansion of the bigraph it was made from, where b
    will not be expanded in this process (sent to another): held, it would keep that
    bigraph's occurrences alive.  A result known by its key is built first — building
    gives it what it carries."""
    b._control  # noqa: B018  # built, if it is known by its key alone
    _set(b, "_matched_from", None)


_LAST: list[_Expansion] = []
"""The bigraph being expanded (its rules are matched in turn), at most one."""


def _expansion(b: Bigraph) -> _Expansion:
    if _LAST and _LAST[0].of() is b:
        return _LAST[0]
    expansion = _Expansion(b)
    _LAST[:] = [expansion]
    return expansion


def _interned(b: Bigraph) -> Bigraph:
    """The one live bigraph equal to ``b`` over the same signature, with no support
    (else ``b`` itself).  The signature is part of the key — two models may write the
    same term with controls of other activity — by identity: while the entry lives,
    its bigraph holds the signature, so the id names no other."""
    if b.edges or b.anonymous:
        return b
    key = exact_key(b)
    assert key is not None, "without closed edges a bigraph has an exact key"
    return _INTERNED.setdefault((id(b.signature), key), b)
