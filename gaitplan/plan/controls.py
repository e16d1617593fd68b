"""Control sets a planner composes: one CPG parameter vector per control, with or without an
expected SE(2) transition (a library has them; random control sets do not), and, from a
version-2 library, the expected transition of each control right after each other one (the
switch table) and, from a version-3 one, of each control's first primitive from rest (the
table's from-rest row), and, from a version-4 one, of each control over primitives shorter than
the set's (`short_durations_s`, steady only): `ControlSet.expected_delta(control, after,
duration_s)` is the one place that picks."""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from gaitplan.errors import InputError
from gaitplan.evaluate.outcome import Transition
from gaitplan.geometry import SE2
from gaitplan.library import GaitLibrary
from gaitplan.plan.drive import Drive
from gaitplan.robots.spec import RobotSpec


@dataclass(frozen=True)
class Control:
    index: int
    label: str
    params: np.ndarray
    transition: Transition | None

    @property
    def expected_delta(self) -> SE2 | None:
        t = self.transition
        return None if t is None else SE2(t.dx_m, t.dy_m, t.dtheta_rad)


@dataclass(frozen=True)
class ControlSet:
    """Controls of one kind; `drive` says what their parameter vectors mean."""

    name: str
    controls: tuple[Control, ...]
    duration_s: float
    drive: Drive = Drive.CPG
    # switch[i][j]: expected transition of control j right after control i (None on the
    # diagonal); None: no switch table (steady expectations only)
    switch: tuple[tuple[Transition | None, ...], ...] | None = None
    # from_rest[j]: expected transition of control j's first primitive from the settled rest
    # state (a plan's first edge); None: not measured (steady expectation at the root)
    from_rest: tuple[Transition, ...] | None = None
    # the builder's archive beside the library (`gaitplan.library.archive`), when there is one
    archive_path: Path | None = None
    # durations (s, ascending, each shorter than `duration_s`) a planner may also run a
    # control for, and short[i][k]: control i's expected steady transition over
    # short_durations_s[k] (a version-4 library's short primitives; an archive gait has none)
    short_durations_s: tuple[float, ...] = ()
    short: tuple[tuple[Transition, ...], ...] = ()

    @property
    def has_expectations(self) -> bool:
        return all(c.transition is not None for c in self.controls)

    @property
    def has_switches(self) -> bool:
        return self.switch is not None

    def durations_for(self, control: Control) -> tuple[float, ...]:
        """The durations (s) a planner may run `control` for: its short primitives', then the
        set's `duration_s`."""
        if control.index < len(self.short):
            return self.short_durations_s + (self.duration_s,)
        return (self.duration_s,)

    def expected_delta(
        self, control: Control, after: int | None = None, duration_s: float | None = None
    ) -> SE2:
        """Expected SE(2) motion of `control` applied right after control index `after` for
        `duration_s` (None: the set's `duration_s`): over a short primitive, its steady one;
        else the switch table's pair expectation when `after` is another control and the set
        has a table; at the root from rest (`after` None) the table's from-rest row when it
        has one; the steady one after itself, or without a table (or row)."""
        if duration_s is not None and duration_s != self.duration_s:
            t = self.short[control.index][self.short_durations_s.index(duration_s)]
        elif after is None:
            if self.from_rest is None or control.index >= len(self.from_rest):
                return control.expected_delta
            t = self.from_rest[control.index]
        elif after == control.index or self.switch is None:
            return control.expected_delta
        elif max(after, control.index) >= len(self.switch):  # an archive gait: no pair row
            return control.expected_delta
        else:
            t = self.switch[after][control.index]
        return SE2(t.dx_m, t.dy_m, t.dtheta_rad)

    @property
    def top_speed_m_s(self) -> float:
        """Largest expected displacement per second (admissible-ish A* heuristic scale)."""
        transitions = [c.transition for c in self.controls if c.transition is not None]
        transitions += [t for row in self.short for t in row]
        speeds = [np.hypot(t.dx_m, t.dy_m) / t.duration_s for t in transitions]
        return max(speeds, default=1.0)

    def __len__(self) -> int:
        return len(self.controls)


def controls_from_library(
    library: GaitLibrary, name: str = "library", archive_path: Path | None = None
) -> ControlSet:
    controls = tuple(
        Control(i, f"bin{g.bin}", np.array(g.params), g.transition)
        for i, g in enumerate(library.gaits)
    )
    table = library.switch
    switch = None if table is None else table.transitions
    from_rest = None if table is None else table.from_rest
    short = library.short_primitives
    return ControlSet(
        name,
        controls,
        library.primitive_duration_s,
        switch=switch,
        from_rest=from_rest,
        archive_path=archive_path,
        short_durations_s=() if short is None else short.durations_s,
        short=() if short is None else short.transitions,
    )


def archive_path_of(library_path: Path) -> Path | None:
    """The builder's archive kept beside a library: ``NAME.archive.json`` for ``NAME.json``."""
    path = library_path.with_name(f"{library_path.stem}.archive.json")
    return path if path.is_file() else None


ARCHIVE_GAITS_PER_BIN = 2  # archive gaits an adapter adds to each bin's library gait
ARCHIVE_MIN_SPREAD = 0.25  # unit-box distance (of CPG parameters) between the gaits of a bin


def with_archive_gaits(
    controls: ControlSet, archive, spec: RobotSpec, per_bin: int = ARCHIVE_GAITS_PER_BIN
) -> ControlSet:
    """`controls` (a library's) followed by `per_bin` more gaits of each of its bins from the
    builder's archive: the fastest stable ones, each at least `ARCHIVE_MIN_SPREAD` (in the unit
    box of the robot's CPG bounds) from the bin's gaits already taken, so that a damaged robot
    has gaits from other parts of parameter space to try. Their expectations are the
    archive's steady-state motions (no pair or from-rest rows)."""
    low, high = np.asarray(spec.lower_bounds), np.asarray(spec.upper_bounds)
    unit = (archive.params() - low) / (high - low)
    entry = {o.params: o for o in archive.outcomes}
    taken = {tuple(c.params) for c in controls.controls}
    if not taken <= entry.keys():
        raise InputError(
            f"{controls.archive_path}: the archive is not of the build of library "
            f"{controls.name!r} (its gaits are not in it)",
            parameter="adapt",
        )
    extra = []
    for c in controls.controls:
        chosen = [(np.asarray(c.params) - low) / (high - low)]
        bin_ = entry[tuple(c.params)].bin
        rows = [
            k
            for k, o in enumerate(archive.outcomes)
            if o.stable and o.bin == bin_ and o.params not in taken
        ]
        rows.sort(key=lambda k: -archive.outcomes[k].forward_velocity_m_s)
        for k in rows:
            if len(chosen) > per_bin:
                break
            if min(np.linalg.norm(unit[k] - u) for u in chosen) < ARCHIVE_MIN_SPREAD:
                continue
            chosen.append(unit[k])
            extra.append(k)
    n = len(controls.controls)
    added = tuple(
        Control(
            n + i,
            f"archive{archive.eval_index[k]}",
            np.array(archive.outcomes[k].params),
            archive.outcomes[k].transition,
        )
        for i, k in enumerate(extra)
    )
    return dataclasses.replace(controls, controls=controls.controls + added)


def require_switches(controls: ControlSet) -> None:
    """InputError (``--require-switches``) unless `controls` has a switch table."""
    if controls.has_switches:
        return
    what = "a schema_version 1 library" if controls.has_expectations else "a random control set"
    raise InputError(
        f"require_switches: control set {controls.name!r} has no gait-switch table ({what}); "
        "add one with gaitplan library add-switches",
        parameter="require_switches",
    )


RANDOM_CONTROL_SETS = ("random-cpg", "random-torque")
MAX_RANDOM_TORQUE_NM = 0.5


def random_control_set(spec: RobotSpec, kind: str, count: int, seed: int) -> ControlSet:
    """`count` random controls without expectations (the thesis' random baselines, Table 5.1).

    random-cpg: uniform CPG parameter vectors in the spec's bounds. random-torque: uniform
    constant torque vectors in ±0.5 N·m for the spec's actuators.
    """
    rng = np.random.default_rng(seed)
    if kind == "random-cpg":
        vectors = rng.uniform(spec.lower_bounds, spec.upper_bounds, (count, spec.n_params))
        drive = Drive.CPG
    elif kind == "random-torque":
        vectors = rng.uniform(
            -MAX_RANDOM_TORQUE_NM, MAX_RANDOM_TORQUE_NM, (count, len(spec.actuators))
        )
        drive = Drive.TORQUE
    else:
        raise InputError(
            f"unknown control set {kind!r}; expected one of {', '.join(RANDOM_CONTROL_SETS)} or a library"
        )
    controls = tuple(Control(i, f"{kind}{i}", v, None) for i, v in enumerate(vectors))
    return ControlSet(f"{kind}-s{seed}", controls, spec.primitive_duration_s, drive)
