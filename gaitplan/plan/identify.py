"""Identifying the physics a robot runs in from its own executed primitives (``--adapt sysid``).

The correction models of `gaitplan.plan.adapt` learn how each gait's *motion* differs from the
library's; the physics checks of `replan` still simulate every candidate gait in the nominal
model, so on slippery ground or on Mars they keep calling gaits free that collide. Here the
executor instead keeps a few guesses of the world's physics (`physics_guesses`: the floor's
friction × `FRICTION_SCALES`, and gravity the scenario's or that of each world preset), each
with the robot's state as that guess predicts it (from rest as settled there). After each
primitive it re-simulates that primitive in every guess still plausible, from the guess's own
state moved onto the observed pose where the primitive started, with the setpoints it ran, in
one batched rollout over the guesses' models: the joints of a right guess follow the robot's,
which one state predicted in another model does not (snake7's first primitive on Mars, from
the Earth rest state in the Mars model, turned 0.2 rad away from the robot). The observed motion (SE(2), in the primitive's start frame) scores each
guess by a Gaussian likelihood (σ `MOTION_SIGMA`; a rolling robot's heading, read from its
path, is left out); the nominal guess has a prior head start of `NOMINAL_PRIOR_NATS`, and a guess
`PRUNE_NATS` below the best is not simulated again. Every later check, carry-on and run-on is
simulated in the most likely guess's model, from that guess's state.
"""

from __future__ import annotations

import copy
import itertools
import math
from dataclasses import dataclass, field

import numpy as np

from gaitplan.geometry import SE2, wrap_angle
from gaitplan.plan.world import PlanningWorld
from gaitplan.worlds import GRAVITY_PRESETS_M_S2

FRICTION_SCALES = (0.5, 0.7, 1.0, 1.4)  # × every geom's sliding friction
# m, m, rad: one primitive's scatter about its simulation where the guess is right (moderate's
# draws: control noise, actuator and mass factors, the pose estimate)
MOTION_SIGMA = np.array([0.15, 0.15, 0.15])
NOMINAL_PRIOR_NATS = 2.0  # the nominal physics' head start in log likelihood
PRUNE_NATS = 20.0  # a guess this far below the best is not simulated again


@dataclass(frozen=True)
class PhysicsGuess:
    """One guess of the world's physics: sliding friction × `friction_scale`, gravity
    `gravity_m_s2` (m/s², down)."""

    friction_scale: float
    gravity_m_s2: float

    @property
    def name(self) -> str:
        return f"friction x{self.friction_scale:g}, gravity {self.gravity_m_s2:g} m/s2"

    def world(self, nominal: PlanningWorld) -> PlanningWorld:
        """`nominal` simulated with this guess's physics, in a model of its own."""
        model = copy.copy(nominal.model)
        model.geom_friction[:, 0] *= self.friction_scale
        model.opt.gravity[:] = (0.0, 0.0, -self.gravity_m_s2)
        return nominal.with_model(model)


def settled_start(world: PlanningWorld) -> tuple[np.ndarray, SE2]:
    """The physics state and pose of the robot at the scenario's start, at rest as it settles
    in `world`'s own model (a guess's gravity and friction)."""
    sim = world.simulator
    physics = sim.placed_at(sim.rest_state, world.scenario.start)
    return physics, sim.pose_of(physics)


def physics_guesses(nominal_gravity_m_s2: float) -> tuple[PhysicsGuess, ...]:
    """The guesses an identifying executor weighs: the nominal one first."""
    gravities = [nominal_gravity_m_s2] + sorted(
        {g for g in GRAVITY_PRESETS_M_S2.values() if g != nominal_gravity_m_s2}, reverse=True
    )
    frictions = sorted(FRICTION_SCALES, key=lambda f: f != 1.0)
    return tuple(PhysicsGuess(f, g) for g, f in itertools.product(gravities, frictions))


def motion_residual(expected: SE2, observed: SE2, with_heading: bool) -> np.ndarray:
    """(dx, dy, dθ) of `observed` minus `expected` over `MOTION_SIGMA` (dθ 0 without heading)."""
    d = np.array(
        [
            observed.x - expected.x,
            observed.y - expected.y,
            wrap_angle(observed.theta - expected.theta) if with_heading else 0.0,
        ]
    )
    return d / MOTION_SIGMA


@dataclass
class PhysicsIdentifier:
    """The log likelihood of each guess given the primitives observed so far, and the robot's
    physics state as each guess predicts it after the last one (with its pose, as the
    simulation's path read it)."""

    guesses: tuple[PhysicsGuess, ...]
    states: list[np.ndarray]
    poses: list[SE2]
    log_likelihood: np.ndarray = field(init=False)
    plausible: np.ndarray = field(init=False)  # (n_guesses,) still simulated
    observed_parts: int = 0

    def __post_init__(self) -> None:
        self.log_likelihood = np.full(len(self.guesses), -NOMINAL_PRIOR_NATS)
        self.log_likelihood[0] = 0.0
        self.plausible = np.ones(len(self.guesses), dtype=bool)

    @property
    def best(self) -> int:
        return int(np.argmax(np.where(self.plausible, self.log_likelihood, -np.inf)))

    @property
    def likeliest(self) -> PhysicsGuess:
        return self.guesses[self.best]

    def observe(
        self,
        guesses: list[int],
        motions: list[SE2],
        ends: list[tuple[np.ndarray, SE2]],
        observed: SE2,
        with_heading: bool,
        share: float = 1.0,
    ) -> None:
        """Score the guesses `guesses` by their simulated motions against the `observed` one
        (both in the start frame of the part of a primitive that ran, `share` of one: its σ is
        `MOTION_SIGMA` × √share); `ends`: each one's state and pose at the part's end."""
        for k, motion, end in zip(guesses, motions, ends):
            r = motion_residual(motion, observed, with_heading) / math.sqrt(share)
            self.log_likelihood[k] -= 0.5 * float(r @ r)
            self.states[k], self.poses[k] = end
        self.observed_parts += 1
        top = self.log_likelihood[self.plausible].max()
        self.plausible &= self.log_likelihood >= top - PRUNE_NATS
