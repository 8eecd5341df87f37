"""How reports say things: a count and its noun.

>>> plural(1, "state"), plural(0, "state"), plural(2, "transition")
('1 state', '0 states', '2 transitions')
>>> plural(1_500, "state")
'1,500 states'
"""

from __future__ import annotations


def plural(n: int, noun: str) -> str:
    """``n noun``, the noun plural unless n is 1, n with thousands separated."""
    return f"{n:,} {noun}{'' if n == 1 else 's'}"
