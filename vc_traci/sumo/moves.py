"""Moves: vehicles put elsewhere by someone else (the user's ``moveTo`` or ``moveToXY``, a
teleport), found because their odometer moved by other than their speed (``Readings``).

A move that brings a follower closer to its predecessor (the follower moved forward, or a
predecessor moved back) would break the RBD spacing (5) at once, with nothing the controller
could do about it: it is undone, the vehicle put back where its own motion had taken it, and
counted in ``undone``. Any other move is kept (a gap that grows keeps the RBD) and counted in
``kept``. Either way the vehicle's route coordinate is anchored again: SUMO's ``moveTo``
changes the odometer by the lane positions only, not by the distance along the route.
"""

from __future__ import annotations

import logging

import numpy as np

_log = logging.getLogger("vc_traci")


class UserMoves:
    """Vehicles moved by someone else: each undone or kept, and its coordinate re-anchored."""

    def __init__(self, vc):
        self.vc = vc
        self.undone = 0  # moves that would have brought a follower closer: undone
        self.kept = 0  # the others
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
                    "undone (it would have closed a convoy's gap)"
                    if target is not None
                    else "kept",
                )
            # The odometer SUMO reports from now on, and the base that keeps the coordinate.
            distance = vehicle.getDistance(v)
            fleet.base[r] = fleet.base_m[v] = s_now - distance
            readings.distance[r], readings.position[r] = distance, s_now
