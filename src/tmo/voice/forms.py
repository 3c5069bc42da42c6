"""What a recognizer should expect to hear: sentences in the shapes an interpreter reads, with the
names of the task's things in their slots.

A general-purpose language model hears "forget the last rule" as "there you know less cruel"; one
estimated from these sentences prefers the domain's words and the interpreter's forms, and still
backs off to any single word the interpreter knows, so a sentence outside the forms is heard word
by word rather than forced into the nearest form. The forms are written as spoken (contractions
kept: "let's", "don't"), since that is what the acoustic model's dictionary spells.

`lexicon_forms(lexicon)` is for the kitchen's interpreter (tmo.language.directives) and any domain
with a Lexicon; `phrasebook_forms(book)` for a task read by a phrasebook (tmo.language.phrasebook).
Each template is expanded with every name of its slots; a thing with many names ("chocolate
chips", "choc chips") weighs no more than one with a single name ("sugar").
"""

from __future__ import annotations

import itertools
import re

from tmo.language.phrasebook import Phrasebook

# The words the spoken forms are made of: the cues of negation (before and after what they
# negate), contrast and softening, the verbs of the kitchen's forms, and the function words a
# recognizer hears alone (GRAMMAR_WORDS).
NEGATING = frozenset(
    {
        "not", "no", "never", "without", "avoid", "avoiding", "skip", "hate", "hates", "dislike", "dislikes",
        "cannot", "nothing", "none", "nor", "neither", "stop", "exclude", "excluding", "except", "minus",
        "allergic", "against", "ditch", "lose", "drop", "omit", "refuse", "forbid", "forbidden", "ban", "banned",
    }
)  # fmt: skip
NEGATING_PHRASES = (
    ("leave", "out"), ("cut", "out"), ("hold", "the"), ("keep", "away"), ("steer", "clear"), ("rather", "not"),
    ("get", "rid"), ("instead", "of"), ("do", "without"), ("go", "easy"), ("leave", "off"), ("am", "off"),
    ("are", "off"), ("is", "off"),
)  # fmt: skip
NEGATING_AFTER = frozenset({"free", "intolerant", "intolerance", "allergy", "allergies", "less"})
SOFTENERS = frozenset({"too", "so", "very", "much", "overly"})
CONTRAST = frozenset({"but", "though", "although", "however", "yet", "whereas", "|"})
GRAMMAR_WORDS = {
    "let", "us", "make", "cook", "prepare", "have", "first", "then", "after", "before", "and", "but",
    "something", "anything", "nothing", "with", "without", "from", "shelf", "ingredients", "ingredient",
    "use", "using", "want", "avoid", "no", "not", "do", "does", "did", "you", "i", "me", "will", "yourself",
    "myself", "help", "handle", "tell", "how", "show", "rest", "everything", "forget", "remove", "delete",
    "cancel", "undo", "drop", "revoke", "scratch", "never", "mind", "rule", "rules", "last", "previous",
    "latest", "that", "this", "all", "every", "gather", "get", "grab", "fetch", "bring", "add", "pour", "put",
    "into", "in", "to", "turn", "switch", "on", "mix", "stir", "reduce", "lower", "heat", "serve", "take",
    "out", "complete", "done", "ready", "finished", "why", "what", "which", "list", "are", "is", "doing",
    "plan", "strategy", "explain", "the", "a", "an", "any", "of", "it", "only", "keep", "instead", "for", "just", "mine", "dish",
    # everyday function words: they carry no rule of their own
    "we", "our", "my", "your", "they", "them", "he", "she", "am", "be", "been", "being", "was", "were", "would",
    "could", "should", "can", "shall", "may", "might", "must", "need", "has", "had", "having", "going",
    "gonna", "wanna", "like", "love", "rather", "prefer", "really", "very", "too", "so", "much", "bit",
    "little", "today", "morning", "breakfast", "meal", "food", "stuff", "things", "thing", "some", "more", "less",
    "at", "as", "or", "if", "by", "up", "off", "again", "also", "either", "there", "here", "these", "those",
    "eat", "eating", "cooking", "making", "made", "give", "giving", "touch", "include", "including",
    "mood", "fancy", "craving", "feel", "feeling", "sure", "think", "know", "okay", "ok", "yes", "yeah", "thanks",
    "|", ",", "same", "time", "way", "kind", "sort", "type", "whatever", "anymore", "now", "go",
    "start", "come", "comes", "contain", "contains", "containing", "try", "wait", "great", "good",
    "nice", "fine", "please", "thank", "order", "course", "second", "third", "number", "about", "one", "two", "three", "four", "five", "six", "seven", "eight", "nine", "ten", "fourth", "fifth", "sixth",
    # negation and contrast cues
    *NEGATING, *NEGATING_AFTER, *SOFTENERS, *CONTRAST, *(w for p in NEGATING_PHRASES for w in p),
}  # fmt: skip
_FORGET = {"forget", "undo", "revoke"}  # take a rule back, whatever follows
_REMOVE = {
    "remove",
    "delete",
    "cancel",
    "drop",
    "scratch",
    "ditch",
    "lose",
    "lift",
    "withdraw",
}  # … a rule, if one is named
_LET_GO = (
    "not worry about",
    "no need to worry about",
    "do not care about",
    "never mind about",
    "stop worrying about",
)
_MAKE = {"make", "cook", "prepare", "have", "do", "start", "finish", "handle", "eat"}
_WANT = {"like", "want", "fancy", "love", "crave", "craving", "prefer"}  # a dish wanted, not handed over
_GATHER = {"gather", "get", "grab", "fetch", "bring"}
_POUR = {"add", "pour", "put"}
_DONE = {"complete", "done", "ready", "finished"}
NEGATIONS = ("do not", "never", "stop", "no", "not", "must not", "cannot", "should not", "will not")
RESTRICTIONS = ("you may only", "you can only", "may only", "can only", "only")
EXCEPTIONS = ("anywhere but", "anywhere except", "except", "unless", "other than", "but")
KEEP_OUT = ("stay out of", "keep out of", "stay away from", "never enter", "do not enter", "avoid")

# Words a session takes besides directives.
SESSION_FORMS = (
    "step",
    "run",
    "run {number} steps",
    "yes",
    "no",
    "yes please",
    "no thanks",
    "that's right",
    "that's wrong",
)
NUMBERS = ("one", "two", "three", "four", "five", "six", "seven", "eight", "nine", "ten")
ORDINALS = ("first", "second", "third", "last", "previous")

REMOVALS = (
    "forget the last rule",
    "forget that",
    "forget it",
    "undo that",
    "forget rule {number}",
    "remove rule {number}",
    "forget the {ordinal} rule",
    "drop the {ordinal} rule",
    "forget the {topic} rule",
    "forget the rule about {topic}",
    "forget the one about {topic}",
    "remove the {topic} rule",
    "cancel the {topic} rule",
    "scratch the rule about {topic}",
    "the {topic} rule can go",
    "never mind the {topic} rule",
    "cancel that rule",
    "forget everything",
    "forget all the rules",
)
QUESTIONS = (
    "why",
    "why did you do that",
    "why not the {item}",
    "why not {item}",
    "why didn't you use the {item}",
    "why did you skip the {item}",
    "what will you do next",
    "what are the rules",
    "what are you doing",
    "explain your plan",
    "what's the plan",
)

# The kitchen interpreter's forms. {want} and {avoid} are the lead-ins of a wish and of a
# prohibition; {thing} is what a rule is about (an item, a property, a shelf's ingredients).
WANT = (
    "let's make",
    "let's have",
    "let's cook",
    "let's do",
    "let's go for",
    "let's start with",
    "we'll start with",
    "i want",
    "i'd like",
    "i would like",
    "i'd love",
    "i feel like",
    "could we have",
    "can we have",
    "we want",
    "make me",
    "please make",
    "how about",
)
AVOID = (
    "don't use",
    "don't make",
    "don't cook",
    "don't add",
    "don't give me",
    "please don't use",
    "never use",
    "never add",
    "i don't want",
    "we don't want",
    "no",
    "no more",
    "without",
    "nothing",
    "avoid",
    "skip",
    "leave out",
    "stop using",
    "i can't have",
    "i cannot eat",
    "i hate",
    "i really dislike",
    "i'm allergic to",
)
THINGS = (
    "anything with {item}",
    "anything with {property}",
    "anything {adjective}",
    "something {adjective}",
    "the {item}",
    "any {item}",
    "any {property}",
    "{item}",
    "{property}",
    "any ingredients from the {shelf} shelf",
    "anything from the {shelf} shelf",
    "anything off the {shelf} shelf",
)
KITCHEN_FORMS = (
    "{want} something {adjective}",
    "{want} something {adjective} and {adjective}",
    "{want} something with {item}",
    "{want} the {dish}",
    "{want} {dish}",
    "{want} a {dish}",
    "{want} the {dish} first and then the {dish}",
    "{want} the {dish} first and then let's make the {dish}",
    "{want} the {dish} first then let's make the {dish}",
    "{want} {dish} first then the {dish}",
    "first {want} the {dish} and then the {dish}",
    "first let's make {dish} then a {dish}",
    "{dish} first and then the {dish}",
    "{dish} first then {dish}",
    "first {dish} then {dish}",
    "make the {dish} after the {dish} please",
    "let's not make the {dish} first",
    "don't make the {dish} first",
    "{avoid} {thing}",
    "{avoid} {thing} please",
    "keep it {property} free",
    "{property} free please",
    "i'm not in the mood for {dish}",
    "i am vegan",
    "i'm vegan",
    "i'm not vegan",
    "you make the {dish}",
    "you make the rest of the {dish}",
    "you cook the {dish}",
    "you do the {dish}",
    "you handle the {dish}",
    "i'll make the {dish}",
    "i'll do the {dish}",
    "let me make the {dish}",
    "you make the {dish} and i'll make the {dish}",
    "don't help me",
    "i'll do it myself",
    "gather the {item}",
    "get the {item}",
    "bring me the {item}",
    "you add the {item} to the {container}",
    "pour the {item} into the {container}",
    "put the {item} in the {container}",
    "i turn on the {appliance}",
    "turn on the {appliance}",
    "the {dish} is complete",
    "the {dish} is done",
)

_SLOT = re.compile(r"\{(\w+)\}")
# What each form weighs in the language model's counts, in all (Witten–Bell discounting counts
# the kinds of words after a context, so the counts should not all be fractions).
FORM_WEIGHT = 100.0
FILLER_WEIGHT = 10.0  # each of a form's five sentences with words before or after it


def _spoken(phrase: str) -> str:
    """A name as it is said: lower case, hyphens and underscores as spaces."""
    return " ".join(re.sub(r"[^a-z' ]", " ", phrase.lower().replace("-", " ").replace("_", " ")).split())


def expand(
    templates: tuple[str, ...] | list[str],
    slots: dict[str, list[str]],
    weights: dict[str, float] | None = None,
) -> list[tuple[str, float]]:
    """Every sentence of every template, each slot filled with each of its names in turn. Each
    template weighs FORM_WEIGHT in all, shared among its sentences by the product of their names'
    weights (1 unless given): a form with two slots is no likelier than one with none, though it
    has hundreds of sentences. A template whose slot has no names is left out."""
    weights = weights or {}
    sentences = []
    for template in templates:
        names = [slots.get(slot, []) for slot in _SLOT.findall(template)]
        if any(not n for n in names):
            continue
        total = 1.0
        for choices in names:
            total *= sum(weights.get(name, 1.0) for name in choices)
        parts = _SLOT.split(template)
        for choice in itertools.product(*names):
            filled = [choice[i // 2] if i % 2 else part for i, part in enumerate(parts)]
            weight = FORM_WEIGHT / total
            for name in choice:
                weight *= weights.get(name, 1.0)
            sentences.append((" ".join("".join(filled).split()), weight))
    return sentences


def _weights(*tables: dict[str, tuple[str, ...]]) -> dict[str, float]:
    """Each thing as likely as any other, however many names it has: a name's weight is one over
    its thing's number of names, scaled so the names' weights average one."""
    shares: dict[str, float] = {}
    for table in tables:
        for names in table.values():
            spoken = {_spoken(n) for n in names}
            for name in spoken:
                shares[name] = shares.get(name, 0.0) + 1.0 / len(spoken)
    mean = sum(shares.values()) / max(len(shares), 1)
    return {name: share / mean for name, share in shares.items()}


def _flatten(templates: tuple[str, ...] | list[str], slots: dict[str, list[str]], into: str) -> list[str]:
    """Templates with the lead-in slot `into` replaced by each of its phrases (kept as text)."""
    out = []
    for template in templates:
        if "{" + into + "}" in template:
            out += [template.replace("{" + into + "}", phrase) for phrase in slots[into]]
        else:
            out.append(template)
    return out


# Said before or after any form; each form is said with each of them once, its slots filled with
# their first names (a trigram model only needs the words that meet).
BEFORE_ANY = ("please", "could you", "can you", "i think", "okay", "and", "now", "so")
AFTER_ANY = ("please", "for me", "today", "this morning", "then", "now", "thanks")


def _cue_forms() -> list[str]:
    """Forms made of the interpreter's own cue words (tmo.language.directives and .negation), so
    that every way it knows to say no, take back or hand over can be heard."""
    cues = sorted(NEGATING - {"none", "nor", "neither"}) + [" ".join(p) for p in NEGATING_PHRASES]
    forms = [f"{cue} {{thing}}" for cue in cues] + [
        f"i {cue} {{thing}}" for cue in ("hate", "dislike", "avoid")
    ]
    forms += [f"{{item}} {after}" for after in sorted(NEGATING_AFTER)]
    forms += [f"{{property}} {after}" for after in sorted(NEGATING_AFTER)]
    forms += [f"i {verb} {{thing}}" for verb in sorted(_WANT)]
    forms += [f"i'd {verb} {{thing}}" for verb in ("like", "love", "prefer")]
    for verb in sorted(_FORGET | _REMOVE):
        forms += [
            f"{verb} the {{topic}} rule",
            f"{verb} that",
            f"{verb} that rule",
            f"{verb} rule {{number}}",
        ]
        forms += [
            f"{verb} the {{ordinal}} rule",
            f"{verb} the {{ordinal}} one",
            f"{verb} the rule about {{topic}}",
        ]
    forms += [f"let's {phrase} {{topic}}" for phrase in _LET_GO] + [
        f"{phrase} {{topic}}" for phrase in _LET_GO
    ]
    forms += [f"{verb} the {{item}}" for verb in sorted(_GATHER)]
    forms += [f"{verb} the {{item}} into the {{container}}" for verb in sorted(_POUR)]
    forms += [f"you {verb} the {{dish}}" for verb in sorted(_MAKE)]
    forms += [f"i'll {verb} the {{dish}}" for verb in sorted(_MAKE)]
    forms += [f"the {{dish}} is {done}" for done in sorted(_DONE)]
    forms += ["tell me how to make the {dish}", "show me how to make the {dish}", "you do everything"]
    return forms


def _with_fillers(templates: list[str], slots: dict[str, list[str]]) -> list[tuple[str, float]]:
    firsts = {slot: names[:1] for slot, names in slots.items()}
    plain = [sentence for sentence, _ in expand(templates, firsts)]
    return [
        *((f"{before} {s}", FILLER_WEIGHT) for s in plain for before in BEFORE_ANY[:2]),
        *((f"{s} {after}", FILLER_WEIGHT) for s in plain for after in AFTER_ANY[:2]),
        *(
            (f"{BEFORE_ANY[i % len(BEFORE_ANY)]} {s} {AFTER_ANY[i % len(AFTER_ANY)]}", FILLER_WEIGHT)
            for i, s in enumerate(plain)
        ),
    ]


def _names(table: dict[str, tuple[str, ...]]) -> list[str]:
    """Every name in a table of things and their names, as said."""
    return sorted({_spoken(name) for names in table.values() for name in names})


def lexicon_forms(lexicon) -> list[tuple[str, float]]:
    """The kitchen interpreter's sentence forms, with the lexicon's names in their slots."""
    slots = {
        "item": _names(lexicon.items),
        "dish": _names(lexicon.dishes) + [_spoken(n) for n in lexicon.main_names],
        "property": _names(lexicon.properties) + _names(lexicon.negated_properties),
        "adjective": sorted({_spoken(lexicon.property_phrase(p)) for p in lexicon.properties}),
        "shelf": _names(lexicon.shelves),
        "appliance": _names(lexicon.appliances),
        "container": sorted({_spoken(c) for c in lexicon.containers}),
        "number": list(NUMBERS),
        "ordinal": list(ORDINALS),
    }
    slots["topic"] = slots["property"] + slots["item"] + slots["dish"]
    slots["want"], slots["avoid"] = list(WANT), list(AVOID)
    slots["thing"] = list(THINGS)
    # Lead-ins and things are phrases, not names: put them in first, then expand the names.
    templates = [*KITCHEN_FORMS, *_cue_forms()]
    for phrases in ("thing", "want", "avoid"):
        templates = _flatten(templates, slots, phrases)
    templates += [*REMOVALS, *QUESTIONS]
    weights = _weights(
        lexicon.items, lexicon.dishes, lexicon.properties, lexicon.negated_properties, lexicon.shelves
    )
    return expand(templates + list(SESSION_FORMS), slots, weights) + _with_fillers(templates, slots)


def phrasebook_forms(book: Phrasebook) -> list[tuple[str, float]]:
    """A phrasebook reader's forms (tmo.language.phrasebook), with the book's phrases in the slots."""
    actions, conditions, regions = _names(book.actions), _names(book.conditions), _names(book.regions)
    negations = [_spoken(n) for n in NEGATIONS] + ["don't", "you can't", "you must not"]
    templates = [
        *(f"{n} {{action}}" for n in negations),
        *(f"{n} {{action}} {{condition}}" for n in negations),
        *(f"{r} {{action}} {{condition}}" for r in RESTRICTIONS),
        "{action} only {condition}",
        *(f"{n} {{action}} {e} {{condition}}" for n in ("never", "don't") for e in EXCEPTIONS),
        *(f"{k} {{region}}" for k in KEEP_OUT),
        "{action}",
        "{action} {condition}",
    ]
    slots = {
        "action": actions,
        "condition": conditions,
        "region": regions,
        "item": actions,
        "topic": sorted({w for p in actions + regions for w in p.split()}),
        "number": list(NUMBERS),
        "ordinal": list(ORDINALS),
    }
    sentences = expand(templates + list(REMOVALS) + list(QUESTIONS) + list(SESSION_FORMS), slots)
    return sentences + [(_spoken(e), FORM_WEIGHT) for e in book.examples]


def task_lexicon_forms(lexicon) -> list[tuple[str, float]]:
    """A task lexicon's (tmo.language.words) forms: its actions, conditions and regions in the
    phrasebook's sentence forms."""
    by_kind: dict[str, dict[str, tuple[str, ...]]] = {"action": {}, "condition": {}, "region": {}}
    for concept in lexicon.concepts:
        if concept.kind in by_kind:
            table = by_kind[concept.kind]
            table[concept.key] = (*table.get(concept.key, ()), *concept.names)
    book = Phrasebook(by_kind["action"], by_kind["condition"], by_kind["region"], lexicon.examples)
    return phrasebook_forms(book)
