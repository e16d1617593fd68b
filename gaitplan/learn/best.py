"""The library so far: the fastest stable gait found in each bin, and the per-bin series."""

from __future__ import annotations

from gaitplan.evaluate.outcome import GaitOutcome
from gaitplan.library.format import Gait


class BestPerBin:
    """Fastest stable outcome per bin plus how many evaluations landed in each bin.

    Ties keep the earlier evaluation, so the result depends only on the order of `update`s.
    """

    def __init__(self, n_bins: int):
        self.n_bins = n_bins
        self.best: list[GaitOutcome | None] = [None] * n_bins
        self.counts = [0] * n_bins

    def update(self, outcome: GaitOutcome) -> bool:
        """Account for one outcome; True when it became its bin's best."""
        if outcome.bin is None or not outcome.stable:
            return False
        k = outcome.bin
        self.counts[k] += 1
        current = self.best[k]
        if current is None or outcome.forward_velocity_m_s > current.forward_velocity_m_s:
            self.best[k] = outcome
            return True
        return False

    def velocities(self) -> list[float | None]:
        """Best forward velocity per bin (m/s), None where nothing stable landed yet."""
        return [None if o is None else o.forward_velocity_m_s for o in self.best]

    def gaits(self) -> list[Gait]:
        return [
            Gait(
                bin=k,
                params=o.params,
                forward_velocity_m_s=o.forward_velocity_m_s,
                yaw_rate_deg_s=o.yaw_rate_deg_s,
                transition=o.transition,
                n_evaluations=self.counts[k],
            )
            for k, o in enumerate(self.best)
            if o is not None
        ]
