"""How bigraphs and configurations show themselves in Jupyter (``_repr_svg_``).

The semantics draws nothing itself (drawing runs a layout program, which is I/O): a
renderer is registered from outside — importing :mod:`checker.pictures.render` registers the
project's — and until then the objects show as text.

    >>> from semantics.bigraphs import display
    >>> before = display._renderer
    >>> register(lambda thing: f"<svg><title>{thing}</title></svg>"); svg_of("a.b")
    '<svg><title>a.b</title></svg>'
    >>> register(before)  # the registration is global: put the previous one back
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

_renderer: Callable[[Any], str | None] | None = None


def register(renderer: Callable[[Any], str | None]) -> None:
    global _renderer
    _renderer = renderer


def svg_of(thing: Any) -> str | None:
    """The picture of a bigraph or configuration as SVG text, or None (no renderer)."""
    return None if _renderer is None else _renderer(thing)
