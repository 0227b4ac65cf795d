"""Route frames: where each predecessor is in its follower's route frame, where their paths
diverge, and routes that change during the run (rerouters, the user's loop).

A vehicle's coordinate is the distance along its own route. A predecessor on another route,
or a lap ahead on a looping one, is placed in its follower's frame at the first occurrence of
its edge ahead of the follower; SUMO's own gap refreshes that when both are on one lane.
"""

from __future__ import annotations

import logging

import numpy as np

from .routes import shifted

_log = logging.getLogger(__name__)


def _signal_before(info: dict, point_m: float) -> float:
    """The last rail signal of route ``info`` at or before ``point_m`` [m] (where the paths
    part); ``point_m`` itself when none is."""
    before = [x for x, _, _ in info["signals"] if x <= point_m + 1e-6]
    return before[-1] if before else point_m


class Paths:
    """Offsets between route frames, divergence and release points, reroutes."""

    def __init__(self, vc, routes_can_change: bool):
        self.vc = vc
        # Route changes are looked for in every vehicle's route id and index each step, unless
        # the loop's owner knows that only SUMO can change routes and nothing on the network
        # does (no rerouters): then only the vehicles of ``route_watch`` are read each step
        # (a rerouting or taxi device, a route this listener set) and every vehicle each
        # ROUTE_CHECK_STEPS, a check that counts a change elsewhere in
        # ``unexpected_route_changes`` (and handles it, late).
        self.routes_can_change = routes_can_change
        self.route_watch: set[str] = set()
        self._route_rows_key: tuple | None = None
        self._route_rows = np.zeros(0, dtype=np.int64)
        self._route_watch_ids: list[str] = []
        self.unexpected_route_changes = 0
        self.route_version = 0  # a tracked vehicle's route changed
        self.rerouted: list[str] = []  # ... these, at route_version
        self.p_offset = np.zeros(0)  # predecessor position in its follower's route frame - own
        self.on_followers(0)

    def resize(self, kept: np.ndarray, n_added: int) -> None:
        """The follower table kept rows ``kept`` and appended ``n_added``."""
        self.p_offset = np.concatenate([self.p_offset[kept], np.zeros(n_added)])

    def on_followers(self, n: int) -> None:
        """The follower table changed: frames and divergences are looked at again."""
        self.offsets_dirty = True
        self.offset_any = False
        self.cross = np.zeros(n, dtype=bool)  # followers on another route than their predecessor
        self.release_at = np.full(
            n, np.inf
        )  # follower coordinate of the signal before a divergence
        self.diverge_at = self.release_at.copy()  # follower coordinate where the paths part
        self.turning = np.zeros(n, dtype=bool)  # ... there the predecessor reverses
        self.any_cross = self.any_release = self.any_diverge = False

    def note_routes(self, flags: int, route_ids: list[str], index: np.ndarray) -> None:
        """Route changes in this step's read: a new route id, or a drop of the route index (a
        rerouter may assign a named route again). Compared in bulk against the last step
        (rows of vehicles that came since hold their values at departure); per vehicle only
        when something changed."""
        fleet = self.vc.fleet
        changed = []
        if flags & 2 or route_ids != fleet.route_ids:
            drop = index < fleet.route_index
            changed = [
                v
                for v, rid, d in zip(fleet.ids, route_ids, drop.tolist(), strict=True)
                if d or rid != fleet.route_id_of[v]
            ]
        fleet.route_ids, fleet.route_index = route_ids, index
        if changed and not self.routes_can_change:
            unexpected = [v for v in changed if v not in self.route_watch]
            self.unexpected_route_changes += len(unexpected)
            self.route_watch.update(unexpected)
        if changed:
            # SUMO drops a vehicle's speed command when its route is replaced (a rerouter, a
            # setRoute): send it again before the next move.
            self.vc.resend(changed)
            self.on_rerouted(changed)

    def update(self) -> None:
        """Where each predecessor is in its follower's route frame (0 for the same route), and
        where their paths diverge ahead: the follower is released before the signal that
        protects the divergence. A predecessor that is not ahead on its follower's path any
        more releases it at once."""
        api = self.vc.api
        off = np.zeros(len(self.vc.fleet.followers))
        release_at = np.full(len(self.vc.fleet.followers), np.inf)
        diverge_at = release_at.copy()
        pending, off_path, late = False, [], []
        # One route that passes no edge twice: one frame, offset 0 (``simple``); only the
        # other pairs are looked at.
        for j in np.flatnonzero((self.vc.fleet.p_rows >= 0) & ~self.vc.fleet.simple).tolist():
            f = self.vc.fleet.followers[j]
            p = self.vc.fleet.predecessor_of[f]
            fi, pi = self.vc.fleet.route_info[f], self.vc.fleet.route_info.get(p)
            road = self.vc.readings.road(self.vc.fleet.p_rows[j])
            if road.startswith(":"):
                off[j], pending = np.nan, True  # no packet this step; again on the next edge
                continue
            fe, pe = fi["edges"], pi["edges"]
            kf, k, qp, m, q = self.shared_path(f, p, road)
            if k is None:
                # Ahead of it on another path. Where it can no longer stop before the next
                # signal, the follower takes its predecessor's path through (as above).
                f_road = self.vc.readings.road(self.vc.fleet.f_rows[j])
                nxt = self.vc.coupling.next_signal(j)
                # (Too late means it truly cannot stop before it: a train at rest at a
                # platform, or creeping up to a red, just before a signal is released, not
                # sent the other way.)
                if (
                    nxt is not None
                    and self.vc.coupling.cannot_stop_before(j, nxt)
                    and not f_road.startswith(":")
                ):
                    link = api.simulation.findRoute(f_road, road, vType=api.vehicle.getTypeID(f))
                    if link.edges:
                        late.append((f, list(link.edges) + list(pe[qp + 1 :])))
                        continue
                off_path.append(f)
                continue
            off[j] = fi["index_start"][k] - pi["index_start"][qp]
            if m < len(fe) and q < len(pe):  # both go on, on different edges
                diverge_at[j] = fi["index_start"][m]
                release_at[j] = _signal_before(fi, diverge_at[j])
                if self.vc.coupling.cannot_stop_before(j, release_at[j]):
                    # Too late to part safely (a route changed near the junction): the convoy
                    # holds one route through it, so the follower takes its predecessor's.
                    late.append((f, list(fe[kf:k]) + list(pe[qp:])))
        self.turning = self._before_reversals(off, release_at, diverge_at)
        self.p_offset, self.release_at, self.diverge_at = off, release_at, diverge_at
        self.any_release = bool((release_at < np.inf).any())  # -inf: release now
        self.any_diverge = bool(np.isfinite(diverge_at).any())
        self.offset_any = bool(np.any(off != 0.0))
        self.cross = ~self.vc.fleet.same_route & np.isfinite(off) & (self.vc.fleet.p_rows >= 0)
        self.any_cross = bool(self.cross.any())
        self.offsets_dirty = pending
        taken = []
        for f, edges in late:
            self.route_watch.add(f)  # its next read takes the new route's id
            try:
                api.vehicle.setRoute(f, edges)
            except api.TraCIException as err:
                _log.warning("%s could not take its predecessor's route: %s", f, err)
                continue
            i = self.vc.fleet.row_of[f]
            self.vc.coupling.log(
                "route_taken",
                f,
                self.vc.fleet.predecessor_of[f],
                self.vc.readings.road(i),
                float(self.vc.readings.position[i]),
                "too late to part: takes its predecessor's route",
            )
            taken.append(f)
        if taken:
            self.on_rerouted(taken)  # its new route at once (rebuilds; paths looked at again)
        for f in off_path:
            self.vc.coupling.release(f, "predecessor off its path")

    def _before_reversals(self, off, release_at, diverge_at) -> np.ndarray:
        """A predecessor that reverses ahead (turns back in a pocket or at a platform) comes
        back along its own path: its follower is released before the signal that protects
        the reversing edge, as at a divergence, and never follows it onto that edge. The
        reversing edge's start in the follower's frame is the place the paths part.
        (``coupling.turnback = "train"``: each train turns back on its own under the line's
        signalling, and the convoy forms again after it.) Under ``"convoy"`` a follower that
        reverses there too follows its predecessor in (``turnback``). Returns which followers
        part from their predecessor there."""
        fleet, turnbacks = self.vc.fleet, self.vc.turnbacks
        convoy = turnbacks.active
        turning = np.zeros(len(fleet.followers), dtype=bool)
        position = self.vc.readings.position
        for j in np.flatnonzero(fleet.p_rows >= 0).tolist():
            pi = fleet.route_info.get(fleet.predecessor_of[fleet.followers[j]])
            if not pi or not pi["reversal_index"] or not np.isfinite(off[j]):
                continue
            # The first of the predecessor's reversals the follower has not made (its
            # coordinate runs past the reversing edge's end when it reverses), in the
            # follower's frame: ahead of the predecessor, or already behind it.
            f_pos, starts = float(position[fleet.f_rows[j]]), pi["index_start"]
            ahead = [
                (s + off[j], starts[k + 1] + off[j], k)
                for k, s in zip(pi["reversal_index"], pi["reversals"], strict=True)
                if starts[k + 1] + off[j] > f_pos
            ]
            if not ahead or ahead[0][0] >= diverge_at[j]:
                continue
            at, end, k = ahead[0]
            f, p = fleet.followers[j], fleet.predecessor_of[fleet.followers[j]]
            reversed_ = bool(position[fleet.p_rows[j]] + off[j] > end)
            if convoy and not reversed_ and turnbacks.reverses_at(f, p, k):
                continue  # it follows its predecessor in (``turnback``)
            diverge_at[j] = at
            release_at[j] = _signal_before(fleet.route_info[f], at)
            if reversed_:
                # The predecessor has reversed there already (the follower was not released
                # in time, or coupled late): it is coming back, not ahead. Release now.
                release_at[j] = -np.inf
            turning[j] = True
        return turning

    def shared_path(self, f: str, p: str, road: str):
        """Where ``p`` (on edge ``road``) is on ``f``'s route, and how far their routes run
        together: ``(kf, k, qp, m, q)``: f's route index, the index of ``road`` on f's route
        at or after it (None: not ahead on f's path), p's route index, and the first indices
        where the two routes differ (m on f's, q on p's; past the end where one ends)."""
        api = self.vc.api
        fe, pe = self.vc.fleet.route_info[f]["edges"], self.vc.fleet.route_info[p]["edges"]
        kf, qp = api.vehicle.getRouteIndex(f), api.vehicle.getRouteIndex(p)
        k = next((k for k in range(kf, len(fe)) if fe[k] == road), None)
        if k is None:
            return kf, None, qp, None, None
        m, q = k, qp
        while m < len(fe) and q < len(pe) and fe[m] == pe[q]:
            m, q = m + 1, q + 1
        return kf, k, qp, m, q

    def common_path(self, x: str, y: str) -> tuple[float, bool, float]:
        """How far [m] ahead of ``y`` the routes of ``x`` and ``y`` coincide, up to where y
        reverses (inf when one of them ends on the common stretch), whether both stop at the
        same stations there, and y's front in x's route frame [m] (-inf, -inf, False when y
        is not ahead on x's path)."""
        api = self.vc.api
        road = self.vc.readings.road(self.vc.fleet.row_of[y])
        if road.startswith(":"):
            return -np.inf, False, -np.inf
        xi, yi = self.vc.fleet.route_info[x], self.vc.fleet.route_info[y]
        kx, k, qy, m, q = self.shared_path(x, y, road)
        # y beyond a reversal x has yet to make is coming back towards x, not ahead of it.
        if k is None or any(kx <= r < k for r in xi["reversal_index"]):
            return -np.inf, False, -np.inf
        end = xi["index_start"][m] if m < len(xi["edges"]) and q < len(yi["edges"]) else np.inf
        # y reverses ahead: the common path ends where y's reversing edge starts.
        turn = next((r for r in yi["reversal_index"] if qy <= r < q), None)
        if turn is not None:
            end = min(end, xi["index_start"][k + turn - qy])
        y_pos = xi["index_start"][k] + self.vc.readings.lane_pos(self.vc.fleet.row_of[y])
        x_pos = float(self.vc.readings.position[self.vc.fleet.row_of[x]])
        stretch = (x_pos, end)

        def stops(vid, info, frame_shift):
            on = {
                sid for sid, a, b in info["stations"] if stretch[0] < b + frame_shift < stretch[1]
            }
            return {st.stoppingPlaceID for st in api.vehicle.getStops(vid)} & on

        # y's stations in x's frame: shift by the offset of the common edge.
        shift = xi["index_start"][k] - yi["index_start"][qy]
        if y in self.vc.fleet.handed_over:
            y_stops = {st.station for st in self.vc.plans.stop_ids.get(y, [])}
            y_stops &= {sid for sid, a, b in yi["stations"] if stretch[0] < b + shift < stretch[1]}
        else:
            y_stops = stops(y, yi, shift)
        return end - y_pos, stops(x, xi, 0.0) == y_stops, y_pos

    def refresh_offsets(self) -> None:
        """Followers on another route than their predecessor: the predecessor's position in
        the follower's frame from SUMO's own gap when both are on one lane (the routes' frames
        differ by the junction lanes each took; the gap is SUMO's geometry, exactly)."""
        for j in np.flatnonzero(self.cross).tolist():
            f = self.vc.fleet.followers[j]
            lead = self.vc.authority.leader_map().get(f)
            # Only on one lane: across a junction SUMO may report a train approaching on a
            # conflicting link as the leader, with the gap to the junction.
            same_lane = self.vc.readings.road(self.vc.fleet.f_rows[j]) == self.vc.readings.road(
                self.vc.fleet.p_rows[j]
            )
            if same_lane and lead and lead[0] == self.vc.fleet.predecessor_of.get(f):
                front = (
                    self.vc.readings.position[self.vc.fleet.f_rows[j]]
                    + lead[1]
                    + self.vc.fleet.min_gap[f]
                )
                pred_front = front + self.vc.fleet.pred_length_m[j]
                self.p_offset[j] = pred_front - self.vc.readings.position[self.vc.fleet.p_rows[j]]
        self.offset_any = True

    def on_rerouted(self, vids: list[str]) -> None:
        """New routes (rerouters, changeTarget, setRoute from the user's loop): the vehicle's
        route data follow the new route, in coordinates continuous where it is now (speed
        limits, stations, signals and the path to its predecessor all follow)."""
        api, done = self.vc.api, False
        for v in vids:
            i = self.vc.fleet.row_of[v]
            if self.vc.readings.road(i).startswith(":") or not np.isfinite(
                self.vc.readings.position[i]
            ):
                self.vc.fleet.route_index[i] = 1 << 30  # seen again next step
                self.vc.fleet.route_ids[i] = ""
                self.route_watch.add(v)
                continue  # inside a junction: take the new route when on an edge again
            new = self.vc.geometry.route(tuple(api.vehicle.getRoute(v)))
            index = api.vehicle.getRouteIndex(v)
            delta = float(
                self.vc.readings.position[i]
                - (new["index_start"][index] + self.vc.readings.lane_pos(i))
            )
            self.vc.fleet.route_info[v] = shifted(new, delta)
            self.vc.fleet.route_id_of[v] = self.vc.fleet.route_ids[i]
            self.rerouted.append(v)
            for f in (v, self.vc.fleet.follower_of.get(v)):
                if f is not None:
                    self.vc.fleet.dirty.add(f)
            self.vc.plans.on_rerouted(v, float(self.vc.readings.position[i]))
            done = True
        if done:
            self.route_version += 1
            self.vc.fleet.rebuild()

    def watched_routes(self) -> tuple[np.ndarray, list[str]]:
        """Rows and ids of the vehicles of ``_route_watch`` on the network, in row order."""
        key = (self.vc.fleet.rows_version, len(self.route_watch))  # the watch only grows
        if key != self._route_rows_key:
            rows = sorted(
                r for r in map(self.vc.fleet.row_of.get, self.route_watch) if r is not None
            )
            self._route_rows = np.array(rows, dtype=np.int64)
            self._route_watch_ids = [self.vc.fleet.ids[r] for r in rows]
            self._route_rows_key = key
        return self._route_rows, self._route_watch_ids
