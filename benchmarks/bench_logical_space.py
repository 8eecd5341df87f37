"""The logical-space semantics against the size of the physical model: the cost of a
⟨sense⟩, of an ⟨actuate⟩ and of a consistency check (Def 5.4), with 10 to 10 000
polygons.

The world is a sea (one polygon) holding N small square areas on a grid; a UAV (a
point) is in area 0; an agent at the UAV observes what is beside it and moves it to
area 1.  ⟨sense⟩ and ⟨actuate⟩ each build the next physical model's relations
(parent_P through a spatial index), so their cost is that of reading P once.

    python benchmarks/bench_logical_space.py              # up to 10 000 polygons
    python benchmarks/bench_logical_space.py --max 1000
"""

from __future__ import annotations

import argparse
import statistics
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from semantics.bigactors.executions import successors  # noqa: E402
from semantics.logical_space.physical import PhysicalModel  # noqa: E402
from semantics.logical_space.spatial import SpatialStructure  # noqa: E402
from specs.language import read_spec  # noqa: E402


def spec(n: int) -> str:
    side = max(1, int(n**0.5 + 0.999))
    areas, nodes = [], []
    for k in range(n):
        x, y = divmod(k, side)
        x0, y0 = x * 1.0, y * 1.0
        areas.append(f"  a{k}: polygon ({x0}, {y0}), ({x0 + 0.8}, {y0}), ({x0 + 0.8}, {y0 + 0.8}), ({x0}, {y0 + 0.8});")
        nodes.append(f"a{k}:Loc" + (".uav0:Uav[3G,ais0]" if k == 0 else ""))
    big = side + 1.0
    return f"""
semantics logical-space;
model "{ROOT / "paper_examples" / "fig4_17_oil_spill.bgm"}";
bigraph {{ sea:Loc.({" | ".join(nodes)}) }}
physical {{
  sea: polygon (-1.0, -1.0), ({big}, -1.0), ({big}, {big}), (-1.0, {big});
{chr(10).join(areas)}
  uav0: point (0.4, 0.4);
}}
bigactor uav hosted_at uav0 {{ observe(CHILDREN(PARENT(HOST))); control(MOVE_HOST_TO(a1)); }}
"""


def timed(f, repeat: int) -> float:
    times = []
    for _ in range(repeat):
        start = time.perf_counter()
        f()
        times.append(time.perf_counter() - start)
    return statistics.median(times)


def step(system, c, rule: str):
    return next(t for t in successors(system, c) if t.label.rule == rule).target


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--max", type=int, default=10_000)
    parser.add_argument("--repeat", type=int, default=5)
    args = parser.parse_args()
    print("| polygons | sense (ms) | actuate (ms) | consistency check (ms) | reading the spec (s) |")
    print("|---:|---:|---:|---:|---:|")
    n = 10
    while n <= args.max:
        start = time.perf_counter()
        system = read_spec(spec(n), "bench.bas")
        reading = time.perf_counter() - start
        c0 = system.initial()
        asked = step(system, c0, "req_obs")
        sensing = timed(lambda: [t for t in successors(system, asked) if t.label.rule == "sense"], args.repeat)
        sensed = step(system, asked, "sense")
        controlled = step(system, sensed, "req_ctr")
        acting = timed(lambda: [t for t in successors(system, controlled) if t.label.rule == "actuate"], args.repeat)
        moved = step(system, controlled, "actuate")
        assert moved.physical.parent("uav0") == "a1" and moved.structure.is_consistent()
        # a fresh P each time: its relations are computed as part of the check
        checking = timed(
            lambda: SpatialStructure(
                moved.bigraph, PhysicalModel.make(moved.physical.locations, moved.physical.connections), moved.beta
            ).inconsistencies(),
            args.repeat,
        )
        print(f"| {n + 1} | {sensing * 1000:,.1f} | {acting * 1000:,.1f} | {checking * 1000:,.1f} | {reading:,.2f} |")
        n *= 10


if __name__ == "__main__":
    main()
