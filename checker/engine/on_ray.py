"""Past one machine (``--ray [ADDRESS]``, with the extra ``pip install '.[ray]'``): the
workers of :mod:`checker.engine.workers` as Ray actors.  Each actor owns the states its
shard of keys names and every configuration it has met; the frontier flows between
them through the explorer, which keeps the visited table and the order, so that the
space, its numbering and its counterexamples are those of one process.  ``docs/scaling.md``
says how to run it on a cluster.

Ray is imported here only, where it is used: without it, ``--ray`` is an error that
says how to install it.
"""

from __future__ import annotations

import logging
import time
from collections import deque
from collections.abc import Callable, Hashable
from typing import Any

from checker.engine.workers import WAIT, Worker, cores
from semantics import budget
from semantics.transitions import Model

JOINING = 10.0
"""How long (seconds) the cluster's CPUs may take to be announced."""

LOCAL = "local"
"""``--ray`` without an address: a Ray instance on this machine, started for the run."""


class RayUnavailable(Exception):
    """Ray is not installed, or the cluster cannot be reached: the reason, in words."""


def ray_module() -> Any:
    """Ray, imported where it is used (RayUnavailable, saying how to install it, where it is not)."""
    try:
        import ray
    except ImportError:
        raise RayUnavailable("--ray needs Ray: pip install '.[ray]' (or pip install ray)") from None
    return ray


def connect(address: str) -> int:
    """Join the Ray cluster at ``address`` (or start a local instance: ``LOCAL``), once
    per process; the CPUs it offers."""
    ray = ray_module()
    if not ray.is_initialized():
        try:
            ray.init(
                address=None if address == LOCAL else address,
                num_cpus=cores() if address == LOCAL else None,
                include_dashboard=False,
                log_to_driver=False,
                logging_level=logging.WARNING,
                configure_logging=True,
            )
        except (ConnectionError, ValueError, RuntimeError) as e:
            raise RayUnavailable(f"--ray {address}: cannot reach the Ray cluster ({e})") from None
    deadline = time.monotonic() + JOINING
    while not (cpus := ray.cluster_resources().get("CPU")) and time.monotonic() < deadline:
        time.sleep(0.1)  # the nodes announce their resources shortly after joining
    return max(1, int(cpus or 1))


class RayActors:
    """A transport (checker.engine.workers.Transport): a Ray actor per worker, the model
    put once in the object store and shared by all."""

    here = None  # every worker is an actor: none is the explorer's process

    def __init__(self, ts: Model, workers: int | None, config_key: Callable[[Any], Hashable], address: str) -> None:
        self.ray = ray = ray_module()
        cpus = connect(address)
        self.workers = workers or cpus
        self.ts = ts
        model = ray.put(ts)
        actor = ray.remote(num_cpus=0)(Worker)  # an actor waits more than it computes: do not reserve a CPU
        self.actors = [actor.remote(model, config_key) for _ in range(self.workers)]
        self.pending: list[deque] = [deque() for _ in range(self.workers)]

    def send(self, w: int, batch: list) -> None:
        self.pending[w].append(self.actors[w].expand.remote(batch))

    def ready(self, w: int) -> bool:
        return bool(self.ray.wait([self.pending[w][0]], timeout=0)[0])

    def receive(self, w: int) -> tuple[str, Any]:
        ref = self.pending[w].popleft()
        while not self.ray.wait([ref], timeout=WAIT)[0]:
            budget.check()  # the bounds hold while the explorer waits
        return self.ray.get(ref)

    def close(self) -> None:
        for actor in self.actors:
            self.ray.kill(actor)
