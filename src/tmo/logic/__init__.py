"""Rules: their syntax, canonical text, fuzzy connectives and compiled evaluation."""

from tmo.logic.ast import And, Const, Formula, Implies, Not, Or, Pred, Rule, conj, disj
from tmo.logic.parser import parse_overlay_spec, parse_rule
from tmo.logic.printer import format_formula, format_rule

__all__ = [
    "And",
    "Const",
    "Formula",
    "Implies",
    "Not",
    "Or",
    "Pred",
    "Rule",
    "conj",
    "disj",
    "format_formula",
    "format_rule",
    "parse_overlay_spec",
    "parse_rule",
]
