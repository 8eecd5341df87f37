"""Batch jobs: many checks that share nothing — the traces of a directory
(``check-trace SPEC DIR``), the generated systems of the erratum's runs
(``benchmarks/bench_theorems.py``) — each run where a core is free: in this process, in
processes forked from it on this machine (``workers``), or as Ray tasks on a cluster
(``ray``, with the extra ``pip install '.[ray]'``; :mod:`checker.engine.on_ray` joins it).

The results come back in the jobs' order, each as soon as it and those before it are
done, so that a caller prints them as they come: what was done before a stop (Ctrl-C,
a bound) is kept.  Jobs are sent ``chunk`` at a time (a job of a few milliseconds costs
less than sending it).  A job must return its failures as results: an exception it lets
out ends the batch.

    >>> list(run_batch(len, ["a", "bb", "ccc"], workers=2))
    [1, 2, 3]
"""

from __future__ import annotations

import multiprocessing
from collections import deque
from collections.abc import Callable, Iterator, Sequence
from concurrent.futures import Future, ProcessPoolExecutor
from concurrent.futures import TimeoutError as Pending
from concurrent.futures.process import BrokenProcessPool
from multiprocessing.reduction import ForkingPickler
from typing import Any, TypeVar

from checker.engine.workers import WAIT
from semantics import budget

_Item = TypeVar("_Item")
_Result = TypeVar("_Result")

IN_FLIGHT = 4
"""Chunks given out ahead per core: enough that no core waits, few enough that a stop
throws little work away."""


def run_batch(
    job: Callable[[_Item], _Result],
    items: Sequence[_Item],
    *,
    workers: int = 1,
    ray: str | None = None,
    chunk: int = 1,
) -> Iterator[_Result]:
    """``job(item)`` for each item, in order: in this process (``workers`` = 1), in
    ``workers`` forked processes, or as Ray tasks on the cluster at ``ray`` (``"local"``:
    a Ray instance started on this machine).  The bounds hold while it waits
    (budget.check); a worker process the kernel kills ends it as running out of memory
    does (MemoryError)."""
    if ray is not None:
        yield from _as_ray_tasks(job, items, ray, chunk)
    elif workers <= 1 or len(items) <= 1:
        for item in items:
            budget.check()
            yield job(item)
    else:
        yield from _in_processes(job, items, workers, chunk)


def _chunks(items: Sequence[_Item], chunk: int) -> list[Sequence[_Item]]:
    return [items[k : k + chunk] for k in range(0, len(items), max(1, chunk))]


def _each(job: Callable[[_Item], _Result], items: Sequence[_Item]) -> list[_Result]:
    """One chunk's work, where it runs."""
    return [job(item) for item in items]


def _in_processes(job: Callable[[_Item], _Result], items: Sequence[_Item], workers: int, chunk: int) -> Iterator[Any]:
    # forked: a worker has the caller's modules and the job as they are (nothing to import
    # again), and the caller's signal handlers, so that Ctrl-C stops its check cleanly too
    context = multiprocessing.get_context("fork")
    pool = ProcessPoolExecutor(workers, mp_context=context)

    def submit(part: Sequence[Any]) -> Future:
        # pickled here first: what cannot be is said here (the pool's own thread, failing
        # to pickle it, would leave its result waited for for ever)
        ForkingPickler.dumps((job, part))
        return pool.submit(_each, job, part)

    try:
        yield from _in_order(submit, _chunks(items, chunk), workers, _result)
    except BrokenProcessPool:
        raise MemoryError("a worker process was killed, most likely out of memory") from None
    finally:
        pool.shutdown(wait=True, cancel_futures=True)  # the running chunks end at their own stop


def _result(future: Future) -> list:
    while True:
        try:
            return future.result(timeout=WAIT)
        except Pending:
            budget.check()  # the bounds hold while the caller waits


def _in_order(
    submit: Callable[[Sequence[Any]], Any], parts: list[Sequence[Any]], cores: int, result: Callable[[Any], list]
) -> Iterator[Any]:
    """Each part submitted, at most IN_FLIGHT per core ahead, and its results yielded in
    order."""
    ahead: deque = deque()
    waiting = iter(parts)
    for part in waiting:
        ahead.append(submit(part))
        if len(ahead) >= IN_FLIGHT * cores:
            break
    while ahead:
        yield from result(ahead.popleft())
        for part in waiting:
            ahead.append(submit(part))
            break


def _as_ray_tasks(job: Callable[[_Item], _Result], items: Sequence[_Item], address: str, chunk: int) -> Iterator[Any]:
    from checker.engine.on_ray import connect, ray_module

    ray = ray_module()
    cores = connect(address)
    task = ray.remote(num_cpus=1, max_retries=0)(_each)
    waited: set = set()  # the tasks submitted whose results are not taken yet

    def submit(part: Sequence[Any]) -> Any:
        ref = task.remote(job, part)
        waited.add(ref)
        return ref

    def result(ref: Any) -> list:
        while not ray.wait([ref], timeout=WAIT)[0]:
            budget.check()  # the bounds hold while the caller waits
        waited.discard(ref)
        return ray.get(ref)

    try:
        yield from _in_order(submit, _chunks(items, chunk), cores, result)
    finally:
        for ref in waited:  # not wanted after a stop: the cluster is freed of them
            ray.cancel(ref)
