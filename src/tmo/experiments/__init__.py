"""The paper's experiments (§5) measured again: Fig. 3, Fig. 4 and Tables 3–5, the case studies,
and a study the paper leaves to future work (imperfect predicates)."""
