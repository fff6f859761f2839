"""Training and evaluation of a run folder: the agent, PPO, CMA-ES, rollouts, demonstration starts."""
