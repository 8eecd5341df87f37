"""Chapter 5 of the thesis: logical-space computing.

* :mod:`~semantics.logical_space.physical` — physical models (Def 5.2, §5.3);
* :mod:`~semantics.logical_space.spatial` — spatial structures S = (L, P, β),
  consistency and containment (Defs 5.1–5.7, 5.11–5.13);
* :mod:`~semantics.logical_space.configuration` — configurations ⟨α | S | η⟩ (Def 5.9);
* :mod:`~semantics.logical_space.rules` — the seven rules of §5.5 (Eqs 5.2–5.10).
"""
