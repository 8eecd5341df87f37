"""Matching time against the size of the bigraph and the number of rules.

1. Every corpus model and paper example: all occurrences of all its rules in its
   agent (parametric rules of the paper examples with the arguments the thesis uses).
2. Generated cities of N nodes: an identified rule (MOVE_HOST_TO(street1) at sp, whose
   candidates are found by identity), an abstract one (MOVE, which matches at every
   street), and R copies of an abstract rule that never matches below the root.

    python benchmarks/bench_matching.py          # prints Markdown tables
"""

from __future__ import annotations

import statistics
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from semantics.bigraphs.bgm import read_model  # noqa: E402
from semantics.bigraphs.bigraph import Bigraph, Region  # noqa: E402
from semantics.bigraphs.decomposition import react  # noqa: E402
from semantics.bigraphs.matching import occurrences  # noqa: E402

CORPUS = ROOT.parent / "shared" / "corpus"


def timed(fn, repeat: int = 5) -> float:
    samples = []
    for _ in range(repeat):
        start = time.perf_counter()
        fn()
        samples.append(time.perf_counter() - start)
    return statistics.median(samples)


def corpus_table() -> None:
    print("| model | nodes | rules | occurrences | all occurrences (ms) | + every reaction (ms) |")
    print("|---|---:|---:|---:|---:|---:|")
    for path in sorted(CORPUS.glob("*/*.bgm")) + [ROOT / "paper_examples" / "fig2_3_city.bgm"]:
        try:
            model = read_model(path.read_text(), str(path))
        except Exception:
            continue  # oilSpill.bgm, refused on purpose
        if model.agent is None:
            continue
        rules = model.rules()
        found = [(r, o) for r in rules for o in occurrences(model.agent, r.redex, r.literal)]
        match_ms = timed(lambda: [list(occurrences(model.agent, r.redex, r.literal)) for r in rules]) * 1e3
        react_ms = timed(lambda: [react(model.agent, r, o) for r, o in found], repeat=3) * 1e3
        print(
            f"| {path.parent.name}/{path.name} | {len(model.agent)} | {len(rules)} | {len(found)} | {match_ms:.2f} | {match_ms + react_ms:.2f} |"
        )


CITY_RULES = """
%active Street : 1; %active Thing : 0; %active Smart : 1; %active Wlan : 1;
%rule MOVE_HOST_TO(loc) HOST.$0 || loc.$1 -> nil || loc.(HOST.$0 | $1);
%rule MOVE Smart[x].$0 || Street[y].$1 -> nil || Street[y].(Smart[x].$0 | $1);
%rule NEVER Wlan[x].Smart[y] -> nil;
street0:Street[road].sp:Smart[e] | street1:Street[road];
"""


def city(n: int) -> Bigraph:
    model = read_model(CITY_RULES)
    controls, parent, ports = {}, {}, {}
    for s in range(max(2, n // 5)):
        street = f"street{s}"
        controls[street], parent[street], ports[street] = "Street", Region(0), ["road"]
        for k in range(4):
            controls[f"t{s}_{k}"], parent[f"t{s}_{k}"] = "Thing", street
    controls["sp"], parent["sp"], ports["sp"] = "Smart", "street0", ["e"]
    return model, Bigraph(model.signature, controls=controls, parent=parent, ports=ports, outer={"road", "e"})


def generated_table() -> None:
    print(
        "| nodes | MOVE_HOST_TO(street1) at sp (ms) | MOVE, all occurrences (ms) | occurrences | 10 non-matching rules (ms) | 100 non-matching rules (ms) |"
    )
    print("|---:|---:|---:|---:|---:|---:|")
    for n in [10, 100, 1_000, 10_000]:
        model, agent = city(n)
        identified = model.instantiate("MOVE_HOST_TO(street1)", agent, host="sp")
        abstract = model.instantiate("MOVE", agent)
        never = model.instantiate("NEVER", agent)
        count = sum(1 for _ in occurrences(agent, abstract.redex, abstract.literal))
        t_id = timed(lambda: list(occurrences(agent, identified.redex, identified.literal))) * 1e3
        t_abs = timed(lambda: list(occurrences(agent, abstract.redex, abstract.literal)), repeat=3) * 1e3
        t10 = timed(lambda: [list(occurrences(agent, never.redex, never.literal)) for _ in range(10)]) * 1e3
        t100 = timed(lambda: [list(occurrences(agent, never.redex, never.literal)) for _ in range(100)], repeat=3) * 1e3
        print(f"| {len(agent)} | {t_id:.3f} | {t_abs:.1f} | {count} | {t10:.3f} | {t100:.3f} |")


if __name__ == "__main__":
    corpus_table()
    print()
    generated_table()
