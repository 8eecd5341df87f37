"""Checking the original runtime's state logs: each line must follow from the line
before by one reaction of one rule (TRACE_FORMAT.md, *State logs*).

Tokens ``id_Control`` are read as BigMC read them, each a control (D1).  The rules are
the model's own and, if asked, the rules the runtime built on the fly for its commands
(§4.4, the corpus README) for every control the log uses:

* ``MOVE(C, D)``: a C node, with its contents, goes into a D node
  (``C[x…].$0 || D[y…].$1 -> nil || D[y…].(C[x…].$0 | $1)``) — MOVE_HOST_TO for any host;
* ``CONNECT(C, D)``: a C node's first port joins the link of a D node's first port —
  CONNECT_HOST_TO for any host.

States are compared up to support and sibling order, and up to names nothing uses (a
log line writes only the names in use).


    >>> from checker.loading import load_model, read_state_log
    >>> log = read_state_log("tests/corpus/bars-scala/logs/LOG_2013-04-29_22-12-19.log")
    >>> verdict = check_state_log(log, load_model("tests/corpus/bars-scala/REP13.bgm", bigmc=True), library=True)
    >>> verdict.verdict, verdict.derivation[:2]
    ('accepted', [(2, 'search0'), (3, 'genTanker0')])
"""

from __future__ import annotations

from collections import Counter
from dataclasses import dataclass, field
from difflib import get_close_matches
from functools import cache

from checker.engine.budget import STOPPING, limits, stop_of
from checker.loading import StateLine
from semantics.bigraphs.bgm import Model
from semantics.bigraphs.bigraph import Bigraph, Region, is_anonymous
from semantics.bigraphs.decomposition import react
from semantics.bigraphs.matching import occurrences
from semantics.bigraphs.rules import Rule, RuleTemplate
from semantics.bigraphs.signature import Signature
from semantics.bigraphs.syntax import parse
from semantics.bigraphs.terms import TermReader
from semantics.errors import RuleError


@dataclass
class LogVerdict:
    verdict: str
    model: str
    states: int
    explained: int
    """How many steps (from the first) are explained."""
    derivation: list[tuple[int, str]] = field(default_factory=list)
    """(line, rule) for each explained step."""
    rejected_line: int | None = None
    reasons: list[str] = field(default_factory=list)
    stop: str = ""
    """For ``unknown``: the bound (or interruption) that ended the check."""

    def to_json(self) -> dict:
        return {
            "verdict": self.verdict,
            "model": self.model,
            "states": self.states,
            "explained": self.explained,
            "rejected_at": None if self.rejected_line is None else {"line": self.rejected_line},
            "reasons": self.reasons,
            "derivation": [{"line": line, "rule": rule} for line, rule in self.derivation],
            **({"stopped": self.stop} if self.stop else {}),
        }


def controls(b: Bigraph) -> Counter:
    return Counter(b.control_name(v) for v in b.nodes)


def choose_model(states: list[StateLine], candidates: list[Model]) -> Model | None:
    """The candidate the log belongs to: one whose controls include every token of the
    log, read as BigMC did; failing that, one whose controls include the log's controls
    read as ``id_Control`` (an older version of the model, with other ids)."""
    used = set().union(*(set(controls(s.bigraph)) for s in states))
    exact = [m for m in candidates if used <= set(m.signature)]
    if exact:
        return min(exact, key=lambda m: (len(m.signature) - len(used), m.source))

    def suffix(name: str) -> str:
        return name.rsplit("_", 1)[-1]

    loose = [m for m in candidates if {suffix(c) for c in used} <= {suffix(c) for c in m.signature}]
    return min(loose, key=lambda m: (len(m.signature), m.source)) if loose else None


class CorruptedLine(ValueError):
    """A line no state of the model can be: an input error, not a verdict."""

    def __init__(self, line: int, message: str):
        super().__init__(message)
        self.line = line


def check_vocabulary(states: list[StateLine], model: Model) -> None:
    """Refuse the first line that brings a control token neither the model declares nor
    the first line uses.  No rule creates a control, so such a line is not a state of the
    model whatever happened before it: the line is corrupted (the corpus's
    ``LOG_2013-05-09_22-13-50.log:2`` writes ``oom_Room`` for ``room_Room``)."""
    known = set(model.signature) | set(controls(states[0].bigraph))
    for before, state in zip(states, states[1:], strict=False):
        new = sorted(set(controls(state.bigraph)) - known)
        if not new:
            continue
        hints = []
        for token in new:
            near = get_close_matches(token, sorted(controls(before.bigraph)), n=1, cutoff=0.8)
            if near:
                hints.append(f"{token} for {near[0]} of line {before.line}?")
        raise CorruptedLine(
            state.line,
            f"{', '.join(new)}: a control neither {model.source} declares nor the first line uses, and no rule "
            f"creates controls: this line is corrupted{' (' + ' '.join(hints) + ')' if hints else ''}",
        )


def truncated_line(states: list[StateLine]) -> CorruptedLine | None:
    """The first line that writes a control token of the line before it with its first
    letters lost (``oom_Room`` for ``room_Room``): the corruption the corpus's logs show,
    found without a model."""
    for before, state in zip(states, states[1:], strict=False):
        was = controls(before.bigraph)
        for token in sorted(set(controls(state.bigraph)) - set(was)):
            whole = [u for u in sorted(was) if u.endswith(token) and u != token]
            if whole:
                lost = len(whole[0]) - len(token)
                return CorruptedLine(
                    state.line,
                    f"{token} is {whole[0]} of line {before.line} without its first "
                    f"{'letter' if lost == 1 else f'{lost} letters'}: this line is corrupted",
                )
    return None


def _idle_free(b: Bigraph) -> Bigraph:
    used = frozenset(y for y in b.outer if b.points(y))
    if used == b.outer:
        return b
    return Bigraph.trusted(
        b.signature,
        dict(b._control),
        dict(b._parent),
        dict(b._ports),
        b._site_parent,
        b.regions,
        used,
        b.edges,
        dict(b.inner),
    )


@cache
def _library(signature: Signature) -> tuple[RuleTemplate, ...]:
    """MOVE(C, D) and CONNECT(C, D) for every pair of controls."""
    found = []
    for c in signature.values():
        for d in signature.values():
            xs = ",".join(f"x{i}" for i in range(c.arity))
            ys = ",".join(f"y{i}" for i in range(d.arity))
            cx = f"{c.name}[{xs}]" if c.arity else c.name
            dy = f"{d.name}[{ys}]" if d.arity else d.name
            found.append(_template(f"MOVE({c.name}, {d.name})", f"{cx}.$0 || {dy}.$1", f"nil || {dy}.({cx}.$0 | $1)"))
            if c.arity and d.arity:
                joined = ",".join(["y0", *(f"x{i}" for i in range(1, c.arity))])
                found.append(
                    _template(
                        f"CONNECT({c.name}, {d.name})", f"{cx}.$0 || {dy}.$1", f"{c.name}[{joined}].$0 || {dy}.$1"
                    )
                )
    return tuple(found)


def _template(name: str, redex: str, reactum: str) -> RuleTemplate:
    return RuleTemplate(name, (), parse(redex, "term", f"<{name}>"), parse(reactum, "term", f"<{name}>"))


def check_state_log(
    states: list[StateLine],
    model: Model,
    library: bool = False,
    timeout: float | None = None,
    max_memory_mb: float | None = None,
) -> LogVerdict:
    """Explain each line by one reaction of one rule from the line before.  Raises
    :class:`CorruptedLine` for a line no state of the model can be.  A bound or Ctrl-C
    ends the check with verdict ``unknown`` and the steps explained so far."""
    check_vocabulary(states, model)
    verdict = LogVerdict("accepted", model.source, len(states), 0)
    logged = {c.name: c for s in states for c in s.bigraph.signature.values()}
    other = sorted(n for n, c in logged.items() if n in model.signature and model.signature[n].arity != c.arity)
    notes = [
        f"the log writes {n} with {logged[n].arity} link{'s' if logged[n].arity != 1 else ''}, "
        f"{model.source} declares arity {model.signature[n].arity}: the log is from another version of the model"
        for n in other
    ]
    signature = Signature([*logged.values(), *(c for n, c in model.signature.items() if n not in logged)])
    reader = TermReader(signature, bigmc=True)
    own = [t for t in model.templates if not t.parameters and not t.uses_host]
    templates = own + list(_library(signature)) if library else own
    with limits(timeout, max_memory_mb):
        try:
            for before, after in zip(states, states[1:], strict=False):
                target = _idle_free(after.bigraph)
                found = None
                for rule in _rules(templates, before.bigraph, reader, model):
                    for occurrence in occurrences(before.bigraph, rule.redex, rule.literal):
                        try:
                            result = react(before.bigraph, rule, occurrence)
                        except RuleError:
                            continue
                        if _idle_free(result) == target:
                            found = rule.label
                            break
                    if found:
                        break
                if found is None:
                    verdict.verdict = "rejected"
                    verdict.rejected_line = after.line
                    verdict.reasons = [
                        f"no reaction of {'a rule of ' + model.source if own else 'any rule (' + model.source + ' has none)'}"
                        f"{' or of the move/connect library' if library else ''} turns line {before.line} into line {after.line}",
                        *difference(before.bigraph, after.bigraph),
                        *notes,
                    ]
                    return verdict
                verdict.derivation.append((after.line, found))
                verdict.explained += 1
        except STOPPING as e:
            verdict.verdict = "unknown"
            verdict.stop = str(stop_of(e))
    return verdict


def _rules(templates, agent: Bigraph, reader: TermReader, model: Model) -> list[Rule]:
    found = []
    for t in templates:
        try:
            found.append(t.instantiate(agent, reader=reader, declared=model.names))
        except RuleError:
            continue
    return found


def difference(a: Bigraph, b: Bigraph) -> list[str]:
    """What changed between two states, in words: nodes that appear or vanish (by
    control), nodes that moved or were relinked."""
    ca, cb = controls(a), controls(b)
    lines = []
    gone, new = ca - cb, cb - ca
    if gone:
        lines.append("gone: " + ", ".join(f"{c}" + (f" ×{n}" if n > 1 else "") for c, n in sorted(gone.items())))
    if new:
        lines.append("appearing: " + ", ".join(f"{c}" + (f" ×{n}" if n > 1 else "") for c, n in sorted(new.items())))
    if not gone and not new:
        before, after = _placement(a), _placement(b)
        if before != after:
            lines.append("was: " + ", ".join(sorted({f"{c} in {p}" for c, p, _ in before - after})))
            lines.append("is:  " + ", ".join(sorted({f"{c} in {p}" for c, p, _ in after - before})))
        else:
            lines.append("the same nodes in the same places, linked otherwise")
    return lines


def _placement(b: Bigraph) -> set[tuple[str, str, tuple]]:
    def where(v: str) -> str:
        p = b.parent(v)
        return f"region {p.index}" if isinstance(p, Region) else b.control_name(p)

    return {(b.control_name(v), where(v), b.ports(v)) for v in b.nodes if is_anonymous(v)}
