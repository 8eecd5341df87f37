"""What each monitor says of its state along a counterexample (the ``hypotheses`` of a
theorem's JSON report, one line per step), for states of two bigActors: the words a
user reads to see why an execution is or is not within a hypothesis."""

from __future__ import annotations

from checker.engine.monitors import FCFS, AtomicReadWrite, Feedback, Partitioning, _Observed
from checker.engine.spatial_properties import PartitioningControl
from semantics.bigraphs.bigraph import Bigraph
from semantics.bigraphs.signature import Signature


def test_fcfs_counts_the_overtaken_requests():
    assert FCFS().describe((False, False)) == ""
    assert FCFS().describe((True, False, True)) == "pending requests overtaken, which may not be served: 2"


def test_atomic_read_write_names_each_open_window_and_whether_another_acted_in_it():
    monitor = AtomicReadWrite(strict=False)
    assert monitor.describe((frozenset(), frozenset())) == "no read-write window open"
    state = (frozenset({"b", "a"}), frozenset({"b"}))
    assert monitor.describe(state) == "read, not yet written: a, b (another acted since)"


def test_feedback_says_of_each_bigactor_whether_it_may_request():
    monitor = Feedback(on_observation=True)
    assert monitor.describe(frozenset()) == "nobody has observed yet"
    observed = _Observed(frozenset(), Bigraph(Signature([]), controls={}, parent={}), None)
    state = frozenset({("b", None), ("a", observed)})
    assert monitor.describe(state) == "a observed since its last request; b must observe before it requests"


def test_partitioning_lists_each_bigactors_areas_so_far():
    state = frozenset({("b", frozenset({"y", "x"}), frozenset()), ("a", frozenset({"z"}), frozenset({"l"}))})
    assert Partitioning().describe(state) == "a's areas so far: {z}; b's areas so far: {x, y}"


def test_partitioning_control_lists_what_each_agent_controls():
    assert PartitioningControl().describe(frozenset()) == "nobody has acted yet"
    state = frozenset({("uav1", frozenset({"s", "r"})), ("uav0", frozenset({"q"}))})
    assert PartitioningControl().describe(state) == "uav0 controls {q}; uav1 controls {r, s}"
