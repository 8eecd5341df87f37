"""One JSON value per line, read and written fast: orjson, with the standard library
where orjson refuses what JSON allows.

Trace checking reads an event and writes a derivation step per line, and the standard
library's ``json`` took a quarter of a long trace's time doing it.  orjson reads a line
in a quarter of ``json``'s time and writes one in an eighth.  Where it would not give
what ``json`` gives — an integer past 64 bits, which the host language makes and JSON
allows (orjson reads one as a float, and will not write one), a lone surrogate, a line
that is not JSON — ``json`` decides, so every line reads and writes as it did, and a
line that is not JSON gets ``json``'s words for why (the column).  Written lines are compact (no spaces after ``,`` and
``:``); they read back to the same values.

    >>> loads_line('{"rule": "fun", "n": -9223372036854775809}')
    {'rule': 'fun', 'n': -9223372036854775809}
    >>> dumps_line({"label": "⟨fun : a⟩", "n": 2**70})
    '{"label": "⟨fun : a⟩", "n": 1180591620717411303424}'
    >>> dumps_line({"label": "⟨fun : a⟩"})
    '{"label":"⟨fun : a⟩"}'
"""

from __future__ import annotations

import json
from typing import Any

import orjson

_ENCODE = json.JSONEncoder(ensure_ascii=False).encode


def loads_line(line: str) -> Any:
    """The value on a line.  Raises :class:`json.JSONDecodeError` (``msg``, ``colno``)."""
    try:
        value = orjson.loads(line)
    except orjson.JSONDecodeError:
        return json.loads(line)  # json may read it (a lone surrogate, 1e400), or says why not
    # orjson reads an integer past 64 bits as a float, without a word: where a float is,
    # json reads the line again (it gives the integer; a float it gives the same)
    return json.loads(line) if _has_float(value) else value


_NESTED = (float, dict, list)


def _has_float(value: Any) -> bool:
    kind = type(value)
    if kind is float:
        return True
    inside = value.values() if kind is dict else value if kind is list else ()
    return any(type(x) in _NESTED and _has_float(x) for x in inside)


def dumps_line(value: Any) -> str:
    """The value as one line of JSON (without the newline), non-ASCII text as it is."""
    try:
        return orjson.dumps(value).decode()
    except TypeError:  # an integer past 64 bits
        return _ENCODE(value)
