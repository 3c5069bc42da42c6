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


def test_what_is_never_corrected():
    assert read("run 12", known={"run", "13"})[0] == ("run", "12")  # a number is said as meant
    assert read("og", known={"go"})[0] == ("og",)  # two letters: too short to tell
    # "atb": "tab" or "abt", two letters swapped either way — neither, and no dropped letter either
    assert read("atb", known={"tab", "abt", "atbx"})[0] == ("atb",)
    assert read("qush", known={"sqush"})[0] == ("qush",)  # a slip keeps the word's first letter


def test_how_far_a_slip_may_go():
    # one letter changed in a word of five letters: read, for certain
    assert read("no sweit") == (("no", "sweet"), (("sweit", "sweet", True),))
    # two slips in a word of six letters or more, its length kept within one: read, asked
    assert read("blieberriez", known={"blueberries"}) == (
        ("blueberries",),
        (("blieberriez", "blueberries", False),),
    )
    assert read("somthng", known={"something"})[0] == ("somthng",)  # two letters short: not read
    # "form" is English: "from" only by the swap, and asked
    assert read("form the wall") == (("from", "the", "wall"), (("form", "from", False),))


def test_of_two_words_as_close_the_task_s_name_goes_first():
    known = {"stove", "stock"}
    assert read("stoce", known=known, preferred=frozenset({"stock"}))[0] == ("stock",)
    assert read("stoce", known=known, preferred=frozenset({"stove"}))[0] == ("stove",)
