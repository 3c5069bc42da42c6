"""The `tmo` command."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Annotated, Any

import typer
from rich.console import Console
from rich.markup import escape

app = typer.Typer(help="Transparent Matrix Overlays: if-then rules that reshape a policy at run time.")
bench_app = typer.Typer(help="Benchmarks: measured here, recorded in docs/benchmarks.md.")
app.add_typer(bench_app, name="bench")
console = Console()


@app.command()
def demo(
    seed: Annotated[int, typer.Option(help="seed of the demo's Q-table")] = 0,
    backend: Annotated[str, typer.Option(help="evaluate overlays with: compiled or prolog")] = "compiled",
) -> None:
    """Overlays on a small warehouse policy: add, stack, explain, revoke."""
    from tmo.demo import run_demo

    _check_backend(backend)
    run_demo(console, seed=seed, backend=backend)


@app.command()
def rule(text: Annotated[str, typer.Argument(help="a rule, e.g. 'p(s) -> q(a)'")]) -> None:
    """Parse a rule and print its canonical forms (paper notation and ASCII)."""
    from tmo.errors import RuleSyntaxError
    from tmo.logic import format_rule, parse_overlay_spec

    try:
        kind, parsed = parse_overlay_spec(text)
    except RuleSyntaxError as error:
        console.print(f"[red]{escape(str(error))}[/]", highlight=False)
        raise typer.Exit(2) from None
    prefix = f"{kind}: " if kind else ""
    console.print(prefix + format_rule(parsed), highlight=False)
    console.print(prefix + format_rule(parsed, ascii=True), highlight=False)


@app.command()
def reproduce(
    out: Annotated[
        str, typer.Option(help="directory for the results, figures and report")
    ] = "runs/reproduction",
    quick: Annotated[bool, typer.Option("--quick", help="a reduced protocol, end to end in minutes")] = False,
    workers: Annotated[int | None, typer.Option(help="parallel workers (default: one per core)")] = None,
    backend: Annotated[str, typer.Option(help="evaluate overlays with: compiled or prolog")] = "compiled",
    executor: Annotated[str, typer.Option(help="where the jobs run: local (processes) or ray")] = "local",
    address: Annotated[
        str | None, typer.Option(help="a Ray cluster's address (HOST:6379); default: a local Ray instance")
    ] = None,
    seeds: Annotated[
        str | None,
        typer.Option(
            help="how many seeds (N: the known implementation's 0, 1000, 888888, then 1, 2, …) or which (0,7,42)"
        ),
    ] = None,
) -> None:
    """Fig. 3, Fig. 4, Tables 3–5, the case studies and the imperfect-predicate study (§5)."""
    import dataclasses

    from rich.progress import BarColumn, Progress, TextColumn, TimeElapsedColumn

    from tmo.errors import TmoError
    from tmo.experiments.executors import JobFailed
    from tmo.experiments.executors import executor as make_executor
    from tmo.experiments.reproduce import reproduce as run_reproduction
    from tmo.experiments.settings import Protocol, parse_seeds

    _check_backend(backend)
    protocol = dataclasses.replace(Protocol.quick_protocol() if quick else Protocol.full(), backend=backend)
    try:
        if seeds is not None:
            protocol = dataclasses.replace(protocol, seeds=parse_seeds(seeds))
        runner = make_executor(executor, address, workers)
    except TmoError as error:
        console.print(f"[red]{escape(str(error))}[/]", highlight=False)
        raise typer.Exit(2) from None
    columns = (
        TextColumn("{task.description}"),
        BarColumn(),
        TextColumn("{task.percentage:>3.0f}%"),
        TimeElapsedColumn(),
    )
    try:
        with Progress(*columns, console=console) as progress:
            manifest = run_reproduction(Path(out), protocol, workers, progress, runner)
    except JobFailed as error:
        console.print(f"[red]{escape(str(error))}[/]", highlight=False)
        raise typer.Exit(1) from None
    finally:
        if hasattr(runner, "shutdown"):
            runner.shutdown()
    console.print(f"done in {manifest['seconds']:.0f} s: {escape(out)}/report.md")


@app.command()
def report(
    results: Annotated[str, typer.Argument(help="a directory written by tmo reproduce")],
) -> None:
    """Rebuild the figures and report.md of a reproduction from its raw results."""
    from tmo.experiments.reproduce import render

    folder = Path(results)
    for name in ("fig3.csv", "fig4.csv", "case_studies.json", "manifest.json"):
        if not (folder / name).is_file():
            console.print(f"[red]{escape(str(folder))} is not a reproduction's folder: {name} is missing[/]")
            raise typer.Exit(2)
    render(folder)
    console.print(f"rebuilt {escape(str(folder / 'report.md'))} and the figures")


@app.command()
def train(
    meals: Annotated[int, typer.Option(help="number of training meals")] = 50,
    episodes: Annotated[int, typer.Option(help="training episodes in all (an epoch is one per meal)")] = 500,
    goal: Annotated[bool, typer.Option("--goal/--no-goal", help="the goal in the observation")] = True,
    seed: Annotated[int, typer.Option(help="seed of the meal sample, the network and the person")] = 0,
    out: Annotated[str, typer.Option(help="directory for the model")] = "runs/model",
    config_name: Annotated[
        str, typer.Option("--config", help="ours (a target network) or known (the known implementation's)")
    ] = "ours",
    support_memory: Annotated[
        bool,
        typer.Option("--support-memory", help="observe the last support type accepted (beyond the paper)"),
    ] = False,
    as_json: Annotated[bool, typer.Option("--json", help="print one JSON object")] = False,
) -> None:
    """Train a base DQN with the simulated person on sampled meals; save it to --out."""
    import warnings

    from rich.progress import Progress

    from tmo.kitchen.meals import sample_meals
    from tmo.learning.checkpoint import save
    from tmo.learning.config import DQNConfig
    from tmo.learning.protocol import DivergenceWarning, evaluate, train_base, training_curve

    if config_name not in ("ours", "known"):
        console.print(f"[red]unknown configuration {escape(config_name)!r}; use ours or known[/]")
        raise typer.Exit(2)
    training, _ = sample_meals(seed, meals)
    make = DQNConfig.known_implementation if config_name == "known" else DQNConfig
    config = make(goal_conditioned=goal, seed=seed, support_memory=support_memory)
    with (
        warnings.catch_warnings(record=True) as caught,
        Progress(console=console, transient=True) as progress,
    ):
        warnings.simplefilter("always", DivergenceWarning)
        task = progress.add_task("training", total=episodes)
        model, records = train_base(training, episodes, config, on_episode=lambda _r: progress.advance(task))
    save(model, out, {"training_meals": [m.index for m in training], "episodes": episodes, "seed": seed})
    fit = evaluate(model, training, "base", seed)  # a final greedy pass over the training meals
    result = {
        "model": out,
        "config": config_name,
        "episodes": episodes,
        "training_meals": len(training),
        "max_abs_q": max(r.max_abs_q for r in fit),
        "q_bound": round(config.q_bound, 6),
        "train_corrections_per_meal": sum(r.errors for r in fit) / len(fit),
        "curve": training_curve(records, len(training)),
    }
    if as_json:
        typer.echo(json.dumps(result))
    else:
        console.print(
            f"saved {escape(out)}: {episodes} episodes on {meals} meals; on its own training meals "
            f"{result['train_corrections_per_meal']:.2f} corrections per meal, max |Q| {result['max_abs_q']:.3g}"
        )
    for warning in caught:
        console.print(f"[yellow]warning: {escape(str(warning.message))}[/]")


@app.command()
def evaluate(
    model: Annotated[str, typer.Option(help="directory of a trained model")],
    agent: Annotated[
        str,
        typer.Option(
            help="base; overlay-copy, overlay-move, overlay-mask (= overlay) or overlay-replace; shield or shield-paper"
        ),
    ] = "base",
    meals: Annotated[int, typer.Option(help="number of new test meals")] = 50,
    seed: Annotated[int, typer.Option(help="seed of the test meal sample")] = 0,
    retrain_episodes: Annotated[
        int, typer.Option("--retrain", help="retrain a copy per meal for K episodes (the Fig. 4 protocol)")
    ] = 0,
    as_json: Annotated[bool, typer.Option("--json", help="print one JSON object")] = False,
    backend: Annotated[str, typer.Option(help="evaluate overlays with: compiled or prolog")] = "compiled",
) -> None:
    """Test a model on new meals (none it was trained on): corrections per meal, completion rate."""
    import numpy as np

    from tmo.kitchen.meals import all_meals
    from tmo.learning.checkpoint import CheckpointError, load
    from tmo.learning.protocol import AGENT_NAMES, retrain, summarize
    from tmo.learning.protocol import evaluate as run_evaluation

    if agent not in AGENT_NAMES:
        console.print(f"[red]unknown agent {escape(agent)!r}; the agents are {', '.join(AGENT_NAMES)}[/]")
        raise typer.Exit(2)
    if retrain_episodes < 0:
        console.print(f"[red]--retrain must be 0 or more episodes, got {retrain_episodes}[/]")
        raise typer.Exit(2)
    try:
        dqn, meta = load(model)
    except CheckpointError as error:
        console.print(f"[red]{escape(str(error))}[/]")
        raise typer.Exit(2) from None
    seen = set(meta.get("training_meals", []))
    unseen = [m for m in all_meals() if m.index not in seen]
    order = np.random.default_rng(seed).permutation(len(unseen))[:meals]
    test = [unseen[i] for i in order]
    _check_backend(backend)
    records = run_evaluation(dqn, test, agent, seed, backend)
    stats = summarize([r.errors for r in records])
    result = {
        "agent": agent,
        "meals": len(test),
        "corrections_per_meal": stats,
        "completion_rate": sum(r.completed for r in records) / len(records),
        "wrong": sum(r.wrong for r in records),
        "wrong_support": sum(r.wrong_support for r in records),
        "wrong_moment": sum(r.wrong_moment for r in records),
    }
    if retrain_episodes:
        runs = retrain(dqn, test, agent, retrain_episodes, seed, backend)
        result["retrain_episodes"] = retrain_episodes
        result["retrain_curve"] = [
            float(np.mean([run[k].errors for run in runs])) for k in range(retrain_episodes)
        ]
        result["retrain_first"], result["retrain_last"] = (
            result["retrain_curve"][0],
            result["retrain_curve"][-1],
        )
    if as_json:
        typer.echo(json.dumps(result))
        return
    console.print(
        f"{agent}: {stats['mean']:.2f} corrections per meal (95% interval {stats['low']:.2f}–{stats['high']:.2f}) "
        f"over {len(test)} new meals; {result['completion_rate']:.0%} completed"
    )
    if retrain_episodes:
        console.print(
            f"retrained {retrain_episodes} episodes per meal: {result['retrain_first']:.2f} → "
            f"{result['retrain_last']:.2f} corrections per meal (first → last episode)"
        )


def _check_backend(backend: str) -> None:
    """An unknown backend, or a Prolog one without a working SWI-Prolog: one message, exit 2."""
    if backend not in ("compiled", "prolog"):
        console.print(f"[red]unknown backend {escape(backend)!r}; use compiled or prolog[/]")
        raise typer.Exit(2)
    if backend == "prolog":
        from tmo.logic.prolog.backend import PrologError, engine

        try:
            engine()  # started here, in the main thread, before any work
        except PrologError as error:
            console.print(f"[red]{escape(str(error))}[/]", highlight=False)
            raise typer.Exit(2) from None


DEFAULT_TASK = "tmo.kitchen.task:task"


def _kitchen_default(task: str | None) -> str | None:
    """For the kitchen (the default task) with no model given: the cached default model, trained
    with a progress bar the first time, so that a journal names the model it ran."""
    return str(_default_model()) if task in (None, "tmo.kitchen.task:task", "tmo.kitchen.task") else None


def _default_model() -> Path:
    """The cached default base model, trained (with a progress bar) the first time."""
    from rich.progress import Progress

    from tmo.learning.default_model import EPISODES, cached_default_model, default_model

    cached = cached_default_model()
    if cached is not None:
        return cached
    with Progress(console=console, transient=True) as progress:
        task = progress.add_task("training a base model (once; it is cached)", total=EPISODES)
        return default_model(lambda _record: progress.advance(task))


class _Hearing:
    """`tmo session --listen`: utterances heard, shown with what was heard and how sure, answered."""

    def __init__(self, session: Any, front: Any, voice: Any):
        from tmo.voice import listen

        self.listen, self.session, self.front, self.voice = listen, session, front, voice
        self.recognizer = listen.Recognizer.for_interpreter(session.interpreter)

    def file(self, path: str) -> dict[str, Any]:
        return self._answer(self.listen.hear(self.session, self.recognizer.transcribe_wav(path)))

    def microphone(self) -> None:  # pragma: no cover - needs a sound card
        console.print("listening; say “quit” to stop")
        for samples in self.listen.utterances(self.listen.microphone_frames()):
            heard = self.recognizer.transcribe(samples)
            if heard.text in ("quit", "stop listening", "goodbye"):
                return
            self.spoken(self._answer(self.listen.hear(self.session, heard)))
            if self.session.finished:
                return

    def spoken(self, event: dict[str, Any]) -> None:
        if self.voice is not None:
            self.voice(event)

    def _answer(self, event: dict[str, Any]) -> dict[str, Any]:
        confidence = event.get("heard", {}).get("confidence", 0.0)
        if event.get("understood", {}).get("kind") == "no_speech":
            console.print("[cyan]heard:[/] no speech", highlight=False)
        else:
            console.print(
                f"[cyan]heard:[/] “{escape(event['input'])}” (confidence {confidence:.2f})", highlight=False
            )
        self.front.report(event, console)
        return event


@app.command()
def session(
    model: Annotated[
        str | None, typer.Option(help="a trained model (default: one trained once and cached)")
    ] = None,
    meal: Annotated[
        int | None,
        typer.Option(
            "--preference",
            "--meal",
            help="the simulated person's preference, for a task with one (the kitchen's meal: an id "
            "from `tmo meals`; default 137)",
        ),
    ] = None,
    seed: Annotated[int, typer.Option(help="seed of the environment and the simulated person's choices")] = 0,
    script: Annotated[str | None, typer.Option(help="inputs, one per line (directives, step, run)")] = None,
    out: Annotated[str | None, typer.Option(help="write the transcript (JSON) here")] = None,
    journal: Annotated[
        str | None, typer.Option(help="journal the session here (default for interactive use)")
    ] = None,
    resume: Annotated[str | None, typer.Option(help="resume the session journaled in this file")] = None,
    overlays: Annotated[
        bool, typer.Option("--overlays/--no-overlays", help="apply the directives' overlays")
    ] = True,
    backend: Annotated[str, typer.Option(help="evaluate overlays with: compiled or prolog")] = "compiled",
    task: Annotated[
        str | None,
        typer.Option(
            help="the task, as MODULE:NAME (default: the kitchen, tmo.kitchen.task:task; also tmo.examples.taxi:task)"
        ),
    ] = None,
    speak: Annotated[
        bool, typer.Option("--speak", help="speak every say step and reply (espeak-ng)")
    ] = False,
    speak_to: Annotated[
        str | None, typer.Option(help="write every say step and reply as WAV files into this directory")
    ] = None,
    rules: Annotated[
        str | None,
        typer.Option(
            help="start with the rules of this file (saved with --save-rules or SteeredPolicy.save)"
        ),
    ] = None,
    save_rules: Annotated[
        str | None, typer.Option(help="at the end, save the rules in force to this file")
    ] = None,
    suggest: Annotated[
        bool,
        typer.Option(
            "--suggest/--no-suggest", help="propose rules from the person's corrections, asked in words"
        ),
    ] = True,
    listen: Annotated[
        list[str] | None,
        typer.Option(
            help="hear a WAV file (one utterance; repeat the option for more) or 'mic' (the microphone, "
            "until you say quit); a script line @FILE.wav is heard too (pocketsphinx: the voice extra)"
        ),
    ] = None,
) -> None:
    """The robot works through a meal; steer it with directives, corrections and questions."""
    import datetime

    from tmo.errors import TmoError
    from tmo.session import terminal

    try:
        voice = None
        if speak or speak_to:
            from tmo.voice.speak import Voice

            voice = Voice(Path(speak_to) if speak_to else None)
        lines = terminal.read_script(Path(script)) if script else None  # before anything is journaled
        if resume:
            active = terminal.resume(
                Path(resume),
                lambda notice: console.print(f"[yellow]{escape(notice)}[/]"),
                spec=task or DEFAULT_TASK,
            )
            console.print(f"resumed {escape(resume)}: {len(active.events)} inputs replayed")
        else:
            _check_backend(backend)
            if journal is None and script is None and not listen:
                stamp = datetime.datetime.now().strftime("%Y%m%d-%H%M%S")
                journal = f"runs/sessions/session-{stamp}.jsonl"
            if journal:
                Path(journal).parent.mkdir(parents=True, exist_ok=True)
            journal_path = Path(journal) if journal else None
            model = model or _kitchen_default(task)
            active = terminal.start(
                task or DEFAULT_TASK,
                model,
                seed,
                journal_path,
                backend,
                meal,
                overlays,
                Path(rules) if rules else None,
                suggest,
            )
            if journal:
                console.print(
                    f"journal: {escape(journal)} (resume with: tmo session --resume {escape(journal)}"
                    + (f" --task {escape(task)}" if task else "")
                    + ")"
                )
        recorded = listen or any(line.strip().startswith("@") for line in lines or ())
        hearing = _Hearing(active, terminal, voice) if recorded else None
        if lines is not None:
            terminal.run_script(active, lines, voice, hearing.file if hearing else None)
        for source in listen or ():
            assert hearing is not None
            hearing.microphone() if source == "mic" else hearing.spoken(hearing.file(source))
        if lines is None and not listen:
            terminal.interactive(active, console, voice)
        transcript = active.transcript()
    except (TmoError, OSError) as error:
        console.print(f"[red]{escape(str(error))}[/]", highlight=False)
        raise typer.Exit(2) from None
    if out:
        terminal.save_transcript(transcript, Path(out))
        console.print(f"transcript: {escape(out)}")
    if save_rules:
        console.print(f"rules: {escape(str(active.save_rules(Path(save_rules))))}")


@app.command("console")
def console_command(
    host: Annotated[str, typer.Option(help="address to listen on (loopback by default)")] = "127.0.0.1",
    port: Annotated[int, typer.Option(help="port", min=1, max=65535)] = 8765,
    model: Annotated[
        str | None, typer.Option(help="a trained model (default: one trained once and cached)")
    ] = None,
    meal: Annotated[
        int | None,
        typer.Option(
            "--preference",
            "--meal",
            help="the simulated person's preference, for a task with one (the kitchen's meal; default 137)",
        ),
    ] = None,
    seed: Annotated[int, typer.Option(help="seed of the environment and the simulated person's choices")] = 0,
    backend: Annotated[str, typer.Option(help="evaluate overlays with: compiled or prolog")] = "compiled",
    task: Annotated[
        str | None,
        typer.Option(
            help="the task, as MODULE:NAME (default: the kitchen, tmo.kitchen.task:task; also tmo.examples.taxi:task)"
        ),
    ] = None,
    voice: Annotated[
        bool, typer.Option("--voice", help="a record button and spoken replies (pocketsphinx, espeak-ng)")
    ] = False,
    rules: Annotated[str | None, typer.Option(help="start every session with the rules of this file")] = None,
    suggest: Annotated[
        bool,
        typer.Option(
            "--suggest/--no-suggest", help="propose rules from the person's corrections, asked in words"
        ),
    ] = True,
) -> None:
    """A web console over a session: the policy and its overlays, live; steer it by typing or speaking."""
    import uvicorn

    from tmo.console.app import create_app
    from tmo.console.serving import uvicorn_settings
    from tmo.errors import TmoError
    from tmo.overlays.saved import read_rules
    from tmo.session.session import Session

    _check_backend(backend)
    try:
        if voice:
            from tmo.voice.listen import recognizer_library
            from tmo.voice.speak import espeak

            recognizer_library(), espeak()  # both there, or one line saying which is missing
        from tmo.session import terminal

        rules_path = Path(rules) if rules else None
        first = terminal.start(
            task or DEFAULT_TASK, model or _kitchen_default(task), seed, None, backend, meal, rules=rules_path
        )
        chosen_task, policy = first.task, first.model
        saved = read_rules(rules_path) if rules_path else None

        def new_session() -> Session:
            session = Session(
                chosen_task, policy, seed=seed, backend=backend, preference=meal, suggest=suggest
            )
            if saved is not None:
                session.load_rules(saved)
            return session

        app_ = create_app(
            new_session,
            hosts=(host,),
            voice=voice,
        )
    except (TmoError, OSError, ValueError) as error:
        console.print(f"[red]{escape(str(error))}[/]", highlight=False)
        raise typer.Exit(2) from None
    console.print(f"tmo console on http://{host}:{port}/")
    uvicorn.run(app_, host=host, port=port, log_level="warning", **uvicorn_settings())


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


@bench_app.command("directives")
def bench_directives(
    as_json: Annotated[bool, typer.Option("--json", help="print one JSON object")] = False,
    samples: Annotated[int, typer.Option(help="directives timed")] = 2000,
) -> None:
    """From a directive's text to the first decision shaped by its overlays."""
    from tmo.bench.directives import run

    result = run(samples=samples)
    if as_json:
        typer.echo(json.dumps(result))
        return
    console.print(
        f"[bold]directives[/]: median {result['median_ms']} ms, p90 {result['p90_ms']} ms; labelled set: accuracy "
        f"{result['accuracy']:.1%} of {result['labelled_sentences']}, wrong polarity {result['wrong_polarity']}"
    )
    sets = result["sets"]
    for split in ("dev", "heldout"):
        for task, f in sets[split].items():
            console.print(
                f"  {split:8} {task:12} {f['sentences']:4} sentences: right at once {f['right_at_once']:.1%}, "
                f"asked back {f['asked_back']} ({f['needless_asks']} needless), applied wrong "
                f"{f['applied_wrong']}, proposed wrong {f['proposed_wrong']}"
            )
    console.print(
        f"  reading one sentence: median {sets['reading_median_ms']} ms, p90 {sets['reading_p90_ms']} ms"
    )


@bench_app.command("voice")
def bench_voice(
    as_json: Annotated[bool, typer.Option("--json", help="print one JSON object")] = False,
    split: Annotated[str, typer.Option(help="the labelled split said (dev, probe…, heldout)")] = "heldout",
    voices: Annotated[str, typer.Option(help="all, tuning, test, or voice names joined by commas")] = "all",
    noises: Annotated[
        str, typer.Option(help="conditions joined by commas: clean, white 20, white 10, babble 20, babble 10")
    ] = "clean,white 20,white 10,babble 20,babble 10",
    every: Annotated[int, typer.Option(help="every N-th sentence of the split", min=1)] = 1,
    tasks: Annotated[str, typer.Option(help="the tasks whose sentences are said, joined by commas")] = (
        "kitchen,taxi,mountaincar"
    ),
    show: Annotated[bool, typer.Option("--show", help="keep every sentence's row (not for heldout)")] = False,
    directives_only: Annotated[
        bool, typer.Option("--directives-only", help="leave out speech not meant for the robot")
    ] = False,
) -> None:
    """Speech in: espeak-ng's voices say a labelled split, clean and in noise; both recognizers
    hear it; the reader reads it; each voice × noise is scored, and speech not meant for the robot."""
    from tmo.bench.voice import run
    from tmo.errors import TmoError

    try:
        result = run(
            split,
            voices,
            tuple(n.strip() for n in noises.split(",") if n.strip()),
            every,
            tuple(t.strip() for t in tasks.split(",") if t.strip()),
            show=show,
            not_meant=not directives_only,
        )
    except TmoError as error:
        console.print(f"[red]{escape(str(error))}[/]", highlight=False)
        raise typer.Exit(2) from None
    if as_json:
        typer.echo(json.dumps(result))
        return
    tuning = sorted(v["name"] for v in result["voices"] if v["tuning"])
    console.print(
        f"[bold]voice[/] ({result['split']}, {result['sentences']} sentences; "
        f"voices tuned on: {', '.join(tuning) or 'none of these'})",
        highlight=False,
    )
    for c in result["cells"]:
        console.print(
            f"  {c['voice']:<10} {c['noise']:<10} WER {c['word_error_rate']:.1%} "
            f"(median {c['median_word_error_rate']:.1%}), intended {c['intended']} ({c['intended_rate']:.0%}), "
            f"asked back {c['asked_back']} ({c['asked_both_ways']} heard both ways round), "
            f"applied wrong {c['applied_wrong']}, proposed wrong {c['proposed_wrong']}, not caught {c['not_caught']}",
            highlight=False,
        )
    meant = result.get("not_meant_for_the_robot", {"prose": [], "recorded": []})
    for p in meant["prose"] + meant["recorded"]:
        console.print(
            f"  not meant for the robot, {p.get('voice', 'recorded')} ({p['task']}): {p['utterances']} utterances, "
            f"applied {p['applied']}, asked {p['asked']}, answered {p['answered']}, not caught {p['not_caught']}",
            highlight=False,
        )


@bench_app.command("train")
def bench_train(
    as_json: Annotated[bool, typer.Option("--json", help="print one JSON object")] = False,
    episodes: Annotated[int, typer.Option(help="training episodes (the Fig. 4 protocol: 500)")] = 500,
) -> None:
    """Train one base model with the Fig. 4 protocol (50 meals, 500 episodes): time and updates/s."""
    from tmo.bench.train import run

    result = run(episodes=episodes)
    if as_json:
        typer.echo(json.dumps(result))
        return
    console.print(
        f"[bold]train[/]: {result['episodes']} episodes in {result['seconds']} s; "
        f"{result['updates_per_second']:,} updates/s, {result['steps_per_second']:,} steps/s"
    )


@bench_app.command("exact")
def bench_exact(
    as_json: Annotated[bool, typer.Option("--json", help="print one JSON object")] = False,
    cases: Annotated[
        int, typer.Option(help="random cases (each a domain, a stack and 1–4 states)", min=1)
    ] = 20_000,
    first_seed: Annotated[int, typer.Option(help="the first case's seed", min=0)] = 0,
) -> None:
    """OverlayStack's single and batch paths against Algorithm 1 in arbitrary precision."""
    from tmo.bench.exact import run

    result = run(cases=cases, first_seed=first_seed)
    if as_json:
        typer.echo(json.dumps(result))
    else:
        console.print(
            f"{result['cases']} cases from seed {first_seed}: {result['mismatches']} mismatches; largest "
            f"deviation {result['max_deviation']:.2g} (tolerance {result['tolerance']:g})"
        )
        for example in result["examples"]:
            console.print(f"  seed {example['seed']}: {escape('; '.join(example['problems']))}")
    if result["mismatches"]:
        raise typer.Exit(1)


@bench_app.command("overlays")
def bench_overlays(
    as_json: Annotated[bool, typer.Option("--json", help="print one JSON object")] = False,
    decisions: Annotated[int, typer.Option(help="single decisions timed")] = 20_000,
    batch: Annotated[int, typer.Option(help="states in the batched run")] = 10_000,
    backend: Annotated[str, typer.Option(help="rule evaluation backend")] = "compiled",
) -> None:
    """One decision with four active overlays on ~100 actions, against a bare masked softmax."""
    from tmo.bench.overlays import run

    _check_backend(backend)
    if backend == "prolog":  # a query per precondition: fewer samples give the same medians
        decisions, batch = min(decisions, 2000), min(batch, 1000)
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


@bench_app.command("scale")
def bench_scale(
    as_json: Annotated[bool, typer.Option("--json", help="print one JSON object")] = False,
    runs: Annotated[int, typer.Option(help="runs of every cell; medians are reported", min=1)] = 3,
    plot: Annotated[str | None, typer.Option(help="write the plot to this PNG file")] = None,
) -> None:
    """A decision's cost against the floor: 10–10,000 actions × 1–64 overlays, recurring and new masks."""
    from tmo.bench.scale import plot as draw
    from tmo.bench.scale import run, table

    result = run(runs=runs)
    if plot:
        draw(result, plot)
    typer.echo(json.dumps(result) if as_json else table(result))


if __name__ == "__main__":
    app()
