"""Stop plans: the stations each follower still has to call at, and its dwells.

Under speed mode 0 SUMO's own stops would override ``setSpeed``, so a follower's stops are
taken from SUMO at the hand-over and become the controller's plan; a released train gets the
ones it can still brake for back as SUMO stops.
"""

from __future__ import annotations

import numpy as np

from ..control.stopping import StationStops
from .routes import padded


class StopPlans:
    """Each follower's remaining stops and the controller's station stopping state."""

    def __init__(self, vc):
        self.vc = vc
        # Sequential station policy: each follower's own stops (stop point [m], dwell [s]).
        self.stop_plan: dict[str, list[tuple[float, float]]] = {}
        self.stop_ids: dict[str, list[tuple[str, float]]] = {}  # (station, dwell) still ahead
        self.stops: StationStops | None = None
        self._stop_followers: list[str] = []
        # Followers that keep their own timetabled dwell under the ``convoy`` policy: those
        # coupled dynamically (a static convoy is timetabled as one unit and dwells as one).
        self.own_dwell: set[str] = set()
        self.stop_state: dict[str, tuple[int, float]] = {}

    def on_rerouted(self, v: str, position_m: float) -> None:
        """``v`` has a new route (its route data already follow it): its remaining stops are
        those of the plan still ahead on it, plus the SUMO stops a follower's new route brought
        (``take_sumo_stops``)."""
        if v not in self.stop_ids:
            return
        points = self.stop_points(v)
        ahead = [(sid, d) for sid, d in self.stop_ids[v] if points.get(sid, -1) > position_m]
        if v in self.vc.fleet.handed_over:
            ahead = self.take_sumo_stops(v, ahead, points, position_m)
        self.stop_ids[v] = ahead
        self.stop_plan[v] = self.plan(v, ahead)
        self.stop_state.pop(v, None)

    def forget(self, f: str) -> None:
        """``f`` is no follower any more: its dwell rule and stopping state go."""
        self.own_dwell.discard(f)
        self.stop_state.pop(f, None)

    def on_followers(self) -> None:
        """The follower table changed: the stopping state follows it, where one is needed."""
        vc = self.vc
        if vc.control and (vc.scenario.station_policy == "sequential" or self.own_dwell):
            self.rebuild()
        else:
            self.stops = None

    def stop_points(self, vid: str) -> dict[str, float]:
        """Stop point (platform end) of each station on vid's route [m in its frame]."""
        return {sid: end for sid, _, end in self.vc.fleet.route_info[vid]["stations"]}

    def plan(self, vid: str, stops: list[tuple[str, float]]) -> list[tuple[float, float, float]]:
        """(stop point, dwell [s], platform start) [m in vid's route frame] of ``stops``."""
        at = {sid: (a, b) for sid, a, b in self.vc.fleet.route_info[vid]["stations"]}
        return [(at[sid][1], d, at[sid][0]) for sid, d in stops]

    def dwelling(self, f: str) -> tuple[int, float] | None:
        """(index into its stops, dwell left [s]) of a follower dwelling under the
        controller's stop plan now, else None."""
        if self.stops is None or f not in self._stop_followers:
            return None
        j = self._stop_followers.index(f)
        until = float(self.stops.dwell_until[j])
        if not np.isfinite(until) or int(self.stops.next[j]) >= len(self.stop_ids.get(f, [])):
            return None
        return int(self.stops.next[j]), max(until - self.vc.time_s, 0.0)

    def rebuild(self) -> None:
        if self.stops is not None:
            for j, f in enumerate(self._stop_followers):
                if f in self.vc.fleet.handed_over:  # a released train's plan is SUMO's again
                    self.stop_state[f] = (
                        int(self.stops.next[j]),
                        float(self.stops.dwell_until[j]),
                    )
        sequential = self.vc.scenario.station_policy == "sequential"
        plans = [
            self.stop_plan[f] if sequential or f in self.own_dwell else []
            for f in self.vc.fleet.followers
        ]
        points, dwell, start = padded(plans, (np.inf, 0.0, np.inf))
        state = [self.stop_state.get(f, (0, np.nan)) for f in self.vc.fleet.followers]
        # Sharing a platform: at rest with at least half the train on it (SUMO's rule).
        half = 0.5 * self.vc.fleet.follower_params.length_m[:, None]
        self.stops = StationStops(
            points,
            dwell,
            self.vc.fleet.follower_params.service_brake,
            [s[0] for s in state],
            [s[1] for s in state],
            arrive_from_m=None if sequential else np.minimum(start + half, points) - 1e-9,
        )
        self._stop_followers = list(self.vc.fleet.followers)

    def remove_sumo_stops(self, vid: str) -> None:
        """SUMO's stops override setSpeed: a follower's stops are the controller's."""
        while self.vc.api.vehicle.getStops(vid):
            self.vc.api.vehicle.replaceStop(vid, 0, "")

    def take_sumo_stops(self, v: str, ahead: list, points: dict, position_m: float) -> list:
        """A follower's new route (a rerouter's named route) brings SUMO stops along. SUMO's
        stops override setSpeed, so, as at the hand-over, the controller's plan takes them
        over (in route order) and SUMO's are removed."""
        api = self.vc.api
        sumo_stops = api.vehicle.getStops(v)
        if not sumo_stops:
            return ahead
        have = {sid for sid, _ in ahead}
        extra = [
            (st.stoppingPlaceID, st.duration)
            for st in sumo_stops
            if st.stoppingPlaceID in points
            and st.stoppingPlaceID not in have
            and points[st.stoppingPlaceID] > position_m
        ]
        self.remove_sumo_stops(v)
        return sorted(ahead + extra, key=lambda stop: points[stop[0]])
