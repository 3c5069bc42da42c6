"""`tmo session --task MODULE:NAME`: the terminal front end of a TaskSession, scripted, journaled and
resumed like the kitchen's (tmo.session.terminal)."""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path
from typing import Any

from rich.console import Console
from rich.markup import escape
from rich.table import Table

from tmo.session.engine import SessionError
from tmo.session.journal import Journal
from tmo.session.task_session import TaskSession
from tmo.session.terminal import check_seed_and_backend, converse, header_field
from tmo.tasks import Task, load_task

HELP = (
    "Type a rule (“don't go north”), a question (“why did you do that?”, “what are the rules?”), "
    "“forget the last rule”, or: step (or just Enter), run, run N, help, quit."
)


def start(
    spec: str, model: str | None, seed: int, journal_path: Path | None, backend: str = "compiled"
) -> TaskSession:
    task = load_task(spec)
    policy = _policy(task, model)
    journal = None
    if journal_path is not None:
        header = {"task": spec, "model": model, "seed": seed, "backend": backend}
        journal = Journal(journal_path, header)
    return TaskSession(task, policy, seed=seed, journal=journal, backend=backend)


def resume(journal_path: Path, notify: Callable[[str], None] | None = None) -> TaskSession:
    journal, contents = Journal.reopen(journal_path)
    header = contents.header
    settings = {
        "task": header_field(journal_path, header, "task", str),
        "seed": header_field(journal_path, header, "seed", int),
        "backend": header_field(journal_path, header, "backend", str),
    }
    model = header.get("model")  # None: the task's default policy
    if model is not None:
        header_field(journal_path, header, "model", str)
    check_seed_and_backend(journal_path, settings)
    task = load_task(settings["task"])
    session = TaskSession(task, _policy(task, model), seed=settings["seed"], backend=settings["backend"])
    for text, confidence in zip(contents.inputs, contents.confidences, strict=True):
        session.handle(text, confidence)
    session.journal = journal
    if contents.dropped is not None and notify is not None:
        notify(f"the journal's last line was cut off mid-write and is dropped: {contents.dropped[:60]!r}")
    return session


def _policy(task: Task, model: str | None):
    try:
        return task.load_policy(model)
    except (OSError, ValueError) as error:
        raise SessionError(f"cannot load the {task.name} policy: {error}") from None


def interactive(
    session: TaskSession, console: Console, on_event: Callable[[dict[str, Any]], None] | None = None
) -> None:
    console.print(f"[bold]Task:[/] {escape(session.task.name)}")
    converse(session, console, HELP, report, show, on_event)
    console.print(f"[bold]Done:[/] {session.steps} steps, reward {session.total_reward:g}")


def report(event: dict[str, Any], console: Console) -> None:
    for action in event.get("actions", []):
        console.print(
            f"  step {action['step']}: [bold]{escape(action['robot_says'])}[/]  reward {action['reward']:g}"
        )
        if action["changed_by_overlays"]:
            console.print(
                f"      [dim]my policy wanted to {escape(action['base_action'])}; the rules changed it[/]"
            )
    if event.get("reply"):
        console.print(f"[magenta]robot:[/] {escape(event['reply'])}")


def show(session: TaskSession, console: Console) -> None:
    if session.finished:
        return
    for line in session.describe_state():
        console.print(f"  {escape(line)}", highlight=False)
    table = Table(title="next decision", title_justify="left")
    for column, justify in (("action", "left"), ("my policy", "right"), ("with the rules", "right")):
        table.add_column(column, justify=justify)
    for row in session.candidates():
        table.add_row(escape(row["said"]), f"{row['base']:.2f}", f"{row['shaped']:.2f}")
    console.print(table)
    for rule in session.rules():
        console.print(
            f"  [cyan]{rule['number']}.[/] {escape(rule['says'])}  [dim]{escape(' | '.join(rule['rules']))}[/]"
        )
