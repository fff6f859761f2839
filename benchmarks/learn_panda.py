"""Train and evaluate the Panda's seed-0 benchmark runs: three adapted tasks and their no-adaptation baselines.

    python benchmarks/learn_panda.py [--steps 160000] [--out runs/learn_panda] [--episodes 50]

Runs, one seed each (method "ours"): Panda-Box-handle, Panda-Drawer-primitive,
Panda-Bucket-primitive, and the same three tasks with design "none". Each run writes a normal run
folder under --out (so `learn eval` and `fab` can read it); a folder that already holds a finished
run of the same configuration is only re-evaluated, a killed one is resumed. Prints a table of
deterministic evaluation success rates and the training wall time of each run, and writes it to
<out>/summary.json. Targets: >= 80 % evaluation success for the adapted runs in <= 30 min each on
2 cores; the no-adaptation runs clearly lower.
"""

from __future__ import annotations

import argparse
import os
import platform
from pathlib import Path

from learn.common.atomic_files import write_json_atomic
from learn.runs import folder as runs
from learn.runs.config import make_config
from learn.runs.metrics import read_metrics
from learn.training.evaluate import evaluate
from learn.training.ppo import train

RUNS = [("box", "handle"), ("drawer", "primitive"), ("bucket", "primitive"),
        ("box", "none"), ("drawer", "none"), ("bucket", "none")]
TARGET_SUCCESS, TARGET_MINUTES = 0.8, 30.0


def train_or_resume(cfg, run_dir: Path) -> None:
    if (run_dir / runs.POLICY_FILE).is_file() and runs.load_config(run_dir) == cfg:
        return
    has_checkpoint = run_dir.is_dir() and bool(runs.list_checkpoints(run_dir))
    train(cfg, run_dir, resume=has_checkpoint, progress=True)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--steps", type=int, default=160_000, help="environment steps per run")
    parser.add_argument("--out", type=Path, default=Path("runs/learn_panda"))
    parser.add_argument("--episodes", type=int, default=50, help="evaluation episodes per run")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--preset", default="default", choices=["default", "paper"])
    parser.add_argument("--num-envs", type=int, default=2)
    parser.add_argument("--only", nargs="*", default=None,
                        help="run names to do, e.g. box_handle drawer_none")
    args = parser.parse_args()

    rows = []
    for task, design in RUNS:
        name = f"{task}_{design}"
        if args.only and name not in args.only:
            continue
        cfg = make_config(task, "panda", design, seed=args.seed, steps=args.steps, preset=args.preset,
                          num_envs=args.num_envs)
        run_dir = args.out / name
        train_or_resume(cfg, run_dir)
        metrics = read_metrics(run_dir)
        result = evaluate(run_dir, args.episodes, num_envs=args.num_envs)
        rows.append({"run": f"Panda-{task.capitalize()}-{design}", "env_steps": int(metrics[-1]["env_steps"]),
                     "train_minutes": float(metrics[-1]["time/wall_s"]) / 60.0,
                     "train_success_last": float(metrics[-1]["charts/success_rate"]),
                     "eval_success": result["success_rate"], "eval_return": result["mean_return"],
                     "design": result["design"]})

    print(f"\n{platform.node()}: {os.cpu_count()} cores, preset {args.preset}, seed {args.seed}, "
          f"{args.episodes} evaluation episodes (deterministic policy, learned design)")
    print(f"{'run':<26}{'steps':>9}{'train min':>11}{'eval success':>14}{'eval return':>13}  target")
    for row in rows:
        adapted = not row["run"].endswith("-none")
        verdict = ("met" if row["eval_success"] >= TARGET_SUCCESS and row["train_minutes"] <= TARGET_MINUTES
                   else "MISSED") if adapted else "(baseline)"
        print(f"{row['run']:<26}{row['env_steps']:>9}{row['train_minutes']:>11.1f}{row['eval_success']:>14.2f}"
              f"{row['eval_return']:>13.1f}  {verdict}")
    summary = {"preset": args.preset, "seed": args.seed, "rows": rows}
    write_json_atomic(args.out / "summary.json", summary)


if __name__ == "__main__":
    main()
