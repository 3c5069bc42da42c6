"""The Q-network: an MLP from the Boolean observation to one Q-value per action."""

from __future__ import annotations

import torch
from torch import nn


class QNetwork(nn.Module):
    def __init__(self, n_inputs: int, n_actions: int, hidden_layers: tuple[int, ...]):
        super().__init__()
        layers: list[nn.Module] = []
        width = n_inputs
        for hidden in hidden_layers:
            layers += [nn.Linear(width, hidden), nn.ReLU()]
            width = hidden
        layers.append(nn.Linear(width, n_actions))
        self.net = nn.Sequential(*layers)
        self.n_inputs, self.n_actions = n_inputs, n_actions

    def forward(self, observations: torch.Tensor) -> torch.Tensor:
        return self.net(observations)
