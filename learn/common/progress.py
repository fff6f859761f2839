"""The training progress bar (tqdm): environment steps, success rate, return and steps per second.

Training runs whole iterations (PPO: `episodes_per_iter` episodes; CMA-ES: one generation) and stops at
the first iteration end at or past its step budget, so a budget that is no whole number of iterations
runs further than asked. The bar says so before it starts and counts to where training will stop
when every episode runs to its step limit (`planned_steps`); episodes that end early (a success, a
refused design) make iterations shorter and move that point, and the bar's total follows at the end.
"""

from __future__ import annotations

import contextlib
import sys


def planned_steps(target: int, start: int, iteration_steps: int) -> int:
    """The step count a run from `start` stops at if every iteration has `iteration_steps` steps: the
    first iteration end at or past `target`."""
    if start >= target:
        return start
    return start + -(-(target - start) // iteration_steps) * iteration_steps


class _NoBar:
    def update(self, steps: int, row: dict) -> None:
        return None

    def close(self) -> None:
        return None


class _Bar(_NoBar):
    def __init__(self, total: int, initial: int, target: int):
        from tqdm import tqdm

        self.target = target
        self.bar = tqdm(total=total, initial=initial, unit="step", dynamic_ncols=True)

    def update(self, steps: int, row: dict) -> None:
        self.bar.set_postfix(success=f"{float(row['charts/success_rate']):.2f}",
                             ret=f"{float(row['charts/episode_return']):.1f}", sps=f"{row['time/sps']:.0f}")
        self.bar.update(steps)

    def close(self) -> None:
        if self.bar.n >= self.target and self.bar.n != self.bar.total:  # finished, short of or past the plan
            self.bar.total = self.bar.n
            self.bar.refresh()
        self.bar.close()


def progress_bar(target: int, initial: int, enabled: bool, iteration_steps: int | None = None,
                 iteration: str = ""):
    """A tqdm bar of environment steps with success rate and steps per second (or nothing).

    `iteration_steps`: the most steps one iteration takes (`iteration` says what it is, e.g. "16
    episodes"); the bar then counts to `planned_steps` and says so when that is not `target`."""
    if not enabled:
        return _NoBar()
    total = target if iteration_steps is None else planned_steps(target, initial, iteration_steps)
    if total != target:
        print(f"note: training runs whole iterations ({iteration}, up to {iteration_steps} steps each) and "
              f"stops at the first to end at or past {target} steps: at {total} steps (episodes that end "
              "early move it)", file=sys.stderr)
    return _Bar(total, initial, target)


class _NoEpisodeBar:
    def tick(self) -> None:
        return None

    def paused(self):
        return contextlib.nullcontext()

    def close(self) -> None:
        return None


class _EpisodeBar(_NoEpisodeBar):
    def __init__(self, total: int, desc: str):
        from tqdm import tqdm

        self.bar = tqdm(total=total, desc=desc, unit="episode", dynamic_ncols=True, file=sys.stderr)

    def tick(self) -> None:
        self.bar.update(1)

    def paused(self):
        """Clears the bar while a line is printed (to stdout or stderr) so the two do not mix."""
        return self.bar.external_write_mode(file=sys.stdout)

    def close(self) -> None:
        self.bar.close()


def episode_bar(total: int, enabled: bool, desc: str = ""):
    """A tqdm bar on stderr counting finished evaluation episodes (or nothing): stdout stays the
    commands' results, which tests and scripts parse. `tick()` once per episode, then `close()`."""
    return _EpisodeBar(total, desc) if enabled else _NoEpisodeBar()
