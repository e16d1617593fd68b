"""Control sets a planner composes: one CPG parameter vector per control, with or without an
expected SE(2) transition (a library has them; random control sets do not)."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from gaitplan.evaluate.outcome import Transition
from gaitplan.geometry import SE2
from gaitplan.library import GaitLibrary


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
    name: str
    controls: tuple[Control, ...]
    duration_s: float

    @property
    def has_expectations(self) -> bool:
        return all(c.transition is not None for c in self.controls)

    @property
    def top_speed_m_s(self) -> float:
        """Largest expected displacement per second (admissible-ish A* heuristic scale)."""
        speeds = [
            np.hypot(c.transition.dx_m, c.transition.dy_m) / c.transition.duration_s
            for c in self.controls
            if c.transition is not None
        ]
        return max(speeds, default=1.0)

    def __len__(self) -> int:
        return len(self.controls)


def controls_from_library(library: GaitLibrary, name: str = "library") -> ControlSet:
    controls = tuple(
        Control(i, f"bin{g.bin}", np.array(g.params), g.transition)
        for i, g in enumerate(library.gaits)
    )
    return ControlSet(name, controls, library.primitive_duration_s)
