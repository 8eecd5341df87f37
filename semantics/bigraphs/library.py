"""The rules the original runtime (BARS) built on the fly for its commands (§4.4; the
corpus README): move the host into another place, connect the host to a link.  A spec
switches them on with ``rules bars;``.

* ``MOVE_HOST_TO(loc)`` — ``HOST.$0 || loc.$1 -> nil || loc.(HOST.$0 | $1)``: the host,
  with its contents and links, goes inside ``loc`` (Fig 3.11, Fig 4.19);
* ``CONNECT_HOST_TO(w)`` — the host's first port joins the link of ``w``'s first port
  (``w`` a node), or the link ``w`` itself (``w`` an outer name); the host and ``w`` may be
  anywhere.

They are written as rule templates once the arities of the nodes they name are known,
so they work for hosts and targets of any control.

    >>> from semantics.bigraphs.terms import parse_term
    >>> from semantics.bigraphs.matching import occurrences
    >>> from semantics.bigraphs.decomposition import react
    >>> B = parse_term("l0_Location.u0_UAV[net] | l1_Location.wlan0_Wlan[wifi]")
    >>> rule = BARS["CONNECT_HOST_TO"].instantiate(B, ["wlan0"], host="u0")
    >>> print(react(B, rule, next(occurrences(B, rule.redex, rule.literal))))
    l0:Location.u0:UAV[wifi] | l1:Location.wlan0:Wlan[wifi] | net/
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from dataclasses import dataclass
from functools import cache

from semantics.bigraphs.bigraph import Bigraph
from semantics.bigraphs.rules import HOST, Rule, RuleTemplate
from semantics.bigraphs.syntax import parse
from semantics.bigraphs.terms import TermReader
from semantics.errors import RuleError


@cache
def _template(name: str, parameters: tuple[str, ...], text: str) -> RuleTemplate:
    redex, reactum = text.split(" -> ")
    return RuleTemplate(name, parameters, parse(redex, "term", f"<{name}>"), parse(reactum, "term", f"<{name}>"))


@dataclass(frozen=True)
class LibraryRule:
    """A rule of the library: the same interface as a :class:`RuleTemplate`."""

    name: str
    parameters: tuple[str, ...]
    uses_host: bool = True
    position: None = None

    @property
    def link_parameters(self) -> frozenset[str]:
        """CONNECT_HOST_TO's argument may be a link name."""
        return frozenset({"w"}) if self.name == "CONNECT_HOST_TO" else frozenset()

    def signature_text(self) -> str:
        return f"{self.name}({', '.join(self.parameters)})"

    def instantiate(
        self,
        agent: Bigraph,
        arguments: Sequence[str] = (),
        *,
        host: str | None = None,
        reader: TermReader | None = None,
        declared: Iterable[str] = (),
    ) -> Rule:
        if len(arguments) != len(self.parameters):
            raise RuleError(f"{self.signature_text()} takes {len(self.parameters)} argument, {len(arguments)} given")
        if host is None:
            raise RuleError(f"{self.signature_text()} uses HOST, but no host is given")
        if host not in agent:
            raise RuleError(f"the host {host} is not a node of the bigraph")
        text = self.text(agent, arguments[0], host)
        template = _template(self.name, self.parameters, text)
        return template.instantiate(agent, arguments, host=host, reader=reader, declared=declared)

    def text(self, agent: Bigraph, target: str, host: str) -> str:
        if self.name == "MOVE_HOST_TO":
            return f"{HOST}.$0 || loc.$1 -> nil || loc.({HOST}.$0 | $1)"
        arity = agent.control(host).arity
        if arity == 0:
            raise RuleError(f"CONNECT_HOST_TO: the host {host} is a {agent.control_name(host)}, which has no port")
        mine = [f"x{i}" for i in range(arity)]
        if target in agent:
            theirs = [f"y{i}" for i in range(agent.control(target).arity)]
            if not theirs:
                raise RuleError(
                    f"CONNECT_HOST_TO({target}): {target} is a {agent.control_name(target)}, which has no port"
                )
            joined = [theirs[0], *mine[1:]]
            return (
                f"{HOST}[{','.join(mine)}].$0 || w[{','.join(theirs)}].$1 -> "
                f"{HOST}[{','.join(joined)}].$0 || w[{','.join(theirs)}].$1"
            )
        if target in agent.outer:
            joined = ["w", *mine[1:]]
            return f"{HOST}[{','.join(mine)}].$0 -> {HOST}[{','.join(joined)}].$0"
        raise RuleError(f"CONNECT_HOST_TO({target}): {target} is neither a node nor a link of the bigraph")


BARS = {
    "MOVE_HOST_TO": LibraryRule("MOVE_HOST_TO", ("loc",)),
    "CONNECT_HOST_TO": LibraryRule("CONNECT_HOST_TO", ("w",)),
}
"""The rule library of the original runtime, by name."""
