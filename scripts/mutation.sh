#!/usr/bin/env bash
# Mutation testing with mutmut, one package at a time, each with the tests that cover it:
#
#   bash scripts/mutation.sh PACKAGE                                # mutate, then print the survivors
#     PACKAGE: core, stack, session, session-task, policies, console, typos or stats
#   bash scripts/mutation.sh PACKAGE results                        # the last run's results again
#   bash scripts/mutation.sh PACKAGE show NAME                      # one mutant's diff
#
# The repository is copied to a scratch directory ($MUTATION_DIR, default /tmp/tmo-mutation/PACKAGE)
# and mutmut runs there, so the working tree is never touched and nothing of mutmut's is left in it.
# Each package's [tool.mutmut] section is written into the copy's pyproject.toml: which files are
# mutated (only_mutate) and which test files run (pytest_add_cli_args_test_selection). mutmut runs
# each mutant only against the tests that reached the mutated function when the tests ran once
# unmutated. Runs under `nice -n 10` with one child (--max-children 1; MUTATION_CHILDREN to change):
# the machine is shared. docs/testing.md has the scores and what became of every survivor.
set -euo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
PACKAGE="${1:?name a package: core, stack, session, session-task, policies, console, typos or stats}"
ACTION="${2:-run}"

case "$PACKAGE" in
  core)  # Algorithm 1: the decision path of every overlay
    MUTATE=(src/tmo/overlays/algorithm1.py src/tmo/overlays/effects.py src/tmo/overlays/kinds.py
            src/tmo/overlays/masks.py)
    TESTS=(tests/test_overlays.py tests/test_algorithm1_exact.py tests/test_algorithm1_known.py) ;;
  stack)  # the stack over Algorithm 1 (plans, batches, conflicts) and line 12's source finders
    MUTATE=(src/tmo/overlays/stack.py src/tmo/overlays/sources.py)
    TESTS=(tests/test_overlays.py tests/test_algorithm1_exact.py tests/test_algorithm1_known.py
           tests/test_relations_by_key.py tests/test_overlay_mask.py tests/test_overlay_mask_known.py
           tests/test_policy_batches.py tests/test_stack_known.py) ;;
  session)  # the journal, and what every session does with a line (journaled, gated, replayed)
    MUTATE=(src/tmo/session/journal.py src/tmo/session/conversation.py)
    TESTS=(tests/test_journal.py tests/test_conversation.py tests/test_resume.py) ;;
  session-task)  # the session over a task, and the terminal's start, resume and scripts, on Taxi
    # (no training: test_session.py trains a kitchen model per mutant, ~4 s each)
    MUTATE=(src/tmo/session/session.py src/tmo/session/terminal.py)
    TESTS=(tests/test_resume.py tests/test_tasks.py tests/test_session_known.py
           tests/test_suggestion_words.py) ;;
  policies)  # a policy's output as a distribution, SB3 models steered, the Gymnasium wrapper
    MUTATE=(src/tmo/policies/policy.py src/tmo/policies/distributions.py src/tmo/policies/sb3.py
            src/tmo/wrappers.py)
    TESTS=(tests/test_policies.py tests/test_policy_batches.py tests/test_steered_predict.py
           tests/test_overlay_mask.py tests/test_overlay_mask_known.py) ;;
  console)  # what a request must be before the session sees it
    MUTATE=(src/tmo/console/guard.py src/tmo/console/limits.py)
    TESTS=(tests/test_console_guard.py tests/test_console_limits.py) ;;
  typos)  # from a person's sentence to tokens: contractions, fillers, which typos are which word
    MUTATE=(src/tmo/language/normalize.py)
    TESTS=(tests/test_typos.py) ;;
  stats)  # the report's statistics over trainings
    MUTATE=(src/tmo/experiments/stats.py)
    TESTS=(tests/test_stats.py tests/test_stats_known.py) ;;
  *) echo "unknown package $PACKAGE: core, stack, session, session-task, policies, console, typos or stats" >&2; exit 2 ;;
esac

SCRATCH="${MUTATION_DIR:-/tmp/tmo-mutation}/$PACKAGE"
MUTMUT="$ROOT/.venv/bin/mutmut"
export PATH="$ROOT/.venv/bin:$PATH" OMP_NUM_THREADS=1 HYPOTHESIS_PROFILE=mutation

if [[ "$ACTION" == "run" ]]; then
  # a fresh copy of the code and tests, and a fresh start: every score is of one whole run
  rm -rf "$SCRATCH" && mkdir -p "$SCRATCH"
  cp -r "$ROOT/src" "$ROOT/tests" "$ROOT/docs" "$SCRATCH/"
  find "$SCRATCH" -name __pycache__ -prune -exec rm -rf {} +
  {
    sed '/^\[tool\.mutmut\]/,/^\[/{/^\[tool\.mutmut\]/d;/^\[/!d}' "$ROOT/pyproject.toml"
    echo
    echo "[tool.mutmut]"
    echo 'source_paths = ["src"]'
    printf 'only_mutate = [%s]\n' "$(printf '"%s", ' "${MUTATE[@]}" | sed 's/, $//')"
    printf 'pytest_add_cli_args_test_selection = [%s]\n' "$(printf '"%s", ' "${TESTS[@]}" | sed 's/, $//')"
    echo 'pytest_add_cli_args = ["-p", "no:cacheprovider", "-q", "-x"]'
    echo 'also_copy = ["docs"]'
  } > "$SCRATCH/pyproject.toml"
  cd "$SCRATCH"
  nice -n 10 "$MUTMUT" run --max-children "${MUTATION_CHILDREN:-1}" > run.log 2>&1 || true
  tail -c 300 run.log | tr '\r' '\n' | tail -2
  "$MUTMUT" results --all true > results.txt || true
  echo "$PACKAGE: $(grep -c ': killed' results.txt || true) killed of $(grep -c ': ' results.txt || true);" \
    "not killed:"
  grep -v ': killed' results.txt || true
elif [[ "$ACTION" == "results" ]]; then
  cd "$SCRATCH" && "$MUTMUT" results --all true
elif [[ "$ACTION" == "show" ]]; then
  cd "$SCRATCH" && "$MUTMUT" show "${3:?name a mutant}"
fi
