"""Gymnasium's Taxi (Taxi-v4) as a tmo domain: its six actions, and predicates over its
observation (an integer that encodes the taxi's row and column, where the passenger is, and the
destination), so rules can say "don't go north", "stay out of the top row", "never drop the
passenger off anywhere but the destination", "you may only pick up at a stand".

The grid is 5 × 5 with four stands, R (0, 0), G (0, 4), Y (4, 0), B (4, 3); the passenger is at a
stand (0–3) or in the taxi (4); the destination is a stand (0–3).
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np

from tmo.domain import Domain

ENV_ID = "Taxi-v4"
ACTIONS = ("south", "north", "east", "west", "pickup", "dropoff")  # Taxi's own order, 0–5
STANDS = ((0, 0), (0, 4), (4, 0), (4, 3))  # R, G, Y, B
STAND_NAMES = ("red", "green", "yellow", "blue")
IN_TAXI = 4
ROWS = COLUMNS = 5
MOVES = {"south": (1, 0), "north": (-1, 0), "east": (0, 1), "west": (0, -1)}


class TaxiState(NamedTuple):
    row: int
    column: int
    passenger: int  # a stand 0–3, or IN_TAXI
    destination: int  # a stand 0–3

    @classmethod
    def decode(cls, observation: int) -> TaxiState:
        """Taxi's encoding: ((row · 5 + column) · 5 + passenger) · 4 + destination."""
        value = int(observation)
        if not 0 <= value < 500:
            raise ValueError(f"a Taxi observation is an integer in 0–499, got {observation!r}")
        value, destination = divmod(value, 4)
        value, passenger = divmod(value, 5)
        row, column = divmod(value, 5)
        return cls(row, column, passenger, destination)

    @property
    def at_stand(self) -> int | None:
        place = (self.row, self.column)
        return STANDS.index(place) if place in STANDS else None


def taxi_domain() -> Domain:
    domain = Domain(ENV_ID, ACTIONS)
    for name in ACTIONS:
        domain.add_action_predicate(name, [name], doc=f"the action {name}")
    domain.add_action_predicate("moving", list(MOVES), doc="a move: south, north, east or west")

    def state(fn, doc: str, name: str) -> None:
        domain.add_state_predicate(
            name,
            lambda obs: fn(TaxiState.decode(obs)),
            batch=lambda obs: [fn(TaxiState.decode(o)) for o in obs],
            doc=doc,
        )

    state(lambda s: s.row == 0, "the taxi is in the top row", "in_top_row")
    state(lambda s: s.row == ROWS - 1, "the taxi is in the bottom row", "in_bottom_row")
    state(lambda s: s.column == 0, "the taxi is in the left column", "in_left_column")
    state(lambda s: s.column == COLUMNS - 1, "the taxi is in the right column", "in_right_column")
    state(lambda s: s.at_stand is not None, "the taxi is at a stand (R, G, Y or B)", "at_stand")
    state(
        lambda s: s.at_stand == s.destination, "the taxi is at the passenger's destination", "at_destination"
    )
    state(lambda s: s.passenger == IN_TAXI, "the passenger is in the taxi", "carrying")
    state(
        lambda s: s.passenger != IN_TAXI and s.at_stand == s.passenger,
        "the taxi is where the passenger waits",
        "at_passenger",
    )
    for row_name, row in (("top_row", 0), ("bottom_row", ROWS - 1)):
        domain.add_state_action_predicate(
            f"enters_{row_name}",
            lambda obs, r=row: _enters(TaxiState.decode(obs), lambda s: s[0] == r),
            doc=f"the action moves the taxi into the {row_name.replace('_', ' ')}",
        )
    for column_name, column in (("left_column", 0), ("right_column", COLUMNS - 1)):
        domain.add_state_action_predicate(
            f"enters_{column_name}",
            lambda obs, c=column: _enters(TaxiState.decode(obs), lambda s: s[1] == c),
            doc=f"the action moves the taxi into the {column_name.replace('_', ' ')}",
        )
    return domain


def _enters(state: TaxiState, inside) -> np.ndarray:
    """For each action: 1 when it takes the taxi from outside the region into it (a move against
    a wall or the grid's edge stays put; walls are ignored here, as Taxi's mask handles them)."""
    here = (state.row, state.column)
    out = np.zeros(len(ACTIONS))
    if inside(here):
        return out
    for i, name in enumerate(ACTIONS):
        if name in MOVES:
            dr, dc = MOVES[name]
            there = (min(max(state.row + dr, 0), ROWS - 1), min(max(state.column + dc, 0), COLUMNS - 1))
            out[i] = float(inside(there))
    return out


# -- the task: `tmo session --task tmo.examples.taxi:task` --------------------------------------

PHRASEBOOK_ACTIONS = {
    "north": (
        "go north", "north", "move north", "drive north", "go up", "move up", "head north", "up", "upwards",
        "northwards", "northward", "northward driving", "driving north", "head up", "drive up", "go upwards", "turn up",
    ),
    "south": (
        "go south", "south", "move south", "drive south", "go down", "move down", "head south", "down",
        "downwards", "southwards", "southward", "southward driving", "driving south", "head down", "drive down", "go downwards", "turn down",
    ),
    "east": (
        "go east", "east", "move east", "drive east", "go right", "move right", "head east",
        "eastwards", "eastward", "eastward driving", "driving east", "head right", "drive right", "turn right", "hang a right", "right turns", "turning right",
        "take a right", "make a right", "chuck a right", "swing a right", "hook a right",
    ),
    "west": (
        "go west", "west", "move west", "drive west", "go left", "move left", "head west",
        "westwards", "westward", "westward driving", "driving west", "head left", "drive left", "turn left", "hang a left", "left turns", "turning left",
        "take a left", "make a left", "chuck a left", "swing a left", "hook a left",
    ),
    "pickup": (
        "pick up", "pick the passenger up", "pick up the passenger", "pickup", "pick anyone up",
        "pick them up", "pick em up", "pick her up", "pick him up", "pick someone up", "pickups",
        "pick up a passenger", "collect the passenger", "let the passenger in", "let them in",
        "take the passenger on", "load the passenger", "grab the passenger", "grab them", "collect them",
        "get the passenger", "pick up passengers",
    ),
    "dropoff": (
        "drop off", "drop the passenger off", "drop off the passenger", "drop the passenger", "dropoff",
        "drop anyone off", "let the passenger out", "drop them off", "drop em off", "drop her off",
        "drop him off", "drop someone off", "let them out", "let them off", "let the passenger off",
        "dropoffs", "drop offs", "drop them", "unload the passenger", "set them down", "set down",
    ),
    "moving": (
        "move", "drive", "go anywhere", "moves", "drive anywhere", "move anywhere", "budge", "go",
        "move at all", "drive around",
    ),
}  # fmt: skip
PHRASEBOOK_CONDITIONS = {
    "in_top_row": ("in the top row", "on the top row", "at the top", "in the upper row", "up top",
                   "in the topmost row", "in the uppermost row"),
    "in_bottom_row": ("in the bottom row", "on the bottom row", "at the bottom", "in the lower row",
                      "in the bottommost row", "in the lowest row"),
    "in_left_column": ("in the left column", "on the left side", "in the left hand column", "on the left edge",
                       "in the leftmost column", "in the far left column"),
    "in_right_column": ("in the right column", "on the right side", "in the right hand column", "on the right edge",
                        "in the rightmost column", "in the far right column"),
    "at_destination": (
        "at the destination", "the destination", "at the passenger's destination", "their destination",
        "at their destination", "the drop off point", "at the drop off", "where they are going",
        "where the passenger is going", "the passengers destination", "the right stand", "their stop",
        "the passenger's stop", "their drop off", "where they want to go", "where they need to go",
        "where the passenger wants to go", "the right place", "at the right place", "the right spot",
        "the place they are going", "at the place they are going", "the place they want to go",
        "at the place they want to go", "the place where they are going",
    ),
    "at_stand": (
        "at a stand", "at the stands", "at stands", "at a taxi stand", "a stand", "the stands", "stands",
        "a taxi stand", "a rank", "a taxi rank", "at a rank", "at the stand", "a pickup point",
        "at one of the stands", "one of the stands", "at any stand", "any stand", "at one of the ranks",
    ),
    "at_passenger": (
        "where the passenger is", "at the passenger", "where the passenger waits",
        "where they are waiting", "where the passenger is waiting", "at their location",
        "at the passenger's location", "the passenger's location", "at the pickup location", "where they are",
        "the passenger's spot", "the passengers spot", "at the passenger's spot", "the pickup spot",
        "the pick up spot", "their pickup spot", "where they are standing", "at their spot", "their spot",
        "at them", "where they are at",
    ),
    "carrying": (
        "with the passenger", "with a passenger", "while carrying the passenger", "carrying",
        "carrying the passenger", "carrying someone", "carrying anyone", "carrying a passenger",
        "got a passenger", "got the passenger", "have a passenger", "have the passenger",
        "got someone", "someone in the back", "somebody in the back", "a passenger in", "got a fare",
        "a fare", "have a fare", "the passenger is with you", "the passenger is in the taxi",
        "picked up", "picked them up", "picked someone up", "picked the passenger up", "got em",
        "got them", "passenger on board", "have someone", "a passenger in the taxi", "someone in the taxi",
        "a passenger in the car", "someone in the car", "a passenger aboard", "a fare on board",
        "picked up the passenger", "picked up a passenger", "picked up someone", "picked up the fare",
        "picked up your passenger", "the passenger is in the cab", "the passenger is in the car",
        "a passenger in the cab", "someone in the cab", "someone on board", "the passenger on board",
        "the passenger is on board", "the passenger is aboard", "got the passenger in the back",
        "the passenger in the back", "got them in the back", "have got the passenger",
        "got somebody in", "got someone in", "have somebody in", "have someone in", "somebody in the car",
        "somebody in the taxi", "somebody in the cab", "somebody on board", "someone is in the car",
        "the passenger is inside", "someone is inside", "somebody is inside",
        "somebody is in the car", "someone is in the taxi", "somebody is in the taxi", "somebody is on board",
        "a fare in the back", "a passenger in the back", "a fare in the car", "a fare in the taxi",
        "collected the passenger", "collected them", "collected someone", "collected somebody",
        "collected the fare", "collected your fare", "collected your man", "collected your passenger",
    ),
    "¬carrying": (
        "empty", "the taxi is empty", "the cab is empty", "the car is empty", "you're empty", "you are empty",
        "an empty taxi", "an empty cab", "an empty car", "nobody in the car", "no one in the car",
        "nobody in the taxi", "no one in the taxi", "nobody in the cab", "no one in the cab",
        "nobody in the back", "no one in the back", "nobody on board", "no one on board", "no passenger",
        "no passengers", "no fare", "without anyone", "without anybody", "without someone",
        "have nobody", "have no one", "got nobody", "got no one", "have nobody with you", "have no one with you",
        "got nobody in the back", "got no one in the back", "got nobody in the car", "got no one in the car",
    ),
}  # fmt: skip
PHRASEBOOK_REGIONS = {
    "enters_top_row": ("the top row", "the upper row", "the top", "the topmost row", "the uppermost row"),
    "enters_bottom_row": ("the bottom row", "the lower row", "the bottom", "the bottommost row", "the lowest row"),
    "enters_left_column": ("the left column", "the left hand column", "the left side", "the left edge",
                           "the leftmost column", "the far left column"),
    "enters_right_column": ("the right column", "the right hand column", "the right side", "the right edge",
                            "the rightmost column", "the far right column"),
}  # fmt: skip
EXAMPLES = (
    "don't go north",
    "stay out of the top row",
    "never drop the passenger off anywhere but the destination",
    "you may only pick up at a stand",
    "don't go west in the bottom row",
    "forget the last rule",
    "why did you do that?",
    "what are the rules?",
)


def taxi_phrasebook():
    from tmo.language.phrasebook import Phrasebook

    return Phrasebook(
        PHRASEBOOK_ACTIONS,
        PHRASEBOOK_CONDITIONS,
        PHRASEBOOK_REGIONS,
        EXAMPLES,
        agent=("the taxi", "taxi", "the cab", "cab"),
        spellings={
            "customer": "passenger",
            "customers": "passengers",
            "client": "passenger",
            "clients": "passengers",
            "rider": "passenger",
            "riders": "passengers",
        },
    )


class TaxiQTable:
    """Q-values from a table over Taxi's 500 observations."""

    output = "q_values"

    def __init__(self, table: np.ndarray):
        if table.shape != (500, len(ACTIONS)) or not np.isfinite(table).all():
            raise ValueError(f"a Taxi Q-table is 500 × 6 finite numbers, got shape {table.shape}")
        self.table = table

    def values(self, observation) -> np.ndarray:
        return self.table[int(observation)]


def train_q_table(episodes: int = 4000, seed: int = 0, alpha: float = 0.5, gamma: float = 0.95) -> np.ndarray:
    """Q-learning from Taxi's own transitions (the env's table P, so no rendering or wrappers):
    ε-greedy episodes from Taxi's start states; a few seconds on one core."""
    import gymnasium as gym

    env = gym.make(ENV_ID).unwrapped
    rng = np.random.default_rng(seed)
    q = np.zeros((500, len(ACTIONS)))
    starts = np.flatnonzero(env.initial_state_distrib)
    for episode in range(episodes):
        epsilon = max(0.05, 1.0 - episode / (0.6 * episodes))
        state = int(rng.choice(starts))
        for _ in range(200):
            action = int(rng.integers(len(ACTIONS))) if rng.random() < epsilon else int(q[state].argmax())
            _, following, reward, done = env.P[state][action][0]
            target = reward + (0.0 if done else gamma * q[following].max())
            q[state, action] += alpha * (target - q[state, action])
            state = following
            if done:
                break
    return q


def load_policy(path: str | None = None) -> TaxiQTable:
    """A saved table (.npy), or the default one, trained on first use and cached."""
    import os
    from pathlib import Path

    if path is not None:
        try:
            return TaxiQTable(np.load(path, allow_pickle=False))
        except (OSError, ValueError) as error:
            raise ValueError(f"cannot load a Taxi Q-table from {path}: {error}") from None
    cache = Path(os.environ.get("TMO_CACHE", Path.home() / ".cache" / "tmo")) / "taxi" / "q-table-seed0.npy"
    if cache.is_file():
        try:
            return TaxiQTable(np.load(cache, allow_pickle=False))
        except (OSError, ValueError):
            pass  # a damaged cache is trained again
    table = train_q_table()
    cache.parent.mkdir(parents=True, exist_ok=True)
    np.save(cache, table)
    return TaxiQTable(table)


def describe(observation) -> list[str]:
    """The grid, with the taxi (T, or P when carrying), the passenger (p) and the destination (d)."""
    state = TaxiState.decode(observation)
    rows = []
    for r in range(ROWS):
        cells = []
        for c in range(COLUMNS):
            mark = "."
            if (r, c) in STANDS:
                mark = "RGYB"[STANDS.index((r, c))]
            if state.destination < 4 and (r, c) == STANDS[state.destination]:
                mark = "d"
            if state.passenger < 4 and (r, c) == STANDS[state.passenger]:
                mark = "p"
            if (r, c) == (state.row, state.column):
                mark = "P" if state.passenger == IN_TAXI else "T"
            cells.append(mark)
        rows.append(" ".join(cells))
    where = "in the taxi" if state.passenger == IN_TAXI else f"at {STAND_NAMES[state.passenger]}"
    rows.append(
        f"taxi at row {state.row}, column {state.column}; passenger {where}; destination {STAND_NAMES[state.destination]}"
    )
    return rows


ACTION_PHRASES = {
    "south": "go south", "north": "go north", "east": "go east", "west": "go west",
    "pickup": "pick the passenger up", "dropoff": "drop the passenger off",
}  # fmt: skip


def _task():
    import gymnasium as gym

    from tmo.tasks import Task

    return Task(
        name="taxi",
        make_env=lambda: gym.make(ENV_ID),
        domain=taxi_domain,
        phrasebook=taxi_phrasebook(),
        load_policy=load_policy,
        describe=describe,
        action_phrase=lambda name: ACTION_PHRASES.get(name, name),
    )


task = _task
