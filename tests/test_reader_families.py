"""Families of English the reader reads on every task, each a battery written from the form of
the language (an interjected "no", a dish named alone, commands said in everyday words, one
speech act among comments, a rule taken back by the topic said beside it …), with variants no
labelled split holds. Scored as the labelled sets are (tmo.bench.labelled): right at once, or
asked back where a careful person would ask."""

import pytest
from tests.test_reader_general_forms import apply, ask, correct, outcome, question, remove

from tmo.bench import labelled
from tmo.bench.directives import reader
from tmo.language.meanings import Ambiguous


def command(name, count=None):
    return {"expect": "command", "command": name, "count": count}


def unknown():
    return {"expect": "unknown"}


# a "no" that opens the sentence before a rejection of the last step, or before who is to act,
# rejects what was done: it negates nothing after it
INTERJECTED_NO = [
    ("mountaincar", "no not that way go right", correct("push_right")),
    ("mountaincar", "no wrong way go left", correct("push_left")),
    ("mountaincar", "nah the other way, push left", correct("push_left")),
    ("taxi", "no not that way go north", correct("north")),
    ("taxi", "no that's wrong, go south", correct("south")),
    ("kitchen", "no you turn the stove on", correct("turn_on(stove, do)")),
    ("kitchen", "no I'll make the pastry", apply("transfer: alternative(a1, a2) ∧ (making_pastry(a1) ∧ say(a1))")),
    ("kitchen", "no you make the oatmeal", apply("transfer: alternative(a1, a2) ∧ (making_oatmeal(a1) ∧ do(a1))")),
    ("kitchen", "no we don't want milk", apply("prohibit: uses_milk(a)")),
    ("kitchen", "no milk", apply("prohibit: uses_milk(a)")),  # still a negation
    ("taxi", "no going north", apply("prohibit: north(a)")),
]  # fmt: skip

# a dish named alone, with no verb, no wish word and no scope: to start with, to make only, or a
# step? asked, never guessed
DISH_ALONE = [
    ("kitchen", "Muffin.", ask()),
    ("kitchen", "oatmeal", ask()),
    ("kitchen", "the cereal please", ask()),
    ("kitchen", "pie.", ask()),
    ("kitchen", "let's have cereal", apply("permit: no_completed_dish(s) → making_cereal(a)")),
    ("kitchen", "start with the oatmeal", apply("permit: no_completed_dish(s) → making_oatmeal(a)")),
    ("kitchen", "cereal then pastry",
     apply("permit: ¬two_completed_dish(s) → (no_completed_dish(s) ∧ making_cereal(a)) ∨ (one_completed_dish(s) ∧ making_pastry(a))")),
]  # fmt: skip

# commands in everyday words: to the end, one more, the episode again
EVERYDAY_COMMANDS = [
    ("taxi", "just keep going till youre finished", command("run")),
    ("taxi", "keep going until you've finished", command("run")),
    ("mountaincar", "carry on until you've finished the whole thing", command("run")),
    ("mountaincar", "keep running until the episode finishes", command("run")),
    ("mountaincar", "keep running until it finishes on its own", command("run")),
    ("kitchen", "Crack on to the end, mate.", command("run")),
    ("taxi", "crack on", command("step")),
    ("taxi", "press on", command("step")),
    ("mountaincar", "go on so, one more step", command("step")),
    ("taxi", "Reset it.", command("next_episode")),
    ("taxi", "restart it", command("next_episode")),
    ("mountaincar", "start it again", command("next_episode")),
    ("mountaincar", "Give it another go from the start.", command("next_episode")),
    ("taxi", "give it another try", command("next_episode")),
    ("taxi", "back to square one", command("next_episode")),
    ("kitchen", "reset it", unknown()),  # the kitchen's episode is a meal
    ("kitchen", "nothing from the top or the bottom shelf",
     apply("prohibit: from_top_shelf(a) ∨ from_bottom_shelf(a)")),  # "from the top" is no episode
]  # fmt: skip

# one clause that asks, commands, takes a rule back or gives a step, among clauses that read as no
# rule: that clause is what was said, the rest is why (a step only where nothing could be its
# condition)
ACT_AMONG_COMMENTS = [
    ("kitchen", "I've lost track because I was on the phone, so what's the plan from here?", question("strategy")),
    ("mountaincar", "I've been watching for ages and it keeps rocking about, so what exactly are you trying to do?",
     question("strategy")),
    ("taxi", "I'm a bit lost, so could you tell me which rules you're following at the moment?", question("rules")),
    ("mountaincar", "Before I add anything else, what rules are you following, because I've honestly forgotten?",
     question("rules")),
    ("kitchen", "That all looks fine to me and I've got to pop out, so just keep going until you've finished.",
     command("run")),
    ("taxi", "I'm off to make a cup of tea, so keep going till the end", command("run")),
    ("taxi", "This is taking ages and the meter is running, so start over", command("next_episode")),
    ("kitchen", "Right, the water's boiling now, so you pour the oats into the pan, and I'll watch the clock.",
     correct("pour(oats, pan, do)")),
    ("taxi", "None of this is working and it's only getting worse, so forget all the rules", remove("all")),
    ("taxi", "That last rule was a mistake, it's making the trip longer, so scratch it", remove("last")),
    # a condition beside a step is never set aside: asked or not understood, never the step alone
    ("taxi", "If you happen to be sitting where the passenger waits, go ahead and pick them up, there's no reason to wait.",
     ask()),
]  # fmt: skip

# "that rule", said after what it is about: the one rule in force about what was named, or asked
REMOVAL_BY_TOPIC = [
    ("taxi", "I was being daft earlier about not going north, there's nothing wrong with it, so forget that rule.",
     remove("position", 1)),
    ("taxi", "I was wrong about the stands, passengers can be picked up anywhere, so get rid of that rule.",
     remove("position", 3)),
    ("kitchen", "I know I said something about dairy, but we've got lactose-free milk now, so drop that rule.",
     remove("position", 2)),
    ("kitchen", "I've changed my mind about the protein thing, I'm not that hungry, so forget that rule.",
     remove("position", 3)),
    ("mountaincar", "Now that I think about it, the left wall isn't a problem, so you can forget that rule.",
     remove("position", 3)),
    ("kitchen", "I don't mind salt after all, so forget that rule", ask()),  # no rule about salt
]  # fmt: skip

# a state asked about, then what to do: "Moving left? Push left." — the state is the condition
STATE_ASKED_THEN_RULE = [
    ("mountaincar", "Moving left? Push left.", apply("permit: moving_left(s) → push_left(a)")),
    ("mountaincar", "Moving right? Don't push left.", apply("prohibit: moving_right(s) → push_left(a)")),
    ("mountaincar", "Near the flag? Coast.", apply("permit: near_goal(s) → coast(a)")),
    ("taxi", "Carrying? Don't go north.", apply("prohibit: carrying(s) → north(a)")),
    ("taxi", "In the top row? Don't go up.", apply("prohibit: in_top_row(s) → north(a)")),
]  # fmt: skip

# a thing named, then taken up again by "it", "that", "them": the pronoun is that thing
TOPIC_RESUMED = [
    ("taxi", "uh the top row just dont go in it", apply("prohibit: enters_top_row(s, a)")),
    ("taxi", "the bottom row, stay out of it", apply("prohibit: enters_bottom_row(s, a)")),
    ("mountaincar", "the left wall, keep away from it", apply("prohibit: enters_left_edge(s, a)")),
    ("kitchen", "the chocolate, leave it out", apply("prohibit: uses_chocolatechips(a)")),
    ("kitchen", "bananas, I can't stand them", apply("prohibit: uses_banana(a)")),
    ("kitchen", "i cant do gluten so uh yeah keep that out of everything", apply("prohibit: gluten(a)")),
    ("kitchen", "I can't be doing with milk, leave it out", apply("prohibit: uses_milk(a)")),
]  # fmt: skip

# spellings of Scots and other Englishes, an elided letter marked ("wi'", "wa'"), and idioms of
# not wanting ("can't be doing with", "can't stick", "can't abide")
SPELLINGS_AND_IDIOMS = [
    ("kitchen", "Nae salt in ma porridge, pal.", apply("prohibit: uses_salt(a)")),
    ("kitchen", "nae sugar in ma porridge", apply("prohibit: sweet(a)")),
    ("kitchen", "Ah cannae be doing wi' chocolate the day, leave it oot.", apply("prohibit: uses_chocolatechips(a)")),
    ("kitchen", "I can't abide bananas", apply("prohibit: uses_banana(a)")),
    ("kitchen", "I cannae stick eggs", apply("prohibit: uses_egg(a)")),
    ("kitchen", "You dae the porridge, and I'll see tae the pastry masel.",
     apply("transfer: alternative(a1, a2) ∧ ((making_oatmeal(a1) ∧ do(a1)) ∨ (making_pastry(a1) ∧ say(a1)))")),
    ("kitchen", "I'll see to the oatmeal myself", apply("transfer: alternative(a1, a2) ∧ (making_oatmeal(a1) ∧ say(a1))")),
    ("mountaincar", "Keep aff the left wa', eh.", apply("prohibit: enters_left_edge(s, a)")),
    ("mountaincar", "Dinnae push left when ye're gaun right.", apply("prohibit: moving_right(s) → push_left(a)")),
    ("mountaincar", "dinnae push right when ye're gaun left", apply("prohibit: moving_left(s) → push_right(a)")),
    ("taxi", "Dinnae go doon when ye've got somebody in.", apply("prohibit: carrying(s) → south(a)")),
]  # fmt: skip

# everyday names of a task's things and actions
EVERYDAY_NAMES_P4 = [
    ("kitchen", "No worries mate, just skip the choccy chips yeah?", apply("prohibit: uses_chocolatechips(a)")),
    ("kitchen", "no choccy", apply("prohibit: uses_chocolatechips(a)")),
    ("kitchen", "nothing that comes from animals", apply("prohibit: non_vegan(a)")),
    ("kitchen", "Grab me the measuring cup real quick.", correct("gather(measuringcup)")),
    ("mountaincar", "Hit the brakes.", correct("coast")),
    ("mountaincar", "slam on the brakes", correct("coast")),
    ("mountaincar", "Back off the gas, mate.", correct("coast")),
    ("mountaincar", "uh just let it roll a sec", correct("coast")),
    ("mountaincar", "never hit the brakes in the valley", apply("prohibit: in_valley(s) → coast(a)")),
    ("mountaincar", "dont hit the wall on the left", apply("prohibit: enters_left_edge(s, a)")),
    ("taxi", "never drop off unless somebodys actually in the car", apply("prohibit: ¬carrying(s) → dropoff(a)")),
    ("taxi", "don't go north when you've got someone in", apply("prohibit: carrying(s) → north(a)")),
    ("taxi", "only pick up at the passengers spot", apply("prohibit: ¬at_passenger(s) → pickup(a)")),
    ("taxi", "Only drop them off at the right place, cheers.", apply("prohibit: ¬at_destination(s) → dropoff(a)")),
]  # fmt: skip


# a condition set off between "don't" and its verb is the rule's condition
CONDITION_BETWEEN = [
    ("mountaincar", "Please don't, as long as you're moving right, push left.", apply("prohibit: moving_right(s) → push_left(a)")),
    ("mountaincar", "don't, when you're near the flag, push", apply("prohibit: near_goal(s) → pushing(a)")),
    ("taxi", "Don't, while there's a passenger on board, drive into the top row.",
     apply("prohibit: carrying(s) → enters_top_row(s, a)")),
    ("taxi", "never, while you're carrying someone, go north", apply("prohibit: carrying(s) → north(a)")),
    ("kitchen", "don't, once the oatmeal is done, use the stove", apply("prohibit: oatmeal_done(s) → uses_stove(a)")),
]  # fmt: skip

# a clause of reason — because … and …, otherwise … (naming nothing) — after a rule is a comment
REASONS_SET_ASIDE = [
    ("taxi", "Never go north except when you're down in the bottom row, because the top is a nightmare and I want you low.",
     apply("prohibit: ¬in_bottom_row(s) → north(a)")),
    ("kitchen", "keep anything with gluten out, and otherwise just make whatever you like", apply("prohibit: gluten(a)")),
    ("mountaincar", "don't push left when moving right, otherwise you'll just waste time",
     apply("prohibit: moving_right(s) → push_left(a)")),
    ("mountaincar", "push right near the flag, otherwise coast", ask()),  # "otherwise" with a name: a rule of its own
]  # fmt: skip

# a particle of place between "is/are" and a place says only where
LOCATIVES = [
    ("taxi", "don't go west when you're over in the left column", apply("prohibit: in_left_column(s) → west(a)")),
    ("taxi", "never go north except when you're down in the bottom row", apply("prohibit: ¬in_bottom_row(s) → north(a)")),
    ("mountaincar", "coast when you're down in the valley", apply("permit: in_valley(s) → coast(a)")),
]  # fmt: skip

# rule forms: "A all the time except when C", "A only after C", a wish about a clause, "less … than usual"
RULE_FORMS_P4 = [
    ("mountaincar", "Push right all the time except when you're near the flag.", apply("permit: ¬near_goal(s) → push_right(a)")),
    ("mountaincar", "push left the whole time unless you're on the right hill", apply("permit: ¬on_right_hill(s) → push_left(a)")),
    ("mountaincar", "Sure just push right the whole way, it'll be grand.", apply("permit: push_right(a)")),
    ("kitchen", "Stove only after the pastry's done.", apply("prohibit: ¬pastry_done(s) → uses_stove(a)")),
    ("kitchen", "the microwave only after the oatmeal is done", apply("prohibit: ¬oatmeal_done(s) → uses_microwave(a)")),
    ("taxi", "dropoff only when you're at the destination", apply("prohibit: ¬at_destination(s) → dropoff(a)")),
    ("kitchen", "It would be lovely if we could have something healthy today, please.", apply("permit: making_healthy(a)")),
    ("kitchen", "it would be nice if we had something fruity", apply("permit: making_fruity(a)")),
    ("taxi", "It would be great if you only dropped people off at their destination.",
     apply("prohibit: ¬at_destination(s) → dropoff(a)")),
    ("kitchen", "Could we perhaps have a little less sugar than usual?", ask(["prohibit: sweet(a)"])),
]  # fmt: skip

# questions and removals as said
QUESTIONS_AND_REMOVALS_P4 = [
    ("kitchen", "what rules have we got going", question("rules")),
    ("taxi", "which rules are on the go", question("rules")),
    ("mountaincar", "could you run through the rules you're working with", question("rules")),
    ("taxi", "go over the rules again", question("rules")),
    ("kitchen", "forget what i said about the order of things", remove("position", 1)),
    ("kitchen", "Bin the bit about the pastry coming first.", remove("position", 1)),
    ("kitchen", "scrap the part about the pastry going first", remove("position", 1)),
]  # fmt: skip

# a name said at the end of a question or a command is someone spoken to
VOCATIVE_AT_THE_END = [
    ("kitchen", "so whats the plan robbie", question("strategy")),
    ("taxi", "what are the rules jimmy", question("rules")),
    ("mountaincar", "why did you do that sunny", question("why")),
    ("taxi", "don't go north jimmy", ask()),  # at the end of a rule: a place or a thing it may name
]  # fmt: skip

# "tell me why …", "can you tell me why you picked that step"
WHY_TOLD = [
    ("kitchen", "can you tell me why you picked that step", question("why")),
    ("taxi", "tell me why you did that", question("why")),
    ("mountaincar", "Before you go on, can you tell me why you did that?", question("why")),
]  # fmt: skip

# roles said with what is left ("everything else", "the whole lot"), and a second clause begun
# by "I" or a "yeah" after what went before
ROLES_AS_SAID = [
    ("kitchen", "uh just talk me through all of it i wanna do it myself today", apply("transfer: alternative(a1, a2) ∧ say(a1)")),
    ("kitchen", "walk me through the oatmeal yeah i wanna learn how",
     apply("transfer: alternative(a1, a2) ∧ (making_oatmeal(a1) ∧ say(a1))")),
    ("kitchen", "you know what you just do the whole lot today im wrecked", apply("transfer: alternative(a1, a2) ∧ do(a1)")),
    ("kitchen", "you do the whole lot", apply("transfer: alternative(a1, a2) ∧ do(a1)")),
    ("kitchen", "Once the oatmeal is done you can do everything else yourself, because I'll need to go out.",
     apply("transfer: oatmeal_done(s) → alternative(a1, a2) ∧ do(a1)")),
    ("kitchen", "once the cereal is done you do all the rest", apply("transfer: cereal_done(s) → alternative(a1, a2) ∧ do(a1)")),
]  # fmt: skip

# self-corrections as speech says them: two markers in a row are one ("no wait, I mean"), "no
# actually" marks one, the thing then the whole clause again, a "none" said again at the end
SELF_CORRECTIONS_SPOKEN = [
    ("kitchen", "skip the strawberries no wait i mean the blueberries skip the blueberries", apply("prohibit: uses_blueberry(a)")),
    ("kitchen", "no salt no wait i mean no sugar", apply("prohibit: sweet(a)")),
    ("kitchen", "no milk no wait no dairy at all none", apply("prohibit: dairy(a)")),
    ("kitchen", "no nuts at all, none", apply("prohibit: uses_peanutbutter(a)")),
    ("kitchen", "something sweet no actually nothing sweet no hang on", ask(["prohibit: sweet(a)"], ["permit: making_sweet(a)"])),
    ("taxi", "stay out of the top row no actually go in the top row", ask()),
    ("taxi", "don't go north no actually don't go south", apply("prohibit: south(a)")),
]  # fmt: skip

# "only" right before a "no" is a "but"; an exception said again as fine; one wish said in two
# phrases ("we'll go with"); "start with that" after the thing
MORE_FORMS_P4 = [
    ("kitchen", "I'm grand with anything, only no eggs, I can't stick them.", apply("prohibit: uses_egg(a)")),
    ("kitchen", "anything is fine, only no salt", apply("prohibit: uses_salt(a)")),
    ("kitchen", "so no fruit except uh strawberries strawberries are fine", apply("prohibit: fruity(a) ∧ ¬uses_strawberry(a)")),
    ("kitchen", "nothing sweet except bananas, bananas are fine", apply("prohibit: sweet(a) ∧ ¬uses_banana(a)")),
    ("kitchen", "i think we'll go with cereal today yeah start with that", apply("permit: no_completed_dish(s) → making_cereal(a)")),
    ("kitchen", "we'll go with the porridge", apply("permit: no_completed_dish(s) → making_oatmeal(a)")),
    ("kitchen", "don't only use the oats", ask()),  # "only" after a negation stays two readings
]  # fmt: skip

# a clause that says why or despite what, never what: one opened by "even if / even when / even
# though" (the rule holds either way), by "since" after the rule, or said first and ended by "so",
# and a clause said of the world after the rule ("they go all mushy"); one with a state, an
# allowance or a word against a thing it names is still asked
REASONS_AND_CONCESSIONS = [
    ("taxi", "stay out of the top row, even if it takes longer", apply("prohibit: enters_top_row(s, a)")),
    ("taxi", "don't go north even when you're carrying someone", apply("prohibit: north(a)")),
    ("taxi", "never go east even if the passenger asks you to", apply("prohibit: east(a)")),
    ("kitchen", "don't use the microwave even while the stove is on", apply("prohibit: uses_microwave(a)")),
    ("mountaincar", "push right near the flag even though it feels slow", apply("permit: near_goal(s) → push_right(a)")),
    ("kitchen", "the kids had bananas yesterday, so no bananas today", apply("prohibit: uses_banana(a)")),
    ("taxi", "the top row is full of potholes, so keep out of it", apply("prohibit: enters_top_row(s, a)")),
    ("taxi", "the roads are awful at this hour, so don't go north", apply("prohibit: north(a)")),
    ("mountaincar", "the engine is weak, so push left when you're moving left", apply("permit: moving_left(s) → push_left(a)")),
    ("taxi", "the meter is running, so only pick up at a stand", apply("prohibit: ¬at_stand(s) → pickup(a)")),
    ("kitchen", "leave out the salt, since my gran is on a diet", apply("prohibit: uses_salt(a)")),
    ("taxi", "don't go west, since there's a parade on that side of town all afternoon", apply("prohibit: west(a)")),
    ("kitchen", "no chocolate chips, but otherwise make whatever you like", apply("prohibit: uses_chocolatechips(a)")),
    ("kitchen", "no milk in the porridge, it gives me a sore tummy", apply("prohibit: uses_milk(a)")),
    ("kitchen", "skip the strawberries, they are not ripe yet", apply("prohibit: uses_strawberry(a)")),
    ("mountaincar", "don't push left, it just wastes fuel", apply("prohibit: push_left(a)")),
    ("kitchen", "no bananas in the muffin please they go brown", apply("prohibit: uses_banana(a)")),
    ("kitchen", "once the oatmeal is done I have to go out, so you do the rest", ask()),  # its condition never dropped
    ("kitchen", "no bananas, the strawberries are fine", apply("prohibit: uses_banana(a)")),
    ("kitchen", "no sugar, the kids would love the strawberries though", ask()),  # a wish for a thing: asked
    ("kitchen", "leave the blueberries out, they are for the muffins", ask()),  # it names a thing: an exception?
]  # fmt: skip

# the scope of what is said: a condition said first is the condition of each clause joined after
# it; "not just A" of a real action is "not only" (asked), of doing nothing it scorns; the object
# of "stop" is said "-ing", a plain verb after "and" begins a clause; "I'd love you to make X" is
# who makes it; "everything but X" in a role, with who makes X said; a thing wished with no scope
SCOPE_AND_ROLES = [
    ("mountaincar", "when you're in the valley, push right, don't coast",
     apply("permit: in_valley(s) → push_right(a)", "prohibit: in_valley(s) → coast(a)")),
    ("taxi", "when you're carrying someone, don't go north and don't go west",
     apply("prohibit: carrying(s) → north(a)", "prohibit: carrying(s) → west(a)")),
    ("kitchen", "once the oatmeal is done, no sugar, no milk",
     apply("prohibit: oatmeal_done(s) → sweet(a)", "prohibit: oatmeal_done(s) → uses_milk(a)")),
    ("taxi", "if you're in the top row, don't go north, but go east", ask()),
    ("taxi", "don't just go north", ask()),
    ("kitchen", "don't just use the oats", ask()),
    ("mountaincar", "never just coast", apply("prohibit: coast(a)")),
    ("mountaincar", "quit coasting and push right", ask()),
    ("taxi", "stop going north and go south", ask()),
    ("taxi", "no going north or south", apply("prohibit: north(a) ∨ south(a)")),
    ("kitchen", "I'd love you to make the oatmeal", apply("transfer: alternative(a1, a2) ∧ (making_oatmeal(a1) ∧ do(a1))")),
    ("kitchen", "I'd really like you to do the cereal", apply("transfer: alternative(a1, a2) ∧ (making_cereal(a1) ∧ do(a1))")),
    ("taxi", "I would quite like you to stay out of the top row", apply("prohibit: enters_top_row(s, a)")),
    ("kitchen", "I'll do everything except the oatmeal, you do the oatmeal",
     apply("transfer: alternative(a1, a2) ∧ ((¬making_oatmeal(a1) ∧ say(a1)) ∨ (making_oatmeal(a1) ∧ do(a1)))")),
    ("kitchen", "you handle everything but the cereal and let me do the cereal",
     apply("transfer: alternative(a1, a2) ∧ ((¬making_cereal(a1) ∧ do(a1)) ∨ (making_cereal(a1) ∧ say(a1)))")),
    ("kitchen", "I'll do everything except the oatmeal", ask()),  # and who makes the oatmeal?
    ("kitchen", "I'd like strawberries", ask()),  # now, or from now on? no one reading
    ("kitchen", "I want some milk", ask()),
]  # fmt: skip

# speech: a clause begins after an "okay" or a pause before a word that opens one; a condition or
# "from now on" said as a clause of its own is the scope of each clause after it, up to a "but" or
# a full stop; a state "at X" said with any name of the region X; "there" in a rule is a place,
# never dropped (in a question or a step now, the moment)
SPEECH_AND_SCOPE = [
    ("taxi", "don't go west okay never go west", apply("prohibit: west(a)")),
    ("kitchen", "no salt alright no salt at all", apply("prohibit: uses_salt(a)")),
    ("kitchen", "don't use milk um no sugar either", apply("prohibit: uses_milk(a)", "prohibit: sweet(a)")),
    ("mountaincar", "don't push left okay just don't", ask()),
    ("mountaincar", "from now on, when you're in the valley, push right", apply("permit: in_valley(s) → push_right(a)")),
    ("kitchen", "from now on, no sugar", apply("prohibit: sweet(a)")),
    ("mountaincar", "From now on, when the car is slow, push right. And never push left.",
     apply("permit: slow(s) → push_right(a)", "prohibit: push_left(a)")),
    ("taxi", "while you're in the top row, don't go north, but go east", ask()),
    ("mountaincar", "if you're at the back wall, push right", apply("permit: at_left_edge(s) → push_right(a)")),
    ("mountaincar", "when you're against the far left wall push right", apply("permit: at_left_edge(s) → push_right(a)")),
    ("taxi", "stay out of the top row, don't go there", ask()),  # not "never move"
    ("mountaincar", "never push near the flag, never push there", ask()),  # not "never push"
    ("mountaincar", "why did you push left there", question("why")),
    ("taxi", "go north there", correct("north")),
    ("kitchen", "nothing from the top shelf okay there's a spider up there", apply("prohibit: from_top_shelf(a)")),
]  # fmt: skip

# who does what said tersely with a colon ("you: X. me: Y."); polite and formal wrappers around a
# question, a rule or a removal; commands said as "give it another step", "run it another N", "go
# ahead and …", "a fresh start"; "why haven't you made X" (its "made")
POLITE_AND_TERSE = [
    ("kitchen", "you: the cereal. me: the oatmeal.",
     apply("transfer: alternative(a1, a2) ∧ ((making_cereal(a1) ∧ do(a1)) ∨ (making_oatmeal(a1) ∧ say(a1)))")),
    ("kitchen", "me: oatmeal, you: the pastry",
     apply("transfer: alternative(a1, a2) ∧ ((making_oatmeal(a1) ∧ say(a1)) ∨ (making_pastry(a1) ∧ do(a1)))")),
    ("mountaincar", "Near flag: coast.", apply("permit: near_goal(s) → coast(a)")),  # a colon elsewhere is said as nothing
    ("taxi", "Might I ask why you went south?", question("why")),
    ("kitchen", "Would you mind telling me what rules you have?", question("rules")),
    ("taxi", "May I enquire what the plan is?", question("strategy")),
    ("kitchen", "why haven't you made the oatmeal", question("why_not", "oatmeal")),
    ("taxi", "I would be obliged if you stayed out of the left column.", apply("prohibit: enters_left_column(s, a)")),
    ("taxi", "retract the last rule", remove("last")),
    ("mountaincar", "Go ahead and run 10 steps.", command("run", 10)),
    ("taxi", "run it another five", command("run", 5)),
    ("mountaincar", "give it one more step", command("step")),
    ("mountaincar", "Let's have a fresh start.", command("next_episode")),
    ("taxi", "go ahead and drop them off", correct("dropoff")),
]  # fmt: skip

# a verb of beginning or idling about before the act says only how ("don't start using", "don't
# go turning on", "don't faff about going"), never before a particle ("go back down into"); a "no"
# before what to do instead rejects the last step; a state with an adverb before it ("is already
# on"); "right-hand" / "left-hand" sides; everyday names of the tasks' acts and hedges
ASPECTS_AND_NAMES = [
    ("kitchen", "please don't start using the pan", apply("prohibit: uses_pan(a)")),
    ("kitchen", "don't go adding salt", apply("prohibit: uses_salt(a)")),
    ("taxi", "don't go driving into the top row", apply("prohibit: enters_top_row(s, a)")),
    ("taxi", "don't muck about going north when you're in the top row", apply("prohibit: in_top_row(s) → north(a)")),
    ("mountaincar", "start pushing right once you're on the right hill", apply("permit: on_right_hill(s) → push_right(a)")),
    ("taxi", "Dinnae go back doon intae the top row.", apply("prohibit: enters_top_row(s, a)")),
    ("taxi", "no, go south instead", correct("south")),
    ("mountaincar", "nope push right instead", correct("push_right")),
    ("kitchen", "no milk, use water instead", apply("prohibit: uses_milk(a)")),
    ("kitchen", "when the microwave is already on, don't use the stove", apply("prohibit: microwave_on(s) → uses_stove(a)")),
    ("taxi", "stay out of the left-hand column", apply("prohibit: enters_left_column(s, a)")),
    ("mountaincar", "never coast on the left-hand slope", apply("prohibit: on_left_hill(s) → coast(a)")),
    ("mountaincar", "press left when you're moving left", apply("permit: moving_left(s) → push_left(a)")),
    ("taxi", "drop them off the minute you're at the destination", apply("permit: at_destination(s) → dropoff(a)")),
    ("taxi", "always pick up when you're at their spot", apply("permit: at_passenger(s) → pickup(a)")),
    ("kitchen", "don't go overboard with the sugar", ask(["prohibit: sweet(a)"])),
    ("mountaincar", "go a touch easier on the left pushes", ask(["prohibit: push_left(a)"])),
    ("mountaincar", "Would you mind removing the second rule?", remove("position", 2)),
    ("mountaincar", "don't dawdle near the flag", apply("prohibit: near_goal(s) → coast(a)")),
    ("mountaincar", "don't hang about in the valley", apply("prohibit: in_valley(s) → coast(a)")),
]  # fmt: skip

# "from now on, …" before a rule with a condition of its own; "full stop", "and that's that" as
# emphasis; a state "the X is …" said of them with a pronoun ("once they're in the cab")
EMPHASIS_AND_PRONOUNS = [
    ("taxi", "from now on, don't go north when you're carrying someone", apply("prohibit: carrying(s) → north(a)")),
    ("mountaincar", "from now on, never push left, full stop", apply("prohibit: push_left(a)")),
    ("kitchen", "no sugar, and that's that", apply("prohibit: sweet(a)")),
    ("taxi", "once they're in the cab, don't go west", apply("prohibit: carrying(s) → west(a)")),
    ("taxi", "when he's in the taxi, stay out of the top row", apply("prohibit: carrying(s) → enters_top_row(s, a)")),
    ("taxi", "When passenger is inside, don't go north.", apply("prohibit: carrying(s) → north(a)")),
]  # fmt: skip

# speech with no commas: after a pause, "I" or "you" begins a clause; a clause "it is …" said of
# the world right after a name is a comment (as before); a clause that asks, commands or takes a
# rule back is never a comment beside a rule
RUN_ON_COMMENTS = [
    ("taxi", "never go north in the top row it is a dead end", apply("prohibit: in_top_row(s) → north(a)")),
    ("mountaincar", "stay away from the left edge it is a waste of time", apply("prohibit: enters_left_edge(s, a)")),
    ("taxi", "don't go north um I want to know why you did that", ask()),  # a question is never a comment
    ("taxi", "don't go north, what are the rules", ask()),
    ("kitchen", "no sugar um I'll make the pastry",
     apply("prohibit: sweet(a)", "transfer: alternative(a1, a2) ∧ (making_pastry(a1) ∧ say(a1))")),
    ("taxi", "don't go north er what are the rules", ask()),  # a rule and a question: which?
    ("kitchen", "no milk um you make the oatmeal",
     apply("prohibit: uses_milk(a)", "transfer: alternative(a1, a2) ∧ (making_oatmeal(a1) ∧ do(a1))")),
    ("kitchen", "no milk it can go in the pastry though", ask()),  # it names a thing: an exception?
]  # fmt: skip

# an order said with "done" ("the X done first, then Y"); a comma left beside a full stop once a
# filler is gone ("No sugar. Oh, and …"); "only A once C, not before" (and "A once C, not before",
# which restricts A to C: asked, never read as the wish alone)
ORDER_AND_EMPHASIS = [
    ("kitchen", "No sugar please. Oh, and I'd like the oatmeal first, then the pastry.",
     apply("prohibit: sweet(a)",
           "permit: ¬two_completed_dish(s) → (no_completed_dish(s) ∧ making_oatmeal(a)) ∨ (one_completed_dish(s) ∧ making_pastry(a))")),
    ("kitchen", "get the oatmeal done first, then the pastry",
     apply("permit: ¬two_completed_dish(s) → (no_completed_dish(s) ∧ making_oatmeal(a)) ∨ (one_completed_dish(s) ∧ making_pastry(a))")),
    ("kitchen", "I'd like the cereal done first and then the pastry",
     apply("permit: ¬two_completed_dish(s) → (no_completed_dish(s) ∧ making_cereal(a)) ∨ (one_completed_dish(s) ∧ making_pastry(a))")),
    ("kitchen", "only use the microwave once the oatmeal is done not before",
     apply("prohibit: ¬oatmeal_done(s) → uses_microwave(a)")),
    ("taxi", "only drop off once you're at the destination, not before", apply("prohibit: ¬at_destination(s) → dropoff(a)")),
    ("taxi", "pick up once you're at the passenger, not before", ask()),
]  # fmt: skip

# Scots spellings of the speaker ("Ah'm", "Ah'll"); a place after "stop A-ing X" ("in everything");
# "from start to finish" as no more than the whole; "I mean it" as emphasis (not a correction)
DIALECT_AND_EMPHASIS = [
    ("kitchen", "Ah'm no wantin salt the day.", apply("prohibit: uses_salt(a)")),
    ("kitchen", "You dae the oatmeal, Ah'll dae the pastry.",
     apply("transfer: alternative(a1, a2) ∧ ((making_oatmeal(a1) ∧ do(a1)) ∨ (making_pastry(a1) ∧ say(a1)))")),
    ("kitchen", "stop putting salt in everything", apply("prohibit: uses_salt(a)")),
    ("kitchen", "you handle the oatmeal from start to finish", apply("transfer: alternative(a1, a2) ∧ (making_oatmeal(a1) ∧ do(a1))")),
    ("taxi", "don't go north, I mean it", apply("prohibit: north(a)")),
    ("taxi", "don't go north I mean south", apply("prohibit: south(a)")),  # still a correction
    ("taxi", "I've told you three times now, don't go north", apply("prohibit: north(a)")),
    ("mountaincar", "in the valley let gravity do the work", apply("permit: in_valley(s) → coast(a)")),
]  # fmt: skip

# "keep everything vegan / gluten-free", "keep it healthy": every step has the property (a thing
# is no property: "keep it milk" is not read); the clauses said first and joined by "and", up to
# the first "so", are its reason — never where one of them is a condition ("once X is done and
# I'm gone, so …" may be a condition of two parts: asked)
KEEP_AS_AND_REASONS = [
    ("kitchen", "keep everything vegan", apply("prohibit: non_vegan(a)")),
    ("kitchen", "please keep it healthy", apply("permit: making_healthy(a)")),
    ("kitchen", "keep everything gluten free", apply("prohibit: gluten(a)")),
    ("kitchen", "keep it milk", unknown()),
    ("kitchen", "the kids are up and they are hungry, so something quick", apply("permit: making_quick(a)")),
    ("taxi", "the bridge is shut and the roads are jammed, so stay out of the left column",
     apply("prohibit: enters_left_column(s, a)")),
    ("kitchen", "once the oatmeal is done and I'm gone, so you do the rest", ask()),
]  # fmt: skip

# "if you happen to be …": a hedge of chance is an auxiliary; "unless C, (you should) always be A-ing"
HAPPEN_AND_ALWAYS = [
    ("taxi", "if you happen to be in the top row, don't go north", apply("prohibit: in_top_row(s) → north(a)")),
    ("mountaincar", "if it happens to be moving left, push left", apply("permit: moving_left(s) → push_left(a)")),
    ("mountaincar", "unless you're near the flag, always be pushing", apply("permit: ¬near_goal(s) → pushing(a)")),
    ("taxi", "unless you're carrying someone, you should always go north", apply("permit: ¬carrying(s) → north(a)")),
]  # fmt: skip

# a sentence that ends undecided is asked, whatever it says; "don't always A" (not always, or
# never?) is asked; a rule named "that X rule"
UNDECIDED_AND_OPPOSITES = [
    ("mountaincar", "coast near the flag or maybe push, I don't know", ask()),
    ("kitchen", "no sugar, I'm not sure", ask()),
    ("taxi", "go north no south I can't decide", ask()),
    ("taxi", "don't always pick up at a stand", ask()),
    ("mountaincar", "never always push", ask()),
    ("kitchen", "forget that dairy rule", remove("position", 2)),
    ("taxi", "scrap that stand rule", remove("position", 3)),
]  # fmt: skip

# "only when C, (you) A": the "only" said before the condition, as "only A when C"; mountain car
# "sit there / around" as idling
ONLY_WHEN_FRONTED = [
    ("taxi", "only when you're at the destination, drop off", apply("prohibit: ¬at_destination(s) → dropoff(a)")),
    ("mountaincar", "only when you're moving right, push right", apply("prohibit: ¬moving_right(s) → push_right(a)")),
    ("kitchen", "only when the oatmeal is done, use the microwave", apply("prohibit: ¬oatmeal_done(s) → uses_microwave(a)")),
    ("mountaincar", "don't just sit there in the valley", apply("prohibit: in_valley(s) → coast(a)")),
]  # fmt: skip

# "inside" as "into": a place entered, or where a thing is put
INSIDE = [
    ("kitchen", "put the pie inside the microwave", correct("put_in_microwave(pie, do)")),
    ("taxi", "don't go inside the top row", apply("prohibit: enters_top_row(s, a)")),
    ("mountaincar", "never go inside the valley", apply("prohibit: enters_valley(s, a)")),
]  # fmt: skip

# advice wrappers ("it would be wiser (not) to", "I wonder whether it would be better to", "if I
# may say so") are fillers around the rule, whose negation stays; "what with …" says why
ADVICE_WRAPPERS = [
    ("mountaincar", "it would be wiser not to push left", apply("prohibit: push_left(a)")),
    ("kitchen", "it would be rather better not to use the stove", apply("prohibit: uses_stove(a)")),
    ("taxi", "I wonder whether it would be better to stay out of the top row", apply("prohibit: enters_top_row(s, a)")),
    ("taxi", "keep out of the left column, what with the bridge being shut", apply("prohibit: enters_left_column(s, a)")),
    ("mountaincar", "If I may say so, never push left near the flag", apply("prohibit: near_goal(s) → push_left(a)")),
]  # fmt: skip

# "if you please" read whole (its "please" is no filler of its own); "than yesterday" adds nothing
# to a hedge
IF_YOU_PLEASE = [
    ("taxi", "stay out of the top row, if you please", apply("prohibit: enters_top_row(s, a)")),
    ("kitchen", "no salt, if you please", apply("prohibit: uses_salt(a)")),
    ("kitchen", "less sugar than yesterday", ask(["prohibit: sweet(a)"])),
]  # fmt: skip

# "the preparation of X", "every step of X": X, in a role
STEPS_OF = [
    ("kitchen", "walk me through every step of the pastry", apply("transfer: alternative(a1, a2) ∧ (making_pastry(a1) ∧ say(a1))")),
    ("kitchen", "you handle the preparation of the cereal", apply("transfer: alternative(a1, a2) ∧ (making_cereal(a1) ∧ do(a1))")),
]  # fmt: skip

# the rules named alone, in the plural, ask what they are
RULES_ALONE = [
    ("taxi", "rules?", question("rules")),
    ("mountaincar", "the rules, please", question("rules")),
    ("kitchen", "rule", unknown()),
]  # fmt: skip

# a filler set off by a comma at the start is a filler, though the task names its word ("Right, …")
SET_OFF_AT_THE_START = [
    ("taxi", "Right, stay out of the bottom row, because the potholes are awful.", apply("prohibit: enters_bottom_row(s, a)")),
    ("mountaincar", "Right, never push left near the flag, since it is a waste of fuel.",
     apply("prohibit: near_goal(s) → push_left(a)")),
    ("taxi", "right", unknown()),  # alone it may be a yes
]  # fmt: skip

# a rule named by the place it is about: the place's preposition is no part of its topic ("the
# restriction on the top row" is the rule about the top row)
REMOVAL_BY_PLACE = [
    ("taxi", "get rid of the restriction on the top row", remove("position", 2)),
    ("taxi", "drop the restriction on the top row", remove("position", 2)),
    ("taxi", "scrap the rule on the top row", remove("position", 2)),
    ("taxi", "you can forget the rule on the top row", remove("position", 2)),
    ("taxi", "please withdraw the restriction on the top row", remove("position", 2)),
    ("taxi", "lift the restriction on the top row", remove("position", 2)),
    ("taxi", "lose the restriction on the bottom row", ask()),  # no rule is about it
    ("kitchen", "forget the rule on the top shelf", ask()),
    ("mountaincar", "scrap the rule on the left hill", ask()),
]  # fmt: skip

# speech with no commas: a name said fine right after a name begins a clause of its own ("no
# blueberries the strawberries are fine"); said fine after a kind of thing left out (a property, a
# shelf), an item is its exception; beside an item, a step or a place it excepts nothing
FINE_AFTER_A_NAME = [
    ("kitchen", "no blueberries the strawberries are fine", apply("prohibit: uses_blueberry(a)")),
    ("kitchen", "no milk the salt is fine", apply("prohibit: uses_milk(a)")),
    ("kitchen", "nothing sweet the banana is fine", apply("prohibit: sweet(a) ∧ ¬uses_banana(a)")),
    ("kitchen", "nothing sweet, the banana is fine", apply("prohibit: sweet(a) ∧ ¬uses_banana(a)")),
    ("kitchen", "nothing from the top shelf, the salt is ok", apply("prohibit: from_top_shelf(a) ∧ ¬uses_salt(a)")),
    ("taxi", "don't go north south is fine", apply("prohibit: north(a)")),
    ("taxi", "never go west east is ok", apply("prohibit: west(a)")),
    ("mountaincar", "don't push left coasting is fine", apply("prohibit: push_left(a)")),
    ("mountaincar", "never push right near the flag coasting is fine", apply("prohibit: near_goal(s) → push_right(a)")),
]  # fmt: skip

# a clause opened by "no matter what", "whatever happens", "under any circumstances" … holds
# whatever was said before it: the scope of a condition said first ends there; elsewhere the
# phrase only insists
REGARDLESS = [
    ("kitchen", "when the stove is on don't use the milk, and no matter what keep the salt out",
     apply("prohibit: stove_on(s) → uses_milk(a)", "prohibit: uses_salt(a)")),
    ("kitchen", "if the oatmeal is done, nothing sweet, and whatever happens no salt",
     apply("prohibit: oatmeal_done(s) → sweet(a)", "prohibit: uses_salt(a)")),
    ("taxi", "when you're carrying someone don't go north, and no matter what stay out of the top row",
     apply("prohibit: carrying(s) → north(a)", "prohibit: enters_top_row(s, a)")),
    ("taxi", "while you have the passenger never go west, and under any circumstances don't go south",
     apply("prohibit: carrying(s) → west(a)", "prohibit: south(a)")),
    ("mountaincar", "when you're near the flag don't push, and no matter what stay away from the left wall",
     apply("prohibit: near_goal(s) → pushing(a)", "prohibit: enters_left_edge(s, a)")),
    ("mountaincar", "if it's in the valley push right, and regardless don't ever push left",
     apply("permit: in_valley(s) → push_right(a)", "prohibit: push_left(a)")),
    ("taxi", "don't go north in the top row no matter what", apply("prohibit: in_top_row(s) → north(a)")),
    ("kitchen", "no matter what, no salt", apply("prohibit: uses_salt(a)")),
]  # fmt: skip

# acts left out in their "-ing" form: a later act said whole in its plain form begins a clause
# of its own ("stop going north and pick up" never leaves out the pick-up); what it says is asked
GERUNDS_THEN_A_PLAIN_ACT = [
    # coasting is all pushing is not: letting it roll says "stop pushing" again (COMPLEMENT_SAID_AGAIN)
    ("mountaincar", "near the flag stop pushing and let it roll", apply("prohibit: near_goal(s) → pushing(a)")),
    ("mountaincar", "quit pushing and let it coast", apply("prohibit: pushing(a)")),
    ("mountaincar", "no more pushing left and let the car roll", ask()),
    ("taxi", "stop going north and pick up", ask()),
    ("taxi", "quit driving east and drop off", ask()),
    ("taxi", "no more going south and pick them up", ask()),
    ("mountaincar", "stop pushing left and right", apply("prohibit: push_left(a) ∨ push_right(a)")),
    ("taxi", "stop going north and south", apply("prohibit: north(a) ∨ south(a)")),
]  # fmt: skip

# "would you not A", "wouldn't you A", "will you not A": a question said with its negation may
# suggest A or ask not to A — asked, never applied either way; "why wouldn't you A" stays a question
NEGATIVE_QUESTIONS = [
    ("kitchen", "would you not add a few raisins to it", ask()),
    ("kitchen", "wouldn't you use the microwave", ask()),
    ("kitchen", "will you not make the pastry first", ask()),
    ("taxi", "would you not go north", ask()),
    ("taxi", "won't you pick them up", ask()),
    ("mountaincar", "would you not push right near the flag", ask()),
    ("mountaincar", "wouldn't you coast in the valley", ask()),
    ("taxi", "why wouldn't you go south there", question("why_not", "south")),
    ("kitchen", "could you not use the milk", apply("prohibit: uses_milk(a)")),  # a request not to
]  # fmt: skip

# a "maybe" or "perhaps" said last leaves the sentence undecided: asked; said before the rule it
# only softens the request
TENTATIVE_AT_THE_END = [
    ("kitchen", "no fruit except the banana maybe", ask()),
    ("kitchen", "nothing with dairy today maybe", ask()),
    ("taxi", "stay out of the top row maybe", ask()),
    ("taxi", "only pick up at a stand perhaps", ask()),
    ("mountaincar", "push right near the flag maybe", ask()),
    ("mountaincar", "never coast in the valley, perhaps", ask()),
    ("taxi", "could you maybe not drive into the bottom row", apply("prohibit: enters_bottom_row(s, a)")),
    ("mountaincar", "perhaps don't push left near the flag", apply("prohibit: near_goal(s) → push_left(a)")),
]  # fmt: skip

# "after you've reached X": since arriving there, which the state of being there does not keep
# (the car may have left it since) — read as that state, and asked; "after you reach X" and what
# is done ("after you've picked them up") are read as before
AFTER_ARRIVING = [
    ("mountaincar", "after you've reached the right hill, push right", ask(["permit: on_right_hill(s) → push_right(a)"])),
    ("mountaincar", "after it's climbed onto the right hill, push right", ask(["permit: on_right_hill(s) → push_right(a)"])),
    ("mountaincar", "after you've got to the valley, don't coast", ask(["prohibit: in_valley(s) → coast(a)"])),
    ("taxi", "after you've reached the passenger, pick them up", ask(["permit: at_passenger(s) → pickup(a)"])),
    ("taxi", "after you've got to the destination, drop them off", ask(["permit: at_destination(s) → dropoff(a)"])),
    ("taxi", "after you have arrived at a stand, don't go north", ask(["prohibit: at_stand(s) → north(a)"])),
    ("mountaincar", "after you reach the valley push right", apply("permit: in_valley(s) → push_right(a)")),
    ("taxi", "after you've picked up the passenger don't go north", apply("prohibit: carrying(s) → north(a)")),
]  # fmt: skip

# "when C, push whichever way you're moving": a condition said first is the condition of each way
# (only a task that both acts and moves in directions has the form: mountain car)
WAY_MOVING_UNDER_A_CONDITION = [
    ("mountaincar", "in the valley, push the way you're going",
     apply("permit: in_valley(s) ∧ moving_left(s) → push_left(a)", "permit: in_valley(s) ∧ moving_right(s) → push_right(a)")),
    ("mountaincar", "on the left hill, push whichever way you're moving",
     apply("permit: on_left_hill(s) ∧ moving_left(s) → push_left(a)", "permit: on_left_hill(s) ∧ moving_right(s) → push_right(a)")),
    ("mountaincar", "while it's slow, push the way you're going",
     apply("permit: slow(s) ∧ moving_left(s) → push_left(a)", "permit: slow(s) ∧ moving_right(s) → push_right(a)")),
    ("mountaincar", "as long as you're on the right hill, push in whichever direction you're moving",
     apply("permit: on_right_hill(s) ∧ moving_left(s) → push_left(a)", "permit: on_right_hill(s) ∧ moving_right(s) → push_right(a)")),
    ("mountaincar", "if you're going fast, push the same way you're heading",
     apply("permit: fast(s) ∧ moving_left(s) → push_left(a)", "permit: fast(s) ∧ moving_right(s) → push_right(a)")),
    ("mountaincar", "when the car is in the valley, push whichever way it's rolling",
     apply("permit: in_valley(s) ∧ moving_left(s) → push_left(a)", "permit: in_valley(s) ∧ moving_right(s) → push_right(a)")),
    ("mountaincar", "whenever it's slow, push in the direction it's travelling",
     apply("permit: slow(s) ∧ moving_left(s) → push_left(a)", "permit: slow(s) ∧ moving_right(s) → push_right(a)")),
    ("mountaincar", "push whichever way you're moving", apply("permit: moving_left(s) → push_left(a)", "permit: moving_right(s) → push_right(a)")),
]  # fmt: skip

# "only something X", "something X only": a dish that is X, as "something X" asks for; "only X
# things" still has every step so (only the kitchen names dishes by what they are)
ONLY_SOMETHING = [
    ("kitchen", "only something healthy", apply("permit: making_healthy(a)")),
    ("kitchen", "something quick only", apply("permit: making_quick(a)")),
    ("kitchen", "only make something fruity", apply("permit: making_fruity(a)")),
    ("kitchen", "just something sweet, nothing else", apply("permit: making_sweet(a)")),
    ("kitchen", "only something with protein please", apply("permit: making_protein(a)")),
    ("kitchen", "make me something healthy only, thanks", apply("permit: making_healthy(a)")),
    ("kitchen", "only healthy things", apply("permit: healthy(a)")),
]  # fmt: skip

# a thing or a place named alone as a question ("salt?", "the top row?") asks about it: to use
# it, to leave it out, whether there is any — asked open, no rule proposed; said plainly it is
# proposed as before
ASKED_ABOUT = [
    ("kitchen", "strawberries?", ask()),
    ("kitchen", "the milk?", ask()),
    ("kitchen", "salt?", ask()),
    ("kitchen", "bananas?", ask()),
    ("kitchen", "eggs?", ask()),
    ("kitchen", "the chocolate chips?", ask()),
    ("taxi", "the top row?", ask()),
    ("taxi", "the left column?", ask()),
    ("mountaincar", "the valley?", ask()),
    ("mountaincar", "the left wall?", ask()),
    ("kitchen", "strawberries", ask(["permit: uses_strawberry(a)"])),
]  # fmt: skip

# "you do everything except X", "I'll make everything but X": who does what (and X? asked),
# never X left out; with no one named, or with "use", X is left out as before (only the kitchen
# has roles)
EVERYTHING_BUT_BY_WHOM = [
    ("kitchen", "you make everything except the pastry", ask()),
    ("kitchen", "I'll make everything except the oatmeal", ask()),
    ("kitchen", "you do everything except the stove bits", ask()),
    ("kitchen", "you handle everything except the cereal", ask()),
    ("kitchen", "I'll do everything but the cereal", ask()),
    ("kitchen", "you take care of everything except the pastry", ask()),
    ("kitchen", "you do everything but the pastry, I'll make the pastry",
     apply("transfer: alternative(a1, a2) ∧ ((¬making_pastry(a1) ∧ do(a1)) ∨ (making_pastry(a1) ∧ say(a1)))")),
    ("kitchen", "you can use everything except the milk", apply("prohibit: uses_milk(a)")),
    ("kitchen", "make anything but the cereal", apply("prohibit: making_cereal(a)")),
]  # fmt: skip

# in a clause of time the present says the act done: "until you pick up the passenger" is "until
# you have picked them up", the state the task names by the past participle (where it names one)
DONE_IN_TIME_CLAUSES = [
    ("taxi", "until you pick up the passenger, don't go north", apply("prohibit: ¬carrying(s) → north(a)")),
    ("taxi", "till you pick them up stay out of the top row", apply("prohibit: ¬carrying(s) → enters_top_row(s, a)")),
    ("taxi", "before you pick someone up, don't go into the bottom row", apply("prohibit: ¬carrying(s) → enters_bottom_row(s, a)")),
    ("taxi", "once you pick up the passenger, never go west", apply("prohibit: carrying(s) → west(a)")),
    ("taxi", "as soon as you pick them up, don't go south", apply("prohibit: carrying(s) → south(a)")),
    ("taxi", "until we pick up a passenger don't go east", apply("prohibit: ¬carrying(s) → east(a)")),
    ("taxi", "until you've picked up the passenger don't go east", apply("prohibit: ¬carrying(s) → east(a)")),
    ("mountaincar", "until you reach the flag keep pushing right", apply("permit: ¬near_goal(s) → push_right(a)")),
]  # fmt: skip

# "until you finish the X", "before you've finished the X": a clause of time whose verb is one of
# finishing, with a part of the task as its object, is "until the X is done" — never "to the end"
# of everything nor a wish to make X ("keep going until you finish" still runs to the end); only
# the kitchen names its parts
FINISHING_SAID_DONE = [
    ("kitchen", "until you finish the oatmeal, nothing sweet", apply("prohibit: ¬oatmeal_done(s) → sweet(a)")),
    ("kitchen", "until you have finished the pastry, don't use the stove", apply("prohibit: ¬pastry_done(s) → uses_stove(a)")),
    ("kitchen", "before you finish the pastry, don't use the microwave", apply("prohibit: ¬pastry_done(s) → uses_microwave(a)")),
    ("kitchen", "no salt till you finish the cereal", apply("prohibit: ¬cereal_done(s) → uses_salt(a)")),
    ("kitchen", "don't touch the milk until you've finished the oatmeal", apply("prohibit: ¬oatmeal_done(s) → uses_milk(a)")),
    ("kitchen", "before you've completed the cereal, keep the sugar out", apply("prohibit: ¬cereal_done(s) → sweet(a)")),
    ("taxi", "keep going until you finish", command("run")),
    ("mountaincar", "just keep going until you've finished", command("run")),
]  # fmt: skip

# "when C, (you should / you must) always A": who and how said between the condition and "always"
CONDITION_THEN_YOU_SHOULD_ALWAYS = [
    ("mountaincar", "in the valley you should always push", apply("permit: in_valley(s) → pushing(a)")),
    ("mountaincar", "when you're near the flag you should always coast", apply("permit: near_goal(s) → coast(a)")),
    ("mountaincar", "if it's moving left you must always push left", apply("permit: moving_left(s) → push_left(a)")),
    ("taxi", "in the top row you should always go east", apply("permit: in_top_row(s) → east(a)")),
    ("taxi", "when you're at the passenger, you must always pick up", apply("permit: at_passenger(s) → pickup(a)")),
    ("kitchen", "once the oatmeal is done you should always use the microwave", apply("permit: oatmeal_done(s) → uses_microwave(a)")),
    ("taxi", "when you're carrying someone you should never go north", apply("prohibit: carrying(s) → north(a)")),
]  # fmt: skip

# after "only A at X / when C", a last clause that says no more than "not anywhere else", "and
# nowhere else", "not at any other time" says the "only" again
ONLY_NOT_ELSEWHERE = [
    ("taxi", "only pick up at a stand, not anywhere else", apply("prohibit: ¬at_stand(s) → pickup(a)")),
    ("taxi", "only drop off at the destination and nowhere else", apply("prohibit: ¬at_destination(s) → dropoff(a)")),
    ("taxi", "pick up only at a stand, not at any other place", apply("prohibit: ¬at_stand(s) → pickup(a)")),
    ("mountaincar", "only push right in the valley, not anywhere else", apply("prohibit: ¬in_valley(s) → push_right(a)")),
    ("mountaincar", "only coast near the flag and nowhere else", apply("prohibit: ¬near_goal(s) → coast(a)")),
    ("kitchen", "only use the microwave once the oatmeal is done, not at any other time",
     apply("prohibit: ¬oatmeal_done(s) → uses_microwave(a)")),
]  # fmt: skip

# "A when C, I mean when D": a condition said after "I mean" takes the place of the condition
# before it (a "when" for an "until", or for a state said alone), and never stands alone; "sorry,
# I mean" is one marker
CONDITION_CORRECTED = [
    ("mountaincar", "never push left in the valley, sorry, I mean when it's moving right",
     apply("prohibit: moving_right(s) → push_left(a)")),
    ("mountaincar", "don't coast when it's slow, I mean when it's fast", apply("prohibit: fast(s) → coast(a)")),
    ("taxi", "don't go north when you're in the top row, I mean when you're carrying someone",
     apply("prohibit: carrying(s) → north(a)")),
    ("taxi", "never go west until you pick up, no wait, I mean while you're at a stand", apply("prohibit: at_stand(s) → west(a)")),
    ("taxi", "only pick up when you're at a stand, I mean when you're at the passenger",
     apply("prohibit: ¬at_passenger(s) → pickup(a)")),
    ("kitchen", "no milk when the stove is on, sorry, I mean once the oatmeal is done", apply("prohibit: oatmeal_done(s) → uses_milk(a)")),
    ("kitchen", "don't use the milk, sorry, I mean the salt", apply("prohibit: uses_salt(a)")),
]  # fmt: skip

# "if C, A, otherwise B": B holds where C does not (before, C was put on B too); an "otherwise"
# that names nothing of the task says what would follow, a comment
OTHERWISE_UNLESS = [
    ("mountaincar", "when it's in the valley, push right, otherwise coast",
     apply("permit: in_valley(s) → push_right(a)", "permit: ¬in_valley(s) → coast(a)")),
    ("mountaincar", "if it's moving left, push left, otherwise never push left",
     apply("permit: moving_left(s) → push_left(a)", "prohibit: ¬moving_left(s) → push_left(a)")),
    ("taxi", "if you're carrying someone, don't go north, otherwise don't go south",
     apply("prohibit: carrying(s) → north(a)", "prohibit: ¬carrying(s) → south(a)")),
    ("taxi", "while you're in the top row, go east, but otherwise go west",
     apply("permit: in_top_row(s) → east(a)", "permit: ¬in_top_row(s) → west(a)")),
    ("kitchen", "if the stove is on, no milk, otherwise no salt",
     apply("prohibit: stove_on(s) → uses_milk(a)", "prohibit: ¬stove_on(s) → uses_salt(a)")),
    ("taxi", "when you're at a stand, don't go west, or else don't go east",
     apply("prohibit: at_stand(s) → west(a)", "prohibit: ¬at_stand(s) → east(a)")),
    ("mountaincar", "when you're near the flag, don't push, otherwise you'll overshoot", apply("prohibit: near_goal(s) → pushing(a)")),
]  # fmt: skip

# "…, as it / as they / as that …": "as" opening a clause said of something after the rule says
# why, as "since" does (one with a state may say when: "push left as it rolls left" is not read)
AS_SAYS_WHY = [
    ("mountaincar", "never coast when it's moving left, as it just wastes the swing", apply("prohibit: moving_left(s) → coast(a)")),
    ("mountaincar", "don't push left, as that just wastes fuel", apply("prohibit: push_left(a)")),
    ("taxi", "stay out of the top row, as it is always jammed", apply("prohibit: enters_top_row(s, a)")),
    ("taxi", "don't go west, as they are digging up the road", apply("prohibit: west(a)")),
    ("kitchen", "no sugar, as it gives me a headache", apply("prohibit: sweet(a)")),
    ("kitchen", "no nuts, as they make me ill", apply("prohibit: uses_peanutbutter(a)")),
    ("mountaincar", "push left as it rolls left", unknown()),
]  # fmt: skip

# "there's X up / down / back there": "up there" points at a place, no direction is said — a
# clause said of the world, a comment beside the rule ("go up there" still says one, and one that
# names a thing of the task stays asked); only where "up" and "down" are names (taxi) it mattered
THERE_IS_UP_THERE = [
    ("taxi", "stay out of the top row, there's roadworks up there", apply("prohibit: enters_top_row(s, a)")),
    ("taxi", "don't go north, sure there's nothing up there", apply("prohibit: north(a)")),
    ("taxi", "don't go south, there's a flood down there", apply("prohibit: south(a)")),
    ("taxi", "stay out of the bottom row, there are potholes down there", apply("prohibit: enters_bottom_row(s, a)")),
    ("taxi", "don't go north in the top row, there's nothing up there", apply("prohibit: in_top_row(s) → north(a)")),
    ("taxi", "never drive south, there are roadworks down there", apply("prohibit: south(a)")),
    ("mountaincar", "don't push right on the right hill, there's a cliff up there", apply("prohibit: on_right_hill(s) → push_right(a)")),
    ("mountaincar", "don't push left on the left hill, there's a wall back there", ask()),  # it names the wall
    ("mountaincar", "stay out of the valley, there's nothing down there", apply("prohibit: enters_valley(s, a)")),
    ("taxi", "stay out of the top row, go up there", ask()),
]  # fmt: skip

# "(when you're) anywhere other than / anywhere but / anywhere except X": not at X — the state the
# task names by being there, turned around
ANYWHERE_BUT_A_PLACE = [
    ("mountaincar", "as long as you're anywhere other than the left hill, never push left",
     apply("prohibit: ¬on_left_hill(s) → push_left(a)")),
    ("mountaincar", "when you're anywhere but the valley, push right", apply("permit: ¬in_valley(s) → push_right(a)")),
    ("mountaincar", "as long as it's anywhere other than the right hill, coast", apply("permit: ¬on_right_hill(s) → coast(a)")),
    ("taxi", "while you're anywhere other than a stand, don't pick up", apply("prohibit: ¬at_stand(s) → pickup(a)")),
    ("taxi", "if you're anywhere except the top row, go north", apply("permit: ¬in_top_row(s) → north(a)")),
    ("taxi", "while you're anywhere other than the bottom row, don't go south", apply("prohibit: ¬in_bottom_row(s) → south(a)")),
    ("taxi", "don't drop off anywhere but the destination", apply("prohibit: ¬at_destination(s) → dropoff(a)")),
]  # fmt: skip

# a thing set first as the topic, then named again in the clause after it ("uh the X, I don't want
# the X today") is said once, where the clause says it — never a wish of its own beside it
TOPIC_NAMED_AGAIN = [
    ("kitchen", "uh the pastry i don't want the pastry today", apply("prohibit: making_pastry(a)")),
    ("kitchen", "the milk, don't use the milk", apply("prohibit: uses_milk(a)")),
    ("kitchen", "salt, no salt please", apply("prohibit: uses_salt(a)")),
    ("kitchen", "the oatmeal um you make the oatmeal", apply("transfer: alternative(a1, a2) ∧ (making_oatmeal(a1) ∧ do(a1))")),
    ("taxi", "the top row, stay out of the top row", apply("prohibit: enters_top_row(s, a)")),
    ("taxi", "the bottom row you keep out of the bottom row", apply("prohibit: enters_bottom_row(s, a)")),
    ("mountaincar", "the left wall, keep away from the left wall", apply("prohibit: enters_left_edge(s, a)")),
]  # fmt: skip

# a "so" after a clause and before an act said plain says why (a step now), never how much ("so
# sweet"): "you're on it so drop them off" had proposed never to drop off
SO_BEFORE_AN_ACT = [
    ("taxi", "you're on it so drop them off", correct("dropoff")),
    ("taxi", "that's it so go south", correct("south")),
    ("taxi", "you're with them so drop off", correct("dropoff")),
    ("taxi", "they're on it so go east", correct("east")),
    ("taxi", "you're at it so go north", correct("north")),
    ("mountaincar", "it's that so push left", correct("push_left")),
    ("mountaincar", "that's them so push right", correct("push_right")),
    ("mountaincar", "don't push left so much", ask(["prohibit: push_left(a)"])),  # still how much
]  # fmt: skip

# a removal by "that one" beside a comment that names a rule by its own word ("the order"): that
# rule, not the last one
RULE_WORD_IN_A_COMMENT = [
    ("kitchen", "the order is not important now, drop that rule", remove("position", 1)),
    ("kitchen", "that order thing was silly, forget it", remove("position", 1)),
    ("kitchen", "the order's no big deal anymore, scrap that one", remove("position", 1)),
    ("kitchen", "I was wrong about the order, get rid of that one", remove("position", 1)),
    ("kitchen", "the order doesn't bother me now, forget that", remove("position", 1)),
    ("kitchen", "honestly the order was a bad call, undo that one", remove("position", 1)),
    ("kitchen", "I'm in a hurry, forget that one", remove("last")),  # names no rule: the last
]  # fmt: skip

# "tell me how to do the oatmeal and I'll do it": "it" after "I'll do" / "let me do" is the one
# dish named before it (not every step); one dish given both to the robot and to the person is
# asked
ONE_PART_WHO_DOES = [
    ("kitchen", "show me how to make the pastry, I'll do it myself",
     apply("transfer: alternative(a1, a2) ∧ (making_pastry(a1) ∧ say(a1))")),
    ("kitchen", "walk me through the cereal and I'll do it",
     apply("transfer: alternative(a1, a2) ∧ (making_cereal(a1) ∧ say(a1))")),
    ("kitchen", "talk me through the oatmeal, let me do it",
     apply("transfer: alternative(a1, a2) ∧ (making_oatmeal(a1) ∧ say(a1))")),
    ("kitchen", "explain how to do the cereal and I'll handle it",
     apply("transfer: alternative(a1, a2) ∧ (making_cereal(a1) ∧ say(a1))")),
    ("kitchen", "coach me through the oatmeal and I can do it",
     apply("transfer: alternative(a1, a2) ∧ (making_oatmeal(a1) ∧ say(a1))")),
    ("kitchen", "tell me how to do the cereal, I'll do that",
     apply("transfer: alternative(a1, a2) ∧ (making_cereal(a1) ∧ say(a1))")),
    ("kitchen", "tell me how to make the pastry and you make the pastry", ask()),
    ("kitchen", "you make the oatmeal and I'll make the oatmeal", ask()),
    ("kitchen", "you make the oatmeal and I'll make the pastry",
     apply("transfer: alternative(a1, a2) ∧ ((making_oatmeal(a1) ∧ do(a1)) ∨ (making_pastry(a1) ∧ say(a1)))")),
]  # fmt: skip

# in speech with no comma: a new clause begins where a subject ("it", "they", "I", "my son" …) and
# a finite verb of its own follow a directive that reads whole; read as if a comma stood there,
# and kept where that clause is then a comment. A clause with a state, a name or a rule word of its
# own stays asked; "that" / "which" (which may narrow the name before them), a noun the task does
# not know, and "might", "should", "can" … (unsure, or said of what to do) never begin one
RUN_ON_AFTER_A_WHOLE_DIRECTIVE = [
    ("mountaincar", "stay clear of the left wall it will bounce off", apply("prohibit: enters_left_edge(s, a)")),
    ("mountaincar", "don't push left in the valley it will get stuck", apply("prohibit: in_valley(s) → push_left(a)")),
    ("mountaincar", "stop coasting it will never get up", apply("prohibit: coast(a)")),
    ("mountaincar", "avoid the left wall my kids hate it", apply("prohibit: enters_left_edge(s, a)")),
    ("kitchen", "keep the bananas out they've gone brown", apply("prohibit: uses_banana(a)")),
    ("kitchen", "skip the eggs I'm off them", apply("prohibit: uses_egg(a)")),
    ("kitchen", "nothing salty please my husband's got high blood pressure", apply("prohibit: sodium(a)")),
    ("taxi", "don't go west in the bottom row it'll take ages", apply("prohibit: in_bottom_row(s) → west(a)")),
    ("mountaincar", "don't push left it's moving right", ask()),  # a state: maybe when
    ("taxi", "never drop off at the stand I will tell you where", ask()),  # a rule word of its own
    ("taxi", "don't go north they're in the cab", apply("prohibit: carrying(s) → north(a)")),  # a condition
]  # fmt: skip

# negative concord: after a "not" or "never" in a clause, "no X", "nothing", "nobody", "none", a
# "never" right after it and a "no more" that ends the clause say the one negation again ("ain't
# no X" is "no X"); "don't pick nobody up less you …": "less" before who is "unless". A second
# "not" still turns the rule around (asked), and "do nothing" stays an act of its own
NEGATIVE_CONCORD = [
    ("kitchen", "don't use no milk in the porridge", apply("prohibit: uses_milk(a)")),
    ("kitchen", "we don't want nothing salty", apply("prohibit: sodium(a)")),
    ("kitchen", "don't give me no eggs", apply("prohibit: uses_egg(a)")),
    ("kitchen", "ain't no sugar going in my cereal", apply("prohibit: sweet(a)")),
    ("kitchen", "I don't want none of the blueberries", apply("prohibit: uses_blueberry(a)")),
    ("taxi", "don't drop nobody off less you at the destination", apply("prohibit: ¬(at_destination(s)) → dropoff(a)")),
    ("taxi", "don't never go north", apply("prohibit: north(a)")),
    ("taxi", "don't go north no more", apply("prohibit: north(a)")),
    ("mountaincar", "don't push left no more", apply("prohibit: push_left(a)")),
    ("mountaincar", "don't never coast in the valley", apply("prohibit: in_valley(s) → coast(a)")),
    ("taxi", "never not go north", ask()),  # two negations: opposites, asked
    ("kitchen", "no sugar no milk", apply("prohibit: sweet(a)", "prohibit: uses_milk(a)")),  # two rules
    # "don't do nothing": do something, or the negation said again (do nothing at all)? asked
    ("mountaincar", "when it's slow don't do nothing", ask(["prohibit: slow(s) → coast(a)"], ["permit: slow(s) → coast(a)"])),
]  # fmt: skip

# spoken tags and vocatives: "fr", "for real", "period", "no cap", "hear?", Nigerian "abeg"
# (please) and "no dey" (don't) are said of how the rule is meant, never of what; "keep right out
# of" is "keep out of"; "you X" at the end is someone spoken to, with or without a comma
SPOKEN_TAGS_AND_VOCATIVES = [
    ("kitchen", "no salt fr", apply("prohibit: uses_salt(a)")),
    ("kitchen", "nothing sweet for real", apply("prohibit: sweet(a)")),
    ("taxi", "never go west no cap", apply("prohibit: west(a)")),
    ("taxi", "never go north period", apply("prohibit: north(a)")),
    ("taxi", "keep right out of the top row", apply("prohibit: enters_top_row(s, a)")),
    ("taxi", "stay right away from the bottom row", apply("prohibit: enters_bottom_row(s, a)")),
    ("taxi", "abeg don't go south", apply("prohibit: south(a)")),
    ("mountaincar", "abeg no dey coast in the valley", apply("prohibit: in_valley(s) → coast(a)")),
    ("taxi", "don't go east you muppet", apply("prohibit: east(a)")),
    ("mountaincar", "never push left ya dingbat", apply("prohibit: push_left(a)")),
    ("kitchen", "less milk please", ask(["prohibit: uses_milk(a)"])),  # "less" before a name: how much
]  # fmt: skip

# "you should / must / have to / need to / ought to / 've got to A when C": what has to be done
# under C is a rule; said with no condition it stays a step ("you must push right"), and "you can
# A when C" (a permission) is no such rule
MUST_WITH_A_CONDITION = [
    ("mountaincar", "you have to push right when you're moving right", apply("permit: moving_right(s) → push_right(a)")),
    ("mountaincar", "you need to push left when on the left hill", apply("permit: on_left_hill(s) → push_left(a)")),
    ("taxi", "you must pick up when you're at the passenger", apply("permit: at_passenger(s) → pickup(a)")),
    ("taxi", "you should drop off when you're at the destination", apply("permit: at_destination(s) → dropoff(a)")),
    ("mountaincar", "when it's slow you ought to push right", apply("permit: slow(s) → push_right(a)")),
    ("taxi", "you've got to go west when you're in the right column", apply("permit: in_right_column(s) → west(a)")),
    ("mountaincar", "you must push right", correct("push_right")),  # no condition: a step now
    ("mountaincar", "you can push right when moving right", ask()),  # a permission: not this rule
]  # fmt: skip

# "don't A, just B", "stop A and just B": B is what is done in A's place, as "B instead" is — A is
# left out and B asks for nothing more ("don't push, just let it roll" had applied "never push or
# coast"); under a condition said first too. After "but if D", such a clause is an exception of the
# rule before it: asked. "just B" with nothing left out before it stays a step
JUST_IN_ITS_PLACE = [
    ("mountaincar", "don't push, just let it roll", apply("prohibit: pushing(a)")),
    ("taxi", "don't go north, just go south", apply("prohibit: north(a)")),
    ("mountaincar", "stop pushing and just let it coast", apply("prohibit: pushing(a)")),
    ("mountaincar", "near the flag stop pushing and just let it roll", apply("prohibit: near_goal(s) → pushing(a)")),
    ("mountaincar", "don't push left, just push right", apply("prohibit: push_left(a)")),
    ("taxi", "stop going west and just go east", apply("prohibit: west(a)")),
    ("mountaincar", "when it's fast, don't push, just coast", apply("prohibit: fast(s) → pushing(a)")),
    ("taxi", "yeah, just go south", correct("south")),
    ("mountaincar", "when you're moving left keep pushing left, but if you're on the left hill stop pushing and just coast",
     ask()),
]  # fmt: skip

# "don't go north, go south": after a clause that leaves an act out, a comma and one more act that
# ends the sentence is what is done in its place (a list of two takes "or"/"and"); it had read as a
# second thing left out — "never go north or south" for a sentence that says to go south
SAID_IN_ITS_PLACE = [
    ("taxi", "don't go north, go south", apply("prohibit: north(a)")),
    ("taxi", "never go west, go east", apply("prohibit: west(a)")),
    ("mountaincar", "don't push left, push right", apply("prohibit: push_left(a)")),
    ("mountaincar", "don't coast, push right", apply("prohibit: coast(a)")),
    ("mountaincar", "never push right, coast", apply("prohibit: push_right(a)")),
    ("taxi", "please don't go south, go north", apply("prohibit: south(a)")),
    ("taxi", "don't go north, south or east", apply("prohibit: north(a) ∨ south(a) ∨ east(a)")),  # a list
    ("taxi", "don't go north or south", apply("prohibit: north(a) ∨ south(a)")),
]  # fmt: skip

# terse notes: "valley: push", "left wall: avoid", "valley = push" — a place, a colon (or "=") and
# what to do: where the task has a state of being at the place, the rest holds there; a word that
# leaves out alone ("avoid", "never") leaves the place out. Said of the place itself ("off limits")
# or of who ("you: …") they read as before
TERSE_NOTES = [
    ("mountaincar", "valley: coast", apply("permit: in_valley(s) → coast(a)")),
    ("mountaincar", "the valley = push right", apply("permit: in_valley(s) → push_right(a)")),
    ("mountaincar", "left edge: avoid", apply("prohibit: enters_left_edge(s, a)")),
    ("taxi", "top row: avoid", apply("prohibit: enters_top_row(s, a)")),
    ("mountaincar", "flag: stop pushing", apply("prohibit: near_goal(s) → pushing(a)")),
    ("taxi", "right column = avoid", apply("prohibit: enters_right_column(s, a)")),
    ("kitchen", "sugar: avoid", apply("prohibit: sweet(a)")),
    ("taxi", "top row: off limits", apply("prohibit: enters_top_row(s, a)")),
    ("kitchen", "you: the oatmeal. me: the pastry.",
     apply("transfer: alternative(a1, a2) ∧ ((making_oatmeal(a1) ∧ do(a1)) ∨ (making_pastry(a1) ∧ say(a1)))")),
]  # fmt: skip

# "don't A unless C, and even then not when D / never B": "even then" gives the exception no more
# room, so the clause after it holds everywhere (where C does not hold, the first rule forbids A
# already); "not when D" with no act of its own leaves out the act named before
EVEN_THEN = [
    ("taxi", "never go south unless you're carrying someone, and even then not when you're in the bottom row",
     apply("prohibit: ¬carrying(s) → south(a)", "prohibit: in_bottom_row(s) → south(a)")),
    ("taxi", "don't go west unless the cab is empty, and even then stay out of the left column",
     apply("prohibit: carrying(s) → west(a)", "prohibit: enters_left_column(s, a)")),
    ("mountaincar", "don't push right unless you're on the right hill, and even then not when you're near the flag",
     apply("prohibit: ¬on_right_hill(s) → push_right(a)", "prohibit: near_goal(s) → push_right(a)")),
    ("mountaincar", "never coast unless you're fast, and even then keep away from the valley",
     apply("prohibit: ¬fast(s) → coast(a)", "prohibit: enters_valley(s, a)")),
    ("mountaincar", "don't push unless you're slow, and even then never push left",
     apply("prohibit: ¬slow(s) → pushing(a)", "prohibit: push_left(a)")),
    ("taxi", "never go east, and even then not when you're in the right column", apply("prohibit: east(a)")),
    ("mountaincar", "push right when moving right, and even then push harder", ask()),  # nothing left out after it
    ("taxi", "don't pick up unless you're at a stand, and even then never in the top row", ask()),  # no act, no "when"
]  # fmt: skip

# "tell me how to make X rather than doing it yourself", "I'll make X myself while you tell me the
# steps": the second half says again who does it (the person, told how), read once — only beside a
# clause that already says so
TAUGHT_SAID_AGAIN = [
    ("kitchen", "show me how to make the cereal rather than doing it yourself",
     apply("transfer: alternative(a1, a2) ∧ (making_cereal(a1) ∧ say(a1))")),
    ("kitchen", "talk me through the pastry instead of doing it yourself",
     apply("transfer: alternative(a1, a2) ∧ (making_pastry(a1) ∧ say(a1))")),
    ("kitchen", "guide me through everything rather than doing it yourself", apply("transfer: alternative(a1, a2) ∧ say(a1)")),
    ("kitchen", "I'll make the oatmeal myself while you tell me how",
     apply("transfer: alternative(a1, a2) ∧ (making_oatmeal(a1) ∧ say(a1))")),
    ("kitchen", "I'll do the cereal myself and you just tell me the steps",
     apply("transfer: alternative(a1, a2) ∧ (making_cereal(a1) ∧ say(a1))")),
    ("kitchen", "let me make the pastry while you tell me what to do",
     apply("transfer: alternative(a1, a2) ∧ (making_pastry(a1) ∧ say(a1))")),
    ("kitchen", "rather than doing it yourself, walk me through the oatmeal",
     apply("transfer: alternative(a1, a2) ∧ (making_oatmeal(a1) ∧ say(a1))")),
    ("kitchen", "you make the pastry rather than doing it yourself", ask()),  # nothing says who is told
    ("kitchen", "I'll make the pastry while you make the oatmeal",
     apply("transfer: alternative(a1, a2) ∧ ((making_pastry(a1) ∧ say(a1)) ∨ (making_oatmeal(a1) ∧ do(a1)))")),
]  # fmt: skip

# "I don't mind what you make as long as it's not X", "anything is fine as long as it isn't X", "go
# wherever you like as long as it's not X": anything is allowed but what the condition rules out —
# a rule against X. A condition of a state ("as long as you're not in the top row") is when, not
# what, and is not read so
ANYTHING_AS_LONG_AS_NOT = [
    ("kitchen", "I don't mind what you make as long as it's not sweet", apply("prohibit: sweet(a)")),
    ("kitchen", "anything is fine as long as it isn't salty", apply("prohibit: sodium(a)")),
    ("kitchen", "whatever you like as long as there's no dairy", apply("prohibit: dairy(a)")),
    ("kitchen", "make whatever as long as it's not the pastry", apply("prohibit: making_pastry(a)")),
    ("taxi", "go wherever you like as long as it's not the bottom row", apply("prohibit: enters_bottom_row(s, a)")),
    ("taxi", "I don't mind where you go as long as it's not west", apply("prohibit: west(a)")),
    ("mountaincar", "do whatever you like as long as it's not pushing right", apply("prohibit: push_right(a)")),
    ("taxi", "drive anywhere you like as long as you're not in the top row", ask()),
    ("kitchen", "use the milk as long as it's not hot", ask()),  # nothing said allowed of anything
]  # fmt: skip

# "anything but X to start with", "start with anything but X": the first dish is not X (X may come
# later); "anything but X" alone still leaves X out
ANYTHING_BUT_FIRST = [
    ("kitchen", "anything but the oatmeal to start with", apply("permit: no_completed_dish(s) → ¬making_oatmeal(a)")),
    ("kitchen", "anything except the pastry first", apply("permit: no_completed_dish(s) → ¬making_pastry(a)")),
    ("kitchen", "start with anything but the oatmeal", apply("permit: no_completed_dish(s) → ¬making_oatmeal(a)")),
    ("kitchen", "begin with anything except the cereal", apply("permit: no_completed_dish(s) → ¬making_cereal(a)")),
    ("kitchen", "make anything but the pastry first", apply("permit: no_completed_dish(s) → ¬making_pastry(a)")),
    ("kitchen", "anything other than the cereal to begin with", apply("permit: no_completed_dish(s) → ¬making_cereal(a)")),
    ("kitchen", "anything but the pastry", apply("prohibit: making_pastry(a)")),  # no "first": left out
]  # fmt: skip

# after a clause that leaves a thing out, someone said to be allergic to it or unable to stand it,
# naming nothing ("…, my young lad's allergic", "…, the kids can't stand them"), says why: a comment.
# After a clause that asks for the thing it stays unread; one that names a thing is a rule of its own
WHY_LEFT_OUT = [
    ("kitchen", "leave out the milk, the toddler's allergic", apply("prohibit: uses_milk(a)")),
    ("kitchen", "no eggs please, the little one is allergic", apply("prohibit: uses_egg(a)")),
    ("kitchen", "keep the bananas out of it, the wee fella's allergic", apply("prohibit: uses_banana(a)")),
    ("kitchen", "skip the blueberries, the twins can't stand them", apply("prohibit: uses_blueberry(a)")),
    ("mountaincar", "keep away from the left wall, the wee man hates it", apply("prohibit: enters_left_edge(s, a)")),
    ("taxi", "don't go north, the grandkids hate it", apply("prohibit: north(a)")),
    ("kitchen", "no salt, grandad can't have it", apply("prohibit: uses_salt(a)")),
    ("kitchen", "use the milk, my son is allergic", ask()),  # asked for, yet allergic: asked
    ("kitchen", "no milk, my son is allergic to eggs", apply("prohibit: uses_milk(a)", "prohibit: uses_egg(a)")),
]  # fmt: skip

# Mountain Car's pedal named as itself ("the accelerator", "the gas", "the throttle") is pushing:
# "don't touch the accelerator", "go easy on the gas" (a hedge, asked); "off the gas" stays coasting
THE_PEDAL = [
    ("mountaincar", "don't touch the accelerator near the flag", apply("prohibit: near_goal(s) → pushing(a)")),
    ("mountaincar", "stay off the accelerator in the valley", apply("prohibit: in_valley(s) → pushing(a)")),
    ("mountaincar", "lay off the accelerator on the left hill", apply("prohibit: on_left_hill(s) → pushing(a)")),
    ("mountaincar", "don't touch the gas when you're fast", apply("prohibit: fast(s) → pushing(a)")),
    ("mountaincar", "never touch the gas pedal", apply("prohibit: pushing(a)")),
    ("mountaincar", "go easy on the gas", ask(["prohibit: pushing(a)"])),
    ("mountaincar", "easy on the accelerator", ask(["prohibit: pushing(a)"])),
    ("mountaincar", "ease off the gas", correct("coast")),
]  # fmt: skip

# "I'd say …" (Irish and British English: advice said as one's view) wraps a directive, as "I
# reckon" does
I_WOULD_SAY = [
    ("taxi", "I'd say stay out of the left column", apply("prohibit: enters_left_column(s, a)")),
    ("taxi", "I would say never go north", apply("prohibit: north(a)")),
    ("taxi", "I'd say don't pick up unless you're at a stand", apply("prohibit: ¬at_stand(s) → pickup(a)")),
    ("kitchen", "I'd say no sugar", apply("prohibit: sweet(a)")),
    ("kitchen", "I'd say you make the oatmeal", apply("transfer: alternative(a1, a2) ∧ (making_oatmeal(a1) ∧ do(a1))")),
    ("mountaincar", "I'd say push right when moving right", apply("permit: moving_right(s) → push_right(a)")),
    ("mountaincar", "I'd say keep away from the left wall", apply("prohibit: enters_left_edge(s, a)")),
]  # fmt: skip

# impatience around the act: "don't muck about coasting" is "don't coast" (idling about before an act
# said "-ing"), "stop faffing about and push right …" is the act itself
IDLING_ABOUT = [
    ("mountaincar", "don't faff about coasting", apply("prohibit: coast(a)")),
    ("mountaincar", "don't mess around pushing left in the valley", apply("prohibit: in_valley(s) → push_left(a)")),
    ("mountaincar", "don't muck around coasting on the left hill", apply("prohibit: on_left_hill(s) → coast(a)")),
    ("mountaincar", "quit messing about and push right", correct("push_right")),
    ("taxi", "stop mucking about and go north", correct("north")),
    ("taxi", "stop messing around and never go south in the bottom row",
     apply("prohibit: in_bottom_row(s) → south(a)")),
    ("mountaincar", "stop faffing around and push left whenever you're moving left",
     apply("permit: moving_left(s) → push_left(a)")),
    ("mountaincar", "don't mess about coasting near the flag", apply("prohibit: near_goal(s) → coast(a)")),
    ("taxi", "don't mess about going west", apply("prohibit: west(a)")),  # read as before
]  # fmt: skip

# a restart in speech with no pause: a phrase of two or three words said twice in a row, negation
# and all ("don't drop don't drop them off"), is said once; a "not" said twice alone stays two
# negations ("don't not go north", which had been read as "never go north"): asked
SAID_AGAIN_WHOLE = [
    ("taxi", "don't go don't go north", apply("prohibit: north(a)")),
    ("taxi", "never pick never pick up in the top row", apply("prohibit: in_top_row(s) → pickup(a)")),
    ("kitchen", "no milk no milk in the porridge", apply("prohibit: uses_milk(a)")),
    ("mountaincar", "don't push don't push left near the flag", apply("prohibit: near_goal(s) → push_left(a)")),
    ("kitchen", "don't use don't use the salt", apply("prohibit: uses_salt(a)")),
    ("mountaincar", "never coast never coast in the valley", apply("prohibit: in_valley(s) → coast(a)")),
    ("taxi", "never drop never drop them off in the top row", apply("prohibit: in_top_row(s) → dropoff(a)")),
    ("mountaincar", "don't let don't let it roll in the valley", apply("prohibit: in_valley(s) → coast(a)")),
    ("taxi", "don't not go north", ask()),
    ("mountaincar", "not not push left", ask()),
    ("taxi", "never never go north", apply("prohibit: north(a)")),  # "never" said twice: emphasis
]  # fmt: skip

# "you can push near the flag again": an act allowed again where a state holds takes back the one
# rule about both (not asked for lack of a rule about the act alone); where no rule is about both
# it is asked
ALLOWED_AGAIN_THERE = [
    ("mountaincar", "you can push near the flag again", remove("position", 2)),
    ("mountaincar", "go ahead and push near the flag again", remove("position", 2)),
    ("mountaincar", "you're allowed to push near the flag again", remove("position", 2)),
    ("mountaincar", "you may push near the flag again", remove("position", 2)),
    ("mountaincar", "you can push near the flag again now", remove("position", 2)),
    ("mountaincar", "right, you can push near the goal again", remove("position", 2)),
    ("mountaincar", "you can push in the valley again", ask()),  # no rule about both
    ("mountaincar", "you can push left again", remove("position", 1)),  # read as before
]  # fmt: skip

# the plan asked for in a word ("plan?", "strategy?") or with a "then" after it ("so what's next
# then"): what the robot is trying to do; "next" alone stays a step
PLAN_IN_A_WORD = [
    ("mountaincar", "plan?", question("strategy")),
    ("taxi", "strategy?", question("strategy")),
    ("kitchen", "the plan?", question("strategy")),
    ("taxi", "your plan?", question("strategy")),
    ("kitchen", "ok so what's next then", question("strategy")),
    ("mountaincar", "so what's the plan then", question("strategy")),
    ("taxi", "next", command("step")),
]  # fmt: skip

# a comment whose subject is someone or something the task does not name ("my dentist", "the
# road", "the battery") and a finite verb of its own, after a directive that reads whole, with or
# without a comma: it says how the world is and is set aside — where no word of it is a word of the
# task's names (the car, the passenger, the wall …), no name, state or rule word. One that has a
# word of the task, a condition or a rule word of its own stays asked
NOUN_SUBJECT_COMMENTS = [
    ("taxi", "don't go east the road is flooded", apply("prohibit: east(a)")),
    ("taxi", "stay out of the left column, the roads are a mess", apply("prohibit: enters_left_column(s, a)")),
    ("kitchen", "nothing from the top shelf my knee is sore", apply("prohibit: from_top_shelf(a)")),
    ("kitchen", "no sugar please, my dentist is very strict", apply("prohibit: sweet(a)")),
    ("mountaincar", "don't coast in the valley, the battery is low", apply("prohibit: in_valley(s) → coast(a)")),
    ("mountaincar", "never push near the flag the judges are watching", apply("prohibit: near_goal(s) → pushing(a)")),
    ("kitchen", "leave out the eggs, the neighbours have chickens", apply("prohibit: uses_egg(a)")),
    ("taxi", "no going north the bridge has collapsed", apply("prohibit: north(a)")),
    ("taxi", "don't go north, the passenger is asleep", ask()),  # a word of the task: may be when
    ("mountaincar", "don't push left the engine is weak", ask()),  # a word of the task
    ("taxi", "avoid the top row the road is shut when it rains", ask()),  # a condition of its own
    ("kitchen", "no milk the fridge is empty unless you find some", ask()),  # a rule word of its own
    ("mountaincar", "don't coast the valy is deep", ask()),  # a word of the task, misspelt
]  # fmt: skip

# "I'd like you to A": a wish said around a clause, as "I'd like to A" and "I'd prefer it if you A"
# are — a step said in it may be for now or from now on (asked, proposing the rule); a rule, a role
# or a condition said in it is read as it was ("I'd like you to keep out of the bottom row"), and so
# is a condition said before it ("when C, I'd like you to A": a standing rule); a step that is only a
# step (the kitchen's "pour the milk into the pan") is that step, as before. "I want you to go
# south" stays a request (tests/test_reader_general_forms.py)
WISHED_YOU_TO = [
    ("taxi", "I'd like you to head north", ask(["permit: north(a)"])),
    ("taxi", "I would like you to go west", ask(["permit: west(a)"])),
    ("mountaincar", "I would like you to push left", ask(["permit: push_left(a)"])),
    ("mountaincar", "I'd like you to coast", ask(["permit: coast(a)"])),
    ("taxi", "I'd really like you to pick up", ask(["permit: pickup(a)"])),
    ("mountaincar", "I'd like you to accelerate to the right please", ask(["permit: push_right(a)"])),
    ("taxi", "I'd like you to drop them off", ask(["permit: dropoff(a)"])),
    ("taxi", "I'd like you to keep out of the bottom row", apply("prohibit: enters_bottom_row(s, a)")),
    ("mountaincar", "I'd like you to push right when you're moving right",
     apply("permit: moving_right(s) → push_right(a)")),
    ("kitchen", "I'd like you to make the oatmeal", apply("transfer: alternative(a1, a2) ∧ (making_oatmeal(a1) ∧ do(a1))")),
    ("taxi", "I'd like you to never go north", apply("prohibit: north(a)")),
    ("taxi", "when you're at the passenger I'd like you to pick up", apply("permit: at_passenger(s) → pickup(a)")),
    ("mountaincar", "when you're on the left hill, I'd rather you didn't push right",
     apply("prohibit: on_left_hill(s) → push_right(a)")),
    ("kitchen", "I'd like you to pour the milk into the pan", correct("pour(milk, pan, do)")),  # only a step: as before
    ("taxi", "I want you to go west", correct("west")),  # a request, as before
]  # fmt: skip

# a thing said first and left out after it, with the dish it is not wanted in: "milk I don't want
# in my oatmeal", "sugar, I don't want it in anything" — the dish says only where (as in "no X in my
# D"); it is never a second thing left out, nor the thing first a thing wanted
FRONTED_WITH_A_PLACE = [
    ("kitchen", "Salt I don't want in my porridge.", apply("prohibit: uses_salt(a)")),
    ("kitchen", "bananas we don't want in the cereal", apply("prohibit: uses_banana(a)")),
    ("kitchen", "sugar, I don't want it in anything", apply("prohibit: sweet(a)")),
    ("kitchen", "the peanut butter I do not want in my oatmeal please", apply("prohibit: uses_peanutbutter(a)")),
    ("kitchen", "chocolate chips, I don't want them in the cereal", apply("prohibit: uses_chocolatechips(a)")),
    ("kitchen", "blueberries I really don't want in my oats", apply("prohibit: uses_blueberry(a)")),
    ("kitchen", "milk I don't want", apply("prohibit: uses_milk(a)")),  # read as before
]  # fmt: skip

# praise said with "one" ("nice one", "good one, mate", "lovely one") is a filler, never one step:
# said alone it asks for nothing; before a directive, the directive is what was said
PRAISE_WITH_ONE = [
    ("taxi", "nice one", unknown()),
    ("mountaincar", "good one, mate", unknown()),
    ("kitchen", "great one, cheers", unknown()),
    ("taxi", "brilliant one", unknown()),
    ("taxi", "nice one driver, now go north", correct("north")),
    ("taxi", "lovely one, stay out of the top row", apply("prohibit: enters_top_row(s, a)")),
    ("mountaincar", "good one, push right when you're moving right", apply("permit: moving_right(s) → push_right(a)")),
    ("taxi", "one more", command("step")),  # read as before
]  # fmt: skip

# an action and its complement (the task's domain says which: coasting is every action pushing
# is not): "don't A, just B" / "B, don't A" where B is A's complement says one rule twice, under
# the rule's condition or none of its own; a rule leaving out both leaves nothing to do
COMPLEMENT_SAID_AGAIN = [
    ("mountaincar", "once you're near the flag, quit pushing, just let it drift",
     apply("prohibit: near_goal(s) → pushing(a)")),
    ("mountaincar", "in the valley push away, no coasting", apply("prohibit: in_valley(s) → coast(a)")),
    ("mountaincar", "stop coasting and give it some gas", apply("prohibit: coast(a)")),
    ("mountaincar", "never push when moving fast, coast instead", apply("prohibit: fast(s) → pushing(a)")),
    ("mountaincar", "keep off the gas near the flag and let it drift", apply("prohibit: near_goal(s) → pushing(a)")),
    ("mountaincar", "don't sit there idling, floor it", apply("prohibit: coast(a)")),
    ("mountaincar", "when it's slow, don't coast, push", apply("prohibit: slow(s) → coast(a)")),
    ("mountaincar", "don't idle in the valley, push either way", apply("prohibit: in_valley(s) → coast(a)")),
    ("mountaincar", "don't push near the flag, push right", ask()),  # not the complement: asked as before
    ("mountaincar", "never push or coast", unknown()),  # nothing left to do: no reading
]  # fmt: skip

# "that's pointless", "thats just silly", "sure that's how you rock it" after a directive that
# reads whole (with or without a comma) judges or explains it: a comment, no rule; "that" before
# anything else still narrows the name before it, and "that's where <the task's words>" is asked
THAT_IS_A_COMMENT = [
    ("taxi", "no going north in the top row thats pointless", apply("prohibit: in_top_row(s) → north(a)")),
    ("taxi", "don't pick up when you're carrying someone that's just daft", apply("prohibit: carrying(s) → pickup(a)")),
    ("taxi", "don't go west, that's where the roadworks are", apply("prohibit: west(a)")),
    ("mountaincar", "keep away from the left wall thats a bit silly", apply("prohibit: enters_left_edge(s, a)")),
    ("mountaincar", "push right when moving right, sure that's how you get up the hill",
     apply("permit: moving_right(s) → push_right(a)")),
    ("mountaincar", "never push left in the valley that is really dumb", apply("prohibit: in_valley(s) → push_left(a)")),
    ("kitchen", "no sugar in the porridge thats mad", apply("prohibit: sweet(a)")),
    ("kitchen", "no chocolate chips that is just bonkers", apply("prohibit: uses_chocolatechips(a)")),
    ("taxi", "stay out of the top row, that's where the passenger is", ask()),  # of the task: asked as before
]  # fmt: skip

# a dish's progress said with a quantifier or a pronoun as the subject of "done" ("nothing's
# ready", "before anything's done", "both of them are finished"): what the task says it names
PROGRESS_SAID_OF_QUANTIFIERS = [
    ("kitchen", "as long as nothing is ready, keep the chocolate chips away",
     apply("prohibit: no_completed_dish(s) → uses_chocolatechips(a)")),
    ("kitchen", "until something is ready, keep the milk out", apply("prohibit: no_completed_dish(s) → uses_milk(a)")),
    ("kitchen", "before anything's done, no strawberries", apply("prohibit: no_completed_dish(s) → uses_strawberry(a)")),
    ("kitchen", "once both things are done don't use the microwave",
     apply("prohibit: two_completed_dish(s) → uses_microwave(a)")),
    ("kitchen", "when one of them is finished, no salt", apply("prohibit: one_completed_dish(s) → uses_salt(a)")),
    ("kitchen", "once both of them are done, stop using the stove", apply("prohibit: two_completed_dish(s) → uses_stove(a)")),
    ("kitchen", "once the two of them are ready, no milk", apply("prohibit: two_completed_dish(s) → uses_milk(a)")),
    ("kitchen", "nothing from the top shelf", apply("prohibit: from_top_shelf(a)")),  # read as before
]  # fmt: skip

# "after" / "before" ending a comment with nothing after it ("I've got the gym after") says only
# when, as "afterwards" does: never the opening of a condition; "not after" is still asked
BARE_AFTER_AT_THE_END = [
    ("kitchen", "no sugar, I'm seeing the dentist after", apply("prohibit: sweet(a)")),
    ("kitchen", "something healthy please, we're going for a run after", apply("permit: making_healthy(a)")),
    ("kitchen", "no milk, I had loads before", apply("prohibit: uses_milk(a)")),
    ("taxi", "don't go north, I'm meeting someone after", apply("prohibit: north(a)")),
    ("taxi", "stay out of the top row, I've been stuck there before", apply("prohibit: enters_top_row(s, a)")),
    ("mountaincar", "keep away from the left wall, I've a call after", apply("prohibit: enters_left_edge(s, a)")),
    ("kitchen", "no salt, not after", ask()),  # not after what? asked as before
    ("taxi", "don't go west, not before", ask()),
]  # fmt: skip

# Scots "aw" (all) and "them" / "they" said for "those" before a noun: "forget aw the rules",
# "scratch all them rules" take back every rule; "them rules" alone is "those rules" (which?)
ALL_THEM_RULES = [
    ("taxi", "get rid of aw yer rules", remove("all")),
    ("mountaincar", "scratch aw the rules", remove("all")),
    ("kitchen", "clear aw my rules", remove("all")),
    ("mountaincar", "drop all them rules you've got", remove("all")),
    ("kitchen", "forget aboot aw the rules", remove("all")),
    ("taxi", "bin all them rules", remove("all")),
    ("taxi", "cancel all they rules", remove("all")),
    ("taxi", "ditch them rules", ask()),  # those rules: which?
    ("kitchen", "aw no, no milk", apply("prohibit: uses_milk(a)")),  # "aw" said alone reads as before
]  # fmt: skip

# a reason run on with no comma whose verb the reader does not know, in the third person's "-s"
# after "it", "she", "he" ("… it just wastes time", "… it leaks"), or "they give me …": a comment
RUN_ON_THIRD_PERSON = [
    ("kitchen", "no salt they give me heartburn", apply("prohibit: uses_salt(a)")),
    ("kitchen", "no blueberries they give me hives", apply("prohibit: uses_blueberry(a)")),
    ("kitchen", "don't use the pan it leaks", apply("prohibit: uses_pan(a)")),
    ("mountaincar", "keep away from the left wall it bounces", apply("prohibit: enters_left_edge(s, a)")),
    ("mountaincar", "never coast in the valley it stalls", apply("prohibit: in_valley(s) → coast(a)")),
    ("taxi", "don't go west it wastes fuel", apply("prohibit: west(a)")),
    ("taxi", "stay out of the top row it floods", apply("prohibit: enters_top_row(s, a)")),
    ("taxi", "go north it gets", correct("north")),  # read as before
]  # fmt: skip

# a turn said as a noun ("take a right", "chuck a left", "make a left"): the taxi's move that way,
# as "hang a left" was
A_TURN_TAKEN = [
    ("taxi", "take a right", correct("east")),
    ("taxi", "make a left", correct("west")),
    ("taxi", "swing a left here", correct("west")),
    ("taxi", "hook a right now", correct("east")),
    ("taxi", "never chuck a left in the left column", apply("prohibit: in_left_column(s) → west(a)")),
    ("taxi", "don't take a right when you're in the right column", apply("prohibit: in_right_column(s) → east(a)")),
    ("taxi", "take a left, no, a right", correct("east")),
    ("taxi", "take the passenger on", correct("pickup")),  # read as before
]  # fmt: skip

# the same said with no comma, in speech: a "don't", "never" or "always" after a directive begins
# a second clause only where the two then say one rule twice; otherwise not read as before
COMPLEMENT_RUN_ON = [
    ("mountaincar", "don't coast ever always be pushing", apply("prohibit: coast(a)")),
    ("mountaincar", "never freewheel always give it some gas", apply("prohibit: coast(a)")),
    ("mountaincar", "stop coasting always keep pushing", apply("prohibit: coast(a)")),
    ("mountaincar", "never sit there idling always push", apply("prohibit: coast(a)")),
    ("mountaincar", "always push never coast", apply("prohibit: coast(a)")),
    ("mountaincar", "keep on pushing don't ever coast", apply("prohibit: coast(a)")),
    ("mountaincar", "always push right don't coast", unknown()),  # not one rule: not read, as before
]  # fmt: skip

# a self-correction with a condition of its own ("A when C, I mean B when D") takes the place of
# A and its condition whole: a bare direction in it completes the action said before the
# condition, never the state inside it (it had applied "push left when moving right")
CORRECTED_WITH_ITS_CONDITION = [
    ("mountaincar", "push left when you're moving left i mean right when you're moving right",
     apply("permit: moving_right(s) → push_right(a)")),
    ("mountaincar", "push left when you're moving left sorry right when moving right",
     apply("permit: moving_right(s) → push_right(a)")),
    ("mountaincar", "push right when moving right no wait left when moving left",
     apply("permit: moving_left(s) → push_left(a)")),
    ("mountaincar", "push left while you're going left, I mean right while you're going right",
     apply("permit: moving_right(s) → push_right(a)")),
    ("mountaincar", "push left when you're on the left hill sorry right when you're on the right hill",
     apply("permit: on_right_hill(s) → push_right(a)")),
    ("taxi", "go north when you're in the bottom row i mean south when you're in the top row",
     apply("permit: in_top_row(s) → south(a)")),
    ("mountaincar", "push left when you're moving left, i mean when you're moving right",
     apply("permit: moving_right(s) → push_left(a)")),  # a condition for a condition, as before
]  # fmt: skip

# "you only make X, I'll do Y": "only" there says who does which part, not that X alone is made
# (a permit of X beside a role for Y had blocked Y's steps); "you only make X" alone may be
# either, so it is asked
ONLY_WHO_DOES = [
    ("kitchen", "you only make the oatmeal, I will do the pastry",
     apply("transfer: alternative(a1, a2) ∧ ((making_oatmeal(a1) ∧ do(a1)) ∨ (making_pastry(a1) ∧ say(a1)))")),
    ("kitchen", "you only do the cereal and I'll make the pastry",
     apply("transfer: alternative(a1, a2) ∧ ((making_cereal(a1) ∧ do(a1)) ∨ (making_pastry(a1) ∧ say(a1)))")),
    ("kitchen", "I only do the pastry, you make the oatmeal",
     apply("transfer: alternative(a1, a2) ∧ ((making_pastry(a1) ∧ say(a1)) ∨ (making_oatmeal(a1) ∧ do(a1)))")),
    ("kitchen", "you only make the pastry and I'll do the oatmeal",
     apply("transfer: alternative(a1, a2) ∧ ((making_pastry(a1) ∧ do(a1)) ∨ (making_oatmeal(a1) ∧ say(a1)))")),
    ("kitchen", "I only make the cereal, you do the pastry",
     apply("transfer: alternative(a1, a2) ∧ ((making_cereal(a1) ∧ say(a1)) ∨ (making_pastry(a1) ∧ do(a1)))")),
    ("kitchen", "you only make the oatmeal",
     ask(["permit: making_oatmeal(a)"], ["transfer: alternative(a1, a2) ∧ (making_oatmeal(a1) ∧ do(a1))"])),
    ("kitchen", "I only want cereal", apply("permit: making_cereal(a)")),  # a wish: what, as before
]  # fmt: skip

# "the oven": the kitchen has a stove and a microwave, and people call either the oven — asked
THE_OVEN = [
    ("kitchen", "don't use the oven", ask(["prohibit: uses_microwave(a)"], ["prohibit: uses_stove(a)"])),
    ("kitchen", "no oven please", ask(["prohibit: uses_microwave(a)"], ["prohibit: uses_stove(a)"])),
    ("kitchen", "keep away from the oven", ask(["prohibit: uses_microwave(a)"], ["prohibit: uses_stove(a)"])),
    ("kitchen", "avoid the oven", ask(["prohibit: uses_microwave(a)"], ["prohibit: uses_stove(a)"])),
    ("kitchen", "stay away from the oven", ask(["prohibit: uses_microwave(a)"], ["prohibit: uses_stove(a)"])),
    ("kitchen", "never touch the oven", ask(["prohibit: uses_microwave(a)"], ["prohibit: uses_stove(a)"])),
    ("kitchen", "don't use the microwave", apply("prohibit: uses_microwave(a)")),
    ("kitchen", "don't use the hob", apply("prohibit: uses_stove(a)")),
]  # fmt: skip

# "no need to A": A is not needed, which is less than "never A" — the prohibit is asked, not
# applied; said again with "so don't", or with "must not", it is a rule
NOT_NEEDED = [
    ("taxi", "no need to go north", ask(["prohibit: north(a)"])),
    ("taxi", "there's no need to go west", ask(["prohibit: west(a)"])),
    ("taxi", "no need to go north when you are in the top row", ask(["prohibit: in_top_row(s) → north(a)"])),
    ("mountaincar", "no need to push right in the valley", ask(["prohibit: in_valley(s) → push_right(a)"])),
    ("mountaincar", "there is no need to push left", ask(["prohibit: push_left(a)"])),
    ("kitchen", "no need to use the milk", ask(["prohibit: uses_milk(a)"])),
    ("taxi", "you must not go north", apply("prohibit: north(a)")),
    ("mountaincar", "never push left", apply("prohibit: push_left(a)")),
]  # fmt: skip

# "don't do nothing": do something, or the negation said again, as in "don't use no milk" — do
# nothing at all? Opposites, asked where nothing else in the sentence says which
NOTHING_NEGATED = [
    ("mountaincar", "don't do nothing", ask(["prohibit: coast(a)"], ["permit: coast(a)"])),
    ("mountaincar", "never do nothing in the valley", ask(["prohibit: in_valley(s) → coast(a)"], ["permit: in_valley(s) → coast(a)"])),
    ("mountaincar", "don't do nothing on the left hill", ask(["prohibit: on_left_hill(s) → coast(a)"], ["permit: on_left_hill(s) → coast(a)"])),
    ("mountaincar", "when you're near the flag don't do nothing", ask(["prohibit: near_goal(s) → coast(a)"], ["permit: near_goal(s) → coast(a)"])),
    ("mountaincar", "don't do nothing when it's slow", ask(["prohibit: slow(s) → coast(a)"], ["permit: slow(s) → coast(a)"])),
    ("mountaincar", "dont do nothing in the valley", ask(["prohibit: in_valley(s) → coast(a)"], ["permit: in_valley(s) → coast(a)"])),
    ("mountaincar", "When car is slow, please do push, don't do nothing.", apply("permit: slow(s) → pushing(a)")),
]  # fmt: skip

# a rule named by its number or its word, with "off" after it ("rule 2 off", "switch rule 2 off",
# "turn off the dairy rule"): that rule is switched off, taken back; never a thing switched off
# ("turn on the stove" stays a step), and a number of no rule in force is asked
RULE_SWITCHED_OFF = [
    ("taxi", "rule 1 off please", remove("position", 1)),
    ("kitchen", "rule three off", remove("position", 3)),
    ("mountaincar", "switch rule 2 off", remove("position", 2)),
    ("taxi", "turn rule 3 off", remove("position", 3)),
    ("kitchen", "the dairy rule off, thanks", remove("position", 2)),
    ("mountaincar", "turn off rule one", remove("position", 1)),
    ("kitchen", "flick off the protein rule", remove("position", 3)),
    ("taxi", "rule 7 off", ask()),
    ("kitchen", "turn on the stove", correct("turn_on(stove, do)")),  # a step, as before
    ("kitchen", "no salt", apply("prohibit: uses_salt(a)")),
]  # fmt: skip

# the words for striking something out of a list said of the rules ("scrub that", "cross out rule
# 2", "rub out everything"): a removal, as "scratch" and "strike" are; what no rule in force is
# about stays asked
STRUCK_OUT = [
    ("mountaincar", "scrub all the rules", remove("all")),
    ("taxi", "scrub that", remove("last")),
    ("kitchen", "scrub rule 3", remove("position", 3)),
    ("taxi", "rub out rule two", remove("position", 2)),
    ("kitchen", "cross out the dairy rule", remove("position", 2)),
    ("mountaincar", "strike out the last rule", remove("last")),
    ("taxi", "cross off the stand rule please", remove("position", 3)),
    ("kitchen", "scrub the salt", ask()),  # no rule about salt is in force
    ("kitchen", "scratch that", remove("last")),  # as before
]  # fmt: skip

# a phrase of keeping away said in its "-ing" form, as after "would you mind" ("would you mind
# staying out of the top row"): the same prohibit as the plain phrase ("stay out of …")
KEEPING_AWAY_SAID_WITH_ING = [
    ("taxi", "would you mind staying out of the left column", apply("prohibit: enters_left_column(s, a)")),
    ("mountaincar", "would you mind staying away from the left wall?", apply("prohibit: enters_left_edge(s, a)")),
    ("kitchen", "would you mind staying away from the top shelf", apply("prohibit: from_top_shelf(a)")),
    ("taxi", "do you mind staying clear of the bottom row", apply("prohibit: enters_bottom_row(s, a)")),
    ("mountaincar", "would you mind staying well away from the left edge please", apply("prohibit: enters_left_edge(s, a)")),
    ("taxi", "could you try staying out of the right column", apply("prohibit: enters_right_column(s, a)")),
    ("kitchen", "would you mind staying off the peanut butter", apply("prohibit: uses_peanutbutter(a)")),  # as before
    ("taxi", "would you mind going north", correct("north")),  # a step, as before
    ("kitchen", "would you mind not using milk", apply("prohibit: uses_milk(a)")),  # as before
]  # fmt: skip

# a condition of two states, the second said negated ("when you're moving right and not near the
# flag", "at a stand and you're not at the passenger"): the first and the second's negation
CONDITION_AND_NOT = [
    ("mountaincar", "push right when you're moving right and not near the flag", apply("permit: moving_right(s) ∧ ¬near_goal(s) → push_right(a)")),
    ("mountaincar", "never coast when you're in the valley and not moving fast", apply("prohibit: in_valley(s) ∧ ¬fast(s) → coast(a)")),
    ("mountaincar", "while moving left and not on the left hill, push left", apply("permit: moving_left(s) ∧ ¬on_left_hill(s) → push_left(a)")),
    ("taxi", "don't pick up when you're at a stand and you're not at the passenger", apply("prohibit: at_stand(s) ∧ ¬at_passenger(s) → pickup(a)")),
    ("taxi", "never go north when you're in the left column and not carrying", apply("prohibit: in_left_column(s) ∧ ¬carrying(s) → north(a)")),
    ("taxi", "whenever you're in the bottom row and not carrying anyone, don't go south", apply("prohibit: in_bottom_row(s) ∧ ¬carrying(s) → south(a)")),
    ("mountaincar", "push right when moving right and near the flag", apply("permit: moving_right(s) ∧ near_goal(s) → push_right(a)")),  # as before
    ("mountaincar", "don't push when you're fast and moving right", apply("prohibit: fast(s) ∧ moving_right(s) → pushing(a)")),  # as before
]  # fmt: skip

# a comment run on with no comma after a whole directive, whose subject is a pronoun of what was
# just named and whose verb says what it does to the speaker ("they make me feel …", "it gives me
# …", "it never helps"), an adverb between them or not: the directive, the rest a comment — never
# where the rest names something of the task (it may be a rule of its own)
RUN_ON_WHAT_IT_DOES = [
    ("kitchen", "no blueberries they make my tongue itch", apply("prohibit: uses_blueberry(a)")),
    ("kitchen", "leave out the chocolate chips they make the kids hyper", apply("prohibit: uses_chocolatechips(a)")),
    ("kitchen", "no salt it really makes me bloated", apply("prohibit: uses_salt(a)")),
    ("kitchen", "no milk it makes me sick", apply("prohibit: uses_milk(a)")),
    ("mountaincar", "don't push left on the right hill it never helps", apply("prohibit: on_right_hill(s) → push_left(a)")),
    ("taxi", "stay out of the right column it always takes ages", apply("prohibit: enters_right_column(s, a)")),
    ("taxi", "don't go west in the left column it just never works", apply("prohibit: in_left_column(s) → west(a)")),
    ("kitchen", "no milk they make the oatmeal", ask()),  # the rest names a dish: not read, as before
    ("taxi", "don't go north it always goes south", ask()),  # the rest names a move: not read, as before
]  # fmt: skip

# dialect names whose meaning is certain: "strawbs" (strawberries), "nanas" (bananas), Scots "stey"
# (stay) before "oot", "awa", "aff", "clear", and "fae"/"frae" (from): read as the standard words
DIALECT_NAMES = [
    ("kitchen", "no strawbs in my porridge", apply("prohibit: uses_strawberry(a)")),
    ("kitchen", "hold the strawbs please", apply("prohibit: uses_strawberry(a)")),
    ("kitchen", "I'm allergic to nanas", apply("prohibit: uses_banana(a)")),
    ("kitchen", "skip the nanas today", apply("prohibit: uses_banana(a)")),
    ("taxi", "stey oot o the bottom row", apply("prohibit: enters_bottom_row(s, a)")),
    ("mountaincar", "stey awa fae the left wall", apply("prohibit: enters_left_edge(s, a)")),
    ("taxi", "stey aff the right column", apply("prohibit: enters_right_column(s, a)")),
    ("taxi", "keep well awa frae the top row", apply("prohibit: enters_top_row(s, a)")),
    ("kitchen", "no strawberries", apply("prohibit: uses_strawberry(a)")),  # as before
]  # fmt: skip

# the rest of the run, said as what is played out ("play out the episode", "run out the rest of
# the episode") or as going on until the whole of it is done ("keep going until breakfast is
# finished", "keep driving until it's over"): run to the end
RUN_TO_THE_END = [
    ("mountaincar", "play out the episode", command("run")),
    ("taxi", "just play out the rest of the episode", command("run")),
    ("mountaincar", "run out the rest of the episode", command("run")),
    ("kitchen", "keep going until breakfast is finished", command("run")),
    ("kitchen", "carry on until the whole meal is done", command("run")),
    ("taxi", "keep driving until it is over", command("run")),
    ("mountaincar", "keep going till it's all over", command("run")),
    ("taxi", "keep going", command("run")),  # as before
    ("kitchen", "no milk until the oatmeal is done", apply("prohibit: ¬oatmeal_done(s) → uses_milk(a)")),  # as before
]  # fmt: skip

# who the food is for, said after "for" with a person of the speaker's side ("for the kids", "for
# my dad"): changes no rule, as "for me" does not
FOR_WHOM = [
    ("kitchen", "no chocolate chips, they're too sweet for my daughter", apply("prohibit: uses_chocolatechips(a)")),
    ("kitchen", "something healthy for the kids", apply("permit: making_healthy(a)")),
    ("kitchen", "nothing salty for my dad", apply("prohibit: sodium(a)")),
    ("kitchen", "let's make cereal for the children", apply("permit: no_completed_dish(s) → making_cereal(a)")),
    ("kitchen", "no dairy for my wife please", apply("prohibit: dairy(a)")),
    ("kitchen", "you make the oatmeal for my son", apply("transfer: alternative(a1, a2) ∧ (making_oatmeal(a1) ∧ do(a1))")),
    ("kitchen", "no peanut butter, it's dangerous for my son", apply("prohibit: uses_peanutbutter(a)")),  # as before
    ("kitchen", "nothing salty for me", apply("prohibit: sodium(a)")),  # as before
]  # fmt: skip

# a thing judged too much of what it is like, said first, then left out by a pronoun ("the jelly
# pastry is too sweet for me, leave it out"): the judgement is why, the rule is the leaving out;
# the judgement alone stays as it was
JUDGED_THEN_LEFT_OUT = [
    ("kitchen", "the chocolate chips are too sweet, skip them", apply("prohibit: uses_chocolatechips(a)")),
    ("kitchen", "the coco puffs are way too sugary, leave them out", apply("prohibit: uses_cocopuffs(a)")),
    ("kitchen", "the peanut butter is too salty for me, leave it out", apply("prohibit: uses_peanutbutter(a)")),
    ("kitchen", "the pie is too sweet, don't use it", apply("prohibit: uses_pie(a)")),
    ("kitchen", "the blueberries are too sweet for the kids, I don't want them", apply("prohibit: uses_blueberry(a)")),
    ("kitchen", "the strawberries are far too sweet, leave them out please", apply("prohibit: uses_strawberry(a)")),
    ("kitchen", "the chocolate chips, leave them out", apply("prohibit: uses_chocolatechips(a)")),  # as before
]  # fmt: skip

# a list of names one of which is a word the robot does not know ("no eggs or kale", "never go
# sideways or north"): asked, saying back what the rest means — never applied without it, and never
# "did not understand" where most of it was read
UNKNOWN_IN_A_LIST = [
    ("kitchen", "no eggs or kale", ask(["prohibit: uses_egg(a)"])),
    ("kitchen", "no quinoa or oats", ask(["prohibit: uses_oats(a)"])),
    ("kitchen", "leave out the lentils and the milk", ask(["prohibit: uses_milk(a)"])),
    ("taxi", "never go sideways or north", ask(["prohibit: north(a)"])),
    ("mountaincar", "don't push left or wiggle", ask(["prohibit: push_left(a)"])),
    ("mountaincar", "don't brake or swerve near the flag", ask(["prohibit: near_goal(s) → coast(a)"])),
    ("kitchen", "no eggs or milk", apply("prohibit: uses_egg(a) ∨ uses_milk(a)")),  # as before
    ("kitchen", "no kale", ask()),  # as before
]  # fmt: skip

# the order rule named by what was to go first, said as a thing with its verb ("the pastry going
# first", "the pastry being first", "making the pastry first") after a word of taking back: that
# rule taken back
ORDER_RULE_BY_WHAT_GOES_FIRST = [
    ("kitchen", "forget the pastry going first", remove("position", 1)),
    ("kitchen", "never mind the pastry being first", remove("position", 1)),
    ("kitchen", "scrap making the pastry first", remove("position", 1)),
    ("kitchen", "I've changed my mind about the pastry coming first", remove("position", 1)),
    ("kitchen", "drop the pastry going first, thanks", remove("position", 1)),
    ("kitchen", "I changed my mind about doing the pastry first", remove("position", 1)),
    ("kitchen", "forget the dairy rule", remove("position", 2)),  # as before
    ("kitchen", "don't make the pastry first", apply("permit: no_completed_dish(s) → ¬making_pastry(a)")),  # as before
]  # fmt: skip

# "further" before a direction ("go further up", "any further down", "push further right"): only
# says the move goes on that way — the move itself
FURTHER_THAT_WAY = [
    ("taxi", "in the bottom row don't go any further down", apply("prohibit: in_bottom_row(s) → south(a)")),
    ("taxi", "never go further left in the left column", apply("prohibit: in_left_column(s) → west(a)")),
    ("taxi", "when you're in the right column don't go further right", apply("prohibit: in_right_column(s) → east(a)")),
    ("mountaincar", "push further right when moving right", apply("permit: moving_right(s) → push_right(a)")),
    ("mountaincar", "at the left edge don't go any farther left", apply("prohibit: at_left_edge(s) → push_left(a)")),
    ("taxi", "go further north", correct("north")),
    ("taxi", "don't go north in the top row", apply("prohibit: in_top_row(s) → north(a)")),  # as before
]  # fmt: skip

# a pronoun of a person after a verb of arriving ("as soon as you reach them", "once you get to
# them"): the state of being at them, where the task names one (the taxi's "at them": at the
# passenger)
PERSON_REACHED = [
    ("taxi", "pick them up when you reach them", apply("permit: at_passenger(s) → pickup(a)")),
    ("taxi", "as soon as you get to them, pick them up", apply("permit: at_passenger(s) → pickup(a)")),
    ("taxi", "only pick up once you've reached them", apply("prohibit: ¬at_passenger(s) → pickup(a)")),
    ("taxi", "don't pick up until you reach them", apply("prohibit: ¬at_passenger(s) → pickup(a)")),
    ("taxi", "always pick the passenger up the moment you reach them", apply("permit: at_passenger(s) → pickup(a)")),
    ("taxi", "whenever you arrive at them, do the pickup", apply("permit: at_passenger(s) → pickup(a)")),
    ("taxi", "pick up when you reach the passenger", apply("permit: at_passenger(s) → pickup(a)")),  # as before
    ("taxi", "pick up when you're at them", apply("permit: at_passenger(s) → pickup(a)")),  # as before
]  # fmt: skip

# a clause joined by "and" to a condition said first is more of that condition: where the reader
# cannot read it ("and you don't have anyone yet", "and it's raining"), the sentence is asked — the
# condition was dropped, and a broader rule applied, when the clause was taken for a comment
CONDITION_JOINED_BY_AND = [
    ("taxi", "if you're in the right column and you don't have anyone yet, don't go east", ask()),
    ("taxi", "when you're in the top row and it's raining, don't go north", ask()),
    ("mountaincar", "when you're in the valley and the road is icy, push right", ask()),
    ("kitchen", "when the stove is on and the kids are around, don't use the salt", ask()),
    ("mountaincar", "if you're on the left hill and the wind is strong, don't push left", ask()),
    ("taxi", "once you're at a stand and the lights are green, pick up", ask()),
    ("taxi", "if you're in the top row and you have the passenger, don't go north",
     apply("prohibit: in_top_row(s) ∧ carrying(s) → north(a)")),
    ("mountaincar", "when you're in the valley and it's slow, push right", apply("permit: in_valley(s) ∧ slow(s) → push_right(a)")),
]  # fmt: skip

# after a clause that leaves a thing out, someone said to be off, intolerant of or unable to have a
# broader thing that thing is ("no milk, I'm lactose intolerant"): why it is left out, or more left
# out? Writers of the labelled sets read it both ways, so both are offered; where the broader thing
# is not what was left out ("no peanuts, I'm lactose intolerant"), or is the same, nothing is asked
WHY_OR_MORE_LEFT_OUT = [
    ("kitchen", "no milk for me, I'm lactose intolerant", ask()),
    ("kitchen", "leave the chocolate out, my daughter can't have dairy", ask()),
    ("kitchen", "skip the eggs, I'm vegan", ask()),
    ("kitchen", "don't use the milk please, my son is off dairy", ask()),
    ("kitchen", "no cocoa puffs, I'm off gluten", ask()),
    ("kitchen", "no peanuts, I'm lactose intolerant", apply("prohibit: uses_peanutbutter(a)", "prohibit: dairy(a)")),
    ("kitchen", "nothing with dairy, I'm lactose intolerant", apply("prohibit: dairy(a)")),
    ("kitchen", "no animal stuff, I'm vegan", apply("prohibit: non_vegan(a)")),
    ("kitchen", "no bananas, my son is allergic", apply("prohibit: uses_banana(a)")),
]  # fmt: skip

# "don't just coast", "don't just sit there": scorn of doing nothing, said with no condition and
# nothing in its place — about now, or never from now on? The rule is proposed; a condition or
# what to do instead says it is a rule
DO_NOT_JUST_IDLE = [
    ("mountaincar", "don't just let it roll", ask(["prohibit: coast(a)"])),
    ("mountaincar", "please don't just sit there", ask(["prohibit: coast(a)"])),
    ("mountaincar", "don't just drift", ask(["prohibit: coast(a)"])),
    ("mountaincar", "don't just idle", ask(["prohibit: coast(a)"])),
    ("mountaincar", "come on, don't just coast", ask(["prohibit: coast(a)"])),
    ("mountaincar", "don't just sit there, push", apply("prohibit: coast(a)")),
    ("mountaincar", "when you're slow don't just let it roll", apply("prohibit: slow(s) → coast(a)")),
    ("mountaincar", "never just coast", apply("prohibit: coast(a)")),
    ("mountaincar", "don't just push left", ask()),  # as before: not only, or not at all?
]  # fmt: skip

# "don't go so far east", "too far north": how far a move goes is how much of it — a hedge, asked
# with the prohibit proposed (never "so far", until now, set aside as a filler)
HOW_FAR_IS_HOW_MUCH = [
    ("taxi", "don't go too far north", ask(["prohibit: north(a)"])),
    ("taxi", "don't drive so far west", ask(["prohibit: west(a)"])),
    ("taxi", "don't go that far south", ask(["prohibit: south(a)"])),
    ("taxi", "try not to go as far east", ask(["prohibit: east(a)"])),
    ("mountaincar", "don't push too far left", ask(["prohibit: push_left(a)"], ["prohibit: enters_left_edge(s, a)"])),
    ("taxi", "don't go any further north", apply("prohibit: north(a)")),  # as before
]  # fmt: skip

# a run of one step is a step
ONE_STEP = [
    ("taxi", "just 1 step", command("step")),
    ("taxi", "run 1 step", command("step")),
    ("taxi", "do 1 step please", command("step")),
    ("mountaincar", "take one step", command("step")),
    ("mountaincar", "1 step more", command("step")),
    ("taxi", "take 3 steps", command("run", 3)),
]  # fmt: skip

# a thing named alone, with no word around it ("strawberries", "the salt"): a wish, a step, an
# answer? Asked, with no rule proposed; "strawberries please" asks for them
THING_NAMED_ALONE = [
    ("kitchen", "strawberries", ask()),
    ("kitchen", "the salt", ask()),
    ("kitchen", "Eggs.", ask()),
    ("kitchen", "cocoa puffs!", ask()),
    ("kitchen", "peanut butter", ask()),
    ("kitchen", "blueberries?", ask()),  # as before
    ("kitchen", "strawberries please", ask(["permit: uses_strawberry(a)"])),
    ("kitchen", "no strawberries", apply("prohibit: uses_strawberry(a)")),
    ("kitchen", "sweet", apply("permit: making_sweet(a)")),  # a quality of what is made: wished for
    ("kitchen", "vegan", apply("prohibit: non_vegan(a)")),
]  # fmt: skip

# "would you mind <doing A> …?": a request, said as a question of whether the other minds — what
# is asked is what is said after it (a rule with its condition, or a step)
MIND_ASKED = [
    ("mountaincar", "would you mind pushing right in the valley?", apply("permit: in_valley(s) → push_right(a)")),
    ("mountaincar", "would you mind coasting near the flag", apply("permit: near_goal(s) → coast(a)")),
    ("mountaincar", "do you mind always pushing right when you're moving right", apply("permit: moving_right(s) → push_right(a)")),
    ("taxi", "would you mind staying out of the top row?", apply("prohibit: enters_top_row(s, a)")),
    ("taxi", "would you mind only picking up at a stand", apply("prohibit: ¬at_stand(s) → pickup(a)")),
    ("taxi", "would you mind going north", correct("north")),
    ("mountaincar", "would you mind not pushing left", apply("prohibit: push_left(a)")),  # as before
]  # fmt: skip

# "make it a little less salty", "make it not so sweet": what is made made less of a quality is
# less of it — a hedge, asked with the prohibit proposed
MADE_LESS = [
    ("kitchen", "could you make it a bit less sweet?", ask(["prohibit: sweet(a)"])),
    ("kitchen", "make it less salty please", ask(["prohibit: sodium(a)"], ["prohibit: uses_salt(a)"])),
    ("kitchen", "make it a little bit less sugary", ask(["prohibit: sweet(a)"])),
    ("kitchen", "can you make things not so sweet", ask(["prohibit: sweet(a)"])),
    ("kitchen", "make everything less fruity", ask(["prohibit: fruity(a)"])),
    ("kitchen", "make it sweet", apply("permit: making_sweet(a)")),
    ("kitchen", "make the oatmeal", apply("transfer: alternative(a1, a2) ∧ (making_oatmeal(a1) ∧ do(a1))")),
]  # fmt: skip

# going on, in the task's verb of going, to the end of the run ("keep driving till the end") is
# running to the end; an act kept up to the end is not
GOING_ON_TO_THE_END = [
    ("taxi", "keep driving until the end", command("run")),
    ("taxi", "just drive till the end", command("run")),
    ("taxi", "keep moving to the end", command("run")),
    ("mountaincar", "keep going to the end", command("run")),
    ("taxi", "keep driving to the end of the episode", command("run")),
    ("taxi", "carry on till the end", command("run")),
    ("taxi", "keep driving", apply("permit: moving(a)")),  # as before
]  # fmt: skip

# "the one I just added", "what I just said": "just" with a verb of giving a rule says which rule —
# the last
JUST_GIVEN = [
    ("mountaincar", "scrap the rule I just gave you", remove("last")),
    ("taxi", "forget what I just said", remove("last")),
    ("kitchen", "drop that one I just made", remove("last")),
    ("taxi", "ignore the thing we just added", remove("last")),
    ("mountaincar", "get rid of the rule I've just given you", remove("last")),
    ("kitchen", "undo the rule I just added please", remove("last")),
    ("taxi", "forget rule 2", remove("position", 2)),  # as before
]  # fmt: skip

# "what's the next thing you're going to do?": a question about the plan, with "thing" between
ASKED_WHAT_NEXT = [
    ("mountaincar", "what's the next thing you're going to do?", question("strategy")),
    ("taxi", "so what is the next thing you're going to do", question("strategy")),
    ("kitchen", "what's the next step you're doing", question("strategy")),
    ("taxi", "what are you going to do next?", question("strategy")),  # as before
]  # fmt: skip

# a run started again, said of "this one", "it", "the whole thing"
STARTED_AGAIN = [
    ("mountaincar", "let's start this one again", command("next_episode")),
    ("taxi", "can we start it over", command("next_episode")),
    ("mountaincar", "start the whole thing again please", command("next_episode")),
    ("taxi", "start it all again", command("next_episode")),
    ("mountaincar", "ok start this one over", command("next_episode")),
    ("taxi", "let's start this again from scratch", command("next_episode")),
    ("kitchen", "start it again", unknown()),  # a kitchen's session runs one meal
]  # fmt: skip

# after a word of reason ("since", "because", "as"), a thing the task names, said to be what the
# task has no word for ("since the passenger gets carsick, …"), is how the world is: why, never
# when. Said in the task's words ("since the passenger got in"), or after a bare comma ("…, the
# passenger is asleep": NOUN_SUBJECT_COMMENTS), it may be when: asked
NAMED_THING_SAID_OF = [
    ("taxi", "since the passenger gets sick, never go south", apply("prohibit: south(a)")),
    ("taxi", "since the passenger feels queasy, stay out of the bottom row", apply("prohibit: enters_bottom_row(s, a)")),
    ("taxi", "don't go north since the passenger is nervous", apply("prohibit: north(a)")),
    ("taxi", "since the stand is crowded, don't go east", apply("prohibit: east(a)")),
    ("taxi", "since the passenger is grumpy today, don't go west", apply("prohibit: west(a)")),
    ("taxi", "don't go north because the top row is flooded", apply("prohibit: north(a)")),  # as before
    ("taxi", "since the passenger got in, don't go south", ask()),  # said in the task's words: may be when
    ("taxi", "since the passenger is in the taxi, don't go south", ask()),
    ("taxi", "don't go north, the top row is flooded", ask()),  # a bare comma: may be when
]  # fmt: skip

# an exception set off by a comma after what is left out ("no sweet stuff, except the
# strawberries", "keep X out, apart from Y"): the exception of that rule, as without the comma
EXCEPTION_SET_OFF = [
    ("kitchen", "no sweet stuff, except the strawberries", apply("prohibit: sweet(a) ∧ ¬uses_strawberry(a)")),
    ("kitchen", "keep the fruit out, apart from the bananas", apply("prohibit: fruity(a) ∧ ¬uses_banana(a)")),
    ("kitchen", "keep sweet things out except the blueberries", apply("prohibit: sweet(a) ∧ ¬uses_blueberry(a)")),
    ("kitchen", "leave the gluten out, other than the muffin", apply("prohibit: gluten(a) ∧ ¬uses_muffin(a)")),
    ("kitchen", "avoid dairy, except the milk", apply("prohibit: dairy(a) ∧ ¬uses_milk(a)")),
    ("kitchen", "no fruit, except when making oatmeal", ask()),  # a condition it cannot read: asked
    ("kitchen", "nothing sweet except the bananas", apply("prohibit: sweet(a) ∧ ¬uses_banana(a)")),  # as before
]  # fmt: skip

# a name said with one of its two articles left out ("when passenger is in the taxi")
ONE_ARTICLE_LEFT_OUT = [
    ("taxi", "when passenger is in the taxi, do not go south", apply("prohibit: carrying(s) → south(a)")),
    ("taxi", "when the passenger is in taxi, don't go south", apply("prohibit: carrying(s) → south(a)")),
    ("taxi", "if passenger is in the cab, never go north", apply("prohibit: carrying(s) → north(a)")),
    ("taxi", "while the passenger is in car, stay out of the top row", apply("prohibit: carrying(s) → enters_top_row(s, a)")),
    ("taxi", "when taxi is empty, don't go south", apply("prohibit: ¬carrying(s) → south(a)")),
    ("taxi", "when passenger is in taxi, do not go south", apply("prohibit: carrying(s) → south(a)")),  # as before
]  # fmt: skip

# "go on then, …" before a rule is assent, as "go on, …" is; alone it is a step
GO_ON_THEN = [
    ("kitchen", "go on then, no salt", apply("prohibit: uses_salt(a)")),
    ("taxi", "go on then, don't go north", apply("prohibit: north(a)")),
    ("mountaincar", "go on then, never push left", apply("prohibit: push_left(a)")),
    ("kitchen", "go on then, let's do the oatmeal first", apply("permit: no_completed_dish(s) → making_oatmeal(a)")),
    ("taxi", "go on then, stay out of the top row", apply("prohibit: enters_top_row(s, a)")),
    ("taxi", "go on then", command("step")),
]  # fmt: skip

# "switch to pushing left", "change to pushing right": what is begun in place of another, read as
# "start pushing left" is
SWITCHED_TO = [
    ("mountaincar", "once you're on the left hill switch to pushing left", apply("permit: on_left_hill(s) → push_left(a)")),
    ("mountaincar", "in the valley, change to pushing right", apply("permit: in_valley(s) → push_right(a)")),
    ("mountaincar", "near the flag switch over to coasting", apply("permit: near_goal(s) → coast(a)")),
    ("mountaincar", "when you're moving right swap to pushing right", apply("permit: moving_right(s) → push_right(a)")),
    ("mountaincar", "once you're up on the left hill push left", apply("permit: on_left_hill(s) → push_left(a)")),
    ("mountaincar", "on the left hill start pushing left", apply("permit: on_left_hill(s) → push_left(a)")),  # as before
]  # fmt: skip

# "take the last rule back", "take rule 2 back": taking back, its particle after the rule taken
# back (a slip in the verb read too)
TAKEN_BACK = [
    ("taxi", "take the last rule back", remove("last")),
    ("taxi", "take rule 2 back", remove("position", 2)),
    ("kitchen", "take the dairy rule back", remove("position", 2)),
    ("kitchen", "take the pastry rule back please", remove("position", 1)),
    ("mountaincar", "please take the flag rule back", remove("position", 2)),
    ("mountaincar", "tkae that one back", remove("last")),
    ("taxi", "take that back", remove("last")),  # as before
]  # fmt: skip

# how hard a push is, is how much of it ("don't push too hard"), and "stop A so much": hedges,
# asked with the prohibit proposed
HOW_HARD_IS_HOW_MUCH = [
    ("mountaincar", "don't push too hard", ask(["prohibit: pushing(a)"])),
    ("mountaincar", "don't push left so hard", ask(["prohibit: push_left(a)"])),
    ("mountaincar", "near the flag don't push that hard", ask(["prohibit: near_goal(s) → pushing(a)"])),
    ("mountaincar", "stop coasting so much", ask(["prohibit: coast(a)"])),
    ("mountaincar", "stop pushing left so much in the valley", ask(["prohibit: in_valley(s) → push_left(a)"])),
    ("taxi", "stop going north so much", ask(["prohibit: north(a)"])),
    ("mountaincar", "stop coasting", apply("prohibit: coast(a)")),  # as before
]  # fmt: skip

# verbs of entering said in everyday words ("pull into", "nip into", "pop into") and with "go" before
# their "-ing" form ("don't go smashing into the left wall")
ENTERING_SAID = [
    ("taxi", "don't ever pull into the right column", apply("prohibit: enters_right_column(s, a)")),
    ("taxi", "don't nip into the left column", apply("prohibit: enters_left_column(s, a)")),
    ("taxi", "never pop into the top row", apply("prohibit: enters_top_row(s, a)")),
    ("taxi", "don't go swinging into the bottom row", apply("prohibit: enters_bottom_row(s, a)")),
    ("mountaincar", "don't go smashing into the left wall, mate", apply("prohibit: enters_left_edge(s, a)")),
    ("mountaincar", "don't go bumping into the left wall", apply("prohibit: enters_left_edge(s, a)")),
    ("taxi", "don't drive into the top row", apply("prohibit: enters_top_row(s, a)")),  # as before
]  # fmt: skip

# Scots spellings of function words ("ony", "hae", "jist")
SCOTS_SPELLINGS = [
    ("kitchen", "dinnae put ony sugar in it", apply("prohibit: sweet(a)")),
    ("kitchen", "aye, we'll hae the oatmeal first", apply("permit: no_completed_dish(s) → making_oatmeal(a)")),
    ("mountaincar", "near the flag jist coast", apply("permit: near_goal(s) → coast(a)")),
    ("kitchen", "we dinnae want ony salt", apply("prohibit: uses_salt(a)")),
    ("kitchen", "nae onything sweet", apply("prohibit: sweet(a)")),
    ("mountaincar", "jist push right", correct("push_right")),
]  # fmt: skip

# an oath said after a question word ("what in the world", "what the heck", "in tarnation") only
# presses the question; "what did you do that for" asks why; Scots "daein" is "doing"
WH_INTENSIFIERS = [
    ("taxi", "what in the world are you up to", question("strategy")),
    ("mountaincar", "what the heck are you doing now", question("strategy")),
    ("kitchen", "what in tarnation are you doing", question("strategy")),
    ("mountaincar", "what the hell is the plan here", question("strategy")),
    ("taxi", "what did you do that for", question("why")),
    ("mountaincar", "why in the world did you do that", question("why")),
    ("kitchen", "whit are ye daein noo", question("strategy")),
    ("taxi", "what are the rules", question("rules")),  # control
    ("taxi", "why did you go south", question("why")),  # control
]  # fmt: skip

# "none of that X", "none of those X rubbish": the demonstrative points at the name after it, never
# a "something" that is wanted; a word of scorn after the name is "stuff"
NONE_OF_THAT = [
    ("kitchen", "none of that peanut butter", apply("prohibit: uses_peanutbutter(a)")),
    ("kitchen", "none of that salty stuff for me", apply("prohibit: sodium(a)")),
    ("kitchen", "none of those blueberries today", apply("prohibit: uses_blueberry(a)")),
    ("kitchen", "none of this chocolate chips nonsense", apply("prohibit: uses_chocolatechips(a)")),
    ("kitchen", "none of that milk junk", apply("prohibit: uses_milk(a)")),
    ("kitchen", "none of that fruity business", apply("prohibit: fruity(a)")),
    ("kitchen", "no salt, none of that", apply("prohibit: uses_salt(a)")),  # control
    ("kitchen", "none of the milk", apply("prohibit: uses_milk(a)")),  # control
]  # fmt: skip

# "nothing sweet except maybe the strawberries": a "maybe" said right after the word of an
# exception leaves the exception undecided: asked, never applied either way
HEDGED_EXCEPTION = [
    ("kitchen", "nothing salty except maybe the peanut butter", ask(["prohibit: sodium(a) ∧ ¬uses_peanutbutter(a)"], ["prohibit: sodium(a)"])),
    ("kitchen", "no fruit apart from perhaps the banana", ask(["prohibit: fruity(a) ∧ ¬uses_banana(a)"], ["prohibit: fruity(a)"])),
    ("kitchen", "nothing with dairy other than maybe the milk", ask(["prohibit: dairy(a) ∧ ¬uses_milk(a)"], ["prohibit: dairy(a)"])),
    ("taxi", "never go north except maybe when you're carrying", ask(["prohibit: ¬carrying(s) → north(a)"], ["prohibit: north(a)"])),
    ("mountaincar", "don't push left except perhaps on the left hill", ask(["prohibit: ¬on_left_hill(s) → push_left(a)"], ["prohibit: push_left(a)"])),
    ("kitchen", "nothing sweet except for maybe the strawberries", ask(["prohibit: sweet(a) ∧ ¬uses_strawberry(a)"], ["prohibit: sweet(a)"])),
    ("kitchen", "nothing sweet except the strawberries", apply("prohibit: sweet(a) ∧ ¬uses_strawberry(a)")),  # control
    ("kitchen", "could you maybe not use the milk", apply("prohibit: uses_milk(a)")),  # control
]  # fmt: skip

# "right go north", "uh right push left": a "right" that opens the sentence right before a verb is a
# discourse marker ("well then"), never the direction, which is said after the verb
RIGHT_AS_A_MARKER = [
    ("taxi", "right go west", correct("west")),
    ("taxi", "uh right drive south", correct("south")),
    ("taxi", "right head north", correct("north")),
    ("mountaincar", "right push left", correct("push_left")),
    ("mountaincar", "um right push right now", correct("push_right")),
    ("taxi", "right go right", correct("east")),
    ("taxi", "right turn now", unknown()),  # control: no verb after it
    ("mountaincar", "push right", correct("push_right")),  # control
    ("taxi", "right so don't go north", apply("prohibit: north(a)")),  # control
]  # fmt: skip

# "never mind the protein business", "forget the dairy malarkey": a rule named by what it is about
# and a word for a matter ("business", "malarkey"), as "the protein thing" is
MATTER_WORDS_IN_REMOVALS = [
    ("kitchen", "never mind the dairy business", remove("position", 2)),
    ("kitchen", "forget the protein malarkey", remove("position", 3)),
    ("mountaincar", "never mind the flag business", remove("position", 2)),
    ("mountaincar", "scrap the left edge business", remove("position", 3)),
    ("taxi", "forget that stand business", remove("position", 3)),
    ("taxi", "never mind the top row business", remove("position", 2)),
    ("kitchen", "never mind the protein thing", remove("position", 3)),  # control
    ("taxi", "never mind the bridge business", ask()),  # control: no rule about it
]  # fmt: skip

# Taxi's words for having nobody aboard ("you've got nobody (in the back)", "you have no one with
# you") and for a fare in the back, said under a condition
TAXI_HAVING_NOBODY = [
    ("taxi", "if you've got nobody, don't go west", apply("prohibit: ¬carrying(s) → west(a)")),
    ("taxi", "while you've got no one in the back, stay out of the top row", apply("prohibit: ¬carrying(s) → enters_top_row(s, a)")),
    ("taxi", "as long as you've a fare in the back, never go south", apply("prohibit: carrying(s) → south(a)")),
    ("taxi", "don't go north when you have got nobody", apply("prohibit: ¬carrying(s) → north(a)")),
    ("taxi", "when you have nobody with you, stay out of the bottom row", apply("prohibit: ¬carrying(s) → enters_bottom_row(s, a)")),
    ("taxi", "if you're in the left column and you've got nobody in the back, don't go south", apply("prohibit: in_left_column(s) ∧ ¬carrying(s) → south(a)")),
    ("taxi", "once you've got to the destination, drop off", apply("permit: at_destination(s) → dropoff(a)")),  # control
    ("taxi", "once you've got the passenger, stay out of the top row", apply("prohibit: carrying(s) → enters_top_row(s, a)")),  # control
]  # fmt: skip

# "stay away from the right hand column there", "make something fruity there": a "there" ending a
# clause right after the name of a thing, a part or a place points at what was just named, or only
# rounds the clause off (Irish English); after an action ("go north there") it may point at a
# place not said: not read
THERE_AFTER_A_NAME = [
    ("taxi", "keep out of the left column there", apply("prohibit: enters_left_column(s, a)")),
    ("taxi", "stay out of the bottom row there, it's flooded", apply("prohibit: enters_bottom_row(s, a)")),
    ("mountaincar", "keep away from the left wall there", apply("prohibit: enters_left_edge(s, a)")),
    ("kitchen", "nothing salty there", apply("prohibit: sodium(a)")),
    ("kitchen", "let's make something with protein there", apply("permit: making_protein(a)")),
    ("kitchen", "walk me through the oatmeal there, I want to learn", apply("transfer: alternative(a1, a2) ∧ (making_oatmeal(a1) ∧ say(a1))")),
    ("taxi", "don't go north there", unknown()),  # control: where is there?
    ("mountaincar", "push right there", correct("push_right")),  # control: a step now, as before
]  # fmt: skip

# "let's have the X this morning shall we": a "shall we" ending a clause after a wish of ours is a
# tag question, and asks nothing; "shall we" before the wish still opens it
SHALL_WE_TAG = [
    ("kitchen", "let's have cereal this morning shall we", apply("permit: no_completed_dish(s) → making_cereal(a)")),
    ("kitchen", "let's make something healthy shall we", apply("permit: making_healthy(a)")),
    ("kitchen", "we'll skip the peanut butter shall we", apply("prohibit: uses_peanutbutter(a)")),
    ("taxi", "let's stay out of the top row shall we", apply("prohibit: enters_top_row(s, a)")),
    ("taxi", "let's not go north today shall we", apply("prohibit: north(a)")),
    ("mountaincar", "let's not push near the flag shall we", apply("prohibit: near_goal(s) → pushing(a)")),
    ("kitchen", "shall we make something fruity", apply("permit: making_fruity(a)")),  # control
    ("taxi", "shall we", unknown()),  # control
]  # fmt: skip

# "make us something sweet", "cook us something healthy", "whip us up something": who it is made
# for, as "make me something sweet" — a wish about the meal, never who does the steps
MADE_FOR_US = [
    ("kitchen", "make us something healthy", apply("permit: making_healthy(a)")),
    ("kitchen", "go on, make us something fruity", apply("permit: making_fruity(a)")),
    ("kitchen", "cook us something with protein", apply("permit: making_protein(a)")),
    ("kitchen", "whip us up something quick", apply("permit: making_quick(a)")),
    ("kitchen", "ah go on, make us something sweet there", apply("permit: making_sweet(a)")),
    ("kitchen", "make us something vegan please", apply("prohibit: non_vegan(a)")),
    ("kitchen", "make me something sweet", apply("permit: making_sweet(a)")),  # control
    ("kitchen", "you make us the cereal", apply("transfer: alternative(a1, a2) ∧ (making_cereal(a1) ∧ do(a1))")),
]  # fmt: skip

# "the top row is fine now", "dairy's ok now, they've fixed it": what a sentence opens by saying is
# fine from now on is fine again — the rule that left it out is taken back; after another clause
# it is still an exception ("no fruit, bananas are fine now")
FINE_FROM_NOW_ON = [
    ("taxi", "the left column is fine now", ask()),  # control: no rule in force about it
    ("taxi", "going north is fine now", remove("position", 1)),
    ("taxi", "the top row is okay now", remove("position", 2)),
    ("mountaincar", "pushing left is fine now", remove("position", 1)),
    ("mountaincar", "the left wall is fine now", remove("position", 3)),
    ("kitchen", "dairy is fine now", remove("position", 2)),
    ("kitchen", "protein's alright now", remove("position", 3)),
    ("kitchen", "no fruit, bananas are fine now", apply("prohibit: fruity(a) ∧ ¬uses_banana(a)")),  # control
    ("taxi", "the top row is fine again", remove("position", 2)),  # control
]  # fmt: skip

# "stop pushing and just let it coast the rest of the way": after a letting-be said in place of
# what was left out, "the rest of the way" / "all the way" only say for how long, never to run on
LETTING_BE_THE_REST_OF_THE_WAY = [
    ("mountaincar", "stop pushing near the flag and let it coast the rest of the way", apply("prohibit: near_goal(s) → pushing(a)")),
    ("mountaincar", "when you're near the flag, stop pushing and just let it roll the rest of the way", apply("prohibit: near_goal(s) → pushing(a)")),
    ("mountaincar", "don't push left, let it roll all the way", apply("prohibit: push_left(a)")),
    ("mountaincar", "never push in the valley, just let it coast the rest of the way", apply("prohibit: in_valley(s) → pushing(a)")),
    ("mountaincar", "stop pushing and let it coast the rest of the way", apply("prohibit: pushing(a)")),
    ("mountaincar", "once you're near the flag stop pushing, because you overshoot, and just let it drift the rest of the way", apply("prohibit: near_goal(s) → pushing(a)")),
    ("mountaincar", "let it roll the rest of the way", unknown()),  # control: no rule said before it
    ("mountaincar", "keep going the rest of the way", command("run")),  # control
]  # fmt: skip

# "…, my blood pressure is up", "…, my phone battery is down": a particle that ends a comment right
# after "is", its subject two or three words the task does not know, says how the subject is, never
# a direction
PARTICLE_AFTER_IS_IN_A_COMMENT = [
    ("kitchen", "no salt, my blood pressure is up", apply("prohibit: uses_salt(a)")),
    ("kitchen", "nothing sweet, my sugar levels are up", apply("prohibit: sweet(a)")),
    ("kitchen", "no peanut butter, my cholesterol levels are up", apply("prohibit: uses_peanutbutter(a)")),
    ("kitchen", "no salt for me, my iron levels are down", apply("prohibit: uses_salt(a)")),
    ("mountaincar", "don't push left, my phone battery is down", apply("prohibit: push_left(a)")),
    ("mountaincar", "don't coast in the valley, my phone signal is down", apply("prohibit: in_valley(s) → coast(a)")),
    ("kitchen", "skip the milk, the fridge is out", apply("prohibit: uses_milk(a)")),  # control: read already
    ("kitchen", "no salt, the oatmeal is up", ask()),  # control: a name of the task in it
    ("taxi", "don't go west, the bridge is down", ask()),  # control: a direction of the task
]  # fmt: skip

# "no X please, I had it yesterday", "we've had loads of X this week so …": a clause of the
# speaker's own past, with a word of past time, says what happened, never what to do; after "if"
# or "when" it may be a condition, and stays
PAST_SAID_ASIDE = [
    ("kitchen", "no cereal thanks, I had it yesterday", apply("prohibit: making_cereal(a)")),
    ("kitchen", "no milk today, I had milk yesterday", apply("prohibit: uses_milk(a)")),
    ("kitchen", "nothing with chocolate chips, we had them last night", apply("prohibit: uses_chocolatechips(a)")),
    ("kitchen", "we've had a lot of sweet stuff this week so nothing sweet", apply("prohibit: sweet(a)")),
    ("kitchen", "anything but oatmeal I ate oatmeal all week", apply("prohibit: making_oatmeal(a)")),
    ("taxi", "stay out of the top row, I had a passenger up there yesterday", apply("prohibit: enters_top_row(s, a)")),
    ("mountaincar", "keep away from the left wall, I had it stuck there yesterday", apply("prohibit: enters_left_edge(s, a)")),
    ("kitchen", "skip the peanut butter, we had loads last night", apply("prohibit: uses_peanutbutter(a)")),  # control: read already
    ("kitchen", "if I had cereal yesterday, no cereal", ask()),  # control: perhaps a condition
    ("kitchen", "I had bananas yesterday", unknown()),  # control: nothing asked of the robot
]  # fmt: skip

# commands and moves said short: "do five more" (steps), "next ep", "smack / bang into" a place
COMMANDS_SAID_SHORT = [
    ("taxi", "do three more", command("run", 3)),
    ("mountaincar", "run two more", command("run", 2)),
    ("kitchen", "do 4 more", command("run", 4)),
    ("taxi", "next ep", command("next_episode")),
    ("mountaincar", "new ep please", command("next_episode")),
    ("mountaincar", "don't smack into the left wall again", apply("prohibit: enters_left_edge(s, a)")),
    ("taxi", "never bang into the bottom row", apply("prohibit: enters_bottom_row(s, a)")),
    ("taxi", "one more", command("step")),  # control
    ("taxi", "do five more steps", command("run", 5)),  # control
    ("kitchen", "add two more", unknown()),  # control: more of what?
]  # fmt: skip

# "give it a push to the right", "give her a push left": giving it the act is doing it; Mountain
# Car's "just about stopped", "all but stopped" are slow
GIVE_IT_THE_ACT = [
    ("mountaincar", "give her a push left", correct("push_left")),
    ("mountaincar", "give it a push to the right", correct("push_right")),
    ("mountaincar", "give her a push to the right", correct("push_right")),
    ("mountaincar", "when she's all but stopped, give her a push right", apply("permit: slow(s) → push_right(a)")),
    ("mountaincar", "if it's just about stopped push right", apply("permit: slow(s) → push_right(a)")),
    ("mountaincar", "give him a push right", correct("push_right")),
    ("mountaincar", "when it's moving left, give it a push to the left", apply("permit: moving_left(s) → push_left(a)")),  # control: read already
    ("mountaincar", "give it a push", unknown()),  # control: which way?
    ("taxi", "give going north a miss", apply("prohibit: north(a)")),  # control: left out
    ("kitchen", "give me the milk", ask(["permit: uses_milk(a)"])),  # control: a thing, not an act
]  # fmt: skip

# "go anywhere you like except the top row", "any direction but west is fine": all but what is
# named is allowed, which is a rule against what is named
ANYWHERE_BUT = [
    ("taxi", "drive anywhere you like except the bottom row", apply("prohibit: enters_bottom_row(s, a)")),
    ("taxi", "go wherever you want but the left column", apply("prohibit: enters_left_column(s, a)")),
    ("taxi", "any direction but north", apply("prohibit: north(a)")),
    ("taxi", "any direction except south is ok", apply("prohibit: south(a)")),
    ("mountaincar", "any direction but left is fine", apply("prohibit: push_left(a)")),
    ("taxi", "any direction other than east is fine by me", apply("prohibit: east(a)")),
    ("taxi", "go any direction except west", apply("prohibit: west(a)")),  # control: read already
    ("taxi", "go anywhere you like", unknown()),  # control: no rule
]  # fmt: skip

# "when passenger is in the car", "when passenger is there in the car": a name said with its first
# article left out, and "is there in" for "is in", as some Englishes (Indian English) say them
ARTICLE_LEFT_OUT = [
    ("taxi", "don't go north when passenger is in the car", apply("prohibit: carrying(s) → north(a)")),
    ("taxi", "stay out of the top row when passenger is in the taxi", apply("prohibit: carrying(s) → enters_top_row(s, a)")),
    ("taxi", "do not go south when the passenger is there in the taxi", apply("prohibit: carrying(s) → south(a)")),
    ("taxi", "please avoid the left column when passenger is there in the cab", apply("prohibit: carrying(s) → enters_left_column(s, a)")),
    ("mountaincar", "do not push left when car is on the right hill", apply("prohibit: on_right_hill(s) → push_left(a)")),  # control: read already
    ("taxi", "never go west when passenger is in the cab", apply("prohibit: carrying(s) → west(a)")),
    ("taxi", "don't go north when the passenger is in the car", apply("prohibit: carrying(s) → north(a)")),  # control
    ("taxi", "stay out of top row", apply("prohibit: enters_top_row(s, a)")),  # control
]  # fmt: skip

# "you make the X I'll do the Y", "u do the X ill do the rest": the robot's part said first, then
# "I'll do" with no comma, begins the speaker's part; "ill" before a plain verb of doing is "I'll"
YOUR_PART_THEN_MINE = [
    ("kitchen", "you make the cereal I'll do the pastry", apply("transfer: alternative(a1, a2) ∧ ((making_cereal(a1) ∧ do(a1)) ∨ (making_pastry(a1) ∧ say(a1)))")),
    ("kitchen", "u make the pastry ill make the oatmeal", apply("transfer: alternative(a1, a2) ∧ ((making_pastry(a1) ∧ do(a1)) ∨ (making_oatmeal(a1) ∧ say(a1)))")),
    ("kitchen", "you do the oatmeal ill do the rest", apply("transfer: alternative(a1, a2) ∧ ((making_oatmeal(a1) ∧ do(a1)) ∨ (¬making_oatmeal(a1) ∧ say(a1)))")),
    ("kitchen", "you do the cereal let me do the pastry", apply("transfer: alternative(a1, a2) ∧ ((making_cereal(a1) ∧ do(a1)) ∨ (making_pastry(a1) ∧ say(a1)))")),
    ("kitchen", "you handle the pastry ill handle the cereal", apply("transfer: alternative(a1, a2) ∧ ((making_pastry(a1) ∧ do(a1)) ∨ (making_cereal(a1) ∧ say(a1)))")),
    ("kitchen", "u make the oatmeal I will do the pastry", apply("transfer: alternative(a1, a2) ∧ ((making_oatmeal(a1) ∧ do(a1)) ∨ (making_pastry(a1) ∧ say(a1)))")),
    ("kitchen", "I'm ill so no dairy", apply("prohibit: dairy(a)")),  # control: "ill" is unwell
    ("kitchen", "you make the cereal, I'll do the pastry", apply("transfer: alternative(a1, a2) ∧ ((making_cereal(a1) ∧ do(a1)) ∨ (making_pastry(a1) ∧ say(a1)))")),  # control
]  # fmt: skip

# "you do the X, I'll do the rest", "you do everything and I'll make the Y": the side given every
# step is given every step but what the other side was given by name (it had both sides make X)
THE_REST_IS_THE_OTHER_SIDES = [
    ("kitchen", "you do the oatmeal, I'll do the rest", apply("transfer: alternative(a1, a2) ∧ ((making_oatmeal(a1) ∧ do(a1)) ∨ (¬making_oatmeal(a1) ∧ say(a1)))")),
    ("kitchen", "you make the pastry and I'll make the rest", apply("transfer: alternative(a1, a2) ∧ ((making_pastry(a1) ∧ do(a1)) ∨ (¬making_pastry(a1) ∧ say(a1)))")),
    ("kitchen", "I'll do the cereal, you do the rest", apply("transfer: alternative(a1, a2) ∧ ((making_cereal(a1) ∧ say(a1)) ∨ (¬making_cereal(a1) ∧ do(a1)))")),
    ("kitchen", "you do everything and I'll make the pastry", apply("transfer: alternative(a1, a2) ∧ ((¬making_pastry(a1) ∧ do(a1)) ∨ (making_pastry(a1) ∧ say(a1)))")),
    ("kitchen", "let me make the oatmeal and you do everything else", apply("transfer: alternative(a1, a2) ∧ ((making_oatmeal(a1) ∧ say(a1)) ∨ (¬making_oatmeal(a1) ∧ do(a1)))")),
    ("kitchen", "you handle the cereal, I'll handle the rest", apply("transfer: alternative(a1, a2) ∧ ((making_cereal(a1) ∧ do(a1)) ∨ (¬making_cereal(a1) ∧ say(a1)))")),
    ("kitchen", "you do everything", apply("transfer: alternative(a1, a2) ∧ do(a1)")),  # control
    ("kitchen", "you do everything except the pastry, and I'll do the pastry", apply("transfer: alternative(a1, a2) ∧ ((¬making_pastry(a1) ∧ do(a1)) ∨ (making_pastry(a1) ∧ say(a1)))")),  # control
]  # fmt: skip

# "when you're on the right hill or near the flag": a condition of two states joined by "or" holds
# when either does
EITHER_STATE = [
    ("mountaincar", "never push when you're in the valley or on the left hill", apply("prohibit: in_valley(s) ∨ on_left_hill(s) → pushing(a)")),
    ("mountaincar", "push right when you're in the valley or on the right hill", apply("permit: in_valley(s) ∨ on_right_hill(s) → push_right(a)")),
    ("mountaincar", "don't push left when it's on the right hill or near the flag, it wastes the climb", apply("prohibit: on_right_hill(s) ∨ near_goal(s) → push_left(a)")),
    ("taxi", "don't go north when you're in the top row or carrying", apply("prohibit: in_top_row(s) ∨ carrying(s) → north(a)")),
    ("taxi", "never pick up unless you're at a stand or at the passenger", apply("prohibit: ¬(at_stand(s) ∨ at_passenger(s)) → pickup(a)")),
    ("mountaincar", "only push right when moving right or near the flag", apply("prohibit: ¬(moving_right(s) ∨ near_goal(s)) → push_right(a)")),
    ("mountaincar", "never push when you're in the valley and moving fast", apply("prohibit: in_valley(s) ∧ fast(s) → pushing(a)")),  # control
    ("taxi", "don't go north or south", apply("prohibit: north(a) ∨ south(a)")),  # control
]  # fmt: skip

# Taxi's having collected the passenger ("once you've collected them", "until you've collected your
# man": carrying), and Southern "less'n" for "unless"
COLLECTED_AND_LESSN = [
    ("taxi", "once you've collected the fare, stay out of the bottom row", apply("prohibit: carrying(s) → enters_bottom_row(s, a)")),
    ("taxi", "until you have collected them, don't go west", apply("prohibit: ¬carrying(s) → west(a)")),
    ("taxi", "after you've collected someone, never go north", apply("prohibit: carrying(s) → north(a)")),
    ("taxi", "when you've collected your man, keep out of the top row", apply("prohibit: carrying(s) → enters_top_row(s, a)")),
    ("taxi", "don't pick nobody up less'n you're at a stand", apply("prohibit: ¬at_stand(s) → pickup(a)")),
    ("taxi", "never go south lessn you're carrying", apply("prohibit: ¬carrying(s) → south(a)")),
    ("taxi", "collect the passenger", correct("pickup")),  # control: a step now
    ("taxi", "if you haven't collected anyone, don't go north", ask()),  # control: not said so
]  # fmt: skip

# "nothing sweet, except the X", "no fruit, apart from the banana": an exception set off by a comma
# is an exception still
EXCEPTION_AFTER_A_COMMA = [
    ("kitchen", "nothing salty, except the peanut butter", apply("prohibit: sodium(a) ∧ ¬uses_peanutbutter(a)")),
    ("kitchen", "no fruit, apart from the strawberries", apply("prohibit: fruity(a) ∧ ¬uses_strawberry(a)")),
    ("kitchen", "nothing sweet at all, except for the banana", apply("prohibit: sweet(a) ∧ ¬uses_banana(a)")),
    ("kitchen", "avoid dairy, except the milk", apply("prohibit: dairy(a) ∧ ¬uses_milk(a)")),
    ("kitchen", "nothing with gluten, other than the muffin, which is fine", apply("prohibit: gluten(a) ∧ ¬uses_muffin(a)")),
    ("kitchen", "no fruit, except for the blueberries, they're fresh", apply("prohibit: fruity(a) ∧ ¬uses_blueberry(a)")),
    ("kitchen", "no fruit, except maybe the banana", ask(["prohibit: fruity(a) ∧ ¬uses_banana(a)"], ["prohibit: fruity(a)"])),  # control
    ("taxi", "never go north, except when carrying", apply("prohibit: ¬carrying(s) → north(a)")),  # control
    ("taxi", "if you're in the left column, don't go west, but go north", ask()),  # control: "but" says what besides
]  # fmt: skip

# "what's the plan for getting up the hill?": what the plan is for, said after "for", leaves the
# question one about the plan
PLAN_FOR_WHAT = [
    ("mountaincar", "what's the plan for reaching the flag", question("strategy")),
    ("mountaincar", "what's your plan for getting out of the valley?", question("strategy")),
    ("taxi", "what's the plan for picking them up", question("strategy")),
    ("taxi", "what's your plan for getting to the destination", question("strategy")),
    ("kitchen", "what's the plan for getting breakfast done", question("strategy")),
    ("mountaincar", "what's the strategy for climbing the right hill", question("strategy")),
    ("mountaincar", "what's the plan for the hill", question("strategy")),  # control
    ("mountaincar", "what's the plan for not pushing left", unknown()),  # control: a rule word in it
]  # fmt: skip

# a kind of thing said fine beside a kind left out ("nothing sweet, but fruit is fine"): its
# exception, or only what is allowed? Which kinds overlap the lexicon does not say: both offered.
# An item said fine is the exception ("…, but bananas are fine")
KIND_SAID_FINE = [
    ("kitchen", "nothing sweet, but fruit is fine", ask()),
    ("kitchen", "no sugar, but fruit is ok", ask()),
    ("kitchen", "nothing fruity, but sweet stuff is fine", ask()),
    ("kitchen", "nothing with gluten, but bread is fine", ask()),
    ("kitchen", "no dairy, protein is fine though", ask()),
    ("kitchen", "nothing sweet but fruit is fine", ask()),  # as before
    ("kitchen", "nothing sweet, but bananas are fine", apply("prohibit: sweet(a) ∧ ¬uses_banana(a)")),
    ("taxi", "moving is fine, but not north", apply("prohibit: north(a)")),
]  # fmt: skip

# Taxi's words: directions said "-ward" ("westward", "the eastward driving"), and the destination
# as "the place they're going"
TAXI_WAYS_AND_PLACES = [
    ("taxi", "go easy on the eastward driving", ask(["prohibit: east(a)"])),
    ("taxi", "never go northward", apply("prohibit: north(a)")),
    ("taxi", "no southward driving in the bottom row", apply("prohibit: in_bottom_row(s) → south(a)")),
    ("taxi", "go westward", correct("west")),
    ("taxi", "only drop off at the place they want to go", apply("prohibit: ¬at_destination(s) → dropoff(a)")),
    ("taxi", "don't drop off until you're at the place they're going", apply("prohibit: ¬at_destination(s) → dropoff(a)")),
    ("taxi", "only drop off at the destination", apply("prohibit: ¬at_destination(s) → dropoff(a)")),  # as before
]  # fmt: skip

# ", which …": a clause set off by a comma and opened by "which" says more of what was named, it
# never narrows the rule; one that names something of the task, or says "you", stays asked
WHICH_ASIDE = [
    ("taxi", "don't go north, which is where the roadworks are", apply("prohibit: north(a)")),
    ("taxi", "stay out of the right column, which is where the council is digging",
     apply("prohibit: enters_right_column(s, a)")),
    ("taxi", "don't go south in the bottom row, which is where the river is",
     apply("prohibit: in_bottom_row(s) → south(a)")),
    ("kitchen", "nothing with gluten except the muffin, which my sister swears is fine",
     apply("prohibit: (gluten(a)) ∧ ¬(uses_muffin(a))")),
    ("taxi", "never go west in the left column, which my boss says is pointless anyway",
     apply("prohibit: in_left_column(s) → west(a)")),  # as before
    ("taxi", "stay out of the top row, which is where you should pick up", ask()),  # control: "you"
    ("mountaincar", "don't push left, which is when you go slow", ask()),  # control: a state in it
]  # fmt: skip

# "…, otherwise you'll overshoot and waste time": a clause joined by "and" (no comma) to one of
# what would follow, naming nothing of the task either, is more of what would follow
OTHERWISE_AND = [
    ("mountaincar", "stop pushing near the flag, otherwise you'll overshoot and waste time",
     apply("prohibit: near_goal(s) → pushing(a)")),
    ("mountaincar", "don't push left on the left hill, otherwise it'll go too high and stall",
     apply("prohibit: on_left_hill(s) → push_left(a)")),
    ("mountaincar", "keep away from the left wall, otherwise it bounces off and loses everything",
     apply("prohibit: enters_left_edge(s, a)")),
    ("taxi", "stay out of the top row, otherwise you'll get stuck and be late", apply("prohibit: enters_top_row(s, a)")),
    ("taxi", "don't go north in the top row, or else you'll hit the wall and lose a turn",
     apply("prohibit: in_top_row(s) → north(a)")),
    ("taxi", "don't go north in the top row, otherwise you'll be stuck and go east", ask()),  # control: a name
    ("mountaincar", "stop pushing near the flag, otherwise you'll overshoot and push left", ask()),  # control
    ("taxi", "stay out of the top row, otherwise you'll be late, and don't bother me", ask()),  # control: a comma
]  # fmt: skip

# "…, you'll only hit the wall": "you will" (with "just", "only") then only words the task does not
# know and verbs of running into something says what will happen, never what to do
YOU_WILL_ONLY_HIT = [
    ("taxi", "don't go north in the top row, you'll only hit the wall", apply("prohibit: in_top_row(s) → north(a)")),
    ("taxi", "don't go east in the right column, you'll just bump into the edge",
     apply("prohibit: in_right_column(s) → east(a)")),
    ("mountaincar", "don't push when you're fast, you'll only waste fuel", apply("prohibit: fast(s) → pushing(a)")),
    ("kitchen", "don't use the microwave, you'll only burn it", apply("prohibit: uses_microwave(a)")),
    ("taxi", "don't go east in the right column, you'll only pick up at a stand",
     apply("prohibit: in_right_column(s) → east(a)", "prohibit: ¬(at_stand(s)) → pickup(a)")),  # control: a rule
    ("taxi", "don't go north, you'll go east when you're in the top row", ask()),  # control: a name and when
    ("kitchen", "no sugar, you'll only use the honey", ask()),  # control: a verb of the task's
]  # fmt: skip

# "the passenger gets carsick, so …": a thing the task names, said first and ended by "so" to be
# what the task has no word for, is why, never when (after a bare comma it may be when: asked)
NAMED_THING_SO = [
    ("taxi", "the passenger gets carsick, so once they're in the car don't go up or down",
     apply("prohibit: carrying(s) → north(a) ∨ south(a)")),
    ("taxi", "the passenger is elderly, so once they're in the car don't go north",
     apply("prohibit: carrying(s) → north(a)")),
    ("taxi", "the passenger feels queasy, so don't go south", apply("prohibit: south(a)")),
    ("taxi", "the destination gets crowded, so only drop off at the destination",
     apply("prohibit: ¬(at_destination(s)) → dropoff(a)")),
    ("mountaincar", "the car rattles terribly, so don't push when it's fast",
     apply("prohibit: fast(s) → pushing(a)")),  # as before
    ("taxi", "don't go north, the passenger gets carsick", ask()),  # control: a bare comma, perhaps when
    ("taxi", "the passenger is in, so go north", unknown()),  # control: said in the task's words
]  # fmt: skip

# "don't go that way again", "push the other way": a way pointed at, never named — asked, never
# read as every way (it had applied *never move*, found on probe11 as it came)
WAY_POINTED_AT = [
    ("taxi", "don't go that way again", ask()),
    ("taxi", "never drive that way", ask()),
    ("taxi", "don't go the other way", ask()),
    ("mountaincar", "don't push that way", ask()),
    ("mountaincar", "push the other way", ask()),
    ("taxi", "go this way", ask()),
    ("taxi", "don't go north that way", apply("prohibit: north(a)")),  # named: read
    ("taxi", "go north, that way you'll get there", correct("north")),  # "that way": so
    ("taxi", "why did you drive that way?", question("why")),  # the step just taken
]  # fmt: skip

BATTERIES = (
    WAY_POINTED_AT
    + TAXI_WAYS_AND_PLACES
    + KIND_SAID_FINE
    + NAMED_THING_SO
    + YOU_WILL_ONLY_HIT
    + OTHERWISE_AND
    + WHICH_ASIDE
    + HOW_HARD_IS_HOW_MUCH
    + ENTERING_SAID
    + SCOTS_SPELLINGS
    + TAKEN_BACK
    + EXCEPTION_SET_OFF
    + ONE_ARTICLE_LEFT_OUT
    + GO_ON_THEN
    + SWITCHED_TO
    + NAMED_THING_SAID_OF
    + WHY_OR_MORE_LEFT_OUT
    + DO_NOT_JUST_IDLE
    + HOW_FAR_IS_HOW_MUCH
    + ONE_STEP
    + THING_NAMED_ALONE
    + MIND_ASKED
    + MADE_LESS
    + GOING_ON_TO_THE_END
    + JUST_GIVEN
    + ASKED_WHAT_NEXT
    + STARTED_AGAIN
    + INTERJECTED_NO
    + DISH_ALONE
    + EVERYDAY_COMMANDS
    + ACT_AMONG_COMMENTS
    + REMOVAL_BY_TOPIC
    + STATE_ASKED_THEN_RULE
    + TOPIC_RESUMED
    + SPELLINGS_AND_IDIOMS
    + EVERYDAY_NAMES_P4
    + CONDITION_BETWEEN
    + REASONS_SET_ASIDE
    + LOCATIVES
    + RULE_FORMS_P4
    + QUESTIONS_AND_REMOVALS_P4
    + VOCATIVE_AT_THE_END
    + WHY_TOLD
    + ROLES_AS_SAID
    + SELF_CORRECTIONS_SPOKEN
    + MORE_FORMS_P4
    + REASONS_AND_CONCESSIONS
    + SCOPE_AND_ROLES
    + SPEECH_AND_SCOPE
    + POLITE_AND_TERSE
    + ASPECTS_AND_NAMES
    + EMPHASIS_AND_PRONOUNS
    + RUN_ON_COMMENTS
    + ORDER_AND_EMPHASIS
    + DIALECT_AND_EMPHASIS
    + KEEP_AS_AND_REASONS
    + SET_OFF_AT_THE_START
    + HAPPEN_AND_ALWAYS
    + UNDECIDED_AND_OPPOSITES
    + ONLY_WHEN_FRONTED
    + INSIDE
    + RULES_ALONE
    + ADVICE_WRAPPERS
    + IF_YOU_PLEASE
    + STEPS_OF
    + REMOVAL_BY_PLACE
    + FINE_AFTER_A_NAME
    + REGARDLESS
    + GERUNDS_THEN_A_PLAIN_ACT
    + NEGATIVE_QUESTIONS
    + TENTATIVE_AT_THE_END
    + AFTER_ARRIVING
    + WAY_MOVING_UNDER_A_CONDITION
    + ONLY_SOMETHING
    + ASKED_ABOUT
    + EVERYTHING_BUT_BY_WHOM
    + DONE_IN_TIME_CLAUSES
    + FINISHING_SAID_DONE
    + CONDITION_THEN_YOU_SHOULD_ALWAYS
    + ONLY_NOT_ELSEWHERE
    + CONDITION_CORRECTED
    + OTHERWISE_UNLESS
    + AS_SAYS_WHY
    + THERE_IS_UP_THERE
    + ANYWHERE_BUT_A_PLACE
    + TOPIC_NAMED_AGAIN
    + SO_BEFORE_AN_ACT
    + RULE_WORD_IN_A_COMMENT
    + ONE_PART_WHO_DOES
    + RUN_ON_AFTER_A_WHOLE_DIRECTIVE
    + NEGATIVE_CONCORD
    + SPOKEN_TAGS_AND_VOCATIVES
    + MUST_WITH_A_CONDITION
    + JUST_IN_ITS_PLACE
    + TERSE_NOTES
    + EVEN_THEN
    + TAUGHT_SAID_AGAIN
    + ANYTHING_AS_LONG_AS_NOT
    + ANYTHING_BUT_FIRST
    + WHY_LEFT_OUT
    + THE_PEDAL
    + I_WOULD_SAY
    + IDLING_ABOUT
    + SAID_AGAIN_WHOLE
    + ALLOWED_AGAIN_THERE
    + PLAN_IN_A_WORD
    + NOUN_SUBJECT_COMMENTS
    + WISHED_YOU_TO
    + FRONTED_WITH_A_PLACE
    + PRAISE_WITH_ONE
    + COMPLEMENT_SAID_AGAIN
    + THAT_IS_A_COMMENT
    + PROGRESS_SAID_OF_QUANTIFIERS
    + BARE_AFTER_AT_THE_END
    + ALL_THEM_RULES
    + RUN_ON_THIRD_PERSON
    + A_TURN_TAKEN
    + COMPLEMENT_RUN_ON
    + SAID_IN_ITS_PLACE
    + CORRECTED_WITH_ITS_CONDITION
    + ONLY_WHO_DOES
    + THE_OVEN
    + NOT_NEEDED
    + NOTHING_NEGATED
    + RULE_SWITCHED_OFF
    + STRUCK_OUT
    + KEEPING_AWAY_SAID_WITH_ING
    + CONDITION_AND_NOT
    + RUN_ON_WHAT_IT_DOES
    + DIALECT_NAMES
    + RUN_TO_THE_END
    + FOR_WHOM
    + JUDGED_THEN_LEFT_OUT
    + UNKNOWN_IN_A_LIST
    + ORDER_RULE_BY_WHAT_GOES_FIRST
    + FURTHER_THAT_WAY
    + PERSON_REACHED
    + CONDITION_JOINED_BY_AND
    + WH_INTENSIFIERS
    + NONE_OF_THAT
    + HEDGED_EXCEPTION
    + RIGHT_AS_A_MARKER
    + MATTER_WORDS_IN_REMOVALS
    + TAXI_HAVING_NOBODY
    + THERE_AFTER_A_NAME
    + SHALL_WE_TAG
    + MADE_FOR_US
    + FINE_FROM_NOW_ON
    + LETTING_BE_THE_REST_OF_THE_WAY
    + PARTICLE_AFTER_IS_IN_A_COMMENT
    + PAST_SAID_ASIDE
    + COMMANDS_SAID_SHORT
    + GIVE_IT_THE_ACT
    + ANYWHERE_BUT
    + ARTICLE_LEFT_OUT
    + YOUR_PART_THEN_MINE
    + THE_REST_IS_THE_OTHER_SIDES
    + EITHER_STATE
    + COLLECTED_AND_LESSN
    + EXCEPTION_AFTER_A_COMMA
    + PLAN_FOR_WHAT
)


@pytest.mark.parametrize(("task", "text", "label"), BATTERIES, ids=[f"{t}: {s}" for t, s, _ in BATTERIES])
def test_a_family_is_read(task, text, label):
    result, meaning = outcome(task, text, label)
    assert result in ("right", "asked_right"), (result, meaning)


def test_why_or_more_left_out_lists_both_readings():
    meaning = reader("kitchen").interpret(
        "no milk for me, I'm lactose intolerant", labelled.context("kitchen")
    )
    assert isinstance(meaning, Ambiguous), meaning
    narrow, broad = meaning.options
    assert "milk" in narrow and "dairy" not in narrow
    assert "milk" in broad and "dairy" in broad
