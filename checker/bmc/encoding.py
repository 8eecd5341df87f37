"""The ground instances of :mod:`checker.bmc.ground` as an SMT transition relation.

State i is one integer per component: a valued component holds the index of its value
in the component's list of values, a counted one (η, μ) the number of copies.  Step i
chooses one ground instance, ``sel_i``; the instance's ``pre`` and ``takes`` hold in
state i, its ``writes`` and ``adds`` are state i+1, and every other component is as
it was:

    sel_i = k  ⇒  pre_k(s_i)                     (the premises of instance k)
    s_{i+1}[c] = if sel_i ∈ W_c(v) then v … else s_i[c]    (W_c(v): the instances writing v)
    s_{i+1}[n] = s_i[n] + [sel_i adds n] − [sel_i takes n]

so one step costs the instances and their writes, not the instances times the
components.  Def 3.9's terminal configurations and Def 3.10's stuck ones, and a spec's
invariants (tabulated over the components they read), are predicates of one state.
"""

from __future__ import annotations

import itertools
from collections import defaultdict
from collections.abc import Hashable, Mapping
from typing import Any, cast

from checker.bmc.ground import UNBOUND, Ground, Key, OutsideFragment, components, tag
from semantics.bigactors.behaviour import Lit
from semantics.bigactors.configuration import Actor, Configuration
from semantics.bigactors.invariants import Invariant, applications
from semantics.bigactors.values import Value

MAX_TABLE = 100_000
"""The most combinations of values an invariant is tabulated over."""


class Encoding:
    """The z3 terms of a ground system: its states, steps and predicates."""

    def __init__(self, ground: Ground) -> None:
        import z3

        self.z3 = z3
        self.ground = ground
        self.valued = sorted(ground.values, key=repr)
        self.index = {k: {tag(v): n for n, v in enumerate(ground.values[k])} for k in self.valued}
        self.counted = list(ground.counted)
        self.states: list[dict[Key, Any]] = []
        self._premises: dict[tuple[int, int], Any] = {}
        self.choices: list[Any] = []
        writers: dict[Key, dict[int, list[int]]] = defaultdict(lambda: defaultdict(list))
        self.adders: dict[Key, list[int]] = defaultdict(list)
        self.takers: dict[Key, list[int]] = defaultdict(list)
        for n, instance in enumerate(ground.instances):
            for k, v in instance.writes:
                writers[k][self.value(k, v)].append(n)
            for k in instance.adds:
                self.adders[k].append(n)
            for k in instance.takes:
                self.takers[k].append(n)
        self.writers = writers

    def value(self, key: Key, value: Hashable) -> int:
        return self.index[key][tag(value)]

    # -- states ------------------------------------------------------------------------

    def state(self, i: int) -> dict[Key, Any]:
        """The variables of state i (made on first use), with their domains asserted by
        :meth:`domains`."""
        while len(self.states) <= i:
            j = len(self.states)
            names = {k: f"s{j}.{n}" for n, k in enumerate(self.valued + self.counted)}
            self.states.append({k: self.z3.Int(name) for k, name in names.items()})
        return self.states[i]

    def domains(self, i: int) -> Any:
        """State i holds values found within i rounds of the closure (the steps imply
        it; said, it prunes)."""
        z3 = self.z3
        s = self.state(i)
        bounds = [z3.And(0 <= s[k], s[k] < self.ground.bound(k, i)) for k in self.valued]
        bounds += [s[k] >= 0 for k in self.counted]
        return z3.And(bounds)

    def holds(self, i: int, values: Mapping[Key, Hashable], counts: Mapping[Key, int]) -> Any:
        """State i is the configuration with these components."""
        z3 = self.z3
        s = self.state(i)
        return z3.And(
            [s[k] == self.value(k, v) for k, v in values.items() if k in self.index]
            + [s[k] == counts.get(k, 0) for k in self.counted]
            # a component a configuration does not name (a dead bigActor's pc) is free
        )

    def initial(self) -> Any:
        return self.z3.Or([self.holds(0, values, counts) for values, counts in self.ground.initial])

    def decoded(self, model: Any, i: int) -> tuple[dict[Key, Hashable], dict[Key, int]]:
        """State i of a model of z3's: its values and counts."""
        s = self.state(i)
        values = {k: self.ground.values[k][model.eval(s[k], model_completion=True).as_long()] for k in self.valued}
        counts = {k: model.eval(s[k], model_completion=True).as_long() for k in self.counted}
        return values, counts

    def chosen(self, model: Any, i: int) -> int:
        """The instance step i of a model takes."""
        return model.eval(self.choices[i], model_completion=True).as_long()

    def agrees(self, c: Configuration, values: Mapping[Key, Hashable], counts: Mapping[Key, int]) -> bool:
        """Whether configuration c has the components of a state of a model (a dead
        bigActor's continuation and E are no component of it)."""
        mine, my_counts = components(self.ground.actors, self.ground.variables, c)
        if any(k not in counts for k in my_counts):
            return False
        if any(my_counts.get(k, 0) != n for k, n in counts.items()):
            return False
        return all(k in values and tag(v) == tag(values[k]) for k, v in mine.items())

    # -- steps -------------------------------------------------------------------------

    def premises(self, i: int, n: int) -> Any:
        """Instance n's premises in state i (made once: the step and the stuck check
        both need them)."""
        found = self._premises.get((i, n))
        if found is None:
            s = self.state(i)
            instance = self.ground.instances[n]
            found = self._premises[(i, n)] = self.z3.And(
                [s[k] == self.value(k, v) for k, v in instance.pre] + [s[k] >= 1 for k in instance.takes]
            )
        return found

    def step(self, i: int) -> Any:
        """State i —sel_i→ state i+1."""
        z3 = self.z3
        s, t = self.state(i), self.state(i + 1)
        sel = z3.Int(f"sel{i}")
        if len(self.choices) <= i:
            self.choices.append(sel)
        count = self.ground.available(i)  # the others need values state i cannot hold
        parts = [0 <= sel, sel < count]
        parts += [z3.Implies(sel == n, self.premises(i, n)) for n in range(count)]
        for k in self.valued:
            after = s[k]
            for v, instances in self.writers.get(k, {}).items():
                if (chosen := self._chosen(sel, instances, count)) is not None:
                    after = z3.If(chosen, v, after)
            parts.append(t[k] == after)
        for k in self.counted:
            delta = 0
            if (added := self._chosen(sel, self.adders.get(k, []), count)) is not None:
                delta = delta + z3.If(added, 1, 0)
            if (taken := self._chosen(sel, self.takers.get(k, []), count)) is not None:
                delta = delta - z3.If(taken, 1, 0)
            parts.append(t[k] == s[k] + delta)
        parts.append(self.domains(i + 1))
        return z3.And(parts)

    def _chosen(self, sel: Any, instances: list[int], count: int) -> Any:
        """sel is one of the instances (those below count), or None if none is."""
        here = [n for n in instances if n < count]
        if not here:
            return None
        return self.z3.Or([sel == n for n in here]) if len(here) > 1 else sel == here[0]

    # -- predicates of a state ----------------------------------------------------------

    def terminal(self, i: int, letters_left: bool = False) -> Any:
        """Def 3.9: μ = ∅, η = ∅, and every live bigActor is at ready(x); with
        ``letters_left`` (the conclusion of Thms 3.3r, 3.4r), μ may keep messages to
        bigActors that have ended."""
        z3 = self.z3
        s = self.state(i)
        empty = [s[k] == 0 for k in self.counted if not (letters_left and k[0] == "mu")]
        for k in self.counted if letters_left else ():
            if k[0] == "mu":
                to = k[1].to
                dead = s[("alive", to)] == self.value(("alive", to), False) if to in self.ground.actors else True
                empty.append(z3.Or(s[k] == 0, dead))
        waiting = []
        for a in self.ground.actors:
            alive = s[("alive", a)] == self.value(("alive", a), True)
            ready = [s[("pc", a)] == self.value(("pc", a), pc) for pc in self.ground.ready[a]]
            waiting.append(z3.Implies(alive, z3.Or(ready)))
        return z3.And(empty + waiting)

    def stuck(self, i: int, letters_left: bool = False) -> Any:
        """Def 3.10's unsafe configuration: not terminal, and no instance applies."""
        z3 = self.z3
        enabled = [self.premises(i, n) for n in range(self.ground.available(i))]
        return z3.And(z3.Not(self.terminal(i, letters_left)), z3.Not(z3.Or(enabled)))

    def violates(self, i: int, invariant: Invariant) -> Any:
        """State i breaks the invariant: one of the combinations of the values it reads
        where :meth:`Invariant.check` fails."""
        z3 = self.z3
        s = self.state(i)
        keys = self._reads(invariant)
        domains = [self.ground.values[k][: self.ground.bound(k, i)] for k in keys]
        size = 1
        for d in domains:
            size *= len(d)
        if size > MAX_TABLE:
            raise OutsideFragment(
                f"invariant {invariant.name} reads {len(keys)} components with {size:,} combinations of values; "
                f"bmc tabulates at most {MAX_TABLE:,}",
                invariant.position,
            )
        bad = []  # over the values state i may hold: none, and z3 need not be asked
        for values in itertools.product(*domains):
            assignment = dict(zip(keys, values, strict=True))
            if invariant.check(self._configuration(assignment)) is not None:
                bad.append(z3.And([s[k] == self.value(k, v) for k, v in assignment.items()]))
        return z3.Or(bad)

    def _reads(self, invariant: Invariant) -> list[Key]:
        """The components the invariant's functions read (see invariants.functions_at)."""
        unsupported = invariant.functions & {"pending", "messages", "terminal"}
        if unsupported:
            raise OutsideFragment(
                f"invariant {invariant.name} calls {', '.join(sorted(f + '()' for f in unsupported))}: bmc tabulates "
                "invariants over B, hosts, who is alive and E, not over the sizes of η and μ",
                invariant.position,
            )
        actors = self.ground.actors
        keys: list[Key] = []
        if "observe" in invariant.functions:
            keys.append(("B",))
            if _may_read_hosting(invariant.expr):
                keys += [("host", a) for a in actors] + [("alive", a) for a in actors]
        if "host" in invariant.functions:
            keys += [("host", a) for a in actors]
        if invariant.functions & {"alive", "env"}:
            keys += [("alive", a) for a in actors]
        if "env" in invariant.functions:
            keys += [("env", a, x) for a in actors for x in self.ground.variables[a]]
        return list(dict.fromkeys(keys))

    def _configuration(self, assignment: Mapping[Key, Hashable]) -> Configuration:
        actors = {}
        for a in self.ground.actors:
            if assignment.get(("alive", a), True):
                env = {
                    x: cast(Value, v)
                    for x in self.ground.variables[a]
                    if (v := assignment.get(("env", a, x), UNBOUND)) is not UNBOUND
                }
                actors[a] = Actor.make(env, ())
        hosts = {a: h for a in self.ground.actors if isinstance(h := assignment.get(("host", a)), str)}
        bigraph = assignment.get(("B",), self.ground.initial[0][0][("B",)])
        return Configuration.make(actors, hosts, (), (), bigraph)  # type: ignore[arg-type]


def _may_read_hosting(expr: object) -> bool:
    """Whether an observe() of the expression may be a HOSTED_AT, which reads every
    host and who is alive: its query says so, or is computed."""
    for call in applications(expr):
        if call.function == "observe" and len(call.args) == 2:
            query = call.args[1]
            if not isinstance(query, Lit) or "HOSTED_AT" in str(query.value):
                return True
    return False
