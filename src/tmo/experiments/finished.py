"""Finished training jobs kept on disk, so that a protocol that was stopped goes on where it was.

The full protocol takes hours on two cores. Each training job's rows are written to
DIR/jobs/<name>.json.gz as soon as it finishes (JSON: a results file is data, never code that
loading it could run; a model's files as base64), with a key: the job (its function and arguments, the
protocol among them) and a fingerprint of the code the training jobs run (the kitchen, the
learner, the overlays, the suggester, the job functions). `tmo reproduce` run again into the same
folder reuses a job whose key matches and runs the rest; a job whose code or protocol changed since
is run again. The case studies and the noise study are cheap and read sentences with the reader,
so they always run anew.
"""

from __future__ import annotations

import base64
import gzip
import hashlib
import json
import re
from pathlib import Path
from typing import Any

from tmo.experiments.executors import Job

PACKAGE = Path(__file__).resolve().parents[1]  # src/tmo
# What the training jobs run: a change in any of these runs the jobs again (not the kitchen's
# words or its session task, nor the SB3 glue, which no training job imports).
TRAINING_CODE = (
    "domain",
    "kitchen",
    "learning",
    "logic",
    "overlays",
    "policies",
    "suggestions.py",
    "errors.py",
)
TRAINING_JOBS = (
    "experiments/jobs.py",
    "experiments/settings.py",
    "experiments/ablations.py",
    "experiments/floor.py",
)
NOT_RUN = (
    "kitchen/lexicon.py",
    "kitchen/task.py",
    "policies/activity.py",
    "policies/sb3.py",
    "policies/sb3_callback.py",
)


def code_fingerprint() -> str:
    digest = hashlib.sha256()
    paths: list[Path] = []
    for name in (*TRAINING_CODE, *TRAINING_JOBS):
        path = PACKAGE / name
        paths += sorted(path.rglob("*.py")) if path.is_dir() else [path]
    paths = [p for p in paths if str(p.relative_to(PACKAGE)) not in NOT_RUN]
    for path in paths:
        digest.update(str(path.relative_to(PACKAGE)).encode())
        digest.update(path.read_bytes())
    return digest.hexdigest()


class FinishedJobs:
    """DIR/jobs: each finished job's rows, under the key of the job and the code that ran it."""

    def __init__(self, directory: Path):
        self.directory = directory
        self.code = code_fingerprint()

    def key(self, job: Job) -> str:
        what = repr((job.name, job.fn.__module__, job.fn.__qualname__, job.args, self.code))
        return hashlib.sha256(what.encode()).hexdigest()

    def _path(self, job: Job) -> Path:
        return self.directory / (re.sub(r"[^A-Za-z0-9_.-]+", "_", job.name) + ".json.gz")

    def get(self, job: Job) -> list[dict[str, Any]] | None:
        """The job's rows if it finished under the same key; None otherwise (or if the file is
        unreadable: the job is simply run again)."""
        try:
            with gzip.open(self._path(job), "rt", encoding="utf-8") as handle:
                kept = json.load(handle, object_hook=_decoded)
        except (OSError, EOFError, ValueError, UnicodeDecodeError):
            return None
        if (
            not isinstance(kept, dict)
            or kept.get("key") != self.key(job)
            or not isinstance(kept.get("rows"), list)
        ):
            return None
        return kept["rows"]

    def put(self, job: Job, rows: list[dict[str, Any]]) -> None:
        """Written whole or not at all: a stop mid-write leaves the old file or none."""
        self.directory.mkdir(parents=True, exist_ok=True)
        path = self._path(job)
        partial = path.with_name(path.name + ".part")
        with gzip.open(partial, "wt", encoding="utf-8") as handle:
            json.dump({"job": job.name, "key": self.key(job), "rows": rows}, handle, default=_encoded)
        partial.replace(path)


def _encoded(value: Any) -> Any:
    if isinstance(value, bytes):
        return {"__bytes__": base64.b64encode(value).decode("ascii")}
    if hasattr(value, "item"):  # a numpy scalar
        return value.item()
    raise TypeError(f"a job's row holds a {type(value).__name__}, which a results file cannot keep")


def _decoded(obj: dict[str, Any]) -> Any:
    if set(obj) == {"__bytes__"}:
        return base64.b64decode(obj["__bytes__"])
    return obj
