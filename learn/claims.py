"""The claims of the paper's section IV-B, checked against the finished runs of a results folder.

A claim is a fixed list of comparisons between two groups of seeds (same environment, friction and
free design step; priced runs never enter). A comparison's two sides are the group the paper says is
better and the other one, on one measure:
- converged performance: evaluation success (deterministic policy, the run's `eval.json`);
- sample efficiency: steps to 80 % training success, lower is better (a seed that never reached it
  counts as its budget; two sides that both never reached it are a tie).

Outcome: the difference of the means against twice its standard error (sqrt(se_a^2 + se_b^2)):
beyond it in the paper's direction "agrees", in the other "opposes", within it "tie". A group of one
seed has no seed-to-seed error: for evaluation success its binomial error over the episodes is used,
for steps to 80 % none, and then the sign of the difference decides ("provisional").

Verdict, over the comparisons whose both sides have run: all agree -> reproduced; none agrees ->
not reproduced; some do -> differs; none run -> not yet run. An "occasionally" claim (`any`) is
reproduced as soon as one comparison agrees. A verdict is partial ("so far") while some of its
comparisons have not run or a side has fewer than SEEDS_PER_CELL seeds.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from learn.hands import HANDS
from learn.objects import TASKS
from learn.results_data import ENVS, Estimate, GroupKey, RunRecord, eval_estimate, steps_estimate

PAPER_SPACES = ("primitive", "handle", "mesh")
NOMINAL_FRICTION, LOW_FRICTION = 1.0, 0.3
EVAL, STEPS80, GAP = "eval success", "steps to 80 %", "ours - random, eval success"
AGREES, OPPOSES, TIE = "agrees", "opposes", "tie"
REPRODUCED, NOT_REPRODUCED, DIFFERS, NOT_YET_RUN = "reproduced", "not reproduced", "differs", "not yet run"
ZERO = Estimate(0.0, 0.0, 0, "zero")
SEEDS_PER_CELL = 3  # the campaign's seeds per cell (issue 8: mean +- s.e. over >= 3 seeds)


@dataclass(frozen=True)
class Comparison:
    label: str
    measure: str  # EVAL, STEPS80 or GAP
    claimed: Estimate | None  # the side the paper says is better (None: not run)
    other: Estimate | None
    expect_better: bool = True  # False for the paper's exception: the claimed side is *not* better

    @property
    def is_run(self) -> bool:
        return self.claimed is not None and self.other is not None

    @property
    def _both_never(self) -> bool:
        return self.measure == STEPS80 and self.claimed.censored and self.other.censored

    @property
    def is_provisional(self) -> bool:
        """A side of one seed without an error: decided on the other side's error alone (or, if neither
        has one, on the sign of the difference)."""
        return self.is_run and not self._both_never and (self.claimed.se is None or self.other.se is None)

    @property
    def outcome(self) -> str | None:
        if not self.is_run:
            return None
        a, b = self.claimed, self.other
        if self._both_never:
            return TIE
        diff = (b.mean - a.mean) if self.measure == STEPS80 else (a.mean - b.mean)  # > 0: claimed is better
        # A side without an error (one seed's steps to 80 %) adds none: the margin is a lower bound then.
        margin = 2.0 * math.sqrt(sum(e.se ** 2 for e in (a, b) if e.se is not None))
        better = AGREES if diff > margin else OPPOSES if diff < -margin else TIE
        if self.expect_better:
            return better
        return OPPOSES if better == AGREES else AGREES


@dataclass(frozen=True)
class Claim:
    title: str
    paper: str  # the paper's words
    comparisons: tuple[Comparison, ...]
    any_suffices: bool = False  # an "occasionally" claim
    note: str = ""  # where our setting differs from the paper's

    @property
    def run(self) -> list[Comparison]:
        return [c for c in self.comparisons if c.is_run]

    @property
    def verdict(self) -> str:
        outcomes = [c.outcome for c in self.run]
        if not outcomes:
            return NOT_YET_RUN
        agree = outcomes.count(AGREES)
        if agree == len(outcomes) or (self.any_suffices and agree):
            return REPRODUCED
        return NOT_REPRODUCED if agree == 0 else DIFFERS

    @property
    def is_partial(self) -> bool:
        """Some comparisons not run yet, or run on fewer seeds than a cell gets: the verdict may still
        change as the grid fills."""
        run = self.run
        few_seeds = any(0 < side.n < SEEDS_PER_CELL for c in run for side in (c.claimed, c.other))
        return bool(run) and (len(run) < len(self.comparisons) or few_seeds)

    @property
    def reason(self) -> str:
        run = self.run
        if not run:
            return f"none of its {len(self.comparisons)} comparisons has both sides run yet"
        seeds = sorted({s.n for c in run for s in (c.claimed, c.other) if s.n})
        seed_text = f"{seeds[0]}" if len(seeds) == 1 else f"{seeds[0]}-{seeds[-1]}"
        outcomes = [c.outcome for c in run]
        text = (f"{len(run)} of {len(self.comparisons)} comparisons run, {seed_text} seed(s) per side: "
                f"{outcomes.count(AGREES)} agree, {outcomes.count(TIE)} within 2 s.e., "
                f"{outcomes.count(OPPOSES)} opposite")
        provisional = sum(c.is_provisional for c in run)
        if provisional:
            text += f"; {provisional} provisional (a side of one seed without an error)"
        return text


class _Groups:
    """Free (unpriced) groups of seeds by their key."""

    def __init__(self, groups: dict[GroupKey, list[RunRecord]]):
        self.groups = {k: v for k, v in groups.items() if not k.variant}

    def get(self, task, hand, design, method="ours", friction=NOMINAL_FRICTION) -> list[RunRecord] | None:
        return self.groups.get(GroupKey(task, hand, design, "ours" if design == "none" else method,
                                        float(friction), ""))

    def eval(self, *args, **kwargs) -> Estimate | None:
        members = self.get(*args, **kwargs)
        return eval_estimate(members) if members else None

    def steps(self, *args, **kwargs) -> Estimate | None:
        members = self.get(*args, **kwargs)
        return steps_estimate(members) if members else None

    def cells_of(self, method: str, task: str, hand: str) -> list[tuple[str, float]]:
        """(design, friction) of every free group of `method` in an environment."""
        return sorted({(k.design, k.friction) for k in self.groups
                       if k.method == method and k.task == task and k.hand == hand})


def _gap(ours: Estimate | None, random: Estimate | None) -> Estimate | None:
    if ours is None or random is None:
        return None
    se = None if ours.se is None or random.se is None else math.sqrt(ours.se ** 2 + random.se ** 2)
    return Estimate(ours.mean - random.mean, se, min(ours.n, random.n), "difference")


def _against_baseline(g: _Groups, method: str, measure: str) -> tuple:
    """Ours against a baseline the paper runs once per environment, on each design space (and friction)
    the baseline was run with; an environment without it is one comparison not yet run."""
    out = []
    for task, hand in ENVS:
        cells = g.cells_of(method, task, hand) or [(None, NOMINAL_FRICTION)]
        for design, friction in cells:
            label = f"{task}-{hand} {design or '(any space)'}" + (f", friction {friction:g}" if friction != 1 else "")
            read = g.steps if measure == STEPS80 else g.eval
            out.append(Comparison(f"{label}: ours vs {method}", measure,
                                  read(task, hand, design, "ours", friction) if design else None,
                                  read(task, hand, design, method, friction) if design else None))
    return tuple(out)


def _both_readings(g: _Groups, title: str, paper: str, pairs: list[tuple[str, str, str, str]]) -> tuple[Claim, Claim]:
    """A claim that one design space (learned by ours) performs better than another, read as evaluation
    success and, since the paper's figure 3 shows training curves, as steps to 80 %; `pairs` are
    (task, hand, the claimed space, the other space)."""
    def comparisons(measure: str) -> tuple[Comparison, ...]:
        read = g.steps if measure == STEPS80 else g.eval
        return tuple(Comparison(f"{t}-{h}: {better} vs {other}", measure, read(t, h, better), read(t, h, other))
                     for t, h, better, other in pairs)

    return (Claim(title, paper, comparisons(EVAL)),
            Claim(f"{title}, in sample efficiency", "(as above: figure 3's training curves)", comparisons(STEPS80)))


def paper_claims(groups: dict[GroupKey, list[RunRecord]]) -> list[Claim]:
    """Every claim of section IV-B, with its comparisons on these runs."""
    g = _Groups(groups)
    pairs = [(t, h, s) for t, h in ENVS for s in PAPER_SPACES]
    low_cells = {task: sorted({d for d, f in g.cells_of("ours", task, "panda") if f == LOW_FRICTION} & {
        d for d, f in g.cells_of("random", task, "panda") if f == LOW_FRICTION}) or [None] for task in TASKS}
    return [
        Claim("Adaptations beat no adaptation",
              "Figure 3 presents the training curves, showcasing the improvements achieved with adaptations "
              "compared to the no-adaptation baseline.",
              tuple(Comparison(f"{t}-{h} {s}: ours vs no adaptation", EVAL, g.eval(t, h, s), g.eval(t, h, "none"))
                    for t, h, s in pairs)),
        Claim("Optimised beats random, every task and design space",
              "For all of the tasks and all design parameterizations, optimized designs outperform random designs, "
              "except for Barrett-Drawer with Mesh.",
              tuple(Comparison(f"{t}-{h} {s}: ours vs random", EVAL, g.eval(t, h, s), g.eval(t, h, s, "random"))
                    for t, h, s in pairs if (t, h, s) != ("drawer", "barrett", "mesh")),
              note="read as evaluation success, which cannot tell two sides apart once both solve the task; the "
                   "paper's figure 3 shows training curves, read as steps to 80 % in the next claim"),
        Claim("Optimised beats random in sample efficiency, every task and design space",
              "(as above: figure 3's training curves)",
              tuple(Comparison(f"{t}-{h} {s}: ours vs random", STEPS80, g.steps(t, h, s), g.steps(t, h, s, "random"))
                    for t, h, s in pairs if (t, h, s) != ("drawer", "barrett", "mesh"))),
        Claim("The exception: Barrett-Drawer mesh, optimised does not beat random",
              "... except for Barrett-Drawer with Mesh.",
              (Comparison("drawer-barrett mesh: ours not above random", EVAL, g.eval("drawer", "barrett", "mesh"),
                          g.eval("drawer", "barrett", "mesh", "random"), expect_better=False),)),
        Claim("Ours beats CMA-ES in converged performance",
              "Compared to the CMA-ES baseline, our method achieves better converged performance ...",
              _against_baseline(g, "cmaes", EVAL), note="converged performance read as evaluation success"),
        Claim("Ours beats CMA-ES in sample efficiency",
              "... and sample efficiency.", _against_baseline(g, "cmaes", STEPS80)),
        *_both_readings(g, "Primitives are best for the drawer",
                        "the primitive parameterization performs better for the Drawer task",
                        [("drawer", h, "primitive", s) for h in HANDS for s in ("handle", "mesh")]),
        *_both_readings(g, "Handles are best for the box",
                        "while the handle parameterization performs better for the Box task",
                        [("box", h, "handle", s) for h in HANDS for s in ("primitive", "mesh")]),
        *_both_readings(g, "Meshes are worst", "In all cases, the mesh parameterization performs worst.",
                        [(t, h, s, "mesh") for t, h in ENVS for s in ("primitive", "handle")]),
        Claim("The Barrett hand occasionally succeeds without an adaptation",
              "It is also worth noting that the Barrett hand can occasionally learn to complete the tasks without "
              "adaptation.",
              tuple(Comparison(f"{t}-barrett: no adaptation vs zero", EVAL, g.eval(t, "barrett", "none"), ZERO)
                    for t in TASKS), any_suffices=True),
        Claim("The Barrett hand learns faster with an adaptation",
              "However, the Barrett hand can still use adaptation in order to learn faster.",
              tuple(Comparison(f"{t}-barrett {s}: ours vs no adaptation", STEPS80, g.steps(t, "barrett", s),
                               g.steps(t, "barrett", "none")) for t in TASKS for s in PAPER_SPACES)),
        Claim("At low friction the gap between ours and random is larger",
              "We find that, with the task being more difficult, the gap between \"Ours\" and \"Random Design\" is "
              "much larger than the gaps in Figure 3.",
              tuple(Comparison(f"{t}-panda {s or '(any space)'}: gap at friction {LOW_FRICTION:g} vs 1", GAP,
                               _gap(g.eval(t, "panda", s, "ours", LOW_FRICTION),
                                    g.eval(t, "panda", s, "random", LOW_FRICTION)) if s else None,
                               _gap(g.eval(t, "panda", s), g.eval(t, "panda", s, "random")) if s else None)
                    for t in TASKS for s in low_cells[t])),
        Claim("Ours is more sample-efficient than Control UP",
              "While separate optimization of design and control also solves the task, our method achieves higher "
              "sample efficiency.", _against_baseline(g, "control-up", STEPS80),
              note="the paper's figure 4 is at friction 0.3 on the Panda; compared here wherever both were run"),
        Claim("Ours is more sample-efficient than Control UP + CMA-ES",
              "(as above, for \"Control UP + CMA-ES\"; its steps include the Control UP run's)",
              _against_baseline(g, "up-cmaes", STEPS80),
              note="the paper's figure 4 is at friction 0.3 on the Panda; compared here wherever both were run"),
    ]
