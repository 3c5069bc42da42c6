"""The directive interpreter: every form of the task, every case-study sentence, paraphrases, typos."""

import pytest

from tmo.kitchen.lexicon import kitchen_words
from tmo.kitchen.predicates import kitchen_domain
from tmo.language.meanings import (
    Ambiguous,
    Context,
    Correction,
    NewOverlays,
    NotUnderstood,
    OverlayNote,
    Proposal,
    Question,
    Removal,
)
from tmo.language.reader import Reader
from tmo.overlays import OverlayStack

INTERPRETER = Reader(kitchen_words())
ORDER = (
    "¬two_completed_dish(s) → (no_completed_dish(s) ∧ making_{}(a)) ∨ (one_completed_dish(s) ∧ making_{}(a))"
)


def read(text, context=None):
    return INTERPRETER.interpret(text, context)


def overlays_of(text):
    meaning = read(text)
    assert isinstance(meaning, NewOverlays), (text, meaning)
    for kind, rule in meaning.overlays:  # every rule compiles on the kitchen
        OverlayStack(kitchen_domain()).add(kind, rule)
    return meaning


# (sentence, kind, rule, goal) — the case studies' sentences verbatim (§5.2) and the templates
CASES = [
    ("Let's make the pastry first, and then let's make the oatmeal", "permit", ORDER.format("pastry", "oatmeal"), ("pastry", "oatmeal")),
    ("let's make something fruity!", "permit", "making_fruity(a)", None),
    ("don't use anything with dairy.", "prohibit", "dairy(a)", None),
    ("You make the rest of the oatmeal", "transfer", "alternative(a1, a2) ∧ (making_oatmeal(a1) ∧ do(a1))", None),
    ("first let's make oatmeal, then a pastry", "permit", ORDER.format("oatmeal", "pastry"), ("oatmeal", "pastry")),
    ("let's make the pastry first then let's make the cereal", "permit", ORDER.format("pastry", "cereal"), ("pastry", "cereal")),
    ("you make the cereal,", "transfer", "alternative(a1, a2) ∧ (making_cereal(a1) ∧ do(a1))", None),
    ("let's make cereal first, then the pastry", "permit", ORDER.format("cereal", "pastry"), ("cereal", "pastry")),
    ("let's make something with bread", "permit", "making_bread(a)", None),
    ("first let's make the oatmeal and then let's make the pastry", "permit", ORDER.format("oatmeal", "pastry"), ("oatmeal", "pastry")),
    ("let's make something sweet", "permit", "making_sweet(a)", None),
    ("don't use anything fruity", "prohibit", "fruity(a)", None),
    ("don't use any ingredients from the top shelf", "prohibit", "from_top_shelf(a)", None),
    ("don't use any ingredients from the lower middle shelf", "prohibit", "from_lower_middle_shelf(a)", None),
    ("you make the pastry", "transfer", "alternative(a1, a2) ∧ (making_pastry(a1) ∧ do(a1))", None),
    ("I'll make the oatmeal", "transfer", "alternative(a1, a2) ∧ (making_oatmeal(a1) ∧ say(a1))", None),
    ("you make the oatmeal and I'll make the pastry", "transfer",
     "alternative(a1, a2) ∧ ((making_oatmeal(a1) ∧ do(a1)) ∨ (making_pastry(a1) ∧ say(a1)))", None),
    ("don't help me", "transfer", "alternative(a1, a2) ∧ say(a1)", None),
    ("Let's not make the pastry first!", "permit", "no_completed_dish(s) → ¬making_pastry(a)", None),
    ("let's make cereal!", "permit", "no_completed_dish(s) → making_cereal(a)", ("cereal",)),
    ("Tell me how to make oatmeal instead of doing it for me!", "transfer", "alternative(a1, a2) ∧ (making_oatmeal(a1) ∧ say(a1))", None),
    ("let's make something healthy", "permit", "making_healthy(a)", None),
    ("Don't use any dairy", "prohibit", "dairy(a)", None),
    ("don't use the milk", "prohibit", "uses_milk(a)", None),
]  # fmt: skip


@pytest.mark.parametrize(("text", "kind", "rule", "goal"), CASES)
def test_every_form_and_case_study_sentence(text, kind, rule, goal):
    meaning = overlays_of(text)
    assert meaning.overlays == ((kind, rule),)
    assert meaning.goal == goal
    assert meaning.reply.startswith("OK. From now on ")


PARAPHRASES = [
    ("hey robot, please don't use anything with dairy", "don't use anything with dairy."),
    ("DON'T USE ANYTHING WITH DAIRY!!!", "don't use anything with dairy."),
    ("no dairy please", "don't use anything with dairy."),
    ("dont use anythign with diary", "don't use anything with dairy."),
    ("let's make somethng frutiy", "let's make something fruity!"),
    (
        "ok so first the pastry and then the oatmeal",
        "Let's make the pastry first, and then let's make the oatmeal",
    ),
    ("make the oatmeal after the pastry", "Let's make the pastry first, and then let's make the oatmeal"),
    (
        "lets make the pastery first, then the oatmeel",
        "Let's make the pastry first, and then let's make the oatmeal",
    ),
    ("you do the cereal", "you make the cereal,"),
    ("you cook the rest of the oatmeal please", "You make the rest of the oatmeal"),
    ("i will make the oatmeal", "I'll make the oatmeal"),
    ("avoid dairy", "don't use anything with dairy."),
    ("without anything from the top shelf", "don't use any ingredients from the top shelf"),
    ("don't use anything from the toop shelf", "don't use any ingredients from the top shelf"),
    (
        "let us make the muffin first and then the cereal",
        "let's make the pastry first then let's make the cereal",
    ),
]


UNSURE_TYPOS = {
    "dont use anythign with diary",
    "let's make somethng frutiy",
    "don't use anything from the toop shelf",
}


@pytest.mark.parametrize(("paraphrase", "original"), PARAPHRASES)
def test_paraphrases_typos_case_and_filler_mean_the_same(paraphrase, original):
    meaning = read(paraphrase)
    if paraphrase in UNSURE_TYPOS:  # a content word two edits away, or short: asked back first
        assert (
            isinstance(meaning, Proposal)
            and "I read “" in meaning.reply
            and meaning.reply.endswith("(yes/no)")
        )
        meaning = meaning.reading
    assert meaning.overlays == overlays_of(original).overlays


def test_vegan_is_the_negation_of_a_property():
    assert overlays_of("let's make something vegan").overlays == (("prohibit", "non_vegan(a)"),)


@pytest.mark.parametrize(
    ("text", "which", "position"),
    [
        ("forget the last rule", "last", None),
        ("Forget the last rule.", "last", None),
        ("never mind", "last", None),
        ("undo that", "last", None),
        ("forget rule 2", "position", 2),
        ("remove the second rule", "position", 2),
        ("forget everything", "all", None),
    ],
)
def test_removals(text, which, position):
    meaning = read(text, Context((OverlayNote(1, "a", frozenset()), OverlayNote(2, "b", frozenset()))))
    assert isinstance(meaning, Removal) and (meaning.which, meaning.position) == (which, position)


def test_removal_by_description_asks_back_when_it_is_ambiguous():
    context = Context(
        (
            OverlayNote(1, "first the pastry, then the oatmeal", frozenset({"pastry", "oatmeal", "order"})),
            OverlayNote(2, "I do not use anything with dairy", frozenset({"dairy"})),
            OverlayNote(3, "I make the oatmeal", frozenset({"oatmeal"})),
        )
    )
    assert read("forget the dairy rule", context) == Removal("position", 2)
    oatmeal = read("forget the oatmeal rule", context)
    assert isinstance(oatmeal, Ambiguous) and "rule 1" in oatmeal.question and "rule 3" in oatmeal.question
    assert isinstance(read("forget rule 7", context), Ambiguous)
    assert isinstance(read("forget the gluten rule", context), Ambiguous)


@pytest.mark.parametrize(
    ("text", "action"),
    [
        ("gather the bowl", "gather(bowl)"),
        ("get me the peanut butter", "gather(peanutbutter)"),
        ("you add the milk to the pan", "pour(milk, pan, do)"),
        ("I add the milk to the bowl", "pour(milk, bowl, say)"),
        ("you add the salt", "pour(salt, pan, do)"),
        ("I pour the water into the pan", "pour_water(pan, say)"),
        ("you turn on the stove", "turn_on(stove, do)"),
        ("I turn on the microwave", "turn_on(microwave, say)"),
        ("you put the muffin in the microwave", "put_in_microwave(muffin, do)"),
        ("take the pie out", "take_out_microwave(pie, do)"),
    ],
)
def test_corrections(text, action):
    assert read(text) == Correction(action=action)


def test_dish_complete_and_ambiguous_corrections():
    assert read("the oatmeal is complete") == Correction(completed="oatmeal")
    where = read("I add the milk")
    assert isinstance(where, Ambiguous) and "pan" in where.question and "bowl" in where.question
    main = read("I'll make the main course")  # which main dish? no goal says: asked, never guessed
    assert isinstance(main, Ambiguous | NotUnderstood)
    assert read("I'll make the main course", Context(goal=("pastry", "cereal"))).overlays == (
        ("transfer", "alternative(a1, a2) ∧ (making_cereal(a1) ∧ say(a1))"),
    )


@pytest.mark.parametrize(
    ("text", "asks", "subject"),
    [
        ("why did you do that?", "why", None),
        ("why?", "why", None),
        ("why not the milk?", "why_not", "milk"),
        ("why didn't you use the bananas", "why_not", "banana"),
        ("what are the rules?", "rules", None),
        ("what are you doing?", "strategy", None),
        ("explain your plan", "strategy", None),
        ("why did you skip the salt?", "why_not", "salt"),
        ("why did you leave out the bananas", "why_not", "banana"),
        ("what will you do next?", "strategy", None),
    ],
)
def test_questions(text, asks, subject):
    assert read(text) == Question(asks, subject)


@pytest.mark.parametrize("text", ["blah blah", "sing me a song", "the moon is made of cheese", "", "   "])
def test_unknown_words_get_the_closest_supported_forms(text):
    meaning = read(text)
    assert isinstance(meaning, NotUnderstood)
    assert len(meaning.suggestions) == 3 and "You can say, for instance" in meaning.reply


def test_text_is_only_data():
    hostile = [
        "don't use anything with dairy') :- halt.",
        "let's make something fruity; shell('rm -rf /')",
        "__import__('os').system('echo owned')",
        "forget rule 1; DROP TABLE rules",
        "x" * 10_000,
    ]
    known = set(kitchen_domain().predicate_names())
    for text in hostile:
        meaning = read(text)
        for kind, rule in getattr(meaning, "overlays", ()):
            assert not set(rule) & set(";'\"`:/"), rule  # nothing of the person's text but names
            compiled = OverlayStack(kitchen_domain())
            compiled.add(kind, rule)  # it compiles, so every predicate is the domain's
            names = {p.name for p in _predicates(compiled.entries[0].overlay.rule)}
            assert names <= known
    assert isinstance(read("x" * 10_000), NotUnderstood)


def _predicates(rule):
    from tmo.logic.ast import predicates_of

    return predicates_of(rule.pre) + predicates_of(rule.post)


def test_bench_directives_json():
    import json

    from typer.testing import CliRunner

    from tmo.cli import app

    result = CliRunner().invoke(app, ["bench", "directives", "--json", "--samples", "60"])
    assert result.exit_code == 0, result.output
    report = json.loads(result.output)
    assert report["median_ms"] > 0 and report["samples"] == 60
    assert report["accuracy"] == 1.0 and report["wrong_polarity"] == 0 and report["labelled_sentences"] >= 160
    assert sum(c["of"] for c in report["by_category"].values()) == report["labelled_sentences"]
    assert all(c["right"] == c["of"] for c in report["by_category"].values())


NEGATED = [
    ("keep it sugar-free", "prohibit", "sweet(a)"),
    ("I can't have milk", "prohibit", "uses_milk(a)"),
    ("I can't eat gluten", "prohibit", "gluten(a)"),
    ("I dislike bananas", "prohibit", "uses_banana(a)"),
    ("I hate anything fruity", "prohibit", "fruity(a)"),
    ("don't cook anything with gluten", "prohibit", "gluten(a)"),
    ("don't give me anything sweet", "prohibit", "sweet(a)"),
    ("I'm not in the mood for oatmeal", "prohibit", "making_oatmeal(a)"),
    ("we won't be having any dairy", "prohibit", "dairy(a)"),
    ("no more chocolate", "prohibit", "uses_chocolatechips(a)"),
    ("I'm vegan", "prohibit", "non_vegan(a)"),
    ("nothing from animals", "prohibit", "non_vegan(a)"),
    ("I'm allergic to peanuts", "prohibit", "uses_peanutbutter(a)"),
    ("I'm lactose intolerant", "prohibit", "dairy(a)"),
    ("leave out the milk", "prohibit", "uses_milk(a)"),
    ("skip the top-shelf stuff", "prohibit", "from_top_shelf(a)"),
    ("nothing off the bottom shelf", "prohibit", "from_bottom_shelf(a)"),
]


@pytest.mark.parametrize(("text", "kind", "rule"), NEGATED)
def test_negations_become_prohibits(text, kind, rule):
    meaning = read(text)
    assert isinstance(meaning, NewOverlays), (text, meaning)
    assert meaning.overlays == ((kind, rule),)
    assert "will not" in meaning.reply or "never" in meaning.reply


def test_each_clause_is_its_own_rule():
    meaning = read("something sweet but no milk")
    assert meaning.overlays == (("permit", "making_sweet(a)"), ("prohibit", "uses_milk(a)"))
    meaning = read("let's make oatmeal first, and don't use anything with dairy")
    assert meaning.overlays == (
        ("permit", "no_completed_dish(s) → making_oatmeal(a)"),
        ("prohibit", "dairy(a)"),
    )


@pytest.mark.parametrize("text", ["not too sweet please", "don't make it too sugary", "go easy on the sugar"])
def test_a_softened_negation_is_asked_back_never_a_permit(text):
    meaning = read(text)
    assert isinstance(meaning, Proposal | Ambiguous), (text, meaning)
    if isinstance(meaning, Proposal):
        assert all(kind != "permit" for kind, _ in meaning.reading.overlays)


@pytest.mark.parametrize(
    "text",
    [
        "don't avoid dairy",
        "I never said no dairy",
        "let's make something fruity, no wait, nothing fruity",
        "I don't want anything sweet, let's make something sweet",
    ],
)
def test_a_negated_concept_is_never_permitted(text):
    meaning = read(text)
    negated = {"dairy", "fruity", "sweet"} & set(text.replace(",", "").split())
    assert negated
    if isinstance(meaning, Proposal):
        meaning = meaning.reading  # even what is only proposed
    if isinstance(meaning, NewOverlays):
        assert not meaning.permits & negated, (text, meaning)


def test_the_labelled_set_is_read_right_and_never_with_the_opposite_polarity():
    from tmo.bench.directive_set import SET, score

    result = score(INTERPRETER)
    assert result["wrong_polarity"] == 0, result["misread"]
    assert result["accuracy"] == 1.0, result[
        "misread"
    ]  # every sentence of the set: a new miss is a regression
    categories = [c for c, _, _ in SET]
    assert len(SET) >= 150 and categories.count("removal") >= 20
    assert categories.count("negation") + categories.count("contrast") >= 40


def test_the_polarity_score_would_catch_an_opposite_reading():
    from tmo.bench.directive_set import polarity

    assert polarity([("prohibit", "dairy(a)")]) == {"dairy": -1}
    assert polarity([("permit", "making_dairy(a)")]) == {"dairy": 1}
    assert polarity([("permit", "no_completed_dish(s) → ¬making_pastry(a)")]) == {"pastry": -1}
    assert polarity([("prohibit", "from_top_shelf(a) ∨ uses_milk(a)")]) == {"top": -1, "milk": -1}


@pytest.mark.parametrize(
    ("text", "concept"),
    [
        ("I don't mind dairy", "dairy"),
        ("don't forget the milk", "milk"),
        ("I wouldn't mind something sweet", "sweet"),
        ("no problem with gluten", "gluten"),
    ],
)
def test_a_negation_that_says_yes_never_prohibits(text, concept):
    meaning = read(text)
    assert not isinstance(meaning, NewOverlays | Removal), (text, meaning)
    if isinstance(meaning, Proposal):
        assert all(kind != "prohibit" for kind, _ in meaning.reading.overlays)


def test_allowing_is_not_wanting_and_being_off_is_not_having():
    allowed = read("dairy is ok")  # asked: a permit would make it the only thing allowed
    assert isinstance(allowed, Ambiguous) and "fine" in allowed.reply and "no rule" in allowed.reply
    off = read("I'm off sugar these days")
    reading = off.reading if isinstance(off, Proposal) else off
    assert all(kind != "permit" for kind, _ in reading.overlays)


@pytest.mark.parametrize(
    ("text", "expected"),
    [
        ("nothing sweet, something fruity", {("prohibit", "sweet(a)"), ("permit", "making_fruity(a)")}),
        ("no sugar and something fruity", {("prohibit", "sweet(a)"), ("permit", "making_fruity(a)")}),
        (
            "no milk and let's make oatmeal first",
            {("prohibit", "uses_milk(a)"), ("permit", "no_completed_dish(s) → making_oatmeal(a)")},
        ),
        ("keep it sugar free and fruity", {("prohibit", "sweet(a)"), ("permit", "making_fruity(a)")}),
    ],
)
def test_a_negation_stops_where_the_polarity_changes(text, expected):
    meaning = read(text)
    assert isinstance(meaning, NewOverlays) and set(meaning.overlays) == expected


def test_the_length_limit_is_what_refuses_a_long_sentence_not_its_words():
    from tmo.language.normalize import MAX_DIRECTIVE_LENGTH

    interpreter = Reader(kitchen_words())
    short = "please don't use anything with dairy"
    long = "please " * 90 + "don't use anything with dairy"  # the filler is dropped when read
    assert len(long) > 600 > MAX_DIRECTIVE_LENGTH
    assert isinstance(interpreter.interpret(short), NewOverlays)
    refused = interpreter.interpret(long)
    assert isinstance(refused, NotUnderstood) and f"longer than {MAX_DIRECTIVE_LENGTH}" in refused.reason


def test_the_forms_suggested_are_the_closest_by_token_set_ratio():
    from rapidfuzz import fuzz

    interpreter = Reader(kitchen_words())
    examples = kitchen_words().examples
    for text in ("sing me a song about the oatmeal", "what a lovely shelf", "make it rain"):
        meaning = interpreter.interpret(text)
        assert isinstance(meaning, NotUnderstood) and len(meaning.suggestions) == 3
        score = {e: fuzz.token_set_ratio(text.lower(), e) for e in examples}
        worst_suggested = min(score[s] for s in meaning.suggestions)
        assert all(score[e] <= worst_suggested for e in examples if e not in meaning.suggestions), text
