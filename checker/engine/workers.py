"""Both cores (``--workers N``): the expansion of states — a model's transitions and
the keys of their targets, where exploration spends nine tenths of its time — shared
between the explorer's own process and N − 1 worker processes, while the explorer keeps
the visited table, the monitors and the order.

Breadth-first, the states still to expand are exactly those numbered from the one
being expanded to the last one reached (each state is numbered when it is reached, and
expanded in that order).  So the states ahead of the one being expanded are known and
are given out; their expansions come back in the order given, and the explorer takes
each as it would have computed it: the space, its numbering, its counts and its
counterexamples are those of one process.

Who expands what (``Processes``): each worker process is kept supplied — sent the next
states whenever it is down to half of ``DEPTH`` of them, so that it never waits — and
the explorer's process expands the rest, the next ``HERE`` at a time, whenever the state
it needs next is its own or is not back yet.  So the shares follow the speeds: the
explorer's process also keeps the table, and takes less.  On two cores two processes
expand, not three sharing them.

What makes it pay is what is *not* sent.  A worker process keeps every configuration it
has produced, under a number of its own; a configuration it produced before comes back
as that number alone, and a state is sent to it as a number when it holds it.  The
explorer's own share is sent nowhere.  And each process expands the states it produced
first, where it can (``Expansions._take``): such a state carries its parent's
occurrences, and its own are found from them (semantics.bigraphs.reactions); one that
arrives pickled is matched whole.  A process takes the other's states only when it has
none of its own within reach.  On Ray (``on_ray``) every worker is an actor and each
state has an owner, the worker its configuration's hash names.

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
from collections import OrderedDict, deque
from collections.abc import Callable, Hashable, Sequence
from multiprocessing.connection import Connection
from multiprocessing.reduction import ForkingPickler
from typing import Any, NamedTuple, Protocol

from checker.engine.collector import FREEZE_EVERY
from semantics import budget
from semantics.bigraphs.bigraph import Bigraph
from semantics.bigraphs.canonical import exact_key
from semantics.bigraphs.reactions import forget_parent
from semantics.transitions import Label, Model, Transition

AHEAD = 1024
"""States given out ahead of the one being expanded, per worker: as far as a process
may find states it holds."""

DEPTH = 256
"""States a worker process has to expand at most, when the explorer's process is a
worker too (Processes): it is sent more when it is down to half of them."""

HERE = 16
"""States the explorer's own process expands at a time, when it is a worker: between two
such batches it sends the worker processes more."""

WAIT = 0.05
"""How often (seconds) the explorer looks at its bounds while it waits for a result."""

CARRIED = 50_000
"""The configurations a worker produced last that keep what they carry from their
parents' expansion, for their own: a state is expanded a breadth-first level or so after
it is produced, if it is expanded there at all (forget)."""


def forget(c: Any) -> None:
    """Drop what a configuration's bigraph carries from its parent's expansion, where
    this process will not expand it: held, it would keep the parent's occurrences."""
    b = c if isinstance(c, Bigraph) else getattr(c, "bigraph", None)
    if isinstance(b, Bigraph):
        forget_parent(b)


def cores() -> int:
    """The workers a machine offers: the cores this process may run on, or one where
    processes cannot be forked (the workers must be copies of the explorer)."""
    if "fork" not in multiprocessing.get_all_start_methods():
        return 1
    return len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else os.cpu_count() or 1


class Step(NamedTuple):  # made for every step a worker reports: a tuple, made in one call
    """A transition as a worker reports it: its label, its target, and its place among
    the state's transitions — enough to explore by, and to compute the transition
    itself again where a counterexample goes through it (``resolve``)."""

    label: Label
    target: Any
    place: int

    def resolve(self, ts: Model, source: Any) -> Transition:
        return ts.transitions(source)[self.place]


@dataclasses.dataclass(frozen=True)
class Expansion:
    """A state's steps, their targets' keys, and where each target is held."""

    steps: list[Step]
    keys: list[Hashable]
    held: list[tuple[int, int] | None]
    """(worker, its number for the target); None where the explorer's process expanded it."""


class Known(NamedTuple):
    """A target a worker knows by its key alone (a bigraph: Bigraph.keyed), sent as
    that key: the explorer makes its own from it (``remade``), built — from its own copy
    of the state expanded — only if read there.  Most are found again, or expanded by
    the worker that made them: none is built to be sent."""

    key: tuple
    hash: int


class Steps(Protocol):
    """What takes a state's steps: a model, or the explorer's Retaken."""

    def transitions(self, state: Any) -> list[Transition]: ...


def remade(ts: Steps, parent: Bigraph, place: int, known: Known) -> Bigraph:
    """The target of ``parent``'s step at ``place``, known by its key: built when read,
    by taking the step again (a reaction keeps the interface: the parent's)."""

    def build(later: Bigraph) -> None:
        later._fill(ts.transitions(parent)[place].target)

    return Bigraph.keyed(parent.signature, parent.regions, parent.outer, known.key, build, known.hash)


RETAKEN = 64
"""The parents whose steps the explorer keeps once it has taken them again (Retaken)."""


class Retaken:
    """A model's steps, taken again from a parent to build the explorer's copies of its
    targets known by their keys (``remade``), kept for the last RETAKEN parents.  The
    worker's states the explorer takes are often siblings: without them, nearly half its
    builds took a parent's steps once more (dining N=9: 403 of 866) — and matched it
    whole, since a state's expansion reads what it carries from its own parent once."""

    def __init__(self, ts: Steps) -> None:
        self.ts = ts
        # by the parent's id, with the parent: held here, its id is no other object's
        self.kept: OrderedDict[int, tuple[Any, list[Transition]]] = OrderedDict()

    def transitions(self, parent: Any) -> list[Transition]:
        kept = self.kept.get(id(parent))
        if kept is not None:
            self.kept.move_to_end(id(parent))
            return kept[1]
        steps = self.ts.transitions(parent)
        self.kept[id(parent)] = (parent, steps)
        if len(self.kept) > RETAKEN:
            self.kept.popitem(last=False)
        return steps


class Worker:
    """What a worker holds and does: it expands the states asked for — each a number of
    its own, or a configuration sent whole, as ``(c,)`` — and keeps every configuration
    it meets under a number.  Configurations and labels are numbered, each sent once:
    each step is (label number, the label the first time, target number, the target
    and its key the first time — or, ``by_key``, a bigraph known by its key alone as
    that key: Known)."""

    def __init__(self, ts: Model, config_key: Callable[[Any], Hashable], by_key: bool = False) -> None:
        self.ts, self.config_key, self.by_key = ts, config_key, by_key
        self.held: list[Any] = []
        self.carrying: deque[Any] = deque()  # the last CARRIED held, in the order produced
        self.number: dict[Hashable, int] = {}
        self.labels: dict[tuple[Label, str | None], int] = {}  # with what it shows: equal labels may show apart

    def _hold(self, c: Any, key: Hashable) -> tuple[int, bool]:
        n = self.number.get(key)
        if n is not None:
            return n, False
        self.number[key] = n = len(self.held)
        self.held.append(c)
        self.carrying.append(c)
        while len(self.carrying) > CARRIED:
            forget(self.carrying.popleft())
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
                    sent: tuple[Any, Any] = (None, None)  # the explorer has it
                    if new and self.by_key and key is t.target and isinstance(key, Bigraph) and key.unbuilt:
                        sent = (Known(exact_key(key) or (), hash(key)), None)
                    elif new:
                        sent = (t.target, key)
                    expansion.append((label, first, n, *sent))
                done.append((entered, expansion))
            return ("done", done)
        except Exception as e:  # the explorer raises it, as it would have raised it itself
            return ("error", e)


def _serve(conn: Connection, ts: Model, config_key: Callable[[Any], Hashable], by_key: bool) -> None:
    """A worker process: batches from the explorer, until asked for nothing."""
    signal.signal(signal.SIGINT, signal.SIG_IGN)  # Ctrl-C is the explorer's: it stops the workers
    # forked, a worker has the command's handler, which only asks a computation to stop:
    # one blocked sending its results would outlive the explorer's terminate()
    signal.signal(signal.SIGTERM, signal.SIG_DFL)
    worker = Worker(ts, config_key, by_key)
    frozen = 0  # configurations held when last frozen
    while (batch := conn.recv()) is not None:
        conn.send(worker.expand(batch))
        if len(worker.held) - frozen >= FREEZE_EVERY:  # what it holds, out of the collector's sight
            gc.freeze()
            frozen = len(worker.held)


def _forward(outbox: queue.SimpleQueue, conn: Connection) -> None:
    """Send what the explorer puts in ``outbox`` (batches, pickled) to a worker, up to
    None (then stop it)."""
    while True:
        batch = outbox.get()
        try:
            if batch is None:
                conn.send(None)
                return
            conn.send_bytes(batch)
        except OSError:  # the worker was stopped
            return


def _collect(conn: Connection, inbox: queue.SimpleQueue) -> None:
    """Put what a worker sends in ``inbox``, as it comes; None once the worker is gone,
    and what could not be read as the error the explorer raises."""
    while True:
        try:
            inbox.put(conn.recv())
        except (EOFError, OSError):  # the worker was stopped, or the pipe closed
            inbox.put(None)
            return
        except Exception as e:  # a result that cannot be unpickled: the explorer must not wait for it
            inbox.put(("error", e))
            return


class Transport(Protocol):
    """How batches reach the workers and their expansions come back, in the order sent."""

    workers: int
    ts: Model
    here: Callable[[Any], list[tuple[Label, Any, Hashable]]] | None
    """Where worker 0 is the explorer's own process: its expansion of a configuration
    (the steps' labels, targets and their keys), done when the explorer needs it or has
    nothing else to do; the other workers are sent theirs.  None: every worker is sent."""

    def send(self, w: int, batch: list) -> None: ...

    def ready(self, w: int) -> bool:
        """Whether worker w's oldest expansion not yet received has come."""
        ...

    def receive(self, w: int) -> tuple[str, Any]:
        """The oldest expansion of worker w not yet received (waiting, within the bounds)."""
        ...

    def close(self) -> None: ...


class Processes:
    """The explorer's own process as worker 0, and worker processes forked from it, a
    pipe each, as the others: on two cores two processes expand, not three sharing them."""

    def __init__(self, ts: Model, workers: int, config_key: Callable[[Any], Hashable], by_key: bool = False) -> None:
        """``by_key``: the workers send a bigraph known by its key alone as its key
        (Known) — where nothing reads each state as it is reached (a property, a
        symmetry), which would build it here."""
        # forked, the workers start with the model as the explorer has it (nothing is sent)
        # and with its hash seed (the hash a Known carries is this process's)
        context = multiprocessing.get_context("fork")
        self.workers = workers
        self.ts, self.config_key = ts, config_key
        self.here = self.expand
        self.conns: list[Connection] = []
        self.processes = []
        self.outboxes: list[queue.SimpleQueue] = []
        self.senders: list[threading.Thread] = []
        self.inboxes: list[queue.SimpleQueue] = []
        self.receivers: list[threading.Thread] = []
        for _ in range(workers - 1):
            mine, theirs = context.Pipe()
            process = context.Process(target=_serve, args=(theirs, ts, config_key, by_key), daemon=True)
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
            # and what comes back is read by one: a worker writing a large result blocks
            # on a full pipe until it is read, and the explorer may be expanding its own
            inbox: queue.SimpleQueue = queue.SimpleQueue()
            receiver = threading.Thread(target=_collect, args=(mine, inbox), daemon=True)
            receiver.start()
            self.inboxes.append(inbox)
            self.receivers.append(receiver)

    def expand(self, c: Any) -> list[tuple[Label, Any, Hashable]]:
        """Worker 0's work, done in the explorer's process: c's steps and their targets' keys."""
        return [(t.label, t.target, self.config_key(t.target)) for t in self.ts.transitions(c)]

    def send(self, w: int, batch: list) -> None:
        # pickled now, in the explorer's thread: what is sent is read as it is now, and
        # a configuration sent whole is then forgotten (Expansions._batch)
        self.outboxes[w - 1].put(ForkingPickler.dumps(batch))

    def ready(self, w: int) -> bool:
        return not self.inboxes[w - 1].empty()

    def receive(self, w: int) -> tuple[str, Any]:
        while True:
            try:
                found = self.inboxes[w - 1].get(timeout=WAIT)
            except queue.Empty:
                budget.check()  # the bounds hold while the explorer waits
                continue
            if found is None:  # its pipe ended: the process is gone
                process = self.processes[w - 1]
                process.join(1)
                if process.exitcode == -signal.SIGKILL:  # what the kernel's out-of-memory killer sends
                    raise MemoryError(f"worker {w} was killed (SIGKILL), most likely out of memory")
                raise RuntimeError(f"worker {w} ended (exit code {process.exitcode}) before its work was done")
            return found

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
        for receiver in self.receivers:
            receiver.join()  # each has met the end of its pipe: every worker has ended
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
        self.sent = 0  # on a transport without the explorer's process: the states sent out are 0 … sent - 1
        self.decided = 0  # the states whose holder is known: 0 … decided - 1
        # per worker, the states it holds (produced first), not given out yet, in order;
        # the explorer's own (worker 0) are those it produced, or reached before the workers started
        self.queues: list[deque[int]] = [deque() for _ in range(workers)]
        self.number: dict[int, tuple[int, int]] = {}  # state → (worker, its number there), not sent yet
        self.given = [-1] * workers  # the last state given to each worker process (_take)
        # in flight, per worker: each state, its configuration and key
        self.batches: list[deque[list[tuple[int, Any, Hashable]]]] = [deque() for _ in range(workers)]
        self.owner: dict[int, int] = {}  # state → the worker expanding it
        self.ready: dict[int, Expansion] = {}
        self.known: list[list[tuple[Any, Hashable]]] = [[] for _ in range(workers)]  # worker, number → c, key
        self.labels: list[list[Label]] = [[] for _ in range(workers)]  # worker, number → label
        self.backlog = [0] * workers  # states sent to each worker, not yet received back
        self.retaken = Retaken(transport.ts)  # the steps that build targets known by their keys

    def __enter__(self) -> Expansions:
        return self

    def __exit__(self, *exc: object) -> None:
        self.transport.close()

    def of(self, s: int, configurations: Sequence[Any], keys: Sequence[tuple]) -> Expansion:
        """``keys``: the explorer's, each a configuration's key and the monitors' states."""
        if self.decided < len(configurations):  # reached before the workers started: the explorer's
            if self.transport.here is not None:
                self.queues[0].extend(range(max(self.decided, s), len(configurations)))
            self.decided = len(configurations)
        if self.transport.here is not None:
            while s not in self.ready:
                self._top_up(s, configurations, keys)
                w = self.owner.get(s)
                if s in self.ready:
                    break
                if w is None or not self.transport.ready(w):
                    if self._here(s, configurations):  # s is not given out, or its worker is busy
                        continue
                assert w is not None  # (_here takes s where it is not given out)
                self._receive(w)
        else:
            self.sent = max(self.sent, s)
            if self.sent - s < self.ahead // 2:  # top up, in batches worth sending
                self._send(s, configurations, keys)
            while s not in self.ready:
                self._receive(self.owner[s])
        # states are asked for in increasing order, none skipped but the last ones (past
        # --max-depth, breadth-first): nothing below s is left here, given out or not
        del self.owner[s]
        return self.ready.pop(s)

    def _take(self, w: int, count: int, stop: int) -> list[int]:
        """Up to ``count`` states below ``stop`` not given out, for worker w: first those
        it holds — it expands them as they are, with what they carry from their parents —
        then the others' (sent to it whole).

        A worker process is given states in increasing order only.  It stands for a
        configuration it made before by that one (Worker._hold), which is the one the
        explorer keeps only if the worker made it from the state the explorer reaches it
        from first — the lowest — as one process would.  Its own are above all it was
        given: it is given the others' only once it has none below ``stop``, and every
        state reached later is numbered above them."""
        floor = self.given[w] if w else -1  # (the explorer's own process holds nothing for others)
        taken: list[int] = []
        for v in (w, *(v for v in range(self.transport.workers) if v != w)):
            q = self.queues[v]
            while q and floor < q[0] < stop and len(taken) < count:
                taken.append(q.popleft())
        taken.sort()
        if taken and w:
            self.given[w] = taken[-1]
        return taken

    def _top_up(self, s: int, configurations: Sequence[Any], keys: Sequence[tuple]) -> None:
        """Each worker process down to half its DEPTH is sent the next states, up to it, in
        halves: it never waits, and what it is sent comes back in batches worth sending."""
        for w in range(1, self.transport.workers):
            while self.batches[w] and self.transport.ready(w):
                self._receive(w)  # what has come, taken now: the backlog is what is left
            # in halves: the one it expands, and the next, there when it is done
            while self.backlog[w] <= DEPTH - DEPTH // 2 and (states := self._take(w, DEPTH // 2, s + self.ahead)):
                for i in states:
                    self.owner[i] = w
                self._batch(w, states, configurations, keys)

    def _here(self, s: int, configurations: Sequence[Any]) -> bool:
        """Up to HERE states expanded by the explorer's process now — s first if it is
        not given out — and whether there were any: nothing is sent, numbered or held
        for them."""
        states = [q.popleft() for q in self.queues if q and q[0] == s]
        states += self._take(0, HERE - len(states), s + self.ahead)
        for i in states:
            budget.check()  # as the explorer does before each state it expands
            found = self.transport.here(configurations[i])  # type: ignore[misc]  # only called where it is one
            steps = [Step(label, target, k) for k, (label, target, _) in enumerate(found)]
            self.ready[i] = Expansion(steps, [key for *_, key in found], [None] * len(found))
            self.owner[i] = 0
            self.number.pop(i, None)
        return bool(states)

    def _send(self, s: int, configurations: Sequence[Any], keys: Sequence[tuple]) -> None:
        stop = min(len(configurations), s + self.ahead)
        batches: list[list[int]] = [[] for _ in range(self.transport.workers)]
        for i in range(self.sent, stop):
            w = hash(keys[i][0]) % self.transport.workers
            self.owner[i] = w
            batches[w].append(i)
        for w, states in enumerate(batches):
            if states:
                self._batch(w, states, configurations, keys)
        self.sent = stop

    def _batch(self, w: int, states: list[int], configurations: Sequence[Any], keys: Sequence[tuple]) -> None:
        """The states to worker w: each as its number there if w holds it, else whole —
        and then forgotten here (what it carries from its parent is for w to find again)."""
        numbers = [self.number.pop(i, None) for i in states]  # sent: not needed again
        sent = [(configurations[i],) if n is None or n[0] != w else n[1] for i, n in zip(states, numbers, strict=True)]
        self.transport.send(w, sent)
        for item in sent:
            if isinstance(item, tuple):
                forget(item[0])
        self.batches[w].append([(i, configurations[i], keys[i][0]) for i in states])
        self.backlog[w] += len(states)

    def _receive(self, w: int) -> None:
        kind, done = self.transport.receive(w)
        if kind == "error":
            raise done
        known, labels = self.known[w], self.labels[w]
        batch = self.batches[w].popleft()
        self.backlog[w] -= len(batch)
        for (state, c0, key0), (entered, expansion) in zip(batch, done, strict=True):
            if entered:
                known.append((c0, key0))
            steps, keys = [], []
            held: list[tuple[int, int] | None] = []
            for k, (label, first, n, c, key) in enumerate(expansion):
                if first is not None:
                    labels.append(first)
                if isinstance(c, Known):  # (a bigraph, as its key is)
                    c = key = remade(self.retaken, c0, k, c)
                if c is not None:
                    known.append((c, key))
                c, key = known[n]
                steps.append(Step(labels[label], c, k))
                keys.append(key)
                held.append((w, n))
            self.ready[state] = Expansion(steps, keys, held)

    def holds(self, s: int, c: Any, where: tuple[int, int] | None) -> None:
        """State s, whose configuration is c, was reached by a step whose target is held
        as ``where`` (worker, number), or was made by the explorer's process (None).  The
        step that reaches it first decides: it is held where c was made — by worker w,
        if w's configuration is c itself (an equal configuration may name its nodes
        apart, and be expanded in another order: the worker would then explore another
        space, the same up to isomorphism, numbered otherwise)."""
        if s < self.decided:  # reached before
            return
        self.decided = s + 1
        holder = 0
        if where is not None and self.known[where[0]][where[1]][0] is c:
            holder = where[0]
            self.number[s] = where
        if self.transport.here is not None:
            self.queues[holder].append(s)
