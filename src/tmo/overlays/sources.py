"""Algorithm 1 line 12 for every target at once: a_j* = argmax over the feasible A ∖ a_i of
l_post(a_i, a_j), and l* that maximum (docs/overlays.md, "Which source"): ties go to the lowest
index, an infeasible target receives nothing, and a target with l* = 0 has source 0.

Two finders, which give the same (source, l*) to the bit:

- `DenseSources`, from the (A, A) matrix of a rule that reads a relation given as a matrix;
- `KeyedSources`, from the factored l_post of a rule whose relations are all given by key
  (tmo.logic.pairs): l_post(a1, a2) = table[class(a1), class(a2), pattern(a1, a2)], never a matrix.

Both choose once with every action feasible. Under a mask, a target keeps its source when the
mask allows both (the best over all actions is then also the best over the feasible ones), an
infeasible target drops out, and only the targets whose source the mask rules out choose again
among the feasible actions. A decision costs O(A) array work plus the work of those targets,
whether or not its mask was seen before.

How `KeyedSources` chooses for a target a1 (candidates a2 ≠ a1 with l_post > 0):

- near: the actions that share a group with a1 (its related set). When that set is small, a1's
  candidates are listed once, ranked by (l_post descending, index); its source is the first
  feasible one in its list.
- far: the actions that share no group with a1 (pattern 0) have l_post = table[class(a1), c, 0]
  for their source class c, so the best of them is, per class, the lowest feasible action of
  class c outside a1's groups: with one relation, the lowest feasible action of the class (l1),
  or, when that one is in a1's group, the lowest feasible one in another group (l2).
- a large group (one relation): per (group, source class), the lowest two feasible members.
- otherwise (a large related set over several relations, or very many source classes): a1's row
  of l_post over all actions, O(A).
"""

from __future__ import annotations

import numpy as np

from tmo.logic.pairs import PairDegrees

NEAR_LIMIT = 32  # a related set larger than this is handled by groups (one relation) or rows
FAR_CLASSES = 64  # more source classes than this with a positive pattern-0 degree: by rows
ROW_CHUNK = 1 << 20  # degrees held at once when a target's whole row is read

Choice = tuple[np.ndarray, np.ndarray]  # (source, l*) of each target
Targets = tuple[np.ndarray, np.ndarray, np.ndarray, bool]  # targets, sources, l* (T,); unique


class DenseSources:
    """Line 12 over an (A, A) matrix [target a1, source a2]."""

    def __init__(self, matrix: np.ndarray):
        self._matrix = matrix
        degrees = np.array(matrix, dtype=float)
        np.fill_diagonal(degrees, 0.0)  # line 12: a_j ranges over A \ a_i
        source = degrees.argmax(axis=1)  # the a_j that most satisfies l_post, lowest index on ties
        best = degrees[np.arange(degrees.shape[0]), source]  # l*_post
        self.source, self.best = _settled(source, best)
        _targets(self, (degrees > 0.0).sum(axis=1) > 1)

    def rechoose(self, targets: np.ndarray, feasible: np.ndarray) -> Choice:
        """(source, l*) of each of `targets` among the feasible actions (`feasible`: (A + 1,),
        the last entry False)."""
        source = np.zeros(targets.size, dtype=np.intp)
        best = np.zeros(targets.size)
        n = self._matrix.shape[0]
        step = max(1, ROW_CHUNK // n)
        for start in range(0, targets.size, step):
            part = slice(start, start + step)
            degrees = np.where(feasible[:n], self._matrix[targets[part]], 0.0)
            degrees[np.arange(degrees.shape[0]), targets[part]] = 0.0
            source[part] = degrees.argmax(axis=1)
            best[part] = degrees[np.arange(degrees.shape[0]), source[part]]
        return source, best


class KeyedSources:
    """Line 12 over a factored l_post (see the module's docstring for how)."""

    def __init__(self, pairs: PairDegrees):
        self.pairs = pairs
        n = self.n = pairs.n_actions
        table = pairs.table
        positive = table > 0.0
        self._groups = pairs.groups
        potential = np.flatnonzero(positive.reshape(table.shape[0], -1).any(axis=1)[pairs.target_class])
        self._by_rows = np.zeros(n, dtype=bool)  # targets whose whole row is read
        self._near = _Near(pairs, potential, self._by_rows)
        self._far = _Far(pairs, potential, self._near, self._by_rows)
        self._buckets = _Buckets(pairs, potential, self._near, self._by_rows)
        self._rows = np.flatnonzero(self._by_rows)
        everything = np.ones(n + 1, dtype=bool)
        everything[n] = False
        value, index = self._choose(potential, everything)
        source, best = np.zeros(n, dtype=np.intp), np.zeros(n)
        source[potential], best[potential] = index, value
        self.source, self.best = _settled(source, best)
        others = self._near.count > 1  # a candidate besides the chosen one, at least maybe
        others |= self._by_rows | self._buckets.big | self._far.wanting
        _targets(self, others)

    def rechoose(self, targets: np.ndarray, feasible: np.ndarray) -> Choice:
        """(source, l*) of each of `targets` among the feasible actions (`feasible`: (A + 1,),
        the last entry False: the padding of the candidate lists)."""
        value, index = self._choose(targets, feasible)
        return _settled(index, value)

    def _choose(self, targets: np.ndarray, feasible: np.ndarray) -> Choice:
        finders = [f for f in (self._near, self._far, self._buckets) if f.active]
        if len(finders) == 1 and not self._rows.size:  # the common case: near candidates only
            return finders[0].find(targets, feasible)
        value = np.full(targets.size, -1.0)
        index = np.full(targets.size, self.n, dtype=np.intp)
        for finder in finders:
            _better(value, index, *finder.find(targets, feasible))
        if self._rows.size:
            along = self._by_rows[targets]
            if along.any():
                at = np.flatnonzero(along)
                value[at], index[at] = self._whole_rows(targets[at], feasible)
        return value, index

    def _whole_rows(self, targets: np.ndarray, feasible: np.ndarray) -> Choice:
        n = self.n
        value, index = np.zeros(targets.size), np.zeros(targets.size, dtype=np.intp)
        step = max(1, ROW_CHUNK // n)
        everyone = np.arange(n)
        for start in range(0, targets.size, step):
            part = slice(start, start + step)
            degrees = self.pairs.degrees(targets[part, None], everyone[None, :])
            degrees = np.where(feasible[:n], degrees, 0.0)
            degrees[np.arange(degrees.shape[0]), targets[part]] = 0.0
            index[part] = degrees.argmax(axis=1)
            value[part] = degrees[np.arange(degrees.shape[0]), index[part]]
        return value, index


class _Near:
    """Each target's candidates among the actions that share a group with it, ranked once by
    (l_post descending, index) and kept in padded tables by length (1, 2, 4, … NEAR_LIMIT)."""

    def __init__(self, pairs: PairDegrees, potential: np.ndarray, by_rows: np.ndarray):
        n = pairs.n_actions
        self.active = False
        self.small = np.zeros(n, dtype=bool)  # targets whose related set is listed here
        self.count = np.zeros(n, dtype=np.intp)  # how many candidates each lists
        self.related_size = np.zeros(n, dtype=np.intp)  # its size (an upper bound, several relations)
        if not pairs.groups or potential.size == 0:
            self.small[potential] = True
            return
        sizes = [np.bincount(g, minlength=g.max() + 1)[g] - 1 for g in pairs.groups]
        self.related_size = np.sum(sizes, axis=0)
        self.small[potential] = self.related_size[potential] <= NEAR_LIMIT
        if len(pairs.groups) > 1:  # large related sets over several relations: whole rows
            by_rows[potential[~self.small[potential]]] = True
        targets, sources = _pairs_within_groups(pairs.groups, np.flatnonzero(self.small))
        degrees = pairs.degrees(targets, sources)
        keep = degrees > 0.0
        targets, sources, degrees = targets[keep], sources[keep], degrees[keep]
        order = np.lexsort((sources, -degrees, targets))
        targets, sources, degrees = targets[order], sources[order], degrees[order]
        counts = self.count = np.bincount(targets, minlength=n)
        self.bin = np.full(n, -1, dtype=np.intp)
        self.row = np.zeros(n, dtype=np.intp)
        self.tables: list[tuple[np.ndarray, np.ndarray]] = []
        starts = np.concatenate(([0], np.cumsum(counts)))
        width = 1
        while width <= NEAR_LIMIT:
            members = np.flatnonzero((counts > 0) & (counts <= width) & (self.bin < 0))
            if members.size:
                slots = np.arange(width)[None, :]
                at = starts[members][:, None] + slots
                inside = slots < counts[members][:, None]
                at = np.where(inside, at, 0)
                candidates = np.where(inside, sources[at] if sources.size else n, n)
                values = np.where(inside, degrees[at] if degrees.size else -1.0, -1.0)
                self.bin[members] = len(self.tables)
                self.row[members] = np.arange(members.size)
                self.tables.append((candidates, values))
            width *= 2
        self.active = bool(self.tables)

    def find(self, targets: np.ndarray, feasible: np.ndarray) -> Choice:
        value = np.full(targets.size, -1.0)
        index = np.zeros(targets.size, dtype=np.intp)
        bins = self.bin[targets]
        for k, (candidates, values) in enumerate(self.tables):
            at = np.flatnonzero(bins == k) if len(self.tables) > 1 else np.flatnonzero(bins >= 0)
            if at.size == 0:
                continue
            listed = self.row[targets[at]]
            cands = candidates[listed]  # (n_k, W)
            allowed = feasible[cands]
            # the first feasible candidate in rank order
            column = _first_true(allowed)
            span = np.arange(at.size)
            ok = allowed[span, column]
            value[at] = np.where(ok, values[listed, column], -1.0)
            index[at] = cands[span, column]
        return value, index


class _Far:
    """Candidates that share no group with the target: per source class c with a positive
    table[·, c, 0], the lowest feasible action of class c outside the target's groups."""

    def __init__(self, pairs: PairDegrees, potential: np.ndarray, near: _Near, by_rows: np.ndarray):
        n = pairs.n_actions
        table = pairs.table
        self.pairs = pairs
        far = table[:, :, 0]
        open_targets = potential[~by_rows[potential]]
        classes = np.flatnonzero((far[pairs.target_class[open_targets]] > 0.0).any(axis=0))
        self.wanting = np.zeros(n, dtype=bool)  # targets with a positive pattern-0 degree
        self.wanting[open_targets] = (far[pairs.target_class[open_targets]] > 0.0).any(axis=1)
        self.active = classes.size > 0 and open_targets.size > 0
        if not self.active:
            return
        if classes.size > FAR_CLASSES:  # too many source classes to try one by one: whole rows
            by_rows |= self.wanting
            self.active = False
            return
        self.classes = classes
        self.degrees = far[:, classes]  # (Dt, C)
        self.members = None if table.shape[1] == 1 else [pairs.source_class == c for c in classes]
        groups = pairs.groups
        self.exclusion = groups[0] if len(groups) == 1 else (np.arange(n) if not groups else None)
        # several relations: the first L feasible of a class hold one outside any target's groups
        self.depth = 0 if self.exclusion is not None else int(near.related_size[open_targets].max()) + 2

    def find(self, targets: np.ndarray, feasible: np.ndarray) -> Choice:
        value = np.full(targets.size, -1.0)
        index = np.zeros(targets.size, dtype=np.intp)
        allowed = feasible[: self.pairs.n_actions]
        own = self.degrees[self.pairs.target_class[targets]]  # (n_t, C)
        for k in range(self.classes.size):
            members = allowed if self.members is None else allowed & self.members[k]
            if self.exclusion is None:
                candidate, ok = self._outside_several(members, targets)
            else:
                candidate, ok = self._outside_one(members, targets)
            _better(value, index, np.where(ok, own[:, k], -1.0), candidate)
        return value, index

    def _outside_one(self, members: np.ndarray, targets: np.ndarray):
        """The lowest member (l1), or the lowest in another group than l1's (l2) when l1 shares
        the target's group; with no relation each action is its own group."""
        exclusion = self.exclusion
        first = int(members.argmax())
        has_first = bool(members[first])
        other = members & (exclusion != exclusion[first])
        second = int(other.argmax())
        has_second = bool(other[second])
        clash = exclusion[first] == exclusion[targets]
        return np.where(clash, second, first), np.where(clash, has_second, has_first)

    def _outside_several(self, members: np.ndarray, targets: np.ndarray):
        depth = self.depth
        firsts = np.full(depth, self.pairs.n_actions, dtype=np.intp)
        found = np.flatnonzero(members)[:depth]
        firsts[: found.size] = found
        candidates = np.broadcast_to(firsts, (targets.size, depth))  # (n_t, L)
        real = candidates < self.pairs.n_actions
        clear = real.copy()
        safe = np.where(real, candidates, 0)
        for groups in self.pairs.groups:
            clear &= groups[safe] != groups[targets][:, None]
        column = clear.argmax(axis=1)
        span = np.arange(targets.size)
        return candidates[span, column], clear[span, column]


class _Buckets:
    """One relation with groups too large to list per target: per (group, source class) bucket,
    the lowest two feasible members, from padded tables by size; a target's candidate in a class
    is its bucket's lowest feasible member other than itself."""

    def __init__(self, pairs: PairDegrees, potential: np.ndarray, near: _Near, by_rows: np.ndarray):
        n = pairs.n_actions
        big = potential[~near.small[potential] & ~by_rows[potential]]
        self.big = np.zeros(n, dtype=bool)
        self.active = big.size > 0 and len(pairs.groups) == 1
        if not self.active:
            return
        group, source_class = pairs.groups[0], pairs.source_class
        near_degrees = pairs.table[:, :, 1]  # (Dt, Ds): pattern 1, same group
        classes = np.flatnonzero((near_degrees[pairs.target_class[big]] > 0.0).any(axis=0))
        if classes.size == 0:
            self.active = False
            return
        if classes.size > FAR_CLASSES:
            by_rows[big] = True
            self.active = False
            return
        self.pairs, self.classes = pairs, classes
        self.degrees = near_degrees[:, classes]  # (Dt, C)
        big_groups = np.unique(group[big])
        in_bucket = np.isin(group, big_groups) & np.isin(source_class, classes)
        members = np.flatnonzero(in_bucket)
        keys = group[members].astype(np.int64) * (source_class.max() + 1) + source_class[members]
        bucket_keys, bucket = np.unique(keys, return_inverse=True)
        order = np.lexsort((members, bucket))
        members, bucket = members[order], bucket[order]
        sizes = np.bincount(bucket, minlength=bucket_keys.size)
        starts = np.concatenate(([0], np.cumsum(sizes)))
        self.tables: list[tuple[np.ndarray, np.ndarray]] = []  # (bucket ids, members (nb, W))
        width = 1
        while width < 2 * sizes.max():
            chosen = np.flatnonzero((sizes <= width) & (sizes > width // 2))
            if chosen.size:
                slots = np.arange(width)[None, :]
                inside = slots < sizes[chosen][:, None]
                at = np.where(inside, starts[chosen][:, None] + slots, 0)
                self.tables.append((chosen, np.where(inside, members[at], n)))
            width *= 2
        self.bucket_count = bucket_keys.size
        # each big target's bucket in each class (−1 when its group has no member of the class)
        wanted = group[big].astype(np.int64)[:, None] * (source_class.max() + 1) + classes[None, :]
        found = np.searchsorted(bucket_keys, wanted)
        found = np.minimum(found, bucket_keys.size - 1)
        self.bucket_of = np.full((n, classes.size), -1, dtype=np.intp)
        self.bucket_of[big] = np.where(bucket_keys[found] == wanted, found, -1)
        self.big[big] = True

    def find(self, targets: np.ndarray, feasible: np.ndarray) -> Choice:
        n = self.pairs.n_actions
        value = np.full(targets.size, -1.0)
        index = np.zeros(targets.size, dtype=np.intp)
        at = np.flatnonzero(self.big[targets])
        if at.size == 0:
            return value, index
        first = np.full(self.bucket_count, n, dtype=np.intp)
        second = np.full(self.bucket_count, n, dtype=np.intp)
        for chosen, table in self.tables:
            allowed = feasible[table]  # (nb, W)
            slots = np.arange(chosen.size)
            lowest = allowed.argmax(axis=1)
            first[chosen] = np.where(allowed[slots, lowest], table[slots, lowest], n)
            allowed[slots, lowest] = False
            next_lowest = allowed.argmax(axis=1)
            second[chosen] = np.where(allowed[slots, next_lowest], table[slots, next_lowest], n)
        mine = targets[at]
        own = self.degrees[self.pairs.target_class[mine]]  # (n_t, C)
        found_value = np.full(at.size, -1.0)
        found_index = np.zeros(at.size, dtype=np.intp)
        for k in range(self.classes.size):
            bucket = self.bucket_of[mine, k]
            safe = np.maximum(bucket, 0)
            candidate = first[safe]
            candidate = np.where(candidate == mine, second[safe], candidate)
            ok = (bucket >= 0) & (candidate < n)
            _better(found_value, found_index, np.where(ok, own[:, k], -1.0), candidate)
        value[at], index[at] = found_value, found_index
        return value, index


def _pairs_within_groups(
    groups: tuple[np.ndarray, ...], targets: np.ndarray
) -> tuple[np.ndarray, np.ndarray]:
    """Every (target, other) with target in `targets` sharing a group of some relation with
    `other` ≠ target, each pair once."""
    found_targets, found_sources = [], []
    for group in groups:
        order = np.argsort(group, kind="stable")
        sizes = np.bincount(group, minlength=group.max() + 1)
        starts = np.concatenate(([0], np.cumsum(sizes)))[:-1]
        own = group[targets]
        counts = sizes[own]
        owner = np.repeat(targets, counts)
        offset = np.arange(counts.sum()) - np.repeat(np.cumsum(counts) - counts, counts)
        other = order[np.repeat(starts[own], counts) + offset]
        keep = other != owner
        found_targets.append(owner[keep])
        found_sources.append(other[keep])
    targets_all = np.concatenate(found_targets) if found_targets else np.zeros(0, dtype=np.intp)
    sources_all = np.concatenate(found_sources) if found_sources else np.zeros(0, dtype=np.intp)
    if len(groups) > 1 and targets_all.size:
        n = int(groups[0].shape[0])
        _, first = np.unique(targets_all.astype(np.int64) * n + sources_all, return_index=True)
        targets_all, sources_all = targets_all[first], sources_all[first]
    return targets_all, sources_all


def _first_true(table: np.ndarray) -> np.ndarray:
    """Each row's first True column (0 when none): for a few columns one pass per column, which
    is faster than numpy's row-wise argmax on short rows."""
    width = table.shape[1]
    if width > 4:
        return table.argmax(axis=1)
    column = np.zeros(table.shape[0], dtype=np.intp)
    for k in range(width - 1, 0, -1):  # the last column first: an earlier True overrides it
        column = np.where(table[:, k], k, column)
    return np.where(table[:, 0], 0, column)


def _better(value: np.ndarray, index: np.ndarray, new_value: np.ndarray, new_index: np.ndarray) -> None:
    """Keep, per target, the larger degree; of equal degrees the lower index (in place)."""
    take = (new_value > value) | ((new_value == value) & (new_index < index))
    value[take] = new_value[take]
    index[take] = new_index[take]


def _targets(found: Sources, others: np.ndarray) -> None:
    """The targets (l* > 0) of the choice over all actions, their sources and degrees, and
    whether each has a candidate besides its source (else a mask that rules its source out
    leaves it nothing, and it need not choose again)."""
    found.targets = np.flatnonzero(found.best > 0.0)
    found.target_source = found.source[found.targets]
    found.target_best = found.best[found.targets]
    found.others = others[found.targets]
    found.any_others = bool(found.others.any())
    fed = np.bincount(found.target_source, minlength=found.source.shape[0])
    found.unique = bool(fed.max(initial=0) <= 1)  # no source feeds two targets


def _settled(source: np.ndarray, best: np.ndarray) -> Choice:
    """A target with no positive degree has l* = 0 and source 0, as a row of zeros's argmax."""
    positive = best > 0.0
    return np.where(positive, source, 0).astype(np.intp), np.where(positive, best, 0.0)


Sources = DenseSources | KeyedSources
_NONE = np.zeros(0, dtype=np.intp)


def sources_for(pairs: PairDegrees | np.ndarray) -> Sources:
    """The finder for a relational l_post: factored (relations by key) or a matrix."""
    return KeyedSources(pairs) if isinstance(pairs, PairDegrees) else DenseSources(np.asarray(pairs))


def restricted(found: Sources, feasible: np.ndarray) -> Targets | None:
    """Line 12 under one state's mask: the targets, their sources and l* over the feasible actions
    (in index order), and whether each source still feeds one target at most; or None when the
    choice over all actions stands (every target and its source feasible)."""
    targets = found.targets
    allowed = feasible[targets]  # no probability moves onto an action that cannot be taken
    reachable = feasible[found.target_source]
    stays = allowed & reachable
    if stays.all():
        return None
    source, best = found.target_source, found.target_best
    again = np.flatnonzero(allowed & ~reachable & found.others) if found.any_others else _NONE
    if again.size:  # their source is ruled out, and they have others: choose anew
        n = feasible.shape[0]
        padded = np.zeros(n + 1, dtype=bool)
        padded[:n] = feasible
        chosen, degree = found.rechoose(targets[again], padded)
        source, best = source.copy(), best.copy()
        source[again], best[again] = chosen, degree
        stays[again[degree > 0.0]] = True
    kept = np.flatnonzero(stays)
    return targets.take(kept), source.take(kept), best.take(kept), found.unique and again.size == 0
