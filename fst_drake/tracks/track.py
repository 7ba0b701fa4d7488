"""A track: the centre line with the widths to each edge, the cones, where the lap starts and ends.

Every reader (:mod:`fst_drake.tracks`) produces a :class:`Track`; the lap
events, the racing line and the lap-time simulator take one. World frame,
metres: x, y on the ground, the same frame the car is simulated in.
"""

from __future__ import annotations

import dataclasses as dc

import numpy as np


@dc.dataclass
class Track:
    """A centre line with widths, and the cones that mark it.

    ``centre`` runs in the driving direction; for a closed track the last
    point is not a copy of the first (the loop closes implicitly). Widths are
    measured from the centre line to each edge (FS cones' inner faces).
    """

    name: str
    centre: np.ndarray  # (n, 2) centre line points, m
    width_left: np.ndarray  # (n,) centre line to the left edge, m
    width_right: np.ndarray  # (n,) centre line to the right edge, m
    closed: bool  # a loop (endurance, trackdrive) or open (autocross: start and finish apart)
    cones_left: np.ndarray = dc.field(default_factory=lambda: np.zeros((0, 2)))  # blue, (k, 2)
    cones_right: np.ndarray = dc.field(default_factory=lambda: np.zeros((0, 2)))  # yellow, (k, 2)
    cones_timing: np.ndarray = dc.field(default_factory=lambda: np.zeros((0, 2)))  # orange / big orange, (k, 2)
    # Distance along the centre line of the start line and of the finish line
    # (equal for a closed track timed at one line), m.
    start_s: float = 0.0
    finish_s: float | None = None  # None: the end of the centre line (open) or the start line (closed)
    source: str = ""  # the file it was read from

    def __post_init__(self) -> None:
        self.centre = np.asarray(self.centre, float).reshape(-1, 2)
        n = len(self.centre)
        self.width_left = np.broadcast_to(np.asarray(self.width_left, float), (n,)).copy()
        self.width_right = np.broadcast_to(np.asarray(self.width_right, float), (n,)).copy()
        for name in ("cones_left", "cones_right", "cones_timing"):
            setattr(self, name, np.asarray(getattr(self, name), float).reshape(-1, 2))

    @property
    def s(self) -> np.ndarray:
        """Distance along the centre line at each point, m (0 at the first point)."""
        d = np.hypot(*np.diff(self.centre, axis=0).T)
        return np.concatenate([[0.0], np.cumsum(d)])

    @property
    def length(self) -> float:
        """The centre line's length, m (round the loop for a closed track)."""
        n = float(self.s[-1])
        if self.closed:
            n += float(np.hypot(*(self.centre[0] - self.centre[-1])))
        return n

    @property
    def finish(self) -> float:
        """Distance along the centre line of the finish line, m."""
        if self.finish_s is not None:
            return float(self.finish_s)
        return float(self.start_s) if self.closed else float(self.s[-1])

    def tangents(self) -> np.ndarray:
        """Unit tangent at each point, (n, 2) (central differences; wrapping on a closed track)."""
        c = self.centre
        if self.closed:
            d = np.roll(c, -1, axis=0) - np.roll(c, 1, axis=0)
        else:
            d = np.gradient(c, axis=0)
        return d / np.linalg.norm(d, axis=1, keepdims=True)

    def edges(self) -> tuple[np.ndarray, np.ndarray]:
        """The left and right edges, each (n, 2), m."""
        t = self.tangents()
        normal = np.column_stack([-t[:, 1], t[:, 0]])  # to the left of the driving direction
        return self.centre + normal * self.width_left[:, None], self.centre - normal * self.width_right[:, None]
