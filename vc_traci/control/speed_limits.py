"""Track speed limits ahead of each follower (pure numpy).

A follower must be at or below every limit from the point where that limit starts. With
service braking b it can meet a limit v_j starting at s_j from position s if
v <= sqrt(v_j^2 + 2 b (s_j - s)); the allowed speed now is the least of these over the limits
ahead and the current one. The controller then caps its traction so that the Euler step ends at
or below that speed (:meth:`vc_traci.control.controller.FollowerController.step`).
"""

from __future__ import annotations

import numpy as np


class SpeedProfile:
    """Per follower, its route's speed limits as (start coordinate [m], limit [m/s]) rows,
    padded with +inf starts; ``allowed_speed`` is vectorised over followers and limits."""

    def __init__(self, starts_m: np.ndarray, limits_mps: np.ndarray):
        self.starts_m = np.asarray(starts_m, dtype=float)  # (followers, segments), ascending
        self.limits_mps = np.asarray(limits_mps, dtype=float)
        # A segment ends where the next one starts; padding segments never apply.
        ends = np.concatenate(
            [self.starts_m[:, 1:], np.full((len(self.starts_m), 1), np.inf)], axis=1
        )
        self._ends = np.where(np.isfinite(self.starts_m), ends, -np.inf)
        self._limits_sq = self.limits_mps**2

    def allowed_speed(self, position_m, decel_mps2, ahead_m=0.0) -> np.ndarray:
        """Largest speed [m/s] from which every limit ahead is met braking at ``decel``.

        ``ahead_m``: how far the follower runs before its next decision (about v dt); the
        curve is evaluated from there, so the step's own travel is accounted for.
        """
        s = (np.asarray(position_m, dtype=float) + ahead_m)[:, None]
        dist = np.maximum(self.starts_m - s, 0.0)  # 0 for the current segment
        curve = np.sqrt(self._limits_sq + (2.0 * np.asarray(decel_mps2))[:, None] * dist)
        # Only the current segment and those ahead apply (a segment behind has ended).
        return np.where(self._ends > s, curve, np.inf).min(axis=1)

    def limit_at(self, position_m) -> np.ndarray:
        """The limit in force at ``position_m`` [m/s] (per follower)."""
        s = np.asarray(position_m, dtype=float)[:, None]
        idx = np.maximum((self.starts_m <= s).sum(axis=1) - 1, 0)
        return self.limits_mps[np.arange(len(idx)), idx]
