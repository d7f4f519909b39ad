"""deck.scale: run one callable over many items on local processes or on a Ray cluster.

This is the execution layer under ``deck sweep`` (closed-loop runs) and dataset evaluation
(one task per sequence). It schedules nothing itself: local work goes to a
:class:`concurrent.futures.ProcessPoolExecutor`, cluster work to Ray tasks.

* ``fn`` must pickle (a module-level function, a builtin, a ``functools.partial`` of one;
  what it refers to must be importable by the workers: ``deck`` has to be installed on every
  Ray node, see docs/scale.md), and so must items and results;
* results come back in input order from :func:`map_items`, or as ``(index, result)`` pairs in
  completion order from :func:`imap_unordered` (for progress bars and journals);
* an item whose call raises stops the map with a :class:`TaskError` naming the item.

Ray is optional: it is imported only when a Ray backend is used, and a missing install is
reported with the ``pip install`` line that adds it.

Example::

    from deck import scale
    squares = scale.map_items(pow2, [1, 2, 3], scale.Backend(jobs=2))          # processes
    squares = scale.map_items(pow2, [1, 2, 3], scale.Backend.ray("local", 2))  # Ray, 2 CPUs
"""

from __future__ import annotations

import concurrent.futures as cf
import multiprocessing
import os
import socket
import sys
import time
from dataclasses import dataclass
from typing import Any, Callable, Dict, Iterator, List, Optional, Sequence, Tuple, TypeVar

__all__ = [
    "Backend",
    "ScaleError",
    "TaskError",
    "RaySession",
    "imap_unordered",
    "map_items",
    "worker_node",
]

T = TypeVar("T")
R = TypeVar("R")

RAY_INSTALL_HINT = "pip install 'deck[ray]' (or pip install ray)"


class ScaleError(RuntimeError):
    """A backend could not be used (Ray missing, no cluster at the address, ...)."""


class TaskError(RuntimeError):
    """One item's call raised; ``index`` is its position in the input."""

    def __init__(self, index: int, item_repr: str, cause: BaseException):
        super().__init__(f"item {index} ({item_repr}) failed: {type(cause).__name__}: {cause}")
        self.index = index
        self.cause = cause


@dataclass(frozen=True)
class Backend:
    """Where the calls run.

    ``kind="local"``: ``jobs`` worker processes (``jobs=1`` runs in this process, no pool).
    ``kind="ray"``: Ray tasks of one CPU each; ``address`` is ``"local"`` (start a private Ray
    on this machine with ``jobs`` CPUs, stopped at the end), ``"auto"`` (the running cluster
    this machine belongs to, as ``ray start`` left it; an error when there is none) or a
    cluster address (``HOST:PORT`` of the head, or ``ray://HOST:10001`` for Ray Client).
    When Ray is already initialised in this process (``ray.init`` called by the user or a
    test), that session is used as it is and left running.
    """

    kind: str = "local"
    jobs: int = 1
    address: Optional[str] = None

    @staticmethod
    def ray(address: str = "auto", jobs: int = 0) -> "Backend":
        return Backend("ray", jobs, address)

    def describe(self) -> str:
        if self.kind == "local":
            return "in-process (1 worker)" if self.jobs == 1 else f"{self.jobs} local processes"
        return f"ray ({self.address})"

    def validate(self) -> None:
        if self.kind not in ("local", "ray"):
            raise ScaleError(f"unknown backend kind '{self.kind}' (local or ray)")
        if self.kind == "local" and self.jobs < 1:
            raise ScaleError(f"jobs must be >= 1, got {self.jobs}")
        if self.kind == "ray" and not self.address:
            raise ScaleError("a Ray backend needs an address: local, auto or HOST:PORT")
        if self.jobs < 0:
            raise ScaleError(f"jobs must be >= 0, got {self.jobs}")


def import_ray():
    """The ``ray`` module, or ScaleError saying how to install it."""
    try:
        import ray  # noqa: F401
    except ImportError as e:
        raise ScaleError(f"Ray is not installed ({e}); install it with: {RAY_INSTALL_HINT}") from None
    return ray


class RaySession:
    """Context manager: a Ray connection for a :class:`Backend` of kind ``ray``.

    Starts (``local``) or joins (``auto`` / address) Ray unless this process already has a
    session, and on exit stops only what it started. ``init_s`` is the time ``ray.init`` took
    (0 when an existing session was reused); ``cpus`` the cluster's CPU count.
    """

    def __init__(self, backend: Backend):
        self.backend = backend
        self.started = False
        self.init_s = 0.0
        self.cpus = 0

    def __enter__(self) -> "RaySession":
        ray = import_ray()
        if not ray.is_initialized():
            kwargs: Dict[str, Any] = dict(include_dashboard=False, logging_level="WARNING",
                                          configure_logging=True)
            address = self.backend.address
            if address == "local":
                kwargs["address"] = "local"
                if self.backend.jobs > 0:
                    kwargs["num_cpus"] = self.backend.jobs
            else:
                kwargs["address"] = address
            t0 = time.perf_counter()
            try:
                ray.init(**kwargs)
            except ConnectionError as e:
                hint = (" (start one with `ray start --head`, or use --ray local to start Ray "
                        "in this process)" if address == "auto" else "")
                raise ScaleError(f"cannot connect to Ray at '{address}': {e}{hint}") from None
            except Exception as e:  # Ray raises several types for a bad or dead address.
                raise ScaleError(f"cannot start or join Ray at '{address}': "
                                 f"{type(e).__name__}: {e}") from None
            self.init_s = time.perf_counter() - t0
            self.started = True
        self.cpus = int(ray.cluster_resources().get("CPU", 0))
        if self.cpus < 1:
            raise ScaleError("the Ray cluster has no CPU to run tasks on")
        return self

    def __exit__(self, *exc) -> None:
        if self.started:
            import ray

            ray.shutdown()


def _item_repr(item: Any) -> str:
    s = repr(item)
    return s if len(s) <= 120 else s[:117] + "..."


def _worker_init() -> None:
    """In each local worker: exit when the parent dies (a killed sweep leaves no workers
    behind), and leave Ctrl-C to the parent, which stops the pool."""
    import signal

    signal.signal(signal.SIGINT, signal.SIG_IGN)
    if sys.platform.startswith("linux"):
        try:
            import ctypes

            libc = ctypes.CDLL(None, use_errno=True)
            PR_SET_PDEATHSIG = 1
            libc.prctl(PR_SET_PDEATHSIG, signal.SIGTERM)
        except (OSError, AttributeError):
            pass


def _local_unordered(fn: Callable[[T], R], items: Sequence[T], jobs: int,
                     max_in_flight: Optional[int]) -> Iterator[Tuple[int, R]]:
    if jobs == 1:
        for i, item in enumerate(items):
            try:
                r = fn(item)
            except Exception as e:
                raise TaskError(i, _item_repr(item), e) from e
            yield i, r
        return
    # spawn, not fork: the parent may hold threads (OpenCV's TBB pool, Ray, a progress bar),
    # and a forked child can deadlock on a lock one of them held.
    window = max_in_flight or 2 * jobs
    ctx = multiprocessing.get_context("spawn")
    with cf.ProcessPoolExecutor(max_workers=jobs, mp_context=ctx,
                                initializer=_worker_init) as pool:
        pending: Dict[cf.Future, int] = {}
        next_i = 0
        try:
            while next_i < len(items) or pending:
                while next_i < len(items) and len(pending) < window:
                    pending[pool.submit(fn, items[next_i])] = next_i
                    next_i += 1
                done, _ = cf.wait(pending, return_when=cf.FIRST_COMPLETED)
                for f in sorted(done, key=lambda f: pending[f]):
                    i = pending.pop(f)
                    try:
                        r = f.result()
                    except Exception as e:
                        raise TaskError(i, _item_repr(items[i]), e) from e
                    yield i, r
        except BaseException:
            for f in pending:
                f.cancel()
            pool.shutdown(wait=True, cancel_futures=True)
            raise


def _apply(fn: Callable[[T], R], item: T) -> R:
    return fn(item)


def _ray_unordered(fn: Callable[[T], R], items: Sequence[T], backend: Backend,
                   max_in_flight: Optional[int]) -> Iterator[Tuple[int, R]]:
    with RaySession(backend) as session:
        import ray

        # One remote wrapper: any picklable callable works (builtins, functools.partial).
        remote = ray.remote(num_cpus=1, max_retries=0)(_apply)
        # Enough queued tasks to keep every CPU busy, few enough that a huge grid does not
        # sit in the scheduler's memory and a stop loses little.
        window = max_in_flight or max(4, 2 * session.cpus)
        pending: Dict[Any, int] = {}
        next_i = 0
        try:
            while next_i < len(items) or pending:
                while next_i < len(items) and len(pending) < window:
                    pending[remote.remote(fn, items[next_i])] = next_i
                    next_i += 1
                ready, _ = ray.wait(list(pending), num_returns=1)
                for ref in ready:
                    i = pending.pop(ref)
                    try:
                        r = ray.get(ref)
                    except ray.exceptions.RayTaskError as e:
                        cause = e.cause if isinstance(e.cause, BaseException) else e
                        raise TaskError(i, _item_repr(items[i]), cause) from e
                    except ray.exceptions.RayError as e:
                        raise TaskError(i, _item_repr(items[i]), e) from e
                    yield i, r
        except BaseException:
            for ref in pending:
                ray.cancel(ref, force=True)
            raise


def imap_unordered(fn: Callable[[T], R], items: Sequence[T], backend: Backend = Backend(), *,
                   max_in_flight: Optional[int] = None) -> Iterator[Tuple[int, R]]:
    """Yields ``(index, fn(items[index]))`` as the calls finish (any order).

    At most ``max_in_flight`` calls are queued at once (default: twice the worker count).
    Stopping the iteration early (``break``, an exception, Ctrl-C) cancels the queued calls.
    """
    backend.validate()
    items = list(items)
    if backend.kind == "local":
        return _local_unordered(fn, items, backend.jobs, max_in_flight)
    return _ray_unordered(fn, items, backend, max_in_flight)


def map_items(fn: Callable[[T], R], items: Sequence[T], backend: Backend = Backend(), *,
              progress: Optional[Callable[[int, int], None]] = None) -> List[R]:
    """``[fn(x) for x in items]`` on the backend; results in input order whatever the
    backend and worker count. ``progress(done, total)`` is called after each item."""
    items = list(items)
    out: List[Any] = [None] * len(items)
    done = 0
    for i, r in imap_unordered(fn, items, backend):
        out[i] = r
        done += 1
        if progress is not None:
            progress(done, len(items))
    return out


def default_jobs() -> int:
    """The CPUs this process may use (``os.sched_getaffinity``), at least 1."""
    try:
        return max(1, len(os.sched_getaffinity(0)))
    except AttributeError:  # not on Linux
        return max(1, os.cpu_count() or 1)


def worker_node() -> str:
    """Where the caller runs: the Ray node id inside a Ray task, else the host name."""
    ray = sys.modules.get("ray")
    if ray is not None and ray.is_initialized():
        try:
            return "ray:" + ray.get_runtime_context().get_node_id()
        except Exception:  # an old or partial Ray: fall back to the host
            pass
    return socket.gethostname()
