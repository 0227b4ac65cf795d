"""Moves: vehicles put elsewhere by someone else (the user's ``moveTo`` or ``moveToXY``, a
teleport), found because their odometer moved by other than their speed (``Readings``).

A move that brings a follower closer to its predecessor (the follower moved forward, or a
predecessor moved back) would break the RBD spacing (5) at once, with nothing the controller
could do about it: it is undone, the vehicle put back where its own motion had taken it, and
counted in ``undone``. Any other move is kept (a gap that grows keeps the RBD) and counted in
``kept``. Either way the vehicle's route coordinate is anchored again: SUMO's ``moveTo``
changes the odometer by the lane positions only, not by the distance along the route.

A train that SUMO reverses (its route goes on along the bidi twin of its edge: a turnback in
a pocket or at a terminal platform) jumps along its route as its front and rear swap
(``RouteGeometry.route``): that is no move by anyone. It is counted in ``reversals`` and
kept in ``reversal_events`` (time, train, the edge it reversed on): the turnback's passes,
rated as a station's are. Looked for with and without VC.
"""

from __future__ import annotations

import logging

import numpy as np

_log = logging.getLogger("vc_traci")
# turnbacks table: one row per reversal (time [s], train, the edge it reversed on).
TURNBACK_COLUMNS = ["time", "train", "turnback"]


class UserMoves:
    """Vehicles moved by someone else: each undone or kept, and its coordinate re-anchored."""

    def __init__(self, vc):
        self.vc = vc
        self.undone = 0  # moves that would have brought a follower closer: undone
        self.kept = 0  # the others
        self.reversals = 0  # trains SUMO reversed (no move)
        self.reversal_events: list[tuple[float, str, str]] = []  # (time [s], train, edge)
        self._reported: set[str] = set()

    def on_moved(self, rows: np.ndarray, distance_before: np.ndarray) -> None:
        """``rows`` moved by other than their speed since the odometers ``distance_before``."""
        vc, fleet, readings = self.vc, self.vc.fleet, self.vc.readings
        vehicle = vc.api.vehicle
        for r in rows.tolist():
            if not (np.isfinite(distance_before[r]) and np.isfinite(readings.distance[r])):
                continue  # into or out of transit: no position to compare
            v = fleet.ids[r]
            info = fleet.route_info[v]
            # Where its own motion had taken it, and where it is.
            expected = float(fleet.base[r] + distance_before[r] + readings.speed[r] * vc.dt_s)
            index = vehicle.getRouteIndex(v)
            s_now = vc.geometry.coordinate(
                info, index, vehicle.getLaneID(v), vehicle.getLanePosition(v)
            )
            starts = info["index_start"]
            was = expected - readings.speed[r] * vc.dt_s  # where it was a step ago
            if index - 1 in info["reversal_index"] and starts[index - 1] <= was <= starts[index]:
                # On the reversing edge a step ago, on its twin now: SUMO reversed it.
                self.reversals += 1
                self.reversal_events.append((vc.time_s, v, info["edges"][index - 1]))
                vc.paths.offsets_dirty = True  # its follower's release point is looked at again
                if v in fleet.handed_over:  # SUMO drops a speed command when it reverses a train
                    vc.resend([v])
                if vc.turnbacks.active:
                    vc.turnbacks.reversed_now.append(v)
            else:
                s_now = self._undo_or_keep(v, info, expected, s_now)
            # The odometer SUMO reports from now on, and the base that keeps the coordinate.
            distance = vehicle.getDistance(v)
            fleet.base[r] = fleet.base_m[v] = s_now - distance
            readings.distance[r], readings.position[r] = distance, s_now

    def _undo_or_keep(self, v: str, info: dict, expected: float, s_now: float) -> float:
        """Undo a move of ``v`` from ``expected`` to ``s_now`` [m] that brings a
        follower closer to its predecessor, keep any other; returns where it is now [m]."""
        vc, fleet, vehicle = self.vc, self.vc.fleet, self.vc.api.vehicle
        shift = s_now - expected
        follower = fleet.follower_of.get(v)
        closer = (shift > 0.0 and v in fleet.handed_over) or (
            shift < 0.0 and follower in fleet.handed_over
        )
        target = vc.geometry.lane_at(info, expected) if closer else None
        if target is not None:
            vehicle.moveTo(v, *target)
            s_now = expected
            self.undone += 1
        else:
            self.kept += 1
        if v not in self._reported:
            self._reported.add(v)
            _log.warning(
                "%s was moved by someone else at t = %.1f s (%+.1f m along its route): %s",
                v,
                vc.time_s,
                shift,
                "undone (it would have closed a convoy's gap)" if target is not None else "kept",
            )
        return s_now
