"""Design or control? The scripted demonstration run with each failed run's learned design (a benchmark
of the campaign's results, not a test).

    python docs/notes/probes/scripted_designs.py [results/campaign] [--below 0.5] [--episodes 8] [--all]

A run whose policy failed (evaluation success below `--below`) failed either because its part cannot
do the task or because its policy never learned to use it. The scripted motion of `learn demo` (pre-grasp,
approach, close, the task's motion) tells them apart for primitives and handles: a design the script
succeeds with is one a policy could have used. For meshes the script aims at the hull's centre line, a
guess for a deformed hull, so a mesh's scripted failure says less. Runs without one design (no
adaptation, Control UP) are left out; `--all` takes every other finished run, not only the failed ones.
Each run's part is scripted under the conditions it trained in (its friction, start noise). Same as
`learn demo --run RUN --episodes N`, per run.
"""

from __future__ import annotations

import argparse
from dataclasses import fields
from pathlib import Path

from learn.design.design_file import DesignFileError, load_design
from learn.methods.registry import METHODS
from learn.runs.folder import RunError, folder_is_finished, trained_conditions
from learn.runs.records import ResultsError, read_run
from learn.sim.demos import run_demo
from learn.sim.envs import AdaptationEnv, EnvConfig


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("results", type=Path, nargs="?", default=Path("results/campaign"))
    parser.add_argument("--below", type=float, default=0.5, help="a failed run's evaluation success")
    parser.add_argument("--episodes", type=int, default=8)
    parser.add_argument("--all", action="store_true", help="every finished run with one design")
    args = parser.parse_args()
    runs_dir = args.results / "runs"
    if not runs_dir.is_dir():
        raise SystemExit(f"error: {runs_dir} is not a folder of run folders")

    print(f"{'run':<52} {'policy':>6} {'script':>7}  design", flush=True)
    usable = failed = 0
    for run_dir in sorted(p for p in runs_dir.iterdir() if p.is_dir() and not p.name.startswith(".")):
        if not folder_is_finished(run_dir):
            continue
        try:
            record, design = read_run(run_dir), load_design(run_dir)
        except (ResultsError, DesignFileError) as exc:
            print(f"{run_dir.name:<52} skipped: {exc}")
            continue
        if record.cell.design == "none" or METHODS[record.cell.method].universal:  # no one design to script
            continue
        if not args.all and record.eval_success >= args.below:
            continue
        try:
            wins = scripted_wins(run_dir, design, args.episodes)
        except RunError as exc:
            print(f"{run_dir.name:<52} skipped: {exc}")
            continue
        failed += record.eval_success < args.below
        usable += record.eval_success < args.below and wins >= args.episodes / 2
        print(f"{run_dir.name:<52} {record.eval_success:6.2f} {wins:>3}/{args.episodes:<3}  "
              f"{short(design.params)}", flush=True)
    print(f"{failed} runs below {args.below:g}: the script succeeds in at least half its episodes with "
          f"{usable} of their designs (the policy, not the part, failed there)")


def short(params) -> str:
    """The design in a few words: numbers to the millimetre, vertex and sphere lists by their length."""
    parts = []
    for field in fields(params):
        value = getattr(params, field.name)
        if isinstance(value, float):
            if field.name.endswith("_m"):
                parts.append(f"{field.name.removesuffix('_m')} {value * 1000:.0f} mm")
            else:
                parts.append(f"{field.name} {value:.2f}")
        elif isinstance(value, tuple):
            parts.append(f"{len(value)} {field.name.removesuffix('_m')}")
        else:
            parts.append(str(value))
    return f"{type(params).__name__}({', '.join(parts)})"


def scripted_wins(run_dir: Path, design, episodes: int) -> int:
    config = EnvConfig(task=design.task, hand=design.hand, design_space=design.design_space)
    env = AdaptationEnv(trained_conditions(run_dir, config))  # a low-friction run scripted at its friction
    try:
        return sum(run_demo(env, list(design.action), seed=seed).success for seed in range(episodes))
    finally:
        env.close()


if __name__ == "__main__":
    main()
