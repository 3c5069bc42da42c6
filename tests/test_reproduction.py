"""The reproduction: the quick protocol end to end, determinism, and the pieces it is made of."""

import json

from typer.testing import CliRunner

from tmo.cli import app
from tmo.experiments.case_studies import CASE_STUDIES
from tmo.experiments.imperfect import noisy_kitchen
from tmo.experiments.reproduce import reproduce
from tmo.experiments.settings import Protocol
from tmo.kitchen.meals import all_meals

TINY = Protocol(
    seeds=(0,),
    training_sizes=(3,),
    epochs=2,
    test_meals=2,
    fig4_meals=3,
    fig4_episodes=6,
    retrain_episodes=2,
    retrain_meals=2,
    noise_levels=(1.0, 0.8),
    noise_meals=2,
    quick=True,
)


def test_the_same_seed_reproduces_the_same_numbers(tmp_path):
    outputs = []
    for run in ("one", "two"):
        reproduce(tmp_path / run, TINY, workers=1)
        outputs.append(
            {
                name: (tmp_path / run / name).read_text()
                for name in ("fig3.csv", "fig4.csv", "imperfect.csv", "case_studies.json")
            }
        )
    assert outputs[0] == outputs[1]
    fig3 = outputs[0]["fig3.csv"].splitlines()
    assert fig3[0].startswith("experiment,seed,family,training_meals,agent,meal,errors")
    assert len(fig3) == 1 + 2 * 3 * 2  # families × agents × test meals


def test_the_quick_protocol_runs_end_to_end(tmp_path):
    out = tmp_path / "quick"
    result = CliRunner().invoke(app, ["reproduce", "--quick", "--out", str(out)])
    assert result.exit_code == 0, result.output
    for name in (
        "fig3.png",
        "fig4.png",
        "case_a.png",
        "case_b.png",
        "case_c.png",
        "imperfect.png",
        "report.md",
        "manifest.json",
    ):
        assert (out / name).stat().st_size > 0, name
    report = (out / "report.md").read_text()
    for section in (
        "## Fig. 3",
        "**Table 3**",
        "**Table 5**",
        "## The case studies",
        "imperfect predicates",
        "**(1)",
        "**(4)",
    ):
        assert section in report
    assert "quick protocol" in report
    manifest = json.loads((out / "manifest.json").read_text())
    assert manifest["protocol"]["quick"] and manifest["seconds"] < 180
    cases = json.loads((out / "case_studies.json").read_text())
    assert [c["case"] for c in cases] == ["a", "b", "c"]
    for case in cases:
        assert case["paper"]["overlay"] <= case["paper"]["base"]
        assert {"errors", "wrong", "wrong_support", "steps", "rules"} <= set(case["overlay"])
        assert case["overlay"]["transcript"]["events"][0]["input"] == case["directives"][0]["text"]


def test_case_studies_are_the_papers_sentences_on_meals_their_text_implies():
    a, b, c = CASE_STUDIES
    assert [t for _, t in a.directives] == [
        "Let's make the pastry first, and then let's make the oatmeal",
        "let's make something fruity!",
        "don't use anything with dairy.",
        "You make the rest of the oatmeal",
    ]
    assert a.meal.main == "fruity" and a.meal.liquid == "water" and not a.meal.main_first
    assert (
        b.meal.main == "cereal"
        and not b.meal.main_first
        and "forget the last rule" in [t for _, t in b.directives]
    )
    assert c.meal.main == "cereal" and c.meal.main_first and c.meal.side in ("roll", "jellypastry")
    assert (a.paper, b.paper["base"], c.paper["overlay"]) == (
        {"base": 14, "base_wrong": 6, "base_wrong_support": 8, "overlay": 2},
        6,
        0,
    )
    script = a.script(12)
    assert script[0] == a.directives[0][1] and script.count("step") == 12


def test_noisy_predicates_are_exact_at_p_1_and_misread_below():
    import numpy as np

    exact = noisy_kitchen(1.0, np.random.default_rng(0))
    assert exact.compile("dairy(a)").post(None).sum() == 8
    noisy = noisy_kitchen(0.8, np.random.default_rng(0)).compile("dairy(a)").post(None)
    assert set(np.round(np.unique(noisy), 6)) <= {0.2, 0.8}
    assert noisy.shape == (79,)
    state = np.zeros(83)
    readings = {
        round(
            noisy_kitchen(0.7, np.random.default_rng(s)).compile("no_completed_dish(s) -> do(a)").pre(state),
            9,
        )
        for s in range(30)
    }
    assert readings == {0.7, 0.3}
    assert len(all_meals()) == 520
