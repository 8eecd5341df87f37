"""Hypothesis strategies: random bigraphs over a small signature, with given faces."""

from __future__ import annotations

from hypothesis import strategies as st

from semantics.bigraphs.bigraph import Bigraph, Region
from semantics.bigraphs.signature import Control, Signature

SIGNATURE = Signature([Control("A", 0), Control("B", 1), Control("C", 2), Control("P", 1, active=False)])
NAMES = ["x", "y", "z", "w"]
INNER = ["u", "v"]


@st.composite
def bigraphs(
    draw,
    *,
    max_nodes: int = 6,
    sites: int | None = None,
    regions: int | None = None,
    inner: frozenset[str] | None = None,
    outer: frozenset[str] | None = None,
    prefix: str = "v",
    ground: bool = False,
    anonymous: bool | None = None,
    signature: Signature = SIGNATURE,
    edges: bool = True,
) -> Bigraph:
    """A random bigraph ``⟨sites, inner⟩ → ⟨regions, outer⟩`` (faces drawn if not given).

    Node ids are ``{prefix}k`` or anonymous; link names come from NAMES, INNER and
    closed edges ``e0, e1``."""
    if ground:
        sites, inner = 0, frozenset()
    n_regions = draw(st.integers(1, 3)) if regions is None else regions
    n_sites = draw(st.integers(0, 2)) if sites is None else sites
    if outer is None:
        outer = frozenset(draw(st.lists(st.sampled_from(NAMES), max_size=3, unique=True)))
    if inner is None:
        inner = frozenset(draw(st.lists(st.sampled_from(INNER), max_size=2, unique=True)))
    count = draw(st.integers(0, max_nodes))
    controls = list(signature.values())
    edge_pool = ["e0", "e1"] if edges else []
    links = sorted(outer) + edge_pool
    ids, kinds, parent, ports = [], {}, {}, {}
    for k in range(count):
        anon = draw(st.booleans()) if anonymous is None else anonymous
        v = f"#{prefix}{k}" if anon else f"{prefix}{k}"
        control = draw(st.sampled_from(controls))
        places = [Region(i) for i in range(n_regions)] + ids
        if not places:
            break
        parent[v] = draw(st.sampled_from(places))
        if control.arity and not links:
            control = signature["A"]
        kinds[v] = control.name
        ports[v] = [draw(st.sampled_from(links)) for _ in range(control.arity)]
        ids.append(v)
    places = [Region(i) for i in range(n_regions)] + ids
    site_parents = [draw(st.sampled_from(places)) for _ in range(n_sites)] if places else []
    if n_sites and not places:
        return draw(st.nothing())
    inner_links = {x: draw(st.sampled_from(links)) for x in sorted(inner)} if links else {}
    if inner and not links:
        return draw(st.nothing())
    return Bigraph(
        signature,
        controls=kinds,
        parent=parent,
        ports=ports,
        site_parents=site_parents,
        regions=n_regions,
        outer=outer,
        edges=edge_pool,
        inner=inner_links,
    )


def faces():
    """A face ⟨width, names⟩."""
    return st.tuples(st.integers(0, 2), st.frozensets(st.sampled_from(NAMES), max_size=2))


# -- BigActor programs ---------------------------------------------------------------

TOKENS_MODEL = "../paper_examples/fig3_20_tokens.bgm"
"""Bags and tokens in a room; GRAB(t) puts the token t, beside the host, into it."""


@st.composite
def statements(draw, actors: list[str], tokens: list[str], depth: int = 0) -> list[str]:
    """A short program: observations and the readies that take them, grabs of tokens
    that may or may not be there, sends between the bigActors, assignments, a ``new``,
    and a choice on what an observation showed."""
    count = draw(st.integers(0, 3 if depth == 0 else 2))
    program: list[str] = []
    for _ in range(count):
        kinds = ["observe", "grab", "send", "ready", "assign", "new", "branch"]
        kind = draw(st.sampled_from(kinds if depth == 0 else ["grab", "send", "assign"]))
        if kind == "observe":
            program += ["observe(CHILDREN(PARENT(HOST)));", "ready(seen);"]
        elif kind == "branch":
            token = draw(st.sampled_from([*tokens, "tx"]))
            then, otherwise = (" ".join(draw(statements(actors, tokens, depth + 1))) for _ in range(2))
            program += [
                "observe(CHILDREN(PARENT(HOST)));",
                "ready(seen);",
                f"if contains(seen, {token}) {{ {then} }} else {{ {otherwise} }}",
            ]
        elif kind == "grab":
            program.append(f"control(GRAB({draw(st.sampled_from([*tokens, 'tx']))}));")
        elif kind == "send":
            program.append(f"send({draw(st.sampled_from(actors))}, {draw(st.integers(0, 2))});")
        elif kind == "ready":
            program.append("ready(got);")
        elif kind == "assign":
            program.append(f"n = {draw(st.integers(0, 9))};")
        else:
            program.append("new { " + " ".join(draw(statements(actors, tokens, depth + 1))) + " }")
    return program


@st.composite
def bigactor_specs(draw) -> str:
    """The text of a BigActor spec (read it with ``base`` = the tests directory): one or
    two bigActors in bags of one room with up to two tokens, each running a program of
    :func:`statements` — no loop, so every execution is finite — and up to two of the
    INVARIANTS."""
    bags = draw(st.integers(1, 2))
    tokens = [f"t{k}" for k in range(draw(st.integers(0, 2)))]
    actors = [f"a{k}" for k in range(bags)]
    room = " | ".join([*(f"bag{k}:Bag" for k in range(bags)), *(f"{t}:Token" for t in tokens)])
    lines = [
        "system generated;",
        f'model "{TOKENS_MODEL}";',
        f"bigraph {{ room:Room.({room}) }}",
        "locality HOST, CHILDREN(PARENT(HOST));",
        "nodes tx;",  # a token nowhere: a grab of it waits for ever
    ]
    for k, a in enumerate(actors):
        body = " ".join(draw(statements(actors, tokens)))
        lines.append(f"bigactor {a} hosted_at bag{k} {{ {body} }}")
    for k, invariant in enumerate(draw(st.lists(st.sampled_from(INVARIANTS), max_size=2, unique=True))):
        lines.append(f"invariant i{k} = {invariant};")
    return "\n".join(lines) + "\n"


INVARIANTS = [
    "pending() < 2",
    "messages(a0) < 2",
    "!alive(a0) || host(a0) == bag0",
    'size(nodes(observe(room, "CHILDREN(HOST)"))) > 1',
    "terminal() || pending() + messages() >= 0",
    '!alive(a0) || env(a0, "n") != 3',
]
"""Invariants over each part of the configuration (η, μ, α, host, B, Def 3.9)."""


class Drawn:
    """Hypothesis's draws as the choices of specs/generated.py's generator: a failing
    generated system shrinks to a small one."""

    def __init__(self, data: st.DataObject) -> None:
        self.data = data

    def below(self, n: int) -> int:
        return self.data.draw(st.integers(0, n - 1))
