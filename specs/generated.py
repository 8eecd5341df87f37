"""Small BigActor systems, generated (issue 16): the evidence that a repaired theorem
holds beyond the thesis's examples, and the search for what breaks a literal one.

A system is a spec's text, built from a source of *choices* — one generator, three
sources:

* Hypothesis's draws (``tests/``): a failing system shrinks to the smallest one;
* :class:`Seeded`, a seeded random (``benchmarks/``): ten thousand reproducible systems,
  each named by its seed;
* :class:`Odometer`, every sequence of choices in turn: the exhaustive enumeration of
  every system within a :class:`Scope` (small-scope checking).

What is generated: one or two Rooms side by side, a Bot per bigActor (and perhaps a
spare one to migrate to), Boxes in rooms, bots or other boxes, the bots' ports on the
links ``w`` and ``v``; rules from a family of moves, grabs, drops, link changes and
node creation and deletion (``RULES``); and for each bigActor a behaviour of commands
(Fig 3.12): observations and the readies that take them, controls (with nodes written
in, or taken from what was observed), migrations, sends, readies of messages,
conditionals on observations, bounded loops and ``new``.

    >>> text = system(Seeded(7), Scope(actors=(1, 1)))
    >>> from specs.language import read_spec
    >>> len(read_spec(text).initial().actors)
    1
"""

from __future__ import annotations

import random
from collections.abc import Iterator
from dataclasses import dataclass
from typing import Protocol, TypeVar

T = TypeVar("T")


class Choices(Protocol):
    def below(self, n: int) -> int:
        """A choice among n (n ≥ 1): an integer in 0 … n-1."""
        ...


class Seeded:
    """Choices from a random generator with a seed: the same seed, the same system."""

    def __init__(self, seed: int) -> None:
        self.random = random.Random(seed)

    def below(self, n: int) -> int:
        return self.random.randrange(n)


class Odometer:
    """Every sequence of choices, one per generation, in lexicographic order: a
    generation replays the current sequence and extends it with first choices;
    :meth:`advance` then turns the last choice that has a next one (the generator must
    end whatever it is given, as :func:`system` does within its scope)."""

    def __init__(self) -> None:
        self.made: list[int] = []
        self.among: list[int] = []  # how many there were to choose from, at each choice
        self.at = 0

    def below(self, n: int) -> int:
        i, self.at = self.at, self.at + 1
        if i < len(self.made):
            return self.made[i]
        self.made.append(0)
        self.among.append(n)
        return 0

    def advance(self) -> bool:
        """To the next sequence; False once every one was made."""
        made, among = self.made[: self.at], self.among[: self.at]
        while made and made[-1] + 1 == among[-1]:
            made.pop()
            among.pop()
        if not made:
            return False
        made[-1] += 1
        self.made, self.among, self.at = made, among, 0
        return True


def pick(choices: Choices, options: list[T] | tuple[T, ...]) -> T:
    return options[choices.below(len(options))]


@dataclass(frozen=True)
class Scope:
    """How large a generated system may be."""

    nodes: int = 8
    """Nodes of the initial bigraph, at most (rooms, bots and boxes)."""
    actors: tuple[int, int] = (1, 3)
    """How many bigActors, at least and at most."""
    rules: int = 3
    """Rules of the family, at most (at least one)."""
    commands: int = 8
    """Commands of each behaviour, at most (an observation and its ready are two)."""
    depth: int = 2
    """How deep conditionals, loops and ``new`` nest."""
    new: bool = True
    """Whether a behaviour may create bigActors (bmc's fragment has no ``new``)."""


RULES: dict[str, tuple[str, str | None]] = {
    "GRAB": ("GRAB(t) HOST.$0 | t.$1 -> HOST.($0 | t.$1)", "box"),
    "PACK": ("PACK HOST.$0 | Box -> HOST.($0 | Box)", None),  # a ground redex: an empty Box
    "DROP": ("DROP(t) HOST.($0 | t.$1) -> HOST.$0 | t.$1", "box"),
    "MOVE": ("MOVE(r) HOST.$0 || r.$1 -> nil || r.(HOST.$0 | $1)", "room"),
    "LINK": ("LINK(x) HOST[a].$0 | x[b].$1 -> HOST[b].$0 | x[b].$1", "bot"),
    "UNLINK": ("UNLINK HOST[a].$0 -> HOST[-].$0", None),
    "MAKE": ("MAKE HOST.$0 -> HOST.($0 | Box)", None),
    "BURN": ("BURN(t) HOST.($0 | t) -> HOST.$0", "box"),
}
"""The family of rules: its text (``%rule``) and the kind of node its parameter names."""

QUERIES = ("HOST", "CHILDREN(HOST)", "PARENT(HOST)", "CHILDREN(PARENT(HOST))", "HOSTED_AT(CHILDREN(PARENT(HOST)))")
LOCALITIES = ("HOST, CHILDREN(PARENT(HOST))", "HOST, CHILDREN(HOST), PARENT(HOST), CHILDREN(PARENT(HOST))")


@dataclass
class _World:
    """The initial bigraph's nodes, by kind, for commands to name."""

    rooms: list[str]
    bots: list[str]
    boxes: list[str]
    actors: list[str]
    rules: list[str]

    def of(self, kind: str | None) -> list[str]:
        return {"box": self.boxes, "room": self.rooms, "bot": self.bots}[kind] if kind else []


def system(choices: Choices, scope: Scope = Scope()) -> str:
    """The text of a generated spec (self-contained: its model is inline)."""
    low, high = scope.actors
    actors = [f"a{k}" for k in range(low + choices.below(high - low + 1))]
    rooms = [f"r{k}" for k in range(1 + choices.below(2))]
    bots = [f"b{k}" for k in range(len(actors) + choices.below(2))]
    room_nodes = max(0, scope.nodes - len(rooms) - len(bots))
    boxes = [f"x{k}" for k in range(choices.below(min(3, room_nodes) + 1))]
    parent = {b: pick(choices, rooms) for b in bots}
    for k, x in enumerate(boxes):  # in a room, a bot, or a box before it
        parent[x] = pick(choices, [*rooms, *bots, *boxes[:k]])
    link = {b: pick(choices, ["w", "v"]) for b in bots}
    rules = sorted({pick(choices, sorted(RULES)) for _ in range(1 + choices.below(scope.rules))})
    world = _World(rooms, bots, boxes, actors, rules)

    def term(node: str) -> str:
        control = "Room" if node in rooms else "Bot" if node in bots else "Box"
        text = f"{node}:{control}" + (f"[{link[node]}]" if node in link else "")
        children = [term(c) for c, p in parent.items() if p == node]
        if len(children) == 1:
            return f"{text}.{children[0]}"
        return f"{text}.({' | '.join(children)})" if children else text

    lines = [
        "system generated;",
        "model {",
        "  %active Room : 0; %active Bot : 1; %active Box : 0; %name w; %name v;",
        *(f"  %rule {RULES[r][0]};" for r in rules),
        "  " + " | ".join(term(r) for r in rooms) + ";",
        "}",
        f"locality {pick(choices, LOCALITIES)};",
    ]
    for a, host in zip(actors, bots, strict=False):
        body = _behaviour(choices, world, scope.commands, scope.depth, observed=False, new=scope.new)[0]
        lines.append(f"bigactor {a} hosted_at {host} {{ {' '.join(body)} }}")
    return "\n".join(lines) + "\n"


def _behaviour(
    choices: Choices, world: _World, budget: int, depth: int, observed: bool, new: bool = True
) -> tuple[list[str], int]:
    """Commands within ``budget`` (how many are left): the statements and what they used.
    ``observed``: ``seen`` holds an observation here."""
    program: list[str] = []
    used = 0
    for _ in range(choices.below(budget + 1)):
        if used >= budget:
            break
        kinds = ["observe", "control", "migrate", "send", "ready"]
        if depth > 0 and budget - used >= 2:
            kinds += ["if", "while", "new"] if new else ["if", "while"]
        kind = pick(choices, kinds)
        if kind == "observe" and budget - used >= 2:
            program += [f"observe({pick(choices, QUERIES)});", "ready(seen);"]
            used, observed = used + 2, True
        elif kind == "control":
            rule = pick(choices, world.rules)
            kind_of = RULES[rule][1]
            if kind_of is None:
                program.append(f"control({rule});")
            elif observed and kind_of == "box" and choices.below(2):  # a box it saw
                program.append(f"if !empty(nodes(seen, Box)) {{ control({rule}(first(nodes(seen, Box)))); }}")
            elif world.of(kind_of):
                program.append(f"control({rule}({pick(choices, world.of(kind_of))}));")
            used += 1
        elif kind == "migrate":
            program.append(f"migrate({pick(choices, world.bots)});")
            used += 1
        elif kind == "send":
            program.append(f"send({pick(choices, world.actors)}, {choices.below(2)});")
            used += 1
        elif kind == "ready":
            program.append("ready(m);")
            used += 1
        elif kind in ("if", "while", "new"):
            inner, cost = _behaviour(choices, world, budget - used - 1, depth - 1, observed, new)
            used += 1 + cost
            if kind == "new":
                program.append(f"new {{ {' '.join(inner)} }}")
            elif kind == "while":
                k = f"k{depth}"
                program += [f"{k} = 0;", f"while {k} < 2 {{ {' '.join(inner)} {k} = {k} + 1; }}"]
            else:
                otherwise, more = _behaviour(choices, world, budget - used, depth - 1, observed, new)
                used += more
                node = pick(choices, [*world.boxes, *world.bots] or world.rooms)
                test = f"contains(seen, {node})" if observed else f"k{depth} == 0"
                if not observed:
                    program.append(f"k{depth} = {choices.below(2)};")
                program.append(f"if {test} {{ {' '.join(inner)} }} else {{ {' '.join(otherwise)} }}")
    return program, used


def every_system(scope: Scope) -> Iterator[str]:
    """Every system :func:`system` makes within ``scope``, each once per sequence of
    choices that makes it (distinct sequences may spell the same system)."""
    odometer = Odometer()
    while True:
        yield system(odometer, scope)
        if not odometer.advance():
            return
