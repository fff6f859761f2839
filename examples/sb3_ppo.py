"""Train Stable-Baselines3's PPO to control the robot with one fixed design (`learn.gym.wrappers`).

    pip install -c constraints.txt -e ".[sb3]"
    python examples/sb3_ppo.py --steps 20000 --env RobotAdaptations/Box-Panda-v0 --design-space primitive \
        --out runs/sb3_box_knob.zip

The design is a normalised action of the design space ([-1, 1]^d; default: where our own training
starts under the env's objective, a part inside the print budgets); `--design uniform` draws one per
episode instead (a universal controller over the space). The design is not learned here: SB3 has no
dual MDP, which `learn train` is for. After training the script runs a few deterministic episodes
and prints their success rate.
"""

from __future__ import annotations

import json
from pathlib import Path

import click
import numpy as np

EVAL_EPISODES = 3


def _design(text: str | None, space_name: str, config) -> np.ndarray | None:
    """The design action `text` gives; by default the one our training starts from under the env's
    objective (`config`: its EnvConfig), a part inside the print budgets."""
    from learn.design.print_cost import start_within_objective
    from learn.design.spaces import get_design_space
    from learn.objects.catalogue import load_object

    space = get_design_space(space_name)
    if text is None:
        if not space.dim:
            return np.zeros(1)
        return start_within_objective(space, load_object(config.task).site, config.hand, config.cost,
                                      config.cost.max_print_min, config.mass, space.initial_action())
    if text == "uniform":
        return None
    try:
        values = json.loads(text)
    except json.JSONDecodeError as exc:
        raise click.BadParameter(f"a JSON list of numbers, e.g. '[0.1, -0.3]', or 'uniform': {exc}") from None
    if not isinstance(values, list) or not all(isinstance(v, (int, float)) for v in values):
        raise click.BadParameter("a JSON list of numbers, e.g. '[0.1, -0.3]', or 'uniform'")
    return np.asarray(values, dtype=float)


@click.command()
@click.option("--steps", type=click.IntRange(min=1), default=20_000, show_default=True, help="environment steps")
@click.option("--env", "env_id", default="RobotAdaptations/Box-Panda-v0", show_default=True)
@click.option("--design-space", default="primitive", show_default=True)
@click.option("--design", "design_text", default=None,
              help="the design action as JSON, or 'uniform'  [default: where training starts, inside the budgets]")
@click.option("--seed", type=int, default=0, show_default=True)
@click.option("--out", type=click.Path(path_type=Path, dir_okay=False), default=None, help="save the model here")
def main(steps, env_id, design_space, design_text, seed, out):
    """Train SB3 PPO on a fixed design and report its deterministic success rate."""
    try:
        from stable_baselines3 import PPO
    except ImportError:
        raise click.ClickException("stable-baselines3 is not installed: pip install -e '.[sb3]'") from None
    import gymnasium as gym
    import torch

    import learn  # noqa: F401  registers the ids
    from learn.design.params import DesignError
    from learn.gym.wrappers import FixedDesignEnv
    from learn.runs.config import ConfigError

    torch.set_num_threads(1)  # the machine's other core runs the simulation
    if env_id not in gym.registry or not env_id.startswith("RobotAdaptations/"):
        raise click.BadParameter(f"not one of {sorted(learn.gym.registration.ENV_IDS)}", param_hint="--env")
    try:
        raw = gym.make(env_id, design_space=design_space)
        env = FixedDesignEnv(raw, design=_design(design_text, design_space, raw.unwrapped.config))
    except (ConfigError, DesignError, ValueError) as exc:
        raise click.ClickException(str(exc)) from None
    # Rollouts of whole 64-step minibatches, at most SB3's default 2048: a short run is one rollout, one update.
    n_steps = min(2048, -(-steps // 64) * 64)
    model = PPO("MlpPolicy", env, n_steps=n_steps, batch_size=64, seed=seed, verbose=0, device="cpu")
    model.learn(total_timesteps=steps)
    if out is not None:
        model.save(out)
        click.echo(f"saved {out}")
    successes = []
    for episode in range(EVAL_EPISODES):
        obs, _ = env.reset(seed=10_000 + episode)
        done, info = False, {}
        while not done:
            action, _ = model.predict(obs, deterministic=True)
            obs, _, terminated, truncated, info = env.step(action)
            done = terminated or truncated
        successes.append(bool(info.get("success", False)))
    env.close()
    click.echo(f"{env_id} ({design_space}): {model.num_timesteps} steps, deterministic success "
               f"{np.mean(successes):.2f} over {EVAL_EPISODES} episodes")


if __name__ == "__main__":
    main()
