"""Canonical text of rules, in the paper's notation or in ASCII. Both parse back to the same rule."""

from __future__ import annotations

from tmo.logic.ast import SOURCE, TARGET, And, Const, Formula, Implies, Not, Pred, Rule, variables_of

UNICODE = {"not": "¬", "and": " ∧ ", "or": " ∨ ", "implies": " → ", "true": "⊤", "false": "⊥"}
ASCII = {"not": "~", "and": " & ", "or": " | ", "implies": " -> ", "true": "true", "false": "false"}

# Binding strength, tightest last; an operand binding looser than its operator gets parentheses.
_OR, _AND, _NOT = 1, 2, 3


def format_rule(rule: Rule, ascii: bool = False) -> str:
    """The canonical form: `pre → post`, or `post` alone when the rule has no precondition."""
    symbols = ASCII if ascii else UNICODE
    # `a` reads better than `a1` when the rule has a single action variable.
    target = TARGET if SOURCE in variables_of(rule.post) | variables_of(rule.pre) else "a"
    post = _format(rule.post, _OR, symbols, target)
    if rule.pre is None:
        return post
    return _format(rule.pre, _OR, symbols, target) + symbols["implies"] + post


def format_formula(formula: Formula, ascii: bool = False) -> str:
    symbols = ASCII if ascii else UNICODE
    target = TARGET if SOURCE in variables_of(formula) else "a"
    return _format(formula, _OR, symbols, target)


def _format(node: Formula, context: int, symbols: dict[str, str], target: str) -> str:
    if isinstance(node, Const):
        return symbols["true"] if node.value else symbols["false"]
    if isinstance(node, Pred):
        args = ", ".join(target if arg == TARGET else arg for arg in node.args)
        return f"{node.name}({args})"
    if isinstance(node, Not):
        return symbols["not"] + _format(node.child, _NOT, symbols, target)
    if isinstance(node, Implies):
        # Implication appears only inside parentheses, so the rule's own arrow stays unambiguous.
        left = _format(node.antecedent, _OR, symbols, target)
        right = _format(node.consequent, _OR, symbols, target)
        return f"({left}{symbols['implies']}{right})"
    strength, joiner = (_AND, symbols["and"]) if isinstance(node, And) else (_OR, symbols["or"])
    text = joiner.join(_format(child, strength + 1, symbols, target) for child in node.children)
    return f"({text})" if strength < context else text
