"""The N + 1 publish channels of the thesis' architecture (§4.5, Fig. 4.2).

Every finished evaluation is published to exactly one channel: channel k for a stable gait whose
yaw rate fell in bin k, channel N ("negative") for everything else. BO node k subscribes to
channel k only; the kNN classifiers read every channel.
"""

from __future__ import annotations

import numpy as np

from gaitplan.evaluate.outcome import GaitOutcome


class Channels:
    """Append-only record of published samples, in publication order, split by channel."""

    def __init__(self, n_bins: int, dim: int):
        self.n_bins = n_bins
        self.dim = dim
        self._x: list[np.ndarray] = []
        self._velocity: list[float] = []
        self._channel: list[int] = []
        self._by_channel: list[list[int]] = [[] for _ in range(n_bins + 1)]

    @property
    def negative(self) -> int:
        """Index of the negative channel (unstable, diverged or out-of-bin gaits)."""
        return self.n_bins

    def __len__(self) -> int:
        return len(self._channel)

    def channel_of(self, outcome: GaitOutcome) -> int:
        return self.negative if outcome.bin is None else int(outcome.bin)

    def publish(self, x_unit: np.ndarray, outcome: GaitOutcome) -> int:
        """Record one sample (unit-cube point, outcome); returns the channel it went to."""
        channel = self.channel_of(outcome)
        self._by_channel[channel].append(len(self._channel))
        self._x.append(np.asarray(x_unit, dtype=float).reshape(self.dim))
        self._velocity.append(float(outcome.forward_velocity_m_s))
        self._channel.append(channel)
        return channel

    def count(self, channel: int) -> int:
        return len(self._by_channel[channel])

    def subscribe(self, channel: int) -> tuple[np.ndarray, np.ndarray]:
        """What a subscriber of one channel sees: points ``(n, dim)`` and velocities ``(n,)``."""
        rows = self._by_channel[channel]
        if not rows:
            return np.empty((0, self.dim)), np.empty(0)
        return np.stack([self._x[i] for i in rows]), np.array([self._velocity[i] for i in rows])

    def read_all(self) -> tuple[np.ndarray, np.ndarray]:
        """What the classifiers see: every point ``(n, dim)`` and its channel ``(n,)``."""
        if not self._x:
            return np.empty((0, self.dim)), np.empty(0, dtype=int)
        return np.stack(self._x), np.array(self._channel, dtype=int)
