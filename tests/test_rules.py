"""The rule language: parsing, canonical printing, errors."""

import pytest
from hypothesis import given
from hypothesis import strategies as st

from tmo import RuleSyntaxError, format_rule, parse_overlay_spec, parse_rule
from tmo.logic.ast import Const, Implies, Not, Pred, Rule, conj, disj

# Every rule the paper quotes (§3.2, §4.2.1), as printed, and the facts file's spellings of them.
PAPER_RULES = [
    "no_completed_dish(s) ⟹ ¬making_pastry(a)",
    "alternative(a_i, a_j) ∧ making_oatmeal(a_i) ∧ say(a_i)",
    "no_completed_dish(s) ⟹ making_cereal(a)",
    "no_completed_dish(s) → making_cereal(a)",
    "one_completed_dish(s) → making_pastry(a) ∧ sweet(a)",
    "¬two_completed_meals(s) → alternative(a1, a2) ∧ (making_cereal(a1) ∧ do(a1)) ∨ (making_pastry(a1) ∧ say(a1))",
    "no_completed_dish(s) -> making_cereal(a)",
    "one_completed_dish(s) -> making_pastry(a) ∧ sweet(a)",
    "¬two_completed_dish(s) -> alternative(a1, a2) ∧ ((making_cereal(a1) ∧ do(a1)) ∨ (making_pastry(a1) ∧ say(a1)))",
]


@pytest.mark.parametrize("text", PAPER_RULES)
def test_every_rule_quoted_in_the_paper_parses_and_round_trips(text):
    rule = parse_rule(text)
    assert parse_rule(format_rule(rule)) == rule
    assert parse_rule(format_rule(rule, ascii=True)) == rule


def test_the_paper_notation_means_what_it_says():
    rule = parse_rule("one_completed_dish(s) → making_pastry(a) ∧ sweet(a)")
    assert rule.pre == Pred("one_completed_dish", ("s",))
    assert rule.post == conj(Pred("making_pastry", ("a1",)), Pred("sweet", ("a1",)))
    # a_i / a_j are the paper's names for the target and source actions
    transfer = parse_rule("alternative(a_i, a_j) ∧ say(a_i)")
    assert transfer.pre is None and transfer.relational
    assert transfer.post == conj(Pred("alternative", ("a1", "a2")), Pred("say", ("a1",)))


def test_precedence_not_binds_tightest_then_and_then_or():
    rule = parse_rule("~p(a) & q(a) | r(a)")
    assert rule.post == disj(conj(Not(Pred("p", ("a1",))), Pred("q", ("a1",))), Pred("r", ("a1",)))
    # the paper's printed support-type rule therefore reads (alternative ∧ cereal-do) ∨ (pastry-say)
    printed = parse_rule(PAPER_RULES[5])
    assert isinstance(printed.post, type(disj(Const(True), Const(False))))


@pytest.mark.parametrize(
    "text",
    [
        "IF no_completed_dish(s) THEN making_cereal(a)",
        "if no_completed_dish(s) then making_cereal(a)",
        "no_completed_dish(s) => making_cereal(a)",
        "no_completed_dish(s) ⇒ making_cereal(a)",
        "  no_completed_dish( s )->making_cereal( a )  ",
    ],
)
def test_if_then_and_every_arrow_are_the_same_rule(text):
    assert parse_rule(text) == parse_rule("no_completed_dish(s) → making_cereal(a)")


@pytest.mark.parametrize(
    ("text", "same_as"),
    [
        ("p(a) and q(a) or not r(a)", "p(a) ∧ q(a) ∨ ¬r(a)"),
        ("p(a) AND q(a) OR NOT r(a)", "p(a) ∧ q(a) ∨ ¬r(a)"),
        ("p(a) && q(a) || !r(a)", "p(a) ∧ q(a) ∨ ¬r(a)"),
        ("p(a) & q(a) | ~r(a)", "p(a) ∧ q(a) ∨ ¬r(a)"),
        ("TRUE & p(a)", "⊤ ∧ p(a)"),
    ],
)
def test_ascii_words_and_symbols_are_interchangeable(text, same_as):
    assert parse_rule(text) == parse_rule(same_as)


def test_keywords_inside_names_are_names():
    rule = parse_rule("android(a) and notable(a) or iffy(s) or thenar(a) or true_love(a)")
    assert [p.name for p in rule.post.children[0].children] == ["android", "notable"]


def test_a_rule_without_precondition_has_none():
    assert parse_rule("sweet(a)").pre is None
    assert format_rule(parse_rule("sweet(a)")) == "sweet(a)"


def test_implication_inside_parentheses_is_material():
    rule = parse_rule("p(s) -> (q(a) -> r(a))")
    assert rule.post == Implies(Pred("q", ("a1",)), Pred("r", ("a1",)))
    assert format_rule(rule) == "p(s) → (q(a) → r(a))"


def test_canonical_form_uses_a_unless_the_rule_relates_two_actions():
    assert format_rule(parse_rule("p(s) -> sweet(a1)")) == "p(s) → sweet(a)"
    assert format_rule(parse_rule("alternative(a, a2) & say(a)")) == "alternative(a1, a2) ∧ say(a1)"


@pytest.mark.parametrize(
    ("text", "line", "column", "expected_piece"),
    [
        ("p(s) -> ", 1, 8, "a name"),
        ("p(s) -> q(a", 1, 12, "')'"),
        ("p(s) $ q(a)", 1, 6, "'→' (->)"),
        ("p(s) -> q(a) -> r(a)", 1, 14, "end of rule"),
        ("p(s) &\n  & q(a)", 2, 3, "a name"),
        ("(p(a) | q(a)", 1, 13, "')'"),
        ("p(s,) -> q(a)", 1, 5, "a name"),
    ],
)
def test_syntax_errors_give_line_column_and_what_was_expected(text, line, column, expected_piece):
    with pytest.raises(RuleSyntaxError) as caught:
        parse_rule(text)
    error = caught.value
    assert (error.line, error.column) == (line, column)
    assert expected_piece in error.expected
    assert f"line {line}, column {column}" in str(error)
    assert "^" in str(error)


def test_empty_rule_is_a_syntax_error():
    with pytest.raises(RuleSyntaxError, match="empty rule"):
        parse_rule("   ")


def test_kind_prefix_is_read_and_error_columns_still_point_into_the_text():
    kind, rule = parse_overlay_spec("Permit: no_completed_dish(s) -> making_cereal(a)")
    assert kind == "permit" and rule == parse_rule("no_completed_dish(s) -> making_cereal(a)")
    assert parse_overlay_spec("sweet(a)") == (None, parse_rule("sweet(a)"))
    with pytest.raises(RuleSyntaxError) as caught:
        parse_overlay_spec("prohibit: dairy(a) &")
    assert caught.value.column == 21


# -- round trips of arbitrary rules -------------------------------------------------------

NAMES = ["sweet", "dairy", "making_cereal", "say", "do_", "x1", "no_completed_dish"]
ARGS = st.sampled_from(["s", "a1", "a2"])
leaves = st.one_of(
    st.builds(Const, st.booleans()),
    st.builds(Pred, st.sampled_from(NAMES), st.lists(ARGS, min_size=1, max_size=2).map(tuple)),
)


def _extend(children):
    return st.one_of(
        st.builds(Not, children),
        st.lists(children, min_size=2, max_size=3).map(lambda xs: conj(*xs)),
        st.lists(children, min_size=2, max_size=3).map(lambda xs: disj(*xs)),
        st.builds(Implies, children, children),
    )


formulas = st.recursive(leaves, _extend, max_leaves=12)
rules = st.builds(Rule, post=formulas, pre=st.none() | formulas)


@given(rules, st.booleans())
def test_print_then_parse_gives_back_the_same_rule(rule, ascii):
    text = format_rule(rule, ascii=ascii)
    assert parse_rule(text) == rule
    assert format_rule(parse_rule(text), ascii=ascii) == text
