"""The checker: one engine over any :class:`semantics.transitions.Model` — exhaustive
exploration (BFS, DFS), random simulation, monitors, properties and theorems."""
