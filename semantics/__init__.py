"""The semantics of BigActors and logical-space computing (Pereira, UC Berkeley 2015).

Pure: no input or output, no knowledge of the checker.  One module per mathematical
object, each opening with the thesis section it encodes:

* :mod:`~semantics.bigraph` — concrete bigraphs (Def 2.1); :mod:`~semantics.canonical`
  — their equality and fingerprint; :mod:`~semantics.algebra` — composition and tensor
  (Defs 2.3, 2.4); :mod:`~semantics.sorting` — place sortings (Def 2.2);
* :mod:`~semantics.syntax`, :mod:`~semantics.terms`, :mod:`~semantics.model` — BGM terms
  and model files (Fig 4.14, BigMC, BARS, D1);
* :mod:`~semantics.queries` — queries (§2.2, §4.6); :mod:`~semantics.rules`,
  :mod:`~semantics.matching`, :mod:`~semantics.decomposition` — reaction rules, their
  occurrences and reactions; :mod:`~semantics.locality` — local control (§2.3, D4).
"""
