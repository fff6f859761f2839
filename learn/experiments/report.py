"""`learn report results/<sweep> [results/<other> ...] --out docs/`: `RESULTS.md` and its figures from
the runs of one or more results folders.

Writes into `out`: the figures of `learn plot` (`fig3_success.png`, `fig3_success_chain.png`, `fig4_low_friction.png`,
`fig5_designs_<space>.png`; a figure without runs is not written, and an old copy of it is removed
so the folder matches the document) and `RESULTS.md`:
- how complete the grid is: per sweep spec (`sweeps/*.toml` unless given), its runs finished, in
  progress and not started, and the finished runs outside every spec;
- every claim of the paper's section IV-B with its verdict and the comparisons behind it, each with
  its effect, 95 % interval and p-values (`learn.experiments.claims`: computed from the numbers, nothing is
  written by hand);
- the figures;
- per environment (task x hand), the free runs grouped over seeds: evaluation success (mean +-
  standard error over seeds, and each seed's 95 % Wilson interval over its episodes), final and
  last-10-iteration training success, steps to 80 % training success (first iteration and
  sustained over 5, `learn.runs.curve_measures`; for Control UP + CMA-ES counted as the paper counts them,
  its Control UP run's steps first, and from the start of its own design search);
- the variants (a priced design step, names ending -w<weight>-b<budget>; gripper hysteresis, -g<band>;
  a control actor cloned from n demonstrations, -d<n>; PPO settings other than the preset's,
  -ppo.<key>=<value>) in their own table, beside their counterparts in the paper's setting:
  not part of its comparison.
Every run is read from its run folder (`learn.experiments.groups`). The document has no date or absolute
path, so regenerating it from the same runs changes nothing.
"""

from __future__ import annotations

import math
from pathlib import Path

from learn.common.atomic_files import write_text_atomic
from learn.common.folder_files import PROJECT_DIR
from learn.experiments.claims import (
    GAP,
    LOW_FRICTION,
    PAPER_SPACES,
    SEEDS_PER_CELL,
    STEPS80,
    Claim,
    Comparison,
    Group,
    Side,
    eval_group,
    paper_claims,
)
from learn.experiments.design_gallery import FAILED_BELOW, GALLERY_SPACES
from learn.experiments.groups import GroupKey, eval_estimate, group_runs, seed_estimate
from learn.experiments.plots import NOT_DRAWN, SMOOTH_ITERATIONS, write_figures
from learn.experiments.seed_stats import ALPHA
from learn.experiments.sweep_spec import load_spec
from learn.runs.curve_measures import FINAL_ITERATIONS, SUSTAINED_ITERATIONS
from learn.runs.names import SweepError
from learn.runs.records import ENVS, ResultsFolder, RunRecord, load_all

REPORT_FILE = "RESULTS.md"
SPECS_DIR = PROJECT_DIR / "sweeps"


def shipped_specs() -> list[Path]:
    """The sweep specs of sweeps/ (campaign/, practical/, examples/, studies/), in the order of their names."""
    return sorted(SPECS_DIR.rglob("*.toml"), key=lambda p: p.name)
_CURVES = ("each curve the mean over seeds of a centred moving average of training success over "
           f"{SMOOTH_ITERATIONS} iterations (16 episodes a PPO iteration; for CMA-ES a generation's episodes), "
           "the band +- one standard error over seeds; one colour per curve in every figure")
FIGURES = {
    "fig3_success.png": "Figure 3: training success against environment steps at friction 1 in the paper's design "
                        f"spaces ({', '.join(PAPER_SPACES)}): ours and random design (dashed, a lighter shade) per "
                        "space, no adaptation, and CMA-ES (design and open-loop control, in the space its panel's "
                        f"title names); {_CURVES}",
    "fig3_success_chain.png": "Figure 3, chain design space: ours and random design in the chain space as in figure 3, "
                              f"drawn once each of its groups has at least {SEEDS_PER_CELL} seeds, rows only for the "
                              "hands it ran on",
    "fig4_low_friction.png": f"Figure 4: the Panda at friction {LOW_FRICTION:g} (solid) beside the same method at "
                             "friction 1 (dashed, no band); top row ours, random design and Control UP on their own "
                             "budget, bottom row Control UP + CMA-ES, whose steps count its Control UP run's first "
                             "(the paper's accounting), so its curves start where that run ended; " + _CURVES,
    **{f"fig5_designs_{s}.png": f"Figure 5: the learned {s} designs of ours after the design step, hand at its start "
                                "pose: per environment the seed with the best evaluation success (on its panel, with "
                                f"the seeds it was chosen from), marked failed (red) below {FAILED_BELOW:g}; rows only "
                                "for the hands the space ran on"
       for s in GALLERY_SPACES},
}


def write_report(results: list[Path], out: Path, specs: list[Path] | None = None,
                 figures: bool = True) -> dict[str, Path | None]:
    """Figures and `RESULTS.md` of the runs of every folder of `results` into `out`; values are None for
    figures without runs.

    `specs`: the sweep specs the grid's completeness is measured against (default: `shipped_specs`).
    The document names `results` and `out` as given (pass them relative to the repository)."""
    results = [Path(r) for r in results]
    folder = load_all(results)
    out = Path(out)
    written = write_figures(list(folder.runs), out) if figures else {}
    specs = shipped_specs() if specs is None else [Path(s) for s in specs]
    command = f"learn report {' '.join(map(str, results))} --out {out}"
    text = render_report(folder, command, specs, {k: v is not None for k, v in written.items()})
    written[REPORT_FILE] = write_text_atomic(out / REPORT_FILE, text)
    return written


# ---------------------------------------------------------------------------------------- the document
def render_report(folder: ResultsFolder, command: str, specs: list[Path], figures: dict[str, bool]) -> str:
    groups = group_runs(folder.runs)
    claims = paper_claims(groups)
    free = sum(not r.variant for r in folder.runs)
    parts = [
        "# Results: the paper's experiments (section IV-B) and ours\n",
        f"Generated by `{command}` from the run folders: {len(folder.runs)} finished runs "
        f"({free} in the paper's setting, {len(folder.runs) - free} variants), {len(folder.in_progress)} in progress. "
        "Do not edit by hand: run the command again as runs finish.\n",
        _completeness(folder, specs),
        _claims_section(claims),
        _figures_section(figures),
        _environments_section(groups),
        _variants_section(groups),
    ]
    return "\n".join(p.rstrip("\n") + "\n" for p in parts)


def _completeness(folder: ResultsFolder, specs: list[Path]) -> str:
    finished = {r.name for r in folder.runs}
    running = set(folder.in_progress)
    lines = ["## How complete the grid is\n"]
    if not specs:
        lines.append("No sweep specs given: the grid's size is unknown.\n")
    else:
        lines += ["| sweep spec | runs | finished | in progress | not started | environment steps left |",
                  "| --- | --- | --- | --- | --- | --- |"]
    planned: set[str] = set()
    left_by_name: dict[str, int] = {}  # specs overlap (campaign_baselines holds campaign_up_panda's cells)
    for path in specs:
        try:
            cells = load_spec(path).cells()
        except SweepError as exc:
            lines.append(f"| `{path.name}` | unreadable: {exc} | | | | |")
            continue
        names = [c.name for c in cells]
        planned |= set(names)
        done, now = sum(n in finished for n in names), sum(n in running for n in names)
        # a run in progress counts whole: results/ keeps no checkpoints, so this reads the same on any clone
        left = {c.name: c.steps for c in cells if c.name not in finished}
        left_by_name.update(left)
        not_started = len(names) - done - now
        lines.append(f"| `{path.name}` | {len(names)} | {done} | {now} | {not_started} | "
                     f"{_steps_text(sum(left.values()))} |")
    if left_by_name:
        total = _steps_text(sum(left_by_name.values()))
        lines.append(f"\n{total} environment steps left in all, {len(left_by_name)} runs "
                     "(a run in two specs counted once, a run in progress counted whole).")
    outside = sorted(finished - planned) if specs else []
    if outside:
        lines.append(f"\nFinished runs outside these specs: {', '.join(f'`{n}`' for n in outside)}.")
    if folder.unreadable:
        lines.append("\nUnreadable run folders (left out): "
                     + "; ".join(f"`{name}` ({why})" for name, why in folder.unreadable) + ".")
    return "\n".join(lines) + "\n"


def _steps_text(steps: int) -> str:
    return "0" if steps == 0 else f"{steps / 1e6:.2f}M"


def _claims_section(claims: list[Claim]) -> str:
    lines = ["## The paper's claims (section IV-B) against our runs\n",
             "Each claim is a fixed list of comparisons between groups of seeds (same environment and friction, free "
             "design step); seeds are the unit, one value each. Side A is the group the claim is about, side B the "
             "other. Converged performance is evaluation success (deterministic policy); sample efficiency is steps "
             "to 80 % training success (the first iteration at 0.8), where both sides are seen up to the same "
             "horizon, the shorter of their shortest runs, and a seed that had not reached 80 % by then counts as "
             "the horizon. Each comparison is Welch's t-test over seeds (two-sided; the low-friction gap as a "
             "difference of two differences of four groups): *A ahead by* is the difference of the means (higher "
             "success, fewer steps, a larger gap) with its 95 % t interval, *p* its p-value. A claim's comparisons "
             "are one family: *p (Holm)* is Holm-corrected over the comparisons run, and a comparison is **for** "
             f"when that is below {ALPHA:g} in the claim's direction, **against** when below it in the other, "
             "**inconclusive** otherwise. A tie is never agreement, and the exception (A *not* better than B) needs "
             "B significantly ahead. The \"occasionally\" claim counts a task for when a seed's evaluation success "
             "is above 0 by its 95 % Wilson interval (a success in any of its episodes). Verdict over the n "
             "comparisons run, k for and m against: **agrees** (k = n), **mostly agrees** (none against, k > n / 2), "
             "**mixed** (both), **against** (m > 0, none for: a claim about every task fails on one counterexample), "
             "**inconclusive** (the rest), **not yet run**; an \"occasionally\" claim agrees on one task. *So far* "
             f"while part of the claim's comparisons have not run or a group has fewer than {SEEDS_PER_CELL} seeds. "
             "With 3 seeds a side and families of up to 18, only large, consistent differences come out as for or "
             "against.\n",
             "| claim | verdict | on what it rests |", "| --- | --- | --- |"]
    lines += [f"| {c.title} | {_verdict_text(c)} | {c.reason} |" for c in claims]
    for claim in claims:
        heading = f"### {claim.title}: {claim.verdict}" + (" so far" if claim.is_partial else "")
        lines += ["", heading, "", f"> {claim.paper}", "", claim.reason + "."]
        if claim.note:
            lines.append(f"Note: {claim.note}.")
        if claim.run and claim.any_suffices:
            lines += ["", "| comparison | each seed's eval success [95 % Wilson interval] | outcome |",
                      "| --- | --- | --- |"]
            lines += [f"| {c.label} | {_seeds_text(c.claimed.group)} | {outcome} |"
                      for c, outcome in zip(claim.run, claim.outcomes, strict=True)]
        elif claim.run:
            lines += ["", "| comparison | measure | side A | side B | A ahead by [95 % interval] | p | p (Holm) | "
                          "outcome |", "| --- | --- | --- | --- | --- | --- | --- | --- |"]
            lines += [_comparison_row(c, p, outcome)
                      for c, p, outcome in zip(claim.run, claim.adjusted_p, claim.outcomes, strict=True)]
        missing = [c.label for c in claim.comparisons if not c.is_run]
        if missing:
            lines += ["", f"Not yet run ({len(missing)}): " + "; ".join(missing) + "."]
    return "\n".join(lines) + "\n"


def _verdict_text(claim: Claim) -> str:
    # A skimming reader sees the verdict column first: a partial grid must show there, not only in the reason.
    return f"**{claim.verdict}**" + (" *so far*" if claim.is_partial else "")


def _comparison_row(c: Comparison, p_holm: float, outcome: str) -> str:
    a, b = (_side_text(s, c) for s in c.tested_sides)
    test = c.test
    if test is None:
        effect, p = "no test (a group of one seed)", "-"
    else:
        effect = f"{_value_text(test.effect, c.measure, sign=True)} [{_value_text(test.low, c.measure, sign=True)}, " \
                 f"{_value_text(test.high, c.measure, sign=True)}]"
        p = _p_text(test.p)
    return f"| {c.label} | {c.measure} | {a} | {b} | {effect} | {p} | {_p_text(p_holm)} | {outcome} |"


def _value_text(value: float, measure: str, sign: bool = False) -> str:
    if measure == STEPS80:
        k = round(value / 1000)
        return f"{k:+d}k" if sign else f"{k}k"
    return f"{value:+.2f}" if sign else f"{value:.2f}"


def _p_text(p: float) -> str:
    return "< 0.001" if p < 0.001 else f"{p:.3f}"


def _side_text(side: Side, c: Comparison) -> str:
    """Mean +- s.e. over seeds, with the seeds behind it."""
    value = _value_text(side.mean, c.measure)
    if side.se is not None:
        value += f" +- {_value_text(side.se, c.measure)}"
    if c.measure == GAP:
        return f"{value} ({' and '.join(str(g.n) for g in side.groups)} seeds)"
    seeds = f"{side.group.n} seed{'s' if side.group.n > 1 else ''}"
    if c.measure == STEPS80:
        reached, horizon = sum(side.group.reached), _value_text(c.horizon, STEPS80)
        if reached == 0:
            return f"none by {horizon} ({seeds})"
        return f"{value} ({seeds}, {reached} reached by {horizon})"
    return f"{value} ({seeds})"


def _seeds_text(group: Group) -> str:
    """Each seed's evaluation success with its 95 % Wilson interval over its episodes."""
    return "; ".join(f"{v:.2f} [{low:.2f}, {high:.2f}]"
                     for v, (low, high) in zip(group.values, group.intervals(), strict=True))


def _figures_section(figures: dict[str, bool]) -> str:
    lines = ["## Figures\n"]
    if not figures:
        return "\n".join(lines + ["Not drawn (run without figures).\n"])
    for name, caption in FIGURES.items():
        if figures.get(name):
            lines += [f"{caption}:", "", f"![{name.removesuffix('.png')}]({name})", ""]
        else:
            lines += [f"{caption}: not drawn, {NOT_DRAWN.get(name, 'none of its runs has finished')}.", ""]
    return "\n".join(lines)


def _to80_cell(members: list[RunRecord], sustained: bool = False) -> str:
    """Steps to 80 % training success (first iteration, or `sustained` over SUSTAINED_ITERATIONS), mean +-
    s.e. over seeds with a seed that never reached it counted as its budget; (reached/seeds). A method
    whose steps count another run's first (up-cmaes: its Control UP run's, the paper's accounting) also
    gets its own steps alone, or says they are unknown."""
    at = [m.steps_to_80_sustained if sustained else m.steps_to_80 for m in members]
    reached = sum(s is not None for s in at)
    if reached == 0:
        return f"never (0/{len(members)})"
    text = f"{_steps_mean_text(at, [m.trained_steps for m in members])} ({reached}/{len(members)})"
    if not any(m.start_steps != 0 for m in members):
        return text
    if any(m.start_steps is None for m in members):
        return f"{text}; its own steps unknown (its Control UP run is not in the results)"
    own = [None if s is None else s - m.start_steps for s, m in zip(at, members, strict=True)]
    own_budgets = [m.trained_steps - m.start_steps for m in members]
    return f"{text}; its own steps alone: {_steps_mean_text(own, own_budgets, digits=1)}"


def _steps_mean_text(at: list[int | None], budgets: list[int], digits: int = 0) -> str:
    """Mean +- s.e. over seeds in thousands with `digits` decimals, a seed at None counted as its budget."""
    e = seed_estimate([s if s is not None else b for s, b in zip(at, budgets, strict=True)])
    return f"{e.mean / 1000:.{digits}f}k" + (f" +- {e.se / 1000:.{digits}f}k" if e.se is not None else "")


def _eval_cell(members: list[RunRecord]) -> str:
    return eval_estimate(members).text() if len(members) > 1 else f"{members[0].eval_success:.2f}"


def _row(key: GroupKey, members: list[RunRecord]) -> dict[str, str]:
    wall = [m.wall_s for m in members if not math.isnan(m.wall_s)]
    return {"design": key.design, "method": key.method, "friction": f"{key.friction:g}",
            "seeds": ", ".join(str(m.cell.seed) for m in members),
            "eval": _eval_cell(members), "wilson": _seeds_text(eval_group(members)),
            "final": seed_estimate([m.final_success for m in members]).text(),
            "final10": seed_estimate([m.final10_success for m in members]).text(),
            "first80": _to80_cell(members), "sustained80": _to80_cell(members, sustained=True),
            "steps": f"{max(m.trained_steps for m in members) / 1000:.0f}k",
            "wall": f"{sum(wall) / len(wall) / 60:.0f}" if wall else "-"}


MEASURE_COLUMNS = {  # the measures of a group of seeds, the same in both tables
    "eval": "eval success", "wilson": "eval success per seed [95 % Wilson]", "final": "final train success",
    "final10": f"last-{FINAL_ITERATIONS} train success", "first80": "steps to 80 %, first (reached)",
    "sustained80": f"steps to 80 %, {SUSTAINED_ITERATIONS} sustained (reached)"}
ENV_COLUMNS = {"design": "design", "method": "method", "friction": "friction", "seeds": "seeds", **MEASURE_COLUMNS,
               "steps": "steps", "wall": "wall min"}


def _table(columns: dict[str, str], rows: list[dict[str, str]]) -> str:
    lines = ["| " + " | ".join(columns.values()) + " |", "| " + " | ".join("---" for _ in columns) + " |"]
    lines += ["| " + " | ".join(row[c] for c in columns) + " |" for row in rows]
    return "\n".join(lines) + "\n"


def _environments_section(groups: dict[GroupKey, list[RunRecord]]) -> str:
    lines = ["## Per environment (free design step)\n",
             "Mean +- standard error over seeds (a single seed shows its value). Eval success: deterministic "
             "policy over the run's evaluation episodes (50 in the campaign); per seed with its 95 % Wilson interval "
             f"over those episodes. Last {FINAL_ITERATIONS}: training success averaged over the last "
             f"{FINAL_ITERATIONS} iterations (16 episodes each), where the final one is a single iteration. Steps to "
             "80 %: first, the first iteration with training success >= 0.8; sustained, the end of the first "
             f"{SUSTAINED_ITERATIONS} consecutive iterations averaging >= 0.8 (a curve that touches 0.8 once and "
             "falls back has the first, not the second); mean over seeds with a seed that never reached it counted "
             "as its budget; (reached) counts the seeds that did. Control UP + CMA-ES (up-cmaes) searches a design "
             "for a Control UP run's trained policy, and its steps count that run's first, as the paper counts them "
             "(its figure 4, and the claims above): its steps and steps to 80 % include them, and *its own steps "
             "alone* are the same measure counted from the start of its design search. The other methods count "
             "from 0.\n"]
    for task, hand in ENVS:
        rows = [_row(k, m) for k, m in groups.items() if (k.task, k.hand) == (task, hand) and not k.variant]
        lines.append(f"### {task}-{hand}\n")
        lines.append(_table(ENV_COLUMNS, rows) if rows else "No finished run yet.\n")
    return "\n".join(lines)


def _variants_section(groups: dict[GroupKey, list[RunRecord]]) -> str:
    variants = {k: m for k, m in groups.items() if k.variant}
    lines = ["## Variants of the paper's setting (print-aware design, gripper hysteresis, demonstrations, PPO)\n",
             "The design step paid for the print (`[cost]` of the spec: w<reward per gram>-b<print-minute budget>, "
             "-r<refusal at the budget>, -a<steps the budget anneals over>, -m<gram budget>, -sf<strength floor>, "
             "-e<print-cost estimator, from 2 on>), "
             "or the gripper action had hysteresis (g<deadband>), or the control actor started as a clone of n "
             "scripted demonstrations (d<n>, `learn.training.demo_start`), or PPO ran with settings other than its preset's "
             "(ppo.<key>=<value>, a spec's [ppo] table). Not part of the paper's comparison above; columns as in "
             "the tables per environment.\n"]
    if not variants:
        return "\n".join(lines + ["None finished yet.\n"])
    columns = {"env": "environment", "design": "design", "method": "method", "setting": "setting", "seeds": "seeds",
               **MEASURE_COLUMNS, "twin": "paper-setting counterpart's eval success"}
    rows = []
    for key, members in variants.items():
        twin = groups.get(GroupKey(key.task, key.hand, key.design, key.method, key.friction, ""))
        rows.append(_row(key, members) | {"env": key.env, "setting": key.variant,
                                          "twin": _eval_cell(twin) if twin else "not run"})
    return "\n".join(lines + [_table(columns, rows)])
