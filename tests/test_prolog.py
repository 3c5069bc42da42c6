"""The SWI-Prolog backend: the same degrees and distributions as the compiled engine, no injection,
isolation between knowledge bases, threads, and predicates defined in Prolog."""

import gc
import json
import os

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from typer.testing import CliRunner

from tmo import Domain, OverlayStack, RuleSyntaxError, UnknownPredicateError, log_weights_from_q_values
from tmo.cli import app
from tmo.kitchen.lexicon import kitchen_words
from tmo.kitchen.predicates import kitchen_domain
from tmo.language.reader import Reader
from tmo.logic import parse_rule
from tmo.logic.ast import Const, Implies, Not, Pred, Rule, conj, disj
from tmo.logic.grounding import PredicateKind
from tmo.logic.prolog.backend import KnowledgeBase, PrologError, engine

from garden import STATE_FLAGS, garden_domain

GARDEN = garden_domain()
KITCHEN = kitchen_domain()
KB = {"garden": KnowledgeBase(GARDEN), "kitchen": KnowledgeBase(KITCHEN)}


def test_swi_prolog_is_here():
    assert engine().call(engine().functor("atom", 1)("ok"))


def names(domain, kind):
    return sorted(
        n
        for n in domain.predicate_names()
        if domain.predicate(n).kind is kind and domain.predicate(n).name == n
    )


def formulas(domain, relational):
    state = [Pred(n, ("s",)) for n in names(domain, PredicateKind.STATE)]
    action = [
        Pred(n, (v,))
        for n in names(domain, PredicateKind.ACTION)
        for v in (("a1", "a2") if relational else ("a1",))
    ]
    pairs = [
        Pred(n, args)
        for n in names(domain, PredicateKind.RELATION)
        for args in (("a1", "a2"), ("a2", "a1"), ("a1", "a1"))
    ]
    mixed = [Pred(n, ("s", "a1")) for n in names(domain, PredicateKind.STATE_ACTION)]
    leaves = st.sampled_from(
        state + action + mixed + (pairs if relational else [p for p in pairs if p.args == ("a1", "a1")])
    )

    def grow(children):
        return st.one_of(
            st.builds(Not, children),
            st.lists(children, min_size=2, max_size=3).map(lambda xs: conj(*xs)),
            st.lists(children, min_size=2, max_size=3).map(lambda xs: disj(*xs)),
            st.builds(Implies, children, children),
        )

    post = st.recursive(st.one_of(leaves, st.builds(Const, st.booleans())), grow, max_leaves=5)
    if relational:
        post = st.tuples(st.sampled_from([p for p in pairs if "a2" in p.args]), post).map(
            lambda t: conj(t[0], t[1])
        )
    pre = st.none() | st.recursive(st.sampled_from(state), grow, max_leaves=3)
    return st.builds(Rule, post=post, pre=pre)


degree = st.one_of(st.sampled_from([0.0, 1.0]), st.floats(0, 1))
garden_states = st.fixed_dictionaries(
    {f: degree for f in STATE_FLAGS}, optional={"done": st.sets(st.integers(0, 13), max_size=3)}
)


def kitchen_states():
    from tmo.kitchen import KitchenEnv

    env = KitchenEnv(goal_conditioned=True)
    obs, _ = env.reset(seed=0, options={"meal": 7})
    states = [obs]
    for step in range(30):
        obs, *_ = env.step(env.person.valid_next(env.done)[0] if step % 3 else 5)
        states.append(obs)
    return st.sampled_from(states)


def assert_same(domain, kb, rule, state):
    compiled, prolog = domain.compile(rule), kb.compile(rule)
    assert prolog.pre(state) == pytest.approx(compiled.pre(state), abs=1e-12)
    np.testing.assert_allclose(prolog.post(state), compiled.post(state), atol=1e-12)


@settings(max_examples=60)
@given(st.booleans().flatmap(lambda r: formulas(GARDEN, r)), garden_states)
def test_both_backends_agree_on_the_garden(rule, state):
    assert_same(GARDEN, KB["garden"], rule, state)


@settings(max_examples=25)
@given(st.booleans().flatmap(lambda r: formulas(KITCHEN, r)), kitchen_states())
def test_both_backends_agree_on_the_kitchen(rule, state):
    assert_same(KITCHEN, KB["kitchen"], rule, state)


stack_specs = st.lists(
    st.sampled_from(
        [
            ("permit", "raining(s) -> watering(a) | waiting(a)"),
            ("permit", "thirsty(a) | charging(a)"),
            ("prohibit", "evening(s) -> pruning(a) & by_robot(a)"),
            ("prohibit", "done(s, a)"),
            ("transfer", "same_task(a1, a2) & by_person(a1) & raining(s)"),
            ("transfer", "evening(s) -> same_task(a1, a2) & thirsty(a1)"),
        ]
    ),
    max_size=4,
)


@settings(max_examples=40)
@given(
    stack_specs,
    garden_states,
    st.lists(st.floats(-5, 5), min_size=14, max_size=14),
    st.sampled_from(["move", "copy"]),
)
def test_both_backends_shape_the_same_distribution(specs, state, q, mode):
    compiled, prolog = (
        OverlayStack(GARDEN, transfer_mode=mode),
        OverlayStack(GARDEN, transfer_mode=mode, backend=KB["garden"]),
    )
    for kind, rule in specs:
        compiled.add(kind, rule)
        prolog.add(kind, rule)
    weights = log_weights_from_q_values(np.array(q))
    a, b = compiled.apply(state, weights), prolog.apply(state, weights)
    np.testing.assert_allclose(b.probs, a.probs, atol=1e-12)
    assert a.active == b.active and a.dropped == b.dropped


HOSTILE = [
    "halt",
    "halt.",
    "p(s) :- halt",
    "shell('rm -rf /tmp/x')",
    "watering(a) ) ; halt ; (",
    "watering(a) & 'quoted'(a)",
    'watering(a) & "string"',
    "(((watering(a)",
    "watering(a). halt.",
    "X = 1, halt",
]


@pytest.mark.parametrize("text", HOSTILE)
def test_hostile_rule_text_is_rejected_and_prolog_still_answers(text):
    with pytest.raises((RuleSyntaxError, UnknownPredicateError)):
        KB["garden"].compile(parse_rule(text))
    assert KB["garden"].compile(parse_rule("raining(s) -> watering(a)")).pre({"raining": 1.0}) == 1.0


def test_predicates_named_like_prolog_builtins_are_only_data():
    domain = Domain("sly", ["go", "stay"])
    domain.add_action_predicate("halt", ["go"])
    domain.add_action_predicate("shell", ["stay"])
    domain.add_state_predicate("abort", lambda s: s)
    kb = KnowledgeBase(domain)
    rule = kb.compile(parse_rule("abort(s) -> halt(a) | ~shell(a)"))
    assert rule.pre(1.0) == 1.0 and rule.post(1.0).tolist() == [1.0, 0.0]
    assert engine().call(engine().functor("atom", 1)("still_here"))


def test_hostile_directives_never_reach_prolog_as_text():
    from tmo.language.meanings import NewOverlays

    interpreter = Reader(kitchen_words())
    stack = OverlayStack(KITCHEN, backend=KB["kitchen"])
    for text in [
        "don't use anything with dairy') :- halt.",
        "let's make something fruity'), shell('ls",
        "forget rule 1; halt.",
    ]:
        meaning = interpreter.interpret(text)
        for kind, rule in getattr(meaning, "overlays", ()) if isinstance(meaning, NewOverlays) else ():
            stack.add(kind, rule)
    assert stack.apply(np.zeros(83), np.zeros(79)).probs.sum() == pytest.approx(1.0)


def test_knowledge_bases_never_see_each_others_facts(tmp_path):
    first, second = KnowledgeBase(GARDEN), KnowledgeBase(GARDEN)
    rule = parse_rule("raining(s) -> watering(a)")
    one, two = first.compile(rule), second.compile(rule)
    one.kb.sync({"raining": 1.0})
    two.kb.sync({"raining": 0.0})
    assert one.pre({"raining": 1.0}) == 1.0 and two.pre({"raining": 0.0}) == 0.0
    clauses = tmp_path / "wet.pl"
    clauses.write_text("holds(wet, [s], 1.0) :- holds(raining, [s], D), D > 0.5.\n")
    first.consult(clauses)
    first.declared["wet"] = PredicateKind.STATE
    assert first.compile(parse_rule("wet(s) -> watering(a)")).pre({"raining": 1.0}) == 1.0
    with pytest.raises(UnknownPredicateError):
        second.compile(parse_rule("wet(s) -> watering(a)"))


def test_predicates_defined_in_prolog_by_the_user(tmp_path):
    clauses = tmp_path / "rules.pl"
    clauses.write_text(
        "holds(gloomy, [s], D) :- holds(raining, [s], R), holds(evening, [s], E), D is R * E.\n"
        "holds(delicate, [A], 1.0) :- holds(flower, [A], _).\n"
    )
    kb = KnowledgeBase(
        GARDEN, clauses, declare={"gloomy": PredicateKind.STATE, "delicate": PredicateKind.ACTION}
    )
    rule = kb.compile(parse_rule("gloomy(s) -> delicate(a) & watering(a)"))
    assert rule.pre({"raining": 0.5, "evening": 0.5}) == pytest.approx(0.25)
    assert [GARDEN.actions[i] for i in np.flatnonzero(rule.post(None))] == [
        GARDEN.actions[GARDEN.index("water(rose, robot)")],
        GARDEN.actions[GARDEN.index("water(rose, person)")],
    ]


THREADS = """
import sys, threading
sys.path.insert(0, {tests!r})
from garden import garden_domain
from tmo.logic import parse_rule
from tmo.logic.prolog.backend import KnowledgeBase, PrologError, engine

errors = []
engine()  # SWI-Prolog starts in the main thread

def work(value):
    try:
        rule = KnowledgeBase(garden_domain()).compile(parse_rule("raining(s) & evening(s) -> watering(a)"))
        for _ in range(50):
            got = rule.pre({{"raining": value, "evening": 1.0}})
            assert abs(got - value) < 1e-12, (got, value)
    except Exception as error:
        errors.append(repr(error))

threads = [threading.Thread(target=work, args=(v,)) for v in (0.1, 0.4, 0.7, 1.0)]
for t in threads:
    t.start()
for t in threads:
    t.join()
print("errors:", errors)
"""

LATE = """
import threading
from tmo.logic.prolog.backend import PrologError, engine
out = []
def work():
    try:
        engine()
    except PrologError as error:
        out.append(str(error))
t = threading.Thread(target=work); t.start(); t.join()
print(out)
"""


def test_concurrent_use_from_threads_is_serialized_and_correct():
    # In a process of its own: SWI-Prolog keeps the threads' engines to the end, and complains
    # about them when the process exits.
    import subprocess
    import sys
    from pathlib import Path

    code = THREADS.format(tests=str(Path(__file__).parent))
    result = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120)
    assert result.returncode == 0, result.stderr
    assert "errors: []" in result.stdout
    late = subprocess.run([sys.executable, "-c", LATE], capture_output=True, text=True, timeout=120)
    assert "must be started from the main thread" in late.stdout


def test_backend_option_on_the_commands(tmp_path):
    runner = CliRunner()
    result = runner.invoke(
        app, ["bench", "overlays", "--backend", "prolog", "--json", "--decisions", "100", "--batch", "20"]
    )
    assert result.exit_code == 0, result.output
    report = json.loads(result.output)
    assert report["backend"] == "prolog" and report["median_us_per_decision"] > 0
    assert runner.invoke(app, ["demo", "--backend", "prolog"]).exit_code == 0
    assert runner.invoke(app, ["demo", "--backend", "lisp"]).exit_code == 2
    model = tmp_path / "m"
    assert (
        runner.invoke(app, ["train", "--meals", "2", "--episodes", "4", "--out", str(model)]).exit_code == 0
    )
    compiled = runner.invoke(
        app, ["evaluate", "--model", str(model), "--agent", "overlay", "--meals", "3", "--json"]
    )
    prolog = runner.invoke(
        app,
        [
            "evaluate",
            "--model",
            str(model),
            "--agent",
            "overlay",
            "--meals",
            "3",
            "--json",
            "--backend",
            "prolog",
        ],
    )
    assert prolog.exit_code == 0, prolog.output
    assert json.loads(prolog.output) == json.loads(compiled.output)
    script = tmp_path / "s.txt"
    script.write_text("don't use anything with dairy\nrun 5\n")
    out = {}
    for backend in ("compiled", "prolog"):
        path = tmp_path / f"{backend}.json"
        result = runner.invoke(
            app,
            [
                "session",
                "--model",
                str(model),
                "--script",
                str(script),
                "--out",
                str(path),
                "--backend",
                backend,
            ],
        )
        assert result.exit_code == 0, result.output
        out[backend] = json.loads(path.read_text())
    assert out["compiled"] == out["prolog"]


def test_both_backends_shape_the_same_kitchen_distributions_along_a_meal():
    from tmo.kitchen import KitchenEnv, all_meals
    from tmo.learning.generation import meal_overlays

    rng = np.random.default_rng(4)
    for meal in (all_meals()[0], all_meals()[333], all_meals()[-1]):
        compiled, prolog = OverlayStack(KITCHEN), OverlayStack(KITCHEN, backend=KB["kitchen"])
        for kind, rule in meal_overlays(meal):
            compiled.add(kind, rule)
            prolog.add(kind, rule)
        env = KitchenEnv(goal_conditioned=True)
        obs, info = env.reset(seed=0, options={"meal": meal})
        for _ in range(12):
            mask = info["action_mask"].astype(bool)
            weights = log_weights_from_q_values(rng.normal(size=79), 1.0, mask)
            np.testing.assert_allclose(
                prolog.apply(obs, weights, mask).probs, compiled.apply(obs, weights, mask).probs, atol=1e-12
            )
            obs, _, terminated, _, info = env.step(env.person.valid_next(env.done)[0])
            if terminated:
                break


def _facts_in(module: str) -> int:
    query = f"catch(aggregate_all(count, {module}:fact(_, _, _), N), _, N = 0)"
    return int(next(iter(engine().prolog.query(query)))["N"])


def test_a_closed_or_collected_knowledge_base_gives_back_its_clauses_and_is_never_read():
    kb = KnowledgeBase(KITCHEN)
    assert _facts_in(kb.module) > 100  # the kitchen's action facts
    kb.close()
    assert _facts_in(kb.module) == 0
    garden = KnowledgeBase(GARDEN)  # takes the freed module, with nothing of the old one's in it
    assert garden.module == kb.module and 0 < _facts_in(garden.module) < 100
    rule = garden.compile(parse_rule("raining(s) -> watering(a)"))
    assert rule.pre({"raining": 1.0}) == 1.0
    garden.close()
    reused = KnowledgeBase(GARDEN)
    reused.sync({"raining": 0.0})
    with pytest.raises(PrologError, match="closed"):  # never the facts of the module's next owner
        rule.pre({"raining": 1.0})
    module = reused.module
    del reused  # collected: its facts go before the next query
    gc.collect()
    assert module in engine()._retired
    with engine().frame():
        pass
    assert _facts_in(module) == 0 and module in engine()._free_modules


def _rss_mb() -> float:
    with open("/proc/self/statm") as statm:
        return int(statm.read().split()[1]) * os.sysconf("SC_PAGE_SIZE") / 1e6


def test_console_resets_on_the_prolog_backend_keep_memory_flat():
    from fastapi.testclient import TestClient

    from tmo.console.app import create_app
    from tmo.kitchen.meals import all_meals
    from tmo.kitchen.task import kitchen_session
    from tmo.learning.config import DQNConfig
    from tmo.learning.protocol import new_model

    model, meal = new_model(DQNConfig(goal_conditioned=True, seed=0)), all_meals()[137]
    app = create_app(lambda: kitchen_session(model, meal, seed=0, backend="prolog"))
    client = TestClient(app, base_url="http://127.0.0.1:8765")

    def reset_and_read():
        assert client.post("/api/reset", json={}).status_code == 200
        assert client.post("/api/directive", json={"text": "do not use the milk"}).status_code == 200

    # warm up with the loop measured: allocators and caches (the reader's and the stack's among
    # them) reach their working size — ~19 MB the first time round, flat after ~50
    for _ in range(50):
        reset_and_read()
    gc.collect()
    before = _rss_mb()
    for _ in range(300):
        reset_and_read()
    gc.collect()
    # Before knowledge bases were freed (and terms built in foreign frames, and one worker
    # thread held the one engine) the same loop grew the process by ~270 MB.
    assert _rss_mb() - before < 25


@pytest.mark.parametrize(
    ("broken", "says"),
    [
        ("library", "is not installed or not found"),  # no libswipl where it is looked for
        ("home", "is installed but does not start"),  # the library, but not its resources: SIGABRT
    ],
)
def test_a_missing_or_broken_swi_prolog_gives_one_message_on_every_command(tmp_path, broken, says):
    import subprocess
    import sys

    import pyswip.core

    library = "/nonexistent/libswipl.so" if broken == "library" else pyswip.core._lib._name
    env = {**os.environ, "LIBSWIPL_PATH": library, "SWI_HOME_DIR": str(tmp_path)}
    model = tmp_path / "model"
    runner = CliRunner()
    assert (
        runner.invoke(app, ["train", "--meals", "2", "--episodes", "2", "--out", str(model)]).exit_code == 0
    )
    commands = [
        ["demo"],
        ["evaluate", "--model", str(model), "--meals", "2"],
        ["session", "--model", str(model), "--script", os.devnull],
        ["console", "--model", str(model), "--port", "1"],
        ["bench", "overlays", "--decisions", "10"],
        ["reproduce", "--quick", "--out", str(tmp_path / "r")],
    ]
    for command in commands if broken == "home" else commands[:2]:
        done = subprocess.run(
            [sys.executable, "-c", "from tmo.cli import app; app()", *command, "--backend", "prolog"],
            env=env,
            capture_output=True,
            text=True,
            timeout=300,
        )
        said = " ".join((done.stdout + done.stderr).split())
        assert done.returncode == 2, (command, said)
        assert "needs SWI-Prolog" in said and says in said and "Traceback" not in said, (command, said)
    assert not (tmp_path / "r").exists()


@pytest.mark.parametrize("backend", ["compiled", "prolog"])
def test_deep_or_wide_rules_are_refused_at_the_documented_limits_on_both_backends(backend):
    from tmo.errors import RuleTooLargeError
    from tmo.logic.ast import MAX_DEPTH, MAX_SIZE

    stack = OverlayStack(GARDEN, backend=backend)
    state = {"raining": 0.5}
    deepest = parse_rule("~" * MAX_DEPTH + "raining(s) -> watering(a)")
    widest = parse_rule(" & ".join(["raining(s)"] * (MAX_SIZE - 1)) + " -> watering(a)")
    deep_id, wide_id = stack.add("prohibit", deepest), stack.add("prohibit", widest)
    assert stack.get(deep_id).overlay.compiled.pre(state) == pytest.approx(0.5)
    assert stack.get(wide_id).overlay.compiled.pre(state) == pytest.approx(0.5 ** (MAX_SIZE - 1))
    too_deep_texts = [
        "~" * (MAX_DEPTH + 1) + "raining(s) -> watering(a)",
        "~" * 5000 + "raining(s) -> watering(a)",  # far past Python's own recursion limit
        "(~" * 3000 + "raining(s)" + ")" * 3000 + " -> watering(a)",
    ]
    for text in too_deep_texts:
        with pytest.raises(RuleTooLargeError, match=f"more than {MAX_DEPTH}"):
            stack.add("prohibit", text)
    stack.remove(stack.add("prohibit", "(" * 3000 + "raining(s)" + ")" * 3000))  # brackets alone: no depth
    built = Pred("raining", ("s",))
    for _ in range(5000):  # built in code, never parsed: the same refusal, not a RecursionError
        built = Not(built)
    with pytest.raises(RuleTooLargeError, match=f"more than {MAX_DEPTH}"):
        stack.add("prohibit", Rule(pre=built, post=parse_rule("watering(a)").post))
    with pytest.raises(RuleTooLargeError, match=f"more than the {MAX_SIZE}"):
        stack.add("prohibit", " | ".join(["raining(s)"] * MAX_SIZE) + " -> watering(a)")
    assert len(stack) == 2  # nothing half-added


def test_a_decision_reads_each_state_predicate_once_per_state_on_the_prolog_backend():
    """Every precondition and state-dependent postcondition is a query, and each query needs the
    state's facts: the degrees are computed once per state within a decision (or a batch) and
    reused, not once per query."""
    reads = {"count": 0}

    def night(state):
        reads["count"] += 1
        return state["night"]

    domain = Domain("lamps", ["on(a)", "on(b)", "off(a)", "off(b)", "wait"])
    domain.add_state_predicate("night", night)
    domain.add_action_predicate("switching", lambda a: a.functor in ("on", "off"))
    domain.add_relation_by_key("same_lamp", lambda a: a.args[0] if a.args else "none")
    stack = OverlayStack(domain, backend="prolog")
    stack.add("transfer", "night(s) -> same_lamp(a1, a2) & ~switching(a2)")
    stack.add("permit", "night(s) -> switching(a) | night(s)")
    stack.add("prohibit", "night(s) & night(s) -> ~switching(a) & night(s)")
    compiled = OverlayStack(domain)
    for spec in [(e.kind.value, e.overlay.rule) for e in stack.entries]:
        compiled.add(*spec)
    log_weights = np.log(np.array([0.1, 0.2, 0.3, 0.15, 0.25]))
    for night_now in (1.0, 0.0, 0.5):
        reads["count"] = 0
        shaped = stack.apply({"night": night_now}, log_weights)
        assert reads["count"] == 1  # three preconditions and two state-dependent posts: one read
        np.testing.assert_allclose(shaped.probs, compiled.apply({"night": night_now}, log_weights).probs)
    states = [{"night": v} for v in (1.0, 0.0, 0.5, 1.0)]
    reads["count"] = 0
    batch = stack.apply_batch(states, np.stack([log_weights] * 4))
    assert reads["count"] == 4  # once per state of the batch
    np.testing.assert_allclose(batch.probs, compiled.apply_batch(states, np.stack([log_weights] * 4)).probs)
