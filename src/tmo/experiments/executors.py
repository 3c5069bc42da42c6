"""Where the reproduction's jobs run: a process pool on this machine, or Ray tasks on a cluster.

A job is a named call `fn(*args)` that returns rows; jobs are independent and deterministic, so
both executors give the same rows for the same protocol, whichever worker ran what when. A job
that raises is reported with its name and its traceback (as text, from whichever host it ran on).

Ray (`pip install -e .[ray]`): without an address a local Ray instance sized to the machine;
with one, an existing cluster (`ray start --head` on one host, `ray start --address HEAD:6379` on
the others; tmo installed on each). Each task takes one CPU and pins torch to one thread. Lost
workers are Ray's to handle first: a task whose worker process or node dies is retried (Ray's
default `max_retries=3` for tasks, kept here); an exception inside a job is not retried — it is a
bug or bad input, and reported as such.

Whatever ends a job — an exception, `sys.exit`, or its worker dying (`os._exit`, a signal, the
out-of-memory killer, a lost node: Ray's WorkerCrashedError and the rest of its RayError family,
or a broken local process pool) — the run ends with JobFailed naming the job, and the jobs not
yet started are cancelled.
"""

from __future__ import annotations

import multiprocessing
import os
import traceback
from collections.abc import Callable, Sequence
from concurrent.futures import FIRST_COMPLETED, ProcessPoolExecutor, wait
from concurrent.futures.process import BrokenProcessPool
from dataclasses import dataclass
from typing import Any

from tmo.errors import TmoError


@dataclass(frozen=True)
class Job:
    name: str
    fn: Callable[..., list[dict[str, Any]]]
    args: tuple
    weight: int  # expected cost, for the progress bar and the order of submission


class JobFailed(TmoError, RuntimeError):
    def __init__(self, name: str, trace: str):
        self.name, self.trace = name, trace
        super().__init__(f"job {name} failed:\n{trace}")


def run_job(name: str, fn: Callable[..., list[dict[str, Any]]], args: tuple) -> tuple[str, Any]:
    """Run one job where it lands: ("ok", rows), or ("failed", the traceback as text)."""
    os.environ.setdefault("OMP_NUM_THREADS", "1")
    try:
        import torch

        torch.set_num_threads(1)  # small networks: one thread per task, one task per core
        return "ok", fn(*args)
    except BaseException:  # sys.exit in a job too: it ends the job, not the worker
        return "failed", f"{name}: " + traceback.format_exc()


class LocalExecutor:
    """Processes on this machine (spawned, so each starts clean, and dying with the parent)."""

    def __init__(self, workers: int | None = None):
        self.workers = workers or max(1, os.cpu_count() or 1)

    def run(
        self,
        jobs: Sequence[Job],
        done: Callable[[Job], None] | None = None,
        keep: Callable[[Job, list[dict[str, Any]]], None] | None = None,
    ) -> list[list[dict[str, Any]]]:
        context = multiprocessing.get_context("spawn")
        results: dict[int, list[dict[str, Any]]] = {}
        pool = ProcessPoolExecutor(self.workers, mp_context=context, initializer=_die_with_parent)
        try:
            pending = {pool.submit(run_job, j.name, j.fn, j.args): i for i, j in enumerate(jobs)}
            while pending:
                finished, _ = wait(pending, return_when=FIRST_COMPLETED)
                for future in sorted(finished, key=pending.__getitem__):
                    i = pending.pop(future)
                    results[i] = _rows(jobs[i], _outcome(future))
                    if keep:  # e.g. on disk, as soon as it is done (tmo.experiments.finished)
                        keep(jobs[i], results[i])
                    if done:
                        done(jobs[i])
        except BaseException:
            _stop(pool)  # a failed run does not wait for the rest
            raise
        pool.shutdown()
        return [results[i] for i in range(len(jobs))]

    def describe(self) -> dict[str, Any]:
        return {"executor": "local", "workers": self.workers}


class RayExecutor:
    """Ray tasks: a local instance sized to the machine, or the cluster at `address`."""

    def __init__(self, address: str | None = None, workers: int | None = None, retries: int = 3):
        """`retries`: how often a task whose worker or node died is run again (Ray's default)."""
        try:
            import ray
        except ImportError:
            raise TmoError("the Ray executor needs Ray: pip install -e '.[ray]'") from None
        self.ray = ray
        self.address = address
        self._owns = not ray.is_initialized()  # shut down only a Ray this executor started
        if self._owns:
            options: dict[str, Any] = {
                "include_dashboard": False,
                "log_to_driver": False,
                "runtime_env": {"env_vars": {"OMP_NUM_THREADS": "1"}},
            }
            if address is None:
                options["num_cpus"] = workers or max(1, os.cpu_count() or 1)
            else:
                options["address"] = address
            ray.init(**options)
        self.retries = retries
        self._remote = ray.remote(num_cpus=1, max_retries=retries)(run_job)

    def run(
        self,
        jobs: Sequence[Job],
        done: Callable[[Job], None] | None = None,
        keep: Callable[[Job, list[dict[str, Any]]], None] | None = None,
    ) -> list[list[dict[str, Any]]]:
        refs = {self._remote.remote(j.name, j.fn, j.args): i for i, j in enumerate(jobs)}
        results: dict[int, list[dict[str, Any]]] = {}
        pending = list(refs)
        try:
            while pending:
                finished, pending = self.ray.wait(pending, num_returns=1)
                for ref in finished:
                    i = refs[ref]
                    results[i] = _rows(jobs[i], self._outcome(jobs[i], ref))
                    if keep:  # e.g. on disk, as soon as it is done (tmo.experiments.finished)
                        keep(jobs[i], results[i])
                    if done:
                        done(jobs[i])
        except BaseException:
            for ref in pending:  # a failed run does not leave the rest running on the cluster
                self.ray.cancel(ref)
            raise
        return [results[i] for i in range(len(jobs))]

    def _outcome(self, job: Job, ref: Any) -> tuple[str, Any]:
        """What run_job returned, or ("failed", why) when the task never returned: its worker
        process or node died (after Ray's retries), its result was lost, or it was cancelled."""
        try:
            return self.ray.get(ref)
        except self.ray.exceptions.RayError as error:
            return "failed", (
                f"{job.name}: the Ray task running it ended without a result, after {self.retries} "
                f"retries ({_first_line(error)})"
            )

    def describe(self) -> dict[str, Any]:
        resources = self.ray.cluster_resources()
        return {
            "executor": "ray",
            "address": self.address or "local",
            "cluster_cpus": int(resources.get("CPU", 0)),
            "nodes": len([n for n in self.ray.nodes() if n.get("Alive")]),
        }

    def shutdown(self) -> None:
        if self._owns:
            self.ray.shutdown()


def executor(
    name: str, address: str | None = None, workers: int | None = None
) -> LocalExecutor | RayExecutor:
    if name == "local":
        if address is not None:
            raise TmoError("--address is for the Ray executor: add --executor ray")
        return LocalExecutor(workers)
    if name == "ray":
        return RayExecutor(address, workers)
    raise TmoError(f"unknown executor {name!r}; use local or ray")


def _stop(pool: ProcessPoolExecutor) -> None:
    """Cancel the jobs not started and end the workers running the others (the pool keeps its
    processes in `_processes`; without ending them, the interpreter's exit would wait for them)."""
    running = list((getattr(pool, "_processes", None) or {}).values())  # shutdown forgets them
    pool.shutdown(wait=False, cancel_futures=True)
    for process in running:
        process.terminate()


def _outcome(future: Any) -> tuple[str, Any]:
    """What run_job returned, or ("failed", why) when a worker process died under the pool (its
    job, or a job beside it, crashed: os._exit, a signal, the out-of-memory killer)."""
    try:
        return future.result()
    except BrokenProcessPool as error:
        return "failed", f"a worker process died while it or a job beside it ran ({_first_line(error)})"


def _first_line(error: BaseException) -> str:
    lines = str(error).strip().splitlines()
    return f"{type(error).__name__}: {lines[0]}" if lines else type(error).__name__


def _rows(job: Job, outcome: tuple[str, Any]) -> list[dict[str, Any]]:
    status, value = outcome
    if status != "ok":
        raise JobFailed(job.name, value)
    return value


def _die_with_parent() -> None:
    """A worker the driver no longer waits for (the driver was killed) ends too."""
    try:
        import ctypes
        import signal

        ctypes.CDLL("libc.so.6").prctl(1, signal.SIGTERM)  # PR_SET_PDEATHSIG
    except (OSError, AttributeError):
        pass
