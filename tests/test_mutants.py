"""scripts/mutants.py stays runnable: every planted bug's snippet is still in the source, once."""

import importlib.util
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent


def test_every_mutant_still_applies_and_the_list_covers_every_layer():
    spec = importlib.util.spec_from_file_location("mutants", ROOT / "scripts" / "mutants.py")
    mutants = importlib.util.module_from_spec(spec)
    sys.modules["mutants"] = mutants  # dataclasses look their module up there
    spec.loader.exec_module(mutants)
    for mutant in mutants.MUTANTS:
        source = (ROOT / mutant.path).read_text(encoding="utf-8")
        assert source.count(mutant.old) == 1, mutant.name
        assert all((ROOT / t.split("::")[0]).is_file() for t in mutant.tests), mutant.name
    assert len(mutants.MUTANTS) >= 15
    assert {m.layer for m in mutants.MUTANTS} == {
        "core",
        "kitchen",
        "learning",
        "language",
        "session",
        "policies",
        "experiments",
    }
