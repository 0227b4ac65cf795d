"""Convoy turnbacks (``coupling.turnback = "convoy"``): a static convoy enters the track its
route reverses on (a pocket, a terminal platform) as one, stands there, reverses, and leaves
as one in reversed order, the last train in leading.

SUMO reverses a train as soon as it stands (below 0.1 m/s) wholly on that track, and it keeps
the trains of one lane in the order they came onto it: trains that reverse on one track in the
order they arrived end up in SUMO's lane in the wrong order (each then sees the other as its
leader at a negative gap; measured in SUMO 1.28: false collisions, then a deadlock). So they
reverse last-in first:

1. The leader (SUMO drives it) is given a stop ``POCKET_END_M`` short of the track's end, to
   be ended by the listener, so that the whole convoy fits behind it (``vc_traci.config``
   checks that it does). A stop of its own on that track (a terminal platform: a platform
   turnback) comes first: SUMO makes its dwell there, then it runs on to the waiting stop.
2. Each follower with a follower of its own still to come closes up behind its predecessor
   under the controller. Where it is about to stand (below ``BLOCK_BELOW_MPS``) it is released
   to SUMO with a stop d0 + ``BLOCK_MARGIN_M`` short of its predecessor's rear, to be ended by
   the listener: it *waits*.
3. The last train in stands and SUMO reverses it: it is released and leads out. The train it
   stood behind has its stop ended, SUMO reverses it, and it couples behind the one that
   reversed before it; and so on to the leader. Until the leader stands at its waiting stop
   (its dwell at a terminal platform made) the last train in waits too: the convoy dwells
   as one, and no train's stop is ended before the leader's dwell is over.

A waiting train whose follower will not come (released, removed) leads out the same way. Every
step is logged in ``coupling_events``.
"""

from __future__ import annotations

import logging

from ..config import POCKET_END_M

_log = logging.getLogger(__name__)
WAIT_S = 1e7  # a waiting train's stop [s]: ended by the listener, not by its duration
BLOCK_BELOW_MPS = 0.5  # a follower about to stand (SUMO reverses it below 0.1 m/s) waits
BLOCK_MARGIN_M = 0.5  # ... at a stop d0 + this short of its predecessor's rear [m]
WAIT_REASON = "turned back: waits for its convoy"  # couplings table reasons
LEAD_REASON = "turned back last: leads its convoy out"
REFORM_REASON = "convoy turned back as one"


def _is_waiting(stop) -> bool:
    """Is this SUMO stop (``getStops``) a waiting stop of ours? (SUMO reports a current
    stop's duration as what is left of it.)"""
    return stop.duration >= 0.5 * WAIT_S


class ConvoyTurnbacks:
    """Pocket stops, waiting trains, and convoys formed again in reversed order."""

    def __init__(self, vc):
        self.vc = vc
        self.active = vc.control and vc.scenario.coupling.turnback == "convoy"
        self.reversed_now: list[str] = []  # trains SUMO reversed this step (``UserMoves``)
        # Waiting trains (stopped on the track they reverse on): train -> the train it stood
        # behind there (None: it led in).
        self.stood_behind: dict[str, str | None] = {}
        self.edge_of: dict[str, str] = {}  # waiting train -> the track
        # Trains whose stop was ended, to reverse next: train -> the train to couple behind
        # once reversed (None: it leads out).
        self.resumed: dict[str, str | None] = {}
        self._stop_for: dict[str, int] = {}  # leader -> route index its pocket stop is for
        self.last_in: set[str] = set()  # last trains in, waiting for their leader's dwell
        self.convoys_turned = 0  # convoys that turned back as one
        self._next_check = 0.0

    def update(self) -> None:
        """After the step's read: the step's reversals, followers about to stand, waiting
        trains whose follower will not come, and the leaders' pocket stops (every
        ``check_every_s``)."""
        if not self.active:
            return
        if self.reversed_now:
            for v in self.reversed_now:
                if v in self.vc.fleet.row_of:
                    self._on_reversal(v)
            self.reversed_now.clear()
        if self.stood_behind:
            self._block_followers()
            self._check_waiting()
        if self.vc.time_s + 1e-9 >= self._next_check:
            self._next_check = self.vc.time_s + self.vc.scenario.coupling.check_every_s
            self._plan_pocket_stops()

    def reverses_at(self, f: str, p: str, r: int) -> bool:
        """Does follower ``f``'s route make the reversal at index ``r`` of ``p``'s route (the
        same track, the same twin), not yet made?"""
        fleet = self.vc.fleet
        fi, pe = fleet.route_info.get(f), fleet.route_info[p]["edges"]
        if not fi:
            return False
        k = self.vc.api.vehicle.getRouteIndex(f)
        return any(
            fi["edges"][q] == pe[r] and fi["edges"][q + 1] == pe[r + 1]
            for q in fi["reversal_index"]
            if q >= k
        )

    def _next_reversal(self, v: str) -> int | None:
        """Route index of the next track ``v`` reverses on (it may be on it now)."""
        info = self.vc.fleet.route_info[v]
        index = self.vc.api.vehicle.getRouteIndex(v)
        return next((r for r in info["reversal_index"] if r >= index), None)

    def _coupled_to(self, v: str) -> str | None:
        """v's follower, if it is coupled to v now."""
        fleet = self.vc.fleet
        f = fleet.follower_of.get(v)
        if f is None or f not in fleet.handed_over or fleet.predecessor_of.get(f) != v:
            return None
        return f

    def _coupled_behind(self, v: str) -> str | None:
        """v's follower, if it is coupled to v now and reverses where v does next."""
        f = self._coupled_to(v)
        if f is None:
            return None
        r = self._next_reversal(v)
        return f if r is not None and self.reverses_at(f, v, r) else None

    def _on_reversal(self, v: str) -> None:
        """SUMO reversed ``v``: a waiting train whose stop was ended couples behind the one
        that reversed before it (and ends the stop of the one it stood behind); the last
        train in is released to lead out."""
        fleet, coupling = self.vc.fleet, self.vc.coupling
        if v in self.resumed:
            ahead = self.resumed.pop(v)
            i = fleet.row_of[v]
            if ahead is not None and ahead in fleet.row_of:
                fleet.predecessor_of[v] = ahead
                pos = float(self.vc.readings.position[i])
                coupling.hand_over(v, pos)
                coupling.log("coupling", v, ahead, self.vc.readings.road(i), pos, REFORM_REASON)
                fleet.rebuild()
            behind = self.stood_behind.pop(v, None)
            self.edge_of.pop(v, None)
            if behind is not None:
                self._resume(behind, v)
            else:
                self.convoys_turned += 1
        elif v in fleet.handed_over:
            p = fleet.predecessor_of.get(v)
            if p in self.stood_behind and p not in self.resumed:
                coupling.release(v, LEAD_REASON)  # the last in: it leads out
                self._resume(p, v)
            else:  # its predecessor did not wait for it (it turned back on its own)
                coupling.release(v, "reversed behind a train not waiting for it")

    def _resume(self, v: str, ahead: str | None) -> None:
        """End waiting train v's stop: SUMO reverses it, and it couples behind ``ahead``."""
        api = self.vc.api
        self.resumed[v] = ahead
        try:
            if api.vehicle.isStopped(v):
                api.vehicle.resume(v)
            else:  # not at its stop yet: it reverses where it stands
                api.vehicle.replaceStop(v, 0, "")
        except api.TraCIException as err:
            _log.warning("%s: its stop on %s not ended: %s", v, self.edge_of.get(v), err)

    def _block_followers(self) -> None:
        """A follower about to stand on the track its convoy reverses on, with a follower of
        its own still to come (or its leader's dwell there not over): it waits (released to
        SUMO, at a stop d0 + BLOCK_MARGIN_M behind the train ahead of it)."""
        fleet, api, readings = self.vc.fleet, self.vc.api, self.vc.readings
        d0 = self.vc.scenario.controller.d0_m
        # Down each chain from its leader's pocket stop (a worklist), past the followers
        # still running in: one held back (a late T2T link) may stand before the train ahead
        # of it does, and SUMO reverses any train that stands wholly on that track.
        todo = [(p, self.edge_of[p]) for p in self.stood_behind if p not in self.resumed]
        seen: set[str] = set()
        waited_for = set(self.stood_behind.values())
        while todo:
            p, edge = todo.pop()
            f = self._coupled_to(p)
            if f is None or f in seen or p not in fleet.row_of or f not in fleet.row_of:
                continue
            seen.add(f)
            i = fleet.row_of[f]
            length = fleet.train_of[f].length_m
            pos = readings.lane_pos(i)
            if (
                readings.road(i) != edge
                or float(readings.speed[i]) >= BLOCK_BELOW_MPS
                or pos < length  # not wholly on it yet
            ):
                todo.append((f, edge))  # (its own follower may stand first)
                continue
            last = self._coupled_behind(f) is None and f not in waited_for
            if last and self._leader_waits(p):
                continue  # the last in, the leader's dwell made: SUMO reverses it
            # (The last in, its leader still dwelling at a terminal platform or a train ahead
            # of it still running in: it waits too.)
            # Closed up to d0 + BLOCK_MARGIN_M behind a predecessor that stands (SUMO drives
            # the last metres to the stop): the convoy stands packed, as the load check has it.
            p_rear = readings.lane_pos(fleet.row_of[p]) - fleet.train_of_id(p).length_m
            at = max(p_rear - d0 - BLOCK_MARGIN_M, pos + 0.01)
            self.vc.coupling.release(f, LEAD_REASON if last else WAIT_REASON)
            try:
                api.vehicle.insertStop(f, 0, edge, at, 0, WAIT_S)
            except api.TraCIException as err:
                _log.warning("%s: cannot wait on %s: %s", f, edge, err)
            self._drop_own_stops_on(f, edge)
            self.stood_behind[f], self.edge_of[f] = p, edge
            waited_for.add(p)
            if last:
                self.last_in.add(f)
            else:
                todo.append((f, edge))

    def _drop_own_stops_on(self, v: str, edge: str) -> None:
        """A train that waits on the track it reverses on dwells there as its convoy does: its
        own calls there (a terminal platform, given back at its release) go, or SUMO would
        run it on to them instead of reversing it once its waiting stop is ended."""
        api = self.vc.api
        stops = api.vehicle.getStops(v)
        for k in range(len(stops) - 1, 0, -1):
            if stops[k].lane.rpartition("_")[0] == edge and not _is_waiting(stops[k]):
                try:
                    api.vehicle.replaceStop(v, k, "")
                except api.TraCIException as err:
                    _log.warning("%s: its stop on %s not dropped: %s", v, edge, err)

    def _leader_waits(self, v: str) -> bool:
        """Do ``v`` and every train ahead of it on the track stand there waiting, and their
        leader at its waiting stop, its own stops on the track made (a terminal platform's
        dwell)? A train gone counts as waiting."""
        api, row_of = self.vc.api, self.vc.fleet.row_of
        head, seen = v, {v}
        while True:
            if head not in row_of:
                return True
            if head not in self.stood_behind or not api.vehicle.isStopped(head):
                return False  # still running in
            ahead = self.stood_behind[head]
            if ahead is None:
                break
            if ahead in seen:
                return False
            seen.add(ahead)
            head = ahead
        stops = api.vehicle.getStops(head, 1)
        return bool(stops) and _is_waiting(stops[0])

    def _check_waiting(self) -> None:
        """A waiting train whose follower will not come (released, removed) leads out what
        has come so far; one removed is forgotten."""
        fleet = self.vc.fleet
        for v in [v for v in self.stood_behind if v not in fleet.row_of]:
            del self.stood_behind[v]
            self.resumed.pop(v, None)
            self.last_in.discard(v)
        behind_some = set(self.stood_behind.values())
        for v in list(self.stood_behind):
            if v in behind_some or v in self.resumed or not self.vc.api.vehicle.isStopped(v):
                continue
            if v in self.last_in:
                if self._leader_waits(v):  # the convoy's dwell is over: the turnback begins
                    self.last_in.discard(v)
                    self._resume(v, None)
                continue
            if self._coupled_to(v) is None:
                if self._others_coming_in(v):
                    continue  # a train still running in behind it: it reverses first
                _log.warning(
                    "%s waits on %s for a follower that is not coming: it leads its convoy out "
                    "at t = %.1f s",
                    v,
                    self.edge_of.get(v),
                    self.vc.time_s,
                )
                self._resume(v, None)

    def _others_coming_in(self, v: str) -> bool:
        """Is a train other than those waiting on the track with ``v`` on it unreversed (one
        that was to come in behind it: SUMO reverses it once it stands, then v may go)?"""
        edge = self.edge_of.get(v)
        on = self.vc.api.lane.getLastStepVehicleIDs(f"{edge}_0") if edge else ()
        return any(u not in self.stood_behind for u in on)

    def _plan_pocket_stops(self) -> None:
        """Each convoy leader SUMO drives, with a coupled follower that reverses where it does
        and no stop of its own left before that track: a stop POCKET_END_M short of its end
        (it waits there)."""
        fleet, api = self.vc.fleet, self.vc.api
        for f in list(fleet.followers):
            p = fleet.predecessor_of.get(f)
            if p is None or p in fleet.handed_over or p in self.stood_behind:
                continue
            if p not in fleet.row_of:
                continue
            r = self._next_reversal(p)
            if r is None or self._stop_for.get(p) == r or not self.reverses_at(f, p, r):
                continue
            info, index = fleet.route_info[p], api.vehicle.getRouteIndex(p)
            stops = api.vehicle.getStops(p)
            if stops:
                first = stops[0].lane.rpartition("_")[0]
                k = next(
                    (k for k in range(index, len(info["edges"])) if info["edges"][k] == first),
                    None,
                )
                if k is not None and k < r:
                    continue  # a stop of its own first
            edge = info["edges"][r]
            # Its own stops on the track (a terminal platform) first: the wait comes after.
            own = 0
            while own < len(stops) and stops[own].lane.rpartition("_")[0] == edge:
                own += 1
            at = api.lane.getLength(f"{edge}_0") - POCKET_END_M
            at = max([at] + [stops[k].endPos for k in range(own)])
            self._stop_for[p] = r
            try:
                api.vehicle.insertStop(p, own, edge, at, 0, WAIT_S)
            except api.TraCIException as err:
                _log.warning("%s: no stop at the end of %s for its convoy: %s", p, edge, err)
                continue
            self.stood_behind[p], self.edge_of[p] = None, edge
