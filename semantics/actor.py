"""The actor semantics of Fig 3.6, over the same machinery as the BigActor semantics:
configurations ``⟨α | μ⟩`` (no host, no requests, no bigraph) and five rules.

    ⟨nil : a⟩ ⟨fun : a⟩ ⟨new : a, a'⟩ ⟨rcv : a, ⟨a ⇐ v⟩⟩   as in Fig 3.13
    ⟨snd : a, ⟨a' ⇐ v⟩⟩   [E ⊢ send(a', v); b]_a   →   [E ⊢ b]_a, μ with ⟨a' ⇐ v⟩

Sending is direct: no request, no host, no link.
"""

from __future__ import annotations

from collections.abc import Iterator

from .behaviour import Send
from .bigactor import Outcome, actors_of, fun, new, nil, rcv, request_command
from .configuration import Actor, Configuration, Message
from .host_language import EvalError
from .system import System
from .transitions import Label, Refusal, Transition
from .values import to_json


def snd(system: System, c: Configuration, only: str | None = None) -> Iterator[Outcome]:
    """⟨snd : a, ⟨a' ⇐ v⟩⟩: the message goes straight into μ (Fig 3.6)."""
    for a, actor in actors_of(c, only):
        step = actor.next
        if not isinstance(step, Send):
            continue
        try:
            command = request_command(step, actor.environment, a)
        except EvalError as e:
            yield Refusal("snd", a, f"{a} at {step}", "the message and its address have values", str(e))
            continue
        message = Message(command.to, command.value)
        alpha = c.alpha
        alpha[a] = Actor.make(actor.environment, actor.continuation[1:], actor.created)
        target = c.replace(actors=alpha, messages=c.messages + (message,))
        event = {"rule": "snd", "actor": a, "to": command.to, "value": to_json(command.value)}
        yield Transition(Label("snd", a, (str(message),)), target, event, message=message)


RULES = (nil, fun, new, snd, rcv)
"""The rules of Fig 3.6."""
