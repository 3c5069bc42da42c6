"""`tmo session`: the terminal front end of a Session, and its scripted and resumed forms."""

from __future__ import annotations

import hashlib
import json
import sys
from collections.abc import Iterable
from pathlib import Path
from typing import Any

from rich.console import Console
from rich.markup import escape
from rich.table import Table

from tmo.kitchen.lexicon import action_phrase
from tmo.kitchen.meals import Meal, all_meals
from tmo.learning.checkpoint import WEIGHTS, load
from tmo.session.engine import NAMES, Session, SessionError
from tmo.session.journal import Journal, JournalError

HELP = (
    "Type a directive (“don't use anything with dairy”), a correction (“you add the milk to the pan”), "
    "a question (“why not the milk?”), or: step (or just Enter), run, run N, help, quit."
)


def model_digest(directory: Path) -> str:
    return hashlib.sha256((directory / WEIGHTS).read_bytes()).hexdigest()


def start(
    model_dir: Path,
    meal: Meal,
    seed: int,
    journal_path: Path | None,
    use_overlays: bool = True,
    backend: str = "compiled",
) -> Session:
    model, _ = load(model_dir)
    journal = None
    if journal_path is not None:
        header = {
            "model": str(model_dir.resolve()),
            "model_sha256": model_digest(model_dir),
            "meal": meal.index,
            "seed": seed,
            "overlays_on": use_overlays,
            "backend": backend,
        }
        journal = Journal(journal_path, header)
    return Session(model, meal, seed=seed, journal=journal, use_overlays=use_overlays, backend=backend)


def resume(journal_path: Path) -> Session:
    """Rebuild the session from its journal's header and replay every input recorded."""
    journal, header, inputs = Journal.reopen(journal_path)
    model_dir = Path(header["model"])
    try:
        model, _ = load(model_dir)
    except Exception as error:
        raise SessionError(
            f"cannot resume {journal_path}: its model {model_dir} cannot be loaded ({error})"
        ) from None
    if model_digest(model_dir) != header.get("model_sha256"):
        raise SessionError(f"cannot resume {journal_path}: the model at {model_dir} has changed since")
    session = Session(
        model,
        all_meals()[int(header["meal"])],
        seed=int(header["seed"]),
        use_overlays=header.get("overlays_on", True),
    )
    for text in inputs:
        session.handle(text)
    session.journal = journal
    return session


def run_script(session: Session, lines: Iterable[str]) -> dict[str, Any]:
    for raw in lines:
        line = raw.strip()
        if line and not line.startswith("#"):
            session.handle(line)
    return session.transcript()


def interactive(session: Session, console: Console) -> None:
    console.print(f"[bold]Meal:[/] {session.meal}  (the person's preference, which the robot does not know)")
    console.print(HELP)
    show(session, console)
    while not session.finished:
        try:
            line = console.input("[bold cyan]you>[/] ") if sys.stdin.isatty() else sys.stdin.readline()
        except (EOFError, KeyboardInterrupt):
            break
        if not sys.stdin.isatty() and line == "":
            break
        line = line.strip() or "step"
        if line.lower() in ("quit", "exit", "bye"):
            break
        if line.lower() in ("help", "?"):
            console.print(HELP)
            continue
        event = session.handle(line)
        report(event, console)
        show(session, console)
    t = session.transcript()
    console.print(f"[bold]Done:[/] {t['steps']} steps, errors {t['errors']}, meal complete: {t['completed']}")


def report(event: dict[str, Any], console: Console) -> None:
    for action in event.get("actions", []):
        mark = "[green]✓[/]" if action["judgement"] == "correct" else "[red]✗[/]"
        forced = " (your correction)" if action["forced"] else ""
        console.print(
            f"  {mark} step {action['step']}: [bold]{action['robot_says']}[/]{forced}  [dim]{action['action']}[/]"
        )
        if action["changed_by_overlays"]:
            console.print(
                f"      [dim]my policy wanted to {action_phrase(action['base_action'])}; the rules changed it[/]"
            )
        if action["correction"]:
            console.print(f"      [yellow]the person corrects: {action_phrase(action['correction'])}[/]")
    if event.get("reply"):
        console.print(f"[magenta]robot:[/] {escape(event['reply'])}")  # it may quote the person's words


def show(session: Session, console: Console) -> None:
    if session.finished:
        return
    title = "next decision"
    if session.env.pending is not None:
        title = f"next decision — first the correction: {action_phrase(NAMES[session.env.pending])}"
    table = Table(title=title, title_justify="left")
    table.add_column("action")
    table.add_column("my policy", justify="right")
    table.add_column("with the rules", justify="right")
    for row in session.candidates():
        table.add_row(row["said"], f"{row['base']:.2f}", f"{row['shaped']:.2f}")
    console.print(table)
    if session.groups:
        for rule in session.rules():
            console.print(
                f"  [cyan]{rule['number']}.[/] {escape(rule['says'])}  [dim]{escape(' | '.join(rule['rules']))}[/]"
            )
    else:
        console.print("  [dim]no rules[/]")


def save_transcript(transcript: dict[str, Any], path: Path) -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(json.dumps(transcript, indent=2, ensure_ascii=False))


__all__ = ["JournalError", "SessionError", "interactive", "resume", "run_script", "save_transcript", "start"]
