"""Random session scripts — directives, removals, questions, answers, steps, odd unicode, typed or
heard with any confidence — through a journal: words heard unsure never step, add or remove a
rule; no exception escapes, the terminal renders every reply, and every journal resumes to
exactly the session that wrote it."""

import io
import os
import tempfile
from pathlib import Path

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from rich.console import Console

from tmo.kitchen.meals import all_meals, sample_meals
from tmo.learning import checkpoint
from tmo.learning.config import DQNConfig
from tmo.learning.protocol import train_base
from tmo.session import terminal

WORDS = [
    "don't", "do", "not", "never", "always", "only", "please", "use", "add", "make", "let's", "the",
    "milk", "water", "oats", "salt", "sugar", "blueberries", "banana", "chocolate", "chips", "pastry",
    "oatmeal", "cereal", "fruity", "sweet", "dairy", "anything", "with", "first", "then", "and",
    "but", "or", "you", "I", "rest", "of", "forget", "rule", "rules", "last", "all", "second", "2",
    "two", "why", "what", "are", "doing", "that", "is", "done", "complete", "stove", "heat", "serve",
    "instead", "without", "except", "no", "yes", "unless", "after", "before", "?", ",", ";", "!", ".",
]  # fmt: skip
SENTENCES = [
    "let's make the pastry first, and then the oatmeal",
    "don't use anything with dairy",
    "not too sweet please",
    "you make the rest of the oatmeal",
    "I will add the salt",
    "forget the last rule",
    "forget all the rules",
    "forget rule 1",
    "forget the second rule",
    "why did you do that?",
    "why not the milk?",
    "what are you doing?",
    "what are the rules?",
    "the pastry is done",
    "yes",
    "no",
]
COMMANDS = ["step", "s", "next", "go", "run", "run 0", "run 3", "run 99999999", "run ²", "run -1", "run x"]
ODD = st.text(
    alphabet=st.characters(codec=None, categories=("L", "N", "P", "S", "Z", "Cc", "Cs", "Mn")), max_size=30
)
MARKUP = st.sampled_from(["[bold red]", "[/]", "[link=http://x]", "\\[", "[", "]", "[dim]milk[/dim]"])

line = st.one_of(
    st.sampled_from(SENTENCES),
    st.sampled_from(COMMANDS),
    st.lists(st.sampled_from(WORDS), min_size=1, max_size=14).map(" ".join),
    st.tuples(st.sampled_from(SENTENCES), MARKUP, ODD).map(lambda parts: " ".join(parts)),
    ODD,
    st.integers(-3, 12).map(lambda n: f"forget rule {n}"),
)
# typed (None) or heard, with the recognizer's confidence: the edges of the bar, and anything
heard = st.one_of(st.none(), st.sampled_from([0.0, 0.3, 0.49, 0.5, 0.99, 1.0]), st.floats(0, 1))

scripts = st.lists(st.tuples(line, heard), min_size=1, max_size=12)
MEALS = [m for m in all_meals() if m.index in (0, 137, 301, 519)]


@pytest.fixture(scope="module")
def model_dir(tmp_path_factory):
    training, _ = sample_meals(0, 6)
    model, _ = train_base(training, 30, DQNConfig(goal_conditioned=True, seed=0))
    directory = checkpoint.save(model, tmp_path_factory.mktemp("model") / "m", {})
    loaded = checkpoint.load(directory)
    with pytest.MonkeyPatch.context() as patch:  # one load, not two per script: the scripts are the test
        original = checkpoint.load
        patch.setattr(
            checkpoint, "load", lambda path: loaded if Path(path) == Path(directory) else original(path)
        )
        yield directory


@settings(
    max_examples=int(os.environ.get("TMO_FUZZ_EXAMPLES", 2000)),
    derandomize=True,  # the same 2,000 scripts on every run: a failure in CI fails here too
    deadline=None,
    suppress_health_check=[HealthCheck.function_scoped_fixture, HealthCheck.too_slow],
)
@given(script=scripts, meal=st.sampled_from(MEALS), seed=st.integers(0, 3))
def test_random_scripts_never_escape_and_every_journal_resumes_to_the_same_session(
    model_dir, script, meal, seed
):
    screen = Console(file=io.StringIO(), width=100)
    with tempfile.TemporaryDirectory() as scratch:
        journal = Path(scratch) / "j.jsonl"
        session = terminal.start(
            "tmo.kitchen.task:task", str(model_dir), seed, journal, preference=meal.index
        )
        for text, confidence in script:
            # what the person typed is printed as text: no markup crash, no text eaten
            event = session.handle(text, confidence)
            terminal.report(event, screen)
            if confidence is not None and confidence < 0.5:  # words that may be misheard change nothing
                assert not event.get("actions") and not event.get("rule_changes"), (text, confidence, event)
        terminal.show(session, screen)
        session.journal.close()
        resumed = terminal.resume(journal, spec="tmo.kitchen.task:task")
        resumed.journal.close()
        assert resumed.transcript() == session.transcript()
        assert [e.overlay.rule for e in resumed.stack] == [e.overlay.rule for e in session.stack]
