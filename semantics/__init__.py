"""The semantics of BigActors and logical-space computing (Pereira, UC Berkeley 2015).

Pure: no input or output, no knowledge of the checker.  One sub-package per chapter of
the thesis, each below the next (a package imports only those before it):

* :mod:`semantics.errors`, :mod:`semantics.transitions` — what every semantics shares:
  errors, rule names, labels, transitions with their footprints, refusals, paths and the
  :class:`~semantics.transitions.Model` interface every checker runs on;
* :mod:`semantics.bigraphs` — Chapter 2: bigraphs, their algebra, sortings, terms and BGM
  files, reaction rules, matching, queries and locality, and the plain reactive system;
* :mod:`semantics.bigactors` — Chapter 3: values and behaviours, the host language,
  configurations, the nine rules of Fig 3.13, the actor rules of Fig 3.6, executions
  and their projections, areas of influence and observation;
* :mod:`semantics.logical_space` — Chapter 5: physical models, spatial structures,
  configurations ⟨α | S | η⟩ and the seven rules of §5.5.
"""
