"""One owner of a build's life: start a run, resume it, extend its budget.

`BuildSession.start` names the run directory and creates its store, `BuildSession.resume`
reopens one and checks the given settings against the stored ones, and `BuildSession.open`
does whichever the caller asks for or, when it does not say, the directory calls for. Either way the executor is made before a new store (a
run directory exists only once its workers do), a resumed run keeps its stored worker count
unless told otherwise, and the session owns the store — and the executor, unless it was handed
one to share — as a context manager. `gaitplan build-library` and `gaitplan compare` both run
their builds through it.

The budget rule, the same for every caller: a resumed run keeps its stored budget unless given
another; a budget below the stored one is refused (InputError, parameter ``budget``); an equal
one continues an interrupted run, or, when every evaluation is stored, does nothing but write
the library again; a larger one extends the run.
"""

from __future__ import annotations

import time
from collections.abc import Mapping
from pathlib import Path

from gaitplan import checks
from gaitplan.errors import InputError
from gaitplan.evaluate.evaluator import EvaluatorFactory
from gaitplan.learn.executors import Executor, make_executor
from gaitplan.learn.loop import (
    BuildReport,
    BuildSettings,
    Progress,
    resume_settings,
    run_build,
    start_run,
)
from gaitplan.learn.optimizer import MethodOptions
from gaitplan.learn.registry import get_method
from gaitplan.learn.store import DB_NAME, RunStore
from gaitplan.robots import get_robot
from gaitplan.robots.spec import RobotSpec
from gaitplan.worlds import EARTH, World


class BuildSession:
    """A run store and the executor that evaluates its jobs, for one session of a build."""

    def __init__(self, store: RunStore, executor: Executor, owns_executor: bool = True):
        self.store = store
        self.executor = executor
        self._owns_executor = owns_executor
        self.settings = resume_settings(store)
        store.set_meta("workers", executor.n_workers)  # what a later resume keeps

    @classmethod
    def start(
        cls,
        robot: str | RobotSpec,
        method: str,
        budget: int,
        *,
        seed: int = 0,
        run_dir: str | Path | None = None,
        out: str | Path | None = None,
        options: MethodOptions | Mapping[str, float] | None = None,
        workers: int | None = None,
        executor: str | Executor = "local",
        address: str | None = None,
        world: World = EARTH,
    ) -> BuildSession:
        """A new run of `method` on a registered `robot` with `budget` evaluations, learned in
        `world` (a shared `executor` must simulate in the same world), with the method's
        `options` (its `Options`, or ``{name: number}`` of them; None: its defaults).

        `run_dir` defaults to ``runs/ROBOT_METHOD_sSEED_TIME``, `out` (the library JSON) to
        ``RUN_DIR/library.json``; `workers` (default: cores) and `address` configure the
        `executor` kind (``local`` or ``ray``) unless an `Executor` to share is given.
        """
        spec = robot if isinstance(robot, RobotSpec) else get_robot(robot)
        robot = spec.reference  # a name, or a file robot's path: what a worker resolves
        if isinstance(options, Mapping):
            options = get_method(method).Options.parse(options, method)
        stamp = time.strftime("%Y%m%d-%H%M%S")
        run_dir = Path(run_dir or f"runs/{spec.name}_{method}_s{seed}_{stamp}")
        out = out or run_dir / "library.json"
        settings = BuildSettings(robot, method, budget, seed, str(out), options, world)
        pool, owned = _executor(executor, robot, workers, address, world)
        try:
            store = start_run(settings, run_dir)
        except BaseException:
            if owned:
                pool.close()
            raise
        return cls(store, pool, owned)

    @classmethod
    def resume(
        cls,
        run_dir: str | Path,
        *,
        budget: int | None = None,
        robot: str | RobotSpec | None = None,
        method: str | None = None,
        seed: int | None = None,
        options: MethodOptions | Mapping[str, float] | None = None,
        workers: int | None = None,
        executor: str | Executor = "local",
        address: str | None = None,
        world: World | None = None,
        parameter: str = "resume",
    ) -> BuildSession:
        """Continue the run in `run_dir` (see the module's budget rule), in its stored world.

        `robot`, `method`, `seed`, `options` and `world`, when given, must equal the stored ones;
        `workers` defaults to the run's own worker count; `parameter` names `run_dir` in errors.
        """
        if budget is not None:
            checks.count(budget, "budget", high=checks.MAX_BUDGET)
        if seed is not None:
            checks.seed(seed)
        store = RunStore.open(run_dir, parameter)
        try:
            stored = resume_settings(store)
            if robot is not None:
                robot = (robot if isinstance(robot, RobotSpec) else get_robot(robot)).reference
            for parameter, given, kept in (
                ("robot", robot, stored.robot),
                ("method", method, stored.method),
                ("seed", seed, stored.seed),
            ):
                if given is not None and given != kept:
                    raise InputError(
                        f"{parameter} {given} differs from the resumed run's {kept}",
                        parameter=parameter,
                    )
            if isinstance(options, Mapping):
                options = type(stored.options).parse(options, stored.method)
            if options is not None and options != stored.options:
                raise InputError(
                    f"{store.run_dir}: the run was made with other method options "
                    f"({stored.options}); use another directory for a variant"
                )
            if world is not None and world.world_hash() != stored.world.world_hash():
                raise InputError(
                    f"{store.run_dir}: the run was learned in world {stored.world.name} "
                    f"({stored.world.world_hash()}), not {world.name} ({world.world_hash()})",
                    parameter="world",
                )
            if budget is not None and budget < stored.budget:
                raise InputError(
                    f"budget {budget} is below the {stored.budget} of the run in "
                    f"{store.run_dir}; a resumed run can keep or raise its budget, not lower it",
                    parameter="budget",
                )
            if workers is None:
                workers = store.meta().get("workers")
            pool, owned = _executor(executor, stored.robot, workers, address, stored.world)
        except BaseException:
            store.close()
            raise
        if budget is not None and budget != stored.budget:
            store.set_meta("budget", budget)
        return cls(store, pool, owned)

    @classmethod
    def open(
        cls,
        run_dir: str | Path | None,
        robot: str | RobotSpec | None,
        method: str | None,
        budget: int | None,
        *,
        resume: bool | None = None,
        seed: int | None = None,
        out: str | Path | None = None,
        options: MethodOptions | Mapping[str, float] | None = None,
        workers: int | None = None,
        executor: str | Executor = "local",
        address: str | None = None,
        world: World | None = None,
    ) -> BuildSession:
        """Resume the run in `run_dir` or start it: as `resume` says (True: resume, the
        settings given must match; False: start, `run_dir` may be None for a new name), or
        with `resume` None whichever `run_dir` calls for (a run store there: resume; options
        not given are then the method's defaults, which a resumed run must have). A new run
        needs `robot`, `method` and `budget`; its seed defaults to 0, its world to Earth, its
        library to ``RUN_DIR/library.json``."""
        named_by = "resume" if resume else "run_dir"  # in errors
        if resume is None:
            resume = run_dir is not None and (Path(run_dir) / DB_NAME).exists()
            if options is None and method is not None:
                options = get_method(method).Options()
        pool = dict(workers=workers, executor=executor, address=address)
        if resume:
            return cls.resume(
                run_dir, budget=budget, robot=robot, method=method, seed=seed,
                options=options, world=world, parameter=named_by, **pool,
            )  # fmt: skip
        return cls.start(
            robot, method, budget, seed=seed or 0, run_dir=run_dir, out=out, options=options,
            world=world or EARTH, **pool,
        )  # fmt: skip

    @property
    def budget(self) -> int:
        return self.settings.budget

    @property
    def n_stored(self) -> int:
        """Evaluations already in the store (replayed, not repeated, by `run`)."""
        return self.store.count()

    @property
    def finished(self) -> bool:
        """Every evaluation of the budget is stored and the library has been written."""
        return self.n_stored >= self.budget and Path(self.settings.out).exists()

    def run(self, progress: Progress | None = None) -> BuildReport:
        """Evaluate what the budget still allows and write the library (`BuildReport.out`).

        `progress(done, rate_eval_s, best_velocity_m_s_per_bin)` is called after every wait.
        """
        return run_build(self.store, self.executor, progress)

    def close(self) -> None:
        """Close the store, and the executor if this session made it."""
        self.store.close()
        if self._owns_executor:
            self.executor.close()

    def __enter__(self) -> BuildSession:
        return self

    def __exit__(self, *exc) -> None:
        self.close()


def _executor(
    executor: str | Executor,
    robot: str,
    workers: int | None,
    address: str | None,
    world: World = EARTH,
) -> tuple[Executor, bool]:
    """(the executor to use, whether the session owns it)."""
    if isinstance(executor, Executor):
        return executor, False
    return make_executor(executor, EvaluatorFactory(robot, world), workers, address), True
