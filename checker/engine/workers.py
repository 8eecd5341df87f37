"""Both cores (``--workers N``): the expansion of states — a model's transitions and
the keys of their targets, where exploration spends nine tenths of its time — done
ahead by worker processes, while the explorer's process keeps the visited table, the
monitors and the order.

Breadth-first, the states still to expand are exactly those numbered from the one
being expanded to the last one reached (each state is numbered when it is reached, and
expanded in that order).  So the states ahead of the one being expanded are known and
are sent out; their expansions come back in the order sent, and the explorer takes
each as it would have computed it: the space, its numbering, its counts and its
counterexamples are those of one process.

What makes it pay is what is *not* sent.  Each state has an owner, the worker its
configuration's hash names, which expands it.  A worker keeps every configuration it
has produced, under a number of its own; a configuration it produced before comes back
as that number alone, and a state is sent to its owner as a number when the owner
holds it.  Configurations cross between processes about once each, not once per
transition.

    >>> from specs.language import load_spec
    >>> from semantics.bigactors.executions import BigActorSystem
    >>> ts = BigActorSystem(load_spec("paper_examples/ex3_10_grabber.bas"))
    >>> c0 = ts.initial_states()[0]
    >>> with Expansions(Processes(ts, 2, lambda c: c)) as ahead:
    ...     expansion = ahead.of(0, [c0], [(c0, ())])
    >>> [str(t.label) for t in expansion.steps] == [str(t.label) for t in ts.transitions(c0)]
    True
"""

from __future__ import annotations

import dataclasses
import gc
import multiprocessing
import os
import queue
import signal
import threading
from collections import deque
from collections.abc import Callable, Hashable, Sequence
from multiprocessing.connection import Connection
from typing import Any, Protocol

from checker.engine.collector import FREEZE_EVERY
from semantics import budget
from semantics.transitions import Label, Model, Transition

AHEAD = 256
"""States sent out ahead of the one being expanded, per worker."""

WAIT = 0.05
"""How often (seconds) the explorer looks at its bounds while it waits for a result."""


def cores() -> int:
    """The workers a machine offers: the cores this process may run on, or one where
    processes cannot be forked (the workers must be copies of the explorer)."""
    if "fork" not in multiprocessing.get_all_start_methods():
        return 1
    return len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else os.cpu_count() or 1


@dataclasses.dataclass(frozen=True, slots=True)
class Step:
    """A transition as a worker reports it: its label, its target, and its place among
    the state's transitions — enough to explore by, and to compute the transition
    itself again where a counterexample goes through it (``resolve``)."""

    label: Label
    target: Any
    index: int

    def resolve(self, ts: Model, source: Any) -> Transition:
        return ts.transitions(source)[self.index]


@dataclasses.dataclass(frozen=True)
class Expansion:
    """A state's steps, their targets' keys, and where each target is held."""

    steps: list[Step]
    keys: list[Hashable]
    held: list[tuple[int, int]]
    """(worker, its number for the target)."""


class Worker:
    """What a worker holds and does: it expands the states asked for — each a number of
    its own, or a configuration sent whole, as ``(c,)`` — and keeps every configuration
    it meets under a number.  Configurations and labels are numbered, each sent once:
    each step is (label number, the label the first time, target number, the target
    and its key the first time)."""

    def __init__(self, ts: Model, config_key: Callable[[Any], Hashable]) -> None:
        self.ts, self.config_key = ts, config_key
        self.held: list[Any] = []
        self.number: dict[Hashable, int] = {}
        self.labels: dict[tuple[Label, str | None], int] = {}  # with what it shows: equal labels may show apart

    def _hold(self, c: Any, key: Hashable) -> tuple[int, bool]:
        n = self.number.get(key)
        if n is not None:
            return n, False
        self.number[key] = n = len(self.held)
        self.held.append(c)
        return n, True

    def expand(self, batch: list) -> tuple[str, Any]:
        """("done", an expansion per state), or ("error", what expanding raised)."""
        try:
            done = []
            for item in batch:
                if isinstance(item, int):
                    c, entered = self.held[item], False
                else:  # (c,): held from now on, as the explorer will know it
                    (c,) = item
                    entered = self._hold(c, self.config_key(c))[1]
                expansion = []
                for t in self.ts.transitions(c):
                    key = self.config_key(t.target)
                    n, new = self._hold(t.target, key)
                    label, first = self.labels.get((t.label, t.label.shown)), None
                    if label is None:
                        label = self.labels[(t.label, t.label.shown)] = len(self.labels)
                        first = t.label
                    expansion.append((label, first, n, t.target if new else None, key if new else None))
                done.append((entered, expansion))
            return ("done", done)
        except Exception as e:  # the explorer raises it, as it would have raised it itself
            return ("error", e)


def _serve(conn: Connection, ts: Model, config_key: Callable[[Any], Hashable]) -> None:
    """A worker process: batches from the explorer, until asked for nothing."""
    signal.signal(signal.SIGINT, signal.SIG_IGN)  # Ctrl-C is the explorer's: it stops the workers
    # forked, a worker has the command's handler, which only asks a computation to stop:
    # one blocked sending its results would outlive the explorer's terminate()
    signal.signal(signal.SIGTERM, signal.SIG_DFL)
    worker = Worker(ts, config_key)
    frozen = 0  # configurations held when last frozen
    while (batch := conn.recv()) is not None:
        conn.send(worker.expand(batch))
        if len(worker.held) - frozen >= FREEZE_EVERY:  # what it holds, out of the collector's sight
            gc.freeze()
            frozen = len(worker.held)


def _forward(outbox: queue.SimpleQueue, conn: Connection) -> None:
    """Send what the explorer puts in ``outbox`` to a worker, up to None (then stop it)."""
    while True:
        batch = outbox.get()
        try:
            conn.send(batch)
        except OSError:  # the worker was stopped
            return
        if batch is None:
            return


class Transport(Protocol):
    """How batches reach the workers and their expansions come back, in the order sent."""

    workers: int

    def send(self, w: int, batch: list) -> None: ...

    def receive(self, w: int) -> tuple[str, Any]:
        """The oldest expansion of worker w not yet received (waiting, within the bounds)."""
        ...

    def close(self) -> None: ...


class Processes:
    """Worker processes forked from the explorer, a pipe each."""

    def __init__(self, ts: Model, workers: int, config_key: Callable[[Any], Hashable]) -> None:
        # forked, the workers start with the model as the explorer has it (nothing is sent)
        # and with its hash seed
        context = multiprocessing.get_context("fork")
        self.workers = workers
        self.conns: list[Connection] = []
        self.processes = []
        self.outboxes: list[queue.SimpleQueue] = []
        self.senders: list[threading.Thread] = []
        for _ in range(workers):
            mine, theirs = context.Pipe()
            process = context.Process(target=_serve, args=(theirs, ts, config_key), daemon=True)
            process.start()
            theirs.close()
            self.conns.append(mine)
            self.processes.append(process)
            # what is sent goes by a thread: a worker that is sending its results does not
            # read, and the explorer must be free to read them meanwhile
            outbox: queue.SimpleQueue = queue.SimpleQueue()
            sender = threading.Thread(target=_forward, args=(outbox, mine), daemon=True)
            sender.start()
            self.outboxes.append(outbox)
            self.senders.append(sender)

    def send(self, w: int, batch: list) -> None:
        self.outboxes[w].put(batch)

    def receive(self, w: int) -> tuple[str, Any]:
        conn = self.conns[w]
        while not conn.poll(WAIT):
            budget.check()  # the bounds hold while the explorer waits
        return conn.recv()

    def close(self) -> None:
        # the workers hold nothing of value: stopped at once, whether idle, busy or
        # blocked sending what is no longer wanted (a time bound is not kept waiting)
        for outbox in self.outboxes:
            outbox.put(None)  # ends the sender threads
        for process in self.processes:
            process.terminate()
        for process in self.processes:
            process.join()
        for sender in self.senders:
            sender.join()
        for conn in self.conns:
            conn.close()


class Expansions:
    """``of(s, configurations, keys)``: the steps of state s, the keys of their targets
    and where each is held, s being the next state to expand breadth-first, computed
    ahead by the transport's workers.  A context manager: leaving it stops them."""

    def __init__(self, transport: Transport) -> None:
        self.transport = transport
        workers = transport.workers
        self.ahead = workers * AHEAD
        self.sent = 0  # the states sent out so far are 0 … sent - 1
        # in flight, per worker: each state, its configuration and key
        self.batches: list[deque[list[tuple[int, Any, Hashable]]]] = [deque() for _ in range(workers)]
        self.owner: dict[int, int] = {}  # state → the worker expanding it
        self.ready: dict[int, Expansion] = {}
        self.known: list[list[tuple[Any, Hashable]]] = [[] for _ in range(workers)]  # worker, number → c, key
        self.labels: list[list[Label]] = [[] for _ in range(workers)]  # worker, number → label
        self.numbers: dict[int, dict[int, int]] = {}  # state → worker → its number there

    def __enter__(self) -> Expansions:
        return self

    def __exit__(self, *exc: object) -> None:
        self.transport.close()

    def of(self, s: int, configurations: Sequence[Any], keys: Sequence[tuple]) -> Expansion:
        """``keys``: the explorer's, each a configuration's key and the monitors' states."""
        self.sent = max(self.sent, s)  # states skipped (past --max-depth) are not sent
        if self.sent - s < self.ahead // 2:  # top up, in batches worth sending
            self._send(s, configurations, keys)
        while s not in self.ready:
            self._receive(self.owner[s])
        del self.owner[s]
        for skipped in [i for i in self.ready if i < s]:  # past --max-depth: never asked for
            del self.ready[skipped]
            self.owner.pop(skipped, None)
        return self.ready.pop(s)

    def _send(self, s: int, configurations: Sequence[Any], keys: Sequence[tuple]) -> None:
        stop = min(len(configurations), s + self.ahead)
        batches: list[list[int]] = [[] for _ in range(self.transport.workers)]
        for i in range(self.sent, stop):
            w = hash(keys[i][0]) % self.transport.workers
            self.owner[i] = w
            batches[w].append(i)
        for w, states in enumerate(batches):
            if states:
                numbers = [self.numbers.get(i, {}).get(w) for i in states]
                self.transport.send(
                    w, [(configurations[i],) if n is None else n for i, n in zip(states, numbers, strict=True)]
                )
                self.batches[w].append([(i, configurations[i], keys[i][0]) for i in states])
        for i in range(self.sent, stop):
            self.numbers.pop(i, None)  # sent: the explorer does not need it again
        self.sent = stop

    def _receive(self, w: int) -> None:
        kind, done = self.transport.receive(w)
        if kind == "error":
            raise done
        known, labels = self.known[w], self.labels[w]
        for (state, c0, key0), (entered, expansion) in zip(self.batches[w].popleft(), done, strict=True):
            if entered:
                known.append((c0, key0))
            steps, keys, held = [], [], []
            for k, (label, first, n, c, key) in enumerate(expansion):
                if first is not None:
                    labels.append(first)
                if c is not None:
                    known.append((c, key))
                c, key = known[n]
                steps.append(Step(labels[label], c, k))
                keys.append(key)
                held.append((w, n))
            self.ready[state] = Expansion(steps, keys, held)

    def holds(self, s: int, c: Any, where: tuple[int, int]) -> None:
        """State s (not sent yet), whose configuration is c, may be the one a worker holds
        as (worker, number).  It is, if the worker's is c itself: an equal configuration
        may name its nodes apart, and be expanded in another order (the worker would
        then explore another space, the same up to isomorphism, numbered otherwise)."""
        w, n = where
        if s >= self.sent and self.known[w][n][0] is c:
            self.numbers.setdefault(s, {})[w] = n
