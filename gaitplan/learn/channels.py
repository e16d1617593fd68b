"""The N + 1 publish channels of the thesis' architecture (§4.5, Fig. 4.2).

Every finished evaluation is published to exactly one channel: channel k for a stable gait whose
yaw rate fell in bin k, channel N ("negative") for everything else. BO node k subscribes to
channel k only; the kNN classifiers read every channel.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from gaitplan.evaluate.outcome import GaitOutcome


class Channels:
    """Append-only record of published samples, in publication order, split by channel."""

    def __init__(self, n_bins: int, dim: int, n_speed_bins: int = 1):
        """`n_bins` cells; in a 2-D behaviour space, `n_speed_bins` speed bands per yaw-rate
        bin (cell i·M + j)."""
        self.n_bins = n_bins
        self.n_speed_bins = n_speed_bins
        self.dim = dim
        self._n = 0
        self._x = np.empty((64, dim))  # grown by doubling; rows [0, _n) are samples
        self._velocity = np.empty(64)
        self._channel = np.empty(64, dtype=int)
        self._by_channel: list[list[int]] = [[] for _ in range(n_bins + 1)]

    @property
    def negative(self) -> int:
        """Index of the negative channel (unstable, diverged or out-of-bin gaits)."""
        return self.n_bins

    def __len__(self) -> int:
        return self._n

    def channel_of(self, outcome: GaitOutcome) -> int:
        return self.negative if outcome.bin is None else int(outcome.bin)

    def publish(self, x_unit: np.ndarray, outcome: GaitOutcome) -> int:
        """Record one sample (unit-cube point, outcome); returns the channel it went to."""
        channel = self.channel_of(outcome)
        if self._n == len(self._channel):
            self._x = np.concatenate([self._x, np.empty_like(self._x)])
            self._velocity = np.concatenate([self._velocity, np.empty_like(self._velocity)])
            self._channel = np.concatenate([self._channel, np.empty_like(self._channel)])
        self._x[self._n] = np.asarray(x_unit, dtype=float).reshape(self.dim)
        self._velocity[self._n] = float(outcome.forward_velocity_m_s)
        self._channel[self._n] = channel
        self._by_channel[channel].append(self._n)
        self._n += 1
        return channel

    def count(self, channels: int | Sequence[int]) -> int:
        return sum(len(self._by_channel[c]) for c in _as_tuple(channels))

    def subscribe(self, channels: int | Sequence[int]) -> tuple[np.ndarray, np.ndarray]:
        """What a subscriber of one or more channels sees, in publication order: points
        ``(n, dim)`` and velocities ``(n,)``."""
        channels = _as_tuple(channels)
        if len(channels) == 1:
            rows = self._by_channel[channels[0]]
        else:
            rows = sorted(i for c in channels for i in self._by_channel[c])
        return self._x[rows], self._velocity[rows]

    def neighbourhood(self, bin: int, radius: int) -> tuple[int, ...]:
        """Bin channels within `radius` bins of `bin` (clipped to the bins; never the negative);
        in a 2-D space, within `radius` yaw-rate bins and `radius` speed bands."""
        m = self.n_speed_bins
        if m == 1:
            return tuple(range(max(0, bin - radius), min(self.n_bins, bin + radius + 1)))
        i, j = divmod(bin, m)
        rows = range(max(0, i - radius), min(self.n_bins // m, i + radius + 1))
        columns = range(max(0, j - radius), min(m, j + radius + 1))
        return tuple(r * m + c for r in rows for c in columns)

    def read_all(self) -> tuple[np.ndarray, np.ndarray]:
        """What the classifiers see: every point ``(n, dim)`` and its channel ``(n,)``."""
        return self._x[: self._n].copy(), self._channel[: self._n].copy()


def _as_tuple(channels: int | Sequence[int]) -> tuple[int, ...]:
    return (int(channels),) if np.isscalar(channels) else tuple(int(c) for c in channels)
