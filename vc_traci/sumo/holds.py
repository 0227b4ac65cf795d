"""A convoy's leader holds at a platform until its trains have come and made their calls.

Under ``station_policy = "convoy"`` a static convoy dwells as one: its followers stop behind
their leader and leave with it. The leader (SUMO drives it) holds at its stop, its SUMO stop
extended, in two cases:

- *A follower late for the shared dwell.* Each follower dwelling as one with its leader
  dwells at least ``MIN_DWELL_SHARE`` of its own timetabled dwell from its own arrival: one
  still running in when its leader's own dwell ends (short dwells, long convoys: on a line
  with 5 s dwells the third train of each convoy ran through 36 of 120 platforms), or come
  just before, is waited for. One that stands short of the platform (the train ahead of it
  stands, its gap opened for a release, say) is not: waiting would not bring it.
- *A convoy formed again after a* ``coupling.turnback = "train"`` *turnback.* Each train turns
  back on its own, so the convoy forms again (``coupling``) at whatever gap the turnback
  left: one turnback headway a train, often 300-500 m. A follower formed again keeps its own
  calls (its own dwell from its own arrival) until it has *closed up*: its leader, standing
  at a platform that the follower (or a train of the convoy still to couple again) calls at
  within its next two calls, holds there until that train has come and made its own dwell.
  From then on the follower dwells as one with its convoy. Never on the track the leader
  reverses on: the others must come onto it after it.

A train formed again that stands still for ``STUCK_S`` without dwelling (held at a signal,
say) is not waited for any longer, and a leader holds at most ``HOLD_MAX_S`` beyond its own
dwell at a stop (both logged): a leader never holds for good. (A follower formed again that
was not waited for keeps its own calls: it makes them, and closes up later.)
"""

from __future__ import annotations

import logging

import numpy as np

from .stop_plans import AT_PLATFORM_M

_log = logging.getLogger(__name__)
HOLD_S = 1e6  # a held leader's stop [s]: ended by the listener (below turnback.WAIT_S / 2)
STUCK_S = 60.0  # a follower at rest this long, not dwelling, is not waited for [s]
HOLD_MAX_S = 600.0  # a leader holds at most this long beyond its own dwell at a stop [s]
MIN_DWELL_SHARE = 0.5  # a follower dwelling as one dwells at least this share of its own
AT_REST_MPS = 0.1


class ConvoyHolds:
    """Leaders holding at platforms for their trains; followers formed again that have not
    closed up."""

    def __init__(self, vc):
        self.vc = vc
        self.forming: set[str] = set()  # followers formed again, not closed up yet
        # Leaders holding at a station: leader -> (station, when its own dwell ends [s]).
        self.held: dict[str, tuple[str, float]] = {}
        self._closing: dict[str, int] = {}  # follower -> index of the call it closes up at
        self._still_since: dict[str, float] = {}
        self._gave_up: set[str] = set()  # leaders that held HOLD_MAX_S at their stop
        self._standing: dict[str, tuple[str | None, float]] = {}  # leader -> (station, own end)
        self._heads_for: list | None = None  # the follower table the heads are of
        self._head_cols = np.zeros(0, dtype=bool)
        self.closed_up = 0  # followers that closed up at a station
        self.hold_s = 0.0  # leaders' time held beyond their own dwells [s]

    def add(self, f: str) -> None:
        """``f`` coupled again behind its own predecessor after a turnback."""
        self.forming.add(f)
        self.vc.plans.own_dwell.add(f)

    def forget(self, f: str) -> None:
        """``f`` is no follower any more (released, gone)."""
        self.forming.discard(f)
        self._closing.pop(f, None)
        self._still_since.pop(f, None)

    def update(self) -> None:
        """Each step, before the control step: which leaders hold, and who closed up."""
        vc = self.vc
        shared = vc.control and vc.scenario.station_policy == "convoy" and vc.fleet.followers
        if not (shared or self.forming or self.held or vc.coupling.reform):
            return
        api, fleet, plans = vc.api, vc.fleet, vc.plans
        due: dict[str, str] = {}  # leader -> the station it holds at
        at_station: dict[str, str | None] = {}  # leader -> the station it stands at
        if shared:
            self._late_followers(due)
        closed = []
        # The convoy's trains still to come: followers formed again (their own calls from the
        # controller's plan), and those still to couple again (SUMO drives them).
        members = []
        for f in sorted(self.forming):
            if f not in fleet.handed_over or f not in fleet.row_of:
                self.forget(f)
                continue
            call = plans.next_call(f)
            k = self._closing.get(f)
            if k is not None and (call is None or call[0] > k):
                closed.append(f)  # its dwell made where its leader held for it
            elif call is not None:
                calls = [st.station for st in plans.stop_ids[f][call[0] : call[0] + 2]]
                members.append((f, calls, call[0]))
        for x in sorted(vc.coupling.reform):
            if x in fleet.row_of and x not in fleet.handed_over:
                members.append((x, [st.stoppingPlaceID for st in api.vehicle.getStops(x, 2)], None))
        for v, calls, k in members:
            head = self._head(v)
            if head is None:
                continue
            if head not in at_station:
                stops = api.vehicle.getStops(head, 1) if api.vehicle.isStopped(head) else ()
                at_station[head] = stops[0].stoppingPlaceID if stops else None
                # Never on the track it reverses on (a terminal platform): the others must
                # come onto it after it, one at a time.
                if api.vehicle.getRouteIndex(head) in fleet.route_info[head]["reversal_index"]:
                    at_station[head] = None
            station = at_station[head]
            # (At most one call of its own before: a leader holds one station ahead of it.)
            if not station or station not in calls or self._stuck(v):
                continue
            due[head] = station
            if k is not None and calls[0] == station and plans.dwelling(v) is not None:
                self._closing[v] = k
        for f in closed:
            self.forget(f)
            plans.own_dwell.discard(f)
            self.closed_up += 1
        if closed:
            plans.on_followers()
        for head in [h for h in self._gave_up if h not in due]:
            self._gave_up.discard(head)  # (it has left, or nobody is due any more)
        for head, station in list(due.items()):
            if head in self._gave_up:
                del due[head]
            elif head in self.held and vc.time_s - self.held[head][1] > HOLD_MAX_S:
                _log.warning(
                    "%s has held at %s for %.0f s beyond its own dwell for its convoy's "
                    "trains: it leaves without them (t = %.1f s)",
                    head, station, HOLD_MAX_S, vc.time_s,
                )  # fmt: skip
                self._gave_up.add(head)
                del due[head]
        for head, station in due.items():
            if head not in self.held:
                left_s = api.vehicle.getStops(head, 1)[0].duration
                self.held[head] = (station, vc.time_s + max(left_s, 0.0))
                self._set_stop_left(head, HOLD_S)
        for head in [h for h in self.held if h not in due]:
            station, own_end_s = self.held.pop(head)
            self.hold_s += max(vc.time_s - own_end_s, 0.0)
            if head in fleet.row_of and api.vehicle.isStopped(head):
                self._set_stop_left(head, max(own_end_s - vc.time_s, 0.0))

    def _late_followers(self, due: dict[str, str]) -> None:
        """Leaders whose own dwell ends now or has ended, with a follower dwelling as one with
        them not yet at rest on the platform, or come late and its own dwell not made."""
        vc, api, fleet = self.vc, self.vc.api, self.vc.fleet
        if self._heads_for is not fleet.followers:  # the convoys' leaders: SUMO drives them
            self._heads_for = fleet.followers
            self._head_cols = np.array(
                [fleet.predecessor_of.get(f) not in fleet.handed_over for f in fleet.followers],
                dtype=bool,
            )
        rows = fleet.p_rows[self._head_cols] if len(self._head_cols) else fleet.p_rows[:0]
        rows = rows[rows >= 0]  # (-1: not on the network)
        at_rest = [fleet.ids[i] for i in sorted(set(rows[vc.readings.speed[rows] < AT_REST_MPS]))]
        for head in self._standing.keys() - set(at_rest):
            del self._standing[head]  # it left
        for head in at_rest:
            if head not in self._standing or self._standing[head][0] is None:
                stops = api.vehicle.getStops(head, 1) if api.vehicle.isStopped(head) else ()
                self._standing[head] = (
                    (stops[0].stoppingPlaceID or None, vc.time_s + max(stops[0].duration, 0.0))
                    if stops
                    else (None, np.inf)
                )
            station, own_end_s = self._standing[head]
            # Looked at when its own dwell ends (by the next step), and while it holds.
            ends = vc.time_s + vc.dt_s >= own_end_s - 1e-6
            if station is None or not (ends or head in self.held):
                continue
            leaves_s = max(
                [own_end_s] + [self._leaves_after(f, station) for f in self._chain(head)]
            )
            if vc.time_s + vc.dt_s < leaves_s - 1e-6:  # a follower not ready: it holds
                due[head] = station

    def _chain(self, head: str):
        """The followers coupled behind ``head``, in order, that dwell as one with it."""
        fleet, v = self.vc.fleet, head
        while (f := fleet.follower_of.get(v)) is not None and fleet.predecessor_of.get(f) == v:
            if f not in fleet.handed_over or f not in fleet.row_of:
                return
            if f not in self.vc.plans.own_dwell:
                yield f
            v = f

    def _leaves_after(self, f: str, station: str) -> float:
        """The earliest time [s] f's leader, standing at ``station``, may leave for f: inf
        while f still comes to the platform; once f is at rest on it, MIN_DWELL_SHARE of
        f's own dwell after it came; -inf for a follower that calls there not, or stands
        short of the platform (the train ahead of it stands: waiting would not bring it)."""
        vc, fleet = self.vc, self.vc.fleet
        i = fleet.row_of[f]
        pos, speed = float(vc.readings.position[i]), float(vc.readings.speed[i])
        call = next(
            (
                st
                for st in vc.plans.stop_ids.get(f, [])
                if st.station == station and st.end_m > pos - AT_PLATFORM_M
            ),
            None,
        )
        if call is None:
            return -np.inf  # no call of its own here
        # At the platform: at rest with its front on it, as the stations table counts a stop.
        on = pos >= call.start_m - AT_PLATFORM_M
        if speed >= AT_REST_MPS:
            return np.inf if not on or pos < call.end_m else -np.inf  # still coming
        if not on:
            return -np.inf
        # (SUMO's waiting time: how long it has been below 0.1 m/s, i.e. at rest here; a
        # follower that just closed up has dwelt its own full dwell by it.)
        came_s = vc.time_s - vc.api.vehicle.getWaitingTime(f)
        return came_s + MIN_DWELL_SHARE * call.dwell_s

    def _head(self, v: str) -> str | None:
        """The leader of v's convoy (SUMO drives it), through the trains still to couple
        again behind their own predecessors."""
        fleet, reform, seen = self.vc.fleet, self.vc.coupling.reform, {v}
        while True:
            if v in fleet.handed_over:
                v = fleet.predecessor_of.get(v)
            elif v in reform:
                v = reform[v]
            else:
                return v
            if v is None or v in seen or v not in fleet.row_of:
                return None
            seen.add(v)

    def _stuck(self, f: str) -> bool:
        """Has f stood still for STUCK_S without dwelling? (Then it is not waited for.)"""
        vc = self.vc
        i = vc.fleet.row_of[f]
        dwelling = (
            vc.plans.dwelling(f) is not None
            if f in vc.fleet.handed_over
            else vc.api.vehicle.isStopped(f)
        )
        if float(vc.readings.speed[i]) >= AT_REST_MPS or dwelling:
            self._still_since.pop(f, None)
            return False
        since = self._still_since.setdefault(f, vc.time_s)
        if vc.time_s - since < STUCK_S:
            return False
        if vc.time_s - since < STUCK_S + vc.dt_s:
            _log.warning(
                "%s has stood still for %.0f s short of its call: its leader does not wait for "
                "it any longer (t = %.1f s)",
                f,
                STUCK_S,
                vc.time_s,
            )
        return True

    def _set_stop_left(self, v: str, left_s: float) -> None:
        """What is left of v's current stop [s] (SUMO counts a stop's duration down)."""
        api = self.vc.api
        try:
            api.vehicle.setStopParameter(v, 0, "duration", f"{left_s:.3f}")
        except api.TraCIException as err:
            _log.warning("%s: its stop not changed: %s", v, err)
