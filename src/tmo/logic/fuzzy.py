"""The fuzzy connectives, in one place.

tmo uses product logic, with the standard negation:

    ¬x = 1 − x          x ∧ y = x·y          x ∨ y = x + y − x·y          x → y = 1 − x + x·y

On degrees of exactly 0 and 1 these are Boolean logic, which is what the paper assumes
(§3.2: perfect predicates, τ = 0). Product logic is chosen over min/max because it agrees with
how overlays stack in Algorithm 1, for any soft degrees and not only crisp ones:

    permit p then permit q     multiplies π by p·q       = permit (p ∧ q)
    prohibit p then prohibit q multiplies π by (1−p)(1−q) = prohibit (p ∨ q)
    permit p then prohibit q   multiplies π by p·(1−q)    = permit (p ∧ ¬q)

so a stack of permits and prohibits means the same as the single rule that conjoins them.
The existential over source actions in a transfer (Alg. 1 line 12) is a max.
All four work elementwise on floats and numpy arrays alike. `∨` and `→` are computed as
1 − (1−x)(1−y) and 1 − x(1−y): the same values, but exactly 1 whenever one side is crisp enough
to make them so, so that a prohibit built from a disjunction suppresses to exactly 0.
"""

from __future__ import annotations

from typing import TypeVar

import numpy as np

Degree = TypeVar("Degree", float, np.ndarray)


def f_not(x: Degree) -> Degree:
    return 1.0 - x


def f_and(x: Degree, y: Degree) -> Degree:
    return x * y


def f_or(x: Degree, y: Degree) -> Degree:
    return 1.0 - (1.0 - x) * (1.0 - y)


def f_implies(x: Degree, y: Degree) -> Degree:
    return 1.0 - x * (1.0 - y)
