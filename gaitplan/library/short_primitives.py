"""Short primitives: each library gait's expected steady motion over primitives shorter than
the library's (schema version 4), so a planner chooses a gait *and* how long to run it.

A fast gait whose 1 s primitive covers 1.5 m cannot pass between cylinders 1 m apart; the same
gait for 0.25 s can. Each gait is measured as the evaluator measures its primitive's transition
(`Evaluator.steady_transitions`): from the settled rest state, `n_starts` CPG starts drawn from
``SeedSequence([seed, bin])`` run for the settle and measurement periods, and every window of
each duration, 0.25 s apart, of the measurement period is pooled over the starts. One gait is
one task on the `gaitplan.workers` pool (one batched rollout of `n_starts` rows). The durations
come from the robot file's `short_primitive_durations_s` unless given.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Callable

import numpy as np

from gaitplan.errors import InputError
from gaitplan.evaluate.evaluator import Evaluator, EvaluatorFactory
from gaitplan.evaluate.outcome import Transition
from gaitplan.library.format import GaitLibrary, ShortPrimitives
from gaitplan.robots import get_robot
from gaitplan.robots.spec import SAMPLE_STRIDE_STEPS, RobotSpec, whole_samples
from gaitplan.workers import run_each

ShortProgress = Callable[[int, int], None]
"""``progress(gaits_done, gaits_total)``."""

MIN_SHORT_DURATION_S = 0.05  # a shorter primitive is a few physics steps of a gait


def checked_durations(
    spec: RobotSpec, durations_s, sample_s: float, source: str = "durations"
) -> tuple[float, ...]:
    """`durations_s` sorted, each a whole number of the rollouts' samples (`sample_s`), at
    least `MIN_SHORT_DURATION_S` and shorter than the robot's `primitive_duration_s`
    (InputError naming `source` otherwise)."""
    try:
        values = tuple(sorted({float(d) for d in durations_s}))
    except (TypeError, ValueError):
        values = ()

    if not values or not all(
        MIN_SHORT_DURATION_S <= d < spec.primitive_duration_s and whole_samples(d, sample_s)
        for d in values
    ):
        got = list(durations_s) if isinstance(durations_s, list | tuple) else durations_s
        raise InputError(
            f"{source}: expected one or more durations in [{MIN_SHORT_DURATION_S:g}, "
            f"{spec.primitive_duration_s:g}) s ({spec.name}'s primitive_duration_s), each a "
            f"whole number of {sample_s:g} s samples, got {got!r}",
            parameter=source,
        )
    return values


def start_seed(seed: int, bin_: int) -> int:
    """The evaluator seed of a gait's starts: ``SeedSequence([seed, bin])``'s first word."""
    return int(np.random.SeedSequence([seed, bin_]).generate_state(1)[0])


def gait_row(
    evaluator: Evaluator, params: np.ndarray, bin_: int, seed: int, durations_s: tuple[float, ...]
) -> tuple[int, tuple[Transition, ...]]:
    """One gait's short transitions (a pool task): the gait's bin and one per duration."""
    return bin_, evaluator.steady_transitions(params, start_seed(seed, bin_), durations_s)


def measure_short_primitives(
    library: GaitLibrary,
    durations_s: tuple[float, ...],
    spec: RobotSpec | None = None,
    *,
    seed: int | None = None,
    workers: int | None = None,
    executor: str = "local",
    address: str | None = None,
    progress: ShortProgress | None = None,
) -> ShortPrimitives:
    """Every gait of `library` over each of `durations_s`, in the library's world, on
    `workers` workers of the `executor` (``local`` or ``ray`` at `address`); `seed` defaults
    to the library's run seed. The result depends on neither the executor nor the workers."""
    spec = spec if spec is not None else get_robot(library.robot)
    model = spec.load_model(library.learned_in)
    durations_s = checked_durations(spec, durations_s, model.opt.timestep * SAMPLE_STRIDE_STEPS)
    seed = library.provenance.seed if seed is None else seed
    n = len(library.gaits)
    rows: dict[int, tuple[Transition, ...]] = {}
    if progress is not None:
        progress(0, n)
    if n:
        setup = EvaluatorFactory(spec.reference, library.learned_in)
        calls = [(gait_row, (np.array(g.params), g.bin, seed, durations_s)) for g in library.gaits]
        rows.update(run_each(executor, calls, workers, setup, address, progress))
    return ShortPrimitives(
        durations_s=durations_s,
        seed=seed,
        n_simulated=n * spec.n_starts,
        transitions=tuple(rows[g.bin] for g in library.gaits),
    )


def add_short_primitives(
    library: GaitLibrary,
    durations_s: tuple[float, ...] | None = None,
    spec: RobotSpec | None = None,
    **options,
) -> GaitLibrary:
    """`library` with its short primitives measured (schema version 4); its gaits and switch
    table unchanged. `durations_s` defaults to the robot's `short_primitive_durations_s`;
    `options` (seed, workers, executor, address, progress) as `measure_short_primitives`'."""
    spec = spec if spec is not None else get_robot(library.robot)
    if durations_s is None:
        durations_s = spec.short_primitive_durations_s
        if not durations_s:
            raise InputError(
                f"durations: robot {spec.name} names no short_primitive_durations_s; give "
                "the durations",
                parameter="durations",
            )
    table = measure_short_primitives(library, durations_s, spec, **options)
    return dataclasses.replace(library, short_primitives=table)
