"""Learning: the DQN base policy, its training with the simulated person, and the agents that act
with it alone, with overlays, or with shields (paper §4.1, §4.2.1, §5.1)."""
