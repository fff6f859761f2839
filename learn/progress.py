"""The training progress bar (tqdm): environment steps, success rate, return and steps per second."""

from __future__ import annotations


class _NoBar:
    def update(self, steps: int, row: dict) -> None:
        return None

    def close(self) -> None:
        return None


class _Bar(_NoBar):
    def __init__(self, total: int, initial: int):
        from tqdm import tqdm

        self.bar = tqdm(total=total, initial=initial, unit="step", dynamic_ncols=True)

    def update(self, steps: int, row: dict) -> None:
        self.bar.set_postfix(success=f"{float(row['charts/success_rate']):.2f}",
                             ret=f"{float(row['charts/episode_return']):.1f}", sps=f"{row['time/sps']:.0f}")
        self.bar.update(steps)

    def close(self) -> None:
        self.bar.close()


def progress_bar(total: int, initial: int, enabled: bool):
    """A tqdm bar of environment steps with success rate and steps per second (or nothing)."""
    return _Bar(total, initial) if enabled else _NoBar()
