"""docs/tasks.md, run exactly as printed: every Python block, in order, in one scope (as a reader
would paste them), in a directory of its own."""

import re
from pathlib import Path

DOC = Path(__file__).parent.parent / "docs" / "tasks.md"


def test_every_example_of_the_tasks_doc_runs_as_printed(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    blocks = re.findall(r"```python\n(.*?)```", DOC.read_text(encoding="utf-8"), re.S)
    assert len(blocks) == 4
    scope: dict = {}
    for block in blocks:
        exec(compile(block, str(DOC), "exec"), scope)  # our own documentation, run as printed
    assert {step["action"] for step in scope["steps"]} == {"push_right"}
    session = scope["session"]
    assert [r["says"] for r in session.rules()] == [
        "I never push left when leaning right",
        "I never move into the right half",
    ]
    assert len(scope["stack"]) == 1 and scope["callback"].history
    assert 0 < scope["callback"].history[-1]["changed_share"] <= 1
    assert (tmp_path / "cartpole-rules.json").is_file()
