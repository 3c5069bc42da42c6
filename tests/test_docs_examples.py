"""Every Python example of the docs runs as printed (docs/tasks.md has a test of its own, with
assertions; docs/steering.md's SB3 example too): each doc's blocks in order, in one scope, in a
directory of their own."""

import re
from pathlib import Path

import pytest

from garden import garden_domain

ROOT = Path(__file__).parent.parent
DOCS = ["README.md", "docs/kitchen.md", "docs/overlays.md", "docs/prolog.md", "docs/steering.md"]


def blocks(doc: str, language: str = "python") -> list[str]:
    return re.findall(rf"```{language}\n(.*?)```", (ROOT / doc).read_text(encoding="utf-8"), re.S)


@pytest.mark.parametrize("doc", DOCS)
def test_the_examples_of_a_doc_run_as_printed(doc, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    scope: dict = {}
    if doc == "docs/prolog.md":  # the doc's own rules file, over the domain it names
        pytest.importorskip("pyswip")
        (tmp_path / "rules.pl").write_text(blocks(doc, "prolog")[0], encoding="utf-8")
        scope["domain"] = garden_domain()
    found = blocks(doc)
    assert found, f"{doc} has no Python example"
    for block in found:
        exec(compile(block, doc, "exec"), scope)  # our own documentation, run as printed
    if doc == "docs/overlays.md":
        assert scope["domain"].actions[scope["action"]].functor == "wait"
    if doc == "docs/prolog.md":
        assert len(scope["stack"]) == 1
