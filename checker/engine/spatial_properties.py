"""What ``explore --check`` decides of a logical-space spec (thesis §5.6), beside the
properties every spec has:

* ``consistency`` — every reachable configuration's S is consistent (Def 5.4); a
  violation names the relation and the locations;
* ``lemmas`` — Lemmas 5.2 and 5.3, checked on every step they speak of: after
  ⟨sense : OBS(a, q)⟩, S′ is locally consistent with respect to the observation L_q;
  around ⟨actuate : CTR(a, R ⇒ R′)⟩, S is locally consistent with respect to R before
  and S′ with respect to R′ after (Def 5.7).  They are theorems of the thesis: a
  violation means the semantics here, or the thesis, is wrong;
* ``thm5.1``, ``thm5.2`` — Theorems 5.1 and 5.2 in every reachable configuration, for
  every pending control request and every occurrence R of its redex: if S is consistent
  and R ⊆L L, then P_R ⊆P P (5.1); if R ⊆L L and P_R ⊆P P and β interprets some name of
  R, then S is locally consistent with respect to R (5.2, with dom(R) for the thesis's
  dom(L)).


    >>> from specs.language import load_spec
    >>> print(consistency(load_spec("paper_examples/ex5_6_inconsistent.bas").initial()))
    S is not consistent (Def 5.4): parent: uav0 is in shore in the logical model, but β(uav0) = uav0 lies in searchArea0, not in β(shore) = shore
"""

from __future__ import annotations

from checker.engine.monitors import KEPT, Monitor, MonitorStep, refused
from semantics.bigraphs.bigraph import Bigraph
from semantics.bigraphs.matching import occurrences
from semantics.errors import RuleError
from semantics.logical_space.configuration import SpatialConfiguration
from semantics.logical_space.rules import reactum_relations, redex_relations
from semantics.logical_space.spatial import logical_relations, physical_relations
from semantics.logical_space.system import SpatialSystem
from semantics.transitions import Refusal, RuleName

SPATIAL_PROPERTIES = ("consistency", "lemmas", "thm5.1", "thm5.2")


def consistency(c: SpatialConfiguration) -> str | None:
    """Def 5.4 in one configuration: None, or the first inconsistency."""
    problems = c.structure.inconsistencies()
    return f"S is not consistent (Def 5.4): {problems[0]}" if problems else None


def _instances(system: SpatialSystem, c: SpatialConfiguration):
    """(request, R) for every pending control request and every occurrence of its redex."""
    for r in c.requests:
        if r.kind != "control":
            continue
        try:
            use = system.model.use(r.command.rule, r.command.args, c.bigraph, c.host(r.actor))
        except RuleError:
            continue
        for occurrence in occurrences(c.bigraph, use.redex, use.literal):
            yield r, redex_relations(use, occurrence, c.bigraph)


def theorem_5_1(system: SpatialSystem):
    """Thm 5.1 (and Lemma 5.1, which it restates for one redex) in one configuration:
    where S is consistent, every pending control request's redex that is logically
    contained in L (R ⊆L L) has its canonical P_R physically contained in P."""

    def check(c: SpatialConfiguration) -> str | None:
        S = c.structure
        if not S.is_consistent():
            return None
        for r, R in _instances(system, c):
            if R <= logical_relations(c.bigraph) and not S.canonical(R) <= physical_relations(c.physical):
                return f"Theorem 5.1 fails for {r}: S is consistent and R ⊆L L, but P_R ⊈P P"
        return None

    return check


def theorem_5_2(system: SpatialSystem):
    """Thm 5.2 in one configuration: a pending control request that is logically and
    physically executable finds S locally consistent with respect to its redex."""

    def check(c: SpatialConfiguration) -> str | None:
        S = c.structure
        beta = S.interpretation
        for r, R in _instances(system, c):
            executable = R <= logical_relations(c.bigraph) and S.canonical(R) <= physical_relations(c.physical)
            if executable and any(n in beta for n in R.domain) and not S.is_locally_consistent(R):
                return f"Theorem 5.2 fails for {r}: it is logically and physically executable, but S is not locally consistent with respect to R"
        return None

    return check


class Lemmas(Monitor):
    """Lemma 5.2 on every ⟨sense⟩ (S′ is locally consistent with respect to the
    observation) and Lemma 5.3 on every ⟨actuate⟩ (S before it with respect to R, S′ after
    it with respect to R′)."""

    name = "lemmas"

    def step(self, system: SpatialSystem, state, c, t) -> MonitorStep:
        rule = t.rule
        if rule is RuleName.SENSE:
            observation = t.message.value
            if isinstance(observation, Bigraph) and not t.target.structure.is_locally_consistent(
                logical_relations(observation)
            ):
                return refused(
                    f"Lemma 5.2 fails: after {t.label}, S′ is not locally consistent with respect to "
                    f"the observation {observation}",
                )
        if rule is RuleName.ACTUATE:
            use, occurrence = t.reaction.rule, t.reaction.occurrence
            if not c.structure.is_locally_consistent(redex_relations(use, occurrence, c.bigraph)):
                return refused(f"Lemma 5.3 fails: before {t.label}, S is not locally consistent with respect to R")
            if not t.target.structure.is_locally_consistent(reactum_relations(use, t.target.bigraph)):
                return refused(f"Lemma 5.3 fails: after {t.label}, S′ is not locally consistent with respect to R′")
        return KEPT


# ---- Theorem 5.4: its hypotheses as monitors, its conclusion as a state check ----------


class PartitioningControl(Monitor):
    """Def 5.15: the agents' control requests touch disjoint parts of the logical model —
    checked on the executions: the names each agent's actuated R and R′ use so far (the
    smallest L_a the definition could choose) never meet another agent's."""

    name = "partitioning control"

    def start(self, system, c0):
        return frozenset()

    def step(self, system: SpatialSystem, state, c, t) -> MonitorStep:
        if t.rule is not RuleName.ACTUATE:
            return MonitorStep(True, state)
        use, occurrence = t.reaction.rule, t.reaction.occurrence
        used = redex_relations(use, occurrence, c.bigraph).domain | reactum_relations(use, t.target.bigraph).domain
        table = {a: set(names) for a, names in state}
        mine = table.setdefault(t.served.actor, set())
        mine |= used
        for other, names in sorted(table.items()):
            shared = names & mine if other != t.served.actor else set()
            if shared:
                return refused(
                    f"{t.label}: {t.served.actor} and {other} both control {', '.join(sorted(shared))} (Def 5.15)",
                )
        return MonitorStep(True, frozenset((a, frozenset(n)) for a, n in table.items()))

    def describe(self, state) -> str:
        return "; ".join(f"{a} controls {{{', '.join(sorted(n))}}}" for a, n in sorted(state)) or "nobody has acted yet"


class UnobtrusiveEnvironment(Monitor):
    """Def 5.14: an ⟨env : P′⟩ step keeps P_R ⊆P P′ for every pending control request's R.
    As the definition is written, an environment step with no control request pending
    is unobtrusive, whatever it does to the places a later request will need (Thm 5.4's
    proof assumes more: unobtrusiveness with respect to R from c0 on)."""

    name = "unobtrusive environment"

    def step(self, system: SpatialSystem, state, c, t) -> MonitorStep:
        if t.rule is not RuleName.ENV:
            return KEPT
        after = physical_relations(t.target.physical)
        for r, R in _instances(system, c):
            if not c.structure.canonical(R) <= after:
                return refused(f"{t.label} is obtrusive for {r}: P_R ⊈P P′ (Def 5.14)")
        return KEPT


def actuatable(system: SpatialSystem):
    """Theorem 5.4's conclusion in one configuration: every pending control request that
    is logically executable (R ⊆L L) can be actuated (some ⟨actuate⟩ serves it)."""
    from semantics.logical_space.rules import actuate

    def check(c: SpatialConfiguration) -> str | None:
        served = {id(t.served) for t in actuate(system, c) if not isinstance(t, Refusal)}
        for r, R in _instances(system, c):
            if R <= logical_relations(c.bigraph) and id(r) not in served:
                # ⟨actuate⟩ refuses a pending control request it does not serve, for each
                # way it fails (a rule it cannot use, no occurrence, a premise): so one is there
                reason = next(
                    o.reason for o in actuate(system, c, r.actor) if isinstance(o, Refusal) and o.request is r
                )
                return f"{r} cannot be actuated: {reason}"
        return None

    return check
