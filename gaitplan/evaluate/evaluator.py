"""Gait evaluator: parameter vector (+ seed) -> measured steady-state motion (thesis §4.2–4.3).

Protocol: from the robot's settled rest state, run the CPG for `settle_duration_s` (oscillators
lock, the body reaches its limit cycle), then measure for `measure_duration_s`. The seed perturbs
the CPG's initial phases, so different seeds are different (equally valid) starts.
"""

from __future__ import annotations

import numpy as np

from gaitplan.evaluate.measure import (
    expected_transition,
    forward_velocity_m_s,
    window_yaw_rates_deg_s,
    yaw_rate_deg_s,
)
from gaitplan.evaluate.outcome import GaitOutcome, Transition
from gaitplan.evaluate.simulator import RobotSimulator, Trace
from gaitplan.robots.spec import RobotSpec

N_STABILITY_WINDOWS = 3


class Evaluator:
    """Evaluates gaits of one robot; `n_threads` MuJoCo threads share a batch."""

    def __init__(
        self, spec: RobotSpec, n_threads: int = 1, simulator: RobotSimulator | None = None
    ):
        self.spec = spec
        self.simulator = (
            simulator if simulator is not None else RobotSimulator(spec, n_threads=n_threads)
        )
        self.n_settle_steps = self.simulator.steps(spec.settle_duration_s)
        self.n_measure_steps = self.simulator.steps(spec.measure_duration_s)

    @property
    def horizon_steps(self) -> int:
        return self.n_settle_steps + self.n_measure_steps

    def evaluate(self, params, seed: int = 0) -> GaitOutcome:
        return self.evaluate_batch(np.atleast_2d(params), [seed])[0]

    def evaluate_batch(self, params: np.ndarray, seeds) -> list[GaitOutcome]:
        """Outcomes for params ``(B, n_params)`` with one integer seed per row."""
        params = np.atleast_2d(np.asarray(params, dtype=float))
        seeds = [int(s) for s in seeds]
        if len(seeds) != len(params):
            raise ValueError("one seed per parameter row")
        cpg_states = np.stack(
            [self.simulator.cpg.initial_state(np.random.default_rng(s)) for s in seeds]
        )
        result = self.simulator.rollout(
            self.simulator.rest_state, cpg_states, params, self.horizon_steps
        )
        return [self._outcome(result.trace, i, params[i], seeds[i]) for i in range(len(params))]

    def _outcome(self, trace: Trace, i: int, params: np.ndarray, seed: int) -> GaitOutcome:
        spec = self.spec
        first = int(round(spec.settle_duration_s / trace.sample_dt_s))
        xy = trace.reference_xy_m[i, first:]
        heading = trace.heading_rad[i, first:]
        dt = trace.sample_dt_s
        diverged = bool(trace.diverged[i])
        tipped = bool((trace.up_z[i] < spec.stability.min_up_z).any())
        if diverged:
            return GaitOutcome(
                tuple(float(v) for v in params),
                seed,
                0.0,
                0.0,
                0.0,
                False,
                None,
                True,
                tipped,
                Transition.zero(spec.primitive_duration_s),
            )
        velocity = forward_velocity_m_s(xy, heading, dt)
        yaw = yaw_rate_deg_s(heading, dt)
        windows = window_yaw_rates_deg_s(heading, dt, N_STABILITY_WINDOWS)
        spread = float(np.abs(windows - yaw).max())
        stable = (
            not tipped
            and velocity >= spec.stability.min_forward_velocity_m_s
            and spread <= spec.stability.max_yaw_rate_deviation_deg_s
        )
        return GaitOutcome(
            params=tuple(float(v) for v in params),
            seed=seed,
            forward_velocity_m_s=velocity,
            yaw_rate_deg_s=yaw,
            yaw_rate_spread_deg_s=spread,
            stable=stable,
            bin=spec.bin_of(yaw) if stable else None,
            diverged=False,
            tipped=tipped,
            transition=expected_transition(xy, heading, dt, spec.primitive_duration_s),
        )
