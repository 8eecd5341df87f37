"""Exploration speed and memory: states per second and bytes per state, on

* the token grabbers (Examples 3.10, 3.11) scaled to N bigActors and M tokens: grabber
  i asks for tokens i and i+1 (mod M), under every interleaving (D5);
* BigMC's dining philosophers (``dining.bgm``) scaled to N philosophers;

each also written for Maude (the PyPI ``maude`` package) and explored with Maude's
``search`` in the same run, as the peer, each run in a fresh process as ours.  The
dining philosophers are BigMC's own model: where a BigMC binary is found (``$BIGMC``,
or ``bigmc`` on the PATH; built from github.com/bigmc/bigmc, see RESULTS.md), BigMC
explores the very same file in the same run, its whole space and to the
``deadlock_free`` violation, its CPU time and peak resident set measured.  Both count the same states: the Maude
modules encode exactly these systems (for the grabbers: program counters, hosts, η as a
list, token places), so the counts check each other.  Then the grabbers once more with
the reductions ``explore`` applies by default (η as a multiset, partial order): their
states and time beside the whole space's and Maude's full ``search`` — the same stuck
configurations, so the same verdict.  A system's runs — ours and each peer's — are
made in turn, in rounds, so that they meet the same drift of the machine; each time is
the median of five rounds where the space has fewer than 25 000 states (one round
above: minutes each), and each ratio the median of the rounds' ratios.

    pip install maude       # the peer (optional: without it only ours is timed)
    BIGMC=/path/to/bigmc python benchmarks/bench_explore.py [grabbers,dining]
"""

from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys
import tempfile
import time
from collections.abc import Callable
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

GRAB_MODEL = str(ROOT / "paper_examples" / "fig3_20_tokens.bgm")


def grabbers_spec(n: int, m: int) -> str:
    bags = " | ".join(f"bag{i}:Bag" for i in range(n))
    tokens = " | ".join(f"t{j}:Token" for j in range(m))
    actors = "\n".join(
        f"bigactor g{i} hosted_at bag{i} {{ control(GRAB(t{i % m})); control(GRAB(t{(i + 1) % m})); }}"
        for i in range(n)
    )
    return f"""model "{GRAB_MODEL}";
bigraph {{ room:Room.({bags} | {tokens}) }}
nodes {", ".join(f"t{j}" for j in range(m))};
locality CHILDREN(PARENT(HOST));
{actors}
"""


def dining_model(n: int) -> str:
    names = "".join(f"%name P{i}; %name F{i};\n" for i in range(1, n + 1))
    table = " | ".join(f"F[F{i}] | P[F{i},P{i},F{i % n + 1}]" for i in range(1, n + 1))
    return f"""{names}
%passive F : 1; %passive P : 3; %passive Q : 1;
P[lf,p,rf] || F[lf] -> P[lf,p,rf].F[lf] || Q[lf];
P[lf,p,rf].F[lf] || F[rf] -> P[lf,p,rf].(F[lf] | F[rf]) || Q[rf];
P[lf,p,rf].(F[lf] | F[rf]) || Q[lf] -> P[lf,p,rf].F[rf] || F[lf];
P[lf,p,rf].F[rf] || Q[rf] -> P[lf,p,rf] || F[rf];
{table};
"""


OURS = r"""
import json, resource, sys, time, tracemalloc
sys.path.insert(0, {root!r})
from checker.engine.bigmc_properties import check_model  # imported before the clock starts, as Maude's module is
from checker.engine.explore import explore
from semantics.bigactors.executions import BigActorSystem
from semantics.bigraphs.reactive_system import ReactiveSystem
from semantics.bigraphs.bgm import read_model
from specs.language import read_spec
before = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
kind, text, reduced = {kind!r}, {text!r}, {reduced!r}
if kind == "bas":
    ts = BigActorSystem(read_spec(text, "bench.bas"), eta_as_multiset=reduced)
else:
    ts = ReactiveSystem(read_model(text, "bench.bgm"))
start = time.perf_counter()
if kind == "bgm-property":  # to the first violation of its %property lines, as `explore` runs it
    space, _ = check_model(ts.system, symmetry=reduced)
elif kind == "bgm" and reduced:  # the whole space, one state per orbit of the ring's rotations
    space, _ = check_model(ts.system, symmetry=True)
else:
    space = explore(ts, partial_order=reduced)
seconds = time.perf_counter() - start
after = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
states, traced, in_orbits = space.states, None, space.symmetric
if states <= {traced_up_to} and (kind == "bas" or kind == "bgm" and not reduced):  # the plain space
    # the memory the explored space keeps, exactly: a second, untimed exploration traced
    del space
    tracemalloc.start()
    again = explore(ts, partial_order=reduced)
    traced = tracemalloc.get_traced_memory()[0]
    tracemalloc.stop()
    assert again.states == states
print(json.dumps({{"states": states, "seconds": seconds, "kb": after - before, "traced": traced,
    "in_orbits": in_orbits}}))
"""

DEADLOCK = "%property deadlock_free !terminal();\n"

TRACED_UP_TO = 25_000
"""Spaces up to this size are explored a second time under tracemalloc (2–3× slower) to
measure what they keep; larger ones are measured by the growth of the peak resident set."""


REPEATS = 5
"""Rounds of the measurements of one system where its space has fewer than
``REPEAT_UP_TO`` states, the median of each kept, and the median of each round's ratio
of ours to a peer's: a shared virtual machine's speed drifts by ±25 % over minutes
(the same work's CPU time with it), Maude's clock by up to 2×; the runs of one round
meet the same speed."""
REPEAT_UP_TO = 25_000


def interleaved(measures: dict[str, Callable[[], dict | None]]) -> dict[str, dict | None]:
    """Each of one system's measurements once per round — ours, each peer's, in turn —
    and the median (by time) of each over the rounds: a peer and ours meet the same
    drift of the machine, within the same minute.  REPEATS rounds where the first
    measurement's space is small enough, one above (minutes each)."""
    runs: dict[str, list[dict]] = {name: [] for name in measures}
    rounds = 1
    while True:
        for name, measure in measures.items():
            found = measure()
            if found is not None:
                runs[name].append(found)
        first = next(iter(runs.values()))
        if rounds == REPEATS or not first or first[0]["states"] >= REPEAT_UP_TO:
            break
        rounds += 1
    return {
        name: {**sorted(done, key=lambda r: r["seconds"])[len(done) // 2], "rounds": [r["seconds"] for r in done]}
        if done
        else None
        for name, done in runs.items()
    }


def per_round(slower: dict, faster: dict) -> float:
    """The median over the rounds of ``slower``'s time ÷ ``faster``'s, each in one round."""
    ratios = sorted(s / f if f else float("inf") for s, f in zip(slower["rounds"], faster["rounds"], strict=True))
    return ratios[len(ratios) // 2]


def ours(kind: str, text: str, reduced: bool = False) -> Callable[[], dict]:
    """One run of our exploration, each in a fresh process: the whole space, or
    (``reduced``) with η as a multiset and the partial-order reduction, as ``explore``
    runs by default."""
    code = OURS.format(root=str(ROOT), kind=kind, text=text, traced_up_to=TRACED_UP_TO, reduced=reduced)

    def run() -> dict:
        done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
        return json.loads(done.stdout)

    return run


MAUDE_DINING = """
mod DINING is
  protecting NAT .
  sorts Item Soup .
  subsort Item < Soup .
  op none : -> Soup [ctor] .
  op __ : Soup Soup -> Soup [ctor assoc comm id: none] .
  ops F Q : Nat -> Item [ctor] .
  op P : Nat Nat Nat Soup -> Item [ctor] .
  vars L R I : Nat .
  rl [left] : P(L, I, R, none) F(L) => P(L, I, R, F(L)) Q(L) .
  rl [right] : P(L, I, R, F(L)) F(R) => P(L, I, R, F(L) F(R)) Q(R) .
  rl [dropl] : P(L, I, R, F(L) F(R)) Q(L) => P(L, I, R, F(R)) F(L) .
  rl [dropr] : P(L, I, R, F(R)) Q(R) => P(L, I, R, none) F(R) .
endm
"""

MAUDE_GRABBERS = """
mod GRABBERS is
  protecting NAT .
  sorts Actor Actors Req Reqs Tok Toks Host Hosts Conf .
  subsort Actor < Actors .  subsort Req < Reqs .  subsort Tok < Toks .  subsort Host < Hosts .
  op a : Nat Nat -> Actor [ctor] .              --- bigActor i, at its k-th command
  op noA : -> Actors [ctor] .
  op __ : Actors Actors -> Actors [ctor assoc comm id: noA] .
  op h : Nat -> Host [ctor] .                   --- i still has its host (D5)
  op noH : -> Hosts [ctor] .
  op __ : Hosts Hosts -> Hosts [ctor assoc comm id: noH] .
  op r : Nat Nat -> Req [ctor] .                --- (g_i, control(GRAB(t_j)))
  op noR : -> Reqs [ctor] .
  op _;_ : Reqs Reqs -> Reqs [ctor assoc id: noR] .   --- η keeps request order
  op room : Nat -> Tok [ctor] .
  op bag : Nat Nat -> Tok [ctor] .
  op noT : -> Toks [ctor] .
  op __ : Toks Toks -> Toks [ctor assoc comm id: noT] .
  op <_|_|_|_> : Actors Hosts Reqs Toks -> Conf [ctor] .
  op want : Nat Nat -> Nat .                    --- the token of i's k-th request
  op M : -> Nat .
  vars I J K : Nat .  var AS : Actors .  var HS : Hosts .  vars R1 R2 : Reqs .  var TS : Toks .
  eq want(I, K) = (I + K) rem M .
  crl [req] : < a(I, K) AS | HS | R1 | TS > => < a(I, s K) AS | HS | R1 ; r(I, want(I, K)) | TS > if K < 2 .
  rl [nil] : < a(I, 2) AS | h(I) HS | R1 | TS > => < AS | HS | R1 | TS > .
  rl [ctr] : < AS | h(I) HS | R1 ; r(I, J) ; R2 | room(J) TS > => < AS | h(I) HS | R1 ; R2 | bag(I, J) TS > .
endm
"""


MAUDE = r"""
import json, sys, time
import maude
maude.init(advise=False)
module, name, initial = {module!r}, {name!r}, {initial!r}
maude.input(module)
mod = maude.getModule(name)
term = mod.parseTerm(initial)
pattern = mod.parseTerm("X:" + ("Soup" if name.startswith("DINING") else "Conf"))
start = time.perf_counter()
states = sum(1 for _ in term.search(maude.ANY_STEPS, pattern))
print(json.dumps({{"states": states, "seconds": time.perf_counter() - start}}))
"""


def maude_count(module: str, name: str, initial: str, extra: str = "") -> Callable[[], dict | None]:
    """One run of Maude's ``search`` of the whole space, each in a fresh process as ours
    are (a search run again in the same process is up to 2× faster than the first);
    None without the ``maude`` package."""
    code = MAUDE.format(module=module.replace("endm", extra + "\nendm"), name=name, initial=initial)

    def run() -> dict | None:
        try:
            import maude  # noqa: F401
        except ImportError:
            return None
        done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
        return json.loads(done.stdout)

    return run


def bigmc_run(model: str) -> Callable[[], dict | None]:
    """One run of BigMC on ``model`` (with ``%check;``: without it BigMC checks
    nothing), the whole space (no step bound, no progress reports), in its own process:
    its CPU time (user + system), its peak resident set, the states it reports, and
    whether it stopped at a violation.  None without a BigMC binary."""

    def run() -> dict | None:
        binary = os.environ.get("BIGMC") or shutil.which("bigmc")
        if binary is None:
            return None
        with tempfile.TemporaryDirectory() as scratch:
            path = Path(scratch) / "model.bgm"
            path.write_text(model + "%check;\n", encoding="utf-8")
            start = time.perf_counter()
            child = subprocess.Popen(
                [binary, "-m", str(10**12), "-r", "0", str(path)], stdout=subprocess.PIPE, stderr=subprocess.STDOUT
            )
            assert child.stdout is not None
            out = child.stdout.read().decode(errors="replace")
            child.stdout.close()
            _, status, usage = os.wait4(child.pid, 0)  # this child's own usage
            child.returncode = os.waitstatus_to_exitcode(status)
            wall = time.perf_counter() - start
        # the last report of a whole space: "[mc::report] [q: 0 / g: 6561] @ 6562"
        reports = [line for line in out.splitlines() if "[mc::report]" in line]
        return {
            "states": int(reports[-1].split("g: ")[1].split("]")[0]) if reports else None,
            "seconds": usage.ru_utime + usage.ru_stime,
            "wall": wall,
            "kb": usage.ru_maxrss,
            "violated": "Found violation" in out,
        }

    return run


def row(name, our, peer) -> str:
    rate = our["states"] / our["seconds"]
    if our["traced"] is not None:
        per_state = f"{our['traced'] / our['states']:,.0f}"
    else:  # the peak resident set's growth: the space and the garbage of building it
        per_state = f"≈ {our['kb'] * 1024 / our['states']:,.0f}"
    if peer is None:
        return f"| {name} | {our['states']} | {rate:,.0f} | {per_state} | – | – | – |"
    same = "" if peer["states"] == our["states"] else f" (Maude: {peer['states']})"
    ratio = per_round(our, peer)
    return (
        f"| {name} | {our['states']}{same} | {rate:,.0f} | {per_state} | "
        f"{peer['states'] / peer['seconds']:,.0f} | {ratio:,.0f}× | {our['seconds']:.2f} s / {peer['seconds']:.3f} s |"
    )


def reduced_row(name: str, full: dict, reduced: dict, peer: dict | None) -> str:
    """The same system explored with the reductions: its states and time beside the
    whole space's and the peer's full search."""
    if peer is None:
        return f"| {name} | {full['states']} | {reduced['states']} | {reduced['seconds']:.2f} s | – | – |"
    ratio = per_round(reduced, peer)
    return (
        f"| {name} | {full['states']} | {reduced['states']} | {reduced['seconds']:.2f} s | "
        f"{peer['seconds']:.3f} s | {ratio:.2f} |"
    )


def main() -> None:
    systems = sys.argv[1].split(",") if len(sys.argv) > 1 else ["grabbers", "dining"]
    print("| system | states | ours: states/s | ours: bytes/state | Maude: states/s | ours ÷ Maude (time) | times |")
    print("|---|---:|---:|---:|---:|---:|---|")
    grabbers = {}
    for n, m in [(2, 2), (2, 3), (3, 3), (3, 4), (4, 4)] if "grabbers" in systems else []:
        actors = " ".join(f"a({i}, 0)" for i in range(n))
        hosts = " ".join(f"h({i})" for i in range(n))
        tokens = " ".join(f"room({j})" for j in range(m))
        spec = grabbers_spec(n, m)
        found = interleaved(
            {
                "whole": ours("bas", spec),
                "maude": maude_count(
                    MAUDE_GRABBERS, "GRABBERS", f"< {actors} | {hosts} | noR | {tokens} >", extra=f"  eq M = {m} ."
                ),
                "reduced": ours("bas", spec, reduced=True),
            }
        )
        grabbers[(n, m)] = found
        print(row(f"grabbers N={n} M={m}", found["whole"], found["maude"]))
    dining: dict[int, dict[str, dict | None]] = {}
    for n in [3, 4, 5, 6, 7, 8, 9] if "dining" in systems else []:
        soup = " ".join(f"F({i}) P({i}, {i}, {i % n + 1}, none)" for i in range(1, n + 1))
        measures = {"whole": ours("bgm", dining_model(n)), "maude": maude_count(MAUDE_DINING, "DINING", soup)}
        if n >= 6:  # the reductions, and BigMC on the very same files, in the same rounds
            measures |= {
                "symmetry": ours("bgm", dining_model(n), reduced=True),
                "violation": ours("bgm-property", dining_model(n) + DEADLOCK),
                "violation_symmetry": ours("bgm-property", dining_model(n) + DEADLOCK, True),
                "bigmc": bigmc_run(dining_model(n)),
                "bigmc_violation": bigmc_run(dining_model(n) + DEADLOCK),
            }
        dining[n] = found = interleaved(measures)
        print(row(f"dining N={n}", found["whole"], found["maude"]))
    print()
    print(
        "| system | states, whole | states, reduced | ours, reduced | Maude, whole (`search`) | ours reduced ÷ Maude |"
    )
    print("|---|---:|---:|---:|---:|---:|")
    for (n, m), found in grabbers.items():
        print(reduced_row(f"grabbers N={n} M={m}", found["whole"], found["reduced"], found["maude"]))
    print()
    print("| system | ours: states (orbits) | ours: time | Maude, whole (`search`) | ours ÷ Maude |")
    print("|---|---:|---:|---:|---:|")
    reduced = {n: found for n, found in dining.items() if "symmetry" in found}
    for n, found in reduced.items():
        peer = found["maude"]
        for what, name in [
            ("whole space, `--symmetry`", "symmetry"),
            ("`deadlock_free`, on the fly", "violation"),
            ("`deadlock_free`, on the fly, `--symmetry`", "violation_symmetry"),
        ]:
            our = found[name]
            assert our is not None
            ratio = f"{per_round(our, peer):.1f}" if peer else "–"
            whole = f"{peer['seconds']:.3f} s" if peer else "–"
            orbits = f" ({our['in_orbits']} in all)" if our["in_orbits"] else ""
            print(f"| dining N={n}, {what} | {our['states']}{orbits} | {our['seconds']:.2f} s | {whole} | {ratio} |")
    print()
    print(
        "| dining | BigMC: states, CPU, peak RSS | ours: time (BigMC ÷ ours) | ours `--symmetry` (BigMC ÷ ours) "
        "| BigMC to the `deadlock_free` violation | ours (BigMC ÷ ours) | ours `--symmetry` (BigMC ÷ ours) |"
    )
    print("|---|---:|---:|---:|---:|---:|---:|")
    for n, found in reduced.items():
        whole, stop = found["bigmc"], found["bigmc_violation"]
        if whole is None or stop is None:
            print(f"| N={n} | – (no BigMC binary: set $BIGMC) | | | | | |")
            continue

        def versus(name: str, theirs: dict, found: dict = found) -> str:
            our = found[name]
            return f"{our['seconds']:.2f} s ({per_round(theirs, our):.1f}×)"

        print(
            f"| N={n} | {whole['states']}, {whole['seconds']:.2f} s, {whole['kb'] / 1024:,.0f} MiB "
            f"| {versus('whole', whole)} | {versus('symmetry', whole)} "
            f"| {stop['seconds']:.2f} s{'' if stop['violated'] else ' (no violation!)'} "
            f"| {versus('violation', stop)} | {versus('violation_symmetry', stop)} |"
        )


if __name__ == "__main__":
    main()
