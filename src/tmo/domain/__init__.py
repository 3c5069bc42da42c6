"""Domains: enumerated actions and the predicates that ground rules in them."""

from tmo.domain.actions import ActionTerm
from tmo.domain.domain import Domain
from tmo.domain.predicates import Predicate
from tmo.logic.grounding import PredicateKind

__all__ = ["ActionTerm", "Domain", "Predicate", "PredicateKind"]
