"""Text to Rule. The grammar is data: see grammar.lark beside this file."""

from __future__ import annotations

import re
from functools import cache
from importlib.resources import files

from lark import Lark, Token, Transformer
from lark.exceptions import UnexpectedCharacters, UnexpectedEOF, UnexpectedInput, UnexpectedToken

from tmo.errors import RuleSyntaxError
from tmo.logic.ast import (
    Const,
    Formula,
    Implies,
    Not,
    Pred,
    Rule,
    canonical_variable,
    check_size,
    conj,
    disj,
    too_deep,
)

# What the person reading an error wants to see instead of Lark's terminal names.
_TERMINAL_NAMES = {
    "_AND": "'∧' (and, &)",
    "_OR": "'∨' (or, |)",
    "_NOT": "'¬' (not, ~)",
    "_ARROW": "'→' (->)",
    "_IF": "'IF'",
    "_THEN": "'THEN'",
    "LPAR": "'('",
    "RPAR": "')'",
    "COMMA": "','",
    "NAME": "a name",
    "TRUE": "'true'",
    "FALSE": "'false'",
    "$END": "end of rule",
}

_KIND_PREFIX = re.compile(r"^\s*(permit|prohibit|transfer)\s*:", re.IGNORECASE)


@cache
def _lark() -> Lark:
    grammar = files("tmo.logic").joinpath("grammar.lark").read_text(encoding="utf-8")
    return Lark(grammar, parser="lalr", propagate_positions=False, maybe_placeholders=False)


class _ToAst(Transformer):
    def if_then(self, items: list) -> Rule:
        return Rule(pre=items[0], post=items[1])

    def arrow(self, items: list) -> Rule:
        return Rule(pre=items[0], post=items[1])

    def post_only(self, items: list) -> Rule:
        return Rule(post=items[0])

    def or_expr(self, items: list) -> Formula:
        return disj(*items)

    def and_expr(self, items: list) -> Formula:
        return conj(*items)

    def negation(self, items: list) -> Formula:
        return Not(items[0])

    def implies(self, items: list) -> Formula:
        return Implies(items[0], items[1])

    def predicate(self, items: list) -> Pred:
        name, *args = items
        return Pred(
            str(name), tuple(canonical_variable(str(a)) for a in args), line=name.line, column=name.column
        )

    def TRUE(self, _token: Token) -> Const:
        return Const(True)

    def FALSE(self, _token: Token) -> Const:
        return Const(False)


def parse_rule(text: str) -> Rule:
    """Parse `IF pre THEN post`, `pre -> post` or a bare postcondition."""
    if not isinstance(text, str):
        raise TypeError(f"a rule is text, got {type(text).__name__}")
    if not text.strip():
        raise RuleSyntaxError(text, 1, 1, ["a rule"], "an empty rule")
    try:
        tree = _lark().parse(text)
        rule = _ToAst().transform(tree)
    except UnexpectedInput as error:
        raise _syntax_error(text, error) from None
    except RecursionError:  # hundreds of levels: far past the limit check_size states
        raise too_deep() from None
    check_size(rule)
    return rule


def parse_overlay_spec(text: str) -> tuple[str | None, Rule]:
    """Parse an optional `permit:` / `prohibit:` / `transfer:` prefix and the rule after it."""
    match = _KIND_PREFIX.match(text)
    if match is None:
        return None, parse_rule(text)
    # Blank the prefix out rather than cut it, so error columns still point into the user's text.
    return match.group(1).lower(), parse_rule(" " * match.end() + text[match.end() :])


def _syntax_error(text: str, error: UnexpectedInput) -> RuleSyntaxError:
    if isinstance(error, UnexpectedToken):
        found = "end of rule" if error.token.type == "$END" else f"{str(error.token)!r}"
        expected = error.accepts or error.expected
    elif isinstance(error, UnexpectedCharacters):
        found = f"{text[error.pos_in_stream]!r}"
        expected = error.allowed
    elif isinstance(error, UnexpectedEOF):
        found, expected = "end of rule", error.expected
    else:  # pragma: no cover - lark has no other kinds today
        found, expected = "unexpected input", []
    line = getattr(error, "line", 1) or 1
    column = getattr(error, "column", 1) or 1
    if found == "end of rule" or line < 0 or column < 0:
        # Point just past the last character the person typed.
        lines = text.rstrip().splitlines() or [""]
        line, column = len(lines), len(lines[-1]) + 1
    names = sorted({_TERMINAL_NAMES.get(t, t) for t in expected if not t.startswith("__")})
    return RuleSyntaxError(text, line, column, names, found)
