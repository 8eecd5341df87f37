"""The JSON Lines of traces and derivations (checker.traces.json_lines): orjson where it
gives what the standard library gives, the standard library where it would not — so
every value reads and writes as ``json`` reads and writes it."""

from __future__ import annotations

import json

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from checker.traces.json_lines import dumps_line, loads_line

values = st.recursive(
    st.none() | st.booleans() | st.integers() | st.text(),  # integers of any size: the host language's
    lambda inner: st.lists(inner, max_size=4) | st.dictionaries(st.text(max_size=5), inner, max_size=4),
    max_leaves=12,
)


@settings(max_examples=500, deadline=None)
@given(values)
def test_a_line_reads_as_json_reads_it_and_a_written_value_reads_back(value):
    written = json.dumps(value, ensure_ascii=False)
    assert loads_line(written) == json.loads(written)
    assert type(loads_line(written)) is type(json.loads(written))
    assert loads_line(dumps_line(value)) == value
    assert "\n" not in dumps_line(value)


@pytest.mark.parametrize(
    "line", ['{"n": -9223372036854775809}', '{"n": 18446744073709551617}', '{"s": "\\ud800"}', '{"n": 1e400}']
)
def test_where_orjson_would_read_otherwise_json_decides(line):
    assert repr(loads_line(line)) == repr(json.loads(line))  # the very values: an int stays an int


@pytest.mark.parametrize("line", ['{"rule": ', "{'rule': 1}", '{"a": 1} x', ""])
def test_a_line_that_is_not_json_gets_json_s_words_for_why(line):
    with pytest.raises(json.JSONDecodeError) as ours:
        loads_line(line)
    with pytest.raises(json.JSONDecodeError) as theirs:
        json.loads(line)
    assert (ours.value.msg, ours.value.colno) == (theirs.value.msg, theirs.value.colno)
