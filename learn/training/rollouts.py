"""Whole episodes of the dual MDP, run by a small pool of worker processes (one env each).

The main process draws the design actions; a worker gets (policy weights, jobs) and returns one
`EpisodeRecord` per job. Every random number of an episode comes from the job's seeds (the env's
reset seed and the action-noise seed, both derived from the run seed and the episode's global
index), and job j of a batch always goes to worker j % n, so a run is reproducible whatever the
timing of the processes. PyBullet's contact caches make an episode depend (very slightly, seen on
the bucket) on the episodes its env ran before; `rebuild()` gives every worker a fresh env, and
training calls it at each checkpoint so that a resumed run replays the same history.
"""

from __future__ import annotations

import traceback
from collections.abc import Callable
from dataclasses import dataclass
from multiprocessing.connection import wait
from typing import NamedTuple, Protocol

import numpy as np
import torch

from learn.common.worker_processes import worker_context
from learn.design.params import DesignError
from learn.design.print_cost import DesignRefusal
from learn.sim.envs import AdaptationEnv, EnvConfig
from learn.training.agent import CONTROL_DIM, ControlPolicy, NetSpec


class RolloutError(RuntimeError):
    """A worker process failed; the message carries its traceback."""


class EnvFactory(Protocol):
    def make(self) -> AdaptationEnv: ...


@dataclass(frozen=True)
class ConfigEnvFactory:
    """The standard environment of an `EnvConfig` (picklable, rebuilt inside each worker)."""

    config: EnvConfig

    def make(self) -> AdaptationEnv:
        return AdaptationEnv(self.config)


class EpisodeJob(NamedTuple):
    design_action: np.ndarray  # (max(d, 1),) as sent to the env (unclipped sample)
    env_seed: int
    noise_seed: int
    deterministic: bool
    budget_min: float | None = None  # this episode's print-time budget; None: the env config's


class EpisodeRecord(NamedTuple):
    """One episode; T = number of control steps taken (0 if the design was refused)."""

    obs: np.ndarray  # (T, obs_dim) observation before each control action
    actions: np.ndarray  # (T, 7) sampled (unclipped) control actions
    logprobs: np.ndarray  # (T,) log pi_C(a | s) at collection time
    values: np.ndarray  # (T,) V_C(s) at collection time (scaled reward units)
    rewards: np.ndarray  # (T,) env rewards (unscaled)
    terminated: bool  # success ended the episode (no bootstrap after the last step)
    success: bool
    held: bool  # every finger touched the link or adaptation at some step (manipulation phase)
    design: dict | None  # params_to_json of the design used; None if refused
    design_error: str | None
    design_reward: float = 0.0  # the design step's own reward (the print's cost, when priced)
    over_budget: float = 0.0  # refused by the objective (a budget, the strength floor): by this fraction
    refusal_scale: float = 1.0  # a refused design's return, in invalid-design returns


def episode_return(record: EpisodeRecord, invalid_design_return: float, gamma: float = 1.0) -> float:
    """The dual MDP's return of one episode: the design step's reward plus the control rewards
    (discounted by `gamma`), or for a refused design the invalid-design return. A design refused for
    its print time gets that return scaled by `refusal_at_budget` + the excess (by default 1 + the
    excess: twice the budget, twice the penalty): a tight budget can refuse every design the initial
    distribution draws, and a flat penalty would leave the design policy no direction to move in."""
    if record.design_error is not None:
        return invalid_design_return * record.refusal_scale
    discounts = gamma ** np.arange(len(record.rewards))
    return record.design_reward + float(np.sum(discounts * record.rewards))


def run_episode(env: AdaptationEnv, policy: ControlPolicy, job: EpisodeJob) -> EpisodeRecord:
    obs, _ = env.reset(seed=job.env_seed,
                       options=None if job.budget_min is None else {"max_print_min": job.budget_min})
    generator = torch.Generator().manual_seed(job.noise_seed)
    try:
        obs, design_reward, _, _, info = env.step({"design": np.asarray(job.design_action, dtype=np.float64)})
    except DesignError as exc:
        empty = np.zeros(0, dtype=np.float32)
        return EpisodeRecord(np.zeros((0, env.obs_dim), np.float32), np.zeros((0, CONTROL_DIM), np.float32),
                             empty, empty, empty, True, False, False, None, str(exc),
                             over_budget=exc.excess if isinstance(exc, DesignRefusal) else 0.0,
                             refusal_scale=exc.refusal_scale if isinstance(exc, DesignRefusal) else 1.0)
    design = info["design"]
    steps = {"obs": [], "actions": [], "logprobs": [], "values": [], "rewards": []}
    terminated = success = held = False
    for _ in range(env.config.control_steps):
        action, logprob, value = policy.act(obs, generator, job.deterministic)
        steps["obs"].append(obs)
        steps["actions"].append(action)
        steps["logprobs"].append(logprob)
        steps["values"].append(value)
        obs, reward, terminated, truncated, info = env.step({"control": action})
        steps["rewards"].append(reward)
        success, held = bool(info["success"]), bool(info["manipulating"])
        if terminated or truncated:
            break
    return EpisodeRecord(
        obs=np.asarray(steps["obs"], dtype=np.float32),
        actions=np.asarray(steps["actions"], dtype=np.float32),
        logprobs=np.asarray(steps["logprobs"], dtype=np.float32),
        values=np.asarray(steps["values"], dtype=np.float32),
        rewards=np.asarray(steps["rewards"], dtype=np.float32),
        terminated=bool(terminated), success=success, held=held, design=design, design_error=None,
        design_reward=float(design_reward),
    )


def _numpy_weights(policy: ControlPolicy) -> dict[str, np.ndarray]:
    return {k: v.detach().cpu().numpy().copy() for k, v in policy.state_dict().items()}


def _load_weights(policy: ControlPolicy, weights: dict[str, np.ndarray]) -> None:
    policy.load_state_dict({k: torch.from_numpy(v) for k, v in weights.items()})


def _worker_main(conn, factory: EnvFactory, spec: NetSpec) -> None:
    torch.set_num_threads(1)
    env = None
    try:
        env = factory.make()
        policy = spec.build()
        while True:
            command, payload = conn.recv()
            if command == "run":
                weights, jobs, tick = payload
                _load_weights(policy, weights)
                records = []
                for job in jobs:
                    records.append(run_episode(env, policy, job))
                    if tick:  # the parent counts finished episodes (a progress bar)
                        conn.send(("episode", None))
                conn.send(("ok", records))
            elif command == "rebuild":
                env.close()
                env = factory.make()
                conn.send(("ok", None))
            elif command == "close":
                conn.send(("ok", None))
                return
    except (EOFError, BrokenPipeError):  # the parent is gone
        return
    except Exception:  # report any failure to the parent, which raises it
        conn.send(("error", traceback.format_exc()))
    finally:
        if env is not None:
            env.close()


class EpisodePool:
    """`n` environments, in worker processes (`processes=True`) or in this process (same results)."""

    def __init__(self, factory: EnvFactory, spec: NetSpec, n: int, processes: bool = True):
        if n < 1:
            raise ValueError(f"need at least one environment, got {n}")
        self.factory, self.spec, self.n, self.processes = factory, spec, n, processes
        self._conns, self._procs, self._envs = [], [], []
        if processes:
            context = worker_context(["learn.training.rollouts"])  # workers that ignore Ctrl-C
            for _ in range(n):
                parent, child = context.Pipe()
                proc = context.Process(target=_worker_main, args=(child, factory, spec), daemon=True)
                proc.start()
                child.close()
                self._conns.append(parent)
                self._procs.append(proc)
        else:
            self._envs = [factory.make() for _ in range(n)]
            self._policy = spec.build()

    def run(self, policy: ControlPolicy, jobs: list[EpisodeJob],
            on_episode: Callable[[], None] | None = None) -> list[EpisodeRecord]:
        """Run `jobs` (job j on env j % n, in order) and return their records in job order;
        `on_episode()` is called in this process as each episode ends (in whatever order they end)."""
        weights = _numpy_weights(policy)
        shares = [jobs[w::self.n] for w in range(self.n)]
        if self.processes:
            for conn, share in zip(self._conns, shares, strict=True):
                conn.send(("run", (weights, share, on_episode is not None)))
            results = self._gather(on_episode)
        else:
            _load_weights(self._policy, weights)
            results = []
            for env, share in zip(self._envs, shares, strict=True):
                result = []
                for job in share:
                    result.append(run_episode(env, self._policy, job))
                    if on_episode is not None:
                        on_episode()
                results.append(result)
        records: list[EpisodeRecord | None] = [None] * len(jobs)
        for w, result in enumerate(results):
            for k, record in enumerate(result):
                records[w + k * self.n] = record
        return records

    def _gather(self, on_episode: Callable[[], None] | None) -> list:
        """Each worker's records, reading whichever worker has a message so that episode ticks
        arrive as the episodes end rather than one worker at a time."""
        results: list = [None] * self.n
        pending = {conn: w for w, conn in enumerate(self._conns)}
        while pending:
            for conn in wait(list(pending)):
                status, payload = self._receive_message(conn)
                if status == "episode":
                    if on_episode is not None:
                        on_episode()
                    continue
                results[pending.pop(conn)] = payload
        return results

    def rebuild(self) -> None:
        """Give every worker a fresh environment (no simulator history)."""
        if self.processes:
            for conn in self._conns:
                conn.send(("rebuild", None))
            for conn in self._conns:
                self._receive(conn)
        else:
            for env in self._envs:
                env.close()
            self._envs = [self.factory.make() for _ in range(self.n)]

    def close(self) -> None:
        for conn in self._conns:
            try:
                conn.send(("close", None))
                conn.recv()
            except (OSError, EOFError, BrokenPipeError):
                pass
        for proc in self._procs:
            proc.join(timeout=5)
            if proc.is_alive():
                proc.terminate()
        for env in self._envs:
            env.close()
        self._conns, self._procs, self._envs = [], [], []

    def __enter__(self):
        return self

    def __exit__(self, exc_type, *exc):
        if exc_type is KeyboardInterrupt:  # "stop now": do not wait for the workers' episodes to end
            for proc in self._procs:
                proc.terminate()
        self.close()

    @staticmethod
    def _receive(conn):
        status, payload = EpisodePool._receive_message(conn)
        return payload

    @staticmethod
    def _receive_message(conn):
        """(status, payload) of the worker's next message; a dead or failed worker raises."""
        try:
            status, payload = conn.recv()
        except (EOFError, OSError):
            raise RolloutError("a rollout worker died (a script that starts training needs an "
                               "`if __name__ == '__main__':` guard)") from None
        if status == "error":
            raise RolloutError(f"a rollout worker failed:\n{payload}")
        return status, payload
