"""`tmo demo`: overlays on a small policy, outside the kitchen — add, stack, explain, revoke."""

from __future__ import annotations

import numpy as np
from rich.console import Console
from rich.table import Table

from tmo.examples.warehouse import WarehouseQTable, warehouse_domain, warehouse_state
from tmo.overlays import OverlayStack
from tmo.policies import OverlayPolicy

DIRECTIVES = (
    ("prohibit", "hazardous(a)", "never touch anything hazardous"),
    ("permit", "battery_low(s) -> charging(a) | moving(a)", "when the battery is low, only move or charge"),
    ("transfer", "human_nearby(s) -> same_but_how(a1, a2) & by_cart(a1)", "near people, use the cart"),
)


def run_demo(console: Console, seed: int = 0, top: int = 5, backend: str = "compiled") -> dict[str, object]:
    """Print the demonstration; return what it showed, for tests."""
    domain = warehouse_domain()
    table = WarehouseQTable(domain, seed)
    stack = OverlayStack(domain, backend=backend)
    policy = OverlayPolicy(stack, "q_values")
    state = warehouse_state(battery_low=False, human_nearby=True)
    q = table.q_values(state)
    console.print(
        f"[bold]tmo demo[/] — {domain.n_actions} warehouse actions, a fixed Q-table, state: human nearby"
    )

    def show(title: str) -> list[str]:
        shaped = policy.distribution(state, q, trace=True)
        order = np.argsort(-shaped.probs, kind="stable")[:top]
        grid = Table(title=title, show_lines=False)
        grid.add_column("action")
        grid.add_column("base π", justify="right")
        grid.add_column("with overlays π̂", justify="right")
        for i in order:
            grid.add_row(str(domain.actions[i]), f"{shaped.base_probs[i]:.3f}", f"{shaped.probs[i]:.3f}")
        console.print(grid)
        return [str(domain.actions[i]) for i in order]

    shown = {"base": show("the base policy")}
    ids = []
    for kind, rule, meaning in DIRECTIVES:
        ids.append(stack.add(kind, rule))
        console.print(
            f"\n[green]+ overlay {ids[-1]}[/] ({meaning}): [cyan]{kind}: {stack.get(ids[-1]).overlay.rule}[/]"
        )
        shown[f"after {ids[-1]}"] = show(f"after overlay {ids[-1]}")

    state = warehouse_state(battery_low=True, human_nearby=True)
    q = table.q_values(state)
    console.print("\n[yellow]the battery runs low[/]: the permit's precondition now holds")
    shown["battery low"] = show("battery low, human nearby")
    shaped = policy.distribution(state, q, trace=True)
    console.print("\n[bold]what each overlay did in this state[/]")
    for step in shaped.trace.steps:
        if not step.active:
            console.print(f"  [{step.overlay_id}] {step.overlay}: inactive (l_pre = {step.l_pre:g})")
            continue
        changed = step.changed()
        console.print(f"  [{step.overlay_id}] {step.overlay}: re-weighted {len(changed)} actions")

    removed = stack.remove(ids[0])
    console.print(f"\n[red]- overlay {removed.id}[/] revoked: {removed.overlay}")
    shown["after revoke"] = show("after revoking the prohibit (battery still low)")
    stack.clear()
    restored = policy.distribution(state, q)
    exact = bool(np.array_equal(restored.probs, restored.base_probs))
    console.print(f"\nall overlays revoked: the base distribution is restored exactly: {exact}")
    shown["restored_exactly"] = exact
    return shown
