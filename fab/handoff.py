"""`fab verify`: measure sim-print parity of an export folder and hand the robot what it needs.

Writes into the export folder, each file atomically and only once everything is measured:
    parity.png                 success per condition (closed and open loop)
    rollout.gif                the policy using the exported part (first verification seed it solves)
    trajectory_panda.csv/.json the Panda's joint trajectory of that rollout, jerk-limited, limit-checked,
                               replayed open loop in simulation at its own timing (Panda runs only)
    report.json                gains `parity` and `trajectory` sections (written last)
"""

from __future__ import annotations

import shutil
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from learn import part_strength
from learn.atomic_files import write_json_atomic, write_text_atomic
from learn.folder_files import is_inside, path_inside
from learn.machine_seal import is_sealed

from . import pictures, strength, trajectory
from .export import REPORT_FILE, file_hashes, load_stl_bytes, recorded_run_dir, sha256_of
from .verify import (
    PARITY_PICTURE_FILE,
    Condition,
    Parity,
    VerifyError,
    VerifyOptions,
    exported_adaptation,
    load_run,
    make_env,
    measure_parity,
    read_report,
    run_closed_loop,
)

ROLLOUT_GIF_FILE = "rollout.gif"
TRAJECTORY_CSV_FILE = "trajectory_panda.csv"
TRAJECTORY_JSON_FILE = "trajectory_panda.json"
REPLAY_HOLD_S = 1.0
MAX_TRAJECTORY_SEEDS = 5  # after the trajectory ends the robot holds its last pose this long


@dataclass(frozen=True)
class VerifyResult:
    folder: Path
    parity: Parity
    trajectory: dict | None  # the report's trajectory section
    report: dict


def resolve_run(report: dict, run_dir: Path | None, folder: Path | None = None) -> Path:
    """`run_dir` if given, else the run folder recorded in the report, else the copy of the run that
    the export folder carries (`<folder>/<run name>/`, as `fab printouts` writes it for a fresh clone)."""
    if run_dir is not None:
        return Path(run_dir)
    recorded = report.get("run_dir")
    if recorded and folder is not None:
        # A report is shared with its folder: the run it names is followed inside that folder (as
        # `fab printouts` carries it), or elsewhere only when this machine's export sealed the name.
        where = Path(folder) / str(recorded)
        trusted = is_inside(folder, where) or is_sealed(str(recorded).encode(), report.get("run_dir_seal"))
        if not Path(str(recorded)).is_absolute() and trusted and where.is_dir():
            return where
    carried = Path(folder) / report["run"] if folder is not None else None
    if carried is not None and carried.is_dir():
        return carried
    raise VerifyError(f"the run folder of this export ({recorded or report['run']}) is not here: pass --run RUN")


def verify_export(folder: Path, run_dir: Path | None = None, options: VerifyOptions | None = None,
                  report: dict | None = None, gif: bool = True, write: bool = True) -> VerifyResult:
    """Measure parity, plan the trajectory, write the pictures and the report sections.

    `report` (the export's, not yet on disk) is updated in place and not written when given: `fab
    export` writes it after this returns. With `write=False` everything is measured and returned, and
    nothing in `folder` changes (its committed verification is kept: `committed_episodes`)."""
    folder = Path(folder)
    options = VerifyOptions() if options is None else options
    on_disk = report is None
    report = read_report(folder) if on_disk else report
    check_unchanged(folder, report)
    run = load_run(resolve_run(report, run_dir, folder), report)
    parity = measure_parity(folder, report, run, options)
    section = csv_text = None
    if report["hand"] == "panda" and parity.exported > 0:
        section, csv_text = _trajectory(folder, run, parity)
    if not write:
        return VerifyResult(folder, parity, section, {**report, "strength": strength_section(folder, report, parity)})
    frames = _rollout_frames(folder, run, _source_seed(parity)) if gif else None
    # Everything is measured: write the files, the report last.
    ratio = "undefined" if parity.ratio is None else f"{parity.ratio:.2f}"
    title = f"{report['run']}: parity {ratio} ({parity.verdict})"
    pictures.parity_chart([r.to_json() for r in parity.results], folder / PARITY_PICTURE_FILE, title)
    if frames:
        fps = run.config.env.control_steps / run.config.env.episode_s
        pictures.write_gif(frames, folder / ROLLOUT_GIF_FILE, fps=fps)
    if section is not None:
        write_text_atomic(folder / TRAJECTORY_CSV_FILE, csv_text)
        write_json_atomic(folder / TRAJECTORY_JSON_FILE, section)
    report["parity"] = {**parity.to_json(), "picture": PARITY_PICTURE_FILE,
                        "rollout_gif": ROLLOUT_GIF_FILE if frames else None,
                        "run_dir": recorded_run_dir(run.run_dir, folder)}
    report["strength"] = strength_section(folder, report, parity)
    report["trajectory"] = section if section is not None else {
        "file": None, "reason": "the Barrett hand is driven floating: no joint trajectory"
        if report["hand"] != "panda" else "the exported part solved no verification episode"}
    if on_disk:
        report["files_sha256"] = file_hashes(folder)
        write_json_atomic(folder / REPORT_FILE, report)
    return VerifyResult(folder, parity, section, report)


def committed_episodes(report: dict) -> int | None:
    """Episodes per condition of the parity verdict a report holds (None: it holds none)."""
    parity = report.get("parity")
    episodes = parity.get("episodes") if isinstance(parity, dict) else None
    return episodes if isinstance(episodes, int) and not isinstance(episodes, bool) else None


def copy_export(folder: Path, out: Path, run_dir: Path | None = None) -> tuple[Path, Path]:
    """A copy of the export folder `folder` (its part, simulation files, report and carried run) at
    `out`, a new or empty folder outside it, and the run to verify the copy with (`run_dir`, or the
    export's run as `resolve_run` finds it from `folder`; in the copy if `folder` carries it): a
    verification written there leaves `folder` as it was."""
    folder, out = Path(folder), Path(out)
    run = resolve_run(read_report(folder), run_dir, folder)
    if is_inside(folder, out):
        raise VerifyError(f"--out {out} lies inside {folder}: choose a folder outside it")
    if out.exists() and not (out.is_dir() and not any(out.iterdir())):
        raise VerifyError(f"{out} exists and is not an empty folder: choose a new one")
    try:
        shutil.copytree(folder, out, dirs_exist_ok=True)
    except OSError as exc:
        remove_copy(out)
        raise VerifyError(f"cannot copy {folder} to {out}: {exc}") from None
    if is_inside(folder, run):
        run = out / Path(run).resolve().relative_to(folder.resolve())
    return out, run


def remove_copy(out: Path) -> None:
    """Empty the folder `copy_export` filled (it was new or empty before)."""
    for path in Path(out).iterdir() if Path(out).is_dir() else ():
        if path.is_dir() and not path.is_symlink():
            shutil.rmtree(path)
        else:
            path.unlink()


def check_unchanged(folder: Path, report: dict) -> None:
    """VerifyError if a file the part is printed or simulated from (a piece's STL, anything under sim/)
    differs from what the export wrote (its sha256 in report.json): verification re-simulates the files
    as exported, so an edited STL or URDF would pass unseen. Reports without hashes are not checked."""
    pieces = {piece.get("file") for piece in report.get("pieces", []) if isinstance(piece, dict)}
    for name in pieces:  # a shared report may name any file: only ones inside the folder are read
        path_inside(folder, str(name), VerifyError, "piece")
    recorded = report.get("files_sha256")
    if not isinstance(recorded, dict):
        return
    for name, digest in sorted(recorded.items()):
        if name not in pieces and not str(name).startswith("sim/"):
            continue
        path = path_inside(folder, name, VerifyError, "file")
        if not path.is_file():
            raise VerifyError(f"{path} is missing: the export folder is incomplete, re-export the run")
        if sha256_of(path) != digest:
            raise VerifyError(f"{path} was changed after export (its sha256 is not the one report.json "
                              "records): verification re-simulates the files as exported; re-export the run")


def strength_section(folder: Path, report: dict, parity: Parity) -> dict:
    """The strength checks of every piece under the peak finger load of the exported part's rollouts."""
    outcomes = parity.result("exported").outcomes
    samples = [(seed, *load) for seed, o in zip(parity.seeds, outcomes, strict=True) for load in o.loads]
    load = strength.load_case([(seed, step, force, point, peak) for seed, step, force, point, peak in samples],
                              report["hand"])
    if load is None:
        return {"load": None, "checks": [], "passed": None, "reason": "the fingers never touched the part"}
    fraction = float(report["simulation"]["solid_fraction"])
    layer_mm = float(report["options"]["layer_height_mm"])
    checks = []
    for piece in report["pieces"]:
        mesh = load_stl_bytes(path_inside(folder, piece["file"], VerifyError, "piece").read_bytes())
        transform = np.asarray(piece["orientation"]["transform_part_to_print_mm"], float)
        holes = report["mount"].get("screw_holes_mm", []) if report["mount"].get("kind") == "flange" else []
        checks += strength.check_piece_strength(piece["name"], mesh, transform, load, layer_mm, fraction, holes)
    return {
        "load": load.to_json(), "checks": [c.to_json() for c in checks], "passed": all(c.passed for c in checks),
        "safety_factor": strength.SAFETY_FACTOR,
        "interlayer_tensile_mpa": strength.PLA_INTERLAYER_TENSILE_MPA, "solid_fraction": fraction,
        "glue_tensile_mpa": strength.GLUE_TENSILE_MPA, "m3_pullout_n": strength.M3_PULLOUT_N,
        "load_limit_n": part_strength.hand_load_limit_n(report["hand"]),
        "sources": {"interlayer": "Perez et al., 3D Printing and Additive Manufacturing 8(1):23-32 (2021), "
                                  "doi:10.1089/3dp.2020.0109 (22.8 MPa across layers)",
                    "glue": "assumed (hand-glued PLA joint)",
                    "screws": "assumed pull-out of an M3 screw into wood or thick plastic; pins not counted",
                    "load_limit": part_strength.HAND_LOAD_SOURCES[report["hand"]]},
    }


def _source_seed(parity: Parity) -> int:
    """The first verification seed the exported part solves (else the first seed)."""
    return (_solved_seeds(parity) or [parity.seeds[0]])[0]


def _solved_seeds(parity: Parity) -> list[int]:
    outcomes = parity.result("exported").outcomes
    return [s for s, o in zip(parity.seeds, outcomes, strict=True) if o.success]


def _trajectory(folder: Path, run, parity: Parity) -> tuple[dict, str]:
    """The trajectory of the first solved seed whose timed open-loop replay also succeeds.

    Waypoints are the start pose and then the joint targets the rollout commanded at each control
    step (what the arm was told to reach in 0.125 s), not the lagging measured angles."""
    env_cfg = run.config.env
    step_s = env_cfg.episode_s / env_cfg.control_steps
    options = trajectory.TrajectoryOptions()
    tried = []
    for seed in _solved_seeds(parity)[:MAX_TRAJECTORY_SEEDS]:
        outcome = parity.result("exported").outcomes[parity.seeds.index(seed)]
        closed = np.array([c.close for c in outcome.commands], dtype=bool)
        waypoints = np.vstack([outcome.joints_rad[:1], [c.targets for c in outcome.commands]])
        plan, checks = trajectory.plan(waypoints, outcome.widths_m, closed, step_s, options)
        tried.append(seed)
        replay_success = replay_in_sim(folder, run, seed, plan)
        if replay_success:
            break
    limits = options.limits
    section = {
        "file": TRAJECTORY_CSV_FILE,
        "columns": ["time_s", *[f"q{j + 1}_rad" for j in range(7)], "gripper_width_m", "gripper_closed"],
        "units": {"time": "s", "joints": "rad", "gripper_width": "m (measured opening in simulation)",
                  "gripper_closed": "1: grasp (close with force), 0: open"},
        "rate_hz": options.rate_hz, "duration_s": round(plan.duration_s, 4),
        "source": {"condition": "exported", "seed": seed, "seeds_tried": tried, "control_steps": int(outcome.steps),
                   "simulated_step_s": step_s, "waypoints": "start angles, then the commanded joint targets"},
        "time_scale": round(plan.time_scale, 4),
        "rollout_duration_s": round(step_s * int(outcome.steps), 4),
        "generator": "ruckig (jerk-limited, one state-to-state segment per control step)",
        "planning_fraction": options.planning_fraction,
        "limits": {"q_min_rad": list(limits.q_min_rad), "q_max_rad": list(limits.q_max_rad),
                   "q_source": "the simulated Panda's URDF (pybullet_data)",
                   "velocity_rad_s": list(limits.velocity_rad_s),
                   "acceleration_rad_s2": list(limits.acceleration_rad_s2), "jerk_rad_s3": list(limits.jerk_rad_s3),
                   "source": "libfranka's published Franka Panda limits"},
        "checks": [c.to_json() for c in checks],
        "passed": all(c.passed for c in checks if c.severity == "error"),
        "open_loop_replay_success": replay_success,
    }
    return section, trajectory.to_csv(plan)


def replay_in_sim(folder: Path, run, seed: int, plan: trajectory.JointTrajectory) -> bool:
    """Follow the timed trajectory open loop on the exported part, joint targets at every physics step."""
    env = make_env(run.config.env, Condition("exported", "open", exported_adaptation(folder)))
    try:
        env.reset(seed=seed)
        env.step({"design": run.design_action})
        dt_s = env.config.physics.dt_s
        check_every = env.config.substeps
        ticks = int(np.ceil((plan.duration_s + REPLAY_HOLD_S) / dt_s))
        for tick in range(ticks):
            k = min(int(round(tick * dt_s * (len(plan.t_s) - 1) / plan.duration_s)), len(plan.t_s) - 1)
            env.hand.command_joints(plan.q_rad[k], bool(plan.gripper_closed[k]))
            env.sim.step(1)
            if tick % check_every == check_every - 1 and env.is_success():
                return True
        return bool(env.is_success())
    finally:
        env.close()


def _rollout_frames(folder: Path, run, seed: int) -> list[np.ndarray]:
    import torch


    policy = run.net_spec.build()
    policy.load_state_dict({k: torch.from_numpy(v) for k, v in run.weights.items()})
    env = make_env(run.config.env, Condition("exported", "closed", exported_adaptation(folder)))
    frames: list[np.ndarray] = []
    try:
        run_closed_loop(env, policy, run.design_action, seed, frames=frames)
    finally:
        env.close()
    return [f for f in frames if f is not None]


__all__ = ["verify_export", "VerifyOptions", "VerifyError", "VerifyResult"]
