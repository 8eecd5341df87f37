"""Successor computation per second: ``successors(system, c)`` on configurations met by
seeded random walks, for the paper examples and for a scaled system of N bigActors on
a bigraph of M nodes.

    python benchmarks/bench_successors.py       # prints Markdown tables
"""

from __future__ import annotations

import random
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from semantics.bigactors.executions import successors  # noqa: E402
from specs.language import load_spec, read_spec  # noqa: E402

EXAMPLES = [
    "ex3_1_robots",
    "ex3_2_app_social",
    "ex3_4_app_social",
    "ex3_5_app2_social2",
    "ex3_10_grabber",
    "ex3_11_grabbers",
    "ex4_2_oil_spill",
    "fig4_26_broadcast",
]


def walk_rate(system, steps: int = 3000, seed: int = 0) -> tuple[float, float]:
    """(successor computations per second, mean transitions per configuration)."""
    rng = random.Random(seed)
    c = system.initial()
    calls = enabled = 0
    start = time.perf_counter()
    while calls < steps:
        ts = successors(system, c)
        calls += 1
        enabled += len(ts)
        c = rng.choice(ts).target if ts else system.initial()
    return calls / (time.perf_counter() - start), enabled / calls


def scaled(actors: int, rooms: int) -> str:
    """N bigActors on bots spread over M rooms; each, forever, observes its room's
    contents and moves its bot to the next room."""
    nodes = " | ".join(
        f"r{i}:Room.({' | '.join(f'b{k}:Bot[w]' for k in range(actors) if k % rooms == i) or 'nil'})"
        for i in range(rooms)
    )
    room_list = "[" + ", ".join(f"r{i}" for i in range(rooms)) + "]"
    bots = "\n".join(
        f"bigactor a{k} hosted_at b{k} with rooms = {room_list}, i = {k % rooms} {{ loop {{"
        f" observe(CHILDREN(PARENT(HOST))); ready(o); i = (i + 1) % {rooms}; control(GO(rooms[i])); }} }}"
        for k in range(actors)
    )
    return f"""model {{ %active Room : 0; %active Bot : 1; %name w;
      %rule GO(r) HOST.$0 || r.$1 -> nil || r.(HOST.$0 | $1);
      {nodes}; }}
    {bots}"""


def main() -> None:
    print("| spec | successors/s | transitions per configuration |")
    print("|---|---:|---:|")
    for name in EXAMPLES:
        rate, width = walk_rate(load_spec(str(ROOT / "paper_examples" / f"{name}.bas")))
        print(f"| {name} | {rate:,.0f} | {width:.1f} |")
    print()
    print("| bigActors N | nodes M | successors/s | transitions per configuration |")
    print("|---:|---:|---:|---:|")
    for actors, rooms in [(2, 10), (10, 10), (10, 100), (50, 100), (10, 1000), (100, 1000)]:
        system = read_spec(scaled(actors, rooms), "scaled.bas")
        nodes = len(system.model.agent)
        rate, width = walk_rate(system, steps=600)
        print(f"| {actors} | {nodes} | {rate:,.0f} | {width:.1f} |")


if __name__ == "__main__":
    main()
