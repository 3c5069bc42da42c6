"""`tmo session`: the terminal front end of the session, for any task, scripted, journaled and
resumed.

A journal's header says how to rebuild the session: the task's name, the model (and its digest),
the seed, the backend, whether overlays are on, the simulated person's preference. Resuming
never imports or calls anything the journal names: the task comes from the command line (or
the default), and a journal written for another task is refused, naming both.
"""

from __future__ import annotations

import hashlib
import json
import sys
from collections.abc import Callable, Iterable
from pathlib import Path
from typing import Any

from rich.console import Console
from rich.markup import escape
from rich.table import Table

from tmo.session.journal import Journal, JournalError
from tmo.session.session import Session, SessionError
from tmo.tasks import Task, TaskError, load_task

HELP = (
    "Type a rule, a correction or a question ({examples}), “why did you do that?”, “what are the "
    "rules?”, “forget the last rule”, or: step (or just Enter), run, run N, help, quit."
)
BACKENDS = ("compiled", "prolog")


def model_digest(path: Path) -> str:
    """A digest of a model: its file's bytes, or every file of its directory, by name."""
    digest = hashlib.sha256()
    files = [path] if path.is_file() else sorted(p for p in path.rglob("*") if p.is_file())
    for file in files:
        digest.update(str(file.relative_to(path) if file != path else file.name).encode())
        digest.update(file.read_bytes())
    return digest.hexdigest()


def start(
    spec: str,
    model: str | None,
    seed: int,
    journal_path: Path | None,
    backend: str = "compiled",
    preference: int | None = None,
    use_overlays: bool = True,
    rules: Path | None = None,
    suggest: bool = False,
) -> Session:
    """A new session of the task `spec` (MODULE:NAME), journaled to `journal_path` if given,
    with the rules of the file `rules` (tmo.overlays.saved) in force from the start."""
    from tmo.overlays.saved import RulesFileError, read_rules

    task = _task(spec)
    policy = _policy(task, model)
    session = Session(
        task,
        policy,
        seed=seed,
        backend=backend,
        use_overlays=use_overlays,
        preference=preference,
        suggest=suggest,
    )
    saved = None
    if rules is not None:
        try:
            saved = read_rules(rules)
            session.load_rules(saved, "saved rules")
        except RulesFileError as error:
            raise SessionError(str(error)) from None
    if journal_path is not None:
        header = {
            "task": task.name,
            "model": str(Path(model).resolve()) if model else None,
            "model_sha256": model_digest(Path(model)) if model else None,
            "seed": seed,
            "backend": backend,
            "overlays_on": use_overlays,
            "preference": session.preference,
            "suggest": suggest,
        }
        if saved is not None:  # the rules themselves, not their file: it may change or go
            header["rules"] = saved
        session.journal = Journal(journal_path, header)
    return session


def resume(journal_path: Path, notify: Callable[[str], None] | None = None, *, spec: str) -> Session:
    """Rebuild the session of task `spec` (MODULE:NAME) from its journal's header and
    replay every input recorded. `notify` hears what resuming had to repair (a cut-off last line
    dropped)."""
    journal, contents = Journal.reopen(journal_path)
    task = _task(spec)
    settings = _header_settings(journal_path, contents.header, task, spec)
    model = settings["model"]
    policy = _policy(task, model)
    if model is not None and model_digest(Path(model)) != settings["model_sha256"]:
        raise SessionError(f"cannot resume {journal_path}: the model at {model} has changed since")
    try:
        session = Session(
            task,
            policy,
            seed=settings["seed"],
            backend=settings["backend"],
            use_overlays=settings["overlays_on"],
            preference=settings["preference"],
            suggest=settings["suggest"],
        )
    except SessionError as error:
        raise JournalError(f"{journal_path}: {error}") from None
    if "rules" in contents.header:
        from tmo.overlays.saved import RulesFileError, checked_rules

        try:
            saved = checked_rules(contents.header["rules"], f"{journal_path}'s header")
            session.load_rules(saved, "saved rules")
        except RulesFileError as error:
            raise JournalError(f"{journal_path}: the header's rules: {error}") from None
    for text, confidence, opposite in zip(
        contents.inputs, contents.confidences, contents.opposites, strict=True
    ):
        session.handle(text, confidence, opposite)
    session.journal = journal
    if contents.dropped is not None and notify is not None:
        notify(
            f"the journal's last line was cut off mid-write and is dropped: {contents.dropped[:60]!r}"
            + ("…" if len(contents.dropped) > 60 else "")
        )
    return session


def _task(spec: str) -> Task:
    try:
        return load_task(spec)
    except TaskError as error:
        raise SessionError(str(error)) from None


def _policy(task: Task, model: str | None):
    try:
        return task.load_policy(model)
    except (OSError, ValueError) as error:
        where = f" from {model}" if model else ""
        raise SessionError(f"cannot load the {task.name} policy{where}: {error}") from None


def _header_settings(path: Path, header: dict[str, Any], task: Task, spec: str) -> dict[str, Any]:
    """The header's settings, each checked: a journal edited by hand, by another version or for
    another task must fail here, naming the field, not somewhere in the replay. The header's
    task is compared as text, never imported."""
    named = header.get("task")
    if not isinstance(named, str):
        raise JournalError(f"{path}: the header's 'task' is {named!r}; expected the task's name")
    if named not in (task.name, spec):
        raise JournalError(
            f"{path} is a journal of the task {named!r}, not of {task.name!r} ({spec}); resume it with "
            f"--task naming its task"
        )
    settings = {
        "model": _optional(path, header, "model", str),
        "model_sha256": _optional(path, header, "model_sha256", str),
        "seed": header_field(path, header, "seed", int),
        "backend": header_field(path, header, "backend", str, "compiled"),
        "overlays_on": header_field(path, header, "overlays_on", bool, True),
        "preference": _optional(path, header, "preference", int),
        "suggest": header_field(path, header, "suggest", bool, False),
    }
    if (settings["model"] is None) != (settings["model_sha256"] is None):
        raise JournalError(
            f"{path}: the header names a model without its digest, or a digest without a model"
        )
    if settings["seed"] < 0:
        raise JournalError(f"{path}: the header's seed {settings['seed']} is negative")
    if settings["backend"] not in BACKENDS:
        raise JournalError(f"{path}: the header's backend {settings['backend']!r} is not compiled or prolog")
    return settings


def header_field(path: Path, header: dict[str, Any], name: str, kind: type, default: Any = None) -> Any:
    """A header field of the given type (a bool is not an int here), or an error naming it."""
    value = header.get(name, default)
    if value is None or isinstance(value, bool) != (kind is bool) or not isinstance(value, kind):
        raise JournalError(f"{path}: the header's {name!r} is {value!r}; expected {_kind_name(kind)}")
    return value


def _optional(path: Path, header: dict[str, Any], name: str, kind: type) -> Any:
    return None if header.get(name) is None else header_field(path, header, name, kind)


def _kind_name(kind: type | tuple[type, ...]) -> str:
    return {str: "text", int: "a whole number", bool: "true or false"}.get(kind, str(kind))


def run_script(
    session: Any,
    lines: Iterable[str],
    on_event: Callable[[dict[str, Any]], None] | None = None,
    hear: Callable[[str], dict[str, Any]] | None = None,
) -> dict[str, Any]:
    """Every line of a script (blank lines and # comments skipped) handled by the session;
    `on_event` hears each event (tmo.voice.speak.Voice speaks it).
    A line "@FILE.wav" is an utterance, heard by `hear` (tmo session --listen)."""
    for raw in lines:
        line = raw.strip()
        if line and not line.startswith("#"):
            if line.startswith("@"):
                if hear is None:
                    raise SessionError(f"the script line {line!r} is a recording; hearing it needs --listen")
                event = hear(line[1:].strip())
            else:
                event = session.handle(line)
            if on_event is not None:
                on_event(event)
    return session.transcript()


def interactive(
    session: Session, console: Console, on_event: Callable[[dict[str, Any]], None] | None = None
) -> None:
    console.print(f"[bold]{escape(session.shown()['title'])}[/]")
    examples = "; ".join(f"“{e}”" for e in session.lexicon.examples[:3])
    converse(session, console, HELP.format(examples=examples), report, show, on_event)
    t = session.transcript()
    done = f"[bold]Done:[/] {t['steps']} steps, reward {t['reward']:g}"
    if "errors" in t:
        done += f", errors {t['errors']}, complete: {t['completed']}"
    console.print(done)


def converse(
    session: Any,
    console: Console,
    help_text: str,
    report_event: Callable[[dict[str, Any], Console], None],
    show_state: Callable[[Any, Console], None],
    on_event: Callable[[dict[str, Any]], None] | None = None,
) -> None:
    """The terminal loop of any session: read a line (Enter is "step"), answer it, show the state,
    until the episode ends, the input ends, or the person says quit."""
    console.print(help_text)
    show_state(session, console)
    while not session.finished:
        try:
            line = _read_line(console)
        except (EOFError, KeyboardInterrupt):
            break
        if line is None:
            console.print("[yellow]That line is not UTF-8 text; please type it again.[/]")
            continue
        line = line.strip() or "step"
        if line.lower() in ("quit", "exit", "bye"):
            break
        if line.lower() in ("help", "?"):
            console.print(help_text)
            continue
        event = session.handle(line)
        report_event(event, console)
        if on_event is not None:
            on_event(event)
        show_state(session, console)


def _read_line(console: Console) -> str | None:
    """The next line typed, None if it was not UTF-8 text; EOFError at the end of input."""
    if sys.stdin.isatty():
        try:
            return console.input("[bold cyan]you>[/] ")
        except UnicodeDecodeError:
            return None
    raw = sys.stdin.buffer.readline()
    if raw == b"":
        raise EOFError
    try:
        return raw.decode("utf-8")
    except UnicodeDecodeError:
        return None


def read_script(path: Path) -> list[str]:
    """A script's lines; an error naming the file and line when it is not UTF-8 text."""
    data = path.read_bytes()
    try:
        return data.decode("utf-8").splitlines()
    except UnicodeDecodeError as error:
        line = data[: error.start].count(b"\n") + 1
        raise SessionError(f"{path}, line {line}: not UTF-8 text") from None


def report(event: dict[str, Any], console: Console) -> None:
    for action in event.get("actions", []):
        judged = action.get("judgement")
        mark = "" if judged is None else ("[green]✓[/] " if judged == "correct" else "[red]✗[/] ")
        forced = " (your correction)" if action["forced"] else ""
        reward = f"  reward {action['reward']:g}" if judged is None else ""
        console.print(
            f"  {mark}step {action['step']}: [bold]{escape(action['robot_says'])}[/]{forced}{reward}"
            f"  [dim]{escape(action['action'])}[/]"
        )
        if action["changed_by_overlays"]:
            console.print(
                f"      [dim]my policy wanted {escape(action['base_action'])}; the rules changed it[/]"
            )
        if action.get("correction"):
            console.print(f"      [yellow]the person corrects: {escape(action['correction'])}[/]")
    if event.get("reply"):
        console.print(f"[magenta]robot:[/] {escape(event['reply'])}")  # it may quote the person's words


def show(session: Session, console: Console) -> None:
    if session.finished:
        return
    shown = session.shown()
    if session.person is None:
        for line in shown["lines"]:
            console.print(f"  {escape(line)}", highlight=False)
    title = "next decision" + (f" — {shown['status']}" if shown["status"] else "")
    table = Table(title=escape(title), title_justify="left")
    for column, justify in (("action", "left"), ("my policy", "right"), ("with the rules", "right")):
        table.add_column(column, justify=justify)
    for row in session.candidates():
        table.add_row(escape(row["said"]), f"{row['base']:.2f}", f"{row['shaped']:.2f}")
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


__all__ = [
    "JournalError",
    "SessionError",
    "interactive",
    "read_script",
    "resume",
    "run_script",
    "save_transcript",
    "start",
]
