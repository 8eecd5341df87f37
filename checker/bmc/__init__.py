"""Bounded model checking of BigActor systems with z3 (``bigactor bmc``).

* :mod:`checker.bmc.ground` — a configuration as finitely many components, and every
  ground instance of Fig 3.13's rules over the values they reach within K steps;
* :mod:`checker.bmc.encoding` — those instances as an SMT transition relation;
* :mod:`checker.bmc.search` — the shortest violation within K steps, replayed through
  the rules themselves.
"""
