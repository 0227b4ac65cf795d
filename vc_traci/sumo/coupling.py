"""Coupling: which train follows which. Static convoys are handed to the controller when
their followers depart; dynamic coupling hands a SUMO-driven train over when it meets a train
ahead on a common path; a follower is released (decoupled) before the paths diverge, when its
predecessor leaves elsewhere or is no longer ahead. Every event goes to ``coupling_events``.
"""

from __future__ import annotations

import logging

import numpy as np

from ..control import spacing
from ..errors import ConfigError
from .rail_rules import (
    SPEED_MODE_COMMANDED,
    SPEED_MODE_SUMO,
    release_distance_m,
)
from .stop_plans import NO_UNTIL

_log = logging.getLogger(__name__)
# couplings table: one row per coupling or decoupling (time [s], position along the follower's
# route [m] in the frame of its route at that time).
COUPLING_COLUMNS = ["time", "event", "follower", "predecessor", "edge", "position", "reason"]
COUPLING_MARGIN_M = 1.0  # a train couples only when its gap exceeds the RBD (5) by this
ENTRY_TOLERANCE_M = 1e-6  # rounding of departPos sums (fronts d0 apart)
TURNBACK_RELEASE = "predecessor turns back ahead"  # couplings table reasons
TURNBACK_REFORM = "convoy formed again after the turnback"
REFORM_RANGE_M = 1e5  # how far ahead a parted static convoy's follower looks for its train


class Coupling:
    """Hand-over, dynamic coupling and release decisions, and their events."""

    def __init__(self, vc):
        self.vc = vc
        # Couplings and decouplings: (time [s], event, follower, predecessor, edge, position [m]).
        self.coupling_events: list[tuple] = []
        self.to_release: set[str] = set()  # followers whose predecessor left elsewhere
        self.dynamic = vc.control and vc.scenario.coupling.mode == "dynamic"
        # Static convoys parted at a turnback: follower -> its predecessor, until they couple
        # again behind it (``couple_trains``) or it leaves.
        self.reform: dict[str, str] = {}
        self._next_coupling_check = 0.0

    def look_for_couplings(self) -> None:
        """Dynamic coupling, every ``check_every_s``."""
        vc = self.vc
        if (self.dynamic or self.reform) and vc.time_s + 1e-9 >= self._next_coupling_check:
            self._next_coupling_check = vc.time_s + vc.scenario.coupling.check_every_s
            self.couple_trains()

    def log(self, event: str, follower: str, predecessor, edge: str, position_m, reason: str):
        """One row of the couplings table, at this step's time."""
        self.coupling_events.append(
            (self.vc.time_s, event, follower, predecessor, edge, position_m, reason)
        )

    def release_left_elsewhere(self) -> None:
        """Release the followers whose predecessor left the network short of their route's
        end (their route goes on: SUMO drives them from here)."""
        if self.to_release:
            for f in sorted(self.to_release & self.vc.fleet.handed_over):
                self.release(f, "predecessor left the network elsewhere")
            self.to_release.clear()

    def couple_trains(self) -> None:
        """Dynamic coupling: a SUMO-driven train couples to the train ahead of it when that
        train is within T2T range on its path, their paths coincide for ``min_common_m``
        ahead (or to where one of them leaves), they serve the same stations on that stretch,
        and the RBD (5) already holds with a margin, so that handing it from SUMO's authority
        to the RBD barrier changes nothing at once. Logged in ``coupling_events``."""
        api, cp = self.vc.api, self.vc.scenario.coupling
        d0 = self.vc.scenario.controller.d0_m
        coupled = False
        # A convoy is a chain: a train has at most one follower. (Two followers of one train
        # would each count the other outside their convoy only if SUMO reports it as a rival
        # at the merge, which it does not for trains it does not drive.)
        taken = set(self.vc.fleet.predecessor_of.values())
        # A static convoy parted at a turnback forms again with the trains it had: each
        # follower behind its own predecessor, at whatever gap (its T2T link is configured,
        # not found by range), once that is the train directly ahead of it.
        for x in [x for x, p in self.reform.items() if p not in self.vc.fleet.row_of]:
            del self.reform[x]  # its predecessor left: it runs on under SUMO
        candidates = list(self.vc.fleet.ids) if self.dynamic else list(self.reform)
        for x in candidates:
            if x in self.vc.fleet.handed_over or x in self.vc.fleet.predecessor_of:
                continue
            i = self.vc.fleet.row_of.get(x)
            if i is None or not np.isfinite(self.vc.readings.position[i]):
                continue
            if api.vehicle.isStopped(x):
                continue
            lead = api.vehicle.getLeader(x, cp.range_m if self.dynamic else REFORM_RANGE_M)
            if not lead or lead[0] not in self.vc.fleet.row_of or lead[0] in taken:
                continue
            if not self.dynamic and lead[0] != self.reform[x]:
                continue
            if x in self.convoy_of(lead[0]):
                continue
            y = lead[0]
            j = self.vc.fleet.row_of[y]
            fx, fy = self.vc.fleet.train_of[x], self.vc.fleet.train_of[y]
            common, same_stops, y_front = self.vc.paths.common_path(x, y)
            if not np.isfinite(y_front):
                continue
            # The gap (4) the barrier will see once coupled: y's front in x's route frame less
            # its length. Not SUMO's leader gap: at a merge SUMO reports a train still
            # crossing from the other branch with the gap to the junction, while its rear
            # in x's frame (on the branch, behind the merge point) is much closer.
            gap = y_front - fy.length_m - float(self.vc.readings.position[i])
            safe = float(
                spacing.safe_gap(
                    self.vc.readings.speed[i],
                    self.vc.readings.speed[j],
                    fx.service_brake,
                    fy.emergency_brake,
                    d0,
                )
            )
            if gap < safe + COUPLING_MARGIN_M:
                continue
            # Hysteresis: never couple where it would be released again at once.
            reach = release_distance_m(
                float(self.vc.readings.speed[i]), fx.service_brake, self.vc.dt_s
            )
            # (A static convoy formed again was configured as one: min_common_m is the
            # dynamic mode's guess that a meeting is worth a coupling.)
            need = reach + 100.0 if x in self.reform else max(cp.min_common_m, reach + 100.0)
            if common < need or not same_stops:
                continue
            self.vc.fleet.predecessor_of[x] = y
            taken.add(y)
            reformed = self.reform.pop(x, None) is not None
            if reformed:  # its own calls until it has closed up (``holds``)
                self.vc.holds.add(x)
            else:  # coupled dynamically: it keeps its own timetable
                self.vc.plans.own_dwell.add(x)
            self.hand_over(x, float(self.vc.readings.position[i]))
            edge = self.vc.readings.road(i)
            reason = TURNBACK_REFORM if reformed else "paths coincide"
            self.log("coupling", x, y, edge, float(self.vc.readings.position[i]), reason)
            coupled = True
        if coupled:
            self.vc.fleet.rebuild()

    def cannot_stop_before(self, j: int, point_m: float) -> bool:
        """Would follower j, braking at SB from the next step on, run past ``point_m``?"""
        x, v = (
            float(self.vc.readings.position[self.vc.fleet.f_rows[j]]),
            float(self.vc.readings.speed[self.vc.fleet.f_rows[j]]),
        )
        b = float(self.vc.fleet.follower_params.service_brake[j])
        return x + v * self.vc.dt_s + v * v / (2.0 * b) > point_m

    def release_diverging(self) -> None:
        """Release every follower that could no longer stop at SB before the signal that
        protects its divergence from its predecessor's path (plus a margin): from there SUMO
        drives it, and that signal keeps it apart from its former predecessor."""
        f_pos, f_v = (
            self.vc.readings.position[self.vc.fleet.f_rows],
            self.vc.readings.speed[self.vc.fleet.f_rows],
        )
        reach = f_pos + release_distance_m(
            f_v, self.vc.fleet.follower_params.service_brake, self.vc.dt_s
        )
        for j in np.flatnonzero(reach >= self.vc.paths.release_at).tolist():
            self._part(j, "paths diverge ahead")

    def _part(self, j: int, reason: str) -> None:
        """Release follower j where its path parts from its predecessor's; where that is the
        predecessor's reversal, a static convoy forms again after the turnback."""
        f = self.vc.fleet.followers[j]
        if not self.vc.paths.turning[j]:
            self.release(f, reason)
            return
        p = self.vc.fleet.predecessor_of[f]
        self.release(f, TURNBACK_RELEASE)
        if not self.dynamic:
            self.reform[f] = p

    def release_lagging(self) -> None:
        """Release (one per call) a follower whose predecessor is already wholly past the
        point where their paths part, when it can still stop at SB before its next signal: it
        lagged behind (a red held it) and need not wait until its release point. One that
        could not stop stays coupled until then, as planned."""
        # Only predecessors on the network have a divergence point (``Paths.update``).
        rows = np.where(self.vc.fleet.p_rows >= 0, self.vc.fleet.p_rows, 0)
        rear = (
            self.vc.readings.position[rows] + self.vc.paths.p_offset - self.vc.fleet.pred_length_m
        )
        # Its rear past the point: no part of it is on the follower's path any more.
        for j in np.flatnonzero(rear > self.vc.paths.diverge_at).tolist():
            nxt = self.next_signal(j)
            if nxt is None or not self.cannot_stop_before(j, nxt):
                self._part(j, "predecessor past the divergence")
                return

    def next_signal(self, j: int) -> float | None:
        """Coordinate of the next rail signal ahead of follower j on its route [m], or None."""
        x = self.vc.readings.position[self.vc.fleet.f_rows[j]]
        return next(
            (
                s
                for s, _, _ in self.vc.fleet.route_info[self.vc.fleet.followers[j]]["signals"]
                if s > x
            ),
            None,
        )

    def release(self, f: str, reason: str) -> None:
        """Hand a follower back to SUMO (decoupling): SUMO's speed mode, its remaining stops
        that it can still brake for, no predecessor; logged in ``coupling_events``."""
        api, i = self.vc.api, self.vc.fleet.row_of[f]
        pos, v = float(self.vc.readings.position[i]), float(self.vc.readings.speed[i])
        api.vehicle.setSpeed(f, -1.0)
        api.vehicle.setSpeedMode(f, SPEED_MODE_SUMO)
        # (Its braking distance at SB, exactly: a follower released as it brakes for its
        # next call on the stopping law's curve is just that far from it. SUMO refuses a
        # stop it cannot brake for, with a warning.)
        reach = pos + v * v / (2.0 * self.vc.fleet.train_of[f].service_brake)
        remaining = list(self.vc.plans.stop_ids.get(f, []))
        dwelling = self.vc.plans.dwelling(f)
        first = []
        if dwelling is not None:  # the rest of its dwell, at the platform it stands at
            k, left_s = dwelling
            remaining = remaining[k:]
            first, remaining = (
                [remaining[0]._replace(dwell_s=left_s, until_s=NO_UNTIL)],
                remaining[1:],
            )
        # The calls it can still brake for, each at its own occurrence of its station.
        self.vc.plans.restore(f, first + [st for st in remaining if st.end_m > reach])
        edge = self.vc.readings.road(i)
        self.vc.fleet.drop_follower(f)
        pred = self.vc.fleet.predecessor_of.pop(f, None)
        self.log("decoupling", f, pred, edge, pos, reason)
        self.vc.fleet.handed_over.discard(f)
        self.vc.plans.forget(f)
        self.vc.fleet.rebuild()

    def convoy_of(self, f: str) -> set[str]:
        """f and the trains ahead of it in its convoy, through those waiting for it on the
        track they turn back on (``turnback``: released to SUMO there, still its convoy)."""
        members, v = {f}, f
        waiting = self.vc.turnbacks.stood_behind
        while True:
            nxt = self.vc.fleet.predecessor_of.get(v)
            if nxt is None:
                nxt = waiting.get(v)
            if nxt is None or nxt in members:
                return members
            members.add(nxt)
            v = nxt

    def hand_over(self, vid: str, position_m: float) -> None:
        """Put a train under the controller: speed mode 0 (SUMO applies the commanded speed
        exactly; its stops would override setSpeed, so the controller owns dwelling), its
        remaining stops kept as the plan, the train ahead watched for the authority."""
        api = self.vc.api
        api.vehicle.setSpeedMode(vid, SPEED_MODE_COMMANDED)
        self.vc.plans.stop_ids[vid] = self.vc.plans.from_sumo(vid, position_m)
        self.vc.plans.stop_plan[vid] = self.vc.plans.plan(vid, self.vc.plans.stop_ids[vid])
        self.vc.authority.watch_leader(vid)
        self.vc.fleet.enlist(vid)
        self.vc.fleet.follower_of[self.vc.fleet.predecessor_of[vid]] = vid
        self.vc.plans.remove_sumo_stops(vid)
        self.vc.fleet.handed_over.add(vid)

    def check_entry(self, vid: str) -> None:
        """A follower must enter the network behind its predecessor with the RBD (5) holding:
        the controller keeps a safe state safe, it cannot make an unsafe entry safe."""
        pred = self.vc.fleet.predecessor_of[vid]
        if pred not in self.vc.fleet.base_m or pred in self.vc.fleet.gone:
            return  # not on the network (yet, or any more): nothing to be ahead of
        api = self.vc.api
        follower, predecessor = self.vc.fleet.train_of[vid], self.vc.fleet.train_of_id(pred)
        v, v_p = api.vehicle.getSpeed(vid), api.vehicle.getSpeed(pred)
        gap = float(
            spacing.gap(
                self.vc.fleet.base_m[pred] + api.vehicle.getDistance(pred),
                self.vc.fleet.base_m[vid],
                predecessor.length_m,
            )
        )
        safe = float(
            spacing.safe_gap(
                v,
                v_p,
                follower.service_brake,
                predecessor.emergency_brake,
                self.vc.scenario.controller.d0_m,
            )
        )
        if gap < safe - ENTRY_TOLERANCE_M:
            raise ConfigError(
                f"vehicle[{vid!r}]",
                f"follower enters the network {gap:.2f} m behind its predecessor {pred!r} at "
                f"{v:.2f} m/s, below the safe gap {safe:.2f} m (5): depart it further back, "
                'at rest (departSpeed="0"), or later',
                self.vc.scenario.vehicles[vid].source if vid in self.vc.scenario.vehicles else None,
            )
