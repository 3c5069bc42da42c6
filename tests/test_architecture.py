"""The one session, console and reader for every task: they import no task and name nothing of the
kitchen; every task (the kitchen too) is read by the same reader and run by the same session."""

import ast
import subprocess
import sys
from pathlib import Path

import pytest

SRC = Path(__file__).resolve().parent.parent / "src" / "tmo"
GENERAL = ("session", "console", "language")
# The kitchen's own words: its items, dishes, meals, predicates and modules. Any of them in the
# general packages (code, comments or docstrings) means a kitchen fact crept into them.
KITCHEN_WORDS = (
    "kitchen", "oatmeal", "porridge", "cereal", "pastry", "pastries", "muffin", "meal", "dish",
    "milk", "dairy", "banana", "blueberr", "strawberr", "peanut", "measuringcup", "microwave",
    "stove", "shelf", "completed_dish", "making_", "uses_", "breakfast",
)  # fmt: skip
TASKS = ("tmo.kitchen", "tmo.examples", "tmo.experiments", "tmo.learning")


def general_files():
    return sorted(
        p for package in GENERAL for p in (SRC / package).rglob("*") if p.suffix in (".py", ".lark")
    )


@pytest.mark.parametrize("path", general_files(), ids=lambda p: str(p.relative_to(SRC)))
def test_the_general_packages_name_nothing_of_the_kitchen(path):
    text = path.read_text(encoding="utf-8").lower()
    found = sorted({word for word in KITCHEN_WORDS if word in text})
    assert not found, f"{path.relative_to(SRC)} names {found}"


@pytest.mark.parametrize("path", [p for p in general_files() if p.suffix == ".py"], ids=lambda p: p.name)
def test_the_general_packages_import_no_task(path):
    tree = ast.parse(path.read_text(encoding="utf-8"))
    imported = [n.module for n in ast.walk(tree) if isinstance(n, ast.ImportFrom) and n.module] + [
        a.name for n in ast.walk(tree) if isinstance(n, ast.Import) for a in n.names
    ]
    assert not [m for m in imported if m.startswith(TASKS)], f"{path.name} imports {imported}"


def test_loading_the_session_and_console_loads_no_task():
    code = (
        "import sys, tmo.session.session, tmo.session.terminal, tmo.console.app, tmo.language.reader;"
        f"print(sorted(m for m in sys.modules if m.startswith({TASKS!r})))"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout
    assert out.strip() == "[]"


def test_every_task_runs_in_the_one_session_with_the_one_reader():
    from tmo.language.reader import Reader
    from tmo.session.session import Session
    from tmo.tasks import load_task

    for spec in ("tmo.examples.taxi:task", "tmo.examples.mountaincar:task"):
        task = load_task(spec)
        session = Session(task, task.load_policy(None), seed=1)
        assert isinstance(session.interpreter, Reader)
        assert session.handle("step")["actions"], spec
    kitchen = load_task("tmo.kitchen.task:task")
    assert not hasattr(kitchen, "own_session") and kitchen.person is not None
