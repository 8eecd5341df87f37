"""Theorem 2.1 / Corollary 2.1: the cost of a query depends on the query, not on the
size of the bigraph.

A city of N nodes: streets on one `road`, each holding four nodes; the host `sp` sits
in street0 with three neighbours and shares `net` with three hotspots.  The part of
the bigraph each query observes is the same for every N; only the rest grows.

    python benchmarks/bench_queries.py            # prints a Markdown table
"""

from __future__ import annotations

import statistics
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from semantics.bigraphs.bigraph import Bigraph, Region  # noqa: E402
from semantics.bigraphs.queries import interpret, parse_query  # noqa: E402
from semantics.bigraphs.signature import Signature  # noqa: E402

K = Signature.of(Street=1, Thing=0, Smart=1, Wlan=1)
QUERIES = ["HOST", "PARENT(HOST)", "CHILDREN(PARENT(HOST))", "LINKED_TO(HOST)", "PARENT(PARENT(PARENT(HOST)))"]


def city(n: int) -> Bigraph:
    controls, parent, ports = {}, {}, {}
    streets = max(1, n // 5)
    for s in range(streets):
        street = f"street{s}"
        controls[street], parent[street], ports[street] = "Street", Region(0), ["road"]
        for k in range(4):
            v = f"t{s}_{k}"
            controls[v], parent[v] = "Thing", street
    # street0 holds the host and three hotspots instead of things
    for k in range(4):
        del controls[f"t0_{k}"], parent[f"t0_{k}"]
    controls["sp"], parent["sp"], ports["sp"] = "Smart", "street0", ["net"]
    for k in range(3):
        w = f"w{k}"
        controls[w], parent[w], ports[w] = "Wlan", "street0", ["net"]
    # a chain of depth 2 above street0, for the deeper PARENT query
    controls["district"], parent["district"] = "Thing", Region(0)
    controls["town"], parent["town"] = "Thing", "district"
    parent["street0"] = "town"
    return Bigraph(K, controls=controls, parent=parent, ports=ports, outer={"road", "net"})


def time_query(b: Bigraph, text: str, repeat: int = 2000) -> float:
    query = parse_query(text)
    samples = []
    for _ in range(5):
        start = time.perf_counter()
        for _ in range(repeat):
            interpret(query, b, "sp")
        samples.append((time.perf_counter() - start) / repeat)
    return statistics.median(samples)


def main() -> None:
    sizes = [10, 100, 1_000, 10_000, 100_000]
    rows = []
    for n in sizes:
        b = city(n)
        rows.append((len(b), [time_query(b, q) for q in QUERIES]))
    print("| nodes | " + " | ".join(f"`{q}` (µs)" for q in QUERIES) + " |")
    print("|---:|" + "---:|" * len(QUERIES))
    for nodes, times in rows:
        print(f"| {nodes} | " + " | ".join(f"{t * 1e6:.1f}" for t in times) + " |")


if __name__ == "__main__":
    main()
