"""The `tmo` command."""

from __future__ import annotations

import json
from typing import Annotated

import typer
from rich.console import Console

app = typer.Typer(help="Transparent Matrix Overlays: if-then rules that reshape a policy at run time.")
bench_app = typer.Typer(help="Benchmarks: measured here, recorded in docs/benchmarks.md.")
app.add_typer(bench_app, name="bench")
console = Console()


@app.command()
def demo(seed: Annotated[int, typer.Option(help="seed of the demo's Q-table")] = 0) -> None:
    """Overlays on a small warehouse policy: add, stack, explain, revoke."""
    from tmo.demo import run_demo

    run_demo(console, seed=seed)


@app.command()
def rule(text: Annotated[str, typer.Argument(help="a rule, e.g. 'p(s) -> q(a)'")]) -> None:
    """Parse a rule and print its canonical forms (paper notation and ASCII)."""
    from tmo.errors import RuleSyntaxError
    from tmo.logic import format_rule, parse_overlay_spec

    try:
        kind, parsed = parse_overlay_spec(text)
    except RuleSyntaxError as error:
        console.print(f"[red]{error}[/]", highlight=False)
        raise typer.Exit(2) from None
    prefix = f"{kind}: " if kind else ""
    console.print(prefix + format_rule(parsed), highlight=False)
    console.print(prefix + format_rule(parsed, ascii=True), highlight=False)


@app.command()
def meals(
    count: Annotated[bool, typer.Option("--count", help="print only how many there are")] = False,
) -> None:
    """List every meal preference of the kitchen task (with its id, steps and orderings)."""
    from tmo.kitchen.meals import all_meals, meal_plan

    catalogue = all_meals()
    if count:
        typer.echo(len(catalogue))
        return
    from rich.table import Table

    table = Table(title=f"{len(catalogue)} meal preferences")
    for column in ("id", "meal", "steps", "orderings"):
        table.add_column(column, justify="right" if column != "meal" else "left")
    for meal in catalogue:
        htn = meal_plan(meal).htn
        table.add_row(str(meal.index), str(meal), str(len(htn)), str(htn.count_orderings()))
    console.print(table)


@bench_app.command("env")
def bench_env(
    as_json: Annotated[bool, typer.Option("--json", help="print one JSON object")] = False,
    steps: Annotated[int, typer.Option(help="environment steps timed")] = 100_000,
) -> None:
    """Kitchen environment steps per second, the simulated person judging every one."""
    from tmo.bench.env import run

    result = run(steps=steps)
    if as_json:
        typer.echo(json.dumps(result))
        return
    console.print(
        f"[bold]tmo/Kitchen-v0[/]: {result['steps_per_second']:,} steps/s ({result['steps']:,} steps)"
    )


@bench_app.command("overlays")
def bench_overlays(
    as_json: Annotated[bool, typer.Option("--json", help="print one JSON object")] = False,
    decisions: Annotated[int, typer.Option(help="single decisions timed")] = 20_000,
    batch: Annotated[int, typer.Option(help="states in the batched run")] = 10_000,
    backend: Annotated[str, typer.Option(help="rule evaluation backend")] = "compiled",
) -> None:
    """One decision with four active overlays on ~100 actions, against a bare masked softmax."""
    from tmo.bench.overlays import run

    if backend != "compiled":
        console.print(f"[red]unknown backend {backend!r}; available: compiled[/]")
        raise typer.Exit(2)
    result = run(decisions=decisions, batch=batch, backend=backend)
    if as_json:
        typer.echo(json.dumps(result))
        return
    console.print(
        f"[bold]overlays[/] on {result['actions']} actions, {len(result['overlays'])} active overlays"
    )
    console.print(
        f"  one decision: median {result['median_us_per_decision']} µs (p90 {result['p90_us_per_decision']})"
    )
    console.print(f"  floor (mask + softmax): median {result['floor_median_us']} µs")
    console.print(f"  ratio to floor: {result['ratio_to_floor']}×")
    console.print(
        f"  batched: {result['states_per_second_batched']:,} states/s ({result['batch_size']:,} at once)"
    )


if __name__ == "__main__":
    app()
