"""The reproduction's protocol, full (§5.1) and quick (the same steps, smaller)."""

from __future__ import annotations

from dataclasses import asdict, dataclass


@dataclass(frozen=True)
class Protocol:
    # The known implementation's three seeds, and two more: its figures' intervals and tests are
    # over trainings, one per seed and configuration, and three per configuration give wide ones.
    seeds: tuple[int, ...] = (0, 1000, 888888, 1, 2)
    families: tuple[bool, ...] = (True, False)  # goal in the observation, or not
    training_sizes: tuple[int, ...] = (10, 25, 50)  # Fig. 3
    epochs: int = 50  # Fig. 3: passes over the training meals
    test_meals: int = 50  # new meals, never trained on
    fig4_meals: int = 50
    fig4_episodes: int = 500
    retrain_episodes: int = 10
    retrain_meals: int = 50
    noise_levels: tuple[float, ...] = (1.0, 0.95, 0.9, 0.8, 0.7)  # beyond the paper: predicate accuracy p
    thresholds: tuple[float, ...] = (0.0, 0.5)  # τ
    noise_meals: int = 50
    # Each difference from the known implementation, and from the paper, measured alone
    # (tmo.experiments.ablations), in the Fig. 4 setting, the goal family; retrained on the first
    # 20 new meals.
    ablations: tuple[str, ...] = (
        "ours",
        "one hidden layer",
        "no target network",
        "ε = 0",
        "retraining lr × 0.9",
        "corrections from one ordering",
        "no correction replay",
        "known implementation",
        "support memory",
        "last bits perturbed",
    )
    ablation_retrain_meals: int = 20
    # Fig. 3 again with the known implementation's budget: 500 episodes at every size.
    budget_sizes: tuple[int, ...] = (25, 50)
    budget_episodes: int = 500
    # A longer budget than the paper's, until the curve is flat: the Fig. 3 trainings of these
    # sizes go on, ε at its final value, and are tested again at each of these epochs (in all).
    long_sizes: tuple[int, ...] = (50,)
    long_epochs: tuple[int, ...] = (100, 150)
    # The case studies on every meal their sentences allow (None), or on the first few of them.
    case_meals: int | None = None
    quick: bool = False
    backend: str = "compiled"  # how overlays are evaluated: "compiled" or "prolog"

    @classmethod
    def full(cls) -> Protocol:
        return cls()

    @classmethod
    def quick_protocol(cls) -> Protocol:
        return cls(
            seeds=(0,),
            training_sizes=(10,),
            epochs=10,
            test_meals=10,
            fig4_meals=10,
            fig4_episodes=100,
            retrain_episodes=3,
            retrain_meals=5,
            noise_levels=(1.0, 0.8),
            noise_meals=5,
            ablations=("ours", "known implementation"),
            ablation_retrain_meals=3,
            budget_sizes=(10,),
            budget_episodes=50,
            long_sizes=(),
            case_meals=2,
            quick=True,
        )

    def __post_init__(self) -> None:
        if list(self.long_epochs) != sorted(set(self.long_epochs)) or any(
            e <= self.epochs for e in self.long_epochs
        ):
            raise ValueError(
                f"long_epochs must rise and exceed the {self.epochs} epochs of Fig. 3, got {self.long_epochs}"
            )

    def to_dict(self) -> dict:
        return asdict(self)


KNOWN_SEEDS = (0, 1000, 888888)  # the known implementation's


def parse_seeds(text: str) -> tuple[int, ...]:
    """`--seeds`: a count N (the known implementation's three first, then 1, 2, 3, …) or a list
    "0,7,42" of distinct seeds."""
    from tmo.errors import TmoError

    parts = [p.strip() for p in str(text).split(",") if p.strip()]
    if not parts or not all(p.isascii() and p.isdigit() for p in parts):
        raise TmoError(f"--seeds takes a count (5) or a list of seeds (0,7,42), got {text!r}")
    numbers = [int(p[:12]) for p in parts]
    if len(numbers) == 1 and "," not in str(text):
        count = numbers[0]
        if not 1 <= count <= 1000:
            raise TmoError(f"--seeds {count}: a count from 1 to 1000")
        extra = (n for n in range(1, count + len(KNOWN_SEEDS) + 1) if n not in KNOWN_SEEDS)
        return (KNOWN_SEEDS + tuple(extra))[:count]
    if len(set(numbers)) != len(numbers):
        raise TmoError(f"--seeds {text}: a seed is listed twice")
    return tuple(numbers)
