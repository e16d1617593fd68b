"""Gait evaluator: parameter vector (+ seed) -> measured steady-state motion (thesis §4.2–4.3).

Protocol: from the robot's settled rest state (cached by the simulator), run the CPG for
`settle_duration_s` (oscillators lock, the body reaches its limit cycle), then measure for
`measure_duration_s`. The seed perturbs the CPG's initial phases, so different seeds are
different (equally valid) starts.

Robust scoring: a robot whose motion is sensitive to its start (a flopping tensegrity) sets
`n_starts` = K > 1. Each evaluation then simulates K starts drawn from one seed's
generator and scores the gait by all of them: velocity and yaw rate are the medians over the
starts; the yaw-rate spread is the largest departure of any window of any start from that
median (so a gait whose turn depends on the start is not stable); it is stable only if every
start is fast enough; the expected transition pools the windows of all starts (its covariance
carries the spread between starts). K = 1 (the default) is the plain single-start evaluation.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from gaitplan.evaluate.measure import (
    forward_velocity_m_s,
    transition_from_windows,
    window_relative_poses,
    window_yaw_rates_deg_s,
    yaw_rate_deg_s,
)
from gaitplan.evaluate.outcome import GaitOutcome, Transition
from gaitplan.evaluate.simulator import RobotSimulator, Trace
from gaitplan.robots.spec import RobotSpec
from gaitplan.worlds import EARTH, World

N_STABILITY_WINDOWS = 3


class Evaluator:
    """Evaluates gaits of one robot; `n_threads` MuJoCo threads share a batch."""

    def __init__(
        self,
        spec: RobotSpec,
        n_threads: int = 1,
        simulator: RobotSimulator | None = None,
        world: World | None = None,
    ):
        """`world` (default Earth, flat) is where gaits are simulated; a given `simulator` brings
        its own."""
        self.spec = spec
        self.simulator = (
            simulator
            if simulator is not None
            else RobotSimulator(spec, n_threads=n_threads, world=world)
        )
        self.world = self.simulator.world
        self.n_settle_steps = self.simulator.steps(spec.settle_duration_s)
        self.n_measure_steps = self.simulator.steps(spec.measure_duration_s)
        self.n_starts = spec.n_starts

    @property
    def horizon_steps(self) -> int:
        return self.n_settle_steps + self.n_measure_steps

    def evaluate(self, params, seed: int = 0) -> GaitOutcome:
        return self.evaluate_batch(np.atleast_2d(params), [seed])[0]

    def evaluate_batch(self, params: np.ndarray, seeds) -> list[GaitOutcome]:
        """Outcomes for params ``(B, n_params)`` with one integer seed per row."""
        params = np.atleast_2d(np.asarray(params, dtype=float))
        per_start = self.evaluate_starts(params, seeds)
        return [
            combine_starts(self.spec, starts, params[i], int(seed))
            for i, (starts, seed) in enumerate(zip(per_start, seeds))
        ]

    def evaluate_starts(self, params: np.ndarray, seeds) -> list[list[StartMeasure]]:
        """The `n_starts` single-start measurements behind each row's outcome."""
        params = np.atleast_2d(np.asarray(params, dtype=float))
        seeds = [int(s) for s in seeds]
        if len(seeds) != len(params):
            raise ValueError("one seed per parameter row")
        trace = self._rollout(params, seeds)
        k = self.n_starts
        measures = [self._measure(trace, j) for j in range(len(seeds) * k)]
        return [measures[i * k : (i + 1) * k] for i in range(len(seeds))]

    def steady_transitions(
        self, params: np.ndarray, seed: int, durations_s: tuple[float, ...]
    ) -> tuple[Transition, ...]:
        """The expected transition of gait `params` over a primitive of each of `durations_s`,
        measured as `evaluate(params, seed)` measures its primitive's: every window of the
        measurement period, pooled over the `n_starts` starts (a diverged start left out)."""
        trace = self._rollout(np.atleast_2d(np.asarray(params, dtype=float)), [int(seed)])
        kept = [j for j in range(self.n_starts) if not trace.diverged[j]]
        transitions = []
        for duration_s in durations_s:
            windows = [self._windows(trace, j, duration_s) for j in kept]
            transitions.append(
                transition_from_windows(
                    np.concatenate(windows) if windows else np.zeros((0, 3)), duration_s
                )
            )
        return tuple(transitions)

    def _rollout(self, params: np.ndarray, seeds: list[int]) -> Trace:
        """Every row of `params` from the rest state, `n_starts` CPG starts per seed, for the
        settle and measurement periods (rows in seed order, starts within)."""
        k = self.n_starts
        cpg_states = []
        for s in seeds:
            rng = np.random.default_rng(s)
            cpg_states += [self.simulator.cpg.initial_state(rng) for _ in range(k)]
        return self.simulator.rollout(
            self.simulator.rest_state,
            np.stack(cpg_states),
            np.repeat(params, k, axis=0),
            self.horizon_steps,
        ).trace

    def _steady(self, trace: Trace, i: int) -> tuple[np.ndarray, np.ndarray]:
        """Row `i`'s reference positions and headings over the measurement period."""
        first = int(round(self.spec.settle_duration_s / trace.sample_dt_s))
        return trace.reference_xy_m[i, first:], trace.heading_rad[i, first:]

    def _windows(self, trace: Trace, i: int, duration_s: float) -> np.ndarray:
        xy, heading = self._steady(trace, i)
        return window_relative_poses(xy, heading, trace.sample_dt_s, duration_s)

    def _measure(self, trace: Trace, i: int) -> StartMeasure:
        spec = self.spec
        xy, heading = self._steady(trace, i)
        dt = trace.sample_dt_s
        tipped = bool((trace.up_z[i] < spec.stability.min_up_z).any())
        if trace.diverged[i]:
            return StartMeasure(0.0, 0.0, np.zeros(N_STABILITY_WINDOWS), True, tipped, None)
        return StartMeasure(
            forward_velocity_m_s(xy, heading, dt),
            yaw_rate_deg_s(heading, dt),
            window_yaw_rates_deg_s(heading, dt, N_STABILITY_WINDOWS),
            False,
            tipped,
            self._windows(trace, i, spec.primitive_duration_s),
        )


@dataclass(frozen=True)
class StartMeasure:
    """What one start of one gait measured.

    window_yaw_deg_s ``(3,)``: yaw rate per stability window; windows ``(n, 3)``: relative
    poses over every primitive-long window (None if the start diverged).
    """

    velocity_m_s: float
    yaw_rate_deg_s: float
    window_yaw_deg_s: np.ndarray
    diverged: bool
    tipped: bool
    windows: np.ndarray | None


def start_is_stable(spec: RobotSpec, start: StartMeasure) -> bool:
    """The thesis' single-run stability test applied to one start alone."""
    if start.diverged or start.tipped:
        return False
    spread = float(np.abs(start.window_yaw_deg_s - start.yaw_rate_deg_s).max())
    return (
        start.velocity_m_s >= spec.stability.min_forward_velocity_m_s
        and spread <= spec.stability.max_yaw_rate_deviation_deg_s
    )


def combine_starts(
    spec: RobotSpec, starts: list[StartMeasure], params: np.ndarray, seed: int
) -> GaitOutcome:
    """One outcome from the starts of a gait (see the module docstring)."""
    named = tuple(float(v) for v in params)
    tipped = any(s.tipped for s in starts)
    if any(s.diverged for s in starts):
        return GaitOutcome(
            named,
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
    velocity = float(np.median([s.velocity_m_s for s in starts]))
    yaw = float(np.median([s.yaw_rate_deg_s for s in starts]))
    spread = max(
        max(float(np.abs(s.window_yaw_deg_s - s.yaw_rate_deg_s).max()), abs(s.yaw_rate_deg_s - yaw))
        for s in starts
    )
    stable = (
        not tipped
        and min(s.velocity_m_s for s in starts) >= spec.stability.min_forward_velocity_m_s
        and spread <= spec.stability.max_yaw_rate_deviation_deg_s
    )
    return GaitOutcome(
        params=named,
        seed=seed,
        forward_velocity_m_s=velocity,
        yaw_rate_deg_s=yaw,
        yaw_rate_spread_deg_s=spread,
        stable=stable,
        bin=spec.bin_of(yaw, velocity) if stable else None,
        diverged=False,
        tipped=tipped,
        transition=transition_from_windows(
            np.concatenate([s.windows for s in starts]), spec.primitive_duration_s
        ),
    )


@dataclass(frozen=True)
class EvaluatorFactory:
    """Picklable recipe for a worker's evaluator (a pool's setup): a robot by name (or a file
    robot's path, `RobotSpec.reference`) in a world, one thread."""

    robot: str
    world: World = EARTH

    def __call__(self) -> Evaluator:
        from gaitplan.robots import get_robot

        return Evaluator(get_robot(self.robot), n_threads=1, world=self.world)
