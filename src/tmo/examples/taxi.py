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
