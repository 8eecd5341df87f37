"""Chapter 2 of the thesis: bigraphs and bigraphical reactive systems.

* :mod:`~semantics.bigraphs.bigraph` — concrete bigraphs (Def 2.1);
  :mod:`~semantics.bigraphs.canonical` — their equality and fingerprint;
  :mod:`~semantics.bigraphs.algebra` — composition and tensor (Defs 2.3, 2.4);
  :mod:`~semantics.bigraphs.signature` — controls; :mod:`~semantics.bigraphs.sorting` —
  place sortings (Def 2.2);
* :mod:`~semantics.bigraphs.syntax`, :mod:`~semantics.bigraphs.terms`,
  :mod:`~semantics.bigraphs.bgm` — BGM terms and model files (Fig 4.14, BigMC, BARS, D1);
* :mod:`~semantics.bigraphs.rules`, :mod:`~semantics.bigraphs.matching`,
  :mod:`~semantics.bigraphs.decomposition` — reaction rules (Def 2.5), their occurrences
  and reactions; :mod:`~semantics.bigraphs.library` — the runtime's own rules (§4.4);
  :mod:`~semantics.bigraphs.reactive_system` — Bg(K, R) as a model to explore;
* :mod:`~semantics.bigraphs.queries` — queries (§2.2, §4.6);
  :mod:`~semantics.bigraphs.locality` — local control (§2.3, D4).
"""
