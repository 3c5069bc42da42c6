"""An Earley parser over tagged words, for the directive grammar.

Lark reads and checks the grammar (directives.lark) and expands its EBNF into plain rules; this
module parses with those rules. A token is a set of word classes, and a terminal matches every
token whose set holds it, so a word of several classes ("drop": FORGET and AVOID) needs no
terminal of its own per combination, and the parse stays cheap: recognition is Earley's with
Aycock and Horspool's treatment of empty rules, then every derivation of the sentence is read
top-down over the spans the recognizer proved, its meanings built bottom-up by a callback and
shared between derivations (a span's meanings are computed once).

Rules whose name starts with "_" (and Lark's own helper rules) hand their children to their
parent; a "?rule" with one child is that child; an alias ("-> d_avoid") names the meaning.
"""

from __future__ import annotations

from collections import defaultdict
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Any

from lark import Lark
from lark.lexer import Lexer


@dataclass(frozen=True, slots=True)
class Production:
    origin: str
    expansion: tuple[str, ...]
    name: str  # the alias, or the origin
    inline: bool  # hands its children to its parent
    expand1: bool  # "?rule": one child is the child itself


class _NoLexer(Lexer):
    """Lark only reads the grammar here; the tokens come tagged."""

    def __init__(self, conf: Any) -> None:
        pass

    def lex(self, data: Any):  # pragma: no cover - never called
        raise NotImplementedError


class NoMeaning(Exception):
    """Raised by a builder: this derivation means nothing; it is left out."""


class EarleyParser:
    def __init__(self, grammar: str, start: str = "start", cap: int = 64):
        lark = Lark(grammar, parser="earley", lexer=_NoLexer, start=start)
        self.start = start
        self.cap = cap  # meanings kept per span: a sentence with more is asked back anyway
        # plain strings: Lark's names are Tokens, whose comparisons are slow in the inner loops
        self.productions = [
            Production(
                str(r.origin.name),
                tuple(str(s.name) for s in r.expansion),
                str(r.alias or r.origin.name),
                r.origin.name.startswith("_"),
                bool(r.options.expand1) and not r.alias,
            )
            for r in lark.rules
        ]
        self.by_origin: dict[str, list[int]] = defaultdict(list)
        for index, production in enumerate(self.productions):
            self.by_origin[production.origin].append(index)
        self.nonterminals = frozenset(self.by_origin)
        self.nullable = self._nullable()
        self.predicted = {symbol: self._closure(symbol) for symbol in self.nonterminals}
        # what each production can begin with: a prediction that cannot begin with the next token
        # (and cannot be empty) never completes, so it is not made
        self.first, self.empty = self._first_sets()

    def _nullable(self) -> frozenset[str]:
        nullable: set[str] = set()
        changed = True
        while changed:
            changed = False
            for p in self.productions:
                if p.origin not in nullable and all(s in nullable for s in p.expansion):
                    nullable.add(p.origin)
                    changed = True
        return frozenset(nullable)

    def _first_sets(self) -> tuple[list[frozenset[str]], list[bool]]:
        first: dict[str, set[str]] = {s: set() for s in self.nonterminals}
        changed = True
        while changed:
            changed = False
            for p in self.productions:
                target = first[p.origin]
                before = len(target)
                for s in p.expansion:
                    target |= first[s] if s in self.nonterminals else {s}
                    if s not in self.nullable:
                        break
                changed = changed or len(target) != before
        starts, empty = [], []
        for p in self.productions:
            begins: set[str] = set()
            for s in p.expansion:
                begins |= first[s] if s in self.nonterminals else {s}
                if s not in self.nullable:
                    break
            starts.append(frozenset(begins))
            empty.append(all(s in self.nullable for s in p.expansion))
        return starts, empty

    def _closure(self, symbol: str) -> tuple[int, ...]:
        """Every production predicted when `symbol` is expected: its own, and those of the
        symbols that can begin them (through empty ones)."""
        seen_symbols, out, todo = {symbol}, [], [symbol]
        while todo:
            for index in self.by_origin[todo.pop()]:
                out.append(index)
                for s in self.productions[index].expansion:
                    if s in self.nonterminals and s not in seen_symbols:
                        seen_symbols.add(s)
                        todo.append(s)
                    if s not in self.nullable:
                        break
        return tuple(dict.fromkeys(out))

    # -- recognition ---------------------------------------------------------------------------

    def recognize(self, tokens: Sequence[frozenset[str]]) -> set[tuple[str, int, int]]:
        """Every (nonterminal, start, end) the tokens derive, as reached from the start symbol."""
        n = len(tokens)
        productions, nonterminals, nullable = self.productions, self.nonterminals, self.nullable
        first, empty = self.first, self.empty
        chart: list[set[tuple[int, int, int]]] = [set() for _ in range(n + 1)]
        waiting: list[dict[str, list[tuple[int, int, int]]]] = [defaultdict(list) for _ in range(n + 1)]
        complete: set[tuple[str, int, int]] = set()
        chart[0].update((index, 0, 0) for index in self.predicted[self.start])
        for position in range(n + 1):
            items = chart[position]
            token = tokens[position] if position < n else frozenset()
            agenda = list(items)
            expecting = waiting[position]
            predicted_here: set[str] = set()
            while agenda:
                item = agenda.pop()
                index, dot, origin_at = item
                expansion = productions[index].expansion
                if dot == len(expansion):
                    key = (productions[index].origin, origin_at, position)
                    if key in complete:
                        continue
                    complete.add(key)
                    for r, d, s in waiting[origin_at].get(key[0], ()):
                        advanced = (r, d + 1, s)
                        if advanced not in items:
                            items.add(advanced)
                            agenda.append(advanced)
                    continue
                symbol = expansion[dot]
                if symbol in nonterminals:
                    expecting[symbol].append(item)
                    if symbol not in predicted_here:
                        predicted_here.add(symbol)
                        for p in self.predicted[symbol]:
                            if not empty[p] and first[p].isdisjoint(token):
                                continue  # it cannot begin here
                            new = (p, 0, position)
                            if new not in items:
                                items.add(new)
                                agenda.append(new)
                    if symbol in nullable or (symbol, position, position) in complete:
                        advanced = (index, dot + 1, origin_at)
                        if advanced not in items:
                            items.add(advanced)
                            agenda.append(advanced)
                elif position < n and symbol in tokens[position]:
                    chart[position + 1].add((index, dot + 1, origin_at))
        return complete

    # -- reading every derivation ----------------------------------------------------------------

    def meanings(
        self,
        tokens: Sequence[frozenset[str]],
        values: Sequence[Any],
        build: Callable[[str, list[Any]], Any],
    ) -> list[Any] | None:
        """The distinct meanings of the whole sentence (None if it does not parse): `build(name,
        children)` gives a rule's meaning from its children's (raising NoMeaning to drop it);
        a terminal's meaning is its token's value."""
        n = len(tokens)
        complete = self.recognize(tokens)
        if (self.start, 0, n) not in complete:
            return None
        ends: dict[tuple[str, int], list[int]] = defaultdict(list)
        for symbol, i, j in complete:
            ends[(symbol, i)].append(j)
        memo: dict[tuple[str, int, int], list[tuple]] = {}

        def spans(symbol: str, i: int) -> list[int]:
            if symbol in self.nonterminals:
                return ends.get((symbol, i), [])
            return [i + 1] if i < n and symbol in tokens[i] else []

        def of(symbol: str, i: int, j: int) -> list[tuple]:
            """What `symbol` over [i, j) hands its parent: tuples of children's meanings."""
            if symbol not in self.nonterminals:
                return [(values[i],)] if j == i + 1 and symbol in tokens[i] else []
            key = (symbol, i, j)
            if key in memo:
                return memo[key]
            memo[key] = []  # a span that derives itself through empty rules adds nothing new
            out: list[tuple] = []
            for index in self.by_origin[symbol]:
                production = self.productions[index]
                for children in self._children(production.expansion, 0, i, j, spans, of):
                    if production.inline or (production.expand1 and len(children) == 1):
                        item = children
                    else:
                        try:
                            item = (build(production.name, list(children)),)
                        except NoMeaning:
                            continue
                    if item not in out:
                        out.append(item)
                    if len(out) >= self.cap:
                        break
            memo[key] = out
            return out

        return [m[0] for m in of(self.start, 0, n) if m]

    def _children(self, expansion, k, i, j, spans, of):
        """Every way the symbols expansion[k:] derive [i, j), as the concatenated meanings."""
        if k == len(expansion):
            if i == j:
                yield ()
            return
        symbol = expansion[k]
        last = k == len(expansion) - 1
        for end in spans(symbol, i) if not last else ([j] if j in spans(symbol, i) else []):
            if end > j:
                continue
            heads = of(symbol, i, end)
            if not heads:
                continue
            for tail in self._children(expansion, k + 1, end, j, spans, of):
                for head in heads:
                    yield head + tail
