"""Station stops of VC followers under the ``sequential`` station policy (pure numpy).

Platforms hold one train: a follower stops at the platform's stop point after its predecessor
has left it. Its reference acceleration is the lesser of the following law (11)-(12) and a
stopping law to the stop point; the HOCBF filter (18)/(21) still keeps the RBD to the
predecessor, so the stopping law never has to be safe on its own.
"""

from __future__ import annotations

import numpy as np

ARRIVED_WITHIN_M = 0.5  # a follower at rest this close to its stop point has arrived
AT_REST_MPS = 0.05
STOPPING_TIME_CONSTANT_S = 1.0  # T_c of the stopping law


def holding_band_m(decel_mps2, time_constant_s: float = STOPPING_TIME_CONSTANT_S):
    """How far short of its stop point [m] the stopping law holds a train at rest: at v = 0
    it asks for a = -b + sqrt(2 b x) / T_c, which is not positive for x <= b T_c^2 / 2. A
    follower that came to rest that close (held behind its predecessor, say) would never
    move again and never count as arrived: arrival must reach at least this far."""
    return 0.5 * np.asarray(decel_mps2, dtype=float) * time_constant_s**2


def stopping_acceleration(
    remaining_m, speed_mps, decel_mps2, time_constant_s: float = STOPPING_TIME_CONSTANT_S
):
    """Track the braking curve v_c(x) = sqrt(2 b x) to a stop ``remaining_m`` ahead [m/s^2].

    a = -b + (v_c - v) / T_c: on the curve the train decelerates at exactly b and stops at the
    point; faster than the curve it brakes harder, far away the law is large and positive (not
    binding against the following law).
    """
    v_curve = np.sqrt(2.0 * decel_mps2 * np.maximum(remaining_m, 0.0))
    return -decel_mps2 + (v_curve - speed_mps) / time_constant_s


class StationStops:
    """Per follower: its stop points [m along its route] and dwell times [s], in route order.

    A follower has arrived when it is at rest at or beyond ``arrive_from_m`` of its next stop:
    by default within ARRIVED_WITHIN_M of the stop point (the ``sequential`` policy); a
    follower sharing a platform stops behind its predecessor, anywhere with at least half
    the train on the platform. Either way at least within the stopping law's holding band
    (:func:`holding_band_m`): at rest there, the law would hold it for ever. ``update``
    advances the stop state each step and returns the stopping-law cap on the reference
    acceleration (+inf where no stop applies).
    """

    def __init__(
        self,
        points_m: np.ndarray,
        dwell_s: np.ndarray,
        decel_mps2,
        next_stop=None,
        dwell_until=None,
        arrive_from_m: np.ndarray | None = None,
    ):
        n, width = points_m.shape
        self.points_m, self.dwell_s = points_m, dwell_s
        self.decel_mps2 = np.asarray(decel_mps2, dtype=float)
        # (1 cm beyond the band: at its edge the law asks for exactly a = 0.)
        held = points_m - (np.broadcast_to(holding_band_m(self.decel_mps2), (n,))[:, None] + 0.01)
        near = points_m - ARRIVED_WITHIN_M if arrive_from_m is None else arrive_from_m
        self.arrive_from_m = np.minimum(near, held)
        self.next = np.zeros(n, dtype=int) if next_stop is None else np.asarray(next_stop, int)
        self.dwell_until = np.full(n, np.nan) if dwell_until is None else np.asarray(dwell_until)
        self._rows = np.arange(n)
        self._width = width

    def update(self, t_s: float, position_m, speed_mps) -> np.ndarray:
        valid = self.next < self._width
        k = np.minimum(self.next, self._width - 1)
        point = np.where(valid, self.points_m[self._rows, k], np.inf)
        remaining = point - position_m
        dwelling = ~np.isnan(self.dwell_until)
        done = dwelling & (t_s >= self.dwell_until - 1e-9)
        if done.any():
            self.next = self.next + done
            self.dwell_until[done] = np.nan
            return self.update(t_s, position_m, speed_mps)
        arrive_from = np.where(valid, self.arrive_from_m[self._rows, k], np.inf)
        arrive = valid & ~dwelling & (position_m > arrive_from) & (speed_mps < AT_REST_MPS)
        if arrive.any():
            self.dwell_until[arrive] = t_s + self.dwell_s[self._rows, k][arrive]
            dwelling = dwelling | arrive
        cap = np.where(valid, stopping_acceleration(remaining, speed_mps, self.decel_mps2), np.inf)
        # Dwelling: hold at rest (the reference asks for service braking).
        return np.where(dwelling, -self.decel_mps2, cap)
