"""Relations given by key are kept as groups and read by groups (tmo.logic.pairs,
tmo.overlays.sources), never as an A×A matrix — and they give exactly what the matrix gives.

Every random domain here has each relation by key twice: by key, and as the matrix it stands
for (its dense twin, `add_relation(matrix=…)`). The same rules over either must give the same
degrees, the same sources under every mask and the same distributions, bit for bit (a batch to
rounding: a state in which some target may choose another source is shaped as a single decision,
and the finder by groups says "may" a little more often than the matrix's), in every transfer
mode — with ties, with groups the mask rules out entirely, and with the finders' thresholds
lowered so that small domains reach every way of choosing."""

import numpy as np
import pytest

from tmo import Domain, OverlayStack
from tmo.overlays import sources as sources_module
from tmo.overlays.sources import DenseSources, KeyedSources, restricted

DEGREES = (0.0, 1.0, 0.5, 0.25, 5e-324, 1.0 - 2.0**-53)

TRANSFERS = (
    "{r}(a1, a2)",
    "{r}(a1, a2) & p0(a1)",
    "{r}(a2, a1) & ~p1(a2)",
    "{r}(a1, a2) | p0(a1)",
    "~{r}(a1, a2) & p2(a2)",
    "({r}(a1, a2) & p0(a1)) | ({o}(a1, a2) & p2(a2))",
    "{r}(a1, a2) & {o}(a1, a2) & p1(a1)",
    "~{r}(a1, a2) & ~{o}(a1, a2) & p0(a2)",
    "({r}(a1, a2) & p0(a1)) | ({o}(a1, a2) & p2(a2)) | p1(a2) & p2(a1)",
    "({r}(a1, a2) -> p0(a2)) & p1(a1)",
    "p0(a1) & p1(a2)",
    "{r}(a1, a1) | {r}(a1, a2) & p2(a1)",
    "{r}(a1, a2) & q0(s, a1)",
    "{r}(a1, a2) & q0(s, a2) & p0(a1)",
    "s0(s) & {r}(a1, a2) & p1(a2)",
    "s0(s) -> {r}(a1, a2) & (p0(a1) | s1(s))",
)
SCALES = ("p0(a)", "~p1(a)", "p2(a) | q0(s, a)")
KEYS = ("small", "large", "lone")


def random_domain(rng: np.random.Generator, n: int) -> tuple[Domain, dict]:
    """Actions, soft action predicates with few distinct degrees (ties), three relations by key
    (small groups, large groups, mostly singletons) and their dense twins."""
    domain = Domain("keyed", [f"act{i}" for i in range(n)])
    for k in range(3):
        values = rng.choice(DEGREES[: int(rng.integers(2, len(DEGREES) + 1))], n)
        domain.add_action_predicate(f"p{k}", lambda a, v=values: v[int(str(a)[3:])])
    keys = {
        "small": rng.integers(0, max(1, n // 2), n),
        "large": rng.integers(0, 3, n),
        "lone": np.where(rng.random(n) < 0.8, np.arange(n), 0),
    }
    for name, key in keys.items():
        keyed = domain.add_relation_by_key(name, lambda a, k=key: int(k[int(str(a)[3:])]))
        domain.add_relation(f"{name}_dense", matrix=keyed.matrix())
    for k in range(2):
        domain.add_state_predicate(f"s{k}", lambda state, k=k: state[f"s{k}"])
    domain.add_state_action_predicate("q0", lambda state: state["q0"])
    return domain, keys


def random_states(rng: np.random.Generator, n: int, count: int) -> list[dict]:
    return [
        {"s0": float(rng.choice([0.0, 0.5, 1.0])), "s1": float(rng.random()), "q0": rng.choice(DEGREES, n)}
        for _ in range(count)
    ]


def random_masks(rng: np.random.Generator, n: int, count: int, groups: np.ndarray) -> np.ndarray:
    """Random masks, some ruling out whole groups; every mask allows at least one action."""
    masks = rng.random((count, n)) < rng.choice([0.3, 0.7, 1.0], (count, 1))
    for row in masks[: count // 2]:
        for group in rng.choice(groups.max() + 1, size=max(1, (groups.max() + 1) // 3)):
            row[groups == group] = False
    masks[np.arange(count), rng.integers(0, n, count)] = True
    return masks


def twin_stacks(rng: np.random.Generator, domain: Domain) -> tuple[OverlayStack, OverlayStack, list]:
    mode = str(rng.choice(["move", "copy", "replace"]))
    keyed = OverlayStack(domain, transfer_mode=mode)
    dense = OverlayStack(domain, transfer_mode=mode)
    specs = []
    for _ in range(int(rng.integers(1, 5))):
        if rng.random() < 0.6:
            r, o = rng.choice(KEYS, 2, replace=False)
            rule = str(rng.choice(TRANSFERS)).format(r=r, o=o)
            specs.append(("transfer", rule, str(rng.choice(["move", "copy", "replace"]))))
        else:
            specs.append((str(rng.choice(["permit", "prohibit"])), str(rng.choice(SCALES)), None))
    for kind, rule, own_mode in specs:
        keyed.add(kind, rule, transfer_mode=own_mode)
        twin = rule
        for name in KEYS:
            twin = twin.replace(f"{name}(", f"{name}_dense(")
        dense.add(kind, twin, transfer_mode=own_mode)
    return keyed, dense, specs


@pytest.fixture(params=["as shipped", "every finder"])
def thresholds(request, monkeypatch):
    """As shipped, or with the finders' limits lowered so that small domains use the groups'
    buckets and whole rows too."""
    if request.param == "every finder":
        monkeypatch.setattr(sources_module, "NEAR_LIMIT", 2)
        monkeypatch.setattr(sources_module, "FAR_CLASSES", 1)
    return request.param


@pytest.mark.parametrize("seed", range(60))
def test_keyed_and_dense_relations_give_the_same_distributions_on_every_path(seed, thresholds):
    rng = np.random.default_rng(seed)
    n = int(rng.integers(1, 48))
    domain, keys = random_domain(rng, n)
    keyed, dense, specs = twin_stacks(rng, domain)
    for entry, twin in zip(keyed.entries, dense.entries, strict=True):
        if entry.kind.value == "transfer":
            assert entry.overlay.compiled.factored is not None, specs
            text = str(entry.overlay)
            reads_a_relation = any(f"{name}(a1, a2)" in text or f"{name}(a2, a1)" in text for name in KEYS)
            assert (twin.overlay.compiled.factored is None) == reads_a_relation, specs
    states = random_states(rng, n, 6)
    masks = random_masks(rng, n, 6, keys["small"])
    log_weights = np.where(masks, rng.normal(0, 3, (6, n)), -np.inf)
    for state, mask, lw in zip(states, masks, log_weights, strict=True):
        for entry, twin in zip(keyed.entries, dense.entries, strict=True):
            np.testing.assert_array_equal(
                entry.overlay.compiled.post(state), twin.overlay.compiled.post(state)
            )
        got, want = keyed.apply(state, lw, mask, trace=True), dense.apply(state, lw, mask, trace=True)
        np.testing.assert_array_equal(got.probs, want.probs)
        assert got.active == want.active and got.dropped == want.dropped
        for step, twin_step in zip(got.trace.steps, want.trace.steps, strict=True):
            if step.sources is not None:
                np.testing.assert_array_equal(step.sources, twin_step.sources)
        np.testing.assert_array_equal(keyed.apply(state, lw, mask).probs, dense.apply(state, lw, mask).probs)
        np.testing.assert_array_equal(keyed.apply(state, lw).probs, dense.apply(state, lw).probs)
    # transfers that a mask only calls pairs off keep one plan for every mask: the same, bit for
    # bit, as choosing their sources anew under each mask
    anew = OverlayStack(domain, transfer_mode=keyed.transfer_mode)
    for kind, rule, own_mode in specs:
        anew.add(kind, rule, transfer_mode=own_mode)
    for entry in anew.entries:
        entry.overlay.pairs = None
    for state, mask, lw in zip(states, masks, log_weights, strict=True):
        np.testing.assert_array_equal(keyed.apply(state, lw, mask).probs, anew.apply(state, lw, mask).probs)
    got = keyed.apply_batch(states, log_weights, masks)
    want = dense.apply_batch(states, log_weights, masks)
    np.testing.assert_allclose(got.probs, want.probs, rtol=1e-12, atol=1e-15)
    assert got.dropped == want.dropped and (got.active == want.active).all()
    for b, state in enumerate(states):  # and the batch agrees with one state at a time
        np.testing.assert_allclose(
            got.probs[b], keyed.apply(state, log_weights[b], masks[b]).probs, atol=1e-12
        )


@pytest.mark.parametrize("seed", range(40))
def test_the_sources_under_any_mask_are_the_dense_argmax_over_the_feasible_actions(seed, thresholds):
    """Line 12 directly: the keyed finder and a plain loop over the matrix pick the same source
    and degree for every target, ties to the lowest index, under masks old and new."""
    rng = np.random.default_rng(1000 + seed)
    n = int(rng.integers(1, 40))
    domain, keys = random_domain(rng, n)
    r, o = rng.choice(KEYS, 2, replace=False)
    rule = str(rng.choice(TRANSFERS[:10])).format(r=r, o=o)
    compiled = domain.compile(rule)
    keyed, dense = KeyedSources(compiled.pairs(None)), DenseSources(compiled.post(None))
    matrix = compiled.post(None)
    masks = random_masks(rng, n, 8, keys[r])
    for mask in [np.ones(n, dtype=bool), *masks]:
        want_source, want_best = np.zeros(n, dtype=int), np.zeros(n)
        for i in np.flatnonzero(mask):
            for j in np.flatnonzero(mask):
                if j != i and matrix[i, j] > want_best[i]:
                    want_source[i], want_best[i] = j, matrix[i, j]
        for found in (keyed, dense):
            choice = restricted(found, mask)
            source, best = found.source, found.best
            if choice is not None:
                source, best = np.zeros(n, dtype=int), np.zeros(n)
                source[choice[0]], best[choice[0]] = choice[1], choice[2]
                assert not choice[3] or np.unique(choice[1]).size == choice[1].size
            np.testing.assert_array_equal(best, want_best, err_msg=rule)
            np.testing.assert_array_equal(source, want_source, err_msg=rule)


def test_a_group_the_mask_rules_out_entirely_gives_and_takes_nothing():
    domain = Domain("pairs", ["pick(a, hand)", "pick(a, cart)", "pick(b, hand)", "pick(b, cart)", "wait"])
    domain.add_relation_by_key("same_pick", lambda a: a.args[0] if a.args else str(a))
    domain.add_action_predicate("by_cart", lambda a: a.args[-1:] == ("cart",))
    for mode in ("move", "copy", "replace"):
        stack = OverlayStack(domain, transfer_mode=mode)
        stack.add("transfer", "same_pick(a1, a2) & by_cart(a1)")
        base = np.log(np.array([0.4, 0.1, 0.2, 0.1, 0.2]))
        # pick(a, ·) ruled out entirely: neither gives nor takes; pick(b, cart) draws on pick(b, hand)
        mask = np.array([False, False, True, True, True])
        shaped = stack.apply(None, np.where(mask, base, -np.inf), mask)
        assert shaped.probs[:2].tolist() == [0.0, 0.0]
        # the cart twin can be taken but its source cannot: it has no other source, and keeps its own
        mask = np.array([False, True, True, True, True])
        shaped = stack.apply(None, np.where(mask, base, -np.inf), mask)
        # (and pick(b, cart) draws on pick(b, hand): moved, copied, or in its place)
        total = {"move": 0.6, "copy": 0.7, "replace": 0.5}[mode]
        np.testing.assert_allclose(shaped.probs[1], 0.1 / total, rtol=1e-12)


def test_a_relation_by_key_is_kept_as_groups_and_no_rule_over_it_builds_a_matrix():
    n = 20_000
    domain = Domain("wide", [f"act({i // 2}, {'do' if i % 2 else 'say'})" for i in range(n)])
    domain.add_action_predicate("say", lambda a: a.args[1] == "say")
    relation = domain.add_relation_by_key("alternative", lambda a: a.args[0])
    assert relation.values is None and relation.groups.shape == (n,)
    stack = OverlayStack(domain)
    stack.add("transfer", "alternative(a1, a2) & say(a1)")
    compiled = stack.entries[0].overlay.compiled
    assert compiled.factored is not None and compiled.factored.constant.table.size <= 8
    mask = np.ones(n, dtype=bool)
    mask[1::4] = False  # the 'do' twin of every other pair cannot be taken
    shaped = stack.apply(None, np.where(mask, 0.0, -np.inf), mask)
    # act(0, do) cannot be taken: act(0, say) keeps its own; act(1, say) receives act(1, do)'s
    assert shaped.probs[0] == pytest.approx(1 / (0.75 * n)) and shaped.probs[2] == pytest.approx(
        2 / (0.75 * n)
    )
    assert shaped.probs[1] == 0.0 and shaped.probs[3] == 0.0


@pytest.mark.parametrize("seed", range(12))
def test_a_batch_in_blocks_and_state_by_state_gives_what_one_block_gives(seed, monkeypatch):
    """A batch is shaped in cache-sized blocks (row-major ones state by state, by the plans of
    single decisions): the same distributions, overlays active and dropped rows, wherever the
    blocks fall — conflicts included (a permit of what the mask rules out)."""
    from tmo.overlays import stack as stack_module
    from tmo.policies import OverlayPolicy

    rng = np.random.default_rng(500 + seed)
    n = int(rng.integers(2, 30))
    domain, keys = random_domain(rng, n)
    keyed, _, _ = twin_stacks(rng, domain)
    keyed.add("permit", "s0(s) -> lone(a, a)")  # allows nothing: dropped wherever s0 holds
    policy = OverlayPolicy(keyed, "q_values", temperature=float(rng.choice([1.0, 0.05])))
    rows = 23
    states = random_states(rng, n, rows)
    masks = random_masks(rng, n, rows, keys["small"])
    q = rng.normal(0, 3, (rows, n))
    whole = policy.distributions(states, q, masks)
    assert whole.dropped  # the conflicting permit is left out somewhere
    for entries, order in ((4 * n, None), (3 * n, "C"), (n, "C")):
        monkeypatch.setattr(stack_module, "BLOCK_ENTRIES", entries)
        if order is not None:
            monkeypatch.setattr(stack_module, "batch_order", lambda rows, actions, o=order: o)
        log_weights = np.stack([policy.log_weights(q[b], masks[b]) for b in range(rows)])
        for blocked in (
            policy.distributions(states, q, masks),
            keyed.apply_batch(states, log_weights, masks),
        ):
            np.testing.assert_allclose(blocked.probs, whole.probs, rtol=1e-9, atol=1e-12)
            assert blocked.dropped == whole.dropped
            np.testing.assert_array_equal(blocked.active, whole.active)


def dense_twin(domain: Domain) -> Domain:
    """The same domain with every relation given as its matrix."""
    twin = Domain(f"{domain.name}-dense", domain.actions)
    for name, predicate in domain.predicates.items():
        kind = predicate.kind.value
        if kind == "action":
            twin.add_action_predicate(name, lambda a, v=predicate.values: v[domain.index(a)])
        elif kind == "relation":
            twin.add_relation(name, matrix=predicate.matrix())
        elif kind == "state":
            twin.add_state_predicate(name, predicate.fn)
        else:
            twin.add_state_action_predicate(name, predicate.fn)
    for alias in domain.predicate_names():
        if domain.predicate(alias).name != alias:
            twin.alias(alias, domain.predicate(alias).name)
    return twin


@pytest.mark.parametrize("support", ["copy", "move", "mask", "replace"])
def test_the_kitchen_meals_shape_the_same_by_groups_as_by_the_matrix(support):
    """The paper's support overlay in each form (the printed copy, the text's move, the authors'
    mask — a prohibit of the undesired twins — and replace) over the kitchen's `alternative`, by
    key and as its matrix, along a meal's states and their masks."""
    from tmo.kitchen import KitchenEnv
    from tmo.kitchen.meals import all_meals
    from tmo.kitchen.predicates import kitchen_domain
    from tmo.learning.generation import meal_stack

    keyed_domain = kitchen_domain()
    twin = dense_twin(keyed_domain)
    env = KitchenEnv(goal_conditioned=True)
    rng = np.random.default_rng(3)
    for meal_index in (7, 137, 301):
        meal = all_meals()[meal_index]
        keyed, dense = meal_stack(meal, support, domain=keyed_domain), meal_stack(meal, support, domain=twin)
        anew = meal_stack(meal, support, domain=keyed_domain)  # sources chosen anew under each mask
        for entry in anew.entries:
            entry.overlay.pairs = None
        assert support == "mask" or keyed.entries[2].overlay.pairs is not None
        observation, info = env.reset(seed=meal_index, options={"meal": meal_index})
        states, masks = [], []
        for _ in range(25):
            states.append(observation)
            masks.append(info["action_mask"].astype(bool))
            observation, _, terminated, _, info = env.step(int(rng.choice(np.flatnonzero(masks[-1]))))
            if terminated:
                break
        masks = np.array(masks)
        log_weights = np.where(masks, rng.normal(0, 1, masks.shape), -np.inf)
        for state, mask, lw in zip(states, masks, log_weights, strict=True):
            shaped = keyed.apply(state, lw, mask).probs
            np.testing.assert_array_equal(shaped, dense.apply(state, lw, mask).probs)
            np.testing.assert_array_equal(shaped, anew.apply(state, lw, mask).probs)
        np.testing.assert_array_equal(
            keyed.apply_batch(states, log_weights, masks).probs,
            dense.apply_batch(states, log_weights, masks).probs,
        )
