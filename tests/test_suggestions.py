"""Rules the robot proposes from the person's corrections: the suggester over a domain's
predicates, and the session that asks in words, applies a yes like a spoken rule and keeps a no."""

import pytest

from test_session import MEAL, model_dir  # noqa: F401 - the module's trained model
from tmo.kitchen.task import kitchen_session
from tmo.learning import checkpoint
from tmo.suggestions import Suggester

from garden import garden_domain, garden_state

DOMAIN = garden_domain()
ix = DOMAIN.index
DRY, RAIN = garden_state(raining=0.0), garden_state(raining=1.0)


def test_a_property_the_rejected_actions_share_becomes_a_prohibit():
    s = Suggester(DOMAIN)
    s.accepted(DRY, ix("prune(fern, robot)"))
    s.correction(DRY, ix("water(rose, robot)"), ix("prune(rose, robot)"))
    assert s.best() is None  # one correction is not evidence enough
    s.correction(DRY, ix("water(fern, robot)"), ix("wait"))  # not a thirsty plant: watering it is
    best = s.best()
    assert best.spec == "prohibit: watering(a)" and best.explains == 2 and best.changes == 0


def test_an_accepted_action_it_would_change_keeps_it_unproposed_or_conditioned():
    s = Suggester(DOMAIN)
    s.accepted(DRY, ix("water(fern, robot)"))  # watering was fine when dry ...
    s.correction(RAIN, ix("water(rose, robot)"), ix("wait"))  # ... not in the rain
    s.correction(RAIN, ix("water(fern, robot)"), ix("charge"))
    unconditioned = next(c for c in s.candidates() if c.spec == "prohibit: watering(a)")
    assert unconditioned.changes == 1
    assert s.best().spec == "prohibit: raining(s) → watering(a)"


def test_the_wanted_twin_becomes_a_transfer_and_a_shared_wanted_property_a_permit():
    s = Suggester(DOMAIN)
    s.correction(DRY, ix("water(rose, robot)"), ix("water(rose, person)"))
    s.correction(DRY, ix("prune(rose, robot)"), ix("prune(rose, person)"))
    s.accepted(DRY, ix("water(fern, robot)"))
    best = s.best()
    assert best.kind == "transfer" and best.rule == "same_task(a1, a2) ∧ by_person(a1) ∧ flower(a1)"
    t = Suggester(DOMAIN)
    t.correction(DRY, ix("wait"), ix("water(tomato, robot)"))
    t.correction(DRY, ix("charge"), ix("prune(tomato, robot)"))
    assert t.best() is None  # nothing with the property has been let stand yet: "only" is unproven
    t.accepted(DRY, ix("water(tomato, robot)"))
    t.accepted(DRY, ix("prune(tomato, robot)"))
    assert t.best().spec == "permit: by_robot(a)"  # the broadest permit: it forbids the least
    t.accepted(DRY, ix("prune(tomato, person)"))  # the person's own work on a tomato was fine
    assert t.best().spec == "permit: edible(a)"


def test_evidence_from_one_situation_gives_a_rule_for_that_situation():
    s = Suggester(DOMAIN)
    s.accepted(RAIN, ix("prune(fern, robot)"))
    s.correction(RAIN, ix("water(rose, robot)"), ix("wait"))
    s.correction(RAIN, ix("water(fern, robot)"), ix("charge"))
    # only in the rain so far: nothing says whether watering is wrong when it is dry
    assert s.best().spec == "prohibit: raining(s) → watering(a)"
    t = Suggester(DOMAIN)
    t.correction(RAIN, ix("water(rose, robot)"), ix("wait"))
    t.correction(DRY, ix("water(fern, robot)"), ix("charge"))
    assert t.best().spec == "prohibit: watering(a)"  # both situations: no scope holds in both


def test_a_rule_for_one_situation_leaves_the_opposite_in_another_open():
    s = Suggester(DOMAIN)
    s.correction(RAIN, ix("water(rose, robot)"), ix("water(rose, person)"))
    s.correction(RAIN, ix("prune(rose, robot)"), ix("prune(rose, person)"))
    first = s.best()
    assert first.kind == "transfer" and first.condition == "raining"
    s.settle(first)
    s.correction(DRY, ix("water(rose, person)"), ix("water(rose, robot)"))
    s.correction(DRY, ix("prune(rose, person)"), ix("prune(rose, robot)"))
    in_force = [first.spec]
    second = s.best(in_force)  # the other way round when it is dry: raining and dry never held together
    assert second is not None and second.kind == "transfer" and "by_robot(a1)" in second.rule
    assert second.condition != "raining"
    s.correction(RAIN, ix("water(fern, robot)"), ix("water(fern, person)"))
    s.correction(RAIN, ix("prune(fern, robot)"), ix("prune(fern, person)"))
    again = [c for c in s.candidates(in_force) if c.condition == "raining" and c.kind == "transfer"]
    assert all(c.rule != first.rule for c in again)  # never the rule in force again


def test_nothing_that_repeats_or_contradicts_a_rule_in_force_or_was_refused():
    s = Suggester(DOMAIN)
    s.correction(DRY, ix("water(rose, robot)"), ix("wait"))
    s.correction(DRY, ix("water(fern, robot)"), ix("wait"))
    assert s.best().spec == "prohibit: watering(a)"  # before "permit: waiting(a)", which allows nothing else
    assert s.best(in_force=["prohibit: watering(a)"]).spec != "prohibit: watering(a)"
    assert all("watering" not in c.rule for c in s.candidates(in_force=["permit: watering(a)"]))
    assert s.best(refused={"prohibit: watering(a)"}).spec != "prohibit: watering(a)"
    with pytest.raises(ValueError, match="min_evidence"):
        Suggester(DOMAIN, min_evidence=0)


def test_the_session_asks_in_words_applies_a_yes_and_keeps_a_no(model_dir):  # noqa: F811
    model, _ = checkpoint.load(model_dir)
    session = kitchen_session(model, MEAL, seed=0, suggest=True)
    session.handle("first let's make oatmeal, then a pastry")
    asked = None
    for _ in range(60):
        event = session.handle("step")
        if session.pending is not None:
            asked = event
            break
        if session.finished:
            break
    assert asked is not None, "the simulated person's corrections gave no suggestion"
    question = asked["reply"]
    assert question.startswith("You ") and question.endswith("? (yes/no)")
    assert "twice" in question or " times" in question
    spec = session.pending.spec
    session.handle("no")
    assert spec in session.refused and session.pending is None and len(session.rules()) == 1
    for _ in range(60):  # the next question, if any, is another rule
        session.handle("step")
        if session.pending is not None or session.finished:
            break
    if session.pending is not None:
        assert session.pending.spec != spec
        applied = session.handle("yes")
        assert applied["understood"]["kind"] == "overlay" and len(session.rules()) == 2
        assert session.handle("forget the last rule")["understood"]["rules_removed"]  # revocable


def test_a_suggestion_waits_while_another_question_is_open(model_dir):  # noqa: F811
    model, _ = checkpoint.load(model_dir)
    session = kitchen_session(model, MEAL, seed=0, suggest=True)
    assert session.handle("not too sweet please")["understood"]["kind"] == "proposal"
    asked = session.pending
    for _ in range(40):
        session.handle("step")
        if session.finished:
            break
    assert session.pending is asked  # the question asked back stays the one open


@pytest.mark.parametrize(
    ("rule", "asks", "describes"),
    [
        (
            "no_completed_dish(s) → alternative(a1, a2) ∧ say(a1)",
            "Shall I tell you how to do the steps, rather than do them myself when",
            "I tell you how to do the steps when",
        ),
        (
            "one_completed_dish(s) → alternative(a1, a2) ∧ do(a1) ∧ making_oatmeal(a1)",
            "Shall I do the oatmeal myself, rather than tell you how when",
            "I do the oatmeal myself when",
        ),
    ],
)
def test_a_proposed_transfer_is_asked_in_the_direction_it_moves(rule, asks, describes):
    from tmo.kitchen.lexicon import kitchen_words
    from tmo.kitchen.predicates import kitchen_domain
    from tmo.session.session import suggestion
    from tmo.suggestions import Candidate

    condition = rule.split("(s)")[0]
    part = rule.rsplit("∧ ", 1)[-1].split("(")[0]
    candidate = Candidate("transfer", rule, part, condition, explains=2, changes=0, touched=10)
    asked = suggestion(candidate, kitchen_words(), kitchen_domain())
    assert asks in asked.question and "twice" in asked.question
    assert asked.reading.description.startswith(describes)
    assert asked.reading.overlays == (("transfer", rule),)  # a yes applies what was asked
