"""`fab printouts results/<sweep> --out printouts/`: the proven part of each environment, from a sweep.

The environments are the six built-in ones (task x hand), then every other (object, hand) that a
results folder has runs of or `out` already holds a part of (the example objects, a user's own).
`--env NAME` remakes only the named environments: the others keep their folders, and README.md
lists them from their own report.json and `printout.json`.

Per environment the candidates are the finished runs (`learn.experiments.groups`) with a design of their
own: a design space other than `none`, a method other than Control UP (it learns no design: it is
evaluated on a new uniform design per episode), the final policy on disk, and evaluation success >=
`min_success`, under the paper's free design step or a print budget alike. A part estimated
(`learn.design.print_cost`) to print within `max_print_min` ranks before every longer one: a maker starts a
print of an afternoon, not of a day. Then they are ranked by evaluation success, then the shorter
print (among parts that work as well, a maker prints the cheaper one), then fewer steps to 80 %
training success, then name. The first that exports (every printability check), passes `fab verify`'s
parity and holds (its weakest strength check, layers or glued joint, at least `min_strength` under the
verification's design finger load) is the environment's part; a part the fingers never touched in
verification is turned down (the policy does the task without it, so nothing shows the part works).
Strength is only known after verification, so a tie on success does not rank by it; when none of the
first `tries` verified parts holds, the part carried from the last printouts is tried next (it held
then: a weaker part does not replace it), and if it does not hold either, the strongest tried is the
part and README.md says it may break. The ones before it are listed with the reason.

The runs already carried in `out/<task>-<hand>/<run name>/` are candidates as well: results/ keeps
no policies, so on a fresh clone they are the only runs that can be exported again, and an
environment keeps its part unless a better run with a policy is there.

    <out>/README.md                    the parts: eval success, parity, print time and grams
    <out>/<task>-<hand>/               `fab export` of the chosen run, verified (parity, trajectory, GIF)
                                       and sliced (report.json gains PrusaSlicer's time and grams)
    <out>/<task>-<hand>/printout.json  the run chosen and the better-ranked runs turned down, and why
    <out>/<task>-<hand>/<run name>/    the run's config.json, design.json, metrics.csv, eval.json and
                                       policy.pt, so `fab verify <out>/<task>-<hand>` and
                                       `fab export --run <out>/<task>-<hand>/<run name>` need no training

G-code is not kept (`fab slice <out>/<task>-<hand>` writes it); the 3MF project `part.3mf` is.
Everything is built in a hidden staging folder inside `out`; only when every environment is done
are the folders moved onto their names (an environment without a part loses its old folder) and
README.md written, so a failure before that leaves `out` as it was.
"""

from __future__ import annotations

import functools
import json
import logging
import math
import shutil
import tempfile
from dataclasses import dataclass
from pathlib import Path

from learn.common.atomic_files import write_text_atomic
from learn.design.design_file import load_design
from learn.design.params import DesignError
from learn.design.print_estimate import estimate as estimate_print_cost
from learn.methods.registry import METHODS
from learn.objects.catalogue import ObjectError
from learn.runs.folder import RunError
from learn.runs.records import ENVS, EVAL_FILE, ResultsError, RunRecord, load_results, print_estimator, read_run

from .durations import format_duration
from .errors import FabError
from .export import REPORT_FILE, export_run, recorded_run_dir, replace_dir
from .options import FabOptions, get_printer
from .strength import SAFETY_FACTOR, weakest_factor
from .verdicts import TRAJECTORY_FRACTION

MAX_PRINT_MIN = 120.0
"""a part estimated to print longer ranks after every part within it: two hours, an afternoon's print"""

log = logging.getLogger(__name__)

README_FILE = "README.md"
PRINTOUT_FILE = "printout.json"
RUN_FILES = ("config.json", "design.json", "metrics.csv", "eval.json", "policy.pt")
_ENV_NAMES = frozenset(f"{task}-{hand}" for task, hand in ENVS)


class PrintoutError(FabError):
    """The results cannot give printouts (missing, empty, or the slicer is not installed)."""


@dataclass(frozen=True)
class PrintoutOptions:
    min_success: float = 0.8
    """the least evaluation success of a run whose part is printed"""
    printer: str = "ender3"
    episodes: int = 20
    """verification episodes per condition"""
    threshold: float = 0.9
    """the least parity ratio that passes"""
    trajectory_fraction: float = TRAJECTORY_FRACTION
    """the least open-loop success of a Panda part's timed trajectories, as a fraction of closed-loop"""
    workers: int = 2
    """verification worker processes"""
    slice: bool = True
    """slice with PrusaSlicer for print time and grams"""
    min_strength: float = SAFETY_FACTOR
    """the least safety factor of a part's weakest strength check (its layers, its mount) under the
    verification's design load (capped at the hand's limit); a weaker part is not printed"""
    allow_weak: bool = False
    """print the strongest part tried when none reaches `min_strength` (with a warning), instead of none"""
    tries: int = 3
    """verified parts per environment compared for strength at most (each verification takes minutes)"""
    max_print_min: float = MAX_PRINT_MIN
    """a part estimated to print longer ranks after every part within it (README.md marks it)"""


@dataclass(frozen=True)
class Printout:
    """One environment's outcome: its part (`run`, `report`) or none, and the candidates turned down."""

    task: str
    hand: str
    run: RunRecord | None
    report: dict | None
    rejected: tuple[tuple[str, str], ...]  # (run name, why)
    best: RunRecord | None  # the best run with an adaptation, whether or not it qualified

    @property
    def env(self) -> str:
        return f"{self.task}-{self.hand}"


def rank_key(run: RunRecord, max_print_min: float = MAX_PRINT_MIN) -> tuple:
    minutes = estimated_print_min(run)
    return (minutes > max_print_min, -run.eval_success, minutes,
            run.steps_to_80 if run.steps_to_80 is not None else math.inf, run.name)


def estimated_print_min(run: RunRecord) -> float:
    """The print time of the run's design as its design step estimates it (the run's estimator; no CAD,
    no slicer); inf for a design.json or config that cannot be read (its export turns the run down with
    the reason)."""
    return _print_min_of(run.run_dir)


@functools.lru_cache(maxsize=None)  # ranking, candidates and --list each ask; the design builds a mesh
def _print_min_of(run_dir: Path) -> float:
    try:
        design, version = load_design(run_dir), print_estimator(run_dir)
    except (DesignError, ObjectError, RunError):
        return math.inf
    return estimate_print_cost(design.params, design.spec.site.kind, version=version).minutes


def with_design(runs: list[RunRecord], task: str, hand: str, max_print_min: float = MAX_PRINT_MIN) -> list[RunRecord]:
    """The runs of an environment with a printable design of their own, best first."""
    return sorted((r for r in runs if (r.cell.task, r.cell.hand) == (task, hand)
                   and r.cell.design != "none" and not METHODS[r.cell.method].universal),
                  key=lambda r: rank_key(r, max_print_min))


def candidates(runs: list[RunRecord], task: str, hand: str, min_success: float,
               max_print_min: float = MAX_PRINT_MIN) -> list[RunRecord]:
    return [r for r in with_design(runs, task, hand, max_print_min)
            if r.eval_success >= min_success and r.has_policy]


def setting_text(run: RunRecord) -> str:
    """Where the run departs from the paper's setting, in words (README.md says why each part is there)."""
    cell = run.cell
    words = ["print budget" if cell.cost_tag else "paper's free design step"]
    if cell.demo_tag:
        words.append("demonstration start")
    if cell.gripper_deadband:
        words.append("gripper hysteresis")
    if cell.ppo_tag:
        words.append(f"PPO {cell.ppo_tag}")
    return ", ".join(words)


def load_runs(results: list[Path]) -> list[RunRecord]:
    """The finished runs of every results folder; PrintoutError when one is missing or empty."""
    runs = []
    for folder in results:
        try:
            runs += load_results(Path(folder)).runs
        except ResultsError as exc:
            raise PrintoutError(str(exc)) from None
    return runs


def environments(runs: list[RunRecord]) -> list[tuple[str, str]]:
    """(task, hand) of every environment: the six built-in ones first, then the other objects' that
    `runs` (with the carried ones) have, by name."""
    others = {(r.cell.task, r.cell.hand) for r in runs} - set(ENVS)
    return list(ENVS) + sorted(others)


def carried_runs(out: Path) -> list[RunRecord]:
    """The runs that earlier printouts carry in `out/<task>-<hand>/<run name>/` (with their policy)."""
    found = []
    for env_dir in sorted(p for p in Path(out).glob("*") if (p / REPORT_FILE).is_file() or p.name in _ENV_NAMES):
        for folder in sorted(p for p in env_dir.glob("*") if (p / EVAL_FILE).is_file()):
            try:
                found.append(read_run(folder))
            except ResultsError as exc:
                log.warning("%s: %s", folder, exc)
    return found


def with_carried(runs: list[RunRecord], carried: list[RunRecord]) -> list[RunRecord]:
    """`runs` and the carried runs, one record per run name: the one with a policy if either has it."""
    by_name = {r.name: r for r in runs}
    for run in carried:
        if run.name not in by_name or (run.has_policy and not by_name[run.name].has_policy):
            by_name[run.name] = run
    return sorted(by_name.values(), key=lambda r: r.name)


def ranking_lines(results: list[Path], out: Path, options: PrintoutOptions | None = None) -> list[str]:
    """`fab printouts --list`: per environment its runs with a design of their own in the order they
    would be tried (the candidates), then those that cannot be (below the least success, no policy
    here); nothing is exported."""
    options = PrintoutOptions() if options is None else options
    runs = with_carried(load_runs(results), carried_runs(out))
    lines = []
    for task, hand in environments(runs):
        ranked = with_design(runs, task, hand, options.max_print_min)
        tried = {r.name for r in candidates(runs, task, hand, options.min_success, options.max_print_min)}
        lines.append(f"{task}-{hand}: {len(tried)} candidate(s) of {len(ranked)} run(s) with a design")
        for run in sorted(ranked, key=lambda r: (r.name not in tried, rank_key(r, options.max_print_min))):
            minutes = estimated_print_min(run)
            steps = "never" if run.steps_to_80 is None else f"{run.steps_to_80 / 1000:.0f}k"
            why = ("" if run.name in tried else "  (below the least success)"
                   if run.eval_success < options.min_success else "  (no policy.pt here)")
            where = "  [carried]" if run.run_dir.parent.parent == Path(out) else ""
            time_text = format_duration(minutes * 60) if math.isfinite(minutes) else "?"
            lines.append(f"  {run.eval_success:.2f}  {time_text:>12}"
                         f"  80 % at {steps:>5}  {run.name}{where}{why}")
    return lines


def make_printouts(results: list[Path], out: Path, options: PrintoutOptions | None = None,
                   progress=lambda line: None, only: tuple[str, ...] = (), readme_only: bool = False) -> list[Printout]:
    """Choose, export, verify and slice every environment's part into `out` (see the module docstring);
    with `only` (environment names), those environments' parts, the others kept as they are; with
    `readme_only`, none: README.md is written from the parts `out` holds (printouts made apart, e.g.
    on several machines, and copied together)."""
    options = PrintoutOptions() if options is None else options
    runs = load_runs(results)
    out = Path(out)
    if out.exists() and not out.is_dir():
        raise PrintoutError(f"--out {out} is a file; give a folder")
    carried = carried_runs(out)
    runs = with_carried(runs, carried)
    envs = environments(runs)
    unknown = sorted(set(only) - {f"{task}-{hand}" for task, hand in envs})
    if unknown:
        known = ", ".join(f"{task}-{hand}" for task, hand in envs)
        raise PrintoutError(f"--env {unknown[0]}: no runs of it here (environments: {known})")
    if options.slice:
        from .slice import find_slicer

        find_slicer()
    existed = out.is_dir()
    out.mkdir(parents=True, exist_ok=True)
    staging = Path(tempfile.mkdtemp(prefix=".printouts.tmp-", dir=out))
    try:
        carried_names = frozenset(r.name for r in carried)
        remade = (lambda env: False) if readme_only else (lambda env: not only or env in only)
        printouts = [_choose(runs, task, hand, staging, options, progress, carried_names)
                     if remade(f"{task}-{hand}") else _kept(out, task, hand, runs)
                     for task, hand in envs]
        for p in printouts:
            final = out / p.env
            if not remade(p.env):
                continue
            if p.run is not None:
                write_text_atomic(staging / p.run.name / PRINTOUT_FILE, json.dumps(
                    {"run": p.run.name, "turned_down": [list(r) for r in p.rejected]}, indent=2) + "\n")
                replace_dir(staging / p.run.name, final)
            elif (final / REPORT_FILE).is_file():
                shutil.rmtree(final)  # an earlier part of this environment that no longer qualifies
        write_text_atomic(out / README_FILE, render_readme(printouts, results, out, options))
    except BaseException:
        if not existed and not any(p for p in out.iterdir() if p != staging):
            shutil.rmtree(out, ignore_errors=True)
        raise
    finally:
        shutil.rmtree(staging, ignore_errors=True)
    return printouts


def _kept(out: Path, task: str, hand: str, runs: list[RunRecord]) -> Printout:
    """An environment left as `out` holds it (not named by `--env`): its part as its report says."""
    folder = out / f"{task}-{hand}"
    ranked = with_design(runs, task, hand)
    best = ranked[0] if ranked else None
    try:
        report = json.loads((folder / REPORT_FILE).read_text())
        chosen = json.loads((folder / PRINTOUT_FILE).read_text()) if (folder / PRINTOUT_FILE).is_file() else {}
    except FileNotFoundError:
        return Printout(task, hand, None, None, (), best)
    except (OSError, ValueError) as exc:
        raise PrintoutError(f"{folder}: its report cannot be read ({exc}); "
                            f"remake it with --env {task}-{hand}") from None
    name = chosen.get("run") or Path(report.get("run_dir", "")).name
    try:
        run = read_run(folder / name)
    except ResultsError as exc:
        raise PrintoutError(f"{folder}: {exc}; remake it with --env {task}-{hand}") from None
    return Printout(task, hand, run, report, tuple(tuple(r) for r in chosen.get("turned_down", ())), best)


def _choose(runs, task, hand, staging: Path, options: PrintoutOptions, progress, carried: frozenset[str]) -> Printout:
    """The first candidate whose part exports, passes parity and holds (`min_strength`); once `tries`
    verified parts have not held, only the parts carried in `out` are still tried (an environment keeps
    a part that holds rather than print a weaker one); if none holds, the strongest tried."""
    ranked = with_design(runs, task, hand, options.max_print_min)
    rejected, weak = [], []  # weak: (factor, check, run, report) of verified parts below min_strength
    chosen = None
    for run in candidates(runs, task, hand, options.min_success, options.max_print_min):
        if len(weak) >= options.tries and run.name not in carried:
            continue
        report = _verified_part(run, staging, options, progress, rejected)
        if report is None:
            continue
        if not report["strength"].get("checks"):  # a part nobody touches proves nothing about itself
            shutil.rmtree(staging / run.name)
            rejected.append((run.name, "the fingers never touched the part in verification: the policy does the "
                                       "task without it"))
            progress(f"{task}-{hand}: {run.name} turned down: the fingers never touched the part")
            continue
        factor, check = weakest_factor(report["strength"])
        if factor >= options.min_strength:
            chosen = (run, report)
            break
        progress(f"{task}-{hand}: {run.name} is predicted to break ({check} safety factor {factor:.2f})")
        weak.append((factor, check, run, report))
    if chosen is None and weak and options.allow_weak:
        strongest = max(weak, key=lambda w: w[0])
        weak.remove(strongest)
        chosen = strongest[2:]
    for factor, check, run, _ in weak:
        shutil.rmtree(staging / run.name)
        rejected.append((run.name, f"predicted to break under the design load: {check} safety factor {factor:.2f} "
                                   f"(< {options.min_strength:g})"))
    if chosen is None:
        return Printout(task, hand, None, None, tuple(rejected), ranked[0] if ranked else None)
    run, report = chosen
    if options.slice:
        report = slice_kept(run, staging / run.name, options)
    return Printout(task, hand, run, report, tuple(rejected), ranked[0])


def _verified_part(run: RunRecord, staging: Path, options: PrintoutOptions, progress, rejected: list) -> dict | None:
    """The report of `run`'s exported part if it exports and passes parity; else None, and the run is
    appended to `rejected` with the reason."""
    progress(f"{run.cell.task}-{run.cell.hand}: exporting {run.name} (eval success {run.eval_success:.2f})")
    try:
        return export_verified(run, staging, options)
    except (FabError, DesignError, ObjectError) as exc:
        if isinstance(exc, PrintoutError):
            raise
        reason = str(exc).splitlines()[0]
        log.warning("%s: %s", run.name, reason)
        progress(f"{run.cell.task}-{run.cell.hand}: {run.name} turned down: {reason}")
        rejected.append((run.name, reason))
        return None


class ParityFailed(FabError):
    """The exported part does not pass the verification's verdict (parity, or the Panda's open-loop replay)."""


def export_verified(run: RunRecord, staging: Path, options: PrintoutOptions) -> dict:
    """`fab export` (with verification) of `run` into `staging/<run name>/`, carrying the run's small
    files and policy; returns the report (parity and strength measured, not yet sliced)."""
    from .handoff import verify_export
    from .verify import VerifyOptions

    verified = {}

    def finish(folder: Path, report: dict) -> None:
        carried = folder / run.name
        carried.mkdir()
        for name in RUN_FILES:
            if (run.run_dir / name).is_file():
                shutil.copy2(run.run_dir / name, carried / name)
        # the printout is verified with, and names, the copy it carries: the results folder it came
        # from is not in the printout, and the staging folder is not where the printout ends up
        report["run_dir"] = recorded_run_dir(carried, folder)
        report.pop("run_dir_seal", None)  # the carried copy is inside the printout: no seal needed
        verified["result"] = verify_export(folder, carried, VerifyOptions(
            episodes=options.episodes, threshold=options.threshold, trajectory_fraction=options.trajectory_fraction,
            workers=options.workers), report=report)

    result = export_run(run.run_dir, staging, FabOptions(printer=get_printer(options.printer)), finish=finish)
    parity, open_loop = verified["result"].parity, verified["result"].open_loop
    if parity.verdict != "pass":
        shutil.rmtree(result.out_dir)
        ratio = "undefined" if parity.ratio is None else f"{parity.ratio:.2f}"
        raise ParityFailed(f"sim-print parity {parity.verdict}: exported {parity.exported:.2f} vs ideal "
                           f"{parity.ideal:.2f} (ratio {ratio}, threshold {options.threshold})")
    if open_loop.passed is False:  # the robot's file would not do what the policy does
        shutil.rmtree(result.out_dir)
        raise ParityFailed(f"the robot's open-loop replay fails: {open_loop.reason}")
    return json.loads((result.out_dir / REPORT_FILE).read_text())


def slice_kept(run: RunRecord, folder: Path, options: PrintoutOptions) -> dict:
    """`fab slice` of the chosen part (report.json gains print time and grams), G-code not kept."""
    from .slice import slice_export

    try:
        slice_export(folder, options.printer)
    except FabError as exc:
        raise PrintoutError(f"{run.name}: {exc}") from None
    for gcode in folder.glob("*.gcode"):
        gcode.unlink()
    return json.loads((folder / REPORT_FILE).read_text())


# ---------------------------------------------------------------------------------------- README.md
def render_readme(printouts: list[Printout], results: list[Path], out: Path, options: PrintoutOptions) -> str:
    sources = " ".join(str(r) for r in results)
    lines = [
        "# Printouts: the proven part of each environment\n",
        f"Generated by `fab printouts {sources} --out {out}`; do not edit by hand. Per environment (task x hand): "
        "the finished run with a learned or fixed design of its own (not Control UP, which has no design), a part "
        f"estimated to print within {options.max_print_min:g} min before any longer one, then the highest evaluation "
        f"success (at least {options.min_success:g}; ties: the shorter print as the design step estimates it, then "
        "fewer steps to 80 % training success; the runs carried here count too), exported by `fab export` for the "
        f"{options.printer} and verified ({options.episodes} episodes per condition, parity threshold "
        f"{options.threshold:g}), taken if its weakest strength check (interlayer or glued joint, under the "
        "verification's design finger load, a simulated upper bound) has a safety factor of at least "
        f"{options.min_strength:g}, else the next (if none of the first {options.tries} verified parts reaches it: "
        "the part carried here if it does, else the strongest tried)"
        f"{', then sliced by PrusaSlicer' if options.slice else ''}. "
        "Each folder holds the print-ready STLs (mm, print orientation), `part.png`, `report.json` (checks, "
        "parity, strength, slicing), `assembly.pdf` (one page: print, mount, robot, verdict), the drilling "
        "template of a face mount (`template.pdf`), the Panda's trajectories (`trajectory_panda*`, "
        "`run_on_franka.py`), `parity.png`, `rollout.gif`, the simulation files (`sim/`) and the run "
        "itself (`<run name>/`: config, design, metrics, evaluation and the final policy)"
        f"{', and `part.3mf` (the PrusaSlicer project: pieces on the bed, print settings)' if options.slice else ''}. "
        "G-code is not kept; "
        "other exports written here (`fab export --out printouts/`) are not committed.\n",
        "| environment | part | run | setting | design | eval success | parity ratio (exported / ideal) "
        "| robust success | open loop | strength (weakest safety factor) | print time | PLA |",
        "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |",
    ]
    for p in printouts:
        if p.run is None:
            lines.append(f"| {p.env} | no part: {_why_none(p, options)} | | | | | | | | | | |")
            continue
        r, parity = p.report, p.report["parity"]
        slicing = (r.get("slicing") or {}).get(options.printer)
        time_text = format_duration(slicing["print_time_s"]) if slicing else "not sliced"
        if slicing and slicing["print_time_s"] > options.max_print_min * 60:
            time_text += f" (over {options.max_print_min:g} min)"
        grams = f"{slicing['filament_g']:.1f} g" if slicing else f"{r['simulation']['mass_kg'] * 1000:.1f} g (model)"
        lines.append(
            f"| {p.env} | [{p.env}/]({p.env}/){_page_link(out, p.env)} | `{p.run.name}` | {setting_text(p.run)} | "
            f"{_design_text(r)} | "
            f"{p.run.eval_success:.2f} ({p.run.eval_episodes} episodes) | {parity['ratio']:.2f} "
            f"({parity['exported_success']:.2f} / {parity['ideal_success']:.2f}) | {parity['robust_success']:.2f} | "
            f"{parity['open_loop_success']:.2f} | {_strength_text(r['strength'], options)} | {time_text} | {grams} |")
    turned_down = [(p.env, name, why) for p in printouts for name, why in p.rejected]
    if turned_down:
        lines += ["", "Turned down (a better-ranked run whose part failed or is predicted to break):", ""]
        lines += [f"- {env}: `{name}`: {why}" for env, name, why in turned_down]
    lines += ["", "On a fresh clone, without training:", "", "```bash",
              "fab verify printouts/<environment>                   # re-simulates the part with the carried policy",
              "fab export --run printouts/<environment>/<run name> --out /tmp/printouts   # the same export again",
              "fab slice printouts/<environment>                    # G-code for the printer (not kept here)",
              "```", ""]
    return "\n".join(lines)


def _page_link(out: Path, env: str) -> str:
    """The assembly page's link, for a part exported since export folders have one."""
    return f", [assembly page]({env}/assembly.pdf)" if (Path(out) / env / "assembly.pdf").is_file() else ""


def _why_none(p: Printout, options: PrintoutOptions) -> str:
    if p.best is None:
        return "no finished free run with a design of its own yet"
    if p.rejected:
        return "every qualifying run's part failed (below)"
    if p.best.eval_success < options.min_success:
        return (f"no run reaches {options.min_success:g} evaluation success yet (best: `{p.best.name}`, "
                f"{p.best.eval_success:.2f})")
    return f"the best run `{p.best.name}` has no final policy (policy.pt) here"


def _strength_text(section: dict, options: PrintoutOptions) -> str:
    factor, check = weakest_factor(section)
    if check is None:
        return "not loaded"
    where = "glued joint" if check.startswith("strength_joint") else "layers"
    warning = f", below {options.min_strength:g}: may break" if factor < options.min_strength else ""
    return f"{factor:.2f} ({where}{warning})"


def _design_text(report: dict) -> str:
    params = report["params"]
    shape = params.get("shape")
    pieces = ", ".join(" x ".join(f"{v:.0f}" for v in piece["size_mm"]) for piece in report["pieces"])
    return f"{report['design_space']}{f' ({shape})' if shape else ''}: {len(report['pieces'])} piece(s), {pieces} mm"
