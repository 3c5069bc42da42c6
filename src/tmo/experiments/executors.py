"""Where the reproduction's jobs run: a process pool on this machine, or Ray tasks on a cluster.

A job is a named call `fn(*args)` that returns rows; jobs are independent and deterministic, so
both executors give the same rows for the same protocol, whichever worker ran what when. A job
that raises is reported with its name and its traceback (as text, from whichever host it ran on).

Ray (`pip install -e .[ray]`): without an address a local Ray instance sized to the machine;
with one, an existing cluster (`ray start --head` on one host, `ray start --address HEAD:6379` on
the others; tmo installed on each). Each task takes one CPU and pins torch to one thread. Lost
workers are Ray's to handle: a task whose worker process or node dies is retried (Ray's default
`max_retries=3` for tasks, kept here); an exception inside a job is not retried — it is a bug or
bad input, and reported as such.
"""

from __future__ import annotations

import multiprocessing
import os
import traceback
from collections.abc import Callable, Sequence
from concurrent.futures import FIRST_COMPLETED, ProcessPoolExecutor, wait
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
    except Exception:
        return "failed", f"{name}: " + traceback.format_exc()


class LocalExecutor:
    """Processes on this machine (spawned, so each starts clean, and dying with the parent)."""

    def __init__(self, workers: int | None = None):
        self.workers = workers or max(1, os.cpu_count() or 1)

    def run(
        self, jobs: Sequence[Job], done: Callable[[Job], None] | None = None
    ) -> list[list[dict[str, Any]]]:
        context = multiprocessing.get_context("spawn")
        results: dict[int, list[dict[str, Any]]] = {}
        with ProcessPoolExecutor(self.workers, mp_context=context, initializer=_die_with_parent) as pool:
            pending = {pool.submit(run_job, j.name, j.fn, j.args): i for i, j in enumerate(jobs)}
            while pending:
                finished, _ = wait(pending, return_when=FIRST_COMPLETED)
                for future in finished:
                    i = pending.pop(future)
                    results[i] = _rows(jobs[i], future.result())
                    if done:
                        done(jobs[i])
        return [results[i] for i in range(len(jobs))]

    def describe(self) -> dict[str, Any]:
        return {"executor": "local", "workers": self.workers}


class RayExecutor:
    """Ray tasks: a local instance sized to the machine, or the cluster at `address`."""

    def __init__(self, address: str | None = None, workers: int | None = None):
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
        self._remote = ray.remote(num_cpus=1)(run_job)

    def run(
        self, jobs: Sequence[Job], done: Callable[[Job], None] | None = None
    ) -> list[list[dict[str, Any]]]:
        refs = {self._remote.remote(j.name, j.fn, j.args): i for i, j in enumerate(jobs)}
        results: dict[int, list[dict[str, Any]]] = {}
        pending = list(refs)
        while pending:
            finished, pending = self.ray.wait(pending, num_returns=1)
            for ref in finished:
                i = refs[ref]
                results[i] = _rows(jobs[i], self.ray.get(ref))
                if done:
                    done(jobs[i])
        return [results[i] for i in range(len(jobs))]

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
