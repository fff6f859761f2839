"""The CMA-ES baselines of the paper: "cmaes" searches the design and an open-loop control sequence;
"up-cmaes" searches the design only, scored by a pre-trained Control UP policy.

x = [a_D (d), a_C for every control step (40 x 7)] in [-1, 1]^(d + 280), searched with the `cma`
package (bounds at -1 and 1, start at the centre, step size `sigma0`). A candidate's fitness is the
mean return of `episodes_per_candidate` episodes, each from its own seed of the training stream, so
environment steps are counted exactly as PPO counts them and both share one x-axis. Every
generation adds a `metrics.csv` row; checkpoints hold the pickled optimiser and the global numpy
RNG state it samples from, so a resumed run ends where an uninterrupted one ends. The pickle is
sealed by this machine's key (`learn.common.machine_seal`) and unpickled only when the seal checks out: a
CMA-ES checkpoint is resumed only where it was written, never from a folder someone else made. The learned
result is CMA-ES's mean (its best estimate) as the candidates see it, in bounds (`search_estimate`),
written as `design.json` and as `policy.pt` (an
`Agent` whose control is the open-loop sequence), so `learn eval`, `fab export` and `fab verify`
read it like any run. For "up-cmaes" x is the design alone, the control is the Control UP run's
policy (deterministic), and the step count starts at that run's, which the design search builds on.
"""

from __future__ import annotations

import dataclasses
import json
import pickle
import time
from collections.abc import Callable
from contextlib import closing
from pathlib import Path

import numpy as np
import torch

from learn.common.interrupt import TrainingStopped
from learn.common.machine_seal import is_sealed, seal
from learn.common.progress import progress_bar
from learn.common.seeds import STREAM_ENV, STREAM_INIT, derive_seed
from learn.common.torch_files import load_torch, numpy_rng_state, save_torch, set_numpy_rng_state
from learn.design.design_file import write_design
from learn.design.spaces import get_design_space
from learn.methods.registry import METHODS
from learn.runs import folder as runs
from learn.runs.config import TrainConfig, same_environment
from learn.runs.metrics import design_columns, plot_curve
from learn.runs.metrics_board import check_boards, metrics_board
from learn.sim.envs import AdaptationEnv
from learn.training.agent import CONTROL_DIM, Agent
from learn.training.ppo import TrainState  # its counters: a generation is an iteration
from learn.training.rollouts import ConfigEnvFactory, EpisodeJob, EpisodePool, episode_return


def split(x: np.ndarray, dim: int, steps: int) -> tuple[np.ndarray, np.ndarray | None]:
    """A search vector as (design action (max(d, 1),), control actions (steps, 7) or None when the
    vector holds the design alone)."""
    design = x[:dim] if dim else np.zeros(1)
    rest = np.asarray(x[dim:], dtype=float)
    return design, (rest.reshape(steps, CONTROL_DIM) if rest.size else None)


def search_estimate(es) -> np.ndarray:
    """CMA-ES's mean where its candidates are: in [-1, 1], through cma's bound transformation.

    `es.mean` is the mean before that transformation; with an optimum on a bound it drifts outside
    [-1, 1], and the transformation (a reflection, periodic beyond the bounds) maps it to a point that
    clipping it does not give: a drawer run's mean of (3.5, -0.1, -2.2) is sampled around
    (-0.67, -0.09, 0.10), a cylinder, while its clip (1, -0.09, -1) is a cuboid the search never tried."""
    return np.asarray(es.result.xfavorite, dtype=float)


def _new_optimizer(cfg: TrainConfig, n: int):
    import cma

    options = {"bounds": [-1.0, 1.0], "seed": derive_seed(cfg.seed, STREAM_INIT) % (2**31 - 1) + 1,
               "verbose": -9, "verb_log": 0, "verb_disp": 0}
    if cfg.cmaes.popsize:
        options["popsize"] = cfg.cmaes.popsize
    return cma.CMAEvolutionStrategy(np.zeros(n), cfg.cmaes.sigma0, options)


def _set_agent(agent: Agent, design: np.ndarray, actions: np.ndarray | None) -> None:
    if actions is not None:
        agent.control.actions.copy_(torch.as_tensor(actions, dtype=torch.float64))
    agent.fixed_design.copy_(torch.as_tensor(design, dtype=torch.float64))


def load_up_policy(cfg: TrainConfig, agent: Agent) -> int:
    """Put the Control UP run's control policy into `agent`; returns that run's environment steps."""
    up_dir = Path(cfg.cmaes.up_run)
    up_cfg = runs.load_config(up_dir)
    base = METHODS[METHODS[cfg.method].starts_from]
    if up_cfg.method != base.name or not same_environment(up_cfg.env, cfg.env):
        raise runs.RunError(f"{up_dir} is not a {base.label} run of this environment ({up_cfg.method}, "
                            f"{up_cfg.env.task}/{up_cfg.env.hand}/{up_cfg.env.design_space})")
    up_agent = Agent(up_cfg, agent.spec.obs_dim)
    runs.load_policy(up_dir, up_agent)
    try:
        agent.control.load_state_dict(up_agent.control.state_dict())
    except RuntimeError:
        raise runs.RunError(f"{up_dir}: its policy network differs from this run's preset") from None
    up_steps = runs.last_logged_steps(up_dir)
    if up_steps is None:
        raise runs.RunError(f"{up_dir} has no metrics.csv to count its steps from")
    return up_steps


def train_cmaes(cfg: TrainConfig, run_dir: Path, resume: bool = False, progress: bool = False,
                processes: bool = True, on_checkpoint: Callable[[Path], None] | None = None,
                stop: Callable[[], bool] | None = None) -> dict:
    """Run (or continue) the search in `run_dir`; returns the final metrics row. `on_checkpoint` and
    `stop` as for learn.training.ppo.train."""
    cfg.validate()
    check_boards(cfg)  # a missing wandb package is said before any folder is written
    run_dir = Path(run_dir)
    runs.prepare_run_dir(run_dir, cfg, resume)
    space = get_design_space(cfg.env.design_space)
    steps, dim = cfg.env.control_steps, space.dim
    probe = AdaptationEnv(cfg.env)
    agent = Agent(cfg, probe.obs_dim)
    probe.close()
    method = METHODS[cfg.method]
    up_steps = load_up_policy(cfg, agent) if method.starts_from else 0
    state = TrainState(env_steps=up_steps, last_checkpoint_steps=up_steps)
    if resume:
        es, state = _resume(runs.latest_checkpoint(run_dir))
    else:
        es = _new_optimizer(cfg, dim + (steps * CONTROL_DIM if method.open_loop else 0))
    total = runs.end_steps(cfg)
    episodes = es.popsize * cfg.cmaes.episodes_per_candidate
    bar = progress_bar(total, state.env_steps, progress, episodes * steps,
                       f"generations of {es.popsize} candidates x {cfg.cmaes.episodes_per_candidate} episodes")
    board = metrics_board(run_dir, cfg, state.env_steps if resume else None)
    t_start = time.time() - (state.metrics[-1]["time/wall_s"] if state.metrics else 0.0)
    with EpisodePool(ConfigEnvFactory(cfg.env), agent.spec, cfg.num_envs, processes) as pool, closing(board), \
            closing(bar):
        while state.env_steps < total:
            t_gen = time.time()
            candidates = es.ask()
            fitness, returns, successes, gen_steps = [], [], [], 0
            for x in candidates:
                design, actions = split(np.asarray(x), dim, steps)
                _set_agent(agent, design, actions)
                jobs = [EpisodeJob(design, derive_seed(cfg.seed, STREAM_ENV, state.episodes + k), 0, True)
                        for k in range(cfg.cmaes.episodes_per_candidate)]
                records = pool.run(agent.control, jobs)
                state.episodes += len(jobs)
                episode_returns = [episode_return(r, cfg.ppo.invalid_design_return) for r in records]
                gen_steps += sum(len(r.rewards) for r in records)
                returns += episode_returns
                successes += [r.success for r in records]
                fitness.append(-float(np.mean(episode_returns)))  # cma minimises
            es.tell(candidates, fitness)
            state.iteration += 1
            state.env_steps += gen_steps
            row = _metrics_row(cfg, es, state, returns, successes, gen_steps / (time.time() - t_gen),
                               time.time() - t_start)
            state.log(run_dir, row, gen_steps, bar, board)
            due = state.take_checkpoint(cfg.ppo.checkpoint_every, total)
            stopping = stop is not None and state.env_steps < total and stop()
            if due or stopping:
                path = _checkpoint(run_dir, es, state, agent, cfg)
                if on_checkpoint is not None:
                    on_checkpoint(run_dir)
                if stopping:
                    raise TrainingStopped(run_dir, state.env_steps, path)
                pool.rebuild()  # the next segment starts from fresh envs, as after a resume
    # Written again at the end, so `--resume` of a finished run rewrites its result from its last checkpoint.
    _write_design(run_dir, cfg, es)
    _set_agent(agent, *split(search_estimate(es), dim, steps))
    runs.save_policy(run_dir, agent, cfg)
    return state.metrics[-1] if state.metrics else {}


def _resume(path: Path):
    """The optimiser and counters of a checkpoint this machine wrote (RunError for any other)."""
    payload = load_torch(path, ("es", "numpy_rng", "state"), runs.RunError)
    if not isinstance(payload["es"], bytes) or not is_sealed(payload["es"], payload.get("es_seal")):
        raise runs.RunError(f"{path} is a CMA-ES checkpoint not written on this machine (or before checkpoints "
                            "were sealed): its optimiser is a pickle, which is only resumed where it was written; "
                            "train the run again in a new folder")
    es = pickle.loads(payload["es"])  # sealed by this machine's key: written by this project here
    set_numpy_rng_state(payload["numpy_rng"])
    return es, TrainState(**payload["state"])


def _checkpoint(run_dir: Path, es, state: TrainState, agent: Agent, cfg: TrainConfig) -> Path:
    es_bytes = pickle.dumps(es)
    payload = {"es": es_bytes, "es_seal": seal(es_bytes), "numpy_rng": numpy_rng_state(),
               "state": dataclasses.asdict(state)}
    path = save_torch(runs.checkpoint_path(run_dir, state.env_steps), payload)
    _write_design(run_dir, cfg, es)
    plot_curve(run_dir, state.metrics)
    return path


def _write_design(run_dir: Path, cfg: TrainConfig, es) -> None:
    space = get_design_space(cfg.env.design_space)
    decoded = space.decode(search_estimate(es)[: space.dim])
    write_design(run_dir, cfg.env.task, cfg.env.hand, decoded.params, decoded.action)


def _metrics_row(cfg: TrainConfig, es, state: TrainState, returns, successes, sps: float, wall_s: float) -> dict:
    space = get_design_space(cfg.env.design_space)
    decoded = space.decode(search_estimate(es)[: space.dim])
    return {
        "iteration": state.iteration, "env_steps": state.env_steps, "episodes": state.episodes,
        "charts/episode_return": float(np.mean(returns)), "charts/success_rate": float(np.mean(successes)),
        "charts/best_return": float(np.max(returns)),
        "design/action": json.dumps([round(float(a), 6) for a in decoded.action]),
        **design_columns(decoded.params),
        "design/std": float(es.sigma), "time/sps": round(sps, 2), "time/wall_s": round(wall_s, 2),
    }
