"""BigActor configurations ``⟨α | host | μ | η | B⟩`` (thesis Def 3.2, Fig 3.12).

* α: the bigActors ``[E ⊢ b]_a``, each with its environment E and its behaviour b (a
  continuation: the statements still to run, the next one first);
* host: the node each bigActor is hosted at;
* μ: the pending messages ``⟨a ⇐ v⟩``, a multiset;
* η: the pending requests ``(a, cmd)``, kept in request order (Def 3.4 needs it);
* B: the bigraph.

Configurations are immutable values.  Their fingerprint is the same in every process,
and equality is exact (values compare by their canonical text and as values; the
bigraph up to support), so a visited set never merges two distinct configurations.
The plain actor configurations of Fig 3.6, ``⟨α | μ⟩``, are
:class:`ActorConfiguration` objects: no host, no requests, and the empty bigraph ε standing
for the bigraph they do not have.

    >>> c = ActorConfiguration.of({"a": Actor.make({}, ())})
    >>> c.hosts, c.requests, len(c.bigraph), c.bigraph.regions
    ((), (), 0, 0)
"""

from __future__ import annotations

import hashlib
from collections.abc import Iterable, Mapping
from dataclasses import dataclass, field
from functools import wraps

from semantics.bigactors.behaviour import Stmt, next_step, unfold
from semantics.bigactors.values import Value, canonical, show
from semantics.bigraphs.bigraph import HASH_SEED, Bigraph
from semantics.bigraphs.queries import Query
from semantics.bigraphs.signature import Signature
from semantics.frozen import fast_init


def _cached(method):
    """Compute a frozen value's key once: a configuration's key is built from those of
    its bigActors, messages and requests, and μ can hold many."""
    slot = "_" + method.__name__

    @wraps(method)
    def cached(self):
        found = self.__dict__.get(slot)
        if found is None:
            found = method(self)
            object.__setattr__(self, slot, found)
        return found

    return cached


@fast_init
@dataclass(frozen=True)
class Actor:
    """``[E ⊢ b]_a`` without its name: environment, continuation, and how many
    bigActors it has created (D9: its children are ``a.1``, ``a.2``, …)."""

    env: tuple[tuple[str, Value], ...]
    continuation: tuple[Stmt, ...]
    created: int = 0

    @classmethod
    def make(cls, env: Mapping[str, Value], continuation: tuple[Stmt, ...], created: int = 0) -> Actor:
        return cls(tuple(sorted(env.items())), unfold(continuation), created)

    @property
    def environment(self) -> dict[str, Value]:
        return dict(self.env)

    @property
    def next(self) -> Stmt | None:
        """The next statement; None when the behaviour is ``nil``."""
        return next_step(self.continuation)

    @_cached
    def key(self) -> tuple:
        return (
            tuple((x, canonical(v)) for x, v in self.env),
            tuple(s.pp for s in self.continuation),
            self.created,
        )


@fast_init
@dataclass(frozen=True)
class Message:
    """``⟨to ⇐ value⟩``."""

    to: str
    value: Value

    @_cached
    def key(self) -> tuple[str, str]:
        return (self.to, canonical(self.value))

    def __str__(self) -> str:
        return f"⟨{self.to} ⇐ {show(self.value)}⟩"


@dataclass(frozen=True)
class SendRequest:
    to: str
    value: Value


@fast_init
@dataclass(frozen=True)
class ObserveRequest:
    query: Query


@dataclass(frozen=True)
class ControlRequest:
    """``control(u)`` with u named by its rule and arguments (node or link names);
    HOST is bound when the request is served (D7)."""

    rule: str
    args: tuple[str, ...]

    @property
    def call(self) -> str:
        return f"{self.rule}({', '.join(self.args)})" if self.args else self.rule


@dataclass(frozen=True)
class MigrateRequest:
    to: str


@dataclass(frozen=True)
class ReadyRequest:
    """READY(a, obs) of the logical-space semantics (Def 5.9): an observation made,
    waiting to be delivered to a."""

    value: Value


RequestCommand = SendRequest | ObserveRequest | ControlRequest | MigrateRequest | ReadyRequest


@fast_init
@dataclass(frozen=True)
class Request:
    """``(a, cmd)`` in η: the command's arguments evaluated when it was requested, which
    is how it prints (``(grabber, control(GRAB(t0)))``); ``text`` is the command as
    written (``control(GRAB(first(tokens)))``), for the ⟨req⟩ label and the trace."""

    actor: str
    command: RequestCommand
    text: str = field(compare=False)

    @_cached
    def key(self) -> tuple:
        c = self.command
        if isinstance(c, SendRequest):
            args: tuple = ("send", c.to, canonical(c.value))
        elif isinstance(c, ObserveRequest):
            args = ("observe", str(c.query))
        elif isinstance(c, ControlRequest):
            args = ("control", c.rule, c.args)
        elif isinstance(c, ReadyRequest):
            args = ("ready", canonical(c.value))
        else:
            args = ("migrate", c.to)
        return (self.actor, args)

    @property
    def kind(self) -> str:
        return {
            SendRequest: "send",
            ObserveRequest: "observe",
            ControlRequest: "control",
            MigrateRequest: "migrate",
            ReadyRequest: "ready",
        }[type(self.command)]

    @property
    def evaluated(self) -> str:
        """The command with its arguments' values, as η holds it."""
        c = self.command
        if isinstance(c, SendRequest):
            return f"send({c.to}, {show(c.value)})"
        if isinstance(c, ObserveRequest):
            return f"observe({c.query})"
        if isinstance(c, ControlRequest):
            return f"control({c.call})"
        if isinstance(c, MigrateRequest):
            return f"migrate({c.to})"
        return self.text  # READY(a, obs), as ⟨sense⟩ wrote it

    def __str__(self) -> str:
        return f"({self.actor}, {self.evaluated})"


@fast_init
@dataclass(frozen=True, eq=False)
class Configuration:
    """``⟨α | host | μ | η | B⟩``."""

    actors: tuple[tuple[str, Actor], ...]
    hosts: tuple[tuple[str, str], ...]
    messages: tuple[Message, ...]
    requests: tuple[Request, ...]
    bigraph: Bigraph
    _cache: dict = field(default_factory=dict, repr=False, compare=False)

    @classmethod
    def make(
        cls,
        actors: Mapping[str, Actor],
        hosts: Mapping[str, str],
        messages: Iterable[Message],
        requests: Iterable[Request],
        bigraph: Bigraph,
    ) -> Configuration:
        """A configuration; μ is sorted (it is a multiset), η keeps its order."""
        return cls(
            tuple(sorted(actors.items())),
            tuple(sorted(hosts.items())),
            tuple(sorted(messages, key=Message.key)),
            tuple(requests),
            bigraph,
        )

    def replace(
        self,
        *,
        actors: Mapping[str, Actor] | None = None,
        hosts: Mapping[str, str] | None = None,
        messages: Iterable[Message] | None = None,
        requests: Iterable[Request] | None = None,
        bigraph: Bigraph | None = None,
    ) -> Configuration:
        """This configuration with the parts given changed (the others are shared, not
        rebuilt: a step changes one or two parts)."""
        return Configuration(
            self.actors if actors is None else tuple(sorted(actors.items())),
            self.hosts if hosts is None else tuple(sorted(hosts.items())),
            self.messages if messages is None else tuple(sorted(messages, key=Message.key)),
            self.requests if requests is None else tuple(requests),
            self.bigraph if bigraph is None else bigraph,
        )

    # -- reading ---------------------------------------------------------------------

    def _table(self, name: str, pairs: tuple) -> dict:
        found = self._cache.get(name)
        if found is None:
            found = self._cache[name] = dict(pairs)
        return found

    def actor(self, name: str) -> Actor | None:
        return self._table("alpha", self.actors).get(name)

    @property
    def alpha(self) -> dict[str, Actor]:
        """α as a new dict (to build the next configuration from)."""
        return dict(self._table("alpha", self.actors))

    def host(self, name: str) -> str | None:
        """host(a); None for a bigActor that is not hosted (or gone, D5)."""
        return self._table("hosts", self.hosts).get(name)

    @property
    def hosted(self) -> dict[str, list[str]]:
        """Each node → the live bigActors it hosts (for HOSTED_AT, §4.6)."""
        alive = self._table("alpha", self.actors)
        found: dict[str, list[str]] = {}
        for a, node in self.hosts:
            if a in alive:
                found.setdefault(node, []).append(a)
        return found

    def _repr_svg_(self) -> str | None:
        """Jupyter's picture: B with the bigActors on their hosts, μ and η beside (semantics.bigraphs.display)."""
        from semantics.bigraphs.display import svg_of

        return svg_of(self)

    def is_terminal(self) -> bool:
        """Def 3.9: μ = ∅, η = ∅, and every bigActor waits for a message (or α = ∅)."""
        from semantics.bigactors.behaviour import Ready

        return (
            not self.messages and not self.requests and all(isinstance(actor.next, Ready) for _, actor in self.actors)
        )

    # -- value semantics -------------------------------------------------------------

    def key(self) -> tuple:
        found = self._cache.get("key")
        if found is None:
            found = self._cache["key"] = (
                tuple((a, actor.key()) for a, actor in self.actors),
                self.hosts,
                tuple(m.key() for m in self.messages),
                tuple(r.key() for r in self.requests),
            )
        return found

    def fingerprint(self) -> str:
        """A hex digest, the same in every process, equal for equal configurations."""
        found = self._cache.get("fingerprint")
        if found is None:
            found = self._cache["fingerprint"] = hashlib.blake2b(
                repr((self.key(), self.bigraph.fingerprint())).encode(), digest_size=16
            ).hexdigest()
        return found

    def __getstate__(self) -> dict:
        # the cached hash travels with the seed it was made under: a process of another
        # (a Ray worker's) computes its own
        return {**self.__dict__, "_cache": {**self._cache, "seed": HASH_SEED}}

    def __setstate__(self, state: dict) -> None:
        cache = dict(state["_cache"])
        if cache.pop("seed", None) != HASH_SEED:
            cache.pop("hash", None)
        self.__dict__.update(state, _cache=cache)

    def __hash__(self) -> int:
        # Within a process Python's hash is enough to bucket; fingerprint() is the
        # stable digest for what leaves the process.
        found = self._cache.get("hash")
        if found is None:
            found = self._cache["hash"] = hash((self.key(), self.bigraph))
        return found

    def __eq__(self, other: object) -> bool:
        if not isinstance(other, Configuration):
            return NotImplemented
        if self is other:
            return True
        if hash(self) != hash(other) or self.key() != other.key():
            return False
        # the canonical texts agree; compare the values too (a bigraph's text is its
        # fingerprint, which is not a proof of equality)
        return (
            self.bigraph == other.bigraph
            and self.actors == other.actors
            and self.messages == other.messages
            and [r.command for r in self.requests] == [r.command for r in other.requests]
        )


NO_BIGRAPH = Bigraph(Signature(), controls={}, parent={}, regions=0)
"""ε, the bigraph of Fig 3.6's configurations, which have none."""


@dataclass(frozen=True, eq=False)
class ActorConfiguration(Configuration):
    """``⟨α | μ⟩`` (Fig 3.6): a configuration with no hosts, no requests and no bigraph."""

    bigraph: Bigraph = NO_BIGRAPH

    @classmethod
    def of(cls, actors: Mapping[str, Actor], messages: Iterable[Message] = ()) -> ActorConfiguration:
        return cls(tuple(sorted(actors.items())), (), tuple(sorted(messages, key=Message.key)), ())

    def replace(
        self,
        *,
        actors: Mapping[str, Actor] | None = None,
        messages: Iterable[Message] | None = None,
        **_unchanged: object,
    ) -> ActorConfiguration:
        return ActorConfiguration(
            self.actors if actors is None else tuple(sorted(actors.items())),
            (),
            self.messages if messages is None else tuple(sorted(messages, key=Message.key)),
            (),
        )
