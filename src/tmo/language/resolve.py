"""From a directive's logical form (tmo.language.reader) to what it does: rules with their
restatement, a removal, a correction, a question, a command — built from the task's lexicon.

Every restatement is generated here, from the same form the rules are: what the robot says it
will do is exactly what a "yes" applies. A form that cannot be made into rules in this task
(wanting an item, a double negation, a role in a task without roles) becomes a question back
or nothing, never a rule that says less or more.
"""

from __future__ import annotations

import re
from dataclasses import replace
from functools import cache
from typing import Any

from tmo.language.meanings import (
    Ambiguous,
    Context,
    Correction,
    NewOverlays,
    Proposal,
    Question,
    Removal,
    meant,
)
from tmo.language.words import Concept, Lexicon

# The reader's forms are imported lazily by name to keep the two modules one-directional.


class Unreadable(Exception):
    """A form with no meaning in this task."""


def resolve(lexicon: Lexicon, context: Context, form: Any):
    from tmo.language import reader as r

    try:
        if isinstance(form, r.Clauses):
            return _clauses(lexicon, context, form.items)
        if isinstance(form, r.Clause):
            return _clauses(lexicon, context, (form,))
        if isinstance(form, r.RemoveForm):
            return _removal(lexicon, context, form)
        if isinstance(form, r.AskForm):
            return _question(form)
        if isinstance(form, r.Command):
            return form
        if isinstance(form, r.StepForm):
            return _step(lexicon, form)
        if isinstance(form, r.DoneForm):
            # "the main course is done": whichever of its subgoals the goal has, as for a rule
            return Correction(completed=_subgoal(lexicon, context, form.thing).key)
    except Unreadable:
        return None
    return None


# -- rules ------------------------------------------------------------------------------------------


def _clauses(lexicon: Lexicon, context: Context, clauses) -> Any:
    readings, doubts, roles = [], [], []
    if len(clauses) > 1:
        # "nothing sweet, but fruit is fine": a kind of thing said fine beside a kind left out may
        # be its exception, or only say what is allowed — the two readings are offered
        excepted = _kind_excepted(lexicon, context, clauses)
        if excepted is not None:
            return excepted
        # "moving is fine, but not north": what is only allowed adds no rule
        clauses = [c for c in clauses if c.act != "allowed"] or clauses
    if len(clauses) == 1 and _subgoal_alone(clauses[0]):
        said = " and ".join(t.text for t in clauses[0].targets)
        return Ambiguous(
            f"Do you want me to start with {said}, to make only {said}, or something else? "
            "Please say it as a rule (“let's start with …”)."
        )
    for clause in clauses:
        if clause.act == "role":
            roles.append(clause)
            continue
        result = _clause(lexicon, context, clause)
        if isinstance(result, Ambiguous):
            return result
        reading, doubt = result
        readings.append(reading)
        if doubt:
            doubts.append(doubt)
        if getattr(clause.condition, "doubt", ""):  # "after you've reached X": since, or while there?
            doubts.append(clause.condition.doubt)
    if roles:
        readings.append(_roles(lexicon, context, roles))
    contradiction = contradicts(readings)
    if contradiction is not None:
        return contradiction
    reading = merge(readings)
    if doubts:
        return Proposal(reading, " ".join(doubts) + " ")
    return reading


def _kind_excepted(lexicon: Lexicon, context: Context, clauses) -> Ambiguous | None:
    """ "nothing sweet, but fruit is fine": a clause leaving out kinds of things (properties) with
    no exception, and one saying other kinds are fine: the second may be the first's exception
    (nothing sweet but what is fruity) or only what is allowed (nothing sweet). Which kinds
    overlap the lexicon does not say, so both are offered, never one chosen."""
    avoided = [c for c in clauses if c.act == "avoid" and not c.exceptions and c.condition is None]
    fine = [c for c in clauses if c.act == "allowed" and c.condition is None]
    if len(avoided) != 1 or len(fine) != 1:
        return None
    kinds = avoided[0].targets
    if (
        not kinds
        or not all(_kind_of_thing(t) for t in kinds)
        or not all(_kind_of_thing(t) for t in fine[0].targets)
    ):
        return None
    rest = [c for c in clauses if c is not fine[0]]
    narrow = _clauses(lexicon, context, rest)
    excepted = _clauses(
        lexicon, context, [replace(c, exceptions=fine[0].targets) if c is avoided[0] else c for c in rest]
    )
    if not isinstance(narrow, NewOverlays) or not isinstance(excepted, NewOverlays):
        return None
    options = (meant(narrow), meant(excepted))
    return Ambiguous(
        f"That could mean (1) {options[0]} or (2) {options[1]}. Which do you mean? Please say it again.",
        options,
    )


def _kind_of_thing(target: Any) -> bool:
    """A property of what is used ("sweet", "fruit"): never an item, a place or a step."""
    concepts = getattr(target, "concepts", ())
    return bool(concepts) and all(
        c.kind == "thing" and not c.negated and c.want is not None and c.want != c.avoid for c in concepts
    )


def _subgoal_alone(clause) -> bool:
    """ "The pie.": a subgoal named alone, with no verb, no wish word and no scope — to start with,
    to make only, or a step now? Asked, never guessed."""
    return (
        clause.act == "want_plain"
        and clause.bare
        and not clause.always
        and clause.condition is None
        and bool(clause.targets)
        and all(_has(t, "subgoal") and not _every(t) for t in clause.targets)
    )


def _clause(lexicon: Lexicon, context: Context, clause) -> tuple[NewOverlays, str] | Ambiguous:
    act = clause.act
    if act == "double_negative":
        said = " and ".join(t.text for t in clause.targets)
        return Ambiguous(f"I am not sure whether you want {said} or not. Say, for instance, “no {said}”.")
    if act == "opposites":
        examples = "; ".join(f"“{e}”" for e in lexicon.examples[:2])
        return Ambiguous(
            "Two negations, or a negation and an “only”, together could mean opposite things; please "
            f"say it another way, for instance: {examples}."
        )
    if act == "allowed":
        said = " and ".join(t.text for t in clause.targets)
        return Ambiguous(
            f"You said {said} is fine: that allows it, and I have no rule to add. Say “let's make "
            f"something with {said}” to ask for it, or “no …” for what to leave out."
        )
    if act in ("avoid", "avoid_enter", "hedged"):
        reading = _avoid(lexicon, clause, enter=act == "avoid_enter")
        doubt = "I am not sure how strongly you mean it." if act == "hedged" else ""
        return reading, doubt
    if act == "avoid_action":
        return _avoid(lexicon, clause, enter=any(_has(t, "region") for t in clause.targets)), ""
    if act == "want_more":
        if any(_has(t, "action") or _has(t, "subgoal") for t in clause.targets if not _every(t)):
            raise Unreadable(
                "more of a step: a step, or a stronger push, not a rule"
            )  # "a bit more to the right"
        return _want(lexicon, context, replace(clause, act="want")), "I am not sure how much more you mean."
    standing = clause.always or clause.condition is not None
    if act == "want" and clause.wish and not standing and any(_has(t, "action") for t in clause.targets):
        # "I'd like to head north": a wish for a step, or for a rule from now on? asked
        return _want(lexicon, context, replace(clause, always=True)), "I am not sure you mean it from now on."
    if act in ("want", "want_plain", "only"):
        reading = _want(lexicon, context, clause)
        items = [
            t
            for t in clause.targets
            if not _every(t) and not _has(t, "subgoal") and _item(_pick(t, ("thing", "action")))
        ]
        if items and act != "only":
            if clause.step_verb:
                raise Unreadable(
                    "one of the task's verbs for a step, with a thing: a step"
                )  # "serve it in the bowl"
            scoped = clause.always or clause.condition is not None or any(t.some for t in items)
            if not scoped and clause.wish and act == "want":
                # "I'd like X", "can I have X": X now, or X from now on? no one reading to propose
                said = " and ".join(_pick(t, ("thing", "action")).said for t in items)
                return Ambiguous(
                    f"Do you want {said} now, or always from now on? Say “always use …” for a rule."
                )
            if not scoped:  # "sugar", "use the oven": a thing named with no wish word and no scope
                return reading, PLAIN_THING_DOUBT
        return reading, ""
    if act in ("sequence", "start", "not_first"):
        return _order(lexicon, context, clause), ""
    raise Unreadable(act)


def _avoid(lexicon: Lexicon, clause, enter: bool = False) -> NewOverlays:
    formulas, said, keys = [], [], set()
    kinds = ("region", "thing", "action", "subgoal") if enter else ("thing", "region", "action", "subgoal")
    for target in clause.targets:
        concept = _pick(target, kinds)
        if concept.negated:
            raise Unreadable("a double negation")
        formula = concept.enters if concept.kind == "region" else concept.avoid
        if formula is None:
            raise Unreadable(f"{concept.key} cannot be left out")
        formulas.append(formula)
        said.append(_avoid_said(concept))
        keys |= _keywords(concept)
    post = _any(formulas)
    if clause.exceptions:
        excepted = []
        for target in clause.exceptions:
            concept = _pick(target, ("thing", "subgoal", "action"))
            if concept.avoid is None:
                raise Unreadable("an exception that names nothing")
            excepted.append(concept.avoid)
            keys |= _keywords(concept)
        post = f"({post}) ∧ ¬({_any(excepted)})"
        said[-1] += " except " + " or ".join(
            _pick(t, ("thing", "subgoal", "action")).said for t in clause.exceptions
        )
    rule = _conditioned(post, clause.condition)
    # "I do not use the salt"; "I never go north", "I never move into …"
    steps = all(_pick(t, kinds).kind in ("action", "region") for t in clause.targets)
    description = ("I never " if steps else "I do not ") + " or ".join(dict.fromkeys(said))
    avoided = frozenset(_pick(t, kinds).key for t in clause.targets)
    return NewOverlays(
        (("prohibit", rule),), _when(description, clause.condition), keywords=frozenset(keys), avoids=avoided
    )


PLAIN_THING_DOUBT = "I am not sure you mean it as a rule."


def _item(concept: Concept) -> bool:
    """A thing that is used, not a property a step has: wanting it is wanting the steps that use it."""
    return concept.kind == "thing" and concept.want is not None and concept.want == concept.avoid


def _avoid_said(concept: Concept) -> str:
    if concept.kind == "action":
        return concept.said
    if concept.kind == "region":
        return f"move into {concept.said}"
    if concept.kind == "subgoal":
        return f"make {concept.said}"
    return f"use {concept.said}"


def _want(lexicon: Lexicon, context: Context, clause) -> NewOverlays:
    subgoals = [t for t in clause.targets if _has(t, "subgoal")]
    standing = clause.always or clause.condition is not None or clause.act == "only"
    if clause.act != "only" and subgoals and len(subgoals) == len(clause.targets) and lexicon.order:
        if len(subgoals) != 1:
            raise Unreadable("two subgoals with no order")
        concept = _subgoal(lexicon, context, subgoals[0])
        rule = _conditioned(lexicon.order.start.format(concept.key), clause.condition)
        return NewOverlays(
            (("permit", rule),),
            _when(f"I start with {concept.said}", clause.condition),
            goal=(concept.key,),
            keywords=frozenset(_keywords(concept)),
            permits=frozenset({concept.key}),
        )
    formulas, said, keys, permits, prohibits = [], [], set(), set(), []
    for target in clause.targets:
        concept = _pick(
            target, ("subgoal", "thing", "action") if clause.act == "only" else ("thing", "action")
        )
        if concept.negated:  # "something vegan": not the property it negates
            prohibits.append(concept)
            continue
        if concept.kind == "action" and not standing:
            raise Unreadable("a plain action is a step, not a rule")
        # "only X": X itself; "only something X", "something X only": what is made is X, as
        # "something X" asks for
        wanted = (
            concept.avoid if clause.act == "only" and not getattr(target, "some", False) else concept.want
        )
        if wanted is None:
            raise Unreadable(f"{concept.key} cannot be asked for")
        formulas.append(wanted)
        said.append(concept.said)
        keys |= _keywords(concept)
        permits.add(concept.key)
    if (
        clause.joiner != "or"
        and len(formulas) > 1
        and any(
            _item(_pick(t, ("thing", "action")))
            for t in clause.targets
            if not _every(t) and not _negated(t) and _has(t, "thing")
        )
    ):
        raise Unreadable("things wanted together: no one step uses them all")  # "an apple and a pear"
    overlays = []
    parts = []
    if formulas:
        joined = " ∨ ".join(formulas) if clause.joiner == "or" else " ∧ ".join(formulas)
        overlays.append(("permit", _conditioned(joined, clause.condition)))
        actions = all(
            _pick(t, ("action",), strict=False) is not None for t in clause.targets if not _negated(t)
        )
        if actions:
            parts.append(("I always " if clause.act != "only" else "I only ") + " or ".join(said))
        else:
            joined_said = (" or " if clause.joiner == "or" else " and ").join(
                x.removeprefix("anything ") for x in said
            )
            joined_said = " ".join(
                f"with {w}" if w.startswith("the ") and clause.act != "only" else w for w in [joined_said]
            )
            parts.append(("I only use " if clause.act == "only" else "I only make something ") + joined_said)
    for concept in prohibits:
        overlays.append(("prohibit", _conditioned(concept.avoid, clause.condition)))
        parts.append(f"I never use anything {concept.said.removeprefix('anything ')}")
        keys |= _keywords(concept)
    if not overlays:
        raise Unreadable("nothing wanted")
    return NewOverlays(
        tuple(overlays),
        _when("; ".join(parts), clause.condition),
        keywords=frozenset(keys),
        permits=frozenset(permits),
    )


def _order(lexicon: Lexicon, context: Context, clause) -> NewOverlays:
    if lexicon.order is None:
        raise Unreadable("this task has no subgoals to order")
    concepts = [_subgoal(lexicon, context, t) for t in clause.targets]
    if len(concepts) != (2 if clause.act == "sequence" else 1):
        raise Unreadable("an order of the wrong number of subgoals")
    if clause.act == "sequence":
        first, second = concepts
        if first.key == second.key:
            raise Unreadable("the same subgoal twice")
        return NewOverlays(
            (
                (
                    "permit",
                    _conditioned(lexicon.order.sequence.format(first.key, second.key), clause.condition),
                ),
            ),
            f"first {first.said}, then {second.said}",
            goal=(first.key, second.key),
            keywords=frozenset({*_keywords(first), *_keywords(second), "order"}),
            permits=frozenset({first.key, second.key}),
        )
    (concept,) = concepts
    if clause.act == "start":
        return NewOverlays(
            (("permit", lexicon.order.start.format(concept.key)),),
            f"I start with {concept.said}",
            goal=(concept.key,),
            keywords=frozenset(_keywords(concept)),
            permits=frozenset({concept.key}),
        )
    return NewOverlays(
        (("permit", lexicon.order.not_first.format(concept.key)),),
        f"I do not start with {concept.said}",
        keywords=frozenset(_keywords(concept)),
    )


def _roles(lexicon: Lexicon, context: Context, clauses) -> NewOverlays:
    roles = lexicon.roles
    if roles is None:
        raise Unreadable("this task has no roles")
    parts, said, keys, conditions = [], [], set(), {c.condition for c in clauses}
    if len(conditions) > 1:
        raise Unreadable("roles under different conditions")
    # "you do the X, I'll do the rest": every step of one side is every step but what the other
    # side was given by name
    others = [
        _role_concept(lexicon, context, t)
        for clause in clauses
        for t in clause.targets
        if not _every(t) and not clause.exceptions
    ]
    for clause in clauses:
        who = roles.do if clause.who == "do" else roles.say
        for target in clause.targets:
            if _every(target):
                but = [_role_concept(lexicon, context, e) for e in clause.exceptions]
                rest = not but and others and len(clauses) > 1
                if rest:
                    but = others
                left = [
                    f"¬({c.want or c.avoid})" if " " in (c.want or c.avoid) else f"¬{c.want or c.avoid}"
                    for c in but
                ]
                parts.append(
                    f"({' ∧ '.join(left).replace('(a)', '(a1)')} ∧ {who}(a1))" if but else f"{who}(a1)"
                )
                said.append(
                    ("I do every step myself" if clause.who == "do" else "I tell you how to do every step")
                    + (" but " + " and ".join(c.said for c in but) if but else "")
                )
                if rest:
                    continue  # what is excepted is what the other side makes
                named = {
                    c2.key
                    for other in clauses
                    if other is not clause
                    for t in other.targets
                    for c2 in getattr(t, "concepts", ())
                }
                if any(c.key not in named for c in but):
                    raise Unreadable("who makes what is excepted")  # "you do everything but X" alone: and X?
                for c in but:
                    keys |= _keywords(c)
                continue
            concept = _pick(target, ("subgoal", "thing"))
            if concept.kind == "thing" and (concept.want not in (None, concept.avoid) or concept.negated):
                raise Unreadable("a role over a property")  # who makes "something fruity", or "vegan"?
            if concept.kind == "subgoal":
                concept = _subgoal(lexicon, context, target)
            formula = concept.want or concept.avoid
            if formula is None:
                raise Unreadable("a role over nothing")
            part = f"({formula.replace('(a)', '(a1)')} ∧ {who}(a1))"
            given = {p for p in parts if p.startswith(f"({formula.replace('(a)', '(a1)')} ∧ ")}
            if part in given:
                continue  # "tell me how to do X and I'll do it": one role, said twice
            if given:
                raise Unreadable("one subgoal given to both")
            parts.append(part)
            said.append(
                f"I make {concept.said}"
                if clause.who == "do"
                else f"you make {concept.said} and I tell you how"
            )
            keys |= _keywords(concept)
            keys.add(clause.who)
    if (len(parts) == 1 and not parts[0].startswith("(")) or len(parts) == 1:
        post = f"{roles.alternative}(a1, a2) ∧ {parts[0]}"
    else:
        post = f"{roles.alternative}(a1, a2) ∧ ({' ∨ '.join(parts)})"
    condition = next(iter(conditions))
    return NewOverlays(
        (("transfer", _conditioned(post, condition)),),
        _when("; ".join(said), condition),
        keywords=frozenset(keys),
    )


# -- removals, questions, steps ---------------------------------------------------------------------


def _removal(lexicon: Lexicon, context: Context, form) -> Any:
    notes = context.overlays
    if form.how in ("last", "bare"):
        return Removal("last")
    if form.how == "all":
        return Removal("all")
    if form.how == "rule_only":
        if len(notes) <= 1:
            return Removal("last")
        named = [o for o in notes if any(t.text in o.keywords for t in form.about)]
        if len(named) == 1:  # "forget the order I gave you": the one rule that word is about
            return Removal("position", named[0].position)
        return Ambiguous("Which rule should I forget? Say “forget the last rule” or “forget rule 2”.")
    if form.how == "numbered":
        if notes and not any(o.position == form.number for o in notes):
            numbers = ", ".join(str(o.position) for o in notes)
            return Ambiguous(f"There is no rule {form.number}; the rules in force are {numbers}.")
        return Removal("position", form.number)
    if form.how == "ordinal":
        if notes and form.number > len(notes):
            return Ambiguous(f"There are only {len(notes)} rules in force.")
        return Removal("position", notes[form.number - 1].position if notes else form.number)
    keys, said = set(), set()
    for target in form.about:
        if _every(target):
            return Removal("all")
        keys |= {concept.key for concept in target.concepts}
        said |= _content(target.text) if target.concepts else {target.text}
    # by what it is about; else by every word the person used for it ("the top row")
    matches = [o for o in notes if keys & o.keywords or (said and said <= o.keywords)]
    if form.how == "about_all":  # "you can push near the flag again": the rule about the act there
        matches = [
            o
            for o in notes
            if all({c.key for c in t.concepts} & o.keywords for t in form.about if t.concepts)
        ]
    if len(matches) == 1:
        return Removal("position", matches[0].position)
    if form.how == "about_maybe" and not matches:
        raise Unreadable("no rule about it")
    said = " and ".join(_place(t.text) for t in form.about)
    if not matches:
        return Ambiguous(f"No rule in force is about {said}. Which rule should I forget?")
    options = tuple(f"rule {o.position}: {o.description}" for o in matches)
    return Ambiguous(f"Several rules are about {said}: which one? " + "; ".join(options), options)


def _question(form) -> Question:
    subject = None
    for target in form.about:
        if not _every(target) and target.concepts:
            subject = target.concepts[0].key
            break
    if form.asks in ("why", "why_not") and subject is None and form.asks == "why_not":
        return Question("why_not", None)
    return Question(form.asks, subject if form.asks == "why_not" else None)


def _step(lexicon: Lexicon, form) -> Correction:
    if form.verb is None:
        (ref,) = form.things
        concept = next((c for c in ref.concepts if c.act), None)
        if concept is None:
            raise Unreadable("no action")
        return Correction(action=concept.act)
    verb = lexicon.verb_of(form.verb.text)
    if verb is None or lexicon.command is None:
        raise Unreadable("no command")
    keys = [
        next((c.key for c in ref.concepts if c.kind == "thing"), ref.concepts[0].key) for ref in form.things
    ]
    term = lexicon.command(verb, keys, form.who, form.particle)
    terms = (term,) if isinstance(term, str) else tuple(term or ())
    terms = tuple(t for t in terms if not lexicon.actions or t in lexicon.actions)
    if not terms:
        raise Unreadable("no such action")
    if len(terms) > 1:  # "I put the box away": in which bay?
        options = tuple(f"“{t}”" for t in terms)
        return Ambiguous(f"Which do you mean: {' or '.join(options)}? Please say it with where.", options)
    return Correction(action=terms[0])


# -- helpers ----------------------------------------------------------------------------------------


def _pick(target, kinds: tuple[str, ...], strict: bool = True) -> Concept | None:
    concepts = getattr(target, "concepts", ())
    for kind in kinds:
        for concept in concepts:
            if concept.kind == kind:
                return concept
    if strict:
        raise Unreadable("no concept of that kind")
    return None


def _has(target, kind: str) -> bool:
    return any(c.kind == kind for c in getattr(target, "concepts", ()))


def _negated(target) -> bool:
    return any(c.negated for c in getattr(target, "concepts", ()))


def _role_concept(lexicon: Lexicon, context: Context, target) -> Concept:
    """What "everything but X" leaves to the other: a subgoal or a thing, named with a formula."""
    if _every(target):
        raise Unreadable("everything but everything")
    concept = _pick(target, ("subgoal", "thing"))
    if concept.kind == "subgoal":
        concept = _subgoal(lexicon, context, target)
    if (concept.want or concept.avoid) is None:
        raise Unreadable("a role over nothing")
    return concept


def _every(target) -> bool:
    return not hasattr(target, "concepts")


def _subgoal(lexicon: Lexicon, context: Context, target) -> Concept:
    concept = _pick(target, ("subgoal",))
    if concept.among:  # "the main course": whichever of its subgoals the goal has
        named = [key for key in context.goal if key in concept.among and lexicon.concept(key, "subgoal")]
        if not named:
            raise Unreadable(f"which of {', '.join(concept.among)}")
        concept = lexicon.concept(named[0], "subgoal")
    return concept


def _keywords(concept: Concept) -> set[str]:
    """What a rule about the concept can be called: its key and the content words of its names."""
    function_words = _function_words()
    return {concept.key, *(w for name in concept.names for w in name.split() if w not in function_words)}


@cache
def _function_words() -> frozenset[str]:
    """The closed classes' words, the fillers and the words of no meaning: computed once."""
    from tmo.language.word_classes import CLASSES, FILLERS, IGNORED

    return frozenset(IGNORED | FILLERS | {p for phrases in CLASSES.values() for p in phrases})


def _content(text: str) -> set[str]:
    """The words a person used for a thing, without its preposition: a rule named by a place
    ("the restriction on the top row", "the rule in the valley") is about the place."""
    from tmo.language.word_classes import IGNORED

    return {w for w in text.split() if w not in IGNORED and w not in _PREPOSITIONS}


def _place(text: str) -> str:
    """A place as a topic: "on the top row" → "the top row"."""
    first, _, rest = text.partition(" ")
    return rest if first in _PREPOSITIONS and rest else text


# the prepositions a place is named with ("on the top row", "in the valley", "near the flag")
_PREPOSITIONS = frozenset({"on", "in", "at", "into", "inside", "near", "by", "within", "off", "from"})


def _any(formulas: list[str]) -> str:
    unique = list(dict.fromkeys(formulas))
    return unique[0] if len(unique) == 1 else " ∨ ".join(unique)


def _conditioned(post: str, condition) -> str:
    if condition is None:
        return post
    if "→" in post:
        pre, _, rest = post.partition("→")
        return f"({condition.formula}) ∧ ({pre.strip()}) → {rest.strip()}"
    return f"{condition.formula} → {post}"


def _when(description: str, condition) -> str:
    if condition is None:
        return description
    said = condition.said
    return f"{description} {'unless ' + said.removeprefix('not ') if said.startswith('not ') else 'when ' + said}"


_ROLE_PART = re.compile(r"\((\w+\(a1\)) ∧ (\w+)\(a1\)\)")  # "(P(a1) ∧ who(a1))"


def contradicts(readings: list[NewOverlays]) -> Ambiguous | None:
    """Readings that ask for a thing and leave it out ("something sweet, no wait, nothing sweet"):
    which does the person want?"""
    given: dict[tuple[str, str], set[str]] = {}
    for _, rule in (o for r in readings for o in r.overlays if o[0] == "transfer"):
        condition = rule.split(" → ", 1)[0] if " → " in rule else ""
        for formula, who in _ROLE_PART.findall(rule):
            given.setdefault((condition, formula), set()).add(who)
    if any(len(whom) > 1 for whom in given.values()):
        # "tell me how to make X and you make X": who makes it?
        return Ambiguous("You gave one part both to me and to yourself. Who should make it?")
    wanted = frozenset().union(*(r.permits for r in readings))
    avoided = frozenset().union(*(r.avoids for r in readings))
    if not wanted & avoided:
        return None
    if all(_apart(r, o) for r in readings for o in readings if r.permits & o.avoids):
        return None  # "if C, push left; otherwise, don't": for it where C holds, against it elsewhere
    said = ", ".join(sorted(wanted & avoided))
    return Ambiguous(f"You asked both for {said} and against it. Which do you want?")


def _apart(one: NewOverlays, other: NewOverlays) -> bool:
    """Whether two readings hold under conditions that never hold together: "C → …" and
    "¬(C) → …"."""
    first, second = _condition_of(one), _condition_of(other)
    return bool(first and second) and (second == f"¬({first})" or first == f"¬({second})")


def _condition_of(reading: NewOverlays) -> str:
    """The one condition every rule of a reading holds under ("" where there is none)."""
    conditions = {rule.split(" → ", 1)[0] if " → " in rule else "" for _, rule in reading.overlays}
    return next(iter(conditions)) if len(conditions) == 1 else ""


def merge(readings: list[NewOverlays]) -> NewOverlays:
    """A directive of several clauses: each clause's rules, revoked together as one group."""
    kept: list[NewOverlays] = []
    for r in readings:  # a rule said twice ("avoid nuts, I'm allergic to them") is one rule
        if not any(set(r.overlays) <= set(k.overlays) for k in kept):
            kept.append(r)
    readings = kept
    if len(readings) == 1:
        return readings[0]
    goals = [r.goal for r in readings if r.goal]
    return NewOverlays(
        tuple(dict.fromkeys(o for r in readings for o in r.overlays)),
        "; ".join(r.description for r in readings),
        goal=goals[0] if goals else None,
        keywords=frozenset().union(*(r.keywords for r in readings)),
        permits=frozenset().union(*(r.permits for r in readings)),
        avoids=frozenset().union(*(r.avoids for r in readings)),
    )
