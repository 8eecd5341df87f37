"""The tools over the semantics, one sub-package per job, each below the next:

* :mod:`checker.loading` — reading the user's files (the only input);
* :mod:`checker.reports` — configurations, labels and changes as text;
* :mod:`checker.engine` — the checker: exploration (BFS, DFS), simulation, monitors,
  properties and theorems, over any :class:`semantics.transitions.Model`;
* :mod:`checker.traces` — writing, reading and checking traces and state logs;
* :mod:`checker.pictures` — bigraphs, configurations and traces drawn;
* :mod:`checker.repl` — stepping configurations by hand;
* :mod:`checker.cli` — the ``bigactor`` command.
"""
