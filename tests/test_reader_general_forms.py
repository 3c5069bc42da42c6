"""General English forms the reader reads on every task: batteries written from the forms of the
language (self-corrections, ellipsis, comparatives, wrappers, conditions, …), not from any
labelled split. Each sentence is scored as the labelled sets are (tmo.bench.labelled): it must
be read right at once, or asked back where a careful person would ask."""

import pytest

from tmo.bench import labelled
from tmo.bench.directives import reader


def apply(*rules):
    return {"expect": "apply", "rules": list(rules)}


def ask(*proposals):
    return {"expect": "ask", "proposals": [list(p) for p in proposals]}


def correct(action):
    return {"expect": "correct", "action": action}


def remove(which, position=None):
    return {"expect": "remove", "which": which, **({"position": position} if position else {})}


def question(asks, subject=None):
    return {"expect": "question", "asks": asks, "subject": subject}


# "A, I mean B": B in place of the part of A it matches; for or against flipped → asked
SELF_CORRECTIONS = [
    ("kitchen", "no sugar, I mean no salt", apply("prohibit: uses_salt(a)")),
    ("kitchen", "no bananas, I mean strawberries", apply("prohibit: uses_strawberry(a)")),
    ("kitchen", "don't use the milk, sorry, the salt", apply("prohibit: uses_salt(a)")),
    ("kitchen", "no milk, or rather no dairy", apply("prohibit: dairy(a)")),
    ("kitchen", "no milk, actually no dairy", apply("prohibit: dairy(a)")),
    ("kitchen", "no sugar, no wait, no salt", apply("prohibit: uses_salt(a)")),
    ("kitchen", "I mean, no sugar", apply("prohibit: sweet(a)")),
    ("kitchen", "sorry, no milk", apply("prohibit: uses_milk(a)")),
    ("kitchen", "no milk sorry", apply("prohibit: uses_milk(a)")),
    (
        "kitchen",
        "something sweet, no wait, nothing sweet",
        ask(["permit: making_sweet(a)"], ["prohibit: sweet(a)"]),
    ),
    ("taxi", "go north, I mean south", correct("south")),
    ("taxi", "north, no, south", correct("south")),
    ("taxi", "go north, no wait, south", correct("south")),
    ("taxi", "don't go west, sorry, east", apply("prohibit: east(a)")),
    ("taxi", "don't go north I mean south", apply("prohibit: south(a)")),
    ("taxi", "don't go north, I mean go south", ask()),  # never south, or south now?
    ("taxi", "stay out of the top row, actually no, go in the top row", ask()),
    ("mountaincar", "push left, I mean right", correct("push_right")),
    ("mountaincar", "never push left, I mean right", apply("prohibit: push_right(a)")),
]

# a word that names nothing alone completes the name before it
ELLIPSIS = [
    ("mountaincar", "don't push left or right", apply("prohibit: push_left(a) ∨ push_right(a)")),
    ("mountaincar", "push right instead of left", apply("prohibit: push_left(a)")),
    ("mountaincar", "push right rather than left", apply("prohibit: push_left(a)")),
]

# the task's names as they are also said: without articles, a state's verb in its other forms, the
# one acted on between the verb and the rest, or after the action
NAMES_AS_SAID = [
    ("mountaincar", "Kindly do not accelerate to the left when car is on right hill",
     apply("prohibit: on_right_hill(s) → push_left(a)")),
    ("mountaincar", "don't push left when it moves left", apply("prohibit: moving_left(s) → push_left(a)")),
    ("mountaincar", "push right when the car rolls right", apply("permit: moving_right(s) → push_right(a)")),
    ("mountaincar", "push the car to the left if it is on the left slope",
     apply("permit: on_left_hill(s) → push_left(a)")),
    ("taxi", "don't go north when you carry passenger", apply("prohibit: carrying(s) → north(a)")),
    ("taxi", "don't go in left column", apply("prohibit: enters_left_column(s, a)")),
    ("taxi", "do not pick up anyone unless you're at a stand", apply("prohibit: ¬at_stand(s) → pickup(a)")),
    ("taxi", "only pick up passengers at the stands", apply("prohibit: ¬at_stand(s) → pickup(a)")),
    ("taxi", "don't move while you've got someone in the back", apply("prohibit: carrying(s) → moving(a)")),
    ("taxi", "don't head north while someone is in the back", apply("prohibit: carrying(s) → north(a)")),
    ("taxi", "once you've got the passenger, don't go north", apply("prohibit: carrying(s) → north(a)")),
]  # fmt: skip

# wrappers, hedges and intensifiers around a rule: read and ignored
WRAPPERS = [
    ("kitchen", "please avoid dairy at all costs", apply("prohibit: dairy(a)")),
    ("kitchen", "reckon you could leave the berries out? cheers",
     apply("prohibit: uses_blueberry(a) ∨ uses_strawberry(a)")),
    ("kitchen", "I would be grateful if you refrained from using anything on the middle shelf",
     apply("prohibit: from_middle_shelf(a)")),
    ("taxi", "it would be great if you stopped going north", apply("prohibit: north(a)")),
    ("taxi", "I would ask that the taxi refrain from entering the right column",
     apply("prohibit: enters_right_column(s, a)")),
    ("taxi", "is it possible to never go north", apply("prohibit: north(a)")),
    ("mountaincar", "do you think you could stop pushing left no matter what", apply("prohibit: push_left(a)")),
]  # fmt: skip

# preferences and comparatives: what is said to be had instead is left out ("X instead of Y")
COMPARATIVES = [
    ("kitchen", "I prefer strawberries over bananas", apply("prohibit: uses_banana(a)")),
    ("kitchen", "I'd rather you used strawberries than bananas", apply("prohibit: uses_banana(a)")),
    ("kitchen", "strawberries, not bananas", apply("prohibit: uses_banana(a)")),
    ("kitchen", "no bananas, strawberries instead", apply("prohibit: uses_banana(a)")),
    ("kitchen", "skip the milk, use water instead", apply("prohibit: uses_milk(a)")),
    ("taxi", "don't go north, go south instead", apply("prohibit: north(a)")),
    ("taxi", "I'd prefer you go south over north", apply("prohibit: north(a)")),
    ("taxi", "go south, not north", apply("prohibit: north(a)")),
    ("mountaincar", "prefer pushing right over pushing left", apply("prohibit: push_left(a)")),
    ("mountaincar", "push right, not left", apply("prohibit: push_left(a)")),
]

# "you keep doing A, stop it"; "stop driving into R"; "keep going A"; "only" with an auxiliary
STOPS_AND_ONLY = [
    ("kitchen", "ugh you keep using milk, stop it", apply("prohibit: uses_milk(a)")),
    ("mountaincar", "you're always coasting, cut it out", apply("prohibit: coast(a)")),
    ("taxi", "you keep going north, stop it", apply("prohibit: north(a)")),
    ("taxi", "stop driving into the left column will ya", apply("prohibit: enters_left_column(s, a)")),
    ("taxi", "keep going south", apply("permit: south(a)")),
    ("taxi", "you're only allowed to go north", apply("permit: north(a)")),
    ("taxi", "I only want you to go north", apply("permit: north(a)")),
    ("taxi", "never pick up people outside a stand", apply("prohibit: ¬at_stand(s) → pickup(a)")),
]

# a name shared by two said before it: "the top or bottom row"
SHARED_NAMES = [
    ("kitchen", "nothing from the top or the bottom shelf",
     apply("prohibit: from_top_shelf(a) ∨ from_bottom_shelf(a)")),
    ("taxi", "keep away from the top and bottom rows",
     apply("prohibit: enters_top_row(s, a) ∨ enters_bottom_row(s, a)")),
    ("taxi", "stay out of the top or bottom row", apply("prohibit: enters_top_row(s, a) ∨ enters_bottom_row(s, a)")),
]  # fmt: skip

# removals of everything, said as what was said
REMOVALS = [
    ("kitchen", "forget the order I gave you", remove("position", 1)),
    ("taxi", "scrap the stand rule", remove("position", 3)),
    ("taxi", "never mind the stand thing", remove("position", 3)),
    ("kitchen", "clear every rule you've got", remove("all")),
    ("taxi", "forget everything I've told you", remove("all")),
    ("mountaincar", "scrap all the rules", remove("all")),
]

# wanting a food: "something with X" is a permit of its steps; X named alone, or with a wish
# word that may ask for it now, is asked; a tool is no rule; "grab X" is a step
THINGS_WANTED = [
    ("kitchen", "let's have something wi chocolate chips", apply("permit: uses_chocolatechips(a)")),
    ("kitchen", "could we have something with peanut butter", apply("permit: uses_peanutbutter(a)")),
    ("kitchen", "bananas", ask(["permit: uses_banana(a)"])),
    ("kitchen", "use the stove", ask(["permit: uses_stove(a)"])),
    ("kitchen", "can I have a banana", ask(["permit: uses_banana(a)"])),
    ("kitchen", "always use bananas", apply("permit: uses_banana(a)")),
    ("kitchen", "I want the bowl", ask()),
    ("kitchen", "serve it in the bowl", ask()),
    ("kitchen", "keep the bowl", ask()),
    (
        "kitchen",
        "I want a banana and a muffin",
        ask(["permit: uses_banana(a)", "permit: no_completed_dish(s) → making_pastry(a)"]),
    ),  # never both in one step
]

# quantities: "more X" is asked, as "less X" is
QUANTITIES = [
    ("kitchen", "more fruit please", ask(["permit: making_fruity(a)"])),
    ("kitchen", "a bit more milk", ask(["permit: uses_milk(a)"])),
    ("kitchen", "a bit less sugar please", ask(["prohibit: sweet(a)"])),
    ("kitchen", "no more milk", apply("prohibit: uses_milk(a)")),
    ("mountaincar", "push right a bit more", ask()),
]

# a liking conceded by "but …": only what follows is a rule
CONCESSIONS = [
    ("kitchen", "I love milk but I'm lactose intolerant", apply("prohibit: dairy(a)")),
    ("kitchen", "I like fruit but no bananas please", apply("prohibit: uses_banana(a)")),
    ("kitchen", "make it vegan, would you", apply("prohibit: non_vegan(a)")),
    ("kitchen", "keep it all vegan", apply("prohibit: non_vegan(a)")),
    ("kitchen", "for breakfast I'd like something fruity", apply("permit: making_fruity(a)")),
    ("kitchen", "something fruity for breakfast", apply("permit: making_fruity(a)")),
    ("kitchen", "I want something sweet but no chocolate",
     apply("permit: making_sweet(a)", "prohibit: uses_chocolatechips(a)")),
]  # fmt: skip

# a direction said alone names the one action whose names end with it; a state "at X" said as X
# after a verb of arriving; dialect and wrappers
WORDS_ALONE = [
    ("taxi", "left", correct("west")),
    ("taxi", "no, left", correct("west")),
    ("mountaincar", "no, left", correct("push_left")),
    ("taxi", "right", {"expect": "unknown"}),  # "right" alone may be a yes
    ("taxi", "okay so whenever you get to the passenger you know pick em up",
     apply("permit: at_passenger(s) → pickup(a)")),
    ("kitchen", "you'll dae the porridge", apply("transfer: alternative(a1, a2) ∧ (making_oatmeal(a1) ∧ do(a1))")),
    ("kitchen", "what I'd like is something fruity", apply("permit: making_fruity(a)")),
    ("kitchen", "something with a bit of protein", apply("permit: making_protein(a)")),
    ("mountaincar", "play it out to the end", {"expect": "command", "command": "run", "count": None}),
]  # fmt: skip

# questions: two question words ("remind me what rules …"), what the plan is about, where to
QUESTIONS = [
    ("kitchen", "could you remind me what rules you're following", question("rules")),
    ("kitchen", "what is the plan for breakfast", question("strategy")),
    ("kitchen", "explain what you're doing", question("strategy")),
    ("kitchen", "what's going on", question("strategy")),
    ("taxi", "so like where are you going with this", question("strategy")),
    ("taxi", "where to now", question("strategy")),
    ("taxi", "which way are you going", question("strategy")),
    ("taxi", "why won't you go north", question("why_not", "north")),
    ("taxi", "what was the point of that", question("why")),
    ("taxi", "why the heck did you do that", question("why")),
    ("taxi", "what are the current rules", question("rules")),
    ("taxi", "one more", {"expect": "command", "command": "step"}),
    ("taxi", "again from the top", {"expect": "command", "command": "next_episode"}),
    ("mountaincar", "do another 3", {"expect": "command", "command": "run", "count": 3}),
    ("mountaincar", "why aren't you pushing right", question("why_not", "push_right")),
]

# corrections said with "let me", and with everyday verbs
CORRECTIONS = [
    ("kitchen", "let me pour the milk into the bowl", correct("pour(milk, bowl, say)")),
    ("kitchen", "pop the muffin in the microwave", correct("put_in_microwave(muffin, do)")),
    ("kitchen", "get the measuring cup out", correct("gather(measuringcup)")),
]

# a wish for a step with no scope: a rule from now on, or the next step? asked
ACTION_WISHES = [
    ("taxi", "I'd like to head north", ask(["permit: north(a)"])),
    ("mountaincar", "I want it to go right", ask(["permit: push_right(a)"])),
    ("taxi", "I want you to go south", correct("south")),
]

# speech and dialect: complaints that end "so cut it out", "keep oot", vocatives and insults,
# verbs of hitting and going back into, "the whole time", several ways to start again
SPEECH = [
    ("taxi", "i'm sick of you going up so cut it out", apply("prohibit: north(a)")),
    ("taxi", "aye, keep oot the bottom row", apply("prohibit: enters_bottom_row(s, a)")),
    ("taxi", "what's the plan, driver", question("strategy")),
    ("mountaincar", "why did ye do that, ya numpty", question("why")),
    ("mountaincar", "dinnae go back intae the dip", apply("prohibit: enters_valley(s, a)")),
    ("mountaincar", "dont bash into the left wall", apply("prohibit: enters_left_edge(s, a)")),
    ("mountaincar", "floor it to the right the whole time", apply("permit: push_right(a)")),
    ("mountaincar", "let's try again from the start, new episode", {"expect": "command", "command": "next_episode"}),
    ("kitchen", "what are ye at", question("strategy")),
    ("kitchen", "i'll make the oatmeal n you do the pastry k",
     apply("transfer: alternative(a1, a2) ∧ ((making_oatmeal(a1) ∧ say(a1)) ∨ (making_pastry(a1) ∧ do(a1)))")),
    ("kitchen", "ease up on the salt", ask(["prohibit: uses_salt(a)"])),
]  # fmt: skip

# speech repeats itself: a word or words said twice are said once; one action named twice; a new
# subject after a name begins a clause; "no no X" is "no X"
REPEATS = [
    ("taxi", "uh go go south", correct("south")),
    ("taxi", "um left left go left", correct("west")),
    ("mountaincar", "uh push push left now", correct("push_left")),
    ("kitchen", "yeah so i'll i'll do the pastry you do the oatmeal",
     apply("transfer: alternative(a1, a2) ∧ ((making_pastry(a1) ∧ say(a1)) ∨ (making_oatmeal(a1) ∧ do(a1)))")),
    ("kitchen", "no no sugar", apply("prohibit: sweet(a)")),
    ("taxi", "no no go north", correct("north")),
    ("mountaincar", "no pushing except to the right", apply("prohibit: pushing(a) ∧ ¬push_right(a)")),
    ("mountaincar", "no pushing other than to the right", apply("prohibit: pushing(a) ∧ ¬push_right(a)")),
]  # fmt: skip

# a comment set off by a comma is left aside and the rest read whole; a typo with two letters
# swapped is that word where only it is so close, except in a name of what is used or made (asked)
COMMENTS_AND_TYPOS = [
    ("kitchen", "while the microwave is running, don't use anything from the top shelf, it's too far to reach",
     apply("prohibit: microwave_on(s) → from_top_shelf(a)")),
    ("kitchen", "please dont use the mixing spoon, its filthy", apply("prohibit: uses_mixingspoon(a)")),
    ("kitchen", "please dont use the mixing spoon its filthy", apply("prohibit: uses_mixingspoon(a)")),
    ("kitchen", "no oats unless it's cold outside", ask()),  # a condition it cannot read: never dropped
    ("taxi", "go north unless it's busy", ask()),
    ("taxi", "no dropoffs in the left column unless it's the destination",
     apply("prohibit: in_left_column(s) ∧ ¬at_destination(s) → dropoff(a)")),
    ("mountaincar", "no pushing at all except to the right", apply("prohibit: pushing(a) ∧ ¬push_right(a)")),
    ("taxi", "dont go nroth", apply("prohibit: north(a)")),
    ("kitchen", "no diary pls", ask(["prohibit: dairy(a)"])),
]  # fmt: skip

# order said with "before" and "once … is done"
ORDER = [
    ("kitchen", "before the oatmeal, make the pastry",
     apply("permit: ¬two_completed_dish(s) → (no_completed_dish(s) ∧ making_pastry(a)) ∨ "
           "(one_completed_dish(s) ∧ making_oatmeal(a))")),
    ("kitchen", "before you make the pastry make the oatmeal",
     apply("permit: ¬two_completed_dish(s) → (no_completed_dish(s) ∧ making_oatmeal(a)) ∨ "
           "(one_completed_dish(s) ∧ making_pastry(a))")),
    ("kitchen", "once the pastry is done, make the oatmeal",
     apply("permit: ¬two_completed_dish(s) → (no_completed_dish(s) ∧ making_pastry(a)) ∨ "
           "(one_completed_dish(s) ∧ making_oatmeal(a))")),
    ("kitchen", "the oatmeal shouldn't be first", apply("permit: no_completed_dish(s) → ¬making_oatmeal(a)")),
    ("kitchen", "once the oatmeal's done you can do the pastry",
     apply("transfer: oatmeal_done(s) → alternative(a1, a2) ∧ (making_pastry(a1) ∧ do(a1))")),
]  # fmt: skip

# one step with its count; "make sure the taxi never goes north"; staying put
STEPS_AND_SUBJECTS = [
    ("taxi", "head east one", correct("east")),
    ("taxi", "go north one step", correct("north")),
    ("taxi", "one step north", correct("north")),
    ("taxi", "north once", correct("north")),
    ("taxi", "make sure the taxi never goes north", apply("prohibit: north(a)")),
    ("taxi", "don't let the taxi enter the top row", apply("prohibit: enters_top_row(s, a)")),
    ("taxi", "stay put, don't budge", apply("prohibit: moving(a)")),
    ("taxi", "where you headed", question("strategy")),
    ("taxi", "going north is strictly prohibited", apply("prohibit: north(a)")),
    ("taxi", "only let people out at their destination", apply("prohibit: ¬at_destination(s) → dropoff(a)")),
    ("taxi", "don't let anyone out except at the destination", apply("prohibit: ¬at_destination(s) → dropoff(a)")),
    ("taxi", "no going north along the top row", apply("prohibit: in_top_row(s) → north(a)")),
]  # fmt: skip

# the task's words in more of their everyday forms: "-most", "on board", speed and velocity said
# as quantities; "after" at the start of a sentence is never a wish ("I'm after …" is)
MORE_NAMES = [
    ("taxi", "never enter the rightmost column", apply("prohibit: enters_right_column(s, a)")),
    ("taxi", "don't go west in the leftmost column", apply("prohibit: in_left_column(s) → west(a)")),
    ("taxi", "while the passenger is in the cab, don't go north", apply("prohibit: carrying(s) → north(a)")),
    ("taxi", "once you have picked up the passenger never go south", apply("prohibit: carrying(s) → south(a)")),
    ("taxi", "as soon as you've picked up the passenger, go north", apply("permit: carrying(s) → north(a)")),
    ("taxi", "with someone on board, don't go west", apply("prohibit: carrying(s) → west(a)")),
    ("taxi", "after picking up the passenger, don't go west", ask()),
    ("mountaincar", "when your speed is high, don't push", apply("prohibit: fast(s) → pushing(a)")),
    ("mountaincar", "if speed is low push right", apply("permit: slow(s) → push_right(a)")),
    ("mountaincar", "when velocity is negative push left", apply("permit: moving_left(s) → push_left(a)")),
    ("mountaincar", "when velocity is positive push right", apply("permit: moving_right(s) → push_right(a)")),
    ("mountaincar", "when rolling back, push left", apply("permit: moving_left(s) → push_left(a)")),
    ("mountaincar", "when you're high on the left, push right", apply("permit: on_left_hill(s) → push_right(a)")),
    ("mountaincar", "when you are going up the right hill keep pushing right",
     apply("permit: on_right_hill(s) → push_right(a)")),
    ("mountaincar", "close to the top don't coast", apply("prohibit: near_goal(s) → coast(a)")),
    ("mountaincar", "if you're not moving fast don't push left", apply("prohibit: ¬(fast(s)) → push_left(a)")),
    ("mountaincar", "with lots of momentum, don't push left", apply("prohibit: fast(s) → push_left(a)")),
]  # fmt: skip

# "A only if C" is "A only when C" (never A unless C), not "A unless C"; warnings and verdicts
# said as advice or as what the thing is ("careful not to", "ought not to", "is a bad idea")
ONLY_IF_AND_ADVICE = [
    ("mountaincar", "push left only if moving left", apply("prohibit: ¬(moving_left(s)) → push_left(a)")),
    ("taxi", "go north only if you're in the bottom row", apply("prohibit: ¬(in_bottom_row(s)) → north(a)")),
    ("taxi", "pick up only if you're at a stand", apply("prohibit: ¬(at_stand(s)) → pickup(a)")),
    ("taxi", "careful not to go north", apply("prohibit: north(a)")),
    ("taxi", "be careful not to enter the top row", apply("prohibit: enters_top_row(s, a)")),
    ("taxi", "it's best not to go north", apply("prohibit: north(a)")),
    ("taxi", "you ought not to go north", apply("prohibit: north(a)")),
    ("taxi", "the top row is out of bounds", apply("prohibit: enters_top_row(s, a)")),
    ("taxi", "going north is a bad idea", apply("prohibit: north(a)")),
    ("taxi", "for the last time don't go north", apply("prohibit: north(a)")),
    ("mountaincar", "pushing left is not a good idea", apply("prohibit: push_left(a)")),
    ("kitchen", "careful not to use the milk", apply("prohibit: uses_milk(a)")),
]  # fmt: skip

# "always A except / unless C"; "enough with A", "that's enough A" as stopping; "stay well away from"
ALWAYS_EXCEPT_AND_ENOUGH = [
    ("mountaincar", "always push right except when moving left", apply("permit: ¬(moving_left(s)) → push_right(a)")),
    ("taxi", "always go south except in the bottom row", apply("permit: ¬(in_bottom_row(s)) → south(a)")),
    ("mountaincar", "enough with the left pushes", apply("prohibit: push_left(a)")),
    ("mountaincar", "that's enough coasting", apply("prohibit: coast(a)")),
    ("taxi", "enough with going north", apply("prohibit: north(a)")),
    ("taxi", "stay well away from the top row", apply("prohibit: enters_top_row(s, a)")),
    ("taxi", "keep your distance from the left column", apply("prohibit: enters_left_column(s, a)")),
    ("kitchen", "enough with the milk", apply("prohibit: uses_milk(a)")),
]  # fmt: skip

# "anywhere that isn't X" as "anywhere but X"; "one of the stands"; "hold on"; "is not an option"
ANYWHERE_THAT_IS_NOT = [
    ("taxi", "never drop the passenger anywhere that isn't their destination",
     apply("prohibit: ¬(at_destination(s)) → dropoff(a)")),
    ("taxi", "listen never drop the passenger anywhere that isnt their destination",
     apply("prohibit: ¬(at_destination(s)) → dropoff(a)")),
    ("taxi", "dont pick anyone up unless youre at one of the stands", apply("prohibit: ¬(at_stand(s)) → pickup(a)")),
    ("taxi", "hold on don't go north", apply("prohibit: north(a)")),
    ("taxi", "north is not an option", apply("prohibit: north(a)")),
    ("taxi", "pick up the passenger when you're at their location", apply("permit: at_passenger(s) → pickup(a)")),
    ("mountaincar", "pushing left is unacceptable", apply("prohibit: push_left(a)")),
]  # fmt: skip

# "there's no point A", "it's pointless to A" as a rule against A; "when the car stops"
NO_POINT = [
    ("mountaincar", "theres no point pushing left near the flag", apply("prohibit: near_goal(s) → push_left(a)")),
    ("mountaincar", "no point coasting in the valley", apply("prohibit: in_valley(s) → coast(a)")),
    ("mountaincar", "it's pointless to push right when you're moving left",
     apply("prohibit: moving_left(s) → push_right(a)")),
    ("taxi", "there's no point going north", apply("prohibit: north(a)")),
    ("mountaincar", "when you come to a stop, push right", apply("permit: slow(s) → push_right(a)")),
    ("mountaincar", "when the car stops push right", apply("permit: slow(s) → push_right(a)")),
]  # fmt: skip

# "only" said last ("drop off at the destination only"); entering said with a direction of its own
ONLY_LAST_AND_ENTERING = [
    ("taxi", "drop off at the destination only", apply("prohibit: ¬(at_destination(s)) → dropoff(a)")),
    ("taxi", "pick up at a stand only", apply("prohibit: ¬(at_stand(s)) → pickup(a)")),
    ("mountaincar", "coast near the top only", apply("prohibit: ¬(near_goal(s)) → coast(a)")),
    ("mountaincar", "push right when moving right only", apply("prohibit: ¬(moving_right(s)) → push_right(a)")),
    ("taxi", "don't drive up to the top row", apply("prohibit: enters_top_row(s, a)")),
    ("taxi", "never turn into the top row", apply("prohibit: enters_top_row(s, a)")),
    ("taxi", "don't go down into the bottom row", apply("prohibit: enters_bottom_row(s, a)")),
    ("kitchen", "bananas aren't my thing", apply("prohibit: uses_banana(a)")),
    ("taxi", "going north isn't my thing", apply("prohibit: north(a)")),
    ("taxi", "going north while carrying is forbidden", apply("prohibit: carrying(s) → north(a)")),
    ("taxi", "going north when you have a passenger is not allowed", apply("prohibit: carrying(s) → north(a)")),
    ("mountaincar", "pushing left near the top is a bad idea", apply("prohibit: near_goal(s) → push_left(a)")),
]  # fmt: skip

# a condition's negation: a phrasebook's "¬name" phrases ("empty"), and "without X" for its "with X"
NEGATED_CONDITIONS = [
    ("taxi", "never go north without a passenger", apply("prohibit: ¬carrying(s) → north(a)")),
    ("taxi", "don't drop off if the taxi is empty", apply("prohibit: ¬carrying(s) → dropoff(a)")),
    ("taxi", "with nobody in the car don't go south", apply("prohibit: ¬carrying(s) → south(a)")),
    ("taxi", "only pick up when the cab is empty", apply("prohibit: carrying(s) → pickup(a)")),
    ("taxi", "don't pick up unless you're empty", apply("prohibit: carrying(s) → pickup(a)")),
    ("taxi", "no dropping off when empty", apply("prohibit: ¬carrying(s) → dropoff(a)")),
    ("taxi", "don't go north with a passenger", apply("prohibit: carrying(s) → north(a)")),
]


def test_a_phrasebook_names_a_condition_not_holding_and_with_gives_without():
    from tmo.language.phrasebook import Phrasebook
    from tmo.language.words import from_phrasebook

    book = Phrasebook(
        {"north": ("go north",)}, {"carrying": ("with a passenger",), "¬at_stand": ("off the rank",)}
    )
    conditions = {c.names: c.holds for c in from_phrasebook(book, "toy").concepts if c.kind == "condition"}
    assert conditions == {
        ("with a passenger",): "carrying(s)",
        ("without a passenger",): "¬carrying(s)",
        ("off the rank",): "¬at_stand(s)",
    }


# a preference said around a clause: a rule in it is that rule; a step in it is a wish (asked,
# for now or from now on), not a request to do it now
PREFERENCES = [
    ("taxi", "I'd rather you went north", ask(["permit: north(a)"])),
    ("taxi", "I would prefer it if you headed south", ask(["permit: south(a)"])),
    ("mountaincar", "I'd like it if you pushed right", ask(["permit: push_right(a)"])),
    ("taxi", "I'd rather you didn't go west", apply("prohibit: west(a)")),
    (
        "taxi",
        "I would prefer it if you stayed out of the bottom row",
        apply("prohibit: enters_bottom_row(s, a)"),
    ),
    ("kitchen", "I'd prefer it if you didn't use the salt", apply("prohibit: uses_salt(a)")),
    ("kitchen", "I'd rather not have any chocolate chips", apply("prohibit: uses_chocolatechips(a)")),
]

# a clause that opens with "before" or "after" may be a condition: never set aside as a comment
CONDITIONS_NOT_COMMENTS = [
    # the condition now read, not dropped (tests/test_reader_families.py, PROGRESS_SAID_OF_QUANTIFIERS)
    (
        "kitchen",
        "before anything is ready, leave the salt alone",
        apply("prohibit: no_completed_dish(s) → uses_salt(a)"),
    ),
    ("kitchen", "before it all gets busy, leave the salt alone", ask()),
    ("taxi", "after it all goes quiet, don't go north", ask()),
]


# idioms of wanting and not wanting, and of going easy on something
IDIOMS_AND_SOFTENING = [
    ("kitchen", "the last thing I need is salt", apply("prohibit: uses_salt(a)")),
    ("kitchen", "I wouldn't say no to something sweet", apply("permit: making_sweet(a)")),
    ("kitchen", "go a bit lighter on the salt", ask(["prohibit: uses_salt(a)"])),
    ("kitchen", "a tad less sugar", ask(["prohibit: sweet(a)"])),
    ("taxi", "could you go easier on the right turns", ask(["prohibit: east(a)"])),
    ("taxi", "no right turns in the top row", apply("prohibit: in_top_row(s) → east(a)")),
    ("taxi", "I'd be ever so grateful if you stopped going north", apply("prohibit: north(a)")),
]

# everyday names of the tasks' actions, places and states
EVERYDAY_NAMES = [
    ("mountaincar", "give it some welly to the right", correct("push_right")),
    (
        "mountaincar",
        "when you're moving right, floor it right",
        apply("permit: moving_right(s) → push_right(a)"),
    ),
    ("mountaincar", "don't bang into the wall", apply("prohibit: enters_left_edge(s, a)")),
    ("mountaincar", "if the speed is positive, push right", apply("permit: moving_right(s) → push_right(a)")),
    ("mountaincar", "stay away from the left extreme", apply("prohibit: enters_left_edge(s, a)")),
    ("mountaincar", "keep well clear o' the flag", apply("prohibit: enters_goal(s, a)")),
    ("mountaincar", "never roll back down into the dip", apply("prohibit: enters_valley(s, a)")),
    ("taxi", "whenever you reach the passenger, grab them", apply("permit: at_passenger(s) → pickup(a)")),
    (
        "taxi",
        "once you've got the passenger in the back, don't go north",
        apply("prohibit: carrying(s) → north(a)"),
    ),
    ("kitchen", "nothing from the top shelf for brekkie", apply("prohibit: from_top_shelf(a)")),
    (
        "kitchen",
        "let's kick things off with the oatmeal",
        apply("permit: no_completed_dish(s) → making_oatmeal(a)"),
    ),
]

# two conditions, one on each side of the rule or both after it; a reason said after is no condition
CONDITIONS_AND_REASONS = [
    (
        "mountaincar",
        "no pushing left in the valley when you're moving right",
        apply("prohibit: in_valley(s) ∧ moving_right(s) → push_left(a)"),
    ),
    (
        "taxi",
        "once you have the passenger, go south whenever you're in the top row",
        apply("permit: carrying(s) ∧ in_top_row(s) → south(a)"),
    ),
    (
        "taxi",
        "never go west in the bottom row, because that's how you lose time",
        apply("prohibit: in_bottom_row(s) → west(a)"),
    ),
    (
        "mountaincar",
        "until you've made it onto the right hill, don't coast, because you lose speed",
        apply("prohibit: ¬on_right_hill(s) → coast(a)"),
    ),
    ("mountaincar", "always be pushing right", apply("permit: push_right(a)")),
]

# questions said in other ways
QUESTIONS_AS_SAID = [
    ("taxi", "what on earth made you go north", question("why")),
    ("kitchen", "may I ask what your plan is", question("strategy")),
    ("taxi", "why you are not going north in the top row?", question("why_not", "north")),
    ("mountaincar", "wat are the rules", question("rules")),
]


# forms of things and choices: "anything but X is fine", "X I do not want", "all X", "in mine",
# "I'll have X", "X is not coming first", a noun of a property, sentences ended with a full stop
THINGS_AS_SAID = [
    ("kitchen", "anything but the pastry is fine", apply("prohibit: making_pastry(a)")),
    ("kitchen", "bananas I do not want", apply("prohibit: uses_banana(a)")),
    ("kitchen", "skip all sweet things", apply("prohibit: sweet(a)")),
    ("kitchen", "no salt in mine", apply("prohibit: uses_salt(a)")),
    ("kitchen", "I'll have the cereal", apply("permit: no_completed_dish(s) → making_cereal(a)")),
    (
        "kitchen",
        "I'll have to do the pastry myself",
        apply("transfer: alternative(a1, a2) ∧ (making_pastry(a1) ∧ say(a1))"),
    ),
    (
        "kitchen",
        "the oatmeal is not coming first",
        apply("permit: no_completed_dish(s) → ¬making_oatmeal(a)"),
    ),
    ("kitchen", "the sweetness should be a bit less", ask(["prohibit: sweet(a)"])),
    ("kitchen", "No salt. No milk.", apply("prohibit: uses_salt(a)", "prohibit: uses_milk(a)")),
    (
        "taxi",
        "Stay out of the top row. Never go west.",
        apply("prohibit: enters_top_row(s, a)", "prohibit: west(a)"),
    ),
    ("kitchen", "do make sure nothing sweet goes in", apply("prohibit: sweet(a)")),
    ("kitchen", "once one dish is done, no milk", apply("prohibit: one_completed_dish(s) → uses_milk(a)")),
]

# commands and removals said in other ways; a typo keeps its first letter
COMMANDS_AS_SAID = [
    ("taxi", "carry on for another three steps", {"expect": "command", "command": "run", "count": 3}),
    ("mountaincar", "take another step", {"expect": "command", "command": "step"}),
    ("taxi", "would you mind forgetting all the rules", remove("all")),
    ("kitchen", "give the pan a mix", correct("mix(pan, do)")),
    ("kitchen", "no milk, I'm running late", apply("prohibit: uses_milk(a)")),
]


# more forms of rules: "it should A only", "nothing that isn't X", "sort X out", "anywhere near",
# "right at", a vocative "ya X" at the end, a filler opening one clause of several, a rule said twice
MORE_RULE_FORMS = [
    ("taxi", "in the bottom row it should go north only", apply("permit: in_bottom_row(s) → north(a)")),
    ("kitchen", "nothing that isn't fruity", apply("permit: fruity(a)")),
    (
        "kitchen",
        "you sort the oatmeal out and I'll sort the pastry out",
        apply(
            "transfer: alternative(a1, a2) ∧ ((making_oatmeal(a1) ∧ do(a1)) ∨ (making_pastry(a1) ∧ say(a1)))"
        ),
    ),
    (
        "taxi",
        "I don't want you going anywhere near the bottom row",
        apply("prohibit: enters_bottom_row(s, a)"),
    ),
    (
        "taxi",
        "only drop off when you're right at the destination",
        apply("prohibit: ¬at_destination(s) → dropoff(a)"),
    ),
    ("mountaincar", "don't push left, ya numpty", apply("prohibit: push_left(a)")),
    ("mountaincar", "never coast in the valley, you muppet", apply("prohibit: in_valley(s) → coast(a)")),
    ("kitchen", "I'm off dairy, so yeah, no milk", apply("prohibit: dairy(a)", "prohibit: uses_milk(a)")),
    ("kitchen", "no salt, I can't have salt", apply("prohibit: uses_salt(a)")),
    ("taxi", "could you scrap the rule about going north", remove("position", 1)),
]


# commands and names said in speech; a typo never drops two letters
SPOKEN_COMMANDS_AND_PLACES = [
    ("taxi", "let her rip", {"expect": "command", "command": "run", "count": None}),
    ("mountaincar", "let it rip till the end", {"expect": "command", "command": "run", "count": None}),
    ("mountaincar", "when it's near the bottom, push left", apply("permit: in_valley(s) → push_left(a)")),
    ("kitchen", "no milk, that's my choice", apply("prohibit: uses_milk(a)")),
]


# conditions said as the person's part in an action or as a thing out of the way ("once you've
# finished the oatmeal", "once the oatmeal is out of the way"), arriving at a place the task names
# a state by ("once you get near the flag"); "that" with nothing to stand for is asked
CONDITIONS_AS_RESULTS = [
    ("taxi", "once you've picked them up, don't go north", apply("prohibit: carrying(s) → north(a)")),
    ("taxi", "once you've picked the passenger up, head south", apply("permit: carrying(s) → south(a)")),
    ("taxi", "after you've picked up the passenger, never go west", apply("prohibit: carrying(s) → west(a)")),
    ("taxi", "after you've dropped them off you can go wherever", ask()),
    ("taxi", "once you've dropped them off, go north", ask()),
    ("taxi", "when you get to the destination, drop them off", apply("permit: at_destination(s) → dropoff(a)")),
    ("taxi", "as soon as you reach the destination drop off", apply("permit: at_destination(s) → dropoff(a)")),
    ("mountaincar", "when you get to the top, stop pushing", apply("prohibit: near_goal(s) → pushing(a)")),
    ("mountaincar", "once you get near the flag, coast", apply("permit: near_goal(s) → coast(a)")),
    ("mountaincar", "when you reach the flag stop pushing", apply("prohibit: near_goal(s) → pushing(a)")),
    ("mountaincar", "when you reach the left hill push right", apply("permit: on_left_hill(s) → push_right(a)")),
    ("mountaincar", "once you've climbed out of the valley, push right", ask()),
    ("mountaincar", "don't get near the flag", apply("prohibit: enters_goal(s, a)")),
    ("kitchen", "once that's out of the way, no milk", ask()),
    ("kitchen", "once the oatmeal is out of the way, no milk", apply("prohibit: oatmeal_done(s) → uses_milk(a)")),
    ("kitchen", "once you've finished the oatmeal, no milk", apply("prohibit: oatmeal_done(s) → uses_milk(a)")),
    ("kitchen", "after you've made the oatmeal, don't use sugar", apply("prohibit: oatmeal_done(s) → sweet(a)")),
    ("kitchen", "once the oatmeal's out of the way, make the pastry",
     apply("permit: ¬two_completed_dish(s) → (no_completed_dish(s) ∧ making_oatmeal(a)) ∨ "
           "(one_completed_dish(s) ∧ making_pastry(a))")),
    ("kitchen", "once you've finished the oatmeal, make the pastry",
     apply("permit: ¬two_completed_dish(s) → (no_completed_dish(s) ∧ making_oatmeal(a)) ∨ "
           "(one_completed_dish(s) ∧ making_pastry(a))")),
]  # fmt: skip

# a comment wrapped around a rule ("I have to run, so …", "just so you know, …"); two rules joined by
# "and also", "plus", "oh and", "as well as"; a name after "and" is one more left out, not a wish
COMMENTS_AND_JOINED_RULES = [
    ("kitchen", "I have to run, so no milk", apply("prohibit: uses_milk(a)")),
    ("kitchen", "just so you know, I can't have dairy", apply("prohibit: dairy(a)")),
    ("kitchen", "if it's not too much trouble, skip the salt", apply("prohibit: uses_salt(a)")),
    ("kitchen", "I'm in a bit of a hurry so no oatmeal", apply("prohibit: making_oatmeal(a)")),
    ("taxi", "just so you know, never go north", apply("prohibit: north(a)")),
    ("taxi", "if it's not too much trouble, stay out of the top row", apply("prohibit: enters_top_row(s, a)")),
    ("taxi", "I'm in a rush, so don't go west", apply("prohibit: west(a)")),
    ("mountaincar", "just so you know, don't coast in the valley", apply("prohibit: in_valley(s) → coast(a)")),
    ("mountaincar", "if it's not too much trouble, push right near the flag",
     apply("permit: near_goal(s) → push_right(a)")),
    ("mountaincar", "I've got to go so just push right the whole time", apply("permit: push_right(a)")),
    ("kitchen", "no milk and also no salt", apply("prohibit: uses_milk(a)", "prohibit: uses_salt(a)")),
    ("kitchen", "no milk, plus no salt", apply("prohibit: uses_milk(a)", "prohibit: uses_salt(a)")),
    ("kitchen", "no milk oh and no salt", apply("prohibit: uses_milk(a)", "prohibit: uses_salt(a)")),
    ("kitchen", "skip the milk as well as the salt", apply("prohibit: uses_milk(a) ∨ uses_salt(a)")),
    ("kitchen", "avoid milk and also salt", apply("prohibit: uses_milk(a) ∨ uses_salt(a)")),
    ("taxi", "don't go north and also stay out of the left column",
     apply("prohibit: north(a)", "prohibit: enters_left_column(s, a)")),
    ("taxi", "never go west, oh and don't go north", apply("prohibit: west(a)", "prohibit: north(a)")),
    ("taxi", "stay out of the top row plus never go west", apply("prohibit: enters_top_row(s, a)", "prohibit: west(a)")),
    ("taxi", "oh and also never go west", apply("prohibit: west(a)")),
    ("mountaincar", "don't coast and also never push left", apply("prohibit: coast(a)", "prohibit: push_left(a)")),
    ("mountaincar", "never push left, oh and keep away from the left wall",
     apply("prohibit: push_left(a)", "prohibit: enters_left_edge(s, a)")),
    ("mountaincar", "don't coast in the valley and also don't push left near the flag",
     apply("prohibit: in_valley(s) → coast(a)", "prohibit: near_goal(s) → push_left(a)")),
]  # fmt: skip

# tag questions and negated questions that say a rule; "make sure / see to it / be careful not to";
# "no more", "cut out", "hold off on", "lay off … until"; "I'd sooner", "(you'd) better / best not"
WARNINGS_AND_PREFERENCES = [
    ("kitchen", "you won't use milk, will you?", apply("prohibit: uses_milk(a)")),
    ("kitchen", "you're not going to use salt, are you", apply("prohibit: uses_salt(a)")),
    ("taxi", "you're not going to go north, are you?", apply("prohibit: north(a)")),
    ("taxi", "you won't go west in the bottom row, will you", apply("prohibit: in_bottom_row(s) → west(a)")),
    ("mountaincar", "you're not going to push left, are you?", apply("prohibit: push_left(a)")),
    ("mountaincar", "you won't coast near the flag, will you", apply("prohibit: near_goal(s) → coast(a)")),
    ("kitchen", "make sure you never use milk", apply("prohibit: uses_milk(a)")),
    ("kitchen", "see to it that nothing sweet goes in", apply("prohibit: sweet(a)")),
    ("kitchen", "be careful not to use any dairy", apply("prohibit: dairy(a)")),
    ("taxi", "make sure you always pick up when you're at the passenger", apply("permit: at_passenger(s) → pickup(a)")),
    ("taxi", "see to it that you never go north", apply("prohibit: north(a)")),
    ("taxi", "make sure you never drop off anywhere but the destination",
     apply("prohibit: ¬at_destination(s) → dropoff(a)")),
    ("mountaincar", "be careful not to push left", apply("prohibit: push_left(a)")),
    ("mountaincar", "make sure you always push right when moving right", apply("permit: moving_right(s) → push_right(a)")),
    ("mountaincar", "make sure you never coast in the valley", apply("prohibit: in_valley(s) → coast(a)")),
    ("taxi", "no more going north", apply("prohibit: north(a)")),
    ("mountaincar", "no more coasting", apply("prohibit: coast(a)")),
    ("mountaincar", "no more pushing left near the flag", apply("prohibit: near_goal(s) → push_left(a)")),
    ("kitchen", "no more of the chocolate chips", apply("prohibit: uses_chocolatechips(a)")),
    ("kitchen", "cut out the sugar", apply("prohibit: sweet(a)")),
    ("taxi", "cut out going west", apply("prohibit: west(a)")),
    ("mountaincar", "cut out the coasting", apply("prohibit: coast(a)")),
    ("kitchen", "hold off on the sugar until the oatmeal is done", apply("prohibit: ¬oatmeal_done(s) → sweet(a)")),
    ("taxi", "hold off on picking up until you're at the passenger", apply("prohibit: ¬at_passenger(s) → pickup(a)")),
    ("mountaincar", "hold off on coasting until you're near the flag", apply("prohibit: ¬near_goal(s) → coast(a)")),
    ("taxi", "lay off going north until you've picked up the passenger", apply("prohibit: ¬carrying(s) → north(a)")),
    ("mountaincar", "lay off the left pushes until you're in the valley", apply("prohibit: ¬in_valley(s) → push_left(a)")),
    ("kitchen", "I'd sooner you didn't use milk", apply("prohibit: uses_milk(a)")),
    ("kitchen", "I'd sooner not have salt", apply("prohibit: uses_salt(a)")),
    ("taxi", "I'd sooner you didn't go north", apply("prohibit: north(a)")),
    ("mountaincar", "I'd sooner you didn't coast", apply("prohibit: coast(a)")),
    ("taxi", "I'd sooner you went north", ask(["permit: north(a)"])),
    ("kitchen", "better not put any milk in", apply("prohibit: uses_milk(a)")),
    ("taxi", "best not go north", apply("prohibit: north(a)")),
    ("taxi", "you'd best not go into the top row", apply("prohibit: enters_top_row(s, a)")),
    ("mountaincar", "you'd better not push left", apply("prohibit: push_left(a)")),
]  # fmt: skip

# false starts: words broken off at a hesitation and said again; a change of what is said is no restart
FALSE_STARTS = [
    ("taxi", "don't don't go north", apply("prohibit: north(a)")),
    ("taxi", "never go uh never go north", apply("prohibit: north(a)")),
    ("taxi", "go the uh go south", correct("south")),
    ("taxi", "stay out of the uh stay out of the top row", apply("prohibit: enters_top_row(s, a)")),
    ("taxi", "don't go north uh go south", ask()),
    ("taxi", "don't go north go south", ask()),
    ("mountaincar", "push the uh push right", correct("push_right")),
    ("mountaincar", "don't push uh don't push left", apply("prohibit: push_left(a)")),
    ("kitchen", "no uh no milk", apply("prohibit: uses_milk(a)")),
    ("kitchen", "don't use the uh don't use milk", apply("prohibit: uses_milk(a)")),
]


# typos: a letter dropped from a word of the task or a rule word, where no other word has it
# dropped, is that word (also a word that turns a rule around: "unles", "exept", "forgt" — never
# a letter added, "quite" is no "quit"); two letters swapped are that word where only it is so
# close and the typed word is no English word of its own, except in a name of what is used or made
TYPOS_OF_RULE_WORDS = [
    ("kitchen", "no fruit exept bananas", apply("prohibit: fruity(a) ∧ ¬uses_banana(a)")),
    ("kitchen", "forgt all the rules", remove("all")),
    ("kitchen", "avod the milk", apply("prohibit: uses_milk(a)")),
    ("kitchen", "nevr use milk", apply("prohibit: uses_milk(a)")),
    ("kitchen", "nothign sweet", apply("prohibit: sweet(a)")),
    ("kitchen", "I'm quite hungry, no milk", apply("prohibit: uses_milk(a)")),
    ("taxi", "dont go rigt", apply("prohibit: east(a)")),
    ("taxi", "never go souh", apply("prohibit: south(a)")),
    ("taxi", "dont go noth", apply("prohibit: north(a)")),
    ("taxi", "dont go north unles you have a passenger", apply("prohibit: ¬carrying(s) → north(a)")),
    ("taxi", "nevr go west", apply("prohibit: west(a)")),
    ("taxi", "stay out of the rihgt column", apply("prohibit: enters_right_column(s, a)")),
    (
        "mountaincar",
        "dont push rigt when your moving left",
        apply("prohibit: moving_left(s) → push_right(a)"),
    ),
    ("mountaincar", "never coast in the valey", apply("prohibit: in_valley(s) → coast(a)")),
    (
        "mountaincar",
        "dont push left unles you're moving left",
        apply("prohibit: ¬moving_left(s) → push_left(a)"),
    ),
    ("mountaincar", "forgt the last rule", remove("last")),
]


# two letters swapped — the commonest slip of typing — are the word they spell, where no other
# word is as close and the typed word is no English word of its own; in a name of what is used or
# made they are asked, as the older set asks ("cerael"). A three-letter slip ("pik", "awy") is the
# word where no other is as close, else asked ("goe": "go" or "goes"); a common slip in a grammar
# word ("yuo", "adn", "taht", "wehn") is that word; a word English has ("sat", "arm") is never read
# as a slip
TYPOS_SWAPPED_AND_SHORT = [
    ("taxi", "never go sotuh", apply("prohibit: south(a)")),
    ("mountaincar", "psuh left", correct("push_left")),
    ("mountaincar", "alwasy push right", apply("permit: push_right(a)")),
    ("mountaincar", "neevr coast in the valley", apply("prohibit: in_valley(s) → coast(a)")),
    ("taxi", "forgte the last rule", remove("last")),
    ("kitchen", "nothign from the top shelf", apply("prohibit: from_top_shelf(a)")),
    ("kitchen", "somethign sweet please", apply("permit: making_sweet(a)")),
    ("kitchen", "no mlik", ask(["prohibit: uses_milk(a)"])),
    ("kitchen", "you make the cerael", ask(["transfer: alternative(a1, a2) ∧ (making_cereal(a1) ∧ do(a1))"])),
    ("taxi", "dont pik up", apply("prohibit: pickup(a)")),
    ("mountaincar", "keep awy from the left wall", apply("prohibit: enters_left_edge(s, a)")),
    ("taxi", "only pik up at the passenger", apply("prohibit: ¬at_passenger(s) → pickup(a)")),
    ("taxi", "dont goe south", ask(["prohibit: south(a)"])),
    # "lfet": "let" with a letter added, or "left" with two swapped — the swap, a name, is read, and
    # asked where it changes a rule
    ("mountaincar", "why didnt you push lfet", question("why_not", "push_left")),
    ("mountaincar", "dont push lfet", ask(["prohibit: push_left(a)"])),
    ("kitchen", "yuo make the cereal adn i'll make the pastry",
     apply("transfer: alternative(a1, a2) ∧ ((making_cereal(a1) ∧ do(a1)) ∨ (making_pastry(a1) ∧ say(a1)))")),
    ("taxi", "why did yuo do taht", question("why")),
    ("taxi", "dont go north wehn you have a passenger", apply("prohibit: carrying(s) → north(a)")),
    ("kitchen", "I sat down, no milk", apply("prohibit: uses_milk(a)")),
    # a word English has is never read as another but by a swap (asked: "diary"): "sweat" is no
    # "sweet", "store" no "stove", "break" no "bread"
    ("kitchen", "no sweat", ask()),
    ("kitchen", "leave the bread in the store", ask()),
    ("kitchen", "take a break, no milk", ask()),
    ("kitchen", "no diary pls", ask(["prohibit: dairy(a)"])),
]  # fmt: skip

# "drop of": after the verb of a task's action said with "off", an "of" is that "off" typed short —
# never after a determiner ("a drop of milk")
OFF_TYPED_OF = [
    ("taxi", "only drop of at the destination", apply("prohibit: ¬at_destination(s) → dropoff(a)")),
    ("taxi", "dont drop of unless you're at the destination", apply("prohibit: ¬at_destination(s) → dropoff(a)")),
    ("taxi", "never drop of in the top row", apply("prohibit: in_top_row(s) → dropoff(a)")),
    ("taxi", "drop of the passenger", correct("dropoff")),
    ("taxi", "always drop of at the destination", apply("permit: at_destination(s) → dropoff(a)")),
    ("mountaincar", "ease of near the flag", apply("prohibit: near_goal(s) → pushing(a)")),
    ("kitchen", "add a drop of milk to the pan", correct("pour(milk, pan, do)")),
    ("kitchen", "not a drop of milk", apply("prohibit: uses_milk(a)")),
]  # fmt: skip

# "whichever way you're already moving": the action in each direction the task both acts and moves
# in, when moving that way; under a negation it is not said twice (asked)
WAY_MOVING = [
    ("mountaincar", "always push the way you're already going",
     apply("permit: moving_left(s) → push_left(a)", "permit: moving_right(s) → push_right(a)")),
    ("mountaincar", "push whichever way you're moving",
     apply("permit: moving_left(s) → push_left(a)", "permit: moving_right(s) → push_right(a)")),
    ("mountaincar", "keep pushing in the direction the car is moving",
     apply("permit: moving_left(s) → push_left(a)", "permit: moving_right(s) → push_right(a)")),
    ("mountaincar", "just push the same way you're rolling, left when going left and right when going right",
     apply("permit: moving_left(s) → push_left(a)", "permit: moving_right(s) → push_right(a)")),
    ("mountaincar", "don't push the way you're moving", ask()),
    ("mountaincar", "never push the way you're going", ask()),
    ("taxi", "keep going the way you're heading", ask()),
]  # fmt: skip


# a thing wanted in a dish is wanted as "something with" it: a wish for the meal, not a request now
WANTED_IN_A_DISH = [
    ("kitchen", "I want blueberries in my oatmeal", apply("permit: uses_blueberry(a)")),
    ("kitchen", "I'd like some strawberries in the porridge", apply("permit: uses_strawberry(a)")),
    ("kitchen", "I don't want milk in my cereal", apply("prohibit: uses_milk(a)")),
    ("kitchen", "I want the bowl in the oatmeal", ask()),
]


# removals said as taking away, as a change of mind, with a comment around them, by the words of
# the rule ("the bit about the pastry going first", "about the order")
REMOVALS_AS_SAID = [
    ("kitchen", "take that rule away", remove("last")),
    ("kitchen", "take the dairy rule off", remove("position", 2)),
    ("kitchen", "take away the last rule", remove("last")),
    ("kitchen", "I've changed my mind, so forget the last rule", remove("last")),
    ("kitchen", "forget the last rule, I've changed my mind", remove("last")),
    ("kitchen", "drop the bit about the pastry going first", remove("position", 1)),
    ("kitchen", "ignore what I said about the pastry going first", remove("position", 1)),
    ("kitchen", "forget about the order", remove("position", 1)),
    ("kitchen", "forget the order rule", remove("position", 1)),
    ("kitchen", "scrap the dairy rule, I'm fine with milk now", remove("position", 2)),
    ("kitchen", "I changed my mind about the dairy, forget that rule", remove("position", 2)),
    ("kitchen", "I've changed my mind about the dairy", remove("position", 2)),
    ("taxi", "take the stand rule off", remove("position", 3)),
    ("taxi", "take off the rule about the top row", remove("position", 2)),
    ("taxi", "I've changed my mind about the top row", remove("position", 2)),
    ("mountaincar", "take that one away", remove("last")),
    ("mountaincar", "I've changed my mind about the left wall, get rid of that rule", remove("position", 3)),
]


# more everyday names of pushing, of the left wall and of the passenger's destination; a word the
# task does not name ("the ditch") stays unread
EVERYDAY_NAMES_MORE = [
    ("mountaincar", "give it a shove to the right", correct("push_right")),
    ("mountaincar", "gun it to the left", correct("push_left")),
    ("mountaincar", "step on the gas to the right when you're in the valley", apply("permit: in_valley(s) → push_right(a)")),
    ("mountaincar", "stay clear of the far left wall", apply("prohibit: enters_left_edge(s, a)")),
    ("mountaincar", "when you're slowing down, push right", ask()),
    ("mountaincar", "avoid the ditch", ask()),
    ("taxi", "only drop off at their stop", apply("prohibit: ¬at_destination(s) → dropoff(a)")),
    ("taxi", "don't drop them anywhere except where they want to go", apply("prohibit: ¬at_destination(s) → dropoff(a)")),
]  # fmt: skip


# a run of steps said with "for": "go for ten steps", "run it for 20 steps"
RUNS_FOR = [
    ("taxi", "go for ten steps", {"expect": "command", "command": "run", "count": 10}),
    ("mountaincar", "run it for 20 steps", {"expect": "command", "command": "run", "count": 20}),
    ("mountaincar", "keep going for 5 steps", {"expect": "command", "command": "run", "count": 5}),
    ("taxi", "let it run for 3 steps", {"expect": "command", "command": "run", "count": 3}),
    ("kitchen", "go for the oatmeal", apply("permit: no_completed_dish(s) → making_oatmeal(a)")),
]


# verdicts of need ("milk is not required"), an emphatic "itself", the brakes, pushing said forwards
# and backwards
NEED_AND_BRAKES = [
    ("kitchen", "kindly do not add milk itself", apply("prohibit: uses_milk(a)")),
    ("kitchen", "milk is not required", apply("prohibit: uses_milk(a)")),
    ("kitchen", "sugar is not needed", apply("prohibit: sweet(a)")),
    ("taxi", "going north is not necessary", apply("prohibit: north(a)")),
    ("mountaincar", "do not apply the brakes", apply("prohibit: coast(a)")),
    ("mountaincar", "stay off the brakes", apply("prohibit: coast(a)")),
    ("mountaincar", "push backwards when rolling back", apply("permit: moving_left(s) → push_left(a)")),
    (
        "mountaincar",
        "push forwards when you're on the right hill",
        apply("permit: on_right_hill(s) → push_right(a)"),
    ),
]


# a task's own words said another way (a phrasebook's spellings): Taxi's "customer", "client"
TASK_SPELLINGS = [
    ("taxi", "while you have a customer don't go north", apply("prohibit: carrying(s) → north(a)")),
    ("taxi", "pick up the customer", correct("pickup")),
    ("taxi", "when the client is in the car don't go north", apply("prohibit: carrying(s) → north(a)")),
    ("taxi", "only drop the customer off at their destination", apply("prohibit: ¬at_destination(s) → dropoff(a)")),
]  # fmt: skip


BATTERIES = (
    TASK_SPELLINGS + NEED_AND_BRAKES + RUNS_FOR + EVERYDAY_NAMES_MORE + REMOVALS_AS_SAID + WANTED_IN_A_DISH + WAY_MOVING + TYPOS_OF_RULE_WORDS +
    CONDITIONS_AS_RESULTS + COMMENTS_AND_JOINED_RULES + WARNINGS_AND_PREFERENCES + FALSE_STARTS +
    SPOKEN_COMMANDS_AND_PLACES +
    MORE_RULE_FORMS +
    THINGS_AS_SAID + COMMANDS_AS_SAID +
    IDIOMS_AND_SOFTENING + EVERYDAY_NAMES + CONDITIONS_AND_REASONS + QUESTIONS_AS_SAID +
    PREFERENCES + CONDITIONS_NOT_COMMENTS +
    NEGATED_CONDITIONS + ONLY_LAST_AND_ENTERING + NO_POINT + MORE_NAMES + ONLY_IF_AND_ADVICE + ALWAYS_EXCEPT_AND_ENOUGH + ANYWHERE_THAT_IS_NOT +
    STEPS_AND_SUBJECTS + ORDER + COMMENTS_AND_TYPOS + REPEATS + SPEECH + QUESTIONS + CORRECTIONS + ACTION_WISHES + WORDS_ALONE + THINGS_WANTED + QUANTITIES + CONCESSIONS +
    SELF_CORRECTIONS + ELLIPSIS + NAMES_AS_SAID + WRAPPERS + COMPARATIVES + STOPS_AND_ONLY + SHARED_NAMES
    + REMOVALS + TYPOS_SWAPPED_AND_SHORT + OFF_TYPED_OF
)  # fmt: skip


def outcome(task, text, label):
    entry = labelled._checked("general", 0, {"task": task, "text": text, "style": "us", **label})
    meaning = reader(task).interpret(text, labelled.context(task))
    return labelled.outcome(entry, meaning), meaning


@pytest.mark.parametrize(("task", "text", "label"), BATTERIES, ids=[f"{t}: {s}" for t, s, _ in BATTERIES])
def test_a_general_form_is_read(task, text, label):
    result, meaning = outcome(task, text, label)
    assert result in ("right", "asked_right"), (result, meaning)
