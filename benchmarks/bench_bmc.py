"""``bigactor bmc`` against ``explore`` (issue 17).

``--cross-check N``: the systems of ``specs/generated.py`` with seeds 0 … N−1 (no
``new``: bmc's fragment) and every spec of the repository inside the fragment, at every
depth 1 … K: bmc's verdict on each property and the length of its counterexample
against ``explore --max-depth K --reduce eta``'s; then (and with ``--theorems N`` alone)
each theorem bmc decides on the generated systems at ``--theorem-depth`` (6), against
``explore --theorem``.  Prints the counts,
and every disagreement (there must be none).

``--families``: tests/specs/token_family.bas with its family of 0 … n tokens, each loose
in the room or in bag1 (Σ 2^k members), for growing n: the time bmc takes to check the
whole family at once, against explore enumerating it (every member an initial state of
one search) and against one explore per member — all at the same depth, with the same
verdict (asserted).

    python benchmarks/bench_bmc.py --cross-check 200 --depth 8
    python benchmarks/bench_bmc.py --theorems 300 --theorem-depth 10
    python benchmarks/bench_bmc.py --families 1,3,5,7 --depth 16
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from checker.bmc.ground import OutsideFragment, check_fragment  # noqa: E402
from checker.bmc.search import bmc  # noqa: E402
from checker.bmc.theorem import THEOREMS, bmc_theorem  # noqa: E402
from checker.engine.checking import explore_system, property_names  # noqa: E402
from checker.engine.explore import Bounds  # noqa: E402
from checker.engine.theorems import check_theorem  # noqa: E402
from semantics.bigactors.system import System  # noqa: E402
from specs.generated import Scope, Seeded, system  # noqa: E402
from specs.language import load_spec, read_spec  # noqa: E402

FAMILY = ROOT / "tests" / "specs" / "token_family.bas"


def lengths_by_explore(s: System, names: list[str], depth: int) -> dict[str, int | None]:
    _, found = explore_system(s, names, bounds=Bounds(None, depth, None, None), reduce=("eta",))
    return {v.name: len(v.counterexample) if v.verdict == "violated" and v.counterexample else None for v in found}


def lengths_by_bmc(s: System, names: list[str], depth: int) -> dict[str, int | None]:
    return {
        f.name: len(f.counterexample) if f.counterexample is not None else None for f in bmc(s, names, depth).findings
    }


def cross_check(count: int, depth: int) -> None:
    systems = [
        (f"seed {seed}", read_spec(system(Seeded(seed), Scope(actors=(1, 3), new=False)), f"seed{seed}"))
        for seed in range(count)
    ]
    specs = []
    for path in sorted([*ROOT.glob("paper_examples/**/*.bas"), *ROOT.glob("tests/specs/*.bas")]):
        if "printed" in path.parts or path.name == "endless_add.bas":
            continue
        s = load_spec(str(path))
        try:
            check_fragment(s)
        except OutsideFragment:
            continue
        specs.append((str(path.relative_to(ROOT)), s))
    for kind, group in (("generated", systems), ("specs", specs)):
        pairs = agreements = violated = 0
        took_bmc = took_explore = 0.0
        for name, s in group:
            names = property_names(s, None)
            for k in range(1, depth + 1):
                t0 = time.perf_counter()
                mine = lengths_by_bmc(s, names, k)
                t1 = time.perf_counter()
                theirs = lengths_by_explore(s, names, k)
                took_bmc += t1 - t0
                took_explore += time.perf_counter() - t1
                pairs += 1
                if mine == theirs:
                    agreements += 1
                    violated += any(v is not None for v in mine.values())
                else:
                    print(f"DISAGREE {name} depth {k}: bmc {mine}, explore {theirs}", flush=True)
        print(
            f"{kind}: {len(group)} systems, depths 1–{depth}: {pairs} (system, depth) pairs, {agreements} agree "
            f"({violated} with a violation), bmc {took_bmc:.1f} s, explore {took_explore:.1f} s",
            flush=True,
        )


def theorem_cross_check(count: int, depth: int) -> None:
    """``bmc --theorem T`` against ``explore --theorem T`` on the generated systems."""
    pairs = agreements = violated = cut = 0
    took_bmc = took_explore = 0.0
    for seed in range(count):
        s = read_spec(system(Seeded(seed), Scope(actors=(1, 3), new=False)), f"seed{seed}")
        for theorem in THEOREMS:
            t0 = time.perf_counter()
            mine = bmc_theorem(s, theorem, depth)
            t1 = time.perf_counter()
            theirs = check_theorem(theorem, s, bounds=Bounds(max_depth=depth), reduce=("eta",))
            took_bmc += t1 - t0
            took_explore += time.perf_counter() - t1
            length = len(theirs.conclusion.counterexample or ()) if theirs.verdict == "violated" else None
            pairs += 1
            cut += mine.cut
            if (mine.verdict == "violated", len(mine.counterexample or ()) or None, mine.verdict == "vacuous") == (
                theirs.verdict == "violated",
                length,
                theirs.verdict == "vacuous",
            ):
                agreements += 1
                violated += mine.verdict == "violated"
            else:
                print(f"DISAGREE seed {seed} {theorem}: bmc {mine.verdict}, explore {theirs.verdict} {length}")
    print(
        f"theorems: {count} systems × {len(THEOREMS)} theorems at depth {depth}: {pairs} pairs, {agreements} agree "
        f"({violated} violated), {cut} executions cut by a hypothesis, bmc {took_bmc:.1f} s, explore {took_explore:.1f} s",
        flush=True,
    )


def families(sizes: list[int], depth: int) -> None:
    text = FAMILY.read_text(encoding="utf-8")
    print("| tokens | members | verdict | bmc | explore, the family at once | explore, member by member |")
    print("|---:|---:|---|---:|---:|---:|")
    for n in sizes:
        s = read_spec(text.replace("family t: 0..3", f"family t: 0..{n}"), f"token_family_{n}", base=FAMILY.parent)
        names = ["one_token_in_bag0"]
        members = list(s.initial_configurations())
        t0 = time.perf_counter()
        mine = lengths_by_bmc(s, names, depth)
        t1 = time.perf_counter()
        at_once = lengths_by_explore(s, names, depth)
        t2 = time.perf_counter()
        each: list[int | None] = []
        for c in members:
            _, found = explore_system(s, names, bounds=Bounds(None, depth, None, None), reduce=("eta",), start=c)
            each += [len(v.counterexample) for v in found if v.verdict == "violated" and v.counterexample]
        t3 = time.perf_counter()
        shortest = min((k for k in each if k is not None), default=None)
        assert mine == at_once == {"one_token_in_bag0": shortest}, (n, mine, at_once, shortest)
        verdict = f"violated in {mine['one_token_in_bag0']} steps" if shortest is not None else f"none within {depth}"
        print(
            f"| 0–{n} | {len(members):,} | {verdict} | {t1 - t0:.2f} s | {t2 - t1:.2f} s | {t3 - t2:.2f} s |",
            flush=True,
        )


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--cross-check", type=int, metavar="N", help="generated systems, seeds 0 … N−1")
    parser.add_argument("--families", metavar="n,…", help="family sizes: 0 … n tokens")
    parser.add_argument("--theorems", type=int, metavar="N", help="the theorems only, on seeds 0 … N−1")
    parser.add_argument("--depth", type=int, default=8)
    parser.add_argument("--theorem-depth", type=int, default=6)
    args = parser.parse_args()
    if args.cross_check:
        cross_check(args.cross_check, args.depth)
    if args.cross_check or args.theorems:
        theorem_cross_check(args.theorems or args.cross_check, args.theorem_depth)
    if args.families:
        families([int(n) for n in args.families.split(",")], args.depth)


if __name__ == "__main__":
    main()
