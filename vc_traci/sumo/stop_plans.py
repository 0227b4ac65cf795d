"""Stop plans: the stations each follower still has to call at, and its dwells.

Under speed mode 0 SUMO's own stops would override ``setSpeed``, so a follower's stops are
taken from SUMO at the hand-over and become the controller's plan; a released train gets the
ones it can still brake for back as SUMO stops.
"""

from __future__ import annotations

import logging
from typing import NamedTuple

import numpy as np

from ..control.stopping import StationStops
from .routes import padded

_log = logging.getLogger(__name__)


# SUMO's "not given" for a stop's until [s].
NO_UNTIL = -1073741824.0
# A train standing with its front up to this far past a platform's end is at it [m].
AT_PLATFORM_M = 1.0
STOP_AT_BUS_STOP = 8  # insertStop flags: the edge argument is a busStop/trainStop id


class PlannedStop(NamedTuple):
    """One call at a station on a train's route: which occurrence of the station (a route
    that passes it twice calls twice), its dwell and SUMO ``until``, its platform [m]."""

    station: str
    dwell_s: float
    until_s: float  # NO_UNTIL: none
    start_m: float  # platform start in the train's route frame
    end_m: float  # platform end (the stop point)


class StopPlans:
    """Each follower's remaining stops and the controller's station stopping state."""

    def __init__(self, vc):
        self.vc = vc
        # Sequential station policy: each follower's own stops (stop point [m], dwell [s]).
        self.stop_plan: dict[str, list[tuple[float, float]]] = {}
        self.stop_ids: dict[str, list[PlannedStop]] = {}  # each follower's calls still ahead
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
        # The calls still ahead, matched again in order on the new route.
        ahead = self.match(
            v,
            [
                (st.station, st.dwell_s, st.until_s)
                for st in self.stop_ids[v]
                if st.end_m > position_m - AT_PLATFORM_M
            ],
            position_m,
        )
        if v in self.vc.fleet.handed_over:
            ahead = self.take_sumo_stops(v, ahead, position_m)
        self.stop_ids[v] = ahead
        self.stop_plan[v] = self.plan(v, ahead)
        self.stop_state.pop(v, None)

    def forget(self, f: str) -> None:
        """``f`` is no follower any more: its dwell rule and stopping state go."""
        self.own_dwell.discard(f)
        self.stop_state.pop(f, None)
        self.vc.holds.forget(f)

    def on_followers(self) -> None:
        """The follower table changed: the stopping state follows it, where one is needed."""
        vc = self.vc
        if vc.control and (vc.scenario.station_policy == "sequential" or self.own_dwell):
            self.rebuild()
        else:
            self.stops = None

    def match(self, vid: str, stops, from_m: float) -> list[PlannedStop]:
        """``stops`` ((station, dwell [s], until [s]) in order, as SUMO lists them) as calls
        on vid's route: each at the first occurrence of its station after the one before,
        from ``from_m`` on (a train standing at a platform is at it). A station not ahead on
        the route is left out."""
        occurrences = self.vc.fleet.route_info[vid]["stations"]
        out, k = [], 0
        for sid, dwell, until in stops:
            i = next(
                (
                    i
                    for i in range(k, len(occurrences))
                    if occurrences[i][0] == sid and occurrences[i][2] > from_m - AT_PLATFORM_M
                ),
                None,
            )
            if i is None:
                continue
            _, a, b = occurrences[i]
            out.append(PlannedStop(sid, float(dwell), float(until), a, b))
            k = i + 1
        return out

    def from_sumo(self, vid: str, from_m: float) -> list[PlannedStop]:
        """vid's SUMO stops at stations (``getStops``) as calls on its route."""
        stops = [
            (st.stoppingPlaceID, st.duration, st.until if st.until >= 0 else NO_UNTIL)
            for st in self.vc.api.vehicle.getStops(vid)
            if st.stoppingPlaceID
        ]
        return self.match(vid, stops, from_m)

    def restore(self, vid: str, calls: list[PlannedStop]) -> None:
        """Give ``calls`` back to SUMO as stops, in order (after any it has): each at its own
        occurrence of the station, with its dwell and until."""
        api = self.vc.api
        k = len(api.vehicle.getStops(vid))
        for st in calls:
            try:
                api.vehicle.insertStop(
                    vid, k, st.station, 0.0, 0, st.dwell_s, STOP_AT_BUS_STOP, NO_UNTIL, st.until_s
                )
                k += 1
            except api.TraCIException as err:
                _log.warning("%s: stop at %s not restored: %s", vid, st.station, err)

    def plan(self, vid: str, stops: list[PlannedStop]) -> list[tuple[float, float, float]]:
        """(stop point, dwell [s], platform start) [m in vid's route frame] of ``stops``."""
        return [(st.end_m, st.dwell_s, st.start_m) for st in stops]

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

    def next_call(self, f: str) -> tuple[int, PlannedStop] | None:
        """(index into its calls, the call) of the next call follower ``f`` makes under its
        own stop plan (``sequential``, or ``own_dwell``), else None."""
        if self.stops is None or f not in self._stop_followers:
            return None
        if self.vc.scenario.station_policy != "sequential" and f not in self.own_dwell:
            return None
        k = int(self.stops.next[self._stop_followers.index(f)])
        calls = self.stop_ids.get(f, [])
        return (k, calls[k]) if k < len(calls) else None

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

    def take_sumo_stops(self, v: str, ahead: list[PlannedStop], position_m: float) -> list:
        """A follower's new route (a rerouter's named route) brings SUMO stops along. SUMO's
        stops override setSpeed, so, as at the hand-over, the controller's plan takes them
        over (in route order) and SUMO's are removed."""
        sumo = self.from_sumo(v, position_m)
        if not sumo:
            return ahead
        have = {(st.station, st.end_m) for st in ahead}
        extra = [st for st in sumo if (st.station, st.end_m) not in have]
        self.remove_sumo_stops(v)
        return sorted(ahead + extra, key=lambda st: st.end_m)
