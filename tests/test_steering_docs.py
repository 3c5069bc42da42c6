"""The SB3 example of docs/steering.md, run exactly as it is printed there."""

import re
from pathlib import Path

DOC = Path(__file__).parent.parent / "docs" / "steering.md"


def test_the_stable_baselines3_example_runs_as_printed():
    text = DOC.read_text(encoding="utf-8")
    section = text[text.index("## stable-baselines3") :]
    code = re.search(r"```python\n(.*?)```", section, re.S).group(1)
    assert 12 <= len(code.strip().splitlines()) <= 16  # "a 15-line example"
    scope: dict = {}
    exec(compile(code, str(DOC), "exec"), scope)  # our own documentation, run as printed
    assert scope["steered"].stack is scope["stack"] and len(scope["stack"]) == 2
    assert int(scope["action"]) != 1  # north, prohibited
    assert isinstance(scope["mean_reward"], float)
