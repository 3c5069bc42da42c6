"""tmo: Transparent Matrix Overlays — if-then rules that reshape a policy's action distribution.

The library core (rules, domains, overlays, policies) serves any discrete-action policy:

    >>> from tmo import Domain, OverlayStack, log_weights_from_q_values
    >>> import numpy as np
    >>> domain = Domain("lamp", ["switch(on)", "switch(off)", "wait"])
    >>> _ = domain.add_action_predicate("switching", lambda a: a.functor == "switch")
    >>> stack = OverlayStack(domain)
    >>> _ = stack.add("prohibit", "switching(a)")
    >>> stack.apply(None, log_weights_from_q_values(np.array([1.0, 2.0, 0.0]))).probs.tolist()
    [0.0, 0.0, 1.0]
"""

from tmo.domain import ActionTerm, Domain, PredicateKind
from tmo.errors import (
    ConflictError,
    DomainError,
    OverlayError,
    PolicyInputError,
    PredicateValueError,
    RuleCompileError,
    RuleSyntaxError,
    TmoError,
    UnknownPredicateError,
)
from tmo.logic import Rule, format_rule, parse_overlay_spec, parse_rule
from tmo.overlays import ConflictPolicy, Overlay, OverlayKind, OverlayStack, Shaped, Trace, TransferMode
from tmo.policies import (
    OverlayPolicy,
    log_weights_from_logits,
    log_weights_from_probabilities,
    log_weights_from_q_values,
)

__version__ = "0.1.0"

__all__ = [
    "ActionTerm",
    "ConflictError",
    "ConflictPolicy",
    "Domain",
    "DomainError",
    "Overlay",
    "OverlayError",
    "OverlayKind",
    "OverlayPolicy",
    "OverlayStack",
    "PolicyInputError",
    "PredicateKind",
    "PredicateValueError",
    "Rule",
    "RuleCompileError",
    "RuleSyntaxError",
    "Shaped",
    "TmoError",
    "Trace",
    "TransferMode",
    "UnknownPredicateError",
    "format_rule",
    "log_weights_from_logits",
    "log_weights_from_probabilities",
    "log_weights_from_q_values",
    "parse_overlay_spec",
    "parse_rule",
]
