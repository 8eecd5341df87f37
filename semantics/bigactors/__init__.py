"""Chapter 3 of the thesis: BigActors.

* :mod:`~semantics.bigactors.values`, :mod:`~semantics.bigactors.behaviour`,
  :mod:`~semantics.bigactors.host_language` — the syntax of Fig 3.12 and the host
  language e_λ;
* :mod:`~semantics.bigactors.configuration` — configurations ⟨α | host | μ | η | B⟩
  (Def 3.2); :mod:`~semantics.bigactors.system` — a system and its initial configuration;
* :mod:`~semantics.bigactors.rules` — the nine rules of Fig 3.13;
  :mod:`~semantics.bigactors.actor_rules` — the actor semantics of Fig 3.6;
* :mod:`~semantics.bigactors.executions` — executions (Def 3.3), safety (Def 3.10) and
  the projections (Eqs 3.4–3.7);
* :mod:`~semantics.bigactors.areas` — areas of influence and observation (Defs 3.5–3.8);
  :mod:`~semantics.bigactors.invariants` — the invariants a spec states.
"""
