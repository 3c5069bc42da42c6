"""The sentences a recognizer for the directive reader is estimated from, and the words it may
hear one by one: what the reader reads, as people say it.

- sentences of the directive grammar with the task's names (tmo.voice.grammar_forms), GRAMMAR
  of them at GRAMMAR_WEIGHT each: every form the reader knows, if stiffly said;
- sentences people wrote for the labelled sets (tmo.bench.sets: the dev and probe splits, never
  the held-out one) for the task (for a task they do not cover, those of every task), with the
  task's names swapped in, VARIANTS of each, kept when the reader reads them: how people say them;
- the task's own examples, and the words a session takes besides directives (yes, no, step …);
- every word of those, and COMMON_WORDS of the commonest words of English (from the general
  model pocketsphinx ships), at unigram level only: speech that is no directive is heard as the
  words it is made of, which the reader does not read, rather than forced into the task's words.

Making them takes a minute (the reader reads every candidate), so they are kept in the temporary
directory under a digest of everything they depend on.
"""

from __future__ import annotations

import hashlib
import json
import os
import tempfile
from importlib.resources import files
from pathlib import Path
from typing import Any

GRAMMAR = 3000
GRAMMAR_WEIGHT = 0.25
VARIANTS = 6
COMMON_WORDS = 2000
SPLITS = ("dev", "probe", "probe2")  # never "heldout"
SESSION_WORDS = (
    "yes", "no", "yes please", "no thanks", "that's right", "that's wrong", "step", "run",
    "quit", "stop listening",
)  # fmt: skip


def said_sentences(task: str | None = None) -> list[str]:
    """What people wrote for the labelled sets' tuning splits (the held-out split is never read
    here): those of `task` if it has any, else those of every task (their names swapped for
    the task's by `like`)."""
    from tmo.bench import labelled

    entries = [e for split in SPLITS for e in labelled.load(split)]
    own = [e.text for e in entries if e.task == task]
    return own or [e.text for e in entries]


def common_words(count: int = COMMON_WORDS) -> list[str]:
    """The `count` likeliest words of the general English model that pocketsphinx bundles."""
    if count <= 0:
        return []
    path = Path(tempfile.gettempdir()) / f"tmo-voice-{os.getuid()}-common-{count}.json"
    if path.exists():
        return json.loads(path.read_text())
    import pocketsphinx

    model_dir = os.path.join(pocketsphinx.get_model_path(), "en-us")
    general = pocketsphinx.NGramModel(
        pocketsphinx.Config(), pocketsphinx.LogMath(), os.path.join(model_dir, "en-us.lm.bin")
    )
    with open(os.path.join(model_dir, "cmudict-en-us.dict"), encoding="latin-1") as dictionary:
        spelled = {line.split()[0] for line in dictionary if line.strip()}
    unigrams = [(general.prob([w]), w) for w in spelled if w.replace("'", "").isalpha()]
    words = [w for _, w in sorted(unigrams, reverse=True)[:count]]
    path.write_text(json.dumps(words))
    return words


def _digest(reader: Any, parts: tuple) -> str:
    digest = hashlib.sha256()
    for name in sorted(p.name for p in files("tmo.language").iterdir() if p.name.endswith((".py", ".lark"))):
        digest.update(files("tmo.language").joinpath(name).read_bytes())
    for name in ("grammar_forms.py", "reading_model.py"):
        digest.update(files("tmo.voice").joinpath(name).read_bytes())
    lexicon = reader.lexicon
    digest.update(repr((lexicon.task, lexicon.concepts, dict(lexicon.verbs), lexicon.class_words)).encode())
    digest.update(repr(parts).encode())
    return digest.hexdigest()[:16]


def reading_sources(
    reader: Any, grammar: int = GRAMMAR, variants: int = VARIANTS, examples: list[str] | None = None
) -> tuple[list[tuple[str, float]], set[str]]:
    """(weighted sentences, words heard alone) for a recognizer of `reader`'s task."""
    from tmo.voice.grammar_forms import grammar_forms, like

    lexicon = reader.lexicon
    if examples is None:
        examples = said_sentences(lexicon.task)
    examples = [*lexicon.examples, *examples]
    path = Path(tempfile.gettempdir()) / (
        f"tmo-voice-{os.getuid()}-sources-{_digest(reader, (grammar, variants, examples))}.json"
    )
    if path.exists():
        made = json.loads(path.read_text())
        return [tuple(s) for s in made["sentences"]], set(made["vocabulary"])
    sentences = [(s, GRAMMAR_WEIGHT) for s, _ in grammar_forms(reader, grammar)]
    sentences += [(s, 1.0) for s in like(reader, examples, variants)]
    sentences += [(s, 1.0) for s in SESSION_WORDS]
    vocabulary = {w for s, _ in sentences for w in s.split()} | lexicon.words() | set(common_words())
    partial = path.with_suffix(f".{os.getpid()}.tmp")
    partial.write_text(json.dumps({"sentences": sentences, "vocabulary": sorted(vocabulary)}))
    partial.replace(path)
    return sentences, vocabulary
