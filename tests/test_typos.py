"""How a person's sentence becomes clean tokens (tmo.language.normalize): contractions, fillers,
and which typos are read as which word, for certain or to be asked. Direct, with small
vocabularies, so that each rule of the typo policy is pinned down on its own."""

from tmo.language.normalize import is_english, normalize

WORDS = {"do", "not", "go", "north", "south", "push", "left", "let", "pick", "up", "away", "keep", "from"}
WORDS |= {"the", "wall", "something", "sweet", "dairy", "milk", "salt", "no", "unless", "run", "you"}


def read(text, known=WORDS, **kw):
    tokens = normalize(text, known, targets=kw.pop("targets", known), **kw)
    return tokens.words, tokens.corrections


def test_contractions_punctuation_and_fillers():
    words, corrections = read("Hey robot, please don't go north!")
    assert words == ("do", "not", "go", "north")
    assert corrections == ()
    assert normalize("no milk? ok", WORDS).question


def test_two_letters_swapped_are_the_word_for_certain_where_only_it_is_so_close():
    assert read("dont go nroth") == (("do", "not", "go", "north"), (("nroth", "north", True),))
    assert read("somethign sweet")[1] == (("somethign", "something", True),)


def test_a_swap_in_a_name_of_what_is_used_is_asked():
    words, corrections = read("no mlik", swaps_asked={"milk"})
    assert words == ("no", "milk") and corrections == (("mlik", "milk", False),)


def test_a_swap_next_to_another_word_one_slip_away_is_asked():
    # "lfet": "let" with a letter added, or "left" with two swapped; the name goes first
    words, corrections = read("dont push lfet", preferred=frozenset({"left", "push"}))
    assert words[-1] == "left" and corrections == (("lfet", "left", False),)


def test_a_word_english_has_is_never_read_for_sure_as_another():
    assert is_english("sweat") and is_english("diary") and not is_english("nroth")
    assert read("no sweat") == (("no", "sweat"), ())  # no swap: never another word
    assert read("no diary") == (("no", "dairy"), (("diary", "dairy", False),))  # a swap: asked
    assert read("I sat down")[0][1] == "sat"  # "sat" is no "salt"


def test_three_letter_slips():
    assert read("pik up") == (("pick", "up"), (("pik", "pick", True),))
    assert read("keep awy") == (("keep", "away"), (("awy", "away", True),))
    assert read("yuo", known={"you", "go"}) == (("you",), (("yuo", "you", True),))  # a swap
    # "goe": "go" with a letter added, or "goes" with one dropped — two words as close: asked
    corrections = read("goe south", known=WORDS | {"goes"})[1]
    assert corrections and not corrections[0][2]


def test_a_longer_word_one_slip_away_is_read_for_certain_and_a_short_one_keeps_its_first_letter():
    assert read("no dairyy") == (("no", "dairy"), (("dairyy", "dairy", True),))
    assert read("too late", known={"plate", "too"})[0] == ("too", "late")


def test_a_word_that_turns_a_rule_around_only_by_a_dropped_letter():
    words, corrections = read("go unles", targets={"go"}, dropped_only=frozenset({"unless"}))
    assert words == ("go", "unless") and corrections[0][:2] == ("unles", "unless")
    assert read("quite", targets={"go"}, dropped_only=frozenset({"quit"}))[0] == ("quite",)


def test_an_affix_that_turns_a_word_around_is_no_typo_of_it():
    assert read("unhealthy", known={"healthy"})[0] == ("unhealthy",)
    assert read("sugarless", known={"sugar"})[0] == ("sugarless",)


def test_an_inflection_is_the_word_with_nothing_to_ask():
    assert read("pushed left", inflections={"pushed": "push"}) == (("push", "left"), ())


def test_each_correction_is_said_once():
    assert len(read("dont go nroth")[1]) == 1
