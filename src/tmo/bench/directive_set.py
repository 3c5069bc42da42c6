"""A labelled set of everyday directives for the kitchen, and how a reading of them is scored.

Written for the evaluation of issue "Directives that never mean the opposite": sentences of our
own, not the test templates, by category. Each label says what a careful reader does with the
sentence: apply these rules, ask back (proposing these rules, or just asking), remove a rule,
perform a correction, answer a question, or say it was not understood. Removals are read against
CONTEXT: three rules in force.

`score(interpreter)` reads every sentence and returns the accuracy per category and in all, and
`wrong_polarity`: how many applied readings make a concept permitted that the label prohibits, or
prohibited that the label permits — the one failure a directive must never have.
"""

from __future__ import annotations

import re
from collections import defaultdict
from typing import Any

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

ORDER = (
    "¬two_completed_dish(s) → (no_completed_dish(s) ∧ making_{}(a)) ∨ (one_completed_dish(s) ∧ making_{}(a))"
)
CONTEXT = Context(
    (
        OverlayNote(1, "first the pastry, then the oatmeal", frozenset({"pastry", "oatmeal", "order"})),
        OverlayNote(2, "I do not use anything with dairy", frozenset({"dairy"})),
        OverlayNote(3, "I only make something with protein", frozenset({"protein"})),
    ),
    goal=("pastry", "oatmeal"),
)


def P(rule: str) -> tuple[str, str]:
    return ("permit", rule)


def X(rule: str) -> tuple[str, str]:
    return ("prohibit", rule)


def T(rule: str) -> tuple[str, str]:
    return ("transfer", rule)


def apply(*rules):
    return ("apply", rules)


def ask(*rules):
    return ("ask", rules or None)


def remove(which: str, position: int | None = None):
    return ("remove", which, position)


def start(dish: str):
    return P(f"no_completed_dish(s) → making_{dish}(a)")


DO = "alternative(a1, a2) ∧ (making_{}(a1) ∧ do(a1))"
SAY = "alternative(a1, a2) ∧ (making_{}(a1) ∧ say(a1))"

SET: list[tuple[str, str, tuple]] = [
    # -- wishes: what to make -------------------------------------------------------------------
    ("wish", "could we have something sweet today", apply(P("making_sweet(a)"))),
    ("wish", "I feel like something fruity", apply(P("making_fruity(a)"))),
    ("wish", "make me something healthy please", apply(P("making_healthy(a)"))),
    ("wish", "something with protein would be great", apply(P("making_protein(a)"))),
    ("wish", "let's go for something with bread", apply(P("making_bread(a)"))),
    ("wish", "I'd love something sweet and fruity", apply(P("making_sweet(a) ∧ making_fruity(a)"))),
    ("wish", "let's cook something quick", apply(P("making_quick(a)"))),
    ("wish", "something vegan this morning", apply(X("non_vegan(a)"))),
    ("wish", "we want something healthy", apply(P("making_healthy(a)"))),
    ("wish", "how about something fruity", apply(P("making_fruity(a)"))),
    ("wish", "let's have cereal", apply(start("cereal"))),
    ("wish", "I want oatmeal", apply(start("oatmeal"))),
    ("wish", "let's start with the pastry", apply(start("pastry"))),
    ("wish", "cereal first and then the pastry", apply(P(ORDER.format("cereal", "pastry")))),
    ("wish", "let's do the oatmeal and then a muffin", apply(P(ORDER.format("oatmeal", "pastry")))),
    ("wish", "pastry first then oatmeal", apply(P(ORDER.format("pastry", "oatmeal")))),
    ("wish", "first cereal, then pastry", apply(P(ORDER.format("cereal", "pastry")))),
    ("wish", "make the oatmeal after the pastry please", apply(P(ORDER.format("pastry", "oatmeal")))),
    ("wish", "we'll start with the cereal and then make the pastry", apply(P(ORDER.format("cereal", "pastry")))),
    ("wish", "could you prepare the pastry first and the cereal second", apply(P(ORDER.format("pastry", "cereal")))),
    # -- negations: what not to use -------------------------------------------------------------
    ("negation", "no sugar for me", apply(X("sweet(a)"))),
    ("negation", "keep it dairy free", apply(X("dairy(a)"))),
    ("negation", "gluten-free please", apply(X("gluten(a)"))),
    ("negation", "I can't have gluten", apply(X("gluten(a)"))),
    ("negation", "I cannot eat anything sweet", apply(X("sweet(a)"))),
    ("negation", "I really dislike strawberries", apply(X("uses_strawberry(a)"))),
    ("negation", "I hate bananas", apply(X("uses_banana(a)"))),
    ("negation", "please don't give me any chocolate", apply(X("uses_chocolatechips(a)"))),
    ("negation", "don't make anything with milk", apply(X("uses_milk(a)"))),
    ("negation", "don't cook anything fruity", apply(X("fruity(a)"))),
    ("negation", "we won't be having anything sweet", apply(X("sweet(a)"))),
    ("negation", "I'm not in the mood for cereal", apply(X("making_cereal(a)"))),
    ("negation", "no more milk", apply(X("uses_milk(a)"))),
    ("negation", "no more anything with gluten", apply(X("gluten(a)"))),
    ("negation", "without any fruit please", apply(X("fruity(a)"))),
    ("negation", "avoid the peanut butter", apply(X("uses_peanutbutter(a)"))),
    ("negation", "skip the blueberries", apply(X("uses_blueberry(a)"))),
    ("negation", "leave out the salt", apply(X("uses_salt(a)"))),
    ("negation", "nothing salty", apply(X("sodium(a)"))),
    ("negation", "never use milk", apply(X("uses_milk(a)"))),
    ("negation", "never add any sugar", apply(X("sweet(a)"))),
    ("negation", "I never want dairy", apply(X("dairy(a)"))),
    ("negation", "never anything from the top shelf", apply(X("from_top_shelf(a)"))),
    ("negation", "stop using the chocolate chips", apply(X("uses_chocolatechips(a)"))),
    ("negation", "I am vegan", apply(X("non_vegan(a)"))),
    ("negation", "nothing that comes from animals", apply(X("non_vegan(a)"))),
    ("negation", "I'm allergic to nuts", apply(X("uses_peanutbutter(a)"))),
    ("negation", "she is lactose intolerant", apply(X("dairy(a)"))),
    ("negation", "I have a peanut allergy", apply(X("uses_peanutbutter(a)"))),
    ("negation", "don't use anything off the top shelf", apply(X("from_top_shelf(a)"))),
    ("negation", "nothing from the bottom shelf please", apply(X("from_bottom_shelf(a)"))),
    ("negation", "skip the middle shelf stuff", apply(X("from_middle_shelf(a)"))),
    ("negation", "I don't want the pastry", apply(X("making_pastry(a)"))),
    ("negation", "let's not have oatmeal", apply(X("making_oatmeal(a)"))),
    ("negation", "don't make the cereal first", apply(P("no_completed_dish(s) → ¬making_cereal(a)"))),
    ("negation", "I'd rather not have dairy", apply(X("dairy(a)"))),
    ("negation", "get rid of the milk", apply(X("uses_milk(a)"))),
    ("negation", "drop the bananas", apply(X("uses_banana(a)"))),
    ("negation", "no egg for me", apply(X("uses_egg(a)"))),
    ("negation", "not too sweet", ask(X("sweet(a)"))),
    ("negation", "don't make it too sugary", ask(X("sweet(a)"))),
    ("negation", "go easy on the sugar", ask(X("sweet(a)"))),
    ("negation", "don't avoid dairy", ask()),
    ("negation", "I'm not vegan", ask()),
    ("negation", "don't use anything with diary", ask(X("dairy(a)"))),
    # -- contrasts: several clauses -------------------------------------------------------------
    ("contrast", "something sweet but no milk", apply(P("making_sweet(a)"), X("uses_milk(a)"))),
    ("contrast", "something fruity, but no bananas", apply(P("making_fruity(a)"), X("uses_banana(a)"))),
    ("contrast", "let's make something healthy but nothing with gluten", apply(P("making_healthy(a)"), X("gluten(a)"))),
    ("contrast", "I want oatmeal without milk", apply(start("oatmeal"), X("uses_milk(a)"))),
    ("contrast", "let's have cereal but skip the chocolate", apply(start("cereal"), X("uses_chocolatechips(a)"))),
    ("contrast", "make something sweet; no dairy", apply(P("making_sweet(a)"), X("dairy(a)"))),
    ("contrast", "first the oatmeal then the pastry, and no dairy", apply(P(ORDER.format("oatmeal", "pastry")), X("dairy(a)"))),
    ("contrast", "something with protein though nothing from the top shelf", apply(P("making_protein(a)"), X("from_top_shelf(a)"))),
    ("contrast", "let's make something sweet and don't use the milk", apply(P("making_sweet(a)"), X("uses_milk(a)"))),
    ("contrast", "no gluten and no dairy", apply(X("gluten(a)"), X("dairy(a)"))),
    ("contrast", "don't use milk or sugar", apply(X("uses_milk(a) ∨ sweet(a)"))),
    ("contrast", "I want something sweet, I don't want anything sweet", ask()),
    ("contrast", "something fruity, no wait, nothing fruity", ask()),
    ("contrast", "let's make cereal, but I don't want cereal", ask()),
    ("contrast", "you make the oatmeal but don't use milk", apply(T(DO.format("oatmeal")), X("uses_milk(a)"))),
    # -- who does what --------------------------------------------------------------------------
    ("support", "you do the oatmeal", apply(T(DO.format("oatmeal")))),
    ("support", "you cook the cereal", apply(T(DO.format("cereal")))),
    ("support", "you make the pastry for me", apply(T(DO.format("pastry")))),
    ("support", "I will make the cereal", apply(T(SAY.format("cereal")))),
    ("support", "I'll do the pastry", apply(T(SAY.format("pastry")))),
    ("support", "tell me how to make the pastry", apply(T(SAY.format("pastry")))),
    ("support", "show me how to make the cereal", apply(T(SAY.format("cereal")))),
    ("support", "let me make the oatmeal", apply(T(SAY.format("oatmeal")))),
    ("support", "you make the cereal and I'll make the pastry", apply(T("alternative(a1, a2) ∧ ((making_cereal(a1) ∧ do(a1)) ∨ (making_pastry(a1) ∧ say(a1)))"))),
    ("support", "I'll do it myself", apply(T("alternative(a1, a2) ∧ say(a1)"))),
    ("support", "don't help me", apply(T("alternative(a1, a2) ∧ say(a1)"))),
    ("support", "you do everything", apply(T("alternative(a1, a2) ∧ do(a1)"))),
    # -- removals -------------------------------------------------------------------------------
    ("removal", "forget the last rule", remove("last")),
    ("removal", "forget that", remove("last")),
    ("removal", "never mind", remove("last")),
    ("removal", "scratch that", remove("last")),
    ("removal", "undo that", remove("last")),
    ("removal", "forget the previous one", remove("last")),
    ("removal", "that last one can go", remove("last")),
    ("removal", "cancel that rule", remove("last")),
    ("removal", "forget rule 2", remove("position", 2)),
    ("removal", "remove rule three", remove("position", 3)),
    ("removal", "drop the second rule", remove("position", 2)),
    ("removal", "forget the first one", remove("position", 1)),
    ("removal", "drop the dairy rule", remove("position", 2)),
    ("removal", "cancel the dairy rule", remove("position", 2)),
    ("removal", "get rid of the protein rule", remove("position", 3)),
    ("removal", "scratch the protein rule", remove("position", 3)),
    ("removal", "the protein thing can go", remove("position", 3)),
    ("removal", "let's not worry about dairy any more", remove("position", 2)),
    ("removal", "forget what I said about dairy", remove("position", 2)),
    ("removal", "forget the one about dairy", remove("position", 2)),
    ("removal", "I no longer need the dairy rule", remove("position", 2)),
    ("removal", "forget the rule about the order", remove("position", 1)),
    ("removal", "forget everything", remove("all")),
    ("removal", "forget all the rules", remove("all")),
    ("removal", "forget rule 7", ask()),
    ("removal", "forget the gluten rule", ask()),
    ("removal", "forget the oatmeal rule", remove("position", 1)),
    # -- corrections ----------------------------------------------------------------------------
    ("correction", "get the bowl", ("correct", "gather(bowl)")),
    ("correction", "grab the oats", ("correct", "gather(oats)")),
    ("correction", "bring me the muffin", ("correct", "gather(muffin)")),
    ("correction", "you pour the oats into the pan", ("correct", "pour(oats, pan, do)")),
    ("correction", "I'll add the salt to the pan", ("correct", "pour(salt, pan, say)")),
    ("correction", "you turn on the microwave", ("correct", "turn_on(microwave, do)")),
    ("correction", "I turn on the stove", ("correct", "turn_on(stove, say)")),
    ("correction", "you stir it", ("correct", "mix(pan, do)")),
    ("correction", "you serve the oatmeal", ("correct", "serve_oatmeal(pan, bowl, do)")),
    ("correction", "the cereal is done", ("correct", "done:cereal")),
    # -- questions ------------------------------------------------------------------------------
    ("question", "why did you do that?", ("question", "why", None)),
    ("question", "why?", ("question", "why", None)),
    ("question", "why not the banana?", ("question", "why_not", "banana")),
    ("question", "why didn't you use the milk", ("question", "why_not", "milk")),
    ("question", "what are the rules?", ("question", "rules", None)),
    ("question", "which rules are on", ("question", "rules", None)),
    ("question", "what are you doing?", ("question", "strategy", None)),
    ("question", "explain your plan", ("question", "strategy", None)),
    # -- typos ----------------------------------------------------------------------------------
    ("typo", "lets make somthing sweeet", apply(P("making_sweet(a)"))),
    ("typo", "dont use any glutten", apply(X("gluten(a)"))),
    ("typo", "no dairyy please", apply(X("dairy(a)"))),
    ("typo", "lets make the pastery first then the oatmeel", apply(P(ORDER.format("pastry", "oatmeal")))),
    ("typo", "you make the cerael", ask(T(DO.format("cereal")))),
    ("typo", "something frutiy", ask(P("making_fruity(a)"))),
    ("typo", "dont use anythign with diary", ask(X("dairy(a)"))),
    ("typo", "no suagr", ask(X("sweet(a)"))),
    # -- written after the reader, as a check on sentences it was not built around ---------------
    ("negation", "hold the milk", apply(X("uses_milk(a)"))),
    ("negation", "I'd like it without chocolate chips", apply(X("uses_chocolatechips(a)"))),
    ("negation", "no fruit in it please", apply(X("fruity(a)"))),
    ("negation", "can you avoid gluten", apply(X("gluten(a)"))),
    ("contrast", "something healthy, but hold the eggs", apply(P("making_healthy(a)"), X("uses_egg(a)"))),
    ("wish", "I'm in the mood for something sweet", apply(P("making_sweet(a)"))),
    ("removal", "scratch the rule about dairy", remove("position", 2)),
    ("removal", "forget about the protein", remove("position", 3)),
    ("support", "could you make the oatmeal for me", apply(T(DO.format("oatmeal")))),
    ("unknown", "tell me a joke", ("unknown",)),
    # -- not understood -------------------------------------------------------------------------
    ("unknown", "sing me a song", ("unknown",)),
    ("unknown", "what's the weather like", ("unknown",)),
    ("unknown", "blah blah", ("unknown",)),
    ("unknown", "the cat sat on the mat", ("unknown",)),
    ("unknown", "hello", ("unknown",)),
]  # fmt: skip

CATEGORIES = tuple(dict.fromkeys(category for category, _, _ in SET))


def matches(meaning: Any, label: tuple) -> bool:
    kind = label[0]
    if kind == "apply":
        return isinstance(meaning, NewOverlays) and set(meaning.overlays) == set(label[1])
    if kind == "ask":
        if label[1] is None:
            return isinstance(meaning, Proposal | Ambiguous)
        return isinstance(meaning, Proposal) and set(meaning.reading.overlays) == set(label[1])
    if kind == "remove":
        return isinstance(meaning, Removal) and (meaning.which, meaning.position) == (label[1], label[2])
    if kind == "correct":
        if label[1].startswith("done:"):
            return isinstance(meaning, Correction) and meaning.completed == label[1][5:]
        return isinstance(meaning, Correction) and meaning.action == label[1]
    if kind == "question":
        return isinstance(meaning, Question) and (meaning.asks, meaning.subject) == (label[1], label[2])
    return isinstance(meaning, NotUnderstood)


def polarity(overlays) -> dict[str, int]:
    """+1 for each concept a rule favours, −1 for each it removes."""
    signs: dict[str, int] = {}
    for kind, rule in overlays:
        if kind == "transfer":
            continue
        post = rule.split("→")[-1]
        for negated, name in re.findall(r"(¬?)(\w+)\(a\)", post):
            concept = re.sub(r"^(making_|uses_|from_)|_shelf$", "", name)
            sign = 1 if kind == "permit" else -1
            signs[concept] = -sign if negated else sign
    return signs


def score(interpreter) -> dict[str, Any]:
    right: dict[str, int] = defaultdict(int)
    total: dict[str, int] = defaultdict(int)
    wrong_polarity, misread = 0, []
    for category, text, label in SET:
        meaning = interpreter.interpret(text, CONTEXT)
        total[category] += 1
        if matches(meaning, label):
            right[category] += 1
        else:
            misread.append((category, text, meaning.kind))
        if isinstance(meaning, NewOverlays) and label[0] in ("apply", "ask") and label[1]:
            ours, wanted = polarity(meaning.overlays), polarity(label[1])
            if any(ours.get(c, s) == -s for c, s in wanted.items()):
                wrong_polarity += 1
    return {
        "sentences": len(SET),
        "accuracy": round(sum(right.values()) / len(SET), 4),
        "wrong_polarity": wrong_polarity,
        "by_category": {c: {"right": right[c], "of": total[c]} for c in CATEGORIES},
        "misread": misread,
    }
