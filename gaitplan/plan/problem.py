"""A planning problem resolved once: scenario, robot and control set, and where the robot may be."""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass
from functools import cached_property
from pathlib import Path

from gaitplan.errors import GaitplanError, ScenarioError
from gaitplan.library import load_library
from gaitplan.plan.controls import (
    ControlSet,
    archive_path_of,
    controls_from_library,
    random_control_set,
)
from gaitplan.plan.scenario import Scenario, load_scenario
from gaitplan.plan.validity import ValidityChecker
from gaitplan.robots import get_robot
from gaitplan.robots.spec import RobotSpec
from gaitplan.worlds import World

DEFAULT_PLANNER = "astar"


@dataclass(frozen=True)
class PlanningProblem:
    scenario: Scenario
    robot: RobotSpec
    controls: ControlSet
    # set when the library was learned in another world than the scenario's (and allowed)
    world_mismatch: dict | None = None

    @classmethod
    def of(cls, scenario: Scenario, controls: ControlSet) -> PlanningProblem:
        return cls(scenario, get_robot(scenario.robot), controls)

    def with_clearance(self, clearance_m: float) -> PlanningProblem:
        """This problem with every cylinder's radius grown by `clearance_m`: what a planner
        that must keep that far from the real obstacles plans in (the executed robot meets the
        real ones)."""
        if clearance_m == 0:
            return self
        grown = tuple(
            dataclasses.replace(c, radius_m=c.radius_m + clearance_m)
            for c in self.scenario.obstacles
        )
        return dataclasses.replace(
            self, scenario=dataclasses.replace(self.scenario, obstacles=grown)
        )

    @cached_property
    def validity(self) -> ValidityChecker:
        sc = self.scenario
        return ValidityChecker(sc.bounds, sc.obstacles, self.robot.footprint_radius_m)

    @cached_property
    def distance_bounds(self) -> dict:
        """The heuristics' distance bounds built for this problem, by name (built once, reused by
        every search of the problem: a re-plan's warm start)."""
        return {}

    @property
    def default_planner(self) -> str:
        """The scenario's planner, else informed A* (`planner_for`)."""
        return planner_for(self.scenario)


def planner_for(scenario: Scenario, planner: str | None = None) -> str:
    """The planner a solve of `scenario` uses: `planner` when given, else the scenario's, else
    informed A* (`DEFAULT_PLANNER`)."""
    return planner if planner is not None else scenario.planner_name or DEFAULT_PLANNER


def library_controls(
    scenario: Scenario, library_path: str | Path | None, allow_world_mismatch: bool = False
) -> ControlSet:
    """The gaits of `library_path` (default: the scenario's library) as a control set.

    A library learned in another world than the scenario's is refused (ScenarioError, one
    line) unless `allow_world_mismatch`.
    """
    return _library_controls(scenario, library_path, allow_world_mismatch)[0]


def _library_controls(
    scenario: Scenario, library_path: str | Path | None, allow_world_mismatch: bool
) -> tuple[ControlSet, dict | None]:
    path = Path(library_path) if library_path is not None else scenario.library_path
    if path is None:
        raise ScenarioError(
            f"{scenario.source}: library is missing (give it in the file or --library)"
        )
    spec = get_robot(scenario.robot)
    try:
        library = load_library(path, spec)
    except GaitplanError as exc:
        raise ScenarioError(f"{scenario.source}: library: {exc}") from None
    if not library.gaits:
        raise ScenarioError(f"{scenario.source}: library {path} holds no gaits")
    mismatch = world_mismatch(library.learned_in, scenario.world)
    if mismatch is not None and not allow_world_mismatch:
        raise ScenarioError(
            f"{scenario.source}: library {path} was learned in world {mismatch['library']} "
            f"({mismatch['library_hash']}) but the scenario is in {mismatch['scenario']} "
            f"({mismatch['scenario_hash']}); use a library of that world or --allow-world-mismatch"
        )
    archive = archive_path_of(path)
    return controls_from_library(library, name=path.stem, archive_path=archive), mismatch


def load_problem(
    scenario: str | Path | Scenario,
    library_path: str | Path | None = None,
    control_set: str | None = None,
    control_count: int = 15,
    control_seed: int = 0,
    allow_world_mismatch: bool = False,
) -> PlanningProblem:
    """Scenario (a file or a loaded one) with its controls: a random set named by `control_set`
    (`control_count` controls from `control_seed`), else `library_path` or the scenario's library."""
    if not isinstance(scenario, Scenario):
        scenario = load_scenario(scenario)
    if control_set is not None:
        robot = get_robot(scenario.robot)
        return PlanningProblem(
            scenario, robot, random_control_set(robot, control_set, control_count, control_seed)
        )
    controls, mismatch = _library_controls(scenario, library_path, allow_world_mismatch)
    return PlanningProblem(scenario, get_robot(scenario.robot), controls, mismatch)


def world_mismatch(library_world: World, scenario_world: World) -> dict | None:
    """What differs between a library's world and a scenario's (None if the same physics)."""
    if library_world.world_hash() == scenario_world.world_hash():
        return None
    return {
        "library": library_world.name,
        "library_hash": library_world.world_hash(),
        "scenario": scenario_world.name,
        "scenario_hash": scenario_world.world_hash(),
    }
