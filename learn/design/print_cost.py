"""The design step's print objective: the print-time, filament and strength budgets a design must meet
(`PrintCostConfig`, the objectives `PAPER` and `PRACTICAL`), the refusal of one that does not
(`check_design`), an annealed budget, and where a design Gaussian under budgets starts. What a
design costs to print is estimated by `learn.design.print_estimate`.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from learn.design.geometry import build_mesh
from learn.design.params import DesignError, Params
from learn.design.print_estimate import ESTIMATORS, LATEST_ESTIMATOR, PrintCost, estimate
from learn.design.strength import estimate_safety_factor


@dataclass(frozen=True)
class PrintCostConfig:
    """How the design step prices a print. The dataclass's own values are the paper's free design
    step (`PAPER`); what `learn train`, sweeps and `gym.make` use unless told otherwise is
    `PRACTICAL`: a part that prints in 90 min and 20 g and holds the robot three times over."""

    material_weight_per_g: float = 0.0
    """design-step reward per gram of PLA (subtracted; unscaled reward units)"""
    max_print_min: float = 0.0
    """print-time budget: a design estimated over it is refused like an invalid one, its return scaled
    by `refusal_at_budget` + how far over (`learn.training.rollouts.episode_return`); 0: no budget"""
    refusal_at_budget: float = 1.0
    """the multiple of the invalid-design return that a design just over the budget gets (it grows by
    one per budget further over). 1: a full invalid design from the first minute over, far below a
    failed episode, so the design keeps clear of the budget; 0: a design just over scores like a failed
    episode, and success can pull the design up to the budget"""
    budget_anneal_steps: int = 0
    """training only: the budget starts loose (ANNEAL_START_FACTOR x the start design's estimate) and
    tightens linearly to `max_print_min` over this many environment steps (`annealed_budget_min`), so
    control learns on a part it can handle and follows the design as it shrinks; 0: the budget holds
    from the first step"""

    max_grams: float = 0.0
    """filament budget (grams of PLA): a design estimated over it is refused as over the print-time
    budget is; 0: no budget"""
    min_safety_factor: float = 0.0
    """strength floor: a design whose estimated safety factor under the hand's load limit
    (`learn.design.strength.estimate_safety_factor`) is below it is refused likewise; 0: no floor"""
    estimator: int = LATEST_ESTIMATOR
    """which fitted estimate prices the design (a key of `ESTIMATORS`): 1, the first fit (what folders
    written before the setting priced with, `learn.runs.migrations`), 2 the refit on the print's parts
    (skin, infill, flange, layers). Run names of priced runs end in -e2 from version 2 on
    (`learn.runs.names.price_tag`)"""

    @property
    def active(self) -> bool:
        return (self.material_weight_per_g > 0.0 or self.max_print_min > 0.0 or self.max_grams > 0.0
                or self.min_safety_factor > 0.0)

    def validate(self) -> None:
        if not (np.isfinite(self.material_weight_per_g) and self.material_weight_per_g >= 0.0):
            raise ValueError(f"material_weight_per_g must be >= 0, got {self.material_weight_per_g}")
        if not (np.isfinite(self.max_print_min) and self.max_print_min >= 0.0):
            raise ValueError(f"max_print_min must be >= 0 (0: no budget), got {self.max_print_min}")
        if not (np.isfinite(self.refusal_at_budget) and self.refusal_at_budget >= 0.0):
            raise ValueError(f"refusal_at_budget must be >= 0, got {self.refusal_at_budget}")
        if isinstance(self.budget_anneal_steps, bool) or not isinstance(self.budget_anneal_steps, int) \
                or self.budget_anneal_steps < 0:
            raise ValueError(f"budget_anneal_steps must be a whole number >= 0, got {self.budget_anneal_steps!r}")
        for name in ("max_grams", "min_safety_factor"):
            value = getattr(self, name)
            if isinstance(value, bool) or not isinstance(value, (int, float)) or not np.isfinite(value) \
                    or not 0.0 <= value <= 1e6:
                raise ValueError(f"{name} must be a number >= 0 (0: none), got {value!r}")
        if isinstance(self.estimator, bool) or not isinstance(self.estimator, int) or self.estimator not in ESTIMATORS:
            raise ValueError(f"estimator must be a print-cost estimator's version, one of {sorted(ESTIMATORS)}, "
                             f"got {self.estimator!r}")
        if self.budget_anneal_steps and self.max_print_min <= 0.0:
            raise ValueError("budget_anneal_steps needs a print-time budget (max_print_min > 0)")


PAPER = PrintCostConfig()
PRACTICAL = PrintCostConfig(max_print_min=90.0, max_grams=20.0, min_safety_factor=3.0, refusal_at_budget=0.0)
OBJECTIVES = {"practical": PRACTICAL, "paper": PAPER}


class DesignRefusal(DesignError):
    """A design the objective refuses (over a budget, under the strength floor). Its episode's return
    is the invalid-design return times `refusal_scale`: `refusal_at_budget` plus how far the design
    misses, so that the design policy is told which way to move."""

    def __init__(self, message: str, excess: float, refusal_at_budget: float):
        super().__init__(message)
        self.excess, self.refusal_at_budget = float(excess), float(refusal_at_budget)

    @property
    def refusal_scale(self) -> float:
        return self.refusal_at_budget + self.excess


class PrintBudgetError(DesignRefusal):
    """Over the print-time budget; `excess` as a fraction of it (0.5 = half as long again)."""

    def __init__(self, minutes: float, budget_min: float, refusal_at_budget: float = 1.0):
        super().__init__(f"the design prints in about {minutes:.0f} min, over the {budget_min:g} min budget",
                         minutes / budget_min - 1.0, refusal_at_budget)
        self.minutes, self.budget_min = minutes, budget_min


class WeightBudgetError(DesignRefusal):
    def __init__(self, grams: float, budget_g: float, refusal_at_budget: float):
        super().__init__(f"the design takes about {grams:.1f} g of PLA, over the {budget_g:g} g budget",
                         grams / budget_g - 1.0, refusal_at_budget)


class StrengthFloorError(DesignRefusal):
    MAX_SHORTFALL = 10.0  # a part with no strength at all is refused as one 11x under the floor

    def __init__(self, factor: float, floor: float, weakest: str, load_n: float, refusal_at_budget: float):
        shortfall = min(floor / factor - 1.0, self.MAX_SHORTFALL) if factor > 0 else self.MAX_SHORTFALL
        super().__init__(f"the design's {weakest} hold {load_n:.0f} N only {factor:.2f} times over, under the "
                         f"strength floor of {floor:g}", shortfall, refusal_at_budget)


def check_design(params: Params, site, hand: str, cost: PrintCostConfig, budget_min: float, mass) -> PrintCost:
    """The estimated cost of `params` at `site`; raises the DesignRefusal of the first budget it
    misses (print time against `budget_min`, then grams, then the strength floor for `hand`).
    `budget_min` is this episode's print-time budget: an annealed one loosens the filament budget
    in proportion. `mass` (a `learn.sim.adapted_urdf.PrintedMass`) gives the print's solid fraction."""
    mesh = build_mesh(params, site.kind)  # None without an adaptation
    found = estimate(params, site.kind, mesh=mesh, version=cost.estimator)
    if budget_min > 0.0 and found.minutes > budget_min:
        raise PrintBudgetError(found.minutes, budget_min, cost.refusal_at_budget)
    budget_g = cost.max_grams * (budget_min / cost.max_print_min if budget_min > 0.0 and cost.max_print_min > 0.0
                                 else 1.0)
    if budget_g > 0.0 and found.grams > budget_g:
        raise WeightBudgetError(found.grams, budget_g, cost.refusal_at_budget)
    if cost.min_safety_factor > 0.0 and mesh is not None:
        strength = estimate_safety_factor(params, site, hand, mass.solid_fraction(mesh), mesh=mesh)
        if strength.safety_factor < cost.min_safety_factor:
            raise StrengthFloorError(strength.safety_factor, cost.min_safety_factor, strength.weakest,
                                     strength.load_n, cost.refusal_at_budget)
    return found


# An annealed budget starts this much above the start design's estimate: the initial Gaussian's
# samples (about +-1 std around the start) nearly all fit, and the design may grow a little while
# control learns.
ANNEAL_START_FACTOR = 1.5


def annealed_budget_min(cost: PrintCostConfig, start_min: float, env_steps: int) -> float:
    """The print-time budget after `env_steps` of training: from max(ANNEAL_START_FACTOR x
    `start_min`, the budget) down to `cost.max_print_min`, linearly over `cost.budget_anneal_steps`
    (the budget itself when there is no annealing)."""
    if cost.budget_anneal_steps <= 0:
        return cost.max_print_min
    loose = max(ANNEAL_START_FACTOR * start_min, cost.max_print_min)
    left = max(0.0, 1.0 - env_steps / cost.budget_anneal_steps)
    return cost.max_print_min + (loose - cost.max_print_min) * left


# A budgeted design starts this far inside its budget, so that most of the initial Gaussian's
# samples fit and the control policy has designs to learn on from the first iteration.
START_BUDGET_FRACTION = 0.75
START_CANDIDATES = 1024


def start_within_objective(space, site, hand: str, cost: PrintCostConfig, budget_min: float, mass,
                           start: np.ndarray) -> np.ndarray:
    """Where a design Gaussian under budgets begins: the design action nearest to `start` that is
    estimated to fit well inside them (print time and grams at most START_BUDGET_FRACTION of their
    budgets, the safety factor at least the floor over it), else the fitting design with the most room,
    else ValueError naming the least each budget can be met with.

    The design spaces' usual starts (their centres) are big parts: under a 90 min budget none of the
    initial samples fits, every episode is refused, and the only signal the design policy gets is
    "smaller", which drives it to the smallest part before the control policy has learned anything.
    Starting inside the budget lets success and the budget pull against each other from the start.
    The candidates are a fixed sample of the space (the same start for every seed); `start` itself
    is kept when it fits. `budget_min` is the print-time budget (0: none), `mass` the PrintedMass."""
    start = np.asarray(start, dtype=float)
    candidates = np.random.default_rng(0).uniform(-1.0, 1.0, (START_CANDIDATES, space.dim))
    candidates = np.vstack([start, candidates])
    order = np.argsort(np.linalg.norm(candidates - start, axis=1), kind="stable")
    best, best_room = None, 0.0
    least = {"min": np.inf, "g": np.inf, "safety factor": 0.0}
    for index in order:
        params = space.decode(candidates[index]).params
        mesh = build_mesh(params, site.kind)
        found = estimate(params, site.kind, mesh=mesh, version=cost.estimator)
        least["min"], least["g"] = min(least["min"], found.minutes), min(least["g"], found.grams)
        rooms = [budget_min / max(found.minutes, 1e-9)] if budget_min > 0.0 else []
        rooms += [cost.max_grams / max(found.grams, 1e-9)] if cost.max_grams > 0.0 else []
        if min(rooms, default=np.inf) < 1.0:
            continue  # over a budget: no strength estimate needed
        if cost.min_safety_factor > 0.0:
            factor = estimate_safety_factor(params, site, hand, mass.solid_fraction(mesh), mesh=mesh).safety_factor
            least["safety factor"] = max(least["safety factor"], factor)
            rooms.append(factor / cost.min_safety_factor)
        room = min(rooms, default=np.inf)
        roomy = (budget_min <= 0.0 or found.minutes <= START_BUDGET_FRACTION * budget_min) and \
            (cost.max_grams <= 0.0 or found.grams <= START_BUDGET_FRACTION * cost.max_grams) and \
            (cost.min_safety_factor <= 0.0 or room * START_BUDGET_FRACTION >= 1.0)
        if roomy:
            return candidates[index]
        if room >= 1.0 and (best is None or room > best_room):
            best, best_room = candidates[index], room
    if best is not None:
        return best
    wanted = [f"{budget_min:g} min (the quickest takes {least['min']:.0f} min)"] if budget_min > 0.0 else []
    wanted += [f"{cost.max_grams:g} g (the lightest takes {least['g']:.1f} g)"] if cost.max_grams > 0.0 else []
    if cost.min_safety_factor > 0.0:
        strongest = (f"the strongest within the other budgets holds {least['safety factor']:.2f} times"
                     if least["safety factor"] > 0.0 else "none is within the other budgets")
        wanted.append(f"a safety factor of {cost.min_safety_factor:g} under the {hand} hand's load ({strongest})")
    raise ValueError(f"no {space.name} design of {len(candidates)} candidates is estimated to meet "
                     + " and ".join(wanted))


RANDOM_DRAW_TRIES = 4096


def random_design_within(space, site, hand: str, cost: PrintCostConfig, mass, rng: np.random.Generator) -> np.ndarray:
    """A uniform design action that the objective accepts: mountable at `site` and within `cost`'s
    budgets (rejection sampling from `rng`); ValueError if none of RANDOM_DRAW_TRIES draws is."""
    from learn.design.mountability import is_mountable

    for _ in range(RANDOM_DRAW_TRIES):
        action = rng.uniform(-1.0, 1.0, space.dim)
        params = space.decode(action).params
        if not is_mountable(params, site):
            continue
        try:
            check_design(params, site, hand, cost, cost.max_print_min, mass)
        except DesignRefusal:
            continue
        return action
    raise ValueError(f"none of {RANDOM_DRAW_TRIES} uniform {space.name} designs is mountable and within the budgets")
