"""`tmo bench directives`: from a directive's text to the first decision shaped by it.

Each timed sample reads one sentence (the case studies' and the task's templates, in turn),
compiles the overlays it asks for into a fresh stack, and shapes one decision of the kitchen
with a fixed Q-vector and mask. Beside the latency: the accuracy over the labelled set of
tmo.bench.directive_set and its count of readings applied with the opposite polarity, and the
figures of the labelled sets of docs/directive-labels.md (tmo.bench.labelled) per task and split:
right at once, asked back, needless asks, applied wrong, proposed wrong.
"""

from __future__ import annotations

import platform
import time
from typing import Any

import numpy as np

from tmo.bench import labelled
from tmo.bench.directive_set import CONTEXT, SET, score
from tmo.bench.timing import median, per_call_us, percentile
from tmo.kitchen import KitchenEnv
from tmo.kitchen.predicates import kitchen_domain
from tmo.language.meanings import NewOverlays, Proposal
from tmo.language.reader import Reader
from tmo.overlays import OverlayStack
from tmo.policies import OverlayPolicy

SENTENCES = (
    "Let's make the pastry first, and then let's make the oatmeal",
    "let's make something fruity!",
    "don't use anything with dairy.",
    "You make the rest of the oatmeal",
    "first let's make oatmeal, then a pastry",
    "you make the oatmeal and I'll make the pastry",
    "don't use any ingredients from the top shelf",
    "hey robot, please dont use anythign with diary",
)


def run(samples: int = 2000, seed: int = 0) -> dict[str, Any]:
    domain = kitchen_domain()
    interpreter = reader("kitchen")
    env = KitchenEnv(goal_conditioned=True)
    obs, info = env.reset(seed=seed)
    mask = info["action_mask"].astype(bool)
    q = np.random.default_rng(seed).normal(size=domain.n_actions)
    counter = iter(range(10**9))

    def one() -> int:
        text = SENTENCES[next(counter) % len(SENTENCES)]
        meaning = interpreter.interpret(text)
        if isinstance(meaning, Proposal):  # asked back (the typo): timed up to the rules it proposes
            meaning = meaning.reading
        assert isinstance(meaning, NewOverlays)
        stack = OverlayStack(domain)
        for kind, rule in meaning.overlays:
            stack.add(kind, rule)
        return OverlayPolicy(stack).distribution(obs, q, mask).greedy()

    times_ms = [t / 1000.0 for t in per_call_us(one, samples, warmup=50)]
    return {
        "benchmark": "directives",
        "samples": samples,
        "sentences": len(SENTENCES),
        "median_ms": round(median(times_ms), 3),
        "p90_ms": round(percentile(times_ms, 0.9), 3),
        **_accuracy(interpreter),
        "sets": labelled_figures(),
        "python": platform.python_version(),
    }


def reader(task: str):
    """The directive reader for `task` (kitchen, taxi, mountaincar), with the task's lexicon."""
    from tmo.language.reader import Reader
    from tmo.language.words import task_lexicon
    from tmo.tasks import load_task

    return Reader(
        task_lexicon(load_task(f"tmo.{'kitchen.task' if task == 'kitchen' else 'examples.' + task}:task"))
    )


def labelled_figures(misread: str | None = None) -> dict[str, Any]:
    """Each split's figures per task; the misreadings of the split `misread` (never the held-out
    one, which no one tunes on)."""
    from tmo.session.conversation import steps_asked

    if misread == "heldout":
        raise labelled.LabelError("the held-out split's misreadings are not shown: it is never tuned on")
    readers = {task: reader(task) for task in labelled.TASKS}
    contexts = {task: labelled.context(task) for task in labelled.TASKS}
    for task in labelled.TASKS:  # the grammar is read once per process, not in the timing
        readers[task].interpret("no", contexts[task])
    times_ms: list[float] = []

    def read(entry: labelled.Labelled) -> Any:
        asked = steps_asked(entry.text, 10**6)
        if asked is not None and asked[0] != "bad run":
            command, count = asked
            return ("command", command, None if count == 10**6 else count)
        started = time.perf_counter()
        meaning = readers[entry.task].interpret(entry.text, contexts[entry.task])
        times_ms.append((time.perf_counter() - started) * 1000)
        return meaning

    figures: dict[str, Any] = {
        split: labelled.score(labelled.load(split), read, show_misreadings=split == misread)
        for split in labelled.SPLITS
    }
    figures["reading_median_ms"] = round(median(times_ms), 3)  # each sentence read once, afresh
    figures["reading_p90_ms"] = round(percentile(times_ms, 0.9), 3)
    return figures


def _accuracy(interpreter: Reader) -> dict[str, Any]:
    """How the labelled set (tmo.bench.directive_set) is read, and how fast one sentence is."""
    result = score(interpreter)
    counter = iter(range(10**9))

    def read_one() -> Any:
        return interpreter.interpret(SET[next(counter) % len(SET)][1], CONTEXT)

    times_ms = [t / 1000.0 for t in per_call_us(read_one, len(SET) * 5, warmup=20)]
    return {
        "labelled_sentences": result["sentences"],
        "accuracy": result["accuracy"],
        "wrong_polarity": result["wrong_polarity"],
        "by_category": result["by_category"],
        "reading_median_ms": round(median(times_ms), 3),
    }
