"""Sim-print parity of the Panda runs: export each, verify it, print every condition.

    python benchmarks/parity.py [--runs runs/learn_panda] [--names box_handle drawer_primitive ...]
                                [--episodes 20] [--out printouts/parity_benchmark] [--train-steps 160000]

For each run folder (default: the three adapted Panda runs of `benchmarks/learn_panda.py` and a
box mesh run, trained here with the same settings if missing) it exports the learned part (Ender-3,
defaults), runs `fab verify`'s measurement and prints: ideal and exported success, every error
condition closed loop, the open-loop success (nominal and the worst error), parity ratio, robust
success, the verification's wall time and the verdict. Targets: parity ratio >= 0.95; robust success
>= 0.8 x ideal (or the design named fragile with the condition that breaks it); 20 episodes with all
conditions in <= 90 s for the drawer and the box on a 2-core machine.
"""

from __future__ import annotations

import argparse
import time
from pathlib import Path

from machine import describe  # benchmarks/machine.py (the script folder is on sys.path)

from fab.export import export_run
from fab.handoff import verify_export
from fab.verify import VerifyOptions
from learn.runs import folder as runs
from learn.runs.config import make_config
from learn.training.ppo import train

DEFAULT_NAMES = ("box_handle", "drawer_primitive", "bucket_primitive", "box_mesh")


def ensure_trained(run_dir: Path, steps: int) -> None:
    if (run_dir / runs.POLICY_FILE).is_file():
        return
    task, design = run_dir.name.split("_", 1)
    cfg = make_config(task, "panda", design, seed=0, steps=steps)
    train(cfg, run_dir, resume=run_dir.is_dir() and bool(runs.list_checkpoints(run_dir)), progress=True)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--runs", type=Path, default=Path("runs/learn_panda"))
    parser.add_argument("--names", nargs="*", default=list(DEFAULT_NAMES))
    parser.add_argument("--episodes", type=int, default=20)
    parser.add_argument("--out", type=Path, default=Path("printouts/parity_benchmark"))
    parser.add_argument("--train-steps", type=int, default=160_000, help="for runs that are missing")
    args = parser.parse_args()

    print(f"machine: {describe()}; {args.episodes} episodes per condition")
    for name in args.names:
        run_dir = args.runs / name
        ensure_trained(run_dir, args.train_steps)
        folder = export_run(run_dir, args.out).out_dir
        t0 = time.perf_counter()
        result = verify_export(folder, run_dir, VerifyOptions(episodes=args.episodes))
        wall_s = time.perf_counter() - t0
        parity = result.parity
        print(f"\n{name}: verify {wall_s:.0f} s (measurement {parity.wall_s:.0f} s), verdict {parity.verdict}")
        print(f"  {'condition':<22}{'closed':>8}{'open':>8}")
        for r in parity.results:
            if r.condition.loop == "closed":
                opened = [o.success_rate for o in parity.errors("open") + [parity.result("exported", "open")]
                          if o.condition.name == r.condition.name]
                open_text = f"{opened[0]:.2f}" if opened else "-"
                print(f"  {r.condition.name:<22}{r.success_rate:>8.2f}{open_text:>8}")
        ratio = "undefined" if parity.ratio is None else f"{parity.ratio:.2f}"
        open_worst = min(r.success_rate for r in parity.errors("open"))
        print(f"  ratio {ratio} (target >= 0.95), robust {parity.robust_success:.2f} vs 0.8 x ideal "
              f"{0.8 * parity.ideal:.2f}, open loop {parity.result('exported', 'open').success_rate:.2f} "
              f"(worst error {open_worst:.2f}), fragile under: {', '.join(parity.fragile) or 'nothing'}")
        if result.trajectory is not None:
            t = result.trajectory
            print(f"  trajectory {t['duration_s']:.2f} s (rollout {t['rollout_duration_s']:.2f} s), limits "
                  f"{'ok' if t['passed'] else 'FAIL'}, timed open-loop replay "
                  f"{'succeeds' if t['open_loop_replay_success'] else 'fails'}")


if __name__ == "__main__":
    main()
