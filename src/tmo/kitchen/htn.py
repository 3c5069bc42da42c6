"""Clique/Chain Hierarchical Task Networks (CC-HTNs): chains are ordered, cliques any order.

A network is a tree of Chain and Clique nodes over Leaf tasks (any hashable label, each at most
once). Given the set of tasks done, it says which tasks may come next; it counts and lists the
valid orderings. Nothing here knows about cooking.

A clique's children may come in any order, but one child is finished before the next begins
(no interleaving): the toppings of an oatmeal are gathered and poured one after the other, in
any order. That reading gives the task's 1 to 24 valid orderings per meal.
"""

from __future__ import annotations

import itertools
import math
from collections.abc import Hashable, Iterable, Iterator
from dataclasses import dataclass


@dataclass(frozen=True)
class Leaf:
    task: Hashable


@dataclass(frozen=True)
class Chain:
    children: tuple[Node, ...]

    def __init__(self, *children: Node):
        object.__setattr__(self, "children", tuple(children))


@dataclass(frozen=True)
class Clique:
    children: tuple[Node, ...]

    def __init__(self, *children: Node):
        object.__setattr__(self, "children", tuple(children))


Node = Leaf | Chain | Clique


class CCHTN:
    """A CC-HTN with a cache of valid next tasks per set of tasks done."""

    def __init__(self, root: Node):
        self.root = root
        self.tasks: tuple[Hashable, ...] = tuple(_leaves(root))
        if len(set(self.tasks)) != len(self.tasks):
            duplicates = sorted({str(t) for t in self.tasks if self.tasks.count(t) > 1})
            raise ValueError(f"a CC-HTN names each task once; repeated: {', '.join(duplicates)}")
        self._next: dict[frozenset, tuple[Hashable, ...]] = {}

    def valid_next(self, done: Iterable[Hashable] = frozenset()) -> tuple[Hashable, ...]:
        """The tasks that may come next after `done`, in the tree's left-to-right order."""
        key = done if isinstance(done, frozenset) else frozenset(done)
        options = self._next.get(key)
        if options is None:
            unknown = key - set(self.tasks)
            if unknown:
                raise ValueError(f"tasks not in this network: {sorted(map(str, unknown))}")
            options = tuple(_state(self.root, key)[2])
            self._next[key] = options
        return options

    def is_complete(self, done: Iterable[Hashable]) -> bool:
        return set(self.tasks) <= set(done)

    def is_valid_ordering(self, sequence: Iterable[Hashable]) -> bool:
        done: frozenset = frozenset()
        for task in sequence:
            if task not in self.valid_next(done):
                return False
            done = done | {task}
        return self.is_complete(done)

    def count_orderings(self) -> int:
        return _count(self.root)

    def orderings(self) -> Iterator[tuple[Hashable, ...]]:
        """Every valid ordering (as many as count_orderings(): keep the tree small)."""
        yield from _orderings(self.root)

    def __len__(self) -> int:
        return len(self.tasks)


def _leaves(node: Node) -> Iterator[Hashable]:
    if isinstance(node, Leaf):
        yield node.task
    else:
        for child in node.children:
            yield from _leaves(child)


def _state(node: Node, done: frozenset) -> tuple[bool, bool, list[Hashable]]:
    """(complete, started, the tasks that may come next) of a subtree."""
    if isinstance(node, Leaf):
        complete = node.task in done
        return complete, complete, [] if complete else [node.task]
    states = [_state(child, done) for child in node.children]
    started = any(s for _, s, _ in states)
    if all(c for c, _, _ in states):
        return True, True, []
    if isinstance(node, Chain):
        first_open = next(options for complete, _, options in states if not complete)
        return False, started, first_open
    in_progress = [options for complete, s, options in states if s and not complete]
    if in_progress:  # a clique finishes the child it has begun before starting another
        return False, True, in_progress[0]
    return False, started, [task for complete, _, options in states if not complete for task in options]


def _count(node: Node) -> int:
    if isinstance(node, Leaf):
        return 1
    product = math.prod(_count(child) for child in node.children)
    return product * math.factorial(len(node.children)) if isinstance(node, Clique) else product


def _orderings(node: Node) -> Iterator[tuple[Hashable, ...]]:
    if isinstance(node, Leaf):
        yield (node.task,)
        return
    orders = [node.children] if isinstance(node, Chain) else itertools.permutations(node.children)
    for order in orders:
        for parts in itertools.product(*(list(_orderings(child)) for child in order)):
            yield tuple(task for part in parts for task in part)
