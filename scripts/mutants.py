"""Plant bugs one at a time and see whether the tests notice: `python scripts/mutants.py [NAME ...]`.

Each mutant replaces one snippet of the source (which must occur exactly once) in a scratch copy
of the repository, runs the tests that should catch it, and is *caught* when they fail. A
survivor is a test gap, or a change that does not matter; docs/testing.md lists the current
survivors and why each is acceptable. Runs with the project's .venv, one mutant after the other
(`--list` prints the mutants; a few minutes in all).
"""

from __future__ import annotations

import shutil
import subprocess
import sys
import tempfile
import time
from dataclasses import dataclass
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent


@dataclass(frozen=True)
class Mutant:
    name: str
    layer: str
    path: str
    old: str
    new: str
    tests: tuple[str, ...]  # test files (or node ids) that should catch it


MUTANTS = (
    # -- the core: Algorithm 1 ----------------------------------------------------------------
    Mutant("line-5 sort", "core", "src/tmo/overlays/stack.py",
           "key=lambda e: (e.overlay.kind.order, e.id)", "key=lambda e: (0, e.id)",
           ("tests/test_overlays.py", "tests/test_algorithm1_exact.py")),
    Mutant("prohibit keeps l_post, not 1 − l_post", "core", "src/tmo/overlays/effects.py",
           "return ScaleEffect(1.0 - post)  # line 10", "return ScaleEffect(post)  # line 10",
           ("tests/test_overlays.py",)),
    Mutant("transfers onto infeasible actions", "core", "src/tmo/overlays/sources.py",
           "    allowed = feasible[targets]  # no probability moves onto an action that cannot be taken\n",
           "    allowed = np.ones(targets.size, dtype=bool)\n",
           ("tests/test_overlays.py", "tests/test_algorithm1_exact.py")),
    Mutant("a pair its mask calls off still moves", "core", "src/tmo/overlays/stack.py",
           "                _restore_pairs(shaped, before, feasible, *restore)\n", "                pass\n",
           ("tests/test_relations_by_key.py", "tests/test_overlays.py")),
    Mutant("batch move: the source keeps what it gives", "core", "src/tmo/overlays/effects.py",
           "        by_action[sources] *= 1.0 - gain\n", "",
           ("tests/test_overlays.py", "tests/test_algorithm1_exact.py")),
    Mutant("fast path applies scales before transfers", "core", "src/tmo/overlays/algorithm1.py",
           "return [*transfers[:-1], replace(last, keep=last.keep * scale, gain=last.gain * scale)]",
           "return [ScaleEffect(scale), *transfers]",
           ("tests/test_overlays.py", "tests/test_algorithm1_exact.py")),
    Mutant("log-space transfer is a no-op", "core", "src/tmo/overlays/effects.py",
           "        return combine(log_weights + keep, log_weights[self.source] + gain)",
           "        return log_weights",
           ("tests/test_overlays.py", "tests/test_algorithm1_exact.py")),
    Mutant("τ gates with ≥", "core", "src/tmo/overlays/algorithm1.py",
           "if not l_pre > tau:", "if not l_pre >= tau:",
           ("tests/test_overlays.py", "tests/test_algorithm1_exact.py")),
    Mutant("drop-oldest applies transfers newest first", "core", "src/tmo/overlays/stack.py",
           "            shaped, _ = shape(state, log_weights, candidate, self.tau, feasible, log_space=True)",
           "            shaped, _ = shape(state, log_weights, [(e.id, e.overlay) for e in [*admitted, entry]], self.tau, feasible, log_space=True)",
           ("tests/test_algorithm1_exact.py",)),
    Mutant("state-action degrees unchecked", "core", "src/tmo/domain/predicates.py",
           "        if values.size and not (values.min() >= 0.0 and values.max() <= 1.0):",
           "        if False:",
           ("tests/test_compile.py",)),
    # -- the kitchen ---------------------------------------------------------------------------
    Mutant("spoiled meals go on", "kitchen", "src/tmo/kitchen/env.py",
           "            reward, terminated, self.pending = REWARD_UNRECOVERABLE, True, None",
           "            reward, terminated, self.pending = REWARD_UNRECOVERABLE, False, None",
           ("tests/test_kitchen_env.py",)),
    Mutant("preconditions ignored", "kitchen", "src/tmo/kitchen/env.py",
           "    return _PRECONDITIONS @ state[:N_FEATURES] == _REQUIRED",
           "    return _PRECONDITIONS @ state[:N_FEATURES] >= 0",
           ("tests/test_kitchen_env.py",)),
    # -- learning ------------------------------------------------------------------------------
    Mutant("Q target ignores the next state's mask", "learning", "src/tmo/learning/dqn.py",
           "        next_q = next_q.masked_fill(~torch.from_numpy(next_masks), -torch.inf).max(dim=1).values",
           "        next_q = next_q.max(dim=1).values",
           ("tests/test_learning.py",)),
    Mutant("Q target bootstraps after terminals", "learning", "src/tmo/learning/dqn.py",
           "* next_q * (1.0 - torch.from_numpy(terminals))", "* next_q",
           ("tests/test_learning.py",)),
    Mutant("target network never synced", "learning", "src/tmo/learning/dqn.py",
           "        if self.updates % self.config.target_update_interval == 0:\n            self.sync_target()",
           "        pass",
           ("tests/test_learning.py", "tests/test_reproduction.py")),
    Mutant("target network synced one update late", "learning", "src/tmo/learning/dqn.py",
           "        if self.updates % self.config.target_update_interval == 0:\n",
           "        if self.updates % self.config.target_update_interval == 1:\n",
           ("tests/test_target_sync.py",)),
    # -- language ------------------------------------------------------------------------------
    Mutant("“never” negates nothing", "language", "src/tmo/language/word_classes.py",
           '"not", "no", "never", "none",', '"not", "no", "none",',
           ("tests/test_directives.py",)),
    Mutant("no length limit", "language", "src/tmo/language/reader.py",
           "        if len(text) > MAX_DIRECTIVE_LENGTH:\n            return self.not_understood(",
           "        if False:\n            return self.not_understood(",
           ("tests/test_directives.py",)),
    Mutant("fixed suggestions", "language", "src/tmo/language/reader.py",
           "        return NotUnderstood(quotable(text), tuple(c[0] for c in close) or examples[:3], reason)",
           "        return NotUnderstood(quotable(text), examples[:3], reason)",
           ("tests/test_directives.py",)),
    Mutant("“don't only” read as “only”", "language", "src/tmo/language/directives.lark",
           "        | _no only _vb targets                                -> d_opposites",
           "        | _no only _vb targets                                -> d_only",
           ("tests/test_tasks.py", "tests/test_reader.py")),
    # -- sessions ------------------------------------------------------------------------------
    Mutant("misheard words applied without asking", "session", "src/tmo/voice/confirm.py",
           "    return confidence is not None and confidence < MIN_CONFIDENCE",
           "    return False",
           ("tests/test_voice.py",)),
    Mutant("heard confidence not journaled", "session", "src/tmo/session/journal.py",
           "            entry[\"confidence\"] = confidence",
           "            pass",
           ("tests/test_voice.py",)),
    Mutant("inputs not journaled", "session", "src/tmo/session/conversation.py",
           "        if self.journal is not None:\n            self.journal.record(text, confidence, opposite)",
           "        pass",
           ("tests/test_session.py",)),
    Mutant("journal not synced", "session", "src/tmo/session/journal.py",
           "            os.fsync(self._handle.fileno())\n", "",
           ("tests/test_session.py",)),
    Mutant("a cut-off last line is replayed", "session", "src/tmo/session/journal.py",
           "        else:\n            dropped = tail\n", "        else:\n            complete.append(tail)\n",
           ("tests/test_session.py",)),
    Mutant("journal deletion unnoticed", "session", "src/tmo/session/journal.py",
           "        self._check_still_there()\n", "",
           ("tests/test_session.py",)),
    Mutant("console directives unbounded", "session", "src/tmo/console/app.py",
           "    text: str = Field(min_length=1, max_length=MAX_DIRECTIVE_LENGTH)",
           "    text: str = Field(min_length=1)",
           ("tests/test_console.py",)),
    Mutant("resuming journals every replayed input again", "session", "src/tmo/session/terminal.py",
           "        session.handle(text, confidence, opposite)\n    session.journal = journal\n",
           "        session.journal = journal\n        session.handle(text, confidence, opposite)\n",
           ("tests/test_resume.py",)),
    Mutant("a resumed heard input is replayed as typed", "session", "src/tmo/session/terminal.py",
           "        session.handle(text, confidence, opposite)\n", "        session.handle(text)\n",
           ("tests/test_resume.py",)),
    Mutant("a journal's bad seed reaches the env", "session", "src/tmo/session/terminal.py",
           '    if settings["seed"] < 0:', "    if False:",
           ("tests/test_resume.py",)),
    Mutant("a heard confidence of 0.0 not journaled", "session", "src/tmo/session/journal.py",
           "        if confidence is not None:\n", "        if confidence:\n",
           ("tests/test_resume.py",)),
    Mutant("a confidence of exactly 0.5 counted as unsure", "session", "src/tmo/voice/confirm.py",
           "confidence is not None and confidence < MIN_CONFIDENCE",
           "confidence is not None and confidence <= MIN_CONFIDENCE",
           ("tests/test_resume.py",)),
    Mutant("a sure rule heard the other way round too is applied", "session", "src/tmo/voice/confirm.py",
           "    if opposite and isinstance(meaning, NewOverlays):\n", "    if False:\n",
           ("tests/test_heard_agreement.py",)),
    Mutant("a wording read the other way round is not looked for", "session", "src/tmo/voice/listen.py",
           "    return bool(one.permits & other.avoids or one.avoids & other.permits)",
           "    return bool(one.permits & other.permits)",
           ("tests/test_heard_agreement.py",)),
    Mutant("the general ear's words trusted without the grammar's agreeing", "session", "src/tmo/voice/listen.py",
           "        if reading_key(reading(heard.text)) == mine:\n",
           "        if True:\n",
           ("tests/test_two_ears.py",)),
    Mutant("the same reading from other words trusted as agreement", "session", "src/tmo/voice/listen.py",
           "            same_words = shared(heard.text, heard.general) >= SAME_WORDS\n",
           "            same_words = True\n",
           ("tests/test_two_ears.py",)),
    Mutant("a name put back where another is as near", "session", "src/tmo/voice/names.py",
           "if not near or (len(near) > 1 and near[1][0] - near[0][0] <= MARGIN):",
           "if not near:",
           ("tests/test_two_ears.py",)),
    Mutant("closed-class words eaten into names", "session", "src/tmo/voice/names.py",
           "if any(w in closed for w in run) or all(w in self.vocabulary for w in run):",
           "if all(w in self.vocabulary for w in run):",
           ("tests/test_two_ears.py",)),
    Mutant("the Origin check compares host names only", "session", "src/tmo/console/guard.py",
           "not same_origin(origin[0], request.url.scheme, name, port)",
           "urlsplit(origin[0]).hostname != name",
           ("tests/test_console_guard.py",)),
    Mutant("a recording bounded only by its Content-Length", "session", "src/tmo/console/app.py",
           "            if len(audio) > MAX_AUDIO:\n", "            if False:\n",
           ("tests/test_console_guard.py",)),
    # -- policies and wrappers -----------------------------------------------------------------
    Mutant("predict ignores a batch's masks", "policies", "src/tmo/policies/sb3.py",
           "probs = self.policy.distributions(states, values, masks).probs",
           "probs = self.policy.distributions(states, values, None).probs",
           ("tests/test_steered_predict.py",)),
    Mutant("the env's masks replace those given to predict", "policies", "src/tmo/policies/sb3.py",
           "        if masks is None and self.env is not None:\n", "        if self.env is not None:\n",
           ("tests/test_steered_predict.py",)),
    Mutant("a Discrete(n, start=k) offset dropped", "policies", "src/tmo/policies/sb3.py",
           "actions = chosen.astype(np.int64) + self.start", "actions = chosen.astype(np.int64)",
           ("tests/test_steered_predict.py",)),
    Mutant("Domain.from_env ignores the caller's names", "policies", "src/tmo/domain/domain.py",
           'if names is None and hasattr(unwrapped, "get_action_meanings"):',
           'if hasattr(unwrapped, "get_action_meanings"):',
           ("tests/test_steered_predict.py",)),
    Mutant("a dotted name's model saved where load never looks", "policies", "src/tmo/policies/sb3.py",
           'model_file = Path(f"{base}.zip")', 'model_file = base.with_suffix(".zip")',
           ("tests/test_policy_batches.py",)),
    # -- the report's statistics ---------------------------------------------------------------
    Mutant("the golden check misses a figure that falls", "experiments", "tests/golden_figures.py",
           "if abs(value - golden[key]) > tolerance + 1e-9", "if value - golden[key] > tolerance + 1e-9",
           ("tests/test_stats_known.py",)),
    Mutant("the paired p-value computed unpaired", "experiments", "src/tmo/experiments/stats.py",
           "    p = float(2 * scipy_stats.t.sf(abs(t), n - 1))\n",
           "    p = float(scipy_stats.ttest_ind([a[k] for k in shared], [b[k] for k in shared]).pvalue)\n",
           ("tests/test_stats.py", "tests/test_stats_known.py")),
)  # fmt: skip


def check(mutant: Mutant, source: str) -> None:
    if source.count(mutant.old) != 1:
        raise SystemExit(
            f"mutant {mutant.name!r}: its snippet occurs {source.count(mutant.old)} times in {mutant.path}"
        )


def run(mutant: Mutant) -> tuple[bool, float]:
    """(caught, seconds): the mutant planted in a scratch copy, its tests run there."""
    with tempfile.TemporaryDirectory() as scratch:
        copy = Path(scratch) / "repo"
        shutil.copytree(
            ROOT, copy, ignore=shutil.ignore_patterns(".venv", ".git", "runs", "__pycache__", "docs")
        )
        shutil.copytree(ROOT / "docs", copy / "docs")  # the steering example is read from docs/
        target = copy / mutant.path
        source = target.read_text(encoding="utf-8")
        check(mutant, source)
        target.write_text(source.replace(mutant.old, mutant.new), encoding="utf-8")
        start = time.perf_counter()
        env = {
            "PYTHONPATH": str(copy / "src"),
            "PATH": f"{ROOT / '.venv' / 'bin'}:/usr/bin:/bin",
            "HOME": str(Path.home()),
        }
        done = subprocess.run(
            [str(ROOT / ".venv" / "bin" / "python"), "-m", "pytest", "-x", "-q", "-p", "no:cacheprovider", *mutant.tests],
            cwd=copy, env=env, capture_output=True, text=True, timeout=1800,
        )  # fmt: skip
        return done.returncode != 0, time.perf_counter() - start


def main(argv: list[str]) -> int:
    if "--list" in argv:
        for m in MUTANTS:
            print(f"{m.layer:9} {m.name}")
        return 0
    chosen = [m for m in MUTANTS if not argv or m.name in argv]
    for m in MUTANTS:
        check(m, (ROOT / m.path).read_text(encoding="utf-8"))
    survivors = []
    for mutant in chosen:
        caught, seconds = run(mutant)
        print(
            f"{'caught  ' if caught else 'SURVIVED'} {mutant.layer:9} {mutant.name} ({seconds:.0f} s)",
            flush=True,
        )
        if not caught:
            survivors.append(mutant.name)
    print(f"{len(chosen) - len(survivors)} of {len(chosen)} caught; survivors: {survivors or 'none'}")
    return 1 if survivors else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
