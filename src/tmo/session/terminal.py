"""`tmo session`: the terminal front end of a Session, and its scripted and resumed forms."""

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


def resume(journal_path: Path, notify: Callable[[str], None] | None = None) -> Session:
    """Rebuild the session from its journal's header and replay every input recorded. `notify`
    hears what resuming had to repair (a cut-off last line dropped)."""
    journal, contents = Journal.reopen(journal_path)
    settings = _header_settings(journal_path, contents.header)
    model_dir = Path(settings["model"])
    try:
        model, _ = load(model_dir)
    except Exception as error:
        raise SessionError(
            f"cannot resume {journal_path}: its model {model_dir} cannot be loaded ({error})"
        ) from None
    if model_digest(model_dir) != settings["model_sha256"]:
        raise SessionError(f"cannot resume {journal_path}: the model at {model_dir} has changed since")
    session = Session(
        model,
        all_meals()[settings["meal"]],
        seed=settings["seed"],
        use_overlays=settings["overlays_on"],
        backend=settings["backend"],
    )
    for text, confidence in zip(contents.inputs, contents.confidences, strict=True):
        session.handle(text, confidence)
    session.journal = journal
    if contents.dropped is not None and notify is not None:
        notify(
            f"the journal's last line was cut off mid-write and is dropped: {contents.dropped[:60]!r}"
            + ("…" if len(contents.dropped) > 60 else "")
        )
    return session


def _header_settings(path: Path, header: dict[str, Any]) -> dict[str, Any]:
    """The header's settings, each checked: a journal edited by hand or by another version must
    fail here, naming the field, not somewhere in the replay."""
    meals = len(all_meals())
    settings = {
        "model": header_field(path, header, "model", str),
        "model_sha256": header_field(path, header, "model_sha256", str),
        "meal": header_field(path, header, "meal", int),
        "seed": header_field(path, header, "seed", int),
        "overlays_on": header_field(path, header, "overlays_on", bool, True),
        "backend": header_field(path, header, "backend", str, "compiled"),
    }
    if not 0 <= settings["meal"] < meals:
        raise JournalError(
            f"{path}: the header's meal {settings['meal']} is not one of the meals 0 to {meals - 1}"
        )
    check_seed_and_backend(path, settings)
    return settings


def header_field(path: Path, header: dict[str, Any], name: str, kind: type, default: Any = None) -> Any:
    """A header field of the given type (a bool is not an int here), or an error naming it."""
    value = header.get(name, default)
    if value is None or isinstance(value, bool) != (kind is bool) or not isinstance(value, kind):
        raise JournalError(f"{path}: the header's {name!r} is {value!r}; expected {_kind_name(kind)}")
    return value


def check_seed_and_backend(path: Path, settings: dict[str, Any]) -> None:
    if settings["seed"] < 0:
        raise JournalError(f"{path}: the header's seed {settings['seed']} is negative")
    if settings["backend"] not in ("compiled", "prolog"):
        raise JournalError(f"{path}: the header's backend {settings['backend']!r} is not compiled or prolog")


def _kind_name(kind: type | tuple[type, ...]) -> str:
    return {str: "text", int: "a whole number", bool: "true or false"}.get(kind, str(kind))


def run_script(
    session: Any,
    lines: Iterable[str],
    on_event: Callable[[dict[str, Any]], None] | None = None,
    hear: Callable[[str], dict[str, Any]] | None = None,
) -> dict[str, Any]:
    """Every line of a script (blank lines and # comments skipped) handled by any session (the
    kitchen's or a TaskSession); `on_event` hears each event (tmo.voice.speak.Voice speaks it).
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
    console.print(f"[bold]Meal:[/] {session.meal}  (the person's preference, which the robot does not know)")
    converse(session, console, HELP, report, show, on_event)
    t = session.transcript()
    console.print(f"[bold]Done:[/] {t['steps']} steps, errors {t['errors']}, meal complete: {t['completed']}")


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
