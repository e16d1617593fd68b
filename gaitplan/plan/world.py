"""The physical world of a scenario: robot + cylinder obstacles in one MuJoCo model.

Obstacles are real geoms in a static body `obstacles`; a contact sensor between that body and
every other body (the world's subtree: only the robot moves, and static geoms never touch each
other) tells a simulated edge whether any part of the robot touched one — all six of SUPERball's
free rods, not only the first reference body's subtree. The obstacles collide with every robot
geom whatever its contype/conaffinity (`gaitplan.plan.contacts`); `PlanningWorld.obstacle_contacts`
says what that changed, if anything.
"""

from __future__ import annotations

import copy
import dataclasses
from dataclasses import dataclass

import numpy as np

from gaitplan.evaluate.simulator import TOUCH_SENSOR, RobotSimulator, robot_geoms
from gaitplan.geometry import SE2
from gaitplan.plan.contacts import ALL_BITS, make_obstacles_collide
from gaitplan.plan.drive import prepare_model
from gaitplan.plan.problem import PlanningProblem
from gaitplan.plan.scenario import Scenario
from gaitplan.robots.spec import RobotSpec
from gaitplan.worlds import compile_mjcf

OBSTACLE_RGBA = "0.25 0.45 0.8 1"


def world_mjcf(spec: RobotSpec, scenario: Scenario) -> str:
    """The robot's MJCF with the scenario's cylinders and an obstacle-contact sensor added."""
    xml = spec.mjcf_text()
    geoms = "".join(
        f'<geom name="obstacle{i}" type="cylinder" pos="{c.x} {c.y} {c.height_m / 2}" '
        f'size="{c.radius_m} {c.height_m / 2}" contype="{ALL_BITS}" conaffinity="{ALL_BITS}" rgba="{OBSTACLE_RGBA}"/>'
        for i, c in enumerate(scenario.obstacles)
    )
    if geoms:
        xml = xml.replace("</worldbody>", f'<body name="obstacles">{geoms}</body></worldbody>', 1)
        sensor = f'<contact name="{TOUCH_SENSOR}" subtree1="world" body2="obstacles" data="found"/>'
        xml = xml.replace("</sensor>", f"{sensor}</sensor>", 1)
    return xml


def obstacles_collide(model, simulator: RobotSimulator, scenario: Scenario) -> str | None:
    """Make `model`'s obstacles (of `scenario`) collide with every robot geom; what changed."""
    obstacles = np.array(
        [model.geom(f"obstacle{i}").id for i in range(len(scenario.obstacles))], dtype=int
    )
    return make_obstacles_collide(
        model, robot_geoms(model, simulator.roots), obstacles, f"robot {simulator.spec.name}"
    )


@dataclass(frozen=True)
class SimState:
    """Everything needed to continue a rollout exactly: MuJoCo full physics + CPG oscillators."""

    physics: np.ndarray
    cpg: np.ndarray


class PlanningWorld:
    """MuJoCo model of robot + obstacles (actuators set up for the controls' drive) with the
    start state placed at the scenario's start."""

    def __init__(
        self, problem: PlanningProblem, seed: int | None = None, n_threads: int = 1
    ) -> None:
        """`n_threads`: the simulator's threads for batched rollouts."""
        self.problem = problem
        self.scenario = problem.scenario
        self.spec = problem.robot
        self.model = compile_mjcf(world_mjcf(self.spec, self.scenario), self.scenario.world)
        prepare_model(problem.controls.drive, self.model, self.spec)
        self.simulator = RobotSimulator(
            self.spec, model=self.model, n_threads=n_threads, world=self.scenario.world
        )
        # what was changed so that the obstacles collide with every robot geom (None: nothing)
        self.obstacle_contacts = obstacles_collide(self.model, self.simulator, self.scenario)
        rng = np.random.default_rng(self.scenario.seed if seed is None else seed)
        self.start_state = SimState(
            self.simulator.placed_at(self.simulator.rest_state, self.scenario.start),
            self.simulator.cpg.initial_state(rng),
        )
        self.start_pose = self.simulator.pose_of(self.start_state.physics)
        self.at_rest = (
            True  # the start is the settled rest state (a plan's first edge is from rest)
        )

    def with_controls(self, controls) -> PlanningWorld:
        """This world (same model, simulator, start) choosing among `controls` (of the same
        drive): an adapting executor's gaits beyond the library's."""
        out = copy.copy(self)
        out.problem = dataclasses.replace(self.problem, controls=controls)
        return out

    def with_model(self, model) -> PlanningWorld:
        """This world (same problem, start) simulated in `model`, a copy of its model with other
        physical parameters (same structure): a physics guess of an identifying executor."""
        out = copy.copy(self)
        out.model = model
        out.simulator = RobotSimulator(
            self.spec, model=model, n_threads=self.simulator.n_threads, world=self.scenario.world
        )
        return out

    def starting_at(self, state: SimState, pose: SE2 | None = None) -> PlanningWorld:
        """This world (same model, simulator, problem) with the robot starting from `state`
        (at `pose`, when known from its path: a travel-direction robot's heading is not in one
        state): what a re-plan from the middle of a run searches from."""
        out = copy.copy(self)
        out.start_state = state
        out.start_pose = self.simulator.pose_of(state.physics) if pose is None else pose
        out.at_rest = False
        return out
