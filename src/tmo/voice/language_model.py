"""A back-off trigram language model estimated from sentences, written in the ARPA format the
recognizer reads (tmo.voice.listen).

Witten–Bell discounting: after a context h seen c(h) times with T(h) different next words, a
seen word w gets c(h, w) / (c(h) + T(h)), and the rest, T(h) / (c(h) + T(h)), goes to the
shorter context, scaled by h's back-off weight so each distribution sums to one. Unigrams are
add-one over the whole vocabulary, so every word the interpreter knows can be heard, even in
a sentence no form has.
"""

from __future__ import annotations

import math
from collections import Counter, defaultdict
from collections.abc import Iterable

START, END = "<s>", "</s>"


def arpa(sentences: Iterable[tuple[str, float]], vocabulary: Iterable[str] = (), order: int = 3) -> str:
    """The ARPA text of a back-off `order`-gram model of weighted `sentences` (each counted its
    weight's worth of times; words split on spaces)."""
    counts: list[Counter[tuple[str, ...]]] = [Counter() for _ in range(order + 1)]
    for sentence, weight in sentences:
        words = [START, *sentence.split(), END]
        for n in range(1, order + 1):
            for i in range(len(words) - n + 1):
                counts[n][tuple(words[i : i + n])] += weight
    unigrams = Counter({(w,): 0 for w in vocabulary if w not in (START, END)})
    unigrams.update(counts[1])
    del unigrams[(START,)]
    total = sum(unigrams.values()) + len(unigrams)
    prob: dict[int, dict[tuple[str, ...], float]] = {1: {g: (c + 1) / total for g, c in unigrams.items()}}
    followers: dict[tuple[str, ...], list[tuple[str, ...]]] = defaultdict(list)
    for n in range(2, order + 1):
        seen, kinds = Counter(), Counter()
        for gram, c in counts[n].items():
            seen[gram[:-1]] += c
            kinds[gram[:-1]] += 1
        prob[n] = {g: c / (seen[g[:-1]] + kinds[g[:-1]]) for g, c in counts[n].items()}
        for gram in prob[n]:
            followers[gram[:-1]].append(gram)

    backoff: dict[tuple[str, ...], float] = {}

    def p(gram: tuple[str, ...]) -> float:
        if gram in prob[len(gram)]:
            return prob[len(gram)][gram]
        return backoff.get(gram[:-1], 1.0) * p(gram[1:]) if len(gram) > 1 else 0.0

    for n in range(1, order):  # shorter contexts first: p() of a context's followers needs them
        for context in [g for g in followers if len(g) == n]:
            left = 1.0 - sum(prob[n + 1][g] for g in followers[context])
            lower = 1.0 - sum(p(g[1:]) for g in followers[context])
            backoff[context] = left / lower if lower > 1e-12 and left > 0 else 1e-12

    lines = ["\\data\\", f"ngram 1={len(prob[1]) + 1}"]
    lines += [f"ngram {n}={len(prob[n])}" for n in range(2, order + 1)] + [""]
    for n in range(1, order + 1):
        lines.append(f"\\{n}-grams:")
        grams = sorted(prob[n].items())
        if n == 1:
            grams.insert(0, ((START,), 0.0))
        for gram, pr in grams:
            logp = math.log10(pr) if pr > 0 else -99.0
            tail = f"\t{math.log10(backoff[gram]):.6f}" if n < order and gram in backoff else ""
            lines.append(f"{logp:.6f}\t{' '.join(gram)}{tail}")
        lines.append("")
    lines.append("\\end\\")
    return "\n".join(lines) + "\n"
