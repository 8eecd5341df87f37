"""The actor semantics of Fig 3.6, over the same machinery as the BigActor semantics:
configurations ``⟨α | μ⟩`` (no host, no requests, no bigraph) and five rules.

    ⟨nil : a⟩ ⟨fun : a⟩ ⟨new : a, a'⟩ ⟨rcv : a, ⟨a ⇐ v⟩⟩   as in Fig 3.13
    ⟨snd : a, ⟨a' ⇐ v⟩⟩   [E ⊢ send(a', v); b]_a   →   [E ⊢ b]_a, μ with ⟨a' ⇐ v⟩

Sending is direct: no request, no host, no link.

    >>> from specs.language import load_spec
    >>> system = load_spec("paper_examples/ex3_2_app_social.bas")
    >>> (t,) = snd(system, system.initial())
    >>> str(t.label), t.target.requests
    ('⟨snd : app, ⟨social ⇐ ("Nina", "Feeling good")⟩⟩', ())
"""

from __future__ import annotations

from collections.abc import Iterator

from semantics.bigactors.behaviour import Send
from semantics.bigactors.configuration import Configuration, Message
from semantics.bigactors.rules import Outcome, at_command, fun, new, nil, rcv
from semantics.bigactors.system import System
from semantics.bigactors.values import to_json
from semantics.transitions import Footprint, Label, Parts, Refusal, RuleName, Transition


def snd(system: System, c: Configuration, only: str | None = None) -> Iterator[Outcome]:
    """⟨snd : a, ⟨a' ⇐ v⟩⟩: the message goes straight into μ (Fig 3.6)."""
    for found in at_command(c, only, (Send,), RuleName.SND, "the message and its address have values"):
        if isinstance(found, Refusal):
            yield found
            continue
        a, step, command, alpha = found
        message = Message(command.to, command.value)
        target = c.replace(actors=alpha, messages=c.messages + (message,))
        event = {"rule": "snd", "actor": a, "to": command.to, "value": to_json(command.value)}
        footprint = Footprint(
            Parts(actors=frozenset({a})), Parts(actors=frozenset({a}), messages=frozenset({command.to}))
        )
        yield Transition(Label(RuleName.SND, a, (str(message),)), target, event, message=message, footprint=footprint)


RULES = (nil, fun, new, snd, rcv)
"""The rules of Fig 3.6."""
