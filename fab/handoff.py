"""`fab verify`: measure sim-print parity of an export folder and hand the robot what it needs.

Writes into the export folder, each file atomically and only once everything is measured:
    parity.png                 success per condition (closed and open loop)
    rollout.gif                the policy using the exported part (first verification seed it solves)
    trajectory_panda.csv/.json, trajectory_panda_ros2.yaml, run_on_franka.py
                               the Panda's joint trajectory, jerk-limited, limit-checked, replayed open
                               loop in simulation at its own timing, and a franky script that runs it
                               (Panda runs only; `fab.robot_handoff`)
    assembly.pdf, assembly.png the assembly page, drawn again with the new verdict (`fab.assembly`)
    report.json                gains `parity`, `trajectory`, `robot` and `strength` sections (written last)

The verdict: parity (`fab.verify`) and, for the Panda, the open-loop success of the timed trajectories
(`fab.robot_trajectory`); either failing fails the verification.
"""

from __future__ import annotations

import shutil
from dataclasses import dataclass, replace
from pathlib import Path

import numpy as np

from learn.common.atomic_files import write_json_atomic
from learn.common.folder_files import is_inside, path_inside
from learn.common.machine_seal import is_sealed
from learn.design import strength as part_strength

from . import assembly, pictures, strength
from .export import REPORT_FILE, file_hashes, load_stl_bytes, recorded_run_dir, sha256_of
from .robot_handoff import first_writable, write_robot_files
from .robot_trajectory import (
    NO_TRAJECTORY_REASON,
    OpenLoopVerdict,
    open_loop_verdict,
    replay_solved_seeds,
)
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


@dataclass(frozen=True)
class VerifyResult:
    folder: Path
    parity: Parity
    trajectory: dict | None  # the report's trajectory section
    report: dict
    open_loop: OpenLoopVerdict

    @property
    def verdict(self) -> str:
        """pass, fail or undefined: parity's, failed too by an open-loop replay below its threshold."""
        if self.parity.verdict != "pass":
            return self.parity.verdict
        return "fail" if self.open_loop.passed is False else "pass"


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
                  report: dict | None = None, gif: bool = True, write: bool = True,
                  progress: bool = False) -> VerifyResult:
    """Measure parity, plan the trajectory, write the pictures and the report sections.

    `report` (the export's, not yet on disk) is updated in place and not written when given: `fab
    export` writes it after this returns. With `write=False` everything is measured and returned, and
    nothing in `folder` changes (its committed verification is kept: `committed_episodes`). `progress`:
    a bar of finished episodes on stderr."""
    folder = Path(folder)
    options = VerifyOptions() if options is None else options
    on_disk = report is None
    report = read_report(folder) if on_disk else report
    check_unchanged(folder, report)
    run = load_run(resolve_run(report, run_dir, folder), report)
    parity = measure_parity(folder, report, run, options, progress)
    replays = replay_solved_seeds(folder, run, parity) if report["hand"] == "panda" and parity.exported > 0 else []
    verdict = open_loop_verdict(report["hand"], parity, replays, options.trajectory_fraction)
    step_s = run.config.env.episode_s / run.config.env.control_steps
    files, unwritable = first_writable(replays, verdict, run, step_s)
    if unwritable is not None:  # the robot would get nothing it can run: that fails the verdict
        verdict = replace(verdict, no_file=unwritable)
    section = files.trajectory if files is not None else _no_trajectory(report, replays, verdict)
    if not write:
        return VerifyResult(folder, parity, files.trajectory if files is not None else None,
                            {**report, "strength": strength_section(folder, report, parity)}, verdict)
    frames = _rollout_frames(folder, run, _source_seed(parity)) if gif else None
    # Everything is measured: write the files, the report last.
    ratio = "undefined" if parity.ratio is None else f"{parity.ratio:.2f}"
    title = f"{report['run']}: parity {ratio} ({parity.verdict})"
    pictures.parity_chart([r.to_json() for r in parity.results], folder / PARITY_PICTURE_FILE, title)
    if frames:
        fps = run.config.env.control_steps / run.config.env.episode_s
        pictures.write_gif(frames, folder / ROLLOUT_GIF_FILE, fps=fps)
    if files is not None:
        write_robot_files(folder, files)
    report["parity"] = {**parity.to_json(), "picture": PARITY_PICTURE_FILE,
                        "rollout_gif": ROLLOUT_GIF_FILE if frames else None,
                        "run_dir": recorded_run_dir(run.run_dir, folder)}
    report["strength"] = strength_section(folder, report, parity)
    report["trajectory"] = section
    report["robot"] = files.robot if files is not None else {"files": None, "reason": section["reason"]}
    result = VerifyResult(folder, parity, section if files is not None else None, report, verdict)
    parity_reason = f"parity {parity.verdict} (ratio {ratio}, threshold {parity.options.threshold:g})"
    report["verdict"] = {"result": result.verdict, "parity": parity.verdict, "open_loop": verdict.to_json()["verdict"],
                         "reason": f"{parity_reason}; {verdict.reason}"}
    if on_disk:  # `fab export` draws its page itself, once it has sliced too
        assembly.write_assembly(folder, report)  # the page shows the verdict just measured
        report["files_sha256"] = file_hashes(folder)
        write_json_atomic(folder / REPORT_FILE, report)
    return result


def _no_trajectory(report: dict, replays, verdict: OpenLoopVerdict) -> dict:
    """The report's trajectory section when there is none to export, and why."""
    if report["hand"] != "panda":
        reason = NO_TRAJECTORY_REASON
    elif verdict.no_file is not None:
        reason = verdict.no_file
    elif replays:
        reason = f"no timing within the limits: {replays[0].error}"
    else:
        reason = "the exported part solved no verification episode"
    return {"file": None, "reason": reason, "open_loop": verdict.to_json()}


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
