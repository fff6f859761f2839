"""The claims of the paper's section IV-B, checked against the finished runs of a results folder.

A claim is a fixed list of comparisons between groups of seeds (same environment, friction and free
design step; priced runs never enter). Seeds are the unit: a group is one value per seed. A
comparison's side A is the group the claim says is better (for the exception, the one it says is
not), side B the other, on one measure:
- converged performance: evaluation success (deterministic policy, the run's `eval.json`);
- sample efficiency: steps to 80 % training success (the first iteration at 0.8), lower is better;
  both sides are seen up to the same horizon, the fewest steps any of their runs trained, and a seed
  that had not reached 80 % by then counts as the horizon (a lower bound, so such a side can only look
  better than it is; two sides that never reached it have no difference);
- the low-friction gap: ours minus random at friction 0.3 against the same difference at friction 1;
- "occasionally": one group's evaluation success above 0.

Test: Welch's t-test over seeds (`learn.experiments.seed_stats.welch_test`, two-sided; the gap as a difference of
differences of four groups), giving the effect (A ahead of B: higher success, fewer steps, a larger
gap) with its 95 % interval and a p-value. A claim's comparisons are one family: its p-values are
Holm-corrected over the comparisons run (a comparison with a side of one seed has no test and counts
as p = 1). A comparison is "for" when its corrected p is below ALPHA in the claim's direction,
"against" when below it in the other, and otherwise "inconclusive": a tie is never agreement, and the
exception ("A is not better than B") needs B significantly ahead. An "occasionally" comparison is for
when at least one seed's evaluation success is above 0 by its 95 % Wilson interval (any success in its
episodes), else inconclusive.

Verdict, over the n comparisons run, k for and m against: k = n "agrees"; none against and k > n / 2
"mostly agrees"; both "mixed"; m > 0 and none for "against" (a claim about every task and space
fails on one counterexample); otherwise "inconclusive". An "occasionally" claim agrees as soon as one
comparison is for. A verdict is partial ("so far") while some of its comparisons have not run or a group
has fewer than SEEDS_PER_CELL seeds.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from learn.experiments.groups import GroupKey
from learn.experiments.seed_stats import ALPHA, WelchTest, holm_adjust, welch_test, wilson_interval
from learn.methods.registry import WITHOUT_ADAPTATION
from learn.objects.catalogue import TASKS
from learn.runs.records import ENVS, RunRecord
from learn.sim.hands import HANDS

PAPER_SPACES = ("primitive", "handle", "mesh")
NOMINAL_FRICTION, LOW_FRICTION = 1.0, 0.3
EVAL, STEPS80, GAP = "eval success", "steps to 80 %", "ours - random, eval success"
ABOVE_ZERO = "eval success above 0"
FOR, AGAINST, INCONCLUSIVE = "for", "against", "inconclusive"  # a comparison's outcome
NOT_YET_RUN = "not yet run"
SEEDS_PER_CELL = 3  # the campaign's seeds per cell: a verdict on fewer is "so far"


@dataclass(frozen=True)
class Group:
    """One group of seeds on one measure: a value per seed (seed order)."""

    values: tuple[float, ...]
    reached: tuple[bool, ...] = ()  # steps to 80 %: whether each seed reached it (else its value is its budget)
    budgets: tuple[float, ...] = ()  # steps to 80 %: each seed's trained steps
    successes: tuple[int, ...] = ()  # evaluation success: each seed's successful episodes ...
    episodes: tuple[int, ...] = ()  # ... of its evaluation episodes

    @property
    def n(self) -> int:
        return len(self.values)

    @property
    def mean(self) -> float:
        return float(np.mean(self.values))

    @property
    def se(self) -> float | None:
        """Standard error of the mean over seeds; None for one seed."""
        return float(np.std(self.values, ddof=1) / np.sqrt(self.n)) if self.n > 1 else None

    def intervals(self) -> list[tuple[float, float]]:
        """Each seed's 95 % Wilson interval of its evaluation success."""
        return [wilson_interval(k, e) for k, e in zip(self.successes, self.episodes, strict=True)]

    def capped(self, horizon: float) -> Group:
        """Steps to 80 % seen up to `horizon` steps: a seed that reached it later, or never (its value its
        budget, at least the horizon), counts as the horizon and as not reached."""
        return Group(tuple(min(v, horizon) for v in self.values),
                     tuple(r and v <= horizon for r, v in zip(self.reached, self.values, strict=True)),
                     tuple(min(b, horizon) for b in self.budgets))


def eval_group(members: list[RunRecord]) -> Group:
    return Group(tuple(m.eval_success for m in members), successes=tuple(m.eval_successes for m in members),
                 episodes=tuple(m.eval_episodes for m in members))


def steps_group(members: list[RunRecord]) -> Group:
    """Steps to 80 % per seed, a seed that never reached it at its budget (its trained steps)."""
    return Group(tuple(float(m.steps_to_80 if m.steps_to_80 is not None else m.trained_steps) for m in members),
                 tuple(m.steps_to_80 is not None for m in members), tuple(float(m.trained_steps) for m in members))


@dataclass(frozen=True)
class Side:
    """One side of a comparison: a group of seeds, or for a gap a group's mean minus another's."""

    group: Group
    minus: Group | None = None

    @property
    def groups(self) -> tuple[Group, ...]:
        return (self.group,) if self.minus is None else (self.group, self.minus)

    @property
    def weights(self) -> tuple[float, ...]:
        return (1.0,) if self.minus is None else (1.0, -1.0)

    @property
    def mean(self) -> float:
        return sum(w * g.mean for w, g in zip(self.weights, self.groups, strict=True))

    @property
    def se(self) -> float | None:
        errors = [g.se for g in self.groups]
        return None if None in errors else float(np.sqrt(sum(e * e for e in errors)))

    @property
    def min_seeds(self) -> int:
        return min(g.n for g in self.groups)


@dataclass(frozen=True)
class Comparison:
    label: str
    measure: str  # EVAL, STEPS80, GAP or ABOVE_ZERO
    claimed: Side | None  # side A: the side the claim is about (None: not run)
    other: Side | None = None  # side B (none for ABOVE_ZERO)
    expect_better: bool = True  # False for the paper's exception: A is *not* better than B

    @property
    def is_run(self) -> bool:
        return self.claimed is not None and (self.other is not None or self.measure == ABOVE_ZERO)

    @property
    def sides(self) -> tuple[Side, ...]:
        return tuple(s for s in (self.claimed, self.other) if s is not None)

    @property
    def horizon(self) -> float | None:
        """Steps to 80 %: the steps both sides were watched for, the smaller of their shortest runs' budgets.
        Runs end at slightly different steps (and Control UP + CMA-ES's include Control UP's), so a seed
        that never reached 80 % would otherwise count as its own budget and two sides that never reached
        it would differ by their budgets."""
        if self.measure != STEPS80 or not self.is_run:
            return None
        return min(b for s in self.sides for g in s.groups for b in g.budgets)

    @property
    def tested_sides(self) -> tuple[Side, ...]:
        """The sides as tested: for steps to 80 %, seen up to the horizon (`Group.capped`)."""
        horizon = self.horizon
        if horizon is None:
            return self.sides
        return tuple(Side(s.group.capped(horizon), s.minus.capped(horizon) if s.minus else None)
                     for s in self.sides)

    @property
    def test(self) -> WelchTest | None:
        """Welch's test of A ahead of B (positive: A has the higher success, the fewer steps, the larger
        gap); None if not run, an "occasionally" comparison, or a group of one seed."""
        if not self.is_run or self.measure == ABOVE_ZERO:
            return None
        sign = -1.0 if self.measure == STEPS80 else 1.0  # fewer steps is better
        a, b = self.tested_sides
        return welch_test([g.values for g in a.groups + b.groups],
                          [sign * w for w in a.weights] + [-sign * w for w in b.weights])

    @property
    def p(self) -> float:
        """Two-sided p-value; 1 without a test (it still counts in its claim's family)."""
        test = self.test
        return 1.0 if test is None else test.p

    def outcome(self, p_adjusted: float | None = None) -> str:
        """FOR, AGAINST or INCONCLUSIVE; `p_adjusted` is the p-value corrected within the claim (default
        the raw one)."""
        if self.measure == ABOVE_ZERO:
            return FOR if any(low > 0.0 for low, _ in self.claimed.group.intervals()) else INCONCLUSIVE
        test = self.test
        p = self.p if p_adjusted is None else p_adjusted
        if test is None or p >= ALPHA:
            return INCONCLUSIVE
        a_ahead = test.effect > 0.0
        return FOR if a_ahead == self.expect_better else AGAINST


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
    def adjusted_p(self) -> list[float | None]:
        """Holm-corrected p-values of the comparisons run (None for "occasionally" ones, which have none)."""
        run = self.run
        tested = [i for i, c in enumerate(run) if c.measure != ABOVE_ZERO]
        adjusted = holm_adjust([run[i].p for i in tested]) if tested else []
        out: list[float | None] = [None] * len(run)
        for i, p in zip(tested, adjusted, strict=True):
            out[i] = p
        return out

    @property
    def outcomes(self) -> list[str]:
        """Each run comparison's outcome, on its Holm-corrected p-value."""
        return [c.outcome(p) for c, p in zip(self.run, self.adjusted_p, strict=True)]

    @property
    def family(self) -> int:
        """The number of tests corrected together: the comparisons run with a p-value's place."""
        return sum(c.measure != ABOVE_ZERO for c in self.run)

    @property
    def verdict(self) -> str:
        outcomes = self.outcomes
        n, k, m = len(outcomes), outcomes.count(FOR), outcomes.count(AGAINST)
        if not n:
            return NOT_YET_RUN
        if self.any_suffices:
            return f"agrees ({k} of {n}, one suffices)" if k else f"inconclusive (0 of {n})"
        if k == n:
            return f"agrees ({k} of {n}, none against)"
        if m == 0 and 2 * k > n:
            return f"mostly agrees ({k} of {n}, none against)"
        if k and m:
            return f"mixed ({k} for, {m} against of {n})"
        if m:
            return f"against ({m} of {n}, none for)"
        return f"inconclusive ({k} of {n} for, none against)"

    @property
    def is_partial(self) -> bool:
        """Some comparisons not run yet, or run on fewer seeds than a cell gets: the verdict may still
        change as the grid fills."""
        run = self.run
        few_seeds = any(s.min_seeds < SEEDS_PER_CELL for c in run for s in c.sides)
        return bool(run) and (len(run) < len(self.comparisons) or few_seeds)

    @property
    def reason(self) -> str:
        run = self.run
        if not run:
            return f"none of its {len(self.comparisons)} comparisons has both sides run yet"
        seeds = sorted({g.n for c in run for s in c.sides for g in s.groups})
        seed_text = f"{seeds[0]}" if len(seeds) == 1 else f"{seeds[0]}-{seeds[-1]}"
        outcomes = self.outcomes
        counts = (f"{outcomes.count(FOR)} for, {outcomes.count(INCONCLUSIVE)} inconclusive, "
                  f"{outcomes.count(AGAINST)} against")
        text = f"{len(run)} of {len(self.comparisons)} comparisons run, {seed_text} seed(s) a group"
        if self.any_suffices:
            return f"{text}; a seed above 0 by its Wilson interval: {counts}"
        text += f"; Welch's t-test, Holm over a family of {self.family}: {counts}"
        untested = sum(c.test is None for c in run)
        if untested:
            text += f"; {untested} without a test (a group of one seed), counted as p = 1"
        return text


class _Groups:
    """Free (unpriced) groups of seeds by their key."""

    def __init__(self, groups: dict[GroupKey, list[RunRecord]]):
        self.groups = {k: v for k, v in groups.items() if not k.variant}

    def get(self, task, hand, design, method="ours", friction=NOMINAL_FRICTION) -> list[RunRecord] | None:
        return self.groups.get(GroupKey(task, hand, design, WITHOUT_ADAPTATION if design == "none" else method,
                                        float(friction), ""))

    def eval(self, *args, **kwargs) -> Side | None:
        members = self.get(*args, **kwargs)
        return Side(eval_group(members)) if members else None

    def steps(self, *args, **kwargs) -> Side | None:
        members = self.get(*args, **kwargs)
        return Side(steps_group(members)) if members else None

    def cells_of(self, method: str, task: str, hand: str) -> list[tuple[str, float]]:
        """(design, friction) of every free group of `method` in an environment."""
        return sorted({(k.design, k.friction) for k in self.groups
                       if k.method == method and k.task == task and k.hand == hand})


def _gap(ours: Side | None, random: Side | None) -> Side | None:
    """Ours minus random, two independent groups of seeds (seed numbers pair nothing across methods)."""
    if ours is None or random is None:
        return None
    return Side(ours.group, random.group)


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
              tuple(Comparison(f"{t}-barrett: no adaptation above 0", ABOVE_ZERO, g.eval(t, "barrett", "none"))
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
              note="the paper's figure 4 is at friction 0.3 on the Panda; compared here wherever both were run. "
                   "Control UP + CMA-ES's steps count its Control UP run's first, the paper's accounting, so a "
                   "comparison at the common horizon may end before its design search has begun; the steps of "
                   "its design search alone are in the tables per environment"),
    ]
