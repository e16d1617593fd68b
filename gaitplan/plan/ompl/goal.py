"""The goal disc as an OMPL goal region: sampleable, so RRT's goal bias steers toward it."""

from __future__ import annotations

import math

import numpy as np
from ompl import base as ob

from gaitplan.geometry import SE2
from gaitplan.plan.ompl.space import KEY_MAX, state_key, write_state
from gaitplan.plan.propagation_log import PropagationLog

GOAL_THRESHOLD = 1e-9  # distanceGoal is exactly 0 inside the disc; threshold 0 never satisfies


class GoalDisc(ob.GoalSampleableRegion):
    """Satisfied by a state whose edge passed through the disc, or that lies inside it."""

    def __init__(self, si, log: PropagationLog, rng: np.random.Generator) -> None:
        super().__init__(si)
        self.setThreshold(GOAL_THRESHOLD)
        self._log = log
        self._disc = log.problem.scenario.goal
        self._rng = rng

    def distanceGoal(self, state) -> float:
        rec = self._log.record(state_key(state))
        if rec is not None and rec.reached_goal:
            return 0.0
        return self._disc.distance_m(state[0].getX(), state[0].getY())

    def sampleGoal(self, state) -> None:
        disc, rng = self._disc, self._rng
        r, a = disc.radius_m * math.sqrt(rng.random()), rng.uniform(-math.pi, math.pi)
        pose = SE2(
            disc.x + r * math.cos(a), disc.y + r * math.sin(a), rng.uniform(-math.pi, math.pi)
        )
        write_state(state, pose, int(KEY_MAX))  # a key no record has

    def maxSampleCount(self) -> int:
        return 1 << 30
